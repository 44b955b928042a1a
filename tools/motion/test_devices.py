"""Device rendering for the data generator: numpy only, so CI runs it without the body data."""

from __future__ import annotations

import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).parent))

import devices  # noqa: E402

# An upright z-up user facing +y: joint frames have columns (left, up, forward).
UPRIGHT = np.array([[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]])


def streams(frames: int = 5) -> dict:
    rng = np.random.default_rng(0)
    turn = np.linalg.qr(rng.standard_normal((frames, 2, 3, 3)))[0]
    turn *= np.sign(np.linalg.det(turn))[..., None, None]
    return {
        "head_rot": np.repeat(UPRIGHT[None], frames, axis=0),
        "head_pos": np.tile([0.0, 0.0, 1.5], (frames, 1)),
        "hand_rot": turn,
        "hand_pos": rng.standard_normal((frames, 2, 3)),
    }


def test_render_then_read_is_the_identity_for_every_profile():
    import json
    table = json.loads(devices.TABLE_PATH.read_text())
    s = streams()
    for profile, poses in table["profiles"].items():
        for pose in poses:
            offs = devices.offsets(profile, pose)
            back = devices.read(devices.render(s, offs), offs)
            for key in ("head_rot", "head_pos", "hand_rot", "hand_pos"):
                assert np.abs(back[key] - s[key]).max() < 1e-12, (profile, pose, key)


def test_the_view_is_above_and_in_front_of_the_head_joint():
    s = streams()
    view = devices.render(s, devices.offsets("openxr-grip"))
    ahead = view["head_pos"][0] - s["head_pos"][0]
    # Facing +y: the eyes are forward (+y) and up (+z) of joint 15, by centimetres.
    assert 0.05 < ahead[1] < 0.15 and 0.03 < ahead[2] < 0.12, ahead
    bigger = devices.render(s, devices.offsets("openxr-grip", scale=1.2))
    assert np.allclose(bigger["head_pos"][0] - s["head_pos"][0], 1.2 * ahead)


def test_perturbed_offsets_move_by_about_the_asked_amount():
    rng = np.random.default_rng(1)
    offs = devices.offsets("valve-index", "aim")
    moved = [np.linalg.norm(devices.perturbed(offs, rng, 2.0, 5.0)["left_hand"][0] - offs["left_hand"][0])
             for _ in range(400)]
    # |N(0, 2 cm) in 3 axes| has mean 2 * 1.596 cm.
    assert abs(np.mean(moved) - 0.0319) < 0.004, np.mean(moved)
    q = devices.perturbed(offs, rng, 0.0, 5.0)["head"][1]
    assert np.allclose(q @ q.T, np.eye(3)) and np.isclose(np.linalg.det(q), 1.0)

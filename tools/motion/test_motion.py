"""Checks of the open body, the generator's kinematics and the input synthesis."""

from __future__ import annotations

import json
import pathlib
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).parent))

import deepmimic  # noqa: E402
import inputs  # noqa: E402
import procedural  # noqa: E402
from skeleton import (DEFAULT_BODY, Body, axis_angle_to_matrices, forward_kinematics,  # noqa: E402
                      local_to_global, to_6d)


@pytest.fixture(scope="module")
def body():
    return Body()


@pytest.fixture(scope="module")
def clip(body):
    return procedural.generate(body, np.random.default_rng(3), 12.0)


def test_body_file_layout(body):
    with np.load(DEFAULT_BODY) as data:
        assert data["parents"].dtype == np.int64 and data["parents"].shape == (22,)
        assert data["joints_template"].shape == (22, 3)
        assert data["joint_shapedirs"].shape == (22, 3, 16)
        prov = json.loads(data["provenance"].tobytes())
    assert prov["source"]["package"] == "anny"
    assert prov["reconstruction_error"]["held_out"]["max_mm"] < 4.0
    assert body.parents[0] == -1 and all(body.parents[j] < j for j in range(1, 22))


def test_rest_pose_is_smpl_frame_tpose(body):
    rest = body.rest_joints(np.zeros(16))
    assert rest[15, 1] > rest[0, 1] > rest[7, 1]  # y up
    assert rest[1, 0] > 0 > rest[2, 0] and rest[20, 0] > 0.5  # body-left is +x
    assert rest[10, 2] > rest[7, 2] + 0.05  # toes point +z
    np.testing.assert_allclose(rest[[16, 18, 20], 1], rest[16, 1])  # arms horizontal


def test_fk_from_poses_reproduces_joints(body, clip):
    local = axis_angle_to_matrices(clip["poses"].reshape(len(clip["poses"]), -1))
    glob = local_to_global(local, body.parents)
    joints = forward_kinematics(glob, body.rest_joints(clip["betas"]), body.parents, clip["trans"])
    np.testing.assert_allclose(joints, clip["joints"], atol=1e-9)


def test_clip_respects_floor_and_limits(clip):
    assert clip["joints"][..., 2].min() >= 0.0
    assert procedural.limit_violations(clip["local"])["frames_over"] == 0


def test_generation_is_deterministic(body):
    a = procedural.generate(body, np.random.default_rng(11), 4.0)
    b = procedural.generate(body, np.random.default_rng(11), 4.0)
    np.testing.assert_array_equal(a["poses"], b["poses"])


def test_planted_feet_do_not_slide(clip):
    for ball in (10, 11):
        z = clip["joints"][:, ball, 2]
        touching = (z[1:] < 0.02) & (z[:-1] < 0.02)
        speed = np.linalg.norm(np.diff(clip["joints"][:, ball, :2], axis=0), axis=1) * 60
        assert np.percentile(speed[touching], 95) < 0.05


def test_synthetic_acc_matches_constant_acceleration():
    t = np.arange(30)[:, None] / 60.0
    pos = np.concatenate([0.5 * 2.0 * t**2, np.zeros_like(t), -0.5 * 9.0 * t**2], axis=1)[:, None]
    acc = inputs.synthetic_acc(pos)
    np.testing.assert_allclose(acc[1:-1, 0], [[2.0, 0.0, -9.0]] * 28, atol=1e-9)
    np.testing.assert_array_equal(acc[[0, -1]], 0.0)


def test_features_layout(clip):
    s = inputs.sensor_streams(clip["global"], clip["joints"])
    feat = inputs.FEATURES(s)
    assert feat.shape == (len(clip["joints"]) - 1, 135)
    np.testing.assert_allclose(feat[:, 0:6], to_6d(clip["global"][1:, 15]))
    np.testing.assert_allclose(feat[:, 24:30], to_6d(clip["global"][1:, 5]))
    np.testing.assert_allclose(feat[:, 72:75], clip["joints"][1:, 15])
    np.testing.assert_allclose(feat[:, 81:84], clip["joints"][1:, 15] - clip["joints"][:-1, 15])
    rel = clip["joints"][1:, 20] - clip["joints"][1:, 15]
    np.testing.assert_allclose(feat[:, 114:117], np.einsum("tji,tj->ti", clip["global"][1:, 15], rel))
    assert np.isfinite(feat).all()


def test_deepmimic_retarget_stays_above_floor(body):
    clip = deepmimic.retarget(body, "humanoid3d_walk", np.zeros(16), 0.0)
    assert clip["joints"][..., 2].min() >= 0.0
    assert clip["joints"][:, 15, 2].mean() > 1.3


REFERENCE = pathlib.Path(__file__).resolve().parents[1] / "reference" / "features_ref.py"


@pytest.mark.skipif(not REFERENCE.exists(), reason="tools/reference/features_ref.py not in this tree")
def test_features_match_the_independent_reference(clip):
    sys.path.insert(0, str(REFERENCE.parent))
    import features_ref

    s = inputs.sensor_streams(clip["global"], clip["joints"])
    samples = []
    for t in range(len(clip["joints"])):
        frame = {"head": (s["head_rot"][t], s["head_pos"][t], None),
                 "left_hand": (s["hand_rot"][t, 0], s["hand_pos"][t, 0], None),
                 "right_hand": (s["hand_rot"][t, 1], s["hand_pos"][t, 1], None)}
        for k, part in enumerate(("left_leg", "right_leg", "pelvis")):
            frame[part] = (s["imu_rot"][t, k], None, s["imu_acc"][t, k])
        samples.append(frame)
    # The reference emits frame 0 too (identity deltas); prepare_data starts at frame 1.
    np.testing.assert_allclose(inputs.FEATURES(s), features_ref.features(samples)[1:], atol=1e-12)


def test_sensor_noise_leaves_ground_truth_and_shapes(clip):
    s = inputs.sensor_streams(clip["global"], clip["joints"])
    noisy = inputs.add_sensor_noise(s, np.random.default_rng(0))
    for key in s:
        assert noisy[key].shape == s[key].shape
    err = np.linalg.norm(noisy["head_pos"] - s["head_pos"], axis=1)
    assert 0.001 < err.mean() < 0.006
    r = np.swapaxes(s["imu_rot"], -1, -2) @ noisy["imu_rot"]
    angle = np.degrees(np.arccos(np.clip((np.trace(r, axis1=-2, axis2=-1) - 1) / 2, -1, 1)))
    assert 0.2 < angle.mean() < 6.0


def test_deepmimic_mirror_swaps_sides_and_is_an_involution():
    import json as _json
    frames = np.asarray(_json.loads((deepmimic.motions_dir() / "humanoid3d_punch.txt").read_text())["Frames"])
    twice = deepmimic.mirrored(deepmimic.mirrored(frames))
    np.testing.assert_array_equal(twice, frames)
    cols = deepmimic.columns()
    once = deepmimic.mirrored(frames)
    np.testing.assert_array_equal(once[:, cols["l_elbow"]], frames[:, cols["r_elbow"]])


def segment_distance(p1, q1, p2, q2, samples=11):
    s = np.linspace(0.0, 1.0, samples)[None, :, None]
    a = p1[:, None] + (q1 - p1)[:, None] * s
    b = p2[:, None] + (q2 - p2)[:, None] * s
    return np.linalg.norm(a[:, :, None] - b[:, None, :], axis=-1).min(axis=(1, 2))


def test_legs_never_pass_through_each_other(body):
    clip = procedural.generate(body, np.random.default_rng(5), 24.0,
                               kinds=["dance", "turn", "walk"], in_order=True)
    j = clip["joints"]
    shanks = segment_distance(j[:, 4], j[:, 7], j[:, 5], j[:, 8])
    feet = segment_distance(j[:, 7], j[:, 10], j[:, 8], j[:, 11])
    assert min(shanks.min(), feet.min()) > 0.05

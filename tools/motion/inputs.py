"""Sensor streams and network inputs synthesised from a clip, the way the official
prepare_data.py does it: head/hands from joints 15/20/21, lower-leg and pelvis IMU orientations
from joints 4/5/0, accelerations by the official second difference on points of those segments.
"""

from __future__ import annotations

import numpy as np

from skeleton import to_6d

PART_JOINTS = [15, 20, 21, 4, 5, 0]  # head, left hand, right hand, left shank, right shank, pelvis
IMU_JOINTS = [4, 5, 0]
FPS_SQUARED = 3600.0
SMOOTH_N = 4
# Where the three body IMUs sit (we have no mesh; the official code uses SMPL vertices 1176,
# 4662 on the shins and 3021 on the pelvis). Shank IMUs: a third of the way from knee to ankle,
# 5 cm in front of the bone (the shin surface). Pelvis IMU: on the lower back, 10 cm behind the
# pelvis joint and 2 cm above it. Offsets are in the segment's rest frame (x left, y up, z fwd).
SHANK_FRACTION = 1.0 / 3.0
SHIN_OFFSET = np.array([0.0, 0.0, 0.05])
BACK_OFFSET = np.array([0.0, 0.02, -0.10])


def sensor_streams(glob: np.ndarray, joints: np.ndarray) -> dict:
    """Per-frame raw poses a client would stream: [T] frames of head/hands/IMUs."""
    points = []
    for knee, ankle in ((4, 7), (5, 8)):
        axis = joints[:, knee] + SHANK_FRACTION * (joints[:, ankle] - joints[:, knee])
        points.append(axis + glob[:, knee] @ SHIN_OFFSET)
    points.append(joints[:, 0] + glob[:, 0] @ BACK_OFFSET)
    imu_pos = np.stack(points, axis=1)
    return {
        "head_rot": glob[:, 15], "head_pos": joints[:, 15],
        "hand_rot": glob[:, [20, 21]], "hand_pos": joints[:, [20, 21]],
        "imu_rot": glob[:, IMU_JOINTS], "imu_pos": imu_pos, "imu_acc": synthetic_acc(imu_pos),
    }


def synthetic_acc(pos: np.ndarray, smooth_n: int = SMOOTH_N) -> np.ndarray:
    """The official _syn_acc: second difference x 3600 (60 Hz); zero at both ends; inside,
    the n-spaced difference divided by n^2 when the clip is longer than 2n frames."""
    acc = np.zeros_like(pos)
    acc[1:-1] = (pos[:-2] + pos[2:] - 2.0 * pos[1:-1]) * FPS_SQUARED
    n = smooth_n
    if n // 2 != 0 and len(pos) > 2 * n:
        acc[n:-n] = (pos[:-2 * n] + pos[2 * n:] - 2.0 * pos[n:-n]) * FPS_SQUARED / n**2
    return acc


def official_features(s: dict) -> np.ndarray:
    """The 135-vector per frame from frame 1 on ([T-1, 135]), in prepare_data's layout."""
    rots = np.concatenate([s["head_rot"][:, None], s["hand_rot"], s["imu_rot"]], axis=1)  # [T,6,3,3]
    delta = np.swapaxes(rots[:-1], -1, -2) @ rots[1:]
    pos = np.concatenate([s["head_pos"][:, None], s["hand_pos"]], axis=1)  # [T,3,3]
    head_t = np.swapaxes(s["head_rot"], -1, -2)[:, None]
    hands_in_head = head_t @ s["hand_rot"]
    hands_in_head_delta = np.swapaxes(hands_in_head[:-1], -1, -2) @ hands_in_head[1:]
    hands_in_head_pos = np.einsum("tkij,tkj->tki", head_t, s["hand_pos"] - s["head_pos"][:, None])
    n = len(rots) - 1
    parts = [
        to_6d(rots[1:]).reshape(n, -1), to_6d(delta).reshape(n, -1),
        pos[1:].reshape(n, -1), (pos[1:] - pos[:-1]).reshape(n, -1),
        to_6d(hands_in_head[1:]).reshape(n, -1), to_6d(hands_in_head_delta).reshape(n, -1),
        hands_in_head_pos[1:].reshape(n, -1), (hands_in_head_pos[1:] - hands_in_head_pos[:-1]).reshape(n, -1),
        s["imu_acc"][1:].reshape(n, -1),
    ]
    return np.concatenate(parts, axis=1)


# The single swappable call that turns sensor streams into network inputs.
FEATURES = official_features


def add_sensor_noise(s: dict, rng, scale: float = 1.0) -> dict:
    """Copy of the streams with tracking/IMU noise (magnitudes in docs/datasets.md)."""
    from scipy.spatial.transform import Rotation
    from scipy.ndimage import gaussian_filter1d

    def jitter_rot(rot, white_deg, drift_deg):
        shape = rot.shape[:-2]
        white = rng.standard_normal(shape + (3,)) * np.radians(white_deg) * scale
        drift = gaussian_filter1d(rng.standard_normal(shape + (3,)), 60, axis=0)
        drift *= np.radians(drift_deg) * scale / max(np.std(drift), 1e-9)
        noise = Rotation.from_rotvec((white + drift).reshape(-1, 3)).as_matrix().reshape(shape + (3, 3))
        return rot @ noise

    out = dict(s)
    out["head_pos"] = s["head_pos"] + rng.standard_normal(s["head_pos"].shape) * 0.002 * scale
    out["hand_pos"] = s["hand_pos"] + rng.standard_normal(s["hand_pos"].shape) * 0.003 * scale
    out["head_rot"] = jitter_rot(s["head_rot"], 0.3, 0.0)
    out["hand_rot"] = jitter_rot(s["hand_rot"], 0.5, 0.0)
    out["imu_rot"] = jitter_rot(s["imu_rot"], 0.5, 2.0)
    bias = rng.standard_normal((1,) + s["imu_acc"].shape[1:]) * 0.1 * scale
    out["imu_acc"] = s["imu_acc"] + bias + rng.standard_normal(s["imu_acc"].shape) * 0.3 * scale
    return out

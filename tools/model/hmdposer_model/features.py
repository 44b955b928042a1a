"""The official 135-feature layout, scenario masks, and realistic synthetic inputs for tests."""

from __future__ import annotations

import numpy as np

# (start, end, meaning) of the official "hmdposer-135/1" layout, end-exclusive.
FEATURE_SLICES: tuple[tuple[int, int, str], ...] = (
    (0, 36, "6D global rotation of head, lhand, rhand, lfoot, rfoot, pelvis"),
    (36, 72, "6D rotation delta R(t-1)^-1 R(t), same order"),
    (72, 81, "global position of head, lhand, rhand"),
    (81, 90, "per-frame position delta of head, lhand, rhand"),
    (90, 102, "6D rotation of lhand, rhand in the head frame"),
    (102, 114, "6D delta of the hands-in-head rotations"),
    (114, 120, "hand position relative to the head, in the head frame (l, r)"),
    (120, 126, "per-frame delta of the hands-in-head positions"),
    (126, 135, "acceleration of lfoot, rfoot, pelvis"),
)

# Feature ranges zeroed for each input scenario (official dataloader masks).
SCENARIO_MASKS: dict[str, tuple[tuple[int, int], ...]] = {
    "hmd": ((18, 36), (54, 72), (126, 135)),
    "hmd-2imu": ((30, 36), (66, 72), (132, 135)),
    "hmd-3imu": (),
}

_NUM_TRACKED = 6  # head, lhand, rhand, lfoot, rfoot, pelvis


def _rodrigues(axis_angle: np.ndarray) -> np.ndarray:
    """[..., 3] axis-angle -> [..., 3, 3] rotation matrices."""
    angle = np.linalg.norm(axis_angle, axis=-1, keepdims=True)
    axis = axis_angle / np.maximum(angle, 1e-12)
    x, y, z = axis[..., 0], axis[..., 1], axis[..., 2]
    zero = np.zeros_like(x)
    k = np.stack([zero, -z, y, z, zero, -x, -y, x, zero], axis=-1).reshape(axis.shape[:-1] + (3, 3))
    s = np.sin(angle)[..., None]
    c = np.cos(angle)[..., None]
    return np.eye(3) + s * k + (1.0 - c) * (k @ k)


def _sixd(rot: np.ndarray) -> np.ndarray:
    """First two matrix columns, column-major (official matrot2sixd)."""
    return np.concatenate([rot[..., :, 0], rot[..., :, 1]], axis=-1)


def _delta(values: np.ndarray) -> np.ndarray:
    """Per-frame difference along time, zero at the first frame."""
    out = np.zeros_like(values)
    out[:, 1:] = values[:, 1:] - values[:, :-1]
    return out


def synthetic_features(rng: np.random.Generator, batch: int, time: int, scenario: str = "hmd-3imu") -> np.ndarray:
    """Smooth random motion of the six tracked parts, encoded like the official features.

    Magnitudes match real inputs (unit-norm 6D columns, metre positions, small deltas,
    accelerations of a few m/s^2), so parity tests exercise realistic activations.
    """
    if scenario not in SCENARIO_MASKS:
        raise ValueError(f"unknown scenario '{scenario}', expected one of {sorted(SCENARIO_MASKS)}")
    t = np.arange(time)[None, :, None, None] / 60.0
    freq = rng.uniform(0.2, 1.5, size=(batch, 1, _NUM_TRACKED, 3))
    phase = rng.uniform(0, 2 * np.pi, size=(batch, 1, _NUM_TRACKED, 3))
    amp = rng.uniform(0.2, 1.2, size=(batch, 1, _NUM_TRACKED, 3))
    base = rng.normal(0.0, 1.0, size=(batch, 1, _NUM_TRACKED, 3))
    rot = _rodrigues(base + amp * np.sin(2 * np.pi * freq * t + phase))  # [B, T, 6, 3, 3]

    rest = np.array([[0, 0, 1.6], [-0.3, 0.2, 1.2], [0.3, 0.2, 1.2], [-0.1, 0, 0.5], [0.1, 0, 0.5], [0, 0, 0.95]])
    sway = 0.15 * np.sin(2 * np.pi * freq[..., :3] * t + phase[..., :3])
    pos = rest[None, None] + sway + rng.normal(0, 0.05, size=(batch, 1, 1, 3))  # [B, T, 6, 3]

    rot_delta = np.swapaxes(np.concatenate([rot[:, :1], rot[:, :-1]], axis=1), -1, -2) @ rot
    head_rot_t = np.swapaxes(rot[:, :, 0:1], -1, -2)
    hands_in_head = head_rot_t @ rot[:, :, 1:3]
    hih_delta = np.swapaxes(np.concatenate([hands_in_head[:, :1], hands_in_head[:, :-1]], axis=1), -1, -2) @ hands_in_head
    hands_rel = (head_rot_t @ (pos[:, :, 1:3] - pos[:, :, 0:1])[..., None])[..., 0]
    accel = rng.normal(0.0, 2.0, size=(batch, time, 3, 3))

    feats = np.concatenate(
        [
            _sixd(rot).reshape(batch, time, 36),
            _sixd(rot_delta).reshape(batch, time, 36),
            pos[:, :, :3].reshape(batch, time, 9),
            _delta(pos[:, :, :3]).reshape(batch, time, 9),
            _sixd(hands_in_head).reshape(batch, time, 12),
            _sixd(hih_delta).reshape(batch, time, 12),
            hands_rel.reshape(batch, time, 6),
            _delta(hands_rel).reshape(batch, time, 6),
            accel.reshape(batch, time, 9),
        ],
        axis=-1,
    )
    for start, end in SCENARIO_MASKS[scenario]:
        feats[..., start:end] = 0.0
    return feats.astype(np.float32)

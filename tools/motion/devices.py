"""Headset and controller poses rendered from joint streams with hmdposer's device profiles,
and read back: what a real client sends (the OpenXR view pose, controller grip or aim poses).

The offsets are the server's (src/device_profile.rs); `hmdposer devices` prints them into
device_profiles.json, which a Rust test keeps equal to the code. Each offset is the joint's pose
in its device's joint-axed frame (x left, y up, z forward): joint = device * offset, so a device
pose is joint * offset^-1. Streams are z-up, rotations the joints' global frames (inputs.py).
"""

from __future__ import annotations

import json
import pathlib

import numpy as np

TABLE_PATH = pathlib.Path(__file__).with_name("device_profiles.json")
TRACKED = ("head", "left_hand", "right_hand")


def quat_to_matrix(q) -> np.ndarray:
    x, y, z, w = np.asarray(q, dtype=np.float64) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def offsets(profile: str, controller_pose: str = "grip", scale: float = 1.0) -> dict:
    """{device: (translation [3], rotation [3, 3])} of a built-in profile, for a user `scale`
    times the reference stature (translations scale, rotations do not)."""
    table = json.loads(TABLE_PATH.read_text())
    entry = table["profiles"][profile][controller_pose]
    return {d: (np.array(entry[d]["translation"]) * scale, quat_to_matrix(entry[d]["rotation"]))
            for d in TRACKED}


def _parts(streams: dict):
    """(rotation [T, 3, 3], position [T, 3]) of each tracked device, in TRACKED order."""
    yield streams["head_rot"], streams["head_pos"]
    for side in range(2):
        yield streams["hand_rot"][:, side], streams["hand_pos"][:, side]


def _with_parts(streams: dict, parts: list) -> dict:
    out = dict(streams)
    out["head_rot"], out["head_pos"] = parts[0]
    out["hand_rot"] = np.stack([parts[1][0], parts[2][0]], axis=1)
    out["hand_pos"] = np.stack([parts[1][1], parts[2][1]], axis=1)
    return out


def render(streams: dict, offs: dict) -> dict:
    """The streams with head and hands as the devices' poses: R_dev = R_joint Q^T,
    p_dev = p_joint - R_dev t."""
    parts = []
    for device, (rot, pos) in zip(TRACKED, _parts(streams)):
        t, q = offs[device]
        dev_rot = rot @ q.T
        parts.append((dev_rot, pos - dev_rot @ t))
    return _with_parts(streams, parts)


def read(streams: dict, offs: dict) -> dict:
    """The inverse of `render`: device poses back to joints, as the server reads them."""
    parts = []
    for device, (rot, pos) in zip(TRACKED, _parts(streams)):
        t, q = offs[device]
        parts.append((rot @ q, pos + rot @ t))
    return _with_parts(streams, parts)


def perturbed(offs: dict, rng, cm: float, deg: float) -> dict:
    """A user on whom the nominal offsets are off: each translation moved by a random vector of
    `cm` centimetres per axis (std) and each rotation turned by `deg` degrees per axis (std)."""
    out = {}
    for device, (t, q) in offs.items():
        axis_angle = rng.standard_normal(3) * np.radians(deg)
        angle = np.linalg.norm(axis_angle)
        if angle > 0:
            k = axis_angle / angle
            cross = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
            turn = np.eye(3) + np.sin(angle) * cross + (1 - np.cos(angle)) * cross @ cross
        else:
            turn = np.eye(3)
        out[device] = (t + rng.standard_normal(3) * cm / 100.0, q @ turn)
    return out

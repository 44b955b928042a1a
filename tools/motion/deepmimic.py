"""Retarget the DeepMimic clips shipped in pybullet_data onto the open body.

Clips are read from the installed pybullet package at generation time and never stored in
the repository. DeepMimic's humanoid is y-up, faces +x, body-right +z, rests with arms down;
knees and elbows are 1-DoF angles about their +z axis.
"""

from __future__ import annotations

import json
import pathlib

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from gait import BALL_CLEARANCE
from ik import rot_z
from skeleton import R_UP, Body, forward_kinematics, local_to_global, matrices_to_axis_angle

FPS = 60
# Our body axes (x left, y up, z forward) from DeepMimic's (x forward, y up, z right).
DM_TO_BODY = np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])
DM_LEG = 0.25 * (1.686184 + 1.639480)  # hip to ankle in metres (the URDF is loaded at 1/4)
# Clips never used for training: evaluation only.
HELD_OUT = ("humanoid3d_walk", "humanoid3d_punch", "humanoid3d_dance_b")

# Frame layout: duration, root pos (3), then w,x,y,z quaternions or 1-DoF angles.
LAYOUT = [("root", 4), ("chest", 4), ("neck", 4), ("r_hip", 4), ("r_knee", 1), ("r_ankle", 4),
          ("r_shoulder", 4), ("r_elbow", 1), ("l_hip", 4), ("l_knee", 1), ("l_ankle", 4),
          ("l_shoulder", 4), ("l_elbow", 1)]


def motions_dir() -> pathlib.Path:
    import pybullet_data
    return pathlib.Path(pybullet_data.getDataPath()) / "data" / "motions"


def clip_names() -> list[str]:
    return sorted(p.stem for p in motions_dir().glob("humanoid3d_*.txt"))


def read_clip(name: str, cycles: int = 1, mirror: bool = False):
    """Per-key frames resampled to 60 Hz: root position [T,3] and rotation matrices.
    Looping ("wrap") clips are chained `cycles` times, each cycle continuing from where the
    previous one ended (position and heading); `mirror` swaps the body's left and right."""
    data = json.loads((motions_dir() / f"{name}.txt").read_text())
    frames = np.asarray(data["Frames"], dtype=np.float64)
    if mirror:
        frames = mirrored(frames)
    if data.get("Loop") == "wrap" and cycles > 1 and loops_cleanly(frames):
        frames = chain_cycles(frames, cycles)
    times = np.concatenate([[0.0], np.cumsum(frames[:-1, 0])])
    out_t = np.arange(0.0, times[-1], 1.0 / FPS)
    root_pos = np.stack([np.interp(out_t, times, frames[:, 1 + k]) for k in range(3)], axis=1)
    parts, col = {}, 4
    for key, width in LAYOUT:
        values = frames[:, col:col + width]
        col += width
        if width == 4:
            rot = Rotation.from_quat(values[:, [1, 2, 3, 0]])  # w,x,y,z -> scipy x,y,z,w
        else:
            rot = Rotation.from_rotvec(values * np.array([0.0, 0.0, 1.0]))
        parts[key] = Slerp(times, rot)(out_t).as_matrix()
    return root_pos, parts


def columns() -> dict:
    """Column slice of every key in a frame row."""
    out, col = {}, 4
    for key, width in LAYOUT:
        out[key] = slice(col, col + width)
        col += width
    return out


def mirrored(frames: np.ndarray) -> np.ndarray:
    """Reflect the motion across the body's sagittal plane (DeepMimic z = body right) and swap
    sides. A rotation vector w reflects to (-wx, -wy, wz), so quaternions (w, x, y, z) become
    (w, -x, -y, z); the 1-DoF knee and elbow angles (about z) are unchanged."""
    out = frames.copy()
    out[:, 3] = -frames[:, 3]  # root position z
    cols = columns()
    for key, width in LAYOUT:
        source = key if key in ("root", "chest", "neck") else ("l_" if key[0] == "r" else "r_") + key[2:]
        values = frames[:, cols[source]].copy()
        if width == 4:
            values[:, 1:3] *= -1.0
        out[:, cols[key]] = values
    return out


def loops_cleanly(frames: np.ndarray, tolerance_deg: float = 30.0) -> bool:
    """Whether the last frame's joint rotations match the first's (a true cycle)."""
    col = 8
    for _, width in LAYOUT[1:]:
        a, b = frames[0, col:col + width], frames[-1, col:col + width]
        col += width
        if width == 4:
            angle = 2 * np.arccos(min(1.0, abs(float(np.dot(a, b)))))
        else:
            angle = abs(float(a[0] - b[0]))
        if np.degrees(angle) > tolerance_deg:
            return False
    return True


def chain_cycles(frames: np.ndarray, cycles: int) -> np.ndarray:
    """Repeat a looping clip; the last frame of a cycle is the first of the next."""
    first_q = Rotation.from_quat(frames[0, [5, 6, 7, 4]])
    out = [frames.copy()]
    for _ in range(1, cycles):
        prev = out[-1]
        prev[-1, 0] = frames[0, 0]  # the shared frame now leads into the next cycle
        nxt = frames[1:].copy()
        step_turn = Rotation.from_quat(prev[-1, [5, 6, 7, 4]]) * first_q.inv()
        step_turn = Rotation.from_rotvec(step_turn.as_rotvec() * np.array([0, 1, 0]))
        rel = frames[1:, 1:4] - frames[0, 1:4]
        nxt[:, 1:4] = prev[-1, 1:4] + step_turn.apply(rel * np.array([1, 0, 1])) + rel * np.array([0, 1, 0])
        q = step_turn * Rotation.from_quat(frames[1:, [5, 6, 7, 4]])
        nxt[:, [5, 6, 7, 4]] = q.as_quat()
        out.append(nxt)
    return np.concatenate(out, axis=0)


def in_body_axes(mats: np.ndarray) -> np.ndarray:
    return DM_TO_BODY @ mats @ DM_TO_BODY.T


def fractional(mats: np.ndarray, fraction: float) -> np.ndarray:
    return Rotation.from_rotvec(Rotation.from_matrix(mats).as_rotvec() * fraction).as_matrix()


def retarget(body: Body, name: str, betas: np.ndarray, yaw: float, offset_xy=(0.0, 0.0),
             cycles: int = 4, mirror: bool = False) -> dict:
    """One DeepMimic clip on the open body with the given shape and heading."""
    root_pos, dm = read_clip(name, cycles, mirror)
    n = len(root_pos)
    rest = body.rest_joints(betas)
    local = np.tile(np.eye(3), (n, 22, 1, 1))
    heading = rot_z(np.array(yaw)) @ R_UP
    local[:, 0] = heading @ dm["root"] @ DM_TO_BODY.T
    chest = in_body_axes(dm["chest"])
    for joint in (3, 6, 9):  # one chest joint spread over three spine joints
        local[:, joint] = fractional(chest, 1.0 / 3.0)
    neck = in_body_axes(dm["neck"])
    local[:, 12] = fractional(neck, 0.5)
    local[:, 15] = fractional(neck, 0.5)
    for side, s, (hip, knee, ankle, shoulder, elbow) in ((1, "l", (1, 4, 7, 16, 18)), (-1, "r", (2, 5, 8, 17, 19))):
        local[:, hip] = in_body_axes(dm[f"{s}_hip"])
        local[:, knee] = in_body_axes(dm[f"{s}_knee"])
        local[:, ankle] = in_body_axes(dm[f"{s}_ankle"])
        # DeepMimic arms rest hanging down, ours rest lateral: arm_down takes ours to theirs.
        arm_down = rot_z(np.array(-side * np.pi / 2))
        local[:, shoulder] = in_body_axes(dm[f"{s}_shoulder"]) @ arm_down
        local[:, elbow] = arm_down.T @ in_body_axes(dm[f"{s}_elbow"]) @ arm_down
    glob = local_to_global(local, body.parents)

    leg = float(np.linalg.norm(rest[4] - rest[1]) + np.linalg.norm(rest[7] - rest[4]))
    scale = leg / DM_LEG
    pelvis = (rot_z(np.array(yaw)) @ R_UP @ (root_pos * scale).T).T
    pelvis[:, :2] += np.asarray(offset_xy) - pelvis[0, :2]
    joints = forward_kinematics(glob, rest, body.parents, pelvis - rest[0])
    lift = floor_offset(joints)
    pelvis[:, 2] += lift
    joints[..., 2] += lift[:, None]
    return {"poses": matrices_to_axis_angle(local), "trans": pelvis - rest[0], "betas": betas,
            "joints": joints, "local": local, "global": glob}


def floor_offset(joints: np.ndarray) -> np.ndarray:
    """Per-frame vertical shift: the clip's usual foot height goes to the floor, and frames that
    would still put any joint below it are raised (smoothly)."""
    from scipy.ndimage import gaussian_filter1d, maximum_filter1d
    feet = joints[:, [7, 8, 10, 11], 2].min(axis=1)
    base = BALL_CLEARANCE - np.percentile(feet, 5)
    lowest = joints[..., 2].min(axis=1) + base
    extra = np.maximum(0.0, -lowest)
    extra = np.maximum(gaussian_filter1d(maximum_filter1d(extra, 41), 8), extra)
    return base + extra

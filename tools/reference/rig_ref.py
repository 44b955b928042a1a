#!/usr/bin/env python3
"""Independent avatar-rig reference for the rig golden test (numpy only).

From SMPL rest joints and local joint rotations it computes the VRM 1.0 humanoid and Unity
HumanBodyBones rotations the server emits (`start.output.rig`), from the written spec in
docs/avatar-outputs.md rather than from the Rust code, and along another path: the Rust side
composes align[parent]^-1 * local * align[joint] and mirrors quaternion components; this script
builds every bone's world matrix in the rig's own world (OpenXR or Unity coordinates, the rig's
own axes) and takes parent^T * child.

    python3 tools/reference/rig_ref.py     # writes tests/fixtures/rig/ and docs/images/avatar-rig.svg

Deterministic (seed 20261222); re-running reproduces the committed files byte for byte.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from smpl_ref import BODY_REST  # same directory

SEED = 20261222
NUM_FRAMES = 16
ROOT = Path(__file__).resolve().parents[2]

PARENTS = [-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19]
VRM = ["hips", "leftUpperLeg", "rightUpperLeg", "spine", "leftLowerLeg", "rightLowerLeg",
       "chest", "leftFoot", "rightFoot", "upperChest", "leftToes", "rightToes", "neck",
       "leftShoulder", "rightShoulder", "head", "leftUpperArm", "rightUpperArm",
       "leftLowerArm", "rightLowerArm", "leftHand", "rightHand"]

# The T-pose straightens the limbs only (SMPL axes: +x the body's left, +y up, +z forward):
# joint -> (child it aims at, direction in the T-pose). Hands continue their forearm; every
# other bone keeps SMPL's rest frame.
LEFT, RIGHT, DOWN = np.array([1.0, 0, 0]), np.array([-1.0, 0, 0]), np.array([0, -1.0, 0])
AIM = {1: (4, DOWN), 2: (5, DOWN), 4: (7, DOWN), 5: (8, DOWN), 13: (16, LEFT),
       14: (17, RIGHT), 16: (18, LEFT), 17: (19, RIGHT), 18: (20, LEFT), 19: (21, RIGHT)}
FOLLOW = {20: 18, 21: 19}

# Model world (AMASS, z up) -> OpenXR (y up, right-handed): (x, y, z) -> (x, z, -y).
MODEL_TO_XR = np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]])
# -> Unity: OpenXR with z mirrored (left-handed): (x, y, z) -> (x, z, y).
MODEL_TO_UNITY = np.diag([1.0, 1, -1]) @ MODEL_TO_XR
# Unity humanoid bone axes are SMPL's mirrored: +x is the body's right.
MIRROR_X = np.diag([-1.0, 1, 1])

# SMPL-H-like rest joints (SMPL axes, metres): arms below horizontal, legs spread, as a
# licensed SMPL body has them; the kinematics fixture's body (smpl_ref.py) is built on them.
SMPL_LIKE_REST = BODY_REST


def arc(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The smallest rotation matrix taking unit vector a to unit vector b (Rodrigues)."""
    v = np.cross(a, b)
    c = float(a @ b)
    k = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + k + k @ k / (1.0 + c)


def alignment(rest: np.ndarray) -> np.ndarray:
    """Per joint, the rotation from the rig bone's rest frame to SMPL's joint frame."""
    out = np.tile(np.eye(3), (22, 1, 1))
    for joint in range(22):
        if joint in AIM:
            child, toward = AIM[joint]
            d = rest[child] - rest[joint]
            out[joint] = arc(toward, d / np.linalg.norm(d))
        elif joint in FOLLOW:
            out[joint] = out[FOLLOW[joint]]
    return out


def globals_of(local: np.ndarray) -> np.ndarray:
    g = np.empty_like(local)
    for j in range(22):
        g[j] = local[j] if PARENTS[j] < 0 else g[PARENTS[j]] @ local[j]
    return g


def rig_world_frames(local: np.ndarray, rest: np.ndarray, rig: str) -> np.ndarray:
    """Each bone's frame in the rig's world: columns are the rig's bone axes."""
    frames = globals_of(local) @ alignment(rest)
    if rig == "vrm":
        return MODEL_TO_XR @ frames
    return MODEL_TO_UNITY @ frames @ MIRROR_X


def quat_xyzw(m: np.ndarray) -> np.ndarray:
    """Shepperd's method, w >= 0."""
    t = np.trace(m)
    if t > 0:
        s = 2.0 * np.sqrt(1.0 + t)
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, s / 4]
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        q = [0.0] * 4
        q[i] = s / 4
        q[j] = (m[j, i] + m[i, j]) / s
        q[k] = (m[k, i] + m[i, k]) / s
        q[3] = (m[k, j] - m[j, k]) / s
    q = np.array(q)
    q /= np.linalg.norm(q)
    return -q if q[3] < 0 else q


def bone_quats(local: np.ndarray, rest: np.ndarray, rig: str) -> np.ndarray:
    world = rig_world_frames(local, rest, rig)
    out = np.empty((22, 4))
    for j in range(22):
        rel = world[j] if PARENTS[j] < 0 else world[PARENTS[j]].T @ world[j]
        out[j] = quat_xyzw(rel)
    return out


def axis_angle(v: np.ndarray) -> np.ndarray:
    angle = np.linalg.norm(v)
    if angle < 1e-12:
        return np.eye(3)
    k = v / angle
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * kx + (1 - np.cos(angle)) * kx @ kx


def t_pose(rest: np.ndarray) -> np.ndarray:
    """The rig's rest joints for this body: SMPL's rest with every aimed bone straightened."""
    align = alignment(rest)
    out = rest.copy()
    for j in range(1, 22):
        p = PARENTS[j]
        out[j] = out[p] + align[p].T @ (rest[j] - rest[p])
    return out


ARM_LABELS_ABOVE = {13, 14, 18, 19}
ARM_LABELS_BELOW = {16, 17, 20, 21}


def svg(rest: np.ndarray, path: Path) -> None:
    """Front view: SMPL's rest (grey, dashed) and the rig's T-pose (blue), bones named."""
    rig = t_pose(rest)
    scale, cx, cy = 380.0, 310.0, 330.0

    def xy(p):  # the viewer faces the avatar: the body's left (+x) is on the right
        return cx + scale * p[0], cy - scale * p[1]

    lines = ['<svg xmlns="http://www.w3.org/2000/svg" width="620" height="720" '
             'viewBox="0 0 620 720" font-family="sans-serif" font-size="10">',
             '<rect width="620" height="720" fill="white"/>',
             '<text x="10" y="18" font-size="13">SMPL rest (grey, dashed) and the rig T-pose '
             '(blue), front view</text>']
    for joints, style in ((rest, 'stroke="#999" stroke-dasharray="4 3"'),
                          (rig, 'stroke="#1f5fbf" stroke-width="2"')):
        for j in range(1, 22):
            (x1, y1), (x2, y2) = xy(joints[PARENTS[j]]), xy(joints[j])
            lines.append(f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" {style}/>')
    for j in range(22):
        x, y = xy(rig[j])
        lines.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="2.5" fill="#1f5fbf"/>')
        if j in ARM_LABELS_BELOW or j in ARM_LABELS_ABOVE:  # along the arm: alternate sides
            dx, dy, anchor = 0, (14 if j in ARM_LABELS_BELOW else -7), "middle"
        else:
            dx, dy = (6, -4) if rig[j][0] >= 0 else (-6, -4)
            anchor = "start" if dx > 0 else "end"
        lines.append(f'<text x="{x + dx:.1f}" y="{y + dy:.1f}" text-anchor="{anchor}">{VRM[j]}</text>')
    lines.append("</svg>")
    path.write_text("\n".join(lines) + "\n")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "tests/fixtures/rig")
    parser.add_argument("--svg", type=Path, default=ROOT / "docs/images/avatar-rig.svg")
    args = parser.parse_args()
    rng = np.random.default_rng(SEED)
    with np.load(ROOT / "models/default/body.npz") as body:
        open_rest = body["joints_template"].astype(np.float64)
    rest = np.empty((NUM_FRAMES, 22, 3))
    local = np.empty((NUM_FRAMES, 22, 3, 3))
    for f in range(NUM_FRAMES):
        # Half the frames on the open body, half on the SMPL-like one, each shape jittered.
        base = open_rest if f % 2 == 0 else SMPL_LIKE_REST
        rest[f] = base + (0 if f < 2 else rng.normal(0, 0.01, (22, 3)))
        rest[f, 0] = base[0]
        for j in range(22):
            # Frames 0 and 1 are the rest pose; the rest up to ~70 degrees per joint.
            local[f, j] = np.eye(3) if f < 2 else axis_angle(rng.normal(0, 0.7, 3))
    vrm = np.stack([bone_quats(local[f], rest[f], "vrm") for f in range(NUM_FRAMES)])
    unity = np.stack([bone_quats(local[f], rest[f], "unity") for f in range(NUM_FRAMES)])
    args.out.mkdir(parents=True, exist_ok=True)
    np.savez(args.out / "golden.npz", rest=rest, local=local, vrm=vrm, unity=unity)
    args.svg.parent.mkdir(parents=True, exist_ok=True)
    svg(SMPL_LIKE_REST, args.svg)
    for name, body_rest in (("open body", open_rest), ("SMPL-like", SMPL_LIKE_REST)):
        angles = [np.degrees(np.arccos(np.clip((np.trace(a) - 1) / 2, -1, 1)))
                  for a in alignment(body_rest)]
        moved = ", ".join(f"{VRM[j]} {a:.1f}" for j, a in enumerate(angles) if a > 0.05)
        print(f"{name}: rest -> T-pose corrections (degrees): {moved or 'none'}")
    print(f"wrote {args.out / 'golden.npz'} and {args.svg}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Independent SMPL joint reference for the kinematics golden tests (numpy only).

Builds a small synthetic body in the SMPL-H `model.npz` layout (the one human_body_prior and
AMASS load) and computes joints the way SMPL's linear blend skinning does: shape the template,
regress all 52 joints, chain 4x4 rigid transforms down the full kinematic tree, and read the
translations. The Rust side instead works on the 22 body joints with precomputed J0 and S, so
agreement checks both the shape reduction and the forward kinematics.

    python3 tools/reference/smpl_ref.py            # writes tests/fixtures/kinematics/

Deterministic (seed 20240615); re-running reproduces the committed fixtures byte for byte.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

SEED = 20240615
NUM_BETAS = 16
NUM_VERTICES = 240
NUM_FRAMES = 24
NON_ORTHONORMAL_FRAMES = 4

# SMPL-H parents: the 22 SMPL body joints, then per hand (left from wrist 20, right from wrist
# 21) five fingers in the order index, middle, pinky, ring, thumb, three joints each.
BODY_PARENTS = [-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19]


def smplh_parents() -> list[int]:
    parents = list(BODY_PARENTS)
    for wrist in (20, 21):
        for _finger in range(5):
            base = len(parents)
            parents += [wrist, base, base + 1]
    return parents


# Rough rest positions (SMPL template frame: y up, +x subject's left, +z forward), metres.
BODY_REST = np.array([
    [0.00, 0.00, 0.00], [0.06, -0.09, 0.00], [-0.06, -0.09, 0.00], [0.00, 0.11, -0.02],
    [0.10, -0.47, 0.01], [-0.10, -0.47, 0.01], [0.00, 0.25, 0.00], [0.09, -0.87, -0.03],
    [-0.09, -0.87, -0.03], [0.00, 0.30, 0.01], [0.11, -0.93, 0.09], [-0.11, -0.93, 0.09],
    [0.00, 0.51, -0.02], [0.08, 0.42, -0.01], [-0.08, 0.42, -0.01], [0.00, 0.60, 0.03],
    [0.17, 0.45, -0.02], [-0.17, 0.45, -0.02], [0.43, 0.43, -0.04], [-0.43, 0.43, -0.04],
    [0.68, 0.44, -0.04], [-0.68, 0.44, -0.04],
])


def rest_targets(parents: list[int]) -> np.ndarray:
    """Body joints as above; finger joints stepped outwards from the wrist, fanned in z."""
    targets = np.zeros((len(parents), 3))
    targets[:22] = BODY_REST
    for j in range(22, len(parents)):
        finger = (j - 22) % 15 // 3
        side = 1.0 if j < 37 else -1.0
        step = np.array([0.03 * side, -0.005, 0.02 * (finger - 2)])
        targets[j] = targets[parents[j]] + step
    return targets


def build_model(rng: np.random.Generator) -> dict[str, np.ndarray]:
    parents = smplh_parents()
    targets = rest_targets(parents)
    num_joints = len(parents)

    # Vertices: a cloud around every joint and along every bone, so each joint has neighbours.
    per_joint = NUM_VERTICES // num_joints
    verts = []
    for j in range(num_joints):
        p = parents[j]
        a = targets[j]
        b = targets[p] if p >= 0 else targets[j]
        t = rng.uniform(0.0, 1.0, size=(per_joint, 1))
        verts.append(a + t * (b - a) + rng.normal(scale=0.02, size=(per_joint, 3)))
    verts = np.concatenate(verts)
    extra = NUM_VERTICES - len(verts)
    verts = np.concatenate([verts, targets[rng.integers(0, num_joints, extra)]
                            + rng.normal(scale=0.03, size=(extra, 3))])

    # Smooth shape directions: each beta is a low-order polynomial field over the body
    # (scaling, limb lengthening, girth), a few centimetres per unit beta.
    basis = np.concatenate([np.ones((NUM_VERTICES, 1)), verts, verts ** 2], axis=1)  # [V,7]
    coeffs = rng.normal(scale=0.02, size=(NUM_BETAS, 7, 3))
    shapedirs = np.einsum("vf,kfc->vck", basis, coeffs)  # [V,3,NB]

    # J_regressor: each joint a softmax over its nearest vertices (non-negative, rows sum to 1).
    regressor = np.zeros((num_joints, NUM_VERTICES))
    for j in range(num_joints):
        d = np.linalg.norm(verts - targets[j], axis=1)
        nearest = np.argsort(d)[:8]
        w = np.exp(-d[nearest] / 0.02)
        regressor[j, nearest] = w / w.sum()

    kintree = np.zeros((2, num_joints), dtype=np.int64)
    kintree[0] = parents
    kintree[0, 0] = 4294967295  # how the SMPL-H files store the root's missing parent
    kintree[1] = np.arange(num_joints)

    # Mixed dtypes on purpose: real files carry float64 or float32 depending on their origin.
    return {
        "v_template": verts.astype(np.float64),
        "shapedirs": shapedirs.astype(np.float32),
        "J_regressor": regressor.astype(np.float64),
        "kintree_table": kintree,
    }


def bgs(d6: np.ndarray) -> np.ndarray:
    """Official Gram-Schmidt: columns b1 = a1/|a1|, b2 = orthonormalised a2, b3 = b1 x b2."""
    a1, a2 = d6[..., 0:3], d6[..., 3:6]
    b1 = a1 / np.linalg.norm(a1, axis=-1, keepdims=True)
    c = np.sum(b1 * a2, axis=-1, keepdims=True) * b1
    b2 = a2 - c
    b2 = b2 / np.linalg.norm(b2, axis=-1, keepdims=True)
    b3 = np.cross(b1, b2)
    return np.stack([b1, b2, b3], axis=-1)


def random_rotations(rng: np.random.Generator, n: int) -> np.ndarray:
    """Uniform random rotation matrices via normalised quaternions."""
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], axis=1)


def smpl_joints(model: dict[str, np.ndarray], betas: np.ndarray, rotations: np.ndarray):
    """LBS joints: J = J_regressor (v_template + shapedirs beta), then the rigid chain.

    `rotations` is [J,3,3] for all joints of the model (hands identity). Returns posed joints
    [J,3] and global rotations [J,3,3].
    """
    parents = model["kintree_table"][0].astype(np.int64)
    v_shaped = model["v_template"] + np.einsum("vck,k->vc", model["shapedirs"].astype(np.float64), betas)
    rest = model["J_regressor"] @ v_shaped
    transforms = np.zeros((len(parents), 4, 4))
    for j in range(len(parents)):
        local = np.eye(4)
        local[:3, :3] = rotations[j]
        local[:3, 3] = rest[j] if j == 0 else rest[j] - rest[parents[j]]
        transforms[j] = local if j == 0 else transforms[parents[j]] @ local
    return transforms[:, :3, 3], transforms[:, :3, :3], rest


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("tests/fixtures/kinematics"))
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(SEED)

    model = build_model(rng)
    np.savez(args.out / "smplh_model.npz", **model)
    # Compute from what was stored (float32 shapedirs included), as a loader would see it.
    with np.load(args.out / "smplh_model.npz") as stored:
        model = {k: stored[k] for k in stored.files}
    num_joints = model["kintree_table"].shape[1]

    _, _, rest_mean = smpl_joints(model, np.zeros(NUM_BETAS), np.tile(np.eye(3), (num_joints, 1, 1)))
    joint_shapedirs = np.einsum("jv,vck->jck", model["J_regressor"][:22], model["shapedirs"].astype(np.float64))

    betas = (rng.normal(size=(NUM_FRAMES, NUM_BETAS)) * 1.5).astype(np.float32)
    betas[0] = 0.0
    sixd = np.zeros((NUM_FRAMES, 22, 6))
    for f in range(NUM_FRAMES):
        r = random_rotations(rng, 22)
        sixd[f] = np.concatenate([r[:, :, 0], r[:, :, 1]], axis=1)
    sixd[0] = [1, 0, 0, 0, 1, 0]  # identity pose: joints equal the rest joints
    # Network output is never exactly orthonormal: perturb and rescale the last few frames.
    tail = slice(NUM_FRAMES - NON_ORTHONORMAL_FRAMES, NUM_FRAMES)
    sixd[tail] = sixd[tail] * rng.uniform(0.8, 1.25, size=(NON_ORTHONORMAL_FRAMES, 22, 1)) \
        + rng.normal(scale=0.05, size=(NON_ORTHONORMAL_FRAMES, 22, 6))
    pose6d = sixd.reshape(NUM_FRAMES, 132).astype(np.float32)

    joints = np.zeros((NUM_FRAMES, 22, 3))
    global_rot = np.zeros((NUM_FRAMES, 22, 3, 3))
    for f in range(NUM_FRAMES):
        local = np.tile(np.eye(3), (num_joints, 1, 1))
        local[:22] = bgs(pose6d[f].astype(np.float64).reshape(22, 6))
        posed, glob, _ = smpl_joints(model, betas[f].astype(np.float64), local)
        joints[f] = posed[:22]
        global_rot[f] = glob[:22]

    # Head anchoring as the official evaluation does it: translate so joint 15 hits the target.
    head_anchor = rng.uniform(-1.0, 1.0, size=(NUM_FRAMES, 3)) + [0.0, 0.0, 1.6]
    joints_anchored = joints + (head_anchor - joints[:, 15])[:, None, :]

    np.savez(
        args.out / "golden.npz",
        pose6d=pose6d,
        betas=betas,
        joints=joints,
        global_rotations=global_rot,
        head_anchor=head_anchor,
        joints_anchored=joints_anchored,
        joints_template=rest_mean[:22],
        joint_shapedirs=joint_shapedirs,
    )


if __name__ == "__main__":
    main()

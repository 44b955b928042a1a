"""Build the open 22-joint body (models/default/body.npz) from the CC0 Anny/MPFB2 data.

Rest joints of sampled adult phenotypes are put in SMPL's canonical T-pose frame and
compressed by PCA into a 16-column shape basis scaled like SMPL betas (unit variance).
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import sys
import time

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_OUT = REPO / "models" / "default" / "body.npz"
BODY_FORMAT = "hmdposer-body/1"
ANNY_VERSION = "0.6.2"
NUM_BETAS = 16

# SMPL joint order 0..21 and the game_engine bone that plays each joint.
SMPL_JOINTS = [
    ("pelvis", "pelvis"), ("l_hip", "thigh_l"), ("r_hip", "thigh_r"),
    ("spine1", "spine_01"), ("l_knee", "calf_l"), ("r_knee", "calf_r"),
    ("spine2", "spine_02"), ("l_ankle", "foot_l"), ("r_ankle", "foot_r"),
    ("spine3", "spine_03"), ("l_foot", "ball_l"), ("r_foot", "ball_r"),
    ("neck", "neck_01"), ("l_collar", "clavicle_l"), ("r_collar", "clavicle_r"),
    ("head", "head"), ("l_shoulder", "upperarm_l"), ("r_shoulder", "upperarm_r"),
    ("l_elbow", "lowerarm_l"), ("r_elbow", "lowerarm_r"),
    ("l_wrist", "hand_l"), ("r_wrist", "hand_r"),
]
SMPL_PARENTS = np.array(
    [-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19],
    dtype=np.int64,
)
ARM_CHAINS = [(16, 18, 20, +1.0), (17, 19, 21, -1.0)]  # shoulder, elbow, wrist, side (+x = left)
LEG_CHAINS = [(1, 4, 7, 10), (2, 5, 8, 11)]  # hip, knee, ankle, ball

# Anny is z-up, facing -y, body-left +x; SMPL's rest frame is y-up, facing +z, body-left +x.
ANNY_TO_SMPL = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])

# VR users: teenagers to seniors (Anny's "morphological age" in years, WHO-calibrated).
AGE_RANGE_YEARS = (16.0, 75.0)


def load_anny():
    """Anny with the game-engine rig; the first build fills ANNY_CACHE_DIR (~0.8 GB)."""
    if "ANNY_CACHE_DIR" not in os.environ:
        sys.exit("set ANNY_CACHE_DIR to a git-ignored folder (e.g. /work/cache/anny)")
    from importlib.metadata import version

    found = version("anny")
    if found != ANNY_VERSION:
        sys.exit(f"anny {ANNY_VERSION} expected (the body is derived from it), found {found}")
    import anny

    return anny.Anny(rig="game_engine")


def check_rig(model) -> list[int]:
    """Indices of the 22 bones, after checking that their parents are SMPL's."""
    labels = list(model.bone_labels)
    index = [labels.index(bone) for _, bone in SMPL_JOINTS]
    for joint, (name, bone) in enumerate(SMPL_JOINTS):
        parent_bone = labels[model.bone_parents[index[joint]]]
        expected = SMPL_PARENTS[joint]
        if expected < 0:
            if parent_bone != "Root":
                raise ValueError(f"{bone}: parent {parent_bone}, expected the rig Root")
        elif parent_bone != SMPL_JOINTS[expected][1]:
            raise ValueError(
                f"{bone} ({name}): parent {parent_bone}, expected {SMPL_JOINTS[expected][1]}"
            )
    return index


def sample_phenotypes(model, count: int, seed: int):
    """Adult phenotypes from Anny's WHO-calibrated distribution, as (labels, [N, P])."""
    import torch
    from anny.shape_distribution import SimpleShapeDistribution

    torch.manual_seed(seed)
    age = torch.distributions.Uniform(
        torch.tensor(AGE_RANGE_YEARS[0], dtype=model.dtype),
        torch.tensor(AGE_RANGE_YEARS[1], dtype=model.dtype),
    )
    _, kwargs = SimpleShapeDistribution(model, morphological_age_distribution=age).sample(count)
    labels = list(model.phenotype_labels)
    return labels, np.stack([kwargs[k].numpy() for k in labels], axis=1)


def aposed_joints(model, index: list[int], labels: list[str], phenotypes: np.ndarray):
    """Rest (A-pose) joint positions [N, 22, 3] in Anny's frame."""
    import torch

    kwargs = {k: torch.as_tensor(phenotypes[:, i]) for i, k in enumerate(labels)}
    with torch.no_grad():
        coeffs = model.get_phenotype_blendshape_coefficients(**kwargs)
        heads = model.template_bone_heads + torch.einsum(
            "bk,kjc->bjc", coeffs, model.bone_heads_blendshapes
        )
    return heads[:, index].numpy().astype(np.float64)


def to_smpl_tpose(aposed: np.ndarray) -> np.ndarray:
    """SMPL-frame T-pose rest joints [N, 22, 3], pelvis at the origin.

    Only joint positions define the rest skeleton (identity local rotations), so the
    A-pose is undone by laying each limb chain straight: the arm chain (shoulder, elbow,
    wrist) along the body's lateral axis, horizontal; the leg chain (hip, knee, ankle)
    vertically down from the hip. Segment lengths are kept; the ankle-to-ball vector and
    everything proximal of shoulders and hips are kept as Anny has them.
    """
    joints = aposed @ ANNY_TO_SMPL.T
    joints = joints - joints[:, :1]
    out = joints.copy()
    lateral = np.array([1.0, 0.0, 0.0])
    down = np.array([0.0, -1.0, 0.0])
    for shoulder, elbow, wrist, side in ARM_CHAINS:
        upper = np.linalg.norm(joints[:, elbow] - joints[:, shoulder], axis=1, keepdims=True)
        fore = np.linalg.norm(joints[:, wrist] - joints[:, elbow], axis=1, keepdims=True)
        out[:, elbow] = joints[:, shoulder] + side * upper * lateral
        out[:, wrist] = out[:, elbow] + side * fore * lateral
    for hip, knee, ankle, ball in LEG_CHAINS:
        thigh = np.linalg.norm(joints[:, knee] - joints[:, hip], axis=1, keepdims=True)
        shank = np.linalg.norm(joints[:, ankle] - joints[:, knee], axis=1, keepdims=True)
        out[:, knee] = joints[:, hip] + thigh * down
        out[:, ankle] = out[:, knee] + shank * down
        out[:, ball] = out[:, ankle] + (joints[:, ball] - joints[:, ankle])
    return out


def fit_pca(rest: np.ndarray, num: int):
    """Mean [22,3], basis [22,3,num] scaled so that betas have unit variance, eigenvalues."""
    flat = rest.reshape(len(rest), -1)
    mean = flat.mean(axis=0)
    _, sing, vt = np.linalg.svd(flat - mean, full_matrices=False)
    variance = sing**2 / (len(flat) - 1)
    # Sign convention: each component increases the head's height (stable across runs).
    head_y = 15 * 3 + 1
    signs = np.where(vt[:, head_y] < 0, -1.0, 1.0)
    vt = vt * signs[:, None]
    basis = (vt[:num] * np.sqrt(variance[:num])[:, None]).T  # [66, num]
    return mean.reshape(22, 3), basis.reshape(22, 3, num), variance


def betas_of(rest: np.ndarray, mean: np.ndarray, basis: np.ndarray) -> np.ndarray:
    flat_basis = basis.reshape(-1, basis.shape[-1])
    return np.linalg.lstsq(flat_basis, (rest - mean).reshape(len(rest), -1).T, rcond=None)[0].T


def reconstruct(betas: np.ndarray, mean: np.ndarray, basis: np.ndarray) -> np.ndarray:
    return mean + np.einsum("jck,nk->njc", basis, betas)


def joint_errors_mm(a: np.ndarray, b: np.ndarray) -> dict:
    err = np.linalg.norm(a - b, axis=-1) * 1000.0
    return {"mean_mm": float(err.mean()), "p99_mm": float(np.percentile(err, 99)),
            "max_mm": float(err.max())}


def fit_phenotype_map(betas: np.ndarray, phenotypes: np.ndarray):
    """Affine least-squares map betas -> phenotypes: phen = clip(A @ [betas, 1], 0, 1)."""
    design = np.concatenate([betas, np.ones((len(betas), 1))], axis=1)
    coef = np.linalg.lstsq(design, phenotypes, rcond=None)[0]  # [num+1, P]
    return coef.T


def build(args) -> dict:
    started = time.time()
    model = load_anny()
    index = check_rig(model)
    labels, phen_fit = sample_phenotypes(model, args.samples, args.seed)
    _, phen_test = sample_phenotypes(model, args.samples // 4, args.seed + 1)
    rest_fit = to_smpl_tpose(aposed_joints(model, index, labels, phen_fit))
    rest_test = to_smpl_tpose(aposed_joints(model, index, labels, phen_test))

    mean, basis, variance = fit_pca(rest_fit, NUM_BETAS)
    explained = np.cumsum(variance) / variance.sum()
    betas_fit = betas_of(rest_fit, mean, basis)
    betas_test = betas_of(rest_test, mean, basis)
    recon = {
        "fit": joint_errors_mm(reconstruct(betas_fit, mean, basis), rest_fit),
        "held_out": joint_errors_mm(reconstruct(betas_test, mean, basis), rest_test),
    }
    # How many components the joints really need (held-out error with the first k).
    recon["held_out_by_components"] = {
        str(k): joint_errors_mm(reconstruct(betas_test[:, :k], mean, basis[..., :k]), rest_test)
        for k in (1, 2, 4, 6, 8, 12)
    }

    phen_map = fit_phenotype_map(betas_fit, phen_fit)
    phen_pred = np.clip(
        np.concatenate([betas_test, np.ones((len(betas_test), 1))], axis=1) @ phen_map.T, 0, 1
    )
    rest_via_phen = to_smpl_tpose(aposed_joints(model, index, labels, phen_pred))
    heights = (rest_fit[:, 15, 1] - rest_fit[:, [10, 11], 1].min(axis=1))
    provenance = {
        "source": {"package": "anny", "version": ANNY_VERSION, "rig": "game_engine",
                   "code_licence": "Apache-2.0", "data_licence": "CC0-1.0 (MakeHuman/MPFB2)"},
        "licence": "CC0-1.0",
        "seed": args.seed,
        "samples": args.samples,
        "age_range_years": list(AGE_RANGE_YEARS),
        "phenotype_distribution": "anny.shape_distribution.SimpleShapeDistribution, "
                                  "gender uniform [0,1], morphological age uniform",
        "rest_frame": "y up, facing +z, body-left +x, metres, pelvis at the origin, T-pose",
        "tpose": "arm chains laid along +-x from the shoulder, leg chains straight down "
                 "from the hip, segment lengths kept",
        "joints": [name for name, _ in SMPL_JOINTS],
        "anny_bones": [bone for _, bone in SMPL_JOINTS],
        "pca_variance_explained": [float(v) for v in explained[:NUM_BETAS]],
        "reconstruction_error": recon,
        "phenotype_labels": labels,
        "phenotype_from_betas": {
            "formula": "clip(A @ concat(betas, [1]), 0, 1)",
            "A": phen_map.round(6).tolist(),
            "joint_error_of_round_trip": joint_errors_mm(rest_via_phen, rest_test),
            "phenotype_rmse": np.sqrt(((phen_pred - phen_test) ** 2).mean(axis=0)).round(4).tolist(),
        },
        "head_to_ball_height_m": {"mean": float(heights.mean()), "min": float(heights.min()),
                                  "max": float(heights.max())},
    }
    return {
        "parents": SMPL_PARENTS,
        "joints_template": mean,
        "joint_shapedirs": basis,
        "provenance": provenance,
        "seconds": time.time() - started,
    }


def write_body(path: pathlib.Path, body: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps(body["provenance"], sort_keys=True)
    np.savez(
        path,
        parents=body["parents"].astype(np.int64),
        joints_template=body["joints_template"].astype(np.float64),
        joint_shapedirs=body["joint_shapedirs"].astype(np.float64),
        format=np.frombuffer(BODY_FORMAT.encode("utf-8"), dtype=np.uint8),
        provenance=np.frombuffer(text.encode("utf-8"), dtype=np.uint8),
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=pathlib.Path, default=DEFAULT_OUT)
    parser.add_argument("--samples", type=int, default=20000)
    parser.add_argument("--seed", type=int, default=20240613)
    args = parser.parse_args()
    body = build(args)
    write_body(args.out, body)
    prov = body["provenance"]
    print(f"wrote {args.out} in {body['seconds']:.1f} s")
    print("variance explained (cumulative):",
          " ".join(f"{v:.5f}" for v in prov["pca_variance_explained"]))
    print("reconstruction:", json.dumps(prov["reconstruction_error"]))
    print("phenotype round trip:", json.dumps(prov["phenotype_from_betas"]["joint_error_of_round_trip"]),
          "rmse", prov["phenotype_from_betas"]["phenotype_rmse"])
    print("height (head joint to ball):", prov["head_to_ball_height_m"])


if __name__ == "__main__":
    main()

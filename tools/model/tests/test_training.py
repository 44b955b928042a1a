"""Training building blocks: torch FK equals the data generator's, the loss vanishes at the truth, windows are masked."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from hmdposer_model.dataset import SCENARIOS, WindowSampler, load_split
from hmdposer_model.features import SCENARIO_MASKS
from hmdposer_model.kinematics import OpenBody, matrix_to_sixd, sixd_to_matrix
from hmdposer_model.loss import LossWeights, pose_loss

REPO = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(REPO / "tools" / "motion"))
import skeleton  # noqa: E402

BODY = REPO / "models" / "default" / "body.npz"
FRAMES = 50


@pytest.fixture(scope="module")
def body() -> OpenBody:
    return OpenBody(BODY)


def _random_motion(rng, frames=FRAMES):
    local = Rotation.random(frames * 22, random_state=rng.integers(1 << 31)).as_matrix().reshape(frames, 22, 3, 3)
    betas = np.clip(rng.normal(size=16), -2.5, 2.5)
    trans = rng.normal(size=(frames, 3))
    return local, betas, trans


def test_fk_matches_generator_skeleton(body, rng):
    local, betas, trans = _random_motion(rng)
    reference = skeleton.Body(BODY)
    parents = reference.parents
    glob_ref = skeleton.local_to_global(local, parents)
    joints_ref = skeleton.forward_kinematics(glob_ref, reference.rest_joints(betas), parents, trans)
    glob, joints = body.forward(torch.from_numpy(local).float(), torch.from_numpy(betas).float().expand(FRAMES, 16))
    assert np.abs(glob.numpy() - glob_ref).max() < 1e-5
    # Ours omits trans: compare translation-free, the way the loss compares (anchored) joints.
    assert np.abs(joints.numpy() + trans[:, None] - joints_ref).max() < 1e-4


def test_sixd_round_trip_and_orthonormalisation(rng):
    mats = torch.from_numpy(Rotation.random(100, random_state=3).as_matrix()).float()
    assert (sixd_to_matrix(matrix_to_sixd(mats)) - mats).abs().max() < 1e-5
    noisy = sixd_to_matrix(matrix_to_sixd(mats) + 0.1 * torch.from_numpy(rng.normal(size=(100, 6))).float())
    eye = torch.eye(3).expand(100, 3, 3)
    assert (noisy.transpose(-1, -2) @ noisy - eye).abs().max() < 1e-5
    assert (torch.linalg.det(noisy) - 1).abs().max() < 1e-5


def _write_split(path: Path, rng, clips=(60, 45)) -> None:
    reference = skeleton.Body(BODY)
    arrays = {k: [] for k in ("input_feat", "gt_local_pose", "gt_global_pose", "gt_positions", "gt_betas")}
    for frames in clips:
        local, betas, trans = _random_motion(rng, frames)
        glob = skeleton.local_to_global(local, reference.parents)
        arrays["input_feat"].append(rng.normal(size=(frames, 135)) + 1.0)
        arrays["gt_local_pose"].append(skeleton.to_6d(local).reshape(frames, 132))
        arrays["gt_global_pose"].append(skeleton.to_6d(glob).reshape(frames, 132))
        arrays["gt_positions"].append(skeleton.forward_kinematics(glob, reference.rest_joints(betas), reference.parents, trans))
        arrays["gt_betas"].append(np.repeat(betas[None], frames, axis=0))
    np.savez(
        path,
        **{k: np.concatenate(v).astype(np.float32) for k, v in arrays.items()},
        sample_offsets=np.concatenate([[0], np.cumsum(clips)]).astype(np.int64),
        names=np.array([f"procedural/test/{i:05d}" for i in range(len(clips))]),
        format=np.frombuffer(b"hmdposer-dataset/1", np.uint8),
        meta=np.frombuffer(json.dumps({"seed": 0}).encode(), np.uint8),
    )


def test_loss_vanishes_at_ground_truth(body, rng, tmp_path):
    _write_split(tmp_path / "split.npz", rng)
    sampler = WindowSampler(load_split(tmp_path / "split.npz"), 40, np.random.default_rng(0))
    batch = sampler.batch(4)
    total, terms = pose_loss(body, batch["gt_local_pose"], batch["gt_betas"], batch, LossWeights())
    assert float(total) < 1e-4, terms
    _, off = pose_loss(body, batch["gt_local_pose"] + 0.05, batch["gt_betas"], batch, LossWeights())
    assert off["local_pose"] > 0.04 and off["joint_position"] > 1e-3


def test_windows_come_in_all_scenarios_with_masks(rng, tmp_path):
    _write_split(tmp_path / "split.npz", rng)
    split = load_split(tmp_path / "split.npz")
    batch = WindowSampler(split, 40, np.random.default_rng(0)).batch(5)
    features = batch["input_feat"].reshape(len(SCENARIOS), 5, 40, 135)
    for index, scenario in enumerate(SCENARIOS):
        zeroed = np.zeros(135, bool)
        for start, end in SCENARIO_MASKS[scenario]:
            zeroed[start:end] = True
        assert (features[index][..., zeroed] == 0).all()
        assert (features[index][..., ~zeroed] != 0).all()
        assert torch.equal(features[index][..., ~zeroed], features[-1][..., ~zeroed])
    assert batch["gt_positions"].shape == (15, 40, 22, 3)
    # A window never straddles two clips: its ground truth is one continuous motion.
    assert torch.equal(batch["gt_betas"][:, 0], batch["gt_betas"][:, -1])

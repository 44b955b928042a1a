"""The official training objective: weighted L1 terms on rotations, head-anchored joints, smoothness, shape.

Weights and terms follow HMD-Poser's model/loss.py and options/train_config.yaml; the shape term only
asks the predicted betas to be constant over a clip (the official code never compares them with the
ground truth), and the joint term compares head-anchored positions.
"""

from __future__ import annotations

import dataclasses

import torch
import torch.nn.functional as F

from .kinematics import OpenBody, anchor_to_head, matrix_to_sixd


@dataclasses.dataclass(frozen=True)
class LossWeights:
    root_orientation: float = 1.0
    local_pose: float = 5.0
    global_pose: float = 1.0
    joint_position: float = 1.0
    smooth: float = 0.5
    shape: float = 0.1


def second_difference(x: torch.Tensor) -> torch.Tensor:
    """Per-frame acceleration along time (dim 1), unscaled as in the official loss."""
    return x[:, :-2] - 2 * x[:, 1:-1] + x[:, 2:]


def pose_loss(
    body: OpenBody, pose6d: torch.Tensor, betas: torch.Tensor, batch: dict, weights: LossWeights
) -> tuple[torch.Tensor, dict[str, float]]:
    """pose6d [B, T, 132], betas [B, T, 16] against a batch from WindowSampler; returns total and terms."""
    _, glob, joints = body.pose(pose6d, betas)
    global6d = matrix_to_sixd(glob).reshape(*pose6d.shape)
    gt_joints = batch["gt_positions"]
    anchored = anchor_to_head(joints, gt_joints)
    terms = {
        "root_orientation": F.l1_loss(pose6d[..., :6], batch["gt_local_pose"][..., :6]),
        "local_pose": F.l1_loss(pose6d[..., 6:], batch["gt_local_pose"][..., 6:]),
        "global_pose": F.l1_loss(global6d, batch["gt_global_pose"]),
        "joint_position": F.l1_loss(anchored, gt_joints),
        "smooth": F.l1_loss(second_difference(anchored), second_difference(gt_joints)),
        "shape": F.l1_loss(betas, betas.mean(dim=1, keepdim=True).expand_as(betas)),
    }
    total = sum(getattr(weights, name) * value for name, value in terms.items())
    return total, {name: float(value.detach()) for name, value in terms.items()}

"""Differentiable forward kinematics on the open body (`body.npz`, `hmdposer-body/1`) and 6D rotations.

Same conventions as tools/motion/skeleton.py and human_body_prior: G_i = G_parent L_i,
J_i = G_parent (rest_i - rest_parent) + J_parent; the root sits at rest_0 (no translation),
because training and evaluation compare head-anchored positions, as the official code does.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

HEAD_JOINT = 15
BODY_FORMAT = "hmdposer-body/1"


def sixd_to_matrix(sixd: torch.Tensor) -> torch.Tensor:
    """[..., 6] (first two columns) -> [..., 3, 3] by Gram-Schmidt, as the Rust runtime does.

    The official sixd2matrot only stacks the raw columns; orthonormalising here keeps training,
    evaluation and serving on the same rotation for a not-quite-orthonormal network output.
    """
    a, b = sixd[..., 0:3], sixd[..., 3:6]
    x = a / a.norm(dim=-1, keepdim=True).clamp_min(1e-8)
    b = b - (x * b).sum(dim=-1, keepdim=True) * x
    y = b / b.norm(dim=-1, keepdim=True).clamp_min(1e-8)
    z = torch.cross(x, y, dim=-1)
    return torch.stack([x, y, z], dim=-1)


def matrix_to_sixd(mats: torch.Tensor) -> torch.Tensor:
    """[..., 3, 3] -> [..., 6]: first column then second column."""
    return torch.cat([mats[..., :, 0], mats[..., :, 1]], dim=-1)


class OpenBody:
    """Rest joints linear in betas plus the kinematic tree, as torch tensors."""

    def __init__(self, path: Path):
        with np.load(path) as data:
            fmt = data["format"].tobytes().decode("utf-8")
            if fmt != BODY_FORMAT:
                raise ValueError(f"{path}: body format {fmt!r}, expected {BODY_FORMAT!r}")
            self.parents = [int(p) for p in data["parents"]]
            self.template = torch.tensor(data["joints_template"], dtype=torch.float32)
            self.shapedirs = torch.tensor(data["joint_shapedirs"], dtype=torch.float32)
        if self.parents[0] >= 0 or any(p >= j for j, p in enumerate(self.parents) if j > 0):
            raise ValueError(f"{path}: parents must list the root first and every parent before its child")

    def rest_joints(self, betas: torch.Tensor) -> torch.Tensor:
        """betas [..., 16] -> rest joints [..., 22, 3] (y-up T-pose frame)."""
        return self.template + torch.einsum("jck,...k->...jc", self.shapedirs, betas)

    def forward(self, local: torch.Tensor, betas: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Local rotations [..., 22, 3, 3] and betas [..., 16] -> global rotations, joints [..., 22, 3]."""
        rest = self.rest_joints(betas)
        glob = [local[..., 0, :, :]]
        joints = [rest[..., 0, :]]
        for joint in range(1, len(self.parents)):
            parent = self.parents[joint]
            glob.append(glob[parent] @ local[..., joint, :, :])
            offset = (rest[..., joint, :] - rest[..., parent, :]).unsqueeze(-1)
            joints.append(joints[parent] + (glob[parent] @ offset).squeeze(-1))
        return torch.stack(glob, dim=-3), torch.stack(joints, dim=-2)

    def pose(self, pose6d: torch.Tensor, betas: torch.Tensor):
        """Network outputs pose6d [..., 132], betas [..., 16] -> local, global matrices and joints."""
        local = sixd_to_matrix(pose6d.reshape(*pose6d.shape[:-1], len(self.parents), 6))
        glob, joints = self.forward(local, betas)
        return local, glob, joints


def anchor_to_head(pred_joints: torch.Tensor, gt_joints: torch.Tensor) -> torch.Tensor:
    """Shift predicted joints so the predicted head equals the ground-truth head (official protocol)."""
    return pred_joints - pred_joints[..., HEAD_JOINT : HEAD_JOINT + 1, :] + gt_joints[..., HEAD_JOINT : HEAD_JOINT + 1, :]

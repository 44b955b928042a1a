"""The open body's rest skeleton and forward kinematics (SMPL / human_body_prior convention).

Globals compose as G_i = G_parent @ L_i; joints as J_i = G_parent (rest_i - rest_parent) + J_parent,
with the root joint at rest_0 + trans.
"""

from __future__ import annotations

import json
import pathlib

import numpy as np
from scipy.spatial.transform import Rotation

REPO = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_BODY = REPO / "models" / "default" / "body.npz"
NUM_JOINTS = 22
NUM_BETAS = 16

# Stands the y-up body upright in the z-up world (AMASS root orientations include it).
R_UP = Rotation.from_euler("x", 90, degrees=True).as_matrix()


class Body:
    """Rest joints as a linear function of betas, plus parents."""

    def __init__(self, path: pathlib.Path = DEFAULT_BODY):
        with np.load(path) as data:
            fmt = data["format"].tobytes().decode("utf-8")
            if fmt != "hmdposer-body/1":
                raise ValueError(f"{path}: format {fmt!r}, expected 'hmdposer-body/1'")
            self.parents = data["parents"].astype(np.int64)
            self.joints_template = data["joints_template"]
            self.joint_shapedirs = data["joint_shapedirs"]
            self.provenance = json.loads(data["provenance"].tobytes().decode("utf-8"))

    def rest_joints(self, betas: np.ndarray) -> np.ndarray:
        """[22, 3] rest joints (y-up T-pose frame) for betas [16]."""
        return self.joints_template + self.joint_shapedirs @ np.asarray(betas, dtype=np.float64)

    def phenotype(self, betas: np.ndarray) -> dict[str, float]:
        """Anny phenotype that approximately produces these betas (documented affine map)."""
        fit = self.provenance["phenotype_from_betas"]
        a = np.asarray(fit["A"])
        values = np.clip(a @ np.append(betas, 1.0), 0.0, 1.0)
        return dict(zip(self.provenance["phenotype_labels"], values.tolist()))


def local_to_global(local: np.ndarray, parents: np.ndarray) -> np.ndarray:
    """Local rotation matrices [T, 22, 3, 3] -> global ones."""
    out = np.empty_like(local)
    for joint, parent in enumerate(parents):
        out[:, joint] = local[:, joint] if parent < 0 else out[:, parent] @ local[:, joint]
    return out


def global_to_local(glob: np.ndarray, parents: np.ndarray) -> np.ndarray:
    out = np.empty_like(glob)
    for joint, parent in enumerate(parents):
        if parent < 0:
            out[:, joint] = glob[:, joint]
        else:
            out[:, joint] = np.swapaxes(glob[:, parent], -1, -2) @ glob[:, joint]
    return out


def forward_kinematics(glob: np.ndarray, rest: np.ndarray, parents: np.ndarray,
                       trans: np.ndarray) -> np.ndarray:
    """Joint positions [T, 22, 3] from global rotations, rest joints [22, 3] and trans [T, 3]."""
    joints = np.empty(glob.shape[:2] + (3,))
    joints[:, 0] = rest[0] + trans
    for joint in range(1, len(parents)):
        parent = parents[joint]
        joints[:, joint] = joints[:, parent] + glob[:, parent] @ (rest[joint] - rest[parent])
    return joints


def matrices_to_axis_angle(mats: np.ndarray) -> np.ndarray:
    """[T, 22, 3, 3] -> [T, 66] (AMASS poses[:, :66] layout)."""
    t = mats.shape[0]
    return Rotation.from_matrix(mats.reshape(-1, 3, 3)).as_rotvec().reshape(t, -1)


def axis_angle_to_matrices(poses: np.ndarray) -> np.ndarray:
    t = poses.shape[0]
    return Rotation.from_rotvec(poses.reshape(-1, 3)).as_matrix().reshape(t, -1, 3, 3)


def to_6d(mats: np.ndarray) -> np.ndarray:
    """The official 6D form: first column then second column of each matrix."""
    return np.concatenate([mats[..., :, 0], mats[..., :, 1]], axis=-1)

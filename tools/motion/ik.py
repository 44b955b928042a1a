"""Analytic inverse kinematics for the generator: bone frames from a direction and a pole,
and the two-bone (hip-knee-ankle, shoulder-elbow-wrist) solve. All arrays are batched [T, ...].
"""

from __future__ import annotations

import numpy as np


def normalize(v: np.ndarray) -> np.ndarray:
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-12)


def frame(direction: np.ndarray, pole: np.ndarray) -> np.ndarray:
    """Orthonormal columns [d, p_perp, d x p_perp] ([..., 3, 3]) from a direction and a pole."""
    d = normalize(direction)
    p = pole - np.sum(pole * d, axis=-1, keepdims=True) * d
    p = normalize(p)
    return np.stack([d, p, np.cross(d, p)], axis=-1)


def bone_rotation(rest_dir, rest_pole, world_dir, world_pole) -> np.ndarray:
    """Global rotation taking the rest bone (direction and pole, body frame) onto the world ones."""
    rest = frame(np.broadcast_to(rest_dir, np.shape(world_dir)),
                 np.broadcast_to(rest_pole, np.shape(world_dir)))
    return frame(world_dir, world_pole) @ np.swapaxes(rest, -1, -2)


def two_bone(root: np.ndarray, target: np.ndarray, pole: np.ndarray, upper: float,
             lower: float, max_reach: float = 0.999):
    """Middle joint, reached end and hinge normal u x v for a two-bone chain (u: root to target,
    v: the side the middle joint bends toward, from `pole`).

    Out-of-reach targets are pulled toward the root (the chain ends short, never past them).
    Both bones take their twist from the one hinge normal, so the middle joint is a pure hinge
    and cannot flip when the lower bone swings past the pole.
    """
    offset = target - root
    dist = np.linalg.norm(offset, axis=-1, keepdims=True)
    u = offset / np.maximum(dist, 1e-12)
    dist = np.clip(dist, abs(upper - lower) + 1e-4, max_reach * (upper + lower))
    cos_a = np.clip((upper**2 + dist**2 - lower**2) / (2.0 * upper * dist), -1.0, 1.0)
    v = normalize(pole - np.sum(pole * u, axis=-1, keepdims=True) * u)
    middle = root + upper * (cos_a * u + np.sqrt(1.0 - cos_a**2) * v)
    end = root + dist * u
    return middle, end, normalize(np.cross(u, v))


def hinge_pole(normal: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """Pole for `bone_rotation` so that the bone frame's third axis is the hinge normal."""
    return np.cross(normal, direction)


def rot_x(angle):
    c, s = np.cos(angle), np.sin(angle)
    z, o = np.zeros_like(c), np.ones_like(c)
    return np.stack([np.stack([o, z, z], -1), np.stack([z, c, -s], -1), np.stack([z, s, c], -1)], -2)


def rot_y(angle):
    c, s = np.cos(angle), np.sin(angle)
    z, o = np.zeros_like(c), np.ones_like(c)
    return np.stack([np.stack([c, z, s], -1), np.stack([z, o, z], -1), np.stack([-s, z, c], -1)], -2)


def rot_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    z, o = np.zeros_like(c), np.ones_like(c)
    return np.stack([np.stack([c, -s, z], -1), np.stack([s, c, z], -1), np.stack([z, z, o], -1)], -2)

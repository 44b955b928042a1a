"""Training/evaluation data in the `hmdposer-dataset/1` npz format (docs/datasets.md) and scenario masks.

Each sample is seen in all three scenarios, as the official dataloader stacks them; windows are
drawn uniformly over every valid start of every clip.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import torch

from .features import SCENARIO_MASKS

DATASET_FORMAT = "hmdposer-dataset/1"
SAMPLE_KEYS = ("input_feat", "gt_local_pose", "gt_global_pose", "gt_positions", "gt_betas")
SCENARIOS = tuple(SCENARIO_MASKS)


class DatasetError(ValueError):
    """A dataset file that is not `hmdposer-dataset/1` or is internally inconsistent."""


@dataclasses.dataclass
class Split:
    """All samples of one split, concatenated, with clip boundaries."""

    arrays: dict[str, torch.Tensor]
    offsets: np.ndarray  # sample offsets, [N + 1]
    names: list[str]
    meta: dict

    @property
    def num_samples(self) -> int:
        return int(self.offsets[-1])

    def clip(self, index: int) -> dict[str, torch.Tensor]:
        start, end = int(self.offsets[index]), int(self.offsets[index + 1])
        return {key: value[start:end] for key, value in self.arrays.items()}


def load_split(path: Path) -> Split:
    path = Path(path)
    with np.load(path) as data:
        fmt = data["format"].tobytes().decode("utf-8") if "format" in data else None
        if fmt != DATASET_FORMAT:
            raise DatasetError(f"{path}: format {fmt!r}, expected {DATASET_FORMAT!r}")
        missing = [key for key in SAMPLE_KEYS + ("sample_offsets", "names", "meta") if key not in data]
        if missing:
            raise DatasetError(f"{path}: missing arrays {missing}")
        arrays = {key: torch.from_numpy(np.ascontiguousarray(data[key], dtype=np.float32)) for key in SAMPLE_KEYS}
        offsets = data["sample_offsets"].astype(np.int64)
        names = [str(n) for n in data["names"]]
        meta = json.loads(data["meta"].tobytes().decode("utf-8"))
    for key, value in arrays.items():
        if value.shape[0] != offsets[-1]:
            raise DatasetError(f"{path}: '{key}' has {value.shape[0]} samples, sample_offsets end at {offsets[-1]}")
        if not torch.isfinite(value).all():
            raise DatasetError(f"{path}: '{key}' holds non-finite values")
    return Split(arrays, offsets, names, meta)


def mask_scenario(features: torch.Tensor, scenario: str) -> torch.Tensor:
    """A copy with the absent sensors' ranges zeroed (official dataloader masks)."""
    masked = features.clone()
    for start, end in SCENARIO_MASKS[scenario]:
        masked[..., start:end] = 0.0
    return masked


class WindowSampler:
    """Random fixed-length windows, each returned in all scenarios (batch grows x3)."""

    def __init__(self, split: Split, window: int, generator: np.random.Generator):
        lengths = np.diff(split.offsets)
        usable = np.flatnonzero(lengths >= window)
        if usable.size == 0:
            raise DatasetError(f"no clip has {window} samples")
        # Every valid start of every usable clip, as absolute sample indices.
        self.starts = np.concatenate([np.arange(split.offsets[i], split.offsets[i + 1] - window + 1) for i in usable])
        self.split, self.window, self.generator = split, window, generator

    @property
    def windows_per_epoch(self) -> int:
        """Non-overlapping windows in the split: what one pass over the data amounts to."""
        return max(1, self.split.num_samples // self.window)

    def batch(self, size: int) -> dict[str, torch.Tensor]:
        starts = self.generator.choice(self.starts, size=size)
        index = torch.from_numpy(starts[:, None] + np.arange(self.window)[None, :])
        out = {key: value[index] for key, value in self.split.arrays.items()}
        out["input_feat"] = torch.cat([mask_scenario(out["input_feat"], s) for s in SCENARIOS])
        for key in SAMPLE_KEYS[1:]:
            out[key] = out[key].repeat(len(SCENARIOS), *([1] * (out[key].dim() - 1)))
        return out

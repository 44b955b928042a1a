"""Architecture hyper-parameters of the network and their recovery from a checkpoint's shapes."""

from __future__ import annotations

import dataclasses
import re
from typing import Mapping

import torch


@dataclasses.dataclass(frozen=True)
class ModelConfig:
    hidden_size: int = 256
    num_layers: int = 3
    nhead: int = 8
    block_num: int = 2
    dim_feedforward: int = 2048
    head_hidden: int = 256

    def __post_init__(self) -> None:
        # The per-part embeddings split the hidden size in quarters (hands/head) and in
        # two halves plus a 16-wide acceleration slot (legs/pelvis).
        if self.hidden_size % 4 != 0 or self.hidden_size <= 16 or (self.hidden_size - 16) % 2 != 0:
            raise ValueError(f"hidden_size {self.hidden_size} must be a multiple of 4 and > 16")
        if self.hidden_size % self.nhead != 0:
            raise ValueError(f"hidden_size {self.hidden_size} is not divisible by nhead {self.nhead}")
        for field in ("num_layers", "nhead", "block_num", "dim_feedforward", "head_hidden"):
            if getattr(self, field) < 1:
                raise ValueError(f"{field} must be >= 1, got {getattr(self, field)}")

    def to_json(self) -> dict:
        return dataclasses.asdict(self)


OFFICIAL = ModelConfig()
# Golden-fixture size for the Rust runtime: the same graph, small enough to commit.
TINY = ModelConfig(hidden_size=32, num_layers=1, nhead=4, block_num=2, dim_feedforward=64, head_hidden=32)


class ConfigInferenceError(ValueError):
    """The state_dict does not have the official key layout, so no config can be read from it."""


def _count_indices(keys, pattern: str) -> int:
    regex = re.compile(pattern)
    found = {int(m.group(1)) for k in keys if (m := regex.fullmatch(k))}
    if not found:
        return 0
    if found != set(range(max(found) + 1)):
        raise ConfigInferenceError(f"non-contiguous indices for pattern {pattern}: {sorted(found)}")
    return len(found)


def infer_config(state_dict: Mapping[str, torch.Tensor], nhead: int = OFFICIAL.nhead) -> ModelConfig:
    """Read hidden size, depth and widths from tensor shapes.

    The number of attention heads leaves no trace in the shapes, so it is an argument
    (official value 8).
    """

    def shape_of(key: str) -> tuple:
        if key not in state_dict:
            raise ConfigInferenceError(f"missing key '{key}': not an HMD_imu_HME_Universe state_dict")
        return tuple(state_dict[key].shape)

    keys = list(state_dict.keys())
    (hidden,) = shape_of("backbone.norm.weight")
    block_num = _count_indices(keys, r"backbone\.time_encoder\.(\d+)\.0\.bias_ih_l0")
    num_layers = _count_indices(keys, r"backbone\.spatial_encoder\.0\.layers\.(\d+)\.linear1\.weight")
    if block_num == 0 or num_layers == 0:
        raise ConfigInferenceError(
            f"found {block_num} LSTM blocks and {num_layers} transformer layers; expected at least one of each"
        )
    dim_feedforward = shape_of("backbone.spatial_encoder.0.layers.0.linear1.weight")[0]
    head_hidden = shape_of("pose_est.0.weight")[0]
    if shape_of("backbone.time_encoder.0.0.weight_hh_l0_v") != (4 * hidden, hidden):
        raise ConfigInferenceError("LSTM weight_hh_l0_v shape does not match the LayerNorm width")
    try:
        return ModelConfig(hidden, num_layers, nhead, block_num, dim_feedforward, head_hidden)
    except ValueError as err:
        raise ConfigInferenceError(str(err)) from err

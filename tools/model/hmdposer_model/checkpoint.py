"""Loading official-layout checkpoints ({'state_dict': ...} or a bare state_dict) into the network."""

from __future__ import annotations

from pathlib import Path

import torch

from .config import OFFICIAL, infer_config
from .manifest import sha256_file
from .network import HMDPoserNet


class CheckpointError(ValueError):
    """The file is not a usable HMD_imu_HME_Universe checkpoint."""


def load_state_dict(path: Path) -> dict:
    try:
        payload = torch.load(str(path), map_location="cpu", weights_only=True)
    except Exception as err:  # torch raises several unrelated types for bad files
        raise CheckpointError(f"cannot load checkpoint {path}: {err}") from err
    if isinstance(payload, dict) and isinstance(payload.get("state_dict"), dict):
        payload = payload["state_dict"]
    if not isinstance(payload, dict) or not all(isinstance(v, torch.Tensor) for v in payload.values()):
        raise CheckpointError(f"{path} holds neither a state_dict nor a dict with a 'state_dict' entry")
    return payload


def model_from_state_dict(state_dict: dict, nhead: int = OFFICIAL.nhead) -> HMDPoserNet:
    """Build the network with the config the shapes imply and load strictly."""
    config = infer_config(state_dict, nhead=nhead)
    model = HMDPoserNet(config)
    try:
        model.load_state_dict(state_dict, strict=True)
    except RuntimeError as err:
        raise CheckpointError(f"state_dict does not match the inferred config {config}: {err}") from err
    return model.eval()


def load_checkpoint(path: Path, nhead: int = OFFICIAL.nhead) -> tuple[HMDPoserNet, str]:
    """The loaded network and the checkpoint's sha256."""
    path = Path(path)
    return model_from_state_dict(load_state_dict(path), nhead=nhead), sha256_file(path)

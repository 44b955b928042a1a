"""PyTorch twin of the official HMD-Poser network plus the tools that turn it into a model directory.

The module layout (attribute names, shapes) matches Pico-AI-Team/HMD-Poser `HMD_imu_HME_Universe`
so that official checkpoints load with strict=True; the code itself is an independent rewrite.
"""

from .config import OFFICIAL, TINY, ModelConfig, infer_config
from .network import HMDPoserNet, PART_NAMES, NUM_PARTS
from .features import FEATURE_SLICES, SCENARIO_MASKS, synthetic_features
from .manifest import ManifestError, sha256_file, verify_model_dir
from .export import export_model_dir, fold_weight_norm

__all__ = [
    "OFFICIAL",
    "TINY",
    "ModelConfig",
    "infer_config",
    "HMDPoserNet",
    "PART_NAMES",
    "NUM_PARTS",
    "FEATURE_SLICES",
    "SCENARIO_MASKS",
    "synthetic_features",
    "ManifestError",
    "sha256_file",
    "verify_model_dir",
    "export_model_dir",
    "fold_weight_norm",
]

"""weights.npz of a model directory ("hmdposer-weights/1"): the network's plain float32 weights.

The native Rust engine cannot read weights out of model.onnx (constant-folded, renamed and, for
the LSTMs, re-ordered by the exporter), so the directory also carries the tensors themselves:

- one entry per parameter of `fold_weight_norm(model)`, named as its `state_dict()` names it, so
  the weight-norm LSTMs appear as plain `weight_ih_l0 [4H, H]`, `weight_hh_l0 [4H, H]`,
  `bias_ih_l0 [4H]`, `bias_hh_l0 [4H]` (PyTorch gate order i, f, g, o);
- float32, C-contiguous, matrices [out, in] as PyTorch stores them;
- written by `np.savez` (ZIP_STORED, never compressed: the Rust reader reads stored entries only).

`weight_shapes` spells out the expected keys and shapes from the config alone, independent of the
PyTorch module tree, so that the file, the module tree and the docs can be checked against it.
"""

from __future__ import annotations

import io
import zipfile
from pathlib import Path
from typing import Mapping

import numpy as np

from .config import ModelConfig
from .network import BETAS_DIM, NUM_PARTS, PART_NAMES, PART_SLICES, POSE_DIM, _embedding_widths

LAYOUT = "hmdposer-weights/1"
WEIGHTS_FILE = "weights.npz"


class WeightsError(ValueError):
    """A weights file (or dict) that does not have the hmdposer-weights/1 keys, shapes or encoding."""


def weight_shapes(config: ModelConfig) -> dict[str, tuple[int, ...]]:
    """Every key of hmdposer-weights/1 with its shape, in state_dict order."""
    h, gates = config.hidden_size, 4 * config.hidden_size
    shapes: dict[str, tuple[int, ...]] = {}
    for part in PART_NAMES:
        for i, ((start, end), width) in enumerate(zip(PART_SLICES[part], _embedding_widths(part, h))):
            shapes[f"backbone.{part}_linear_embeddings.{i}.0.weight"] = (width, end - start)
            shapes[f"backbone.{part}_linear_embeddings.{i}.0.bias"] = (width,)
    shapes["backbone.norm.weight"] = (h,)
    shapes["backbone.norm.bias"] = (h,)
    for b in range(config.block_num):
        for p in range(NUM_PARTS):
            prefix = f"backbone.time_encoder.{b}.{p}"
            shapes[f"{prefix}.weight_ih_l0"] = (gates, h)
            shapes[f"{prefix}.weight_hh_l0"] = (gates, h)
            shapes[f"{prefix}.bias_ih_l0"] = (gates,)
            shapes[f"{prefix}.bias_hh_l0"] = (gates,)
    for b in range(config.block_num):
        for layer in range(config.num_layers):
            prefix = f"backbone.spatial_encoder.{b}.layers.{layer}"
            shapes[f"{prefix}.self_attn.in_proj_weight"] = (3 * h, h)
            shapes[f"{prefix}.self_attn.in_proj_bias"] = (3 * h,)
            shapes[f"{prefix}.self_attn.out_proj.weight"] = (h, h)
            shapes[f"{prefix}.self_attn.out_proj.bias"] = (h,)
            shapes[f"{prefix}.linear1.weight"] = (config.dim_feedforward, h)
            shapes[f"{prefix}.linear1.bias"] = (config.dim_feedforward,)
            shapes[f"{prefix}.linear2.weight"] = (h, config.dim_feedforward)
            shapes[f"{prefix}.linear2.bias"] = (h,)
            for norm in ("norm1", "norm2"):
                shapes[f"{prefix}.{norm}.weight"] = (h,)
                shapes[f"{prefix}.{norm}.bias"] = (h,)
    flat = h * NUM_PARTS
    for head, out in (("pose_est", POSE_DIM), ("shape_est", BETAS_DIM)):
        shapes[f"{head}.0.weight"] = (config.head_hidden, flat)
        shapes[f"{head}.0.bias"] = (config.head_hidden,)
        shapes[f"{head}.2.weight"] = (out, config.head_hidden)
        shapes[f"{head}.2.bias"] = (out,)
    return shapes


def model_weights(model) -> dict[str, np.ndarray]:
    """The hmdposer-weights/1 arrays of an HMDPoserNet (weight norm folded), parameters only.

    state_dict() would also carry buffers; the network has none today, but a buffer is not a
    weight the engine multiplies by, so anything that is not a parameter is left out.
    """
    import torch  # the reader side (reference, verification) needs numpy only

    from .export import fold_weight_norm

    folded = fold_weight_norm(model)
    parameters = {name for name, _ in folded.named_parameters()}
    with torch.no_grad():
        return {
            name: np.ascontiguousarray(tensor.detach().cpu().numpy(), dtype=np.float32)
            for name, tensor in folded.state_dict().items()
            if name in parameters
        }


def check_weights(weights: Mapping[str, np.ndarray], config: ModelConfig) -> None:
    """Raise WeightsError unless the keys, shapes and dtype are exactly those of the config."""
    want = weight_shapes(config)
    missing = [k for k in want if k not in weights]
    extra = [k for k in weights if k not in want]
    if missing or extra:
        raise WeightsError(f"keys differ from {LAYOUT} for {config.to_json()}: missing {missing[:5]}, unexpected {extra[:5]}")
    for key, shape in want.items():
        array = weights[key]
        if array.shape != shape or array.dtype != np.float32:
            raise WeightsError(f"'{key}' is {array.dtype}{list(array.shape)}, expected float32{list(shape)}")


def encode_weights(weights: Mapping[str, np.ndarray]) -> bytes:
    """The weights.npz bytes: np.savez, uncompressed, entries in the given (state_dict) order."""
    buffer = io.BytesIO()
    np.savez(buffer, **{k: np.ascontiguousarray(v, dtype=np.float32) for k, v in weights.items()})
    return buffer.getvalue()


def decode_weights(data: bytes | Path) -> dict[str, np.ndarray]:
    """Read a weights.npz (bytes or path), refusing compressed entries and non-float32 arrays."""
    source = io.BytesIO(data) if isinstance(data, (bytes, bytearray)) else Path(data)
    try:
        with zipfile.ZipFile(source) as archive:
            compressed = [i.filename for i in archive.infolist() if i.compress_type != zipfile.ZIP_STORED]
        if isinstance(source, io.BytesIO):
            source.seek(0)
        with np.load(source, allow_pickle=False) as npz:
            weights = {key: npz[key] for key in npz.files}
    except (OSError, ValueError, zipfile.BadZipFile) as err:
        raise WeightsError(f"cannot read weights: {err}") from err
    if compressed:
        raise WeightsError(f"compressed entries {compressed[:3]}: the native reader reads stored entries only")
    for key, array in weights.items():
        if array.dtype != np.float32 or not array.flags.c_contiguous:
            raise WeightsError(f"'{key}' is {array.dtype} (C-contiguous {array.flags.c_contiguous}), expected float32 C order")
    return weights


def load_weights(path: Path) -> dict[str, np.ndarray]:
    return decode_weights(Path(path))

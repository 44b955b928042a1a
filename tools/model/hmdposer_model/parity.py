"""Chunked streaming comparisons between model.onnx, the PyTorch network and the numpy reference.

Each runner maps (features, h0, c0) -> (pose6d, betas, hn, cn) for one call; `stream` feeds a
sequence through one in chunks, carrying the state, exactly as the server does.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable, Mapping, Optional, Sequence

import numpy as np

from .config import ModelConfig
from .features import SCENARIO_MASKS, synthetic_features
from .network import NUM_PARTS
from . import reference_numpy

OUTPUTS = ("pose6d", "betas", "hn", "cn")
TOLERANCE = 1e-5
# Mixed lengths, single frames included: 1 + 4 + 16 + 3 + 1 + 7 = 32 frames in six calls.
CHUNKS = (1, 4, 16, 3, 1, 7)

Runner = Callable[[np.ndarray, np.ndarray, np.ndarray], tuple]


def onnx_runner(onnx_path: Path) -> Runner:
    import onnxruntime as ort

    session = ort.InferenceSession(str(onnx_path), providers=["CPUExecutionProvider"])
    return lambda x, h, c: tuple(session.run(None, {"features": x, "h0": h, "c0": c}))


def numpy_runner(weights: Mapping[str, np.ndarray], config: ModelConfig) -> Runner:
    return lambda x, h, c: reference_numpy.step(weights, config, x, h, c)


def torch_runner(model) -> Runner:
    import torch

    def run(x, h, c):
        with torch.no_grad():
            out = model(torch.from_numpy(x), torch.from_numpy(h), torch.from_numpy(c))
        return tuple(t.numpy() for t in out)

    return run


def stream(run: Runner, features: np.ndarray, h0: np.ndarray, c0: np.ndarray, chunks: Sequence[int]) -> tuple:
    """The concatenated pose6d/betas of all calls and the state after the last one."""
    if sum(chunks) != features.shape[1]:
        raise ValueError(f"chunks {list(chunks)} do not add up to {features.shape[1]} frames")
    h, c, poses, betas, start = h0, c0, [], [], 0
    for size in chunks:
        pose, beta, h, c = run(np.ascontiguousarray(features[:, start : start + size]), h, c)
        poses.append(pose)
        betas.append(beta)
        start += size
    return np.concatenate(poses, axis=1), np.concatenate(betas, axis=1), h, c


def parity_inputs(config: ModelConfig, seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One row per scenario of realistic motion, and a random (non-zero) initial state."""
    rng = np.random.default_rng(seed)
    frames = sum(CHUNKS)
    features = np.concatenate([synthetic_features(rng, 1, frames, s) for s in sorted(SCENARIO_MASKS)], axis=0)
    shape = (features.shape[0], config.block_num * NUM_PARTS, config.hidden_size)
    # A non-zero start state exercises the h0/c0 inputs of the first call too.
    h0 = rng.uniform(-0.5, 0.5, shape).astype(np.float32)
    c0 = rng.uniform(-0.5, 0.5, shape).astype(np.float32)
    return features, h0, c0


def max_abs_diffs(got: Sequence[np.ndarray], want: Sequence[np.ndarray]) -> dict[str, float]:
    return {name: float(np.abs(g.astype(np.float64) - w).max()) for name, g, w in zip(OUTPUTS, got, want)}


def compare_to_onnx(
    onnx_path: Path,
    config: ModelConfig,
    weights: Optional[Mapping[str, np.ndarray]] = None,
    model=None,
    seed: int = 0,
    chunks: Sequence[int] = CHUNKS,
) -> dict[str, dict[str, float]]:
    """Max abs diffs per output of the numpy reference (weights) and/or PyTorch (model) vs the ONNX."""
    features, h0, c0 = parity_inputs(config, seed)
    want = stream(onnx_runner(onnx_path), features, h0, c0, chunks)
    result = {}
    if weights is not None:
        result["numpy"] = max_abs_diffs(stream(numpy_runner(weights, config), features, h0, c0, chunks), want)
    if model is not None:
        result["torch"] = max_abs_diffs(stream(torch_runner(model), features, h0, c0, chunks), want)
    # A reference that does not move proves nothing.
    if float(want[0].std()) < 1e-3 or float(np.abs(want[3]).max()) < 1e-3:
        raise ValueError(f"{onnx_path}: ONNX outputs are nearly constant; the comparison would prove nothing")
    return result

"""The streaming step in plain numpy, from the arrays of weights.npz alone.

This is the executable description of what the native Rust engine computes (model.onnx remains
the reference graph for tract and onnxruntime); the tests hold it to onnxruntime within 1e-5.
No torch: every operation is spelled out, in the order the network applies it.

Shapes: B batch, T frames, H hidden size, S = 8 * block_num LSTMs, k = block * 8 + part.

1. Embedding, per part token (official order, `PART_SLICES`): each feature slice goes through its
   own Linear + LeakyReLU(0.01); the pieces are concatenated to H and normalised by the one shared
   LayerNorm `backbone.norm` (eps 1e-6).
2. Per block: LSTM k runs over the T frames of its part from (h0[:, k], c0[:, k]) with gates
   z = x W_ih^T + b_ih + h W_hh^T + b_hh split in PyTorch order i, f, g, o:
   c' = sigmoid(f) c + sigmoid(i) tanh(g), h' = sigmoid(o) tanh(c'). Its outputs h' become the
   tokens; its last (h', c') is hn[:, k], cn[:, k].
   Then num_layers post-norm TransformerEncoderLayers mix the 8 tokens of each frame (frames are
   independent, which is what makes streaming exact): x = LN1(x + MHA(x)); x = LN2(x + FFN(x)),
   FFN = linear2(relu(linear1(x))), LayerNorm eps 1e-5, no final encoder norm. MHA: q, k, v are
   the three H-row blocks of in_proj; nhead heads of H / nhead channels; softmax(q k^T / sqrt(d)) v
   over the 8 tokens; heads concatenated in order, then out_proj.
3. Heads on the 8 tokens flattened to 8H (token-major): pose_est / shape_est =
   Linear, LeakyReLU(0.01), Linear -> pose6d [B, T, 132], betas [B, T, 16].
"""

from __future__ import annotations

from typing import Mapping, Union

import numpy as np

from .config import ModelConfig
from .network import NUM_PARTS, PART_NAMES, PART_SLICES

Config = Union[ModelConfig, Mapping[str, int]]

LEAKY_SLOPE = 0.01
EMBED_NORM_EPS = 1e-6
TRANSFORMER_NORM_EPS = 1e-5


def _cfg(config: Config, field: str) -> int:
    return int(config[field] if isinstance(config, Mapping) else getattr(config, field))


def _linear(x: np.ndarray, weights: Mapping[str, np.ndarray], name: str, dtype) -> np.ndarray:
    # Weights are [out, in] (PyTorch layout), hence the transpose.
    return x @ weights[f"{name}.weight"].astype(dtype).T + weights[f"{name}.bias"].astype(dtype)


def _leaky_relu(x: np.ndarray) -> np.ndarray:
    return np.where(x >= 0, x, LEAKY_SLOPE * x)


def _layer_norm(x: np.ndarray, weights: Mapping[str, np.ndarray], name: str, eps: float, dtype) -> np.ndarray:
    mean = x.mean(axis=-1, keepdims=True)
    var = ((x - mean) ** 2).mean(axis=-1, keepdims=True)  # biased variance, as torch
    return (x - mean) / np.sqrt(var + eps) * weights[f"{name}.weight"].astype(dtype) + weights[f"{name}.bias"].astype(dtype)


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 1.0 / (1.0 + np.exp(-x))


def _lstm(x, h, c, weights, prefix, dtype):
    """x [B, T, H], h/c [B, H] -> outputs [B, T, H], last h, last c."""
    w_ih = weights[f"{prefix}.weight_ih_l0"].astype(dtype)
    w_hh = weights[f"{prefix}.weight_hh_l0"].astype(dtype)
    bias = weights[f"{prefix}.bias_ih_l0"].astype(dtype) + weights[f"{prefix}.bias_hh_l0"].astype(dtype)
    hidden = w_hh.shape[1]
    # The input projection has no recurrence, so it is done for all frames at once.
    projected = x @ w_ih.T + bias
    outputs = np.empty(x.shape[:2] + (hidden,), dtype)
    for t in range(x.shape[1]):
        z = projected[:, t] + h @ w_hh.T
        i, f, g, o = (z[:, n * hidden : (n + 1) * hidden] for n in range(4))
        c = _sigmoid(f) * c + _sigmoid(i) * np.tanh(g)
        h = _sigmoid(o) * np.tanh(c)
        outputs[:, t] = h
    return outputs, h, c


def _attention(x, weights, prefix, nhead, dtype):
    """x [N, 8, H] -> [N, 8, H]: self-attention among the 8 tokens of each of the N frames."""
    n, tokens, hidden = x.shape
    d = hidden // nhead
    qkv = x @ weights[f"{prefix}.in_proj_weight"].astype(dtype).T + weights[f"{prefix}.in_proj_bias"].astype(dtype)
    q, k, v = (qkv[..., j * hidden : (j + 1) * hidden].reshape(n, tokens, nhead, d).transpose(0, 2, 1, 3) for j in range(3))
    scores = q @ k.transpose(0, 1, 3, 2) / np.sqrt(d)  # [N, heads, 8, 8]
    scores = np.exp(scores - scores.max(axis=-1, keepdims=True))
    attended = (scores / scores.sum(axis=-1, keepdims=True)) @ v  # [N, heads, 8, d]
    merged = attended.transpose(0, 2, 1, 3).reshape(n, tokens, hidden)
    return _linear(merged, weights, f"{prefix}.out_proj", dtype)


def _encoder_layer(x, weights, prefix, nhead, dtype):
    x = _layer_norm(x + _attention(x, weights, f"{prefix}.self_attn", nhead, dtype), weights, f"{prefix}.norm1", TRANSFORMER_NORM_EPS, dtype)
    ffn = _linear(np.maximum(_linear(x, weights, f"{prefix}.linear1", dtype), 0.0), weights, f"{prefix}.linear2", dtype)
    return _layer_norm(x + ffn, weights, f"{prefix}.norm2", TRANSFORMER_NORM_EPS, dtype)


def embed(weights: Mapping[str, np.ndarray], features: np.ndarray, dtype=np.float64) -> np.ndarray:
    """[B, T, 135] -> [B, T, 8, H] normalised part tokens."""
    x = features.astype(dtype)
    tokens = []
    for part in PART_NAMES:
        pieces = [
            _leaky_relu(_linear(x[..., start:end], weights, f"backbone.{part}_linear_embeddings.{i}.0", dtype))
            for i, (start, end) in enumerate(PART_SLICES[part])
        ]
        tokens.append(_layer_norm(np.concatenate(pieces, axis=-1), weights, "backbone.norm", EMBED_NORM_EPS, dtype))
    return np.stack(tokens, axis=-2)


def step(
    weights: Mapping[str, np.ndarray],
    config: Config,
    features: np.ndarray,
    h0: np.ndarray,
    c0: np.ndarray,
    dtype=np.float64,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """One streaming call: features [B, T, 135], h0/c0 [B, S, H] -> pose6d, betas, hn, cn (float32).

    Computes in `dtype` (float64 by default, so the reference is not itself a source of float32
    rounding); the results are float32 like the ONNX outputs, ready to be fed back as h0/c0.
    """
    nhead, block_num, num_layers = (_cfg(config, f) for f in ("nhead", "block_num", "num_layers"))
    batch, time = features.shape[:2]
    tokens = embed(weights, features, dtype)
    hn, cn = np.empty(h0.shape, np.float32), np.empty(c0.shape, np.float32)
    for block in range(block_num):
        temporal = []
        for part in range(NUM_PARTS):
            k = block * NUM_PARTS + part
            out, h, c = _lstm(tokens[:, :, part], h0[:, k].astype(dtype), c0[:, k].astype(dtype), weights, f"backbone.time_encoder.{block}.{part}", dtype)
            temporal.append(out)
            hn[:, k], cn[:, k] = h, c
        # Time folds into the batch: attention never crosses frames.
        x = np.stack(temporal, axis=-2).reshape(batch * time, NUM_PARTS, -1)
        for layer in range(num_layers):
            x = _encoder_layer(x, weights, f"backbone.spatial_encoder.{block}.layers.{layer}", nhead, dtype)
        tokens = x.reshape(batch, time, NUM_PARTS, -1)
    flat = tokens.reshape(batch, time, -1)
    pose6d = _linear(_leaky_relu(_linear(flat, weights, "pose_est.0", dtype)), weights, "pose_est.2", dtype)
    betas = _linear(_leaky_relu(_linear(flat, weights, "shape_est.0", dtype)), weights, "shape_est.2", dtype)
    return pose6d.astype(np.float32), betas.astype(np.float32), hn, cn

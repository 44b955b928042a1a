"""Export of the streaming network to ONNX and assembly of a model directory (ONNX, weights, manifest)."""

from __future__ import annotations

import copy
import warnings
from pathlib import Path
from typing import Optional

import onnx
import torch

from .manifest import build_manifest, sha256_file, weights_entry, write_manifest
from .network import FEATURE_DIM, HMDPoserNet, PlainLSTM
from .weights import WEIGHTS_FILE, encode_weights, model_weights

INPUT_NAMES = ["features", "h0", "c0"]
OUTPUT_NAMES = ["pose6d", "betas", "hn", "cn"]
OPSET = 17


def fold_weight_norm(model: HMDPoserNet) -> HMDPoserNet:
    """A copy whose LSTMs hold w = g * v / ||v|| as plain matrices (what the ONNX file stores)."""
    folded = copy.deepcopy(model).eval()
    for block in folded.backbone.time_encoder:
        for part, lstm in enumerate(block):
            block[part] = PlainLSTM(lstm)
    return folded


def export_onnx(model: HMDPoserNet, path: Path) -> None:
    """Trace the streaming forward (TorchScript exporter) with symbolic batch and time."""
    folded = fold_weight_norm(model)
    hidden, num_lstm = model.config.hidden_size, model.num_lstm
    example = (torch.zeros(2, 3, FEATURE_DIM), torch.zeros(2, num_lstm, hidden), torch.zeros(2, num_lstm, hidden))
    batch_time = {0: "batch", 1: "time"}
    batch_only = {0: "batch"}
    fastpath = torch.backends.mha.get_fastpath_enabled()
    # The fused transformer kernel has no ONNX form; the composite path exports op by op.
    torch.backends.mha.set_fastpath_enabled(False)
    try:
        with torch.no_grad(), warnings.catch_warnings():
            # Aimed at LSTMs without state inputs; ours takes h0/c0, so any batch size is safe.
            warnings.filterwarnings("ignore", message="Exporting a model to ONNX with a batch_size other than 1")
            # MultiheadAttention's Python shape asserts; the shapes they test are fixed by the config.
            warnings.filterwarnings("ignore", category=torch.jit.TracerWarning)
            # Deliberately the TorchScript exporter: dynamo cannot export aten::lstm with a
            # symbolic time dimension (see docs/model-contract.md).
            warnings.filterwarnings("ignore", message="You are using the legacy TorchScript-based ONNX export")
            warnings.filterwarnings("ignore", category=DeprecationWarning, module=r"torch\.onnx")
            torch.onnx.export(
                folded,
                example,
                str(path),
                input_names=INPUT_NAMES,
                output_names=OUTPUT_NAMES,
                dynamic_axes={
                    "features": batch_time,
                    "h0": batch_only,
                    "c0": batch_only,
                    "pose6d": batch_time,
                    "betas": batch_time,
                    "hn": batch_only,
                    "cn": batch_only,
                },
                opset_version=OPSET,
                do_constant_folding=True,
                dynamo=False,
            )
    finally:
        torch.backends.mha.set_fastpath_enabled(fastpath)
    proto = onnx.load(str(path))
    _compact_names(proto.graph)
    onnx.checker.check_model(proto, full_check=True)
    onnx.save(proto, str(path))


def _compact_names(graph: onnx.GraphProto) -> None:
    """Replace the exporter's long scope-path names of nodes and intermediate values.

    They make up a fifth of a small model file and carry no meaning for the runtime;
    graph inputs, outputs and initialisers keep their names.
    """
    keep = {v.name for v in graph.input} | {v.name for v in graph.output} | {i.name for i in graph.initializer}
    renamed: dict[str, str] = {}
    for index, node in enumerate(graph.node):
        node.name = f"n{index}"
        for slot, name in enumerate(node.output):
            if name and name not in keep:
                renamed[name] = renamed.get(name, f"t{len(renamed)}")
                node.output[slot] = renamed[name]
    for node in graph.node:
        for slot, name in enumerate(node.input):
            if name in renamed:
                node.input[slot] = renamed[name]
    for info in graph.value_info:
        info.name = renamed.get(info.name, info.name)


def export_model_dir(
    model: HMDPoserNet,
    out_dir: Path,
    provenance: dict,
    body_model_kind: str,
    body_model_file: Optional[str] = None,
) -> dict:
    """Write model.onnx, weights.npz and manifest.json into out_dir; returns the manifest."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    onnx_path = out_dir / "model.onnx"
    export_onnx(model, onnx_path)
    # Folded by the same fold_weight_norm as the ONNX initialisers: the same float32 numbers.
    (out_dir / WEIGHTS_FILE).write_bytes(encode_weights(model_weights(model)))
    manifest = build_manifest(
        model.config,
        sha256_file(onnx_path),
        provenance,
        body_model_kind,
        body_model_file,
        weights=weights_entry(out_dir),
    )
    write_manifest(out_dir, manifest)
    return manifest

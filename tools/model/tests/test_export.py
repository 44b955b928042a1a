"""Export details: folded weight norm, graph signature, manifest checks, the committed fixture."""

from __future__ import annotations

import json
import shutil
import warnings
from pathlib import Path

import numpy as np
import onnx
import onnxruntime as ort
import pytest
import torch

from hmdposer_model import ManifestError, fold_weight_norm, sha256_file, verify_model_dir
from hmdposer_model.manifest import FORMAT

FIXTURE = Path(__file__).resolve().parents[3] / "tests" / "fixtures" / "model-tiny"


def test_folded_weights_equal_torch_weight_norm(small_model):
    source = small_model.backbone.time_encoder[1][3]
    folded = fold_weight_norm(small_model).backbone.time_encoder[1][3]
    reference = torch.nn.LSTM(source.hidden, source.hidden, 1, batch_first=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FutureWarning)
        reference = torch.nn.utils.weight_norm(reference, "weight_ih_l0")
    with torch.no_grad():
        reference.weight_ih_l0_g.copy_(source.weight_ih_l0_g)
        reference.weight_ih_l0_v.copy_(source.weight_ih_l0_v)
        reference(torch.zeros(1, 1, source.hidden))  # the pre-forward hook recomputes the weight
    assert torch.equal(folded.weight_ih_l0, reference.weight_ih_l0)
    v = source.weight_hh_l0_v.double()
    manual = source.weight_hh_l0_g.double() * v / v.norm(dim=1, keepdim=True)
    assert torch.allclose(folded.weight_hh_l0.double(), manual, atol=1e-6, rtol=0)


def test_graph_signature_and_no_weight_norm_left(small_model_dir):
    graph = onnx.load(str(small_model_dir / "model.onnx")).graph
    dims = lambda v: [d.dim_param or d.dim_value for d in v.type.tensor_type.shape.dim]  # noqa: E731
    assert [(v.name, dims(v)) for v in graph.input] == [
        ("features", ["batch", "time", 135]),
        ("h0", ["batch", 16, 64]),
        ("c0", ["batch", 16, 64]),
    ]
    assert [v.name for v in graph.output] == ["pose6d", "betas", "hn", "cn"]
    assert sum(n.op_type == "LSTM" for n in graph.node) == 16
    assert not any(i.name.endswith(("_g", "_v")) for i in graph.initializer)


def test_manifest_fields_and_hash(small_model_dir):
    manifest = verify_model_dir(small_model_dir)
    assert manifest["format"] == FORMAT
    assert manifest["onnx_sha256"] == sha256_file(small_model_dir / "model.onnx")
    assert manifest["state"] == {"num_lstm": 16, "hidden_size": 64, "layout": "batch-first, k = block*8 + part"}
    assert manifest["inputs"][1] == {"name": "h0", "shape": ["batch", 16, 64]}
    assert manifest["frame_rate_hz"] == 60 and manifest["feature_layout"] == "hmdposer-135/1"


@pytest.mark.parametrize(
    "field, value",
    [
        ("onnx_sha256", "0" * 64),
        ("format", "hmdposer-model/2"),
        ("frame_rate_hz", 30),
        ("state", {"num_lstm": 16, "hidden_size": 32, "layout": "batch-first, k = block*8 + part"}),
        ("config", {"hidden_size": 64, "num_layers": 2, "nhead": 5, "block_num": 2, "dim_feedforward": 128, "head_hidden": 48}),
    ],
)
def test_tampered_manifest_is_detected(small_model_dir, tmp_path, field, value):
    copy = tmp_path / "model"
    shutil.copytree(small_model_dir, copy)
    manifest = json.loads((copy / "manifest.json").read_text())
    manifest[field] = value
    (copy / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(ManifestError, match=field):
        verify_model_dir(copy)


def test_tampered_onnx_is_detected(small_model_dir, tmp_path):
    copy = tmp_path / "model"
    shutil.copytree(small_model_dir, copy)
    with open(copy / "model.onnx", "r+b") as handle:
        handle.seek(-4, 2)
        handle.write(b"\x00\x00\x80\x7f")
    with pytest.raises(ManifestError, match="onnx_sha256"):
        verify_model_dir(copy)


def test_committed_fixture_is_consistent():
    manifest = verify_model_dir(FIXTURE)
    golden = np.load(FIXTURE / "golden.npz")
    hidden = manifest["config"]["hidden_size"]
    assert golden["features"].shape == (2, 24, 135) and golden["hn"].shape == (2, 16, hidden)
    assert all(golden[k].dtype == np.float32 for k in golden.files)
    session = ort.InferenceSession(str(FIXTURE / "model.onnx"))
    h = np.zeros((2, 16, hidden), np.float32)
    pose, betas, hn, cn = session.run(None, {"features": golden["features"], "h0": h, "c0": h})
    for name, value in (("pose6d", pose), ("betas", betas), ("hn", hn), ("cn", cn)):
        assert np.abs(value - golden[name]).max() < 1e-5, name
    # model.onnx and weights.npz hold the same 175 k float32 weights twice (the native engine
    # reads the latter); the rest is small.
    assert sum(f.stat().st_size for f in FIXTURE.iterdir()) < 2_000_000

"""`hmdposer import-official` (Rust, no PyTorch) against this toolchain's importer on random
official-format checkpoints: the same weights, a directory verify_model_dir accepts, and a
malicious pickle refused without running it.

Needs the binary: HMDPOSER_BIN=target/debug/hmdposer (after `cargo build`); .ci/run sets it.
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
import torch

from hmdposer_model import OFFICIAL, verify_model_dir
from hmdposer_model.checkpoint import load_checkpoint
from hmdposer_model.manifest import sha256_file
from hmdposer_model.weights import load_weights, model_weights
from official_layout import OfficialLayoutNet, scramble_

BIN = os.environ.get("HMDPOSER_BIN")
pytestmark = pytest.mark.skipif(not BIN, reason="set HMDPOSER_BIN to the hmdposer binary (cargo build first)")
# PyTorch sums each row's squares in float32 vector lanes, the Rust importer in f64: the folded
# LSTM weights may differ in the last bits (tests/import_official.rs states the same bound).
FOLD_RELATIVE = 1e-6


def _rust_import(checkpoint: Path, out: Path, nhead: int) -> subprocess.CompletedProcess:
    return subprocess.run(
        [BIN, "import-official", "--nhead", str(nhead), str(checkpoint), str(out)],
        capture_output=True,
        text=True,
        timeout=300,
    )


def _compare(rust_dir: Path, checkpoint: Path, nhead: int, reference: Path | None = None) -> tuple[float, int]:
    """Worst relative difference of the folded weights; every other tensor must be identical.

    `reference`: a copy of the checkpoint's tensors that torch.load reads (default: itself)."""
    model, _ = load_checkpoint(reference or checkpoint, nhead=nhead)
    want = model_weights(model)  # exactly what import_official.py writes into weights.npz
    got = load_weights(rust_dir / "weights.npz")
    assert list(got) == list(want), "same keys in the same (state_dict) order"
    worst = 0.0
    for key, array in want.items():
        assert got[key].shape == array.shape, key
        if ".time_encoder." in key and ".weight_" in key:
            worst = max(worst, float(np.max(np.abs(got[key] - array) / np.maximum(np.abs(array), 1e-30))))
        else:
            assert np.array_equal(got[key], array), f"{key} is copied and must be bit-identical"
    manifest = verify_model_dir(rust_dir)
    assert manifest["config"] == model.config.to_json()
    assert manifest["provenance"]["checkpoint_sha256"] == sha256_file(checkpoint)
    assert "onnx_sha256" not in manifest and not (rust_dir / "model.onnx").exists()
    return worst, sum(a.size for a in want.values())


@pytest.mark.parametrize(
    "bare,protocol",
    [(False, 2), (True, 4)],
    ids=["train-py-dict-protocol2", "bare-state-dict-protocol4"],
)
def test_small_checkpoints_match(tmp_path, bare, protocol):
    net = scramble_(OfficialLayoutNet(layers=2, hidden=48, nhead=4, blocks=2, d_ff=96, head_hidden=40), seed=7)
    state = net.state_dict()
    payload = state if bare else {"state_dict": state, "epoch": 3, "lr": 1e-3}
    checkpoint = tmp_path / "small.pt"
    torch.save(payload, checkpoint, pickle_protocol=protocol)
    # torch.load's own restricted reader (weights_only) knows protocol 2 only (it refuses
    # protocol 4's FRAME opcode), so the Python side reads the same tensors from a protocol-2 copy.
    reference = tmp_path / "reference.pt"
    torch.save(payload, reference)
    result = _rust_import(checkpoint, tmp_path / "rust", nhead=4)
    assert result.returncode == 0, result.stderr
    worst, _ = _compare(tmp_path / "rust", checkpoint, nhead=4, reference=reference)
    assert worst <= FOLD_RELATIVE


def test_official_size_matches(tmp_path):
    net = scramble_(OfficialLayoutNet(), seed=3)
    checkpoint = tmp_path / "official.pt"
    torch.save({"state_dict": net.state_dict(), "epoch": 400}, checkpoint)
    result = _rust_import(checkpoint, tmp_path / "rust", nhead=OFFICIAL.nhead)
    assert result.returncode == 0, result.stderr
    assert "hidden 256" in result.stdout
    worst, count = _compare(tmp_path / "rust", checkpoint, nhead=OFFICIAL.nhead)
    print(f"official size: {count} weights, folded worst relative difference {worst:.2e}")
    assert worst <= FOLD_RELATIVE


class _Payload:
    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


def test_malicious_pickle_is_refused_without_running(tmp_path):
    marker = tmp_path / "ran"
    checkpoint = tmp_path / "evil.pt"
    state = OfficialLayoutNet(layers=1, hidden=20, nhead=4, blocks=2, d_ff=24, head_hidden=16).state_dict()
    torch.save({"state_dict": state, "hook": _Payload(marker)}, checkpoint)
    result = _rust_import(checkpoint, tmp_path / "out", nhead=4)
    assert result.returncode != 0
    assert "refuses global posix.system" in result.stderr, result.stderr
    assert not marker.exists(), "the payload ran"
    assert not (tmp_path / "out").exists()


def test_foreign_keys_are_named(tmp_path):
    state = OfficialLayoutNet(layers=1, hidden=20, nhead=4, blocks=2, d_ff=24, head_hidden=16).state_dict()
    state["backbone.extra.weight"] = torch.zeros(3)
    checkpoint = tmp_path / "extra.pt"
    torch.save({"state_dict": state}, checkpoint)
    result = _rust_import(checkpoint, tmp_path / "out", nhead=4)
    assert result.returncode != 0
    assert "backbone.extra.weight" in result.stderr
    assert json.dumps(result.stderr).count("Traceback") == 0

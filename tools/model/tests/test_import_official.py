"""Official-format checkpoints (random weights) load strictly and reproduce the official forward."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import onnxruntime as ort
import pytest
import torch

from hmdposer_model import OFFICIAL, HMDPoserNet, ModelConfig, infer_config, synthetic_features, verify_model_dir
from hmdposer_model.checkpoint import CheckpointError, load_checkpoint
from hmdposer_model.config import ConfigInferenceError
from import_official import import_official
from official_layout import OfficialLayoutNet, scramble_


def _save_like_train_py(net, path, bare=False):
    torch.save(net.state_dict() if bare else {"state_dict": net.state_dict(), "epoch": 42}, path)


def test_official_size_keys_and_forward_match(rng, tmp_path):
    official = scramble_(OfficialLayoutNet(), seed=3).eval()
    assert set(official.state_dict()) == set(HMDPoserNet(OFFICIAL).state_dict())
    path = tmp_path / "official.pt"
    _save_like_train_py(official, path)

    model, digest = load_checkpoint(path)
    assert model.config == OFFICIAL
    assert len(digest) == 64
    x = torch.from_numpy(synthetic_features(rng, 2, 40, "hmd-2imu"))
    with torch.no_grad():
        want_pose, want_betas = official(x)
        got_pose, got_betas = model.forward_sequence(x)
    assert torch.allclose(got_pose, want_pose, atol=1e-5, rtol=0)
    assert torch.allclose(got_betas, want_betas, atol=1e-5, rtol=0)


@pytest.mark.parametrize("bare", [False, True], ids=["train-py-dict", "bare-state-dict"])
def test_import_round_trip_to_onnx(rng, tmp_path, bare):
    config = ModelConfig(hidden_size=48, num_layers=2, nhead=4, block_num=2, dim_feedforward=96, head_hidden=40)
    official = scramble_(
        OfficialLayoutNet(config.num_layers, config.hidden_size, config.nhead, config.block_num, config.dim_feedforward, config.head_hidden),
        seed=5,
    ).eval()
    checkpoint = tmp_path / "ckpt.pt"
    _save_like_train_py(official, checkpoint, bare=bare)

    manifest = import_official(checkpoint, tmp_path / "model", nhead=config.nhead)
    assert manifest["config"] == config.to_json()
    assert manifest["provenance"]["source"] == "official-checkpoint"
    assert manifest["body_model"] == {"kind": "smplh-neutral"}
    verify_model_dir(tmp_path / "model")

    x = synthetic_features(rng, 2, 30, "hmd")
    with torch.no_grad():
        want_pose, want_betas = (t.numpy() for t in official(torch.from_numpy(x)))
    session = ort.InferenceSession(str(tmp_path / "model" / "model.onnx"))
    h0 = np.zeros((2, 16, config.hidden_size), np.float32)
    pose, betas, _, _ = session.run(None, {"features": x, "h0": h0, "c0": h0})
    assert np.abs(pose - want_pose).max() < 1e-4
    assert np.abs(betas - want_betas).max() < 1e-4


def test_checkpoint_with_foreign_keys_is_rejected(tmp_path):
    state = HMDPoserNet(ModelConfig(hidden_size=32, nhead=4, dim_feedforward=64, head_hidden=32)).state_dict()
    state["backbone.extra.weight"] = torch.zeros(3)
    path = tmp_path / "extra.pt"
    torch.save({"state_dict": state}, path)
    with pytest.raises(CheckpointError, match="backbone.extra.weight"):
        load_checkpoint(path, nhead=4)


def test_non_official_state_dict_names_missing_key():
    with pytest.raises(ConfigInferenceError, match="backbone.norm.weight"):
        infer_config({"encoder.weight": torch.zeros(4, 4)})


def test_not_a_checkpoint_is_rejected(tmp_path):
    path = tmp_path / "list.pt"
    torch.save([1, 2, 3], path)
    with pytest.raises(CheckpointError, match="state_dict"):
        load_checkpoint(path)


def test_cli_reports_bad_checkpoint_without_traceback(tmp_path):
    path = tmp_path / "garbage.pt"
    path.write_bytes(b"not a checkpoint")
    script = Path(__file__).resolve().parents[1] / "import_official.py"
    result = subprocess.run(
        [sys.executable, str(script), str(path), str(tmp_path / "out")], capture_output=True, text=True, timeout=120
    )
    assert result.returncode != 0
    assert "import_official: cannot load checkpoint" in result.stderr
    assert "Traceback" not in result.stderr
    assert not (tmp_path / "out").exists()

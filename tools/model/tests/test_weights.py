"""weights.npz ("hmdposer-weights/1"): contents, manifest checks, numpy reference parity, add_weights."""

from __future__ import annotations

import hashlib
import json
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest
import torch

from add_weights import main as add_weights_main
from conftest import SMALL
from hmdposer_model import TINY, ManifestError, ModelConfig, fold_weight_norm, verify_model_dir
from hmdposer_model.manifest import manifest_text
from hmdposer_model.parity import CHUNKS, TOLERANCE, compare_to_onnx, numpy_runner, onnx_runner, stream
from hmdposer_model.randomize import seeded_model
from hmdposer_model.weights import LAYOUT, encode_weights, load_weights, model_weights, weight_shapes
from make_fixtures import SEED as FIXTURE_SEED

REPO = Path(__file__).resolve().parents[3]
FIXTURE = REPO / "tests" / "fixtures" / "model-tiny"
DEFAULT = REPO / "models" / "default"


def _digests(directory: Path) -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(directory.iterdir())}


def _without_weights(src: Path, dst: Path) -> Path:
    """A copy of a model directory as written before hmdposer-weights/1 (no file, no field)."""
    shutil.copytree(src, dst)
    (dst / "weights.npz").unlink()
    manifest = json.loads((dst / "manifest.json").read_text())
    del manifest["weights"]
    (dst / "manifest.json").write_text(manifest_text(manifest))
    return dst


def test_file_holds_exactly_the_folded_parameters(small_model, small_model_dir):
    weights = load_weights(small_model_dir / "weights.npz")
    want = weight_shapes(SMALL)
    assert list(weights) == list(want)  # same keys, state_dict order
    assert {k: v.shape for k, v in weights.items()} == want
    assert all(v.dtype == np.float32 and v.flags.c_contiguous for v in weights.values())
    folded = fold_weight_norm(small_model)
    # The network has no buffers: state_dict is its parameters, nothing had to be dropped.
    assert list(folded.state_dict()) == [name for name, _ in folded.named_parameters()] == list(weights)
    for name, tensor in folded.state_dict().items():
        assert np.array_equal(weights[name], tensor.numpy()), name
    with zipfile.ZipFile(small_model_dir / "weights.npz") as archive:
        assert {i.compress_type for i in archive.infolist()} == {zipfile.ZIP_STORED}


def test_manifest_entry_sits_before_onnx_sha256(small_model_dir):
    manifest = verify_model_dir(small_model_dir)
    assert list(manifest)[-2:] == ["weights", "onnx_sha256"]
    assert manifest["weights"]["file"] == "weights.npz" and manifest["weights"]["layout"] == LAYOUT


@pytest.mark.parametrize("directory, config", [(FIXTURE, TINY), (DEFAULT, None)], ids=["fixture", "default"])
def test_committed_directories_carry_valid_weights(directory, config):
    manifest = verify_model_dir(directory)
    assert manifest["weights"]["layout"] == LAYOUT
    config = config or ModelConfig(**manifest["config"])
    assert {k: v.shape for k, v in load_weights(directory / "weights.npz").items()} == weight_shapes(config)


def test_fixture_weights_are_reproducible_from_the_seed():
    data = encode_weights(model_weights(seeded_model(TINY, FIXTURE_SEED)))
    assert data == (FIXTURE / "weights.npz").read_bytes()


@pytest.mark.parametrize("directory", [FIXTURE, DEFAULT], ids=["fixture", "default"])
def test_numpy_reference_equals_onnxruntime_chunked(directory):
    config = ModelConfig(**json.loads((directory / "manifest.json").read_text())["config"])
    weights = load_weights(directory / "weights.npz")
    diffs = compare_to_onnx(directory / "model.onnx", config, weights=weights, seed=3)["numpy"]
    print(f"{directory.name}: numpy reference vs onnxruntime, chunks {list(CHUNKS)}: {diffs}")
    assert max(diffs.values()) <= TOLERANCE


def test_numpy_reference_reproduces_golden_from_zero_state():
    golden = np.load(FIXTURE / "golden.npz")
    weights = load_weights(FIXTURE / "weights.npz")
    zeros = np.zeros(golden["hn"].shape, np.float32)
    chunks = [1, 4, 16, 3]
    got = stream(numpy_runner(weights, TINY), golden["features"], zeros, zeros, chunks)
    onnx = stream(onnx_runner(FIXTURE / "model.onnx"), golden["features"], zeros, zeros, chunks)
    for name, g, o in zip(("pose6d", "betas", "hn", "cn"), got, onnx):
        assert np.abs(g - o).max() <= TOLERANCE, name
        assert np.abs(g - golden[name]).max() <= TOLERANCE, name


def test_numpy_reference_with_two_layers_per_block(small_model_dir):
    weights = load_weights(small_model_dir / "weights.npz")
    diffs = compare_to_onnx(small_model_dir / "model.onnx", SMALL, weights=weights, seed=4)["numpy"]
    assert max(diffs.values()) <= TOLERANCE, diffs


def test_tampered_weights_file_is_detected(small_model_dir, tmp_path):
    copy = tmp_path / "model"
    shutil.copytree(small_model_dir, copy)
    path = copy / "weights.npz"
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0x40  # one bit of some weight: the file still parses
    path.write_bytes(bytes(data))
    with pytest.raises(ManifestError, match="weights.sha256"):
        verify_model_dir(copy)


def test_missing_weights_file_is_detected(small_model_dir, tmp_path):
    copy = tmp_path / "model"
    shutil.copytree(small_model_dir, copy)
    (copy / "weights.npz").unlink()
    with pytest.raises(ManifestError, match="weights.file"):
        verify_model_dir(copy)


@pytest.mark.parametrize("problem", ["compressed", "wrong-shape", "float64", "layout"])
def test_structurally_wrong_weights_are_rejected_even_with_matching_hash(small_model_dir, tmp_path, problem):
    copy = tmp_path / "model"
    shutil.copytree(small_model_dir, copy)
    weights = load_weights(copy / "weights.npz")
    manifest = json.loads((copy / "manifest.json").read_text())
    if problem == "compressed":
        np.savez_compressed(copy / "weights.npz", **weights)
    elif problem == "wrong-shape":
        weights["backbone.norm.weight"] = weights["backbone.norm.weight"][:-1]
        np.savez(copy / "weights.npz", **weights)
    elif problem == "float64":
        weights["pose_est.2.bias"] = weights["pose_est.2.bias"].astype(np.float64)
        np.savez(copy / "weights.npz", **weights)
    else:
        manifest["weights"]["layout"] = "hmdposer-weights/2"
    manifest["weights"]["sha256"] = hashlib.sha256((copy / "weights.npz").read_bytes()).hexdigest()
    (copy / "manifest.json").write_text(manifest_text(manifest))
    with pytest.raises(ManifestError, match="weights"):
        verify_model_dir(copy)


def test_directory_without_weights_field_stays_valid(tmp_path):
    old = _without_weights(FIXTURE, tmp_path / "old")
    assert "weights" not in verify_model_dir(old)


def test_add_weights_refuses_a_differently_seeded_checkpoint(tmp_path):
    old = _without_weights(FIXTURE, tmp_path / "old")
    before = _digests(old)
    checkpoint = tmp_path / "other.pt"
    torch.save({"state_dict": seeded_model(TINY, FIXTURE_SEED + 1).state_dict(), "epoch": 1}, checkpoint)
    with pytest.raises(SystemExit, match="refused, nothing written: outputs differ"):
        add_weights_main([str(old), "--checkpoint", str(checkpoint)])
    assert _digests(old) == before


def test_add_weights_refuses_a_checkpoint_of_another_config(tmp_path):
    old = _without_weights(FIXTURE, tmp_path / "old")
    before = _digests(old)
    with pytest.raises(SystemExit, match="refused, nothing written: the model's config"):
        add_weights_main([str(old), "--preset", "official", "--seed", "0"])
    assert _digests(old) == before


def test_add_weights_with_the_right_checkpoint_adds_only_the_field(tmp_path, capsys):
    old = _without_weights(FIXTURE, tmp_path / "old")
    original = (old / "manifest.json").read_text()
    checkpoint = tmp_path / "fixture.pt"
    torch.save({"state_dict": seeded_model(TINY, FIXTURE_SEED).state_dict()}, checkpoint)
    add_weights_main([str(old), "--checkpoint", str(checkpoint)])
    assert "numpy vs onnxruntime" in capsys.readouterr().out
    assert (old / "weights.npz").read_bytes() == (FIXTURE / "weights.npz").read_bytes()
    manifest = verify_model_dir(old)
    assert list(manifest)[-2:] == ["weights", "onnx_sha256"]
    del manifest["weights"]
    assert manifest_text(manifest) == original  # every other byte as it was
    assert not (old / "weights.npz.tmp").exists()


def test_add_weights_fixture_option_matches_committed_file(tmp_path):
    old = _without_weights(FIXTURE, tmp_path / "old")
    add_weights_main([str(old), "--fixture"])
    assert (old / "weights.npz").read_bytes() == (FIXTURE / "weights.npz").read_bytes()
    assert json.loads((old / "manifest.json").read_text())["weights"] == json.loads((FIXTURE / "manifest.json").read_text())["weights"]


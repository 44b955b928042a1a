"""manifest.json of a model directory ("hmdposer-model/1"): building and verifying it."""

from __future__ import annotations

import datetime
import hashlib
import json
from pathlib import Path
from typing import Optional

from .config import ModelConfig
from .network import BETAS_DIM, FEATURE_DIM, NUM_PARTS, POSE_DIM
from .weights import LAYOUT as WEIGHTS_LAYOUT
from .weights import WEIGHTS_FILE
from .weights import WeightsError, check_weights, load_weights

FORMAT = "hmdposer-model/1"
ARCHITECTURE = "HMD_imu_HME_Universe"
FEATURE_LAYOUT = "hmdposer-135/1"
FRAME_RATE_HZ = 60
SCENARIOS = ["hmd", "hmd-2imu", "hmd-3imu"]
BODY_MODEL_KINDS = ("smplh-neutral", "open-body")
PROVENANCE_SOURCES = ("official-checkpoint", "random-init", "trained-by-hmdposer")


class ManifestError(ValueError):
    """A model directory whose manifest disagrees with the contract or with its files."""


def sha256_file(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for chunk in iter(lambda: handle.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def utc_now() -> str:
    return datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0).isoformat()


def io_signature(config: ModelConfig) -> tuple[list, list]:
    h = config.hidden_size
    num_lstm = config.block_num * NUM_PARTS
    inputs = [
        {"name": "features", "shape": ["batch", "time", FEATURE_DIM]},
        {"name": "h0", "shape": ["batch", num_lstm, h]},
        {"name": "c0", "shape": ["batch", num_lstm, h]},
    ]
    outputs = [
        {"name": "pose6d", "shape": ["batch", "time", POSE_DIM]},
        {"name": "betas", "shape": ["batch", "time", BETAS_DIM]},
        {"name": "hn", "shape": ["batch", num_lstm, h]},
        {"name": "cn", "shape": ["batch", num_lstm, h]},
    ]
    return inputs, outputs


def build_manifest(
    config: ModelConfig,
    onnx_sha256: str,
    provenance: dict,
    body_model_kind: str,
    body_model_file: Optional[str] = None,
    weights: Optional[dict] = None,
) -> dict:
    """The manifest dict; `weights` is the entry of `weights_entry` (omitted when None)."""
    if body_model_kind not in BODY_MODEL_KINDS:
        raise ManifestError(f"body_model.kind '{body_model_kind}' is not one of {BODY_MODEL_KINDS}")
    if provenance.get("source") not in PROVENANCE_SOURCES:
        raise ManifestError(f"provenance.source '{provenance.get('source')}' is not one of {PROVENANCE_SOURCES}")
    inputs, outputs = io_signature(config)
    body_model = {"kind": body_model_kind}
    if body_model_file is not None:
        body_model["file"] = body_model_file
    manifest = {
        "format": FORMAT,
        "architecture": ARCHITECTURE,
        "config": config.to_json(),
        "feature_layout": FEATURE_LAYOUT,
        "frame_rate_hz": FRAME_RATE_HZ,
        "scenarios": list(SCENARIOS),
        "inputs": inputs,
        "outputs": outputs,
        "state": {
            "num_lstm": config.block_num * NUM_PARTS,
            "hidden_size": config.hidden_size,
            "layout": "batch-first, k = block*8 + part",
        },
        "body_model": body_model,
        "provenance": {"created": utc_now(), **provenance},
    }
    if weights is not None:
        manifest["weights"] = weights
    manifest["onnx_sha256"] = onnx_sha256
    return manifest


def weights_entry(model_dir: Path, file: str = WEIGHTS_FILE) -> dict:
    """The manifest's `weights` field for a weights file already written into model_dir."""
    return {"file": file, "sha256": sha256_file(Path(model_dir) / file), "layout": WEIGHTS_LAYOUT}


def with_weights(manifest: dict, weights: dict) -> dict:
    """A copy of manifest with `weights` set: in place if present, else just before `onnx_sha256`.

    Every other field keeps its position, so the rewritten file differs only by the added entry.
    """
    if "weights" in manifest:
        return {key: (weights if key == "weights" else value) for key, value in manifest.items()}
    out: dict = {}
    for key, value in manifest.items():
        if key == "onnx_sha256":
            out["weights"] = weights
        out[key] = value
    out.setdefault("weights", weights)  # no onnx_sha256 (invalid anyway): append
    return out


def manifest_text(manifest: dict) -> str:
    return json.dumps(manifest, indent=2) + "\n"


def write_manifest(model_dir: Path, manifest: dict) -> None:
    (Path(model_dir) / "manifest.json").write_text(manifest_text(manifest))


def _expect(manifest: dict, field: str, wanted) -> None:
    if manifest.get(field) != wanted:
        raise ManifestError(f"manifest field '{field}' is {manifest.get(field)!r}, expected {wanted!r}")


def verify_model_dir(model_dir: Path, check_weights_file: bool = True) -> dict:
    """Check manifest.json against the contract and the files beside it; returns the manifest.

    check_weights_file=False skips the optional `weights` entry (add_weights.py replaces it).
    """
    model_dir = Path(model_dir)
    try:
        manifest = json.loads((model_dir / "manifest.json").read_text())
    except (OSError, json.JSONDecodeError) as err:
        raise ManifestError(f"cannot read {model_dir / 'manifest.json'}: {err}") from err
    _expect(manifest, "format", FORMAT)
    _expect(manifest, "architecture", ARCHITECTURE)
    _expect(manifest, "feature_layout", FEATURE_LAYOUT)
    _expect(manifest, "frame_rate_hz", FRAME_RATE_HZ)
    try:
        config = ModelConfig(**manifest["config"])
    except (KeyError, TypeError, ValueError) as err:
        raise ManifestError(f"manifest field 'config' is invalid: {err}") from err
    inputs, outputs = io_signature(config)
    _expect(manifest, "inputs", inputs)
    _expect(manifest, "outputs", outputs)
    state = manifest.get("state", {})
    if state.get("num_lstm") != config.block_num * NUM_PARTS or state.get("hidden_size") != config.hidden_size:
        raise ManifestError(f"manifest field 'state' {state!r} disagrees with config {config.to_json()}")
    body = manifest.get("body_model", {})
    if body.get("kind") not in BODY_MODEL_KINDS:
        raise ManifestError(f"manifest field 'body_model.kind' is {body.get('kind')!r}")
    if "file" in body and not (model_dir / body["file"]).is_file():
        raise ManifestError(f"manifest field 'body_model.file' names missing file {body['file']!r}")
    if manifest.get("provenance", {}).get("source") not in PROVENANCE_SOURCES:
        raise ManifestError(f"manifest field 'provenance.source' is {manifest.get('provenance', {}).get('source')!r}")
    if "onnx_sha256" in manifest:
        actual = sha256_file(model_dir / "model.onnx")
        if manifest["onnx_sha256"] != actual:
            raise ManifestError(f"manifest field 'onnx_sha256' is {manifest['onnx_sha256']!r}, model.onnx hashes to {actual}")
    elif "weights" not in manifest:
        # `hmdposer import-official` writes directories for the native runtime without ONNX.
        raise ManifestError("manifest has neither 'onnx_sha256' nor 'weights': nothing to run")
    if check_weights_file and "weights" in manifest:  # optional: directories written before hmdposer-weights/1 lack it
        _verify_weights(model_dir, manifest["weights"], config)
    return manifest


def _verify_weights(model_dir: Path, entry, config: ModelConfig) -> None:
    if not isinstance(entry, dict) or not isinstance(entry.get("file"), str):
        raise ManifestError(f"manifest field 'weights' is {entry!r}, expected an object with 'file', 'sha256', 'layout'")
    if entry.get("layout") != WEIGHTS_LAYOUT:
        raise ManifestError(f"manifest field 'weights.layout' is {entry.get('layout')!r}, expected {WEIGHTS_LAYOUT!r}")
    path = model_dir / entry["file"]
    if not path.is_file():
        raise ManifestError(f"manifest field 'weights.file' names missing file {entry['file']!r}")
    actual = sha256_file(path)
    if entry.get("sha256") != actual:
        raise ManifestError(f"manifest field 'weights.sha256' is {entry.get('sha256')!r}, {entry['file']} hashes to {actual}")
    try:
        check_weights(load_weights(path), config)
    except WeightsError as err:
        raise ManifestError(f"manifest field 'weights.file': {entry['file']}: {err}") from err

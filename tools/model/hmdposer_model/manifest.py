"""manifest.json of a model directory ("hmdposer-model/1"): building and verifying it."""

from __future__ import annotations

import datetime
import hashlib
import json
from pathlib import Path
from typing import Optional

from .config import ModelConfig
from .network import BETAS_DIM, FEATURE_DIM, NUM_PARTS, POSE_DIM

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
) -> dict:
    if body_model_kind not in BODY_MODEL_KINDS:
        raise ManifestError(f"body_model.kind '{body_model_kind}' is not one of {BODY_MODEL_KINDS}")
    if provenance.get("source") not in PROVENANCE_SOURCES:
        raise ManifestError(f"provenance.source '{provenance.get('source')}' is not one of {PROVENANCE_SOURCES}")
    inputs, outputs = io_signature(config)
    body_model = {"kind": body_model_kind}
    if body_model_file is not None:
        body_model["file"] = body_model_file
    return {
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
        "onnx_sha256": onnx_sha256,
    }


def write_manifest(model_dir: Path, manifest: dict) -> None:
    (Path(model_dir) / "manifest.json").write_text(json.dumps(manifest, indent=2) + "\n")


def _expect(manifest: dict, field: str, wanted) -> None:
    if manifest.get(field) != wanted:
        raise ManifestError(f"manifest field '{field}' is {manifest.get(field)!r}, expected {wanted!r}")


def verify_model_dir(model_dir: Path) -> dict:
    """Check manifest.json against the contract and the files beside it; returns the manifest."""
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
    actual = sha256_file(model_dir / "model.onnx")
    if manifest.get("onnx_sha256") != actual:
        raise ManifestError(f"manifest field 'onnx_sha256' is {manifest.get('onnx_sha256')!r}, model.onnx hashes to {actual}")
    return manifest

"""Add weights.npz to an existing model directory without re-exporting model.onnx.

  python3 tools/model/add_weights.py models/default --checkpoint data/generated/run1/last.pt
  python3 tools/model/add_weights.py models/local/official-random --preset official --seed 0
  python3 tools/model/add_weights.py tests/fixtures/model-tiny --fixture

The weights are written only once they are proven to be the ones model.onnx was exported from:
the ONNX (onnxruntime), the PyTorch model and the numpy reference run on the very bytes about to
be written must agree within 1e-5 on pose6d, betas, hn and cn over chunked calls with carried
state. Otherwise nothing is written. manifest.json gains (or updates) only its `weights` field.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from hmdposer_model import OFFICIAL, TINY, ModelConfig
from hmdposer_model.checkpoint import CheckpointError, load_checkpoint
from hmdposer_model.config import ConfigInferenceError
from hmdposer_model.manifest import ManifestError, manifest_text, verify_model_dir, weights_entry, with_weights
from hmdposer_model.parity import TOLERANCE, compare_to_onnx
from hmdposer_model.randomize import seeded_model
from hmdposer_model.weights import WEIGHTS_FILE, WeightsError, check_weights, decode_weights, encode_weights, model_weights

PRESETS = {"official": OFFICIAL, "tiny": TINY}


class RefusedError(RuntimeError):
    """The candidate weights are not provably those of the directory's model.onnx."""


def _source_model(args, config: ModelConfig, manifest: dict):
    """The PyTorch model the arguments name, checked against what the manifest records."""
    if args.checkpoint is not None:
        # As import_official/export do: {'state_dict': ...} (train.py's last.pt) or a bare
        # state_dict, config from the shapes; nhead is invisible there, so the manifest gives it.
        model, digest = load_checkpoint(args.checkpoint, nhead=config.nhead)
        recorded = manifest.get("provenance", {}).get("checkpoint_sha256")
        if recorded is not None and recorded != digest:
            raise RefusedError(f"{args.checkpoint} hashes to {digest}, the manifest records checkpoint_sha256 {recorded}")
    elif args.fixture:
        from make_fixtures import SEED  # the fixture's seed has one home

        model = seeded_model(TINY, SEED)
    else:
        model = seeded_model(PRESETS[args.preset], args.seed)
    if model.config != config:
        raise RefusedError(f"the model's config {model.config.to_json()} is not the manifest's {config.to_json()}")
    return model


def add_weights(model_dir: Path, model, seed: int = 0) -> dict:
    """Prove, then write weights.npz and the manifest entry; returns the parity diffs."""
    model_dir = Path(model_dir)
    manifest_path = model_dir / "manifest.json"
    original = manifest_path.read_text()
    manifest = verify_model_dir(model_dir, check_weights_file=False)
    if manifest_text(manifest) != original:
        # The rewrite must change nothing but the weights entry; a hand-formatted file would.
        raise RefusedError(f"{manifest_path} is not in the toolchain's json.dumps(indent=2) form; re-export instead")
    config = ModelConfig(**manifest["config"])

    data = encode_weights(model_weights(model))
    weights = decode_weights(data)  # compare what the file will hold, not the tensors it came from
    check_weights(weights, config)
    diffs = compare_to_onnx(model_dir / "model.onnx", config, weights=weights, model=model, seed=seed)
    worst = max(value for per_runner in diffs.values() for value in per_runner.values())
    if not worst <= TOLERANCE:  # also refuses NaN
        raise RefusedError(f"outputs differ from model.onnx by up to {worst:.3e} (> {TOLERANCE:g}): {diffs}")

    target = model_dir / WEIGHTS_FILE
    tmp = target.with_name(target.name + ".tmp")
    tmp.write_bytes(data)
    os.replace(tmp, target)  # never a half-written weights.npz under the real name
    manifest_path.write_text(manifest_text(with_weights(manifest, weights_entry(model_dir))))
    verify_model_dir(model_dir)
    return diffs


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("model_dir", type=Path)
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--checkpoint", type=Path, help="official-layout checkpoint (bare state_dict or train.py's last.pt)")
    source.add_argument("--preset", choices=sorted(PRESETS), help="make_random.py's random model (with --seed)")
    source.add_argument("--fixture", action="store_true", help="make_fixtures.py's seeded tiny model")
    parser.add_argument("--seed", type=int, default=0, help="make_random.py seed for --preset")
    parser.add_argument("--parity-seed", type=int, default=0, help="seed of the random parity inputs")
    args = parser.parse_args(argv)
    try:
        manifest = json.loads((args.model_dir / "manifest.json").read_text())
        config = ModelConfig(**manifest["config"])
        model = _source_model(args, config, manifest)
        diffs = add_weights(args.model_dir, model, seed=args.parity_seed)
    except (OSError, KeyError, TypeError, ValueError, CheckpointError, ConfigInferenceError, ManifestError, WeightsError, RefusedError) as err:
        sys.exit(f"add_weights: refused, nothing written: {err}")
    for runner, per_output in diffs.items():
        print(f"{runner} vs onnxruntime, max abs diff: " + ", ".join(f"{k} {v:.3e}" for k, v in per_output.items()))
    print(f"wrote {args.model_dir / WEIGHTS_FILE} (sha256 {weights_entry(args.model_dir)['sha256']})")


if __name__ == "__main__":
    main()

"""Regenerate tests/fixtures/official-checkpoint/: official-format checkpoints for `hmdposer import-official`.

- checkpoint.pt: a small random network with the official module tree and keys
  (tests/official_layout.py: nn.LSTM under torch.nn.utils.weight_norm), saved as the official
  train.py saves it ({'state_dict': ..., 'epoch': ...}); one tensor is a transposed view and one
  sits at an offset inside a larger storage, so the reader's strides and offsets are exercised;
- python-weights.npz and python-config.json: what tools/model/import_official.py makes of it
  (its weights.npz and manifest config), the reference the Rust importer is compared with;
- golden.npz: features [1, 20, 135] and the PyTorch forward of the checkpoint's own network
  (weight norm unfolded): pose6d [1, 20, 132], betas [1, 20, 16];
- malicious.pt: a torch.save archive whose pickle calls os.system on load (torch.load with
  weights_only=False would run `echo`); the reader must refuse it without running anything;
- legacy.pt: the pre-1.6 (non-zip) format, which the reader names and refuses.

Deterministic for a fixed torch version: re-running rewrites the same tensors.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np
import torch

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE / "tests"))

from hmdposer_model import synthetic_features  # noqa: E402
from import_official import import_official  # noqa: E402
from official_layout import OfficialLayoutNet, scramble_  # noqa: E402

REPO = HERE.parents[1]
SEED = 20261222
# The smallest config the layout allows: quarters of 20 for the tracked parts, 2 + 2 + 16 for
# the IMU parts; one transformer layer.
CONFIG = dict(layers=1, hidden=20, nhead=4, blocks=2, d_ff=24, head_hidden=16)
FRAMES = 20


class _RunsACommand:
    """Unpickling this calls os.system: what a malicious checkpoint does."""

    def __reduce__(self):
        return (os.system, ("echo hmdposer-malicious-fixture-ran",))


def official_network() -> OfficialLayoutNet:
    torch.manual_seed(SEED)
    return scramble_(OfficialLayoutNet(**CONFIG), seed=SEED).eval()


def state_dict_with_views(net: OfficialLayoutNet) -> dict:
    """The state_dict with two entries stored as views (same values, other strides/offsets)."""
    state = net.state_dict()
    w = state["pose_est.0.weight"]
    state["pose_est.0.weight"] = w.t().contiguous().t()  # column-major: stride (1, rows)
    b = state["shape_est.2.bias"]
    state["shape_est.2.bias"] = torch.cat([torch.zeros(7), b])[7:]  # storage offset 7
    assert not state["pose_est.0.weight"].is_contiguous()
    assert state["shape_est.2.bias"].storage_offset() == 7
    return state


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, default=REPO / "tests" / "fixtures" / "official-checkpoint")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    net = official_network()
    checkpoint = args.out / "checkpoint.pt"
    torch.save({"state_dict": state_dict_with_views(net), "epoch": 400}, checkpoint)

    with tempfile.TemporaryDirectory() as tmp:
        manifest = import_official(checkpoint, Path(tmp) / "model", nhead=CONFIG["nhead"])
        shutil.copyfile(Path(tmp) / "model" / "weights.npz", args.out / "python-weights.npz")
    (args.out / "python-config.json").write_text(json.dumps(manifest["config"], indent=2) + "\n")

    rng = np.random.default_rng(SEED)
    features = synthetic_features(rng, 1, FRAMES, "hmd-3imu")
    with torch.no_grad():
        pose6d, betas = net(torch.from_numpy(features))
    np.savez(
        args.out / "golden.npz",
        features=features.astype(np.float32),
        pose6d=pose6d.numpy().astype(np.float32),
        betas=betas.numpy().astype(np.float32),
    )

    torch.save({"state_dict": {"w": torch.zeros(2)}, "payload": _RunsACommand()}, args.out / "malicious.pt")
    torch.save({"w": torch.zeros(2)}, args.out / "legacy.pt", _use_new_zipfile_serialization=False)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()

"""Regenerate tests/fixtures/model-tiny/: a tiny random model directory plus golden I/O.

golden.npz (float32): features [2, 24, 135] (row 0 scenario "hmd", row 1 "hmd-2imu"), and the
whole-sequence reference from zero state: pose6d [2, 24, 132], betas [2, 24, 16], hn/cn [2, 16, H].
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from hmdposer_model import TINY, export_model_dir, synthetic_features
from hmdposer_model.randomize import seeded_model

REPO = Path(__file__).resolve().parents[2]
SEED = 20240601
SCENARIOS = ("hmd", "hmd-2imu")
FRAMES = 24


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=REPO / "tests" / "fixtures" / "model-tiny")
    args = parser.parse_args()

    model = seeded_model(TINY, SEED)
    rng = np.random.default_rng(SEED)
    features = np.concatenate([synthetic_features(rng, 1, FRAMES, s) for s in SCENARIOS], axis=0)

    with torch.no_grad():
        x = torch.from_numpy(features)
        pose6d, betas = model.forward_sequence(x)
        _, _, hn, cn = model(x, *model.zero_state(x.shape[0]))

    provenance = {
        "source": "random-init",
        "tool": "tools/model/make_fixtures.py",
        "seed": SEED,
        "purpose": "golden fixture for the Rust runtime; weights are random",
    }
    export_model_dir(model, args.out, provenance, body_model_kind="smplh-neutral")
    np.savez(
        args.out / "golden.npz",
        features=features.astype(np.float32),
        pose6d=pose6d.numpy().astype(np.float32),
        betas=betas.numpy().astype(np.float32),
        hn=hn.numpy().astype(np.float32),
        cn=cn.numpy().astype(np.float32),
    )
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()

"""Regenerate tests/fixtures/eval/: a small held-out split and evaluate.py's metrics on it.

  python3 tools/model/make_eval_fixture.py [--model models/default]

heldout.npz is an `hmdposer-dataset/1` split (docs/datasets.md) written by make_dataset.py's own
code: the first two procedural test clips (seed 1007, the test split's; sensor noise 1.0), each
cut to its first FRAMES frames. No DeepMimic clip: those derive from pybullet's data and stay out
of git. golden.json holds the
metrics evaluate.py computes for the model on it (clips averaged, per scenario), which
`hmdposer eval` must reproduce (tests/eval_golden.rs).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import onnxruntime as ort
import torch

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "motion"))

import make_dataset  # noqa: E402  (tools/motion, on the path above)
from skeleton import Body, DEFAULT_BODY  # noqa: E402

import evaluate  # noqa: E402
from hmdposer_model import verify_model_dir  # noqa: E402
from hmdposer_model.dataset import SCENARIOS, load_split, mask_scenario  # noqa: E402
from hmdposer_model.kinematics import OpenBody  # noqa: E402

SEED = 1007
NOISE = 1.0
FRAMES = 91  # 90 samples: the dataloader fields start at frame 1


def cut(record: dict, frames: int) -> dict:
    """The clip's first `frames` frames (and the `frames - 1` samples they make)."""
    frame_keys = ("poses", "trans") + tuple(f"stream_{k}" for k in make_dataset.STREAM_KEYS)
    out = dict(record)
    for key, value in record.items():
        if key == "name":
            continue
        out[key] = value[:frames] if key in frame_keys else value[: frames - 1]
    return out


def make_split(path: Path) -> None:
    body = Body(DEFAULT_BODY)
    rng = np.random.default_rng(SEED)
    clips = make_dataset.procedural_clips(body, rng, 4.0, (3.0, 3.0), "procedural/test")
    records = [cut(make_dataset.clip_record(name, clip, rng, NOISE), FRAMES) for name, clip in clips]
    meta = {"split": "test", "seed": SEED, "fps": 60, "noise": NOISE, "frames_per_clip": FRAMES,
            "body_provenance_seed": body.provenance["seed"], "deepmimic_clips": [],
            "generator": "tools/model/make_eval_fixture.py (make_dataset.py records)"}
    make_dataset.write_split(path, records, meta)


def golden_metrics(model_dir: Path, data: Path) -> dict:
    manifest = verify_model_dir(model_dir)
    body = OpenBody(model_dir / manifest["body_model"]["file"])
    hidden, num_lstm = manifest["state"]["hidden_size"], manifest["state"]["num_lstm"]
    options = ort.SessionOptions()
    options.intra_op_num_threads = 1
    session = ort.InferenceSession(str(model_dir / "model.onnx"), options, providers=["CPUExecutionProvider"])
    split = load_split(data)
    metrics = {}
    for scenario in SCENARIOS:
        rows = []
        for index in range(len(split.names)):
            clip = split.clip(index)
            pose, betas = evaluate.stream_onnx(
                session, mask_scenario(clip["input_feat"], scenario).numpy(), hidden, num_lstm)
            rows.append(evaluate.clip_metrics(torch.from_numpy(pose), torch.from_numpy(betas), clip, body))
        metrics[scenario] = evaluate.average(rows)
    return {"onnx_sha256": manifest["onnx_sha256"], "clips": split.names,
            "frames": split.num_samples, "metrics": metrics}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", type=Path, default=REPO / "models" / "default")
    parser.add_argument("--out", type=Path, default=REPO / "tests" / "fixtures" / "eval")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    data = args.out / "heldout.npz"
    make_split(data)
    golden = golden_metrics(args.model, data)
    (args.out / "golden.json").write_text(json.dumps(golden, indent=2, sort_keys=True) + "\n")
    print(f"{data}: {data.stat().st_size / 1e3:.0f} kB, {golden['frames']} samples in {golden['clips']}")
    for scenario, values in golden["metrics"].items():
        print(scenario, {k: round(v, 3) for k, v in values.items()})


if __name__ == "__main__":
    main()

"""`train.py distill`: a student learns a random official-format teacher from generated inputs alone,
resumes, and exports as an SMPL-H model directory that records where it came from."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import torch

from hmdposer_model import synthetic_features, verify_model_dir
from official_layout import OfficialLayoutNet, scramble_

TRAIN = Path(__file__).resolve().parents[1] / "train.py"
STUDENT = ["--hidden", "32", "--layers", "1", "--nhead", "4", "--dff", "64", "--head-hidden", "32"]


def _write_inputs(path: Path, rng, clips) -> None:
    """A split of synthetic device inputs only: the teacher provides every label, so the
    ground-truth arrays the format requires are zeros."""
    frames = sum(clips)
    features = np.concatenate([synthetic_features(rng, 1, n, "hmd-3imu")[0] for n in clips])
    np.savez(
        path,
        input_feat=features.astype(np.float32),
        gt_local_pose=np.zeros((frames, 132), np.float32),
        gt_global_pose=np.zeros((frames, 132), np.float32),
        gt_positions=np.zeros((frames, 22, 3), np.float32),
        gt_betas=np.zeros((frames, 16), np.float32),
        sample_offsets=np.concatenate([[0], np.cumsum(clips)]).astype(np.int64),
        names=np.array([f"synthetic/{i:03d}" for i in range(len(clips))]),
        format=np.frombuffer(b"hmdposer-dataset/1", np.uint8),
        meta=np.frombuffer(json.dumps({"synthetic": True}).encode(), np.uint8),
    )


def _distill(tmp_path, *extra) -> subprocess.CompletedProcess:
    command = [sys.executable, str(TRAIN), "distill", "--teacher", str(tmp_path / "teacher.pt"), "--teacher-nhead", "4",
               "--data", str(tmp_path / "data"), "--run", str(tmp_path / "run"), "--max-minutes", "5",
               "--batch", "16", "--val-every-min", "100", *STUDENT, *extra]
    result = subprocess.run(command, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-2000:]
    return result


def test_student_converges_towards_the_teacher_and_exports(tmp_path):
    rng = np.random.default_rng(5)
    (tmp_path / "data").mkdir()
    _write_inputs(tmp_path / "data" / "train.npz", rng, [400, 300, 300])
    _write_inputs(tmp_path / "data" / "test.npz", rng, [200, 150])
    teacher = scramble_(OfficialLayoutNet(layers=1, hidden=48, nhead=4, blocks=2, d_ff=96, head_hidden=40), seed=2)
    # Random teachers are wild; shrink the heads' output so a 6D entry is ~0.5, as trained ones are.
    with torch.no_grad():
        teacher.pose_est[2].weight.mul_(0.3)
    torch.save({"state_dict": teacher.state_dict(), "epoch": 1}, tmp_path / "teacher.pt")

    _distill(tmp_path, "--max-steps", "150")
    _distill(tmp_path, "--max-steps", "300", "--resume")  # resumes from last.pt, not from scratch
    records = [json.loads(line) for line in (tmp_path / "run" / "train.log.jsonl").read_text().splitlines()]
    gaps = [r["teacher_gap_6d"] for r in records if r["event"] == "val"]
    starts = [r for r in records if r["event"] == "start"]
    assert [s["resumed_step"] for s in starts] == [0, 150]
    first, last = gaps[0], gaps[-1]
    print(f"|student - teacher| 6D: untrained {first}, after 300 steps {last}")
    for scenario in first:
        # Measured 0.27 -> 0.08-0.10 in 300 steps; the bound leaves room for other CPUs' rounding.
        assert last[scenario] < 0.5 * first[scenario], (scenario, first, last)

    out = tmp_path / "model"
    subprocess.run([sys.executable, str(TRAIN), "export", str(tmp_path / "run" / "last.pt"), str(out)],
                   check=True, capture_output=True, text=True, timeout=600)
    manifest = verify_model_dir(out)
    assert manifest["body_model"] == {"kind": "smplh-neutral"}
    assert manifest["config"]["hidden_size"] == 32
    assert manifest["provenance"]["distilled_from"]["file"] == "teacher.pt"
    assert manifest["provenance"]["distilled_from"]["config"]["hidden_size"] == 48
    assert manifest["provenance"]["training"]["steps"] == 300

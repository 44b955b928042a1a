"""bench_ort.py's machine-readable output, as `hmdposer-loadtest model` reads it."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

TOOLS = Path(__file__).resolve().parents[1]
FIXTURE = TOOLS.parents[1] / "tests" / "fixtures" / "model-tiny"


def test_json_rows_per_batch_with_frames_per_call(tmp_path):
    out = tmp_path / "ort.json"
    subprocess.run(
        [sys.executable, str(TOOLS / "bench_ort.py"), str(FIXTURE), "--batch", "1", "3",
         "--frames-per-call", "2", "--steps", "5", "--json", str(out)],
        check=True, capture_output=True, text=True,
    )
    rows = json.loads(out.read_text())
    assert [r["batch"] for r in rows] == [1, 3]
    for r in rows:
        assert r["frames_per_call"] == 2
        assert r["calls"] == 5
        assert r["ms_per_call"] > 0
        assert abs(r["frames_per_s"] - r["batch"] * 2 / (r["ms_per_call"] / 1e3)) < 1e-6 * r["frames_per_s"]


def test_json_on_stdout_moves_the_human_lines_to_stderr():
    done = subprocess.run(
        [sys.executable, str(TOOLS / "bench_ort.py"), str(FIXTURE), "--batch", "2", "--seconds", "0.2", "--json", "-"],
        check=True, capture_output=True, text=True,
    )
    rows = json.loads(done.stdout)
    assert len(rows) == 1 and rows[0]["calls"] >= 3
    assert "ort fp32 1 thread(s) B=2" in done.stderr


def test_int8_times_the_dynamically_quantised_model():
    done = subprocess.run(
        [sys.executable, str(TOOLS / "bench_ort.py"), str(FIXTURE), "--batch", "1", "--steps", "3",
         "--int8", "--json", "-"],
        check=True, capture_output=True, text=True,
    )
    (row,) = json.loads(done.stdout)
    assert row["precision"] == "int8" and row["calls"] == 3 and row["ms_per_call"] > 0
    assert "ort int8 1 thread(s) B=1" in done.stderr

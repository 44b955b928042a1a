"""Time streaming steps (time = 1, state fed back) of a model directory with onnxruntime.

Example: python3 tools/model/bench_ort.py models/local/official-random --batch 1 32 --threads 1
A comparison point for the tract figures; the server itself runs tract.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import onnxruntime as ort

from hmdposer_model import synthetic_features


def time_steps(
    session: ort.InferenceSession, batch: int, hidden: int, num_lstm: int, steps: int
) -> tuple[np.ndarray, float]:
    """Wall milliseconds per step, and CPU milliseconds per step (robust to a busy machine)."""
    rng = np.random.default_rng(0)
    frames = synthetic_features(rng, batch, steps + 20)
    h = np.zeros((batch, num_lstm, hidden), np.float32)
    c = np.zeros_like(h)
    elapsed = []
    cpu_start = 0.0
    for t in range(frames.shape[1]):
        if t == 20:
            cpu_start = time.process_time()
        start = time.perf_counter()
        _, _, h, c = session.run(None, {"features": frames[:, t : t + 1], "h0": h, "c0": c})
        elapsed.append(time.perf_counter() - start)
    cpu_ms = (time.process_time() - cpu_start) * 1e3 / steps
    return np.array(elapsed[20:]) * 1e3, cpu_ms


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("model_dir", type=Path)
    parser.add_argument("--batch", type=int, nargs="+", default=[1, 32])
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--steps", type=int, default=200)
    args = parser.parse_args()

    manifest = json.loads((args.model_dir / "manifest.json").read_text())
    options = ort.SessionOptions()
    options.intra_op_num_threads = args.threads
    options.inter_op_num_threads = 1
    options.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    session = ort.InferenceSession(str(args.model_dir / "model.onnx"), options, providers=["CPUExecutionProvider"])
    state = manifest["state"]
    for batch in args.batch:
        ms, cpu_ms = time_steps(session, batch, state["hidden_size"], state["num_lstm"], args.steps)
        print(
            f"ort {args.threads} thread(s) B={batch}: mean {ms.mean():.3f} ms, p50 {np.median(ms):.3f} ms, "
            f"p90 {np.percentile(ms, 90):.3f} ms, min {ms.min():.3f} ms, per session {ms.mean() / batch:.3f} ms, "
            f"cpu/step {cpu_ms:.2f} ms"
        )


if __name__ == "__main__":
    main()

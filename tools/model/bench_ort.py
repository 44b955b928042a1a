"""Time streaming steps (state fed back) of a model directory with onnxruntime.

Example: python3 tools/model/bench_ort.py models/local/official-random --batch 1 32 --threads 1
A comparison point for the server's runtimes (native, native-bf16, tract). With --int8 it times
the same model dynamically quantised as a user would (onnxruntime's quantize_dynamic: int8
weights per output channel, activations quantised at run time), written to a temporary file.
`hmdposer-loadtest model` runs it with --frames-per-call, --seconds and --json - to put both
runtimes in one table.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import onnxruntime as ort

from hmdposer_model import synthetic_features

WARM_UP_CALLS = 20
# Distinct feature blocks cycled through a time-budgeted run (values do not change the cost).
FEATURE_BLOCKS = 64


def time_steps(
    session: ort.InferenceSession,
    batch: int,
    hidden: int,
    num_lstm: int,
    steps: int,
    frames_per_call: int = 1,
    seconds: float | None = None,
) -> tuple[np.ndarray, float]:
    """Wall milliseconds per call, and CPU milliseconds per call (robust to a busy machine).

    Runs `steps` timed calls, or as many as fit in `seconds` (at least 3) when it is given.
    """
    rng = np.random.default_rng(0)
    blocks = WARM_UP_CALLS + (steps if seconds is None else FEATURE_BLOCKS)
    frames = synthetic_features(rng, batch, blocks * frames_per_call)
    h = np.zeros((batch, num_lstm, hidden), np.float32)
    c = np.zeros_like(h)

    def call(t: int) -> float:
        nonlocal h, c
        block = frames[:, t * frames_per_call : (t + 1) * frames_per_call]
        start = time.perf_counter()
        _, _, h, c = session.run(None, {"features": block, "h0": h, "c0": c})
        return time.perf_counter() - start

    for t in range(WARM_UP_CALLS):
        call(t)
    cpu_start = time.process_time()
    elapsed = []
    began = time.perf_counter()
    t = 0
    while True:
        if seconds is None:
            if t >= steps:
                break
        elif len(elapsed) >= 3 and time.perf_counter() - began >= seconds:
            break
        elapsed.append(call(WARM_UP_CALLS + t % (blocks - WARM_UP_CALLS)))
        t += 1
    cpu_ms = (time.process_time() - cpu_start) * 1e3 / len(elapsed)
    return np.array(elapsed) * 1e3, cpu_ms


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("model_dir", type=Path)
    parser.add_argument("--batch", type=int, nargs="+", default=[1, 32])
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--frames-per-call", type=int, default=1, help="frames (time steps) per call")
    parser.add_argument("--seconds", type=float, help="time each batch size this long instead of --steps calls")
    parser.add_argument("--json", help="write the results as JSON to this file ('-': standard output)")
    parser.add_argument("--int8", action="store_true", help="time the quantize_dynamic int8 model instead")
    args = parser.parse_args()
    if args.frames_per_call < 1:
        parser.error("--frames-per-call must be at least 1")
    if args.seconds is not None and not args.seconds > 0:
        parser.error("--seconds must be positive")

    manifest = json.loads((args.model_dir / "manifest.json").read_text())
    options = ort.SessionOptions()
    options.intra_op_num_threads = args.threads
    options.inter_op_num_threads = 1
    options.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    with tempfile.TemporaryDirectory() as scratch:
        model = args.model_dir / "model.onnx"
        if args.int8:
            from onnxruntime.quantization import QuantType, quantize_dynamic

            quantized = Path(scratch) / "model.int8.onnx"
            quantize_dynamic(model, quantized, weight_type=QuantType.QInt8, per_channel=True)
            model = quantized
        session = ort.InferenceSession(str(model), options, providers=["CPUExecutionProvider"])
    precision = "int8" if args.int8 else "fp32"
    state = manifest["state"]
    # With JSON on standard output the human lines move to standard error.
    human = sys.stderr if args.json == "-" else sys.stdout
    rows = []
    for batch in args.batch:
        ms, cpu_ms = time_steps(
            session,
            batch,
            state["hidden_size"],
            state["num_lstm"],
            args.steps,
            args.frames_per_call,
            args.seconds,
        )
        frames = f", {args.frames_per_call} frames/call" if args.frames_per_call != 1 else ""
        print(
            f"ort {precision} {args.threads} thread(s) B={batch}{frames}: mean {ms.mean():.3f} ms, p50 {np.median(ms):.3f} ms, "
            f"p90 {np.percentile(ms, 90):.3f} ms, min {ms.min():.3f} ms, per session {ms.mean() / batch:.3f} ms, "
            f"cpu/step {cpu_ms:.2f} ms",
            file=human,
        )
        rows.append(
            {
                "batch": batch,
                "precision": precision,
                "frames_per_call": args.frames_per_call,
                "calls": len(ms),
                "ms_per_call": float(ms.mean()),
                "frames_per_s": batch * args.frames_per_call / (float(ms.mean()) / 1e3),
                "p50_ms": float(np.median(ms)),
                "cpu_ms_per_call": cpu_ms,
            }
        )
    if args.json == "-":
        json.dump(rows, sys.stdout)
        print()
    elif args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2) + "\n")


if __name__ == "__main__":
    main()

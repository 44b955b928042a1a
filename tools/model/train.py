"""Train the HMD-Poser network on `hmdposer-dataset/1` data with the official recipe, under a wall-clock budget.

  nice -n 19 python3 tools/model/train.py fit --data data/generated/v1 --run data/generated/run1 \
      --max-minutes 60 [--resume]
  python3 tools/model/train.py export data/generated/run1/last.pt models/default
  python3 tools/model/train.py probe --data data/generated/v1 --hidden 64 --batch 64
  nice -n 19 python3 tools/model/train.py distill --teacher pretrained_model_protocol1.pt \
      --data data/generated/v1 --run data/generated/distill1 --max-minutes 60 [--resume]

Official recipe (HMD-Poser options/train_config.yaml): 40-frame windows in all three scenarios, Adam
(lr 1e-3, eps 1e-6, x0.1 at 75 % of training), L1 losses (model/loss.py weights), dropout 0.05.
The budget replaces the epoch count: the decay happens at 75 % of --max-minutes.

`distill` trains a student (by default the embedded model's size) to reproduce a teacher
checkpoint in the official layout (e.g. the official weights): the teacher labels every window of
generated motion, so no motion-capture data is needed; the loss is L1 between the two networks'
6D rotations and (x0.1) betas. The student keeps the teacher's body model (SMPL-H neutral);
`export` writes it without a body file, for `--body-model` at serve time.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import sys
import time
from pathlib import Path

import numpy as np
import torch
from torch import nn

from hmdposer_model import HMDPoserNet, ModelConfig, export_model_dir
from hmdposer_model.checkpoint import load_checkpoint
from hmdposer_model.dataset import SCENARIOS, Split, WindowSampler, load_split, mask_scenario
from hmdposer_model.kinematics import OpenBody, anchor_to_head
from hmdposer_model.loss import LossWeights, pose_loss

REPO = Path(__file__).resolve().parents[2]
DEFAULT_BODY = REPO / "models" / "default" / "body.npz"
WARMUP_STEPS = 50
VAL_FRAMES_PER_CLIP = 1200


class Progress:
    """A one-line bar on a terminal, periodic plain lines otherwise (nohup logs stay readable)."""

    def __init__(self, total_s: float, every_s: float = 30.0):
        self.total_s, self.every_s = total_s, every_s
        self.tty = sys.stdout.isatty()
        self.last = -math.inf

    def update(self, elapsed_s: float, text: str) -> None:
        frac = min(1.0, elapsed_s / self.total_s)
        bar = "#" * int(30 * frac) + "-" * (30 - int(30 * frac))
        line = f"[{bar}] {100 * frac:5.1f}% {elapsed_s / 60:6.1f}/{self.total_s / 60:.0f} min {text}"
        if self.tty:
            print("\r" + line, end="", flush=True)
        elif elapsed_s - self.last >= self.every_s:
            print(line, flush=True)
            self.last = elapsed_s


class Log:
    def __init__(self, path: Path):
        self.handle = open(path, "a", buffering=1)

    def __call__(self, record: dict) -> None:
        record = {"time": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), **record}
        self.handle.write(json.dumps(record) + "\n")


def model_config(args) -> ModelConfig:
    return ModelConfig(
        hidden_size=args.hidden,
        num_layers=args.layers,
        nhead=args.nhead,
        block_num=args.blocks,
        dim_feedforward=args.dff,
        head_hidden=args.head_hidden,
    )


def build_model(config: ModelConfig, dropout: float) -> HMDPoserNet:
    model = HMDPoserNet(config)
    # TransformerEncoder deep-copies one layer; give each layer its own initial draw.
    for encoder in model.backbone.spatial_encoder:
        for layer in encoder.layers:
            layer.self_attn._reset_parameters()
            layer.linear1.reset_parameters()
            layer.linear2.reset_parameters()
    for module in model.modules():
        if isinstance(module, nn.Dropout):
            module.p = dropout
    return model


def learning_rate(args, step: int, elapsed_s: float) -> float:
    warmup = min(1.0, (step + 1) / WARMUP_STEPS)
    decayed = elapsed_s >= args.decay_at * args.max_minutes * 60
    return args.lr * warmup * (0.1 if decayed else 1.0)


@torch.no_grad()
def validate(model: HMDPoserNet, body: OpenBody, split: Split) -> dict[str, float]:
    """Head-anchored MPJPE (cm) per scenario on the first frames of every clip, whole-sequence forward."""
    model.eval()
    result = {}
    for scenario in SCENARIOS:
        errors = []
        for index in range(len(split.names)):
            clip = {k: v[:VAL_FRAMES_PER_CLIP] for k, v in split.clip(index).items()}
            pose6d, betas = model.forward_sequence(mask_scenario(clip["input_feat"], scenario)[None])
            _, _, joints = body.pose(pose6d[0], betas[0])
            anchored = anchor_to_head(joints, clip["gt_positions"])
            errors.append(float((anchored - clip["gt_positions"]).norm(dim=-1).mean()) * 100)
        result[scenario] = float(np.mean(errors))
    model.train()
    return result


def save_checkpoint(path: Path, model, optimizer, state: dict, args, generator, extra: dict | None = None) -> None:
    payload = {
        "state_dict": model.state_dict(),
        "optimizer": optimizer.state_dict(),
        "state": state,
        "args": vars(args),
        "config": model.config.to_json(),
        "torch_rng": torch.get_rng_state(),
        "numpy_rng": generator.bit_generator.state,
        **(extra or {}),
    }
    tmp = path.with_suffix(".tmp")
    torch.save(payload, tmp)
    os.replace(tmp, path)  # a crash mid-write never leaves a truncated checkpoint


def resume(last: Path, model, optimizer, generator, teacher_sha: str | None = None) -> dict:
    """Loads `last` into the model, optimizer and random generators; returns the run state."""
    payload = torch.load(last, map_location="cpu", weights_only=False)
    if payload["config"] != model.config.to_json():
        sys.exit(f"--resume: {last} has config {payload['config']}, arguments give {model.config.to_json()}")
    if payload.get("teacher", {}).get("sha256") != teacher_sha:
        sys.exit(f"--resume: {last} was distilled from another teacher (or is not a distillation run)")
    model.load_state_dict(payload["state_dict"])
    optimizer.load_state_dict(payload["optimizer"])
    torch.set_rng_state(payload["torch_rng"])
    generator.bit_generator.state = payload["numpy_rng"]
    state = payload["state"]
    print(f"resumed at step {state['step']}, {state['elapsed_s'] / 60:.1f} min", flush=True)
    return state


def open_run(args) -> tuple[Path, Log, np.random.Generator]:
    """Where fit and distill begin: threads, the run directory and its log, both seeds."""
    torch.set_num_threads(args.threads)
    run = Path(args.run)
    run.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(args.seed)
    return run / "last.pt", Log(run / "train.log.jsonl"), np.random.default_rng(args.seed)


def trainee(args, generator: np.random.Generator):
    """The data splits, the window sampler, the network to train and its optimizer."""
    train = load_split(Path(args.data) / "train.npz")
    test = load_split(Path(args.data) / "test.npz")
    sampler = WindowSampler(train, args.window, generator)
    model = build_model(model_config(args), args.dropout)
    optimizer = torch.optim.Adam(model.parameters(), lr=args.lr, eps=1e-6)
    return train, test, sampler, model, optimizer


def fit(args) -> None:
    last, log, generator = open_run(args)
    body = OpenBody(Path(args.body))
    train, test, sampler, model, optimizer = trainee(args, generator)
    state = {"step": 0, "elapsed_s": 0.0, "windows": 0, "best_val": None, "history": []}
    if args.resume and last.exists():
        state = resume(last, model, optimizer, generator)
    params = sum(p.numel() for p in model.parameters())
    log({"event": "start", "params": params, "config": model.config.to_json(), "args": vars(args),
         "train_samples": train.num_samples, "test_samples": test.num_samples, "resumed_step": state["step"]})
    print(f"{params} parameters, {train.num_samples} training samples", flush=True)

    weights = LossWeights()
    budget_s = args.max_minutes * 60
    progress = Progress(budget_s)
    next_ckpt = state["elapsed_s"] + args.ckpt_every_min * 60
    next_val = state["elapsed_s"] + args.val_every_min * 60 if state["step"] else 0.0
    running: dict[str, float] = {}
    # The budget is wall-clock time including validation and checkpoints, summed over resumes.
    session_start, elapsed_before = time.monotonic(), state["elapsed_s"]
    state["windows_per_epoch"] = sampler.windows_per_epoch
    model.train()
    while state["elapsed_s"] < budget_s:
        lr = learning_rate(args, state["step"], state["elapsed_s"])
        for group in optimizer.param_groups:
            group["lr"] = lr
        batch = sampler.batch(args.batch)
        pose6d, betas = model.forward_sequence(batch["input_feat"])
        total, terms = pose_loss(body, pose6d, betas, batch, weights)
        if not torch.isfinite(total):
            sys.exit(f"non-finite loss at step {state['step']}: {terms}")
        optimizer.zero_grad(set_to_none=True)
        total.backward()
        optimizer.step()
        state["step"] += 1
        state["windows"] += args.batch
        state["elapsed_s"] = elapsed_before + time.monotonic() - session_start
        terms["total"] = float(total.detach())
        for name, value in terms.items():
            running[name] = 0.98 * running.get(name, value) + 0.02 * value
        epochs = state["windows"] / sampler.windows_per_epoch
        progress.update(state["elapsed_s"], f"step {state['step']} ep {epochs:.1f} lr {lr:.0e} loss {running['total']:.4f}")
        if state["step"] % args.log_every == 0:
            log({"event": "train", "step": state["step"], "elapsed_s": round(state["elapsed_s"], 1), "lr": lr,
                 "epochs": round(epochs, 3), **{k: round(v, 5) for k, v in running.items()}})
        if state["elapsed_s"] >= next_val:
            val_began = time.monotonic()
            val = validate(model, body, test)
            record = {"step": state["step"], "elapsed_s": round(state["elapsed_s"], 1), "mpjpe_cm": val,
                      "train_loss": round(running["total"], 5)}
            state["history"].append(record)
            log({"event": "val", **record, "val_s": round(time.monotonic() - val_began, 1)})
            print(f"\nval step {state['step']}: MPJPE cm {json.dumps({k: round(v, 2) for k, v in val.items()})}", flush=True)
            next_val = state["elapsed_s"] + args.val_every_min * 60
        if state["elapsed_s"] >= next_ckpt:
            save_checkpoint(last, model, optimizer, state, args, generator)
            next_ckpt = state["elapsed_s"] + args.ckpt_every_min * 60
    val = validate(model, body, test)
    state["history"].append({"step": state["step"], "elapsed_s": round(state["elapsed_s"], 1), "mpjpe_cm": val,
                             "train_loss": round(running.get("total", float("nan")), 5)})
    state["finished"] = True
    save_checkpoint(last, model, optimizer, state, args, generator)
    log({"event": "end", "step": state["step"], "elapsed_s": round(state["elapsed_s"], 1), "mpjpe_cm": val})
    print(f"\ndone: step {state['step']}, {state['elapsed_s'] / 60:.1f} min, val MPJPE cm {val}", flush=True)


@torch.no_grad()
def teacher_targets(teacher: HMDPoserNet, split: Split) -> dict[str, list[tuple[torch.Tensor, torch.Tensor]]]:
    """Per scenario, each held-out clip's masked input and the teacher's 6D rotations for it:
    computed once, as the teacher never changes."""
    targets = {}
    for scenario in SCENARIOS:
        inputs = [mask_scenario(split.clip(i)["input_feat"][:VAL_FRAMES_PER_CLIP], scenario)[None]
                  for i in range(len(split.names))]
        targets[scenario] = [(x, teacher.forward_sequence(x)[0]) for x in inputs]
    return targets


@torch.no_grad()
def agreement(student: HMDPoserNet, targets: dict) -> dict[str, float]:
    """Mean |student - teacher| of the 6D rotation entries per scenario, on held-out clips."""
    student.eval()
    result = {
        scenario: float(np.mean([float((student.forward_sequence(x)[0] - want).abs().mean()) for x, want in pairs]))
        for scenario, pairs in targets.items()
    }
    student.train()
    return result


def distill(args) -> None:
    last, log, generator = open_run(args)
    teacher, teacher_sha = load_checkpoint(Path(args.teacher), nhead=args.teacher_nhead)
    teacher.requires_grad_(False)
    train, test, sampler, model, optimizer = trainee(args, generator)
    targets = teacher_targets(teacher, test)
    state = {"step": 0, "elapsed_s": 0.0, "windows": 0, "history": []}
    if args.resume and last.exists():
        state = resume(last, model, optimizer, generator, teacher_sha)
    teacher_info = {"file": Path(args.teacher).name, "sha256": teacher_sha, "config": teacher.config.to_json()}

    def checkpoint() -> None:
        save_checkpoint(last, model, optimizer, state, args, generator, {"teacher": teacher_info})

    def evaluate() -> None:
        record = {"step": state["step"], "elapsed_s": round(state["elapsed_s"], 1),
                  "teacher_gap_6d": agreement(model, targets)}
        state["history"].append(record)
        log({"event": "val", **record})
        print(f"\nstep {state['step']}: |student - teacher| 6D {json.dumps({k: round(v, 4) for k, v in record['teacher_gap_6d'].items()})}", flush=True)

    log({"event": "start", "mode": "distill", "teacher": teacher_info, "config": model.config.to_json(),
         "args": vars(args), "resumed_step": state["step"]})
    if state["step"] == 0:
        evaluate()  # the untrained student: what the agreement is measured against
    budget_s = args.max_minutes * 60
    progress = Progress(budget_s)
    next_ckpt = state["elapsed_s"] + args.ckpt_every_min * 60
    next_val = state["elapsed_s"] + args.val_every_min * 60
    running = None
    session_start, elapsed_before = time.monotonic(), state["elapsed_s"]
    state["windows_per_epoch"] = sampler.windows_per_epoch
    model.train()
    while state["elapsed_s"] < budget_s and (args.max_steps is None or state["step"] < args.max_steps):
        lr = learning_rate(args, state["step"], state["elapsed_s"])
        for group in optimizer.param_groups:
            group["lr"] = lr
        x = sampler.batch(args.batch)["input_feat"]
        with torch.no_grad():
            want_pose, want_betas = teacher.forward_sequence(x)
        pose6d, betas = model.forward_sequence(x)
        loss = (pose6d - want_pose).abs().mean() + 0.1 * (betas - want_betas).abs().mean()
        if not torch.isfinite(loss):
            sys.exit(f"non-finite loss at step {state['step']}")
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
        state["step"] += 1
        state["windows"] += args.batch
        state["elapsed_s"] = elapsed_before + time.monotonic() - session_start
        running = float(loss) if running is None else 0.98 * running + 0.02 * float(loss)
        progress.update(state["elapsed_s"], f"step {state['step']} lr {lr:.0e} loss {running:.4f}")
        if state["step"] % args.log_every == 0:
            log({"event": "train", "step": state["step"], "elapsed_s": round(state["elapsed_s"], 1), "lr": lr,
                 "loss": round(running, 5)})
        if state["elapsed_s"] >= next_val:
            evaluate()
            next_val = state["elapsed_s"] + args.val_every_min * 60
        if state["elapsed_s"] >= next_ckpt:
            checkpoint()
            next_ckpt = state["elapsed_s"] + args.ckpt_every_min * 60
    evaluate()
    state["finished"] = True
    checkpoint()
    log({"event": "end", "step": state["step"], "elapsed_s": round(state["elapsed_s"], 1)})
    print(f"\ndone: step {state['step']}, {state['elapsed_s'] / 60:.1f} min", flush=True)


def probe(args) -> None:
    """Parameters, forward FLOPs per frame and training throughput of one configuration."""
    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    train = load_split(Path(args.data) / "train.npz")
    sampler = WindowSampler(train, args.window, np.random.default_rng(args.seed))
    body = OpenBody(Path(args.body))
    model = build_model(model_config(args), args.dropout)
    optimizer = torch.optim.Adam(model.parameters(), lr=args.lr, eps=1e-6)
    params = sum(p.numel() for p in model.parameters())
    from torch.utils.flop_counter import FlopCounterMode

    with torch.no_grad(), FlopCounterMode(display=False) as counter:
        model.forward_sequence(torch.zeros(1, 100, 135))
    flops_per_frame = counter.get_total_flops() / 100
    steps, began = 0, time.monotonic()
    while time.monotonic() - began < args.probe_seconds:
        batch = sampler.batch(args.batch)
        pose6d, betas = model.forward_sequence(batch["input_feat"])
        total, _ = pose_loss(body, pose6d, betas, batch, LossWeights())
        optimizer.zero_grad()
        total.backward()
        optimizer.step()
        steps += 1
    seconds = time.monotonic() - began
    frames = steps * args.batch * len(SCENARIOS) * args.window
    print(json.dumps({"config": model.config.to_json(), "batch_windows": args.batch, "params": params,
                      "mflop_per_frame_forward": round(flops_per_frame / 1e6, 3), "steps": steps,
                      "s_per_step": round(seconds / steps, 3), "train_frames_per_s": round(frames / seconds),
                      "windows_per_s": round(steps * args.batch / seconds, 1)}), flush=True)


def export(args) -> None:
    payload = torch.load(args.checkpoint, map_location="cpu", weights_only=False)
    model = HMDPoserNet(ModelConfig(**payload["config"]))
    model.load_state_dict(payload["state_dict"])
    model.eval()
    out = Path(args.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    from hmdposer_model.manifest import sha256_file

    if "teacher" in payload:
        return export_distilled(args, payload, model, out, sha256_file)
    body_src = Path(payload["args"]["body"])
    if (out / "body.npz").resolve() != body_src.resolve():
        shutil.copyfile(body_src, out / "body.npz")

    train_args = payload["args"]
    with np.load(Path(train_args["data"]) / "train.npz") as data:
        data_meta = json.loads(data["meta"].tobytes().decode("utf-8"))
        offsets = data["sample_offsets"]
    state = payload["state"]
    provenance = {
        "source": "trained-by-hmdposer",
        "tool": "tools/model/train.py",
        "checkpoint": Path(args.checkpoint).name,
        "checkpoint_sha256": sha256_file(Path(args.checkpoint)),
        "training": {
            "recipe": "HMD-Poser official: 40-frame windows x 3 scenarios, Adam lr 1e-3 eps 1e-6, "
                      "x0.1 at 75 % of the budget, L1 weights root 1 / local 5 / global 1 / joints 1 / smooth 0.5 / shape 0.1",
            "batch_windows": train_args["batch"],
            "window": train_args["window"],
            "dropout": train_args["dropout"],
            "seed": train_args["seed"],
            "steps": state["step"],
            "epochs": round(state["windows"] / state["windows_per_epoch"], 2),
            "wall_time_min": round(state["elapsed_s"] / 60, 1),
            "threads": train_args["threads"],
            "last_val_mpjpe_cm": state["history"][-1]["mpjpe_cm"] if state["history"] else None,
        },
        "data": {"generator": "tools/motion/make_dataset.py", "train_clips": len(offsets) - 1,
                 "train_samples": int(offsets[-1]), "train_minutes": round(int(offsets[-1]) / 3600, 1),
                 "meta": data_meta},
    }
    manifest = export_model_dir(model, out, provenance, "open-body", "body.npz")
    print(f"wrote {out} (onnx sha256 {manifest['onnx_sha256']}, {(out / 'model.onnx').stat().st_size} bytes)")


def export_distilled(args, payload, model, out, sha256_file) -> None:
    """A distilled student: the teacher's body model (SMPL-H, never shipped), its provenance."""
    state = payload["state"]
    provenance = {
        "source": "trained-by-hmdposer",
        "tool": "tools/model/train.py distill",
        "checkpoint": Path(args.checkpoint).name,
        "checkpoint_sha256": sha256_file(Path(args.checkpoint)),
        "distilled_from": payload["teacher"],
        "training": {
            "recipe": "distillation: L1 to the teacher's 6D rotations + 0.1 x betas on generated motion windows",
            "steps": state["step"],
            "wall_time_min": round(state["elapsed_s"] / 60, 1),
            "last_teacher_gap_6d": state["history"][-1]["teacher_gap_6d"] if state["history"] else None,
        },
    }
    manifest = export_model_dir(model, out, provenance, "smplh-neutral")
    print(f"wrote {out} (onnx sha256 {manifest['onnx_sha256']}; serve it with --body-model <SMPL-H model.npz>)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    for name in ("fit", "probe", "distill"):
        p = sub.add_parser(name)
        p.add_argument("--data", required=True, help="directory with train.npz and test.npz")
        p.add_argument("--body", default=str(DEFAULT_BODY))
        p.add_argument("--hidden", type=int, default=64)
        p.add_argument("--layers", type=int, default=1)
        p.add_argument("--nhead", type=int, default=4)
        p.add_argument("--blocks", type=int, default=2)
        p.add_argument("--dff", type=int, default=128)
        p.add_argument("--head-hidden", type=int, default=128)
        p.add_argument("--dropout", type=float, default=0.05)
        p.add_argument("--batch", type=int, default=64, help="windows per step (x3 scenarios)")
        p.add_argument("--window", type=int, default=40)
        p.add_argument("--lr", type=float, default=1e-3)
        p.add_argument("--seed", type=int, default=0)
        p.add_argument("--threads", type=int, default=1, help="1 beats 2 on a shared, oversubscribed machine (OpenMP spin-waits)")
        if name == "distill":
            p.add_argument("--teacher", required=True, help="checkpoint in the official layout (e.g. pretrained_model_protocol1.pt)")
            p.add_argument("--teacher-nhead", type=int, default=8, help="the teacher's attention heads (official 8)")
            p.add_argument("--max-steps", type=int, help="stop after this many steps even within the budget")
        if name in ("fit", "distill"):
            p.add_argument("--run", required=True)
            p.add_argument("--max-minutes", type=float, required=True)
            p.add_argument("--decay-at", type=float, default=0.75, help="fraction of the budget")
            p.add_argument("--resume", action="store_true")
            p.add_argument("--ckpt-every-min", type=float, default=2.0)
            p.add_argument("--val-every-min", type=float, default=5.0)
            p.add_argument("--log-every", type=int, default=10)
        else:
            p.add_argument("--probe-seconds", type=float, default=60.0)
    p = sub.add_parser("export")
    p.add_argument("checkpoint")
    p.add_argument("out_dir")
    args = parser.parse_args()
    {"fit": fit, "probe": probe, "distill": distill, "export": export}[args.command](args)


if __name__ == "__main__":
    main()

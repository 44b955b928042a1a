"""Generate the open training/evaluation set: procedural VR motion plus retargeted DeepMimic
clips on the open body, with HMD-Poser inputs synthesised as in the official prepare_data.py.

Writes <out>/<split>.npz (layout in docs/datasets.md). Output is derived from the pybullet
clips at run time: keep it out of the repository.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import time

import numpy as np

import deepmimic
import devices
import inputs
import procedural
from skeleton import Body, DEFAULT_BODY, to_6d

DATASET_FORMAT = "hmdposer-dataset/1"
STREAM_KEYS = ("head_rot", "head_pos", "hand_rot", "hand_pos", "imu_rot", "imu_acc")


def clip_record(name: str, clip: dict, rng, noise: float, device_noise=None) -> dict:
    """Official dataloader fields (frames 1..T-1) plus the raw streams (frames 0..T-1).
    `device_noise` (profile, controller pose, cm, deg): the head and hands as a headset and
    controllers on a user the profile's offsets fit only within that noise, read back with the
    nominal offsets as the server does."""
    streams = inputs.sensor_streams(clip["global"], clip["joints"])
    feed = inputs.add_sensor_noise(streams, rng, noise) if noise > 0 else streams
    if device_noise is not None:
        profile, pose, cm, deg = device_noise
        nominal = devices.offsets(profile, pose)
        user = devices.perturbed(nominal, rng, cm, deg)
        feed = devices.read(devices.render(feed, user), nominal)
    n = len(clip["joints"]) - 1
    return {
        "name": name,
        "input_feat": inputs.FEATURES(feed).astype(np.float32),
        "gt_local_pose": to_6d(clip["local"][1:]).reshape(n, -1).astype(np.float32),
        "gt_global_pose": to_6d(clip["global"][1:]).reshape(n, -1).astype(np.float32),
        "gt_positions": clip["joints"][1:].astype(np.float32),
        "gt_betas": np.tile(clip["betas"], (n, 1)).astype(np.float32),
        "poses": clip["poses"].astype(np.float32),
        "trans": clip["trans"].astype(np.float32),
        **{f"stream_{k}": feed[k].astype(np.float32) for k in STREAM_KEYS},
    }


def check_clip(clip: dict) -> list[str]:
    problems = []
    lowest = float(clip["joints"][..., 2].min())
    if lowest < -1e-6:
        problems.append(f"joint below the floor ({lowest:.3f} m)")
    if not np.isfinite(clip["poses"]).all():
        problems.append("non-finite pose")
    return problems


def procedural_clips(body, rng, seconds: float, clip_seconds: tuple, prefix: str):
    made, rejected = 0.0, {}
    index = 0
    while made < seconds:
        duration = float(rng.uniform(*clip_seconds))
        clip = procedural.generate(body, rng, duration)
        limits = procedural.limit_violations(clip["local"])
        problems = check_clip(clip) + [f"joint {j} past its limit" for j in limits["joints_over"]]
        if problems:
            for problem in problems:
                rejected[problem] = rejected.get(problem, 0) + 1
            continue
        yield f"{prefix}/{index:05d}", clip
        made += duration
        index += 1
    print(f"  procedural {prefix}: {index} clips, {made:.0f} s, {rejected} rejected")


def deepmimic_clips(body, rng, names, variants: int):
    for name in names:
        for v in range(variants):
            betas = procedural.sample_betas(rng)
            mirror = v % 2 == 1  # every other variant is the left-right mirror image
            clip = deepmimic.retarget(body, name, betas, float(rng.uniform(0, 2 * np.pi)),
                                      tuple(rng.uniform(-1, 1, 2)), mirror=mirror)
            if check_clip(clip):
                continue
            yield f"deepmimic/{name}/{v}{'m' if mirror else ''}", clip


def write_split(path: pathlib.Path, records: list[dict], meta: dict) -> None:
    sample_keys = ("input_feat", "gt_local_pose", "gt_global_pose", "gt_positions", "gt_betas")
    frame_keys = ("poses", "trans") + tuple(f"stream_{k}" for k in STREAM_KEYS)
    out = {k: np.concatenate([r[k] for r in records]) for k in sample_keys + frame_keys}
    out["sample_offsets"] = np.cumsum([0] + [len(r["input_feat"]) for r in records]).astype(np.int64)
    out["frame_offsets"] = np.cumsum([0] + [len(r["poses"]) for r in records]).astype(np.int64)
    out["names"] = np.array([r["name"] for r in records])
    out["betas"] = np.stack([r["gt_betas"][0] for r in records])
    out["format"] = np.frombuffer(DATASET_FORMAT.encode(), dtype=np.uint8)
    out["meta"] = np.frombuffer(json.dumps(meta, sort_keys=True).encode(), dtype=np.uint8)
    np.savez_compressed(path, **out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=pathlib.Path, required=True)
    parser.add_argument("--body", type=pathlib.Path, default=DEFAULT_BODY)
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--train-minutes", type=float, default=60.0)
    parser.add_argument("--test-minutes", type=float, default=6.0)
    parser.add_argument("--clip-seconds", type=float, nargs=2, default=(20.0, 40.0))
    parser.add_argument("--deepmimic-variants", type=int, default=4)
    parser.add_argument("--noise", type=float, default=0.0,
                        help="sensor noise scale on the inputs (0: clean; 1: documented magnitudes)")
    parser.add_argument("--device-profile", default="openxr-grip",
                        help="device profile the head and hands are rendered with (devices.py)")
    parser.add_argument("--controller-pose", default="grip", choices=("grip", "aim"))
    parser.add_argument("--device-offset-noise", type=float, nargs=2, default=(0.0, 0.0),
                        metavar=("CM", "DEG"),
                        help="per-clip error of the profile's offsets on the user (0 0: inputs are "
                             "the joints exactly)")
    args = parser.parse_args()
    cm, deg = args.device_offset_noise
    device_noise = ((args.device_profile, args.controller_pose, cm, deg)
                    if cm > 0 or deg > 0 else None)
    body = Body(args.body)
    args.out.mkdir(parents=True, exist_ok=True)
    train_dm = [n for n in deepmimic.clip_names() if n not in deepmimic.HELD_OUT]
    splits = {
        "train": (args.train_minutes, train_dm, args.seed),
        "test": (args.test_minutes, list(deepmimic.HELD_OUT), args.seed + 1000),
    }
    for split, (minutes, dm_names, seed) in splits.items():
        started = time.time()
        rng = np.random.default_rng(seed)
        records = []
        for name, clip in procedural_clips(body, rng, minutes * 60, args.clip_seconds, f"procedural/{split}"):
            records.append(clip_record(name, clip, rng, args.noise, device_noise))
        for name, clip in deepmimic_clips(body, rng, dm_names, args.deepmimic_variants):
            records.append(clip_record(name, clip, rng, args.noise, device_noise))
        meta = {"split": split, "seed": seed, "fps": 60, "noise": args.noise,
                "device_offset_noise": None if device_noise is None else {
                    "profile": device_noise[0], "controller_pose": device_noise[1],
                    "cm": cm, "deg": deg},
                "body_provenance_seed": body.provenance["seed"], "deepmimic_clips": dm_names,
                "generator": "tools/motion/make_dataset.py"}
        path = args.out / f"{split}.npz"
        write_split(path, records, meta)
        frames = sum(len(r["poses"]) for r in records)
        print(f"{split}: {len(records)} clips, {frames} frames ({frames / 60 / 60:.1f} min), "
              f"{path.stat().st_size / 1e6:.1f} MB, {time.time() - started:.1f} s")


if __name__ == "__main__":
    main()

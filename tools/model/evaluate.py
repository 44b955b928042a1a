"""HMD-Poser's evaluation metrics for a model directory, run the way the server runs it, in
Python: the reference `hmdposer eval` is tested against (tests/eval_golden.rs).

  python3 tools/model/evaluate.py models/default --data data/generated/v1/test.npz \
      [--mean-pose-from data/generated/v1/train.npz] [--parity-checkpoint RUN/last.pt] [--json out.json]

Every clip is streamed through onnxruntime frame by frame from the zero state, carrying hn/cn,
in each scenario. Metrics follow the official test.py / utils/metrics.py: per-clip means averaged
over clips; predicted joints shifted so joint 15 (head) equals the ground truth's; MPJRE over the
axis-angle components of joints 1..21 (wrapped to +-pi); 60 Hz velocities and jitter.
Baselines: a constant standing pose (the mean training pose, upright, turned to the HMD's heading,
head-anchored), and the model in its HMD-only scenario for the IMU rows.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np
import onnxruntime as ort
import torch
from scipy.spatial.transform import Rotation

from hmdposer_model import verify_model_dir
from hmdposer_model.dataset import SCENARIOS, Split, load_split, mask_scenario
from hmdposer_model.kinematics import HEAD_JOINT, OpenBody, anchor_to_head, matrix_to_sixd, sixd_to_matrix

FPS = 60
UPPER = [3, 6, 9, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]
LOWER = [0, 1, 2, 4, 5, 7, 8, 10, 11]
HANDS = [20, 21]
METRICS = ("MPJRE", "MPJPE", "MPJVE", "Jitter", "H-PE", "U-PE", "L-PE", "R-PE")
SCENARIO_LABELS = {"hmd": "HMD", "hmd-2imu": "HMD+2IMUs", "hmd-3imu": "HMD+3IMUs"}
# Table 1 of the paper (AMASS protocol 1, official model): MPJRE deg, MPJPE cm, MPJVE cm/s.
PAPER = {"hmd": (2.29, 3.15, 17.52), "hmd-2imu": (1.88, 2.30, 13.34), "hmd-3imu": (1.79, 2.01, 12.70)}
# The body's rest frame is y up, facing +z; root orientations include the +90 deg x turn to z up.
REST_FORWARD = np.array([0.0, 0.0, 1.0])
R_UP = Rotation.from_euler("x", 90, degrees=True).as_matrix()
REST_POSE = np.broadcast_to(np.eye(3), (22, 3, 3))


def stream_onnx(session: ort.InferenceSession, features: np.ndarray, hidden: int, num_lstm: int):
    """Frame-by-frame inference from the zero state, carrying the LSTM state: [T, 132], [T, 16]."""
    h = np.zeros((1, num_lstm, hidden), np.float32)
    c = np.zeros_like(h)
    poses, betas = [], []
    for frame in features.astype(np.float32):
        pose6d, beta, h, c = session.run(None, {"features": frame[None, None], "h0": h, "c0": c})
        poses.append(pose6d[0, 0])
        betas.append(beta[0, 0])
    return np.stack(poses), np.stack(betas)


def axis_angle(pose6d: torch.Tensor) -> np.ndarray:
    """[T, 132] -> [T, 22, 3] axis-angle of the orthonormalised rotations."""
    mats = sixd_to_matrix(pose6d.reshape(-1, 22, 6)).reshape(-1, 3, 3).double().numpy()
    return Rotation.from_matrix(mats).as_rotvec().reshape(-1, 22, 3)


def clip_metrics(pred_pose6d, pred_betas, gt: dict, body: OpenBody) -> dict[str, float]:
    """The official metrics for one clip; positions in metres in, reported units out."""
    _, _, joints = body.pose(pred_pose6d, pred_betas)
    gt_pos = gt["gt_positions"].double()
    pred_pos = anchor_to_head(joints.double(), gt_pos)
    diff = axis_angle(gt["gt_local_pose"])[:, 1:] - axis_angle(pred_pose6d)[:, 1:]
    diff = (diff + np.pi) % (2 * np.pi) - np.pi
    err = (pred_pos - gt_pos).norm(dim=-1)
    vel_err = ((pred_pos[1:] - pred_pos[:-1]) - (gt_pos[1:] - gt_pos[:-1])).mul(FPS).norm(dim=-1)

    def jitter(p):
        return ((p[3:] - 3 * p[2:-1] + 3 * p[1:-2] - p[:-3]) * FPS**3).norm(dim=-1).mean().item()

    return {
        "MPJRE": float(np.abs(diff).mean() * 180 / math.pi),
        "MPJPE": err.mean().item() * 100,
        "MPJVE": vel_err.mean().item() * 100,
        # Reported in 10^2 m/s^3, the unit of the paper's tables.
        "Jitter": jitter(pred_pos) / 100,
        "GT-Jitter": jitter(gt_pos) / 100,
        "H-PE": err[:, HANDS].mean().item() * 100,
        "U-PE": err[:, UPPER].mean().item() * 100,
        "L-PE": err[:, LOWER].mean().item() * 100,
        "R-PE": err[:, 0].mean().item() * 100,
    }


def mean_local_pose(train_path: Path) -> np.ndarray:
    """Chordal mean of every joint's local rotation over the training split: [22, 3, 3]."""
    with np.load(train_path) as data:
        local = torch.from_numpy(data["gt_local_pose"].astype(np.float32))
    mats = sixd_to_matrix(local.reshape(-1, 22, 6)).double().mean(dim=0).numpy()
    u, _, vt = np.linalg.svd(mats)
    fix = np.linalg.det(u @ vt)
    u[:, :, -1] *= fix[:, None]
    return u @ vt


def heading_root(head_global: np.ndarray) -> np.ndarray:
    """Upright root orientations [T, 3, 3] turned to the HMD's horizontal heading."""
    forward = head_global @ REST_FORWARD
    rest_forward = R_UP @ REST_FORWARD
    yaw = np.arctan2(forward[:, 1], forward[:, 0]) - math.atan2(rest_forward[1], rest_forward[0])
    return Rotation.from_euler("z", yaw[:, None]).as_matrix() @ R_UP


def constant_pose_prediction(mean_pose: np.ndarray, gt: dict) -> tuple[torch.Tensor, torch.Tensor]:
    """The standing-pose baseline: mean local pose, root from the HMD heading, zero betas."""
    frames = gt["gt_global_pose"].shape[0]
    head = sixd_to_matrix(gt["gt_global_pose"].reshape(frames, 22, 6)[:, HEAD_JOINT]).double().numpy()
    local = np.broadcast_to(mean_pose, (frames, 22, 3, 3)).copy()
    local[:, 0] = heading_root(head)
    pose6d = matrix_to_sixd(torch.from_numpy(local)).reshape(frames, 132).float()
    return pose6d, torch.zeros(frames, 16)


def average(rows: list[dict]) -> dict[str, float]:
    return {key: float(np.mean([r[key] for r in rows])) for key in rows[0]}


GROUPS = {"held-out": ("deepmimic/", "held-out DeepMimic"), "procedural": ("procedural/", "procedural test")}


def clip_groups(split: Split, which: str = "all") -> dict[str, list[int]]:
    return {
        title: [i for i, n in enumerate(split.names) if n.startswith(prefix)]
        for key, (prefix, title) in GROUPS.items()
        if which in ("all", key)
    }


def print_table(title: str, rows: list[tuple[str, dict]]) -> None:
    print(f"\n{title}")
    header = f"{'method / input':<40}" + "".join(f"{m:>9}" for m in METRICS)
    print(header)
    print("-" * len(header))
    for label, values in rows:
        cells = "".join(f"{values[m]:9.2f}" if m in values else f"{'-':>9}" for m in METRICS)
        print(f"{label:<40}{cells}")


def parity(checkpoint: Path, session, split: Split, hidden: int, num_lstm: int) -> dict[str, float]:
    """Max |ONNX streaming (T=1, carried state) - PyTorch whole-sequence| on the first held-out clip."""
    from hmdposer_model import HMDPoserNet, ModelConfig

    payload = torch.load(checkpoint, map_location="cpu", weights_only=False)
    model = HMDPoserNet(ModelConfig(**payload["config"]))
    model.load_state_dict(payload["state_dict"])
    model.eval()
    index = clip_groups(split)["held-out DeepMimic"][0]
    clip = split.clip(index)
    result = {"clip": split.names[index], "frames": int(clip["input_feat"].shape[0])}
    for scenario in SCENARIOS:
        features = mask_scenario(clip["input_feat"], scenario)
        with torch.no_grad():
            ref_pose, ref_betas = model.forward_sequence(features[None])
        pose, betas = stream_onnx(session, features.numpy(), hidden, num_lstm)
        result[scenario] = max(float(np.abs(pose - ref_pose[0].numpy()).max()),
                               float(np.abs(betas - ref_betas[0].numpy()).max()))
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("model_dir", type=Path)
    parser.add_argument("--data", type=Path, required=True, help="test split npz (hmdposer-dataset/1)")
    parser.add_argument("--mean-pose-from", type=Path, help="training split npz for the constant-pose baseline")
    parser.add_argument("--parity-checkpoint", type=Path, help="training checkpoint to compare ONNX against")
    parser.add_argument("--group", choices=("all", *GROUPS), default="all", help="which test clips to stream")
    parser.add_argument("--json", type=Path, help="write all numbers here")
    args = parser.parse_args()

    manifest = verify_model_dir(args.model_dir)
    body_file = manifest["body_model"].get("file")
    if manifest["body_model"]["kind"] != "open-body" or body_file is None:
        sys.exit("evaluate: needs a model directory that ships its open body (body_model.file)")
    body = OpenBody(args.model_dir / body_file)
    hidden, num_lstm = manifest["state"]["hidden_size"], manifest["state"]["num_lstm"]
    options = ort.SessionOptions()
    options.intra_op_num_threads = 1
    session = ort.InferenceSession(str(args.model_dir / "model.onnx"), options, providers=["CPUExecutionProvider"])
    split = load_split(args.data)
    mean_pose = mean_local_pose(args.mean_pose_from) if args.mean_pose_from else None

    results: dict = {"model_dir": str(args.model_dir), "data": str(args.data), "groups": {}}
    groups = clip_groups(split, args.group)
    predictions = {}
    for index in sorted(i for indices in groups.values() for i in indices):
        clip = split.clip(index)
        for scenario in SCENARIOS:
            pose, betas = stream_onnx(session, mask_scenario(clip["input_feat"], scenario).numpy(), hidden, num_lstm)
            predictions[index, scenario] = (torch.from_numpy(pose), torch.from_numpy(betas))
    for group, indices in groups.items():
        if not indices:
            continue
        rows, table = {}, []
        for scenario in SCENARIOS:
            rows[scenario] = average([clip_metrics(*predictions[i, scenario], split.clip(i), body) for i in indices])
            table.append((f"ours, {SCENARIO_LABELS[scenario]}", rows[scenario]))
        table.append(("ours in HMD mode (IMU rows' baseline)", rows["hmd"]))
        if mean_pose is not None:
            rows["constant-pose"] = average(
                [clip_metrics(*constant_pose_prediction(mean_pose, split.clip(i)), split.clip(i), body) for i in indices]
            )
            table.append(("constant mean pose (any input)", rows["constant-pose"]))
            rows["rest-pose"] = average(
                [clip_metrics(*constant_pose_prediction(REST_POSE, split.clip(i)), split.clip(i), body) for i in indices]
            )
            table.append(("constant rest T-pose (any input)", rows["rest-pose"]))
        for scenario, (mpjre, mpjpe, mpjve) in PAPER.items():
            table.append((f"paper Table 1, {SCENARIO_LABELS[scenario]}", {"MPJRE": mpjre, "MPJPE": mpjpe, "MPJVE": mpjve}))
        frames = sum(split.clip(i)["input_feat"].shape[0] for i in indices)
        print_table(f"{group}: {len(indices)} clips, {frames} frames (GT jitter {rows['hmd']['GT-Jitter']:.2f})", table)
        results["groups"][group] = {"clips": [split.names[i] for i in indices], "frames": frames, "metrics": rows}
    if args.parity_checkpoint:
        results["parity"] = parity(args.parity_checkpoint, session, split, hidden, num_lstm)
        print(f"\nparity ONNX streaming vs PyTorch: {json.dumps(results['parity'])}")
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n")


if __name__ == "__main__":
    main()

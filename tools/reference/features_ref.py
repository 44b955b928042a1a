"""Golden fixtures for the feature pipeline (frame -> convention -> resample -> features).

An independent numpy implementation of the official prepare_data.py feature equations (rotation
matrices, np.linalg.inv for the deltas, the official row-vector form (p_hand - p_head) @ R_head)
applied to a smooth synthetic motion defined analytically in the model's z-up world with SMPL
joint frames. Writes, under tests/fixtures/features/:

  frames_zup.jsonl, frames_openxr.jsonl, frames_unity.jsonl
      the motion sampled at exactly 60 Hz, as raw client frames in each convention
  frames_openxr_{72,90,120}hz.jsonl
      the same motion at higher device rates, +-1 ms timestamp jitter, a few dropped samples
  features.npz
      hmd, hmd_2imu, hmd_3imu: [T, 135] float64 expected features of the 60 Hz ticks

Run from the repository root:  python3 tools/reference/features_ref.py
Deterministic (fixed seed): rerunning reproduces the committed values exactly.
"""

import json
import os

import numpy as np

OUT_DIR = os.path.join("tests", "fixtures", "features")
TICKS = 96
RATE_HZ = 60.0
HIGH_RATES_HZ = (72, 90, 120)
HIGH_RATE_TICKS = 48  # the high-rate files cover the first 0.8 s
JITTER_S = 1e-3
DROPPED_PER_FILE = 3
SEED = 20261212
GRAVITY = np.array([0.0, 0.0, -9.80665])

# Convention maps, as documented in docs/conventions.md.
XR_TO_MODEL = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # +90 deg about x
JOINT_IN_XR_DEVICE = np.diag([-1.0, 1.0, -1.0])  # 180 deg about y
MIRROR_Z = np.diag([1.0, 1.0, -1.0])  # Unity <-> OpenXR handedness change

# SMPL rest joint frame (x left, y up, z forward) standing upright in z-up, facing +y.
UPRIGHT = np.stack([[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]], axis=1)

PARTS = ["head", "left_hand", "right_hand", "left_leg", "right_leg", "pelvis"]
SCENARIO_MASKS = {
    "hmd": [(18, 36), (54, 72), (126, 135)],
    "hmd_2imu": [(30, 36), (66, 72), (132, 135)],
    "hmd_3imu": [],
}


def rodrigues(w):
    """Rotation matrix of the rotation vector w (3,)."""
    angle = np.linalg.norm(w)
    if angle < 1e-15:
        return np.eye(3)
    k = w / angle
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + np.sin(angle) * kx + (1.0 - np.cos(angle)) * kx @ kx


def rot_z(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def wave(t, amps, freqs, phases):
    """Component i is amps[i] * sin(2 pi freqs[i] t + phases[i])."""
    return np.array([a * np.sin(2.0 * np.pi * f * t + p) for a, f, p in zip(amps, freqs, phases)])


# Per part: (rotation-vector amplitudes rad, frequencies Hz, phases rad). Peak angular speeds
# stay below ~3 rad/s and peak linear speeds below ~1 m/s: brisk but ordinary VR motion.
ROTATION_WAVES = {
    "head": ((0.25, 0.35, 0.15), (0.5, 0.4, 0.7), (0.0, 1.0, 2.0)),
    "left_hand": ((0.6, 0.4, 0.5), (0.8, 0.6, 0.9), (0.3, 1.7, 0.9)),
    "right_hand": ((0.5, 0.6, 0.4), (0.7, 0.9, 0.6), (2.1, 0.4, 1.3)),
    "left_leg": ((0.5, 0.1, 0.1), (0.9, 0.5, 0.6), (0.0, 0.5, 1.0)),
    "right_leg": ((0.5, 0.1, 0.1), (0.9, 0.5, 0.6), (3.1, 2.0, 0.2)),
    "pelvis": ((0.1, 0.2, 0.08), (0.9, 0.45, 0.6), (0.4, 0.1, 2.2)),
}


def heading(t):
    """Body yaw: a slow turn, so nothing stays aligned with a world axis."""
    return 0.3 + 0.4 * t


def rotation(part, t):
    amps, freqs, phases = ROTATION_WAVES[part]
    return rot_z(heading(t)) @ UPRIGHT @ rodrigues(wave(t, amps, freqs, phases))


def position(part, t):
    head = np.array([0.2, -0.1, 1.62]) + np.array([0.3 * t, 0.2 * t, 0.0]) + wave(
        t, (0.05, 0.06, 0.02), (0.6, 0.5, 1.1), (0.0, 0.7, 0.2))
    if part == "head":
        return head
    side = 1.0 if part == "left_hand" else -1.0
    yaw = rot_z(heading(t))
    rest = yaw @ np.array([-side * 0.25, 0.25, -0.45])  # body-left is -x when facing +y
    swing = wave(t, (0.15, 0.2, 0.12), (0.8, 0.7, 0.9), (side, 0.5 * side, 1.0))
    return head + rest + swing


def free_acceleration(part, t):
    """World free acceleration, m/s^2 (any smooth signal: the features pass it through)."""
    phase = {"left_leg": 0.0, "right_leg": np.pi, "pelvis": 0.5}[part]
    return wave(t, (1.5, 2.0, 3.0), (0.9, 0.7, 1.8), (phase, phase + 0.3, phase + 1.1))


def sample(t):
    """All part poses at time t in the model world: {part: (R, p or None, a or None)}."""
    out = {}
    for part in PARTS:
        r = rotation(part, t)
        if part in ("head", "left_hand", "right_hand"):
            out[part] = (r, position(part, t), None)
        else:
            out[part] = (r, None, free_acceleration(part, t))
    return out


def six_d(m):
    """Official matrot2sixd: first column then second column; m [..., 3, 3]."""
    return np.concatenate([m[..., :, 0], m[..., :, 1]], axis=-1)


def delta(m):
    """inv(R(t-1)) @ R(t) with identity on the first tick; m [T, 3, 3]."""
    out = np.empty_like(m)
    out[0] = np.eye(3)
    out[1:] = np.linalg.inv(m[:-1]) @ m[1:]
    return out


def position_delta(p):
    out = np.zeros_like(p)
    out[1:] = p[1:] - p[:-1]
    return out


def features(samples):
    """The 135-value vectors [T, 135] of consecutive 60 Hz samples, scenario hmd-3imu."""
    rot = {part: np.stack([s[part][0] for s in samples]) for part in PARTS}
    pos = {part: np.stack([s[part][1] for s in samples]) for part in PARTS[:3]}
    acc = {part: np.stack([s[part][2] for s in samples]) for part in PARTS[3:]}
    head_r, head_p = rot["head"], pos["head"]
    hands = ["left_hand", "right_hand"]
    in_head_r = {h: np.transpose(head_r, (0, 2, 1)) @ rot[h] for h in hands}
    # Official row-vector form: (p_hand - p_head) @ R_head, one row per frame.
    in_head_p = {h: np.einsum("ti,tij->tj", pos[h] - head_p, head_r) for h in hands}
    columns = (
        [six_d(rot[p]) for p in PARTS]
        + [six_d(delta(rot[p])) for p in PARTS]
        + [pos[p] for p in PARTS[:3]]
        + [position_delta(pos[p]) for p in PARTS[:3]]
        + [six_d(in_head_r[h]) for h in hands]
        + [six_d(delta(in_head_r[h])) for h in hands]
        + [in_head_p[h] for h in hands]
        + [position_delta(in_head_p[h]) for h in hands]
        + [acc[p] for p in PARTS[3:]]
    )
    out = np.concatenate(columns, axis=1)
    assert out.shape == (len(samples), 135)
    return out


def masked(f, scenario):
    f = f.copy()
    for a, b in SCENARIO_MASKS[scenario]:
        f[:, a:b] = 0.0
    return f


def quat_xyzw(m):
    """Unit quaternion (x, y, z, w) of a rotation matrix (Shepperd's method), w >= 0."""
    tr = np.trace(m)
    if tr > 0.0:
        s = 2.0 * np.sqrt(1.0 + tr)
        q = np.array([(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s])
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        q = np.zeros(4)
        q[i] = 0.25 * s
        q[j] = (m[j, i] + m[i, j]) / s
        q[k] = (m[k, i] + m[i, k]) / s
        q[3] = (m[k, j] - m[j, k]) / s
    q /= np.linalg.norm(q)
    return -q if q[3] < 0.0 else q


def to_convention(convention, r_joint, p, a):
    """Model-world joint pose -> what a client in `convention` reports: (R_device, p, raw accel).

    The raw accelerometer reading is the specific force in the sensor frame, gravity included:
    f = R_sensor^T (a - g), with R_sensor the sensor frame in the model world.
    """
    if convention == "zup":
        r_dev, p_out, r_sensor_model = r_joint, p, r_joint
    else:
        r_dev = XR_TO_MODEL.T @ r_joint @ JOINT_IN_XR_DEVICE.T
        p_out = None if p is None else XR_TO_MODEL.T @ p
        r_sensor_model = XR_TO_MODEL @ r_dev
    f = None if a is None else r_sensor_model.T @ (a - GRAVITY)
    if convention == "unity":
        r_dev = MIRROR_Z @ r_dev @ MIRROR_Z
        p_out = None if p_out is None else MIRROR_Z @ p_out
        f = None if f is None else MIRROR_Z @ f
    return r_dev, p_out, f


def f32_text(x):
    """x rounded to float32, in its shortest decimal form that reads back as that float32."""
    x32 = np.float32(x)
    text = np.format_float_positional(x32, unique=True, trim="0")
    # Readers parse to f64 and round to f32; make sure that lands on the same value.
    assert np.float32(float(text)) == x32, (x, text)
    return text


def compact_json(value):
    """JSON with float32 leaves (np.float32) in shortest form and everything else as json."""
    if isinstance(value, dict):
        return "{" + ",".join(json.dumps(k) + ":" + compact_json(v) for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(compact_json(v) for v in value) + "]"
    if isinstance(value, np.float32):
        return f32_text(value)
    return json.dumps(value)


def f32_list(v):
    return [np.float32(x) for x in v]


def frame_json(t, seq, s, convention):
    frame = {"time_s": float(t), "seq": seq}
    for part in PARTS:
        r, p, a = to_convention(convention, *s[part])
        if p is not None:
            frame[part] = {"position": f32_list(p), "orientation": f32_list(quat_xyzw(r))}
        else:
            frame[part + "_imu"] = {"orientation": f32_list(quat_xyzw(r)), "acceleration": f32_list(a)}
    return compact_json(frame)


def write_lines(name, lines):
    with open(os.path.join(OUT_DIR, name), "w") as f:
        f.write("\n".join(lines) + "\n")


def high_rate_times(rate, rng):
    """Jittered device timestamps covering every 60 Hz tick; the first is exactly 0."""
    last_tick = (HIGH_RATE_TICKS - 1) / RATE_HZ
    count = int(np.ceil(last_tick * rate)) + 2
    times = np.arange(count) / rate
    # Microsecond timestamps, as device clocks report them.
    times[1:] = np.round(times[1:] + rng.uniform(-JITTER_S, JITTER_S, count - 1), 6)
    # Drop a few interior samples (never the first or the last two, which close the range).
    dropped = rng.choice(np.arange(1, count - 2), DROPPED_PER_FILE, replace=False)
    return np.delete(times, dropped)


def main():
    os.makedirs(OUT_DIR, exist_ok=True)
    times = np.arange(TICKS) / RATE_HZ
    samples = [sample(t) for t in times]
    for convention in ("zup", "openxr", "unity"):
        write_lines(f"frames_{convention}.jsonl",
                    [frame_json(t, k, s, convention) for k, (t, s) in enumerate(zip(times, samples))])

    rng = np.random.default_rng(SEED)
    for rate in HIGH_RATES_HZ:
        ts = high_rate_times(rate, rng)
        write_lines(f"frames_openxr_{rate}hz.jsonl", [frame_json(t, k, sample(t), "openxr") for k, t in enumerate(ts)])

    full = features(samples)
    np.savez_compressed(os.path.join(OUT_DIR, "features.npz"),
                        **{name: masked(full, name) for name in SCENARIO_MASKS})


if __name__ == "__main__":
    main()

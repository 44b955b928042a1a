"""Activity catalogue of the procedural generator: random VR-like activity segments, each a set
of per-frame controls (locomotion, posture, gaze, hand targets), cross-faded into one timeline.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.ndimage import gaussian_filter1d

BLEND_S = 0.7  # cross-fade length between consecutive activities

# Scalar controls and their neutral (standing still, looking ahead) values.
NEUTRAL = {
    "v_fwd": 0.0, "v_side": 0.0, "yaw_rate": 0.0, "style": 0.0, "height": 1.0,
    "pelvis_fwd": 0.0, "pelvis_side": 0.0, "pelvis_z": 0.0, "stance_width": 0.0, "toe_out": 0.12,
    "front_l": 0.0, "front_r": 0.0, "kneel_l": 0.0, "kneel_r": 0.0,
    "lean_pitch": 0.0, "lean_roll": 0.0, "torso_yaw": 0.0, "gaze_yaw": 0.0, "gaze_pitch": 0.1,
    "arm_l": 0.0, "arm_r": 0.0,  # weight of the activity's hand target over the relaxed arm
    "twist_l": 0.0, "twist_r": 0.0, "flex_l": 0.0, "flex_r": 0.0,
}
HAND_KEYS = ("hand_l", "hand_r")  # wrist targets (out, up, fwd) from the shoulder, chest frame


@dataclass
class Static:
    """Body measures the activities need (metres)."""
    thigh: float
    shank: float
    upper_arm: float
    forearm: float
    hip_half_width: float
    standing_leg: float  # hip height above the flat ankle when standing

    @property
    def arm(self) -> float:
        return self.upper_arm + self.forearm


@dataclass
class Segment:
    kind: str
    start: float
    end: float
    controls: dict = field(default_factory=dict)  # name -> callable(t_local) -> array
    events: list = field(default_factory=list)  # ("jump"|"kick", time, params)


def smooth_noise(rng, n, dt, timescale, amplitude):
    """Band-limited noise with roughly unit-amplitude excursions times `amplitude`."""
    white = rng.standard_normal(n + 200)
    sigma = max(timescale / dt / 2.0, 1.0)
    smooth = gaussian_filter1d(white, sigma)[100:100 + n]
    return amplitude * smooth / max(np.std(smooth), 1e-9)


def envelope(t, rise, hold_end, fall):
    """0 -> 1 over [0, rise], 1 until hold_end, -> 0 over [hold_end, hold_end + fall]."""
    up = np.clip(t / rise, 0, 1)
    down = np.clip(1 - (t - hold_end) / fall, 0, 1)
    x = np.minimum(up, down)
    return x * x * (3 - 2 * x)


def const(value):
    return lambda t: np.full_like(t, value, dtype=np.float64)


def noise_fn(rng, dur, timescale, amplitude, offset=0.0):
    dt = 1 / 60
    samples = smooth_noise(rng, int(dur / dt) + 120, dt, timescale, amplitude) + offset
    return lambda t: np.interp(t, np.arange(len(samples)) * dt, samples)


# --- activities -------------------------------------------------------------------------

def idle(rng, dur, st):
    c = {
        "pelvis_side": noise_fn(rng, dur, 3.0, rng.uniform(0.006, 0.018)),
        "pelvis_fwd": noise_fn(rng, dur, 3.0, 0.006),
        "gaze_yaw": noise_fn(rng, dur, rng.uniform(0.8, 2.0), rng.uniform(0.3, 0.9)),
        "gaze_pitch": noise_fn(rng, dur, 1.5, 0.2, rng.uniform(-0.1, 0.3)),
        "torso_yaw": noise_fn(rng, dur, 3.0, 0.1),
        "lean_roll": noise_fn(rng, dur, 3.0, 0.03),
    }
    return c, []


def reach(rng, dur, st):
    side = rng.choice(["l", "r", "both"])
    t_rise = rng.uniform(0.5, 1.0)
    t_hold = rng.uniform(0.4, 1.5)
    target = np.array([rng.uniform(-0.15, 0.45), rng.uniform(-0.55, 0.45), rng.uniform(0.25, 0.6)])
    target *= st.arm / 0.55
    low = max(0.0, -target[1] / st.arm - 0.4)
    env = lambda t: envelope(t, t_rise, t_rise + t_hold, t_rise)
    c = {"gaze_yaw": lambda t: env(t) * np.arctan2(-target[0] if side == "r" else target[0], 1.5),
         "gaze_pitch": lambda t: 0.1 + env(t) * (0.35 - target[1]),
         "lean_pitch": lambda t: env(t) * (0.15 + 1.2 * low),
         "height": lambda t: 1 - env(t) * 0.35 * low}
    for s in ("l", "r"):
        if side in (s, "both"):
            c[f"hand_{s}"] = lambda t, tg=target: np.broadcast_to(tg, (len(t), 3))
            c[f"arm_{s}"] = env
            c[f"twist_{s}"] = const(rng.uniform(-0.8, 0.4))
    return c, []


def point(rng, dur, st):
    s = rng.choice(["l", "r"])
    yaw, pitch = rng.uniform(-0.3, 1.0), rng.uniform(-0.4, 0.5)
    d = np.array([np.sin(yaw) * np.cos(pitch), np.sin(pitch), np.cos(yaw) * np.cos(pitch)])
    env = lambda t: envelope(t, 0.5, dur - 1.0, 0.5)
    sign = 1 if s == "l" else -1
    return {f"hand_{s}": lambda t: np.broadcast_to(0.95 * st.arm * d, (len(t), 3)),
            f"arm_{s}": env, f"twist_{s}": const(-1.2),
            "gaze_yaw": lambda t: env(t) * sign * yaw * 0.8,
            "gaze_pitch": lambda t: 0.1 - env(t) * pitch}, []


def wave(rng, dur, st):
    s = rng.choice(["l", "r"])
    freq, amp = rng.uniform(1.5, 2.6), rng.uniform(0.06, 0.12)
    base = np.array([0.28, 0.32, 0.12]) * st.arm / 0.55
    env = lambda t: envelope(t, 0.6, dur - 1.2, 0.6)

    def hand(t):
        out = np.broadcast_to(base, (len(t), 3)).copy()
        out[:, 0] += amp * np.sin(2 * np.pi * freq * t) * env(t)
        return out
    return {f"hand_{s}": hand, f"arm_{s}": env, "gaze_yaw": noise_fn(rng, dur, 1.0, 0.3)}, []


def two_hand(rng, dur, st):
    period, radius = rng.uniform(1.5, 4.0), rng.uniform(0.03, 0.14)
    centre = np.array([-(st.hip_half_width + 0.08) + rng.uniform(0.0, 0.1),
                       rng.uniform(-0.3, 0.05), rng.uniform(0.32, 0.5)]) * st.arm / 0.55
    phase = rng.uniform(0, 2 * np.pi)
    env = lambda t: envelope(t, 0.7, dur - 1.4, 0.7)
    c = {"gaze_pitch": lambda t: 0.1 + env(t) * (0.3 - centre[1]),
         "lean_pitch": lambda t: env(t) * 0.1}
    for s, sign in (("l", 1), ("r", -1)):
        def hand(t, sign=sign):
            a = 2 * np.pi * t / period + phase
            out = np.broadcast_to(centre, (len(t), 3)).copy()
            out[:, 0] += sign * radius * np.cos(a) * 0.5
            out[:, 1] += sign * radius * np.sin(a)  # wheel-like: hands move in opposition
            return out
        c[f"hand_{s}"] = hand
        c[f"arm_{s}"] = env
        c[f"twist_{s}"] = const(-0.5)
    return c, []


def walk(rng, dur, st):
    mode = rng.choice(["forward", "forward", "curve", "backward", "side", "diagonal"])
    fwd, side, yaw_rate = 0.0, 0.0, 0.0
    if mode in ("forward", "curve"):
        fwd = rng.uniform(0.5, 1.5)
        yaw_rate = rng.uniform(-0.7, 0.7) if mode == "curve" else rng.uniform(-0.1, 0.1)
    elif mode == "backward":
        fwd = -rng.uniform(0.3, 0.9)
    elif mode == "side":
        side = rng.choice([-1, 1]) * rng.uniform(0.3, 0.8)
    else:
        fwd, side = rng.uniform(0.4, 0.9), rng.choice([-1, 1]) * rng.uniform(0.3, 0.6)
    env = lambda t: envelope(t, 0.5, dur - 1.0, 0.5)
    return {"v_fwd": lambda t: fwd * env(t), "v_side": lambda t: side * env(t),
            "yaw_rate": lambda t: yaw_rate * env(t),
            "gaze_yaw": noise_fn(rng, dur, 1.5, 0.25), "height": const(0.985)}, []


def turn(rng, dur, st):
    rate = rng.choice([-1, 1]) * rng.uniform(0.8, 1.6)
    env = lambda t: envelope(t, 0.4, dur - 0.8, 0.4)
    return {"yaw_rate": lambda t: rate * env(t), "gaze_yaw": lambda t: 0.4 * np.sign(rate) * env(t)}, []


def jog(rng, dur, st):
    speed = rng.uniform(1.6, 2.8)
    yaw_rate = rng.choice([0.0, rng.uniform(-0.5, 0.5)])
    env = lambda t: envelope(t, 0.8, dur - 1.6, 0.8)
    return {"v_fwd": lambda t: speed * env(t), "yaw_rate": lambda t: yaw_rate * env(t),
            "style": env, "lean_pitch": lambda t: env(t) * rng.uniform(0.05, 0.15)}, []


def crouch(rng, dur, st):
    h, lean = rng.uniform(0.72, 0.85), rng.uniform(0.2, 0.5)
    env = lambda t: envelope(t, 0.8, dur - 1.6, 0.8)
    reach_low = np.array([rng.uniform(0.0, 0.3), -rng.uniform(0.3, 0.5), rng.uniform(0.3, 0.5)])
    s = rng.choice(["l", "r", "none"])
    c = {"height": lambda t: 1 - env(t) * (1 - h), "lean_pitch": lambda t: env(t) * lean,
         "pelvis_fwd": lambda t: -env(t) * 0.06, "stance_width": lambda t: env(t) * 0.04,
         "gaze_pitch": lambda t: 0.1 + env(t) * 0.2}
    if s != "none":
        c[f"hand_{s}"] = lambda t: np.broadcast_to(reach_low * st.arm / 0.55, (len(t), 3))
        c[f"arm_{s}"] = lambda t: envelope(t, 1.2, dur - 1.8, 0.6)
    return c, []


def squat(rng, dur, st):
    h, lean = rng.uniform(0.48, 0.62), rng.uniform(0.35, 0.6)
    env = lambda t: envelope(t, 1.0, dur - 2.0, 1.0)
    hands = np.array([0.0, -0.1, 0.45]) * st.arm / 0.55
    c = {"height": lambda t: 1 - env(t) * (1 - h), "lean_pitch": lambda t: env(t) * lean,
         "pelvis_fwd": lambda t: -env(t) * 0.14, "stance_width": lambda t: env(t) * 0.1,
         "toe_out": lambda t: 0.12 + env(t) * 0.2, "gaze_pitch": lambda t: 0.1 - env(t) * 0.1}
    for s in ("l", "r"):
        c[f"hand_{s}"] = lambda t: np.broadcast_to(hands, (len(t), 3))
        c[f"arm_{s}"] = env
    return c, []


def kneel(rng, dur, st):
    s = rng.choice(["l", "r"])
    front = "r" if s == "l" else "l"
    env = lambda t: envelope(t, 1.2, dur - 2.4, 1.2)
    knee_fwd = 0.08  # knee slightly ahead of the hip
    knee_z = 0.07  # knee joint centre above the floor when resting on it
    hip_height = knee_z + np.sqrt(st.thigh**2 - knee_fwd**2)
    h = (hip_height + 0.01 - 0.08) / (0.985 * st.standing_leg)  # 0.08: flat ankle height
    c = {"height": lambda t: 1 - env(t) * (1 - h), f"kneel_{s}": env,
         f"front_{front}": lambda t: env(t) * 0.42 * st.standing_leg,
         "gaze_pitch": lambda t: 0.1 + env(t) * rng.uniform(0.0, 0.4)}
    reach_low = np.array([rng.uniform(0.0, 0.2), -0.45, 0.4]) * st.arm / 0.55
    c[f"hand_{front}"] = lambda t: np.broadcast_to(reach_low, (len(t), 3))
    c[f"arm_{front}"] = lambda t: envelope(t, 1.8, dur - 2.8, 0.8)
    return c, []


def lunge(rng, dur, st):
    s = rng.choice(["l", "r"])
    rear = "r" if s == "l" else "l"
    depth = rng.uniform(0.35, 0.5) * st.standing_leg
    env = lambda t: envelope(t, 0.9, dur - 1.8, 0.9)
    return {f"front_{s}": lambda t: env(t) * depth, f"front_{rear}": lambda t: -env(t) * depth * 0.6,
            "height": lambda t: 1 - env(t) * rng.uniform(0.15, 0.25),
            "pelvis_fwd": lambda t: env(t) * depth * 0.15}, []


def jump(rng, dur, st):
    count = int(rng.integers(1, 4))
    events = []
    t = 0.8
    for _ in range(count):
        if t > dur - 1.0:
            break  # land (and recover) inside the segment
        events.append(("jump", t, {"height": rng.uniform(0.1, 0.3), "forward": rng.choice([0.0, rng.uniform(0.2, 0.6)])}))
        t += rng.uniform(1.1, 1.5)
    takeoffs = np.array([at for _, at, _ in events])
    bump = lambda u, centre, width: np.exp(-(((u - centre) / width) ** 2))

    def hand(t):
        # Arms swing back while crouching for the take-off, then forward and up.
        u = t[:, None] - takeoffs[None, :]
        swing = (-0.6 * bump(u, -0.2, 0.12) + 1.9 * bump(u, 0.12, 0.18)).sum(axis=1)
        return np.stack([np.full_like(t, 0.12), -np.cos(swing), np.sin(swing) + 0.08], axis=1) * 0.95 * st.arm
    env = lambda t: envelope(t, 0.4, dur - 0.8, 0.4)
    return {"gaze_pitch": const(0.0), "hand_l": hand, "hand_r": hand, "arm_l": env, "arm_r": env}, events


def kick(rng, dur, st):
    s = rng.choice(["l", "r"])
    events = [("kick", 0.6, {"side": s, "height": rng.uniform(0.25, 0.7) * st.standing_leg,
                             "reach": rng.uniform(0.45, 0.7) * st.standing_leg, "duration": rng.uniform(0.7, 1.0)})]
    env = lambda t: envelope(t - 0.4, 0.3, 0.8, 0.4)
    other = "r" if s == "l" else "l"
    return {"lean_pitch": lambda t: -env(t) * 0.15,
            f"hand_{other}": lambda t: np.broadcast_to(np.array([0.35, -0.1, 0.25]) * st.arm / 0.55, (len(t), 3)),
            f"arm_{other}": env}, events


def lean(rng, dur, st):
    roll = rng.choice([-1, 1]) * rng.uniform(0.15, 0.45)
    pitch = rng.uniform(-0.15, 0.5)
    env = lambda t: envelope(t, 0.6, dur - 1.2, 0.6)
    return {"lean_roll": lambda t: env(t) * roll, "lean_pitch": lambda t: env(t) * pitch,
            "pelvis_side": lambda t: -env(t) * np.sign(roll) * 0.05,
            "torso_yaw": lambda t: env(t) * rng.uniform(-0.3, 0.3)}, []


def dance(rng, dur, st):
    beat = rng.uniform(1.6, 2.3)
    bounce = rng.uniform(0.02, 0.05)
    step = rng.uniform(0.0, 0.5)
    env = lambda t: envelope(t, 0.6, dur - 1.2, 0.6)
    up = rng.uniform(0.1, 0.5)

    def hand(sign):
        def f(t):
            a = np.pi * beat * t + (0 if sign > 0 else np.pi)
            return np.stack([0.25 + 0.08 * np.cos(a), up * np.sin(a) + 0.05, 0.25 + 0.05 * np.sin(2 * a)],
                            axis=-1) * st.arm / 0.55
        return f
    return {"pelvis_z": lambda t: -env(t) * bounce * (0.5 + 0.5 * np.cos(2 * np.pi * beat * t)),
            "v_side": lambda t: env(t) * step * np.sin(np.pi * beat * t / 2),
            "torso_yaw": lambda t: env(t) * 0.25 * np.sin(np.pi * beat * t / 2),
            "lean_roll": lambda t: env(t) * 0.08 * np.sin(np.pi * beat * t),
            "hand_l": hand(1), "hand_r": hand(-1), "arm_l": env, "arm_r": env,
            "gaze_yaw": noise_fn(rng, dur, 1.0, 0.3)}, []


ACTIVITIES = {
    # name: (builder, duration range s, relative frequency)
    "idle": (idle, (2.5, 7.0), 1.2), "reach": (reach, (2.5, 4.5), 1.2),
    "point": (point, (2.0, 4.0), 0.6), "wave": (wave, (2.0, 4.0), 0.5),
    "two_hand": (two_hand, (3.0, 6.0), 0.8), "walk": (walk, (3.0, 9.0), 1.6),
    "turn": (turn, (2.0, 3.5), 0.6), "jog": (jog, (3.0, 7.0), 0.6),
    "crouch": (crouch, (2.5, 5.0), 0.5), "squat": (squat, (3.0, 5.0), 0.5),
    "kneel": (kneel, (4.0, 7.0), 0.4), "lunge": (lunge, (2.5, 4.0), 0.4),
    "jump": (jump, (2.5, 4.5), 0.4), "kick": (kick, (2.0, 2.8), 0.4),
    "lean": (lean, (2.0, 4.0), 0.5), "dance": (dance, (4.0, 8.0), 0.5),
}


def sample_schedule(rng, duration, kinds=None, in_order=False):
    """Activity sequence covering [0, duration): list of Segment. Random among `kinds` (all by
    default, by relative frequency), or `kinds` cycled in order."""
    names = list(ACTIVITIES) if kinds is None else list(kinds)
    weights = np.array([ACTIVITIES[n][2] for n in names])
    segments, t, last = [], 0.0, None
    while t < duration:
        p = weights * np.array([0.2 if n == last else 1.0 for n in names])
        if in_order:
            name = names[len(segments) % len(names)]
        else:
            name = names[rng.choice(len(names), p=p / p.sum())]
        lo, hi = ACTIVITIES[name][1]
        dur = float(rng.uniform(lo, hi))
        segments.append(Segment(name, t, t + dur))
        t += dur
        last = name
    return segments


def build_controls(rng, segments, st, n, dt):
    """Blend every segment's controls into per-frame arrays; returns (controls, events)."""
    t = np.arange(n) * dt
    keys = list(NEUTRAL) + list(HAND_KEYS)
    acc = {k: np.zeros((n, 3)) if k in HAND_KEYS else np.zeros(n) for k in keys}
    total = np.zeros(n)
    hand_w = {"l": np.zeros(n), "r": np.zeros(n)}
    events = []
    for seg in segments:
        builder = ACTIVITIES[seg.kind][0]
        dur = seg.end - seg.start
        controls, seg_events = builder(rng, dur, st)
        seg.controls = controls
        events += [(kind, seg.start + at, params) for kind, at, params in seg_events]
        w = np.clip((t - seg.start + BLEND_S / 2) / BLEND_S, 0, 1) * np.clip((seg.end + BLEND_S / 2 - t) / BLEND_S, 0, 1)
        w = w * w * (3 - 2 * w)
        local = np.clip(t - seg.start, 0, dur)
        for k in NEUTRAL:
            value = controls[k](local) if k in controls else np.full(n, NEUTRAL[k])
            acc[k] += w * np.asarray(value, dtype=np.float64)
        for s, k in (("l", "hand_l"), ("r", "hand_r")):
            if k in controls:
                # Hand targets blend by (segment weight x arm weight) so that a fading
                # target is never pulled toward a meaningless zero.
                arm_w = w * controls[f"arm_{s}"](local)
                acc[k] += arm_w[:, None] * controls[k](local)
                hand_w[s] += arm_w
        total += w
    total = np.maximum(total, 1e-9)
    out = {k: acc[k] / total for k in NEUTRAL}
    for s, k in (("l", "hand_l"), ("r", "hand_r")):
        out[k] = acc[k] / np.maximum(hand_w[s], 1e-9)[:, None]
    return out, sorted(events, key=lambda e: e[1])

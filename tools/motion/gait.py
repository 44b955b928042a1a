"""Footstep planning for the generator: a gait phase drives alternating steps while moving,
corrective steps keep the stance under the body while standing, and jumps/kicks are scripted
swings. Planted feet do not move; swings are min-jerk with heel-strike and toe-off pitch.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ik import rot_x, rot_z
from skeleton import R_UP

GRAVITY = 9.81
BALL_CLEARANCE = 0.015  # ball joint height above the floor with the foot flat
MIN_PLANT_GAP = 0.16  # closest two planted ankles may stand (horizontal)
SWING_BOW = 0.035  # outward bow of a stepping foot's path at mid-swing


@dataclass
class FootGeometry:
    ball: np.ndarray  # ankle -> ball joint, body frame
    heel: np.ndarray  # ankle -> heel contact point, body frame
    ball_floor: np.ndarray  # ankle -> floor point under the ball, body frame
    side: float  # +1 left foot, -1 right foot

    @classmethod
    def from_rest(cls, rest: np.ndarray, side: int) -> "FootGeometry":
        ankle, ball = (7, 10) if side > 0 else (8, 11)
        vec = rest[ball] - rest[ankle]
        height = BALL_CLEARANCE - vec[1]
        return cls(ball=vec, heel=np.array([0.0, -height, -0.055]),
                   ball_floor=vec + np.array([0.0, -BALL_CLEARANCE, 0.0]), side=float(side))

    @property
    def ankle_height(self) -> float:
        return float(-self.heel[1])


def heading(yaw: np.ndarray) -> np.ndarray:
    """Body frame (x left, y up, z forward) -> world for a body turned by yaw about z."""
    return rot_z(yaw) @ R_UP


def foot_pose(geom: FootGeometry, flat: np.ndarray, yaw: np.ndarray, pitch: np.ndarray):
    """Ankle position and foot rotation for a plant (flat ankle position, yaw) pitched by
    `pitch` (toes up > 0) about the heel, or (toes down < 0) about the ball."""
    base = heading(yaw)
    rot = base @ rot_x(-pitch)
    pivot = np.where((pitch > 0)[:, None], geom.heel, geom.ball_floor)
    pivot_world = flat + np.einsum("tij,tj->ti", base, pivot)
    ankle = pivot_world - np.einsum("tij,tj->ti", rot, pivot)
    return ankle, rot


@dataclass
class Swing:
    foot: int  # 0 left, 1 right
    start: int
    end: int
    lift: float
    toe_off: float
    strike: float
    kind: str = "step"
    reach: float = 0.0


def phase_frequency(speed, style):
    """Gait cycles per second for walking (style 0) and jogging (style 1)."""
    walk = np.clip(0.85 + 0.22 * speed, 0.85, 1.2)
    run = np.clip(1.35 + 0.08 * speed, 1.35, 1.6)
    return walk + style * (run - walk)


def plan(ctrl, nominal, n, dt, events, rng):
    """Swings per foot and the plant each swing lands on.

    `nominal(foot, frame)` gives the wanted plant (flat ankle xy, yaw) at a frame.
    Returns (swings, landing, phase, moving): landing[id(swing)] = (xy, yaw) or None for a
    kick (back to where it started), the gait phase [n] and the locomotion weight [n].
    """
    speed = np.hypot(ctrl["v_fwd"], ctrl["v_side"])
    moving = np.maximum(np.clip((speed - 0.06) / 0.15, 0, 1),
                        np.clip((np.abs(ctrl["yaw_rate"]) - 0.2) / 0.3, 0, 1))
    freq = phase_frequency(speed, ctrl["style"])
    swing_frac = 0.38 + 0.24 * ctrl["style"]
    # Full cadence as soon as the body moves at all, and the first step right at the start
    # of a movement: a slowly ramping phase would leave the trailing foot far behind.
    stepping = moving > 0.02
    phase = np.zeros(n)
    for i in range(1, n):
        phase[i] = phase[i - 1] + freq[i - 1] * stepping[i - 1] * dt
        if stepping[i] and not stepping[i - 1]:
            phase[i] = np.ceil(phase[i] * 2 + 1e-6) / 2 - 1e-6

    scripted = []  # frames owned by jumps/kicks: no gait or corrective step starts there
    swings: list[Swing] = []
    for kind, at, params in events:
        i0 = int(round(at / dt))
        duration = (2.0 * np.sqrt(2.0 * params["height"] / GRAVITY) if kind == "jump"
                    else params["duration"])
        if i0 < 1 or i0 + int(round(duration / dt)) > n - 2:
            continue  # the clip ends before the jump or kick would
        if kind == "jump":
            flight = duration
            i1 = i0 + int(round(flight / dt))
            for foot in (0, 1):
                swings.append(Swing(foot, i0, i1, params["height"], 0.35, -0.15, "jump"))
            scripted.append((i0 - int(0.6 / dt), i1 + int(0.4 / dt)))
        else:
            foot = 0 if params["side"] == "l" else 1
            i1 = i0 + int(round(params["duration"] / dt))
            swings.append(Swing(foot, i0, i1, params["height"], 0.2, 0.0, "kick", params["reach"]))
            scripted.append((i0 - int(0.3 / dt), i1 + int(0.3 / dt)))
    in_script = np.zeros(n, dtype=bool)
    for a, b in scripted:
        in_script[max(a, 0):max(b, 0)] = True

    busy = [np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)]
    for s in swings:
        busy[s.foot][max(s.start, 0):s.end + 1] = True
    plants = [nominal(0, 0), nominal(1, 0)]
    # Replay in time: gait steps at half-cycle crossings, corrective steps when standing.
    last_cross = np.floor(phase[0] * 2)
    cooldown = 0
    landing = {}
    for s in swings:  # a kick returns to its own plant (None); a jump lands on the stance
        landing[id(s)] = None if s.kind == "kick" else nominal(s.foot, s.end)
    for i in range(1, n):
        cross = np.floor(phase[i] * 2)
        if in_script[i]:
            last_cross = cross
            continue
        if cross > last_cross:
            last_cross = cross
            foot = int(cross) % 2
            length = int(round(swing_frac[i] / freq[i] / dt))
            if not busy[foot][i:i + length + 1].any():
                stance = (1.0 - swing_frac[i]) / freq[i]
                end = min(i + length, n - 1)
                lift = 0.07 + 0.15 * ctrl["style"][i] + 0.02 * min(speed[i], 1.5)
                s = Swing(foot, i, end, lift, 0.55 + 0.2 * ctrl["style"][i], 0.25 - 0.2 * ctrl["style"][i])
                mid = min(int(round(end + 0.5 * stance / dt)), n - 1)
                landing[id(s)] = apart(nominal(foot, mid), current_plant(1 - foot, end, swings, landing, plants),
                                       1.0 - 2.0 * foot)
                swings.append(s)
                busy[foot][i:end + 1] = True
                cooldown = int(0.15 / dt)
            continue
        if stepping[i] or cooldown > 0:
            cooldown -= 1
            continue
        if busy[0][i] or busy[1][i]:
            continue
        ahead = min(i + int(0.3 / dt), n - 1)
        worst, worst_dev = None, 0.0
        for foot in (0, 1):
            planted = current_plant(foot, i, swings, landing, plants)
            xy, yaw = nominal(foot, ahead)
            dev = np.linalg.norm(planted[0] - xy) + 0.25 * abs(wrap(planted[1] - yaw))
            if dev > worst_dev:
                worst, worst_dev = foot, dev
        if worst is not None and worst_dev > 0.09:
            end = min(i + int(round(rng.uniform(0.4, 0.5) / dt)), n - 1)
            if end - i < 5 or busy[worst][i:end + 1].any() or busy[1 - worst][i:end + 1].any():
                continue
            s = Swing(worst, i, end, 0.05 + 0.04 * min(worst_dev, 1.0), 0.12, 0.08)
            landing[id(s)] = apart(nominal(worst, min(end + int(0.2 / dt), n - 1)),
                                   current_plant(1 - worst, end, swings, landing, plants), 1.0 - 2.0 * worst)
            swings.append(s)
            busy[worst][i:end + 1] = True
            cooldown = int(0.1 / dt)
    swings.sort(key=lambda s: (s.foot, s.start))
    return swings, landing, phase, moving


def apart(plant, other, side, gap=MIN_PLANT_GAP):
    """The plant kept on its own side of the other foot's plant (no cross-over stance) and at
    least `gap` away from it. `side` is +1 for the left foot."""
    xy, yaw = plant
    # Feet turned toward each other (while turning) need more room for the toes.
    gap = gap + 0.15 * abs(wrap(yaw - other[1]))
    left = np.array([np.cos(yaw), np.sin(yaw)])  # heading(yaw) maps body-left x to this
    lateral = side * float((xy - other[0]) @ left)
    if lateral < 0.8 * gap:
        xy = xy + side * (0.8 * gap - lateral) * left
    offset = xy - other[0]
    dist = float(np.linalg.norm(offset))
    if dist < gap:
        xy = other[0] + offset / dist * gap
    return xy, yaw


def wrap(angle):
    return (angle + np.pi) % (2 * np.pi) - np.pi


def current_plant(foot, frame, swings, landing, initial):
    plant = initial[foot]
    for s in sorted((s for s in swings if s.foot == foot), key=lambda s: s.start):
        if s.end <= frame and landing[id(s)] is not None:
            plant = landing[id(s)]
    return plant


def minjerk(s):
    return s * s * s * (10 - 15 * s + 6 * s * s)


def foot_tracks(geom, swings, landing, initial, n, dt, base_pitch, jump_lift):
    """Per-frame ankle position [n,3], foot rotation [n,3,3], toe pitch [n], contact [n]."""
    flat = np.zeros((n, 2))
    yaw = np.zeros(n)
    pitch = np.array(base_pitch, dtype=np.float64)
    contact = np.ones(n, dtype=bool)
    ankle_override = {}
    plant = initial
    t_prev_end = 0
    own = sorted((s for s in swings if s.end > s.start), key=lambda s: s.start)
    for k, s in enumerate(own):
        land = landing[id(s)] if landing[id(s)] is not None else plant
        flat[t_prev_end:s.start + 1] = plant[0]
        yaw[t_prev_end:s.start + 1] = plant[1]
        # stance pitch: heel strike fading out, toe-off before the next lift
        stance_len = s.start - t_prev_end
        if k > 0 and stance_len > 0:
            strike = own[k - 1].strike
            fade = np.clip(np.arange(stance_len) * dt / 0.12, 0, 1)
            pitch[t_prev_end:s.start] += strike * (1 - minjerk(fade))
        roll = min(int(0.12 / dt), stance_len)
        if roll > 0:
            pitch[s.start - roll:s.start] += -s.toe_off * minjerk(np.linspace(0, 1, roll))
        ankle_override[k] = (s, plant, land)
        plant = land
        t_prev_end = s.end
    flat[t_prev_end:] = plant[0]
    yaw[t_prev_end:] = plant[1]
    if own and t_prev_end < n:
        fade = np.clip(np.arange(n - t_prev_end) * dt / 0.12, 0, 1)
        pitch[t_prev_end:] += own[-1].strike * (1 - minjerk(fade))

    height = geom.ankle_height
    flat3 = np.concatenate([flat, np.full((n, 1), height)], axis=1)
    ankle, rot = foot_pose(geom, flat3, yaw, pitch)
    for k, (s, start_plant, end_plant) in ankle_override.items():
        a, b = s.start, min(s.end, n - 1)
        if b <= a:
            continue
        frames = np.arange(a, b + 1)
        u = (frames - a) / (b - a)
        p0 = np.array([[*start_plant[0], height]])
        p1 = np.array([[*end_plant[0], height]])
        a0, _ = foot_pose(geom, p0, np.array([start_plant[1]]), np.array([base_pitch[a] - s.toe_off]))
        a1, _ = foot_pose(geom, p1, np.array([end_plant[1]]), np.array([base_pitch[b] + s.strike]))
        yaw_s = start_plant[1] + wrap(end_plant[1] - start_plant[1]) * minjerk(u)
        w = minjerk(u)[:, None]
        pos = a0 * (1 - w) + a1 * w
        if s.kind == "jump":
            pos[:, 2] += jump_lift[frames] * 0.92
            p_s = (base_pitch[frames] - s.toe_off * (1 - u) + s.strike * u - 0.2 * np.sin(np.pi * u))
        elif s.kind == "kick":
            fwd = heading(np.array([start_plant[1]]))[0] @ np.array([0.0, 0.0, 1.0])
            bump = np.sin(np.pi * u)
            pos += fwd[None] * (s.reach * bump)[:, None]
            pos[:, 2] += s.lift * bump ** 1.3
            p_s = base_pitch[frames] - s.toe_off * (1 - u) - 0.5 * bump
        else:
            # Lift peaks early in the swing: the trailing foot clears the floor (and in
            # jogging kicks up behind) before it swings forward. The path bows outward so
            # that it never cuts across the stance foot on curves and side steps.
            pos[:, 2] += s.lift * np.sin(np.pi * u ** 0.75) ** 1.2
            outward = geom.side * heading(yaw_s)[:, :, 0]
            pos += outward * (SWING_BOW * np.sin(np.pi * u))[:, None]
            p_s = base_pitch[frames] - s.toe_off * (1 - u) + s.strike * u + 0.1 * np.sin(np.pi * u)
        ankle[frames] = pos
        rot[frames] = heading(yaw_s) @ rot_x(-p_s)
        pitch[frames] = p_s
        contact[frames[1:-1]] = False
    toe = np.where(contact, np.minimum(pitch, 0.0), 0.0)  # toes stay on the floor while the heel rises
    return ankle, rot, toe, contact

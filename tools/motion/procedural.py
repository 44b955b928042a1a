"""Procedural VR-user motion on the open body: activity controls -> root path, footsteps and
hand targets -> analytic IK -> SMPL-convention local rotations, translation and FK joints.
"""

from __future__ import annotations

import numpy as np
from scipy.ndimage import gaussian_filter1d, minimum_filter1d

from gait import FootGeometry, foot_pose, foot_tracks, heading, plan, GRAVITY
from ik import bone_rotation, hinge_pole, normalize, rot_x, rot_y, rot_z, two_bone
from skeleton import Body, NUM_BETAS, forward_kinematics, global_to_local, matrices_to_axis_angle
from timeline import Static, build_controls, sample_schedule

FPS = 60
DT = 1.0 / FPS
KNEEL_PITCH = 1.0  # toes tucked under: heel raised by ~57 degrees on the kneeling foot
KNEE_CLEARANCE = 0.07
BETA_CLIP = 2.5
MIN_FOOT_GAP = 0.17  # closest horizontal ankle distance while one foot swings past the other
MAX_REACH_DROP = 0.12  # beyond this a foot is left short of its target rather than the pelvis sinking

# Largest rotation (rad) of each joint's local rotation relative to the rest pose.
JOINT_LIMITS = np.radians([
    360, 125, 125, 40, 155, 155, 35, 70, 70, 40, 70, 70, 55, 35, 35, 65, 160, 160, 155, 155, 90, 90,
])


def body_measures(rest: np.ndarray) -> Static:
    length = lambda a, b: float(np.linalg.norm(rest[a] - rest[b]))
    return Static(thigh=length(4, 1), shank=length(7, 4), upper_arm=length(18, 16),
                  forearm=length(20, 18), hip_half_width=float(abs(rest[1, 0] - rest[0, 0])),
                  standing_leg=length(4, 1) + length(7, 4))


def sample_betas(rng) -> np.ndarray:
    return np.clip(rng.standard_normal(NUM_BETAS), -BETA_CLIP, BETA_CLIP)


def generate(body: Body, rng, duration: float, betas=None, kinds=None, in_order=False) -> dict:
    """One clip: AMASS-style poses [T,66], trans [T,3], betas [16], joints [T,22,3], ..."""
    betas = sample_betas(rng) if betas is None else np.asarray(betas, dtype=np.float64)
    rest = body.rest_joints(betas)
    st = body_measures(rest)
    n = int(round(duration * FPS))
    segments = sample_schedule(rng, duration, kinds, in_order)
    ctrl, events = build_controls(rng, segments, st, n, DT)
    geoms = [FootGeometry.from_rest(rest, +1), FootGeometry.from_rest(rest, -1)]

    # Root path: heading and horizontal position, jumps carry the body forward.
    yaw = rng.uniform(0, 2 * np.pi) + np.concatenate([[0.0], np.cumsum(ctrl["yaw_rate"] * DT)[:-1]])
    frame = heading(yaw)
    fwd, left = frame[:, :, 2], frame[:, :, 0]
    vel = fwd * ctrl["v_fwd"][:, None] + left * ctrl["v_side"][:, None]
    root = rng.uniform(-1, 1, 3) * np.array([1, 1, 0]) + np.concatenate([np.zeros((1, 3)), np.cumsum(vel * DT, 0)[:-1]])
    jump_lift, jump_dip = np.zeros(n), np.zeros(n)
    t = np.arange(n) * DT
    for kind, at, params in events:
        if kind != "jump":
            continue
        flight = 2 * np.sqrt(2 * params["height"] / GRAVITY)
        u = (t - at) / flight
        inside = (u >= 0) & (u <= 1)
        jump_lift[inside] = 4 * params["height"] * u[inside] * (1 - u[inside])
        i_at = int(round(at / DT))
        root += fwd[min(i_at, n - 1)] * params["forward"] * np.clip(u, 0, 1)[:, None] ** 1.0 * (u >= 0)[:, None]
        jump_dip += -0.09 * np.exp(-(((t - at + 0.18) / 0.12) ** 2)) - 0.11 * np.exp(-(((t - at - flight - 0.15) / 0.13) ** 2))

    kneel_back = kneel_foot_offset(geoms[0], st)

    def nominal(foot, i):
        i = min(max(i, 0), n - 1)
        side = 1.0 if foot == 0 else -1.0
        s = "l" if foot == 0 else "r"
        lateral = side * (st.hip_half_width + ctrl["stance_width"][i])
        front = ctrl[f"front_{s}"][i] + ctrl[f"kneel_{s}"][i] * kneel_back
        xy = root[i, :2] + left[i, :2] * lateral + fwd[i, :2] * front
        return xy, yaw[i] + side * ctrl["toe_out"][i]

    swings, landing, phase, moving = plan(ctrl, nominal, n, DT, events, rng)
    feet = []
    for foot in (0, 1):
        s = "l" if foot == 0 else "r"
        initial = nominal(foot, 0)
        base_pitch = -KNEEL_PITCH * ctrl[f"kneel_{s}"]
        feet.append(foot_tracks(geoms[foot], [w for w in swings if w.foot == foot], landing,
                                initial, n, DT, base_pitch, jump_lift))

    keep_feet_apart(feet)

    # Pelvis: height from the controls, gait bob/sway/rotation, jumps.
    gait = gaussian_filter1d(moving, 6)
    cyc = 2 * np.pi * phase
    style = ctrl["style"]
    pelvis_yaw = yaw + gait * (-0.07 * np.cos(cyc - 2 * np.pi * 0.38))
    pelvis_pitch = 0.4 * ctrl["lean_pitch"]
    pelvis_rot = heading(pelvis_yaw) @ rot_x(pelvis_pitch) @ rot_z(0.3 * ctrl["lean_roll"])
    sway = gait * (-0.018 * np.cos(cyc - 2 * np.pi * 0.19)) * (1 - style)
    pelvis = root + fwd * ctrl["pelvis_fwd"][:, None] + left * (ctrl["pelvis_side"] + sway)[:, None]
    ankle_h = geoms[0].ankle_height
    hip_drop = rest[0, 1] - rest[1, 1]
    bob = gait * (0.012 * (1 - style) - 0.028 * style) * np.cos(2 * cyc)
    pelvis[:, 2] = (ankle_h + hip_drop + ctrl["height"] * st.standing_leg * (0.985 - 0.04 * style)
                    + bob + ctrl["pelvis_z"] + jump_dip + jump_lift)
    hip_rest = [rest[1] - rest[0], rest[2] - rest[0]]
    pelvis[:, 2] += reach_correction(pelvis, pelvis_rot, hip_rest, [f[0] for f in feet], st)

    glob = np.zeros((n, 22, 3, 3))
    glob[:, 0] = pelvis_rot
    # Legs.
    for foot, (hip_j, knee_j, ankle_j, toe_j) in enumerate([(1, 4, 7, 10), (2, 5, 8, 11)]):
        ankle, foot_rot, toe, _ = feet[foot]
        hip = pelvis + np.einsum("tij,j->ti", pelvis_rot, hip_rest[foot])
        knee_pole = normalize(foot_rot[:, :, 2] * np.array([1, 1, 0]) + fwd)
        knee, reached, hinge = two_bone(hip, ankle, knee_pole, st.thigh, st.shank)
        down, front = np.array([0.0, -1.0, 0.0]), np.array([0.0, 0.0, 1.0])
        glob[:, hip_j] = bone_rotation(down, front, knee - hip, hinge_pole(hinge, knee - hip))
        glob[:, knee_j] = bone_rotation(down, front, reached - knee, hinge_pole(hinge, reached - knee))
        glob[:, ankle_j] = foot_rot
        glob[:, toe_j] = foot_rot @ rot_x(toe)
    # Spine, neck and head.
    spine_pitch = ctrl["lean_pitch"] - pelvis_pitch
    spine_roll = 0.7 * ctrl["lean_roll"]
    spine_yaw = ctrl["torso_yaw"] - 0.7 * (pelvis_yaw - yaw)
    for joint, share in ((3, 0.3), (6, 0.3), (9, 0.4)):
        local = rot_y(share * spine_yaw) @ rot_x(share * spine_pitch) @ rot_z(share * spine_roll)
        glob[:, joint] = glob[:, (0 if joint == 3 else joint - 3)] @ local
    look_yaw = np.clip(ctrl["gaze_yaw"] - ctrl["torso_yaw"], -1.2, 1.2)
    look_pitch = np.clip(ctrl["gaze_pitch"] - ctrl["lean_pitch"], -0.7, 0.9)
    glob[:, 12] = glob[:, 9] @ rot_y(0.4 * look_yaw) @ rot_x(0.4 * look_pitch)
    glob[:, 15] = glob[:, 12] @ rot_y(0.6 * look_yaw) @ rot_x(0.6 * look_pitch) @ rot_z(-0.5 * ctrl["lean_roll"])
    # Arms.
    solve_arms(glob, rest, pelvis, ctrl, st, phase, gait, rng)

    local = global_to_local(glob, body.parents)
    joints = forward_kinematics(glob, rest, body.parents, pelvis - rest[0])
    contact = np.stack([feet[0][3], feet[1][3]], axis=1)
    labels = activity_labels(segments, n)
    return {"poses": matrices_to_axis_angle(local), "trans": pelvis - rest[0], "betas": betas,
            "joints": joints, "local": local, "global": glob, "contact": contact,
            "activities": labels, "ankle_targets": np.stack([feet[0][0], feet[1][0]], 1),
            "segments": [(seg.kind, seg.start, seg.end) for seg in segments],
            "events": [(kind, at, params) for kind, at, params in events]}


def keep_feet_apart(feet) -> None:
    """Push a swinging ankle out of a horizontal disc around the planted one (in place), so
    that fast turns and side steps never sweep one leg through the other."""
    for swing, stance in ((0, 1), (1, 0)):
        ankle, other = feet[swing][0], feet[stance][0]
        moving = ~feet[swing][3] & feet[stance][3]
        gap = (ankle - other)[:, :2]
        dist = np.linalg.norm(gap, axis=1)
        push = moving & (dist < MIN_FOOT_GAP) & (dist > 1e-6)
        ankle[push, :2] = other[push, :2] + gap[push] / dist[push, None] * MIN_FOOT_GAP


def kneel_foot_offset(geom: FootGeometry, st: Static) -> float:
    """Forward offset of the kneeling foot's plant that puts the knee on the floor under the hip."""
    flat = np.array([[0.0, 0.0, geom.ankle_height]])
    ankle, _ = foot_pose(geom, flat, np.array([0.0]), np.array([-KNEEL_PITCH]))
    ankle_back = ankle[0, 1]  # heading(0) faces -y: +y is backward
    rise = ankle[0, 2] - KNEE_CLEARANCE
    shank_run = np.sqrt(max(st.shank**2 - rise**2, 1e-6))
    knee_ahead_of_hip = 0.08
    return knee_ahead_of_hip - shank_run + ankle_back


def reach_correction(pelvis, pelvis_rot, hip_rest, ankles, st: Static) -> np.ndarray:
    """Pelvis lowering [T] that keeps both ankles within reach of the hips (smooth, never less
    than needed)."""
    reach = 0.995 * (st.thigh + st.shank)
    need = np.zeros(len(pelvis))
    for hip_off, ankle in zip(hip_rest, ankles):
        hip = pelvis + np.einsum("tij,j->ti", pelvis_rot, hip_off)
        horiz = np.linalg.norm((ankle - hip)[:, :2], axis=1)
        vertical = np.sqrt(np.maximum(reach**2 - horiz**2, 0.0))
        need = np.minimum(need, ankle[:, 2] + vertical - hip[:, 2])
    need = np.maximum(need, -MAX_REACH_DROP)
    widened = minimum_filter1d(need, 31)
    return np.minimum(gaussian_filter1d(widened, 5), need)


def solve_arms(glob, rest, pelvis, ctrl, st: Static, phase, gait, rng):
    n = len(pelvis)
    chest = glob[:, 9]
    style = ctrl["style"]
    swing = gait * np.cos(2 * np.pi * (phase - 0.88)) * (0.15 + 0.25 * np.clip(np.hypot(ctrl["v_fwd"], ctrl["v_side"]) / 1.5, 0, 1))
    flex_noise = [gaussian_filter1d(rng.standard_normal(n + 60), 30)[30:30 + n] * 2.5 for _ in range(4)]
    for side, s, (collar_j, shoulder_j, elbow_j, wrist_j) in ((1.0, "l", (13, 16, 18, 20)), (-1.0, "r", (14, 17, 19, 21))):
        a = swing if side > 0 else -swing
        relaxed_walk = np.stack([np.full(n, 0.12), -np.cos(a), np.sin(a) + 0.08], 1) * 0.975 * st.arm
        relaxed_jog = np.stack([np.full(n, 0.1), np.full(n, -0.3), 0.3 + 0.25 * a], 1) * st.arm / 0.55
        relaxed = relaxed_walk * (1 - style[:, None]) + relaxed_jog * style[:, None]
        w = np.clip(ctrl[f"arm_{s}"], 0, 1)[:, None]
        target = relaxed * (1 - w) + ctrl[f"hand_{s}"] * w  # (out, up, fwd), chest frame
        out, up, fwd = target[:, 0], target[:, 1], target[:, 2]
        # Keep the wrist out of the torso: crossing the midline needs room in front.
        in_torso_height = (up > -0.65) & (up < 0.2)
        fwd = np.where(in_torso_height, np.maximum(fwd, 0.1 + 0.9 * np.maximum(-out - 0.02, 0)), fwd)
        local_target = np.stack([side * out, up, fwd], 1)
        high = np.clip(up / st.arm, 0, 1)
        glob[:, collar_j] = glob[:, 9] @ rot_z(side * 0.3 * high)
        shoulder = pelvis + chain_offset(glob, rest, shoulder_j)
        wrist = shoulder + np.einsum("tij,tj->ti", chest, local_target)
        wrist[:, 2] = np.maximum(wrist[:, 2], 0.06)
        pole_local = np.stack([side * (0.4 + 0.6 * high), -1.0 + 1.0 * high, np.full(n, -0.5)], 1)
        pole = np.einsum("tij,tj->ti", chest, pole_local)
        elbow, reached, hinge = two_bone(shoulder, wrist, pole, st.upper_arm, st.forearm, 0.99)
        lateral, back = np.array([side, 0.0, 0.0]), np.array([0.0, 0.0, -1.0])
        glob[:, shoulder_j] = bone_rotation(lateral, back, elbow - shoulder, hinge_pole(hinge, elbow - shoulder))
        glob[:, elbow_j] = bone_rotation(lateral, back, reached - elbow, hinge_pole(hinge, reached - elbow))
        k = 0 if side > 0 else 2
        twist = side * (ctrl[f"twist_{s}"] + 0.15 * flex_noise[k])
        flex = side * (ctrl[f"flex_{s}"] + 0.2 * flex_noise[k + 1])
        glob[:, wrist_j] = glob[:, elbow_j] @ rot_x(twist) @ rot_z(flex)


def chain_offset(glob, rest, joint):
    """World offset of `joint` from the pelvis through the already solved globals."""
    parents = [-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19]
    offset = np.zeros((glob.shape[0], 3))
    j = joint
    while parents[j] >= 0:
        p = parents[j]
        offset += np.einsum("tij,j->ti", glob[:, p], rest[j] - rest[p])
        j = p
    return offset


def activity_labels(segments, n) -> np.ndarray:
    """Dominant activity per frame (index into ACTIVITIES order)."""
    from timeline import ACTIVITIES
    names = list(ACTIVITIES)
    labels = np.zeros(n, dtype=np.int16)
    for seg in segments:
        a, b = int(seg.start * FPS), min(int(seg.end * FPS), n)
        labels[a:b] = names.index(seg.kind)
    return labels


def limit_violations(local: np.ndarray) -> dict:
    """Frames where a joint's local rotation exceeds its limit, and hinge error of knees/elbows."""
    from scipy.spatial.transform import Rotation
    angles = np.linalg.norm(Rotation.from_matrix(local.reshape(-1, 3, 3)).as_rotvec(), axis=1)
    angles = angles.reshape(local.shape[0], -1)
    over = angles > JOINT_LIMITS[None, :]
    return {"frames_over": int(over.any(axis=1).sum()),
            "joints_over": sorted({int(j) for j in np.nonzero(over)[1]}),
            "max_angle_deg": np.degrees(angles.max(axis=0)).round(1).tolist()}

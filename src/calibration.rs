//! Calibration from a pose the user holds: the IMUs' mountings and headings, and the user's
//! size (stature, arm span) as a scale for the device offsets and fitted shape coefficients.
//! Either measured from one frame of the user standing (or in a T-pose), or given explicitly.

use glam::{DMat3, DQuat, DVec3};

use crate::body::{BodyModel, HEAD_JOINT, MAX_ABS_BETA, NUM_BETAS};
use crate::frame::{Device, ValidFrame};
use crate::mounts::MountOffsets;

/// The three body-worn IMUs, in feature order.
pub const IMU_DEVICES: [Device; 3] = [Device::LeftLegImu, Device::RightLegImu, Device::PelvisImu];

/// A calibration command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Calibration {
    /// The user stands upright, legs straight, facing where the headset looks (a glance up or
    /// down is fine): each IMU's current orientation becomes its segment's standing orientation
    /// and its heading is aligned with the headset's; the eye height gives the stature.
    Standing,
    /// As `Standing`, with both arms held out horizontally: the wrists give the arm span too.
    TPose,
    /// Explicit offsets (segment frame relative to the sensor frame) for the IMUs given, in
    /// `IMU_DEVICES` order; the others keep theirs.
    Offsets([Option<DQuat>; 3]),
}

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CalibrationError {
    #[error("calibrate: no frame accepted yet to measure the pose from")]
    NoFrame,
    #[error(
        "calibrate: the headset looks {degrees:.0} deg from the horizon; stand upright and look \
         ahead"
    )]
    HeadNotLevel { degrees: f64 },
    #[error(
        "calibrate: the eyes are {eye_height_m:.2} m above the floor, a stature of \
         {stature_m:.2} m; positions must be floor-relative (OpenXR STAGE or LOCAL_FLOOR, WebXR \
         local-floor), with the user standing"
    )]
    ImplausibleHeight { eye_height_m: f64, stature_m: f64 },
    #[error("calibrate.t_pose: {problem}")]
    NotTPose { problem: String },
    #[error(
        "calibrate: {device}'s heading cannot be told from its orientation (it is upside down)"
    )]
    NoHeading { device: &'static str },
    #[error("calibrate.offsets.{field}: quaternion norm {norm} is not usable (need about 1)")]
    BadOffset { field: &'static str, norm: f64 },
    #[error("calibrate.offsets: no offset given")]
    NoOffsets,
}

/// Furthest the head's forward axis may be from the horizon for a standing calibration.
const MAX_HEAD_PITCH_DEG: f64 = 60.0;

/// Eye height over stature for adults (Drillis and Contini's segment proportions: 0.936).
pub const EYE_HEIGHT_RATIO: f64 = 0.936;
/// Statures a calibration accepts; outside them the positions are not floor-relative.
const STATURE_RANGE_M: (f64, f64) = (1.0, 2.3);
/// Arm span over stature for adults (about 1.0); a T-pose's wrists span a little less.
const WRIST_SPAN_RATIO: f64 = 0.86;
/// Height of the ball joints above the floor with the foot flat (as the data generator puts it).
pub const BALL_CLEARANCE_M: f64 = 0.015;
/// Ball (toe base) joints of the SMPL skeleton, the lowest ones standing.
const BALL_JOINTS: [usize; 2] = [10, 11];
const WRIST_JOINTS: [usize; 2] = [20, 21];

/// The global rotation of every SMPL joint of a person standing upright in the model's z-up
/// world and facing the head's horizontal heading: body up (+y) to world up (+z), body forward
/// (+z) to that heading.
pub fn standing_rotation(head: DQuat) -> Result<DQuat, CalibrationError> {
    let forward = head * DVec3::Z;
    let level = DVec3::new(forward.x, forward.y, 0.0);
    let pitch = forward.z.clamp(-1.0, 1.0).asin().to_degrees();
    if pitch.abs() > MAX_HEAD_PITCH_DEG || level.length() < 1e-6 {
        return Err(CalibrationError::HeadNotLevel { degrees: pitch });
    }
    let forward = level.normalize();
    let up = DVec3::Z;
    let left = up.cross(forward);
    Ok(DQuat::from_mat3(&DMat3::from_cols(left, up, forward)).normalize())
}

/// The twist of `q` about `axis` (a unit axis) in the split `q = twist * swing`, the swing
/// about an axis perpendicular to it; `None` when `q` is a half turn about such an axis and has
/// no twist.
fn twist_about(q: DQuat, axis: DVec3) -> Option<DQuat> {
    let along = axis * q.xyz().dot(axis);
    let twist = DQuat::from_xyzw(along.x, along.y, along.z, q.w);
    (twist.length() > 0.1).then(|| twist.normalize())
}

/// The mountings and headings that make the IMUs of `frame` (validated under `current`) read
/// as segments of a person standing upright with the head's heading. An IMU whose mounting was
/// given explicitly (`explicit`) keeps it and only its heading is measured. For the others the
/// sensor is taken to face the segment's front: the mounting is a pure tilt (no turn about the
/// segment's up axis) and the heading takes the rest. IMUs absent from the frame keep theirs.
pub fn standing_offsets(
    frame: &ValidFrame,
    current: &MountOffsets,
    explicit: [bool; 3],
) -> Result<MountOffsets, CalibrationError> {
    let target = standing_rotation(frame.head().rotation)?;
    let readings = [frame.left_leg(), frame.right_leg(), frame.pelvis()];
    let mut offsets = *current;
    for ((device, reading), explicit) in IMU_DEVICES.into_iter().zip(readings).zip(explicit) {
        let Some(reading) = reading else { continue };
        // reading = H * sensor * O: the sensor in its own world is H^-1 * reading * O^-1.
        let (heading, mount) = (current.heading(device), current.get(device));
        let sensor = heading.inverse() * reading.rotation * mount.inverse();
        let no_heading = || CalibrationError::NoHeading {
            device: device.name(),
        };
        let heading = if explicit {
            // H = target * O^-1 * sensor^-1, a turn about up when the mounting is right.
            twist_about(target * mount.inverse() * sensor.inverse(), DVec3::Z)
                .ok_or_else(no_heading)?
        } else {
            // O^-1 = target^-1 * H * sensor = Ry * (target^-1 * sensor), with Ry = target^-1 H
            // target a turn about the segment's up (y): Ry cancels the twist of the rest.
            let twist = twist_about(target.inverse() * sensor, DVec3::Y).ok_or_else(no_heading)?;
            target * twist.inverse() * target.inverse()
        };
        offsets.set_heading(device, heading);
        if !explicit {
            offsets.set(device, (heading * sensor).inverse() * target);
        }
    }
    Ok(offsets)
}

/// How slowly a tracked IMU heading follows the headset's (time constant): long against a look
/// to the side, short against the gyro drift of a consumer IMU (about 1-10 deg per minute).
pub const HEADING_TRACKING_TIME_S: f64 = 20.0;
/// Segment and headset headings further apart than this (a look over the shoulder, a sideways
/// step) are not evidence of drift and are ignored.
const HEADING_TRACKING_MAX_DEG: f64 = 60.0;
/// A segment tipped further than this from upright (lying down, a kick) has no usable heading.
const HEADING_TRACKING_MAX_TILT_DEG: f64 = 35.0;

/// The horizontal heading (radians about world up) of a joint frame's forward axis (z), or
/// `None` when its up axis (y) is tipped more than `max_tilt_deg` from world up.
fn heading_of(rotation: DQuat, max_tilt_deg: f64) -> Option<f64> {
    let up = rotation * DVec3::Y;
    if up.z < max_tilt_deg.to_radians().cos() {
        return None;
    }
    let forward = rotation * DVec3::Z;
    Some(forward.y.atan2(forward.x))
}

/// Follows slow yaw drift of the IMUs against the headset: each upright segment's heading is
/// pulled towards the head's by `dt_s / HEADING_TRACKING_TIME_S` of their difference (a
/// first-order low-pass, so a steady drift of r deg/s leaves about r x 20 s behind, and head
/// turns of a few seconds move it little). Assumes the body faces, on average, where the head
/// looks: a user who keeps looking to one side for tens of seconds drags the IMUs with them.
pub fn track_headings(frame: &ValidFrame, current: &MountOffsets, dt_s: f64) -> MountOffsets {
    let Some(head) = heading_of(frame.head().rotation, 90.0) else {
        return *current;
    };
    let gain = (dt_s / HEADING_TRACKING_TIME_S).clamp(0.0, 0.1);
    let mut offsets = *current;
    let readings = [frame.left_leg(), frame.right_leg(), frame.pelvis()];
    for (device, reading) in IMU_DEVICES.into_iter().zip(readings) {
        let Some(segment) =
            reading.and_then(|r| heading_of(r.rotation, HEADING_TRACKING_MAX_TILT_DEG))
        else {
            continue;
        };
        let error = (head - segment + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI;
        if error.abs().to_degrees() > HEADING_TRACKING_MAX_DEG {
            continue;
        }
        let turn = DQuat::from_rotation_z(gain * error);
        offsets.set_heading(device, turn * current.heading(device));
    }
    offsets
}

/// `current` with the explicitly given offsets replaced (each checked to be a rotation).
pub fn explicit_offsets(
    given: &[Option<DQuat>; 3],
    current: &MountOffsets,
) -> Result<MountOffsets, CalibrationError> {
    if given.iter().all(Option::is_none) {
        return Err(CalibrationError::NoOffsets);
    }
    let mut offsets = *current;
    for (device, offset) in IMU_DEVICES.into_iter().zip(given) {
        if let Some(q) = offset {
            let norm = q.length();
            if !norm.is_finite() || !(0.5..=2.0).contains(&norm) {
                return Err(CalibrationError::BadOffset {
                    field: device.name(),
                    norm,
                });
            }
            offsets.set(device, *q);
        }
    }
    Ok(offsets)
}

/// The user's size as a calibration measured it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodySize {
    pub stature_m: f64,
    /// Head joint height above the floor, metres.
    pub head_joint_height_m: f64,
    /// Wrist to wrist in a T-pose, metres (T-pose calibrations only).
    pub wrist_span_m: Option<f64>,
}

/// The stature of a user whose eyes are `eye_height_m` above the floor, standing.
pub fn stature(eye_height_m: f64) -> Result<f64, CalibrationError> {
    let stature_m = eye_height_m / EYE_HEIGHT_RATIO;
    if !(STATURE_RANGE_M.0..=STATURE_RANGE_M.1).contains(&stature_m) {
        return Err(CalibrationError::ImplausibleHeight {
            eye_height_m,
            stature_m,
        });
    }
    Ok(stature_m)
}

/// The wrist span of a T-pose frame (wrist joints), or why the frame is not one.
pub fn t_pose_span(
    left: Option<DVec3>,
    right: Option<DVec3>,
    stature_m: f64,
) -> Result<f64, CalibrationError> {
    let not = |problem: &str| CalibrationError::NotTPose {
        problem: problem.to_owned(),
    };
    let (Some(l), Some(r)) = (left, right) else {
        return Err(not("both controllers must be tracked"));
    };
    let span = (l - r).length();
    let expected = WRIST_SPAN_RATIO * stature_m;
    if (l.z - r.z).abs() > 0.15 * span || span < 0.75 * expected || span > 1.25 * expected {
        return Err(CalibrationError::NotTPose {
            problem: format!(
                "the wrists are {span:.2} m apart and {:.2} m different in height; hold both \
                 arms out level (about {expected:.2} m for a {stature_m:.2} m stature)",
                (l.z - r.z).abs()
            ),
        });
    }
    Ok(span)
}

/// The shape coefficients closest to zero (least norm) whose rest skeleton has the measured
/// head joint height above the floor and, when measured, wrist span: an underdetermined linear
/// fit, since rest joints are linear in the coefficients. Each is clamped to +-`MAX_ABS_BETA`/2.
pub fn fit_betas(body: &BodyModel, size: &BodySize) -> [f32; NUM_BETAS] {
    let template = body.joints_template();
    let dirs = body.joint_shapedirs();
    let lower_ball = if template[BALL_JOINTS[0]].y <= template[BALL_JOINTS[1]].y {
        BALL_JOINTS[0]
    } else {
        BALL_JOINTS[1]
    };
    // Rows: head height above the floor; wrist span (the rest pose is a T-pose along x).
    let height_row: [f64; NUM_BETAS] =
        std::array::from_fn(|k| dirs[HEAD_JOINT][k].y - dirs[lower_ball][k].y);
    let height_now = template[HEAD_JOINT].y - template[lower_ball].y + BALL_CLEARANCE_M;
    let (l, r) = (WRIST_JOINTS[0], WRIST_JOINTS[1]);
    let span_row: [f64; NUM_BETAS] = std::array::from_fn(|k| dirs[l][k].x - dirs[r][k].x);
    let span_now = template[l].x - template[r].x;
    let mut rows = vec![(height_row, size.head_joint_height_m - height_now)];
    if let Some(span) = size.wrist_span_m {
        rows.push((span_row, span - span_now));
    }
    let dot = |a: &[f64; NUM_BETAS], b: &[f64; NUM_BETAS]| -> f64 {
        a.iter().zip(b).map(|(x, y)| x * y).sum()
    };
    // beta = A^T (A A^T)^-1 b, with A A^T at most 2 x 2.
    let coefficients: Vec<f64> = match rows.as_slice() {
        [(a, b)] => vec![b / dot(a, a).max(1e-12)],
        [(a1, b1), (a2, b2)] => {
            let (g11, g12, g22) = (dot(a1, a1), dot(a1, a2), dot(a2, a2));
            let det = g11 * g22 - g12 * g12;
            if det.abs() < 1e-12 {
                vec![b1 / g11.max(1e-12), 0.0]
            } else {
                vec![(g22 * b1 - g12 * b2) / det, (g11 * b2 - g12 * b1) / det]
            }
        }
        _ => unreachable!("one or two rows"),
    };
    let limit = f64::from(MAX_ABS_BETA) / 2.0;
    std::array::from_fn(|k| {
        let beta: f64 = rows
            .iter()
            .zip(&coefficients)
            .map(|((row, _), c)| row[k] * c)
            .sum();
        beta.clamp(-limit, limit) as f32
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::convention::Convention;
    use crate::frame::{validate, Frame, ImuSample, InputSettings, TrackedPose};
    use crate::mounts::MountOffsets;

    fn quat(q: DQuat) -> [f32; 4] {
        [q.x as f32, q.y as f32, q.z as f32, q.w as f32]
    }

    /// A z-up frame: head turned `yaw` and tilted down a little, IMUs mounted crookedly and
    /// reporting in their own worlds, each turned `world[i]` about up from the headset's.
    fn frame_with_worlds(yaw: f64, mounts: [DQuat; 3], world: [f64; 3]) -> Frame {
        let standing = DQuat::from_rotation_z(yaw) * DQuat::from_rotation_x(90f64.to_radians());
        let head = standing * DQuat::from_rotation_x(0.3);
        let imu = |mount: DQuat, world: f64| ImuSample {
            // sensor = H^-1 * segment * mount^-1, so that H * sensor * mount = segment.
            orientation: quat(DQuat::from_rotation_z(-world) * standing * mount.inverse()),
            acceleration: [0.0, 0.0, 9.81],
        };
        Frame {
            time_s: 1.0,
            seq: None,
            head: Some(TrackedPose {
                position: [0.0, 0.0, 1.6],
                orientation: quat(head),
                tracked: true,
            }),
            left_hand: None,
            right_hand: None,
            left_leg_imu: Some(imu(mounts[0], world[0])),
            right_leg_imu: Some(imu(mounts[1], world[1])),
            pelvis_imu: Some(imu(mounts[2], world[2])),
        }
    }

    fn standing_frame(yaw: f64, mounts: [DQuat; 3]) -> Frame {
        frame_with_worlds(yaw, mounts, [0.0; 3])
    }

    fn z_up() -> InputSettings {
        InputSettings {
            convention: Convention::ZUp,
            ..InputSettings::default()
        }
    }

    fn standing(yaw: f64) -> DQuat {
        DQuat::from_rotation_z(yaw) * DQuat::from_rotation_x(90f64.to_radians())
    }

    #[test]
    fn standing_calibration_recovers_tilted_mounts_and_levels_every_imu() {
        // Tilts about the segment's left (x) and forward (z) axes; no turn about its up.
        let mounts = [
            DQuat::from_rotation_x(0.7),
            DQuat::from_axis_angle(DVec3::new(0.6, 0.0, -0.8), 1.1),
            DQuat::from_rotation_z(0.5),
        ];
        let yaw = 0.9;
        let frame = standing_frame(yaw, mounts);
        let mut settings = z_up();
        let raw = validate(&frame, &settings, None).unwrap();
        settings.mounts = standing_offsets(&raw, &settings.mounts, [false; 3]).unwrap();
        for (device, mount) in IMU_DEVICES.into_iter().zip(mounts) {
            let found = settings.mounts.get(device);
            assert!(
                found.dot(mount).abs() > 1.0 - 1e-9,
                "{device}: {found} vs {mount}"
            );
            assert!(settings.mounts.heading(device).dot(DQuat::IDENTITY).abs() > 1.0 - 1e-9);
        }
        // Revalidated with the offsets, every IMU reads as a standing segment.
        let calibrated = validate(&frame, &settings, None).unwrap();
        for imu in [
            calibrated.left_leg(),
            calibrated.right_leg(),
            calibrated.pelvis(),
        ] {
            assert!(imu.unwrap().rotation.dot(standing(yaw)).abs() > 1.0 - 1e-9);
        }
    }

    #[test]
    fn imus_in_their_own_worlds_get_the_headings_that_make_motion_read_right() {
        // Sensors strapped facing the segment's front (tilted only), each reporting in a world
        // turned from the headset's: the headings must come out, so that when a segment then
        // turns and accelerates, the IMU reads that turn and acceleration in the XR world.
        let mounts = [
            DQuat::from_rotation_x(0.3),
            DQuat::from_rotation_z(0.2),
            DQuat::IDENTITY,
        ];
        let worlds = [1.2, -2.0, 3.0];
        let frame = frame_with_worlds(-0.4, mounts, worlds);
        let mut settings = InputSettings {
            convention: Convention::ZUp,
            acceleration: crate::convention::AccelerationInput::WorldLinear,
            ..InputSettings::default()
        };
        let raw = validate(&frame, &settings, None).unwrap();
        settings.mounts = standing_offsets(&raw, &settings.mounts, [false; 3]).unwrap();
        for (device, world) in IMU_DEVICES.into_iter().zip(worlds) {
            let heading = settings.mounts.heading(device);
            assert!(
                heading.dot(DQuat::from_rotation_z(world)).abs() > 1.0 - 1e-9,
                "{device}"
            );
        }
        // A kick: the segment pitches 40 degrees and accelerates along the XR world's +x.
        let segment = DQuat::from_rotation_z(0.7) * standing(-0.4) * DQuat::from_rotation_x(0.7);
        let accel_xr = DVec3::new(3.0, 0.0, 0.0);
        let mut moving = frame;
        moving.time_s = 2.0;
        for (i, imu) in [
            &mut moving.left_leg_imu,
            &mut moving.right_leg_imu,
            &mut moving.pelvis_imu,
        ]
        .into_iter()
        .enumerate()
        {
            let own_world = DQuat::from_rotation_z(-worlds[i]);
            let imu = imu.as_mut().unwrap();
            imu.orientation = quat(own_world * segment * mounts[i].inverse());
            let a = own_world * accel_xr;
            imu.acceleration = [a.x as f32, a.y as f32, a.z as f32];
        }
        let v = validate(&moving, &settings, None).unwrap();
        for imu in [v.left_leg(), v.right_leg(), v.pelvis()] {
            let imu = imu.unwrap();
            assert!(imu.rotation.dot(segment).abs() > 1.0 - 1e-6);
            assert!(
                (imu.acceleration - accel_xr).length() < 1e-5,
                "{}",
                imu.acceleration
            );
        }
    }

    #[test]
    fn an_explicit_mount_keeps_and_only_the_heading_is_measured() {
        // Strapped on the side of the shin (a quarter turn about the segment's up), in a world
        // turned 2 rad: with the mount given, the heading comes out alone.
        let mount = DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2);
        let frame = frame_with_worlds(0.3, [mount; 3], [2.0; 3]);
        let mut settings = z_up();
        settings.mounts = explicit_offsets(&[Some(mount); 3], &settings.mounts).unwrap();
        let raw = validate(&frame, &settings, None).unwrap();
        settings.mounts = standing_offsets(&raw, &settings.mounts, [true; 3]).unwrap();
        for device in IMU_DEVICES {
            assert!(settings.mounts.get(device).dot(mount).abs() > 1.0 - 1e-9);
            let heading = settings.mounts.heading(device);
            assert!(heading.dot(DQuat::from_rotation_z(2.0)).abs() > 1.0 - 1e-9);
        }
    }

    #[test]
    fn heading_tracking_follows_a_slow_drift_and_ignores_head_turns() {
        // Two minutes of walking straight along +y while looking around (+-25 deg every 4 s);
        // the pelvis IMU's own world turns 10 deg per minute away from the headset's.
        let mut tracked = z_up();
        let untracked = z_up();
        let fps = 60.0;
        let (mut error_tracked, mut error_untracked) = (0.0, 0.0);
        for i in 0..(120.0 * fps) as usize {
            let t = i as f64 / fps;
            let look = 25f64.to_radians() * (std::f64::consts::TAU * t / 4.0).sin();
            let drift = 10f64.to_radians() * t / 60.0;
            let mut frame = frame_with_worlds(0.0, [DQuat::IDENTITY; 3], [0.0, 0.0, drift]);
            frame.time_s = t;
            let head = standing(look);
            frame.head.as_mut().unwrap().orientation = quat(head);
            let v = validate(&frame, &tracked, None).unwrap();
            tracked.mounts = track_headings(&v, &tracked.mounts, 1.0 / fps);
            let body = standing(0.0);
            let angle = |settings: &InputSettings| {
                let v = validate(&frame, settings, None).unwrap();
                v.pelvis()
                    .unwrap()
                    .rotation
                    .angle_between(body)
                    .to_degrees()
            };
            (error_tracked, error_untracked) = (angle(&tracked), angle(&untracked));
        }
        // A ramp of 10 deg/min through a 20 s low-pass lags by about 3.3 deg, plus the ripple
        // of the head turns.
        assert!(error_untracked > 19.0, "untracked {error_untracked}");
        assert!(error_tracked < 4.5, "tracked {error_tracked}");
        // A look over the shoulder (90 deg) is ignored.
        let mut frame = standing_frame(0.0, [DQuat::IDENTITY; 3]);
        frame.head.as_mut().unwrap().orientation = quat(standing(1.6));
        let v = validate(&frame, &z_up(), None).unwrap();
        assert_eq!(
            track_headings(&v, &MountOffsets::default(), 0.5),
            MountOffsets::default()
        );
    }

    #[test]
    fn calibrating_twice_changes_nothing() {
        let frame = frame_with_worlds(-2.0, [DQuat::from_rotation_x(1.0); 3], [0.5, 1.0, 1.5]);
        let mut settings = z_up();
        let raw = validate(&frame, &settings, None).unwrap();
        settings.mounts = standing_offsets(&raw, &settings.mounts, [false; 3]).unwrap();
        let once = settings.mounts;
        let again = validate(&frame, &settings, None).unwrap();
        let twice = standing_offsets(&again, &settings.mounts, [false; 3]).unwrap();
        for device in IMU_DEVICES {
            assert!(once.get(device).dot(twice.get(device)).abs() > 1.0 - 1e-12);
            assert!(once.heading(device).dot(twice.heading(device)).abs() > 1.0 - 1e-12);
        }
    }

    #[test]
    fn statures_outside_the_human_range_say_the_floor_is_missing() {
        assert!((stature(1.59).unwrap() - 1.59 / EYE_HEIGHT_RATIO).abs() < 1e-12);
        // A LOCAL reference space: the eyes near 0.
        assert!(matches!(
            stature(0.05),
            Err(CalibrationError::ImplausibleHeight { .. })
        ));
    }

    #[test]
    fn a_t_pose_needs_level_spread_wrists() {
        let l = DVec3::new(0.72, 0.0, 1.4);
        let r = DVec3::new(-0.72, 0.0, 1.4);
        assert!((t_pose_span(Some(l), Some(r), 1.7).unwrap() - 1.44).abs() < 1e-12);
        for (l, r) in [
            (Some(l), None),
            (
                Some(DVec3::new(0.2, 0.0, 0.9)),
                Some(DVec3::new(-0.2, 0.0, 0.9)),
            ),
            (Some(l), Some(DVec3::new(-0.5, 0.0, 2.0))),
        ] {
            assert!(matches!(
                t_pose_span(l, r, 1.7),
                Err(CalibrationError::NotTPose { .. })
            ));
        }
    }

    #[test]
    fn fitted_betas_give_the_measured_height_and_span() {
        let body = crate::model::default_body().unwrap();
        for (height, span) in [(1.45, Some(1.30)), (1.62, None), (1.36, Some(1.2))] {
            let size = BodySize {
                stature_m: 1.7,
                head_joint_height_m: height,
                wrist_span_m: span,
            };
            let betas = fit_betas(&body, &size);
            let rest = body.rest_joints(&betas);
            let ball = rest[10].y.min(rest[11].y);
            let fitted_height = rest[HEAD_JOINT].y - ball + BALL_CLEARANCE_M;
            assert!(
                (fitted_height - height).abs() < 2e-3,
                "{fitted_height} vs {height}"
            );
            if let Some(span) = span {
                let fitted_span = rest[20].x - rest[21].x;
                assert!((fitted_span - span).abs() < 2e-3, "{fitted_span} vs {span}");
            }
        }
    }

    #[test]
    fn a_head_looking_at_the_floor_is_refused() {
        let down = DQuat::from_rotation_x(90f64.to_radians()) * DQuat::from_rotation_x(1.4);
        assert!(matches!(
            standing_rotation(down),
            Err(CalibrationError::HeadNotLevel { .. })
        ));
    }

    #[test]
    fn explicit_offsets_replace_only_the_given_imus() {
        let current = MountOffsets::default();
        let q = DQuat::from_rotation_y(0.5);
        let set = explicit_offsets(&[None, Some(q), None], &current).unwrap();
        assert_eq!(set.get(Device::LeftLegImu), DQuat::IDENTITY);
        assert!(set.get(Device::RightLegImu).dot(q).abs() > 1.0 - 1e-12);
        let zero = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);
        assert!(matches!(
            explicit_offsets(&[Some(zero), None, None], &current),
            Err(CalibrationError::BadOffset {
                field: "left_leg_imu",
                ..
            })
        ));
        assert_eq!(
            explicit_offsets(&[None; 3], &current),
            Err(CalibrationError::NoOffsets)
        );
    }
}

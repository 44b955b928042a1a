//! Raw device frames and their validation: `Frame` is what a client sends (one JSONL recording
//! line, one WebSocket message), `ValidFrame` is the only type later stages accept.

use glam::{DQuat, DVec3};
use serde::{Deserialize, Serialize};

use crate::convention::{AccelerationInput, Convention, STANDARD_GRAVITY};
use crate::mounts::MountOffsets;

/// Largest accepted |position|, metres: beyond any room-scale or warehouse-scale play area.
pub const MAX_POSITION_M: f64 = 100.0;
/// Largest accepted |acceleration|: 16 g, the usual full-scale range of body-worn IMUs.
pub const MAX_ACCELERATION: f64 = 16.0 * STANDARD_GRAVITY;
/// Quaternions shorter than this carry no usable direction.
pub const MIN_QUATERNION_NORM: f64 = 1e-3;
/// Quaternions longer than this are not a scaled rotation but wrongly packed data.
pub const MAX_QUATERNION_NORM: f64 = 10.0;

/// One sample from the client's devices, in the session's convention.
///
/// Field names are the wire format (JSON, one object per line in recordings). Unknown fields
/// are rejected so that a misspelt device is an error rather than a silently missing one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Frame {
    /// Device timestamp, seconds; finite, >= 0, strictly increasing within a session.
    pub time_s: f64,
    /// Optional client sequence number, echoed back as the newest frame a tick covers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seq: Option<u64>,
    /// Headset pose; required and must be tracked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub head: Option<TrackedPose>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub left_hand: Option<TrackedPose>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub right_hand: Option<TrackedPose>,
    /// IMU on the left lower leg (SMPL joint 4, the official "lfoot" part).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub left_leg_imu: Option<ImuSample>,
    /// IMU on the right lower leg (SMPL joint 5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub right_leg_imu: Option<ImuSample>,
    /// IMU on the pelvis (SMPL joint 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pelvis_imu: Option<ImuSample>,
}

/// A tracked device pose in the session's convention.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackedPose {
    /// Metres, world frame.
    pub position: [f32; 3],
    /// Device-to-world rotation, quaternion (x, y, z, w); normalised on validation.
    pub orientation: [f32; 4],
    /// False when the runtime has lost the device; the values are then ignored, unchecked.
    #[serde(default = "tracked_by_default", skip_serializing_if = "is_true")]
    pub tracked: bool,
}

/// A body-worn IMU sample in the session's convention.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImuSample {
    /// Sensor-to-world rotation, quaternion (x, y, z, w).
    pub orientation: [f32; 4],
    /// m/s^2; meaning set per session by [`AccelerationInput`] (default: raw specific force in
    /// the sensor frame, gravity included).
    pub acceleration: [f32; 3],
}

fn tracked_by_default() -> bool {
    true
}

fn is_true(b: &bool) -> bool {
    *b
}

crate::named_enum! {
    /// The six tracked body parts, in the official feature order; the names are the `Frame`
    /// field names, used in error paths.
    pub enum Device: "device" {
        Head = "head",
        LeftHand = "left_hand",
        RightHand = "right_hand",
        LeftLegImu = "left_leg_imu",
        RightLegImu = "right_leg_imu",
        PelvisImu = "pelvis_imu",
    }
}

/// How a session's frames are to be read.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct InputSettings {
    pub convention: Convention,
    pub acceleration: AccelerationInput,
    pub mounts: MountOffsets,
}

/// A rigid pose in the model world: position in metres and the global rotation of the SMPL joint
/// frame the device stands for (unit quaternion).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldPose {
    pub position: DVec3,
    pub rotation: DQuat,
}

/// An IMU in the model world: joint-frame global rotation and world free acceleration (m/s^2,
/// gravity removed).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImuReading {
    pub rotation: DQuat,
    pub acceleration: DVec3,
}

/// A validated frame in the model world. Only [`validate`] makes one, so everything in it is
/// finite, within range and unit where it should be.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValidFrame {
    time_s: f64,
    seq: Option<u64>,
    head: WorldPose,
    left_hand: Option<WorldPose>,
    right_hand: Option<WorldPose>,
    left_leg: Option<ImuReading>,
    right_leg: Option<ImuReading>,
    pelvis: Option<ImuReading>,
}

impl ValidFrame {
    pub fn time_s(&self) -> f64 {
        self.time_s
    }
    pub fn seq(&self) -> Option<u64> {
        self.seq
    }
    pub fn head(&self) -> WorldPose {
        self.head
    }
    /// `None` when absent or reported untracked.
    pub fn left_hand(&self) -> Option<WorldPose> {
        self.left_hand
    }
    pub fn right_hand(&self) -> Option<WorldPose> {
        self.right_hand
    }
    pub fn left_leg(&self) -> Option<ImuReading> {
        self.left_leg
    }
    pub fn right_leg(&self) -> Option<ImuReading> {
        self.right_leg
    }
    pub fn pelvis(&self) -> Option<ImuReading> {
        self.pelvis
    }

    /// A frame [`validate`] made once, as a session snapshot kept it (`session::state` checks
    /// that its values are finite): hands, then the leg and pelvis IMUs.
    pub(crate) fn restored(
        time_s: f64,
        seq: Option<u64>,
        head: WorldPose,
        [left_hand, right_hand]: [Option<WorldPose>; 2],
        [left_leg, right_leg, pelvis]: [Option<ImuReading>; 3],
    ) -> ValidFrame {
        ValidFrame {
            time_s,
            seq,
            head,
            left_hand,
            right_hand,
            left_leg,
            right_leg,
            pelvis,
        }
    }
}

/// Why a frame was rejected; `field` is the path inside [`Frame`], e.g. `left_hand.orientation`.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FrameError {
    #[error("time_s: {time_s} must be finite and >= 0")]
    InvalidTime { time_s: f64 },
    #[error("time_s: {time_s} is not after the previous accepted frame's {previous_s}")]
    NonIncreasingTime { time_s: f64, previous_s: f64 },
    #[error("head: a tracked head pose is required")]
    HeadNotTracked,
    #[error("{field}: component {index} is {value}, not a finite number")]
    NotFinite {
        field: String,
        index: usize,
        value: f32,
    },
    #[error("{field}: quaternion norm {norm} is too small (minimum {MIN_QUATERNION_NORM})")]
    QuaternionTooSmall { field: String, norm: f64 },
    #[error("{field}: quaternion norm {norm} is too large for a rotation (maximum {MAX_QUATERNION_NORM})")]
    QuaternionTooLarge { field: String, norm: f64 },
    #[error("{field}: |position| {metres} m exceeds {MAX_POSITION_M} m")]
    PositionOutOfRange { field: String, metres: f64 },
    #[error("{field}: |acceleration| {magnitude} m/s^2 exceeds 16 g ({MAX_ACCELERATION} m/s^2)")]
    AccelerationOutOfRange { field: String, magnitude: f64 },
}

impl FrameError {
    /// The path of the offending field inside [`Frame`].
    pub fn field(&self) -> &str {
        match self {
            FrameError::InvalidTime { .. } | FrameError::NonIncreasingTime { .. } => "time_s",
            FrameError::HeadNotTracked => "head",
            FrameError::NotFinite { field, .. }
            | FrameError::QuaternionTooSmall { field, .. }
            | FrameError::QuaternionTooLarge { field, .. }
            | FrameError::PositionOutOfRange { field, .. }
            | FrameError::AccelerationOutOfRange { field, .. } => field,
        }
    }
}

/// Validates `frame` and converts it into the model world.
///
/// `previous_time_s` is the time of the session's last accepted frame. Pure: nothing is
/// recorded, so a rejected frame leaves the session exactly as it was. Untracked or absent
/// hands and absent IMUs are `None` (the resampler holds their last known pose).
pub fn validate(
    frame: &Frame,
    settings: &InputSettings,
    previous_time_s: Option<f64>,
) -> Result<ValidFrame, FrameError> {
    if !frame.time_s.is_finite() || frame.time_s < 0.0 {
        return Err(FrameError::InvalidTime {
            time_s: frame.time_s,
        });
    }
    if let Some(previous_s) = previous_time_s {
        if frame.time_s <= previous_s {
            return Err(FrameError::NonIncreasingTime {
                time_s: frame.time_s,
                previous_s,
            });
        }
    }
    let head = match frame.head {
        Some(p) if p.tracked => model_pose(&p, Device::Head, settings)?,
        _ => return Err(FrameError::HeadNotTracked),
    };
    let hand = |p: &Option<TrackedPose>, device| match p {
        Some(p) if p.tracked => model_pose(p, device, settings).map(Some),
        _ => Ok(None),
    };
    let imu = |s: &Option<ImuSample>, device| {
        s.as_ref()
            .map(|s| model_imu(s, device, settings))
            .transpose()
    };
    Ok(ValidFrame {
        time_s: frame.time_s,
        seq: frame.seq,
        head,
        left_hand: hand(&frame.left_hand, Device::LeftHand)?,
        right_hand: hand(&frame.right_hand, Device::RightHand)?,
        left_leg: imu(&frame.left_leg_imu, Device::LeftLegImu)?,
        right_leg: imu(&frame.right_leg_imu, Device::RightLegImu)?,
        pelvis: imu(&frame.pelvis_imu, Device::PelvisImu)?,
    })
}

fn model_pose(
    p: &TrackedPose,
    device: Device,
    settings: &InputSettings,
) -> Result<WorldPose, FrameError> {
    let position = finite_vector(&p.position, device, "position")?;
    let orientation = unit_quaternion(&p.orientation, device)?;
    if position.length() > MAX_POSITION_M {
        return Err(FrameError::PositionOutOfRange {
            field: path(device, "position"),
            metres: position.length(),
        });
    }
    let c = settings.convention;
    Ok(settings.mounts.tracked(device).apply(
        c.vector_to_model(position),
        c.joint_rotation_to_model(orientation),
    ))
}

fn model_imu(
    s: &ImuSample,
    device: Device,
    settings: &InputSettings,
) -> Result<ImuReading, FrameError> {
    let orientation = unit_quaternion(&s.orientation, device)?;
    let acceleration = finite_vector(&s.acceleration, device, "acceleration")?;
    if acceleration.length() > MAX_ACCELERATION {
        return Err(FrameError::AccelerationOutOfRange {
            field: path(device, "acceleration"),
            magnitude: acceleration.length(),
        });
    }
    let c = settings.convention;
    // The heading turns about world up, so it leaves gravity (removed here) where it is.
    let heading = settings.mounts.heading(device);
    Ok(ImuReading {
        rotation: (heading * c.joint_rotation_to_model(orientation) * settings.mounts.get(device))
            .normalize(),
        acceleration: heading
            * c.acceleration_to_model(settings.acceleration, orientation, acceleration),
    })
}

fn path(device: Device, component: &str) -> String {
    format!("{}.{component}", device.name())
}

fn check_finite(values: &[f32], device: Device, component: &str) -> Result<(), FrameError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(FrameError::NotFinite {
            field: path(device, component),
            index,
            value: values[index],
        }),
        None => Ok(()),
    }
}

fn finite_vector(v: &[f32; 3], device: Device, component: &str) -> Result<DVec3, FrameError> {
    check_finite(v, device, component)?;
    Ok(DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64))
}

fn unit_quaternion(q: &[f32; 4], device: Device) -> Result<DQuat, FrameError> {
    check_finite(q, device, "orientation")?;
    let q = DQuat::from_xyzw(q[0] as f64, q[1] as f64, q[2] as f64, q[3] as f64);
    let norm = q.length();
    let field = || path(device, "orientation");
    if norm < MIN_QUATERNION_NORM {
        return Err(FrameError::QuaternionTooSmall {
            field: field(),
            norm,
        });
    }
    if norm > MAX_QUATERNION_NORM {
        return Err(FrameError::QuaternionTooLarge {
            field: field(),
            norm,
        });
    }
    Ok(q / norm)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mounts::RigidOffset;

    fn pose_at(position: [f32; 3]) -> TrackedPose {
        TrackedPose {
            position,
            orientation: [0.0, 0.0, 0.0, 1.0],
            tracked: true,
        }
    }

    fn full_frame(time_s: f64) -> Frame {
        let imu = ImuSample {
            orientation: [0.0, 0.0, 0.0, 1.0],
            acceleration: [0.0, 9.80665, 0.0],
        };
        Frame {
            time_s,
            seq: Some(7),
            head: Some(pose_at([0.0, 1.6, 0.0])),
            left_hand: Some(pose_at([-0.2, 1.0, -0.3])),
            right_hand: Some(pose_at([0.2, 1.0, -0.3])),
            left_leg_imu: Some(imu),
            right_leg_imu: Some(imu),
            pelvis_imu: Some(imu),
        }
    }

    fn check(frame: &Frame) -> Result<ValidFrame, FrameError> {
        validate(frame, &InputSettings::default(), Some(0.5))
    }

    #[test]
    fn a_good_openxr_frame_lands_in_the_model_world() {
        let v = check(&full_frame(1.0)).unwrap();
        assert!((v.head().position - DVec3::new(0.0, 0.0, 1.6)).length() < 1e-6);
        assert!((v.left_hand().unwrap().position - DVec3::new(-0.2, 0.3, 1.0)).length() < 1e-6);
        // A resting IMU reading +g along its up has no free acceleration.
        assert!(v.pelvis().unwrap().acceleration.length() < 1e-5);
        assert_eq!(v.seq(), Some(7));
    }

    #[test]
    fn quaternions_are_normalised() {
        let mut f = full_frame(1.0);
        f.head.as_mut().unwrap().orientation = [0.0, 0.0, 0.0, 2.0];
        let v = check(&f).unwrap();
        assert!((v.head().rotation.length() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn untracked_or_missing_controllers_are_none_and_unchecked() {
        let mut f = full_frame(1.0);
        f.left_hand = Some(TrackedPose {
            position: [f32::NAN; 3],
            orientation: [0.0; 4],
            tracked: false,
        });
        f.right_hand = None;
        f.pelvis_imu = None;
        let v = check(&f).unwrap();
        assert!(v.left_hand().is_none() && v.right_hand().is_none() && v.pelvis().is_none());
        assert!(v.left_leg().is_some());
    }

    #[test]
    fn every_error_class_names_its_field() {
        let mut nan = full_frame(1.0);
        nan.right_leg_imu.as_mut().unwrap().acceleration[2] = f32::NAN;
        let mut zero_quat = full_frame(1.0);
        zero_quat.left_hand.as_mut().unwrap().orientation = [0.0; 4];
        let mut huge_quat = full_frame(1.0);
        huge_quat.head.as_mut().unwrap().orientation = [20.0, 0.0, 0.0, 0.0];
        let mut far = full_frame(1.0);
        far.right_hand.as_mut().unwrap().position = [0.0, 0.0, 150.0];
        let mut shaken = full_frame(1.0);
        shaken.pelvis_imu.as_mut().unwrap().acceleration = [0.0, 200.0, 0.0];
        let mut untracked_head = full_frame(1.0);
        untracked_head.head.as_mut().unwrap().tracked = false;
        let mut headless = full_frame(1.0);
        headless.head = None;

        let messages: Vec<String> = [
            nan,
            zero_quat,
            huge_quat,
            far,
            shaken,
            untracked_head,
            headless,
        ]
        .iter()
        .map(|f| check(f).unwrap_err().to_string())
        .collect();
        assert_eq!(
            messages[0],
            "right_leg_imu.acceleration: component 2 is NaN, not a finite number"
        );
        assert_eq!(
            messages[1],
            "left_hand.orientation: quaternion norm 0 is too small (minimum 0.001)"
        );
        assert!(messages[2].starts_with("head.orientation: quaternion norm 20 is too large"));
        assert!(messages[3].starts_with("right_hand.position: |position| 150 m exceeds 100 m"));
        assert!(messages[4]
            .starts_with("pelvis_imu.acceleration: |acceleration| 200 m/s^2 exceeds 16 g"));
        assert_eq!(messages[5], "head: a tracked head pose is required");
        assert_eq!(messages[6], messages[5]);
    }

    #[test]
    fn timestamps_must_be_valid_and_strictly_increasing() {
        for bad in [f64::NAN, f64::INFINITY, -0.1] {
            assert!(matches!(
                check(&full_frame(bad)),
                Err(FrameError::InvalidTime { .. })
            ));
        }
        assert_eq!(
            check(&full_frame(0.5)),
            Err(FrameError::NonIncreasingTime {
                time_s: 0.5,
                previous_s: 0.5
            })
        );
        assert!(validate(&full_frame(0.0), &InputSettings::default(), None).is_ok());
    }

    #[test]
    fn json_wire_format_round_trips_and_rejects_unknown_fields() {
        let f = full_frame(1.25);
        let text = serde_json::to_string(&f).unwrap();
        assert!(
            !text.contains("tracked"),
            "tracked=true is the default and is omitted: {text}"
        );
        assert_eq!(serde_json::from_str::<Frame>(&text).unwrap(), f);
        let minimal: Frame = serde_json::from_str(
            r#"{"time_s":0.5,"head":{"position":[0,1.6,0],"orientation":[0,0,0,1]}}"#,
        )
        .unwrap();
        assert!(minimal.head.unwrap().tracked && minimal.left_hand.is_none());
        let typo = r#"{"time_s":0.5,"left_hnad":{"position":[0,1,0],"orientation":[0,0,0,1]}}"#;
        assert!(serde_json::from_str::<Frame>(typo)
            .unwrap_err()
            .to_string()
            .contains("left_hnad"));
    }

    #[test]
    fn mount_offsets_rotate_the_joint_frame() {
        let mut settings = InputSettings {
            convention: Convention::ZUp,
            ..Default::default()
        };
        let offset = DQuat::from_rotation_z(0.3);
        settings.mounts.set(Device::PelvisImu, offset);
        let v = validate(&full_frame(1.0), &settings, None).unwrap();
        assert!(v.pelvis().unwrap().rotation.dot(offset).abs() > 1.0 - 1e-12);
    }

    #[test]
    fn a_tracked_offset_moves_the_joint_in_the_device_frame_and_inverts() {
        let mut settings = InputSettings {
            convention: Convention::ZUp,
            ..Default::default()
        };
        let offset = RigidOffset {
            translation: DVec3::new(0.0, -0.06, -0.09),
            rotation: DQuat::from_rotation_x(0.2),
        };
        settings.mounts.set_tracked(Device::Head, offset);
        let mut frame = full_frame(1.0);
        let turned = DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2);
        frame.head.as_mut().unwrap().orientation = [
            turned.x as f32,
            turned.y as f32,
            turned.z as f32,
            turned.w as f32,
        ];
        let head = validate(&frame, &settings, None).unwrap().head();
        // Turned 90 degrees about z, the device's -z (back) offset points along world x... its
        // z axis maps to z, its y axis to -x: y -0.06 lands at +0.06 in x.
        let p = frame.head.unwrap().position;
        let expected = DVec3::new(p[0] as f64 + 0.06, p[1] as f64, p[2] as f64 - 0.09);
        assert!(
            (head.position - expected).length() < 1e-6,
            "{}",
            head.position
        );
        let device = offset.device_pose(head);
        assert!(
            (device.position - DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64)).length() < 1e-6
        );
        assert!(device.rotation.dot(turned).abs() > 1.0 - 1e-9);
    }

    #[test]
    fn an_imu_heading_turns_its_rotation_and_acceleration_about_world_up() {
        let mut settings = InputSettings {
            convention: Convention::ZUp,
            acceleration: AccelerationInput::WorldLinear,
            ..Default::default()
        };
        let heading = DQuat::from_rotation_z(0.5);
        settings.mounts.set_heading(Device::LeftLegImu, heading);
        let mut frame = full_frame(1.0);
        frame.left_leg_imu.as_mut().unwrap().acceleration = [1.0, 0.0, 2.0];
        let leg = validate(&frame, &settings, None)
            .unwrap()
            .left_leg()
            .unwrap();
        assert!(leg.rotation.dot(heading).abs() > 1.0 - 1e-12);
        let expected = heading * DVec3::new(1.0, 0.0, 2.0);
        assert!((leg.acceleration - expected).length() < 1e-6);
    }
}

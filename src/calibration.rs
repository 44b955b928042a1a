//! IMU mounting calibration: how each body-worn sensor sits on its segment, as the mount offsets
//! `frame::validate` applies (`R_joint = R_sensor * offset`). Either given explicitly, or
//! measured from one frame of the user standing upright (every segment then has the head's heading).

use glam::{DMat3, DQuat, DVec3};

use crate::frame::{Device, MountOffsets, ValidFrame};

/// The three body-worn IMUs, in feature order.
pub const IMU_DEVICES: [Device; 3] = [Device::LeftLegImu, Device::RightLegImu, Device::PelvisImu];

/// A calibration command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Calibration {
    /// The user stands upright, legs straight, facing where the headset looks (a glance up or
    /// down is fine): each IMU's current orientation becomes its segment's standing orientation.
    Standing,
    /// Explicit offsets (segment frame relative to the sensor frame) for the IMUs given, in
    /// `IMU_DEVICES` order; the others keep theirs.
    Offsets([Option<DQuat>; 3]),
}

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CalibrationError {
    #[error("calibrate.standing: no frame accepted yet to measure the standing pose from")]
    NoFrame,
    #[error("calibrate.standing: the frame carries no IMU to calibrate")]
    NoImu,
    #[error(
        "calibrate.standing: the headset looks {degrees:.0} deg from the horizon; stand upright \
         and look ahead"
    )]
    HeadNotLevel { degrees: f64 },
    #[error("calibrate.offsets.{field}: quaternion norm {norm} is not usable (need about 1)")]
    BadOffset { field: &'static str, norm: f64 },
    #[error("calibrate.offsets: no offset given")]
    NoOffsets,
}

/// Furthest the head's forward axis may be from the horizon for a standing calibration.
const MAX_HEAD_PITCH_DEG: f64 = 60.0;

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

/// The offsets that make the IMUs of `frame` (validated under `current`) read as segments of
/// a person standing upright with the head's heading. IMUs absent from the frame keep theirs.
pub fn standing_offsets(
    frame: &ValidFrame,
    current: &MountOffsets,
) -> Result<MountOffsets, CalibrationError> {
    let target = standing_rotation(frame.head().rotation)?;
    let readings = [frame.left_leg(), frame.right_leg(), frame.pelvis()];
    if readings.iter().all(Option::is_none) {
        return Err(CalibrationError::NoImu);
    }
    let mut offsets = *current;
    for (device, reading) in IMU_DEVICES.into_iter().zip(readings) {
        if let Some(reading) = reading {
            // reading = sensor * old, so sensor^-1 * target = old * reading^-1 * target.
            let old = current.get(device);
            offsets.set(device, old * reading.rotation.inverse() * target);
        }
    }
    Ok(offsets)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::convention::Convention;
    use crate::frame::{validate, Frame, ImuSample, InputSettings, TrackedPose};

    fn quat(q: DQuat) -> [f32; 4] {
        [q.x as f32, q.y as f32, q.z as f32, q.w as f32]
    }

    /// A z-up frame: head turned `yaw` and tilted down a little, IMUs mounted crookedly.
    fn standing_frame(yaw: f64, mounts: [DQuat; 3]) -> Frame {
        let standing = DQuat::from_rotation_z(yaw) * DQuat::from_rotation_x(90f64.to_radians());
        let head = standing * DQuat::from_rotation_x(0.3);
        let imu = |mount: DQuat| ImuSample {
            // sensor = segment * mount^-1, so that sensor * mount = segment.
            orientation: quat(standing * mount.inverse()),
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
            left_leg_imu: Some(imu(mounts[0])),
            right_leg_imu: Some(imu(mounts[1])),
            pelvis_imu: Some(imu(mounts[2])),
        }
    }

    fn z_up() -> InputSettings {
        InputSettings {
            convention: Convention::ZUp,
            ..InputSettings::default()
        }
    }

    #[test]
    fn standing_calibration_recovers_the_mounts() {
        let mounts = [
            DQuat::from_rotation_y(0.7),
            DQuat::from_euler(glam::EulerRot::XYZ, 0.2, -1.1, 0.4),
            DQuat::from_rotation_z(2.5),
        ];
        let yaw = 0.9;
        let frame = standing_frame(yaw, mounts);
        let mut settings = z_up();
        let raw = validate(&frame, &settings, None).unwrap();
        settings.mounts = standing_offsets(&raw, &settings.mounts).unwrap();
        for (device, mount) in IMU_DEVICES.into_iter().zip(mounts) {
            assert!(settings.mounts.get(device).dot(mount).abs() > 1.0 - 1e-9);
        }
        // Revalidated with the offsets, every IMU reads as a standing segment.
        let calibrated = validate(&frame, &settings, None).unwrap();
        let standing = DQuat::from_rotation_z(yaw) * DQuat::from_rotation_x(90f64.to_radians());
        for imu in [
            calibrated.left_leg(),
            calibrated.right_leg(),
            calibrated.pelvis(),
        ] {
            assert!(imu.unwrap().rotation.dot(standing).abs() > 1.0 - 1e-9);
        }
    }

    #[test]
    fn calibrating_twice_changes_nothing() {
        let frame = standing_frame(-2.0, [DQuat::from_rotation_x(1.0); 3]);
        let mut settings = z_up();
        let raw = validate(&frame, &settings, None).unwrap();
        settings.mounts = standing_offsets(&raw, &settings.mounts).unwrap();
        let once = settings.mounts;
        let again = validate(&frame, &settings, None).unwrap();
        let twice = standing_offsets(&again, &settings.mounts).unwrap();
        for device in IMU_DEVICES {
            assert!(once.get(device).dot(twice.get(device)).abs() > 1.0 - 1e-12);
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

//! Device profiles: where the SMPL head joint and wrists sit relative to the poses a real
//! headset and its controllers report (the OpenXR view pose, the controllers' grip or aim
//! pose), as the rigid offsets `frame::validate` applies. Sources and uncertainty: docs/devices.md.

use glam::{DMat3, DQuat, DVec3};

use crate::frame::Device;
use crate::mounts::{MountOffsets, RigidOffset};

crate::named_enum! {
    /// What the head and hand poses a session sends are.
    #[derive(Default)]
    pub enum DeviceProfile: "device profile" {
        /// The SMPL joints themselves (head joint 15, wrists 20 and 21): no offsets. What the
        /// network was trained on; synthetic data and motion capture send this.
        #[default]
        Joints = "joints",
        /// The OpenXR view pose and grip poses of any runtime that follows the specification's
        /// grip definition (WebXR `gripSpace` too). No aim offset is known for it.
        OpenXrGrip = "openxr-grip",
        MetaQuest2 = "meta-quest-2",
        MetaQuest3 = "meta-quest-3",
        MetaQuestPro = "meta-quest-pro",
        Pico4 = "pico-4",
        ValveIndex = "valve-index",
        HtcVive = "htc-vive",
        /// Offsets given in the start message (`device_offsets`).
        Custom = "custom",
    }
}

crate::named_enum! {
    /// Which controller pose a session sends for each hand.
    #[derive(Default)]
    pub enum ControllerPose: "controller pose" {
        /// OpenXR `/input/grip/pose` (WebXR `gripSpace`).
        #[default]
        Grip = "grip",
        /// OpenXR `/input/aim/pose` (WebXR `targetRaySpace`).
        Aim = "aim",
    }
}

/// The stature the built-in offsets are sized for; a standing calibration scales them by the
/// user's stature over this.
pub const REFERENCE_STATURE_M: f64 = 1.70;

/// Head joint 15 relative to the OpenXR view pose (the centroid of the eyes), in view axes
/// (x right, y up, -z forward): below and behind the eyes. Anthropometric estimate for a
/// 1.70 m adult, about +-3 cm; see docs/devices.md.
pub const HEAD_JOINT_IN_VIEW: DVec3 = DVec3::new(0.0, -0.07, 0.09);

/// The grip position (palm centroid at the palm surface, OpenXR 1.0 "grip" pose) from the
/// wrist joint, metres: along the hand and out of the palm.
const GRIP_DISTAL_M: f64 = 0.045;
const GRIP_PALMAR_M: f64 = 0.025;
/// Angle of the grip's -z (the axis through the closed fingers, little finger to thumb) from
/// the palm's thumb-ward direction towards the fingers: the oblique palmar crease, so that a
/// held handle sits about 70 degrees from the forearm. Estimate, +-10 degrees.
const GRIP_TILT_DEG: f64 = 20.0;

/// The aim pose in the grip frame, left hand, OpenXR axes: (translation, rotation about grip x
/// in degrees), for the controllers whose runtime's offsets are published.
fn aim_in_grip(profile: DeviceProfile) -> Option<(DVec3, f64)> {
    match profile {
        // Monado's Index driver (src/xrt/auxiliary/vive/vive_poses.c): grip and aim relative
        // to the controller's raw pose; aim in grip is their difference (the small y and z
        // turns, under 3 degrees, are left out).
        DeviceProfile::ValveIndex => Some((DVec3::new(0.006, -0.029, -0.106), -55.4)),
        _ => None,
    }
}

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DeviceProfileError {
    #[error(
        "start.controller_pose: no aim offset is published for {profile}; send grip poses, or \
         a custom profile with device_offsets"
    )]
    NoAimOffset { profile: &'static str },
    #[error("start.device_offsets: given for profile {profile}; only \"custom\" takes offsets")]
    OffsetsNotCustom { profile: &'static str },
    #[error("start.device_offsets: profile \"custom\" needs device_offsets")]
    CustomWithoutOffsets,
    #[error("start.device_offsets.{field}: {problem}")]
    BadOffset {
        field: &'static str,
        problem: String,
    },
}

/// The offsets of a custom profile: the joint's pose in each device's own frame (as the
/// session's input convention has it), `None` for a device sent as its joint.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DeviceOffsets {
    pub head: Option<(DVec3, DQuat)>,
    pub left_hand: Option<(DVec3, DQuat)>,
    pub right_hand: Option<(DVec3, DQuat)>,
}

/// Largest offset a custom profile may give: beyond it no device is on the body.
const MAX_OFFSET_M: f64 = 0.5;

impl DeviceOffsets {
    fn entries(&self) -> [(Device, Option<(DVec3, DQuat)>); 3] {
        [
            (Device::Head, self.head),
            (Device::LeftHand, self.left_hand),
            (Device::RightHand, self.right_hand),
        ]
    }
}

/// A session's profile, checked: what `offsets` turns into the mounts of its tracked devices.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DeviceSetup {
    pub profile: DeviceProfile,
    pub controller_pose: ControllerPose,
    pub custom: Option<DeviceOffsets>,
}

impl DeviceSetup {
    /// Checks that the combination is one the profile can serve.
    pub fn new(
        profile: DeviceProfile,
        controller_pose: ControllerPose,
        custom: Option<DeviceOffsets>,
    ) -> Result<DeviceSetup, DeviceProfileError> {
        match (profile, custom) {
            (DeviceProfile::Custom, None) => return Err(DeviceProfileError::CustomWithoutOffsets),
            (DeviceProfile::Custom, Some(offsets)) => check_custom(&offsets)?,
            (p, Some(_)) => return Err(DeviceProfileError::OffsetsNotCustom { profile: p.name() }),
            (_, None) => {}
        }
        let needs_aim = controller_pose == ControllerPose::Aim
            && !matches!(profile, DeviceProfile::Joints | DeviceProfile::Custom);
        if needs_aim && aim_in_grip(profile).is_none() {
            return Err(DeviceProfileError::NoAimOffset {
                profile: profile.name(),
            });
        }
        Ok(DeviceSetup {
            profile,
            controller_pose,
            custom,
        })
    }

    /// `mounts` with the tracked devices' offsets of this setup, for a user `scale` times the
    /// reference stature, in a session whose input convention is `convention`.
    pub fn apply(
        &self,
        mounts: &MountOffsets,
        convention: crate::convention::Convention,
        scale: f64,
    ) -> MountOffsets {
        let mut out = *mounts;
        for device in [Device::Head, Device::LeftHand, Device::RightHand] {
            let offset = match (self.profile, &self.custom) {
                (DeviceProfile::Joints, _) => RigidOffset::IDENTITY,
                (DeviceProfile::Custom, Some(custom)) => {
                    let given = custom.entries().into_iter().find(|(d, _)| *d == device);
                    match given.and_then(|(_, o)| o) {
                        Some((t, q)) => convention.device_offset_to_joint_axes(t, q),
                        None => RigidOffset::IDENTITY,
                    }
                }
                (profile, _) => {
                    let (t, q) = builtin_offset(profile, self.controller_pose, device);
                    // Built-in offsets are in OpenXR device axes, which every convention's
                    // device frame becomes once mirrored (docs/conventions.md).
                    crate::convention::Convention::OpenXr
                        .device_offset_to_joint_axes(t, q)
                        .scaled(scale)
                }
            };
            out.set_tracked(device, offset);
        }
        out
    }
}

fn check_custom(offsets: &DeviceOffsets) -> Result<(), DeviceProfileError> {
    for (device, entry) in offsets.entries() {
        let Some((t, q)) = entry else { continue };
        let bad = |problem: String| DeviceProfileError::BadOffset {
            field: device.name(),
            problem,
        };
        if !t.is_finite() || t.length() > MAX_OFFSET_M {
            return Err(bad(format!(
                "position {t} must be finite and within {MAX_OFFSET_M} m"
            )));
        }
        let norm = q.length();
        if !norm.is_finite() || !(0.5..=2.0).contains(&norm) {
            return Err(bad(format!("orientation norm {norm} is not a rotation")));
        }
    }
    Ok(())
}

/// The joint's pose in the device frame (OpenXR axes) for a built-in profile.
pub fn builtin_offset(
    profile: DeviceProfile,
    controller_pose: ControllerPose,
    device: Device,
) -> (DVec3, DQuat) {
    // The joint frame in an OpenXR device frame when the device is the joint's own pose:
    // 180 degrees about y (docs/conventions.md, `C`).
    let joint_axes = DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0);
    match device {
        Device::Head => (HEAD_JOINT_IN_VIEW, joint_axes),
        Device::LeftHand | Device::RightHand => {
            let left = device == Device::LeftHand;
            let (t, q) = wrist_in_grip(left);
            match (controller_pose, aim_in_grip(profile)) {
                (ControllerPose::Aim, Some((aim_t, aim_deg))) => {
                    let (aim_t, aim_q) =
                        mirror_for(left, aim_t, DQuat::from_rotation_x(aim_deg.to_radians()));
                    // wrist in aim = aim^-1 * wrist-in-grip (all in grip axes).
                    let inv = aim_q.inverse();
                    (inv * (t - aim_t), inv * q)
                }
                _ => (t, q),
            }
        }
        Device::LeftLegImu | Device::RightLegImu | Device::PelvisImu => (DVec3::ZERO, joint_axes),
    }
}

/// A left-hand offset for the left hand, mirrored across the grip's x for the right hand
/// (the right grip is the left one reflected through the body's midplane).
fn mirror_for(left: bool, t: DVec3, q: DQuat) -> (DVec3, DQuat) {
    if left {
        (t, q)
    } else {
        (
            DVec3::new(-t.x, t.y, t.z),
            DQuat::from_xyzw(q.x, -q.y, -q.z, q.w),
        )
    }
}

/// The wrist joint's pose in the OpenXR grip frame, from the specification's grip axes and the
/// hand's geometry. Worked in the wrist's own rest frame (SMPL T-pose, palm down: x body-left,
/// y up = back of the hand, z forward = thumb side).
fn wrist_in_grip(left: bool) -> (DVec3, DQuat) {
    let tilt = GRIP_TILT_DEG.to_radians();
    // Towards the fingers: body-left for the left hand, body-right for the right.
    let distal = if left { DVec3::X } else { -DVec3::X };
    let thumb = DVec3::Z;
    let palm_normal = -DVec3::Y; // the palm faces down
                                 // +x: out of the palm for the left hand, into it for the right.
    let x = if left { palm_normal } else { -palm_normal };
    // -z: through the closed fingers, little finger to thumb, leaning towards the fingers.
    let z = -(thumb * tilt.cos() + distal * tilt.sin());
    let y = z.cross(x);
    let grip = DMat3::from_cols(x, y, z);
    let grip_position = distal * GRIP_DISTAL_M + palm_normal * GRIP_PALMAR_M;
    let to_grip = grip.transpose();
    (
        to_grip * -grip_position,
        DQuat::from_mat3(&to_grip).normalize(),
    )
}

/// The built-in offsets as `hmdposer devices` prints them and the data generator reads them
/// (tools/motion/device_profiles.json): per profile and controller pose, each tracked device's
/// offset in its joint-axed frame at the reference stature.
pub fn table_json() -> serde_json::Value {
    let mut profiles = serde_json::Map::new();
    for &profile in DeviceProfile::ALL {
        if matches!(profile, DeviceProfile::Joints | DeviceProfile::Custom) {
            continue;
        }
        let mut poses = serde_json::Map::new();
        for &pose in ControllerPose::ALL {
            let Ok(setup) = DeviceSetup::new(profile, pose, None) else {
                continue;
            };
            let mounts = setup.apply(
                &MountOffsets::default(),
                crate::convention::Convention::ZUp,
                1.0,
            );
            let devices: serde_json::Map<String, serde_json::Value> =
                [Device::Head, Device::LeftHand, Device::RightHand]
                    .into_iter()
                    .map(|d| {
                        let o = mounts.tracked(d);
                        let round = |v: f64| (v * 1e9).round() / 1e9;
                        let json = serde_json::json!({
                            "translation": o.translation.to_array().map(round),
                            "rotation": o.rotation.to_array().map(round),
                        });
                        (d.name().to_owned(), json)
                    })
                    .collect();
            poses.insert(pose.name().to_owned(), devices.into());
        }
        profiles.insert(profile.name().to_owned(), poses.into());
    }
    serde_json::json!({
        "format": "hmdposer-device-profiles/1",
        "frame": "each device's joint-axed frame (x left, y up, z forward); joint = device * offset",
        "reference_stature_m": REFERENCE_STATURE_M,
        "profiles": profiles,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::convention::Convention;

    #[test]
    fn the_grip_axes_follow_the_openxr_definition() {
        for left in [true, false] {
            let (t, q) = wrist_in_grip(left);
            // The grip frame in the wrist frame is the inverse.
            let grip = DMat3::from_quat(q.inverse());
            let palm_normal = -DVec3::Y;
            let x = grip * DVec3::X;
            let expected_x = if left { palm_normal } else { -palm_normal };
            assert!((x - expected_x).length() < 1e-12, "{left}: +x {x}");
            // -z points thumb-ward (and a little towards the fingers).
            let minus_z = grip * -DVec3::Z;
            assert!(minus_z.z > 0.9, "{left}: -z {minus_z}");
            // The wrist is behind the grip, along the arm, and on the back-of-hand side.
            let wrist_from_grip = grip * t;
            let distal = if left { 1.0 } else { -1.0 };
            assert!(wrist_from_grip.x * distal < -0.04 && wrist_from_grip.y > 0.02);
            assert!((grip.determinant() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn right_hand_offsets_mirror_the_left() {
        for pose in ControllerPose::ALL {
            let profile = DeviceProfile::ValveIndex;
            let (tl, ql) = builtin_offset(profile, *pose, Device::LeftHand);
            let (tr, qr) = builtin_offset(profile, *pose, Device::RightHand);
            assert!(
                (tr - DVec3::new(-tl.x, tl.y, tl.z)).length() < 1e-12,
                "{pose}"
            );
            let mirrored = DQuat::from_xyzw(ql.x, -ql.y, -ql.z, ql.w);
            assert!(qr.dot(mirrored).abs() > 1.0 - 1e-12, "{pose}");
        }
    }

    #[test]
    fn aim_needs_a_published_offset_and_custom_needs_offsets() {
        assert!(DeviceSetup::new(DeviceProfile::ValveIndex, ControllerPose::Aim, None).is_ok());
        assert_eq!(
            DeviceSetup::new(DeviceProfile::Pico4, ControllerPose::Aim, None),
            Err(DeviceProfileError::NoAimOffset { profile: "pico-4" })
        );
        assert_eq!(
            DeviceSetup::new(DeviceProfile::Custom, ControllerPose::Grip, None),
            Err(DeviceProfileError::CustomWithoutOffsets)
        );
        let offsets = DeviceOffsets {
            head: Some((DVec3::new(0.0, 0.0, 2.0), DQuat::IDENTITY)),
            ..DeviceOffsets::default()
        };
        assert!(matches!(
            DeviceSetup::new(DeviceProfile::Custom, ControllerPose::Grip, Some(offsets)),
            Err(DeviceProfileError::BadOffset { field: "head", .. })
        ));
        assert_eq!(
            DeviceSetup::new(
                DeviceProfile::OpenXrGrip,
                ControllerPose::Grip,
                Some(offsets)
            ),
            Err(DeviceProfileError::OffsetsNotCustom {
                profile: "openxr-grip"
            })
        );
    }

    #[test]
    fn the_joints_profile_changes_nothing_and_every_convention_agrees() {
        let setup = DeviceSetup::default();
        let mounts = setup.apply(&MountOffsets::default(), Convention::OpenXr, 1.0);
        assert_eq!(mounts, MountOffsets::default());
        // A built-in profile gives the same joint-axes offset whatever the convention.
        let grip = DeviceSetup::new(DeviceProfile::OpenXrGrip, ControllerPose::Grip, None).unwrap();
        let a = grip.apply(&MountOffsets::default(), Convention::OpenXr, 1.0);
        let b = grip.apply(&MountOffsets::default(), Convention::Unity, 1.0);
        assert_eq!(a, b);
        // The head joint is below and behind the eyes: joint axes are x left, y up, z forward.
        let head = a.tracked(Device::Head);
        assert!(head.translation.y < -0.05 && head.translation.z < -0.05);
        assert!(head.rotation.dot(DQuat::IDENTITY).abs() > 1.0 - 1e-12);
        let twice = grip.apply(&MountOffsets::default(), Convention::OpenXr, 2.0);
        let doubled = twice.tracked(Device::LeftHand).translation;
        assert!((doubled - 2.0 * a.tracked(Device::LeftHand).translation).length() < 1e-12);
    }
}

//! Coordinate conventions: converts poses between a session's declared world (OpenXR, Unity,
//! native z-up) and the model's AMASS z-up world, and back for outputs.
//! See docs/conventions.md for the frames, the derivation and a worked example.

use glam::{DQuat, DVec3};

use crate::mounts::RigidOffset;

/// Standard gravity, m/s^2.
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Gravitational acceleration in the model world (z up).
pub const GRAVITY: DVec3 = DVec3::new(0.0, 0.0, -STANDARD_GRAVITY);

crate::named_enum! {
    /// The world a client's poses are expressed in.
    ///
    /// The model world is AMASS's: right-handed, z up, metres, and every rotation it holds is
    /// the global rotation of an SMPL joint frame (rest axes x = body left, y = up, z = forward).
    #[derive(Default)]
    pub enum Convention: "convention" {
        /// Right-handed, y up, the user initially looks along -z; device frames look along
        /// their local -z with local y up (the OpenXR view/aim convention).
        #[default]
        OpenXr = "openxr",
        /// Left-handed, y up, the user looks along +z; device frames look along local +z.
        Unity = "unity",
        /// Already the model world, with rotations already SMPL joint frames: no conversion.
        ZUp = "zup",
    }
}

crate::named_enum! {
    /// What an IMU's `acceleration` field holds.
    #[derive(Default)]
    pub enum AccelerationInput: "acceleration input" {
        /// Raw accelerometer output: specific force in the sensor's own frame, gravity included
        /// (reads about +9.81 m/s^2 along sensor up at rest), as raw IMU APIs report it.
        #[default]
        SpecificForce = "specific-force",
        /// Free (gravity-removed) linear acceleration already in the session's world frame.
        WorldLinear = "world-linear",
    }
}

/// OpenXR world -> model world: +90 degrees about x, (x, y, z) -> (x, -z, y). Maps XR up (+y)
/// to model up (+z) and XR forward (-z) to model +y.
fn xr_to_model() -> DQuat {
    DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2)
}

/// The SMPL joint frame expressed in an OpenXR device frame: 180 degrees about the device's y.
/// A device looks along its -z with x to its right; the joint's forward (+z) is therefore the
/// device's -z and the joint's left (+x) the device's -x, while up is shared.
fn joint_in_xr_device() -> DQuat {
    DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0)
}

/// Reflection z -> -z, the change of handedness between Unity and OpenXR (an involution).
fn mirror_z(v: DVec3) -> DVec3 {
    DVec3::new(v.x, v.y, -v.z)
}

/// The rotation S R S for the reflection S = diag(1, 1, -1), in quaternion form.
fn mirror_z_rotation(q: DQuat) -> DQuat {
    DQuat::from_xyzw(-q.x, -q.y, q.z, q.w)
}

impl Convention {
    /// A world-frame vector or position in this convention, expressed in the model world.
    pub fn vector_to_model(self, v: DVec3) -> DVec3 {
        match self {
            Convention::ZUp => v,
            Convention::OpenXr => xr_to_model() * v,
            Convention::Unity => xr_to_model() * mirror_z(v),
        }
    }

    /// Inverse of [`Convention::vector_to_model`].
    pub fn vector_from_model(self, v: DVec3) -> DVec3 {
        match self {
            Convention::ZUp => v,
            Convention::OpenXr => xr_to_model().inverse() * v,
            Convention::Unity => mirror_z(xr_to_model().inverse() * v),
        }
    }

    /// A device's own frame (the frame its accelerometer reads in) as a rotation in the model
    /// world; `orientation` is the device-to-world rotation in this convention.
    pub fn device_rotation_to_model(self, orientation: DQuat) -> DQuat {
        match self {
            Convention::ZUp => orientation,
            Convention::OpenXr => xr_to_model() * orientation,
            Convention::Unity => xr_to_model() * mirror_z_rotation(orientation),
        }
    }

    /// Global rotation, in the model world, of the SMPL joint frame a device stands for
    /// (before any per-device mounting offset).
    pub fn joint_rotation_to_model(self, orientation: DQuat) -> DQuat {
        (self.device_rotation_to_model(orientation) * self.joint_in_device()).normalize()
    }

    /// Inverse of [`Convention::joint_rotation_to_model`]: a joint's global rotation in the model
    /// world as the orientation a device of this convention would report for that joint.
    pub fn joint_rotation_from_model(self, rotation: DQuat) -> DQuat {
        let device_in_model = rotation * self.joint_in_device().inverse();
        let q = match self {
            Convention::ZUp => device_in_model,
            Convention::OpenXr => xr_to_model().inverse() * device_in_model,
            Convention::Unity => mirror_z_rotation(xr_to_model().inverse() * device_in_model),
        };
        q.normalize()
    }

    /// World-frame free acceleration in the model world from an IMU reading in this convention.
    /// `orientation` is the IMU's device-to-world rotation in this convention (unit).
    pub fn acceleration_to_model(
        self,
        mode: AccelerationInput,
        orientation: DQuat,
        acceleration: DVec3,
    ) -> DVec3 {
        match mode {
            AccelerationInput::WorldLinear => self.vector_to_model(acceleration),
            AccelerationInput::SpecificForce => {
                // The reading lives in the sensor frame; Unity's sensor frame is left-handed
                // like its world, so it is mirrored together with the rotation.
                let local = match self {
                    Convention::Unity => mirror_z(acceleration),
                    Convention::OpenXr | Convention::ZUp => acceleration,
                };
                self.device_rotation_to_model(orientation) * local + GRAVITY
            }
        }
    }

    /// A joint's pose in a device's own frame, as a client of this convention states it
    /// (translation in device axes, the joint frame relative to the device frame), as the
    /// offset `frame::validate` applies in the device's joint-axed frame.
    pub fn device_offset_to_joint_axes(self, translation: DVec3, rotation: DQuat) -> RigidOffset {
        let (t, q) = match self {
            // A z-up device is already joint-axed.
            Convention::ZUp => (translation, rotation),
            Convention::OpenXr => (translation, rotation),
            Convention::Unity => (mirror_z(translation), mirror_z_rotation(rotation)),
        };
        let to_joint_axes = self.joint_in_device().inverse();
        RigidOffset {
            translation: to_joint_axes * t,
            rotation: (to_joint_axes * q).normalize(),
        }
    }

    fn joint_in_device(self) -> DQuat {
        match self {
            Convention::ZUp => DQuat::IDENTITY,
            // A Unity device, once mirrored, is an OpenXR device (its +z forward becomes -z).
            Convention::OpenXr | Convention::Unity => joint_in_xr_device(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DMat3;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    fn same_rotation(a: DQuat, b: DQuat) -> bool {
        a.dot(b).abs() > 1.0 - 1e-12
    }

    fn sample_rotation() -> DQuat {
        DQuat::from_euler(glam::EulerRot::ZYX, 0.4, -0.7, 1.9)
    }

    #[test]
    fn openxr_upright_head_is_an_upright_smpl_head_facing_xr_forward() {
        let head = DMat3::from_quat(Convention::OpenXr.joint_rotation_to_model(DQuat::IDENTITY));
        let xr_forward_in_model = Convention::OpenXr.vector_to_model(DVec3::new(0.0, 0.0, -1.0));
        assert!(
            close(head * DVec3::Y, DVec3::Z),
            "joint up must be model up"
        );
        assert!(
            close(head * DVec3::Z, xr_forward_in_model),
            "joint forward must be XR forward"
        );
        assert!(close(xr_forward_in_model, DVec3::Y));
        // The user's left in XR is -x; SMPL's +x is the body's left.
        assert!(close(
            head * DVec3::X,
            Convention::OpenXr.vector_to_model(-DVec3::X)
        ));
    }

    #[test]
    fn unity_upright_head_faces_unity_forward() {
        let head = DMat3::from_quat(Convention::Unity.joint_rotation_to_model(DQuat::IDENTITY));
        assert!(close(head * DVec3::Y, DVec3::Z));
        assert!(close(
            head * DVec3::Z,
            Convention::Unity.vector_to_model(DVec3::Z)
        ));
        // Unity's +x is the user's right, so the SMPL left axis is Unity -x.
        assert!(close(
            head * DVec3::X,
            Convention::Unity.vector_to_model(-DVec3::X)
        ));
    }

    #[test]
    fn unity_and_openxr_agree_on_the_same_physical_pose() {
        // A device turned 30 degrees to the user's left: about +y in OpenXR, about -y in Unity
        // (left-handed rotation sense flips with the handedness).
        let xr = DQuat::from_rotation_y(std::f64::consts::FRAC_PI_6);
        let unity = DQuat::from_rotation_y(-std::f64::consts::FRAC_PI_6);
        let a = Convention::OpenXr.joint_rotation_to_model(xr);
        let b = Convention::Unity.joint_rotation_to_model(unity);
        assert!(same_rotation(a, b));
        let p = DVec3::new(0.3, 1.6, -0.4);
        assert!(close(
            Convention::OpenXr.vector_to_model(p),
            Convention::Unity.vector_to_model(mirror_z(p))
        ));
    }

    #[test]
    fn every_convention_round_trips_positions_and_rotations() {
        for &convention in Convention::ALL {
            let p = DVec3::new(0.3, -1.2, 2.5);
            assert!(
                close(
                    convention.vector_from_model(convention.vector_to_model(p)),
                    p
                ),
                "{convention:?}"
            );
            let q = sample_rotation();
            let back = convention.joint_rotation_from_model(convention.joint_rotation_to_model(q));
            assert!(same_rotation(back, q), "{convention:?}");
        }
    }

    #[test]
    fn a_resting_imu_has_zero_free_acceleration_in_every_convention() {
        let g = STANDARD_GRAVITY;
        let quarter_roll = DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2);
        // (convention, orientation, what a resting accelerometer reads in its own frame)
        let cases = [
            (Convention::OpenXr, DQuat::IDENTITY, DVec3::new(0.0, g, 0.0)),
            (Convention::Unity, DQuat::IDENTITY, DVec3::new(0.0, g, 0.0)),
            (Convention::ZUp, DQuat::IDENTITY, DVec3::new(0.0, 0.0, g)),
            // Rolled a quarter turn so that the sensor's +x points up (y-up worlds) ...
            (Convention::OpenXr, quarter_roll, DVec3::new(g, 0.0, 0.0)),
            (Convention::Unity, quarter_roll, DVec3::new(g, 0.0, 0.0)),
            // ... and, in the z-up world, tipped forward so that its +y points up.
            (
                Convention::ZUp,
                DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2),
                DVec3::new(0.0, g, 0.0),
            ),
        ];
        for (convention, q, reading) in cases {
            let a = convention.acceleration_to_model(AccelerationInput::SpecificForce, q, reading);
            assert!(a.length() < 1e-12, "{convention:?} {q}: {a}");
        }
    }

    #[test]
    fn world_linear_acceleration_is_only_rotated_into_the_model_world() {
        let a = DVec3::new(1.0, 2.0, 3.0);
        let out = Convention::OpenXr.acceleration_to_model(
            AccelerationInput::WorldLinear,
            sample_rotation(),
            a,
        );
        assert!(close(out, DVec3::new(1.0, -3.0, 2.0)));
    }

    #[test]
    fn a_device_pose_offset_by_its_joint_axes_is_the_joint_in_every_convention() {
        // The identity offset "the joint is the device" reads as the convention's own axes.
        for &convention in Convention::ALL {
            let own = convention.joint_in_device();
            let offset = convention.device_offset_to_joint_axes(DVec3::ZERO, own);
            assert!(
                same_rotation(offset.rotation, DQuat::IDENTITY),
                "{convention:?}"
            );
        }
        // 10 cm along the device's forward is joint-axes +z in OpenXR (device -z) and Unity
        // (device +z).
        let xr = Convention::OpenXr
            .device_offset_to_joint_axes(DVec3::new(0.0, 0.0, -0.1), DQuat::IDENTITY);
        let unity = Convention::Unity
            .device_offset_to_joint_axes(DVec3::new(0.0, 0.0, 0.1), DQuat::IDENTITY);
        assert!(close(xr.translation, DVec3::new(0.0, 0.0, 0.1)));
        assert!(close(unity.translation, xr.translation));
    }

    #[test]
    fn serde_names_are_stable() {
        let names: Vec<String> = Convention::ALL
            .iter()
            .map(|c| serde_json::to_string(c).unwrap())
            .collect();
        assert_eq!(names, ["\"openxr\"", "\"unity\"", "\"zup\""]);
        let mode: AccelerationInput = serde_json::from_str("\"world-linear\"").unwrap();
        assert_eq!(mode, AccelerationInput::WorldLinear);
    }
}

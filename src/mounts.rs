//! Where each joint sits relative to what tracks it: the rigid offset of a tracked device
//! (headset, controller) to its joint, and an IMU's mounting rotation and heading. Device
//! profiles and calibration set them; validation applies them to every frame.

use glam::{DQuat, DVec3};

use crate::frame::{Device, WorldPose};

/// Where a joint sits relative to the pose its tracked device reports: a translation and a
/// rotation, both in the device's joint-axed frame (the device frame as its convention maps it
/// onto an SMPL joint frame: x left, y up, z forward; see docs/conventions.md). The identity
/// takes the device pose as the joint pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidOffset {
    /// Metres, from the device origin to the joint.
    pub translation: DVec3,
    /// The joint frame relative to the device's joint-axed frame.
    pub rotation: DQuat,
}

impl RigidOffset {
    pub const IDENTITY: RigidOffset = RigidOffset {
        translation: DVec3::ZERO,
        rotation: DQuat::IDENTITY,
    };

    /// The joint pose of a device pose (`rotation` its joint-axed frame in the model world).
    pub fn apply(&self, position: DVec3, rotation: DQuat) -> WorldPose {
        WorldPose {
            position: position + rotation * self.translation,
            rotation: (rotation * self.rotation).normalize(),
        }
    }

    /// The device pose whose joint pose is `joint` (the inverse of [`RigidOffset::apply`]).
    pub fn device_pose(&self, joint: WorldPose) -> WorldPose {
        let rotation = (joint.rotation * self.rotation.inverse()).normalize();
        WorldPose {
            position: joint.position - rotation * self.translation,
            rotation,
        }
    }

    /// The same offset with its translation scaled (a bigger or smaller user).
    pub fn scaled(&self, factor: f64) -> RigidOffset {
        RigidOffset {
            translation: self.translation * factor,
            rotation: self.rotation,
        }
    }
}

impl Default for RigidOffset {
    fn default() -> Self {
        RigidOffset::IDENTITY
    }
}

/// How each device relates to the SMPL joint it stands for. Tracked devices (head, hands) get a
/// rigid offset from the session's device profile. IMUs get a mounting rotation on the body
/// side (`R_joint = H R_sensor O`) and a heading `H`, a rotation about world up from the IMU's
/// own world to the XR world, applied to its accelerations too. All are identity by default.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MountOffsets {
    tracked: [RigidOffset; 3],
    imu: [DQuat; 3],
    heading: [DQuat; 3],
}

impl Default for MountOffsets {
    fn default() -> Self {
        MountOffsets {
            tracked: [RigidOffset::IDENTITY; 3],
            imu: [DQuat::IDENTITY; 3],
            heading: [DQuat::IDENTITY; 3],
        }
    }
}

/// Index of an IMU among the three; tracked devices are not IMUs (a programming error).
fn imu_slot(device: Device) -> usize {
    match device {
        Device::LeftLegImu => 0,
        Device::RightLegImu => 1,
        Device::PelvisImu => 2,
        Device::Head | Device::LeftHand | Device::RightHand => {
            panic!("{} is not an IMU", device.name())
        }
    }
}

/// Index of a tracked device among the three.
fn tracked_slot(device: Device) -> usize {
    match device {
        Device::Head => 0,
        Device::LeftHand => 1,
        Device::RightHand => 2,
        Device::LeftLegImu | Device::RightLegImu | Device::PelvisImu => {
            panic!("{} is not a tracked pose", device.name())
        }
    }
}

impl MountOffsets {
    /// An IMU's mounting rotation (segment frame relative to the sensor frame).
    pub fn get(&self, imu: Device) -> DQuat {
        self.imu[imu_slot(imu)]
    }

    /// Sets an IMU's mounting rotation (normalised).
    pub fn set(&mut self, imu: Device, offset: DQuat) {
        self.imu[imu_slot(imu)] = offset.normalize();
    }

    /// The rotation about world up from an IMU's own world into the session's.
    pub fn heading(&self, imu: Device) -> DQuat {
        self.heading[imu_slot(imu)]
    }

    pub fn set_heading(&mut self, imu: Device, heading: DQuat) {
        self.heading[imu_slot(imu)] = heading.normalize();
    }

    /// A tracked device's offset to its joint (head, left hand, right hand).
    pub fn tracked(&self, device: Device) -> RigidOffset {
        self.tracked[tracked_slot(device)]
    }

    /// Every offset exactly as held (tracked, IMU mountings, headings), for a session snapshot;
    /// [`MountOffsets::from_raw`] restores them without re-normalising a bit.
    pub fn to_raw(&self) -> ([RigidOffset; 3], [DQuat; 3], [DQuat; 3]) {
        (self.tracked, self.imu, self.heading)
    }

    pub fn from_raw(tracked: [RigidOffset; 3], imu: [DQuat; 3], heading: [DQuat; 3]) -> Self {
        MountOffsets {
            tracked,
            imu,
            heading,
        }
    }

    pub fn set_tracked(&mut self, device: Device, offset: RigidOffset) {
        self.tracked[tracked_slot(device)] = RigidOffset {
            translation: offset.translation,
            rotation: offset.rotation.normalize(),
        };
    }
}

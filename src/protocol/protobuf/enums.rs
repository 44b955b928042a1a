//! The core's named enums <-> their protobuf enums, one match each way: a new variant on
//! either side fails to compile here until it is mapped.

use super::pb;
use crate::convention::{AccelerationInput, Convention};
use crate::features::Scenario;
use crate::protocol::ServiceError;
use crate::rig::Rig;

pub(in crate::protocol) fn scenario_from_proto(
    value: i32,
) -> Result<Option<Scenario>, ServiceError> {
    match pb::Scenario::try_from(value) {
        Ok(pb::Scenario::Unspecified) => Ok(None),
        Ok(pb::Scenario::Hmd) => Ok(Some(Scenario::Hmd)),
        Ok(pb::Scenario::Hmd2imu) => Ok(Some(Scenario::Hmd2Imu)),
        Ok(pb::Scenario::Hmd3imu) => Ok(Some(Scenario::Hmd3Imu)),
        Err(_) => Err(ServiceError::invalid_start(
            "start.scenario",
            format!("unknown scenario {value}"),
        )),
    }
}

pub fn scenario_to_proto(scenario: Option<Scenario>) -> pb::Scenario {
    match scenario {
        None => pb::Scenario::Unspecified,
        Some(Scenario::Hmd) => pb::Scenario::Hmd,
        Some(Scenario::Hmd2Imu) => pb::Scenario::Hmd2imu,
        Some(Scenario::Hmd3Imu) => pb::Scenario::Hmd3imu,
    }
}

pub(super) fn convention_from_proto(
    value: i32,
    field: &str,
) -> Result<Option<Convention>, ServiceError> {
    match pb::Convention::try_from(value) {
        Ok(pb::Convention::Unspecified) => Ok(None),
        Ok(pb::Convention::Openxr) => Ok(Some(Convention::OpenXr)),
        Ok(pb::Convention::Unity) => Ok(Some(Convention::Unity)),
        Ok(pb::Convention::ZUp) => Ok(Some(Convention::ZUp)),
        Err(_) => Err(ServiceError::invalid_start(
            field,
            format!("unknown convention {value}"),
        )),
    }
}

pub fn convention_to_proto(convention: Option<Convention>) -> pb::Convention {
    match convention {
        None => pb::Convention::Unspecified,
        Some(Convention::OpenXr) => pb::Convention::Openxr,
        Some(Convention::Unity) => pb::Convention::Unity,
        Some(Convention::ZUp) => pb::Convention::ZUp,
    }
}

pub(super) fn rig_from_proto(value: i32) -> Result<Rig, ServiceError> {
    match pb::Rig::try_from(value) {
        Ok(pb::Rig::Unspecified | pb::Rig::Smpl) => Ok(Rig::Smpl),
        Ok(pb::Rig::Vrm) => Ok(Rig::Vrm),
        Ok(pb::Rig::UnityHumanoid) => Ok(Rig::UnityHumanoid),
        Err(_) => Err(ServiceError::invalid_start(
            "start.output.rig",
            format!("unknown rig {value}"),
        )),
    }
}

pub(super) fn rig_to_proto(rig: Rig) -> pb::Rig {
    match rig {
        Rig::Smpl => pb::Rig::Smpl,
        Rig::Vrm => pb::Rig::Vrm,
        Rig::UnityHumanoid => pb::Rig::UnityHumanoid,
    }
}

pub(super) fn acceleration_from_proto(value: i32) -> Result<AccelerationInput, ServiceError> {
    match pb::AccelerationInput::try_from(value) {
        Ok(pb::AccelerationInput::Unspecified | pb::AccelerationInput::SpecificForce) => {
            Ok(AccelerationInput::SpecificForce)
        }
        Ok(pb::AccelerationInput::WorldLinear) => Ok(AccelerationInput::WorldLinear),
        Err(_) => Err(ServiceError::invalid_start(
            "start.acceleration_input",
            format!("unknown acceleration input {value}"),
        )),
    }
}

pub(super) fn acceleration_to_proto(input: AccelerationInput) -> pb::AccelerationInput {
    match input {
        AccelerationInput::SpecificForce => pb::AccelerationInput::SpecificForce,
        AccelerationInput::WorldLinear => pb::AccelerationInput::WorldLinear,
    }
}

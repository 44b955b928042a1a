//! The service's only contact points with the synchronous core: building a `Session` from
//! start parameters, inferring a scenario, sizing LSTM state, describing the model, and naming
//! frame errors.

use std::path::Path;

use crate::body::{BodyModel, JOINT_NAMES, NUM_JOINTS, SMPL_PARENTS};
use crate::features::Scenario;
use crate::frame::{self, Frame, FrameError, InputSettings};
use crate::model::Model;
use crate::service::error::ServiceError;
use crate::service::wire::{parse_scenario, BodyInfo, ModelInfo, StartParams};
use crate::session::{OutputSelection, Session, SessionConfig, SessionError};

/// Length of one session's h (and c) state vector.
pub fn state_len(model: &Model) -> usize {
    model.state_len()
}

fn input_settings(params: &StartParams) -> InputSettings {
    InputSettings {
        convention: params.input_convention,
        acceleration: params.acceleration_input,
        ..InputSettings::default()
    }
}

/// The scenario of a session that did not name one: the richest its first frame supports.
/// A frame that fails validation names no scenario (and is rejected like any invalid frame).
pub fn infer_scenario(params: &StartParams, first: &Frame) -> Result<Scenario, ServiceError> {
    frame::validate(first, &input_settings(params), None)
        .map(|valid| Scenario::from_devices(&valid))
        .map_err(invalid_frame)
}

pub fn new_session(params: &StartParams, scenario: Scenario, state_len: usize) -> Session {
    let output = &params.output;
    let config = SessionConfig {
        scenario,
        input: input_settings(params),
        output: OutputSelection {
            convention: output.convention.unwrap_or(params.input_convention),
            pose6d: output.pose6d,
            global: output.global_rotations,
            joints: output.joint_positions,
            betas: output.betas,
        },
    };
    Session::new(config, state_len)
}

fn frame_field(error: &FrameError) -> String {
    match error {
        FrameError::InvalidTime { .. } | FrameError::NonIncreasingTime { .. } => "time_s".into(),
        FrameError::HeadNotTracked => "head".into(),
        FrameError::NotFinite { field, .. }
        | FrameError::QuaternionTooSmall { field, .. }
        | FrameError::QuaternionTooLarge { field, .. }
        | FrameError::PositionOutOfRange { field, .. }
        | FrameError::AccelerationOutOfRange { field, .. } => field.clone(),
    }
}

fn invalid_frame(error: FrameError) -> ServiceError {
    ServiceError::InvalidFrame {
        field: Some(frame_field(&error)),
        message: error.to_string(),
    }
}

pub fn frame_error(error: SessionError) -> ServiceError {
    match error {
        SessionError::Frame(frame) => invalid_frame(frame),
    }
}
pub fn model_info(model: &Model, body: &BodyModel, body_file: &Path) -> ModelInfo {
    let manifest = model.manifest();
    // The manifest's own serde names ("random-init", ...) are what clients see.
    let provenance = serde_json::to_value(manifest.provenance.source)
        .ok()
        .and_then(|v| v.as_str().map(str::to_owned))
        .unwrap_or_default();
    ModelInfo {
        architecture: manifest.architecture.clone(),
        feature_layout: manifest.feature_layout.clone(),
        frame_rate_hz: manifest.frame_rate_hz,
        hidden_size: model.hidden_size() as u32,
        scenarios: manifest
            .scenarios
            .iter()
            .filter_map(|name| parse_scenario(name))
            .collect(),
        provenance,
        onnx_sha256: manifest.onnx_sha256.clone(),
        body: BodyInfo {
            file: body_file
                .file_name()
                .map(|name| name.to_string_lossy().into_owned())
                .unwrap_or_default(),
            provenance: body.provenance().unwrap_or_default().to_owned(),
            joint_count: NUM_JOINTS as u32,
            joint_names: JOINT_NAMES.iter().map(|n| n.to_string()).collect(),
            parents: SMPL_PARENTS.iter().map(|&p| p as i32).collect(),
        },
    }
}

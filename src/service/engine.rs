//! The service's only contact points with the synchronous core: building a `Session` from
//! start parameters, sizing LSTM state, describing the model, and naming session errors.

use std::path::Path;

use crate::body::{BodyModel, JOINT_NAMES, NUM_JOINTS, SMPL_PARENTS};
use crate::frame::{FrameError, InputSettings};
use crate::model::Model;
use crate::service::error::ServiceError;
use crate::service::wire::{parse_scenario, BodyInfo, ModelInfo, StartParams};
use crate::session::{OutputSelection, ScenarioChoice, Session, SessionConfig, SessionError};

/// Length of one session's h (and c) state vector.
pub fn state_len(model: &Model) -> usize {
    model.state_len()
}

/// The core session configuration for validated start parameters; the scenario, when not named,
/// is inferred by the session from its first accepted frame.
pub fn session_config(params: &StartParams, max_pending_ticks: usize) -> SessionConfig {
    let output = &params.output;
    SessionConfig {
        scenario: params
            .scenario
            .map_or(ScenarioChoice::Infer, ScenarioChoice::Fixed),
        input: InputSettings {
            convention: params.input_convention,
            acceleration: params.acceleration_input,
            ..InputSettings::default()
        },
        output: OutputSelection {
            local_quats: true,
            pose6d: output.pose6d,
            global_quats: output.global_rotations,
            joints: output.joint_positions,
            betas: output.betas,
            convention: output.convention,
        },
        fixed_betas: params.fixed_betas.as_deref().map(|betas| {
            betas
                .try_into()
                .expect("StartParams validated fixed_betas to BETAS_LEN values")
        }),
        max_pending_ticks,
        ..SessionConfig::default()
    }
}

pub fn new_session(params: &StartParams, state_len: usize, max_pending_ticks: usize) -> Session {
    Session::new(session_config(params, max_pending_ticks), state_len)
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

/// A frame or calibration the session refused (it is left unchanged) as the error its client
/// receives.
pub fn session_error(error: SessionError) -> ServiceError {
    match error {
        SessionError::Frame(frame) => invalid_frame(frame),
        SessionError::MissingImu { field, .. } => ServiceError::InvalidFrame {
            field: Some(field.to_owned()),
            message: error.to_string(),
        },
        SessionError::Backlog { .. } => ServiceError::Backlogged(error.to_string()),
        SessionError::Calibration(_) => ServiceError::InvalidMessage {
            field: Some("calibrate".to_owned()),
            message: error.to_string(),
        },
        SessionError::OutputShape { .. }
        | SessionError::Pose(_)
        | SessionError::StateShape { .. } => ServiceError::Internal(error.to_string()),
    }
}

/// `body_label`: the body model's file path (or in-memory label); clients see its file name.
pub fn model_info(model: &Model, body: &BodyModel, body_label: &str) -> ModelInfo {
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
            file: Path::new(body_label)
                .file_name()
                .map(|name| name.to_string_lossy().into_owned())
                .unwrap_or_default(),
            provenance: body.provenance().unwrap_or_default().to_owned(),
            joint_count: NUM_JOINTS as u32,
            joint_names: JOINT_NAMES.iter().map(|n| n.to_string()).collect(),
            parents: SMPL_PARENTS.iter().map(|&p| p as i32).collect(),
        },
        runtime: model.runtime().name().to_owned(),
    }
}

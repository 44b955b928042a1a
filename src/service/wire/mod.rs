//! Wire formats <-> core types: the protobuf messages (gRPC and binary WebSocket frames) and
//! their JSON mirror (text WebSocket frames), both decoded into one `Inbound` and encoded from one
//! `Outbound`, so the session layer never sees a wire format.

mod json;
mod protobuf;

pub use json::*;
pub use protobuf::*;

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::calibration::Calibration;
use crate::convention::{AccelerationInput, Convention};
use crate::features::Scenario;
use crate::frame::Frame;
use crate::service::error::ServiceError;
use crate::session::PoseOut;

/// Number of shape coefficients the model uses (and `fixed_betas` must have).
pub const BETAS_LEN: usize = 16;

/// Session parameters from `SessionStart`, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct StartParams {
    /// None: inferred from the first frame.
    pub scenario: Option<Scenario>,
    pub input_convention: Convention,
    pub acceleration_input: AccelerationInput,
    pub expected_input_rate_hz: f64,
    pub output: OutputSpec,
    pub fixed_betas: Option<Vec<f32>>,
    pub client_session_id: String,
}

/// What each pose carries; local quaternions and the root position always.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct OutputSpec {
    /// None: the input convention.
    pub convention: Option<Convention>,
    pub pose6d: bool,
    pub global_rotations: bool,
    pub joint_positions: bool,
    pub betas: bool,
}

/// A decoded client message.
#[derive(Debug, Clone)]
pub enum Inbound {
    Start(StartParams),
    Frame(Box<Frame>),
    Calibrate(Calibration),
    End,
}

/// Everything the session layer sends a client, in order.
#[derive(Debug, Clone)]
pub enum Outbound {
    Accepted(Accepted),
    Pose(Box<PoseMessage>),
    /// A rejected message; the session continues.
    Error(ServiceError),
    Notice(NoticeKind, String),
    /// The last message: the session is over.
    Close(Closing),
}

#[derive(Debug, Clone)]
pub struct Accepted {
    pub session_id: String,
    pub client_session_id: String,
    pub scenario: Option<Scenario>,
    pub model: Arc<ModelInfo>,
}

#[derive(Debug, Clone)]
pub struct PoseMessage {
    pub pose: PoseOut,
    /// The session's selection: which optional parts the encoders include.
    pub parts: OutputSpec,
    pub timings: Timings,
}

/// Server-side timings of one tick, in microseconds (see the proto for their meaning).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Timings {
    pub queue_us: u64,
    pub inference_us: u64,
    pub total_us: u64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum NoticeKind {
    Draining,
    IdleTimeout,
    Calibrated,
}

/// How a session ends.
#[derive(Debug, Clone)]
pub enum Closing {
    /// Finished normally (client `End`, idle time-out); the text says why.
    Normal(String),
    /// The server is shutting down.
    Draining,
    /// Closed by an error.
    Error(ServiceError),
}

/// The loaded model as clients see it (`SessionAccepted.model`, `GetModelInfo`, `/v1/model`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelInfo {
    pub architecture: String,
    pub feature_layout: String,
    pub frame_rate_hz: f64,
    pub hidden_size: u32,
    #[serde(with = "scenario_names")]
    pub scenarios: Vec<Scenario>,
    pub provenance: String,
    pub onnx_sha256: String,
    pub body: BodyInfo,
    /// "native" or "tract".
    pub runtime: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BodyInfo {
    pub file: String,
    pub provenance: String,
    pub joint_count: u32,
    pub joint_names: Vec<String>,
    pub parents: Vec<i32>,
}

// ---------------------------------------------------------------------------------------------
// Names shared by the JSON mirror, the CLI and error messages.

pub fn scenario_name(scenario: Scenario) -> &'static str {
    match scenario {
        Scenario::Hmd => "hmd",
        Scenario::Hmd2Imu => "hmd-2imu",
        Scenario::Hmd3Imu => "hmd-3imu",
    }
}

pub fn parse_scenario(name: &str) -> Option<Scenario> {
    match name {
        "hmd" => Some(Scenario::Hmd),
        "hmd-2imu" => Some(Scenario::Hmd2Imu),
        "hmd-3imu" => Some(Scenario::Hmd3Imu),
        _ => None,
    }
}

/// The names are the core types' serde names, so recordings, CLI flags and the wire agree.
pub fn convention_name(convention: Convention) -> &'static str {
    match convention {
        Convention::OpenXr => "openxr",
        Convention::Unity => "unity",
        Convention::ZUp => "zup",
    }
}

pub fn parse_convention(name: &str) -> Option<Convention> {
    match name {
        "openxr" => Some(Convention::OpenXr),
        "unity" => Some(Convention::Unity),
        "zup" => Some(Convention::ZUp),
        _ => None,
    }
}

pub fn acceleration_name(input: AccelerationInput) -> &'static str {
    match input {
        AccelerationInput::SpecificForce => "specific-force",
        AccelerationInput::WorldLinear => "world-linear",
    }
}

pub fn parse_acceleration(name: &str) -> Option<AccelerationInput> {
    match name {
        "specific-force" => Some(AccelerationInput::SpecificForce),
        "world-linear" => Some(AccelerationInput::WorldLinear),
        _ => None,
    }
}

mod scenario_names {
    use super::*;
    pub fn serialize<S: serde::Serializer>(v: &[Scenario], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(v.iter().map(|x| scenario_name(*x)))
    }
    pub fn deserialize<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<Scenario>, D::Error> {
        let names = Vec::<String>::deserialize(d)?;
        names
            .iter()
            .map(|n| {
                parse_scenario(n)
                    .ok_or_else(|| serde::de::Error::custom(format!("unknown scenario {n:?}")))
            })
            .collect()
    }
}

/// A `SessionStart` decoded from either wire format, before validation.
pub(crate) struct RawStart {
    pub scenario: Option<Scenario>,
    pub input_convention: Convention,
    pub acceleration_input: AccelerationInput,
    pub expected_input_rate_hz: f64,
    pub output: OutputSpec,
    pub fixed_betas: Vec<f32>,
    pub client_session_id: String,
}

pub(crate) fn validate_start(raw: RawStart) -> Result<StartParams, ServiceError> {
    let RawStart {
        scenario,
        input_convention,
        acceleration_input,
        expected_input_rate_hz,
        output,
        fixed_betas,
        client_session_id,
    } = raw;
    if !expected_input_rate_hz.is_finite() || expected_input_rate_hz < 0.0 {
        return Err(ServiceError::invalid_start(
            "start.expected_input_rate_hz",
            format!("must be a finite rate >= 0 Hz, got {expected_input_rate_hz}"),
        ));
    }
    let fixed_betas = match fixed_betas.len() {
        0 => None,
        BETAS_LEN if fixed_betas.iter().all(|b| b.is_finite()) => Some(fixed_betas),
        BETAS_LEN => {
            return Err(ServiceError::invalid_start(
                "start.fixed_betas",
                "values must be finite",
            ))
        }
        n => {
            return Err(ServiceError::invalid_start(
                "start.fixed_betas",
                format!("needs {BETAS_LEN} values or none, got {n}"),
            ))
        }
    };
    Ok(StartParams {
        scenario,
        input_convention,
        acceleration_input,
        expected_input_rate_hz,
        output,
        fixed_betas,
        client_session_id,
    })
}

/// The offsets a calibration set, as the `calibrated` notice states them.
pub fn describe_offsets(offsets: &crate::frame::MountOffsets) -> String {
    let parts: Vec<String> = crate::calibration::IMU_DEVICES
        .iter()
        .map(|&d| {
            let q = offsets.get(d);
            format!(
                "{} [{:.4}, {:.4}, {:.4}, {:.4}]",
                d.field_name(),
                q.x,
                q.y,
                q.z,
                q.w
            )
        })
        .collect();
    format!("mount offsets (x, y, z, w): {}", parts.join(", "))
}

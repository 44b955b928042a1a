//! The wire protocol, shared by the server and the client: the protobuf messages (gRPC and
//! binary WebSocket frames) and their JSON mirror (text WebSocket frames), decoded into one
//! `Inbound` and encoded from one `Outbound`, the error codes and close codes, and the model
//! description clients see, what both ends of TLS agree on, and the signed session snapshots
//! that resume tokens carry. Neither the session core nor the front ends see a wire format.

mod encoding;
pub mod error;
mod json;
pub mod lenient;
pub mod proto;
mod protobuf;
pub mod recording;
pub mod snapshot;
pub mod tls;

pub use encoding::{Encoded, Encoding, Payload};
pub use error::{close_code, close_reason, error_code_name, ServiceError};
pub use json::*;
pub use protobuf::*;

use std::path::Path;
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::body::{BodyModel, JOINT_NAMES, MAX_ABS_BETA, NUM_BETAS, NUM_JOINTS, SMPL_PARENTS};
use crate::calibration::Calibration;
use crate::convention::{AccelerationInput, Convention};
use crate::device_profile::{ControllerPose, DeviceOffsets, DeviceProfile, DeviceSetup};
use crate::features::Scenario;
use crate::frame::{Frame, InputSettings};
use crate::model::Model;
use crate::rig::Rig;
use crate::session::{OutputSelection, PoseOut, ScenarioChoice, SessionConfig};
use crate::smoothing::Smoothing;

/// Longest `client_session_id`; it is logged, so it is also limited to a safe alphabet.
pub const MAX_CLIENT_SESSION_ID_BYTES: usize = 64;

/// `start.output.smoothing`'s knobs, or `invalid_start` naming what is wrong.
fn smoothing(min_cutoff: f64, beta: f64) -> Result<Smoothing, ServiceError> {
    Smoothing::new(min_cutoff, beta)
        .map_err(|message| ServiceError::invalid_start("start.output.smoothing", message))
}

/// Longest VMC target name (`start.output.vmc_target`, `--vmc-target NAME=...`).
pub const MAX_VMC_TARGET_NAME_BYTES: usize = 32;

/// Whether `name` can name a VMC target: 1 to 32 of A-Z a-z 0-9 _ -. No dots or colons, so
/// that no address or host name ever passes for one.
pub fn is_vmc_target_name(name: &str) -> bool {
    (1..=MAX_VMC_TARGET_NAME_BYTES).contains(&name.len())
        && name
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
}

fn client_session_id_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || matches!(b, b'.' | b'_' | b':' | b'@' | b'-')
}

/// Highest `expected_input_rate_hz` a session may declare (above any tracking runtime's).
pub const MAX_INPUT_RATE_HZ: f64 = 1000.0;

/// Largest client message a server decodes, on either transport. A relay tick for 256 users is
/// ~64 KB; tonic's 4 MB default would let one message of tiny empty entries decode to ~1 GB.
pub const MAX_CLIENT_MESSAGE_BYTES: usize = 256 * 1024;

/// Session parameters from `SessionStart`, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct StartParams {
    /// None: inferred from the first frame.
    pub scenario: Option<Scenario>,
    pub input_convention: Convention,
    pub acceleration_input: AccelerationInput,
    pub expected_input_rate_hz: f64,
    pub output: OutputSelection,
    pub fixed_betas: Option<[f32; NUM_BETAS]>,
    pub client_session_id: String,
    pub devices: DeviceSetup,
    pub track_imu_headings: bool,
    /// Continue the session this token was taken from (`snapshot`) instead of starting one;
    /// the fields above are then the snapshot's.
    pub resume_token: Option<String>,
    /// Continue the session whose latest snapshot the shared store holds under this id
    /// (`Accepted::resume_id`); the front end fetches its token.
    pub resume_id: Option<String>,
    /// Whether the user agrees to the session being recorded (`--record-dir`): Some(false)
    /// opts out; with `--record-consent-required` only Some(true) is recorded.
    pub record: Option<bool>,
    /// Also send the poses as VMC over OSC to this operator-configured target
    /// (`--vmc-target NAME=HOST:PORT`): a name, never an address.
    pub vmc_target: Option<String>,
}

impl StartParams {
    /// The core session configuration; the scenario, when not named, is inferred by the
    /// session from its first accepted frame.
    pub fn session_config(&self, max_pending_ticks: usize) -> SessionConfig {
        SessionConfig {
            scenario: self
                .scenario
                .map_or(ScenarioChoice::Infer, ScenarioChoice::Fixed),
            input: InputSettings {
                convention: self.input_convention,
                acceleration: self.acceleration_input,
                ..InputSettings::default()
            },
            devices: self.devices,
            output: OutputSelection {
                vmc: self.vmc_target.is_some(),
                ..self.output
            },
            fixed_betas: self.fixed_betas,
            max_pending_ticks,
            track_imu_headings: self.track_imu_headings,
            ..SessionConfig::default()
        }
    }
}

/// A decoded client message.
// `Start` comes once per session and is moved, not stored; boxing it would touch every caller
// for nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Inbound {
    Start(StartParams),
    Frame(Box<Frame>),
    Calibrate(Calibration),
    End,
    /// Asks for a `checkpoint` notice with a resume token.
    Checkpoint,
}

/// Everything the session layer sends a client, in order.
#[derive(Debug, Clone)]
pub enum Outbound {
    Accepted(Accepted),
    Pose(Box<PoseMessage>),
    /// A rejected message; the session continues.
    Error(ServiceError),
    Notice(NoticeKind, String),
    /// A `migrate` or `checkpoint` notice: a notice with the session's resume token.
    Resume(Box<ResumePoint>),
    /// The last message: the session is over.
    Close(Closing),
}

#[derive(Debug, Clone)]
pub struct Accepted {
    pub session_id: String,
    pub client_session_id: String,
    pub scenario: Option<Scenario>,
    pub model: Arc<ModelInfo>,
    pub resumed: bool,
    /// The first tick this session sends.
    pub tick_index: u64,
    /// The session's key in the shared snapshot store; None without one.
    pub resume_id: Option<String>,
    /// Resumed: the newest frame time the session had accepted.
    pub input_time_s: Option<f64>,
}

/// A resume token as a notice hands it out.
#[derive(Debug, Clone)]
pub struct ResumePoint {
    /// `Migrate` or `Checkpoint`.
    pub kind: NoticeKind,
    pub message: String,
    pub token: snapshot::ResumeToken,
}

#[derive(Debug, Clone)]
pub struct PoseMessage {
    pub pose: PoseOut,
    /// The session's selection: which optional parts the encoders include.
    pub parts: OutputSelection,
    pub timings: Timings,
}

/// Server-side timings of one tick, in microseconds (see the proto for their meaning).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Timings {
    pub queue_us: u64,
    /// Of `queue_us`, the time a model worker was free: waiting for batch partners.
    #[serde(default)]
    pub batch_wait_us: u64,
    pub inference_us: u64,
    pub total_us: u64,
}

crate::named_enum! {
    /// What a `notice` tells the client (the session goes on, or is about to end).
    pub enum NoticeKind: "notice kind" {
        Draining = "draining",
        IdleTimeout = "idle-timeout",
        Calibrated = "calibrated",
        /// The scenario was inferred from the session's first frame; the message is its name.
        Scenario = "scenario",
        /// The server is draining: resume the session elsewhere with the notice's token.
        Migrate = "migrate",
        /// The answer to `checkpoint`: a token that resumes the session as it stood.
        Checkpoint = "checkpoint",
    }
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
    pub scenarios: Vec<Scenario>,
    pub provenance: String,
    /// sha256 of model.onnx; empty for a directory without one (`hmdposer import-official`).
    pub onnx_sha256: String,
    /// sha256 of weights.npz; empty, and absent in JSON, for a directory without one.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub weights_sha256: String,
    pub body: BodyInfo,
    /// A `Runtime` name; a string, so that a client can read a newer server's.
    pub runtime: String,
    /// `DeviceProfile` names, likewise strings.
    pub device_profiles: Vec<String>,
    /// How clients authenticate: "none", or "+"-joined in this order "api-key", "jwt", "mtls".
    pub auth: String,
    /// A native `Kernel` name (what runs on this CPU); empty, and absent in JSON, for tract.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub kernel: String,
    /// The avatar rigs besides SMPL that `start.output.rig` accepts.
    #[serde(default)]
    pub rigs: Vec<RigInfo>,
}

/// One avatar rig as clients see it: its name, its world's convention, its bones in
/// `rig_quats` order (bone i for SMPL joint i). Strings, so a client reads a newer server's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RigInfo {
    pub name: String,
    pub convention: String,
    pub bones: Vec<String>,
}

impl RigInfo {
    /// Every rig with bones, from `rig::Rig`'s tables.
    pub fn all() -> Vec<RigInfo> {
        Rig::ALL
            .iter()
            .filter_map(|&rig| {
                Some(RigInfo {
                    name: rig.name().to_owned(),
                    convention: rig.convention()?.name().to_owned(),
                    bones: rig.bones()?.iter().map(|b| b.to_string()).collect(),
                })
            })
            .collect()
    }
}

impl ModelInfo {
    /// `body_label`: the body model's file path (or in-memory label); clients see its file
    /// name.
    pub fn new(model: &Model, body: &BodyModel, body_label: &str) -> ModelInfo {
        let manifest = model.manifest();
        ModelInfo {
            architecture: manifest.architecture.clone(),
            feature_layout: manifest.feature_layout.clone(),
            frame_rate_hz: manifest.frame_rate_hz,
            hidden_size: model.hidden_size() as u32,
            scenarios: manifest
                .scenarios
                .iter()
                .filter_map(|name| Scenario::from_name(name))
                .collect(),
            provenance: manifest.provenance.source.name().to_owned(),
            onnx_sha256: manifest.onnx_sha256.clone().unwrap_or_default(),
            weights_sha256: manifest
                .weights
                .as_ref()
                .map(|w| w.sha256.clone())
                .unwrap_or_default(),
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
            device_profiles: DeviceProfile::ALL
                .iter()
                .map(|p| p.name().to_owned())
                .collect(),
            auth: "none".to_owned(),
            kernel: model
                .native_kernel()
                .map_or(String::new(), |k| k.name().to_owned()),
            rigs: RigInfo::all(),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BodyInfo {
    pub file: String,
    pub provenance: String,
    pub joint_count: u32,
    pub joint_names: Vec<String>,
    pub parents: Vec<i32>,
}

/// The device fields of a `SessionStart` as either wire format has them.
struct DeviceFields<'a> {
    profile: &'a str,
    controller_pose: &'a str,
    offsets: Option<DeviceOffsets>,
}

/// Completes a `SessionStart` decoded from either wire format (`params.fixed_betas` and
/// `params.devices` still unset; `fixed_betas` and `devices` as sent): the checks both formats
/// share.
fn validate_start(
    mut params: StartParams,
    fixed_betas: Vec<f32>,
    devices: DeviceFields<'_>,
) -> Result<StartParams, ServiceError> {
    let or_default = |name: &str| (!name.is_empty()).then(|| name.to_owned());
    let profile: Option<DeviceProfile> = json::named(
        or_default(devices.profile).as_deref(),
        "start.device_profile",
    )?;
    let controller_pose: Option<ControllerPose> = json::named(
        or_default(devices.controller_pose).as_deref(),
        "start.controller_pose",
    )?;
    params.devices = DeviceSetup::new(
        profile.unwrap_or_default(),
        controller_pose.unwrap_or_default(),
        devices.offsets,
    )
    .map_err(|e| {
        let field = match e {
            crate::device_profile::DeviceProfileError::NoAimOffset { .. } => {
                "start.controller_pose"
            }
            _ => "start.device_offsets",
        };
        ServiceError::invalid_start(field, e.to_string())
    })?;
    if let Some(world) = params.output.rig.convention() {
        match params.output.convention {
            None => params.output.convention = Some(world),
            Some(asked) if asked == world => {}
            Some(asked) => {
                return Err(ServiceError::invalid_start(
                    "start.output.convention",
                    format!(
                        "rig {} is posed in the {world} world; leave output.convention unset \
                         or set it to {world}, not {asked}",
                        params.output.rig
                    ),
                ))
            }
        }
    }
    if let Some(name) = params
        .vmc_target
        .as_deref()
        .filter(|n| !is_vmc_target_name(n))
    {
        return Err(ServiceError::invalid_start(
            "start.output.vmc_target",
            format!(
                "a VMC target is the name of one the server's operator configured \
                 (--vmc-target NAME=HOST:PORT; 1 to {MAX_VMC_TARGET_NAME_BYTES} of A-Z a-z 0-9 _ -), \
                 never an address; got {:?}",
                name.chars().take(MAX_VMC_TARGET_NAME_BYTES + 8).collect::<String>()
            ),
        ));
    }
    if let Some(id) = &params.resume_id {
        if !snapshot::is_resume_id(id) {
            return Err(ServiceError::invalid_start(
                "start.resume_id",
                format!(
                    "a resume_id is {} hexadecimal digits, got {} bytes",
                    snapshot::RESUME_ID_HEX,
                    id.len()
                ),
            ));
        }
    }
    let id = &params.client_session_id;
    if id.len() > MAX_CLIENT_SESSION_ID_BYTES || !id.bytes().all(client_session_id_byte) {
        return Err(ServiceError::invalid_start(
            "start.client_session_id",
            format!(
                "at most {MAX_CLIENT_SESSION_ID_BYTES} of A-Z a-z 0-9 . _ : @ - (it goes into \
                 log lines), got {} bytes",
                id.len()
            ),
        ));
    }
    let rate = params.expected_input_rate_hz;
    if !(0.0..=MAX_INPUT_RATE_HZ).contains(&rate) {
        return Err(ServiceError::invalid_start(
            "start.expected_input_rate_hz",
            format!("must be a finite rate from 0 to {MAX_INPUT_RATE_HZ} Hz, got {rate}"),
        ));
    }
    params.fixed_betas = match <[f32; NUM_BETAS]>::try_from(fixed_betas.as_slice()) {
        _ if fixed_betas.is_empty() => None,
        Ok(betas) => match betas
            .iter()
            .position(|b| !(b.is_finite() && b.abs() <= MAX_ABS_BETA))
        {
            None => Some(betas),
            Some(index) => {
                return Err(ServiceError::invalid_start(
                    "start.fixed_betas",
                    format!(
                        "value {index} is {}; each must be finite and within +-{MAX_ABS_BETA}",
                        betas[index]
                    ),
                ))
            }
        },
        Err(_) => {
            return Err(ServiceError::invalid_start(
                "start.fixed_betas",
                format!(
                    "needs {NUM_BETAS} values or none, got {}",
                    fixed_betas.len()
                ),
            ))
        }
    };
    Ok(params)
}

/// What a calibration set, as the `calibrated` notice states it.
pub fn describe_calibration(calibrated: &crate::session::Calibrated) -> String {
    let offsets = &calibrated.mounts;
    let parts: Vec<String> = crate::calibration::IMU_DEVICES
        .iter()
        .map(|&d| {
            let q = offsets.get(d);
            let heading = 2.0 * offsets.heading(d).z.atan2(offsets.heading(d).w);
            format!(
                "{} [{:.4}, {:.4}, {:.4}, {:.4}] heading {:.1} deg",
                d.name(),
                q.x,
                q.y,
                q.z,
                q.w,
                heading.to_degrees()
            )
        })
        .collect();
    let mut text = format!("mount offsets (x, y, z, w): {}", parts.join(", "));
    if let Some(size) = &calibrated.size {
        text += &format!(
            "; stature {:.3} m, head joint {:.3} m above the floor",
            size.stature_m, size.head_joint_height_m
        );
        if let Some(span) = size.wrist_span_m {
            text += &format!(", wrist span {span:.3} m");
        }
    }
    if let Some(betas) = &calibrated.betas {
        let shown: Vec<String> = betas.iter().map(|b| format!("{b:.3}")).collect();
        text += &format!("; fixed_betas [{}]", shown.join(", "));
    }
    text
}

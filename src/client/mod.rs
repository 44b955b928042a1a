//! `hmdposer client`: streams a JSONL recording (one `Frame` per line) or a built-in demo
//! motion to a server in real time over gRPC or WebSocket, and prints or saves the poses.

pub mod demo;
pub mod open;
pub mod relay;
pub mod resume;
pub mod transport;

use std::io::Write;
use std::path::PathBuf;
use std::time::Duration;

use tokio::time::Instant;

use crate::convention::{AccelerationInput, Convention};
use crate::device_profile::{ControllerPose, DeviceProfile, DeviceSetup};
use crate::features::Scenario;
use crate::frame::Frame;
use crate::protocol::{self, Encoding, Inbound, JsonServerMessage, StartParams};
use crate::rig::Rig;
use crate::session::{OutputPart, OutputSelection};
use transport::Received;

/// `hmdposer client`: stream frames to a server and receive poses.
#[derive(Debug, Clone, clap::Args)]
pub struct ClientArgs {
    /// Server: grpc://host:port or ws://host:port/v1/track; grpcs:// and wss:// for TLS.
    #[arg(long)]
    pub url: String,

    /// WebSocket only: send JSON text frames (the default).
    #[arg(long, conflicts_with = "binary")]
    pub json: bool,

    /// WebSocket only: send protobuf binary frames.
    #[arg(long)]
    pub binary: bool,

    /// JSONL recording to stream, one frame per line.
    #[arg(long, required_unless_present = "demo", conflicts_with = "demo")]
    pub frames: Option<PathBuf>,

    /// Stream this many seconds of a built-in motion (head and hands moving smoothly) instead
    /// of a recording.
    #[arg(long)]
    pub demo: Option<f64>,

    /// Frame rate of the demo motion, in Hz (recordings are paced by their time_s).
    #[arg(long, default_value_t = 90.0)]
    pub rate_hz: f64,

    /// Send frames as fast as possible instead of in real time.
    #[arg(long)]
    pub no_pace: bool,

    /// Write the poses to this JSONL file instead of standard output.
    #[arg(long)]
    pub out: Option<PathBuf>,

    /// Scenario. Default: inferred from the first frame.
    #[arg(long, value_enum)]
    pub scenario: Option<Scenario>,

    /// Convention of the frames.
    #[arg(long, value_enum, default_value_t = Convention::OpenXr)]
    pub input_convention: Convention,

    /// What the frames' IMU accelerations hold: specific-force (raw accelerometer output) or
    /// world-linear (gravity removed, world frame).
    #[arg(long, value_enum, default_value_t = AccelerationInput::SpecificForce)]
    pub acceleration_input: AccelerationInput,

    /// Convention of the poses. Default: the input convention.
    #[arg(long, value_enum)]
    pub output_convention: Option<Convention>,

    /// Optional pose parts to request, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "joints")]
    pub include: Vec<OutputPart>,

    /// Also request an avatar rig's bone rotations (`rig_quats`); a rig fixes the output
    /// convention to its world (vrm: openxr, unity-humanoid: unity).
    #[arg(long, value_enum, default_value = "smpl")]
    pub rig: Rig,

    /// Smooth the poses (One Euro filter), MIN_CUTOFF_HZ,BETA, e.g. 1,0.5.
    #[arg(long)]
    pub smoothing: Option<crate::smoothing::Smoothing>,

    /// Have the server also send the poses as VMC to its target of this name (one of its
    /// `--vmc-target`s).
    #[arg(long)]
    pub vmc_target: Option<String>,

    /// What the head and hand poses are (docs/devices.md): the SMPL joints, or a headset's view
    /// and controller poses.
    #[arg(long, value_enum, default_value_t = DeviceProfile::Joints)]
    pub device_profile: DeviceProfile,

    /// Which controller pose the hands are.
    #[arg(long, value_enum, default_value_t = ControllerPose::Grip)]
    pub controller_pose: ControllerPose,

    #[command(flatten)]
    pub credentials: CredentialArgs,

    /// Further attempts to open the session when the server is full, shutting down or not
    /// reachable (behind a balancer the next attempt lands elsewhere), with back-off from 0.1 s.
    #[arg(long, default_value_t = 5)]
    pub retries: u32,
}

/// How a client proves itself to a server and which server certificates it trusts: shared by
/// `hmdposer client` and the load test.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct CredentialArgs {
    /// API key or JWT for a server that authenticates (sent as `authorization: Bearer`).
    #[arg(long, env = "HMDPOSER_API_KEY", hide_env_values = true)]
    pub api_key: Option<String>,

    /// grpcs:// and wss:// only: trust the CA certificates in this PEM file instead of the
    /// system's (a self-signed or private CA).
    #[arg(long, env = "HMDPOSER_CA_CERT")]
    pub ca_cert: Option<PathBuf>,

    /// PEM certificate chain to present to a server that requires client certificates.
    #[arg(long, env = "HMDPOSER_CLIENT_CERT", requires = "client_key")]
    pub client_cert: Option<PathBuf>,

    /// PEM private key of --client-cert.
    #[arg(long, env = "HMDPOSER_CLIENT_KEY", requires = "client_cert")]
    pub client_key: Option<PathBuf>,
}

impl CredentialArgs {
    /// `url` with these credentials.
    pub fn target(&self, url: &str) -> transport::Target {
        transport::Target {
            url: url.to_owned(),
            api_key: self.api_key.clone(),
            ca_cert: self.ca_cert.clone(),
            client_identity: self.client_cert.clone().zip(self.client_key.clone()),
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ClientError {
    #[error("--{flag}: {message}")]
    Arg { flag: &'static str, message: String },
    /// The recording could not be read (same format and reader as `hmdposer replay --frames`).
    #[error(transparent)]
    Recording(#[from] crate::replay::ReplayError),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(transparent)]
    Transport(#[from] transport::TransportError),
    #[error(transparent)]
    Open(#[from] open::OpenError),
}

fn arg_error(flag: &'static str, message: impl Into<String>) -> ClientError {
    ClientError::Arg {
        flag,
        message: message.into(),
    }
}

impl ClientArgs {
    fn start_params(&self) -> Result<StartParams, ClientError> {
        let mut output = OutputSelection {
            convention: self.output_convention,
            rig: self.rig,
            smoothing: self.smoothing,
            ..OutputSelection::default()
        };
        for &part in &self.include {
            output.include(part);
        }
        Ok(StartParams {
            scenario: self.scenario,
            input_convention: self.input_convention,
            acceleration_input: self.acceleration_input,
            expected_input_rate_hz: self.rate_hz,
            output,
            fixed_betas: None,
            client_session_id: String::new(),
            devices: DeviceSetup::new(self.device_profile, self.controller_pose, None)
                .map_err(|e| arg_error("device-profile", e.to_string()))?,
            track_imu_headings: false,
            resume_token: None,
            resume_id: None,
            record: None,
            vmc_target: self.vmc_target.clone(),
        })
    }

    fn frames(&self) -> Result<Vec<Frame>, ClientError> {
        match (&self.frames, self.demo) {
            (Some(path), _) => Ok(crate::replay::read_recording(path)?),
            (None, Some(seconds)) if seconds.is_finite() && seconds > 0.0 => {
                if !(self.rate_hz.is_finite() && self.rate_hz > 0.0) {
                    return Err(arg_error("rate-hz", "must be a positive rate"));
                }
                Ok(demo::demo_frames(seconds, self.rate_hz))
            }
            (None, _) => Err(arg_error(
                "demo",
                "give --frames FILE or --demo SECONDS > 0",
            )),
        }
    }
}

/// What a client run saw.
#[derive(Debug, Clone, Default)]
pub struct Summary {
    pub frames_sent: usize,
    pub poses: usize,
    pub errors: usize,
    pub mean_total_us: f64,
    pub closed: String,
}

/// Runs `hmdposer client`; poses go to `--out` or standard output, progress to standard error.
pub async fn run(args: ClientArgs) -> Result<Summary, ClientError> {
    let start = args.start_params()?;
    let frames = args.frames()?;
    let encoding = if args.binary {
        Encoding::Protobuf
    } else {
        Encoding::Json
    };
    let mut sink: Box<dyn Write + Send> = match &args.out {
        Some(path) => Box::new(std::io::BufWriter::new(
            std::fs::File::create(path).map_err(|source| ClientError::Io {
                path: path.clone(),
                source,
            })?,
        )),
        None => Box::new(std::io::stdout()),
    };
    let out_path = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("<stdout>"));
    let write_error = |source| ClientError::Io {
        path: out_path.clone(),
        source,
    };

    let report_retry = |error: &open::OpenError, wait: Duration| {
        eprintln!("{error}; trying again in {} ms", wait.as_millis());
    };
    // Follows the session to another replica when this one drains (`migrate`).
    let (mut connection, accepted) = resume::open(
        &args.credentials.target(&args.url),
        encoding,
        start,
        args.retries,
        report_retry,
    )
    .await?;
    eprintln!(
        "session {} accepted (model {} from {}, body {})",
        accepted.session_id,
        accepted.model.architecture,
        accepted.model.provenance,
        accepted.model.body.file
    );

    let frames_sent = frames.len();
    let sender = connection.send.clone();
    drop(connection.send);
    let pace = !args.no_pace;
    tokio::spawn(async move {
        let began = Instant::now();
        let first_time = frames.first().map_or(0.0, |f| f.time_s);
        for frame in frames {
            if pace {
                let due = Duration::from_secs_f64((frame.time_s - first_time).max(0.0));
                tokio::time::sleep_until(began + due).await;
            }
            if sender.send(Inbound::Frame(Box::new(frame))).await.is_err() {
                return;
            }
        }
        let _ = sender.send(Inbound::End).await;
    });

    let mut summary = Summary {
        frames_sent,
        ..Summary::default()
    };
    let mut total_us = 0u64;
    while let Some(received) = connection.receive.recv().await {
        match received {
            Received::Message(JsonServerMessage::Pose(pose)) => {
                summary.poses += 1;
                total_us += pose.timings.total_us;
                let line = serde_json::to_string(&pose).expect("poses serialise");
                writeln!(sink, "{line}").map_err(write_error)?;
            }
            Received::Message(JsonServerMessage::Error(e)) => {
                summary.errors += 1;
                eprintln!("server error {}: {}", e.code, e.message);
            }
            Received::Message(JsonServerMessage::Notice(n)) => {
                eprintln!("server notice {:?}: {}", n.kind, n.message)
            }
            Received::Message(JsonServerMessage::Accepted(a)) => {
                eprintln!(
                    "session resumed as {} at tick {}",
                    a.session_id, a.tick_index
                )
            }
            Received::Closed(how) => {
                summary.closed = how;
                break;
            }
        }
    }
    sink.flush().map_err(write_error)?;
    if summary.poses > 0 {
        summary.mean_total_us = total_us as f64 / summary.poses as f64;
    }
    eprintln!(
        "sent {} frames, received {} poses ({} errors), mean server latency {:.0} us; {}",
        summary.frames_sent, summary.poses, summary.errors, summary.mean_total_us, summary.closed
    );
    Ok(summary)
}

/// The JSON mirror of a pose, as the client writes it (re-exported for tests and tools).
pub use protocol::JsonPose;

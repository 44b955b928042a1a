//! Command-line arguments of `hmdposer-loadtest`, their bounds, and their translation into the
//! specs the load and benchmark modules run.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use hmdposer::client::transport;
use hmdposer::protocol::Encoding;

use crate::error::{arg_error, LoadtestError};
use crate::model_bench::ModelBenchSpec;
use crate::ramp::RampSpec;
use crate::run::{load_motion, LoadSpec, MetricsSource};
use crate::server::{check_loopback, Endpoint, InProcessServer, ServerKnobs};

/// Most sessions one run or ramp step opens.
pub const MAX_SESSIONS: usize = 1024;
/// Longest run or ramp step, in seconds.
pub const MAX_DURATION_S: f64 = 600.0;
/// Most steps one ramp takes.
pub const MAX_RAMP_STEPS: usize = 64;
/// Longest a whole ramp may stream, in seconds.
pub const MAX_RAMP_S: f64 = 3600.0;

/// Load test and model benchmark for the hmdposer streaming service.
#[derive(Debug, clap::Parser)]
#[command(name = "hmdposer-loadtest", version)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// N concurrent sessions streaming in real time; per-session and aggregate measurements.
    Run(RunArgs),
    /// Growing session counts until one misses the rate or latency criteria (the knee).
    Ramp(RampArgs),
    /// The network on the project's runtimes (native, native-bf16 where the CPU has AMX,
    /// native-int8 where it has AVX2, tract)
    /// and on onnxruntime over the same ONNX, side by side.
    Model(ModelArgs),
}

/// Where the sessions go.
#[derive(Debug, Clone, clap::Args)]
pub struct TargetArgs {
    /// A running server: grpc://host:port or ws://host:port/v1/track.
    #[arg(
        long,
        required_unless_present_any = ["serve", "serve_model"],
        conflicts_with_all = ["serve", "serve_model"]
    )]
    pub url: Option<String>,

    /// WebSocket only: send protobuf binary frames instead of JSON text.
    #[arg(long)]
    pub binary: bool,

    /// Allow a --url that is not a loopback address.
    #[arg(long)]
    pub allow_remote: bool,

    /// The --url server's credentials and trusted CAs.
    #[command(flatten)]
    pub credentials: hmdposer::client::CredentialArgs,

    /// The --url server's HTTP address (host:port, e.g. 127.0.0.1:8080), to report its CPU
    /// split from /metrics: model calls against the rest of the process. An in-process server's
    /// is used without asking.
    #[arg(long, conflicts_with_all = ["serve", "serve_model"])]
    pub metrics_addr: Option<std::net::SocketAddr>,

    /// Start the server in this process (127.0.0.1, port 0) on the model embedded in the
    /// binary, like `hmdposer serve` with no flags.
    #[arg(long)]
    pub serve: bool,

    /// Start the server in this process with this model directory instead.
    #[arg(long)]
    pub serve_model: Option<PathBuf>,

    /// Body model of the in-process server. Default: the one the model ships.
    #[arg(long)]
    pub serve_body: Option<PathBuf>,

    /// Front end of the in-process server the sessions use.
    #[arg(long, value_enum, default_value_t = Endpoint::Grpc)]
    pub transport: Endpoint,

    /// In-process server: model worker threads. Default: the server's (CPU cores).
    #[arg(long)]
    pub workers: Option<usize>,

    /// In-process server: most sessions per model call. Default: the server's.
    #[arg(long)]
    pub max_batch: Option<usize>,

    /// In-process server: longest a ready tick waits for its batch, ms. Default: the server's.
    #[arg(long)]
    pub max_wait_ms: Option<f64>,

    /// In-process server: a tick's longest wait for partners plus its model call, ms (0: the
    /// fixed --max-wait-ms). Default: the server's.
    #[arg(long)]
    pub latency_budget_ms: Option<f64>,

    /// In-process server: most sessions at once. Default: the server's.
    #[arg(long)]
    pub max_sessions: Option<usize>,
}

/// What each session streams.
#[derive(Debug, Clone, clap::Args)]
pub struct StreamArgs {
    /// Device frame rate, Hz (headsets run 72, 90 or 120; 60 is the model's own rate).
    #[arg(long, default_value_t = 90.0)]
    pub rate_hz: f64,

    /// JSONL recording to loop (sent one frame per device period, re-timed and numbered).
    /// Default: the built-in demo motion.
    #[arg(long)]
    pub frames: Option<PathBuf>,

    /// A pose arriving later than this after its frame was sent counts as late, ms.
    #[arg(long, default_value_t = 33.0)]
    pub budget_ms: f64,

    /// gRPC only: carry this many sessions on each `TrackMany` relay stream, as a backend
    /// forwarding many users does (their frames leave together, one message per device tick).
    /// 1: a `Track` stream per session.
    #[arg(long, default_value_t = 1)]
    pub sessions_per_stream: usize,

    /// Every session also asks for this avatar rig's bones (`start.output.rig`).
    #[arg(long, value_enum, default_value = "smpl")]
    pub rig: hmdposer::rig::Rig,

    /// Every session asks for smoothed poses, MIN_CUTOFF_HZ,BETA (`start.output.smoothing`).
    #[arg(long)]
    pub smoothing: Option<hmdposer::smoothing::Smoothing>,

    /// Every session also has its poses sent to this VMC target of the server's.
    #[arg(long)]
    pub vmc_target: Option<String>,
}

#[derive(Debug, Clone, clap::Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub target: TargetArgs,
    #[command(flatten)]
    pub stream: StreamArgs,

    /// Concurrent sessions.
    #[arg(long, default_value_t = 4)]
    pub sessions: usize,

    /// Seconds each session streams.
    #[arg(long, default_value_t = 10.0)]
    pub duration_s: f64,

    /// Write the full report (every session) as JSON here.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

#[derive(Debug, Clone, clap::Args)]
pub struct RampArgs {
    #[command(flatten)]
    pub target: TargetArgs,
    #[command(flatten)]
    pub stream: StreamArgs,

    /// Sessions of the first step.
    #[arg(long, default_value_t = 8)]
    pub start: usize,

    /// Sessions added per step (each step opens fresh sessions).
    #[arg(long, default_value_t = 8)]
    pub step: usize,

    /// Sessions of the last step tried.
    #[arg(long, default_value_t = 64)]
    pub max: usize,

    /// Seconds each step streams.
    #[arg(long, default_value_t = 5.0)]
    pub step_duration_s: f64,

    /// A step fails when any session's pose rate is below this, Hz.
    #[arg(long, default_value_t = 59.5)]
    pub min_rate_hz: f64,

    /// Write the plot (rate and latency against sessions) as SVG here.
    #[arg(long)]
    pub svg: Option<PathBuf>,

    /// Write the full report (every step, every session) as JSON here.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

#[derive(Debug, Clone, clap::Args)]
pub struct ModelArgs {
    /// Model directory (model.onnx + manifest.json).
    #[arg(long)]
    pub model: PathBuf,

    /// Batch sizes, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "1,8,32")]
    pub batch: Vec<usize>,

    /// Frames per call (several ticks of one session in one call).
    #[arg(long, default_value_t = 1)]
    pub frames_per_call: usize,

    /// onnxruntime intra-op threads (the project's runtimes run single-threaded, one worker per
    /// thread, as the server does).
    #[arg(long, default_value_t = 1)]
    pub threads: usize,

    /// Timed seconds per batch size and runtime.
    #[arg(long, default_value_t = 5.0)]
    pub seconds: f64,

    /// Python interpreter for the onnxruntime half.
    #[arg(long, default_value = "python3")]
    pub python: String,

    /// The onnxruntime benchmark script. Default: tools/model/bench_ort.py of this checkout.
    #[arg(long)]
    pub ort_script: Option<PathBuf>,

    /// Write both halves as JSON here.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

fn within(flag: &'static str, value: f64, min: f64, max: f64) -> Result<f64, LoadtestError> {
    if value.is_finite() && (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(arg_error(
            flag,
            format!("must be in {min}..={max}, got {value}"),
        ))
    }
}

fn count(flag: &'static str, value: usize, max: usize) -> Result<usize, LoadtestError> {
    if (1..=max).contains(&value) {
        Ok(value)
    } else {
        Err(arg_error(
            flag,
            format!("must be in 1..={max}, got {value}"),
        ))
    }
}

/// The sessions' destination: a URL with its credentials, and the in-process server behind it
/// if one was started.
pub struct Target {
    pub target: transport::Target,
    pub encoding: Encoding,
    pub metrics: Option<MetricsSource>,
    pub server: Option<InProcessServer>,
}

impl TargetArgs {
    /// The server knobs only mean something for a server this process starts.
    pub fn check(&self) -> Result<(), LoadtestError> {
        if self.serving() {
            return Ok(());
        }
        let knobs = [
            ("serve-body", self.serve_body.is_some()),
            ("workers", self.workers.is_some()),
            ("max-batch", self.max_batch.is_some()),
            ("max-wait-ms", self.max_wait_ms.is_some()),
            ("latency-budget-ms", self.latency_budget_ms.is_some()),
            ("max-sessions", self.max_sessions.is_some()),
        ];
        match knobs.into_iter().find(|(_, given)| *given) {
            Some((flag, _)) => Err(arg_error(
                flag,
                "only applies with --serve or --serve-model",
            )),
            None => Ok(()),
        }
    }

    fn serving(&self) -> bool {
        self.serve || self.serve_model.is_some()
    }

    /// Checks the URL (loopback unless allowed) or starts the in-process server.
    pub async fn open(&self) -> Result<Target, LoadtestError> {
        let encoding = if self.binary {
            Encoding::Protobuf
        } else {
            Encoding::Json
        };
        match (&self.url, self.serving()) {
            (_, true) => {
                let knobs = ServerKnobs {
                    body: self.serve_body.clone(),
                    workers: self.workers,
                    max_batch: self.max_batch,
                    max_wait_ms: self.max_wait_ms,
                    latency_budget_ms: self.latency_budget_ms,
                    max_sessions: self.max_sessions,
                };
                let server = InProcessServer::start(self.serve_model.as_deref(), &knobs).await?;
                Ok(Target {
                    target: transport::Target::new(server.url(self.transport)),
                    encoding,
                    metrics: Some(MetricsSource {
                        http: server.http,
                        in_process: true,
                    }),
                    server: Some(server),
                })
            }
            (Some(url), false) => {
                check_loopback(url, self.allow_remote)?;
                if let Some(addr) = self.metrics_addr {
                    check_loopback(&format!("http://{addr}"), self.allow_remote)?;
                }
                Ok(Target {
                    target: self.credentials.target(url),
                    encoding,
                    metrics: self.metrics_addr.map(|http| MetricsSource {
                        http,
                        in_process: false,
                    }),
                    server: None,
                })
            }
            (None, false) => Err(arg_error("url", "give --url, --serve or --serve-model")),
        }
    }
}

impl StreamArgs {
    fn load(
        &self,
        target: &Target,
        sessions: usize,
        duration_s: f64,
    ) -> Result<LoadSpec, LoadtestError> {
        let url = target.target.url.as_str();
        let rate_hz = within("rate-hz", self.rate_hz, 24.0, 240.0)?;
        let budget_ms = within("budget-ms", self.budget_ms, 1.0, 10_000.0)?;
        let per_stream = count(
            "sessions-per-stream",
            self.sessions_per_stream,
            MAX_SESSIONS,
        )?;
        if per_stream > 1 && !crate::run::is_grpc(url) {
            return Err(arg_error(
                "sessions-per-stream",
                "relay streams are gRPC (TrackMany): use a grpc:// URL or --transport grpc",
            ));
        }
        Ok(LoadSpec {
            target: target.target.clone(),
            encoding: target.encoding,
            sessions,
            duration: Duration::from_secs_f64(duration_s),
            rate_hz,
            budget: Duration::from_secs_f64(budget_ms / 1e3),
            motion: Arc::new(load_motion(self.frames.as_deref(), rate_hz)?),
            per_stream,
            extras: crate::session::Extras {
                rig: self.rig,
                smoothing: self.smoothing,
                vmc_target: self.vmc_target.clone(),
            },
            metrics: target.metrics,
        })
    }
}

impl RunArgs {
    /// Validates the bounds before anything connects.
    pub fn check(&self) -> Result<(), LoadtestError> {
        self.target.check()?;
        count("sessions", self.sessions, MAX_SESSIONS)?;
        within("duration-s", self.duration_s, 0.5, MAX_DURATION_S)?;
        Ok(())
    }

    pub fn load_spec(&self, target: &Target) -> Result<LoadSpec, LoadtestError> {
        self.check()?;
        self.stream.load(target, self.sessions, self.duration_s)
    }
}

impl RampArgs {
    pub fn check(&self) -> Result<(), LoadtestError> {
        self.target.check()?;
        count("start", self.start, MAX_SESSIONS)?;
        count("max", self.max, MAX_SESSIONS)?;
        count("step", self.step, MAX_SESSIONS)?;
        if self.max < self.start {
            return Err(arg_error(
                "max",
                format!("must be at least --start {}", self.start),
            ));
        }
        let duration = within("step-duration-s", self.step_duration_s, 0.5, MAX_DURATION_S)?;
        within("min-rate-hz", self.min_rate_hz, 0.0, 240.0)?;
        let steps = (self.max - self.start) / self.step + 1;
        if steps > MAX_RAMP_STEPS {
            return Err(arg_error(
                "step",
                format!("{steps} steps from --start to --max; at most {MAX_RAMP_STEPS}"),
            ));
        }
        if steps as f64 * duration > MAX_RAMP_S {
            return Err(arg_error(
                "step-duration-s",
                format!("{steps} steps of {duration} s exceed {MAX_RAMP_S} s"),
            ));
        }
        Ok(())
    }

    pub fn ramp_spec(&self, target: &Target) -> Result<RampSpec, LoadtestError> {
        self.check()?;
        Ok(RampSpec {
            load: self.stream.load(target, self.start, self.step_duration_s)?,
            start: self.start,
            step: self.step,
            max: self.max,
            min_rate_hz: self.min_rate_hz,
        })
    }
}

impl ModelArgs {
    pub fn bench_spec(&self) -> Result<ModelBenchSpec, LoadtestError> {
        if self.batch.is_empty() || self.batch.len() > 8 {
            return Err(arg_error("batch", "give 1 to 8 batch sizes"));
        }
        for &b in &self.batch {
            count("batch", b, 256)?;
        }
        let ort_script = self.ort_script.clone().unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../tools/model/bench_ort.py")
        });
        Ok(ModelBenchSpec {
            model_dir: self.model.clone(),
            batches: self.batch.clone(),
            frames_per_call: count("frames-per-call", self.frames_per_call, 64)?,
            threads: count("threads", self.threads, 64)?,
            seconds: within("seconds", self.seconds, 0.1, 60.0)?,
            python: self.python.clone(),
            ort_script,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    fn parse(args: &[&str]) -> Result<Cli, clap::Error> {
        Cli::try_parse_from(std::iter::once("hmdposer-loadtest").chain(args.iter().copied()))
    }

    #[test]
    fn bounds_are_enforced() {
        let Command::Run(run) =
            parse(&["run", "--url", "grpc://127.0.0.1:1", "--sessions", "5000"])
                .unwrap()
                .command
        else {
            panic!("not run")
        };
        assert!(run.check().unwrap_err().to_string().contains("--sessions"));
        let Command::Ramp(ramp) = parse(&[
            "ramp",
            "--url",
            "grpc://127.0.0.1:1",
            "--start",
            "1",
            "--step",
            "1",
            "--max",
            "100",
        ])
        .unwrap()
        .command
        else {
            panic!("not ramp")
        };
        assert!(ramp.check().unwrap_err().to_string().contains("steps"));
    }

    #[test]
    fn url_and_serve_model_exclude_each_other() {
        assert!(parse(&["run"]).is_err());
        assert!(parse(&["run", "--url", "grpc://127.0.0.1:1"]).is_ok());
        assert!(parse(&["ramp", "--url", "ws://127.0.0.1:1/v1/track", "--binary"]).is_ok());
        assert!(parse(&["run", "--url", "grpc://127.0.0.1:1", "--serve-model", "m"]).is_err());
        let Command::Run(run) = parse(&["run", "--url", "grpc://127.0.0.1:1", "--workers", "2"])
            .unwrap()
            .command
        else {
            panic!("not run")
        };
        assert!(run.check().unwrap_err().to_string().contains("--workers"));
        assert!(parse(&[
            "run",
            "--serve-model",
            "m",
            "--transport",
            "ws",
            "--workers",
            "2"
        ])
        .is_ok());
    }
}

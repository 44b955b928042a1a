//! Server configuration: every knob is a `hmdposer serve` flag with an `HMDPOSER_*` environment
//! variable, parsed once into a `Config` the rest of the service reads.

use std::net::SocketAddr;
use std::time::Duration;

use crate::cli::ModelArgs;
use crate::service::rate;

/// `hmdposer serve`: the streaming pose service (gRPC + WebSocket + metrics).
#[derive(Debug, Clone, clap::Args)]
pub struct ServeArgs {
    /// Address of the gRPC endpoint (service hmdposer.v1.PoseTracker, health, reflection).
    #[arg(long, env = "HMDPOSER_GRPC_ADDR", default_value = "0.0.0.0:50051")]
    pub grpc_addr: SocketAddr,

    /// Address of the HTTP endpoint: WebSocket /v1/track, /metrics, /healthz, /readyz, /v1/model.
    #[arg(long, env = "HMDPOSER_HTTP_ADDR", default_value = "0.0.0.0:8080")]
    pub http_addr: SocketAddr,

    #[command(flatten)]
    pub model: ModelArgs,

    /// Most sessions served at once; further sessions are refused (RESOURCE_EXHAUSTED / 1013).
    #[arg(long, env = "HMDPOSER_MAX_SESSIONS", default_value_t = 256)]
    pub max_sessions: usize,

    /// Most sessions stepped in one model call.
    #[arg(long, env = "HMDPOSER_MAX_BATCH", default_value_t = 64)]
    pub max_batch: usize,

    /// Longest a ready tick waits for more sessions to join its batch, in milliseconds.
    #[arg(long, env = "HMDPOSER_MAX_WAIT_MS", default_value_t = 2.0)]
    pub max_wait_ms: f64,

    /// Model worker threads, each stepping the model on one core. Default: number of CPU cores.
    #[arg(long, env = "HMDPOSER_WORKERS")]
    pub workers: Option<usize>,

    /// Longest most ticks a backlogged session catches up with in one model call.
    #[arg(long, env = "HMDPOSER_MAX_CHUNK", default_value_t = 8)]
    pub max_chunk: usize,

    /// New sessions are refused while this many ready ticks wait for a model call (the batcher
    /// is saturated). Default: 4 x max_batch x workers.
    #[arg(long, env = "HMDPOSER_MAX_QUEUED_TICKS")]
    pub max_queued_ticks: Option<usize>,

    /// Most ticks one session may have waiting for the model; frames beyond it are dropped with
    /// an in-band error (the session continues). 60 ticks = 1 s behind real time.
    #[arg(long, env = "HMDPOSER_MAX_SESSION_BACKLOG", default_value_t = 60)]
    pub max_session_backlog: usize,

    /// Sessions without a frame for this long are closed, in seconds.
    #[arg(long, env = "HMDPOSER_IDLE_TIMEOUT_S", default_value_t = 30.0)]
    pub idle_timeout_s: f64,

    /// A connection must send `start` within this many seconds, or it is closed (TIMEOUT).
    #[arg(long, env = "HMDPOSER_START_TIMEOUT_S", default_value_t = 10.0)]
    pub start_timeout_s: f64,

    /// Most model ticks a session may produce per second of wall-clock time, sustained (a device
    /// runs in real time: 60, plus catching up); frames beyond it are dropped (RATE_LIMITED).
    /// Frames per second are limited to twice the larger of the declared rate, 120 and this.
    #[arg(long, env = "HMDPOSER_MAX_TICK_RATE", default_value_t = rate::DEFAULT_MAX_TICK_RATE)]
    pub max_tick_rate: f64,

    /// Seconds of frames and ticks a session may send at once above those rates (a burst after a
    /// network stall).
    #[arg(long, env = "HMDPOSER_RATE_BURST_S", default_value_t = rate::DEFAULT_BURST_S)]
    pub rate_burst_s: f64,

    /// The HTTP port closes a connection whose request headers take longer than this, seconds.
    #[arg(long, env = "HMDPOSER_HEADER_READ_TIMEOUT_S", default_value_t = 10.0)]
    pub header_read_timeout_s: f64,

    /// Most open HTTP/WebSocket connections from one IP address.
    #[arg(long, env = "HMDPOSER_MAX_CONNECTIONS_PER_IP", default_value_t = 256)]
    pub max_connections_per_ip: usize,

    /// Most concurrent HTTP/2 streams (sessions) per gRPC connection.
    #[arg(long, env = "HMDPOSER_GRPC_MAX_STREAMS", default_value_t = 256)]
    pub grpc_max_streams: u32,

    /// gRPC keepalive: ping an idle connection this often, in seconds, and close it when a ping
    /// is not answered within as long again.
    #[arg(long, env = "HMDPOSER_GRPC_KEEPALIVE_S", default_value_t = 20.0)]
    pub grpc_keepalive_s: f64,

    /// Close gRPC connections older than this, in seconds (after a grace of the drain time-out),
    /// so that clients rebalance across replicas. Default: never.
    #[arg(long, env = "HMDPOSER_GRPC_MAX_CONNECTION_AGE_S")]
    pub grpc_max_connection_age_s: Option<f64>,

    /// A WebSocket write that does not complete within this many seconds (a client that stopped
    /// reading) closes the socket.
    #[arg(long, env = "HMDPOSER_WS_SEND_TIMEOUT_S", default_value_t = 10.0)]
    pub ws_send_timeout_s: f64,

    /// WebSocket ping interval in seconds; a socket silent for three intervals is dropped.
    #[arg(long, env = "HMDPOSER_WS_PING_S", default_value_t = 10.0)]
    pub ws_ping_s: f64,

    /// Origins allowed by CORS on the HTTP endpoint, comma-separated; "*" allows any.
    /// Default: none (same-origin only).
    #[arg(long, env = "HMDPOSER_CORS_ORIGINS", value_delimiter = ',')]
    pub cors_origins: Vec<String>,

    /// Longest a graceful shutdown waits for sessions to flush, in seconds.
    #[arg(long, env = "HMDPOSER_DRAIN_TIMEOUT_S", default_value_t = 5.0)]
    pub drain_timeout_s: f64,

    /// Log line format.
    #[arg(long, env = "HMDPOSER_LOG_FORMAT", value_enum, default_value_t = LogFormat::Text)]
    pub log_format: LogFormat,
}

crate::named_enum! {
    /// How log lines are written.
    pub enum LogFormat: "log format" {
        /// For a person at a terminal.
        Text = "text",
        /// One JSON object per line, for log collectors.
        Json = "json",
    }
}

crate::value_enum_from_names!(LogFormat);

/// The validated server configuration.
#[derive(Debug, Clone)]
pub struct Config {
    /// Which model, runtime and body (each None: the default).
    pub model: ModelArgs,
    pub limits: Limits,
    pub ws_ping: Duration,
    pub cors_origins: Vec<String>,
    pub drain_timeout: Duration,
    /// Longest a connection may take to send `start`.
    pub start_timeout: Duration,
    /// Longest one WebSocket write may take.
    pub ws_send_timeout: Duration,
    pub http: crate::service::http::HttpLimits,
    pub grpc: GrpcLimits,
}

/// Connection-level bounds of the gRPC endpoint.
#[derive(Debug, Clone)]
pub struct GrpcLimits {
    pub max_streams: u32,
    pub keepalive: Duration,
    pub max_connection_age: Option<Duration>,
}

/// The session-store and batcher knobs.
#[derive(Debug, Clone)]
pub struct Limits {
    pub max_sessions: usize,
    pub max_batch: usize,
    pub max_wait: Duration,
    pub workers: usize,
    pub max_chunk: usize,
    pub max_queued_ticks: usize,
    pub max_session_backlog: usize,
    pub idle_timeout: Duration,
    /// Sustained ticks per wall-clock second per session.
    pub max_tick_rate: f64,
    /// Seconds of ticks (and frames) a session may send at once above its rates.
    pub rate_burst_s: f64,
    /// Faults to inject, for tests of the supervision; never set by `hmdposer serve`.
    pub fault_injection: Option<FaultInjection>,
}

/// Test-only faults: the store marks the model call of a batch holding this client's session
/// to panic inside the worker, as a kernel bug would.
#[derive(Debug, Clone)]
pub struct FaultInjection {
    pub panic_for_client: String,
}

#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    #[error("--{flag}: {message}")]
    Invalid { flag: &'static str, message: String },
}

fn duration(flag: &'static str, seconds: f64, min: f64) -> Result<Duration, ConfigError> {
    if seconds.is_finite() && seconds >= min {
        Ok(Duration::from_secs_f64(seconds))
    } else {
        Err(ConfigError::Invalid {
            flag,
            message: format!("must be a finite number >= {min}, got {seconds}"),
        })
    }
}

fn positive(flag: &'static str, value: f64) -> Result<f64, ConfigError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ConfigError::Invalid {
            flag,
            message: format!("must be a finite number > 0, got {value}"),
        })
    }
}

fn at_least_one(flag: &'static str, value: usize) -> Result<usize, ConfigError> {
    if value >= 1 {
        Ok(value)
    } else {
        Err(ConfigError::Invalid {
            flag,
            message: "must be at least 1".into(),
        })
    }
}

impl ServeArgs {
    /// Validates the flags into a `Config` (files are opened later, by `run`).
    pub fn to_config(&self) -> Result<Config, ConfigError> {
        let workers = match self.workers {
            Some(n) => at_least_one("workers", n)?,
            None => std::thread::available_parallelism().map_or(1, |n| n.get()),
        };
        let max_batch = at_least_one("max-batch", self.max_batch)?;
        let limits = Limits {
            max_sessions: at_least_one("max-sessions", self.max_sessions)?,
            max_batch,
            max_wait: duration("max-wait-ms", self.max_wait_ms / 1000.0, 0.0)?,
            workers,
            max_chunk: at_least_one("max-chunk", self.max_chunk)?,
            max_queued_ticks: at_least_one(
                "max-queued-ticks",
                self.max_queued_ticks.unwrap_or(4 * max_batch * workers),
            )?,
            max_session_backlog: at_least_one("max-session-backlog", self.max_session_backlog)?,
            idle_timeout: duration("idle-timeout-s", self.idle_timeout_s, 0.01)?,
            max_tick_rate: positive("max-tick-rate", self.max_tick_rate)?,
            rate_burst_s: positive("rate-burst-s", self.rate_burst_s)?,
            fault_injection: None,
        };
        Ok(Config {
            model: self.model.clone(),
            limits,
            ws_ping: duration("ws-ping-s", self.ws_ping_s, 0.01)?,
            cors_origins: self.cors_origins.clone(),
            drain_timeout: duration("drain-timeout-s", self.drain_timeout_s, 0.0)?,
            start_timeout: duration("start-timeout-s", self.start_timeout_s, 0.01)?,
            ws_send_timeout: duration("ws-send-timeout-s", self.ws_send_timeout_s, 0.01)?,
            http: crate::service::http::HttpLimits {
                header_read_timeout: duration(
                    "header-read-timeout-s",
                    self.header_read_timeout_s,
                    0.01,
                )?,
                max_connections_per_ip: at_least_one(
                    "max-connections-per-ip",
                    self.max_connections_per_ip,
                )?,
            },
            grpc: GrpcLimits {
                max_streams: at_least_one("grpc-max-streams", self.grpc_max_streams as usize)?
                    as u32,
                keepalive: duration("grpc-keepalive-s", self.grpc_keepalive_s, 0.01)?,
                max_connection_age: self
                    .grpc_max_connection_age_s
                    .map(|s| duration("grpc-max-connection-age-s", s, 1.0))
                    .transpose()?,
            },
        })
    }
}

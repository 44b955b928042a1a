//! Server configuration: every knob is a `hmdposer serve` flag with an `HMDPOSER_*` environment
//! variable, parsed once into a `Config` the rest of the service reads.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

use crate::cli::ModelArgs;
use crate::service::auth::jwt::JwtKeys;
use crate::service::auth::{Authenticator, CredentialFiles, JwtConfig};
use crate::service::rate;

/// `hmdposer serve`: the streaming pose service (gRPC + WebSocket + metrics).
#[derive(Debug, Clone, clap::Args)]
pub struct ServeArgs {
    /// Address of the gRPC endpoint (service hmdposer.v1.PoseTracker, health, reflection).
    /// Default: 0.0.0.0:50051 with --api-keys or --allow-unauthenticated, else 127.0.0.1:50051.
    #[arg(long, env = "HMDPOSER_GRPC_ADDR")]
    pub grpc_addr: Option<SocketAddr>,

    /// Address of the HTTP endpoint: WebSocket /v1/track, /metrics, /healthz, /readyz, /v1/model.
    /// Default: 0.0.0.0:8080 with --api-keys or --allow-unauthenticated, else 127.0.0.1:8080.
    #[arg(long, env = "HMDPOSER_HTTP_ADDR")]
    pub http_addr: Option<SocketAddr>,

    /// Serve /metrics (and /healthz, /readyz) on this address, plaintext and without
    /// credentials, instead of on the HTTP port; bind it to the operator's network.
    #[arg(long, env = "HMDPOSER_ADMIN_ADDR")]
    pub admin_addr: Option<SocketAddr>,

    /// API keys of the tenants allowed in (JSON: {"tenants": [{"name", "key_sha256",
    /// "max_sessions"}]}; `hmdposer api-key` makes entries). Without it nobody authenticates,
    /// and the server binds loopback only unless --allow-unauthenticated.
    #[arg(long, env = "HMDPOSER_API_KEYS")]
    pub api_keys: Option<std::path::PathBuf>,

    /// Accept JWTs your backend signs, verified with this key: a PEM public key (RSA: RS/PS,
    /// EC: ES256/ES384, Ed25519: EdDSA) or a JWKS file ({"keys": [...]}, picked by `kid`).
    /// Tokens need `exp`, `aud` (--jwt-audience) and `sub`; `tenant` (default: `sub`) names
    /// the quota, `max_sessions` sets it.
    #[arg(long, env = "HMDPOSER_JWT_KEY", conflicts_with = "jwt_secret")]
    pub jwt_key: Option<PathBuf>,

    /// Accept HS256 JWTs signed with the secret in this file (at least 32 bytes).
    #[arg(long, env = "HMDPOSER_JWT_SECRET")]
    pub jwt_secret: Option<PathBuf>,

    /// The `aud` claim every JWT must carry.
    #[arg(long, env = "HMDPOSER_JWT_AUDIENCE", default_value = "hmdposer")]
    pub jwt_audience: String,

    /// The `iss` claim every JWT must carry. Default: any issuer.
    #[arg(long, env = "HMDPOSER_JWT_ISSUER")]
    pub jwt_issuer: Option<String>,

    /// Session quota of a JWT tenant whose token has no `max_sessions` claim.
    #[arg(long, env = "HMDPOSER_JWT_MAX_SESSIONS", default_value_t = 16)]
    pub jwt_max_sessions: usize,

    /// Serve non-loopback addresses without authentication (behind an authenticating proxy).
    #[arg(long, env = "HMDPOSER_ALLOW_UNAUTHENTICATED")]
    pub allow_unauthenticated: bool,

    /// PEM certificate chain (leaf first): both ports serve TLS only (gRPC over h2, WebSocket
    /// as wss://). Reloaded without a restart when the file changes or on SIGHUP.
    #[arg(long, env = "HMDPOSER_TLS_CERT", requires = "tls_key")]
    pub tls_cert: Option<PathBuf>,

    /// PEM private key of --tls-cert (PKCS#8, PKCS#1 or SEC1).
    #[arg(long, env = "HMDPOSER_TLS_KEY", requires = "tls_cert")]
    pub tls_key: Option<PathBuf>,

    /// PEM CA certificates: every client must present a certificate one of them signed
    /// (mutual TLS); such clients count as authenticated.
    #[arg(long, env = "HMDPOSER_TLS_CLIENT_CA", requires = "tls_cert")]
    pub tls_client_ca: Option<PathBuf>,

    /// A TLS client must complete its handshake within this many seconds.
    #[arg(long, env = "HMDPOSER_TLS_HANDSHAKE_TIMEOUT_S", default_value_t = 10.0)]
    pub tls_handshake_timeout_s: f64,

    #[command(flatten)]
    pub model: ModelArgs,

    /// Most sessions served at once; further sessions are refused (RESOURCE_EXHAUSTED / 1013).
    #[arg(long, env = "HMDPOSER_MAX_SESSIONS", default_value_t = 256)]
    pub max_sessions: usize,

    /// /readyz and gRPC health report not ready once this fraction of --max-sessions is open,
    /// so that balancers send new connections elsewhere; ready again at --ready-low-water.
    #[arg(long, env = "HMDPOSER_READY_HIGH_WATER", default_value_t = 0.9)]
    pub ready_high_water: f64,

    /// The fraction of --max-sessions at which a full server reports ready again. Default: 0.1
    /// below --ready-high-water.
    #[arg(long, env = "HMDPOSER_READY_LOW_WATER")]
    pub ready_low_water: Option<f64>,

    /// Most sessions stepped in one model call.
    #[arg(long, env = "HMDPOSER_MAX_BATCH", default_value_t = 64)]
    pub max_batch: usize,

    /// Longest a ready tick waits for more sessions to join its batch, in milliseconds.
    #[arg(long, env = "HMDPOSER_MAX_WAIT_MS", default_value_t = 2.0)]
    pub max_wait_ms: f64,

    /// Deadline-aware batching: the longest a ready tick may spend waiting for batch partners
    /// plus in its model call, in milliseconds. When the model calls would fill the cores,
    /// ticks wait past --max-wait-ms for bigger batches (fewer cores per tick) while the
    /// measured call time still fits. 0 (the default): the fixed --max-wait-ms. With 20 and
    /// --runtime native-int8 at the official size it saved 5-25 % of the model's CPU on a
    /// stream per session, and cost capacity with TrackMany rooms (docs/performance.md).
    #[arg(long, env = "HMDPOSER_LATENCY_BUDGET_MS", default_value_t = 0.0)]
    pub latency_budget_ms: f64,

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

    /// Most open gRPC connections from one IP address (each carries up to --grpc-max-streams
    /// sessions).
    #[arg(
        long,
        env = "HMDPOSER_GRPC_MAX_CONNECTIONS_PER_IP",
        default_value_t = 1024
    )]
    pub grpc_max_connections_per_ip: usize,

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

    /// Do not serve the avatar page (web/, embedded in the binary) at `/` of the HTTP port; the
    /// page opens sessions like any other WebSocket client, so this only hides it.
    #[arg(long, env = "HMDPOSER_NO_WEB_PAGE")]
    pub no_web_page: bool,

    /// Longest a graceful shutdown waits for sessions to flush, in seconds.
    #[arg(long, env = "HMDPOSER_DRAIN_TIMEOUT_S", default_value_t = 5.0)]
    pub drain_timeout_s: f64,

    /// Keys that sign resume tokens, one per line (at least 32 bytes; the first signs, all
    /// verify), shared by every replica: a session drained or lost here resumes on any of them,
    /// and a draining server hands each session a `migrate` notice. Without it, a random key of
    /// this process: `checkpoint` tokens resume here only, and draining sends no `migrate`.
    #[arg(long, env = "HMDPOSER_SESSION_KEY_FILE")]
    pub session_key_file: Option<PathBuf>,

    /// How long a resume token stays valid, in seconds.
    #[arg(long, env = "HMDPOSER_RESUME_TTL_S", default_value_t = 300.0)]
    pub resume_ttl_s: f64,

    /// Write every session's snapshot to this Redis (redis://HOST:PORT/DB) each
    /// --snapshot-interval-ms, so that a client that lost its replica (crash, node loss) resumes
    /// on another from its `accepted.resume_id`. Redis down: sessions go on, snapshots are
    /// skipped and counted.
    #[arg(long, env = "HMDPOSER_SNAPSHOT_STORE", requires = "session_key_file")]
    pub snapshot_store: Option<String>,

    /// How often every session's snapshot is written to --snapshot-store, in milliseconds: a
    /// session resumed after a crash goes on from at most this long ago.
    #[arg(long, env = "HMDPOSER_SNAPSHOT_INTERVAL_MS", default_value_t = 500.0)]
    pub snapshot_interval_ms: f64,

    #[command(flatten)]
    pub record: crate::service::recorder::RecordArgs,

    /// A VMC receiver (VSeeFace, VMC-compatible apps) sessions may send their poses to, as
    /// NAME=HOST:PORT; repeatable. A session names it in `start.output.vmc_target`; clients
    /// never give addresses. docs/avatar-outputs.md.
    #[arg(
        long = "vmc-target",
        env = "HMDPOSER_VMC_TARGETS",
        value_delimiter = ','
    )]
    pub vmc_targets: Vec<String>,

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
    /// Serve the avatar page at `/` (`--no-web-page`: not).
    pub web_page: bool,
    /// `--record-dir` and its limits; None: sessions are not recorded.
    pub record: Option<crate::service::recorder::RecordConfig>,
    /// `--vmc-target`s, resolved.
    pub vmc_targets: crate::service::vmc::Targets,
    pub drain_timeout: Duration,
    /// `--session-key-file` (read by `run`); None: a random key of this process.
    pub session_key_file: Option<PathBuf>,
    pub resume_ttl: Duration,
    /// `--snapshot-store` (connected by `run`) and its interval.
    pub snapshot_store: Option<String>,
    pub snapshot_interval: Duration,
    /// Longest a connection may take to send `start`.
    pub start_timeout: Duration,
    /// Open sessions at which the server stops (and resumes) reporting ready.
    pub session_water: crate::service::SessionWater,
    /// Longest one WebSocket write may take.
    pub ws_send_timeout: Duration,
    pub http: crate::service::http::HttpLimits,
    pub grpc: GrpcLimits,
    /// API keys and JWT verification; None: no authentication.
    pub auth: Option<std::sync::Arc<Authenticator>>,
    /// TLS on both ports; None: plaintext.
    pub tls: Option<TlsConfig>,
}

/// TLS as configured (the files are read by `run`).
#[derive(Debug, Clone)]
pub struct TlsConfig {
    pub files: crate::service::tls::TlsFiles,
    pub handshake_timeout: Duration,
}

impl Config {
    /// Whether clients must present certificates (which then counts as authentication).
    pub fn mutual_tls(&self) -> bool {
        self.tls
            .as_ref()
            .is_some_and(|t| t.files.client_ca.is_some())
    }
}

/// Connection-level bounds of the gRPC endpoint.
#[derive(Debug, Clone)]
pub struct GrpcLimits {
    pub max_connections_per_ip: usize,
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
    /// Zero: the fixed `max_wait` (`BatchPolicy::latency_budget`).
    pub latency_budget: Duration,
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
    #[error(transparent)]
    Auth(#[from] crate::service::auth::AuthError),
    #[error(
        "--{flag} {addr} is not a loopback address and nothing authenticates clients: give \
         --api-keys FILE, or --allow-unauthenticated behind an authenticating proxy"
    )]
    Unprotected {
        flag: &'static str,
        addr: SocketAddr,
    },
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

fn fraction(flag: &'static str, value: f64) -> Result<f64, ConfigError> {
    if (0.0..=1.0).contains(&value) {
        Ok(value)
    } else {
        Err(ConfigError::Invalid {
            flag,
            message: format!("must be a fraction in [0, 1], got {value}"),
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
    /// The addresses to bind (gRPC, HTTP). Secure by default, like Redis's protected mode:
    /// with nothing authenticating clients, only loopback unless explicitly allowed.
    pub fn addresses(&self) -> Result<(SocketAddr, SocketAddr), ConfigError> {
        let open = self.api_keys.is_some()
            || self.jwt_key.is_some()
            || self.jwt_secret.is_some()
            || self.tls_client_ca.is_some()
            || self.allow_unauthenticated;
        let host: std::net::IpAddr = if open {
            std::net::Ipv4Addr::UNSPECIFIED.into()
        } else {
            std::net::Ipv4Addr::LOCALHOST.into()
        };
        let grpc = self.grpc_addr.unwrap_or(SocketAddr::new(host, 50051));
        let http = self.http_addr.unwrap_or(SocketAddr::new(host, 8080));
        if !open {
            for (flag, addr) in [("grpc-addr", grpc), ("http-addr", http)] {
                if !addr.ip().is_loopback() {
                    return Err(ConfigError::Unprotected { flag, addr });
                }
            }
        }
        Ok((grpc, http))
    }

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
            latency_budget: duration("latency-budget-ms", self.latency_budget_ms / 1000.0, 0.0)?,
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
        let session_water = self.session_water(limits.max_sessions)?;
        Ok(Config {
            session_water,
            model: self.model.clone(),
            limits,
            ws_ping: duration("ws-ping-s", self.ws_ping_s, 0.01)?,
            cors_origins: self.cors_origins.clone(),
            web_page: !self.no_web_page,
            record: self
                .record
                .config()
                .map_err(|(flag, message)| ConfigError::Invalid { flag, message })?,
            vmc_targets: crate::service::vmc::parse_targets(&self.vmc_targets).map_err(
                |message| ConfigError::Invalid {
                    flag: "vmc-target",
                    message,
                },
            )?,
            drain_timeout: duration("drain-timeout-s", self.drain_timeout_s, 0.0)?,
            session_key_file: self.session_key_file.clone(),
            resume_ttl: duration("resume-ttl-s", self.resume_ttl_s, 1.0)?,
            snapshot_store: self.snapshot_store.clone(),
            snapshot_interval: duration(
                "snapshot-interval-ms",
                self.snapshot_interval_ms / 1000.0,
                0.01,
            )?,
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
                max_connections_per_ip: at_least_one(
                    "grpc-max-connections-per-ip",
                    self.grpc_max_connections_per_ip,
                )?,
                max_streams: at_least_one("grpc-max-streams", self.grpc_max_streams as usize)?
                    as u32,
                keepalive: duration("grpc-keepalive-s", self.grpc_keepalive_s, 0.01)?,
                max_connection_age: self
                    .grpc_max_connection_age_s
                    .map(|s| duration("grpc-max-connection-age-s", s, 1.0))
                    .transpose()?,
            },
            auth: self.authenticator()?.map(std::sync::Arc::new),
            tls: match (&self.tls_cert, &self.tls_key) {
                (Some(cert), Some(key)) => Some(TlsConfig {
                    files: crate::service::tls::TlsFiles {
                        cert: cert.clone(),
                        key: key.clone(),
                        client_ca: self.tls_client_ca.clone(),
                    },
                    handshake_timeout: duration(
                        "tls-handshake-timeout-s",
                        self.tls_handshake_timeout_s,
                        0.01,
                    )?,
                }),
                _ => None,
            },
        })
    }
}

impl ServeArgs {
    /// The readiness marks in sessions, from their fractions of `max_sessions`.
    fn session_water(
        &self,
        max_sessions: usize,
    ) -> Result<crate::service::SessionWater, ConfigError> {
        let high = fraction("ready-high-water", self.ready_high_water)?;
        let low = fraction(
            "ready-low-water",
            self.ready_low_water.unwrap_or((high - 0.1).max(0.0)),
        )?;
        if low > high {
            return Err(ConfigError::Invalid {
                flag: "ready-low-water",
                message: format!("must not exceed --ready-high-water ({high}), got {low}"),
            });
        }
        let of_max = |f: f64| ((f * max_sessions as f64).ceil() as usize).max(1);
        Ok(crate::service::SessionWater {
            high: of_max(high),
            low: of_max(low).min(of_max(high) - 1),
        })
    }

    /// Reads the API key file and the JWT keys; None when neither is given.
    fn authenticator(&self) -> Result<Option<Authenticator>, ConfigError> {
        let jwt_keys = match (&self.jwt_key, &self.jwt_secret) {
            (Some(path), _) => Some(JwtKeys::Public(path.clone())),
            (None, Some(path)) => Some(JwtKeys::Secret(path.clone())),
            (None, None) => None,
        };
        let files = CredentialFiles {
            api_keys: self.api_keys.clone(),
            jwt: jwt_keys.map(|keys| JwtConfig {
                keys,
                audience: self.jwt_audience.clone(),
                issuer: self.jwt_issuer.clone(),
                default_max_sessions: self.jwt_max_sessions,
            }),
        };
        Ok(Authenticator::load(files)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        serve: ServeArgs,
    }

    fn args(flags: &[&str]) -> ServeArgs {
        let argv = std::iter::once("hmdposer").chain(flags.iter().copied());
        Cli::parse_from(argv).serve
    }

    #[test]
    fn without_authentication_only_loopback_is_served() {
        let (grpc, http) = args(&[]).addresses().unwrap();
        assert!(grpc.ip().is_loopback() && http.ip().is_loopback());
        assert!(matches!(
            args(&["--http-addr", "0.0.0.0:8080"]).addresses(),
            Err(ConfigError::Unprotected {
                flag: "http-addr",
                ..
            })
        ));
        let (grpc, http) = args(&["--allow-unauthenticated"]).addresses().unwrap();
        assert!(grpc.ip().is_unspecified() && http.ip().is_unspecified());
        let (_, http) = args(&["--api-keys", "keys.json"]).addresses().unwrap();
        assert!(http.ip().is_unspecified());
        let mtls = [
            "--tls-cert",
            "c.pem",
            "--tls-key",
            "k.pem",
            "--tls-client-ca",
            "ca.pem",
        ];
        let (grpc, _) = args(&mtls).addresses().unwrap();
        assert!(grpc.ip().is_unspecified());
    }

    #[test]
    fn readiness_marks_are_fractions_of_the_session_limit() {
        let water = args(&[]).to_config().unwrap().session_water;
        assert_eq!((water.high, water.low), (231, 205));
        let water = args(&["--max-sessions", "4", "--ready-high-water", "0.5"])
            .to_config()
            .unwrap()
            .session_water;
        assert_eq!((water.high, water.low), (2, 1));
        for bad in [
            &["--ready-low-water", "0.95"][..],
            &["--ready-high-water", "1.5"][..],
        ] {
            assert!(args(bad).to_config().is_err(), "{bad:?}");
        }
    }

    #[test]
    fn tls_needs_both_files() {
        assert!(Cli::try_parse_from(["hmdposer", "--tls-cert", "c.pem"]).is_err());
        let config = args(&["--tls-cert", "c.pem", "--tls-key", "k.pem"])
            .to_config()
            .unwrap();
        let tls = config.tls.expect("TLS configured");
        assert_eq!(tls.files.client_ca, None);
        assert_eq!(tls.handshake_timeout, Duration::from_secs(10));
        assert!(args(&[]).to_config().unwrap().tls.is_none());
    }

    #[test]
    fn every_default_is_valid() {
        let config = args(&[]).to_config().unwrap();
        assert_eq!(config.start_timeout, Duration::from_secs(10));
        assert!(config.auth.is_none());
        assert_eq!(config.limits.max_tick_rate, rate::DEFAULT_MAX_TICK_RATE);
    }
}

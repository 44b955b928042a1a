//! The streaming service: gRPC (`hmdposer.v1.PoseTracker`: a stream per session, or many on a
//! `TrackMany` relay) and WebSocket (`/v1/track`) front ends over one session store that
//! batches ready ticks of all sessions into model calls on worker threads. All async code of
//! the crate lives here and in `client`.

pub mod auth;
pub mod batch_wait;
pub mod batcher;
pub mod config;
// The thread and process CPU clocks are libc calls.
#[allow(unsafe_code)]
pub mod cpu;
pub mod grpc;
pub mod http;
pub mod listener;
pub mod metrics;
pub mod rate;
pub mod recorder;
pub mod relay;
pub mod reload;
pub mod session_id;
pub mod snapshots;
pub mod store;
pub mod tls;
pub mod vmc;
pub mod web;
pub mod worker;
pub mod ws;

use std::future::Future;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

use tokio::net::TcpListener;
use tokio::sync::watch;
use tracing::{info, warn};

use crate::model::{ModelAndBody, OpenError};
use crate::protocol::snapshot::{Identity, Sealer, SessionKeys};
use crate::protocol::ModelInfo;
pub use config::{Config, LogFormat, ServeArgs};

/// Whether the server should get traffic: every model worker completed a real model step, the
/// server is not draining, and it is not full (between the high-water mark and the low one, so
/// that a balancer's view does not flap). Feeds `/readyz` and the gRPC health service.
#[derive(Debug)]
pub struct Readiness {
    workers: usize,
    workers_ready: AtomicUsize,
    draining: AtomicBool,
    water: SessionWater,
    sessions: AtomicUsize,
    full: AtomicBool,
    /// `POST /admin/drain`: no new sessions, open ones go on.
    cordoned: AtomicBool,
    changed: watch::Sender<bool>,
}

/// Open sessions at which the server reports not ready (`high`), and again ready (`low`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SessionWater {
    pub high: usize,
    pub low: usize,
}

impl SessionWater {
    /// Never full: readiness follows the workers and draining only.
    pub const NEVER: SessionWater = SessionWater {
        high: usize::MAX,
        low: usize::MAX,
    };
}

impl Readiness {
    /// For a server of `workers` model workers, full at `water`.
    pub fn new(workers: usize, water: SessionWater) -> Self {
        Readiness {
            workers: workers.max(1),
            workers_ready: AtomicUsize::new(0),
            draining: AtomicBool::new(false),
            water,
            sessions: AtomicUsize::new(0),
            full: AtomicBool::new(false),
            cordoned: AtomicBool::new(false),
            changed: watch::Sender::new(false),
        }
    }

    /// The store's count of open sessions changed.
    pub(crate) fn sessions_changed(&self, open: usize) {
        self.sessions.store(open, Ordering::Release);
        let full = self.full.load(Ordering::Acquire);
        let now_full = if full {
            open > self.water.low
        } else {
            open >= self.water.high
        };
        if now_full != full {
            self.full.store(now_full, Ordering::Release);
            self.changed.send_replace(self.is_ready());
        }
    }

    /// A worker that had been ready is gone (its thread stopped).
    pub(crate) fn worker_lost(&self) {
        let _ = self
            .workers_ready
            .fetch_update(Ordering::AcqRel, Ordering::Acquire, |n| n.checked_sub(1));
        self.changed.send_replace(self.is_ready());
    }

    pub fn not_ready_reason(&self) -> Option<String> {
        let ready = self.workers_ready.load(Ordering::Acquire);
        if self.draining.load(Ordering::Acquire) {
            Some("draining".to_owned())
        } else if self.is_cordoned() {
            Some("cordoned (POST /admin/drain): no new sessions".to_owned())
        } else if ready < self.workers {
            Some(format!(
                "{ready} of {} model workers have completed a step",
                self.workers
            ))
        } else if self.full.load(Ordering::Acquire) {
            Some(format!(
                "full: {} sessions open, high-water mark {}; ready again at {}",
                self.sessions.load(Ordering::Acquire),
                self.water.high,
                self.water.low
            ))
        } else {
            None
        }
    }

    /// A watch of `is_ready`, for the health service.
    pub fn subscribe(&self) -> watch::Receiver<bool> {
        self.changed.subscribe()
    }

    pub fn is_ready(&self) -> bool {
        self.not_ready_reason().is_none()
    }

    /// Stops (or resumes) admitting sessions without ending the open ones: an operator
    /// emptying a replica before maintenance, its clients moving as their sessions end.
    pub fn set_cordoned(&self, cordoned: bool) {
        self.cordoned.store(cordoned, Ordering::Release);
        self.changed.send_replace(self.is_ready());
    }

    pub fn is_cordoned(&self) -> bool {
        self.cordoned.load(Ordering::Acquire)
    }

    pub fn is_draining(&self) -> bool {
        self.draining.load(Ordering::Acquire)
    }

    /// Resolves once the server has started draining.
    pub async fn draining(&self) {
        let mut changes = self.changed.subscribe();
        while !self.is_draining() {
            if changes.changed().await.is_err() {
                return std::future::pending().await;
            }
        }
    }

    pub(crate) fn worker_ready(&self) {
        self.workers_ready.fetch_add(1, Ordering::AcqRel);
        self.changed.send_replace(self.is_ready());
    }

    pub(crate) fn set_draining(&self) {
        self.draining.store(true, Ordering::Release);
        self.changed.send_replace(false);
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ServeError {
    #[error(transparent)]
    Config(#[from] config::ConfigError),
    #[error(transparent)]
    Cors(#[from] http::BadOrigin),
    #[error(transparent)]
    Open(#[from] OpenError),
    #[error(transparent)]
    Tls(#[from] tls::TlsError),
    #[error("--session-key-file {path}: {message}")]
    SessionKey { path: String, message: String },
    /// The URL is not repeated: it may hold the Redis password.
    #[error("--snapshot-store: {message}")]
    SnapshotStore { message: String },
    #[error("binding {addr}: {source}")]
    Bind {
        addr: std::net::SocketAddr,
        source: std::io::Error,
    },
    #[error("{0}")]
    Io(#[from] std::io::Error),
    #[error("gRPC server: {0}")]
    Grpc(#[from] tonic::transport::Error),
    #[error(
        "the session store stopped unexpectedly ({0}); exiting so that the process is restarted"
    )]
    StoreDied(String),
}

/// Sets up `tracing` output for the server process.
pub fn init_logging(format: LogFormat) {
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info"));
    // Colour only for a person at a terminal; log collectors get plain text.
    let ansi = std::io::IsTerminal::is_terminal(&std::io::stdout());
    let builder = tracing_subscriber::fmt().with_env_filter(filter);
    let _ = match format {
        LogFormat::Text => builder.with_ansi(ansi).try_init(),
        LogFormat::Json => builder.json().try_init(),
    };
}

/// `hmdposer serve`: binds the configured addresses and serves until Ctrl-C or SIGTERM.
pub async fn serve(args: ServeArgs) -> Result<(), ServeError> {
    init_logging(args.log_format);
    let config = args.to_config()?;
    let bind = |addr| async move {
        TcpListener::bind(addr)
            .await
            .map_err(|source| ServeError::Bind { addr, source })
    };
    let (grpc_addr, http_addr) = args.addresses()?;
    match &config.auth {
        Some(auth) => info!(
            methods = %auth.names(),
            key_tenants = auth.key_tenants(),
            "clients authenticate"
        ),
        None if config.mutual_tls() => {
            info!("clients authenticate with certificates (mutual TLS)")
        }
        None if grpc_addr.ip().is_loopback() && http_addr.ip().is_loopback() => {
            info!("no authentication: serving loopback only")
        }
        None => warn!(
            %grpc_addr,
            %http_addr,
            "NO AUTHENTICATION: anyone who reaches these addresses can open sessions \
             (--allow-unauthenticated)"
        ),
    }
    let listeners = Listeners {
        grpc: bind(grpc_addr).await?,
        http: bind(http_addr).await?,
        admin: match args.admin_addr {
            Some(addr) => Some(bind(addr).await?),
            None => None,
        },
    };
    run_on(config, listeners, shutdown_signal()).await
}

async fn shutdown_signal() {
    let ctrl_c = tokio::signal::ctrl_c();
    #[cfg(unix)]
    {
        let mut term = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate())
            .expect("installing a SIGTERM handler");
        tokio::select! {
            _ = ctrl_c => {}
            _ = term.recv() => {}
        }
    }
    #[cfg(not(unix))]
    let _ = ctrl_c.await;
}

/// Loads the model and serves gRPC on `grpc` and HTTP on `http` until `shutdown` completes,
/// then drains: every session gets a draining notice, complete ticks are flushed, streams close.
pub async fn run(
    config: Config,
    grpc: TcpListener,
    http: TcpListener,
    shutdown: impl Future<Output = ()> + Send,
) -> Result<(), ServeError> {
    let listeners = Listeners {
        grpc,
        http,
        admin: None,
    };
    run_on(config, listeners, shutdown).await
}

/// What signs and checks this server's resume tokens.
fn sealer(
    config: &Config,
    manifest: &crate::model::Manifest,
    body: &crate::body::BodyModel,
) -> Result<Sealer, ServeError> {
    let keys = match &config.session_key_file {
        None => SessionKeys::random(),
        Some(path) => {
            let failed = |message: String| ServeError::SessionKey {
                path: path.display().to_string(),
                message,
            };
            let contents = std::fs::read(path).map_err(|e| failed(e.to_string()))?;
            SessionKeys::from_file_contents(&contents).map_err(|e| failed(e.to_string()))?
        }
    };
    Ok(Sealer {
        keys,
        identity: Identity::new(manifest, body),
        ttl_ms: config.resume_ttl.as_millis() as u64,
    })
}

/// The sockets a server runs on.
pub struct Listeners {
    pub grpc: TcpListener,
    pub http: TcpListener,
    /// `--admin-addr`: `/metrics` and the probes move here.
    pub admin: Option<TcpListener>,
}

/// `run` with an admin port.
pub async fn run_on(
    config: Config,
    listeners: Listeners,
    shutdown: impl Future<Output = ()> + Send,
) -> Result<(), ServeError> {
    let Listeners { grpc, http, admin } = listeners;
    let cors = http::cors(&config.cors_origins)?;
    // Before the model loads: a wrong path should fail at once.
    let tls = match &config.tls {
        Some(tls) => Some(Arc::new(tls::Tls::load(tls.files.clone())?)),
        None => None,
    };
    let ModelAndBody {
        model,
        body,
        body_label,
    } = load(&config).await?;
    let mut model_info = ModelInfo::new(&model, &body, &body_label);
    let methods = config.auth.as_ref().map(|a| a.names());
    model_info.auth = match (methods, config.mutual_tls()) {
        (Some(methods), true) => format!("{methods}+mtls"),
        (Some(methods), false) => methods,
        (None, true) => "mtls".to_owned(),
        (None, false) => "none".to_owned(),
    };
    let model_info = Arc::new(model_info);
    info!(
        model = %model.dir().label(),
        hidden = model.hidden_size(),
        runtime = %model.runtime(),
        kernel = %model_info.kernel,
        provenance = %model_info.provenance,
        body = %body_label,
        "model loaded"
    );
    let metrics = Arc::new(metrics::Metrics::new(&model_info));
    let readiness = Arc::new(Readiness::new(config.limits.workers, config.session_water));
    let sealer = Arc::new(sealer(&config, model.manifest(), &body)?);
    let snapshots = match &config.snapshot_store {
        None => None,
        Some(url) => {
            let store = snapshots::SnapshotStore::new(url, config.resume_ttl, Arc::clone(&metrics))
                .map_err(|message| ServeError::SnapshotStore { message })?;
            let store = Arc::new(store);
            Some(snapshots::SnapshotParts {
                batches: snapshots::spawn_writer(Arc::clone(&store), Arc::clone(&sealer)),
                store,
                interval: config.snapshot_interval,
            })
        }
    };
    let (recorder, recorder_thread) = match &config.record {
        Some(record) => {
            info!(dir = %record.dir.display(), consent_required = record.consent_required, "recording sessions");
            let (recorder, thread) = recorder::Recorder::spawn(
                record.clone(),
                Arc::clone(&model_info),
                body.sha256(),
                Arc::clone(&metrics),
            )?;
            (Some(recorder), Some(thread))
        }
        None => (None, None),
    };
    let vmc = match config.vmc_targets.is_empty() {
        true => None,
        false => {
            info!(targets = ?config.vmc_targets, "VMC targets");
            let targets = config.vmc_targets.clone();
            Some(vmc::Vmc::spawn(targets, Arc::clone(&metrics)).await?)
        }
    };
    let (store, mut store_task) = store::spawn(store::StoreParts {
        sealer,
        snapshots,
        limits: config.limits.clone(),
        model: Arc::new(model),
        model_info: Arc::clone(&model_info),
        body: Arc::new(body),
        metrics: Arc::clone(&metrics),
        readiness: Arc::clone(&readiness),
        recorder,
        vmc,
    })?;

    let (stop, stopped) = watch::channel(false);
    let stop_signal = |mut stopped: watch::Receiver<bool>| async move {
        let _ = stopped.wait_for(|stop| *stop).await;
    };
    let admission = |port, max_per_ip, alpn: Option<tls::Alpn>| listener::Admission {
        port,
        max_per_ip,
        tls: tls.clone().zip(alpn),
        handshake_timeout: config
            .tls
            .as_ref()
            .map_or(std::time::Duration::ZERO, |t| t.handshake_timeout),
        metrics: Arc::clone(&metrics),
    };
    let grpc_addr = grpc.local_addr()?;
    let grpc = listener::incoming(
        grpc,
        admission(
            "grpc",
            config.grpc.max_connections_per_ip,
            Some(tls::Alpn::Grpc),
        ),
    );
    let http_addr = http.local_addr()?;
    let http = listener::incoming(
        http,
        admission(
            "http",
            config.http.max_connections_per_ip,
            Some(tls::Alpn::Http),
        ),
    );
    let mut reloadable: Vec<Arc<dyn reload::Reload>> = Vec::new();
    if let Some(tls) = &tls {
        reloadable.push(Arc::clone(tls) as _);
    }
    if let Some(auth) = &config.auth {
        reloadable.push(Arc::clone(auth) as _);
    }
    // Only with something to reload does SIGHUP mean "reload" rather than its default.
    reloadable.retain(|item| !item.paths().is_empty());
    let _reload = (!reloadable.is_empty()).then(|| {
        let watched = reloadable.into_iter().map(reload::Watched::new).collect();
        AbortOnDrop(tokio::spawn(reload::watch(watched)))
    });
    let grpc_server = grpc::server(
        grpc::TrackerService::new(
            store.clone(),
            Arc::clone(&model_info),
            Arc::clone(&readiness),
            config.start_timeout,
            config.auth.clone(),
        ),
        grpc,
        &config.grpc,
        stop_signal(stopped.clone()),
    )?;
    let state = http::AppState {
        store: store.clone(),
        metrics: Arc::clone(&metrics),
        readiness: Arc::clone(&readiness),
        model_info,
        auth: config.auth.clone(),
        ws: ws::WsConfig {
            ping: config.ws_ping,
            start_timeout: config.start_timeout,
            send_timeout: config.ws_send_timeout,
            origins: ws::OriginPolicy::from_list(&config.cors_origins),
        },
    };
    let admin_server = match admin {
        Some(listener) => {
            let addr = listener.local_addr()?;
            info!(%addr, "admin endpoints (/metrics, /healthz, /readyz)");
            // The operator's network: plaintext, no credentials, same per-address bound.
            let connections = listener::incoming(
                listener,
                admission("admin", config.http.max_connections_per_ip, None),
            );
            let app = http::admin_app(state.clone());
            Some(http::server(
                app,
                connections,
                config.http.clone(),
                stop_signal(stopped.clone()),
            ))
        }
        None => None,
    };
    let http_server = http::server(
        http::app(state, cors, admin_server.is_none(), config.web_page),
        http,
        config.http.clone(),
        stop_signal(stopped),
    );
    let mut grpc_task = tokio::spawn(grpc_server);
    let mut http_task = tokio::spawn(http_server);
    let admin_task = admin_server.map(tokio::spawn);
    info!(%grpc_addr, %http_addr, tls = tls.is_some(), "serving");

    tokio::select! {
        _ = shutdown => info!("shutting down: draining sessions"),
        result = &mut grpc_task => warn!(?result, "gRPC server stopped"),
        result = &mut http_task => warn!(?result, "HTTP server stopped"),
        // The store owns every session: without it nothing can be served, so the process
        // ends with an error for its supervisor to restart it rather than look alive.
        result = &mut store_task => {
            let why = match result {
                Ok(()) => "it returned".to_owned(),
                Err(error) => error.to_string(),
            };
            tracing::error!(%why, "the session store stopped");
            readiness.set_draining();
            grpc_task.abort();
            http_task.abort();
            if let Some(task) = admin_task {
                task.abort();
            }
            return Err(ServeError::StoreDied(why));
        }
    }
    readiness.set_draining();
    // The whole shutdown fits in the drain time-out (an orchestrator's grace period is set
    // above it): flushing sessions, then whatever the servers and the store still hold.
    let deadline = tokio::time::Instant::now() + config.drain_timeout;
    if tokio::time::timeout_at(deadline, store.drain())
        .await
        .is_err()
    {
        warn!("drain timed out; closing the remaining sessions");
    }
    let _ = stop.send(true);
    drop(store);
    // Streams still open at the deadline would hold the servers forever.
    let patience = deadline.max(tokio::time::Instant::now() + LAST_WORDS);
    let admin_finished = async {
        if let Some(task) = admin_task {
            finish(task, patience).await;
        }
    };
    tokio::join!(
        finish(grpc_task, patience),
        finish(http_task, patience),
        finish(store_task, patience),
        admin_finished
    );
    // The store (and with it every recording's sender) is gone: the writer closes them all.
    if let Some(thread) = recorder_thread {
        thread.finished(RECORDER_FLUSH).await;
    }
    Ok(())
}

/// Ends a background task when the server it belongs to returns (tests run many in a process).
struct AbortOnDrop(tokio::task::JoinHandle<()>);

impl Drop for AbortOnDrop {
    fn drop(&mut self) {
        self.0.abort();
    }
}

/// What the servers get to close their connections when the drain used all its time.
const LAST_WORDS: std::time::Duration = std::time::Duration::from_millis(250);
/// Longest a shutdown waits for the recorder to put its last recordings on disk.
const RECORDER_FLUSH: std::time::Duration = std::time::Duration::from_secs(2);

async fn finish<T>(mut task: tokio::task::JoinHandle<T>, deadline: tokio::time::Instant) {
    if tokio::time::timeout_at(deadline, &mut task).await.is_err() {
        task.abort();
    }
}

/// The model and its body, off the async runtime: parsing and packing take a while.
async fn load(config: &Config) -> Result<ModelAndBody, ServeError> {
    let args = config.model.clone();
    let opened = tokio::task::spawn_blocking(move || args.open())
        .await
        .map_err(|e| std::io::Error::other(format!("model loading panicked: {e}")))?;
    Ok(opened?)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Not ready from the high-water mark until back at the low one, without flapping between.
    #[test]
    fn readiness_has_hysteresis_between_the_marks() {
        let readiness = Readiness::new(1, SessionWater { high: 4, low: 2 });
        readiness.worker_ready();
        let ready_at = |open: &[usize]| {
            open.iter()
                .map(|&n| {
                    readiness.sessions_changed(n);
                    readiness.is_ready()
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(
            ready_at(&[1, 3, 4, 3, 2, 3, 4, 5]),
            [true, true, false, false, true, true, false, false]
        );
        assert!(readiness
            .not_ready_reason()
            .unwrap()
            .contains("high-water mark 4"));
    }
}

//! The streaming service: gRPC (`hmdposer.v1.PoseTracker`: a stream per session, or many on a
//! `TrackMany` relay) and WebSocket (`/v1/track`) front ends over one session store that
//! batches ready ticks of all sessions into model calls on worker threads. All async code of
//! the crate lives here and in `client`.

pub mod batcher;
pub mod config;
pub mod cpu;
pub mod engine;
pub mod error;
pub mod grpc;
pub mod http;
pub mod metrics;
pub mod proto;
pub mod relay;
pub mod store;
pub mod wire;
pub mod worker;
pub mod ws;

use std::future::Future;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

use tokio::net::TcpListener;
use tokio::sync::watch;
use tonic::transport::server::TcpIncoming;
use tracing::{info, warn};

use crate::body::{BodyModel, BodyModelError};
use crate::model::{Model, ModelError};
pub use config::{Config, LogFormat, RuntimeArg, ServeArgs};
use proto::pose_tracker_server::PoseTrackerServer;

/// Largest client message the gRPC front end decodes. A relay tick for 256 users is ~64 KB;
/// tonic's 4 MB default would let one message of tiny empty entries decode to ~1 GB.
pub const MAX_CLIENT_MESSAGE_BYTES: usize = 256 * 1024;

/// Whether the server should get traffic: a worker completed a real model step and the server
/// is not draining. Feeds `/readyz` and the gRPC health service.
#[derive(Debug)]
pub struct Readiness {
    workers_ready: AtomicUsize,
    draining: AtomicBool,
    changed: watch::Sender<bool>,
}

impl Default for Readiness {
    fn default() -> Self {
        Self::new()
    }
}

impl Readiness {
    pub fn new() -> Self {
        Readiness {
            workers_ready: AtomicUsize::new(0),
            draining: AtomicBool::new(false),
            changed: watch::Sender::new(false),
        }
    }

    pub fn not_ready_reason(&self) -> Option<&'static str> {
        if self.draining.load(Ordering::Acquire) {
            Some("draining")
        } else if self.workers_ready.load(Ordering::Acquire) == 0 {
            Some("no model worker has completed a step yet")
        } else {
            None
        }
    }

    pub fn is_ready(&self) -> bool {
        self.not_ready_reason().is_none()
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
    #[error("loading the model {label}: {source}")]
    Model { label: String, source: ModelError },
    #[error("loading the body model {label}: {source}")]
    Body {
        label: String,
        source: BodyModelError,
    },
    #[error(
        "the model {0} ships no body model: pass --body-model (HMDPOSER_BODY_MODEL), an SMPL-H \
         model.npz or an open body .npz"
    )]
    NoBodyModel(String),
    #[error("binding {addr}: {source}")]
    Bind {
        addr: std::net::SocketAddr,
        source: std::io::Error,
    },
    #[error("{0}")]
    Io(#[from] std::io::Error),
    #[error("gRPC server: {0}")]
    Grpc(#[from] tonic::transport::Error),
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
    let grpc = bind(args.grpc_addr).await?;
    let http = bind(args.http_addr).await?;
    run(config, grpc, http, shutdown_signal()).await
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
    let cors = http::cors(&config.cors_origins)?;
    let (model, body, body_label) = load(&config).await?;
    let model_info = Arc::new(engine::model_info(&model, &body, &body_label));
    info!(
        model = %model.dir().label(),
        hidden = model.hidden_size(),
        runtime = %model.runtime(),
        provenance = %model_info.provenance,
        body = %body_label,
        "model loaded"
    );
    let metrics = Arc::new(metrics::Metrics::new(&model_info));
    let readiness = Arc::new(Readiness::new());
    let (store, store_task) = store::spawn(store::StoreParts {
        limits: config.limits.clone(),
        model: Arc::new(model),
        model_info: Arc::clone(&model_info),
        body: Arc::new(body),
        metrics: Arc::clone(&metrics),
        readiness: Arc::clone(&readiness),
    })?;

    let (health, health_service) = tonic_health::server::health_reporter();
    let mut ready_changes = readiness.changed.subscribe();
    tokio::spawn(async move {
        loop {
            let status = if *ready_changes.borrow_and_update() {
                tonic_health::ServingStatus::Serving
            } else {
                tonic_health::ServingStatus::NotServing
            };
            health.set_service_status("", status).await;
            health
                .set_service_status("hmdposer.v1.PoseTracker", status)
                .await;
            if ready_changes.changed().await.is_err() {
                return;
            }
        }
    });
    // Both reflection versions: grpcurl asks v1 first, ghz and older tools only v1alpha.
    let reflection = || {
        tonic_reflection::server::Builder::configure()
            .register_encoded_file_descriptor_set(proto::FILE_DESCRIPTOR_SET)
            .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
    };
    let reflection_error = |e| std::io::Error::other(format!("reflection descriptors: {e}"));
    let reflection_v1 = reflection().build_v1().map_err(reflection_error)?;
    let reflection_v1alpha = reflection().build_v1alpha().map_err(reflection_error)?;

    let (stop, stopped) = watch::channel(false);
    let stop_signal = |mut stopped: watch::Receiver<bool>| async move {
        let _ = stopped.wait_for(|stop| *stop).await;
    };
    let grpc_addr = grpc.local_addr()?;
    let grpc_server = tonic::transport::Server::builder()
        .add_service(health_service)
        .add_service(reflection_v1)
        .add_service(reflection_v1alpha)
        .add_service(
            PoseTrackerServer::new(grpc::TrackerService::new(
                store.clone(),
                Arc::clone(&model_info),
                Arc::clone(&readiness),
            ))
            .max_decoding_message_size(MAX_CLIENT_MESSAGE_BYTES),
        )
        .serve_with_incoming_shutdown(
            TcpIncoming::from(grpc).with_nodelay(Some(true)),
            stop_signal(stopped.clone()),
        );
    let http_addr = http.local_addr()?;
    let app = http::app(
        http::AppState {
            store: store.clone(),
            metrics,
            readiness: Arc::clone(&readiness),
            model_info,
            ws_ping: config.ws_ping,
        },
        cors,
    );
    let http_server = axum::serve(http, app).with_graceful_shutdown(stop_signal(stopped));
    let mut grpc_task = tokio::spawn(grpc_server);
    let mut http_task = tokio::spawn(async move { http_server.await });
    info!(%grpc_addr, %http_addr, "serving");

    tokio::select! {
        _ = shutdown => info!("shutting down: draining sessions"),
        result = &mut grpc_task => warn!(?result, "gRPC server stopped"),
        result = &mut http_task => warn!(?result, "HTTP server stopped"),
    }
    readiness.set_draining();
    if tokio::time::timeout(config.drain_timeout, store.drain())
        .await
        .is_err()
    {
        warn!("drain timed out; closing the remaining sessions");
    }
    let _ = stop.send(true);
    drop(store);
    // Streams still open after the drain time-out would hold the servers forever.
    finish(grpc_task, config.drain_timeout).await;
    finish(http_task, config.drain_timeout).await;
    finish(store_task, config.drain_timeout).await;
    Ok(())
}

async fn finish<T>(mut task: tokio::task::JoinHandle<T>, patience: std::time::Duration) {
    if tokio::time::timeout(patience, &mut task).await.is_err() {
        task.abort();
    }
}

/// The model (a directory, or the embedded default) and its body model (the given file, or
/// the one the model ships), off the async runtime: parsing and typing the graph takes a while.
async fn load(config: &Config) -> Result<(Model, BodyModel, String), ServeError> {
    let (dir, body_file) = (config.model_dir.clone(), config.body_model.clone());
    let runtime = config.runtime;
    tokio::task::spawn_blocking(move || {
        let model = crate::model::open_model(dir.as_deref(), runtime).map_err(|source| {
            ServeError::Model {
                label: dir
                    .as_ref()
                    .map_or(crate::model::DEFAULT_MODEL_LABEL.to_owned(), |d| {
                        d.display().to_string()
                    }),
                source,
            }
        })?;
        let (body, label) = match &body_file {
            Some(path) => {
                let label = path.display().to_string();
                let body = BodyModel::load(path).map_err(|source| ServeError::Body {
                    label: label.clone(),
                    source,
                })?;
                (body, label)
            }
            None => {
                let label = model
                    .dir()
                    .body_model_path()
                    .map_or_else(|| model.dir().label(), |p| p.display().to_string());
                let body = model
                    .dir()
                    .shipped_body()
                    .map_err(|source| ServeError::Body {
                        label: label.clone(),
                        source,
                    })?
                    .ok_or_else(|| ServeError::NoBodyModel(model.dir().label()))?;
                (body, label)
            }
        };
        Ok((model, body, label))
    })
    .await
    .map_err(|e| std::io::Error::other(format!("model loading panicked: {e}")))?
}

//! The HTTP front end (axum): WebSocket sessions at `/v1/track`, Prometheus `/metrics` (or on
//! the admin port), `/healthz` (the process serves), `/readyz` (every model worker has stepped
//! the model and the server is not draining) and `/v1/model`.

use std::future::Future;
use std::sync::Arc;
use std::time::Duration;

use axum::body::Body;
use axum::extract::Request;
use hyper::body::Incoming;
use hyper_util::rt::{TokioExecutor, TokioIo, TokioTimer};
use hyper_util::server::conn::auto::Builder;
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use tower::ServiceExt;

use axum::extract::{Query, State};
use axum::http::{header, HeaderMap, HeaderValue, Method, StatusCode};
use axum::response::IntoResponse;
use axum::routing::{get, post};
use axum::{Json, Router};
use tower_http::cors::{AllowOrigin, CorsLayer};

use tokio_stream::wrappers::ReceiverStream;
use tokio_stream::StreamExt;

use crate::protocol::ModelInfo;
use crate::service::auth::Authenticator;
use crate::service::listener::Conn;
use crate::service::metrics::Metrics;
use crate::service::store::StoreHandle;
use crate::service::{ws, Readiness};

/// What the HTTP handlers share.
#[derive(Clone)]
pub struct AppState {
    pub store: StoreHandle,
    pub metrics: Arc<Metrics>,
    pub readiness: Arc<Readiness>,
    pub model_info: Arc<ModelInfo>,
    pub ws: ws::WsConfig,
    pub auth: Option<Arc<Authenticator>>,
}

#[derive(Debug, thiserror::Error)]
#[error("--cors-origins: {origin:?} is not a valid origin header value")]
pub struct BadOrigin {
    pub origin: String,
}

/// CORS for browser clients: the listed origins, "*" for any, none for same-origin only.
pub fn cors(origins: &[String]) -> Result<CorsLayer, BadOrigin> {
    let allow = if origins.iter().any(|o| o == "*") {
        AllowOrigin::any()
    } else {
        let values = origins
            .iter()
            .map(|origin| {
                HeaderValue::from_str(origin).map_err(|_| BadOrigin {
                    origin: origin.clone(),
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        AllowOrigin::list(values)
    };
    Ok(CorsLayer::new()
        .allow_origin(allow)
        .allow_methods([Method::GET]))
}

/// Connection-level bounds of the HTTP endpoint.
#[derive(Debug, Clone)]
pub struct HttpLimits {
    /// A client must send its request headers within this (slowloris).
    pub header_read_timeout: Duration,
    /// Most open connections from one IP address; further ones are closed at once.
    pub max_connections_per_ip: usize,
}

/// `app` on `connections` until `shutdown` completes, then until its connections
/// have closed (the caller bounds that). Its own loop rather than `axum::serve`, which sets no
/// header-read time-out, no per-address limit and no TLS.
pub async fn server(
    app: Router,
    mut connections: ReceiverStream<std::io::Result<Conn>>,
    limits: HttpLimits,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    let graceful = GracefulShutdown::new();
    let mut shutdown = std::pin::pin!(shutdown);
    loop {
        let conn = tokio::select! {
            next = connections.next() => match next {
                Some(Ok(conn)) => conn,
                Some(Err(_)) => continue,
                None => break,
            },
            _ = &mut shutdown => break,
        };
        let service = TowerToHyperService::new(
            app.clone()
                .map_request(|request: Request<Incoming>| request.map(Body::new)),
        );
        let mut builder = Builder::new(TokioExecutor::new());
        builder
            .http1()
            .timer(TokioTimer::new())
            .header_read_timeout(limits.header_read_timeout);
        let connection = builder
            .serve_connection_with_upgrades(TokioIo::new(conn), service)
            .into_owned();
        tokio::spawn(graceful.watch(connection));
    }
    // Closes the listening socket.
    drop(connections);
    graceful.shutdown().await;
    Ok(())
}

/// The HTTP port's routes: sessions, the model, the probes, `/metrics` unless an admin port
/// serves it (`admin_app`), and the avatar page unless `--no-web-page`.
pub fn app(state: AppState, cors: CorsLayer, serve_metrics: bool, serve_page: bool) -> Router {
    let mut router = Router::new()
        .route(
            "/v1/track",
            get(ws::track).with_state(ws::WsState {
                store: state.store.clone(),
                config: state.ws.clone(),
                auth: state.auth.clone(),
            }),
        )
        .route("/v1/model", get(model))
        .route("/healthz", get(healthz))
        .route("/readyz", get(readyz));
    if serve_metrics {
        router = router.route("/metrics", get(metrics));
    }
    if serve_page {
        router = router.merge(super::web::routes());
    }
    router.layer(cors).with_state(state)
}

/// The admin port's routes (`--admin-addr`): metrics and the probes, for the operator's
/// network only.
pub fn admin_app(state: AppState) -> Router {
    Router::new()
        .route("/metrics", get(metrics))
        .route("/healthz", get(healthz))
        .route("/readyz", get(readyz))
        .route("/admin/drain", post(cordon).delete(uncordon))
        .with_state(state)
}

/// `?migrate=true` on `POST /admin/drain`.
#[derive(Debug, Default, serde::Deserialize)]
struct DrainQuery {
    #[serde(default)]
    migrate: bool,
}

/// `POST /admin/drain`: admit no new sessions (they are refused as shutting down, so clients
/// retry elsewhere) and report not ready; open sessions go on until their clients end them,
/// or, with `?migrate=true`, are handed over to the other replicas at once (`migrate`).
async fn cordon(
    State(app): State<AppState>,
    Query(query): Query<DrainQuery>,
) -> axum::response::Response {
    app.readiness.set_cordoned(true);
    tracing::warn!("cordoned by POST /admin/drain: admitting no new sessions");
    if !query.migrate {
        let open = app.metrics.sessions_live.get();
        return format!("draining: no new sessions; {open} open\n").into_response();
    }
    match app.store.hand_over().await {
        Some(open) => {
            tracing::warn!(sessions = open, "handing every session over (migrate)");
            format!("draining: no new sessions; {open} open sessions handed over\n").into_response()
        }
        None => (
            StatusCode::CONFLICT,
            "cordoned, but sessions cannot migrate: other replicas cannot read this server's \
             resume tokens without a shared --session-key-file\n",
        )
            .into_response(),
    }
}

/// `DELETE /admin/drain`: admit sessions again.
async fn uncordon(State(app): State<AppState>) -> impl IntoResponse {
    app.readiness.set_cordoned(false);
    tracing::info!("uncordoned by DELETE /admin/drain");
    "admitting sessions\n"
}

async fn metrics(State(app): State<AppState>) -> impl IntoResponse {
    (
        [(
            header::CONTENT_TYPE,
            "application/openmetrics-text; version=1.0.0; charset=utf-8",
        )],
        app.metrics.render(),
    )
}

/// Liveness: the store's loop answers within a second and no model call has hung.
async fn healthz(State(app): State<AppState>) -> impl IntoResponse {
    match app.store.health(Duration::from_secs(1)).await {
        None => (
            StatusCode::SERVICE_UNAVAILABLE,
            "unhealthy: the session store does not answer\n".to_owned(),
        ),
        Some(health) if !health.stuck_workers.is_empty() => (
            StatusCode::SERVICE_UNAVAILABLE,
            format!(
                "unhealthy: model workers {:?} have been in one call for over {} s\n",
                health.stuck_workers,
                crate::service::store::STUCK_AFTER.as_secs()
            ),
        ),
        Some(_) => (StatusCode::OK, "ok\n".to_owned()),
    }
}

async fn readyz(State(app): State<AppState>) -> impl IntoResponse {
    match app.readiness.not_ready_reason() {
        None => (StatusCode::OK, "ready\n".to_owned()),
        Some(reason) => (
            StatusCode::SERVICE_UNAVAILABLE,
            format!("not ready: {reason}\n"),
        ),
    }
}

async fn model(State(app): State<AppState>, headers: HeaderMap) -> axum::response::Response {
    if let Err(refused) = ws::authenticate(app.auth.as_deref(), &headers) {
        return refused;
    }
    Json((*app.model_info).clone()).into_response()
}

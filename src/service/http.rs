//! The HTTP front end (axum): WebSocket sessions at `/v1/track`, Prometheus `/metrics`,
//! `/healthz` (the process serves), `/readyz` (every model worker has stepped the model and the
//! server is not draining) and `/v1/model`.

use std::future::Future;
use std::sync::Arc;
use std::time::Duration;

use axum::extract::State;
use axum::http::{header, HeaderValue, Method, StatusCode};
use axum::response::IntoResponse;
use axum::routing::get;
use axum::{Json, Router};
use tower_http::cors::{AllowOrigin, CorsLayer};

use tokio::net::TcpListener;

use crate::protocol::ModelInfo;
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
    pub ws_ping: Duration,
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

/// The HTTP server on `listener` until `shutdown` completes.
pub fn server(
    state: AppState,
    cors: CorsLayer,
    listener: TcpListener,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> impl Future<Output = std::io::Result<()>> + Send {
    let app = app(state, cors);
    async move {
        axum::serve(listener, app)
            .with_graceful_shutdown(shutdown)
            .await
    }
}

pub fn app(state: AppState, cors: CorsLayer) -> Router {
    Router::new()
        .route(
            "/v1/track",
            get(ws::track).with_state(ws::WsState {
                store: state.store.clone(),
                ping: state.ws_ping,
            }),
        )
        .route("/v1/model", get(model))
        .route("/metrics", get(metrics))
        .route("/healthz", get(|| async { "ok\n" }))
        .route("/readyz", get(readyz))
        .layer(cors)
        .with_state(state)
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

async fn readyz(State(app): State<AppState>) -> impl IntoResponse {
    match app.readiness.not_ready_reason() {
        None => (StatusCode::OK, "ready\n".to_owned()),
        Some(reason) => (
            StatusCode::SERVICE_UNAVAILABLE,
            format!("not ready: {reason}\n"),
        ),
    }
}

async fn model(State(app): State<AppState>) -> Json<ModelInfo> {
    Json((*app.model_info).clone())
}

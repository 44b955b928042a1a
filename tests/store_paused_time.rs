//! The session store on its own, under tokio's paused clock: idle reaping happens exactly at the
//! time-out (not before), a reaped session that then also disconnects is freed once, and the
//! session limit refuses with the overload error. No sockets: the store's handle is the API
//! both front ends use.

use std::sync::Arc;
use std::time::Duration;

use crate::server_support::*;
use hmdposer::body::BodyModel;
use hmdposer::model::Model;
use hmdposer::protocol::error::ServiceError;
use hmdposer::protocol::snapshot::{Identity, Sealer, SessionKeys};
use hmdposer::protocol::{Closing, Inbound, ModelInfo, NoticeKind, Outbound};
use hmdposer::service::metrics::{Metrics, Reason};
use hmdposer::service::store::{self, StoreHandle, StoreParts, OUTBOUND_CAPACITY};
use hmdposer::service::Readiness;
use tokio::sync::mpsc;

const IDLE: Duration = Duration::from_secs(30);

fn spawn_store(max_sessions: usize) -> (StoreHandle, Arc<Metrics>) {
    let model = Model::load(model_dir()).expect("fixture model loads");
    let body = BodyModel::load(body_model()).expect("fixture body loads");
    let model_info = Arc::new(ModelInfo::new(&model, &body, "smplh_model.npz"));
    let metrics = Arc::new(Metrics::new(&model_info));
    let mut limits = limits();
    limits.idle_timeout = IDLE;
    limits.max_sessions = max_sessions;
    let (handle, _task) = store::spawn(StoreParts {
        sealer: Arc::new(Sealer {
            keys: SessionKeys::random(),
            identity: Identity::new(model.manifest(), &body),
            ttl_ms: 60_000,
        }),
        snapshots: None,
        limits,
        model: Arc::new(model),
        model_info,
        body: Arc::new(body),
        metrics: Arc::clone(&metrics),
        readiness: Arc::new(Readiness::new(1, hmdposer::service::SessionWater::NEVER)),
        recorder: None,
        vmc: None,
    })
    .expect("store starts");
    (handle, metrics)
}

async fn open(store: &StoreHandle) -> (store::SessionId, mpsc::Receiver<Outbound>) {
    let (out, mut received) = mpsc::channel(OUTBOUND_CAPACITY);
    let id = store
        .open(None, start_params(), out)
        .await
        .expect("session opens");
    assert!(matches!(received.recv().await, Some(Outbound::Accepted(_))));
    (id, received)
}

#[tokio::test(start_paused = true)]
async fn idle_sessions_are_reaped_at_the_time_out_and_freed_once() {
    let (store, metrics) = spawn_store(8);
    let (id, mut out) = open(&store).await;
    for frame in frames_90hz(3) {
        store.forward(id, Ok(Inbound::Frame(Box::new(frame)))).await;
    }
    let started = tokio::time::Instant::now();

    // Poses of the three frames may arrive; the idle notice must not before the time-out.
    let notice = loop {
        match out
            .recv()
            .await
            .expect("the store closes the session itself")
        {
            Outbound::Pose(_) | Outbound::Notice(NoticeKind::Scenario, _) => continue,
            Outbound::Notice(kind, _) => break kind,
            other => panic!("unexpected {other:?}"),
        }
    };
    let waited = started.elapsed();
    assert_eq!(notice, NoticeKind::IdleTimeout);
    assert!(
        waited >= IDLE,
        "reaped after {waited:?}, before the {IDLE:?} time-out"
    );
    assert!(waited <= IDLE + IDLE / 2, "reaped only after {waited:?}");
    assert!(matches!(
        out.recv().await,
        Some(Outbound::Close(Closing::Normal(_)))
    ));
    assert!(out.recv().await.is_none(), "nothing after the close");

    // The front end noticing the closed stream reports a disconnect: must not free it twice.
    store.disconnected(id);
    tokio::time::sleep(Duration::from_millis(10)).await;
    assert_eq!(metrics.sessions_live.get(), 0);
    let closed = |reason: &str| {
        metrics
            .sessions_closed
            .get_or_create(&Reason::of(reason))
            .get()
    };
    assert_eq!(closed("idle_timeout"), 1);
    assert_eq!(closed("disconnected"), 0);
}

#[tokio::test(start_paused = true)]
async fn a_session_with_frames_is_not_reaped() {
    let (store, _metrics) = spawn_store(8);
    let (id, mut out) = open(&store).await;
    // A frame every 10 s of paused time, for 100 s: three times the time-out, never idle.
    for frame in frames_90hz(11) {
        store.forward(id, Ok(Inbound::Frame(Box::new(frame)))).await;
        tokio::time::sleep(IDLE / 3).await;
        while let Ok(message) = out.try_recv() {
            assert!(
                matches!(
                    message,
                    Outbound::Pose(_) | Outbound::Notice(NoticeKind::Scenario, _)
                ),
                "{message:?}"
            );
        }
    }
}

#[tokio::test(start_paused = true)]
async fn the_session_limit_refuses_with_overload_until_one_closes() {
    let (store, metrics) = spawn_store(2);
    let (first, _out1) = open(&store).await;
    let (_second, _out2) = open(&store).await;
    let (out, _refused) = mpsc::channel(OUTBOUND_CAPACITY);
    let refusal = store.open(None, start_params(), out).await.unwrap_err();
    assert!(
        matches!(refusal, ServiceError::Overloaded(_)),
        "{refusal:?}"
    );
    assert_eq!(refusal.to_status().code(), tonic::Code::ResourceExhausted);
    let refused = metrics
        .sessions_refused
        .get_or_create(&Reason::of("overloaded"))
        .get();
    assert_eq!(refused, 1);

    store.disconnected(first);
    let (_third, _out3) = open(&store).await;
    assert_eq!(metrics.sessions_live.get(), 2);
}

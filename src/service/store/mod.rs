//! The session store: one tokio task owns every live session, the ready queue and the idle
//! workers. Front ends talk to it through a cloneable `StoreHandle` (commands with oneshot
//! replies); model workers report back on their event channel (`worker::Event`). Owning
//! everything in one task is what makes the rules simple: a session is freed in exactly one
//! place (`retire`), a session's messages leave in the order they are produced, and a session
//! is never in two batches.

use std::sync::Arc;

use tokio::sync::{mpsc, oneshot};
use tokio::time::Instant;

use crate::body::BodyModel;
use crate::calibration::Calibration;
use crate::frame::Frame;
use crate::model::Model;
use crate::protocol::error::ServiceError;
use crate::protocol::snapshot::{ResumeError, Sealer};
use crate::protocol::{Inbound, ModelInfo, StartParams};
use crate::service::auth::Tenant;
use crate::service::config::Limits;
use crate::service::metrics::Metrics;
use crate::service::snapshots::{SnapshotParts, SnapshotStore};
use crate::service::Readiness;

/// Messages a session may have queued for its client before it counts as a slow consumer.
pub const OUTBOUND_CAPACITY: usize = 512;
/// Commands queued from front ends before they wait (backpressure onto the sockets).
const COMMAND_CAPACITY: usize = 1024;

pub use crate::service::session_id::SessionId;

/// Requests from the front ends.
#[derive(Debug)]
pub enum Command {
    Open {
        params: Box<StartParams>,
        out: Outlet,
        /// Whose session it is, when the server authenticates (its quota applies).
        tenant: Option<Arc<Tenant>>,
        reply: oneshot::Sender<Result<SessionId, ServiceError>>,
    },
    Frame {
        id: SessionId,
        frame: Box<Frame>,
        received: Instant,
    },
    Calibrate {
        id: SessionId,
        calibration: Calibration,
    },
    /// The client wants a resume token (a `checkpoint` notice).
    Checkpoint { id: SessionId },
    /// A client message the front end could not use; reported to the client in order.
    Reject { id: SessionId, error: ServiceError },
    /// The client finished: flush complete ticks, then close (with `error`, when the client's
    /// stream broke on a message that cannot be skipped).
    End {
        id: SessionId,
        error: Option<ServiceError>,
    },
    /// The client is gone: free the session now.
    Disconnected { id: SessionId },
    /// Shutting down: notify every session, flush, close; `done` fires when none is left.
    Drain { done: oneshot::Sender<()> },
    /// Hand every open session over (flush, `migrate`, close) without shutting down; the
    /// reply is how many there were, or None when tokens cannot resume elsewhere.
    HandOver {
        reply: oneshot::Sender<Option<usize>>,
    },
    /// Liveness: the store answers while its loop turns, with what it knows of the workers.
    Health { reply: oneshot::Sender<Health> },
}

/// What `/healthz` reports, from the store's loop.
#[derive(Debug, Clone, PartialEq)]
pub struct Health {
    /// Workers whose current model call has run longer than `STUCK_AFTER`.
    pub stuck_workers: Vec<usize>,
    /// Workers that could not start or whose thread is gone.
    pub failed_workers: usize,
    pub workers: usize,
}

/// A model call this long is not slow but hung (a batch takes milliseconds).
pub const STUCK_AFTER: std::time::Duration = std::time::Duration::from_secs(30);

/// The front ends' way into the store.
#[derive(Clone)]
pub struct StoreHandle {
    /// Where a `resume_id` is looked up (`--snapshot-store`).
    snapshot_store: Option<Arc<SnapshotStore>>,
    commands: mpsc::Sender<Command>,
    // Unbounded so that a disconnect can be reported from `Drop` and is never lost.
    control: mpsc::UnboundedSender<Command>,
}

impl StoreHandle {
    /// Opens a session of `tenant` (None: the server does not authenticate);
    /// `Outbound::Accepted` is the first message on `out`.
    pub async fn open(
        &self,
        tenant: Option<Arc<Tenant>>,
        mut params: StartParams,
        out: impl Into<Outlet>,
    ) -> Result<SessionId, ServiceError> {
        if let (None, Some(id)) = (&params.resume_token, &params.resume_id) {
            // Read here, on the connection's task: the store's loop never waits for Redis.
            let token = match &self.snapshot_store {
                Some(store) => store.token_for(id).await,
                None => Err(ResumeError::StoreUnavailable(
                    "this server has no --snapshot-store".into(),
                )),
            };
            params.resume_token = Some(token.map_err(ServiceError::ResumeRefused)?);
        }
        let (reply, answer) = oneshot::channel();
        let stopped = || ServiceError::ShuttingDown;
        let out = out.into();
        self.commands
            .send(Command::Open {
                params: Box::new(params),
                out,
                tenant,
                reply,
            })
            .await
            .map_err(|_| stopped())?;
        answer.await.map_err(|_| stopped())?
    }

    /// Forwards one decoded (or undecodable) client message of session `id`, in order.
    pub async fn forward(&self, id: SessionId, message: Result<Inbound, ServiceError>) {
        let command = match message {
            Ok(Inbound::Frame(frame)) => Command::Frame {
                id,
                frame,
                received: Instant::now(),
            },
            Ok(Inbound::End) => Command::End { id, error: None },
            Ok(Inbound::Calibrate(calibration)) => Command::Calibrate { id, calibration },
            Ok(Inbound::Checkpoint) => Command::Checkpoint { id },
            Ok(Inbound::Start(_)) => Command::Reject {
                id,
                error: ServiceError::invalid_message("the session is already started"),
            },
            Err(error) => Command::Reject { id, error },
        };
        // A closed store means shutdown; the session's output stream ends on its own.
        let _ = self.commands.send(command).await;
    }

    /// The client's stream broke on `error` (a message too large or unreadable): the poses
    /// already owed are sent, then the session closes with the error.
    pub async fn end_with(&self, id: SessionId, error: ServiceError) {
        let _ = self
            .commands
            .send(Command::End {
                id,
                error: Some(error),
            })
            .await;
    }

    pub fn disconnected(&self, id: SessionId) {
        let _ = self.control.send(Command::Disconnected { id });
    }

    /// A guard that reports the session disconnected when dropped (a cancelled or finished
    /// front end); harmless after the session already closed.
    pub fn guard(&self, id: SessionId) -> SessionGuard {
        SessionGuard {
            id,
            store: self.clone(),
        }
    }

    /// The store's health, or `None` when its loop does not answer within `patience`.
    pub async fn health(&self, patience: std::time::Duration) -> Option<Health> {
        let (reply, answer) = oneshot::channel();
        self.control.send(Command::Health { reply }).ok()?;
        tokio::time::timeout(patience, answer).await.ok()?.ok()
    }

    /// Moves every open session to another replica (`Command::HandOver`).
    pub async fn hand_over(&self) -> Option<usize> {
        let (reply, answer) = oneshot::channel();
        self.control.send(Command::HandOver { reply }).ok()?;
        answer.await.ok().flatten()
    }

    /// Drains every session; returns when none is left (or the store has stopped).
    pub async fn drain(&self) {
        let (done, finished) = oneshot::channel();
        if self.control.send(Command::Drain { done }).is_ok() {
            let _ = finished.await;
        }
    }
}

pub struct SessionGuard {
    id: SessionId,
    store: StoreHandle,
}

impl Drop for SessionGuard {
    fn drop(&mut self) {
        self.store.disconnected(self.id);
    }
}

/// Everything the store needs to run.
pub struct StoreParts {
    /// Seals snapshots into resume tokens and opens them.
    pub sealer: Arc<Sealer>,
    /// `--snapshot-store`: where every session's snapshot is written each interval.
    pub snapshots: Option<SnapshotParts>,
    pub limits: Limits,
    pub model: Arc<Model>,
    pub model_info: Arc<ModelInfo>,
    pub body: Arc<BodyModel>,
    pub metrics: Arc<Metrics>,
    pub readiness: Arc<Readiness>,
    /// `--record-dir`: the session recorder.
    pub recorder: Option<crate::service::recorder::Recorder>,
    /// `--vmc-target`: the VMC sender; None: the server has no targets.
    pub vmc: Option<crate::service::vmc::Vmc>,
}

mod actor;
mod outlet;
pub use actor::spawn;
pub use outlet::{Outlet, RelayMessage, RelayOutlet, RelayQueue, RelayReceiver, Undeliverable};

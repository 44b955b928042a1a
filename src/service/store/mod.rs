//! The session store: one tokio task owns every live session, the ready queue and the idle
//! workers. Front ends talk to it through a cloneable `StoreHandle` (commands with oneshot
//! replies); model workers report back on an event channel. Owning everything in one task is
//! what makes the rules simple: a session is freed in exactly one place (`retire`), a session's
//! messages leave in the order they are produced, and a session is never in two batches.

use std::fmt;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

use tokio::sync::{mpsc, oneshot};
use tokio::time::Instant;

use crate::body::BodyModel;
use crate::calibration::Calibration;
use crate::frame::Frame;
use crate::model::Model;
use crate::service::config::Limits;
use crate::service::error::ServiceError;
use crate::service::metrics::Metrics;
use crate::service::wire::{Inbound, ModelInfo, Outbound, StartParams};
use crate::service::worker::JobDone;
use crate::service::Readiness;

/// Messages a session may have queued for its client before it counts as a slow consumer.
pub const OUTBOUND_CAPACITY: usize = 512;
/// Commands queued from front ends before they wait (backpressure onto the sockets).
const COMMAND_CAPACITY: usize = 1024;
/// Messages a relay stream (many sessions) may have queued for its client before its sessions
/// count as slow consumers: a second of 60 Hz poses for 256 sessions.
pub const RELAY_OUTBOUND_CAPACITY: usize = 16_384;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SessionId(pub u64);

impl fmt::Display for SessionId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "s{:06}", self.0)
    }
}

/// Where a session's messages go: a stream of its own (gRPC `Track`, a WebSocket), or one
/// channel of a relay stream shared with other sessions (gRPC `TrackMany`).
#[derive(Debug)]
pub enum Outlet {
    Own(mpsc::Sender<Outbound>),
    Relay(RelayOutlet),
}

impl From<mpsc::Sender<Outbound>> for Outlet {
    fn from(sender: mpsc::Sender<Outbound>) -> Self {
        Outlet::Own(sender)
    }
}

/// Why a message could not be queued for the client.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Undeliverable {
    /// The client's stream is gone.
    Gone,
    /// The client reads too slowly: this many messages wait (room stays for the final `Close`).
    Full(usize),
}

impl Outlet {
    /// Queues `message`, keeping room for the final `Close`.
    pub fn send(&self, message: Outbound) -> Result<(), Undeliverable> {
        match self {
            Outlet::Own(out) => {
                if out.capacity() <= 1 {
                    return Err(if out.is_closed() {
                        Undeliverable::Gone
                    } else {
                        Undeliverable::Full(OUTBOUND_CAPACITY)
                    });
                }
                out.try_send(message).map_err(|_| Undeliverable::Gone)
            }
            Outlet::Relay(relay) => relay.send(message, false),
        }
    }

    /// Queues the session's last message (into the room `send` kept free).
    pub fn close(&self, message: Outbound) {
        let _ = match self {
            Outlet::Own(out) => out.try_send(message).map_err(|_| Undeliverable::Gone),
            Outlet::Relay(relay) => relay.send(message, true),
        };
    }
}

/// A message for one channel of a relay stream.
#[derive(Debug)]
pub struct RelayMessage {
    pub channel: u32,
    pub message: Outbound,
}

/// The messages of every session of one relay stream, in one queue; `queued` counts what the
/// stream has not yet taken, so the relay is bounded like a stream of its own.
#[derive(Debug, Clone)]
pub struct RelayQueue {
    pub sender: mpsc::UnboundedSender<RelayMessage>,
    pub queued: Arc<AtomicUsize>,
}

impl RelayQueue {
    /// A queue and the receiving end its stream drains (subtracting from `queued` what it
    /// took).
    pub fn new() -> (RelayQueue, mpsc::UnboundedReceiver<RelayMessage>) {
        let (sender, receiver) = mpsc::unbounded_channel();
        let queue = RelayQueue {
            sender,
            queued: Arc::new(AtomicUsize::new(0)),
        };
        (queue, receiver)
    }

    /// Queues a message outside any session (a refused `start`, a message for no session).
    pub fn send(&self, channel: u32, message: Outbound) -> Result<(), Undeliverable> {
        self.queued.fetch_add(1, Ordering::AcqRel);
        self.sender
            .send(RelayMessage { channel, message })
            .map_err(|_| Undeliverable::Gone)
    }
}

/// One session's channel of a relay stream. Dropping it (the store freed the session) marks
/// the channel free, so the relay front end opens a new session on its next `start`.
#[derive(Debug)]
pub struct RelayOutlet {
    pub channel: u32,
    pub queue: RelayQueue,
    pub closed: Arc<AtomicBool>,
}

impl RelayOutlet {
    fn send(&self, message: Outbound, last: bool) -> Result<(), Undeliverable> {
        if self.queue.sender.is_closed() {
            return Err(Undeliverable::Gone);
        }
        if !last && self.queue.queued.load(Ordering::Acquire) >= RELAY_OUTBOUND_CAPACITY {
            return Err(Undeliverable::Full(RELAY_OUTBOUND_CAPACITY));
        }
        self.queue.send(self.channel, message)
    }
}

impl Drop for RelayOutlet {
    fn drop(&mut self) {
        self.closed.store(true, Ordering::Release);
    }
}

/// Requests from the front ends.
#[derive(Debug)]
pub enum Command {
    Open {
        params: StartParams,
        out: Outlet,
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
    /// A client message the front end could not use; reported to the client in order.
    Reject { id: SessionId, error: ServiceError },
    /// The client finished: flush complete ticks, then close.
    End { id: SessionId },
    /// The client is gone: free the session now.
    Disconnected { id: SessionId },
    /// Shutting down: notify every session, flush, close; `done` fires when none is left.
    Drain { done: oneshot::Sender<()> },
}

/// Reports from the model workers.
#[derive(Debug)]
pub enum Event {
    WorkerReady(usize),
    WorkerFailed(usize, String),
    JobDone(Box<JobDone>),
}

/// The front ends' way into the store.
#[derive(Clone)]
pub struct StoreHandle {
    commands: mpsc::Sender<Command>,
    // Unbounded so that a disconnect can be reported from `Drop` and is never lost.
    control: mpsc::UnboundedSender<Command>,
}

impl StoreHandle {
    /// Opens a session; `Outbound::Accepted` is the first message on `out`.
    pub async fn open(
        &self,
        params: StartParams,
        out: impl Into<Outlet>,
    ) -> Result<SessionId, ServiceError> {
        let (reply, answer) = oneshot::channel();
        let stopped = || ServiceError::ShuttingDown;
        let out = out.into();
        self.commands
            .send(Command::Open { params, out, reply })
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
            Ok(Inbound::End) => Command::End { id },
            Ok(Inbound::Calibrate(calibration)) => Command::Calibrate { id, calibration },
            Ok(Inbound::Start(_)) => Command::Reject {
                id,
                error: ServiceError::invalid_message("the session is already started"),
            },
            Err(error) => Command::Reject { id, error },
        };
        // A closed store means shutdown; the session's output stream ends on its own.
        let _ = self.commands.send(command).await;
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
    pub limits: Limits,
    pub model: Arc<Model>,
    pub model_info: Arc<ModelInfo>,
    pub body: Arc<BodyModel>,
    pub metrics: Arc<Metrics>,
    pub readiness: Arc<Readiness>,
}

mod actor;
pub use actor::spawn;

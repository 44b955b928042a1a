//! The gRPC relay front end (`TrackMany`): many sessions over one stream, one per client-chosen
//! channel, for backends that forward many users. It adapts the same session store as `Track`;
//! the gain is fewer, larger messages: one per device tick in, one per model call out.

use std::collections::HashMap;
use std::pin::Pin;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

use futures_util::Stream;
use tokio::sync::Notify;
use tonic::{Status, Streaming};

use crate::protocol::error::ServiceError;
use crate::protocol::proto as pb;
use crate::protocol::{self, Closing, Inbound, Outbound};
use crate::service::auth::Tenant;
use crate::service::store::{
    Outlet, RelayMessage, RelayOutlet, RelayQueue, RelayReceiver, SessionId, StoreHandle,
    Undeliverable,
};
use crate::service::Readiness;

/// Most channel messages packed into one `RelayServerMessage`, and most a client may send in
/// one `RelayClientMessage` (a tick of every user of a large room).
const MAX_PACKED: usize = 1024;

/// Most sessions one `TrackMany` stream may hold open: a relay backend serves a room, and one
/// stream must not take every session slot of the server.
pub const MAX_CHANNELS_PER_STREAM: usize = 256;

pub type RelayStream = Pin<Box<dyn Stream<Item = Result<pb::RelayServerMessage, Status>> + Send>>;

/// A channel's session, and whether the store has freed it (set when its outlet drops).
struct Channel {
    session: SessionId,
    closed: Arc<AtomicBool>,
}

impl Channel {
    fn open_session(&self) -> Option<SessionId> {
        (!self.closed.load(Ordering::Acquire)).then_some(self.session)
    }
}

/// The relay's channels, shared by its reader and by the guard that frees every session when
/// the response stream is dropped (the client went away).
#[derive(Clone, Default)]
struct Channels(Arc<Mutex<HashMap<u32, Channel>>>);

impl Channels {
    fn open_session(&self, channel: u32) -> Option<SessionId> {
        let channels = self.0.lock().expect("relay channel map poisoned");
        channels.get(&channel).and_then(Channel::open_session)
    }

    /// Also forgets the closed channels, so a client cycling through channel numbers cannot
    /// grow the map beyond its open sessions.
    fn insert(&self, channel: u32, entry: Channel) {
        let mut channels = self.0.lock().expect("relay channel map poisoned");
        channels.retain(|_, c| c.open_session().is_some());
        channels.insert(channel, entry);
    }

    fn open_sessions(&self) -> Vec<SessionId> {
        let channels = self.0.lock().expect("relay channel map poisoned");
        channels
            .values()
            .filter_map(Channel::open_session)
            .collect()
    }

    /// Frees every open session at once (no flush): the client is gone or cut off.
    fn disconnect_all(&self, store: &StoreHandle) {
        for id in self.open_sessions() {
            store.disconnected(id);
        }
    }
}

struct RelayGuard {
    store: StoreHandle,
    channels: Channels,
}

impl Drop for RelayGuard {
    fn drop(&mut self) {
        self.channels.disconnect_all(&self.store);
    }
}

/// Starts serving one `TrackMany` stream: a task reads the client's messages, and the returned
/// stream carries every channel's messages back.
pub fn serve(
    store: StoreHandle,
    readiness: Arc<Readiness>,
    tenant: Option<Arc<Tenant>>,
    inbound: Streaming<pb::RelayClientMessage>,
) -> RelayStream {
    let (queue, outbound) = RelayQueue::new();
    let channels = Channels::default();
    let guard = RelayGuard {
        store: store.clone(),
        channels: channels.clone(),
    };
    let aborted = Arc::new(Abort::default());
    let reader = Reader {
        store,
        queue: queue.clone(),
        channels,
        aborted: Arc::clone(&aborted),
        tenant,
    };
    tokio::spawn(reader.run(inbound, readiness));
    Box::pin(relay_stream(outbound, guard, aborted))
}

struct Reader {
    store: StoreHandle,
    /// The reader's own sender keeps the stream open while the client may still open sessions.
    queue: RelayQueue,
    channels: Channels,
    /// Told when the reader gives up on the client: the response stream then ends at once,
    /// dropping what it still queues, instead of holding it for a client that does not read.
    aborted: Arc<Abort>,
    /// The stream's tenant: every channel's session is theirs.
    tenant: Option<Arc<Tenant>>,
}

/// How a reader that gave up ends the response stream.
#[derive(Default)]
struct Abort {
    notify: Notify,
    status: Mutex<Option<Status>>,
}

impl Reader {
    /// Forwards the client's messages channel by channel. A half-close ends every session like
    /// `End`; a broken stream frees them; draining stops reading, so the stream ends once the
    /// store has flushed and closed every session.
    async fn run(self, mut inbound: Streaming<pb::RelayClientMessage>, readiness: Arc<Readiness>) {
        let draining = readiness.draining();
        tokio::pin!(draining);
        loop {
            let next = tokio::select! {
                next = inbound.message() => next,
                _ = &mut draining => return,
            };
            match next {
                Ok(Some(relayed)) if relayed.messages.len() > MAX_PACKED => {
                    tracing::debug!(entries = relayed.messages.len(), "relay message too long");
                    return self.abort(Status::resource_exhausted(format!(
                        "{} channel messages in one RelayClientMessage; at most {MAX_PACKED}",
                        relayed.messages.len()
                    )));
                }
                Ok(Some(relayed)) => {
                    for message in relayed.messages {
                        if self.on_message(message).await.is_err() {
                            // The client sends but does not read: its answers have filled
                            // the relay's bound. Free everything rather than queue more.
                            tracing::debug!("relay client does not read its answers");
                            return self.abort(Status::resource_exhausted(
                                "the client does not read its answers",
                            ));
                        }
                    }
                }
                Ok(None) => {
                    for id in self.channels.open_sessions() {
                        self.store.forward(id, Ok(Inbound::End)).await;
                    }
                    return;
                }
                Err(status) => {
                    tracing::debug!(%status, "relay stream broke");
                    return self.channels.disconnect_all(&self.store);
                }
            }
        }
    }

    /// Frees every session and ends the response stream with `status`.
    fn abort(&self, status: Status) {
        self.channels.disconnect_all(&self.store);
        *self
            .aborted
            .status
            .lock()
            .unwrap_or_else(|e| e.into_inner()) = Some(status);
        self.aborted.notify.notify_one();
    }

    /// Err when an answer of the relay's own could not be queued (the stream is full or gone).
    async fn on_message(&self, relayed: pb::ChannelClientMessage) -> Result<(), Undeliverable> {
        let channel = relayed.channel;
        let is_start = matches!(
            relayed.message.as_deref(),
            Some(pb::ClientMessage {
                message: Some(pb::client_message::Message::Start(_))
            })
        );
        let message = match relayed.message {
            Some(message) => protocol::inbound_from_proto(*message),
            None => Err(ServiceError::invalid_message(
                "a channel message without a message",
            )),
        };
        if let Some(id) = self.channels.open_session(channel) {
            // Including a second `start`, which the store refuses as for `Track`.
            self.store.forward(id, message).await;
            return Ok(());
        }
        match message {
            Ok(Inbound::Start(params)) => self.open(channel, params).await,
            Ok(_) => {
                let error = ServiceError::invalid_message(format!(
                    "channel {channel} has no open session: send start first"
                ));
                self.queue.send(channel, Outbound::Error(error))
            }
            // A refused `start` ends the channel's attempt, as it ends a `Track` call.
            Err(error) if is_start => self
                .queue
                .send(channel, Outbound::Close(Closing::Error(error))),
            Err(error) => self.queue.send(channel, Outbound::Error(error)),
        }
    }

    async fn open(&self, channel: u32, params: protocol::StartParams) -> Result<(), Undeliverable> {
        let open = self.channels.open_sessions().len();
        if open >= MAX_CHANNELS_PER_STREAM {
            let error = ServiceError::Overloaded(format!(
                "{open} sessions open on this TrackMany stream, the maximum; open another stream"
            ));
            return self
                .queue
                .send(channel, Outbound::Close(Closing::Error(error)));
        }
        let closed = Arc::new(AtomicBool::new(false));
        let outlet = Outlet::Relay(RelayOutlet {
            channel,
            queue: self.queue.clone(),
            closed: Arc::clone(&closed),
        });
        match self.store.open(self.tenant.clone(), params, outlet).await {
            Ok(session) => {
                self.channels.insert(channel, Channel { session, closed });
                Ok(())
            }
            Err(error) => self
                .queue
                .send(channel, Outbound::Close(Closing::Error(error))),
        }
    }
}

/// Every channel's messages, as many as are queued packed into one `RelayServerMessage`. It
/// ends when every sender is gone: the reader (the client half-closed, or draining) and every
/// session's outlet.
fn relay_stream(
    outbound: RelayReceiver,
    guard: RelayGuard,
    aborted: Arc<Abort>,
) -> impl Stream<Item = Result<pb::RelayServerMessage, Status>> + Send {
    let state = Some((outbound, guard, Vec::with_capacity(64)));
    futures_util::stream::unfold(state, move |state| {
        let aborted = Arc::clone(&aborted);
        async move {
            let (mut outbound, guard, mut taken) = state?;
            tokio::select! {
                biased;
                _ = aborted.notify.notified() => {
                    let status = aborted.status.lock().unwrap_or_else(|e| e.into_inner()).take();
                    let status = status.unwrap_or_else(|| Status::aborted("relay stream aborted"));
                    // Dropping the queue here frees what the client never read.
                    drop((outbound, guard, taken));
                    Some((Err(status), None))
                }
                n = outbound.recv_many(&mut taken, MAX_PACKED) => {
                    if n == 0 {
                        return None;
                    }
                    let messages = taken.drain(..).map(channel_message).collect();
                    let packed = pb::RelayServerMessage { messages };
                    Some((Ok(packed), Some((outbound, guard, taken))))
                }
            }
        }
    })
}

fn channel_message(relayed: RelayMessage) -> pb::ChannelServerMessage {
    use pb::channel_server_message::Body;
    let body = match relayed.message {
        Outbound::Close(closing) => Body::Closed(match closing {
            Closing::Normal(reason) => pb::ChannelClosed {
                error: None,
                reason,
            },
            Closing::Draining => pb::ChannelClosed {
                error: None,
                reason: "server shutting down".into(),
            },
            Closing::Error(error) => pb::ChannelClosed {
                reason: error.to_string(),
                error: Some(protocol::error_to_proto(&error)),
            },
        }),
        message => {
            Body::Message(protocol::outbound_to_proto(&message).expect("only Close has no message"))
        }
    };
    pb::ChannelServerMessage {
        channel: relayed.channel,
        body: Some(body),
    }
}

//! The client side of `TrackMany`: one gRPC stream carrying many sessions, each handed out as an
//! ordinary `Connection`, so code written for a stream per session runs over a relay unchanged.
//! Messages that are ready together leave together, in one `RelayClientMessage`.

use std::collections::HashMap;
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::{Arc, Mutex};

use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;

use crate::protocol::proto as pb;
use crate::protocol::{client_message_to_proto, error_code_name, server_message_to_json, Inbound};

use super::transport::{self, Connection, Received, Target, TransportError, CHANNEL};

/// Most channel messages packed into one `RelayClientMessage`.
const MAX_PACKED: usize = 1024;

/// Each open channel's connection; None once the stream has ended, so a late `open` fails
/// instead of waiting for an answer that cannot come.
type Routes = Arc<Mutex<Option<HashMap<u32, mpsc::Sender<Received>>>>>;

/// An open `TrackMany` stream.
pub struct Relay {
    outgoing: mpsc::Sender<(u32, Inbound)>,
    routes: Routes,
    next_channel: AtomicU32,
}

/// Opens a relay stream to `url` (grpc://host:port).
pub async fn connect(url: &str) -> Result<Relay, TransportError> {
    connect_to(&Target::new(url)).await
}

/// `connect` with credentials and TLS settings (grpcs://).
pub async fn connect_to(target: &Target) -> Result<Relay, TransportError> {
    let mut client = transport::grpc_client(target).await?;
    let (outgoing, mut pending) = mpsc::channel::<(u32, Inbound)>(CHANNEL * 16);
    let (packed_tx, packed_rx) = mpsc::channel(CHANNEL);
    tokio::spawn(async move {
        let mut ready = Vec::with_capacity(64);
        while pending.recv_many(&mut ready, MAX_PACKED).await > 0 {
            let messages = ready
                .drain(..)
                .map(|(channel, message)| pb::ChannelClientMessage {
                    channel,
                    message: Some(Box::new(client_message_to_proto(message))),
                })
                .collect();
            if packed_tx
                .send(pb::RelayClientMessage { messages })
                .await
                .is_err()
            {
                return;
            }
        }
    });
    let request = transport::authorized(target, ReceiverStream::new(packed_rx))?;
    let incoming = client.track_many(request).await?.into_inner();
    let routes = Routes::new(Mutex::new(Some(HashMap::new())));
    tokio::spawn(route_incoming(incoming, Arc::clone(&routes)));
    Ok(Relay {
        outgoing,
        routes,
        next_channel: AtomicU32::new(0),
    })
}

/// A relay stream to `target` that is opened again once the current one has ended (its replica
/// drained or was lost): what sessions following a migration reopen their channels on.
pub struct RelaySlot {
    target: Target,
    current: tokio::sync::Mutex<Option<Arc<Relay>>>,
}

impl RelaySlot {
    pub fn new(target: Target) -> Arc<RelaySlot> {
        Arc::new(RelaySlot {
            target,
            current: tokio::sync::Mutex::new(None),
        })
    }

    /// The open relay stream, connecting a new one (through the balancer) if there is none.
    pub async fn relay(&self) -> Result<Arc<Relay>, TransportError> {
        let mut current = self.current.lock().await;
        if let Some(relay) = current.as_ref().filter(|r| !r.is_closed()) {
            return Ok(Arc::clone(relay));
        }
        let relay = Arc::new(connect_to(&self.target).await?);
        *current = Some(Arc::clone(&relay));
        Ok(relay)
    }
}

impl Relay {
    /// Whether the stream has ended (no channel can be opened on it any more).
    pub fn is_closed(&self) -> bool {
        lock(&self.routes).is_none()
    }

    /// Opens a session on a new channel with `start` as its first message; its acceptance (or
    /// refusal) arrives on the connection like on a stream of its own. Dropping the
    /// connection's sender ends the session, like half-closing a `Track` stream.
    pub async fn open(&self, start: Inbound) -> Result<Connection, TransportError> {
        let channel = self.next_channel.fetch_add(1, Ordering::Relaxed);
        let (received_tx, receive) = mpsc::channel(CHANNEL);
        lock(&self.routes)
            .as_mut()
            .ok_or(TransportError::RelayClosed)?
            .insert(channel, received_tx);
        let relay = self.outgoing.clone();
        relay
            .send((channel, start))
            .await
            .map_err(|_| TransportError::RelayClosed)?;
        let (send, mut outgoing) = mpsc::channel::<Inbound>(CHANNEL);
        tokio::spawn(async move {
            let mut ended = false;
            while let Some(message) = outgoing.recv().await {
                ended = matches!(message, Inbound::End);
                if relay.send((channel, message)).await.is_err() {
                    return;
                }
            }
            if !ended {
                let _ = relay.send((channel, Inbound::End)).await;
            }
        });
        Ok(Connection { send, receive })
    }
}

type RouteMap = Option<HashMap<u32, mpsc::Sender<Received>>>;

fn lock(routes: &Routes) -> std::sync::MutexGuard<'_, RouteMap> {
    routes.lock().expect("relay routes poisoned")
}

/// Hands every channel's messages to its connection; when the stream ends, every connection
/// still open hears how.
async fn route_incoming(mut incoming: tonic::Streaming<pb::RelayServerMessage>, routes: Routes) {
    use pb::channel_server_message::Body;
    let ended = loop {
        let packed = match incoming.message().await {
            Ok(Some(packed)) => packed,
            Ok(None) => break "relay stream ended (OK)".to_owned(),
            Err(status) => break format!("relay stream ended: {status}"),
        };
        for relayed in packed.messages {
            let (received, last) = match relayed.body {
                Some(Body::Message(message)) => match server_message_to_json(message) {
                    Some(json) => (Received::Message(json), false),
                    None => continue,
                },
                Some(Body::Closed(closed)) => (Received::Closed(closed_text(&closed)), true),
                None => continue,
            };
            let mut map = lock(&routes);
            let Some(map) = map.as_mut() else { return };
            let route = match last {
                true => map.remove(&relayed.channel),
                false => map.get(&relayed.channel).cloned(),
            };
            // A connection that is gone, or so far behind that its queue is full, stops
            // hearing: waiting for it would hold up every other channel of the stream.
            if let Some(route) = route {
                if route.try_send(received).is_err() {
                    map.remove(&relayed.channel);
                }
            }
        }
    };
    let open = lock(&routes).take().unwrap_or_default();
    for route in open.into_values() {
        let _ = route.try_send(Received::Closed(ended.clone()));
    }
}

/// The words a `Track` stream's end would give: "(OK)" for a normal end.
fn closed_text(closed: &pb::ChannelClosed) -> String {
    match &closed.error {
        None => format!("channel closed (OK): {}", closed.reason),
        Some(error) => format!(
            "channel closed: {}: {}",
            error_code_name(error.code),
            error.message
        ),
    }
}

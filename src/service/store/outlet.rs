//! Where a session's messages go: a stream of its own, or one channel of a relay stream that
//! many sessions share. Either way bounded, with room kept for the session's final `Close`.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

use tokio::sync::mpsc;

use crate::service::wire::Outbound;

use super::OUTBOUND_CAPACITY;

/// Messages a relay stream (many sessions) may have queued for its client before its sessions
/// count as slow consumers: a second of 60 Hz poses for 256 sessions.
pub const RELAY_OUTBOUND_CAPACITY: usize = 16_384;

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

    /// Queues a message unless the relay's bound is reached: a session's message, or one
    /// outside any session (a refused `start`, a message for no session).
    pub fn send(&self, channel: u32, message: Outbound) -> Result<(), Undeliverable> {
        if self.queued.load(Ordering::Acquire) >= RELAY_OUTBOUND_CAPACITY {
            return Err(Undeliverable::Full(RELAY_OUTBOUND_CAPACITY));
        }
        self.push(channel, message)
    }

    /// Queues past the bound: only a session's final `Close`, one per session.
    fn push(&self, channel: u32, message: Outbound) -> Result<(), Undeliverable> {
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
        if last {
            // Free before the client can hear `closed` and reuse the channel.
            self.closed.store(true, Ordering::Release);
            return self.queue.push(self.channel, message);
        }
        self.queue.send(self.channel, message)
    }
}

impl Drop for RelayOutlet {
    fn drop(&mut self) {
        self.closed.store(true, Ordering::Release);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::service::wire::Closing;

    fn notice() -> Outbound {
        Outbound::Notice(crate::service::wire::NoticeKind::Draining, "n".into())
    }

    #[test]
    fn a_full_relay_refuses_messages_but_takes_the_last_one() {
        let (queue, mut stream) = RelayQueue::new();
        let closed = Arc::new(AtomicBool::new(false));
        let outlet = Outlet::Relay(RelayOutlet {
            channel: 3,
            queue: queue.clone(),
            closed: Arc::clone(&closed),
        });
        outlet.send(notice()).unwrap();
        assert_eq!(queue.queued.load(Ordering::Acquire), 1);
        queue
            .queued
            .store(RELAY_OUTBOUND_CAPACITY, Ordering::Release);
        assert_eq!(
            outlet.send(notice()),
            Err(Undeliverable::Full(RELAY_OUTBOUND_CAPACITY))
        );
        assert!(!closed.load(Ordering::Acquire));
        outlet.close(Outbound::Close(Closing::Draining));
        // Free as soon as the close is queued: a client that hears it may reuse the channel.
        assert!(closed.load(Ordering::Acquire));
        let first = stream.try_recv().unwrap();
        assert_eq!(first.channel, 3);
        assert!(matches!(first.message, Outbound::Notice(..)));
        assert!(matches!(
            stream.try_recv().unwrap().message,
            Outbound::Close(Closing::Draining)
        ));
        assert!(
            stream.try_recv().is_err(),
            "the refused message was not queued"
        );
        // The relay's own answers (no session) respect the bound too.
        assert_eq!(
            queue.send(9, notice()),
            Err(Undeliverable::Full(RELAY_OUTBOUND_CAPACITY))
        );
        // A session freed without a close (its client gone) frees the channel on drop.
        let gone = Arc::new(AtomicBool::new(false));
        drop(RelayOutlet {
            channel: 4,
            queue: queue.clone(),
            closed: Arc::clone(&gone),
        });
        assert!(gone.load(Ordering::Acquire));
        drop(outlet);
    }

    #[test]
    fn a_gone_stream_is_reported_as_gone() {
        let (queue, stream) = RelayQueue::new();
        let outlet = RelayOutlet {
            channel: 0,
            queue,
            closed: Arc::default(),
        };
        drop(stream);
        assert_eq!(outlet.send(notice(), false), Err(Undeliverable::Gone));

        let (own, receiver) = mpsc::channel(2);
        let outlet = Outlet::Own(own);
        outlet.send(notice()).unwrap();
        // One slot stays free for the close: the second message is refused as slow.
        assert_eq!(
            outlet.send(notice()),
            Err(Undeliverable::Full(OUTBOUND_CAPACITY))
        );
        drop(receiver);
        assert_eq!(outlet.send(notice()), Err(Undeliverable::Gone));
    }
}

//! Where a session's messages go: a stream of its own, or one channel of a relay stream that
//! many sessions share. Either way bounded, with room kept for the session's final `Close`.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

use tokio::sync::mpsc;

use crate::protocol::Outbound;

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
    sender: mpsc::UnboundedSender<RelayMessage>,
    queued: Arc<AtomicUsize>,
}

/// The stream's end of a `RelayQueue`: what it takes no longer counts against the bound.
#[derive(Debug)]
pub struct RelayReceiver {
    receiver: mpsc::UnboundedReceiver<RelayMessage>,
    queued: Arc<AtomicUsize>,
}

impl RelayReceiver {
    /// Waits for at least one message and takes up to `limit`; 0 once every sender is gone.
    pub async fn recv_many(&mut self, buffer: &mut Vec<RelayMessage>, limit: usize) -> usize {
        let taken = self.receiver.recv_many(buffer, limit).await;
        self.queued.fetch_sub(taken, Ordering::AcqRel);
        taken
    }
}

impl RelayQueue {
    pub fn new() -> (RelayQueue, RelayReceiver) {
        let (sender, receiver) = mpsc::unbounded_channel();
        let queued = Arc::new(AtomicUsize::new(0));
        let queue = RelayQueue {
            sender,
            queued: Arc::clone(&queued),
        };
        (queue, RelayReceiver { receiver, queued })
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
    use crate::protocol::Closing;

    fn notice() -> Outbound {
        Outbound::Notice(crate::protocol::NoticeKind::Draining, "n".into())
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
        let first = stream.receiver.try_recv().unwrap();
        assert_eq!(first.channel, 3);
        assert!(matches!(first.message, Outbound::Notice(..)));
        assert!(matches!(
            stream.receiver.try_recv().unwrap().message,
            Outbound::Close(Closing::Draining)
        ));
        assert!(
            stream.receiver.try_recv().is_err(),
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

    #[tokio::test]
    async fn what_the_stream_takes_leaves_the_bound() {
        let (queue, mut stream) = RelayQueue::new();
        for channel in 0..3 {
            queue.send(channel, notice()).unwrap();
        }
        assert_eq!(queue.queued.load(Ordering::Acquire), 3);
        let mut taken = Vec::new();
        assert_eq!(stream.recv_many(&mut taken, 2).await, 2);
        assert_eq!(queue.queued.load(Ordering::Acquire), 1);
        assert_eq!(taken[1].channel, 1);
        drop(queue);
        taken.clear();
        assert_eq!(stream.recv_many(&mut taken, 8).await, 1);
        assert_eq!(
            stream.recv_many(&mut taken, 8).await,
            0,
            "every sender gone"
        );
        assert_eq!(stream.queued.load(Ordering::Acquire), 0);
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

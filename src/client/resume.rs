//! A session stream that survives its server: on a `migrate` notice (a drain) the stream is
//! reopened at the same address (the balancer picks another replica) with the notice's resume
//! token; on a lost connection, with the `resume_id` of a server that keeps snapshots. The
//! frames the new server has not seen are sent again, poses it sends twice are dropped, and the
//! caller keeps one pair of channels throughout.

use std::collections::VecDeque;
use std::time::Duration;

use tokio::sync::mpsc;

use crate::frame::Frame;
use crate::protocol::{Encoding, Inbound, JsonNotice, JsonServerMessage, NoticeKind, StartParams};

use std::sync::Arc;

use super::open::{self, OpenError};
use super::relay::RelaySlot;
use super::transport::{Connection, Received, Target, CHANNEL};

/// Frames kept for sending again after a migration: ~34 s at 120 Hz, far more than a drain's
/// flush takes.
const RESEND_WINDOW: usize = 4096;
/// Attempts at resuming a session after its replica drained or was lost, whatever the caller
/// allows for opening it: a balancer answers 503 until its health checks notice the replica
/// is gone, and the others may be full for a moment. With the back-off this is ~15 s of
/// trying, far inside a token's lifetime.
const RESUME_RETRIES: u32 = 8;

/// Opens a session like [`open::open`]; the connection returned follows the session across
/// `migrate` notices. The caller sees the notice, then the new `accepted` (with `resumed`
/// set), and the poses continue in tick order.
pub async fn open(
    target: &Target,
    encoding: Encoding,
    start: StartParams,
    retries: u32,
    on_retry: impl FnMut(&OpenError, Duration),
) -> Result<(Connection, crate::protocol::JsonAccepted), OpenError> {
    let opener = Opener::Stream {
        target: target.clone(),
        encoding,
    };
    follow(opener, start, retries, on_retry).await
}

/// [`open`] on a channel of `slot`'s relay stream: when the replica drains or is lost, the
/// channel is reopened on a new relay stream through the balancer (shared by the slot's other
/// channels).
pub async fn open_channel(
    slot: Arc<RelaySlot>,
    start: StartParams,
    retries: u32,
    on_retry: impl FnMut(&OpenError, Duration),
) -> Result<(Connection, crate::protocol::JsonAccepted), OpenError> {
    follow(Opener::Relay(slot), start, retries, on_retry).await
}

/// Where a session is (re)opened.
enum Opener {
    Stream { target: Target, encoding: Encoding },
    Relay(Arc<RelaySlot>),
}

impl Opener {
    async fn open(
        &self,
        start: StartParams,
        retries: u32,
        on_retry: impl FnMut(&OpenError, Duration),
    ) -> Result<(Connection, crate::protocol::JsonAccepted), OpenError> {
        let start = Inbound::Start(start);
        match self {
            Opener::Stream { target, encoding } => {
                open::open(target, *encoding, start, retries, on_retry).await
            }
            Opener::Relay(slot) => {
                open::open_with(retries, on_retry, || {
                    open::open_on_relay(slot, start.clone())
                })
                .await
            }
        }
    }
}

async fn follow(
    opener: Opener,
    start: StartParams,
    retries: u32,
    on_retry: impl FnMut(&OpenError, Duration),
) -> Result<(Connection, crate::protocol::JsonAccepted), OpenError> {
    let (connection, accepted) = opener.open(start.clone(), retries, on_retry).await?;
    let (send, from_caller) = mpsc::channel(CHANNEL);
    let (to_caller, receive) = mpsc::channel(CHANNEL);
    let follower = Follower {
        resume_id: accepted.resume_id.clone(),
        next_tick: accepted.tick_index,
        opener,
        start,
        retries,
        recent: VecDeque::new(),
        ended: false,
        draining_errors: None,
        migrate: None,
        to_caller,
    };
    tokio::spawn(follower.run(connection, from_caller));
    Ok((Connection { send, receive }, accepted))
}

struct Follower {
    /// The session's key in the servers' snapshot store, if they keep one.
    resume_id: Option<String>,
    /// The tick the caller hears next: a session resumed from an older snapshot sends some
    /// ticks again (bit for bit the same), which are not passed on.
    next_tick: u64,
    opener: Opener,
    start: StartParams,
    retries: u32,
    /// Frames sent, newest last: those after a token's `input_time_s` are sent again.
    recent: VecDeque<Frame>,
    /// The caller sent `end`: the resumed session is ended too.
    ended: bool,
    /// Errors heard after a `draining` notice: frames the draining server refused, which the
    /// resumed session receives again; reported only when no migration follows.
    draining_errors: Option<Vec<Received>>,
    /// The latest `migrate` notice's token and input time.
    migrate: Option<JsonNotice>,
    to_caller: mpsc::Sender<Received>,
}

impl Follower {
    async fn run(mut self, mut connection: Connection, mut from_caller: mpsc::Receiver<Inbound>) {
        let mut caller_open = true;
        loop {
            tokio::select! {
                message = from_caller.recv(), if caller_open => match message {
                    Some(message) => self.forward(&connection, message).await,
                    None => caller_open = false,
                },
                received = connection.receive.recv() => {
                    let received = received.unwrap_or(Received::Closed("connection lost".into()));
                    match self.hear(received).await {
                        Heard::Continue => {}
                        Heard::Closed(how) => match self.resume(&how).await {
                            Some(next) => connection = next,
                            None => return,
                        },
                    }
                }
            }
        }
    }

    async fn forward(&mut self, connection: &Connection, message: Inbound) {
        match &message {
            Inbound::Frame(frame) => {
                if self.recent.len() == RESEND_WINDOW {
                    self.recent.pop_front();
                }
                self.recent.push_back((**frame).clone());
            }
            Inbound::End => self.ended = true,
            _ => {}
        }
        // A closed connection is about to report how; the frame is in `recent` for a resume.
        let _ = connection.send.send(message).await;
    }

    async fn hear(&mut self, received: Received) -> Heard {
        match &received {
            Received::Closed(how) => return Heard::Closed(how.clone()),
            Received::Message(JsonServerMessage::Notice(notice)) => match notice.kind {
                NoticeKind::Draining => self.draining_errors = Some(Vec::new()),
                NoticeKind::Migrate if notice.resume_token.is_some() => {
                    self.migrate = Some(notice.clone())
                }
                _ => {}
            },
            Received::Message(JsonServerMessage::Error(_)) => {
                if let Some(held) = &mut self.draining_errors {
                    held.push(received);
                    return Heard::Continue;
                }
            }
            Received::Message(JsonServerMessage::Pose(pose)) => {
                if pose.tick_index < self.next_tick {
                    return Heard::Continue;
                }
                self.next_tick = pose.tick_index + 1;
            }
            Received::Message(_) => {}
        }
        let _ = self.to_caller.send(received).await;
        Heard::Continue
    }

    /// After the stream closed `how`: the resumed connection when a `migrate` came first, or
    /// when the connection was lost and the servers keep snapshots.
    async fn resume(&mut self, how: &str) -> Option<Connection> {
        let held = self.draining_errors.take().unwrap_or_default();
        let start = match (self.migrate.take(), &self.resume_id) {
            (Some(notice), _) => StartParams {
                resume_token: notice.resume_token,
                ..self.start.clone()
            },
            (None, Some(id)) if lost(how) => StartParams {
                resume_id: Some(id.clone()),
                ..self.start.clone()
            },
            _ => {
                for error in held {
                    let _ = self.to_caller.send(error).await;
                }
                let _ = self.to_caller.send(Received::Closed(how.to_owned())).await;
                return None;
            }
        };
        let retries = self.retries.max(RESUME_RETRIES);
        let opened = self.opener.open(start, retries, |_, _| {}).await;
        let (connection, accepted) = match opened {
            Ok(opened) => opened,
            Err(error) => {
                let closed = format!("{how}; resuming on another replica failed: {error}");
                let _ = self.to_caller.send(Received::Closed(closed)).await;
                return None;
            }
        };
        let after = accepted.input_time_s.unwrap_or(f64::NEG_INFINITY);
        self.resume_id = accepted.resume_id.clone().or(self.resume_id.take());
        let _ = (self.to_caller)
            .send(Received::Message(JsonServerMessage::Accepted(accepted)))
            .await;
        for frame in self.recent.iter().filter(|f| f.time_s > after) {
            let _ = connection
                .send
                .send(Inbound::Frame(Box::new(frame.clone())))
                .await;
        }
        if self.ended {
            let _ = connection.send.send(Inbound::End).await;
        }
        Some(connection)
    }
}

/// Whether a stream that closed `how` went away under the session (a crashed or unreachable
/// server, a cut connection) rather than ending it: a normal end, or a refusal or error the
/// server meant, is not resumed.
fn lost(how: &str) -> bool {
    let grpc_lost = [
        "Unavailable",
        "Unknown",
        "Cancelled",
        "transport",
        "h2 protocol",
        // A stream cut mid-message (a replica killed behind a balancer).
        "Unexpected EOF",
    ];
    how == "connection lost"
        || how.starts_with("socket ")
        || how.starts_with("closed 1001")
        || how.starts_with("closed 1006")
        || ((how.starts_with("stream ended: ") || how.starts_with("relay stream ended: "))
            && grpc_lost.iter().any(|s| how.contains(s)))
}

enum Heard {
    Continue,
    Closed(String),
}

#[cfg(test)]
mod tests {
    use super::lost;

    #[test]
    fn a_lost_stream_is_told_from_an_ended_or_refused_one() {
        let truncated = "code: 'Unknown error', message: \"protocol error: missing grpc-status \
                         trailer\"";
        assert!(lost(&format!("stream ended: {truncated}")));
        assert!(lost(&format!("relay stream ended: {truncated}")));
        assert!(lost(
            "relay stream ended: code: 'Internal error', message: \"Unexpected EOF decoding \
             stream.\""
        ));
        assert!(lost("connection lost"));
        assert!(lost("closed 1006 (abnormal)"));
        assert!(!lost("stream ended (OK)"));
        assert!(!lost("relay stream ended (OK)"));
        assert!(!lost("closed 1000 (session ended)"));
        let refused = "code: 'The system is not in a state required for the operation', \
                       message: \"resume refused\"";
        assert!(!lost(&format!("stream ended: {refused}")));
    }
}

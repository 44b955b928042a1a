//! Whole-server tests of the gRPC relay (`TrackMany`): sessions on one stream equal replay's
//! each, an error stays on its channel, channels are refused, reused and freed as the proto
//! says, draining ends the stream, and a client that never reads is cut off.

use std::time::Duration;

use crate::server_support::*;
use hmdposer::client::relay;
use hmdposer::client::transport::Received;
use hmdposer::protocol::proto as pb;
use hmdposer::protocol::proto::pose_tracker_client::PoseTrackerClient;
use hmdposer::protocol::{self, Inbound, JsonServerMessage};
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn relayed_sessions_each_match_replay_and_an_error_stays_on_its_channel() {
    let server = TestServer::start(limits()).await;
    let relay = relay::connect(&server.grpc_url()).await.unwrap();
    let params = start_params();
    let all = frames_90hz(450);
    // Three users at different points of the motion.
    let motions: Vec<Vec<_>> = (0..3).map(|u| all[u * 90..u * 90 + 180].to_vec()).collect();
    let mut sent = motions.clone();
    // User 1 sends one malformed frame mid-stream: refused, its session otherwise untouched.
    let mut bad = sent[1][60].clone();
    bad.head.as_mut().unwrap().position[1] = f32::NAN;
    sent[1].insert(60, bad);

    let mut running = Vec::new();
    for frames in sent {
        let connection = relay
            .open(Inbound::Start(params.clone()))
            .await
            .expect("relay open");
        running.push(tokio::spawn(stream_frames(connection, frames)));
    }
    for (user, task) in running.into_iter().enumerate() {
        let (poses, others, closed) = task.await.unwrap();
        assert!(closed.contains("(OK)"), "user {user}: {closed}");
        assert!(
            matches!(others[0], JsonServerMessage::Accepted(_)),
            "{others:?}"
        );
        let errors: Vec<_> = others
            .iter()
            .filter_map(|m| match m {
                JsonServerMessage::Error(e) => Some(e),
                _ => None,
            })
            .collect();
        if user == 1 {
            assert_eq!(errors.len(), 1, "{others:?}");
            assert_eq!(errors[0].code, "invalid_frame");
        } else {
            assert!(errors.is_empty(), "user {user}: {others:?}");
        }
        assert_matches_replay(&poses, &replay(&motions[user], &params));
    }
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    server.stop().await;
}

/// A raw `TrackMany` stream, to check the wire messages themselves.
struct RawRelay {
    send: mpsc::Sender<pb::RelayClientMessage>,
    receive: tonic::Streaming<pb::RelayServerMessage>,
    /// Channel messages received but not yet looked at.
    pending: std::collections::VecDeque<pb::ChannelServerMessage>,
}

impl RawRelay {
    async fn open(server: &TestServer) -> RawRelay {
        let mut client = PoseTrackerClient::connect(format!("http://{}", server.grpc))
            .await
            .unwrap();
        let (send, outgoing) = mpsc::channel(16);
        let receive = client
            .track_many(ReceiverStream::new(outgoing))
            .await
            .unwrap()
            .into_inner();
        RawRelay {
            send,
            receive,
            pending: Default::default(),
        }
    }

    async fn send(&self, channel: u32, message: pb::client_message::Message) {
        let relayed = pb::ChannelClientMessage {
            channel,
            message: Some(Box::new(pb::ClientMessage {
                message: Some(message),
            })),
        };
        self.send
            .send(pb::RelayClientMessage {
                messages: vec![relayed],
            })
            .await
            .unwrap();
    }

    async fn start(&self, channel: u32) {
        let start = protocol::start_to_proto(&start_params());
        self.send(channel, pb::client_message::Message::Start(start))
            .await;
    }

    /// The next channel message that is not a pose.
    async fn next(&mut self) -> Option<pb::ChannelServerMessage> {
        use pb::channel_server_message::Body;
        use pb::server_message::Message;
        loop {
            while let Some(relayed) = self.pending.pop_front() {
                let is_pose = matches!(
                    &relayed.body,
                    Some(Body::Message(pb::ServerMessage {
                        message: Some(Message::Pose(_))
                    }))
                );
                if !is_pose {
                    return Some(relayed);
                }
            }
            let packed = tokio::time::timeout(Duration::from_secs(30), self.receive.message())
                .await
                .expect("server answers")
                .expect("stream healthy")?;
            assert!(!packed.messages.is_empty(), "no empty relay messages");
            self.pending.extend(packed.messages);
        }
    }
}

fn server_message(relayed: &pb::ChannelServerMessage) -> Option<&pb::server_message::Message> {
    match &relayed.body {
        Some(pb::channel_server_message::Body::Message(m)) => m.message.as_ref(),
        _ => None,
    }
}

fn closed(relayed: &pb::ChannelServerMessage) -> Option<&pb::ChannelClosed> {
    match &relayed.body {
        Some(pb::channel_server_message::Body::Closed(c)) => Some(c),
        _ => None,
    }
}

fn accepted_id(relayed: &pb::ChannelServerMessage) -> String {
    match server_message(relayed) {
        Some(pb::server_message::Message::Accepted(a)) => a.session_id.clone(),
        other => panic!("expected accepted, got {other:?}"),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn channels_are_refused_reused_and_freed() {
    use pb::client_message::Message;
    let server = TestServer::start(limits()).await;
    let mut relay = RawRelay::open(&server).await;
    let frame = protocol::frame_to_proto(&frames_90hz(1)[0]);

    // No session on the channel yet: an error, and no session appears.
    relay.send(7, Message::Frame(frame)).await;
    let refused = relay.next().await.unwrap();
    assert_eq!(refused.channel, 7);
    match server_message(&refused) {
        Some(pb::server_message::Message::Error(e)) => {
            assert_eq!(e.code, pb::ErrorCode::InvalidMessage as i32);
            assert!(e.message.contains("start"), "{}", e.message);
        }
        other => panic!("expected an error, got {other:?}"),
    }

    // A start that fails validation closes its channel's attempt, as it fails a `Track` call.
    let mut bad_start = protocol::start_to_proto(&start_params());
    bad_start.fixed_betas = vec![0.0; 3];
    relay.send(7, Message::Start(bad_start)).await;
    let refused_start = relay.next().await.unwrap();
    assert_eq!(refused_start.channel, 7);
    let how = closed(&refused_start).expect("a refused start closes the channel");
    let error = how.error.as_ref().expect("with the refusal");
    assert_eq!(error.code, pb::ErrorCode::InvalidStart as i32, "{error:?}");
    assert_eq!(error.field, "start.fixed_betas");

    relay.start(7).await;
    let first = accepted_id(&relay.next().await.unwrap());
    // A second start on an open channel is refused; the session goes on.
    relay.start(7).await;
    let again = relay.next().await.unwrap();
    assert!(
        matches!(
            server_message(&again),
            Some(pb::server_message::Message::Error(_))
        ),
        "{again:?}"
    );
    relay.send(7, Message::End(pb::End {})).await;
    let ended = relay.next().await.unwrap();
    let how = closed(&ended).expect("the channel closes");
    assert!(how.error.is_none(), "{how:?}");

    // Closed channels can be reused: a new session.
    relay.start(7).await;
    let second = accepted_id(&relay.next().await.unwrap());
    assert_ne!(first, second);
    relay.start(8).await;
    let other = relay.next().await.unwrap();
    assert_eq!(other.channel, 8);
    accepted_id(&other);
    server.wait_metric("hmdposer_sessions_live", 2.0).await;

    // The client vanishes: every session of the relay is freed.
    drop(relay);
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn draining_closes_every_channel_and_ends_the_stream() {
    let server = TestServer::start(limits()).await;
    let mut relay = RawRelay::open(&server).await;
    for channel in [1, 2] {
        relay.start(channel).await;
        accepted_id(&relay.next().await.unwrap());
    }
    let stopping = tokio::spawn(server.stop());
    let mut closed_channels = Vec::new();
    while let Some(relayed) = relay.next().await {
        if let Some(how) = closed(&relayed) {
            assert!(how.error.is_none(), "{how:?}");
            closed_channels.push(relayed.channel);
        } else {
            let notice = server_message(&relayed);
            assert!(
                matches!(notice, Some(pb::server_message::Message::Notice(n))
                    if n.kind == pb::NoticeKind::Draining as i32),
                "{relayed:?}"
            );
        }
    }
    closed_channels.sort();
    assert_eq!(closed_channels, [1, 2]);
    stopping.await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_client_that_sends_but_never_reads_is_cut_off() {
    use pb::client_message::Message;
    let server = TestServer::start(limits()).await;
    let mut relay = RawRelay::open(&server).await;
    relay.start(0).await;
    accepted_id(&relay.next().await.unwrap());
    server.wait_metric("hmdposer_sessions_live", 1.0).await;
    // Each message on a channel without a session earns an error the client never reads;
    // past the relay's bound (16 384 queued) the server frees everything instead of queueing.
    let frame = protocol::frame_to_proto(&frames_90hz(1)[0]);
    let spam = pb::RelayClientMessage {
        messages: (0..1000)
            .map(|_| pb::ChannelClientMessage {
                channel: 1,
                message: Some(Box::new(pb::ClientMessage {
                    message: Some(Message::Frame(frame)),
                })),
            })
            .collect(),
    };
    // Enough to also fill what the HTTP/2 windows and buffers hold on both sides (a few MB).
    // Once the server stops reading, a send blocks: the spam runs on its own task.
    let sender = relay.send.clone();
    let spamming = tokio::spawn(async move {
        for _ in 0..200 {
            if sender.send(spam.clone()).await.is_err() {
                break;
            }
        }
    });
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    spamming.abort();
    drop(relay);
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_dropped_client_connection_ends_its_session_only() {
    let server = TestServer::start(limits()).await;
    let relay = relay::connect(&server.grpc_url()).await.unwrap();
    let mut kept = relay.open(Inbound::Start(start_params())).await.unwrap();
    let dropped = relay.open(Inbound::Start(start_params())).await.unwrap();
    server.wait_metric("hmdposer_sessions_live", 2.0).await;
    // Dropping a connection half-closes its channel, as dropping a `Track` stream would;
    // the idle time-out (30 s) is far beyond the wait.
    drop(dropped);
    server.wait_metric("hmdposer_sessions_live", 1.0).await;
    let accepted = kept.receive.recv().await.expect("the kept channel is open");
    assert!(
        matches!(accepted, Received::Message(JsonServerMessage::Accepted(_))),
        "{accepted:?}"
    );
    drop(kept);
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    server.stop().await;
}

/// One `TrackMany` stream may not take every session slot: past `MAX_CHANNELS_PER_STREAM`
/// open channels a `start` is closed with `resource_exhausted`; and a message of more channel
/// entries than a room has (an amplification attempt: each would queue an answer) ends the
/// stream with RESOURCE_EXHAUSTED, freeing its sessions.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_relay_stream_is_bounded_in_channels_and_entries() {
    use hmdposer::service::relay::MAX_CHANNELS_PER_STREAM;
    let mut limits = limits();
    limits.max_sessions = MAX_CHANNELS_PER_STREAM + 8;
    let server = TestServer::start(limits).await;
    let mut relay = RawRelay::open(&server).await;
    for channel in 0..=MAX_CHANNELS_PER_STREAM as u32 {
        relay.start(channel).await;
    }
    let mut refused = None;
    for _ in 0..=MAX_CHANNELS_PER_STREAM {
        let message = relay.next().await.expect("stream open");
        if let Some(closed) = closed(&message) {
            refused = Some((message.channel, closed.clone()));
            break;
        }
    }
    let (channel, closed) = refused.expect("one start is refused");
    assert_eq!(channel, MAX_CHANNELS_PER_STREAM as u32);
    assert_eq!(
        closed.error.as_ref().map(|e| e.code),
        Some(pb::ErrorCode::ResourceExhausted as i32),
        "{closed:?}"
    );
    server
        .wait_metric("hmdposer_sessions_live", MAX_CHANNELS_PER_STREAM as f64)
        .await;

    let empties = pb::RelayClientMessage {
        messages: vec![pb::ChannelClientMessage::default(); 5000],
    };
    relay.send.send(empties).await.unwrap();
    let ended = loop {
        match tokio::time::timeout(Duration::from_secs(10), relay.receive.message()).await {
            Ok(Ok(Some(_))) => continue,
            Ok(Ok(None)) => panic!("ended without a status"),
            Ok(Err(status)) => break status,
            Err(_) => panic!("the stream is still open"),
        }
    };
    assert_eq!(ended.code(), tonic::Code::ResourceExhausted, "{ended}");
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    server.stop().await;
}

//! Whole-server tests of session life: idle reaping, refusal at the session limit and when the
//! batcher is saturated, clients vanishing mid-stream, and draining on shutdown.

use std::time::Duration;

use crate::server_support::*;
use futures_util::{SinkExt, StreamExt};
use hmdposer::client::transport::{self, Received};
use hmdposer::protocol::proto as pb;
use hmdposer::protocol::proto::pose_tracker_client::PoseTrackerClient;
use hmdposer::protocol::Encoding;
use hmdposer::protocol::{self, Inbound, JsonClientMessage, JsonServerMessage, NoticeKind};
use tokio_tungstenite::tungstenite::Message;

fn start_message() -> pb::ClientMessage {
    pb::ClientMessage {
        message: Some(pb::client_message::Message::Start(
            protocol::start_to_proto(&start_params()),
        )),
    }
}

/// Opens a gRPC session and keeps it open; the sender keeps the request stream alive.
async fn open_grpc(
    server: &TestServer,
) -> Result<
    (
        tokio::sync::mpsc::Sender<pb::ClientMessage>,
        tonic::Streaming<pb::ServerMessage>,
    ),
    tonic::Status,
> {
    let mut client = PoseTrackerClient::connect(format!("http://{}", server.grpc))
        .await
        .unwrap();
    let (send, requests) = tokio::sync::mpsc::channel(16);
    send.send(start_message()).await.unwrap();
    let replies = client
        .track(tokio_stream::wrappers::ReceiverStream::new(requests))
        .await?
        .into_inner();
    Ok((send, replies))
}

async fn ws_close_code(server: &TestServer) -> Option<u16> {
    let (mut socket, _) = tokio_tungstenite::connect_async(server.ws_url())
        .await
        .unwrap();
    let start = JsonClientMessage::Start(protocol::start_to_json(&start_params()));
    let start = Message::Text(serde_json::to_string(&start).unwrap().into());
    socket.send(start).await.unwrap();
    while let Some(Ok(message)) = socket.next().await {
        if let Message::Close(Some(frame)) = message {
            return Some(u16::from(frame.code));
        }
    }
    None
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn idle_sessions_are_reaped_with_a_notice() {
    let mut limits = limits();
    limits.idle_timeout = Duration::from_millis(300);
    let server = TestServer::start(limits).await;
    let mut connection = open_ws_json(&server).await;
    send_frames(&connection, frames_90hz(9)).await;
    let mut notice = None;
    let closed = loop {
        match connection.receive.recv().await.unwrap() {
            Received::Message(JsonServerMessage::Notice(n)) => notice = Some(n.kind),
            Received::Message(_) => {}
            Received::Closed(how) => break how,
        }
    };
    assert_eq!(notice, Some(NoticeKind::IdleTimeout));
    assert!(closed.starts_with("closed 1000"), "{closed}");
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    server
        .wait_metric(
            "hmdposer_sessions_closed_total{reason=\"idle_timeout\"}",
            1.0,
        )
        .await;
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sessions_beyond_the_limit_are_refused() {
    let mut limits = limits();
    limits.max_sessions = 2;
    let server = TestServer::start(limits).await;
    let first = open_grpc(&server).await.unwrap();
    let second = open_grpc(&server).await.unwrap();
    let refused = open_grpc(&server).await.unwrap_err();
    assert_eq!(refused.code(), tonic::Code::ResourceExhausted, "{refused}");
    // A machine-readable hint to come back in a second (google.rpc.RetryInfo).
    use tonic_types::StatusExt;
    let retry = refused.get_details_retry_info().expect("RetryInfo");
    assert_eq!(retry.retry_delay, Some(Duration::from_secs(1)));
    assert_eq!(ws_close_code(&server).await, Some(1013));
    server
        .wait_metric(
            "hmdposer_sessions_refused_total{reason=\"overloaded\"}",
            2.0,
        )
        .await;
    drop((first, second));
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    // Capacity is back.
    assert!(open_grpc(&server).await.is_ok());
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_saturated_batcher_refuses_new_sessions() {
    let mut limits = limits();
    // Ticks sit in the queue for 30 s unless 64 sessions are ready (the fixed rule: no
    // latency budget): the queue fills deterministically.
    limits.max_wait = Duration::from_secs(30);
    limits.latency_budget = Duration::ZERO;
    limits.max_queued_ticks = 10;
    let server = TestServer::start(limits).await;
    let (send, _replies) = open_grpc(&server).await.unwrap();
    for frame in frames_90hz(30) {
        let frame = pb::client_message::Message::Frame(protocol::frame_to_proto(&frame));
        send.send(pb::ClientMessage {
            message: Some(frame),
        })
        .await
        .unwrap();
    }
    server
        .wait_metric_at_least("hmdposer_queued_ticks", 10.0)
        .await;
    let refused = open_grpc(&server).await.unwrap_err();
    assert_eq!(refused.code(), tonic::Code::ResourceExhausted);
    assert!(refused.message().contains("saturated"), "{refused}");
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn vanished_clients_leak_nothing() {
    let server = TestServer::start(limits()).await;
    let mut clients = Vec::new();
    for i in 0..8 {
        let url = if i % 2 == 0 {
            server.grpc_url()
        } else {
            server.ws_url()
        };
        clients.push(tokio::spawn(async move {
            let connection =
                transport::connect(&url, Encoding::Protobuf, Inbound::Start(start_params()))
                    .await
                    .unwrap();
            for frame in frames_90hz(300) {
                if connection
                    .send
                    .send(Inbound::Frame(Box::new(frame)))
                    .await
                    .is_err()
                {
                    break;
                }
            }
            // Never sends End: the task is aborted mid-stream.
            std::future::pending::<()>().await;
        }));
    }
    server.wait_metric("hmdposer_sessions_live", 8.0).await;
    tokio::time::sleep(Duration::from_millis(100)).await;
    for client in &clients {
        client.abort();
    }
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn shutdown_drains_sessions_with_a_notice() {
    let server = TestServer::start(limits()).await;
    let mut connection = open_ws_json(&server).await;
    send_frames(&connection, frames_90hz(20)).await;
    tokio::time::sleep(Duration::from_millis(200)).await;
    let stopping = tokio::spawn(server.stop());
    let mut notice = None;
    let mut poses = 0;
    let closed = loop {
        match connection.receive.recv().await.unwrap() {
            Received::Message(JsonServerMessage::Notice(n)) => notice = Some(n.kind),
            Received::Message(JsonServerMessage::Pose(_)) => poses += 1,
            Received::Message(_) => {}
            Received::Closed(how) => break how,
        }
    };
    assert_eq!(notice, Some(NoticeKind::Draining));
    assert!(closed.starts_with("closed 1001"), "{closed}");
    assert!(poses >= 13, "{poses} poses before the drain");
    stopping.await.unwrap();
}

/// A client refused because the server is full tries again with back-off and gets in once a
/// slot frees; a refusal that retrying cannot fix (a bad start) is not retried.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_full_server_is_retried_and_a_bad_start_is_not() {
    use hmdposer::client::open::open;
    use hmdposer::client::transport::Target;
    use hmdposer::service::config::Limits;
    let server = TestServer::start(Limits {
        max_sessions: 1,
        ..limits()
    })
    .await;
    for url in [server.grpc_url(), server.ws_url()] {
        let target = Target::new(url.clone());
        let held = open_ws_json(&server).await;
        server.wait_metric("hmdposer_sessions_live", 1.0).await;
        let freed = tokio::spawn(async move {
            tokio::time::sleep(Duration::from_millis(400)).await;
            drop(held);
        });
        let mut retried = 0;
        let start = Inbound::Start(start_params());
        let opened = open(&target, Encoding::Json, start, 8, |_, _| retried += 1).await;
        assert!(opened.is_ok(), "{url}: {:?}", opened.err());
        assert!(
            retried >= 1,
            "{url}: the first attempt should have been refused"
        );
        freed.await.unwrap();
        drop(opened);
        server.wait_metric("hmdposer_sessions_live", 0.0).await;

        let mut bad = start_params();
        bad.expected_input_rate_hz = -1.0;
        let mut retried = 0;
        let refused = open(&target, Encoding::Json, Inbound::Start(bad), 8, |_, _| {
            retried += 1
        })
        .await;
        assert!(refused.is_err() && retried == 0, "{url}: {retried} retries");
    }
    server.stop().await;
}

//! deploy/haproxy.cfg in front of three servers, on loopback: sessions are placed one by one,
//! not per TCP connection (six gRPC streams of one client connection land on all three
//! replicas, as do WebSockets), a replica at its high-water mark gets no new sessions until it
//! is back under its low-water mark, and it keeps the ones it has meanwhile; and with a shared
//! session key and Redis, sessions outlive a crashed and a drained replica.
//!
//! Needs Debian's haproxy (`.ci/run` installs it); without it the test says so and passes,
//! unless HMDPOSER_REQUIRE_HAPROXY is set, as CI sets it.

use std::net::SocketAddr;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use hmdposer::client::resume;
use hmdposer::client::transport::Target;
use hmdposer::client::transport::{self, http_get, Connection, Received};
use hmdposer::protocol::JsonPose;
use hmdposer::protocol::{self, proto as pb, Encoding, Inbound, JsonServerMessage};
use hmdposer::service::SessionWater;
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;

use crate::server_support::*;

/// The balancer process, stopped when dropped.
pub struct Haproxy(Child);

impl Drop for Haproxy {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

pub fn haproxy_installed() -> bool {
    let found = Command::new("haproxy")
        .arg("-v")
        .stdout(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !found && std::env::var_os("HMDPOSER_REQUIRE_HAPROXY").is_some() {
        panic!("haproxy is not installed and HMDPOSER_REQUIRE_HAPROXY is set");
    }
    found
}

/// How long deploy/haproxy.cfg takes to send to a replica that just became ready: its checks
/// run every 500 ms and two must pass.
pub const CHECKED_HEALTHY: Duration = Duration::from_millis(1300);

/// deploy/haproxy.cfg in front of `replicas` (each its gRPC and HTTP address), once it
/// answers and has checked every replica healthy.
pub async fn start_haproxy(
    replicas: &[(SocketAddr, SocketAddr)],
) -> (Haproxy, SocketAddr, SocketAddr) {
    let config = Path::new(env!("CARGO_MANIFEST_DIR")).join("deploy/haproxy.cfg");
    let grpc: SocketAddr = format!("127.0.0.1:{}", free_port()).parse().unwrap();
    let http: SocketAddr = format!("127.0.0.1:{}", free_port()).parse().unwrap();
    let mut command = Command::new("haproxy");
    command
        .arg("-db")
        .arg("-f")
        .arg(&config)
        .env("LB_GRPC", grpc.to_string())
        .env("LB_HTTP", http.to_string())
        .stdout(Stdio::null());
    for (i, (grpc, http)) in replicas.iter().enumerate() {
        let n = i + 1;
        command
            .env(format!("R{n}_HOST"), "127.0.0.1")
            .env(format!("R{n}_GRPC"), grpc.port().to_string())
            .env(format!("R{n}_HTTP"), http.port().to_string());
    }
    let haproxy = Haproxy(command.spawn().expect("haproxy starts"));
    let mut up = false;
    for _ in 0..250 {
        up = matches!(http_get(http, "/readyz").await, Ok((200, _)));
        if up {
            break;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    assert!(up, "haproxy never answered");
    tokio::time::sleep(CHECKED_HEALTHY).await;
    (haproxy, grpc, http)
}

async fn live(server: &TestServer) -> f64 {
    metric_value(&server.metrics().await, "hmdposer_sessions_live").unwrap_or(-1.0)
}

/// One open `Track` stream: its sender and its answers, held to keep the session.
type Stream = (
    mpsc::Sender<pb::ClientMessage>,
    tonic::Streaming<pb::ServerMessage>,
);

async fn track(
    client: &mut pb::pose_tracker_client::PoseTrackerClient<tonic::transport::Channel>,
) -> Stream {
    let (send, outgoing) = mpsc::channel(8);
    let start = protocol::client_message_to_proto(Inbound::Start(start_params()));
    send.send(start).await.unwrap();
    let mut incoming = client
        .track(ReceiverStream::new(outgoing))
        .await
        .expect("the balancer forwards the stream")
        .into_inner();
    let first = incoming.message().await.unwrap().expect("an answer");
    assert!(
        matches!(
            first.message,
            Some(pb::server_message::Message::Accepted(_))
        ),
        "{first:?}"
    );
    (send, incoming)
}

async fn ws_session(lb_http: SocketAddr) -> Connection {
    let url = format!("ws://{lb_http}/v1/track");
    let mut connection = transport::connect(&url, Encoding::Json, Inbound::Start(start_params()))
        .await
        .expect("the balancer forwards the upgrade");
    let first = connection.receive.recv().await;
    assert!(
        matches!(
            first,
            Some(Received::Message(JsonServerMessage::Accepted(_)))
        ),
        "{first:?}"
    );
    connection
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sessions_are_placed_one_by_one_and_full_replicas_are_skipped() {
    if !haproxy_installed() {
        eprintln!("skipped: haproxy is not installed (apt install haproxy)");
        return;
    }
    let mut full_at_two = config(limits());
    full_at_two.session_water = SessionWater { high: 2, low: 1 };
    let r1 = TestServer::start_config(full_at_two).await;
    let r2 = TestServer::start(limits()).await;
    let r3 = TestServer::start(limits()).await;
    let addrs = |r: &TestServer| (r.grpc, r.http);
    let (_haproxy, lb_grpc, lb_http) = start_haproxy(&[addrs(&r1), addrs(&r2), addrs(&r3)]).await;

    // Six streams on one client connection: two per replica, not six on one.
    let channel = tonic::transport::Endpoint::from_shared(format!("http://{lb_grpc}"))
        .unwrap()
        .connect()
        .await
        .unwrap();
    let mut client = pb::pose_tracker_client::PoseTrackerClient::new(channel);
    let mut streams = Vec::new();
    for _ in 0..6 {
        streams.push(track(&mut client).await);
    }
    let counts = [live(&r1).await, live(&r2).await, live(&r3).await];
    assert_eq!(
        counts,
        [2.0, 2.0, 2.0],
        "one connection's streams spread over the replicas"
    );

    // r1 is at its high-water mark: not ready, so new sessions go to the others.
    let (status, reason) = http_get(r1.http, "/readyz").await.unwrap();
    assert_eq!(status, 503, "{reason}");
    assert!(reason.contains("full"), "{reason}");
    tokio::time::sleep(Duration::from_millis(1500)).await;
    let mut sockets = Vec::new();
    for _ in 0..4 {
        sockets.push(ws_session(lb_http).await);
    }
    assert_eq!(live(&r1).await, 2.0, "a full replica got a new session");
    assert_eq!(live(&r2).await + live(&r3).await, 8.0);

    // Back under its low-water mark, r1 is ready and gets sessions again.
    streams.clear();
    r1.wait_metric("hmdposer_sessions_live", 0.0).await;
    assert_eq!(http_get(r1.http, "/readyz").await.unwrap().0, 200);
    tokio::time::sleep(Duration::from_millis(1500)).await;
    sockets.push(ws_session(lb_http).await);
    assert_eq!(
        live(&r1).await,
        1.0,
        "the emptiest replica gets the next session"
    );

    drop(sockets);
    for server in [r1, r2, r3] {
        server.stop().await;
    }
}

/// The poses of `connection` up to and including tick `last`, after those already in `poses`.
async fn poses_through(connection: &mut Connection, last: u64, poses: &mut Vec<JsonPose>) {
    while poses.last().is_none_or(|p| p.tick_index < last) {
        match next(connection).await {
            Received::Message(JsonServerMessage::Pose(p)) => poses.push(p),
            Received::Closed(how) => panic!("closed before tick {last}: {how}"),
            Received::Message(_) => {}
        }
    }
}

/// Three replicas behind deploy/haproxy.cfg sharing a session key and a Redis: one replica is
/// lost outright (its connections cut, its ports dead: a crash), another drains; every session
/// moves on through the balancer and every session's poses are, bit for bit, those of an
/// uninterrupted session, every tick once and in order.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sessions_survive_a_crashed_and_a_drained_replica() {
    if !haproxy_installed() {
        eprintln!("skipped: haproxy is not installed (apt install haproxy)");
        return;
    }
    let Some(redis) = crate::snapshot_store::start_redis().await else {
        return;
    };
    let key = KeyFile::new("three-replicas");
    let replica = || async {
        let mut config = config(limits());
        config.session_key_file = Some(key.0.clone());
        config.snapshot_store = Some(redis.url.clone());
        config.snapshot_interval = Duration::from_millis(100);
        TestServer::start_config(config).await
    };
    let (r1, r2, r3) = (replica().await, replica().await, replica().await);
    let mut r1 = Some(r1);
    // r2 is reached through switchboards, so that it can vanish from the network at once.
    let r2_grpc = Arc::new(Mutex::new(r2.grpc));
    let r2_http = Arc::new(Mutex::new(r2.http));
    let (via_grpc, via_http) = (
        Switchboard::start(Arc::clone(&r2_grpc)).await,
        Switchboard::start(Arc::clone(&r2_http)).await,
    );
    let (_haproxy, lb_grpc, lb_http) = start_haproxy(&[
        (r1.as_ref().unwrap().grpc, r1.as_ref().unwrap().http),
        (via_grpc.addr, via_http.addr),
        (r3.grpc, r3.http),
    ])
    .await;

    let frames = frames_90hz(360);
    let (reference, _, _) =
        stream_session(&r3.grpc_url(), Encoding::Protobuf, start_params(), &frames).await;
    let reference: Vec<JsonPose> = reference.iter().map(content).collect();
    let mut sessions = Vec::new();
    for i in 0..6 {
        let (encoding, url) = match i % 2 {
            0 => (Encoding::Protobuf, format!("grpc://{lb_grpc}")),
            _ => (Encoding::Json, format!("ws://{lb_http}/v1/track")),
        };
        let (connection, _) =
            resume::open(&Target::new(url), encoding, start_params(), 8, |_, _| {})
                .await
                .expect("opens through the balancer");
        sessions.push((connection, Vec::new()));
    }
    assert_eq!(
        [
            live(r1.as_ref().unwrap()).await,
            live(&r2).await,
            live(&r3).await
        ],
        [2.0, 2.0, 2.0],
        "placed one by one"
    );
    // Ticks of 120, 240 and 360 frames at 90 Hz: 0..=79, 0..=159, 0..=239.
    let phases = [(0..120, 79), (120..240, 159), (240..360, 239)];
    for (phase, (range, last)) in phases.into_iter().enumerate() {
        if phase == 1 {
            // Every session has a snapshot in Redis; then r2 is gone, mid-stream.
            r2.wait_metric_at_least("hmdposer_snapshots_written_total", 2.0)
                .await;
            let dead: SocketAddr = format!("127.0.0.1:{}", free_port()).parse().unwrap();
            *r2_grpc.lock().unwrap() = dead;
            *r2_http.lock().unwrap() = dead;
            via_grpc.cut();
            via_http.cut();
        }
        let stopping = match phase {
            // r1 drains (SIGTERM) while the sessions stream: they migrate.
            2 => Some(tokio::spawn(r1.take().unwrap().stop())),
            _ => None,
        };
        for (connection, _) in &sessions {
            send_frames(connection, frames[range.clone()].to_vec()).await;
        }
        for (connection, poses) in &mut sessions {
            poses_through(connection, last, poses).await;
        }
        if let Some(stopping) = stopping {
            stopping.await.unwrap();
        }
    }
    assert_eq!(
        live(&r3).await,
        6.0,
        "every session ended up on the last replica"
    );
    for (i, (_, poses)) in sessions.iter().enumerate() {
        let got: Vec<JsonPose> = poses.iter().map(content).collect();
        assert_eq!(got.len(), reference.len(), "session {i}: every tick once");
        assert!(
            got == reference,
            "session {i}: poses differ from the uninterrupted session"
        );
    }
    // r1's two, and r2's two (directly, or by way of r1 and its drain).
    r3.wait_metric("hmdposer_sessions_resumed_total", 4.0).await;
    drop(sessions);
    r3.stop().await;
    drop(r2);
}

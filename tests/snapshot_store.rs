//! The shared snapshot store against a real Redis (Debian's `redis-server`, started here on a
//! free port; skipped with a note where it is not installed, unless HMDPOSER_REQUIRE_REDIS is
//! set, as `.ci/run` does): a client that loses its replica resumes on another from the latest
//! snapshot and its poses equal the uninterrupted session's, bit for bit; a session that ended
//! leaves nothing to resume; with Redis down sessions run on and the skipped snapshots are
//! counted.

use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use hmdposer::client::resume;
use hmdposer::client::transport::{self, Received, Target, TransportError};
use hmdposer::protocol::{Encoding, Inbound, JsonPose, JsonServerMessage, StartParams};

use crate::server_support::*;

pub struct Redis {
    child: Child,
    pub url: String,
}

impl Drop for Redis {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// A private Redis on a free loopback port, without persistence.
pub async fn start_redis() -> Option<Redis> {
    let installed = Command::new("redis-server")
        .arg("--version")
        .stdout(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !installed {
        if std::env::var_os("HMDPOSER_REQUIRE_REDIS").is_some() {
            panic!("redis-server is not installed and HMDPOSER_REQUIRE_REDIS is set");
        }
        println!(
            "snapshot store not tested: redis-server is not installed (apt install redis-server)"
        );
        return None;
    }
    let port = free_port();
    let child = Command::new("redis-server")
        .args(["--port", &port.to_string(), "--bind", "127.0.0.1"])
        .args(["--save", "", "--appendonly", "no"])
        .stdout(Stdio::null())
        .spawn()
        .expect("redis-server starts");
    let redis = Redis {
        child,
        url: format!("redis://127.0.0.1:{port}/0"),
    };
    for _ in 0..250 {
        if tokio::net::TcpStream::connect(("127.0.0.1", port))
            .await
            .is_ok()
        {
            return Some(redis);
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    panic!("redis-server did not listen on {port}");
}

async fn replica(key: &KeyFile, store: &str) -> TestServer {
    let mut config = config(limits());
    config.session_key_file = Some(key.0.clone());
    config.snapshot_store = Some(store.to_owned());
    config.snapshot_interval = Duration::from_millis(100);
    TestServer::start_config(config).await
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_client_that_lost_its_replica_resumes_from_the_snapshot_store() {
    let Some(redis) = start_redis().await else {
        return;
    };
    let key = KeyFile::new("store");
    let b = replica(&key, &redis.url).await;
    let frames = frames_90hz(270);
    let (reference, _, _) =
        stream_session(&b.grpc_url(), Encoding::Protobuf, start_params(), &frames).await;
    let reference: Vec<JsonPose> = reference.iter().map(content).collect();
    for (round, (encoding, grpc)) in [(Encoding::Protobuf, true), (Encoding::Json, false)]
        .into_iter()
        .enumerate()
    {
        let a = replica(&key, &redis.url).await;
        let pick = |server: &TestServer| if grpc { server.grpc } else { server.http };
        let upstream = Arc::new(Mutex::new(pick(&a)));
        let front = Switchboard::start(Arc::clone(&upstream)).await;
        let url = match grpc {
            true => format!("grpc://{}", front.addr),
            false => format!("ws://{}/v1/track", front.addr),
        };
        let (mut connection, opened) =
            resume::open(&Target::new(url), encoding, start_params(), 5, |_, _| {})
                .await
                .expect("opens");
        let resume_id = opened.resume_id.clone().expect("a store keeps a resume id");
        send_frames(&connection, frames[..150].to_vec()).await;
        // Every pose of those frames (ticks 0..99), so none is in flight when the line is cut.
        let mut poses = Vec::new();
        while poses.len() < 100 {
            if let Received::Message(JsonServerMessage::Pose(p)) = next(&mut connection).await {
                poses.push(p);
            }
        }
        a.wait_metric_at_least("hmdposer_snapshots_written_total", 1.0)
            .await;
        // The replica is lost to the client (a crash, a network cut): no migrate, no close.
        *upstream.lock().unwrap() = pick(&b);
        front.cut();
        let (rest, others, how) = stream_frames(connection, frames[150..].to_vec()).await;
        poses.extend(rest);
        assert!(
            how.contains("(OK)") || how.starts_with("closed 1000"),
            "{how}"
        );
        let resumed = others.iter().find_map(|m| match m {
            JsonServerMessage::Accepted(a) if a.resumed => Some(a.clone()),
            _ => None,
        });
        let resumed = resumed.unwrap_or_else(|| panic!("grpc {grpc}: not resumed: {others:?}"));
        assert_eq!(
            resumed.resume_id.as_deref(),
            Some(resume_id.as_str()),
            "same store key"
        );
        let got: Vec<JsonPose> = poses.iter().map(content).collect();
        assert_eq!(
            got.len(),
            reference.len(),
            "grpc {grpc}: every tick once, in order"
        );
        assert!(
            got == reference,
            "grpc {grpc}: poses differ from the uninterrupted session"
        );
        b.wait_metric("hmdposer_sessions_resumed_total", round as f64 + 1.0)
            .await;
    }

    // A session that ended leaves nothing behind to resume.
    let mut ended = transport::connect(&b.ws_url(), Encoding::Json, Inbound::Start(start_params()))
        .await
        .unwrap();
    let id = match next(&mut ended).await {
        Received::Message(JsonServerMessage::Accepted(a)) => a.resume_id.unwrap(),
        other => panic!("{other:?}"),
    };
    let (_, _, how) = stream_frames(ended, frames[..60].to_vec()).await;
    assert!(how.starts_with("closed 1000"), "{how}");
    tokio::time::sleep(Duration::from_millis(300)).await;
    for unknown in [id, "0123456789abcdef0123456789abcdef".to_owned()] {
        let start = StartParams {
            resume_id: Some(unknown),
            ..start_params()
        };
        let mut refused = transport::connect(&b.ws_url(), Encoding::Json, Inbound::Start(start))
            .await
            .unwrap();
        match next(&mut refused).await {
            Received::Message(JsonServerMessage::Error(e)) => {
                assert_eq!(e.code, "resume_refused");
                assert_eq!(e.field.as_deref(), Some("start.resume_id"));
                assert!(e.message.contains("no snapshot"), "{}", e.message);
            }
            other => panic!("expected a refusal, got {other:?}"),
        }
    }
    b.wait_metric(
        "hmdposer_sessions_refused_total{reason=\"resume_not_found\"}",
        2.0,
    )
    .await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn with_redis_down_sessions_run_on_and_skipped_snapshots_are_counted() {
    let key = KeyFile::new("down");
    // Nothing listens there.
    let nowhere = format!("redis://127.0.0.1:{}/0", free_port());
    let server = replica(&key, &nowhere).await;
    let frames = frames_90hz(270);
    let mut connection = transport::connect(
        &server.grpc_url(),
        Encoding::Protobuf,
        Inbound::Start(start_params()),
    )
    .await
    .unwrap();
    assert!(matches!(
        next(&mut connection).await,
        Received::Message(JsonServerMessage::Accepted(_))
    ));
    send_frames(&connection, frames[..90].to_vec()).await;
    server
        .wait_metric_at_least(
            "hmdposer_snapshots_skipped_total{reason=\"store_unavailable\"}",
            1.0,
        )
        .await;
    let (poses, _, how) = stream_frames(connection, frames[90..].to_vec()).await;
    assert!(how.contains("(OK)"), "{how}");
    // 270 frames at 90 Hz are 180 ticks; the first 60 or so arrived before the wait.
    assert!(
        poses.last().is_some_and(|p| p.tick_index == 179),
        "every tick was served"
    );
    // Resuming by id needs the store: refused, saying so.
    let start = StartParams {
        resume_id: Some("0123456789abcdef0123456789abcdef".into()),
        ..start_params()
    };
    match transport::connect(
        &server.grpc_url(),
        Encoding::Protobuf,
        Inbound::Start(start),
    )
    .await
    {
        Err(TransportError::Refused(status)) => {
            assert_eq!(status.code(), tonic::Code::FailedPrecondition);
            assert!(status.message().contains("snapshot store"), "{status:?}");
        }
        Ok(_) => panic!("resumed without a store"),
        Err(other) => panic!("{other}"),
    }
    server.stop().await;
}

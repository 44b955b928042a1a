//! Resume across servers: a session checkpointed on one replica and resumed on another, or
//! handed over by a draining replica's `migrate` notice, sends exactly (bit for bit) the poses
//! of an uninterrupted session, over gRPC and WebSocket (JSON and protobuf); the command-line
//! client follows a migration on its own; tokens another server cannot trust are refused.

use std::sync::{Arc, Mutex};
use std::time::Duration;

use hmdposer::client::resume;
use hmdposer::client::transport::{self, Connection, Received, Target, TransportError};
use hmdposer::frame::Frame;
use hmdposer::protocol::{
    Encoding, Inbound, JsonAccepted, JsonNotice, JsonPose, JsonServerMessage, NoticeKind,
    StartParams,
};

use crate::server_support::*;

async fn replica(key: Option<&KeyFile>) -> TestServer {
    let mut config = config(limits());
    config.session_key_file = key.map(|k| k.0.clone());
    TestServer::start_config(config).await
}

async fn accepted(connection: &mut Connection) -> JsonAccepted {
    match next(connection).await {
        Received::Message(JsonServerMessage::Accepted(a)) => a,
        other => panic!("expected accepted, got {other:?}"),
    }
}

/// Poses until a notice of `kind` (returned) or the end of the stream (None).
async fn poses_until(
    connection: &mut Connection,
    kind: NoticeKind,
    poses: &mut Vec<JsonPose>,
) -> Option<JsonNotice> {
    loop {
        match next(connection).await {
            Received::Message(JsonServerMessage::Pose(p)) => poses.push(p),
            Received::Message(JsonServerMessage::Notice(n)) if n.kind == kind => return Some(n),
            Received::Message(_) => {}
            Received::Closed(_) => return None,
        }
    }
}

/// Resumes `notice`'s session on `url`, sends the frames after its input time and `end`, and
/// returns the poses.
async fn resume_on(
    url: &str,
    encoding: Encoding,
    notice: &JsonNotice,
    frames: &[Frame],
) -> Vec<JsonPose> {
    let start = StartParams {
        resume_token: notice.resume_token.clone(),
        ..start_params()
    };
    let mut connection = transport::connect(url, encoding, Inbound::Start(start))
        .await
        .expect("connects");
    let accepted = accepted(&mut connection).await;
    assert!(accepted.resumed);
    assert_eq!(Some(accepted.tick_index), notice.tick_index);
    let after = notice.input_time_s.expect("frames were accepted");
    let rest: Vec<Frame> = frames
        .iter()
        .filter(|f| f.time_s > after)
        .cloned()
        .collect();
    let (poses, _, how) = stream_frames(connection, rest).await;
    assert!(
        how.contains("ended") || how.starts_with("closed 1000"),
        "{how}"
    );
    poses
}

fn assert_continuous(reference: &[JsonPose], before: &[JsonPose], after: &[JsonPose], at: u64) {
    let before: Vec<&JsonPose> = before.iter().filter(|p| p.tick_index < at).collect();
    assert_eq!(
        before.len() as u64,
        at,
        "every pose before the token arrived"
    );
    let joined: Vec<JsonPose> = before.into_iter().chain(after).map(content).collect();
    let reference: Vec<JsonPose> = reference.iter().map(content).collect();
    assert_eq!(
        joined.len(),
        reference.len(),
        "one pose per tick across the move"
    );
    for (got, want) in joined.iter().zip(&reference) {
        assert_eq!(
            got, want,
            "tick {} differs from the uninterrupted session",
            want.tick_index
        );
    }
}

fn transports(a: &TestServer, b: &TestServer) -> [(Encoding, String, String); 3] {
    [
        (Encoding::Protobuf, a.grpc_url(), b.grpc_url()),
        (Encoding::Json, a.ws_url(), b.ws_url()),
        (Encoding::Protobuf, a.ws_url(), b.ws_url()),
    ]
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_checkpointed_session_resumes_bit_for_bit_on_another_replica() {
    let key = KeyFile::new("checkpoint");
    let (a, b) = (replica(Some(&key)).await, replica(Some(&key)).await);
    let frames = frames_90hz(270);
    for (encoding, url_a, url_b) in transports(&a, &b) {
        let (reference, _, _) = stream_session(&url_a, encoding, start_params(), &frames).await;
        let mut first = transport::connect(&url_a, encoding, Inbound::Start(start_params()))
            .await
            .unwrap();
        assert!(!accepted(&mut first).await.resumed);
        send_frames(&first, frames[..131].to_vec()).await;
        first.send.send(Inbound::Checkpoint).await.unwrap();
        let mut before = Vec::new();
        let notice = poses_until(&mut first, NoticeKind::Checkpoint, &mut before)
            .await
            .expect("a checkpoint notice");
        assert!(notice.expires_unix_ms.is_some());
        // The connection is lost: the rest of the session happens on the other replica.
        drop(first);
        let after = resume_on(&url_b, encoding, &notice, &frames).await;
        assert_continuous(&reference, &before, &after, notice.tick_index.unwrap());
    }
    b.wait_metric("hmdposer_sessions_resumed_total", 3.0).await;
    a.wait_metric_at_least("hmdposer_resume_tokens_total", 3.0)
        .await;
}

/// Each checkpoint seals the whole state on the sessions' task: a client asking for one per
/// message gets its burst, then `rate_limited` errors, and its session goes on.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn checkpoints_beyond_the_rate_are_refused_and_the_session_goes_on() {
    let key = KeyFile::new("checkpoint-flood");
    let server = replica(Some(&key)).await;
    let frames = frames_90hz(90);
    let mut connection = transport::connect(
        &server.ws_url(),
        Encoding::Json,
        Inbound::Start(start_params()),
    )
    .await
    .unwrap();
    accepted(&mut connection).await;
    send_frames(&connection, frames[..45].to_vec()).await;
    for _ in 0..12 {
        connection.send.send(Inbound::Checkpoint).await.unwrap();
    }
    let (mut tokens, mut refused) = (0, 0);
    while tokens + refused < 12 {
        match next(&mut connection).await {
            Received::Message(JsonServerMessage::Notice(n)) if n.kind == NoticeKind::Checkpoint => {
                assert!(n.resume_token.is_some());
                tokens += 1;
            }
            Received::Message(JsonServerMessage::Error(e)) => {
                assert_eq!(e.code, "rate_limited", "{e:?}");
                assert!(e.message.contains("checkpoints"), "{}", e.message);
                refused += 1;
            }
            Received::Message(_) => {}
            Received::Closed(how) => panic!("closed: {how}"),
        }
    }
    // Four at once, and a fifth if a second passed on a slow machine.
    assert!((4..=5).contains(&tokens), "{tokens} checkpoints answered");
    server
        .wait_metric("hmdposer_checkpoints_refused_total", refused as f64)
        .await;
    let (poses, _, how) = stream_frames(connection, frames[45..].to_vec()).await;
    assert!(!poses.is_empty(), "the session went on: {how}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_draining_replica_hands_its_sessions_over_with_migrate() {
    let key = KeyFile::new("migrate");
    let b = replica(Some(&key)).await;
    let frames = frames_90hz(270);
    let reference_server = replica(Some(&key)).await;
    for (encoding, url_ref, url_b) in transports(&reference_server, &b) {
        let (reference, _, _) = stream_session(&url_ref, encoding, start_params(), &frames).await;
        let a = replica(Some(&key)).await;
        let url_a = match url_ref.starts_with("grpc") {
            true => a.grpc_url(),
            false => a.ws_url(),
        };
        let mut first = transport::connect(&url_a, encoding, Inbound::Start(start_params()))
            .await
            .unwrap();
        accepted(&mut first).await;
        send_frames(&first, frames[..150].to_vec()).await;
        a.wait_metric("hmdposer_frames_processed_total", 150.0)
            .await;
        let stopping = tokio::spawn(a.stop());
        let mut before = Vec::new();
        let notice = poses_until(&mut first, NoticeKind::Migrate, &mut before)
            .await
            .expect("a migrate notice before the close");
        assert_eq!(
            notice.tick_index,
            Some(before.len() as u64),
            "every pose owed came first"
        );
        assert!(matches!(next(&mut first).await, Received::Closed(_)));
        stopping.await.unwrap();
        let after = resume_on(&url_b, encoding, &notice, &frames).await;
        assert_continuous(&reference, &before, &after, notice.tick_index.unwrap());
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn without_a_shared_key_tokens_stay_home_and_draining_sends_no_migrate() {
    let (a, b) = (replica(None).await, replica(None).await);
    for (encoding, url_a, url_b) in transports(&a, &b) {
        let mut first = transport::connect(&url_a, encoding, Inbound::Start(start_params()))
            .await
            .unwrap();
        accepted(&mut first).await;
        send_frames(&first, frames_90hz(30)).await;
        first.send.send(Inbound::Checkpoint).await.unwrap();
        let notice = poses_until(&mut first, NoticeKind::Checkpoint, &mut Vec::new())
            .await
            .unwrap();
        let start = StartParams {
            resume_token: notice.resume_token.clone(),
            ..start_params()
        };
        match transport::connect(&url_b, encoding, Inbound::Start(start)).await {
            // gRPC refuses the stream itself.
            Err(TransportError::Refused(status)) => {
                assert_eq!(status.code(), tonic::Code::FailedPrecondition);
                assert!(status.message().contains("signature"), "{status:?}");
            }
            Ok(mut refused) => match next(&mut refused).await {
                Received::Message(JsonServerMessage::Error(e)) => {
                    assert_eq!(e.code, "resume_refused", "{e:?}");
                    assert_eq!(e.field.as_deref(), Some("start.resume_token"));
                    assert!(e.message.contains("signature"), "{}", e.message);
                    let closed = next(&mut refused).await;
                    assert!(
                        matches!(&closed, Received::Closed(how) if how.starts_with("closed 1008")),
                        "{closed:?}"
                    );
                }
                other => panic!("expected a refusal, got {other:?}"),
            },
            Err(other) => panic!("{other}"),
        }
    }
    b.wait_metric(
        "hmdposer_sessions_refused_total{reason=\"resume_forged\"}",
        3.0,
    )
    .await;
    let mut held = open_ws_json(&a).await;
    accepted(&mut held).await;
    let stopping = tokio::spawn(a.stop());
    assert_eq!(
        poses_until(&mut held, NoticeKind::Migrate, &mut Vec::new()).await,
        None,
        "a replica with its own key does not hand sessions over"
    );
    stopping.await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_client_follows_a_migration_to_the_next_replica() {
    let key = KeyFile::new("follow");
    let b = replica(Some(&key)).await;
    let frames = frames_90hz(270);
    let (reference, _, _) =
        stream_session(&b.grpc_url(), Encoding::Protobuf, start_params(), &frames).await;
    let reference: Vec<JsonPose> = reference.iter().map(content).collect();
    for (encoding, grpc) in [(Encoding::Protobuf, true), (Encoding::Json, false)] {
        let a = replica(Some(&key)).await;
        let pick = |server: &TestServer| if grpc { server.grpc } else { server.http };
        let upstream = Arc::new(Mutex::new(pick(&a)));
        let front = Switchboard::start(Arc::clone(&upstream)).await.addr;
        let url = match grpc {
            true => format!("grpc://{front}"),
            false => format!("ws://{front}/v1/track"),
        };
        let (mut connection, opened) =
            resume::open(&Target::new(url), encoding, start_params(), 3, |_, _| {})
                .await
                .expect("opens");
        assert!(!opened.resumed);
        send_frames(&connection, frames[..140].to_vec()).await;
        a.wait_metric("hmdposer_frames_processed_total", 140.0)
            .await;
        // The balancer sends new connections to the other replica from now on; this one
        // drains while the client goes on sending.
        *upstream.lock().unwrap() = pick(&b);
        let stopping = tokio::spawn(a.stop());
        let mut poses = Vec::new();
        poses_until(&mut connection, NoticeKind::Draining, &mut poses)
            .await
            .expect("a draining notice");
        let (rest, others, how) = stream_frames(connection, frames[140..].to_vec()).await;
        stopping.await.unwrap();
        poses.extend(rest);
        assert!(
            how.contains("ended") || how.starts_with("closed 1000"),
            "{how}"
        );
        let resumed = others
            .iter()
            .any(|m| matches!(m, JsonServerMessage::Accepted(a) if a.resumed));
        assert!(resumed, "grpc {grpc}: the client resumed ({others:?})");
        let migrated = others
            .iter()
            .any(|m| matches!(m, JsonServerMessage::Notice(n) if n.kind == NoticeKind::Migrate));
        assert!(migrated, "the caller hears the migrate notice too");
        let errors: Vec<_> = others
            .iter()
            .filter(|m| matches!(m, JsonServerMessage::Error(_)))
            .collect();
        assert!(
            errors.is_empty(),
            "frames the drain refused were sent again: {errors:?}"
        );
        let got: Vec<JsonPose> = poses.iter().map(content).collect();
        assert_eq!(
            got.len(),
            reference.len(),
            "grpc {grpc}: one pose per tick across the move"
        );
        assert!(
            got == reference,
            "grpc {grpc}: poses differ from the uninterrupted session"
        );
    }
}

/// `POST /admin/drain?migrate=true` hands every session over without stopping the server: each
/// gets its `migrate` notice and closes, and the replica stays up, cordoned.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_admin_port_hands_sessions_over_on_request() {
    let key = KeyFile::new("admin");
    let mut config = config(limits());
    config.session_key_file = Some(key.0.clone());
    let server = AdminServer::spawn(config).await;
    let (http, admin) = (server.http, server.admin);
    let url = format!("ws://{http}/v1/track");
    let open = || transport::connect(&url, Encoding::Json, Inbound::Start(start_params()));
    let mut sessions = Vec::new();
    for _ in 0..3 {
        let mut connection = loop {
            match open().await {
                Ok(mut c) => match next(&mut c).await {
                    Received::Message(JsonServerMessage::Accepted(_)) => break c,
                    _ => tokio::time::sleep(Duration::from_millis(50)).await,
                },
                Err(_) => tokio::time::sleep(Duration::from_millis(50)).await,
            }
        };
        send_frames(&connection, frames_90hz(20)).await;
        poses_until(&mut connection, NoticeKind::Scenario, &mut Vec::new()).await;
        sessions.push(connection);
    }
    assert_eq!(
        http_request(admin, "POST", "/admin/drain?migrate=true").await,
        200
    );
    for mut connection in sessions {
        let notice = poses_until(&mut connection, NoticeKind::Migrate, &mut Vec::new())
            .await
            .expect("a migrate notice");
        assert!(notice.resume_token.is_some() && notice.input_time_s.is_some());
        assert!(
            matches!(next(&mut connection).await, Received::Closed(how) if how.starts_with("closed 1001"))
        );
    }
    // Still up, cordoned: not ready, and new sessions are refused until DELETE, with a hint
    // to retry at once (on another replica).
    assert_eq!(http_get(admin, "/readyz").await.unwrap().0, 503);
    assert_eq!(http_get(admin, "/healthz").await.unwrap().0, 200);
    let grpc = format!("grpc://{}", server.grpc);
    match transport::connect(&grpc, Encoding::Protobuf, Inbound::Start(start_params())).await {
        Err(TransportError::Refused(status)) => {
            use tonic_types::StatusExt;
            assert_eq!(status.code(), tonic::Code::Unavailable, "{status:?}");
            let retry = status.get_details_retry_info().expect("RetryInfo");
            assert_eq!(retry.retry_delay, Some(Duration::from_millis(100)));
        }
        other => panic!("expected a refusal, got {:?}", other.map(|_| ())),
    }
    server.stop().await;
}

/// A backend relaying several users over one `TrackMany` stream: when the replica drains, every
/// channel gets its `migrate`, the relay stream is opened again through the balancer, and each
/// channel resumes on it with bit-identical poses.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn relay_channels_follow_a_migration_on_a_new_relay_stream() {
    use hmdposer::client::relay::RelaySlot;
    let key = KeyFile::new("relay");
    let (a, b) = (replica(Some(&key)).await, replica(Some(&key)).await);
    let frames = frames_90hz(270);
    let (reference, _, _) =
        stream_session(&b.grpc_url(), Encoding::Protobuf, start_params(), &frames).await;
    let reference: Vec<JsonPose> = reference.iter().map(content).collect();
    let upstream = Arc::new(Mutex::new(a.grpc));
    let front = Switchboard::start(Arc::clone(&upstream)).await;
    let slot = RelaySlot::new(Target::new(format!("grpc://{}", front.addr)));
    let mut channels = Vec::new();
    for _ in 0..3 {
        let (connection, _) = resume::open_channel(Arc::clone(&slot), start_params(), 5, |_, _| {})
            .await
            .expect("a channel opens");
        send_frames(&connection, frames[..140].to_vec()).await;
        channels.push(connection);
    }
    a.wait_metric("hmdposer_frames_processed_total", 3.0 * 140.0)
        .await;
    *upstream.lock().unwrap() = b.grpc;
    let stopping = tokio::spawn(a.stop());
    let mut outcomes = Vec::new();
    for mut connection in channels {
        let mut poses = Vec::new();
        poses_until(&mut connection, NoticeKind::Draining, &mut poses)
            .await
            .expect("a draining notice");
        outcomes.push((connection, poses));
    }
    let mut finished = Vec::new();
    for (connection, mut poses) in outcomes {
        let (rest, others, how) = stream_frames(connection, frames[140..].to_vec()).await;
        assert!(how.contains("(OK)"), "{how}");
        assert!(
            others
                .iter()
                .any(|m| matches!(m, JsonServerMessage::Accepted(a) if a.resumed)),
            "the channel resumed: {how}"
        );
        poses.extend(rest);
        finished.push(poses);
    }
    stopping.await.unwrap();
    for poses in finished {
        let got: Vec<JsonPose> = poses.iter().map(content).collect();
        assert_eq!(
            got.len(),
            reference.len(),
            "one pose per tick across the move"
        );
        assert!(
            got == reference,
            "poses differ from the uninterrupted session"
        );
    }
    b.wait_metric("hmdposer_sessions_resumed_total", 3.0).await;
}

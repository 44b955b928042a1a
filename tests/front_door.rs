//! What a client can make the server hold, attacked with raw sockets: a cross-site WebSocket
//! upgrade, a connection that never starts, a socket that stops reading, a frame flood, a
//! slowloris request, too many connections from one address, oversized echoes and log
//! injection, and a model call that panics. Each test asserts the bound (a refusal code, a
//! close within a time), not only that the server survives.

use std::time::{Duration, Instant};

use futures_util::{SinkExt, StreamExt};
use hmdposer::client::transport::http_get;
use hmdposer::protocol::{self, proto as pb, JsonClientMessage, JsonServerMessage};
use hmdposer::service::config::FaultInjection;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;
use tokio_tungstenite::tungstenite::client::IntoClientRequest;
use tokio_tungstenite::tungstenite::{Error as WsError, Message};

use crate::server_support::*;

async fn upgrade_with_origin(server: &TestServer, origin: Option<&str>) -> Result<(), u16> {
    let mut request = server.ws_url().into_client_request().unwrap();
    if let Some(origin) = origin {
        request
            .headers_mut()
            .insert("origin", origin.parse().unwrap());
    }
    match tokio_tungstenite::connect_async(request).await {
        Ok(_) => Ok(()),
        Err(WsError::Http(response)) => Err(response.status().as_u16()),
        Err(other) => panic!("{other}"),
    }
}

/// Cross-site WebSocket hijacking: a page of another origin may not open sessions; the
/// server's own pages and non-browser clients (no `Origin`) may; listed origins may.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn websocket_upgrades_from_other_origins_are_forbidden() {
    let server = TestServer::start(limits()).await;
    let own = format!("http://{}", server.http);
    assert_eq!(
        upgrade_with_origin(&server, Some("http://evil.example")).await,
        Err(403)
    );
    assert_eq!(upgrade_with_origin(&server, Some(&own)).await, Ok(()));
    assert_eq!(upgrade_with_origin(&server, None).await, Ok(()));
    server.stop().await;

    let mut listed = config(limits());
    listed.cors_origins = vec!["https://app.example".into()];
    let server = TestServer::start_config(listed).await;
    assert_eq!(
        upgrade_with_origin(&server, Some("https://app.example")).await,
        Ok(())
    );
    assert_eq!(
        upgrade_with_origin(&server, Some("https://evil.example")).await,
        Err(403)
    );
    server.stop().await;
}

fn quick_start_timeout() -> hmdposer::service::Config {
    let mut config = config(limits());
    config.start_timeout = Duration::from_millis(300);
    config
}

/// A connection that never sends `start` is closed after the start time-out on both
/// transports: WebSocket with the `timeout` error and close 1008, gRPC DEADLINE_EXCEEDED.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn connections_that_never_start_are_closed() {
    let server = TestServer::start_config(quick_start_timeout()).await;
    let began = Instant::now();
    let (mut socket, _) = tokio_tungstenite::connect_async(server.ws_url())
        .await
        .unwrap();
    let mut error = None;
    let code = loop {
        match tokio::time::timeout(Duration::from_secs(5), socket.next()).await {
            Ok(Some(Ok(Message::Text(t)))) => {
                if let JsonServerMessage::Error(e) = serde_json::from_str(&t).unwrap() {
                    error = Some(e.code);
                }
            }
            Ok(Some(Ok(Message::Close(frame)))) => break frame.map(|f| u16::from(f.code)),
            Ok(Some(Ok(_))) => {}
            other => panic!("no close within 5 s: {other:?}"),
        }
    };
    assert_eq!((error.as_deref(), code), (Some("timeout"), Some(1008)));
    assert!(
        began.elapsed() < Duration::from_secs(3),
        "{:?}",
        began.elapsed()
    );

    let mut client =
        pb::pose_tracker_client::PoseTrackerClient::connect(format!("http://{}", server.grpc))
            .await
            .unwrap();
    let (_keep_open, silent) = tokio::sync::mpsc::channel::<pb::ClientMessage>(1);
    let began = Instant::now();
    let status = client
        .track(tokio_stream::wrappers::ReceiverStream::new(silent))
        .await
        .unwrap_err();
    assert_eq!(status.code(), tonic::Code::DeadlineExceeded, "{status}");
    assert!(
        began.elapsed() < Duration::from_secs(3),
        "{:?}",
        began.elapsed()
    );
    server.stop().await;
}

/// A client that sends frames but never reads its poses: once its socket is full, the
/// writer's send time-out gives up, and the server drops the socket and the session instead
/// of holding them (and their queued poses) for ever.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_websocket_client_that_stops_reading_is_dropped() {
    let mut config = config(limits());
    config.ws_send_timeout = Duration::from_millis(500);
    let server = TestServer::start_config(config).await;
    // A small receive window, so that the server's writes block after little data.
    let socket = tokio::net::TcpSocket::new_v4().unwrap();
    socket.set_recv_buffer_size(4096).unwrap();
    let stream = socket.connect(server.http).await.unwrap();
    let (mut ws, _) = tokio_tungstenite::client_async(server.ws_url(), stream)
        .await
        .unwrap();
    let mut params = start_params();
    params.output.pose6d = true;
    ws.send(text(&JsonClientMessage::Start(protocol::start_to_json(
        &params,
    ))))
    .await
    .unwrap();
    let began = Instant::now();
    for frame in frames_90hz(3000) {
        let message = text(&JsonClientMessage::Frame(Box::new(frame)));
        // The server stops reading once it has given up; so does this client then.
        if tokio::time::timeout(Duration::from_secs(5), ws.send(message))
            .await
            .is_err()
        {
            break;
        }
    }
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    // Everything the server wrote is readable, then the connection is closed: not held.
    let mut raw = ws.into_inner();
    let mut buffer = vec![0u8; 1 << 16];
    let closed = loop {
        match tokio::time::timeout(Duration::from_secs(10), raw.read(&mut buffer)).await {
            Ok(Ok(0)) | Ok(Err(_)) => break true,
            Ok(Ok(_)) => {}
            Err(_) => break false,
        }
    };
    assert!(closed, "the server still holds the socket");
    assert!(
        began.elapsed() < Duration::from_secs(30),
        "{:?}",
        began.elapsed()
    );
    server.stop().await;
}

/// One session flooding frames (20 s of a 90 Hz device sent at once) gets its burst and then
/// `rate_limited`, in-band, once per episode; the session goes on, and its poses stay within
/// the tick budget.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_frame_flood_is_rate_limited_and_the_session_goes_on() {
    let mut limits = limits();
    limits.max_tick_rate = hmdposer::service::rate::DEFAULT_MAX_TICK_RATE;
    let server = TestServer::start(limits).await;
    let began = Instant::now();
    let (poses, others, closed) = stream_session(
        &server.ws_url(),
        hmdposer::protocol::Encoding::Json,
        start_params(),
        &frames_90hz(1800),
    )
    .await;
    let elapsed = began.elapsed().as_secs_f64();
    let limited = others
        .iter()
        .filter(|m| matches!(m, JsonServerMessage::Error(e) if e.code == "rate_limited"))
        .count();
    assert!(limited > 0, "no frame was rate limited");
    // 2 s of burst at 90 ticks/s, then 90 a second (a frame may carry one tick over).
    let budget = 180.0 + 90.0 * elapsed + 2.0;
    assert!(
        (poses.len() as f64) <= budget,
        "{} poses in {elapsed:.2} s",
        poses.len()
    );
    assert!(
        poses.len() >= 170,
        "the burst went through: {}",
        poses.len()
    );
    // One error per episode of dropped frames, not one per frame (a flood of errors).
    let dropped = server
        .metrics()
        .await
        .lines()
        .find_map(|l| l.strip_prefix("hmdposer_frames_rejected_total{reason=\"rate_limited\"} "))
        .and_then(|v| v.parse::<f64>().ok())
        .unwrap_or(0.0);
    assert!(
        dropped > 100.0 * limited as f64,
        "{dropped} dropped, {limited} errors"
    );
    assert!(
        closed.contains("1000"),
        "the session ended normally: {closed}"
    );
    server.stop().await;
}

/// A request whose headers never finish is cut off by the header-read time-out.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_slowloris_request_is_cut_off() {
    let mut config = config(limits());
    config.http.header_read_timeout = Duration::from_millis(300);
    let server = TestServer::start_config(config).await;
    let mut socket = TcpStream::connect(server.http).await.unwrap();
    let began = Instant::now();
    socket
        .write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: ")
        .await
        .unwrap();
    let mut buffer = [0u8; 1024];
    let read = tokio::time::timeout(Duration::from_secs(5), socket.read(&mut buffer)).await;
    assert!(
        matches!(read, Ok(Ok(_)) | Ok(Err(_))),
        "still open after 5 s"
    );
    assert!(
        began.elapsed() < Duration::from_secs(3),
        "{:?}",
        began.elapsed()
    );
    server.stop().await;
}

/// One address may hold `--max-connections-per-ip` HTTP connections; the next is closed at
/// once and counted, and a slot frees when a connection closes.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn connections_per_address_are_bounded() {
    let mut config = config(limits());
    config.http.max_connections_per_ip = 3;
    let server = TestServer::start_config(config).await;
    let mut held = Vec::new();
    for _ in 0..3 {
        held.push(TcpStream::connect(server.http).await.unwrap());
    }
    let mut extra = TcpStream::connect(server.http).await.unwrap();
    let mut buffer = [0u8; 16];
    let read = tokio::time::timeout(Duration::from_secs(5), extra.read(&mut buffer)).await;
    assert!(matches!(read, Ok(Ok(0)) | Ok(Err(_))), "{read:?}");
    held.pop();
    // The freed slot serves a request (the guard drops when the server notices the close).
    let mut served = None;
    for _ in 0..50 {
        if let Ok((200, body)) = http_get(server.http, "/metrics").await {
            served = Some(body);
            break;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    let metrics = served.expect("a slot frees");
    // The extra connection, and any retry above that came before the slot was freed.
    let refused = metric_value(
        &metrics,
        r#"hmdposer_connections_refused_total{port="http",reason="too_many_from_address"}"#,
    );
    assert!(refused >= Some(1.0), "{metrics}");
    server.stop().await;
}

/// Client input quoted in an error is bounded, and `client_session_id` (it is logged) is
/// limited in length and alphabet.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn echoes_are_bounded_and_log_fields_are_checked() {
    let server = TestServer::start(limits()).await;
    let first_error = |message: String| {
        let url = server.ws_url();
        async move {
            let (mut socket, _) = tokio_tungstenite::connect_async(url).await.unwrap();
            socket.send(Message::Text(message.into())).await.unwrap();
            loop {
                match socket.next().await.expect("an answer").unwrap() {
                    Message::Text(t) => match serde_json::from_str(&t).unwrap() {
                        JsonServerMessage::Error(e) => break e,
                        other => panic!("{other:?}"),
                    },
                    Message::Close(_) => panic!("closed without an error"),
                    _ => {}
                }
            }
        }
    };
    let long_field = "x".repeat(100_000);
    let error = first_error(format!(r#"{{"start":{{"{long_field}":1}}}}"#)).await;
    assert!(
        error.message.len() < 700,
        "{} bytes echoed",
        error.message.len()
    );
    for id in ["forged\nINFO line", &"a".repeat(65)] {
        let start = serde_json::json!({"start": {"client_session_id": id}});
        let error = first_error(start.to_string()).await;
        assert_eq!(error.code, "invalid_start");
        assert_eq!(error.field.as_deref(), Some("start.client_session_id"));
    }
    server.stop().await;
}

/// A model call that panics closes the sessions of its batch with `internal` (close 1011);
/// the worker survives, is counted, and serves the next session; health and readiness stay
/// up.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_panicking_model_call_fails_only_its_sessions() {
    let mut limits = limits();
    limits.fault_injection = Some(FaultInjection {
        panic_for_client: "crash-me".into(),
    });
    let server = TestServer::start(limits).await;
    let mut doomed = start_params();
    doomed.client_session_id = "crash-me".into();
    let frames = frames_90hz(30);
    let (poses, _, closed) =
        stream_session(&server.ws_url(), protocol::Encoding::Json, doomed, &frames).await;
    assert!(poses.is_empty(), "{} poses", poses.len());
    assert!(closed.contains("1011"), "{closed}");
    server
        .wait_metric("hmdposer_worker_panics_total", 1.0)
        .await;
    let (poses, _, closed) = stream_session(
        &server.ws_url(),
        protocol::Encoding::Json,
        start_params(),
        &frames,
    )
    .await;
    assert_eq!(
        poses.len(),
        replay(&frames, &start_params()).len(),
        "{closed}"
    );
    for path in ["/healthz", "/readyz"] {
        assert_eq!(http_get(server.http, path).await.unwrap().0, 200, "{path}");
    }
    server.stop().await;
}

/// A relay message's entries decode small: 256 KB of empty entries (2 bytes each on the wire)
/// must not decode into tens of megabytes, as they did when each entry held a whole
/// `ClientMessage` inline.
#[test]
fn relay_entries_decode_small() {
    let entry = std::mem::size_of::<pb::ChannelClientMessage>();
    let inline = std::mem::size_of::<pb::ClientMessage>();
    println!("ChannelClientMessage {entry} bytes; a ClientMessage inline would be {inline}");
    assert!(entry <= 16, "{entry}");
    let entries = protocol::MAX_CLIENT_MESSAGE_BYTES / 2;
    assert!(entries * entry <= 2 << 20, "{} bytes", entries * entry);
}

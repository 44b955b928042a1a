//! Whole-server test over WebSocket: JSON and protobuf sessions equal replay; malformed
//! messages and invalid frames are answered with an error naming the problem, and the session
//! continues; close codes.

use crate::server_support::*;
use futures_util::{SinkExt, StreamExt};
use hmdposer::protocol::Encoding;
use hmdposer::protocol::{self, JsonClientMessage, JsonServerMessage};
use tokio_tungstenite::tungstenite::Message;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn json_and_binary_sessions_match_replay() {
    let server = TestServer::start(limits()).await;
    let frames = frames_90hz(240);
    let params = start_params();
    let expected = replay(&frames, &params);
    assert!(expected.len() >= 159, "{} ticks", expected.len());
    for encoding in [Encoding::Json, Encoding::Protobuf] {
        let (poses, others, closed) =
            stream_session(&server.ws_url(), encoding, params.clone(), &frames).await;
        assert!(
            matches!(others[0], JsonServerMessage::Accepted(_)),
            "{others:?}"
        );
        assert!(closed.starts_with("closed 1000"), "{encoding:?}: {closed}");
        assert_matches_replay(&poses, &expected);
    }
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn smoothed_sessions_match_replay_on_every_transport() {
    let server = TestServer::start(limits()).await;
    let frames = frames_90hz(120);
    let mut params = start_params();
    params.output.smoothing = Some(hmdposer::smoothing::Smoothing::new(1.0, 0.5).unwrap());
    let expected = replay(&frames, &params);
    assert_ne!(
        expected,
        replay(&frames, &start_params()),
        "smoothing changes the poses"
    );
    for (url, encoding) in [
        (server.ws_url(), Encoding::Json),
        (server.ws_url(), Encoding::Protobuf),
        (server.grpc_url(), Encoding::Protobuf),
    ] {
        let (poses, _, _) = stream_session(&url, encoding, params.clone(), &frames).await;
        assert_matches_replay(&poses, &expected);
    }
    server.stop().await;
}

async fn next_json(
    socket: &mut (impl StreamExt<Item = Result<Message, tokio_tungstenite::tungstenite::Error>> + Unpin),
) -> Option<JsonServerMessage> {
    loop {
        match socket.next().await?.ok()? {
            Message::Text(t) => return Some(serde_json::from_str(&t).unwrap()),
            Message::Close(_) => return None,
            _ => {}
        }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn malformed_messages_get_errors_and_the_session_continues() {
    let server = TestServer::start(limits()).await;
    let (mut socket, _) = tokio_tungstenite::connect_async(server.ws_url())
        .await
        .unwrap();
    let start = JsonClientMessage::Start(protocol::start_to_json(&start_params()));
    socket.send(text(&start)).await.unwrap();
    assert!(matches!(
        next_json(&mut socket).await,
        Some(JsonServerMessage::Accepted(_))
    ));
    let frames = frames_90hz(30);
    for (i, frame) in frames.iter().enumerate() {
        socket
            .send(text(&JsonClientMessage::Frame(Box::new(frame.clone()))))
            .await
            .unwrap();
        if i == 10 {
            socket
                .send(Message::Text("{\"frame\": 3".into()))
                .await
                .unwrap();
            socket
                .send(Message::Binary(vec![1u8, 2, 3].into()))
                .await
                .unwrap();
            // JSON cannot carry a NaN; a zero quaternion is the invalid value it can carry.
            let mut bad = frame.clone();
            bad.time_s += 0.001;
            bad.head.as_mut().unwrap().orientation = [0.0; 4];
            socket
                .send(text(&JsonClientMessage::Frame(Box::new(bad))))
                .await
                .unwrap();
        }
    }
    socket.send(text(&JsonClientMessage::End {})).await.unwrap();
    let mut errors = Vec::new();
    let mut ticks = Vec::new();
    while let Some(message) = next_json(&mut socket).await {
        match message {
            JsonServerMessage::Error(e) => errors.push(e),
            JsonServerMessage::Pose(p) => ticks.push(p.tick_index),
            _ => {}
        }
    }
    assert_eq!(errors.len(), 3, "{errors:?}");
    assert_eq!(errors[0].code, "invalid_message");
    assert!(errors[0].message.contains("JSON"), "{}", errors[0].message);
    assert_eq!(errors[1].code, "invalid_message");
    assert!(
        errors[1].message.contains("binary"),
        "{}",
        errors[1].message
    );
    assert_eq!(errors[2].code, "invalid_frame");
    assert!(
        errors[2].field.as_deref().unwrap_or("").starts_with("head"),
        "{:?}",
        errors[2]
    );
    let expected: Vec<u64> = (0..ticks.len() as u64).collect();
    assert_eq!(ticks, expected);
    assert!(ticks.len() >= 19);
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn first_message_must_be_start_close_1008() {
    let server = TestServer::start(limits()).await;
    let (mut socket, _) = tokio_tungstenite::connect_async(server.ws_url())
        .await
        .unwrap();
    socket.send(text(&JsonClientMessage::End {})).await.unwrap();
    let mut code = None;
    while let Some(Ok(message)) = socket.next().await {
        if let Message::Close(Some(frame)) = message {
            code = Some(u16::from(frame.code));
        }
    }
    assert_eq!(code, Some(1008));
    server.stop().await;
}

/// Calibration over a JSON socket: refused with a reason when there is nothing to measure, set
/// explicitly with a `calibrated` notice, and the session streams on either way.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn calibration_is_answered_in_order_and_the_session_continues() {
    use hmdposer::calibration::Calibration;
    use hmdposer::client::transport::Received;
    use hmdposer::protocol::{Inbound, NoticeKind};

    let server = TestServer::start(limits()).await;
    let mut connection = open_ws_json(&server).await;
    let frames = frames_90hz(60);
    let quarter_turn = glam::DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2);
    for (i, frame) in frames.into_iter().enumerate() {
        connection
            .send
            .send(Inbound::Frame(Box::new(frame)))
            .await
            .unwrap();
        if i == 20 {
            // The demo user walks with the arms down: not a T-pose to measure the span from.
            let t_pose = Inbound::Calibrate(Calibration::TPose);
            connection.send.send(t_pose).await.unwrap();
            let offsets = Calibration::Offsets([None, None, Some(quarter_turn)]);
            connection
                .send
                .send(Inbound::Calibrate(offsets))
                .await
                .unwrap();
        }
    }
    connection.send.send(Inbound::End).await.unwrap();
    let (mut error, mut notice, mut ticks) = (None, None, Vec::new());
    loop {
        match connection.receive.recv().await.expect("stream open") {
            Received::Message(JsonServerMessage::Error(e)) => error = Some((e, ticks.len())),
            Received::Message(JsonServerMessage::Notice(n)) => notice = Some((n, ticks.len())),
            Received::Message(JsonServerMessage::Pose(p)) => ticks.push(p.tick_index),
            Received::Message(_) => {}
            Received::Closed(_) => break,
        }
    }
    let (error, error_at) = error.expect("the T-pose calibration is refused");
    assert_eq!(error.code, "invalid_message");
    assert_eq!(error.field.as_deref(), Some("calibrate"));
    assert!(
        error.message.contains("hold both arms out"),
        "{}",
        error.message
    );
    let (notice, notice_at) = notice.expect("the explicit offsets are confirmed");
    assert_eq!(notice.kind, NoticeKind::Calibrated);
    assert!(
        notice
            .message
            .contains("pelvis_imu [0.0000, 0.7071, 0.0000, 0.7071]"),
        "{}",
        notice.message
    );
    assert!(error_at <= notice_at, "answers in order");
    // Answers to control messages are immediate (poses of earlier frames may still be in a
    // model call); poses go on after them, every tick once, in order.
    assert!(notice_at < ticks.len(), "{notice_at} of {}", ticks.len());
    assert_eq!(ticks, (0..ticks.len() as u64).collect::<Vec<_>>());
    server.stop().await;
}

//! VMC over OSC (`--vmc-target`, `start.output.vmc_target`): a session's poses arrive at the
//! operator's UDP receiver as OSC bundles decoded by rosc (every bone, the hips equal to the
//! session's own Unity-humanoid output, one time stamp per pose), and a client can only name a
//! configured target, never give an address.

use std::net::UdpSocket;
use std::time::{Duration, Instant};

use futures_util::{SinkExt, StreamExt};
use hmdposer::protocol::{Encoding, JsonServerMessage};
use hmdposer::rig::{Rig, UNITY_BONES};
use hmdposer::service::vmc::{self, BONE_ADDRESS, OK_ADDRESS, ROOT_ADDRESS, TIME_ADDRESS};
use rosc::{OscMessage, OscPacket, OscType};
use tokio_tungstenite::tungstenite::Message;

use crate::server_support::{self as support, TestServer};

/// Every OSC message that reaches `socket` until `frames` time stamps came (or 20 s passed).
fn receive(socket: &UdpSocket, frames: usize) -> Vec<OscMessage> {
    socket
        .set_read_timeout(Some(Duration::from_millis(200)))
        .unwrap();
    let deadline = Instant::now() + Duration::from_secs(20);
    let mut messages: Vec<OscMessage> = Vec::new();
    let mut buffer = [0u8; 65536];
    let stamps = |m: &[OscMessage]| m.iter().filter(|m| m.addr == TIME_ADDRESS).count();
    while stamps(&messages) < frames && Instant::now() < deadline {
        let Ok(n) = socket.recv(&mut buffer) else {
            continue;
        };
        assert!(n <= vmc::MAX_DATAGRAM_BYTES, "a {n}-byte datagram");
        let (rest, packet) = rosc::decoder::decode_udp(&buffer[..n]).expect("valid OSC");
        assert!(rest.is_empty());
        let OscPacket::Bundle(bundle) = packet else {
            panic!("VMC frames come as bundles");
        };
        for packet in bundle.content {
            let OscPacket::Message(m) = packet else {
                panic!("no nested bundles");
            };
            messages.push(m);
        }
    }
    messages
}

fn floats(args: &[OscType]) -> Vec<f32> {
    args.iter().map(|a| a.clone().float().unwrap()).collect()
}

#[tokio::test]
async fn a_session_naming_a_target_streams_its_poses_there_as_vmc() {
    let receiver = UdpSocket::bind("127.0.0.1:0").unwrap();
    let mut config = support::config(support::limits());
    let target = format!("studio={}", receiver.local_addr().unwrap());
    config.vmc_targets = vmc::parse_targets(&[target]).unwrap();
    let server = TestServer::start_config(config).await;
    let frames = support::frames_90hz(60);
    let mut params = support::start_params();
    params.output.rig = Rig::UnityHumanoid;
    params.vmc_target = Some("studio".into());
    // Read while the session runs: a burst left unread would overflow the socket's buffer.
    // 60 frames at 90 Hz make 40 ticks.
    let ticks = 40;
    let reading = tokio::task::spawn_blocking(move || receive(&receiver, ticks));
    let (poses, _, _) =
        support::stream_session(&server.ws_url(), Encoding::Json, params, &frames).await;
    assert_eq!(poses.len(), ticks);
    let messages = reading.await.unwrap();

    // Frame by frame: root, 22 bones, time, OK.
    let per_frame = 1 + UNITY_BONES.len() + 2;
    assert_eq!(
        messages.len(),
        poses.len() * per_frame,
        "nothing lost on loopback"
    );
    for (pose, frame) in poses.iter().zip(messages.chunks(per_frame)) {
        assert_eq!(frame[0].addr, ROOT_ADDRESS);
        let bones = &frame[1..1 + UNITY_BONES.len()];
        for (m, name) in bones.iter().zip(UNITY_BONES) {
            assert_eq!(m.addr, BONE_ADDRESS);
            assert_eq!(m.args[0].clone().string().unwrap(), name);
        }
        // The hips: at the session's root position, turned as its Unity-humanoid hips; every
        // other bone's rotation is its `rig_quats` entry too.
        let rig = pose.rig_quats.as_ref().expect("unity-humanoid bones");
        let hips = floats(&bones[0].args[1..]);
        assert_eq!(hips[..3], pose.root_position);
        for (m, q) in bones.iter().zip(rig) {
            assert_eq!(floats(&m.args[4..]), q);
        }
        let time = &frame[per_frame - 2];
        assert_eq!(time.addr, TIME_ADDRESS);
        assert_eq!(time.args, [OscType::Float(pose.tick_time_s as f32)]);
        assert_eq!(frame[per_frame - 1].addr, OK_ADDRESS);
    }
    // A frame needs two datagrams of at most 1200 bytes.
    let metrics = server.metrics().await;
    let sent = support::metric_value(&metrics, "hmdposer_vmc_datagrams_sent_total").unwrap();
    assert_eq!(sent, 2.0 * (messages.len() / per_frame) as f64, "{sent}");
    server.stop().await;
}

/// The error a WebSocket start is answered with.
async fn start_error(server: &TestServer, output: &str) -> (String, Option<String>, String) {
    let (mut socket, _) = tokio_tungstenite::connect_async(server.ws_url())
        .await
        .unwrap();
    let start = format!(r#"{{"start":{{"output":{output}}}}}"#);
    socket.send(Message::Text(start.into())).await.unwrap();
    loop {
        match socket.next().await.expect("an answer").unwrap() {
            Message::Text(t) => match serde_json::from_str(&t).unwrap() {
                JsonServerMessage::Error(e) => return (e.code, e.field, e.message),
                other => panic!("{output}: {other:?}"),
            },
            Message::Close(_) => panic!("{output}: closed without an error"),
            _ => {}
        }
    }
}

#[tokio::test]
async fn clients_name_configured_targets_never_addresses() {
    let mut config = support::config(support::limits());
    config.vmc_targets = vmc::parse_targets(&["studio=127.0.0.1:39539".into()]).unwrap();
    let server = TestServer::start_config(config).await;
    let cases = [
        (r#"{"vmc_target":"127.0.0.1:9000"}"#, "never an address"),
        (r#"{"vmc_target":"evil.example.com"}"#, "never an address"),
        (r#"{"vmc_target":"other"}"#, "it has studio"),
    ];
    for (output, words) in cases {
        let (code, field, message) = start_error(&server, output).await;
        assert_eq!(code, "invalid_start", "{output}");
        assert_eq!(field.as_deref(), Some("start.output.vmc_target"));
        assert!(message.contains(words), "{output}: {message}");
    }
    server.stop().await;
    // A server without targets refuses every name.
    let server = TestServer::start(support::limits()).await;
    let (_, field, message) = start_error(&server, r#"{"vmc_target":"studio"}"#).await;
    assert_eq!(field.as_deref(), Some("start.output.vmc_target"));
    assert!(message.contains("has none"), "{message}");
    server.stop().await;
}

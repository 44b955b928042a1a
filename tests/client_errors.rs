//! Errors that reach the client, on raw sockets (the client library would refuse to send such
//! input): a gRPC message that is not a valid protobuf is answered in-band and the session goes
//! on; one over the size limit, or a WebSocket frame over it or not valid UTF-8, gets the poses
//! owed, then the error with its status or close code (never 1000); an undecodable first
//! message is INVALID_ARGUMENT.

use futures_util::{SinkExt, StreamExt};
use hmdposer::frame::Frame;
use hmdposer::protocol::proto as pb;
use hmdposer::protocol::{
    self, Inbound, JsonClientMessage, JsonServerMessage, MAX_CLIENT_MESSAGE_BYTES,
};
use prost::bytes::BufMut;
use prost::Message as _;
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;
use tokio_tungstenite::tungstenite::protocol::frame::coding::{Data, OpCode};
use tokio_tungstenite::tungstenite::protocol::frame::Frame as WsFrame;
use tokio_tungstenite::tungstenite::Message;
use tonic::codec::{Codec, DecodeBuf, Decoder, EncodeBuf, Encoder};
use tonic::Status;

use crate::server_support::*;

/// Sends raw bytes as gRPC messages and reads `ServerMessage`s.
#[derive(Default)]
struct RawCodec;

struct RawEncoder;
struct ServerDecoder;

impl Codec for RawCodec {
    type Encode = Vec<u8>;
    type Decode = pb::ServerMessage;
    type Encoder = RawEncoder;
    type Decoder = ServerDecoder;
    fn encoder(&mut self) -> RawEncoder {
        RawEncoder
    }
    fn decoder(&mut self) -> ServerDecoder {
        ServerDecoder
    }
}

impl Encoder for RawEncoder {
    type Item = Vec<u8>;
    type Error = Status;
    fn encode(&mut self, item: Vec<u8>, dst: &mut EncodeBuf<'_>) -> Result<(), Status> {
        dst.put_slice(&item);
        Ok(())
    }
}

impl Decoder for ServerDecoder {
    type Item = pb::ServerMessage;
    type Error = Status;
    fn decode(&mut self, src: &mut DecodeBuf<'_>) -> Result<Option<Self::Item>, Status> {
        pb::ServerMessage::decode(src)
            .map(Some)
            .map_err(|e| Status::internal(e.to_string()))
    }
}

/// What a raw `Track` stream heard: poses, in-band error codes, and how it ended.
#[derive(Debug, Default)]
struct Heard {
    poses: usize,
    errors: Vec<pb::Error>,
    status: Option<Status>,
}

fn frame_bytes(frame: &Frame) -> Vec<u8> {
    protocol::client_message_to_proto(Inbound::Frame(Box::new(frame.clone()))).encode_to_vec()
}

/// A `Track` stream of `messages` (then a half-close), read to its end.
async fn raw_track(server: &TestServer, messages: Vec<Vec<u8>>) -> Result<Heard, Status> {
    let channel = tonic::transport::Channel::from_shared(server.grpc_url().replace("grpc", "http"))
        .unwrap()
        .connect()
        .await
        .unwrap();
    let mut grpc = tonic::client::Grpc::new(channel);
    let (tx, rx) = mpsc::channel(messages.len() + 1);
    for message in messages {
        tx.send(message).await.unwrap();
    }
    drop(tx);
    grpc.ready().await.unwrap();
    let path =
        tonic::codegen::http::uri::PathAndQuery::from_static("/hmdposer.v1.PoseTracker/Track");
    let response = grpc
        .streaming(tonic::Request::new(ReceiverStream::new(rx)), path, RawCodec)
        .await?;
    let mut stream = response.into_inner();
    let mut heard = Heard::default();
    loop {
        match stream.message().await {
            Ok(Some(message)) => match message.message {
                Some(pb::server_message::Message::Pose(_)) => heard.poses += 1,
                Some(pb::server_message::Message::Error(e)) => heard.errors.push(e),
                _ => {}
            },
            Ok(None) => return Ok(heard),
            Err(status) => {
                heard.status = Some(status);
                return Ok(heard);
            }
        }
    }
}

fn start_bytes() -> Vec<u8> {
    protocol::client_message_to_proto(Inbound::Start(start_params())).encode_to_vec()
}

/// Field 1 (`start`) as a length-delimited value that runs past the message's end.
const GARBAGE: [u8; 3] = [0x0a, 0x7f, 0x01];

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn grpc_an_undecodable_message_is_answered_and_the_session_goes_on() {
    let server = TestServer::start(limits()).await;
    let frames = frames_90hz(60);
    let mut messages = vec![start_bytes()];
    messages.extend(frames[..30].iter().map(frame_bytes));
    messages.push(GARBAGE.to_vec());
    messages.extend(frames[30..].iter().map(frame_bytes));
    let heard = raw_track(&server, messages).await.unwrap();
    assert!(heard.status.is_none(), "{heard:?}");
    assert_eq!(heard.errors.len(), 1, "{heard:?}");
    assert_eq!(heard.errors[0].code, pb::ErrorCode::InvalidMessage as i32);
    assert!(
        heard.errors[0].message.contains("bad protobuf"),
        "{heard:?}"
    );
    assert_eq!(heard.poses, replay(&frames, &start_params()).len());
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn grpc_an_oversized_message_ends_the_stream_after_the_poses_owed() {
    let server = TestServer::start(limits()).await;
    let frames = frames_90hz(30);
    let owed = replay(&frames, &start_params()).len();
    assert!(owed > 10);
    for size in [300 * 1024, 1024 * 1024] {
        assert!(size > MAX_CLIENT_MESSAGE_BYTES);
        let mut messages = vec![start_bytes()];
        messages.extend(frames.iter().map(frame_bytes));
        messages.push(vec![0; size]);
        let heard = raw_track(&server, messages).await.unwrap();
        let status = heard
            .status
            .as_ref()
            .expect("the stream ends with a status");
        assert_eq!(status.code(), tonic::Code::ResourceExhausted, "{status:?}");
        assert!(status.message().contains("too large"), "{status:?}");
        assert_eq!(heard.poses, owed, "{size} bytes: every pose owed first");
    }
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    let metrics = server.metrics().await;
    let closed = "hmdposer_sessions_closed_total{reason=\"message_too_large\"}";
    assert_eq!(metric_value(&metrics, closed), Some(2.0), "{metrics}");
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn grpc_an_undecodable_first_message_is_invalid_argument() {
    let server = TestServer::start(limits()).await;
    let status = raw_track(&server, vec![GARBAGE.to_vec()])
        .await
        .expect_err("refused");
    assert_eq!(status.code(), tonic::Code::InvalidArgument, "{status:?}");
    assert!(status.message().contains("bad protobuf"), "{status:?}");
    server.stop().await;
}

/// A JSON WebSocket session of `frames`, then `bad`, read to its close frame.
async fn ws_then(server: &TestServer, frames: &[Frame], bad: Message) -> (usize, Vec<String>, u16) {
    let (mut socket, _) = tokio_tungstenite::connect_async(server.ws_url())
        .await
        .unwrap();
    let start = JsonClientMessage::Start(protocol::start_to_json(&start_params()));
    socket.send(text(&start)).await.unwrap();
    for frame in frames {
        let frame = JsonClientMessage::Frame(Box::new(frame.clone()));
        socket.send(text(&frame)).await.unwrap();
    }
    socket.send(bad).await.unwrap();
    let (mut poses, mut errors) = (0, Vec::new());
    loop {
        match socket.next().await.expect("a close frame").unwrap() {
            Message::Text(t) => match serde_json::from_str(&t).unwrap() {
                JsonServerMessage::Pose(_) => poses += 1,
                JsonServerMessage::Error(e) => errors.push(e.code),
                _ => {}
            },
            Message::Close(frame) => {
                let code = frame.map_or(0, |f| u16::from(f.code));
                return (poses, errors, code);
            }
            _ => {}
        }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn ws_invalid_utf8_and_oversized_messages_close_with_their_codes() {
    let server = TestServer::start(limits()).await;
    let frames = frames_90hz(30);
    let owed = replay(&frames, &start_params()).len();
    let not_utf8 = Message::Frame(WsFrame::message(
        vec![b'{', 0xff, 0xfe, b'}'],
        OpCode::Data(Data::Text),
        true,
    ));
    let (poses, errors, code) = ws_then(&server, &frames, not_utf8).await;
    assert_eq!((poses, code), (owed, 1007), "{errors:?}");
    assert_eq!(errors, ["invalid_message"]);
    let oversized = Message::Binary(vec![0u8; MAX_CLIENT_MESSAGE_BYTES + 1].into());
    let (poses, errors, code) = ws_then(&server, &frames, oversized).await;
    assert_eq!((poses, code), (owed, 1009), "{errors:?}");
    assert_eq!(errors, ["resource_exhausted"]);
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    server.stop().await;
}

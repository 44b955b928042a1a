//! Client transports: gRPC, WebSocket JSON and WebSocket protobuf, each turned into the same
//! pair of channels (client messages out, decoded server messages in).

use futures_util::{SinkExt, StreamExt};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;
use tokio_tungstenite::tungstenite::Message;

use crate::protocol::proto::pose_tracker_client::PoseTrackerClient;
use crate::protocol::{
    client_message_to_proto, server_message_to_json, Encoded, Encoding, Inbound, JsonServerMessage,
    Payload,
};

/// What the client hears from the server, whatever the transport.
// Each value is moved once through a channel; boxing would cost an allocation per pose.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Received {
    Message(JsonServerMessage),
    /// The stream ended; the text says how (status or close code and reason).
    Closed(String),
}

/// An open session stream.
pub struct Connection {
    pub send: mpsc::Sender<Inbound>,
    pub receive: mpsc::Receiver<Received>,
}

#[derive(Debug, thiserror::Error)]
pub enum TransportError {
    #[error("unsupported URL {0:?}: use grpc://host:port or ws://host:port/v1/track")]
    Url(String),
    #[error("gRPC connection: {0}")]
    Grpc(#[from] tonic::transport::Error),
    #[error("gRPC stream refused: {0}")]
    Refused(#[from] tonic::Status),
    #[error("WebSocket connection: {0}")]
    WebSocket(#[from] tokio_tungstenite::tungstenite::Error),
    #[error("the relay stream is closed")]
    RelayClosed,
}

pub(super) const CHANNEL: usize = 256;

/// Opens a session stream to `url` and sends `start` as its first message.
pub async fn connect(
    url: &str,
    encoding: Encoding,
    start: Inbound,
) -> Result<Connection, TransportError> {
    if let Some(rest) = url.strip_prefix("grpc://") {
        connect_grpc(format!("http://{rest}"), start).await
    } else if url.starts_with("ws://") || url.starts_with("wss://") {
        connect_ws(url, encoding, start).await
    } else {
        Err(TransportError::Url(url.to_owned()))
    }
}

async fn connect_grpc(endpoint: String, start: Inbound) -> Result<Connection, TransportError> {
    let mut client = PoseTrackerClient::connect(endpoint).await?;
    let (send, mut outgoing) = mpsc::channel::<Inbound>(CHANNEL);
    let (proto_tx, proto_rx) = mpsc::channel(CHANNEL);
    proto_tx
        .send(client_message_to_proto(start))
        .await
        .expect("the receiver is alive");
    tokio::spawn(async move {
        while let Some(message) = outgoing.recv().await {
            if proto_tx
                .send(client_message_to_proto(message))
                .await
                .is_err()
            {
                return;
            }
        }
    });
    let mut incoming = client
        .track(ReceiverStream::new(proto_rx))
        .await?
        .into_inner();
    let (received_tx, receive) = mpsc::channel(CHANNEL);
    tokio::spawn(async move {
        let closed = loop {
            // A caller that dropped its receiver is gone: stop reading, which resets the stream.
            let next = tokio::select! {
                next = incoming.message() => next,
                _ = received_tx.closed() => return,
            };
            match next {
                Ok(Some(message)) => {
                    if let Some(json) = server_message_to_json(message) {
                        if received_tx.send(Received::Message(json)).await.is_err() {
                            return;
                        }
                    }
                }
                Ok(None) => break "stream ended (OK)".to_owned(),
                Err(status) => break format!("stream ended: {status}"),
            }
        };
        let _ = received_tx.send(Received::Closed(closed)).await;
    });
    Ok(Connection { send, receive })
}

async fn connect_ws(
    url: &str,
    encoding: Encoding,
    start: Inbound,
) -> Result<Connection, TransportError> {
    let (socket, _response) = tokio_tungstenite::connect_async(url).await?;
    let (mut sink, mut stream) = socket.split();
    let (send, mut outgoing) = mpsc::channel::<Inbound>(CHANNEL);
    let encode = move |message: Inbound| match encoding.encode_client(message) {
        Encoded::Text(text) => Message::Text(text.into()),
        Encoded::Binary(bytes) => Message::Binary(bytes.into()),
    };
    sink.send(encode(start)).await?;
    tokio::spawn(async move {
        while let Some(message) = outgoing.recv().await {
            if sink.send(encode(message)).await.is_err() {
                return;
            }
        }
        // Keep the socket open (the sink is dropped here, not closed) so the server can
        // finish sending the poses of the last ticks.
    });
    let (received_tx, receive) = mpsc::channel(CHANNEL);
    tokio::spawn(async move {
        let closed = loop {
            // A caller that dropped its receiver is gone: stop reading, which drops the socket.
            let next = tokio::select! {
                next = stream.next() => next,
                _ = received_tx.closed() => return,
            };
            let message = match next {
                None => break "socket ended".to_owned(),
                Some(Err(e)) => break format!("socket failed: {e}"),
                Some(Ok(message)) => message,
            };
            let decoded = match message {
                Message::Text(text) => Encoding::decode_server(Payload::Text(text.as_str())),
                Message::Binary(bytes) => Encoding::decode_server(Payload::Binary(&bytes)),
                Message::Close(frame) => {
                    break match frame {
                        Some(f) => format!("closed {} {}", u16::from(f.code), f.reason.as_str()),
                        None => "closed".to_owned(),
                    }
                }
                _ => None,
            };
            if let Some(json) = decoded {
                if received_tx.send(Received::Message(json)).await.is_err() {
                    return;
                }
            }
        };
        let _ = received_tx.send(Received::Closed(closed)).await;
    });
    Ok(Connection { send, receive })
}

/// A bare HTTP/1.0 GET returning status and body: enough for the server's probes and /metrics
/// (readiness checks and tests need no HTTP client dependency).
pub async fn http_get(addr: std::net::SocketAddr, path: &str) -> std::io::Result<(u16, String)> {
    let mut stream = tokio::net::TcpStream::connect(addr).await?;
    let request = format!("GET {path} HTTP/1.0\r\nHost: {addr}\r\n\r\n");
    stream.write_all(request.as_bytes()).await?;
    let mut response = String::new();
    stream.read_to_string(&mut response).await?;
    let status = response
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let body = response
        .split_once("\r\n\r\n")
        .map(|(_, b)| b.to_owned())
        .unwrap_or_default();
    Ok((status, body))
}

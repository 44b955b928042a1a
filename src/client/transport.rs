//! Client transports: gRPC, WebSocket JSON and WebSocket protobuf, each turned into the same
//! pair of channels (client messages out, decoded server messages in).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use futures_util::{SinkExt, StreamExt};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;
use tokio_tungstenite::tungstenite::http;
use tokio_tungstenite::tungstenite::Message;
use tonic::transport::{Certificate, ClientTlsConfig, Endpoint, Identity};

use crate::protocol::proto::pose_tracker_client::PoseTrackerClient;
use crate::protocol::tls;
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
    #[error("unsupported URL {0:?}: use grpc[s]://host:port or ws[s]://host:port/v1/track")]
    Url(String),
    #[error("TLS: {0}")]
    Tls(String),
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

/// Where and how to reach a server.
#[derive(Debug, Clone, Default)]
pub struct Target {
    /// grpc:// or grpcs://host:port, ws:// or wss://host:port/v1/track.
    pub url: String,
    /// Sent as `authorization: Bearer` (gRPC metadata, WebSocket header).
    pub api_key: Option<String>,
    /// PEM CA certificates trusted for grpcs:// and wss:// instead of the system's roots.
    pub ca_cert: Option<PathBuf>,
    /// PEM certificate chain and key presented to a server that requires them (mutual TLS).
    pub client_identity: Option<(PathBuf, PathBuf)>,
}

impl Target {
    pub fn new(url: impl Into<String>) -> Self {
        Target {
            url: url.into(),
            ..Target::default()
        }
    }
}

/// Opens a session stream to `url` and sends `start` as its first message.
pub async fn connect(
    url: &str,
    encoding: Encoding,
    start: Inbound,
) -> Result<Connection, TransportError> {
    connect_to(&Target::new(url), encoding, start).await
}

/// `connect` with credentials and TLS settings.
pub async fn connect_to(
    target: &Target,
    encoding: Encoding,
    start: Inbound,
) -> Result<Connection, TransportError> {
    let url = target.url.as_str();
    if url.starts_with("grpc://") || url.starts_with("grpcs://") {
        connect_grpc(target, start).await
    } else if url.starts_with("ws://") || url.starts_with("wss://") {
        connect_ws(target, encoding, start).await
    } else {
        Err(TransportError::Url(url.to_owned()))
    }
}

/// A gRPC client of `target` (grpc:// or grpcs://), connected.
pub(super) async fn grpc_client(
    target: &Target,
) -> Result<PoseTrackerClient<tonic::transport::Channel>, TransportError> {
    let url = target.url.as_str();
    let (endpoint, tls) = if let Some(rest) = url.strip_prefix("grpc://") {
        (format!("http://{rest}"), None)
    } else if let Some(rest) = url.strip_prefix("grpcs://") {
        (format!("https://{rest}"), Some(grpc_tls(target)?))
    } else {
        return Err(TransportError::Url(url.to_owned()));
    };
    let mut endpoint =
        Endpoint::from_shared(endpoint).map_err(|_| TransportError::Url(url.to_owned()))?;
    if let Some(tls) = tls {
        endpoint = endpoint.tls_config(tls)?;
    }
    Ok(PoseTrackerClient::new(endpoint.connect().await?))
}

/// `request` with `target`'s API key, if it has one.
pub(super) fn authorized<T>(
    target: &Target,
    message: T,
) -> Result<tonic::Request<T>, TransportError> {
    let mut request = tonic::Request::new(message);
    if let Some(key) = &target.api_key {
        let value = tonic::metadata::MetadataValue::try_from(format!("Bearer {key}"))
            .map_err(|_| TransportError::Url("the API key is not valid metadata".into()))?;
        request.metadata_mut().insert("authorization", value);
    }
    Ok(request)
}

fn bearer(api_key: &str) -> Result<http::HeaderValue, TransportError> {
    http::HeaderValue::from_str(&format!("Bearer {api_key}"))
        .map_err(|_| TransportError::Url("the API key is not a valid header value".into()))
}

fn read(path: &Path) -> Result<Vec<u8>, TransportError> {
    std::fs::read(path).map_err(|e| TransportError::Tls(format!("{}: {e}", path.display())))
}

fn grpc_tls(target: &Target) -> Result<ClientTlsConfig, TransportError> {
    let mut tls = ClientTlsConfig::new();
    tls = match &target.ca_cert {
        Some(path) => tls.ca_certificate(Certificate::from_pem(read(path)?)),
        None => tls.with_native_roots(),
    };
    if let Some((cert, key)) = &target.client_identity {
        tls = tls.identity(Identity::from_pem(read(cert)?, read(key)?));
    }
    Ok(tls)
}

async fn connect_grpc(target: &Target, start: Inbound) -> Result<Connection, TransportError> {
    let mut client = grpc_client(target).await?;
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
    let request = authorized(target, ReceiverStream::new(proto_rx))?;
    let mut incoming = client.track(request).await?.into_inner();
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
    target: &Target,
    encoding: Encoding,
    start: Inbound,
) -> Result<Connection, TransportError> {
    use tokio_tungstenite::tungstenite::client::IntoClientRequest;
    let mut request = target.url.as_str().into_client_request()?;
    if let Some(key) = &target.api_key {
        request
            .headers_mut()
            .insert(http::header::AUTHORIZATION, bearer(key)?);
    }
    let uri = request.uri().clone();
    let host = uri
        .host()
        .ok_or_else(|| TransportError::Url(target.url.clone()))?
        .trim_start_matches('[')
        .trim_end_matches(']')
        .to_owned();
    let secure = uri.scheme_str() == Some("wss");
    let port = uri.port_u16().unwrap_or(if secure { 443 } else { 80 });
    let tcp = tokio::net::TcpStream::connect((host.as_str(), port))
        .await
        .map_err(|e| TransportError::WebSocket(e.into()))?;
    let _ = tcp.set_nodelay(true);
    if secure {
        let name = rustls::pki_types::ServerName::try_from(host)
            .map_err(|_| TransportError::Url(target.url.clone()))?;
        let tls = tokio_rustls::TlsConnector::from(Arc::new(ws_tls(target)?))
            .connect(name, tcp)
            .await
            .map_err(|e| TransportError::Tls(e.to_string()))?;
        let (socket, _response) = tokio_tungstenite::client_async(request, tls).await?;
        run_ws(socket, encoding, start).await
    } else {
        let (socket, _response) = tokio_tungstenite::client_async(request, tcp).await?;
        run_ws(socket, encoding, start).await
    }
}

/// The rustls client configuration of a wss:// connection (tonic builds its own for gRPC).
fn ws_tls(target: &Target) -> Result<rustls::ClientConfig, TransportError> {
    let roots = match &target.ca_cert {
        Some(path) => tls::pem_roots(path).map_err(TransportError::Tls)?,
        None => {
            let mut roots = rustls::RootCertStore::empty();
            // Unreadable system certificates are skipped, as browsers do.
            let _ = roots.add_parsable_certificates(rustls_native_certs::load_native_certs().certs);
            roots
        }
    };
    let builder = rustls::ClientConfig::builder_with_provider(tls::provider())
        .with_safe_default_protocol_versions()
        .map_err(|e| TransportError::Tls(e.to_string()))?
        .with_root_certificates(roots);
    let mut config = match &target.client_identity {
        Some((cert, key)) => {
            let chain = tls::pem_certificates(cert).map_err(TransportError::Tls)?;
            let key = tls::pem_private_key(key).map_err(TransportError::Tls)?;
            builder
                .with_client_auth_cert(chain, key)
                .map_err(|e| TransportError::Tls(e.to_string()))?
        }
        None => builder.with_no_client_auth(),
    };
    config.alpn_protocols = vec![tls::ALPN_HTTP.to_vec()];
    Ok(config)
}

async fn run_ws<S>(
    socket: tokio_tungstenite::WebSocketStream<S>,
    encoding: Encoding,
    start: Inbound,
) -> Result<Connection, TransportError>
where
    S: tokio::io::AsyncRead + tokio::io::AsyncWrite + Unpin + Send + 'static,
{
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
    Ok(status_and_body(&response))
}

/// The status code (0 if there is none) and body of a whole HTTP/1 response.
pub fn status_and_body(response: &str) -> (u16, String) {
    let status = response
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let body = response
        .split_once("\r\n\r\n")
        .map(|(_, b)| b.to_owned())
        .unwrap_or_default();
    (status, body)
}

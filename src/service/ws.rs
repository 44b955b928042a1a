//! The WebSocket front end at `/v1/track`: the same session protocol as gRPC, as JSON text
//! frames or protobuf binary frames (the client's first message decides), with ping keepalive
//! and close codes that say why a session ended.

use std::sync::Arc;
use std::time::Duration;

use axum::extract::ws::{CloseFrame, Message, WebSocket, WebSocketUpgrade};
use axum::extract::State;
use axum::http::{header, HeaderMap, StatusCode};
use axum::response::{IntoResponse, Response};
use futures_util::stream::{SplitSink, SplitStream};
use futures_util::{SinkExt, StreamExt};
use tokio::sync::mpsc;

use crate::protocol::{
    close_code, close_reason, Closing, Encoded, Encoding, Inbound, Outbound, Payload, ServiceError,
    MAX_CLIENT_MESSAGE_BYTES,
};
use crate::service::auth::{self, Authenticator, Tenant};
use crate::service::store::{SessionGuard, StoreHandle, OUTBOUND_CAPACITY};

type Sink = SplitSink<WebSocket, Message>;

/// What the WebSocket sessions need of the server.
#[derive(Clone)]
pub struct WsState {
    pub store: StoreHandle,
    pub config: WsConfig,
    pub auth: Option<Arc<Authenticator>>,
}

/// The WebSocket endpoint's knobs.
#[derive(Debug, Clone)]
pub struct WsConfig {
    /// Keepalive ping interval; a socket silent for three is dropped.
    pub ping: Duration,
    /// Longest a socket may take to send `start`.
    pub start_timeout: Duration,
    /// Longest one write may take before the socket is given up.
    pub send_timeout: Duration,
    /// Which pages may open a socket.
    pub origins: OriginPolicy,
}

/// Which web pages may open a WebSocket (browsers send `Origin`; other clients usually do not):
/// without this check any page a user visits could open sessions with the user's credentials
/// (cross-site WebSocket hijacking). CORS does not cover WebSocket upgrades.
#[derive(Debug, Clone, PartialEq)]
pub enum OriginPolicy {
    /// Only pages served from this host (the default).
    SameOrigin,
    /// These origins, and this host.
    List(Vec<String>),
    Any,
}

impl OriginPolicy {
    /// From `--cors-origins`: empty is same-origin only, "*" any.
    pub fn from_list(origins: &[String]) -> Self {
        if origins.iter().any(|o| o == "*") {
            OriginPolicy::Any
        } else if origins.is_empty() {
            OriginPolicy::SameOrigin
        } else {
            OriginPolicy::List(origins.to_vec())
        }
    }

    /// Whether an upgrade with these headers may proceed.
    pub fn allows(&self, headers: &HeaderMap) -> bool {
        let Some(origin) = headers.get(header::ORIGIN) else {
            // Not a browser: nothing to hijack.
            return true;
        };
        let Ok(origin) = origin.to_str() else {
            return false;
        };
        let same_host = headers
            .get(header::HOST)
            .and_then(|h| h.to_str().ok())
            .is_some_and(|host| {
                origin
                    .split_once("://")
                    .is_some_and(|(_, rest)| rest.eq_ignore_ascii_case(host))
            });
        match self {
            OriginPolicy::Any => true,
            OriginPolicy::SameOrigin => same_host,
            OriginPolicy::List(list) => same_host || list.iter().any(|o| o == origin),
        }
    }
}

pub async fn track(
    upgrade: WebSocketUpgrade,
    headers: HeaderMap,
    State(app): State<WsState>,
) -> Response {
    if !app.config.origins.allows(&headers) {
        return (
            StatusCode::FORBIDDEN,
            "this origin may not open WebSocket sessions (see --cors-origins)\n",
        )
            .into_response();
    }
    let tenant = match authenticate(app.auth.as_deref(), &headers) {
        Ok(tenant) => tenant,
        Err(refused) => return refused,
    };
    // The socket buffers a message whole before handing it over: bound it as gRPC is. A
    // browser that sent its key as a subprotocol is answered with ours.
    upgrade
        .protocols([auth::SUBPROTOCOL])
        .max_message_size(MAX_CLIENT_MESSAGE_BYTES)
        .max_frame_size(MAX_CLIENT_MESSAGE_BYTES)
        .on_upgrade(move |socket| serve_socket(socket, app, tenant))
}

/// The tenant of an HTTP request (an `Authorization: Bearer` header, or for a WebSocket from a
/// browser the subprotocol `hmdposer.bearer.KEY`), or the 401 to answer; None when the server
/// does not authenticate.
pub fn authenticate(
    auth: Option<&Authenticator>,
    headers: &HeaderMap,
) -> Result<Option<Arc<Tenant>>, Response> {
    let Some(auth) = auth else {
        return Ok(None);
    };
    let text = |name| headers.get(name).and_then(|v| v.to_str().ok());
    let key = text(header::AUTHORIZATION)
        .and_then(auth::bearer)
        .or_else(|| text(header::SEC_WEBSOCKET_PROTOCOL).and_then(auth::bearer_subprotocol));
    auth.tenant(key).map(Some).map_err(|refusal| {
        (
            StatusCode::UNAUTHORIZED,
            [(header::WWW_AUTHENTICATE, "Bearer")],
            format!("{refusal}\n"),
        )
            .into_response()
    })
}

fn payload(message: &Message) -> Option<Payload<'_>> {
    match message {
        Message::Text(text) => Some(Payload::Text(text.as_str())),
        Message::Binary(bytes) => Some(Payload::Binary(bytes)),
        // axum answers pings itself; pongs only prove the client is alive.
        _ => None,
    }
}

/// Why a socket's reading stopped.
enum ReadEnd {
    /// The client closed, vanished or fell silent.
    Gone,
    /// The socket failed on a message that cannot be skipped.
    Broken(ServiceError),
}

/// The socket's first data frame, which must come within the start time-out.
async fn first_data(
    stream: &mut SplitStream<WebSocket>,
    start_timeout: Duration,
) -> Result<Message, ReadEnd> {
    // The inner silence is longer, so that it is the start time-out that fires.
    let silence = start_timeout * 2;
    match tokio::time::timeout(start_timeout, next_data(stream, silence)).await {
        Ok(result) => result,
        Err(_) => Err(ReadEnd::Broken(ServiceError::StartTimeout(
            start_timeout.as_secs_f64(),
        ))),
    }
}

/// The next data frame, skipping control frames.
async fn next_data(
    stream: &mut SplitStream<WebSocket>,
    silence: Duration,
) -> Result<Message, ReadEnd> {
    loop {
        let message = match tokio::time::timeout(silence, stream.next()).await {
            Err(_) | Ok(None) => return Err(ReadEnd::Gone),
            Ok(Some(Err(error))) => return Err(read_error(error)),
            Ok(Some(Ok(message))) => message,
        };
        match message {
            Message::Text(_) | Message::Binary(_) => return Ok(message),
            Message::Close(_) => return Err(ReadEnd::Gone),
            Message::Ping(_) | Message::Pong(_) => {}
        }
    }
}

/// What a read failure means for the client: a message over the limit or not valid UTF-8 is
/// its error (told, with the matching close code); a broken connection is just gone.
fn read_error(error: axum::Error) -> ReadEnd {
    use tokio_tungstenite::tungstenite::error::{CapacityError, Error as WsError};
    let error = error.into_inner();
    let Some(error) = error.downcast_ref::<WsError>() else {
        return ReadEnd::Gone;
    };
    match error {
        WsError::Capacity(CapacityError::MessageTooLong { size, max_size }) => ReadEnd::Broken(
            ServiceError::MessageTooLarge(format!("{size} bytes, the limit is {max_size}")),
        ),
        WsError::Utf8(detail) => ReadEnd::Broken(ServiceError::Unreadable(format!(
            "a text frame is not valid UTF-8 ({detail})"
        ))),
        // tungstenite has already answered a protocol violation with close 1002.
        _ => ReadEnd::Gone,
    }
}

/// How long a socket closed for a broken message stays open, unread, after its close frame.
/// The client's unread input is still in the socket, and dropping a socket with unread input
/// resets the connection, which can discard what the client has not read yet.
const LINGER: Duration = Duration::from_secs(1);

async fn linger(stream: SplitStream<WebSocket>) {
    tokio::time::sleep(LINGER).await;
    drop(stream);
}

async fn close(mut sink: Sink, code: u16, reason: &str, patience: Duration) {
    let frame = CloseFrame {
        code,
        reason: close_reason(reason).into(),
    };
    let _ = tokio::time::timeout(patience, sink.send(Message::Close(Some(frame)))).await;
}

async fn serve_socket(socket: WebSocket, app: WsState, tenant: Option<Arc<Tenant>>) {
    let (sink, mut stream) = socket.split();
    let config = &app.config;
    let silence = config.ping * 3;
    let first = match first_data(&mut stream, config.start_timeout).await {
        Ok(first) => first,
        // Nothing said which encoding the client reads: answer in JSON.
        Err(ReadEnd::Broken(error)) => {
            tracing::debug!(%error, "refusing a WebSocket before start");
            refuse(sink, Encoding::Json, error, config.send_timeout).await;
            return linger(stream).await;
        }
        Err(ReadEnd::Gone) => return,
    };
    let Some(first) = payload(&first) else {
        return;
    };
    let encoding = Encoding::of_first(first);
    let params = match encoding.decode_client(first) {
        Ok(Inbound::Start(params)) => params,
        Ok(_) => {
            let error = ServiceError::invalid_message("the first message must be start");
            return refuse(sink, encoding, error, config.send_timeout).await;
        }
        Err(error) => return refuse(sink, encoding, error, config.send_timeout).await,
    };
    let (out, outbound) = mpsc::channel(OUTBOUND_CAPACITY);
    let id = match app.store.open(tenant, params, out).await {
        Ok(id) => id,
        Err(error) => return refuse(sink, encoding, error, config.send_timeout).await,
    };
    let mut writer = tokio::spawn(write_socket(
        sink,
        outbound,
        encoding,
        config.clone(),
        app.store.guard(id),
    ));
    let end = loop {
        tokio::select! {
            read = next_data(&mut stream, silence) => match read {
                Ok(message) => {
                    if let Some(payload) = payload(&message) {
                        app.store.forward(id, encoding.decode_client(payload)).await;
                    }
                }
                Err(end) => break end,
            },
            // The writer gave up (a client that stopped reading): so does the reader, and the
            // socket is dropped rather than held for a client that will not read it.
            _ = &mut writer => {
                app.store.disconnected(id);
                return;
            }
        }
    };
    if let ReadEnd::Broken(error) = end {
        tracing::warn!(session = %id, %error, "closing a WebSocket session");
        // The poses already owed go out, then the error and its close code; a writer that
        // cannot finish in time (a client that stopped reading) is cut off.
        app.store.end_with(id, error).await;
        if tokio::time::timeout(silence, &mut writer).await.is_ok() {
            return linger(stream).await;
        }
    }
    app.store.disconnected(id);
    let _ = writer.await;
}

/// Ends a socket that never became a session: the error in-band, then the close code.
async fn refuse(mut sink: Sink, encoding: Encoding, error: ServiceError, patience: Duration) {
    if send(
        &mut sink,
        encoding,
        &Outbound::Error(error.clone()),
        patience,
    )
    .await
    .is_ok()
    {
        close(sink, error.close_code(), &error.to_string(), patience).await;
    }
}

/// Why a write failed.
#[derive(Debug)]
enum SendFailed {
    Broken,
    /// The client did not take it within the send time-out.
    TimedOut,
}

async fn send(
    sink: &mut Sink,
    encoding: Encoding,
    message: &Outbound,
    patience: Duration,
) -> Result<(), SendFailed> {
    let frame = match encoding.encode_server(message) {
        None => return Ok(()),
        Some(Encoded::Text(text)) => Message::Text(text.into()),
        Some(Encoded::Binary(bytes)) => Message::Binary(bytes.into()),
    };
    send_frame(sink, frame, patience).await
}

async fn send_frame(sink: &mut Sink, frame: Message, patience: Duration) -> Result<(), SendFailed> {
    match tokio::time::timeout(patience, sink.send(frame)).await {
        Ok(Ok(())) => Ok(()),
        Ok(Err(_)) => Err(SendFailed::Broken),
        Err(_) => Err(SendFailed::TimedOut),
    }
}

/// Writes the session's messages and keepalive pings until the session closes, then sends the
/// close frame. Holding the guard means a writer that dies frees the session.
async fn write_socket(
    mut sink: Sink,
    mut outbound: mpsc::Receiver<Outbound>,
    encoding: Encoding,
    config: WsConfig,
    _guard: SessionGuard,
) {
    let patience = config.send_timeout;
    let mut ping = tokio::time::interval(config.ping);
    ping.tick().await;
    let failed = loop {
        tokio::select! {
            message = outbound.recv() => match message {
                None => return close(sink, close_code::NORMAL, "session closed", patience).await,
                Some(Outbound::Close(closing)) => {
                    let (code, reason) = match closing {
                        Closing::Normal(reason) => (close_code::NORMAL, reason),
                        Closing::Draining => (close_code::GOING_AWAY, "server shutting down".into()),
                        Closing::Error(error) => {
                            let message = Outbound::Error(error.clone());
                            if let Err(failed) = send(&mut sink, encoding, &message, patience).await {
                                break failed;
                            }
                            (error.close_code(), error.to_string())
                        }
                    };
                    return close(sink, code, &reason, patience).await;
                }
                Some(message) => {
                    if let Err(failed) = send(&mut sink, encoding, &message, patience).await {
                        break failed;
                    }
                }
            },
            _ = ping.tick() => {
                let ping = Message::Ping(Vec::new().into());
                if let Err(failed) = send_frame(&mut sink, ping, patience).await {
                    break failed;
                }
            }
        }
    };
    if matches!(failed, SendFailed::TimedOut) {
        tracing::warn!(
            timeout_s = patience.as_secs_f64(),
            "a WebSocket client stopped reading; dropping its socket"
        );
    }
}

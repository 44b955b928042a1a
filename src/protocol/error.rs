//! The one error type a client is told of, mapped once to gRPC statuses, WebSocket close codes
//! and in-band `Error` messages so both front ends report a problem the same way.

use super::proto as pb;
use crate::session::SessionError;

/// Why the service rejected a message, refused a session or closed one.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ServiceError {
    /// A frame failed validation; the session continues unchanged.
    #[error("invalid frame: {message}")]
    InvalidFrame {
        message: String,
        field: Option<String>,
    },
    /// A message could not be decoded or is out of place; the session continues.
    #[error("invalid message: {message}")]
    InvalidMessage {
        message: String,
        field: Option<String>,
    },
    /// The session parameters are unusable; the session is not opened.
    #[error("invalid session start: {message}")]
    InvalidStart {
        message: String,
        field: Option<String>,
    },
    /// The session's queue of ticks waiting for the model is full: this frame was dropped and
    /// the session continues (the client sends faster than the server can serve it).
    #[error("frame dropped: {0}")]
    Backlogged(String),
    /// The server is at capacity; the client should try again later.
    #[error("server at capacity: {0}")]
    Overloaded(String),
    /// The client does not read its poses fast enough; the session is closed.
    #[error("client does not keep up with its poses ({0} unsent)")]
    SlowConsumer(usize),
    /// A client message is larger than the server reads (`MAX_CLIENT_MESSAGE_BYTES`); the
    /// session is closed once the poses already owed are sent.
    #[error("message too large: {0}")]
    MessageTooLarge(String),
    /// A message the transport cannot read (invalid UTF-8 in a text frame, a framing or
    /// protocol violation): the rest of the stream cannot be trusted, so the session is closed
    /// once the poses already owed are sent.
    #[error("unreadable message: {0}")]
    Unreadable(String),
    /// The server is shutting down and accepts no new sessions.
    #[error("server is shutting down")]
    ShuttingDown,
    /// The client sends frames faster than its device could produce them (more ticks per
    /// wall-clock second than real time allows); this frame was dropped and the session
    /// continues.
    #[error("rate limited: {0}")]
    RateLimited(String),
    /// The client's tenant is at its quota; the session is not opened.
    #[error("quota exceeded: {0}")]
    QuotaExceeded(String),
    /// No `start` arrived within the start time-out; the connection is closed.
    #[error("no start within {0:.1} s")]
    StartTimeout(f64),
    /// A `resume_token` was refused; no session (nothing of the token was loaded).
    #[error("resume refused: {0}")]
    ResumeRefused(super::snapshot::ResumeError),
    /// Something failed inside the server; the session is closed.
    #[error("internal error: {0}")]
    Internal(String),
}

/// Longest error message the server sends or logs: messages quote client input (a misspelt
/// field, an unknown name), which must not come back, or into a log line, at any length.
pub const MAX_ERROR_MESSAGE_BYTES: usize = 512;

/// `message` cut at `MAX_ERROR_MESSAGE_BYTES` (on a character boundary), saying how long it was.
pub fn bounded(message: String) -> String {
    if message.len() <= MAX_ERROR_MESSAGE_BYTES {
        return message;
    }
    let mut end = MAX_ERROR_MESSAGE_BYTES;
    while !message.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}... ({} bytes in all)", &message[..end], message.len())
}

/// `retry_after` of a draining replica: the balancer has another one ready now.
pub const RETRY_DRAINING: std::time::Duration = std::time::Duration::from_millis(100);
/// `retry_after` of a full replica or a saturated batcher: load moves in seconds.
pub const RETRY_OVERLOADED: std::time::Duration = std::time::Duration::from_secs(1);

/// WebSocket close codes (RFC 6455 section 7.4.1).
pub mod close_code {
    /// A normal end only: the client's `end`, or the idle time-out.
    pub const NORMAL: u16 = 1000;
    pub const GOING_AWAY: u16 = 1001;
    /// Data inconsistent with the frame type: invalid UTF-8 in a text frame.
    pub const INVALID_PAYLOAD: u16 = 1007;
    pub const POLICY: u16 = 1008;
    pub const MESSAGE_TOO_BIG: u16 = 1009;
    pub const INTERNAL: u16 = 1011;
    pub const TRY_AGAIN_LATER: u16 = 1013;
}

impl ServiceError {
    /// Messages quoting client input are bounded (`bounded`).
    pub fn invalid_message(message: impl Into<String>) -> Self {
        ServiceError::InvalidMessage {
            message: bounded(message.into()),
            field: None,
        }
    }

    pub fn invalid_start(field: &str, message: impl Into<String>) -> Self {
        ServiceError::InvalidStart {
            message: bounded(message.into()),
            field: Some(field.to_owned()),
        }
    }

    pub fn field(&self) -> Option<&str> {
        match self {
            ServiceError::InvalidFrame { field, .. }
            | ServiceError::InvalidMessage { field, .. }
            | ServiceError::InvalidStart { field, .. } => field.as_deref(),
            ServiceError::ResumeRefused(
                super::snapshot::ResumeError::NotFound
                | super::snapshot::ResumeError::StoreUnavailable(_),
            ) => Some("start.resume_id"),
            ServiceError::ResumeRefused(_) => Some("start.resume_token"),
            _ => None,
        }
    }

    pub fn code(&self) -> pb::ErrorCode {
        match self {
            ServiceError::InvalidFrame { .. } => pb::ErrorCode::InvalidFrame,
            ServiceError::InvalidMessage { .. } => pb::ErrorCode::InvalidMessage,
            ServiceError::InvalidStart { .. } => pb::ErrorCode::InvalidStart,
            ServiceError::Backlogged(_)
            | ServiceError::Overloaded(_)
            | ServiceError::MessageTooLarge(_)
            | ServiceError::ShuttingDown => pb::ErrorCode::ResourceExhausted,
            ServiceError::Unreadable(_) => pb::ErrorCode::InvalidMessage,
            ServiceError::SlowConsumer(_) => pb::ErrorCode::SlowConsumer,
            ServiceError::RateLimited(_) => pb::ErrorCode::RateLimited,
            ServiceError::StartTimeout(_) => pb::ErrorCode::Timeout,
            ServiceError::QuotaExceeded(_) => pb::ErrorCode::PermissionDenied,
            ServiceError::ResumeRefused(_) => pb::ErrorCode::ResumeRefused,
            ServiceError::Internal(_) => pb::ErrorCode::Internal,
        }
    }

    /// Label value for the rejected/refused/closed metrics.
    pub fn reason(&self) -> &'static str {
        match self {
            ServiceError::InvalidFrame { .. } => "invalid_frame",
            ServiceError::InvalidMessage { .. } => "invalid_message",
            ServiceError::InvalidStart { .. } => "invalid_start",
            ServiceError::Backlogged(_) => "backlog",
            ServiceError::Overloaded(_) => "overloaded",
            ServiceError::SlowConsumer(_) => "slow_consumer",
            ServiceError::MessageTooLarge(_) => "message_too_large",
            ServiceError::Unreadable(_) => "unreadable",
            ServiceError::ShuttingDown => "shutting_down",
            ServiceError::RateLimited(_) => "rate_limited",
            ServiceError::StartTimeout(_) => "start_timeout",
            ServiceError::QuotaExceeded(_) => "tenant_quota",
            ServiceError::ResumeRefused(e) => e.reason(),
            ServiceError::Internal(_) => "internal",
        }
    }

    /// The gRPC status a stream ends with when this error closes or refuses it.
    pub fn to_status(&self) -> tonic::Status {
        let message = self.to_string();
        if let Some(delay) = self.retry_after() {
            use tonic_types::{ErrorDetails, StatusExt};
            let code = match self {
                ServiceError::ShuttingDown => tonic::Code::Unavailable,
                _ => tonic::Code::ResourceExhausted,
            };
            let details = ErrorDetails::with_retry_info(Some(delay));
            return tonic::Status::with_error_details(code, message, details);
        }
        match self {
            ServiceError::InvalidFrame { .. }
            | ServiceError::InvalidMessage { .. }
            | ServiceError::InvalidStart { .. }
            | ServiceError::Unreadable(_) => tonic::Status::invalid_argument(message),
            ServiceError::Backlogged(_)
            | ServiceError::Overloaded(_)
            | ServiceError::MessageTooLarge(_)
            | ServiceError::RateLimited(_)
            | ServiceError::SlowConsumer(_) => tonic::Status::resource_exhausted(message),
            ServiceError::StartTimeout(_) => tonic::Status::deadline_exceeded(message),
            ServiceError::QuotaExceeded(_) => tonic::Status::permission_denied(message),
            ServiceError::ResumeRefused(_) => tonic::Status::failed_precondition(message),
            ServiceError::ShuttingDown => tonic::Status::unavailable(message),
            ServiceError::Internal(_) => tonic::Status::internal(message),
        }
    }

    /// How long a client refused by this should wait before opening the session again
    /// (gRPC `google.rpc.RetryInfo`): at once elsewhere for a draining replica, a moment for a
    /// full one. None: retrying will not help, or the session goes on.
    pub fn retry_after(&self) -> Option<std::time::Duration> {
        match self {
            ServiceError::ShuttingDown => Some(RETRY_DRAINING),
            ServiceError::Overloaded(_) => Some(RETRY_OVERLOADED),
            _ => None,
        }
    }

    /// The WebSocket close code a socket ends with when this error closes or refuses it.
    pub fn close_code(&self) -> u16 {
        match self {
            ServiceError::InvalidFrame { .. }
            | ServiceError::InvalidMessage { .. }
            | ServiceError::InvalidStart { .. }
            | ServiceError::StartTimeout(_)
            | ServiceError::QuotaExceeded(_)
            | ServiceError::ResumeRefused(_)
            | ServiceError::SlowConsumer(_) => close_code::POLICY,
            ServiceError::Backlogged(_)
            | ServiceError::Overloaded(_)
            | ServiceError::RateLimited(_) => close_code::TRY_AGAIN_LATER,
            ServiceError::MessageTooLarge(_) => close_code::MESSAGE_TOO_BIG,
            ServiceError::Unreadable(_) => close_code::INVALID_PAYLOAD,
            ServiceError::ShuttingDown => close_code::GOING_AWAY,
            ServiceError::Internal(_) => close_code::INTERNAL,
        }
    }
}

/// A frame or calibration the session refused (it is left unchanged) as the error its client
/// receives.
impl From<SessionError> for ServiceError {
    fn from(error: SessionError) -> Self {
        let message = error.to_string();
        match error {
            SessionError::Frame(frame) => ServiceError::InvalidFrame {
                field: Some(frame.field().to_owned()),
                message: frame.to_string(),
            },
            SessionError::MissingImu { field, .. } => ServiceError::InvalidFrame {
                field: Some(field.to_owned()),
                message,
            },
            SessionError::Backlog { .. } => ServiceError::Backlogged(message),
            SessionError::Calibration(_) => ServiceError::InvalidMessage {
                field: Some("calibrate".to_owned()),
                message,
            },
            SessionError::OutputShape { .. }
            | SessionError::Pose(_)
            | SessionError::StateShape { .. } => ServiceError::Internal(message),
            SessionError::Snapshot(_) => {
                ServiceError::ResumeRefused(super::snapshot::ResumeError::Unusable(message))
            }
        }
    }
}

/// The name of a protobuf `ErrorCode` value as the JSON mirror and the client print it: the
/// lower-case variant without its `ERROR_CODE_` prefix ("invalid_frame"); the number for a code
/// this build does not know.
pub fn error_code_name(code: i32) -> String {
    match pb::ErrorCode::try_from(code) {
        Ok(code) => {
            let name = code.as_str_name();
            name.strip_prefix("ERROR_CODE_")
                .unwrap_or(name)
                .to_ascii_lowercase()
        }
        Err(_) => code.to_string(),
    }
}

/// Close reasons are limited to 123 bytes by RFC 6455; cut on a character boundary.
pub fn close_reason(text: &str) -> String {
    let mut end = text.len().min(123);
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    text[..end].to_owned()
}

//! Opening a session: connect, send `start`, wait for `accepted`, and retry with back-off where
//! the server said "not here, not now" (full, or shutting down) or could not be reached, so that
//! a balancer places the next attempt on another replica.

use std::time::Duration;

use crate::protocol::{Encoding, Inbound, JsonAccepted, JsonServerMessage};

use super::transport::{self, Connection, Received, Target, TransportError};

/// The first wait between attempts; each further one doubles, up to `MAX_BACKOFF`.
const FIRST_BACKOFF: Duration = Duration::from_millis(100);
const MAX_BACKOFF: Duration = Duration::from_secs(5);

#[derive(Debug, thiserror::Error)]
pub enum OpenError {
    #[error(transparent)]
    Transport(#[from] TransportError),
    /// The server answered `start` with something other than `accepted`.
    #[error("the server did not accept the session: {0}")]
    Refused(String),
}

impl OpenError {
    /// The delay a gRPC refusal's `google.rpc.RetryInfo` asks for; zero without one.
    fn retry_delay(&self) -> Duration {
        use tonic_types::StatusExt;
        match self {
            OpenError::Transport(TransportError::Refused(status)) => status
                .get_details_retry_info()
                .and_then(|info| info.retry_delay)
                .unwrap_or_default(),
            _ => Duration::ZERO,
        }
    }

    /// Whether another attempt, perhaps on another replica, may succeed.
    fn is_transient(&self) -> bool {
        match self {
            OpenError::Transport(TransportError::Refused(status)) => {
                matches!(
                    status.code(),
                    tonic::Code::ResourceExhausted | tonic::Code::Unavailable
                ) || balancer_unavailable(status.message())
            }
            // Not reachable: a replica restarting behind the balancer.
            OpenError::Transport(
                TransportError::Grpc(_)
                | TransportError::WebSocket(_)
                | TransportError::RelayClosed,
            ) => true,
            OpenError::Transport(_) => false,
            // WebSocket: the `resource_exhausted` error, or close 1013 (try again later) /
            // 1001 (going away).
            OpenError::Refused(why) => {
                why.contains("resource_exhausted")
                    || why.starts_with("closed 1013")
                    || why.starts_with("closed 1001")
                    || balancer_unavailable(why)
                    // A relay stream that ended under the new channel: the next attempt
                    // opens a new one.
                    || why.starts_with("relay stream ended")
            }
        }
    }
}

/// Opens a session on `target`, making up to `retries` further attempts after a transient
/// refusal; `on_retry` hears each one (the error and the wait) for the caller to report.
pub async fn open(
    target: &Target,
    encoding: Encoding,
    start: Inbound,
    retries: u32,
    on_retry: impl FnMut(&OpenError, Duration),
) -> Result<(Connection, JsonAccepted), OpenError> {
    open_with(retries, on_retry, || {
        open_once(target, encoding, start.clone())
    })
    .await
}

/// [`open`] with any way of making one attempt (a stream of its own, a relay channel).
pub async fn open_with<F, Fut>(
    retries: u32,
    mut on_retry: impl FnMut(&OpenError, Duration),
    mut attempt_once: F,
) -> Result<(Connection, JsonAccepted), OpenError>
where
    F: FnMut() -> Fut,
    Fut: std::future::Future<Output = Result<(Connection, JsonAccepted), OpenError>>,
{
    let mut backoff = FIRST_BACKOFF;
    let mut attempt = 0;
    loop {
        match attempt_once().await {
            Ok(opened) => return Ok(opened),
            Err(error) if attempt < retries && error.is_transient() => {
                // Jitter, so that the clients of a drained replica do not return in lockstep;
                // never sooner than the server asked (gRPC RetryInfo).
                let wait = backoff.mul_f64(0.5 + jitter()).max(error.retry_delay());
                on_retry(&error, wait);
                tokio::time::sleep(wait).await;
                backoff = (backoff * 2).min(MAX_BACKOFF);
                attempt += 1;
            }
            Err(error) => return Err(error),
        }
    }
}

async fn open_once(
    target: &Target,
    encoding: Encoding,
    start: Inbound,
) -> Result<(Connection, JsonAccepted), OpenError> {
    let mut connection = transport::connect_to(target, encoding, start).await?;
    let accepted = accepted(&mut connection).await?;
    Ok((connection, accepted))
}

/// One attempt on a channel of `slot`'s relay stream (reconnected if it has ended).
pub async fn open_on_relay(
    slot: &super::relay::RelaySlot,
    start: Inbound,
) -> Result<(Connection, JsonAccepted), OpenError> {
    let relay = slot.relay().await?;
    let mut connection = relay.open(start).await?;
    let accepted = accepted(&mut connection).await?;
    Ok((connection, accepted))
}

/// Waits for the answer to `start` on a just-opened connection (a stream of its own or a relay
/// channel): `accepted`, or why not.
pub async fn accepted(connection: &mut Connection) -> Result<JsonAccepted, OpenError> {
    match connection.receive.recv().await {
        Some(Received::Message(JsonServerMessage::Accepted(accepted))) => Ok(accepted),
        Some(Received::Message(JsonServerMessage::Error(error))) => Err(OpenError::Refused(
            format!("{}: {}", error.code, error.message),
        )),
        Some(Received::Message(other)) => Err(OpenError::Refused(format!(
            "unexpected first message {other:?}"
        ))),
        Some(Received::Closed(how)) => Err(OpenError::Refused(how)),
        None => Err(OpenError::Refused("connection lost".into())),
    }
}

/// A balancer with no healthy replica for the request (HTTP 503, which tonic reports inside
/// other codes), as while it has not yet noticed a replica is gone.
fn balancer_unavailable(message: &str) -> bool {
    message.contains("503 Service Unavailable")
}

/// A number in [0, 1) from the clock: enough to spread retries, no RNG dependency.
fn jitter() -> f64 {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.subsec_nanos());
    f64::from(nanos % 1000) / 1000.0
}

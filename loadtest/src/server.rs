//! Where the load goes: a running server named by URL (loopback unless allowed otherwise) or one
//! started in this process on 127.0.0.1 port 0 with a model directory.

use std::ffi::OsString;
use std::net::{IpAddr, SocketAddr};
use std::path::{Path, PathBuf};
use std::time::Duration;

use clap::Parser;
use hmdposer::client::transport::http_get;
use hmdposer::service::config::{Config, ServeArgs};
use hmdposer::service::ServeError;
use tokio::net::TcpListener;
use tokio::sync::oneshot;
use tokio::task::JoinHandle;

use crate::error::{arg_error, LoadtestError};

/// How long an in-process server may take to load its model and complete a first step.
const READY_TIMEOUT: Duration = Duration::from_secs(120);

/// Which front end of an in-process server the sessions use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Endpoint {
    /// gRPC `hmdposer.v1.PoseTracker/Track`.
    Grpc,
    /// WebSocket `/v1/track` (JSON, or protobuf with --binary).
    Ws,
}

/// The server knobs a load test varies; everything else keeps `hmdposer serve`'s defaults.
#[derive(Debug, Clone, Default)]
pub struct ServerKnobs {
    /// Body model; None: body.npz in the model directory.
    pub body: Option<PathBuf>,
    pub workers: Option<usize>,
    pub max_batch: Option<usize>,
    pub max_wait_ms: Option<f64>,
    pub latency_budget_ms: Option<f64>,
    pub max_sessions: Option<usize>,
}

/// The one place that knows how the service is configured: the knobs become `hmdposer serve`
/// flags and go through the same parsing and validation as the real server, so defaults and
/// error messages are the server's own (its `HMDPOSER_*` variables apply to the other knobs).
/// `model_dir` None: the model embedded in the binary, as `hmdposer serve` with no `--model`.
pub fn service_config(
    model_dir: Option<&Path>,
    knobs: &ServerKnobs,
) -> Result<Config, LoadtestError> {
    #[derive(Parser)]
    struct Serve {
        #[command(flatten)]
        args: ServeArgs,
    }
    let mut argv: Vec<OsString> = vec!["serve".into()];
    if let Some(dir) = model_dir {
        argv.extend(["--model".into(), dir.into()]);
    }
    let mut flag = |name: &str, value: OsString| {
        argv.push(format!("--{name}").into());
        argv.push(value);
    };
    if let Some(body) = &knobs.body {
        flag("body-model", body.into());
    }
    if let Some(n) = knobs.workers {
        flag("workers", n.to_string().into());
    }
    if let Some(n) = knobs.max_batch {
        flag("max-batch", n.to_string().into());
    }
    if let Some(ms) = knobs.max_wait_ms {
        flag("max-wait-ms", ms.to_string().into());
    }
    if let Some(ms) = knobs.latency_budget_ms {
        flag("latency-budget-ms", ms.to_string().into());
    }
    if let Some(n) = knobs.max_sessions {
        flag("max-sessions", n.to_string().into());
    }
    // Every session of the load, and the reads of /metrics, come from 127.0.0.1.
    let per_address = (crate::cli::MAX_SESSIONS + 64).to_string();
    flag("max-connections-per-ip", per_address.clone().into());
    flag("grpc-max-connections-per-ip", per_address.into());
    let serve = Serve::try_parse_from(argv)
        .map_err(|e| arg_error("serve-model", format!("server flags: {e}")))?;
    serve
        .args
        .to_config()
        .map_err(|e| LoadtestError::Serve(ServeError::from(e)))
}

/// A server running inside this process until `stop`.
pub struct InProcessServer {
    pub grpc: SocketAddr,
    pub http: SocketAddr,
    stop: Option<oneshot::Sender<()>>,
    task: JoinHandle<Result<(), ServeError>>,
}

impl InProcessServer {
    /// Binds 127.0.0.1 port 0 for both front ends, starts the service and waits until /readyz
    /// says a model worker has completed a step.
    pub async fn start(
        model_dir: Option<&Path>,
        knobs: &ServerKnobs,
    ) -> Result<Self, LoadtestError> {
        let config = service_config(model_dir, knobs)?;
        let bind = || async {
            TcpListener::bind("127.0.0.1:0")
                .await
                .map_err(|source| LoadtestError::Serve(ServeError::Io(source)))
        };
        let (grpc, http) = (bind().await?, bind().await?);
        let local = |l: &TcpListener| {
            l.local_addr()
                .map_err(|source| LoadtestError::Serve(ServeError::Io(source)))
        };
        let (grpc_addr, http_addr) = (local(&grpc)?, local(&http)?);
        let (stop, stopped) = oneshot::channel::<()>();
        let task = tokio::spawn(hmdposer::service::run(config, grpc, http, async move {
            let _ = stopped.await;
        }));
        let mut server = InProcessServer {
            grpc: grpc_addr,
            http: http_addr,
            stop: Some(stop),
            task,
        };
        server.wait_ready().await?;
        Ok(server)
    }

    async fn wait_ready(&mut self) -> Result<(), LoadtestError> {
        let began = tokio::time::Instant::now();
        let mut last = String::from("no answer yet");
        while began.elapsed() < READY_TIMEOUT {
            if self.task.is_finished() {
                let reason = match (&mut self.task).await {
                    Ok(Err(e)) => return Err(e.into()),
                    Ok(Ok(())) => "the server stopped".to_owned(),
                    Err(e) => format!("the server task failed: {e}"),
                };
                return Err(not_ready(reason));
            }
            match http_get(self.http, "/readyz").await {
                Ok((200, _)) => return Ok(()),
                Ok((status, body)) => last = format!("/readyz answered {status}: {}", body.trim()),
                Err(e) => last = format!("/readyz: {e}"),
            }
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        Err(not_ready(last))
    }

    pub fn url(&self, endpoint: Endpoint) -> String {
        match endpoint {
            Endpoint::Grpc => format!("grpc://{}", self.grpc),
            Endpoint::Ws => format!("ws://{}/v1/track", self.http),
        }
    }

    /// Shuts the server down gracefully (it drains its sessions) and waits for it.
    pub async fn stop(mut self) -> Result<(), LoadtestError> {
        if let Some(stop) = self.stop.take() {
            let _ = stop.send(());
        }
        match (&mut self.task).await {
            Ok(result) => result.map_err(LoadtestError::from),
            Err(e) => Err(not_ready(format!("the server task failed: {e}"))),
        }
    }
}

fn not_ready(reason: String) -> LoadtestError {
    LoadtestError::NotReady {
        seconds: READY_TIMEOUT.as_secs(),
        reason,
    }
}

/// The host of a `scheme://host[:port][/path]` URL, without IPv6 brackets.
fn url_host(url: &str) -> Option<&str> {
    let (_, rest) = url.split_once("://")?;
    let authority = rest.split('/').next()?;
    if let Some(bracketed) = authority.strip_prefix('[') {
        return bracketed.split(']').next();
    }
    Some(
        authority
            .rsplit_once(':')
            .map_or(authority, |(host, _)| host),
    )
}

/// Refuses URLs whose host is not loopback unless `allow_remote`: a load test is a flood of
/// traffic and must not reach another machine by mistake.
pub fn check_loopback(url: &str, allow_remote: bool) -> Result<(), LoadtestError> {
    if allow_remote {
        return Ok(());
    }
    let loopback = url_host(url).is_some_and(|host| {
        host.eq_ignore_ascii_case("localhost")
            || host.parse::<IpAddr>().is_ok_and(|ip| ip.is_loopback())
    });
    if loopback {
        Ok(())
    } else {
        Err(LoadtestError::Remote(url.to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_loopback_hosts_pass() {
        for url in [
            "grpc://127.0.0.1:50051",
            "ws://localhost:8080/v1/track",
            "ws://[::1]:8080/v1/track",
            "grpc://127.1.2.3:1",
        ] {
            assert!(check_loopback(url, false).is_ok(), "{url}");
        }
        for url in [
            "grpc://10.0.0.1:50051",
            "ws://example.com/v1/track",
            "ws://[2001:db8::1]:8080/v1/track",
            "127.0.0.1:50051",
        ] {
            assert!(check_loopback(url, false).is_err(), "{url}");
            assert!(check_loopback(url, true).is_ok(), "{url}");
        }
    }

    #[test]
    fn knobs_become_a_validated_config() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/model-tiny");
        let knobs = ServerKnobs {
            body: Some(dir.join("unused-body.npz")),
            workers: Some(0),
            ..ServerKnobs::default()
        };
        let error = service_config(Some(&dir), &knobs).unwrap_err().to_string();
        assert!(error.contains("workers"), "{error}");
    }
}

//! The shared snapshot store (`--snapshot-store redis://HOST:PORT/DB`): every session's resume
//! token written to Redis each interval in pipelined batches by a task of its own, and read back
//! by `resume_id` when a client lost its connection without a `migrate`. Redis down or slow:
//! batches are skipped and counted, never a stall of the session store.

use std::sync::Arc;
use std::time::Duration;

use redis::aio::{ConnectionManager, ConnectionManagerConfig};
use tokio::sync::{mpsc, Mutex};
use tracing::{info, warn};

use crate::protocol::snapshot::{now_unix_ms, Origin, ResumeError, Sealer};
use crate::protocol::StartParams;
use crate::service::metrics::{Metrics, Reason};
use crate::session::SessionState;

/// Redis keys are this plus the session's resume id.
pub const KEY_PREFIX: &str = "hmdposer:session:";
/// Longest a connect, a batch or a read may take before it counts as failed.
const REDIS_TIMEOUT: Duration = Duration::from_secs(1);

/// One session's state, to be sealed and written by the writer task.
#[derive(Debug)]
pub struct SnapshotJob {
    pub resume_id: String,
    pub session_id: String,
    pub tenant: String,
    pub params: StartParams,
    pub state: SessionState,
}

/// What one interval hands the writer: sessions to write, ended sessions to forget.
#[derive(Debug, Default)]
pub struct Batch {
    pub write: Vec<SnapshotJob>,
    pub delete: Vec<String>,
}

/// A Redis connection made on first use and remade after a failure.
pub struct SnapshotStore {
    client: redis::Client,
    connection: Mutex<Option<ConnectionManager>>,
    ttl_s: u64,
    metrics: Arc<Metrics>,
}

impl SnapshotStore {
    /// Checks the URL only: Redis may come up after the server does.
    pub fn new(url: &str, ttl: Duration, metrics: Arc<Metrics>) -> Result<Self, String> {
        let client = redis::Client::open(url).map_err(|e| e.to_string())?;
        Ok(SnapshotStore {
            client,
            connection: Mutex::new(None),
            ttl_s: ttl.as_secs().max(1),
            metrics,
        })
    }

    async fn connection(&self) -> Result<ConnectionManager, String> {
        let mut held = self.connection.lock().await;
        if let Some(connection) = held.as_ref() {
            return Ok(connection.clone());
        }
        let config = ConnectionManagerConfig::new()
            .set_connection_timeout(Some(REDIS_TIMEOUT))
            .set_response_timeout(Some(REDIS_TIMEOUT))
            .set_number_of_retries(1);
        let connecting = ConnectionManager::new_with_config(self.client.clone(), config);
        let connection = tokio::time::timeout(REDIS_TIMEOUT, connecting)
            .await
            .map_err(|_| "connect timed out".to_owned())?
            .map_err(|e| e.to_string())?;
        info!("snapshot store connected");
        *held = Some(connection.clone());
        Ok(connection)
    }

    /// The resume token stored under `resume_id`, if any.
    pub async fn read(&self, resume_id: &str) -> Result<Option<String>, String> {
        let mut connection = self.connection().await?;
        let mut get = redis::cmd("GET");
        get.arg(format!("{KEY_PREFIX}{resume_id}"));
        let reading = get.query_async::<Option<String>>(&mut connection);
        tokio::time::timeout(REDIS_TIMEOUT, reading)
            .await
            .map_err(|_| "read timed out".to_owned())?
            .map_err(|e| e.to_string())
    }

    /// Writes `tokens` (resume id, token) with the tokens' time to live and deletes `ended`,
    /// in one pipeline.
    async fn write(&self, tokens: &[(String, String)], ended: &[String]) -> Result<(), String> {
        let mut pipe = redis::pipe();
        for (id, token) in tokens {
            pipe.cmd("SET")
                .arg(format!("{KEY_PREFIX}{id}"))
                .arg(token)
                .arg("EX")
                .arg(self.ttl_s)
                .ignore();
        }
        for id in ended {
            pipe.cmd("DEL").arg(format!("{KEY_PREFIX}{id}")).ignore();
        }
        let mut connection = self.connection().await?;
        let written = tokio::time::timeout(REDIS_TIMEOUT, pipe.query_async::<()>(&mut connection))
            .await
            .map_err(|_| "write timed out".to_owned())?;
        written.map_err(|e| e.to_string())
    }
}

/// The store's side of snapshotting: where batches go, how often, and the store to read from.
#[derive(Clone)]
pub struct SnapshotParts {
    pub store: Arc<SnapshotStore>,
    pub batches: mpsc::Sender<Batch>,
    pub interval: Duration,
}

impl SnapshotStore {
    /// The token to resume `resume_id` from, or why there is none.
    pub async fn token_for(&self, resume_id: &str) -> Result<String, ResumeError> {
        let found = match self.read(resume_id).await {
            Ok(Some(token)) => Ok(token),
            Ok(None) => Err(ResumeError::NotFound),
            Err(e) => Err(ResumeError::StoreUnavailable(e)),
        };
        if let Err(e) = &found {
            let reason = Reason::of(e.reason());
            self.metrics.sessions_refused.get_or_create(&reason).inc();
        }
        found
    }
}

/// Starts the writer task; the store sends it one batch per interval through the returned
/// sender (capacity one: a batch that finds the writer still busy is skipped).
pub fn spawn_writer(store: Arc<SnapshotStore>, sealer: Arc<Sealer>) -> mpsc::Sender<Batch> {
    let (batches, mut received) = mpsc::channel::<Batch>(1);
    tokio::spawn(async move {
        // One log line per failure episode, not one per interval.
        let mut failing = false;
        while let Some(batch) = received.recv().await {
            let started = std::time::Instant::now();
            let now_ms = now_unix_ms();
            let tokens: Vec<(String, String)> = batch
                .write
                .iter()
                .map(|job| {
                    let origin = Origin {
                        session_id: &job.session_id,
                        tenant: &job.tenant,
                        params: &job.params,
                        resume_id: Some(&job.resume_id),
                    };
                    let token = sealer.seal(&origin, &job.state, now_ms);
                    (job.resume_id.clone(), token.token)
                })
                .collect();
            let metrics = &store.metrics;
            match store.write(&tokens, &batch.delete).await {
                Ok(()) => {
                    if std::mem::replace(&mut failing, false) {
                        info!("snapshot store writable again");
                    }
                    metrics.snapshots_written.inc_by(tokens.len() as u64);
                    let bytes: usize = tokens.iter().map(|(_, t)| t.len()).sum();
                    metrics.snapshot_bytes.inc_by(bytes as u64);
                    metrics
                        .snapshot_write_seconds
                        .observe(started.elapsed().as_secs_f64());
                }
                Err(error) => {
                    if !std::mem::replace(&mut failing, true) {
                        warn!(%error, "snapshot store unavailable: skipping snapshots until it is back");
                    }
                    *store.connection.lock().await = None;
                    metrics
                        .snapshots_skipped
                        .get_or_create(&Reason::of("store_unavailable"))
                        .inc_by(tokens.len() as u64);
                }
            }
        }
    });
    batches
}

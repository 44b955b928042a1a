//! Prometheus metrics of the service (text exposition at `/metrics`): sessions, frames, model
//! ticks, batching, latency, and CPU (the model calls' against the process's). docs/api.md lists
//! them.

use std::sync::atomic::AtomicU64;

use prometheus_client::collector::Collector;
use prometheus_client::encoding::text::encode;
use prometheus_client::encoding::{DescriptorEncoder, EncodeLabelSet, EncodeMetric};
use prometheus_client::metrics::counter::{ConstCounter, Counter};
use prometheus_client::metrics::family::Family;
use prometheus_client::metrics::gauge::Gauge;
use prometheus_client::metrics::histogram::{exponential_buckets, Histogram};
use prometheus_client::metrics::info::Info;
use prometheus_client::registry::Registry;

use crate::protocol::ModelInfo;
use crate::service::cpu;

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub struct Reason {
    pub reason: String,
}

impl Reason {
    pub fn of(reason: &str) -> Self {
        Reason {
            reason: reason.to_owned(),
        }
    }
}

/// Why a connection was closed before it was served.
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub struct ConnectionRefusal {
    /// "grpc" or "http".
    pub port: &'static str,
    /// "too_many_from_address", "tls_handshake_failed" or "tls_handshake_timeout".
    pub reason: &'static str,
}

/// Every metric the service updates; cheap to share (`Arc`), all updates are atomic.
pub struct Metrics {
    registry: Registry,
    pub sessions_live: Gauge,
    pub sessions_opened: Counter,
    /// Sessions opened from a resume token (also counted as opened).
    pub sessions_resumed: Counter,
    /// Resume tokens sealed (`checkpoint` answers and `migrate` notices) and their sizes.
    pub resume_tokens: Counter,
    pub resume_token_bytes: Histogram,
    /// `checkpoint`s refused: beyond the session's rate.
    pub checkpoints_refused: Counter,
    /// The snapshot store: sessions written, their bytes, a batch's write time, and sessions
    /// not written (by reason).
    pub snapshots_written: Counter,
    pub snapshot_bytes: Counter,
    pub snapshot_write_seconds: Histogram,
    pub snapshots_skipped: Family<Reason, Counter>,
    /// `--record-dir`: recordings being written, finished, their bytes, events the writer's
    /// queue lost, and recordings deleted by the limits (by reason).
    pub recordings_open: Gauge,
    pub recordings_finished: Counter,
    pub recording_bytes: Counter,
    pub recording_events_dropped: Counter,
    pub recordings_deleted: Family<Reason, Counter>,
    /// `--vmc-target`: datagrams sent, frames the sender's queue dropped, failed sends.
    pub vmc_datagrams_sent: Counter,
    pub vmc_frames_dropped: Counter,
    pub vmc_send_errors: Counter,
    pub sessions_refused: Family<Reason, Counter>,
    pub sessions_closed: Family<Reason, Counter>,
    pub frames_received: Counter,
    pub frames_processed: Counter,
    pub frames_rejected: Family<Reason, Counter>,
    pub model_ticks: Counter,
    pub queued_ticks: Gauge,
    pub workers_ready: Gauge,
    pub batch_sessions: Histogram,
    pub batch_frames: Histogram,
    pub queue_wait_seconds: Histogram,
    /// Of a tick's queue wait, the part a worker was free (waiting for batch partners).
    pub batch_wait_seconds: Histogram,
    /// The batcher's plan (`batch_wait`): the oldest tick's wait, the batch that ends it
    /// early, and the measured over warm-up call time.
    pub batch_wait_target_seconds: Gauge<f64, AtomicU64>,
    pub batch_target_sessions: Gauge,
    pub call_contention: Gauge<f64, AtomicU64>,
    pub inference_seconds: Histogram,
    /// CPU time of the model worker threads inside model calls.
    pub model_cpu_seconds: Counter<f64, AtomicU64>,
    pub latency_seconds: Histogram,
    pub session_tick_rate_hz: Histogram,
    /// Connections closed before they were served, by port and reason.
    pub connections_refused: Family<ConnectionRefusal, Counter>,
    /// Model calls that panicked (their sessions were closed, the worker went on).
    pub worker_panics: Counter,
}

/// The process's CPU time, read on each scrape (the Prometheus client convention's name, so
/// dashboards find it).
#[derive(Debug)]
struct ProcessCpu;

impl Collector for ProcessCpu {
    fn encode(&self, mut encoder: DescriptorEncoder) -> Result<(), std::fmt::Error> {
        let Some(spent) = cpu::process_time() else {
            return Ok(());
        };
        let counter = ConstCounter::new(spent.as_secs_f64());
        let metric = encoder.encode_descriptor(
            "process_cpu_seconds",
            "CPU time of the whole server process, user and system",
            None,
            counter.metric_type(),
        )?;
        counter.encode(metric)
    }
}

/// The value of one sample line (`name{labels} value`, the name with its labels) of a
/// Prometheus text exposition: what tests and the load test read back from `/metrics`.
pub fn sample_value(exposition: &str, sample: &str) -> Option<f64> {
    exposition.lines().find_map(|line| {
        line.strip_prefix(sample)?
            .strip_prefix(' ')?
            .trim()
            .parse()
            .ok()
    })
}

fn latency_buckets() -> impl Iterator<Item = f64> {
    // 50 us .. ~3.3 s: a tick budget is 16.7 ms, so the interesting range is well covered.
    exponential_buckets(50e-6, 2.0, 17)
}

impl Metrics {
    pub fn new(model: &ModelInfo) -> Self {
        let mut registry = Registry::default();
        let metrics = Metrics {
            registry: Registry::default(),
            sessions_live: Gauge::default(),
            sessions_opened: Counter::default(),
            sessions_resumed: Counter::default(),
            resume_tokens: Counter::default(),
            checkpoints_refused: Counter::default(),
            resume_token_bytes: Histogram::new(exponential_buckets(1024.0, 2.0, 10)),
            snapshots_written: Counter::default(),
            snapshot_bytes: Counter::default(),
            snapshot_write_seconds: Histogram::new(latency_buckets()),
            snapshots_skipped: Family::default(),
            recordings_open: Gauge::default(),
            recordings_finished: Counter::default(),
            recording_bytes: Counter::default(),
            recording_events_dropped: Counter::default(),
            recordings_deleted: Family::default(),
            vmc_datagrams_sent: Counter::default(),
            vmc_frames_dropped: Counter::default(),
            vmc_send_errors: Counter::default(),
            connections_refused: Family::default(),
            worker_panics: Counter::default(),
            sessions_refused: Family::default(),
            sessions_closed: Family::default(),
            frames_received: Counter::default(),
            frames_processed: Counter::default(),
            frames_rejected: Family::default(),
            model_ticks: Counter::default(),
            queued_ticks: Gauge::default(),
            workers_ready: Gauge::default(),
            batch_sessions: Histogram::new(exponential_buckets(1.0, 2.0, 10)),
            batch_frames: Histogram::new(exponential_buckets(1.0, 2.0, 7)),
            queue_wait_seconds: Histogram::new(latency_buckets()),
            batch_wait_seconds: Histogram::new(latency_buckets()),
            batch_wait_target_seconds: Gauge::default(),
            batch_target_sessions: Gauge::default(),
            call_contention: Gauge::default(),
            inference_seconds: Histogram::new(latency_buckets()),
            model_cpu_seconds: Counter::default(),
            latency_seconds: Histogram::new(latency_buckets()),
            session_tick_rate_hz: Histogram::new([
                1.0, 10.0, 30.0, 50.0, 55.0, 58.0, 59.5, 60.5, 62.0, 65.0, 90.0,
            ]),
        };
        let m = &metrics;
        registry.register(
            "hmdposer_sessions_live",
            "Sessions open now",
            m.sessions_live.clone(),
        );
        registry.register(
            "hmdposer_sessions_opened",
            "Sessions accepted",
            m.sessions_opened.clone(),
        );
        registry.register(
            "hmdposer_connections_refused",
            "Connections closed before they were served: too many from one address, or a failed or \
             slow TLS handshake",
            m.connections_refused.clone(),
        );
        registry.register(
            "hmdposer_sessions_resumed",
            "Sessions opened from a resume token (also counted in sessions_opened)",
            m.sessions_resumed.clone(),
        );
        registry.register(
            "hmdposer_resume_tokens",
            "Resume tokens sealed (checkpoint answers and migrate notices)",
            m.resume_tokens.clone(),
        );
        registry.register(
            "hmdposer_checkpoints_refused",
            "Checkpoint requests refused: beyond the session's checkpoint rate",
            m.checkpoints_refused.clone(),
        );
        registry.register(
            "hmdposer_resume_token_bytes",
            "Size of the resume tokens sealed, in bytes of token text",
            m.resume_token_bytes.clone(),
        );
        registry.register(
            "hmdposer_snapshots_written",
            "Session snapshots written to the snapshot store",
            m.snapshots_written.clone(),
        );
        registry.register(
            "hmdposer_snapshot_bytes",
            "Bytes of resume tokens written to the snapshot store",
            m.snapshot_bytes.clone(),
        );
        registry.register(
            "hmdposer_snapshot_write_seconds",
            "Time to seal and write one interval's batch of snapshots",
            m.snapshot_write_seconds.clone(),
        );
        registry.register(
            "hmdposer_snapshots_skipped",
            "Session snapshots not written, by reason (store_unavailable, writer_busy)",
            m.snapshots_skipped.clone(),
        );
        registry.register(
            "hmdposer_recordings_open",
            "Session recordings being written (--record-dir)",
            m.recordings_open.clone(),
        );
        registry.register(
            "hmdposer_recordings_finished",
            "Session recordings closed",
            m.recordings_finished.clone(),
        );
        registry.register(
            "hmdposer_recording_bytes",
            "Bytes written to session recordings",
            m.recording_bytes.clone(),
        );
        registry.register(
            "hmdposer_recording_events_dropped",
            "Recording events lost because the writer's queue was full (the recording is marked \
             incomplete)",
            m.recording_events_dropped.clone(),
        );
        registry.register(
            "hmdposer_vmc_datagrams_sent",
            "VMC (OSC over UDP) datagrams sent to --vmc-target receivers",
            m.vmc_datagrams_sent.clone(),
        );
        registry.register(
            "hmdposer_vmc_frames_dropped",
            "VMC frames dropped because the sender's queue was full",
            m.vmc_frames_dropped.clone(),
        );
        registry.register(
            "hmdposer_vmc_send_errors",
            "VMC datagrams the operating system refused to send",
            m.vmc_send_errors.clone(),
        );
        registry.register(
            "hmdposer_recordings_deleted",
            "Finished recordings deleted by the limits, by reason (age, total_size)",
            m.recordings_deleted.clone(),
        );
        registry.register(
            "hmdposer_worker_panics",
            "Model calls that panicked; their sessions were closed with INTERNAL",
            m.worker_panics.clone(),
        );
        registry.register(
            "hmdposer_sessions_refused",
            "Sessions refused, by reason",
            m.sessions_refused.clone(),
        );
        registry.register(
            "hmdposer_sessions_closed",
            "Sessions closed, by reason",
            m.sessions_closed.clone(),
        );
        registry.register(
            "hmdposer_frames_received",
            "Frames received from clients",
            m.frames_received.clone(),
        );
        registry.register(
            "hmdposer_frames_processed",
            "Frames accepted into a session",
            m.frames_processed.clone(),
        );
        registry.register(
            "hmdposer_frames_rejected",
            "Frames or messages rejected, by reason",
            m.frames_rejected.clone(),
        );
        registry.register(
            "hmdposer_model_ticks",
            "Session ticks stepped through the model",
            m.model_ticks.clone(),
        );
        registry.register(
            "hmdposer_queued_ticks",
            "Ready ticks waiting for a model call",
            m.queued_ticks.clone(),
        );
        registry.register(
            "hmdposer_workers_ready",
            "Model worker threads that completed their warm-up step",
            m.workers_ready.clone(),
        );
        registry.register(
            "hmdposer_batch_sessions",
            "Sessions per model call",
            m.batch_sessions.clone(),
        );
        registry.register(
            "hmdposer_batch_frames",
            "Ticks per session in one model call (catch-up chunk length)",
            m.batch_frames.clone(),
        );
        registry.register(
            "hmdposer_queue_wait_seconds",
            "From a tick becoming ready to its model call starting",
            m.queue_wait_seconds.clone(),
        );
        registry.register(
            "hmdposer_batch_wait_seconds",
            "Of a tick's queue wait, the time a model worker was free: waiting for batch partners",
            m.batch_wait_seconds.clone(),
        );
        registry.register(
            "hmdposer_batch_wait_target_seconds",
            "How long the oldest ready tick waits for batch partners now (from the load and \
             --latency-budget-ms)",
            m.batch_wait_target_seconds.clone(),
        );
        registry.register(
            "hmdposer_batch_target_sessions",
            "Queued sessions that start a model call before that wait ends",
            m.batch_target_sessions.clone(),
        );
        registry.register(
            "hmdposer_call_contention",
            "Model calls' time over their warm-up time, smoothed (the cores and memory are shared)",
            m.call_contention.clone(),
        );
        registry.register(
            "hmdposer_inference_seconds",
            "Duration of one model call",
            m.inference_seconds.clone(),
        );
        registry.register(
            "hmdposer_model_cpu_seconds",
            "CPU time the model worker threads spent in model calls (against \
             process_cpu_seconds: the share of the server's CPU that is inference)",
            m.model_cpu_seconds.clone(),
        );
        registry.register_collector(Box::new(ProcessCpu));
        registry.register(
            "hmdposer_latency_seconds",
            "From the frame completing a tick arriving to its pose being sent",
            m.latency_seconds.clone(),
        );
        registry.register(
            "hmdposer_session_tick_rate_hz",
            "Mean pose rate of each session over its life, observed when it closes",
            m.session_tick_rate_hz.clone(),
        );
        registry.register(
            "hmdposer_model",
            "The loaded model",
            Info::new(vec![
                ("architecture".to_owned(), model.architecture.clone()),
                ("feature_layout".to_owned(), model.feature_layout.clone()),
                ("hidden_size".to_owned(), model.hidden_size.to_string()),
                ("provenance".to_owned(), model.provenance.clone()),
                ("onnx_sha256".to_owned(), model.onnx_sha256.clone()),
                ("runtime".to_owned(), model.runtime.clone()),
                ("body".to_owned(), model.body.file.clone()),
            ]),
        );
        Metrics {
            registry,
            ..metrics
        }
    }

    /// The Prometheus text exposition of every metric.
    pub fn render(&self) -> String {
        let mut text = String::new();
        encode(&mut text, &self.registry).expect("writing to a String cannot fail");
        text
    }
}

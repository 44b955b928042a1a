//! Live session recording (`--record-dir`): what each recorded session received (its start,
//! every frame handed to the session, every calibration) and how its ticks were stepped, for
//! `hmdposer replay --recording` to reproduce its poses bit for bit. One OS thread writes.

mod writer;

use std::path::PathBuf;
use std::sync::mpsc::{SyncSender, TrySendError};
use std::sync::Arc;
use std::time::Duration;

use crate::calibration::Calibration;
use crate::frame::Frame;
use crate::protocol::{ModelInfo, StartParams};
use crate::service::metrics::Metrics;
use crate::service::session_id::SessionId;

/// Events queued for the writer before recordings lose some (counted, and the recording is
/// marked incomplete): about 4 s of frames for 256 sessions at 90 Hz.
const QUEUE_CAPACITY: usize = 100_000;

/// `hmdposer serve`'s recording flags (flattened into `ServeArgs`).
#[derive(Debug, Clone, clap::Args)]
pub struct RecordArgs {
    /// Record sessions into this directory, one sub-directory per session (its start, every
    /// frame and calibration it received, and how its ticks were stepped), replayable bit for
    /// bit with `hmdposer replay --recording`. Off by default. Recordings hold body motion,
    /// which can identify a person: see docs/api.md, "Recording".
    #[arg(long, env = "HMDPOSER_RECORD_DIR")]
    pub record_dir: Option<PathBuf>,

    /// Record only sessions whose start says `record: true` (the user agreed); without it every
    /// session is recorded unless its start says `record: false`.
    #[arg(
        long,
        env = "HMDPOSER_RECORD_CONSENT_REQUIRED",
        requires = "record_dir"
    )]
    pub record_consent_required: bool,

    /// Largest recording of one session, in MiB; it stops there, marked truncated (a 90 Hz
    /// session writes about 32 KB/s: 256 MiB is over two hours).
    #[arg(long, env = "HMDPOSER_RECORD_MAX_SESSION_MB", default_value_t = 256.0)]
    pub record_max_session_mb: f64,

    /// Largest total of all recordings, in MiB: the oldest finished ones are deleted beyond it.
    #[arg(long, env = "HMDPOSER_RECORD_MAX_TOTAL_MB", default_value_t = 4096.0)]
    pub record_max_total_mb: f64,

    /// Finished recordings older than this many hours are deleted.
    #[arg(long, env = "HMDPOSER_RECORD_MAX_AGE_H", default_value_t = 168.0)]
    pub record_max_age_h: f64,
}

/// Recording as configured (None in `Config` when `--record-dir` is not given).
#[derive(Debug, Clone, PartialEq)]
pub struct RecordConfig {
    pub dir: PathBuf,
    pub consent_required: bool,
    pub max_session_bytes: u64,
    pub max_total_bytes: u64,
    pub max_age: Duration,
}

impl RecordArgs {
    /// The validated configuration, or the flag and why not.
    pub fn config(&self) -> Result<Option<RecordConfig>, (&'static str, String)> {
        let Some(dir) = &self.record_dir else {
            return Ok(None);
        };
        let mib = |flag, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok((v * 1024.0 * 1024.0) as u64)
            } else {
                Err((flag, format!("must be a positive number of MiB, not {v}")))
            }
        };
        if !(self.record_max_age_h.is_finite() && self.record_max_age_h > 0.0) {
            return Err((
                "record-max-age-h",
                "must be a positive number of hours".into(),
            ));
        }
        Ok(Some(RecordConfig {
            dir: dir.clone(),
            consent_required: self.record_consent_required,
            max_session_bytes: mib("record-max-session-mb", self.record_max_session_mb)?,
            max_total_bytes: mib("record-max-total-mb", self.record_max_total_mb)?,
            max_age: Duration::from_secs_f64(self.record_max_age_h * 3600.0),
        }))
    }
}

/// What a session's recording receives, in order.
#[derive(Debug)]
enum Entry {
    Frame(Box<Frame>),
    Calibrate(Calibration),
    /// One model call stepped this many of the session's ticks.
    Chunk(usize),
}

#[derive(Debug)]
enum Event {
    Open {
        key: u64,
        dir_name: String,
        start: Box<StartParams>,
        tenant: String,
    },
    Entry {
        key: u64,
        seq: u64,
        entry: Entry,
    },
    Close {
        key: u64,
        seq: u64,
        reason: String,
    },
}

/// The writer's handle: decides which sessions are recorded and opens their recordings.
#[derive(Clone)]
pub struct Recorder {
    tx: SyncSender<Event>,
    consent_required: bool,
    metrics: Arc<Metrics>,
}

impl Recorder {
    /// Creates the directory, sweeps it (age, total size) and starts the writer thread, which
    /// ends once this handle and every recording are dropped.
    pub fn spawn(
        config: RecordConfig,
        model: Arc<ModelInfo>,
        body_sha256: String,
        metrics: Arc<Metrics>,
    ) -> std::io::Result<(Recorder, WriterThread)> {
        std::fs::create_dir_all(&config.dir)?;
        let (tx, rx) = std::sync::mpsc::sync_channel(QUEUE_CAPACITY);
        let consent_required = config.consent_required;
        let writer = writer::Writer::new(config, model, body_sha256, Arc::clone(&metrics));
        let thread = std::thread::Builder::new()
            .name("hmdposer-recorder".into())
            .spawn(move || writer.run(rx))?;
        let recorder = Recorder {
            tx,
            consent_required,
            metrics,
        };
        Ok((recorder, WriterThread(thread)))
    }

    /// A recording for this session, if it is to be recorded: not a resumed one (its state
    /// came from elsewhere), not one whose start said `record: false`, and with
    /// `--record-consent-required` only one whose start said `record: true`.
    pub fn open(
        &self,
        id: SessionId,
        params: &StartParams,
        resumed: bool,
        tenant: &str,
    ) -> Option<Recording> {
        let wanted = params.record.unwrap_or(!self.consent_required);
        if resumed || !wanted {
            return None;
        }
        let key = id.0;
        let started = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap_or_default()
            .as_millis();
        let event = Event::Open {
            key,
            dir_name: format!("{started}-{id}"),
            start: Box::new(params.clone()),
            tenant: tenant.to_owned(),
        };
        let mut recording = Recording {
            key,
            seq: 0,
            tx: self.tx.clone(),
            metrics: Arc::clone(&self.metrics),
        };
        recording.send(event).then_some(recording)
    }
}

/// The writer thread, for a shutdown to wait until the last recordings are on disk.
pub struct WriterThread(std::thread::JoinHandle<()>);

impl WriterThread {
    /// Waits (at most `within`) for the thread to flush and close every recording; it does
    /// once the store, which holds the senders, is gone.
    pub async fn finished(self, within: Duration) {
        let thread = self.0;
        let joined = tokio::task::spawn_blocking(move || thread.join());
        if tokio::time::timeout(within, joined).await.is_err() {
            tracing::warn!("the recorder did not finish writing in time");
        }
    }
}

/// One session's recording; the store's `Live` holds it and reports in order.
pub struct Recording {
    key: u64,
    /// Entries sent so far: the writer sees a gap in these when one was dropped.
    seq: u64,
    tx: SyncSender<Event>,
    metrics: Arc<Metrics>,
}

impl Recording {
    /// A frame the session took (or refused as invalid: replay refuses it the same way).
    pub fn frame(&mut self, frame: &Frame) {
        self.entry(Entry::Frame(Box::new(frame.clone())));
    }

    pub fn calibrate(&mut self, calibration: &Calibration) {
        self.entry(Entry::Calibrate(*calibration));
    }

    /// A model call stepped `ticks` of this session's ticks at once.
    pub fn chunk(&mut self, ticks: usize) {
        self.entry(Entry::Chunk(ticks));
    }

    pub fn close(mut self, reason: &str) {
        self.seq += 1;
        let event = Event::Close {
            key: self.key,
            seq: self.seq,
            reason: reason.to_owned(),
        };
        self.send(event);
    }

    fn entry(&mut self, entry: Entry) {
        self.seq += 1;
        let event = Event::Entry {
            key: self.key,
            seq: self.seq,
            entry,
        };
        self.send(event);
    }

    /// Never blocks the store: a full queue loses the event (the writer notices the gap).
    fn send(&mut self, event: Event) -> bool {
        match self.tx.try_send(event) {
            Ok(()) => true,
            Err(TrySendError::Full(_)) => {
                self.metrics.recording_events_dropped.inc();
                false
            }
            Err(TrySendError::Disconnected(_)) => false,
        }
    }
}

//! The recorder's thread: one directory per recorded session, written as events arrive, and the
//! recording directory kept within its age and size limits (oldest finished recordings go
//! first). File errors end that recording, never its session.

use std::collections::HashMap;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::sync::Arc;
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use tracing::warn;

use super::{Entry, Event, RecordConfig};
use crate::protocol::recording::{
    Meta, RecordedModel, CHUNKS_FILE, FORMAT, MESSAGES_FILE, META_FILE,
};
use crate::protocol::{client_message_to_json, start_to_json, Inbound, ModelInfo};
use crate::service::metrics::{Metrics, Reason};

/// How often open recordings are flushed to disk, and the directory swept.
const FLUSH_EVERY: Duration = Duration::from_secs(1);
const SWEEP_EVERY: Duration = Duration::from_secs(60);

struct Open {
    dir: PathBuf,
    messages: BufWriter<File>,
    chunks: BufWriter<File>,
    next_seq: u64,
    meta: Meta,
    /// Stopped writing (limit or file error); the meta says why.
    stopped: bool,
}

pub(super) struct Writer {
    config: RecordConfig,
    model: RecordedModel,
    metrics: Arc<Metrics>,
    open: HashMap<u64, Open>,
}

fn unix_ms() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .unwrap_or_default()
        .as_millis() as u64
}

impl Writer {
    pub(super) fn new(
        config: RecordConfig,
        model: Arc<ModelInfo>,
        body_sha256: String,
        metrics: Arc<Metrics>,
    ) -> Writer {
        Writer {
            config,
            model: RecordedModel::new(&model, body_sha256),
            metrics,
            open: HashMap::new(),
        }
    }

    pub(super) fn run(mut self, events: Receiver<Event>) {
        self.sweep();
        let (mut flushed, mut swept) = (Instant::now(), Instant::now());
        loop {
            match events.recv_timeout(FLUSH_EVERY) {
                Ok(event) => self.on_event(event),
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => break,
            }
            if flushed.elapsed() >= FLUSH_EVERY {
                for open in self.open.values_mut() {
                    let _ = open.messages.flush();
                    let _ = open.chunks.flush();
                }
                flushed = Instant::now();
            }
            if swept.elapsed() >= SWEEP_EVERY {
                self.sweep();
                swept = Instant::now();
            }
        }
        // The server is gone: what is open ends here, as the sessions did.
        for key in self.open.keys().copied().collect::<Vec<_>>() {
            self.close(key, u64::MAX, "server stopped");
        }
    }

    fn on_event(&mut self, event: Event) {
        match event {
            Event::Open {
                key,
                dir_name,
                start,
                tenant,
            } => {
                if let Err(e) = self.open(key, &dir_name, &start, tenant) {
                    warn!(error = %e, "recording {dir_name} not started");
                }
            }
            Event::Entry { key, seq, entry } => self.entry(key, seq, entry),
            Event::Close { key, seq, reason } => self.close(key, seq, &reason),
        }
    }

    fn open(
        &mut self,
        key: u64,
        dir_name: &str,
        start: &crate::protocol::StartParams,
        tenant: String,
    ) -> std::io::Result<()> {
        let dir = self.config.dir.join(dir_name);
        std::fs::create_dir_all(&dir)?;
        let mut messages = BufWriter::new(File::create(dir.join(MESSAGES_FILE))?);
        let chunks = BufWriter::new(File::create(dir.join(CHUNKS_FILE))?);
        let start = serde_json::json!({ "start": start_to_json(start) });
        let line = format!("{start}\n");
        messages.write_all(line.as_bytes())?;
        let session_id = dir_name.rsplit('-').next().unwrap_or(dir_name).to_owned();
        let meta = Meta {
            format: FORMAT.to_owned(),
            session_id,
            tenant,
            server_version: env!("CARGO_PKG_VERSION").to_owned(),
            model: self.model.clone(),
            started_unix_ms: unix_ms(),
            ended_unix_ms: None,
            close_reason: None,
            messages: 0,
            chunks: 0,
            bytes: line.len() as u64,
            gaps: 0,
            truncated: false,
            complete: false,
        };
        write_meta(&dir, &meta)?;
        self.metrics.recordings_open.inc();
        self.metrics.recording_bytes.inc_by(line.len() as u64);
        self.open.insert(
            key,
            Open {
                dir,
                messages,
                chunks,
                next_seq: 1,
                meta,
                stopped: false,
            },
        );
        Ok(())
    }

    fn entry(&mut self, key: u64, seq: u64, entry: Entry) {
        let limit = self.config.max_session_bytes;
        let Some(open) = self.open.get_mut(&key) else {
            return;
        };
        if seq != open.next_seq {
            open.meta.gaps += seq.saturating_sub(open.next_seq);
        }
        open.next_seq = seq + 1;
        if open.stopped {
            return;
        }
        let (line, chunk) = match entry {
            Entry::Frame(frame) => (json_line(Inbound::Frame(frame)), false),
            Entry::Calibrate(c) => (json_line(Inbound::Calibrate(c)), false),
            Entry::Chunk(ticks) => (format!("{} {ticks}\n", open.meta.messages), true),
        };
        if open.meta.bytes + line.len() as u64 > limit {
            open.meta.truncated = true;
            open.stopped = true;
            return;
        }
        let file = if chunk {
            &mut open.chunks
        } else {
            &mut open.messages
        };
        if let Err(e) = file.write_all(line.as_bytes()) {
            warn!(error = %e, dir = %open.dir.display(), "recording stopped");
            open.stopped = true;
            return;
        }
        if chunk {
            open.meta.chunks += 1;
        } else {
            open.meta.messages += 1;
        }
        open.meta.bytes += line.len() as u64;
        self.metrics.recording_bytes.inc_by(line.len() as u64);
    }

    fn close(&mut self, key: u64, seq: u64, reason: &str) {
        let Some(mut open) = self.open.remove(&key) else {
            return;
        };
        if seq != u64::MAX && seq != open.next_seq {
            open.meta.gaps += seq.saturating_sub(open.next_seq);
        }
        let flushed = open.messages.flush().and_then(|()| open.chunks.flush());
        open.meta.ended_unix_ms = Some(unix_ms());
        open.meta.close_reason = Some(reason.to_owned());
        open.meta.complete =
            flushed.is_ok() && !open.stopped && open.meta.gaps == 0 && seq != u64::MAX;
        if let Err(e) = write_meta(&open.dir, &open.meta) {
            warn!(error = %e, dir = %open.dir.display(), "recording's meta.json not written");
        }
        self.metrics.recordings_open.dec();
        self.metrics.recordings_finished.inc();
        self.sweep();
    }

    /// Deletes finished recordings older than the age limit, then the oldest until the total
    /// is within its limit (open recordings count towards the total but are kept).
    fn sweep(&mut self) {
        let Ok(entries) = std::fs::read_dir(&self.config.dir) else {
            return;
        };
        let open: Vec<&Path> = self.open.values().map(|o| o.dir.as_path()).collect();
        let now = unix_ms();
        let mut finished = Vec::new();
        let mut total = 0u64;
        for entry in entries.flatten() {
            let dir = entry.path();
            let Ok(text) = std::fs::read_to_string(dir.join(META_FILE)) else {
                continue;
            };
            let size = dir_size(&dir);
            total += size;
            if open.contains(&dir.as_path()) {
                continue;
            }
            // Only the start time matters here; a meta.json this server cannot read whole (an
            // older or newer format) falls back to the directory's time.
            let started = serde_json::from_str::<serde_json::Value>(&text)
                .ok()
                .and_then(|meta| meta.get("started_unix_ms")?.as_u64())
                .or_else(|| modified_unix_ms(&dir))
                .unwrap_or(0);
            finished.push((started, size, dir));
        }
        finished.sort();
        let max_age_ms = self.config.max_age.as_millis() as u64;
        for (started, size, dir) in finished {
            let reason = if now.saturating_sub(started) > max_age_ms {
                "age"
            } else if total > self.config.max_total_bytes {
                "total_size"
            } else {
                continue;
            };
            if std::fs::remove_dir_all(&dir).is_ok() {
                total -= size;
                self.metrics
                    .recordings_deleted
                    .get_or_create(&Reason::of(reason))
                    .inc();
            }
        }
    }
}

fn json_line(message: Inbound) -> String {
    let json = client_message_to_json(message);
    // A frame or calibration always serialises; the fallback keeps the line count honest.
    let mut line = serde_json::to_string(&json).unwrap_or_else(|_| "{}".into());
    line.push('\n');
    line
}

fn write_meta(dir: &Path, meta: &Meta) -> std::io::Result<()> {
    let tmp = dir.join(format!("{META_FILE}.tmp"));
    let text = serde_json::to_string_pretty(meta).map_err(std::io::Error::other)?;
    std::fs::write(&tmp, text + "\n")?;
    std::fs::rename(tmp, dir.join(META_FILE))
}

fn dir_size(dir: &Path) -> u64 {
    std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .flatten()
                .filter_map(|e| e.metadata().ok())
                .map(|m| m.len())
                .sum()
        })
        .unwrap_or(0)
}

fn modified_unix_ms(dir: &Path) -> Option<u64> {
    let modified = std::fs::metadata(dir).ok()?.modified().ok()?;
    Some(modified.duration_since(UNIX_EPOCH).ok()?.as_millis() as u64)
}

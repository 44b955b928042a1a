//! The session recording format (`hmdposer-recording/1`, written by `--record-dir`): a
//! directory per session with its client messages in the JSON mirror, the chunking of its
//! model calls and a meta.json; read back here for `hmdposer replay --recording`.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::{inbound_from_json, Inbound, ModelInfo, StartParams};
use crate::replay::Taken;

/// The recording format, named in every meta.json.
pub const FORMAT: &str = "hmdposer-recording/1";
/// The session's client messages in the JSON mirror, one per line: `start` (without resume
/// fields), then every `frame` and `calibrate` in the order the session took them. The same
/// lines a WebSocket client sends, so a recording can also be streamed to a live server.
pub const MESSAGES_FILE: &str = "session.jsonl";
/// One line per model call that stepped the session: `AFTER TICKS`: the call's results were
/// applied after the first AFTER messages (start excluded) of session.jsonl, TICKS at once.
pub const CHUNKS_FILE: &str = "chunks.txt";
pub const META_FILE: &str = "meta.json";

/// meta.json: what was recorded, on what, and whether it is whole. No credentials: the
/// tenant's name only, never a key, token or resume token.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Meta {
    pub format: String,
    pub session_id: String,
    pub tenant: String,
    pub server_version: String,
    pub model: RecordedModel,
    pub started_unix_ms: u64,
    pub ended_unix_ms: Option<u64>,
    pub close_reason: Option<String>,
    pub messages: u64,
    pub chunks: u64,
    pub bytes: u64,
    /// Events the writer's queue lost: the recording cannot be replayed exactly.
    pub gaps: u64,
    /// Stopped at --record-max-session-mb.
    pub truncated: bool,
    /// Replayable bit for bit: its close recorded (any reason), nothing lost, nothing cut.
    pub complete: bool,
}

/// The model and body model that served the session (replay needs the same for the same
/// poses).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RecordedModel {
    pub architecture: String,
    pub hidden_size: u32,
    pub provenance: String,
    pub onnx_sha256: String,
    /// Empty in recordings made before weights-only model directories existed.
    #[serde(default)]
    pub weights_sha256: String,
    pub runtime: String,
    /// The native kernel (`avx512`, `avx2`, ...); empty for tract.
    #[serde(default)]
    pub kernel: String,
    pub body_file: String,
    pub body_sha256: String,
}

impl RecordedModel {
    /// The network's identity as `Manifest::model_sha256` defines it: the ONNX sha256, or for
    /// a directory without ONNX, the weights'.
    pub fn model_sha256(&self) -> &str {
        if self.onnx_sha256.is_empty() {
            &self.weights_sha256
        } else {
            &self.onnx_sha256
        }
    }

    /// Whether `manifest` is the network this was recorded on (an ONNX and a weights digest
    /// never coincide, so comparing identities compares like with like).
    pub fn is(&self, manifest: &crate::model::Manifest) -> bool {
        self.model_sha256() == manifest.model_sha256()
    }

    pub fn new(model: &ModelInfo, body_sha256: String) -> RecordedModel {
        RecordedModel {
            architecture: model.architecture.clone(),
            hidden_size: model.hidden_size,
            provenance: model.provenance.clone(),
            onnx_sha256: model.onnx_sha256.clone(),
            weights_sha256: model.weights_sha256.clone(),
            runtime: model.runtime.clone(),
            kernel: model.kernel.clone(),
            body_file: model.body.file.clone(),
            body_sha256,
        }
    }
}

/// A recording read back.
#[derive(Debug, Clone)]
pub struct Recording {
    pub meta: Meta,
    pub start: StartParams,
    /// The frames and calibrations, in the order the session took them.
    pub messages: Vec<Taken>,
    /// `(after, ticks)` per model call, in order.
    pub chunks: Vec<(usize, usize)>,
}

#[derive(Debug, thiserror::Error)]
pub enum RecordingError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}:{line}: {message}")]
    Malformed {
        path: PathBuf,
        line: usize,
        message: String,
    },
}

/// Reads the recording in `dir`.
pub fn read(dir: &Path) -> Result<Recording, RecordingError> {
    let read_text = |name: &str| {
        let path = dir.join(name);
        std::fs::read_to_string(&path).map_err(|source| RecordingError::Io { path, source })
    };
    let malformed = |name: &str, line: usize, message: String| RecordingError::Malformed {
        path: dir.join(name),
        line,
        message,
    };
    let meta: Meta = serde_json::from_str(&read_text(META_FILE)?)
        .map_err(|e| malformed(META_FILE, e.line(), e.to_string()))?;
    if meta.format != FORMAT {
        return Err(malformed(
            META_FILE,
            1,
            format!("format {:?}, not {FORMAT}", meta.format),
        ));
    }
    let text = read_text(MESSAGES_FILE)?;
    let mut start = None;
    let mut messages = Vec::new();
    for (i, line) in text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
    {
        let message =
            inbound_from_json(line).map_err(|e| malformed(MESSAGES_FILE, i + 1, e.to_string()))?;
        match (message, &start) {
            (Inbound::Start(params), None) => start = Some(params),
            (Inbound::Frame(_) | Inbound::Calibrate(_), None) | (Inbound::Start(_), Some(_)) => {
                return Err(malformed(
                    MESSAGES_FILE,
                    i + 1,
                    "start must come first, once".into(),
                ));
            }
            (Inbound::Frame(frame), Some(_)) => messages.push(Taken::Frame(frame)),
            (Inbound::Calibrate(calibration), Some(_)) => {
                messages.push(Taken::Calibrate(calibration))
            }
            (Inbound::End | Inbound::Checkpoint, _) => {
                return Err(malformed(
                    MESSAGES_FILE,
                    i + 1,
                    "not a recorded message".into(),
                ));
            }
        }
    }
    let start = start.ok_or_else(|| malformed(MESSAGES_FILE, 1, "no start".into()))?;
    let mut chunks = Vec::new();
    for (i, line) in read_text(CHUNKS_FILE)?.lines().enumerate() {
        let parsed = line
            .split_once(' ')
            .and_then(|(after, ticks)| Some((after.parse().ok()?, ticks.parse().ok()?)));
        let chunk =
            parsed.ok_or_else(|| malformed(CHUNKS_FILE, i + 1, "not AFTER TICKS".into()))?;
        chunks.push(chunk);
    }
    Ok(Recording {
        meta,
        start,
        messages,
        chunks,
    })
}

impl Recording {
    /// The session as the server ran it, with every pose part computed (in the session's
    /// output convention) and no backlog bound (the server's dropped frames were not recorded).
    pub fn session_config(&self) -> crate::session::SessionConfig {
        let mut config = self.start.session_config(usize::MAX);
        config.output = crate::session::OutputSelection {
            convention: config.output.convention,
            rig: config.output.rig,
            smoothing: config.output.smoothing,
            ..crate::session::OutputSelection::everything_in_model_world()
        };
        config
    }
}

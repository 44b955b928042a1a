//! The HMD-Poser network as the server runs it: a model directory (manifest, ONNX, weights) loaded
//! once on the native engine or tract, stepped for a batch of sessions with their carried state.

mod embedded;
mod manifest;
// SIMD and AMX intrinsics; each unsafe block states the CPU feature or layout it relies on.
#[allow(unsafe_code)]
pub mod native;
mod precision;
mod runtime;
#[cfg(feature = "tract")]
mod tract;
mod worker;

use std::path::PathBuf;

pub use embedded::{
    default_body, default_model, default_model_dir, open_model, open_model_and_body, ModelAndBody,
    OpenError, DEFAULT_MODEL_LABEL,
};
pub use manifest::{
    BodyModelKind, BodyModelSpec, Dim, Manifest, ModelDir, ModelParts, NetworkConfig, Provenance,
    ProvenanceSource, StateSpec, TensorSpec, WeightsSpec, ARCHITECTURE, FEATURE_LAYOUT, FORMAT,
    WEIGHTS_LAYOUT,
};
pub use precision::{Precision, PrecisionChoice};
pub use runtime::{batch_bucket, Model, Runtime};
pub use worker::ModelWorker;

// The network's frame sizes are the stages' own constants, named once there.
pub use crate::body::NUM_BETAS;
pub use crate::features::FEATURE_LEN;
pub use crate::kinematics::POSE6D_LEN;
/// LSTMs whose state a session carries: 2 blocks x 8 parts, index `block * 8 + part`.
pub const NUM_LSTM: usize = 16;
/// The only frame rate the network was trained at: the resampler's tick rate.
pub const FRAME_RATE_HZ: u32 = crate::resample::TICK_RATE_HZ as u32;
const _: () = assert!(FRAME_RATE_HZ as f64 == crate::resample::TICK_RATE_HZ);

/// One session's recurrent state, batch-first: `h[k * H + j]` is unit `j` of LSTM `k`.
#[derive(Debug, Clone, PartialEq)]
pub struct LstmState {
    pub h: Vec<f32>,
    pub c: Vec<f32>,
}

impl LstmState {
    /// The official `None` state (what a new session starts from); `len` is `Model::state_len()`.
    pub fn zeros(len: usize) -> Self {
        Self {
            h: vec![0.0; len],
            c: vec![0.0; len],
        }
    }
}

/// One session's share of a batched step: `frames` feature vectors and the state to advance.
#[derive(Debug)]
pub struct StepRequest<'a> {
    /// `frames * 135` values, frame-major.
    pub features: &'a [f32],
    /// Advanced in place by exactly `frames` frames, and only when the whole step succeeds.
    pub state: &'a mut LstmState,
}

/// What the network predicts for one session over the stepped frames.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StepOutput {
    /// `frames * 132` values: per frame 22 joints x 6D local rotation, root first.
    pub pose6d: Vec<f32>,
    /// `frames * 16` body shape coefficients.
    pub betas: Vec<f32>,
}

/// Everything that can go wrong loading or stepping a model.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: not valid manifest JSON: {source}")]
    ManifestSyntax {
        path: PathBuf,
        source: serde_json::Error,
    },
    /// A manifest field breaks the contract, or disagrees with the directory or the ONNX graph.
    #[error("{path}: {field} {problem}")]
    Manifest {
        path: PathBuf,
        field: String,
        problem: String,
    },
    #[error("{path}: tract could not load the graph: {message}")]
    Onnx { path: PathBuf, message: String },
    #[error("optimising the plan for batch {batch}, {frames} frame(s): {message}")]
    Plan {
        batch: usize,
        frames: usize,
        message: String,
    },
    #[error("running the network (batch {batch}, {frames} frame(s)): {message}")]
    Run {
        batch: usize,
        frames: usize,
        message: String,
    },
    /// The runtime asked for needs hardware or OS support this machine lacks.
    #[error("the {runtime} runtime cannot run here: {reason}")]
    Unsupported {
        runtime: &'static str,
        reason: String,
    },
    /// The runtime is behind a cargo feature this binary was built without.
    #[error(
        "the {runtime} runtime is not in this build: rebuild with `--features {feature}`, or give \
         the model directory a weights.npz for the native runtime (tools/model/add_weights.py)"
    )]
    NotBuilt {
        runtime: Runtime,
        feature: &'static str,
    },
    /// A runtime and a precision that disagree, or a precision this directory cannot run.
    #[error("{0}")]
    PrecisionChoice(String),
    #[error("a step must advance at least one frame")]
    NoFrames,
    /// A caller-side mistake in one request; nothing was run and no state changed.
    #[error("step request {index}: {problem}")]
    Request { index: usize, problem: String },
    /// The network produced NaN or infinity; no state was changed.
    #[error(
        "network output `{output}` for step request {index} is not finite; no state was updated"
    )]
    NonFiniteOutput { output: &'static str, index: usize },
}

impl ModelError {
    /// The manifest field a `Manifest` error names (for callers and tests that branch on it).
    pub fn manifest_field(&self) -> Option<&str> {
        match self {
            ModelError::Manifest { field, .. } => Some(field),
            _ => None,
        }
    }
}

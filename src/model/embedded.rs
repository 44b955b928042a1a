//! The default open model (models/default) compiled into the binary, so `hmdposer serve` and
//! `replay` work from any directory with nothing to download. Loaded from memory, no temp files.

use std::borrow::Cow;
use std::path::Path;

use crate::body::{BodyModel, BodyModelError};

use super::{Model, ModelDir, ModelError, ModelParts, Runtime};

/// What errors and `/info` call the embedded model in place of a directory path.
pub const DEFAULT_MODEL_LABEL: &str = "<embedded default>";

const MANIFEST: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/models/default/manifest.json"
));
const ONNX: &[u8] = include_bytes!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/models/default/model.onnx"
));
const BODY: &[u8] = include_bytes!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/models/default/body.npz"
));
const WEIGHTS: &[u8] = include_bytes!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/models/default/weights.npz"
));

/// The embedded model's files, checked as `ModelDir::open` checks a directory (manifest
/// contract, ONNX checksum); its manifest describes it (provenance, `onnx_sha256`).
pub fn default_model_dir() -> Result<ModelDir, ModelError> {
    ModelDir::from_parts(ModelParts {
        label: DEFAULT_MODEL_LABEL.to_string(),
        manifest_json: Cow::Borrowed(MANIFEST),
        onnx: Cow::Borrowed(ONNX),
        body: Some(Cow::Borrowed(BODY)),
        weights: Some(Cow::Borrowed(WEIGHTS)),
    })
}

/// The embedded model on its preferred runtime (native: it ships weights.npz), as
/// `Model::load("models/default")` loads the directory.
pub fn default_model() -> Result<Model, ModelError> {
    Model::from_dir(default_model_dir()?)
}

/// The model directory `dir`, or the embedded model when `None`, on `runtime` (`None`: the
/// directory's preferred one): how `serve`, `replay` and `eval` load their model.
pub fn open_model(dir: Option<&Path>, runtime: Option<Runtime>) -> Result<Model, ModelError> {
    let dir = match dir {
        Some(dir) => ModelDir::open(dir)?,
        None => default_model_dir()?,
    };
    let runtime = runtime.unwrap_or_else(|| Runtime::preferred(&dir));
    Model::from_dir_with(dir, runtime)
}

/// The open body shipped with the embedded model (`models/default/body.npz`).
pub fn default_body() -> Result<BodyModel, BodyModelError> {
    BodyModel::from_npz_bytes(BODY, &format!("{DEFAULT_MODEL_LABEL}/body.npz"))
}

//! The default open model (models/default) compiled into the binary, so `hmdposer serve` and
//! `replay` work from any directory with nothing to download. Loaded from memory, no temp files.

use std::borrow::Cow;
use std::path::Path;

use crate::body::{BodyModel, BodyModelError};

use super::{Model, ModelDir, ModelError, ModelParts, PrecisionChoice, Runtime};

/// What errors and `/v1/model` call the embedded model in place of a directory path.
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
/// directory's preferred one) in `precision` (`None`: the runtime's own; `Runtime::resolve`):
/// how `serve`, `replay` and `eval` load their model.
pub fn open_model(
    dir: Option<&Path>,
    runtime: Option<Runtime>,
    precision: Option<PrecisionChoice>,
) -> Result<Model, ModelError> {
    let dir = match dir {
        Some(dir) => ModelDir::open(dir)?,
        None => default_model_dir()?,
    };
    let runtime = Runtime::resolve(&dir, runtime, precision)?;
    Model::from_dir_with(dir, runtime)
}

/// A model with the body model its joints are computed on.
#[derive(Debug)]
pub struct ModelAndBody {
    pub model: Model,
    pub body: BodyModel,
    /// The body file's path, or the embedded body's label.
    pub body_label: String,
}

/// Why a model or its body could not be opened; each names what was being opened.
#[derive(Debug, thiserror::Error)]
pub enum OpenError {
    #[error("loading the model {label}: {source}")]
    Model { label: String, source: ModelError },
    #[error("loading the body model {label}: {source}")]
    Body {
        label: String,
        source: BodyModelError,
    },
    #[error(
        "the model {0} ships no body model: pass --body-model (HMDPOSER_BODY_MODEL), an SMPL-H \
         model.npz or an open body .npz"
    )]
    NoBodyModel(String),
}

/// `open_model`, then the body: the file given, or the one the model ships.
pub fn open_model_and_body(
    dir: Option<&Path>,
    (runtime, precision): (Option<Runtime>, Option<PrecisionChoice>),
    body: Option<&Path>,
) -> Result<ModelAndBody, OpenError> {
    let model = open_model(dir, runtime, precision).map_err(|source| OpenError::Model {
        label: dir.map_or(DEFAULT_MODEL_LABEL.to_owned(), |d| d.display().to_string()),
        source,
    })?;
    let (body, body_label) = match body {
        Some(path) => {
            let label = path.display().to_string();
            match BodyModel::load(path) {
                Ok(body) => (body, label),
                Err(source) => return Err(OpenError::Body { label, source }),
            }
        }
        None => {
            let label = model
                .dir()
                .body_model_path()
                .map_or_else(|| model.dir().label(), |p| p.display().to_string());
            match model.dir().shipped_body() {
                Ok(Some(body)) => (body, label),
                Ok(None) => return Err(OpenError::NoBodyModel(model.dir().label())),
                Err(source) => return Err(OpenError::Body { label, source }),
            }
        }
    };
    Ok(ModelAndBody {
        model,
        body,
        body_label,
    })
}

/// The open body shipped with the embedded model (`models/default/body.npz`).
pub fn default_body() -> Result<BodyModel, BodyModelError> {
    BodyModel::from_npz_bytes(BODY, &format!("{DEFAULT_MODEL_LABEL}/body.npz"))
}

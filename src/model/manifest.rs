//! `manifest.json` of a model directory ("hmdposer-model/1"): parsed, then checked against the
//! contract and the files beside it, so the runtime never has to guess a size or a layout.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::fmt;
use std::fs;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::body::{BodyModel, BodyModelError};
use crate::features::Scenario;
use crate::names::Named;

use super::{ModelError, FEATURE_LEN, FRAME_RATE_HZ, NUM_BETAS, NUM_LSTM, POSE6D_LEN};

pub const FORMAT: &str = "hmdposer-model/1";
pub const FEATURE_LAYOUT: &str = "hmdposer-135/1";
pub const ARCHITECTURE: &str = "HMD_imu_HME_Universe";
const STATE_LAYOUT: &str = "batch-first, k = block*8 + part";
const MANIFEST_FILE: &str = "manifest.json";
const ONNX_FILE: &str = "model.onnx";
/// The only layout of `weights.npz` the native runtime reads (docs/model-contract.md).
pub const WEIGHTS_LAYOUT: &str = "hmdposer-weights/1";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub format: String,
    pub architecture: String,
    pub config: NetworkConfig,
    pub feature_layout: String,
    pub frame_rate_hz: f64,
    pub scenarios: Vec<String>,
    pub inputs: Vec<TensorSpec>,
    pub outputs: Vec<TensorSpec>,
    pub state: StateSpec,
    pub body_model: BodyModelSpec,
    pub provenance: Provenance,
    /// Plain weights for the native runtime; older directories have none (tract only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weights: Option<WeightsSpec>,
    /// The graph for tract; absent in a directory made for the native runtimes only (by
    /// `hmdposer import-official`), which must then carry `weights`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub onnx_sha256: Option<String>,
}

impl Manifest {
    /// The manifest of a directory holding only `weights.npz` (and no body model file).
    pub fn for_weights(
        config: NetworkConfig,
        provenance: Provenance,
        body_model: BodyModelSpec,
        weights: WeightsSpec,
    ) -> Manifest {
        let h = config.hidden_size;
        Manifest {
            format: FORMAT.to_owned(),
            architecture: ARCHITECTURE.to_owned(),
            feature_layout: FEATURE_LAYOUT.to_owned(),
            frame_rate_hz: f64::from(FRAME_RATE_HZ),
            scenarios: Scenario::ALL.iter().map(|s| s.name().to_owned()).collect(),
            inputs: expected_inputs(h).to_vec(),
            outputs: expected_outputs(h).to_vec(),
            state: StateSpec {
                num_lstm: NUM_LSTM,
                hidden_size: h,
                layout: STATE_LAYOUT.to_owned(),
            },
            config,
            body_model,
            provenance,
            weights: Some(weights),
            onnx_sha256: None,
        }
    }

    /// What identifies the numbers served (snapshots, recordings): model.onnx's sha256, or
    /// weights.npz's in a directory without ONNX.
    pub fn model_sha256(&self) -> &str {
        match (&self.onnx_sha256, &self.weights) {
            (Some(onnx), _) => onnx,
            (None, Some(weights)) => &weights.sha256,
            // check_contract refuses a manifest with neither.
            (None, None) => "",
        }
    }
}

impl WeightsSpec {
    pub fn new(file: &str, sha256: String) -> WeightsSpec {
        WeightsSpec {
            file: file.to_owned(),
            sha256,
            layout: WEIGHTS_LAYOUT.to_owned(),
        }
    }
}

/// `weights.npz`: the folded state_dict the ONNX graph was exported from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WeightsSpec {
    pub file: String,
    pub sha256: String,
    pub layout: String,
}

/// Hyper-parameters of the exported network (informational except `hidden_size`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NetworkConfig {
    pub hidden_size: usize,
    pub num_layers: usize,
    pub nhead: usize,
    pub block_num: usize,
    pub dim_feedforward: usize,
    pub head_hidden: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TensorSpec {
    pub name: String,
    pub shape: Vec<Dim>,
}

/// A tensor dimension: fixed, or one of the symbolic `batch` / `time` axes.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Dim {
    Fixed(usize),
    Symbol(String),
}

impl fmt::Display for Dim {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Dim::Fixed(n) => write!(f, "{n}"),
            Dim::Symbol(s) => write!(f, "\"{s}\""),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StateSpec {
    pub num_lstm: usize,
    pub hidden_size: usize,
    pub layout: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BodyModelSpec {
    pub kind: BodyModelKind,
    /// A body model file shipped in the directory; absent when the server supplies its own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
}

crate::named_enum! {
    /// Which body model the network's betas are for.
    pub enum BodyModelKind: "body model kind" {
        SmplhNeutral = "smplh-neutral",
        OpenBody = "open-body",
    }
}

/// Where the weights came from; everything beyond `source` is kept verbatim for `/v1/model`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    pub source: ProvenanceSource,
    #[serde(flatten)]
    pub details: BTreeMap<String, serde_json::Value>,
}

crate::named_enum! {
    /// Who made the weights.
    pub enum ProvenanceSource: "provenance source" {
        OfficialCheckpoint = "official-checkpoint",
        RandomInit = "random-init",
        TrainedByHmdposer = "trained-by-hmdposer",
    }
}

/// A model directory whose manifest has been checked against the contract and whose
/// `model.onnx` matches the recorded checksum. The graph itself is checked by `Model::load`.
/// The "directory" is either on disk or a set of in-memory parts (the embedded default model).
#[derive(Debug, Clone)]
pub struct ModelDir {
    source: Source,
    manifest: Manifest,
}

/// The files of a model directory held in memory, as `include_bytes!` provides them.
#[derive(Debug, Clone)]
pub struct ModelParts {
    /// Stands in for the directory path in error messages, e.g. `<embedded default>`.
    pub label: String,
    pub manifest_json: Cow<'static, str>,
    pub onnx: Cow<'static, [u8]>,
    /// The body model file the manifest's `body_model.file` names, if it names one.
    pub body: Option<Cow<'static, [u8]>>,
    /// The weights file the manifest's `weights.file` names, if it names one.
    pub weights: Option<Cow<'static, [u8]>>,
}

#[derive(Debug, Clone)]
enum Source {
    Directory(PathBuf),
    Memory(ModelParts),
}

impl ModelDir {
    pub fn open(root: impl AsRef<Path>) -> Result<Self, ModelError> {
        let root = root.as_ref().to_path_buf();
        let manifest_path = root.join(MANIFEST_FILE);
        let text = fs::read_to_string(&manifest_path).map_err(|source| ModelError::Io {
            path: manifest_path.clone(),
            source,
        })?;
        Self::checked(Source::Directory(root), &text)
    }

    /// A model directory from in-memory files, checked exactly as `open` checks a directory.
    pub fn from_parts(parts: ModelParts) -> Result<Self, ModelError> {
        let text = parts.manifest_json.clone();
        Self::checked(Source::Memory(parts), &text)
    }

    fn checked(source: Source, manifest_text: &str) -> Result<Self, ModelError> {
        let manifest_path = source.file_path(MANIFEST_FILE);
        let manifest: Manifest =
            serde_json::from_str(manifest_text).map_err(|source| ModelError::ManifestSyntax {
                path: manifest_path,
                source,
            })?;
        let dir = Self { source, manifest };
        dir.check_contract()?;
        dir.check_files()?;
        Ok(dir)
    }

    /// The directory on disk; `None` for an in-memory model.
    pub fn root(&self) -> Option<&Path> {
        match &self.source {
            Source::Directory(root) => Some(root),
            Source::Memory(_) => None,
        }
    }

    /// The directory path, or the in-memory label: what error messages call this model.
    pub fn label(&self) -> String {
        match &self.source {
            Source::Directory(root) => root.display().to_string(),
            Source::Memory(parts) => parts.label.clone(),
        }
    }

    pub fn manifest(&self) -> &Manifest {
        &self.manifest
    }

    /// Where the manifest is, or `<label>/manifest.json` for an in-memory model.
    pub fn manifest_path(&self) -> PathBuf {
        self.source.file_path(MANIFEST_FILE)
    }

    /// Where the graph is, or `<label>/model.onnx` for an in-memory model.
    pub fn onnx_path(&self) -> PathBuf {
        self.source.file_path(ONNX_FILE)
    }

    /// Whether the directory carries `model.onnx` (what tract needs).
    pub fn has_onnx(&self) -> bool {
        self.manifest.onnx_sha256.is_some()
    }

    /// The ONNX file's bytes: read from disk, or borrowed from memory; an error naming the
    /// remedy when the manifest lists none.
    pub fn onnx_bytes(&self) -> Result<Cow<'_, [u8]>, ModelError> {
        if !self.has_onnx() {
            return Err(self.invalid(
                "onnx_sha256",
                "is absent: the directory has no model.onnx, which the tract runtime needs \
                 (run it on the native runtime, or export the graph with \
                 tools/model/import_official.py)",
            ));
        }
        match &self.source {
            Source::Directory(_) => {
                let path = self.onnx_path();
                fs::read(&path)
                    .map(Cow::Owned)
                    .map_err(|source| ModelError::Io { path, source })
            }
            Source::Memory(parts) => Ok(Cow::Borrowed(&parts.onnx)),
        }
    }

    /// Whether the directory carries `weights.npz` (what the native runtime needs).
    pub fn has_weights(&self) -> bool {
        self.manifest.weights.is_some()
    }

    /// Where the weights file is (or would be), `<label>/<file>` for an in-memory model.
    pub fn weights_path(&self) -> PathBuf {
        let file = self
            .manifest
            .weights
            .as_ref()
            .map_or("weights.npz", |w| &w.file);
        self.source.file_path(file)
    }

    /// The weights file's bytes; an error naming the remedy when the manifest lists none.
    pub fn weights_bytes(&self) -> Result<Cow<'_, [u8]>, ModelError> {
        if self.manifest.weights.is_none() {
            return Err(self.invalid(
                "weights",
                "is absent: the directory has no weights.npz for the native runtime (export it \
                 again with tools/model, add one with tools/model/add_weights.py, or use the \
                 tract runtime)",
            ));
        }
        match &self.source {
            Source::Directory(_) => {
                let path = self.weights_path();
                fs::read(&path)
                    .map(Cow::Owned)
                    .map_err(|source| ModelError::Io { path, source })
            }
            Source::Memory(parts) => match &parts.weights {
                Some(bytes) => Ok(Cow::Borrowed(bytes)),
                None => Err(self.invalid("weights.file", "is not among the in-memory parts")),
            },
        }
    }

    /// The body model file shipped with the model, if the manifest names one (in-memory
    /// models report `<label>/<file>`).
    pub fn body_model_path(&self) -> Option<PathBuf> {
        self.manifest
            .body_model
            .file
            .as_ref()
            .map(|f| self.source.file_path(f))
    }

    /// Loads the body model shipped with the model; `Ok(None)` when the manifest names none.
    pub fn shipped_body(&self) -> Result<Option<BodyModel>, BodyModelError> {
        let Some(path) = self.body_model_path() else {
            return Ok(None);
        };
        match &self.source {
            Source::Directory(_) => BodyModel::load(path).map(Some),
            Source::Memory(parts) => match &parts.body {
                Some(bytes) => {
                    BodyModel::from_npz_bytes(bytes, &path.display().to_string()).map(Some)
                }
                // check_files refuses a manifest naming a body that is not among the parts.
                None => Ok(None),
            },
        }
    }

    pub(crate) fn invalid(
        &self,
        field: impl Into<String>,
        problem: impl Into<String>,
    ) -> ModelError {
        ModelError::Manifest {
            path: self.manifest_path(),
            field: field.into(),
            problem: problem.into(),
        }
    }

    fn check_contract(&self) -> Result<(), ModelError> {
        let m = &self.manifest;
        if m.format != FORMAT {
            return Err(self.invalid(
                "format",
                format!("is \"{}\", expected \"{FORMAT}\"", m.format),
            ));
        }
        if m.feature_layout != FEATURE_LAYOUT {
            return Err(self.invalid(
                "feature_layout",
                format!(
                    "is \"{}\", the only known layout is \"{FEATURE_LAYOUT}\"",
                    m.feature_layout
                ),
            ));
        }
        if m.frame_rate_hz != f64::from(FRAME_RATE_HZ) {
            return Err(self.invalid(
                "frame_rate_hz",
                format!(
                    "is {}, the network only runs at {FRAME_RATE_HZ} Hz",
                    m.frame_rate_hz
                ),
            ));
        }
        if m.scenarios.is_empty() {
            return Err(self.invalid("scenarios", "is empty"));
        }
        for (i, s) in m.scenarios.iter().enumerate() {
            if let Err(unknown) = Scenario::parse_name(s) {
                return Err(self.invalid(format!("scenarios[{i}]"), unknown.to_string()));
            }
        }
        let h = m.config.hidden_size;
        if h == 0 {
            return Err(self.invalid("config.hidden_size", "is 0"));
        }
        if m.state.hidden_size != h {
            return Err(self.invalid(
                "state.hidden_size",
                format!("is {} but config.hidden_size is {h}", m.state.hidden_size),
            ));
        }
        if m.state.num_lstm != NUM_LSTM {
            return Err(self.invalid(
                "state.num_lstm",
                format!(
                    "is {}, the network carries {NUM_LSTM} LSTM states",
                    m.state.num_lstm
                ),
            ));
        }
        self.check_specs("inputs", &m.inputs, &expected_inputs(h))?;
        self.check_specs("outputs", &m.outputs, &expected_outputs(h))?;
        match &m.onnx_sha256 {
            Some(sha) if !is_sha256_hex(sha) => {
                return Err(self.invalid("onnx_sha256", "is not 64 hexadecimal digits"));
            }
            None if m.weights.is_none() => {
                return Err(self.invalid(
                    "onnx_sha256",
                    "is absent and so is weights: the directory has nothing to run",
                ));
            }
            _ => {}
        }
        if let Some(weights) = &m.weights {
            if weights.layout != WEIGHTS_LAYOUT {
                return Err(self.invalid(
                    "weights.layout",
                    format!(
                        "is \"{}\", the only known layout is \"{WEIGHTS_LAYOUT}\"",
                        weights.layout
                    ),
                ));
            }
            if !is_plain_file_name(&weights.file) {
                return Err(self.invalid(
                    "weights.file",
                    format!(
                        "is \"{}\", expected a file name inside the model directory",
                        weights.file
                    ),
                ));
            }
            if !is_sha256_hex(&weights.sha256) {
                return Err(self.invalid("weights.sha256", "is not 64 hexadecimal digits"));
            }
        }
        Ok(())
    }

    fn check_specs(
        &self,
        list: &str,
        actual: &[TensorSpec],
        expected: &[TensorSpec],
    ) -> Result<(), ModelError> {
        if actual.len() != expected.len() {
            return Err(self.invalid(
                list,
                format!(
                    "has {} entries, expected {} ({})",
                    actual.len(),
                    expected.len(),
                    names(expected)
                ),
            ));
        }
        for (i, (a, e)) in actual.iter().zip(expected).enumerate() {
            if a.name != e.name {
                return Err(self.invalid(
                    format!("{list}[{i}].name"),
                    format!("is \"{}\", expected \"{}\"", a.name, e.name),
                ));
            }
            if a.shape.len() != e.shape.len() {
                return Err(self.invalid(
                    format!("{list}[{i}].shape"),
                    format!(
                        "has rank {}, expected {}",
                        a.shape.len(),
                        shape_text(&e.shape)
                    ),
                ));
            }
            for (d, (ad, ed)) in a.shape.iter().zip(&e.shape).enumerate() {
                if ad != ed {
                    return Err(self.invalid(
                        format!("{list}[{i}].shape[{d}]"),
                        format!("is {ad}, expected {ed}"),
                    ));
                }
            }
        }
        Ok(())
    }

    fn check_files(&self) -> Result<(), ModelError> {
        if let Some(expected) = &self.manifest.onnx_sha256 {
            let bytes = self.onnx_bytes()?;
            let actual = hex::encode(Sha256::digest(&bytes));
            if !actual.eq_ignore_ascii_case(expected) {
                return Err(self.invalid(
                    "onnx_sha256",
                    format!(
                        "is {expected} but {} hashes to {actual}",
                        self.onnx_path().display()
                    ),
                ));
            }
        }
        if let Some(weights) = &self.manifest.weights {
            let bytes = self.weights_bytes()?;
            let actual = hex::encode(Sha256::digest(&bytes));
            if !actual.eq_ignore_ascii_case(&weights.sha256) {
                return Err(self.invalid(
                    "weights.sha256",
                    format!(
                        "is {} but {} hashes to {actual}",
                        weights.sha256,
                        self.weights_path().display()
                    ),
                ));
            }
        }
        if let Some(file) = &self.manifest.body_model.file {
            if !is_plain_file_name(file) {
                return Err(self.invalid(
                    "body_model.file",
                    format!("is \"{file}\", expected a file name inside the model directory"),
                ));
            }
            let present = match &self.source {
                Source::Directory(root) => root.join(file).is_file(),
                Source::Memory(parts) => parts.body.is_some(),
            };
            if !present {
                return Err(self.invalid(
                    "body_model.file",
                    format!("names \"{file}\", which is not in the directory"),
                ));
            }
        } else if self.manifest.body_model.kind == BodyModelKind::OpenBody {
            return Err(self.invalid("body_model.file", "is required for kind \"open-body\""));
        }
        Ok(())
    }
}

impl Source {
    /// A file of the model, as a path for reading or (in memory) for messages.
    fn file_path(&self, file: &str) -> PathBuf {
        match self {
            Source::Directory(root) => root.join(file),
            Source::Memory(parts) => PathBuf::from(format!("{}/{file}", parts.label)),
        }
    }
}

fn spec(name: &str, shape: [Dim; 3]) -> TensorSpec {
    TensorSpec {
        name: name.to_string(),
        shape: shape.to_vec(),
    }
}

fn sym(s: &str) -> Dim {
    Dim::Symbol(s.to_string())
}

/// The contract's graph inputs for hidden size `h`, in order.
pub(crate) fn expected_inputs(h: usize) -> [TensorSpec; 3] {
    let state = [sym("batch"), Dim::Fixed(NUM_LSTM), Dim::Fixed(h)];
    [
        spec(
            "features",
            [sym("batch"), sym("time"), Dim::Fixed(FEATURE_LEN)],
        ),
        spec("h0", state.clone()),
        spec("c0", state),
    ]
}

/// The contract's graph outputs for hidden size `h`, in order.
pub(crate) fn expected_outputs(h: usize) -> [TensorSpec; 4] {
    let state = [sym("batch"), Dim::Fixed(NUM_LSTM), Dim::Fixed(h)];
    [
        spec(
            "pose6d",
            [sym("batch"), sym("time"), Dim::Fixed(POSE6D_LEN)],
        ),
        spec("betas", [sym("batch"), sym("time"), Dim::Fixed(NUM_BETAS)]),
        spec("hn", state.clone()),
        spec("cn", state),
    ]
}

pub(crate) fn shape_text(shape: &[Dim]) -> String {
    let dims: Vec<String> = shape.iter().map(Dim::to_string).collect();
    format!("[{}]", dims.join(", "))
}

fn names(specs: &[TensorSpec]) -> String {
    specs
        .iter()
        .map(|s| s.name.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}

fn is_plain_file_name(file: &str) -> bool {
    Path::new(file).file_name().is_some_and(|n| n == file)
}

fn is_sha256_hex(s: &str) -> bool {
    s.len() == 64 && s.bytes().all(|b| b.is_ascii_hexdigit())
}

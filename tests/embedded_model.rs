//! The default model compiled into the binary against the same files read from models/default:
//! same manifest, same network outputs, same body; corrupted in-memory parts are refused with
//! errors that name the embedded label.

use std::borrow::Cow;
use std::path::{Path, PathBuf};

use hmdposer::body::BodyModel;
use hmdposer::model::{
    default_body, default_model, default_model_dir, LstmState, Model, ModelDir, ModelError,
    ModelParts, StepRequest, DEFAULT_MODEL_LABEL, FEATURE_LEN,
};
use hmdposer::npy::Npz;

fn default_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("models/default")
}

/// 12 frames of the feature fixture (scenario HMD+3IMUs), frame-major.
fn features() -> Vec<f32> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/features/features.npz");
    let rows = Npz::open(path).unwrap().read::<f32>("hmd_3imu").unwrap();
    rows.data[..12 * FEATURE_LEN].to_vec()
}

/// Steps `features` one frame at a time from zero state, as the server does.
fn stream(model: &Model, features: &[f32]) -> (Vec<f32>, Vec<f32>, LstmState) {
    let mut worker = model.worker();
    let mut state = LstmState::zeros(model.state_len());
    let (mut pose6d, mut betas) = (Vec::new(), Vec::new());
    for frame in features.chunks_exact(FEATURE_LEN) {
        let out = worker
            .step(
                1,
                &mut [StepRequest {
                    features: frame,
                    state: &mut state,
                }],
            )
            .unwrap();
        pose6d.extend(&out[0].pose6d);
        betas.extend(&out[0].betas);
    }
    (pose6d, betas, state)
}

#[test]
fn embedded_model_equals_the_directory() {
    let embedded = default_model().expect("embedded model loads");
    let on_disk = Model::load(default_dir()).expect("models/default loads");
    assert_eq!(embedded.manifest(), on_disk.manifest());
    assert_eq!(embedded.dir().label(), DEFAULT_MODEL_LABEL);
    assert!(embedded.dir().root().is_none());
    let features = features();
    // Same bytes, same graph, same plan: the outputs are bitwise equal.
    assert_eq!(stream(&embedded, &features), stream(&on_disk, &features));
}

#[test]
fn embedded_body_equals_the_file() {
    let file = BodyModel::load(default_dir().join("body.npz")).unwrap();
    assert_eq!(default_body().unwrap(), file);
    let shipped = default_model_dir().unwrap().shipped_body().unwrap();
    assert_eq!(shipped, Some(file));
}

fn parts() -> ModelParts {
    let dir = default_dir();
    ModelParts {
        label: "<corrupt test>".to_string(),
        manifest_json: Cow::Owned(std::fs::read_to_string(dir.join("manifest.json")).unwrap()),
        onnx: Cow::Owned(std::fs::read(dir.join("model.onnx")).unwrap()),
        body: Some(Cow::Owned(std::fs::read(dir.join("body.npz")).unwrap())),
        weights: std::fs::read(dir.join("weights.npz")).ok().map(Cow::Owned),
    }
}

#[test]
fn in_memory_parts_load_like_the_directory() {
    let from_parts = ModelDir::from_parts(parts()).unwrap();
    assert_eq!(
        from_parts.manifest(),
        ModelDir::open(default_dir()).unwrap().manifest()
    );
    assert_eq!(
        from_parts.onnx_path(),
        PathBuf::from("<corrupt test>/model.onnx")
    );
}

#[test]
fn a_flipped_onnx_byte_fails_the_checksum() {
    let mut parts = parts();
    let mut onnx = parts.onnx.into_owned();
    onnx[1000] ^= 0x40;
    parts.onnx = Cow::Owned(onnx);
    let err = ModelDir::from_parts(parts).unwrap_err();
    assert_eq!(err.manifest_field(), Some("onnx_sha256"));
    let message = err.to_string();
    assert!(
        message.starts_with("<corrupt test>/manifest.json: onnx_sha256 is ")
            && message.contains("<corrupt test>/model.onnx hashes to"),
        "{message}"
    );
}

#[cfg(feature = "tract")]
#[test]
fn truncated_onnx_with_a_matching_checksum_fails_in_tract() {
    use sha2::{Digest, Sha256};
    let mut parts = parts();
    let onnx = parts.onnx[..parts.onnx.len() / 2].to_vec();
    let manifest: serde_json::Value = serde_json::from_str(&parts.manifest_json).unwrap();
    let old_sha = manifest["onnx_sha256"].as_str().unwrap().to_string();
    let new_sha = hex::encode(Sha256::digest(&onnx));
    parts.manifest_json = Cow::Owned(parts.manifest_json.replace(&old_sha, &new_sha));
    parts.onnx = Cow::Owned(onnx);
    let err = Model::from_dir_with(
        ModelDir::from_parts(parts).unwrap(),
        hmdposer::model::Runtime::Tract,
    )
    .unwrap_err();
    assert!(
        matches!(&err, ModelError::Onnx { path, .. } if path == Path::new("<corrupt test>/model.onnx")),
        "{err}"
    );
}

#[test]
fn missing_or_garbled_parts_are_named() {
    let mut no_body = parts();
    no_body.body = None;
    let err = ModelDir::from_parts(no_body).unwrap_err();
    assert_eq!(err.manifest_field(), Some("body_model.file"));

    let mut garbled = parts();
    garbled.manifest_json = Cow::Borrowed("{\"format\": ");
    let err = ModelDir::from_parts(garbled).unwrap_err();
    assert!(
        matches!(&err, ModelError::ManifestSyntax { path, .. } if path == Path::new("<corrupt test>/manifest.json")),
        "{err}"
    );

    let mut body = parts();
    body.body = Some(Cow::Borrowed(&b"PK\x03\x04 not really a zip"[..]));
    let dir = ModelDir::from_parts(body).unwrap();
    let err = dir.shipped_body().unwrap_err();
    assert!(
        err.to_string().starts_with("<corrupt test>/body.npz: "),
        "{err}"
    );
}

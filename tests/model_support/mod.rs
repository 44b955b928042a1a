//! Shared by the model tests: the tiny golden fixture directory, a throw-away copy of it to
//! tamper with, and the max-abs-difference the tolerances are stated in.

use std::fs;
use std::path::{Path, PathBuf};

use hmdposer::model::{LstmState, Model, StepRequest, FEATURE_LEN, NUM_BETAS, POSE6D_LEN};

pub fn fixture_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/model-tiny")
}

pub fn max_abs_diff(a: &[f32], b: &[f32]) -> f32 {
    assert_eq!(a.len(), b.len(), "length mismatch");
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f32::max)
}

/// Runs every sequence (frame-major features, the same length each) together in chunks of
/// `chunks` frames from zero state, carrying state; per sequence the concatenated pose6d, the
/// concatenated betas and the final state.
pub fn run_chunked(
    model: &Model,
    features: &[Vec<f32>],
    chunks: &[usize],
) -> Vec<(Vec<f32>, Vec<f32>, LstmState)> {
    assert_eq!(
        chunks.iter().sum::<usize>() * FEATURE_LEN,
        features[0].len(),
        "chunks must cover every frame"
    );
    let mut worker = model.worker();
    let mut states = vec![LstmState::zeros(model.state_len()); features.len()];
    let mut pose = vec![Vec::new(); features.len()];
    let mut betas = vec![Vec::new(); features.len()];
    let mut start = 0;
    for &t in chunks {
        let range = start * FEATURE_LEN..(start + t) * FEATURE_LEN;
        let mut batch: Vec<StepRequest> = states
            .iter_mut()
            .zip(features)
            .map(|(state, f)| StepRequest {
                features: &f[range.clone()],
                state,
            })
            .collect();
        let outputs = worker.step(t, &mut batch).expect("step");
        for (s, out) in outputs.into_iter().enumerate() {
            assert_eq!(out.pose6d.len(), t * POSE6D_LEN);
            assert_eq!(out.betas.len(), t * NUM_BETAS);
            pose[s].extend(out.pose6d);
            betas[s].extend(out.betas);
        }
        start += t;
    }
    pose.into_iter()
        .zip(betas)
        .zip(states)
        .map(|((p, b), s)| (p, b, s))
        .collect()
}

/// A copy of the fixture's files in a fresh temporary directory, removed when dropped.
pub struct Scratch(pub PathBuf);

impl Scratch {
    /// `name` keeps concurrent tests (and test binaries) in separate directories.
    pub fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!(
            "hmdposer-fixture-{}-{}-{name}",
            env!("CARGO_CRATE_NAME"),
            std::process::id()
        ));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        for file in ["model.onnx", "manifest.json", "weights.npz"] {
            fs::copy(fixture_dir().join(file), dir.join(file)).unwrap();
        }
        Self(dir)
    }

    pub fn edit_manifest(&self, edit: impl FnOnce(&mut serde_json::Value)) {
        let path = self.0.join("manifest.json");
        let mut json: serde_json::Value =
            serde_json::from_str(&fs::read_to_string(&path).unwrap()).unwrap();
        edit(&mut json);
        fs::write(&path, serde_json::to_string_pretty(&json).unwrap()).unwrap();
    }

    /// The sha256 (hex) of one of the copy's files, as the manifest records it.
    pub fn sha256(&self, file: &str) -> String {
        use sha2::Digest;
        hex::encode(sha2::Sha256::digest(fs::read(self.0.join(file)).unwrap()))
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

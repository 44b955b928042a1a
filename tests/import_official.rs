//! `hmdposer import-official` on official-format checkpoints (tests/fixtures/official-checkpoint,
//! from tools/model/make_official_fixture.py): the same weights as the Python importer, the
//! PyTorch forward reproduced by the native runtime, and files it must refuse.

use std::fs;
use std::path::{Path, PathBuf};

use crate::model_support::max_abs_diff;

use hmdposer::checkpoint::{self, torch_file, CheckpointError, Tensor};
use hmdposer::model::{LstmState, Model, ModelDir, NetworkConfig, StepRequest, FEATURE_LEN};
use hmdposer::npy::{NdArray, Npz};

/// Folded LSTM weights may differ from PyTorch's in the last bits: PyTorch sums each row's
/// squares in float32 lanes (their order depends on the CPU's vector width), the importer in
/// f64 (the correctly rounded norm), so g / ||v|| can differ by an ulp or two and the product
/// by a few (measured here: at most 4 ulp, relative 3e-7). Every other tensor is copied and
/// must be bit-identical.
const FOLD_RELATIVE: f32 = 1e-6;
/// The native runtime against PyTorch's forward of the unfolded checkpoint (float32,
/// different summation orders), as tests/model_fixture.rs allows against its golden.
const FORWARD_TOLERANCE: f32 = 1e-4;

type StateDict = Vec<(String, Tensor)>;

fn fixture(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/official-checkpoint")
        .join(file)
}

/// A fresh (not yet existing) directory, removed when dropped.
struct OutDir(PathBuf);

impl OutDir {
    fn new(name: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("hmdposer-import-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        Self(dir)
    }
}

impl Drop for OutDir {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

fn import(name: &str) -> (OutDir, checkpoint::Imported) {
    let out = OutDir::new(name);
    let imported = checkpoint::import_official(&fixture("checkpoint.pt"), &out.0, 4).unwrap();
    (out, imported)
}

fn ulps(a: f32, b: f32) -> u32 {
    let key = |x: f32| {
        let bits = x.to_bits() as i32;
        if bits < 0 {
            i32::MIN - bits
        } else {
            bits
        }
    };
    key(a).abs_diff(key(b))
}

#[test]
fn weights_equal_the_python_importers() {
    let (out, imported) = import("python");
    let want_config: NetworkConfig =
        serde_json::from_str(&fs::read_to_string(fixture("python-config.json")).unwrap()).unwrap();
    assert_eq!(imported.dir.manifest().config, want_config);

    let mut ours = Npz::open(out.0.join("weights.npz")).unwrap();
    let mut theirs = Npz::open(fixture("python-weights.npz")).unwrap();
    let mut names = ours.names();
    let mut want_names = theirs.names();
    names.sort();
    want_names.sort();
    assert_eq!(names, want_names);
    assert_eq!(imported.tensors, names.len());
    let (mut folded, mut worst, mut exact, mut worst_relative) = (0, 0, 0usize, 0f32);
    for name in &names {
        let a: NdArray<f32> = ours.read(name).unwrap();
        let b: NdArray<f32> = theirs.read(name).unwrap();
        assert_eq!(a.shape, b.shape, "{name}");
        if name.contains(".time_encoder.") && name.contains(".weight_") {
            folded += 1;
            for (&x, &y) in a.data.iter().zip(&b.data) {
                let d = ulps(x, y);
                worst = worst.max(d);
                worst_relative = worst_relative.max((x - y).abs() / y.abs().max(f32::MIN_POSITIVE));
                exact += usize::from(d == 0);
            }
        } else {
            assert_eq!(
                a.data, b.data,
                "{name} is copied, so it must be bit-identical"
            );
        }
    }
    assert_eq!(folded, 32, "2 blocks x 8 LSTMs x (ih, hh)");
    let total = folded * 80 * 20;
    eprintln!(
        "folded weights: worst {worst} ulp (relative {worst_relative:.1e}), {exact} of {total} \
         bit-identical"
    );
    assert!(
        worst_relative <= FOLD_RELATIVE,
        "folded weights differ by {worst_relative} ({worst} ulp)"
    );
}

#[test]
fn the_imported_directory_reproduces_the_pytorch_forward() {
    let (out, imported) = import("forward");
    let dir = ModelDir::open(&out.0).unwrap();
    assert!(!dir.has_onnx() && dir.has_weights());
    assert_eq!(
        dir.manifest().model_sha256(),
        imported.dir.manifest().weights.as_ref().unwrap().sha256
    );
    let provenance = &dir.manifest().provenance;
    assert_eq!(provenance.source.name(), "official-checkpoint");
    assert_eq!(provenance.details["checkpoint"], "checkpoint.pt");
    assert_eq!(provenance.details["tool"], "hmdposer import-official");

    let model = Model::from_dir(dir).unwrap();
    let mut golden = Npz::open(fixture("golden.npz")).unwrap();
    let features: NdArray<f32> = golden.read("features").unwrap();
    let want_pose: NdArray<f32> = golden.read("pose6d").unwrap();
    let want_betas: NdArray<f32> = golden.read("betas").unwrap();
    let mut state = LstmState::zeros(model.state_len());
    let mut worker = model.worker();
    let (mut pose, mut betas) = (Vec::new(), Vec::new());
    for frame in features.data.chunks(FEATURE_LEN) {
        let mut batch = [StepRequest {
            features: frame,
            state: &mut state,
        }];
        let out = worker.step(1, &mut batch).unwrap().remove(0);
        pose.extend(out.pose6d);
        betas.extend(out.betas);
    }
    let (dp, db) = (
        max_abs_diff(&pose, &want_pose.data),
        max_abs_diff(&betas, &want_betas.data),
    );
    assert!(
        dp <= FORWARD_TOLERANCE && db <= FORWARD_TOLERANCE,
        "pose {dp}, betas {db}"
    );
    eprintln!("native vs PyTorch forward: pose6d {dp:.2e}, betas {db:.2e}");
}

#[cfg(feature = "tract")]
#[test]
fn tract_says_it_needs_the_onnx_graph() {
    let (out, _) = import("tract");
    let err = Model::load_with(&out.0, hmdposer::model::Runtime::Tract)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("model.onnx") && err.contains("native runtime"),
        "{err}"
    );
}

#[test]
fn a_pickle_that_runs_code_is_refused() {
    let out = OutDir::new("malicious");
    let err = checkpoint::import_official(&fixture("malicious.pt"), &out.0, 4).unwrap_err();
    let text = err.to_string();
    assert!(
        matches!(err, CheckpointError::Pickle(_)) && text.contains("posix.system"),
        "{text}"
    );
    assert!(!out.0.exists(), "nothing is written for a refused file");
}

#[test]
fn broken_and_legacy_files_are_refused_by_name() {
    let out = OutDir::new("broken");
    let legacy = checkpoint::import_official(&fixture("legacy.pt"), &out.0, 4).unwrap_err();
    assert!(legacy.to_string().contains("legacy (pre-1.6)"), "{legacy}");

    let bytes = fs::read(fixture("checkpoint.pt")).unwrap();
    let truncated = torch_file::read_state_dict(&bytes[..bytes.len() / 2]).unwrap_err();
    assert!(
        matches!(truncated, CheckpointError::Format(_)),
        "{truncated}"
    );
    let garbage = torch_file::read_state_dict(b"not a checkpoint").unwrap_err();
    assert!(
        garbage.to_string().contains("not a torch.save zip"),
        "{garbage}"
    );

    let missing = checkpoint::import_official(Path::new("/nonexistent/x.pt"), &out.0, 4);
    assert!(matches!(missing, Err(CheckpointError::Io { .. })));
    assert!(!out.0.exists());
}

#[test]
fn the_layout_is_checked_strictly() {
    let bytes = fs::read(fixture("checkpoint.pt")).unwrap();
    let tensors = torch_file::read_state_dict(&bytes).unwrap();
    assert!(tensors
        .iter()
        .any(|(name, _)| name.ends_with("weight_ih_l0_g")));
    let fold = |edit: &dyn Fn(&mut StateDict)| {
        let mut t = tensors.clone();
        edit(&mut t);
        checkpoint::fold_official(t, 4)
            .map(|_| ())
            .unwrap_err()
            .to_string()
    };
    let extra = fold(&|t| {
        t.push((
            "backbone.extra.weight".into(),
            Tensor {
                shape: vec![1],
                data: vec![0.0],
            },
        ))
    });
    assert!(extra.contains("backbone.extra.weight"), "{extra}");
    let missing = fold(&|t| t.retain(|(n, _)| n != "shape_est.2.bias"));
    assert!(
        missing.contains("'shape_est.2.bias' is missing"),
        "{missing}"
    );
    let reshaped = fold(&|t| {
        let (_, w) = t
            .iter_mut()
            .find(|(n, _)| n == "pose_est.2.weight")
            .unwrap();
        w.shape = vec![w.data.len()];
    });
    assert!(
        reshaped.contains("pose_est.2.weight") && reshaped.contains("shape"),
        "{reshaped}"
    );
    let nan = fold(&|t| t[3].1.data[0] = f32::NAN);
    assert!(nan.contains(&tensors[3].0) && nan.contains("NaN"), "{nan}");
    let heads = checkpoint::fold_official(tensors.clone(), 3).unwrap_err();
    assert!(heads.to_string().contains("3 heads"), "{heads}");
    assert!(checkpoint::fold_official(tensors, 4).is_ok());
}

#[test]
fn the_command_line_imports_and_refuses_a_full_directory() {
    let out = OutDir::new("cli");
    let run = || {
        std::process::Command::new(env!("CARGO_BIN_EXE_hmdposer"))
            .args(["import-official", "--nhead", "4"])
            .arg(fixture("checkpoint.pt"))
            .arg(&out.0)
            .output()
            .unwrap()
    };
    let first = run();
    let stdout = String::from_utf8_lossy(&first.stdout);
    assert!(first.status.success(), "{first:?}");
    assert!(
        stdout.contains("wrote") && stdout.contains("hidden 20"),
        "{stdout}"
    );
    let second = run();
    let stderr = String::from_utf8_lossy(&second.stderr);
    assert!(!second.status.success());
    assert!(stderr.contains("is not empty"), "{stderr}");
}

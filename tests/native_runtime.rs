//! The native runtime against tract on the same directories (golden agreement is in
//! tests/model_fixture.rs, which runs every case on each), its kernels against each other,
//! and what it says about a weights file that is missing, tampered with or malformed.

use std::fs;
use std::path::PathBuf;
use std::sync::Arc;

use crate::model_support::{fixture_dir, max_abs_diff, run_chunked, Scratch};

use hmdposer::model::native::{Kernel, NativeNetwork, NativeWorker};
use hmdposer::model::{
    default_model_dir, LstmState, Model, ModelDir, ModelError, Runtime, StepOutput, StepRequest,
    FEATURE_LEN,
};
use hmdposer::npy::{Npz, NpzOut};

/// Max abs difference allowed between the runtimes (float32, different summation orders).
#[cfg(feature = "tract")]
const RUNTIME_TOLERANCE: f32 = 1e-4;
/// Max abs difference allowed between native-bf16 and native fp32 on the default model's
/// outputs (6D rotation entries and betas); measured 3.4e-2.
const BF16_TOLERANCE: f32 = 6e-2;
/// The same for native-int8 (7-bit weights, coarser where the AVX2 kernel's i16 quads need it;
/// 8-bit activations): measured 0.33, every int8 kernel alike (the held-out accuracy table in
/// docs/performance.md is what it costs in joints).
const INT8_TOLERANCE: f32 = 3.5e-1;

/// The tiny fixture's 2 x 24 golden feature frames: realistic inputs for any hidden size.
fn golden_features() -> Vec<Vec<f32>> {
    let mut npz = Npz::open(fixture_dir().join("golden.npz")).unwrap();
    let features = npz.read::<f32>("features").unwrap();
    let per = features.data.len() / features.shape[0];
    features.data.chunks(per).map(<[f32]>::to_vec).collect()
}

/// Streams every sequence frame by frame as one batch; per frame the concatenated outputs and
/// states of all sequences.
fn stream(
    step: &mut dyn FnMut(&mut [StepRequest<'_>]) -> Vec<StepOutput>,
    state_len: usize,
) -> Vec<Vec<f32>> {
    let features = golden_features();
    let frames = features[0].len() / FEATURE_LEN;
    let mut states = vec![LstmState::zeros(state_len); features.len()];
    let mut per_frame = Vec::new();
    for t in 0..frames {
        let range = t * FEATURE_LEN..(t + 1) * FEATURE_LEN;
        let mut batch: Vec<StepRequest> = states
            .iter_mut()
            .zip(&features)
            .map(|(state, f)| StepRequest {
                features: &f[range.clone()],
                state,
            })
            .collect();
        let outputs = step(&mut batch);
        let mut all = Vec::new();
        for out in outputs {
            all.extend(out.pose6d);
            all.extend(out.betas);
        }
        for state in &states {
            all.extend(&state.h);
            all.extend(&state.c);
        }
        per_frame.push(all);
    }
    per_frame
}

/// The largest max abs difference over two runs' per-frame outputs.
fn worst_frame_diff(a: &[Vec<f32>], b: &[Vec<f32>]) -> f32 {
    assert_eq!(a.len(), b.len(), "runs of different lengths");
    a.iter()
        .zip(b)
        .map(|(x, y)| max_abs_diff(x, y))
        .fold(0.0, f32::max)
}

fn stream_model(model: &Model) -> Vec<Vec<f32>> {
    let mut worker = model.worker();
    stream(
        &mut |batch| worker.step(1, batch).unwrap(),
        model.state_len(),
    )
}

#[cfg(feature = "tract")]
#[test]
fn native_equals_tract_on_the_embedded_default_model() {
    let native = Model::from_dir_with(default_model_dir().unwrap(), Runtime::Native).unwrap();
    let tract = Model::from_dir_with(default_model_dir().unwrap(), Runtime::Tract).unwrap();
    assert_eq!(
        hmdposer::model::default_model().unwrap().runtime(),
        Runtime::Native
    );
    let (a, b) = (stream_model(&native), stream_model(&tract));
    let worst = worst_frame_diff(&a, &b);
    println!(
        "default model, 24 carried frames x 2 sessions: native vs tract max abs diff {worst:e}"
    );
    assert!(
        worst <= RUNTIME_TOLERANCE,
        "native and tract differ by {worst}"
    );
}

/// True (with a note) where the CPU or OS cannot run AMX-BF16.
fn bf16_unavailable() -> bool {
    match Kernel::amx_bf16() {
        Ok(_) => false,
        Err(reason) => {
            println!("native-bf16 not tested here: {reason}");
            true
        }
    }
}

/// native-bf16 is opt-in because it is less exact; this pins how much less on the trained
/// default model over 24 carried frames (outputs are 6D rotation entries and betas).
#[test]
fn native_bf16_stays_near_fp32_on_the_embedded_default_model() {
    if bf16_unavailable() {
        return;
    }
    let dir = default_model_dir().unwrap();
    let bf16 = Model::from_dir_with(dir.clone(), Runtime::NativeBf16).unwrap();
    assert_eq!(bf16.runtime(), Runtime::NativeBf16);
    let fp32 = Model::from_dir_with(dir, Runtime::Native).unwrap();
    let (a, b) = (stream_model(&bf16), stream_model(&fp32));
    let worst = worst_frame_diff(&a, &b);
    println!("default model: native-bf16 vs native max abs diff {worst:e}");
    assert!(
        worst > 0.0,
        "bf16 rounding left no trace: was the AMX kernel used?"
    );
    assert!(
        worst <= BF16_TOLERANCE,
        "native-bf16 drifts {worst} from fp32"
    );
}

/// native-int8 is opt-in for the same reason; this pins its drift on the default model.
#[test]
fn native_int8_stays_near_fp32_on_the_embedded_default_model() {
    if let Err(reason) = Kernel::int8().runnable() {
        println!("native-int8 not tested here: {reason}");
        return;
    }
    let dir = default_model_dir().unwrap();
    let int8 = Model::from_dir_with(dir.clone(), Runtime::NativeInt8).unwrap();
    assert_eq!(int8.runtime(), Runtime::NativeInt8);
    assert_eq!(int8.native_kernel(), Some(Kernel::int8()));
    let fp32 = Model::from_dir_with(dir, Runtime::Native).unwrap();
    let (a, b) = (stream_model(&int8), stream_model(&fp32));
    let worst = worst_frame_diff(&a, &b);
    println!("default model: native-int8 vs native max abs diff {worst:e}");
    assert!(
        worst > 0.0,
        "quantisation left no trace: was the int8 kernel used?"
    );
    assert!(
        worst <= INT8_TOLERANCE,
        "native-int8 drifts {worst} from fp32"
    );
}

/// The int8 kernels differ only in the instructions that sum the integers (and the fp32
/// layers' AVX2 or AVX-512 build, which give the same bits): a session gives the same bits on
/// every int8 kernel, so it can move between replicas of different CPU classes.
#[test]
fn every_int8_kernel_gives_the_same_bits() {
    let dir = default_model_dir().unwrap();
    let state_len = Model::from_dir(dir.clone()).unwrap().state_len();
    let mut runs = Vec::new();
    for kernel in Kernel::INT8 {
        if let Err(reason) = kernel.runnable() {
            println!("{kernel:?} not tested here: {reason}");
            continue;
        }
        let mut worker =
            NativeWorker::new(Arc::new(NativeNetwork::load_with(&dir, kernel).unwrap()));
        let frames = stream(
            &mut |batch| {
                let mut outputs = vec![StepOutput::default(); batch.len()];
                worker.step_into(1, batch, &mut outputs).unwrap();
                outputs
            },
            state_len,
        );
        runs.push((kernel, frames));
    }
    for (kernel, frames) in &runs[1.min(runs.len())..] {
        let (first, want) = &runs[0];
        let same = frames
            .iter()
            .flatten()
            .zip(want.iter().flatten())
            .all(|(a, b)| a.to_bits() == b.to_bits());
        assert!(same, "{kernel:?} differs from {first:?}");
    }
    println!(
        "int8 kernels compared: {:?}",
        runs.iter().map(|(k, _)| *k).collect::<Vec<_>>()
    );
}

#[test]
fn portable_kernel_equals_the_detected_one() {
    let dir = default_model_dir().unwrap();
    let state_len = Model::from_dir(dir.clone()).unwrap().state_len();
    let run = |kernel: Kernel| {
        let mut worker =
            NativeWorker::new(Arc::new(NativeNetwork::load_with(&dir, kernel).unwrap()));
        stream(
            &mut |batch| {
                let mut outputs = vec![StepOutput::default(); batch.len()];
                worker.step_into(1, batch, &mut outputs).unwrap();
                outputs
            },
            state_len,
        )
    };
    let detected = Kernel::detect();
    println!("kernel on this CPU: {detected:?}");
    let (a, b) = (run(Kernel::Portable), run(detected));
    let worst = worst_frame_diff(&a, &b);
    println!("portable vs {detected:?}: max abs diff {worst:e}");
    assert!(worst <= 1e-5, "kernels differ by {worst}");
}

impl Scratch {
    fn weights(&self) -> PathBuf {
        self.0.join("weights.npz")
    }

    /// Rewrites weights.npz with `edit` applied to one array and records the new checksum, as
    /// a careless exporter would: only the native runtime's own checks can catch it.
    fn edit_array(&self, name: &str, edit: impl FnOnce(&mut Vec<usize>, &mut Vec<f32>)) {
        let mut npz = Npz::open(self.weights()).unwrap();
        let mut arrays: Vec<(String, Vec<usize>, Vec<f32>)> = npz
            .names()
            .into_iter()
            .map(|n| {
                let a = npz.read::<f32>(&n).unwrap();
                (n, a.shape, a.data)
            })
            .collect();
        drop(npz);
        let (_, shape, data) = arrays
            .iter_mut()
            .find(|(n, ..)| n == name)
            .expect("array present");
        edit(shape, data);
        let mut out = NpzOut::create(self.weights()).unwrap();
        for (n, shape, data) in &arrays {
            out.add(n, shape, data).unwrap();
        }
        out.finish().unwrap();
        let sha = self.sha256("weights.npz");
        self.edit_manifest(|m| m["weights"]["sha256"] = sha.into());
    }

    fn native_error(&self) -> ModelError {
        Model::load_with(&self.0, Runtime::Native).expect_err("tampered weights were accepted")
    }

    /// A copy whose manifest lists no weights and whose weights file is gone.
    fn without_weights(name: &str) -> Scratch {
        let scratch = Scratch::new(name);
        scratch.edit_manifest(|m| {
            m.as_object_mut().unwrap().remove("weights");
        });
        fs::remove_file(scratch.weights()).unwrap();
        scratch
    }
}

#[cfg(feature = "tract")]
#[test]
fn a_directory_without_weights_runs_on_tract_and_native_says_why_not() {
    let scratch = Scratch::without_weights("no-weights");
    let dir = ModelDir::open(&scratch.0).unwrap();
    assert!(!dir.has_weights());
    assert_eq!(Runtime::preferred(&dir), Runtime::Tract);
    assert_eq!(Model::load(&scratch.0).unwrap().runtime(), Runtime::Tract);
    let err = scratch.native_error();
    assert_eq!(err.manifest_field(), Some("weights"), "{err}");
    assert!(err.to_string().contains("add_weights.py"), "{err}");
}

/// Without the feature the directory still opens, and the runtime it would need says how to
/// get it.
#[cfg(not(feature = "tract"))]
#[test]
fn a_directory_without_weights_names_the_missing_feature() {
    let scratch = Scratch::without_weights("no-weights-no-tract");
    let err = Model::load(&scratch.0).unwrap_err();
    assert!(
        matches!(
            err,
            ModelError::NotBuilt {
                runtime: Runtime::Tract,
                ..
            }
        ),
        "{err}"
    );
    assert!(err.to_string().contains("--features tract"), "{err}");
}

#[test]
fn a_flipped_weights_byte_fails_the_checksum() {
    let scratch = Scratch::new("flip");
    let mut bytes = fs::read(scratch.weights()).unwrap();
    let middle = bytes.len() / 2;
    bytes[middle] ^= 0x10;
    fs::write(scratch.weights(), bytes).unwrap();
    // Refused when the directory is opened, whichever runtime would run it.
    let err = ModelDir::open(&scratch.0).unwrap_err();
    assert_eq!(err.manifest_field(), Some("weights.sha256"), "{err}");
    assert!(err.to_string().contains("weights.npz hashes to"), "{err}");
}

#[test]
fn a_missing_weights_file_is_named() {
    let scratch = Scratch::new("missing");
    fs::remove_file(scratch.weights()).unwrap();
    let err = ModelDir::open(&scratch.0).unwrap_err();
    assert!(
        matches!(&err, ModelError::Io { path, .. } if path.ends_with("weights.npz")),
        "{err}"
    );
}

#[test]
fn a_wrongly_shaped_array_is_named_with_both_shapes() {
    let scratch = Scratch::new("shape");
    scratch.edit_array("backbone.time_encoder.1.3.weight_hh_l0", |shape, _| {
        shape.reverse()
    });
    let err = scratch.native_error();
    assert_eq!(
        err.manifest_field(),
        Some("weights.npz[backbone.time_encoder.1.3.weight_hh_l0]"),
        "{err}"
    );
    assert!(
        err.to_string()
            .contains("has shape [32, 128], the config needs [128, 32]"),
        "{err}"
    );
}

#[test]
fn a_non_finite_weight_is_refused_at_load() {
    let scratch = Scratch::new("nan");
    scratch.edit_array("pose_est.2.bias", |_, data| data[3] = f32::NAN);
    let err = scratch.native_error();
    assert_eq!(
        err.manifest_field(),
        Some("weights.npz[pose_est.2.bias]"),
        "{err}"
    );
    assert!(err.to_string().contains("value 3 is NaN"), "{err}");
}

#[test]
fn a_missing_array_is_named() {
    let scratch = Scratch::new("absent");
    let mut npz = Npz::open(scratch.weights()).unwrap();
    let names: Vec<String> = npz
        .names()
        .into_iter()
        .filter(|n| n != "backbone.norm.bias")
        .collect();
    let arrays: Vec<_> = names
        .iter()
        .map(|n| (n.clone(), npz.read::<f32>(n).unwrap()))
        .collect();
    drop(npz);
    let mut out = NpzOut::create(scratch.weights()).unwrap();
    for (n, a) in &arrays {
        out.add(n, &a.shape, &a.data).unwrap();
    }
    out.finish().unwrap();
    let sha = scratch.sha256("weights.npz");
    scratch.edit_manifest(|m| m["weights"]["sha256"] = sha.into());
    let err = scratch.native_error();
    assert_eq!(
        err.manifest_field(),
        Some("weights.npz[backbone.norm.bias]"),
        "{err}"
    );
}

/// The native engine runs a chunk's non-recurrent layers over all its frames at once; a row's
/// arithmetic does not depend on the other rows, so chunking changes nothing, not even a bit.
#[test]
fn native_chunks_equal_single_steps_bit_for_bit() {
    assert_chunks_equal_single_steps(Runtime::Native);
}

/// The AMX kernel's row blocks overlap at the tail; still no row depends on another.
#[test]
fn native_bf16_chunks_equal_single_steps_bit_for_bit() {
    if bf16_unavailable() {
        return;
    }
    assert_chunks_equal_single_steps(Runtime::NativeBf16);
}

fn assert_chunks_equal_single_steps(runtime: Runtime) {
    let model = Model::load_with(fixture_dir(), runtime).unwrap();
    let features = golden_features();
    let frames = features[0].len() / FEATURE_LEN;
    let run = |chunks: &[usize]| run_chunked(&model, &features, chunks);
    let single = run(&vec![1; frames]);
    for chunks in [vec![frames], vec![5, 8, 3, 8], vec![2; frames / 2]] {
        let chunked = run(&chunks);
        let worst = chunked
            .iter()
            .zip(&single)
            .map(|((p, b, _), (sp, sb, _))| max_abs_diff(p, sp).max(max_abs_diff(b, sb)))
            .fold(0.0, f32::max);
        assert!(
            chunked == single,
            "{runtime}: chunks {chunks:?} differ from single steps (max abs diff {worst:e})"
        );
    }
}

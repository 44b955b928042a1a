//! The model runtime against the golden fixture (tests/fixtures/model-tiny, written by
//! tools/model): chunked stepping with carried state, batch padding, manifest/graph checks and
//! the rule that nothing non-finite reaches an LSTM state.

use std::fs;

use crate::model_support::{fixture_dir, max_abs_diff, run_chunked, Scratch};

use hmdposer::model::{
    LstmState, Model, ModelDir, ModelError, Runtime, StepRequest, FEATURE_LEN, NUM_BETAS,
    POSE6D_LEN,
};
use hmdposer::npy::Npz;

/// Max abs difference allowed against the PyTorch golden outputs (float32 kernels differ).
const GOLDEN_TOLERANCE: f32 = 1e-4;
/// native-bf16 rounds the factors of its LSTM and transformer products to 8 significant bits,
/// so its bound is relative: this share of the output's largest magnitude (at least 1). On
/// this fixture's random weights the worst measured is 1.2 % (hn), pose6d 0.7 %, cn 0.4 % (cn
/// reaches 14.4).
const BF16_GOLDEN_RELATIVE: f32 = 2.5e-2;

/// native-int8 quantises the same layers' weights to 7 bits per output column (coarser where
/// the AVX2 kernel's i16 quads need it) and their activations to 8 bits per row, so its bound
/// is relative too: measured 4.0 % (pose6d) and 0.079 (hn) on this fixture's random weights.
const INT8_GOLDEN_RELATIVE: f32 = 1e-1;

fn golden_tolerance(runtime: Runtime, golden: &[f32]) -> f32 {
    let largest = golden.iter().fold(1.0f32, |m, v| m.max(v.abs()));
    match runtime {
        Runtime::NativeBf16 => BF16_GOLDEN_RELATIVE * largest,
        Runtime::NativeInt8 => INT8_GOLDEN_RELATIVE * largest,
        _ => GOLDEN_TOLERANCE,
    }
}

/// Every behaviour below holds on every runtime; each test runs on each. tract joins in builds
/// with the `tract` feature (`cargo test --workspace` has it), native-bf16 where the CPU has
/// AMX-BF16, native-int8 where it has AVX2.
fn runtimes() -> Vec<Runtime> {
    let mut all = vec![Runtime::Native];
    if cfg!(feature = "tract") {
        all.push(Runtime::Tract);
    } else {
        println!("tract not tested: built without the `tract` feature");
    }
    for runtime in [Runtime::NativeBf16, Runtime::NativeInt8] {
        match Model::load_with(fixture_dir(), runtime) {
            Ok(_) => all.push(runtime),
            Err(e @ ModelError::Unsupported { .. }) => println!("{runtime} not tested here: {e}"),
            Err(e) => panic!("{runtime} failed to load the fixture: {e}"),
        }
    }
    all
}

fn load(runtime: Runtime) -> Model {
    let model = Model::load_with(fixture_dir(), runtime).expect("load fixture");
    assert_eq!(model.runtime(), runtime);
    model
}

struct Golden {
    sequences: usize,
    frames: usize,
    /// Per sequence, frame-major.
    features: Vec<Vec<f32>>,
    pose6d: Vec<Vec<f32>>,
    betas: Vec<Vec<f32>>,
    hn: Vec<Vec<f32>>,
    cn: Vec<Vec<f32>>,
}

fn per_sequence(data: Vec<f32>, sequences: usize) -> Vec<Vec<f32>> {
    let len = data.len() / sequences;
    data.chunks(len).map(<[f32]>::to_vec).collect()
}

fn golden(model: &Model) -> Golden {
    let mut npz = Npz::open(fixture_dir().join("golden.npz")).expect("golden.npz");
    let features = npz.read::<f32>("features").unwrap();
    features
        .expect_shape("features", &[None, None, Some(FEATURE_LEN)])
        .unwrap();
    let (sequences, frames) = (features.shape[0], features.shape[1]);
    let state_len = model.state_len();
    let mut read = |name: &str, shape: &[Option<usize>]| {
        let array = npz.read::<f32>(name).unwrap();
        array.expect_shape(name, shape).unwrap();
        per_sequence(array.data, sequences)
    };
    let h = Some(model.hidden_size());
    Golden {
        sequences,
        frames,
        pose6d: read("pose6d", &[Some(sequences), Some(frames), Some(POSE6D_LEN)]),
        betas: read("betas", &[Some(sequences), Some(frames), Some(NUM_BETAS)]),
        hn: read("hn", &[Some(sequences), Some(16), h]),
        cn: read("cn", &[Some(sequences), Some(16), h]),
        features: per_sequence(features.data, sequences),
    }
    .checked(state_len)
}

impl Golden {
    fn checked(self, state_len: usize) -> Self {
        assert!(
            self.sequences >= 2 && self.frames >= 24,
            "fixture too small for these tests"
        );
        assert_eq!(self.hn[0].len(), state_len);
        self
    }
}

fn assert_matches_golden(label: &str, chunks: &[usize]) {
    for runtime in runtimes() {
        assert_runtime_matches_golden(runtime, &format!("{runtime} {label}"), chunks);
    }
}

fn assert_runtime_matches_golden(runtime: Runtime, label: &str, chunks: &[usize]) {
    let model = load(runtime);
    let golden = golden(&model);
    let results = run_chunked(&model, &golden.features, chunks);
    let mut worst = 0.0f32;
    for (s, (pose, betas, state)) in results.iter().enumerate() {
        let pairs = [
            ("pose6d", pose, &golden.pose6d[s]),
            ("betas", betas, &golden.betas[s]),
            ("hn", &state.h, &golden.hn[s]),
            ("cn", &state.c, &golden.cn[s]),
        ];
        for (name, got, want) in pairs {
            let (d, bound) = (max_abs_diff(got, want), golden_tolerance(runtime, want));
            println!("{label}: sequence {s} {name}: max abs diff {d:e} (tolerance {bound:e})");
            assert!(d <= bound, "{label}: sequence {s} {name} differs by {d}");
            worst = worst.max(d);
        }
    }
    println!("{label}: worst max abs diff {worst:e}");
}

#[test]
fn whole_sequence_in_one_call_matches_golden() {
    assert_matches_golden("T=24", &[24]);
}

#[test]
fn frame_by_frame_with_carried_state_matches_golden() {
    assert_matches_golden("T=1 x 24", &[1; 24]);
}

#[test]
fn mixed_chunks_match_golden() {
    assert_matches_golden("T=1,4,16,3", &[1, 4, 16, 3]);
}

/// Runs `sequences` (indices into the golden set) as one batch for `frames` frames.
fn run_batch(
    model: &Model,
    golden: &Golden,
    sequences: &[usize],
    frames: usize,
) -> Vec<(Vec<f32>, LstmState)> {
    let mut worker = model.worker();
    let mut states: Vec<LstmState> = sequences
        .iter()
        .map(|_| LstmState::zeros(model.state_len()))
        .collect();
    let mut batch: Vec<StepRequest> = states
        .iter_mut()
        .zip(sequences)
        .map(|(state, &s)| StepRequest {
            features: &golden.features[s][..frames * FEATURE_LEN],
            state,
        })
        .collect();
    let outputs = worker.step(frames, &mut batch).expect("step");
    outputs.into_iter().map(|o| o.pose6d).zip(states).collect()
}

#[test]
fn batched_sessions_equal_each_session_alone() {
    for runtime in runtimes() {
        batched_sessions_equal_each_session_alone_on(runtime);
    }
}

fn batched_sessions_equal_each_session_alone_on(runtime: Runtime) {
    let model = load(runtime);
    let golden = golden(&model);
    let frames = 6;
    let alone: Vec<_> = (0..2)
        .map(|s| run_batch(&model, &golden, &[s], frames).remove(0))
        .collect();
    // 2 sessions run at batch 2; 3 sessions are padded to batch 4 with zero rows.
    for sequences in [vec![0, 1], vec![1, 0, 1]] {
        let together = run_batch(&model, &golden, &sequences, frames);
        for ((pose, state), &s) in together.iter().zip(&sequences) {
            let d = max_abs_diff(pose, &alone[s].0)
                .max(max_abs_diff(&state.h, &alone[s].1.h))
                .max(max_abs_diff(&state.c, &alone[s].1.c));
            println!(
                "{runtime} batch {sequences:?}: sequence {s} differs from running alone by {d:e}"
            );
            // Native rows never mix (same per-row arithmetic whatever the batch, on either
            // kernel): exactly equal.
            let bound = if runtime == Runtime::Tract { 1e-6 } else { 0.0 };
            assert!(
                d <= bound,
                "{runtime}: batching changed sequence {s} by {d}"
            );
        }
    }
    let plans = match runtime {
        Runtime::Tract => vec![(1, frames), (2, frames), (4, frames)],
        Runtime::Native | Runtime::NativeBf16 | Runtime::NativeInt8 => vec![],
    };
    assert_eq!(model.cached_plans(), plans);
}

/// Regression for tract 0.23 keeping a multi-frame plan's scan state across runs: the same
/// worker must start every run from the h0/c0 it is given, not from the previous run's end.
#[test]
fn repeated_multi_frame_runs_start_from_the_given_state() {
    for runtime in runtimes() {
        repeated_multi_frame_runs_start_from_the_given_state_on(runtime);
    }
}

fn repeated_multi_frame_runs_start_from_the_given_state_on(runtime: Runtime) {
    let model = load(runtime);
    let golden = golden(&model);
    let frames = 4;
    let features = &golden.features[0][..frames * FEATURE_LEN];
    let mut worker = model.worker();
    let mut run = |frames: usize| {
        let mut state = LstmState::zeros(model.state_len());
        let (mut pose6d, mut betas) = (Vec::new(), Vec::new());
        for chunk in features.chunks_exact(frames * FEATURE_LEN) {
            let mut request = [StepRequest {
                features: chunk,
                state: &mut state,
            }];
            let out = worker.step(frames, &mut request).unwrap().remove(0);
            pose6d.extend(out.pose6d);
            betas.extend(out.betas);
        }
        (pose6d, betas, state)
    };
    let first = run(frames);
    let second = run(frames);
    assert!(
        first == second,
        "a second T={frames} run from zero state differs from the first"
    );
    let stepped = run(1);
    let diffs = [
        max_abs_diff(&first.0, &stepped.0),
        max_abs_diff(&first.1, &stepped.1),
        max_abs_diff(&first.2.h, &stepped.2.h),
        max_abs_diff(&first.2.c, &stepped.2.c),
    ];
    println!("T={frames} vs T=1 x {frames}: max abs diff (pose6d, betas, h, c) {diffs:?}");
    // Both paths run the same per-row arithmetic on the native kernels: no tolerance needed
    // there, and tract's is the fp32 one.
    let bound = if runtime == Runtime::Tract {
        GOLDEN_TOLERANCE
    } else {
        0.0
    };
    assert!(diffs.iter().all(|&d| d <= bound), "{runtime}: {diffs:?}");
}

#[test]
fn non_finite_input_is_rejected_and_state_kept() {
    for runtime in runtimes() {
        non_finite_input_is_rejected_and_state_kept_on(runtime);
    }
}

fn non_finite_input_is_rejected_and_state_kept_on(runtime: Runtime) {
    let model = load(runtime);
    let golden = golden(&model);
    let mut worker = model.worker();
    let mut good = LstmState::zeros(model.state_len());
    let features = &golden.features[0][..FEATURE_LEN];
    worker
        .step(
            1,
            &mut [StepRequest {
                features,
                state: &mut good,
            }],
        )
        .unwrap();
    let advanced = good.clone();

    let mut poisoned = features.to_vec();
    poisoned[40] = f32::NAN;
    let mut other = advanced.clone();
    let err = worker
        .step(
            1,
            &mut [
                StepRequest {
                    features,
                    state: &mut other,
                },
                StepRequest {
                    features: &poisoned,
                    state: &mut good,
                },
            ],
        )
        .unwrap_err();
    assert!(
        matches!(&err, ModelError::Request { index: 1, problem } if problem.contains("features[40]")),
        "{err}"
    );
    assert_eq!(good, advanced, "a rejected step changed the state");
    assert_eq!(
        other, advanced,
        "a rejected batch changed its valid member's state"
    );

    let mut bad_state = advanced.clone();
    bad_state.c[3] = f32::INFINITY;
    let err = worker
        .step(
            1,
            &mut [StepRequest {
                features,
                state: &mut bad_state,
            }],
        )
        .unwrap_err();
    assert!(
        matches!(&err, ModelError::Request { index: 0, problem } if problem.contains("state.c[3]")),
        "{err}"
    );

    // Finite but extreme inputs: the LayerNorms may or may not tame them. Either the step is
    // refused as non-finite and the state is untouched, or everything it produced is finite.
    let huge = vec![f32::MAX; FEATURE_LEN];
    let mut probe = good.clone();
    match worker.step(
        1,
        &mut [StepRequest {
            features: &huge,
            state: &mut probe,
        }],
    ) {
        Err(ModelError::NonFiniteOutput { index: 0, .. }) => {
            assert_eq!(probe, good, "a non-finite output reached the state")
        }
        Err(other) => panic!("unexpected error {other}"),
        Ok(out) => {
            assert!(out[0]
                .pose6d
                .iter()
                .chain(&out[0].betas)
                .all(|v| v.is_finite()));
            assert!(probe.h.iter().chain(&probe.c).all(|v| v.is_finite()));
        }
    }
    assert_eq!(good, advanced);
    assert!(
        worker
            .step(
                1,
                &mut [StepRequest {
                    features,
                    state: &mut good
                }]
            )
            .is_ok(),
        "worker unusable after rejection"
    );
}

#[test]
fn request_lengths_are_validated() {
    for runtime in runtimes() {
        request_lengths_are_validated_on(runtime);
    }
}

fn request_lengths_are_validated_on(runtime: Runtime) {
    let model = load(runtime);
    let mut worker = model.worker();
    let mut state = LstmState::zeros(model.state_len());
    let features = vec![0.0; 2 * FEATURE_LEN];
    let err = worker
        .step(
            1,
            &mut [StepRequest {
                features: &features,
                state: &mut state,
            }],
        )
        .unwrap_err();
    assert!(
        matches!(&err, ModelError::Request { index: 0, problem } if problem.contains("270 values")),
        "{err}"
    );
    assert!(matches!(worker.step(0, &mut []), Err(ModelError::NoFrames)));
    let mut short = LstmState::zeros(model.state_len() - 1);
    let err = worker
        .step(
            2,
            &mut [StepRequest {
                features: &features,
                state: &mut short,
            }],
        )
        .unwrap_err();
    assert!(
        matches!(&err, ModelError::Request { problem, .. } if problem.contains("state.h")),
        "{err}"
    );
    model.readiness_check().expect("readiness check");
}

impl Scratch {
    /// Rewrites the ONNX bytes and records their new checksum, as a careless exporter would.
    #[cfg(feature = "tract")]
    fn edit_onnx(&self, edit: impl FnOnce(&mut Vec<u8>)) {
        let path = self.0.join("model.onnx");
        let mut bytes = fs::read(&path).unwrap();
        edit(&mut bytes);
        fs::write(&path, &bytes).unwrap();
        let sha = self.sha256("model.onnx");
        self.edit_manifest(|m| m["onnx_sha256"] = sha.into());
    }

    /// On tract, which checks the graph against the manifest (the native runtime never reads
    /// the graph; tests/native_runtime.rs tampers with its weights instead).
    fn load_error(&self) -> ModelError {
        Model::load_with(&self.0, Runtime::Tract)
            .expect_err("tampered model directory was accepted")
    }
}

fn assert_field(err: &ModelError, field: &str, message_part: &str) {
    println!("{err}");
    assert_eq!(err.manifest_field(), Some(field), "{err}");
    assert!(err.to_string().contains(message_part), "{err}");
}

#[test]
fn fixture_is_accepted_untouched() {
    let dir = ModelDir::open(fixture_dir()).unwrap();
    assert_eq!(dir.manifest().state.num_lstm, 16);
    Model::from_dir(dir).unwrap();
}

#[test]
fn wrong_checksum_is_rejected() {
    let scratch = Scratch::new("sha");
    scratch.edit_manifest(|m| m["onnx_sha256"] = "0".repeat(64).into());
    assert_field(&scratch.load_error(), "onnx_sha256", "hashes to");
}

#[cfg(feature = "tract")]
#[test]
fn output_renamed_in_graph_is_rejected() {
    let scratch = Scratch::new("name");
    // Same length, so the protobuf stays valid: the graph now outputs `betaz`.
    scratch.edit_onnx(|bytes| {
        let (from, to) = (b"betas", b"betaz");
        let mut i = 0;
        while i + from.len() <= bytes.len() {
            if &bytes[i..i + from.len()] == from {
                bytes[i..i + from.len()].copy_from_slice(to);
            }
            i += 1;
        }
    });
    assert_field(&scratch.load_error(), "outputs[1].name", "\"betaz\"");
}

#[test]
fn output_renamed_in_manifest_is_rejected() {
    let scratch = Scratch::new("manifest-name");
    scratch.edit_manifest(|m| m["outputs"][1]["name"] = "shape".into());
    assert_field(
        &scratch.load_error(),
        "outputs[1].name",
        "expected \"betas\"",
    );
}

#[cfg(feature = "tract")]
#[test]
fn wrong_hidden_size_is_rejected_against_the_graph() {
    let scratch = Scratch::new("hidden");
    let h = ModelDir::open(fixture_dir())
        .unwrap()
        .manifest()
        .state
        .hidden_size;
    let wrong = h + 1;
    scratch.edit_manifest(|m| {
        m["config"]["hidden_size"] = wrong.into();
        m["state"]["hidden_size"] = wrong.into();
        for list in ["inputs", "outputs"] {
            for spec in m[list].as_array_mut().unwrap() {
                if spec["shape"][1] == 16 {
                    spec["shape"][2] = wrong.into();
                }
            }
        }
    });
    assert_field(
        &scratch.load_error(),
        "inputs[1].shape[2]",
        &format!("is {wrong} but the graph says {h}"),
    );
}

#[test]
fn inconsistent_state_size_is_rejected() {
    let scratch = Scratch::new("state");
    scratch.edit_manifest(|m| m["state"]["num_lstm"] = 8.into());
    assert_field(&scratch.load_error(), "state.num_lstm", "16");
}

#[test]
fn other_frame_rates_and_unknown_scenarios_are_rejected() {
    let scratch = Scratch::new("rate");
    scratch.edit_manifest(|m| m["frame_rate_hz"] = 30.into());
    assert_field(&scratch.load_error(), "frame_rate_hz", "60 Hz");
    let scratch = Scratch::new("scenario");
    scratch.edit_manifest(|m| m["scenarios"][1] = "hmd-9imu".into());
    assert_field(&scratch.load_error(), "scenarios[1]", "hmd-9imu");
}

#[test]
fn missing_files_are_named() {
    let scratch = Scratch::new("missing");
    fs::remove_file(scratch.0.join("model.onnx")).unwrap();
    let err = scratch.load_error();
    assert!(
        matches!(&err, ModelError::Io { path, .. } if path.ends_with("model.onnx")),
        "{err}"
    );
    fs::remove_file(scratch.0.join("manifest.json")).unwrap();
    let err = scratch.load_error();
    assert!(
        matches!(&err, ModelError::Io { path, .. } if path.ends_with("manifest.json")),
        "{err}"
    );
}

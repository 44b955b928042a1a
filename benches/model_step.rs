//! Batched network steps on the official-size model (random weights are as fast as trained
//! ones), on each runtime: per-call time at B = 1, 8, 32 with one frame, and a 4-frame catch-up
//! step at B = 8. The model directory comes from HMDPOSER_BENCH_MODEL (default
//! models/local/official-random); the native runtimes run when it has weights.npz (bf16 only
//! where the CPU has AMX-BF16, int8 on each int8 kernel the CPU has).

use std::path::PathBuf;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use hmdposer::model::native::Kernel;
use hmdposer::model::{LstmState, Model, ModelDir, Runtime, StepOutput, StepRequest, FEATURE_LEN};

fn model_dir() -> PathBuf {
    std::env::var_os("HMDPOSER_BENCH_MODEL")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("models/local/official-random")
        })
}

/// Deterministic, plausible-magnitude features (the values do not change the cost).
fn features(sessions: usize, frames: usize) -> Vec<Vec<f32>> {
    (0..sessions)
        .map(|s| {
            (0..frames * FEATURE_LEN)
                .map(|i| (((s * 7919 + i * 104_729) % 2000) as f32 / 1000.0 - 1.0) * 0.5)
                .collect()
        })
        .collect()
}

fn bench_steps(c: &mut Criterion) {
    let dir = model_dir();
    if !dir.join("manifest.json").is_file() {
        eprintln!(
            "model_step: skipped, no model at {} (make one with tools/model/make_random.py --preset official, \
             or set HMDPOSER_BENCH_MODEL)",
            dir.display()
        );
        return;
    }
    let open = ModelDir::open(&dir).expect("benchmark model");
    let has_weights = open.has_weights();
    let mut runtimes = Vec::new();
    if cfg!(feature = "tract") {
        runtimes.push(Runtime::Tract);
    } else {
        eprintln!("model_step: tract skipped: built without the `tract` feature");
    }
    if has_weights {
        runtimes.insert(0, Runtime::Native);
        // bf16 needs AMX-BF16; elsewhere its load fails and the bench says why.
        match Kernel::amx_bf16() {
            Ok(_) => runtimes.insert(1, Runtime::NativeBf16),
            Err(reason) => eprintln!("model_step: native-bf16 skipped: {reason}"),
        }
    }
    let mut models: Vec<(String, Model)> = runtimes
        .into_iter()
        .map(|runtime| {
            let model = Model::load_with(&dir, runtime).expect("load benchmark model");
            (runtime.to_string(), model)
        })
        .collect();
    if has_weights {
        for kernel in Kernel::INT8 {
            match kernel.runnable() {
                Ok(()) => {
                    let model = Model::native_with_kernel(open.clone(), kernel).expect("load int8");
                    models.push((kernel.to_string(), model));
                }
                Err(reason) => eprintln!("model_step: {kernel} skipped: {reason}"),
            }
        }
    }
    let mut group = c.benchmark_group("model_step");
    group
        .sample_size(20)
        .measurement_time(Duration::from_secs(8));
    for (label, model) in &models {
        bench_model(&mut group, label, model);
    }
    group.finish();
}

fn bench_model(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    runtime: &str,
    model: &Model,
) {
    let cases = [(1, 1), (8, 1), (32, 1), (8, 4)];
    let started = std::time::Instant::now();
    for (sessions, frames) in cases {
        model.warm_up(&[sessions], &[frames]).expect("warm up");
    }
    eprintln!(
        "model_step: {runtime}: {} plans prepared in {:.1?}",
        cases.len(),
        started.elapsed()
    );
    for (sessions, frames) in cases {
        let mut worker = model.worker();
        let inputs = features(sessions, frames);
        let mut states: Vec<LstmState> = (0..sessions)
            .map(|_| LstmState::zeros(model.state_len()))
            .collect();
        let mut outputs: Vec<StepOutput> = Vec::new();
        // One "element" is one session-frame, so criterion reports frames/s.
        group.throughput(Throughput::Elements((sessions * frames) as u64));
        group.bench_function(
            BenchmarkId::new(format!("{runtime}/B{sessions}"), format!("T{frames}")),
            |b| {
                b.iter(|| {
                    let mut batch: Vec<StepRequest> = states
                        .iter_mut()
                        .zip(&inputs)
                        .map(|(state, f)| StepRequest { features: f, state })
                        .collect();
                    worker
                        .step_into(frames, &mut batch, &mut outputs)
                        .expect("step");
                })
            },
        );
    }
}

criterion_group!(benches, bench_steps);
criterion_main!(benches);

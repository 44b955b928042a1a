//! Per-frame cost of the core path around the model, on a recorded 90 Hz OpenXR session
//! (tests/fixtures/features): frame validation, resampling + feature building per 60 Hz tick,
//! and the whole validate -> resample -> features -> pose path with a fixed network output.

use std::hint::black_box;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use hmdposer::features::{FeatureBuilder, Scenario};
use hmdposer::frame::{self, Frame, InputSettings, ValidFrame};
use hmdposer::kinematics::POSE6D_LEN;
use hmdposer::model::{default_body, StepOutput};
use hmdposer::npy::Npz;
use hmdposer::replay::read_recording;
use hmdposer::resample::Resampler;
use hmdposer::session::{Session, SessionConfig};

fn fixture(path: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(path)
}

fn recording() -> Vec<Frame> {
    read_recording(fixture("features/frames_openxr_90hz.jsonl")).expect("90 Hz recording")
}

fn validated(frames: &[Frame], settings: &InputSettings) -> Vec<ValidFrame> {
    let mut previous = None;
    frames
        .iter()
        .map(|f| {
            let valid = frame::validate(f, settings, previous).expect("fixture frame is valid");
            previous = Some(valid.time_s());
            valid
        })
        .collect()
}

/// One network output (frame 5 of the kinematics fixture: a random pose, non-zero betas).
fn fixed_output() -> StepOutput {
    let mut golden = Npz::open(fixture("kinematics/golden.npz")).expect("kinematics fixture");
    let pose6d = golden.read::<f32>("pose6d").expect("pose6d").data;
    let betas = golden.read::<f32>("betas").expect("betas").data;
    StepOutput {
        pose6d: pose6d[5 * POSE6D_LEN..6 * POSE6D_LEN].to_vec(),
        betas: betas[5 * 16..6 * 16].to_vec(),
    }
}

fn bench_core_path(c: &mut Criterion) {
    let frames = recording();
    let settings = InputSettings::default();
    let valid = validated(&frames, &settings);
    let ticks: usize = {
        let mut resampler = Resampler::default();
        valid.iter().map(|v| resampler.push(v).len()).sum()
    };
    let mut group = c.benchmark_group("core path");

    group.throughput(Throughput::Elements(frames.len() as u64));
    group.bench_function("frame::validate, per frame", |b| {
        b.iter(|| {
            let mut previous = None;
            for f in &frames {
                let v = frame::validate(black_box(f), &settings, previous).unwrap();
                previous = Some(v.time_s());
                black_box(&v);
            }
        })
    });

    group.throughput(Throughput::Elements(ticks as u64));
    group.bench_function("Resampler::push + FeatureBuilder::push, per tick", |b| {
        b.iter(|| {
            let mut resampler = Resampler::default();
            let mut features = FeatureBuilder::default();
            for v in &valid {
                for tick in resampler.push(black_box(v)) {
                    black_box(features.push(tick, Scenario::Hmd3Imu));
                }
            }
        })
    });

    let body = default_body().expect("embedded body");
    let output = fixed_output();
    let mut tick_features = Vec::new();
    group.throughput(Throughput::Elements(frames.len() as u64));
    group.bench_function(
        "Session push + features + pose (no model), per frame",
        |b| {
            b.iter(|| {
                let mut session = Session::new(SessionConfig::default(), 0);
                for f in &frames {
                    session.push(black_box(f)).unwrap();
                    while session.pending_ticks() > 0 {
                        tick_features.clear();
                        let metas = session.take_ticks(1, &mut tick_features);
                        black_box(session.apply(&metas, &output, &body).unwrap());
                    }
                }
            })
        },
    );
    group.finish();
    println!(
        "fixture: {} frames at 90 Hz -> {ticks} ticks at 60 Hz",
        frames.len()
    );
}

criterion_group!(benches, bench_core_path);
criterion_main!(benches);

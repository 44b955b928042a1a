//! Per-frame cost of turning one network output into a client pose (FK + quaternions), on the
//! synthetic SMPL-H fixture body; and what a VRM rig and One Euro smoothing add to it.

use std::hint::black_box;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion};
use glam::DVec3;
use hmdposer::body::BodyModel;
use hmdposer::convention::Convention;
use hmdposer::kinematics::{forward_kinematics, POSE6D_LEN};
use hmdposer::npy::{NdArray, Npz};
use hmdposer::pose::{Pose, PoseOptions};
use hmdposer::rig::Rig;
use hmdposer::smoothing::{Smoother, Smoothing};

fn fixture_frame() -> (BodyModel, Vec<f32>, Vec<f32>) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/kinematics");
    let body = BodyModel::load(dir.join("smplh_model.npz")).expect("fixture body");
    let mut golden = Npz::open(dir.join("golden.npz")).expect("golden fixture");
    let pose6d: NdArray<f32> = golden.read("pose6d").expect("pose6d");
    let betas: NdArray<f32> = golden.read("betas").expect("betas");
    // Frame 5: a random pose with non-zero betas.
    (
        body,
        pose6d.data[5 * POSE6D_LEN..6 * POSE6D_LEN].to_vec(),
        betas.data[5 * 16..6 * 16].to_vec(),
    )
}

fn bench_pose(c: &mut Criterion) {
    let (body, pose6d, betas) = fixture_frame();
    let head = DVec3::new(0.1, -0.2, 1.65);
    c.bench_function("Pose::from_model_output", |b| {
        b.iter(|| {
            Pose::from_model_output(
                black_box(&body),
                black_box(&pose6d),
                black_box(&betas),
                Some(head),
            )
        })
    });
    let vrm = PoseOptions {
        rig: Rig::Vrm,
        ..PoseOptions::in_convention(Convention::OpenXr)
    };
    c.bench_function("Pose::from_model_output_in, rig vrm", |b| {
        b.iter(|| {
            Pose::from_model_output_in(&body, black_box(&pose6d), &betas, Some(head), vrm, None)
        })
    });
    let mut smoother = Smoother::new(Smoothing::new(1.0, 0.5).unwrap());
    let mut time_s = 0.0;
    let plain = PoseOptions::in_convention(Convention::OpenXr);
    c.bench_function("Pose::from_model_output_in, smoothed", |b| {
        b.iter(|| {
            time_s += 1.0 / 60.0;
            let smoother = Some((&mut smoother, time_s));
            Pose::from_model_output_in(
                &body,
                black_box(&pose6d),
                &betas,
                Some(head),
                plain,
                smoother,
            )
        })
    });
    let pose6d: [f32; POSE6D_LEN] = pose6d.try_into().unwrap();
    let betas: [f32; 16] = betas.try_into().unwrap();
    c.bench_function("forward_kinematics", |b| {
        b.iter(|| {
            forward_kinematics(
                black_box(&body),
                black_box(&pose6d),
                black_box(&betas),
                Some(head),
            )
        })
    });
}

criterion_group!(benches, bench_pose);
criterion_main!(benches);

//! Session and replay on the committed fixtures: the tiny model, the synthetic SMPL-H body and
//! the recorded OpenXR motion. Proves the session's invariants (refused frames change nothing,
//! back-pressure, scenario rules), that chunked stepping equals tick-by-tick replay, and that
//! the CLI writes what the library computes.

use std::path::{Path, PathBuf};

use hmdposer::body::BodyModel;
use hmdposer::convention::Convention;
use hmdposer::features::Scenario;
use hmdposer::frame::Frame;
use hmdposer::model::{Model, StepRequest};
use hmdposer::npy::{read_npy, write_npy, NdArray, Npz};
use hmdposer::replay::{read_recording, replay_frames};
use hmdposer::session::{OutputSelection, ScenarioChoice, Session, SessionConfig, SessionError};

fn fixture(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(rel)
}

fn setup() -> (Model, BodyModel, Vec<Frame>) {
    let model = Model::load(fixture("model-tiny")).unwrap();
    let body = BodyModel::load(fixture("kinematics/smplh_model.npz")).unwrap();
    let frames = read_recording(fixture("features/frames_openxr.jsonl")).unwrap();
    assert!(frames.len() >= 90, "fixture too short: {}", frames.len());
    (model, body, frames)
}

fn max_abs_diff(a: &[f32], b: &[f32]) -> f32 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f32::max)
}

#[test]
fn chunked_steps_equal_tick_by_tick_replay() {
    let (model, body, frames) = setup();
    let mut worker = model.worker();
    let config = SessionConfig {
        output: OutputSelection::everything_in_model_world(),
        ..SessionConfig::default()
    };
    let replayed = replay_frames(&mut worker, &body, config.clone(), &frames).unwrap();
    assert!(replayed.rejected.is_empty());
    assert_eq!(
        replayed.poses.len(),
        frames.len(),
        "60 Hz input: one tick per frame"
    );

    // Same frames, but the model only runs after everything arrived, in uneven chunks.
    let mut session = Session::new(config, model.state_len());
    for f in &frames {
        session.push(f).unwrap();
    }
    let mut chunked = Vec::new();
    for chunk in [1usize, 7, 16, 3].iter().cycle() {
        if session.pending_ticks() == 0 {
            break;
        }
        let mut features = Vec::new();
        let metas = session.take_ticks(*chunk, &mut features);
        let out = worker
            .step(
                metas.len(),
                &mut [StepRequest {
                    features: &features,
                    state: session.state_mut(),
                }],
            )
            .unwrap();
        chunked.extend(session.apply(&metas, &out[0], &body).unwrap());
    }
    assert_eq!(chunked.len(), replayed.poses.len());
    let mut worst = 0.0f32;
    for (a, b) in chunked.iter().zip(&replayed.poses) {
        assert_eq!(a.tick, b.tick);
        assert_eq!(a.covers_seq, b.covers_seq);
        let flat = |p: &hmdposer::session::PoseOut| -> Vec<f32> {
            p.pose
                .joints
                .iter()
                .flatten()
                .chain(p.pose.local_quats.iter().flatten())
                .copied()
                .collect()
        };
        let d = max_abs_diff(&flat(a), &flat(b));
        if d > 1e-4 {
            eprintln!("tick {} differs by {d}", a.tick);
        }
        worst = worst.max(d);
    }
    println!("chunked vs tick-by-tick: max abs diff {worst:e}");
    assert!(
        worst <= 1e-4,
        "chunked and tick-by-tick replay differ by {worst}"
    );
    // Poses are anchored: the head joint sits at the measured head position.
    let head = hmdposer::convention::Convention::OpenXr.vector_to_model(glam::DVec3::from_array(
        frames[10].head.unwrap().position.map(f64::from),
    ));
    let j15 = replayed.poses[10].pose.joints[15];
    assert!((glam::DVec3::from_array(j15.map(f64::from)) - head).length() < 1e-5);
}

#[test]
fn refused_frames_leave_the_session_bit_identical() {
    let (model, _body, frames) = setup();
    let mut session = Session::new(SessionConfig::default(), model.state_len());
    for f in &frames[..5] {
        session.push(f).unwrap();
    }
    let before = format!("{session:?}");
    let mut bad = frames[5].clone();
    bad.head.as_mut().unwrap().orientation = [f32::NAN, 0.0, 0.0, 1.0];
    let err = session.push(&bad).unwrap_err();
    assert!(err.to_string().contains("head.orientation"), "{err}");
    let stale = frames[3].clone();
    assert!(matches!(
        session.push(&stale),
        Err(SessionError::Frame(
            hmdposer::frame::FrameError::NonIncreasingTime { .. }
        ))
    ));
    assert_eq!(before, format!("{session:?}"));
    assert_eq!(
        session.push(&frames[5]).unwrap(),
        1,
        "the stream carries on"
    );
}

#[test]
fn back_pressure_refuses_frames_beyond_the_pending_limit() {
    let (model, _body, frames) = setup();
    let config = SessionConfig {
        max_pending_ticks: 3,
        ..SessionConfig::default()
    };
    let mut session = Session::new(config, model.state_len());
    for f in &frames[..3] {
        session.push(f).unwrap();
    }
    let before = format!("{session:?}");
    assert_eq!(
        session.push(&frames[3]),
        Err(SessionError::Backlog {
            pending: 3,
            limit: 3
        })
    );
    assert_eq!(before, format!("{session:?}"));
    let mut features = Vec::new();
    assert_eq!(session.take_ticks(2, &mut features).len(), 2);
    assert_eq!(features.len(), 2 * 135);
    session.push(&frames[3]).unwrap();
}

#[test]
fn scenario_is_inferred_once_or_enforced() {
    let (model, _body, frames) = setup();
    let mut inferred = Session::new(SessionConfig::default(), model.state_len());
    inferred.push(&frames[0]).unwrap();
    assert_eq!(inferred.scenario(), Some(Scenario::Hmd3Imu));
    // Losing the pelvis IMU later does not change a session's scenario.
    let mut f = frames[1].clone();
    f.pelvis_imu = None;
    inferred.push(&f).unwrap();
    assert_eq!(inferred.scenario(), Some(Scenario::Hmd3Imu));

    let fixed = SessionConfig {
        scenario: ScenarioChoice::Fixed(Scenario::Hmd2Imu),
        ..SessionConfig::default()
    };
    let mut session = Session::new(fixed, model.state_len());
    let mut f = frames[0].clone();
    f.right_leg_imu = None;
    assert_eq!(
        session.push(&f),
        Err(SessionError::MissingImu {
            field: "right_leg_imu",
            scenario: Scenario::Hmd2Imu
        })
    );
    assert_eq!(session.accepted_frames(), 0);
    session.push(&frames[0]).unwrap();
}

#[test]
fn outputs_follow_the_requested_convention_and_fixed_betas() {
    let (model, body, frames) = setup();
    let mut worker = model.worker();
    let fixed_betas = [0.5f32; 16];
    let run = |convention: Convention, betas: Option<[f32; 16]>, worker: &mut _| {
        let config = SessionConfig {
            output: OutputSelection {
                convention: Some(convention),
                ..OutputSelection::default()
            },
            fixed_betas: betas,
            ..SessionConfig::default()
        };
        replay_frames(worker, &body, config, &frames[..20])
            .unwrap()
            .poses
    };
    let zup = run(Convention::ZUp, None, &mut worker);
    let xr = run(Convention::OpenXr, Some(fixed_betas), &mut worker);
    for (a, b) in zup.iter().zip(&xr) {
        // Betas differ, so only the head joint (anchored in both) must coincide once mapped
        // back into the model world.
        let head_zup = glam::DVec3::from_array(a.pose.joints[15].map(f64::from));
        let head_xr = Convention::OpenXr
            .vector_to_model(glam::DVec3::from_array(b.pose.joints[15].map(f64::from)));
        assert!((head_zup - head_xr).length() < 1e-5);
        assert_eq!(b.pose.betas, fixed_betas);
        assert_ne!(a.pose.betas, fixed_betas);
    }
}

#[test]
fn cli_replay_and_kinematics_write_what_the_library_computes() {
    let (model, body, frames) = setup();
    let dir = std::env::temp_dir().join(format!("hmdposer-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let exe = env!("CARGO_BIN_EXE_hmdposer");
    let out = dir.join("frames.npz");
    let status = std::process::Command::new(exe)
        .args(["replay", "--model"])
        .arg(fixture("model-tiny"))
        .arg("--body-model")
        .arg(fixture("kinematics/smplh_model.npz"))
        .arg("--frames")
        .arg(fixture("features/frames_openxr.jsonl"))
        .arg("--out")
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success());
    let mut npz = Npz::open(&out).unwrap();
    let joints: NdArray<f32> = npz.read("joints").unwrap();
    assert_eq!(joints.shape, vec![frames.len(), 22, 3]);
    let config = SessionConfig {
        output: OutputSelection::everything_in_model_world(),
        ..SessionConfig::default()
    };
    let lib = replay_frames(&mut model.worker(), &body, config, &frames).unwrap();
    let lib_joints: Vec<f32> = lib
        .poses
        .iter()
        .flat_map(|p| p.pose.joints.iter().flatten().copied())
        .collect();
    assert!(max_abs_diff(&joints.data, &lib_joints) < 1e-6);

    // Feature-level replay of the golden features, then FK alone on its output.
    let mut golden = Npz::open(fixture("features/features.npz")).unwrap();
    let features: NdArray<f64> = golden.read("hmd_3imu").unwrap();
    let features_f32: Vec<f32> = features.data.iter().map(|&v| v as f32).collect();
    let x = dir.join("x.npy");
    write_npy(&x, &features.shape, &features_f32).unwrap();
    let out2 = dir.join("features.npz");
    let status = std::process::Command::new(exe)
        .args(["replay", "--scenario", "hmd-2imu", "--model"])
        .arg(fixture("model-tiny"))
        .arg("--body-model")
        .arg(fixture("kinematics/smplh_model.npz"))
        .arg("--features")
        .arg(&x)
        .arg("--out")
        .arg(&out2)
        .status()
        .unwrap();
    assert!(status.success());
    let mut npz2 = Npz::open(&out2).unwrap();
    let pose6d: NdArray<f32> = npz2.read("pose6d").unwrap();
    let betas: NdArray<f32> = npz2.read("betas").unwrap();
    let anchored: NdArray<f32> = npz2.read("joints").unwrap();
    assert_eq!(pose6d.shape, vec![features.shape[0], 132]);
    write_npy(dir.join("p.npy"), &pose6d.shape, &pose6d.data).unwrap();
    write_npy(dir.join("b.npy"), &betas.shape, &betas.data).unwrap();
    let status = std::process::Command::new(exe)
        .arg("kinematics")
        .arg("--body-model")
        .arg(fixture("kinematics/smplh_model.npz"))
        .args(["--pose", dir.join("p.npy").to_str().unwrap()])
        .args(["--betas", dir.join("b.npy").to_str().unwrap()])
        .args(["--out", dir.join("j.npy").to_str().unwrap()])
        .status()
        .unwrap();
    assert!(status.success());
    let fk: NdArray<f32> = read_npy(dir.join("j.npy")).unwrap();
    // FK alone is unanchored: it differs from replay's joints by one translation per frame,
    // the one that puts joint 15 on the head position the features carry (72..75).
    for t in 0..features.shape[0] {
        let row = &features_f32[t * 135..];
        for j in 0..22 {
            for k in 0..3 {
                let shift = row[72 + k] - fk.data[(t * 22 + 15) * 3 + k];
                let expected = fk.data[(t * 22 + j) * 3 + k] + shift;
                let got = anchored.data[(t * 22 + j) * 3 + k];
                assert!(
                    (expected - got).abs() < 1e-5,
                    "t {t} joint {j}: {expected} vs {got}"
                );
            }
        }
    }
    // A malformed recording is refused with its line number.
    let broken = dir.join("broken.jsonl");
    std::fs::write(&broken, "{\"time_s\": 0.0}\nnot json\n").unwrap();
    let output = std::process::Command::new(exe)
        .args(["replay", "--model"])
        .arg(fixture("model-tiny"))
        .arg("--body-model")
        .arg(fixture("kinematics/smplh_model.npz"))
        .arg("--frames")
        .arg(&broken)
        .arg("--out")
        .arg(dir.join("never.npz"))
        .output()
        .unwrap();
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("broken.jsonl:2"), "{stderr}");
    std::fs::remove_dir_all(&dir).ok();
}

/// A standing calibration re-reads the IMUs from the next frame on: their global rotations
/// change, the first tick after it restarts the deltas, and a refused calibration changes
/// nothing.
#[test]
fn calibration_takes_effect_at_the_next_frame_and_refusals_change_nothing() {
    use hmdposer::calibration::{Calibration, CalibrationError};
    use hmdposer::features::{FEATURE_LEN, GLOBAL_ROTATIONS, ROTATION_DELTAS};

    let frames = read_recording(fixture("features/frames_openxr.jsonl")).unwrap();
    let config = SessionConfig {
        scenario: ScenarioChoice::Fixed(Scenario::Hmd3Imu),
        ..SessionConfig::default()
    };
    let body = BodyModel::load(fixture("kinematics/smplh_model.npz")).unwrap();
    let mut fresh = Session::new(config.clone(), 8);
    let before = format!("{fresh:?}");
    assert_eq!(
        fresh.calibrate(&Calibration::Standing, &body),
        Err(SessionError::Calibration(CalibrationError::NoFrame))
    );
    assert_eq!(
        format!("{fresh:?}"),
        before,
        "a refused calibration changes nothing"
    );

    let mut plain = Session::new(config, 8);
    for frame in &frames[..30] {
        plain.push(frame).unwrap();
    }
    let mut features = Vec::new();
    plain.take_ticks(usize::MAX, &mut features);
    let mut calibrated = plain.clone();
    let result = calibrated.calibrate(&Calibration::Standing, &body).unwrap();
    assert_ne!(result.mounts, plain.config().input.mounts);
    assert_eq!(calibrated.config().input.mounts, result.mounts);
    // The user was measured and the shape fitted to them is used from now on.
    let size = result
        .size
        .expect("a standing calibration measures the user");
    assert!((1.0..2.3).contains(&size.stature_m), "{size:?}");
    assert_eq!(calibrated.config().fixed_betas, result.betas);
    assert!(result.betas.is_some());

    let next_tick = |session: &mut Session| {
        for frame in &frames[30..34] {
            session.push(frame).unwrap();
        }
        let mut f = Vec::new();
        session.take_ticks(1, &mut f);
        assert_eq!(f.len(), FEATURE_LEN);
        f
    };
    let (p, c) = (next_tick(&mut plain), next_tick(&mut calibrated));
    let imu_rotations = GLOBAL_ROTATIONS.start + 18..GLOBAL_ROTATIONS.end;
    assert!(max_abs_diff(&p[imu_rotations.clone()], &c[imu_rotations]) > 1e-2);
    // Head and hands are untouched by IMU mounts.
    let tracked = GLOBAL_ROTATIONS.start..GLOBAL_ROTATIONS.start + 18;
    assert!(max_abs_diff(&p[tracked.clone()], &c[tracked]) < 1e-6);
    // The deltas restart: identity 6D for every part, as on a session's first tick.
    let identity = [1.0f32, 0.0, 0.0, 0.0, 1.0, 0.0].repeat(6);
    assert!(max_abs_diff(&c[ROTATION_DELTAS], &identity) < 1e-6);
}

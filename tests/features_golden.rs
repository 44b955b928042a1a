//! Golden test of the input pipeline (validate -> resample -> features) against the fixtures of
//! tools/reference/features_ref.py, plus resampling, gap and bad-input behaviour.

use std::path::PathBuf;

use hmdposer::convention::Convention;
use hmdposer::features::{self, FeatureBuilder, Scenario, FEATURE_LEN};
use hmdposer::frame::{validate, Frame, FrameError, InputSettings};
use hmdposer::npy::Npz;
use hmdposer::resample::{Resampler, Tick};

/// f32 inputs and f32 outputs against float64 references: a few 1e-7 in practice.
const GOLDEN_TOLERANCE: f64 = 1e-5;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/features")
        .join(name)
}

fn frames(name: &str) -> Vec<Frame> {
    let text = std::fs::read_to_string(fixture(name)).unwrap();
    text.lines()
        .map(|line| serde_json::from_str(line).unwrap())
        .collect()
}

fn golden(scenario: &str) -> Vec<[f64; FEATURE_LEN]> {
    let array = Npz::open(fixture("features.npz"))
        .unwrap()
        .read::<f64>(scenario)
        .unwrap();
    array
        .expect_shape(scenario, &[None, Some(FEATURE_LEN)])
        .unwrap();
    array
        .data
        .chunks(FEATURE_LEN)
        .map(|row| row.try_into().unwrap())
        .collect()
}

/// What a session does with each frame.
struct Pipeline {
    settings: InputSettings,
    resampler: Resampler,
    builder: FeatureBuilder,
}

impl Pipeline {
    fn new(convention: Convention) -> Self {
        Pipeline {
            settings: InputSettings {
                convention,
                ..Default::default()
            },
            resampler: Resampler::default(),
            builder: FeatureBuilder::default(),
        }
    }

    fn push(
        &mut self,
        frame: &Frame,
        scenario: Scenario,
    ) -> Result<Vec<(Tick, [f32; FEATURE_LEN])>, FrameError> {
        let valid = validate(frame, &self.settings, self.resampler.last_time_s())?;
        let builder = &mut self.builder;
        Ok(self
            .resampler
            .push(&valid)
            .iter()
            .map(|t| (*t, builder.push(t, scenario)))
            .collect())
    }

    fn run(&mut self, frames: &[Frame], scenario: Scenario) -> Vec<(Tick, [f32; FEATURE_LEN])> {
        frames
            .iter()
            .flat_map(|f| self.push(f, scenario).unwrap())
            .collect()
    }

    fn snapshot(&self) -> String {
        format!("{:?} {:?}", self.resampler, self.builder)
    }
}

fn max_error(got: &[f32], want: &[f64]) -> (f64, usize) {
    got.iter()
        .zip(want)
        .enumerate()
        .map(|(i, (g, w))| ((*g as f64 - w).abs(), i))
        .fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a })
}

#[test]
fn sixty_hz_frames_reproduce_the_reference_features_in_every_convention() {
    let scenarios = [
        (Scenario::Hmd, "hmd"),
        (Scenario::Hmd2Imu, "hmd_2imu"),
        (Scenario::Hmd3Imu, "hmd_3imu"),
    ];
    for (convention, file) in [
        (Convention::ZUp, "frames_zup.jsonl"),
        (Convention::OpenXr, "frames_openxr.jsonl"),
        (Convention::Unity, "frames_unity.jsonl"),
    ] {
        let input = frames(file);
        let first = validate(
            &input[0],
            &InputSettings {
                convention,
                ..Default::default()
            },
            None,
        )
        .unwrap();
        assert_eq!(Scenario::from_devices(&first), Scenario::Hmd3Imu);
        for (scenario, name) in scenarios {
            let expected = golden(name);
            let out = Pipeline::new(convention).run(&input, scenario);
            assert_eq!(
                out.len(),
                expected.len(),
                "{file}: 60 Hz input gives one tick per frame"
            );
            for (k, ((tick, got), want)) in out.iter().zip(&expected).enumerate() {
                assert_eq!(tick.covers_seq, Some(k as u64));
                let (err, i) = max_error(got, want);
                assert!(
                    err < GOLDEN_TOLERANCE,
                    "{file} {name} tick {k} feature {i}: {} vs {}",
                    got[i],
                    want[i]
                );
            }
        }
    }
}

/// Interpolation error bounds for the fixture motion (tools/reference/features_ref.py): lerp and
/// slerp between samples h apart err by at most h^2/8 * |second derivative|. With h <= 2/72 s +
/// 2 ms = 0.030 s (a dropped 72 Hz sample plus jitter), h^2/8 = 1.1e-4 s^2; the motion has
/// |p''| <= ~7 m/s^2, angular |R''| <= ~35 rad/s^2, |a''| <= ~390 m/s^4, and hands sit <= 0.8 m
/// from the head. Deltas difference two interpolated values, doubling the bound.
const RESAMPLING_TOLERANCES: [(std::ops::Range<usize>, f64); 9] = [
    (features::GLOBAL_ROTATIONS, 4e-3),
    (features::ROTATION_DELTAS, 8e-3),
    (features::POSITIONS, 8e-4),
    (features::POSITION_DELTAS, 1.6e-3),
    (features::HANDS_IN_HEAD_ROTATIONS, 8e-3),
    (features::HANDS_IN_HEAD_ROTATION_DELTAS, 1.6e-2),
    (features::HANDS_IN_HEAD_POSITIONS, 5e-3),
    (features::HANDS_IN_HEAD_POSITION_DELTAS, 1e-2),
    (features::ACCELERATIONS, 4.5e-2),
];

#[test]
fn jittered_high_rate_input_resamples_to_the_sixty_hz_features() {
    let expected = golden("hmd_3imu");
    for rate in [72, 90, 120] {
        let out = Pipeline::new(Convention::OpenXr).run(
            &frames(&format!("frames_openxr_{rate}hz.jsonl")),
            Scenario::Hmd3Imu,
        );
        assert!(out.len() >= 48, "{rate} Hz: {} ticks", out.len());
        let mut worst = vec![0.0f64; RESAMPLING_TOLERANCES.len()];
        for (k, (tick, got)) in out.iter().take(48).enumerate() {
            assert!((tick.time_s - k as f64 / 60.0).abs() < 1e-9);
            assert_eq!(tick.reset, k == 0);
            for (g, (range, tolerance)) in RESAMPLING_TOLERANCES.iter().enumerate() {
                let (err, i) = max_error(&got[range.clone()], &expected[k][range.clone()]);
                worst[g] = worst[g].max(err);
                assert!(
                    err < *tolerance,
                    "{rate} Hz tick {k} feature {}: error {err:.2e}",
                    range.start + i
                );
            }
        }
        let worst: Vec<String> = worst.iter().map(|e| format!("{e:.1e}")).collect();
        eprintln!("{rate} Hz worst error per slice: {}", worst.join(" "));
    }
}

#[test]
fn a_gap_resets_the_history_and_restarts_the_grid() {
    let mut input = frames("frames_zup.jsonl");
    const GAP_AT: usize = 40;
    for frame in &mut input[GAP_AT..] {
        frame.time_s += 0.5;
    }
    let out = Pipeline::new(Convention::ZUp).run(&input, Scenario::Hmd3Imu);
    let expected = golden("hmd_3imu");
    assert_eq!(
        out.len(),
        expected.len(),
        "no ticks are invented inside the gap"
    );
    let (tick, got) = &out[GAP_AT];
    assert!(tick.reset && out.iter().filter(|(t, _)| t.reset).count() == 2);
    assert_eq!(tick.index, GAP_AT as u64, "the tick index keeps counting");
    // The reset tick: the reference's absolute values with a first tick's identity/zero deltas.
    let mut want = expected[GAP_AT];
    for range in [
        features::ROTATION_DELTAS,
        features::POSITION_DELTAS,
        features::HANDS_IN_HEAD_ROTATION_DELTAS,
        features::HANDS_IN_HEAD_POSITION_DELTAS,
    ] {
        want[range.clone()].copy_from_slice(&expected[0][range]);
    }
    let (err, i) = max_error(got, &want);
    assert!(
        err < GOLDEN_TOLERANCE,
        "reset tick feature {i}: {} vs {}",
        got[i],
        want[i]
    );
    // Afterwards the history is back to normal.
    for k in GAP_AT + 1..out.len() {
        let (err, i) = max_error(&out[k].1, &expected[k]);
        assert!(err < GOLDEN_TOLERANCE, "tick {k} feature {i}");
    }
}

#[test]
fn rejected_frames_leave_the_session_untouched() {
    let input = frames("frames_openxr.jsonl");
    let expected = golden("hmd_3imu");
    let mut pipeline = Pipeline::new(Convention::OpenXr);
    const AT: usize = 30;
    pipeline.run(&input[..AT], Scenario::Hmd3Imu);

    let good = &input[AT];
    let mut bad_frames: Vec<(Frame, &str)> = Vec::new();
    let mut push = |edit: &dyn Fn(&mut Frame), what: &'static str| {
        let mut f = good.clone();
        edit(&mut f);
        bad_frames.push((f, what));
    };
    push(
        &|f| f.left_hand.as_mut().unwrap().position[0] = f32::NAN,
        "left_hand.position",
    );
    push(
        &|f| f.pelvis_imu.as_mut().unwrap().orientation[3] = f32::INFINITY,
        "pelvis_imu.orientation",
    );
    push(
        &|f| f.right_hand.as_mut().unwrap().orientation = [0.0; 4],
        "right_hand.orientation",
    );
    push(
        &|f| f.head.as_mut().unwrap().position = [0.0, 120.0, 0.0],
        "head.position",
    );
    push(
        &|f| f.left_leg_imu.as_mut().unwrap().acceleration = [170.0, 0.0, 0.0],
        "left_leg_imu.acceleration",
    );
    push(&|f| f.time_s = input[AT - 1].time_s, "time_s");
    push(&|f| f.time_s = f64::NAN, "time_s");
    push(&|f| f.head = None, "head");

    for (frame, field) in &bad_frames {
        let before = pipeline.snapshot();
        let err = pipeline.push(frame, Scenario::Hmd3Imu).unwrap_err();
        assert!(
            err.to_string().starts_with(field),
            "{err} should name {field}"
        );
        let expected_class = match *field {
            "time_s" => matches!(
                err,
                FrameError::NonIncreasingTime { .. } | FrameError::InvalidTime { .. }
            ),
            "head" => err == FrameError::HeadNotTracked,
            "right_hand.orientation" => matches!(err, FrameError::QuaternionTooSmall { .. }),
            "head.position" => matches!(err, FrameError::PositionOutOfRange { .. }),
            "left_leg_imu.acceleration" => matches!(err, FrameError::AccelerationOutOfRange { .. }),
            _ => matches!(err, FrameError::NotFinite { .. }),
        };
        assert!(expected_class, "{err:?}");
        assert_eq!(pipeline.snapshot(), before, "{field}: state changed");
    }
    // The stream continues as if the bad frames had never been sent.
    for k in AT..input.len() {
        let out = pipeline.push(&input[k], Scenario::Hmd3Imu).unwrap();
        let (err, i) = max_error(&out[0].1, &expected[k]);
        assert!(err < GOLDEN_TOLERANCE, "tick {k} feature {i}");
    }
}

#[test]
fn the_worked_example_of_docs_conventions_holds() {
    let frame: Frame = serde_json::from_str(
        r#"{"time_s": 0.0, "head": {"position": [0.1, 1.65, -0.2], "orientation": [0, 0.258819, 0, 0.965926]}}"#,
    )
    .unwrap();
    let out = Pipeline::new(Convention::OpenXr).run(&[frame], Scenario::Hmd);
    let f = &out[0].1;
    let want = [
        (
            features::GLOBAL_ROTATIONS.start,
            [-0.866025, -0.5, 0.0, 0.0, 0.0, 1.0],
        ),
        (
            features::ROTATION_DELTAS.start,
            [1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        ),
    ];
    for (start, values) in want {
        for (i, v) in values.iter().enumerate() {
            assert!(
                (f[start + i] as f64 - v).abs() < 1e-5,
                "feature {}",
                start + i
            );
        }
    }
    let position = &f[features::POSITIONS][..3];
    assert!(position
        .iter()
        .zip([0.1, 0.2, 1.65])
        .all(|(g, w)| (*g as f64 - w).abs() < 1e-6));
    assert!(f[features::POSITION_DELTAS][..3].iter().all(|&v| v == 0.0));
}

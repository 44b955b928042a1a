//! `hmdposer eval`'s metrics against tools/model/evaluate.py on the same held-out clips
//! (tests/fixtures/eval, written by tools/model/make_eval_fixture.py), a prediction scored
//! against itself, and malformed evaluation files.

use std::path::{Path, PathBuf};

use hmdposer::eval::{self, EvalClip, EvalError, Metrics};
use hmdposer::features::Scenario;
use hmdposer::model::{default_body, default_model};
use hmdposer::npy::NpzOut;

/// evaluate.py streams with onnxruntime and poses in float32 torch; this side streams with the
/// native runtime and poses in f64. Allowed difference per metric, in the table's units (deg, cm, cm/s,
/// 10^2 m/s^3): far below the 0.01 the tables print.
const TOLERANCE: f64 = 1e-3;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/eval")
        .join(name)
}

#[test]
fn metrics_match_evaluate_py() {
    let golden: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(fixture("golden.json")).unwrap()).unwrap();
    let model = default_model().unwrap();
    assert_eq!(
        golden["onnx_sha256"],
        model.manifest().onnx_sha256.as_deref().unwrap(),
        "golden.json was made for another model.onnx: rerun tools/model/make_eval_fixture.py"
    );
    let body = default_body().unwrap();
    let clips = eval::read_clips(fixture("heldout.npz")).unwrap();
    assert_eq!(clips.len(), golden["clips"].as_array().unwrap().len());
    assert_eq!(
        clips.iter().map(EvalClip::frames).sum::<usize>() as u64,
        golden["frames"].as_u64().unwrap()
    );
    let mut worker = model.worker();
    for &scenario in Scenario::ALL {
        let report = eval::evaluate(&mut worker, &body, &clips, scenario).unwrap();
        let expected: Metrics =
            serde_json::from_value(golden["metrics"][scenario.name()].clone()).unwrap();
        for ((name, ours), (_, theirs)) in report.metrics.named().into_iter().zip(expected.named())
        {
            println!(
                "{}: {name}: rust {ours:.6}, python {theirs:.6}, diff {:.2e}",
                scenario.name(),
                ours - theirs
            );
            assert!(
                (ours - theirs).abs() <= TOLERANCE,
                "{}: {name} is {ours}, evaluate.py says {theirs}",
                scenario.name()
            );
        }
    }
}

#[test]
fn a_prediction_scored_against_itself_has_no_error() {
    let model = default_model().unwrap();
    let body = default_body().unwrap();
    let mut worker = model.worker();
    let clips = eval::read_clips(fixture("heldout.npz")).unwrap();
    let scenario = Scenario::Hmd2Imu;
    let own: Vec<EvalClip> = clips
        .iter()
        .map(|clip| {
            let (local_pose6d, joints) = eval::predict(&mut worker, &body, clip, scenario).unwrap();
            EvalClip {
                local_pose6d,
                joints,
                ..clip.clone()
            }
        })
        .collect();
    let m = eval::evaluate(&mut worker, &body, &own, scenario)
        .unwrap()
        .metrics;
    for (name, value) in m.named() {
        if name == "Jitter" || name == "GT-Jitter" {
            continue;
        }
        assert!(value.abs() < 1e-9, "{name} = {value}");
    }
    assert!(
        m.jitter > 0.0 && (m.jitter - m.gt_jitter).abs() < 1e-9,
        "{m:?}"
    );
}

struct TempFile(PathBuf);

impl TempFile {
    fn new(tag: &str) -> Self {
        Self(std::env::temp_dir().join(format!("hmdposer-eval-{tag}-{}.npz", std::process::id())))
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        std::fs::remove_file(&self.0).ok();
    }
}

/// A one-clip file of `frames` samples with the given format string and offsets.
fn write_split(file: &TempFile, format: &str, frames: usize, offsets: &[i64]) {
    let mut out = NpzOut::create(&file.0).unwrap();
    out.add("format", &[format.len()], format.as_bytes())
        .unwrap();
    out.add("input_feat", &[frames, 135], &vec![0.0f32; frames * 135])
        .unwrap();
    out.add("gt_local_pose", &[frames, 132], &vec![0.0f32; frames * 132])
        .unwrap();
    out.add("gt_positions", &[frames, 22, 3], &vec![0.0f32; frames * 66])
        .unwrap();
    out.add("sample_offsets", &[offsets.len()], offsets)
        .unwrap();
    out.finish().unwrap();
}

#[test]
fn malformed_files_are_refused_naming_the_problem() {
    let file = TempFile::new("format");
    write_split(&file, "hmdposer-dataset/0", 8, &[0, 8]);
    let err = eval::read_clips(&file.0).unwrap_err();
    assert!(matches!(err, EvalError::Format { ref found, .. } if found == "hmdposer-dataset/0"));

    let file = TempFile::new("offsets");
    write_split(&file, "hmdposer-dataset/1", 8, &[0, 5, 7]);
    let err = eval::read_clips(&file.0).unwrap_err();
    assert!(
        matches!(
            err,
            EvalError::Layout {
                key: "sample_offsets",
                ..
            }
        ),
        "{err}"
    );

    let file = TempFile::new("short");
    write_split(&file, "hmdposer-dataset/1", 8, &[0, 6, 8]);
    let clips = eval::read_clips(&file.0).unwrap();
    assert_eq!(
        clips.iter().map(EvalClip::frames).collect::<Vec<_>>(),
        [6, 2]
    );
    let model = default_model().unwrap();
    let err = eval::evaluate(
        &mut model.worker(),
        &default_body().unwrap(),
        &clips,
        Scenario::Hmd,
    )
    .unwrap_err();
    assert!(
        matches!(err, EvalError::ClipTooShort { frames: 2, .. }),
        "{err}"
    );
}

#[test]
fn smoothing_trades_jitter_for_lag_and_raw_is_the_plain_evaluation() {
    use hmdposer::smoothing::Smoothing;
    let model = default_model().unwrap();
    let body = default_body().unwrap();
    let mut worker = model.worker();
    let clips = eval::read_clips(fixture("heldout.npz")).unwrap();
    let scenario = Scenario::Hmd;
    let settings = [
        Smoothing::new(1.0, 0.0).unwrap(),
        Smoothing::new(4.0, 1.0).unwrap(),
    ];
    let reports =
        eval::evaluate_smoothing(&mut worker, &body, &clips, scenario, &settings).unwrap();
    print!("{}", eval::smoothing_table(&reports));
    let plain = eval::evaluate(&mut worker, &body, &clips, scenario).unwrap();
    let [raw, heavy, light] = &reports[..] else {
        panic!("raw and two settings: {reports:?}");
    };
    assert_eq!(raw.min_cutoff_hz, None);
    assert_eq!(raw.lag_ms, 0.0);
    // The raw row scores local rotations read back from the packed f32 quaternions rather than
    // the network's 6D: equal within 1e-6 in the table's units.
    for ((name, ours), (_, theirs)) in raw.metrics.named().into_iter().zip(plain.metrics.named()) {
        assert!(
            (ours - theirs).abs() < 1e-6,
            "raw {name}: {ours} vs {theirs}"
        );
    }
    // Heavier smoothing: less jitter and velocity error, more lag.
    assert!(heavy.metrics.jitter < light.metrics.jitter);
    assert!(light.metrics.jitter < raw.metrics.jitter);
    assert!(heavy.metrics.mpjve_cm_s < raw.metrics.mpjve_cm_s);
    assert!(
        heavy.lag_ms > light.lag_ms && light.lag_ms > 0.0,
        "{heavy:?} {light:?}"
    );
}

//! Offline accuracy evaluation on the serving path: held-out clips of an `hmdposer-dataset/1`
//! split (docs/datasets.md) are streamed one 60 Hz frame per step with carried LSTM state, as
//! the server runs them, and scored with the paper's metrics (`metrics`).

mod devices;
mod metrics;
mod smoothing;

use std::path::{Path, PathBuf};

use glam::DVec3;
use serde::Serialize;

use crate::body::{BodyModel, NUM_JOINTS};
use crate::features::{Scenario, FEATURE_LEN};
use crate::kinematics::POSE6D_LEN;
use crate::model::ModelWorker;
use crate::npy::{NdArray, NpyError, Npz};
use crate::replay::{self, ReplayError};

pub use devices::{device_frames, device_table, evaluate_devices, DeviceCase, DeviceReport};
pub use metrics::{
    average, axis_angle, clip_metrics, Metrics, Motion, HAND_JOINTS, LOWER_JOINTS, MIN_FRAMES,
    UPPER_JOINTS,
};
pub use smoothing::{evaluate_smoothing, lag_frames, smoothing_table, SmoothingReport};

/// The `format` an evaluation file must carry (the training data's format).
pub const DATASET_FORMAT: &str = "hmdposer-dataset/1";

#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    #[error(transparent)]
    Npy(#[from] NpyError),
    #[error("{path}: `format` is {found:?}, expected \"{DATASET_FORMAT}\"")]
    Format { path: PathBuf, found: String },
    #[error("{path}: `{key}` {problem}")]
    Layout {
        path: PathBuf,
        key: &'static str,
        problem: String,
    },
    #[error(
        "{clip}: {features} feature values and {pose6d} pose values for {frames} frames of joints"
    )]
    ClipShape {
        clip: String,
        frames: usize,
        features: usize,
        pose6d: usize,
    },
    #[error("{clip}: {frames} frame(s); the metrics need at least {MIN_FRAMES}")]
    ClipTooShort { clip: String, frames: usize },
    #[error("{clip}: {frames} frames streamed at 60 Hz gave {ticks} ticks")]
    TickCount {
        clip: String,
        frames: usize,
        ticks: usize,
    },
    #[error(transparent)]
    Pose(#[from] crate::pose::PoseError),
    #[error("{clip}: {source}")]
    Replay {
        clip: String,
        #[source]
        source: ReplayError,
    },
}

/// One held-out clip: the network inputs and what the body really did.
#[derive(Debug, Clone, PartialEq)]
pub struct EvalClip {
    /// `<file>#<index>`: the dataset's clip names are numpy strings, which are not read here.
    pub label: String,
    /// `frames * 135` unmasked inputs; each scenario masks its own copy.
    pub features: Vec<f32>,
    /// `frames * 132` true local 6D rotations, root first.
    pub local_pose6d: Vec<f32>,
    /// True joint positions, metres, in the features' z-up world.
    pub joints: Vec<[DVec3; NUM_JOINTS]>,
}

impl EvalClip {
    pub fn frames(&self) -> usize {
        self.joints.len()
    }

    pub fn truth(&self) -> Motion<'_> {
        Motion {
            local_pose6d: &self.local_pose6d,
            joints: &self.joints,
        }
    }
}

/// The clip-averaged metrics of one scenario.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScenarioReport {
    pub scenario: Scenario,
    pub clips: usize,
    pub frames: usize,
    pub metrics: Metrics,
}

/// Reads every clip of an `hmdposer-dataset/1` file (only `format`, `input_feat`,
/// `gt_local_pose`, `gt_positions` and `sample_offsets` are used).
pub fn read_clips(path: impl AsRef<Path>) -> Result<Vec<EvalClip>, EvalError> {
    let path = path.as_ref();
    let mut npz = Npz::open(path)?;
    let format: NdArray<i64> = npz.read("format")?;
    let found: Vec<u8> = format.data.iter().map(|&b| b as u8).collect();
    let found = String::from_utf8_lossy(&found).into_owned();
    if found != DATASET_FORMAT {
        return Err(EvalError::Format {
            path: path.to_path_buf(),
            found,
        });
    }
    let layout = |key: &'static str, problem: String| EvalError::Layout {
        path: path.to_path_buf(),
        key,
        problem,
    };
    let features: NdArray<f32> = npz.read("input_feat")?;
    let samples = features.shape.first().copied().unwrap_or(0);
    let expect = |array: &NdArray<f32>, key: &'static str, tail: &[usize]| {
        let mut shape = vec![Some(samples)];
        shape.extend(tail.iter().map(|&d| Some(d)));
        array.expect_shape(&format!("{}: `{key}`", path.display()), &shape)
    };
    expect(&features, "input_feat", &[FEATURE_LEN])?;
    let local: NdArray<f32> = npz.read("gt_local_pose")?;
    expect(&local, "gt_local_pose", &[POSE6D_LEN])?;
    let positions: NdArray<f32> = npz.read("gt_positions")?;
    expect(&positions, "gt_positions", &[NUM_JOINTS, 3])?;
    for (key, values) in [
        ("input_feat", &features.data),
        ("gt_local_pose", &local.data),
        ("gt_positions", &positions.data),
    ] {
        if let Some(index) = values.iter().position(|v| !v.is_finite()) {
            return Err(layout(
                key,
                format!("holds a non-finite value at flat index {index}"),
            ));
        }
    }
    let offsets: NdArray<i64> = npz.read("sample_offsets")?;
    let increasing = offsets.data.windows(2).all(|w| w[0] <= w[1]);
    if offsets.shape.len() != 1
        || offsets.data.first() != Some(&0)
        || offsets.data.last() != Some(&(samples as i64))
        || !increasing
    {
        return Err(layout(
            "sample_offsets",
            format!(
                "must rise from 0 to the {samples} samples, found {:?}",
                offsets.data
            ),
        ));
    }
    let clips = offsets
        .data
        .windows(2)
        .enumerate()
        .map(|(index, w)| {
            let (start, end) = (w[0] as usize, w[1] as usize);
            EvalClip {
                label: format!("{}#{index}", path.display()),
                features: features.data[start * FEATURE_LEN..end * FEATURE_LEN].to_vec(),
                local_pose6d: local.data[start * POSE6D_LEN..end * POSE6D_LEN].to_vec(),
                joints: positions.data[start * NUM_JOINTS * 3..end * NUM_JOINTS * 3]
                    .chunks_exact(NUM_JOINTS * 3)
                    .map(|frame| {
                        std::array::from_fn(|j| {
                            let p = &frame[j * 3..j * 3 + 3];
                            DVec3::new(p[0].into(), p[1].into(), p[2].into())
                        })
                    })
                    .collect(),
            }
        })
        .collect();
    Ok(clips)
}

/// Streams `clip` through the worker in `scenario` (T = 1 steps from the zero state, carried
/// state, as `replay --features` and the server run): one pose per frame, with the network's
/// 6D output.
fn replayed(
    worker: &mut ModelWorker,
    body: &BodyModel,
    clip: &EvalClip,
    scenario: Scenario,
) -> Result<Vec<crate::pose::Pose>, EvalError> {
    replay::replay_features(worker, body, &clip.features, Some(scenario)).map_err(|source| {
        EvalError::Replay {
            clip: clip.label.clone(),
            source,
        }
    })
}

/// The predicted motion of `clip` in `scenario` (`replayed`): 6D local rotations and joints.
pub fn predict(
    worker: &mut ModelWorker,
    body: &BodyModel,
    clip: &EvalClip,
    scenario: Scenario,
) -> Result<(Vec<f32>, Vec<[DVec3; NUM_JOINTS]>), EvalError> {
    let poses = replayed(worker, body, clip, scenario)?;
    let mut pose6d = Vec::with_capacity(poses.len() * POSE6D_LEN);
    let mut joints = Vec::with_capacity(poses.len());
    for pose in &poses {
        // replay_features always returns the network's 6D output.
        pose6d.extend(pose.pose6d.iter().flatten());
        joints.push(pose.joints.map(|j| DVec3::from_array(j.map(f64::from))));
    }
    Ok((pose6d, joints))
}

/// One tick of the network's output: 6D local rotations and betas.
pub type RawOutput = ([f32; POSE6D_LEN], [f32; crate::body::NUM_BETAS]);

/// The network's raw outputs for `clip` in `scenario` (6D local rotations and betas per tick),
/// stepped as `predict` does.
pub fn predict_outputs(
    worker: &mut ModelWorker,
    body: &BodyModel,
    clip: &EvalClip,
    scenario: Scenario,
) -> Result<Vec<RawOutput>, EvalError> {
    let poses = replayed(worker, body, clip, scenario)?;
    // replay_features always returns the network's 6D output.
    Ok(poses
        .iter()
        .map(|p| (p.pose6d.unwrap_or([0.0; POSE6D_LEN]), p.betas))
        .collect())
}

/// A clip the metrics can score: consistent lengths, at least `MIN_FRAMES` frames.
fn check_clip(clip: &EvalClip) -> Result<(), EvalError> {
    let frames = clip.frames();
    if clip.features.len() != frames * FEATURE_LEN || clip.local_pose6d.len() != frames * POSE6D_LEN
    {
        return Err(EvalError::ClipShape {
            clip: clip.label.clone(),
            frames,
            features: clip.features.len(),
            pose6d: clip.local_pose6d.len(),
        });
    }
    if frames < MIN_FRAMES {
        return Err(EvalError::ClipTooShort {
            clip: clip.label.clone(),
            frames,
        });
    }
    Ok(())
}

/// Scores every clip in `scenario` and averages the clips, each counting once.
pub fn evaluate(
    worker: &mut ModelWorker,
    body: &BodyModel,
    clips: &[EvalClip],
    scenario: Scenario,
) -> Result<ScenarioReport, EvalError> {
    let mut per_clip = Vec::with_capacity(clips.len());
    for clip in clips {
        check_clip(clip)?;
        let (pose6d, joints) = predict(worker, body, clip, scenario)?;
        let predicted = Motion {
            local_pose6d: &pose6d,
            joints: &joints,
        };
        per_clip.push(clip_metrics(predicted, clip.truth()));
    }
    Ok(ScenarioReport {
        scenario,
        clips: clips.len(),
        frames: clips.iter().map(EvalClip::frames).sum(),
        metrics: average(&per_clip),
    })
}

/// The reports as a fixed-width table, one row per scenario.
pub fn table(reports: &[ScenarioReport]) -> String {
    let mut out = format!("{:<10}", "scenario");
    for (name, _) in Metrics::default().named() {
        out += &format!("{name:>10}");
    }
    out.push('\n');
    for report in reports {
        out += &format!("{:<10}", report.scenario.name());
        for (_, value) in report.metrics.named() {
            out += &format!("{value:>10.2}");
        }
        out.push('\n');
    }
    out
}

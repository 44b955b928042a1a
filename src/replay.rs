//! Offline replay on the serving path: recorded frames (JSONL), a session recorded by the server
//! (with its model calls' chunking) or a feature matrix is pushed through `Session` and the
//! model, exactly as the server does.

use std::io::BufRead;
use std::path::{Path, PathBuf};

use crate::body::BodyModel;
use crate::calibration::Calibration;
use crate::features::{Scenario, FEATURE_LEN};
use crate::frame::Frame;
use crate::kinematics::POSE6D_LEN;
use crate::model::{ModelError, ModelWorker, StepRequest};
use crate::npy::{NpyError, NpzOut};
use crate::pose::{Pose, PoseError};
use crate::session::{PoseOut, Session, SessionConfig, SessionError};

#[derive(Debug, thiserror::Error)]
pub enum ReplayError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}:{line}: not a frame: {source}")]
    Json {
        path: PathBuf,
        line: usize,
        source: serde_json::Error,
    },
    #[error("features: {values} values is not a whole number of {FEATURE_LEN}-value rows")]
    FeatureShape { values: usize },
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error(transparent)]
    Session(#[from] SessionError),
    #[error(transparent)]
    Pose(#[from] PoseError),
    #[error(transparent)]
    Npy(#[from] NpyError),
}

/// Reads a recording: one JSON [`Frame`] per line; blank lines and `#` comments are skipped.
pub fn read_recording(path: impl AsRef<Path>) -> Result<Vec<Frame>, ReplayError> {
    let path = path.as_ref();
    let io = |source| ReplayError::Io {
        path: path.to_path_buf(),
        source,
    };
    let file = std::io::BufReader::new(std::fs::File::open(path).map_err(io)?);
    let mut frames = Vec::new();
    for (i, line) in file.lines().enumerate() {
        let line = line.map_err(io)?;
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let frame = serde_json::from_str(line).map_err(|source| ReplayError::Json {
            path: path.to_path_buf(),
            line: i + 1,
            source,
        })?;
        frames.push(frame);
    }
    Ok(frames)
}

/// A frame the session refused, and why; replay carries on as the server would.
#[derive(Debug, Clone, PartialEq)]
pub struct Rejected {
    pub frame_index: usize,
    pub error: SessionError,
}

#[derive(Debug, Clone, Default)]
pub struct FrameReplay {
    pub poses: Vec<PoseOut>,
    pub rejected: Vec<Rejected>,
}

/// Streams `frames` through a fresh session, stepping the model once per tick.
pub fn replay_frames(
    worker: &mut ModelWorker,
    body: &BodyModel,
    config: SessionConfig,
    frames: &[Frame],
) -> Result<FrameReplay, ReplayError> {
    let mut session = Session::new(config, worker.model().state_len());
    replay_into(worker, body, &mut session, frames)
}

/// [`replay_frames`] on a session that may already have run (a restored snapshot, say):
/// it goes on from its state, one model step per tick.
pub fn replay_into(
    worker: &mut ModelWorker,
    body: &BodyModel,
    session: &mut Session,
    frames: &[Frame],
) -> Result<FrameReplay, ReplayError> {
    let mut out = FrameReplay::default();
    let mut features = Vec::with_capacity(FEATURE_LEN);
    for (frame_index, frame) in frames.iter().enumerate() {
        if let Err(error) = session.push(frame) {
            out.rejected.push(Rejected { frame_index, error });
            continue;
        }
        while session.pending_ticks() > 0 {
            step_ticks(worker, body, session, 1, &mut features, &mut out)?;
        }
    }
    Ok(out)
}

/// Steps the session's oldest `ticks` pending ticks (fewer if fewer are pending) in one model
/// call, as the server steps a chunk, and adds their poses to `out`.
fn step_ticks(
    worker: &mut ModelWorker,
    body: &BodyModel,
    session: &mut Session,
    ticks: usize,
    features: &mut Vec<f32>,
    out: &mut FrameReplay,
) -> Result<(), ReplayError> {
    let ticks = ticks.min(session.pending_ticks());
    if ticks == 0 {
        return Ok(());
    }
    features.clear();
    let metas = session.take_ticks(ticks, features);
    let request = StepRequest {
        features,
        state: session.state_mut(),
    };
    let step = worker.step(ticks, &mut [request])?;
    out.poses.extend(session.apply(&metas, &step[0], body)?);
    Ok(())
}

/// What a recorded session took, in order (a recording's messages as core values).
#[derive(Debug, Clone)]
pub enum Taken {
    Frame(Box<Frame>),
    Calibrate(Calibration),
}

/// Replays a recorded session: its frames and calibrations in order, the model stepped in the
/// recorded chunks, each applied after the number of messages it names, as the server applied
/// them; so the poses are the served ones bit for bit (a multi-tick chunk is equal to single
/// steps only within float rounding). Ticks left after the last chunk (a session whose client
/// vanished) are stepped one at a time.
pub fn replay_chunked(
    worker: &mut ModelWorker,
    body: &BodyModel,
    config: SessionConfig,
    taken: &[Taken],
    chunks: &[(usize, usize)],
) -> Result<FrameReplay, ReplayError> {
    let mut session = Session::new(config, worker.model().state_len());
    let mut out = FrameReplay::default();
    let mut features = Vec::with_capacity(FEATURE_LEN);
    let mut next = 0;
    for i in 0..=taken.len() {
        while let Some(&(_, ticks)) = chunks.get(next).filter(|(after, _)| *after == i) {
            step_ticks(worker, body, &mut session, ticks, &mut features, &mut out)?;
            next += 1;
        }
        match taken.get(i) {
            Some(Taken::Frame(frame)) => {
                if let Err(error) = session.push(frame) {
                    out.rejected.push(Rejected {
                        frame_index: i,
                        error,
                    });
                }
            }
            // Refused calibrations left the session unchanged, on the server as here.
            Some(Taken::Calibrate(calibration)) => {
                let _ = session.calibrate(calibration, body);
            }
            None => {}
        }
    }
    while session.pending_ticks() > 0 {
        step_ticks(worker, body, &mut session, 1, &mut features, &mut out)?;
    }
    Ok(out)
}

/// Replays a `T x 135` feature matrix (e.g. the official prepare_data output), masked to
/// `scenario` when given, one frame per step from zero state. Each pose is anchored at the
/// head position the features carry (72..75), as the official evaluation anchors at the head.
pub fn replay_features(
    worker: &mut ModelWorker,
    body: &BodyModel,
    features: &[f32],
    scenario: Option<Scenario>,
) -> Result<Vec<Pose>, ReplayError> {
    if !features.len().is_multiple_of(FEATURE_LEN) {
        return Err(ReplayError::FeatureShape {
            values: features.len(),
        });
    }
    let mut state = crate::model::LstmState::zeros(worker.model().state_len());
    let mut poses = Vec::with_capacity(features.len() / FEATURE_LEN);
    let mut row = [0.0f32; FEATURE_LEN];
    for input in features.chunks_exact(FEATURE_LEN) {
        row.copy_from_slice(input);
        if let Some(scenario) = scenario {
            for range in scenario.masked_ranges() {
                row[range.clone()].fill(0.0);
            }
        }
        let step = worker.step(
            1,
            &mut [StepRequest {
                features: &row,
                state: &mut state,
            }],
        )?;
        let head = crate::features::head_position(&row);
        poses.push(Pose::from_model_output(
            body,
            &step[0].pose6d,
            &step[0].betas,
            Some(head),
        )?);
    }
    Ok(poses)
}

/// Writes poses as `.npz`: pose6d [T,132], betas [T,16], joints [T,22,3], local_quats and
/// global_quats [T,22,4] (x, y, z, w), root_position [T,3]; plus tick times when known.
pub fn write_poses_npz(
    path: impl AsRef<Path>,
    poses: &[Pose],
    tick_times_s: Option<&[f64]>,
) -> Result<(), ReplayError> {
    let t = poses.len();
    let flat = |f: &dyn Fn(&Pose) -> Vec<f32>| poses.iter().flat_map(f).collect::<Vec<f32>>();
    let mut npz = NpzOut::create(path)?;
    let pose6d = flat(&|p| p.pose6d.map_or(vec![f32::NAN; POSE6D_LEN], |a| a.to_vec()));
    npz.add("pose6d", &[t, POSE6D_LEN], &pose6d)?;
    npz.add("betas", &[t, 16], &flat(&|p| p.betas.to_vec()))?;
    npz.add(
        "joints",
        &[t, 22, 3],
        &flat(&|p| p.joints.iter().flatten().copied().collect()),
    )?;
    npz.add(
        "local_quats",
        &[t, 22, 4],
        &flat(&|p| p.local_quats.iter().flatten().copied().collect()),
    )?;
    npz.add(
        "global_quats",
        &[t, 22, 4],
        &flat(&|p| p.global_quats.iter().flatten().copied().collect()),
    )?;
    npz.add(
        "root_position",
        &[t, 3],
        &flat(&|p| p.root_position.to_vec()),
    )?;
    if let Some(times) = tick_times_s {
        npz.add("tick_time_s", &[times.len()], times)?;
    }
    npz.finish()?;
    Ok(())
}

//! One tracked user: resampler, feature history, LSTM state and last betas. `push(frame)` turns
//! a raw frame into queued model ticks; `apply` turns a model output into poses. Nothing here
//! knows about threads, sockets or clocks, so replay, tests and both front ends share it.

use std::collections::VecDeque;

use glam::DVec3;

use crate::body::BodyModel;
use crate::calibration::{self, BodySize, Calibration, CalibrationError};
use crate::convention::Convention;
use crate::device_profile::{DeviceProfile, DeviceSetup, HEAD_JOINT_IN_VIEW, REFERENCE_STATURE_M};
use crate::features::{FeatureBuilder, Scenario, FEATURE_LEN};
use crate::frame::{self, Device, Frame, FrameError, InputSettings, ValidFrame};
use crate::model::{LstmState, StepOutput};
use crate::mounts::MountOffsets;
use crate::pose::{Pose, PoseError, PoseOptions};
use crate::resample::{Resampler, DEFAULT_MAX_GAP_S};
use crate::rig::Rig;
use crate::smoothing::{Smoother, Smoothing};

mod state;
pub use state::SessionState;
/// The flat forms of poses, IMU readings and device poses that a snapshot stores.
pub mod flat {
    pub use super::state::{
        device_poses, device_poses_from, imu_reading, imu_reading_from, world_pose,
        world_pose_from, DEVICE_POSES_VALUES, POSE_VALUES,
    };
}

use crate::body::NUM_BETAS as BETAS_LEN;
use crate::kinematics::POSE6D_LEN;

/// How a session's scenario is chosen.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ScenarioChoice {
    /// From the IMUs present in the first accepted frame.
    #[default]
    Infer,
    Fixed(Scenario),
}

/// Which optional parts each pose carries, and in which convention (local quaternions and the
/// root position always): the start message's selection, the one the encoders read.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OutputSelection {
    /// Convention of joints, root position and global rotations; `None` = the input's.
    pub convention: Option<Convention>,
    pub pose6d: bool,
    pub global_rotations: bool,
    pub joint_positions: bool,
    pub betas: bool,
    /// Avatar bone rotations to add; a rig other than SMPL fixes `convention` to its world.
    pub rig: Rig,
    /// Pose the Unity humanoid rig too, for the session's VMC sender (`Pose::unity_rig`).
    pub vmc: bool,
    /// Filter the posed body (One Euro) before it is packed; `pose6d` stays the network's.
    pub smoothing: Option<Smoothing>,
}

crate::named_enum! {
    /// One optional part of a pose, as a client asks for it (`hmdposer client --include`).
    pub enum OutputPart: "pose part" {
        Pose6d = "pose6d",
        GlobalRotations = "global",
        JointPositions = "joints",
        Betas = "betas",
    }
}

impl OutputSelection {
    /// Selects `part` too.
    pub fn include(&mut self, part: OutputPart) {
        match part {
            OutputPart::Pose6d => self.pose6d = true,
            OutputPart::GlobalRotations => self.global_rotations = true,
            OutputPart::JointPositions => self.joint_positions = true,
            OutputPart::Betas => self.betas = true,
        }
    }

    /// Everything, in the model's own z-up world: what replay writes.
    pub fn everything_in_model_world() -> Self {
        OutputSelection {
            convention: Some(Convention::ZUp),
            pose6d: true,
            global_rotations: true,
            joint_positions: true,
            betas: true,
            rig: Rig::Smpl,
            vmc: false,
            smoothing: None,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct SessionConfig {
    pub scenario: ScenarioChoice,
    /// How frames are read; the tracked devices' offsets come from `devices`.
    pub input: InputSettings,
    /// What the head and hand poses are (the device profile), applied at the reference stature
    /// until a calibration measures the user.
    pub devices: DeviceSetup,
    /// Longest interval between samples that is interpolated across (see `resample`).
    pub max_gap_s: f64,
    pub output: OutputSelection,
    /// Use these betas instead of the shape head's (a known user's body).
    pub fixed_betas: Option<[f32; BETAS_LEN]>,
    /// Ticks that may wait for the model before new frames are refused (back-pressure).
    pub max_pending_ticks: usize,
    /// Follow slow yaw drift of the IMUs against the headset (`calibration::track_headings`).
    pub track_imu_headings: bool,
}

impl Default for SessionConfig {
    fn default() -> Self {
        SessionConfig {
            scenario: ScenarioChoice::Infer,
            input: InputSettings::default(),
            devices: DeviceSetup::default(),
            max_gap_s: DEFAULT_MAX_GAP_S,
            output: OutputSelection::default(),
            fixed_betas: None,
            max_pending_ticks: 600,
            track_imu_headings: false,
        }
    }
}

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SessionError {
    #[error(transparent)]
    Frame(#[from] FrameError),
    #[error("{field}: scenario {scenario:?} needs this IMU in the session's first frame")]
    MissingImu {
        field: &'static str,
        scenario: Scenario,
    },
    #[error("frame refused: {pending} ticks are already waiting for the model (limit {limit})")]
    Backlog { pending: usize, limit: usize },
    #[error("model output for {ticks} ticks has {pose6d} pose values and {betas} betas")]
    OutputShape {
        ticks: usize,
        pose6d: usize,
        betas: usize,
    },
    #[error(transparent)]
    Pose(#[from] PoseError),
    #[error(transparent)]
    Calibration(#[from] CalibrationError),
    #[error("snapshot: {0} holds a value that is not finite or does not fit the session")]
    Snapshot(&'static str),
    #[error("LSTM state has {actual} values per tensor, the model needs {expected}")]
    StateShape { expected: usize, actual: usize },
}

/// What a calibration set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Calibrated {
    pub mounts: MountOffsets,
    /// The user's size, for the calibrations that measure it.
    pub size: Option<BodySize>,
    /// The shape coefficients fitted to that size, used from now on as `fixed_betas`.
    pub betas: Option<[f32; BETAS_LEN]>,
}

/// What the caller needs to know about a tick while it is in flight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickMeta {
    pub index: u64,
    /// Device time of the tick, seconds.
    pub time_s: f64,
    /// `seq` of the newest input frame the tick covers.
    pub covers_seq: Option<u64>,
    /// Number of the accepted frame (0-based, per session) that made the tick ready.
    pub frame_number: u64,
    /// Measured head position in the model world: the predicted head joint is moved there.
    pub head_position: DVec3,
}

/// A pose for one tick, ready to send.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PoseOut {
    pub tick: u64,
    pub time_s: f64,
    pub covers_seq: Option<u64>,
    pub pose: Pose,
}

#[derive(Clone, Debug)]
struct QueuedTick {
    features: [f32; FEATURE_LEN],
    meta: TickMeta,
}

/// One user's stream, from raw frames to poses.
#[derive(Clone, Debug)]
pub struct Session {
    config: SessionConfig,
    scenario: Option<Scenario>,
    resampler: Resampler,
    features: FeatureBuilder,
    queue: VecDeque<QueuedTick>,
    state: LstmState,
    state_len: usize,
    betas: [f32; BETAS_LEN],
    accepted_frames: u64,
    /// The newest accepted frame, as validated: what a standing calibration measures.
    last_frame: Option<ValidFrame>,
    /// IMUs whose mounting the client gave: a standing calibration then measures only their
    /// heading.
    explicit_mounts: [bool; 3],
    /// `output.smoothing`'s filter, carried from pose to pose.
    smoother: Option<Smoother>,
}

impl Session {
    /// A fresh session for a model whose LSTM state tensors hold `state_len` values each.
    pub fn new(mut config: SessionConfig, state_len: usize) -> Session {
        config.input.mounts =
            config
                .devices
                .apply(&config.input.mounts, config.input.convention, 1.0);
        let scenario = match config.scenario {
            ScenarioChoice::Fixed(s) => Some(s),
            ScenarioChoice::Infer => None,
        };
        Session {
            resampler: Resampler::new(config.max_gap_s),
            features: FeatureBuilder::default(),
            queue: VecDeque::new(),
            state: LstmState::zeros(state_len),
            state_len,
            betas: config.fixed_betas.unwrap_or([0.0; BETAS_LEN]),
            accepted_frames: 0,
            last_frame: None,
            explicit_mounts: [false; 3],
            smoother: config.output.smoothing.map(Smoother::new),
            scenario,
            config,
        }
    }

    pub fn config(&self) -> &SessionConfig {
        &self.config
    }

    /// The scenario in force; `None` until the first frame when it is inferred.
    pub fn scenario(&self) -> Option<Scenario> {
        self.scenario
    }

    pub fn accepted_frames(&self) -> u64 {
        self.accepted_frames
    }

    /// Index of the next pose this session produces, when no model call holds its ticks.
    pub fn next_tick(&self) -> u64 {
        self.queue
            .front()
            .map_or(self.resampler.next_index(), |q| q.meta.index)
    }

    /// `time_s` of the newest accepted frame.
    pub fn last_input_time_s(&self) -> Option<f64> {
        self.resampler.last_time_s()
    }

    pub fn pending_ticks(&self) -> usize {
        self.queue.len()
    }

    /// Validates, converts and resamples `frame`, queueing the ticks it completes; returns how
    /// many. A refused frame leaves the session exactly as it was.
    pub fn push(&mut self, frame: &Frame) -> Result<usize, SessionError> {
        if self.queue.len() >= self.config.max_pending_ticks {
            return Err(SessionError::Backlog {
                pending: self.queue.len(),
                limit: self.config.max_pending_ticks,
            });
        }
        let previous_s = self.resampler.last_time_s();
        let valid = frame::validate(frame, &self.config.input, previous_s)?;
        let scenario = match (self.scenario, self.accepted_frames) {
            (Some(s), 0) => {
                require_imus(&valid, s)?;
                s
            }
            (Some(s), _) => s,
            (None, _) => Scenario::from_devices(&valid),
        };
        // Nothing above mutated the session; from here on the frame is accepted.
        self.scenario = Some(scenario);
        let frame_number = self.accepted_frames;
        self.accepted_frames += 1;
        self.last_frame = Some(valid);
        if let (true, Some(previous_s)) = (self.config.track_imu_headings, previous_s) {
            // From the next frame on, like a calibration; this frame keeps its reading.
            let dt_s = valid.time_s() - previous_s;
            self.config.input.mounts =
                calibration::track_headings(&valid, &self.config.input.mounts, dt_s);
        }
        let ticks = self.resampler.push(&valid);
        for tick in ticks {
            let features = self.features.push(tick, scenario);
            self.queue.push_back(QueuedTick {
                features,
                meta: TickMeta {
                    index: tick.index,
                    time_s: tick.time_s,
                    covers_seq: tick.covers_seq,
                    frame_number,
                    head_position: tick.poses.head.position,
                },
            });
        }
        Ok(ticks.len())
    }

    /// Applies a calibration from the next frame on and returns what it set. Queued ticks keep
    /// the old reading; the feature history restarts at the next frame (its tick has zero
    /// deltas, as after a gap) so no delta mixes the two; the LSTM state is kept. A refused
    /// calibration leaves the session unchanged. `body` is the body model the betas are fitted
    /// on.
    pub fn calibrate(
        &mut self,
        calibration: &Calibration,
        body: &BodyModel,
    ) -> Result<Calibrated, SessionError> {
        let current = self.config.input.mounts;
        let mut explicit = self.explicit_mounts;
        let calibrated = match calibration {
            Calibration::Offsets(given) => {
                for (flag, offset) in explicit.iter_mut().zip(given) {
                    *flag |= offset.is_some();
                }
                Calibrated {
                    mounts: calibration::explicit_offsets(given, &current)?,
                    size: None,
                    betas: None,
                }
            }
            Calibration::Standing | Calibration::TPose => {
                let frame = self.last_frame.as_ref().ok_or(CalibrationError::NoFrame)?;
                let imus = calibration::standing_offsets(frame, &current, explicit)?;
                self.measure(frame, &imus, *calibration == Calibration::TPose, body)?
            }
        };
        // Nothing above mutated the session; from here on the calibration is applied.
        self.explicit_mounts = explicit;
        self.config.input.mounts = calibrated.mounts;
        if let Some(betas) = calibrated.betas {
            self.config.fixed_betas = Some(betas);
            self.betas = betas;
        }
        self.resampler.restart_history();
        Ok(calibrated)
    }

    /// The user's size from a standing (or T-pose) frame, the device offsets scaled to it and
    /// the betas fitted to it; `mounts` holds the IMU offsets already measured.
    fn measure(
        &self,
        frame: &ValidFrame,
        mounts: &MountOffsets,
        t_pose: bool,
        body: &BodyModel,
    ) -> Result<Calibrated, SessionError> {
        let current = &self.config.input.mounts;
        // Back to the poses the devices reported, then forward with the offsets re-scaled.
        let device = |d: Device, joint: frame::WorldPose| current.tracked(d).device_pose(joint);
        let view = device(Device::Head, frame.head());
        let eye_height_m = match self.config.devices.profile {
            // Joints sent: the eyes are above the head joint by the reference offset.
            DeviceProfile::Joints => view.position.z - HEAD_JOINT_IN_VIEW.y,
            _ => view.position.z,
        };
        let stature_m = calibration::stature(eye_height_m)?;
        let mounts = self.config.devices.apply(
            mounts,
            self.config.input.convention,
            stature_m / REFERENCE_STATURE_M,
        );
        let joint = |d: Device, pose: frame::WorldPose| {
            let reported = device(d, pose);
            mounts
                .tracked(d)
                .apply(reported.position, reported.rotation)
        };
        let wrist_span_m = if t_pose {
            let left = frame
                .left_hand()
                .map(|p| joint(Device::LeftHand, p).position);
            let right = frame
                .right_hand()
                .map(|p| joint(Device::RightHand, p).position);
            Some(calibration::t_pose_span(left, right, stature_m)?)
        } else {
            None
        };
        let size = BodySize {
            stature_m,
            head_joint_height_m: joint(Device::Head, frame.head()).position.z,
            wrist_span_m,
        };
        Ok(Calibrated {
            mounts,
            size: Some(size),
            betas: Some(calibration::fit_betas(body, &size)),
        })
    }

    /// Moves up to `max` of the oldest queued ticks out: their features (`T * 135`, in order)
    /// are appended to `features`, their metadata returned.
    pub fn take_ticks(&mut self, max: usize, features: &mut Vec<f32>) -> Vec<TickMeta> {
        let n = max.min(self.queue.len());
        features.reserve(n * FEATURE_LEN);
        self.queue
            .drain(..n)
            .map(|q| {
                features.extend_from_slice(&q.features);
                q.meta
            })
            .collect()
    }

    pub fn state_mut(&mut self) -> &mut LstmState {
        &mut self.state
    }

    /// Lends the LSTM state out (to a worker thread); `put_state` must bring it back.
    pub fn take_state(&mut self) -> LstmState {
        std::mem::replace(
            &mut self.state,
            LstmState {
                h: Vec::new(),
                c: Vec::new(),
            },
        )
    }

    pub fn put_state(&mut self, state: LstmState) -> Result<(), SessionError> {
        for actual in [state.h.len(), state.c.len()] {
            if actual != self.state_len {
                return Err(SessionError::StateShape {
                    expected: self.state_len,
                    actual,
                });
            }
        }
        self.state = state;
        Ok(())
    }

    /// Turns the model's output for `metas` (in order) into poses, anchoring each at its
    /// measured head position and converting to the requested output.
    pub fn apply(
        &mut self,
        metas: &[TickMeta],
        out: &StepOutput,
        body: &BodyModel,
    ) -> Result<Vec<PoseOut>, SessionError> {
        let ticks = metas.len();
        if out.pose6d.len() != ticks * POSE6D_LEN || out.betas.len() != ticks * BETAS_LEN {
            return Err(SessionError::OutputShape {
                ticks,
                pose6d: out.pose6d.len(),
                betas: out.betas.len(),
            });
        }
        let options = PoseOptions {
            convention: (self.config.output.convention).unwrap_or(self.config.input.convention),
            rig: self.config.output.rig,
            unity_rig: self.config.output.vmc,
        };
        metas
            .iter()
            .enumerate()
            .map(|(t, meta)| {
                let pose6d = &out.pose6d[t * POSE6D_LEN..(t + 1) * POSE6D_LEN];
                if self.config.fixed_betas.is_none() {
                    self.betas
                        .copy_from_slice(&out.betas[t * BETAS_LEN..(t + 1) * BETAS_LEN]);
                }
                let pose = Pose::from_model_output_in(
                    body,
                    pose6d,
                    &self.betas,
                    Some(meta.head_position),
                    options,
                    self.smoother.as_mut().map(|s| (s, meta.time_s)),
                )?;
                Ok(PoseOut {
                    tick: meta.index,
                    time_s: meta.time_s,
                    covers_seq: meta.covers_seq,
                    pose,
                })
            })
            .collect()
    }
}

fn require_imus(frame: &ValidFrame, scenario: Scenario) -> Result<(), SessionError> {
    let missing = |field| Err(SessionError::MissingImu { field, scenario });
    if matches!(scenario, Scenario::Hmd2Imu | Scenario::Hmd3Imu) {
        if frame.left_leg().is_none() {
            return missing("left_leg_imu");
        }
        if frame.right_leg().is_none() {
            return missing("right_leg_imu");
        }
    }
    if scenario == Scenario::Hmd3Imu && frame.pelvis().is_none() {
        return missing("pelvis_imu");
    }
    Ok(())
}

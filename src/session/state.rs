//! A session's whole state as plain values, out and back in: what a snapshot (and so a resumed
//! session on another replica) carries. Restoring checks every number is finite, so even a
//! snapshot that passed its signature cannot put a NaN into an LSTM state.

use glam::{DQuat, DVec3};

use super::{QueuedTick, Session, SessionConfig, SessionError, TickMeta, BETAS_LEN};
use crate::features::{FeatureBuilder, Scenario, FEATURE_LEN};
use crate::frame::{ImuReading, ValidFrame, WorldPose};
use crate::model::LstmState;
use crate::mounts::MountOffsets;
use crate::resample::{DevicePoses, Resampler, ResamplerState};
use crate::session::ScenarioChoice;
use crate::smoothing::{Filtered, Smoother};

/// Everything a [`Session`] holds beyond its start parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct SessionState {
    /// None: not inferred yet (no frame accepted).
    pub scenario: Option<Scenario>,
    /// The offsets in force (calibrated, heading-tracked).
    pub mounts: MountOffsets,
    /// The betas in force instead of the network's (given at start or fitted by calibration).
    pub fixed_betas: Option<[f32; BETAS_LEN]>,
    pub explicit_mounts: [bool; 3],
    pub resampler: ResamplerState,
    pub feature_history: Option<DevicePoses>,
    /// Ticks ready for the model and not yet in a batch, oldest first.
    pub queue: Vec<([f32; FEATURE_LEN], TickMeta)>,
    pub lstm: LstmState,
    pub betas: [f32; BETAS_LEN],
    pub accepted_frames: u64,
    pub last_frame: Option<ValidFrame>,
    /// The smoothing filter's memory of the last pose sent (with `output.smoothing`).
    pub smoothing: Option<Filtered>,
}

impl SessionState {
    /// Index of the first pose a session restored from this state sends.
    pub fn next_tick(&self) -> u64 {
        self.queue
            .first()
            .map_or(self.resampler.next_index, |(_, meta)| meta.index)
    }
}

impl Session {
    /// The session's state; `None` while its LSTM state is lent to a model call (take a
    /// snapshot between calls, so that the state matches the ticks still queued).
    pub fn snapshot(&self) -> Option<SessionState> {
        if self.state.h.len() != self.state_len {
            return None;
        }
        Some(SessionState {
            scenario: self.scenario,
            mounts: self.config.input.mounts,
            fixed_betas: self.config.fixed_betas,
            explicit_mounts: self.explicit_mounts,
            resampler: self.resampler.state(),
            feature_history: self.features.history(),
            queue: self.queue.iter().map(|q| (q.features, q.meta)).collect(),
            lstm: self.state.clone(),
            betas: self.betas,
            accepted_frames: self.accepted_frames,
            last_frame: self.last_frame,
            smoothing: self.smoother.and_then(|s| s.state),
        })
    }

    /// The session `state` was taken from, continuing exactly: `config` is the one the session
    /// was started with (its mounts and fixed betas are replaced by the state's).
    pub fn restore(
        mut config: SessionConfig,
        state_len: usize,
        state: SessionState,
    ) -> Result<Session, SessionError> {
        for actual in [state.lstm.h.len(), state.lstm.c.len()] {
            if actual != state_len {
                return Err(SessionError::StateShape {
                    expected: state_len,
                    actual,
                });
            }
        }
        if let (ScenarioChoice::Fixed(fixed), Some(held)) = (config.scenario, state.scenario) {
            if fixed != held {
                return Err(SessionError::Snapshot("scenario"));
            }
        }
        check_finite(&state)?;
        let smoother = match (config.output.smoothing, state.smoothing) {
            (None, Some(_)) => return Err(SessionError::Snapshot("smoothing")),
            (None, None) => None,
            (Some(smoothing), filtered) => Some(Smoother {
                smoothing,
                state: filtered,
            }),
        };
        config.input.mounts = state.mounts;
        config.fixed_betas = state.fixed_betas;
        Ok(Session {
            resampler: Resampler::restored(config.max_gap_s, &state.resampler),
            features: FeatureBuilder::restored(state.feature_history),
            queue: state
                .queue
                .into_iter()
                .map(|(features, meta)| QueuedTick { features, meta })
                .collect(),
            state: state.lstm,
            state_len,
            betas: state.betas,
            accepted_frames: state.accepted_frames,
            last_frame: state.last_frame,
            explicit_mounts: state.explicit_mounts,
            smoother,
            scenario: state.scenario,
            config,
        })
    }
}

fn check_finite(state: &SessionState) -> Result<(), SessionError> {
    let check = |field: &'static str, values: &[f64]| match values.iter().all(|v| v.is_finite()) {
        true => Ok(()),
        false => Err(SessionError::Snapshot(field)),
    };
    let f32s = |v: &[f32]| v.iter().map(|&x| f64::from(x)).collect::<Vec<_>>();
    let (tracked, imu, heading) = state.mounts.to_raw();
    let mut mounts = Vec::new();
    for offset in tracked {
        mounts.extend(
            vec3(offset.translation)
                .into_iter()
                .chain(quat(offset.rotation)),
        );
    }
    imu.iter()
        .chain(&heading)
        .for_each(|&q| mounts.extend(quat(q)));
    check("mounts", &mounts)?;
    check("fixed_betas", &f32s(&state.fixed_betas.unwrap_or_default()))?;
    check("betas", &f32s(&state.betas))?;
    check("lstm", &f32s(&state.lstm.h))?;
    check("lstm", &f32s(&state.lstm.c))?;
    let r = &state.resampler;
    check("resampler", &[r.grid_origin_s])?;
    if let Some((time_s, _, poses)) = &r.newest {
        check("resampler", &[*time_s])?;
        check("resampler", &device_poses(poses))?;
    }
    if let Some(poses) = &state.feature_history {
        check("feature_history", &device_poses(poses))?;
    }
    for (features, meta) in &state.queue {
        let mut values = f32s(features);
        values.push(meta.time_s);
        values.extend(vec3(meta.head_position));
        check("queue", &values)?;
    }
    if let Some(frame) = &state.last_frame {
        check("last_frame", &valid_frame(frame))?;
    }
    Ok(())
}

/// Values per [`WorldPose`] or [`ImuReading`] in the flat forms below.
pub const POSE_VALUES: usize = 7;
/// Values in [`device_poses`]: three tracked poses, then three IMU readings.
pub const DEVICE_POSES_VALUES: usize = 6 * POSE_VALUES;

fn vec3(v: DVec3) -> [f64; 3] {
    v.to_array()
}

fn quat(q: DQuat) -> [f64; 4] {
    q.to_array()
}

/// Position then rotation (x, y, z, w).
pub fn world_pose(p: &WorldPose) -> [f64; POSE_VALUES] {
    let [x, y, z] = vec3(p.position);
    let [qx, qy, qz, qw] = quat(p.rotation);
    [x, y, z, qx, qy, qz, qw]
}

pub fn world_pose_from(v: &[f64; POSE_VALUES]) -> WorldPose {
    WorldPose {
        position: DVec3::new(v[0], v[1], v[2]),
        rotation: DQuat::from_xyzw(v[3], v[4], v[5], v[6]),
    }
}

/// Rotation (x, y, z, w) then acceleration.
pub fn imu_reading(r: &ImuReading) -> [f64; POSE_VALUES] {
    let [qx, qy, qz, qw] = quat(r.rotation);
    let [x, y, z] = vec3(r.acceleration);
    [qx, qy, qz, qw, x, y, z]
}

pub fn imu_reading_from(v: &[f64; POSE_VALUES]) -> ImuReading {
    ImuReading {
        rotation: DQuat::from_xyzw(v[0], v[1], v[2], v[3]),
        acceleration: DVec3::new(v[4], v[5], v[6]),
    }
}

pub fn device_poses(p: &DevicePoses) -> Vec<f64> {
    [p.head, p.left_hand, p.right_hand]
        .iter()
        .map(world_pose)
        .chain([p.left_leg, p.right_leg, p.pelvis].iter().map(imu_reading))
        .flatten()
        .collect()
}

/// `None` unless `v` holds exactly [`DEVICE_POSES_VALUES`].
pub fn device_poses_from(v: &[f64]) -> Option<DevicePoses> {
    let chunk = |i: usize| -> Option<&[f64; POSE_VALUES]> {
        v.get(i * POSE_VALUES..(i + 1) * POSE_VALUES)?
            .try_into()
            .ok()
    };
    (v.len() == DEVICE_POSES_VALUES).then_some(())?;
    Some(DevicePoses {
        head: world_pose_from(chunk(0)?),
        left_hand: world_pose_from(chunk(1)?),
        right_hand: world_pose_from(chunk(2)?),
        left_leg: imu_reading_from(chunk(3)?),
        right_leg: imu_reading_from(chunk(4)?),
        pelvis: imu_reading_from(chunk(5)?),
    })
}

/// Every value of a validated frame (absent parts contribute none), for the finiteness check.
fn valid_frame(f: &ValidFrame) -> Vec<f64> {
    let mut values = vec![f.time_s()];
    values.extend(world_pose(&f.head()));
    for hand in [f.left_hand(), f.right_hand()].iter().flatten() {
        values.extend(world_pose(hand));
    }
    for imu in [f.left_leg(), f.right_leg(), f.pelvis()].iter().flatten() {
        values.extend(imu_reading(imu));
    }
    values
}

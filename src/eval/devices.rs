//! Device-level evaluation: each held-out clip's head and hand joints rendered as the poses a
//! headset and controllers would report under a device profile, streamed as raw frames through
//! a session read with some (maybe another) profile, and scored. Shows what a profile recovers
//! and what sending device poses as joints costs (docs/models.md).

use glam::{DQuat, DVec3};
use serde::Serialize;

use super::{average, clip_metrics, EvalClip, EvalError, Metrics, Motion, HAND_JOINTS};
use crate::body::{BodyModel, HEAD_JOINT, NUM_JOINTS};
use crate::convention::{AccelerationInput, Convention};
use crate::device_profile::{ControllerPose, DeviceProfile, DeviceSetup};
use crate::features::{Scenario, ACCELERATIONS, FEATURE_LEN, GLOBAL_ROTATIONS, POSITIONS};
use crate::frame::{Device, Frame, ImuSample, TrackedPose, WorldPose};
use crate::kinematics::POSE6D_LEN;
use crate::model::ModelWorker;
use crate::mounts::MountOffsets;
use crate::replay::replay_frames;
use crate::rotation::{quat_from_mat, sixd_to_mat_f32};
use crate::session::{OutputSelection, ScenarioChoice, SessionConfig};

/// One row of the device table: what the client sent, and how the server read it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeviceCase {
    pub sent: DeviceSetup,
    pub read_as: DeviceSetup,
}

impl DeviceCase {
    pub fn label(&self) -> String {
        let name = |s: &DeviceSetup| match s.profile {
            DeviceProfile::Joints => "joints".to_owned(),
            p => format!("{} {}", p.name(), s.controller_pose.name()),
        };
        format!("{} read as {}", name(&self.sent), name(&self.read_as))
    }

    /// The table docs/models.md reports: joints (the baseline), OpenXR grip poses and Index aim
    /// poses, each read without and with their profile.
    pub fn standard() -> Vec<DeviceCase> {
        let setup = |profile, pose| DeviceSetup::new(profile, pose, None).expect("built-in");
        let joints = DeviceSetup::default();
        let grip = setup(DeviceProfile::OpenXrGrip, ControllerPose::Grip);
        let aim = setup(DeviceProfile::ValveIndex, ControllerPose::Aim);
        vec![
            DeviceCase {
                sent: joints,
                read_as: joints,
            },
            DeviceCase {
                sent: grip,
                read_as: joints,
            },
            DeviceCase {
                sent: grip,
                read_as: grip,
            },
            DeviceCase {
                sent: aim,
                read_as: joints,
            },
            DeviceCase {
                sent: aim,
                read_as: aim,
            },
        ]
    }
}

/// The clip-averaged errors of one case in one scenario.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DeviceReport {
    pub case: String,
    pub scenario: Scenario,
    /// The paper's metrics (head-aligned positions).
    pub metrics: Metrics,
    /// Mean joint position error without the head alignment: where a client's avatar is.
    pub world_mpjpe_cm: f64,
    /// The same for the wrists.
    pub world_hand_pe_cm: f64,
    /// Mean angle between the predicted and the true head joint rotation, degrees.
    pub head_rotation_deg: f64,
}

/// The raw frames a client of `setup` would send for `clip` (z-up world, 60 Hz, world-linear
/// IMU accelerations), head and hands rendered from the clip's joint inputs.
pub fn device_frames(clip: &EvalClip, setup: &DeviceSetup) -> Vec<Frame> {
    let mounts = setup.apply(&MountOffsets::default(), Convention::ZUp, 1.0);
    let fps = f64::from(crate::model::FRAME_RATE_HZ);
    clip.features
        .chunks_exact(FEATURE_LEN)
        .enumerate()
        .map(|(t, f)| {
            let rotation = |part: usize| {
                let start = GLOBAL_ROTATIONS.start + part * 6;
                quat_from_mat(&sixd_to_mat_f32(&f[start..start + 6]))
            };
            let position = |part: usize| {
                let p = &f[POSITIONS.start + part * 3..POSITIONS.start + part * 3 + 3];
                DVec3::new(p[0].into(), p[1].into(), p[2].into())
            };
            let tracked = |part: usize, device: Device| {
                let joint = WorldPose {
                    position: position(part),
                    rotation: rotation(part),
                };
                let reported = mounts.tracked(device).device_pose(joint);
                Some(TrackedPose {
                    position: reported.position.as_vec3().to_array(),
                    orientation: quat_f32(reported.rotation),
                    tracked: true,
                })
            };
            let imu = |part: usize| {
                let a = &f[ACCELERATIONS.start + (part - 3) * 3..][..3];
                Some(ImuSample {
                    orientation: quat_f32(rotation(part)),
                    acceleration: [a[0], a[1], a[2]],
                })
            };
            Frame {
                time_s: t as f64 / fps,
                seq: Some(t as u64),
                head: tracked(0, Device::Head),
                left_hand: tracked(1, Device::LeftHand),
                right_hand: tracked(2, Device::RightHand),
                left_leg_imu: imu(3),
                right_leg_imu: imu(4),
                pelvis_imu: imu(5),
            }
        })
        .collect()
}

fn quat_f32(q: DQuat) -> [f32; 4] {
    [q.x as f32, q.y as f32, q.z as f32, q.w as f32]
}

/// Scores every clip of `clips` for one case and scenario, each clip counting once.
pub fn evaluate_devices(
    worker: &mut ModelWorker,
    body: &BodyModel,
    clips: &[EvalClip],
    case: &DeviceCase,
    scenario: Scenario,
) -> Result<DeviceReport, EvalError> {
    let (mut per_clip, mut world, mut world_hand, mut head) = (Vec::new(), 0.0, 0.0, 0.0);
    for clip in clips {
        let frames = device_frames(clip, &case.sent);
        let mut config = SessionConfig {
            scenario: ScenarioChoice::Fixed(scenario),
            devices: case.read_as,
            output: OutputSelection::everything_in_model_world(),
            ..SessionConfig::default()
        };
        config.input.convention = Convention::ZUp;
        config.input.acceleration = AccelerationInput::WorldLinear;
        let replayed =
            replay_frames(worker, body, config, &frames).map_err(|source| EvalError::Replay {
                clip: clip.label.clone(),
                source,
            })?;
        if let Some(rejected) = replayed.rejected.first() {
            return Err(EvalError::Replay {
                clip: clip.label.clone(),
                source: crate::replay::ReplayError::Session(rejected.error.clone()),
            });
        }
        let mut pose6d = Vec::with_capacity(clip.frames() * POSE6D_LEN);
        let mut joints = Vec::with_capacity(clip.frames());
        let mut head_error = 0.0;
        for (out, f) in replayed
            .poses
            .iter()
            .zip(clip.features.chunks_exact(FEATURE_LEN))
        {
            pose6d.extend(out.pose.pose6d.iter().flatten());
            joints.push(out.pose.joints.map(|j| DVec3::from_array(j.map(f64::from))));
            let [x, y, z, w] = out.pose.global_quats[HEAD_JOINT].map(f64::from);
            let truth = quat_from_mat(&sixd_to_mat_f32(&f[GLOBAL_ROTATIONS.start..][..6]));
            head_error += DQuat::from_xyzw(x, y, z, w)
                .angle_between(truth)
                .to_degrees();
        }
        if joints.len() != clip.frames() {
            return Err(EvalError::TickCount {
                clip: clip.label.clone(),
                frames: clip.frames(),
                ticks: joints.len(),
            });
        }
        let predicted = Motion {
            local_pose6d: &pose6d,
            joints: &joints,
        };
        per_clip.push(clip_metrics(predicted, clip.truth()));
        let mean_error = |set: &[usize]| {
            let sum: f64 = joints
                .iter()
                .zip(&clip.joints)
                .map(|(p, t)| set.iter().map(|&j| (p[j] - t[j]).length()).sum::<f64>())
                .sum();
            100.0 * sum / (joints.len() * set.len()) as f64
        };
        let all: Vec<usize> = (0..NUM_JOINTS).collect();
        world += mean_error(&all);
        world_hand += mean_error(&HAND_JOINTS);
        head += head_error / joints.len() as f64;
    }
    let n = clips.len().max(1) as f64;
    Ok(DeviceReport {
        case: case.label(),
        scenario,
        metrics: average(&per_clip),
        world_mpjpe_cm: world / n,
        world_hand_pe_cm: world_hand / n,
        head_rotation_deg: head / n,
    })
}

/// The reports as a fixed-width table, one row per case and scenario.
pub fn device_table(reports: &[DeviceReport]) -> String {
    let mut out = format!(
        "{:<44}{:<10}{:>8}{:>8}{:>8}{:>10}{:>10}{:>10}\n",
        "sent / read as", "scenario", "MPJRE", "MPJPE", "H-PE", "world-PE", "world-H", "head-rot"
    );
    for r in reports {
        out += &format!(
            "{:<44}{:<10}{:>8.2}{:>8.2}{:>8.2}{:>10.2}{:>10.2}{:>10.2}\n",
            r.case,
            r.scenario.name(),
            r.metrics.mpjre_deg,
            r.metrics.mpjpe_cm,
            r.metrics.hand_pe_cm,
            r.world_mpjpe_cm,
            r.world_hand_pe_cm,
            r.head_rotation_deg
        );
    }
    out
}

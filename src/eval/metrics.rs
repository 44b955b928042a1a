//! The paper's accuracy metrics for one clip, computed as the official test.py / utils/metrics.py
//! and tools/model/evaluate.py do: head-aligned joints, axis-angle rotation error of joints
//! 1..21, 60 Hz velocities and jerk; clips are averaged with equal weight.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::body::{HEAD_JOINT, NUM_JOINTS};
use crate::kinematics::POSE6D_LEN;
use crate::model::FRAME_RATE_HZ;
use crate::rotation::{quat_from_mat, sixd_to_mat_f32};

/// Joints of the upper-body error (the official `upper_index`).
pub const UPPER_JOINTS: [usize; 13] = [3, 6, 9, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21];
/// Joints of the lower-body error (the official `lower_index`).
pub const LOWER_JOINTS: [usize; 9] = [0, 1, 2, 4, 5, 7, 8, 10, 11];
/// The wrists, for the hand error.
pub const HAND_JOINTS: [usize; 2] = [20, 21];
/// Jitter needs four frames; shorter clips cannot be scored.
pub const MIN_FRAMES: usize = 4;

/// One clip's (or the clip average's) errors in the units of the paper's tables. Serialised
/// under evaluate.py's names so the two tools' JSON compare key by key.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Mean absolute axis-angle difference over joints 1..21, degrees.
    #[serde(rename = "MPJRE")]
    pub mpjre_deg: f64,
    /// Mean joint position error, cm.
    #[serde(rename = "MPJPE")]
    pub mpjpe_cm: f64,
    /// Mean joint velocity error, cm/s.
    #[serde(rename = "MPJVE")]
    pub mpjve_cm_s: f64,
    /// Mean jerk magnitude of the prediction, 10^2 m/s^3.
    #[serde(rename = "Jitter")]
    pub jitter: f64,
    /// The same for the ground truth: how much of the jitter the motion itself has.
    #[serde(rename = "GT-Jitter")]
    pub gt_jitter: f64,
    #[serde(rename = "H-PE")]
    pub hand_pe_cm: f64,
    #[serde(rename = "U-PE")]
    pub upper_pe_cm: f64,
    #[serde(rename = "L-PE")]
    pub lower_pe_cm: f64,
    #[serde(rename = "R-PE")]
    pub root_pe_cm: f64,
}

impl Metrics {
    /// (name, value) in table order, names as evaluate.py prints them.
    pub fn named(&self) -> [(&'static str, f64); 9] {
        [
            ("MPJRE", self.mpjre_deg),
            ("MPJPE", self.mpjpe_cm),
            ("MPJVE", self.mpjve_cm_s),
            ("Jitter", self.jitter),
            ("GT-Jitter", self.gt_jitter),
            ("H-PE", self.hand_pe_cm),
            ("U-PE", self.upper_pe_cm),
            ("L-PE", self.lower_pe_cm),
            ("R-PE", self.root_pe_cm),
        ]
    }

    fn fields_mut(&mut self) -> [&mut f64; 9] {
        [
            &mut self.mpjre_deg,
            &mut self.mpjpe_cm,
            &mut self.mpjve_cm_s,
            &mut self.jitter,
            &mut self.gt_jitter,
            &mut self.hand_pe_cm,
            &mut self.upper_pe_cm,
            &mut self.lower_pe_cm,
            &mut self.root_pe_cm,
        ]
    }
}

/// One clip's poses, predicted or true: per frame 22 local 6D rotations and 22 joints (metres).
#[derive(Debug, Clone, Copy)]
pub struct Motion<'a> {
    /// `frames * 132` values.
    pub local_pose6d: &'a [f32],
    pub joints: &'a [[DVec3; NUM_JOINTS]],
}

/// The metrics of one clip. Both motions must have the same number of frames, at least
/// `MIN_FRAMES` (the caller checks; this panics otherwise). The prediction is translated per
/// frame so its head joint sits on the true head, as the official evaluation does.
pub fn clip_metrics(predicted: Motion<'_>, truth: Motion<'_>) -> Metrics {
    let frames = truth.joints.len();
    assert!(
        frames >= MIN_FRAMES
            && predicted.joints.len() == frames
            && predicted.local_pose6d.len() == frames * POSE6D_LEN
            && truth.local_pose6d.len() == frames * POSE6D_LEN,
        "clip_metrics needs two motions of the same length, at least {MIN_FRAMES} frames"
    );
    let aligned: Vec<[DVec3; NUM_JOINTS]> = predicted
        .joints
        .iter()
        .zip(truth.joints)
        .map(|(p, t)| {
            let shift = t[HEAD_JOINT] - p[HEAD_JOINT];
            p.map(|j| j + shift)
        })
        .collect();
    let errors: Vec<[f64; NUM_JOINTS]> = aligned
        .iter()
        .zip(truth.joints)
        .map(|(p, t)| std::array::from_fn(|j| (p[j] - t[j]).length()))
        .collect();
    let joint_mean = |joints: &[usize]| {
        let sum: f64 = errors
            .iter()
            .map(|e| joints.iter().map(|&j| e[j]).sum::<f64>())
            .sum();
        sum / (frames * joints.len()) as f64
    };
    let all: Vec<usize> = (0..NUM_JOINTS).collect();
    let fps = f64::from(FRAME_RATE_HZ);
    let velocity_error = mean_over_windows(&aligned, truth.joints, 2, |w| {
        (w.predicted[1] - w.predicted[0] - (w.truth[1] - w.truth[0])) * fps
    });
    let jerk = |p: &[DVec3]| (p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0]) * fps.powi(3);
    let jitter = mean_over_windows(&aligned, truth.joints, 4, |w| jerk(&w.predicted));
    let gt_jitter = mean_over_windows(&aligned, truth.joints, 4, |w| jerk(&w.truth));
    Metrics {
        mpjre_deg: rotation_error(predicted.local_pose6d, truth.local_pose6d).to_degrees(),
        mpjpe_cm: joint_mean(&all) * 100.0,
        mpjve_cm_s: velocity_error * 100.0,
        // 10^2 m/s^3, the unit of the paper's jitter columns.
        jitter: jitter / 100.0,
        gt_jitter: gt_jitter / 100.0,
        hand_pe_cm: joint_mean(&HAND_JOINTS) * 100.0,
        upper_pe_cm: joint_mean(&UPPER_JOINTS) * 100.0,
        lower_pe_cm: joint_mean(&LOWER_JOINTS) * 100.0,
        root_pe_cm: joint_mean(&[0]) * 100.0,
    }
}

/// The official aggregate: every clip counts once, whatever its length.
pub fn average(clips: &[Metrics]) -> Metrics {
    let mut mean = Metrics::default();
    for clip in clips {
        let mut values = *clip;
        for (sum, value) in mean.fields_mut().into_iter().zip(values.fields_mut()) {
            *sum += *value;
        }
    }
    let n = clips.len().max(1) as f64;
    for value in mean.fields_mut() {
        *value /= n;
    }
    mean
}

/// One joint's positions over `len` consecutive frames, predicted and true.
struct Window {
    predicted: [DVec3; 4],
    truth: [DVec3; 4],
}

/// Mean norm of `f` over every joint and every window of `len` (2 or 4) consecutive frames.
fn mean_over_windows(
    predicted: &[[DVec3; NUM_JOINTS]],
    truth: &[[DVec3; NUM_JOINTS]],
    len: usize,
    f: impl Fn(&Window) -> DVec3,
) -> f64 {
    let windows = predicted.len() + 1 - len;
    let mut sum = 0.0;
    for start in 0..windows {
        for joint in 0..NUM_JOINTS {
            let mut w = Window {
                predicted: [DVec3::ZERO; 4],
                truth: [DVec3::ZERO; 4],
            };
            for k in 0..len {
                w.predicted[k] = predicted[start + k][joint];
                w.truth[k] = truth[start + k][joint];
            }
            sum += f(&w).length();
        }
    }
    sum / (windows * NUM_JOINTS) as f64
}

/// Mean |difference| of the axis-angle components of joints 1..21 (the root's orientation is
/// left out, as in test.py), each difference wrapped into [-pi, pi); radians.
fn rotation_error(predicted: &[f32], truth: &[f32]) -> f64 {
    let mut sum = 0.0;
    let mut count = 0usize;
    for (p, t) in predicted
        .chunks_exact(POSE6D_LEN)
        .zip(truth.chunks_exact(POSE6D_LEN))
    {
        for joint in 1..NUM_JOINTS {
            let range = joint * 6..joint * 6 + 6;
            let (p, t) = (axis_angle(&p[range.clone()]), axis_angle(&t[range]));
            for (a, b) in t.to_array().into_iter().zip(p.to_array()) {
                sum += wrap_angle(a - b).abs();
                count += 1;
            }
        }
    }
    sum / count as f64
}

/// Axis-angle vector (angle in [0, pi]) of a 6D rotation after Gram-Schmidt, as scipy's
/// `as_rotvec` gives it for the orthonormalised matrix.
pub fn axis_angle(sixd: &[f32]) -> DVec3 {
    let q = quat_from_mat(&sixd_to_mat_f32(sixd));
    let v = DVec3::new(q.x, q.y, q.z);
    let s = v.length();
    if s < 1e-12 {
        // Small angles: angle / sin(angle / 2) -> 2 / w.
        return v * (2.0 / q.w);
    }
    v * (2.0 * s.atan2(q.w) / s)
}

fn wrap_angle(d: f64) -> f64 {
    use std::f64::consts::PI;
    (d + PI).rem_euclid(2.0 * PI) - PI
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::mat_to_6d;
    use glam::DMat3;

    fn sixd(m: &DMat3) -> Vec<f32> {
        mat_to_6d(m).iter().map(|&v| v as f32).collect()
    }

    #[test]
    fn axis_angle_matches_the_rotation() {
        let axis = DVec3::new(0.3, -0.5, 0.8).normalize();
        for angle in [1e-9, 0.2, 2.0, 3.1] {
            let got = axis_angle(&sixd(&DMat3::from_axis_angle(axis, angle)));
            assert!((got - axis * angle).length() < 1e-6, "{angle}: {got}");
        }
    }

    #[test]
    fn angle_differences_wrap_to_the_short_way() {
        use std::f64::consts::PI;
        assert!((wrap_angle(2.0 * PI - 0.1) + 0.1).abs() < 1e-12);
        assert!((wrap_angle(-2.0 * PI + 0.1) - 0.1).abs() < 1e-12);
        assert!((wrap_angle(0.3) - 0.3).abs() < 1e-12);
    }

    /// A clip where every joint stands still at its index, with identity rotations.
    fn still(frames: usize) -> (Vec<f32>, Vec<[DVec3; NUM_JOINTS]>) {
        let pose = sixd(&DMat3::IDENTITY).repeat(NUM_JOINTS * frames);
        let joints = vec![std::array::from_fn(|j| DVec3::new(j as f64, 0.0, 0.0)); frames];
        (pose, joints)
    }

    #[test]
    fn a_translated_prediction_has_no_error() {
        let (pose, truth_joints) = still(6);
        let shifted: Vec<_> = truth_joints
            .iter()
            .enumerate()
            .map(|(t, f)| f.map(|j| j + DVec3::new(0.0, t as f64, 1.0)))
            .collect();
        let truth = Motion {
            local_pose6d: &pose,
            joints: &truth_joints,
        };
        let predicted = Motion {
            local_pose6d: &pose,
            joints: &shifted,
        };
        let m = clip_metrics(predicted, truth);
        for (name, value) in m.named() {
            assert!(value.abs() < 1e-9, "{name} = {value}");
        }
    }

    #[test]
    fn known_errors_come_out_in_table_units() {
        let frames = 5;
        let (truth_pose, truth_joints) = still(frames);
        // Wrist 20 is 3 cm off in the last frame; joint 4 turned by 0.1 rad about x throughout.
        let mut joints = truth_joints.clone();
        joints[frames - 1][20] += DVec3::new(0.0, 0.03, 0.0);
        let mut pose = truth_pose.clone();
        for t in 0..frames {
            let r = sixd(&DMat3::from_rotation_x(0.1));
            pose[t * POSE6D_LEN + 24..t * POSE6D_LEN + 30].copy_from_slice(&r);
        }
        let m = clip_metrics(
            Motion {
                local_pose6d: &pose,
                joints: &joints,
            },
            Motion {
                local_pose6d: &truth_pose,
                joints: &truth_joints,
            },
        );
        let close = |a: f64, b: f64| (a - b).abs() < 1e-6 * b.abs().max(1.0);
        // One joint-frame of 110 is 3 cm off.
        assert!(close(m.mpjpe_cm, 3.0 / 110.0), "{m:?}");
        assert!(close(m.hand_pe_cm, 3.0 / 10.0), "{m:?}");
        assert!(close(m.upper_pe_cm, 3.0 / 65.0), "{m:?}");
        assert_eq!(m.lower_pe_cm, 0.0);
        // One of 4 x 22 velocities is 0.03 m x 60 Hz off.
        assert!(close(m.mpjve_cm_s, 180.0 / 88.0), "{m:?}");
        // One component of 21 x 3 per frame is 0.1 rad off.
        assert!(close(m.mpjre_deg, 0.1f64.to_degrees() / 63.0), "{m:?}");
        // Only the last of the 2 jerk windows holds the jump (with coefficient 1): 0.03 m x
        // 60^3 over 2 windows x 22 joints, in 10^2 m/s^3.
        assert!(close(m.jitter, 0.03 * 216_000.0 / 44.0 / 100.0), "{m:?}");
        assert_eq!(m.gt_jitter, 0.0);
    }

    #[test]
    fn clips_are_averaged_with_equal_weight() {
        let a = Metrics {
            mpjpe_cm: 2.0,
            jitter: 1.0,
            ..Metrics::default()
        };
        let b = Metrics {
            mpjpe_cm: 4.0,
            root_pe_cm: 6.0,
            ..Metrics::default()
        };
        let mean = average(&[a, b]);
        assert_eq!(
            (mean.mpjpe_cm, mean.jitter, mean.root_pe_cm),
            (3.0, 0.5, 3.0)
        );
    }
}

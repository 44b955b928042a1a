//! A built-in motion for `hmdposer client --demo`: a standing user (OpenXR convention) who
//! sways, looks around and swings both controllers, so the loop can be shown without a
//! recording.

use std::f64::consts::TAU;

use crate::frame::{Frame, TrackedPose};

/// Quaternion [x, y, z, w] for `angle` radians about the unit `axis`.
fn axis_angle(axis: [f64; 3], angle: f64) -> [f32; 4] {
    let (s, c) = (angle / 2.0).sin_cos();
    [axis[0] * s, axis[1] * s, axis[2] * s, c].map(|v| v as f32)
}

fn device(position: [f64; 3], orientation: [f32; 4]) -> TrackedPose {
    TrackedPose {
        position: position.map(|v| v as f32),
        orientation,
        tracked: true,
    }
}

/// `seconds` of motion sampled at `rate_hz`, times from 0, sequence numbers from 0.
pub fn demo_frames(seconds: f64, rate_hz: f64) -> Vec<Frame> {
    let count = (seconds * rate_hz).round().max(0.0) as u64;
    (0..count)
        .map(|seq| {
            let t = seq as f64 / rate_hz;
            // Slow sway (0.25 Hz), head turns (0.2 Hz), arm swing (0.5 Hz): smooth and within
            // a plausible standing range.
            let sway = 0.05 * (TAU * 0.25 * t).sin();
            let yaw = 0.5 * (TAU * 0.2 * t).sin();
            let swing = (TAU * 0.5 * t).sin();
            let head = device(
                [sway, 1.62 + 0.01 * (TAU * 0.5 * t).sin(), 0.0],
                axis_angle([0.0, 1.0, 0.0], yaw),
            );
            let hand = |side: f64, phase: f64| {
                device(
                    [sway + 0.25 * side, 1.0 + 0.1 * phase, -0.25 - 0.15 * phase],
                    axis_angle([1.0, 0.0, 0.0], -0.6 * phase),
                )
            };
            Frame {
                time_s: t,
                seq: Some(seq),
                head: Some(head),
                left_hand: Some(hand(-1.0, swing)),
                right_hand: Some(hand(1.0, -swing)),
                left_leg_imu: None,
                right_leg_imu: None,
                pelvis_imu: None,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn demo_is_smooth_and_timed() {
        let frames = demo_frames(2.0, 90.0);
        assert_eq!(frames.len(), 180);
        assert_eq!(frames[90].time_s, 1.0);
        for pair in frames.windows(2) {
            let (a, b) = (pair[0].right_hand.unwrap(), pair[1].right_hand.unwrap());
            let step: f32 = (0..3)
                .map(|i| (b.position[i] - a.position[i]).powi(2))
                .sum::<f32>()
                .sqrt();
            // At 90 Hz the hands never jump more than a few centimetres.
            assert!(step < 0.02, "hand moved {step} m in one frame");
            let q = pair[1].head.unwrap().orientation;
            let norm = q.iter().map(|v| v * v).sum::<f32>().sqrt();
            assert!((norm - 1.0).abs() < 1e-6);
        }
    }
}

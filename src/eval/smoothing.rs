//! What output smoothing trades (`hmdposer eval --smoothing`): each One Euro setting applied to
//! the same predictions, scored for jitter and velocity error against accuracy, with the lag
//! it adds (the delay that best aligns the smoothed joints with the raw ones).

use glam::{DMat3, DQuat, DVec3};
use serde::Serialize;

use super::{predict_outputs, EvalClip, EvalError, Metrics, Motion};
use crate::body::{BodyModel, NUM_JOINTS};
use crate::convention::Convention;
use crate::features::{head_position, Scenario, FEATURE_LEN};
use crate::kinematics::POSE6D_LEN;
use crate::model::ModelWorker;
use crate::pose::{Pose, PoseOptions};
use crate::rotation::mat_to_6d;
use crate::smoothing::{Smoother, Smoothing};

/// Longest delay searched for the added lag, in 60 Hz frames (0.5 s).
const MAX_LAG_FRAMES: usize = 30;

/// One setting's clip-averaged metrics and added lag.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SmoothingReport {
    pub scenario: Scenario,
    /// None: the raw predictions.
    pub min_cutoff_hz: Option<f64>,
    pub beta: Option<f64>,
    pub metrics: Metrics,
    /// Mean over clips of the delay, ms, at which the smoothed joints best match the raw ones.
    pub lag_ms: f64,
}

/// The raw predictions (first report) and each setting's, for every clip in `scenario`.
pub fn evaluate_smoothing(
    worker: &mut ModelWorker,
    body: &BodyModel,
    clips: &[EvalClip],
    scenario: Scenario,
    settings: &[Smoothing],
) -> Result<Vec<SmoothingReport>, EvalError> {
    let mut per_setting: Vec<(Vec<Metrics>, Vec<f64>)> =
        vec![Default::default(); settings.len() + 1];
    for clip in clips {
        super::check_clip(clip)?;
        let outputs = predict_outputs(worker, body, clip, scenario)?;
        let head = |t: usize| head_position(&clip.features[t * FEATURE_LEN..]);
        let mut raw_joints = Vec::new();
        for (index, setting) in std::iter::once(None)
            .chain(settings.iter().map(Some))
            .enumerate()
        {
            let mut smoother = setting.map(|&s| Smoother::new(s));
            let mut pose6d = Vec::with_capacity(outputs.len() * POSE6D_LEN);
            let mut joints = Vec::with_capacity(outputs.len());
            for (t, (out6d, betas)) in outputs.iter().enumerate() {
                let time_s = t as f64 / 60.0;
                let pose = Pose::from_model_output_in(
                    body,
                    out6d,
                    betas,
                    Some(head(t)),
                    PoseOptions::in_convention(Convention::ZUp),
                    smoother.as_mut().map(|s| (s, time_s)),
                )?;
                for q in pose.local_quats {
                    let m = DMat3::from_quat(DQuat::from_array(q.map(f64::from)));
                    pose6d.extend(mat_to_6d(&m).map(|v| v as f32));
                }
                joints.push(pose.joints.map(|j| DVec3::from_array(j.map(f64::from))));
            }
            if index == 0 {
                raw_joints = joints.clone();
            }
            let predicted = Motion {
                local_pose6d: &pose6d,
                joints: &joints,
            };
            let (metrics, lags) = &mut per_setting[index];
            metrics.push(super::clip_metrics(predicted, clip.truth()));
            lags.push(lag_frames(&joints, &raw_joints) * 1000.0 / 60.0);
        }
    }
    let settings = std::iter::once(None).chain(settings.iter().copied().map(Some));
    Ok(per_setting
        .into_iter()
        .zip(settings)
        .map(|((metrics, lags), setting)| SmoothingReport {
            scenario,
            min_cutoff_hz: setting.map(|s| s.min_cutoff_hz),
            beta: setting.map(|s| s.beta),
            metrics: super::average(&metrics),
            lag_ms: lags.iter().sum::<f64>() / lags.len().max(1) as f64,
        })
        .collect())
}

/// The delay in frames (sub-frame, by a parabola through the best three) at which `smoothed`
/// best matches `raw` delayed: the mean joint distance between `smoothed[t]` and
/// `raw[t - d]`, minimised over d in 0..=30. Joint positions are head-anchored in both, so
/// only the body's own motion counts.
pub fn lag_frames(smoothed: &[[DVec3; NUM_JOINTS]], raw: &[[DVec3; NUM_JOINTS]]) -> f64 {
    let frames = smoothed.len().min(raw.len());
    let max = MAX_LAG_FRAMES.min(frames.saturating_sub(2));
    let cost = |d: usize| {
        let pairs = smoothed[d..frames].iter().zip(&raw[..frames - d]);
        let sum: f64 = pairs
            .map(|(s, r)| {
                s.iter()
                    .zip(r)
                    .map(|(a, b)| (*a - *b).length())
                    .sum::<f64>()
            })
            .sum();
        sum / (frames - d) as f64
    };
    let costs: Vec<f64> = (0..=max).map(cost).collect();
    let best = (0..costs.len())
        .min_by(|&a, &b| costs[a].total_cmp(&costs[b]))
        .unwrap_or(0);
    if best == 0 || best == costs.len() - 1 {
        return best as f64;
    }
    let (l, c, r) = (costs[best - 1], costs[best], costs[best + 1]);
    let curvature = l - 2.0 * c + r;
    match curvature > 0.0 {
        true => best as f64 + 0.5 * (l - r) / curvature,
        false => best as f64,
    }
}

/// The reports as a table: one row per setting and scenario.
pub fn smoothing_table(reports: &[SmoothingReport]) -> String {
    let mut out = format!(
        "{:<10}{:>11}{:>7}{:>9}{:>9}{:>9}{:>9}{:>9}\n",
        "scenario", "min_cutoff", "beta", "MPJPE", "MPJRE", "MPJVE", "Jitter", "lag ms"
    );
    for r in reports {
        let knob = |v: Option<f64>| v.map_or("raw".to_owned(), |v| format!("{v}"));
        let m = &r.metrics;
        out += &format!(
            "{:<10}{:>11}{:>7}{:>9.2}{:>9.2}{:>9.2}{:>9.2}{:>9.1}\n",
            r.scenario.name(),
            knob(r.min_cutoff_hz),
            knob(r.beta).replace("raw", ""),
            m.mpjpe_cm,
            m.mpjre_deg,
            m.mpjve_cm_s,
            m.jitter,
            r.lag_ms
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn moving(shift: f64) -> Vec<[DVec3; NUM_JOINTS]> {
        (0..120)
            .map(|t| {
                let x = ((t as f64 - shift) * 0.1).sin();
                [DVec3::new(x, 0.0, 0.0); NUM_JOINTS]
            })
            .collect()
    }

    #[test]
    fn lag_is_the_delay_that_aligns_the_motions() {
        assert_eq!(lag_frames(&moving(0.0), &moving(0.0)), 0.0);
        let lag = lag_frames(&moving(4.0), &moving(0.0));
        assert!((lag - 4.0).abs() < 0.01, "{lag}");
        let lag = lag_frames(&moving(2.5), &moving(0.0));
        assert!((lag - 2.5).abs() < 0.1, "{lag}");
    }
}

//! `hmdposer-loadtest ramp`: runs of growing session counts, each with fresh sessions, until one
//! misses the real-time criteria; the knee is the last count that met them.

use std::time::Duration;

use serde::Serialize;

use crate::run::{run_load, LoadSpec, RunReport};
use crate::svg::PlotPoint;

/// Pause between steps so the previous step's sessions are gone from the server.
const SETTLE: Duration = Duration::from_secs(1);

#[derive(Debug, Clone)]
pub struct RampSpec {
    /// The load of every step; its `sessions` is replaced by the step's count.
    pub load: LoadSpec,
    pub start: usize,
    pub step: usize,
    pub max: usize,
    pub min_rate_hz: f64,
}

impl RampSpec {
    /// The session counts to try: start, start + step, ... up to max.
    pub fn counts(&self) -> Vec<usize> {
        (self.start..=self.max).step_by(self.step.max(1)).collect()
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct RampStep {
    pub sessions: usize,
    /// Why the step failed the criteria; empty when it met them.
    pub failures: Vec<String>,
    pub report: RunReport,
}

impl RampStep {
    pub fn met(&self) -> bool {
        self.failures.is_empty()
    }

    pub fn plot_point(&self) -> PlotPoint {
        let a = &self.report.aggregate;
        PlotPoint {
            sessions: self.sessions,
            min_rate_hz: a.min_rate_hz,
            mean_rate_hz: a.mean_rate_hz,
            p50_ms: a.latency.map_or(0.0, |l| l.p50_ms),
            p99_ms: a.latency.map_or(0.0, |l| l.p99_ms),
        }
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct RampReport {
    pub min_rate_hz: f64,
    pub budget_ms: f64,
    /// The largest session count whose step met every criterion (None: not even the first).
    pub knee: Option<usize>,
    /// Why the ramp stopped.
    pub stopped: String,
    pub steps: Vec<RampStep>,
}

/// The criteria a step must meet: no refusals, every session at least `min_rate_hz`, merged
/// p99 latency within the budget.
pub fn failures(report: &RunReport, min_rate_hz: f64) -> Vec<String> {
    let a = &report.aggregate;
    let mut failed = Vec::new();
    if a.sessions_refused > 0 {
        failed.push(format!("{} session(s) refused", a.sessions_refused));
    }
    if a.min_rate_hz < min_rate_hz {
        failed.push(format!(
            "slowest session {:.2} Hz < {min_rate_hz} Hz",
            a.min_rate_hz
        ));
    }
    match a.latency {
        Some(l) if l.p99_ms > report.budget_ms => failed.push(format!(
            "p99 {:.2} ms > budget {:.0} ms",
            l.p99_ms, report.budget_ms
        )),
        Some(_) => {}
        None => failed.push("no poses".to_owned()),
    }
    failed
}

/// Runs the steps in order and stops at the first that fails; `progress` hears each step.
pub async fn run_ramp(spec: &RampSpec, mut progress: impl FnMut(&RampStep)) -> RampReport {
    let mut steps: Vec<RampStep> = Vec::new();
    let mut knee = None;
    let mut stopped = format!("reached --max {}", spec.max);
    for (i, sessions) in spec.counts().into_iter().enumerate() {
        if i > 0 {
            tokio::time::sleep(SETTLE).await;
        }
        let load = LoadSpec {
            sessions,
            ..spec.load.clone()
        };
        let report = run_load(&load).await;
        let step = RampStep {
            sessions,
            failures: failures(&report, spec.min_rate_hz),
            report,
        };
        progress(&step);
        let met = step.met();
        if met {
            knee = Some(sessions);
        } else {
            stopped = format!("{sessions} sessions: {}", step.failures.join("; "));
        }
        steps.push(step);
        if !met {
            break;
        }
    }
    RampReport {
        min_rate_hz: spec.min_rate_hz,
        budget_ms: spec.load.budget.as_secs_f64() * 1e3,
        knee,
        stopped,
        steps,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::Aggregate;
    use crate::stats::LatencySummary;

    fn report(min_rate: f64, p99: f64, refused: usize) -> RunReport {
        RunReport {
            url: "grpc://127.0.0.1:1".into(),
            transport: "grpc",
            sessions: 8,
            sessions_per_stream: 1,
            rate_hz: 90.0,
            duration_s: 5.0,
            budget_ms: 33.0,
            extras: Default::default(),
            server_cpu: None,
            aggregate: Aggregate {
                sessions_refused: refused,
                min_rate_hz: min_rate,
                latency: Some(LatencySummary {
                    count: 10,
                    p99_ms: p99,
                    ..LatencySummary::default()
                }),
                ..Aggregate::default()
            },
            per_session: vec![],
        }
    }

    #[test]
    fn criteria() {
        assert!(failures(&report(59.9, 20.0, 0), 59.5).is_empty());
        assert_eq!(failures(&report(59.0, 20.0, 0), 59.5).len(), 1);
        assert_eq!(failures(&report(59.9, 40.0, 0), 59.5).len(), 1);
        assert_eq!(failures(&report(10.0, 40.0, 2), 59.5).len(), 3);
    }

    #[test]
    fn counts_step_up_to_max() {
        let spec = RampSpec {
            load: crate::run::LoadSpec {
                target: Default::default(),
                encoding: hmdposer::protocol::Encoding::Json,
                sessions: 0,
                duration: Duration::from_secs(1),
                rate_hz: 90.0,
                budget: Duration::from_millis(33),
                motion: Default::default(),
                per_stream: 1,
                extras: Default::default(),
                metrics: None,
            },
            start: 8,
            step: 8,
            max: 60,
            min_rate_hz: 59.5,
        };
        assert_eq!(spec.counts(), vec![8, 16, 24, 32, 40, 48, 56]);
    }
}

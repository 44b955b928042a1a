//! `hmdposer-loadtest run`: N concurrent sessions against one server, their per-session reports
//! and the aggregate across them, printed for people and serialised for machines.

use std::io::Write;
use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use hmdposer::client::demo::demo_frames;
use hmdposer::client::transport::{Connection, Target};
use hmdposer::frame::Frame;
use hmdposer::protocol::Encoding;
use serde::Serialize;
use tokio::time::Instant;

use crate::error::{arg_error, LoadtestError};
use crate::server_cpu::{self, ServerCpu};
use crate::session::{
    self, ServerTimings, SessionOutcome, SessionPlan, SessionReport, TIMING_FIELDS,
};
use crate::stats::{mean, LatencySummary};

/// The demo motion repeats every 20 s (its 0.25, 0.2 and 0.5 Hz components all complete whole
/// cycles), so looping 20 s of it has no seam.
pub const DEMO_PERIOD_S: f64 = 20.0;
/// Time between the last acceptance and the first frame, so no session starts mid-setup.
const START_MARGIN: Duration = Duration::from_millis(50);

/// The motion every session streams (each from its own offset): a recording or the demo.
pub fn load_motion(recording: Option<&Path>, rate_hz: f64) -> Result<Vec<Frame>, LoadtestError> {
    let motion = match recording {
        Some(path) => hmdposer::replay::read_recording(path)?,
        None => demo_frames(DEMO_PERIOD_S, rate_hz),
    };
    if motion.is_empty() {
        return Err(arg_error("frames", "the recording has no frames"));
    }
    Ok(motion)
}

/// Whether `url` names the gRPC port (plain or TLS).
pub fn is_grpc(url: &str) -> bool {
    url.starts_with("grpc://") || url.starts_with("grpcs://")
}

/// One load: how many sessions, where, for how long, at which device rate.
#[derive(Debug, Clone)]
pub struct LoadSpec {
    /// The server, with credentials and TLS settings.
    pub target: Target,
    pub encoding: Encoding,
    pub sessions: usize,
    pub duration: Duration,
    pub rate_hz: f64,
    pub budget: Duration,
    pub motion: Arc<Vec<Frame>>,
    /// Sessions carried by one gRPC `TrackMany` relay stream; 1: a `Track` stream each.
    pub per_stream: usize,
    /// Rig, smoothing and VMC target every session asks for.
    pub extras: crate::session::Extras,
    /// The server's HTTP address, to read its CPU split from `/metrics`, and whether it runs
    /// in this process.
    pub metrics: Option<MetricsSource>,
}

#[derive(Debug, Clone, Copy)]
pub struct MetricsSource {
    pub http: std::net::SocketAddr,
    pub in_process: bool,
}

impl LoadSpec {
    /// Session `i` of `n`: phases spread evenly over one device period and motion offsets
    /// spread evenly over the motion, so the sessions neither tick in lockstep nor move alike.
    /// Sessions sharing a relay stream share a phase: a backend forwards its users' frames
    /// together, once per device tick.
    fn plan(&self, index: usize) -> SessionPlan {
        let n = self.sessions.max(1);
        let per_stream = self.per_stream.max(1);
        let streams = n.div_ceil(per_stream);
        let period = Duration::from_secs_f64(1.0 / self.rate_hz);
        SessionPlan {
            index,
            extras: self.extras.clone(),
            target: self.target.clone(),
            encoding: self.encoding,
            rate_hz: self.rate_hz,
            frames: (self.duration.as_secs_f64() * self.rate_hz).round() as usize,
            motion: Arc::clone(&self.motion),
            motion_offset: index * self.motion.len() / n,
            phase: period.mul_f64((index / per_stream) as f64 / streams as f64),
            budget: self.budget,
        }
    }

    /// The transport as reports name it.
    pub fn transport(&self) -> &'static str {
        match (is_grpc(&self.target.url), self.encoding) {
            (true, _) if self.per_stream > 1 => "grpc-relay",
            (true, _) => "grpc",
            (false, Encoding::Json) => "ws-json",
            (false, Encoding::Protobuf) => "ws-protobuf",
        }
    }
}

/// Across all sessions of a run.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Aggregate {
    pub sessions_streamed: usize,
    pub sessions_refused: usize,
    /// Slowest session's pose rate (a streamed session with under two poses counts as 0).
    pub min_rate_hz: f64,
    pub mean_rate_hz: f64,
    /// Percentiles over every pose of every session.
    pub latency: Option<LatencySummary>,
    pub late_ticks: usize,
    pub missing_ticks: u64,
    pub poses: usize,
    /// In-band server errors, plus sessions that did not close normally.
    pub errors: usize,
    pub unclean_closes: usize,
    /// Sessions moved to another replica by a `migrate`, moves in all, the longest wait
    /// between two poses of any session (ms), and sessions whose ticks were not all received
    /// once and in order.
    pub migrated_sessions: usize,
    pub migrations: usize,
    pub max_pose_gap_ms: f64,
    pub discontinuous_sessions: usize,
    /// Pose-weighted means of the server's own timings.
    pub server_timings: ServerTimings,
}

#[derive(Debug, Clone, Serialize)]
pub struct RunReport {
    pub url: String,
    pub transport: &'static str,
    pub sessions: usize,
    pub sessions_per_stream: usize,
    pub rate_hz: f64,
    pub duration_s: f64,
    pub budget_ms: f64,
    /// The rig, smoothing and VMC target every session asked for.
    pub extras: crate::session::Extras,
    pub aggregate: Aggregate,
    /// From the server's `/metrics` at the common start and after the last session.
    pub server_cpu: Option<ServerCpu>,
    pub per_session: Vec<SessionReport>,
}

/// Connects all sessions at once (each stream's concurrently), starts them on a common clock
/// and waits for all to finish.
pub async fn run_load(spec: &LoadSpec) -> RunReport {
    let plans: Vec<SessionPlan> = (0..spec.sessions).map(|i| spec.plan(i)).collect();
    let per_stream = spec.per_stream.max(1);
    let connecting: Vec<_> = plans
        .chunks(per_stream)
        .map(|group| {
            let (group, relayed) = (group.to_vec(), per_stream > 1);
            tokio::spawn(async move { connect_group(&group, relayed).await })
        })
        .collect();
    let mut connections = Vec::with_capacity(plans.len());
    for (task, group) in connecting.into_iter().zip(plans.chunks(per_stream)) {
        match task.await {
            Ok(group_connections) => connections.extend(group_connections),
            Err(e) => connections.extend(
                group
                    .iter()
                    .map(|_| Err(format!("connect task failed: {e}"))),
            ),
        }
    }
    let epoch = Instant::now() + START_MARGIN;
    let cpu_before = match spec.metrics {
        Some(source) => server_cpu::read(source.http).await,
        None => None,
    };
    let mut running = Vec::with_capacity(plans.len());
    for (plan, connection) in plans.into_iter().zip(connections) {
        let index = plan.index;
        running.push(match connection {
            Ok(connection) => Ok(tokio::spawn(session::drive(plan, connection, epoch))),
            Err(reason) => Err(SessionOutcome::refused(index, reason)),
        });
    }
    let mut outcomes = Vec::with_capacity(running.len());
    for (index, task) in running.into_iter().enumerate() {
        outcomes.push(match task {
            Ok(handle) => handle.await.unwrap_or_else(|e| {
                SessionOutcome::refused(index, format!("session task failed: {e}"))
            }),
            Err(refused) => refused,
        });
    }
    let server_cpu = match (spec.metrics, cpu_before) {
        (Some(source), Some(before)) => server_cpu::read(source.http)
            .await
            .and_then(|after| ServerCpu::between(&before, &after, source.in_process)),
        _ => None,
    };
    RunReport {
        url: spec.target.url.clone(),
        transport: spec.transport(),
        sessions: spec.sessions,
        sessions_per_stream: spec.per_stream.max(1),
        rate_hz: spec.rate_hz,
        duration_s: spec.duration.as_secs_f64(),
        budget_ms: spec.budget.as_secs_f64() * 1e3,
        extras: spec.extras.clone(),
        aggregate: aggregate(&outcomes),
        server_cpu,
        per_session: outcomes.into_iter().map(|o| o.report).collect(),
    }
}

/// Opens a stream per session, or one relay stream for the whole group (opened again when its
/// replica drains: its channels follow their sessions).
async fn connect_group(group: &[SessionPlan], relayed: bool) -> Vec<Result<Connection, String>> {
    let relay = match relayed {
        false => None,
        true => {
            let slot = hmdposer::client::relay::RelaySlot::new(group[0].target.clone());
            if let Err(e) = slot.relay().await {
                return group.iter().map(|_| Err(e.to_string())).collect();
            }
            Some(slot)
        }
    };
    let opening = group
        .iter()
        .map(|plan| session::connect(plan, relay.as_ref()));
    futures_util::future::join_all(opening).await
}

/// Merges the sessions: latency percentiles over all poses, rates per session.
pub fn aggregate(outcomes: &[SessionOutcome]) -> Aggregate {
    let streamed: Vec<&SessionOutcome> = outcomes
        .iter()
        .filter(|o| o.report.refused.is_none())
        .collect();
    let rates: Vec<f64> = streamed
        .iter()
        .map(|o| o.report.rate_hz.unwrap_or(0.0))
        .collect();
    let mut latencies: Vec<u64> = streamed
        .iter()
        .flat_map(|o| o.latencies_us.iter().copied())
        .collect();
    let poses: usize = streamed.iter().map(|o| o.report.poses).sum();
    let sums = streamed.iter().fold([0.0; TIMING_FIELDS], |mut acc, o| {
        for (a, s) in acc.iter_mut().zip(o.timing_sums) {
            *a += s;
        }
        acc
    });
    let unclean_closes = streamed.iter().filter(|o| !o.report.clean_close).count();
    Aggregate {
        sessions_streamed: streamed.len(),
        sessions_refused: outcomes.len() - streamed.len(),
        min_rate_hz: rates.iter().copied().reduce(f64::min).unwrap_or(0.0),
        mean_rate_hz: mean(rates.iter().sum(), rates.len()),
        latency: LatencySummary::from_micros(&mut latencies),
        late_ticks: streamed.iter().map(|o| o.report.late_ticks).sum(),
        missing_ticks: streamed.iter().map(|o| o.report.missing_ticks).sum(),
        poses,
        errors: streamed.iter().map(|o| o.report.errors).sum::<usize>() + unclean_closes,
        unclean_closes,
        migrated_sessions: streamed.iter().filter(|o| o.report.migrations > 0).count(),
        migrations: streamed.iter().map(|o| o.report.migrations).sum(),
        max_pose_gap_ms: streamed
            .iter()
            .filter_map(|o| o.report.max_pose_gap_ms)
            .fold(0.0, f64::max),
        discontinuous_sessions: streamed.iter().filter(|o| !o.report.continuous).count(),
        server_timings: ServerTimings::means(sums, poses),
    }
}

/// Per-session rows printed in full up to this many sessions; beyond, the slowest ones.
const FULL_TABLE: usize = 16;

fn latency_cells(latency: Option<&LatencySummary>) -> String {
    match latency {
        Some(l) => format!(
            "{:>7.2} {:>7.2} {:>7.2} {:>7.2}",
            l.p50_ms, l.p95_ms, l.p99_ms, l.max_ms
        ),
        None => format!("{:>7} {:>7} {:>7} {:>7}", "-", "-", "-", "-"),
    }
}

/// The human summary of a run.
pub fn print_run(report: &RunReport, out: &mut impl Write) -> std::io::Result<()> {
    writeln!(
        out,
        "{} sessions over {} ({}), {} Hz input for {:.1} s, budget {:.0} ms",
        report.sessions,
        report.url,
        report.transport,
        report.rate_hz,
        report.duration_s,
        report.budget_ms
    )?;
    let mut rows: Vec<&SessionReport> = report.per_session.iter().collect();
    if rows.len() > FULL_TABLE {
        rows.sort_by(|a, b| {
            a.rate_hz
                .unwrap_or(0.0)
                .total_cmp(&b.rate_hz.unwrap_or(0.0))
        });
        rows.truncate(5);
        writeln!(out, "the 5 slowest sessions:")?;
    }
    writeln!(
        out,
        "{:>7} {:>8} {:>7} {:>7} {:>7} {:>7} {:>6} {:>7} {:>6}  closed",
        "session", "rate Hz", "p50 ms", "p95 ms", "p99 ms", "max ms", "late", "missing", "errors"
    )?;
    for s in rows {
        if let Some(reason) = &s.refused {
            writeln!(out, "{:>7} refused: {reason}", s.index)?;
            continue;
        }
        writeln!(
            out,
            "{:>7} {:>8.2} {} {:>6} {:>7} {:>6}  {}",
            s.index,
            s.rate_hz.unwrap_or(0.0),
            latency_cells(s.latency.as_ref()),
            s.late_ticks,
            s.missing_ticks,
            s.errors,
            s.closed
        )?;
        for sample in &s.error_samples {
            writeln!(out, "{:>7}   error {sample}", "")?;
        }
    }
    let a = &report.aggregate;
    writeln!(
        out,
        "all: {} streamed, {} refused; rate min {:.2} / mean {:.2} Hz; {} poses",
        a.sessions_streamed, a.sessions_refused, a.min_rate_hz, a.mean_rate_hz, a.poses
    )?;
    match &a.latency {
        Some(l) => writeln!(
            out,
            "     latency send->pose p50 {:.2} / p95 {:.2} / p99 {:.2} / max {:.2} ms (mean {:.2})",
            l.p50_ms, l.p95_ms, l.p99_ms, l.max_ms, l.mean_ms
        )?,
        None => writeln!(out, "     no latency samples")?,
    }
    writeln!(
        out,
        "     late {} (> {:.0} ms), missing ticks {}, errors {} ({} unclean closes)",
        a.late_ticks, report.budget_ms, a.missing_ticks, a.errors, a.unclean_closes
    )?;
    writeln!(
        out,
        "     migrations {} ({} sessions), longest pose gap {:.1} ms, {} sessions not continuous",
        a.migrations, a.migrated_sessions, a.max_pose_gap_ms, a.discontinuous_sessions
    )?;
    let t = &a.server_timings;
    writeln!(
        out,
        "     server timings (means): waiting for batch partners {:.0} us, for a worker {:.0} us, \
         inference {:.0} us, total {:.0} us",
        t.batch_wait_us,
        t.queue_us - t.batch_wait_us,
        t.inference_us,
        t.total_us
    )?;
    if let Some(cpu) = &report.server_cpu {
        writeln!(
            out,
            "     server CPU: {:.2} cores; model calls {:.1} %, outside them {:.1} % \
             ({:.0} us per tick){}",
            cpu.cores,
            cpu.model_share * 100.0,
            (1.0 - cpu.model_share) * 100.0,
            cpu.outside_model_us_per_tick,
            if cpu.includes_load_generator {
                " (in-process server: includes the load generator)"
            } else {
                ""
            }
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn outcome(index: usize, rate: f64, latencies_ms: &[u64], total_us: f64) -> SessionOutcome {
        SessionOutcome {
            report: SessionReport {
                index,
                poses: latencies_ms.len(),
                rate_hz: Some(rate),
                clean_close: true,
                ..SessionReport::default()
            },
            latencies_us: latencies_ms.iter().map(|ms| ms * 1000).collect(),
            timing_sums: [0.0, 0.0, 0.0, total_us],
        }
    }

    #[test]
    fn aggregate_merges_sessions() {
        let outcomes = vec![
            outcome(0, 60.0, &[1, 2, 3, 4], 400.0),
            outcome(1, 58.0, &[5, 6, 7, 8, 9, 10], 1600.0),
            SessionOutcome::refused(2, "resource_exhausted".into()),
        ];
        let a = aggregate(&outcomes);
        assert_eq!((a.sessions_streamed, a.sessions_refused), (2, 1));
        assert_eq!((a.min_rate_hz, a.mean_rate_hz), (58.0, 59.0));
        let l = a.latency.unwrap();
        // The merged samples are 1..=10 ms: percentiles of the union, not means of sessions.
        assert_eq!(
            (l.count, l.p50_ms, l.p95_ms, l.max_ms),
            (10, 5.0, 10.0, 10.0)
        );
        assert_eq!(a.poses, 10);
        assert_eq!(a.server_timings.total_us, 200.0);
        assert_eq!(a.errors, 0);
    }

    #[test]
    fn plans_spread_phase_and_motion() {
        let spec = LoadSpec {
            target: Target::new("grpc://127.0.0.1:1"),
            encoding: Encoding::Json,
            sessions: 4,
            duration: Duration::from_secs(2),
            rate_hz: 90.0,
            budget: Duration::from_millis(33),
            motion: Arc::new(demo_frames(DEMO_PERIOD_S, 90.0)),
            per_stream: 1,
            extras: Default::default(),
            metrics: None,
        };
        let plans: Vec<SessionPlan> = (0..4).map(|i| spec.plan(i)).collect();
        assert!(plans.iter().all(|p| p.frames == 180));
        assert_eq!(plans[0].phase, Duration::ZERO);
        assert!(plans[3].phase < Duration::from_secs_f64(1.0 / 90.0));
        assert!(plans[2].phase > plans[1].phase);
        assert_eq!(plans[2].motion_offset, 900);
        assert_eq!(spec.transport(), "grpc");

        // Relayed: the sessions of one stream tick together, the streams spread out.
        let relayed = LoadSpec {
            sessions: 5,
            per_stream: 2,
            ..spec
        };
        let phases: Vec<Duration> = (0..5).map(|i| relayed.plan(i).phase).collect();
        assert_eq!(phases[0], phases[1]);
        assert_eq!(phases[2], phases[3]);
        assert!(phases[0] < phases[2] && phases[2] < phases[4]);
        assert!(phases[4] < Duration::from_secs_f64(1.0 / 90.0));
        assert_ne!(relayed.plan(0).motion_offset, relayed.plan(1).motion_offset);
        assert_eq!(relayed.transport(), "grpc-relay");
    }
}

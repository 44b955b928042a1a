//! One load-test session: connect and wait for acceptance, stream the motion on an absolute
//! real-time schedule, and measure what comes back (rate, send->pose latency, ticks, errors).

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Duration;

use hmdposer::client::open::OpenError;
use hmdposer::client::relay::RelaySlot;
use hmdposer::client::resume;
use hmdposer::client::transport::{Connection, Received, Target};
use hmdposer::convention::Convention;
use hmdposer::frame::Frame;
use hmdposer::protocol::Encoding;
use hmdposer::protocol::{Inbound, JsonPose, JsonServerMessage, StartParams};
use hmdposer::session::OutputSelection;
use hmdposer::smoothing::Smoothing;
use serde::Serialize;
use tokio::time::Instant;

use crate::stats::{achieved_rate_hz, expected_ticks, mean, LatencySummary};

/// The model's tick rate: what every session should receive.
pub use hmdposer::resample::TICK_RATE_HZ;
/// Longest a connection and its acceptance may take.
const CONNECT_TIMEOUT: Duration = Duration::from_secs(10);
/// How long after its last frame a session may take to deliver the remaining poses and close.
const CLOSE_GRACE: Duration = Duration::from_secs(5);
/// Error messages kept per session (the count is always complete).
const ERROR_SAMPLES: usize = 5;
/// Marks a frame that was never sent in the send-time table.
const UNSENT: u64 = u64::MAX;

/// What one session sends and when.
#[derive(Debug, Clone)]
pub struct SessionPlan {
    pub index: usize,
    /// What every session asks for besides joint positions.
    pub extras: Extras,
    pub target: Target,
    pub encoding: Encoding,
    pub rate_hz: f64,
    /// Frames to send, one per device period.
    pub frames: usize,
    /// The motion, looped; frame `k` of the session is `motion[(motion_offset + k) % len]`.
    pub motion: Arc<Vec<Frame>>,
    pub motion_offset: usize,
    /// Delay of this session's schedule after the common start, within one device period.
    pub phase: Duration,
    /// Latency above which a pose counts as late.
    pub budget: Duration,
}

/// Pose options the load test can turn on, to measure their cost on the server.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Extras {
    pub rig: hmdposer::rig::Rig,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub smoothing: Option<Smoothing>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vmc_target: Option<String>,
}

impl SessionPlan {
    fn start_params(&self) -> StartParams {
        StartParams {
            scenario: None,
            input_convention: Convention::OpenXr,
            acceleration_input: Default::default(),
            expected_input_rate_hz: self.rate_hz,
            // Joint positions are what avatar clients consume; the optional 6D and global
            // rotations would only inflate the messages.
            output: OutputSelection {
                joint_positions: true,
                rig: self.extras.rig,
                smoothing: self.extras.smoothing,
                ..OutputSelection::default()
            },
            fixed_betas: None,
            client_session_id: format!("loadtest-{}", self.index),
            // The demo motion is rendered at the joints.
            devices: Default::default(),
            track_imu_headings: false,
            resume_token: None,
            resume_id: None,
            record: None,
            vmc_target: self.extras.vmc_target.clone(),
        }
    }

    /// Frame `k` of this session: the looped motion re-timed onto the session's own device
    /// clock (time 0 at its first frame) and numbered, so every pose's `input_seq` names it.
    fn frame(&self, k: usize) -> Frame {
        let mut frame = self.motion[(self.motion_offset + k) % self.motion.len()].clone();
        frame.time_s = k as f64 / self.rate_hz;
        frame.seq = Some(k as u64);
        frame
    }
}

/// Opens the session on a stream of its own (which follows the session to another replica on
/// a `migrate` notice), or on a channel of `relay`, and waits for `accepted`; Err says why the
/// server refused or failed.
pub async fn connect(
    plan: &SessionPlan,
    relay: Option<&Arc<RelaySlot>>,
) -> Result<Connection, String> {
    let opening = async {
        let opened = match relay {
            None => {
                resume::open(
                    &plan.target,
                    plan.encoding,
                    plan.start_params(),
                    0,
                    |_, _| {},
                )
                .await
            }
            Some(slot) => {
                resume::open_channel(Arc::clone(slot), plan.start_params(), 0, |_, _| {}).await
            }
        };
        opened.map(|(c, _)| c).map_err(|e| match e {
            OpenError::Refused(why) => why,
            other => other.to_string(),
        })
    };
    tokio::time::timeout(CONNECT_TIMEOUT, opening)
        .await
        .unwrap_or_else(|_| Err(format!("not accepted within {CONNECT_TIMEOUT:?}")))
}

/// Server-side timings of the session's poses (the pose `timings` field), means in us.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct ServerTimings {
    pub queue_us: f64,
    /// Of `queue_us`, the time a worker was free: waiting for batch partners.
    pub batch_wait_us: f64,
    pub inference_us: f64,
    pub total_us: f64,
}

impl ServerTimings {
    /// Means of sums in `TIMING_FIELDS` order over `poses`.
    pub fn means(sums: [f64; TIMING_FIELDS], poses: usize) -> Self {
        let [queue, batch_wait, inference, total] = sums.map(|sum| mean(sum, poses));
        ServerTimings {
            queue_us: queue,
            batch_wait_us: batch_wait,
            inference_us: inference,
            total_us: total,
        }
    }
}

/// Server timings summed per pose: queue, batch wait, inference, total.
pub const TIMING_FIELDS: usize = 4;

/// What one session saw.
#[derive(Debug, Clone, Default, Serialize)]
pub struct SessionReport {
    pub index: usize,
    /// Why the server refused the session; None for a session that streamed.
    pub refused: Option<String>,
    pub frames_sent: usize,
    pub poses: usize,
    /// Ticks the frames sent should produce (see `stats::expected_ticks`).
    pub expected_ticks: u64,
    /// Expected ticks never received: gaps in `tick_index` and ticks missing at the end.
    pub missing_ticks: u64,
    /// Times `tick_index` jumped ahead by more than one.
    pub tick_gaps: u64,
    /// Poses whose tick was not after the previous one (repeats or out of order).
    pub out_of_order: u64,
    /// Poses per second between the first and the last pose; None for fewer than two poses.
    pub rate_hz: Option<f64>,
    /// Send time of the frame a pose covers (`input_seq`) to the pose's arrival.
    pub latency: Option<LatencySummary>,
    /// Poses whose latency exceeded the budget.
    pub late_ticks: usize,
    /// Poses without an `input_seq` of a frame this session sent (no latency for them).
    pub unattributed_poses: usize,
    /// In-band server errors.
    pub errors: usize,
    pub error_samples: Vec<String>,
    pub notices: Vec<String>,
    /// Times the session moved to another replica (`migrate`, then `accepted` with `resumed`).
    pub migrations: usize,
    /// Longest wait between two poses, ms (a migration's gap shows here).
    pub max_pose_gap_ms: Option<f64>,
    /// Every tick arrived exactly once and in order across the session's migrations.
    pub continuous: bool,
    /// How the stream ended.
    pub closed: String,
    /// Whether it ended normally (gRPC OK, WebSocket 1000) after the session's `end`.
    pub clean_close: bool,
    pub server_timings: ServerTimings,
}

/// A session's report plus what aggregation needs: its raw latencies and timing sums.
#[derive(Debug, Clone, Default)]
pub struct SessionOutcome {
    pub report: SessionReport,
    pub latencies_us: Vec<u64>,
    /// Sums of queue, inference and total us over the session's poses.
    pub timing_sums: [f64; TIMING_FIELDS],
}

impl SessionOutcome {
    pub fn refused(index: usize, reason: String) -> SessionOutcome {
        SessionOutcome {
            report: SessionReport {
                index,
                refused: Some(reason),
                ..SessionReport::default()
            },
            ..SessionOutcome::default()
        }
    }
}

/// gRPC reports a finished stream as status OK, the WebSocket as close code 1000.
fn is_clean_close(how: &str) -> bool {
    how.contains("(OK)") || how.starts_with("closed 1000")
}

/// Streams the plan over an accepted connection; the schedule starts at `epoch` + phase.
pub async fn drive(plan: SessionPlan, connection: Connection, epoch: Instant) -> SessionOutcome {
    let Connection { send, mut receive } = connection;
    let sent: Arc<Vec<AtomicU64>> =
        Arc::new((0..plan.frames).map(|_| AtomicU64::new(UNSENT)).collect());
    let period = Duration::from_secs_f64(1.0 / plan.rate_hz);
    let first_due = epoch + plan.phase;
    let sender = {
        let (plan, sent) = (plan.clone(), Arc::clone(&sent));
        tokio::spawn(async move {
            for (k, sent_at) in sent.iter().enumerate() {
                // Absolute schedule: a late wake-up shortens the next wait instead of shifting
                // every later frame.
                tokio::time::sleep_until(first_due + period * k as u32).await;
                let frame = Inbound::Frame(Box::new(plan.frame(k)));
                // Stamped before the hand-off, so a pose can never arrive before its frame's
                // send time is known; the latency includes the client's own queueing.
                sent_at.store(nanos_since(epoch), Ordering::Release);
                if send.send(frame).await.is_err() {
                    return;
                }
            }
            let _ = send.send(Inbound::End).await;
        })
    };

    let expected = expected_ticks(plan.frames, plan.rate_hz, TICK_RATE_HZ);
    let mut tally = Tally::new(expected, plan.budget);
    let mut report = SessionReport {
        index: plan.index,
        expected_ticks: expected,
        ..SessionReport::default()
    };
    let deadline = first_due + period * plan.frames as u32 + CLOSE_GRACE;
    report.closed = loop {
        let received = match tokio::time::timeout_at(deadline, receive.recv()).await {
            Err(_) => break format!("not closed within {CLOSE_GRACE:?} of the last frame"),
            Ok(None) => break "connection lost".to_owned(),
            Ok(Some(received)) => received,
        };
        match received {
            Received::Message(JsonServerMessage::Pose(pose)) => {
                tally.pose(&pose, nanos_since(epoch), &sent)
            }
            Received::Message(JsonServerMessage::Error(e)) => {
                report.errors += 1;
                if report.error_samples.len() < ERROR_SAMPLES {
                    report
                        .error_samples
                        .push(format!("{}: {}", e.code, e.message));
                }
            }
            Received::Message(JsonServerMessage::Notice(n)) => {
                report.notices.push(format!("{:?}: {}", n.kind, n.message))
            }
            Received::Message(JsonServerMessage::Accepted(a)) => {
                report.migrations += usize::from(a.resumed)
            }
            Received::Closed(how) => break how,
        }
    };
    sender.abort();
    report.clean_close = is_clean_close(&report.closed);
    report.frames_sent = sent
        .iter()
        .filter(|t| t.load(Ordering::Acquire) != UNSENT)
        .count();
    tally.finish(report)
}

fn nanos_since(epoch: Instant) -> u64 {
    Instant::now().saturating_duration_since(epoch).as_nanos() as u64
}

/// Running measurements over a session's poses.
struct Tally {
    budget_us: u64,
    received: Vec<bool>,
    newest_tick: Option<u64>,
    tick_gaps: u64,
    out_of_order: u64,
    poses: usize,
    first_ns: u64,
    last_ns: u64,
    max_gap_ns: u64,
    latencies_us: Vec<u64>,
    late: usize,
    unattributed: usize,
    timing_sums: [f64; TIMING_FIELDS],
}

impl Tally {
    fn new(expected: u64, budget: Duration) -> Tally {
        Tally {
            budget_us: budget.as_micros() as u64,
            received: vec![false; expected as usize],
            newest_tick: None,
            tick_gaps: 0,
            out_of_order: 0,
            poses: 0,
            first_ns: 0,
            last_ns: 0,
            max_gap_ns: 0,
            latencies_us: Vec::with_capacity(expected as usize),
            late: 0,
            unattributed: 0,
            timing_sums: [0.0; TIMING_FIELDS],
        }
    }

    fn pose(&mut self, pose: &JsonPose, at_ns: u64, sent: &[AtomicU64]) {
        if self.poses == 0 {
            self.first_ns = at_ns;
        } else {
            self.max_gap_ns = self.max_gap_ns.max(at_ns.saturating_sub(self.last_ns));
        }
        self.poses += 1;
        self.last_ns = at_ns;
        let tick = pose.tick_index;
        match self.newest_tick {
            Some(newest) if tick <= newest => self.out_of_order += 1,
            Some(newest) if tick > newest + 1 => self.tick_gaps += 1,
            None if tick > 0 => self.tick_gaps += 1,
            _ => {}
        }
        self.newest_tick = Some(self.newest_tick.map_or(tick, |n| n.max(tick)));
        if let Some(seen) = self.received.get_mut(tick as usize) {
            *seen = true;
        }
        let sent_ns = pose
            .input_seq
            .and_then(|seq| sent.get(seq as usize))
            .map(|t| t.load(Ordering::Acquire))
            .filter(|&t| t != UNSENT);
        match sent_ns {
            Some(sent_ns) => {
                let latency_us = at_ns.saturating_sub(sent_ns) / 1000;
                if latency_us > self.budget_us {
                    self.late += 1;
                }
                self.latencies_us.push(latency_us);
            }
            None => self.unattributed += 1,
        }
        let t = &pose.timings;
        for (sum, us) in self.timing_sums.iter_mut().zip([
            t.queue_us,
            t.batch_wait_us,
            t.inference_us,
            t.total_us,
        ]) {
            *sum += us as f64;
        }
    }

    fn finish(mut self, mut report: SessionReport) -> SessionOutcome {
        report.poses = self.poses;
        report.missing_ticks = self.received.iter().filter(|seen| !**seen).count() as u64;
        report.tick_gaps = self.tick_gaps;
        report.out_of_order = self.out_of_order;
        report.max_pose_gap_ms = (self.poses > 1).then_some(self.max_gap_ns as f64 * 1e-6);
        report.continuous =
            report.missing_ticks == 0 && report.tick_gaps == 0 && report.out_of_order == 0;
        report.rate_hz = achieved_rate_hz(
            self.poses,
            self.first_ns as f64 * 1e-9,
            self.last_ns as f64 * 1e-9,
        );
        report.late_ticks = self.late;
        report.unattributed_poses = self.unattributed;
        report.server_timings = ServerTimings::means(self.timing_sums, self.poses);
        report.latency = LatencySummary::from_micros(&mut self.latencies_us);
        SessionOutcome {
            report,
            latencies_us: self.latencies_us,
            timing_sums: self.timing_sums,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hmdposer::rig::Rig;

    #[test]
    fn extras_reach_the_start_message() {
        let plan = SessionPlan {
            index: 3,
            extras: Extras {
                rig: Rig::Vrm,
                smoothing: Some(Smoothing::new(4.0, 1.0).unwrap()),
                vmc_target: Some("sink".into()),
            },
            target: Target::new("grpc://127.0.0.1:1"),
            encoding: Encoding::Protobuf,
            rate_hz: 90.0,
            frames: 1,
            motion: Arc::new(Vec::new()),
            motion_offset: 0,
            phase: Duration::ZERO,
            budget: Duration::from_millis(33),
        };
        let start = plan.start_params();
        assert_eq!(start.output.rig, Rig::Vrm);
        let smoothing = start.output.smoothing.expect("smoothing");
        assert_eq!((smoothing.min_cutoff_hz, smoothing.beta), (4.0, 1.0));
        assert_eq!(start.vmc_target.as_deref(), Some("sink"));
        assert!(start.output.joint_positions);
    }
}

//! Deadline-aware batching: how long the oldest ready tick waits for batch partners, and for
//! how many. From the sessions' tick rate and the model's call times (measured at warm-up,
//! scaled by what calls take under today's load), the shortest wait that keeps the workers'
//! cores below `TARGET_BUSY`, within the latency budget. Pure (times are passed in).

use std::time::Duration;

use tokio::time::Instant;

use crate::service::batcher::{BatchPolicy, WaitPlan};

/// Share of the workers' cores the model calls may fill before ticks wait for bigger batches.
/// The front ends, kinematics and, on a load-test machine, the clients run on the same cores,
/// and a tick's queueing delay grows without bound as the workers near saturation.
pub const TARGET_BUSY: f64 = 0.7;

/// A wait longer than `max_wait` is chosen only where its batches need at most this share of
/// the cores the floor's would (as `batcher::SPLIT_GAIN` for splits): the estimate comes from
/// an idle warm-up's timings, and a small predicted saving is within their error while the
/// latency it costs is certain.
const WAIT_GAIN: f64 = 0.8;

/// Arrivals are counted with this time constant (an exponentially decaying counter): long
/// enough to span several 60 Hz ticks of every session, short enough to follow a ramp.
const RATE_TIME_CONSTANT: Duration = Duration::from_millis(500);

/// Candidate waits are this far apart.
const WAIT_STEP: Duration = Duration::from_micros(250);

/// The plan is chosen again at most this often (the store asks on every message).
const REPLAN_EVERY: Duration = Duration::from_millis(20);

/// Each observed call moves the contention factor this share of the way to its own ratio.
const CONTENTION_SMOOTHING: f64 = 0.05;

/// Observed over expected call time is clamped to this range: one call descheduled for a
/// second must not make every later estimate absurd.
const CONTENTION_RANGE: (f64, f64) = (0.5, 8.0);

/// The time of a single-frame model call by batch size: the shape from the first worker's
/// warm-up timings, the level from the calls it observes since (`contention`: two workers
/// and the front ends share the cores and the memory bus, which an idle warm-up does not see).
#[derive(Debug, Clone)]
pub struct CostCurve {
    /// (batch size, seconds), by batch size.
    points: Vec<(usize, f64)>,
    contention: f64,
}

impl CostCurve {
    pub fn new(costs: &[(usize, Duration)]) -> Self {
        let mut points: Vec<(usize, f64)> = costs
            .iter()
            .filter(|(batch, _)| *batch > 0)
            .map(|(batch, took)| (*batch, took.as_secs_f64()))
            .collect();
        points.sort_by_key(|(batch, _)| *batch);
        points.dedup_by_key(|(batch, _)| *batch);
        CostCurve {
            points,
            contention: 1.0,
        }
    }

    /// No timings yet (the workers are warming up).
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Observed over warm-up call time, smoothed.
    pub fn contention(&self) -> f64 {
        self.contention
    }

    /// Seconds of a single-frame call of `batch` rows (fractional: an expected batch size).
    pub fn seconds(&self, batch: f64) -> f64 {
        self.warm(batch) * self.contention
    }

    /// A call of `batch` sessions, `frames` ticks each, took `took`. Catch-up chunks say
    /// little about a single-frame call and are left out.
    pub fn observe(&mut self, batch: usize, frames: usize, took: Duration) {
        let expected = self.warm(batch as f64);
        if frames != 1 || expected <= 0.0 {
            return;
        }
        let (low, high) = CONTENTION_RANGE;
        let ratio = (took.as_secs_f64() / expected).clamp(low, high);
        self.contention += CONTENTION_SMOOTHING * (ratio - self.contention);
    }

    /// Linear between the measured sizes; below the smallest, its time (a call streams every
    /// weight whatever its rows); above the largest, linear in the rows.
    fn warm(&self, batch: f64) -> f64 {
        let (Some(&(first, first_s)), Some(&(last, last_s))) =
            (self.points.first(), self.points.last())
        else {
            return 0.0;
        };
        if batch <= first as f64 {
            return first_s;
        }
        if batch >= last as f64 {
            return last_s * batch / last as f64;
        }
        self.points
            .windows(2)
            .find(|pair| batch <= pair[1].0 as f64)
            .map_or(last_s, |pair| {
                let ((b0, s0), (b1, s1)) = (pair[0], pair[1]);
                let share = (batch - b0 as f64) / (b1 - b0) as f64;
                s0 + share * (s1 - s0)
            })
    }
}

/// Ticks made ready per second: an exponentially decaying count of arrivals.
#[derive(Debug, Clone, Default)]
pub struct ArrivalRate {
    rate: f64,
    at: Option<Instant>,
}

impl ArrivalRate {
    pub fn record(&mut self, ticks: usize, now: Instant) {
        self.rate = self.per_second(now) + ticks as f64 / RATE_TIME_CONSTANT.as_secs_f64();
        self.at = Some(now);
    }

    pub fn per_second(&self, now: Instant) -> f64 {
        let Some(at) = self.at else {
            return 0.0;
        };
        let elapsed = now.saturating_duration_since(at).as_secs_f64();
        self.rate * (-elapsed / RATE_TIME_CONSTANT.as_secs_f64()).exp()
    }
}

/// The shortest wait from `max_wait` up whose expected batch keeps the model calls within
/// `TARGET_BUSY` of the workers' cores while the wait plus its call fit the budget; when no
/// wait keeps the workers there, the fitting one that needs the fewest cores (the best
/// throughput the budget allows). `ticks_per_second` arrive from `sessions` sessions, each in
/// a batch at most once. At `max_wait` a round is split for idle workers as
/// `BatchPolicy::share` splits it (latency first); a longer wait is paid for a bigger call,
/// so its round goes whole to one worker and the workers take turns.
pub fn choose(
    policy: &BatchPolicy,
    workers: usize,
    costs: &CostCurve,
    ticks_per_second: f64,
    sessions: usize,
) -> WaitPlan {
    let budget = policy.latency_budget;
    if budget.is_zero() || costs.is_empty() {
        return WaitPlan::fixed(policy);
    }
    let most = sessions.clamp(1, policy.max_batch.max(1)) as f64;
    let workers = workers.max(1);
    let allowed_cores = TARGET_BUSY * workers as f64;
    // The oldest tick plus those arriving while it waits.
    let expected = |wait: Duration| (1.0 + ticks_per_second * wait.as_secs_f64()).min(most);
    let plan = |wait: Duration| WaitPlan {
        wait,
        batch: (expected(wait).ceil() as usize).clamp(1, policy.max_batch.max(1)),
        split: wait <= policy.max_wait,
    };
    let mut floor_cores = None;
    let mut best: Option<(f64, WaitPlan)> = None;
    let mut wait = policy.max_wait;
    while wait <= budget {
        let batch = expected(wait);
        let parts = if wait <= policy.max_wait {
            ((batch / policy.min_shared.max(1) as f64).floor() as usize).clamp(1, workers)
        } else {
            1
        };
        let call = costs.seconds(batch / parts as f64);
        if wait.as_secs_f64() + call > budget.as_secs_f64() {
            break;
        }
        let busy_cores = ticks_per_second * parts as f64 * call / batch;
        let floor = *floor_cores.get_or_insert(busy_cores);
        // A longer wait costs every tick latency: it must save a good share of the cores.
        let pays = wait <= policy.max_wait || busy_cores <= WAIT_GAIN * floor;
        if pays && busy_cores <= allowed_cores {
            return plan(wait);
        }
        if pays && best.is_none_or(|(fewest, _)| busy_cores < fewest) {
            best = Some((busy_cores, plan(wait)));
        }
        wait += WAIT_STEP;
    }
    // Not even the floor fits: the floor, as without a budget, for the sessions there are.
    best.map_or_else(|| plan(policy.max_wait), |(_, plan)| plan)
}

/// The store's pacing state: arrivals and call times in, the current `WaitPlan` out.
#[derive(Debug)]
pub struct Pacer {
    costs: CostCurve,
    arrivals: ArrivalRate,
    plan: WaitPlan,
    chosen_at: Option<Instant>,
}

impl Pacer {
    pub fn new(policy: &BatchPolicy) -> Self {
        Pacer {
            costs: CostCurve::new(&[]),
            arrivals: ArrivalRate::default(),
            plan: WaitPlan::fixed(policy),
            chosen_at: None,
        }
    }

    /// The first worker's warm-up timings (`worker::Event::CallCosts`).
    pub fn measured(&mut self, costs: &[(usize, Duration)]) {
        self.costs = CostCurve::new(costs);
        self.chosen_at = None;
    }

    pub fn ticks_ready(&mut self, ticks: usize, now: Instant) {
        if ticks > 0 {
            self.arrivals.record(ticks, now);
        }
    }

    pub fn call_done(&mut self, batch: usize, frames: usize, took: Duration) {
        self.costs.observe(batch, frames, took);
    }

    /// The plan in force (chosen again when the last choice is `REPLAN_EVERY` old).
    pub fn plan(
        &mut self,
        now: Instant,
        policy: &BatchPolicy,
        workers: usize,
        sessions: usize,
    ) -> WaitPlan {
        let stale = self
            .chosen_at
            .is_none_or(|at| now.saturating_duration_since(at) >= REPLAN_EVERY);
        if stale {
            let rate = self.arrivals.per_second(now);
            self.plan = choose(policy, workers, &self.costs, rate, sessions);
            self.chosen_at = Some(now);
        }
        self.plan
    }

    /// The plan last chosen.
    pub fn current(&self) -> WaitPlan {
        self.plan
    }

    pub fn contention(&self) -> f64 {
        self.costs.contention()
    }
}

/// Time with no model worker idle, as a running total. Of a tick's wait, what passed on this
/// clock was queueing for a worker; the rest, with a worker free, was waiting for partners.
#[derive(Debug, Default)]
pub struct BusyClock {
    total: Duration,
    since: Option<Instant>,
}

impl BusyClock {
    /// Whether every worker is busy (or none is ready yet) from `now` on.
    pub fn set(&mut self, all_busy: bool, now: Instant) {
        match (all_busy, self.since) {
            (true, None) => self.since = Some(now),
            (false, Some(since)) => {
                self.total += now.saturating_duration_since(since);
                self.since = None;
            }
            _ => {}
        }
    }

    pub fn reading(&self, at: Instant) -> Duration {
        self.total
            + self
                .since
                .map_or(Duration::ZERO, |since| at.saturating_duration_since(since))
    }

    /// A tick ready at `at`.
    pub fn mark(&self, at: Instant) -> ReadyMark {
        ReadyMark {
            at,
            busy: self.reading(at),
        }
    }
}

/// When a tick became ready, on the wall clock and on the `BusyClock`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReadyMark {
    pub at: Instant,
    pub busy: Duration,
}

impl ReadyMark {
    /// Of its wait until its model call started (`dispatched`, the busy clock then reading
    /// `busy`), the part a worker was free: waiting for batch partners.
    pub fn batch_wait(&self, dispatched: Instant, busy: Duration) -> Duration {
        let waited = dispatched.saturating_duration_since(self.at);
        waited.saturating_sub(busy.saturating_sub(self.busy))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ms(v: f64) -> Duration {
        Duration::from_secs_f64(v / 1e3)
    }

    /// The official-size int8 model's warm-up timings on the AVX2 class (B = 1..64).
    fn official_int8() -> CostCurve {
        let timings = [
            (1, 2.1),
            (2, 2.6),
            (4, 4.0),
            (8, 10.7),
            (16, 21.0),
            (32, 44.0),
            (64, 80.0),
        ];
        CostCurve::new(&timings.map(|(b, t)| (b, ms(t))))
    }

    fn policy() -> BatchPolicy {
        BatchPolicy {
            max_batch: 64,
            max_wait: ms(2.0),
            latency_budget: ms(20.0),
            max_chunk: 8,
            min_shared: usize::MAX,
        }
    }

    #[test]
    fn the_cost_curve_interpolates_and_extrapolates() {
        let curve = official_int8();
        assert!((curve.seconds(0.5) - 2.1e-3).abs() < 1e-12);
        assert!((curve.seconds(3.0) - 3.3e-3).abs() < 1e-12);
        assert!((curve.seconds(128.0) - 160e-3).abs() < 1e-12);
        assert!(CostCurve::new(&[]).is_empty());
        assert_eq!(CostCurve::new(&[]).seconds(4.0), 0.0);
    }

    #[test]
    fn observed_calls_scale_the_whole_curve() {
        let mut curve = official_int8();
        for _ in 0..200 {
            curve.observe(4, 1, ms(8.0));
        }
        assert!(
            (curve.contention() - 2.0).abs() < 1e-3,
            "{}",
            curve.contention()
        );
        // The shape stays: a size never observed is scaled too.
        assert!((curve.seconds(8.0) - 21.4e-3).abs() < 1e-4);
        // Chunks do not count; one absurd call moves the level by a bounded step.
        curve.observe(4, 8, ms(500.0));
        assert!((curve.contention() - 2.0).abs() < 1e-3);
        curve.observe(4, 1, Duration::from_secs(10));
        assert!(curve.contention() < 2.0 + CONTENTION_SMOOTHING * 8.0);
    }

    #[test]
    fn the_arrival_rate_follows_a_steady_stream_and_decays() {
        let t0 = Instant::now();
        let mut rate = ArrivalRate::default();
        assert_eq!(rate.per_second(t0), 0.0);
        // 16 sessions at 60 Hz, staggered: a tick every 1.04 ms for 3 s.
        let step = Duration::from_secs_f64(1.0 / 960.0);
        let mut now = t0;
        for _ in 0..2880 {
            now += step;
            rate.record(1, now);
        }
        let measured = rate.per_second(now);
        assert!((measured - 960.0).abs() < 10.0, "{measured}");
        // A second without arrivals: e^-2 of it is left.
        let later = rate.per_second(now + Duration::from_secs(1));
        assert!((later / measured - (-2.0f64).exp()).abs() < 1e-6);
    }

    #[test]
    fn light_load_keeps_the_floor_and_dispatches_a_lone_session_at_once() {
        let curve = official_int8();
        // One session: nobody to wait for.
        let one = choose(&policy(), 2, &curve, 60.0, 1);
        assert_eq!(
            one,
            WaitPlan {
                wait: ms(2.0),
                batch: 1,
                split: true
            }
        );
        // Four sessions (240 ticks/s, 0.5 cores at B ~ 1.5): the floor, for a pair.
        let four = choose(&policy(), 2, &curve, 240.0, 4);
        assert_eq!(
            four,
            WaitPlan {
                wait: ms(2.0),
                batch: 2,
                split: true
            }
        );
    }

    #[test]
    fn heavy_load_waits_for_bigger_batches_within_the_budget() {
        // Measured at warm-up on the AVX2 class (2026-12-22), official size, native-int8;
        // calls under load take 1.3x that, and halves of a round pay (parts of 1).
        let timings = [
            (1, 2.169),
            (2, 2.977),
            (4, 4.875),
            (8, 9.236),
            (16, 17.694),
            (32, 34.608),
            (64, 69.248),
        ];
        let mut curve = CostCurve::new(&timings.map(|(b, t)| (b, ms(t))));
        for _ in 0..200 {
            curve.observe(2, 1, ms(2.977 * 1.3));
        }
        let split_ones = BatchPolicy {
            min_shared: 1,
            ..policy()
        };
        // 16 sessions on two workers: at the floor (B ~ 2.9 as two calls of ~1.5) the calls
        // would need 2.2 cores of the 1.4 allowed; a round of ~8 on one worker needs 1.44.
        let plan = choose(&split_ones, 2, &curve, 960.0, 16);
        assert!(plan.wait > ms(6.0), "{plan:?}");
        // The wait plus the call of the batch expected by then fit the budget.
        let call = curve.seconds(1.0 + 960.0 * plan.wait.as_secs_f64());
        assert!(plan.wait.as_secs_f64() + call <= 20e-3 + 1e-9, "{plan:?}");
        assert!(plan.batch >= 7, "{plan:?}");
        // Paid for with a longer wait, the round goes whole to one worker.
        assert!(!plan.split);
        // The budget caps the wait even when no batch brings the load under the target.
        let tight = BatchPolicy {
            latency_budget: ms(10.0),
            ..split_ones
        };
        let capped = choose(&tight, 2, &curve, 960.0, 16);
        let call = curve.seconds(1.0 + 960.0 * capped.wait.as_secs_f64());
        assert!(
            capped.wait.as_secs_f64() + call <= 10e-3 + 1e-9,
            "{capped:?}"
        );
        assert!(capped.wait > ms(2.0), "{capped:?}");
        // Nothing fits: the floor, for the sessions there are.
        let hopeless = BatchPolicy {
            latency_budget: ms(4.0),
            ..split_ones
        };
        let floor = choose(&hopeless, 2, &curve, 960.0, 16);
        assert_eq!(
            floor,
            WaitPlan {
                wait: ms(2.0),
                batch: 3,
                split: true
            }
        );
    }

    #[test]
    fn a_longer_wait_must_save_a_fifth_of_the_cores() {
        // 4 sessions (240 ticks/s) where B = 2 costs 1.6x B = 1: waiting for a pair saves
        // under 15 % of the cores within the budget, so the floor stays.
        let fp32 = [(1, 9.4), (2, 15.0), (4, 26.0), (8, 48.0)];
        let curve = CostCurve::new(&fp32.map(|(b, t)| (b, ms(t))));
        let split_ones = BatchPolicy {
            min_shared: 1,
            ..policy()
        };
        let plan = choose(&split_ones, 2, &curve, 240.0, 4);
        assert_eq!(plan.wait, ms(2.0), "{plan:?}");
        assert!(plan.split);
    }

    #[test]
    fn the_expected_batch_never_exceeds_the_sessions_or_max_batch() {
        let curve = official_int8();
        let plan = choose(&policy(), 1, &curve, 960.0, 3);
        assert!(plan.batch <= 3, "{plan:?}");
        let small = BatchPolicy {
            max_batch: 2,
            ..policy()
        };
        assert!(choose(&small, 1, &curve, 5000.0, 100).batch <= 2);
    }

    #[test]
    fn off_or_unmeasured_means_the_fixed_rule() {
        let off = BatchPolicy {
            latency_budget: Duration::ZERO,
            ..policy()
        };
        let fixed = WaitPlan {
            wait: ms(2.0),
            batch: 64,
            split: true,
        };
        assert_eq!(choose(&off, 2, &official_int8(), 960.0, 16), fixed);
        assert_eq!(choose(&policy(), 2, &CostCurve::new(&[]), 960.0, 16), fixed);
        // A floor above the budget leaves nothing to choose: the floor, for the sessions
        // there are (a lone session is not kept waiting for partners).
        let long_floor = BatchPolicy {
            max_wait: ms(30.0),
            ..policy()
        };
        let plan = choose(&long_floor, 2, &official_int8(), 60.0, 1);
        assert_eq!(
            plan,
            WaitPlan {
                wait: ms(30.0),
                batch: 1,
                split: true
            }
        );
    }

    #[test]
    fn a_ticks_wait_splits_into_waiting_for_partners_and_for_a_worker() {
        let t0 = Instant::now();
        let mut clock = BusyClock::default();
        // Ready at t0 with a worker free; all workers busy from 3 ms to 8 ms; dispatched at
        // 10 ms: 5 ms queueing, 5 ms waiting for partners.
        let mark = clock.mark(t0);
        clock.set(true, t0 + ms(3.0));
        clock.set(true, t0 + ms(5.0));
        clock.set(false, t0 + ms(8.0));
        clock.set(false, t0 + ms(9.0));
        let at = t0 + ms(10.0);
        assert_eq!(mark.batch_wait(at, clock.reading(at)), ms(5.0));
        // Ready while every worker was busy: its wait until they free is queueing.
        clock.set(true, at);
        let late = clock.mark(at + ms(1.0));
        let dispatched = at + ms(4.0);
        assert_eq!(clock.reading(dispatched), ms(9.0));
        assert_eq!(
            late.batch_wait(dispatched, clock.reading(dispatched)),
            ms(0.0)
        );
    }

    #[test]
    fn the_pacer_chooses_again_only_when_its_plan_is_stale() {
        let policy = policy();
        let t0 = Instant::now();
        let mut pacer = Pacer::new(&policy);
        assert_eq!(pacer.plan(t0, &policy, 2, 16), WaitPlan::fixed(&policy));
        pacer.measured(&[(1, ms(2.1)), (2, ms(2.6)), (4, ms(4.0)), (8, ms(10.7))]);
        // One session arriving: chosen at once after new timings.
        pacer.ticks_ready(1, t0);
        let first = pacer.plan(t0, &policy, 2, 1);
        assert_eq!(first.batch, 1);
        // A crowd arrives: the old plan holds until it is REPLAN_EVERY old.
        for i in 0..500 {
            pacer.ticks_ready(1, t0 + Duration::from_micros(i * 20));
        }
        assert_eq!(pacer.plan(t0 + ms(10.0), &policy, 2, 16), first);
        let later = pacer.plan(t0 + REPLAN_EVERY, &policy, 2, 16);
        assert!(later.batch > 1, "{later:?}");
        assert_eq!(pacer.current(), later);
    }
}

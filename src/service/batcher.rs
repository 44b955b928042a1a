//! Cross-session batching policy: which ready sessions go into the next model call. Pure
//! bookkeeping (no tasks, no clocks of its own) so the rules are unit-tested directly.
//!
//! A batch holds at most one request per session; a backlogged session sends its pending ticks
//! as one multi-frame chunk, and all requests in a batch share the chunk length T. Sessions
//! ready together are shared across the idle workers, so a burst is stepped on every core.

use std::collections::VecDeque;
use std::time::Duration;

use tokio::time::Instant;

use crate::service::session_id::SessionId;

/// Smallest part of a batch split off for another idle worker until the workers have timed
/// the model (`min_shared_batch`). A model call streams every weight once whatever its rows,
/// so at small batches halving one saves little time; at larger ones two halves on two cores
/// finish in about half the time of one.
pub const MIN_SHARED_BATCH: usize = 8;

/// A split must save at least this share of a call's time: two half batches take two cores,
/// and a second worker busy with a half is not free for the next tick's batch.
const SPLIT_GAIN: f64 = 0.8;

#[derive(Debug, Clone, Copy)]
pub struct BatchPolicy {
    pub max_batch: usize,
    /// The oldest tick's wait for partners while the workers have headroom (`--max-wait-ms`);
    /// without a latency budget, always.
    pub max_wait: Duration,
    /// Longest a tick may spend waiting for partners plus in its model call
    /// (`--latency-budget-ms`; `batch_wait::choose`). Zero: the fixed `max_wait`, for a full
    /// batch.
    pub latency_budget: Duration,
    pub max_chunk: usize,
    /// Smallest part worth a worker of its own (`MIN_SHARED_BATCH`, then from the model's
    /// measured call times, `min_shared_batch`).
    pub min_shared: usize,
}

/// The smallest part `p` for which two calls of `p` rows, in parallel, finish in at most
/// `SPLIT_GAIN` of one call of `2p`; `costs` are (batch size, time of one single-frame call),
/// as a worker measured them at warm-up. None when no measured pair pays (never split).
pub fn min_shared_batch(costs: &[(usize, Duration)]) -> Option<usize> {
    let cost = |b: usize| costs.iter().find(|(size, _)| *size == b).map(|(_, t)| *t);
    let mut sizes: Vec<usize> = costs.iter().map(|(b, _)| *b).collect();
    sizes.sort_unstable();
    sizes.into_iter().find(|&p| match (cost(p), cost(2 * p)) {
        (Some(half), Some(whole)) => half.as_secs_f64() <= SPLIT_GAIN * whole.as_secs_f64(),
        _ => false,
    })
}

impl BatchPolicy {
    /// Chunk length for a session with `pending` ready ticks: the largest power of two not
    /// above `min(pending, max_chunk)`. Few distinct lengths keep catching-up sessions in
    /// shared batches instead of one model call per backlog size.
    pub fn chunk_len(&self, pending: usize) -> usize {
        let cap = pending.min(self.max_chunk).max(1);
        1 << (usize::BITS - 1 - cap.leading_zeros())
    }

    /// Most sessions for the next call when `queued` sessions wait and `idle_workers` workers
    /// are free: an even share per worker, in parts of at least `min_shared`.
    pub fn share(&self, queued: usize, idle_workers: usize) -> usize {
        let parts = idle_workers.min(queued / self.min_shared.max(1)).max(1);
        queued.div_ceil(parts).clamp(1, self.max_batch)
    }

    /// Every (batch sizes, chunk lengths) this policy can ask a model call for, so workers can
    /// optimise those plans before serving instead of stalling sessions on first use.
    pub fn plan_sizes(&self) -> (Vec<usize>, Vec<usize>) {
        let powers_of_two = || std::iter::successors(Some(1usize), |&p| p.checked_mul(2));
        // The model rounds a batch up to its bucket, so the largest plan is the bucket of
        // max_batch; chunk lengths are the powers of two `chunk_len` can return.
        let largest = crate::model::batch_bucket(self.max_batch);
        let batches = powers_of_two().take_while(|&b| b <= largest).collect();
        let frames = powers_of_two()
            .take_while(|&t| t <= self.max_chunk.max(1))
            .collect();
        (batches, frames)
    }
}

/// When a round of model calls is due: `batch` sessions are queued, or the oldest tick has
/// waited `wait` (`batch_wait::choose` picks both from the load).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WaitPlan {
    pub wait: Duration,
    pub batch: usize,
    /// A round is shared across the idle workers (`BatchPolicy::share`); else one that waited
    /// past `max_wait` goes whole to one of them (catch-up chunks are shared still).
    pub split: bool,
}

impl WaitPlan {
    /// The rule without measurements: `max_wait`, for a full batch, shared.
    pub fn fixed(policy: &BatchPolicy) -> Self {
        WaitPlan {
            wait: policy.max_wait,
            batch: policy.max_batch,
            split: true,
        }
    }
}

/// One model call to make: these sessions, `frames` ticks each.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BatchPlan {
    pub frames: usize,
    pub sessions: Vec<SessionId>,
}

/// Sessions with ready ticks that are not in a model call, oldest first.
#[derive(Debug, Default)]
pub struct ReadyQueue {
    queue: VecDeque<(SessionId, Instant)>,
}

impl ReadyQueue {
    /// Queues a session whose oldest pending tick became ready at `since`. The caller queues a
    /// session at most once (when it has ticks and no model call in flight).
    pub fn push(&mut self, id: SessionId, since: Instant) {
        self.queue.push_back((id, since));
    }

    pub fn is_empty(&self) -> bool {
        self.queue.is_empty()
    }

    /// When the oldest queued tick became ready.
    pub fn oldest(&self) -> Option<Instant> {
        self.queue.front().map(|(_, since)| *since)
    }

    /// When the oldest queued tick has waited the plan's wait.
    pub fn deadline(&self, plan: &WaitPlan) -> Option<Instant> {
        self.queue.front().map(|(_, since)| *since + plan.wait)
    }

    /// Whether a model call should start now: the plan's batch is waiting, or the oldest tick
    /// has waited long enough.
    pub fn is_due(&self, now: Instant, plan: &WaitPlan) -> bool {
        self.queue.len() >= plan.batch.max(1) || self.deadline(plan).is_some_and(|d| d <= now)
    }

    /// The chunk length the next batch would have (its oldest live session's), dropping gone
    /// sessions from the front.
    pub fn next_frames(
        &mut self,
        policy: &BatchPolicy,
        pending: impl Fn(SessionId) -> Option<usize>,
    ) -> Option<usize> {
        while let Some(&(id, _)) = self.queue.front() {
            match pending(id) {
                Some(ticks) if ticks > 0 => return Some(policy.chunk_len(ticks)),
                _ => {
                    self.queue.pop_front();
                }
            }
        }
        None
    }

    /// Takes the next batch for one of `idle_workers` free workers: the oldest session fixes
    /// T, then the oldest sessions sharing that chunk length join it up to the worker's share
    /// (`BatchPolicy::share`). `pending` gives a queued session's ready ticks, or None for a
    /// session that has gone (its entry is dropped).
    pub fn next_batch(
        &mut self,
        policy: &BatchPolicy,
        idle_workers: usize,
        pending: impl Fn(SessionId) -> Option<usize>,
    ) -> Option<BatchPlan> {
        self.queue
            .retain(|(id, _)| pending(*id).is_some_and(|ticks| ticks > 0));
        let (first, _) = *self.queue.front()?;
        let frames = policy.chunk_len(pending(first)?);
        let limit = policy.share(self.queue.len(), idle_workers);
        let mut sessions = Vec::with_capacity(limit);
        self.queue.retain(|(id, _)| {
            let joins = sessions.len() < limit
                && pending(*id).is_some_and(|p| policy.chunk_len(p) == frames);
            if joins {
                sessions.push(*id);
            }
            !joins
        });
        Some(BatchPlan { frames, sessions })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    fn policy() -> BatchPolicy {
        BatchPolicy {
            max_batch: 3,
            max_wait: Duration::from_millis(2),
            latency_budget: Duration::ZERO,
            max_chunk: 8,
            min_shared: MIN_SHARED_BATCH,
        }
    }

    #[test]
    fn the_split_threshold_follows_the_measured_call_times() {
        let ms = |v: f64| Duration::from_secs_f64(v / 1e3);
        // Bound by streaming the weights up to 4 rows, by arithmetic beyond: halves of 2 and 4
        // save too little, halves of 8 (parts of 4) and more pay.
        let streaming = [
            (1, 6.6),
            (2, 7.0),
            (4, 8.0),
            (8, 19.0),
            (16, 34.0),
            (32, 63.0),
        ];
        let costs: Vec<_> = streaming.iter().map(|&(b, t)| (b, ms(t))).collect();
        assert_eq!(min_shared_batch(&costs), Some(4));
        // Linear in the rows: any split pays.
        let linear: Vec<_> = [1, 2, 4, 8].iter().map(|&b| (b, ms(b as f64))).collect();
        assert_eq!(min_shared_batch(&linear), Some(1));
        // Flat: none does, and a lone size says nothing.
        let flat: Vec<_> = [1, 2, 4].iter().map(|&b| (b, ms(5.0))).collect();
        assert_eq!(min_shared_batch(&flat), None);
        assert_eq!(min_shared_batch(&[(4, ms(1.0))]), None);
    }

    #[test]
    fn plan_sizes_cover_every_batch_bucket_and_chunk_length() {
        let wide = BatchPolicy {
            max_batch: 64,
            ..policy()
        };
        let (batches, frames) = wide.plan_sizes();
        assert_eq!(frames, [1, 2, 4, 8]);
        // Buckets round a batch up to a power of two: 64 sessions need the 64 plan.
        assert_eq!(batches.last(), Some(&crate::model::batch_bucket(64)));
        assert_eq!(batches, [1, 2, 4, 8, 16, 32, 64]);
        let odd = BatchPolicy {
            max_batch: 5,
            max_chunk: 3,
            ..policy()
        };
        assert_eq!(odd.plan_sizes(), (vec![1, 2, 4, 8], vec![1, 2]));
    }

    #[test]
    fn chunk_lengths_are_capped_powers_of_two() {
        let p = policy();
        let lens: Vec<usize> = [1, 2, 3, 4, 7, 8, 9, 100].map(|n| p.chunk_len(n)).into();
        assert_eq!(lens, [1, 2, 2, 4, 4, 8, 8, 8]);
    }

    #[test]
    fn due_when_full_or_waited() {
        let p = WaitPlan::fixed(&policy());
        let t0 = Instant::now();
        let mut q = ReadyQueue::default();
        assert!(!q.is_due(t0, &p));
        q.push(SessionId(1), t0);
        assert!(!q.is_due(t0, &p));
        assert!(q.is_due(t0 + Duration::from_millis(2), &p));
        q.push(SessionId(2), t0);
        // A plan that expects two sessions is due with two.
        assert!(q.is_due(t0, &WaitPlan { batch: 2, ..p }));
        assert!(!q.is_due(t0, &p));
        q.push(SessionId(3), t0);
        assert!(q.is_due(t0, &p));
    }

    #[test]
    fn batches_group_by_chunk_length_oldest_first() {
        let p = policy();
        let t0 = Instant::now();
        let pending: HashMap<SessionId, usize> = [(1, 1), (2, 5), (3, 1), (4, 1), (5, 1), (6, 4)]
            .into_iter()
            .map(|(id, n)| (SessionId(id), n))
            .collect();
        let mut q = ReadyQueue::default();
        for id in 1..=6 {
            q.push(SessionId(id), t0);
        }
        let lookup = |id: SessionId| pending.get(&id).copied();
        let first = q.next_batch(&p, 1, lookup).unwrap();
        assert_eq!(first.frames, 1);
        assert_eq!(first.sessions, [SessionId(1), SessionId(3), SessionId(4)]);
        let second = q.next_batch(&p, 1, lookup).unwrap();
        assert_eq!(second.frames, 4);
        assert_eq!(second.sessions, [SessionId(2), SessionId(6)]);
        let third = q.next_batch(&p, 1, lookup).unwrap();
        assert_eq!(third.sessions, [SessionId(5)]);
        assert!(q.next_batch(&p, 1, lookup).is_none());
    }

    #[test]
    fn the_next_chunk_length_is_the_oldest_live_sessions() {
        let p = policy();
        let mut q = ReadyQueue::default();
        let t0 = Instant::now();
        for id in 1..=3 {
            q.push(SessionId(id), t0);
        }
        let pending = |id: SessionId| match id.0 {
            1 => None,
            2 => Some(5),
            _ => Some(1),
        };
        assert_eq!(q.next_frames(&p, pending), Some(4));
        // The gone session left the queue; the others stay for their batch.
        assert_eq!(
            q.next_batch(&p, 1, pending).unwrap().sessions,
            [SessionId(2)]
        );
        assert_eq!(q.next_frames(&p, pending), Some(1));
        assert_eq!(q.next_frames(&p, |_| None), None);
        assert!(q.is_empty());
    }

    #[test]
    fn gone_sessions_are_dropped() {
        let p = policy();
        let mut q = ReadyQueue::default();
        q.push(SessionId(7), Instant::now());
        assert!(q.next_batch(&p, 1, |_| None).is_none());
        assert!(q.is_empty());
    }

    #[test]
    fn a_burst_is_shared_across_idle_workers_in_worthwhile_parts() {
        let p = BatchPolicy {
            max_batch: 64,
            ..policy()
        };
        // 24 sessions ready at once (a relay's tick) on two idle workers: 12 each.
        assert_eq!(p.share(24, 2), 12);
        assert_eq!(p.share(25, 2), 13);
        // Too few to split into parts of 8: one call, or fewer parts than idle workers.
        assert_eq!(p.share(6, 2), 6);
        assert_eq!(p.share(9, 2), 9);
        assert_eq!(p.share(12, 4), 12);
        assert_eq!(p.share(16, 2), 8);
        assert_eq!(p.share(24, 4), 8);
        // One idle worker takes up to max_batch; a share never exceeds it.
        assert_eq!(p.share(24, 1), 24);
        assert_eq!(p.share(200, 2), 64);
        assert_eq!(p.share(0, 2), 1);

        let mut q = ReadyQueue::default();
        let t0 = Instant::now();
        for id in 0..24 {
            q.push(SessionId(id), t0);
        }
        let lookup = |_: SessionId| Some(1);
        let first = q.next_batch(&p, 2, lookup).unwrap();
        assert_eq!(first.sessions.len(), 12);
        assert_eq!(first.sessions[0], SessionId(0));
        // The second worker's turn: it is the last idle one and takes the rest.
        let second = q.next_batch(&p, 1, lookup).unwrap();
        assert_eq!(second.sessions.len(), 12);
        assert_eq!(second.sessions[0], SessionId(12));
    }
}

//! Per-session input-rate limits on the wall clock: a device produces frames, and the session
//! ticks, in real time, so a client far ahead of it is flooding, not tracking. Token buckets,
//! so that a burst after a network stall (a few seconds of frames at once) still goes through.

use tokio::time::Instant;

/// Ticks a second a session may produce, sustained: real time's 60, and catching up after a
/// stall at 1.5x real time.
pub const DEFAULT_MAX_TICK_RATE: f64 = 90.0;
/// Seconds of frames or ticks absorbed at once beyond the sustained rate.
pub const DEFAULT_BURST_S: f64 = 2.0;
/// `checkpoint` answers a second per session, sustained, and how many at once: each seals the
/// whole state (tens of KB, tens of microseconds on the store's task), and a client that keeps
/// its own token for a crash needs one every second or so, not one a frame.
pub const MAX_CHECKPOINT_RATE: f64 = 1.0;
pub const CHECKPOINT_BURST: f64 = 4.0;
/// Frames a second allowed per session: twice its declared rate, and never less than twice
/// the fastest common tracking rate (120 Hz, for clients that declare nothing) or than twice
/// the tick rate limit (so that raising that raises both).
pub fn max_frame_rate(expected_input_rate_hz: f64, max_tick_rate: f64) -> f64 {
    2.0 * expected_input_rate_hz.max(120.0).max(max_tick_rate)
}

/// A token bucket of `rate` tokens a second holding at most `rate * burst_s`.
#[derive(Debug, Clone)]
pub struct TokenBucket {
    rate: f64,
    capacity: f64,
    tokens: f64,
    updated: Instant,
}

impl TokenBucket {
    /// A full bucket.
    pub fn new(rate: f64, burst_s: f64, now: Instant) -> Self {
        let capacity = (rate * burst_s).max(1.0);
        TokenBucket {
            rate,
            capacity,
            tokens: capacity,
            updated: now,
        }
    }

    pub fn rate(&self) -> f64 {
        self.rate
    }

    fn refill(&mut self, now: Instant) {
        let elapsed = now.saturating_duration_since(self.updated).as_secs_f64();
        self.tokens = (self.tokens + elapsed * self.rate).min(self.capacity);
        self.updated = now;
    }

    /// Whether at least one token is there now.
    pub fn has_token(&mut self, now: Instant) -> bool {
        self.refill(now);
        self.tokens >= 1.0
    }

    /// Spends `n` tokens (the balance may go below zero: what a frame produced is paid later).
    pub fn spend(&mut self, n: f64, now: Instant) {
        self.refill(now);
        self.tokens -= n;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn a_bucket_allows_its_burst_then_its_rate() {
        let start = Instant::now();
        let mut bucket = TokenBucket::new(90.0, 2.0, start);
        let mut taken = 0;
        while bucket.has_token(start) {
            bucket.spend(1.0, start);
            taken += 1;
        }
        assert_eq!(taken, 180);
        // One second later: 90 more, no more.
        let later = start + Duration::from_secs(1);
        let mut more = 0;
        while bucket.has_token(later) {
            bucket.spend(1.0, later);
            more += 1;
        }
        assert_eq!(more, 90);
        // An overdraft is paid back before the next token.
        bucket.spend(45.0, later);
        assert!(!bucket.has_token(later + Duration::from_millis(500)));
        assert!(bucket.has_token(later + Duration::from_millis(520)));
    }

    #[test]
    fn frame_limits_follow_the_declared_rate_with_a_floor() {
        assert_eq!(max_frame_rate(0.0, 90.0), 240.0);
        assert_eq!(max_frame_rate(90.0, 90.0), 240.0);
        assert_eq!(max_frame_rate(500.0, 90.0), 1000.0);
        assert_eq!(max_frame_rate(90.0, 200.0), 400.0);
    }
}

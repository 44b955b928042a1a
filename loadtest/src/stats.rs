//! Summary statistics of the load test: nearest-rank percentiles of latency samples, means, and
//! the count of 60 Hz ticks a session should have received.

use serde::Serialize;

/// Latency percentiles of a set of samples, in milliseconds. Nearest-rank percentiles are
/// actual samples, so `p50 <= p95 <= p99 <= max` always holds.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct LatencySummary {
    pub count: usize,
    pub mean_ms: f64,
    pub p50_ms: f64,
    pub p95_ms: f64,
    pub p99_ms: f64,
    pub max_ms: f64,
}

impl LatencySummary {
    /// Summarises latencies given in microseconds (sorted in place). None without samples.
    pub fn from_micros(samples: &mut [u64]) -> Option<LatencySummary> {
        if samples.is_empty() {
            return None;
        }
        samples.sort_unstable();
        let ms = |us: u64| us as f64 / 1000.0;
        let sum: u128 = samples.iter().map(|&v| u128::from(v)).sum();
        Some(LatencySummary {
            count: samples.len(),
            mean_ms: sum as f64 / samples.len() as f64 / 1000.0,
            p50_ms: ms(nearest_rank(samples, 50.0)),
            p95_ms: ms(nearest_rank(samples, 95.0)),
            p99_ms: ms(nearest_rank(samples, 99.0)),
            max_ms: ms(samples[samples.len() - 1]),
        })
    }
}

/// The nearest-rank percentile `p` (0 < p <= 100) of ascending `sorted` samples: the smallest
/// sample with at least p % of the samples at or below it.
pub fn nearest_rank(sorted: &[u64], p: f64) -> u64 {
    assert!(!sorted.is_empty(), "a percentile needs samples");
    let rank = (p / 100.0 * sorted.len() as f64).ceil() as usize;
    sorted[rank.clamp(1, sorted.len()) - 1]
}

/// Mean of a running sum; 0 for no samples (a report field, not a division error).
pub fn mean(sum: f64, count: usize) -> f64 {
    if count == 0 {
        0.0
    } else {
        sum / count as f64
    }
}

/// Ticks the server emits for `frames` frames sent at `rate_hz` from device time 0: one per
/// 1/60 s up to the newest frame (it interpolates, never extrapolates), the first at time 0.
pub fn expected_ticks(frames: usize, rate_hz: f64, tick_rate_hz: f64) -> u64 {
    if frames == 0 {
        return 0;
    }
    let last_time_s = (frames - 1) as f64 / rate_hz;
    // The tolerance matches the resampler's: a frame within 1 us of a tick counts as at it.
    (last_time_s * tick_rate_hz + 1e-6).floor() as u64 + 1
}

/// Achieved rate of events seen at `first_s` and `last_s`: intervals over elapsed time, so a
/// steady 60 Hz stream reads 60 whatever its length. None for fewer than two events.
pub fn achieved_rate_hz(events: usize, first_s: f64, last_s: f64) -> Option<f64> {
    (events >= 2 && last_s > first_s).then(|| (events - 1) as f64 / (last_s - first_s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_of_one_to_hundred() {
        let mut samples: Vec<u64> = (1..=100).rev().map(|v| v * 1000).collect();
        let s = LatencySummary::from_micros(&mut samples).unwrap();
        assert_eq!(s.count, 100);
        assert_eq!(
            (s.p50_ms, s.p95_ms, s.p99_ms, s.max_ms),
            (50.0, 95.0, 99.0, 100.0)
        );
        assert!((s.mean_ms - 50.5).abs() < 1e-12);
    }

    #[test]
    fn percentiles_of_few_samples_are_samples() {
        let sorted = [10, 20, 30];
        assert_eq!(nearest_rank(&sorted, 50.0), 20);
        assert_eq!(nearest_rank(&sorted, 95.0), 30);
        assert_eq!(nearest_rank(&sorted, 1.0), 10);
        let mut one = [7_000];
        let s = LatencySummary::from_micros(&mut one).unwrap();
        assert_eq!((s.p50_ms, s.p99_ms, s.max_ms), (7.0, 7.0, 7.0));
        assert_eq!(LatencySummary::from_micros(&mut []), None);
    }

    #[test]
    fn expected_ticks_match_the_resampler_grid() {
        // 270 frames at 90 Hz end at 2.9889 s: ticks at 0, 1/60, ..., 179/60.
        assert_eq!(expected_ticks(270, 90.0, 60.0), 180);
        // At 60 Hz every frame lands on a tick.
        assert_eq!(expected_ticks(120, 60.0, 60.0), 120);
        // 72 Hz: 144 frames end at 143/72 = 1.986 s -> ticks 0..=119.
        assert_eq!(expected_ticks(144, 72.0, 60.0), 120);
        assert_eq!(expected_ticks(1, 90.0, 60.0), 1);
        assert_eq!(expected_ticks(0, 90.0, 60.0), 0);
    }

    #[test]
    fn rate_counts_intervals() {
        assert_eq!(achieved_rate_hz(61, 0.5, 1.5), Some(60.0));
        assert_eq!(achieved_rate_hz(1, 0.5, 0.5), None);
        assert_eq!(mean(0.0, 0), 0.0);
        assert_eq!(mean(9.0, 3), 3.0);
    }
}

//! The server's CPU over a run, from two scrapes of its `/metrics`: the model calls' CPU
//! (`hmdposer_model_cpu_seconds_total`) against the whole process's (`process_cpu_seconds_total`),
//! per model tick. That share is the "server overhead outside inference" the service is held to.

use std::net::SocketAddr;

use hmdposer::client::transport::http_get;
use hmdposer::service::metrics::sample_value;
use serde::Serialize;
use tokio::time::Instant;

/// One reading of the server's counters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CpuReading {
    pub process_s: f64,
    pub model_s: f64,
    pub ticks: f64,
    pub at: Instant,
}

/// The server's CPU between two readings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ServerCpu {
    /// Cores the server process used on average.
    pub cores: f64,
    /// Share of that CPU the model calls took (the worker threads inside calls), 0..=1.
    pub model_share: f64,
    /// Server CPU per model tick inside model calls and outside them, in us.
    pub model_us_per_tick: f64,
    pub outside_model_us_per_tick: f64,
    /// The server runs inside the load test (`--serve`), so the load generator's CPU counts as
    /// the server's and `model_share` is a lower bound.
    pub includes_load_generator: bool,
}

/// Reads the counters from the server's HTTP address; None when it cannot be reached or does
/// not report them (a server on another OS, an older build).
pub async fn read(http: SocketAddr) -> Option<CpuReading> {
    let (status, body) = http_get(http, "/metrics").await.ok()?;
    if status != 200 {
        return None;
    }
    parse(&body, Instant::now())
}

/// The three counters out of a Prometheus text exposition.
pub fn parse(metrics: &str, at: Instant) -> Option<CpuReading> {
    let sample = |name: &str| sample_value(metrics, name);
    Some(CpuReading {
        process_s: sample("process_cpu_seconds_total")?,
        model_s: sample("hmdposer_model_cpu_seconds_total")?,
        ticks: sample("hmdposer_model_ticks_total")?,
        at,
    })
}

impl ServerCpu {
    /// None when no time, CPU or tick passed between the readings.
    pub fn between(
        before: &CpuReading,
        after: &CpuReading,
        includes_load_generator: bool,
    ) -> Option<ServerCpu> {
        let wall = after.at.saturating_duration_since(before.at).as_secs_f64();
        let process = after.process_s - before.process_s;
        let model = (after.model_s - before.model_s).clamp(0.0, process.max(0.0));
        let ticks = after.ticks - before.ticks;
        if wall <= 0.0 || process <= 0.0 || ticks <= 0.0 {
            return None;
        }
        Some(ServerCpu {
            cores: process / wall,
            model_share: model / process,
            model_us_per_tick: model / ticks * 1e6,
            outside_model_us_per_tick: (process - model) / ticks * 1e6,
            includes_load_generator,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    const EXPOSITION: &str = "\
# HELP hmdposer_model_ticks Session ticks stepped through the model
# TYPE hmdposer_model_ticks counter
hmdposer_model_ticks_total 1000
hmdposer_model_cpu_seconds_total 0.75
# TYPE process_cpu_seconds counter
process_cpu_seconds_total 1.5
";

    #[test]
    fn the_split_is_model_cpu_against_process_cpu_per_tick() {
        let t0 = Instant::now();
        let before = parse(EXPOSITION, t0).unwrap();
        assert_eq!(
            (before.process_s, before.model_s, before.ticks),
            (1.5, 0.75, 1000.0)
        );
        let after = CpuReading {
            process_s: 3.5,
            model_s: 2.65,
            ticks: 2000.0,
            at: t0 + Duration::from_secs(2),
        };
        let cpu = ServerCpu::between(&before, &after, false).unwrap();
        assert!((cpu.cores - 1.0).abs() < 1e-9);
        assert!((cpu.model_share - 0.95).abs() < 1e-9);
        assert!((cpu.model_us_per_tick - 1900.0).abs() < 1e-6);
        assert!((cpu.outside_model_us_per_tick - 100.0).abs() < 1e-6);
        assert!(ServerCpu::between(&before, &before, false).is_none());
    }

    #[test]
    fn a_server_without_the_counters_gives_no_reading() {
        assert!(parse("hmdposer_model_ticks_total 5\n", Instant::now()).is_none());
        // A prefix of another metric's name is not that metric.
        let text = "process_cpu_seconds_total_x 1\nhmdposer_model_cpu_seconds_total 1\n\
                    hmdposer_model_ticks_total 1\n";
        assert!(parse(text, Instant::now()).is_none());
    }
}

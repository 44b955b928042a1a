//! The load test against an in-process server with the tiny fixture model on loopback: short
//! runs over gRPC (a stream per session, and `TrackMany` relays) and both WebSocket encodings
//! keep 60 Hz with every tick delivered, and a two-step ramp reports its steps and plots them.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use hmdposer::protocol::Encoding;
use hmdposer_loadtest::ramp::{run_ramp, RampSpec};
use hmdposer_loadtest::run::{load_motion, run_load, LoadSpec, MetricsSource, RunReport};
use hmdposer_loadtest::server::{Endpoint, InProcessServer, ServerKnobs};
use hmdposer_loadtest::svg::ramp_svg;

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures")
}

async fn fixture_server() -> InProcessServer {
    let knobs = ServerKnobs {
        body: Some(fixtures().join("kinematics/smplh_model.npz")),
        workers: Some(1),
        ..ServerKnobs::default()
    };
    InProcessServer::start(Some(&fixtures().join("model-tiny")), &knobs)
        .await
        .expect("the fixture server starts")
}

fn spec(url: String, encoding: Encoding, sessions: usize, seconds: f64) -> LoadSpec {
    LoadSpec {
        target: hmdposer::client::transport::Target::new(url),
        encoding,
        sessions,
        duration: Duration::from_secs_f64(seconds),
        rate_hz: 90.0,
        // Generous: the point is completeness and plausible numbers, not this machine's speed.
        budget: Duration::from_millis(250),
        motion: Arc::new(load_motion(None, 90.0).unwrap()),
        per_stream: 1,
        extras: Default::default(),
        metrics: None,
    }
}

fn assert_real_time(report: &RunReport) {
    let a = &report.aggregate;
    assert_eq!(a.sessions_refused, 0, "{report:#?}");
    assert_eq!(a.sessions_streamed, report.sessions);
    for s in &report.per_session {
        assert_eq!(s.frames_sent, 180, "session {}", s.index);
        // 180 frames at 90 Hz end at 1.989 s: ticks 0..=119.
        assert_eq!(s.expected_ticks, 120);
        assert_eq!(s.missing_ticks, 0, "session {}: {s:#?}", s.index);
        assert_eq!((s.tick_gaps, s.out_of_order), (0, 0), "session {}", s.index);
        assert_eq!(s.poses, 120);
        assert_eq!(s.unattributed_poses, 0);
        assert_eq!(s.errors, 0, "{:?}", s.error_samples);
        assert!(s.clean_close, "session {} closed: {}", s.index, s.closed);
        let rate = s.rate_hz.expect("a rate");
        // Over 2 s a first pose delayed by 100 ms moves the rate by 3 Hz, and a loaded CI
        // machine delays some: wide bounds, which a server at half rate still fails.
        assert!(
            (50.0..75.0).contains(&rate),
            "session {} at {rate} Hz",
            s.index
        );
        let l = s.latency.expect("latencies");
        assert_eq!(l.count, 120);
        assert!(l.p50_ms > 0.0);
        assert!(
            l.p50_ms <= l.p95_ms && l.p95_ms <= l.p99_ms && l.p99_ms <= l.max_ms,
            "{l:?}"
        );
        assert!(s.server_timings.total_us > 0.0);
    }
    let l = a.latency.expect("merged latencies");
    assert_eq!(l.count, 120 * report.sessions);
    assert!(l.p50_ms <= l.p95_ms && l.p95_ms <= l.p99_ms && l.p99_ms <= l.max_ms);
    assert!(a.min_rate_hz <= a.mean_rate_hz);
    assert!(a.server_timings.inference_us > 0.0);
    assert!(a.server_timings.total_us >= a.server_timings.inference_us);
    // Waiting for partners is a part of the wait before the call.
    assert!(a.server_timings.batch_wait_us <= a.server_timings.queue_us);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sessions_keep_sixty_hertz_over_every_transport() {
    let server = fixture_server().await;
    let grpc = spec(server.url(Endpoint::Grpc), Encoding::Json, 3, 2.0);
    let ws_json = spec(server.url(Endpoint::Ws), Encoding::Json, 2, 2.0);
    let ws_binary = spec(server.url(Endpoint::Ws), Encoding::Protobuf, 2, 2.0);
    // Two TrackMany streams of two sessions each.
    let relayed = LoadSpec {
        per_stream: 2,
        metrics: Some(MetricsSource {
            http: server.http,
            in_process: true,
        }),
        ..spec(server.url(Endpoint::Grpc), Encoding::Json, 4, 2.0)
    };
    // All four loads at once: eleven sessions on one server, four transports.
    let (grpc, ws_json, ws_binary, relayed) = tokio::join!(
        run_load(&grpc),
        run_load(&ws_json),
        run_load(&ws_binary),
        run_load(&relayed)
    );
    assert_eq!(grpc.transport, "grpc");
    assert_eq!(ws_json.transport, "ws-json");
    assert_eq!(ws_binary.transport, "ws-protobuf");
    assert_eq!(relayed.transport, "grpc-relay");
    assert_eq!(relayed.sessions_per_stream, 2);
    for report in [&grpc, &ws_json, &ws_binary, &relayed] {
        assert_real_time(report);
    }
    // Read from the server's /metrics (Linux clocks); the in-process server's CPU includes
    // the load's.
    if cfg!(target_os = "linux") {
        let cpu = relayed.server_cpu.expect("a CPU split");
        assert!(cpu.includes_load_generator);
        assert!(cpu.cores > 0.0, "{cpu:?}");
        assert!(cpu.model_share > 0.0 && cpu.model_share < 1.0, "{cpu:?}");
        assert!(cpu.model_us_per_tick > 0.0 && cpu.outside_model_us_per_tick > 0.0);
    }
    assert!(grpc.server_cpu.is_none(), "no metrics address, no split");
    server.stop().await.expect("the server stops cleanly");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn refused_sessions_are_counted_not_fatal() {
    let knobs = ServerKnobs {
        body: Some(fixtures().join("kinematics/smplh_model.npz")),
        workers: Some(1),
        max_sessions: Some(1),
        ..ServerKnobs::default()
    };
    let server = InProcessServer::start(Some(&fixtures().join("model-tiny")), &knobs)
        .await
        .unwrap();
    let report = run_load(&spec(server.url(Endpoint::Grpc), Encoding::Json, 3, 1.0)).await;
    let a = &report.aggregate;
    assert_eq!(
        (a.sessions_streamed, a.sessions_refused),
        (1, 2),
        "{report:#?}"
    );
    for s in report.per_session.iter().filter(|s| s.refused.is_some()) {
        assert_eq!(s.poses, 0);
    }
    server.stop().await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn ramp_reports_each_step_and_plots_it() {
    let server = fixture_server().await;
    let ramp = RampSpec {
        load: spec(server.url(Endpoint::Ws), Encoding::Protobuf, 1, 1.0),
        start: 1,
        step: 1,
        max: 2,
        min_rate_hz: 50.0,
    };
    let mut heard = Vec::new();
    let report = run_ramp(&ramp, |step| heard.push(step.sessions)).await;
    assert_eq!(
        heard,
        report.steps.iter().map(|s| s.sessions).collect::<Vec<_>>()
    );
    assert!(!report.steps.is_empty());
    assert_eq!(report.steps[0].sessions, 1);
    for step in &report.steps {
        assert_eq!(step.report.sessions, step.sessions);
        assert_eq!(step.report.per_session.len(), step.sessions);
    }
    // The knee is the last step that met the criteria, and every step before it met them.
    match report.knee {
        Some(knee) => assert!(report
            .steps
            .iter()
            .take_while(|s| s.met())
            .any(|s| s.sessions == knee)),
        None => assert!(!report.steps[0].met()),
    }
    let points: Vec<_> = report.steps.iter().map(|s| s.plot_point()).collect();
    let svg = ramp_svg(&points, 50.0, 250.0, "test ramp");
    assert_eq!(svg.matches("<circle").count(), 4 * report.steps.len());
    server.stop().await.unwrap();
}

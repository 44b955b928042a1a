//! Whole-server test under load: 64 concurrent sessions are served in shared model calls
//! (asserted through the batch-size histogram in /metrics), each receiving its own ticks in
//! order.

use crate::server_support::*;
use hmdposer::protocol::Encoding;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sixty_four_sessions_share_batches() {
    let server = TestServer::start(limits()).await;
    let frames = frames_90hz(90);
    let mut sessions = Vec::new();
    for i in 0..64 {
        // Half over gRPC, half over WebSocket: both front ends feed the same batcher.
        let url = if i % 2 == 0 {
            server.grpc_url()
        } else {
            server.ws_url()
        };
        let frames = frames.clone();
        sessions.push(tokio::spawn(async move {
            stream_session(&url, Encoding::Protobuf, start_params(), &frames).await
        }));
    }
    let expected = replay(&frames, &start_params());
    for session in sessions {
        let (poses, _, _) = session.await.unwrap();
        assert_matches_replay(&poses, &expected);
    }
    let metrics = server.metrics().await;
    let single = metric_value(&metrics, "hmdposer_batch_sessions_bucket{le=\"1.0\"}").unwrap();
    let batches = metric_value(&metrics, "hmdposer_batch_sessions_count").unwrap();
    assert!(
        batches > single,
        "every one of {batches} model calls held a single session"
    );
    // Every tick's wait is split: the part with a worker free (waiting for partners) is
    // within the whole, and the batcher's wait is between --max-wait-ms and the budget.
    let metric = |name: &str| metric_value(&metrics, name).unwrap();
    assert_eq!(
        metric("hmdposer_batch_wait_seconds_count"),
        metric("hmdposer_queue_wait_seconds_count")
    );
    assert!(metric("hmdposer_batch_wait_seconds_sum") <= metric("hmdposer_queue_wait_seconds_sum"));
    let wait = metric("hmdposer_batch_wait_target_seconds");
    let limits = limits();
    assert!(
        (limits.max_wait.as_secs_f64()..=limits.latency_budget.as_secs_f64()).contains(&wait),
        "{wait}"
    );
    let ticks = metric_value(&metrics, "hmdposer_model_ticks_total").unwrap();
    assert_eq!(ticks, (64 * expected.len()) as f64);
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    server.stop().await;
}

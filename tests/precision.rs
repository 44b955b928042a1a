//! `--precision` end to end: the server picks the runtime a precision asks for on this CPU,
//! says so in `/v1/model`, and serves with it; a precision that contradicts `--runtime` is
//! refused at start with both named.

use crate::server_support::*;
use hmdposer::cli::NamedOr;
use hmdposer::client::transport::http_get;
use hmdposer::model::{default_model_dir, Precision, PrecisionChoice, Runtime};
use hmdposer::protocol::Encoding;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn precision_auto_serves_the_fastest_runtime_of_this_cpu() {
    // Which runtime that is on this CPU is pinned by the unit test beside `Runtime::resolve`;
    // here the server must serve it.
    let dir = default_model_dir().unwrap();
    let expected = Runtime::resolve(&dir, None, Some(PrecisionChoice::Fastest)).unwrap();
    assert_ne!(expected, Runtime::Tract);
    let mut config = config(limits());
    config.model.precision = Some(NamedOr(None));
    let server = TestServer::start_config(config).await;
    let (status, body) = http_get(server.http, "/v1/model").await.unwrap();
    assert_eq!(status, 200);
    let info: serde_json::Value = serde_json::from_str(&body).unwrap();
    assert_eq!(info["runtime"], expected.name(), "{body}");
    // It serves: a session streams to its end on the chosen runtime.
    let frames = frames_90hz(30);
    let (poses, _, _) = stream_session(
        &server.grpc_url(),
        Encoding::Protobuf,
        start_params(),
        &frames,
    )
    .await;
    assert!(!poses.is_empty());
    server.stop().await;
}

#[test]
fn a_runtime_and_a_precision_that_disagree_are_refused() {
    let mut config = config(limits());
    config.model.runtime = NamedOr(Some(Runtime::Native));
    config.model.precision = Some(NamedOr(Some(Precision::Int8)));
    let error = config.model.open().unwrap_err().to_string();
    assert!(
        error.contains("native runtime computes in fp32, not int8"),
        "{error}"
    );
}

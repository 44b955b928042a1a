//! Whole-server test over gRPC: a session's poses equal replay's, model info, health and
//! reflection, and semantically malformed messages are rejected without ending the session.

use crate::server_support::*;
use hmdposer::protocol::proto as pb;
use hmdposer::protocol::proto::pose_tracker_client::PoseTrackerClient;
use hmdposer::protocol::Encoding;
use hmdposer::protocol::{self, JsonServerMessage, NoticeKind};
use tokio_stream::StreamExt;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn grpc_session_matches_replay() {
    let server = TestServer::start(limits()).await;
    let frames = frames_90hz(270);
    let params = start_params();
    let (poses, others, closed) =
        stream_session(&server.grpc_url(), Encoding::Json, params.clone(), &frames).await;
    assert!(
        matches!(others[0], JsonServerMessage::Accepted(_)),
        "{others:?}"
    );
    // The start named no scenario: the first frame decides, and a notice says which.
    assert!(
        matches!(&others[1..], [JsonServerMessage::Notice(n)]
            if n.kind == NoticeKind::Scenario && n.message == "hmd"),
        "the acceptance and the inferred scenario only: {others:?}"
    );
    assert!(closed.contains("OK"), "{closed}");
    // 270 frames at 90 Hz span 2.99 s: 180 ticks at 60 Hz.
    assert!(poses.len() >= 179, "{} poses", poses.len());
    assert_matches_replay(&poses, &replay(&frames, &params));
    server.wait_metric("hmdposer_sessions_live", 0.0).await;
    // The CPU the model calls took, against the whole process's: what the load test's
    // inference share is computed from (Linux clocks; other systems report neither).
    if cfg!(target_os = "linux") {
        let metrics = server.metrics().await;
        let model_cpu = metric_value(&metrics, "hmdposer_model_cpu_seconds_total").unwrap();
        let process_cpu = metric_value(&metrics, "process_cpu_seconds_total").unwrap();
        assert!(model_cpu > 0.0, "{model_cpu}");
        assert!(model_cpu < process_cpu, "{model_cpu} of {process_cpu}");
    }
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn model_info_health_and_reflection() {
    let server = TestServer::start(limits()).await;
    let endpoint = format!("http://{}", server.grpc);
    let mut client = PoseTrackerClient::connect(endpoint.clone()).await.unwrap();
    let info = client
        .get_model_info(pb::GetModelInfoRequest {})
        .await
        .unwrap()
        .into_inner();
    assert_eq!(info.frame_rate_hz, 60.0);
    assert_eq!(info.body.unwrap().joint_count, 22);

    // The generated health and reflection clients come without a `connect` helper.
    let channel = tonic::transport::Endpoint::from_shared(endpoint)
        .unwrap()
        .connect()
        .await
        .unwrap();
    let mut health = tonic_health::pb::health_client::HealthClient::new(channel.clone());
    for service in ["", "hmdposer.v1.PoseTracker"] {
        let status = health
            .check(tonic_health::pb::HealthCheckRequest {
                service: service.into(),
            })
            .await
            .unwrap()
            .into_inner()
            .status;
        assert_eq!(
            status,
            tonic_health::pb::health_check_response::ServingStatus::Serving as i32
        );
    }

    use tonic_reflection::pb::v1::server_reflection_client::ServerReflectionClient;
    use tonic_reflection::pb::v1::server_reflection_request::MessageRequest;
    use tonic_reflection::pb::v1::server_reflection_response::MessageResponse;
    let mut reflection = ServerReflectionClient::new(channel.clone());
    let request = tonic_reflection::pb::v1::ServerReflectionRequest {
        host: String::new(),
        message_request: Some(MessageRequest::ListServices(String::new())),
    };
    let mut answers = reflection
        .server_reflection_info(tokio_stream::once(request))
        .await
        .unwrap()
        .into_inner();
    let answer = answers.next().await.unwrap().unwrap();
    let Some(MessageResponse::ListServicesResponse(list)) = answer.message_response else {
        panic!("unexpected reflection answer {answer:?}");
    };
    let names: Vec<String> = list.service.into_iter().map(|s| s.name).collect();
    assert!(
        names.contains(&"hmdposer.v1.PoseTracker".to_owned()),
        "{names:?}"
    );
    assert!(
        names.contains(&"grpc.health.v1.Health".to_owned()),
        "{names:?}"
    );

    // ghz and older grpcurl builds only speak the v1alpha reflection protocol.
    use tonic_reflection::pb::v1alpha as alpha;
    let mut reflection = alpha::server_reflection_client::ServerReflectionClient::new(channel);
    let request = alpha::ServerReflectionRequest {
        host: String::new(),
        message_request: Some(
            alpha::server_reflection_request::MessageRequest::ListServices(String::new()),
        ),
    };
    let answer = reflection
        .server_reflection_info(tokio_stream::once(request))
        .await
        .unwrap()
        .into_inner()
        .next()
        .await
        .unwrap()
        .unwrap();
    let Some(alpha::server_reflection_response::MessageResponse::ListServicesResponse(list)) =
        answer.message_response
    else {
        panic!("unexpected v1alpha reflection answer {answer:?}");
    };
    assert!(list
        .service
        .iter()
        .any(|s| s.name == "hmdposer.v1.PoseTracker"));
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn grpc_rejects_bad_messages_and_continues() {
    let server = TestServer::start(limits()).await;
    let mut client = PoseTrackerClient::connect(format!("http://{}", server.grpc))
        .await
        .unwrap();
    use pb::client_message::Message as M;
    let frames = frames_90hz(30);
    // Between frames 10 and 11, so only the missing head is wrong with it.
    let mut headless = protocol::frame_to_proto(&frames[10]);
    headless.time_s += 0.5 / 90.0;
    headless.head = None;
    let mut messages = vec![pb::ClientMessage {
        message: Some(M::Start(protocol::start_to_proto(&start_params()))),
    }];
    for (i, frame) in frames.iter().enumerate() {
        messages.push(pb::ClientMessage {
            message: Some(M::Frame(protocol::frame_to_proto(frame))),
        });
        if i == 10 {
            messages.push(pb::ClientMessage { message: None });
            messages.push(pb::ClientMessage {
                message: Some(M::Frame(headless)),
            });
        }
    }
    messages.push(pb::ClientMessage {
        message: Some(M::End(pb::End {})),
    });
    let mut replies = client
        .track(tokio_stream::iter(messages))
        .await
        .unwrap()
        .into_inner();
    let mut errors = Vec::new();
    let mut poses = Vec::new();
    while let Some(reply) = replies.message().await.unwrap() {
        match reply.message.unwrap() {
            pb::server_message::Message::Error(e) => errors.push(e),
            pb::server_message::Message::Pose(p) => poses.push(p.tick_index),
            _ => {}
        }
    }
    assert_eq!(errors.len(), 2, "{errors:?}");
    assert_eq!(errors[0].code, pb::ErrorCode::InvalidMessage as i32);
    assert_eq!(errors[1].code, pb::ErrorCode::InvalidFrame as i32);
    assert_eq!(errors[1].field, "head");
    // The session went on: every tick of the 30 valid frames arrived, in order.
    let expected: Vec<u64> = (0..poses.len() as u64).collect();
    assert_eq!(poses, expected);
    assert!(poses.len() >= 19, "{} poses", poses.len());
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn first_message_must_be_start() {
    let server = TestServer::start(limits()).await;
    let mut client = PoseTrackerClient::connect(format!("http://{}", server.grpc))
        .await
        .unwrap();
    let frame = pb::ClientMessage {
        message: Some(pb::client_message::Message::Frame(
            protocol::frame_to_proto(&frames_90hz(1)[0]),
        )),
    };
    let status = client
        .track(tokio_stream::iter(vec![frame]))
        .await
        .unwrap_err();
    assert_eq!(status.code(), tonic::Code::InvalidArgument);
    assert!(status.message().contains("start"), "{status}");
    server.stop().await;
}

/// What `hmdposer serve` with no model flags runs: the embedded default model and open body.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_embedded_default_model_serves_with_no_files() {
    let server = TestServer::start_with(None, None, limits()).await;
    let mut client = PoseTrackerClient::connect(format!("http://{}", server.grpc))
        .await
        .unwrap();
    let info = client
        .get_model_info(pb::GetModelInfoRequest {})
        .await
        .unwrap()
        .into_inner();
    assert_eq!(info.provenance, "trained-by-hmdposer");
    assert_eq!(info.body.unwrap().file, "body.npz");

    let frames = frames_90hz(90);
    let (poses, _, closed) =
        stream_session(&server.grpc_url(), Encoding::Json, start_params(), &frames).await;
    assert!(closed.contains("OK"), "{closed}");
    assert!(poses.len() >= 59, "{} poses", poses.len());
    // A standing user: the head joint sits at the measured head, the pelvis below it.
    let last = poses.last().unwrap();
    let joints = last.joints.as_ref().expect("joints were selected");
    let head_y = frames.last().unwrap().head.unwrap().position[1];
    assert!(
        (joints[15][1] - head_y).abs() < 0.05,
        "head joint {:?}",
        joints[15]
    );
    assert!(joints[0][1] < joints[15][1] - 0.3, "pelvis {:?}", joints[0]);
    server.stop().await;
}

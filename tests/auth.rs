//! API keys: a server with tenants refuses unauthenticated gRPC calls (UNAUTHENTICATED) and
//! WebSocket upgrades and `/v1/model` (401) before any session work, lets keys in by header or,
//! for browsers, by subprotocol, holds each tenant to its session quota (PERMISSION_DENIED)
//! and never echoes a key.

use std::sync::Arc;

use futures_util::{SinkExt, StreamExt};
use hmdposer::client::transport::{self, http_get, Received};
use hmdposer::protocol::{
    self, proto as pb, Encoding, Inbound, JsonClientMessage, JsonServerMessage,
};
use hmdposer::service::auth::{self, ApiKeys, Authenticator};
use tokio_tungstenite::tungstenite::client::IntoClientRequest;
use tokio_tungstenite::tungstenite::{Error as WsError, Message};

use crate::server_support::*;

async fn server_with_tenant(max_sessions: usize) -> (TestServer, String) {
    let (key, tenant) = auth::new_key("room-7", max_sessions).unwrap();
    let mut config = config(limits());
    let keys = ApiKeys::new(vec![tenant]).unwrap();
    config.auth = Some(Arc::new(Authenticator::new(Some(keys), None).unwrap()));
    (TestServer::start_config(config).await, key)
}

async fn ws_upgrade(
    server: &TestServer,
    header: Option<(&'static str, String)>,
) -> Result<Option<String>, u16> {
    let mut request = server.ws_url().into_client_request().unwrap();
    if let Some((name, value)) = header {
        request.headers_mut().insert(name, value.parse().unwrap());
    }
    match tokio_tungstenite::connect_async(request).await {
        Ok((_, response)) => Ok(response
            .headers()
            .get("sec-websocket-protocol")
            .map(|v| v.to_str().unwrap().to_owned())),
        Err(WsError::Http(response)) => Err(response.status().as_u16()),
        Err(other) => panic!("{other}"),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn without_a_valid_key_nothing_is_served() {
    let (server, key) = server_with_tenant(4).await;
    assert_eq!(ws_upgrade(&server, None).await, Err(401));
    let wrong = Some(("authorization", "Bearer hmdp_wrong".to_owned()));
    assert_eq!(ws_upgrade(&server, wrong).await, Err(401));
    let (status, body) = http_get(server.http, "/v1/model").await.unwrap();
    assert_eq!(status, 401, "{body}");

    let mut client =
        pb::pose_tracker_client::PoseTrackerClient::connect(format!("http://{}", server.grpc))
            .await
            .unwrap();
    let status = client
        .get_model_info(pb::GetModelInfoRequest {})
        .await
        .unwrap_err();
    assert_eq!(status.code(), tonic::Code::Unauthenticated);
    let start = protocol::client_message_to_proto(Inbound::Start(start_params()));
    let status = client
        .track(tokio_stream::iter(vec![start]))
        .await
        .unwrap_err();
    assert_eq!(status.code(), tonic::Code::Unauthenticated);
    assert!(!status.message().contains(&key));
    // Health stays open for the orchestrator's probes.
    assert_eq!(http_get(server.http, "/healthz").await.unwrap().0, 200);
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_key_opens_sessions_on_every_transport() {
    let (server, key) = server_with_tenant(4).await;
    let frames = frames_90hz(30);
    let expected = replay(&frames, &start_params());
    for (url, encoding) in [
        (server.grpc_url(), Encoding::Protobuf),
        (server.ws_url(), Encoding::Json),
    ] {
        let target = transport::Target {
            api_key: Some(key.clone()),
            ..transport::Target::new(url)
        };
        let connection = transport::connect_to(&target, encoding, Inbound::Start(start_params()))
            .await
            .unwrap();
        let (poses, others, _) = stream_frames(connection, frames.clone()).await;
        assert_matches_replay(&poses, &expected);
        let Some(JsonServerMessage::Accepted(accepted)) = others.first() else {
            panic!("{others:?}");
        };
        assert_eq!(accepted.model.auth, "api-key");
    }
    // A browser offers the key as a subprotocol, with ours, which the server selects.
    let offered = format!(
        "{}, {}{key}",
        auth::SUBPROTOCOL,
        auth::BEARER_SUBPROTOCOL_PREFIX
    );
    let selected = ws_upgrade(&server, Some(("sec-websocket-protocol", offered))).await;
    assert_eq!(selected, Ok(Some(auth::SUBPROTOCOL.to_owned())));
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_tenant_is_held_to_its_quota() {
    let (server, key) = server_with_tenant(2).await;
    let target = transport::Target {
        api_key: Some(key.clone()),
        ..transport::Target::new(server.grpc_url())
    };
    let open =
        || transport::connect_to(&target, Encoding::Protobuf, Inbound::Start(start_params()));
    let mut held = Vec::new();
    for _ in 0..2 {
        let mut connection = open().await.unwrap();
        // Accepted: the session is open.
        assert!(matches!(
            connection.receive.recv().await,
            Some(Received::Message(JsonServerMessage::Accepted(_)))
        ));
        held.push(connection);
    }
    let Err(refused) = open().await else {
        panic!("a third session was opened");
    };
    assert!(
        format!("{refused:?}").contains("PermissionDenied"),
        "{refused:?}"
    );
    // Over WebSocket: the error, then 1008.
    let mut request = server.ws_url().into_client_request().unwrap();
    request
        .headers_mut()
        .insert("authorization", format!("Bearer {key}").parse().unwrap());
    let (mut socket, _) = tokio_tungstenite::connect_async(request).await.unwrap();
    let start = JsonClientMessage::Start(protocol::start_to_json(&start_params()));
    socket.send(text(&start)).await.unwrap();
    let (mut code, mut error) = (None, None);
    while let Some(Ok(message)) = socket.next().await {
        match message {
            Message::Text(t) => {
                if let JsonServerMessage::Error(e) = serde_json::from_str(&t).unwrap() {
                    error = Some(e.code);
                }
            }
            Message::Close(frame) => {
                code = frame.map(|f| u16::from(f.code));
                break;
            }
            _ => {}
        }
    }
    assert_eq!(
        (error.as_deref(), code),
        (Some("permission_denied"), Some(1008))
    );
    // A freed slot serves again.
    drop(held.pop());
    server.wait_metric("hmdposer_sessions_live", 1.0).await;
    let mut again = open().await.unwrap();
    assert!(matches!(
        again.receive.recv().await,
        Some(Received::Message(JsonServerMessage::Accepted(_)))
    ));
    server.stop().await;
}

/// With an admin port, `/metrics` leaves the public HTTP port; the probes answer on both, the
/// admin port serves no sessions, and `POST /admin/drain` stops admitting them.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_admin_port_takes_metrics_off_the_public_one() {
    let server = AdminServer::spawn(config(limits())).await;
    let (http, admin) = (server.http, server.admin);
    let mut ready = false;
    for _ in 0..500 {
        if let Ok((200, _)) = http_get(admin, "/readyz").await {
            ready = true;
            break;
        }
        tokio::time::sleep(std::time::Duration::from_millis(20)).await;
    }
    assert!(ready, "the admin port never became ready");
    let (status, body) = http_get(admin, "/metrics").await.unwrap();
    assert!(
        status == 200 && body.contains("hmdposer_sessions_live"),
        "{status}"
    );
    assert_eq!(http_get(http, "/metrics").await.unwrap().0, 404);
    assert_eq!(http_get(http, "/readyz").await.unwrap().0, 200);
    assert_eq!(http_get(admin, "/v1/track").await.unwrap().0, 404);
    assert_eq!(http_get(admin, "/v1/model").await.unwrap().0, 404);

    // POST /admin/drain: not ready, no new sessions (refused as shutting down), open ones on.
    let url = format!("ws://{http}/v1/track");
    let mut held = transport::connect(&url, Encoding::Json, Inbound::Start(start_params()))
        .await
        .unwrap();
    assert!(matches!(
        held.receive.recv().await,
        Some(Received::Message(JsonServerMessage::Accepted(_)))
    ));
    assert_eq!(http_request(admin, "POST", "/admin/drain").await, 200);
    assert_eq!(http_get(admin, "/readyz").await.unwrap().0, 503);
    let refused = hmdposer::client::open::open(
        &transport::Target::new(url.clone()),
        Encoding::Json,
        Inbound::Start(start_params()),
        0,
        |_, _| {},
    )
    .await;
    let refused = format!("{:?}", refused.err());
    assert!(refused.contains("shutting down"), "{refused}");
    held.send
        .send(Inbound::Frame(Box::new(frames_90hz(1)[0].clone())))
        .await
        .unwrap();
    assert_eq!(http_request(admin, "DELETE", "/admin/drain").await, 200);
    assert_eq!(http_get(admin, "/readyz").await.unwrap().0, 200);
    // Handing sessions over needs a key the other replicas share; this server has none.
    let refused = http_request(admin, "POST", "/admin/drain?migrate=true").await;
    assert_eq!(
        refused, 409,
        "sessions cannot migrate without --session-key-file"
    );
    assert_eq!(http_request(admin, "DELETE", "/admin/drain").await, 200);
    drop(held);
    server.stop().await;
}

//! JWTs from an operator's backend: a valid token opens sessions on both transports under its
//! tenant's quota; expired, foreign, forged, algorithm-swapped and malformed tokens are refused
//! before any session work, with the reason and never the token; a JWKS picks its key by `kid`.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::{SystemTime, UNIX_EPOCH};

use hmdposer::client::transport::{self, Received, Target};
use hmdposer::protocol::{proto as pb, Encoding, Inbound, JsonServerMessage};
use hmdposer::service::auth::jwt::JwtKeys;
use hmdposer::service::auth::{Authenticator, JwtConfig, JwtVerifier};
use jsonwebtoken::jwk::JwkSet;
use jsonwebtoken::{Algorithm, EncodingKey, Header};
use serde_json::{json, Value};
use tokio_tungstenite::tungstenite::client::IntoClientRequest;
use tokio_tungstenite::tungstenite::Error as WsError;

use crate::server_support::*;

const SECRET: &str = "an HS256 secret of at least thirty-two bytes, for tests";

fn now() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .unwrap()
        .as_secs()
}

fn claims(tenant: &str, max_sessions: usize) -> Value {
    json!({"sub": "backend-1", "tenant": tenant, "max_sessions": max_sessions,
           "aud": "hmdposer", "exp": now() + 600})
}

fn hs256(claims: &Value, secret: &str) -> String {
    let key = EncodingKey::from_secret(secret.as_bytes());
    jsonwebtoken::encode(&Header::new(Algorithm::HS256), claims, &key).unwrap()
}

/// A file of its own under the temp directory, removed with the guard.
struct TempFile(PathBuf);

impl TempFile {
    fn new(name: &str, contents: &[u8]) -> TempFile {
        let path = std::env::temp_dir().join(format!("hmdposer-jwt-{}-{name}", std::process::id()));
        std::fs::write(&path, contents).unwrap();
        TempFile(path)
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

async fn jwt_server(keys: JwtKeys) -> TestServer {
    let verifier = JwtVerifier::load(&JwtConfig {
        keys,
        audience: "hmdposer".into(),
        issuer: None,
        default_max_sessions: 4,
    })
    .unwrap();
    let mut config = config(limits());
    config.auth = Some(Arc::new(Authenticator::new(None, Some(verifier)).unwrap()));
    TestServer::start_config(config).await
}

/// Opens a gRPC session with `token`: the first message, or the refusal's text.
async fn open(server: &TestServer, token: &str) -> Result<transport::Connection, String> {
    let target = Target {
        api_key: Some(token.to_owned()),
        ..Target::new(server.grpc_url())
    };
    let mut connection =
        transport::connect_to(&target, Encoding::Protobuf, Inbound::Start(start_params()))
            .await
            .map_err(|e| format!("{e:?}"))?;
    match connection.receive.recv().await {
        Some(Received::Message(JsonServerMessage::Accepted(accepted))) => {
            assert_eq!(accepted.model.auth, "jwt");
            Ok(connection)
        }
        other => Err(format!("{other:?}")),
    }
}

/// The WebSocket upgrade's status with `token` offered as a browser does (a subprotocol).
async fn ws_status(server: &TestServer, token: &str) -> u16 {
    let mut request = server.ws_url().into_client_request().unwrap();
    let offered = format!("hmdposer.v1, hmdposer.bearer.{token}");
    request
        .headers_mut()
        .insert("sec-websocket-protocol", offered.parse().unwrap());
    match tokio_tungstenite::connect_async(request).await {
        Ok(_) => 101,
        Err(WsError::Http(response)) => response.status().as_u16(),
        Err(other) => panic!("{other}"),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_valid_token_opens_sessions_under_its_tenants_quota() {
    let secret = TempFile::new("secret", SECRET.as_bytes());
    let server = jwt_server(JwtKeys::Secret(secret.0.clone())).await;
    let token = hs256(&claims("room-9", 2), SECRET);
    assert_eq!(ws_status(&server, &token).await, 101);
    let first = open(&server, &token).await.unwrap();
    // Another token of the same tenant shares its quota.
    let other = hs256(
        &json!({"sub": "backend-2", "tenant": "room-9", "max_sessions": 2,
                              "aud": "hmdposer", "exp": now() + 600}),
        SECRET,
    );
    let second = open(&server, &other).await.unwrap();
    let third = open(&server, &token).await.err().expect("over the quota");
    assert!(third.contains("PermissionDenied"), "{third}");
    // Without a `tenant` claim the subject is the tenant, with the default quota.
    let own = hs256(
        &json!({"sub": "solo", "aud": "hmdposer", "exp": now() + 600}),
        SECRET,
    );
    let solo = open(&server, &own).await.unwrap();
    drop((first, second, solo));
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_tokens_are_refused_with_their_reason() {
    let secret = TempFile::new("secret-bad", SECRET.as_bytes());
    let server = jwt_server(JwtKeys::Secret(secret.0.clone())).await;
    let with = |patch: Value| {
        let mut c = claims("room-9", 2);
        for (k, v) in patch.as_object().unwrap() {
            if v.is_null() {
                c.as_object_mut().unwrap().remove(k);
            } else {
                c[k] = v.clone();
            }
        }
        hs256(&c, SECRET)
    };
    let unsigned = {
        let header = base64url(br#"{"alg":"none","typ":"JWT"}"#);
        let body = base64url(claims("room-9", 2).to_string().as_bytes());
        format!("{header}.{body}.")
    };
    let cases = [
        (with(json!({"exp": now() - 120})), "expired"),
        (with(json!({"aud": "someone-else"})), "wrong audience"),
        (with(json!({"sub": null})), "required claim"),
        (with(json!({"nbf": now() + 600})), "not valid yet"),
        (
            with(json!({"tenant": "room\nforged log line"})),
            "the tenant must",
        ),
        (
            hs256(
                &claims("room-9", 2),
                "another secret, also thirty-two bytes long",
            ),
            "bad signature",
        ),
        (unsigned, "invalid token"),
        // Over the 8 KB bound: not parsed at all.
        (format!("{}.{}.sig", "a".repeat(9000), "b"), "too long"),
    ];
    let mut client =
        pb::pose_tracker_client::PoseTrackerClient::connect(format!("http://{}", server.grpc))
            .await
            .unwrap();
    for (token, reason) in cases {
        let refused = open(&server, &token).await.err().expect("refused");
        assert!(
            refused.contains("Unauthenticated") && refused.contains(reason),
            "{reason}: {refused}"
        );
        assert!(!refused.contains(&token), "the token was echoed");
        assert_eq!(ws_status(&server, &token).await, 401, "{reason}");
        let mut request = tonic::Request::new(pb::GetModelInfoRequest {});
        request
            .metadata_mut()
            .insert("authorization", format!("Bearer {token}").parse().unwrap());
        let status = client.get_model_info(request).await.unwrap_err();
        assert_eq!(status.code(), tonic::Code::Unauthenticated, "{reason}");
    }
    let opened = metric_value(&server.metrics().await, "hmdposer_sessions_opened_total");
    assert_eq!(opened, Some(0.0), "a refused token opened a session");
    server.stop().await;
}

fn base64url(bytes: &[u8]) -> String {
    const ALPHABET: &[u8] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
    let mut out = String::new();
    for chunk in bytes.chunks(3) {
        let n = chunk.iter().fold(0u32, |n, &b| (n << 8) | b as u32) << (8 * (3 - chunk.len()));
        for i in 0..=chunk.len() {
            out.push(ALPHABET[(n >> (18 - 6 * i) & 63) as usize] as char);
        }
    }
    out
}

/// A public key set: tokens name their key by `kid`; a token signed with HS256 using the
/// public key as the secret (the classic algorithm confusion) is refused.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_jwks_picks_its_key_by_kid_and_fixes_the_algorithm() {
    let pair = rcgen::KeyPair::generate_for(&rcgen::PKCS_ECDSA_P256_SHA256).unwrap();
    let signing = EncodingKey::from_ec_pem(pair.serialize_pem().as_bytes()).unwrap();
    // The public point, uncompressed: 0x04 || x || y.
    let point = pair.public_key_raw();
    assert_eq!((point.len(), point[0]), (65, 4));
    let jwk = json!({"kty": "EC", "crv": "P-256", "alg": "ES256", "kid": "k1",
                     "x": base64url(&point[1..33]), "y": base64url(&point[33..])});
    let set: JwkSet = serde_json::from_value(json!({ "keys": [jwk] })).unwrap();
    let set = TempFile::new("jwks", serde_json::to_vec(&set).unwrap().as_slice());
    let server = jwt_server(JwtKeys::Public(set.0.clone())).await;

    let es256 = |kid: Option<&str>| {
        let mut header = Header::new(Algorithm::ES256);
        header.kid = kid.map(str::to_owned);
        jsonwebtoken::encode(&header, &claims("room-1", 2), &signing).unwrap()
    };
    let session = open(&server, &es256(Some("k1"))).await.unwrap();
    for (token, reason) in [(es256(Some("k2")), "unknown kid"), (es256(None), "no kid")] {
        let refused = open(&server, &token).await.err().expect("refused");
        assert!(refused.contains(reason), "{reason}: {refused}");
    }
    let mut confused = Header::new(Algorithm::HS256);
    confused.kid = Some("k1".into());
    let public_pem = pair.public_key_pem();
    let key = EncodingKey::from_secret(public_pem.as_bytes());
    let token = jsonwebtoken::encode(&confused, &claims("room-1", 2), &key).unwrap();
    let refused = open(&server, &token).await.err().expect("refused");
    assert!(refused.contains("algorithm not allowed"), "{refused}");
    drop(session);
    server.stop().await;
}

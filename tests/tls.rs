//! TLS on both ports, with certificates made here by rcgen: sessions over grpcs:// and wss://
//! equal the replay, plaintext and untrusted clients are refused, a client that never finishes
//! its handshake is dropped in time, a rotated certificate is served after a reload (a broken
//! one is not), and with a client CA only clients with its certificates get in.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use hmdposer::client::transport::{self, http_get, Target};
use hmdposer::protocol::tls;
use hmdposer::protocol::{Encoding, Inbound};
use hmdposer::service::config::TlsConfig;
use hmdposer::service::reload::Watched;
use hmdposer::service::tls::{Alpn, Tls, TlsFiles};
use rcgen::{
    BasicConstraints, CertificateParams, DnType, ExtendedKeyUsagePurpose, IsCa, Issuer, KeyPair,
};
use rustls::pki_types::pem::PemObject;
use rustls::pki_types::{CertificateDer, ServerName};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;

use crate::server_support::*;

/// A certificate authority and the PEM files it issued, in a directory of their own.
struct Pki {
    dir: PathBuf,
    issuer: Issuer<'static, KeyPair>,
}

impl Pki {
    fn new(name: &str) -> Pki {
        let dir = std::env::temp_dir().join(format!("hmdposer-tls-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let key = KeyPair::generate().unwrap();
        let mut params = CertificateParams::new(Vec::<String>::new()).unwrap();
        params.is_ca = IsCa::Ca(BasicConstraints::Unconstrained);
        params
            .distinguished_name
            .push(DnType::CommonName, format!("hmdposer test CA {name}"));
        let cert = params.self_signed(&key).unwrap();
        std::fs::write(dir.join("ca.pem"), cert.pem()).unwrap();
        Pki {
            dir,
            issuer: Issuer::new(params, key),
        }
    }

    fn ca(&self) -> PathBuf {
        self.dir.join("ca.pem")
    }

    /// Issues a certificate for `names` as `{stem}.pem` and `{stem}.key`.
    fn issue(
        &self,
        stem: &str,
        names: &[&str],
        purpose: ExtendedKeyUsagePurpose,
    ) -> (PathBuf, PathBuf) {
        let key = KeyPair::generate().unwrap();
        let names: Vec<String> = names.iter().map(|n| n.to_string()).collect();
        let mut params = CertificateParams::new(names).unwrap();
        params.extended_key_usages = vec![purpose];
        let cert = params.signed_by(&key, &self.issuer).unwrap();
        let (cert_path, key_path) = (
            self.dir.join(format!("{stem}.pem")),
            self.dir.join(format!("{stem}.key")),
        );
        std::fs::write(&cert_path, cert.pem()).unwrap();
        std::fs::write(&key_path, key.serialize_pem()).unwrap();
        (cert_path, key_path)
    }

    fn server_files(&self, client_ca: Option<PathBuf>) -> TlsFiles {
        let (cert, key) = self.issue(
            "server",
            &["localhost", "127.0.0.1"],
            ExtendedKeyUsagePurpose::ServerAuth,
        );
        TlsFiles {
            cert,
            key,
            client_ca,
        }
    }
}

impl Drop for Pki {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

async fn tls_server(files: TlsFiles) -> TestServer {
    let mut config = config(limits());
    config.tls = Some(TlsConfig {
        files,
        handshake_timeout: Duration::from_millis(300),
    });
    TestServer::spawn(config).await
}

fn client_config(ca: &Path, identity: Option<&(PathBuf, PathBuf)>) -> rustls::ClientConfig {
    let mut roots = rustls::RootCertStore::empty();
    for cert in CertificateDer::pem_file_iter(ca).unwrap() {
        roots.add(cert.unwrap()).unwrap();
    }
    let builder = rustls::ClientConfig::builder_with_provider(tls::provider())
        .with_safe_default_protocol_versions()
        .unwrap()
        .with_root_certificates(roots);
    match identity {
        Some((cert, key)) => builder
            .with_client_auth_cert(
                CertificateDer::pem_file_iter(cert)
                    .unwrap()
                    .map(Result::unwrap)
                    .collect(),
                rustls::pki_types::PrivateKeyDer::from_pem_file(key).unwrap(),
            )
            .unwrap(),
        None => builder.with_no_client_auth(),
    }
}

/// GET over TLS, trusting `ca`: status and body.
async fn https_get(
    server: &TestServer,
    ca: &Path,
    identity: Option<&(PathBuf, PathBuf)>,
    path: &str,
) -> std::io::Result<(u16, String)> {
    let connector = tokio_rustls::TlsConnector::from(Arc::new(client_config(ca, identity)));
    let tcp = TcpStream::connect(server.http).await?;
    let name = ServerName::try_from("127.0.0.1").unwrap();
    let mut stream = connector.connect(name, tcp).await?;
    let request = format!("GET {path} HTTP/1.0\r\nHost: {}\r\n\r\n", server.http);
    stream.write_all(request.as_bytes()).await?;
    let mut response = Vec::new();
    // A TLS peer that closes without close_notify ends the read with an error after the body.
    let _ = stream.read_to_end(&mut response).await;
    Ok(transport::status_and_body(&String::from_utf8_lossy(
        &response,
    )))
}

async fn wait_ready_tls(server: &TestServer, ca: &Path, identity: Option<&(PathBuf, PathBuf)>) {
    for _ in 0..500 {
        if let Ok((200, _)) = https_get(server, ca, identity, "/readyz").await {
            return;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    panic!("TLS server not ready after 10 s");
}

fn grpcs_url(server: &TestServer) -> String {
    format!("grpcs://{}", server.grpc)
}

fn wss_url(server: &TestServer) -> String {
    format!("wss://{}/v1/track", server.http)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sessions_over_tls_equal_the_replay_and_plaintext_is_refused() {
    let pki = Pki::new("serve");
    let server = tls_server(pki.server_files(None)).await;
    wait_ready_tls(&server, &pki.ca(), None).await;

    let frames = frames_90hz(30);
    let expected = replay(&frames, &start_params());
    for (url, encoding) in [
        (grpcs_url(&server), Encoding::Protobuf),
        (wss_url(&server), Encoding::Json),
        (wss_url(&server), Encoding::Protobuf),
    ] {
        let target = Target {
            ca_cert: Some(pki.ca()),
            ..Target::new(url.clone())
        };
        let connection = transport::connect_to(&target, encoding, Inbound::Start(start_params()))
            .await
            .unwrap_or_else(|e| panic!("{url}: {e}"));
        let (poses, _, closed) = stream_frames(connection, frames.clone()).await;
        assert_matches_replay(&poses, &expected);
        assert!(!closed.is_empty());
    }

    // A plaintext client gets no HTTP answer from the TLS port.
    let plain = http_get(server.http, "/healthz").await;
    assert!(!matches!(plain, Ok((200, _))), "{plain:?}");
    let plain = transport::connect(
        &format!("grpc://{}", server.grpc),
        Encoding::Protobuf,
        Inbound::Start(start_params()),
    )
    .await;
    assert!(plain.is_err(), "a plaintext gRPC session opened");
    // A client that does not trust the CA (the system's roots) refuses the server.
    for url in [grpcs_url(&server), wss_url(&server)] {
        let opened = transport::connect_to(
            &Target::new(url.clone()),
            Encoding::Json,
            Inbound::Start(start_params()),
        )
        .await;
        assert!(
            opened.is_err(),
            "{url}: a session opened against an untrusted certificate"
        );
    }
    let (_, metrics) = https_get(&server, &pki.ca(), None, "/metrics")
        .await
        .unwrap();
    let failed = metric_value(
        &metrics,
        r#"hmdposer_connections_refused_total{port="http",reason="tls_handshake_failed"}"#,
    );
    assert!(failed >= Some(1.0), "{metrics}");
    server.stop().await;
}

/// A client that opens a connection and never speaks TLS holds it for the handshake time-out
/// only (the server's is 0.3 s here).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_silent_handshake_is_dropped() {
    let pki = Pki::new("silent");
    let server = tls_server(pki.server_files(None)).await;
    wait_ready_tls(&server, &pki.ca(), None).await;
    for addr in [server.http, server.grpc] {
        let mut socket = TcpStream::connect(addr).await.unwrap();
        let began = Instant::now();
        let mut byte = [0u8; 1];
        let read = tokio::time::timeout(Duration::from_secs(5), socket.read(&mut byte)).await;
        let elapsed = began.elapsed();
        assert!(matches!(read, Ok(Ok(0)) | Ok(Err(_))), "{addr}: {read:?}");
        assert!(
            elapsed >= Duration::from_millis(250) && elapsed < Duration::from_secs(3),
            "{elapsed:?}"
        );
    }
    let (_, metrics) = https_get(&server, &pki.ca(), None, "/metrics")
        .await
        .unwrap();
    for port in ["http", "grpc"] {
        let sample = format!(
            r#"hmdposer_connections_refused_total{{port="{port}",reason="tls_handshake_timeout"}}"#
        );
        assert_eq!(metric_value(&metrics, &sample), Some(1.0), "{metrics}");
    }
    server.stop().await;
}

/// What a handshake against `tls` shows a client that trusts `ca`: Ok if it accepted the
/// certificate served.
async fn handshake(tls: &Tls, ca: &Path) -> Result<(), String> {
    let (client_io, server_io) = tokio::io::duplex(64 * 1024);
    let acceptor = tls.acceptor(Alpn::Http);
    let server = tokio::spawn(async move { acceptor.accept(server_io).await.map(|_| ()) });
    let connector = tokio_rustls::TlsConnector::from(Arc::new(client_config(ca, None)));
    let name = ServerName::try_from("localhost").unwrap();
    let client = connector
        .connect(name, client_io)
        .await
        .map(|_| ())
        .map_err(|e| e.to_string());
    let _ = server.await;
    client
}

/// A rotation (cert-manager rewriting a mounted Secret) is picked up by a reload, which the
/// server runs on SIGHUP (`force`) and when the files' mtimes change; a half-written set is
/// refused and the previous certificate stays in force.
#[tokio::test]
async fn a_rotated_certificate_is_served_after_a_reload() {
    let old = Pki::new("rotate-old");
    let files = old.server_files(None);
    let tls = Arc::new(Tls::load(files.clone()).unwrap());
    let watched = Watched::new(Arc::clone(&tls) as _);
    assert!(!watched.check(false).unwrap(), "nothing changed");
    handshake(&tls, &old.ca()).await.unwrap();

    let new = Pki::new("rotate-new");
    let (cert, key) = new.issue(
        "server",
        &["localhost"],
        ExtendedKeyUsagePurpose::ServerAuth,
    );
    std::fs::copy(&cert, &files.cert).unwrap();
    std::fs::copy(&key, &files.key).unwrap();
    assert!(watched.check(true).unwrap());
    handshake(&tls, &new.ca()).await.unwrap();
    assert!(
        handshake(&tls, &old.ca()).await.is_err(),
        "the old certificate is still served"
    );

    std::fs::write(&files.key, "-----BEGIN PRIVATE KEY-----\ntruncated").unwrap();
    assert!(watched.check(true).is_err());
    handshake(&tls, &new.ca()).await.unwrap();
}

/// With `--tls-client-ca`, a session opens only for a client presenting a certificate the CA
/// signed, on both transports.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn with_a_client_ca_only_its_clients_get_in() {
    let pki = Pki::new("mtls");
    let clients = Pki::new("mtls-clients");
    let stranger = Pki::new("mtls-stranger");
    let server = tls_server(pki.server_files(Some(clients.ca()))).await;
    let identity = clients.issue(
        "backend",
        &["backend.example"],
        ExtendedKeyUsagePurpose::ClientAuth,
    );
    let forged = stranger.issue(
        "backend",
        &["backend.example"],
        ExtendedKeyUsagePurpose::ClientAuth,
    );
    wait_ready_tls(&server, &pki.ca(), Some(&identity)).await;

    for url in [grpcs_url(&server), wss_url(&server)] {
        let target = |identity: Option<&(PathBuf, PathBuf)>| Target {
            ca_cert: Some(pki.ca()),
            client_identity: identity.cloned(),
            ..Target::new(url.clone())
        };
        let start = || Inbound::Start(start_params());
        let opened = transport::connect_to(&target(Some(&identity)), Encoding::Json, start()).await;
        let (poses, _, _) = stream_frames(
            opened.unwrap_or_else(|e| panic!("{url}: {e}")),
            frames_90hz(12),
        )
        .await;
        assert!(!poses.is_empty(), "{url}");
        for refused in [None, Some(&forged)] {
            // The refusal can surface at connect or as the stream's first read.
            if let Ok(mut connection) =
                transport::connect_to(&target(refused), Encoding::Json, start()).await
            {
                let first = connection.receive.recv().await;
                assert!(
                    !matches!(first, Some(transport::Received::Message(_))),
                    "{url}: a client without the CA's certificate was served: {first:?}"
                );
            }
        }
    }
    server.stop().await;
}

//! Shared by the whole-server tests: an in-process server on port 0 with the tiny fixture
//! model, frame generation, the replay reference (Session + ModelWorker driven directly) and a
//! minimal HTTP GET for /metrics.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

use hmdposer::body::BodyModel;
use hmdposer::cli::ModelArgs;
use hmdposer::client::demo::demo_frames;
pub use hmdposer::client::transport::http_get;
use hmdposer::client::transport::{self, Connection, Received};
use hmdposer::frame::Frame;
use hmdposer::model::Model;
use hmdposer::protocol::Encoding;
use hmdposer::protocol::{Inbound, JsonPose, JsonServerMessage, StartParams};
use hmdposer::service::config::{Config, Limits};
use hmdposer::session::OutputSelection;
use hmdposer::session::PoseOut;
use tokio::net::TcpListener;
use tokio::sync::oneshot;

pub fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures")
}

pub fn model_dir() -> PathBuf {
    fixtures().join("model-tiny")
}

pub fn body_model() -> PathBuf {
    fixtures().join("kinematics/smplh_model.npz")
}

pub fn limits() -> Limits {
    Limits {
        max_sessions: 128,
        max_batch: 64,
        max_wait: Duration::from_millis(2),
        latency_budget: Duration::from_millis(20),
        workers: 1,
        max_chunk: 8,
        max_queued_ticks: 1 << 20,
        max_session_backlog: 600,
        idle_timeout: Duration::from_secs(30),
        // Tests stream recordings unpaced; the rate limit has its own tests.
        max_tick_rate: 1e9,
        rate_burst_s: 2.0,
        fault_injection: None,
    }
}

/// The server configuration of the tests: `limits`, the fixture model and body, and the
/// connection bounds at their `hmdposer serve` defaults.
pub fn config(limits: Limits) -> Config {
    Config {
        model: ModelArgs {
            model_dir: Some(model_dir()),
            body_model: Some(body_model()),
            ..ModelArgs::default()
        },
        limits,
        ws_ping: Duration::from_secs(10),
        cors_origins: vec![],
        web_page: true,
        record: None,
        vmc_targets: Default::default(),
        drain_timeout: Duration::from_secs(2),
        session_key_file: None,
        resume_ttl: Duration::from_secs(60),
        snapshot_store: None,
        snapshot_interval: Duration::from_millis(500),
        start_timeout: Duration::from_secs(10),
        // Readiness by workers and draining only; tests/balancer.rs sets marks.
        session_water: hmdposer::service::SessionWater::NEVER,
        ws_send_timeout: Duration::from_secs(10),
        http: hmdposer::service::http::HttpLimits {
            header_read_timeout: Duration::from_secs(10),
            max_connections_per_ip: 256,
        },
        grpc: hmdposer::service::config::GrpcLimits {
            max_connections_per_ip: 1024,
            max_streams: 256,
            keepalive: Duration::from_secs(20),
            max_connection_age: None,
        },
        auth: None,
        tls: None,
    }
}

pub struct TestServer {
    pub grpc: SocketAddr,
    pub http: SocketAddr,
    stop: Option<oneshot::Sender<()>>,
    task: tokio::task::JoinHandle<()>,
}

impl TestServer {
    /// A server on the tiny fixture model and the synthetic SMPL-H body.
    pub async fn start(limits: Limits) -> TestServer {
        TestServer::start_with(Some(model_dir()), Some(body_model()), limits).await
    }

    /// `None`s: the embedded default model and its open body, as `hmdposer serve` runs.
    pub async fn start_with(
        model_dir: Option<PathBuf>,
        body_model: Option<PathBuf>,
        limits: Limits,
    ) -> TestServer {
        let mut config = config(limits);
        config.model.model_dir = model_dir;
        config.model.body_model = body_model;
        TestServer::start_config(config).await
    }

    /// A server of `config`, on loopback ports of its own.
    pub async fn start_config(config: Config) -> TestServer {
        let server = TestServer::spawn(config).await;
        server.wait_ready().await;
        server
    }

    /// `start_config` without waiting for readiness (which the caller checks its own way).
    pub async fn spawn(config: Config) -> TestServer {
        let grpc = TcpListener::bind("127.0.0.1:0").await.unwrap();
        let http = TcpListener::bind("127.0.0.1:0").await.unwrap();
        let (grpc_addr, http_addr) = (grpc.local_addr().unwrap(), http.local_addr().unwrap());
        let (stop, stopped) = oneshot::channel::<()>();
        let task = tokio::spawn(async move {
            hmdposer::service::run(config, grpc, http, async {
                let _ = stopped.await;
            })
            .await
            .expect("server runs");
        });
        TestServer {
            grpc: grpc_addr,
            http: http_addr,
            stop: Some(stop),
            task,
        }
    }

    async fn wait_ready(&self) {
        for _ in 0..500 {
            if let Ok((200, _)) = http_get(self.http, "/readyz").await {
                return;
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        panic!("server not ready after 10 s");
    }

    pub fn grpc_url(&self) -> String {
        format!("grpc://{}", self.grpc)
    }

    pub fn ws_url(&self) -> String {
        format!("ws://{}/v1/track", self.http)
    }

    pub async fn metrics(&self) -> String {
        http_get(self.http, "/metrics").await.unwrap().1
    }

    /// Polls /metrics until `metric` (a full sample name with labels) reads `value`.
    pub async fn wait_metric(&self, metric: &str, value: f64) {
        let mut last = None;
        for _ in 0..250 {
            last = metric_value(&self.metrics().await, metric);
            if last == Some(value) {
                return;
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        panic!("{metric} stayed at {last:?}, expected {value}");
    }

    /// Polls /metrics until `metric` reads at least `value`.
    pub async fn wait_metric_at_least(&self, metric: &str, value: f64) {
        let mut last = None;
        for _ in 0..250 {
            last = metric_value(&self.metrics().await, metric);
            if last.is_some_and(|v| v >= value) {
                return;
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        panic!("{metric} stayed at {last:?}, expected at least {value}");
    }

    /// Shuts the server down gracefully and waits for `run` to return.
    pub async fn stop(mut self) {
        let _ = self.stop.take().unwrap().send(());
        tokio::time::timeout(Duration::from_secs(15), &mut self.task)
            .await
            .expect("server stops")
            .unwrap();
    }
}

pub use hmdposer::service::metrics::sample_value as metric_value;

/// `count` frames of the demo motion at 90 Hz.
pub fn frames_90hz(count: usize) -> Vec<Frame> {
    let frames = demo_frames(count as f64 / 90.0, 90.0);
    assert_eq!(frames.len(), count);
    frames
}

pub fn start_params() -> StartParams {
    StartParams {
        scenario: None,
        input_convention: hmdposer::convention::Convention::OpenXr,
        acceleration_input: Default::default(),
        expected_input_rate_hz: 90.0,
        output: OutputSelection {
            joint_positions: true,
            global_rotations: true,
            betas: true,
            ..OutputSelection::default()
        },
        fixed_betas: None,
        client_session_id: "test".into(),
        devices: Default::default(),
        track_imu_headings: false,
        resume_token: None,
        resume_id: None,
        record: None,
        vmc_target: None,
    }
}

/// What `hmdposer replay` produces for `frames` (the library function behind it): one session,
/// one model step per tick, no server.
pub fn replay(frames: &[Frame], params: &StartParams) -> Vec<PoseOut> {
    let model = Model::load(model_dir()).expect("fixture model loads");
    let body = BodyModel::load(body_model()).expect("fixture body loads");
    let mut worker = model.worker();
    let config = params.session_config(usize::MAX);
    let replayed =
        hmdposer::replay::replay_frames(&mut worker, &body, config, frames).expect("replay runs");
    assert!(replayed.rejected.is_empty(), "{:?}", replayed.rejected);
    replayed.poses
}

/// A JSON client message as a WebSocket text frame, for tests on a raw socket.
pub fn text(
    message: &hmdposer::protocol::JsonClientMessage,
) -> tokio_tungstenite::tungstenite::Message {
    tokio_tungstenite::tungstenite::Message::Text(serde_json::to_string(message).unwrap().into())
}

/// A JSON WebSocket session with the default test parameters, accepted or not yet.
pub async fn open_ws_json(server: &TestServer) -> Connection {
    transport::connect(
        &server.ws_url(),
        Encoding::Json,
        Inbound::Start(start_params()),
    )
    .await
    .expect("connects")
}

/// Sends `frames` in order on an open session.
pub async fn send_frames(connection: &Connection, frames: Vec<Frame>) {
    for frame in frames {
        connection
            .send
            .send(Inbound::Frame(Box::new(frame)))
            .await
            .expect("session open");
    }
}

/// Opens a session over `url`, sends every frame (unpaced) and `End`, collects the poses.
pub async fn stream_session(
    url: &str,
    encoding: Encoding,
    params: StartParams,
    frames: &[Frame],
) -> (Vec<JsonPose>, Vec<JsonServerMessage>, String) {
    let connection = transport::connect(url, encoding, Inbound::Start(params))
        .await
        .expect("connects");
    stream_frames(connection, frames.to_vec()).await
}

/// On an opened session (its own stream or a relay channel): sends every frame (unpaced) and
/// `End`, and collects poses, the other messages and how it closed.
pub async fn stream_frames(
    connection: Connection,
    frames: Vec<Frame>,
) -> (Vec<JsonPose>, Vec<JsonServerMessage>, String) {
    let Connection { send, mut receive } = connection;
    tokio::spawn(async move {
        for frame in frames {
            send.send(Inbound::Frame(Box::new(frame))).await.unwrap();
        }
        send.send(Inbound::End).await.unwrap();
    });
    let mut poses = Vec::new();
    let mut others = Vec::new();
    loop {
        let received = tokio::time::timeout(Duration::from_secs(30), receive.recv())
            .await
            .expect("server answers")
            .expect("stream open");
        match received {
            Received::Message(JsonServerMessage::Pose(p)) => poses.push(p),
            Received::Message(other) => others.push(other),
            Received::Closed(how) => return (poses, others, how),
        }
    }
}

fn close(a: &[f32], b: &[f32], what: &str, tick: u64) {
    assert_eq!(a.len(), b.len(), "{what} length at tick {tick}");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= 1e-4,
            "{what}[{i}] at tick {tick}: server {x} vs replay {y}"
        );
    }
}

/// Server poses equal replay's, tick for tick, within 1e-4 (the server may step a backlog as a
/// multi-frame chunk, which the core proves equal to single steps within that bound).
pub fn assert_matches_replay(server: &[JsonPose], replay: &[PoseOut]) {
    assert_eq!(server.len(), replay.len(), "one pose per tick");
    for (tick, (s, r)) in server.iter().zip(replay).enumerate() {
        assert_eq!(s.tick_index, tick as u64, "ticks in order");
        assert_eq!(s.tick_index, r.tick);
        assert_eq!(s.input_seq, r.covers_seq);
        assert!((s.tick_time_s - r.time_s).abs() < 1e-9);
        let flat = |v: &[[f32; 4]]| v.iter().flatten().copied().collect::<Vec<f32>>();
        let flat3 = |v: &[[f32; 3]]| v.iter().flatten().copied().collect::<Vec<f32>>();
        let local = flat(&s.local_quats[..]);
        close(
            &local,
            &flat(&r.pose.local_quats[..]),
            "local_quats",
            r.tick,
        );
        close(
            &s.root_position,
            &r.pose.root_position,
            "root_position",
            r.tick,
        );
        let joints = s.joints.clone().unwrap_or_default();
        close(
            &flat3(&joints[..]),
            &flat3(&r.pose.joints[..]),
            "joints",
            r.tick,
        );
        close(
            &s.betas.clone().unwrap_or_default(),
            &r.pose.betas,
            "betas",
            r.tick,
        );
        close(
            &flat(&s.rig_quats.clone().unwrap_or_default()),
            &r.pose.rig_quats.map(|q| flat(&q)).unwrap_or_default(),
            "rig_quats",
            r.tick,
        );
    }
}

/// A bodiless request's status.
pub async fn http_request(addr: std::net::SocketAddr, method: &str, path: &str) -> u16 {
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    let mut stream = tokio::net::TcpStream::connect(addr).await.unwrap();
    let request = format!("{method} {path} HTTP/1.0\r\nHost: {addr}\r\nContent-Length: 0\r\n\r\n");
    stream.write_all(request.as_bytes()).await.unwrap();
    let mut response = String::new();
    stream.read_to_string(&mut response).await.unwrap();
    transport::status_and_body(&response).0
}

/// A server with an admin port (`--admin-addr`), not yet ready; `stop` shuts it down.
pub struct AdminServer {
    pub grpc: SocketAddr,
    pub http: SocketAddr,
    pub admin: SocketAddr,
    stop: oneshot::Sender<()>,
    task: tokio::task::JoinHandle<Result<(), hmdposer::service::ServeError>>,
}

impl AdminServer {
    pub async fn spawn(config: Config) -> AdminServer {
        use hmdposer::service::{run_on, Listeners};
        let bind = || async { TcpListener::bind("127.0.0.1:0").await.unwrap() };
        let listeners = Listeners {
            grpc: bind().await,
            http: bind().await,
            admin: Some(bind().await),
        };
        let grpc = listeners.grpc.local_addr().unwrap();
        let http = listeners.http.local_addr().unwrap();
        let admin = listeners.admin.as_ref().unwrap().local_addr().unwrap();
        let (stop, stopped) = oneshot::channel::<()>();
        let task = tokio::spawn(run_on(config, listeners, async {
            let _ = stopped.await;
        }));
        AdminServer {
            grpc,
            http,
            admin,
            stop,
            task,
        }
    }

    pub async fn stop(self) {
        let _ = self.stop.send(());
        self.task.await.unwrap().unwrap();
    }
}

/// A session key file shared by the replicas of one test, removed when dropped.
pub struct KeyFile(pub PathBuf);

impl KeyFile {
    pub fn new(name: &str) -> Self {
        let path = std::env::temp_dir().join(format!(
            "hmdposer-session-key-{}-{name}",
            std::process::id()
        ));
        std::fs::write(&path, format!("{}\n", "k3y-".repeat(10))).unwrap();
        KeyFile(path)
    }
}

impl Drop for KeyFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// A one-address stand-in for the balancer: each connection goes to the current upstream;
/// `cut` breaks every connection at once, as a replica's crash or a lost network would.
pub struct Switchboard {
    pub addr: SocketAddr,
    links: std::sync::Arc<std::sync::Mutex<Vec<tokio::task::JoinHandle<()>>>>,
}

impl Switchboard {
    pub async fn start(upstream: std::sync::Arc<std::sync::Mutex<SocketAddr>>) -> Switchboard {
        let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
        let addr = listener.local_addr().unwrap();
        let links = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
        let held = std::sync::Arc::clone(&links);
        tokio::spawn(async move {
            while let Ok((mut client, _)) = listener.accept().await {
                let to = *upstream.lock().unwrap();
                let link = tokio::spawn(async move {
                    if let Ok(mut server) = tokio::net::TcpStream::connect(to).await {
                        let _ = tokio::io::copy_bidirectional(&mut client, &mut server).await;
                    }
                });
                held.lock().unwrap().push(link);
            }
        });
        Switchboard { addr, links }
    }

    /// Drops every connection made so far, both ends.
    pub fn cut(&self) {
        for link in self.links.lock().unwrap().drain(..) {
            link.abort();
        }
    }
}

/// A loopback port nothing listens on now (for a helper process to bind).
pub fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// What two poses must share bit for bit: everything but the server's timings.
pub fn content(p: &JsonPose) -> JsonPose {
    JsonPose {
        timings: Default::default(),
        ..p.clone()
    }
}

/// The next thing a session's stream hears, within 30 s.
pub async fn next(connection: &mut Connection) -> Received {
    tokio::time::timeout(Duration::from_secs(30), connection.receive.recv())
        .await
        .expect("server answers")
        .expect("stream open")
}

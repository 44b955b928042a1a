//! Three `hmdposer serve` processes (the embedded default model) behind deploy/haproxy.cfg,
//! sharing a session key and a real Redis: 24 sessions through the balancer (gRPC `Track`,
//! WebSocket JSON and protobuf, `TrackMany` channels), each its own motion. One replica drains
//! on SIGTERM, another dies of SIGKILL, then all three restart in turn; every session's poses
//! equal, bit for bit, those of the same frames on a single server, every tick once and in
//! order. Prints how long the sessions were away from every replica on each kind of move.
//!
//! Needs Debian's haproxy and redis-server (`.ci/run` installs both); without them the test
//! says so and passes, unless HMDPOSER_REQUIRE_HAPROXY / HMDPOSER_REQUIRE_REDIS is set.

use std::net::SocketAddr;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::Arc;
use std::time::{Duration, Instant};

use hmdposer::client::relay::RelaySlot;
use hmdposer::client::resume;
use hmdposer::client::transport::{http_get, Connection, Received, Target};
use hmdposer::frame::Frame;
use hmdposer::protocol::{Encoding, JsonPose, JsonServerMessage, NoticeKind};

use crate::balancer::{haproxy_installed, start_haproxy, CHECKED_HEALTHY};
use crate::server_support::*;

/// Frames per session (90 Hz, 6 s: 360 ticks) and the sessions' motions' offsets into one
/// clip, so that no two sessions send the same frames.
const FRAMES: usize = 540;
const OFFSET: usize = 11;
const SESSIONS: usize = 24;

/// One `hmdposer serve` process; killed when dropped.
struct Replica {
    child: Child,
    grpc: SocketAddr,
    http: SocketAddr,
}

impl Replica {
    /// Starts a replica on these ports with the default model, `key` and `redis`.
    fn spawn(grpc: SocketAddr, http: SocketAddr, key: &Path, redis: &str) -> Replica {
        let child = Command::new(env!("CARGO_BIN_EXE_hmdposer"))
            .arg("serve")
            .args(["--grpc-addr", &grpc.to_string()])
            .args(["--http-addr", &http.to_string()])
            .arg("--session-key-file")
            .arg(key)
            .args(["--snapshot-store", redis])
            .args(["--snapshot-interval-ms", "100"])
            .args(["--drain-timeout-s", "10"])
            // The sessions stream their recordings unpaced: no rate or backlog bounds.
            .args(["--max-tick-rate", "1000000"])
            .args(["--max-session-backlog", "1000"])
            .args(["--max-queued-ticks", "1000000"])
            .env("RUST_LOG", "warn")
            .stdout(Stdio::null())
            .spawn()
            .expect("hmdposer serve starts");
        Replica { child, grpc, http }
    }

    fn at_free_ports(key: &Path, redis: &str) -> Replica {
        let port = || format!("127.0.0.1:{}", free_port()).parse().unwrap();
        Replica::spawn(port(), port(), key, redis)
    }

    /// The same replica started again, a new process on the same ports.
    fn restart(&self, key: &Path, redis: &str) -> Replica {
        Replica::spawn(self.grpc, self.http, key, redis)
    }

    async fn ready(&self) {
        for _ in 0..500 {
            if let Ok((200, _)) = http_get(self.http, "/readyz").await {
                return;
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        panic!("replica {} never became ready", self.http);
    }

    async fn metric(&self, name: &str) -> f64 {
        let exposition = http_get(self.http, "/metrics").await.map(|(_, body)| body);
        exposition
            .ok()
            .and_then(|e| metric_value(&e, name))
            .unwrap_or(0.0)
    }

    fn signal(&self, signal: libc::c_int) {
        // SAFETY: kill(2) on our own child's pid, which `wait` has not yet reaped.
        let sent = unsafe { libc::kill(self.child.id() as libc::pid_t, signal) };
        assert_eq!(sent, 0, "signal {signal} sent");
    }

    /// Waits for the process to exit (a drain is bounded by --drain-timeout-s).
    async fn exited(&mut self) -> std::process::ExitStatus {
        for _ in 0..1500 {
            if let Some(status) = self.child.try_wait().unwrap() {
                return status;
            }
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
        panic!("replica {} did not exit", self.http);
    }
}

impl Drop for Replica {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Session `i`'s motion: the demo clip from frame `i * OFFSET`, its clock and seq from zero.
fn motion(i: usize) -> Vec<Frame> {
    let clip = frames_90hz(FRAMES + SESSIONS * OFFSET);
    let start = &clip[i * OFFSET];
    let (t0, seq0) = (start.time_s, start.seq.unwrap());
    clip[i * OFFSET..i * OFFSET + FRAMES]
        .iter()
        .map(|f| Frame {
            time_s: f.time_s - t0,
            seq: f.seq.map(|s| s - seq0),
            ..f.clone()
        })
        .collect()
}

/// A session through the balancer: its connection, its frames, its poses so far, and how
/// long it was away from any replica on each move of the current phase.
struct Tracked {
    index: usize,
    connection: Connection,
    frames: Vec<Frame>,
    poses: Vec<JsonPose>,
    /// `accepted { resumed }` heard: the moves it made.
    resumes: usize,
    /// The longest time from a `migrate` notice (or, without one, the phase's signal) to the
    /// `accepted` of the session resumed on another replica, in this phase.
    longest_move: Duration,
}

impl Tracked {
    /// Sends frames `range` and waits for the poses through tick `last`; `signal` is when this
    /// phase's replica was signalled.
    async fn phase(&mut self, range: std::ops::Range<usize>, last: u64, signal: Instant) {
        send_frames(&self.connection, self.frames[range.clone()].to_vec()).await;
        self.longest_move = Duration::ZERO;
        let mut left = signal;
        while self.poses.last().is_none_or(|p| p.tick_index < last) {
            let heard =
                tokio::time::timeout(Duration::from_secs(30), self.connection.receive.recv());
            let Ok(Some(received)) = heard.await else {
                panic!(
                    "session {} (kind {}): no message within 30 s (or its stream gone) in \
                     frames {range:?}: last pose tick {:?} of {last}, {} resumes so far",
                    self.index,
                    self.index % 6,
                    self.poses.last().map(|p| p.tick_index),
                    self.resumes
                )
            };
            match received {
                Received::Message(JsonServerMessage::Pose(p)) => self.poses.push(p),
                Received::Message(JsonServerMessage::Notice(n))
                    if n.kind == NoticeKind::Migrate =>
                {
                    left = Instant::now()
                }
                Received::Message(JsonServerMessage::Accepted(a)) if a.resumed => {
                    self.resumes += 1;
                    self.longest_move = self.longest_move.max(left.elapsed());
                }
                Received::Closed(how) => panic!("closed before tick {last}: {how}"),
                Received::Message(_) => {}
            }
        }
    }
}

/// Every session's phase at once, `signal` (a replica) having just been sent; returns the
/// longest time a session was away from every replica.
async fn phase(
    sessions: &mut [Tracked],
    range: std::ops::Range<usize>,
    signal: Instant,
) -> Duration {
    let last = (range.end * 60 / 90) as u64 - 1;
    let runs = sessions
        .iter_mut()
        .map(|s| s.phase(range.clone(), last, signal));
    futures_util::future::join_all(runs).await;
    sessions.iter().map(|s| s.longest_move).max().unwrap()
}

async fn live(replicas: &[Replica]) -> Vec<f64> {
    let mut counts = Vec::new();
    for replica in replicas {
        counts.push(replica.metric("hmdposer_sessions_live").await);
    }
    counts
}

/// Waits until haproxy forwards to a replica that just became ready.
async fn balancer_sees(replica: &Replica) {
    replica.ready().await;
    tokio::time::sleep(CHECKED_HEALTHY).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn processes_behind_haproxy_survive_a_drain_a_kill_and_a_rolling_restart() {
    if !haproxy_installed() {
        eprintln!("skipped: haproxy is not installed (apt install haproxy)");
        return;
    }
    let Some(redis) = crate::snapshot_store::start_redis().await else {
        return;
    };
    let key = KeyFile::new("processes");
    let (key, store) = (key.0.as_path(), redis.url.as_str());
    let mut replicas: Vec<Replica> = (0..3).map(|_| Replica::at_free_ports(key, store)).collect();
    for replica in &replicas {
        replica.ready().await;
    }
    let backends: Vec<_> = replicas.iter().map(|r| (r.grpc, r.http)).collect();
    let (_haproxy, lb_grpc, lb_http) = start_haproxy(&backends).await;

    // The references: each session's frames on one server, uninterrupted, all at once.
    let single = replicas[2].grpc;
    let references = futures_util::future::join_all((0..SESSIONS).map(|i| async move {
        let url = format!("grpc://{single}");
        let (poses, _, how) =
            stream_session(&url, Encoding::Protobuf, start_params(), &motion(i)).await;
        assert_eq!(poses.len(), FRAMES * 60 / 90, "reference {i}: {how}");
        poses.iter().map(content).collect::<Vec<_>>()
    }))
    .await;

    // 8 gRPC streams, 4 + 4 WebSockets, 8 channels on two TrackMany streams. No retries of
    // their own when opening: a resume retries on its own schedule.
    let slots = [
        RelaySlot::new(Target::new(format!("grpc://{lb_grpc}"))),
        RelaySlot::new(Target::new(format!("grpc://{lb_grpc}"))),
    ];
    let mut sessions = Vec::new();
    for i in 0..SESSIONS {
        let opened = match i % 6 {
            0 | 3 => {
                let target = Target::new(format!("grpc://{lb_grpc}"));
                resume::open(&target, Encoding::Protobuf, start_params(), 0, |_, _| {}).await
            }
            1 | 4 => {
                let encoding = [Encoding::Json, Encoding::Protobuf][i % 2];
                let target = Target::new(format!("ws://{lb_http}/v1/track"));
                resume::open(&target, encoding, start_params(), 0, |_, _| {}).await
            }
            _ => {
                let slot = Arc::clone(&slots[i % 2]);
                resume::open_channel(slot, start_params(), 0, |_, _| {}).await
            }
        };
        let (connection, _) = opened.unwrap_or_else(|e| panic!("session {i} opens: {e}"));
        sessions.push(Tracked {
            index: i,
            connection,
            frames: motion(i),
            poses: Vec::new(),
            resumes: 0,
            longest_move: Duration::ZERO,
        });
    }
    let placed = live(&replicas).await;
    assert_eq!(placed.iter().sum::<f64>(), SESSIONS as f64, "{placed:?}");
    assert!(placed.iter().all(|&n| n >= 4.0), "spread: {placed:?}");
    phase(&mut sessions, 0..120, Instant::now()).await;

    // SIGTERM: r1 drains, its sessions migrate while they stream.
    let drained = replicas[0].metric("hmdposer_sessions_live").await;
    replicas[0].signal(libc::SIGTERM);
    let drain = phase(&mut sessions, 120..240, Instant::now()).await;
    assert!(replicas[0].exited().await.success(), "a drain exits 0");
    let after_drain = live(&replicas[1..]).await;
    assert_eq!(after_drain.iter().sum::<f64>(), SESSIONS as f64);
    replicas[0] = replicas[0].restart(key, store);
    balancer_sees(&replicas[0]).await;

    // SIGKILL: r2 is gone with every session it held; they resume from its last snapshot in
    // Redis (up to 100 ms old), their clients send again the frames after it and drop the
    // poses heard twice.
    let victims = replicas[1].metric("hmdposer_sessions_live").await;
    assert!(victims >= 1.0, "r2 holds sessions to lose");
    replicas[1].signal(libc::SIGKILL);
    let crash = phase(&mut sessions, 240..360, Instant::now()).await;
    replicas[1].exited().await;
    replicas[1] = replicas[1].restart(key, store);
    balancer_sees(&replicas[1]).await;

    // A rolling restart: each replica in turn drains and comes back while the sessions stream.
    let mut rolling = Duration::ZERO;
    for (n, range) in [(0, 360..420), (1, 420..480), (2, 480..520)] {
        replicas[n].signal(libc::SIGTERM);
        rolling = rolling.max(phase(&mut sessions, range, Instant::now()).await);
        assert!(replicas[n].exited().await.success());
        replicas[n] = replicas[n].restart(key, store);
        balancer_sees(&replicas[n]).await;
    }
    // On a loaded machine a session can receive its phase's last pose before its replica's
    // `migrate` reaches it; the notice then waits in the stream and this last phase, with no
    // signal, is where the session follows it.
    rolling = rolling.max(phase(&mut sessions, 520..540, Instant::now()).await);
    eprintln!(
        "longest time a session was away (migrate notice or kill to resumed accepted): drain \
         {drain:?} ({drained} sessions), kill -9 {crash:?} ({victims} sessions), rolling restart \
         {rolling:?}"
    );

    // A move is a reconnect through the balancer: well under a second, unless the balancer
    // makes a session wait on a replica that is gone (HAProxy's default retries did: 3 s).
    for (what, away) in [
        ("drain", drain),
        ("kill", crash),
        ("rolling restart", rolling),
    ] {
        assert!(away < Duration::from_secs(2), "{what}: away for {away:?}");
    }
    for (i, (session, reference)) in sessions.iter().zip(&references).enumerate() {
        let got: Vec<JsonPose> = session.poses.iter().map(content).collect();
        assert_eq!(got.len(), reference.len(), "session {i}: every tick once");
        for (a, b) in got.iter().zip(reference) {
            assert_eq!(a, b, "session {i}, tick {}", b.tick_index);
        }
    }
    // Every session moved in the rolling restart (its replica drained), r1's and r2's before.
    assert!(sessions.iter().all(|s| s.resumes >= 1));
    let moves: usize = sessions.iter().map(|s| s.resumes).sum();
    assert!(
        moves as f64 >= SESSIONS as f64 + drained + victims,
        "{moves} moves: {drained} drained, {victims} lost"
    );
    assert_eq!(live(&replicas).await.iter().sum::<f64>(), SESSIONS as f64);
    drop(sessions);
}

//! Live session recording (`--record-dir`): a recorded loopback session replays bit for bit
//! (frames the backlog dropped, an invalid frame, a calibration and multi-tick model calls
//! included); opting out and consent; the size and age limits.

use std::path::{Path, PathBuf};
use std::time::Duration;

use hmdposer::body::BodyModel;
use hmdposer::calibration::Calibration;
use hmdposer::client::transport::{self, Received};
use hmdposer::model::Model;
use hmdposer::protocol::recording::{self, Meta, MESSAGES_FILE, META_FILE};
use hmdposer::protocol::{Encoding, Inbound, JsonPose, JsonServerMessage, StartParams};
use hmdposer::replay::Taken;
use hmdposer::service::recorder::RecordConfig;

use crate::server_support::{
    body_model, config, frames_90hz, limits, model_dir, start_params, TestServer,
};

/// A fresh directory of its own, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> TempDir {
        let path = std::env::temp_dir().join(format!("hmdposer-rec-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&path);
        std::fs::create_dir_all(&path).unwrap();
        TempDir(path)
    }
    fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn record_config(dir: &Path) -> RecordConfig {
    RecordConfig {
        dir: dir.to_path_buf(),
        consent_required: false,
        max_session_bytes: 64 << 20,
        max_total_bytes: 1 << 30,
        max_age: Duration::from_secs(3600),
    }
}

async fn recording_server(record: RecordConfig) -> TestServer {
    let mut config = config(limits());
    config.record = Some(record);
    TestServer::start_config(config).await
}

/// The recordings in `dir` once every one is closed (the writer runs on its own thread).
async fn finished_recordings(dir: &Path, expected: usize) -> Vec<(PathBuf, Meta)> {
    for _ in 0..500 {
        let mut found = Vec::new();
        for entry in std::fs::read_dir(dir).unwrap().flatten() {
            let Ok(text) = std::fs::read_to_string(entry.path().join(META_FILE)) else {
                continue;
            };
            let meta: Meta = serde_json::from_str(&text).unwrap();
            if meta.ended_unix_ms.is_some() {
                found.push((entry.path(), meta));
            }
        }
        if found.len() >= expected {
            found.sort_by_key(|(_, m)| m.started_unix_ms);
            return found;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    panic!("{expected} recordings not closed in {}", dir.display());
}

/// Streams `messages` (unpaced) on one WebSocket session and returns its poses.
async fn session(server: &TestServer, start: StartParams, messages: Vec<Inbound>) -> Vec<JsonPose> {
    let connection = transport::connect(&server.ws_url(), Encoding::Json, Inbound::Start(start))
        .await
        .expect("connects");
    let transport::Connection { send, mut receive } = connection;
    tokio::spawn(async move {
        for message in messages {
            send.send(message).await.unwrap();
        }
        send.send(Inbound::End).await.unwrap();
    });
    let mut poses = Vec::new();
    loop {
        match tokio::time::timeout(Duration::from_secs(30), receive.recv()).await {
            Ok(Some(Received::Message(JsonServerMessage::Pose(p)))) => poses.push(p),
            Ok(Some(Received::Message(_))) => {}
            Ok(Some(Received::Closed(_))) | Ok(None) => return poses,
            Err(_) => panic!("the session did not close"),
        }
    }
}

fn frames(frames: Vec<hmdposer::frame::Frame>) -> Vec<Inbound> {
    frames
        .into_iter()
        .map(|f| Inbound::Frame(Box::new(f)))
        .collect()
}

#[tokio::test]
async fn a_recorded_session_replays_bit_for_bit() {
    let dir = TempDir::new("replay");
    let server = recording_server(record_config(dir.path())).await;
    // Unpaced, so that the server steps backlogs in multi-tick chunks and drops frames beyond
    // --max-session-backlog (neither may show in the replay); an invalid frame and a
    // calibration in the middle.
    let mut all = frames_90hz(400);
    let mut invalid = all[150].clone();
    invalid.time_s = all[149].time_s + 1e-4;
    if let Some(head) = &mut invalid.head {
        head.orientation = [0.0; 4];
    }
    let mut messages = frames(all.drain(..150).collect());
    messages.push(Inbound::Frame(Box::new(invalid)));
    messages.push(Inbound::Calibrate(Calibration::Standing));
    messages.extend(frames(all));
    // Smoothed and rigged: both are part of the recorded start, and the filter's memory must
    // evolve in the replay exactly as it did on the server.
    let mut start = start_params();
    start.output.smoothing = Some(hmdposer::smoothing::Smoothing::new(2.0, 0.5).unwrap());
    start.output.rig = hmdposer::rig::Rig::Vrm;
    let served = session(&server, start, messages).await;
    server.stop().await;
    // A stopped server has waited for its writer: the recording is closed on disk already.
    let closed_at_stop = std::fs::read_dir(dir.path())
        .unwrap()
        .flatten()
        .all(|entry| {
            let text = std::fs::read_to_string(entry.path().join(META_FILE)).unwrap();
            serde_json::from_str::<Meta>(&text)
                .unwrap()
                .ended_unix_ms
                .is_some()
        });
    assert!(closed_at_stop);

    let [(path, meta)] = finished_recordings(dir.path(), 1).await.try_into().unwrap();
    assert!(meta.complete, "{meta:?}");
    assert_eq!(meta.gaps, 0);
    let recorded = recording::read(&path).unwrap();
    assert!(
        recorded.chunks.iter().any(|&(_, ticks)| ticks > 1),
        "the server stepped some backlog in multi-tick chunks: {:?}",
        &recorded.chunks[..recorded.chunks.len().min(20)]
    );
    assert!(recorded
        .messages
        .iter()
        .any(|m| matches!(m, Taken::Calibrate(Calibration::Standing))));
    let first_line = std::fs::read_to_string(path.join(MESSAGES_FILE)).unwrap();
    let first_line = first_line.lines().next().unwrap();
    assert!(first_line.starts_with("{\"start\":") && !first_line.contains("resume"));

    let model = Model::load(model_dir()).unwrap();
    let body = BodyModel::load(body_model()).unwrap();
    let mut worker = model.worker();
    let replayed = hmdposer::replay::replay_chunked(
        &mut worker,
        &body,
        recorded.session_config(),
        &recorded.messages,
        &recorded.chunks,
    )
    .unwrap();
    assert_eq!(
        replayed.rejected.len(),
        1,
        "the invalid frame, as on the server"
    );
    assert_eq!(replayed.poses.len(), served.len());
    for (s, r) in served.iter().zip(&replayed.poses) {
        assert_eq!(s.tick_index, r.tick);
        assert_eq!(
            s.local_quats,
            r.pose.local_quats.to_vec(),
            "tick {}",
            r.tick
        );
        assert_eq!(s.root_position, r.pose.root_position, "tick {}", r.tick);
        assert_eq!(
            s.joints.as_deref(),
            Some(&r.pose.joints[..]),
            "tick {}",
            r.tick
        );
        assert_eq!(
            s.betas.as_deref(),
            Some(&r.pose.betas[..]),
            "tick {}",
            r.tick
        );
        assert_eq!(
            s.rig_quats.as_deref(),
            r.pose.rig_quats.as_ref().map(|q| &q[..]),
            "tick {}",
            r.tick
        );
    }

    // `hmdposer replay --recording` writes the same joints; on another model it refuses.
    let out = dir.path().join("replayed.npz");
    let replay = |model: &Path, body: &Path| {
        std::process::Command::new(env!("CARGO_BIN_EXE_hmdposer"))
            .args(["replay", "--recording"])
            .arg(&path)
            .arg("--model")
            .arg(model)
            .arg("--body-model")
            .arg(body)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap()
    };
    let done = replay(&model_dir(), &body_model());
    assert!(
        done.status.success(),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    let mut npz = hmdposer::npy::Npz::open(&out).unwrap();
    let joints: hmdposer::npy::NdArray<f32> = npz.read("joints").unwrap();
    let served_joints: Vec<f32> = served
        .iter()
        .flat_map(|p| p.joints.clone().unwrap().into_iter().flatten())
        .collect();
    assert_eq!(joints.data, served_joints);
    let refused = replay(
        Path::new("models/default"),
        Path::new("models/default/body.npz"),
    );
    assert!(!refused.status.success());
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(stderr.contains("recorded on model"), "{stderr}");
}

#[tokio::test]
async fn sessions_opt_out_and_consent_is_honoured() {
    let with = |record| StartParams {
        record,
        ..start_params()
    };
    let dir = TempDir::new("opt-out");
    let server = recording_server(record_config(dir.path())).await;
    session(&server, with(Some(false)), frames(frames_90hz(30))).await;
    session(&server, with(None), frames(frames_90hz(30))).await;
    server.stop().await;
    let found = finished_recordings(dir.path(), 1).await;
    assert_eq!(found.len(), 1, "the session that opted out is not recorded");

    let dir = TempDir::new("consent");
    let mut consent = record_config(dir.path());
    consent.consent_required = true;
    let server = recording_server(consent).await;
    session(&server, with(None), frames(frames_90hz(30))).await;
    session(&server, with(Some(true)), frames(frames_90hz(30))).await;
    server.stop().await;
    let found = finished_recordings(dir.path(), 1).await;
    assert_eq!(found.len(), 1, "only the session that agreed is recorded");
}

#[tokio::test]
async fn recordings_stop_at_their_size_and_old_ones_are_deleted() {
    let dir = TempDir::new("limits");
    // An old finished recording, and a big one, as an earlier run left them.
    let plant = |name: &str, started_unix_ms: u64, bytes: usize| {
        let path = dir.path().join(name);
        std::fs::create_dir_all(&path).unwrap();
        let meta = serde_json::json!({"format": "hmdposer-recording/1", "started_unix_ms": started_unix_ms});
        std::fs::write(path.join(META_FILE), meta.to_string()).unwrap();
        std::fs::write(path.join(MESSAGES_FILE), vec![b' '; bytes]).unwrap();
        path
    };
    let now = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_millis() as u64;
    let old = plant("old", now - 2 * 3600 * 1000, 10);
    let big = plant("big", now - 60_000, 300_000);
    let mut limits = record_config(dir.path());
    limits.max_session_bytes = 8 * 1024;
    limits.max_total_bytes = 200_000;
    let server = recording_server(limits).await;
    assert!(
        !old.exists(),
        "older than --record-max-age-h: deleted at start"
    );
    assert!(
        !big.exists(),
        "beyond --record-max-total-mb: the oldest goes"
    );
    session(&server, start_params(), frames(frames_90hz(90))).await;
    let metrics = server.metrics().await;
    server.stop().await;
    let [(_, meta)] = finished_recordings(dir.path(), 1).await.try_into().unwrap();
    assert!(meta.truncated && !meta.complete, "{meta:?}");
    assert!(meta.bytes <= 8 * 1024);
    let recorder_lines: Vec<&str> = metrics.lines().filter(|l| l.contains("record")).collect();
    assert!(
        metrics.contains("hmdposer_recordings_deleted_total{reason=\"age\"} 1"),
        "{recorder_lines:#?}"
    );
    assert!(metrics.contains("hmdposer_recordings_deleted_total{reason=\"total_size\"} 1"));
}

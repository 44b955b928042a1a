//! Cost of a session snapshot: taking the state, sealing it into a resume token (protobuf,
//! HMAC-SHA256, base64) and opening it again; what the snapshot store spends per session per
//! interval (docs/performance.md, "Snapshots"). The embedded default model, or the model
//! directory in HMDPOSER_BENCH_MODEL (e.g. models/local/official-random from
//! tools/model/make_random.py) with the default body.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use hmdposer::client::demo::demo_frames;
use hmdposer::model::{default_body, default_model, Model};
use hmdposer::protocol::snapshot::{Identity, Origin, Sealer, SessionKeys};
use hmdposer::protocol::{Encoding, Inbound, StartParams};
use hmdposer::replay::replay_into;
use hmdposer::session::Session;

fn start() -> StartParams {
    // The client's own defaults, as the wire would carry them.
    let text = r#"{"start": {"expected_input_rate_hz": 90, "output": {"joint_positions": true}}}"#;
    match Encoding::Json.decode_client(hmdposer::protocol::Payload::Text(text)) {
        Ok(Inbound::Start(params)) => params,
        other => panic!("{other:?}"),
    }
}

fn bench_snapshot(c: &mut Criterion) {
    let (model, label) = match std::env::var_os("HMDPOSER_BENCH_MODEL") {
        Some(dir) => (
            Model::load(std::path::Path::new(&dir)).expect("HMDPOSER_BENCH_MODEL loads"),
            dir.to_string_lossy().into_owned(),
        ),
        None => (
            default_model().expect("embedded model"),
            "default model".into(),
        ),
    };
    let body = default_body().expect("embedded body");
    let params = start();
    let mut session = Session::new(params.session_config(600), model.state_len());
    let mut worker = model.worker();
    replay_into(&mut worker, &body, &mut session, &demo_frames(2.0, 90.0)).unwrap();
    let sealer = Sealer {
        keys: SessionKeys::from_file_contents(&[b'k'; 32]).unwrap(),
        identity: Identity::new(model.manifest(), &body),
        ttl_ms: 300_000,
    };
    let origin = Origin {
        session_id: "1",
        tenant: "",
        params: &params,
        resume_id: Some("0123456789abcdef0123456789abcdef"),
    };
    let state = session.snapshot().unwrap();
    let token = sealer.seal(&origin, &state, 0).token;
    println!(
        "snapshot: {label} (hidden {}), token of {} bytes",
        model.hidden_size(),
        token.len()
    );
    let mut group = c.benchmark_group("snapshot");
    group.throughput(Throughput::Elements(1));
    group.bench_function("take state", |b| b.iter(|| black_box(session.snapshot())));
    group.bench_function("seal", |b| {
        b.iter(|| black_box(sealer.seal(&origin, black_box(&state), 0)))
    });
    group.bench_function("open", |b| {
        b.iter(|| black_box(sealer.open(black_box(&token), "", 0).unwrap()))
    });
    group.finish();
}

criterion_group!(benches, bench_snapshot);
criterion_main!(benches);

//! Resume tokens in the core: a session sealed mid-stream and restored from its token sends
//! exactly (bit for bit) the poses an uninterrupted session sends, on every runtime; a forged,
//! altered, expired, foreign-model, foreign-body or other tenant's token is refused, and a
//! validly signed state holding a NaN is never loaded. Servers: tests/server_resume.rs.

use hmdposer::body::BodyModel;
use hmdposer::calibration::Calibration;
use hmdposer::frame::Frame;
use hmdposer::model::native::Kernel;
use hmdposer::model::{default_model_dir, Model, Runtime};
use hmdposer::protocol::snapshot::{
    Identity, KeyError, Origin, ResumeError, Sealer, SessionKeys, FORMAT,
};
use hmdposer::protocol::StartParams;
use hmdposer::replay::replay_into;
use hmdposer::session::{PoseOut, Session, SessionState};

use crate::server_support::*;

const KEY: &[u8] = b"0123456789abcdef0123456789abcdef-test-key";
const NOW_MS: u64 = 1_800_000_000_000;
const TTL_MS: u64 = 60_000;

fn identity(model: &Model, body: &BodyModel) -> Identity {
    Identity::new(model.manifest(), body)
}

fn sealer(identity: Identity) -> Sealer {
    Sealer {
        keys: SessionKeys::from_file_contents(KEY).unwrap(),
        identity,
        ttl_ms: TTL_MS,
    }
}

/// Every runtime this build and CPU can run, with a note for the ones it cannot.
fn runtimes() -> Vec<Runtime> {
    let mut runtimes = vec![Runtime::Native];
    if cfg!(feature = "tract") {
        runtimes.push(Runtime::Tract);
    } else {
        println!("tract not tested: built without the `tract` feature");
    }
    match Kernel::amx_bf16() {
        Ok(_) => runtimes.push(Runtime::NativeBf16),
        Err(reason) => println!("native-bf16 not tested here: {reason}"),
    }
    runtimes
}

/// The demo motion with a standing calibration after frame 40, as the server would apply it.
struct Script {
    params: StartParams,
    frames: Vec<Frame>,
    calibrate_after: usize,
}

impl Script {
    fn new() -> Self {
        Script {
            params: start_params(),
            frames: frames_90hz(240),
            calibrate_after: 40,
        }
    }

    fn session(&self, model: &Model) -> Session {
        Session::new(self.params.session_config(600), model.state_len())
    }

    /// Runs frames `range` on `session` (calibrating where the script says), returning poses.
    fn run(
        &self,
        model: &Model,
        body: &BodyModel,
        session: &mut Session,
        range: std::ops::Range<usize>,
    ) -> Vec<PoseOut> {
        let mut worker = model.worker();
        let mut poses = Vec::new();
        let cut = self.calibrate_after.clamp(range.start, range.end);
        for part in [range.start..cut, cut..range.end] {
            if part.start == self.calibrate_after && part.start > 0 {
                session.calibrate(&Calibration::Standing, body).unwrap();
            }
            let replayed = replay_into(&mut worker, body, session, &self.frames[part]).unwrap();
            assert!(replayed.rejected.is_empty(), "{:?}", replayed.rejected);
            poses.extend(replayed.poses);
        }
        poses
    }
}

fn bits(poses: &[PoseOut]) -> Vec<u32> {
    let mut out = Vec::new();
    for p in poses {
        out.push(p.tick as u32);
        out.extend(p.pose.local_quats.iter().flatten().map(|v| v.to_bits()));
        out.extend(p.pose.root_position.iter().map(|v| v.to_bits()));
        out.extend(p.pose.joints.iter().flatten().map(|v| v.to_bits()));
        out.extend(p.pose.betas.iter().map(|v| v.to_bits()));
    }
    out
}

#[test]
fn a_restored_session_continues_bit_for_bit_on_every_runtime() {
    let script = Script::new();
    let body = BodyModel::load(body_model()).unwrap();
    let fixtures = runtimes()
        .into_iter()
        .map(|runtime| (Model::load_with(model_dir(), runtime).unwrap(), "fixture"));
    // The embedded default too: a trained network, and the token size users see.
    let default = Model::from_dir_with(default_model_dir().unwrap(), Runtime::Native).unwrap();
    for (model, name) in fixtures.chain([(default, "default")]) {
        assert_resumes_exactly(&script, &model, &body, name);
    }
}

/// One session cut mid-stream, sealed, opened and restored sends exactly the poses of the
/// same session run through.
fn assert_resumes_exactly(script: &Script, model: &Model, body: &BodyModel, name: &str) {
    let runtime = model.runtime();
    let all = script.frames.len();
    let mut reference = script.session(model);
    let expected = script.run(model, body, &mut reference, 0..all);

    // Cut after 97 frames, with the 98th accepted but not stepped: the token carries a
    // queued tick too, and the calibration made before it.
    let cut = 97;
    let mut first = script.session(model);
    let mut got = script.run(model, body, &mut first, 0..cut);
    let queued = first.push(&script.frames[cut]).unwrap();
    assert!(queued > 0, "frame {cut} completes a tick");
    let state = first.snapshot().expect("no call holds the state");
    assert_eq!(state.queue.len(), queued);
    let sealer = sealer(identity(model, body));
    let origin = Origin {
        session_id: "s-1",
        tenant: "",
        params: &script.params,
        resume_id: None,
    };
    let token = sealer.seal(&origin, &state, NOW_MS);
    assert_eq!(token.tick_index, got.last().unwrap().tick + 1);
    assert_eq!(token.input_time_s, Some(script.frames[cut].time_s));
    println!(
        "{name} model, {runtime}: resume token of {} bytes ({} LSTM values, {} queued)",
        token.token.len(),
        2 * model.state_len(),
        state.queue.len()
    );
    // Small next to a second of poses: the LSTM state at 4 bytes a value, base64'd, plus
    // a few KB of everything else.
    assert!(token.token.len() < 4 * 2 * model.state_len() * 4 / 3 + 6000);

    let restored = sealer.open(&token.token, "", NOW_MS + 1).unwrap();
    assert_eq!(restored.params, script.params, "start parameters survive");
    assert_eq!(restored.state, state, "the state survives the wire exactly");
    assert_eq!(restored.origin_session_id, "s-1");
    let config = restored.params.session_config(600);
    let mut resumed = Session::restore(config, model.state_len(), restored.state).unwrap();
    got.extend(script.run(model, body, &mut resumed, cut + 1..all));
    assert_eq!(got.len(), expected.len(), "{runtime}: one pose per tick");
    assert_eq!(
        bits(&got),
        bits(&expected),
        "{runtime}: poses differ after resume"
    );
    assert_eq!(got, expected);
}

#[test]
fn a_smoothed_session_resumes_with_its_filter() {
    // The One Euro filter's memory is session state: without it in the token the first poses
    // after the resume would jump.
    let mut script = Script::new();
    script.params.output.smoothing = Some(hmdposer::smoothing::Smoothing::new(1.0, 0.5).unwrap());
    let body = BodyModel::load(body_model()).unwrap();
    let model = Model::from_dir_with(default_model_dir().unwrap(), Runtime::Native).unwrap();
    let raw = Script::new();
    let (mut a, mut b) = (script.session(&model), raw.session(&model));
    let all = script.frames.len();
    let smoothed = script.run(&model, &body, &mut a, 0..all);
    let unsmoothed = raw.run(&model, &body, &mut b, 0..all);
    assert_ne!(
        bits(&smoothed),
        bits(&unsmoothed),
        "smoothing changes the poses"
    );
    // The network's own output is left as it was.
    assert_eq!(smoothed[9].pose.pose6d, unsmoothed[9].pose.pose6d);
    assert_resumes_exactly(&script, &model, &body, "default, smoothed");
}

/// A sealed token of the script's session after 50 frames.
fn sealed(sealer: &Sealer, tenant: &str) -> (String, SessionState) {
    let script = Script::new();
    let model = Model::load(model_dir()).unwrap();
    let body = BodyModel::load(body_model()).unwrap();
    let mut session = script.session(&model);
    script.run(&model, &body, &mut session, 0..50);
    let state = session.snapshot().unwrap();
    let origin = Origin {
        session_id: "s-7",
        tenant,
        params: &script.params,
        resume_id: None,
    };
    (sealer.seal(&origin, &state, NOW_MS).token, state)
}

fn ours() -> Sealer {
    let model = Model::load(model_dir()).unwrap();
    let body = BodyModel::load(body_model()).unwrap();
    sealer(identity(&model, &body))
}

#[test]
fn tokens_that_are_not_ours_are_refused() {
    use base64::Engine as _;
    let b64 = base64::engine::general_purpose::URL_SAFE_NO_PAD;
    let sealer = ours();
    let (token, _) = sealed(&sealer, "acme");
    assert!(sealer.open(&token, "acme", NOW_MS).is_ok());

    // Any one byte changed, anywhere in the signed message: the signature no longer verifies
    // (or the envelope no longer decodes).
    let raw = b64.decode(&token).unwrap();
    for at in [0, raw.len() / 3, raw.len() / 2, raw.len() - 1] {
        let mut altered = raw.clone();
        altered[at] ^= 0x20;
        let refused = sealer
            .open(&b64.encode(&altered), "acme", NOW_MS)
            .unwrap_err();
        assert!(
            matches!(refused, ResumeError::Forged | ResumeError::Malformed(_)),
            "byte {at}: {refused:?}"
        );
    }
    // Signed by a replica with another key.
    let stranger = Sealer {
        keys: SessionKeys::random(),
        ..ours()
    };
    let (foreign, _) = sealed(&stranger, "acme");
    assert_eq!(
        sealer.open(&foreign, "acme", NOW_MS),
        Err(ResumeError::Forged)
    );
    assert!(matches!(
        sealer.open("not a token!", "acme", NOW_MS),
        Err(ResumeError::Malformed(_))
    ));
    assert!(matches!(
        sealer.open(&b64.encode(b"\x0a\x03abc"), "acme", NOW_MS),
        Err(ResumeError::Forged)
    ));

    assert_eq!(
        sealer.open(&token, "acme", NOW_MS + TTL_MS + 5),
        Err(ResumeError::Expired(5))
    );
    assert_eq!(
        sealer.open(&token, "globex", NOW_MS),
        Err(ResumeError::OtherTenant)
    );
    assert_eq!(
        sealer.open(&token, "", NOW_MS),
        Err(ResumeError::OtherTenant)
    );

    let other_model = Sealer {
        identity: Identity {
            model_sha256: "ab".repeat(32),
            ..sealer.identity.clone()
        },
        ..ours()
    };
    assert!(matches!(
        other_model.open(&token, "acme", NOW_MS),
        Err(ResumeError::OtherModel { .. })
    ));
    let other_body = Sealer {
        identity: Identity {
            body_sha256: "cd".repeat(32),
            ..sealer.identity.clone()
        },
        ..ours()
    };
    assert!(matches!(
        other_body.open(&token, "acme", NOW_MS),
        Err(ResumeError::OtherBody { .. })
    ));
}

#[test]
fn a_signed_state_with_a_nan_is_never_loaded() {
    let sealer = ours();
    let (_, state) = sealed(&sealer, "");
    let params = start_params();
    let model = Model::load(model_dir()).unwrap();
    let origin = Origin {
        session_id: "s-9",
        tenant: "",
        params: &params,
        resume_id: None,
    };
    let poisoned = [
        |s: &mut SessionState| s.lstm.c[3] = f32::NAN,
        |s: &mut SessionState| s.betas[0] = f32::INFINITY,
        |s: &mut SessionState| s.resampler.grid_origin_s = f64::NAN,
    ];
    for poison in poisoned {
        let mut bad = state.clone();
        poison(&mut bad);
        // Signed as a replica with a bug would sign it: the signature is fine.
        let token = sealer.seal(&origin, &bad, NOW_MS).token;
        let restored = sealer.open(&token, "", NOW_MS).unwrap();
        let config = restored.params.session_config(600);
        let refused = Session::restore(config, model.state_len(), restored.state).unwrap_err();
        assert!(refused.to_string().contains("not finite"), "{refused}");
    }
    // A state for a model of another size does not fit.
    let mut short = state.clone();
    short.lstm.h.pop();
    let config = params.session_config(600);
    assert!(Session::restore(config, model.state_len(), short).is_err());
}

#[test]
fn session_keys_are_long_lines_and_rotate() {
    assert_eq!(
        SessionKeys::from_file_contents(b"\n  \n").err(),
        Some(KeyError::Empty)
    );
    assert_eq!(
        SessionKeys::from_file_contents(b"short\n").err(),
        Some(KeyError::Short { line: 1, bytes: 5 })
    );
    // Rotation: the new key signs, the old one still verifies tokens already handed out.
    let old = ours();
    let (token, _) = sealed(&old, "");
    let mut both = KEY.to_vec();
    both.splice(
        0..0,
        b"a-new-key-of-more-than-32-bytes-here\n".iter().copied(),
    );
    let rotated = Sealer {
        keys: SessionKeys::from_file_contents(&both).unwrap(),
        ..ours()
    };
    assert!(rotated.keys.shared());
    assert!(rotated.open(&token, "", NOW_MS).is_ok());
    let (new_token, _) = sealed(&rotated, "");
    assert_eq!(old.open(&new_token, "", NOW_MS), Err(ResumeError::Forged));
    assert!(!SessionKeys::random().shared());
    assert_eq!(FORMAT, "hmdposer-session/1");
}

/// Where a client does not send the frames it sent after the snapshot (it lost them), the
/// resumed session starts from state up to a snapshot interval old, across a gap: how far its
/// joints are from the uninterrupted session's, and how fast that fades. Measured on the
/// embedded default model, reported in docs/api.md ("Resume"). A client that sends them again,
/// as `hmdposer client` does, continues exactly (the tests above).
#[test]
fn a_resume_without_the_missed_frames_reconverges() {
    use hmdposer::model::default_body;
    let model = Model::from_dir_with(default_model_dir().unwrap(), Runtime::Native).unwrap();
    let body = default_body().unwrap();
    let frames = frames_90hz(900);
    let params = start_params();
    let config = || params.session_config(600);
    let mut worker = model.worker();
    let mut reference = Session::new(config(), model.state_len());
    let expected = replay_into(&mut worker, &body, &mut reference, &frames)
        .unwrap()
        .poses;
    let at_time = |t: f64| {
        expected
            .iter()
            .find(|p| (p.time_s - t).abs() < 1e-9)
            .expect("a reference tick at that time")
    };
    // Snapshot after 4 s; the next 0.5 s of frames never reach the resumed session.
    let (cut, lag) = (360, 45);
    let mut first = Session::new(config(), model.state_len());
    replay_into(&mut worker, &body, &mut first, &frames[..cut]).unwrap();
    let mut resumed =
        Session::restore(config(), model.state_len(), first.snapshot().unwrap()).unwrap();
    let after = replay_into(&mut worker, &body, &mut resumed, &frames[cut + lag..]).unwrap();
    assert!(after.rejected.is_empty());
    let resumed_at = frames[cut + lag].time_s;
    let windows = [0.1, 0.25, 0.5, 1.0, 2.0, 5.0];
    let mut worst = vec![0.0f32; windows.len()];
    for pose in &after.poses {
        let since = pose.time_s - resumed_at;
        let reference = at_time(pose.time_s);
        let deviation = pose
            .pose
            .joints
            .iter()
            .zip(&reference.pose.joints)
            .map(|(a, b)| (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f32>().sqrt())
            .fold(0.0f32, f32::max);
        if let Some(w) = windows.iter().position(|&end| since < end) {
            worst[w] = worst[w].max(deviation);
        }
    }
    let mut from = 0.0;
    for (end, deviation) in windows.iter().zip(&worst) {
        println!(
            "resumed 0.5 s late: {from:.2}-{end:.2} s after, max joint deviation {:.1} mm",
            deviation * 1000.0
        );
        from = *end;
    }
    assert!(worst[0] > 0.0, "a stale state leaves a trace");
    // Measured 2026-12-21: 168, 21, 3.5, 3.2, 0.0, 0.0 mm.
    assert!(
        worst[4] < 1e-3 && worst[5] < 1e-3,
        "gone within a second: {worst:?}"
    );
}

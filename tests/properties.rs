//! Property tests (proptest) of the invariants the service rests on, each over generated
//! inputs: a rejected frame leaves its session exactly as it was (the poses after it are
//! bit-identical to a stream without it), poses are finite whatever the device timing, one
//! tick per 1/60 s of device time, and no byte string or text crashes a decoder.
//!
//! `PROPTEST_CASES=N` raises the number of cases (docs/security.md gives an on-demand run).

use hmdposer::body::BodyModel;
use hmdposer::client::demo::demo_frames;
use hmdposer::frame::Frame;
use hmdposer::model::Model;
use hmdposer::protocol::{client_message_to_proto, Encoding, Inbound, Payload};
use hmdposer::replay::{replay_frames, FrameReplay};
use hmdposer::session::PoseOut;
use proptest::prelude::*;
use prost::Message;

use crate::server_support::*;

/// `PROPTEST_CASES` if set, else `default`.
fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn run(frames: &[Frame]) -> FrameReplay {
    // Loaded per case: the fixture is small, and proptest cases stay independent.
    let model = Model::load(model_dir()).expect("fixture model loads");
    let body = BodyModel::load(body_model()).expect("fixture body loads");
    let mut worker = model.worker();
    let config = start_params().session_config(usize::MAX);
    replay_frames(&mut worker, &body, config, frames).expect("replay runs")
}

/// Ways to break a frame that validation must catch.
#[derive(Debug, Clone, Copy)]
enum Corruption {
    NonFinitePosition(usize, f32),
    NonFiniteOrientation(usize, f32),
    ZeroOrientation,
    NoHead,
    /// The previous frame's time again: not strictly increasing.
    RepeatedTime,
    TimeBackwards(f64),
    NonFiniteTime(f64),
}

fn corruption() -> impl Strategy<Value = Corruption> {
    let non_finite = prop_oneof![Just(f32::NAN), Just(f32::INFINITY), Just(f32::NEG_INFINITY)];
    prop_oneof![
        (0..3usize, non_finite.clone()).prop_map(|(i, v)| Corruption::NonFinitePosition(i, v)),
        (0..4usize, non_finite).prop_map(|(i, v)| Corruption::NonFiniteOrientation(i, v)),
        Just(Corruption::ZeroOrientation),
        Just(Corruption::NoHead),
        Just(Corruption::RepeatedTime),
        (0.001..10.0f64).prop_map(Corruption::TimeBackwards),
        prop_oneof![Just(f64::NAN), Just(f64::INFINITY)].prop_map(Corruption::NonFiniteTime),
    ]
}

/// `next` broken by `corruption`, sent after `previous`.
fn corrupt(previous: &Frame, next: &Frame, corruption: Corruption) -> Frame {
    let mut frame = next.clone();
    let head = frame.head.as_mut().expect("the demo has a head");
    match corruption {
        Corruption::NonFinitePosition(i, v) => head.position[i] = v,
        Corruption::NonFiniteOrientation(i, v) => head.orientation[i] = v,
        Corruption::ZeroOrientation => head.orientation = [0.0; 4],
        Corruption::NoHead => frame.head = None,
        Corruption::RepeatedTime => frame.time_s = previous.time_s,
        Corruption::TimeBackwards(dt) => frame.time_s = previous.time_s - dt,
        Corruption::NonFiniteTime(t) => frame.time_s = t,
    }
    frame
}

fn assert_finite(poses: &[PoseOut]) {
    for pose in poses {
        let json = serde_json::to_string(&pose.pose).unwrap();
        // serde_json writes a non-finite f64 as null.
        assert!(!json.contains("null"), "tick {}: {json}", pose.tick);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(32), ..ProptestConfig::default() })]

    /// A NaN never reaches an LSTM state, and a rejected frame changes nothing: the stream with
    /// bad frames interleaved gives exactly the poses of the stream without them.
    #[test]
    fn rejected_frames_leave_the_session_unchanged(
        insertions in prop::collection::vec((1..60usize, corruption()), 1..8),
    ) {
        let clean = demo_frames(0.7, 90.0);
        let mut dirty = Vec::new();
        for (i, frame) in clean.iter().enumerate() {
            dirty.push(frame.clone());
            let inserted_here = insertions.iter().find(|(at, _)| *at == i);
            if let (Some((_, how)), Some(next)) = (inserted_here, clean.get(i + 1)) {
                dirty.push(corrupt(frame, next, *how));
            }
        }
        let inserted = dirty.len() - clean.len();
        let (expected, got) = (run(&clean), run(&dirty));
        prop_assert_eq!(got.rejected.len(), inserted, "every corrupted frame is rejected");
        prop_assert!(!expected.poses.is_empty());
        prop_assert_eq!(&got.poses, &expected.poses);
        assert_finite(&got.poses);
    }

    /// Whatever the device rate and jitter, poses are finite and come one per 1/60 s of
    /// device time, in order.
    #[test]
    fn one_finite_pose_per_model_tick_at_any_device_timing(
        rate_hz in 24.0..240.0f64,
        jitter in prop::collection::vec(-0.3..0.3f64, 120),
    ) {
        let base = demo_frames(120.0 / rate_hz, rate_hz);
        let frames: Vec<Frame> = base
            .iter()
            .zip(&jitter)
            // Half a period later, so that jitter never makes a time negative.
            .map(|(frame, j)| Frame { time_s: frame.time_s + (0.5 + j) / rate_hz, ..frame.clone() })
            .collect();
        let replayed = run(&frames);
        prop_assert!(replayed.rejected.is_empty(), "{:?}", replayed.rejected);
        let span = frames.last().unwrap().time_s - frames[0].time_s;
        let expected = (span * 60.0).floor() as i64;
        let got = replayed.poses.len() as i64;
        prop_assert!((got - expected).abs() <= 1, "{got} poses over {span} s");
        for (k, pose) in replayed.poses.iter().enumerate() {
            prop_assert_eq!(pose.tick, k as u64);
        }
        assert_finite(&replayed.poses);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(2048), ..ProptestConfig::default() })]

    /// Any bytes as a binary WebSocket message or gRPC payload: a message or an error, never a
    /// panic.
    #[test]
    fn protobuf_decoding_never_panics(bytes in prop::collection::vec(any::<u8>(), 0..512)) {
        let _ = Encoding::Protobuf.decode_client(Payload::Binary(&bytes));
    }

    /// Valid messages (a start, a frame) with bytes overwritten, inserted and cut: deep in the
    /// decoder, where random bytes rarely reach.
    #[test]
    fn mutated_protobuf_messages_never_panic(
        which in 0..2usize,
        edits in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>(), 0..3u8), 1..8),
    ) {
        let message = match which {
            0 => Inbound::Start(start_params()),
            _ => Inbound::Frame(Box::new(demo_frames(0.1, 90.0)[3].clone())),
        };
        let mut bytes = client_message_to_proto(message).encode_to_vec();
        for (at, byte, kind) in edits {
            let i = at.index(bytes.len().max(1));
            match kind {
                0 if !bytes.is_empty() => bytes[i] = byte,
                1 => bytes.insert(i.min(bytes.len()), byte),
                _ if !bytes.is_empty() => { bytes.remove(i); }
                _ => {}
            }
        }
        let _ = Encoding::Protobuf.decode_client(Payload::Binary(&bytes));
    }

    /// Any text, and text shaped like our JSON with random values, as a text message.
    #[test]
    fn json_decoding_never_panics(
        text in ".{0,256}",
        number in any::<f64>(),
        key in "[a-z_]{1,12}",
    ) {
        let _ = Encoding::Json.decode_client(Payload::Text(&text));
        for shaped in [
            format!(r#"{{"frame": {{"time_s": {number}, "head": {{"position": [{number}, 0, 0], "orientation": [0, 0, 0, 1]}}}}}}"#),
            format!(r#"{{"start": {{"{key}": {number}}}}}"#),
            format!(r#"{{"{key}": {{"{key}": [{number}]}}}}"#),
        ] {
            let _ = Encoding::Json.decode_client(Payload::Text(&shaped));
        }
    }
}

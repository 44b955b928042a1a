//! The JSON mirror of the protobuf messages (text WebSocket frames; docs/api.md and
//! docs/ws-schema.json describe it) <-> the protocol's wire-neutral types.

use glam::DQuat;

use super::*;
use crate::names::Named;

mod server;
pub use server::*;

/// A client text message: exactly one key, like the protobuf oneof.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JsonClientMessage {
    Start(Box<JsonStart>),
    /// The same object as one line of a JSONL recording.
    Frame(Box<Frame>),
    Calibrate(JsonCalibrate),
    End {},
    Checkpoint {},
}

/// `{"standing": {}}`, `{"t_pose": {}}` or `{"offsets": {"left_leg_imu": [x, y, z, w], ...}}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum JsonCalibrate {
    Standing {},
    TPose {},
    Offsets(JsonMountOffsets),
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct JsonMountOffsets {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub left_leg_imu: Option<[f64; 4]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub right_leg_imu: Option<[f64; 4]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pelvis_imu: Option<[f64; 4]>,
}

pub fn calibration_from_json(c: JsonCalibrate) -> Calibration {
    let q = |v: Option<[f64; 4]>| v.map(DQuat::from_array);
    match c {
        JsonCalibrate::Standing {} => Calibration::Standing,
        JsonCalibrate::TPose {} => Calibration::TPose,
        JsonCalibrate::Offsets(o) => {
            Calibration::Offsets([q(o.left_leg_imu), q(o.right_leg_imu), q(o.pelvis_imu)])
        }
    }
}

pub fn calibration_to_json(c: &Calibration) -> JsonCalibrate {
    let v = |q: &Option<DQuat>| q.map(|q| q.to_array());
    match c {
        Calibration::Standing => JsonCalibrate::Standing {},
        Calibration::TPose => JsonCalibrate::TPose {},
        Calibration::Offsets([l, r, p]) => JsonCalibrate::Offsets(JsonMountOffsets {
            left_leg_imu: v(l),
            right_leg_imu: v(r),
            pelvis_imu: v(p),
        }),
    }
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct JsonStart {
    /// "hmd" | "hmd-2imu" | "hmd-3imu"; absent: inferred from the first frame.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scenario: Option<String>,
    /// "openxr" (default) | "unity" | "zup".
    #[serde(skip_serializing_if = "Option::is_none")]
    pub input_convention: Option<String>,
    /// "specific-force" (default) | "world-linear".
    #[serde(skip_serializing_if = "Option::is_none")]
    pub acceleration_input: Option<String>,
    pub expected_input_rate_hz: f64,
    pub output: JsonOutput,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub fixed_betas: Vec<f32>,
    #[serde(skip_serializing_if = "String::is_empty")]
    pub client_session_id: String,
    /// A `DeviceProfile` name; absent: "joints".
    #[serde(skip_serializing_if = "Option::is_none")]
    pub device_profile: Option<String>,
    /// "grip" (default) | "aim".
    #[serde(skip_serializing_if = "Option::is_none")]
    pub controller_pose: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub device_offsets: Option<JsonDeviceOffsets>,
    /// Follow slow yaw drift of the IMUs against the headset.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub track_imu_headings: bool,
    /// A `migrate` or `checkpoint` notice's token: continue that session.
    #[serde(skip_serializing_if = "String::is_empty")]
    pub resume_token: String,
    /// An `accepted` message's `resume_id`: continue from the shared snapshot store.
    #[serde(skip_serializing_if = "String::is_empty")]
    pub resume_id: String,
    /// false: the user does not agree to the session being recorded; true: they do (what
    /// `--record-consent-required` asks for); absent: the server's default.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub record: Option<bool>,
}

/// `{"head": {"position": [x, y, z], "orientation": [x, y, z, w]}, "left_hand": ..., ...}`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct JsonDeviceOffsets {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub head: Option<JsonDeviceOffset>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub left_hand: Option<JsonDeviceOffset>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub right_hand: Option<JsonDeviceOffset>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JsonDeviceOffset {
    pub position: [f64; 3],
    pub orientation: [f64; 4],
}

impl JsonDeviceOffsets {
    fn to_offsets(&self) -> DeviceOffsets {
        let o = |e: &Option<JsonDeviceOffset>| {
            e.map(|e| {
                (
                    glam::DVec3::from_array(e.position),
                    DQuat::from_array(e.orientation),
                )
            })
        };
        DeviceOffsets {
            head: o(&self.head),
            left_hand: o(&self.left_hand),
            right_hand: o(&self.right_hand),
        }
    }

    fn from_offsets(offsets: &DeviceOffsets) -> Self {
        let e = |o: &Option<(glam::DVec3, DQuat)>| {
            o.map(|(t, q)| JsonDeviceOffset {
                position: t.to_array(),
                orientation: q.to_array(),
            })
        };
        JsonDeviceOffsets {
            head: e(&offsets.head),
            left_hand: e(&offsets.left_hand),
            right_hand: e(&offsets.right_hand),
        }
    }
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct JsonOutput {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub convention: Option<String>,
    pub pose6d: bool,
    pub global_rotations: bool,
    pub joint_positions: bool,
    pub betas: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rig: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vmc_target: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub smoothing: Option<JsonSmoothing>,
}

/// `start.output.smoothing`: the One Euro filter's knobs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JsonSmoothing {
    pub min_cutoff: f64,
    pub beta: f64,
}

/// A named value of a start message, or `invalid_start` naming the field and the choices.
pub(super) fn named<T: Named>(name: Option<&str>, field: &str) -> Result<Option<T>, ServiceError> {
    name.map(|n| T::parse_name(n).map_err(|e| ServiceError::invalid_start(field, e.to_string())))
        .transpose()
}

pub fn start_from_json(s: JsonStart) -> Result<StartParams, ServiceError> {
    let scenario = named(s.scenario.as_deref(), "start.scenario")?;
    let input_convention =
        named(s.input_convention.as_deref(), "start.input_convention")?.unwrap_or_default();
    let acceleration_input =
        named(s.acceleration_input.as_deref(), "start.acceleration_input")?.unwrap_or_default();
    let output = OutputSelection {
        convention: named(s.output.convention.as_deref(), "start.output.convention")?,
        pose6d: s.output.pose6d,
        global_rotations: s.output.global_rotations,
        joint_positions: s.output.joint_positions,
        betas: s.output.betas,
        rig: named(s.output.rig.as_deref(), "start.output.rig")?.unwrap_or_default(),
        vmc: false,
        smoothing: s
            .output
            .smoothing
            .map(|k| smoothing(k.min_cutoff, k.beta))
            .transpose()?,
    };
    validate_start(
        StartParams {
            scenario,
            input_convention,
            acceleration_input,
            expected_input_rate_hz: s.expected_input_rate_hz,
            output,
            fixed_betas: None,
            client_session_id: s.client_session_id,
            devices: DeviceSetup::default(),
            track_imu_headings: s.track_imu_headings,
            resume_token: (!s.resume_token.is_empty()).then_some(s.resume_token),
            resume_id: (!s.resume_id.is_empty()).then_some(s.resume_id),
            record: s.record,
            vmc_target: s.output.vmc_target.filter(|name| !name.is_empty()),
        },
        s.fixed_betas,
        DeviceFields {
            profile: s.device_profile.as_deref().unwrap_or_default(),
            controller_pose: s.controller_pose.as_deref().unwrap_or_default(),
            offsets: s.device_offsets.as_ref().map(JsonDeviceOffsets::to_offsets),
        },
    )
}

pub fn start_to_json(p: &StartParams) -> Box<JsonStart> {
    Box::new(JsonStart {
        scenario: p.scenario.map(|s| s.name().to_owned()),
        input_convention: Some(p.input_convention.name().to_owned()),
        acceleration_input: Some(p.acceleration_input.name().to_owned()),
        expected_input_rate_hz: p.expected_input_rate_hz,
        output: JsonOutput {
            convention: p.output.convention.map(|c| c.name().to_owned()),
            pose6d: p.output.pose6d,
            global_rotations: p.output.global_rotations,
            joint_positions: p.output.joint_positions,
            betas: p.output.betas,
            rig: (p.output.rig != Rig::Smpl).then(|| p.output.rig.name().to_owned()),
            vmc_target: p.vmc_target.clone(),
            smoothing: p.output.smoothing.map(|k| JsonSmoothing {
                min_cutoff: k.min_cutoff_hz,
                beta: k.beta,
            }),
        },
        fixed_betas: p.fixed_betas.map(|b| b.to_vec()).unwrap_or_default(),
        client_session_id: p.client_session_id.clone(),
        device_profile: Some(p.devices.profile.name().to_owned()),
        controller_pose: Some(p.devices.controller_pose.name().to_owned()),
        device_offsets: p
            .devices
            .custom
            .as_ref()
            .map(JsonDeviceOffsets::from_offsets),
        track_imu_headings: p.track_imu_headings,
        resume_token: p.resume_token.clone().unwrap_or_default(),
        resume_id: p.resume_id.clone().unwrap_or_default(),
        record: p.record,
    })
}

/// Decodes one JSON text message; serde's message names the offending field and position.
pub fn inbound_from_json(text: &str) -> Result<Inbound, ServiceError> {
    let message: JsonClientMessage = serde_json::from_str(text)
        .map_err(|e| ServiceError::invalid_message(format!("bad JSON message: {e}")))?;
    match message {
        JsonClientMessage::Start(s) => start_from_json(*s).map(Inbound::Start),
        JsonClientMessage::Frame(f) => Ok(Inbound::Frame(f)),
        JsonClientMessage::Calibrate(c) => Ok(Inbound::Calibrate(calibration_from_json(c))),
        JsonClientMessage::End {} => Ok(Inbound::End),
        JsonClientMessage::Checkpoint {} => Ok(Inbound::Checkpoint),
    }
}

/// Encodes a client message (the client side of the JSON transport).
pub fn client_message_to_json(message: Inbound) -> JsonClientMessage {
    match message {
        Inbound::Start(params) => JsonClientMessage::Start(start_to_json(&params)),
        Inbound::Frame(frame) => JsonClientMessage::Frame(frame),
        Inbound::Calibrate(c) => JsonClientMessage::Calibrate(calibration_to_json(&c)),
        Inbound::End => JsonClientMessage::End {},
        Inbound::Checkpoint => JsonClientMessage::Checkpoint {},
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::proto as pb;

    fn field_of(text: &str) -> Option<String> {
        inbound_from_json(text)
            .err()
            .and_then(|e| e.field().map(str::to_owned))
    }

    #[test]
    fn documented_client_messages_decode() {
        let start = r#"{"start": {"scenario": "hmd", "input_convention": "openxr",
            "expected_input_rate_hz": 90, "output": {"joint_positions": true, "betas": false},
            "client_session_id": "quest-7"}}"#;
        let Ok(Inbound::Start(params)) = inbound_from_json(start) else {
            panic!("start does not decode");
        };
        assert_eq!(params.scenario, Some(Scenario::Hmd));
        assert!(params.output.joint_positions && !params.output.betas);
        assert_eq!(params.client_session_id, "quest-7");
        let frame = r#"{"frame": {"time_s": 12.011, "seq": 1081,
            "head": {"position": [0.02, 1.62, 0.01], "orientation": [0, 0.12, 0, 0.993], "tracked": true},
            "left_hand": {"position": [-0.25, 1.05, -0.3], "orientation": [-0.2, 0, 0, 0.98], "tracked": true},
            "right_hand": {"position": [0.26, 1.02, -0.28], "orientation": [0.1, 0, 0, 0.995], "tracked": true}}}"#;
        let Ok(Inbound::Frame(frame)) = inbound_from_json(frame) else {
            panic!("frame does not decode");
        };
        assert_eq!(frame.seq, Some(1081));
        assert!(matches!(
            inbound_from_json(r#"{"end": {}}"#),
            Ok(Inbound::End)
        ));
    }

    #[test]
    fn a_rig_fixes_the_output_convention_to_its_world() {
        let start =
            |output: &str| inbound_from_json(&format!(r#"{{"start": {{"output": {output}}}}}"#));
        let Ok(Inbound::Start(vrm)) = start(r#"{"rig": "vrm"}"#) else {
            panic!("vrm start does not decode");
        };
        assert_eq!(vrm.output.rig, Rig::Vrm);
        assert_eq!(vrm.output.convention, Some(Convention::OpenXr));
        let unity = r#"{"rig": "unity-humanoid", "convention": "unity"}"#;
        let Ok(Inbound::Start(unity)) = start(unity) else {
            panic!("unity start does not decode");
        };
        assert_eq!(unity.output.convention, Some(Convention::Unity));
        let clash = r#"{"start": {"output": {"rig": "vrm", "convention": "zup"}}}"#;
        assert_eq!(field_of(clash).as_deref(), Some("start.output.convention"));
        let error = inbound_from_json(clash).unwrap_err().to_string();
        assert!(
            error.contains("rig vrm is posed in the openxr world"),
            "{error}"
        );
        let unknown = r#"{"start": {"output": {"rig": "mixamo"}}}"#;
        assert_eq!(field_of(unknown).as_deref(), Some("start.output.rig"));
        // The JSON mirror round-trips the rig (and leaves it out for SMPL).
        let back = start_to_json(&vrm);
        assert_eq!(back.output.rig.as_deref(), Some("vrm"));
        let Ok(Inbound::Start(plain)) = start("{}") else {
            panic!("plain start does not decode");
        };
        assert_eq!(start_to_json(&plain).output.rig, None);
    }

    #[test]
    fn smoothing_knobs_decode_round_trip_and_are_bounded() {
        let start = r#"{"start": {"output": {"smoothing": {"min_cutoff": 1.5, "beta": 0.25}}}}"#;
        let Ok(Inbound::Start(params)) = inbound_from_json(start) else {
            panic!("smoothing start does not decode");
        };
        let knobs = params.output.smoothing.expect("smoothing");
        assert_eq!((knobs.min_cutoff_hz, knobs.beta), (1.5, 0.25));
        let json = start_to_json(&params).output.smoothing.unwrap();
        assert_eq!((json.min_cutoff, json.beta), (1.5, 0.25));
        let proto = pb::ClientMessage {
            message: Some(pb::client_message::Message::Start(start_to_proto(&params))),
        };
        let Ok(Inbound::Start(back)) = inbound_from_proto(proto) else {
            panic!("the protobuf start does not decode");
        };
        assert_eq!(back.output.smoothing, params.output.smoothing);
        for bad in [
            r#"{"min_cutoff": 0, "beta": 0}"#,
            r#"{"min_cutoff": 1, "beta": -1}"#,
            r#"{"min_cutoff": 100, "beta": 0}"#,
        ] {
            let start = format!(r#"{{"start": {{"output": {{"smoothing": {bad}}}}}}}"#);
            assert_eq!(
                field_of(&start).as_deref(),
                Some("start.output.smoothing"),
                "{bad}"
            );
        }
        let partial = r#"{"start": {"output": {"smoothing": {"beta": 1}}}}"#;
        assert!(inbound_from_json(partial).is_err(), "both knobs are needed");
    }

    #[test]
    fn bad_start_values_name_their_field() {
        let unknown = r#"{"start": {"scenario": "hmd-9imu"}}"#;
        assert_eq!(field_of(unknown).as_deref(), Some("start.scenario"));
        let convention = r#"{"start": {"output": {"convention": "y-down"}}}"#;
        let acceleration = r#"{"start": {"acceleration_input": "gravity"}}"#;
        assert_eq!(
            field_of(acceleration).as_deref(),
            Some("start.acceleration_input")
        );
        assert_eq!(
            field_of(convention).as_deref(),
            Some("start.output.convention")
        );
        let betas = r#"{"start": {"fixed_betas": [1, 2, 3]}}"#;
        assert_eq!(field_of(betas).as_deref(), Some("start.fixed_betas"));
        let huge = format!(
            r#"{{"start": {{"fixed_betas": [{}1e20]}}}}"#,
            "0.5, ".repeat(NUM_BETAS - 1)
        );
        assert_eq!(field_of(&huge).as_deref(), Some("start.fixed_betas"));
        let error = inbound_from_json(&huge).unwrap_err().to_string();
        assert!(
            error.contains("value 15 is 100000000000000000000"),
            "{error}"
        );
    }

    #[test]
    fn malformed_json_is_an_invalid_message_saying_where() {
        let error = inbound_from_json(r#"{"frame": 3"#).unwrap_err();
        assert_eq!(error.code(), pb::ErrorCode::InvalidMessage);
        assert!(error.to_string().contains("column"), "{error}");
        let unknown = inbound_from_json(r#"{"teleport": {}}"#).unwrap_err();
        assert!(unknown.to_string().contains("teleport"), "{unknown}");
        let no_method = inbound_from_json(r#"{"calibrate": {}}"#).unwrap_err();
        assert_eq!(no_method.code(), pb::ErrorCode::InvalidMessage);
        assert!(matches!(
            inbound_from_json(r#"{"calibrate": {"standing": {}}}"#),
            Ok(Inbound::Calibrate(Calibration::Standing))
        ));
    }

    #[test]
    fn json_numbers_parse_correctly_rounded() {
        // serde_json's fast path rounds both of these to the same f64.
        let time = |t: &str| {
            let text = format!(
                r#"{{"frame": {{"time_s": {t}, "head": {{"position": [0, 1.6, 0], "orientation": [0, 0, 0, 1]}}}}}}"#
            );
            match inbound_from_json(&text) {
                Ok(Inbound::Frame(frame)) => frame.time_s,
                other => panic!("{other:?}"),
            }
        };
        for t in ["1000000000000000.1", "1000000000000000.2", "0.1", "12.011"] {
            assert_eq!(time(t), t.parse::<f64>().unwrap(), "{t}");
        }
        assert_ne!(time("1000000000000000.1"), time("1000000000000000.2"));
    }

    #[test]
    fn start_round_trips_through_json() {
        let params = StartParams {
            scenario: Some(Scenario::Hmd2Imu),
            input_convention: Convention::Unity,
            acceleration_input: AccelerationInput::WorldLinear,
            expected_input_rate_hz: 72.0,
            output: OutputSelection {
                convention: Some(Convention::ZUp),
                pose6d: true,
                ..OutputSelection::default()
            },
            fixed_betas: Some([0.5; NUM_BETAS]),
            client_session_id: "x".into(),
            devices: DeviceSetup::new(
                DeviceProfile::Custom,
                ControllerPose::Aim,
                Some(DeviceOffsets {
                    left_hand: Some((glam::DVec3::new(0.0, 0.02, 0.05), DQuat::IDENTITY)),
                    ..DeviceOffsets::default()
                }),
            )
            .unwrap(),
            track_imu_headings: true,
            resume_token: Some("dG9rZW4".into()),
            resume_id: Some("0123456789abcdef0123456789abcdef".into()),
            record: Some(false),
            vmc_target: None,
        };
        let text =
            serde_json::to_string(&JsonClientMessage::Start(start_to_json(&params))).unwrap();
        let Ok(Inbound::Start(back)) = inbound_from_json(&text) else {
            panic!("{text} does not decode");
        };
        assert_eq!(back, params);
    }
}

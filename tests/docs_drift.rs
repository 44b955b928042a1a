//! docs/ws-schema.json and docs/api.md against the code: every enum the schema lists is
//! exactly the names of the core type it stands for, its objects have exactly the fields the
//! JSON mirror writes, and the names, codes and joints api.md promises are the ones the server
//! uses. A new convention, runtime, error code or field cannot be forgotten in the docs.

use std::path::Path;

use std::collections::BTreeSet;

use hmdposer::body::JOINT_NAMES;
use hmdposer::convention::{AccelerationInput, Convention};
use hmdposer::device_profile::{ControllerPose, DeviceProfile};
use hmdposer::features::Scenario;
use hmdposer::model::native::Kernel;
use hmdposer::model::Runtime;
use hmdposer::names::Named;
use hmdposer::protocol::proto as pb;
use hmdposer::protocol::{
    close_code, error_code_name, JsonAccepted, JsonDeviceOffset, JsonDeviceOffsets, JsonNotice,
    JsonOutput, JsonPose, JsonStart, ModelInfo, NoticeKind, Timings,
};
use hmdposer::rig::Rig;
use serde_json::Value;

fn schema() -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/ws-schema.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).expect("the schema is JSON")
}

fn enum_at(schema: &Value, pointer: &str) -> Vec<String> {
    schema
        .pointer(pointer)
        .unwrap_or_else(|| panic!("the schema has no {pointer}"))
        .as_array()
        .unwrap_or_else(|| panic!("{pointer} is not a list"))
        .iter()
        .map(|v| v.as_str().expect("enum values are strings").to_owned())
        .collect()
}

fn names<T: Named>() -> Vec<String> {
    T::ALL.iter().map(|v| v.name().to_owned()).collect()
}

#[test]
fn schema_enums_are_the_code_names() {
    let schema = schema();
    let cases: [(&str, Vec<String>); 13] = [
        (
            "/$defs/SessionStart/properties/device_profile/enum",
            names::<DeviceProfile>(),
        ),
        (
            "/$defs/SessionStart/properties/controller_pose/enum",
            names::<ControllerPose>(),
        ),
        (
            "/$defs/ModelInfo/properties/device_profiles/items/enum",
            names::<DeviceProfile>(),
        ),
        (
            "/$defs/SessionStart/properties/scenario/enum",
            names::<Scenario>(),
        ),
        (
            "/$defs/SessionStart/properties/input_convention/enum",
            names::<Convention>(),
        ),
        (
            "/$defs/SessionStart/properties/acceleration_input/enum",
            names::<AccelerationInput>(),
        ),
        (
            "/$defs/OutputSelection/properties/convention/enum",
            names::<Convention>(),
        ),
        (
            "/$defs/ModelInfo/properties/scenarios/items/enum",
            names::<Scenario>(),
        ),
        (
            "/$defs/ModelInfo/properties/runtime/enum",
            names::<Runtime>(),
        ),
        ("/$defs/ModelInfo/properties/kernel/enum", names::<Kernel>()),
        (
            "/$defs/SessionAccepted/properties/scenario/oneOf/0/enum",
            names::<Scenario>(),
        ),
        ("/$defs/Notice/properties/kind/enum", names::<NoticeKind>()),
        ("/$defs/OutputSelection/properties/rig/enum", names::<Rig>()),
    ];
    for (pointer, expected) in cases {
        assert_eq!(enum_at(&schema, pointer), expected, "{pointer}");
    }
}

#[test]
fn schema_error_codes_are_every_code_but_unspecified() {
    let codes: Vec<String> = (1..)
        .map_while(|n| pb::ErrorCode::try_from(n).ok())
        .map(|code| error_code_name(code as i32))
        .collect();
    assert!(codes.contains(&"invalid_frame".to_owned()), "{codes:?}");
    let mut listed = enum_at(&schema(), "/$defs/Error/properties/code/enum");
    let mut expected = codes;
    listed.sort();
    expected.sort();
    assert_eq!(listed, expected);
}

fn api_md() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/api.md")).unwrap()
}

fn keys(value: &Value) -> BTreeSet<String> {
    value
        .as_object()
        .expect("an object")
        .keys()
        .cloned()
        .collect()
}

fn schema_fields(schema: &Value, name: &str) -> BTreeSet<String> {
    keys(&schema["$defs"][name]["properties"])
}

/// The JSON mirror with every optional part present writes exactly the schema's fields.
#[test]
fn schema_objects_have_the_fields_the_server_writes() {
    let schema = schema();
    let offset = JsonDeviceOffset {
        position: [0.0; 3],
        orientation: [0.0, 0.0, 0.0, 1.0],
    };
    let start = JsonStart {
        scenario: Some("hmd".into()),
        input_convention: Some("openxr".into()),
        acceleration_input: Some("world-linear".into()),
        output: JsonOutput {
            convention: Some("zup".into()),
            rig: Some("vrm".into()),
            vmc_target: Some("studio".into()),
            smoothing: Some(hmdposer::protocol::JsonSmoothing {
                min_cutoff: 1.0,
                beta: 0.5,
            }),
            ..JsonOutput::default()
        },
        fixed_betas: vec![0.0; 16],
        client_session_id: "x".into(),
        device_profile: Some("custom".into()),
        controller_pose: Some("grip".into()),
        device_offsets: Some(JsonDeviceOffsets {
            head: Some(offset),
            left_hand: Some(offset),
            right_hand: Some(offset),
        }),
        track_imu_headings: true,
        resume_token: "t".into(),
        resume_id: "0".repeat(32),
        record: Some(true),
        ..JsonStart::default()
    };
    let start = serde_json::to_value(&start).unwrap();
    assert_eq!(keys(&start), schema_fields(&schema, "SessionStart"));
    assert_eq!(
        keys(&start["device_offsets"]),
        schema_fields(&schema, "DeviceOffsets")
    );
    assert_eq!(
        keys(&start["device_offsets"]["head"]),
        schema_fields(&schema, "DeviceOffset")
    );
    assert_eq!(
        keys(&start["output"]),
        schema_fields(&schema, "OutputSelection")
    );
    let pose = JsonPose {
        tick_index: 0,
        tick_time_s: 0.0,
        input_seq: Some(1),
        local_quats: vec![],
        root_position: [0.0; 3],
        pose6d: Some(vec![]),
        global_quats: Some(vec![]),
        joints: Some(vec![]),
        betas: Some(vec![]),
        rig_quats: Some(vec![]),
        timings: Timings::default(),
    };
    let pose = serde_json::to_value(&pose).unwrap();
    assert_eq!(keys(&pose), schema_fields(&schema, "PoseUpdate"));
    assert_eq!(keys(&pose["timings"]), schema_fields(&schema, "Timings"));
    let notice = JsonNotice {
        kind: NoticeKind::Migrate,
        message: String::new(),
        resume_token: Some("t".into()),
        tick_index: Some(1),
        expires_unix_ms: Some(2),
        input_time_s: Some(0.5),
    };
    let notice = serde_json::to_value(&notice).unwrap();
    assert_eq!(keys(&notice), schema_fields(&schema, "Notice"));
    let model: ModelInfo = serde_json::from_value(
        serde_json::to_value(hmdposer::protocol::model_info_from_proto(Default::default()))
            .unwrap(),
    )
    .unwrap();
    let accepted = JsonAccepted {
        session_id: "1".into(),
        client_session_id: String::new(),
        scenario: None,
        model,
        resumed: true,
        tick_index: 3,
        resume_id: Some("0".repeat(32)),
        input_time_s: Some(1.5),
    };
    let accepted = serde_json::to_value(&accepted).unwrap();
    assert_eq!(keys(&accepted), schema_fields(&schema, "SessionAccepted"));
}

#[test]
fn api_md_names_what_the_server_uses() {
    let api = api_md();
    let quoted = |name: &str| format!("`{name}`");
    for n in 1.. {
        let Ok(code) = pb::ErrorCode::try_from(n) else {
            break;
        };
        let name = error_code_name(code as i32);
        assert!(
            api.contains(&quoted(&name)),
            "api.md never names error code {name}"
        );
    }
    for &kind in NoticeKind::ALL {
        assert!(
            api.contains(&quoted(kind.name())),
            "api.md never names notice {kind}"
        );
    }
    for code in [
        close_code::NORMAL,
        close_code::GOING_AWAY,
        close_code::INVALID_PAYLOAD,
        close_code::POLICY,
        close_code::MESSAGE_TOO_BIG,
        close_code::INTERNAL,
        close_code::TRY_AGAIN_LATER,
    ] {
        assert!(
            api.contains(&format!("| {code} ")),
            "api.md's close codes lack {code}"
        );
    }
    for names in [
        names::<Scenario>(),
        names::<Convention>(),
        names::<AccelerationInput>(),
        names::<DeviceProfile>(),
        names::<ControllerPose>(),
    ] {
        for name in names {
            assert!(api.contains(&quoted(&name)), "api.md never names {name}");
        }
    }
}

/// Every joint name api.md shows is one the server sends, in the server's order.
#[test]
fn api_md_joint_names_are_the_servers() {
    let api = api_md();
    let (_, rest) = api
        .split_once("\"joint_names\": [")
        .expect("api.md shows joint_names");
    let listed: Vec<&str> = rest
        .split(']')
        .next()
        .unwrap()
        .split(',')
        .map(|n| n.trim().trim_matches('"'))
        .filter(|n| !n.starts_with("..."))
        .collect();
    assert!(!listed.is_empty());
    assert_eq!(listed, JOINT_NAMES[..listed.len()].to_vec());
}

/// The data generator renders devices from tools/motion/device_profiles.json; it must hold the
/// server's offsets (regenerate: `hmdposer devices > tools/motion/device_profiles.json`).
#[test]
fn the_generators_device_table_is_the_servers() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tools/motion/device_profiles.json");
    let committed: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    assert_eq!(
        committed,
        hmdposer::device_profile::table_json(),
        "tools/motion/device_profiles.json is stale: run `hmdposer devices > \
         tools/motion/device_profiles.json`"
    );
}

//! docs/ws-schema.json against the code: every enum the schema lists is exactly the names of
//! the core type it stands for, so a new convention, runtime or error code cannot be
//! forgotten in the schema (or the schema promise a name the server refuses).

use std::path::Path;

use hmdposer::convention::{AccelerationInput, Convention};
use hmdposer::features::Scenario;
use hmdposer::model::Runtime;
use hmdposer::names::Named;
use hmdposer::protocol::proto as pb;
use hmdposer::protocol::{error_code_name, NoticeKind};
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
    let cases: [(&str, Vec<String>); 8] = [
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
        (
            "/$defs/SessionAccepted/properties/scenario/oneOf/0/enum",
            names::<Scenario>(),
        ),
        ("/$defs/Notice/properties/kind/enum", names::<NoticeKind>()),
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

//! The server's JSON messages (accepted, pose, error, notice) <-> the protocol's types.

use super::*;

/// A server text message: exactly one key, like the protobuf oneof.
// `Accepted` (with its model description) comes once per session; boxing it would cost every
// client match a deref for nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JsonServerMessage {
    Accepted(JsonAccepted),
    Pose(JsonPose),
    Error(JsonError),
    Notice(JsonNotice),
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JsonAccepted {
    pub session_id: String,
    pub client_session_id: String,
    /// Absent until inferred from the first frame.
    pub scenario: Option<Scenario>,
    pub model: ModelInfo,
    #[serde(default)]
    pub resumed: bool,
    #[serde(default)]
    pub tick_index: u64,
    /// With a snapshot store: the id that resumes this session after a lost connection.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resume_id: Option<String>,
    /// Resumed: the newest frame time the session had accepted.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub input_time_s: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JsonPose {
    pub tick_index: u64,
    pub tick_time_s: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub input_seq: Option<u64>,
    pub local_quats: Vec<[f32; 4]>,
    pub root_position: [f32; 3],
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pose6d: Option<Vec<f32>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub global_quats: Option<Vec<[f32; 4]>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joints: Option<Vec<[f32; 3]>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub betas: Option<Vec<f32>>,
    /// The selected rig's bones (`ModelInfo.rigs`), x, y, z, w each.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rig_quats: Option<Vec<[f32; 4]>>,
    pub timings: Timings,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JsonError {
    /// Snake-case `ErrorCode` without its prefix, for example "invalid_frame".
    pub code: String,
    pub message: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JsonNotice {
    pub kind: NoticeKind,
    pub message: String,
    /// `migrate` and `checkpoint`: the session's resume token, the first tick it resumes at,
    /// and the token's expiry (ms since the Unix epoch).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resume_token: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tick_index: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub expires_unix_ms: Option<u64>,
    /// `migrate` and `checkpoint`: the newest frame's `time_s` the token's session accepted.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub input_time_s: Option<f64>,
}

pub fn pose_to_json(p: &PoseMessage) -> JsonPose {
    let pose = &p.pose.pose;
    let parts = &p.parts;
    JsonPose {
        tick_index: p.pose.tick,
        tick_time_s: p.pose.time_s,
        input_seq: p.pose.covers_seq,
        local_quats: pose.local_quats.to_vec(),
        root_position: pose.root_position,
        pose6d: pose.pose6d.filter(|_| parts.pose6d).map(|v| v.to_vec()),
        global_quats: parts.global_rotations.then(|| pose.global_quats.to_vec()),
        joints: parts.joint_positions.then(|| pose.joints.to_vec()),
        betas: parts.betas.then(|| pose.betas.to_vec()),
        rig_quats: pose.rig_quats.map(|q| q.to_vec()),
        timings: p.timings,
    }
}

pub fn error_to_json(e: &ServiceError) -> JsonError {
    JsonError {
        code: error_code_name(e.code() as i32),
        message: e.to_string(),
        field: e.field().map(str::to_owned),
    }
}

/// Encodes a server message as JSON; `Close` yields None (see `outbound_to_proto`).
pub fn outbound_to_json(o: &Outbound) -> Option<JsonServerMessage> {
    Some(match o {
        Outbound::Accepted(a) => JsonServerMessage::Accepted(JsonAccepted {
            session_id: a.session_id.clone(),
            client_session_id: a.client_session_id.clone(),
            scenario: a.scenario,
            model: (*a.model).clone(),
            resumed: a.resumed,
            tick_index: a.tick_index,
            resume_id: a.resume_id.clone(),
            input_time_s: a.input_time_s,
        }),
        Outbound::Pose(p) => JsonServerMessage::Pose(pose_to_json(p)),
        Outbound::Error(e) => JsonServerMessage::Error(error_to_json(e)),
        Outbound::Notice(kind, message) => JsonServerMessage::Notice(JsonNotice {
            kind: *kind,
            message: message.clone(),
            resume_token: None,
            tick_index: None,
            expires_unix_ms: None,
            input_time_s: None,
        }),
        Outbound::Resume(point) => JsonServerMessage::Notice(JsonNotice {
            kind: point.kind,
            message: point.message.clone(),
            resume_token: Some(point.token.token.clone()),
            tick_index: Some(point.token.tick_index),
            expires_unix_ms: Some(point.token.expires_unix_ms),
            input_time_s: point.token.input_time_s,
        }),
        Outbound::Close(_) => return None,
    })
}

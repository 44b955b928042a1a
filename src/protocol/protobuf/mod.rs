//! Protobuf messages (gRPC, binary WebSocket frames) <-> the protocol's wire-neutral types, in
//! both directions: the server decodes client messages and encodes its own, the client the
//! reverse.

use super::*;
use glam::DQuat;

use super::proto as pb;
use crate::frame::{ImuSample, TrackedPose};

mod enums;
pub(super) use enums::scenario_from_proto;
use enums::{
    acceleration_from_proto, acceleration_to_proto, convention_from_proto, rig_from_proto,
    rig_to_proto,
};
pub use enums::{convention_to_proto, scenario_to_proto};

/// Decodes one protobuf client message.
pub fn inbound_from_proto(message: pb::ClientMessage) -> Result<Inbound, ServiceError> {
    match message.message {
        None => Err(ServiceError::invalid_message(
            "empty ClientMessage: set start, frame or end",
        )),
        Some(pb::client_message::Message::Start(start)) => {
            let output = start.output.unwrap_or_default();
            let vmc_target = output.vmc_target;
            let output = OutputSelection {
                convention: convention_from_proto(output.convention, "start.output.convention")?,
                pose6d: output.pose6d,
                global_rotations: output.global_rotations,
                joint_positions: output.joint_positions,
                betas: output.betas,
                rig: rig_from_proto(output.rig)?,
                vmc: false,
                smoothing: output
                    .smoothing
                    .map(|k| smoothing(k.min_cutoff, k.beta))
                    .transpose()?,
            };
            validate_start(
                StartParams {
                    scenario: scenario_from_proto(start.scenario)?,
                    input_convention: convention_from_proto(
                        start.input_convention,
                        "start.input_convention",
                    )?
                    .unwrap_or_default(),
                    acceleration_input: acceleration_from_proto(start.acceleration_input)?,
                    expected_input_rate_hz: start.expected_input_rate_hz,
                    output,
                    fixed_betas: None,
                    client_session_id: start.client_session_id,
                    devices: DeviceSetup::default(),
                    track_imu_headings: start.track_imu_headings,
                    resume_token: (!start.resume_token.is_empty()).then_some(start.resume_token),
                    resume_id: (!start.resume_id.is_empty()).then_some(start.resume_id),
                    record: start.record,
                    vmc_target: (!vmc_target.is_empty()).then_some(vmc_target),
                },
                start.fixed_betas,
                DeviceFields {
                    profile: &start.device_profile,
                    controller_pose: &start.controller_pose,
                    offsets: start.device_offsets.map(device_offsets_from_proto),
                },
            )
            .map(Inbound::Start)
        }
        Some(pb::client_message::Message::Frame(frame)) => {
            frame_from_proto(frame).map(|f| Inbound::Frame(Box::new(f)))
        }
        Some(pb::client_message::Message::End(_)) => Ok(Inbound::End),
        Some(pb::client_message::Message::Calibrate(c)) => {
            calibration_from_proto(c).map(Inbound::Calibrate)
        }
        Some(pb::client_message::Message::Checkpoint(_)) => Ok(Inbound::Checkpoint),
    }
}

fn calibration_from_proto(c: pb::Calibrate) -> Result<Calibration, ServiceError> {
    use pb::calibrate::Method;
    let offset = |q: Option<pb::Quat>| {
        q.map(|q| DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64))
    };
    match c.method {
        Some(Method::Standing(_)) => Ok(Calibration::Standing),
        Some(Method::TPose(_)) => Ok(Calibration::TPose),
        Some(Method::Offsets(o)) => Ok(Calibration::Offsets([
            offset(o.left_leg_imu),
            offset(o.right_leg_imu),
            offset(o.pelvis_imu),
        ])),
        None => Err(ServiceError::InvalidMessage {
            message: "calibrate needs a method: standing, t_pose or offsets".into(),
            field: Some("calibrate".into()),
        }),
    }
}

fn device_offsets_from_proto(o: pb::DeviceOffsets) -> DeviceOffsets {
    let entry = |e: Option<pb::DeviceOffset>| {
        e.map(|e| {
            let p = e.position.unwrap_or_default();
            let q = e.orientation.unwrap_or_default();
            (
                glam::DVec3::new(p.x as f64, p.y as f64, p.z as f64),
                DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64),
            )
        })
    };
    DeviceOffsets {
        head: entry(o.head),
        left_hand: entry(o.left_hand),
        right_hand: entry(o.right_hand),
    }
}

fn device_offsets_to_proto(o: &DeviceOffsets) -> pb::DeviceOffsets {
    let entry = |e: &Option<(glam::DVec3, DQuat)>| {
        e.map(|(t, q)| pb::DeviceOffset {
            position: Some(pb::Vec3 {
                x: t.x as f32,
                y: t.y as f32,
                z: t.z as f32,
            }),
            orientation: Some(pb::Quat {
                x: q.x as f32,
                y: q.y as f32,
                z: q.z as f32,
                w: q.w as f32,
            }),
        })
    };
    pb::DeviceOffsets {
        head: entry(&o.head),
        left_hand: entry(&o.left_hand),
        right_hand: entry(&o.right_hand),
    }
}

/// The client side of `Calibrate`.
pub fn calibration_to_proto(c: &Calibration) -> pb::Calibrate {
    use pb::calibrate::Method;
    let quat = |q: &Option<DQuat>| {
        q.map(|q| pb::Quat {
            x: q.x as f32,
            y: q.y as f32,
            z: q.z as f32,
            w: q.w as f32,
        })
    };
    pb::Calibrate {
        method: Some(match c {
            Calibration::Standing => Method::Standing(pb::StandingPose {}),
            Calibration::TPose => Method::TPose(pb::TPose {}),
            Calibration::Offsets([l, r, p]) => Method::Offsets(pb::MountOffsets {
                left_leg_imu: quat(l),
                right_leg_imu: quat(r),
                pelvis_imu: quat(p),
            }),
        }),
    }
}

fn missing(field: String) -> ServiceError {
    ServiceError::InvalidFrame {
        message: format!("{field} is missing"),
        field: Some(field),
    }
}

fn vec3(v: Option<pb::Vec3>, device: &str, part: &str) -> Result<[f32; 3], ServiceError> {
    v.map(|v| [v.x, v.y, v.z])
        .ok_or_else(|| missing(format!("{device}.{part}")))
}

fn quat(q: Option<pb::Quat>, device: &str) -> Result<[f32; 4], ServiceError> {
    q.map(|q| [q.x, q.y, q.z, q.w])
        .ok_or_else(|| missing(format!("{device}.orientation")))
}

/// An absent device stays absent (the core decides whether it may be); a present one must be
/// complete.
fn device_from_proto(
    d: Option<pb::DevicePose>,
    device: &str,
) -> Result<Option<TrackedPose>, ServiceError> {
    d.map(|d| {
        Ok(TrackedPose {
            position: vec3(d.position, device, "position")?,
            orientation: quat(d.orientation, device)?,
            tracked: d.tracked.unwrap_or(true),
        })
    })
    .transpose()
}

fn imu_from_proto(i: Option<pb::Imu>, device: &str) -> Result<Option<ImuSample>, ServiceError> {
    i.map(|i| {
        Ok(ImuSample {
            orientation: quat(i.orientation, device)?,
            acceleration: vec3(i.acceleration, device, "acceleration")?,
        })
    })
    .transpose()
}

pub fn frame_from_proto(f: pb::Frame) -> Result<Frame, ServiceError> {
    Ok(Frame {
        time_s: f.time_s,
        seq: f.seq,
        head: device_from_proto(f.head, "head")?,
        left_hand: device_from_proto(f.left_hand, "left_hand")?,
        right_hand: device_from_proto(f.right_hand, "right_hand")?,
        left_leg_imu: imu_from_proto(f.left_leg_imu, "left_leg_imu")?,
        right_leg_imu: imu_from_proto(f.right_leg_imu, "right_leg_imu")?,
        pelvis_imu: imu_from_proto(f.pelvis_imu, "pelvis_imu")?,
    })
}

fn vec3_to_proto([x, y, z]: [f32; 3]) -> pb::Vec3 {
    pb::Vec3 { x, y, z }
}

fn quat_to_proto([x, y, z, w]: [f32; 4]) -> pb::Quat {
    pb::Quat { x, y, z, w }
}

fn device_to_proto(d: &TrackedPose) -> pb::DevicePose {
    pb::DevicePose {
        position: Some(vec3_to_proto(d.position)),
        orientation: Some(quat_to_proto(d.orientation)),
        tracked: (!d.tracked).then_some(false),
    }
}

fn imu_to_proto(i: &ImuSample) -> pb::Imu {
    pb::Imu {
        orientation: Some(quat_to_proto(i.orientation)),
        acceleration: Some(vec3_to_proto(i.acceleration)),
    }
}

/// Encodes a core frame (the client side of the protobuf transports).
pub fn frame_to_proto(f: &Frame) -> pb::Frame {
    pb::Frame {
        time_s: f.time_s,
        seq: f.seq,
        head: f.head.as_ref().map(device_to_proto),
        left_hand: f.left_hand.as_ref().map(device_to_proto),
        right_hand: f.right_hand.as_ref().map(device_to_proto),
        left_leg_imu: f.left_leg_imu.as_ref().map(imu_to_proto),
        right_leg_imu: f.right_leg_imu.as_ref().map(imu_to_proto),
        pelvis_imu: f.pelvis_imu.as_ref().map(imu_to_proto),
    }
}

/// Encodes start parameters (the client side of the protobuf transports).
pub fn start_to_proto(p: &StartParams) -> pb::SessionStart {
    pb::SessionStart {
        scenario: scenario_to_proto(p.scenario) as i32,
        input_convention: convention_to_proto(Some(p.input_convention)) as i32,
        expected_input_rate_hz: p.expected_input_rate_hz,
        output: Some(pb::OutputSelection {
            convention: convention_to_proto(p.output.convention) as i32,
            pose6d: p.output.pose6d,
            global_rotations: p.output.global_rotations,
            joint_positions: p.output.joint_positions,
            betas: p.output.betas,
            rig: rig_to_proto(p.output.rig) as i32,
            vmc_target: p.vmc_target.clone().unwrap_or_default(),
            smoothing: p.output.smoothing.map(|k| pb::Smoothing {
                min_cutoff: k.min_cutoff_hz,
                beta: k.beta,
            }),
        }),
        fixed_betas: p.fixed_betas.map(|b| b.to_vec()).unwrap_or_default(),
        client_session_id: p.client_session_id.clone(),
        acceleration_input: acceleration_to_proto(p.acceleration_input) as i32,
        device_profile: p.devices.profile.name().to_owned(),
        controller_pose: p.devices.controller_pose.name().to_owned(),
        device_offsets: p.devices.custom.as_ref().map(device_offsets_to_proto),
        track_imu_headings: p.track_imu_headings,
        resume_token: p.resume_token.clone().unwrap_or_default(),
        resume_id: p.resume_id.clone().unwrap_or_default(),
        record: p.record,
    }
}

pub fn model_info_to_proto(m: &ModelInfo) -> pb::ModelInfo {
    pb::ModelInfo {
        architecture: m.architecture.clone(),
        feature_layout: m.feature_layout.clone(),
        frame_rate_hz: m.frame_rate_hz,
        hidden_size: m.hidden_size,
        scenarios: m
            .scenarios
            .iter()
            .map(|s| scenario_to_proto(Some(*s)) as i32)
            .collect(),
        provenance: m.provenance.clone(),
        onnx_sha256: m.onnx_sha256.clone(),
        weights_sha256: m.weights_sha256.clone(),
        body: Some(pb::BodyInfo {
            file: m.body.file.clone(),
            provenance: m.body.provenance.clone(),
            joint_count: m.body.joint_count,
            joint_names: m.body.joint_names.clone(),
            parents: m.body.parents.clone(),
        }),
        runtime: m.runtime.clone(),
        device_profiles: m.device_profiles.clone(),
        auth: m.auth.clone(),
        kernel: m.kernel.clone(),
        rigs: m
            .rigs
            .iter()
            .map(|r| pb::RigInfo {
                name: r.name.clone(),
                convention: r.convention.clone(),
                bones: r.bones.clone(),
            })
            .collect(),
    }
}

pub fn error_to_proto(e: &ServiceError) -> pb::Error {
    pb::Error {
        code: e.code() as i32,
        message: e.to_string(),
        field: e.field().unwrap_or_default().to_owned(),
    }
}

fn flat<const N: usize>(rows: &[[f32; N]]) -> Vec<f32> {
    rows.iter().flatten().copied().collect()
}

pub fn pose_to_proto(p: &PoseMessage) -> pb::PoseUpdate {
    let pose = &p.pose.pose;
    let parts = &p.parts;
    let pose6d = pose.pose6d.filter(|_| parts.pose6d);
    pb::PoseUpdate {
        tick_index: p.pose.tick,
        tick_time_s: p.pose.time_s,
        input_seq: p.pose.covers_seq,
        local_quats: flat(&pose.local_quats),
        root_position: pose.root_position.to_vec(),
        pose6d: pose6d.map(|v| v.to_vec()).unwrap_or_default(),
        global_quats: if parts.global_rotations {
            flat(&pose.global_quats)
        } else {
            Vec::new()
        },
        joints: if parts.joint_positions {
            flat(&pose.joints)
        } else {
            Vec::new()
        },
        betas: if parts.betas {
            pose.betas.to_vec()
        } else {
            Vec::new()
        },
        rig_quats: pose.rig_quats.as_ref().map(|q| flat(q)).unwrap_or_default(),
        timings: Some(pb::Timings {
            queue_us: p.timings.queue_us,
            batch_wait_us: p.timings.batch_wait_us,
            inference_us: p.timings.inference_us,
            total_us: p.timings.total_us,
        }),
    }
}

/// Encodes a server message; `Close` has no message of its own (each transport ends its stream
/// its own way) and yields None.
pub fn outbound_to_proto(o: &Outbound) -> Option<pb::ServerMessage> {
    use pb::server_message::Message;
    let message = match o {
        Outbound::Accepted(a) => Message::Accepted(pb::SessionAccepted {
            session_id: a.session_id.clone(),
            client_session_id: a.client_session_id.clone(),
            scenario: scenario_to_proto(a.scenario) as i32,
            model: Some(model_info_to_proto(&a.model)),
            resumed: a.resumed,
            tick_index: a.tick_index,
            resume_id: a.resume_id.clone().unwrap_or_default(),
            input_time_s: a.input_time_s,
        }),
        Outbound::Pose(p) => Message::Pose(pose_to_proto(p)),
        Outbound::Error(e) => Message::Error(error_to_proto(e)),
        Outbound::Notice(kind, message) => Message::Notice(pb::Notice {
            kind: pb::NoticeKind::from(*kind) as i32,
            message: message.clone(),
            ..pb::Notice::default()
        }),
        Outbound::Resume(point) => Message::Notice(pb::Notice {
            kind: pb::NoticeKind::from(point.kind) as i32,
            message: point.message.clone(),
            resume_token: point.token.token.clone(),
            tick_index: point.token.tick_index,
            expires_unix_ms: point.token.expires_unix_ms,
            input_time_s: point.token.input_time_s,
        }),
        Outbound::Close(_) => return None,
    };
    Some(pb::ServerMessage {
        message: Some(message),
    })
}

impl From<NoticeKind> for pb::NoticeKind {
    fn from(kind: NoticeKind) -> Self {
        match kind {
            NoticeKind::Draining => pb::NoticeKind::Draining,
            NoticeKind::IdleTimeout => pb::NoticeKind::IdleTimeout,
            NoticeKind::Calibrated => pb::NoticeKind::Calibrated,
            NoticeKind::Scenario => pb::NoticeKind::Scenario,
            NoticeKind::Migrate => pb::NoticeKind::Migrate,
            NoticeKind::Checkpoint => pb::NoticeKind::Checkpoint,
        }
    }
}

impl TryFrom<pb::NoticeKind> for NoticeKind {
    /// `Unspecified` is no notice.
    type Error = ();
    fn try_from(kind: pb::NoticeKind) -> Result<Self, ()> {
        match kind {
            pb::NoticeKind::Unspecified => Err(()),
            pb::NoticeKind::Draining => Ok(NoticeKind::Draining),
            pb::NoticeKind::IdleTimeout => Ok(NoticeKind::IdleTimeout),
            pb::NoticeKind::Calibrated => Ok(NoticeKind::Calibrated),
            pb::NoticeKind::Scenario => Ok(NoticeKind::Scenario),
            pb::NoticeKind::Migrate => Ok(NoticeKind::Migrate),
            pb::NoticeKind::Checkpoint => Ok(NoticeKind::Checkpoint),
        }
    }
}

/// Encodes a client message (the client side of the protobuf transports).
pub fn client_message_to_proto(message: Inbound) -> pb::ClientMessage {
    use pb::client_message::Message as M;
    pb::ClientMessage {
        message: Some(match message {
            Inbound::Start(params) => M::Start(start_to_proto(&params)),
            Inbound::Frame(frame) => M::Frame(frame_to_proto(&frame)),
            Inbound::Calibrate(c) => M::Calibrate(calibration_to_proto(&c)),
            Inbound::End => M::End(pb::End {}),
            Inbound::Checkpoint => M::Checkpoint(pb::Checkpoint {}),
        }),
    }
}

/// Decodes a protobuf server message into the JSON mirror (the client prints every transport
/// the same); None for a message without content.
pub fn server_message_to_json(message: pb::ServerMessage) -> Option<JsonServerMessage> {
    use pb::server_message::Message as M;
    Some(match message.message? {
        M::Accepted(a) => JsonServerMessage::Accepted(JsonAccepted {
            session_id: a.session_id,
            client_session_id: a.client_session_id,
            scenario: scenario_from_proto(a.scenario).ok().flatten(),
            model: model_info_from_proto(a.model.unwrap_or_default()),
            resumed: a.resumed,
            tick_index: a.tick_index,
            resume_id: (!a.resume_id.is_empty()).then_some(a.resume_id),
            input_time_s: a.input_time_s,
        }),
        M::Pose(p) => JsonServerMessage::Pose(pose_json_from_proto(p)),
        M::Error(e) => JsonServerMessage::Error(JsonError {
            code: error_code_name(e.code),
            message: e.message,
            field: (!e.field.is_empty()).then_some(e.field),
        }),
        // A notice kind this build does not know reads as the one that matters most.
        M::Notice(n) => JsonServerMessage::Notice(JsonNotice {
            kind: pb::NoticeKind::try_from(n.kind)
                .ok()
                .and_then(|k| NoticeKind::try_from(k).ok())
                .unwrap_or(NoticeKind::Draining),
            message: n.message,
            resume_token: (!n.resume_token.is_empty()).then_some(n.resume_token),
            tick_index: (n.kind == pb::NoticeKind::Migrate as i32
                || n.kind == pb::NoticeKind::Checkpoint as i32)
                .then_some(n.tick_index),
            expires_unix_ms: (n.expires_unix_ms > 0).then_some(n.expires_unix_ms),
            input_time_s: n.input_time_s,
        }),
    })
}

/// Decodes a protobuf pose into the JSON mirror (the client prints every transport the same).
pub fn pose_json_from_proto(p: pb::PoseUpdate) -> JsonPose {
    fn rows<const N: usize>(v: &[f32]) -> Vec<[f32; N]> {
        v.chunks_exact(N)
            .map(|c| std::array::from_fn(|i| c[i]))
            .collect()
    }
    let root = &p.root_position;
    JsonPose {
        tick_index: p.tick_index,
        tick_time_s: p.tick_time_s,
        input_seq: p.input_seq,
        local_quats: rows(&p.local_quats),
        root_position: std::array::from_fn(|i| root.get(i).copied().unwrap_or(0.0)),
        pose6d: non_empty(&p.pose6d),
        global_quats: non_empty(&rows(&p.global_quats)),
        joints: non_empty(&rows(&p.joints)),
        betas: non_empty(&p.betas),
        rig_quats: non_empty(&rows(&p.rig_quats)),
        timings: p
            .timings
            .map(|t| Timings {
                queue_us: t.queue_us,
                batch_wait_us: t.batch_wait_us,
                inference_us: t.inference_us,
                total_us: t.total_us,
            })
            .unwrap_or_default(),
    }
}

fn non_empty<T: Clone>(v: &[T]) -> Option<Vec<T>> {
    (!v.is_empty()).then(|| v.to_vec())
}

pub fn model_info_from_proto(m: pb::ModelInfo) -> ModelInfo {
    let body = m.body.unwrap_or_default();
    ModelInfo {
        architecture: m.architecture,
        feature_layout: m.feature_layout,
        frame_rate_hz: m.frame_rate_hz,
        hidden_size: m.hidden_size,
        scenarios: m
            .scenarios
            .into_iter()
            .filter_map(|s| scenario_from_proto(s).ok().flatten())
            .collect(),
        provenance: m.provenance,
        onnx_sha256: m.onnx_sha256,
        weights_sha256: m.weights_sha256,
        body: BodyInfo {
            file: body.file,
            provenance: body.provenance,
            joint_count: body.joint_count,
            joint_names: body.joint_names,
            parents: body.parents,
        },
        runtime: m.runtime,
        device_profiles: m.device_profiles,
        auth: m.auth,
        kernel: m.kernel,
        rigs: m
            .rigs
            .into_iter()
            .map(|r| RigInfo {
                name: r.name,
                convention: r.convention,
                bones: r.bones,
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::client::demo::demo_frames;

    #[test]
    fn frames_round_trip_through_protobuf() {
        let mut frame = demo_frames(0.1, 90.0).remove(3);
        frame.pelvis_imu = Some(ImuSample {
            orientation: [0.0, 0.0, 0.0, 1.0],
            acceleration: [0.1, -9.0, 0.3],
        });
        let back = frame_from_proto(frame_to_proto(&frame)).unwrap();
        assert_eq!(
            serde_json::to_value(&back).unwrap(),
            serde_json::to_value(&frame).unwrap()
        );
    }

    #[test]
    fn missing_parts_name_their_field() {
        let mut frame = frame_to_proto(&demo_frames(0.1, 90.0)[0]);
        frame.left_hand.as_mut().unwrap().orientation = None;
        frame.right_hand = None;
        let error = frame_from_proto(frame).unwrap_err();
        assert_eq!(error.field(), Some("left_hand.orientation"));
        assert_eq!(error.code(), pb::ErrorCode::InvalidFrame);
        let empty = inbound_from_proto(pb::ClientMessage { message: None }).unwrap_err();
        assert_eq!(empty.code(), pb::ErrorCode::InvalidMessage);
    }

    #[test]
    fn unknown_enum_values_are_refused() {
        let start = pb::SessionStart {
            scenario: 17,
            ..Default::default()
        };
        let message = pb::ClientMessage {
            message: Some(pb::client_message::Message::Start(start)),
        };
        let error = inbound_from_proto(message).unwrap_err();
        assert_eq!(error.field(), Some("start.scenario"));
    }
}

//! Device profiles end to end: the OpenXR grip geometry on a hand-built T-pose frame; the
//! device-level evaluation (held-out clips rendered as headset and controller poses) recovers
//! the joint-level errors with the profile and is worse without it; and a profile travels
//! through both wire formats, with its start errors and `/v1/model`'s list.

use futures_util::{SinkExt, StreamExt};
use glam::{DMat3, DQuat, DVec3};
use hmdposer::client::transport::http_get;
use hmdposer::convention::Convention;
use hmdposer::device_profile::{ControllerPose, DeviceProfile, DeviceSetup};
use hmdposer::eval::{self, DeviceCase};
use hmdposer::features::Scenario;
use hmdposer::frame::{validate, Frame, InputSettings, TrackedPose};
use hmdposer::model::{default_body, default_model};
use hmdposer::mounts::MountOffsets;
use hmdposer::protocol::{Encoding, JsonServerMessage};
use tokio_tungstenite::tungstenite::Message;

use crate::server_support::*;

fn quat(q: DQuat) -> [f32; 4] {
    [q.x as f32, q.y as f32, q.z as f32, q.w as f32]
}

fn grip() -> DeviceSetup {
    DeviceSetup::new(DeviceProfile::OpenXrGrip, ControllerPose::Grip, None).unwrap()
}

/// The grip pose of a left (`side` 1) or right (-1) hand held out to the side in a T-pose,
/// palm down, for an OpenXR user facing -z, as the specification defines the grip: +x out of
/// the left palm (into the right one), -z through the fist from the little finger to the
/// thumb (forward, leaning 20 degrees towards the fingers), at the palm: 4.5 cm out from the
/// wrist and 2.5 cm below it.
fn t_pose_grip(wrist: DVec3, side: f64) -> TrackedPose {
    let tilt = 20f64.to_radians();
    let out = DVec3::new(-side, 0.0, 0.0); // towards the fingers
    let x = DVec3::new(0.0, -side, 0.0);
    let minus_z = DVec3::new(0.0, 0.0, -1.0) * tilt.cos() + out * tilt.sin();
    let z = -minus_z;
    let y = z.cross(x);
    TrackedPose {
        position: (wrist + out * 0.045 + DVec3::new(0.0, -0.025, 0.0))
            .as_vec3()
            .to_array(),
        orientation: quat(DQuat::from_mat3(&DMat3::from_cols(x, y, z))),
        tracked: true,
    }
}

/// A T-pose calibration with the grip profile measures what the frame holds: the stature
/// from the eye height, the wrist span from the grips, betas whose skeleton has them; and the
/// offsets scale with the stature from the next frame on.
#[test]
fn a_t_pose_calibration_measures_the_user_and_scales_the_offsets() {
    use hmdposer::calibration::{Calibration, EYE_HEIGHT_RATIO};
    use hmdposer::session::{Session, SessionConfig};
    let (eyes, span) = (1.73, 1.56);
    let frame = |time_s: f64| Frame {
        time_s,
        seq: None,
        head: Some(TrackedPose {
            position: [0.0, eyes as f32, 0.0],
            orientation: [0.0, 0.0, 0.0, 1.0],
            tracked: true,
        }),
        left_hand: Some(t_pose_grip(DVec3::new(-span / 2.0, 1.42, 0.0), 1.0)),
        right_hand: Some(t_pose_grip(DVec3::new(span / 2.0, 1.42, 0.0), -1.0)),
        left_leg_imu: None,
        right_leg_imu: None,
        pelvis_imu: None,
    };
    let body = default_body().unwrap();
    let config = SessionConfig {
        devices: grip(),
        ..SessionConfig::default()
    };
    let mut session = Session::new(config, 8);
    session.push(&frame(0.0)).unwrap();
    let before = session.config().input.mounts;
    let calibrated = session.calibrate(&Calibration::TPose, &body).unwrap();
    let size = calibrated.size.unwrap();
    let stature = eyes / EYE_HEIGHT_RATIO;
    assert!((size.stature_m - stature).abs() < 1e-6, "{size:?}");
    // The wrists are read with the offsets scaled to the user: millimetres from where they
    // were rendered with the reference ones.
    assert!((size.wrist_span_m.unwrap() - span).abs() < 0.01, "{size:?}");
    let scale = stature / hmdposer::device_profile::REFERENCE_STATURE_M;
    let head = hmdposer::device_profile::HEAD_JOINT_IN_VIEW.y;
    assert!((size.head_joint_height_m - (eyes + head * scale)).abs() < 1e-6);
    let rest = body.rest_joints(&calibrated.betas.unwrap());
    let fitted_span = rest[20].x - rest[21].x;
    assert!((fitted_span - span).abs() < 0.02, "{fitted_span}");
    for device in [
        hmdposer::frame::Device::Head,
        hmdposer::frame::Device::LeftHand,
    ] {
        let (a, b) = (before.tracked(device), calibrated.mounts.tracked(device));
        // Within the f32 rounding of the eye height sent.
        assert!(
            (b.translation - a.translation * scale).length() < 1e-6,
            "{device}"
        );
    }
    assert_eq!(session.config().fixed_betas, calibrated.betas);
    // A crouching user (eyes at 0.9 m) or a LOCAL space is not a standing pose to measure.
    let mut low = frame(0.1);
    low.head.as_mut().unwrap().position[1] = 0.05;
    session.push(&low).unwrap();
    let refused = session
        .calibrate(&Calibration::Standing, &body)
        .unwrap_err();
    assert!(refused.to_string().contains("floor-relative"), "{refused}");
}

/// An OpenXR user facing -z holds the left arm out to the side (-x), palm down; the grip pose
/// follows the specification's words: +x out of the palm (down), -z through the fist from the
/// little finger to the thumb (forward, leaning 20 degrees towards the fingers), at the palm,
/// 4.5 cm out from the wrist and 2.5 cm below it. Read with the grip profile, the left hand
/// is the wrist joint in its T-pose rotation.
#[test]
fn an_openxr_grip_pose_is_read_as_the_wrist_it_is_held_by() {
    let wrist = DVec3::new(-0.75, 1.45, 0.0);
    let tilt = 20f64.to_radians();
    let x = DVec3::new(0.0, -1.0, 0.0);
    let minus_z = DVec3::new(0.0, 0.0, -1.0) * tilt.cos() + DVec3::new(-1.0, 0.0, 0.0) * tilt.sin();
    let z = -minus_z;
    let y = z.cross(x);
    let grip_rotation = DQuat::from_mat3(&DMat3::from_cols(x, y, z));
    let grip_position = wrist + DVec3::new(-0.045, -0.025, 0.0);
    let pose = |position: DVec3, orientation: DQuat| TrackedPose {
        position: position.as_vec3().to_array(),
        orientation: quat(orientation),
        tracked: true,
    };
    let frame = Frame {
        time_s: 0.0,
        seq: None,
        head: Some(pose(DVec3::new(0.0, 1.6, 0.0), DQuat::IDENTITY)),
        left_hand: Some(pose(grip_position, grip_rotation)),
        right_hand: None,
        left_leg_imu: None,
        right_leg_imu: None,
        pelvis_imu: None,
    };
    let settings = InputSettings {
        mounts: grip().apply(&MountOffsets::default(), Convention::OpenXr, 1.0),
        ..InputSettings::default()
    };
    let hand = validate(&frame, &settings, None)
        .unwrap()
        .left_hand()
        .unwrap();
    let expected = Convention::OpenXr.vector_to_model(wrist);
    assert!(
        (hand.position - expected).length() < 1e-6,
        "{} vs {expected}",
        hand.position
    );
    // In the T-pose every joint frame is the body's: an upright user facing OpenXR -z.
    let body = Convention::OpenXr.joint_rotation_to_model(DQuat::IDENTITY);
    let degrees = hand.rotation.angle_between(body).to_degrees();
    assert!(degrees < 1e-4, "{degrees} deg from the T-pose wrist");
    // The head joint sits below and behind the eyes.
    let head = validate(&frame, &settings, None).unwrap().head();
    let eyes = Convention::OpenXr.vector_to_model(DVec3::new(0.0, 1.6, 0.0));
    let below_behind = head.position - eyes;
    assert!(
        below_behind.z < -0.05 && below_behind.y < -0.05,
        "{below_behind}"
    );
}

/// On the committed held-out clips: device poses read with their profile give exactly the
/// joint-level errors (the profile inverts the rendering), and read as joints they are worse,
/// most of all in the world (a client's avatar) and at the hands.
#[test]
fn device_level_errors_return_to_joint_level_with_the_profile() {
    let model = default_model().unwrap();
    let body = default_body().unwrap();
    let clips = eval::read_clips(fixtures().join("eval/heldout.npz")).unwrap();
    let mut worker = model.worker();
    let reports: Vec<_> = DeviceCase::standard()
        .iter()
        .map(|case| {
            eval::evaluate_devices(&mut worker, &body, &clips, case, Scenario::Hmd).unwrap()
        })
        .collect();
    print!("{}", eval::device_table(&reports));
    let baseline = &reports[0];
    // The frame path reproduces the feature-level evaluation of the same clips.
    let features = eval::evaluate(&mut worker, &body, &clips, Scenario::Hmd).unwrap();
    assert!((features.metrics.mpjpe_cm - baseline.metrics.mpjpe_cm).abs() < 1e-3);
    for (case, report) in DeviceCase::standard().iter().zip(&reports) {
        if case.sent == case.read_as {
            for ((name, a), (_, b)) in report
                .metrics
                .named()
                .into_iter()
                .zip(baseline.metrics.named())
            {
                assert!((a - b).abs() < 1e-3, "{}: {name} {a} vs {b}", report.case);
            }
            assert!((report.world_hand_pe_cm - baseline.world_hand_pe_cm).abs() < 1e-3);
        } else {
            assert!(
                report.world_mpjpe_cm > baseline.world_mpjpe_cm + 3.0
                    && report.world_hand_pe_cm > baseline.world_hand_pe_cm + 5.0,
                "{}: world {} / hands {} against {} / {}",
                report.case,
                report.world_mpjpe_cm,
                report.world_hand_pe_cm,
                baseline.world_mpjpe_cm,
                baseline.world_hand_pe_cm
            );
        }
    }
}

/// A session started with a device profile streams, over JSON and protobuf, what replay with
/// that profile gives, which differs from reading the same frames as joints.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_device_profile_travels_through_both_wire_formats() {
    let server = TestServer::start(limits()).await;
    let frames = frames_90hz(45);
    let mut params = start_params();
    params.devices =
        DeviceSetup::new(DeviceProfile::ValveIndex, ControllerPose::Aim, None).unwrap();
    let expected = replay(&frames, &params);
    assert_ne!(
        expected,
        replay(&frames, &start_params()),
        "the profile changes the poses"
    );
    for encoding in [Encoding::Json, Encoding::Protobuf] {
        let (poses, _, _) =
            stream_session(&server.ws_url(), encoding, params.clone(), &frames).await;
        assert_matches_replay(&poses, &expected);
    }
    let (poses, _, _) =
        stream_session(&server.grpc_url(), Encoding::Protobuf, params, &frames).await;
    assert_matches_replay(&poses, &expected);

    let (status, body) = http_get(server.http, "/v1/model").await.unwrap();
    assert_eq!(status, 200);
    let info: serde_json::Value = serde_json::from_str(&body).unwrap();
    let listed: Vec<&str> = info["device_profiles"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    let names: Vec<&str> = DeviceProfile::ALL.iter().map(|p| p.name()).collect();
    assert_eq!(listed, names);
    // What runs is said too: the native runtime's kernel for this CPU.
    let kernel = hmdposer::model::native::Kernel::detect();
    assert_eq!(info["runtime"], "native");
    assert_eq!(info["kernel"], kernel.name(), "{body}");
    server.stop().await;
}

/// Start messages a profile cannot serve are refused naming the field: an unknown profile, an
/// aim pose without a published offset, offsets for a built-in profile, custom without them.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn impossible_device_setups_are_refused_at_start() {
    let server = TestServer::start(limits()).await;
    let cases = [
        (
            r#"{"device_profile":"quest-9"}"#,
            "start.device_profile",
            "one of",
        ),
        (
            r#"{"device_profile":"pico-4","controller_pose":"aim"}"#,
            "start.controller_pose",
            "no aim offset",
        ),
        (
            r#"{"device_profile":"openxr-grip","device_offsets":{"head":{"position":[0,0,0.1],"orientation":[0,0,0,1]}}}"#,
            "start.device_offsets",
            "only \"custom\"",
        ),
        (
            r#"{"device_profile":"custom"}"#,
            "start.device_offsets",
            "needs device_offsets",
        ),
        (
            r#"{"device_profile":"custom","device_offsets":{"left_hand":{"position":[0,0,3],"orientation":[0,0,0,1]}}}"#,
            "start.device_offsets",
            "within 0.5 m",
        ),
    ];
    for (start, field, words) in cases {
        let (mut socket, _) = tokio_tungstenite::connect_async(server.ws_url())
            .await
            .unwrap();
        let message = format!(r#"{{"start":{start}}}"#);
        socket.send(Message::Text(message.into())).await.unwrap();
        let reply = loop {
            match socket.next().await.expect("an answer").unwrap() {
                Message::Text(t) => break serde_json::from_str::<JsonServerMessage>(&t).unwrap(),
                Message::Close(_) => panic!("{start}: closed without an error"),
                _ => {}
            }
        };
        let JsonServerMessage::Error(error) = reply else {
            panic!("{start}: {reply:?}");
        };
        assert_eq!(error.code, "invalid_start", "{start}");
        assert_eq!(error.field.as_deref(), Some(field), "{start}");
        assert!(error.message.contains(words), "{start}: {}", error.message);
    }
    server.stop().await;
}

/// `track_imu_headings` turns a session's IMU headings towards the headset's as frames come;
/// without it they stay where the last calibration put them.
#[test]
fn heading_tracking_is_a_session_option() {
    use hmdposer::frame::{Device, ImuSample};
    use hmdposer::session::{Session, SessionConfig};
    let upright = Convention::OpenXr.joint_rotation_to_model(DQuat::IDENTITY);
    // The pelvis IMU reports in a world turned 20 deg from the headset's.
    let sensor =
        Convention::OpenXr.joint_rotation_from_model(DQuat::from_rotation_z(0.35) * upright);
    let frame = |i: usize| Frame {
        time_s: i as f64 / 60.0,
        seq: None,
        head: Some(TrackedPose {
            position: [0.0, 1.6, 0.0],
            orientation: [0.0, 0.0, 0.0, 1.0],
            tracked: true,
        }),
        left_hand: None,
        right_hand: None,
        left_leg_imu: None,
        right_leg_imu: None,
        pelvis_imu: Some(ImuSample {
            orientation: quat(sensor),
            acceleration: [0.0, 9.81, 0.0],
        }),
    };
    let headings = |track: bool| {
        let config = SessionConfig {
            track_imu_headings: track,
            ..SessionConfig::default()
        };
        let mut session = Session::new(config, 8);
        for i in 0..600 {
            session.push(&frame(i)).unwrap();
        }
        session.config().input.mounts.heading(Device::PelvisImu)
    };
    assert_eq!(headings(false), DQuat::IDENTITY);
    // Ten seconds against a 20 s time constant: 1 - e^-0.5 = 39 % of the 20 deg taken out.
    let turned = headings(true).angle_between(DQuat::IDENTITY).to_degrees();
    assert!((turned - 20.0 * 0.39).abs() < 0.5, "{turned}");
}

//! Avatar rigs (`start.output.rig`): the bone rotations against tools/reference/rig_ref.py
//! (angle <= 1e-9 rad), the proof that they pose a T-pose humanoid with SMPL's proportions
//! into SMPL's bone directions (<= 0.01 degree per bone; the note and docs/avatar-outputs.md
//! give the measured maximum), the handedness round trip, and both transports.

use std::path::{Path, PathBuf};

use glam::{DMat3, DQuat, DVec3};
use hmdposer::body::{BodyModel, NUM_BETAS, NUM_JOINTS, SMPL_PARENTS};
use hmdposer::convention::Convention;
use hmdposer::kinematics::{Skeleton, POSE6D_LEN};
use hmdposer::npy::Npz;
use hmdposer::pose::{Pose, PoseOptions};
use hmdposer::protocol::{Encoding, JsonServerMessage};
use hmdposer::rig::{rest_alignment, Rig, UNITY_BONES, VRM_BONES};
use hmdposer::rotation::mat_to_6d;

use crate::server_support::{self as support, TestServer};

const GOLDEN_TOLERANCE_RAD: f64 = 1e-9;
const BONE_DIRECTION_TOLERANCE_DEG: f64 = 0.01;

fn fixture(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(path)
}

/// The angle between two rotations, well conditioned near zero (`DQuat::angle_between` takes
/// the arc cosine of a dot product, whose rounding alone reads as 1e-4 rad for f32 quaternions).
fn angle(a: DQuat, b: DQuat) -> f64 {
    let d = a.normalize().inverse() * b.normalize();
    2.0 * d.xyz().length().atan2(d.w.abs())
}

fn quat(values: &[f64]) -> DQuat {
    DQuat::from_xyzw(values[0], values[1], values[2], values[3])
}

#[test]
fn bone_rotations_match_the_reference_script() {
    let mut npz = Npz::open(fixture("rig/golden.npz")).unwrap();
    let rest = npz.read::<f64>("rest").unwrap();
    let local = npz.read::<f64>("local").unwrap();
    let frames = rest.shape[0];
    assert!(frames >= 16);
    let mut worst: f64 = 0.0;
    for (rig, name) in [(Rig::Vrm, "vrm"), (Rig::UnityHumanoid, "unity")] {
        let expected = npz.read::<f64>(name).unwrap();
        for f in 0..frames {
            let rest_f: [DVec3; NUM_JOINTS] = std::array::from_fn(|j| {
                let at = (f * NUM_JOINTS + j) * 3;
                DVec3::from_slice(&rest.data[at..at + 3])
            });
            // The script's matrices are row-major; glam's from_cols_slice reads columns.
            let local_f: [DMat3; NUM_JOINTS] = std::array::from_fn(|j| {
                let at = (f * NUM_JOINTS + j) * 9;
                DMat3::from_cols_slice(&local.data[at..at + 9]).transpose()
            });
            let skeleton = Skeleton::from_local(local_f, &rest_f);
            let bones = rig.bone_rotations(&skeleton, &rest_f).unwrap();
            for (j, bone) in bones.iter().enumerate() {
                let at = (f * NUM_JOINTS + j) * 4;
                let want = quat(&expected.data[at..at + 4]);
                let error = angle(*bone, want);
                worst = worst.max(error);
                assert!(
                    error <= GOLDEN_TOLERANCE_RAD,
                    "{name} frame {f} bone {j}: {bone} vs reference {want} ({error} rad)"
                );
            }
        }
    }
    eprintln!("rig golden: worst bone rotation difference {worst:.1e} rad");
}

/// What the T-pose says each aimed bone does (VRM 1.0 / Unity T-pose: arms out along the
/// body's left-right axis, legs straight down), by bone name: written from the spec, not
/// from the code's rule table.
fn t_pose_direction(bone: &str) -> Option<DVec3> {
    let left = bone.starts_with("left");
    let side = if left { DVec3::X } else { DVec3::NEG_X };
    match bone.trim_start_matches("left").trim_start_matches("right") {
        "Shoulder" | "UpperArm" | "LowerArm" => Some(side),
        "UpperLeg" | "LowerLeg" => Some(DVec3::NEG_Y),
        _ => None,
    }
}

/// The rig's T-pose skeleton for a body (SMPL axes): each joint's offset from its parent, SMPL's
/// rest offsets with the limbs laid straight (lengths kept). Checked to be that T-pose.
fn t_pose_offsets(rest: &[DVec3; NUM_JOINTS]) -> [DVec3; NUM_JOINTS] {
    let align = rest_alignment(rest);
    let mut offsets = [DVec3::ZERO; NUM_JOINTS];
    for j in 1..NUM_JOINTS {
        let p = SMPL_PARENTS[j] as usize;
        let smpl = rest[j] - rest[p];
        offsets[j] = align[p].inverse() * smpl;
        assert!(
            (offsets[j].length() - smpl.length()).abs() < 1e-12,
            "bone lengths kept"
        );
        if let Some(direction) = t_pose_direction(VRM_BONES[p]) {
            let off = offsets[j].normalize().angle_between(direction).to_degrees();
            assert!(
                off < 1e-9,
                "{} is not along {direction}: {off} deg",
                VRM_BONES[p]
            );
        } else if !VRM_BONES[p].ends_with("Hand") {
            assert!(
                (offsets[j] - smpl).length() < 1e-12,
                "{} kept",
                VRM_BONES[p]
            );
        }
    }
    offsets
}

/// A small deterministic generator (xorshift64*), uniform in [0, 1).
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.unit()
    }
}

fn random_pose(rng: &mut Rng) -> ([f32; POSE6D_LEN], [f32; NUM_BETAS]) {
    let mut pose6d = [0.0f32; POSE6D_LEN];
    for chunk in pose6d.chunks_exact_mut(6) {
        let axis = DVec3::new(rng.unit(), rng.unit(), rng.unit()) - 0.5;
        let m = DMat3::from_axis_angle(axis.normalize(), rng.range(0.0, 1.5));
        for (o, v) in chunk.iter_mut().zip(mat_to_6d(&m)) {
            *o = v as f32;
        }
    }
    let betas = std::array::from_fn(|_| rng.range(-2.0, 2.0) as f32);
    (pose6d, betas)
}

/// FK of the emitted bones on the rig's T-pose skeleton, in the rig's world, from the hips.
fn rig_joints(rig: Rig, pose: &Pose, offsets: &[DVec3; NUM_JOINTS]) -> [DVec3; NUM_JOINTS] {
    let bones = pose.rig_quats.expect("rig bones");
    let q = |j: usize| {
        let [x, y, z, w] = bones[j].map(f64::from);
        DQuat::from_xyzw(x, y, z, w)
    };
    // Unity's bone axes are mirrored: +x is the body's right.
    let mirror = if rig == Rig::UnityHumanoid { -1.0 } else { 1.0 };
    let mut world = [DQuat::IDENTITY; NUM_JOINTS];
    let mut joints = [DVec3::ZERO; NUM_JOINTS];
    world[0] = q(0);
    joints[0] = DVec3::from_array(pose.root_position.map(f64::from));
    for j in 1..NUM_JOINTS {
        let p = SMPL_PARENTS[j] as usize;
        world[j] = world[p] * q(j);
        let offset = offsets[j] * DVec3::new(mirror, 1.0, 1.0);
        joints[j] = joints[p] + world[p] * offset;
    }
    joints
}

#[test]
fn bones_pose_a_t_pose_humanoid_into_smpl_bone_directions() {
    let mut rng = Rng(17);
    let bodies = [
        ("open body", support::body_model()),
        ("SMPL-like", fixture("kinematics/smplh_model.npz")),
    ];
    for (label, path) in bodies {
        let body = BodyModel::load(path).unwrap();
        for rig in [Rig::Vrm, Rig::UnityHumanoid] {
            let convention = rig.convention().unwrap();
            let mut worst: f64 = 0.0;
            for _ in 0..50 {
                let (pose6d, betas) = random_pose(&mut rng);
                let head = Some(DVec3::new(0.3, -0.2, 1.6));
                let options = PoseOptions {
                    rig,
                    ..PoseOptions::in_convention(convention)
                };
                let pose = Pose::from_model_output_in(&body, &pose6d, &betas, head, options, None)
                    .unwrap();
                let rest = body.rest_joints(&betas);
                let offsets = t_pose_offsets(&rest);
                // What VMC sends as bone positions: the same skeleton, in the rig's axes.
                let mirror = if rig == Rig::UnityHumanoid { -1.0 } else { 1.0 };
                let sent = rig.t_pose_offsets(&rest).unwrap();
                for (a, b) in sent.iter().zip(&offsets) {
                    assert!((*a - *b * DVec3::new(mirror, 1.0, 1.0)).length() < 1e-12);
                }
                let rebuilt = rig_joints(rig, &pose, &offsets);
                let smpl = pose.joints.map(|p| DVec3::from_array(p.map(f64::from)));
                for j in 1..NUM_JOINTS {
                    let p = SMPL_PARENTS[j] as usize;
                    let a = (rebuilt[j] - rebuilt[p]).normalize();
                    let b = (smpl[j] - smpl[p]).normalize();
                    worst = worst.max(a.cross(b).length().atan2(a.dot(b)).to_degrees());
                }
            }
            eprintln!("{label} {rig}: worst bone direction error {worst:.2e} deg");
            assert!(
                worst <= BONE_DIRECTION_TOLERANCE_DEG,
                "{label} {rig}: a bone is {worst} degrees off SMPL's"
            );
        }
    }
}

#[test]
fn vrm_and_unity_bones_are_mirror_images_of_one_pose() {
    // One physical pose in both worlds: Unity is OpenXR with z mirrored, and a Unity bone is the
    // VRM bone with x mirrored (S R S: quaternion (x, -y, -z, w)). The hips add the half turn
    // about y between the rigs' rest facings (+z in OpenXR is behind the user, in Unity ahead).
    let body = BodyModel::load(support::body_model()).unwrap();
    let mut rng = Rng(5);
    for _ in 0..20 {
        let (pose6d, betas) = random_pose(&mut rng);
        let head = Some(DVec3::new(-0.1, 0.4, 1.7));
        let pose = |c, rig| {
            let options = PoseOptions {
                rig,
                ..PoseOptions::in_convention(c)
            };
            Pose::from_model_output_in(&body, &pose6d, &betas, head, options, None)
        };
        let vrm = pose(Convention::OpenXr, Rig::Vrm).unwrap();
        let unity = pose(Convention::Unity, Rig::UnityHumanoid).unwrap();
        let (v, u) = (vrm.rig_quats.unwrap(), unity.rig_quats.unwrap());
        let q = |a: [f32; 4]| DQuat::from_array(a.map(f64::from));
        for j in 1..NUM_JOINTS {
            let [x, y, z, w] = v[j].map(f64::from);
            let mirrored = DQuat::from_xyzw(x, -y, -z, w);
            assert!(angle(mirrored, q(u[j])) < 1e-6, "bone {j}");
        }
        let [x, y, z, w] = v[0].map(f64::from);
        let hips = DQuat::from_xyzw(-x, -y, z, w) * DQuat::from_rotation_y(std::f64::consts::PI);
        assert!(angle(hips, q(u[0])) < 1e-6, "hips");
        // And back: the Unity hips, un-mirrored, are the VRM hips.
        let back = q(u[0]) * DQuat::from_rotation_y(-std::f64::consts::PI);
        let back = DQuat::from_xyzw(-back.x, -back.y, back.z, back.w);
        assert!(angle(back, q(v[0])) < 1e-6, "hips round trip");
        let [x, y, z] = vrm.root_position;
        assert_eq!(unity.root_position, [x, y, -z]);
    }
}

#[test]
fn a_user_facing_forward_has_upright_hips_facing_each_worlds_forward() {
    // The rest pose, head at 1.6 m: Unity's rig faces +z like its user; VRM's rest faces +z
    // too, which in OpenXR is behind a user looking along -z, hence a half turn about y.
    let body = BodyModel::load(support::body_model()).unwrap();
    let mut pose6d = [0.0f32; POSE6D_LEN];
    // The model world's upright SMPL body facing OpenXR's forward (model +y, convention.rs):
    // SMPL's up (+y) to model +z, its forward (+z) to model +y, so its left (+x) to model -x.
    let root = DMat3::from_cols(DVec3::NEG_X, DVec3::Z, DVec3::Y);
    for (j, chunk) in pose6d.chunks_exact_mut(6).enumerate() {
        let m = if j == 0 { root } else { DMat3::IDENTITY };
        for (o, v) in chunk.iter_mut().zip(mat_to_6d(&m)) {
            *o = v as f32;
        }
    }
    let betas = [0.0; NUM_BETAS];
    let head = Some(DVec3::new(0.0, 0.0, 1.6));
    let pose = |c, rig| {
        let options = PoseOptions {
            rig,
            ..PoseOptions::in_convention(c)
        };
        Pose::from_model_output_in(&body, &pose6d, &betas, head, options, None)
    };
    let hips = |p: Pose| DQuat::from_array(p.rig_quats.unwrap()[0].map(f64::from));
    let unity = hips(pose(Convention::Unity, Rig::UnityHumanoid).unwrap());
    assert!(angle(unity, DQuat::IDENTITY) < 1e-6, "{unity}");
    let vrm = hips(pose(Convention::OpenXr, Rig::Vrm).unwrap());
    let half_turn = DQuat::from_rotation_y(std::f64::consts::PI);
    assert!(angle(vrm, half_turn) < 1e-6, "{vrm}");
}

#[tokio::test]
async fn both_transports_send_rig_bones_and_model_info_lists_the_rigs() {
    let server = TestServer::start(support::limits()).await;
    let frames = support::frames_90hz(45);
    for (rig, bones) in [(Rig::Vrm, &VRM_BONES), (Rig::UnityHumanoid, &UNITY_BONES)] {
        let mut params = support::start_params();
        params.output.rig = rig;
        // What the server does to the start: the rig fixes the output convention.
        let mut expected = params.clone();
        expected.output.convention = rig.convention();
        let replay = support::replay(&frames, &expected);
        assert!(replay.iter().all(|p| p.pose.rig_quats.is_some()));
        for (url, encoding) in [
            (server.ws_url(), Encoding::Json),
            (server.ws_url(), Encoding::Protobuf),
            (server.grpc_url(), Encoding::Protobuf),
        ] {
            let (poses, others, _) =
                support::stream_session(&url, encoding, params.clone(), &frames).await;
            let Some(JsonServerMessage::Accepted(accepted)) = others.first() else {
                panic!("first message: {others:?}");
            };
            let listed = accepted.model.rigs.iter().find(|r| r.name == rig.name());
            let listed = listed.expect("the rig is listed");
            assert_eq!(listed.bones, bones.map(String::from));
            assert_eq!(listed.convention, rig.convention().unwrap().name());
            support::assert_matches_replay(&poses, &replay);
            assert!(poses
                .iter()
                .all(|p| p.rig_quats.as_ref().map(Vec::len) == Some(22)));
        }
    }
    server.stop().await;
}

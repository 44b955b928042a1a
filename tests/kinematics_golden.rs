//! Golden FK: joints and global rotations against tools/reference/smpl_ref.py, which poses the
//! full 52-joint synthetic SMPL-H mesh model by LBS; tolerances 1e-5 m and 1e-6 (matrix entries).

use std::path::{Path, PathBuf};

use glam::{DMat3, DVec3};
use hmdposer::body::{BodyModel, NUM_BETAS, NUM_JOINTS};
use hmdposer::kinematics::{forward_kinematics, POSE6D_LEN};
use hmdposer::npy::{NdArray, Npz};
use hmdposer::pose::Pose;

const JOINT_TOLERANCE_M: f64 = 1e-5;
const ROTATION_TOLERANCE: f64 = 1e-6;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/kinematics")
        .join(name)
}

struct Golden {
    frames: usize,
    pose6d: NdArray<f32>,
    betas: NdArray<f32>,
    joints: NdArray<f64>,
    global_rotations: NdArray<f64>,
    head_anchor: NdArray<f64>,
    joints_anchored: NdArray<f64>,
    joints_template: NdArray<f64>,
    joint_shapedirs: NdArray<f64>,
}

impl Golden {
    fn load() -> Self {
        let mut npz = Npz::open(fixture("golden.npz")).unwrap();
        let pose6d: NdArray<f32> = npz.read("pose6d").unwrap();
        let frames = pose6d.shape[0];
        assert!(frames >= 20, "golden file has only {frames} frames");
        Golden {
            frames,
            pose6d,
            betas: npz.read("betas").unwrap(),
            joints: npz.read("joints").unwrap(),
            global_rotations: npz.read("global_rotations").unwrap(),
            head_anchor: npz.read("head_anchor").unwrap(),
            joints_anchored: npz.read("joints_anchored").unwrap(),
            joints_template: npz.read("joints_template").unwrap(),
            joint_shapedirs: npz.read("joint_shapedirs").unwrap(),
        }
    }

    fn pose6d(&self, f: usize) -> [f32; POSE6D_LEN] {
        self.pose6d.data[f * POSE6D_LEN..(f + 1) * POSE6D_LEN]
            .try_into()
            .unwrap()
    }

    fn betas(&self, f: usize) -> [f32; NUM_BETAS] {
        self.betas.data[f * NUM_BETAS..(f + 1) * NUM_BETAS]
            .try_into()
            .unwrap()
    }

    fn vec3(array: &NdArray<f64>, index: usize) -> DVec3 {
        DVec3::from_slice(&array.data[index * 3..index * 3 + 3])
    }

    fn rotation(&self, f: usize, j: usize) -> DMat3 {
        // Stored row-major; glam is column-major.
        let m = &self.global_rotations.data[(f * NUM_JOINTS + j) * 9..][..9];
        DMat3::from_cols_slice(m).transpose()
    }
}

fn check_body_against_golden(body: &BodyModel, golden: &Golden) {
    for j in 0..NUM_JOINTS {
        let expected = Golden::vec3(&golden.joints_template, j);
        assert!(
            (body.joints_template()[j] - expected).length() < 1e-9,
            "J0 of joint {j}"
        );
        for k in 0..NUM_BETAS {
            for c in 0..3 {
                let expected = golden.joint_shapedirs.data[(j * 3 + c) * NUM_BETAS + k];
                assert!(
                    (body.joint_shapedirs()[j][k][c] - expected).abs() < 1e-9,
                    "S[{j},{c},{k}]"
                );
            }
        }
    }

    let mut worst_joint = 0.0f64;
    let mut worst_rotation = 0.0f64;
    for f in 0..golden.frames {
        let skeleton = forward_kinematics(body, &golden.pose6d(f), &golden.betas(f), None);
        for j in 0..NUM_JOINTS {
            let expected = Golden::vec3(&golden.joints, f * NUM_JOINTS + j);
            worst_joint = worst_joint.max((skeleton.joints[j] - expected).length());
            let diff = skeleton.global[j] - golden.rotation(f, j);
            let entry = diff
                .to_cols_array()
                .iter()
                .fold(0.0f64, |m, v| m.max(v.abs()));
            worst_rotation = worst_rotation.max(entry);
        }
    }
    assert!(
        worst_joint <= JOINT_TOLERANCE_M,
        "joint error {worst_joint} m"
    );
    assert!(
        worst_rotation <= ROTATION_TOLERANCE,
        "rotation entry error {worst_rotation}"
    );
}

#[test]
fn smplh_model_matches_reference_lbs() {
    let golden = Golden::load();
    let body = BodyModel::from_smplh_npz(fixture("smplh_model.npz")).unwrap();
    check_body_against_golden(&body, &golden);
}

#[test]
fn open_body_round_trip_matches_reference_lbs() {
    let golden = Golden::load();
    let body = BodyModel::load(fixture("smplh_model.npz")).unwrap();
    let dir = std::env::temp_dir().join(format!("hmdposer-golden-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("body.npz");
    body.write_open_body_npz(&path).unwrap();
    let reloaded = BodyModel::load(&path).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(reloaded, body);
    check_body_against_golden(&reloaded, &golden);
}

#[test]
fn head_anchored_pose_matches_reference() {
    let golden = Golden::load();
    let body = BodyModel::load(fixture("smplh_model.npz")).unwrap();
    for f in 0..golden.frames {
        let head = Golden::vec3(&golden.head_anchor, f);
        let pose = Pose::from_model_output(&body, &golden.pose6d(f), &golden.betas(f), Some(head))
            .unwrap();
        for j in 0..NUM_JOINTS {
            let expected = Golden::vec3(&golden.joints_anchored, f * NUM_JOINTS + j);
            let got = DVec3::from_array(pose.joints[j].map(f64::from));
            // f32 output: a few ulps of metres-scale values on top of the f64 tolerance.
            assert!(
                (got - expected).length() < JOINT_TOLERANCE_M,
                "frame {f} joint {j}"
            );
        }
        assert_eq!(pose.root_position, pose.joints[0]);
        let head_got = DVec3::from_array(pose.joints[15].map(f64::from));
        assert!((head_got - head).length() < 1e-6);
    }
}

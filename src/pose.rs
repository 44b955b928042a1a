//! Pose output for one model tick: local and global rotations, joints, betas and root
//! position, f32, in the model's world or a client's convention (converted in f64, then
//! packed once).

use glam::{DMat3, DVec3};
use serde::{Serialize, Serializer};

use crate::body::{BodyModel, NUM_BETAS, NUM_JOINTS};
use crate::convention::Convention;
use crate::kinematics::{forward_kinematics_with_rest, Skeleton, POSE6D_LEN};
use crate::rig::{Rig, RigPose};
use crate::rotation::{canonical, quat_from_mat};
use crate::smoothing::Smoother;

/// What a client receives per tick.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Pose {
    /// Rotation of each joint relative to its parent, quaternion (x, y, z, w) with w >= 0.
    pub local_quats: [[f32; 4]; NUM_JOINTS],
    /// The network's raw 6D output, for clients that retarget from it themselves.
    #[serde(
        serialize_with = "serialize_pose6d",
        skip_serializing_if = "Option::is_none"
    )]
    pub pose6d: Option<[f32; POSE6D_LEN]>,
    /// World rotation of each joint, quaternion (x, y, z, w) with w >= 0.
    pub global_quats: [[f32; 4]; NUM_JOINTS],
    /// Joint positions in metres.
    pub joints: [[f32; 3]; NUM_JOINTS],
    pub betas: [f32; NUM_BETAS],
    /// The pelvis position (joint 0).
    pub root_position: [f32; 3],
    /// The selected avatar rig's bone rotations (x, y, z, w), bone i for SMPL joint i: each
    /// relative to its parent bone, the hips' in the rig's world (`rig::Rig::bone_rotations`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rig_quats: Option<[[f32; 4]; NUM_JOINTS]>,
    /// The Unity humanoid rig, posed, when `PoseOptions::unity_rig` asked (for VMC senders;
    /// never sent to the client itself).
    #[serde(skip)]
    pub unity_rig: Option<Box<RigPose>>,
}

/// How a pose is written besides SMPL's local rotations.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PoseOptions {
    /// The world of joints, root position and global rotations.
    pub convention: Convention,
    /// The avatar rig whose bone rotations `rig_quats` carries (SMPL: none).
    pub rig: Rig,
    /// Also pose the Unity humanoid rig for a VMC sender (`Pose::unity_rig`).
    pub unity_rig: bool,
}

impl PoseOptions {
    /// The world-frame parts in `convention`, no rig.
    pub fn in_convention(convention: Convention) -> Self {
        PoseOptions {
            convention,
            ..PoseOptions::default()
        }
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PoseError {
    #[error("`{field}` has {actual} values, expected {expected}")]
    Length {
        field: &'static str,
        expected: usize,
        actual: usize,
    },
    #[error("`{field}` holds a non-finite value at index {index}")]
    NonFinite { field: &'static str, index: usize },
}

impl Pose {
    /// Runs FK on one network output (`pose6d`: 132 values, `betas`: 16) and, given the
    /// measured head position, anchors joint 15 to it. Rejects wrong lengths and non-finite
    /// values rather than emitting a pose built from them. The pose is in the model's world.
    pub fn from_model_output(
        body: &BodyModel,
        pose6d: &[f32],
        betas: &[f32],
        head_anchor: Option<DVec3>,
    ) -> Result<Pose, PoseError> {
        let options = PoseOptions::in_convention(Convention::ZUp);
        Self::from_model_output_in(body, pose6d, betas, head_anchor, options, None)
    }

    /// `from_model_output` with the world-frame parts (joints, root position, global
    /// rotations) expressed in `convention`; local rotations and `pose6d` are relative to the
    /// parent joint and need no conversion. `head_anchor` is in the model's world. A rig other
    /// than SMPL adds its bone rotations, in its own world whatever the convention is. A
    /// `smoother` (with the pose's time) filters the posed body before anything is packed but
    /// `pose6d`, which stays the network's own output.
    pub fn from_model_output_in(
        body: &BodyModel,
        pose6d: &[f32],
        betas: &[f32],
        head_anchor: Option<DVec3>,
        options: PoseOptions,
        smoother: Option<(&mut Smoother, f64)>,
    ) -> Result<Pose, PoseError> {
        let pose6d: &[f32; POSE6D_LEN] = fixed("pose6d", pose6d)?;
        let betas: &[f32; NUM_BETAS] = fixed("betas", betas)?;
        if let Some(head) = head_anchor {
            finite("head_anchor", head.to_array())?;
        }
        let (mut skeleton, rest) = forward_kinematics_with_rest(body, pose6d, betas, head_anchor);
        if let Some((smoother, time_s)) = smoother {
            smoother.apply(time_s, &mut skeleton, &rest);
        }
        let mut pose = Self::from_skeleton_in(&skeleton, Some(*pose6d), *betas, options.convention);
        let unity = options
            .unity_rig
            .then(|| Rig::UnityHumanoid.pose(&skeleton, &rest))
            .flatten();
        // A session that asks for Unity bones and VMC poses the Unity rig once.
        let bones = match (&unity, options.rig) {
            (Some(unity), Rig::UnityHumanoid) => Some(unity.bones),
            _ => options.rig.bone_rotations(&skeleton, &rest),
        };
        pose.rig_quats = bones.map(|b| b.map(|q| q.as_quat().to_array()));
        pose.unity_rig = unity.map(Box::new);
        Ok(pose)
    }

    /// Packs an already posed skeleton with its world-frame parts in `convention`, converting
    /// the f64 values before the single rounding to f32.
    pub fn from_skeleton_in(
        skeleton: &Skeleton,
        pose6d: Option<[f32; POSE6D_LEN]>,
        betas: [f32; NUM_BETAS],
        convention: Convention,
    ) -> Pose {
        let position = |p: DVec3| convention.vector_from_model(p).as_vec3().to_array();
        let global = |m: &DMat3| {
            let q = convention.joint_rotation_from_model(quat_from_mat(m));
            canonical(q).as_quat().to_array()
        };
        Pose {
            local_quats: skeleton.local.map(|m| quat_xyzw(&m)),
            pose6d,
            global_quats: skeleton.global.map(|m| global(&m)),
            joints: skeleton.joints.map(position),
            betas,
            root_position: position(skeleton.root_position()),
            rig_quats: None,
            unity_rig: None,
        }
    }
}

fn quat_xyzw(m: &DMat3) -> [f32; 4] {
    quat_from_mat(m).as_quat().to_array()
}

fn fixed<'a, const N: usize>(
    field: &'static str,
    values: &'a [f32],
) -> Result<&'a [f32; N], PoseError> {
    let array: &[f32; N] = values.try_into().map_err(|_| PoseError::Length {
        field,
        expected: N,
        actual: values.len(),
    })?;
    finite(field, array.iter().map(|&v| f64::from(v)))?;
    Ok(array)
}

fn finite(field: &'static str, values: impl IntoIterator<Item = f64>) -> Result<(), PoseError> {
    match values.into_iter().position(|v| !v.is_finite()) {
        Some(index) => Err(PoseError::NonFinite { field, index }),
        None => Ok(()),
    }
}

/// serde derives arrays only up to 32 elements; 132 goes out as a plain sequence.
fn serialize_pose6d<S: Serializer>(
    pose6d: &Option<[f32; POSE6D_LEN]>,
    serializer: S,
) -> Result<S::Ok, S::Error> {
    match pose6d {
        Some(values) => serializer.collect_seq(values),
        None => serializer.serialize_none(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::SMPL_PARENTS;
    use crate::rotation::IDENTITY_6D;

    fn body() -> BodyModel {
        let mut template = [DVec3::ZERO; NUM_JOINTS];
        for i in 1..NUM_JOINTS {
            template[i] = template[SMPL_PARENTS[i] as usize] + DVec3::new(0.0, 0.0, 0.1);
        }
        BodyModel::new(template, [[DVec3::ZERO; NUM_BETAS]; NUM_JOINTS], None).unwrap()
    }

    fn identity_pose() -> Vec<f32> {
        IDENTITY_6D
            .iter()
            .map(|&v| v as f32)
            .cycle()
            .take(POSE6D_LEN)
            .collect()
    }

    #[test]
    fn pose_packs_fk_output_in_f32() {
        let pose6d = identity_pose();
        let head = DVec3::new(0.0, 0.0, 1.6);
        let pose =
            Pose::from_model_output(&body(), &pose6d, &[0.0; NUM_BETAS], Some(head)).unwrap();
        assert_eq!(pose.local_quats, [[0.0, 0.0, 0.0, 1.0]; NUM_JOINTS]);
        assert_eq!(pose.joints[15], [0.0, 0.0, 1.6]);
        assert_eq!(pose.root_position, pose.joints[0]);
        assert_eq!(pose.pose6d.map(|p| p.to_vec()), Some(pose6d));
    }

    #[test]
    fn quaternions_are_canonical_xyzw() {
        let mut pose6d = identity_pose();
        // Root turned by 270 degrees about z: glam's quaternion has w < 0 before canonicalising.
        let m = DMat3::from_rotation_z(1.5 * std::f64::consts::PI);
        for (o, v) in pose6d[..6].iter_mut().zip(crate::rotation::mat_to_6d(&m)) {
            *o = v as f32;
        }
        let pose = Pose::from_model_output(&body(), &pose6d, &[0.0; NUM_BETAS], None).unwrap();
        let [x, y, z, w] = pose.local_quats[0];
        assert!(w >= 0.0 && x.abs() < 1e-6 && y.abs() < 1e-6);
        assert!((z.abs() - std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-6);
    }

    #[test]
    fn convention_applies_to_world_parts_only() {
        let mut pose6d = identity_pose();
        let m = DMat3::from_euler(glam::EulerRot::ZYX, 0.3, -0.5, 1.1);
        for (o, v) in pose6d[..6].iter_mut().zip(crate::rotation::mat_to_6d(&m)) {
            *o = v as f32;
        }
        let head = Some(DVec3::new(0.2, 0.4, 1.6));
        let betas = [0.0; NUM_BETAS];
        let model = Pose::from_model_output(&body(), &pose6d, &betas, head).unwrap();
        for convention in [Convention::OpenXr, Convention::Unity] {
            let pose = Pose::from_model_output_in(
                &body(),
                &pose6d,
                &betas,
                head,
                PoseOptions::in_convention(convention),
                None,
            )
            .unwrap();
            assert_eq!(pose.local_quats, model.local_quats);
            assert_eq!(pose.pose6d, model.pose6d);
            for (j, m) in pose.joints.iter().zip(&model.joints) {
                let m = DVec3::from_array(m.map(f64::from));
                let expected = convention.vector_from_model(m).as_vec3().to_array();
                for (a, e) in j.iter().zip(expected) {
                    assert!(
                        (a - e).abs() < 1e-6,
                        "{convention:?}: {j:?} vs {expected:?}"
                    );
                }
            }
            let [x, y, z, w] = model.global_quats[3].map(f64::from);
            let expected = crate::rotation::canonical(
                convention.joint_rotation_from_model(glam::DQuat::from_xyzw(x, y, z, w)),
            );
            let got = pose.global_quats[3].map(f64::from);
            assert!(got[3] >= 0.0);
            assert!((glam::DQuat::from_array(got).dot(expected) - 1.0).abs() < 1e-6);
        }
        let zup = Pose::from_model_output_in(
            &body(),
            &pose6d,
            &betas,
            head,
            PoseOptions::in_convention(Convention::ZUp),
            None,
        );
        assert_eq!(zup.unwrap(), model);
    }

    #[test]
    fn bad_model_output_is_rejected() {
        let body = body();
        let pose6d = identity_pose();
        let err =
            Pose::from_model_output(&body, &pose6d[..131], &[0.0; NUM_BETAS], None).unwrap_err();
        assert_eq!(
            err,
            PoseError::Length {
                field: "pose6d",
                expected: 132,
                actual: 131
            }
        );
        let err = Pose::from_model_output(&body, &pose6d, &[0.0; 10], None).unwrap_err();
        assert_eq!(
            err,
            PoseError::Length {
                field: "betas",
                expected: 16,
                actual: 10
            }
        );
        let mut nan = pose6d.clone();
        nan[40] = f32::NAN;
        let err = Pose::from_model_output(&body, &nan, &[0.0; NUM_BETAS], None).unwrap_err();
        assert_eq!(
            err,
            PoseError::NonFinite {
                field: "pose6d",
                index: 40
            }
        );
        let err = Pose::from_model_output(
            &body,
            &pose6d,
            &[0.0; NUM_BETAS],
            Some(DVec3::new(0.0, f64::INFINITY, 0.0)),
        )
        .unwrap_err();
        assert_eq!(
            err,
            PoseError::NonFinite {
                field: "head_anchor",
                index: 1
            }
        );
    }

    #[test]
    fn serialises_to_json_with_all_132_pose_values() {
        let pose =
            Pose::from_model_output(&body(), &identity_pose(), &[0.0; NUM_BETAS], None).unwrap();
        let json: serde_json::Value = serde_json::to_value(&pose).unwrap();
        assert_eq!(json["pose6d"].as_array().unwrap().len(), 132);
        assert_eq!(
            json["local_quats"][3],
            serde_json::json!([0.0, 0.0, 0.0, 1.0])
        );
        let without = Pose {
            pose6d: None,
            ..pose
        };
        assert!(serde_json::to_value(&without)
            .unwrap()
            .get("pose6d")
            .is_none());
    }
}

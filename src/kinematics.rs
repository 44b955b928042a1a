//! Forward kinematics with glam: 6D local rotations -> rotation matrices -> global rotations ->
//! joint positions (SMPL's rigid chain), optionally shifted so the head joint sits at the
//! measured head position. Fixed-size arrays only: nothing here allocates.

use glam::{DMat3, DVec3};

use crate::body::{BodyModel, HEAD_JOINT, NUM_BETAS, NUM_JOINTS, SMPL_PARENTS};
use crate::rotation::{mat_to_6d, sixd_to_mat_f32};

/// Length of the network's pose output: 6D local rotations of the 22 joints, root first.
pub const POSE6D_LEN: usize = NUM_JOINTS * 6;

/// A posed body in the model's world.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Skeleton {
    /// Each joint's rotation relative to its parent (the root's is global).
    pub local: [DMat3; NUM_JOINTS],
    /// Each joint's rotation in the world: `global[i] = global[parent] * local[i]`.
    pub global: [DMat3; NUM_JOINTS],
    /// Joint positions in metres.
    pub joints: [DVec3; NUM_JOINTS],
}

/// Local rotation matrices of a 6D pose, by Gram-Schmidt (the official `bgs`).
///
/// The official FK feeds the raw 6D through `sixd2aa` (cross product without
/// orthonormalisation, then matrix -> axis-angle): for orthonormal 6D that is the same
/// rotation; for the slightly non-orthonormal 6D a network emits it is some nearby rotation
/// that depends on the quaternion extraction. Gram-Schmidt keeps column 0's direction exactly
/// and is the projection the training code's `bgs` uses, so it is the one used here.
pub fn local_rotations(pose6d: &[f32; POSE6D_LEN]) -> [DMat3; NUM_JOINTS] {
    let mut local = [DMat3::IDENTITY; NUM_JOINTS];
    for (rotation, sixd) in local.iter_mut().zip(pose6d.chunks_exact(6)) {
        *rotation = sixd_to_mat_f32(sixd);
    }
    local
}

impl Skeleton {
    /// Poses rest joints with local rotations, as SMPL's rigid chain does: the root stays at
    /// its rest position (no translation), each child's rest offset from its parent is
    /// rotated by the parent's global rotation.
    pub fn from_local(local: [DMat3; NUM_JOINTS], rest: &[DVec3; NUM_JOINTS]) -> Self {
        let mut global = [DMat3::IDENTITY; NUM_JOINTS];
        let mut joints = [DVec3::ZERO; NUM_JOINTS];
        global[0] = local[0];
        joints[0] = rest[0];
        for i in 1..NUM_JOINTS {
            let parent = SMPL_PARENTS[i] as usize;
            global[i] = global[parent] * local[i];
            joints[i] = global[parent] * (rest[i] - rest[parent]) + joints[parent];
        }
        Self {
            local,
            global,
            joints,
        }
    }

    /// Translates every joint so the head joint lands on `head`, as the official evaluation
    /// aligns predictions to the tracked headset.
    pub fn anchor_head(&mut self, head: DVec3) {
        let shift = head - self.joints[HEAD_JOINT];
        for joint in &mut self.joints {
            *joint += shift;
        }
    }

    /// The pelvis position.
    pub fn root_position(&self) -> DVec3 {
        self.joints[0]
    }

    /// Global rotations in the official 6D form (`rotation_global_r6d`), root first.
    pub fn global_6d(&self) -> [f32; POSE6D_LEN] {
        let mut out = [0.0; POSE6D_LEN];
        for (chunk, rotation) in out.chunks_exact_mut(6).zip(&self.global) {
            for (o, v) in chunk.iter_mut().zip(mat_to_6d(rotation)) {
                *o = v as f32;
            }
        }
        out
    }
}

/// Full FK for one network output: shaped rest joints, posed, optionally head-anchored.
pub fn forward_kinematics(
    body: &BodyModel,
    pose6d: &[f32; POSE6D_LEN],
    betas: &[f32; NUM_BETAS],
    head_anchor: Option<DVec3>,
) -> Skeleton {
    forward_kinematics_with_rest(body, pose6d, betas, head_anchor).0
}

/// `forward_kinematics`, and the shaped rest joints it posed (what rigs and smoothing need).
pub fn forward_kinematics_with_rest(
    body: &BodyModel,
    pose6d: &[f32; POSE6D_LEN],
    betas: &[f32; NUM_BETAS],
    head_anchor: Option<DVec3>,
) -> (Skeleton, [DVec3; NUM_JOINTS]) {
    let rest = body.rest_joints(betas);
    let mut skeleton = Skeleton::from_local(local_rotations(pose6d), &rest);
    if let Some(head) = head_anchor {
        skeleton.anchor_head(head);
    }
    (skeleton, rest)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::IDENTITY_6D;

    fn identity_pose() -> [f32; POSE6D_LEN] {
        let mut pose = [0.0; POSE6D_LEN];
        for chunk in pose.chunks_exact_mut(6) {
            for (o, v) in chunk.iter_mut().zip(IDENTITY_6D) {
                *o = v as f32;
            }
        }
        pose
    }

    fn straight_body() -> BodyModel {
        // Each joint one unit along +x from its parent, so positions are easy to predict.
        let mut template = [DVec3::ZERO; NUM_JOINTS];
        for i in 1..NUM_JOINTS {
            template[i] = template[SMPL_PARENTS[i] as usize] + DVec3::X;
        }
        let mut dirs = [[DVec3::ZERO; NUM_BETAS]; NUM_JOINTS];
        dirs[3][0] = DVec3::Z;
        BodyModel::new(template, dirs, None).unwrap()
    }

    #[test]
    fn identity_pose_reproduces_shaped_rest_joints() {
        let body = straight_body();
        let mut betas = [0.0; NUM_BETAS];
        betas[0] = 2.0;
        let skeleton = forward_kinematics(&body, &identity_pose(), &betas, None);
        assert_eq!(skeleton.joints, body.rest_joints(&betas));
        assert_eq!(skeleton.joints[3], DVec3::new(1.0, 0.0, 2.0));
        assert!(skeleton.global.iter().all(|g| *g == DMat3::IDENTITY));
    }

    #[test]
    fn root_rotation_turns_the_whole_body_about_the_root() {
        let body = straight_body();
        let mut pose = identity_pose();
        let quarter_turn = DMat3::from_rotation_z(std::f64::consts::FRAC_PI_2);
        for (o, v) in pose[..6].iter_mut().zip(mat_to_6d(&quarter_turn)) {
            *o = v as f32;
        }
        let skeleton = forward_kinematics(&body, &pose, &[0.0; NUM_BETAS], None);
        // l_hip is one unit +x of the pelvis at rest: a quarter turn about z sends it to +y.
        assert!((skeleton.joints[1] - DVec3::Y).length() < 1e-6);
        // spine2 (child of spine1) inherits the turn through the chain.
        assert!((skeleton.joints[6] - 2.0 * DVec3::Y).length() < 1e-6);
        assert!((skeleton.global[6].x_axis - DVec3::Y).length() < 1e-6);
    }

    #[test]
    fn head_anchor_moves_joint_15_and_keeps_the_shape() {
        let body = straight_body();
        let head = DVec3::new(0.3, -0.2, 1.7);
        let free = forward_kinematics(&body, &identity_pose(), &[0.0; NUM_BETAS], None);
        let anchored = forward_kinematics(&body, &identity_pose(), &[0.0; NUM_BETAS], Some(head));
        assert!((anchored.joints[HEAD_JOINT] - head).length() < 1e-12);
        let offset = anchored.joints[0] - free.joints[0];
        for (a, f) in anchored.joints.iter().zip(&free.joints) {
            assert!((*a - *f - offset).length() < 1e-12);
        }
        assert_eq!(anchored.global, free.global);
    }

    #[test]
    fn global_6d_is_the_first_two_columns() {
        let body = straight_body();
        let skeleton = forward_kinematics(&body, &identity_pose(), &[0.0; NUM_BETAS], None);
        assert_eq!(skeleton.global_6d(), identity_pose());
    }
}

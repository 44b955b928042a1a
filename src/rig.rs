//! Avatar rigs: the 22 SMPL joints as VRM 1.0 humanoid or Unity HumanBodyBones bones, each
//! rotation relative to the rig's normalized T-pose rest, in the rig's own world and handedness
//! (docs/avatar-outputs.md: the mapping, the rest-pose rules and the proof).

use glam::{DMat3, DQuat, DVec3};

use crate::body::{NUM_JOINTS, SMPL_PARENTS};
use crate::convention::Convention;
use crate::kinematics::Skeleton;
use crate::rotation::{canonical, quat_from_mat};

crate::named_enum! {
    /// The skeleton a pose's bone rotations are written for.
    #[derive(Default)]
    pub enum Rig: "rig" {
        /// SMPL's own joints (`local_quats`); no bone rotations are added.
        #[default]
        Smpl = "smpl",
        /// VRM 1.0 humanoid bones (three-vrm, UniVRM normalized bones): right-handed, y up,
        /// the rest avatar facing +z, in the OpenXR world.
        Vrm = "vrm",
        /// Unity's HumanBodyBones: left-handed, y up, the rest avatar facing +z, in the Unity
        /// world.
        UnityHumanoid = "unity-humanoid",
    }
}

/// VRM 1.0 humanoid bone names, in SMPL joint order (bone i is joint i).
pub const VRM_BONES: [&str; NUM_JOINTS] = [
    "hips",
    "leftUpperLeg",
    "rightUpperLeg",
    "spine",
    "leftLowerLeg",
    "rightLowerLeg",
    "chest",
    "leftFoot",
    "rightFoot",
    "upperChest",
    "leftToes",
    "rightToes",
    "neck",
    "leftShoulder",
    "rightShoulder",
    "head",
    "leftUpperArm",
    "rightUpperArm",
    "leftLowerArm",
    "rightLowerArm",
    "leftHand",
    "rightHand",
];

/// Unity `HumanBodyBones` names, in SMPL joint order.
pub const UNITY_BONES: [&str; NUM_JOINTS] = [
    "Hips",
    "LeftUpperLeg",
    "RightUpperLeg",
    "Spine",
    "LeftLowerLeg",
    "RightLowerLeg",
    "Chest",
    "LeftFoot",
    "RightFoot",
    "UpperChest",
    "LeftToes",
    "RightToes",
    "Neck",
    "LeftShoulder",
    "RightShoulder",
    "Head",
    "LeftUpperArm",
    "RightUpperArm",
    "LeftLowerArm",
    "RightLowerArm",
    "LeftHand",
    "RightHand",
];

/// How a bone's T-pose rest differs from SMPL's rest pose. The T-pose straightens the limbs
/// only: arms horizontal, legs vertical; torso, neck, head and feet stand as SMPL's do.
#[derive(Clone, Copy, Debug)]
enum RestRule {
    /// The rest frame is SMPL's (torso, neck, head, feet, toes).
    Keep,
    /// The bone points from this joint to `child` along `toward` (SMPL axes: +x the body's
    /// left, +y up, +z forward) in the T-pose.
    Aim { child: usize, toward: DVec3 },
    /// The hand continues the forearm: the same correction as `joint`'s.
    Follow(usize),
}

const LEFT: DVec3 = DVec3::X;
const RIGHT: DVec3 = DVec3::NEG_X;
const DOWN: DVec3 = DVec3::NEG_Y;

const fn aim(child: usize, toward: DVec3) -> RestRule {
    RestRule::Aim { child, toward }
}

/// One rule per SMPL joint.
const REST_RULES: [RestRule; NUM_JOINTS] = [
    RestRule::Keep,       // hips
    aim(4, DOWN),         // leftUpperLeg -> knee
    aim(5, DOWN),         // rightUpperLeg
    RestRule::Keep,       // spine
    aim(7, DOWN),         // leftLowerLeg -> ankle
    aim(8, DOWN),         // rightLowerLeg
    RestRule::Keep,       // chest
    RestRule::Keep,       // leftFoot
    RestRule::Keep,       // rightFoot
    RestRule::Keep,       // upperChest
    RestRule::Keep,       // leftToes
    RestRule::Keep,       // rightToes
    RestRule::Keep,       // neck
    aim(16, LEFT),        // leftShoulder -> upper arm
    aim(17, RIGHT),       // rightShoulder
    RestRule::Keep,       // head
    aim(18, LEFT),        // leftUpperArm -> elbow
    aim(19, RIGHT),       // rightUpperArm
    aim(20, LEFT),        // leftLowerArm -> wrist
    aim(21, RIGHT),       // rightLowerArm
    RestRule::Follow(18), // leftHand
    RestRule::Follow(19), // rightHand
];

/// For each joint, the rotation from the rig bone's rest frame to SMPL's joint frame, for a
/// body with these rest joints (SMPL axes; depends on the body's shape, so on the betas).
pub fn rest_alignment(rest: &[DVec3; NUM_JOINTS]) -> [DQuat; NUM_JOINTS] {
    let mut align = [DQuat::IDENTITY; NUM_JOINTS];
    for (joint, rule) in REST_RULES.iter().enumerate() {
        align[joint] = match *rule {
            RestRule::Keep => DQuat::IDENTITY,
            RestRule::Aim { child, toward } => match (rest[child] - rest[joint]).try_normalize() {
                Some(smpl) => DQuat::from_rotation_arc(toward, smpl),
                // A body whose child joint sits on its parent has no bone to straighten.
                None => DQuat::IDENTITY,
            },
            // Rules only point back to earlier joints, so `align[of]` is already set.
            RestRule::Follow(of) => align[of],
        };
    }
    align
}

/// A posed rig, everything in the rig's world and bone axes: what a VMC frame sends.
#[derive(Clone, Debug, PartialEq)]
pub struct RigPose {
    /// The hips joint (SMPL's pelvis), metres.
    pub hips_position: DVec3,
    /// `Rig::bone_rotations`.
    pub bones: [DQuat; NUM_JOINTS],
    /// Each bone's T-pose offset from its parent bone, in the parent's axes (the hips': zero).
    pub offsets: [DVec3; NUM_JOINTS],
}

impl Rig {
    /// The rig's bone names in SMPL joint order; `None` for SMPL itself.
    pub fn bones(self) -> Option<&'static [&'static str; NUM_JOINTS]> {
        match self {
            Rig::Smpl => None,
            Rig::Vrm => Some(&VRM_BONES),
            Rig::UnityHumanoid => Some(&UNITY_BONES),
        }
    }

    /// The world the rig's hips rotation and every position are in; `None` for SMPL (any).
    pub fn convention(self) -> Option<Convention> {
        match self {
            Rig::Smpl => None,
            Rig::Vrm => Some(Convention::OpenXr),
            Rig::UnityHumanoid => Some(Convention::Unity),
        }
    }

    /// Each axis's sign in the rig's bone axes against SMPL's: Unity's are mirrored in x (+x the
    /// body's right).
    fn axis_signs(self) -> DVec3 {
        match self {
            Rig::UnityHumanoid => DVec3::new(-1.0, 1.0, 1.0),
            Rig::Smpl | Rig::Vrm => DVec3::ONE,
        }
    }

    /// The rig's T-pose skeleton for a body with these rest joints: each bone's offset from its
    /// parent in the parent's rest axes, SMPL's rest offsets with the limbs laid straight (bone
    /// lengths kept). `None` for SMPL.
    pub fn t_pose_offsets(self, rest: &[DVec3; NUM_JOINTS]) -> Option<[DVec3; NUM_JOINTS]> {
        self.convention()?;
        Some(self.offsets_aligned(rest, &rest_alignment(rest)))
    }

    fn offsets_aligned(
        self,
        rest: &[DVec3; NUM_JOINTS],
        align: &[DQuat; NUM_JOINTS],
    ) -> [DVec3; NUM_JOINTS] {
        let mut offsets = [DVec3::ZERO; NUM_JOINTS];
        for (joint, offset) in offsets.iter_mut().enumerate().skip(1) {
            let parent = SMPL_PARENTS[joint] as usize;
            let straight = align[parent].inverse() * (rest[joint] - rest[parent]);
            *offset = straight * self.axis_signs();
        }
        offsets
    }

    /// The whole posed rig for a skeleton posed from `rest`; `None` for SMPL.
    pub fn pose(self, skeleton: &Skeleton, rest: &[DVec3; NUM_JOINTS]) -> Option<RigPose> {
        let convention = self.convention()?;
        let align = rest_alignment(rest);
        Some(RigPose {
            hips_position: convention.vector_from_model(skeleton.root_position()),
            bones: self.bones_aligned(convention, skeleton, &align),
            offsets: self.offsets_aligned(rest, &align),
        })
    }

    /// Each bone's rotation for a posed skeleton, quaternion (x, y, z, w), w >= 0: relative to
    /// its parent bone's, and for the hips (bone 0) its rotation in the rig's world. `rest` are
    /// the rest joints the skeleton was posed from. `None` for SMPL.
    pub fn bone_rotations(
        self,
        skeleton: &Skeleton,
        rest: &[DVec3; NUM_JOINTS],
    ) -> Option<[DQuat; NUM_JOINTS]> {
        let convention = self.convention()?;
        Some(self.bones_aligned(convention, skeleton, &rest_alignment(rest)))
    }

    fn bones_aligned(
        self,
        convention: Convention,
        skeleton: &Skeleton,
        align: &[DQuat; NUM_JOINTS],
    ) -> [DQuat; NUM_JOINTS] {
        let signs = self.axis_signs();
        // S R S for the mirror S = diag(signs): what a rotation is in the rig's bone axes. The
        // quaternion's vector part is an axial vector, so it becomes det(S) S v (for Unity's x
        // mirror: (x, -y, -z, w)).
        let mirror = |q: DQuat| {
            let v = signs.x * signs.y * signs.z * signs * q.xyz();
            DQuat::from_xyzw(v.x, v.y, v.z, q.w)
        };
        let mut bones = [DQuat::IDENTITY; NUM_JOINTS];
        // The hips: the rig's axes, each a model-world vector, expressed in the rig's world.
        let hips = DMat3::from_quat(quat_from_mat(&skeleton.global[0]) * align[0]);
        let axes = DMat3::from_cols(
            convention.vector_from_model(signs.x * hips.x_axis),
            convention.vector_from_model(signs.y * hips.y_axis),
            convention.vector_from_model(signs.z * hips.z_axis),
        );
        bones[0] = canonical(quat_from_mat(&axes));
        for joint in 1..NUM_JOINTS {
            let parent = SMPL_PARENTS[joint] as usize;
            let local = quat_from_mat(&skeleton.local[joint]);
            let q = align[parent].inverse() * local * align[joint];
            bones[joint] = canonical(mirror(q.normalize()));
        }
        bones
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::names::Named;

    fn t_pose_like_rest() -> [DVec3; NUM_JOINTS] {
        // The open body's rough rest joints (SMPL axes), as in tools/reference/smpl_ref.py.
        let rows = [
            [0.00, 0.00, 0.00],
            [0.06, -0.09, 0.00],
            [-0.06, -0.09, 0.00],
            [0.00, 0.11, -0.02],
            [0.10, -0.47, 0.01],
            [-0.10, -0.47, 0.01],
            [0.00, 0.25, 0.00],
            [0.09, -0.87, -0.03],
            [-0.09, -0.87, -0.03],
            [0.00, 0.30, 0.01],
            [0.11, -0.93, 0.09],
            [-0.11, -0.93, 0.09],
            [0.00, 0.51, -0.02],
            [0.08, 0.42, -0.01],
            [-0.08, 0.42, -0.01],
            [0.00, 0.60, 0.03],
            [0.17, 0.45, -0.02],
            [-0.17, 0.45, -0.02],
            [0.43, 0.43, -0.04],
            [-0.43, 0.43, -0.04],
            [0.68, 0.44, -0.04],
            [-0.68, 0.44, -0.04],
        ];
        rows.map(|[x, y, z]| DVec3::new(x, y, z))
    }

    #[test]
    fn names_and_tables_agree() {
        assert_eq!(Rig::choices(), r#""smpl", "vrm", "unity-humanoid""#);
        for (vrm, unity) in VRM_BONES.iter().zip(UNITY_BONES) {
            // Unity's names are VRM's with a capital first letter.
            let mut capital = vrm[..1].to_uppercase();
            capital.push_str(&vrm[1..]);
            assert_eq!(capital, unity);
        }
        for (joint, rule) in REST_RULES.iter().enumerate() {
            match *rule {
                RestRule::Aim { child, .. } => assert_eq!(SMPL_PARENTS[child] as usize, joint),
                RestRule::Follow(of) => assert!(of < joint),
                RestRule::Keep => {}
            }
        }
    }

    #[test]
    fn alignment_straightens_limbs_and_keeps_the_rest() {
        let rest = t_pose_like_rest();
        let align = rest_alignment(&rest);
        for (joint, rule) in REST_RULES.iter().enumerate() {
            if let RestRule::Aim { child, toward } = *rule {
                let smpl = (rest[child] - rest[joint]).normalize();
                assert!(
                    (align[joint] * toward - smpl).length() < 1e-12,
                    "joint {joint}"
                );
            }
        }
        assert_eq!(align[0], DQuat::IDENTITY);
        assert_eq!(align[20], align[18]);
        // SMPL's rest legs spread a few degrees; its collar bones rise steeply.
        let degrees = |q: DQuat| q.angle_between(DQuat::IDENTITY).to_degrees();
        assert!(
            (3.0..10.0).contains(&degrees(align[1])),
            "{}",
            degrees(align[1])
        );
        assert!(
            (10.0..25.0).contains(&degrees(align[13])),
            "{}",
            degrees(align[13])
        );
    }

    #[test]
    fn smpl_has_no_bones() {
        let rest = t_pose_like_rest();
        let skeleton = Skeleton::from_local([DMat3::IDENTITY; NUM_JOINTS], &rest);
        assert!(Rig::Smpl.bone_rotations(&skeleton, &rest).is_none());
        assert!(Rig::Smpl.bones().is_none() && Rig::Smpl.convention().is_none());
    }
}

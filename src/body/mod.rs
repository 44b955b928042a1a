//! Body models: the SMPL kinematic tree of the first 22 joints with rest joints linear in
//! shape, J(beta) = J0 + S beta, loaded from a user's SMPL-H `model.npz` or the project's open
//! body file (format in docs/body-models.md).

mod open_body;
mod smplh;
#[cfg(test)]
mod tests;

use std::path::{Path, PathBuf};

use glam::DVec3;

use crate::npy::{NpyError, Npz};

pub use open_body::OPEN_BODY_FORMAT;

/// Body joints the network predicts: SMPL's first 22 (no hands).
pub const NUM_JOINTS: usize = 22;
/// Shape coefficients the network predicts.
pub const NUM_BETAS: usize = 16;
/// Largest |beta| a client may fix. Betas are in shape standard deviations, and bodies lie
/// within a few; at 1e20 the joints land 1e18 m away.
pub const MAX_ABS_BETA: f32 = 10.0;
/// The joint the official evaluation anchors to the measured head position.
pub const HEAD_JOINT: usize = 15;

/// SMPL joint names in model order.
pub const JOINT_NAMES: [&str; NUM_JOINTS] = [
    "pelvis",
    "l_hip",
    "r_hip",
    "spine1",
    "l_knee",
    "r_knee",
    "spine2",
    "l_ankle",
    "r_ankle",
    "spine3",
    "l_foot",
    "r_foot",
    "neck",
    "l_collar",
    "r_collar",
    "head",
    "l_shoulder",
    "r_shoulder",
    "l_elbow",
    "r_elbow",
    "l_wrist",
    "r_wrist",
];

/// Parent of each joint in SMPL's tree (-1 for the root); every parent precedes its child.
pub const SMPL_PARENTS: [i64; NUM_JOINTS] = [
    -1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19,
];

/// Rest-pose joints as an affine function of shape: `J(beta) = J0 + sum_k beta_k S_k`.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyModel {
    joints_template: [DVec3; NUM_JOINTS],
    joint_shapedirs: [[DVec3; NUM_BETAS]; NUM_JOINTS],
    provenance: Option<String>,
}

#[derive(Debug, thiserror::Error)]
pub enum BodyModelError {
    #[error(transparent)]
    Npy(#[from] NpyError),
    /// A content problem found in a file; `problem` never is another `InFile`.
    #[error("{}: {problem}", .path.display())]
    InFile {
        path: PathBuf,
        problem: Box<BodyModelError>,
    },
    #[error(
        "not a body model: keys [{found}]; expected an SMPL-H model (v_template, shapedirs, \
         J_regressor, kintree_table) or an open body file (format, parents, joints_template, \
         joint_shapedirs)"
    )]
    UnrecognisedKeys { found: String },
    #[error("`{key}` has shape {actual:?}, expected {expected}")]
    Shape {
        key: &'static str,
        expected: String,
        actual: Vec<usize>,
    },
    #[error("`format` is {found:?}; this build reads {:?}", OPEN_BODY_FORMAT)]
    Format { found: String },
    #[error("`{key}` is not a UTF-8 string")]
    NotUtf8 { key: &'static str },
    #[error("`{key}`: joint {joint} has parent {parent}; a parent must be an earlier joint")]
    ParentOrder {
        key: &'static str,
        joint: usize,
        parent: i64,
    },
    #[error("`{key}`: joint {joint} ({name}) has parent {found}, SMPL's tree has {expected}")]
    Tree {
        key: &'static str,
        joint: usize,
        name: &'static str,
        found: i64,
        expected: i64,
    },
    #[error("`{key}` holds a non-finite value at flat index {index}")]
    NonFinite { key: &'static str, index: usize },
}

impl BodyModelError {
    /// Attaches the file to content problems; npy errors already name it.
    fn in_file(self, path: &Path) -> Self {
        match self {
            Self::Npy(_) | Self::InFile { .. } => self,
            problem => Self::InFile {
                path: path.to_path_buf(),
                problem: Box::new(problem),
            },
        }
    }

    /// The content problem, looking through the file context.
    pub fn problem(&self) -> &BodyModelError {
        match self {
            Self::InFile { problem, .. } => problem,
            other => other,
        }
    }
}

impl BodyModel {
    /// A body from its rest joints and per-beta joint displacements (`joint_shapedirs[j][k]`
    /// moves joint j per unit of beta k). Fails on non-finite values.
    pub fn new(
        joints_template: [DVec3; NUM_JOINTS],
        joint_shapedirs: [[DVec3; NUM_BETAS]; NUM_JOINTS],
        provenance: Option<String>,
    ) -> Result<Self, BodyModelError> {
        let template = joints_template.iter().flat_map(|v| v.to_array());
        check_finite("joints_template", template)?;
        let dirs = joint_shapedirs.iter().flatten().flat_map(|v| v.to_array());
        check_finite("joint_shapedirs", dirs)?;
        Ok(Self {
            joints_template,
            joint_shapedirs,
            provenance,
        })
    }

    /// Loads either format, chosen by the keys the archive holds.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, BodyModelError> {
        Self::from_either(&mut Npz::open(path)?)
    }

    /// `load` for an archive held in memory (e.g. embedded in the binary); `label` names it in
    /// error messages where a path would.
    pub fn from_npz_bytes(bytes: &[u8], label: &str) -> Result<Self, BodyModelError> {
        Self::from_either(&mut Npz::from_bytes(bytes, label)?)
    }

    /// Loads a SMPL-H (or SMPL) `model.npz` as human_body_prior reads it: J0 and S are the
    /// joint regressor applied to the template and to the shape directions. Files with fewer
    /// than 16 shape directions get zero directions for the missing betas (those betas then
    /// have no effect); extra directions are ignored, as with `num_betas = 16`.
    pub fn from_smplh_npz(path: impl AsRef<Path>) -> Result<Self, BodyModelError> {
        let mut npz = Npz::open(path)?;
        smplh::read(&mut npz).map_err(|e| e.in_file(npz.path()))
    }

    fn from_either(npz: &mut Npz) -> Result<Self, BodyModelError> {
        let read = if npz.contains("format") || npz.contains("joint_shapedirs") {
            open_body::read(npz)
        } else if npz.contains("v_template") || npz.contains("J_regressor") {
            smplh::read(npz)
        } else {
            let found = npz.names().join(", ");
            Err(BodyModelError::UnrecognisedKeys { found })
        };
        read.map_err(|e| e.in_file(npz.path()))
    }

    /// Writes this body as an open body file.
    pub fn write_open_body_npz(&self, path: impl AsRef<Path>) -> Result<(), BodyModelError> {
        open_body::write(self, path.as_ref())
    }

    /// Rest-pose joints for a shape.
    pub fn rest_joints<T: Copy + Into<f64>>(&self, betas: &[T; NUM_BETAS]) -> [DVec3; NUM_JOINTS] {
        let mut joints = self.joints_template;
        for (joint, dirs) in joints.iter_mut().zip(&self.joint_shapedirs) {
            for (&beta, dir) in betas.iter().zip(dirs) {
                let beta: f64 = beta.into();
                *joint += beta * *dir;
            }
        }
        joints
    }

    /// J0: the rest joints at beta = 0.
    pub fn joints_template(&self) -> &[DVec3; NUM_JOINTS] {
        &self.joints_template
    }

    /// S: `joint_shapedirs()[j][k]` is joint j's displacement per unit of beta k.
    pub fn joint_shapedirs(&self) -> &[[DVec3; NUM_BETAS]; NUM_JOINTS] {
        &self.joint_shapedirs
    }

    /// Where the body came from, as recorded in an open body file.
    /// sha256 (hex) of what the kinematics uses (template joints and joint shape directions,
    /// as little-endian f64): equal exactly when two body models pose every joint alike.
    pub fn sha256(&self) -> String {
        use sha2::Digest as _;
        let mut hash = sha2::Sha256::new();
        for (joint, dirs) in self.joints_template.iter().zip(&self.joint_shapedirs) {
            for v in std::iter::once(joint).chain(dirs) {
                for x in v.to_array() {
                    hash.update(x.to_le_bytes());
                }
            }
        }
        hex::encode(hash.finalize())
    }

    pub fn provenance(&self) -> Option<&str> {
        self.provenance.as_deref()
    }
}

/// Checks that `parents` (the first 22 entries of a parent list) is SMPL's tree. The root's
/// entry is not a joint index: -1, or a huge unsigned value in SMPL-H files.
fn check_tree(
    key: &'static str,
    parents: &[i64],
    num_joints_in_file: usize,
) -> Result<(), BodyModelError> {
    let is_joint = |p: i64| p >= 0 && (p as u64) < num_joints_in_file as u64;
    if is_joint(parents[0]) {
        let expected = SMPL_PARENTS[0];
        return Err(BodyModelError::Tree {
            key,
            joint: 0,
            name: JOINT_NAMES[0],
            found: parents[0],
            expected,
        });
    }
    for (joint, &parent) in parents.iter().enumerate().take(NUM_JOINTS).skip(1) {
        if !(0..joint as i64).contains(&parent) {
            return Err(BodyModelError::ParentOrder { key, joint, parent });
        }
        if parent != SMPL_PARENTS[joint] {
            let expected = SMPL_PARENTS[joint];
            return Err(BodyModelError::Tree {
                key,
                joint,
                name: JOINT_NAMES[joint],
                found: parent,
                expected,
            });
        }
    }
    Ok(())
}

fn check_shape(
    key: &'static str,
    actual: &[usize],
    expected: &[Option<usize>],
) -> Result<(), BodyModelError> {
    let matches = actual.len() == expected.len()
        && actual
            .iter()
            .zip(expected)
            .all(|(a, e)| e.is_none_or(|e| e == *a));
    if matches {
        return Ok(());
    }
    let dims: Vec<String> = expected
        .iter()
        .map(|e| e.map_or("*".to_string(), |v| v.to_string()))
        .collect();
    Err(BodyModelError::Shape {
        key,
        expected: format!("[{}]", dims.join(", ")),
        actual: actual.to_vec(),
    })
}

fn check_finite(
    key: &'static str,
    values: impl IntoIterator<Item = f64>,
) -> Result<(), BodyModelError> {
    match values.into_iter().position(|v| !v.is_finite()) {
        Some(index) => Err(BodyModelError::NonFinite { key, index }),
        None => Ok(()),
    }
}

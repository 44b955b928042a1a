//! The project's open body file: a plain `.npz` holding only the 22-joint tree, J0 and S, so a
//! body can be shipped without SMPL's licensed mesh (format described in docs/body-models.md).

use std::path::Path;

use glam::DVec3;

use super::{
    check_finite, check_shape, check_tree, BodyModel, BodyModelError, NUM_BETAS, NUM_JOINTS,
    SMPL_PARENTS,
};
use crate::npy::{Npz, NpzOut};

/// Value of the `format` key (UTF-8 bytes in a uint8 array) this build reads and writes.
pub const OPEN_BODY_FORMAT: &str = "hmdposer-body/1";

pub(super) fn read(npz: &mut Npz) -> Result<BodyModel, BodyModelError> {
    let format = read_string(npz, "format")?;
    if format != OPEN_BODY_FORMAT {
        return Err(BodyModelError::Format { found: format });
    }

    let parents = npz.read::<i64>("parents")?;
    check_shape("parents", &parents.shape, &[Some(NUM_JOINTS)])?;
    check_tree("parents", &parents.data, NUM_JOINTS)?;

    let template = npz.read::<f64>("joints_template")?;
    check_shape(
        "joints_template",
        &template.shape,
        &[Some(NUM_JOINTS), Some(3)],
    )?;
    check_finite("joints_template", template.data.iter().copied())?;

    let dirs = npz.read::<f64>("joint_shapedirs")?;
    check_shape(
        "joint_shapedirs",
        &dirs.shape,
        &[Some(NUM_JOINTS), Some(3), Some(NUM_BETAS)],
    )?;
    check_finite("joint_shapedirs", dirs.data.iter().copied())?;

    let provenance = if npz.contains("provenance") {
        Some(read_string(npz, "provenance")?)
    } else {
        None
    };

    let mut joints_template = [DVec3::ZERO; NUM_JOINTS];
    let mut joint_shapedirs = [[DVec3::ZERO; NUM_BETAS]; NUM_JOINTS];
    for j in 0..NUM_JOINTS {
        joints_template[j] = DVec3::from_slice(&template.data[j * 3..j * 3 + 3]);
        let d = &dirs.data[j * 3 * NUM_BETAS..(j + 1) * 3 * NUM_BETAS];
        for (k, dir) in joint_shapedirs[j].iter_mut().enumerate() {
            *dir = DVec3::new(d[k], d[NUM_BETAS + k], d[2 * NUM_BETAS + k]);
        }
    }
    BodyModel::new(joints_template, joint_shapedirs, provenance)
}

pub(super) fn write(body: &BodyModel, path: &Path) -> Result<(), BodyModelError> {
    let template: Vec<f64> = body
        .joints_template
        .iter()
        .flat_map(|v| v.to_array())
        .collect();
    let mut dirs = Vec::with_capacity(NUM_JOINTS * 3 * NUM_BETAS);
    for joint_dirs in &body.joint_shapedirs {
        for axis in 0..3 {
            dirs.extend(joint_dirs.iter().map(|d| d[axis]));
        }
    }
    let mut out = NpzOut::create(path)?;
    out.add(
        "format",
        &[OPEN_BODY_FORMAT.len()],
        OPEN_BODY_FORMAT.as_bytes(),
    )?;
    out.add("parents", &[NUM_JOINTS], &SMPL_PARENTS)?;
    out.add("joints_template", &[NUM_JOINTS, 3], &template)?;
    out.add("joint_shapedirs", &[NUM_JOINTS, 3, NUM_BETAS], &dirs)?;
    if let Some(provenance) = &body.provenance {
        out.add("provenance", &[provenance.len()], provenance.as_bytes())?;
    }
    out.finish().map_err(BodyModelError::from)
}

/// Strings travel as uint8 arrays of UTF-8 bytes: numpy's own string dtypes would need
/// per-dtype decoding and pickled objects are off limits.
fn read_string(npz: &mut Npz, key: &'static str) -> Result<String, BodyModelError> {
    let bytes = npz.read::<i64>(key)?;
    check_shape(key, &bytes.shape, &[None])?;
    let bytes: Option<Vec<u8>> = bytes.data.iter().map(|&b| u8::try_from(b).ok()).collect();
    bytes
        .and_then(|b| String::from_utf8(b).ok())
        .ok_or(BodyModelError::NotUtf8 { key })
}

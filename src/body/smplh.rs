//! Reading a SMPL-H / SMPL `model.npz` (human_body_prior and AMASS layout) down to the 22-joint
//! body: only the template, shape directions, dense joint regressor and kinematic tree are used.

use glam::DVec3;

use super::{
    check_finite, check_shape, check_tree, BodyModel, BodyModelError, NUM_BETAS, NUM_JOINTS,
};
use crate::npy::Npz;

pub(super) fn read(npz: &mut Npz) -> Result<BodyModel, BodyModelError> {
    let v_template = npz.read::<f64>("v_template")?;
    check_shape("v_template", &v_template.shape, &[None, Some(3)])?;
    let num_vertices = v_template.shape[0];

    let shapedirs = npz.read::<f64>("shapedirs")?;
    check_shape(
        "shapedirs",
        &shapedirs.shape,
        &[Some(num_vertices), Some(3), None],
    )?;
    let num_dirs = shapedirs.shape[2];

    let regressor = npz.read::<f64>("J_regressor")?;
    check_shape("J_regressor", &regressor.shape, &[None, Some(num_vertices)])?;
    let num_joints = regressor.shape[0];
    if num_joints < NUM_JOINTS {
        return Err(BodyModelError::Shape {
            key: "J_regressor",
            expected: format!("[>= {NUM_JOINTS}, {num_vertices}]"),
            actual: regressor.shape.clone(),
        });
    }

    let kintree = npz.read::<i64>("kintree_table")?;
    check_shape(
        "kintree_table",
        &kintree.shape,
        &[Some(2), Some(num_joints)],
    )?;
    check_tree("kintree_table", &kintree.data[..NUM_JOINTS], num_joints)?;

    check_finite("v_template", v_template.data.iter().copied())?;
    check_finite("shapedirs", shapedirs.data.iter().copied())?;
    let body_rows = &regressor.data[..NUM_JOINTS * num_vertices];
    check_finite("J_regressor", body_rows.iter().copied())?;

    let mut joints_template = [DVec3::ZERO; NUM_JOINTS];
    let mut joint_shapedirs = [[DVec3::ZERO; NUM_BETAS]; NUM_JOINTS];
    let used_dirs = num_dirs.min(NUM_BETAS);
    for (j, weights) in body_rows.chunks_exact(num_vertices).enumerate() {
        for (v, &w) in weights.iter().enumerate() {
            if w == 0.0 {
                continue; // real regressors are sparse: most weights are exactly zero
            }
            let p = &v_template.data[v * 3..v * 3 + 3];
            joints_template[j] += w * DVec3::new(p[0], p[1], p[2]);
            let dirs = &shapedirs.data[v * 3 * num_dirs..(v + 1) * 3 * num_dirs];
            for (k, dir) in joint_shapedirs[j].iter_mut().enumerate().take(used_dirs) {
                *dir += w * DVec3::new(dirs[k], dirs[num_dirs + k], dirs[2 * num_dirs + k]);
            }
        }
    }
    BodyModel::new(joints_template, joint_shapedirs, None)
}

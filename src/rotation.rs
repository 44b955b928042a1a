//! Rotation representations shared by features and kinematics: the official 6D form (first two
//! matrix columns, column 0 first), Gram-Schmidt back to a matrix, and quaternion helpers.
//! Everything is f64; the model boundary converts to f32.

use glam::{DMat3, DQuat, DVec3};

/// 6D of the identity rotation: columns (1,0,0) and (0,1,0).
pub const IDENTITY_6D: [f64; 6] = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0];

/// The official `matrot2sixd`: `[m[:,0], m[:,1]]`, i.e. the first two columns, in that order.
pub fn mat_to_6d(m: &DMat3) -> [f64; 6] {
    let (a, b) = (m.x_axis, m.y_axis);
    [a.x, a.y, a.z, b.x, b.y, b.z]
}

/// Gram-Schmidt from 6D to a rotation matrix, as the official `bgs`: normalise the first
/// column, remove its component from the second and normalise, third = first x second.
///
/// The official `sixd2matrot` skips the orthonormalisation; for network output (never exactly
/// orthonormal) Gram-Schmidt is the only choice that yields a rotation, so kinematics uses it.
/// A degenerate input (zero or parallel columns) falls back to the identity rather than NaN.
pub fn sixd_to_mat(d: &[f64; 6]) -> DMat3 {
    let a1 = DVec3::new(d[0], d[1], d[2]);
    let a2 = DVec3::new(d[3], d[4], d[5]);
    let Some(b1) = a1.try_normalize() else { return DMat3::IDENTITY };
    let Some(b2) = (a2 - b1.dot(a2) * b1).try_normalize() else { return DMat3::IDENTITY };
    DMat3::from_cols(b1, b2, b1.cross(b2))
}

/// `sixd_to_mat` for f32 network output.
pub fn sixd_to_mat_f32(d: &[f32]) -> DMat3 {
    debug_assert!(d.len() >= 6);
    sixd_to_mat(&[d[0] as f64, d[1] as f64, d[2] as f64, d[3] as f64, d[4] as f64, d[5] as f64])
}

/// Unit quaternion of a rotation matrix, with non-negative w so equal rotations compare equal.
pub fn quat_from_mat(m: &DMat3) -> DQuat {
    canonical(DQuat::from_mat3(m).normalize())
}

/// The same rotation with w >= 0 (q and -q are one rotation).
pub fn canonical(q: DQuat) -> DQuat {
    if q.w < 0.0 {
        -q
    } else {
        q
    }
}

/// Angle in radians of the rotation taking `a` to `b`.
pub fn angle_between(a: &DMat3, b: &DMat3) -> f64 {
    let r = a.transpose() * *b;
    let c = ((r.x_axis.x + r.y_axis.y + r.z_axis.z - 1.0) * 0.5).clamp(-1.0, 1.0);
    c.acos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sixd_round_trips_a_rotation() {
        let m = DMat3::from_quat(DQuat::from_euler(glam::EulerRot::ZYX, 0.3, -1.1, 2.0));
        let back = sixd_to_mat(&mat_to_6d(&m));
        assert!(angle_between(&m, &back) < 1e-12);
        assert_eq!(mat_to_6d(&DMat3::IDENTITY), IDENTITY_6D);
    }

    #[test]
    fn gram_schmidt_orthonormalises_and_survives_degenerate_input() {
        let m = sixd_to_mat(&[2.0, 0.1, 0.0, 0.5, 3.0, 0.2]);
        assert!((m.determinant() - 1.0).abs() < 1e-12);
        assert!((m.x_axis - DVec3::X).length() < 0.06);
        assert_eq!(sixd_to_mat(&[0.0; 6]), DMat3::IDENTITY);
        assert_eq!(sixd_to_mat(&[1.0, 0.0, 0.0, 2.0, 0.0, 0.0]), DMat3::IDENTITY);
    }

    #[test]
    fn quaternions_are_canonical() {
        let q = quat_from_mat(&DMat3::from_rotation_y(3.0));
        assert!(q.w >= 0.0);
        assert!((q.length() - 1.0).abs() < 1e-12);
    }
}

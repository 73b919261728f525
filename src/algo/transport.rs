//! Compliance matrices moved between points and axes, and the centre of compliance.
//!
//! A 6x6 compliance C maps a wrench (f, m), the moment about the reference point, to the
//! small motion (dx, dtheta) of that point. Moving the reference point from O to P = O + r
//! (same axes): C_P = T C_O T^T with `T = [[I, -[r]], [0, I]]`, `[r]` the cross-product
//! matrix; the motion of P is dx + dtheta x r, and the wrench's moment about O is r x f + m.
//! Changing axes with R (old-axis components to new-axis components):
//! diag(R, R) C diag(R, R)^T.

use nalgebra::{Matrix3, Matrix6, Rotation3, Vector3};

/// The cross-product matrix `[r]`: `[r] v = r x v`.
pub fn cross_matrix(r: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -r.z, r.y, r.z, 0.0, -r.x, -r.y, r.x, 0.0)
}

/// `C` about the point `r` away from its reference point (same axes).
pub fn move_compliance(c: &Matrix6<f64>, r: &Vector3<f64>) -> Matrix6<f64> {
    let mut t = Matrix6::identity();
    t.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-cross_matrix(r)));
    t * c * t.transpose()
}

/// `C` in new axes, `rotation` taking old-axis components to new-axis ones.
pub fn rotate_compliance(c: &Matrix6<f64>, rotation: &Rotation3<f64>) -> Matrix6<f64> {
    let mut big = Matrix6::zeros();
    big.fixed_view_mut::<3, 3>(0, 0).copy_from(rotation.matrix());
    big.fixed_view_mut::<3, 3>(3, 3).copy_from(rotation.matrix());
    big * c * big.transpose()
}

/// The stiffness `K` (the inverse of a compliance) about the point `r` away: T^-T K T^-1.
pub fn move_stiffness(k: &Matrix6<f64>, r: &Vector3<f64>) -> Matrix6<f64> {
    let mut tinv = Matrix6::identity();
    tinv.fixed_view_mut::<3, 3>(0, 3).copy_from(&cross_matrix(r));
    tinv.transpose() * k * tinv
}

/// Below this ratio of the rotation block's largest eigenvalue, C has no centre: the
/// rotation block is singular in two directions.
pub const CENTRE_RTOL: f64 = 1e-9;

/// The centre of compliance: the offset r from the reference point (same axes) at which
/// C's coupling block (translation under a moment) is symmetric, and that block there.
///
/// The block at r is `B - [r] D` (B the coupling, D the rotation block), and for symmetric D
/// `[r] D + D [r] = [(tr(D) I - D) r]`, so the skew part vanishes where
/// `(tr(D) I - D) r = axial(B - B^T)`. `tr(D) I - D` has eigenvalues `d2 + d3, d1 + d3,
/// d1 + d2`: invertible exactly when D has rank 2 or more. None otherwise.
pub fn centre_of_compliance(c: &Matrix6<f64>) -> Option<(Vector3<f64>, Matrix3<f64>)> {
    let b: Matrix3<f64> = c.fixed_view::<3, 3>(0, 3).into_owned();
    let d: Matrix3<f64> = c.fixed_view::<3, 3>(3, 3).into_owned();
    let eig = d.symmetric_eigenvalues();
    let mut sorted = [eig[0], eig[1], eig[2]];
    sorted.sort_by(f64::total_cmp);
    let floor = CENTRE_RTOL * sorted[2].abs().max(f64::MIN_POSITIVE);
    if sorted[1].is_nan() || sorted[1] <= floor {
        return None;
    }
    let skew = b - b.transpose();
    let axial = Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]);
    let m = Matrix3::identity() * d.trace() - d;
    let r = m.try_inverse()? * axial;
    Some((r, b - cross_matrix(&r) * d))
}

/// The planar centre: the point (x, y) from the reference point where the coupling of a
/// compliance in (fx, fy, mz) vanishes, `b - d (y, -x) = 0`; None where d = 0.
pub fn planar_centre(c: &Matrix3<f64>) -> Option<[f64; 2]> {
    let d = c[(2, 2)];
    if d.is_nan() || d.abs() <= CENTRE_RTOL * c.abs().max() {
        return None;
    }
    Some([-c[(1, 2)] / d, c[(0, 2)] / d])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Matrix6<f64> {
        // A symmetric positive definite matrix with every block non-zero.
        let a = Matrix6::from_fn(|i, j| ((i * 7 + j * 3) % 5) as f64 * 0.1 + if i == j { 1.0 } else { 0.0 });
        a * a.transpose()
    }

    #[test]
    fn moving_there_and_back_is_the_identity() {
        let c = sample();
        let r = Vector3::new(0.3, -0.2, 0.5);
        let back = move_compliance(&move_compliance(&c, &r), &(-r));
        assert!((back - c).abs().max() < 1e-12);
        // Stiffness moves as the inverse does.
        let k = c.try_inverse().unwrap();
        let kp = move_stiffness(&k, &r);
        let cp = move_compliance(&c, &r);
        assert!((kp * cp - Matrix6::identity()).abs().max() < 1e-9);
    }

    /// By hand: a pure rotational compliance d about z at O, seen from P = O + (1, 0, 0): a
    /// moment m_z turns the body by d m_z about z, which moves P by d m_z (z x (1, 0, 0)) =
    /// (0, d m_z, 0); a force f_y at P is the moment 1 * f_y about O, so P moves d f_y along y.
    #[test]
    fn a_rotation_seen_from_a_lever_arm_by_hand() {
        let d = 0.01;
        let mut c = Matrix6::zeros();
        c[(5, 5)] = d;
        let p = move_compliance(&c, &Vector3::new(1.0, 0.0, 0.0));
        assert!((p[(1, 5)] - d).abs() < 1e-15 && (p[(5, 1)] - d).abs() < 1e-15);
        assert!((p[(1, 1)] - d).abs() < 1e-15 && (p[(5, 5)] - d).abs() < 1e-15);
        assert!(p[(0, 0)].abs() < 1e-15);
    }

    #[test]
    fn the_centre_moves_with_the_reference_point() {
        let c = sample();
        let (r, coupling) = centre_of_compliance(&c).unwrap();
        assert!((coupling - coupling.transpose()).abs().max() < 1e-12);
        // At the centre the coupling is symmetric: C moved there gives the same block.
        let there = move_compliance(&c, &r);
        let block: Matrix3<f64> = there.fixed_view::<3, 3>(0, 3).into_owned();
        assert!((block - coupling).abs().max() < 1e-12);
        // From a point s away, the centre is r - s.
        let s = Vector3::new(-0.4, 0.7, 0.1);
        let (r2, _) = centre_of_compliance(&move_compliance(&c, &s)).unwrap();
        assert!((r2 - (r - s)).norm() < 1e-10);
        // No rotational compliance but about one axis: no centre.
        let mut one = Matrix6::zeros();
        one[(0, 0)] = 1.0;
        one[(5, 5)] = 1.0;
        assert!(centre_of_compliance(&one).is_none());
    }

    #[test]
    fn rotating_axes_keeps_the_eigenvalues_of_each_block() {
        let c = sample();
        let rot = Rotation3::from_euler_angles(0.3, -0.5, 1.1);
        let d = rotate_compliance(&c, &rot);
        let back = rotate_compliance(&d, &rot.inverse());
        assert!((back - c).abs().max() < 1e-12);
        let b0: Matrix3<f64> = c.fixed_view::<3, 3>(0, 0).into_owned();
        let b1: Matrix3<f64> = d.fixed_view::<3, 3>(0, 0).into_owned();
        assert!((b0.trace() - b1.trace()).abs() < 1e-12);
    }
}

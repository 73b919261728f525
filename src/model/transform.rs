//! Elementary rigid transforms used by the loaders (DH factors, roll-pitch-yaw) and the
//! inverse map from a rotation back to roll-pitch-yaw.

use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3};
use std::f64::consts::PI;

/// Rotation about x by `angle` radians.
pub fn rot_x(angle: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::identity(),
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), angle),
    )
}

/// Rotation about z by `angle` radians.
pub fn rot_z(angle: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::identity(),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), angle),
    )
}

/// Translation along x.
pub fn trans_x(dist: f64) -> Isometry3<f64> {
    Isometry3::translation(dist, 0.0, 0.0)
}

/// Translation along z.
pub fn trans_z(dist: f64) -> Isometry3<f64> {
    Isometry3::translation(0.0, 0.0, dist)
}

/// `R = Rz(yaw) Ry(pitch) Rx(roll)`, angles in radians: the schema's rpy convention
/// (also URDF's).
pub fn rotation_from_rpy(roll: f64, pitch: f64, yaw: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), pitch)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), roll)
}

/// A placement from a translation and roll-pitch-yaw angles in radians.
pub fn placement(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(xyz[0], xyz[1], xyz[2]),
        rotation_from_rpy(rpy[0], rpy[1], rpy[2]),
    )
}

/// Roll, pitch, yaw (radians) of a rotation, inverse of [`rotation_from_rpy`]; pitch is in
/// [-pi/2, pi/2]. At pitch = +-90 deg only roll - yaw (or roll + yaw) is defined; roll is then 0.
pub fn rpy_from_rotation(r: &UnitQuaternion<f64>) -> [f64; 3] {
    let m: Rotation3<f64> = r.to_rotation_matrix();
    let m = m.matrix();
    // atan2 keeps full precision near +-90 deg, where asin(-m20) would lose half the digits.
    let pitch = (-m[(2, 0)]).atan2(m[(0, 0)].hypot(m[(1, 0)]));
    if m[(0, 0)].hypot(m[(1, 0)]) < 1e-12 {
        // Gimbal lock: put the whole rotation about z into yaw.
        let yaw = (-m[(0, 1)]).atan2(m[(1, 1)]);
        [0.0, pitch, yaw]
    } else {
        let roll = m[(2, 1)].atan2(m[(2, 2)]);
        let yaw = m[(1, 0)].atan2(m[(0, 0)]);
        [roll, pitch, yaw]
    }
}

/// An angle in (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    // Most angles are in range already, and are returned as they are (the remainder would
    // round a negative one).
    if a > -PI && a <= PI {
        return a;
    }
    // Within a turn more, one turn added or taken away is exact (Sterbenz) and is the
    // remainder's own result, without the division: IK compares many such differences.
    let turn = 2.0 * PI;
    if a > PI && a < 2.0 * turn {
        let r = a - turn;
        if r <= PI {
            return r;
        }
    }
    if a > -turn && a <= -PI {
        return a + turn;
    }
    let w = a.rem_euclid(2.0 * PI);
    if w > PI {
        w - 2.0 * PI
    } else {
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    /// The short cuts give the remainder's bits: angles over five turns, near the ends of
    /// each range and at random.
    #[test]
    fn wrapping_gives_the_remainders_bits() {
        let by_remainder = |a: f64| {
            let w = a.rem_euclid(2.0 * PI);
            if w > PI {
                w - 2.0 * PI
            } else {
                w
            }
        };
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut angles: Vec<f64> = Vec::new();
        for k in -5..=5 {
            let edge = k as f64 * PI;
            for d in [-1e-12, -f64::EPSILON, 0.0, f64::EPSILON, 1e-12] {
                angles.push(edge + d);
                angles.push(f64::from_bits((edge + d).to_bits().wrapping_add(1)));
            }
        }
        for _ in 0..200_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            angles.push(((x >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 10.0 * PI);
        }
        for a in angles {
            if a > -PI && a <= PI {
                continue;
            }
            assert_eq!(wrap_angle(a).to_bits(), by_remainder(a).to_bits(), "{a:e}");
        }
    }

    #[test]
    fn angles_wrap_into_half_open_interval() {
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(0.5) - 0.5).abs() < 1e-15);
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn rpy_is_z_then_y_then_x_product() {
        // Hand-built Rz(yaw) Ry(pitch) Rx(roll) from the textbook matrices.
        let (r, p, y) = (0.3_f64, -0.7_f64, 1.9_f64);
        let rx = nalgebra::Matrix3::new(1.0, 0.0, 0.0, 0.0, r.cos(), -r.sin(), 0.0, r.sin(), r.cos());
        let ry = nalgebra::Matrix3::new(p.cos(), 0.0, p.sin(), 0.0, 1.0, 0.0, -p.sin(), 0.0, p.cos());
        let rz = nalgebra::Matrix3::new(y.cos(), -y.sin(), 0.0, y.sin(), y.cos(), 0.0, 0.0, 0.0, 1.0);
        let want = rz * ry * rx;
        let got = rotation_from_rpy(r, p, y).to_rotation_matrix().into_inner();
        assert!((want - got).abs().max() < 1e-14);
        let back = rpy_from_rotation(&rotation_from_rpy(r, p, y));
        assert!(close(back[0], r) && close(back[1], p) && close(back[2], y));
    }

    #[test]
    fn rpy_at_gimbal_lock_keeps_the_rotation() {
        let q = rotation_from_rpy(0.4, FRAC_PI_2, 0.1);
        let [r, p, y] = rpy_from_rotation(&q);
        assert!(close(p, FRAC_PI_2));
        assert!(rotation_from_rpy(r, p, y).angle_to(&q) < 1e-9);
    }

    #[test]
    fn elementary_transforms_move_points_as_expected() {
        let p = nalgebra::Point3::new(1.0, 0.0, 0.0);
        let moved = rot_z(FRAC_PI_2) * trans_x(2.0) * p;
        assert!(close(moved.x, 0.0) && close(moved.y, 3.0));
        let moved = rot_x(FRAC_PI_2) * trans_z(1.0) * p;
        assert!(close(moved.y, -1.0) && close(moved.z, 0.0) && close(moved.x, 1.0));
    }
}

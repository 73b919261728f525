//! The rotation subproblems that inverse kinematics by decomposition reduces to (Paden and
//! Kahan; in the forms of Elias and Wen's IK-Geo): each asks for the angle, or the two
//! angles, of rotations about known axes that bring known vectors to a condition, and each
//! has a closed form with at most two answers. Axes are unit vectors through the origin;
//! a point is handled by subtracting a point of its axis first.

use nalgebra::{Rotation3, Unit, Vector3};

/// How far a condition may be missed by rounding and still count as met: in the units of
/// the vectors compared (metres, or unit vectors' components).
const SLACK: f64 = 1e-9;

/// The rotation by `theta` about the unit axis `k`.
pub(crate) fn rot(k: &Vector3<f64>, theta: f64) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Unit::new_unchecked(*k), theta)
}

/// Subproblem 1: the angle about `k` that turns `p` onto `q` (their components across `k`
/// aligned; least squares when they are not exactly reachable). None when `p` lies along `k`
/// (every angle does it: a singular family).
pub(crate) fn turn_onto(k: &Vector3<f64>, p: &Vector3<f64>, q: &Vector3<f64>) -> Option<f64> {
    let pp = p - k * k.dot(p);
    let qp = q - k * k.dot(q);
    if pp.norm() < SLACK || qp.norm() < SLACK {
        return None;
    }
    Some(f64::atan2(k.dot(&pp.cross(&qp)), pp.dot(&qp)))
}

/// The answers of a subproblem with at most two: none, one (where the two meet, or a
/// family's representative), or two.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Angles {
    pub(crate) values: [f64; 2],
    pub(crate) count: usize,
    /// True when every angle solves it (the condition does not depend on the angle): the
    /// one value given stands for a family.
    pub(crate) family: bool,
}

impl Angles {
    pub(crate) fn iter(&self) -> impl Iterator<Item = f64> + '_ {
        self.values[..self.count].iter().copied()
    }
}

/// Subproblem 4: the angles about `k` for which `h . rot(k, theta) p = d`. With
/// rot p = p_k + cos(theta) p_perp + sin(theta) k x p, this is A cos + B sin = C.
pub(crate) fn project_to(h: &Vector3<f64>, k: &Vector3<f64>, p: &Vector3<f64>, d: f64) -> Angles {
    let along = k * k.dot(p);
    let (a, b, c) = (h.dot(&(p - along)), h.dot(&k.cross(p)), d - h.dot(&along));
    let r = a.hypot(b);
    let scale = h.norm() * p.norm() + d.abs();
    if r <= SLACK * scale.max(1.0) {
        let family = c.abs() <= SLACK * scale.max(1.0);
        return Angles {
            values: [0.0, 0.0],
            count: usize::from(family),
            family,
        };
    }
    let phi = b.atan2(a);
    let ratio = c / r;
    if ratio.abs() > 1.0 + SLACK {
        return Angles::default();
    }
    // Near tangency the two answers are phi +- sqrt(2 (1 - |ratio|)): rounding of 1e-16 in
    // the data moves them by 1e-8, so answers closer than 1e-7 are taken as the double one.
    let spread = ratio.clamp(-1.0, 1.0).acos();
    if spread < 1e-7 {
        return Angles {
            values: [phi, phi],
            count: 1,
            family: false,
        };
    }
    Angles {
        values: [phi + spread, phi - spread],
        count: 2,
        family: false,
    }
}

/// Subproblem 3: the angles about `k` for which `|rot(k, theta) p - q| = d`, through
/// q . rot p = (|p|^2 + |q|^2 - d^2) / 2.
pub(crate) fn reach_distance(k: &Vector3<f64>, p: &Vector3<f64>, q: &Vector3<f64>, d: f64) -> Angles {
    project_to(q, k, p, 0.5 * (p.norm_squared() + q.norm_squared() - d * d))
}

/// Subproblem 2: the pairs (theta1, theta2) with rot(k1, theta1) p1 = rot(k2, theta2) p2:
/// theta1 from k2 . rot(k1, theta1) p1 = k2 . p2, then theta2 by subproblem 1. Up to two
/// pairs, and whether a family stood for more (a free angle given as 0).
pub(crate) fn meet(
    k1: &Vector3<f64>,
    p1: &Vector3<f64>,
    k2: &Vector3<f64>,
    p2: &Vector3<f64>,
) -> ([(f64, f64); 2], usize, bool) {
    let first = project_to(k2, k1, p1, k2.dot(p2));
    let mut out = [(0.0, 0.0); 2];
    let mut n = 0;
    let mut family = first.family;
    for t1 in first.iter() {
        let moved = rot(k1, t1) * p1;
        let t2 = match turn_onto(k2, p2, &moved) {
            Some(t) => t,
            None => {
                family = true;
                0.0
            }
        };
        out[n] = (t1, t2);
        n += 1;
    }
    (out, n, family)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(x: f64, y: f64, z: f64) -> Vector3<f64> {
        Vector3::new(x, y, z).normalize()
    }

    /// Each subproblem's answers satisfy its condition, checked by rotating the vectors.
    #[test]
    fn answers_meet_their_conditions() {
        let (k, p, q) = (
            unit(0.3, -0.2, 0.9),
            Vector3::new(0.4, 0.1, -0.3),
            Vector3::new(-0.2, 0.5, 0.1),
        );
        // 1: a q built by rotating p is reached again.
        let target = rot(&k, 1.234) * p;
        let t = turn_onto(&k, &p, &target).unwrap();
        assert!((rot(&k, t) * p - target).norm() < 1e-14);
        assert!(turn_onto(&k, &(k * 2.0), &target).is_none());
        // 4: h . rot p = d at both answers.
        let h = unit(1.0, 0.2, -0.4);
        let d = h.dot(&(rot(&k, 0.7) * p));
        let a = project_to(&h, &k, &p, d);
        assert_eq!(a.count, 2);
        assert!(a.iter().any(|t| (wrap(t - 0.7)).abs() < 1e-12));
        for t in a.iter() {
            assert!((h.dot(&(rot(&k, t) * p)) - d).abs() < 1e-14);
        }
        assert_eq!(project_to(&h, &k, &p, 10.0).count, 0);
        // 3: the distance is met.
        let dist = (rot(&k, -2.0) * p - q).norm();
        let a = reach_distance(&k, &p, &q, dist);
        assert_eq!(a.count, 2);
        for t in a.iter() {
            assert!(((rot(&k, t) * p - q).norm() - dist).abs() < 1e-14);
        }
        // 2: both sides equal.
        let k2 = unit(-0.5, 0.7, 0.2);
        let p2 = rot(&k2, 0.9).inverse() * (rot(&k, 0.4) * p);
        let (pairs, n, family) = meet(&k, &p, &k2, &p2);
        assert!(n == 2 && !family);
        for (t1, t2) in &pairs[..n] {
            assert!((rot(&k, *t1) * p - rot(&k2, *t2) * p2).norm() < 1e-14);
        }
    }

    fn wrap(x: f64) -> f64 {
        crate::model::transform::wrap_angle(x)
    }
}

//! Every inverse kinematics solution of a 6R arm whose axes make it decompose, in closed
//! form: the joint axes are read at q = 0 (the product of exponentials T(q) = E1(q1) ..
//! E6(q6) T(0), with E_i the turn about axis i as placed at q = 0), the arm is classified
//! once, and a pose's solutions come from the subproblems of `subproblem`:
//! - a spherical wrist (axes 4, 5, 6 through one point) with axes 2 and 3 parallel: the
//!   wrist centre fixes q1 (subproblem 4), q3 (3) and q2 (1); the wrist's rotation q5, q4 (2)
//!   and q6 (1). PUMA 560, KUKA and ABB industrial arms;
//! - three parallel axes (2, 3, 4) with axes 5 and 6 meeting: the meeting point fixes q1 (4),
//!   the orientation q5 (4) and q6 (1), the planar 2R left q3 (3), q2 (1) and q4 (1).
//!   Universal Robots arms.
//!
//! At most 8 solutions; a singular pose (the wrist aligned, the shoulder over the base)
//! gives its family's representatives, with the free angle 0, and says so.

use super::subproblem::{meet, project_to, reach_distance, rot, turn_onto};
use crate::algo::fk::fk_unchecked;
use crate::model::{JointKind, Robot, Workspace};
use nalgebra::{Isometry3, Point3, Rotation3, Vector3};

/// Axes closer than this to parallel, or lines closer than this (m), count as such.
const GEOMETRY: f64 = 1e-9;

/// Which decomposition an arm gets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    /// Axes 4, 5, 6 meet in one point; axes 2 and 3 are parallel.
    SphericalWrist,
    /// Axes 2, 3, 4 are parallel; axes 5 and 6 meet.
    ThreeParallel,
}

impl Class {
    /// In words, for `statics check`.
    pub fn describe(self) -> &'static str {
        match self {
            Class::SphericalWrist => "a spherical wrist, axes 4-6 meeting, and axes 2 and 3 parallel",
            Class::ThreeParallel => "axes 2-4 parallel and axes 5 and 6 meeting",
        }
    }
}

/// An arm's axes at q = 0 and the point its decomposition turns on.
#[derive(Debug, Clone)]
pub struct Analytic {
    /// Its class.
    pub class: Class,
    h: [Vector3<f64>; 6],
    p: [Vector3<f64>; 6],
    /// T(0) inverted.
    home_inverse: Isometry3<f64>,
    /// The wrist centre, or where axes 5 and 6 meet, at q = 0.
    centre: Vector3<f64>,
}

/// The solutions of one pose.
#[derive(Debug, Clone)]
pub struct Solutions {
    /// Up to 8 configurations, in radians, each angle in (-pi, pi].
    pub q: Vec<[f64; 6]>,
    /// True when some angle was free (a singular pose): the ones given stand for families.
    pub singular: bool,
}

impl Default for Solutions {
    fn default() -> Solutions {
        Solutions {
            q: Vec::with_capacity(8),
            singular: false,
        }
    }
}

fn parallel(a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
    a.cross(b).norm() < GEOMETRY
}

/// Where the lines (pa, a) and (pb, b) meet, if they do and are not parallel.
fn meeting(pa: &Vector3<f64>, a: &Vector3<f64>, pb: &Vector3<f64>, b: &Vector3<f64>) -> Option<Vector3<f64>> {
    let n = a.cross(b);
    if n.norm() < GEOMETRY {
        return None;
    }
    let w = pb - pa;
    if (w.dot(&n) / n.norm()).abs() > GEOMETRY {
        return None;
    }
    // pa + s a = pb + t b, solved in the plane of a and b.
    let s = w.cross(b).dot(&n) / n.norm_squared();
    Some(pa + a * s)
}

fn distance_to_line(x: &Vector3<f64>, p: &Vector3<f64>, h: &Vector3<f64>) -> f64 {
    (x - p).cross(h).norm()
}

impl Analytic {
    /// The decomposition of `robot`, if it has one: six revolute joints, uncoupled, a full
    /// task space, and one of the classes' axis patterns.
    pub fn from_robot(robot: &Robot) -> Option<Analytic> {
        if robot.dof() != 6
            || robot.coupling.is_some()
            || robot.task_space.len() != 6
            || robot.joints.iter().any(|j| j.kind != JointKind::Revolute)
        {
            return None;
        }
        let mut ws = Workspace::new(robot);
        let home = *fk_unchecked(robot, &mut ws, &[0.0; 6]);
        let mut h = [Vector3::zeros(); 6];
        let mut p = [Vector3::zeros(); 6];
        for i in 0..6 {
            h[i] = ws.axes[i].normalize();
            p[i] = ws.frames[i].translation.vector;
        }
        let (class, centre) = if let Some(w) = meeting(&p[3], &h[3], &p[4], &h[4])
            .filter(|w| distance_to_line(w, &p[5], &h[5]) < GEOMETRY && !parallel(&h[4], &h[5]))
            .filter(|_| parallel(&h[1], &h[2]) && !parallel(&h[0], &h[1]))
        {
            (Class::SphericalWrist, w)
        } else if let Some(w) = meeting(&p[4], &h[4], &p[5], &h[5])
            .filter(|_| parallel(&h[1], &h[2]) && parallel(&h[1], &h[3]))
            .filter(|_| !parallel(&h[0], &h[1]) && !parallel(&h[4], &h[1]))
        {
            (Class::ThreeParallel, w)
        } else {
            return None;
        };
        Some(Analytic {
            class,
            h,
            p,
            home_inverse: home.inverse(),
            centre,
        })
    }

    /// Every solution of `target` (the tool pose in world axes), limits not applied.
    pub fn solve(&self, target: &Isometry3<f64>, out: &mut Solutions) {
        out.q.clear();
        out.singular = false;
        let g = target * self.home_inverse;
        match self.class {
            Class::SphericalWrist => self.spherical_wrist(&g, out),
            Class::ThreeParallel => self.three_parallel(&g, out),
        }
        for q in out.q.iter_mut() {
            for v in q.iter_mut() {
                *v = crate::model::transform::wrap_angle(*v);
            }
        }
    }

    /// E_i(theta) applied to a point.
    fn turn_point(&self, i: usize, theta: f64, x: &Vector3<f64>) -> Vector3<f64> {
        self.p[i] + rot(&self.h[i], theta) * (x - self.p[i])
    }

    fn moved(g: &Isometry3<f64>, x: &Vector3<f64>) -> Vector3<f64> {
        (g * Point3::from(*x)).coords
    }

    /// q1 such that E1(q1)^-1 `x` has the component along axis 2 that the motions about
    /// the axes parallel to it keep: h2 . rot(h1, -q1)(x - p1) = h2 . (`keep` - p1).
    fn shoulder(&self, x: &Vector3<f64>, keep: &Vector3<f64>) -> super::subproblem::Angles {
        let (h1, h2, p1) = (&self.h[0], &self.h[1], &self.p[0]);
        let mut a = project_to(h2, h1, &(x - p1), h2.dot(&(keep - p1)));
        for v in a.values.iter_mut() {
            *v = -*v;
        }
        a
    }

    /// (q2, q3) turning `x` about the parallel axes 2 and 3 onto `v`: q3 by the distance
    /// from axis 2, q2 by subproblem 1.
    fn elbow(&self, x: &Vector3<f64>, v: &Vector3<f64>, singular: &mut bool) -> ([(f64, f64); 2], usize) {
        let mut out = [(0.0, 0.0); 2];
        let mut n = 0;
        let (p2, p3, h2, h3) = (&self.p[1], &self.p[2], &self.h[1], &self.h[2]);
        // Distances across axis 2 only: the component along it is kept anyway.
        let across = |y: Vector3<f64>| y - h2 * h2.dot(&y);
        let d = across(v - p2).norm();
        let q3s = reach_distance(h3, &across(x - p3), &across(p2 - p3), d);
        *singular |= q3s.family;
        for q3 in q3s.iter() {
            let e3x = self.turn_point(2, q3, x);
            out[n] = match turn_onto(h2, &(e3x - p2), &(v - p2)) {
                Some(q2) => (q2, q3),
                None => {
                    *singular = true;
                    (0.0, q3)
                }
            };
            n += 1;
        }
        (out, n)
    }

    fn spherical_wrist(&self, g: &Isometry3<f64>, out: &mut Solutions) {
        let w = self.centre;
        let wt = Self::moved(g, &w);
        let q1s = self.shoulder(&wt, &w);
        out.singular |= q1s.family;
        let rg = g.rotation.to_rotation_matrix();
        for q1 in q1s.iter() {
            let v = self.turn_point(0, -q1, &wt);
            let (arms, n) = self.elbow(&w, &v, &mut out.singular);
            for &(q2, q3) in &arms[..n] {
                let r123 = rot(&self.h[0], q1) * rot(&self.h[1], q2) * rot(&self.h[2], q3);
                let rw = r123.inverse() * rg;
                self.wrist(&rw, [q1, q2, q3], 3, out);
            }
        }
    }

    /// The last three angles (axes `first`, `first + 1`, `first + 2` meeting) making the
    /// rotation `rw`: q_b and q_a by subproblem 2 on the last axis, q_c by subproblem 1.
    fn wrist(&self, rw: &Rotation3<f64>, front: [f64; 3], first: usize, out: &mut Solutions) {
        let (ha, hb, hc) = (&self.h[first], &self.h[first + 1], &self.h[first + 2]);
        // rot(hb, qb) hc = rot(ha, -qa) (rw hc)
        let (pairs, n, family) = meet(hb, hc, ha, &(rw * hc));
        out.singular |= family;
        for &(qb, minus_qa) in &pairs[..n] {
            let qa = -minus_qa;
            let rest = (rot(ha, qa) * rot(hb, qb)).inverse() * rw;
            let x = any_across(hc);
            let qc = match turn_onto(hc, &x, &(rest * x)) {
                Some(t) => t,
                None => {
                    out.singular = true;
                    0.0
                }
            };
            out.q.push([front[0], front[1], front[2], qa, qb, qc]);
        }
    }

    fn three_parallel(&self, g: &Isometry3<f64>, out: &mut Solutions) {
        let c = self.centre;
        let ct = Self::moved(g, &c);
        let q1s = self.shoulder(&ct, &c);
        out.singular |= q1s.family;
        let rg = g.rotation.to_rotation_matrix();
        let (h, h5, h6) = (&self.h[1], &self.h[4], &self.h[5]);
        for q1 in q1s.iter() {
            let r1 = rot(&self.h[0], q1);
            let q5s = project_to(h, h5, h6, h.dot(&(r1.inverse() * rg * h6)));
            out.singular |= q5s.family;
            for q5 in q5s.iter() {
                let r5 = rot(h5, q5);
                let x = rg.inverse() * r1 * h;
                let q6 = match turn_onto(h6, &x, &(r5.inverse() * h)) {
                    Some(t) => t,
                    None => {
                        out.singular = true;
                        0.0
                    }
                };
                // E2 E3 E4 = E1^-1 G E6^-1 E5^-1, whose action on a point of axis 4 is E2 E3's.
                let e = |i: usize, t: f64| {
                    let r = rot(&self.h[i], t);
                    Isometry3::from_parts((self.p[i] - r * self.p[i]).into(), r.into())
                };
                let rest = e(0, q1).inverse() * g * e(5, q6).inverse() * e(4, q5).inverse();
                let p4 = self.p[3];
                let v = Self::moved(&rest, &p4);
                let (arms, n) = self.elbow(&p4, &v, &mut out.singular);
                for &(q2, q3) in &arms[..n] {
                    let r23 = rot(&self.h[1], q2) * rot(&self.h[2], q3);
                    let r4 = r23.inverse() * rest.rotation.to_rotation_matrix();
                    let x = any_across(&self.h[3]);
                    let q4 = match turn_onto(&self.h[3], &x, &(r4 * x)) {
                        Some(t) => t,
                        None => {
                            out.singular = true;
                            0.0
                        }
                    };
                    out.q.push([q1, q2, q3, q4, q5, q6]);
                }
            }
        }
    }
}

/// A unit vector across the unit vector `h`.
fn any_across(h: &Vector3<f64>) -> Vector3<f64> {
    let seed = if h.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    h.cross(&seed).normalize()
}

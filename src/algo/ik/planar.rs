//! Closed-form inverse kinematics of planar 2R and 3R arms of any link lengths and offsets:
//! the chain is reduced to rigid motions of the plane, then solved by the law of cosines.

use crate::algo::plane::{z_angle, Motion2};
use crate::error::{Error, Result};
use crate::model::{Component, Frame, JointKind, Robot};
use nalgebra::{Isometry3, UnitQuaternion, Vector2};

use super::Elbow;
use crate::model::transform::wrap_angle;

/// An all-revolute chain of 2 or 3 joints about z, with in-plane placements, and the task
/// space [x, y] (2R) or [x, y, rz] (3R).
#[derive(Debug, Clone)]
pub struct PlanarArm {
    /// Base followed by joint 1's placement.
    root: Motion2,
    /// `sin` and `cos` of `-root.angle`, for taking targets into joint 1's frame.
    unroot: (f64, f64),
    /// Placements of joints 2 (and 3).
    links: Vec<Motion2>,
    tool: Motion2,
    /// The triangle of the law of cosines: joint 2's offset from joint 1 and the point
    /// joints 1 and 2 place (the tool for 2R, joint 3 for 3R), their lengths and angles.
    reach: Reach,
    law: Law,
    /// Sine and cosine of the root's angle, and of the turn from u's direction to tip's.
    root_turn: (f64, f64),
    tip_turn: (f64, f64),
    /// Sine and cosine of the tool's angle in the last joint's frame.
    tool_turn: (f64, f64),
}

/// Lengths and directions of the two sides of the arm's triangle: fixed by the links, so
/// worked out once rather than at every solve.
#[derive(Debug, Clone, Copy)]
struct Reach {
    u: Vector2<f64>,
    lu: f64,
    lt: f64,
}

/// The law of cosines' constants for the arm's triangle.
#[derive(Debug, Clone, Copy)]
struct Law {
    /// 1 / (2 lu lt).
    inv_2ab: f64,
    /// lt / lu.
    ratio: f64,
    /// q2 = psi + this (the side directions and joint 2's placement angle).
    q2_offset: f64,
}

/// A point the arm's triangle cannot reach: its distance from joint 1 and the reach.
struct Unreachable {
    distance: f64,
    outer: f64,
    inner: f64,
}

impl Unreachable {
    /// The error, with `point` saying which point is measured ("the tool point is").
    #[cold]
    fn error(&self, point: String) -> Error {
        let d = self.distance;
        Error::NoSolution(if d > self.outer {
            format!(
                "the pose is out of reach by {:.6} m: {point} {d:.6} m from joint 1; the arm reaches {:.6} m",
                d - self.outer,
                self.outer
            )
        } else {
            format!(
                "the pose is out of reach by {:.6} m: {point} {d:.6} m from joint 1, closer than the {:.6} m the folded arm reaches",
                self.inner - d,
                self.inner
            )
        })
    }
}

/// The solved triangle: joint values 1 and 2, and the rotations they make (sine, cosine)
/// in joint 1's frame, so that the joints' positions follow without more trigonometry.
struct TwoLink {
    q1: f64,
    q2: f64,
    /// The rotation by q1.
    turn1: (f64, f64),
    /// The rotation by q1 + the placement of joint 2 + q2: link 2's direction.
    turn2: (f64, f64),
    /// The triangle's tip as placed, in joint 1's frame, where that is not the target.
    reached: Option<Vector2<f64>>,
}

/// Rotations composed: the angle `a + b` as a sine and cosine.
fn compose((sa, ca): (f64, f64), (sb, cb): (f64, f64)) -> (f64, f64) {
    (sa * cb + ca * sb, ca * cb - sa * sb)
}

/// Where a solved arm's joints and tool are, in the base's plane coordinates: joint axes
/// (2 or 3), the tool point and the tool's direction (sine, cosine), for `tau = J^T F`.
pub(crate) struct PlanarFrames {
    origins: [Vector2<f64>; 3],
    joints: usize,
    tool: Vector2<f64>,
    tool_turn: (f64, f64),
}

impl PlanarFrames {
    /// `tau = J^T F` for the in-plane force `fxy` and moment `mz` in `frame`'s axes; every
    /// joint of a [`PlanarArm`] turns about +z, so `tau_i = (tool - o_i) x F + mz`.
    pub(crate) fn torques(&self, fxy: Vector2<f64>, mz: f64, frame: Frame, tau: &mut [f64]) {
        let f = match frame {
            Frame::World => fxy,
            Frame::Tool => Motion2::rotate_by(self.tool_turn, fxy),
        };
        for (t, o) in tau.iter_mut().zip(&self.origins[..self.joints]) {
            let r = self.tool - o;
            *t = r.x * f.y - r.y * f.x + mz;
        }
    }
}

/// What a target's orientation fixes for a 3R arm, kept between solves: a sweep along a
/// position moves the target without turning it.
#[derive(Debug, Clone, Copy)]
pub struct ToolPose {
    rotation: UnitQuaternion<f64>,
    /// World angle of joint 3's moving frame.
    theta3: f64,
    /// From joint 3's axis to the tool point, world axes.
    offset: Vector2<f64>,
    /// The tool's direction, sine and cosine.
    turn: (f64, f64),
}

impl PlanarArm {
    /// The closed-form solver of a planar 2R or 3R arm (all joints revolute about z, task space
    /// x y or x y rz); `None` for any other robot.
    pub fn from_robot(robot: &Robot) -> Option<PlanarArm> {
        if robot.coupling.is_some() {
            return None;
        }
        let n = robot.dof();
        let task_ok = match n {
            2 => robot.task_space.components() == [Component::X, Component::Y],
            3 => robot.task_space.components() == [Component::X, Component::Y, Component::Rz],
            _ => false,
        };
        let revolute_about_z = robot.joints.iter().all(|j| {
            j.kind == JointKind::Revolute && (j.axis.into_inner() - nalgebra::Vector3::z()).norm() < 1e-12
        });
        if !task_ok || !revolute_about_z {
            return None;
        }
        let base = Motion2::from_isometry(&robot.base)?;
        let root = base.then(&Motion2::from_isometry(&robot.joints[0].placement)?);
        let links = robot.joints[1..]
            .iter()
            .map(|j| Motion2::from_isometry(&j.placement))
            .collect::<Option<Vec<_>>>()?;
        let tool = Motion2::from_isometry(&robot.tool)?;
        // A zero-length link leaves the law of cosines without a triangle.
        let reach_vectors = match n {
            2 => [links[0].t, tool.t],
            _ => [links[0].t, links[1].t],
        };
        if reach_vectors.iter().any(|v| v.norm() < 1e-12) {
            return None;
        }
        let (u, tip) = (reach_vectors[0], reach_vectors[1]);
        let reach = Reach {
            u,
            lu: u.norm(),
            lt: tip.norm(),
        };
        // The turn from u's direction to tip's.
        let between = u.y.atan2(u.x) - tip.y.atan2(tip.x);
        Some(PlanarArm {
            unroot: (-root.angle).sin_cos(),
            law: Law {
                inv_2ab: 1.0 / (2.0 * reach.lu * reach.lt),
                ratio: reach.lt / reach.lu,
                q2_offset: between - links[0].angle,
            },
            root_turn: root.angle.sin_cos(),
            tip_turn: between.sin_cos(),
            tool_turn: tool.angle.sin_cos(),
            root,
            links,
            tool,
            reach,
        })
    }

    /// Joints 1 and 2 placing the triangle's tip (the tool for 2R, joint 3's axis for 3R)
    /// at `target` (world).
    #[inline(always)]
    fn two_link(&self, target: Vector2<f64>, elbow: Elbow) -> std::result::Result<TwoLink, Unreachable> {
        let (s, c) = self.unroot;
        let d0 = target - self.root.t;
        let p = Vector2::new(c * d0.x - s * d0.y, s * d0.x + c * d0.y);
        let Reach { u, lu, lt, .. } = self.reach;
        let d2 = p.norm_squared();
        let mut c = (d2 - lu * lu - lt * lt) * self.law.inv_2ab;
        // At full stretch or fold, rounding in d2 leaves c a few ulps off +-1 on either
        // side, and acos turns an ulp into 1e-8 rad: a pose that is the boundary becomes a
        // configuration next to it, as well conditioned as rounding lets it be (and a
        // wrench from it meaningless). Within the rounding of c it is the boundary.
        let slack = 8.0 * f64::EPSILON * (d2 + lu * lu + lt * lt) * self.law.inv_2ab;
        let clamped = c.abs() > 1.0 - slack;
        if clamped {
            // Exactly at full stretch or full fold, rounding may step just outside [-1, 1].
            if c.abs() - 1.0 < 1e-9 {
                c = c.signum();
            } else {
                return Err(Unreachable {
                    distance: d2.sqrt(),
                    outer: lu + lt,
                    inner: (lu - lt).abs(),
                });
            }
        }
        // psi is the angle from link 1's direction u to link 2's direction R(beta + q2) tip.
        let (psi, sin_psi) = match elbow {
            Elbow::Up => (-c.acos(), -(1.0 - c * c).max(0.0).sqrt()),
            Elbow::Down => (c.acos(), (1.0 - c * c).max(0.0).sqrt()),
        };
        let q2 = wrap_angle(psi + self.law.q2_offset);
        // Joint 2 (in joint 1's frame at q1 = 0) plus link 2: the triangle's tip, which q1
        // turns onto p.
        let w = u + Motion2::rotate_by((sin_psi, c), u) * self.law.ratio;
        let (cross, dot) = (w.x * p.y - w.y * p.x, w.dot(&p));
        // |w| |p|: both are bounded by the arm's reach, so the squares cannot overflow.
        let h = (cross * cross + dot * dot).sqrt();
        // A target on joint 1's axis (a folded arm of equal links) is reached at any q1.
        let turn1 = if h > 0.0 {
            let k = 1.0 / h;
            (cross * k, dot * k)
        } else {
            (0.0, 1.0)
        };
        let q1 = match cross.atan2(dot) {
            a if a == -std::f64::consts::PI => -a,
            a => a,
        };
        let turn2 = compose(turn1, compose((sin_psi, c), self.tip_turn));
        // Where the triangle's tip lands: the target, unless it lay a hair beyond full
        // stretch or fold (then the arm's pose there).
        let reached = clamped.then(|| Motion2::rotate_by(turn1, w));
        Ok(TwoLink {
            q1,
            q2,
            turn1,
            turn2,
            reached,
        })
    }

    /// Joint values for `target` (only the task components count) on the `elbow` branch.
    pub fn solve(&self, target: &Isometry3<f64>, elbow: Elbow, q: &mut [f64]) -> Result<()> {
        self.solve_frames(target, elbow, q, &mut None).map(|_| ())
    }

    /// What `target`'s orientation fixes for a 3R arm (`pose` keeps the last one).
    #[inline(always)]
    fn tool_pose<'p>(&self, rotation: &UnitQuaternion<f64>, pose: &'p mut Option<ToolPose>) -> &'p ToolPose {
        if pose.as_ref().is_some_and(|p| p.rotation != *rotation) {
            *pose = None;
        }
        pose.get_or_insert_with(|| {
            let phi = z_angle(rotation).unwrap_or_else(|| rotation.euler_angles().2);
            let theta3 = phi - self.tool.angle;
            ToolPose {
                rotation: *rotation,
                theta3,
                offset: Motion2::rotate(theta3, self.tool.t),
                turn: phi.sin_cos(),
            }
        })
    }

    /// [`PlanarArm::solve`], and where the joints and the tool then are; `pose` keeps what
    /// the target's orientation fixes from one call to the next.
    #[inline(always)]
    pub(crate) fn solve_frames(
        &self,
        target: &Isometry3<f64>,
        elbow: Elbow,
        q: &mut [f64],
        pose: &mut Option<ToolPose>,
    ) -> Result<PlanarFrames> {
        let p = Vector2::new(target.translation.x, target.translation.y);
        let world = |v: Vector2<f64>| self.root.t + Motion2::rotate_by(self.root_turn, v);
        let root = self.root.t;
        if self.links.len() == 1 {
            let t = self
                .two_link(p, elbow)
                .map_err(|u| u.error("the tool point is".into()))?;
            q[0] = t.q1;
            q[1] = t.q2;
            let elbow_at = world(Motion2::rotate_by(t.turn1, self.reach.u));
            let tool_turn = compose(compose(self.root_turn, t.turn2), self.tool_turn);
            return Ok(PlanarFrames {
                origins: [root, elbow_at, Vector2::zeros()],
                joints: 2,
                tool: t.reached.map_or(p, world),
                tool_turn,
            });
        }
        // World angle of joint 3's moving frame, and the position of joint 3's axis.
        let pose = self.tool_pose(&target.rotation, pose);
        let wrist = p - pose.offset;
        let t = self.two_link(wrist, elbow).map_err(|u| {
            u.error(format!(
                "the wrist point (joint 3), {:.6} m short of the tool tip x={}, y={}, is",
                pose.offset.norm(),
                crate::output::tidy(p.x),
                crate::output::tidy(p.y)
            ))
        })?;
        let before3 = self.root.angle + t.q1 + self.links[0].angle + t.q2 + self.links[1].angle;
        q[0] = t.q1;
        q[1] = t.q2;
        q[2] = wrap_angle(pose.theta3 - before3);
        let (joint3, tool) = t
            .reached
            .map_or((wrist, p), |r| (world(r), world(r) + pose.offset));
        Ok(PlanarFrames {
            origins: [root, world(Motion2::rotate_by(t.turn1, self.reach.u)), joint3],
            joints: 3,
            tool,
            tool_turn: pose.turn,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::builtin;
    use crate::model::transform::rotation_from_rpy;

    fn target(x: f64, y: f64, phi_deg: f64) -> Isometry3<f64> {
        Isometry3::from_parts(
            nalgebra::Translation3::new(x, y, 0.0),
            rotation_from_rpy(0.0, 0.0, phi_deg.to_radians()),
        )
    }

    /// Example A: the pin at (0.6, 0) approached with phi = -90 deg, elbow up.
    #[test]
    fn example_a_elbow_up() {
        let robot = builtin::load("planar-3r").unwrap();
        let arm = PlanarArm::from_robot(&robot).unwrap();
        let mut q = [0.0; 3];
        arm.solve(&target(0.6, 0.0, -90.0), Elbow::Up, &mut q).unwrap();
        let want = [61.9974, -105.0701, -46.9273];
        for (got, want) in q.iter().zip(want) {
            assert!(
                (got.to_degrees() - want).abs() < 1e-4,
                "{} vs {want}",
                got.to_degrees()
            );
        }
        arm.solve(&target(0.6, 0.0, -90.0), Elbow::Down, &mut q).unwrap();
        assert!(q[1] > 0.0);
    }

    #[test]
    fn out_of_reach_says_by_how_much() {
        let robot = builtin::load("vertical-2r").unwrap();
        let arm = PlanarArm::from_robot(&robot).unwrap();
        let mut q = [0.0; 2];
        let e = arm
            .solve(&target(2.0, 0.0, 0.0), Elbow::Up, &mut q)
            .unwrap_err()
            .to_string();
        assert!(e.contains("out of reach by 0.400000 m"), "{e}");
    }

    #[test]
    fn only_planar_revolute_chains_qualify() {
        assert!(PlanarArm::from_robot(&builtin::load("planar-pr").unwrap()).is_none());
        assert!(PlanarArm::from_robot(&builtin::load("puma560").unwrap()).is_none());
        assert!(PlanarArm::from_robot(&builtin::load("vertical-2r").unwrap()).is_some());
    }

    /// The joints' places from the solver give the same `tau = J^T F` as forward
    /// kinematics and the general kernel, on 2R and 3R arms with turned bases, offset
    /// links and tools, both elbows, both frames.
    #[test]
    fn solved_frames_give_the_general_kernels_torques() {
        use crate::algo::fk::forward_kinematics;
        use crate::algo::torques::{torques_unchecked, Load};
        use nalgebra::{Translation3, UnitQuaternion};
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for (name, trial) in ["vertical-2r", "planar-3r"]
            .iter()
            .flat_map(|n| (0..40).map(move |t| (*n, t)))
        {
            let mut robot = builtin::load(name).unwrap();
            let mut motion = |scale: f64| {
                Isometry3::from_parts(
                    Translation3::new(scale * next(), scale * next(), 0.0),
                    UnitQuaternion::from_euler_angles(0.0, 0.0, 3.0 * next()),
                )
            };
            robot.base = motion(0.3);
            robot.tool = motion(0.2);
            for j in &mut robot.joints {
                j.placement = motion(0.6);
                j.limits = None;
            }
            let Some(arm) = PlanarArm::from_robot(&robot) else {
                panic!("{name} trial {trial}: no closed form")
            };
            let mut ws = crate::model::Workspace::new(&robot);
            let n = robot.dof();
            let mut q0: Vec<f64> = (0..n).map(|_| 3.0 * next()).collect();
            // Every other arm at full stretch (psi = 0), where the law of cosines rounds to
            // just outside [-1, 1] and is clamped.
            if trial % 2 == 0 {
                q0[1] = wrap_angle(-arm.law.q2_offset);
            }
            let target = *forward_kinematics(&robot, &mut ws, &q0).unwrap();
            let wrench: Vec<f64> = (0..robot.task_space.len()).map(|_| 10.0 * next()).collect();
            let (fxy, mz) = (
                Vector2::new(wrench[0], wrench[1]),
                wrench.get(2).copied().unwrap_or(0.0),
            );
            for elbow in [Elbow::Up, Elbow::Down] {
                let mut q = vec![0.0; n];
                let frames = arm.solve_frames(&target, elbow, &mut q, &mut None).unwrap();
                let reached = forward_kinematics(&robot, &mut ws, &q)
                    .unwrap()
                    .translation
                    .vector;
                assert!(
                    (reached - target.translation.vector).norm() < 1e-9,
                    "{name} {trial}"
                );
                for frame in [Frame::World, Frame::Tool] {
                    let mut tau = vec![0.0; n];
                    frames.torques(fxy, mz, frame, &mut tau);
                    let want = torques_unchecked(&robot, &mut ws, &q, &wrench, frame, Load::none());
                    for (a, b) in tau.iter().zip(want.iter()) {
                        assert!((a - b).abs() < 1e-10, "{name} {trial} {frame}: {tau:?} vs {want}");
                    }
                }
            }
        }
    }
}

//! Closed-form inverse kinematics of planar 2R and 3R arms of any link lengths and offsets:
//! the chain is reduced to rigid motions of the plane, then solved by the law of cosines.

use crate::algo::plane::{z_angle, Motion2};
use crate::error::{Error, Result};
use crate::model::{Component, JointKind, Robot};
use nalgebra::{Isometry3, Vector2};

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
}

/// Lengths and directions of the two sides of the arm's triangle: fixed by the links, so
/// worked out once rather than at every solve.
#[derive(Debug, Clone, Copy)]
struct Reach {
    u: Vector2<f64>,
    tip: Vector2<f64>,
    lu: f64,
    lt: f64,
    gu: f64,
    gt: f64,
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
            tip,
            lu: u.norm(),
            lt: tip.norm(),
            gu: u.y.atan2(u.x),
            gt: tip.y.atan2(tip.x),
        };
        Some(PlanarArm {
            unroot: (-root.angle).sin_cos(),
            root,
            links,
            tool,
            reach,
        })
    }

    /// Joints 1 and 2 placing the triangle's tip (the tool for 2R, joint 3's axis for 3R)
    /// at `target` (world).
    fn two_link(&self, target: Vector2<f64>, elbow: Elbow) -> Result<(f64, f64)> {
        let (s, c) = self.unroot;
        let d0 = target - self.root.t;
        let p = Vector2::new(c * d0.x - s * d0.y, s * d0.x + c * d0.y);
        let Reach {
            u,
            tip,
            lu,
            lt,
            gu,
            gt,
        } = self.reach;
        let beta = self.links[0].angle;
        let d = p.norm();
        let mut c = (d * d - lu * lu - lt * lt) / (2.0 * lu * lt);
        if c.abs() > 1.0 {
            // Exactly at full stretch or full fold, rounding may step just outside [-1, 1].
            if c.abs() - 1.0 < 1e-9 {
                c = c.clamp(-1.0, 1.0);
            } else if d > lu + lt {
                return Err(Error::NoSolution(format!(
                    "the pose is out of reach by {:.6} m: the target is {d:.6} m from joint 1, \
                     the arm reaches {:.6} m",
                    d - (lu + lt),
                    lu + lt
                )));
            } else {
                let inner = (lu - lt).abs();
                return Err(Error::NoSolution(format!(
                    "the pose is out of reach by {:.6} m: the target is {d:.6} m from joint 1, \
                     closer than the {inner:.6} m the folded arm reaches",
                    inner - d
                )));
            }
        }
        let psi = match elbow {
            Elbow::Up => -c.acos(),
            Elbow::Down => c.acos(),
        };
        // psi is the angle from link 1's direction u to link 2's direction R(beta + q2) tip.
        let q2 = wrap_angle(psi + gu - gt - beta);
        let w = u + Motion2::rotate(beta + q2, tip);
        let q1 = wrap_angle(p.y.atan2(p.x) - w.y.atan2(w.x));
        Ok((q1, q2))
    }

    /// Joint values for `target` (only the task components count) on the `elbow` branch.
    pub fn solve(&self, target: &Isometry3<f64>, elbow: Elbow, q: &mut [f64]) -> Result<()> {
        let p = Vector2::new(target.translation.x, target.translation.y);
        if self.links.len() == 1 {
            let (q1, q2) = self.two_link(p, elbow)?;
            q[0] = q1;
            q[1] = q2;
            return Ok(());
        }
        let phi = z_angle(&target.rotation).unwrap_or_else(|| target.rotation.euler_angles().2);
        // World angle of joint 3's moving frame, and the position of joint 3's axis.
        let theta3 = phi - self.tool.angle;
        let wrist = p - Motion2::rotate(theta3, self.tool.t);
        let (q1, q2) = self.two_link(wrist, elbow)?;
        let before3 = self.root.angle + q1 + self.links[0].angle + q2 + self.links[1].angle;
        q[0] = q1;
        q[1] = q2;
        q[2] = wrap_angle(theta3 - before3);
        Ok(())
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
}

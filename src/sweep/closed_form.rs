//! The per-point path of a pose sweep of a planar 2R or 3R arm that gravity does not load
//! (the figure 6.2 sweep): the closed-form solver places the joints as it solves, and
//! `tau = J^T F` from those places goes straight into the row, with everything that is
//! the same at every point (the wrench in the plane, the unit factor, whether any joint
//! has limits) worked out once. The test below holds it to the general evaluator row by
//! row: the same joint values and messages, the same efforts to rounding.

use super::{Sweep, Swept};
use crate::algo::ik::planar::{PlanarArm, ToolPose};
use crate::algo::ik::{branch_outside_limits, Elbow};
use crate::algo::plane::PlaneChain;
use crate::error::Result;
use crate::model::{Frame, JointKind, Robot};
use nalgebra::{Isometry3, Vector2};

/// One thread's closed-form solver and what it keeps between points.
pub(super) struct ClosedForm {
    arm: PlanarArm,
    /// What the last target's orientation fixed (a sweep along x or y keeps it).
    tool_pose: Option<ToolPose>,
    elbow: Elbow,
    /// The wrench's force in the plane and moment about z, in `frame`'s axes.
    fxy: Vector2<f64>,
    mz: f64,
    frame: Frame,
    /// Internal joint values (radians) times this are the shown ones.
    to_shown: f64,
    /// Some joint has limits, to be checked at every point.
    limited: bool,
}

impl ClosedForm {
    /// The path for `sweep` when it is a pose sweep of a closed-form planar arm whose G(q)
    /// is zero at every pose; `None` sends its points through the general evaluator.
    pub(super) fn of(sweep: &Sweep) -> Option<ClosedForm> {
        let robot = sweep.robot;
        let Swept::Pose { ik, .. } = &sweep.swept else {
            return None;
        };
        let arm = PlanarArm::from_robot(robot)?;
        let plane = PlaneChain::of(robot).filter(|p| p.gravity_free(sweep.load))?;
        let (fxy, mz) = plane.in_plane(&sweep.wrench);
        Some(ClosedForm {
            arm,
            tool_pose: None,
            elbow: ik.elbow,
            fxy,
            mz,
            frame: sweep.frame,
            // A closed-form arm is all revolute.
            to_shown: sweep.unit.joint_to_user(JointKind::Revolute, 1.0),
            limited: robot.joints.iter().any(|j| j.limits.is_some()),
        })
    }

    /// Solves `target` into `q` (internal units) and writes the row's joint values (shown
    /// units), efforts and gravity efforts (zero): `row` holds them in that order, `n`
    /// each.
    #[inline(always)]
    pub(super) fn point(
        &mut self,
        robot: &Robot,
        target: &Isometry3<f64>,
        q: &mut [f64],
        row: &mut [f64],
    ) -> Result<()> {
        let frames = self
            .arm
            .solve_frames(target, self.elbow, q, &mut self.tool_pose)?;
        if self.limited {
            if let Some(e) = branch_outside_limits(robot, q, self.elbow) {
                return Err(e);
            }
        }
        let n = q.len();
        let (shown, rest) = row.split_at_mut(n);
        let (tau, g) = rest.split_at_mut(n);
        frames.torques(self.fxy, self.mz, self.frame, tau);
        g.fill(0.0);
        for (s, v) in shown.iter_mut().zip(q.iter()) {
            *s = v * self.to_shown;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::point::{Plan, PointEvaluator};
    use super::super::{OnFailure, Sweep, Swept, Tally};
    use crate::algo::ik::{Elbow, IkOptions};
    use crate::algo::torques::Load;
    use crate::input::pose::{PoseComp, PoseTemplate};
    use crate::input::range::SweepRange;
    use crate::load::builtin;
    use crate::model::Frame;
    use crate::query::AngleUnit;

    /// Row for row and message for message, the closed-form path answers as the general
    /// evaluator (the same solver, then forward kinematics and J^T F in the plane): 2R and
    /// 3R, both elbows, both frames, both units, a sweep of x and one of phi, points out of
    /// reach and points outside joint limits, effort limits and the capacity columns.
    #[test]
    fn rows_and_failures_match_the_evaluator() {
        let cases = [
            ("vertical-2r", "x=-2.5:2.5:0.01", "y=0.7", PoseComp::X),
            ("planar-3r", "x=-1.2:1.2:0.01", "y=0.3,phi=20", PoseComp::X),
            ("planar-3r", "phi=-180:180:1", "x=0.9,y=0.2", PoseComp::Phi),
        ];
        let mut compared = 0;
        for (name, range, pose, comp) in cases {
            for (elbow, frame, unit, limits) in [
                (Elbow::Up, Frame::World, AngleUnit::Degrees, false),
                (Elbow::Down, Frame::Tool, AngleUnit::Radians, true),
            ] {
                let mut robot = builtin::load(name).unwrap();
                robot.gravity = nalgebra::Vector3::zeros();
                if limits {
                    robot.joints[0].limits = Some((-1.0, 2.0));
                    for j in &mut robot.joints {
                        j.tau_max = Some(4.0);
                    }
                }
                let template =
                    PoseTemplate::parse(&robot, Some(pose), Some(comp), AngleUnit::Degrees).unwrap();
                let n = robot.dof();
                let sweep = Sweep {
                    robot: &robot,
                    range: SweepRange::parse(range, None).unwrap(),
                    swept: Swept::Pose {
                        comp,
                        template,
                        ik: IkOptions {
                            elbow,
                            ..IkOptions::default()
                        },
                    },
                    wrench: (0..robot.task_space.len())
                        .map(|k| 3.0 - 2.0 * k as f64)
                        .collect(),
                    frame,
                    load: Load::gravity(),
                    unit,
                    capacity: limits.then(|| vec![1.0; robot.task_space.len()]),
                    polytope: None,
                    on_failure: OnFailure::Skip,
                };
                let plan = Plan::new(&sweep, 0);
                let mut fast = PointEvaluator::new(&plan);
                assert!(fast.closed_form.is_some(), "{name}: no closed-form path");
                let mut general = PointEvaluator::new(&plan).general();
                let (mut tally, mut general_tally) = (Tally::new(n), Tally::new(n));
                let (mut solved, mut failed) = (0, 0);
                for i in 0..sweep.range.count {
                    let a = fast.point(&plan, i, &mut tally);
                    let b = general.point(&plan, i, &mut general_tally);
                    assert_eq!(a, b, "{name} point {i}");
                    if a.is_ok() {
                        let (f, g) = (fast.row(), general.row());
                        // The same solver: the same joint values, to the bit.
                        let bits = |r: &[f64]| r[..1 + n].iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                        assert_eq!(bits(f), bits(g), "{name} point {i}");
                        // Efforts from the solver's joint places against the plane kernel's
                        // forward kinematics at those joint values: equal to rounding.
                        for (k, (x, y)) in f.iter().zip(g).enumerate().skip(1 + n) {
                            assert!(
                                (x - y).abs() <= 1e-12 * y.abs().max(1.0),
                                "{name} point {i} cell {k}: {x} vs {y}"
                            );
                        }
                        solved += 1;
                    } else {
                        failed += 1;
                    }
                }
                assert!(
                    solved > 50 && failed > 10,
                    "{name} {range}: {solved} solved, {failed} failed"
                );
                compared += solved;
            }
        }
        assert!(compared > 1000);
    }
}

//! Statics: joint torques from a tool wrench, the wrench from measured joint torques, and the
//! mass of a held object.

use super::fk::forward_kinematics;
use super::gravity::gravity_torques;
use super::jacobian::tool_jacobian;
use super::linalg::{self, Solution};
use crate::error::{Error, Result};
use crate::model::{Frame, Robot, Workspace};
use nalgebra::{DVector, DVectorView, Vector3};

/// What gravity acts on: the arm's links (unless disabled) and a point payload at the tool.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Load {
    pub gravity: bool,
    /// Mass held at the tool point, kg; only acts with `gravity`.
    pub payload: f64,
}

impl Default for Load {
    fn default() -> Load {
        Load {
            gravity: true,
            payload: 0.0,
        }
    }
}

/// Runs FK, the tool Jacobian in `frame`, and G(q) (zero when gravity is off).
fn evaluate(robot: &Robot, ws: &mut Workspace, q: &[f64], frame: Frame, load: Load) {
    forward_kinematics(robot, ws, q);
    tool_jacobian(robot, ws, frame);
    if load.gravity {
        gravity_torques(robot, ws, load.payload);
    } else {
        ws.gravity.fill(0.0);
    }
}

/// `tau = J_task(q)^T F + G(q)`, where `F` is the wrench the tool exerts on its environment
/// (task components in canonical order, forces then moments about the tool point, in `frame`
/// axes) and `G` includes the payload term `- J_v^T m_p g`. Allocation-free; the result is
/// `ws.tau` (and `ws.gravity` holds G).
pub fn joint_torques<'w>(
    robot: &Robot,
    ws: &'w mut Workspace,
    q: &[f64],
    wrench: &[f64],
    frame: Frame,
    load: Load,
) -> &'w DVector<f64> {
    evaluate(robot, ws, q, frame, load);
    let f = DVectorView::from_slice(wrench, robot.task_space.len());
    ws.tau.gemv_tr(1.0, &ws.task_jacobian, &f, 0.0);
    ws.tau += &ws.gravity;
    &ws.tau
}

/// `F = (J_task(q)^T)^-1 (tau - G(q))`: the wrench the tool exerts, given measured joint
/// efforts. Needs a square, non-singular task Jacobian unless `pinv`, which returns the
/// least-squares (more joints than components) or minimum-norm answer instead.
pub fn wrench_from_torques(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    tau: &[f64],
    frame: Frame,
    load: Load,
    pinv: bool,
) -> Result<Solution> {
    evaluate(robot, ws, q, frame, load);
    let b = DVector::from_column_slice(tau) - &ws.gravity;
    let a = ws.task_jacobian.transpose();
    linalg::solve(&a, &b, pinv).map_err(|condition| Error::NotInvertible {
        joints: robot.dof(),
        task: robot.task_space.to_string(),
        components: robot.task_space.len(),
        condition,
    })
}

pub struct MassEstimate {
    /// Mass of the held object, kg.
    pub mass: f64,
    /// The wrench (world axes) it took to hold it, as from [`wrench_from_torques`].
    pub wrench: Solution,
}

/// Weighs a held object: `F` from [`wrench_from_torques`] in world axes, then
/// `m = - F_t . g_t / |g_t|^2` with `g_t` the part of gravity inside the task space (the
/// least-squares mass for `F = - m g`; equal to `F . (-g/|g|) / |g|` when gravity lies in
/// the task space). Refuses when gravity has no component in the task space.
pub fn estimate_mass(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    tau: &[f64],
    pinv: bool,
) -> Result<MassEstimate> {
    let g = robot.gravity;
    let mut g_task = Vector3::zeros();
    for c in robot.task_space.components().iter().filter(|c| c.is_linear()) {
        g_task[c.row()] = g[c.row()];
    }
    if g.norm() == 0.0 || g_task.norm() < 1e-9 * g.norm() {
        return Err(Error::input(format!(
            "the mass is not observable: gravity {:?} m/s^2 has no component in the task space {} of {} \
             (its joints do not feel the object's weight)",
            g.as_slice(),
            robot.task_space,
            robot.name
        )));
    }
    let wrench = wrench_from_torques(robot, ws, q, tau, Frame::World, Load::default(), pinv)?;
    let mut dot = 0.0;
    for (c, f) in robot.task_space.components().iter().zip(wrench.x.iter()) {
        if c.is_linear() {
            dot += f * g_task[c.row()];
        }
    }
    let mass = -dot / g_task.norm_squared();
    Ok(MassEstimate { mass, wrench })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::builtin;

    fn deg(v: &[f64]) -> Vec<f64> {
        v.iter().map(|d| d.to_radians()).collect()
    }

    #[test]
    fn example_a_pin_push_in_both_frames() {
        let robot = builtin::load("planar-3r").unwrap();
        let mut ws = Workspace::new(&robot);
        let q = deg(&[61.9974, -105.0701, -46.9273]);
        let want = [-6.0, -3.6524, 0.0];
        let world = joint_torques(
            &robot,
            &mut ws,
            &q,
            &[0.0, -10.0, 0.0],
            Frame::World,
            Load::default(),
        )
        .clone();
        let tool = joint_torques(
            &robot,
            &mut ws,
            &q,
            &[10.0, 0.0, 0.0],
            Frame::Tool,
            Load::default(),
        )
        .clone();
        for i in 0..3 {
            assert!(
                (world[i] - want[i]).abs() < 1e-3,
                "world tau{} = {}",
                i + 1,
                world[i]
            );
            assert!(
                (tool[i] - world[i]).abs() < 1e-4,
                "tool tau{} = {}",
                i + 1,
                tool[i]
            );
        }
    }

    #[test]
    fn example_b_weighs_the_object() {
        let robot = builtin::load("vertical-2r").unwrap();
        let mut ws = Workspace::new(&robot);
        let q = deg(&[60.0, -90.0]);
        let est = estimate_mass(&robot, &mut ws, &q, &[616.0, 204.0], false).unwrap();
        assert!((est.wrench.x[0] - 0.0860).abs() < 1e-4);
        assert!((est.wrench.x[1] - 49.1490).abs() < 1e-4);
        assert!((est.mass - 5.0101).abs() < 1e-4);
        let est = estimate_mass(&robot, &mut ws, &q, &[615.9170, 203.8970], false).unwrap();
        assert!((est.mass - 5.0).abs() < 1e-4 && est.wrench.x[0].abs() < 1e-3);
    }

    /// A payload of m kg must read back as m kg: `--payload` and `estimate-mass` agree.
    #[test]
    fn payload_round_trips_through_estimate_mass() {
        let robot = builtin::load("vertical-2r").unwrap();
        let mut ws = Workspace::new(&robot);
        let q = deg(&[25.0, 70.0]);
        let load = Load {
            gravity: true,
            payload: 3.25,
        };
        let tau = joint_torques(&robot, &mut ws, &q, &[0.0, 0.0], Frame::World, load).clone();
        let est = estimate_mass(&robot, &mut ws, &q, tau.as_slice(), false).unwrap();
        assert!((est.mass - 3.25).abs() < 1e-9);
    }

    #[test]
    fn horizontal_arm_cannot_weigh() {
        let robot = builtin::load("planar-3r").unwrap();
        let mut ws = Workspace::new(&robot);
        let err = estimate_mass(&robot, &mut ws, &[0.1, 0.2, 0.3], &[1.0, 1.0, 1.0], false);
        assert!(err.is_err_and(|e| e.to_string().contains("not observable")));
    }

    #[test]
    fn singular_pose_is_refused() {
        let robot = builtin::load("vertical-2r").unwrap();
        let mut ws = Workspace::new(&robot);
        let r = wrench_from_torques(
            &robot,
            &mut ws,
            &[1.0, 0.0],
            &[1.0, 1.0],
            Frame::World,
            Load::default(),
            false,
        );
        assert!(matches!(r, Err(Error::NotInvertible { .. })));
    }
}

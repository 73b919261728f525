//! Statics: joint torques from a tool wrench, the wrench from measured joint torques, and the
//! mass of a held object.

use super::fk::forward_kinematics;
use super::gravity::gravity_torques;
use super::jacobian::{column, tool_jacobian};
use super::linalg::{self, Solution};
use crate::error::{Error, Result};
use crate::model::{Frame, Robot, Workspace};
use nalgebra::DVector;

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
/// `ws.tau` (and `ws.gravity` holds G). Each `tau_i` is the dot product of Jacobian column i
/// with F, formed on the fly: `ws.jacobian` is not updated.
pub fn joint_torques<'w>(
    robot: &Robot,
    ws: &'w mut Workspace,
    q: &[f64],
    wrench: &[f64],
    frame: Frame,
    load: Load,
) -> &'w DVector<f64> {
    forward_kinematics(robot, ws, q);
    // A massless arm without payload has G = 0 whatever the pose.
    if load.gravity && (load.payload > 0.0 || robot.joints.iter().any(|j| j.mass > 0.0)) {
        gravity_torques(robot, ws, load.payload);
    } else {
        ws.gravity.fill(0.0);
    }
    let comps = robot.task_space.components();
    let p = ws.tool.translation.vector;
    let to_tool = ws.tool.rotation.inverse();
    for (i, joint) in robot.joints.iter().enumerate() {
        let (mut v, mut w) = column(joint.kind, &ws.axes[i], &ws.frames[i].translation.vector, &p);
        if frame == Frame::Tool {
            v = to_tool * v;
            w = to_tool * w;
        }
        let mut t = ws.gravity[i];
        for (c, f) in comps.iter().zip(wrench) {
            let r = c.row();
            t += f * if r < 3 { v[r] } else { w[r - 3] };
        }
        ws.tau[i] = t;
    }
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

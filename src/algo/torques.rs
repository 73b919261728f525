//! Joint efforts and tool wrenches, both ways: the torques that make the tool exert a wrench
//! (`tau = J^T F + G`), and the wrench the tool exerts given measured torques.

use super::fk::fk_unchecked;
use super::gravity::gravity_torques_of;
use super::jacobian::{column, tool_jacobian};
use super::linalg::{self, Inversion, Solution};
use crate::error::{Error, Result};
use crate::model::{Frame, Robot, Workspace};
use nalgebra::DVector;

/// Whether the efforts hold the arm against gravity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Gravity {
    /// `G(q)` from the robot's gravity vector is part of the efforts.
    #[default]
    On,
    /// The efforts hold no weight: `tau = J^T F` only.
    Off,
}

/// What gravity acts on: the arm's links (unless gravity is off) and a point payload at the
/// tool.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Load {
    /// Whether G(q) counts.
    pub gravity: Gravity,
    /// Mass held at the tool, kg; only acts with gravity on.
    pub payload: f64,
    /// The payload's centre of mass from the tool point, in tool axes (m).
    pub payload_com: [f64; 3],
}

impl Load {
    /// The links' weight and nothing else.
    pub fn gravity() -> Load {
        Load::default()
    }

    /// No gravity at all.
    pub fn none() -> Load {
        Load {
            gravity: Gravity::Off,
            ..Load::default()
        }
    }

    /// The links' weight and a point `mass` (kg) at the tool.
    pub fn with_payload(mass: f64) -> Load {
        Load {
            gravity: Gravity::On,
            payload: mass,
            ..Load::default()
        }
    }
}

pub(crate) use crate::model::{check_q, check_tau, check_wrench};

/// Runs FK, the tool Jacobian in `frame`, and G(q) (zero when gravity is off).
fn evaluate(robot: &Robot, ws: &mut Workspace, q: &[f64], frame: Frame, load: Load) {
    fk_unchecked(robot, ws, q);
    tool_jacobian(robot, ws, frame);
    if load.gravity == Gravity::On {
        gravity_torques_of(robot, ws, load.payload, &load.payload_com);
    } else {
        ws.gravity.fill(0.0);
    }
}

/// `tau = J_task(q)^T F + G(q)`, where `F` is the wrench the tool exerts on its environment
/// (task components in canonical order, forces then moments about the tool point, in `frame`
/// axes) and `G` includes the payload term `- J_v^T m_p g`. Allocation-free; the result is
/// `ws.tau` (and `ws.gravity` holds G). Each `tau_i` is the dot product of Jacobian column i
/// with F, formed on the fly: `ws.jacobian` is not updated.
///
/// ```
/// use statics::{builtin, joint_torques, Frame, Load, Workspace};
/// let robot = builtin::load("planar-3r")?;
/// let mut ws = Workspace::new(&robot);
/// let q = [61.9974_f64.to_radians(), -105.0701_f64.to_radians(), -46.9273_f64.to_radians()];
/// // Example A of the textbook: push with 10 N along -y0.
/// let tau = joint_torques(&robot, &mut ws, &q, &[0.0, -10.0, 0.0], Frame::World, Load::none())?;
/// assert!((tau[0] + 6.0).abs() < 1e-4 && (tau[1] + 3.6524).abs() < 1e-4);
/// // A short wrench is an error, not a panic.
/// assert!(joint_torques(&robot, &mut ws, &q, &[1.0], Frame::World, Load::none()).is_err());
/// # Ok::<(), statics::Error>(())
/// ```
pub fn joint_torques<'w>(
    robot: &Robot,
    ws: &'w mut Workspace,
    q: &[f64],
    wrench: &[f64],
    frame: Frame,
    load: Load,
) -> Result<&'w DVector<f64>> {
    check_q(robot, q)?;
    check_wrench(robot, wrench)?;
    Ok(torques_unchecked(robot, ws, q, wrench, frame, load))
}

/// [`joint_torques`] for callers that have checked the lengths (sweeps, batch rows).
pub(crate) fn torques_unchecked<'w>(
    robot: &Robot,
    ws: &'w mut Workspace,
    q: &[f64],
    wrench: &[f64],
    frame: Frame,
    load: Load,
) -> &'w DVector<f64> {
    fk_unchecked(robot, ws, q);
    // A massless arm without payload has G = 0 whatever the pose.
    if load.gravity == Gravity::On && (load.payload > 0.0 || robot.chain().iter().any(|j| j.mass > 0.0)) {
        gravity_torques_of(robot, ws, load.payload, &load.payload_com);
    } else {
        ws.gravity.fill(0.0);
    }
    let comps = robot.task_space.components();
    if robot.coupling.is_some() {
        crate::algo::jacobian::tool_jacobian(robot, ws, frame);
        for i in 0..robot.dof() {
            let column = ws.task_jacobian.column(i);
            ws.tau[i] = ws.gravity[i] + column.iter().zip(wrench).map(|(j, f)| j * f).sum::<f64>();
        }
        return &ws.tau;
    }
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
/// efforts. Needs a square, non-singular task Jacobian unless `inversion` is
/// [`Inversion::PseudoInverse`], which returns the least-squares (more joints than
/// components) or minimum-norm answer instead.
///
/// ```
/// use statics::{builtin, wrench_from_torques, Frame, Inversion, Load, Workspace};
/// // Example B of the textbook: the vertical 2R arm holds an object at (60, -90) deg.
/// let robot = builtin::load("vertical-2r")?;
/// let mut ws = Workspace::new(&robot);
/// let q = [60_f64.to_radians(), -90_f64.to_radians()];
/// let f = wrench_from_torques(&robot, &mut ws, &q, &[616.0, 204.0], Frame::World, Load::gravity(), Inversion::Exact)?;
/// assert!((f.x[1] - 49.1490).abs() < 1e-4);
/// # Ok::<(), statics::Error>(())
/// ```
pub fn wrench_from_torques(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    tau: &[f64],
    frame: Frame,
    load: Load,
    inversion: Inversion,
) -> Result<Solution> {
    check_q(robot, q)?;
    check_tau(robot, tau)?;
    evaluate(robot, ws, q, frame, load);
    let b = DVector::from_column_slice(tau) - &ws.gravity;
    let a = ws.task_jacobian.transpose();
    linalg::solve(&a, &b, inversion).map_err(|condition| Error::NotInvertible {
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
        .unwrap()
        .clone();
        let tool = joint_torques(
            &robot,
            &mut ws,
            &q,
            &[10.0, 0.0, 0.0],
            Frame::Tool,
            Load::default(),
        )
        .unwrap()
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
            Inversion::Exact,
        );
        assert!(matches!(r, Err(Error::NotInvertible { .. })));
    }
}

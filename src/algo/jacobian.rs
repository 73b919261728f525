//! Geometric Jacobians: of the tool point (world or tool axes, full or task rows) and of
//! each link's centre of mass.

use crate::model::{Frame, JointKind, Robot, Workspace};
use nalgebra::{Matrix3xX, Vector3};

/// Column i of the world Jacobian of point `p` for a joint with world axis `z` through `o`:
/// revolute `[z x (p - o); z]`, prismatic `[z; 0]`.
pub(crate) fn column(
    kind: JointKind,
    z: &Vector3<f64>,
    o: &Vector3<f64>,
    p: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    match kind {
        JointKind::Revolute => (z.cross(&(p - o)), *z),
        JointKind::Prismatic => (*z, Vector3::zeros()),
    }
}

/// The tool point's geometric Jacobian after [`crate::algo::fk::forward_kinematics`]:
/// world axes `J`, or tool axes `blockdiag(R^T, R^T) J` with `R` the tool orientation.
/// Fills `ws.jacobian` (6 x n) and `ws.task_jacobian` (the task-space rows).
///
/// ```
/// use statics::algo::jacobian::tool_jacobian;
/// use statics::{builtin, forward_kinematics, Frame, Workspace};
/// // The stretched planar 3R arm: joint 1 moves the tool 1.1 m/s along y per rad/s.
/// let robot = builtin::load("planar-3r")?;
/// let mut ws = Workspace::new(&robot);
/// forward_kinematics(&robot, &mut ws, &[0.0, 0.0, 0.0])?;
/// tool_jacobian(&robot, &mut ws, Frame::World);
/// assert!((ws.task_jacobian[(1, 0)] - 1.1).abs() < 1e-12);
/// # Ok::<(), statics::Error>(())
/// ```
pub fn tool_jacobian(robot: &Robot, ws: &mut Workspace, frame: Frame) {
    let p = ws.tool.translation.vector;
    let to_tool = ws.tool.rotation.inverse();
    let in_frame = |(v, w): (Vector3<f64>, Vector3<f64>)| match frame {
        Frame::Tool => (to_tool * v, to_tool * w),
        Frame::World => (v, w),
    };
    match &robot.coupling {
        None => {
            for (i, joint) in robot.joints.iter().enumerate() {
                let (v, w) = in_frame(column(
                    joint.kind,
                    &ws.axes[i],
                    &ws.frames[i].translation.vector,
                    &p,
                ));
                let mut col = ws.jacobian.column_mut(i);
                col.fixed_rows_mut::<3>(0).copy_from(&v);
                col.fixed_rows_mut::<3>(3).copy_from(&w);
            }
        }
        Some(c) => {
            ws.jacobian.fill(0.0);
            for (i, (joint, f)) in c.chain.iter().zip(&c.follows).enumerate() {
                let (v, w) = in_frame(column(
                    joint.kind,
                    &ws.axes[i],
                    &ws.frames[i].translation.vector,
                    &p,
                ));
                let mut col = ws.jacobian.column_mut(f.coordinate);
                col.fixed_rows_mut::<3>(0).axpy(f.multiplier, &v, 1.0);
                col.fixed_rows_mut::<3>(3).axpy(f.multiplier, &w, 1.0);
            }
        }
    }
    for (r, c) in robot.task_space.components().iter().enumerate() {
        ws.task_jacobian.row_mut(r).copy_from(&ws.jacobian.row(c.row()));
    }
}

/// Linear Jacobian (3 x n, world axes) of the centre of mass of chain link `k` (the link
/// chain joint `k` moves) after forward kinematics: joints after `k` do not move it.
pub fn com_jacobian(robot: &Robot, ws: &Workspace, k: usize) -> Matrix3xX<f64> {
    let mut j = Matrix3xX::zeros(robot.dof());
    let c = ws.coms[k];
    for (i, joint) in robot.chain().iter().enumerate().take(k + 1) {
        let (v, _) = column(joint.kind, &ws.axes[i], &ws.frames[i].translation.vector, &c);
        let (coordinate, multiplier) = robot.coupling.as_ref().map_or((i, 1.0), |c| {
            let f = c.follows[i];
            (f.coordinate, f.multiplier)
        });
        j.column_mut(coordinate).axpy(multiplier, &v, 1.0);
    }
    j
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::fk::forward_kinematics;
    use crate::load::builtin;

    /// Example A of the reference: the transposed Jacobians at the pin-pushing pose.
    #[test]
    fn planar_3r_matches_textbook_example_a() {
        let robot = builtin::load("planar-3r").unwrap();
        let mut ws = Workspace::new(&robot);
        let q: Vec<f64> = [61.9974_f64, -105.0701, -46.9273]
            .iter()
            .map(|d| d.to_radians())
            .collect();
        forward_kinematics(&robot, &mut ws, &q).unwrap();
        let world_t = [[0.0, 0.6, 1.0], [0.4415, 0.3652, 1.0], [0.1, 0.0, 1.0]];
        let tool_t = [[-0.6, 0.0, 1.0], [-0.3652, 0.4415, 1.0], [0.0, 0.1, 1.0]];
        for (frame, want) in [(Frame::World, world_t), (Frame::Tool, tool_t)] {
            tool_jacobian(&robot, &mut ws, frame);
            for (joint, row) in want.iter().enumerate() {
                for (comp, &v) in row.iter().enumerate() {
                    let got = ws.task_jacobian[(comp, joint)];
                    assert!(
                        (got - v).abs() < 1e-4,
                        "{frame} J^T[{joint}][{comp}] = {got}, want {v}"
                    );
                }
            }
        }
    }

    #[test]
    fn com_jacobian_ignores_later_joints() {
        let robot = builtin::load("vertical-2r").unwrap();
        let mut ws = Workspace::new(&robot);
        forward_kinematics(&robot, &mut ws, &[0.4, 0.9]).unwrap();
        let j = com_jacobian(&robot, &ws, 0);
        assert_eq!(j.column(1).norm(), 0.0);
        // Link 1's centre of mass is 0.4 m out along link 1: speed 0.4 m/s per rad/s.
        assert!((j.column(0).norm() - 0.4).abs() < 1e-12);
    }
}

//! Forward kinematics of the chain and the tool frame.

use crate::model::{JointKind, Robot, Workspace};
use nalgebra::{Isometry3, Translation3, UnitQuaternion};

/// Motion of one joint: a rotation by `q` about `axis` or a translation by `q` along it.
fn motion(kind: JointKind, axis: &nalgebra::Unit<nalgebra::Vector3<f64>>, q: f64) -> Isometry3<f64> {
    match kind {
        JointKind::Revolute => {
            Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(axis, q))
        }
        JointKind::Prismatic => Isometry3::from_parts(
            Translation3::from(axis.into_inner() * q),
            UnitQuaternion::identity(),
        ),
    }
}

/// `T_i = T_{i-1} placement_i motion_i(q_i)` with `T_0 = base`, then `T_tool = T_n tool`.
/// Fills the joint frames, world axes and centre-of-mass positions of `ws` and returns the
/// tool pose. `q` must hold one value per joint (rad or m).
pub fn forward_kinematics<'w>(robot: &Robot, ws: &'w mut Workspace, q: &[f64]) -> &'w Isometry3<f64> {
    debug_assert_eq!(q.len(), robot.dof());
    let mut t = robot.base;
    for (i, (joint, &qi)) in robot.joints.iter().zip(q).enumerate() {
        t = t * joint.placement * motion(joint.kind, &joint.axis, qi);
        ws.frames[i] = t;
        ws.axes[i] = t.rotation * joint.axis.into_inner();
        ws.coms[i] = t.transform_point(&joint.com.into()).coords;
    }
    ws.tool = t * robot.tool;
    &ws.tool
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::builtin;

    #[test]
    fn planar_3r_tool_point_matches_trigonometry() {
        let robot = builtin::load("planar-3r").unwrap();
        let mut ws = Workspace::new(&robot);
        let q = [0.3_f64, -0.5_f64, 1.1_f64];
        let tool = forward_kinematics(&robot, &mut ws, &q);
        let (a1, a2, a3) = (0.5, 0.5, 0.1);
        let x = a1 * q[0].cos() + a2 * (q[0] + q[1]).cos() + a3 * (q[0] + q[1] + q[2]).cos();
        let y = a1 * q[0].sin() + a2 * (q[0] + q[1]).sin() + a3 * (q[0] + q[1] + q[2]).sin();
        assert!((tool.translation.x - x).abs() < 1e-12);
        assert!((tool.translation.y - y).abs() < 1e-12);
        assert!(tool.translation.z.abs() < 1e-12);
        let phi = tool.rotation.euler_angles().2;
        assert!((phi - 0.9).abs() < 1e-12);
    }

    #[test]
    fn prismatic_joint_translates_along_its_axis() {
        let robot = builtin::load("planar-pr").unwrap();
        let mut ws = Workspace::new(&robot);
        let a = forward_kinematics(&robot, &mut ws, &[0.2, 0.0])
            .translation
            .vector;
        let b = forward_kinematics(&robot, &mut ws, &[0.5, 0.0])
            .translation
            .vector;
        assert!(((b - a).norm() - 0.3).abs() < 1e-12);
    }
}

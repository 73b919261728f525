//! Forward kinematics of the chain and the tool frame.

use crate::error::Result;
use crate::model::{JointKind, Robot, Workspace};
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};

/// `T_i = T_{i-1} placement_i motion_i(q_i)` with `T_0 = base`, then `T_tool = T_n tool`.
/// Fills the joint frames, world axes and centre-of-mass positions of `ws` and returns the
/// tool pose. `q` holds one value per joint (rad or m), per coordinate where joints are
/// coupled ([`crate::model::Robot::coupling`]); another length is an error. The
/// centre of mass of a massless link is not computed (it is set to the joint origin):
/// nothing weighs it.
///
/// ```
/// use statics::{builtin, forward_kinematics, Workspace};
/// let robot = builtin::load("vertical-2r")?;
/// let mut ws = Workspace::new(&robot);
/// // Stretched out along x: the tool is at l1 + l2 = 1.6 m.
/// let tool = forward_kinematics(&robot, &mut ws, &[0.0, 0.0])?;
/// assert!((tool.translation.x - 1.6).abs() < 1e-12);
/// assert!(forward_kinematics(&robot, &mut ws, &[0.0]).is_err());
/// # Ok::<(), statics::Error>(())
/// ```
pub fn forward_kinematics<'w>(robot: &Robot, ws: &'w mut Workspace, q: &[f64]) -> Result<&'w Isometry3<f64>> {
    crate::model::check_q(robot, q)?;
    Ok(fk_unchecked(robot, ws, q))
}

/// [`forward_kinematics`] for callers that have checked `q`'s length (the kernels).
pub(crate) fn fk_unchecked<'w>(robot: &Robot, ws: &'w mut Workspace, q: &[f64]) -> &'w Isometry3<f64> {
    debug_assert_eq!(q.len(), robot.dof());
    match &robot.coupling {
        None => walk(robot, &robot.joints, q.iter().copied(), ws),
        Some(c) => {
            let values = c
                .follows
                .iter()
                .map(|f| f.multiplier * q[f.coordinate] + f.offset);
            walk(robot, &c.chain, values, ws);
            place_branches(robot, c, ws, q);
            &ws.tool
        }
    }
}

/// The world frame of each branch joint ([`crate::model::Coupling::branches`]) after its
/// motion, from the chain's frames in `ws`.
fn place_branches(robot: &Robot, c: &crate::model::Coupling, ws: &mut Workspace, q: &[f64]) {
    use crate::model::Mount;
    for (k, b) in c.branches.iter().enumerate() {
        let parent = match b.mount {
            Mount::Base => robot.base,
            Mount::Chain(i) => ws.frames[i],
            Mount::Branch(j) => ws.branch_frames[j],
        };
        let before = parent * b.joint.placement;
        let value = b.follow.multiplier * q[b.follow.coordinate] + b.follow.offset;
        ws.branch_frames[k] = match b.joint.kind {
            JointKind::Revolute => before * UnitQuaternion::from_axis_angle(&b.joint.axis, value),
            JointKind::Prismatic => before * Translation3::from(b.joint.axis.into_inner() * value),
        };
    }
}

/// The chain's frames from its joint values, base to tool.
fn walk<'w>(
    robot: &Robot,
    chain: &[crate::model::Joint],
    values: impl Iterator<Item = f64>,
    ws: &'w mut Workspace,
) -> &'w Isometry3<f64> {
    let mut t = robot.base;
    for (i, (joint, qi)) in chain.iter().zip(values).enumerate() {
        // Most placements are pure translations (planar links, DH links without twist) and
        // most axes are z: those cases skip the products with identity and zero entries.
        let pr = &joint.placement.rotation;
        let before = if pr.w == 1.0 && pr.i == 0.0 && pr.j == 0.0 && pr.k == 0.0 {
            Isometry3::from_parts(
                Translation3::from(t.translation.vector + t.rotation * joint.placement.translation.vector),
                t.rotation,
            )
        } else {
            t * joint.placement
        };
        let a = joint.axis.into_inner();
        let about_z = a.x == 0.0 && a.y == 0.0 && a.z == 1.0;
        let r = before.rotation.quaternion();
        let axis = if about_z {
            // Third column of the rotation matrix of r.
            Vector3::new(
                2.0 * (r.i * r.k + r.w * r.j),
                2.0 * (r.j * r.k - r.w * r.i),
                1.0 - 2.0 * (r.i * r.i + r.j * r.j),
            )
        } else {
            before.rotation * a
        };
        // The motion has no translation (revolute) or no rotation (prismatic): composing it
        // by hand skips the multiplications by zero of a general product.
        t = match joint.kind {
            JointKind::Revolute if about_z => {
                let (s, c) = (0.5 * qi).sin_cos();
                // r * (c, 0, 0, s)
                let q = Quaternion::new(
                    r.w * c - r.k * s,
                    r.i * c + r.j * s,
                    r.j * c - r.i * s,
                    r.k * c + r.w * s,
                );
                Isometry3::from_parts(before.translation, UnitQuaternion::new_unchecked(q))
            }
            JointKind::Revolute => Isometry3::from_parts(
                before.translation,
                before.rotation * UnitQuaternion::from_axis_angle(&joint.axis, qi),
            ),
            JointKind::Prismatic => Isometry3::from_parts(
                Translation3::from(before.translation.vector + axis * qi),
                before.rotation,
            ),
        };
        ws.frames[i] = t;
        ws.axes[i] = axis;
        ws.coms[i] = if joint.mass > 0.0 {
            t.transform_point(&joint.com.into()).coords
        } else {
            t.translation.vector
        };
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
        let tool = forward_kinematics(&robot, &mut ws, &q).unwrap();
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
            .unwrap()
            .translation
            .vector;
        let b = forward_kinematics(&robot, &mut ws, &[0.5, 0.0])
            .unwrap()
            .translation
            .vector;
        assert!(((b - a).norm() - 0.3).abs() < 1e-12);
    }
}

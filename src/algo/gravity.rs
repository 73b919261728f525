//! Gravity torques G(q): the joint efforts that hold the arm (and a payload) still.

use crate::model::{Joint, JointKind, Robot, Workspace};
use nalgebra::Vector3;

/// `G(q) = - sum_k J_ck(q)^T m_k g`, plus `- J_v(q)^T m_p g` for a point payload `m_p` at
/// the tool point, after forward kinematics. Computed in O(n) from suffix sums of mass and
/// first moment: for a revolute joint with world axis `z` through `o`,
/// `G_i = - z . ((S_i - M_i o) x g)` with `M_i = sum_{k>=i} m_k`, `S_i = sum_{k>=i} m_k c_k`;
/// for a prismatic joint `G_i = - M_i z . g`. Fills `ws.gravity`.
///
/// ```
/// use statics::algo::gravity::gravity_torques;
/// use statics::{builtin, forward_kinematics, Workspace};
/// // Example B: the vertical 2R arm at (60, -90) deg holds G = (562.3142, 169.9142) N m.
/// let robot = builtin::load("vertical-2r")?;
/// let mut ws = Workspace::new(&robot);
/// forward_kinematics(&robot, &mut ws, &[60_f64.to_radians(), -90_f64.to_radians()])?;
/// gravity_torques(&robot, &mut ws, 0.0);
/// assert!((ws.gravity[0] - 562.3142).abs() < 1e-4 && (ws.gravity[1] - 169.9142).abs() < 1e-4);
/// # Ok::<(), statics::Error>(())
/// ```
pub fn gravity_torques(robot: &Robot, ws: &mut Workspace, payload: f64) {
    match &robot.coupling {
        None => suffix_sums(&robot.joints, robot.gravity, ws, payload, |gravity, i, effort| {
            gravity[i] = effort
        }),
        Some(c) => {
            ws.gravity.fill(0.0);
            // By virtual work a coordinate bears its joints' efforts times their multipliers.
            suffix_sums(&c.chain, robot.gravity, ws, payload, |gravity, i, effort| {
                gravity[c.follows[i].coordinate] += c.follows[i].multiplier * effort;
            });
        }
    }
}

/// The suffix-sum recursion over `chain` (tool to base), handing each joint's effort to
/// `deposit`; generic so that the plain chain's loop has no coupling in it.
fn suffix_sums(
    chain: &[Joint],
    g: Vector3<f64>,
    ws: &mut Workspace,
    payload: f64,
    mut deposit: impl FnMut(&mut [f64], usize, f64),
) {
    let mut mass = payload;
    let mut moment: Vector3<f64> = ws.tool.translation.vector * payload;
    for i in (0..chain.len()).rev() {
        let joint = &chain[i];
        mass += joint.mass;
        moment += ws.coms[i] * joint.mass;
        let z = &ws.axes[i];
        let effort = match joint.kind {
            JointKind::Revolute => {
                let o = ws.frames[i].translation.vector;
                -z.dot(&(moment - o * mass).cross(&g))
            }
            JointKind::Prismatic => -mass * z.dot(&g),
        };
        deposit(ws.gravity.as_mut_slice(), i, effort);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::fk::forward_kinematics;
    use crate::algo::jacobian::com_jacobian;
    use crate::load::builtin;

    /// Example B of the reference: the closed-form gravity torques of the vertical 2R arm.
    #[test]
    fn vertical_2r_matches_closed_form() {
        let robot = builtin::load("vertical-2r").unwrap();
        let mut ws = Workspace::new(&robot);
        let (m1, m2, l1, l2, g) = (100.0, 50.0, 0.8, 0.8, 9.81);
        for (t1, t2) in [(60.0_f64, -90.0_f64), (0.0, 0.0), (-30.0, 145.0)] {
            let (t1, t2) = (t1.to_radians(), t2.to_radians());
            forward_kinematics(&robot, &mut ws, &[t1, t2]).unwrap();
            gravity_torques(&robot, &mut ws, 0.0);
            let c1 = t1.cos();
            let c12 = (t1 + t2).cos();
            let g1 = (m1 / 2.0 + m2) * g * l1 * c1 + m2 / 2.0 * g * l2 * c12;
            let g2 = m2 / 2.0 * g * l2 * c12;
            assert!((ws.gravity[0] - g1).abs() < 1e-9, "{} vs {g1}", ws.gravity[0]);
            assert!((ws.gravity[1] - g2).abs() < 1e-9, "{} vs {g2}", ws.gravity[1]);
        }
        forward_kinematics(&robot, &mut ws, &[60_f64.to_radians(), -90_f64.to_radians()]).unwrap();
        gravity_torques(&robot, &mut ws, 0.0);
        assert!((ws.gravity[0] - 562.3142).abs() < 1e-4);
        assert!((ws.gravity[1] - 169.9142).abs() < 1e-4);
    }

    /// The O(n) suffix-sum form equals the definition with explicit centre-of-mass Jacobians.
    #[test]
    fn suffix_sums_equal_sum_of_com_jacobians() {
        for name in ["puma560", "stanford", "ur5", "planar-pr"] {
            let robot = builtin::load(name).unwrap();
            let mut ws = Workspace::new(&robot);
            let q: Vec<f64> = (0..robot.dof()).map(|i| 0.3 + 0.4 * i as f64).collect();
            forward_kinematics(&robot, &mut ws, &q).unwrap();
            gravity_torques(&robot, &mut ws, 0.0);
            let mut want = nalgebra::DVector::zeros(robot.dof());
            for k in 0..robot.dof() {
                want -= com_jacobian(&robot, &ws, k).transpose() * (robot.gravity * robot.joints[k].mass);
            }
            assert!((&ws.gravity - &want).amax() < 1e-9, "{name}");
        }
    }
}

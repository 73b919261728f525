//! Gravity torques G(q): the joint efforts that hold the arm (and a payload) still.

use crate::model::{Coupling, Joint, JointKind, Mount, Robot, Workspace};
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
    gravity_torques_of(robot, ws, payload, &[0.0; 3]);
}

/// [`gravity_torques`] with the payload's centre of mass `com` away from the tool point, in
/// tool axes (m): the payload then weighs at `tool * com`.
pub fn gravity_torques_of(robot: &Robot, ws: &mut Workspace, payload: f64, com: &[f64; 3]) {
    let at = if payload == 0.0 || *com == [0.0; 3] {
        ws.tool.translation.vector
    } else {
        ws.tool.transform_point(&nalgebra::Point3::from(*com)).coords
    };
    match &robot.coupling {
        None => suffix_sums(
            &robot.joints,
            robot.gravity,
            ws,
            (payload, at),
            |gravity, i, effort| gravity[i] = effort,
        ),
        Some(c) => {
            ws.gravity.fill(0.0);
            if !c.branches.is_empty() {
                branch_efforts(c, robot.gravity, ws);
            }
            // By virtual work a coordinate bears its joints' efforts times their multipliers.
            suffix_sums(
                &c.chain,
                robot.gravity,
                ws,
                (payload, at),
                |gravity, i, effort| {
                    gravity[c.follows[i].coordinate] += c.follows[i].multiplier * effort;
                },
            );
        }
    }
}

/// The effort that gravity asks of a joint with world axis `z` through `o` that carries
/// `mass` with first moment `moment` (world).
fn joint_effort(
    kind: JointKind,
    z: &Vector3<f64>,
    o: &Vector3<f64>,
    mass: f64,
    moment: &Vector3<f64>,
    g: &Vector3<f64>,
) -> f64 {
    match kind {
        JointKind::Revolute => -z.dot(&(moment - o * mass).cross(g)),
        JointKind::Prismatic => -mass * z.dot(g),
    }
}

/// The branches' share of G: each branch joint's own effort (from the links it moves,
/// children included) goes to its coordinate times its multiplier; what hangs from each
/// chain link is left in `ws.branch_loads` for the chain's suffix sums.
fn branch_efforts(c: &Coupling, g: Vector3<f64>, ws: &mut Workspace) {
    ws.branch_loads.fill((0.0, Vector3::zeros()));
    for (k, b) in c.branches.iter().enumerate() {
        let f = &ws.branch_frames[k];
        let com = f.transform_point(&b.joint.com.into()).coords;
        ws.branch_subtree[k] = (b.joint.mass, com * b.joint.mass);
    }
    // Children come after their parents: from the last, each hands its load up.
    for (k, b) in c.branches.iter().enumerate().rev() {
        let (mass, moment) = ws.branch_subtree[k];
        let f = &ws.branch_frames[k];
        let z = f.rotation * b.joint.axis.into_inner();
        let effort = joint_effort(b.joint.kind, &z, &f.translation.vector, mass, &moment, &g);
        ws.gravity[b.follow.coordinate] += b.follow.multiplier * effort;
        let into = match b.mount {
            Mount::Base => continue,
            Mount::Chain(i) => &mut ws.branch_loads[i],
            Mount::Branch(j) => &mut ws.branch_subtree[j],
        };
        into.0 += mass;
        into.1 += moment;
    }
}

/// The suffix-sum recursion over `chain` (tool to base), handing each joint's effort to
/// `deposit`; generic so that the plain chain's loop has no coupling in it.
fn suffix_sums(
    chain: &[Joint],
    g: Vector3<f64>,
    ws: &mut Workspace,
    (payload, at): (f64, Vector3<f64>),
    mut deposit: impl FnMut(&mut [f64], usize, f64),
) {
    let mut mass = payload;
    let mut moment: Vector3<f64> = at * payload;
    for i in (0..chain.len()).rev() {
        let joint = &chain[i];
        mass += joint.mass;
        moment += ws.coms[i] * joint.mass;
        // Empty unless coupled joints move links off the chain.
        if let Some((m, s)) = ws.branch_loads.get(i) {
            mass += m;
            moment += s;
        }
        let z = &ws.axes[i];
        let effort = joint_effort(joint.kind, z, &ws.frames[i].translation.vector, mass, &moment, &g);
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

//! Force capacity under joint effort limits: how hard the tool can push along a direction,
//! and how heavy a payload it can hold, with gravity held.

use super::fk::forward_kinematics;
use super::gravity::{gravity_torques, gravity_torques_of};
use super::jacobian::tool_jacobian;
use crate::error::{Error, Result};
use crate::model::{Frame, Robot, Workspace};
use nalgebra::{Vector3, Vector6};

/// The largest wrench magnitude along a direction, and what limits it.
#[derive(Debug, Clone)]
pub struct Capacity {
    /// Largest `s >= 0` with `|G + J^T (s d)| <= tau_max` for every joint (N, N m, or a mix
    /// for a mixed direction).
    pub magnitude: f64,
    /// Index of the joint that reaches its limit first.
    pub limiting_joint: usize,
    /// `|tau_i| / tau_max_i` of every joint at that magnitude.
    pub utilisation: Vec<f64>,
}

/// Every joint's `tau_max`, or an error naming the first joint without one.
pub fn effort_limits(robot: &Robot) -> Result<Vec<f64>> {
    effort_limits_for(robot, "capacity needs")
}

/// Every joint's effort range [tau_min, tau_max] (`tau_min` -tau_max unless given), or an
/// error naming the first joint without a limit and what `needs` it.
pub fn effort_ranges_for(robot: &Robot, needs: &str) -> Result<Vec<(f64, f64)>> {
    effort_limits_for(robot, needs)?;
    Ok(robot.joints.iter().filter_map(|j| j.effort_range()).collect())
}

/// [`effort_limits`], the error saying what `needs` them ("the polytope needs").
pub fn effort_limits_for(robot: &Robot, needs: &str) -> Result<Vec<f64>> {
    robot
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| {
            j.tau_max.ok_or_else(|| {
                Error::input(format!(
                    "joint {} ({}) of {} has no tau_max: {needs} every joint's effort limit",
                    i + 1,
                    j.name,
                    robot.name
                ))
            })
        })
        .collect()
}

/// Solves `max s >= 0 s.t. lo_i <= g_i + s a_i <= hi_i` joint by joint: each joint with
/// `a_i != 0` bounds s by `(hi_i - g_i) / a_i` (a_i > 0) or `(lo_i - g_i) / a_i` (a_i < 0).
/// A joint with `|a_i| <= NULL_RTOL |J|` does not feel the direction: round-off leaves about
/// 1e-16 |J| where the true value is zero, and a real lever arm is far above 1e-9 |J|.
pub const NULL_RTOL: f64 = 1e-9;

/// `jnorm` is the size of the Jacobian (its Frobenius norm), the scale against which an
/// `a_i` counts as zero; `ranges` each joint's [tau_min, tau_max].
fn largest_scale(robot: &Robot, g: &[f64], a: &[f64], ranges: &[(f64, f64)], jnorm: f64) -> Result<Capacity> {
    for (i, (gi, (lo, hi))) in g.iter().zip(ranges).enumerate() {
        if gi > hi || gi < lo {
            let (name, bound) = if gi > hi {
                ("tau_max", *hi)
            } else {
                ("tau_min", *lo)
            };
            return Err(Error::NoSolution(format!(
                "joint {} ({}) cannot even hold the arm here: its gravity torque {gi:.4} exceeds its {name} {bound}",
                i + 1,
                robot.joints[i].name
            )));
        }
    }
    let mut best: Option<(f64, usize)> = None;
    for (i, ((gi, ai), (lo, hi))) in g.iter().zip(a).zip(ranges).enumerate() {
        if ai.abs() <= NULL_RTOL * jnorm || *ai == 0.0 {
            continue;
        }
        let s = if *ai > 0.0 { (hi - gi) / ai } else { (lo - gi) / ai };
        if best.is_none_or(|(b, _)| s < b) {
            best = Some((s, i));
        }
    }
    let Some((magnitude, limiting_joint)) = best else {
        return Err(Error::NoSolution(
            "no joint resists this direction here (J^T d = 0, a singular direction): the capacity is unbounded"
                .into(),
        ));
    };
    let utilisation = g
        .iter()
        .zip(a)
        .zip(ranges)
        .map(|((gi, ai), (lo, hi))| {
            let t = gi + magnitude * ai;
            if t >= 0.0 {
                t / hi
            } else {
                t / lo
            }
        })
        .collect();
    Ok(Capacity {
        magnitude,
        limiting_joint,
        utilisation,
    })
}

/// Capacity along `direction` (6 components, forces then moments, in `frame` axes;
/// normalised where it is forces alone or moments alone, taken as given where it mixes them,
/// the capacity then a multiple of it) at `q`, with gravity and a `payload` at the tool held.
///
/// ```
/// use statics::algo::capacity::capacity;
/// use statics::{builtin, Frame, Workspace};
/// // The PR arm's lift pushes straight up until a joint reaches its tau_max.
/// let robot = builtin::load("planar-pr")?;
/// let mut ws = Workspace::new(&robot);
/// let up = nalgebra::Vector6::new(0.0, 1.0, 0.0, 0.0, 0.0, 0.0);
/// let c = capacity(&robot, &mut ws, &[0.4, 30_f64.to_radians()], &up, Frame::World, 0.0)?;
/// assert!(c.magnitude > 0.0 && (c.utilisation[c.limiting_joint] - 1.0).abs() < 1e-9);
/// # Ok::<(), statics::Error>(())
/// ```
pub fn capacity(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    direction: &Vector6<f64>,
    frame: Frame,
    payload: f64,
) -> Result<Capacity> {
    capacity_of(robot, ws, q, direction, frame, payload, &[0.0; 3])
}

/// [`capacity`] with the payload's centre of mass `com` off the tool point (tool axes, m).
pub fn capacity_of(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    direction: &Vector6<f64>,
    frame: Frame,
    payload: f64,
    com: &[f64; 3],
) -> Result<Capacity> {
    let limits = effort_ranges_for(robot, "capacity needs")?;
    let norm = direction.norm();
    if norm == 0.0 || !norm.is_finite() {
        return Err(Error::input("the direction is zero; name at least one component"));
    }
    // A direction of forces and moments together has no length (N and N m do not add): it
    // is taken as given, and the capacity is the largest multiple of it.
    let mixed = direction.fixed_rows::<3>(0).norm() > 0.0 && direction.fixed_rows::<3>(3).norm() > 0.0;
    let d = if mixed { *direction } else { direction / norm };
    forward_kinematics(robot, ws, q)?;
    tool_jacobian(robot, ws, frame);
    gravity_torques_of(robot, ws, payload, com);
    let a: Vec<f64> = (0..robot.dof()).map(|i| ws.jacobian.column(i).dot(&d)).collect();
    largest_scale(robot, ws.gravity.as_slice(), &a, &limits, ws.jacobian.norm())
}

/// The heaviest point payload the arm holds still at `q` (kg): the capacity along `-g`
/// (world axes), divided by `|g|`. `None` when no joint feels a weight at the tool (no
/// gravity, or joint axes along it, as for an arm in the horizontal plane).
pub fn payload_capacity(robot: &Robot, ws: &mut Workspace, q: &[f64]) -> Result<Option<(f64, Capacity)>> {
    let g = robot.gravity;
    if g.norm() == 0.0 {
        return Ok(None);
    }
    let limits = effort_ranges_for(robot, "capacity needs")?;
    let up: Vector3<f64> = -g / g.norm();
    let d = Vector6::new(up.x, up.y, up.z, 0.0, 0.0, 0.0);
    forward_kinematics(robot, ws, q)?;
    tool_jacobian(robot, ws, Frame::World);
    gravity_torques(robot, ws, 0.0);
    let a: Vec<f64> = (0..robot.dof()).map(|i| ws.jacobian.column(i).dot(&d)).collect();
    let jnorm = ws.jacobian.norm();
    if a.iter().all(|v| v.abs() <= NULL_RTOL * jnorm) {
        return Ok(None);
    }
    let cap = largest_scale(robot, ws.gravity.as_slice(), &a, &limits, jnorm)?;
    Ok(Some((cap.magnitude / g.norm(), cap)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Joint 1 within +-30, joint 2 within +-5.
    const RANGES: [(f64, f64); 2] = [(-30.0, 30.0), (-5.0, 5.0)];

    #[test]
    fn scale_is_limited_by_the_tightest_joint() {
        let robot = crate::load::builtin::load("planar-pr").unwrap();
        // Joint 1: g = 10, a = 2, T = 30 -> s <= 10; joint 2: g = -1, a = -1, T = 5 -> s <= 4.
        let c = largest_scale(&robot, &[10.0, -1.0], &[2.0, -1.0], &RANGES, 1.0).unwrap();
        assert_eq!(c.limiting_joint, 1);
        assert!((c.magnitude - 4.0).abs() < 1e-12);
        assert!((c.utilisation[1] - 1.0).abs() < 1e-12 && (c.utilisation[0] - 18.0 / 30.0).abs() < 1e-12);
        assert!(largest_scale(&robot, &[40.0, 0.0], &[1.0, 1.0], &RANGES, 1.0).is_err());
        assert!(largest_scale(&robot, &[0.0, 0.0], &[0.0, 0.0], &RANGES, 1.0).is_err());
        // Round-off of a null direction (1e-16 of |J|) is no lever arm.
        assert!(largest_scale(&robot, &[0.0, 0.0], &[3e-16, 0.0], &RANGES, 1.0).is_err());
    }
}

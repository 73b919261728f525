//! Motor currents and effort uncertainty (section 6.4.1). Open-loop force control sets the
//! motor currents that give the joint efforts tau = J^T F + G; reading a wrench back from
//! currents is as uncertain as the gearbox friction. Both directions use the drive's
//! `tau = N * eta * kt * i`.

use crate::algo::torques::check_tau;
use crate::error::{Error, Result};
use crate::model::Robot;

/// The effort per ampere of every joint, or an error naming the first without a torque
/// constant.
fn per_ampere(robot: &Robot) -> Result<Vec<f64>> {
    robot
        .joints
        .iter()
        .enumerate()
        .map(|(k, j)| {
            j.drive.effort_per_ampere().ok_or_else(|| {
                Error::input(format!(
                    "joint {} ({}) has no torque_constant: currents need every joint's motor (torque_constant, and gear_ratio and efficiency where not 1)",
                    k + 1,
                    j.name
                ))
            })
        })
        .collect()
}

/// Refuses a robot with a joint whose motor is not described (what currents need), so a
/// batch can say so once instead of at every row.
pub fn check_motors(robot: &Robot) -> Result<()> {
    per_ampere(robot).map(|_| ())
}

/// The motor currents (A) that make the joints exert `tau`: `i = tau / (N eta kt)`.
pub fn currents(robot: &Robot, tau: &[f64]) -> Result<Vec<f64>> {
    check_tau(robot, tau)?;
    Ok(per_ampere(robot)?.iter().zip(tau).map(|(k, t)| t / k).collect())
}

/// The currents (A) that make joint efforts `tau` given each drive's friction: the effort is
/// within `friction` of `N eta kt i`, so `i` lies in `[(tau - friction), (tau + friction)] /
/// (N eta kt)` (ends in increasing order).
///
/// ```
/// use statics::algo::drive::current_bands;
/// use statics::load::yaml::parse;
/// let robot = parse("name: one\nconvention: planar\njoints:\n  - {type: revolute, a: 1, \
///     gear_ratio: 100, torque_constant: 0.05, efficiency: 0.8, friction: 2}\n", "one")?;
/// // 4 N m per ampere: 10 N m within 2 N m needs 2 A to 3 A.
/// assert_eq!(current_bands(&robot, &[10.0])?, vec![(2.0, 3.0)]);
/// # Ok::<(), statics::Error>(())
/// ```
pub fn current_bands(robot: &Robot, tau: &[f64]) -> Result<Vec<(f64, f64)>> {
    check_tau(robot, tau)?;
    Ok(per_ampere(robot)?
        .iter()
        .zip(tau)
        .zip(&robot.joints)
        .map(|((k, t), j)| {
            let (a, b) = ((t - j.drive.friction) / k, (t + j.drive.friction) / k);
            (a.min(b), a.max(b))
        })
        .collect())
}

/// The joint efforts that motor currents `i` (A) produce: `tau = N eta kt i`.
pub fn efforts(robot: &Robot, currents: &[f64]) -> Result<Vec<f64>> {
    crate::model::check_len(robot, currents, robot.dof(), "motor currents", "joints")?;
    Ok(per_ampere(robot)?
        .iter()
        .zip(currents)
        .map(|(k, i)| k * i)
        .collect())
}

/// Half-widths of the intervals the true joint efforts lie in: each joint's friction band
/// when the efforts come from motor currents (a joint torque sensor sits after the
/// gearbox, so its reading has no such band), plus `measurement` (per joint) where given.
pub fn effort_bands(robot: &Robot, from_currents: bool, measurement: Option<&[f64]>) -> Result<Vec<f64>> {
    if let Some(m) = measurement {
        crate::model::check_len(robot, m, robot.dof(), "effort errors", "joints")?;
        if let Some((k, e)) = m.iter().enumerate().find(|(_, e)| !(e.is_finite() && **e >= 0.0)) {
            return Err(Error::input(format!(
                "the effort error of joint {} is {e}: it must be zero or positive",
                k + 1
            )));
        }
    }
    Ok(robot
        .joints
        .iter()
        .enumerate()
        .map(|(k, j)| {
            let friction = if from_currents { j.drive.friction } else { 0.0 };
            friction + measurement.map_or(0.0, |m| m[k])
        })
        .collect())
}

/// The exact worst-case half-width of each output of a map that is linear in the efforts,
/// given its sensitivity `columns` (column i: the change of every output per unit of
/// effort i) and the effort half-widths `bands`: `err_k = sum_i |d_ki| e_i`.
pub fn worst_case(columns: &[Vec<f64>], bands: &[f64]) -> Vec<f64> {
    let outputs = columns.first().map_or(0, Vec::len);
    (0..outputs)
        .map(|k| columns.iter().zip(bands).map(|(c, e)| c[k].abs() * e).sum())
        .collect()
}

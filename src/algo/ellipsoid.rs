//! Force ellipsoid and manipulability: the wrenches a unit joint-effort norm can balance.

use super::fk::forward_kinematics;
use super::jacobian::tool_jacobian;
use crate::error::Result;
use crate::model::{Frame, Robot, Workspace};
use nalgebra::DVector;

/// One principal axis of the force ellipsoid `F^T (J J^T) F <= 1`.
#[derive(Debug, Clone)]
pub struct Axis {
    /// Unit direction in task components (world or tool axes).
    pub direction: DVector<f64>,
    /// Half-length: the wrench balanced per unit joint-effort norm, `1 / sigma` (infinite
    /// along a singular direction).
    pub force_per_effort: f64,
    /// The matching singular value of J (velocity per unit joint rate).
    pub sigma: f64,
}

/// The force ellipsoid at one configuration.
#[derive(Debug, Clone)]
pub struct Ellipsoid {
    /// Axes from the largest force (smallest sigma) to the smallest.
    pub axes: Vec<Axis>,
    /// Yoshikawa's `sqrt(det(J J^T))`.
    pub manipulability: f64,
    /// `sigma_max / sigma_min`, infinite at a singularity.
    pub condition: f64,
    /// True when some direction takes no joint effort (sigma = 0).
    pub singular: bool,
}

/// Principal axes of the force ellipsoid at `q` from the SVD `J = U S V^T` (J padded with
/// zero columns when it has fewer columns than rows, so that U is square): the axes are U's
/// columns with semi-axes `1 / sigma_i`. A singular value at or below
/// [`crate::algo::linalg::RANK_RTOL`] of the largest is zero: the arm balances any wrench
/// along it without effort. An SVD of J itself, not an eigen-decomposition of `J J^T`, keeps
/// the small singular values accurate (the latter squares the condition number).
///
/// With `length` L, moments are measured in units of force at that lever arm: the
/// ellipsoid is that of `(f, m / L)`, found from J with its angular rows scaled by L. Without
/// it, a 6-D ellipsoid mixes N and N m as they are.
pub fn force_ellipsoid_scaled(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    frame: Frame,
    length: Option<f64>,
) -> Result<Ellipsoid> {
    forward_kinematics(robot, ws, q)?;
    tool_jacobian(robot, ws, frame);
    let mut j = ws.task_jacobian.clone();
    if let Some(l) = length {
        if !(l.is_finite() && l > 0.0) {
            return Err(crate::Error::input(format!(
                "the characteristic length {l} m must be a finite number > 0"
            )));
        }
        for (r, c) in robot.task_space.components().iter().enumerate() {
            if !c.is_linear() {
                j.row_mut(r).scale_mut(l);
            }
        }
    }
    let (m, n) = j.shape();
    let padded = if n < m {
        j.clone().resize_horizontally(m, 0.0)
    } else {
        j.clone()
    };
    let svd = padded.svd(true, false);
    let Some(u) = svd.u else {
        return Err(crate::Error::input("the SVD of the Jacobian did not converge"));
    };
    let s = &svd.singular_values;
    let smax = s.iter().copied().fold(0.0, f64::max);
    let mut axes: Vec<Axis> = (0..m)
        .map(|k| {
            let mut sigma = s.get(k).copied().unwrap_or(0.0);
            if sigma <= zero_below(smax, m, n) {
                sigma = 0.0;
            }
            let mut direction: DVector<f64> = u.column(k).into_owned();
            // A sign convention makes the output reproducible: largest component positive.
            let imax = direction.iamax();
            if direction[imax] < 0.0 {
                direction = -direction;
            }
            Axis {
                direction,
                force_per_effort: if sigma > 0.0 { 1.0 / sigma } else { f64::INFINITY },
                sigma,
            }
        })
        .collect();
    axes.sort_by(|a, b| a.sigma.total_cmp(&b.sigma));
    let singular = axes.first().is_none_or(|a| a.sigma == 0.0);
    let manipulability = if m <= n {
        axes.iter().map(|a| a.sigma).product()
    } else {
        0.0
    };
    let condition = match (axes.first(), axes.last()) {
        (Some(lo), Some(hi)) if lo.sigma > 0.0 => hi.sigma / lo.sigma,
        _ => f64::INFINITY,
    };
    Ok(Ellipsoid {
        axes,
        manipulability,
        condition,
        singular,
    })
}

/// [`force_ellipsoid_scaled`] without a characteristic length.
pub fn force_ellipsoid(robot: &Robot, ws: &mut Workspace, q: &[f64], frame: Frame) -> Result<Ellipsoid> {
    force_ellipsoid_scaled(robot, ws, q, frame, None)
}

fn zero_below(smax: f64, m: usize, n: usize) -> f64 {
    crate::algo::linalg::RANK_RTOL * smax * m.max(n) as f64
}

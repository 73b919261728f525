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

/// Principal axes of the force ellipsoid at `q` from the SVD `J = U S V^T`: the
/// eigenvectors of `(J J^T)^-1` are U's columns, with semi-axes `1 / sigma_i`. Rows of J
/// beyond its rank have sigma = 0: the arm balances any wrench along them.
pub fn force_ellipsoid(robot: &Robot, ws: &mut Workspace, q: &[f64], frame: Frame) -> Result<Ellipsoid> {
    forward_kinematics(robot, ws, q)?;
    tool_jacobian(robot, ws, frame);
    let j = &ws.task_jacobian;
    let m = j.nrows();
    // J J^T is m x m and symmetric: its eigen-decomposition gives U and sigma^2, including
    // the zero directions when J has fewer columns than rows.
    let jjt = j * j.transpose();
    let eig = jjt.symmetric_eigen();
    let smax = eig.eigenvalues.iter().cloned().fold(0.0, f64::max).sqrt();
    let mut axes: Vec<Axis> = (0..m)
        .map(|k| {
            let lambda = eig.eigenvalues[k].max(0.0);
            let mut sigma = lambda.sqrt();
            if sigma <= smax * 1e-12 {
                sigma = 0.0;
            }
            let mut direction: DVector<f64> = eig.eigenvectors.column(k).into_owned();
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
    let manipulability = if m <= j.ncols() {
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

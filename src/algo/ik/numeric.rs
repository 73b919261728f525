//! The numerical solver: damped least squares (Levenberg-Marquardt) on the task-space
//! error, clamped to the joint limits, from a seed or from deterministic restarts spread
//! over the joint ranges. Allocation-free once its workspace exists.

use super::IkWorkspace;
use crate::algo::fk::fk_unchecked;
use crate::algo::jacobian::tool_jacobian;
use crate::algo::linalg::cholesky_solve;
use crate::model::transform::wrap_angle;
use crate::model::{Frame, JointKind, Robot, Workspace};
use nalgebra::Isometry3;
use std::f64::consts::PI;

/// Task-space error `target - current` after forward kinematics: positions for the linear
/// components, the rotation vector of `R_target R^T` (world axes) for the angular ones; with
/// rz alone among them (a heading), the difference of the tool's yaw angles, so that a
/// tool the arm holds upside down (roll 180 deg, a SCARA's quill) still meets a yaw.
/// Returns its norm; `e` must hold one slot per task component.
pub(super) fn task_error(robot: &Robot, ws: &Workspace, target: &Isometry3<f64>, e: &mut [f64; 6]) -> f64 {
    let dp = target.translation.vector - ws.tool.translation.vector;
    let mut dr = (target.rotation * ws.tool.rotation.inverse()).scaled_axis();
    // (A planar arm turns about z alone, where both measures agree.)
    if !robot.planar && robot.task_space.heading_only() {
        dr.z = wrap_angle(yaw(&target.rotation) - yaw(&ws.tool.rotation));
    }
    let mut sum = 0.0;
    for (k, c) in robot.task_space.components().iter().enumerate() {
        let r = c.row();
        e[k] = if r < 3 { dp[r] } else { dr[r - 3] };
        sum += e[k] * e[k];
    }
    sum.sqrt()
}

/// The heading of a rotation: the yaw of R = Rz(yaw) Ry(pitch) Rx(roll), from the direction of
/// its x axis in the x-y plane.
fn yaw(r: &nalgebra::UnitQuaternion<f64>) -> f64 {
    let x = r * nalgebra::Vector3::x();
    x.y.atan2(x.x)
}

fn range_of(robot: &Robot, i: usize) -> (f64, f64) {
    let j = &robot.joints[i];
    j.limits.unwrap_or(match j.kind {
        JointKind::Revolute => (-PI, PI),
        JointKind::Prismatic => (0.0, 1.0),
    })
}

/// Clamps into the joint limits, where a joint has them.
fn clamp_to_limits(robot: &Robot, q: &mut [f64]) {
    for (j, v) in robot.joints.iter().zip(q.iter_mut()) {
        if let Some((lo, hi)) = j.limits {
            *v = v.clamp(lo, hi);
        }
    }
}

/// Levenberg-Marquardt from `iws.q`: `dq = J^T (J J^T + lambda^2 I)^-1 e`, each step
/// clamped to the joint limits and kept only if it lowers the error. Leaves the best q in
/// `iws.q` and returns its error norm.
#[allow(clippy::needless_range_loop)]
pub(super) fn descend(
    robot: &Robot,
    ws: &mut Workspace,
    iws: &mut IkWorkspace,
    target: &Isometry3<f64>,
    opts: &super::IkOptions,
) -> f64 {
    let m = robot.task_space.len();
    let n = robot.dof();
    let mut e = [0.0; 6];
    clamp_to_limits(robot, &mut iws.q);
    fk_unchecked(robot, ws, &iws.q);
    let mut err = task_error(robot, ws, target, &mut e);
    let mut lambda = 1e-3;
    for _ in 0..opts.max_iterations {
        // Also stops on a NaN error, which no step can improve.
        let converged = err <= opts.tolerance || err.is_nan();
        if converged {
            break;
        }
        fk_unchecked(robot, ws, &iws.q);
        tool_jacobian(robot, ws, Frame::World);
        task_error(robot, ws, target, &mut e);
        iws.jac.copy_from(&ws.task_jacobian);
        let j = &iws.jac;
        let mut improved = false;
        while lambda < 1e8 {
            let mut a = [[0.0; 6]; 6];
            for r in 0..m {
                for c in 0..=r {
                    let mut s = 0.0;
                    for k in 0..n {
                        s += j[(r, k)] * j[(c, k)];
                    }
                    a[r][c] = s;
                    a[c][r] = s;
                }
                a[r][r] += lambda * lambda;
            }
            let mut y = e;
            if cholesky_solve(&mut a, &mut y, m) {
                for k in 0..n {
                    let mut s = 0.0;
                    for r in 0..m {
                        s += j[(r, k)] * y[r];
                    }
                    iws.dq[k] = s;
                }
                for k in 0..n {
                    iws.trial[k] = iws.q[k] + iws.dq[k];
                }
                clamp_to_limits(robot, &mut iws.trial);
                fk_unchecked(robot, ws, &iws.trial);
                let mut e_trial = [0.0; 6];
                let trial_err = task_error(robot, ws, target, &mut e_trial);
                if trial_err < err {
                    iws.q.copy_from_slice(&iws.trial);
                    err = trial_err;
                    lambda = (lambda * 0.1).max(1e-12);
                    improved = true;
                    break;
                }
            }
            lambda *= 10.0;
        }
        if !improved {
            break;
        }
    }
    err
}

/// The i-th start of the restart sequence: a Halton point over the joint ranges, after a
/// first start at the middle of every range.
pub(super) fn start(robot: &Robot, k: usize, out: &mut [f64]) {
    const PRIMES: [u64; 12] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37];
    for (i, v) in out.iter_mut().enumerate() {
        let (lo, hi) = range_of(robot, i);
        let u = if k == 0 {
            0.5
        } else {
            let base = PRIMES[i % PRIMES.len()];
            let (mut f, mut r, mut idx) = (1.0, 0.0, k as u64);
            while idx > 0 {
                f /= base as f64;
                r += f * (idx % base) as f64;
                idx /= base;
            }
            r
        };
        *v = lo + (hi - lo) * u;
    }
}

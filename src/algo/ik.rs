//! Inverse kinematics: joint values that put the tool at a target pose, compared on the
//! robot's task-space components only. Closed form for planar 2R and 3R arms (both elbow
//! branches); damped least squares (Levenberg-Marquardt) with joint limits and deterministic
//! restarts for every other robot. A failure is reported, never a wrong q.

use super::fk::forward_kinematics;
use super::jacobian::tool_jacobian;
use super::planar::PlanarArm;
use crate::error::{Error, Result};
use crate::model::{Frame, JointKind, Robot, Workspace};
use nalgebra::{DMatrix, Isometry3};
use std::f64::consts::PI;

/// Which of the two planar elbow branches to take.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Elbow {
    /// The branch of textbook example 6.1: theta2 < 0 when reaching along +x.
    #[default]
    Up,
    Down,
}

#[derive(Debug, Clone)]
pub struct IkOptions {
    pub elbow: Elbow,
    /// Start the numerical search here (and prefer the solution nearest to it).
    pub seed: Option<Vec<f64>>,
    /// Largest accepted task-space error norm (m and rad mixed).
    pub tolerance: f64,
    pub max_iterations: usize,
    /// Starts tried after the seed, spread over the joint ranges.
    pub restarts: usize,
}

impl Default for IkOptions {
    fn default() -> IkOptions {
        IkOptions {
            elbow: Elbow::Up,
            seed: None,
            tolerance: 1e-12,
            max_iterations: 100,
            restarts: 64,
        }
    }
}

/// One inverse kinematics answer.
#[derive(Debug, Clone)]
pub struct IkSolution {
    pub q: Vec<f64>,
    /// Task-space position error, m.
    pub position_error: f64,
    /// Task-space orientation error, rad.
    pub orientation_error: f64,
}

/// Preallocated scratch for the numerical solver, so a warm-started solve never allocates.
#[derive(Debug, Clone)]
pub struct IkWorkspace {
    q: Vec<f64>,
    trial: Vec<f64>,
    dq: Vec<f64>,
    /// Copy of the task Jacobian at `q`, kept while trial steps overwrite the workspace.
    jac: DMatrix<f64>,
    planar: Option<PlanarArm>,
}

impl IkWorkspace {
    pub fn new(robot: &Robot) -> IkWorkspace {
        let n = robot.dof();
        IkWorkspace {
            q: vec![0.0; n],
            trial: vec![0.0; n],
            dq: vec![0.0; n],
            jac: DMatrix::zeros(robot.task_space.len(), n),
            planar: PlanarArm::from_robot(robot),
        }
    }

    /// True when this robot is solved in closed form.
    pub fn closed_form(&self) -> bool {
        self.planar.is_some()
    }
}

/// Task-space error `target - current` after forward kinematics: positions for the linear
/// components, the rotation vector of `R_target R^T` (world axes) for the angular ones.
/// Returns its norm; `e` must hold one slot per task component.
fn task_error(robot: &Robot, ws: &Workspace, target: &Isometry3<f64>, e: &mut [f64; 6]) -> f64 {
    let dp = target.translation.vector - ws.tool.translation.vector;
    let dr = (target.rotation * ws.tool.rotation.inverse()).scaled_axis();
    let mut sum = 0.0;
    for (k, c) in robot.task_space.components().iter().enumerate() {
        let r = c.row();
        e[k] = if r < 3 { dp[r] } else { dr[r - 3] };
        sum += e[k] * e[k];
    }
    sum.sqrt()
}

/// Position and orientation error norms of `q` for the target.
pub fn residual(robot: &Robot, ws: &mut Workspace, target: &Isometry3<f64>, q: &[f64]) -> (f64, f64) {
    forward_kinematics(robot, ws, q);
    let mut e = [0.0; 6];
    task_error(robot, ws, target, &mut e);
    let (mut p, mut o) = (0.0, 0.0);
    for (k, c) in robot.task_space.components().iter().enumerate() {
        if c.is_linear() {
            p += e[k] * e[k];
        } else {
            o += e[k] * e[k];
        }
    }
    (p.sqrt(), o.sqrt())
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

/// Brings revolute angles into (-pi, pi] where the limits allow, so that equal
/// configurations compare equal.
pub fn normalize(robot: &Robot, q: &mut [f64]) {
    for (j, v) in robot.joints.iter().zip(q.iter_mut()) {
        if j.kind != JointKind::Revolute {
            continue;
        }
        let wrapped = wrap_angle(*v);
        let ok = j.limits.is_none_or(|(lo, hi)| wrapped >= lo && wrapped <= hi);
        if ok {
            *v = wrapped;
        }
    }
}

/// An angle in (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    let w = a.rem_euclid(2.0 * PI);
    if w > PI {
        w - 2.0 * PI
    } else {
        w
    }
}

/// Solves `A y = b` for a small symmetric positive definite `A` (m x m, row-major in a 6x6
/// array) by Cholesky, in place; false when A is not positive definite.
// Index loops mirror the textbook recurrences of the factorisation.
#[allow(clippy::needless_range_loop)]
fn cholesky_solve(a: &mut [[f64; 6]; 6], b: &mut [f64; 6], m: usize) -> bool {
    for j in 0..m {
        let mut d = a[j][j];
        for k in 0..j {
            d -= a[j][k] * a[j][k];
        }
        if d.is_nan() || d <= 0.0 {
            return false;
        }
        let d = d.sqrt();
        a[j][j] = d;
        for i in j + 1..m {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * a[j][k];
            }
            a[i][j] = s / d;
        }
    }
    for i in 0..m {
        let mut s = b[i];
        for k in 0..i {
            s -= a[i][k] * b[k];
        }
        b[i] = s / a[i][i];
    }
    for i in (0..m).rev() {
        let mut s = b[i];
        for k in i + 1..m {
            s -= a[k][i] * b[k];
        }
        b[i] = s / a[i][i];
    }
    true
}

/// Levenberg-Marquardt from `iws.q`: `dq = J^T (J J^T + lambda^2 I)^-1 e`, each step
/// clamped to the joint limits and kept only if it lowers the error. Leaves the best q in
/// `iws.q` and returns its error norm.
#[allow(clippy::needless_range_loop)]
fn descend(
    robot: &Robot,
    ws: &mut Workspace,
    iws: &mut IkWorkspace,
    target: &Isometry3<f64>,
    opts: &IkOptions,
) -> f64 {
    let m = robot.task_space.len();
    let n = robot.dof();
    let mut e = [0.0; 6];
    clamp_to_limits(robot, &mut iws.q);
    forward_kinematics(robot, ws, &iws.q);
    let mut err = task_error(robot, ws, target, &mut e);
    let mut lambda = 1e-3;
    for _ in 0..opts.max_iterations {
        // Also stops on a NaN error, which no step can improve.
        let converged = err <= opts.tolerance || err.is_nan();
        if converged {
            break;
        }
        forward_kinematics(robot, ws, &iws.q);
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
                forward_kinematics(robot, ws, &iws.trial);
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
fn start(robot: &Robot, k: usize, out: &mut [f64]) {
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

fn within_limits(robot: &Robot, q: &[f64]) -> Option<usize> {
    robot.joints.iter().zip(q).position(|(j, v)| {
        j.limits
            .is_some_and(|(lo, hi)| *v < lo - 1e-12 || *v > hi + 1e-12)
    })
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// One configuration reaching `target`: the closed form's `opts.elbow` branch, or the
/// numerical solution from `opts.seed` (falling back to the restarts, then preferring the
/// solution nearest the seed). Writes the answer into `q`.
pub fn solve(
    robot: &Robot,
    ws: &mut Workspace,
    iws: &mut IkWorkspace,
    target: &Isometry3<f64>,
    opts: &IkOptions,
    q: &mut [f64],
) -> Result<()> {
    if let Some(arm) = &iws.planar {
        arm.solve(target, opts.elbow, q)?;
        if let Some(i) = within_limits(robot, q) {
            return Err(Error::NoSolution(format!(
                "the elbow-{} solution puts joint {} ({}) outside its limits; try the other --elbow",
                match opts.elbow {
                    Elbow::Up => "up",
                    Elbow::Down => "down",
                },
                i + 1,
                robot.joints[i].name
            )));
        }
        return Ok(());
    }
    if let Some(seed) = &opts.seed {
        iws.q.copy_from_slice(seed);
        if descend(robot, ws, iws, target, opts) <= opts.tolerance {
            normalize(robot, &mut iws.q);
            q.copy_from_slice(&iws.q);
            return Ok(());
        }
    }
    let mut best: Option<(f64, Vec<f64>)> = None;
    let mut best_err = f64::INFINITY;
    for k in 0..=opts.restarts {
        start(robot, k, &mut iws.q);
        let err = descend(robot, ws, iws, target, opts);
        best_err = best_err.min(err);
        if err <= opts.tolerance {
            normalize(robot, &mut iws.q);
            let Some(seed) = &opts.seed else {
                q.copy_from_slice(&iws.q);
                return Ok(());
            };
            let d = max_abs_diff(&iws.q, seed);
            if best.as_ref().is_none_or(|(bd, _)| d < *bd) {
                best = Some((d, iws.q.clone()));
            }
        }
    }
    match best {
        Some((_, sol)) => {
            q.copy_from_slice(&sol);
            Ok(())
        }
        None => Err(no_solution(robot, best_err, opts)),
    }
}

fn no_solution(robot: &Robot, best_err: f64, opts: &IkOptions) -> Error {
    Error::NoSolution(format!(
        "no joint values within the limits of {} reach the pose (smallest task-space error \
         {best_err:.3e} after {} starts); it may be out of reach",
        robot.name,
        opts.restarts + 1
    ))
}

/// Every distinct configuration found for `target`: both elbows in closed form, else the
/// distinct converged results of the seed and all restarts. Empty is an error.
pub fn solve_all(
    robot: &Robot,
    ws: &mut Workspace,
    iws: &mut IkWorkspace,
    target: &Isometry3<f64>,
    opts: &IkOptions,
) -> Result<Vec<IkSolution>> {
    let mut found: Vec<Vec<f64>> = Vec::new();
    let push = |q: &[f64], found: &mut Vec<Vec<f64>>| {
        if !found.iter().any(|f| max_abs_diff(f, q) < 1e-6) {
            found.push(q.to_vec());
        }
    };
    let mut first_err = None;
    if let Some(arm) = &iws.planar {
        let mut q = vec![0.0; robot.dof()];
        for elbow in [Elbow::Up, Elbow::Down] {
            match arm.solve(target, elbow, &mut q) {
                Ok(()) if within_limits(robot, &q).is_none() => push(&q, &mut found),
                Ok(()) => {}
                Err(e) => {
                    first_err.get_or_insert(e);
                }
            }
        }
    } else {
        let mut best_err = f64::INFINITY;
        let seeds = opts.seed.iter().count();
        for k in 0..seeds + opts.restarts + 1 {
            match (&opts.seed, k) {
                (Some(seed), 0) => iws.q.copy_from_slice(seed),
                _ => start(robot, k - seeds, &mut iws.q),
            }
            let err = descend(robot, ws, iws, target, opts);
            best_err = best_err.min(err);
            if err <= opts.tolerance {
                normalize(robot, &mut iws.q);
                let q = iws.q.clone();
                push(&q, &mut found);
            }
        }
        if found.is_empty() {
            first_err = Some(no_solution(robot, best_err, opts));
        }
    }
    if found.is_empty() {
        return Err(first_err.unwrap_or_else(|| {
            Error::NoSolution("every solution lies outside the joint limits".to_string())
        }));
    }
    Ok(found
        .into_iter()
        .map(|q| {
            let (position_error, orientation_error) = residual(robot, ws, target, &q);
            IkSolution {
                q,
                position_error,
                orientation_error,
            }
        })
        .collect())
}

/// Runs the numerical solver even where a closed form exists: for cross-checks.
pub fn solve_numerically(
    robot: &Robot,
    ws: &mut Workspace,
    target: &Isometry3<f64>,
    opts: &IkOptions,
    q: &mut [f64],
) -> Result<()> {
    let mut iws = IkWorkspace::new(robot);
    iws.planar = None;
    solve(robot, ws, &mut iws, target, opts, q)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_solves_spd_systems() {
        let mut a = [[0.0; 6]; 6];
        a[0][0] = 4.0;
        a[0][1] = 2.0;
        a[1][0] = 2.0;
        a[1][1] = 3.0;
        let mut b = [2.0, 1.0, 0.0, 0.0, 0.0, 0.0];
        assert!(cholesky_solve(&mut a, &mut b, 2));
        // 4x + 2y = 2, 2x + 3y = 1 -> x = 0.5, y = 0.
        assert!((b[0] - 0.5).abs() < 1e-15 && b[1].abs() < 1e-15);
        let mut s = [[0.0; 6]; 6];
        s[0][0] = -1.0;
        assert!(!cholesky_solve(&mut s, &mut [1.0; 6], 1));
    }

    #[test]
    fn angles_wrap_into_half_open_interval() {
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(0.5) - 0.5).abs() < 1e-15);
    }
}

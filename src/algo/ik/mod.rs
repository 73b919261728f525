//! Inverse kinematics: joint values that put the tool at a target pose, compared on the
//! robot's task-space components only. Closed form for planar 2R and 3R arms (both elbow
//! branches) and for 6R arms that decompose into subproblems (a spherical wrist, or three
//! parallel axes: every solution, see `analytic`); damped least squares
//! (Levenberg-Marquardt) with joint limits and deterministic restarts for every other robot.
//! A failure is reported, never a wrong q.

pub mod analytic;
pub mod choice;
mod numeric;
pub mod planar;
mod subproblem;

use self::analytic::{Analytic, Solutions};
use self::numeric::{descend, start, task_error};
use self::planar::PlanarArm;
use crate::algo::fk::fk_unchecked;
use crate::error::{Error, Result};
use crate::model::transform::wrap_angle;
use crate::model::{Robot, Workspace};
use nalgebra::{DMatrix, Isometry3};
use std::sync::atomic::{AtomicBool, Ordering};

/// Which of the two planar elbow branches to take.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Elbow {
    /// The branch of textbook example 6.1: theta2 < 0 when reaching along +x.
    #[default]
    Up,
    /// The other branch.
    Down,
}

/// How the inverse kinematics solver works: elbow branch, seed, tolerance and effort.
#[derive(Debug, Clone)]
pub struct IkOptions {
    /// Elbow branch of the closed-form planar solution.
    pub elbow: Elbow,
    /// Start the numerical search here, and prefer the solution nearest to it (without a
    /// seed: nearest to the robot's home configuration).
    pub seed: Option<Vec<f64>>,
    /// Take the solution the seed leads to, or search for the nearest one.
    pub strategy: Strategy,
    /// A redundant arm's `solve_all` keeps at most this many well-separated solutions.
    pub max_solutions: usize,
    /// Largest accepted task-space error norm (m and rad mixed).
    pub tolerance: f64,
    /// Damped least-squares iterations per start.
    pub max_iterations: usize,
    /// Starts tried after the seed, spread over the joint ranges.
    pub restarts: usize,
    /// Raised from elsewhere (a Ctrl-C handler) to give up between starts: one search
    /// can take many milliseconds, and a stop should not wait for it.
    pub cancel: Option<&'static AtomicBool>,
}

impl IkOptions {
    /// Fails with [`Error::Cancelled`] once `cancel` is raised.
    fn check_cancel(&self) -> Result<()> {
        match self.cancel {
            Some(flag) if flag.load(Ordering::Relaxed) => Err(Error::Cancelled),
            _ => Ok(()),
        }
    }
}

impl Default for IkOptions {
    fn default() -> IkOptions {
        IkOptions {
            elbow: Elbow::Up,
            seed: None,
            tolerance: 1e-12,
            max_iterations: 100,
            restarts: 64,
            strategy: Strategy::Nearest,
            max_solutions: 8,
            cancel: None,
        }
    }
}

/// How [`solve`] picks among the solutions of a pose.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Strategy {
    /// The solution nearest to the seed (or to the home configuration) among every start
    /// that converges: the rule for a single pose.
    #[default]
    Nearest,
    /// The solution the seed leads to when it converges (else as `Nearest`): the rule for
    /// a path of poses, where each starts from the last and the branch stays continuous.
    Continue,
}

/// One inverse kinematics answer.
#[derive(Debug, Clone)]
pub struct IkSolution {
    /// Joint values, internal units.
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
    /// What the last target's orientation fixed for the planar solver.
    tool_pose: Option<planar::ToolPose>,
    /// The 6R decomposition, where the arm has one.
    analytic: Option<Analytic>,
    /// The decomposition's last solutions.
    found: Solutions,
    /// Those of them that reach the pose within the limits.
    kept: Vec<[f64; 6]>,
    /// Their position and orientation errors.
    kept_error: Vec<(f64, f64)>,
    /// True when the last pose solved by decomposition was singular (a free angle).
    pub singular: bool,
}

impl IkWorkspace {
    /// Scratch space for `robot`, with its closed-form solver where it has one.
    pub fn new(robot: &Robot) -> IkWorkspace {
        let n = robot.dof();
        IkWorkspace {
            q: vec![0.0; n],
            trial: vec![0.0; n],
            dq: vec![0.0; n],
            jac: DMatrix::zeros(robot.task_space.len(), n),
            planar: PlanarArm::from_robot(robot),
            tool_pose: None,
            analytic: Analytic::from_robot(robot),
            found: Solutions::default(),
            kept: Vec::with_capacity(8),
            kept_error: Vec::with_capacity(8),
            singular: false,
        }
    }

    /// True when this robot is solved in closed form.
    pub fn closed_form(&self) -> bool {
        self.planar.is_some() || self.analytic.is_some()
    }

    /// True when the closed form's branch is the caller's choice (the planar elbow), so a
    /// path of poses has nothing to carry from one solve to the next; a 6R decomposition
    /// picks the solution nearest the last one and does.
    pub fn branch_fixed(&self) -> bool {
        self.planar.is_some()
    }

    /// How this robot's poses are solved, in words (`statics check` shows it).
    pub fn method(&self) -> String {
        if self.planar.is_some() {
            "closed form (a planar arm: both elbow branches)".into()
        } else if let Some(a) = &self.analytic {
            format!(
                "every solution in closed form, by subproblems ({})",
                a.class.describe()
            )
        } else {
            "numerical search from many starts (the chain fits no closed form this tool has)".into()
        }
    }

    /// The decomposition a 6R arm is solved by, if any.
    pub fn analytic_class(&self) -> Option<analytic::Class> {
        self.analytic.as_ref().map(|a| a.class)
    }
}

/// Brings each angle of `q` within its joint's limits by whole turns where that is possible;
/// false when some joint cannot be.
fn fit_limits(robot: &Robot, q: &mut [f64]) -> bool {
    use std::f64::consts::TAU;
    robot.joints.iter().zip(q.iter_mut()).all(|(j, v)| {
        let Some((lo, hi)) = j.limits else {
            return true;
        };
        let inside = |x: f64| x >= lo - 1e-12 && x <= hi + 1e-12;
        if inside(*v) {
            return true;
        }
        let turns = ((lo - *v) / TAU).ceil();
        let moved = *v + turns * TAU;
        if inside(moved) {
            *v = moved;
            true
        } else {
            false
        }
    })
}

/// The decomposition's solutions of `target` within the limits, each reaching it to the
/// tolerance (polished by the numerical solver where rounding left more), into `iws.kept`.
/// False when the robot has no decomposition. Allocation-free once warm.
fn analytic_solutions(
    robot: &Robot,
    ws: &mut Workspace,
    iws: &mut IkWorkspace,
    target: &Isometry3<f64>,
    opts: &IkOptions,
) -> bool {
    let Some(a) = &iws.analytic else {
        return false;
    };
    a.solve(target, &mut iws.found);
    iws.singular = iws.found.singular;
    iws.kept.clear();
    iws.kept_error.clear();
    for k in 0..iws.found.q.len() {
        let Some((q, error)) = checked(robot, ws, iws, target, opts, k) else {
            continue;
        };
        if !iws.kept.iter().any(|f| choice::same(robot, f, &q)) {
            iws.kept.push(q);
            iws.kept_error.push(error);
        }
    }
    true
}

/// The decomposition's solution `k` if it reaches `target` to the tolerance (polished by
/// the numerical solver where rounding left more) within the limits (a turn added where
/// that fits them), with its position and orientation errors.
fn checked(
    robot: &Robot,
    ws: &mut Workspace,
    iws: &mut IkWorkspace,
    target: &Isometry3<f64>,
    opts: &IkOptions,
    k: usize,
) -> Option<([f64; 6], (f64, f64))> {
    let q = iws.found.q[k];
    let mut error = residual(robot, ws, target, &q);
    iws.q.copy_from_slice(&q);
    // A NaN error is no pass.
    let passes = |e: f64| e <= opts.tolerance;
    if !passes(error.0.hypot(error.1)) {
        if !passes(descend(robot, ws, iws, target, opts)) {
            return None;
        }
        let polished = iws.q.clone();
        error = residual(robot, ws, target, &polished);
    }
    let mut q = [0.0; 6];
    q.copy_from_slice(&iws.q);
    fit_limits(robot, &mut q).then_some((q, error))
}

/// The decomposition's solution of `target` nearest the reference, into `q`: candidates are
/// checked nearest first and the first that passes is the answer, the same as the nearest
/// of all that pass ([`analytic_solutions`]) without checking the others (a turn added to
/// fit the limits changes no distance). `None` when the robot has no decomposition.
fn nearest_decomposed(
    robot: &Robot,
    ws: &mut Workspace,
    iws: &mut IkWorkspace,
    target: &Isometry3<f64>,
    opts: &IkOptions,
    q: &mut [f64],
) -> Option<Result<()>> {
    let a = iws.analytic.as_ref()?;
    a.solve(target, &mut iws.found);
    iws.singular = iws.found.singular;
    let n = iws.found.q.len();
    let mut dist = [f64::NAN; 16];
    if n > dist.len() {
        return None;
    }
    let reference = choice::reference(robot, opts.seed.as_deref(), &[0.0; 6]);
    for (d, found) in dist.iter_mut().zip(&iws.found.q) {
        *d = choice::distance(robot, found, reference);
    }
    // Nearest first; of equals, the solver's first (as the nearest of all would be).
    while let Some(k) = (0..n)
        .filter(|&k| !dist[k].is_nan())
        .reduce(|b, k| if dist[k] < dist[b] { k } else { b })
    {
        dist[k] = f64::NAN;
        if let Some((best, _)) = checked(robot, ws, iws, target, opts, k) {
            q.copy_from_slice(&best);
            return Some(Ok(()));
        }
    }
    Some(Err(if n == 0 {
        out_of_reach(robot)
    } else {
        Error::NoSolution("every solution lies outside the joint limits".to_string())
    }))
}

/// Position and orientation error norms of `q` for the target.
pub fn residual(robot: &Robot, ws: &mut Workspace, target: &Isometry3<f64>, q: &[f64]) -> (f64, f64) {
    fk_unchecked(robot, ws, q);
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

/// Brings revolute angles into (-pi, pi] where the limits allow, so that equal
/// configurations compare equal.
pub fn normalize(robot: &Robot, q: &mut [f64]) {
    for (i, (j, v)) in robot.joints.iter().zip(q.iter_mut()).enumerate() {
        if !robot.periodic(i) {
            continue;
        }
        let wrapped = wrap_angle(*v);
        let ok = j.limits.is_none_or(|(lo, hi)| wrapped >= lo && wrapped <= hi);
        if ok {
            *v = wrapped;
        }
    }
}

fn within_limits(robot: &Robot, q: &[f64]) -> Option<usize> {
    robot.joints.iter().zip(q).position(|(j, v)| {
        j.limits
            .is_some_and(|(lo, hi)| *v < lo - 1e-12 || *v > hi + 1e-12)
    })
}

/// One configuration reaching `target`: the closed form's `opts.elbow` branch, or the
/// numerical solution from `opts.seed` (falling back to the restarts, then preferring the
/// solution nearest the seed). Writes the answer into `q`.
///
/// ```
/// use statics::algo::ik::{solve, IkWorkspace};
/// use statics::{builtin, forward_kinematics, IkOptions, Workspace};
/// // A pose of the PUMA 560 reached by some joint values is found again.
/// let robot = builtin::load("puma560")?;
/// let mut ws = Workspace::new(&robot);
/// let q0 = [0.1, 0.5, -1.2, 0.3, 0.4, 0.2];
/// let target = *forward_kinematics(&robot, &mut ws, &q0)?;
/// let mut q = [0.0; 6];
/// solve(&robot, &mut ws, &mut IkWorkspace::new(&robot), &target, &IkOptions::default(), &mut q)?;
/// let reached = *forward_kinematics(&robot, &mut ws, &q)?;
/// assert!((reached.translation.vector - target.translation.vector).norm() < 1e-9);
/// # Ok::<(), statics::Error>(())
/// ```
pub fn solve(
    robot: &Robot,
    ws: &mut Workspace,
    iws: &mut IkWorkspace,
    target: &Isometry3<f64>,
    opts: &IkOptions,
    q: &mut [f64],
) -> Result<()> {
    check_lengths(robot, opts, q)?;
    solve_unchecked(robot, ws, iws, target, opts, q)
}

/// The error for a closed-form solution `q` on the `elbow` branch that leaves a joint's
/// limits, if it does.
#[inline]
pub(crate) fn branch_outside_limits(robot: &Robot, q: &[f64], elbow: Elbow) -> Option<Error> {
    let i = within_limits(robot, q)?;
    Some(Error::NoSolution(format!(
        "the elbow-{} solution puts joint {} ({}) outside its limits; try the other elbow branch",
        match elbow {
            Elbow::Up => "up",
            Elbow::Down => "down",
        },
        i + 1,
        robot.joints[i].name
    )))
}

/// [`solve`] for callers that checked the lengths once (a sweep's points).
pub(crate) fn solve_unchecked(
    robot: &Robot,
    ws: &mut Workspace,
    iws: &mut IkWorkspace,
    target: &Isometry3<f64>,
    opts: &IkOptions,
    q: &mut [f64],
) -> Result<()> {
    if let Some(arm) = &iws.planar {
        arm.solve_frames(target, opts.elbow, q, &mut iws.tool_pose)?;
        return branch_outside_limits(robot, q, opts.elbow).map_or(Ok(()), Err);
    }
    if let Some(solved) = nearest_decomposed(robot, ws, iws, target, opts, q) {
        return solved;
    }
    if analytic_solutions(robot, ws, iws, target, opts) {
        // More candidates than the short list holds (never seen): all checked, the nearest.
        let reference = choice::reference(robot, opts.seed.as_deref(), &[0.0; 6]);
        let nearest = iws.kept.iter().min_by(|a, b| {
            choice::distance(robot, &a[..], reference).total_cmp(&choice::distance(robot, &b[..], reference))
        });
        return match nearest {
            Some(best) => {
                q.copy_from_slice(best);
                Ok(())
            }
            None if iws.found.q.is_empty() => Err(out_of_reach(robot)),
            None => Err(Error::NoSolution(
                "every solution lies outside the joint limits".to_string(),
            )),
        };
    }
    if let (Some(seed), Strategy::Continue) = (&opts.seed, opts.strategy) {
        iws.q.copy_from_slice(seed);
        if descend(robot, ws, iws, target, opts) <= opts.tolerance {
            normalize(robot, &mut iws.q);
            q.copy_from_slice(&iws.q);
            return Ok(());
        }
    }
    // The nearest to the reference among the reference's own descent and every restart.
    let zeros = vec![0.0; robot.dof()];
    let reference = choice::reference(robot, opts.seed.as_deref(), &zeros).to_vec();
    let mut best: Option<(f64, Vec<f64>)> = None;
    let mut best_err = f64::INFINITY;
    for k in 0..=opts.restarts + 1 {
        opts.check_cancel()?;
        match k {
            0 => iws.q.copy_from_slice(&reference),
            _ => start(robot, k - 1, &mut iws.q),
        }
        let err = descend(robot, ws, iws, target, opts);
        best_err = best_err.min(err);
        if err <= opts.tolerance && within_limits(robot, &iws.q).is_none() {
            normalize(robot, &mut iws.q);
            let d = choice::distance(robot, &iws.q, &reference);
            if best.as_ref().is_none_or(|(bd, _)| d < *bd - 1e-9) {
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

/// The output and the seed must hold one value per joint.
fn check_lengths(robot: &Robot, opts: &IkOptions, q: &[f64]) -> Result<()> {
    crate::algo::torques::check_q(robot, q)?;
    if let Some(seed) = &opts.seed {
        crate::algo::torques::check_q(robot, seed)?;
    }
    Ok(())
}

/// No solution of the decomposition: the pose is out of reach whatever the limits.
fn out_of_reach(robot: &Robot) -> Error {
    Error::NoSolution(format!(
        "no joint values of {} reach the pose (solved in closed form): it is out of reach",
        robot.name
    ))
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
    if let Some(seed) = &opts.seed {
        crate::algo::torques::check_q(robot, seed)?;
    }
    let mut found: Vec<Vec<f64>> = Vec::new();
    let push = |q: &[f64], found: &mut Vec<Vec<f64>>| {
        if !found.iter().any(|f| choice::same(robot, f, q)) {
            found.push(q.to_vec());
        }
    };
    let zeros = vec![0.0; robot.dof()];
    let reference = choice::reference(robot, opts.seed.as_deref(), &zeros).to_vec();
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
    } else if analytic_solutions(robot, ws, iws, target, opts) {
        if !iws.kept.is_empty() {
            return Ok(analytic_set(robot, iws, &reference));
        }
        if iws.found.q.is_empty() {
            first_err = Some(out_of_reach(robot));
        }
    } else {
        let mut best_err = f64::INFINITY;
        for k in 0..opts.restarts + 2 {
            opts.check_cancel()?;
            match k {
                0 => iws.q.copy_from_slice(&reference),
                _ => start(robot, k - 1, &mut iws.q),
            }
            let err = descend(robot, ws, iws, target, opts);
            best_err = best_err.min(err);
            if err <= opts.tolerance && within_limits(robot, &iws.q).is_none() {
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
    Ok(
        choice::representatives(robot, found, &reference, opts.max_solutions)
            .into_iter()
            .map(|q| {
                let (position_error, orientation_error) = residual(robot, ws, target, &q);
                IkSolution {
                    q,
                    position_error,
                    orientation_error,
                }
            })
            .collect(),
    )
}

/// The decomposition's kept solutions, nearest the reference first (as
/// [`choice::representatives`] orders them: a 6R arm is not redundant), with the errors
/// measured when they were kept (a turn added to fit the limits changes no pose).
fn analytic_set(robot: &Robot, iws: &IkWorkspace, reference: &[f64]) -> Vec<IkSolution> {
    let mut order: Vec<usize> = (0..iws.kept.len()).collect();
    order.sort_by(|&a, &b| {
        choice::distance(robot, &iws.kept[a], reference).total_cmp(&choice::distance(
            robot,
            &iws.kept[b],
            reference,
        ))
    });
    order
        .into_iter()
        .map(|k| IkSolution {
            q: iws.kept[k].to_vec(),
            position_error: iws.kept_error[k].0,
            orientation_error: iws.kept_error[k].1,
        })
        .collect()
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
    iws.analytic = None;
    solve(robot, ws, &mut iws, target, opts, q)
}

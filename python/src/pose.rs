//! A pose as numbers, in the robot's pose components, solved as the command line solves it:
//! one pose's every solution, or a path of poses' chosen solutions, with the solver's
//! scratch space kept by the robot between calls.

use rayon::prelude::*;
use statics::algo::ik::{self, IkSolution, IkWorkspace};
use statics::input::pose::PoseComp;
use statics::input::pose::{components, PoseTemplate};
use statics::query::ik_answer::{path_through, solve_every};
use statics::query::{IkAnswer, PoseGoal};
use statics::{AngleUnit, Evaluator, IkOptions, Robot, Workspace};
use std::sync::Mutex;

/// Poses per task when a batch is solved on every core: enough to pay for the hand-over.
const POSES_PER_TASK: usize = 64;

/// The IK solver's scratch space (and with it the arm's classification), built once per
/// robot and handed to one caller at a time: a call no longer builds it again.
#[derive(Default)]
pub struct IkScratch(Mutex<Vec<(Workspace, IkWorkspace)>>);

impl IkScratch {
    fn with<R>(&self, robot: &Robot, f: impl FnOnce(&mut Workspace, &mut IkWorkspace) -> R) -> R {
        let taken = self.0.lock().ok().and_then(|mut free| free.pop());
        let (mut ws, mut iws) = taken.unwrap_or_else(|| (Workspace::new(robot), IkWorkspace::new(robot)));
        let r = f(&mut ws, &mut iws);
        if let Ok(mut free) = self.0.lock() {
            free.push((ws, iws));
        }
        r
    }
}

/// A pose's goal: `values` are the robot's pose components in order (radians).
fn goal(
    robot: &Robot,
    comps: &[PoseComp],
    values: &[f64],
    seed: Option<Vec<f64>>,
) -> statics::Result<PoseGoal> {
    if values.len() != comps.len() {
        let names: Vec<&str> = comps.iter().map(|c| c.name()).collect();
        return Err(statics::Error::input(format!(
            "pose: {} takes {} numbers ({}), but {} were given",
            robot.name,
            comps.len(),
            names.join(", "),
            values.len()
        )));
    }
    if let Some(v) = values.iter().find(|v| !v.is_finite()) {
        return Err(statics::Error::input(format!("pose: {v} is not a finite number")));
    }
    let pairs: Vec<(String, f64)> = comps
        .iter()
        .map(|c| c.name().to_string())
        .zip(values.iter().copied())
        .collect();
    let target = PoseTemplate::from_pairs(robot, &pairs, None, AngleUnit::Radians)?.target(None);
    Ok(PoseGoal {
        target,
        ik: IkOptions {
            seed,
            ..IkOptions::default()
        },
        unit: AngleUnit::Radians,
    })
}

/// Every solution of the pose `values`, the chosen one first.
pub fn solve_all(
    robot: &Robot,
    scratch: &IkScratch,
    values: &[f64],
    seed: Option<Vec<f64>>,
) -> statics::Result<IkAnswer> {
    let goal = goal(robot, &components(robot)?, values, seed)?;
    scratch.with(robot, |ws, iws| solve_every(robot, ws, iws, &goal))
}

/// Every solution of each pose (rows of `m` numbers), each chosen-first, on every core.
pub fn solve_each(
    robot: &Robot,
    scratch: &IkScratch,
    poses: &[f64],
    m: usize,
) -> statics::Result<Vec<statics::Result<IkAnswer>>> {
    let comps = components(robot)?;
    Ok(poses
        .par_chunks(m * POSES_PER_TASK)
        .flat_map_iter(|task| {
            scratch.with(robot, |ws, iws| {
                task.chunks(m)
                    .map(|p| goal(robot, &comps, p, None).and_then(|g| solve_every(robot, ws, iws, &g)))
                    .collect::<Vec<_>>()
            })
        })
        .collect())
}

/// The rows of a batch without a solution, and why.
pub type Unsolved = Vec<(usize, statics::Error)>;

/// The chosen solution of each pose of a path (rows of `m` numbers), each continuing from
/// the one before as a pose sweep does, flat row after row (NaN where a pose has none), and
/// the failed rows with why. An arm solved by decomposition has its poses' solution sets
/// found on every core and the path taken through them after; any other is solved pose by
/// pose, each search starting from the last answer.
pub fn along(
    robot: &Robot,
    scratch: &IkScratch,
    poses: &[f64],
    m: usize,
    seed: Option<Vec<f64>>,
) -> statics::Result<(Vec<f64>, Unsolved)> {
    let comps = components(robot)?;
    let n = robot.dof();
    let rows = poses.len() / m.max(1);
    let mut out = vec![f64::NAN; rows * n];
    let mut failed = Vec::new();
    let decomposed = scratch.with(robot, |_, iws| iws.analytic_class().is_some());
    if decomposed {
        let sets: Vec<statics::Result<Vec<IkSolution>>> = poses
            .par_chunks(m * POSES_PER_TASK)
            .flat_map_iter(|task| {
                scratch.with(robot, |ws, iws| {
                    task.chunks(m)
                        .map(|p| {
                            goal(robot, &comps, p, None)
                                .and_then(|g| ik::solve_all(robot, ws, iws, &g.target, &g.ik))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        let choices = {
            let views: Vec<Option<&[IkSolution]>> = sets.iter().map(|s| s.as_deref().ok()).collect();
            path_through(robot, &views, seed.as_deref())
        };
        for (k, (set, chosen)) in sets.into_iter().zip(choices).enumerate() {
            match (set, chosen) {
                (Ok(set), Some(c)) => out[k * n..(k + 1) * n].copy_from_slice(&set[c].q),
                (Err(e), _) => failed.push((k, e)),
                (Ok(_), None) => failed.push((k, statics::Error::NoSolution("no solution".into()))),
            }
        }
        return Ok((out, failed));
    }
    // The first search starts from `seed` (else the restarts), each later one from the
    // answer before.
    let mut eval = Evaluator::tracking(robot);
    for (k, (p, q)) in poses.chunks(m).zip(out.chunks_mut(n)).enumerate() {
        let solved = goal(robot, &comps, p, seed.clone()).and_then(|g| eval.solve_pose(&g, q));
        if let Err(e) = solved {
            q.fill(f64::NAN);
            failed.push((k, e));
        }
    }
    Ok((out, failed))
}

//! Every solution of a pose goal, the one the other commands would use for it first.

use super::answer::IkAnswer;
use super::tracker::SeedTracker;
use super::PoseGoal;
use crate::algo::ik::{self, IkWorkspace};
use crate::error::Result;
use crate::model::{Robot, Workspace};

/// Every solution of `goal`, the one that `torques --pose` would use first, with scratch
/// space the caller keeps (an [`crate::Evaluator`] keeps its own): what `statics ik` answers.
pub fn solve_every(
    robot: &Robot,
    ws: &mut Workspace,
    iws: &mut IkWorkspace,
    goal: &PoseGoal,
) -> Result<IkAnswer> {
    every_solution(robot, ws, iws, goal, None)
}

/// [`solve_every`], the first solution the one `tracker`'s path continues to, when there
/// is one.
pub(crate) fn every_solution(
    robot: &Robot,
    ws: &mut Workspace,
    iws: &mut IkWorkspace,
    goal: &PoseGoal,
    tracker: Option<&mut SeedTracker>,
) -> Result<IkAnswer> {
    let mut solutions = ik::solve_all(robot, ws, iws, &goal.target, &goal.ik)?;
    let decomposed = iws.analytic_class().is_some();
    let singular = decomposed && iws.singular;
    let chosen = match tracker {
        // Off a path, a decomposed arm's pose is solved into the solution nearest the
        // reference, which `solve_all` put first: no second solve.
        None if decomposed => (!solutions.is_empty()).then_some(0),
        tracker => {
            let mut q = vec![0.0; robot.dof()];
            let solved = match tracker {
                Some(t) => t.solve(robot, ws, iws, &goal.target, &goal.ik, &mut q),
                None => ik::solve(robot, ws, iws, &goal.target, &goal.ik, &mut q),
            };
            solved.ok().and_then(|()| nearest_solution(robot, &solutions, &q))
        }
    };
    if let Some(k) = chosen {
        let s = solutions.remove(k);
        solutions.insert(0, s);
    }
    Ok(IkAnswer {
        solutions,
        closed_form: iws.closed_form(),
        singular,
        redundant: ik::choice::redundant(robot),
        chosen_first: chosen.is_some(),
    })
}

/// The index of the solution that is `q` (revolute joints compared modulo a turn, within
/// 1e-6 rad or m), if one is.
fn nearest_solution(robot: &Robot, solutions: &[ik::IkSolution], q: &[f64]) -> Option<usize> {
    let turn = std::f64::consts::TAU;
    let distance = |s: &ik::IkSolution| {
        robot
            .joints
            .iter()
            .zip(s.q.iter().zip(q))
            .map(|(j, (a, b))| match j.kind {
                crate::model::JointKind::Revolute => {
                    let d = (a - b).rem_euclid(turn);
                    d.min(turn - d)
                }
                crate::model::JointKind::Prismatic => (a - b).abs(),
            })
            .fold(0.0, f64::max)
    };
    solutions
        .iter()
        .enumerate()
        .map(|(k, s)| (k, distance(s)))
        .filter(|(_, d)| *d < 1e-6)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(k, _)| k)
}

/// Along a path of poses, which solution of each pose's set the path takes: the nearest to
/// the one taken before (the first pose's, to `seed`, else the robot's home), so that
/// the path stays on one branch. A pose without solutions leaves the path where it was.
/// For an arm solved by decomposition ([`IkWorkspace::analytic_class`]) this is what a
/// tracking [`crate::Evaluator`] takes pose by pose; the sets can be found in any order, on
/// any thread.
pub fn path_through(
    robot: &Robot,
    sets: &[Option<&[ik::IkSolution]>],
    seed: Option<&[f64]>,
) -> Vec<Option<usize>> {
    let zeros = vec![0.0; robot.dof()];
    let mut at: Vec<f64> = ik::choice::reference(robot, seed, &zeros).to_vec();
    sets.iter()
        .map(|set| {
            let set = set.filter(|s| !s.is_empty())?;
            let (k, _) = set
                .iter()
                .map(|s| ik::choice::distance(robot, &s.q, &at))
                .enumerate()
                .min_by(|a, b| a.1.total_cmp(&b.1))?;
            at.copy_from_slice(&set[k].q);
            Some(k)
        })
        .collect()
}

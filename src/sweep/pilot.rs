//! Seeds for the chunks of a numerical-IK pose sweep, so that they can run in parallel and
//! still follow one branch of the solutions.
//!
//! Walked one point at a time, each solve starts from the answer before and the branch stays
//! continuous. A chunk that started afresh could land on another elbow or wrist. So before
//! the chunks run, a pilot walks the path from the first point to every chunk's first point
//! in steps of [`STRIDE`] points, each solved from the step before. A step is trusted when
//! it agrees with the same stretch walked in two halves; where the two disagree (the path
//! is near a fold, or a long step jumped), the stretch is walked in halves, down to single
//! points if need be, which is exactly the one-point-at-a-time walk. The seeds depend only
//! on the sweep, never on the number of threads, so the rows are the same on any machine.

use super::{Sweep, Swept};
use crate::algo::ik::{self, IkOptions, IkWorkspace, Strategy};
use crate::model::Workspace;
use nalgebra::Isometry3;
use std::sync::atomic::{AtomicBool, Ordering};

/// Points per pilot step: small enough that a step rarely needs refining, large enough that
/// the pilot costs about 1 % of the sweep.
pub(super) const STRIDE: u64 = 256;

/// Two solutions of one pose are the same branch when no joint differs by more than this
/// (rad or m); converged solutions of one pose on one branch agree far more closely.
const SAME: f64 = 1e-6;

struct Walker<'s, 'r> {
    sweep: &'s Sweep<'r>,
    ws: Workspace,
    iws: IkWorkspace,
    /// The caller's options, for points solved before any answer exists.
    first: IkOptions,
    /// The same, continuing from a seed.
    next: IkOptions,
    q: Vec<f64>,
    /// The last point solved and its answer.
    last: Option<(u64, Vec<f64>)>,
}

impl Walker<'_, '_> {
    fn target(&self, i: u64) -> Option<Isometry3<f64>> {
        match &self.sweep.swept {
            Swept::Pose { comp, template, .. } => {
                Some(template.target(Some((*comp, self.sweep.range.value(i)))))
            }
            Swept::Joint { .. } => None,
        }
    }

    /// Point `i` solved from `seed` (else from the caller's options), if it has a solution.
    fn solve(&mut self, i: u64, seed: Option<&[f64]>) -> Option<Vec<f64>> {
        let target = self.target(i)?;
        let robot = self.sweep.robot;
        let opts = match seed {
            Some(s) => {
                let carried = self.next.seed.get_or_insert_with(Vec::new);
                carried.clear();
                carried.extend_from_slice(s);
                &self.next
            }
            None => &self.first,
        };
        ik::solve_unchecked(robot, &mut self.ws, &mut self.iws, &target, opts, &mut self.q).ok()?;
        Some(self.q.clone())
    }

    /// Walks from point `from` (already handled) to point `to`, leaving the last solved
    /// point in `self.last`.
    fn walk(&mut self, from: u64, to: u64) {
        let seed = self.last.as_ref().map(|(_, q)| q.clone());
        if to - from == 1 || seed.is_none() {
            // Single points; and before any answer exists, every point is a fresh start,
            // as in the walk one point at a time.
            for i in from + 1..=to {
                let seed = self.last.as_ref().map(|(_, q)| q.clone());
                if let Some(q) = self.solve(i, seed.as_deref()) {
                    self.last = Some((i, q));
                }
            }
            return;
        }
        let mid = from + (to - from) / 2;
        let direct = self.solve(to, seed.as_deref());
        let halves = self
            .solve(mid, seed.as_deref())
            .and_then(|m| self.solve(to, Some(&m)));
        if let (Some(a), Some(b)) = (&direct, &halves) {
            if a.iter().zip(b).all(|(x, y)| (x - y).abs() <= SAME) {
                self.last = halves.map(|q| (to, q));
                return;
            }
        }
        self.walk(from, mid);
        self.walk(mid, to);
    }
}

/// For each chunk of `len` points, the answer at the last point solved at or before its
/// first point, walking from point 0 (`None`: no point up to there has a solution, so the
/// chunk starts as the sweep does). The first chunk gets `None`. Returns early, with what
/// it has, when `stop` is raised.
pub(super) fn chunk_seeds(sweep: &Sweep, len: u64, stop: &AtomicBool) -> Vec<Option<Vec<f64>>> {
    let Swept::Pose { ik, .. } = &sweep.swept else {
        return Vec::new();
    };
    let robot = sweep.robot;
    let chunks = sweep.range.count.div_ceil(len);
    let mut walker = Walker {
        sweep,
        ws: Workspace::new(robot),
        iws: IkWorkspace::new(robot),
        first: ik.clone(),
        next: IkOptions {
            strategy: Strategy::Continue,
            ..ik.clone()
        },
        q: ik.seed.clone().unwrap_or_else(|| vec![0.0; robot.dof()]),
        last: None,
    };
    let mut seeds = vec![None];
    if chunks > 1 {
        if let Some(q) = walker.solve(0, None) {
            walker.last = Some((0, q));
        }
    }
    let mut at = 0;
    for k in 1..chunks {
        let start = k * len;
        while at < start {
            if stop.load(Ordering::Relaxed) {
                return seeds;
            }
            let to = (at + STRIDE).min(start);
            walker.walk(at, to);
            at = to;
        }
        seeds.push(walker.last.as_ref().map(|(_, q)| q.clone()));
    }
    seeds
}

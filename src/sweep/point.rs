//! One point of a sweep, and a chunk of consecutive points evaluated by one thread.

use super::closed_form::ClosedForm;
use super::{Block, OnFailure, Sample, Sweep, Swept, Tally};
use crate::output::RowFormat;
use crate::query::{Evaluator, PoseGoal};
use nalgebra::Vector6;
use std::sync::atomic::{AtomicBool, Ordering};

/// Everything a point needs, shared read-only by the threads that evaluate points.
pub(super) struct Plan<'s, 'r> {
    sweep: &'s Sweep<'r>,
    /// Joints with a tau_max, in column order.
    limited: Vec<usize>,
    direction: Option<Vector6<f64>>,
    width: usize,
    /// Every how many points the plot keeps one (0: no plot).
    plot_stride: u64,
}

impl<'s, 'r> Plan<'s, 'r> {
    pub(super) fn new(sweep: &'s Sweep<'r>, plot_stride: u64) -> Plan<'s, 'r> {
        Plan {
            sweep,
            limited: sweep.limited(),
            direction: sweep.capacity.as_ref().map(|d| sweep.robot.task_space.to_six(d)),
            width: sweep.columns().len(),
            plot_stride,
        }
    }
}

/// One thread's scratch space; it carries the inverse-kinematics seed from point to point.
pub(super) struct PointEvaluator<'r> {
    eval: Evaluator<'r>,
    q: Vec<f64>,
    /// The pose goal whose target is rewritten at every point.
    goal: Option<PoseGoal>,
    /// The closed-form planar path, where the sweep has one (instead of `eval`).
    pub(super) closed_form: Option<ClosedForm>,
    row: Vec<f64>,
    numbers: ryu::Buffer,
}

impl<'r> PointEvaluator<'r> {
    pub(super) fn new(plan: &Plan<'_, 'r>) -> PointEvaluator<'r> {
        let robot = plan.sweep.robot;
        let (q, goal) = match &plan.sweep.swept {
            Swept::Joint { internal, .. } => (internal.clone(), None),
            Swept::Pose { template, ik, .. } => (
                ik.seed.clone().unwrap_or_else(|| vec![0.0; robot.dof()]),
                Some(PoseGoal {
                    target: template.target(None),
                    ik: ik.clone(),
                    unit: plan.sweep.unit,
                }),
            ),
        };
        PointEvaluator {
            eval: Evaluator::tracking(robot),
            q,
            goal,
            closed_form: ClosedForm::of(plan.sweep),
            row: vec![0.0; plan.width],
            numbers: ryu::Buffer::new(),
        }
    }

    /// The same evaluator with every point through the general evaluator.
    #[cfg(test)]
    pub(super) fn general(self) -> PointEvaluator<'r> {
        PointEvaluator {
            closed_form: None,
            ..self
        }
    }

    /// The row of the last point evaluated.
    #[cfg(test)]
    pub(super) fn row(&self) -> &[f64] {
        &self.row
    }

    /// Evaluates point `i` into `self.row`; `Err` says why it cannot be computed.
    pub(super) fn point(&mut self, plan: &Plan, i: u64, tally: &mut Tally) -> Result<(), String> {
        let sweep = plan.sweep;
        let robot = sweep.robot;
        let n = robot.dof();
        let v = sweep.range.value(i);
        match (&sweep.swept, &mut self.goal) {
            (Swept::Joint { index, .. }, _) => {
                self.q[*index] = sweep.unit.joint_to_internal(robot.joints[*index].kind, v);
            }
            (Swept::Pose { comp, template, .. }, Some(goal)) => match comp.position_axis() {
                // A position component moves the target alone: its rotation stays as built.
                Some(k) if !template.is_aimed() => goal.target.translation.vector[k] = v,
                _ => goal.target = template.target(Some((*comp, v))),
            },
            (Swept::Pose { .. }, None) => return Err("no pose to solve".into()),
        }
        self.row[0] = v;
        match (&mut self.closed_form, &self.goal) {
            (Some(cf), Some(goal)) => cf
                .point(robot, &goal.target, &mut self.q, &mut self.row[1..1 + 3 * n])
                .map_err(|e| e.to_string())?,
            _ => self.through_evaluator(sweep, v)?,
        }
        let row = &mut self.row;
        let tau = &row[1 + n..1 + 2 * n];
        if !tau.iter().all(|t| t.is_finite()) {
            return Err("the joint torques are not finite here".into());
        }
        for (k, &j) in plan.limited.iter().enumerate() {
            let u = robot.joints[j].utilisation(row[1 + n + j]).unwrap_or(0.0);
            row[1 + 3 * n + k] = u;
            if u > 1.0 {
                if sweep.on_failure == OnFailure::Stop {
                    tally.stop = Some(format!(
                        "point {} = {}: joint {} ({}) needs {:.1} % of its tau_max",
                        sweep.range.name,
                        super::tidy(v),
                        j + 1,
                        robot.joints[j].name,
                        u * 100.0
                    ));
                    return Ok(());
                }
                if tally.over[j].0 == 0 {
                    tally.over[j].1 = v;
                }
                tally.over[j].0 += 1;
            }
        }
        if let Some(d) = &plan.direction {
            let c = self
                .eval
                .capacity(&self.q, d, sweep.frame, sweep.load)
                .map_err(|e| e.to_string())?;
            let at = plan.width - if sweep.polytope.is_some() { 4 } else { 2 };
            self.row[at] = c.magnitude;
            self.row[at + 1] = (c.limiting_joint + 1) as f64;
        }
        if let Some(comps) = &sweep.polytope {
            let p = self
                .eval
                .polytope_at(&self.q, comps, sweep.frame, sweep.load)
                .map_err(|e| e.to_string())?;
            // No inscribed radius (the origin outside P): an empty cell.
            self.row[plan.width - 2] = p.inscribed_radius.unwrap_or(f64::NAN);
            self.row[plan.width - 1] = p.measure;
        }
        Ok(())
    }

    /// The row's joint values, efforts and gravity efforts at the point whose swept value
    /// is `v`, by the general evaluator.
    fn through_evaluator(&mut self, sweep: &Sweep, v: f64) -> Result<(), String> {
        let robot = sweep.robot;
        let n = robot.dof();
        // Lengths were checked once for the whole sweep (Sweep::check).
        self.eval
            .pose_torques_unchecked(
                self.goal.as_ref(),
                &mut self.q,
                &sweep.wrench,
                sweep.frame,
                sweep.load,
            )
            .map_err(|e| e.to_string())?;
        let ws = self.eval.workspace();
        let (shown, rest) = self.row[1..].split_at_mut(n);
        let (taus, rest) = rest.split_at_mut(n);
        taus.copy_from_slice(ws.tau.as_slice());
        rest[..n].copy_from_slice(ws.gravity.as_slice());
        match &sweep.swept {
            // Joint values as the user wrote them, not back from radians.
            Swept::Joint {
                index,
                shown: written,
                ..
            } => {
                shown.copy_from_slice(written);
                shown[*index] = v;
            }
            Swept::Pose { .. } => {
                for ((out, joint), q) in shown.iter_mut().zip(&robot.joints).zip(&self.q) {
                    *out = sweep.unit.joint_to_user(joint.kind, *q);
                }
            }
        }
        Ok(())
    }
}

/// A block of consecutive points with its own evaluator and output buffer.
pub(super) struct Chunk<'r> {
    eval: PointEvaluator<'r>,
    pub(super) start: u64,
    pub(super) end: u64,
    pub(super) block: Block,
    pub(super) tally: Tally,
}

impl<'r> Chunk<'r> {
    pub(super) fn new(eval: PointEvaluator<'r>, joints: usize) -> Chunk<'r> {
        Chunk {
            eval,
            start: 0,
            end: 0,
            block: Block::default(),
            tally: Tally::new(joints),
        }
    }

    /// Starts the next points' inverse kinematics from `seed` (else afresh, as the first
    /// point of the sweep does).
    pub(super) fn continue_from(&mut self, seed: Option<&[f64]>) {
        if let Some(goal) = &self.eval.goal {
            self.eval.eval.continue_from(&goal.ik, seed);
        }
    }

    /// Evaluates and formats points `start..end`, stopping at a failure that ends the run
    /// or when `stop` is raised.
    pub(super) fn run(&mut self, plan: &Plan, format: &RowFormat, stop: &AtomicBool) {
        let sweep = plan.sweep;
        for i in self.start..self.end {
            // At every point: a prompt stop whatever a point costs (a relaxed load is free
            // beside a point's work).
            if stop.load(Ordering::Relaxed) {
                return;
            }
            match self.eval.point(plan, i, &mut self.tally) {
                Ok(()) if self.tally.stop.is_some() => return,
                Ok(()) => {
                    format.write_numbers(&mut self.eval.numbers, &mut self.block.bytes, &self.eval.row);
                    self.block.rows += 1;
                    self.tally.written += 1;
                    let last = i + 1 == sweep.range.count;
                    if plan.plot_stride > 0 && (i % plan.plot_stride == 0 || last) {
                        let n = sweep.robot.dof();
                        let row = &self.eval.row;
                        self.block
                            .samples
                            .push(Sample::Point(i, row[0], row[1 + n..1 + 2 * n].to_vec()));
                    }
                }
                Err(why) => {
                    let v = sweep.range.value(i);
                    if sweep.on_failure == OnFailure::Stop {
                        self.tally.stop =
                            Some(format!("point {} = {}: {why}", sweep.range.name, super::tidy(v)));
                        return;
                    }
                    self.tally.skip(v, why);
                    if plan.plot_stride > 0 {
                        self.block.samples.push(Sample::Gap);
                    }
                }
            }
        }
    }
}

//! The common batch job, joint torques from rows of joint values, answered without building
//! a query or an answer per row: the values go through buffers kept from row to row into
//! the evaluator's allocation-free torques. The cells and messages are those of the
//! general path ([`Batch::compute`](super::Batch)), which the tests compare.

use super::columns::{JointSource, Layout};
use super::rows::{cell, numbered};
use super::{Batch, Job};
use crate::query::Evaluator;

/// Buffers for one thread's rows.
#[derive(Debug, Default)]
pub(super) struct Scratch {
    /// The row's cells, written out once complete.
    pub(super) cells: Vec<crate::output::Cell>,
    /// The row's result values (in output order).
    pub(super) values: Vec<f64>,
    shown: Vec<f64>,
    q: Vec<f64>,
    wrench: Vec<f64>,
}

impl Batch<'_> {
    /// The torques row of `record` into `s.values` and the first joint past its `tau_max`;
    /// `None` when this row is not a torques row from joint values (the general path
    /// answers it).
    pub(super) fn torque_row(
        &self,
        eval: &mut Evaluator,
        layout: &Layout,
        record: &csv::StringRecord,
        s: &mut Scratch,
    ) -> Option<Result<Option<String>, String>> {
        // Currents are rare in logs: the general path answers them.
        let Job::Torques {
            force,
            frame,
            load,
            currents: false,
        } = &self.job
        else {
            return None;
        };
        let robot = self.robot;
        s.shown.clear();
        s.q.clear();
        match &layout.joints {
            JointSource::Columns(cols) => {
                for (k, i) in cols.iter().enumerate() {
                    match numbered(record, *i, "q", k + 1) {
                        Ok(v) => s.shown.push(v),
                        Err(e) => return Some(Err(e)),
                    }
                }
                let unit = self.unit;
                s.q.extend(
                    robot
                        .joints
                        .iter()
                        .zip(&s.shown)
                        .map(|(j, v)| unit.joint_to_internal(j.kind, *v)),
                );
            }
            JointSource::Fixed(q) => {
                s.q.extend_from_slice(q);
                let unit = self.unit;
                s.shown.extend(
                    robot
                        .joints
                        .iter()
                        .zip(q)
                        .map(|(j, v)| unit.joint_to_user(j.kind, *v)),
                );
            }
            JointSource::Pose(_) => return None,
        }
        s.wrench.clear();
        s.wrench.extend_from_slice(force);
        for (i, k) in &layout.force {
            match cell(record, *i, robot.task_space.components()[*k].wrench_name()) {
                Ok(v) => s.wrench[*k] = v,
                Err(e) => return Some(Err(e)),
            }
        }
        let tau = match eval.torques(&s.q, &s.wrench, *frame, *load) {
            Ok(tau) => tau,
            Err(e) => return Some(Err((self.explain)(&e))),
        };
        s.values.clear();
        s.values.extend_from_slice(&s.shown);
        s.values.extend(tau.iter());
        s.values.extend(eval.workspace().gravity.iter());
        let mut over = None;
        for (i, j) in robot.joints.iter().enumerate() {
            let t = eval.workspace().tau[i];
            let Some(u) = j.utilisation(t) else {
                continue;
            };
            s.values.push(u);
            if u > 1.0 && over.is_none() {
                over = Some(crate::query::over_limit(robot, i, t));
            }
        }
        if *frame == crate::model::Frame::Tool {
            if let Err(e) = eval.world_axes_into(&s.q, &s.wrench, &mut s.values) {
                return Some(Err((self.explain)(&e)));
            }
        }
        if !s.values.iter().all(|v| v.is_finite()) {
            return Some(Err("the result is not finite at this configuration".into()));
        }
        Some(Ok(over))
    }
}

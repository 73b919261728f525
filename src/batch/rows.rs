//! One batch row: its cells read into a query, answered, and written as result cells or
//! an error.

use super::columns::{JointSource, Layout};
#[allow(clippy::wildcard_imports)]
use super::*;

impl Batch<'_> {
    pub(super) fn joints(
        &self,
        layout: &Layout,
        record: &csv::StringRecord,
    ) -> std::result::Result<Joints, String> {
        let robot = self.robot;
        match &layout.joints {
            JointSource::Columns(cols) => {
                let user: Vec<f64> = cols
                    .iter()
                    .enumerate()
                    .map(|(k, i)| numbered(record, *i, "q", k + 1))
                    .collect::<std::result::Result<_, _>>()?;
                Joints::given(robot, user, self.unit).map_err(|e| (self.explain)(&e))
            }
            JointSource::Pose(cols) => {
                let pairs: Vec<(String, f64)> = cols
                    .iter()
                    .map(|(i, name)| cell(record, *i, name).map(|v| (name.clone(), v)))
                    .collect::<std::result::Result<_, _>>()?;
                let mut template =
                    PoseTemplate::from_pairs(robot, &pairs, None, self.unit).map_err(|e| e.to_string())?;
                if let Some(at) = self.at {
                    template = template.aimed_at(robot, at).map_err(|e| (self.explain)(&e))?;
                }
                Ok(Joints::pose(template.target(None), self.ik.clone(), self.unit))
            }
            JointSource::Fixed(q) => Ok(Joints::Values {
                internal: q.clone(),
                shown: self.unit.to_user(robot, q),
            }),
        }
    }

    pub(super) fn tau(
        layout: &Layout,
        record: &csv::StringRecord,
        default: &Option<Vec<f64>>,
    ) -> std::result::Result<Vec<f64>, String> {
        match (&layout.tau, default) {
            (Some(cols), _) => cols
                .iter()
                .enumerate()
                .map(|(k, i)| numbered(record, *i, "tau", k + 1))
                .collect(),
            (None, Some(t)) => Ok(t.clone()),
            (None, None) => Err("no joint efforts".into()),
        }
    }

    /// A row's efforts, from tau columns (or the default) or from motor currents, with the
    /// drives' friction bands for the latter.
    #[allow(clippy::type_complexity)]
    pub(super) fn efforts(
        &self,
        layout: &Layout,
        record: &csv::StringRecord,
        default: &Option<Vec<f64>>,
    ) -> std::result::Result<(Vec<f64>, Option<Vec<f64>>), String> {
        let Some(cols) = &layout.currents else {
            return Ok((Batch::tau(layout, record, default)?, None));
        };
        let i: Vec<f64> = cols
            .iter()
            .enumerate()
            .map(|(k, c)| numbered(record, *c, "i", k + 1))
            .collect::<std::result::Result<_, _>>()?;
        let tau = crate::algo::drive::efforts(self.robot, &i).map_err(|e| e.to_string())?;
        let bands = crate::algo::drive::effort_bands(self.robot, true, None).map_err(|e| e.to_string())?;
        Ok((tau, Some(bands)))
    }

    /// The row's wrench cells (fx .. mz), into their task components of `into`.
    pub(super) fn components(
        &self,
        layout: &Layout,
        record: &csv::StringRecord,
        into: &mut [f64],
    ) -> std::result::Result<(), String> {
        let names = self.robot.task_space.components();
        for (i, k) in &layout.force {
            into[*k] = cell(record, *i, names[*k].wrench_name())?;
        }
        Ok(())
    }

    /// The query a row stands for.
    pub(super) fn query(
        &self,
        layout: &Layout,
        record: &csv::StringRecord,
    ) -> std::result::Result<Query, String> {
        let joints = self.joints(layout, record)?;
        Ok(match &self.job {
            Job::Torques {
                force,
                frame,
                load,
                currents,
            } => {
                let mut wrench = force.clone();
                self.components(layout, record, &mut wrench)?;
                Query::Torques {
                    joints,
                    wrench,
                    frame: *frame,
                    load: *load,
                    currents: *currents,
                }
            }
            Job::Wrench {
                tau,
                frame,
                gravity,
                inversion,
            } => {
                let (tau, bands) = self.efforts(layout, record, tau)?;
                Query::Wrench {
                    joints,
                    tau,
                    frame: *frame,
                    gravity: *gravity,
                    inversion: *inversion,
                    bands,
                }
            }
            Job::Mass { tau, inversion } => {
                let (tau, bands) = self.efforts(layout, record, tau)?;
                Query::Mass {
                    measurements: vec![Measured { joints, tau }],
                    fit: crate::algo::weighing::ComFit::AtTool,
                    inversion: *inversion,
                    bands,
                }
            }
            Job::Sensor { frame } => {
                let mut reading = vec![0.0; self.robot.task_space.len()];
                self.components(layout, record, &mut reading)?;
                Query::Sensor {
                    joints,
                    reading,
                    frame: *frame,
                }
            }
            Job::Jacobian { frame } => Query::Jacobian {
                joints,
                frame: *frame,
            },
        })
    }

    /// Why a record cannot be read as a row of the table: a field count other than the
    /// header's, or a quoted field running over several lines (an unterminated quote).
    pub(super) fn shape(&self, record: &csv::StringRecord, fields: usize) -> std::result::Result<(), String> {
        if let Some(f) = record.iter().find(|f| f.contains('\n')) {
            let lines = f.lines().count();
            return Err(format!(
                "a quoted field runs over {lines} lines (an unterminated quote?): {:?}",
                f.chars().take(40).collect::<String>()
            ));
        }
        if record.len() != fields {
            return Err(format!(
                "the record has {} fields where the header has {fields}",
                record.len()
            ));
        }
        Ok(())
    }

    /// The result cells of one row, or why it cannot be computed; and the first joint past
    /// its `tau_max`, in words.
    pub(super) fn compute(
        &self,
        eval: &mut Evaluator,
        layout: &Layout,
        record: &csv::StringRecord,
    ) -> std::result::Result<(Vec<f64>, Option<String>), String> {
        let query = self.query(layout, record)?;
        let answer = eval.answer(&query).map_err(|e| (self.explain)(&e))?;
        let mut over = None;
        let (out, checked) = match answer {
            Answer::Torques(a) => {
                let mut v: Vec<f64> =
                    a.at.shown
                        .iter()
                        .chain(&a.tau)
                        .chain(&a.gravity)
                        .copied()
                        .collect();
                v.extend(a.utilisation.iter().flatten());
                v.extend(a.currents.iter().flatten());
                v.extend(a.current_bands.iter().flatten().flat_map(|(lo, hi)| [*lo, *hi]));
                v.extend(a.wrench_world.iter().flatten());
                over = a.over_limits(self.robot).into_iter().next();
                let n = v.len();
                (v, n)
            }
            Answer::Wrench(a) => {
                let tau: &[f64] = match &query {
                    Query::Wrench { tau, .. } => tau,
                    _ => &[],
                };
                let mut v: Vec<f64> = a.at.shown.iter().chain(tau).copied().collect();
                for (k, x) in a.solution.x.iter().enumerate() {
                    v.push(*x);
                    v.extend(a.err.as_ref().map(|e| e[k]));
                }
                let n = v.len();
                v.push(a.solution.condition);
                (v, n)
            }
            Answer::Mass(a) => {
                let w = &a.weighing;
                let wrench = &w.measurements[0].wrench;
                let mut v: Vec<f64> = a.at[0].shown.iter().chain(&a.tau[0]).copied().collect();
                v.push(w.mass);
                v.extend(a.mass_err);
                v.extend(wrench.x.iter());
                let n = v.len();
                v.push(wrench.condition);
                (v, n)
            }
            Answer::Jacobian(a) => {
                let j = &a.matrix;
                let mut v: Vec<f64> = (0..j.nrows())
                    .flat_map(|r| j.row(r).iter().copied().collect::<Vec<_>>())
                    .collect();
                // An infinite condition number is a fact about a singular pose, not a failure.
                let n = v.len();
                v.push(a.condition);
                v.push(a.manipulability);
                (v, n)
            }
            Answer::Sensor(a) => {
                let v: Vec<f64> = a.at.shown.iter().chain(&a.wrench).copied().collect();
                let n = v.len();
                (v, n)
            }
            _ => return Err("not a batch query".into()),
        };
        if !out[..checked].iter().all(|v| v.is_finite()) {
            return Err("the result is not finite at this configuration".into());
        }
        Ok((out, over))
    }

    /// The CSV reader on `input` and its header row.
    #[allow(clippy::type_complexity)]
    pub(super) fn open<R: Read>(
        &self,
        input: R,
        source: &str,
    ) -> Result<(csv::Reader<Capped<R>>, csv::StringRecord)> {
        // Flexible: a record with the wrong number of fields still gets its row (and an
        // error); the cap keeps a record without line breaks (/dev/zero) from eating memory.
        let mut csv_in = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .delimiter(self.delimiter)
            .flexible(true)
            .buffer_capacity(1 << 16)
            .from_reader(Capped::new(input, MAX_LINE_BYTES));
        let header = csv_in
            .headers()
            .map_err(|e| Error::input(format!("{source}:1: {e}")))?
            .clone();
        csv_in.get_mut().record_start = csv_in.position().byte();
        if header.is_empty() {
            return Err(Error::input(format!("{source}: no header row")));
        }
        Ok((csv_in, header))
    }

    /// One record's cells into `s.cells` (passed-through text, then results and an empty
    /// error) and the first joint past its limit; or why it failed, with the cells so far
    /// (results empty).
    pub(super) fn row(
        &self,
        eval: &mut Evaluator,
        layout: &Layout,
        record: &csv::StringRecord,
        fields: usize,
        results: usize,
        s: &mut torque_rows::Scratch,
    ) -> std::result::Result<Option<String>, String> {
        s.cells.clear();
        s.cells.extend(
            layout
                .passthrough
                .iter()
                .map(|i| Cell::Field(record.get(*i).unwrap_or("").to_string())),
        );
        let answered = self.shape(record, fields).and_then(|()| {
            if let Some(fast) = self.torque_row(eval, layout, record, s) {
                return fast;
            }
            let (v, over) = self.compute(eval, layout, record)?;
            s.values.clear();
            s.values.extend(v);
            Ok(over)
        });
        match answered {
            Ok(over) => {
                let values = s.values.iter().zip(&layout.keep).filter(|(_, k)| **k);
                s.cells.extend(values.map(|(v, _)| Cell::Number(*v)));
                s.cells.push(Cell::Empty);
                Ok(over)
            }
            Err(why) => {
                s.cells.extend(std::iter::repeat_n(Cell::Empty, results));
                Err(why)
            }
        }
    }
    /// True when pose rows are solved numerically, each from the row before: such rows are
    /// answered in order on one thread.
    pub(super) fn sequential(&self, layout: &Layout) -> bool {
        matches!(layout.joints, JointSource::Pose(_))
            && !crate::algo::ik::IkWorkspace::new(self.robot).closed_form()
    }
}

/// Why a record could not be read, and whether the input ends there (a read failure or
/// the length cap) rather than at this record only (text that is not UTF-8).
pub(super) fn unreadable(e: &csv::Error) -> (String, bool) {
    match e.kind() {
        csv::ErrorKind::Io(io) => (io.to_string(), true),
        csv::ErrorKind::Utf8 { .. } => ("the record is not UTF-8 text".to_string(), false),
        _ => (e.to_string(), false),
    }
}

/// [`cell`] of column `{prefix}{k}`, naming it only when the cell is bad (rows are many).
pub(super) fn numbered(
    record: &csv::StringRecord,
    i: usize,
    prefix: &str,
    k: usize,
) -> std::result::Result<f64, String> {
    match record.get(i).map(|t| t.trim().parse::<f64>()) {
        Some(Ok(v)) if v.is_finite() => Ok(v),
        _ => cell(record, i, &format!("{prefix}{k}")),
    }
}

/// One number from a row; the message names the column.
pub(super) fn cell(record: &csv::StringRecord, i: usize, name: &str) -> std::result::Result<f64, String> {
    let text = record.get(i).unwrap_or("");
    values::number("", name, text).map_err(|e| e.to_string().trim_start_matches(": ").to_string())
}

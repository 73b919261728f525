//! Batch mode: one query per CSV row, for torques, wrench, mass, the Jacobian and sensor
//! readings. Columns the query does not use pass through; a row that cannot be computed gets
//! an `error` cell. Rows are answered in blocks on every core and written in input order
//! (see `stream`); pose rows solved numerically are answered in order by one tracking
//! [`Evaluator`], so that a log of poses stays on one IK branch.

use crate::algo::ik::IkOptions;
use crate::algo::linalg::Inversion;
use crate::algo::torques::{Gravity, Load};
use crate::error::{Error, Result};
use crate::input::pose::{self, PoseTemplate};
use crate::input::values;
use crate::model::{Frame, Robot};
use crate::query::{AngleUnit, Answer, Evaluator, Joints, Measured, Query};
use crate::report::{Cell, Format, RowFormat, RowWriter};
mod capped;
mod stream;
mod torque_rows;

pub use capped::MAX_LINE_BYTES;
use capped::{record_line, Capped};
use std::io::{Read, Write};

/// What each row computes, with the defaults for values the rows do not give.
#[derive(Debug, Clone)]
pub enum Job {
    /// Joint torques; wrench columns `fx..mz` override `force`.
    Torques {
        /// The default wrench (task components).
        force: Vec<f64>,
        /// Its axes.
        frame: Frame,
        /// Gravity and payload.
        load: Load,
    },
    /// The wrench from columns `tau1..taun` (or `tau` for every row).
    Wrench {
        /// Efforts for rows without tau columns.
        tau: Option<Vec<f64>>,
        /// The axes of the answer.
        frame: Frame,
        /// Whether the efforts hold the arm's weight.
        gravity: Gravity,
        /// Exact inverse or pseudo-inverse.
        inversion: Inversion,
    },
    /// The held mass from columns `tau1..taun` (or `tau` for every row).
    Mass {
        /// Efforts for rows without tau columns.
        tau: Option<Vec<f64>>,
        /// Exact inverse or pseudo-inverse.
        inversion: Inversion,
    },
    /// The task Jacobian, its condition number and manipulability.
    Jacobian {
        /// The axes of its rows.
        frame: Frame,
    },
    /// The contact wrench from force/torque sensor readings in columns `fx..mz` (which
    /// pass through as `input_fx..`).
    Sensor {
        /// The axes of the answer.
        frame: Frame,
    },
}

/// What to do with a row that cannot be computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OnRowError {
    /// Write it with its `error` cell and go on.
    #[default]
    Continue,
    /// Stop there; nothing more is written.
    Stop,
}

/// A batch run over CSV rows.
#[derive(Debug, Clone)]
pub struct Batch<'a> {
    /// The robot.
    pub robot: &'a Robot,
    /// What each row computes.
    pub job: Job,
    /// The unit of joint values and pose angles in the rows.
    pub unit: AngleUnit,
    /// The solver's options for pose rows.
    pub ik: IkOptions,
    /// Joint values (internal units) for rows without joint or pose columns.
    pub fixed: Option<Vec<f64>>,
    /// Go on past a bad row, or stop.
    pub on_error: OnRowError,
    /// The byte between values (`b','`, or `b';'` and `b'\t'` for other spreadsheets).
    pub delimiter: u8,
    /// How a library error is put in words in `error` cells and diagnostics (a front end
    /// names its own options); `|e| e.to_string()` for the library's words.
    pub explain: fn(&Error) -> String,
}

/// What a batch run came to.
#[derive(Debug, Clone, Default)]
pub struct Summary {
    /// Records read.
    pub total: u64,
    /// Records that could not be computed.
    pub failed: u64,
    /// With [`OnRowError::Stop`]: the first bad row, `source:line: why`.
    pub stopped: Option<String>,
    /// Rows where a joint needs more than its `tau_max`.
    pub over_limit: u64,
    /// The first of them, `source:line: joint ...`.
    pub first_over_limit: Option<String>,
}

/// Where the rows go.
#[derive(Debug)]
pub struct Output<'n, W> {
    /// The writer.
    pub writer: W,
    /// Its name in messages (`stdout`, a path).
    pub name: &'n str,
    /// CSV or JSON.
    pub format: Format,
    /// Flush after every row, for a reader waiting on a pipe fed row by row.
    pub flush_each_row: bool,
}

/// Where a row's joint values come from.
enum JointSource {
    /// Columns q1..qn.
    Columns(Vec<usize>),
    /// Pose columns (all of the robot's pose components), solved by inverse kinematics.
    Pose(Vec<(usize, String)>),
    /// The same values for every row.
    Fixed(Vec<f64>),
}

struct Layout {
    joints: JointSource,
    /// Columns tau1..taun, if present.
    tau: Option<Vec<usize>>,
    /// Columns i1..in (motor currents), where there are no tau columns.
    currents: Option<Vec<usize>>,
    /// Wrench columns present: (column, index in the task space).
    force: Vec<(usize, usize)>,
    /// Columns passed through, in input order.
    passthrough: Vec<usize>,
}

fn columns(header: &csv::StringRecord, prefix: &str, n: usize) -> Option<Vec<usize>> {
    let found: Vec<Option<usize>> = (1..=n)
        .map(|i| header.iter().position(|h| h == format!("{prefix}{i}")))
        .collect();
    found
        .iter()
        .all(Option::is_some)
        .then(|| found.into_iter().flatten().collect())
}

/// Refuses a one-column header that holds another separator: the file is not comma-separated.
fn check_separator(header: &csv::StringRecord, source: &str) -> Result<()> {
    if header.len() != 1 {
        return Ok(());
    }
    let only = &header[0];
    match [';', '\t', '|'].into_iter().find(|d| only.contains(*d)) {
        Some(d) => {
            let shown = if d == '\t' {
                "a tab".to_string()
            } else {
                format!("'{d}'")
            };
            Err(Error::input(format!(
                "{source}: the header is one column named `{only}`: the values seem to be separated by {shown}, not ','; \
                 give the separator (the command line's --delimiter) or convert the file"
            )))
        }
        None => Ok(()),
    }
}

impl Batch<'_> {
    fn layout(&self, header: &csv::StringRecord, source: &str) -> Result<Layout> {
        let robot = self.robot;
        let n = robot.dof();
        let mut used = vec![false; header.len()];
        let pose_names: Vec<String> = pose::components(robot)
            .map(|c| c.iter().map(|p| p.name().to_string()).collect())
            .unwrap_or_default();
        let pose_cols: Vec<(usize, String)> = pose_names
            .iter()
            .filter_map(|p| header.iter().position(|h| h == p).map(|i| (i, p.clone())))
            .collect();
        check_separator(header, source)?;
        let joints = if let Some(cols) = columns(header, "q", n) {
            JointSource::Columns(cols)
        } else if !pose_cols.is_empty() {
            if pose_cols.len() != pose_names.len() {
                return Err(Error::input(format!(
                    "{source}: the header has some pose columns but not all of {}",
                    pose_names.join(", ")
                )));
            }
            JointSource::Pose(pose_cols)
        } else if let Some(q) = &self.fixed {
            JointSource::Fixed(q.clone())
        } else {
            return Err(Error::MissingColumns {
                source_name: source.to_string(),
                columns: format!("q1..q{n} (or the pose columns {})", pose_names.join(", ")),
                instead: "joint values or a pose",
            });
        };
        match &joints {
            JointSource::Columns(c) => c.iter().for_each(|i| used[*i] = true),
            JointSource::Pose(c) => c.iter().for_each(|(i, _)| used[*i] = true),
            JointSource::Fixed(_) => {}
        }
        let tau = match &self.job {
            Job::Wrench { tau: default, .. } | Job::Mass { tau: default, .. } => {
                let cols = columns(header, "tau", n);
                if cols.is_none() && default.is_none() && columns(header, "i", n).is_none() {
                    return Err(Error::MissingColumns {
                        source_name: source.to_string(),
                        columns: format!("tau1..tau{n} (or motor currents i1..i{n})"),
                        instead: "joint efforts",
                    });
                }
                cols
            }
            _ => None,
        };
        if let Some(c) = &tau {
            c.iter().for_each(|i| used[*i] = true);
        }
        let currents = match (&self.job, &tau) {
            (Job::Wrench { .. } | Job::Mass { .. }, None) => columns(header, "i", n),
            _ => None,
        };
        if let Some(c) = &currents {
            c.iter().for_each(|i| used[*i] = true);
        }
        let force = self.force_columns(header, source, &mut used)?;
        let passthrough = (0..header.len()).filter(|i| !used[*i]).collect();
        Ok(Layout {
            joints,
            tau,
            currents,
            force,
            passthrough,
        })
    }

    /// Where a row's wrench is: the sensor's reading (required, and left in the
    /// passthrough so that the rows keep it beside the answer) or a torque row's own
    /// wrench (optional, in place of the command line's).
    fn force_columns(
        &self,
        header: &csv::StringRecord,
        source: &str,
        used: &mut [bool],
    ) -> Result<Vec<(usize, usize)>> {
        let robot = self.robot;
        let mut force = Vec::new();
        for (k, c) in robot.task_space.components().iter().enumerate() {
            let at = header.iter().position(|h| h == c.wrench_name());
            match (&self.job, at) {
                (Job::Sensor { .. }, Some(i)) => force.push((i, k)),
                (Job::Sensor { .. }, None) => {
                    return Err(Error::MissingColumns {
                        source_name: source.to_string(),
                        columns: robot.task_space.wrench_names(),
                        instead: "a sensor reading",
                    })
                }
                (Job::Torques { .. }, Some(i)) => {
                    used[i] = true;
                    force.push((i, k));
                }
                _ => {}
            }
        }
        Ok(force)
    }

    /// The names of the result columns, after the passed-through ones.
    pub fn result_names(&self) -> Vec<String> {
        self.names(false)
    }

    /// The result columns; `errors`: rows carry worst-case errors (efforts from currents).
    fn names(&self, errors: bool) -> Vec<String> {
        let names = self.plain_names();
        if !errors {
            return names;
        }
        // Each error right after its value, as in a single query's record.
        let erred: Vec<String> = match self.job {
            Job::Mass { .. } => vec!["mass".into()],
            _ => self
                .robot
                .task_space
                .components()
                .iter()
                .map(|c| c.wrench_name().to_string())
                .collect(),
        };
        names
            .into_iter()
            .flat_map(|n| {
                let err = erred.contains(&n).then(|| format!("{n}_err"));
                std::iter::once(n).chain(err)
            })
            .collect()
    }

    fn plain_names(&self) -> Vec<String> {
        let robot = self.robot;
        let n = robot.dof();
        let comps = robot.task_space.components();
        let wrench = || comps.iter().map(|c| c.wrench_name().to_string());
        let joint_and_tau = || {
            (1..=n)
                .map(|i| format!("q{i}"))
                .chain((1..=n).map(|i| format!("tau{i}")))
        };
        match &self.job {
            Job::Torques { .. } => (1..=n)
                .map(|i| format!("q{i}"))
                .chain((1..=n).map(|i| format!("tau{i}")))
                .chain((1..=n).map(|i| format!("g{i}")))
                .chain(
                    (0..n)
                        .filter(|i| robot.joints[*i].tau_max.is_some())
                        .map(|i| format!("util{}", i + 1)),
                )
                .collect(),
            // Each row repeats its joint values and efforts, so that results join back.
            Job::Wrench { .. } => joint_and_tau()
                .chain(wrench())
                .chain(["cond".to_string()])
                .collect(),
            Job::Mass { .. } => joint_and_tau()
                .chain(std::iter::once("mass".to_string()))
                .chain(wrench())
                .chain(["cond".to_string()])
                .collect(),
            Job::Sensor { .. } => (1..=n).map(|i| format!("q{i}")).chain(wrench()).collect(),
            Job::Jacobian { .. } => comps
                .iter()
                .flat_map(|c| (1..=n).map(move |j| format!("{}_q{j}", c.name())))
                .chain(["condition_number".to_string(), "manipulability".to_string()])
                .collect(),
        }
    }

    fn joints(&self, layout: &Layout, record: &csv::StringRecord) -> std::result::Result<Joints, String> {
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
                let template =
                    PoseTemplate::from_pairs(robot, &pairs, None, self.unit).map_err(|e| e.to_string())?;
                Ok(Joints::pose(template.target(None), self.ik.clone(), self.unit))
            }
            JointSource::Fixed(q) => Ok(Joints::Values {
                internal: q.clone(),
                shown: self.unit.to_user(robot, q),
            }),
        }
    }

    fn tau(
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
    fn efforts(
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
    fn components(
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
    fn query(&self, layout: &Layout, record: &csv::StringRecord) -> std::result::Result<Query, String> {
        let joints = self.joints(layout, record)?;
        Ok(match &self.job {
            Job::Torques { force, frame, load } => {
                let mut wrench = force.clone();
                self.components(layout, record, &mut wrench)?;
                Query::Torques {
                    joints,
                    wrench,
                    frame: *frame,
                    load: *load,
                    currents: false,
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
    fn shape(&self, record: &csv::StringRecord, fields: usize) -> std::result::Result<(), String> {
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
    fn compute(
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
    fn open<R: Read>(&self, input: R, source: &str) -> Result<(csv::Reader<Capped<R>>, csv::StringRecord)> {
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
    fn row(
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
                .map(|i| Cell::Text(record.get(*i).unwrap_or("").to_string())),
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
                s.cells.extend(s.values.iter().map(|v| Cell::Number(*v)));
                s.cells.push(Cell::Empty);
                Ok(over)
            }
            Err(why) => {
                s.cells.extend(std::iter::repeat_n(Cell::Empty, results));
                Err(why)
            }
        }
    }

    /// Runs the job for every record of `input` (named `source` in messages), writing one
    /// row per record to `out`, in order. `diagnostic` hears about every bad row, as
    /// `source:line: why`.
    ///
    /// The input is read on a thread of its own (hence `Send + 'static`: a file, stdin, a
    /// `Cursor` over owned bytes); rows are answered in blocks on every core (of at most
    /// 1,024 rows, or what arrived within 2 ms: a pipe fed row by row is answered row by
    /// row) and written in order, with a bounded number of blocks in flight. Pose rows that
    /// need numerical inverse kinematics are answered in order on one thread, each solve
    /// starting from the row before. If the run ends early (an error, [`OnRowError::Stop`]),
    /// the reading thread ends at its next record.
    pub fn run<R: Read + Send + 'static, W: Write>(
        &self,
        input: R,
        source: &str,
        out: Output<'_, W>,
        diagnostic: &mut dyn FnMut(&str),
    ) -> Result<Summary> {
        let Output {
            writer: out,
            name: out_name,
            format,
            flush_each_row,
        } = out;
        let (csv_in, header) = self.open(input, source)?;
        let layout = self.layout(&header, source)?;
        let results = self.names(layout.currents.is_some());
        let names = output_names(&header, &layout, &results);
        let io_err = |e: std::io::Error| Error::write(out_name, e);
        let mut sink = RowWriter::new(out, RowFormat::new(format, names, 4)).map_err(io_err)?;
        if flush_each_row {
            sink.flush().map_err(io_err)?;
        }
        let shape = stream::Shape {
            layout: &layout,
            fields: header.len(),
            results: results.len(),
            empty_row: layout.passthrough.len() + results.len(),
        };
        let summary = stream::run(
            self,
            &shape,
            csv_in,
            source,
            &mut sink,
            flush_each_row,
            diagnostic,
        )
        .map_err(|e| match e {
            stream::Failure::Write(e) => io_err(e),
            stream::Failure::Input(e) => e,
        })?;
        if summary.stopped.is_none() {
            sink.finish().map_err(io_err)?;
        }
        Ok(summary)
    }

    /// True when pose rows are solved numerically, each from the row before: such rows are
    /// answered in order on one thread.
    fn sequential(&self, layout: &Layout) -> bool {
        matches!(layout.joints, JointSource::Pose(_))
            && !crate::algo::ik::IkWorkspace::new(self.robot).closed_form()
    }
}

/// The output's column names: the passed-through columns (renamed `input_NAME` where a
/// result has that name, as tau1 in a torques log), the results, and `error`.
fn output_names(header: &csv::StringRecord, layout: &Layout, results: &[String]) -> Vec<String> {
    let mut names: Vec<String> = layout
        .passthrough
        .iter()
        .map(|i| {
            let h = &header[*i];
            if results.iter().any(|r| r == h) || h == "error" {
                format!("input_{h}")
            } else {
                h.to_string()
            }
        })
        .collect();
    names.extend(results.iter().cloned());
    names.push("error".into());
    names
}

/// Why a record could not be read, and whether the input ends there (a read failure or
/// the length cap) rather than at this record only (text that is not UTF-8).
fn unreadable(e: &csv::Error) -> (String, bool) {
    match e.kind() {
        csv::ErrorKind::Io(io) => (io.to_string(), true),
        csv::ErrorKind::Utf8 { .. } => ("the record is not UTF-8 text".to_string(), false),
        _ => (e.to_string(), false),
    }
}

/// [`cell`] of column `{prefix}{k}`, naming it only when the cell is bad (rows are many).
fn numbered(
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
fn cell(record: &csv::StringRecord, i: usize, name: &str) -> std::result::Result<f64, String> {
    let text = record.get(i).unwrap_or("");
    values::number("", name, text).map_err(|e| e.to_string().trim_start_matches(": ").to_string())
}

/// The named columns of every record of CSV text (named `shown` in messages), as numbers,
/// with the file's line in every error; `needs` says what the header should hold.
fn numeric_rows(text: &str, shown: &str, names: &[String], needs: &str) -> Result<Vec<Vec<f64>>> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(Capped::new(text.as_bytes(), MAX_LINE_BYTES));
    let header = reader
        .headers()
        .map_err(|e| Error::input(format!("{shown}: {e}")))?
        .clone();
    let cols: Vec<usize> = names
        .iter()
        .map(|name| {
            header.iter().position(|h| h == name).ok_or_else(|| {
                Error::input(format!("{shown}: no column '{name}' (the header needs {needs})"))
            })
        })
        .collect::<Result<_>>()?;
    let mut out = Vec::new();
    let mut record = csv::StringRecord::new();
    loop {
        let next = reader.position().byte();
        match reader.read_record(&mut record) {
            Ok(true) => {}
            Ok(false) => break,
            Err(e) => {
                let line = reader.get_mut().line_at(next + 1);
                return Err(Error::input(format!("{shown}:{line}: {e}")));
            }
        }
        let line = record_line(&mut reader, &record);
        let at = format!("{shown}:{line}");
        let row = cols
            .iter()
            .zip(names)
            .map(|(c, name)| values::number(&at, name, record.get(*c).unwrap_or("")))
            .collect::<Result<_>>()?;
        out.push(row);
    }
    if out.is_empty() {
        return Err(Error::input(format!(
            "{shown}: the file holds a header but no measurements"
        )));
    }
    Ok(out)
}

/// Weighing measurements from CSV text (named `shown` in messages): columns q1..qn (in
/// `unit`) and tau1..taun by name, one row per pose; other columns are ignored.
pub fn measurements_from_csv(
    robot: &Robot,
    text: &str,
    shown: &str,
    unit: AngleUnit,
) -> Result<Vec<Measured>> {
    let n = robot.dof();
    let names: Vec<String> = (1..=n)
        .map(|i| format!("q{i}"))
        .chain((1..=n).map(|i| format!("tau{i}")))
        .collect();
    numeric_rows(text, shown, &names, &format!("q1..q{n} and tau1..tau{n}"))?
        .into_iter()
        .map(|row| {
            Ok(Measured {
                joints: Joints::given(robot, row[..n].to_vec(), unit)?,
                tau: row[n..].to_vec(),
            })
        })
        .collect()
}

/// Joint values (internal units) and sensor readings, one of each per pose.
pub type Readings = (Vec<Vec<f64>>, Vec<Vec<f64>>);

/// Force/torque sensor readings from CSV text: columns q1..qn (in `unit`) and the task
/// components' wrench names (`fx..mz`), one row per pose. Returns the joint values
/// (internal units) and the readings.
pub fn readings_from_csv(robot: &Robot, text: &str, shown: &str, unit: AngleUnit) -> Result<Readings> {
    let n = robot.dof();
    let wrench = robot
        .task_space
        .components()
        .iter()
        .map(|c| c.wrench_name().to_string());
    let names: Vec<String> = (1..=n).map(|i| format!("q{i}")).chain(wrench).collect();
    let needs = format!("q1..q{n} and {}", robot.task_space.wrench_names());
    let rows = numeric_rows(text, shown, &names, &needs)?;
    let qs = rows.iter().map(|r| unit.to_internal(robot, &r[..n])).collect();
    let readings = rows.iter().map(|r| r[n..].to_vec()).collect();
    Ok((qs, readings))
}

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
use crate::output::{Cell, Format, RowFormat, RowWriter};
use crate::query::{AngleUnit, Answer, Evaluator, Joints, Measured, Query};
mod capped;
use columns::output_names;
mod columns;
mod readers;
mod rows;
mod stream;
mod torque_rows;

pub use capped::MAX_LINE_BYTES;
use capped::{record_line, Capped};
pub use readers::{configurations_from_csv, measurements_from_csv, readings_from_csv, Readings};
use std::io::{Read, Write};

/// What each row computes, with the defaults for values the rows do not give.
#[derive(Debug, Clone)]
pub enum Job {
    /// Joint torques; wrench columns `fx..mz` override `force`. In tool axes, rows also
    /// give the wrench in world axes (`fx_world..`).
    Torques {
        /// The default wrench (task components).
        force: Vec<f64>,
        /// Its axes.
        frame: Frame,
        /// Gravity and payload.
        load: Load,
        /// Also the motor currents (`i1..`) and the intervals friction leaves them
        /// (`i1_min, i1_max, ..`); needs every joint's drive.
        currents: bool,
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
    /// Where the wrench acts, for a `robot` whose tool point was moved there
    /// ([`crate::query::ContactPoint`]): pose columns still place the tool point, so their
    /// targets are re-aimed at this point of the tool (tool axes, m). `None`: the tool point.
    pub at: Option<[f64; 3]>,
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

impl Batch<'_> {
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
        // No row of a wrench job can be answered without an inverse of a J^T that is not
        // square: say so once, before reading any.
        if let Job::Wrench {
            inversion: Inversion::Exact,
            ..
        } = self.job
        {
            let (joints, components) = (self.robot.dof(), self.robot.task_space.len());
            if joints != components {
                return Err(Error::NotInvertible {
                    joints,
                    task: self.robot.task_space.to_string(),
                    components,
                    condition: f64::INFINITY,
                });
            }
        }
        let Output {
            writer: out,
            name: out_name,
            format,
            flush_each_row,
        } = out;
        let (csv_in, header) = self.open(input, source)?;
        let mut layout = self.layout(&header, source)?;
        let results = self.names(layout.currents.is_some());
        let names = output_names(&header, &mut layout, &results);
        let written = layout.keep.iter().filter(|k| **k).count();
        let io_err = |e: std::io::Error| Error::write(out_name, e);
        let mut sink = RowWriter::new(out, RowFormat::new(format, names, 4)).map_err(io_err)?;
        if flush_each_row {
            sink.flush().map_err(io_err)?;
        }
        let shape = stream::Shape {
            layout: &layout,
            fields: header.len(),
            results: written,
            empty_row: layout.passthrough.len() + written,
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
}

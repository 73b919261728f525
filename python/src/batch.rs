//! One configuration or many: rows of q checked, answered on every core, and the answers
//! laid out with a leading N axis, or without for a single configuration.

use super::error;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use rayon::prelude::*;
use statics::algo::packed::{KernelScratch, TorqueKernel, Wrenches};
use statics::{Robot, Workspace};
use std::sync::OnceLock;

/// Up to this many rows are answered on the calling thread.
const SEQUENTIAL_ROWS: usize = 32;

/// Rows per task of the batched kernel: enough to pay for the hand-over.
const BLOCK_ROWS: usize = 256;

/// A row whose answer is not a number.
const NOT_FINITE: &str = "the answer is not finite (a NaN or infinite input?)";

/// What a bad row does to a batch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OnError {
    /// Raise at the first bad row, naming it.
    Raise,
    /// Fill the row with NaN and go on.
    Nan,
}

impl OnError {
    pub fn parse(text: &str) -> PyResult<OnError> {
        match text {
            "raise" => Ok(OnError::Raise),
            "nan" => Ok(OnError::Nan),
            other => Err(error(format!("errors: '{other}' is neither 'raise' nor 'nan'"))),
        }
    }
}

/// Each column's smallest and largest value in a block of rows, kept from block to block.
struct Extremes {
    low: Vec<f64>,
    high: Vec<f64>,
}

impl Extremes {
    fn new(n: usize) -> Extremes {
        Extremes {
            low: vec![0.0; n],
            high: vec![0.0; n],
        }
    }

    /// True when every row of `q` (a row per `bounds.len()` values) is finite and inside
    /// `bounds`, from each column's extremes.
    fn inside(&mut self, q: &[f64], bounds: &[(f64, f64)]) -> bool {
        let n = bounds.len();
        self.low.fill(f64::INFINITY);
        self.high.fill(f64::NEG_INFINITY);
        let mut finite = true;
        for row in q.chunks_exact(n) {
            for ((v, lo), hi) in row.iter().zip(&mut self.low).zip(&mut self.high) {
                finite &= v.is_finite();
                *lo = lo.min(*v);
                *hi = hi.max(*v);
            }
        }
        let within = |((a, b), (lo, hi)): (&(f64, f64), (&f64, &f64))| lo >= a && hi <= b;
        finite && bounds.iter().zip(self.low.iter().zip(&self.high)).all(within)
    }
}

/// What a block of rows left besides its answers: failed rows, and the count of rows
/// outside the joint limits with the first of them.
struct Done {
    failed: Vec<(usize, String)>,
    outside: (usize, usize),
}

impl Default for Done {
    fn default() -> Done {
        Done {
            failed: Vec::new(),
            outside: (0, usize::MAX),
        }
    }
}

impl Done {
    fn merge(mut a: Done, b: Done) -> Done {
        a.failed.extend(b.failed);
        a.failed.sort_unstable_by_key(|f| f.0);
        a.outside = (a.outside.0 + b.outside.0, a.outside.1.min(b.outside.1));
        a
    }
}

/// Configurations to answer: one (`single`) or rows of `robot.dof()` values.
pub struct Batch<'r> {
    robot: &'r Robot,
    values: &'r [f64],
    rows: usize,
    single: bool,
    /// How many rows are outside the joint limits and the first of them, when a pass over
    /// the rows has counted them on the way.
    outside: OnceLock<(usize, usize)>,
}

impl<'r> Batch<'r> {
    pub fn new(robot: &'r Robot, values: &'r [f64], shape: &[usize]) -> PyResult<Batch<'r>> {
        let n = robot.dof();
        let (rows, single) = match shape {
            [k] if *k == n => (1, true),
            [rows, k] if *k == n => (*rows, false),
            _ => {
                return Err(error(format!(
                    "q: {} has {n} joints, so q is ({n},) or (N, {n}); the array's shape is {shape:?}",
                    robot.name
                )))
            }
        };
        Ok(Batch {
            robot,
            values,
            rows,
            single,
            outside: OnceLock::new(),
        })
    }

    /// One warning for the configurations with joints outside their limits (the first
    /// named), as the command line warns for each.
    pub fn warn_limits(&self, py: Python<'_>) -> PyResult<()> {
        let n = self.robot.dof().max(1);
        let robot = self.robot;
        // Counted without the GIL and without formatting: only the first is put in words.
        let (count, first) = if let Some(counted) = self.outside.get() {
            *counted
        } else if self.rows <= SEQUENTIAL_ROWS {
            self.values
                .chunks(n)
                .enumerate()
                .filter(|(_, q)| !robot.within_limits(q))
                .fold((0, usize::MAX), |(c, f), (k, _)| (c + 1, f.min(k)))
        } else {
            py.detach(|| {
                self.values
                    .par_chunks(n)
                    .enumerate()
                    .filter(|(_, q)| !robot.within_limits(q))
                    .map(|(k, _)| (1_usize, k))
                    .reduce(|| (0, usize::MAX), |a, b| (a.0 + b.0, a.1.min(b.1)))
            })
        };
        if count == 0 {
            return Ok(());
        }
        let q = &self.values[first * n..(first + 1) * n];
        let Some(text) = statics::query::warnings::limit_warnings(robot, q, statics::AngleUnit::Radians)
            .into_iter()
            .next()
        else {
            return Ok(());
        };
        let message = if self.single {
            text
        } else {
            format!(
                "{count} of {} configurations put a joint outside its limits; the first, row {first}: {text}",
                self.rows
            )
        };
        super::warn(py, &message)
    }

    /// True for one configuration (q of shape (dof,)).
    pub fn single(&self) -> bool {
        self.single
    }

    /// The joint values, row after row.
    pub fn values(&self) -> &[f64] {
        self.values
    }

    /// Each row's answer of `width` numbers from `f(ws, row_index, q, extra_row, out)`, in parallel;
    /// `extra` holds one row of `extra_width` numbers for all, or one per configuration.
    /// Returns the answers and each failed row's message.
    pub fn run<F>(
        &self,
        width: usize,
        extra: &[f64],
        extra_width: usize,
        f: F,
    ) -> (Vec<f64>, Vec<(usize, String)>)
    where
        F: Fn(&mut Workspace, usize, &[f64], &[f64], &mut [f64]) -> statics::Result<()> + Sync,
    {
        let n = self.robot.dof();
        let per_row = extra_width > 0 && extra.len() > extra_width;
        let mut out = vec![0.0; self.rows * width];
        let mut failed: Vec<(usize, String)> = Vec::new();
        if self.rows == 0 || width == 0 {
            return (out, failed);
        }
        if per_row && extra.len() != self.rows * extra_width {
            failed.push((
                0,
                format!(
                    "{} rows of q but {} rows of the second input",
                    self.rows,
                    extra.len() / extra_width
                ),
            ));
            // No answers: the caller raises whatever `errors` says.
            return (Vec::new(), failed);
        }
        let answer_row = |ws: &mut Workspace, (k, row): (usize, &mut [f64])| {
            let q = &self.values[k * n..(k + 1) * n];
            let e = match (per_row, extra_width) {
                (_, 0) => &[][..],
                (true, w) => &extra[k * w..(k + 1) * w],
                (false, _) => extra,
            };
            let answer = f(ws, k, q, e, row).and_then(|()| {
                row.iter()
                    .all(|v| v.is_finite())
                    .then_some(())
                    .ok_or_else(|| statics::Error::input(NOT_FINITE))
            });
            answer.err().map(|e| {
                row.fill(f64::NAN);
                (k, super::message(&e))
            })
        };
        if self.rows <= SEQUENTIAL_ROWS {
            // Handing a few rows to the pool costs more than answering them.
            let mut ws = Workspace::new(self.robot);
            failed.extend(
                out.chunks_mut(width)
                    .enumerate()
                    .filter_map(|kr| answer_row(&mut ws, kr)),
            );
            return (out, failed);
        }
        let results: Vec<Option<(usize, String)>> = out
            .par_chunks_mut(width)
            .enumerate()
            .map_init(|| Workspace::new(self.robot), answer_row)
            .collect();
        failed.extend(results.into_iter().flatten());
        (out, failed)
    }

    /// `tau = J^T F + G` for every row from the batched kernel into `out`, in blocks of
    /// rows in parallel; `wrench` holds one wrench of `m` numbers for all rows, one per
    /// row, or none. Returns each failed row's message, or what does not fit.
    pub fn run_kernel(
        &self,
        kernel: &TorqueKernel,
        wrench: &[f64],
        m: usize,
        how: (statics::Frame, statics::Load),
        out: &mut [f64],
    ) -> Result<Vec<(usize, String)>, String> {
        let n = self.robot.dof();
        if out.len() != self.rows * n {
            return Err(format!("{} answers for {} rows of {n}", out.len(), self.rows));
        }
        let wrenches = if wrench.is_empty() {
            Wrenches::None
        } else if wrench.len() == m {
            Wrenches::One(wrench)
        } else if wrench.len() == self.rows * m {
            Wrenches::PerRow(wrench)
        } else {
            return Err(format!(
                "{} rows of q but {} rows of the second input",
                self.rows,
                wrench.len() / m
            ));
        };
        if self.rows == 0 || n == 0 {
            return Ok(Vec::new());
        }
        // The range each joint's value must lie in, as `Robot::within_limits` has it.
        let bounds: Vec<(f64, f64)> = self.robot.joints.iter().map(|j| j.accepted_range()).collect();
        let block = |(scratch, extremes): &mut (KernelScratch, Extremes), (b, tau): (usize, &mut [f64])| {
            let rows = b * BLOCK_ROWS..b * BLOCK_ROWS + tau.len() / n;
            let w = match wrenches {
                Wrenches::PerRow(w) => Wrenches::PerRow(&w[rows.start * m..rows.end * m]),
                other => other,
            };
            let q = &self.values[rows.start * n..rows.end * n];
            let mut done = Done::default();
            if let Err(e) = kernel.torques(scratch, q, w, how, tau, None) {
                // Lengths are checked above: this is a bug, reported on the rows it hits.
                done.failed = rows.map(|k| (k, super::message(&e))).collect();
                return done;
            }
            // The limits are counted here, while the rows are in cache; a block whose every
            // value lies inside them (the usual case) is cleared by its columns' extremes.
            let finite = tau.iter().all(|v| v.is_finite());
            if finite && extremes.inside(q, &bounds) {
                return done;
            }
            for ((k, row), q) in rows.zip(tau.chunks_exact_mut(n)).zip(q.chunks_exact(n)) {
                if !finite && !row.iter().all(|v| v.is_finite()) {
                    row.fill(f64::NAN);
                    done.failed.push((k, NOT_FINITE.to_string()));
                }
                let inside = q
                    .iter()
                    .zip(&bounds)
                    .fold(true, |ok, (v, (lo, hi))| ok & (v >= lo) & (v <= hi));
                if !inside {
                    done.outside = (done.outside.0 + 1, done.outside.1.min(k));
                }
            }
            done
        };
        let done = if self.rows <= SEQUENTIAL_ROWS {
            let mut scratch = (kernel.scratch(), Extremes::new(n));
            block(&mut scratch, (0, out))
        } else {
            out.par_chunks_mut(BLOCK_ROWS * n)
                .enumerate()
                .map_init(|| (kernel.scratch(), Extremes::new(n)), block)
                .reduce(Done::default, Done::merge)
        };
        // Set once: a batch runs once.
        let _ = self.outside.set(done.outside);
        Ok(done.failed)
    }

    /// [`Batch::run_kernel`] with the GIL released, finished as [`Batch::finish`].
    pub fn kernel_answers<'py>(
        &self,
        py: Python<'py>,
        kernel: &TorqueKernel,
        wrench: &[f64],
        m: usize,
        how: (statics::Frame, statics::Load),
        on_error: OnError,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.robot.dof();
        // numpy's allocation, which asks for huge pages: a fresh Vec of this size costs a
        // page fault per 4 KiB.
        let out = PyArray1::<f64>::zeros(py, self.rows * n, false);
        let failed = {
            let mut guard = out.readwrite();
            let values = guard.as_slice_mut().map_err(error)?;
            py.detach(|| self.run_kernel(kernel, wrench, m, how, values))
        }
        .map_err(error)?;
        self.finish_array(py, out, failed, on_error, &[n])
    }

    /// The answers as an array of `shape` per row (with the leading N axis for a batch),
    /// or the error of the first failed row.
    pub fn finish<'py>(
        &self,
        py: Python<'py>,
        values: Vec<f64>,
        failed: Vec<(usize, String)>,
        on_error: OnError,
        shape: &[usize],
    ) -> PyResult<Bound<'py, PyAny>> {
        if let (Some((_, message)), true) = (failed.first(), values.is_empty()) {
            return Err(error(message));
        }
        self.finish_array(py, PyArray1::from_vec(py, values), failed, on_error, shape)
    }

    /// [`Batch::finish`] for answers already in an array (flat, row after row).
    pub fn finish_array<'py>(
        &self,
        py: Python<'py>,
        values: Bound<'py, PyArray1<f64>>,
        failed: Vec<(usize, String)>,
        on_error: OnError,
        shape: &[usize],
    ) -> PyResult<Bound<'py, PyAny>> {
        if let Some((k, message)) = failed.first() {
            if self.single {
                return Err(error(message));
            }
            if on_error == OnError::Raise {
                return Err(error(format!("row {k}: {message}")));
            }
            let rows: Vec<String> = failed.iter().take(5).map(|(k, _)| k.to_string()).collect();
            super::warn(
                py,
                &format!(
                    "{} of {} rows could not be computed and are NaN (rows {}{}); the first: {message}",
                    failed.len(),
                    self.rows,
                    rows.join(", "),
                    if failed.len() > 5 { ", ..." } else { "" }
                ),
            )?;
        }
        self.warn_limits(py)?;
        let mut full = Vec::with_capacity(shape.len() + 1);
        if !self.single {
            full.push(self.rows);
        }
        full.extend_from_slice(shape);
        if full.len() == 1 {
            return Ok(values.into_any());
        }
        Ok(values.reshape(full)?.into_any())
    }
}

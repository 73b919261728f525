//! One configuration or many: rows of q checked, answered on every core, and the answers
//! laid out with a leading N axis, or without for a single configuration.

use super::{array, error};
use pyo3::prelude::*;
use rayon::prelude::*;
use statics::{Robot, Workspace};

/// Up to this many rows are answered on the calling thread.
const SEQUENTIAL_ROWS: usize = 32;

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

/// Configurations to answer: one (`single`) or rows of `robot.dof()` values.
pub struct Batch<'r> {
    robot: &'r Robot,
    values: Vec<f64>,
    rows: usize,
    single: bool,
}

impl<'r> Batch<'r> {
    pub fn new(robot: &'r Robot, values: Vec<f64>, shape: &[usize]) -> PyResult<Batch<'r>> {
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
        })
    }

    /// One warning for the configurations with joints outside their limits (the first
    /// named), as the command line warns for each.
    pub fn warn_limits(&self, py: Python<'_>) -> PyResult<()> {
        let n = self.robot.dof().max(1);
        let robot = self.robot;
        // Counted without the GIL and without formatting: only the first is put in words.
        let (count, first) = if self.rows <= SEQUENTIAL_ROWS {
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
        &self.values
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
                row.iter().all(|v| v.is_finite()).then_some(()).ok_or_else(|| {
                    statics::Error::input("the answer is not finite (a NaN or infinite input?)")
                })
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
        if let Some((k, message)) = failed.first() {
            if values.is_empty() {
                return Err(error(message));
            }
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
        array(py, values, &full)
    }
}

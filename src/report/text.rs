//! What the answers' renderers share: the style of a report, and the small pieces of text
//! every renderer writes (a tuple of values, a utilisation, a wrench's rows).

use super::table::{self, fixed};
use super::Record;
use crate::model::{AngleUnit, Robot};

/// How a report shows its numbers, and when it warns.
#[derive(Debug, Clone)]
pub struct Style {
    /// Decimals in tables (CSV and JSON always carry full precision).
    pub precision: usize,
    /// The unit of joint values and angles.
    pub unit: AngleUnit,
    /// The pose as the caller wrote it, for the heading of an IK report.
    pub pose_text: Option<String>,
    /// Condition number of the task Jacobian above which a wrench (or a weighing) comes
    /// with a warning: a 1 % error in the torques can change the wrench by up to `cond` %.
    pub max_cond: f64,
}

pub use crate::query::warnings::MAX_COND;

impl Default for Style {
    fn default() -> Style {
        Style {
            precision: 4,
            unit: AngleUnit::Degrees,
            pose_text: None,
            max_cond: MAX_COND,
        }
    }
}

/// `(a, b, c)` with the table precision, for headings.
pub fn tuple(values: &[f64], precision: usize) -> String {
    let parts: Vec<String> = values.iter().map(|v| fixed(*v, precision)).collect();
    format!("({})", parts.join(", "))
}

/// `42.0 %`, or `OVER 120.5 %` past the limit.
pub fn percent(u: f64) -> String {
    if u > 1.0 {
        format!("OVER {:.1} %", u * 100.0)
    } else {
        format!("{:.1} %", u * 100.0)
    }
}

/// A wrench's rows (`component, value, unit`) and fields, with each component's
/// worst-case error (`fx_err`, ..., `value +/- err`) where known.
pub fn wrench_rows(
    robot: &Robot,
    f: &[f64],
    err: Option<&[f64]>,
    record: &mut Record,
    precision: usize,
) -> comfy_table::Table {
    let mut t = table::new(&["component", "value", "unit"], 1);
    for (k, (c, v)) in robot.task_space.components().iter().zip(f).enumerate() {
        record.push(c.wrench_name(), *v);
        let mut value = fixed(*v, precision);
        if let Some(e) = err.map(|e| e[k]) {
            record.push(format!("{}_err", c.wrench_name()), e);
            value = format!("{value} +/- {}", fixed(e, precision));
        }
        t.add_row(vec![
            c.wrench_name().to_string(),
            value,
            c.wrench_unit().to_string(),
        ]);
    }
    t
}

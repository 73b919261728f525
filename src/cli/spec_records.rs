//! What one entry of `statics run` came to, and its machine-readable records: its JSON
//! object, its CSV rows (one per result field).

use statics::report::{json_number, Cell};
use statics::spec::Expected;

/// One checked field.
pub struct Checked {
    pub field: String,
    pub expected: Expected,
    pub got: Expected,
}

impl Checked {
    pub fn passes(&self, tol: f64) -> bool {
        self.expected.passes(&self.got, tol)
    }

    /// The difference got - expected: a number, a list (one per element), or nothing for
    /// true/false.
    pub fn difference(&self) -> Option<Vec<f64>> {
        self.expected.differences(&self.got)
    }

    /// The largest difference in size, for a table cell.
    pub fn largest_difference(&self) -> Option<f64> {
        self.difference().map(|d| {
            d.into_iter()
                .fold(0.0, |m: f64, x| if x.abs() > m.abs() { x } else { m })
        })
    }

    fn difference_json(&self) -> serde_json::Value {
        match (self.difference(), &self.expected) {
            (Some(d), Expected::Number(_)) => json_number(d[0]),
            (Some(d), _) => serde_json::Value::Array(d.into_iter().map(json_number).collect()),
            (None, _) => serde_json::Value::Null,
        }
    }

    fn difference_cell(&self) -> Cell {
        match (self.difference(), &self.expected) {
            (Some(d), Expected::Number(_)) => Cell::Number(d[0]),
            (Some(d), _) => {
                Cell::Text(serde_json::Value::Array(d.into_iter().map(json_number).collect()).to_string())
            }
            (None, _) => Cell::Empty,
        }
    }

    fn cell(v: &Expected) -> Cell {
        match v {
            Expected::Number(x) => Cell::Number(*x),
            other => Cell::Text(other.json().to_string()),
        }
    }
}

pub struct Outcome {
    pub name: String,
    pub command: &'static str,
    pub line: Option<usize>,
    /// The command's JSON result (or, for a sweep, the files it wrote).
    pub result: std::result::Result<serde_json::Value, String>,
    pub checks: Vec<Checked>,
    pub tol: f64,
    pub table: Option<String>,
}

impl Outcome {
    /// An entry that could not be read.
    pub fn error(name: String, message: String) -> Outcome {
        Outcome {
            name,
            command: "?",
            line: None,
            result: Err(message),
            checks: Vec::new(),
            tol: 1e-6,
            table: None,
        }
    }

    pub fn passed(&self) -> bool {
        self.result.is_ok() && self.checks.iter().all(|c| c.passes(self.tol))
    }
}

pub fn json(o: &Outcome) -> serde_json::Value {
    let check = (!o.checks.is_empty()).then(|| {
        serde_json::json!({
            "pass": o.passed(),
            "tol": json_number(o.tol),
            "fields": o.checks.iter().map(|c| serde_json::json!({
                "field": c.field,
                "expected": c.expected.json(),
                "got": c.got.json(),
                "difference": c.difference_json(),
            })).collect::<Vec<_>>(),
        })
    });
    serde_json::json!({
        "name": o.name,
        "command": o.command,
        "result": o.result.as_ref().ok(),
        "check": check,
        "error": o.result.as_ref().err(),
    })
}

/// An outcome's CSV rows: one per result field (or one for its error).
pub fn csv_rows(o: &Outcome) -> Vec<Vec<Cell>> {
    let text = |s: &str| Cell::Text(s.to_string());
    let v = match &o.result {
        Err(e) => {
            return vec![vec![
                text(&o.name),
                text(o.command),
                text("error"),
                text(e),
                Cell::Empty,
                Cell::Empty,
                text("false"),
            ]]
        }
        Ok(v) => v,
    };
    let row = |field: &str, value: Cell, check: Option<&Checked>| {
        let (exp, diff, pass) = match check {
            Some(c) => (
                Checked::cell(&c.expected),
                c.difference_cell(),
                text(&c.passes(o.tol).to_string()),
            ),
            None => (Cell::Empty, Cell::Empty, Cell::Empty),
        };
        vec![
            text(&o.name),
            text(o.command),
            text(field),
            value,
            exp,
            diff,
            pass,
        ]
    };
    let mut rows = Vec::new();
    for (k, val) in v.as_object().into_iter().flatten() {
        let value = val
            .as_f64()
            .map(Cell::Number)
            .unwrap_or_else(|| text(&val.as_str().map(String::from).unwrap_or_else(|| val.to_string())));
        rows.push(row(k, value, o.checks.iter().find(|c| &c.field == k)));
    }
    // A check inside an object (`a.b`) gets a row of its own after the result's fields.
    for c in o.checks.iter().filter(|c| c.field.contains('.')) {
        rows.push(row(&c.field, Checked::cell(&c.got), Some(c)));
    }
    rows
}

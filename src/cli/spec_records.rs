//! What one entry of `statics run` came to, and its machine-readable records: its JSON
//! object, its CSV rows (one per result field).

use statics::report::{json_number, Cell};

/// One checked field.
pub struct Checked {
    pub field: String,
    pub expected: f64,
    pub got: f64,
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
        self.result.is_ok() && self.checks.iter().all(|c| (c.got - c.expected).abs() <= self.tol)
    }
}

pub fn json(o: &Outcome) -> serde_json::Value {
    let check = (!o.checks.is_empty()).then(|| {
        serde_json::json!({
            "pass": o.passed(),
            "tol": json_number(o.tol),
            "fields": o.checks.iter().map(|c| serde_json::json!({
                "field": c.field,
                "expected": json_number(c.expected),
                "got": json_number(c.got),
                "difference": json_number(c.got - c.expected),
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
    let mut rows = Vec::new();
    for (k, val) in v.as_object().into_iter().flatten() {
        let value = val
            .as_f64()
            .map(Cell::Number)
            .unwrap_or_else(|| text(&val.as_str().map(String::from).unwrap_or_else(|| val.to_string())));
        let check = o.checks.iter().find(|c| &c.field == k);
        let (exp, diff, pass) = match check {
            Some(c) => (
                Cell::Number(c.expected),
                Cell::Number(c.got - c.expected),
                text(&((c.got - c.expected).abs() <= o.tol).to_string()),
            ),
            None => (Cell::Empty, Cell::Empty, Cell::Empty),
        };
        rows.push(vec![
            text(&o.name),
            text(o.command),
            text(k),
            value,
            exp,
            diff,
            pass,
        ]);
    }
    rows
}

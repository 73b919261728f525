//! What the entries of a spec came to, and how `statics run` shows them: a table with the
//! checks for people, or CSV and JSON with one row (or object) per result field.

use statics::report::table::{self, compact};
use statics::report::{json_number, number, Cell, Format, Rows};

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
    pub fn passed(&self) -> bool {
        self.result.is_ok() && self.checks.iter().all(|c| (c.got - c.expected).abs() <= self.tol)
    }
}

/// The outcomes in `format`.
pub fn render(outcomes: &[Outcome], format: Format) -> String {
    match format {
        Format::Json => json(outcomes),
        Format::Csv => csv(outcomes),
        Format::Table => table(outcomes),
    }
}

fn json(outcomes: &[Outcome]) -> String {
    let list: Vec<serde_json::Value> = outcomes
        .iter()
        .map(|o| {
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
        })
        .collect();
    format!("{}\n", serde_json::Value::Array(list))
}

fn csv(outcomes: &[Outcome]) -> String {
    let names = [
        "name",
        "command",
        "field",
        "value",
        "expected",
        "difference",
        "pass",
    ];
    let mut rows = Vec::new();
    for o in outcomes {
        let text = |s: &str| Cell::Text(s.to_string());
        match &o.result {
            Err(e) => rows.push(vec![
                text(&o.name),
                text(o.command),
                text("error"),
                text(e),
                Cell::Empty,
                Cell::Empty,
                text("false"),
            ]),
            Ok(v) => {
                for (k, val) in v.as_object().into_iter().flatten() {
                    let value = val.as_f64().map(Cell::Number).unwrap_or_else(|| {
                        text(&val.as_str().map(String::from).unwrap_or_else(|| val.to_string()))
                    });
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
            }
        }
    }
    let report = statics::report::Report {
        machine: statics::report::Machine::Rows(Rows {
            names: names.iter().map(|n| n.to_string()).collect(),
            rows,
        }),
        table: String::new(),
        warnings: Vec::new(),
    };
    report.render(Format::Csv).unwrap_or_default()
}

fn table(outcomes: &[Outcome]) -> String {
    let mut out = String::new();
    for o in outcomes {
        let line = o.line.map_or(String::new(), |l| format!(" (line {l})"));
        out.push_str(&format!("== {}: {}{line}\n", o.name, o.command));
        match &o.result {
            Err(e) => out.push_str(&format!("error: {e}\n\n")),
            Ok(v) => {
                if let Some(t) = &o.table {
                    out.push_str(t);
                } else if o.command == "sweep" {
                    let files: Vec<&str> = ["output", "plot"]
                        .iter()
                        .filter_map(|k| v.get(*k).and_then(|x| x.as_str()))
                        .collect();
                    out.push_str(&format!("wrote {}\n", files.join(" and ")));
                }
                if !o.checks.is_empty() {
                    let mut t = table::new(&["check", "expected", "got", "difference", "result"], 1);
                    for c in &o.checks {
                        let d = c.got - c.expected;
                        t.add_row(vec![
                            c.field.clone(),
                            number(c.expected),
                            number(c.got),
                            compact(d),
                            if d.abs() <= o.tol {
                                "pass".into()
                            } else {
                                "FAIL".into()
                            },
                        ]);
                    }
                    out.push_str(&format!("\nchecks (tolerance {}):\n\n{t}\n", number(o.tol)));
                }
                out.push('\n');
            }
        }
    }
    out.push_str(&summary(outcomes));
    out
}

/// The last line: how many entries ran, and how many of those with checks passed them; an
/// entry without checks ran, it did not pass anything.
fn summary(outcomes: &[Outcome]) -> String {
    let total = outcomes.len();
    let ran = outcomes.iter().filter(|o| o.result.is_ok()).count();
    let checked = outcomes
        .iter()
        .filter(|o| o.result.is_ok() && !o.checks.is_empty())
        .count();
    let passed = outcomes
        .iter()
        .filter(|o| !o.checks.is_empty() && o.passed())
        .count();
    if checked == ran {
        return format!("{passed} of {total} entries ran and passed their checks\n");
    }
    format!(
        "{ran} of {total} entries ran; {passed} of the {checked} with checks passed them, {} had no checks\n",
        ran - checked
    )
}

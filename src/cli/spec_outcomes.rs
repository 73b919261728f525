//! What the entries of a spec came to, and how `statics run` shows them: a table with the
//! checks for people, or CSV and JSON with one row (or object) per result field.

use statics::report::table::{self, compact};
use statics::report::{json_number, number, Cell, Format, RowFormat, RowWriter};
use std::io::Write;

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

/// Writes outcomes as they come, keeping only their tally: a spec's memory does not grow
/// with its results.
pub struct OutcomeStream<W: Write> {
    sink: Sink<W>,
    format: Format,
    tally: Tally,
}

enum Sink<W: Write> {
    Csv(RowWriter<W>),
    Text(W),
}

/// What the entries came to so far.
#[derive(Default)]
pub struct Tally {
    pub total: usize,
    pub ran: usize,
    pub checked: usize,
    pub passed: usize,
    pub failed: usize,
    /// The first failed entries' names, quoted (the error message lists these).
    pub first_failed: Vec<String>,
}

/// Failed entries named in the final error; the rest are counted.
const NAMED_FAILURES: usize = 20;

const CSV_NAMES: [&str; 7] = [
    "name",
    "command",
    "field",
    "value",
    "expected",
    "difference",
    "pass",
];

impl<W: Write> OutcomeStream<W> {
    pub fn new(mut out: W, format: Format) -> std::io::Result<OutcomeStream<W>> {
        let sink = match format {
            Format::Csv => Sink::Csv(RowWriter::new(
                out,
                RowFormat::new(Format::Csv, CSV_NAMES.iter().map(|n| n.to_string()).collect(), 4),
            )?),
            Format::Json => {
                out.write_all(b"[")?;
                Sink::Text(out)
            }
            Format::Table => Sink::Text(out),
        };
        Ok(OutcomeStream {
            sink,
            format,
            tally: Tally::default(),
        })
    }

    /// Writes one outcome and counts it.
    pub fn push(&mut self, o: &Outcome) -> std::io::Result<()> {
        let first = self.tally.total == 0;
        let t = &mut self.tally;
        t.total += 1;
        if o.result.is_ok() {
            t.ran += 1;
            if !o.checks.is_empty() {
                t.checked += 1;
            }
        }
        if !o.checks.is_empty() && o.passed() {
            t.passed += 1;
        }
        if !o.passed() {
            t.failed += 1;
            if t.first_failed.len() < NAMED_FAILURES {
                t.first_failed.push(format!("'{}'", o.name));
            }
        }
        match (&mut self.sink, self.format) {
            (Sink::Csv(w), _) => csv_rows(o).iter().try_for_each(|row| w.write_cells(row)),
            (Sink::Text(w), Format::Json) => {
                if !first {
                    w.write_all(b",")?;
                }
                w.write_all(json(o).to_string().as_bytes())
            }
            (Sink::Text(w), _) => w.write_all(table(o).as_bytes()),
        }
    }

    /// Ends the output (the JSON array's bracket, the table's summary line) and hands back
    /// the tally.
    pub fn finish(self) -> std::io::Result<Tally> {
        match self.sink {
            Sink::Csv(w) => {
                w.finish()?;
            }
            Sink::Text(mut w) => {
                match self.format {
                    Format::Json => w.write_all(b"]\n")?,
                    _ => w.write_all(summary(&self.tally).as_bytes())?,
                }
                w.flush()?;
            }
        }
        Ok(self.tally)
    }
}

fn json(o: &Outcome) -> serde_json::Value {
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
fn csv_rows(o: &Outcome) -> Vec<Vec<Cell>> {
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

/// An outcome's block in the table: its heading, its table or error, its checks.
fn table(o: &Outcome) -> String {
    let mut out = String::new();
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
    out
}

/// The last line: how many entries ran, and how many of those with checks passed them; an
/// entry without checks ran, it did not pass anything.
fn summary(t: &Tally) -> String {
    let (total, ran, checked, passed) = (t.total, t.ran, t.checked, t.passed);
    if checked == ran {
        return format!("{passed} of {total} entries ran and passed their checks\n");
    }
    format!(
        "{ran} of {total} entries ran; {passed} of the {checked} with checks passed them, {} had no checks\n",
        ran - checked
    )
}

//! What the entries of a spec came to, and how `statics run` shows them: a table with the
//! checks for people, or CSV and JSON with one row (or object) per result field.

use super::spec_records::{csv_rows, json, Outcome};
use statics::report::table::{self, compact};
use statics::report::{number, Format, RowFormat, RowWriter};
use std::io::Write;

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
                    t.add_row(vec![
                        c.field.clone(),
                        c.expected.text(),
                        c.got.text(),
                        c.largest_difference().map_or("-".into(), compact),
                        if c.passes(o.tol) {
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
    if checked == 0 {
        return format!("{ran} of {total} entries ran; none has checks\n");
    }
    if checked == ran && passed == checked {
        return format!("{passed} of {total} entries ran and passed their checks\n");
    }
    let unchecked = match ran - checked {
        0 => String::new(),
        n => format!(", {n} had no checks"),
    };
    format!("{ran} of {total} entries ran; {passed} of the {checked} with checks passed them{unchecked}\n")
}

//! The output model. Every answer becomes a [`Report`]: its machine-readable part (one flat
//! [`Record`], a list of rows, or a nested JSON document with a CSV table beside it), the
//! people's view as text, and the warnings that go with it. One renderer per format draws
//! it; the rules for `-0.0`, non-finite values and precision live in [`crate::output::rows`].
//!
//! Sweeps and batch runs stream their rows through [`crate::output::RowWriter`] instead of
//! building a report. Nothing here depends on the command line.

pub mod answers;
pub mod calibration;
pub mod insertion;
pub mod insertion_plot;
pub mod load_diagram_plot;
pub mod polytope;
pub mod polytope_plot;
mod solutions;
mod stiffness;
pub mod text;
pub mod tool_load;
mod weighing;

// The output primitives live a layer down, where the engines can stream through them; they
// are reached from here too, where a reader of answers looks for them.
pub use crate::output::{atomic, json_number, number, plot, rows, table, Cell, Format, RowFormat, RowWriter};
pub use answers::report;
pub use text::Style;

use crate::error::{Error, Result};

/// One flat result: named numbers in output order.
#[derive(Debug, Default, Clone)]
pub struct Record {
    fields: Vec<(String, f64)>,
    /// Fields that may be infinite (a condition number at a singularity): facts about the
    /// configuration, not results; they render as `inf` in CSV and `null` in JSON.
    unbounded: Vec<bool>,
    /// Fields that are counts or indices (a joint number): written without ".0".
    integer: Vec<bool>,
}

impl Record {
    /// An empty record.
    pub fn new() -> Record {
        Record::default()
    }

    /// Appends a field; the record is refused if it is not finite.
    pub fn push(&mut self, name: impl Into<String>, value: f64) {
        self.fields.push((name.into(), value));
        self.unbounded.push(false);
        self.integer.push(false);
    }

    /// Appends a count or an index (a joint number), written as a whole number.
    pub fn push_integer(&mut self, name: impl Into<String>, value: usize) {
        self.fields.push((name.into(), value as f64));
        self.unbounded.push(false);
        self.integer.push(true);
    }

    /// Appends a field that may be infinite (never NaN), such as a condition number.
    pub fn push_unbounded(&mut self, name: impl Into<String>, value: f64) {
        self.fields.push((name.into(), value));
        self.unbounded.push(!value.is_nan());
        self.integer.push(false);
    }

    /// The fields in order.
    pub fn fields(&self) -> &[(String, f64)] {
        &self.fields
    }

    /// The first field whose value is NaN or infinite, if any: such a record is never printed.
    pub fn first_non_finite(&self) -> Option<&str> {
        self.fields
            .iter()
            .zip(&self.unbounded)
            .find(|((_, v), unbounded)| !v.is_finite() && !**unbounded)
            .map(|((n, _), _)| n.as_str())
    }

    fn render(&self, format: Format) -> String {
        let names: Vec<String> = self.fields.iter().map(|(n, _)| n.clone()).collect();
        let cells: Vec<Cell> = self
            .fields
            .iter()
            .zip(&self.integer)
            .map(|((_, v), int)| {
                if *int {
                    Cell::Integer(*v as i64)
                } else {
                    Cell::Number(*v)
                }
            })
            .collect();
        rows::single(format, &names, &cells)
    }
}

/// A list of rows with named columns, rendered whole.
#[derive(Debug, Default, Clone)]
pub struct Rows {
    /// Column names: the CSV header and the JSON keys.
    pub names: Vec<String>,
    /// One cell per column in each row.
    pub rows: Vec<Vec<Cell>>,
}

/// The machine-readable part of a report.
#[derive(Debug, Clone)]
pub enum Machine {
    /// One flat record: CSV header and one row, one JSON object. Never printed with a
    /// non-finite value.
    Record(Record),
    /// A list of rows: CSV with a header, a JSON array of objects.
    Rows(Rows),
    /// A nested JSON document, and a CSV table of its main rows.
    Document {
        /// The JSON form.
        json: serde_json::Value,
        /// The CSV form.
        csv: Rows,
    },
}

/// A rendered answer: what each format shows, and the warnings that go with it.
#[derive(Debug, Clone)]
pub struct Report {
    /// CSV and JSON.
    pub machine: Machine,
    /// The people's view (tables and sentences).
    pub table: String,
    /// Things the reader should know about this answer, one sentence each.
    pub warnings: Vec<String>,
}

impl Report {
    /// The report in `format`; a record with a non-finite value is an error in every format,
    /// so that no NaN is ever shown as a result.
    pub fn render(&self, format: Format) -> Result<String> {
        if let Machine::Record(r) = &self.machine {
            if let Some(field) = r.first_non_finite() {
                return Err(Error::NotFinite {
                    field: field.to_string(),
                });
            }
        }
        Ok(match (format, &self.machine) {
            (Format::Table, _) => self.table.clone(),
            (f, Machine::Record(r)) => r.render(f),
            (f, Machine::Rows(r)) => rows::many(f, &r.names, &r.rows),
            (Format::Json, Machine::Document { json, .. }) => format!("{json}\n"),
            (f, Machine::Document { csv, .. }) => rows::many(f, &csv.names, &csv.rows),
        })
    }

    /// The JSON form as a value (for checks on the result, as `statics run` makes).
    pub fn json(&self) -> Result<serde_json::Value> {
        let text = self.render(Format::Json)?;
        serde_json::from_str(&text).map_err(|e| Error::input(format!("unreadable result: {e}")))
    }
}

//! Rows of named cells, streamed: a header, then one row at a time, in CSV, JSON (an array of
//! flat objects, or one object for a single record) or a fixed-width table. This is the one
//! place where a value becomes text: `-0.0` is written as `0.0`, a non-finite number is an
//! empty CSV cell (`inf` / `-inf` for infinities) and a JSON `null`.
//!
//! Rows may be formatted on worker threads into byte buffers ([`RowFormat`]) and written in
//! order ([`RowWriter`]); formatting a row of numbers does not allocate.

use super::table::fixed;
use super::Format;
use std::io::{self, Write};

/// One value of a row.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// A number, written in its shortest round-trip form.
    Number(f64),
    /// Text, quoted in CSV where it needs it and escaped in JSON.
    Text(String),
    /// No value: an empty CSV cell, a JSON `null`.
    Empty,
}

impl From<f64> for Cell {
    fn from(v: f64) -> Cell {
        Cell::Number(v)
    }
}

impl From<Option<f64>> for Cell {
    fn from(v: Option<f64>) -> Cell {
        v.map_or(Cell::Empty, Cell::Number)
    }
}

/// Writes a number in CSV: shortest round trip, `inf`/`-inf`, empty for NaN.
#[inline(always)]
fn csv_number(numbers: &mut ryu::Buffer, out: &mut impl Write, v: f64) -> io::Result<()> {
    if v.is_finite() {
        // Adding 0.0 turns -0.0 into 0.0, which scripts compare more happily.
        out.write_all(numbers.format_finite(v + 0.0).as_bytes())
    } else if v.is_infinite() {
        out.write_all(if v > 0.0 { b"inf" } else { b"-inf" })
    } else {
        Ok(())
    }
}

/// Writes a number in JSON: shortest round trip, `null` when not finite (JSON has no NaN).
#[inline(always)]
fn json_number(numbers: &mut ryu::Buffer, out: &mut impl Write, v: f64) -> io::Result<()> {
    if v.is_finite() {
        out.write_all(numbers.format_finite(v + 0.0).as_bytes())
    } else {
        out.write_all(b"null")
    }
}

/// A CSV field, quoted when it holds a delimiter, a quote or a line break.
pub(crate) fn csv_text(text: &str) -> std::borrow::Cow<'_, str> {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\"")).into()
    } else {
        text.into()
    }
}

fn json_text(text: &str) -> String {
    serde_json::Value::String(text.to_string()).to_string()
}

fn write_cell(
    format: Format,
    numbers: &mut ryu::Buffer,
    out: &mut impl Write,
    cell: &Cell,
) -> io::Result<()> {
    match (format, cell) {
        (Format::Json, Cell::Number(v)) => json_number(numbers, out, *v),
        (Format::Json, Cell::Text(t)) => out.write_all(json_text(t).as_bytes()),
        (Format::Json, Cell::Empty) => out.write_all(b"null"),
        (_, Cell::Number(v)) => csv_number(numbers, out, *v),
        (_, Cell::Text(t)) => out.write_all(csv_text(t).as_bytes()),
        (_, Cell::Empty) => Ok(()),
    }
}

/// How rows look: shared, read-only, by every thread that formats rows.
#[derive(Debug, Clone)]
pub struct RowFormat {
    format: Format,
    names: Vec<String>,
    /// `"name":` for each column, escaped once.
    keys: Vec<String>,
    widths: Vec<usize>,
    precision: usize,
}

impl RowFormat {
    /// Columns `names` in `format`; `precision` is the number of decimals in tables.
    pub fn new(format: Format, names: Vec<String>, precision: usize) -> RowFormat {
        // Wide enough for the names and for values up to 1e5 with the chosen decimals.
        let widths = names.iter().map(|n| n.len().max(precision + 8)).collect();
        let keys = names.iter().map(|n| format!("{}:", json_text(n))).collect();
        RowFormat {
            format,
            names,
            keys,
            widths,
            precision,
        }
    }

    /// The output format.
    pub fn format(&self) -> Format {
        self.format
    }

    /// The column names.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    fn header(&self, out: &mut impl Write) -> io::Result<()> {
        match self.format {
            Format::Csv => {
                let names: Vec<_> = self.names.iter().map(|n| csv_text(n)).collect();
                writeln!(out, "{}", names.join(","))
            }
            Format::Json => out.write_all(b"["),
            Format::Table => {
                for (n, w) in self.names.iter().zip(&self.widths) {
                    write!(out, "| {n:>w$} ")?;
                }
                writeln!(out, "|")?;
                for w in &self.widths {
                    write!(out, "|{}:", "-".repeat(w + 1))?;
                }
                writeln!(out, "|")
            }
        }
    }

    /// Appends one row of numbers (one per column). JSON rows always start with `,\n`;
    /// [`RowWriter`] drops the comma before the first row of the output.
    pub fn write_numbers(
        &self,
        numbers: &mut ryu::Buffer,
        out: &mut impl Write,
        values: &[f64],
    ) -> io::Result<()> {
        debug_assert_eq!(values.len(), self.names.len());
        match self.format {
            Format::Csv => {
                for (i, v) in values.iter().enumerate() {
                    if i > 0 {
                        out.write_all(b",")?;
                    }
                    csv_number(numbers, out, *v)?;
                }
                out.write_all(b"\n")
            }
            Format::Json => {
                out.write_all(b",\n{")?;
                for (i, (k, v)) in self.keys.iter().zip(values).enumerate() {
                    if i > 0 {
                        out.write_all(b",")?;
                    }
                    out.write_all(k.as_bytes())?;
                    json_number(numbers, out, *v)?;
                }
                out.write_all(b"}")
            }
            Format::Table => {
                for (v, w) in values.iter().zip(&self.widths) {
                    write!(out, "| {:>w$} ", fixed(*v, self.precision))?;
                }
                out.write_all(b"|\n")
            }
        }
    }

    /// Appends one row of cells (one per column), like [`RowFormat::write_numbers`].
    pub fn write_cells(
        &self,
        numbers: &mut ryu::Buffer,
        out: &mut impl Write,
        cells: &[Cell],
    ) -> io::Result<()> {
        debug_assert_eq!(cells.len(), self.names.len());
        match self.format {
            Format::Csv => {
                for (i, c) in cells.iter().enumerate() {
                    if i > 0 {
                        out.write_all(b",")?;
                    }
                    write_cell(self.format, numbers, out, c)?;
                }
                out.write_all(b"\n")
            }
            Format::Json => {
                out.write_all(b",\n{")?;
                for (i, (k, c)) in self.keys.iter().zip(cells).enumerate() {
                    if i > 0 {
                        out.write_all(b",")?;
                    }
                    out.write_all(k.as_bytes())?;
                    write_cell(self.format, numbers, out, c)?;
                }
                out.write_all(b"}")
            }
            Format::Table => {
                for (c, w) in cells.iter().zip(&self.widths) {
                    let text = match c {
                        Cell::Number(v) => fixed(*v, self.precision),
                        Cell::Text(t) => t.clone(),
                        Cell::Empty => String::new(),
                    };
                    write!(out, "| {text:>w$} ")?;
                }
                out.write_all(b"|\n")
            }
        }
    }
}

/// Streams rows to `out`: the header first, rows as they come, the closing bracket of a JSON
/// array at the end.
pub struct RowWriter<W: Write> {
    out: W,
    format: RowFormat,
    rows: u64,
    numbers: ryu::Buffer,
    line: Vec<u8>,
}

impl<W: Write> RowWriter<W> {
    /// Starts the output with the column names.
    pub fn new(mut out: W, format: RowFormat) -> io::Result<RowWriter<W>> {
        format.header(&mut out)?;
        Ok(RowWriter {
            out,
            format,
            rows: 0,
            numbers: ryu::Buffer::new(),
            line: Vec::new(),
        })
    }

    /// How rows are formatted, for formatting them elsewhere.
    pub fn format(&self) -> &RowFormat {
        &self.format
    }

    /// Rows written so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// Writes `rows` rows that [`RowFormat::write_numbers`] or [`RowFormat::write_cells`]
    /// put into `bytes`.
    pub fn rows_formatted(&mut self, bytes: &[u8], rows: u64) -> io::Result<()> {
        let bytes = match (self.format.format, self.rows, bytes.first()) {
            (Format::Json, 0, Some(b',')) => &bytes[1..],
            _ => bytes,
        };
        self.out.write_all(bytes)?;
        self.rows += rows;
        Ok(())
    }

    /// Formats and writes one row of cells.
    pub fn write_cells(&mut self, cells: &[Cell]) -> io::Result<()> {
        let mut line = std::mem::take(&mut self.line);
        line.clear();
        self.format.write_cells(&mut self.numbers, &mut line, cells)?;
        let r = self.rows_formatted(&line, 1);
        self.line = line;
        r
    }

    /// Flushes what was written so far (for a reader waiting on a pipe).
    pub fn flush(&mut self) -> io::Result<()> {
        self.out.flush()
    }

    /// Closes the output (the JSON array) and hands back the writer, flushed.
    pub fn finish(mut self) -> io::Result<W> {
        if self.format.format == Format::Json {
            self.out
                .write_all(if self.rows == 0 { b"]\n" } else { b"\n]\n" })?;
        }
        self.out.flush()?;
        Ok(self.out)
    }
}

/// One record: CSV header and one row, or one flat JSON object.
pub(crate) fn single(format: Format, names: &[String], cells: &[Cell]) -> String {
    let f = RowFormat::new(format, names.to_vec(), 4);
    let mut out = Vec::new();
    let mut numbers = ryu::Buffer::new();
    // Writing into a Vec cannot fail.
    if format == Format::Csv {
        let _ = f.header(&mut out);
    }
    let _ = f.write_cells(&mut numbers, &mut out, cells);
    if format == Format::Json {
        out.drain(..2);
        out.push(b'\n');
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// A list of rows rendered whole: CSV with a header, or a compact JSON array of objects.
pub(crate) fn many(format: Format, names: &[String], rows: &[Vec<Cell>]) -> String {
    let f = RowFormat::new(format, names.to_vec(), 4);
    let mut out = Vec::new();
    let mut numbers = ryu::Buffer::new();
    match format {
        Format::Json => {
            out.push(b'[');
            for (i, r) in rows.iter().enumerate() {
                let start = out.len();
                let _ = f.write_cells(&mut numbers, &mut out, r);
                // Compact: no line break, and no comma before the first object.
                let from = if i == 0 { start } else { start + 1 };
                out.drain(from..start + 2);
            }
            out.extend_from_slice(b"]\n");
        }
        _ => {
            let _ = f.header(&mut out);
            for r in rows {
                let _ = f.write_cells(&mut numbers, &mut out, r);
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Writes each row as its own block.
    fn write_rows(format: RowFormat, rows: &[[f64; 2]]) -> Vec<u8> {
        let mut numbers = ryu::Buffer::new();
        let mut w = RowWriter::new(Vec::new(), format.clone()).unwrap();
        for r in rows {
            let mut line = Vec::new();
            format.write_numbers(&mut numbers, &mut line, r).unwrap();
            w.rows_formatted(&line, 1).unwrap();
        }
        w.finish().unwrap()
    }

    fn render(format: Format) -> String {
        let names = vec!["x".to_string(), "tau1".to_string()];
        String::from_utf8(write_rows(
            RowFormat::new(format, names, 2),
            &[[0.5, -0.0], [1.0, 2.25]],
        ))
        .unwrap()
    }

    #[test]
    fn csv_rows() {
        assert_eq!(render(Format::Csv), "x,tau1\n0.5,0.0\n1.0,2.25\n");
    }

    #[test]
    fn json_rows_parse_as_an_array() {
        let v: serde_json::Value = serde_json::from_str(&render(Format::Json)).unwrap();
        assert_eq!(v[1]["tau1"], 2.25);
        assert_eq!(v.as_array().unwrap().len(), 2);
        let empty = RowWriter::new(Vec::new(), RowFormat::new(Format::Json, vec!["x".into()], 2))
            .unwrap()
            .finish()
            .unwrap();
        assert_eq!(String::from_utf8(empty).unwrap(), "[]\n");
    }

    #[test]
    fn table_rows_align() {
        let t = render(Format::Table);
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines[0], "|          x |       tau1 |");
        assert_eq!(lines[2], "|       0.50 |       0.00 |");
        assert!(lines.iter().all(|l| l.len() == lines[0].len()));
    }

    /// Rows formatted elsewhere in blocks and written in order read the same as row by row.
    #[test]
    fn blocks_of_rows_match_single_rows() {
        for format in [Format::Csv, Format::Json, Format::Table] {
            let f = RowFormat::new(format, vec!["a".into(), "b".into()], 3);
            let mut numbers = ryu::Buffer::new();
            let (mut block1, mut block2) = (Vec::new(), Vec::new());
            f.write_numbers(&mut numbers, &mut block1, &[1.0, 2.0]).unwrap();
            f.write_numbers(&mut numbers, &mut block1, &[3.0, 4.0]).unwrap();
            f.write_numbers(&mut numbers, &mut block2, &[5.0, 6.0]).unwrap();
            let mut w = RowWriter::new(Vec::new(), f.clone()).unwrap();
            w.rows_formatted(&block1, 2).unwrap();
            w.rows_formatted(&block2, 1).unwrap();
            let blocks = w.finish().unwrap();
            assert_eq!(blocks, write_rows(f, &[[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]]));
        }
    }

    #[test]
    fn cells_quote_text_and_keep_the_number_rules() {
        let names = vec!["id".to_string(), "v".to_string(), "error".to_string()];
        let cells = [Cell::Text("a,b".into()), Cell::Number(-0.0), Cell::Empty];
        assert_eq!(single(Format::Csv, &names, &cells), "id,v,error\n\"a,b\",0.0,\n");
        assert_eq!(
            single(Format::Json, &names, &cells),
            "{\"id\":\"a,b\",\"v\":0.0,\"error\":null}\n"
        );
        let inf = [
            Cell::Text("x".into()),
            Cell::Number(f64::INFINITY),
            Cell::Number(f64::NAN),
        ];
        assert_eq!(single(Format::Csv, &names, &inf), "id,v,error\nx,inf,\n");
        assert_eq!(
            single(Format::Json, &names, &inf),
            "{\"id\":\"x\",\"v\":null,\"error\":null}\n"
        );
        let rows = vec![cells.to_vec(), inf.to_vec()];
        let json: serde_json::Value = serde_json::from_str(&many(Format::Json, &names, &rows)).unwrap();
        assert_eq!(json[1]["id"], "x");
        assert_eq!(
            many(
                Format::Json,
                &names[..1],
                &[vec![Cell::Number(1.0)], vec![Cell::Number(2.0)]]
            ),
            "[{\"id\":1.0},{\"id\":2.0}]\n"
        );
    }
}

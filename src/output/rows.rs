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
    /// A count or an index (a joint number), written without a decimal point.
    Integer(i64),
    /// Text, quoted in CSV where it needs it and escaped in JSON.
    Text(String),
    /// A cell passed through from an input file: its text as it was in CSV; in JSON a
    /// number, as written, where the text is one (`2.50`, `-1e3`), else a string.
    Field(String),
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
fn csv_number(numbers: &mut ryu::Buffer, out: &mut Vec<u8>, v: f64) {
    if v.is_finite() {
        // Adding 0.0 turns -0.0 into 0.0, which scripts compare more happily.
        out.extend_from_slice(numbers.format_finite(v + 0.0).as_bytes())
    } else if v.is_infinite() {
        out.extend_from_slice(if v > 0.0 { b"inf" } else { b"-inf" })
    }
}

/// Writes a number in JSON: shortest round trip, `null` when not finite (JSON has no NaN).
#[inline(always)]
fn json_number(numbers: &mut ryu::Buffer, out: &mut Vec<u8>, v: f64) {
    if v.is_finite() {
        out.extend_from_slice(numbers.format_finite(v + 0.0).as_bytes())
    } else {
        out.extend_from_slice(b"null")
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

/// What a row is made of: plain numbers (the allocation-free path of sweeps) or cells.
trait Item {
    fn csv(&self, numbers: &mut ryu::Buffer, out: &mut Vec<u8>);
    fn json(&self, numbers: &mut ryu::Buffer, out: &mut Vec<u8>);
    fn text(&self, precision: usize) -> String;
    /// The value as a whole number, where it is one (for integer columns).
    fn integral(&self) -> Option<i64>;
}

/// `v` as a whole number when it is one that an f64 holds exactly.
fn whole(v: f64) -> Option<i64> {
    (v.is_finite() && v.fract() == 0.0 && v.abs() < 9.0e15).then_some(v as i64)
}

impl Item for f64 {
    #[inline(always)]
    fn csv(&self, numbers: &mut ryu::Buffer, out: &mut Vec<u8>) {
        csv_number(numbers, out, *self)
    }
    #[inline(always)]
    fn json(&self, numbers: &mut ryu::Buffer, out: &mut Vec<u8>) {
        json_number(numbers, out, *self)
    }
    fn text(&self, precision: usize) -> String {
        fixed(*self, precision)
    }
    #[inline(always)]
    fn integral(&self) -> Option<i64> {
        whole(*self)
    }
}

/// True for text that is a number in JSON's grammar: an optional minus, an integer part
/// without leading zeros, an optional fraction and exponent. `+1`, `.5`, `1.`, `0x1`, `NaN`
/// and `inf` are not.
fn is_json_number(t: &str) -> bool {
    let b = t.as_bytes();
    let mut i = usize::from(b.first() == Some(&b'-'));
    let digits = |i: &mut usize| {
        let start = *i;
        while b.get(*i).is_some_and(u8::is_ascii_digit) {
            *i += 1;
        }
        *i - start
    };
    let whole = digits(&mut i);
    if whole == 0 || (whole > 1 && b[i - whole] == b'0') {
        return false;
    }
    if b.get(i) == Some(&b'.') {
        i += 1;
        if digits(&mut i) == 0 {
            return false;
        }
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(b.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        if digits(&mut i) == 0 {
            return false;
        }
    }
    i == b.len()
}

impl Item for Cell {
    fn csv(&self, numbers: &mut ryu::Buffer, out: &mut Vec<u8>) {
        match self {
            Cell::Number(v) => csv_number(numbers, out, *v),
            Cell::Integer(k) => out.extend_from_slice(k.to_string().as_bytes()),
            Cell::Text(t) | Cell::Field(t) => out.extend_from_slice(csv_text(t).as_bytes()),
            Cell::Empty => {}
        }
    }
    fn json(&self, numbers: &mut ryu::Buffer, out: &mut Vec<u8>) {
        match self {
            Cell::Number(v) => json_number(numbers, out, *v),
            Cell::Integer(k) => out.extend_from_slice(k.to_string().as_bytes()),
            Cell::Text(t) => out.extend_from_slice(json_text(t).as_bytes()),
            Cell::Field(t) if is_json_number(t) => out.extend_from_slice(t.as_bytes()),
            Cell::Field(t) => out.extend_from_slice(json_text(t).as_bytes()),
            Cell::Empty => out.extend_from_slice(b"null"),
        }
    }
    fn text(&self, precision: usize) -> String {
        match self {
            Cell::Number(v) => fixed(*v, precision),
            Cell::Integer(k) => k.to_string(),
            Cell::Text(t) | Cell::Field(t) => t.clone(),
            Cell::Empty => String::new(),
        }
    }
    fn integral(&self) -> Option<i64> {
        match self {
            Cell::Number(v) => whole(*v),
            Cell::Integer(k) => Some(*k),
            _ => None,
        }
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
    /// Columns of counts and indices: whole numbers there are written without ".0".
    integer: Vec<bool>,
}

impl RowFormat {
    /// Columns `names` in `format`; `precision` is the number of decimals in tables.
    pub fn new(format: Format, names: Vec<String>, precision: usize) -> RowFormat {
        // Wide enough for the names and for values up to 1e5 with the chosen decimals.
        let widths = names.iter().map(|n| n.len().max(precision + 8)).collect();
        let keys = names.iter().map(|n| format!("{}:", json_text(n))).collect();
        let integer = vec![false; names.len()];
        RowFormat {
            format,
            names,
            keys,
            widths,
            precision,
            integer,
        }
    }

    /// Marks the columns `names` (those present) as integer columns.
    pub fn with_integers(mut self, names: &[&str]) -> RowFormat {
        for (flag, n) in self.integer.iter_mut().zip(&self.names) {
            *flag |= names.contains(&n.as_str());
        }
        self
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
    pub fn write_numbers(&self, numbers: &mut ryu::Buffer, out: &mut Vec<u8>, values: &[f64]) {
        self.write_row(numbers, out, values)
    }

    /// Appends one row of cells (one per column), like [`RowFormat::write_numbers`].
    pub fn write_cells(&self, numbers: &mut ryu::Buffer, out: &mut Vec<u8>, cells: &[Cell]) {
        self.write_row(numbers, out, cells)
    }

    #[inline(always)]
    fn write_row<T: Item>(&self, numbers: &mut ryu::Buffer, out: &mut Vec<u8>, items: &[T]) {
        debug_assert_eq!(items.len(), self.names.len());
        match self.format {
            Format::Csv => {
                for (i, v) in items.iter().enumerate() {
                    if i > 0 {
                        out.push(b',');
                    }
                    match self.integer[i].then(|| v.integral()).flatten() {
                        Some(k) => out.extend_from_slice(k.to_string().as_bytes()),
                        None => v.csv(numbers, out),
                    }
                }
                out.push(b'\n');
            }
            Format::Json => {
                out.extend_from_slice(b",\n{");
                for (i, (k, v)) in self.keys.iter().zip(items).enumerate() {
                    if i > 0 {
                        out.push(b',');
                    }
                    out.extend_from_slice(k.as_bytes());
                    match self.integer[i].then(|| v.integral()).flatten() {
                        Some(k) => out.extend_from_slice(k.to_string().as_bytes()),
                        None => v.json(numbers, out),
                    }
                }
                out.push(b'}');
            }
            Format::Table => {
                for (v, w) in items.iter().zip(&self.widths) {
                    // Writing into a Vec cannot fail.
                    let _ = write!(out, "| {:>w$} ", v.text(self.precision));
                }
                out.extend_from_slice(b"|\n");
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
        self.format.write_cells(&mut self.numbers, &mut line, cells);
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
    if format == Format::Csv {
        // Writing into a Vec cannot fail.
        let _ = f.header(&mut out);
    }
    f.write_cells(&mut numbers, &mut out, cells);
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
                f.write_cells(&mut numbers, &mut out, r);
                // Compact: no line break, and no comma before the first object.
                let from = if i == 0 { start } else { start + 1 };
                out.drain(from..start + 2);
            }
            out.extend_from_slice(b"]\n");
        }
        _ => {
            let _ = f.header(&mut out);
            for r in rows {
                f.write_cells(&mut numbers, &mut out, r);
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Passed-through cells: numbers in JSON exactly where JSON's grammar (RFC 8259) reads
    /// them as numbers, each kept as written; text otherwise; CSV unchanged.
    #[test]
    fn passed_through_cells_are_json_numbers_where_they_are_numbers() {
        for t in ["0", "-0", "2.50", "-1e3", "1E+2", "12.5e-07", "1700000000"] {
            assert!(is_json_number(t), "{t}");
        }
        for t in [
            "",
            "-",
            "+1",
            ".5",
            "1.",
            "01",
            "0x1",
            "NaN",
            "inf",
            "1e",
            "1e+",
            "1,5",
            " 1",
            "2024-01-02",
            "1_000",
        ] {
            assert!(!is_json_number(t), "{t}");
        }
        let names = vec!["t".to_string(), "label".to_string(), "stamp".to_string()];
        let cells = [
            Cell::Field("2.50".into()),
            Cell::Field("up".into()),
            Cell::Field("".into()),
        ];
        assert_eq!(
            single(Format::Json, &names, &cells),
            "{\"t\":2.50,\"label\":\"up\",\"stamp\":\"\"}\n"
        );
        assert_eq!(single(Format::Csv, &names, &cells), "t,label,stamp\n2.50,up,\n");
        for t in ["0", "-1e3", "12.5e-07"] {
            let parsed: serde_json::Value = serde_json::from_str(t).unwrap();
            assert!(parsed.is_number(), "{t}");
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

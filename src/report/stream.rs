//! Streamed rows for sweeps: a header, then one row per point as it is computed, in CSV,
//! JSON (an array of flat objects) or a fixed-width table. Rows may be formatted on worker
//! threads into byte buffers ([`RowFormat`]) and written in order ([`RowWriter`]); writing
//! a row does not allocate.

use super::table::fixed;
use std::io::{self, Write};

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Aligned table for people
    Table,
    /// One header row and full-precision values
    Csv,
    /// One flat JSON object (a sweep: an array of them)
    Json,
}

/// How rows look: shared, read-only, by every thread that formats rows.
#[derive(Debug, Clone)]
pub struct RowFormat {
    format: Format,
    names: Vec<String>,
    widths: Vec<usize>,
    precision: usize,
}

impl RowFormat {
    pub fn new(format: Format, names: Vec<String>, precision: usize) -> RowFormat {
        // Wide enough for the names and for values up to 1e5 with the chosen decimals.
        let widths = names.iter().map(|n| n.len().max(precision + 8)).collect();
        RowFormat {
            format,
            names,
            widths,
            precision,
        }
    }

    fn header(&self, out: &mut impl Write) -> io::Result<()> {
        match self.format {
            Format::Csv => writeln!(out, "{}", self.names.join(",")),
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

    /// Appends one row (`values` all finite, one per column). JSON rows always start with
    /// `,\n`; [`RowWriter`] drops the comma before the first row of the output.
    pub fn write_row(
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
                    // Adding 0.0 prints -0.0 as 0.0.
                    out.write_all(numbers.format(v + 0.0).as_bytes())?;
                }
                out.write_all(b"\n")
            }
            Format::Json => {
                out.write_all(b",\n{")?;
                for (i, (n, v)) in self.names.iter().zip(values).enumerate() {
                    if i > 0 {
                        out.write_all(b",")?;
                    }
                    out.write_all(b"\"")?;
                    out.write_all(n.as_bytes())?;
                    out.write_all(b"\":")?;
                    out.write_all(numbers.format(v + 0.0).as_bytes())?;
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
}

pub struct RowWriter<W: Write> {
    out: W,
    format: RowFormat,
    rows: u64,
}

impl<W: Write> RowWriter<W> {
    /// Starts the output with the column names.
    pub fn new(mut out: W, format: RowFormat) -> io::Result<RowWriter<W>> {
        format.header(&mut out)?;
        Ok(RowWriter { out, format, rows: 0 })
    }

    pub fn format(&self) -> &RowFormat {
        &self.format
    }

    /// Writes `rows` rows that [`RowFormat::write_row`] put into `bytes`.
    pub fn rows_formatted(&mut self, bytes: &[u8], rows: u64) -> io::Result<()> {
        let bytes = match (self.format.format, self.rows, bytes.first()) {
            (Format::Json, 0, Some(b',')) => &bytes[1..],
            _ => bytes,
        };
        self.out.write_all(bytes)?;
        self.rows += rows;
        Ok(())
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Writes each row as its own block.
    fn write_rows(format: RowFormat, rows: &[[f64; 2]]) -> Vec<u8> {
        let mut numbers = ryu::Buffer::new();
        let mut w = RowWriter::new(Vec::new(), format.clone()).unwrap();
        for r in rows {
            let mut line = Vec::new();
            format.write_row(&mut numbers, &mut line, r).unwrap();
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
            f.write_row(&mut numbers, &mut block1, &[1.0, 2.0]).unwrap();
            f.write_row(&mut numbers, &mut block1, &[3.0, 4.0]).unwrap();
            f.write_row(&mut numbers, &mut block2, &[5.0, 6.0]).unwrap();
            let mut w = RowWriter::new(Vec::new(), f.clone()).unwrap();
            w.rows_formatted(&block1, 2).unwrap();
            w.rows_formatted(&block2, 1).unwrap();
            let blocks = w.finish().unwrap();
            assert_eq!(blocks, write_rows(f, &[[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]]));
        }
    }
}

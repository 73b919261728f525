//! Streamed rows for sweeps: a header, then one row per point as it is computed, in CSV,
//! JSON (an array of flat objects) or a fixed-width table. Writing a row does not allocate.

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

pub struct RowWriter<W: Write> {
    out: W,
    format: Format,
    names: Vec<String>,
    widths: Vec<usize>,
    precision: usize,
    rows: u64,
}

impl<W: Write> RowWriter<W> {
    /// Starts the output with the column names.
    pub fn new(mut out: W, format: Format, names: Vec<String>, precision: usize) -> io::Result<RowWriter<W>> {
        // Wide enough for the names and for values up to 1e5 with the chosen decimals.
        let widths: Vec<usize> = names.iter().map(|n| n.len().max(precision + 8)).collect();
        match format {
            Format::Csv => writeln!(out, "{}", names.join(","))?,
            Format::Json => out.write_all(b"[")?,
            Format::Table => {
                for (n, w) in names.iter().zip(&widths) {
                    write!(out, "| {n:>w$} ")?;
                }
                writeln!(out, "|")?;
                for w in &widths {
                    write!(out, "|{}:", "-".repeat(w + 1))?;
                }
                writeln!(out, "|")?;
            }
        }
        Ok(RowWriter {
            out,
            format,
            names,
            widths,
            precision,
            rows: 0,
        })
    }

    /// Writes one row; `values` has one entry per column, all finite.
    pub fn row(&mut self, values: &[f64]) -> io::Result<()> {
        debug_assert_eq!(values.len(), self.names.len());
        match self.format {
            Format::Csv => {
                for (i, v) in values.iter().enumerate() {
                    if i > 0 {
                        self.out.write_all(b",")?;
                    }
                    // Adding 0.0 prints -0.0 as 0.0.
                    write!(self.out, "{:?}", v + 0.0)?;
                }
                self.out.write_all(b"\n")?;
            }
            Format::Json => {
                self.out
                    .write_all(if self.rows == 0 { b"\n{" } else { b",\n{" })?;
                for (i, (n, v)) in self.names.iter().zip(values).enumerate() {
                    if i > 0 {
                        self.out.write_all(b",")?;
                    }
                    write!(self.out, "\"{n}\":{:?}", v + 0.0)?;
                }
                self.out.write_all(b"}")?;
            }
            Format::Table => {
                for (v, w) in values.iter().zip(&self.widths) {
                    write!(self.out, "| {:>w$} ", fixed(*v, self.precision))?;
                }
                self.out.write_all(b"|\n")?;
            }
        }
        self.rows += 1;
        Ok(())
    }

    /// Closes the output (the JSON array) and hands back the writer, flushed.
    pub fn finish(mut self) -> io::Result<W> {
        if self.format == Format::Json {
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

    fn render(format: Format) -> String {
        let names = vec!["x".to_string(), "tau1".to_string()];
        let mut w = RowWriter::new(Vec::new(), format, names, 2).unwrap();
        w.row(&[0.5, -0.0]).unwrap();
        w.row(&[1.0, 2.25]).unwrap();
        String::from_utf8(w.finish().unwrap()).unwrap()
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
        let empty = RowWriter::new(Vec::new(), Format::Json, vec!["x".into()], 2)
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
}

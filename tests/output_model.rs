//! The output model through its public API: rendering rules (-0.0, NaN, precision), rows
//! streamed in blocks, table numbers, and atomic output files.
#![allow(clippy::unwrap_used)]

use statics::report::atomic::AtomicFile;
use statics::report::table::{compact, fixed};
use statics::report::{number, Format, Machine, Record, Report, RowFormat, RowWriter};
use std::io::Write;

fn report(r: Record) -> Report {
    Report {
        machine: Machine::Record(r),
        table: "t\n".into(),
        warnings: Vec::new(),
    }
}

#[test]
fn csv_and_json_carry_the_same_fields() {
    let mut r = Record::new();
    r.push("tau1", -6.0);
    r.push("tau2", 0.1 + 0.2);
    let rep = report(r.clone());
    assert_eq!(
        rep.render(Format::Csv).unwrap(),
        "tau1,tau2\n-6.0,0.30000000000000004\n"
    );
    assert_eq!(
        rep.render(Format::Json).unwrap(),
        "{\"tau1\":-6.0,\"tau2\":0.30000000000000004}\n"
    );
    assert_eq!(r.first_non_finite(), None);
    r.push("bad", f64::NAN);
    assert_eq!(r.first_non_finite(), Some("bad"));
    assert!(report(r).render(Format::Table).is_err());
}

#[test]
fn numbers_round_trip() {
    for v in [1e-17, -3.652, 1e300, 0.0, 123456.789] {
        assert_eq!(number(v).parse::<f64>().unwrap(), v);
    }
}

#[test]
fn fixed_drops_negative_zero() {
    assert_eq!(fixed(-0.00001, 4), "0.0000");
    assert_eq!(fixed(-6.0, 4), "-6.0000");
    assert_eq!(fixed(3.65236, 3), "3.652");
    assert_eq!(fixed(f64::INFINITY, 4), "infinite");
}

#[test]
fn compact_switches_to_exponent() {
    assert_eq!(compact(2.5e16), "2.500e16");
    assert_eq!(compact(12.345678), "12.3457");
}

#[test]
fn commit_replaces_and_drop_leaves_alone() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.csv");
    std::fs::write(&path, "old\n").unwrap();
    {
        let f = AtomicFile::create(&path).unwrap();
        let mut w = f.writer().unwrap();
        w.write_all(b"half").unwrap();
        w.flush().unwrap();
        // Dropped without commit: a failed run.
    }
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "old\n");
    let f = AtomicFile::create(&path).unwrap();
    let mut w = f.writer().unwrap();
    w.write_all(b"new\n").unwrap();
    w.flush().unwrap();
    drop(w);
    f.commit().unwrap();
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "new\n");
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "no temporary file left"
    );
}

#[test]
fn directories_and_missing_folders_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let e = AtomicFile::create(dir.path()).err().unwrap().to_string();
    assert!(e.contains("it is a directory"), "{e}");
    let e = AtomicFile::create(&dir.path().join("nope/out.csv"))
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("does not exist"), "{e}");
}

/// Writes each row as its own block.
fn write_rows(format: RowFormat, rows: &[[f64; 2]]) -> Vec<u8> {
    let mut numbers = ryu::Buffer::new();
    let mut w = RowWriter::new(Vec::new(), format.clone()).unwrap();
    for r in rows {
        let mut line = Vec::new();
        format.write_numbers(&mut numbers, &mut line, r);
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
        f.write_numbers(&mut numbers, &mut block1, &[1.0, 2.0]);
        f.write_numbers(&mut numbers, &mut block1, &[3.0, 4.0]);
        f.write_numbers(&mut numbers, &mut block2, &[5.0, 6.0]);
        let mut w = RowWriter::new(Vec::new(), f.clone()).unwrap();
        w.rows_formatted(&block1, 2).unwrap();
        w.rows_formatted(&block2, 1).unwrap();
        let blocks = w.finish().unwrap();
        assert_eq!(blocks, write_rows(f, &[[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]]));
    }
}

/// The `stroke-dasharray` of every polyline drawn in `colour` (`""` for solid).
fn dashes_of(svg: &str, colour: &str) -> Vec<String> {
    svg.lines()
        .filter(|l| l.starts_with("<polyline") && l.contains(&format!("stroke=\"{colour}\"")))
        .map(|l| {
            l.split("stroke-dasharray=\"")
                .nth(1)
                .and_then(|rest| rest.split('"').next())
                .unwrap_or("")
                .to_string()
        })
        .collect()
}

/// Two curves that coincide (tau1 and tau3 of figure 6.3 both lie on zero) are drawn with
/// different dash patterns, so that both show; the drawing is finer than the display's
/// pixels (viewBox four times the width), so that lines are not stepped.
#[test]
fn coincident_curves_get_different_dash_patterns() {
    use statics::report::plot::Plot;
    let names = vec!["tau1".to_string(), "tau2".to_string(), "tau3".to_string()];
    let mut plot = Plot::new("t".into(), "x (m)".into(), "tau (N m)".into(), names, 50);
    for i in 0..50u64 {
        let x = i as f64 / 49.0;
        plot.add(i, i == 49, x, &[0.0, 5.0 * (1.0 - x * x), 0.0]);
    }
    let svg = plot.render().unwrap();
    assert!(svg.starts_with("<svg width=\"1280\" height=\"800\" viewBox=\"0 0 5120 3200\""));
    // The first and third colours of the palette: the two coincident series.
    let (first, third) = (dashes_of(&svg, "#1F77B4"), dashes_of(&svg, "#2CA02C"));
    assert!(!first.is_empty() && !third.is_empty(), "both series are drawn");
    assert!(
        first.iter().all(|d| d.is_empty()),
        "the first series is solid: {first:?}"
    );
    assert!(
        third.iter().all(|d| !d.is_empty()),
        "the third is dashed: {third:?}"
    );
    let patterns: Vec<String> = (0..8).map(statics::report::plot::dash_pattern).collect();
    for (i, a) in patterns.iter().enumerate() {
        for b in &patterns[i + 1..] {
            assert_ne!(a, b, "two series share a dash pattern");
        }
    }
}

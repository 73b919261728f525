//! Tables for people: fixed decimals, right-aligned numbers, no "-0.0000".

use comfy_table::{presets, CellAlignment, Table};

/// A table with the given column headers; columns from `numeric_from` on are right-aligned.
pub fn new(headers: &[&str], numeric_from: usize) -> Table {
    let mut t = Table::new();
    t.load_preset(presets::ASCII_MARKDOWN);
    t.set_header(headers.iter().copied());
    for i in numeric_from..headers.len() {
        if let Some(col) = t.column_mut(i) {
            col.set_cell_alignment(CellAlignment::Right);
        }
    }
    t
}

/// `v` with `precision` decimals; a value that rounds to zero prints without a minus sign.
pub fn fixed(v: f64, precision: usize) -> String {
    if !v.is_finite() {
        return if v.is_nan() {
            "undefined".into()
        } else {
            "infinite".into()
        };
    }
    let s = format!("{v:.precision$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// A compact form for numbers of any magnitude (condition numbers, manipulability).
pub fn compact(v: f64) -> String {
    if !v.is_finite() {
        return fixed(v, 0);
    }
    if v != 0.0 && (v.abs() >= 1e6 || v.abs() < 1e-3) {
        format!("{v:.3e}")
    } else {
        format!("{v:.4}")
    }
}

//! Output primitives: formats, the number rules, rows streamed as tables, CSV or JSON,
//! SVG plots (and their PNG renderings) and files that appear whole. Below every engine, so that sweeps and batch runs
//! stream through them; the answers' renderers ([`crate::report`]) build on them too.

pub mod atomic;
pub mod plot;
pub mod png;
pub mod rows;
pub mod table;

pub use rows::{Cell, RowFormat, RowWriter};

/// How a result is written out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Format {
    /// Aligned tables and sentences for people.
    #[default]
    Table,
    /// One header row and full-precision values.
    Csv,
    /// JSON with the same field names as the CSV header.
    Json,
}

impl Format {
    /// The format a file name's extension names (`.csv`, `.json`, any case), if any.
    ///
    /// ```
    /// use statics::output::Format;
    /// assert_eq!(Format::from_extension("out.CSV".as_ref()), Some(Format::Csv));
    /// assert_eq!(Format::from_extension("out.txt".as_ref()), None);
    /// ```
    pub fn from_extension(path: &std::path::Path) -> Option<Format> {
        match path.extension().and_then(|e| e.to_str()) {
            Some(e) if e.eq_ignore_ascii_case("csv") => Some(Format::Csv),
            Some(e) if e.eq_ignore_ascii_case("json") => Some(Format::Json),
            _ => None,
        }
    }
}

/// Shortest representation that reads back as the same f64, with an exponent only for very
/// large or small magnitudes (`-6.0`, `0.1`, `1e-17`), and `0.0` for `-0.0`.
///
/// ```
/// assert_eq!(statics::output::number(0.1 + 0.2), "0.30000000000000004");
/// assert_eq!(statics::output::number(-0.0), "0.0");
/// ```
pub fn number(v: f64) -> String {
    ryu::Buffer::new().format(v + 0.0).to_string()
}

/// A JSON number; non-finite values become `null` (JSON has no infinity).
pub fn json_number(v: f64) -> serde_json::Value {
    serde_json::Number::from_f64(v + 0.0).map_or(serde_json::Value::Null, serde_json::Value::Number)
}

/// A value for messages: at most 12 decimals, no trailing zeros (1.2, not
/// 1.2000000000000002).
pub fn tidy(v: f64) -> String {
    let s = format!("{v:.12}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

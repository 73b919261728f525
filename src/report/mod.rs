//! Output rendering. A command produces a [`Record`] of named fields (the contract that csv
//! and json carry, field for field) and, for people, a table; this module renders them.

pub mod atomic;
pub mod plot;
pub mod stream;
pub mod table;

pub use stream::Format;

use std::fmt::Write as _;

/// One flat result: named numbers in output order.
#[derive(Debug, Default, Clone)]
pub struct Record {
    fields: Vec<(String, f64)>,
}

impl Record {
    pub fn new() -> Record {
        Record::default()
    }

    pub fn push(&mut self, name: impl Into<String>, value: f64) {
        // Adding 0.0 turns -0.0 into 0.0, which scripts compare more happily.
        self.fields.push((name.into(), value + 0.0));
    }

    /// The first field whose value is NaN or infinite, if any: such a record is never printed.
    pub fn first_non_finite(&self) -> Option<&str> {
        self.fields
            .iter()
            .find(|(_, v)| !v.is_finite())
            .map(|(n, _)| n.as_str())
    }

    /// Header row and one value row, values in shortest round-trip form.
    pub fn to_csv(&self) -> String {
        let mut out = String::new();
        let names: Vec<&str> = self.fields.iter().map(|(n, _)| n.as_str()).collect();
        out.push_str(&names.join(","));
        out.push('\n');
        for (i, (_, v)) in self.fields.iter().enumerate() {
            if i > 0 {
                out.push(',');
            }
            let _ = write!(out, "{}", number(*v));
        }
        out.push('\n');
        out
    }

    /// One flat JSON object, fields in order.
    pub fn to_json(&self) -> String {
        let mut map = serde_json::Map::new();
        for (name, v) in &self.fields {
            map.insert(name.clone(), json_number(*v));
        }
        let mut s = serde_json::Value::Object(map).to_string();
        s.push('\n');
        s
    }
}

/// Shortest representation that reads back as the same f64, with an exponent only for very
/// large or small magnitudes (`-6.0`, `0.1`, `1e-17`): ryu's, as in sweeps and serde_json.
pub fn number(v: f64) -> String {
    ryu::Buffer::new().format(v).to_string()
}

/// A JSON number; non-finite values (which no command prints) become null.
pub fn json_number(v: f64) -> serde_json::Value {
    serde_json::Number::from_f64(v).map_or(serde_json::Value::Null, serde_json::Value::Number)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_and_json_carry_the_same_fields() {
        let mut r = Record::new();
        r.push("tau1", -6.0);
        r.push("tau2", 0.1 + 0.2);
        assert_eq!(r.to_csv(), "tau1,tau2\n-6.0,0.30000000000000004\n");
        assert_eq!(r.to_json(), "{\"tau1\":-6.0,\"tau2\":0.30000000000000004}\n");
        assert_eq!(r.first_non_finite(), None);
        r.push("bad", f64::NAN);
        assert_eq!(r.first_non_finite(), Some("bad"));
    }

    #[test]
    fn numbers_round_trip() {
        for v in [1e-17, -3.652, 1e300, 0.0, 123456.789] {
            assert_eq!(number(v).parse::<f64>().unwrap(), v);
        }
    }
}

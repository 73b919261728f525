//! The checks of a spec entry (`expect:`): a result field found by its name (`a.b` reaches
//! into an object) and compared with what the entry expects.

use serde::Deserialize;
use serde_json::Value;

/// An expected value of a result field: a number or a list of numbers, each compared
/// within the entry's tolerance, or true/false, which must be equal.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Expected {
    /// A number.
    Number(f64),
    /// A verdict such as `wedges`.
    Flag(bool),
    /// A vector such as `centre_of_compliance`, element by element.
    List(Vec<f64>),
}

impl Expected {
    /// The shape of a JSON value, if it is one an entry can expect.
    pub fn of(v: &Value) -> Option<Expected> {
        match v {
            Value::Number(n) => n.as_f64().map(Expected::Number),
            Value::Bool(b) => Some(Expected::Flag(*b)),
            Value::Array(items) => items
                .iter()
                .map(Value::as_f64)
                .collect::<Option<Vec<f64>>>()
                .map(Expected::List),
            _ => None,
        }
    }

    /// What this is, for messages: "a number", "a list of 3 numbers", "true or false".
    pub fn kind(&self) -> String {
        match self {
            Expected::Number(_) => "a number".into(),
            Expected::Flag(_) => "true or false".into(),
            Expected::List(v) => format!("a list of {} numbers", v.len()),
        }
    }

    /// `got - self`, element by element; `None` for flags, or when the shapes differ.
    pub fn differences(&self, got: &Expected) -> Option<Vec<f64>> {
        match (self, got) {
            (Expected::Number(e), Expected::Number(g)) => Some(vec![g - e]),
            (Expected::List(e), Expected::List(g)) if e.len() == g.len() => {
                Some(e.iter().zip(g).map(|(e, g)| g - e).collect())
            }
            _ => None,
        }
    }

    /// Whether `got` is this within `tol` (every element), or the same flag.
    pub fn passes(&self, got: &Expected, tol: f64) -> bool {
        match (self, got) {
            (Expected::Flag(e), Expected::Flag(g)) => e == g,
            _ => self
                .differences(got)
                .is_some_and(|d| d.iter().all(|d| d.abs() <= tol)),
        }
    }

    /// As JSON.
    pub fn json(&self) -> Value {
        match self {
            Expected::Number(v) => crate::output::json_number(*v),
            Expected::Flag(b) => Value::Bool(*b),
            Expected::List(v) => Value::Array(v.iter().map(|x| crate::output::json_number(*x)).collect()),
        }
    }

    /// As text: the number, `[a, b, c]`, `true`.
    pub fn text(&self) -> String {
        match self {
            Expected::Number(v) => crate::output::number(*v),
            Expected::Flag(b) => b.to_string(),
            Expected::List(v) => {
                let items: Vec<String> = v.iter().map(|x| crate::output::number(*x)).collect();
                format!("[{}]", items.join(", "))
            }
        }
    }
}

/// The field of `result` that `name` names: a key, or `a.b` for key `b` of object `a`.
pub fn field<'v>(result: &'v Value, name: &str) -> Option<&'v Value> {
    name.split('.').try_fold(result, |v, key| v.get(key))
}

/// What an entry's expectation of `name` finds in `result` (of `command`): the value shaped
/// as expected, or a message saying what is there instead.
pub fn found(result: &Value, name: &str, want: &Expected, command: &str) -> Result<Expected, String> {
    let Some(v) = field(result, name) else {
        let keys = |v: &Value| -> Vec<String> {
            v.as_object()
                .map(|o| o.keys().cloned().collect())
                .unwrap_or_default()
        };
        let (parent, fields) = match name.rsplit_once('.') {
            Some((p, _)) => (Some(p), field(result, p).map(keys).unwrap_or_default()),
            None => (None, keys(result)),
        };
        let within = parent.map_or(String::new(), |p| format!(" in `{p}`"));
        return Err(format!(
            "`expect` names `{name}`, which {command} does not produce here (it gives{within}: {})",
            fields.join(", ")
        ));
    };
    match Expected::of(v) {
        Some(got) if std::mem::discriminant(&got) == std::mem::discriminant(want) => match (&got, want) {
            (Expected::List(g), Expected::List(w)) if g.len() != w.len() => Err(format!(
                "`expect` gives `{name}` {}, but the result's `{name}` is {}",
                want.kind(),
                got.kind()
            )),
            _ => Ok(got),
        },
        Some(got) => Err(format!(
            "`expect` gives `{name}` {}, but the result's `{name}` is {}",
            want.kind(),
            got.kind()
        )),
        None if v.is_null() => Err(format!(
            "`expect` gives `{name}` {}, but the result's `{name}` is null (not reached or not defined here)",
            want.kind()
        )),
        None => Err(format!(
            "`expect` names `{name}`, which is not a number, a list of numbers or true/false (name one of its fields: `{name}.field`)"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn fields_are_found_by_path_and_shape() {
        let r = json!({"a": 1.5, "c": [1.0, 2.0, 3.0], "o": {"d": 0.25, "w": true}, "n": null});
        assert_eq!(
            found(&r, "a", &Expected::Number(0.0), "x"),
            Ok(Expected::Number(1.5))
        );
        assert_eq!(
            found(&r, "o.d", &Expected::Number(0.0), "x"),
            Ok(Expected::Number(0.25))
        );
        assert_eq!(
            found(&r, "o.w", &Expected::Flag(false), "x"),
            Ok(Expected::Flag(true))
        );
        let list = Expected::List(vec![1.0, 2.0, 3.0 + 1e-9]);
        let got = found(&r, "c", &list, "x").unwrap();
        assert!(list.passes(&got, 1e-6) && !list.passes(&got, 1e-12));
        let short = Expected::List(vec![1.0, 2.0]);
        assert!(found(&r, "c", &short, "x")
            .unwrap_err()
            .contains("a list of 3 numbers"));
        assert!(found(&r, "a", &list, "x").unwrap_err().contains("is a number"));
        assert!(found(&r, "o.x", &Expected::Number(0.0), "x")
            .unwrap_err()
            .contains("in `o`: d, w"));
        assert!(found(&r, "n", &Expected::Number(0.0), "x")
            .unwrap_err()
            .contains("null"));
        assert!(found(&r, "o", &Expected::Number(0.0), "x")
            .unwrap_err()
            .contains("`o.field`"));
        assert!(!Expected::Flag(true).passes(&Expected::Flag(false), 1.0));
    }
}

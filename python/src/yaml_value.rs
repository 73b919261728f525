//! Plain Python values as YAML: how a description built in code (`Robot.from_dh`) reaches
//! the one YAML loader.

use super::error;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

/// Any plain Python value (dicts with string keys, sequences, numbers, strings, booleans,
/// None; numpy arrays and scalars) as YAML, for a description built in code.
pub fn to_yaml(value: &Bound<'_, PyAny>, at: &str) -> PyResult<serde_yaml::Value> {
    use serde_yaml::Value;
    if value.is_none() {
        return Ok(Value::Null);
    }
    if let Ok(b) = value.cast::<pyo3::types::PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if let Ok(s) = value.extract::<String>() {
        return Ok(Value::String(s));
    }
    if let Ok(map) = value.cast::<PyDict>() {
        let mut out = serde_yaml::Mapping::new();
        for (k, v) in map.iter() {
            let k: String = k
                .extract()
                .map_err(|_| error(format!("{at}: a mapping's keys are strings, not {k}")))?;
            let item = to_yaml(&v, &format!("{at}.{k}"))?;
            out.insert(Value::String(k), item);
        }
        return Ok(Value::Mapping(out));
    }
    if value.cast::<pyo3::types::PyInt>().is_ok() {
        if let Ok(i) = value.extract::<i64>() {
            return Ok(Value::Number(i.into()));
        }
    }
    if value.hasattr("tolist")? && value.hasattr("shape")? {
        return to_yaml(&value.call_method0("tolist")?, at);
    }
    if let Ok(list) = value.cast::<PyList>() {
        return list
            .iter()
            .enumerate()
            .map(|(i, v)| to_yaml(&v, &format!("{at}[{i}]")))
            .collect::<PyResult<Vec<_>>>()
            .map(Value::Sequence);
    }
    if let Ok(t) = value.cast::<PyTuple>() {
        return t
            .iter()
            .enumerate()
            .map(|(i, v)| to_yaml(&v, &format!("{at}[{i}]")))
            .collect::<PyResult<Vec<_>>>()
            .map(Value::Sequence);
    }
    if let Ok(x) = value.extract::<f64>() {
        return Ok(Value::Number(x.into()));
    }
    Err(error(format!(
        "{at}: a {} is not a value a robot description holds (numbers, strings, lists, mappings)",
        value.get_type().name()?
    )))
}

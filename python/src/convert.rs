//! Between Python and the library: errors and warnings, numbers read from any array-like,
//! answers laid out as arrays, and the plain arguments (frame, payload, tool load).

use super::batch::OnError;
use super::{yaml_value, StaticsError, StaticsWarning};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use statics::{Frame, Gravity, Load};

pub(crate) fn error(message: impl std::fmt::Display) -> PyErr {
    StaticsError::new_err(message.to_string())
}

/// The library's message for `e`, naming this module's way to ask for the pseudo-inverse.
pub(crate) fn message(e: &statics::Error) -> String {
    match e {
        statics::Error::NotInvertible {
            joints,
            task,
            components,
            condition,
        } => statics::error::not_invertible_message(*joints, task, *components, *condition, "pass pinv=True"),
        other => other.to_string(),
    }
}

pub(crate) fn warn(py: Python<'_>, message: &str) -> PyResult<()> {
    let text = std::ffi::CString::new(message.replace('\0', " ")).map_err(error)?;
    PyErr::warn(py, &py.get_type::<StaticsWarning>(), &text, user_stacklevel(py))
}

/// The stack level of the first frame outside this package (its Python modules call the
/// extension too), so that a warning carries the user's own file and line and
/// `warnings.filterwarnings(module=...)` can target it. Level 1 is the extension's caller.
pub(crate) fn user_stacklevel(py: Python<'_>) -> i32 {
    let walk = || -> PyResult<i32> {
        let package = py
            .import("robot_statics")?
            .getattr("__path__")?
            .get_item(0)?
            .str()?
            .to_string()
            + std::path::MAIN_SEPARATOR_STR;
        let mut frame = py.import("sys")?.call_method1("_getframe", (0,))?;
        let mut level = 1;
        while !frame.is_none() && level < 50 {
            let file = frame
                .getattr("f_code")?
                .getattr("co_filename")?
                .str()?
                .to_string();
            if !file.starts_with(&package) {
                break;
            }
            level += 1;
            frame = frame.getattr("f_back")?;
        }
        Ok(level)
    };
    walk().unwrap_or(1)
}

/// An array-like of numbers as a contiguous float64 array: its values and shape.
pub(crate) fn numbers(
    py: Python<'_>,
    value: &Bound<'_, PyAny>,
    what: &str,
) -> PyResult<(Vec<f64>, Vec<usize>)> {
    let input = Numbers::read(py, value, what)?;
    Ok((input.values().to_vec(), input.shape()))
}

/// Numbers from Python: a contiguous float64 array read in place (a batch then costs no
/// copy), or anything else converted by numpy.
pub(crate) enum Numbers<'py> {
    InPlace(PyReadonlyArrayDyn<'py, f64>),
    Converted(Vec<f64>, Vec<usize>),
}

impl<'py> Numbers<'py> {
    pub(crate) fn read(py: Python<'py>, value: &Bound<'py, PyAny>, what: &str) -> PyResult<Numbers<'py>> {
        // A contiguous float64 array needs no trip through numpy's conversion: a single call
        // spends most of its time there otherwise. It is read while the GIL is released, as
        // numpy's own functions read theirs: another thread writing to it meanwhile races.
        // Only C order is row-major: a Fortran-ordered array is contiguous too, but its
        // memory holds the columns one after another (pandas' `to_numpy()`, `Q.T`).
        // Nor is every array aligned: one unpickled from a buffer (a Dask worker's input) may
        // start at any byte, and a slice of f64 must start on a multiple of 8.
        if let Ok(array) = value.extract::<PyReadonlyArrayDyn<f64>>() {
            let aligned = (array.data() as usize).is_multiple_of(std::mem::align_of::<f64>());
            if array.is_c_contiguous() && aligned {
                return Ok(Numbers::InPlace(array));
            }
        }
        let np = py.import("numpy")?;
        let array = np
            .call_method1("require", (value, "float64", "CA"))
            .map_err(|e| error(format!("{what}: not an array of numbers ({e})")))?;
        let array: PyReadonlyArrayDyn<f64> = array.extract().map_err(|e| error(format!("{what}: {e}")))?;
        let values = array.as_slice().map_err(error)?.to_vec();
        Ok(Numbers::Converted(values, array.shape().to_vec()))
    }

    /// One configuration (a 1-D q) repeated for each of `rows` rows of a second input, as
    /// numpy broadcasts a (dof,) array against an (N, m) one; anything else as it is.
    pub(crate) fn spread(self, rows: usize) -> Numbers<'py> {
        let shape = self.shape();
        if shape.len() != 1 || rows <= 1 {
            return self;
        }
        let values = self.values().repeat(rows);
        Numbers::Converted(values, vec![rows, shape[0]])
    }

    pub(crate) fn values(&self) -> &[f64] {
        match self {
            // Contiguous: checked when read.
            Numbers::InPlace(array) => array.as_slice().unwrap_or_default(),
            Numbers::Converted(values, _) => values,
        }
    }

    pub(crate) fn shape(&self) -> Vec<usize> {
        match self {
            Numbers::InPlace(array) => array.shape().to_vec(),
            Numbers::Converted(_, shape) => shape.clone(),
        }
    }
}

/// `values` (row-major) as a float64 array of `shape`.
pub(crate) fn array<'py>(py: Python<'py>, values: Vec<f64>, shape: &[usize]) -> PyResult<Bound<'py, PyAny>> {
    if shape.len() == 1 {
        return Ok(PyArray1::from_vec(py, values).into_any());
    }
    Ok(PyArray1::from_vec(py, values).reshape(shape.to_vec())?.into_any())
}

/// Poses of a batch without a solution: an error naming the first, or a warning counting
/// them (`they` says what became of their rows).
pub(crate) fn unsolved(
    py: Python<'_>,
    failed: &[(usize, String)],
    rows: usize,
    on_error: OnError,
    they: &str,
) -> PyResult<()> {
    let Some((k, first)) = failed.first() else {
        return Ok(());
    };
    if on_error == OnError::Raise {
        return Err(error(format!("row {k}: {first}")));
    }
    let shown: Vec<String> = failed.iter().take(5).map(|(k, _)| k.to_string()).collect();
    let more = if failed.len() > 5 { ", ..." } else { "" };
    warn(
        py,
        &format!(
            "{} of {rows} poses {they} (rows {}{more}); the first: {first}",
            failed.len(),
            shown.join(", ")
        ),
    )
}

/// A pose's solutions, row after row: (k, dof).
pub(crate) fn solutions_array<'py>(
    py: Python<'py>,
    answer: &statics::query::IkAnswer,
    n: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<f64> = answer
        .solutions
        .iter()
        .flat_map(|s| s.q.iter().copied())
        .collect();
    array(py, flat, &[answer.solutions.len(), n])
}

pub(crate) fn frame_of(frame: &str) -> PyResult<Frame> {
    match frame {
        "world" => Ok(Frame::World),
        "tool" => Ok(Frame::Tool),
        other => Err(error(format!("frame: '{other}' is neither 'world' nor 'tool'"))),
    }
}

/// Python's repr of a value, for reprs that read as Python (None, True, 'text').
pub(crate) fn repr<'py, T>(py: Python<'py>, value: T) -> String
where
    T: IntoPyObject<'py>,
{
    use pyo3::BoundObject;
    match value.into_pyobject(py) {
        Ok(v) => v
            .into_any()
            .into_bound()
            .repr()
            .map_or_else(|_| "?".into(), |r| r.to_string()),
        Err(_) => "?".into(),
    }
}

/// The payload of `load`: a tool load file's path (str or os.PathLike) or its `bodies` as
/// a list of dicts (name, mass, com, optional at), combined into one mass and centre, read
/// by the command line's own reader.
pub(crate) fn tool_load(load: &Bound<'_, PyAny>) -> PyResult<(f64, [f64; 3])> {
    let py = load.py();
    let bodies =
        if load.is_instance_of::<pyo3::types::PyList>() || load.is_instance_of::<pyo3::types::PyTuple>() {
            let doc = serde_yaml::Mapping::from_iter([("bodies".into(), yaml_value::to_yaml(load, "load")?)]);
            let text = serde_yaml::to_string(&doc).map_err(|e| error(format!("load: {e}")))?;
            statics::load::tool_load::parse(&text, "load").map_err(error)?
        } else {
            let path: String = py
                .import("os")?
                .call_method1("fspath", (load,))
                .and_then(|p| p.extract())
                .map_err(|_| {
                    error("load: give a load file's path or a list of bodies (dicts of name, mass, com, at)")
                })?;
            statics::load::tool_load::read(std::path::Path::new(&path)).map_err(error)?
        };
    Ok(statics::algo::tool_load::combined(&bodies))
}

pub(crate) fn load_of(
    gravity: bool,
    payload: f64,
    payload_com: Option<[f64; 3]>,
    load: Option<&Bound<'_, PyAny>>,
) -> PyResult<Load> {
    if let Some(load) = load {
        if payload != 0.0 || payload_com.is_some() {
            return Err(error(
                "load: a tool load replaces payload and payload_com; give one or the other",
            ));
        }
        let (payload, com) = tool_load(load)?;
        return load_of(gravity, payload, (payload > 0.0).then_some(com), None);
    }
    if !payload.is_finite() || payload < 0.0 {
        return Err(error(format!(
            "payload: {payload} kg is not a mass (finite and >= 0)"
        )));
    }
    let com = payload_com.unwrap_or_default();
    if !com.iter().all(|v| v.is_finite()) {
        return Err(error(format!(
            "payload_com: {com:?} must be finite (m, tool axes)"
        )));
    }
    if payload_com.is_some() && payload == 0.0 {
        return Err(error(
            "payload_com: a centre of mass without a payload moves nothing; give payload too",
        ));
    }
    Ok(Load {
        gravity: if gravity { Gravity::On } else { Gravity::Off },
        payload,
        payload_com: com,
    })
}

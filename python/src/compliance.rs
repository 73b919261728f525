//! The tool's compliance (joint springs and a compliant device in series) as Python objects.

use super::{array, error, repr};
use pyo3::prelude::*;
use rayon::prelude::*;
use statics::algo::stiffness::{compliance_at, Compliance as Answer};
use statics::{Frame, Robot, Workspace};

/// The tool's compliance at one configuration, about the reference point, in one frame's axes.
#[pyclass(frozen, name = "Compliance", module = "robot_statics", get_all)]
pub struct PyCompliance {
    /// C (m, m) on the task components: the small motion of the reference point per unit
    /// wrench there (m/N, rad/(N m), m/(N m)).
    matrix: Py<PyAny>,
    /// K = C^-1, None where the tool is rigid along some direction.
    stiffness: Option<Py<PyAny>>,
    /// The centre of compliance: its offset from the reference point in the frame's axes
    /// (x, y, z; x, y for a planar arm), None where there is none.
    centre_of_compliance: Option<Py<PyAny>>,
    /// Why there is no centre (None where there is one).
    no_centre: Option<String>,
    /// Spatial arms: the coupling block at the centre, (3, 3), m/(N m).
    coupling_at_centre: Option<Py<PyAny>>,
    /// True when a compliant wrist device counts.
    device: bool,
}

#[pymethods]
impl PyCompliance {
    /// Rebuilds an answer from its fields (what pickling calls).
    #[new]
    fn new(
        matrix: Py<PyAny>,
        stiffness: Option<Py<PyAny>>,
        centre_of_compliance: Option<Py<PyAny>>,
        no_centre: Option<String>,
        coupling_at_centre: Option<Py<PyAny>>,
        device: bool,
    ) -> PyCompliance {
        PyCompliance {
            matrix,
            stiffness,
            centre_of_compliance,
            no_centre,
            coupling_at_centre,
            device,
        }
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let py = slf.py();
        let c = slf.get();
        let copy = |v: &Option<Py<PyAny>>| v.as_ref().map(|v| v.clone_ref(py));
        let args = (
            c.matrix.clone_ref(py),
            copy(&c.stiffness),
            copy(&c.centre_of_compliance),
            c.no_centre.clone(),
            copy(&c.coupling_at_centre),
            c.device,
        );
        Ok((slf.get_type().into_any(), args.into_pyobject(py)?.into_any()))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Compliance(device={}, no_centre={})",
            repr(py, self.device),
            repr(py, &self.no_centre)
        )
    }
}

/// Each configuration's compliance (rows of `values`), in parallel.
pub fn compute(robot: &Robot, values: &[f64], frame: Frame, at: [f64; 3]) -> Vec<statics::Result<Answer>> {
    let n = robot.dof().max(1);
    values
        .par_chunks(n)
        .map_init(
            || Workspace::new(robot),
            |ws, q| compliance_at(robot, ws, q, frame, at),
        )
        .collect()
}

fn matrix(py: Python<'_>, m: &nalgebra::DMatrix<f64>) -> PyResult<Py<PyAny>> {
    let rows: Vec<f64> = (0..m.nrows())
        .flat_map(|r| m.row(r).iter().copied().collect::<Vec<_>>())
        .collect();
    Ok(array(py, rows, &[m.nrows(), m.ncols()])?.unbind())
}

fn one(py: Python<'_>, c: Answer) -> PyResult<PyCompliance> {
    let (centre, no_centre) = match c.centre {
        Ok(r) => (Some(array(py, r.clone(), &[r.len()])?.unbind()), None),
        Err(why) => (None, Some(why)),
    };
    let coupling = match &c.coupling_at_centre {
        Some(b) => Some(matrix(py, &nalgebra::DMatrix::from_fn(3, 3, |r, k| b[(r, k)]))?),
        None => None,
    };
    Ok(PyCompliance {
        matrix: matrix(py, &c.compliance)?,
        stiffness: c.stiffness.as_ref().map(|k| matrix(py, k)).transpose()?,
        centre_of_compliance: centre,
        no_centre,
        coupling_at_centre: coupling,
        device: c.device,
    })
}

/// One answer, or a list; the first failure raises, naming its row in a batch.
pub fn to_python<'py>(
    py: Python<'py>,
    results: Vec<statics::Result<Answer>>,
    single: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let mut out = Vec::with_capacity(results.len());
    for (row, r) in results.into_iter().enumerate() {
        let c = r.map_err(|e| {
            if single {
                error(e)
            } else {
                error(format!("row {row}: {e}"))
            }
        })?;
        out.push(Bound::new(py, one(py, c)?)?);
    }
    if single {
        return out
            .pop()
            .map(Bound::into_any)
            .ok_or_else(|| error("no configuration"));
    }
    Ok(pyo3::types::PyList::new(py, out)?.into_any())
}

//! The force polytope as Python objects: vertices as an array, faces with their joint.

use super::{array, error, repr, warn};
use numpy::PyArray1;
use pyo3::prelude::*;
use rayon::prelude::*;
use statics::algo::polytope::{force_polytope, Bound as Side, Polytope};
use statics::model::Component;
use statics::{Frame, Load, Robot, Workspace};

/// One face of a force polytope: a joint limit that bounds it.
#[pyclass(frozen, name = "Face", module = "robot_statics", get_all)]
pub struct Face {
    /// The joint, 1-based.
    joint: usize,
    /// "upper" or "lower".
    bound: String,
    /// Outward unit normal, (k,).
    normal: Py<PyArray1<f64>>,
    /// normal . F = offset on the face (N or N m).
    offset: f64,
    /// Indices of its vertices, counter-clockwise seen from outside.
    vertices: Vec<usize>,
}

#[pymethods]
impl Face {
    /// Rebuilds a face from its fields (what pickling calls).
    #[new]
    fn new(
        joint: usize,
        bound: String,
        normal: Py<PyArray1<f64>>,
        offset: f64,
        vertices: Vec<usize>,
    ) -> Face {
        Face {
            joint,
            bound,
            normal,
            offset,
            vertices,
        }
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let py = slf.py();
        let f = slf.get();
        let args = (
            f.joint,
            f.bound.clone(),
            f.normal.clone_ref(py),
            f.offset,
            f.vertices.clone(),
        );
        Ok((slf.get_type().into_any(), args.into_pyobject(py)?.into_any()))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Face(joint={}, bound={}, offset={})",
            self.joint,
            repr(py, &self.bound),
            repr(py, self.offset)
        )
    }
}

/// Every wrench of `components` the tool can exert within the joints' effort limits.
#[pyclass(frozen, name = "ForcePolytope", module = "robot_statics", get_all)]
pub struct ForcePolytope {
    /// The components, e.g. ["fx", "fy", "fz"].
    components: Vec<String>,
    /// Vertices, (V, k); counter-clockwise for 2 components.
    vertices: Py<PyAny>,
    /// The faces, by joint.
    faces: Vec<Py<Face>>,
    /// Radius of the largest ball about the origin inside (None when gravity alone takes a
    /// joint past its limit).
    inscribed_radius: Option<f64>,
    /// Area for 2 components, else None.
    area: Option<f64>,
    /// Volume for 3 components, else None.
    volume: Option<f64>,
}

#[pymethods]
impl ForcePolytope {
    /// Rebuilds a polytope from its fields (what pickling calls).
    #[new]
    fn new(
        components: Vec<String>,
        vertices: Py<PyAny>,
        faces: Vec<Py<Face>>,
        inscribed_radius: Option<f64>,
        area: Option<f64>,
        volume: Option<f64>,
    ) -> ForcePolytope {
        ForcePolytope {
            components,
            vertices,
            faces,
            inscribed_radius,
            area,
            volume,
        }
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let py = slf.py();
        let p = slf.get();
        let faces: Vec<Py<Face>> = p.faces.iter().map(|f| f.clone_ref(py)).collect();
        let args = (
            p.components.clone(),
            p.vertices.clone_ref(py),
            faces,
            p.inscribed_radius,
            p.area,
            p.volume,
        );
        Ok((slf.get_type().into_any(), args.into_pyobject(py)?.into_any()))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let count = self
            .vertices
            .bind(py)
            .len()
            .map_or_else(|_| "?".into(), |n| n.to_string());
        format!(
            "ForcePolytope(components={}, vertices={count}, faces={}, inscribed_radius={})",
            repr(py, &self.components),
            self.faces.len(),
            repr(py, self.inscribed_radius)
        )
    }
}

/// Each configuration's polytope (rows of `values`), in parallel.
pub fn compute(
    robot: &Robot,
    values: &[f64],
    comps: &[Component],
    frame: Frame,
    load: Load,
) -> Vec<statics::Result<Polytope>> {
    let n = robot.dof().max(1);
    values
        .par_chunks(n)
        .map_init(
            || Workspace::new(robot),
            |ws, q| force_polytope(robot, ws, q, comps, frame, load),
        )
        .collect()
}

fn one(py: Python<'_>, p: Polytope, comps: &[Component]) -> PyResult<ForcePolytope> {
    let k = comps.len();
    let flat: Vec<f64> = p.vertices.iter().flatten().copied().collect();
    let faces = p
        .faces
        .into_iter()
        .map(|f| {
            Py::new(
                py,
                Face {
                    joint: f.joint + 1,
                    bound: match f.bound {
                        Side::Upper => "upper",
                        Side::Lower => "lower",
                    }
                    .to_string(),
                    normal: PyArray1::from_vec(py, f.normal).unbind(),
                    offset: f.offset,
                    vertices: f.vertices,
                },
            )
        })
        .collect::<PyResult<Vec<_>>>()?;
    Ok(ForcePolytope {
        components: comps.iter().map(|c| c.wrench_name().to_string()).collect(),
        vertices: array(py, flat, &[p.vertices.len(), k])?.unbind(),
        faces,
        inscribed_radius: p.inscribed_radius,
        area: (k == 2).then_some(p.measure),
        volume: (k == 3).then_some(p.measure),
    })
}

/// One polytope, or a list; the first failure raises, naming its row in a batch; a
/// polytope that leaves out the origin warns (once per call).
pub fn to_python<'py>(
    py: Python<'py>,
    robot: &Robot,
    results: Vec<statics::Result<Polytope>>,
    single: bool,
    comps: &[Component],
) -> PyResult<Bound<'py, PyAny>> {
    let mut out = Vec::with_capacity(results.len());
    let mut outside: Option<(usize, String)> = None;
    for (row, r) in results.into_iter().enumerate() {
        let p = r.map_err(|e| {
            if single {
                error(e)
            } else {
                error(format!("row {row}: {e}"))
            }
        })?;
        if p.inscribed_radius.is_none() {
            let which = statics::algo::polytope::describe_overloads(&p.overloaded, robot);
            outside = Some(outside.map_or((row, which), |o| o));
        }
        out.push(one(py, p, comps)?);
    }
    if let Some((row, which)) = outside {
        let text = format!(
            "gravity alone takes {which}{}: the polytope leaves out the origin, so it has no inscribed radius",
            if single { String::new() } else { format!(" in row {row}") }
        );
        warn(py, &text)?;
    }
    if single {
        let p = out.pop().ok_or_else(|| error("no configuration"))?;
        return Ok(Bound::new(py, p)?.into_any());
    }
    let list = out
        .into_iter()
        .map(|p| Bound::new(py, p))
        .collect::<PyResult<Vec<_>>>()?;
    Ok(pyo3::types::PyList::new(py, list)?.into_any())
}

//! `robot_statics`: the `statics` library from Python. Arrays in, arrays out; batches of
//! configurations run on every core with the GIL released. All physics is the library's;
//! this crate only converts arrays and errors.

mod batch;
mod compliance;
mod convert;
mod design;
mod polytope;
mod pose;
mod yaml_value;

use batch::{Batch, OnError};
use convert::*;
use numpy::PyArray1;
use pyo3::create_exception;
use pyo3::exceptions::{PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use statics::algo::gravity::gravity_torques_of;
use statics::algo::jacobian::tool_jacobian;
use statics::algo::packed::TorqueKernel;
use statics::algo::weighing::{weigh, Measurement};
use statics::load::ChainChoice;
use statics::{ComFit, Frame, Inversion, Robot, Workspace};

// Named as the package users import them from, so that pickle finds them there: an error
// raised in a worker process reaches its caller as itself.
create_exception!(
    robot_statics,
    StaticsError,
    PyValueError,
    "A question statics cannot answer: the library's message, as the command line's `error:` line."
);
create_exception!(
    robot_statics,
    StaticsWarning,
    PyUserWarning,
    "Something an answer rests on that the caller should know: the library's warning."
);

/// The names of the built-in robots.
#[pyfunction]
fn builtin_names() -> Vec<&'static str> {
    statics::builtin::NAMES.to_vec()
}

/// A serial arm: a built-in one or a description file, with the library's engine behind it.
/// Radians and SI units everywhere; a wrench is the one the tool exerts on its environment
/// (forces, then moments about the tool point), and `tau = J^T F + G(q)`.
#[pyclass(frozen, name = "Robot", module = "robot_statics")]
struct PyRobot {
    robot: Robot,
    /// The batched kernel behind `torques` and `gravity_torques`, unless joints are coupled.
    kernel: Option<TorqueKernel>,
    /// What it was made from, and `with_`'s changes: how another process builds it again.
    origin: design::Origin,
    change: design::Change,
    /// The IK solver's scratch space, kept between calls.
    ik: pose::IkScratch,
}

impl PyRobot {
    fn new(robot: Robot, origin: design::Origin, change: design::Change) -> PyRobot {
        PyRobot {
            ik: pose::IkScratch::default(),
            kernel: TorqueKernel::new(&robot),
            robot,
            origin,
            change,
        }
    }

    /// The robot `origin` makes, its loader's warnings given as Python warnings.
    fn made(
        py: Python<'_>,
        origin: design::Origin,
        loaded: statics::Result<statics::load::Loaded>,
    ) -> PyResult<PyRobot> {
        let loaded = loaded.map_err(error)?;
        for w in &loaded.warnings {
            warn(py, w)?;
        }
        Ok(PyRobot::new(loaded.robot, origin, design::Change::default()))
    }
}

/// What `Robot.__reduce__` gives pickle: the function that rebuilds it and its arguments.
type Reduced<'py> = (Bound<'py, PyAny>, (String, Bound<'py, PyAny>, Bound<'py, PyDict>));

/// The version a pickled robot records: another version may read descriptions differently.
const PICKLE_VERSION: &str = env!("CARGO_PKG_VERSION");

/// Builds a pickled robot again (what `Robot.__reduce__` names).
#[pyfunction]
fn _restore_robot(version: &str, origin: &Bound<'_, PyAny>, change: &Bound<'_, PyDict>) -> PyResult<PyRobot> {
    if version != PICKLE_VERSION {
        return Err(error(format!(
            "this Robot was pickled by robot_statics {version}, and this is {PICKLE_VERSION}: use the same version on both sides (pip install robot-statics=={version})"
        )));
    }
    let origin = design::Origin::from_python(origin)?;
    let loaded = origin.load().map_err(error)?;
    let change = design::Change::default().with(&loaded.robot, change)?;
    let robot = if change.is_empty() {
        loaded.robot
    } else {
        change.build(&origin)?.robot
    };
    Ok(PyRobot::new(robot, origin, change))
}

/// A weighing's result: the same numbers as `statics estimate-mass`.
#[pyclass(frozen, name = "MassEstimate", module = "robot_statics", get_all)]
struct MassEstimate {
    /// The object's mass, kg.
    mass: f64,
    /// Its standard error, kg (None without redundancy).
    mass_std_error: Option<f64>,
    /// The fit's residual standard error (N m or N in torque space).
    residual_std_error: Option<f64>,
    /// The centre of mass from the tool point in tool axes (m), with `com=True`; a component
    /// the measurements cannot see is NaN.
    com: Option<Vec<f64>>,
    /// The wrench the tool exerts in each measurement, (K, m), world axes.
    wrenches: Py<PyAny>,
}

impl PyRobot {
    fn batch<'a>(&'a self, q: &'a Numbers<'_>) -> PyResult<Batch<'a>> {
        Batch::new(&self.robot, q.values(), &q.shape())
    }

    /// A redundant arm's solutions are samples of a continuum: say so.
    fn warn_redundant(&self, py: Python<'_>, found: usize) -> PyResult<()> {
        if !statics::algo::ik::choice::redundant(&self.robot) {
            return Ok(());
        }
        warn(
            py,
            &format!(
                "{} has more joints than task components: these {found} solutions are samples of a continuum",
                self.robot.name
            ),
        )
    }

    /// One row per configuration, or one for all, of a per-row input of `width` numbers.
    fn per_row(
        &self,
        py: Python<'_>,
        value: &Bound<'_, PyAny>,
        what: &str,
        width: usize,
    ) -> PyResult<Vec<f64>> {
        Ok(self.rows_of(py, value, what, width)?.values().to_vec())
    }

    /// [`PyRobot::per_row`], read in place where it can be.
    fn rows_of<'py>(
        &self,
        py: Python<'py>,
        value: &Bound<'py, PyAny>,
        what: &str,
        width: usize,
    ) -> PyResult<Numbers<'py>> {
        let input = Numbers::read(py, value, what)?;
        let shape = input.shape();
        match shape.last() {
            Some(&w) if w == width && shape.len() <= 2 => Ok(input),
            _ => Err(error(format!(
                "{what}: {} has {width} per row ({}), the array's shape is {shape:?}",
                self.robot.name,
                if matches!(what, "wrench" | "direction") {
                    format!(
                        "one per wrench component: {}",
                        self.robot.task_space.wrench_names()
                    )
                } else {
                    "one per joint".into()
                }
            ))),
        }
    }
}

#[pymethods]
impl PyRobot {
    /// A built-in robot by name (see `builtin_names()`).
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<PyRobot> {
        let robot = match statics::builtin::try_load(name) {
            Some(r) => r.map_err(error)?,
            None => {
                return Err(error(
                    statics::builtin::load(name)
                        .err()
                        .map_or_else(String::new, |e| e.to_string()),
                ))
            }
        };
        Ok(PyRobot::new(
            robot,
            design::Origin::Builtin(name.to_string()),
            design::Change::default(),
        ))
    }

    /// A robot from a file (YAML, URDF or MJCF, told from its content), or a built-in name;
    /// `tip` and `root` choose the chain of a URDF or MJCF model.
    #[staticmethod]
    #[pyo3(signature = (path, tip=None, root=None))]
    fn load(
        py: Python<'_>,
        path: &Bound<'_, PyAny>,
        tip: Option<String>,
        root: Option<String>,
    ) -> PyResult<PyRobot> {
        // A str, or any os.PathLike (pathlib.Path) naming a file in text.
        let path: String = py
            .import("os")?
            .call_method1("fspath", (path,))
            .and_then(|p| p.extract())
            .map_err(|_| {
                let kind = path
                    .get_type()
                    .name()
                    .map_or_else(|_| "?".into(), |n| n.to_string());
                error(format!(
                    "path: a {kind} is neither a str nor an os.PathLike of one"
                ))
            })?;
        let path = path.as_str();
        let choice = ChainChoice { tip, root };
        let loaded = statics::load::resolve(path, &choice).map_err(error)?;
        // The text is what travels: a worker rebuilds the robot without the file.
        let looks_like_path = path.contains(['/', '\\']) || std::path::Path::new(path).extension().is_some();
        let origin = if !looks_like_path && statics::builtin::source(path).is_some() {
            design::Origin::Builtin(path.to_string())
        } else {
            design::Origin::File {
                text: statics::load::read_text(std::path::Path::new(path)).map_err(error)?,
                path: path.to_string(),
                tip: choice.tip,
                root: choice.root,
            }
        };
        PyRobot::made(py, origin, Ok(loaded))
    }

    /// A robot from a YAML description's text (a DH or planar table, or a wrapper around a
    /// URDF or MJCF file, placed relative to `base_dir`): the robot a file of that text makes,
    /// with the same checks and messages.
    #[staticmethod]
    #[pyo3(signature = (text, base_dir=None, *, tip=None, root=None))]
    fn from_yaml(
        py: Python<'_>,
        text: String,
        base_dir: Option<std::path::PathBuf>,
        tip: Option<String>,
        root: Option<String>,
    ) -> PyResult<PyRobot> {
        let origin = design::Origin::Yaml {
            text,
            source: "Robot.from_yaml".into(),
            dir: base_dir.map(|d| d.to_string_lossy().into_owned()),
            tip,
            root,
        };
        let loaded = origin.load();
        PyRobot::made(py, origin, loaded)
    }

    /// A robot from its joint table, built in code: `rows` holds one mapping per joint with
    /// the YAML description's keys (`type`, `a`, `alpha`, `d`, `theta`, `offset`, `mass`,
    /// `com`, `limits`, `tau_max`, ...), and the keywords are its other keys (`gravity`,
    /// `task_space`, `base`, `tool`, `home`, `sensor`, `rcc`, `description`), all in this
    /// module's units: radians and metres. The robot a YAML file of the same table makes,
    /// with the same checks and messages.
    #[staticmethod]
    #[pyo3(signature = (rows, convention="dh", *, name="robot", description=None, gravity=None, base=None, tool=None, task_space=None, home=None, sensor=None, rcc=None))]
    #[allow(clippy::too_many_arguments)]
    fn from_dh(
        py: Python<'_>,
        rows: &Bound<'_, PyAny>,
        convention: &str,
        name: &str,
        description: Option<&Bound<'_, PyAny>>,
        gravity: Option<&Bound<'_, PyAny>>,
        base: Option<&Bound<'_, PyAny>>,
        tool: Option<&Bound<'_, PyAny>>,
        task_space: Option<&Bound<'_, PyAny>>,
        home: Option<&Bound<'_, PyAny>>,
        sensor: Option<&Bound<'_, PyAny>>,
        rcc: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyRobot> {
        let rest = PyDict::new(py);
        for (key, value) in [
            ("description", description),
            ("gravity", gravity),
            ("base", base),
            ("tool", tool),
            ("task_space", task_space),
            ("home", home),
            ("sensor", sensor),
            ("rcc", rcc),
        ] {
            if let Some(v) = value {
                rest.set_item(key, v)?;
            }
        }
        let rest = Some(&rest);
        const KEYS: [&str; 8] = [
            "description",
            "gravity",
            "base",
            "tool",
            "task_space",
            "home",
            "sensor",
            "rcc",
        ];
        let mut doc = serde_yaml::Mapping::new();
        doc.insert("name".into(), name.into());
        if let Some(rest) = rest {
            if let Some(d) = rest.get_item("description")? {
                doc.insert("description".into(), yaml_value::to_yaml(&d, "description")?);
            }
        }
        doc.insert("convention".into(), convention.into());
        doc.insert("angles".into(), "radians".into());
        for (k, _) in rest.into_iter().flatten() {
            let k: String = k.extract()?;
            if !KEYS.contains(&k.as_str()) {
                return Err(error(format!(
                    "from_dh: '{k}' is not a key of a robot description (it takes {}; each joint's keys go in its row)",
                    KEYS.join(", ")
                )));
            }
        }
        for key in &KEYS[1..] {
            if let Some(v) = rest
                .map(|r| r.get_item(key))
                .transpose()?
                .flatten()
                .filter(|v| !v.is_none())
            {
                doc.insert((*key).into(), yaml_value::to_yaml(&v, key)?);
            }
        }
        doc.insert("joints".into(), yaml_value::to_yaml(rows, "rows")?);
        let text = serde_yaml::to_string(&serde_yaml::Value::Mapping(doc)).map_err(error)?;
        let origin = design::Origin::Yaml {
            text,
            source: "Robot.from_dh".into(),
            dir: None,
            tip: None,
            root: None,
        };
        let loaded = origin.load();
        PyRobot::made(py, origin, loaded)
    }

    /// A changed copy of this robot, for design studies: `gravity` (m/s^2), `base` (the
    /// world pose of the base) and `tool` (a further offset beyond the tool point as it was
    /// described), each a 4x4 transform or {xyz, rpy} (m, rad); `payload` (kg) fixed at the
    /// tool point (`payload_com` off it, tool axes), carried by the last link; per joint
    /// `tau_max`, `tau_min`, `limits` (pairs, rad or m), `stiffness`, and for an arm described
    /// by a DH or planar table its link lengths `a` and `d` (m): one value per joint (None for
    /// none), or a mapping from joint names or 1-based numbers to values. Every change is
    /// checked as the loader checks a file; changes add up over successive calls.
    #[pyo3(signature = (*, gravity=None, base=None, tool=None, payload=None, payload_com=None, tau_max=None, tau_min=None, limits=None, stiffness=None, a=None, d=None))]
    #[allow(clippy::too_many_arguments)]
    fn with_(
        &self,
        py: Python<'_>,
        gravity: Option<&Bound<'_, PyAny>>,
        base: Option<&Bound<'_, PyAny>>,
        tool: Option<&Bound<'_, PyAny>>,
        payload: Option<&Bound<'_, PyAny>>,
        payload_com: Option<&Bound<'_, PyAny>>,
        tau_max: Option<&Bound<'_, PyAny>>,
        tau_min: Option<&Bound<'_, PyAny>>,
        limits: Option<&Bound<'_, PyAny>>,
        stiffness: Option<&Bound<'_, PyAny>>,
        a: Option<&Bound<'_, PyAny>>,
        d: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyRobot> {
        let changes = PyDict::new(py);
        let given = [
            gravity,
            base,
            tool,
            payload,
            payload_com,
            tau_max,
            tau_min,
            limits,
            stiffness,
            a,
            d,
        ];
        for (key, value) in design::KEYS.iter().zip(given) {
            if let Some(v) = value {
                changes.set_item(key, v)?;
            }
        }
        let change = self.change.with(&self.robot, &changes)?;
        let loaded = change.build(&self.origin)?;
        Ok(PyRobot::new(loaded.robot, self.origin.clone(), change))
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        let py = slf.py();
        let this = slf.get();
        let restore = py
            .import("robot_statics._robot_statics")?
            .getattr("_restore_robot")?;
        let origin = this.origin.to_python(py)?.get_item(0)?;
        Ok((
            restore,
            (PICKLE_VERSION.to_string(), origin, this.change.to_python(py)?),
        ))
    }

    /// Robots never change: a copy is the robot itself.
    fn __copy__(slf: Bound<'_, Self>) -> Bound<'_, Self> {
        slf
    }

    fn __deepcopy__<'py>(slf: Bound<'py, Self>, _memo: &Bound<'py, PyAny>) -> Bound<'py, Self> {
        slf
    }

    /// Gravity, m/s^2 in world axes.
    #[getter]
    fn gravity<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.robot.gravity.as_slice().to_vec())
    }

    /// The base's pose in the world, a 4x4 homogeneous transform.
    #[getter]
    fn base<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let m = self.robot.base.to_homogeneous();
        array(py, (0..16).map(|k| m[(k / 4, k % 4)]).collect(), &[4, 4])
    }

    /// The tool point's pose in the last joint's own frame (the one that turns with it, on
    /// its axis), a 4x4 homogeneous transform: for a DH arm, the last link's a, d and alpha
    /// and the file's `tool` together.
    #[getter]
    fn tool<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let m = self.robot.tool.to_homogeneous();
        array(py, (0..16).map(|k| m[(k / 4, k % 4)]).collect(), &[4, 4])
    }

    /// The link or body ending the chain of a URDF or MJCF model (None for a DH or planar
    /// description).
    #[getter]
    fn tip(&self) -> Option<String> {
        self.robot.chain_ends.as_ref().map(|c| c.tip.clone())
    }

    /// The link or body the chain starts from (None for a DH or planar description).
    #[getter]
    fn root(&self) -> Option<String> {
        self.robot.chain_ends.as_ref().map(|c| c.root.clone())
    }

    /// Each joint's link as `statics check` prints it: a dict of `name` (the joint's),
    /// `mass` (kg) and `com` (m, in the joint's frame), base to tool.
    #[getter]
    fn links<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.robot
            .joints
            .iter()
            .map(|j| {
                let d = PyDict::new(py);
                d.set_item("name", &j.name)?;
                d.set_item("mass", j.mass)?;
                d.set_item("com", (j.com.x, j.com.y, j.com.z))?;
                Ok(d)
            })
            .collect()
    }

    /// Each joint's stiffness (N m/rad or N/m), NaN where the description gives none.
    #[getter]
    fn stiffness<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let k = self
            .robot
            .joints
            .iter()
            .map(|j| j.drive.stiffness.unwrap_or(f64::NAN));
        PyArray1::from_vec(py, k.collect())
    }

    /// The robot's name.
    #[getter]
    fn name(&self) -> &str {
        &self.robot.name
    }

    /// Number of joints (entries of q).
    #[getter]
    fn dof(&self) -> usize {
        self.robot.dof()
    }

    /// The joints' names, in q's order.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.robot.joints.iter().map(|j| j.name.clone()).collect()
    }

    /// The task space's wrench components, e.g. ["fx", "fy", "mz"]: the order of every
    /// wrench and of the Jacobian's rows.
    #[getter]
    fn components(&self) -> Vec<&'static str> {
        self.robot
            .task_space
            .components()
            .iter()
            .map(|c| c.wrench_name())
            .collect()
    }

    /// Each joint's effort limit (N m or N), NaN where a joint has none.
    #[getter]
    fn tau_max<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let v = self
            .robot
            .joints
            .iter()
            .map(|j| j.tau_max.unwrap_or(f64::NAN))
            .collect();
        PyArray1::from_vec(py, v)
    }

    /// Each joint's lower effort limit (N m or N): its tau_min, else -tau_max; NaN where a
    /// joint has no limit.
    #[getter]
    fn tau_min<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let v = self
            .robot
            .joints
            .iter()
            .map(|j| j.effort_range().map_or(f64::NAN, |(lo, _)| lo))
            .collect();
        PyArray1::from_vec(py, v)
    }

    /// Each joint's range (rad or m) as (lower, upper), (None, None) where a joint has none.
    #[getter]
    fn limits(&self) -> Vec<(Option<f64>, Option<f64>)> {
        self.robot
            .joints
            .iter()
            .map(|j| j.limits.map_or((None, None), |(lo, hi)| (Some(lo), Some(hi))))
            .collect()
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Robot({}, dof={}, components={})",
            repr(py, &self.robot.name),
            self.robot.dof(),
            repr(py, self.components())
        )
    }

    /// Joint efforts tau = J(q)^T F + G(q) (N m, N): q (dof,) or (N, dof) radians and metres;
    /// wrench (m,) or (N, m) in `frame` axes ("world" or "tool"), zero when None.
    #[pyo3(signature = (q, wrench=None, *, frame="world", gravity=true, payload=0.0, payload_com=None, load=None, errors="raise"))]
    #[allow(clippy::too_many_arguments)]
    fn torques<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        wrench: Option<&Bound<'py, PyAny>>,
        frame: &str,
        gravity: bool,
        payload: f64,
        payload_com: Option<[f64; 3]>,
        load: Option<&Bound<'_, PyAny>>,
        errors: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let frame = frame_of(frame)?;
        let on_error = OnError::parse(errors)?;
        let m = self.robot.task_space.len();
        let w = match wrench {
            Some(w) => self.rows_of(py, w, "wrench", m)?,
            None => Numbers::Converted(vec![0.0; m], vec![m]),
        };
        let w = w.values();
        let load = load_of(gravity, payload, payload_com, load)?;
        let q = Numbers::read(py, q, "q")?.spread(w.len() / m.max(1));
        let batch = self.batch(&q)?;
        let n = self.robot.dof();
        let robot = &self.robot;
        if let Some(kernel) = &self.kernel {
            return batch.kernel_answers(py, kernel, w, m, (frame, load), on_error);
        }
        let (values, failures) = py.detach(|| {
            batch.run(n, w, m, |ws, _, q, f, out| {
                let tau = statics::joint_torques(robot, ws, q, f, frame, load)?;
                out.copy_from_slice(tau.as_slice());
                Ok(())
            })
        });
        batch.finish(py, values, failures, on_error, &[n])
    }

    /// Gravity torques G(q) (N m, N), with a point payload (kg) at the tool point: the
    /// efforts that hold the arm still. The same numbers as `torques(q)`, without the
    /// Jacobian.
    #[pyo3(signature = (q, *, payload=0.0, payload_com=None, load=None, errors="raise"))]
    fn gravity_torques<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        payload: f64,
        payload_com: Option<[f64; 3]>,
        load: Option<&Bound<'_, PyAny>>,
        errors: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let on_error = OnError::parse(errors)?;
        let load = load_of(true, payload, payload_com, load)?;
        let q = Numbers::read(py, q, "q")?;
        let batch = self.batch(&q)?;
        let n = self.robot.dof();
        let robot = &self.robot;
        if let Some(kernel) = &self.kernel {
            let m = self.robot.task_space.len();
            return batch.kernel_answers(py, kernel, &[], m, (Frame::World, load), on_error);
        }
        let (values, failures) = py.detach(|| {
            batch.run(n, &[], 0, |ws, _, q, _, out| {
                statics::forward_kinematics(robot, ws, q)?;
                gravity_torques_of(robot, ws, load.payload, &load.payload_com);
                out.copy_from_slice(ws.gravity.as_slice());
                Ok(())
            })
        });
        batch.finish(py, values, failures, on_error, &[n])
    }

    /// The task Jacobian, rows in `components` order: (m, dof), or (N, m, dof).
    #[pyo3(signature = (q, *, frame="world", errors="raise"))]
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: &str,
        errors: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let frame = frame_of(frame)?;
        let on_error = OnError::parse(errors)?;
        let q = Numbers::read(py, q, "q")?;
        let batch = self.batch(&q)?;
        let (n, m) = (self.robot.dof(), self.robot.task_space.len());
        let robot = &self.robot;
        let (values, failures) = py.detach(|| {
            batch.run(n * m, &[], 0, |ws, _, q, _, out| {
                statics::forward_kinematics(robot, ws, q)?;
                tool_jacobian(robot, ws, frame);
                for (r, c) in robot.task_space.components().iter().enumerate() {
                    for j in 0..n {
                        out[r * n + j] = ws.jacobian[(c.row(), j)];
                    }
                }
                Ok(())
            })
        });
        batch.finish(py, values, failures, on_error, &[m, n])
    }

    /// The tool pose as a 4x4 homogeneous transform (world frame): (4, 4) or (N, 4, 4).
    #[pyo3(signature = (q, *, errors="raise"))]
    fn fk<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>, errors: &str) -> PyResult<Bound<'py, PyAny>> {
        let on_error = OnError::parse(errors)?;
        let q = Numbers::read(py, q, "q")?;
        let batch = self.batch(&q)?;
        let robot = &self.robot;
        let (values, failures) = py.detach(|| {
            batch.run(16, &[], 0, |ws, _, q, _, out| {
                let t = statics::forward_kinematics(robot, ws, q)?.to_homogeneous();
                for r in 0..4 {
                    for c in 0..4 {
                        out[4 * r + c] = t[(r, c)];
                    }
                }
                Ok(())
            })
        });
        batch.finish(py, values, failures, on_error, &[4, 4])
    }

    /// The tool pose as the numbers `ik` takes (`pose_components` order: x, y, z, roll,
    /// pitch, yaw for a spatial arm; m and rad, world axes): (m,) or (N, m), so that
    /// `ik(pose(q))` holds q.
    #[pyo3(signature = (q, *, errors="raise"))]
    fn pose<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>, errors: &str) -> PyResult<Bound<'py, PyAny>> {
        let on_error = OnError::parse(errors)?;
        let q = Numbers::read(py, q, "q")?;
        let batch = self.batch(&q)?;
        let robot = &self.robot;
        let comps = statics::input::pose::components(robot).map_err(error)?;
        let m = comps.len();
        let (values, failures) = py.detach(|| {
            batch.run(m, &[], 0, |ws, _, q, _, out| {
                let tool = statics::forward_kinematics(robot, ws, q)?;
                statics::input::pose::values_of(robot, &comps, tool, out);
                Ok(())
            })
        });
        batch.finish(py, values, failures, on_error, &[m])
    }

    /// The wrench the tool exerts, F = J^-T (tau - G(q)), in `frame` axes: (m,) or (N, m).
    /// Needs a square, well-conditioned J unless `pinv` (least squares or minimum norm).
    #[pyo3(signature = (q, tau, *, frame="world", gravity=true, pinv=false, errors="raise"))]
    #[allow(clippy::too_many_arguments)]
    fn wrench<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        frame: &str,
        gravity: bool,
        pinv: bool,
        errors: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let frame = frame_of(frame)?;
        let on_error = OnError::parse(errors)?;
        let n = self.robot.dof();
        let m = self.robot.task_space.len();
        let t = self.per_row(py, tau, "tau", n)?;
        let load = load_of(gravity, 0.0, None, None)?;
        let inversion = if pinv {
            Inversion::PseudoInverse
        } else {
            Inversion::Exact
        };
        let q = Numbers::read(py, q, "q")?.spread(t.len() / n.max(1));
        let batch = self.batch(&q)?;
        let robot = &self.robot;
        // Rows whose Jacobian is near-singular, and the worst one: one warning for all.
        use std::sync::atomic::{AtomicUsize, Ordering};
        let (count, first) = (AtomicUsize::new(0), AtomicUsize::new(usize::MAX));
        let worst = std::sync::Mutex::new(0.0_f64);
        let max = statics::query::warnings::MAX_COND;
        let (values, failures) = py.detach(|| {
            batch.run(m, &t, n, |ws, row, q, tau, out| {
                let s = statics::wrench_from_torques(robot, ws, q, tau, frame, load, inversion)?;
                out.copy_from_slice(s.x.as_slice());
                if s.condition > max {
                    count.fetch_add(1, Ordering::Relaxed);
                    // Rows run in any order: the first is the smallest seen.
                    first.fetch_min(row, Ordering::Relaxed);
                    let mut w = worst.lock().unwrap_or_else(|e| e.into_inner());
                    *w = w.max(s.condition);
                }
                Ok(())
            })
        });
        let result = batch.finish(py, values, failures, on_error, &[m])?;
        let count = count.into_inner();
        if count > 0 {
            let worst = worst.into_inner().unwrap_or_else(|e| e.into_inner());
            let text = statics::query::warnings::conditioning_warning(worst, max, "here").unwrap_or_default();
            if batch.single() {
                warn(py, &text)?;
            } else {
                warn(
                    py,
                    &format!(
                        "{count} of {} rows are near-singular, the first row {}; at the worst: {text}",
                        batch.values().len() / n.max(1),
                        first.into_inner()
                    ),
                )?;
            }
        }
        Ok(result)
    }

    /// The largest wrench the tool can exert along `direction` (task components, `frame`
    /// axes; normalised where it is forces alone or moments alone, else taken as given and the
    /// capacity a multiple of it) with every joint within its limits, gravity and `payload`
    /// (kg) held: `(capacity, limiting_joint)`, the joint 1-based. Batched over q (and
    /// direction): two arrays, the joint 0 in a NaN row.
    #[pyo3(signature = (q, direction, *, frame="world", payload=0.0, payload_com=None, load=None, errors="raise"))]
    #[allow(clippy::too_many_arguments)]
    fn capacity<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        direction: &Bound<'py, PyAny>,
        frame: &str,
        payload: f64,
        payload_com: Option<[f64; 3]>,
        load: Option<&Bound<'_, PyAny>>,
        errors: &str,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let frame = frame_of(frame)?;
        let on_error = OnError::parse(errors)?;
        let load = load_of(true, payload, payload_com, load)?;
        statics::algo::capacity::effort_limits(&self.robot).map_err(error)?;
        let m = self.robot.task_space.len();
        let d = self.per_row(py, direction, "direction", m)?;
        let q = Numbers::read(py, q, "q")?.spread(d.len() / m.max(1));
        let batch = self.batch(&q)?;
        let robot = &self.robot;
        let (values, failures) = py.detach(|| {
            batch.run(2, &d, m, |ws, _, q, d, out| {
                let six = robot.task_space.to_six(d);
                let c = statics::algo::capacity::capacity_of(
                    robot,
                    ws,
                    q,
                    &six,
                    frame,
                    load.payload,
                    &load.payload_com,
                )?;
                out[0] = c.magnitude;
                out[1] = (c.limiting_joint + 1) as f64;
                Ok(())
            })
        });
        let both = batch.finish(py, values, failures, on_error, &[2])?;
        let np = py.import("numpy")?;
        let magnitude = both.get_item((py.Ellipsis(), 0))?;
        let joint = np
            .call_method1("nan_to_num", (both.get_item((py.Ellipsis(), 1))?,))?
            .call_method1("astype", ("int64",))?;
        if batch.single() {
            let magnitude = magnitude.call_method0("item")?;
            let joint = joint.call_method0("item")?;
            return Ok((magnitude, joint));
        }
        Ok((magnitude.call_method0("copy")?, joint))
    }

    /// Joint solutions of tool poses. `pose` holds the robot's pose components in order (see
    /// `pose_components`: x, y, z, roll, pitch, yaw for a spatial arm, x, y, z, yaw for the
    /// task space [x, y, z, rz] of a SCARA, x, y, phi for a planar one), world axes, metres
    /// and radians.
    ///
    /// One pose (m,): every solution found, the one `torques` and the command line would
    /// use first, (k, dof). Poses (N, m): a path, each pose's chosen solution continuing
    /// from the one before as a pose sweep does, (N, dof), a row of NaN where a pose has no
    /// solution with `errors="nan"`; with `all=True`, every solution of each pose instead, a
    /// list of N (k, dof) arrays. `seed` starts the numerical search and is the solution
    /// preferred (for a path, at its first pose).
    #[pyo3(signature = (pose, *, seed=None, all=false, errors="raise"))]
    fn ik<'py>(
        &self,
        py: Python<'py>,
        pose: &Bound<'py, PyAny>,
        seed: Option<&Bound<'py, PyAny>>,
        all: bool,
        errors: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let on_error = OnError::parse(errors)?;
        let poses = Numbers::read(py, pose, "pose")?;
        let shape = poses.shape();
        let seed = match seed {
            Some(s) => {
                let (v, _) = numbers(py, s, "seed")?;
                statics::Joints::radians(&self.robot, v.clone()).map_err(error)?;
                Some(v)
            }
            None => None,
        };
        let robot = &self.robot;
        let n = robot.dof();
        if shape.len() == 1 {
            let values = poses.values();
            let answer = py
                .detach(|| pose::solve_all(robot, &self.ik, values, seed))
                .map_err(|e| error(message(&e)))?;
            self.warn_redundant(py, answer.solutions.len())?;
            return solutions_array(py, &answer, n);
        }
        let [rows, m] = shape[..] else {
            return Err(error(format!(
                "pose: give one pose (m,) or poses (N, m), not an array of shape {shape:?}"
            )));
        };
        let values = poses.values();
        if all {
            let answers = py
                .detach(|| pose::solve_each(robot, &self.ik, values, m))
                .map_err(|e| error(message(&e)))?;
            let mut list = Vec::with_capacity(rows);
            let mut failed = Vec::new();
            let mut most = 0;
            for (k, answer) in answers.into_iter().enumerate() {
                match answer {
                    Ok(a) => {
                        most = most.max(a.solutions.len());
                        list.push(solutions_array(py, &a, n)?);
                    }
                    Err(e) => {
                        failed.push((k, message(&e)));
                        list.push(array(py, Vec::new(), &[0, n])?);
                    }
                }
            }
            unsolved(py, &failed, rows, on_error, "have no solution and are empty")?;
            self.warn_redundant(py, most)?;
            return Ok(pyo3::types::PyList::new(py, list)?.into_any());
        }
        let (flat, failed) = py
            .detach(|| pose::along(robot, &self.ik, values, m, seed))
            .map_err(|e| error(message(&e)))?;
        let failed: Vec<(usize, String)> = failed.into_iter().map(|(k, e)| (k, message(&e))).collect();
        unsolved(py, &failed, rows, on_error, "have no solution and are NaN")?;
        array(py, flat, &[rows, n])
    }

    /// The force polytope at q: every wrench of `components` (2 or 3 of the task
    /// components, the others zero; default the force components) the tool can exert with
    /// each joint within its tau_max, gravity and `payload` held. q of shape (N, dof) gives
    /// a list, computed in parallel.
    #[pyo3(signature = (q, components=None, *, frame="world", gravity=true, payload=0.0, payload_com=None, load=None))]
    #[allow(clippy::too_many_arguments)]
    fn force_polytope<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        components: Option<Vec<String>>,
        frame: &str,
        gravity: bool,
        payload: f64,
        payload_com: Option<[f64; 3]>,
        load: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let frame = frame_of(frame)?;
        let load = load_of(gravity, payload, payload_com, load)?;
        let text = components.map(|c| c.join(","));
        let comps = statics::input::values::polytope_components("components", &self.robot, text.as_deref())
            .map_err(error)?;
        statics::algo::capacity::effort_limits_for(&self.robot, "the force polytope needs").map_err(error)?;
        let q = Numbers::read(py, q, "q")?;
        let batch = self.batch(&q)?;
        let robot = &self.robot;
        let results = py.detach(|| polytope::compute(robot, batch.values(), &comps, frame, load));
        polytope::to_python(py, robot, results, batch.single(), &comps)
    }

    /// The tool's compliance C (joint springs and a compliant wrist device in series) about
    /// the reference point `at` (offset from the tool point in tool axes, m; the tool point
    /// when None), in `frame` axes, with the centre of compliance. A list for q (N, dof).
    #[pyo3(signature = (q, *, frame="world", at=None))]
    fn compliance<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: &str,
        at: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let frame = frame_of(frame)?;
        let point = match at {
            Some(a) => {
                let (v, _) = numbers(py, a, "at")?;
                let want = if self.robot.planar { 2 } else { 3 };
                if v.len() != want || !v.iter().all(|x| x.is_finite()) {
                    return Err(error(format!(
                        "at: {} takes {want} finite numbers ({}) in m, {} given",
                        self.robot.name,
                        if self.robot.planar { "x, y" } else { "x, y, z" },
                        v.len()
                    )));
                }
                [v[0], v[1], v.get(2).copied().unwrap_or(0.0)]
            }
            None => [0.0; 3],
        };
        let q = Numbers::read(py, q, "q")?;
        let batch = self.batch(&q)?;
        let robot = &self.robot;
        let results = py.detach(|| compliance::compute(robot, batch.values(), frame, point));
        compliance::to_python(py, results, batch.single())
    }

    /// The names of `ik`'s pose components, in order.
    #[getter]
    fn pose_components(&self) -> PyResult<Vec<&'static str>> {
        Ok(statics::input::pose::components(&self.robot)
            .map_err(error)?
            .into_iter()
            .map(|c| c.name())
            .collect())
    }

    /// The mass of a held object from K measurements: q and tau of shape (K, dof) (or one
    /// (dof,) each), least squares in torque space where J^T has no inverse or K > 1; with
    /// `com`, also its centre of mass off the tool point.
    #[pyo3(signature = (q, tau, *, com=false, pinv=false))]
    fn estimate_mass(
        &self,
        py: Python<'_>,
        q: &Bound<'_, PyAny>,
        tau: &Bound<'_, PyAny>,
        com: bool,
        pinv: bool,
    ) -> PyResult<MassEstimate> {
        let n = self.robot.dof();
        let q = Numbers::read(py, q, "q")?;
        let qs = self.batch(&q)?;
        let taus = self.per_row(py, tau, "tau", n)?;
        if taus.len() != qs.values().len() {
            return Err(error(format!(
                "q and tau: {} configurations but {} rows of efforts",
                qs.values().len() / n.max(1),
                taus.len() / n.max(1)
            )));
        }
        let measurements: Vec<Measurement> = qs
            .values()
            .chunks(n)
            .zip(taus.chunks(n))
            .map(|(q, t)| Measurement {
                q: q.to_vec(),
                tau: t.to_vec(),
            })
            .collect();
        let fit = if com { ComFit::Estimate } else { ComFit::AtTool };
        let inversion = if pinv {
            Inversion::PseudoInverse
        } else {
            Inversion::Exact
        };
        let mut ws = Workspace::new(&self.robot);
        let w = py
            .detach(|| weigh(&self.robot, &mut ws, &measurements, fit, inversion))
            .map_err(|e| error(message(&e)))?;
        for message in statics::query::warnings::weighing_warnings(&w) {
            warn(py, &message)?;
        }
        let m = self.robot.task_space.len();
        let wrenches: Vec<f64> = w
            .measurements
            .iter()
            .flat_map(|p| p.wrench.x.iter().copied())
            .collect();
        Ok(MassEstimate {
            mass: w.mass,
            mass_std_error: w.mass_std_error,
            residual_std_error: w.residual_std_error,
            com: w.com.map(|c| c.iter().map(|v| v.unwrap_or(f64::NAN)).collect()),
            wrenches: array(py, wrenches, &[w.measurements.len(), m])?.unbind(),
        })
    }
}

#[pymethods]
impl MassEstimate {
    /// Rebuilds an estimate from its fields (what pickling calls).
    #[new]
    fn new(
        mass: f64,
        mass_std_error: Option<f64>,
        residual_std_error: Option<f64>,
        com: Option<Vec<f64>>,
        wrenches: Py<PyAny>,
    ) -> MassEstimate {
        MassEstimate {
            mass,
            mass_std_error,
            residual_std_error,
            com,
            wrenches,
        }
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let py = slf.py();
        let m = slf.get();
        let args = (
            m.mass,
            m.mass_std_error,
            m.residual_std_error,
            m.com.clone(),
            m.wrenches.clone_ref(py),
        );
        Ok((slf.get_type().into_any(), args.into_pyobject(py)?.into_any()))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "MassEstimate(mass={}, mass_std_error={})",
            repr(py, self.mass),
            repr(py, self.mass_std_error)
        )
    }
}

/// The module: `robot_statics._robot_statics`, re-exported by `robot_statics`.
#[pymodule]
fn _robot_statics(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("StaticsError", py.get_type::<StaticsError>())?;
    m.add("StaticsWarning", py.get_type::<StaticsWarning>())?;
    m.add_class::<PyRobot>()?;
    m.add_class::<MassEstimate>()?;
    m.add_class::<polytope::ForcePolytope>()?;
    m.add_class::<polytope::Face>()?;
    m.add_class::<compliance::PyCompliance>()?;
    m.add_function(wrap_pyfunction!(builtin_names, m)?)?;
    m.add_function(wrap_pyfunction!(_restore_robot, m)?)?;
    Ok(())
}

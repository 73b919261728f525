//! Where a Python robot comes from and how it was changed: enough to build it again in
//! another process (pickling) and to make design variants (`Robot.with_`).

use super::error;
use nalgebra::{Isometry3, Matrix3, Matrix4, Rotation3, Translation3, UnitQuaternion, Vector3};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use statics::load::{ChainChoice, Loaded};
use statics::Robot;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// What a robot was made from: rebuilt from this, a worker needs no file (except the files
/// a wrapper or an MJCF include names).
#[derive(Clone, Debug)]
pub enum Origin {
    /// A built-in robot.
    Builtin(String),
    /// A description's text, read from `path` (which places the files it names).
    File {
        text: String,
        path: String,
        tip: Option<String>,
        root: Option<String>,
    },
    /// YAML text given in code (`from_yaml`, `from_dh`), files it names relative to `dir`.
    Yaml {
        text: String,
        source: String,
        dir: Option<String>,
        tip: Option<String>,
        root: Option<String>,
    },
}

impl Origin {
    /// The robot as its origin describes it, with the loader's warnings.
    pub fn load(&self) -> statics::Result<Loaded> {
        self.load_text(None)
    }

    /// The YAML text of this origin, for edits to DH link lengths; None for URDF and MJCF.
    fn yaml_text(&self) -> Option<(&str, &str)> {
        match self {
            Origin::Builtin(name) => statics::builtin::source(name).map(|t| (t, name.as_str())),
            Origin::File { text, path, .. } => (statics::load::Format::of(text)
                == statics::load::Format::Yaml)
                .then_some((text.as_str(), path.as_str())),
            Origin::Yaml { text, source, .. } => Some((text.as_str(), source.as_str())),
        }
    }

    /// Loads the origin, its YAML text replaced by `edited` where given.
    fn load_text(&self, edited: Option<&str>) -> statics::Result<Loaded> {
        match self {
            Origin::Builtin(name) => match edited {
                Some(text) => statics::load::yaml::parse_file(
                    text,
                    &format!("builtin:{name}"),
                    None,
                    &ChainChoice::default(),
                ),
                None => statics::builtin::load(name).map(|robot| Loaded {
                    robot,
                    warnings: Vec::new(),
                }),
            },
            Origin::File {
                text,
                path,
                tip,
                root,
            } => {
                let choice = ChainChoice {
                    tip: tip.clone(),
                    root: root.clone(),
                };
                let p = std::path::Path::new(path);
                statics::load::parse_text(edited.unwrap_or(text), path, Some(p), &choice)
            }
            Origin::Yaml {
                text,
                source,
                dir,
                tip,
                root,
            } => {
                let choice = ChainChoice {
                    tip: tip.clone(),
                    root: root.clone(),
                };
                let dir = dir.as_ref().map(PathBuf::from);
                statics::load::yaml::parse_file(edited.unwrap_or(text), source, dir.as_deref(), &choice)
            }
        }
    }

    /// Plain Python values for pickling.
    pub fn to_python<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        match self {
            Origin::Builtin(name) => {
                PyTuple::new(py, [("builtin", name.as_str()).into_pyobject(py)?.into_any()])
            }
            Origin::File {
                text,
                path,
                tip,
                root,
            } => {
                let items = ("file", text, path, tip, root).into_pyobject(py)?;
                PyTuple::new(py, [items.into_any()])
            }
            Origin::Yaml {
                text,
                source,
                dir,
                tip,
                root,
            } => {
                let items = ("yaml", text, source, dir, tip, root).into_pyobject(py)?;
                PyTuple::new(py, [items.into_any()])
            }
        }
    }

    /// The inverse of [`Origin::to_python`].
    pub fn from_python(value: &Bound<'_, PyAny>) -> PyResult<Origin> {
        let kind: String = value.get_item(0)?.extract()?;
        let s = |i: usize| -> PyResult<String> { value.get_item(i)?.extract() };
        let o = |i: usize| -> PyResult<Option<String>> { value.get_item(i)?.extract() };
        Ok(match kind.as_str() {
            "builtin" => Origin::Builtin(s(1)?),
            "file" => Origin::File {
                text: s(1)?,
                path: s(2)?,
                tip: o(3)?,
                root: o(4)?,
            },
            "yaml" => Origin::Yaml {
                text: s(1)?,
                source: s(2)?,
                dir: o(3)?,
                tip: o(4)?,
                root: o(5)?,
            },
            other => return Err(error(format!("a pickled Robot of an unknown origin '{other}'"))),
        })
    }
}

/// One joint's new value for each changed joint, by 0-based index.
type PerJoint<T> = BTreeMap<usize, T>;

/// What `with_` changed, every call's changes merged (a later value replaces an earlier one).
#[derive(Clone, Debug, Default)]
pub struct Change {
    gravity: Option<[f64; 3]>,
    base: Option<Isometry3<f64>>,
    tool: Option<Isometry3<f64>>,
    payload: Option<(f64, [f64; 3])>,
    tau_max: PerJoint<Option<f64>>,
    tau_min: PerJoint<Option<f64>>,
    limits: PerJoint<Option<(f64, f64)>>,
    stiffness: PerJoint<Option<f64>>,
    a: PerJoint<f64>,
    d: PerJoint<f64>,
}

/// The keyword arguments `with_` takes, in the order they are applied.
pub const KEYS: [&str; 11] = [
    "gravity",
    "base",
    "tool",
    "payload",
    "payload_com",
    "tau_max",
    "tau_min",
    "limits",
    "stiffness",
    "a",
    "d",
];

impl Change {
    pub fn is_empty(&self) -> bool {
        self.gravity.is_none()
            && self.base.is_none()
            && self.tool.is_none()
            && self.payload.is_none()
            && self.tau_max.is_empty()
            && self.tau_min.is_empty()
            && self.limits.is_empty()
            && self.stiffness.is_empty()
            && self.a.is_empty()
            && self.d.is_empty()
    }

    /// `self` with the changes of `kwargs` on top, each checked against `robot` (the robot
    /// as it stands, for its joints' names and kinds).
    pub fn with(&self, robot: &Robot, kwargs: &Bound<'_, PyDict>) -> PyResult<Change> {
        let mut out = self.clone();
        for (key, _) in kwargs.iter() {
            let key: String = key.extract()?;
            if !KEYS.contains(&key.as_str()) {
                return Err(error(format!(
                    "with_: '{key}' is not something with_ changes (it takes {})",
                    KEYS.join(", ")
                )));
            }
        }
        let get = |key: &str| -> PyResult<Option<Bound<'_, PyAny>>> {
            Ok(kwargs.get_item(key)?.filter(|v| !v.is_none()))
        };
        if let Some(g) = get("gravity")? {
            let g: [f64; 3] = g
                .extract()
                .map_err(|_| error("gravity: three numbers (m/s^2, world axes)"))?;
            if !g.iter().all(|v| v.is_finite()) {
                return Err(error(format!(
                    "gravity: {g:?} must be finite (m/s^2, world axes)"
                )));
            }
            out.gravity = Some(g);
        }
        for (key, slot) in [("base", &mut out.base), ("tool", &mut out.tool)] {
            if let Some(p) = get(key)? {
                *slot = Some(placement(key, &p)?);
            }
        }
        let com = match get("payload_com")? {
            Some(c) => {
                let c: [f64; 3] = c
                    .extract()
                    .map_err(|_| error("payload_com: three numbers (m, tool axes)"))?;
                if !c.iter().all(|v| v.is_finite()) {
                    return Err(error(format!("payload_com: {c:?} must be finite (m, tool axes)")));
                }
                Some(c)
            }
            None => None,
        };
        match (get("payload")?, com) {
            (Some(m), com) => {
                let m: f64 = m.extract().map_err(|_| error("payload: a mass in kg"))?;
                if !(m.is_finite() && m >= 0.0) {
                    return Err(error(format!("payload: {m} kg is not a mass (finite and >= 0)")));
                }
                out.payload = Some((m, com.unwrap_or_default()));
            }
            (None, Some(_)) => {
                return Err(error(
                    "payload_com: a centre of mass without a payload moves nothing; give payload too",
                ))
            }
            (None, None) => {}
        }
        let effort = |key: &str, v: &Bound<'_, PyAny>, j: usize| -> PyResult<Option<f64>> {
            if v.is_none() {
                return Ok(None);
            }
            let unit = robot.joints[j].kind.effort_unit();
            let x: f64 = v.extract().map_err(|_| {
                error(format!(
                    "{key}: joint {} ({}): a number in {unit}, or None",
                    j + 1,
                    robot.joints[j].name
                ))
            })?;
            Ok(Some(x))
        };
        for (key, slot) in [
            ("tau_max", &mut out.tau_max),
            ("tau_min", &mut out.tau_min),
            ("stiffness", &mut out.stiffness),
        ] {
            if let Some(v) = get(key)? {
                for (j, value) in per_joint(robot, key, &v)? {
                    slot.insert(j, effort(key, &value, j)?);
                }
            }
        }
        if let Some(v) = get("limits")? {
            for (j, value) in per_joint(robot, "limits", &v)? {
                let range = if value.is_none() {
                    None
                } else {
                    let pair: (f64, f64) = value.extract().map_err(|_| {
                        error(format!(
                            "limits: joint {} ({}): a pair (lower, upper) in rad or m, or None",
                            j + 1,
                            robot.joints[j].name
                        ))
                    })?;
                    Some(pair)
                };
                out.limits.insert(j, range);
            }
        }
        for (key, slot) in [("a", &mut out.a), ("d", &mut out.d)] {
            if let Some(v) = get(key)? {
                for (j, value) in per_joint(robot, key, &v)? {
                    let x: f64 = value.extract().map_err(|_| {
                        error(format!(
                            "{key}: joint {} ({}): a length in m",
                            j + 1,
                            robot.joints[j].name
                        ))
                    })?;
                    slot.insert(j, x);
                }
            }
        }
        Ok(out)
    }

    /// The robot `origin` makes, with these changes, checked as a loaded robot is.
    pub fn build(&self, origin: &Origin) -> PyResult<Loaded> {
        let edited = self.edited_text(origin)?;
        let mut loaded = origin.load_text(edited.as_deref()).map_err(error)?;
        let robot = &mut loaded.robot;
        let name = robot.name.clone();
        let at = |key: &str, j: usize, robot: &Robot, message: String| {
            error(format!(
                "{name}: {key}: joint {} ({}): {message}",
                j + 1,
                robot.joints[j].name
            ))
        };
        if let Some(g) = self.gravity {
            robot.gravity = Vector3::from(g);
        }
        if let Some(b) = self.base {
            robot.base = b;
        }
        if let Some(t) = self.tool {
            robot.tool *= t;
        }
        if let Some((m, com)) = self.payload {
            let point = robot.tool.transform_point(&nalgebra::Point3::from(com)).coords;
            if let Some(last) = robot.chain_mut().last_mut() {
                let total = last.mass + m;
                if total > 0.0 {
                    last.com = (last.com * last.mass + point * m) / total;
                }
                last.mass = total;
            }
        }
        for (&j, &v) in &self.tau_max {
            robot.joints[j].tau_max = v;
        }
        for (&j, &v) in &self.tau_min {
            robot.joints[j].tau_min = v;
        }
        for (&j, &v) in &self.stiffness {
            robot.joints[j].drive.stiffness = v;
            if let Some(problem) = robot.joints[j].drive.problem() {
                return Err(at("stiffness", j, robot, problem));
            }
        }
        for (&j, &v) in &self.limits {
            robot.joints[j].limits = v;
        }
        robot.planar = robot.is_planar();
        robot.validate(&name).map_err(error)?;
        if let Some(home) = &robot.home {
            if !robot.within_limits(home) {
                return Err(error(format!(
                    "{name}: limits: the robot's home configuration is outside the new limits"
                )));
            }
        }
        Ok(loaded)
    }

    /// The origin's YAML with the DH link lengths changed, where any are.
    fn edited_text(&self, origin: &Origin) -> PyResult<Option<String>> {
        if self.a.is_empty() && self.d.is_empty() {
            return Ok(None);
        }
        let Some((text, source)) = origin.yaml_text() else {
            return Err(error(
                "a and d: link lengths change robots described by a DH or planar table; this one comes from a URDF or MJCF model (change its file instead)",
            ));
        };
        let mut doc: serde_yaml::Value =
            serde_yaml::from_str(text).map_err(|e| error(format!("{source}: {e}")))?;
        let Some(joints) = doc.get_mut("joints").and_then(|j| j.as_sequence_mut()) else {
            return Err(error(format!(
                "a and d: {source} wraps a URDF or MJCF model: its link lengths are the model's"
            )));
        };
        for (key, values) in [("a", &self.a), ("d", &self.d)] {
            for (&j, &v) in values {
                let Some(entry) = joints.get_mut(j).and_then(|e| e.as_mapping_mut()) else {
                    return Err(error(format!(
                        "{key}: joint {} is not in {source}'s table",
                        j + 1
                    )));
                };
                entry.insert(key.into(), v.into());
            }
        }
        serde_yaml::to_string(&doc).map(Some).map_err(error)
    }

    /// Plain Python values (a dict of `with_`'s keywords, joints 1-based) for pickling.
    pub fn to_python<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        if let Some(g) = self.gravity {
            d.set_item("gravity", g.to_vec())?;
        }
        for (key, p) in [("base", &self.base), ("tool", &self.tool)] {
            if let Some(p) = p {
                let m = p.to_homogeneous();
                let rows: Vec<Vec<f64>> = (0..4).map(|r| (0..4).map(|c| m[(r, c)]).collect()).collect();
                d.set_item(key, rows)?;
            }
        }
        if let Some((m, com)) = self.payload {
            d.set_item("payload", m)?;
            d.set_item("payload_com", com.to_vec())?;
        }
        fn joints<'py, T: IntoPyObject<'py> + Clone>(
            py: Python<'py>,
            map: &PerJoint<T>,
        ) -> PyResult<Bound<'py, PyDict>> {
            let out = PyDict::new(py);
            for (j, v) in map {
                out.set_item(j + 1, v.clone())?;
            }
            Ok(out)
        }
        for (key, map) in [
            ("tau_max", &self.tau_max),
            ("tau_min", &self.tau_min),
            ("stiffness", &self.stiffness),
        ] {
            if !map.is_empty() {
                d.set_item(key, joints(py, map)?)?;
            }
        }
        if !self.limits.is_empty() {
            d.set_item("limits", joints(py, &self.limits)?)?;
        }
        for (key, map) in [("a", &self.a), ("d", &self.d)] {
            if !map.is_empty() {
                d.set_item(key, joints(py, map)?)?;
            }
        }
        Ok(d)
    }
}

/// A per-joint argument: a sequence of one value per joint, or a mapping from joint names or
/// 1-based joint numbers to values (those joints only). Returns (0-based index, value).
fn per_joint<'py>(
    robot: &Robot,
    key: &str,
    value: &Bound<'py, PyAny>,
) -> PyResult<Vec<(usize, Bound<'py, PyAny>)>> {
    let n = robot.dof();
    if let Ok(map) = value.cast::<PyDict>() {
        let mut out = Vec::new();
        for (k, v) in map.iter() {
            let j = if let Ok(name) = k.extract::<String>() {
                robot.joints.iter().position(|j| j.name == name).ok_or_else(|| {
                    let names: Vec<&str> = robot.joints.iter().map(|j| j.name.as_str()).collect();
                    error(format!(
                        "{key}: {} has no joint '{name}' (its joints: {})",
                        robot.name,
                        names.join(", ")
                    ))
                })?
            } else {
                let i: i64 = k.extract().map_err(|_| {
                    error(format!(
                        "{key}: a mapping's keys are joint names or numbers 1..{n}"
                    ))
                })?;
                if !(1..=n as i64).contains(&i) {
                    return Err(error(format!(
                        "{key}: joint {i} is not one of {}'s joints 1..{n}",
                        robot.name
                    )));
                }
                (i - 1) as usize
            };
            out.push((j, v));
        }
        return Ok(out);
    }
    let items: Vec<Bound<'py, PyAny>> = if value.hasattr("tolist")? {
        value.call_method0("tolist")?.extract()?
    } else {
        value.extract().map_err(|_| {
            error(format!(
                "{key}: one value per joint ({n}), or a mapping from joint names or numbers to values"
            ))
        })?
    };
    if items.len() != n {
        return Err(error(format!(
            "{key}: {} has {n} joints, {} values given (a mapping changes some joints only)",
            robot.name,
            items.len()
        )));
    }
    Ok(items.into_iter().enumerate().collect())
}

/// A placement from a 4x4 homogeneous transform or a mapping {xyz, rpy} (m, rad; R =
/// Rz(yaw) Ry(pitch) Rx(roll)), checked rigid.
fn placement(key: &str, value: &Bound<'_, PyAny>) -> PyResult<Isometry3<f64>> {
    if let Ok(map) = value.cast::<PyDict>() {
        for (k, _) in map.iter() {
            let k: String = k.extract()?;
            if k != "xyz" && k != "rpy" {
                return Err(error(format!("{key}: '{k}' is neither xyz nor rpy")));
            }
        }
        let three = |name: &str| -> PyResult<[f64; 3]> {
            match map.get_item(name)? {
                Some(v) => v
                    .extract()
                    .map_err(|_| error(format!("{key}.{name}: three numbers"))),
                None => Ok([0.0; 3]),
            }
        };
        let (xyz, rpy) = (three("xyz")?, three("rpy")?);
        if !xyz.iter().chain(&rpy).all(|v| v.is_finite()) {
            return Err(error(format!(
                "{key}: xyz {xyz:?} and rpy {rpy:?} must be finite"
            )));
        }
        return Ok(Isometry3::from_parts(
            Translation3::new(xyz[0], xyz[1], xyz[2]),
            UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
        ));
    }
    let rows: Vec<Vec<f64>> = if value.hasattr("tolist")? {
        value.call_method0("tolist")?.extract()
    } else {
        value.extract()
    }
    .map_err(|_| {
        error(format!(
            "{key}: a 4x4 homogeneous transform, or a mapping {{xyz, rpy}} (m, rad)"
        ))
    })?;
    if rows.len() != 4 || rows.iter().any(|r| r.len() != 4) || !rows.iter().flatten().all(|v| v.is_finite()) {
        return Err(error(format!(
            "{key}: a 4x4 homogeneous transform of finite numbers"
        )));
    }
    let m = Matrix4::from_fn(|r, c| rows[r][c]);
    let r: Matrix3<f64> = m.fixed_view::<3, 3>(0, 0).into_owned();
    let rigid =
        (r.transpose() * r - Matrix3::identity()).abs().max() < 1e-9 && (r.determinant() - 1.0).abs() < 1e-9;
    let last = [m[(3, 0)], m[(3, 1)], m[(3, 2)], m[(3, 3)]] == [0.0, 0.0, 0.0, 1.0];
    if !rigid || !last {
        return Err(error(format!(
            "{key}: not a rigid transform (its rotation must be orthonormal with determinant 1 to 1e-9, its last row 0 0 0 1)"
        )));
    }
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    Ok(Isometry3::from_parts(
        Translation3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]),
        rotation,
    ))
}

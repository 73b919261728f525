//! The checked conversion of a robot file into the kinematic model: conventions, keys,
//! finite values, the task space, the home pose, the sensor.

use super::schema::*;
use crate::error::{Error, Result};
use crate::model::transform::{placement, rot_x, rot_z, trans_x, trans_z};
use crate::model::{unit_axis, AngleUnit, Component, Joint, JointKind, Robot, TaskSpace};

/// An angle written in `unit`, in radians.
pub(super) fn angle(unit: AngleUnit, v: f64) -> f64 {
    unit.joint_to_internal(JointKind::Revolute, v)
}
use nalgebra::{Isometry3, Vector3};

/// Puts the sensor `file` on `robot`, `flange` being the flange in the last joint's moving
/// frame; the end-effector's mass joins the last link's, since the arm carries it.
pub(super) fn attach_sensor(
    robot: &mut Robot,
    file: &SensorFile,
    flange: Isometry3<f64>,
    unit: AngleUnit,
) -> std::result::Result<(), String> {
    let (mass, com) = file.load.as_ref().map_or((0.0, [0.0; 3]), |l| (l.mass, l.com));
    let mut numbers = file.xyz.iter().chain(&file.rpy).chain(&com).chain([&mass]);
    if !numbers.all(|v| v.is_finite()) || mass < 0.0 {
        return Err("sensor: xyz, rpy, load.mass and load.com must be finite, and the mass >= 0".into());
    }
    let n = robot.task_space.len();
    let bias = file.bias.clone().unwrap_or_else(|| vec![0.0; n]);
    if bias.len() != n || !bias.iter().all(|v| v.is_finite()) {
        return Err(format!(
            "sensor.bias: {n} finite numbers, one per task component ({}), {} given",
            robot.task_space.wrench_names(),
            bias.len()
        ));
    }
    let placement = flange * placement(file.xyz, file.rpy.map(|v| angle(unit, v)));
    let com = Vector3::from(com);
    if let Some(last) = robot.chain_mut().last_mut() {
        let c = placement.transform_point(&nalgebra::Point3::from(com)).coords;
        let total = last.mass + mass;
        if total > 0.0 {
            last.com = (last.com * last.mass + c * mass) / total;
        }
        last.mass = total;
    }
    robot.sensor = Some(crate::model::Sensor {
        placement,
        mass,
        com,
        bias,
    });
    Ok(())
}

/// Puts the compliant device `file` on `robot`, `flange` being the flange in the last
/// joint's moving frame.
pub(super) fn attach_rcc(
    robot: &mut Robot,
    file: &RccFile,
    flange: Isometry3<f64>,
    unit: AngleUnit,
) -> std::result::Result<(), String> {
    if robot.planar {
        return Err(format!(
            "rcc: {} is planar; a compliant wrist device needs a spatial arm (its lateral, axial and cocking \
             directions leave the plane)",
            robot.name
        ));
    }
    if !file
        .xyz
        .iter()
        .chain(&file.rpy)
        .chain([&file.centre])
        .all(|v| v.is_finite())
    {
        return Err("rcc: xyz, rpy and centre must be finite".into());
    }
    let mut diagonal = [0.0; 6];
    for (key, value, slots) in [
        ("lateral", file.lateral, &[0, 1][..]),
        ("axial", file.axial, &[2][..]),
        ("cocking", file.cocking, &[3, 4][..]),
        ("torsional", file.torsional, &[5][..]),
    ] {
        let Some(k) = value else { continue };
        if !(k.is_finite() && k > 0.0) {
            let unit = if key == "lateral" || key == "axial" {
                "N/m"
            } else {
                "N m/rad"
            };
            return Err(format!(
                "rcc.{key}: {k} is not a stiffness (a finite number > 0, {unit}); leave it out for a rigid direction"
            ));
        }
        for &i in slots {
            diagonal[i] = 1.0 / k;
        }
    }
    robot.rcc = Some(crate::model::Rcc {
        plate: flange * placement(file.xyz, file.rpy.map(|v| angle(unit, v))),
        centre: file.centre,
        diagonal,
    });
    Ok(())
}

/// The file's `base` and `tool` placements (rpy in the file's angle unit), each checked finite.
pub(super) fn base_and_tool(
    base: &Option<PlacementFile>,
    tool: &Option<PlacementFile>,
    unit: AngleUnit,
) -> std::result::Result<[Option<Isometry3<f64>>; 2], String> {
    let checked = |key: &str, p: &Option<PlacementFile>| match p {
        Some(p) if !p.xyz.iter().chain(&p.rpy).all(|v| v.is_finite()) => Err(format!(
            "{key}: xyz {:?} and rpy {:?} must be finite",
            p.xyz, p.rpy
        )),
        Some(p) => Ok(Some(placement(p.xyz, p.rpy.map(|v| angle(unit, v))))),
        None => Ok(None),
    };
    Ok([checked("base", base)?, checked("tool", tool)?])
}

impl Convention {
    fn name(self) -> &'static str {
        match self {
            Convention::Dh => "dh",
            Convention::Mdh => "mdh",
            Convention::Planar => "planar",
        }
    }
}

pub(super) fn build(mut file: RobotFile, source_name: &str) -> Result<Robot> {
    let name = file.name.take().ok_or_else(|| Error::Parse {
        location: format!("{source_name}:1:1"),
        message: "missing field `name`: a chain of joints needs a `name` (a `urdf:` or `mjcf:` wrapper may leave it \
                  out to take its model's)"
            .into(),
    })?;
    let model_err = |message: String| Error::Model {
        source_name: source_name.to_string(),
        message,
    };
    let Some(convention) = file.convention else {
        return Err(model_err(
            "missing `convention` (dh, mdh or planar), or `urdf:` or `mjcf:` naming a model file to wrap"
                .into(),
        ));
    };
    if file.joint_properties.is_some() {
        return Err(model_err(
            "`joint_properties` belongs to a URDF or MJCF wrapper (with `urdf:` or `mjcf:`); a DH table gives each joint's drive in its entry".into(),
        ));
    }
    let Some(joint_files) = &file.joints else {
        return Err(model_err(
            "missing `joints`, the list of the robot's joints".into(),
        ));
    };
    let unit = file.unit();
    let mut joints = Vec::with_capacity(joint_files.len());
    // The fixed transform after the previous joint's motion, carried into the next placement.
    let mut pending = Isometry3::identity();
    for (i, jf) in joint_files.iter().enumerate() {
        let name = jf.name.clone().unwrap_or_else(|| format!("j{}", i + 1));
        let at = format!("joints[{i}] ({name})");
        let kind = match jf.kind {
            KindFile::Revolute => JointKind::Revolute,
            KindFile::Prismatic => JointKind::Prismatic,
        };
        check_keys(convention, jf).map_err(|m| model_err(format!("{at}: {m}")))?;
        check_finite(jf).map_err(|m| model_err(format!("{at}: {m}")))?;
        let (before, axis, after) = motion_parts(convention, kind, jf, unit);
        let limits = jf
            .limits
            .map(|[lo, hi]| (unit.joint_to_internal(kind, lo), unit.joint_to_internal(kind, hi)));
        let com_link = nalgebra::Point3::from(Vector3::from(jf.com));
        let axis = unit_axis(axis).ok_or_else(|| model_err(format!("{at}: zero-length axis")))?;
        let drive = jf.drive(&at).map_err(model_err)?;
        joints.push(Joint {
            name,
            kind,
            placement: pending * before,
            axis,
            mass: jf.mass,
            com: after.transform_point(&com_link).coords,
            limits,
            tau_max: jf.tau_max,
            tau_min: jf.tau_min,
            drive,
        });
        pending = after;
    }
    let [base, tool] = base_and_tool(&file.base, &file.tool, unit).map_err(model_err)?;
    let base = base.unwrap_or_else(Isometry3::identity);
    // The flange: the last link's frame (DH frame n), before any tool offset.
    let flange = pending;
    let tool = pending * tool.unwrap_or_else(Isometry3::identity);
    let task_space = match &file.task_space {
        Some(names) => parse_task_space(names).map_err(|m| model_err(format!("task_space: {m}")))?,
        None => TaskSpace::full(),
    };
    let mut robot = Robot {
        name,
        convention: convention.name().to_string(),
        description: file.description,
        joints,
        base,
        tool,
        gravity: Vector3::from(file.gravity.unwrap_or([0.0, 0.0, -9.81])),
        gravity_default: file.gravity.is_none(),
        task_space,
        planar: false,
        chain_ends: None,
        sensor: None,
        rcc: None,
        coupling: None,
        home: None,
    };
    if file.task_space.is_none() {
        robot.task_space = default_task_space(&robot, convention == Convention::Planar);
    }
    robot.planar = robot.is_planar();
    robot.home = home(&robot, file.home.as_deref(), unit).map_err(model_err)?;
    if let Some(sensor) = &file.sensor {
        attach_sensor(&mut robot, sensor, flange, unit).map_err(model_err)?;
    }
    if let Some(rcc) = &file.rcc {
        attach_rcc(&mut robot, rcc, flange, unit).map_err(model_err)?;
    }
    Ok(robot)
}

/// `home` (the file's angle unit for revolute joints, metres otherwise) in internal units,
/// checked: one finite value per joint, within the limits.
pub(super) fn home(
    robot: &Robot,
    values: Option<&[f64]>,
    unit: AngleUnit,
) -> std::result::Result<Option<Vec<f64>>, String> {
    let Some(values) = values else { return Ok(None) };
    if values.len() != robot.dof() || !values.iter().all(|v| v.is_finite()) {
        return Err(format!(
            "home: {} finite values needed (one per joint), {} given",
            robot.dof(),
            values.len()
        ));
    }
    let q = unit.to_internal(robot, values);
    if let Some((i, _, _)) = robot.outside_limits(&q).first() {
        return Err(format!(
            "home: joint {} ({}) is outside its limits",
            i + 1,
            robot.joints[*i].name
        ));
    }
    Ok(Some(q))
}

/// A joint's fixed part before its motion, its motion axis, and its fixed part after it,
/// in the file's convention, its angles written in `unit`.
pub(super) fn motion_parts(
    convention: Convention,
    kind: JointKind,
    jf: &JointFile,
    unit: AngleUnit,
) -> (Isometry3<f64>, Vector3<f64>, Isometry3<f64>) {
    let a = jf.a.unwrap_or(0.0);
    let alpha = angle(unit, jf.alpha.unwrap_or(0.0));
    let d = jf.d.unwrap_or(0.0);
    let theta = angle(unit, jf.theta.unwrap_or(0.0));
    let offset = jf.offset.unwrap_or(0.0);
    let (offset_rot, offset_len) = match kind {
        JointKind::Revolute => (angle(unit, offset), 0.0),
        JointKind::Prismatic => (0.0, offset),
    };
    // (fixed part before the motion, motion axis, fixed part after it)
    match (convention, kind) {
        (Convention::Dh, JointKind::Revolute) => (
            rot_z(offset_rot),
            Vector3::z(),
            trans_z(d) * trans_x(a) * rot_x(alpha),
        ),
        (Convention::Dh, JointKind::Prismatic) => (
            rot_z(theta) * trans_z(offset_len),
            Vector3::z(),
            trans_x(a) * rot_x(alpha),
        ),
        (Convention::Mdh, JointKind::Revolute) => (
            rot_x(alpha) * trans_x(a) * rot_z(offset_rot) * trans_z(d),
            Vector3::z(),
            Isometry3::identity(),
        ),
        (Convention::Mdh, JointKind::Prismatic) => (
            rot_x(alpha) * trans_x(a) * rot_z(theta) * trans_z(offset_len),
            Vector3::z(),
            Isometry3::identity(),
        ),
        (Convention::Planar, JointKind::Revolute) => (rot_z(offset_rot), Vector3::z(), trans_x(a)),
        (Convention::Planar, JointKind::Prismatic) => (
            rot_z(theta) * trans_x(offset_len),
            Vector3::x(),
            Isometry3::identity(),
        ),
    }
}

/// A key that the convention gives no meaning for this joint type is refused, because a
/// silently ignored `theta` on a revolute joint is a wrong robot.
pub(super) fn check_keys(conv: Convention, jf: &JointFile) -> std::result::Result<(), String> {
    let given = |v: Option<f64>| v.is_some();
    let forbidden: &[(&str, bool, &str)] = match (conv, jf.kind) {
        (Convention::Dh | Convention::Mdh, KindFile::Revolute) => &[(
            "theta",
            given(jf.theta),
            "theta is the joint variable of a revolute joint; a fixed angle goes in `offset`",
        )],
        (Convention::Dh | Convention::Mdh, KindFile::Prismatic) => &[(
            "d",
            given(jf.d),
            "d is the joint variable of a prismatic joint; a fixed length goes in `offset`",
        )],
        (Convention::Planar, KindFile::Revolute) => &[
            ("alpha", given(jf.alpha), "planar joints all rotate about z"),
            ("d", given(jf.d), "planar arms have no d"),
            (
                "theta",
                given(jf.theta),
                "theta is the joint variable of a revolute joint; a fixed angle goes in `offset`",
            ),
        ],
        (Convention::Planar, KindFile::Prismatic) => &[
            (
                "alpha",
                given(jf.alpha),
                "planar joints all move in the x-y plane",
            ),
            ("d", given(jf.d), "planar arms have no d"),
            (
                "a",
                given(jf.a),
                "a planar prismatic joint's length is q + offset; a fixed length goes in `offset`",
            ),
        ],
    };
    for (key, present, why) in forbidden {
        if *present {
            return Err(format!("`{key}` is not allowed here: {why}"));
        }
    }
    Ok(())
}

/// Every number in a joint must be finite; named here with the file's own key.
pub(super) fn check_finite(jf: &JointFile) -> std::result::Result<(), String> {
    let scalars = [
        ("a", jf.a),
        ("alpha", jf.alpha),
        ("d", jf.d),
        ("theta", jf.theta),
        ("offset", jf.offset),
    ];
    for (key, v) in scalars {
        if let Some(v) = v.filter(|v| !v.is_finite()) {
            return Err(format!("{key} {v} is not a finite number"));
        }
    }
    if !jf.mass.is_finite() || jf.mass < 0.0 {
        return Err(format!("mass {} must be a finite number >= 0", jf.mass));
    }
    if !jf.com.iter().all(|v| v.is_finite()) {
        return Err(format!("com {:?} is not finite", jf.com));
    }
    if let Some([lo, hi]) = jf.limits {
        if !lo.is_finite() || !hi.is_finite() || lo > hi {
            return Err(format!("limits [{lo}, {hi}] must be finite with lower <= upper"));
        }
    }
    if let Some(t) = jf.tau_max.filter(|t| !t.is_finite() || *t <= 0.0) {
        return Err(format!("tau_max {t} must be a finite number > 0"));
    }
    Ok(())
}

pub(super) fn parse_task_space(names: &[String]) -> std::result::Result<TaskSpace, String> {
    let mut comps = Vec::with_capacity(names.len());
    for n in names {
        let c = Component::from_name(n)
            .ok_or_else(|| format!("unknown component '{n}' (valid: x, y, z, rx, ry, rz)"))?;
        comps.push(c);
    }
    TaskSpace::new(&comps).ok_or_else(|| "must list at least one component, each at most once".to_string())
}

/// Without a `task_space`, a planar-convention arm, and one of any convention whose joints all
/// move in the x-y plane, acts in the plane's components, at most one per joint: x, y and the
/// tool angle with three or more joints, the position with fewer; other arms act in all six.
pub(super) fn default_task_space(robot: &Robot, planar_convention: bool) -> TaskSpace {
    if planar_convention || robot.moves_in_plane() {
        TaskSpace::planar(robot.dof())
    } else {
        TaskSpace::full()
    }
}

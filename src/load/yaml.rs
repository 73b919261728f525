//! The YAML robot description: a serde mirror of the file (the only module that touches
//! serde_yaml) and its validating conversion into the kinematic model.
//!
//! Conventions, with q the joint variable (angles in degrees in the file):
//! - `dh` (standard, Spong/Corke): link frame i = Rz(theta) Tz(d) Tx(a) Rx(alpha) after frame i-1;
//!   revolute theta = q + offset, prismatic d = q + offset.
//! - `mdh` (modified, Craig): Rx(alpha) Tx(a) Rz(theta) Tz(d), same joint variables.
//! - `planar`: revolute Rz(q + offset) Tx(a); prismatic Rz(theta) Tx(q + offset).
//!
//! `com` is given in the link frame (after the joint's full transform); the model wants it
//! in the joint's moving frame, so the fixed part after the motion is applied to it here.

use super::{ChainChoice, Loaded};
use crate::error::{Error, Result};
use crate::model::transform::{placement, rot_x, rot_z, trans_x, trans_z};
use crate::model::{unit_axis, Component, Joint, JointKind, Robot, TaskSpace};
use nalgebra::{Isometry3, Vector3};
use serde::Deserialize;
use std::path::Path;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotFile {
    name: String,
    #[serde(default)]
    description: Option<String>,
    #[serde(default)]
    convention: Option<Convention>,
    /// A URDF file (relative to this file) that holds the chain instead of `joints`.
    #[serde(default)]
    urdf: Option<String>,
    #[serde(default)]
    tip: Option<String>,
    #[serde(default)]
    root: Option<String>,
    #[serde(default)]
    gravity: Option<[f64; 3]>,
    #[serde(default)]
    base: Option<PlacementFile>,
    #[serde(default)]
    tool: Option<PlacementFile>,
    #[serde(default)]
    task_space: Option<Vec<String>>,
    /// The configuration inverse kinematics prefers without a seed (degrees, metres).
    #[serde(default)]
    home: Option<Vec<f64>>,
    #[serde(default)]
    joints: Option<Vec<JointFile>>,
    /// A wrist force/torque sensor.
    #[serde(default)]
    sensor: Option<SensorFile>,
    /// A wrapped URDF's joints' drives, by joint name.
    #[serde(default)]
    joint_properties: Option<std::collections::BTreeMap<String, JointProperties>>,
}

/// `sensor: {xyz, rpy, load: {mass, com}, bias}`: the sensor frame relative to the flange
/// (rpy in degrees), the end-effector beyond it, and the reading with nothing on it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SensorFile {
    #[serde(default)]
    xyz: [f64; 3],
    #[serde(default)]
    rpy: [f64; 3],
    #[serde(default)]
    load: Option<SensorLoadFile>,
    #[serde(default)]
    bias: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SensorLoadFile {
    mass: f64,
    #[serde(default)]
    com: [f64; 3],
}

/// Puts the sensor `file` on `robot`, `flange` being the flange in the last joint's moving
/// frame; the end-effector's mass joins the last link's, since the arm carries it.
fn attach_sensor(
    robot: &mut Robot,
    file: &SensorFile,
    flange: Isometry3<f64>,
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
    let placement = flange * placement(file.xyz, file.rpy.map(f64::to_radians));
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

/// What a URDF does not say about a joint: its drive.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct JointProperties {
    #[serde(default)]
    gear_ratio: Option<f64>,
    #[serde(default)]
    torque_constant: Option<f64>,
    #[serde(default)]
    efficiency: Option<f64>,
    #[serde(default)]
    friction: Option<f64>,
    #[serde(default)]
    stiffness: Option<f64>,
}

impl JointProperties {
    /// The drive from the written fields (defaults: direct drive, no torque constant,
    /// lossless, no friction, rigid), or why they cannot be one.
    fn drive(&self, at: &str) -> std::result::Result<crate::model::Drive, String> {
        let d = crate::model::Drive {
            gear_ratio: self.gear_ratio.unwrap_or(1.0),
            torque_constant: self.torque_constant,
            efficiency: self.efficiency.unwrap_or(1.0),
            friction: self.friction.unwrap_or(0.0),
            stiffness: self.stiffness,
        };
        match d.problem() {
            Some(p) => Err(format!("{at}: {p}")),
            None => Ok(d),
        }
    }
}

#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
enum Convention {
    Dh,
    Mdh,
    Planar,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PlacementFile {
    #[serde(default)]
    xyz: [f64; 3],
    /// Degrees.
    #[serde(default)]
    rpy: [f64; 3],
}

#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
enum KindFile {
    Revolute,
    Prismatic,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct JointFile {
    #[serde(default)]
    name: Option<String>,
    #[serde(rename = "type")]
    kind: KindFile,
    a: Option<f64>,
    alpha: Option<f64>,
    d: Option<f64>,
    theta: Option<f64>,
    offset: Option<f64>,
    #[serde(default)]
    mass: f64,
    #[serde(default)]
    com: [f64; 3],
    #[serde(default)]
    limits: Option<[f64; 2]>,
    #[serde(default)]
    tau_max: Option<f64>,
    // The drive (section 6.4.1), all optional.
    #[serde(default)]
    gear_ratio: Option<f64>,
    #[serde(default)]
    torque_constant: Option<f64>,
    #[serde(default)]
    efficiency: Option<f64>,
    #[serde(default)]
    friction: Option<f64>,
    #[serde(default)]
    stiffness: Option<f64>,
}

impl JointFile {
    fn drive(&self, at: &str) -> std::result::Result<crate::model::Drive, String> {
        JointProperties {
            gear_ratio: self.gear_ratio,
            torque_constant: self.torque_constant,
            efficiency: self.efficiency,
            friction: self.friction,
            stiffness: self.stiffness,
        }
        .drive(at)
    }
}

/// Parses and validates a YAML robot description. `source_name` (a path or `builtin:NAME`)
/// prefixes every message; syntax, type and unknown-key errors carry `line:column`.
pub fn parse(text: &str, source_name: &str) -> Result<Robot> {
    parse_file(text, source_name, None, &ChainChoice::default()).map(|l| l.robot)
}

/// Any YAML document into a serde type, with the loader's checks and error positions
/// (`file:line:column`): for other YAML files of the project, such as query specs.
pub fn deserialize<T: serde::de::DeserializeOwned>(text: &str, source_name: &str) -> Result<T> {
    check_nesting(text, source_name)?;
    if is_blank(text) {
        return Err(Error::Parse {
            location: source_name.to_string(),
            message: "the file is empty".into(),
        });
    }
    serde_yaml::from_str(text).map_err(|e| parse_error(&e, text, source_name))
}

/// Parses a YAML description read from a file in `dir`: a chain of joints, or a wrapper
/// around a URDF (`urdf:` relative to `dir`) that adds gravity, a task space and the tip.
/// `choice` (from the command line) overrides the wrapper's `tip` and `root`.
pub fn parse_file(text: &str, source_name: &str, dir: Option<&Path>, choice: &ChainChoice) -> Result<Loaded> {
    check_nesting(text, source_name)?;
    let file: RobotFile = serde_yaml::from_str(text).map_err(|e| {
        // A file of nothing but comments and blanks reads as null: say that, not "missing field".
        if is_blank(text) {
            return Error::Parse {
                location: source_name.to_string(),
                message: "the file is empty: a robot needs at least `name`, `convention` and `joints`".into(),
            };
        }
        parse_error(&e, text, source_name)
    })?;
    let model_err = |message: String| Error::Model {
        source_name: source_name.to_string(),
        message,
    };
    if file.urdf.is_some() {
        return wrap_urdf(file, source_name, dir, choice);
    }
    if file.tip.is_some() || file.root.is_some() {
        return Err(model_err(
            "`tip` and `root` belong to a URDF wrapper (with `urdf:`)".into(),
        ));
    }
    super::refuse_choice(choice, source_name)?;
    let warnings = radian_looking_angles(&file, source_name);
    let robot = build(file, source_name)?;
    robot.validate(source_name)?;
    Ok(Loaded { robot, warnings })
}

/// Angles of a DH or MDH table that look like radians (within 1e-3 of pi/2, pi, 3 pi/2
/// or 2 pi): the file's angles are degrees, so 1.5708 is a twist of 1.57 degrees.
fn radian_looking_angles(file: &RobotFile, source_name: &str) -> Vec<String> {
    if !matches!(file.convention, Some(Convention::Dh | Convention::Mdh)) {
        return Vec::new();
    }
    let mut out = Vec::new();
    for (i, jf) in file.joints.iter().flatten().enumerate() {
        for (key, value) in [("alpha", jf.alpha), ("theta", jf.theta), ("offset", jf.offset)] {
            let Some(v) = value else { continue };
            if let Some(k) =
                (1..=4).find(|k| (v.abs() - f64::from(*k) * std::f64::consts::FRAC_PI_2).abs() < 1e-3)
            {
                let name = jf.name.clone().unwrap_or_else(|| format!("j{}", i + 1));
                out.push(format!(
                    "{source_name}: joints[{i}] ({name}): {key} {v} looks like radians ({k} pi/2); the file's angles \
                     are degrees, so it is read as {v} deg (write {} for {k} pi/2)",
                    crate::sweep::tidy(v.signum() * 90.0 * f64::from(k))
                ));
            }
        }
    }
    out
}

/// A URDF wrapped in YAML: the URDF's chain, with the wrapper's name, gravity, task space,
/// base pose and tool offset.
fn wrap_urdf(file: RobotFile, source_name: &str, dir: Option<&Path>, choice: &ChainChoice) -> Result<Loaded> {
    let model_err = |message: String| Error::Model {
        source_name: source_name.to_string(),
        message,
    };
    if file.convention.is_some() || file.joints.is_some() {
        return Err(model_err(
            "a URDF wrapper takes no `convention` or `joints`: the URDF holds the chain".into(),
        ));
    }
    let Some(dir) = dir else {
        return Err(model_err("a built-in robot cannot wrap a URDF file".into()));
    };
    let rel = file.urdf.as_deref().unwrap_or_default();
    let path = dir.join(rel);
    let text = super::read_text(&path)?;
    let format = super::Format::of(&text);
    if format != super::Format::Urdf {
        return Err(format.refusal(&path.display().to_string()));
    }
    let merged = ChainChoice {
        tip: choice.tip.clone().or(file.tip.clone()),
        root: choice.root.clone().or(file.root.clone()),
    };
    let mut loaded = super::urdf::parse(&text, &path.display().to_string(), &merged)?;
    let robot = &mut loaded.robot;
    robot.name = file.name;
    robot.description = file.description;
    if let Some(g) = file.gravity {
        robot.gravity = Vector3::from(g);
    }
    if let Some(names) = &file.task_space {
        robot.task_space = parse_task_space(names).map_err(|m| model_err(format!("task_space: {m}")))?;
    }
    robot.home = home(robot, file.home.as_deref()).map_err(model_err)?;
    if let Some(sensor) = &file.sensor {
        // The flange of a URDF chain is the last movable joint's child link frame.
        attach_sensor(robot, sensor, Isometry3::identity()).map_err(model_err)?;
    }
    for (name, p) in file.joint_properties.iter().flatten() {
        let Some(joint) = robot.joints.iter_mut().find(|j| &j.name == name) else {
            let names: Vec<&str> = robot.joints.iter().map(|j| j.name.as_str()).collect();
            return Err(model_err(format!(
                "joint_properties: no joint '{name}' on the chain (its joints: {})",
                crate::error::name_list(&names)
            )));
        };
        let at = format!("joint_properties.{name}");
        joint.drive = p.drive(&at).map_err(model_err)?;
    }
    for (key, p) in [("base", &file.base), ("tool", &file.tool)] {
        if let Some(p) = p {
            if !p.xyz.iter().chain(&p.rpy).all(|v| v.is_finite()) {
                return Err(model_err(format!(
                    "{key}: xyz {:?} and rpy {:?} must be finite",
                    p.xyz, p.rpy
                )));
            }
        }
    }
    let deg = |p: &PlacementFile| placement(p.xyz, p.rpy.map(f64::to_radians));
    if let Some(b) = &file.base {
        robot.base = deg(b);
    }
    if let Some(t) = &file.tool {
        robot.tool *= deg(t);
    }
    // A chain in a plane with a planar task space is a planar arm: poses take phi.
    robot.planar = robot.is_planar();
    robot.validate(source_name)?;
    Ok(loaded)
}

/// Every `` `...` `` and `"..."` quotation in `message` cut to 24 characters, control
/// characters escaped, so that an error never echoes a line of someone's file.
fn excerpts_shortened(message: &str) -> String {
    let mut out = String::new();
    let mut rest = message;
    while let Some(start) = rest.find(['`', '"']) {
        let quote = rest[start..].chars().next().unwrap_or('"');
        let Some(len) = rest[start + 1..].find(quote) else {
            break;
        };
        let inner = &rest[start + 1..start + 1 + len];
        out.push_str(&rest[..start]);
        out.push(quote);
        let mut shown: String = inner.chars().take(24).flat_map(char::escape_default).collect();
        if inner.chars().count() > 24 {
            shown.push_str("...");
        }
        out.push_str(&shown);
        out.push(quote);
        rest = &rest[start + len + 2..];
    }
    out.push_str(rest);
    out
}

/// The YAML scanner's two most common complaints in the user's words, on the right line:
/// a tab (YAML indents with spaces only) and a key without its colon (the scanner notices
/// only on the line after). Returns the line and column to report.
fn plain_words(message: &mut String, text: &str, line: usize, column: usize) -> (usize, usize) {
    let lines: Vec<&str> = text.lines().collect();
    let at = |l: usize| lines.get(l.wrapping_sub(1)).copied().unwrap_or("");
    if message.starts_with("found character that cannot start any token") {
        if let Some(tab) = at(line).find('\t') {
            *message = "a tab character: YAML indents with spaces only; replace the tab with spaces".into();
            return (line, tab + 1);
        }
    }
    if message.starts_with("could not find expected ':'") {
        // The key is on the last line before this one that holds something.
        let key_line = (1..line)
            .rev()
            .find(|&l| {
                let t = at(l).trim();
                !t.is_empty() && !t.starts_with('#')
            })
            .unwrap_or(line);
        let words = at(key_line).trim();
        *message = format!("`{words}` needs a ':' after its key (write `key: value`)");
        let indent = at(key_line).len() - at(key_line).trim_start().len();
        return (key_line, indent + 1);
    }
    (line, column)
}

/// Deepest nesting accepted; a robot description needs about five levels.
const MAX_NESTING: usize = 64;

/// Refuses absurdly nested text before the YAML parser sees it: the parser's cost grows
/// with the depth, and no description needs more than a few levels. Counts flow brackets
/// outside quotes and comments, and the indentation and dashes that open block levels.
fn check_nesting(text: &str, source_name: &str) -> Result<()> {
    let refuse = |line: usize, col: usize| Error::Parse {
        location: format!("{source_name}:{line}:{col}"),
        message: format!("nesting deeper than {MAX_NESTING} levels: this is not a robot description"),
    };
    let mut depth = 0usize;
    for (n, line) in text.lines().enumerate() {
        let lead = line.chars().take_while(|c| matches!(c, ' ' | '\t' | '-')).count();
        if lead > 4 * MAX_NESTING {
            return Err(refuse(n + 1, lead));
        }
        let mut quote: Option<char> = None;
        let mut prev = ' ';
        for (col, c) in line.chars().enumerate() {
            match (quote, c) {
                (Some(q), c) if c == q => quote = None,
                (Some(_), _) => {}
                (None, '\'' | '"') => quote = Some(c),
                (None, '#') if prev.is_whitespace() || col == 0 => break,
                (None, '[' | '{') => {
                    depth += 1;
                    if depth > MAX_NESTING {
                        return Err(refuse(n + 1, col + 1));
                    }
                }
                (None, ']' | '}') => depth = depth.saturating_sub(1),
                _ => {}
            }
            prev = c;
        }
    }
    Ok(())
}

/// True when the text holds no YAML content: only blank lines, comments and document markers.
fn is_blank(text: &str) -> bool {
    text.lines()
        .map(str::trim)
        .all(|l| l.is_empty() || l.starts_with('#') || l == "---" || l == "...")
}

fn parse_error(e: &serde_yaml::Error, text: &str, source_name: &str) -> Error {
    let mut message = e.to_string();
    let location = match e.location() {
        Some(loc) => {
            // serde_yaml appends the position in words; it is already in the prefix.
            if let Some(cut) = message.find(" at line ") {
                message.truncate(cut);
            }
            let (line, column) = (loc.line(), loc.column());
            let (line, column) = plain_words(&mut message, text, line, column);
            format!("{source_name}:{line}:{column}")
        }
        None => source_name.to_string(),
    };
    // A file that is not a description may hold secrets: quote at most a short, printable
    // excerpt of what was found.
    message = excerpts_shortened(&message);
    // serde names Rust types; say what the file should hold instead.
    for (rust, yaml) in [
        (
            "struct RobotFile",
            "a robot description (a mapping with name, convention and joints)",
        ),
        ("struct PlacementFile", "a placement {xyz: [..], rpy: [..]}"),
        ("struct JointFile", "a joint {type: .., ...}"),
        ("expected f64", "expected a number"),
    ] {
        message = message.replace(rust, yaml);
    }
    Error::Parse { location, message }
}

fn build(file: RobotFile, source_name: &str) -> Result<Robot> {
    let model_err = |message: String| Error::Model {
        source_name: source_name.to_string(),
        message,
    };
    let Some(convention) = file.convention else {
        return Err(model_err(
            "missing `convention` (dh, mdh or planar), or `urdf:` naming a URDF file to wrap".into(),
        ));
    };
    if file.joint_properties.is_some() {
        return Err(model_err(
            "`joint_properties` belongs to a URDF wrapper (with `urdf:`); a DH table gives each joint's drive in its entry".into(),
        ));
    }
    let Some(joint_files) = &file.joints else {
        return Err(model_err(
            "missing `joints`, the list of the robot's joints".into(),
        ));
    };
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
        let (before, axis, after) = motion_parts(convention, kind, jf);
        let limits = jf.limits.map(|[lo, hi]| match kind {
            JointKind::Revolute => (lo.to_radians(), hi.to_radians()),
            JointKind::Prismatic => (lo, hi),
        });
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
            drive,
        });
        pending = after;
    }
    for (key, p) in [("base", &file.base), ("tool", &file.tool)] {
        if let Some(p) = p {
            if !p.xyz.iter().chain(&p.rpy).all(|v| v.is_finite()) {
                return Err(model_err(format!(
                    "{key}: xyz {:?} and rpy {:?} must be finite",
                    p.xyz, p.rpy
                )));
            }
        }
    }
    let deg = |p: &PlacementFile| placement(p.xyz, p.rpy.map(f64::to_radians));
    let base = file.base.as_ref().map(deg).unwrap_or_else(Isometry3::identity);
    // The flange: the last link's frame (DH frame n), before any tool offset.
    let flange = pending;
    let tool = pending * file.tool.as_ref().map(deg).unwrap_or_else(Isometry3::identity);
    let task_space = match &file.task_space {
        Some(names) => parse_task_space(names).map_err(|m| model_err(format!("task_space: {m}")))?,
        None => default_task_space(convention == Convention::Planar, joints.len()),
    };
    let mut robot = Robot {
        name: file.name,
        convention: match convention {
            Convention::Dh => "dh",
            Convention::Mdh => "mdh",
            Convention::Planar => "planar",
        }
        .to_string(),
        description: file.description,
        joints,
        base,
        tool,
        gravity: Vector3::from(file.gravity.unwrap_or([0.0, 0.0, -9.81])),
        task_space,
        planar: false,
        chain_ends: None,
        sensor: None,
        coupling: None,
        home: None,
    };
    robot.planar = robot.is_planar();
    robot.home = home(&robot, file.home.as_deref()).map_err(model_err)?;
    if let Some(sensor) = &file.sensor {
        attach_sensor(&mut robot, sensor, flange).map_err(model_err)?;
    }
    Ok(robot)
}

/// `home` (degrees for revolute joints, metres otherwise) in internal units, checked: one
/// finite value per joint, within the limits.
fn home(robot: &Robot, values: Option<&[f64]>) -> std::result::Result<Option<Vec<f64>>, String> {
    let Some(values) = values else { return Ok(None) };
    if values.len() != robot.dof() || !values.iter().all(|v| v.is_finite()) {
        return Err(format!(
            "home: {} finite values needed (one per joint), {} given",
            robot.dof(),
            values.len()
        ));
    }
    let q = crate::query::AngleUnit::Degrees.to_internal(robot, values);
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
/// in the file's convention (angles in the file are degrees).
fn motion_parts(
    convention: Convention,
    kind: JointKind,
    jf: &JointFile,
) -> (Isometry3<f64>, Vector3<f64>, Isometry3<f64>) {
    let a = jf.a.unwrap_or(0.0);
    let alpha = jf.alpha.unwrap_or(0.0).to_radians();
    let d = jf.d.unwrap_or(0.0);
    let theta = jf.theta.unwrap_or(0.0).to_radians();
    let offset = jf.offset.unwrap_or(0.0);
    let (offset_rot, offset_len) = match kind {
        JointKind::Revolute => (offset.to_radians(), 0.0),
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
fn check_keys(conv: Convention, jf: &JointFile) -> std::result::Result<(), String> {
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
fn check_finite(jf: &JointFile) -> std::result::Result<(), String> {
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

fn parse_task_space(names: &[String]) -> std::result::Result<TaskSpace, String> {
    let mut comps = Vec::with_capacity(names.len());
    for n in names {
        let c = Component::from_name(n)
            .ok_or_else(|| format!("unknown component '{n}' (valid: x, y, z, rx, ry, rz)"))?;
        comps.push(c);
    }
    TaskSpace::new(&comps).ok_or_else(|| "must list at least one component, each at most once".to_string())
}

/// Planar arms with three or more joints control x, y and the tool angle; with fewer, only
/// the position; spatial arms control all six components.
fn default_task_space(planar: bool, joints: usize) -> TaskSpace {
    if planar {
        TaskSpace::planar(joints)
    } else {
        TaskSpace::full()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        parse(text, "t.yaml").unwrap_err().to_string()
    }

    #[test]
    fn unknown_key_names_key_and_line() {
        let e = err("name: x\nconvention: planar\njoints:\n  - {type: revolute, a: 1, colour: red}\n");
        assert!(e.starts_with("t.yaml:4:"), "{e}");
        assert!(e.contains("unknown field `colour`"), "{e}");
    }

    #[test]
    fn wrong_type_and_syntax_carry_positions() {
        let e = err("name: x\nconvention: planar\njoints:\n  - {type: revolute, a: \"0.5\"}\n");
        assert!(
            e.starts_with("t.yaml:4:") && e.contains("invalid type: string \"0.5\", expected a number"),
            "{e}"
        );
        let e = err("name: x\nconvention: [planar\n");
        assert!(e.starts_with("t.yaml:"), "{e}");
    }

    #[test]
    fn integers_are_numbers_and_defaults_apply() {
        let r = parse(
            "name: x\nconvention: planar\njoints:\n  - {type: revolute, a: 1}\n",
            "t",
        )
        .unwrap();
        assert_eq!(r.joints[0].mass, 0.0);
        assert_eq!(r.joints[0].name, "j1");
        assert_eq!(r.gravity, Vector3::new(0.0, 0.0, -9.81));
        assert_eq!(r.task_space.len(), 2);
        // a = 1 ends up in the tool transform.
        assert!((r.tool.translation.x - 1.0).abs() < 1e-15);
    }

    #[test]
    fn meaningless_keys_are_refused() {
        let e = err("name: x\nconvention: dh\njoints:\n  - {type: revolute, theta: 30}\n");
        assert!(e.contains("joints[0] (j1): `theta` is not allowed"), "{e}");
        let e = err("name: x\nconvention: dh\njoints:\n  - {type: prismatic, d: 0.1}\n");
        assert!(e.contains("`d` is not allowed"), "{e}");
    }

    #[test]
    fn bad_numbers_are_refused() {
        let e = err("name: x\nconvention: planar\njoints:\n  - {type: revolute, mass: -1}\n");
        assert!(e.contains("mass -1 must be"), "{e}");
        let e = err("name: x\nconvention: planar\njoints:\n  - {type: revolute, a: .nan}\n");
        assert!(e.contains("joints[0] (j1): a NaN is not a finite number"), "{e}");
        let e = err("name: x\nconvention: planar\njoints: []\n");
        assert!(e.contains("no joints"), "{e}");
        let e = err("name: x\nconvention: planar\ntask_space: [x, q]\njoints:\n  - {type: revolute}\n");
        assert!(e.contains("unknown component 'q'"), "{e}");
    }

    #[test]
    fn deep_nesting_is_refused_before_parsing() {
        let deep = format!(
            "name: x\nconvention: planar\njoints: {}{}\n",
            "[".repeat(10_000),
            "]".repeat(10_000)
        );
        let t = std::time::Instant::now();
        let e = err(&deep);
        assert!(e.starts_with("t.yaml:3:73: nesting deeper than 64 levels"), "{e}");
        assert!(t.elapsed().as_millis() < 100);
        // Brackets in quotes and comments do not count.
        let fine = format!(
            "name: \"{}\"\nconvention: planar # {}\njoints:\n  - {{type: revolute}}\n",
            "[".repeat(100),
            "{".repeat(100)
        );
        assert!(parse(&fine, "t").is_ok());
    }

    #[test]
    fn empty_file_says_so() {
        assert!(err("").contains("empty"), "{}", err(""));
    }

    /// The same arm in dh and mdh: its tool point must agree (Craig's and Spong's frames differ,
    /// the physical arm does not).
    #[test]
    fn dh_and_mdh_describe_the_same_arm() {
        let dh = "name: a\nconvention: dh\njoints:\n  - {type: revolute, a: 0.3, alpha: 90, d: 0.2}\n  - {type: revolute, a: 0.25, alpha: 0, d: 0.05}\n";
        let mdh = "name: a\nconvention: mdh\ntool: {xyz: [0.25, 0, 0]}\njoints:\n  - {type: revolute, a: 0, alpha: 0, d: 0.2}\n  - {type: revolute, a: 0.3, alpha: 90, d: 0.05}\n";
        let (r1, r2) = (parse(dh, "dh").unwrap(), parse(mdh, "mdh").unwrap());
        let mut w1 = crate::model::Workspace::new(&r1);
        let mut w2 = crate::model::Workspace::new(&r2);
        for q in [[0.0, 0.0], [0.7, -1.2], [2.0, 0.4]] {
            let t1 = *crate::algo::fk::forward_kinematics(&r1, &mut w1, &q).unwrap();
            let t2 = *crate::algo::fk::forward_kinematics(&r2, &mut w2, &q).unwrap();
            assert!((t1.translation.vector - t2.translation.vector).norm() < 1e-12);
        }
    }
}

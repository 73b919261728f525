//! A YAML file that wraps a URDF or an MJCF model: the chain from the model, the rest
//! (gravity, task space, tool, base, sensor, RCC, joint properties) from the YAML.

use super::build::{attach_rcc, attach_sensor, base_and_tool, home, parse_task_space};
use super::schema::*;
use crate::error::{Error, Result};
use crate::load::{read_text, urdf, ChainChoice, Format, Loaded};
use nalgebra::{Isometry3, Vector3};
use std::path::Path;

/// A URDF or MJCF model wrapped in YAML: the model's chain, with the wrapper's name,
/// gravity, task space, base pose, tool offset and joint properties.
pub(super) fn wrap_urdf(
    file: RobotFile,
    source_name: &str,
    dir: Option<&Path>,
    choice: &ChainChoice,
) -> Result<Loaded> {
    let model_err = |message: String| Error::Model {
        source_name: source_name.to_string(),
        message,
    };
    let unit = file.unit();
    let mut loaded = read_model(&file, source_name, dir, choice)?;
    let robot = &mut loaded.robot;
    if let Some(name) = file.name {
        robot.name = name;
    }
    robot.description = file.description;
    if let Some(g) = file.gravity {
        robot.gravity = Vector3::from(g);
        robot.gravity_default = false;
    }
    if let Some(names) = &file.task_space {
        robot.task_space = parse_task_space(names).map_err(|m| model_err(format!("task_space: {m}")))?;
    }
    robot.home = home(robot, file.home.as_deref(), unit).map_err(model_err)?;
    if let Some(sensor) = &file.sensor {
        // The flange of a URDF chain is the last movable joint's child link frame; of an
        // MJCF chain, the last joint's frame in its body.
        attach_sensor(robot, sensor, Isometry3::identity(), unit).map_err(model_err)?;
    }
    if let Some(rcc) = &file.rcc {
        attach_rcc(robot, rcc, Isometry3::identity(), unit).map_err(model_err)?;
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
        if p.tau_max.is_some() {
            joint.tau_max = p.tau_max;
        }
        if p.tau_min.is_some() {
            joint.tau_min = p.tau_min;
        }
        if let Some([lo, hi]) = p.limits {
            joint.limits = Some((
                unit.joint_to_internal(joint.kind, lo),
                unit.joint_to_internal(joint.kind, hi),
            ));
        }
    }
    let [base, tool] = base_and_tool(&file.base, &file.tool, unit).map_err(model_err)?;
    if let Some(b) = base {
        robot.base = b;
    }
    if let Some(t) = tool {
        robot.tool *= t;
    }
    // A chain in a plane with a planar task space is a planar arm: poses take phi.
    robot.planar = robot.is_planar();
    robot.validate(source_name)?;
    Ok(loaded)
}

/// The chain of the model a wrapper names (`urdf:` or `mjcf:`, relative to `dir`), with
/// the wrapper's tip and root unless the command line gives its own.
fn read_model(
    file: &RobotFile,
    source_name: &str,
    dir: Option<&Path>,
    choice: &ChainChoice,
) -> Result<Loaded> {
    let model_err = |message: String| Error::Model {
        source_name: source_name.to_string(),
        message,
    };
    let (rel, want, kind) = match (&file.urdf, &file.mjcf) {
        (Some(_), Some(_)) => {
            return Err(model_err(
                "a wrapper wraps one model: `urdf:` or `mjcf:`, not both".into(),
            ))
        }
        (Some(u), None) => (u.clone(), Format::Urdf, "URDF"),
        (None, m) => (m.clone().unwrap_or_default(), Format::Mjcf, "MJCF"),
    };
    if file.convention.is_some() || file.joints.is_some() {
        return Err(model_err(format!(
            "a {kind} wrapper takes no `convention` or `joints`: the {kind} file holds the chain"
        )));
    }
    let Some(dir) = dir else {
        return Err(model_err(format!("a built-in robot cannot wrap a {kind} file")));
    };
    let path = dir.join(rel);
    let text = read_text(&path)?;
    let format = Format::of(&text);
    let shown = path.display().to_string();
    if format != want {
        return Err(match (&format, want) {
            (Format::Urdf, Format::Mjcf) => Error::Parse {
                location: shown,
                message: "this is a URDF file: wrap it with `urdf:`, not `mjcf:`".into(),
            },
            (Format::Mjcf, Format::Urdf) => Error::Parse {
                location: shown,
                message: "this is a MuJoCo (MJCF) model: wrap it with `mjcf:`, not `urdf:`".into(),
            },
            _ => format.refusal(&shown),
        });
    }
    let merged = ChainChoice {
        tip: choice.tip.clone().or(file.tip.clone()),
        root: choice.root.clone().or(file.root.clone()),
    };
    let loaded = match want {
        Format::Mjcf => crate::load::mjcf::parse(&text, &shown, Some(&path), &merged)?,
        _ => urdf::parse(&text, &shown, &merged)?,
    };
    Ok(loaded)
}

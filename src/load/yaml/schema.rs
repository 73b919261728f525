//! The serde mirror of a robot YAML file: every field as the file writes it, nothing
//! checked yet.

use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RobotFile {
    /// Required of a chain of joints; a wrapper without one takes its model's name.
    #[serde(default)]
    pub(super) name: Option<String>,
    #[serde(default)]
    pub(super) description: Option<String>,
    #[serde(default)]
    pub(super) convention: Option<Convention>,
    /// The unit of every angle in the file: degrees unless it says radians.
    #[serde(default)]
    pub(super) angles: Option<AnglesFile>,
    /// A URDF file (relative to this file) that holds the chain instead of `joints`.
    #[serde(default)]
    pub(super) urdf: Option<String>,
    /// An MJCF model (relative to this file) that holds the chain, as `urdf` does.
    #[serde(default)]
    pub(super) mjcf: Option<String>,
    #[serde(default)]
    pub(super) tip: Option<String>,
    #[serde(default)]
    pub(super) root: Option<String>,
    #[serde(default)]
    pub(super) gravity: Option<[f64; 3]>,
    #[serde(default)]
    pub(super) base: Option<PlacementFile>,
    #[serde(default)]
    pub(super) tool: Option<PlacementFile>,
    #[serde(default)]
    pub(super) task_space: Option<Vec<String>>,
    /// The configuration inverse kinematics prefers without a seed (degrees, metres).
    #[serde(default)]
    pub(super) home: Option<Vec<f64>>,
    #[serde(default)]
    pub(super) joints: Option<Vec<JointFile>>,
    /// A wrist force/torque sensor.
    #[serde(default)]
    pub(super) sensor: Option<SensorFile>,
    /// A compliant wrist device (remote centre of compliance).
    #[serde(default)]
    pub(super) rcc: Option<RccFile>,
    /// A wrapped URDF's joints' drives, by joint name.
    #[serde(default)]
    pub(super) joint_properties: Option<std::collections::BTreeMap<String, JointProperties>>,
}

/// `sensor: {xyz, rpy, load: {mass, com}, bias}`: the sensor frame relative to the flange
/// (rpy in degrees), the end-effector beyond it, and the reading with nothing on it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SensorFile {
    #[serde(default)]
    pub(super) xyz: [f64; 3],
    #[serde(default)]
    pub(super) rpy: [f64; 3],
    #[serde(default)]
    pub(super) load: Option<SensorLoadFile>,
    #[serde(default)]
    pub(super) bias: Option<Vec<f64>>,
}

/// `rcc: {xyz, rpy, centre, lateral, axial, cocking, torsional}`: the device's plate relative
/// to the flange (rpy in degrees), its compliance centre `centre` m along the plate's z axis,
/// and its stiffnesses there (N/m, N m/rad); an absent stiffness is rigid.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RccFile {
    #[serde(default)]
    pub(super) xyz: [f64; 3],
    #[serde(default)]
    pub(super) rpy: [f64; 3],
    #[serde(default)]
    pub(super) centre: f64,
    #[serde(default)]
    pub(super) lateral: Option<f64>,
    #[serde(default)]
    pub(super) axial: Option<f64>,
    #[serde(default)]
    pub(super) cocking: Option<f64>,
    #[serde(default)]
    pub(super) torsional: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SensorLoadFile {
    pub(super) mass: f64,
    #[serde(default)]
    pub(super) com: [f64; 3],
}

/// What a URDF does not say about a joint (its drive), and limits that override the file's:
/// `tau_max`, `tau_min` (N m or N) and `limits` (degrees for revolute joints, m otherwise).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct JointProperties {
    #[serde(default)]
    pub(super) tau_max: Option<f64>,
    #[serde(default)]
    pub(super) tau_min: Option<f64>,
    #[serde(default)]
    pub(super) limits: Option<[f64; 2]>,
    #[serde(default)]
    pub(super) gear_ratio: Option<f64>,
    #[serde(default)]
    pub(super) torque_constant: Option<f64>,
    #[serde(default)]
    pub(super) efficiency: Option<f64>,
    #[serde(default)]
    pub(super) friction: Option<f64>,
    #[serde(default)]
    pub(super) stiffness: Option<f64>,
}

impl JointProperties {
    /// The drive from the written fields (defaults: direct drive, no torque constant,
    /// lossless, no friction, rigid), or why they cannot be one.
    pub(super) fn drive(&self, at: &str) -> std::result::Result<crate::model::Drive, String> {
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

/// `angles: degrees` (the default) or `angles: radians`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub(super) enum AnglesFile {
    Degrees,
    Radians,
}

impl RobotFile {
    /// The unit the file's angles are written in.
    pub(super) fn unit(&self) -> crate::model::AngleUnit {
        match self.angles {
            Some(AnglesFile::Radians) => crate::model::AngleUnit::Radians,
            _ => crate::model::AngleUnit::Degrees,
        }
    }
}

#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub(super) enum Convention {
    Dh,
    Mdh,
    Planar,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct PlacementFile {
    #[serde(default)]
    pub(super) xyz: [f64; 3],
    /// Degrees.
    #[serde(default)]
    pub(super) rpy: [f64; 3],
}

#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub(super) enum KindFile {
    Revolute,
    Prismatic,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct JointFile {
    #[serde(default)]
    pub(super) name: Option<String>,
    #[serde(rename = "type")]
    pub(super) kind: KindFile,
    pub(super) a: Option<f64>,
    pub(super) alpha: Option<f64>,
    pub(super) d: Option<f64>,
    pub(super) theta: Option<f64>,
    pub(super) offset: Option<f64>,
    #[serde(default)]
    pub(super) mass: f64,
    #[serde(default)]
    pub(super) com: [f64; 3],
    #[serde(default)]
    pub(super) limits: Option<[f64; 2]>,
    #[serde(default)]
    pub(super) tau_max: Option<f64>,
    /// The limit in the negative direction, where it is not -tau_max.
    #[serde(default)]
    pub(super) tau_min: Option<f64>,
    // The drive (section 6.4.1), all optional.
    #[serde(default)]
    pub(super) gear_ratio: Option<f64>,
    #[serde(default)]
    pub(super) torque_constant: Option<f64>,
    #[serde(default)]
    pub(super) efficiency: Option<f64>,
    #[serde(default)]
    pub(super) friction: Option<f64>,
    #[serde(default)]
    pub(super) stiffness: Option<f64>,
}

impl JointFile {
    pub(super) fn drive(&self, at: &str) -> std::result::Result<crate::model::Drive, String> {
        JointProperties {
            gear_ratio: self.gear_ratio,
            torque_constant: self.torque_constant,
            efficiency: self.efficiency,
            friction: self.friction,
            stiffness: self.stiffness,
            tau_max: None,
            tau_min: None,
            limits: None,
        }
        .drive(at)
    }
}

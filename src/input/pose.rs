//! Tool poses on the command line (`--pose x=0.6,y=0,phi=-90`): which components a robot
//! takes, parsing them, and building the target transform for inverse kinematics.

use super::values;
use crate::model::transform::rotation_from_rpy;
use crate::model::AngleUnit;
use crate::model::{Component, Robot};
use crate::{Error, Result};
use nalgebra::{Isometry3, Translation3};

/// A pose component as the user names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PoseComp {
    /// Tool position x, m.
    X,
    /// Tool position y, m.
    Y,
    /// Tool position z, m.
    Z,
    /// Rotation about x (applied first).
    Roll,
    /// Rotation about y.
    Pitch,
    /// Rotation about z (applied last).
    Yaw,
    /// The in-plane tool angle of a planar arm (rotation about z).
    Phi,
}

impl PoseComp {
    /// The name as written in `--pose` and `--vary`.
    pub fn name(self) -> &'static str {
        match self {
            PoseComp::X => "x",
            PoseComp::Y => "y",
            PoseComp::Z => "z",
            PoseComp::Roll => "roll",
            PoseComp::Pitch => "pitch",
            PoseComp::Yaw => "yaw",
            PoseComp::Phi => "phi",
        }
    }

    fn slot(self) -> usize {
        self as usize
    }

    /// The axis (0, 1, 2) of x, y and z; `None` for the angles.
    pub fn position_axis(self) -> Option<usize> {
        matches!(self, PoseComp::X | PoseComp::Y | PoseComp::Z).then(|| self.slot())
    }
}

/// The first angle of `--pose` text, written without a unit and read as degrees, that
/// looks like radians: within 1e-3 of a nonzero multiple of pi/2 up to 2 pi, and not a
/// whole number of degrees. Returns the item as written and the multiple (`-pi/2`).
pub fn radian_looking_angle(text: &str) -> Option<(String, String)> {
    let angles = ["phi", "roll", "pitch", "yaw"];
    for item in text.split(',').map(str::trim) {
        let Some((name, value)) = item.split_once('=') else {
            continue;
        };
        let (name, value) = (name.trim().to_ascii_lowercase(), value.trim());
        let Ok(v) = value.parse::<f64>() else { continue };
        if !angles.contains(&name.as_str()) || v.fract() == 0.0 {
            continue;
        }
        let k = (v / std::f64::consts::FRAC_PI_2).round();
        if k != 0.0 && k.abs() <= 4.0 && (v - k * std::f64::consts::FRAC_PI_2).abs() < 1e-3 {
            let sign = if k < 0.0 { "-" } else { "" };
            let multiple = match k.abs() as u32 {
                1 => "pi/2".to_string(),
                2 => "pi".to_string(),
                4 => "2 pi".to_string(),
                n => format!("{n} pi/2"),
            };
            return Some((item.to_string(), format!("{sign}{multiple}")));
        }
    }
    None
}

/// The pose components that pin down `robot`'s task space: x y z for its linear
/// components; phi for a planar arm's rz; roll pitch yaw for a full orientation.
pub fn components(robot: &Robot) -> Result<Vec<PoseComp>> {
    let task = robot.task_space.components();
    let mut out = Vec::new();
    for (c, p) in [
        (Component::X, PoseComp::X),
        (Component::Y, PoseComp::Y),
        (Component::Z, PoseComp::Z),
    ] {
        if task.contains(&c) {
            out.push(p);
        }
    }
    let rot: Vec<Component> = task.iter().copied().filter(|c| !c.is_linear()).collect();
    match rot.as_slice() {
        [] => {}
        [Component::Rz] if robot.planar => out.push(PoseComp::Phi),
        // A heading about the vertical alone (a SCARA): the tool's yaw, whatever its roll
        // and pitch (a quill pointing down has roll 180 deg).
        [Component::Rz] => out.push(PoseComp::Yaw),
        [Component::Rx, Component::Ry, Component::Rz] => {
            out.extend([PoseComp::Roll, PoseComp::Pitch, PoseComp::Yaw]);
        }
        _ => {
            return Err(Error::input(format!(
                "--pose: the task space {} of {} holds part of an orientation; a pose needs all of \
                 rx, ry, rz, rz alone (a heading, yaw) or none of them (use --q instead)",
                robot.task_space, robot.name
            )))
        }
    }
    Ok(out)
}

fn names(comps: &[PoseComp]) -> String {
    comps.iter().map(|c| c.name()).collect::<Vec<_>>().join(", ")
}

/// A pose with some components set: a complete target, or one missing the swept component.
#[derive(Debug, Clone)]
pub struct PoseTemplate {
    comps: Vec<PoseComp>,
    values: [f64; 7],
    set: [bool; 7],
    unit: AngleUnit,
    planar: bool,
    /// The orientation given as a unit quaternion instead of roll, pitch and yaw.
    quaternion: Option<nalgebra::UnitQuaternion<f64>>,
    /// A point of the tool (tool axes) whose target is asked for instead of the pose's own.
    aim: Option<Translation3<f64>>,
}

/// The names of a pose's quaternion components, scalar first.
pub const QUATERNION: [&str; 4] = ["qw", "qx", "qy", "qz"];

/// A quaternion's norm may differ from 1 by this much (rounding in a log or a file).
pub const QUATERNION_TOLERANCE: f64 = 1e-3;

impl PoseTemplate {
    /// Parses `--pose` for `robot`. Every task component must be given, except `swept`,
    /// which the sweep supplies; angles are in `unit`.
    /// A value may carry its unit: `x=600mm`, `phi=-1.5708rad`.
    pub fn parse(
        robot: &Robot,
        text: Option<&str>,
        swept: Option<PoseComp>,
        unit: AngleUnit,
    ) -> Result<PoseTemplate> {
        let mut pairs = Vec::new();
        for (name, value, suffix) in values::named_quantities("--pose", text.unwrap_or(""))? {
            if QUATERNION.contains(&name.as_str()) {
                if suffix.is_some() {
                    return Err(Error::input(format!(
                        "--pose: '{name}' is a quaternion component: it takes no unit"
                    )));
                }
                pairs.push((name, value));
                continue;
            }
            let length = matches!(name.as_str(), "x" | "y" | "z");
            let v = match suffix {
                None => value,
                Some(s) if s.is_angle() != length => {
                    let internal = s.to_internal(value);
                    if length {
                        internal
                    } else {
                        unit.joint_to_user(crate::model::JointKind::Revolute, internal)
                    }
                }
                Some(_) => {
                    return Err(Error::input(format!(
                        "--pose: '{name}' is {}, so it takes {}",
                        if length { "a position" } else { "an angle" },
                        if length { "m or mm" } else { "deg or rad" }
                    )))
                }
            };
            pairs.push((name, v));
        }
        PoseTemplate::from_pairs(robot, &pairs, swept, unit)
    }

    /// A pose from `name = value` pairs (`x`, `phi`, `roll`, ...), checked like [`Self::parse`].
    pub fn from_pairs(
        robot: &Robot,
        pairs: &[(String, f64)],
        swept: Option<PoseComp>,
        unit: AngleUnit,
    ) -> Result<PoseTemplate> {
        let comps = components(robot)?;
        let mut t = PoseTemplate {
            comps,
            values: [0.0; 7],
            set: [false; 7],
            unit,
            planar: robot.planar,
            quaternion: None,
            aim: None,
        };
        let pairs = t.take_quaternion(robot, pairs, swept)?;
        for (name, value) in pairs.iter().map(|(n, v)| (n.as_str(), *v)) {
            let Some(c) = t.comps.iter().copied().find(|c| c.name() == name) else {
                return Err(Error::input(format!(
                    "--pose: '{name}' is not a pose component of {} (its task space {} takes: {})",
                    robot.name,
                    robot.task_space,
                    names(&t.comps)
                )));
            };
            if Some(c) == swept {
                return Err(Error::input(format!(
                    "--pose: '{name}' is swept by --vary; leave it out of --pose"
                )));
            }
            t.values[c.slot()] = value;
            t.set[c.slot()] = true;
        }
        let missing: Vec<PoseComp> = t
            .comps
            .iter()
            .copied()
            .filter(|c| !t.set[c.slot()] && Some(*c) != swept)
            .collect();
        if !missing.is_empty() {
            return Err(Error::input(format!(
                "--pose: {} of {} needs {}; missing: {}",
                if swept.is_some() { "a sweep" } else { "a pose" },
                robot.name,
                names(&t.comps),
                names(&missing)
            )));
        }
        Ok(t)
    }

    /// Takes `qw, qx, qy, qz` out of `pairs` (all four or none, for a full orientation, not
    /// beside roll, pitch or yaw, nor with one of those swept), normalised, standing for the
    /// three angles; returns the other pairs.
    fn take_quaternion(
        &mut self,
        robot: &Robot,
        pairs: &[(String, f64)],
        swept: Option<PoseComp>,
    ) -> Result<Vec<(String, f64)>> {
        type Pairs<'a> = Vec<&'a (String, f64)>;
        let (quat, rest): (Pairs, Pairs) = pairs.iter().partition(|(n, _)| QUATERNION.contains(&n.as_str()));
        if quat.is_empty() {
            return Ok(rest.into_iter().cloned().collect());
        }
        let angles = [PoseComp::Roll, PoseComp::Pitch, PoseComp::Yaw];
        if !angles.iter().all(|c| self.comps.contains(c)) {
            return Err(Error::input(format!(
                "--pose: {} takes no orientation as a quaternion (its task space {} holds no full orientation)",
                robot.name, robot.task_space
            )));
        }
        let given: Vec<&str> = rest.iter().map(|(n, _)| n.as_str()).collect();
        if let Some(a) = angles
            .iter()
            .find(|a| given.contains(&a.name()) || swept == Some(**a))
        {
            return Err(Error::input(format!(
                "--pose: '{}' beside a quaternion: give the orientation one way, qw,qx,qy,qz or roll,pitch,yaw",
                a.name()
            )));
        }
        let value = |name: &str| quat.iter().find(|(n, _)| n == name).map(|(_, v)| *v);
        let (Some(w), Some(x), Some(y), Some(z)) = (value("qw"), value("qx"), value("qy"), value("qz"))
        else {
            return Err(Error::input("--pose: a quaternion needs all of qw, qx, qy, qz"));
        };
        let q = nalgebra::Quaternion::new(w, x, y, z);
        let norm = q.norm();
        if !norm.is_finite() || (norm - 1.0).abs() > QUATERNION_TOLERANCE {
            return Err(Error::input(format!(
                "--pose: the quaternion ({w}, {x}, {y}, {z}) has norm {norm:.6}, not 1 (within {QUATERNION_TOLERANCE}): \
                 is it a quaternion, and in the order qw, qx, qy, qz?"
            )));
        }
        self.quaternion = Some(nalgebra::UnitQuaternion::from_quaternion(q));
        for a in angles {
            self.set[a.slot()] = true;
        }
        Ok(rest.into_iter().cloned().collect())
    }

    /// The target transform, with `swept` (if any) set to `value` in user units.
    pub fn target(&self, swept: Option<(PoseComp, f64)>) -> Isometry3<f64> {
        let mut v = self.values;
        if let Some((c, value)) = swept {
            v[c.slot()] = value;
        }
        let angle = |a: f64| self.unit.joint_to_internal(crate::model::JointKind::Revolute, a);
        let rotation = if let Some(q) = self.quaternion {
            q
        } else if self.planar {
            rotation_from_rpy(0.0, 0.0, angle(v[PoseComp::Phi.slot()]))
        } else {
            rotation_from_rpy(
                angle(v[PoseComp::Roll.slot()]),
                angle(v[PoseComp::Pitch.slot()]),
                angle(v[PoseComp::Yaw.slot()]),
            )
        };
        let pose = Isometry3::from_parts(Translation3::new(v[0], v[1], v[2]), rotation);
        match self.aim {
            Some(shift) => pose * shift,
            None => pose,
        }
    }

    /// The same pose of the tool point, whose targets are those of the tool's point `at`
    /// (tool axes, m): for an arm whose tool point is moved there, the configurations that
    /// put the tool point at the pose. Refused where `robot`'s task space leaves the tool's
    /// orientation free.
    pub fn aimed_at(mut self, robot: &Robot, at: [f64; 3]) -> Result<PoseTemplate> {
        robot.check_orientation_fixed("--at with a pose")?;
        self.aim = Some(Translation3::new(at[0], at[1], at[2]));
        Ok(self)
    }

    /// Whether the targets are those of a point off the pose's own (see [`Self::aimed_at`]).
    pub fn is_aimed(&self) -> bool {
        self.aim.is_some()
    }
}

/// The pose components of a tool pose, in [`components`] order: what `--pose` (and the
/// Python `ik`) take to reach it. An angle is in radians: roll, pitch and yaw of the
/// rotation (yaw alone for a heading), a planar arm's phi relative to its base.
pub fn values_of(robot: &Robot, comps: &[PoseComp], tool: &Isometry3<f64>, out: &mut [f64]) {
    let rpy = crate::model::transform::rpy_from_rotation(&tool.rotation);
    for (c, v) in comps.iter().zip(out.iter_mut()) {
        *v = match c {
            PoseComp::X => tool.translation.x,
            PoseComp::Y => tool.translation.y,
            PoseComp::Z => tool.translation.z,
            PoseComp::Roll => rpy[0],
            PoseComp::Pitch => rpy[1],
            PoseComp::Yaw => rpy[2],
            PoseComp::Phi => {
                let rel = (robot.base.rotation.inverse() * tool.rotation).to_rotation_matrix();
                rel[(1, 0)].atan2(rel[(0, 0)])
            }
        };
    }
}

/// The pose component names a robot takes, for messages.
pub fn component_names(robot: &Robot) -> Result<String> {
    Ok(names(&components(robot)?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::builtin;

    #[test]
    fn planar_and_spatial_components() {
        let p3 = builtin::load("planar-3r").unwrap();
        assert_eq!(component_names(&p3).unwrap(), "x, y, phi");
        let v2 = builtin::load("vertical-2r").unwrap();
        assert_eq!(component_names(&v2).unwrap(), "x, y");
        let puma = builtin::load("puma560").unwrap();
        assert_eq!(component_names(&puma).unwrap(), "x, y, z, roll, pitch, yaw");
    }

    #[test]
    fn parse_checks_names_and_completeness() {
        let r = builtin::load("planar-3r").unwrap();
        let t = PoseTemplate::parse(&r, Some("x=0.6,y=0,phi=-90"), None, AngleUnit::Degrees).unwrap();
        let target = t.target(None);
        assert!((target.translation.x - 0.6).abs() < 1e-15);
        assert!((target.rotation.euler_angles().2 + 90_f64.to_radians()).abs() < 1e-12);
        let e = PoseTemplate::parse(&r, Some("x=0.6,y=0"), None, AngleUnit::Degrees)
            .unwrap_err()
            .to_string();
        assert_eq!(e, "--pose: a pose of planar-3r needs x, y, phi; missing: phi");
        let e = PoseTemplate::parse(&r, Some("x=0.6,y=0,phi=0,z=1"), None, AngleUnit::Degrees)
            .unwrap_err()
            .to_string();
        assert!(e.contains("'z' is not a pose component of planar-3r"), "{e}");
        assert!(PoseTemplate::parse(&r, Some("y=0,phi=0"), Some(PoseComp::X), AngleUnit::Degrees).is_ok());
    }
}

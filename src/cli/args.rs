//! The arguments that several commands share: the robot, and joint values or a pose, with
//! their conversion into the library's typed values.

use super::{warn, Result};
use clap::{Args, ValueEnum};
use statics::algo::ik::{Elbow, IkOptions};
use statics::input::{pose, values};
use statics::model::Robot;
use statics::{AngleUnit, Joints};

#[derive(Debug, Args)]
pub struct RobotArg {
    /// Built-in robot name (see `statics robots`), or a description file, read as what its
    /// content is: YAML (a DH table, or a wrapper around a URDF), URDF (<robot>) or MuJoCo
    /// MJCF (<mujoco>)
    #[arg(long, short = 'r', value_name = "NAME|FILE")]
    pub robot: String,
    /// URDF and MJCF: the tool link, body or site [default: tool0 where there is one
    /// (URDF), else the leaf with the most movable joints above it]
    #[arg(long, value_name = "LINK")]
    pub tip: Option<String>,
    /// URDF and MJCF: the base link or body [default: the root of the tree, or MJCF's world]
    #[arg(long, value_name = "LINK")]
    pub root: Option<String>,
}

impl RobotArg {
    /// Loads the robot, telling on stderr what the loader noticed (e.g. links without mass).
    pub fn load(&self) -> Result<Robot> {
        let choice = statics::load::ChainChoice {
            tip: self.tip.clone(),
            root: self.root.clone(),
        };
        let loaded = statics::load::resolve(&self.robot, &choice)?;
        for w in &loaded.warnings {
            warn(w);
        }
        Ok(loaded.robot)
    }
}

#[derive(Debug, Args)]
pub struct JointArgs {
    /// Joint values, one per joint, comma-separated: degrees for revolute joints (radians with
    /// --rad), metres for prismatic ones. Negative values need no quotes: --q -10,20,30
    #[arg(
        long,
        value_name = "Q1,Q2,..",
        allow_hyphen_values = true,
        required_unless_present_any = ["pose", "input"],
        conflicts_with = "pose"
    )]
    pub q: Option<String>,
    #[command(flatten)]
    pub ik: IkArgs,
    /// Batch mode (torques, wrench, estimate-mass, jacobian): one query per row of a CSV file
    /// ('-' reads stdin, streamed) with a header naming q1..qn (or pose columns), and tau1..taun
    /// or fx..mz as the command needs; other columns pass through. Writes CSV (or --format
    /// json) with an `error` column; exit 3 when some rows failed
    #[arg(long, value_name = "FILE|-")]
    pub input: Option<String>,
    /// With --input: the character between values (',' by default; ';' or tab for files
    /// from spreadsheets set up that way)
    #[arg(long, value_name = "CHAR", default_value = ",", value_parser = delimiter)]
    pub delimiter: u8,
}

/// A hint on stderr when degrees given without units look like radians.
pub fn radian_hint(robot: &Robot, text: &str, values: &[f64], rad: bool) {
    let suffixed = text.contains(|c: char| c.is_ascii_alphabetic() && c != 'e' && c != 'E');
    if !rad && !suffixed && values::looks_like_radians(robot, values) {
        eprintln!(
            "hint: the joint values {text} are read as degrees but look like radians (all within +-pi and \
             fractional): add --rad, or write the unit (e.g. 1.08rad)"
        );
    }
}

/// One ASCII character, or `tab`.
pub fn delimiter(text: &str) -> std::result::Result<u8, String> {
    match text {
        "tab" | "\\t" | "\t" => Ok(b'\t'),
        t if t.len() == 1 && t.is_ascii() => Ok(t.as_bytes()[0]),
        t => Err(format!("'{t}' is not one character (or `tab`)")),
    }
}

/// A tool pose and how to solve it: shared by every command that takes `--q`, and by `ik`.
#[derive(Debug, Args)]
pub struct IkArgs {
    /// Tool pose instead of joint values, solved by inverse kinematics: planar arms
    /// x=..,y=..,phi=.. ; spatial arms x=..,y=..,z=..,roll=..,pitch=..,yaw=.. (m and degrees,
    /// R = Rz(yaw) Ry(pitch) Rx(roll), or qw=..,qx=..,qy=..,qz=.. for the orientation);
    /// exactly the robot's task-space components
    #[arg(long, value_name = "x=..,y=..,..", allow_hyphen_values = true)]
    pub pose: Option<String>,
    /// Elbow branch of the closed-form planar solution (up: theta2 < 0 reaching along +x)
    #[arg(long, value_enum, default_value_t = ElbowArg::Up)]
    pub elbow: ElbowArg,
    /// Start the numerical inverse kinematics here and prefer the solution nearest to it
    #[arg(long, value_name = "Q1,Q2,..", allow_hyphen_values = true)]
    pub seed_q: Option<String>,
    /// Read and print revolute joint values (and pose angles) in radians instead of degrees
    #[arg(long)]
    pub rad: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ElbowArg {
    Up,
    Down,
}

impl From<ElbowArg> for Elbow {
    fn from(e: ElbowArg) -> Elbow {
        match e {
            ElbowArg::Up => Elbow::Up,
            ElbowArg::Down => Elbow::Down,
        }
    }
}

/// Degrees, or radians with `--rad`.
pub fn unit(rad: bool) -> AngleUnit {
    if rad {
        AngleUnit::Radians
    } else {
        AngleUnit::Degrees
    }
}

impl IkArgs {
    /// Solver options from `--elbow` and `--seed-q`.
    pub fn options(&self, robot: &Robot) -> Result<IkOptions> {
        let seed = match &self.seed_q {
            Some(text) => Some(values::joint_values("--seed-q", robot, text, self.unit())?.1),
            None => None,
        };
        Ok(IkOptions {
            elbow: self.elbow.into(),
            seed,
            cancel: Some(super::sweep_output::stop_flag()),
            ..IkOptions::default()
        })
    }

    /// The unit of joint values and angles.
    pub fn unit(&self) -> AngleUnit {
        unit(self.rad)
    }

    /// The pose of `--pose` as joints to solve for.
    pub fn pose(&self, robot: &Robot, text: &str) -> Result<Joints> {
        let template = pose::PoseTemplate::parse(robot, Some(text), None, self.unit())?;
        if let (false, Some((item, multiple))) = (self.rad, pose::radian_looking_angle(text)) {
            eprintln!(
                "hint: --pose {item} is read as degrees but looks like radians ({multiple}): add --rad, or write the unit ({item}rad)"
            );
        }
        Ok(Joints::pose(
            template.target(None),
            self.options(robot)?,
            self.unit(),
        ))
    }
}

impl JointArgs {
    /// Refuses --input for a command without a batch mode.
    pub fn no_batch(&self, command: &str) -> Result<()> {
        if self.input.is_some() {
            return Err(statics::Error::input(format!(
                "--input works with torques, wrench, estimate-mass, jacobian and sensor, not {command}"
            ))
            .into());
        }
        Ok(())
    }

    /// The joints of `--q`, or the pose of `--pose` to solve for.
    pub fn joints(&self, robot: &Robot) -> Result<Joints> {
        let rad = self.ik.rad;
        if let Some(text) = &self.q {
            let (user, internal) = values::joint_values("--q", robot, text, super::unit(rad))?;
            radian_hint(robot, text, &user, rad);
            return Ok(Joints::Values {
                internal,
                shown: user,
            });
        }
        self.ik.pose(robot, self.ik.pose.as_deref().unwrap_or(""))
    }
}

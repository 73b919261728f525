//! Command-line definitions (clap) and dispatch. Each command lives in its own file and turns
//! checked arguments into library calls and a rendered report; no maths here.

mod batch;
mod capacity;
mod check;
mod ellipsoid;
mod estimate_mass;
mod fk;
mod ik;
mod jacobian;
mod robots;
mod run_spec;
mod sweep;
mod torques;
mod wrench;

use clap::{Args, Parser, Subcommand, ValueEnum};
use statics::algo::ik::{Elbow, IkOptions};
use statics::input::{pose, values};
use statics::model::{Frame, Robot};
use statics::report::{Format, Report, Style};
use statics::{AngleUnit, Joints, Load};

pub use failure::{Failure, Result};

mod failure;

const EXAMPLES: &str = "\
Examples:
  statics torques --robot planar-3r --q 61.9974,-105.0701,-46.9273 --force fy=-10
  statics torques --robot planar-3r --q 61.9974,-105.0701,-46.9273 --frame tool --force fx=10
  statics torques --robot planar-3r --pose x=0.6,y=0,phi=-90 --force fy=-10
  statics estimate-mass --robot vertical-2r --q 60,-90 --tau 616,204
  statics ik --robot puma560 --pose x=0.5,y=0.2,z=0.3,roll=0,pitch=90,yaw=0
  statics jacobian --robot puma560 --q 0,45,-90,0,30,0 --format json
  statics robots                 (list the built-in robots)

Conventions: F is the wrench the tool exerts on its environment (forces in N, then moments in
N m about the tool point), in world axes or, with --frame tool, in the tool frame's axes.
Angles are in degrees (--rad for radians); prismatic joint values are in metres.
Exit codes: 0 success, 1 bad input or no answer (one 'error: ...' line on stderr), 2 usage.";

const SWEEP_EXAMPLES: &str = "\
Examples (figures 6.2 and 6.3 of the textbook: the tool slides along x0, pointing along +x):
  statics sweep --robot planar-3r --vary x=0.2:1.1:0.01 --pose y=0,phi=0 --force fy=10 --plot fig6-2.svg
  statics sweep --robot planar-3r --vary x=0.2:1.1:0.01 --pose y=0,phi=0 --force fx=10 --format csv -o fig6-3.csv
  statics sweep --robot puma560 --vary q2=-45:225:1 --q 0,0,-90,0,0,0 --format csv

Rows: the swept variable, q1..qn, tau1..taun, g1..gn (the units of `statics torques`).
Points that cannot be solved are skipped and counted on stderr (--strict: exit 1 instead).
-o FILE and --plot FILE are replaced only when the whole sweep succeeds.";

#[derive(Debug, Parser)]
#[command(
    name = "statics",
    version,
    about = "Statics of serial robot arms: joint torques, tool wrenches and payload mass",
    long_about = "Statics of serial robot arms.\n\n\
        With the arm at rest, the joint efforts that make the tool exert a wrench F are\n\
        tau = J(q)^T F + G(q), where J is the geometric Jacobian of the tool point and G the\n\
        gravity torques; inverting gives the wrench from measured torques,\n\
        F = J(q)^-T (tau - G(q)), and from it the mass of a held object.",
    after_help = EXAMPLES
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Joint torques for a tool wrench: tau = J^T F + G(q)
    #[command(after_help = EXAMPLES)]
    Torques(torques::TorquesArgs),
    /// Tool wrench from measured joint torques: F = J^-T (tau - G(q))
    #[command(after_help = EXAMPLES)]
    Wrench(wrench::WrenchArgs),
    /// Mass of a held object from measured joint torques: m = F . (-g) / |g|^2
    #[command(name = "estimate-mass", after_help = EXAMPLES)]
    EstimateMass(estimate_mass::MassArgs),
    /// Torques across a range of poses or joint values: table, CSV, JSON, SVG plot
    #[command(after_help = SWEEP_EXAMPLES)]
    Sweep(sweep::SweepArgs),
    /// Largest force along a direction under the joints' tau_max, and the heaviest payload
    Capacity(capacity::CapacityArgs),
    /// Force ellipsoid: principal axes, manipulability and condition number
    Ellipsoid(ellipsoid::EllipsoidArgs),
    /// Task-space Jacobian of the tool point, its condition number and manipulability
    Jacobian(jacobian::JacobianArgs),
    /// Inverse kinematics: every joint solution found for a tool pose, with its residual
    #[command(after_help = EXAMPLES)]
    Ik(ik::IkCmdArgs),
    /// Forward kinematics: tool position and orientation (roll, pitch, yaw)
    Fk(fk::FkArgs),
    /// Validate a robot description and summarise it
    Check(check::CheckArgs),
    /// List the built-in robots, or print one's YAML description
    Robots(robots::RobotsArgs),
    /// Run a spec file: a problem set of queries with optional checks of the answers
    Run(run_spec::RunArgs),
    /// Print a shell completion script: statics completions bash > ~/.local/share/bash-completion/completions/statics
    Completions {
        /// The shell
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Print the manual page (roff): statics man > statics.1
    Man,
}

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// Aligned table for people
    Table,
    /// One header row and full-precision values
    Csv,
    /// One flat JSON object (a sweep: an array of them)
    Json,
}

impl From<FormatArg> for Format {
    fn from(f: FormatArg) -> Format {
        match f {
            FormatArg::Table => Format::Table,
            FormatArg::Csv => Format::Csv,
            FormatArg::Json => Format::Json,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FrameArg {
    /// Base/world axes
    World,
    /// The tool frame's axes
    Tool,
}

impl From<FrameArg> for Frame {
    fn from(f: FrameArg) -> Frame {
        match f {
            FrameArg::World => Frame::World,
            FrameArg::Tool => Frame::Tool,
        }
    }
}

#[derive(Debug, Args)]
pub struct RobotArg {
    /// Built-in robot name (see `statics robots`), or a description file: YAML (.yaml, may
    /// wrap a URDF) or URDF (.urdf)
    #[arg(long, short = 'r', value_name = "NAME|FILE")]
    pub robot: String,
    /// URDF only: the tool link [default: the single leaf of the link tree]
    #[arg(long, value_name = "LINK")]
    pub tip: Option<String>,
    /// URDF only: the base link [default: the root of the link tree]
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
}

/// A tool pose and how to solve it: shared by every command that takes `--q`, and by `ik`.
#[derive(Debug, Args)]
pub struct IkArgs {
    /// Tool pose instead of joint values, solved by inverse kinematics: planar arms
    /// x=..,y=..,phi=.. ; spatial arms x=..,y=..,z=..,roll=..,pitch=..,yaw=.. (m and degrees,
    /// R = Rz(yaw) Ry(pitch) Rx(roll)); exactly the robot's task-space components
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
            Some(text) => Some(values::joint_values("--seed-q", robot, text, self.rad)?.1),
            None => None,
        };
        Ok(IkOptions {
            elbow: self.elbow.into(),
            seed,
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
        Ok(Joints::pose(
            template.target(None),
            self.options(robot)?,
            self.unit(),
        ))
    }
}

impl JointArgs {
    /// The command line's joint values (internal units) for every row of a batch, if --q
    /// or --pose is given.
    pub fn fixed(&self, robot: &Robot) -> Result<Option<Vec<f64>>> {
        if self.q.is_none() && self.ik.pose.is_none() {
            return Ok(None);
        }
        let mut eval = statics::Evaluator::new(robot);
        Ok(Some(eval.resolve(&self.joints(robot)?)?.q))
    }

    /// Refuses --input for a command without a batch mode.
    pub fn no_batch(&self, command: &str) -> Result<()> {
        if self.input.is_some() {
            return Err(statics::Error::input(format!(
                "--input works with torques, wrench, estimate-mass and jacobian, not {command}"
            ))
            .into());
        }
        Ok(())
    }

    /// The joints of `--q`, or the pose of `--pose` to solve for.
    pub fn joints(&self, robot: &Robot) -> Result<Joints> {
        let rad = self.ik.rad;
        if let Some(text) = &self.q {
            let (user, internal) = values::joint_values("--q", robot, text, rad)?;
            return Ok(Joints::Values {
                internal,
                shown: user,
            });
        }
        self.ik.pose(robot, self.ik.pose.as_deref().unwrap_or(""))
    }
}

/// What loads the arm: the tool's wrench, the axes it is given in, gravity and a payload.
#[derive(Debug, Args)]
pub struct LoadingArgs {
    /// Wrench the tool exerts on its environment, as name=value pairs from the robot's task
    /// space (fx fy fz in N, mx my mz in N m about the tool point); unnamed components are 0
    #[arg(long, value_name = "fx=..,mz=..", allow_hyphen_values = true)]
    pub force: Option<String>,
    /// Axes the wrench is given in
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    pub frame: FrameArg,
    /// Mass of an object held at the tool point, kg (adds its weight to G)
    #[arg(
        long,
        value_name = "KG",
        allow_hyphen_values = true,
        conflicts_with = "no_gravity"
    )]
    pub payload: Option<String>,
    /// Leave out gravity: tau = J^T F only
    #[arg(long)]
    pub no_gravity: bool,
}

impl LoadingArgs {
    /// The wrench in the robot's task-space order.
    pub fn wrench(&self, robot: &Robot) -> Result<Vec<f64>> {
        Ok(values::wrench("--force", robot, self.force.as_deref())?)
    }

    /// Gravity and payload.
    pub fn load(&self) -> Result<Load> {
        Ok(Load {
            gravity: gravity(self.no_gravity),
            payload: values::payload(self.payload.as_deref())?,
        })
    }
}

#[derive(Debug, Args)]
pub struct OutputArgs {
    /// Output format
    #[arg(long, value_enum, default_value_t = FormatArg::Table)]
    pub format: FormatArg,
    /// Decimals shown in tables (csv and json always carry full precision)
    #[arg(long, default_value_t = 4, value_name = "N", value_parser = clap::value_parser!(u8).range(0..=15))]
    pub precision: u8,
}

impl OutputArgs {
    pub fn precision(&self) -> usize {
        usize::from(self.precision)
    }

    /// Batch output is rows for programs: CSV unless JSON is asked for.
    pub fn batch_format(&self) -> Format {
        match self.format {
            FormatArg::Json => Format::Json,
            _ => Format::Csv,
        }
    }

    /// How reports show numbers, with joint values in `unit`.
    pub fn style(&self, unit: AngleUnit) -> Style {
        Style {
            precision: self.precision(),
            unit,
            pose_text: None,
        }
    }
}

/// Gravity on, or off with `--no-gravity`.
pub fn gravity(off: bool) -> statics::Gravity {
    if off {
        statics::Gravity::Off
    } else {
        statics::Gravity::On
    }
}

/// Prints a report's warnings on stderr and renders it in `format`.
pub fn emit(report: &Report, format: impl Into<Format>) -> Result<String> {
    for w in &report.warnings {
        warn(w);
    }
    Ok(report.render(format.into())?)
}

/// Runs the parsed command line, returning what goes to stdout.
pub fn run(cli: Cli) -> Result<String> {
    match cli.command {
        Command::Torques(a) => torques::run(&a),
        Command::Wrench(a) => wrench::run(&a),
        Command::EstimateMass(a) => estimate_mass::run(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::Capacity(a) => capacity::run(&a),
        Command::Ellipsoid(a) => ellipsoid::run(&a),
        Command::Jacobian(a) => jacobian::run(&a),
        Command::Ik(a) => ik::run(&a),
        Command::Fk(a) => fk::run(&a),
        Command::Check(a) => check::run(&a),
        Command::Robots(a) => robots::run(&a),
        Command::Run(a) => run_spec::run(&a),
        Command::Completions { shell } => {
            let mut out = Vec::new();
            clap_complete::generate(
                shell,
                &mut <Cli as clap::CommandFactory>::command(),
                "statics",
                &mut out,
            );
            Ok(String::from_utf8_lossy(&out).into_owned())
        }
        Command::Man => {
            let mut out = Vec::new();
            clap_mangen::Man::new(<Cli as clap::CommandFactory>::command())
                .render(&mut out)
                .map_err(|e| statics::Error::input(format!("cannot render the manual page: {e}")))?;
            Ok(String::from_utf8_lossy(&out).into_owned())
        }
    }
}

/// A warning line on stderr.
pub fn warn(message: &str) {
    eprintln!("warning: {message}");
}

#[cfg(test)]
mod tests {
    #[test]
    fn command_line_definitions_are_consistent() {
        <super::Cli as clap::CommandFactory>::command().debug_assert();
    }
}

//! Command-line definitions (clap) and dispatch. Each command lives in its own file and turns
//! checked arguments into library calls and a rendered report; no maths here.

mod check;
mod fk;
mod jacobian;
mod mass;
mod robots;
mod torques;
mod values;
mod wrench;

use clap::{Args, Parser, Subcommand, ValueEnum};
use statics::model::{Frame, Robot};
use statics::Result;

const EXAMPLES: &str = "\
Examples:
  statics torques --robot planar-3r --q 61.9974,-105.0701,-46.9273 --force fy=-10
  statics torques --robot planar-3r --q 61.9974,-105.0701,-46.9273 --frame tool --force fx=10
  statics estimate-mass --robot vertical-2r --q 60,-90 --tau 616,204
  statics jacobian --robot puma560 --q 0,45,-90,0,30,0 --format json
  statics robots                 (list the built-in robots)

Conventions: F is the wrench the tool exerts on its environment (forces in N, then moments in
N m about the tool point), in world axes or, with --frame tool, in the tool frame's axes.
Angles are in degrees (--rad for radians); prismatic joint values are in metres.
Exit codes: 0 success, 1 bad input or no answer (one 'error: ...' line on stderr), 2 usage.";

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
    EstimateMass(mass::MassArgs),
    /// Task-space Jacobian of the tool point, its condition number and manipulability
    Jacobian(jacobian::JacobianArgs),
    /// Forward kinematics: tool position and orientation (roll, pitch, yaw)
    Fk(fk::FkArgs),
    /// Validate a robot description and summarise it
    Check(check::CheckArgs),
    /// List the built-in robots, or print one's YAML description
    Robots(robots::RobotsArgs),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Aligned table for people
    Table,
    /// One header row and full-precision values
    Csv,
    /// One flat JSON object
    Json,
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
    /// Built-in robot name (see `statics robots`) or path to a YAML description
    #[arg(long, short = 'r', value_name = "NAME|FILE")]
    pub robot: String,
}

impl RobotArg {
    pub fn load(&self) -> Result<Robot> {
        statics::load::resolve(&self.robot)
    }
}

#[derive(Debug, Args)]
pub struct JointArgs {
    /// Joint values, one per joint, comma-separated: degrees for revolute joints (radians with
    /// --rad), metres for prismatic ones. Negative values need no quotes: --q -10,20,30
    #[arg(long, value_name = "Q1,Q2,..", allow_hyphen_values = true)]
    pub q: String,
    /// Read and print revolute joint values in radians instead of degrees
    #[arg(long)]
    pub rad: bool,
}

/// Joint values as the user gave them (echoed in output unchanged) and in internal units.
pub struct JointValues {
    pub user: Vec<f64>,
    pub internal: Vec<f64>,
}

impl JointArgs {
    /// The joint values, checked against the robot.
    pub fn resolve(&self, robot: &Robot) -> Result<JointValues> {
        let user = values::numbers("--q", &self.q)?;
        values::per_joint("--q", robot, &user, "joint values")?;
        let internal = values::joints_to_internal(robot, &user, self.rad);
        Ok(JointValues { user, internal })
    }
}

#[derive(Debug, Args)]
pub struct OutputArgs {
    /// Output format
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Decimals shown in tables (csv and json always carry full precision)
    #[arg(long, default_value_t = 4, value_name = "N", value_parser = clap::value_parser!(u8).range(0..=15))]
    pub precision: u8,
}

impl OutputArgs {
    pub fn precision(&self) -> usize {
        usize::from(self.precision)
    }
}

/// Parses the command line and runs the command, returning what goes to stdout.
pub fn run(cli: Cli) -> Result<String> {
    match cli.command {
        Command::Torques(a) => torques::run(&a),
        Command::Wrench(a) => wrench::run(&a),
        Command::EstimateMass(a) => mass::run(&a),
        Command::Jacobian(a) => jacobian::run(&a),
        Command::Fk(a) => fk::run(&a),
        Command::Check(a) => check::run(&a),
        Command::Robots(a) => robots::run(&a),
    }
}

/// Renders a record in `format`, refusing to print a non-finite value; `table` renders the
/// people's view.
pub fn render(
    record: &crate::report::Record,
    format: Format,
    table: impl FnOnce() -> String,
) -> Result<String> {
    if let Some(field) = record.first_non_finite() {
        return Err(statics::Error::input(format!(
            "{field} is not a finite number at this configuration; nothing printed"
        )));
    }
    Ok(match format {
        Format::Table => table(),
        Format::Csv => record.to_csv(),
        Format::Json => record.to_json(),
    })
}

/// A warning line on stderr.
pub fn warn(message: &str) {
    eprintln!("warning: {message}");
}

/// `(a, b, c)` with the table precision, for headings.
pub fn tuple(values: &[f64], precision: usize) -> String {
    let parts: Vec<String> = values
        .iter()
        .map(|v| crate::report::table::fixed(*v, precision))
        .collect();
    format!("({})", parts.join(", "))
}

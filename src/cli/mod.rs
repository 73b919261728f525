//! Command-line definitions (clap) and dispatch. Each command lives in its own file and turns
//! checked arguments into a library query and prints its report; no maths here.

mod at_point;
mod batch;
mod capacity;
mod check;
mod check_coupling;
mod drive_args;
mod ellipsoid;
mod estimate_mass;
mod fk;
mod ik;
mod insertion;
mod jacobian;
mod joint_text;
mod load_check;
mod load_diagram;
mod polytope;
mod pose_set;
mod robots;
mod run_spec;
mod sensor;
mod spec_answer;
mod spec_files;
mod spec_outcomes;
mod spec_records;
mod stiffness;
mod svg_file;
mod sweep;
mod sweep_output;
mod torques;
mod wrench;

use clap::{Parser, Subcommand};
use statics::report::{Format, Report};

pub use args::{unit, ElbowArg, IkArgs, JointArgs, RobotArg};
pub use failure::{Failure, Result};
pub use output_args::{gravity, FormatArg, FrameArg, LoadingArgs, OutputArgs};

mod args;
pub mod failure;
mod output_args;
mod parse;
pub use parse::parse;

/// The exit codes, word for word the same in `--help`, the manual page and the README (a
/// test keeps them so).
macro_rules! exit_codes {
    () => {
        "Exit codes: 0 success; 1 bad input or no answer, with one 'error: ...' line on stderr \
(also for a warning under --strict); 2 command-line usage; 3 batch mode, when some rows \
could not be computed (their error cells say why); 130 interrupted (Ctrl-C, SIGTERM, SIGHUP)."
    };
}

// After the macro, which they use.
mod help;
mod manual;

use help::{EXAMPLES, SWEEP_EXAMPLES};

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
    /// Force polytope: every wrench the tool can exert within the joints' tau_max, its
    /// faces by joint, inscribed radius and area or volume
    Polytope(polytope::PolytopeArgs),
    /// Tool compliance C = J K^-1 J^T and stiffness from joint springs; with --force, how
    /// far the tool yields
    Stiffness(stiffness::StiffnessArgs),
    /// Peg-in-hole insertion (Whitney): clearance, wedging, the jamming diagram, and the
    /// contact states and forces of an insertion with a compliant support
    Insertion(insertion::InsertionArgs),
    /// Will a tool load overload a joint anywhere it is used? Each joint's worst static
    /// utilisation of its effort range over a pose set, and the governing joint
    LoadCheck(load_check::LoadCheckArgs),
    /// The payload the arm holds against the offset of its centre of gravity (a maker's
    /// load diagram, for any arm), with the joint that limits each point
    LoadDiagram(load_diagram::LoadDiagramArgs),
    /// Contact wrench the tool exerts, from a wrist force/torque sensor's reading (bias and
    /// end-effector weight removed)
    Sensor(sensor::SensorArgs),
    /// Sensor bias and end-effector mass and centre of mass from readings in free air
    #[command(name = "sensor-calibrate")]
    SensorCalibrate(sensor::CalibrateArgs),
    /// Task-space Jacobian of the tool point, its condition number and manipulability
    Jacobian(jacobian::JacobianArgs),
    /// Inverse kinematics: every joint solution found for a tool pose, with its residual
    #[command(after_help = EXAMPLES)]
    Ik(ik::IkCmdArgs),
    /// Forward kinematics: tool position and orientation (roll, pitch, yaw)
    Fk(fk::FkArgs),
    /// Validate a robot description and summarise it
    ///
    /// Prints the format, the chain from root to tip and which rule chose the tip, every joint
    /// (axis, mass it carries, limits, effort limit, drive), the total mass and, where joints
    /// are coupled (URDF <mimic>, MJCF <equality><joint>), what each joint of the chain moves
    /// as and how many values --q takes.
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
    /// Print the manual page (roff): `statics man | man -l -`; `statics man torques` prints
    /// one command's page, `statics man --dir DIR` writes statics.1 and every
    /// statics-COMMAND.1 into DIR
    Man {
        /// The command whose page to print
        command: Option<String>,
        /// Write every page into this folder instead
        #[arg(long, value_name = "DIR", conflicts_with = "command")]
        dir: Option<std::path::PathBuf>,
    },
}

/// Answers one query on `robot` and renders its report (see [`emit_strict`]).
pub fn answer_one(
    robot: &statics::Robot,
    query: &statics::Query,
    style: &statics::report::Style,
    format: impl Into<Format>,
    strict: bool,
) -> Result<String> {
    let answer = statics::Evaluator::new(robot).answer(query)?;
    emit_strict(
        &statics::report::report(robot, query, &answer, style)?,
        format,
        strict,
    )
}

/// With `--strict`, a report's first warning is an error (exit 1); else as [`emit`].
pub fn emit_strict(report: &Report, format: impl Into<Format>, strict: bool) -> Result<String> {
    if let (true, Some(first)) = (strict, report.warnings.first()) {
        return Err(statics::Error::input(format!("--strict: {first}")).into());
    }
    emit(report, format)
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
        Command::Polytope(a) => polytope::run(&a),
        Command::Stiffness(a) => stiffness::run(&a),
        Command::Insertion(a) => insertion::run(&a),
        Command::LoadCheck(a) => load_check::run(&a),
        Command::LoadDiagram(a) => load_diagram::run(&a),
        Command::Sensor(a) => sensor::run(&a),
        Command::SensorCalibrate(a) => sensor::calibrate(&a),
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
            Ok(manual::robot_names_in(shell, &String::from_utf8_lossy(&out)))
        }
        Command::Man { command, dir } => manual::man(command.as_deref(), dir.as_deref()),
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
        super::parse::command().debug_assert();
    }
}

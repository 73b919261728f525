//! `statics sweep`: torques across a range of poses (inverse kinematics at every point,
//! each seeded from the last) or of one joint's values, streamed as rows, optionally plotted.

use super::{FormatArg, IkArgs, LoadingArgs, Result, RobotArg};
use clap::Args;
use statics::input::pose::{self, PoseTemplate};
use statics::input::range::SweepRange;
use statics::input::values;
use statics::model::{Frame, Robot};
use statics::sweep::{OnFailure, Sweep, Swept};
use statics::Error;
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    robot: RobotArg,
    /// What to sweep, from START to STOP (included when the step lands on it) by STEP: a pose
    /// component (x y z phi roll pitch yaw; inverse kinematics at every point) or a joint
    /// (q1..qn; the other joints from --q)
    #[arg(long, value_name = "NAME=START:STOP[:STEP]", allow_hyphen_values = true)]
    vary: String,
    /// Evenly spaced points from START to STOP, instead of a STEP (also lifts the limit of
    /// 10,000,000 points)
    #[arg(long, value_name = "N")]
    points: Option<u64>,
    /// Joint values for a joint sweep (the swept joint's entry is ignored)
    #[arg(long, value_name = "Q1,Q2,..", allow_hyphen_values = true)]
    q: Option<String>,
    #[command(flatten)]
    ik: IkArgs,
    #[command(flatten)]
    loading: LoadingArgs,
    #[command(flatten)]
    at: super::at_point::AtArg,
    /// Output format [default: from the -o file's extension (.csv, .json), else table]
    #[arg(long, value_enum)]
    format: Option<FormatArg>,
    /// Decimals shown in tables (csv and json always carry full precision)
    #[arg(long, default_value_t = 4, value_name = "N", value_parser = clap::value_parser!(u8).range(0..=15))]
    precision: u8,
    /// Write the rows to FILE instead of stdout; FILE is replaced only when the sweep succeeds
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    out_file: Option<PathBuf>,
    /// Also draw the joint efforts against the swept variable: an SVG plot, or PNG for a .png name
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
    /// With --plot: also draw each limited joint's tau_max and tau_min as thin lines in its colour
    #[arg(long, requires = "plot")]
    limits: bool,
    /// Stop with an error at the first point that cannot be solved, or where a joint needs
    /// more than its tau_max, instead of skipping or warning
    #[arg(long)]
    strict: bool,
    /// Add the force capacity along this direction (see `statics capacity`) and the joint
    /// that limits it as columns `capacity`, `limiting_joint`
    #[arg(long, value_name = "fx=..,fy=..", allow_hyphen_values = true)]
    capacity: Option<String>,
    /// Add the force polytope's inscribed radius and area (2 components) or volume (3) as
    /// columns (see `statics polytope`); optionally the components, e.g. --polytope fx,fy,fz
    /// [default: the force components]
    #[arg(long, value_name = "COMPONENTS", num_args = 0..=1, default_missing_value = "", require_equals = false)]
    polytope: Option<String>,
    /// Print a sweep of more than 100,000 points to a terminal all the same
    #[arg(long)]
    yes: bool,
}

/// Points above which a sweep printed to a terminal is refused unless --yes: a screen
/// cannot show them, and such a count is usually a mistyped step.
const TERMINAL_POINTS: u64 = 100_000;

fn swept(args: &SweepArgs, robot: &Robot, name: &str, at: Option<[f64; 3]>) -> Result<Swept> {
    let rad = args.ik.rad;
    let joint = name.strip_prefix('q').and_then(|k| k.parse::<usize>().ok());
    if let Some(k) = joint {
        if k == 0 || k > robot.dof() {
            return Err(Error::input(format!(
                "--vary: {} has joints q1..q{}, not {name}",
                robot.name,
                robot.dof()
            ))
            .into());
        }
        if args.ik.pose.is_some() {
            return Err(Error::input(
                "--pose is for pose sweeps; a joint sweep takes --q for the other joints",
            )
            .into());
        }
        let Some(text) = &args.q else {
            return Err(Error::input(format!(
                "--vary {name} needs --q with the other joints' values (the entry for {name} is ignored)"
            ))
            .into());
        };
        let (user, _) = values::joint_values("--q", robot, text, super::unit(rad))?;
        return Ok(Swept::joint(robot, k - 1, user, args.ik.unit())?);
    }
    let comps = pose::components(robot)?;
    let Some(comp) = comps.iter().copied().find(|c| c.name() == name) else {
        return Err(Error::input(format!(
            "--vary: '{name}' is neither a pose component of {} ({}) nor a joint (q1..q{})",
            robot.name,
            pose::component_names(robot)?,
            robot.dof()
        ))
        .into());
    };
    if args.q.is_some() {
        return Err(Error::input("--q is for joint sweeps; a pose sweep takes --pose (and --seed-q)").into());
    }
    let mut template = PoseTemplate::parse(robot, args.ik.pose.as_deref(), Some(comp), args.ik.unit())?;
    if let Some(at) = at {
        template = template.aimed_at(robot, at)?;
    }
    Ok(Swept::Pose {
        comp,
        template,
        ik: args.ik.options(robot)?,
    })
}

/// The sweep the flags describe.
fn plan<'r>(args: &SweepArgs, at: &'r super::at_point::AtPoint) -> Result<Sweep<'r>> {
    let robot = &at.robot;
    let range = SweepRange::parse(&args.vary, args.points)?;
    let swept = swept(args, robot, &range.name, at.at())?;
    let capacity = match &args.capacity {
        Some(text) => {
            statics::algo::capacity::effort_limits(robot)?;
            let d = values::wrench("--capacity", robot, Some(text))?;
            if d.iter().all(|v| *v == 0.0) {
                return Err(
                    Error::input("--capacity: the direction is zero; name at least one component").into(),
                );
            }
            Some(d)
        }
        None => None,
    };
    let polytope = match args.polytope.as_deref() {
        Some(text) => {
            statics::algo::capacity::effort_limits_for(robot, "--polytope needs")?;
            let text = (!text.is_empty()).then_some(text);
            Some(values::polytope_components("--polytope", robot, text)?)
        }
        None => None,
    };
    Ok(Sweep {
        robot,
        range,
        swept,
        wrench: args.loading.wrench(robot)?,
        frame: Frame::from(args.loading.frame),
        load: at.load(args.loading.load(robot)?),
        unit: args.ik.unit(),
        capacity,
        polytope,
        on_failure: if args.strict {
            OnFailure::Stop
        } else {
            OnFailure::Skip
        },
    })
}

pub fn run(args: &SweepArgs) -> Result<String> {
    for out in args.out_file.iter().chain(args.plot.iter()) {
        if super::sweep_output::same_file(out, std::path::Path::new(&args.robot.robot)) {
            return Err(Error::input(format!(
                "{} is the robot description: an output may not replace an input",
                out.display()
            ))
            .into());
        }
    }
    let at = args.at.apply(args.robot.load()?)?;
    let sweep = plan(args, &at)?;
    let to_terminal = args.out_file.is_none() && std::io::IsTerminal::is_terminal(&std::io::stdout());
    if to_terminal && sweep.range.count > TERMINAL_POINTS && !args.yes {
        return Err(Error::input(format!(
            "--vary: {} points would be printed to the terminal; write them to a file (-o FILE) or a pipe, check the step, or pass --yes",
            sweep.range.count
        ))
        .into());
    }
    super::sweep_output::write(
        &sweep,
        args.out_file.as_deref(),
        args.plot.as_deref(),
        args.format,
        args.precision,
        args.limits,
    )
}

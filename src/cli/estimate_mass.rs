//! `statics estimate-mass`: weigh a held object from measured joint torques, at one pose or
//! by least squares over several (repeated --q/--tau, or a CSV of measurements).

use super::wrench::{inversion, report_solution};
use super::{unit, ElbowArg, OutputArgs, Result, RobotArg};
use clap::{ArgAction, Args};
use statics::input::{pose::PoseTemplate, values};
use statics::model::Robot;
use statics::query::Measured;
use statics::{Answer, ComFit, Error, Evaluator, IkOptions, Joints, Query};
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct MassArgs {
    /// Exit 1 instead of warning (an ill-conditioned Jacobian, see --max-cond; a joint
    /// outside its limits; a negative or off-vertical weight); with --input, stop at the
    /// first row that cannot be computed
    #[arg(long)]
    strict: bool,
    #[command(flatten)]
    conditioning: super::wrench::ConditioningArgs,
    #[command(flatten)]
    robot: RobotArg,
    /// Joint values of a measurement (repeat with --tau for several poses); degrees for
    /// revolute joints (radians with --rad), metres for prismatic ones
    #[arg(long, value_name = "Q1,Q2,..", allow_hyphen_values = true, action = ArgAction::Append)]
    q: Vec<String>,
    /// Tool pose of a measurement instead of --q (repeatable; see `statics torques --help`)
    #[arg(long, value_name = "x=..,y=..,..", allow_hyphen_values = true, action = ArgAction::Append, conflicts_with = "q")]
    pose: Vec<String>,
    /// Measured joint efforts while holding the object still, one --tau per --q/--pose:
    /// N m (revolute), N (prismatic)
    #[arg(long, value_name = "T1,T2,..", allow_hyphen_values = true, action = ArgAction::Append)]
    tau: Vec<String>,
    #[command(flatten)]
    drive: super::drive_args::DriveArgs,
    /// A CSV of measurements with a header naming columns q1..qn and tau1..taun (others are
    /// ignored), one row per pose, instead of --q/--tau
    #[arg(long, value_name = "FILE.csv", conflicts_with_all = ["q", "pose", "tau"])]
    measurements: Option<PathBuf>,
    /// Batch mode: weigh each row of a CSV file ('-' reads stdin) separately (see `statics
    /// torques --help`); columns q1..qn (or pose columns) and tau1..taun, unless --q or --tau
    /// gives them for every row
    #[arg(long, value_name = "FILE|-", conflicts_with_all = ["measurements", "com"])]
    input: Option<String>,
    /// With --input: the character between values (',' by default; ';' or tab)
    #[arg(long, value_name = "CHAR", default_value = ",", value_parser = super::args::delimiter)]
    delimiter: u8,
    /// Also estimate the object's centre of mass offset from the tool point (tool axes);
    /// needs moments in the task space and several tool orientations
    #[arg(long)]
    com: bool,
    /// Use the pseudo-inverse where J^T is not square or is singular (see `statics wrench`)
    #[arg(long)]
    pinv: bool,
    /// Elbow branch for --pose on planar arms
    #[arg(long, value_enum, default_value_t = ElbowArg::Up)]
    elbow: ElbowArg,
    /// Read revolute joint values (and pose angles) in radians instead of degrees
    #[arg(long)]
    rad: bool,
    #[command(flatten)]
    at: super::at_point::AtArg,
    #[command(flatten)]
    output: OutputArgs,
    #[command(flatten)]
    batch_out: super::batch::BatchOutArgs,
}

fn efforts(robot: &Robot, text: &str) -> Result<Vec<f64>> {
    let v = values::numbers("--tau", text)?;
    values::per_joint("--tau", robot, &v, "joint efforts")?;
    Ok(v)
}

impl MassArgs {
    fn options(&self) -> IkOptions {
        IkOptions {
            elbow: self.elbow.into(),
            cancel: Some(super::sweep_output::stop_flag()),
            ..IkOptions::default()
        }
    }

    /// The joints of the k-th `--q` or `--pose`.
    fn joints(&self, robot: &Robot, k: usize) -> Result<Joints> {
        let unit = unit(self.rad);
        Ok(match self.q.get(k) {
            Some(text) => {
                let (shown, internal) = values::joint_values("--q", robot, text, unit)?;
                Joints::Values { internal, shown }
            }
            None => {
                let template = PoseTemplate::parse(robot, Some(&self.pose[k]), None, unit)?;
                Joints::pose(template.target(None), self.options(), unit)
            }
        })
    }
}

fn measurements(args: &MassArgs, robot: &Robot) -> Result<Vec<Measured>> {
    if let Some(path) = &args.measurements {
        let text = statics::load::read_text(path)?;
        return Ok(statics::batch::measurements_from_csv(
            robot,
            &text,
            &path.display().to_string(),
            unit(args.rad),
        )?);
    }
    let poses = args.q.len() + args.pose.len();
    let one_each = |given: usize, flag: &str| match given == poses {
        true => Ok(()),
        false => Err(Error::input(format!(
            "{poses} pose{} but {given} {flag}: give one {flag} per --q or --pose, in the same order",
            if poses == 1 { "" } else { "s" },
        ))),
    };
    if !args.drive.current.is_empty() {
        one_each(args.drive.current.len(), "--current")?;
        return (0..poses)
            .map(|k| {
                Ok(Measured {
                    joints: args.joints(robot, k)?,
                    tau: args.drive.efforts(robot, k)?.unwrap_or_default(),
                })
            })
            .collect();
    }
    if poses == 0 {
        return Err(Error::input(
            "give --q (or --pose) and --tau for each measurement, or --measurements FILE.csv",
        )
        .into());
    }
    one_each(args.tau.len(), "--tau")?;
    args.tau
        .iter()
        .enumerate()
        .map(|(k, tau)| {
            Ok(Measured {
                joints: args.joints(robot, k)?,
                tau: efforts(robot, tau)?,
            })
        })
        .collect()
}

pub fn run(args: &MassArgs) -> Result<String> {
    let robot = args.robot.load()?;
    if let Some(input) = &args.input {
        if !args.drive.current.is_empty() || args.drive.tau_error.is_some() {
            return Err(Error::input("--current and --tau-error are not available with --input yet").into());
        }
        if args.q.len() > 1 || args.tau.len() > 1 || args.pose.len() > 1 {
            return Err(Error::input(
                "--input takes at most one --q (or --pose) and one --tau, applied to every row",
            )
            .into());
        }
        let tau = args.tau.first().map(|t| efforts(&robot, t)).transpose()?;
        let at = args.at.apply(robot)?;
        let robot = &at.robot;
        let fixed = match args.q.is_empty() && args.pose.is_empty() {
            true => None,
            false => Some(
                Evaluator::new(robot)
                    .resolve(&at.joints(args.joints(robot, 0)?)?)?
                    .q,
            ),
        };
        let batch = statics::batch::Batch {
            robot,
            job: statics::batch::Job::Mass {
                tau,
                inversion: inversion(args.pinv),
            },
            unit: unit(args.rad),
            ik: args.options(),
            fixed,
            at: at.at(),
            on_error: super::batch::on_error(args.strict),
            delimiter: args.delimiter,
            explain: super::failure::explain,
        };
        return super::batch::run(
            &batch,
            input,
            args.batch_out.format(&args.output),
            args.batch_out.out.as_deref(),
            &args.robot.robot,
        );
    }
    // With --at the object's weight acts at that point: the weighing of a point mass at the
    // moved tool point.
    let taken = measurements(args, &robot)?;
    let at = args.at.apply(robot)?;
    let robot = &at.robot;
    let taken = taken
        .into_iter()
        .map(|m| {
            Ok(Measured {
                joints: at.joints(m.joints)?,
                tau: m.tau,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let query = Query::Mass {
        measurements: taken,
        fit: if args.com {
            ComFit::Estimate
        } else {
            ComFit::AtTool
        },
        inversion: inversion(args.pinv),
        bands: args.drive.bands(robot)?,
    };
    let answer = Evaluator::new(robot).answer(&query)?;
    // Only the textbook's one-measurement estimate inverts J^T: a torque-space fit needs no
    // pseudo-inverse, so it has nothing to warn of.
    if let Answer::Mass(m) = &answer {
        if args.pinv && m.weighing.space == statics::algo::weighing::FitSpace::Wrench {
            m.weighing
                .measurements
                .iter()
                .for_each(|w| report_solution(&w.wrench));
        }
    }
    let mut style = args.output.style(unit(args.rad));
    style.max_cond = args.conditioning.max_cond()?;
    let report = statics::report::report(robot, &query, &answer, &style)?;
    super::emit_strict(&report, args.output.format, args.strict)
}

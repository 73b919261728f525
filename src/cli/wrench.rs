//! `statics wrench`: F = J^-T (tau - G(q)).

use super::{gravity, warn, FrameArg, JointArgs, OutputArgs, Result, RobotArg};
use clap::Args;
use statics::algo::linalg::{Solution, SolveKind};
use statics::input::values;
use statics::model::{Frame, Robot};
use statics::{Answer, Evaluator, Inversion, Query};

#[derive(Debug, Args)]
pub struct WrenchArgs {
    /// Exit 1 instead of warning (an ill-conditioned Jacobian, see --max-cond; a joint
    /// outside its limits); with --input, stop at the first row that cannot be computed
    #[arg(long)]
    strict: bool,
    #[command(flatten)]
    conditioning: ConditioningArgs,
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    #[command(flatten)]
    measured: MeasuredArgs,
    /// Axes to report the wrench in
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    frame: FrameArg,
    /// The torques hold no gravity load: F = J^-T tau
    #[arg(long)]
    no_gravity: bool,
    #[command(flatten)]
    at: super::at_point::AtArg,
    #[command(flatten)]
    output: OutputArgs,
    #[command(flatten)]
    batch_out: super::batch::BatchOutArgs,
}

/// When a wrench from torques is too uncertain to give without a warning.
#[derive(Debug, Args)]
pub struct ConditioningArgs {
    /// Warn (with --strict: exit 1) where the task Jacobian's condition number is above
    /// COND: a 1 % error in the torques can then change F by up to COND %
    #[arg(long, value_name = "COND", default_value_t = statics::query::warnings::MAX_COND)]
    pub max_cond: f64,
}

impl ConditioningArgs {
    /// The threshold, checked.
    pub fn max_cond(&self) -> Result<f64> {
        if !(self.max_cond.is_finite() && self.max_cond >= 1.0) {
            return Err(statics::Error::input(format!(
                "--max-cond: {} is not a condition number (a finite number >= 1)",
                self.max_cond
            ))
            .into());
        }
        Ok(self.max_cond)
    }
}

/// Measured joint efforts and how to invert J^T for them: shared by `wrench` and
/// `estimate-mass`.
#[derive(Debug, Args)]
pub struct MeasuredArgs {
    /// Measured joint efforts, one per joint: N m for revolute joints, N for prismatic ones
    #[arg(
        long,
        value_name = "T1,T2,..",
        allow_hyphen_values = true,
        required_unless_present_any = ["input", "current"]
    )]
    tau: Option<String>,
    #[command(flatten)]
    pub drive: super::drive_args::DriveArgs,
    /// Answer with the pseudo-inverse where J^T is not square or is singular: the
    /// least-squares wrench (more joints than task components) or the minimum-norm one
    #[arg(long)]
    pub pinv: bool,
}

/// The exact inverse, or the pseudo-inverse with `--pinv`.
pub fn inversion(pinv: bool) -> Inversion {
    if pinv {
        Inversion::PseudoInverse
    } else {
        Inversion::Exact
    }
}

impl MeasuredArgs {
    /// The efforts from `--tau`, checked against the robot.
    pub fn tau(&self, robot: &Robot) -> Result<Vec<f64>> {
        Ok(self
            .tau_opt(robot)?
            .ok_or_else(|| statics::Error::input("--tau is required"))?)
    }

    /// The efforts from `--tau`, if given.
    pub fn tau_opt(&self, robot: &Robot) -> Result<Option<Vec<f64>>> {
        let Some(text) = &self.tau else { return Ok(None) };
        let tau = values::numbers("--tau", text)?;
        values::per_joint("--tau", robot, &tau, "joint efforts")?;
        Ok(Some(tau))
    }
}

/// Tells on stderr how the wrench was obtained when it is not the plain inverse.
pub fn report_solution(sol: &Solution) {
    match sol.kind {
        SolveKind::Exact => {}
        SolveKind::LeastSquares => warn(&format!(
            "--pinv: least-squares wrench; the torques are matched to within {:.3e}",
            sol.residual
        )),
        SolveKind::MinimumNorm => warn(&format!(
            "--pinv: minimum-norm wrench (J^T has no unique inverse); torque residual {:.3e}",
            sol.residual
        )),
    }
}

pub fn run(args: &WrenchArgs) -> Result<String> {
    let robot = args.robot.load()?;
    let frame = Frame::from(args.frame);
    let inversion = inversion(args.measured.pinv);
    if let Some(input) = &args.joints.input {
        if !args.measured.drive.current.is_empty() || args.measured.drive.tau_error.is_some() {
            return Err(statics::Error::input(
                "--current and --tau-error are not available with --input yet",
            )
            .into());
        }
        let job = statics::batch::Job::Wrench {
            tau: args.measured.tau_opt(&robot)?,
            frame,
            gravity: gravity(args.no_gravity),
            inversion,
        };
        return super::batch::run_with(
            &args.at.apply(robot)?,
            job,
            input,
            &args.joints,
            &args.output,
            args.strict,
            (&args.batch_out, &args.robot.robot),
        );
    }
    let tau = match args.measured.drive.efforts(&robot, 0)? {
        Some(tau) => tau,
        None => args.measured.tau(&robot)?,
    };
    let joints = args.joints.joints(&robot)?;
    let at = args.at.apply(robot)?;
    let robot = &at.robot;
    let query = Query::Wrench {
        joints: at.joints(joints)?,
        tau,
        frame,
        gravity: gravity(args.no_gravity),
        inversion,
        bands: args.measured.drive.bands(robot)?,
    };
    let answer = Evaluator::new(robot).answer(&query)?;
    if let Answer::Wrench(w) = &answer {
        report_solution(&w.solution);
    }
    let mut style = args.output.style(args.joints.ik.unit());
    style.max_cond = args.conditioning.max_cond()?;
    let report = statics::report::report(robot, &query, &answer, &style)?;
    super::emit_strict(&report, args.output.format, args.strict)
}

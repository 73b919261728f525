//! `statics wrench`: F = J^-T (tau - G(q)).

use super::{render, tuple, warn, FrameArg, JointArgs, JointValues, OutputArgs, RobotArg};
use crate::report::{table, Record};
use clap::Args;
use statics::algo::linalg::{Solution, SolveKind, WARN_CONDITION};
use statics::algo::statics::{wrench_from_torques, Load};
use statics::input::values;
use statics::model::{Frame, Robot, Workspace};
use statics::Result;

#[derive(Debug, Args)]
pub struct WrenchArgs {
    /// With --input: stop with exit 1 at the first row that cannot be computed
    #[arg(long)]
    strict: bool,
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
    output: OutputArgs,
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
        required_unless_present = "input"
    )]
    tau: Option<String>,
    /// Answer with the pseudo-inverse where J^T is not square or is singular: the
    /// least-squares wrench (more joints than task components) or the minimum-norm one
    #[arg(long)]
    pub pinv: bool,
}

impl MeasuredArgs {
    /// The efforts from `--tau`, checked against the robot.
    pub fn tau(&self, robot: &Robot) -> Result<Vec<f64>> {
        self.tau_opt(robot)?
            .ok_or_else(|| statics::Error::input("--tau is required"))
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
    if sol.kind == SolveKind::Exact && sol.condition > WARN_CONDITION {
        warn(&format!(
            "the Jacobian is near-singular here (condition number {:.3e}): small torque errors give large wrench errors",
            sol.condition
        ));
    }
}

/// The wrench as a record (task components) and a table.
pub fn wrench_rows(robot: &Robot, f: &[f64], record: &mut Record, precision: usize) -> comfy_table::Table {
    let mut t = table::new(&["component", "value", "unit"], 1);
    for (c, v) in robot.task_space.components().iter().zip(f) {
        record.push(c.wrench_name(), *v);
        t.add_row(vec![
            c.wrench_name().to_string(),
            table::fixed(*v, precision),
            c.wrench_unit().to_string(),
        ]);
    }
    t
}

pub fn run(args: &WrenchArgs) -> Result<String> {
    let robot = args.robot.load()?;
    if let Some(input) = &args.joints.input {
        let job = super::batch::Job::Wrench {
            tau: args.measured.tau_opt(&robot)?,
            frame: Frame::from(args.frame),
            load: Load {
                gravity: !args.no_gravity,
                payload: 0.0,
            },
            pinv: args.measured.pinv,
        };
        return super::batch::run_with(
            &robot,
            &job,
            input,
            &args.joints,
            args.output.batch_format(),
            args.strict,
        );
    }
    let JointValues {
        user: q_user,
        internal: q,
    } = args.joints.resolve(&robot)?;
    let tau = args.measured.tau(&robot)?;
    let frame = Frame::from(args.frame);
    let load = Load {
        gravity: !args.no_gravity,
        payload: 0.0,
    };
    let mut ws = Workspace::new(&robot);
    let sol = wrench_from_torques(&robot, &mut ws, &q, &tau, frame, load, args.measured.pinv)?;
    report_solution(&sol);
    let p = args.output.precision();
    let mut record = Record::new();
    let t = wrench_rows(&robot, sol.x.as_slice(), &mut record, p);
    render(&record, args.output.format, || {
        format!(
            "Wrench exerted by the tool of {} at q = {} ({} frame), from tau = {}\n\n{t}\n",
            robot.name,
            tuple(&q_user, p),
            frame,
            tuple(&tau, p)
        )
    })
}

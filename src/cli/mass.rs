//! `statics estimate-mass`: weigh a held object from measured joint torques.

use super::wrench::{report_solution, wrench_rows, MeasuredArgs};
use super::{render, tuple, JointArgs, JointValues, OutputArgs, RobotArg};
use crate::report::{table, Record};
use clap::Args;
use statics::algo::statics::estimate_mass;
use statics::model::Workspace;
use statics::Result;

#[derive(Debug, Args)]
pub struct MassArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    #[command(flatten)]
    measured: MeasuredArgs,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &MassArgs) -> Result<String> {
    let robot = args.robot.load()?;
    let JointValues {
        user: q_user,
        internal: q,
    } = args.joints.resolve(&robot)?;
    let tau = args.measured.tau(&robot)?;
    let mut ws = Workspace::new(&robot);
    let est = estimate_mass(&robot, &mut ws, &q, &tau, args.measured.pinv)?;
    report_solution(&est.wrench);
    if est.mass < 0.0 {
        super::warn(&format!(
            "the estimated mass is negative ({:.4} kg): the tool is pushed up by something other \
             than a held object, or the robot model does not match the arm",
            est.mass
        ));
    }
    let p = args.output.precision();
    let mut record = Record::new();
    record.push("mass", est.mass);
    let t = wrench_rows(&robot, est.wrench.x.as_slice(), &mut record, p);
    render(&record, args.output.format, || {
        format!(
            "Object held by {} at q = {}, from tau = {}\nmass: {} kg\n\nWrench the tool exerts to hold it (world frame):\n\n{t}\n",
            robot.name,
            tuple(&q_user, p),
            tuple(&tau, p),
            table::fixed(est.mass, p)
        )
    })
}

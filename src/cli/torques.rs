//! `statics torques`: tau = J^T F + G(q).

use super::{JointArgs, LoadingArgs, OutputArgs, Result, RobotArg};
use clap::Args;
use statics::model::Frame;
use statics::Query;

#[derive(Debug, Args)]
pub struct TorquesArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    #[command(flatten)]
    loading: LoadingArgs,
    /// Exit 1 instead of warning when a joint needs more than its tau_max or a joint value
    /// is outside its limits
    #[arg(long)]
    strict: bool,
    /// Also give the motor currents that make the joints exert these torques (open-loop
    /// force control), i = tau / (N * eta * kt), from each joint's gear_ratio, efficiency
    /// and torque_constant; the true effort differs by up to each joint's friction band
    #[arg(long)]
    currents: bool,
    #[command(flatten)]
    at: super::at_point::AtArg,
    #[command(flatten)]
    output: OutputArgs,
    #[command(flatten)]
    batch_out: super::batch::BatchOutArgs,
}

pub fn run(args: &TorquesArgs) -> Result<String> {
    let robot = args.robot.load()?;
    let force = args.loading.wrench(&robot)?;
    let frame = Frame::from(args.loading.frame);
    let load = args.loading.load(&robot)?;
    if let Some(input) = &args.joints.input {
        let at = args.at.apply(robot)?;
        let load = at.load(load);
        let job = statics::batch::Job::Torques {
            force,
            frame,
            load,
            currents: args.currents,
        };
        return super::batch::run_with(
            &at,
            job,
            input,
            &args.joints,
            &args.output,
            args.strict,
            (&args.batch_out, &args.robot.robot),
        );
    }
    let joints = args.joints.joints(&robot)?;
    let at = args.at.apply(robot)?;
    let query = Query::Torques {
        joints: at.joints(joints)?,
        wrench: force,
        frame,
        load: at.load(load),
        currents: args.currents,
    };
    super::answer_one(
        &at.robot,
        &query,
        &args.output.style(args.joints.ik.unit()),
        args.output.format,
        args.strict,
    )
}

//! `statics jacobian`: the task-space Jacobian, its transpose, conditioning and manipulability.

use super::{FrameArg, JointArgs, OutputArgs, Result, RobotArg};
use clap::Args;
use statics::model::Frame;
use statics::Query;

#[derive(Debug, Args)]
pub struct JacobianArgs {
    /// With --input: stop with exit 1 at the first row that cannot be computed
    #[arg(long)]
    strict: bool,
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    /// Axes of the Jacobian's rows
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    frame: FrameArg,
    #[command(flatten)]
    output: OutputArgs,
    #[command(flatten)]
    batch_out: super::batch::BatchOutArgs,
}

pub fn run(args: &JacobianArgs) -> Result<String> {
    let robot = args.robot.load()?;
    let frame = Frame::from(args.frame);
    if let Some(input) = &args.joints.input {
        let job = statics::batch::Job::Jacobian { frame };
        return super::batch::run_with(
            &super::at_point::AtArg::default().apply(robot)?,
            job,
            input,
            &args.joints,
            &args.output,
            args.strict,
            (&args.batch_out, &args.robot.robot),
        );
    }
    let query = Query::Jacobian {
        joints: args.joints.joints(&robot)?,
        frame,
    };
    super::answer_one(
        &robot,
        &query,
        &args.output.style(args.joints.ik.unit()),
        args.output.format,
        false,
    )
}

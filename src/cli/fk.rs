//! `statics fk`: tool position and orientation.

use super::{emit, JointArgs, OutputArgs, Result, RobotArg};
use clap::Args;
use statics::{Evaluator, Query};

#[derive(Debug, Args)]
pub struct FkArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &FkArgs) -> Result<String> {
    args.joints.no_batch("fk")?;
    let robot = args.robot.load()?;
    let query = Query::Fk {
        joints: args.joints.joints(&robot)?,
    };
    let answer = Evaluator::new(&robot).answer(&query)?;
    let style = args.output.style(args.joints.ik.unit());
    emit(
        &statics::report::report(&robot, &query, &answer, &style)?,
        args.output.format,
    )
}

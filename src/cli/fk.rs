//! `statics fk`: tool position and orientation.

use super::{JointArgs, OutputArgs, Result, RobotArg};
use clap::Args;
use statics::Query;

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
    super::answer_one(
        &robot,
        &query,
        &args.output.style(args.joints.ik.unit()),
        args.output.format,
        false,
    )
}

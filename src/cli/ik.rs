//! `statics ik`: every joint solution found for a tool pose, with its residual.

use super::{emit, IkArgs, OutputArgs, Result, RobotArg};
use clap::Args;
use statics::{Error, Evaluator, Joints, Query};

#[derive(Debug, Args)]
pub struct IkCmdArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    ik: IkArgs,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &IkCmdArgs) -> Result<String> {
    let robot = args.robot.load()?;
    let Some(text) = args.ik.pose.as_deref() else {
        return Err(Error::input(format!(
            "--pose is required: the tool pose to solve for ({} takes {})",
            robot.name,
            statics::input::pose::component_names(&robot)?
        ))
        .into());
    };
    let Joints::Pose(goal) = args.ik.pose(&robot, text)? else {
        return Err(Error::input("--pose: not a pose").into());
    };
    let query = Query::Ik { goal };
    let answer = Evaluator::new(&robot).answer(&query)?;
    let mut style = args.output.style(args.ik.unit());
    style.pose_text = Some(text.to_string());
    emit(
        &statics::report::report(&robot, &query, &answer, &style)?,
        args.output.format,
    )
}

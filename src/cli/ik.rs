//! `statics ik`: every joint solution found for a tool pose, with its residual.

use super::{IkArgs, OutputArgs, Result, RobotArg};
use clap::Args;
use statics::{Error, Joints, Query};

#[derive(Debug, Args)]
pub struct IkCmdArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    ik: IkArgs,
    /// A redundant arm's pose has a continuum of solutions: show at most N well-separated
    /// ones
    #[arg(long, value_name = "N", default_value_t = 8, value_parser = clap::value_parser!(u16).range(1..))]
    max_solutions: u16,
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
    let Joints::Pose(mut goal) = args.ik.pose(&robot, text)? else {
        return Err(Error::input("--pose: not a pose").into());
    };
    goal.ik.max_solutions = usize::from(args.max_solutions);
    let query = Query::Ik { goal };
    let mut style = args.output.style(args.ik.unit());
    style.pose_text = Some(text.to_string());
    super::answer_one(&robot, &query, &style, args.output.format, false)
}

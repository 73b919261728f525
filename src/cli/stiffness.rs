//! `statics stiffness`: the tool's compliance and stiffness from joint springs, and how far
//! it yields under a wrench (section 6.4.3).

use super::{FrameArg, JointArgs, OutputArgs, Result, RobotArg};
use clap::Args;
use statics::input::values;
use statics::model::Frame;
use statics::Query;

#[derive(Debug, Args)]
pub struct StiffnessArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    /// Axes of the matrices, of --force and of the tool's motion
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    frame: FrameArg,
    /// The wrench the tool exerts (fx=..,fy=..,..,mz=..): also give how far the joints and
    /// the tool yield under the environment's reaction, to first order, with the
    /// load-dependent term K_g and without it (the classical K^-1 J^T F)
    #[arg(long, value_name = "fx=..,..", allow_hyphen_values = true)]
    force: Option<String>,
    /// The reference point of every matrix, as an offset from the tool point in tool axes, m:
    /// x,y,z (planar arms x,y) [default: the tool point]
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    at: Option<String>,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &StiffnessArgs) -> Result<String> {
    args.joints.no_batch("stiffness")?;
    let robot = args.robot.load()?;
    let wrench = match &args.force {
        Some(text) => Some(values::wrench("--force", &robot, Some(text))?),
        None => None,
    };
    let query = Query::Stiffness {
        joints: args.joints.joints(&robot)?,
        frame: Frame::from(args.frame),
        wrench,
        at: args
            .at
            .as_deref()
            .map(|t| values::offset("--at", &robot, t))
            .transpose()?,
    };
    super::answer_one(
        &robot,
        &query,
        &args.output.style(args.joints.ik.unit()),
        args.output.format,
        false,
    )
}

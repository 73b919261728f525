//! `statics ellipsoid`: principal axes of the force ellipsoid, manipulability, conditioning.

use super::{FrameArg, JointArgs, OutputArgs, Result, RobotArg};
use clap::Args;
use statics::model::Frame;
use statics::Query;

#[derive(Debug, Args)]
pub struct EllipsoidArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    /// Axes of the ellipsoid's directions
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    frame: FrameArg,
    /// Characteristic length, m: moments are divided by it (m / L, in N), so that forces
    /// and moments compare like with like. Without it a 6-D ellipsoid mixes N and N m as
    /// they are, and its axes depend on the choice of units
    #[arg(long, value_name = "M")]
    length: Option<f64>,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &EllipsoidArgs) -> Result<String> {
    args.joints.no_batch("ellipsoid")?;
    let robot = args.robot.load()?;
    let query = Query::Ellipsoid {
        joints: args.joints.joints(&robot)?,
        frame: Frame::from(args.frame),
        length: args.length,
    };
    super::answer_one(
        &robot,
        &query,
        &args.output.style(args.joints.ik.unit()),
        args.output.format,
        false,
    )
}

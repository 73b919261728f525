//! `statics capacity`: the largest force (or moment) the tool can exert along a direction,
//! the joint that limits it, and the heaviest payload the arm can hold there.

use super::{FrameArg, JointArgs, OutputArgs, Result, RobotArg};
use clap::Args;
use statics::input::values;
use statics::model::Frame;
use statics::{Error, Query};

#[derive(Debug, Args)]
pub struct CapacityArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    /// Direction to push in, as wrench components of the task space: forces alone or moments
    /// alone are normalised (fx=0,fy=1 is straight along +y, the capacity in N or N m); a mix
    /// of both is taken as given, and the capacity is the largest multiple of it
    #[arg(long, value_name = "fx=..,fy=..", allow_hyphen_values = true)]
    direction: String,
    /// Axes the direction is given in
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    frame: FrameArg,
    /// Mass held at the tool point while pushing, kg
    #[arg(long, value_name = "KG", allow_hyphen_values = true)]
    payload: Option<String>,
    /// The payload's centre of mass off the tool point, tool axes, m (with --payload)
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true, requires = "payload")]
    payload_com: Option<String>,
    /// The tool load from a file of `bodies:` (see `statics load-check`), instead of --payload
    #[arg(long, value_name = "FILE.yaml", conflicts_with = "payload")]
    load: Option<std::path::PathBuf>,
    #[command(flatten)]
    at: super::at_point::AtArg,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &CapacityArgs) -> Result<String> {
    args.joints.no_batch("capacity")?;
    let robot = args.robot.load()?;
    let joints = args.joints.joints(&robot)?;
    let at = args.at.apply(robot)?;
    let robot = &at.robot;
    let joints = at.joints(joints)?;
    let direction = values::wrench("--direction", robot, Some(&args.direction))?;
    let (payload, payload_com) = super::output_args::payload_of(
        robot,
        args.payload.as_deref(),
        args.payload_com.as_deref(),
        args.load.as_deref(),
    )?;
    statics::algo::capacity::effort_limits(robot)?;
    if direction.iter().all(|v| *v == 0.0) {
        return Err(Error::input("--direction: the direction is zero; name at least one component").into());
    }
    let query = Query::Capacity {
        joints,
        direction,
        frame: Frame::from(args.frame),
        payload,
        payload_com: at
            .load(statics::Load {
                payload,
                payload_com,
                ..statics::Load::default()
            })
            .payload_com,
    };
    super::answer_one(
        robot,
        &query,
        &args.output.style(args.joints.ik.unit()),
        args.output.format,
        false,
    )
}

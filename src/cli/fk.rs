//! `statics fk`: tool position and orientation.

use super::{render, tuple, JointArgs, JointValues, OutputArgs, RobotArg};
use crate::report::{table, Record};
use clap::Args;
use statics::algo::fk::forward_kinematics;
use statics::model::transform::rpy_from_rotation;
use statics::model::Workspace;
use statics::Result;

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
    let JointValues {
        user: q_user,
        internal: q,
    } = args.joints.resolve(&robot)?;
    let mut ws = Workspace::new(&robot);
    let tool = *forward_kinematics(&robot, &mut ws, &q);
    let rpy = rpy_from_rotation(&tool.rotation);
    let rad = args.joints.ik.rad;
    let angle = |a: f64| if rad { a } else { a.to_degrees() };
    let angle_unit = if rad { "rad" } else { "deg" };
    let mut record = Record::new();
    let mut rows: Vec<(&str, f64, &str)> = Vec::new();
    for (name, v) in ["x", "y", "z"].iter().zip(tool.translation.vector.iter()) {
        rows.push((name, *v, "m"));
    }
    for (name, v) in ["roll", "pitch", "yaw"].iter().zip(rpy) {
        rows.push((name, angle(v), angle_unit));
    }
    if robot.planar {
        // In-plane tool angle relative to the base: the planar arm's orientation coordinate.
        let rel = (robot.base.rotation.inverse() * tool.rotation).to_rotation_matrix();
        let phi = rel[(1, 0)].atan2(rel[(0, 0)]);
        rows.push(("phi", angle(phi), angle_unit));
    }
    for (name, v, _) in &rows {
        record.push(*name, *v);
    }
    let p = args.output.precision();
    render(&record, args.output.format, || {
        let mut t = table::new(&["component", "value", "unit"], 1);
        for (name, v, unit) in &rows {
            t.add_row(vec![name.to_string(), table::fixed(*v, p), unit.to_string()]);
        }
        format!(
            "Tool pose of {} at q = {} (world frame; R = Rz(yaw) Ry(pitch) Rx(roll))\n\n{t}\n",
            robot.name,
            tuple(&q_user, p)
        )
    })
}

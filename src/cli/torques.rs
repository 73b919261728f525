//! `statics torques`: tau = J^T F + G(q).

use super::{render, tuple, values, FrameArg, JointArgs, JointValues, OutputArgs, RobotArg};
use crate::report::{table, Record};
use clap::Args;
use statics::algo::statics::{joint_torques, Load};
use statics::model::{Frame, Workspace};
use statics::{Error, Result};

#[derive(Debug, Args)]
pub struct TorquesArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    /// Wrench the tool exerts on its environment, as name=value pairs from the robot's task
    /// space (fx fy fz in N, mx my mz in N m about the tool point); unnamed components are 0
    #[arg(long, value_name = "fx=..,mz=..", allow_hyphen_values = true)]
    force: Option<String>,
    /// Axes the wrench is given in
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    frame: FrameArg,
    /// Mass of an object held at the tool point, kg (adds its weight to G)
    #[arg(
        long,
        value_name = "KG",
        allow_hyphen_values = true,
        conflicts_with = "no_gravity"
    )]
    payload: Option<String>,
    /// Leave out gravity: tau = J^T F only
    #[arg(long)]
    no_gravity: bool,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &TorquesArgs) -> Result<String> {
    let robot = args.robot.load()?;
    let JointValues {
        user: q_user,
        internal: q,
    } = args.joints.resolve(&robot)?;
    let f = values::wrench(&robot, args.force.as_deref())?;
    let payload = match &args.payload {
        Some(text) => {
            let m = values::number("--payload", "mass", text)?;
            if m < 0.0 {
                return Err(Error::input(format!("--payload: mass {m} kg is negative")));
            }
            m
        }
        None => 0.0,
    };
    let frame = Frame::from(args.frame);
    let load = Load {
        gravity: !args.no_gravity,
        payload,
    };
    let mut ws = Workspace::new(&robot);
    let tau = joint_torques(&robot, &mut ws, &q, &f, frame, load).clone();

    let mut record = Record::new();
    for (i, v) in q_user.iter().enumerate() {
        record.push(format!("q{}", i + 1), *v);
    }
    for (i, v) in tau.iter().enumerate() {
        record.push(format!("tau{}", i + 1), *v);
    }
    for (i, v) in ws.gravity.iter().enumerate() {
        record.push(format!("g{}", i + 1), *v);
    }
    render(&record, args.output.format, || {
        let p = args.output.precision();
        let wrench: Vec<String> = robot
            .task_space
            .components()
            .iter()
            .zip(&f)
            .map(|(c, v)| {
                format!(
                    "{} = {} {}",
                    c.wrench_name(),
                    table::fixed(*v, p),
                    c.wrench_unit()
                )
            })
            .collect();
        let gravity = match (load.gravity, payload > 0.0) {
            (false, _) => "gravity off".to_string(),
            (true, false) => "with gravity".to_string(),
            (true, true) => format!("with gravity and a {} kg payload", table::fixed(payload, p)),
        };
        let mut t = table::new(&["joint", "type", "q", "tau", "unit", "of which gravity"], 2);
        for (i, j) in robot.joints.iter().enumerate() {
            t.add_row(vec![
                j.name.clone(),
                j.kind.name().to_string(),
                format!(
                    "{} {}",
                    table::fixed(q_user[i], p),
                    values::joint_unit(j.kind, args.joints.ik.rad)
                ),
                table::fixed(tau[i], p),
                j.kind.effort_unit().to_string(),
                table::fixed(ws.gravity[i], p),
            ]);
        }
        format!(
            "Joint torques of {} at q = {}, {}\nF ({} frame): {}\n\n{t}\n",
            robot.name,
            tuple(&q_user, p),
            gravity,
            frame,
            wrench.join(", ")
        )
    })
}

//! `statics capacity`: the largest force (or moment) the tool can exert along a direction,
//! the joint that limits it, and the heaviest payload the arm can hold there.

use super::torques::percent;
use super::{render, tuple, FrameArg, JointArgs, JointValues, OutputArgs, RobotArg};
use crate::report::{table, Record};
use clap::Args;
use statics::algo::capacity::{capacity, payload_capacity};
use statics::input::values;
use statics::model::{Frame, Workspace};
use statics::Result;

#[derive(Debug, Args)]
pub struct CapacityArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    /// Direction to push in, as wrench components of the task space (normalised here):
    /// fx=0,fy=1 is straight along +y
    #[arg(long, value_name = "fx=..,fy=..", allow_hyphen_values = true)]
    direction: String,
    /// Axes the direction is given in
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    frame: FrameArg,
    /// Mass held at the tool point while pushing, kg
    #[arg(long, value_name = "KG", allow_hyphen_values = true)]
    payload: Option<String>,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &CapacityArgs) -> Result<String> {
    args.joints.no_batch("capacity")?;
    let robot = args.robot.load()?;
    let JointValues {
        user: q_user,
        internal: q,
    } = args.joints.resolve(&robot)?;
    let d = values::wrench("--direction", &robot, Some(&args.direction))?;
    let payload = values::payload(args.payload.as_deref())?;
    let frame = Frame::from(args.frame);
    let mut ws = Workspace::new(&robot);
    let cap = capacity(&robot, &mut ws, &q, &values::to_six(&robot, &d), frame, payload)?;
    let held = payload_capacity(&robot, &mut ws, &q)?;
    let comps = robot.task_space.components();
    let used: Vec<_> = comps
        .iter()
        .zip(&d)
        .filter(|(_, v)| **v != 0.0)
        .map(|(c, _)| *c)
        .collect();
    let unit = match (
        used.iter().all(|c| c.is_linear()),
        used.iter().all(|c| !c.is_linear()),
    ) {
        (true, _) => "N",
        (_, true) => "N m",
        _ => "(N and N m)",
    };

    let mut record = Record::new();
    record.push("capacity", cap.magnitude);
    record.push("limiting_joint", (cap.limiting_joint + 1) as f64);
    for (i, u) in cap.utilisation.iter().enumerate() {
        record.push(format!("util{}", i + 1), *u);
    }
    if let Some((mass, pc)) = &held {
        record.push("payload_capacity", *mass);
        record.push("payload_limiting_joint", (pc.limiting_joint + 1) as f64);
    }
    render(&record, args.output.format, || {
        let p = args.output.precision();
        let dir: Vec<String> = comps
            .iter()
            .zip(&d)
            .map(|(c, v)| format!("{} = {}", c.wrench_name(), table::fixed(*v, p)))
            .collect();
        let lim = &robot.joints[cap.limiting_joint];
        let mut t = table::new(&["joint", "tau_max", "of tau_max at capacity"], 1);
        for (j, u) in robot.joints.iter().zip(&cap.utilisation) {
            t.add_row(vec![
                j.name.clone(),
                format!(
                    "{} {}",
                    table::fixed(j.tau_max.unwrap_or(0.0), p),
                    j.kind.effort_unit()
                ),
                percent(*u),
            ]);
        }
        let held_text = held.as_ref().map_or(String::new(), |(mass, pc)| {
            format!(
                "heaviest payload held still here: {} kg (limited by joint {}, {})\n",
                table::fixed(*mass, p),
                pc.limiting_joint + 1,
                robot.joints[pc.limiting_joint].name
            )
        });
        let payload_text = if payload > 0.0 {
            format!(", holding {} kg", table::fixed(payload, p))
        } else {
            String::new()
        };
        format!(
            "Capacity of {} at q = {} along ({}) ({frame} frame{payload_text}):\n\
             largest magnitude: {} {unit}, limited by joint {} ({})\n{held_text}\n{t}\n",
            robot.name,
            tuple(&q_user, p),
            dir.join(", "),
            table::fixed(cap.magnitude, p),
            cap.limiting_joint + 1,
            lim.name
        )
    })
}

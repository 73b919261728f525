//! `statics ellipsoid`: principal axes of the force ellipsoid, manipulability, conditioning.

use super::{tuple, warn, Format, FrameArg, JointArgs, JointValues, OutputArgs, RobotArg};
use crate::report::{json_number, number, table};
use clap::Args;
use statics::algo::ellipsoid::force_ellipsoid;
use statics::model::{Frame, Workspace};
use statics::Result;

#[derive(Debug, Args)]
pub struct EllipsoidArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    /// Axes of the ellipsoid's directions
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    frame: FrameArg,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &EllipsoidArgs) -> Result<String> {
    args.joints.no_batch("ellipsoid")?;
    let robot = args.robot.load()?;
    let JointValues {
        user: q_user,
        internal: q,
    } = args.joints.resolve(&robot)?;
    let frame = Frame::from(args.frame);
    let mut ws = Workspace::new(&robot);
    let e = force_ellipsoid(&robot, &mut ws, &q, frame);
    if e.singular {
        warn(&format!(
            "{} is at a singular configuration: along the first axis it balances any wrench without joint effort, \
             and cannot move",
            robot.name
        ));
    }
    let comps = robot.task_space.components();
    let p = args.output.precision();
    Ok(match args.output.format {
        Format::Json => {
            let axes: Vec<serde_json::Value> = e
                .axes
                .iter()
                .map(|a| {
                    serde_json::json!({
                        "direction": a.direction.iter().map(|v| json_number(*v + 0.0)).collect::<Vec<_>>(),
                        // null along a singular direction: JSON has no infinity.
                        "force_per_effort": json_number(a.force_per_effort),
                        "sigma": json_number(a.sigma),
                    })
                })
                .collect();
            let obj = serde_json::json!({
                "frame": frame.to_string(),
                "components": comps.iter().map(|c| c.wrench_name()).collect::<Vec<_>>(),
                "axes": axes,
                "manipulability": json_number(e.manipulability),
                "condition_number": json_number(e.condition),
                "singular": e.singular,
            });
            format!("{obj}\n")
        }
        Format::Csv => {
            let names: Vec<&str> = comps.iter().map(|c| c.wrench_name()).collect();
            let mut out = format!("axis,{},force_per_effort,sigma\n", names.join(","));
            for (k, a) in e.axes.iter().enumerate() {
                let d: Vec<String> = a.direction.iter().map(|v| number(*v + 0.0)).collect();
                let fpe = if a.force_per_effort.is_finite() {
                    number(a.force_per_effort)
                } else {
                    "inf".into()
                };
                out.push_str(&format!("{},{},{fpe},{}\n", k + 1, d.join(","), number(a.sigma)));
            }
            out
        }
        Format::Table => {
            let mut head: Vec<&str> = vec!["axis"];
            head.extend(comps.iter().map(|c| c.wrench_name()));
            head.push("wrench per unit effort");
            head.push("sigma");
            let mut t = table::new(&head, 1);
            for (k, a) in e.axes.iter().enumerate() {
                let mut row = vec![format!("{}", k + 1)];
                row.extend(a.direction.iter().map(|v| table::fixed(*v, p)));
                row.push(table::compact(a.force_per_effort));
                row.push(table::compact(a.sigma));
                t.add_row(row);
            }
            format!(
                "Force ellipsoid of {} at q = {} ({frame} frame): the wrenches balanced by joint efforts of unit norm,\n\
                 F^T (J J^T) F <= 1; axes from the most force per unit effort to the least\n\n{t}\n\n\
                 manipulability sqrt(det(J J^T)): {}\ncondition number: {}{}\n",
                robot.name,
                tuple(&q_user, p),
                table::compact(e.manipulability),
                table::compact(e.condition),
                if e.singular { "\nsingular configuration" } else { "" }
            )
        }
    })
}

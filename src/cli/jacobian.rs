//! `statics jacobian`: the task-space Jacobian, its transpose, conditioning and manipulability.

use super::{tuple, Format, FrameArg, JointArgs, JointValues, OutputArgs, RobotArg};
use crate::report::{json_number, number, table};
use clap::Args;
use statics::algo::fk::forward_kinematics;
use statics::algo::jacobian::tool_jacobian;
use statics::algo::linalg::{condition_number, manipulability};
use statics::model::{Frame, Workspace};
use statics::{Error, Result};

#[derive(Debug, Args)]
pub struct JacobianArgs {
    /// With --input: stop with exit 1 at the first row that cannot be computed
    #[arg(long)]
    strict: bool,
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    joints: JointArgs,
    /// Axes of the Jacobian's rows
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    frame: FrameArg,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: &JacobianArgs) -> Result<String> {
    let robot = args.robot.load()?;
    if let Some(input) = &args.joints.input {
        let job = super::batch::Job::Jacobian {
            frame: Frame::from(args.frame),
        };
        return super::batch::run_with(
            &robot,
            &job,
            input,
            &args.joints,
            args.output.batch_format(),
            args.strict,
        );
    }
    let JointValues {
        user: q_user,
        internal: q,
    } = args.joints.resolve(&robot)?;
    let frame = Frame::from(args.frame);
    let mut ws = Workspace::new(&robot);
    forward_kinematics(&robot, &mut ws, &q);
    tool_jacobian(&robot, &mut ws, frame);
    let j = &ws.task_jacobian;
    if j.iter().any(|v| !v.is_finite()) {
        return Err(Error::input("the Jacobian is not finite at this configuration"));
    }
    let cond = condition_number(j);
    let manip = manipulability(j);
    let comps = robot.task_space.components();
    let cols: Vec<String> = (1..=robot.dof()).map(|i| format!("q{i}")).collect();
    let p = args.output.precision();
    Ok(match args.output.format {
        Format::Json => {
            let rows: Vec<serde_json::Value> = comps
                .iter()
                .enumerate()
                .map(|(r, _)| serde_json::Value::Array(j.row(r).iter().map(|v| json_number(*v)).collect()))
                .collect();
            let obj = serde_json::json!({
                "frame": frame.to_string(),
                "rows": comps.iter().map(|c| c.name()).collect::<Vec<_>>(),
                "columns": cols,
                "jacobian": rows,
                // null when infinite (a singular configuration): JSON has no infinity.
                "condition_number": json_number(cond),
                "manipulability": json_number(manip),
            });
            format!("{obj}\n")
        }
        Format::Csv => {
            let mut out = format!("row,{}\n", cols.join(","));
            for (r, c) in comps.iter().enumerate() {
                let vals: Vec<String> = j.row(r).iter().map(|v| number(*v)).collect();
                out.push_str(&format!("{},{}\n", c.name(), vals.join(",")));
            }
            out
        }
        Format::Table => {
            let mut header = vec!["row"];
            header.extend(cols.iter().map(String::as_str));
            let mut jt = table::new(&header, 1);
            for (r, c) in comps.iter().enumerate() {
                let mut row = vec![c.name().to_string()];
                row.extend(j.row(r).iter().map(|v| table::fixed(*v, p)));
                jt.add_row(row);
            }
            let mut header = vec!["joint"];
            header.extend(comps.iter().map(|c| c.name()));
            let mut jtt = table::new(&header, 1);
            for (i, joint) in robot.joints.iter().enumerate() {
                let mut row = vec![joint.name.clone()];
                row.extend(j.column(i).iter().map(|v| table::fixed(*v, p)));
                jtt.add_row(row);
            }
            format!(
                "Jacobian of {} at q = {} ({frame} frame; rows: task components, columns: joints;\n\
                 units m/rad or m/m for x y z, rad/rad for rx ry rz)\n\n{jt}\n\n\
                 Transpose J^T (rows: joints), as in tau = J^T F:\n\n{jtt}\n\n\
                 condition number: {}\nmanipulability: {}\n",
                robot.name,
                tuple(&q_user, p),
                table::compact(cond),
                table::compact(manip)
            )
        }
    })
}

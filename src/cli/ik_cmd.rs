//! `statics ik`: every joint solution found for a tool pose, with its residual.

use super::{Format, IkArgs, OutputArgs, RobotArg};
use crate::report::{json_number, number, table};
use clap::Args;
use statics::algo::ik::{self, IkWorkspace};
use statics::input::{pose::PoseTemplate, values};
use statics::model::Workspace;
use statics::{Error, Result};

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
    if args.ik.pose.is_none() {
        return Err(Error::input(format!(
            "--pose is required: the tool pose to solve for ({} takes {})",
            robot.name,
            statics::input::pose::component_names(&robot)?
        )));
    }
    let rad = args.ik.rad;
    let template = PoseTemplate::parse(&robot, args.ik.pose.as_deref(), None, rad)?;
    let opts = args.ik.options(&robot)?;
    let mut ws = Workspace::new(&robot);
    let mut iws = IkWorkspace::new(&robot);
    let target = template.target(None);
    let solutions = ik::solve_all(&robot, &mut ws, &mut iws, &target, &opts)?;
    let method = if iws.closed_form() {
        "closed form"
    } else {
        "numerical"
    };
    let names: Vec<String> = (1..=robot.dof()).map(|i| format!("q{i}")).collect();
    let p = args.output.precision();
    Ok(match args.output.format {
        Format::Csv => {
            let mut out = format!("solution,{},position_error,orientation_error\n", names.join(","));
            for (k, s) in solutions.iter().enumerate() {
                let q: Vec<String> = values::joints_to_user(&robot, &s.q, rad)
                    .into_iter()
                    .map(number)
                    .collect();
                out.push_str(&format!(
                    "{},{},{},{}\n",
                    k + 1,
                    q.join(","),
                    number(s.position_error),
                    number(s.orientation_error)
                ));
            }
            out
        }
        Format::Json => {
            let list: Vec<serde_json::Value> = solutions
                .iter()
                .map(|s| {
                    let mut obj = serde_json::Map::new();
                    for (name, v) in names.iter().zip(values::joints_to_user(&robot, &s.q, rad)) {
                        obj.insert(name.clone(), json_number(v + 0.0));
                    }
                    obj.insert("position_error".into(), json_number(s.position_error));
                    obj.insert("orientation_error".into(), json_number(s.orientation_error));
                    serde_json::Value::Object(obj)
                })
                .collect();
            format!("{}\n", serde_json::Value::Array(list))
        }
        Format::Table => {
            let mut header: Vec<String> = vec!["solution".into()];
            for (name, j) in names.iter().zip(&robot.joints) {
                header.push(format!("{name} ({})", values::joint_unit(j.kind, rad)));
            }
            header.push("position error (m)".into());
            header.push("orientation error (rad)".into());
            let header_refs: Vec<&str> = header.iter().map(String::as_str).collect();
            let mut t = table::new(&header_refs, 1);
            for (k, s) in solutions.iter().enumerate() {
                let mut row = vec![format!("{}", k + 1)];
                row.extend(
                    values::joints_to_user(&robot, &s.q, rad)
                        .iter()
                        .map(|v| table::fixed(*v, p)),
                );
                row.push(table::compact(s.position_error));
                row.push(table::compact(s.orientation_error));
                t.add_row(row);
            }
            format!(
                "Inverse kinematics of {} for {} ({method}): {} solution{}\n\n{t}\n",
                robot.name,
                args.ik.pose.as_deref().unwrap_or(""),
                solutions.len(),
                if solutions.len() == 1 { "" } else { "s" }
            )
        }
    })
}

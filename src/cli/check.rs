//! `statics check`: validate a description and summarise the model it produces.

use super::{OutputArgs, Result, RobotArg};
use crate::cli::check_coupling as coupling;
use crate::cli::joint_text::{limits_text, shown_limits};
use clap::Args;
use statics::model::Robot;
use statics::report::{json_number, number, table, Cell, Format, Machine, Report, Rows};

#[derive(Debug, Args)]
pub struct CheckArgs {
    #[command(flatten)]
    robot: RobotArg,
    #[command(flatten)]
    output: OutputArgs,
}

/// An axis as `x`, `-z` or `[0.6, 0.8, 0]`, in the joint's own frame.
fn axis_text(axis: &nalgebra::Unit<nalgebra::Vector3<f64>>) -> String {
    for (i, name) in ["x", "y", "z"].iter().enumerate() {
        if (axis[i].abs() - 1.0).abs() < 1e-12 {
            return format!("{}{name}", if axis[i] < 0.0 { "-" } else { "" });
        }
    }
    let parts: Vec<String> = axis.iter().map(|v| number(*v)).collect();
    format!("[{}]", parts.join(", "))
}

fn json(robot: &Robot) -> serde_json::Value {
    let joints: Vec<serde_json::Value> = robot
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| {
            // A coordinate of a coupled chain carries the links its joints move.
            let mass: f64 = robot
                .chain_follows()
                .filter(|(_, f)| f.coordinate == i)
                .map(|(j, _)| j.mass)
                .sum();
            // The centre of mass of what the joint's own link carries, in its moving frame
            // (for a coupled coordinate, that of its first joint on the chain).
            let com = robot
                .chain_follows()
                .find(|(_, f)| f.coordinate == i)
                .map_or(j.com, |(c, _)| c.com);
            serde_json::json!({
                "name": j.name,
                "type": j.kind.name(),
                "axis": j.axis.as_slice(),
                "mass": json_number(mass),
                "com": [json_number(com.x), json_number(com.y), json_number(com.z)],
                "limits": shown_limits(j).map(|(lo, hi)| [lo, hi]),
                "tau_max": j.tau_max,
                "tau_min": j.effort_range().map(|(lo, _)| lo),
                "gear_ratio": j.drive.gear_ratio,
                "torque_constant": j.drive.torque_constant,
                "efficiency": j.drive.efficiency,
                "friction": j.drive.friction,
            })
        })
        .collect();
    let mut out = serde_json::json!({
        "name": robot.name,
        "convention": robot.convention,
        "dof": robot.dof(),
        "root": robot.chain_ends.as_ref().map(|c| c.root.clone()),
        "tip": robot.chain_ends.as_ref().map(|c| c.tip.clone()),
        "tip_rule": robot.chain_ends.as_ref().map(|c| c.tip_rule.clone()),
        "task_space": robot.task_space.components().iter().map(|c| c.name()).collect::<Vec<_>>(),
        "gravity": robot.gravity.as_slice(),
        "total_mass": json_number(robot.total_mass()),
        "joints": joints,
    });
    if robot.coupling.is_some() {
        let chain: Vec<serde_json::Value> = robot
            .chain_follows()
            .map(|(j, f)| {
                serde_json::json!({
                    "name": j.name,
                    "type": j.kind.name(),
                    "axis": j.axis.as_slice(),
                    "mass": json_number(j.mass),
                    "limits": shown_limits(j).map(|(lo, hi)| [lo, hi]),
                    "coordinate": f.coordinate + 1,
                    "multiplier": f.multiplier,
                    "offset": statics::AngleUnit::Degrees.joint_to_user(j.kind, f.offset),
                })
            })
            .collect();
        out["chain"] = chain.into();
    }
    out
}

/// One row per joint (per chain joint, with its coordinate, for a coupled robot); limits
/// in degrees (revolute) or metres, empty cells where unknown.
fn csv(robot: &Robot) -> Result<String> {
    let mut names = vec!["joint", "name", "type", "mass", "lower", "upper", "tau_max"];
    if robot.coupling.is_some() {
        names.extend(["multiplier", "offset"]);
    }
    let rows = robot
        .chain_follows()
        .map(|(j, f)| {
            let (lo, hi) = shown_limits(j).unzip();
            let mut row = vec![
                Cell::Text((f.coordinate + 1).to_string()),
                Cell::Text(j.name.clone()),
                Cell::Text(j.kind.name().into()),
                Cell::Number(j.mass),
                lo.into(),
                hi.into(),
                j.tau_max.into(),
            ];
            if robot.coupling.is_some() {
                let offset = statics::AngleUnit::Degrees.joint_to_user(j.kind, f.offset);
                row.extend([Cell::Number(f.multiplier), Cell::Number(offset)]);
            }
            row
        })
        .collect();
    let report = Report {
        machine: Machine::Rows(Rows {
            names: names.iter().map(|n| n.to_string()).collect(),
            rows,
        }),
        table: String::new(),
        warnings: Vec::new(),
    };
    Ok(report.render(Format::Csv)?)
}

pub fn run(args: &CheckArgs) -> Result<String> {
    let robot = args.robot.load()?;
    let p = args.output.precision();
    Ok(match args.output.format.into() {
        Format::Json => format!("{}\n", json(&robot)),
        Format::Csv => csv(&robot)?,
        Format::Table => summary(&robot, p),
    })
}

fn summary(robot: &Robot, p: usize) -> String {
    let driven = robot
        .joints
        .iter()
        .any(|j| j.drive != statics::model::Drive::default());
    let mut header = vec![
        "joint",
        "name",
        "type",
        "axis",
        "mass (kg)",
        "com (m, joint frame)",
        "limits",
        "tau_max",
    ];
    if driven {
        header.push("drive (N, kt, eta, friction)");
    }
    if robot.coupling.is_some() {
        header.push("moves as");
    }
    let mut t = table::new(&header, 4);
    let last = robot.chain().len().saturating_sub(1);
    let end_effector = robot.sensor.as_ref().map_or(0.0, |s| s.mass);
    for (k, (j, f)) in robot.chain_follows().enumerate() {
        let i = f.coordinate;
        let d = &j.drive;
        let drive = format!(
            "{}:1, {}, {} %, +/-{} {}",
            number(d.gear_ratio),
            d.torque_constant.map_or("no kt".into(), |k| format!(
                "{} {}/A",
                number(k),
                j.kind.effort_unit()
            )),
            number(d.efficiency * 100.0),
            number(d.friction),
            j.kind.effort_unit()
        );
        let mut row = vec![
            format!("{}", i + 1),
            j.name.clone(),
            j.kind.name().to_string(),
            axis_text(&j.axis),
            // The sensor's end-effector rides on the last link: its mass is in that link's.
            if k == last && end_effector > 0.0 {
                format!(
                    "{} (incl. {} end-effector)",
                    table::fixed(j.mass, p),
                    table::fixed(end_effector, p)
                )
            } else {
                table::fixed(j.mass, p)
            },
            statics::report::text::tuple(j.com.as_slice(), p),
            limits_text(j, p),
            match (j.tau_min, j.tau_max) {
                (Some(lo), Some(hi)) => format!(
                    "{} / {} {}",
                    table::fixed(lo, p),
                    table::fixed(hi, p),
                    j.kind.effort_unit()
                ),
                (_, Some(v)) => format!("{} {}", table::fixed(v, p), j.kind.effort_unit()),
                _ => "-".into(),
            },
        ];
        if driven {
            row.push(drive);
        }
        if robot.coupling.is_some() {
            row.push(coupling::moves_as(robot, j, f, p));
        }
        t.add_row(row);
    }
    let g = robot.gravity;
    format!(
        "{}: ok\n{}{}convention: {}, {} joint{}, task space {}\ngravity: [{}, {}, {}] m/s^2, total link mass {} kg\ninverse kinematics: {}\n\n{t}\n{}",
        robot.name,
        robot.description.as_ref().map_or(String::new(), |d| format!("{d}\n")),
        robot.chain_ends.as_ref().map_or(String::new(), |c| format!(
            "chain: {} -> {} (axes in each joint's frame; masses of every link each joint carries)\ntip: {}\n",
            c.root, c.tip, c.tip_rule
        )),
        robot.convention,
        robot.dof(),
        if robot.dof() == 1 { "" } else { "s" },
        robot.task_space,
        g.x,
        g.y,
        g.z,
        table::fixed(robot.total_mass(), p),
        statics::algo::ik::IkWorkspace::new(robot).method(),
        coupling::text(robot, p)
    )
}

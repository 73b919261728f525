//! Answers as reports: the named fields of CSV and JSON, and the people's view, for every
//! kind of [`Answer`]. Field names are the command line's output contract.

use super::table::{self, compact, fixed};
use super::text::{percent, tuple, wrench_rows, Style};
use super::{json_number, Cell, Machine, Record, Report, Rows};
use crate::algo::torques::{Gravity, Load};
use crate::error::{Error, Result};
use crate::model::{Frame, GravityBlind, Robot};
use crate::query::warnings::{conditioning_warning, outside_limits};
use crate::query::{Answer, Query, TorquesAnswer};
use serde_json::{json, Value};

fn record_report(record: Record, table: String) -> Report {
    Report {
        machine: Machine::Record(record),
        table,
        warnings: Vec::new(),
    }
}

/// The report of `answer`, the answer to `query` on `robot`. Joint values outside the
/// robot's limits come with a warning each.
///
/// ```
/// use statics::report::{report, Format, Style};
/// use statics::{builtin, AngleUnit, Evaluator, Joints, Query};
/// let robot = builtin::load("planar-3r")?;
/// let joints = Joints::given(&robot, vec![61.9974, -105.0701, -46.9273], AngleUnit::Degrees)?;
/// let query = Query::torques(joints, vec![0.0, -10.0, 0.0]);
/// let answer = Evaluator::new(&robot).answer(&query)?;
/// let csv = report(&robot, &query, &answer, &Style::default())?.render(Format::Csv)?;
/// assert!(csv.starts_with("q1,q2,q3,tau1,tau2,tau3,g1,g2,g3\n61.9974,-105.0701,-46.9273,-5.99999"));
/// # Ok::<(), statics::Error>(())
/// ```
pub fn report(robot: &Robot, query: &Query, answer: &Answer, style: &Style) -> Result<Report> {
    let mut r = report_answer(robot, query, answer, style)?;
    let mut warnings = outside_limits(robot, answer, style.unit);
    warnings.append(&mut r.warnings);
    r.warnings = warnings;
    Ok(r)
}

fn report_answer(robot: &Robot, query: &Query, answer: &Answer, style: &Style) -> Result<Report> {
    let p = style.precision;
    Ok(match (query, answer) {
        (
            Query::Torques {
                wrench, frame, load, ..
            },
            Answer::Torques(a),
        ) => torques(robot, wrench, *frame, *load, a, style),
        (Query::Wrench { tau, frame, .. }, Answer::Wrench(a)) => {
            let mut record = Record::new();
            let t = wrench_rows(robot, a.solution.x.as_slice(), a.err.as_deref(), &mut record, p);
            let cond = a.solution.condition;
            record.push_unbounded("cond", cond);
            let text = format!(
                "Wrench exerted by the tool of {} at q = {} ({} frame), from tau = {}\n\n{t}\n\ncondition number of J: {}\n",
                robot.name,
                tuple(&a.at.shown, p),
                frame,
                tuple(tau, p),
                compact(cond)
            );
            let mut r = record_report(record, text);
            r.warnings
                .extend(conditioning_warning(cond, style.max_cond, "here"));
            r
        }
        (Query::Mass { .. }, Answer::Mass(a)) => super::weighing::report(robot, a, style)?,
        (Query::Jacobian { frame, .. }, Answer::Jacobian(a)) => jacobian(robot, *frame, a, p),
        (Query::Fk { .. }, Answer::Fk(a)) => {
            let angle = |v: f64| style.unit.joint_to_user(crate::model::JointKind::Revolute, v);
            let unit = style.unit.angle_symbol();
            let mut rows: Vec<(&str, f64, &str)> = Vec::new();
            for (name, v) in ["x", "y", "z"].iter().zip(a.tool.translation.vector.iter()) {
                rows.push((name, *v, "m"));
            }
            for (name, v) in ["roll", "pitch", "yaw"].iter().zip(a.rpy) {
                rows.push((name, angle(v), unit));
            }
            if let Some(phi) = a.phi {
                rows.push(("phi", angle(phi), unit));
            }
            let mut record = Record::new();
            let mut t = table::new(&["component", "value", "unit"], 1);
            for (name, v, unit) in &rows {
                record.push(*name, *v);
                t.add_row(vec![name.to_string(), fixed(*v, p), unit.to_string()]);
            }
            let text = format!(
                "Tool pose of {} at q = {} (world frame; R = Rz(yaw) Ry(pitch) Rx(roll))\n\n{t}\n",
                robot.name,
                tuple(&a.at.shown, p)
            );
            record_report(record, text)
        }
        (Query::Ik { .. }, Answer::Ik(a)) => super::solutions::ik(robot, a, style),
        (
            Query::Capacity {
                direction,
                frame,
                payload,
                ..
            },
            Answer::Capacity(a),
        ) => super::solutions::capacity(robot, direction, *frame, *payload, a, p),
        (Query::Sensor { reading, frame, .. }, Answer::Sensor(a)) => {
            let mut record = Record::new();
            for (i, v) in a.at.shown.iter().enumerate() {
                record.push(format!("q{}", i + 1), *v);
            }
            let t = wrench_rows(robot, &a.wrench, None, &mut record, p);
            let text = format!(
                "Contact wrench the tool of {} exerts at q = {} ({} frame, at the tool point), from the reading {} (sensor axes; bias and end-effector weight removed)\n\n{t}\n",
                robot.name,
                tuple(&a.at.shown, p),
                frame,
                tuple(reading, p)
            );
            record_report(record, text)
        }
        (Query::Stiffness { frame, .. }, Answer::Stiffness(a)) => {
            super::stiffness::report(robot, *frame, a, style)
        }
        (Query::Polytope { frame, load, .. }, Answer::Polytope(a)) => {
            super::polytope::polytope(robot, *frame, *load, a, p)
        }
        (Query::Ellipsoid { frame, length, .. }, Answer::Ellipsoid(a)) => {
            super::solutions::ellipsoid(robot, *frame, *length, a, p)
        }
        _ => return Err(Error::input("the answer does not belong to the query")),
    })
}

/// The record of a torques answer: q, tau, G, utilisation, currents and their bands, and
/// the wrench in world axes where it was given in tool axes.
fn torques_record(robot: &Robot, a: &TorquesAnswer) -> Record {
    let mut record = Record::new();
    for (i, v) in a.at.shown.iter().enumerate() {
        record.push(format!("q{}", i + 1), *v);
    }
    for (i, v) in a.tau.iter().enumerate() {
        record.push(format!("tau{}", i + 1), *v);
    }
    for (i, v) in a.gravity.iter().enumerate() {
        record.push(format!("g{}", i + 1), *v);
    }
    for (i, u) in a.utilisation.iter().enumerate() {
        if let Some(u) = u {
            record.push(format!("util{}", i + 1), *u);
        }
    }
    for (i, c) in a.currents.iter().flatten().enumerate() {
        record.push(format!("i{}", i + 1), *c);
    }
    for (i, (lo, hi)) in a.current_bands.iter().flatten().enumerate() {
        record.push(format!("i{}_min", i + 1), *lo);
        record.push(format!("i{}_max", i + 1), *hi);
    }
    let comps = robot.task_space.components();
    for (c, v) in comps.iter().zip(a.wrench_world.iter().flatten()) {
        record.push(format!("{}_world", c.wrench_name()), *v);
    }
    record
}

/// The torques as a record (`q`, `tau`, `g`, `util` fields) and a table per joint.
fn torques(
    robot: &Robot,
    wrench: &[f64],
    frame: Frame,
    load: Load,
    a: &TorquesAnswer,
    style: &Style,
) -> Report {
    let p = style.precision;
    let record = torques_record(robot, a);
    let comps = robot.task_space.components();
    let force: Vec<String> = robot
        .task_space
        .components()
        .iter()
        .zip(wrench)
        .map(|(c, v)| format!("{} = {} {}", c.wrench_name(), fixed(*v, p), c.wrench_unit()))
        .collect();
    let blind = robot.gravity_blind();
    let gravity = match (load.gravity, load.payload > 0.0, blind) {
        (Gravity::Off, ..) => "gravity off".to_string(),
        (Gravity::On, _, Some(GravityBlind::OutOfPlane)) => {
            "gravity out of the arm's plane: G = 0".to_string()
        }
        (Gravity::On, false, Some(GravityBlind::NoMass)) => "no link has mass: G = 0".to_string(),
        (Gravity::On, false, None) => "with gravity".to_string(),
        (Gravity::On, true, _) if load.payload_com != [0.0; 3] => format!(
            "with gravity and a {} kg payload centred at {} m from the tool point (tool axes)",
            fixed(load.payload, p),
            tuple(&load.payload_com, p)
        ),
        (Gravity::On, true, _) => format!("with gravity and a {} kg payload", fixed(load.payload, p)),
    };
    let limited = a.utilisation.iter().any(Option::is_some);
    let mut header = vec!["joint", "type", "q", "tau", "unit", "of which gravity"];
    if limited {
        header.push("of tau_max");
    }
    if a.currents.is_some() {
        header.push("current (A)");
        header.push("within friction (A)");
    }
    let mut t = table::new(&header, 2);
    for (i, j) in robot.joints.iter().enumerate() {
        let mut row = vec![
            j.name.clone(),
            j.kind.name().to_string(),
            format!("{} {}", fixed(a.at.shown[i], p), style.unit.joint_symbol(j.kind)),
            fixed(a.tau[i], p),
            j.kind.effort_unit().to_string(),
            fixed(a.gravity[i], p),
        ];
        if limited {
            row.push(a.utilisation[i].map_or("-".into(), percent));
        }
        if let Some(c) = &a.currents {
            row.push(fixed(c[i], p));
        }
        if let Some(b) = &a.current_bands {
            row.push(format!("[{}, {}]", fixed(b[i].0, p), fixed(b[i].1, p)));
        }
        t.add_row(row);
    }
    let world = match &a.wrench_world {
        Some(w) => {
            let parts: Vec<String> = comps
                .iter()
                .zip(w)
                .map(|(c, v)| format!("{} = {} {}", c.wrench_name(), fixed(*v, p), c.wrench_unit()))
                .collect();
            format!("\nF (world frame): {}", parts.join(", "))
        }
        None => String::new(),
    };
    let text = format!(
        "Joint torques of {} at q = {}, {}\nF ({} frame): {}{world}\n\n{t}\n",
        robot.name,
        tuple(&a.at.shown, p),
        gravity,
        frame,
        force.join(", ")
    );
    let mut r = record_report(record, text);
    r.warnings = a.over_limits(robot);
    if load.gravity == Gravity::On
        && blind == Some(GravityBlind::OutOfPlane)
        && robot.gravity_default
        && (robot.total_mass() > 0.0 || load.payload > 0.0)
    {
        let g = robot.gravity;
        r.warnings.push(format!(
            "G is zero: the default gravity [{}, {}, {}] m/s^2 (the robot file states none) is perpendicular to the plane {} moves in, although it carries mass; \
             for an arm in a vertical plane, write `gravity: [0, -9.81, 0]` in the robot file; for a horizontal arm, `gravity: [0, 0, -9.81]` says it is meant",
            g.x, g.y, g.z, robot.name
        ));
    }
    r
}

fn jacobian(robot: &Robot, frame: Frame, a: &crate::query::JacobianAnswer, p: usize) -> Report {
    let j = &a.matrix;
    let comps = robot.task_space.components();
    let cols: Vec<String> = (1..=robot.dof()).map(|i| format!("q{i}")).collect();
    let rows: Vec<Value> = (0..j.nrows())
        .map(|r| Value::Array(j.row(r).iter().map(|v| json_number(*v)).collect()))
        .collect();
    let doc = json!({
        "frame": frame.to_string(),
        "rows": comps.iter().map(|c| c.name()).collect::<Vec<_>>(),
        "columns": cols,
        "jacobian": rows,
        // null when infinite (a singular configuration): JSON has no infinity.
        "condition_number": json_number(a.condition),
        "manipulability": json_number(a.manipulability),
    });
    let mut names = vec!["row".to_string()];
    names.extend(cols.iter().cloned());
    let csv = Rows {
        names,
        rows: comps
            .iter()
            .enumerate()
            .map(|(r, c)| {
                let mut row = vec![Cell::Text(c.name().into())];
                row.extend(j.row(r).iter().map(|v| Cell::Number(*v)));
                row
            })
            .collect(),
    };
    let mut header = vec!["row"];
    header.extend(cols.iter().map(String::as_str));
    let mut jt = table::new(&header, 1);
    for (r, c) in comps.iter().enumerate() {
        let mut row = vec![c.name().to_string()];
        row.extend(j.row(r).iter().map(|v| fixed(*v, p)));
        jt.add_row(row);
    }
    let mut header = vec!["joint"];
    header.extend(comps.iter().map(|c| c.name()));
    let mut jtt = table::new(&header, 1);
    for (i, joint) in robot.joints.iter().enumerate() {
        let mut row = vec![joint.name.clone()];
        row.extend(j.column(i).iter().map(|v| fixed(*v, p)));
        jtt.add_row(row);
    }
    let text = format!(
        "Jacobian of {} at q = {} ({frame} frame; rows: task components, columns: joints;\n\
         units m/rad or m/m for x y z, rad/rad for rx ry rz)\n\n{jt}\n\n\
         Transpose J^T (rows: joints), as in tau = J^T F:\n\n{jtt}\n\n\
         condition number: {}\nmanipulability: {}\n",
        robot.name,
        tuple(&a.at.shown, p),
        compact(a.condition),
        compact(a.manipulability)
    );
    Report {
        machine: Machine::Document { json: doc, csv },
        table: text,
        warnings: Vec::new(),
    }
}

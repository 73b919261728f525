//! Reports of the answers that are lists or shapes rather than one record's worth of
//! numbers: inverse kinematics solutions, force capacity, the force ellipsoid.

use super::table::{self, compact, fixed};
use super::text::{percent, tuple, Style};
use super::{json_number, number, Cell, Machine, Record, Report, Rows};
use crate::model::{Frame, Robot};
use crate::query::{CapacityAnswer, EllipsoidAnswer, IkAnswer};
use serde_json::{json, Map, Value};

/// Every solution: `q1..qn` with the residuals.
pub(crate) fn ik(robot: &Robot, a: &IkAnswer, style: &Style) -> Report {
    let p = style.precision;
    let method = if a.closed_form { "closed form" } else { "numerical" };
    let names: Vec<String> = (1..=robot.dof()).map(|i| format!("q{i}")).collect();
    let shown: Vec<Vec<f64>> = a
        .solutions
        .iter()
        .map(|s| style.unit.to_user(robot, &s.q))
        .collect();
    let list: Vec<Value> = a
        .solutions
        .iter()
        .zip(&shown)
        .map(|(s, q)| {
            let mut obj = Map::new();
            for (name, v) in names.iter().zip(q) {
                obj.insert(name.clone(), json_number(*v));
            }
            obj.insert("position_error".into(), json_number(s.position_error));
            obj.insert("orientation_error".into(), json_number(s.orientation_error));
            Value::Object(obj)
        })
        .collect();
    let chosen = |k: usize| k == 0 && a.chosen_first;
    let list: Vec<Value> = list
        .into_iter()
        .enumerate()
        .map(|(k, mut v)| {
            if let Value::Object(o) = &mut v {
                o.insert("chosen".into(), Value::Bool(chosen(k)));
            }
            v
        })
        .collect();
    let mut columns = vec!["solution".to_string()];
    columns.extend(names.iter().cloned());
    columns.extend([
        "position_error".to_string(),
        "orientation_error".to_string(),
        "chosen".to_string(),
    ]);
    let rows = a
        .solutions
        .iter()
        .zip(&shown)
        .enumerate()
        .map(|(k, (s, q))| {
            let mut row = vec![Cell::Text((k + 1).to_string())];
            row.extend(q.iter().map(|v| Cell::Number(*v)));
            row.extend([Cell::Number(s.position_error), Cell::Number(s.orientation_error)]);
            row.push(Cell::Text(chosen(k).to_string()));
            row
        })
        .collect();
    let mut header: Vec<String> = vec!["solution".into()];
    for (name, j) in names.iter().zip(&robot.joints) {
        header.push(format!("{name} ({})", style.unit.joint_symbol(j.kind)));
    }
    header.push("position error (m)".into());
    header.push("orientation error (rad)".into());
    header.push("chosen".into());
    let header_refs: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = table::new(&header_refs, 1);
    for (k, (s, q)) in a.solutions.iter().zip(&shown).enumerate() {
        let mut row = vec![format!("{}", k + 1)];
        row.extend(q.iter().map(|v| fixed(*v, p)));
        row.push(compact(s.position_error));
        row.push(compact(s.orientation_error));
        row.push(if chosen(k) { "yes".into() } else { String::new() });
        t.add_row(row);
    }
    let text = ik_heading(robot, a, style, method, &t);
    Report {
        machine: Machine::Document {
            json: Value::Array(list),
            csv: Rows { names: columns, rows },
        },
        table: text,
        warnings: if a.singular {
            vec!["the pose is singular (the wrist's axes aligned, or the wrist centre on the first axis): a joint \
                  angle is free there, and each solution listed stands for a family, with the free angle at 0"
                .to_string()]
        } else {
            Vec::new()
        },
    }
}

/// The heading and table of an IK report.
fn ik_heading(robot: &Robot, a: &IkAnswer, style: &Style, method: &str, t: &comfy_table::Table) -> String {
    let n = a.solutions.len();
    let order = if robot.home.is_some() {
        "nearest to the seed (else the home configuration) first"
    } else {
        "nearest to the seed (else to all joints at zero) first"
    };
    if a.redundant {
        format!(
            "Inverse kinematics of {} for {} ({method}): the arm is redundant ({} joints for {} task components), so \
             the pose has a continuum of solutions;\n{n} well-separated representatives, {order}\n\n{t}\n",
            robot.name,
            style.pose_text.as_deref().unwrap_or(""),
            robot.dof(),
            robot.task_space.len()
        )
    } else {
        format!(
            "Inverse kinematics of {} for {} ({method}): {n} solution{}\n\n{t}\n",
            robot.name,
            style.pose_text.as_deref().unwrap_or(""),
            if n == 1 { "" } else { "s" }
        )
    }
}

/// Capacity along a direction, per-joint utilisation, and the payload capacity.
pub(crate) fn capacity(
    robot: &Robot,
    d: &[f64],
    frame: Frame,
    payload: f64,
    a: &CapacityAnswer,
    p: usize,
) -> Report {
    let cap = &a.capacity;
    let comps = robot.task_space.components();
    let used: Vec<_> = comps
        .iter()
        .zip(d)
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
    record.push_integer("limiting_joint", cap.limiting_joint + 1);
    for (i, u) in cap.utilisation.iter().enumerate() {
        record.push(format!("util{}", i + 1), *u);
    }
    if let Some((mass, pc)) = &a.payload {
        record.push("payload_capacity", *mass);
        record.push_integer("payload_limiting_joint", pc.limiting_joint + 1);
    }
    let dir: Vec<String> = comps
        .iter()
        .zip(d)
        .map(|(c, v)| format!("{} = {}", c.wrench_name(), fixed(*v, p)))
        .collect();
    let lim = &robot.joints[cap.limiting_joint];
    let mut t = table::new(&["joint", "tau_max", "of tau_max at capacity"], 1);
    for (j, u) in robot.joints.iter().zip(&cap.utilisation) {
        t.add_row(vec![
            j.name.clone(),
            match j.tau_min {
                Some(lo) => format!(
                    "{} / {} {}",
                    fixed(lo, p),
                    fixed(j.tau_max.unwrap_or(0.0), p),
                    j.kind.effort_unit()
                ),
                None => format!("{} {}", fixed(j.tau_max.unwrap_or(0.0), p), j.kind.effort_unit()),
            },
            percent(*u),
        ]);
    }
    let held_text = a.payload.as_ref().map_or(String::new(), |(mass, pc)| {
        format!(
            "heaviest payload held still here: {} kg (limited by joint {}, {})\n",
            fixed(*mass, p),
            pc.limiting_joint + 1,
            robot.joints[pc.limiting_joint].name
        )
    });
    let payload_text = if payload > 0.0 {
        format!(", holding {} kg", fixed(payload, p))
    } else {
        String::new()
    };
    let largest = if unit.starts_with('(') {
        format!(
            "largest multiple of the direction as given (forces and moments together have no one length, so it \
             is not normalised): {}",
            fixed(cap.magnitude, p)
        )
    } else {
        format!("largest magnitude: {} {unit}", fixed(cap.magnitude, p))
    };
    let text = format!(
        "Capacity of {} at q = {} along ({}) ({frame} frame{payload_text}):\n\
         {largest}, limited by joint {} ({})\n{held_text}\n{t}\n",
        robot.name,
        tuple(&a.at.shown, p),
        dir.join(", "),
        cap.limiting_joint + 1,
        lim.name
    );
    Report {
        machine: Machine::Record(record),
        table: text,
        warnings: Vec::new(),
    }
}

/// The ellipsoid as a JSON document.
fn ellipsoid_json(
    robot: &Robot,
    frame: Frame,
    length: Option<f64>,
    e: &crate::algo::ellipsoid::Ellipsoid,
) -> Value {
    let comps = robot.task_space.components();
    let axes: Vec<Value> = e
        .axes
        .iter()
        .map(|x| {
            json!({
                "direction": x.direction.iter().map(|v| json_number(*v)).collect::<Vec<_>>(),
                // null along a singular direction: JSON has no infinity.
                "force_per_effort": json_number(x.force_per_effort),
                "sigma": json_number(x.sigma),
            })
        })
        .collect();
    json!({
        "frame": frame.to_string(),
        "components": comps.iter().map(|c| c.wrench_name()).collect::<Vec<_>>(),
        "axes": axes,
        "manipulability": json_number(e.manipulability),
        "condition_number": json_number(e.condition),
        "singular": e.singular,
        "length": length.map(json_number),
    })
}

/// The ellipsoid's axes, manipulability and conditioning.
pub(crate) fn ellipsoid(
    robot: &Robot,
    frame: Frame,
    length: Option<f64>,
    a: &EllipsoidAnswer,
    p: usize,
) -> Report {
    let e = &a.ellipsoid;
    let comps = robot.task_space.components();
    let doc = ellipsoid_json(robot, frame, length, e);
    // With a characteristic length the moment components are m / L.
    let comp_name = |c: &crate::model::Component| match (length, c.is_linear()) {
        (Some(_), false) => format!("{}_per_length", c.wrench_name()),
        _ => c.wrench_name().to_string(),
    };
    let mut names = vec!["axis".to_string()];
    names.extend(comps.iter().map(comp_name));
    names.extend(["force_per_effort".to_string(), "sigma".to_string()]);
    let rows = e
        .axes
        .iter()
        .enumerate()
        .map(|(k, x)| {
            let mut row = vec![Cell::Text((k + 1).to_string())];
            row.extend(x.direction.iter().map(|v| Cell::Number(*v)));
            row.extend([Cell::Number(x.force_per_effort), Cell::Number(x.sigma)]);
            row
        })
        .collect();
    let mut head: Vec<String> = vec!["axis".into()];
    head.extend(comps.iter().map(|c| match (length, c.is_linear()) {
        (Some(_), false) => format!("{}/L", c.wrench_name()),
        _ => c.wrench_name().to_string(),
    }));
    head.push("wrench per unit effort".into());
    head.push("sigma".into());
    let head: Vec<&str> = head.iter().map(String::as_str).collect();
    let mut t = table::new(&head, 1);
    for (k, x) in e.axes.iter().enumerate() {
        let mut row = vec![format!("{}", k + 1)];
        row.extend(x.direction.iter().map(|v| fixed(*v, p)));
        row.push(compact(x.force_per_effort));
        row.push(compact(x.sigma));
        t.add_row(row);
    }
    let mixed = comps.iter().any(|c| c.is_linear()) && comps.iter().any(|c| !c.is_linear());
    let units = match (length, mixed) {
        (Some(l), _) => format!(
            ";\nmoments divided by L = {} m, so every component is in N",
            number(l)
        ),
        (None, true) => {
            ";\nforces in N and moments in N m, unscaled (a length L compares them at a lever arm L)".into()
        }
        (None, false) => String::new(),
    };
    let text = format!(
        "Force ellipsoid of {} at q = {} ({frame} frame): the wrenches balanced by joint efforts of unit norm,\n\
         F^T (J J^T) F <= 1; axes from the most force per unit effort to the least{units}\n\n{t}\n\n\
         manipulability sqrt(det(J J^T)): {}\ncondition number: {}{}\n",
        robot.name,
        tuple(&a.at.shown, p),
        compact(e.manipulability),
        compact(e.condition),
        if e.singular { "\nsingular configuration" } else { "" }
    );
    let mut warnings = Vec::new();
    if e.singular {
        warnings.push(format!(
            "{} is at a singular configuration: along the first axis it balances any wrench without joint effort, \
             and cannot move",
            robot.name
        ));
    }
    Report {
        machine: Machine::Document {
            json: doc,
            csv: Rows { names, rows },
        },
        table: text,
        warnings,
    }
}

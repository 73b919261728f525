//! The report of a stiffness query: the tool's compliance and stiffness matrices, its
//! principal stiffnesses and, under a wrench, the joints' and the tool's deflection.

use super::table::{self, fixed};
use super::text::{tuple, Style};
use super::{json_number, Cell, Machine, Report, Rows};
use crate::algo::stiffness::Deflection;
use crate::model::{Frame, JointKind, Robot};
use crate::query::StiffnessAnswer;
use nalgebra::DMatrix;
use serde_json::{json, Map, Value};

fn matrix_json(m: &DMatrix<f64>) -> Value {
    Value::Array(
        (0..m.nrows())
            .map(|r| Value::Array(m.row(r).iter().map(|v| json_number(*v)).collect()))
            .collect(),
    )
}

fn matrix_table(names: &[&str], m: &DMatrix<f64>, p: usize) -> String {
    let mut header = vec![""];
    header.extend(names);
    let mut t = table::new(&header, 1);
    for (r, name) in names.iter().enumerate() {
        let mut row = vec![name.to_string()];
        row.extend(m.row(r).iter().map(|v| format!("{v:.p$e}")));
        t.add_row(row);
    }
    t.to_string()
}

/// The reference point as given: x, y for a planar arm, else x, y, z.
fn point_of(robot: &Robot, c: &crate::algo::stiffness::Compliance) -> Vec<f64> {
    c.at[..if robot.planar { 2 } else { 3 }].to_vec()
}

/// The centre of compliance in words, and the coupling there.
fn centre_text(c: &crate::algo::stiffness::Compliance, frame: Frame, p: usize) -> String {
    match (&c.centre, &c.coupling_at_centre) {
        (Ok(r), Some(b)) => {
            let m = DMatrix::from_fn(3, 3, |i, k| b[(i, k)]);
            format!(
                "\ncentre of compliance: {} m from the reference point ({frame} axes): there a force gives pure \
                 translation and a moment pure rotation, but for the coupling (m/(N m), symmetric there; zero for an \
                 ideal RCC):\n\n{}\n",
                tuple(r, p),
                matrix_table(&["x", "y", "z"], &m, p)
            )
        }
        (Ok(r), None) => format!(
            "\ncentre of compliance: {} m from the reference point ({frame} axes): a force through it gives pure \
             translation, a moment pure rotation\n",
            tuple(r, p)
        ),
        (Err(why), _) => format!("\ncentre of compliance: none ({why})\n"),
    }
}

/// `dx`, `drz`, ... for a task component's motion.
fn motion_name(component: &str) -> String {
    format!("d{component}")
}

/// The matrices' JSON document (the flat fields are added by the caller).
fn document(robot: &Robot, frame: Frame, c: &crate::algo::stiffness::Compliance) -> Map<String, Value> {
    let comps: Vec<&str> = robot.task_space.components().iter().map(|c| c.name()).collect();
    let principal: Vec<Value> = c
        .principal
        .iter()
        .map(|(k, d)| json!({"stiffness": json_number(*k), "direction": d}))
        .collect();
    let mut doc = Map::new();
    doc.insert("frame".into(), json!(frame.to_string()));
    doc.insert("rows".into(), json!(comps));
    doc.insert("compliance".into(), matrix_json(&c.compliance));
    doc.insert(
        "stiffness".into(),
        c.stiffness.as_ref().map_or(Value::Null, matrix_json),
    );
    doc.insert("principal".into(), Value::Array(principal));
    doc.insert("at".into(), json!(point_of(robot, c)));
    doc.insert("device".into(), json!(c.device));
    doc.insert(
        "centre_of_compliance".into(),
        c.centre.as_ref().map_or(Value::Null, |r| {
            json!(r.iter().map(|v| json_number(*v)).collect::<Vec<_>>())
        }),
    );
    if !robot.planar {
        let coupling = c
            .coupling_at_centre
            .as_ref()
            .map(|b| DMatrix::from_fn(3, 3, |r, k| b[(r, k)]));
        doc.insert(
            "coupling_at_centre".into(),
            coupling.as_ref().map_or(Value::Null, matrix_json),
        );
    }
    doc
}

pub(crate) fn report(robot: &Robot, frame: Frame, a: &StiffnessAnswer, style: &Style) -> Report {
    let p = style.precision;
    let comps: Vec<&str> = robot.task_space.components().iter().map(|c| c.name()).collect();
    let c = &a.compliance;
    let mut doc = document(robot, frame, c);
    // Flat fields, for CSV too: the principal stiffnesses, then the deflection.
    let mut names: Vec<String> = (1..=c.principal.len()).map(|k| format!("k{k}")).collect();
    let mut cells: Vec<Cell> = c.principal.iter().map(|(k, _)| Cell::Number(*k)).collect();
    // The units the matrices hold: forces and moments both, or one kind alone.
    let kinds = robot.task_space.components();
    let (forces, moments) = (
        kinds.iter().any(|k| k.is_linear()),
        kinds.iter().any(|k| !k.is_linear()),
    );
    let (c_units, k_units) = match (forces, moments) {
        (true, true) => (
            "SI units with radians: m/N, m/(N m), rad/(N m)",
            "N/m, N/rad, N m/m, N m/rad",
        ),
        (true, false) => ("m/N", "N/m"),
        _ => ("rad/(N m)", "N m/rad"),
    };
    let point = point_of(robot, c);
    let about = if point.iter().all(|v| *v == 0.0) {
        "about the tool point".to_string()
    } else {
        format!(
            "about the point {} m from the tool point in tool axes",
            tuple(&point, p)
        )
    };
    let with = if c.device {
        "joint springs and the compliant device in series"
    } else {
        "joint springs"
    };
    let mut text = format!(
        "Tool compliance of {} at q = {} ({with}; {about}, {frame} axes; {c_units})\n\n{}\n",
        robot.name,
        tuple(&a.at.shown, p),
        matrix_table(&comps, &c.compliance, p)
    );
    match &c.stiffness {
        Some(k) => text += &format!("\nStiffness K_x = C^-1 ({k_units}):\n\n{}\n", matrix_table(&comps, k, p)),
        None => text += "\nStiffness: none, C is singular: the tool is rigid along some direction (no compliant joint moves it that way)\n",
    }
    let mut pt = table::new(&["principal stiffness", "direction"], 1);
    for (k, d) in &c.principal {
        let dir: Vec<String> = d.iter().map(|v| fixed(*v, p)).collect();
        pt.add_row(vec![
            if k.is_finite() {
                format!("{k:.p$e}")
            } else {
                "rigid".into()
            },
            format!("[{}]", dir.join(", ")),
        ]);
    }
    let note = if forces && moments {
        "\n(the matrix mixes N/m and N m/rad: a direction mixes forces and moments)"
    } else {
        ""
    };
    text += &format!("\n{pt}{note}\n");
    text += &centre_text(c, frame, p);
    if let Some(d) = &a.deflection {
        text += &deflection(robot, &comps, d, style, &mut names, &mut cells, &mut doc);
    }
    for (name, cell) in names.iter().zip(&cells) {
        if let Cell::Number(v) = cell {
            doc.insert(name.clone(), json_number(*v));
        }
    }
    matrix_columns(robot, &comps, c, &mut names, &mut cells);
    Report {
        machine: Machine::Document {
            json: Value::Object(doc),
            csv: Rows {
                names,
                rows: vec![cells],
            },
        },
        table: text,
        warnings: Vec::new(),
    }
}

/// CSV also carries what the JSON holds as arrays: the compliance matrix entry by entry
/// (`c_<row>_<column>`) and the centre of compliance (empty where there is none).
fn matrix_columns(
    robot: &Robot,
    comps: &[&str],
    c: &crate::algo::stiffness::Compliance,
    names: &mut Vec<String>,
    cells: &mut Vec<Cell>,
) {
    for (r, row) in comps.iter().enumerate() {
        for (k, col) in comps.iter().enumerate() {
            names.push(format!("c_{row}_{col}"));
            cells.push(Cell::Number(c.compliance[(r, k)]));
        }
    }
    let axes: &[&str] = if robot.planar {
        &["x", "y"]
    } else {
        &["x", "y", "z"]
    };
    for (i, axis) in axes.iter().enumerate() {
        names.push(format!("centre_{axis}"));
        cells.push(
            c.centre
                .as_ref()
                .ok()
                .and_then(|r| r.get(i))
                .map_or(Cell::Empty, |v| Cell::Number(*v)),
        );
    }
}

/// The deflection's fields (appended to `names`, `cells` and `doc`) and its tables.
fn deflection(
    robot: &Robot,
    comps: &[&str],
    d: &Deflection,
    style: &Style,
    names: &mut Vec<String>,
    cells: &mut Vec<Cell>,
    doc: &mut Map<String, Value>,
) -> String {
    let p = style.precision;
    let angle = |kind: JointKind, v: f64| style.unit.joint_to_user(kind, v);
    let comp_value = |name: &str, v: f64| match name {
        "rx" | "ry" | "rz" => angle(JointKind::Revolute, v),
        _ => v,
    };
    let mut dt = table::new(&["joint", "dq", "dq with K_g = 0", "unit"], 1);
    for (i, j) in robot.joints.iter().enumerate() {
        let unit = style.unit.joint_symbol(j.kind);
        names.push(format!("dq{}", i + 1));
        cells.push(Cell::Number(angle(j.kind, d.dq[i])));
        dt.add_row(vec![
            j.name.clone(),
            fixed(angle(j.kind, d.dq[i]), p + 2),
            fixed(angle(j.kind, d.dq_classical[i]), p + 2),
            unit.to_string(),
        ]);
    }
    let mut xt = table::new(&["component", "motion", "with K_g = 0", "unit"], 1);
    let unit = style.unit.angle_symbol();
    for (k, name) in comps.iter().enumerate() {
        names.push(motion_name(name));
        cells.push(Cell::Number(comp_value(name, d.dx[k])));
        let u = if name.starts_with('r') { unit } else { "m" };
        xt.add_row(vec![
            motion_name(name),
            fixed(comp_value(name, d.dx[k]), p + 2),
            fixed(comp_value(name, d.dx_classical[k]), p + 2),
            u.to_string(),
        ]);
    }
    for (i, j) in robot.joints.iter().enumerate() {
        names.push(format!("dq{}_classical", i + 1));
        cells.push(Cell::Number(angle(j.kind, d.dq_classical[i])));
    }
    for (k, name) in comps.iter().enumerate() {
        names.push(format!("{}_classical", motion_name(name)));
        cells.push(Cell::Number(comp_value(name, d.dx_classical[k])));
    }
    doc.insert("loaded_compliance".into(), matrix_json(&d.loaded_compliance));
    doc.insert(
        "loaded_stiffness".into(),
        d.loaded_stiffness.as_ref().map_or(Value::Null, matrix_json),
    );
    format!(
        "\nDeflection under the environment's reaction -F (fixed in world axes; gravity is held by the controller, so this is the wrench's alone):\n\n{dt}\n\n{xt}\n"
    )
}

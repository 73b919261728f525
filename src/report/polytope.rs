//! The force polytope as a report: vertices and faces in JSON (CSV: one row per vertex), and
//! the people's view with the inscribed radius and the area or volume.

use super::table::{self, compact, fixed};
use super::text::tuple;
use super::{json_number, Cell, Machine, Report, Rows};
use crate::algo::polytope::{describe_overloads, Bound, Polytope};
use crate::algo::torques::{Gravity, Load};
use crate::model::{Component, Frame, Robot};
use crate::query::PolytopeAnswer;
use serde_json::{json, Value};

fn bound_name(b: Bound) -> &'static str {
    match b {
        Bound::Upper => "upper",
        Bound::Lower => "lower",
    }
}

/// The unit of a length in the components' space (N, N m, or a mix), and of its measure.
fn units(comps: &[Component]) -> (String, String) {
    let power = if comps.len() == 2 { "^2" } else { "^3" };
    if comps.iter().all(|c| c.is_linear()) {
        ("N".into(), format!("N{power}"))
    } else if comps.iter().all(|c| !c.is_linear()) {
        ("N m".into(), format!("(N m){power}"))
    } else {
        let product: Vec<&str> = comps.iter().map(|c| c.wrench_unit()).collect();
        ("(N and N m mixed)".into(), product.join(" x "))
    }
}

/// The polytope's JSON document.
pub fn polytope_json(p: &Polytope, frame: Frame) -> Value {
    let nums = |v: &[f64]| v.iter().map(|x| json_number(*x)).collect::<Vec<_>>();
    let faces: Vec<Value> = p
        .faces
        .iter()
        .map(|f| {
            json!({
                "joint": f.joint + 1,
                "bound": bound_name(f.bound),
                "normal": nums(&f.normal),
                "offset": json_number(f.offset),
                "vertices": f.vertices,
            })
        })
        .collect();
    let ellipsoid = p.ellipsoid.as_ref().map(|e| {
        json!({
            "centre": nums(&e.centre),
            "axes": e.axes.iter().map(|(semi, dir)| json!({"semi_axis": json_number(*semi), "direction": nums(dir)})).collect::<Vec<_>>(),
        })
    });
    let measure = if p.components.len() == 2 { "area" } else { "volume" };
    let mut doc = json!({
        "frame": frame.to_string(),
        "components": p.components.iter().map(|c| c.wrench_name()).collect::<Vec<_>>(),
        "vertices": p.vertices.iter().map(|v| nums(v)).collect::<Vec<_>>(),
        "faces": faces,
        "inscribed_radius": p.inscribed_radius.map(json_number),
        measure: json_number(p.measure),
        "limit_ellipsoid": ellipsoid,
    });
    if let Some(map) = doc.as_object_mut() {
        map.insert(
            "gravity_overloads".into(),
            json!(p.overloaded.iter().map(|o| o.joint + 1).collect::<Vec<_>>()),
        );
    }
    doc
}

/// The vertex and face tables for people.
fn tables(robot: &Robot, p: &Polytope, prec: usize) -> (comfy_table::Table, comfy_table::Table) {
    let comps = &p.components;
    let mut head: Vec<String> = vec!["vertex".into()];
    head.extend(
        comps
            .iter()
            .map(|c| format!("{} ({})", c.wrench_name(), c.wrench_unit())),
    );
    let head_refs: Vec<&str> = head.iter().map(String::as_str).collect();
    let mut vt = table::new(&head_refs, 0);
    for (k, v) in p.vertices.iter().enumerate() {
        let mut row = vec![k.to_string()];
        row.extend(v.iter().map(|x| fixed(*x, prec)));
        vt.add_row(row);
    }
    let mut ft = table::new(&["joint", "bound", "outward normal", "offset", "vertices"], 3);
    for f in &p.faces {
        ft.add_row(vec![
            format!("{} ({})", f.joint + 1, robot.joints[f.joint].name),
            bound_name(f.bound).to_string(),
            tuple(&f.normal, prec),
            fixed(f.offset, prec),
            f.vertices
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(" "),
        ]);
    }
    (vt, ft)
}

/// The report of a polytope answer.
pub(crate) fn polytope(robot: &Robot, frame: Frame, load: Load, a: &PolytopeAnswer, prec: usize) -> Report {
    let p = &a.polytope;
    let comps = &p.components;
    let (unit, measure_unit) = units(comps);
    let mut names = vec!["vertex".to_string()];
    names.extend(comps.iter().map(|c| c.wrench_name().to_string()));
    let rows: Vec<Vec<Cell>> = p
        .vertices
        .iter()
        .enumerate()
        .map(|(k, v)| {
            let mut row = vec![Cell::Text(k.to_string())];
            row.extend(v.iter().map(|x| Cell::Number(*x)));
            row
        })
        .collect();
    let (vt, ft) = tables(robot, p, prec);
    let held = match (load.gravity, load.payload > 0.0) {
        (Gravity::Off, _) => "no gravity".to_string(),
        (Gravity::On, false) => "gravity held".to_string(),
        (Gravity::On, true) => format!("gravity and {} kg held", fixed(load.payload, prec)),
    };
    let comp_names: Vec<&str> = comps.iter().map(|c| c.wrench_name()).collect();
    let radius = match p.inscribed_radius {
        Some(r) => format!(
            "inscribed radius: {} {unit} (the tool can exert this much in every direction of ({}))",
            compact(r),
            comp_names.join(", ")
        ),
        None => "inscribed radius: none (the origin is outside the polytope)".into(),
    };
    let measure = format!(
        "{}: {} {measure_unit}",
        if comps.len() == 2 { "area" } else { "volume" },
        compact(p.measure)
    );
    let ellipsoid = match &p.ellipsoid {
        Some(e) => format!(
            "limit-scaled force ellipsoid: centre {}, semi-axes {} {unit}",
            tuple(&e.centre, prec),
            e.axes
                .iter()
                .map(|(s, _)| compact(*s))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        None => "limit-scaled force ellipsoid: empty (no wrench brings the joints within it)".into(),
    };
    let order = if comps.len() == 2 {
        " (counter-clockwise)"
    } else {
        ""
    };
    let text = format!(
        "Force polytope of {} at q = {} ({frame} frame, {held}): every ({}) the tool can exert with each joint\n\
         within its tau_max, the other components zero; a face is the joint limit that bounds it\n\n\
         vertices{order}:\n{vt}\n\nfaces (normal . F = offset, vertices counter-clockwise from outside):\n{ft}\n\n\
         {radius}\n{measure}\n{ellipsoid}\n",
        robot.name,
        tuple(&a.at.shown, prec),
        comp_names.join(", "),
    );
    let mut warnings = Vec::new();
    if p.inscribed_radius.is_none() {
        warnings.push(format!(
            "gravity alone takes {} here: the polytope leaves out the origin (the arm \
             cannot hold itself without pushing), so it has no inscribed radius",
            describe_overloads(&p.overloaded, robot)
        ));
    }
    Report {
        machine: Machine::Document {
            json: polytope_json(p, frame),
            csv: Rows { names, rows },
        },
        table: text,
        warnings,
    }
}

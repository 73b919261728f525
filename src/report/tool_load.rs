//! Load checks and load diagrams as reports: a table for people, rows for CSV, a document
//! for JSON.

use super::{Cell, Machine, Report, Rows, Style};
use crate::algo::tool_load::{Body, Worst};
use crate::model::Robot;
use crate::output::tidy;
use serde_json::{json, Map, Value};

/// Where the poses of a check or a diagram came from, in words and for JSON.
#[derive(Debug, Clone)]
pub enum PoseSource {
    /// A file of configurations.
    File(String),
    /// Samples over the joint limits (with a local refinement for a check).
    OverRange(usize),
}

impl PoseSource {
    fn words(&self, count: usize, refined: bool) -> String {
        match self {
            PoseSource::File(path) if count == 1 => format!("the configuration of {path}"),
            PoseSource::File(path) => format!("the {count} configurations of {path}"),
            PoseSource::OverRange(n) if refined => format!(
                "the joints' ranges ({n} sampled configurations, the corners among them, each joint's worst refined by a local search)"
            ),
            PoseSource::OverRange(n) => format!(
                "the joints' ranges ({n} sampled configurations, the corners among them; a worst case between samples can be a little worse)"
            ),
        }
    }

    fn json(&self) -> Value {
        match self {
            PoseSource::File(path) => json!({"file": path}),
            PoseSource::OverRange(n) => json!({"over_range": n}),
        }
    }
}

/// What the load is made of, in words: "2 kg at (0.008, 0, 0.096) m (gripper 1.2 kg, part 0.8 kg)".
fn load_words(bodies: &[Body], mass: f64, com: [f64; 3]) -> String {
    let parts = if bodies.len() > 1 {
        format!(
            ", from {} bodies: {}",
            bodies.len(),
            bodies
                .iter()
                .map(|b| format!("{} {} kg", b.name, tidy(b.mass)))
                .collect::<Vec<_>>()
                .join(", ")
        )
    } else {
        String::new()
    };
    format!(
        "{} kg at ({}, {}, {}) m in tool axes{parts}",
        tidy(mass),
        tidy(com[0]),
        tidy(com[1]),
        tidy(com[2])
    )
}

const STATIC: &str = "static loads only: accelerations add to them (makers' charts allow for them), so real limits lie below these; --margin scales the load";

fn q_user(robot: &Robot, style: &Style, q: &[f64]) -> Vec<f64> {
    style.unit.to_user(robot, q)
}

fn q_names(robot: &Robot) -> Vec<String> {
    (1..=robot.dof()).map(|i| format!("q{i}")).collect()
}

/// A load check's report: each limited joint's worst utilisation and where.
#[allow(clippy::too_many_arguments)]
pub fn check_report(
    robot: &Robot,
    bodies: &[Body],
    load: (f64, [f64; 3]),
    margin: f64,
    source: &PoseSource,
    count: usize,
    worst: &[Worst],
    style: &Style,
) -> Report {
    let p = style.precision;
    let governing = worst
        .iter()
        .max_by(|a, b| a.utilisation.total_cmp(&b.utilisation))
        .cloned();
    let mut text = format!(
        "Load check of {}: {}{}, over {}\n{}\n\n",
        robot.name,
        load_words(bodies, load.0, load.1),
        if margin != 1.0 {
            format!(", counted {} times (--margin)", tidy(margin))
        } else {
            String::new()
        },
        source.words(count, matches!(source, PoseSource::OverRange(_))),
        STATIC
    );
    let mut header = vec![
        "joint".to_string(),
        "name".into(),
        "worst utilisation".into(),
        "torque".into(),
    ];
    header.extend(
        (1..=robot.dof()).map(|i| format!("q{i} ({})", style.unit.joint_symbol(robot.joints[i - 1].kind))),
    );
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut table = super::table::new(&header, 2);
    for w in worst {
        let j = &robot.joints[w.joint];
        let mut row = vec![
            (w.joint + 1).to_string(),
            j.name.clone(),
            format!("{} %", super::table::fixed(100.0 * w.utilisation, 1)),
            format!("{} {}", super::table::fixed(w.tau, p), j.kind.effort_unit()),
        ];
        row.extend(
            q_user(robot, style, &w.q)
                .iter()
                .map(|v| super::table::fixed(*v, p)),
        );
        table.add_row(row);
    }
    text += &format!("{table}\n");
    let mut warnings = Vec::new();
    if let Some(g) = &governing {
        let j = &robot.joints[g.joint];
        text += &format!(
            "governing joint: {} ({}) at {:.1} % of its effort range\n",
            g.joint + 1,
            j.name,
            100.0 * g.utilisation
        );
    }
    for w in worst.iter().filter(|w| w.utilisation > 1.0) {
        let j = &robot.joints[w.joint];
        warnings.push(format!(
            "joint {} ({}) exceeds its effort range with this load: {:.1} % at q = ({})",
            w.joint + 1,
            j.name,
            100.0 * w.utilisation,
            q_user(robot, style, &w.q)
                .iter()
                .map(|v| tidy((v * 1e6).round() / 1e6))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    Report {
        machine: check_machine(
            robot,
            bodies,
            load,
            margin,
            source,
            worst,
            governing.as_ref(),
            style,
        ),
        table: text,
        warnings,
    }
}

/// A load check's CSV rows and JSON document.
#[allow(clippy::too_many_arguments)]
fn check_machine(
    robot: &Robot,
    bodies: &[Body],
    load: (f64, [f64; 3]),
    margin: f64,
    source: &PoseSource,
    worst: &[Worst],
    governing: Option<&Worst>,
    style: &Style,
) -> Machine {
    let mut names = vec![
        "joint".to_string(),
        "name".into(),
        "utilisation".into(),
        "tau".into(),
    ];
    names.extend(q_names(robot));
    let rows: Vec<Vec<Cell>> = worst
        .iter()
        .map(|w| {
            let mut r = vec![
                Cell::Integer(w.joint as i64 + 1),
                Cell::Text(robot.joints[w.joint].name.clone()),
                Cell::Number(w.utilisation),
                Cell::Number(w.tau),
            ];
            r.extend(q_user(robot, style, &w.q).into_iter().map(Cell::Number));
            r
        })
        .collect();
    let joints: Vec<Value> = worst
        .iter()
        .map(|w| {
            json!({
                "joint": w.joint + 1,
                "name": robot.joints[w.joint].name,
                "utilisation": w.utilisation,
                "tau": w.tau,
                "q": q_user(robot, style, &w.q),
            })
        })
        .collect();
    let mut doc = Map::new();
    doc.insert("robot".into(), json!(robot.name));
    doc.insert("combined_mass".into(), json!(load.0));
    doc.insert("combined_com".into(), json!(load.1));
    doc.insert(
        "bodies".into(),
        json!(bodies
            .iter()
            .map(|b| json!({"name": b.name, "mass": b.mass, "com": b.com}))
            .collect::<Vec<_>>()),
    );
    doc.insert("margin".into(), json!(margin));
    doc.insert("poses".into(), source.json());
    doc.insert("governing_joint".into(), json!(governing.map(|g| g.joint + 1)));
    doc.insert(
        "exceeded".into(),
        json!(worst.iter().any(|w| w.utilisation > 1.0)),
    );
    doc.insert("joints".into(), Value::Array(joints));
    doc.insert("static".into(), json!(true));
    Machine::Document {
        json: Value::Object(doc),
        csv: Rows { names, rows },
    }
}

/// One cell of a load diagram, as reported.
#[derive(Debug, Clone)]
pub struct DiagramCell {
    /// Radial offset, m.
    pub radial: f64,
    /// Axial offset, m.
    pub axial: f64,
    /// kg.
    pub max_payload: f64,
    /// 0-based.
    pub joint: usize,
    /// The configuration, internal units.
    pub q: Vec<f64>,
    /// The arm and its fixed bodies alone exceed the joint's range there.
    pub overloaded: bool,
}

/// A load diagram's report: the largest payload at each offset.
#[allow(clippy::too_many_arguments)]
pub fn diagram_report(
    robot: &Robot,
    fixed: &[Body],
    fixed_load: (f64, [f64; 3]),
    margin: f64,
    source: &PoseSource,
    count: usize,
    radial: &[f64],
    axial: &[f64],
    cells: &[DiagramCell],
    style: &Style,
) -> Report {
    let p = style.precision;
    let mut text = format!(
        "Load diagram of {}: the largest payload (kg) against its centre of gravity's offset from the tool point, radial r in the tool's x-y plane (its worst direction) and axial z along tool z, every joint within its effort range over {}{}{}\n{}\n\n",
        robot.name,
        source.words(count, false),
        if fixed.is_empty() {
            String::new()
        } else {
            format!("; carried as well: {}", load_words(fixed, fixed_load.0, fixed_load.1))
        },
        if margin != 1.0 {
            format!("; the load counted {} times (--margin)", tidy(margin))
        } else {
            String::new()
        },
        STATIC
    );
    let mut header = vec!["z (m) by r (m)".to_string()];
    header.extend(radial.iter().map(|r| tidy(*r)));
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut table = super::table::new(&header, 1);
    for (i, z) in axial.iter().enumerate() {
        let mut row = vec![tidy(*z)];
        for k in 0..radial.len() {
            let c = &cells[i * radial.len() + k];
            row.push(format!(
                "{} (j{})",
                super::table::fixed(c.max_payload, p.min(3)),
                c.joint + 1
            ));
        }
        table.add_row(row);
    }
    text += &format!("{table}\n(jN: the joint that limits the payload there)\n");
    let mut warnings = Vec::new();
    if let Some(c) = cells.iter().find(|c| c.overloaded) {
        let j = &robot.joints[c.joint];
        warnings.push(format!(
            "the arm{} alone takes joint {} ({}) past its effort range at some configurations: those cells hold no payload (0 kg)",
            if fixed.is_empty() { "" } else { " and its fixed bodies" },
            c.joint + 1,
            j.name
        ));
    }
    Report {
        machine: diagram_machine(robot, fixed_load, margin, source, radial, axial, cells, style),
        table: text,
        warnings,
    }
}

/// A load diagram's CSV rows and JSON document.
#[allow(clippy::too_many_arguments)]
fn diagram_machine(
    robot: &Robot,
    fixed_load: (f64, [f64; 3]),
    margin: f64,
    source: &PoseSource,
    radial: &[f64],
    axial: &[f64],
    cells: &[DiagramCell],
    style: &Style,
) -> Machine {
    let mut names = vec![
        "radial".to_string(),
        "axial".into(),
        "max_payload".into(),
        "governing_joint".into(),
    ];
    names.extend(q_names(robot));
    let rows: Vec<Vec<Cell>> = cells
        .iter()
        .map(|c| {
            let mut r = vec![
                Cell::Number(c.radial),
                Cell::Number(c.axial),
                Cell::Number(c.max_payload),
                Cell::Integer(c.joint as i64 + 1),
            ];
            r.extend(q_user(robot, style, &c.q).into_iter().map(Cell::Number));
            r
        })
        .collect();
    let json_rows: Vec<Value> = cells
        .iter()
        .map(|c| {
            json!({
                "radial": c.radial,
                "axial": c.axial,
                "max_payload": c.max_payload,
                "governing_joint": c.joint + 1,
                "q": q_user(robot, style, &c.q),
                "overloaded": c.overloaded,
            })
        })
        .collect();
    let mut doc = Map::new();
    doc.insert("robot".into(), json!(robot.name));
    doc.insert("fixed_mass".into(), json!(fixed_load.0));
    doc.insert("fixed_com".into(), json!(fixed_load.1));
    doc.insert("margin".into(), json!(margin));
    doc.insert("poses".into(), source.json());
    doc.insert("radial".into(), json!(radial));
    doc.insert("axial".into(), json!(axial));
    doc.insert("static".into(), json!(true));
    doc.insert("rows".into(), Value::Array(json_rows));
    Machine::Document {
        json: Value::Object(doc),
        csv: Rows { names, rows },
    }
}

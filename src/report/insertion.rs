//! Peg-in-hole answers as a report: the fit's tilts always, the two-point depth for a tilt,
//! the jamming diagram (and a point on it) for a depth, and an insertion's rows.

use super::table::{self, compact, fixed};
use super::{json_number, Cell, Machine, Report, Rows};
use crate::algo::insertion::{Curve, Fit, Start, Step, Support};
use serde_json::{json, Map, Value};

/// Where the support's numbers came from, for the heading.
#[derive(Debug, Clone)]
pub enum SupportSource {
    /// Given as stiffnesses and a distance.
    Given,
    /// From a robot's compliance at a configuration (its name and the configuration text).
    Robot(String, String),
}

/// Everything asked of one peg and hole.
#[derive(Debug, Clone)]
pub struct Question {
    /// The peg and hole.
    pub fit: Fit,
    /// `--tilt`, rad.
    pub tilt: Option<f64>,
    /// `--depth`, m.
    pub depth: Option<f64>,
    /// The applied lateral force, insertion force and moment, for a point on the diagram.
    pub applied: Option<[f64; 3]>,
    /// The support and where it came from.
    pub support: Option<(Support, SupportSource)>,
    /// The unloaded peg.
    pub start: Option<Start>,
    /// `--chamfer`, m.
    pub chamfer: Option<f64>,
    /// Depths to insert over: from, to, points.
    pub depths: Option<(f64, f64, usize)>,
}

/// The rows' column names.
pub const COLUMNS: [&str; 12] = [
    "depth",
    "state",
    "insertion_force",
    "lateral_force",
    "moment",
    "tilt",
    "f1",
    "f2",
    "X",
    "Y",
    "jams",
    "wedged",
];

fn row_cells(s: &Step) -> Vec<Cell> {
    vec![
        Cell::Number(s.depth),
        Cell::Text(s.state.name().into()),
        Cell::Number(s.insertion_force),
        Cell::Number(s.lateral_force),
        Cell::Number(s.moment),
        Cell::Number(s.tilt.to_degrees()),
        Cell::Number(s.f1),
        Cell::Number(s.f2),
        Cell::Number(s.x),
        Cell::Number(s.y),
        Cell::Text(s.jams.to_string()),
        Cell::Text(s.wedged.to_string()),
    ]
}

fn row_json(s: &Step) -> Value {
    json!({
        "depth": json_number(s.depth),
        "state": s.state.name(),
        "insertion_force": json_number(s.insertion_force),
        "lateral_force": json_number(s.lateral_force),
        "moment": json_number(s.moment),
        "tilt": json_number(s.tilt.to_degrees()),
        "f1": json_number(s.f1),
        "f2": json_number(s.f2),
        "X": json_number(s.x),
        "Y": json_number(s.y),
        "jams": s.jams,
        "wedged": s.wedged,
    })
}

/// True when a chamfer was given and the unloaded peg's tip lands beside it, on the face
/// around the hole: it never enters, so there is no insertion to compute.
pub fn misses_chamfer(q: &Question) -> bool {
    matches!((q.chamfer, q.start), (Some(w), Some(s)) if !q.fit.chamfer_catches(s.offset, w))
}

/// The insertion, if one was asked for and the peg enters.
pub fn steps(q: &Question) -> Option<Curve> {
    if misses_chamfer(q) {
        return None;
    }
    let ((support, _), start, (from, to, points)) = (q.support.as_ref()?, q.start?, q.depths?);
    Some(crate::algo::insertion::insert(
        &q.fit, support, &start, from, to, points,
    ))
}

/// The report.
pub fn report(q: &Question, p: usize) -> Report {
    let fit = &q.fit;
    let mut doc = Map::new();
    let mut warnings = fit.doubts();
    let mut text = format!(
        "Peg {} m in a hole {} m, friction {}: clearance ratio c = {}; entry possible below a tilt of {} deg; \
         two-point contact can wedge above c/mu = {} deg\n",
        fixed(fit.peg, p.max(4)),
        fixed(fit.hole, p.max(4)),
        compact(fit.mu),
        compact(fit.clearance_ratio()),
        fixed(fit.max_entry_tilt().to_degrees(), p),
        fixed(fit.wedging_tilt().to_degrees(), p)
    );
    doc.insert("clearance_ratio".into(), json_number(fit.clearance_ratio()));
    doc.insert(
        "max_entry_tilt".into(),
        json_number(fit.max_entry_tilt().to_degrees()),
    );
    doc.insert(
        "wedging_tilt".into(),
        json_number(fit.wedging_tilt().to_degrees()),
    );
    if let Some(t) = q.tilt {
        let depth = fit.two_point_depth(t);
        let wedging = t > fit.wedging_tilt();
        doc.insert("two_point_depth".into(), depth.map_or(Value::Null, json_number));
        doc.insert("wedging".into(), json!(wedging));
        text += &match depth {
            Some(l) => format!(
                "tilted {} deg: two-point contact at a depth of {} m{}\n",
                fixed(t.to_degrees(), p),
                fixed(l, p.max(6)),
                if wedging {
                    "; above the wedging tilt, it can wedge"
                } else {
                    ""
                }
            ),
            None => format!(
                "tilted {} deg: no two-point contact (the peg enters upright or not at all)\n",
                fixed(t.to_degrees(), p)
            ),
        };
    }
    if let Some(l) = q.depth {
        warnings.extend(diagram(q, l, p, &mut doc, &mut text));
    }
    if let Some((s, from)) = &q.support {
        let source = match from {
            SupportSource::Given => "given".to_string(),
            SupportSource::Robot(name, at) => format!("{name} at q = {at}"),
        };
        doc.insert(
            "support".into(),
            json!({"lateral_stiffness": json_number(s.kx), "angular_stiffness": json_number(s.kth),
                   "support_distance": json_number(s.lg), "from": source}),
        );
        text += &format!(
            "support ({source}): lateral {} N/m, angular {} N m/rad, compliance centre {} m above the tip\n",
            compact(s.kx),
            compact(s.kth),
            fixed(s.lg, p)
        );
    }
    chamfer(q, p, &mut doc, &mut text, &mut warnings);
    let curve = steps(q);
    if let Some(c) = &curve {
        doc.insert("enters".into(), json!(true));
        verdict(fit, c, q, p, &mut doc, &mut text);
    }
    let rows = curve.as_ref().map(|c| c.steps.clone()).unwrap_or_default();
    let machine = machine(doc, &rows, &mut text, p);
    if let Some(c) = &curve {
        warnings.extend(curve_warnings(fit, c));
    }
    Report {
        machine,
        table: text,
        warnings,
    }
}

/// Whether the chamfer catches the peg; where it does not, a warning, and an insertion that
/// was asked for is not computed.
fn chamfer(
    q: &Question,
    p: usize,
    doc: &mut Map<String, Value>,
    text: &mut String,
    warnings: &mut Vec<String>,
) {
    let fit = &q.fit;
    if let (Some(w), Some(start)) = (q.chamfer, q.start) {
        let catches = fit.chamfer_catches(start.offset, w);
        doc.insert("chamfer_catches".into(), json!(catches));
        *text += &format!(
            "chamfer {} m: {}\n",
            fixed(w, p.max(4)),
            if catches {
                "catches the peg"
            } else {
                "the peg misses it (offset beyond chamfer and clearance)"
            }
        );
    }
    if let (Some(w), Some(start), true) = (q.chamfer, q.start, misses_chamfer(q)) {
        warnings.push(format!(
            "the peg misses the chamfer: its tip starts {} m off the hole's axis, beyond the chamfer's {} m and half \
             the clearance, {} m, so it lands on the face beside the hole and does not enter{}",
            crate::output::tidy(start.offset.abs()),
            crate::output::tidy(w),
            crate::output::tidy(0.5 * (fit.hole - fit.peg)),
            if q.depths.is_some() { "; no insertion is computed" } else { "" }
        ));
        if q.depths.is_some() {
            doc.insert("enters".into(), json!(false));
            doc.insert("rows".into(), json!([]));
            *text += "no insertion: the peg does not enter\n";
        }
    }
}

/// The exact transitions, the two-point onset and the verdict: in the JSON, and in words.
fn verdict(fit: &Fit, c: &Curve, q: &Question, p: usize, doc: &mut Map<String, Value>, text: &mut String) {
    let point =
        |depth: f64, tilt: f64| json!({"depth": json_number(depth), "tilt": json_number(tilt.to_degrees())});
    doc.insert(
        "transitions".into(),
        Value::Array(
            c.transitions
                .iter()
                .map(|t| {
                    json!({"depth": json_number(t.depth), "from": t.from.name(), "to": t.to.name(),
                           "tilt": json_number(t.tilt.to_degrees())})
                })
                .collect(),
        ),
    );
    doc.insert(
        "two_point_onset".into(),
        c.two_point_onset.map_or(Value::Null, |(d, t)| point(d, t)),
    );
    doc.insert("wedges".into(), json!(c.wedges()));
    doc.insert(
        "wedging_depth".into(),
        c.wedging_depth.map_or(Value::Null, json_number),
    );
    let deepest = q.depths.map_or(0.0, |(_, to, _)| to);
    *text += &match c.two_point_onset {
        Some((depth, tilt)) => format!(
            "two-point contact begins at a depth of {} m, tilted {} deg, {} c/mu = {} deg: {}\n",
            fixed(depth, p.max(4) + 3),
            fixed(tilt.to_degrees().abs(), p),
            if c.wedges() { "above" } else { "not above" },
            fixed(fit.wedging_tilt().to_degrees(), p),
            if c.wedges() {
                "the peg wedges there"
            } else {
                "it does not wedge"
            }
        ),
        None => format!(
            "no two-point contact down to a depth of {} m: the peg does not wedge\n",
            fixed(deepest, p.max(4))
        ),
    };
    if !c.transitions.is_empty() {
        let changes: Vec<String> = c
            .transitions
            .iter()
            .map(|t| {
                format!(
                    "{} -> {} at {} m",
                    t.from.name(),
                    t.to.name(),
                    fixed(t.depth, p.max(4) + 3)
                )
            })
            .collect();
        *text += &format!("contact changes: {}\n", changes.join(", "));
    }
}

/// One warning where the peg wedges, one for the first row that jams.
fn curve_warnings(fit: &Fit, c: &Curve) -> Vec<String> {
    let mut warnings: Vec<String> = Vec::new();
    if let (Some(depth), Some((_, tilt))) = (c.wedging_depth, c.two_point_onset) {
        let tilt = c
            .transitions
            .iter()
            .find(|t| t.depth == depth)
            .map_or(tilt, |t| t.tilt);
        warnings.push(format!(
            "the peg wedges at a depth of {} m: two-point contact begins there at a tilt of {} deg, above c/mu = {} \
             deg, and holds it however hard it is pushed; the rows past it assume it was freed",
            fixed(depth, 7),
            fixed(tilt.to_degrees().abs(), 3),
            fixed(fit.wedging_tilt().to_degrees(), 3)
        ));
    }
    if let Some(s) = c.steps.iter().find(|s| s.jams) {
        warnings.push(format!(
            "the peg jams at a depth of {} m ({}): the support's forces fall outside the jamming diagram",
            fixed(s.depth, 4),
            s.state.name()
        ));
    }
    warnings
}

/// JSON and CSV: the rows where there are some, else the scalar fields as one record.
fn machine(mut doc: Map<String, Value>, rows: &[Step], text: &mut String, p: usize) -> Machine {
    let names: Vec<String> = COLUMNS.iter().map(|c| c.to_string()).collect();
    if rows.is_empty() {
        let record: Vec<(String, Value)> = doc.iter().map(|(k, v)| (k.clone(), v.clone())).collect();
        let csv = Rows {
            names: record
                .iter()
                .filter(|(_, v)| v.is_number() || v.is_boolean())
                .map(|(k, _)| k.clone())
                .collect(),
            rows: vec![record
                .iter()
                .filter(|(_, v)| v.is_number() || v.is_boolean())
                .map(|(_, v)| match v {
                    Value::Bool(b) => Cell::Text(b.to_string()),
                    v => Cell::Number(v.as_f64().unwrap_or(f64::NAN)),
                })
                .collect()],
        };
        Machine::Document {
            json: Value::Object(doc),
            csv,
        }
    } else {
        *text += &rows_table(rows, p);
        doc.insert("rows".into(), Value::Array(rows.iter().map(row_json).collect()));
        Machine::Document {
            json: Value::Object(doc),
            csv: Rows {
                names,
                rows: rows.iter().map(row_cells).collect(),
            },
        }
    }
}

/// The jamming diagram at depth `l` and, with the applied forces, where they fall; a warning
/// where they jam the peg.
fn diagram(
    q: &Question,
    l: f64,
    p: usize,
    doc: &mut Map<String, Value>,
    text: &mut String,
) -> Option<String> {
    let fit = &q.fit;
    let corners = fit.jamming_diagram(l);
    doc.insert("lambda".into(), json_number(fit.lambda(l)));
    doc.insert(
        "jamming_diagram".into(),
        json!(corners
            .iter()
            .map(|c| [json_number(c[0]), json_number(c[1])])
            .collect::<Vec<_>>()),
    );
    let shown: Vec<String> = corners
        .iter()
        .map(|c| format!("({}, {})", fixed(c[0], p), fixed(c[1], p)))
        .collect();
    *text += &format!(
        "at a depth of {} m: lambda = l/(mu d) = {}; jamming diagram in X = Fx/Fz, Y = M/(r Fz): {}\n",
        fixed(l, p.max(4)),
        compact(fit.lambda(l)),
        shown.join(", ")
    );
    if let Some([fx, fz, m]) = q.applied {
        let (x, y) = (fx / fz, m / (0.5 * fit.peg * fz));
        let jams = fit.outside(l, x, y, 0.0);
        doc.insert("X".into(), json_number(x));
        doc.insert("Y".into(), json_number(y));
        doc.insert("jams".into(), json!(jams));
        *text += &format!(
            "applied: X = {}, Y = {}: {}\n",
            fixed(x, p),
            fixed(y, p),
            if jams {
                "outside the diagram, the peg jams"
            } else {
                "inside the diagram, the peg slides in"
            }
        );
        if jams {
            return Some(format!(
                "the peg jams at a depth of {} m: the applied forces (X = {}, Y = {}) fall outside the jamming diagram",
                crate::output::tidy(l),
                fixed(x, 4),
                fixed(y, 4)
            ));
        }
    }
    None
}

/// The rows for people.
fn rows_table(rows: &[Step], p: usize) -> String {
    let mut t = table::new(
        &[
            "depth (m)",
            "state",
            "Fz (N)",
            "Fx (N)",
            "M (N m)",
            "tilt (deg)",
            "f1 (N)",
            "f2 (N)",
            "X",
            "Y",
            "jams",
            "wedged",
        ],
        2,
    );
    for s in rows {
        let opt = |v: f64| if v.is_finite() { fixed(v, p) } else { "-".into() };
        t.add_row(vec![
            fixed(s.depth, p.max(4)),
            s.state.name().into(),
            fixed(s.insertion_force, p),
            fixed(s.lateral_force, p),
            fixed(s.moment, p.max(4)),
            fixed(s.tilt.to_degrees(), p),
            fixed(s.f1, p),
            fixed(s.f2, p),
            opt(s.x),
            opt(s.y),
            s.jams.to_string(),
            s.wedged.to_string(),
        ]);
    }
    format!("\n{t}\n")
}

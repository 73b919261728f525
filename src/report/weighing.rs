//! The report of a weighing: one measurement as a flat record (the textbook's estimate), or
//! several as a least-squares fit with its standard errors.

use super::table::{self, compact, fixed};
use super::text::{tuple, wrench_rows, Style};
use super::{json_number, Cell, Machine, Record, Report, Rows};
use crate::algo::weighing::{FitSpace, PerMeasurement};
use crate::error::{Error, Result};
use crate::model::Robot;
use crate::query::warnings::{conditioning_warning, weighing_warnings};
use crate::query::MassAnswer;
use serde_json::{Map, Value};

/// The report of `a` on `robot` with `p` decimals in tables.
pub(crate) fn report(robot: &Robot, a: &MassAnswer, style: &Style) -> Result<Report> {
    let p = style.precision;
    let w = &a.weighing;
    let mut warnings = weighing_warnings(w);
    let several = w.measurements.len() > 1;
    // A torque-space fit of one measurement inverts nothing: its conditioning is no warning.
    let inverted = several || w.space == FitSpace::Wrench;
    for (k, m) in w.measurements.iter().enumerate().filter(|_| inverted) {
        let at = if several {
            format!("at measurement {}", k + 1)
        } else {
            "here".to_string()
        };
        warnings.extend(conditioning_warning(m.wrench.condition, style.max_cond, &at));
    }
    if a.at.len() == 1 && w.com.is_none() {
        let mut record = Record::new();
        record.push("mass", w.mass);
        if let Some(e) = a.mass_err {
            record.push("mass_err", e);
        }
        let torque_space = w.space == FitSpace::Torque;
        let mut fit = String::new();
        if torque_space {
            // Both exist: one unknown against every joint's effort.
            for (name, v) in [
                ("mass_std_error", w.mass_std_error),
                ("residual_std_error", w.residual_std_error),
            ] {
                record.push(name, v.unwrap_or(f64::NAN));
            }
            fit = format!(
                "\nfitted in torque space: J^T has no inverse here (least squares of tau - G = J^T F(m) over the {} joints)\nstandard error of the mass: {} kg; residual standard error of the efforts: {} N m or N",
                robot.dof(),
                w.mass_std_error.map_or("-".into(), |v| fixed(v, p)),
                w.residual_std_error.map_or("-".into(), compact),
            );
        }
        let wrench = &w.measurements[0].wrench;
        let t = wrench_rows(robot, wrench.x.as_slice(), None, &mut record, p);
        record.push_unbounded("cond", wrench.condition);
        let table = format!(
            "Object held by {} at q = {}, from tau = {}\nmass: {} kg{}{fit}\n\n{} (world frame):\n\n{t}\n\ncondition number of J: {}\n",
            robot.name,
            tuple(&a.at[0].shown, p),
            tuple(&a.tau[0], p),
            fixed(w.mass, p),
            a.mass_err.map_or(String::new(), |e| format!(" +/- {} kg (worst case over the effort bands)", fixed(e, p))),
            if torque_space {
                "Fitted wrench the tool exerts to hold it"
            } else {
                "Wrench the tool exerts to hold it"
            },
            compact(wrench.condition)
        );
        return Ok(Report {
            machine: Machine::Record(record),
            table,
            warnings,
        });
    }
    if !w.mass.is_finite() {
        return Err(Error::input(
            "the mass is not finite for these measurements; nothing printed",
        ));
    }
    Ok(Report {
        machine: Machine::Document {
            json: json(robot, a),
            csv: csv(robot, a),
        },
        table: table(robot, a, p),
        warnings,
    })
}

fn angle(m: &PerMeasurement) -> Option<f64> {
    m.angle_off_gravity.map(f64::to_degrees)
}

const COM_NAMES: [&str; 3] = ["com_x", "com_y", "com_z"];

fn json(robot: &Robot, a: &MassAnswer) -> Value {
    let w = &a.weighing;
    let comps = robot.task_space.components();
    let opt = |v: Option<f64>| v.map_or(Value::Null, json_number);
    let mut obj = Map::new();
    obj.insert("mass".into(), json_number(w.mass));
    if let Some(e) = a.mass_err {
        obj.insert("mass_err".into(), json_number(e));
    }
    obj.insert("mass_std_error".into(), opt(w.mass_std_error));
    obj.insert("residual_std_error".into(), opt(w.residual_std_error));
    if let Some(c) = w.com {
        for (name, v) in COM_NAMES.iter().zip(c) {
            obj.insert((*name).into(), opt(v));
        }
    }
    let list: Vec<Value> = w
        .measurements
        .iter()
        .map(|m| {
            let mut o = Map::new();
            for (c, v) in comps.iter().zip(m.wrench.x.iter()) {
                o.insert(c.wrench_name().into(), json_number(*v));
            }
            o.insert("angle_off_gravity".into(), opt(angle(m)));
            o.insert("cond".into(), json_number(m.wrench.condition));
            Value::Object(o)
        })
        .collect();
    obj.insert("measurements".into(), Value::Array(list));
    Value::Object(obj)
}

fn csv(robot: &Robot, a: &MassAnswer) -> Rows {
    let w = &a.weighing;
    let comps = robot.task_space.components();
    // The fit's fields (as in the JSON) repeat on every row, then the measurement's own.
    let mut names = vec!["measurement".to_string(), "mass".into()];
    if a.mass_err.is_some() {
        names.push("mass_err".into());
    }
    names.extend(["mass_std_error".into(), "residual_std_error".into()]);
    if w.com.is_some() {
        names.extend(COM_NAMES.iter().map(|n| n.to_string()));
    }
    names.extend(comps.iter().map(|c| c.wrench_name().to_string()));
    names.extend(["angle_off_gravity".to_string(), "cond".to_string()]);
    let rows = w
        .measurements
        .iter()
        .enumerate()
        .map(|(k, m)| {
            let mut row = vec![Cell::Text((k + 1).to_string()), Cell::Number(w.mass)];
            if let Some(e) = a.mass_err {
                row.push(Cell::Number(e));
            }
            row.extend([w.mass_std_error.into(), w.residual_std_error.into()]);
            if let Some(c) = w.com {
                row.extend(c.iter().map(|v| Cell::from(*v)));
            }
            row.extend(m.wrench.x.iter().map(|v| Cell::Number(*v)));
            row.push(angle(m).into());
            row.push(Cell::Number(m.wrench.condition));
            row
        })
        .collect();
    Rows { names, rows }
}

fn table(robot: &Robot, a: &MassAnswer, p: usize) -> String {
    let w = &a.weighing;
    let comps = robot.task_space.components();
    let mut head: Vec<String> = vec!["measurement".into()];
    head.extend(
        comps
            .iter()
            .map(|c| format!("{} ({})", c.wrench_name(), c.wrench_unit())),
    );
    head.push("off vertical (deg)".into());
    let refs: Vec<&str> = head.iter().map(String::as_str).collect();
    let mut t = table::new(&refs, 1);
    for (k, m) in w.measurements.iter().enumerate() {
        let mut row = vec![format!("{}", k + 1)];
        row.extend(m.wrench.x.iter().map(|v| fixed(*v, p)));
        row.push(angle(m).map_or("-".into(), |a| fixed(a, 2)));
        t.add_row(row);
    }
    let se = w
        .mass_std_error
        .map_or("(no redundancy to estimate it)".to_string(), |s| {
            format!("+- {} kg (standard error)", fixed(s, p))
        });
    let rse = w.residual_std_error.map_or(String::new(), |s| {
        format!(
            "\nresidual standard error of the fitted joint efforts: {} N m or N",
            compact(s)
        )
    });
    let com = w.com.map_or(String::new(), |c| {
        let shown: Vec<String> = c.iter().map(|v| v.map_or("-".into(), |v| fixed(v, p))).collect();
        let unseen: Vec<&str> = COM_NAMES
            .iter()
            .zip(c)
            .filter(|(_, v)| v.is_none())
            .map(|(n, _)| *n)
            .collect();
        let note = if unseen.is_empty() {
            String::new()
        } else {
            format!(
                " ({} not observable: no joint feels a moment from it)",
                unseen.join(", ")
            )
        };
        format!(
            "\ncentre of mass from the tool point (tool axes): [{}] m{note}",
            shown.join(", ")
        )
    });
    let worst = a.mass_err.map_or(String::new(), |e| {
        format!("\nworst case over the effort bands: +/- {} kg", fixed(e, p))
    });
    format!(
        "Object held by {}, least squares over {} measurements\nmass: {} kg {se}{worst}{rse}{com}\n\nWrench the tool exerts in each (world frame):\n\n{t}\n",
        robot.name,
        w.measurements.len(),
        fixed(w.mass, p)
    )
}

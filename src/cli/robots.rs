//! `statics robots`: list the built-in robots, or print one's YAML description.

use super::{FormatArg, Result};
use clap::Args;
use statics::load::builtin;
use statics::model::JointKind;
use statics::report::{table, Cell, Format, Machine, Report, Rows};
use statics::Error;

#[derive(Debug, Args)]
pub struct RobotsArgs {
    /// Print this built-in robot's YAML description (a starting point for your own file)
    name: Option<String>,
    /// Output format of the list
    #[arg(long, value_enum, default_value_t = FormatArg::Table)]
    format: FormatArg,
}

pub fn run(args: &RobotsArgs) -> Result<String> {
    if let Some(name) = &args.name {
        return Ok(builtin::source(name)
            .map(str::to_string)
            .ok_or_else(|| Error::UnknownRobot {
                name: name.clone(),
                nearest: builtin::nearest(name).map(str::to_string),
                builtins: builtin::NAMES.join(", "),
            })?);
    }
    let mut rows = Vec::new();
    for name in builtin::NAMES {
        let robot = builtin::load(name)?;
        let joints: String = robot
            .joints
            .iter()
            .map(|j| match j.kind {
                JointKind::Revolute => 'R',
                JointKind::Prismatic => 'P',
            })
            .collect();
        rows.push((robot, joints));
    }
    Ok(match args.format.into() {
        Format::Table => {
            let mut t = table::new(&["name", "joints", "convention", "description"], 4);
            for (r, joints) in &rows {
                t.add_row(vec![
                    r.name.clone(),
                    joints.clone(),
                    r.convention.clone(),
                    r.description.clone().unwrap_or_default(),
                ]);
            }
            format!("{t}\n")
        }
        Format::Csv => {
            let text = |s: &str| Cell::Text(s.to_string());
            let report = Report {
                machine: Machine::Rows(Rows {
                    names: vec!["name".into(), "joints".into(), "convention".into()],
                    rows: rows
                        .iter()
                        .map(|(r, j)| vec![text(&r.name), text(j), text(&r.convention)])
                        .collect(),
                }),
                table: String::new(),
                warnings: Vec::new(),
            };
            report.render(Format::Csv)?
        }
        Format::Json => {
            let list: Vec<serde_json::Value> = rows
                .iter()
                .map(|(r, joints)| {
                    serde_json::json!({"name": r.name, "joints": joints, "convention": r.convention, "description": r.description})
                })
                .collect();
            format!("{}\n", serde_json::Value::Array(list))
        }
    })
}

//! `statics run SPEC.yaml`: a problem set of queries, each entry turned into its typed query
//! (or sweep) and answered once by the same evaluator as the commands, with optional checks
//! of the results.

use super::{warn, FormatArg, Result};
use clap::Args;
use statics::load::spec::{self, beside, command_line, Entry, Spec};
use statics::query::from_spec::Resolved;
use statics::report::table::{self, compact};
use statics::report::{json_number, number, Cell, Format, Rows, Style};
use statics::{Error, Evaluator, Robot};
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Debug, Args)]
pub struct RunArgs {
    /// The spec: robot, defaults and a list of queries (see the README)
    #[arg(value_name = "SPEC.yaml")]
    spec: PathBuf,
    /// How to show the results
    #[arg(long, value_enum, default_value_t = FormatArg::Table)]
    format: FormatArg,
    /// Run only the entry with this name
    #[arg(long, value_name = "NAME")]
    only: Option<String>,
    /// Print each entry's equivalent command line instead of running it
    #[arg(long)]
    commands: bool,
}

/// One checked field.
struct Checked {
    field: String,
    expected: f64,
    got: f64,
}

struct Outcome {
    name: String,
    command: &'static str,
    line: Option<usize>,
    /// The command's JSON result (or, for a sweep, the files it wrote).
    result: std::result::Result<serde_json::Value, String>,
    checks: Vec<Checked>,
    tol: f64,
    table: Option<String>,
}

impl Outcome {
    fn passed(&self) -> bool {
        self.result.is_ok() && self.checks.iter().all(|c| (c.got - c.expected).abs() <= self.tol)
    }
}

/// The entry's robot: its own, or the spec's (a built-in name or a path beside the spec).
fn robot(spec: &Spec, entry: &Entry, dir: &Path, at: &str) -> statics::Result<Robot> {
    let name = entry.robot.as_ref().or(spec.robot.as_ref()).ok_or_else(|| {
        Error::input(format!(
            "{at}: no robot: give `robot:` at the top of the spec or in the entry"
        ))
    })?;
    let name = if statics::load::builtin::source(name).is_some() {
        name.clone()
    } else {
        beside(dir, name)
    };
    let loaded = statics::load::resolve(&name, &Default::default())?;
    for w in &loaded.warnings {
        warn(w);
    }
    Ok(loaded.robot)
}

/// Answers one entry: its JSON result and, for people, its table.
fn answer(
    spec: &Spec,
    entry: &Entry,
    dir: &Path,
    at: &str,
    command: &str,
    r: &Resolved,
) -> Result<(serde_json::Value, String)> {
    let robot = robot(spec, entry, dir, at)?;
    if command == "sweep" {
        let sweep = r.sweep(&robot)?;
        let out = entry.output.as_ref().map(|o| PathBuf::from(beside(dir, o)));
        let plot = entry.plot.as_ref().map(|p| PathBuf::from(beside(dir, p)));
        super::sweep::write(&sweep, out.as_deref(), plot.as_deref(), None, 4)?;
        let json = serde_json::json!({
            "output": entry.output.as_ref().map(|o| beside(dir, o)),
            "plot": entry.plot.as_ref().map(|p| beside(dir, p)),
        });
        return Ok((json, String::new()));
    }
    let query = r.query(&robot, command)?;
    let answer = Evaluator::new(&robot).answer(&query)?;
    let style = Style {
        precision: 4,
        unit: r.unit(),
        pose_text: entry.ik.as_ref().and_then(|p| p.pose.as_ref()).map(|m| {
            m.iter()
                .map(|(k, v)| format!("{k}={}", number(*v)))
                .collect::<Vec<_>>()
                .join(",")
        }),
    };
    let report = statics::report::report(&robot, &query, &answer, &style)?;
    if r.strict() {
        if let Some(first) = report.warnings.first() {
            return Err(Error::input(format!("--strict: {first}")).into());
        }
    }
    for w in &report.warnings {
        warn(w);
    }
    Ok((report.json()?, report.render(Format::Table)?))
}

fn run_entry(spec: &Spec, entry: &Entry, dir: &Path, text: &str, source: &str, show_table: bool) -> Outcome {
    let line = spec::entry_line(text, &entry.name);
    let at = match line {
        Some(l) => format!("{source}:{l}: entry '{}'", entry.name),
        None => format!("{source}: entry '{}'", entry.name),
    };
    let mut out = Outcome {
        name: entry.name.clone(),
        command: "?",
        line,
        result: Err(String::new()),
        checks: Vec::new(),
        tol: 1e-6,
        table: None,
    };
    let (command, params) = match entry.command(&at) {
        Ok(c) => c,
        Err(e) => {
            out.result = Err(e.to_string());
            return out;
        }
    };
    out.command = command;
    let (value, table) = match answer(
        spec,
        entry,
        dir,
        &at,
        command,
        &Resolved::new(spec, entry, params),
    ) {
        Ok(v) => v,
        Err(e) => {
            out.result = Err(format!("{at}: {e}"));
            return out;
        }
    };
    if let Some(expect) = &entry.expect {
        out.tol = expect.get("tol").copied().unwrap_or(1e-6);
        for (field, want) in expect.iter().filter(|(k, _)| k.as_str() != "tol") {
            match value.get(field).and_then(serde_json::Value::as_f64) {
                Some(got) => out.checks.push(Checked {
                    field: field.clone(),
                    expected: *want,
                    got,
                }),
                None => {
                    let fields: Vec<&str> = value
                        .as_object()
                        .map(|o| o.keys().map(String::as_str).collect())
                        .unwrap_or_default();
                    out.result = Err(format!(
                        "{at}: `expect` names `{field}`, which {command} does not produce here (it gives: {})",
                        fields.join(", ")
                    ));
                    return out;
                }
            }
        }
    }
    if show_table && command != "sweep" {
        out.table = Some(table);
    }
    out.result = Ok(value);
    out
}

pub fn run(args: &RunArgs) -> Result<String> {
    let source = args.spec.display().to_string();
    let text = statics::load::read_text(&args.spec)?;
    let spec = spec::parse(&text, &source)?;
    let dir = args.spec.parent().map(Path::to_path_buf).unwrap_or_default();
    let entries: Vec<&Entry> = spec
        .queries
        .iter()
        .filter(|e| args.only.as_ref().is_none_or(|n| &e.name == n))
        .collect();
    if entries.is_empty() {
        return Err(Error::input(format!(
            "--only: no entry named '{}' in {source}",
            args.only.as_deref().unwrap_or("")
        ))
        .into());
    }
    if args.commands {
        let mut out = String::new();
        for e in entries {
            let at = format!("{source}: entry '{}'", e.name);
            let (command, params) = e.command(&at)?;
            let line = command_line(&spec, e, command, params, &dir, &at)?;
            let quoted: Vec<String> = line
                .iter()
                .map(|w| {
                    if w.contains(' ') {
                        format!("'{w}'")
                    } else {
                        w.clone()
                    }
                })
                .collect();
            out.push_str(&format!("statics {}\n", quoted.join(" ")));
        }
        return Ok(out);
    }
    let outcomes: Vec<Outcome> = entries
        .iter()
        .map(|e| run_entry(&spec, e, &dir, &text, &source, args.format == FormatArg::Table))
        .collect();
    let rendered = render(&outcomes, args.format.into());
    let mut stdout = std::io::stdout().lock();
    stdout
        .write_all(rendered.as_bytes())
        .and_then(|()| stdout.flush())
        .map_err(|e| Error::write("stdout", e))?;
    let failed: Vec<&Outcome> = outcomes.iter().filter(|o| !o.passed()).collect();
    if failed.is_empty() {
        return Ok(String::new());
    }
    let names: Vec<String> = failed.iter().map(|o| format!("'{}'", o.name)).collect();
    Err(Error::input(format!(
        "{} of {} entries failed: {}",
        failed.len(),
        outcomes.len(),
        names.join(", ")
    ))
    .into())
}

fn render(outcomes: &[Outcome], format: Format) -> String {
    match format {
        Format::Json => {
            let list: Vec<serde_json::Value> = outcomes
                .iter()
                .map(|o| {
                    let check = (!o.checks.is_empty()).then(|| {
                        serde_json::json!({
                            "pass": o.passed(),
                            "tol": json_number(o.tol),
                            "fields": o.checks.iter().map(|c| serde_json::json!({
                                "field": c.field,
                                "expected": json_number(c.expected),
                                "got": json_number(c.got),
                                "difference": json_number(c.got - c.expected),
                            })).collect::<Vec<_>>(),
                        })
                    });
                    serde_json::json!({
                        "name": o.name,
                        "command": o.command,
                        "result": o.result.as_ref().ok(),
                        "check": check,
                        "error": o.result.as_ref().err(),
                    })
                })
                .collect();
            format!("{}\n", serde_json::Value::Array(list))
        }
        Format::Csv => {
            let names = [
                "name",
                "command",
                "field",
                "value",
                "expected",
                "difference",
                "pass",
            ];
            let mut rows = Vec::new();
            for o in outcomes {
                let text = |s: &str| Cell::Text(s.to_string());
                match &o.result {
                    Err(e) => rows.push(vec![
                        text(&o.name),
                        text(o.command),
                        text("error"),
                        text(e),
                        Cell::Empty,
                        Cell::Empty,
                        text("false"),
                    ]),
                    Ok(v) => {
                        for (k, val) in v.as_object().into_iter().flatten() {
                            let value = val.as_f64().map(Cell::Number).unwrap_or_else(|| {
                                text(&val.as_str().map(String::from).unwrap_or_else(|| val.to_string()))
                            });
                            let check = o.checks.iter().find(|c| &c.field == k);
                            let (exp, diff, pass) = match check {
                                Some(c) => (
                                    Cell::Number(c.expected),
                                    Cell::Number(c.got - c.expected),
                                    text(&((c.got - c.expected).abs() <= o.tol).to_string()),
                                ),
                                None => (Cell::Empty, Cell::Empty, Cell::Empty),
                            };
                            rows.push(vec![
                                text(&o.name),
                                text(o.command),
                                text(k),
                                value,
                                exp,
                                diff,
                                pass,
                            ]);
                        }
                    }
                }
            }
            let report = statics::report::Report {
                machine: statics::report::Machine::Rows(Rows {
                    names: names.iter().map(|n| n.to_string()).collect(),
                    rows,
                }),
                table: String::new(),
                warnings: Vec::new(),
            };
            report.render(Format::Csv).unwrap_or_default()
        }
        Format::Table => {
            let mut out = String::new();
            for o in outcomes {
                let line = o.line.map_or(String::new(), |l| format!(" (line {l})"));
                out.push_str(&format!("== {}: {}{line}\n", o.name, o.command));
                match &o.result {
                    Err(e) => out.push_str(&format!("error: {e}\n\n")),
                    Ok(v) => {
                        if let Some(t) = &o.table {
                            out.push_str(t);
                        } else if o.command == "sweep" {
                            let files: Vec<&str> = ["output", "plot"]
                                .iter()
                                .filter_map(|k| v.get(*k).and_then(|x| x.as_str()))
                                .collect();
                            out.push_str(&format!("wrote {}\n", files.join(" and ")));
                        }
                        if !o.checks.is_empty() {
                            let mut t = table::new(&["check", "expected", "got", "difference", "result"], 1);
                            for c in &o.checks {
                                let d = c.got - c.expected;
                                t.add_row(vec![
                                    c.field.clone(),
                                    number(c.expected),
                                    number(c.got),
                                    compact(d),
                                    if d.abs() <= o.tol {
                                        "pass".into()
                                    } else {
                                        "FAIL".into()
                                    },
                                ]);
                            }
                            out.push_str(&format!("\nchecks (tolerance {}):\n\n{t}\n", number(o.tol)));
                        }
                        out.push('\n');
                    }
                }
            }
            let passed = outcomes.iter().filter(|o| o.passed()).count();
            out.push_str(&format!(
                "{passed} of {} entries ran and passed their checks\n",
                outcomes.len()
            ));
            out
        }
    }
}

//! `statics run SPEC.yaml`: a problem set of queries on one robot, each entry turned into
//! exactly the command line it stands for and run through the same code, with optional
//! checks of the results.

use super::{Cli, Format};
use crate::report::{json_number, number, table};
use clap::{Args, Parser};
use statics::load::spec::{self, Entry, Params, Spec};
use statics::{Error, Result};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Debug, Args)]
pub struct RunArgs {
    /// The spec: robot, defaults and a list of queries (see the README)
    #[arg(value_name = "SPEC.yaml")]
    spec: PathBuf,
    /// How to show the results
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Run only the entry with this name
    #[arg(long, value_name = "NAME")]
    only: Option<String>,
    /// Print each entry's equivalent command line instead of running it
    #[arg(long)]
    commands: bool,
}

fn list(v: &[f64]) -> String {
    v.iter().map(|x| number(*x)).collect::<Vec<_>>().join(",")
}

fn pairs(m: &BTreeMap<String, f64>) -> String {
    m.iter()
        .map(|(k, v)| format!("{k}={}", number(*v)))
        .collect::<Vec<_>>()
        .join(",")
}

/// A path from the spec, relative to the spec's folder.
fn beside(dir: &Path, p: &str) -> String {
    dir.join(p).display().to_string()
}

/// The command line an entry stands for (without the program name and --format).
fn command_line(
    spec: &Spec,
    entry: &Entry,
    command: &str,
    p: &Params,
    dir: &Path,
    at: &str,
) -> Result<Vec<String>> {
    let mut a: Vec<String> = vec![command.to_string()];
    let robot = entry.robot.as_ref().or(spec.robot.as_ref()).ok_or_else(|| {
        Error::input(format!(
            "{at}: no robot: give `robot:` at the top of the spec or in the entry"
        ))
    })?;
    let robot = if statics::load::builtin::source(robot).is_some() {
        robot.clone()
    } else {
        beside(dir, robot)
    };
    a.extend(["--robot".into(), robot]);
    let mut flag = |name: &str, value: Option<String>| {
        if let Some(v) = value {
            a.push(format!("--{name}"));
            a.push(v);
        }
    };
    if let Some(vary) = &p.vary {
        if let Some((name, r)) = vary.iter().next() {
            let parts: Vec<String> = r.iter().map(|x| number(*x)).collect();
            flag("vary", Some(format!("{name}={}", parts.join(":"))));
        }
    }
    flag("points", p.points.map(|n| n.to_string()));
    flag("q", p.q.as_deref().map(list));
    flag("pose", p.pose.as_ref().map(pairs));
    flag("tau", p.tau.as_deref().map(list));
    flag("force", p.force.as_ref().map(pairs));
    flag("direction", p.direction.as_ref().map(pairs));
    flag("capacity", p.capacity.as_ref().map(pairs));
    flag("payload", p.payload.map(number));
    flag("seed-q", p.seed_q.as_deref().map(list));
    let frame = p.frame.clone().or(entry.frame.clone()).or(spec.frame.clone());
    // The spec's default frame goes to the commands that take one.
    if spec::allowed(command).contains(&"frame") {
        flag("frame", frame);
    }
    // Every command here takes --elbow; it only matters for poses.
    flag("elbow", p.elbow.clone().or(spec.elbow.clone()));
    for (name, on) in [
        ("no-gravity", p.no_gravity),
        ("pinv", p.pinv),
        ("strict", p.strict),
        ("rad", p.rad.or(spec.rad)),
    ] {
        if on == Some(true) {
            a.push(format!("--{name}"));
        }
    }
    if command == "sweep" {
        if let Some(o) = &entry.output {
            a.extend(["-o".into(), beside(dir, o)]);
        }
        if let Some(pl) = &entry.plot {
            a.extend(["--plot".into(), beside(dir, pl)]);
        }
    }
    Ok(a)
}

/// Runs one command line through the same parser and code as the shell would.
fn execute(args: &[String]) -> Result<String> {
    let cli = Cli::try_parse_from(std::iter::once("statics".to_string()).chain(args.iter().cloned()))
        .map_err(|e| {
            let text = e.render().to_string();
            let first = text
                .lines()
                .next()
                .unwrap_or("")
                .trim_start_matches("error: ")
                .to_string();
            Error::input(first)
        })?;
    super::run(cli)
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
    let args = match command_line(spec, entry, command, params, dir, &at) {
        Ok(a) => a,
        Err(e) => {
            out.result = Err(e.to_string());
            return out;
        }
    };
    if command == "sweep" {
        out.result = execute(&args)
            .map(|_| {
                serde_json::json!({
                    "output": entry.output.as_ref().map(|o| beside(dir, o)),
                    "plot": entry.plot.as_ref().map(|p| beside(dir, p)),
                })
            })
            .map_err(|e| format!("{at}: {e}"));
        return out;
    }
    let mut json_args = args.clone();
    json_args.extend(["--format".into(), "json".into()]);
    let value = match execute(&json_args).and_then(|s| {
        serde_json::from_str::<serde_json::Value>(&s)
            .map_err(|e| Error::input(format!("unreadable result: {e}")))
    }) {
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
    if show_table {
        let mut table_args = args;
        table_args.extend(["--format".into(), "table".into()]);
        out.table = execute(&table_args).ok();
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
        )));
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
        .map(|e| run_entry(&spec, e, &dir, &text, &source, args.format == Format::Table))
        .collect();
    let rendered = render(&outcomes, args.format);
    let mut stdout = std::io::stdout().lock();
    stdout
        .write_all(rendered.as_bytes())
        .and_then(|()| stdout.flush())
        .map_err(|e| Error::Write {
            path: "stdout".into(),
            reason: e.to_string(),
        })?;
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
    )))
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
            let mut out = String::from("name,command,field,value,expected,difference,pass\n");
            let quote = |s: &str| {
                if s.contains([',', '"', '\n']) {
                    format!("\"{}\"", s.replace('"', "\"\""))
                } else {
                    s.to_string()
                }
            };
            for o in outcomes {
                match &o.result {
                    Err(e) => out.push_str(&format!(
                        "{},{},error,{},,,false\n",
                        quote(&o.name),
                        o.command,
                        quote(e)
                    )),
                    Ok(v) => {
                        for (k, val) in v.as_object().into_iter().flatten() {
                            let value = val.as_f64().map(number).unwrap_or_else(|| {
                                val.as_str().map(String::from).unwrap_or_else(|| val.to_string())
                            });
                            let check = o.checks.iter().find(|c| &c.field == k);
                            let (exp, diff, pass) = match check {
                                Some(c) => (
                                    number(c.expected),
                                    number(c.got - c.expected),
                                    ((c.got - c.expected).abs() <= o.tol).to_string(),
                                ),
                                None => (String::new(), String::new(), String::new()),
                            };
                            out.push_str(&format!(
                                "{},{},{k},{},{exp},{diff},{pass}\n",
                                quote(&o.name),
                                o.command,
                                quote(&value)
                            ));
                        }
                    }
                }
            }
            out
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
                                    table::compact(d),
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

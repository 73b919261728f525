//! `statics run SPEC.yaml`: a problem set of queries, each entry turned into its typed query
//! (or sweep) and answered once by the same evaluator as the commands, with optional checks
//! of the results.

use super::spec_files::{Confinement, RobotCache};
use super::spec_outcomes::OutcomeStream;
use super::spec_records::{Checked, Outcome};
use super::{FormatArg, Result};
use clap::Args;
use statics::spec::resolve::Resolved;
use statics::spec::{self, Entry, Spec};
use statics::Error;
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
    /// Print each entry's equivalent command line (with where it writes) instead of
    /// running it
    #[arg(long)]
    commands: bool,
    /// Let sweep entries write in DIR too (repeatable); without it a spec writes only inside
    /// its own folder
    #[arg(long, value_name = "DIR")]
    allow_output_dir: Vec<PathBuf>,
}

/// What every entry of a run shares.
struct Run<'a> {
    spec: &'a Spec,
    dir: &'a Path,
    lines: std::collections::HashMap<String, usize>,
    source: &'a str,
    show_table: bool,
    confinement: Confinement,
    robots: RobotCache,
}

fn run_entry(run: &Run, entry: &Entry) -> Outcome {
    let Run {
        spec,
        dir,
        lines,
        source,
        show_table,
        confinement,
        robots,
    } = run;
    let (spec, dir, source, show_table) = (*spec, *dir, *source, *show_table);
    let line = lines.get(&entry.name).copied();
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
    let (value, table) = match super::spec_answer::answer(
        spec,
        entry,
        dir,
        &at,
        command,
        Resolved::new(spec, entry, params).beside(dir),
        (confinement, robots, show_table && command != "sweep"),
    ) {
        Ok(v) => v,
        Err(e) => {
            out.result = Err(format!("{at}: {e}"));
            return out;
        }
    };
    if let Some(expect) = &entry.expect {
        if let Some(spec::Expected::Number(tol)) = expect.get("tol") {
            out.tol = *tol;
        }
        for (field, want) in expect.iter().filter(|(k, _)| k.as_str() != "tol") {
            match spec::expect::found(&value, field, want, command) {
                Ok(got) => out.checks.push(Checked {
                    field: field.clone(),
                    expected: want.clone(),
                    got,
                }),
                Err(e) => {
                    out.result = Err(format!("{at}: {e}"));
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
    let dir = args.spec.parent().map(Path::to_path_buf).unwrap_or_default();
    let wanted = |name: &str| args.only.as_deref().is_none_or(|n| n == name);
    // Entries stay text until they run, each dropped once its outcome is written: memory
    // is a small multiple of the spec, however many entries it has.
    let (spec, pending) = spec::read(&text, &source)?;
    if !pending.iter().any(|p| wanted(p.name())) {
        return Err(no_such_entry(args, &source, pending.iter().map(|p| p.name())));
    }
    if args.commands {
        let chosen = pending.into_iter().filter(|p| wanted(p.name()));
        return Ok(super::spec_files::command_lines(&spec, chosen, &dir, &source)?);
    }
    let lines = spec::entry_lines(&text);
    drop(text);
    let confinement = {
        let robots: Vec<&str> = pending.iter().filter_map(|p| p.robot()).collect();
        Confinement::new(&spec, &robots, &args.spec, &dir, &args.allow_output_dir)?
    };
    let run = Run {
        spec: &spec,
        dir: &dir,
        lines,
        source: &source,
        show_table: args.format == FormatArg::Table,
        confinement,
        robots: RobotCache::default(),
    };
    // Each outcome is written as soon as it exists and then dropped: memory does not grow
    // with the results (a sweep entry's rows go to its own file).
    let stdout = std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock());
    let written = |e: std::io::Error| Error::write("stdout", e);
    let mut stream = OutcomeStream::new(stdout, args.format.into()).map_err(written)?;
    for p in pending.into_iter().filter(|p| wanted(p.name())) {
        let name = p.name().to_string();
        let outcome = match p.entry(&source) {
            Ok(e) => run_entry(&run, &e),
            Err(e) => Outcome::error(name, e.to_string()),
        };
        stream.push(&outcome).map_err(written)?;
        // Ctrl-C (or SIGTERM) during a sweep entry ends the whole run, printing nothing more.
        if super::sweep_output::interrupted() {
            return Err(super::Failure::Interrupted { what: None });
        }
    }
    let tally = stream.finish().map_err(written)?;
    if tally.failed == 0 {
        return Ok(String::new());
    }
    let more = tally.failed - tally.first_failed.len();
    let names = match more {
        0 => tally.first_failed.join(", "),
        _ => format!("{}, and {more} more", tally.first_failed.join(", ")),
    };
    Err(Error::input(format!(
        "{} of {} entries failed: {names}",
        tally.failed, tally.total
    ))
    .into())
}

fn no_such_entry<'a>(args: &RunArgs, source: &str, names: impl Iterator<Item = &'a str>) -> super::Failure {
    let names: Vec<&str> = names.collect();
    Error::input(format!(
        "--only: no entry named '{}' in {source} (its entries: {})",
        args.only.as_deref().unwrap_or(""),
        statics::error::name_list(&names)
    ))
    .into()
}

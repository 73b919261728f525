//! One entry of `statics run` answered: the robot it names (moved to its `at`, if any), its
//! query or sweep through the same code as the commands, its JSON result and its table.

use super::spec_files::{robot, Confinement, RobotCache};
use super::{warn, Result};
use statics::report::{number, Format, Report, Style};
use statics::spec::resolve::Resolved;
use statics::spec::{beside, Entry, Spec};
use statics::{Error, Evaluator};
use std::path::{Path, PathBuf};

/// Answers one entry: its JSON result and, for people, its table.
pub fn answer(
    spec: &Spec,
    entry: &Entry,
    dir: &Path,
    at: &str,
    command: &str,
    r: Resolved,
    (confinement, robots, want_table): (&Confinement, &RobotCache, bool),
) -> Result<(serde_json::Value, String)> {
    let strict = r.strict();
    let report = match command {
        "sweep" => return sweep(spec, entry, dir, r, (confinement, robots), at),
        "insertion" | "sensor-calibrate" => through_command_line(spec, entry, dir, at)?,
        _ => query(spec, entry, dir, at, command, r, robots)?,
    };
    if strict {
        if let Some(first) = report.warnings.first() {
            return Err(Error::input(format!("--strict: {first}")).into());
        }
    }
    for w in &report.warnings {
        warn(w);
    }
    let table = if want_table {
        report.render(Format::Table)?
    } else {
        String::new()
    };
    Ok((report.json()?, table))
}

/// A query's report, through the same evaluator as the commands.
fn query(
    spec: &Spec,
    entry: &Entry,
    dir: &Path,
    at: &str,
    command: &str,
    r: Resolved,
    robots: &RobotCache,
) -> Result<Report> {
    let (robot, r) = moved(spec, entry, dir, at, robots, r, command)?;
    let query = r.query(&robot, command)?;
    let answer = Evaluator::new(&robot).answer(&query)?;
    let style = Style {
        unit: r.unit(),
        pose_text: entry.ik.as_ref().and_then(|p| p.pose.as_ref()).map(|m| {
            m.iter()
                .map(|(k, v)| format!("{k}={}", number(*v)))
                .collect::<Vec<_>>()
                .join(",")
        }),
        ..Style::default()
    };
    Ok(statics::report::report(&robot, &query, &answer, &style)?)
}

/// The entry's robot and parameters; with `at`, the arm whose tool point is moved there.
fn moved<'a>(
    spec: &Spec,
    entry: &Entry,
    dir: &Path,
    at: &str,
    robots: &RobotCache,
    r: Resolved<'a>,
    command: &str,
) -> Result<(statics::Robot, Resolved<'a>)> {
    let robot = robot(spec, entry, dir, at, robots)?;
    let contact = r.contact(&robot, command)?;
    let robot = match contact {
        Some(c) => c.robot(&robot),
        None => robot,
    };
    Ok((robot, r.at_contact(contact)))
}

/// A sweep entry: its rows and plot written to the files it names.
fn sweep(
    spec: &Spec,
    entry: &Entry,
    dir: &Path,
    r: Resolved,
    (confinement, robots): (&Confinement, &RobotCache),
    at: &str,
) -> Result<(serde_json::Value, String)> {
    let (robot, r) = moved(spec, entry, dir, at, robots, r, "sweep")?;
    let mut sweep = r.sweep(&robot)?;
    if let statics::sweep::Swept::Pose { ik, .. } = &mut sweep.swept {
        ik.cancel = Some(super::sweep_output::stop_flag());
    }
    let out = entry.output.as_ref().map(|o| PathBuf::from(beside(dir, o)));
    let plot = entry.plot.as_ref().map(|p| PathBuf::from(beside(dir, p)));
    for p in out.iter().chain(plot.iter()) {
        confinement.check(p)?;
    }
    super::sweep_output::write(&sweep, out.as_deref(), plot.as_deref(), None, 4, false)?;
    let json = serde_json::json!({
        "output": entry.output.as_ref().map(|o| beside(dir, o)),
        "plot": entry.plot.as_ref().map(|p| beside(dir, p)),
    });
    Ok((json, String::new()))
}

/// The report of a command that asks no query of one robot (an insertion, a sensor
/// calibration): the entry's equivalent command line (`statics run --commands`), read by
/// the command line's own definition and checks, so both give the same answer. Messages
/// name the spec's parameters, not the flags.
fn through_command_line(spec: &Spec, entry: &Entry, dir: &Path, at: &str) -> Result<Report> {
    let (command, params) = entry.command(at)?;
    // The run names the entry before each message.
    let line = statics::spec::command_line(spec, entry, command, params, dir, at).map_err(|e| match e {
        Error::Input(m) => Error::input(m.strip_prefix(&format!("{at}: ")).unwrap_or(&m)),
        other => other,
    })?;
    let argv = std::iter::once("statics".to_string()).chain(line);
    let parsed = super::parse::command()
        .try_get_matches_from(argv)
        .and_then(|m| <super::Cli as clap::FromArgMatches>::from_arg_matches(&m))
        .map_err(|e| Error::input(parse_error(&e, command)))?;
    let report = match parsed.command {
        super::Command::Insertion(a) => super::insertion::report_of(&a),
        super::Command::SensorCalibrate(a) => super::sensor::calibration(&a),
        _ => Err(Error::input(format!("{command} is answered as a query")).into()),
    };
    report.map_err(|e| match e {
        super::Failure::Lib(Error::Input(m)) => Error::input(spec_words(&m)).into(),
        other => other,
    })
}

/// A command-line parse error as one line about the spec's parameters, without usage.
fn parse_error(e: &clap::Error, command: &str) -> String {
    let text = e.to_string();
    let lines: Vec<&str> = text
        .lines()
        .map(str::trim)
        .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
        .filter(|l| !l.is_empty())
        .collect();
    let joined = lines.join(" ");
    let joined = joined.strip_prefix("error: ").unwrap_or(&joined);
    let missing = "the following required arguments were not provided:";
    match joined.strip_prefix(missing) {
        Some(names) => format!("{command} needs {}", spec_words(names.trim())),
        None => spec_words(joined),
    }
}

/// Flags in a message as the spec's parameters: `--peg-diameter <M>` becomes
/// `peg_diameter`.
fn spec_words(text: &str) -> String {
    let mut out = Vec::new();
    let mut words = text.split(' ').peekable();
    while let Some(w) = words.next() {
        let quote = w.starts_with('\'');
        let Some(flag) = w.trim_start_matches('\'').strip_prefix("--") else {
            out.push(w.to_string());
            continue;
        };
        let name: String = flag
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '-')
            .collect();
        let rest = &flag[name.len()..];
        // A value placeholder after the flag (`<M>`) says nothing in a spec.
        if words.peek().is_some_and(|n| n.starts_with('<')) {
            words.next();
        }
        let rest = if quote {
            rest.trim_start_matches('\'')
        } else {
            rest
        };
        out.push(format!("`{}`{rest}", name.replace('-', "_")));
    }
    out.join(" ")
}

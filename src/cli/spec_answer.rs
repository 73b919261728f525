//! One entry of `statics run` answered: the robot it names (moved to its `at`, if any), its
//! query or sweep through the same code as the commands, its JSON result and its table.

use super::spec_files::{robot, Confinement, RobotCache};
use super::{warn, Result};
use statics::report::{number, Format, Style};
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
    let robot = robot(spec, entry, dir, at, robots)?;
    // With `at`, the question about the arm whose tool point is moved there.
    let contact = r.contact(&robot, command)?;
    let robot = match contact {
        Some(c) => c.robot(&robot),
        None => robot,
    };
    let r = r.at_contact(contact);
    if command == "sweep" {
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
        return Ok((json, String::new()));
    }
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
    let report = statics::report::report(&robot, &query, &answer, &style)?;
    if r.strict() {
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

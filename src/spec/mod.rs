//! Query specs: a YAML problem set on one robot (`statics run SPEC.yaml`), read into typed
//! entries. Each entry names one command and its parameters with the same names as the
//! command's flags; the CLI turns an entry into exactly those flags.

pub mod expect;
mod params;
mod pieces;
pub use expect::Expected;
pub use params::{allowed, Params};
pub use pieces::Pending;
pub mod resolve;

use crate::error::{Error, Result};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// A problem set: defaults and a list of queries.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Default robot for every entry: a built-in name or a path relative to the spec.
    #[serde(default)]
    pub robot: Option<String>,
    /// Default tool link (URDF) or body or site (MJCF) ending the chain, as `--tip`.
    #[serde(default)]
    pub tip: Option<String>,
    /// Default root link or body of the chain, as `--root`.
    #[serde(default)]
    pub root: Option<String>,
    /// Default `frame` for the entries whose command takes one.
    #[serde(default)]
    pub frame: Option<String>,
    /// Default `rad` (angles in radians) for every entry.
    #[serde(default)]
    pub rad: Option<bool>,
    /// Default elbow branch for poses on planar arms.
    #[serde(default)]
    pub elbow: Option<String>,
    /// The entries, run in order.
    pub queries: Vec<Entry>,
}

/// One query of a spec: one command with its parameters, and optional checks.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    /// The entry's name, shown in reports and used by `--only`.
    pub name: String,
    /// This entry's robot, instead of the spec's.
    #[serde(default)]
    pub robot: Option<String>,
    /// This entry's tip, instead of the spec's.
    #[serde(default)]
    pub tip: Option<String>,
    /// This entry's root, instead of the spec's.
    #[serde(default)]
    pub root: Option<String>,
    /// Default `frame` for this entry.
    #[serde(default)]
    pub frame: Option<String>,
    /// A `torques` query.
    #[serde(default)]
    pub torques: Option<Box<Params>>,
    /// A `wrench` query.
    #[serde(default)]
    pub wrench: Option<Box<Params>>,
    /// An `estimate-mass` query.
    #[serde(default, rename = "estimate-mass")]
    pub estimate_mass: Option<Box<Params>>,
    /// A `jacobian` query.
    #[serde(default)]
    pub jacobian: Option<Box<Params>>,
    /// An `fk` query.
    #[serde(default)]
    pub fk: Option<Box<Params>>,
    /// An `ik` query.
    #[serde(default)]
    pub ik: Option<Box<Params>>,
    /// A `sweep`, written to `output`.
    #[serde(default)]
    pub sweep: Option<Box<Params>>,
    /// A `capacity` query.
    #[serde(default)]
    pub capacity: Option<Box<Params>>,
    /// An `ellipsoid` query.
    #[serde(default)]
    pub ellipsoid: Option<Box<Params>>,
    /// A `stiffness` query.
    #[serde(default)]
    pub stiffness: Option<Box<Params>>,
    /// A `sensor` query.
    #[serde(default)]
    pub sensor: Option<Box<Params>>,
    /// A `polytope` query.
    #[serde(default)]
    pub polytope: Option<Box<Params>>,
    /// An `insertion` question.
    #[serde(default)]
    pub insertion: Option<Box<Params>>,
    /// A `sensor-calibrate` fit.
    #[serde(default, rename = "sensor-calibrate")]
    pub sensor_calibrate: Option<Box<Params>>,
    /// Expected result fields (a number, a list of numbers or true/false; `a.b` reaches
    /// into an object), and `tol` (absolute, default 1e-6).
    #[serde(default)]
    pub expect: Option<BTreeMap<String, Expected>>,
    /// Sweep rows go here (relative to the spec).
    #[serde(default)]
    pub output: Option<String>,
    /// Sweep plot (relative to the spec).
    #[serde(default)]
    pub plot: Option<String>,
}

/// The commands an entry can name.
pub const COMMANDS: [&str; 14] = [
    "torques",
    "wrench",
    "estimate-mass",
    "jacobian",
    "fk",
    "ik",
    "sweep",
    "capacity",
    "ellipsoid",
    "stiffness",
    "sensor",
    "polytope",
    "insertion",
    "sensor-calibrate",
];

impl Entry {
    /// The entry's one command and its parameters; `at` names the entry in messages.
    pub fn command(&self, at: &str) -> Result<(&'static str, &Params)> {
        // Boxed: an entry names one command, and fourteen unboxed parameter sets would make
        // every entry of a long spec kilobytes.
        let all: [(&'static str, &Option<Box<Params>>); 14] = [
            ("torques", &self.torques),
            ("wrench", &self.wrench),
            ("estimate-mass", &self.estimate_mass),
            ("jacobian", &self.jacobian),
            ("fk", &self.fk),
            ("ik", &self.ik),
            ("sweep", &self.sweep),
            ("capacity", &self.capacity),
            ("ellipsoid", &self.ellipsoid),
            ("stiffness", &self.stiffness),
            ("sensor", &self.sensor),
            ("polytope", &self.polytope),
            ("insertion", &self.insertion),
            ("sensor-calibrate", &self.sensor_calibrate),
        ];
        let named: Vec<(&'static str, &Params)> = all
            .iter()
            .filter_map(|(n, p)| p.as_deref().map(|p| (*n, p)))
            .collect();
        let (command, params) = match named.as_slice() {
            [one] => *one,
            [] => {
                return Err(Error::input(format!(
                    "{at}: names no command (one of {})",
                    COMMANDS.join(", ")
                )))
            }
            many => {
                let names: Vec<&str> = many.iter().map(|(n, _)| *n).collect();
                return Err(Error::input(format!(
                    "{at}: names {} commands ({}); an entry runs one",
                    many.len(),
                    names.join(", ")
                )));
            }
        };
        let ok = allowed(command);
        if let Some(bad) = params.given().into_iter().find(|g| !ok.contains(g)) {
            return Err(Error::input(format!(
                "{at}: {command} takes no `{bad}` (it takes: {})",
                ok.join(", ")
            )));
        }
        if command == "sweep" {
            match &params.vary {
                Some(v) if v.len() == 1 => {}
                Some(_) => return Err(Error::input(format!("{at}: a sweep varies exactly one name"))),
                None => {
                    return Err(Error::input(format!(
                        "{at}: a sweep needs `vary`, e.g. vary: {{x: [0.2, 1.1, 0.01]}}"
                    )))
                }
            }
            if self.output.is_none() {
                return Err(Error::input(format!(
                    "{at}: a sweep in a spec needs `output:` (a CSV or JSON file for its rows)"
                )));
            }
        } else if self.output.is_some() || self.plot.is_some() {
            return Err(Error::input(format!(
                "{at}: `output` and `plot` belong to sweeps"
            )));
        }
        if self.expect.is_some() && matches!(command, "sweep" | "ik" | "jacobian" | "ellipsoid") {
            return Err(Error::input(format!(
                "{at}: {command} gives no single result to check: `expect` works with the other commands"
            )));
        }
        if let Some(tol) = self.expect.as_ref().and_then(|e| e.get("tol")) {
            if !matches!(tol, Expected::Number(t) if t.is_finite() && *t >= 0.0) {
                return Err(Error::input(format!(
                    "{at}: expect: `tol` must be a number >= 0 (the largest difference that passes)"
                )));
            }
        }
        Ok((command, params))
    }
}

/// Parses a spec; `source` names the file in messages.
pub fn parse(text: &str, source: &str) -> Result<Spec> {
    let spec: Spec = match pieces::parse(text, source) {
        Some(spec) => spec,
        None => crate::load::yaml::deserialize(text, source)?,
    };
    check_names(spec.queries.iter().map(|e| e.name.as_str()), source)?;
    Ok(spec)
}

/// Reads a spec for running its entries one at a time: the spec without its entries (its
/// `queries` empty), and every entry, checked as [`parse`] checks it, but kept as its text
/// where the spec cuts into entries, so that a spec of many entries holds about its own
/// size in memory until each is taken ([`Pending::entry`]).
pub fn read(text: &str, source: &str) -> Result<(Spec, Vec<Pending>)> {
    let (spec, pending) = match pieces::checked(text, source) {
        Some(read) => read,
        None => {
            let mut spec: Spec = crate::load::yaml::deserialize(text, source)?;
            let entries = std::mem::take(&mut spec.queries);
            (spec, entries.into_iter().map(Pending::parsed).collect())
        }
    };
    check_names(pending.iter().map(Pending::name), source)?;
    Ok((spec, pending))
}

/// Refuses a spec without entries, or an entry name with a control character.
fn check_names<'a>(names: impl ExactSizeIterator<Item = &'a str>, source: &str) -> Result<()> {
    if names.len() == 0 {
        return Err(Error::input(format!("{source}: `queries` is empty")));
    }
    for name in names {
        if let Some(c) = name.chars().find(|c| c.is_control()) {
            return Err(Error::input(format!(
                "{source}: entry {name:?}: the name holds a control character (U+{:04X}); names must be printable",
                u32::from(c)
            )));
        }
    }
    Ok(())
}

/// The line (1-based) of every entry name in the spec text, the first where a name repeats:
/// one pass over the text, however many entries (a line per entry looked up by rescanning
/// the text made a spec of 40,000 entries take most of a minute).
pub fn entry_lines(text: &str) -> std::collections::HashMap<String, usize> {
    let mut lines = std::collections::HashMap::new();
    for (i, l) in text.lines().enumerate() {
        let l = l.trim_start().trim_start_matches('-').trim_start();
        if let Some(rest) = l.strip_prefix("name:") {
            let v = rest.trim();
            let v = v.strip_prefix('"').and_then(|v| v.strip_suffix('"')).unwrap_or(v);
            let v = v
                .strip_prefix('\'')
                .and_then(|v| v.strip_suffix('\''))
                .unwrap_or(v);
            lines.entry(v.to_string()).or_insert(i + 1);
        }
    }
    lines
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| crate::output::number(*x))
        .collect::<Vec<_>>()
        .join(",")
}

fn pairs(m: &BTreeMap<String, f64>) -> String {
    m.iter()
        .map(|(k, v)| format!("{k}={}", crate::output::number(*v)))
        .collect::<Vec<_>>()
        .join(",")
}

/// A path from the spec, relative to the spec's folder.
pub fn beside(dir: &Path, p: &str) -> String {
    dir.join(p).display().to_string()
}

/// The chain an entry asks for: its own `tip` and `root`, else the spec's.
pub fn chain_choice(spec: &Spec, entry: &Entry) -> crate::load::ChainChoice {
    crate::load::ChainChoice {
        tip: entry.tip.clone().or_else(|| spec.tip.clone()),
        root: entry.root.clone().or_else(|| spec.root.clone()),
    }
}

/// `--robot` (beside the spec unless built in), `--tip` and `--root` of an entry.
fn robot_flags(spec: &Spec, entry: &Entry, dir: &Path, at: &str) -> Result<Vec<String>> {
    let robot = entry.robot.as_ref().or(spec.robot.as_ref()).ok_or_else(|| {
        Error::input(format!(
            "{at}: no robot: give `robot:` at the top of the spec or in the entry"
        ))
    })?;
    let robot = if crate::load::builtin::source(robot).is_some() {
        robot.clone()
    } else {
        beside(dir, robot)
    };
    let mut a = vec!["--robot".to_string(), robot];
    let choice = chain_choice(spec, entry);
    for (name, v) in [("--tip", choice.tip), ("--root", choice.root)] {
        if let Some(v) = v {
            a.extend([name.to_string(), v]);
        }
    }
    Ok(a)
}

/// An insertion's flags and their values, where given.
fn insertion_flags(p: &Params, at: &str) -> Result<Vec<(&'static str, Option<String>)>> {
    let mut flags: Vec<(&'static str, Option<String>)> = [
        ("peg-diameter", p.peg_diameter),
        ("hole-diameter", p.hole_diameter),
        ("friction", p.friction),
        ("tilt", p.tilt),
        ("depth", p.depth),
        ("lateral-force", p.lateral_force),
        ("insertion-force", p.insertion_force),
        ("moment", p.moment),
        ("initial-offset", p.initial_offset),
        ("initial-tilt", p.initial_tilt),
        ("lateral-stiffness", p.lateral_stiffness),
        ("angular-stiffness", p.angular_stiffness),
        ("support-distance", p.support_distance),
        ("chamfer", p.chamfer),
    ]
    .into_iter()
    .map(|(name, v)| (name, v.map(crate::output::number)))
    .collect();
    if let Some(d) = &p.depths {
        let [from, to] = d[..] else {
            return Err(Error::input(format!(
                "{at}: depths: give [from, to] in m, e.g. depths: [0, 0.02]"
            )));
        };
        let depths = format!("{}:{}", crate::output::number(from), crate::output::number(to));
        flags.push(("depths", Some(depths)));
    }
    Ok(flags)
}

/// The command line an entry stands for (without the program name and --format), for
/// `statics run --commands`.
pub fn command_line(
    spec: &Spec,
    entry: &Entry,
    command: &str,
    p: &Params,
    dir: &Path,
    at: &str,
) -> Result<Vec<String>> {
    let mut a: Vec<String> = vec![command.to_string()];
    // An insertion takes its support from a robot only when it gives the joint values.
    let needs_robot = command != "insertion" || p.q.is_some();
    if needs_robot {
        a.extend(robot_flags(spec, entry, dir, at)?);
    }
    let mut flag = |name: &str, value: Option<String>| {
        if let Some(v) = value {
            a.push(format!("--{name}"));
            a.push(v);
        }
    };
    if let Some(vary) = &p.vary {
        if let Some((name, r)) = vary.iter().next() {
            let parts: Vec<String> = r.iter().map(|x| crate::output::number(*x)).collect();
            flag("vary", Some(format!("{name}={}", parts.join(":"))));
        }
    }
    flag("points", p.points.map(|n| n.to_string()));
    flag("q", p.q.as_deref().map(list));
    flag("pose", p.pose.as_ref().map(pairs));
    flag("tau", p.tau.as_deref().map(list));
    flag("current", p.current.as_deref().map(list));
    flag("tau-error", p.tau_error.as_deref().map(list));
    flag("force", p.force.as_ref().map(pairs));
    flag("direction", p.direction.as_ref().map(pairs));
    flag("reading", p.reading.as_ref().map(pairs));
    flag("capacity", p.capacity.as_ref().map(pairs));
    flag("payload", p.payload.map(crate::output::number));
    flag("payload-com", p.payload_com.as_deref().map(list));
    flag("at", p.at.as_deref().map(list));
    flag("seed-q", p.seed_q.as_deref().map(list));
    flag("components", p.components.as_ref().map(|c| c.join(",")));
    flag("measurements", p.measurements.as_ref().map(|m| beside(dir, m)));
    flag("load", p.load.as_ref().map(|m| beside(dir, m)));
    for (name, v) in insertion_flags(p, at)? {
        flag(name, v);
    }
    let frame = p.frame.clone().or(entry.frame.clone()).or(spec.frame.clone());
    // The spec's default frame goes to the commands that take one.
    if allowed(command).contains(&"frame") {
        flag("frame", frame);
    }
    // The spec's default elbow goes to the commands that take poses.
    if allowed(command).contains(&"elbow") {
        flag("elbow", p.elbow.clone().or(spec.elbow.clone()));
    }
    for (name, on) in [
        ("no-gravity", p.no_gravity),
        ("pinv", p.pinv),
        ("strict", p.strict),
        ("currents", p.currents),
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

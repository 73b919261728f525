//! Where a spec reads and writes: the robot each entry uses, and the folders its outputs
//! may go to (its own, and those the user allows), never over its own inputs.

use super::warn;
use statics::spec::{beside, Entry, Spec};
use statics::{Error, Robot};
use std::path::{Path, PathBuf};

/// Where a spec may write: its own folder and the folders the user allowed; never over
/// its own inputs.
pub struct Confinement {
    pub dirs: Vec<PathBuf>,
    pub inputs: Vec<PathBuf>,
}

impl Confinement {
    /// The spec's own folder and the `allowed` ones; the spec file and its robot files as
    /// inputs.
    pub fn new(
        spec: &Spec,
        entry_robots: &[&str],
        spec_path: &Path,
        dir: &Path,
        allowed: &[PathBuf],
    ) -> statics::Result<Confinement> {
        let canonical_dir = std::fs::canonicalize(if dir.as_os_str().is_empty() {
            Path::new(".")
        } else {
            dir
        })
        .map_err(|e| Error::read(dir.display().to_string(), e))?;
        let mut dirs = vec![canonical_dir.clone()];
        for d in allowed {
            dirs.push(std::fs::canonicalize(d).map_err(|e| Error::read(d.display().to_string(), e))?);
        }
        // The spec itself and every robot file it names are inputs, never outputs.
        let mut inputs: Vec<PathBuf> = std::fs::canonicalize(spec_path).into_iter().collect();
        for name in entry_robots.iter().copied().chain(spec.robot.as_deref()) {
            if let Ok(p) = std::fs::canonicalize(dir.join(name)) {
                inputs.push(p);
            }
        }
        Ok(Confinement { dirs, inputs })
    }

    /// `path` (relative to the spec's folder) resolved, or why the spec may not write there.
    pub fn check(&self, path: &Path) -> statics::Result<()> {
        let refuse = |why: String| Error::input(format!("output {}: {why}", path.display()));
        let parent = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        let folder = std::fs::canonicalize(parent).map_err(|_| refuse("its folder does not exist".into()))?;
        let mut resolved = folder.join(path.file_name().unwrap_or_default());
        if let Ok(target) = std::fs::canonicalize(&resolved) {
            // An existing link is followed to where it points.
            resolved = target;
        }
        if !self.dirs.iter().any(|d| resolved.starts_with(d)) {
            return Err(refuse(format!(
                "{} is outside the spec's folder; a spec writes only there unless --allow-output-dir names the folder",
                resolved.display()
            )));
        }
        if self.inputs.contains(&resolved) {
            return Err(refuse("it is one of the spec's own inputs".into()));
        }
        Ok(())
    }
}

/// Each entry's equivalent command line, quoted for a shell, with where it writes.
pub fn command_lines(
    spec: &Spec,
    entries: impl Iterator<Item = statics::spec::Pending>,
    dir: &Path,
    source: &str,
) -> statics::Result<String> {
    let mut out = String::new();
    for p in entries {
        let e = &p.entry(source)?;
        let at = format!("{source}: entry '{}'", e.name);
        let (command, params) = e.command(&at)?;
        let line = statics::spec::command_line(spec, e, command, params, dir, &at)?;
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
    Ok(out)
}

/// The robots a run has loaded, by name: each is read (and its warnings told) once,
/// however many entries use it.
pub type RobotCache = std::cell::RefCell<std::collections::HashMap<String, Robot>>;

/// The entry's robot: its own, or the spec's (a built-in name or a path beside the spec).
pub fn robot(spec: &Spec, entry: &Entry, dir: &Path, at: &str, cache: &RobotCache) -> statics::Result<Robot> {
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
    let choice = statics::spec::chain_choice(spec, entry);
    // One robot file is several robots when entries end its chain at different links.
    let key = format!("{name}\n{:?}\n{:?}", choice.tip, choice.root);
    if let Some(robot) = cache.borrow().get(&key) {
        return Ok(robot.clone());
    }
    let loaded = statics::load::resolve(&name, &choice)?;
    for w in &loaded.warnings {
        warn(w);
    }
    cache.borrow_mut().insert(key, loaded.robot.clone());
    Ok(loaded.robot)
}

//! A tool load file: the bodies the tool carries, as they are bought.
//!
//! ```yaml
//! bodies:
//!   - {name: changer, mass: 0.4, com: [0, 0, 0.015]}
//!   - {name: gripper, mass: 1.2, com: [0, 0, 0.03], at: [0, 0, 0.03]}
//!   - {name: part, mass: 0.8, com: [0.02, 0, 0.15]}
//! ```
//! `com` is each body's centre of mass in tool axes (m) from the tool point, or from `at`
//! (where the body is mounted, tool axes) when given.

use crate::error::{Error, Result};
use crate::model::body::Body;
use serde::Deserialize;
use std::path::Path;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LoadFile {
    bodies: Vec<BodyFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct BodyFile {
    #[serde(default)]
    name: Option<String>,
    mass: f64,
    #[serde(default)]
    com: [f64; 3],
    #[serde(default)]
    at: [f64; 3],
}

/// The bodies of the load file at `path`, each checked.
pub fn read(path: &Path) -> Result<Vec<Body>> {
    let shown = path.display().to_string();
    let text = super::read_text(path)?;
    parse(&text, &shown)
}

/// The bodies of a load file's text (`source` names it in messages).
pub fn parse(text: &str, source: &str) -> Result<Vec<Body>> {
    let file: LoadFile = super::yaml::deserialize(text, source)?;
    if file.bodies.is_empty() {
        return Err(Error::input(format!(
            "{source}: bodies: the list is empty; give at least one body"
        )));
    }
    file.bodies
        .into_iter()
        .enumerate()
        .map(|(i, b)| {
            let name = b.name.unwrap_or_else(|| format!("body {}", i + 1));
            let at = format!("{source}: bodies[{i}] ({name})");
            if !(b.mass.is_finite() && b.mass >= 0.0) {
                return Err(Error::input(format!(
                    "{at}: mass {} kg is not a mass (finite and >= 0)",
                    b.mass
                )));
            }
            if !b.com.iter().chain(&b.at).all(|v| v.is_finite()) {
                return Err(Error::input(format!(
                    "{at}: com and at must be finite (m, tool axes)"
                )));
            }
            Ok(Body {
                name,
                mass: b.mass,
                com: [b.com[0] + b.at[0], b.com[1] + b.at[1], b.com[2] + b.at[2]],
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bodies_mounted_at_an_offset_and_bad_ones() {
        let b = parse(
            "bodies:\n  - {name: g, mass: 1.2, com: [0, 0, 0.03], at: [0, 0, 0.03]}\n  - {mass: 0.8, com: [0.02, 0, 0.15]}\n",
            "t.yaml",
        )
        .unwrap();
        assert_eq!(b[0].com, [0.0, 0.0, 0.06]);
        assert_eq!(b[1].name, "body 2");
        let e = parse("bodies:\n  - {name: g, mass: -1}\n", "t.yaml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("bodies[0] (g): mass -1 kg is not a mass"), "{e}");
        let e = parse("bodies:\n  - {name: g, mass: 1, colour: red}\n", "t.yaml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("t.yaml:2") && e.contains("colour"), "{e}");
        assert!(parse("bodies: []\n", "t.yaml").is_err());
    }
}

//! The built-in robots: the YAML files under robots/, embedded in the binary.

use crate::error::Result;
use crate::model::Robot;

/// (name, YAML text) of every built-in robot.
const BUILTINS: [(&str, &str); 6] = [
    ("planar-3r", include_str!("../../robots/planar-3r.yaml")),
    ("vertical-2r", include_str!("../../robots/vertical-2r.yaml")),
    ("planar-pr", include_str!("../../robots/planar-pr.yaml")),
    ("puma560", include_str!("../../robots/puma560.yaml")),
    ("stanford", include_str!("../../robots/stanford.yaml")),
    ("ur5", include_str!("../../robots/ur5.yaml")),
];

/// The built-in robots' names.
pub const NAMES: [&str; 6] = [
    BUILTINS[0].0,
    BUILTINS[1].0,
    BUILTINS[2].0,
    BUILTINS[3].0,
    BUILTINS[4].0,
    BUILTINS[5].0,
];

/// The YAML source of a built-in robot.
pub fn source(name: &str) -> Option<&'static str> {
    BUILTINS.iter().find(|(n, _)| *n == name).map(|(_, text)| *text)
}

/// Parses a built-in robot; `None` when no built-in has that name.
pub fn try_load(name: &str) -> Option<Result<Robot>> {
    source(name).map(|text| super::yaml::parse(text, &format!("builtin:{name}")))
}

/// Parses a built-in robot by name.
pub fn load(name: &str) -> Result<Robot> {
    try_load(name).unwrap_or_else(|| {
        Err(crate::error::Error::UnknownRobot {
            name: name.to_string(),
            nearest: nearest(name).map(str::to_string),
            builtins: NAMES.join(", "),
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_parses_with_its_own_name() {
        for name in NAMES {
            let robot = load(name).unwrap();
            assert_eq!(robot.name, name);
            assert!(robot.description.is_some(), "{name} has no description");
        }
        assert!(try_load("nope").is_none());
    }
}

/// The built-in name nearest to `name`, ignoring case, hyphens and underscores, within a
/// couple of typing slips; for "did you mean" in messages.
pub fn nearest(name: &str) -> Option<&'static str> {
    let fold = |s: &str| -> Vec<char> {
        s.chars()
            .filter(|c| !matches!(c, '-' | '_' | ' '))
            .flat_map(char::to_lowercase)
            .collect()
    };
    let asked = fold(name);
    NAMES
        .iter()
        .map(|n| (super::tip_names::edit_distance(&asked, &fold(n)), *n))
        .filter(|(d, n)| *d <= 2.max(n.len() / 4))
        .min()
        .map(|(_, n)| n)
}

#[cfg(test)]
mod suggestion_tests {
    use super::nearest;

    #[test]
    fn near_names_are_suggested() {
        assert_eq!(nearest("Planar-3R"), Some("planar-3r"));
        assert_eq!(nearest("planar3r"), Some("planar-3r"));
        assert_eq!(nearest("PUMA-560"), Some("puma560"));
        assert_eq!(nearest("ur6"), Some("ur5"));
        assert_eq!(nearest("kuka-kr210"), None);
    }
}

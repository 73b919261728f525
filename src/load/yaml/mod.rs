//! The YAML robot description: a serde mirror of the file (the only module that touches
//! serde_yaml) and its validating conversion into the kinematic model.
//!
//! Conventions, with q the joint variable (angles in degrees in the file, unless it says
//! `angles: radians`):
//! - `dh` (standard, Spong/Corke): link frame i = Rz(theta) Tz(d) Tx(a) Rx(alpha) after frame i-1;
//!   revolute theta = q + offset, prismatic d = q + offset.
//! - `mdh` (modified, Craig): Rx(alpha) Tx(a) Rz(theta) Tz(d), same joint variables.
//! - `planar`: revolute Rz(q + offset) Tx(a); prismatic Rz(theta) Tx(q + offset).
//!
//! `com` is given in the link frame (after the joint's full transform); the model wants it
//! in the joint's moving frame, so the fixed part after the motion is applied to it here.
mod build;
mod errors;
mod schema;
mod wrapper;

use super::{ChainChoice, Loaded};
use crate::error::{Error, Result};
use crate::model::Robot;
use build::build;
use errors::{check_nesting, is_blank, parse_error};
use schema::{Convention, KindFile, RobotFile};
use std::path::Path;
use wrapper::wrap_urdf;

/// Parses and validates a YAML robot description. `source_name` (a path or `builtin:NAME`)
/// prefixes every message; syntax, type and unknown-key errors carry `line:column`.
pub fn parse(text: &str, source_name: &str) -> Result<Robot> {
    parse_file(text, source_name, None, &ChainChoice::default()).map(|l| l.robot)
}

/// Any YAML document into a serde type, with the loader's checks and error positions
/// (`file:line:column`): for other YAML files of the project, such as query specs.
pub fn deserialize<T: serde::de::DeserializeOwned>(text: &str, source_name: &str) -> Result<T> {
    check_nesting(text, source_name)?;
    if is_blank(text) {
        return Err(Error::Parse {
            location: source_name.to_string(),
            message: "the file is empty".into(),
        });
    }
    serde_yaml::from_str(text).map_err(|e| parse_error(&e, text, source_name))
}

/// Parses a YAML description read from a file in `dir`: a chain of joints, or a wrapper
/// around a URDF (`urdf:` relative to `dir`) that adds gravity, a task space and the tip.
/// `choice` (from the command line) overrides the wrapper's `tip` and `root`.
pub fn parse_file(text: &str, source_name: &str, dir: Option<&Path>, choice: &ChainChoice) -> Result<Loaded> {
    check_nesting(text, source_name)?;
    // A file of nothing but comments and blanks reads as null: say that, not "missing field".
    if is_blank(text) {
        return Err(Error::Parse {
            location: source_name.to_string(),
            message: "the file is empty: a robot needs at least `name`, `convention` and `joints`".into(),
        });
    }
    let file: RobotFile = serde_yaml::from_str(text).map_err(|e| parse_error(&e, text, source_name))?;
    let model_err = |message: String| Error::Model {
        source_name: source_name.to_string(),
        message,
    };
    if file.urdf.is_some() || file.mjcf.is_some() {
        return wrap_urdf(file, source_name, dir, choice);
    }
    if file.tip.is_some() || file.root.is_some() {
        return Err(model_err(
            "`tip` and `root` belong to a URDF or MJCF wrapper (with `urdf:` or `mjcf:`)".into(),
        ));
    }
    super::refuse_choice(choice, source_name)?;
    let mut warnings = radian_looking_angles(&file, source_name);
    warnings.extend(mistaken_links(&file, source_name));
    let robot = build(file, source_name)?;
    robot.validate(source_name)?;
    Ok(Loaded { robot, warnings })
}

/// Lengths beyond this look like millimetres written as metres.
const LONGEST_LINK: f64 = 20.0;

/// The link mistakes students make: a planar link's centre of mass outside the link (the
/// link frame sits at its far end, so the link runs from x = -a to 0: `com: [a/2, 0, 0]` is
/// the sign slip for the midpoint `[-a/2, 0, 0]`), and a length that looks like millimetres.
fn mistaken_links(file: &RobotFile, source_name: &str) -> Vec<String> {
    let planar = matches!(file.convention, Some(Convention::Planar));
    let mut out = Vec::new();
    for (i, jf) in file.joints.iter().flatten().enumerate() {
        let name = jf.name.clone().unwrap_or_else(|| format!("j{}", i + 1));
        let at = format!("{source_name}: joints[{i}] ({name})");
        for (key, value) in [("a", jf.a), ("d", jf.d)] {
            if let Some(v) = value.filter(|v| v.abs() > LONGEST_LINK) {
                out.push(format!(
                    "{at}: {key} = {v} m is longer than {LONGEST_LINK} m: lengths are metres; is it millimetres ({} m)?",
                    crate::output::tidy(v / 1000.0)
                ));
            }
        }
        let a = jf.a.unwrap_or(0.0);
        let x = jf.com[0];
        if planar
            && matches!(jf.kind, KindFile::Revolute)
            && jf.mass > 0.0
            && a > 0.0
            && (x > 0.01 * a || x < -1.01 * a)
        {
            out.push(format!(
                "{at}: com x = {} lies outside its link: the link frame sits at the link's far end, so the link runs \
                 from x = -{a} to 0, and mid-link is com: [{}, 0, 0]",
                crate::output::tidy(x),
                crate::output::tidy(-a / 2.0)
            ));
        }
    }
    out
}

/// Angles of a DH or MDH table that look like radians (within 1e-3 of pi/2, pi, 3 pi/2
/// or 2 pi): the file's angles are degrees, so 1.5708 is a twist of 1.57 degrees.
fn radian_looking_angles(file: &RobotFile, source_name: &str) -> Vec<String> {
    if !matches!(file.convention, Some(Convention::Dh | Convention::Mdh))
        || file.unit() == crate::model::AngleUnit::Radians
    {
        return Vec::new();
    }
    let mut out = Vec::new();
    for (i, jf) in file.joints.iter().flatten().enumerate() {
        for (key, value) in [("alpha", jf.alpha), ("theta", jf.theta), ("offset", jf.offset)] {
            let Some(v) = value else { continue };
            if let Some(k) =
                (1..=4).find(|k| (v.abs() - f64::from(*k) * std::f64::consts::FRAC_PI_2).abs() < 1e-3)
            {
                let name = jf.name.clone().unwrap_or_else(|| format!("j{}", i + 1));
                out.push(format!(
                    "{source_name}: joints[{i}] ({name}): {key} {v} looks like radians ({k} pi/2); the file's angles \
                     are degrees, so it is read as {v} deg (write {} for {k} pi/2)",
                    crate::output::tidy(v.signum() * 90.0 * f64::from(k))
                ));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn err(text: &str) -> String {
        parse(text, "t.yaml").unwrap_err().to_string()
    }

    #[test]
    fn unknown_key_names_key_and_line() {
        let e = err("name: x\nconvention: planar\njoints:\n  - {type: revolute, a: 1, colour: red}\n");
        assert!(e.starts_with("t.yaml:4:"), "{e}");
        assert!(e.contains("unknown field `colour`"), "{e}");
    }

    #[test]
    fn wrong_type_and_syntax_carry_positions() {
        let e = err("name: x\nconvention: planar\njoints:\n  - {type: revolute, a: \"0.5\"}\n");
        assert!(
            e.starts_with("t.yaml:4:") && e.contains("invalid type: string \"0.5\", expected a number"),
            "{e}"
        );
        let e = err("name: x\nconvention: [planar\n");
        assert!(e.starts_with("t.yaml:"), "{e}");
    }

    #[test]
    fn integers_are_numbers_and_defaults_apply() {
        let r = parse(
            "name: x\nconvention: planar\njoints:\n  - {type: revolute, a: 1}\n",
            "t",
        )
        .unwrap();
        assert_eq!(r.joints[0].mass, 0.0);
        assert_eq!(r.joints[0].name, "j1");
        assert_eq!(r.gravity, Vector3::new(0.0, 0.0, -9.81));
        assert_eq!(r.task_space.len(), 2);
        // a = 1 ends up in the tool transform.
        assert!((r.tool.translation.x - 1.0).abs() < 1e-15);
    }

    #[test]
    fn meaningless_keys_are_refused() {
        let e = err("name: x\nconvention: dh\njoints:\n  - {type: revolute, theta: 30}\n");
        assert!(e.contains("joints[0] (j1): `theta` is not allowed"), "{e}");
        let e = err("name: x\nconvention: dh\njoints:\n  - {type: prismatic, d: 0.1}\n");
        assert!(e.contains("`d` is not allowed"), "{e}");
    }

    #[test]
    fn bad_numbers_are_refused() {
        let e = err("name: x\nconvention: planar\njoints:\n  - {type: revolute, mass: -1}\n");
        assert!(e.contains("mass -1 must be"), "{e}");
        let e = err("name: x\nconvention: planar\njoints:\n  - {type: revolute, a: .nan}\n");
        assert!(e.contains("joints[0] (j1): a NaN is not a finite number"), "{e}");
        let e = err("name: x\nconvention: planar\njoints: []\n");
        assert!(e.contains("no joints"), "{e}");
        let e = err("name: x\nconvention: planar\ntask_space: [x, q]\njoints:\n  - {type: revolute}\n");
        assert!(e.contains("unknown component 'q'"), "{e}");
    }

    #[test]
    fn deep_nesting_is_refused_before_parsing() {
        let deep = format!(
            "name: x\nconvention: planar\njoints: {}{}\n",
            "[".repeat(10_000),
            "]".repeat(10_000)
        );
        let t = std::time::Instant::now();
        let e = err(&deep);
        assert!(e.starts_with("t.yaml:3:73: nesting deeper than 64 levels"), "{e}");
        assert!(t.elapsed().as_millis() < 100);
        // Brackets in quotes and comments do not count.
        let fine = format!(
            "name: \"{}\"\nconvention: planar # {}\njoints:\n  - {{type: revolute}}\n",
            "[".repeat(100),
            "{".repeat(100)
        );
        assert!(parse(&fine, "t").is_ok());
    }

    #[test]
    fn empty_file_says_so() {
        assert!(err("").contains("empty"), "{}", err(""));
    }

    /// The same arm in dh and mdh: its tool point must agree (Craig's and Spong's frames differ,
    /// the physical arm does not).
    #[test]
    fn dh_and_mdh_describe_the_same_arm() {
        let dh = "name: a\nconvention: dh\njoints:\n  - {type: revolute, a: 0.3, alpha: 90, d: 0.2}\n  - {type: revolute, a: 0.25, alpha: 0, d: 0.05}\n";
        let mdh = "name: a\nconvention: mdh\ntool: {xyz: [0.25, 0, 0]}\njoints:\n  - {type: revolute, a: 0, alpha: 0, d: 0.2}\n  - {type: revolute, a: 0.3, alpha: 90, d: 0.05}\n";
        let (r1, r2) = (parse(dh, "dh").unwrap(), parse(mdh, "mdh").unwrap());
        let mut w1 = crate::model::Workspace::new(&r1);
        let mut w2 = crate::model::Workspace::new(&r2);
        for q in [[0.0, 0.0], [0.7, -1.2], [2.0, 0.4]] {
            let t1 = *crate::algo::fk::forward_kinematics(&r1, &mut w1, &q).unwrap();
            let t2 = *crate::algo::fk::forward_kinematics(&r2, &mut w2, &q).unwrap();
            assert!((t1.translation.vector - t2.translation.vector).norm() < 1e-12);
        }
    }

    /// `angles: radians` reads every angle of the file (DH angles, limits, home, base and
    /// tool rpy) as radians: the same arm as its degree twin, with no radian-looking warning.
    #[test]
    fn radians_when_the_file_says_so() {
        let deg = "name: a\nconvention: dh\nbase: {rpy: [0, 0, 30]}\nhome: [45, -90]\njoints:\n  - {type: revolute, a: 0.3, alpha: 90, d: 0.2, offset: 90, limits: [-170, 170]}\n  - {type: revolute, a: 0.25, alpha: 0}\n";
        let h = std::f64::consts::FRAC_PI_2;
        let rad = format!(
            "name: a\nconvention: dh\nangles: radians\nbase: {{rpy: [0, 0, {}]}}\nhome: [{}, {}]\njoints:\n  - {{type: revolute, a: 0.3, alpha: {h}, d: 0.2, offset: {h}, limits: [{}, {}]}}\n  - {{type: revolute, a: 0.25, alpha: 0}}\n",
            h / 3.0,
            h / 2.0,
            -h,
            -170f64.to_radians(),
            170f64.to_radians()
        );
        let loaded = parse_file(&rad, "rad", None, &ChainChoice::default()).unwrap();
        assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
        let (r1, r2) = (parse(deg, "deg").unwrap(), loaded.robot);
        assert_eq!(r1.joints[0].limits, r2.joints[0].limits);
        let (h1, h2) = (r1.home.clone().unwrap(), r2.home.clone().unwrap());
        assert!(h1.iter().zip(&h2).all(|(a, b)| (a - b).abs() < 1e-15));
        let mut w1 = crate::model::Workspace::new(&r1);
        let mut w2 = crate::model::Workspace::new(&r2);
        for q in [[0.0, 0.0], [0.7, -1.2]] {
            let t1 = *crate::algo::fk::forward_kinematics(&r1, &mut w1, &q).unwrap();
            let t2 = *crate::algo::fk::forward_kinematics(&r2, &mut w2, &q).unwrap();
            assert!((t1.to_homogeneous() - t2.to_homogeneous()).norm() < 1e-12);
        }
        let bad = parse(
            "name: a\nconvention: dh\nangles: gradians\njoints: []\n",
            "t.yaml",
        )
        .unwrap_err();
        assert!(bad.to_string().contains("angles"), "{bad}");
    }
}

//! Parsers for command-line values (`--q`, `--tau`, `--force`) and their checks against a
//! robot, producing internal units. No maths here.

use crate::model::AngleUnit;
use crate::model::{JointKind, Robot};
use crate::{Error, Result};

/// A comma-separated list of finite numbers: `-10,20,30` or `1.5, 2`.
///
/// ```
/// use statics::input::values::numbers;
/// assert_eq!(numbers("--q", "-10, 20,30.5")?, vec![-10.0, 20.0, 30.5]);
/// assert_eq!(numbers("--q", "1,x").unwrap_err().to_string(), "--q: value 2 'x' is not a number");
/// # Ok::<(), statics::Error>(())
/// ```
pub fn numbers(flag: &str, text: &str) -> Result<Vec<f64>> {
    if text.trim().is_empty() {
        return Err(Error::input(format!("{flag}: no values given")));
    }
    text.split(',')
        .enumerate()
        .map(|(i, item)| number(flag, &format!("value {}", i + 1), item))
        .collect()
}

/// One finite number; `what` names it in the message.
pub fn number(flag: &str, what: &str, item: &str) -> Result<f64> {
    let item = item.trim();
    if item.is_empty() {
        return Err(Error::input(format!("{flag}: {what} is empty")));
    }
    let v: f64 = item
        .parse()
        .map_err(|_| Error::input(format!("{flag}: {what} '{item}' is not a number")))?;
    if !v.is_finite() {
        return Err(Error::input(format!(
            "{flag}: {what} '{item}' is not a finite number"
        )));
    }
    Ok(v)
}

/// `name=value` pairs: `fy=-10,mz=0.5`. Names are lower-cased; a repeated name is an error.
pub fn named(flag: &str, text: &str) -> Result<Vec<(String, f64)>> {
    named_with(flag, text, |name, value| {
        number(flag, &format!("'{name}'"), value)
    })
}

/// A wrench component's value, in N or N m, with an optional unit: `-10N`, `-0.01kN` for a
/// force, `2Nm`, `2N.m`, `0.002kNm` for a moment (any case).
fn wrench_value(flag: &str, name: &str, value: &str) -> Result<f64> {
    const FORCE: &[(&str, f64)] = &[("kn", 1000.0), ("n", 1.0)];
    const MOMENT: &[(&str, f64)] = &[("kn.m", 1000.0), ("knm", 1000.0), ("n.m", 1.0), ("nm", 1.0)];
    let moment = name.starts_with('m');
    let (units, other) = if moment { (MOMENT, FORCE) } else { (FORCE, MOMENT) };
    let t = value.trim();
    let lower = t.to_ascii_lowercase();
    let what = format!("'{name}'");
    for (unit, scale) in units {
        if let Some(num) = lower.strip_suffix(unit) {
            if num.trim().parse::<f64>().is_ok() {
                return Ok(number(flag, &what, &t[..num.len()])? * scale);
            }
        }
    }
    for (unit, _) in other {
        if let Some(num) = lower.strip_suffix(unit) {
            if num.trim().parse::<f64>().is_ok() {
                let expected = if moment {
                    "a moment: write N m (2Nm, 2N.m)"
                } else {
                    "a force: write N or kN"
                };
                return Err(Error::input(format!(
                    "{flag}: {what} '{t}' has the wrong unit: {name} is {expected}"
                )));
            }
        }
    }
    number(flag, &what, t)
}

/// [`named`] with `parse(name, value)` for the values.
fn named_with(
    flag: &str,
    text: &str,
    parse: impl Fn(&str, &str) -> Result<f64>,
) -> Result<Vec<(String, f64)>> {
    let mut out: Vec<(String, f64)> = Vec::new();
    for item in text.split(',') {
        let item = item.trim();
        if item.is_empty() {
            continue;
        }
        let Some((name, value)) = item.split_once('=') else {
            return Err(Error::input(format!(
                "{flag}: '{item}' needs a value: write it as name=value, e.g. fy=-10"
            )));
        };
        let name = name.trim().to_ascii_lowercase();
        let value = parse(&name, value)?;
        if out.iter().any(|(n, _)| *n == name) {
            return Err(Error::input(format!("{flag}: '{name}' is given twice")));
        }
        out.push((name, value));
    }
    Ok(out)
}

/// `name=value` pairs whose values may carry a unit (`x=600mm,phi=-90deg`), checked like
/// [`named`].
pub fn named_quantities(flag: &str, text: &str) -> Result<Vec<(String, f64, Option<Suffix>)>> {
    let mut out: Vec<(String, f64, Option<Suffix>)> = Vec::new();
    for item in text.split(',').map(str::trim).filter(|i| !i.is_empty()) {
        let Some((name, value)) = item.split_once('=') else {
            return Err(Error::input(format!(
                "{flag}: '{item}' needs a value: write it as name=value, e.g. x=0.6"
            )));
        };
        let name = name.trim().to_ascii_lowercase();
        let (v, suffix) = quantity(flag, &format!("'{name}'"), value)?;
        if out.iter().any(|(n, _, _)| *n == name) {
            return Err(Error::input(format!("{flag}: '{name}' is given twice")));
        }
        out.push((name, v, suffix));
    }
    Ok(out)
}

/// Checks that `values` has one entry per joint of `robot`; `what` names the quantity.
pub fn per_joint(flag: &str, robot: &Robot, values: &[f64], what: &str) -> Result<()> {
    if values.len() != robot.dof() {
        let joints = match &robot.coupling {
            Some(c) => format!(
                "{} independent joints (its chain of {} has {} that follow{} another by {})",
                robot.dof(),
                c.chain.len(),
                robot.followers(),
                if robot.followers() == 1 { "s" } else { "" },
                c.written_as
            ),
            None => format!("{} joints", robot.dof()),
        };
        return Err(Error::input(format!(
            "{flag}: {} has {joints}, so it needs {} {what}, but {} {} given",
            robot.name,
            robot.dof(),
            values.len(),
            if values.len() == 1 { "was" } else { "were" }
        )));
    }
    Ok(())
}

/// A unit written after a number: `61.9974deg`, `1.08rad`, `400mm`, `0.4m`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Suffix {
    /// Degrees.
    Deg,
    /// Radians.
    Rad,
    /// Metres.
    M,
    /// Millimetres.
    Mm,
}

impl Suffix {
    /// True for an angle's units.
    pub fn is_angle(self) -> bool {
        matches!(self, Suffix::Deg | Suffix::Rad)
    }

    /// The value in internal units (rad, m).
    pub fn to_internal(self, v: f64) -> f64 {
        match self {
            Suffix::Deg => v.to_radians(),
            Suffix::Rad | Suffix::M => v,
            Suffix::Mm => v / 1000.0,
        }
    }
}

/// A number with an optional unit suffix.
pub fn quantity(flag: &str, what: &str, item: &str) -> Result<(f64, Option<Suffix>)> {
    let t = item.trim();
    for (text, suffix) in [
        ("deg", Suffix::Deg),
        ("rad", Suffix::Rad),
        ("mm", Suffix::Mm),
        ("m", Suffix::M),
    ] {
        if let Some(num) = t.strip_suffix(text) {
            // "1e-3m" and "5m" have a number before the unit; "deg" alone does not.
            if num.trim().parse::<f64>().is_ok() {
                return Ok((number(flag, what, num)?, Some(suffix)));
            }
        }
    }
    Ok((number(flag, what, t)?, None))
}

/// Joint values given with `flag`, checked against `robot`: as the reports show them (in
/// `unit`) and in internal units. A value may carry its unit (`1.08rad`, `400mm`); one
/// that does not is in `unit` (degrees or radians for revolute joints, metres otherwise).
pub fn joint_values(flag: &str, robot: &Robot, text: &str, unit: AngleUnit) -> Result<(Vec<f64>, Vec<f64>)> {
    if text.trim().is_empty() {
        return Err(Error::input(format!("{flag}: no values given")));
    }
    let items: Vec<(f64, Option<Suffix>)> = text
        .split(',')
        .enumerate()
        .map(|(i, item)| quantity(flag, &format!("value {}", i + 1), item))
        .collect::<Result<_>>()?;
    let plain: Vec<f64> = items.iter().map(|(v, _)| *v).collect();
    per_joint(flag, robot, &plain, "joint values")?;
    let mut user = Vec::with_capacity(items.len());
    let mut internal = Vec::with_capacity(items.len());
    for (k, ((v, suffix), joint)) in items.iter().zip(&robot.joints).enumerate() {
        let q = match suffix {
            None => unit.joint_to_internal(joint.kind, *v),
            Some(s) if s.is_angle() == (joint.kind == JointKind::Revolute) => s.to_internal(*v),
            Some(_) => {
                return Err(Error::input(format!(
                    "{flag}: value {} '{}' has the unit of a {} joint, but joint {} ({}) is {}",
                    k + 1,
                    text.split(',').nth(k).unwrap_or("").trim(),
                    if joint.kind == JointKind::Revolute {
                        "prismatic"
                    } else {
                        "revolute"
                    },
                    k + 1,
                    joint.name,
                    joint.kind.name()
                )))
            }
        };
        internal.push(q);
        // A value in the unit the reports use is shown as written, not back from radians.
        let as_written = matches!(
            (suffix, unit),
            (None, _)
                | (Some(Suffix::Deg), AngleUnit::Degrees)
                | (Some(Suffix::Rad), AngleUnit::Radians)
                | (Some(Suffix::M), _)
        );
        user.push(if as_written {
            *v
        } else {
            unit.joint_to_user(joint.kind, q)
        });
    }
    Ok((user, internal))
}

/// True when joint values read as degrees look like radians: every revolute value is
/// within +-pi and every non-zero one is fractional (`1.08,-1.83,-0.82`), and at least one
/// is non-zero. Prismatic values do not count.
pub fn looks_like_radians(robot: &Robot, values: &[f64]) -> bool {
    let revolute: Vec<f64> = robot
        .joints
        .iter()
        .zip(values)
        .filter(|(j, _)| j.kind == JointKind::Revolute)
        .map(|(_, v)| *v)
        .collect();
    let nonzero: Vec<f64> = revolute.iter().copied().filter(|v| *v != 0.0).collect();
    !nonzero.is_empty()
        && revolute.iter().all(|v| v.abs() <= std::f64::consts::PI + 1e-9)
        && nonzero.iter().all(|v| v.fract() != 0.0)
}

/// `--payload KG`: a finite mass >= 0 (0 when not given).
pub fn payload(text: Option<&str>) -> Result<f64> {
    let Some(text) = text else { return Ok(0.0) };
    let m = number("--payload", "mass", text)?;
    if m < 0.0 {
        return Err(Error::input(format!("--payload: mass {m} kg is negative")));
    }
    Ok(m)
}

/// A point offset as `x,y,z` in m (`x,y` for a planar arm), from `flag`.
pub fn offset(flag: &str, robot: &Robot, text: &str) -> Result<[f64; 3]> {
    let v = numbers(flag, text)?;
    let want = if robot.planar { 2 } else { 3 };
    if v.len() != want {
        return Err(Error::input(format!(
            "{flag}: {} takes {want} numbers ({}) in m, {} given",
            robot.name,
            if robot.planar { "x,y" } else { "x,y,z" },
            v.len()
        )));
    }
    Ok([v[0], v[1], v.get(2).copied().unwrap_or(0.0)])
}

/// 2 or 3 wrench components named in `text` (`fx,fy,mz`), in the robot's task order; by
/// default its force components (fx, fy for a planar arm; fx, fy, fz for a spatial one).
pub fn polytope_components(
    flag: &str,
    robot: &Robot,
    text: Option<&str>,
) -> Result<Vec<crate::model::Component>> {
    use crate::model::Component;
    let task = robot.task_space.components();
    let names = || {
        task.iter()
            .map(|c| c.wrench_name())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let chosen: Vec<Component> = match text {
        None => {
            let forces: Vec<Component> = task.iter().copied().filter(|c| c.is_linear()).collect();
            if forces.len() < 2 {
                return Err(Error::input(format!(
                    "{flag}: {} has fewer than 2 force components ({}); name 2 or 3 of them",
                    robot.name,
                    names()
                )));
            }
            forces.into_iter().take(3).collect()
        }
        Some(text) => {
            let mut out = Vec::new();
            for name in text.split(',').map(str::trim) {
                let c = Component::from_wrench_name(name)
                    .filter(|c| task.contains(c))
                    .ok_or_else(|| {
                        Error::input(format!(
                            "{flag}: '{name}' is not a wrench component of {} (its task space: {})",
                            robot.name,
                            names()
                        ))
                    })?;
                if out.contains(&c) {
                    return Err(Error::input(format!("{flag}: '{name}' is named twice")));
                }
                out.push(c);
            }
            out.sort_by_key(|c| c.row());
            out
        }
    };
    if !(2..=3).contains(&chosen.len()) {
        return Err(Error::input(format!(
            "{flag}: a polytope takes 2 or 3 components, {} were named",
            chosen.len()
        )));
    }
    Ok(chosen)
}

/// A payload's centre of mass `x,y,z` off the tool point (tool axes, m; `x,y` for a planar arm,
/// as `--at` takes) from `flag`; only
/// with a payload, where it means something.
pub fn payload_com(flag: &str, robot: &Robot, text: Option<&str>, payload: f64) -> Result<[f64; 3]> {
    let Some(text) = text else { return Ok([0.0; 3]) };
    if payload == 0.0 {
        return Err(Error::input(format!(
            "{flag}: a centre of mass without a payload moves nothing; give --payload KG too"
        )));
    }
    let v = numbers(flag, text)?;
    match v[..] {
        [x, y, z] => Ok([x, y, z]),
        [x, y] if robot.planar => Ok([x, y, 0.0]),
        _ => Err(Error::input(format!(
            "{flag}: {} takes {} in m (tool axes), {} numbers given",
            robot.name,
            if robot.planar { "x,y (or x,y,z)" } else { "x,y,z" },
            v.len()
        ))),
    }
}

/// A wrench from `fx=..,mz=..` pairs given with `flag`, in the robot's task-space order;
/// unnamed components are 0.
pub fn wrench(flag: &str, robot: &Robot, text: Option<&str>) -> Result<Vec<f64>> {
    match text {
        Some(text) => {
            let pairs = named_with(flag, text, |name, value| wrench_value(flag, name, value))?;
            wrench_from_pairs(flag, robot, &pairs)
        }
        None => Ok(vec![0.0; robot.task_space.len()]),
    }
}

/// A wrench from `(name, value)` pairs, checked like [`wrench`].
pub fn wrench_from_pairs(flag: &str, robot: &Robot, pairs: &[(String, f64)]) -> Result<Vec<f64>> {
    let mut f = vec![0.0; robot.task_space.len()];
    for (name, value) in pairs.iter().map(|(n, v)| (n.to_ascii_lowercase(), *v)) {
        let comp = crate::model::Component::from_wrench_name(&name);
        match comp.and_then(|c| robot.task_space.index_of(c)) {
            Some(i) => f[i] = value,
            None => {
                let why = if comp.is_some() {
                    format!("is not in the task space {} of {}", robot.task_space, robot.name)
                } else {
                    "is not a wrench component".to_string()
                };
                return Err(Error::input(format!(
                    "{flag}: '{name}' {why}; valid components: {}",
                    robot.task_space.wrench_names()
                )));
            }
        }
    }
    Ok(f)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forces_and_moments_may_carry_their_units() {
        let robot = crate::load::builtin::load("puma560").unwrap();
        let f = wrench(
            "--force",
            &robot,
            Some("fz=-10N,fx=-0.01kN,mx=2Nm,my=2N.m,mz=0.5"),
        )
        .unwrap();
        assert_eq!(f, vec![-10.0, 0.0, -10.0, 2.0, 2.0, 0.5]);
        let f = wrench("--force", &robot, Some("fy=1.5n,mz=-0.002KN.M")).unwrap();
        assert_eq!(f, vec![0.0, 1.5, 0.0, 0.0, 0.0, -2.0]);
        let e = wrench("--force", &robot, Some("fz=2Nm")).unwrap_err().to_string();
        assert!(e.contains("'fz' '2Nm' has the wrong unit: fz is a force"), "{e}");
        let e = wrench("--force", &robot, Some("mx=2N")).unwrap_err().to_string();
        assert!(e.contains("mx is a moment"), "{e}");
        let e = wrench("--force", &robot, Some("fz=10lbf"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("is not a number"), "{e}");
    }

    #[test]
    fn numbers_accept_negatives_and_spaces() {
        assert_eq!(numbers("--q", "-10, 20,30.5").unwrap(), vec![-10.0, 20.0, 30.5]);
    }

    #[test]
    fn numbers_refuse_garbage() {
        let e = |t: &str| numbers("--q", t).unwrap_err().to_string();
        assert_eq!(e("1,x,3"), "--q: value 2 'x' is not a number");
        assert_eq!(e("1,,3"), "--q: value 2 is empty");
        assert_eq!(e("1,inf"), "--q: value 2 'inf' is not a finite number");
        assert_eq!(e("NaN"), "--q: value 1 'NaN' is not a finite number");
        assert_eq!(e(""), "--q: no values given");
    }

    #[test]
    fn named_values() {
        assert_eq!(
            named("--force", "fy=-10, MZ=2").unwrap(),
            vec![("fy".into(), -10.0), ("mz".into(), 2.0)]
        );
        assert!(named("--force", "fy").is_err());
        assert!(named("--force", "fy=1,fy=2")
            .unwrap_err()
            .to_string()
            .contains("twice"));
        assert!(named("--force", "fy=abc")
            .unwrap_err()
            .to_string()
            .contains("'fy' 'abc' is not a number"));
    }

    #[test]
    fn wrench_components_must_be_in_the_task_space() {
        let robot = crate::load::builtin::load("planar-3r").unwrap();
        assert_eq!(
            wrench("--force", &robot, Some("fy=-10")).unwrap(),
            vec![0.0, -10.0, 0.0]
        );
        let e = wrench("--force", &robot, Some("fz=1")).unwrap_err().to_string();
        assert!(
            e.contains("'fz' is not in the task space [x, y, rz]") && e.ends_with("fx, fy, mz"),
            "{e}"
        );
        let e = wrench("--force", &robot, Some("torque=1"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("not a wrench component"), "{e}");
    }
}

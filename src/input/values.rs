//! Parsers for command-line values (`--q`, `--tau`, `--force`) and their checks against a
//! robot, producing internal units. No maths here.

use crate::model::Robot;
use crate::query::AngleUnit;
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
        let value = number(flag, &format!("'{name}'"), value)?;
        if out.iter().any(|(n, _)| *n == name) {
            return Err(Error::input(format!("{flag}: '{name}' is given twice")));
        }
        out.push((name, value));
    }
    Ok(out)
}

/// Checks that `values` has one entry per joint of `robot`; `what` names the quantity.
pub fn per_joint(flag: &str, robot: &Robot, values: &[f64], what: &str) -> Result<()> {
    if values.len() != robot.dof() {
        return Err(Error::input(format!(
            "{flag}: {} has {} joints, so it needs {} {what}, but {} {} given",
            robot.name,
            robot.dof(),
            robot.dof(),
            values.len(),
            if values.len() == 1 { "was" } else { "were" }
        )));
    }
    Ok(())
}

/// Joint values given with `flag`, checked against `robot`: as written and in internal units.
pub fn joint_values(flag: &str, robot: &Robot, text: &str, unit: AngleUnit) -> Result<(Vec<f64>, Vec<f64>)> {
    let user = numbers(flag, text)?;
    per_joint(flag, robot, &user, "joint values")?;
    let internal = unit.to_internal(robot, &user);
    Ok((user, internal))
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

/// A wrench from `fx=..,mz=..` pairs given with `flag`, in the robot's task-space order;
/// unnamed components are 0.
pub fn wrench(flag: &str, robot: &Robot, text: Option<&str>) -> Result<Vec<f64>> {
    match text {
        Some(text) => wrench_from_pairs(flag, robot, &named(flag, text)?),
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

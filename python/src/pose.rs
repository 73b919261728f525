//! A pose as numbers, in the robot's pose components, solved as the command line solves it.

use statics::input::pose::{components, PoseTemplate};
use statics::query::{IkAnswer, PoseGoal};
use statics::{AngleUnit, Answer, Evaluator, IkOptions, Query};

/// Every solution of the pose `values` (the robot's pose components in order, radians),
/// the chosen one first.
pub fn solve_all(
    robot: &statics::Robot,
    values: &[f64],
    seed: Option<Vec<f64>>,
) -> statics::Result<IkAnswer> {
    let comps = components(robot)?;
    if values.len() != comps.len() {
        let names: Vec<&str> = comps.iter().map(|c| c.name()).collect();
        return Err(statics::Error::input(format!(
            "pose: {} takes {} numbers ({}), but {} were given",
            robot.name,
            comps.len(),
            names.join(", "),
            values.len()
        )));
    }
    if let Some(v) = values.iter().find(|v| !v.is_finite()) {
        return Err(statics::Error::input(format!("pose: {v} is not a finite number")));
    }
    let pairs: Vec<(String, f64)> = comps
        .iter()
        .map(|c| c.name().to_string())
        .zip(values.iter().copied())
        .collect();
    let target = PoseTemplate::from_pairs(robot, &pairs, None, AngleUnit::Radians)?.target(None);
    let ik = IkOptions {
        seed,
        ..IkOptions::default()
    };
    let goal = PoseGoal {
        target,
        ik,
        unit: AngleUnit::Radians,
    };
    match Evaluator::new(robot).answer(&Query::Ik { goal })? {
        Answer::Ik(answer) => Ok(answer),
        _ => Err(statics::Error::input("ik: the library answered another question")),
    }
}

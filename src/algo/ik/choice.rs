//! Which solution, when a pose has several: the one rule every command shares. The
//! reference is the seed, else the robot's home configuration (all zeros unless the
//! description gives `home`); among the solutions within the joint limits the nearest to it
//! wins, angles compared modulo a turn. A redundant arm's continuum of solutions is shown
//! as a few well-separated representatives.

use crate::model::transform::wrap_angle;
use crate::model::Robot;

/// The configuration solutions are compared with: the seed, else the robot's home.
pub(crate) fn reference<'a>(robot: &'a Robot, seed: Option<&'a [f64]>, zeros: &'a [f64]) -> &'a [f64] {
    seed.or(robot.home.as_deref()).unwrap_or(zeros)
}

/// The joint-space distance between two configurations, each revolute difference taken
/// modulo a turn (so that 350 deg and -10 deg are 20 deg apart, not 340).
pub fn distance(robot: &Robot, a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .enumerate()
        .map(|(i, (x, y))| {
            if robot.periodic(i) {
                wrap_angle(x - y)
            } else {
                x - y
            }
        })
        .map(|d| d * d)
        .sum::<f64>()
        .sqrt()
}

/// True when two configurations are one solution (equal modulo a turn per revolute joint).
pub(crate) fn same(robot: &Robot, a: &[f64], b: &[f64]) -> bool {
    distance(robot, a, b) < 1e-6
}

/// True when the arm has more joints than task components: its solutions form a continuum.
pub fn redundant(robot: &Robot) -> bool {
    robot.dof() > robot.task_space.len()
}

/// Orders `found` by distance to `reference`, nearest first; for a redundant arm keeps at
/// most `max` of them, chosen farthest-first from the nearest (each the solution farthest
/// from those kept), so that the list spans the self-motion instead of crowding one spot.
pub(crate) fn representatives(
    robot: &Robot,
    mut found: Vec<Vec<f64>>,
    reference: &[f64],
    max: usize,
) -> Vec<Vec<f64>> {
    found.sort_by(|a, b| distance(robot, a, reference).total_cmp(&distance(robot, b, reference)));
    if !redundant(robot) || found.len() <= max.max(1) {
        return found;
    }
    let mut kept = vec![found.remove(0)];
    while kept.len() < max.max(1) && !found.is_empty() {
        let (i, _) = found
            .iter()
            .enumerate()
            .map(|(i, f)| {
                (
                    i,
                    kept.iter()
                        .map(|k| distance(robot, f, k))
                        .fold(f64::INFINITY, f64::min),
                )
            })
            .fold(
                (0, f64::NEG_INFINITY),
                |best, c| if c.1 > best.1 { c } else { best },
            );
        kept.push(found.remove(i));
    }
    kept.sort_by(|a, b| distance(robot, a, reference).total_cmp(&distance(robot, b, reference)));
    kept
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_a_turn_apart_are_the_same_solution() {
        let robot = crate::load::builtin::load("planar-3r").unwrap();
        let a = [0.1, 350f64.to_radians(), 0.0];
        let b = [0.1, (-10f64).to_radians(), 0.0];
        assert!(same(&robot, &a, &b));
        assert!(
            (distance(&robot, &[0.0, 0.0, 0.0], &a) - (0.01f64 + (10f64.to_radians()).powi(2)).sqrt()).abs()
                < 1e-12
        );
    }
}

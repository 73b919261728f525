//! What an answer warns about, as sentences for people: joint values outside their limits,
//! a wrench solved where the Jacobian is ill-conditioned, an implausible weighing. Reports
//! attach them; a caller of the library can ask for them on its own answers.

use super::{AngleUnit, Answer};
use crate::model::Robot;

/// Forces pointing further than this from straight up suggest contact or a model error.
const SUSPICIOUS_ANGLE_DEG: f64 = 10.0;

/// A measurement whose efforts the fitted object leaves more than this fraction of
/// unexplained is suspect (about the share a 10 degree lean of the force leaves).
const SUSPICIOUS_MISFIT: f64 = 0.15;

/// The default `max_cond`: the built-in arms' ordinary poses are far below it.
pub const MAX_COND: f64 = 1000.0;

/// The warning for a wrench solved where J is ill-conditioned, if `cond` is above `max`.
pub fn conditioning_warning(cond: f64, max: f64, what: &str) -> Option<String> {
    (cond > max).then(|| {
        let shown = if cond.is_finite() { format!("{cond:.3e}") } else { "infinite".into() };
        let bound = if cond.is_finite() {
            let pct = if cond >= 1e4 { format!("{cond:.3e}") } else { format!("{cond:.0}") };
            format!("a 1 % error in the torques can change F by up to {pct} %")
        } else {
            "the torques do not determine F here".into()
        };
        format!(
            "the Jacobian is near-singular {what} (condition number {shown}, above {}): small torque errors give \
             large wrench errors; {bound}",
            crate::output::tidy(max)
        )
    })
}

/// One sentence per joint outside its limits in the configurations `answer` was computed
/// at (none for IK, whose solutions are chosen inside them).
pub fn outside_limits(robot: &Robot, answer: &Answer, unit: AngleUnit) -> Vec<String> {
    match answer {
        Answer::Mass(m) => {
            m.at.iter()
                .flat_map(|c| limit_warnings(robot, &c.q, unit))
                .collect()
        }
        Answer::Ik(_) => Vec::new(),
        other => limit_warnings(robot, other.q(), unit),
    }
}

/// One sentence per joint outside its limits, in the caller's unit.
pub fn limit_warnings(robot: &Robot, q: &[f64], unit: AngleUnit) -> Vec<String> {
    robot
        .outside_limits(q)
        .into_iter()
        .map(|(i, v, (lo, hi))| {
            let j = &robot.joints[i];
            let shown = |x: f64| crate::output::tidy(unit.joint_to_user(j.kind, x));
            let sym = unit.joint_symbol(j.kind);
            format!(
                "joint {} ({}) is at {} {sym}, outside its limits [{}, {}] {sym}",
                i + 1,
                j.name,
                shown(v),
                shown(lo),
                shown(hi)
            )
        })
        .collect()
}

/// Warnings about a weighing's plausibility: a negative mass, forces far from vertical.
pub fn weighing_warnings(w: &crate::algo::weighing::Weighing) -> Vec<String> {
    let mut out = Vec::new();
    if w.mass < 0.0 {
        out.push(format!(
            "the estimated mass is negative ({:.4} kg): the tool is pushed up by something other \
             than a held object, or the robot model does not match the arm",
            w.mass
        ));
    }
    if let Some(e) = &w.offset {
        out.push(format!(
            "the object's centre of mass seems to be off the tool point: the point-mass fit leaves \
             moments that a centre of mass explains (F-test, p = {:.1e}); fitted with one (--com), \
             the mass is {:.4} kg",
            e.p_value, e.mass_with_com
        ));
    }
    for (k, m) in w.measurements.iter().enumerate() {
        // A fit in joint efforts is judged on how well the fitted object explains each
        // measurement's efforts: a wrench seen through the task space alone may lean off
        // vertical only because the task space leaves out the moments the joints feel.
        if let Some(miss) = m.effort_misfit {
            if miss > SUSPICIOUS_MISFIT {
                out.push(format!(
                    "measurement {}: the fitted object leaves {:.1} % of its joint efforts unexplained: contact \
                     with something, or a robot model that does not match the arm",
                    k + 1,
                    100.0 * miss
                ));
            }
            continue;
        }
        if let Some(a) = m
            .angle_off_gravity
            .map(f64::to_degrees)
            .filter(|a| *a > SUSPICIOUS_ANGLE_DEG)
        {
            out.push(format!(
                "measurement {}: the force points {a:.1} deg off the upward direction: contact with \
                 something, or a robot model that does not match the arm",
                k + 1
            ));
        }
    }
    out
}

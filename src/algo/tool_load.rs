//! What a tool load asks of the joints: the combined mass of several bodies, each joint's
//! worst utilisation over a set of poses (a load check), and the largest payload against the
//! offset of its centre of gravity (a load diagram, as robot makers chart it).
//!
//! A payload of mass m with its centre of gravity at c (tool axes) adds m a(q, c) to the
//! joint torques, and a is affine in c: a = a0 + ax cx + ay cy + az cz. A load diagram's
//! cell (r radial in the tool's x-y plane at any angle psi, z along tool z) therefore has,
//! per pose and joint, torques per kg between a0 + z az - r sqrt(ax^2 + ay^2) and
//! a0 + z az + r sqrt(ax^2 + ay^2): the worst direction in closed form.

use super::gravity::gravity_torques_of;
use crate::error::{Error, Result};
pub use crate::model::body::{combined, Body};
use crate::model::{Robot, Workspace};

/// One pose's joint torques from the arm and the fixed bodies, and the torques per kg of a
/// payload: `a0` at the tool point, `ax`, `ay`, `az` per metre of offset along each tool axis.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseLoads {
    /// The arm's own gravity torques plus the fixed bodies', N m or N.
    pub base: Vec<f64>,
    /// Per kg at the tool point.
    pub a0: Vec<f64>,
    /// Per kg and metre of offset along tool x, y, z.
    pub axes: [Vec<f64>; 3],
}

/// The loads at `q`, with `fixed` bodies (mass, com) carried (their mass scaled by `margin`).
pub fn pose_loads(robot: &Robot, ws: &mut Workspace, q: &[f64], fixed: (f64, [f64; 3])) -> Result<PoseLoads> {
    crate::algo::fk::forward_kinematics(robot, ws, q)?;
    let arm = |ws: &mut Workspace, m: f64, c: [f64; 3]| -> Vec<f64> {
        gravity_torques_of(robot, ws, m, &c);
        ws.gravity.as_slice().to_vec()
    };
    let g = arm(ws, 0.0, [0.0; 3]);
    let with_fixed = if fixed.0 > 0.0 {
        arm(ws, fixed.0, fixed.1)
    } else {
        g.clone()
    };
    // The payload's torques are linear in m, so one kilogram's differ from the arm alone by
    // a(q, c): at the tool point, and one metre along each axis.
    let per_kg = |ws: &mut Workspace, c: [f64; 3]| -> Vec<f64> {
        arm(ws, 1.0, c).iter().zip(&g).map(|(a, b)| a - b).collect()
    };
    let a0 = per_kg(ws, [0.0; 3]);
    let axis = |ws: &mut Workspace, k: usize| -> Vec<f64> {
        let mut c = [0.0; 3];
        c[k] = 1.0;
        per_kg(ws, c).iter().zip(&a0).map(|(a, b)| a - b).collect()
    };
    let axes = [axis(ws, 0), axis(ws, 1), axis(ws, 2)];
    Ok(PoseLoads {
        base: with_fixed,
        a0,
        axes,
    })
}

/// A cell's answer: the largest payload and what limits it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    /// kg; 0 where the arm and its fixed bodies alone leave no margin.
    pub max_payload: f64,
    /// The joint that limits it, 0-based.
    pub joint: usize,
    /// The pose (index into the pose set) where it does.
    pub pose: usize,
    /// True when the arm and its fixed bodies alone exceed that joint's range there.
    pub overloaded: bool,
}

/// The largest payload, over every pose of `loads` and every joint with an effort range,
/// for the worst direction of a radial offset `r` and an axial offset `z`, scaled by
/// `margin` (the payload counts `margin` times).
pub fn cell(robot: &Robot, loads: &[PoseLoads], r: f64, z: f64, margin: f64) -> Cell {
    let mut best = Cell {
        max_payload: f64::INFINITY,
        joint: 0,
        pose: 0,
        overloaded: false,
    };
    for (k, p) in loads.iter().enumerate() {
        for (j, joint) in robot.chain().iter().enumerate() {
            let Some((lo, hi)) = joint.effort_range() else {
                continue;
            };
            let t0 = p.base[j];
            if t0 > hi || t0 < lo {
                return Cell {
                    max_payload: 0.0,
                    joint: j,
                    pose: k,
                    overloaded: true,
                };
            }
            let centre = p.a0[j] + z * p.axes[2][j];
            let spread = r.abs() * p.axes[0][j].hypot(p.axes[1][j]);
            for e in [centre - spread, centre + spread] {
                let e = e * margin;
                let m = if e > 0.0 {
                    (hi - t0) / e
                } else if e < 0.0 {
                    (lo - t0) / e
                } else {
                    f64::INFINITY
                };
                if m < best.max_payload {
                    best = Cell {
                        max_payload: m,
                        joint: j,
                        pose: k,
                        overloaded: false,
                    };
                }
            }
        }
    }
    best
}

/// A joint's worst utilisation of its effort range over a pose set, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct Worst {
    /// 0-based.
    pub joint: usize,
    /// |tau| over the limit on its side; above 1 past it.
    pub utilisation: f64,
    /// The configuration (internal units).
    pub q: Vec<f64>,
    /// The torque there.
    pub tau: f64,
}

/// Each limited joint's utilisation at `q` with the load (mass scaled by `margin`).
pub fn utilisations(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    load: (f64, [f64; 3]),
    margin: f64,
) -> Result<Vec<Option<(f64, f64)>>> {
    crate::algo::fk::forward_kinematics(robot, ws, q)?;
    gravity_torques_of(robot, ws, load.0 * margin, &load.1);
    Ok(robot
        .chain()
        .iter()
        .zip(ws.gravity.iter())
        .map(|(j, &t)| j.utilisation(t).map(|u| (u, t)))
        .collect())
}

/// The worst utilisation of each limited joint over `poses`.
pub fn check(
    robot: &Robot,
    poses: &[Vec<f64>],
    load: (f64, [f64; 3]),
    margin: f64,
) -> Result<Vec<Option<Worst>>> {
    let mut ws = Workspace::new(robot);
    let mut worst: Vec<Option<Worst>> = vec![None; robot.dof()];
    for q in poses {
        for (j, u) in utilisations(robot, &mut ws, q, load, margin)?
            .into_iter()
            .enumerate()
        {
            let Some((u, tau)) = u else { continue };
            if worst[j].as_ref().is_none_or(|w| u > w.utilisation) {
                worst[j] = Some(Worst {
                    joint: j,
                    utilisation: u,
                    q: q.clone(),
                    tau,
                });
            }
        }
    }
    Ok(worst)
}

/// Refines a joint's worst configuration by a local search within the joint limits
/// (coordinate steps that shrink), so that sampled worst cases reach the nearby maximum.
pub fn refine(robot: &Robot, start: &Worst, load: (f64, [f64; 3]), margin: f64) -> Result<Worst> {
    let mut ws = Workspace::new(robot);
    let j = start.joint;
    let mut best = start.clone();
    let mut step = 0.1;
    let mut trial = best.q.clone();
    while step > 1e-9 {
        let mut improved = false;
        for i in 0..robot.dof() {
            for sign in [1.0, -1.0] {
                trial.copy_from_slice(&best.q);
                trial[i] += sign * step;
                if let Some((lo, hi)) = robot.joints[i].limits {
                    trial[i] = trial[i].clamp(lo, hi);
                }
                if let Some((u, tau)) = utilisations(robot, &mut ws, &trial, load, margin)?[j] {
                    if u > best.utilisation {
                        best = Worst {
                            joint: j,
                            utilisation: u,
                            q: trial.clone(),
                            tau,
                        };
                        improved = true;
                    }
                }
            }
        }
        if !improved {
            step /= 2.0;
        }
    }
    Ok(best)
}

/// `count` configurations over the joints' limits: every corner of the box first (up to
/// 4096 of them), then points of a seeded low-discrepancy sequence. Revolute joints without
/// limits take a whole turn; a prismatic joint without limits is an error.
pub fn over_range(robot: &Robot, count: usize) -> Result<Vec<Vec<f64>>> {
    let ranges: Vec<(f64, f64)> = robot
        .joints
        .iter()
        .map(|j| match (j.limits, j.kind) {
            (Some(r), _) => Ok(r),
            (None, crate::model::JointKind::Revolute) => Ok((-std::f64::consts::PI, std::f64::consts::PI)),
            (None, crate::model::JointKind::Prismatic) => Err(Error::input(format!(
                "--over-range: prismatic joint {} has no limits to sample between; give it limits or use --poses",
                j.name
            ))),
        })
        .collect::<Result<_>>()?;
    let n = ranges.len();
    let mut out = Vec::with_capacity(count);
    if n <= 12 {
        for bits in 0..(1usize << n) {
            if out.len() >= count {
                break;
            }
            out.push(
                ranges
                    .iter()
                    .enumerate()
                    .map(|(i, (lo, hi))| if bits >> i & 1 == 1 { *hi } else { *lo })
                    .collect(),
            );
        }
    }
    // The additive recurrence of the plastic-number generalisation (Roberts' R_d sequence):
    // evenly spread in any dimension, the same points on every run.
    let phi = {
        let mut x = 2.0_f64;
        for _ in 0..30 {
            x = (1.0 + x).powf(1.0 / (n as f64 + 1.0));
        }
        x
    };
    let alpha: Vec<f64> = (1..=n).map(|i| (1.0 / phi.powi(i as i32)).fract()).collect();
    let mut k = 0usize;
    while out.len() < count {
        k += 1;
        out.push(
            ranges
                .iter()
                .zip(&alpha)
                .map(|((lo, hi), a)| lo + (hi - lo) * (0.5 + a * k as f64).fract())
                .collect(),
        );
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sequence_fills_the_box_and_starts_at_the_corners() {
        let robot = crate::builtin::load("puma560").unwrap();
        let q = over_range(&robot, 200).unwrap();
        assert_eq!(q.len(), 200);
        assert!(q.iter().all(|q| robot.within_limits(q)));
        assert_eq!(
            q[0],
            robot
                .joints
                .iter()
                .map(|j| j.limits.unwrap().0)
                .collect::<Vec<_>>()
        );
        let distinct: std::collections::BTreeSet<String> = q.iter().map(|v| format!("{v:?}")).collect();
        assert_eq!(distinct.len(), 200);
    }
}

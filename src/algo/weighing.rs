//! Weighing a held object from one or several measurements (q, tau): least squares on the
//! wrenches the tool exerts, optionally with the object's centre of mass.

use super::linalg::{Inversion, Solution};
use super::torques::{check_q, check_tau, wrench_from_torques, Load};
use crate::error::{Error, Result};
use crate::model::{Frame, Robot, Workspace};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

/// Whether a weighing also fits the object's centre of mass.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ComFit {
    /// The object is a point mass at the tool point.
    #[default]
    AtTool,
    /// Fit its centre of mass offset from the tool point too (needs moments in the task
    /// space and several tool orientations).
    Estimate,
}

/// One measurement: joint values (internal units) and measured efforts.
#[derive(Debug, Clone)]
pub struct Measurement {
    /// Joint values, internal units.
    pub q: Vec<f64>,
    /// Measured joint efforts, N m or N.
    pub tau: Vec<f64>,
}

/// What one measurement says on its own.
#[derive(Debug, Clone)]
pub struct PerMeasurement {
    /// The wrench the tool exerted (task components, world axes).
    pub wrench: Solution,
    /// Angle between its force and the upward direction -g (rad); `None` for a zero force.
    pub angle_off_gravity: Option<f64>,
}

/// The estimated mass, its uncertainty, and each measurement's wrench.
#[derive(Debug, Clone)]
pub struct Weighing {
    /// The object's mass, kg.
    pub mass: f64,
    /// Standard error of `mass`, from the residuals; `None` without redundancy.
    pub mass_std_error: Option<f64>,
    /// Residual standard error of the fit: of the joint efforts (N m, N) for several
    /// measurements; of the wrench components (N, and N m with a centre of mass) for one.
    pub residual_std_error: Option<f64>,
    /// Centre of mass offset from the tool point in tool axes (m), when asked for; `None`
    /// for a component the measurements cannot see (a planar arm's z).
    pub com: Option<[Option<f64>; 3]>,
    /// Per measurement, in the order given.
    pub measurements: Vec<PerMeasurement>,
}

/// The mass of a held object. The object's wrench on the tool is `A_k x` with
/// `A_k = [-g_t, 0; 0, (g x R_k)_t]` and `x = [m; p]`: its weight at the tool point and,
/// with [`ComFit::Estimate`], the moment of that weight for an offset `r = p / m` fixed in
/// the tool frame (`R_k` the tool orientation of measurement k, `_t` the task components).
///
/// - One measurement: the textbook's estimate. `F = J^-T (tau - G)` (see
///   [`wrench_from_torques`]), then least squares of `F = A x` over its components; without
///   a centre of mass, `m = - F . g_t / |g_t|^2`.
/// - Several: least squares in joint space, where the noise is:
///   `tau_k - G_k = J_k^T A_k x` over every joint of every measurement. The standard errors
///   are that fit's ordinary least-squares ones, and no inverse of J^T is needed (each
///   measurement's wrench is still reported, by the pseudo-inverse where J^T has no
///   inverse).
///
/// Components of `p` that no measurement can see (all of `J^T A` zero, as for a planar
/// arm's z) are left out and reported as `None`.
pub fn weigh(
    robot: &Robot,
    ws: &mut Workspace,
    measurements: &[Measurement],
    fit: ComFit,
    inversion: Inversion,
) -> Result<Weighing> {
    let with_com = fit == ComFit::Estimate;
    check(robot, measurements)?;
    let g = robot.gravity;
    let comps = robot.task_space.components();
    let several = measurements.len() > 1;
    let gx = Matrix3::new(0.0, -g.z, g.y, g.z, 0.0, -g.x, -g.y, g.x, 0.0);
    let n = robot.dof();
    // Rows of the fit: the wrench components of one measurement (the textbook's estimate),
    // or the joint efforts of several, where the measurement noise is.
    let rows_per = if several {
        n
    } else if with_com {
        comps.len()
    } else {
        comps.iter().filter(|c| c.is_linear()).count()
    };
    let mut a = DMatrix::zeros(rows_per * measurements.len(), 4);
    let mut b = DVector::zeros(rows_per * measurements.len());
    let mut per = Vec::with_capacity(measurements.len());
    for (k, m) in measurements.iter().enumerate() {
        let wrench =
            match wrench_from_torques(robot, ws, &m.q, &m.tau, Frame::World, Load::default(), inversion) {
                // The torque-space fit needs no inverse; the per-measurement wrench is shown
                // by the pseudo-inverse where J^T has none.
                Err(Error::NotInvertible { .. }) if several => wrench_from_torques(
                    robot,
                    ws,
                    &m.q,
                    &m.tau,
                    Frame::World,
                    Load::default(),
                    Inversion::PseudoInverse,
                )?,
                other => other?,
            };
        // ws holds this measurement's tool pose, task Jacobian and G(q) after the call.
        let per_unit = per_unit_wrench(robot, &gx, ws);
        let row0 = k * rows_per;
        if several {
            let jt_a = ws.task_jacobian.transpose() * &per_unit;
            a.rows_mut(row0, n).copy_from(&jt_a);
            for i in 0..n {
                b[row0 + i] = m.tau[i] - ws.gravity[i];
            }
        } else {
            let mut row = row0;
            for (r, c) in comps.iter().enumerate() {
                if c.is_linear() || with_com {
                    a.row_mut(row).copy_from(&per_unit.row(r));
                    b[row] = wrench.x[r];
                    row += 1;
                }
            }
        }
        per.push(PerMeasurement {
            angle_off_gravity: angle_off_gravity(&g, comps, wrench.x.as_slice()),
            wrench,
        });
    }
    // Columns the measurements cannot see (a planar arm's com_z) are left out of the fit.
    let scale = (0..4).map(|c| a.column(c).norm()).fold(0.0, f64::max);
    let columns: Vec<usize> = std::iter::once(0)
        .chain((1..4).filter(|c| with_com && a.column(*c).norm() > 1e-9 * scale))
        .collect();
    let a = a.select_columns(&columns);
    if with_com && columns.len() == 1 {
        return Err(Error::NoSolution(format!(
            "the object's centre of mass is not observable by {}: its task space {} feels no moment of the weight",
            robot.name, robot.task_space
        )));
    }
    let (x, cov_scale) = least_squares(robot, &a, &b, measurements.len())?;
    Ok(fitted(&a, &b, &x, cov_scale, with_com.then_some(&columns), per))
}

/// The weighing from the fit `a x = b`: the residual standard error, the mass's standard
/// error, and the centre of mass from the fitted columns (`columns`: which of m, p_x, p_y,
/// p_z were fitted, when a centre of mass was asked for).
fn fitted(
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    x: &DVector<f64>,
    cov_scale: f64,
    columns: Option<&Vec<usize>>,
    per: Vec<PerMeasurement>,
) -> Weighing {
    let residual = a * x - b;
    let dof = a.nrows().saturating_sub(a.ncols());
    let residual_std_error = (dof > 0).then(|| (residual.norm_squared() / dof as f64).sqrt());
    // cov(x) = s^2 (A^T A)^-1.
    let mass_std_error = residual_std_error
        .map(|s| s * cov_scale)
        .filter(|v| v.is_finite());
    let mass = x[0];
    let com = columns.map(|columns| {
        let mut c = [None; 3];
        for (k, col) in columns.iter().enumerate().skip(1) {
            c[col - 1] = Some(x[k] / mass);
        }
        c
    });
    Weighing {
        mass,
        mass_std_error,
        residual_std_error,
        com,
        measurements: per,
    }
}

/// The wrench of the object per unit mass (column 0) and per unit of mass times offset
/// (columns 1-3, tool axes) at the tool pose in `ws`: `A = [-g_t, 0; 0, (g x R)_t]`.
fn per_unit_wrench(robot: &Robot, gx: &Matrix3<f64>, ws: &Workspace) -> DMatrix<f64> {
    let g = robot.gravity;
    let comps = robot.task_space.components();
    let moment_map = gx * ws.tool.rotation.to_rotation_matrix().matrix();
    let mut per_unit = DMatrix::<f64>::zeros(comps.len(), 4);
    for (r, c) in comps.iter().enumerate() {
        if c.is_linear() {
            per_unit[(r, 0)] = -g[c.row()];
        } else {
            for col in 0..3 {
                per_unit[(r, 1 + col)] = moment_map[(c.row() - 3, col)];
            }
        }
    }
    per_unit
}

/// Refuses measurements of the wrong length, none at all, and a gravity the task space
/// cannot feel.
fn check(robot: &Robot, measurements: &[Measurement]) -> Result<()> {
    for m in measurements {
        check_q(robot, &m.q)?;
        check_tau(robot, &m.tau)?;
    }
    let g = robot.gravity;
    let comps = robot.task_space.components();
    let g_task_norm = comps
        .iter()
        .filter(|c| c.is_linear())
        .map(|c| g[c.row()].powi(2))
        .sum::<f64>()
        .sqrt();
    if g.norm() == 0.0 || g_task_norm < 1e-9 * g.norm() {
        return Err(Error::input(format!(
            "the mass is not observable: gravity {:?} m/s^2 has no component in the task space {} of {} \
             (its joints do not feel the object's weight)",
            g.as_slice(),
            robot.task_space,
            robot.name
        )));
    }
    if measurements.is_empty() {
        return Err(Error::input("no measurements given"));
    }
    Ok(())
}

/// The angle between a measurement's force and the upward direction -g (rad); `None` for
/// a zero force.
fn angle_off_gravity(g: &Vector3<f64>, comps: &[crate::model::Component], f: &[f64]) -> Option<f64> {
    let (mut up_dot, mut f2, mut g2) = (0.0, 0.0, 0.0);
    for (c, v) in comps.iter().zip(f) {
        if c.is_linear() {
            up_dot -= v * g[c.row()];
            f2 += v * v;
            g2 += g[c.row()].powi(2);
        }
    }
    (f2 > 0.0).then(|| (up_dot / (f2.sqrt() * g2.sqrt())).clamp(-1.0, 1.0).acos())
}

/// The least-squares `x` of `A x = b` and the mass's standard-error factor
/// `sqrt(((A^T A)^-1)_00)`, refusing a rank-deficient fit (an unobservable centre of mass).
fn least_squares(
    robot: &Robot,
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    count: usize,
) -> Result<(DVector<f64>, f64)> {
    let unknowns = a.ncols();
    Ok(if unknowns == 1 {
        // One unknown: the least-squares mass in closed form, m = a.b / a.a.
        let aa = a.column(0).norm_squared();
        (DVector::from_element(1, a.column(0).dot(b) / aa), 1.0 / aa.sqrt())
    } else {
        let svd = a.clone().svd(true, true);
        let smax = svd.singular_values.max();
        let rank = svd.singular_values.iter().filter(|s| **s > smax * 1e-9).count();
        if rank < unknowns {
            return Err(Error::NoSolution(format!(
                "the object's centre of mass is not observable from these {} measurement{} of {} (rank {rank} of {unknowns}): \
                 measure with the tool turned to different orientations, with moments in the task space",
                count,
                if count == 1 { "" } else { "s" },
                robot.name
            )));
        }
        let x = svd
            .solve(b, smax * 1e-12)
            .map_err(|e| Error::NoSolution(e.to_string()))?;
        // (A^T A)^-1 = V S^-2 V^T: the mass's variance factor is sum_k (V_0k / s_k)^2.
        let var: f64 = match &svd.v_t {
            Some(v_t) => (0..unknowns)
                .map(|k| (v_t[(k, 0)] / svd.singular_values[k]).powi(2))
                .sum(),
            None => f64::NAN,
        };
        (x, var.sqrt())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::torques::joint_torques;
    use crate::load::builtin;

    fn deg(v: &[f64]) -> Vec<f64> {
        v.iter().map(|d| d.to_radians()).collect()
    }

    fn one(q: &[f64], tau: &[f64]) -> Vec<Measurement> {
        vec![Measurement {
            q: deg(q),
            tau: tau.to_vec(),
        }]
    }

    /// Example B: from the rounded torques the exact answer is 5.0101 kg, from the torques
    /// of exactly 5 kg it is 5 kg.
    #[test]
    fn example_b_weighs_the_object() {
        let robot = builtin::load("vertical-2r").unwrap();
        let mut ws = Workspace::new(&robot);
        let w = weigh(
            &robot,
            &mut ws,
            &one(&[60.0, -90.0], &[616.0, 204.0]),
            ComFit::AtTool,
            Inversion::Exact,
        )
        .unwrap();
        assert!((w.measurements[0].wrench.x[0] - 0.0860).abs() < 1e-4);
        assert!((w.measurements[0].wrench.x[1] - 49.1490).abs() < 1e-4);
        assert!((w.mass - 5.0101).abs() < 1e-4);
        let w = weigh(
            &robot,
            &mut ws,
            &one(&[60.0, -90.0], &[615.9170, 203.8970]),
            ComFit::AtTool,
            Inversion::Exact,
        )
        .unwrap();
        assert!((w.mass - 5.0).abs() < 1e-4);
    }

    /// A payload of m kg must read back as m kg: `--payload` and the weighing agree.
    #[test]
    fn payload_round_trips() {
        let robot = builtin::load("vertical-2r").unwrap();
        let mut ws = Workspace::new(&robot);
        let q = deg(&[25.0, 70.0]);
        let load = Load {
            gravity: crate::algo::torques::Gravity::On,
            payload: 3.25,
        };
        let tau = joint_torques(&robot, &mut ws, &q, &[0.0, 0.0], Frame::World, load)
            .unwrap()
            .clone();
        let m = vec![Measurement {
            q,
            tau: tau.as_slice().to_vec(),
        }];
        let w = weigh(&robot, &mut ws, &m, ComFit::AtTool, Inversion::Exact).unwrap();
        assert!((w.mass - 3.25).abs() < 1e-9);
        assert!(w.measurements[0].angle_off_gravity.unwrap() < 1e-9);
    }

    #[test]
    fn horizontal_arm_cannot_weigh() {
        let robot = builtin::load("planar-3r").unwrap();
        let mut ws = Workspace::new(&robot);
        let e = weigh(
            &robot,
            &mut ws,
            &one(&[10.0, 20.0, 30.0], &[1.0, 1.0, 1.0]),
            ComFit::AtTool,
            Inversion::Exact,
        );
        assert!(e.is_err_and(|e| e.to_string().contains("not observable")));
    }

    /// An object whose centre of mass sits off the tool point, held by a 6-joint arm in
    /// several orientations: mass and offset come back.
    #[test]
    fn centre_of_mass_offset_is_recovered() {
        let robot = builtin::load("puma560").unwrap();
        let mut ws = Workspace::new(&robot);
        let (mass, r_tool) = (2.0, Vector3::new(0.03, -0.02, 0.08));
        let poses = [
            [0.0, 40.0, -80.0, 10.0, 30.0, 0.0],
            [20.0, 30.0, -60.0, -40.0, 60.0, 30.0],
            [-30.0, 50.0, -100.0, 70.0, -40.0, 80.0],
        ];
        let mut ms = Vec::new();
        for p in poses {
            let q = deg(&p);
            crate::algo::fk::forward_kinematics(&robot, &mut ws, &q).unwrap();
            // Weight -m g at the offset point: a force, and its moment about the tool point.
            let r_world = ws.tool.rotation * r_tool;
            let force = -robot.gravity * mass;
            let moment = r_world.cross(&force);
            let f = [force.x, force.y, force.z, moment.x, moment.y, moment.z];
            let tau = joint_torques(&robot, &mut ws, &q, &f, Frame::World, Load::default())
                .unwrap()
                .clone();
            ms.push(Measurement {
                q,
                tau: tau.as_slice().to_vec(),
            });
        }
        let w = weigh(&robot, &mut ws, &ms, ComFit::Estimate, Inversion::Exact).unwrap();
        assert!((w.mass - mass).abs() < 1e-9, "{}", w.mass);
        let c = w.com.unwrap().map(Option::unwrap);
        assert!((nalgebra::Vector3::from(c) - r_tool).norm() < 1e-9, "{:?}", w.com);
        // Position-only task space: the offset cannot be seen.
        let planar = builtin::load("vertical-2r").unwrap();
        let mut pws = Workspace::new(&planar);
        let e = weigh(
            &planar,
            &mut pws,
            &one(&[60.0, -90.0], &[616.0, 204.0]),
            ComFit::Estimate,
            Inversion::Exact,
        );
        assert!(e.is_err_and(|e| e.to_string().contains("not observable")));
    }
}

//! Weighing a held object from one or several measurements (q, tau): least squares on the
//! wrenches the tool exerts, optionally with the object's centre of mass.

use super::linalg::{Inversion, Solution, SolveKind, SINGULAR_CONDITION};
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
    /// True where `wrench` is the fitted object's (a torque-space fit of a measurement whose
    /// J^T has no inverse), false where it is what the efforts say.
    pub fitted: bool,
    /// How far the fitted object's efforts miss this measurement's, as a fraction of its
    /// efforts (|J^T A x - (tau - G)| / |tau - G|), where that, not the force's angle, judges
    /// the measurement: a torque-space fit whose wrench is the fitted one, or one with a
    /// centre of mass (whose moments a task space without them shows as a leaning force).
    /// `None` where the angle judges.
    pub effort_misfit: Option<f64>,
}

/// Where the fit was made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitSpace {
    /// One measurement, `F = J^-T (tau - G)` first (the textbook's estimate).
    Wrench,
    /// In joint-effort space, `tau - G = J^T A x`: several measurements, or one where J^T
    /// has no inverse (singular or not square) and no pseudo-inverse was asked for.
    Torque,
}

/// Evidence that the object's centre of mass is off the tool point: the point-mass fit
/// leaves moments that a fit with a centre of mass explains (an F-test).
#[derive(Debug, Clone)]
pub struct OffsetEvidence {
    /// The F-test's p-value (the chance of so large an improvement from noise alone).
    pub p_value: f64,
    /// The mass that the fit with a centre of mass gives.
    pub mass_with_com: f64,
}

/// The F-test's level below which an off-tool centre of mass is reported.
pub const OFFSET_TEST_LEVEL: f64 = 1e-3;

/// The estimated mass, its uncertainty, and each measurement's wrench.
#[derive(Debug, Clone)]
pub struct Weighing {
    /// The object's mass, kg.
    pub mass: f64,
    /// Standard error of `mass`, from the residuals; `None` without redundancy.
    pub mass_std_error: Option<f64>,
    /// Residual standard error of the fit: of the joint efforts (N m, N) in torque space;
    /// of the wrench components (N, and N m with a centre of mass) in wrench space.
    pub residual_std_error: Option<f64>,
    /// Centre of mass offset from the tool point in tool axes (m), when asked for; `None`
    /// for a component the measurements cannot see (a planar arm's z).
    pub com: Option<[Option<f64>; 3]>,
    /// Where the fit was made.
    pub space: FitSpace,
    /// Set where a point-mass fit of several measurements leaves moments that a centre of
    /// mass off the tool point explains.
    pub offset: Option<OffsetEvidence>,
    /// Per measurement, in the order given. In torque space from one measurement, the
    /// wrench is the fitted one (the object's weight); otherwise what the efforts say.
    pub measurements: Vec<PerMeasurement>,
}

/// What the fit needs of one measurement: the object's wrench per unit of the unknowns,
/// the efforts it leaves to explain, and the wrench from the efforts.
struct Seen {
    per_unit: DMatrix<f64>,
    jt_a: DMatrix<f64>,
    effort: DVector<f64>,
    wrench: Solution,
    invertible: bool,
    /// Frobenius norm of the task Jacobian.
    jacobian_norm: f64,
}

impl Seen {
    /// The object's wrench for the fitted unknowns `x` (of `columns`), as a solution whose
    /// residual is that of the efforts.
    fn fitted(&self, columns: &[usize], x: &DVector<f64>) -> Solution {
        Solution {
            residual: (&self.jt_a.select_columns(columns) * x - &self.effort).norm(),
            x: self.per_unit.select_columns(columns) * x,
            condition: self.wrench.condition,
            kind: SolveKind::LeastSquares,
        }
    }
}

/// One measurement as the fit sees it. The torque-space fit needs no inverse of J^T: where
/// there is none, the wrench from the efforts is the pseudo-inverse's.
fn see(
    robot: &Robot,
    ws: &mut Workspace,
    gx: &Matrix3<f64>,
    m: &Measurement,
    inversion: Inversion,
) -> Result<Seen> {
    let from_efforts = |ws: &mut Workspace, inversion| {
        wrench_from_torques(robot, ws, &m.q, &m.tau, Frame::World, Load::default(), inversion)
    };
    let (wrench, invertible) = match from_efforts(ws, inversion) {
        Err(Error::NotInvertible { .. }) => (from_efforts(ws, Inversion::PseudoInverse)?, false),
        other => (other?, true),
    };
    // ws holds this measurement's tool pose, Jacobians and G(q) after the call. The joints
    // feel the object's whole wrench through the arm's whole geometry, whatever components
    // the task space reports: the fit in joint efforts uses all six rows.
    let per_unit = per_unit_wrench(robot, gx, ws);
    let n = robot.dof();
    Ok(Seen {
        jt_a: ws.jacobian.transpose() * per_unit_all(robot, gx, ws),
        per_unit,
        effort: DVector::from_iterator(n, (0..n).map(|i| m.tau[i] - ws.gravity[i])),
        wrench,
        invertible,
        jacobian_norm: ws.jacobian.norm(),
    })
}

/// Refuses a torque-space fit where no joint feels the object's weight: the weight lies
/// in the null space of every J^T (a 2R arm stretched straight up), so no effort tells the
/// mass. "No joint" is the rule of [`SINGULAR_CONDITION`]: what the weight loads, against
/// what a force of its size could load through these Jacobians.
fn unloaded_check(robot: &Robot, seen: &[Seen], a: &DMatrix<f64>) -> Result<()> {
    let could: f64 = seen
        .iter()
        .map(|s| (s.jacobian_norm * s.per_unit.column(0).norm()).powi(2))
        .sum::<f64>()
        .sqrt();
    if a.column(0).norm() * SINGULAR_CONDITION > could {
        return Ok(());
    }
    Err(Error::NoSolution(format!(
        "the mass is not identified: at {} no joint of {} feels the object's weight (the \
         vertical force lies in the null space of J^T); weigh at a pose where it loads a joint",
        if seen.len() == 1 {
            "this pose"
        } else {
            "these poses"
        },
        robot.name
    )))
}

/// The mass of a held object. The object's wrench on the tool is `A_k x` with
/// `A_k = [-g_t, 0; 0, (g x R_k)_t]` and `x = [m; p]`: its weight at the tool point and,
/// with [`ComFit::Estimate`], the moment of that weight for an offset `r = p / m` fixed in
/// the tool frame (`R_k` the tool orientation of measurement k, `_t` the task components).
///
/// - One measurement where J^T has an inverse (or with [`Inversion::PseudoInverse`]): the
///   textbook's estimate. `F = J^-T (tau - G)` (see [`wrench_from_torques`]), then least
///   squares of `F = A x` over its components; without a centre of mass,
///   `m = - F . g_t / |g_t|^2`.
/// - Several, or one where J^T has no inverse: least squares in joint space, where the
///   noise is: `tau_k - G_k = J_k^T A_k x` over every joint of every measurement. The
///   standard errors are that fit's ordinary least-squares ones, and no inverse of J^T is
///   needed (each measurement's wrench is still reported, by the pseudo-inverse where J^T
///   has no inverse). Without a centre of mass and with moments in the task space, the
///   fit with one is tried too: where it lowers the residuals significantly (an F-test at
///   [`OFFSET_TEST_LEVEL`]), [`Weighing::offset`] says so.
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
    let seen = measurements
        .iter()
        .map(|m| see(robot, ws, &gx, m, inversion))
        .collect::<Result<Vec<_>>>()?;
    let space = if several || !seen[0].invertible {
        FitSpace::Torque
    } else {
        FitSpace::Wrench
    };
    // Rows of the fit: the joint efforts in torque space, where the measurement noise is;
    // the wrench components of the one measurement in wrench space.
    let (a, b) = match space {
        FitSpace::Torque => {
            let mut a = DMatrix::zeros(n * seen.len(), 4);
            let mut b = DVector::zeros(n * seen.len());
            for (k, s) in seen.iter().enumerate() {
                a.rows_mut(k * n, n).copy_from(&s.jt_a);
                b.rows_mut(k * n, n).copy_from(&s.effort);
            }
            (a, b)
        }
        FitSpace::Wrench => {
            let rows: Vec<usize> = (0..comps.len())
                .filter(|&r| comps[r].is_linear() || with_com)
                .collect();
            let s = &seen[0];
            (
                s.per_unit.select_rows(&rows),
                DVector::from_iterator(rows.len(), rows.iter().map(|&r| s.wrench.x[r])),
            )
        }
    };
    if space == FitSpace::Torque {
        unloaded_check(robot, &seen, &a)?;
    }
    // Columns the measurements cannot see (a planar arm's com_z) are left out of the fit.
    let scale = (0..4).map(|c| a.column(c).norm()).fold(0.0, f64::max);
    let com_columns: Vec<usize> = (1..4).filter(|c| a.column(*c).norm() > 1e-9 * scale).collect();
    let columns: Vec<usize> = std::iter::once(0)
        .chain(com_columns.iter().copied().filter(|_| with_com))
        .collect();
    if with_com && columns.len() == 1 {
        return Err(unobservable_com(robot, space));
    }
    let fitted_a = a.select_columns(&columns);
    let (x, cov_scale) = least_squares(robot, &fitted_a, &b, measurements.len())?;
    let offset = match (with_com, several, com_columns.is_empty()) {
        (false, true, false) => offset_evidence(robot, &a, &b, &fitted_a, &x, &com_columns),
        _ => None,
    };
    // In torque space, where J^T has no inverse (and always from one measurement), the
    // wrench the fit says the object exerts is shown, not the pseudo-inverse's guess.
    let per = seen
        .iter()
        .map(|s| {
            let fitted = space == FitSpace::Torque && (!several || !s.invertible);
            let wrench = if fitted {
                s.fitted(&columns, &x)
            } else {
                s.wrench.clone()
            };
            let effort_misfit = (space == FitSpace::Torque && (fitted || with_com)).then(|| {
                let miss = (s.jt_a.select_columns(&columns) * &x - &s.effort).norm();
                miss / s.effort.norm().max(f64::MIN_POSITIVE)
            });
            PerMeasurement {
                angle_off_gravity: angle_off_gravity(&g, comps, wrench.x.as_slice()),
                wrench,
                fitted,
                effort_misfit,
            }
        })
        .collect();
    let mut w = fitted(&fitted_a, &b, &x, cov_scale, with_com.then_some(&columns), per);
    w.space = space;
    w.offset = offset;
    Ok(w)
}

/// Why no centre of mass can be fitted: no column of the fit but the mass is seen.
fn unobservable_com(robot: &Robot, space: FitSpace) -> Error {
    Error::NoSolution(match space {
        FitSpace::Torque => format!(
            "the object's centre of mass is not observable by {}: no joint feels a moment of the weight \
         at these poses (each offset of the centre moves no effort)",
            robot.name
        ),
        FitSpace::Wrench => format!(
        "the object's centre of mass is not observable by {} from one measurement: its task space {} holds \
         no moment of the weight; weigh at several poses to fit in joint efforts",
        robot.name, robot.task_space
    ),
    })
}

/// The F-test of a centre of mass off the tool point against the point-mass fit `x0` of
/// `a0 x = b`: `a` holds every column (mass, then mass times offset), `com_columns` those
/// the measurements see.
fn offset_evidence(
    robot: &Robot,
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    a0: &DMatrix<f64>,
    x0: &DVector<f64>,
    com_columns: &[usize],
) -> Option<OffsetEvidence> {
    let rss0 = (a0 * x0 - b).norm_squared();
    // A point mass that explains the efforts to 1e-9 leaves nothing to find.
    if rss0 <= 1e-18 * b.norm_squared() {
        return None;
    }
    let columns: Vec<usize> = std::iter::once(0).chain(com_columns.iter().copied()).collect();
    let a1 = a.select_columns(&columns);
    let (x1, _) = least_squares(robot, &a1, b, 2).ok()?;
    let rss1 = (&a1 * &x1 - b).norm_squared();
    let d1 = com_columns.len() as f64;
    let d2 = a1.nrows().checked_sub(a1.ncols()).filter(|d| *d > 0)? as f64;
    let f = ((rss0 - rss1) / d1) / (rss1 / d2);
    let p_value = if rss1 > 0.0 {
        super::stats::f_survival(f, d1, d2)
    } else {
        0.0
    };
    (p_value < OFFSET_TEST_LEVEL).then(|| OffsetEvidence {
        p_value,
        mass_with_com: x1[0],
    })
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
        space: FitSpace::Wrench,
        offset: None,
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

/// [`per_unit_wrench`] over all six wrench components (rows fx fy fz mx my mz).
fn per_unit_all(robot: &Robot, gx: &Matrix3<f64>, ws: &Workspace) -> DMatrix<f64> {
    let moment_map = gx * ws.tool.rotation.to_rotation_matrix().matrix();
    let mut a = DMatrix::<f64>::zeros(6, 4);
    for r in 0..3 {
        a[(r, 0)] = -robot.gravity[r];
        for col in 0..3 {
            a[(3 + r, 1 + col)] = moment_map[(r, col)];
        }
    }
    a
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
mod tests;

//! A wrist force/torque sensor (section 6.4.2): from a reading to the contact wrench the
//! tool exerts on its environment, and the sensor's calibration (bias, end-effector mass
//! and centre of mass) from readings in free air.
//!
//! A reading R is the wrench the end-effector exerts on the sensor, in sensor axes, about
//! the sensor origin. The end-effector is held by the sensor, pulled by its weight W and
//! pushed by the environment with -F (F: what the tool exerts on it), so at rest
//! -(R - bias) + W - F = 0: F = W - (R - bias), moved from the sensor origin to the tool
//! point.

use crate::algo::fk::fk_unchecked;
use crate::algo::torques::check_q;
use crate::error::{Error, Result};
use crate::model::check_len;
use crate::model::{Frame, Robot, Sensor, Workspace};
use nalgebra::{DMatrix, DVector, Isometry3, Vector3, Vector6};

fn sensor(robot: &Robot) -> Result<&Sensor> {
    robot.sensor.as_ref().ok_or_else(|| {
        Error::input(format!(
            "{} has no force/torque sensor: describe it with `sensor: {{xyz, rpy, load: {{mass, com}}, bias}}`",
            robot.name
        ))
    })
}

/// The sensor's world pose at `q` (after FK).
fn sensor_pose(robot: &Robot, ws: &Workspace, s: &Sensor) -> Isometry3<f64> {
    let flange = ws.frames.last().copied().unwrap_or(robot.base);
    flange * s.placement
}

fn split(v: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
    (
        v.fixed_rows::<3>(0).into_owned(),
        v.fixed_rows::<3>(3).into_owned(),
    )
}

/// The contact wrench at the tool point (task components, in `frame` axes) from a sensor
/// `reading` (task components, sensor axes) at `q`.
pub fn contact_wrench(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    reading: &[f64],
    frame: Frame,
) -> Result<Vec<f64>> {
    check_q(robot, q)?;
    check_len(
        robot,
        reading,
        robot.task_space.len(),
        "reading components",
        "task components",
    )?;
    let s = sensor(robot)?;
    fk_unchecked(robot, ws, q);
    let pose = sensor_pose(robot, ws, s);
    let g = pose.rotation.inverse() * robot.gravity;
    let weight = g * s.mass;
    let measured: Vec<f64> = reading.iter().zip(&s.bias).map(|(r, b)| r - b).collect();
    let (rf, rm) = split(&robot.task_space.to_six(&measured));
    let force = weight - rf;
    let moment_at_sensor = s.com.cross(&weight) - rm;
    // To the tool point: M_tool = M_sensor - p x F, p the tool point from the sensor.
    let p = pose
        .inverse_transform_point(&nalgebra::Point3::from(ws.tool.translation.vector))
        .coords;
    let moment = moment_at_sensor - p.cross(&force);
    let to_axes = match frame {
        Frame::World => pose.rotation,
        Frame::Tool => ws.tool.rotation.inverse() * pose.rotation,
    };
    let (f, m) = (to_axes * force, to_axes * moment);
    let six = Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z);
    Ok(robot
        .task_space
        .components()
        .iter()
        .map(|c| six[c.row()])
        .collect())
}

/// A calibration: the sensor's bias and the end-effector's mass and centre of mass, with
/// standard errors, and the fit's residuals.
#[derive(Debug, Clone)]
pub struct Calibration {
    /// End-effector mass, kg.
    pub mass: f64,
    /// Its standard error.
    pub mass_std_error: f64,
    /// Centre of mass in sensor axes (m); `None` for a component the readings do not see.
    pub com: [Option<f64>; 3],
    /// Their standard errors (first order in the fit's covariance).
    pub com_std_error: [Option<f64>; 3],
    /// Bias, task components.
    pub bias: Vec<f64>,
    /// Their standard errors.
    pub bias_std_error: Vec<f64>,
    /// Root mean square of the force residuals (N).
    pub residual_force: f64,
    /// Root mean square of the moment residuals (N m); `None` where no reading had a
    /// moment component.
    pub residual_moment: Option<f64>,
}

impl Calibration {
    /// The centre of mass to keep: the calibration's where the readings identify a
    /// component, `file`'s where they cannot (force-only readings see none of it; a planar
    /// arm's moment about z sees only x and y).
    pub fn com_or(&self, file: [f64; 3]) -> [f64; 3] {
        std::array::from_fn(|k| self.com[k].unwrap_or(file[k]))
    }
}

/// One of the two least-squares fits (forces or moments) over the unknowns its rows see:
/// (column, value, variance) of each unknown solved, and the residuals.
#[allow(clippy::type_complexity)]
fn fit_part(
    picked: &[&(Vec<f64>, f64, bool)],
    cols: usize,
    force: bool,
) -> Result<(Vec<(usize, f64, f64)>, Vec<f64>)> {
    // Unknowns that none of these rows sees (a centre-of-mass component the readings
    // cannot show, the other part's) are left out.
    let seen: Vec<usize> = (0..cols)
        .filter(|&c| picked.iter().any(|(a, _, _)| a[c].abs() > 1e-12))
        .collect();
    let a = DMatrix::from_fn(picked.len(), seen.len(), |r, c| picked[r].0[seen[c]]);
    let b = DVector::from_iterator(picked.len(), picked.iter().map(|r| r.1));
    let svd = a.clone().svd(true, true);
    if svd.singular_values.min() <= 1e-9 * svd.singular_values.max() || picked.len() <= seen.len() {
        return Err(Error::input(format!(
            "these poses leave part of the {} unidentifiable: give readings at three or more orientations of the sensor, with gravity along directions not all in one plane",
            if force { "mass or of the force bias" } else { "centre of mass or of the moment bias" }
        )));
    }
    let x = svd
        .solve(&b, 1e-12)
        .map_err(|e| Error::input(format!("calibration: {e}")))?;
    let residual = &b - &a * &x;
    let sigma2 = residual.norm_squared() / (picked.len() - seen.len()) as f64;
    let cov = (a.transpose() * &a)
        .try_inverse()
        .ok_or_else(|| Error::input("calibration: the fit's normal matrix is singular"))?
        * sigma2;
    let solved = seen
        .iter()
        .enumerate()
        .map(|(c, &col)| (col, x[c], cov[(c, c)]))
        .collect();
    Ok((solved, residual.iter().copied().collect()))
}

/// Fits bias, mass and centre of mass to readings taken in free air at the poses `qs`.
/// Per pose the reading is linear in the unknowns: forces m g_s + b_f, moments
/// (m c) x g_s + b_m, with g_s gravity in sensor axes; solved by least squares over the
/// task components.
pub fn calibrate(
    robot: &Robot,
    ws: &mut Workspace,
    qs: &[Vec<f64>],
    readings: &[Vec<f64>],
) -> Result<Calibration> {
    let s = sensor(robot)?;
    let comps = robot.task_space.components().to_vec();
    let n = comps.len();
    // Unknowns: m, mc (3), and the bias of each task component.
    let cols = 4 + n;
    let mut rows: Vec<(Vec<f64>, f64, bool)> = Vec::new();
    let mut gravities: Vec<Vector3<f64>> = Vec::new();
    for (q, r) in qs.iter().zip(readings) {
        check_q(robot, q)?;
        check_len(robot, r, n, "reading components", "task components")?;
        fk_unchecked(robot, ws, q);
        let g = sensor_pose(robot, ws, s).rotation.inverse() * robot.gravity;
        gravities.push(g);
        for (k, c) in comps.iter().enumerate() {
            let mut a = vec![0.0; cols];
            let row = c.row();
            if row < 3 {
                a[0] = g[row];
            } else {
                // (m c) x g: component i is sum_j (mc)_j (e_j x g)_i.
                for j in 0..3 {
                    let e = Vector3::ith(j, 1.0);
                    a[1 + j] = e.cross(&g)[row - 3];
                }
            }
            a[4 + k] = 1.0;
            rows.push((a, r[k], row < 3));
        }
    }
    if gravities.len() < 2 {
        return Err(Error::input(
            "a calibration needs readings from several poses (at least three orientations of the sensor)",
        ));
    }
    let first = gravities[0];
    if gravities
        .iter()
        .all(|g| (g - first).norm() < 1e-6 * first.norm().max(1e-12))
    {
        return Err(Error::input(
            "every pose holds the sensor the same way relative to gravity (turning the tool about the vertical changes nothing): the mass cannot be told from the force bias; calibrate from at least three orientations",
        ));
    }
    // Forces depend only on m and the force bias, moments only on m c and the moment
    // bias: two separate fits, each with its own residual variance (newtons and newton
    // metres differ in size and noise).
    let mut full = vec![0.0; cols];
    let mut var = vec![f64::NAN; cols];
    let mut residuals: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
    for (part, force) in [true, false].into_iter().enumerate() {
        let picked: Vec<&(Vec<f64>, f64, bool)> = rows.iter().filter(|r| r.2 == force).collect();
        if picked.is_empty() {
            continue;
        }
        let (solved, residual) = fit_part(&picked, cols, force)?;
        for (col, x, v) in solved {
            full[col] = x;
            var[col] = v;
        }
        residuals[part] = residual;
    }
    let mass = full[0];
    let mut com = [None; 3];
    let mut com_se = [None; 3];
    for j in 0..3 {
        if var[1 + j].is_finite() && mass.abs() > 0.0 {
            let mc = full[1 + j];
            com[j] = Some(mc / mass);
            // First order in c = mc / m (the two fits are independent).
            let v = var[1 + j] / (mass * mass) + mc * mc * var[0] / mass.powi(4);
            com_se[j] = Some(v.max(0.0).sqrt());
        }
    }
    let rms = |e: &[f64]| (e.iter().map(|x| x * x).sum::<f64>() / e.len().max(1) as f64).sqrt();
    let has_moments = rows.iter().any(|r| !r.2);
    Ok(Calibration {
        mass,
        mass_std_error: var[0].max(0.0).sqrt(),
        com,
        com_std_error: com_se,
        bias: full[4..].to_vec(),
        bias_std_error: var[4..].iter().map(|v| v.max(0.0).sqrt()).collect(),
        residual_force: rms(&residuals[0]),
        residual_moment: has_moments.then(|| rms(&residuals[1])),
    })
}

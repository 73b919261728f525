//! Joint stiffness and tool compliance (section 6.4.3: passive compliance; compliance is the
//! inverse of stiffness). With joint stiffnesses K (gearbox and servo springs; joints
//! without one are rigid), the tool's compliance is C = J K^-1 J^T and its stiffness
//! K_x = C^-1 where C is invertible. Under a load the springs deflect, and to first order
//! dq = (K - K_g)^-1 J^T (-F), where K_g = d(J(q)^T (-F))/dq is the load-dependent term of
//! the conservative congruence transformation (Chen and Kao, 2000).

use crate::algo::fk::fk_unchecked;
use crate::algo::jacobian::tool_jacobian;
use crate::algo::torques::{check_q, check_wrench};
use crate::error::{Error, Result};
use crate::model::{Frame, Robot, Workspace};
use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// Below this ratio of the largest, an eigenvalue of C counts as zero: the tool is rigid
/// along that direction (no compliant joint moves it).
const RIGID_RTOL: f64 = 1e-12;

/// The tool's compliance and stiffness at one configuration, in one frame's axes.
#[derive(Debug, Clone)]
pub struct Compliance {
    /// C = J K^-1 J^T (task components; SI units with radians).
    pub compliance: DMatrix<f64>,
    /// K_x = C^-1, where C is invertible.
    pub stiffness: Option<DMatrix<f64>>,
    /// Principal stiffnesses (ascending; infinite where the tool is rigid) and their unit
    /// directions in task components. The matrix mixes N/m and N m/rad, so directions mix
    /// forces and moments.
    pub principal: Principal,
}

/// The first-order deflection under a wrench, with and without the load-dependent term.
#[derive(Debug, Clone)]
pub struct Deflection {
    /// Joint deflections dq (rad, m), `(K - K_g)^-1 J^T (-F)`; zero for rigid joints.
    pub dq: Vec<f64>,
    /// The tool's motion `J dq` (task components, in the frame's axes).
    pub dx: Vec<f64>,
    /// The same with K_g = 0.
    pub dq_classical: Vec<f64>,
    /// The tool's motion with K_g = 0.
    pub dx_classical: Vec<f64>,
    /// `J (K - K_g)^-1 J^T` over the compliant joints.
    pub loaded_compliance: DMatrix<f64>,
    /// Its inverse, where it has one.
    pub loaded_stiffness: Option<DMatrix<f64>>,
}

/// The compliant joints and their stiffnesses, or an error when there are none.
fn springs(robot: &Robot) -> Result<Vec<(usize, f64)>> {
    let s: Vec<(usize, f64)> = robot
        .joints
        .iter()
        .enumerate()
        .filter_map(|(i, j)| j.drive.stiffness.map(|k| (i, k)))
        .collect();
    if s.is_empty() {
        return Err(Error::input(format!(
            "{}: no joint has a stiffness, so the arm is rigid: give joints a `stiffness` (N m/rad or N/m)",
            robot.name
        )));
    }
    Ok(s)
}

/// The task Jacobian's columns of the compliant joints.
fn compliant_columns(ws: &Workspace, springs: &[(usize, f64)]) -> DMatrix<f64> {
    let j = &ws.task_jacobian;
    DMatrix::from_fn(j.nrows(), springs.len(), |r, c| j[(r, springs[c].0)])
}

/// C's inverse where C is well conditioned, and its principal stiffnesses.
/// Principal stiffnesses with their unit directions.
pub type Principal = Vec<(f64, Vec<f64>)>;

fn invert(c: &DMatrix<f64>) -> (Option<DMatrix<f64>>, Principal) {
    let eig = SymmetricEigen::new(c.clone());
    let largest = eig.eigenvalues.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut principal: Principal = eig
        .eigenvalues
        .iter()
        .zip(eig.eigenvectors.column_iter())
        .map(|(l, v)| {
            let k = if *l > RIGID_RTOL * largest {
                1.0 / l
            } else {
                f64::INFINITY
            };
            // One sign for a direction: its largest component positive.
            let big = v
                .iter()
                .fold(0.0f64, |m, x| if x.abs() > m.abs() { *x } else { m });
            let s = if big < 0.0 { -1.0 } else { 1.0 };
            (k, v.iter().map(|x| x * s).collect())
        })
        .collect();
    principal.sort_by(|a, b| a.0.total_cmp(&b.0));
    let rigid = principal.iter().any(|p| p.0.is_infinite());
    let stiffness = if rigid { None } else { c.clone().try_inverse() };
    (stiffness, principal)
}

/// The inverse of a square matrix whose singular values are all above the rigid threshold.
fn regular_inverse(m: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let sv = m.clone().svd(false, false).singular_values;
    let largest = sv.max();
    (sv.min() > RIGID_RTOL * largest)
        .then(|| m.clone().try_inverse())
        .flatten()
}

/// The tool's compliance and stiffness at `q`, in `frame` axes.
pub fn compliance(robot: &Robot, ws: &mut Workspace, q: &[f64], frame: Frame) -> Result<Compliance> {
    check_q(robot, q)?;
    let springs = springs(robot)?;
    fk_unchecked(robot, ws, q);
    tool_jacobian(robot, ws, frame);
    let jc = compliant_columns(ws, &springs);
    let kinv = DMatrix::from_diagonal(&DVector::from_iterator(
        springs.len(),
        springs.iter().map(|s| 1.0 / s.1),
    ));
    let c = &jc * kinv * jc.transpose();
    let (stiffness, principal) = invert(&c);
    Ok(Compliance {
        compliance: c,
        stiffness,
        principal,
    })
}

/// The generalized force `J(q)^T w` of a wrench `w` fixed in world axes.
fn generalized(robot: &Robot, ws: &mut Workspace, q: &[f64], w: &[f64]) -> DVector<f64> {
    fk_unchecked(robot, ws, q);
    tool_jacobian(robot, ws, Frame::World);
    ws.task_jacobian.transpose() * DVector::from_column_slice(w)
}

/// The first-order deflection at `q` under `wrench`, the wrench the tool exerts (task
/// components in `frame` axes at `q`; the environment's reaction -F is taken as fixed in
/// world axes while the arm yields). Gravity is left out: the arm's controller holds it.
pub fn deflection(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    wrench: &[f64],
    frame: Frame,
) -> Result<Deflection> {
    check_q(robot, q)?;
    check_wrench(robot, wrench)?;
    let springs = springs(robot)?;
    let comps = robot.task_space.components();
    // The reaction in world axes, task components.
    fk_unchecked(robot, ws, q);
    let six = robot.task_space.to_six(wrench);
    let six = match frame {
        Frame::World => six,
        Frame::Tool => {
            let r = ws.tool.rotation;
            let (f, m) = (
                r * six.fixed_rows::<3>(0).into_owned(),
                r * six.fixed_rows::<3>(3).into_owned(),
            );
            nalgebra::Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z)
        }
    };
    let reaction: Vec<f64> = comps.iter().map(|c| -six[c.row()]).collect();
    // K_g by central differences of the analytic Jacobian: J is smooth in q, and the
    // truncation error (h^2 times third derivatives) is far below the first-order model's.
    let n = springs.len();
    let h = 1e-6;
    let mut kg = DMatrix::zeros(n, n);
    let mut qq = q.to_vec();
    for (c, (j, _)) in springs.iter().enumerate() {
        qq[*j] = q[*j] + h;
        let plus = generalized(robot, ws, &qq, &reaction);
        qq[*j] = q[*j] - h;
        let minus = generalized(robot, ws, &qq, &reaction);
        qq[*j] = q[*j];
        for (r, (i, _)) in springs.iter().enumerate() {
            kg[(r, c)] = (plus[*i] - minus[*i]) / (2.0 * h);
        }
    }
    let load = generalized(robot, ws, q, &reaction);
    let load_c = DVector::from_iterator(n, springs.iter().map(|(i, _)| load[*i]));
    let k = DMatrix::from_diagonal(&DVector::from_iterator(n, springs.iter().map(|s| s.1)));
    let effective = &k - &kg;
    let inverse = effective.clone().try_inverse().ok_or_else(|| {
        Error::input("K - K_g is singular: under this load the arm buckles (no first-order deflection)")
    })?;
    let dq_c = &inverse * &load_c;
    let dq_classical_c =
        DVector::from_iterator(n, springs.iter().zip(load_c.iter()).map(|((_, k), t)| t / k));
    // The tool's motion in the asked axes.
    fk_unchecked(robot, ws, q);
    tool_jacobian(robot, ws, frame);
    let jc = compliant_columns(ws, &springs);
    let spread = |v: &DVector<f64>| {
        let mut full = vec![0.0; robot.dof()];
        for ((i, _), x) in springs.iter().zip(v.iter()) {
            full[*i] = *x;
        }
        full
    };
    let loaded_compliance = &jc * &inverse * jc.transpose();
    let loaded_stiffness = regular_inverse(&loaded_compliance);
    Ok(Deflection {
        dq: spread(&dq_c),
        dx: (&jc * &dq_c).as_slice().to_vec(),
        dq_classical: spread(&dq_classical_c),
        dx_classical: (&jc * &dq_classical_c).as_slice().to_vec(),
        loaded_compliance,
        loaded_stiffness,
    })
}

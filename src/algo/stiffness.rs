//! Joint stiffness and tool compliance (section 6.4.3: passive compliance; compliance is the
//! inverse of stiffness). With joint stiffnesses K (gearbox and servo springs; joints
//! without one are rigid), the tool's compliance is C = J K^-1 J^T and its stiffness
//! K_x = C^-1 where C is invertible. Under a load the springs deflect, and to first order
//! dq = (K - K_g)^-1 J^T (-F), where K_g = d(J(q)^T (-F))/dq is the load-dependent term of
//! the conservative congruence transformation (Chen and Kao, 2000).

use super::transport::{centre_of_compliance, move_compliance, planar_centre, rotate_compliance};
use crate::algo::fk::fk_unchecked;
use crate::algo::jacobian::tool_jacobian;
use crate::algo::torques::{check_q, check_wrench};
use crate::error::{Error, Result};
use crate::model::{Frame, Robot, Workspace};
use nalgebra::{DMatrix, DVector, Matrix6, SymmetricEigen, Vector3, Vector6};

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
    /// The reference point of every matrix: its offset from the tool point, tool axes (m).
    pub at: [f64; 3],
    /// True when a compliant wrist device counts in the matrices.
    pub device: bool,
    /// The centre of compliance: its offset from the reference point in the frame's axes
    /// (x, y, z; x, y for a planar arm), or why there is none.
    pub centre: std::result::Result<Vec<f64>, String>,
    /// Spatial arms: the coupling block (translation per moment, m/(N m)) at the centre,
    /// symmetric there; zero for an ideal RCC alone.
    pub coupling_at_centre: Option<Box<nalgebra::Matrix3<f64>>>,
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
    /// `J (K - K_g)^-1 J^T` over the compliant joints, plus the device's compliance, about
    /// the reference point.
    pub loaded_compliance: DMatrix<f64>,
    /// Its inverse, where it has one.
    pub loaded_stiffness: Option<DMatrix<f64>>,
}

/// The compliant joints and their stiffnesses, or an error when there are none and no
/// compliant device either.
fn springs(robot: &Robot) -> Result<Vec<(usize, f64)>> {
    let s: Vec<(usize, f64)> = robot
        .joints
        .iter()
        .enumerate()
        .filter_map(|(i, j)| j.drive.stiffness.map(|k| (i, k)))
        .collect();
    if s.is_empty() && robot.rcc.is_none() {
        let device = if robot.planar {
            ""
        } else {
            " or the robot a compliant wrist device (`rcc`)"
        };
        return Err(Error::input(format!(
            "{}: no joint has a stiffness, so the arm is rigid: give joints a `stiffness` (N m/rad or N/m){device}",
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

/// The tool's compliance and stiffness at `q` about the tool point, in `frame` axes.
pub fn compliance(robot: &Robot, ws: &mut Workspace, q: &[f64], frame: Frame) -> Result<Compliance> {
    compliance_at(robot, ws, q, frame, [0.0; 3])
}

/// The 6x6 compliance of the joint springs, `J K^-1 J^T` about the tool point in world
/// axes, after forward kinematics.
fn arm_compliance6(ws: &Workspace, springs: &[(usize, f64)]) -> Matrix6<f64> {
    let mut c = Matrix6::zeros();
    for &(i, k) in springs {
        let col: Vector6<f64> = ws.jacobian.column(i).into_owned();
        c += col * col.transpose() / k;
    }
    c
}

/// The compliant device's 6x6 compliance about the tool point in world axes, after forward
/// kinematics: its diagonal matrix at its centre, turned into world axes and moved.
pub fn device_compliance6(robot: &Robot, ws: &Workspace) -> Matrix6<f64> {
    let Some(rcc) = &robot.rcc else {
        return Matrix6::zeros();
    };
    let flange = ws.tool * robot.tool.inverse();
    let centre = flange * rcc.centre_frame();
    let world = rotate_compliance(&rcc.matrix(), &centre.rotation.to_rotation_matrix());
    move_compliance(&world, &(ws.tool.translation.vector - centre.translation.vector))
}

/// `c6` (world axes) in `frame` axes.
fn in_frame(ws: &Workspace, c6: &Matrix6<f64>, frame: Frame) -> Matrix6<f64> {
    match frame {
        Frame::World => *c6,
        Frame::Tool => rotate_compliance(c6, &ws.tool.rotation.to_rotation_matrix().inverse()),
    }
}

/// The task components' block of a 6x6 matrix.
fn task_block(robot: &Robot, c6: &Matrix6<f64>) -> DMatrix<f64> {
    let comps = robot.task_space.components();
    DMatrix::from_fn(comps.len(), comps.len(), |r, c| {
        c6[(comps[r].row(), comps[c].row())]
    })
}

/// The tool's compliance (joint springs and the compliant device in series) and stiffness at
/// `q`, about the point `at` (offset from the tool point, tool axes, m), in `frame` axes,
/// with the centre of compliance.
pub fn compliance_at(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    frame: Frame,
    at: [f64; 3],
) -> Result<Compliance> {
    check_q(robot, q)?;
    if !at.iter().all(|v| v.is_finite()) {
        return Err(Error::input(format!("the reference point {at:?} must be finite")));
    }
    let c6 = compliance6(robot, ws, q, frame, at)?;
    let c = task_block(robot, &c6);
    let (stiffness, principal) = invert(&c);
    let (centre, coupling_at_centre) = centre_of(robot, &c6);
    Ok(Compliance {
        compliance: c,
        stiffness,
        principal,
        at,
        device: robot.rcc.is_some(),
        centre,
        coupling_at_centre,
    })
}

/// The whole 6x6 compliance (joint springs and device) about `at` (from the tool point, tool
/// axes) in `frame` axes, whatever the task space.
pub fn compliance6(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    frame: Frame,
    at: [f64; 3],
) -> Result<Matrix6<f64>> {
    check_q(robot, q)?;
    let springs = springs(robot)?;
    fk_unchecked(robot, ws, q);
    tool_jacobian(robot, ws, Frame::World);
    let total = arm_compliance6(ws, &springs) + device_compliance6(robot, ws);
    let offset = ws.tool.rotation * Vector3::from(at);
    Ok(in_frame(ws, &move_compliance(&total, &offset), frame))
}

/// The centre of compliance of `c6`, as [`Compliance::centre`] holds it.
#[allow(clippy::type_complexity)]
fn centre_of(
    robot: &Robot,
    c6: &Matrix6<f64>,
) -> (
    std::result::Result<Vec<f64>, String>,
    Option<Box<nalgebra::Matrix3<f64>>>,
) {
    if robot.planar {
        if robot.task_space.index_of(crate::model::Component::Rz).is_none() {
            return (Err("the task space has no rotation".into()), None);
        }
        let rows = [0, 1, 5];
        let c3 = nalgebra::Matrix3::from_fn(|r, c| c6[(rows[r], rows[c])]);
        return match planar_centre(&c3) {
            Some(p) => (Ok(p.to_vec()), None),
            None => (
                Err("nothing turns the tool in the plane (the mz entry of C is 0)".into()),
                None,
            ),
        };
    }
    match centre_of_compliance(c6) {
        Some((r, b)) => (Ok(r.iter().copied().collect()), Some(Box::new(b))),
        None => (
            Err("the tool turns about at most one axis (C's rotation block has rank below 2)".into()),
            None,
        ),
    }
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
    at: [f64; 3],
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
    // The device in series yields C_device (-F) more, load or no load.
    let device = task_block(robot, &in_frame(ws, &device_compliance6(robot, ws), frame));
    let reaction_frame = -DVector::from_column_slice(wrench);
    let device_dx = &device * &reaction_frame;
    // The loaded compliance about the reference point: J (K - K_g)^-1 J^T over the whole
    // 6-row Jacobian plus the device, moved there, then the task block.
    tool_jacobian(robot, ws, Frame::World);
    let mut loaded6 = device_compliance6(robot, ws);
    for (a, (i, _)) in springs.iter().enumerate() {
        for (b, (j, _)) in springs.iter().enumerate() {
            let (ci, cj): (Vector6<f64>, Vector6<f64>) = (
                ws.jacobian.column(*i).into_owned(),
                ws.jacobian.column(*j).into_owned(),
            );
            loaded6 += ci * cj.transpose() * inverse[(a, b)];
        }
    }
    let offset = ws.tool.rotation * Vector3::from(at);
    let loaded_compliance = task_block(robot, &in_frame(ws, &move_compliance(&loaded6, &offset), frame));
    let loaded_stiffness = regular_inverse(&loaded_compliance);
    Ok(Deflection {
        dq: spread(&dq_c),
        dx: (&jc * &dq_c + &device_dx).as_slice().to_vec(),
        dq_classical: spread(&dq_classical_c),
        dx_classical: (&jc * &dq_classical_c + &device_dx).as_slice().to_vec(),
        loaded_compliance,
        loaded_stiffness,
    })
}

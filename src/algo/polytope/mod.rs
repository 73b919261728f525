//! The force polytope: every wrench of 2 or 3 chosen task components the tool can exert with
//! each joint within its effort limits while holding gravity (and a payload),
//! `P = { F : -tau_max_i <= G_i(q) + (J_s(q)^T F)_i <= tau_max_i }`, the other components
//! held at zero. Joint i bounds P by two parallel planes with normal `J_s[:, i]`; P is
//! bounded exactly when those normals span the components, and its faces are the planes
//! that touch it along a facet.

pub mod hull;

pub use self::hull::Bound;
use self::hull::{hull, Slab};
use super::capacity::{effort_ranges_for, NULL_RTOL};
use super::fk::forward_kinematics;
use super::gravity::gravity_torques_of;
use super::jacobian::tool_jacobian;
use crate::algo::torques::{Gravity, Load};
use crate::error::{Error, Result};
use crate::model::{Component, Frame, Robot, Workspace};
use nalgebra::{DMatrix, SymmetricEigen};

/// Two planes with normals this close to parallel (relative singular value of J_s) leave P
/// open along the direction they both miss.
pub const UNBOUNDED_RTOL: f64 = 1e-9;

/// Points within this fraction of P's size of a plane lie on it.
const ON_PLANE_RTOL: f64 = 1e-9;

/// A face of P: a joint's limit that touches it along a facet.
#[derive(Debug, Clone)]
pub struct Face {
    /// The joint, 0-based.
    pub joint: usize,
    /// Which of its limits.
    pub bound: Bound,
    /// Outward unit normal, in the components' order.
    pub normal: Vec<f64>,
    /// `normal . F = offset` on the face (N or N m).
    pub offset: f64,
    /// The face's vertices (indices), counter-clockwise seen from outside; for 2
    /// components the edge's two ends.
    pub vertices: Vec<usize>,
}

/// The force ellipsoid scaled to the limits, `{F : |diag(1/T)(G + J_s^T F)| <= 1}` with T
/// each joint's smaller limit (tau_max, or |tau_min| where that is smaller): inside P,
/// centred where J_s^T F best cancels G.
#[derive(Debug, Clone)]
pub struct LimitEllipsoid {
    /// Its centre.
    pub centre: Vec<f64>,
    /// Semi-axes (largest first) and their unit directions.
    pub axes: Vec<(f64, Vec<f64>)>,
}

/// The force polytope at one configuration.
#[derive(Debug, Clone)]
pub struct Polytope {
    /// The chosen components, in the robot's task order.
    pub components: Vec<Component>,
    /// Vertices, one value per component; counter-clockwise for 2 components.
    pub vertices: Vec<Vec<f64>>,
    /// The faces, by joint (upper before lower).
    pub faces: Vec<Face>,
    /// Radius of the largest ball about the origin inside P: the wrench the tool can exert
    /// in every direction. None when gravity alone takes a joint past a limit (the origin is
    /// outside P).
    pub inscribed_radius: Option<f64>,
    /// Area (2 components, N^2) or volume (3, N^3).
    pub measure: f64,
    /// The limit-scaled force ellipsoid; None where it is empty (no wrench brings every
    /// joint within the unit ball of its limits).
    pub ellipsoid: Option<LimitEllipsoid>,
    /// The joints whose gravity torque alone exceeds their limit.
    pub overloaded: Vec<Overload>,
}

/// A joint that gravity alone takes past one of its effort limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Overload {
    /// The joint, 0-based.
    pub joint: usize,
    /// True when gravity passes `tau_max`, false when it passes `tau_min`.
    pub upper: bool,
    /// The limit passed (N m or N).
    pub limit: f64,
}

impl Overload {
    /// "joint 2 (elbow) past its tau_min -5 N m".
    pub fn describe(&self, robot: &Robot) -> String {
        let j = &robot.joints[self.joint];
        format!(
            "joint {} ({}) past its {} {} {}",
            self.joint + 1,
            j.name,
            if self.upper { "tau_max" } else { "tau_min" },
            crate::output::tidy(self.limit),
            j.kind.effort_unit()
        )
    }
}

/// Every overload in words, joined with "and".
pub fn describe_overloads(overloads: &[Overload], robot: &Robot) -> String {
    overloads
        .iter()
        .map(|o| o.describe(robot))
        .collect::<Vec<_>>()
        .join(" and ")
}

/// The force polytope of `components` at `q` (in `frame` axes), under `load`.
pub fn force_polytope(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    components: &[Component],
    frame: Frame,
    load: Load,
) -> Result<Polytope> {
    let limits = effort_ranges_for(robot, "the force polytope needs")?;
    let dim = components.len();
    if !(2..=3).contains(&dim) {
        return Err(Error::input(format!(
            "the polytope needs 2 or 3 components, {} were given",
            dim
        )));
    }
    forward_kinematics(robot, ws, q)?;
    tool_jacobian(robot, ws, frame);
    if load.gravity == Gravity::On {
        gravity_torques_of(robot, ws, load.payload, &load.payload_com);
    } else {
        ws.gravity.fill(0.0);
    }
    let n = robot.dof();
    let js = DMatrix::from_fn(dim, n, |r, i| ws.jacobian[(components[r].row(), i)]);
    let names = || {
        components
            .iter()
            .map(|c| c.wrench_name())
            .collect::<Vec<_>>()
            .join(", ")
    };
    if let Some(d) = open_direction(&js) {
        return Err(Error::NoSolution(format!(
            "the polytope is unbounded: no joint resists the direction ({}) = ({}) here, so the arm holds \
             any wrench along it; choose other components or another configuration",
            names(),
            d.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>().join(", ")
        )));
    }
    let g = ws.gravity.as_slice();
    let (slabs, joint_of) = slabs(robot, &js, g, &limits, &names)?;
    let overloaded: Vec<Overload> = (0..n)
        .filter_map(|i| {
            let (lo, hi) = limits[i];
            let upper = g[i] > hi;
            (g[i] < lo || upper).then_some(Overload {
                joint: i,
                upper,
                limit: if upper { hi } else { lo },
            })
        })
        .collect();
    let size = slabs
        .iter()
        .fold(0.0_f64, |m, s| m.max(s.lo.abs()).max(s.hi.abs()));
    let Some(h) = hull(&slabs, dim, ON_PLANE_RTOL * size.max(f64::MIN_POSITIVE)) else {
        return Err(Error::NoSolution(format!(
            "the polytope is empty: no wrench of ({}) keeps every joint within its limits here{}",
            names(),
            if overloaded.is_empty() {
                String::new()
            } else {
                format!(
                    " (gravity alone takes {})",
                    describe_overloads(&overloaded, robot)
                )
            }
        )));
    };
    let origin_inside = slabs.iter().all(|s| s.lo <= 0.0 && s.hi >= 0.0);
    let faces: Vec<Face> = h
        .facets
        .iter()
        .map(|f| Face {
            joint: joint_of[f.slab],
            bound: f.bound,
            normal: f.normal[..dim].to_vec(),
            offset: f.offset,
            vertices: f.vertices.clone(),
        })
        .collect();
    let inscribed_radius =
        origin_inside.then(|| faces.iter().map(|f| f.offset).fold(f64::INFINITY, f64::min));
    Ok(Polytope {
        components: components.to_vec(),
        vertices: h.vertices.iter().map(|v| v[..dim].to_vec()).collect(),
        faces,
        inscribed_radius,
        measure: h.measure,
        ellipsoid: limit_ellipsoid(
            &js,
            g,
            &limits.iter().map(|(lo, hi)| hi.min(-lo)).collect::<Vec<_>>(),
        ),
        overloaded,
    })
}

/// Joint i's slab `-T_i - G_i <= J_s[:, i] . F <= T_i - G_i`, normalised, for each joint the
/// components load; a joint they do not load must hold gravity within its limits alone.
fn slabs(
    robot: &Robot,
    js: &DMatrix<f64>,
    g: &[f64],
    limits: &[(f64, f64)],
    names: &dyn Fn() -> String,
) -> Result<(Vec<Slab>, Vec<usize>)> {
    let dim = js.nrows();
    let n = js.ncols();
    let jnorm = js.norm();
    let mut slabs = Vec::with_capacity(n);
    let mut joint_of = Vec::with_capacity(n);
    for i in 0..n {
        let a: [f64; 3] = std::array::from_fn(|r| if r < dim { js[(r, i)] } else { 0.0 });
        let s = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        let (lo, hi) = (limits[i].0 - g[i], limits[i].1 - g[i]);
        if s <= NULL_RTOL * jnorm {
            if lo > 0.0 || hi < 0.0 {
                return Err(Error::NoSolution(format!(
                    "the polytope is empty: joint {} ({}) cannot be held within its limits here: gravity asks \
                     {:.4} {} of it, beyond its {} {}, and no wrench of ({}) loads it",
                    i + 1,
                    robot.joints[i].name,
                    g[i],
                    robot.joints[i].kind.effort_unit(),
                    if g[i] > limits[i].1 { "tau_max" } else { "tau_min" },
                    if g[i] > limits[i].1 { limits[i].1 } else { limits[i].0 },
                    names()
                )));
            }
            continue;
        }
        slabs.push(Slab {
            normal: a.map(|v| v / s),
            lo: lo / s,
            hi: hi / s,
        });
        joint_of.push(i);
    }
    Ok((slabs, joint_of))
}

/// A direction of the components that no joint feels, if the Jacobian's rows leave one.
fn open_direction(js: &DMatrix<f64>) -> Option<Vec<f64>> {
    let dim = js.nrows();
    // Padded with zero columns so that U is square and its last columns span what J_s misses.
    let mut padded = DMatrix::zeros(dim, js.ncols().max(dim));
    padded.view_mut((0, 0), (dim, js.ncols())).copy_from(js);
    let svd = padded.svd(true, false);
    let u = svd.u?;
    let s = &svd.singular_values;
    let largest = s.max();
    let (k, smallest) = s.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1))?;
    (largest == 0.0 || *smallest <= UNBOUNDED_RTOL * largest).then(|| u.column(k).iter().copied().collect())
}

/// `{F : |W (G + J_s^T F)| <= 1}` with `W = diag(1 / tau_max)`: completing the square
/// around the least-squares centre `F0`, it is `(F - F0)^T M (F - F0) <= 1 - r0^2` with
/// `M = J_s W^2 J_s^T` and `r0 = |W (G + J_s^T F0)|`. Each joint's `|w_i tau_i|` is at most
/// the norm, so the ellipsoid lies inside P.
fn limit_ellipsoid(js: &DMatrix<f64>, g: &[f64], limits: &[f64]) -> Option<LimitEllipsoid> {
    let w2 = DMatrix::from_fn(js.ncols(), 1, |i, _| 1.0 / (limits[i] * limits[i]));
    let weighted = DMatrix::from_fn(js.nrows(), js.ncols(), |r, i| js[(r, i)] * w2[i]);
    let m = &weighted * js.transpose();
    let b = &weighted * DMatrix::from_column_slice(g.len(), 1, g);
    let centre = -(m.clone().try_inverse()? * b);
    let tau = DMatrix::from_column_slice(g.len(), 1, g) + js.transpose() * &centre;
    let r0sq: f64 = (0..g.len()).map(|i| (tau[i] / limits[i]).powi(2)).sum();
    if r0sq >= 1.0 {
        return None;
    }
    let eig = SymmetricEigen::new(m);
    let mut axes: Vec<(f64, Vec<f64>)> = (0..js.nrows())
        .map(|k| {
            let semi = ((1.0 - r0sq) / eig.eigenvalues[k]).sqrt();
            (semi, eig.eigenvectors.column(k).iter().copied().collect())
        })
        .collect();
    axes.sort_by(|a, b| b.0.total_cmp(&a.0));
    Some(LimitEllipsoid {
        centre: centre.iter().copied().collect(),
        axes,
    })
}

#[cfg(test)]
mod tests;

//! Per-query scratch space: joint frames, Jacobians and results for one robot, allocated
//! once and reused for every point of a sweep so that evaluating a point never allocates.

use super::Robot;
use nalgebra::{DMatrix, DVector, Isometry3, Matrix6xX, Vector3};

/// Scratch space of one robot's evaluations: written by the algorithms, read by callers.
#[derive(Debug, Clone)]
pub struct Workspace {
    /// World pose of each chain joint's moving frame (after its motion); the chain is
    /// [`Robot::chain`], which has more joints than q has values when some are coupled.
    pub frames: Vec<Isometry3<f64>>,
    /// World direction of each joint axis.
    pub axes: Vec<Vector3<f64>>,
    /// World position of each link's centre of mass.
    pub coms: Vec<Vector3<f64>>,
    /// World pose of each branch joint's moving frame ([`crate::model::Coupling::branches`]).
    pub branch_frames: Vec<Isometry3<f64>>,
    /// Mass and first moment (world) that each chain joint's link carries through
    /// branches, for G.
    pub branch_loads: Vec<(f64, Vector3<f64>)>,
    /// The same for each branch: what its joint carries.
    pub branch_subtree: Vec<(f64, Vector3<f64>)>,
    /// World pose of the tool frame.
    pub tool: Isometry3<f64>,
    /// Geometric Jacobian of the tool point, rows vx vy vz wx wy wz, in world or tool axes
    /// (see [`crate::algo::jacobian::tool_jacobian`]).
    pub jacobian: Matrix6xX<f64>,
    /// Rows of `jacobian` that make up the robot's task space.
    pub task_jacobian: DMatrix<f64>,
    /// Gravity torques G(q).
    pub gravity: DVector<f64>,
    /// Result of the last torque evaluation.
    pub tau: DVector<f64>,
}

impl Workspace {
    /// Scratch space sized for `robot`.
    pub fn new(robot: &Robot) -> Workspace {
        let n = robot.dof();
        let links = robot.chain().len();
        let branches = robot.coupling.as_ref().map_or(0, |c| c.branches.len());
        Workspace {
            frames: vec![Isometry3::identity(); links],
            axes: vec![Vector3::zeros(); links],
            coms: vec![Vector3::zeros(); links],
            branch_frames: vec![Isometry3::identity(); branches],
            branch_loads: vec![(0.0, Vector3::zeros()); if branches > 0 { links } else { 0 }],
            branch_subtree: vec![(0.0, Vector3::zeros()); branches],
            tool: Isometry3::identity(),
            jacobian: Matrix6xX::zeros(n),
            task_jacobian: DMatrix::zeros(robot.task_space.len(), n),
            gravity: DVector::zeros(n),
            tau: DVector::zeros(n),
        }
    }
}

//! The typed answers of the evaluator: numbers in internal units with the configuration
//! they belong to.

use crate::algo::capacity::Capacity;
use crate::algo::ellipsoid::Ellipsoid;
use crate::algo::ik::IkSolution;
use crate::algo::linalg::Solution;
use crate::algo::weighing::Weighing;
use crate::model::Robot;
use nalgebra::{DMatrix, Isometry3};

/// The joint values a result belongs to.
#[derive(Debug, Clone)]
pub struct Configuration {
    /// Internal units (rad, m).
    pub q: Vec<f64>,
    /// As the caller gave them, or as inverse kinematics found them in the caller's unit.
    pub shown: Vec<f64>,
}

/// Joint torques for a wrench.
#[derive(Debug, Clone)]
pub struct TorquesAnswer {
    /// Where.
    pub at: Configuration,
    /// `J^T F + G(q)`.
    pub tau: Vec<f64>,
    /// `G(q)`, the part that holds the weight.
    pub gravity: Vec<f64>,
    /// `tau_i` over the limit on its side (`tau_max_i`, or `tau_min_i` for a negative effort)
    /// for the joints that have one.
    pub utilisation: Vec<Option<f64>>,
    /// The motor currents that give `tau` (A), where asked for.
    pub currents: Option<Vec<f64>>,
    /// The interval of currents (A) within which each joint's effort is `tau` up to its
    /// drive's friction, with `currents`.
    pub current_bands: Option<Vec<(f64, f64)>>,
    /// The wrench in world axes (task components), for a wrench given in tool axes.
    pub wrench_world: Option<Vec<f64>>,
}

/// The sentence for joint `i` needing `tau`, beyond its limit on that side.
pub(crate) fn over_limit(robot: &Robot, i: usize, tau: f64) -> String {
    let j = &robot.joints[i];
    let (lo, hi) = j.effort_range().unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
    let u = j.utilisation(tau).unwrap_or(0.0);
    match j.tau_min {
        Some(_) if tau < 0.0 => format!(
            "joint {} ({}) needs {:.4} {unit}, beyond its tau_min of {lo} {unit} ({:.1} %)",
            i + 1,
            j.name,
            tau,
            u * 100.0,
            unit = j.kind.effort_unit()
        ),
        _ => format!(
            "joint {} ({}) needs {:.4} {unit}, beyond its tau_max of {hi} {unit} ({:.1} %)",
            i + 1,
            j.name,
            tau.abs(),
            u * 100.0,
            unit = j.kind.effort_unit()
        ),
    }
}

impl TorquesAnswer {
    /// One sentence per joint past its `tau_max`, in joint order.
    pub fn over_limits(&self, robot: &Robot) -> Vec<String> {
        let mut out = Vec::new();
        for (i, u) in self.utilisation.iter().enumerate() {
            if u.is_some_and(|u| u > 1.0) {
                out.push(over_limit(robot, i, self.tau[i]));
            }
        }
        out
    }
}

/// The wrench the tool exerts.
#[derive(Debug, Clone)]
pub struct WrenchAnswer {
    /// Where.
    pub at: Configuration,
    /// The wrench (task components) and how it was solved.
    pub solution: Solution,
    /// Each component's exact worst-case error, where the efforts' bands were given.
    pub err: Option<Vec<f64>>,
}

/// The mass of a held object.
#[derive(Debug, Clone)]
pub struct MassAnswer {
    /// The configuration of each measurement.
    pub at: Vec<Configuration>,
    /// The measured efforts of each measurement.
    pub tau: Vec<Vec<f64>>,
    /// The fit.
    pub weighing: Weighing,
    /// The mass's exact worst-case error, where the efforts' bands were given.
    pub mass_err: Option<f64>,
}

/// The task-space Jacobian.
#[derive(Debug, Clone)]
pub struct JacobianAnswer {
    /// Where.
    pub at: Configuration,
    /// Rows: task components; columns: joints.
    pub matrix: DMatrix<f64>,
    /// `sigma_max / sigma_min`, infinite at a singularity.
    pub condition: f64,
    /// Yoshikawa's `sqrt(det(J J^T))`.
    pub manipulability: f64,
}

/// The tool pose.
#[derive(Debug, Clone)]
pub struct FkAnswer {
    /// Where.
    pub at: Configuration,
    /// The tool frame in world axes.
    pub tool: Isometry3<f64>,
    /// Roll, pitch, yaw of the tool (rad), `R = Rz(yaw) Ry(pitch) Rx(roll)`.
    pub rpy: [f64; 3],
    /// A planar arm's in-plane tool angle relative to its base (rad).
    pub phi: Option<f64>,
}

/// Inverse kinematics solutions.
#[derive(Debug, Clone)]
pub struct IkAnswer {
    /// Every distinct solution found.
    pub solutions: Vec<IkSolution>,
    /// True when solved in closed form.
    pub closed_form: bool,
    /// True when the pose is singular for the closed form (an angle is free): each
    /// solution stands for a family.
    pub singular: bool,
    /// True when the arm has more joints than task components: `solutions` are then
    /// representatives of a continuum.
    pub redundant: bool,
    /// True when the first solution is the one every other command would use for this pose
    /// (`torques --pose`, ...); false when that solve found none among them.
    pub chosen_first: bool,
}

/// Force capacity and payload capacity.
#[derive(Debug, Clone)]
pub struct CapacityAnswer {
    /// Where.
    pub at: Configuration,
    /// Along the asked direction.
    pub capacity: Capacity,
    /// The heaviest payload held still (kg) and what limits it, where gravity acts.
    pub payload: Option<(f64, Capacity)>,
}

/// The force ellipsoid.
#[derive(Debug, Clone)]
pub struct EllipsoidAnswer {
    /// Where.
    pub at: Configuration,
    /// Its axes and conditioning.
    pub ellipsoid: Ellipsoid,
}

/// The answer to a [`super::Query`], of the matching kind.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub enum Answer {
    /// For [`super::Query::Torques`].
    Torques(TorquesAnswer),
    /// For [`super::Query::Wrench`].
    Wrench(WrenchAnswer),
    /// For [`super::Query::Mass`].
    Mass(MassAnswer),
    /// For [`super::Query::Jacobian`].
    Jacobian(JacobianAnswer),
    /// For [`super::Query::Fk`].
    Fk(FkAnswer),
    /// For [`super::Query::Ik`].
    Ik(IkAnswer),
    /// For [`super::Query::Capacity`].
    Capacity(CapacityAnswer),
    /// For [`super::Query::Ellipsoid`].
    Ellipsoid(EllipsoidAnswer),
    /// For [`super::Query::Polytope`].
    Polytope(PolytopeAnswer),
    /// For [`super::Query::Stiffness`].
    Stiffness(StiffnessAnswer),
    /// For [`super::Query::Sensor`].
    Sensor(SensorAnswer),
}

/// The force polytope.
#[derive(Debug, Clone)]
pub struct PolytopeAnswer {
    /// Where.
    pub at: Configuration,
    /// The polytope.
    pub polytope: crate::algo::polytope::Polytope,
}

/// The contact wrench from a sensor reading.
#[derive(Debug, Clone)]
pub struct SensorAnswer {
    /// Where.
    pub at: Configuration,
    /// What the tool exerts on its environment, at the tool point (task components).
    pub wrench: Vec<f64>,
}

/// The tool's compliance, stiffness and deflection.
#[derive(Debug, Clone)]
pub struct StiffnessAnswer {
    /// Where.
    pub at: Configuration,
    /// Compliance, stiffness and principal stiffnesses.
    pub compliance: crate::algo::stiffness::Compliance,
    /// The first-order deflection under the wrench, where one was given.
    pub deflection: Option<crate::algo::stiffness::Deflection>,
}

impl Answer {
    /// The joint values (internal units) of the answer's configuration; the first
    /// measurement's for a weighing, the first solution's for inverse kinematics.
    pub fn q(&self) -> &[f64] {
        match self {
            Answer::Torques(a) => &a.at.q,
            Answer::Wrench(a) => &a.at.q,
            Answer::Mass(a) => a.at.first().map_or(&[], |c| &c.q),
            Answer::Jacobian(a) => &a.at.q,
            Answer::Fk(a) => &a.at.q,
            Answer::Ik(a) => a.solutions.first().map_or(&[], |s| &s.q),
            Answer::Capacity(a) => &a.at.q,
            Answer::Ellipsoid(a) => &a.at.q,
            Answer::Polytope(a) => &a.at.q,
            Answer::Stiffness(a) => &a.at.q,
            Answer::Sensor(a) => &a.at.q,
        }
    }
}

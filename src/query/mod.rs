//! Every question the tool answers, as a typed [`Query`], and the [`Evaluator`] that answers
//! it into a typed [`Answer`], reusing its scratch space from call to call. Commands, batch
//! rows, sweep points and spec entries all go through here.
//!
//! A query's joints are either joint values or a tool pose solved by inverse kinematics
//! ([`Joints`]); values are stored in internal units (rad, m) beside the caller's own
//! numbers, which reports show unchanged.

mod answer;
pub mod contact;
mod evaluator;
pub mod ik_answer;
mod tracker;
pub mod warnings;

pub(crate) use answer::over_limit;
pub use answer::{
    Answer, CapacityAnswer, Configuration, EllipsoidAnswer, FkAnswer, IkAnswer, JacobianAnswer, MassAnswer,
    PolytopeAnswer, SensorAnswer, StiffnessAnswer, TorquesAnswer, WrenchAnswer,
};
pub use contact::ContactPoint;
pub use evaluator::Evaluator;
pub use tracker::SeedTracker;

use crate::algo::ik::IkOptions;
use crate::algo::linalg::Inversion;
use crate::algo::torques::{check_q, Gravity, Load};
use crate::algo::weighing::ComFit;
use crate::error::Result;
use crate::model::{Frame, Robot};
use nalgebra::Isometry3;

pub use crate::model::AngleUnit;

/// A tool pose to solve for, and how.
#[derive(Debug, Clone)]
pub struct PoseGoal {
    /// The tool pose in world axes; only the robot's task components are matched.
    pub target: Isometry3<f64>,
    /// Elbow branch, seed and tolerances of the solver.
    pub ik: IkOptions,
    /// The unit the found joint values are reported in.
    pub unit: AngleUnit,
}

/// Where a query's joint values come from.
#[derive(Debug, Clone)]
pub enum Joints {
    /// Joint values: `internal` in rad and m, `shown` as the caller gave them.
    Values {
        /// Internal units.
        internal: Vec<f64>,
        /// The caller's numbers, for reports.
        shown: Vec<f64>,
    },
    /// A tool pose, solved by inverse kinematics.
    Pose(PoseGoal),
}

impl Joints {
    /// Joint values in radians (and metres), checked against the robot.
    pub fn radians(robot: &Robot, q: Vec<f64>) -> Result<Joints> {
        Joints::given(robot, q, AngleUnit::Radians)
    }

    /// Joint values in `unit`, checked against the robot.
    ///
    /// ```
    /// use statics::{builtin, AngleUnit, Joints};
    /// let robot = builtin::load("planar-3r")?;
    /// assert!(Joints::given(&robot, vec![10.0, 20.0, 30.0], AngleUnit::Degrees).is_ok());
    /// let e = Joints::given(&robot, vec![10.0, 20.0], AngleUnit::Degrees).unwrap_err();
    /// assert!(e.to_string().contains("needs 3 joint values, but 2 were given"));
    /// # Ok::<(), statics::Error>(())
    /// ```
    pub fn given(robot: &Robot, values: Vec<f64>, unit: AngleUnit) -> Result<Joints> {
        check_q(robot, &values)?;
        Ok(Joints::Values {
            internal: unit.to_internal(robot, &values),
            shown: values,
        })
    }

    /// A pose to solve for.
    pub fn pose(target: Isometry3<f64>, ik: IkOptions, unit: AngleUnit) -> Joints {
        Joints::Pose(PoseGoal { target, ik, unit })
    }
}

/// One weighing measurement: where the arm was and what its joints read.
#[derive(Debug, Clone)]
pub struct Measured {
    /// The arm's configuration.
    pub joints: Joints,
    /// Measured joint efforts (N m, N).
    pub tau: Vec<f64>,
}

/// A question about the arm.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub enum Query {
    /// `tau = J^T F + G(q)` for the wrench `wrench` (task components, in `frame` axes).
    Torques {
        /// The configuration.
        joints: Joints,
        /// The wrench the tool exerts, task components in canonical order.
        wrench: Vec<f64>,
        /// The axes of `wrench`.
        frame: Frame,
        /// Gravity and payload.
        load: Load,
        /// Also the motor currents that give these efforts (every joint needs its drive's
        /// torque constant).
        currents: bool,
    },
    /// `F = J^-T (tau - G(q))`, reported in `frame` axes.
    Wrench {
        /// The configuration.
        joints: Joints,
        /// Measured joint efforts.
        tau: Vec<f64>,
        /// The axes of the answer.
        frame: Frame,
        /// Whether the efforts hold the arm's weight.
        gravity: Gravity,
        /// Exact inverse or pseudo-inverse.
        inversion: Inversion,
        /// Half-widths of the intervals the true efforts lie in (see
        /// [`crate::algo::drive::effort_bands`]): the answer then gives each component's
        /// exact worst-case error.
        bands: Option<Vec<f64>>,
    },
    /// The mass of a held object from one or several measurements.
    Mass {
        /// The measurements.
        measurements: Vec<Measured>,
        /// Whether to fit the object's centre of mass.
        fit: ComFit,
        /// Exact inverse or pseudo-inverse.
        inversion: Inversion,
        /// Half-widths of every measured effort's interval, per joint (the same for every
        /// measurement): the answer then gives the mass's exact worst-case error.
        bands: Option<Vec<f64>>,
    },
    /// The task-space Jacobian, its condition number and manipulability.
    Jacobian {
        /// The configuration.
        joints: Joints,
        /// The axes of its rows.
        frame: Frame,
    },
    /// The tool pose.
    Fk {
        /// The configuration.
        joints: Joints,
    },
    /// Every joint solution found for a tool pose.
    Ik {
        /// The pose and the solver's options.
        goal: PoseGoal,
    },
    /// The largest wrench along a direction under the joints' effort limits, and the
    /// heaviest payload.
    Capacity {
        /// The configuration.
        joints: Joints,
        /// The direction, task components (normalised by the evaluator).
        direction: Vec<f64>,
        /// The axes of `direction`.
        frame: Frame,
        /// A mass held at the tool meanwhile, kg.
        payload: f64,
        /// Its centre of mass off the tool point, tool axes, m.
        payload_com: [f64; 3],
    },
    /// The force polytope: every wrench of `components` (the others zero) the tool can
    /// exert with each joint within its effort limits, holding `load`.
    Polytope {
        /// The configuration.
        joints: Joints,
        /// 2 or 3 of the robot's task components, in task order.
        components: Vec<crate::model::Component>,
        /// The axes of the wrenches.
        frame: Frame,
        /// Gravity and payload.
        load: crate::algo::torques::Load,
    },
    /// The force ellipsoid.
    Ellipsoid {
        /// The configuration.
        joints: Joints,
        /// The axes of its directions.
        frame: Frame,
        /// A characteristic length (m) that turns moments into forces (`m / L`), so that a
        /// 6-D ellipsoid compares like with like; `None` mixes N and N m unscaled.
        length: Option<f64>,
    },
    /// The contact wrench the tool exerts, from a wrist force/torque sensor's reading.
    Sensor {
        /// The configuration.
        joints: Joints,
        /// The reading: task components, sensor axes, about the sensor origin.
        reading: Vec<f64>,
        /// The axes of the answer.
        frame: Frame,
    },
    /// The tool's compliance and stiffness from the joints' springs and, with a wrench,
    /// how far the tool yields under the environment's reaction.
    Stiffness {
        /// The configuration.
        joints: Joints,
        /// The axes of the matrices, of the wrench and of the tool's motion.
        frame: Frame,
        /// The wrench the tool exerts (task components), for the deflection.
        wrench: Option<Vec<f64>>,
        /// The matrices' reference point: its offset from the tool point in tool axes (m);
        /// the tool point when None.
        at: Option<[f64; 3]>,
    },
}

impl Query {
    /// Torques for `wrench` in world axes, with the links' weight.
    pub fn torques(joints: Joints, wrench: Vec<f64>) -> Query {
        Query::Torques {
            joints,
            wrench,
            frame: Frame::World,
            load: Load::gravity(),
            currents: false,
        }
    }

    /// The wrench from measured efforts, in world axes, with gravity, by the exact inverse.
    pub fn wrench(joints: Joints, tau: Vec<f64>) -> Query {
        Query::Wrench {
            joints,
            tau,
            frame: Frame::World,
            gravity: Gravity::On,
            inversion: Inversion::Exact,
            bands: None,
        }
    }

    /// The mass of a point object at the tool from measurements.
    pub fn mass(measurements: Vec<Measured>) -> Query {
        Query::Mass {
            measurements,
            fit: ComFit::AtTool,
            inversion: Inversion::Exact,
            bands: None,
        }
    }

    /// The command-line name of the question (`torques`, `estimate-mass`, ...).
    pub fn name(&self) -> &'static str {
        match self {
            Query::Torques { .. } => "torques",
            Query::Wrench { .. } => "wrench",
            Query::Mass { .. } => "estimate-mass",
            Query::Jacobian { .. } => "jacobian",
            Query::Fk { .. } => "fk",
            Query::Ik { .. } => "ik",
            Query::Capacity { .. } => "capacity",
            Query::Ellipsoid { .. } => "ellipsoid",
            Query::Polytope { .. } => "polytope",
            Query::Stiffness { .. } => "stiffness",
            Query::Sensor { .. } => "sensor",
        }
    }
}

//! `statics`: the statics of serial robot arms.
//!
//! With the arm at rest, the joint efforts that make the tool exert a wrench `F` are
//! `tau = J(q)^T F + G(q)`; inverting gives the wrench from measured efforts,
//! `F = J(q)^-T (tau - G(q))`, and from it the mass of a held object. Everything is in SI
//! units and radians inside; degrees appear only where a caller asks for them.
//!
//! ```
//! use statics::{builtin, Evaluator, Frame, Joints, Load, Query};
//!
//! // Example A of the textbook: the planar 3R arm pushes a pin with 10 N along -y0.
//! let robot = builtin::load("planar-3r")?;
//! let q = [61.9974_f64, -105.0701, -46.9273].map(f64::to_radians);
//! let mut eval = Evaluator::new(&robot);
//! let tau = eval.torques(&q, &[0.0, -10.0, 0.0], Frame::World, Load::gravity())?;
//! assert!((tau[0] + 6.0).abs() < 1e-4 && (tau[1] + 3.6524).abs() < 1e-4);
//!
//! // The same question as a typed query, answered with everything a report needs.
//! let query = Query::torques(Joints::radians(&robot, q.to_vec())?, vec![0.0, -10.0, 0.0]);
//! let answer = eval.answer(&query)?;
//! assert_eq!(answer.q().len(), 3);
//! # Ok::<(), statics::Error>(())
//! ```
//!
//! - [`model`]: the kinematic model ([`Robot`]) and per-query scratch space ([`Workspace`]).
//! - [`load`]: description formats (YAML, URDF, built-ins) that produce the model.
//! - [`algo`]: forward kinematics, Jacobians, gravity, torques, IK, capacity, weighing.
//! - [`query`]: every question the tool answers as a typed [`Query`], and the [`Evaluator`]
//!   that answers it.
//! - [`sweep`] and [`batch`]: the same questions over a range of poses or joint values, and
//!   over the rows of a CSV file, streamed in order.
//! - [`report`]: one output model and its renderers (table, CSV, JSON, SVG).
//! - [`input`]: parsers for command-line values (numbers, poses, ranges).
//!
//! The command-line program is a thin layer over these; this crate prints nothing.

#![warn(missing_docs)]

pub mod algo;
pub mod batch;
pub mod error;
pub mod input;
pub mod load;
pub mod model;
pub mod output;
mod pool;
pub mod query;
pub mod report;
pub mod spec;
pub mod sweep;

pub use algo::fk::forward_kinematics;
pub use algo::ik::{Elbow, IkOptions};
pub use algo::linalg::Inversion;
pub use algo::torques::{joint_torques, wrench_from_torques, Gravity, Load};
pub use algo::weighing::ComFit;
pub use error::{Error, Result};
pub use load::builtin;
pub use model::{Frame, JointKind, Robot, TaskSpace, Workspace};
pub use query::{AngleUnit, Answer, Evaluator, Joints, Query};
pub use report::{Format, Report};

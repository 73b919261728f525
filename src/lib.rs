//! `statics`: the statics of serial robot arms.
//!
//! - [`model`]: the kinematic model ([`model::Robot`]) and per-query scratch space
//!   ([`model::Workspace`]).
//! - [`load`]: description formats (YAML, built-ins) that produce the model.
//! - [`algo`]: forward kinematics, Jacobians, gravity torques and statics on the model.
//!
//! The command-line interface lives in the binary; this crate has no printing.

pub mod algo;
pub mod error;
pub mod input;
pub mod load;
pub mod model;

pub use error::{Error, Result};

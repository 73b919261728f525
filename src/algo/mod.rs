//! Algorithms on the kinematic model, as free functions `f(&robot, &mut workspace, ...)`.
//! Each function's doc comment states its formula.

pub mod capacity;
pub mod drive;
pub mod ellipsoid;
pub mod fk;
pub mod gravity;
pub mod ik;
pub mod insertion;
pub mod jacobian;
pub mod linalg;
pub mod packed;
pub(crate) mod plane;
pub mod polytope;
pub mod sensor;
pub mod stats;
pub mod stiffness;
pub mod tool_load;
pub mod torques;
pub mod transport;
pub mod weighing;

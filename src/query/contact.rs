//! A wrench that acts at another point of the tool than the tool point (a contact on a
//! finger, a tool's edge), with its moments about that point. Such a question is the same
//! question about the arm whose tool point is moved there with its axes kept, provided the
//! payload stays where it hangs and a pose goal still places the tool point.

use crate::algo::torques::Load;
use crate::error::Result;
use crate::model::Robot;
use nalgebra::{Isometry3, Translation3};

/// A point of the tool, in tool axes (m), where the wrench acts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPoint {
    /// Its offset from the tool point, tool axes (planar arms: z = 0).
    pub at: [f64; 3],
}

impl ContactPoint {
    fn shift(&self) -> Translation3<f64> {
        Translation3::new(self.at[0], self.at[1], self.at[2])
    }

    /// `robot` with its tool point moved to the contact (tool axes kept).
    pub fn robot(&self, robot: &Robot) -> Robot {
        let mut moved = robot.clone();
        moved.tool *= self.shift();
        moved
    }

    /// The load with the payload kept where it hangs: seen from the moved tool point, its
    /// centre of mass moves by -at.
    pub fn load(&self, mut load: Load) -> Load {
        if load.payload > 0.0 {
            for (c, d) in load.payload_com.iter_mut().zip(self.at) {
                *c -= d;
            }
        }
        load
    }

    /// The target of the moved tool point, for a pose `target` of the tool point. Refused
    /// where `robot`'s task space leaves the tool's orientation free: the contact's place
    /// would then depend on the solution found.
    pub fn aim(&self, robot: &Robot, target: &Isometry3<f64>) -> Result<Isometry3<f64>> {
        robot.check_orientation_fixed("--at with a pose")?;
        Ok(target * self.shift())
    }
}

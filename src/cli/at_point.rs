//! `--at x,y,z`: the wrench acts at another point of the tool than the tool point (a contact
//! on a finger, a tool's edge), with its moments about that point; the library's
//! [`ContactPoint`] turns the question into one about the arm whose tool point is moved there.

use super::Result;
use clap::Args;
use statics::input::values;
use statics::model::Robot;
use statics::query::ContactPoint;
use statics::{Joints, Load};

#[derive(Debug, Args, Default)]
pub struct AtArg {
    /// The wrench acts at this point of the tool instead of the tool point, with moments
    /// about it (a contact on a finger or a tool's edge): x,y,z in m in tool axes (planar
    /// arms x,y), as `stiffness --at`. --pose, pose columns and the payload still mean the
    /// tool point
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub at: Option<String>,
}

/// The arm as `--at` asks, with the point; the arm as it is without `--at`.
pub struct AtPoint {
    pub robot: Robot,
    pub contact: Option<ContactPoint>,
}

impl AtArg {
    /// `robot` with its tool point moved to the point (axes kept).
    pub fn apply(&self, robot: Robot) -> Result<AtPoint> {
        let Some(text) = self.at.as_deref() else {
            return Ok(AtPoint { robot, contact: None });
        };
        let contact = ContactPoint {
            at: values::offset("--at", &robot, text)?,
        };
        Ok(AtPoint {
            robot: contact.robot(&robot),
            contact: Some(contact),
        })
    }
}

impl AtPoint {
    /// The offset, for a batch's pose rows.
    pub fn at(&self) -> Option<[f64; 3]> {
        self.contact.map(|c| c.at)
    }

    /// The load with the payload kept where it hangs.
    pub fn load(&self, load: Load) -> Load {
        match self.contact {
            Some(c) => c.load(load),
            None => load,
        }
    }

    /// The joints with a pose goal re-aimed at the moved point: the same configuration puts
    /// the tool point at the pose.
    pub fn joints(&self, joints: Joints) -> Result<Joints> {
        match (self.contact, joints) {
            (Some(c), Joints::Pose(mut goal)) => {
                goal.target = c.aim(&self.robot, &goal.target)?;
                Ok(Joints::Pose(goal))
            }
            (_, joints) => Ok(joints),
        }
    }
}

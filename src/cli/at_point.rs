//! `--at x,y,z`: the wrench acts at another point of the tool than the tool point (a contact
//! on a finger, a tool's edge), with its moments about that point. The question is then
//! the same question about the arm whose tool point is moved there, with its axes kept: the
//! payload stays where it hangs, and a `--pose` still places the tool point.

use super::Result;
use clap::Args;
use nalgebra::Translation3;
use statics::input::values;
use statics::model::{Component, Robot};
use statics::{Error, Joints, Load};

#[derive(Debug, Args, Default)]
pub struct AtArg {
    /// The wrench acts at this point of the tool instead of the tool point, with moments
    /// about it (a contact on a finger or a tool's edge): x,y,z in m in tool axes (planar
    /// arms x,y), as `stiffness --at`. --pose and the payload still mean the tool point
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub at: Option<String>,
}

/// The arm as `--at` asks, with the point; the arm as it is without `--at`.
pub struct AtPoint {
    pub robot: Robot,
    pub at: Option<[f64; 3]>,
}

impl AtArg {
    /// Refuses `--at` for a batch (`input`: `--input` was given): its rows are not moved yet.
    pub fn refuse_batch(&self, input: bool) -> Result<()> {
        if self.at.is_some() && input {
            return Err(
                Error::input("--at is not available with --input yet: give the rows one by one").into(),
            );
        }
        Ok(())
    }

    /// `robot` with its tool point moved to the point (axes kept).
    pub fn apply(&self, robot: Robot) -> Result<AtPoint> {
        let Some(text) = self.at.as_deref() else {
            return Ok(AtPoint { robot, at: None });
        };
        let at = values::offset("--at", &robot, text)?;
        let mut moved = robot;
        moved.tool *= Translation3::new(at[0], at[1], at[2]);
        Ok(AtPoint {
            robot: moved,
            at: Some(at),
        })
    }
}

impl AtPoint {
    /// The load with the payload kept where it hangs (its centre of mass moves by -at
    /// relative to the moved tool point).
    pub fn load(&self, mut load: Load) -> Load {
        if let (Some(a), true) = (self.at, load.payload > 0.0) {
            for (c, d) in load.payload_com.iter_mut().zip(a) {
                *c -= d;
            }
        }
        load
    }

    /// The joints with a pose goal re-aimed at the moved point: the same configuration puts
    /// the tool point at the pose. Needs a task space that fixes the tool's orientation
    /// (else the moved point's place depends on the solution found).
    pub fn joints(&self, joints: Joints) -> Result<Joints> {
        let (Some(a), Joints::Pose(mut goal)) = (self.at, joints.clone()) else {
            return Ok(joints);
        };
        let task = &self.robot.task_space;
        let has = |c: Component| task.index_of(c).is_some();
        let fixed = if self.robot.planar {
            has(Component::Rz)
        } else {
            has(Component::Rx) && has(Component::Ry) && has(Component::Rz)
        };
        if !fixed {
            return Err(Error::input(format!(
                "--at with --pose: the task space [{task}] leaves the tool's orientation free, so the point's place would depend on the solution; give --q"
            ))
            .into());
        }
        goal.target *= Translation3::new(a[0], a[1], a[2]);
        Ok(Joints::Pose(goal))
    }
}

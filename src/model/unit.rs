//! The unit a caller writes joint values and pose angles in: below every layer that reads
//! or reports them (the command-line values, the loaders, the queries).

use super::{JointKind, Robot};

/// The unit of revolute joint values and pose angles as a caller writes them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AngleUnit {
    /// Degrees: the command line's default.
    #[default]
    Degrees,
    /// Radians: the library's internal unit.
    Radians,
}

impl AngleUnit {
    /// Joint values in this unit (prismatic in metres) to internal units.
    ///
    /// ```
    /// use statics::{builtin, AngleUnit};
    /// let robot = builtin::load("planar-pr")?; // a prismatic lift, then a revolute arm
    /// assert_eq!(AngleUnit::Degrees.to_internal(&robot, &[0.4, 180.0]), vec![0.4, std::f64::consts::PI]);
    /// # Ok::<(), statics::Error>(())
    /// ```
    pub fn to_internal(self, robot: &Robot, values: &[f64]) -> Vec<f64> {
        robot
            .joints
            .iter()
            .zip(values)
            .map(|(j, &v)| self.joint_to_internal(j.kind, v))
            .collect()
    }

    /// Joint values in internal units to this unit.
    pub fn to_user(self, robot: &Robot, values: &[f64]) -> Vec<f64> {
        robot
            .joints
            .iter()
            .zip(values)
            .map(|(j, &v)| self.joint_to_user(j.kind, v))
            .collect()
    }

    /// One joint value in this unit to internal units.
    pub fn joint_to_internal(self, kind: JointKind, v: f64) -> f64 {
        match (kind, self) {
            (JointKind::Revolute, AngleUnit::Degrees) => v.to_radians(),
            _ => v,
        }
    }

    /// One joint value in internal units to this unit.
    pub fn joint_to_user(self, kind: JointKind, v: f64) -> f64 {
        match (kind, self) {
            (JointKind::Revolute, AngleUnit::Degrees) => v.to_degrees(),
            _ => v,
        }
    }

    /// The unit's symbol for a joint of this kind: `deg`, `rad` or `m`.
    pub fn joint_symbol(self, kind: JointKind) -> &'static str {
        match (kind, self) {
            (JointKind::Revolute, AngleUnit::Degrees) => "deg",
            (JointKind::Revolute, AngleUnit::Radians) => "rad",
            (JointKind::Prismatic, _) => "m",
        }
    }

    /// The symbol of an angle: `deg` or `rad`.
    pub fn angle_symbol(self) -> &'static str {
        self.joint_symbol(JointKind::Revolute)
    }
}

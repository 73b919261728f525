//! Task space: which of the six tool-point velocity components (x y z rx ry rz) a robot
//! controls, and the names of the matching wrench components (fx fy fz mx my mz).

use std::fmt;

/// One of the six components of a tool-point twist, in the order of the 6-row Jacobian.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Component {
    /// Linear velocity along x (force fx).
    X,
    /// Linear velocity along y (force fy).
    Y,
    /// Linear velocity along z (force fz).
    Z,
    /// Angular velocity about x (moment mx).
    Rx,
    /// Angular velocity about y (moment my).
    Ry,
    /// Angular velocity about z (moment mz).
    Rz,
}

impl Component {
    /// The six components in Jacobian row order.
    pub const ALL: [Component; 6] = [
        Component::X,
        Component::Y,
        Component::Z,
        Component::Rx,
        Component::Ry,
        Component::Rz,
    ];

    /// Row of this component in the 6 x n geometric Jacobian (linear rows first).
    pub fn row(self) -> usize {
        self as usize
    }

    /// Name of the velocity component, as written in `task_space`.
    pub fn name(self) -> &'static str {
        ["x", "y", "z", "rx", "ry", "rz"][self.row()]
    }

    /// Name of the dual wrench component: a force for x y z, a moment for rx ry rz.
    pub fn wrench_name(self) -> &'static str {
        ["fx", "fy", "fz", "mx", "my", "mz"][self.row()]
    }

    /// True for x y z (forces), false for rx ry rz (moments).
    pub fn is_linear(self) -> bool {
        self.row() < 3
    }

    /// Unit of the wrench component.
    pub fn wrench_unit(self) -> &'static str {
        if self.is_linear() {
            "N"
        } else {
            "N m"
        }
    }

    /// The component named `x` .. `rz`.
    pub fn from_name(name: &str) -> Option<Component> {
        Component::ALL.into_iter().find(|c| c.name() == name)
    }

    /// The component whose wrench is named `fx` .. `mz`.
    pub fn from_wrench_name(name: &str) -> Option<Component> {
        Component::ALL.into_iter().find(|c| c.wrench_name() == name)
    }
}

impl fmt::Display for Component {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A non-empty set of task components, always kept in canonical order (x y z rx ry rz),
/// stored inline so that iterating it never allocates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TaskSpace {
    comps: [Component; 6],
    len: usize,
}

impl TaskSpace {
    /// All six components: the default for spatial robots.
    pub fn full() -> TaskSpace {
        TaskSpace {
            comps: Component::ALL,
            len: 6,
        }
    }

    /// The task space of an arm that moves in the x-y plane: x, y and rz with three joints
    /// or more, x and y with fewer.
    pub fn planar(joints: usize) -> TaskSpace {
        let comps: &[Component] = if joints >= 3 {
            &[Component::X, Component::Y, Component::Rz]
        } else {
            &[Component::X, Component::Y]
        };
        TaskSpace::new(comps).unwrap_or_else(TaskSpace::full)
    }

    /// Builds a task space from components in any order; `None` when empty or repeated.
    ///
    /// ```
    /// use statics::model::{Component, TaskSpace};
    /// let t = TaskSpace::new(&[Component::Rz, Component::X, Component::Y]).unwrap();
    /// assert_eq!(t.to_string(), "[x, y, rz]");
    /// assert!(TaskSpace::new(&[Component::X, Component::X]).is_none());
    /// ```
    pub fn new(components: &[Component]) -> Option<TaskSpace> {
        let mut sorted = [Component::X; 6];
        let mut len = 0;
        for c in Component::ALL {
            let count = components.iter().filter(|&&x| x == c).count();
            if count > 1 {
                return None;
            }
            if count == 1 {
                sorted[len] = c;
                len += 1;
            }
        }
        if len == 0 || len != components.len() {
            return None;
        }
        Some(TaskSpace { comps: sorted, len })
    }

    /// Number of components.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Never true: a task space has at least one component.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The components, in canonical order.
    pub fn components(&self) -> &[Component] {
        &self.comps[..self.len]
    }

    /// True when the only rotation the task space holds is rz: a heading about the vertical
    /// (a planar arm's phi, a SCARA's yaw).
    pub fn heading_only(&self) -> bool {
        let has = |c: Component| self.index_of(c).is_some();
        has(Component::Rz) && !has(Component::Rx) && !has(Component::Ry)
    }

    /// Where `c` sits in the task space, if it is there.
    pub fn index_of(&self, c: Component) -> Option<usize> {
        self.components().iter().position(|&x| x == c)
    }

    /// A task-space wrench (or direction) as the six components of the full Jacobian's
    /// rows, zero where the task space has no component.
    pub fn to_six(&self, task: &[f64]) -> nalgebra::Vector6<f64> {
        let mut six = nalgebra::Vector6::zeros();
        for (c, v) in self.components().iter().zip(task) {
            six[c.row()] = *v;
        }
        six
    }

    /// Comma-separated wrench component names, for error messages.
    pub fn wrench_names(&self) -> String {
        self.components()
            .iter()
            .map(|c| c.wrench_name())
            .collect::<Vec<_>>()
            .join(", ")
    }
}

impl fmt::Display for TaskSpace {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names: Vec<&str> = self.components().iter().map(|c| c.name()).collect();
        write!(f, "[{}]", names.join(", "))
    }
}

/// The axes in which a wrench (and the Jacobian rows) are expressed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Frame {
    /// Base/world axes.
    #[default]
    World,
    /// The tool frame's own axes (moments still about the tool point).
    Tool,
}

impl fmt::Display for Frame {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Frame::World => "world",
            Frame::Tool => "tool",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn task_space_is_canonical_and_rejects_repeats() {
        let t = TaskSpace::new(&[Component::Rz, Component::X, Component::Y]).unwrap();
        assert_eq!(t.components(), &[Component::X, Component::Y, Component::Rz]);
        assert_eq!(t.index_of(Component::Rz), Some(2));
        assert_eq!(t.wrench_names(), "fx, fy, mz");
        assert!(TaskSpace::new(&[Component::X, Component::X]).is_none());
        assert!(TaskSpace::new(&[]).is_none());
    }

    #[test]
    fn names_round_trip() {
        for c in Component::ALL {
            assert_eq!(Component::from_name(c.name()), Some(c));
            assert_eq!(Component::from_wrench_name(c.wrench_name()), Some(c));
        }
        assert_eq!(Component::from_wrench_name("fq"), None);
    }
}

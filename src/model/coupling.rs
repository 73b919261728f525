//! Joints that move together (URDF `<mimic>`: gripper fingers, linkages). The chain then
//! has more joints than the arm has coordinates: each chain joint follows one coordinate,
//! `q_joint = multiplier * q + offset`, so the Jacobian's column of a coordinate is the sum
//! of its joints' columns times their multipliers, and by virtual work the effort of a
//! coordinate is the same weighted sum of its joints' efforts.

use super::{Joint, JointKind};

/// How one chain joint moves with the coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Follow {
    /// Index of the coordinate (the entry of q) that moves the joint.
    pub coordinate: usize,
    /// Joint motion per unit of the coordinate.
    pub multiplier: f64,
    /// Joint value when the coordinate is zero (rad or m).
    pub offset: f64,
}

/// The physical chain of a robot whose joints are not all independent. The robot's
/// `joints` are then its coordinates: the name, kind, limits, effort and drive of each
/// entry of q.
#[derive(Debug, Clone)]
pub struct Coupling {
    /// The joints from the base to the tool, with their own placements, axes and masses.
    pub chain: Vec<Joint>,
    /// One entry per chain joint.
    pub follows: Vec<Follow>,
    /// Links off the chain that coupled joints move (a gripper's second finger), parents
    /// before children; their weight loads the chain and, by virtual work, the coordinates
    /// that move them.
    pub branches: Vec<Branch>,
    /// What wrote the coupling, for messages: `<mimic>` (URDF), `<equality><joint>` (MJCF).
    pub written_as: &'static str,
}

/// What a branch hangs from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mount {
    /// The chain's root (the robot's base frame).
    Base,
    /// The moving frame of chain joint `i`.
    Chain(usize),
    /// The moving frame of branch `k` (an earlier entry).
    Branch(usize),
}

/// A joint off the chain that follows a coordinate, and the links it moves (every link
/// below it up to the next such joint, at zero values of the joints it does not model).
#[derive(Debug, Clone)]
pub struct Branch {
    /// What it hangs from.
    pub mount: Mount,
    /// The joint: its placement from the mount's frame, axis, kind, and the mass and
    /// centre of mass (in its moving frame) of the links it moves.
    pub joint: Joint,
    /// How it moves with the coordinates.
    pub follow: Follow,
}

impl Coupling {
    /// The joints that follow coordinate `i`, with how.
    pub fn followers(&self, i: usize) -> impl Iterator<Item = (&Joint, &Follow)> {
        self.chain
            .iter()
            .zip(&self.follows)
            .filter(move |(_, f)| f.coordinate == i)
    }

    /// True when every joint of coordinate `i` comes back to where it was after the
    /// coordinate turns by a full turn: revolute joints moved by a whole multiple of it.
    pub fn periodic(&self, i: usize) -> bool {
        self.followers(i)
            .all(|(j, f)| j.kind == JointKind::Revolute && f.multiplier == f.multiplier.round())
    }
}

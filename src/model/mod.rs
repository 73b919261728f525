//! The one kinematic model every loader produces: a serial chain of joints, each a fixed
//! placement followed by a rotation about, or a translation along, a unit axis; link masses
//! and centres of mass; a base and a tool transform. All maths runs on this model alone.
//!
//! Internal units are SI and radians throughout; degrees live only in loaders and the CLI.

pub mod body;
pub mod coupling;
pub mod drive;
pub mod rcc;
pub mod task;
pub mod transform;
mod unit;
mod workspace;

pub use coupling::{Branch, Coupling, Follow, Mount};
pub use drive::Drive;
pub use rcc::Rcc;
pub use task::{Component, Frame, TaskSpace};
pub use unit::AngleUnit;
pub use workspace::Workspace;

use crate::error::{Error, Result};
use nalgebra::{Isometry3, Unit, Vector3};

/// Largest chain accepted; far beyond any real serial arm, it keeps a hostile file from
/// making every query slow.
pub const MAX_JOINTS: usize = 100;

/// A joint this far past a limit (relative to the range, at least 1) is within it: a hair
/// of rounding, as from a limit given in degrees, is not a violation.
const LIMIT_SLACK: f64 = 1e-9;

/// How a joint moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis; q in radians, effort in N m.
    Revolute,
    /// Translation along the axis; q in metres, effort in N.
    Prismatic,
}

impl JointKind {
    /// `revolute` or `prismatic`.
    pub fn name(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        }
    }

    /// Unit of the joint's effort (torque or force).
    pub fn effort_unit(self) -> &'static str {
        match self {
            JointKind::Revolute => "N m",
            JointKind::Prismatic => "N",
        }
    }
}

/// One joint of the chain and the link it moves.
#[derive(Debug, Clone)]
pub struct Joint {
    /// The joint's name, for reports.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// From the previous joint's moving frame (or the base) to this joint's frame at q = 0.
    pub placement: Isometry3<f64>,
    /// Motion axis in this joint's frame; the rotation axis passes through the frame origin.
    pub axis: Unit<Vector3<f64>>,
    /// Mass of the link this joint moves, kg.
    pub mass: f64,
    /// Centre of mass of that link in this joint's moving frame, m.
    pub com: Vector3<f64>,
    /// Joint range in internal units (rad or m), if known.
    pub limits: Option<(f64, f64)>,
    /// Largest effort the joint can deliver (N m or N), if known; also the limit the
    /// other way unless `tau_min` says otherwise.
    pub tau_max: Option<f64>,
    /// The limit in the negative direction (N m or N, below 0), where it differs from
    /// `-tau_max`.
    pub tau_min: Option<f64>,
    /// The motor and gearbox behind the joint.
    pub drive: Drive,
}

/// A serial arm: the chain of joints, base and tool, gravity and task space. Built once by
/// a loader and never changed by the algorithms.
#[derive(Debug, Clone)]
pub struct Robot {
    /// The robot's name, for reports.
    pub name: String,
    /// Where the description came from, e.g. "dh" or "planar": for display only.
    pub convention: String,
    /// A line about the robot and where its numbers come from.
    pub description: Option<String>,
    /// The joints from the base to the tool, one per entry of q. When some joints follow
    /// others ([`Robot::coupling`]) these are the coordinates, and only their names,
    /// kinds, limits, efforts and drives count: the kinematics is in the coupling's chain.
    pub joints: Vec<Joint>,
    /// World pose of the chain's root.
    pub base: Isometry3<f64>,
    /// Tool point and axes in the last joint's moving frame.
    pub tool: Isometry3<f64>,
    /// Gravitational acceleration in world axes, m/s^2.
    pub gravity: Vector3<f64>,
    /// True when the description left `gravity` to the default instead of stating it: the
    /// one case where a horizontal-plane arm may be a vertical arm whose gravity was forgotten.
    pub gravity_default: bool,
    /// The tool-point components the arm acts in (the rows of J that count).
    pub task_space: TaskSpace,
    /// True for arms that move in the x-y plane: their orientation is reported as one angle phi.
    pub planar: bool,
    /// The links the chain runs between, for descriptions made of links (URDF).
    pub chain_ends: Option<ChainEnds>,
    /// The configuration inverse kinematics prefers when no seed is given (internal
    /// units); all zeros when `None`.
    pub home: Option<Vec<f64>>,
    /// A wrist force/torque sensor between the flange and the end-effector.
    pub sensor: Option<Sensor>,
    /// A compliant wrist device (RCC) between the flange and the tool.
    pub rcc: Option<Rcc>,
    /// The physical chain, when some of its joints follow others (URDF `<mimic>`).
    pub coupling: Option<Coupling>,
}

/// A joint's own numbers: finite, a mass not negative, limits ordered, effort limits signed.
fn check_joint(j: &Joint) -> std::result::Result<(), String> {
    if !j.mass.is_finite() || j.mass < 0.0 {
        return Err(format!("mass {} must be a finite number >= 0", j.mass));
    }
    if !all_finite(j.com.iter()) {
        return Err(format!("com {:?} is not finite", j.com.as_slice()));
    }
    if !isometry_finite(&j.placement) || !all_finite(j.axis.iter()) {
        return Err("placement or axis is not finite".into());
    }
    if let Some((lo, hi)) = j.limits {
        if !lo.is_finite() || !hi.is_finite() || lo > hi {
            return Err(format!("limits [{lo}, {hi}] must be finite with lower <= upper"));
        }
    }
    if let Some(t) = j.tau_max {
        if !t.is_finite() || t <= 0.0 {
            return Err(format!("tau_max {t} must be a finite number > 0"));
        }
    }
    if let Some(t) = j.tau_min {
        if j.tau_max.is_none() {
            return Err(format!("tau_min {t} needs a tau_max beside it"));
        }
        if !t.is_finite() || t >= 0.0 {
            return Err(format!(
                "tau_min {t} must be a finite number < 0 (the limit in the negative direction)"
            ));
        }
    }
    Ok(())
}

impl Joint {
    /// The values [`Robot::within_limits`] accepts: the limits widened by a rounding
    /// slack, or everything for a joint without limits.
    pub fn accepted_range(&self) -> (f64, f64) {
        match self.limits {
            Some((lo, hi)) => {
                let slack = LIMIT_SLACK * (hi - lo).abs().max(1.0);
                (lo - slack, hi + slack)
            }
            None => (f64::NEG_INFINITY, f64::INFINITY),
        }
    }

    /// The effort range [lower, upper] (N m or N), where the joint has a tau_max.
    pub fn effort_range(&self) -> Option<(f64, f64)> {
        self.tau_max.map(|hi| (self.tau_min.unwrap_or(-hi), hi))
    }

    /// `tau` as a fraction of the limit on its side: 1 at a limit, above 1 past it.
    pub fn utilisation(&self, tau: f64) -> Option<f64> {
        let (lo, hi) = self.effort_range()?;
        Some(if tau >= 0.0 { tau / hi } else { tau / lo })
    }
}

/// A wrist force/torque sensor (section 6.4.2). A reading is the wrench the end-effector
/// exerts on the sensor, in sensor axes, about the sensor origin: a still end-effector in
/// free air reads its own weight, plus the bias.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensor {
    /// The sensor frame in the last joint's moving frame (the flange).
    pub placement: Isometry3<f64>,
    /// Mass of the end-effector beyond the sensor, kg (already counted in the last
    /// joint's mass, since the arm carries it).
    pub mass: f64,
    /// Its centre of mass, sensor axes, m.
    pub com: Vector3<f64>,
    /// What the sensor reads with nothing on it: task components, sensor axes.
    pub bias: Vec<f64>,
}

/// Checks that `values` holds `expected` entries.
pub(crate) fn check_len(
    robot: &Robot,
    values: &[f64],
    expected: usize,
    what: &'static str,
    per: &'static str,
) -> Result<()> {
    if values.len() != expected {
        return Err(Error::Dimension {
            robot: robot.name.clone(),
            what,
            per,
            expected,
            got: values.len(),
        });
    }
    Ok(())
}

/// Checks a joint vector's length: every public entry point does, so that a short slice is
/// an error rather than a panic or a silently shorter chain.
pub(crate) fn check_q(robot: &Robot, q: &[f64]) -> Result<()> {
    check_len(robot, q, robot.dof(), "joint values", "joints")
}

/// Checks a task-space wrench's length.
pub(crate) fn check_wrench(robot: &Robot, f: &[f64]) -> Result<()> {
    check_len(
        robot,
        f,
        robot.task_space.len(),
        "wrench components",
        "task components",
    )
}

/// Checks a joint-effort vector's length.
pub(crate) fn check_tau(robot: &Robot, tau: &[f64]) -> Result<()> {
    check_len(robot, tau, robot.dof(), "joint efforts", "joints")
}

/// Why gravity loads no joint of a robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GravityBlind {
    /// No link has mass.
    NoMass,
    /// The arm moves in a plane perpendicular to gravity.
    OutOfPlane,
}

/// First and last link of a chain taken from a tree of links.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChainEnds {
    /// The base link.
    pub root: String,
    /// The tool link.
    pub tip: String,
    /// Why that link is the tip: `chosen`, or the rule that picked it.
    pub tip_rule: String,
}

impl Robot {
    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The joints the kinematics runs on, base to tool: the coupling's chain, else `joints`.
    pub fn chain(&self) -> &[Joint] {
        self.coupling.as_ref().map_or(&self.joints, |c| &c.chain)
    }

    /// [`Robot::chain`], to change (a loader adding a link's load).
    pub fn chain_mut(&mut self) -> &mut [Joint] {
        match &mut self.coupling {
            Some(c) => &mut c.chain,
            None => &mut self.joints,
        }
    }

    /// Each chain joint with the coordinate that moves it and how (multiplier 1, offset 0
    /// and its own index for every joint of an uncoupled chain).
    pub fn chain_follows(&self) -> impl Iterator<Item = (&Joint, Follow)> + '_ {
        let own = |coordinate| Follow {
            coordinate,
            multiplier: 1.0,
            offset: 0.0,
        };
        let coupling = self.coupling.as_ref();
        (self.chain().iter().enumerate()).map(move |(i, j)| (j, coupling.map_or(own(i), |c| c.follows[i])))
    }

    /// How many chain joints follow another joint (URDF `<mimic>`) instead of being
    /// coordinates of their own.
    pub fn followers(&self) -> usize {
        self.coupling.as_ref().map_or(0, |c| {
            (c.chain.iter().zip(&c.follows))
                .filter(|(j, f)| self.joints[f.coordinate].name != j.name)
                .count()
        })
    }

    /// True when a full turn of coordinate `i` brings the arm back where it was: a revolute
    /// joint, and any joints that follow it turn by whole multiples of it.
    pub fn periodic(&self, i: usize) -> bool {
        self.joints[i].kind == JointKind::Revolute && self.coupling.as_ref().is_none_or(|c| c.periodic(i))
    }

    /// Mass of every link the joints carry, kg.
    pub fn total_mass(&self) -> f64 {
        let branches = self.coupling.iter().flat_map(|c| &c.branches);
        self.chain().iter().map(|j| j.mass).sum::<f64>() + branches.map(|b| b.joint.mass).sum::<f64>()
    }

    /// Why G is zero at every configuration, if it is: no link has mass, or the arm moves in
    /// a plane that gravity is perpendicular to (a vertical arm described with gravity
    /// along z). A payload still weighs in the first case, not in the second.
    pub fn gravity_blind(&self) -> Option<GravityBlind> {
        if self.gravity.norm() == 0.0 {
            return None;
        }
        if self.moves_in_plane() {
            let g = self.base.rotation.inverse() * self.gravity;
            if g.x.hypot(g.y) <= 1e-12 * g.norm() {
                return Some(GravityBlind::OutOfPlane);
            }
        }
        (self.total_mass() == 0.0).then_some(GravityBlind::NoMass)
    }

    /// True when every joint moves the tool within planes parallel to the base's x-y plane:
    /// base, placements and tool turn about z only, revolute axes are along z and prismatic
    /// axes perpendicular to it.
    pub fn moves_in_plane(&self) -> bool {
        let about_z = |r: &nalgebra::UnitQuaternion<f64>| r.i.abs() < 1e-12 && r.j.abs() < 1e-12;
        self.frames_and_joints(about_z, |j| match j.kind {
            JointKind::Revolute => along_z(&j.axis),
            JointKind::Prismatic => j.axis.z.abs() < 1e-12,
        })
    }

    /// True when `frame` holds for the base's, the tool's and every placement's rotation,
    /// and `joint` for every joint of the chain.
    fn frames_and_joints(
        &self,
        frame: impl Fn(&nalgebra::UnitQuaternion<f64>) -> bool,
        joint: impl Fn(&Joint) -> bool,
    ) -> bool {
        frame(&self.base.rotation)
            && frame(&self.tool.rotation)
            && self
                .chain()
                .iter()
                .all(|j| frame(&j.placement.rotation) && joint(j))
    }

    /// True when every revolute joint turns about the vertical (the world's z axis) in every
    /// configuration, so the tool's only freedom of orientation is its heading: base,
    /// placements and tool keep z along z or turn it over (a SCARA's quill pointing down), and
    /// revolute axes lie along their frame's z.
    pub fn turns_about_z_only(&self) -> bool {
        let keeps_z = |r: &nalgebra::UnitQuaternion<f64>| along_z(&(r * Vector3::z()));
        self.frames_and_joints(keeps_z, |j| j.kind == JointKind::Prismatic || along_z(&j.axis))
    }

    /// True when a pose of the task space fixes the tool's orientation, and with it the
    /// place of every point of the tool: the task space holds every rotation the arm can
    /// make (rz alone for a planar arm or one that turns about z only).
    pub fn orientation_fixed(&self) -> bool {
        let has = |c: Component| self.task_space.index_of(c).is_some();
        let all = has(Component::Rx) && has(Component::Ry) && has(Component::Rz);
        all || (has(Component::Rz) && (self.planar || self.turns_about_z_only()))
    }

    /// Refuses a pose (for `what`, e.g. `--at with a pose`) where the task space leaves the
    /// tool's orientation free: a point off the tool point would then have no one place.
    pub fn check_orientation_fixed(&self, what: &str) -> Result<()> {
        if self.orientation_fixed() {
            return Ok(());
        }
        Err(Error::input(format!(
            "{what}: the task space {} leaves the tool's orientation free, so a point off the tool point has \
             no one place; give joint values (--q, or q columns)",
            self.task_space
        )))
    }

    /// True when the arm is planar: it moves in the base's x-y plane
    /// ([`Robot::moves_in_plane`]) and its task space has only in-plane components (x, y,
    /// rz), so that its orientation is one angle phi. Every loader sets [`Robot::planar`]
    /// from this, whatever convention described the arm.
    ///
    /// ```
    /// let planar = statics::builtin::load("planar-3r")?;
    /// let spatial = statics::builtin::load("puma560")?;
    /// assert!(planar.is_planar() && !spatial.is_planar());
    /// # Ok::<(), statics::Error>(())
    /// ```
    pub fn is_planar(&self) -> bool {
        self.task_space
            .components()
            .iter()
            .all(|c| matches!(c, Component::X | Component::Y | Component::Rz))
            && self.moves_in_plane()
    }

    /// True when every joint of `q` is within its limits (allocation-free, for batches:
    /// [`Robot::outside_limits`] says which are not).
    pub fn within_limits(&self, q: &[f64]) -> bool {
        self.joints.iter().zip(q).all(|(j, &v)| {
            let (lo, hi) = j.accepted_range();
            v >= lo && v <= hi
        })
    }

    /// The joints whose value in `q` (internal units) lies outside their limits, with the
    /// value: index, value, limits.
    pub fn outside_limits(&self, q: &[f64]) -> Vec<(usize, f64, (f64, f64))> {
        self.joints
            .iter()
            .zip(q)
            .enumerate()
            .filter_map(|(i, (j, &v))| {
                let (lo, hi) = j.limits?;
                let slack = LIMIT_SLACK * (hi - lo).abs().max(1.0);
                (v < lo - slack || v > hi + slack).then_some((i, v, (lo, hi)))
            })
            .collect()
    }

    /// Checks what the types cannot: a usable chain with finite, physical numbers.
    /// `source_name` names the description in messages.
    pub fn validate(&self, source_name: &str) -> Result<()> {
        let err = |message: String| Error::Model {
            source_name: source_name.to_string(),
            message,
        };
        if self.joints.is_empty() {
            return Err(err("the robot has no joints".into()));
        }
        // A newline or an escape in a name would forge lines in tables, CSV, SVG and man
        // pages: names are printable text.
        let texts = std::iter::once(("the robot's name", self.name.as_str()))
            .chain(self.description.as_deref().map(|d| ("the description", d)))
            .chain(self.joints.iter().map(|j| ("a joint name", j.name.as_str())))
            .chain(self.chain_ends.iter().flat_map(|c| {
                [
                    ("the root link", c.root.as_str()),
                    ("the tip link", c.tip.as_str()),
                ]
            }));
        for (what, text) in texts {
            if let Some(c) = text.chars().find(|c| c.is_control()) {
                return Err(err(format!(
                    "{what} {text:?} holds a control character (U+{:04X}); names must be printable",
                    u32::from(c)
                )));
            }
        }
        if self.joints.len() > MAX_JOINTS {
            return Err(err(format!(
                "the robot has {} joints; at most {MAX_JOINTS} are supported",
                self.joints.len()
            )));
        }
        if !all_finite(self.gravity.iter()) {
            return Err(err(format!(
                "gravity {:?} is not finite",
                self.gravity.as_slice()
            )));
        }
        if self.moves_in_plane() {
            let off: Vec<&str> = self
                .task_space
                .components()
                .iter()
                .filter(|c| matches!(c, Component::Z | Component::Rx | Component::Ry))
                .map(|c| c.name())
                .collect();
            if !off.is_empty() {
                return Err(err(format!(
                    "task_space {} asks for {}, which this arm cannot act in: all its joints move in the x-y \
                     plane, so its Jacobian rows for z, rx and ry are zero in every configuration; it can act \
                     in x, y and rz",
                    self.task_space,
                    off.join(", ")
                )));
            }
        }
        for (what, iso) in [("base", &self.base), ("tool", &self.tool)] {
            if !isometry_finite(iso) {
                return Err(err(format!("{what} transform is not finite")));
            }
        }
        self.validate_coupling(&err)?;
        for (i, j) in self
            .joints
            .iter()
            .enumerate()
            .chain(self.coupling.iter().flat_map(|c| c.chain.iter().enumerate()))
        {
            let at = format!("joint {} ({})", i + 1, j.name);
            check_joint(j).map_err(|m| err(format!("{at}: {m}")))?;
        }
        Ok(())
    }
}

impl Robot {
    fn validate_coupling(&self, err: &dyn Fn(String) -> Error) -> Result<()> {
        let Some(c) = &self.coupling else {
            return Ok(());
        };
        if c.chain.len() != c.follows.len() || c.chain.len() > MAX_JOINTS {
            return Err(err(format!(
                "the coupled chain has {} joints and {} couplings (at most {MAX_JOINTS})",
                c.chain.len(),
                c.follows.len()
            )));
        }
        for (j, f) in c.chain.iter().zip(&c.follows) {
            if f.coordinate >= self.joints.len()
                || !f.multiplier.is_finite()
                || f.multiplier == 0.0
                || !f.offset.is_finite()
            {
                return Err(err(format!(
                    "joint {} follows coordinate {} with multiplier {} and offset {}: needs one of the {} coordinates, \
                     a finite non-zero multiplier and a finite offset",
                    j.name,
                    f.coordinate + 1,
                    f.multiplier,
                    f.offset,
                    self.joints.len()
                )));
            }
        }
        Ok(())
    }
}

fn all_finite<'a>(mut it: impl Iterator<Item = &'a f64>) -> bool {
    it.all(|v| v.is_finite())
}

fn isometry_finite(iso: &Isometry3<f64>) -> bool {
    all_finite(iso.translation.vector.iter()) && all_finite(iso.rotation.coords.iter())
}

/// True when the unit vector `v` lies along z (either way).
fn along_z(v: &Vector3<f64>) -> bool {
    (v.z.abs() - 1.0).abs() < 1e-12
}

/// A unit axis from a direction, refusing one too short to normalise.
pub fn unit_axis(v: Vector3<f64>) -> Option<Unit<Vector3<f64>>> {
    if !all_finite(v.iter()) {
        return None;
    }
    // Scaled by its largest component first, so that 1e200 1e200 0 does not overflow.
    let m = v.amax();
    if m == 0.0 {
        return None;
    }
    let scaled = v / m;
    if scaled.norm() * m < 1e-9 {
        return None;
    }
    Some(Unit::new_normalize(scaled))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_and_non_finite_axes_are_refused() {
        assert!(unit_axis(Vector3::zeros()).is_none());
        assert!(unit_axis(Vector3::new(0.0, f64::NAN, 1.0)).is_none());
        let a = unit_axis(Vector3::new(0.0, 0.0, 2.0)).unwrap();
        assert_eq!(a.into_inner(), Vector3::z());
        // Huge components normalise without overflow; tiny ones are too short to mean a
        // direction.
        let h = unit_axis(Vector3::new(1e200, 1e200, 0.0)).unwrap();
        assert!((h.x - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15 && (h.y - h.x).abs() < 1e-15);
        assert!(unit_axis(Vector3::new(1e-200, 1e-200, 0.0)).is_none());
    }
}

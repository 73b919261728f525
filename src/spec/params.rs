//! The parameters of a spec entry, named as the command's flags, and which of them each
//! command takes.

use serde::Deserialize;
use std::collections::BTreeMap;

/// The parameters of any command, named as its flags (`seed_q` for `--seed-q`); which of
/// them a command takes is checked by [`super::Entry::command`].
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    /// Joint values (degrees unless `rad`; metres for prismatic joints).
    #[serde(default)]
    pub q: Option<Vec<f64>>,
    /// A tool pose by component (`x`, `phi`, `roll`, ...).
    #[serde(default)]
    pub pose: Option<BTreeMap<String, f64>>,
    /// Measured joint efforts.
    #[serde(default)]
    pub tau: Option<Vec<f64>>,
    /// The wrench the tool exerts, by component (`fx`, `mz`, ...).
    #[serde(default)]
    pub force: Option<BTreeMap<String, f64>>,
    /// `world` or `tool`.
    #[serde(default)]
    pub frame: Option<String>,
    /// A mass held at the tool, kg.
    #[serde(default)]
    pub payload: Option<f64>,
    /// The payload's centre of mass off the tool point, tool axes (m), as `--payload-com`.
    #[serde(default)]
    pub payload_com: Option<Vec<f64>>,
    /// The point of the tool where the wrench acts (tool axes, m), as `--at`; for
    /// `stiffness`, the matrices' reference point.
    #[serde(default)]
    pub at: Option<Vec<f64>>,
    /// Leave gravity out.
    #[serde(default)]
    pub no_gravity: Option<bool>,
    /// Use the pseudo-inverse where J^T is not square or is singular.
    #[serde(default)]
    pub pinv: Option<bool>,
    /// `up` or `down`, for poses of planar arms.
    #[serde(default)]
    pub elbow: Option<String>,
    /// Where the numerical inverse kinematics starts.
    #[serde(default)]
    pub seed_q: Option<Vec<f64>>,
    /// Angles in radians.
    #[serde(default)]
    pub rad: Option<bool>,
    /// Effort limits (and, in sweeps, unsolvable points) are errors.
    #[serde(default)]
    pub strict: Option<bool>,
    /// The direction of a capacity query, by wrench component.
    #[serde(default)]
    pub direction: Option<BTreeMap<String, f64>>,
    /// Sweep: one name with [start, stop, step] (or [start, stop] with `points`).
    #[serde(default)]
    pub vary: Option<BTreeMap<String, Vec<f64>>>,
    /// Evenly spaced sweep points, instead of a step.
    #[serde(default)]
    pub points: Option<u64>,
    /// Adds the capacity along this direction to a sweep's rows.
    #[serde(default)]
    pub capacity: Option<BTreeMap<String, f64>>,
    /// Also give the motor currents of the torques.
    #[serde(default)]
    pub currents: Option<bool>,
    /// Measured motor currents (A), instead of `tau`.
    #[serde(default)]
    pub current: Option<Vec<f64>>,
    /// Measurement error of each effort (N m or N).
    #[serde(default)]
    pub tau_error: Option<Vec<f64>>,
    /// A force/torque sensor's reading, by wrench component (sensor axes).
    #[serde(default)]
    pub reading: Option<BTreeMap<String, f64>>,
    /// A tool load file of `bodies:` (relative to the spec), instead of `payload`.
    #[serde(default)]
    pub load: Option<String>,
    /// A polytope's 2 or 3 wrench components (`[fx, fy]`), as `--components`.
    #[serde(default)]
    pub components: Option<Vec<String>>,
    /// Insertion: the peg's diameter d, m.
    #[serde(default)]
    pub peg_diameter: Option<f64>,
    /// Insertion: the hole's diameter D, m.
    #[serde(default)]
    pub hole_diameter: Option<f64>,
    /// Insertion: the Coulomb friction coefficient at the contacts.
    #[serde(default)]
    pub friction: Option<f64>,
    /// Insertion: a tilt, deg.
    #[serde(default)]
    pub tilt: Option<f64>,
    /// Insertion: a depth of the peg tip below the mouth, m.
    #[serde(default)]
    pub depth: Option<f64>,
    /// Insertion, with `depth`: the lateral force on the peg, N.
    #[serde(default)]
    pub lateral_force: Option<f64>,
    /// Insertion, with `depth`: the force pushing the peg in, N.
    #[serde(default)]
    pub insertion_force: Option<f64>,
    /// Insertion, with `depth`: the moment about the peg tip, N m.
    #[serde(default)]
    pub moment: Option<f64>,
    /// Insertion: the unloaded peg tip's offset toward the wall, m.
    #[serde(default)]
    pub initial_offset: Option<f64>,
    /// Insertion: the unloaded peg's tilt, deg.
    #[serde(default)]
    pub initial_tilt: Option<f64>,
    /// Insertion: the support's lateral stiffness, N/m.
    #[serde(default)]
    pub lateral_stiffness: Option<f64>,
    /// Insertion: the support's angular stiffness, N m/rad.
    #[serde(default)]
    pub angular_stiffness: Option<f64>,
    /// Insertion: the compliance centre's height above the peg tip, m.
    #[serde(default)]
    pub support_distance: Option<f64>,
    /// Insertion: the chamfer's width, m.
    #[serde(default)]
    pub chamfer: Option<f64>,
    /// Insertion: the depths to insert over, `[from, to]` in m.
    #[serde(default)]
    pub depths: Option<Vec<f64>>,
    /// Sensor calibration: the CSV of readings in free air (relative to the spec).
    #[serde(default)]
    pub measurements: Option<String>,
}

/// The parameters each command takes (its flags, `seed_q` for `--seed-q`).
pub fn allowed(command: &str) -> &'static [&'static str] {
    match command {
        "torques" => TORQUES,
        "wrench" => WRENCH,
        "estimate-mass" => ESTIMATE_MASS,
        "jacobian" | "ellipsoid" => JACOBIAN,
        "stiffness" => STIFFNESS,
        "sensor" => SENSOR,
        "fk" => FK,
        "ik" => IK,
        "sweep" => SWEEP,
        "capacity" => CAPACITY,
        "polytope" => POLYTOPE,
        "insertion" => INSERTION,
        "sensor-calibrate" => SENSOR_CALIBRATE,
        _ => &[],
    }
}

const TORQUES: &[&str] = &[
    "q",
    "pose",
    "elbow",
    "seed_q",
    "rad",
    "force",
    "frame",
    "payload",
    "payload_com",
    "load",
    "at",
    "no_gravity",
    "strict",
    "currents",
];
const WRENCH: &[&str] = &[
    "q",
    "pose",
    "elbow",
    "seed_q",
    "rad",
    "tau",
    "current",
    "tau_error",
    "frame",
    "no_gravity",
    "pinv",
    "at",
];
const ESTIMATE_MASS: &[&str] = &[
    "q",
    "pose",
    "elbow",
    "rad",
    "tau",
    "current",
    "tau_error",
    "pinv",
    "at",
];
const JACOBIAN: &[&str] = &["q", "pose", "elbow", "seed_q", "rad", "frame"];
const STIFFNESS: &[&str] = &["q", "pose", "elbow", "seed_q", "rad", "frame", "force", "at"];
const SENSOR: &[&str] = &["q", "pose", "elbow", "seed_q", "rad", "frame", "reading"];
const FK: &[&str] = &["q", "pose", "elbow", "seed_q", "rad"];
const IK: &[&str] = &["pose", "elbow", "seed_q", "rad"];
const SWEEP: &[&str] = &[
    "vary",
    "points",
    "q",
    "pose",
    "elbow",
    "seed_q",
    "rad",
    "force",
    "frame",
    "payload",
    "payload_com",
    "load",
    "at",
    "no_gravity",
    "strict",
    "capacity",
];
const CAPACITY: &[&str] = &[
    "q",
    "pose",
    "elbow",
    "seed_q",
    "rad",
    "direction",
    "frame",
    "payload",
    "payload_com",
    "load",
    "at",
];
const POLYTOPE: &[&str] = &[
    "q",
    "pose",
    "elbow",
    "seed_q",
    "rad",
    "components",
    "frame",
    "payload",
    "payload_com",
    "load",
    "at",
    "no_gravity",
    "strict",
];
const INSERTION: &[&str] = &[
    "peg_diameter",
    "hole_diameter",
    "friction",
    "tilt",
    "depth",
    "lateral_force",
    "insertion_force",
    "moment",
    "initial_offset",
    "initial_tilt",
    "lateral_stiffness",
    "angular_stiffness",
    "support_distance",
    "chamfer",
    "depths",
    "points",
    "q",
    "rad",
    "strict",
];
const SENSOR_CALIBRATE: &[&str] = &["measurements", "rad"];

impl Params {
    /// The names of the parameters that are set.
    pub fn given(&self) -> Vec<&'static str> {
        let set = [
            ("q", self.q.is_some()),
            ("pose", self.pose.is_some()),
            ("tau", self.tau.is_some()),
            ("force", self.force.is_some()),
            ("frame", self.frame.is_some()),
            ("payload", self.payload.is_some()),
            ("payload_com", self.payload_com.is_some()),
            ("at", self.at.is_some()),
            ("no_gravity", self.no_gravity.is_some()),
            ("pinv", self.pinv.is_some()),
            ("elbow", self.elbow.is_some()),
            ("seed_q", self.seed_q.is_some()),
            ("rad", self.rad.is_some()),
            ("strict", self.strict.is_some()),
            ("direction", self.direction.is_some()),
            ("vary", self.vary.is_some()),
            ("points", self.points.is_some()),
            ("capacity", self.capacity.is_some()),
            ("currents", self.currents.is_some()),
            ("current", self.current.is_some()),
            ("tau_error", self.tau_error.is_some()),
            ("reading", self.reading.is_some()),
            ("components", self.components.is_some()),
            ("load", self.load.is_some()),
            ("peg_diameter", self.peg_diameter.is_some()),
            ("hole_diameter", self.hole_diameter.is_some()),
            ("friction", self.friction.is_some()),
            ("tilt", self.tilt.is_some()),
            ("depth", self.depth.is_some()),
            ("lateral_force", self.lateral_force.is_some()),
            ("insertion_force", self.insertion_force.is_some()),
            ("moment", self.moment.is_some()),
            ("initial_offset", self.initial_offset.is_some()),
            ("initial_tilt", self.initial_tilt.is_some()),
            ("lateral_stiffness", self.lateral_stiffness.is_some()),
            ("angular_stiffness", self.angular_stiffness.is_some()),
            ("support_distance", self.support_distance.is_some()),
            ("chamfer", self.chamfer.is_some()),
            ("depths", self.depths.is_some()),
            ("measurements", self.measurements.is_some()),
        ];
        set.into_iter().filter(|(_, on)| *on).map(|(n, _)| n).collect()
    }
}

//! Sweeps: the torques across a range of one pose component (inverse kinematics at every
//! point, each seeded from the last) or of one joint's values. Points are evaluated in
//! chunks on every core, formatted into rows on the worker threads, and delivered in order;
//! a stop flag ends the run within a point.
//!
//! ```
//! use statics::input::range::SweepRange;
//! use statics::report::{Format, RowFormat};
//! use statics::sweep::{Sweep, Swept};
//! use statics::{builtin, AngleUnit, Frame, Load};
//! use std::sync::atomic::AtomicBool;
//!
//! // Joint 2 of the vertical 2R arm from 0 to 90 degrees, joint 1 at 0, gravity only.
//! let robot = builtin::load("vertical-2r")?;
//! let sweep = Sweep {
//!     robot: &robot,
//!     range: SweepRange::parse("q2=0:90:45", None)?,
//!     swept: Swept::joint(&robot, 1, vec![0.0, 0.0], AngleUnit::Degrees)?,
//!     wrench: vec![0.0, 0.0],
//!     frame: Frame::World,
//!     load: Load::gravity(),
//!     unit: AngleUnit::Degrees,
//!     capacity: None,
//!     polytope: None,
//!     on_failure: Default::default(),
//! };
//! let format = RowFormat::new(Format::Csv, sweep.columns(), 4);
//! let mut csv = Vec::new();
//! let summary = sweep.run(&format, 0, &AtomicBool::new(false), |block| {
//!     csv.extend_from_slice(&block.bytes);
//!     Ok(())
//! })?;
//! assert_eq!(summary.tally.written, 3);
//! assert_eq!(String::from_utf8_lossy(&csv).lines().count(), 3);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod closed_form;
mod pilot;
mod point;
mod tally;

pub use tally::{tidy, Tally};

use self::point::PointEvaluator;
use crate::algo::ik::IkOptions;
use crate::algo::torques::Load;
use crate::error::Result;
use crate::input::pose::{PoseComp, PoseTemplate};
use crate::input::range::SweepRange;
use crate::model::{Frame, JointKind, Robot};
use crate::output::plot::Plot;
use crate::output::table::fixed;
use crate::output::RowFormat;
use crate::query::AngleUnit;
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;

/// What varies along the sweep.
#[derive(Debug, Clone)]
pub enum Swept {
    /// One joint; the others stay at the given values.
    Joint {
        /// The swept joint (0-based).
        index: usize,
        /// Every joint's value as the caller gave it (the swept one's is ignored).
        shown: Vec<f64>,
        /// The same in internal units.
        internal: Vec<f64>,
    },
    /// One pose component; the rest of the pose stays fixed.
    Pose {
        /// The swept component.
        comp: PoseComp,
        /// The other components.
        template: PoseTemplate,
        /// The solver's options (its seed starts the first point).
        ik: IkOptions,
    },
}

impl Swept {
    /// A sweep of joint `index` (0-based), the others at `values` (in `unit`).
    pub fn joint(robot: &Robot, index: usize, values: Vec<f64>, unit: AngleUnit) -> Result<Swept> {
        crate::algo::torques::check_q(robot, &values)?;
        if index >= robot.dof() {
            return Err(crate::Error::input(format!(
                "{} has joints q1..q{}, not q{}",
                robot.name,
                robot.dof(),
                index + 1
            )));
        }
        Ok(Swept::Joint {
            index,
            internal: unit.to_internal(robot, &values),
            shown: values,
        })
    }
}

/// Whether a point that cannot be computed is skipped or ends the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OnFailure {
    /// Skip it (and count it); effort limits only warn.
    #[default]
    Skip,
    /// End the run there, and also at the first point past a joint's `tau_max`.
    Stop,
}

/// A sweep, ready to run.
#[derive(Debug, Clone)]
pub struct Sweep<'a> {
    /// The robot.
    pub robot: &'a Robot,
    /// The swept variable's name and values.
    pub range: SweepRange,
    /// What varies.
    pub swept: Swept,
    /// The wrench the tool exerts, task components.
    pub wrench: Vec<f64>,
    /// The axes of `wrench`.
    pub frame: Frame,
    /// Gravity and payload.
    pub load: Load,
    /// The unit of joint values and angles in the rows.
    pub unit: AngleUnit,
    /// Adds the force capacity along this direction (task components) as columns.
    pub capacity: Option<Vec<f64>>,
    /// Adds the force polytope of these components (2 or 3) as columns: its inscribed
    /// radius (empty where gravity alone takes a joint past its limit) and area or volume.
    pub polytope: Option<Vec<crate::model::Component>>,
    /// Skip or stop at a point that fails.
    pub on_failure: OnFailure,
}

/// A plotted point (its index, x and joint efforts) or a break in the lines.
#[derive(Debug, Clone)]
pub enum Sample {
    /// A computed point.
    Point(u64, f64, Vec<f64>),
    /// A skipped point.
    Gap,
}

/// Consecutive rows, formatted, handed to the caller in order.
#[derive(Debug, Default)]
pub struct Block {
    /// The formatted rows.
    pub bytes: Vec<u8>,
    /// How many rows `bytes` holds.
    pub rows: u64,
    /// Points kept for a plot.
    pub samples: Vec<Sample>,
    /// Points of the sweep handled so far, this block included.
    pub done: u64,
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum End {
    /// Every point was handled.
    Complete,
    /// [`OnFailure::Stop`]: the first failure, in words.
    Failed(String),
    /// The stop flag was raised.
    Interrupted,
}

/// What a run came to.
#[derive(Debug, Clone)]
pub struct Summary {
    /// Counts over the points handled.
    pub tally: Tally,
    /// How it ended.
    pub end: End,
}

/// Points per chunk: large enough to keep threads busy, small enough to bound memory.
const CHUNK: u64 = 8192;

/// Chunks being computed or waiting to be delivered, per worker thread.
const IN_FLIGHT_PER_THREAD: usize = 3;

/// Points per chunk of a numerical-IK sweep, whose points cost far more: smaller chunks
/// share the work evenly between threads (each chunk starts from a pilot's seed).
const IK_CHUNK: u64 = 2048;

impl Sweep<'_> {
    /// The row's column names: the swept variable, `q1..qn`, `tau1..taun`, `g1..gn`,
    /// `utilK` for the joints with a limit, and `capacity`, `limiting_joint` and
    /// `inscribed_radius`, `area` or `volume` when asked for.
    pub fn columns(&self) -> Vec<String> {
        let n = self.robot.dof();
        // A joint sweep's variable is also one of the q columns; a distinct name keeps JSON
        // keys unique.
        let mut names = vec![match self.swept {
            Swept::Joint { .. } => format!("swept_{}", self.range.name),
            Swept::Pose { .. } => self.range.name.clone(),
        }];
        names.extend((1..=n).map(|i| format!("q{i}")));
        names.extend((1..=n).map(|i| format!("tau{i}")));
        names.extend((1..=n).map(|i| format!("g{i}")));
        names.extend(self.limited().iter().map(|i| format!("util{}", i + 1)));
        if self.capacity.is_some() {
            names.push("capacity".into());
            names.push("limiting_joint".into());
        }
        if let Some(comps) = &self.polytope {
            names.push("inscribed_radius".into());
            names.push(if comps.len() == 2 { "area" } else { "volume" }.into());
        }
        names
    }

    /// The joints with a `tau_max`, in column order.
    fn limited(&self) -> Vec<usize> {
        (0..self.robot.dof())
            .filter(|i| self.robot.joints[*i].tau_max.is_some())
            .collect()
    }

    /// The unit of the swept variable.
    pub fn unit_of_swept(&self) -> &'static str {
        match &self.swept {
            Swept::Joint { index, .. } => self.unit.joint_symbol(self.robot.joints[*index].kind),
            Swept::Pose {
                comp: PoseComp::X | PoseComp::Y | PoseComp::Z,
                ..
            } => "m",
            Swept::Pose { .. } => self.unit.angle_symbol(),
        }
    }

    /// An empty plot of the joint efforts against the swept variable, titled with the load.
    pub fn plot(&self) -> Plot {
        let robot = self.robot;
        let wrench: Vec<String> = robot
            .task_space
            .components()
            .iter()
            .zip(&self.wrench)
            .filter(|(_, v)| **v != 0.0)
            .map(|(c, v)| format!("{} = {} {}", c.wrench_name(), fixed(*v, 2), c.wrench_unit()))
            .collect();
        let force = if wrench.is_empty() {
            "no wrench".to_string()
        } else {
            wrench.join(", ")
        };
        let revolute = robot
            .joints
            .iter()
            .filter(|j| j.kind == JointKind::Revolute)
            .count();
        let effort = match revolute {
            0 => "joint force (N)",
            r if r == robot.dof() => "joint torque (N m)",
            _ => "joint torque (N m) or force (N)",
        };
        use crate::model::GravityBlind;
        let gravity = match (self.load.gravity, self.load.payload > 0.0, robot.gravity_blind()) {
            (crate::Gravity::Off, ..) => "gravity off".to_string(),
            (crate::Gravity::On, _, Some(GravityBlind::OutOfPlane)) => {
                "G = 0 (gravity out of the plane)".to_string()
            }
            (crate::Gravity::On, false, Some(GravityBlind::NoMass)) => "G = 0 (no link has mass)".to_string(),
            (crate::Gravity::On, false, None) => "gravity on, no payload".to_string(),
            (crate::Gravity::On, true, _) if self.load.payload_com != [0.0; 3] => format!(
                "gravity on, payload {} kg at ({}) m off the tool",
                fixed(self.load.payload, 2),
                self.load.payload_com.map(|v| fixed(v, 3)).join(", ")
            ),
            (crate::Gravity::On, true, _) => {
                format!("gravity on, payload {} kg", fixed(self.load.payload, 2))
            }
        };
        Plot::new(
            format!(
                "{}: joint efforts, {force} ({} frame), {gravity}",
                robot.name, self.frame
            ),
            format!("{} ({})", self.range.name, self.unit_of_swept()),
            effort.to_string(),
            robot
                .joints
                .iter()
                .enumerate()
                .map(|(i, j)| format!("tau{} ({})", i + 1, j.name))
                .collect(),
            self.range.count,
        )
    }

    /// The plot's limit lines: (series, tau_min, tau_max) for each joint with a limit.
    pub fn limit_lines(&self) -> Vec<(usize, f64, f64)> {
        self.limited()
            .into_iter()
            .filter_map(|i| self.robot.joints[i].effort_range().map(|(lo, hi)| (i, lo, hi)))
            .collect()
    }

    /// True when each point's inverse kinematics starts from the point before (numerical
    /// IK): each chunk then starts from a seed that a pilot walk along the path found (see
    /// the `pilot` module), so that the chunks run in parallel on one branch.
    pub fn sequential(&self) -> bool {
        matches!(self.swept, Swept::Pose { .. })
            && !crate::algo::ik::IkWorkspace::new(self.robot).closed_form()
    }

    /// Checks every length against the robot, once, so that the points need not.
    pub fn check(&self) -> Result<()> {
        let robot = self.robot;
        crate::algo::torques::check_wrench(robot, &self.wrench)?;
        if let Some(d) = &self.capacity {
            crate::algo::torques::check_wrench(robot, d)?;
        }
        match &self.swept {
            Swept::Joint {
                index,
                shown,
                internal,
            } => {
                crate::algo::torques::check_q(robot, shown)?;
                crate::algo::torques::check_q(robot, internal)?;
                if *index >= robot.dof() {
                    return Err(crate::Error::input(format!(
                        "{} has joints q1..q{}, not q{}",
                        robot.name,
                        robot.dof(),
                        index + 1
                    )));
                }
            }
            Swept::Pose { ik, .. } => {
                if let Some(seed) = &ik.seed {
                    crate::algo::torques::check_q(robot, seed)?;
                }
            }
        }
        Ok(())
    }

    /// Runs the sweep: rows formatted with `format` (and every `plot_stride`-th point kept
    /// for a plot; 0 keeps none) are handed to `deliver` in order. Returns early when
    /// `stop` is raised or, with [`OnFailure::Stop`], at the first failure; an error from
    /// `deliver` ends the run with that error. Lengths are checked first ([`Sweep::check`]).
    pub fn run(
        &self,
        format: &RowFormat,
        plot_stride: u64,
        stop: &AtomicBool,
        mut deliver: impl FnMut(&mut Block) -> Result<()>,
    ) -> Result<Summary> {
        self.check()?;
        let n = self.robot.dof();
        let plan = point::Plan::new(self, plot_stride);
        let count = self.range.count;
        let sequential = self.sequential();
        let len = if sequential { IK_CHUNK } else { CHUNK };
        let seeds = match sequential {
            true => pilot::chunk_seeds(self, len, stop),
            false => Vec::new(),
        };
        let chunks = count.div_ceil(len);
        // Chunks being computed or waiting to be delivered: each its own evaluator and
        // buffer, reused, so memory does not grow with the sweep.
        let in_flight = IN_FLIGHT_PER_THREAD * rayon::current_num_threads().max(1);
        let mut free: Vec<point::Chunk> = (0..in_flight.min(chunks as usize))
            .map(|_| point::Chunk::new(PointEvaluator::new(&plan), n))
            .collect();
        let mut total = Tally::new(n);
        let plan = &plan;
        let summary = rayon::in_place_scope(|scope| -> Result<Summary> {
            let (to_caller, done) = mpsc::channel::<(u64, point::Chunk)>();
            let mut waiting = BTreeMap::new();
            let (mut started, mut delivered) = (0u64, 0u64);
            let mut end = End::Complete;
            while delivered < started || (started < chunks && matches!(end, End::Complete)) {
                while started < chunks && matches!(end, End::Complete) {
                    let Some(mut c) = free.pop() else {
                        break;
                    };
                    c.start = started * len;
                    c.end = ((started + 1) * len).min(count);
                    if sequential {
                        let seed = seeds.get(started as usize).cloned().flatten();
                        c.continue_from(seed.as_deref());
                    }
                    let (to_caller, k) = (to_caller.clone(), started);
                    scope.spawn(move |_| {
                        c.run(plan, format, stop);
                        let _ = to_caller.send((k, c));
                    });
                    started += 1;
                }
                let Some((k, c)) = crate::pool::recv_helping(&done) else {
                    break;
                };
                waiting.insert(k, c);
                while let Some(mut c) = waiting.remove(&delivered) {
                    delivered += 1;
                    if matches!(end, End::Complete) {
                        c.block.done = c.end;
                        deliver(&mut c.block)?;
                        if let Some(why) = c.tally.stop.take() {
                            end = End::Failed(why);
                        }
                        total.merge(&mut c.tally);
                        if stop.load(Ordering::Relaxed) && matches!(end, End::Complete) {
                            end = End::Interrupted;
                        }
                    }
                    c.block.bytes.clear();
                    c.block.samples.clear();
                    c.block.rows = 0;
                    c.tally = Tally::new(n);
                    free.push(c);
                }
            }
            if stop.load(Ordering::Relaxed) && matches!(end, End::Complete) && delivered < chunks {
                end = End::Interrupted;
            }
            Ok(Summary {
                tally: std::mem::replace(&mut total, Tally::new(n)),
                end,
            })
        })?;
        Ok(summary)
    }
}

impl Summary {
    /// Sentences about skipped points and effort limits, for stderr.
    pub fn warnings(&self, sweep: &Sweep) -> Vec<String> {
        let t = &self.tally;
        let name = &sweep.range.name;
        let mut out = Vec::new();
        if let Some((first, reason)) = &t.first_skip {
            out.push(format!(
                "{} of {} points skipped (first at {name} = {}, last at {name} = {}): {reason}",
                t.skipped,
                sweep.range.count,
                tidy(*first),
                tidy(t.last_skip)
            ));
        }
        for (j, (count, first)) in t.over.iter().enumerate() {
            if *count > 0 {
                out.push(format!(
                    "joint {} ({}) exceeds its tau_max at {count} of {} points (first at {name} = {})",
                    j + 1,
                    sweep.robot.joints[j].name,
                    t.written,
                    tidy(*first)
                ));
            }
        }
        out
    }
}

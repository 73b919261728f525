//! `tau = J^T F + G(q)` for many configurations at once: the batched kernel behind
//! `torques --input`, the evaluator's torques and the Python module's batches.
//!
//! The general path ([`crate::algo::torques`]) composes quaternions joint by joint for one
//! configuration and calls the platform's sine per joint. This kernel answers
//! [`WIDTH`] configurations side by side in SIMD lanes, with rotation matrices and a
//! sine and cosine of its own, and forms each effort from the joint's axis and origin
//! without a Jacobian: for a revolute joint with world axis `z` through `o`,
//! `tau = z . (m + (p - o) x f) - z . ((S - M o) x g)` where `(f, m)` is the wrench at the
//! tool point `p`, `M` the mass the joint carries and `S` its first moment; for a
//! prismatic joint `tau = z . f - M z . g`.
//!
//! Each joint's axis is turned onto z once, when the kernel is built (its placement and
//! the next one absorb the turn), so every motion is a rotation about z or a shift along
//! it. Coupled chains ([`crate::model::Coupling`]) take the general path.

mod lanes;
#[cfg(test)]
mod tests;

pub use lanes::WIDTH;
use lanes::{add3, apply, apply3, compose, cross3, dot3, scale3, sin_cos, sin_cos_far, sub3, M3, V, V3};

use super::torques::{Gravity, Load};
use crate::error::{Error, Result};
use crate::model::{Frame, JointKind, Robot};
use nalgebra::{Isometry3, Rotation3, Unit, UnitQuaternion, Vector3};

/// A constant turn, by columns.
#[derive(Debug, Clone, Copy)]
enum Turn {
    None,
    /// Each column is +-1 times one axis (a right-angle turn): column `c` of the product is
    /// column `axis` of the frame before, negated where `flip`.
    Axes([(usize, bool); 3]),
    General([[f64; 3]; 3]),
}

/// A constant shift.
#[derive(Debug, Clone, Copy)]
enum Shift {
    None,
    /// Along one axis only (most links of most descriptions).
    Axis(usize, f64),
    General([f64; 3]),
}

/// A turn and a shift: `x -> turn x + shift`.
#[derive(Debug, Clone, Copy)]
struct Rigid {
    turn: Turn,
    shift: Shift,
}

/// Entries within this of 0 or +-1 are taken as exact: rounding leaves them where a
/// description turns by a right angle (cos 90 deg is 6e-17). The turn moves by less than a
/// rounding error, and composing with it takes no multiplication.
const SNAP: f64 = 1e-15;

impl Rigid {
    fn of(t: &Isometry3<f64>) -> Rigid {
        let m = t.rotation.to_rotation_matrix().into_inner();
        let columns: [[f64; 3]; 3] = std::array::from_fn(|c| [m[(0, c)], m[(1, c)], m[(2, c)]]);
        // The one entry of +-1 in each column, the others 0, if that is what it is.
        let axes: Option<Vec<(usize, bool)>> = columns
            .iter()
            .map(|col| {
                let unit = col.iter().position(|x| (x.abs() - 1.0).abs() <= SNAP)?;
                let rest_zero = col.iter().enumerate().all(|(k, x)| k == unit || x.abs() <= SNAP);
                rest_zero.then_some((unit, col[unit] < 0.0))
            })
            .collect();
        let turn = match axes {
            Some(a) if a == [(0, false), (1, false), (2, false)] => Turn::None,
            Some(a) => Turn::Axes([a[0], a[1], a[2]]),
            None => Turn::General(columns),
        };
        let v = t.translation.vector;
        let shift = match [v.x, v.y, v.z] {
            [0.0, 0.0, 0.0] => Shift::None,
            [x, 0.0, 0.0] => Shift::Axis(0, x),
            [0.0, y, 0.0] => Shift::Axis(1, y),
            [0.0, 0.0, z] => Shift::Axis(2, z),
            v => Shift::General(v),
        };
        Rigid { turn, shift }
    }

    /// The world frame after this one, from the world frame `(r, p)` before it.
    #[inline(always)]
    fn after(&self, r: &mut M3, p: &mut V3) {
        match self.shift {
            Shift::None => {}
            Shift::Axis(axis, v) => {
                let col = match axis {
                    0 => r[0],
                    1 => r[1],
                    _ => r[2],
                };
                *p = add3(p, &scale3(&col, V::splat(v)));
            }
            Shift::General(v) => *p = add3(p, &apply(r, &v)),
        }
        match &self.turn {
            Turn::None => {}
            Turn::Axes(axes) => {
                let [x, y, z] = *r;
                for (c, &(axis, flip)) in axes.iter().enumerate() {
                    // A match, not an index, so that the columns can stay in registers.
                    let col = match axis {
                        0 => x,
                        1 => y,
                        _ => z,
                    };
                    r[c] = if flip { [-col[0], -col[1], -col[2]] } else { col };
                }
            }
            Turn::General(turn) => *r = compose(r, turn),
        }
    }
}

/// One joint of the chain, its motion about or along the z axis of its own frame.
#[derive(Debug, Clone)]
struct Link {
    kind: JointKind,
    /// From the previous joint's frame (its axis turned onto z) to this one's.
    placement: Rigid,
    mass: f64,
    /// Centre of mass in this joint's moving frame (axis on z).
    com: [f64; 3],
    /// The mass of this link and every one after it.
    carried: f64,
}

/// The chain of a robot without coupled joints, prepared for batches.
#[derive(Debug, Clone)]
pub struct TorqueKernel {
    links: Vec<Link>,
    /// The world frame of the chain's root, by columns, and its origin, in every lane.
    base: (M3, V3),
    tool: Rigid,
    gravity: [f64; 3],
    /// Gravity along world z only, as it usually is: G then needs only x and y of each
    /// first moment and origin.
    vertical: bool,
    massless: bool,
    /// The processor runs AVX2, so the lanes go through the loop compiled for it.
    avx2: bool,
    /// The wrench row (0..6: fx fy fz mx my mz) of each task component.
    rows: Vec<usize>,
}

/// Scratch for one thread: each joint's world axis and origin and its link's first moment.
#[derive(Debug, Clone)]
pub struct KernelScratch {
    /// Each joint's (sin q, cos q), or (q, q) for a prismatic one.
    trig: Vec<(V, V)>,
    /// Each joint's (tau, G).
    efforts: Vec<(V, V)>,
    axes: Vec<V3>,
    origins: Vec<V3>,
    moments: Vec<V3>,
}

/// One call's rows, for the build-specific copies of the loop.
struct Rows<'a> {
    q: &'a [f64],
    wrenches: Wrenches<'a>,
    how: (Frame, Load),
    tau: &'a mut [f64],
    gravity: Option<&'a mut [f64]>,
}

/// The wrenches of a batch: none, one for every configuration, or one per configuration,
/// each with a number per task component.
#[derive(Debug, Clone, Copy)]
pub enum Wrenches<'a> {
    /// No wrench: `tau = G(q)`.
    None,
    /// The same wrench for every row.
    One(&'a [f64]),
    /// Row after row, one wrench per configuration.
    PerRow(&'a [f64]),
}

/// Whether the processor runs AVX2 (never, off x86-64).
fn avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("avx2");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// A rotation taking z onto `axis`.
fn z_onto(axis: &Unit<Vector3<f64>>) -> Isometry3<f64> {
    let z = Vector3::z();
    let turn = if axis.into_inner() == z {
        UnitQuaternion::identity()
    } else {
        Rotation3::rotation_between(&z, axis)
            .map(|r| UnitQuaternion::from_rotation_matrix(&r))
            .unwrap_or_else(|| UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI))
    };
    Isometry3::from_parts(nalgebra::Translation3::identity(), turn)
}

impl TorqueKernel {
    /// The kernel for `robot`, or `None` for a chain with coupled joints.
    pub fn new(robot: &Robot) -> Option<TorqueKernel> {
        if robot.coupling.is_some() {
            return None;
        }
        let mut before = Isometry3::identity();
        let mut carried: f64 = robot.joints.iter().map(|j| j.mass).sum();
        let mut links = Vec::with_capacity(robot.joints.len());
        for j in &robot.joints {
            let onto = z_onto(&j.axis);
            let com = onto.inverse_transform_vector(&j.com);
            links.push(Link {
                kind: j.kind,
                placement: Rigid::of(&(before.inverse() * j.placement * onto)),
                mass: j.mass,
                com: [com.x, com.y, com.z],
                carried,
            });
            carried -= j.mass;
            before = onto;
        }
        let g = robot.gravity;
        Some(TorqueKernel {
            massless: robot.joints.iter().all(|j| j.mass == 0.0),
            links,
            base: {
                let m = robot.base.rotation.to_rotation_matrix().into_inner();
                let v = robot.base.translation.vector;
                (
                    std::array::from_fn(|c| std::array::from_fn(|r| V::splat(m[(r, c)]))),
                    [V::splat(v.x), V::splat(v.y), V::splat(v.z)],
                )
            },
            tool: Rigid::of(&(before.inverse() * robot.tool)),
            gravity: [g.x, g.y, g.z],
            vertical: g.x == 0.0 && g.y == 0.0,
            avx2: avx2(),
            rows: robot.task_space.components().iter().map(|c| c.row()).collect(),
        })
    }

    /// Joints per configuration.
    pub fn dof(&self) -> usize {
        self.links.len()
    }

    /// Scratch sized for this chain.
    pub fn scratch(&self) -> KernelScratch {
        let n = self.links.len();
        KernelScratch {
            trig: vec![(V::default(), V::default()); n],
            efforts: vec![(V::default(), V::default()); n],
            axes: vec![[V::default(); 3]; n],
            origins: vec![[V::default(); 3]; n],
            moments: vec![[V::default(); 3]; n],
        }
    }

    /// `tau = J^T F + G(q)` for every row of `q` (`dof` values each, rad or m) into `tau`,
    /// and G alone into `gravity` when given, both row after row; the wrenches as in
    /// [`crate::joint_torques`] (task components, forces then moments about the tool
    /// point, in `frame` axes). Allocation-free. Lengths that do not fit together are an
    /// error; a NaN in gives NaN out.
    ///
    /// ```
    /// use statics::algo::packed::{TorqueKernel, Wrenches};
    /// use statics::{builtin, Frame, Load};
    /// let robot = builtin::load("planar-3r")?;
    /// let kernel = TorqueKernel::new(&robot).expect("no coupled joints");
    /// let mut scratch = kernel.scratch();
    /// // Example A's pose twice, pushing with 10 N along -y and then along +x.
    /// let q: Vec<f64> = [61.9974_f64, -105.0701, -46.9273, 61.9974, -105.0701, -46.9273]
    ///     .iter().map(|d| d.to_radians()).collect();
    /// let wrenches = [0.0, -10.0, 0.0, 10.0, 0.0, 0.0];
    /// let mut tau = [0.0; 6];
    /// kernel.torques(&mut scratch, &q, Wrenches::PerRow(&wrenches), (Frame::World, Load::none()), &mut tau, None)?;
    /// assert!((tau[0] + 6.0).abs() < 1e-4 && (tau[1] + 3.6524).abs() < 1e-4);
    /// # Ok::<(), statics::Error>(())
    /// ```
    pub fn torques(
        &self,
        s: &mut KernelScratch,
        q: &[f64],
        wrenches: Wrenches<'_>,
        (frame, load): (Frame, Load),
        tau: &mut [f64],
        gravity: Option<&mut [f64]>,
    ) -> Result<()> {
        let n = self.links.len();
        let m = self.rows.len();
        let rows = q.len().checked_div(n).unwrap_or(0);
        let wrench_len = match wrenches {
            Wrenches::None => None,
            Wrenches::One(w) => Some((w.len(), m)),
            Wrenches::PerRow(w) => Some((w.len(), rows * m)),
        };
        let fits = q.len() == rows * n
            && tau.len() == q.len()
            && gravity.as_ref().is_none_or(|g| g.len() == q.len())
            && wrench_len.is_none_or(|(got, want)| got == want)
            && s.axes.len() == n;
        if !fits {
            return Err(Error::input(format!(
                "torque kernel: {} joint values, {} efforts and {:?} wrench numbers do not fit {n} joints and {m} task components",
                q.len(),
                tau.len(),
                wrench_len.map(|w| w.0)
            )));
        }
        let job = Rows {
            q,
            wrenches,
            how: (frame, load),
            tau,
            gravity,
        };
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            #[allow(unsafe_code)]
            // SAFETY: the processor has AVX2 (checked at run time when the kernel was built),
            // which is all `rows_avx2` asks beyond the baseline.
            unsafe {
                self.rows_avx2(s, job)
            };
            return Ok(());
        }
        self.rows_of(s, job);
        Ok(())
    }

    /// [`TorqueKernel::rows_of`] compiled for AVX2: a lane group fills one register.
    /// The same operations on the same lanes, so the same bits as the baseline build.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn rows_avx2(&self, s: &mut KernelScratch, job: Rows<'_>) {
        self.rows_of(s, job)
    }

    #[inline(always)]
    fn rows_of(&self, s: &mut KernelScratch, job: Rows<'_>) {
        let Rows {
            q,
            wrenches,
            how: (frame, load),
            tau,
            mut gravity,
        } = job;
        let n = self.links.len();
        let m = self.rows.len();
        let rows = q.len().checked_div(n).unwrap_or(0);
        let weighs = load.gravity == Gravity::On && (!self.massless || load.payload > 0.0);
        for first in (0..rows).step_by(WIDTH) {
            let count = WIDTH.min(rows - first);
            // Short groups repeat their first row in the lanes past the end.
            let lane = |l: usize| first + if l < count { l } else { 0 };
            let mut wrench = [V::default(); 6];
            match wrenches {
                Wrenches::None => {}
                Wrenches::One(w) => {
                    for (k, &r) in self.rows.iter().enumerate() {
                        wrench[r] = V::splat(w[k]);
                    }
                }
                Wrenches::PerRow(w) => {
                    for (k, &r) in self.rows.iter().enumerate() {
                        wrench[r] = V(std::array::from_fn(|l| w[lane(l) * m + k]));
                    }
                }
            }
            let joint = |j: usize| V(std::array::from_fn(|l| q[lane(l) * n + j]));
            let wrench = (!matches!(wrenches, Wrenches::None)).then_some((wrench, frame));
            let load = weighs.then_some(load);
            // Far angles need the platform's sine, whose call costs the others their
            // registers: only groups that have one take that path.
            let far = q[first * n..(first + count) * n]
                .iter()
                .any(|x| lanes::is_far(*x));
            match (far, self.vertical) {
                (true, _) => self.group::<true, false>(s, joint, wrench, load),
                (false, true) => self.group::<false, true>(s, joint, wrench, load),
                (false, false) => self.group::<false, false>(s, joint, wrench, load),
            }
            let rows = first * n..(first + count) * n;
            for (l, row) in tau[rows.clone()].chunks_exact_mut(n).enumerate() {
                for (t, e) in row.iter_mut().zip(&s.efforts) {
                    *t = e.0 .0[l];
                }
            }
            if let Some(out) = gravity.as_deref_mut() {
                for (l, row) in out[rows].chunks_exact_mut(n).enumerate() {
                    for (t, e) in row.iter_mut().zip(&s.efforts) {
                        *t = e.1 .0[l];
                    }
                }
            }
        }
    }

    /// One group of [`WIDTH`] configurations: joint `j`'s lanes from `joint(j)`, each
    /// joint's efforts `(tau, G)` into `s.efforts`.
    #[inline(always)]
    fn group<const FAR: bool, const VERTICAL: bool>(
        &self,
        s: &mut KernelScratch,
        joint: impl Fn(usize) -> V,
        wrench: Option<([V; 6], Frame)>,
        load: Option<Load>,
    ) {
        let (mut r, mut p) = self.base;
        // The sines first: they do not wait on the chain, and side by side they keep the
        // arithmetic units busy while each frame waits on the one before.
        for (i, link) in self.links.iter().enumerate() {
            let qi = joint(i);
            s.trig[i] = match link.kind {
                JointKind::Revolute if FAR => sin_cos_far(qi),
                JointKind::Revolute => sin_cos(qi),
                JointKind::Prismatic => (qi, qi),
            };
        }
        for (i, link) in self.links.iter().enumerate() {
            link.placement.after(&mut r, &mut p);
            let (sin, cos) = s.trig[i];
            match link.kind {
                JointKind::Revolute => {
                    let (x, y) = (r[0], r[1]);
                    r[0] = add3(&scale3(&x, cos), &scale3(&y, sin));
                    r[1] = sub3(&scale3(&y, cos), &scale3(&x, sin));
                }
                JointKind::Prismatic => p = add3(&p, &scale3(&r[2], sin)),
            }
            s.axes[i] = r[2];
            s.origins[i] = p;
            if load.is_some() && link.mass > 0.0 {
                let m = V::splat(link.mass);
                let c = &link.com;
                s.moments[i] = if VERTICAL {
                    let x = p[0] + (r[0][0] * c[0] + r[1][0] * c[1] + r[2][0] * c[2]);
                    let y = p[1] + (r[0][1] * c[0] + r[1][1] * c[1] + r[2][1] * c[2]);
                    [x * m, y * m, V::default()]
                } else {
                    scale3(&add3(&p, &apply(&r, c)), m)
                };
            }
        }
        self.tool.after(&mut r, &mut p);
        let (force, moment) = match wrench {
            Some((w, Frame::World)) => ([w[0], w[1], w[2]], [w[3], w[4], w[5]]),
            Some((w, Frame::Tool)) => (apply3(&r, &[w[0], w[1], w[2]]), apply3(&r, &[w[3], w[4], w[5]])),
            None => ([V::default(); 3], [V::default(); 3]),
        };
        let g = [
            V::splat(self.gravity[0]),
            V::splat(self.gravity[1]),
            V::splat(self.gravity[2]),
        ];
        let payload = load.map_or(0.0, |l| l.payload);
        let mut first_moment = match load {
            Some(l) if l.payload > 0.0 => scale3(&add3(&p, &apply(&r, &l.payload_com)), V::splat(l.payload)),
            _ => [V::default(); 3],
        };
        for (i, link) in self.links.iter().enumerate().rev() {
            let (z, o) = (&s.axes[i], &s.origins[i]);
            let gi = match load {
                None => V::default(),
                Some(_) => {
                    if link.mass > 0.0 {
                        first_moment = add3(&first_moment, &s.moments[i]);
                    }
                    let mass = V::splat(link.carried + payload);
                    match link.kind {
                        // With g = (0, 0, gz), z . (w x g) = gz (z_x w_y - z_y w_x).
                        JointKind::Revolute if VERTICAL => {
                            let wx = first_moment[0] - mass * o[0];
                            let wy = first_moment[1] - mass * o[1];
                            -(g[2] * (z[0] * wy - z[1] * wx))
                        }
                        JointKind::Revolute => -dot3(z, &cross3(&sub3(&first_moment, &scale3(o, mass)), &g)),
                        JointKind::Prismatic => -(mass * dot3(z, &g)),
                    }
                }
            };
            let ti = match (wrench, link.kind) {
                (None, _) => gi,
                (Some(_), JointKind::Revolute) => {
                    gi + (dot3(z, &moment) + dot3(z, &cross3(&sub3(&p, o), &force)))
                }
                (Some(_), JointKind::Prismatic) => gi + dot3(z, &force),
            };
            s.efforts[i] = (ti, gi);
        }
    }
}

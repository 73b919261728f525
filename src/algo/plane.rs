//! The plane: rigid motions of the xy plane (also the planar IK solver's), and
//! `tau = J^T F` for an arm that moves in the xy plane (revolute joints about z, prismatic
//! joints along in-plane axes), worked in plane coordinates: one angle and two coordinates
//! per frame instead of quaternions and 3-vectors. The sweep uses it at every point where
//! G(q) is zero whatever the pose (gravity off, a massless arm without payload, or gravity
//! along the joint axes, as for an arm in the horizontal plane); the general kernel
//! ([`crate::joint_torques`]) is the reference it is tested against. The two round
//! differently in the last bits (1e-15 relative): a sweep row and a single query at the
//! same pose may differ there; against figure 6.2's exact values the plane kernel's
//! rounding is slightly the smaller.

use crate::algo::torques::{Gravity, Load};
use crate::model::{Component, Frame, JointKind, Robot};
use nalgebra::{Isometry3, UnitQuaternion, Vector2};

/// A rigid motion of the plane: rotate by `angle`, then translate by `t`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Motion2 {
    pub(crate) angle: f64,
    pub(crate) t: Vector2<f64>,
}

impl Motion2 {
    /// The in-plane part of a 3D isometry, if its rotation is about z alone.
    pub(crate) fn from_isometry(iso: &Isometry3<f64>) -> Option<Motion2> {
        let angle = z_angle(&iso.rotation)?;
        Some(Motion2 {
            angle,
            t: Vector2::new(iso.translation.x, iso.translation.y),
        })
    }

    /// `v` rotated by `angle`.
    pub(crate) fn rotate(angle: f64, v: Vector2<f64>) -> Vector2<f64> {
        Motion2::rotate_by(angle.sin_cos(), v)
    }

    /// `v` rotated by the angle whose sine and cosine are `s`, `c`.
    pub(crate) fn rotate_by((s, c): (f64, f64), v: Vector2<f64>) -> Vector2<f64> {
        Vector2::new(c * v.x - s * v.y, s * v.x + c * v.y)
    }

    /// `self` then `other` (other expressed in self's frame).
    pub(crate) fn then(self, other: &Motion2) -> Motion2 {
        Motion2 {
            angle: self.angle + other.angle,
            t: self.t + Motion2::rotate(self.angle, other.t),
        }
    }
}

/// The rotation angle about z of a rotation about z alone (within rounding).
pub(crate) fn z_angle(r: &UnitQuaternion<f64>) -> Option<f64> {
    let q = r.quaternion();
    if q.i.abs() > 1e-12 || q.j.abs() > 1e-12 {
        return None;
    }
    Some(2.0 * q.k.atan2(q.w))
}

#[derive(Debug, Clone, Copy)]
enum Motion {
    /// About +z (`1.0`) or -z (`-1.0`).
    Revolute(f64),
    /// Along this unit direction of the joint's frame.
    Prismatic(Vector2<f64>),
}

/// A planar arm's chain in plane coordinates.
#[derive(Debug, Clone)]
pub(crate) struct PlaneChain {
    base: Motion2,
    joints: Vec<(Motion2, Motion)>,
    tool: Motion2,
    /// Where fx, fy and mz stand in a wrench of the robot's task components.
    slots: [Option<usize>; 3],
    /// Every link is massless.
    massless: bool,
    /// Gravity is along z, perpendicular to the plane: it loads no joint.
    flat: bool,
}

/// Joints at most (the frames are kept on the stack).
const MAX_JOINTS: usize = 16;

impl PlaneChain {
    /// The chain of `robot` if it moves in the xy plane and its task space is x, y (and
    /// rz); `None` otherwise.
    pub(crate) fn of(robot: &Robot) -> Option<PlaneChain> {
        if !robot.is_planar() || robot.dof() > MAX_JOINTS || robot.coupling.is_some() {
            return None;
        }
        let mut slots = [None; 3];
        for (k, c) in robot.task_space.components().iter().enumerate() {
            match c {
                Component::X => slots[0] = Some(k),
                Component::Y => slots[1] = Some(k),
                Component::Rz => slots[2] = Some(k),
                _ => return None,
            }
        }
        let joints = robot
            .joints
            .iter()
            .map(|j| {
                let motion = match j.kind {
                    JointKind::Revolute => Motion::Revolute(j.axis.z.signum()),
                    JointKind::Prismatic => Motion::Prismatic(Vector2::new(j.axis.x, j.axis.y)),
                };
                Some((Motion2::from_isometry(&j.placement)?, motion))
            })
            .collect::<Option<_>>()?;
        let massless = robot.joints.iter().all(|j| j.mass == 0.0);
        let g = robot.gravity;
        let flat = g.x.abs() <= 1e-12 * g.norm() && g.y.abs() <= 1e-12 * g.norm();
        Some(PlaneChain {
            base: Motion2::from_isometry(&robot.base)?,
            joints,
            tool: Motion2::from_isometry(&robot.tool)?,
            slots,
            massless,
            flat,
        })
    }

    /// True when G(q) is zero at every pose under `load`, so that [`PlaneChain::torques`]
    /// is the whole answer.
    pub(crate) fn gravity_free(&self, load: Load) -> bool {
        match load.gravity {
            Gravity::Off => true,
            Gravity::On => self.flat || (self.massless && load.payload == 0.0),
        }
    }

    /// The in-plane force and the moment about z of a wrench given in task components.
    pub(crate) fn in_plane(&self, wrench: &[f64]) -> (Vector2<f64>, f64) {
        let f = |slot: Option<usize>| slot.map_or(0.0, |k| wrench[k]);
        (Vector2::new(f(self.slots[0]), f(self.slots[1])), f(self.slots[2]))
    }

    /// `tau = J^T F` at `q` for the wrench `wrench` (task components) in `frame`'s axes,
    /// into `tau`.
    pub(crate) fn torques(&self, q: &[f64], wrench: &[f64], frame: Frame, tau: &mut [f64]) {
        let (mut fxy, mz) = self.in_plane(wrench);
        // Joint origins and the directions of prismatic axes, in the plane.
        let mut angle = self.base.angle;
        let mut at = self.base.t;
        let mut trig = angle.sin_cos();
        let mut origins = [Vector2::zeros(); MAX_JOINTS];
        let mut slides = [Vector2::zeros(); MAX_JOINTS];
        for (i, ((placement, motion), qi)) in self.joints.iter().zip(q).enumerate() {
            at += Motion2::rotate_by(trig, placement.t);
            angle += placement.angle;
            origins[i] = at;
            match motion {
                Motion::Revolute(sign) => {
                    angle += sign * qi;
                    trig = angle.sin_cos();
                }
                Motion::Prismatic(axis) => {
                    trig = angle.sin_cos();
                    let d = Motion2::rotate_by(trig, *axis);
                    slides[i] = d;
                    at += d * *qi;
                }
            }
        }
        let tool = at + Motion2::rotate_by(trig, self.tool.t);
        if frame == Frame::Tool {
            fxy = Motion2::rotate_by((angle + self.tool.angle).sin_cos(), fxy);
        }
        for (i, (_, motion)) in self.joints.iter().enumerate() {
            tau[i] = match motion {
                Motion::Revolute(sign) => {
                    let r = tool - origins[i];
                    sign * (r.x * fxy.y - r.y * fxy.x + mz)
                }
                Motion::Prismatic(_) => slides[i].dot(&fxy),
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::torques::torques_unchecked;
    use crate::load::builtin;
    use crate::model::Workspace;
    use nalgebra::{Translation3, Unit, UnitQuaternion, Vector3};

    /// A small deterministic generator: the same arms on every run.
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        }
    }

    fn placement(r: &mut Lcg) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(r.next(), r.next(), r.next()),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 3.0 * r.next()),
        )
    }

    /// Random planar arms (revolute joints about +z or -z, prismatic joints along in-plane
    /// axes, offset placements, base and tool) against the general kernel, in both frames.
    #[test]
    fn plane_torques_match_the_general_kernel() {
        let mut r = Lcg(7);
        for case in 0..200 {
            let mut robot = builtin::load(if case % 2 == 0 { "planar-3r" } else { "planar-pr" }).unwrap();
            robot.base = placement(&mut r);
            robot.tool = placement(&mut r);
            for j in &mut robot.joints {
                j.placement = placement(&mut r);
                j.mass = 0.0;
                j.axis = match j.kind {
                    JointKind::Revolute if r.next() < 0.0 => -Vector3::z_axis(),
                    JointKind::Revolute => Vector3::z_axis(),
                    JointKind::Prismatic => Unit::new_normalize(Vector3::new(r.next(), r.next(), 0.0)),
                };
            }
            let chain = PlaneChain::of(&robot).expect("a planar arm");
            let q: Vec<f64> = (0..robot.dof()).map(|_| 3.0 * r.next()).collect();
            let wrench: Vec<f64> = (0..robot.task_space.len()).map(|_| 10.0 * r.next()).collect();
            let load = Load {
                gravity: Gravity::Off,
                payload: 0.0,
                payload_com: [0.0; 3],
            };
            assert!(chain.gravity_free(load));
            for frame in [Frame::World, Frame::Tool] {
                let mut ws = Workspace::new(&robot);
                let want = torques_unchecked(&robot, &mut ws, &q, &wrench, frame, load).clone();
                let mut got = vec![0.0; robot.dof()];
                chain.torques(&q, &wrench, frame, &mut got);
                for (a, b) in got.iter().zip(want.iter()) {
                    assert!(
                        (a - b).abs() < 1e-12 * (1.0 + b.abs()),
                        "case {case} {frame:?}: {got:?} vs {want}"
                    );
                }
            }
        }
    }

    /// G is zero for an arm in the horizontal plane, and for a massless arm without payload;
    /// not for the vertical arm with masses.
    #[test]
    fn gravity_free_only_where_g_vanishes() {
        let on = |payload| Load {
            gravity: Gravity::On,
            payload,
            payload_com: [0.0; 3],
        };
        let flat = PlaneChain::of(&builtin::load("planar-3r").unwrap()).unwrap();
        assert!(flat.gravity_free(on(2.0)));
        let vertical = PlaneChain::of(&builtin::load("vertical-2r").unwrap()).unwrap();
        assert!(!vertical.gravity_free(on(0.0)));
        assert!(vertical.gravity_free(Load {
            gravity: Gravity::Off,
            payload: 0.0,
            payload_com: [0.0; 3],
        }));
    }
}

//! The kernel against the general path (quaternions, the Jacobian, the platform's sine) on
//! random chains with every kind of placement, axis, joint, base, tool, task space, frame
//! and load; and the same bits for a configuration in any lane.

use super::*;
use crate::algo::torques::joint_torques;
use crate::load::builtin;
use crate::model::{Component, Joint, TaskSpace, Workspace};
use nalgebra::{Translation3, Vector3};

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    fn signed(&mut self, scale: f64) -> f64 {
        (2.0 * self.next() - 1.0) * scale
    }

    fn vector(&mut self, scale: f64) -> Vector3<f64> {
        Vector3::new(self.signed(scale), self.signed(scale), self.signed(scale))
    }

    fn pose(&mut self, scale: f64) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::from(self.vector(scale)),
            UnitQuaternion::from_scaled_axis(self.vector(2.0)),
        )
    }

    /// Mostly z, sometimes x, -z or an arbitrary direction: each has its own path.
    fn axis(&mut self) -> Unit<Vector3<f64>> {
        match (self.next() * 4.0) as usize {
            0 => Vector3::z_axis(),
            1 => Vector3::x_axis(),
            2 => -Vector3::z_axis(),
            _ => Unit::new_normalize(self.vector(1.0) + Vector3::new(0.0, 0.0, 1e-3)),
        }
    }
}

/// A random chain of `n` joints on the puma560's task space (or the planar one's).
fn random_robot(rng: &mut Rng, n: usize, planar: bool) -> Robot {
    let mut robot = builtin::load(if planar { "planar-3r" } else { "puma560" }).unwrap();
    robot.joints = (0..n)
        .map(|i| Joint {
            name: format!("j{i}"),
            kind: if rng.next() < 0.2 {
                JointKind::Prismatic
            } else {
                JointKind::Revolute
            },
            // Some placements are pure shifts (planar and twist-free DH links), some turn by
            // right angles (DH twists, URDF rpy of +-pi/2), which the kernel snaps.
            placement: match (rng.next() * 3.0) as usize {
                0 => Isometry3::from_parts(Translation3::from(rng.vector(0.5)), UnitQuaternion::identity()),
                1 => Isometry3::from_parts(
                    Translation3::new(0.0, rng.signed(0.5), 0.0),
                    UnitQuaternion::from_euler_angles(
                        std::f64::consts::FRAC_PI_2 * (rng.next() * 4.0).floor(),
                        0.0,
                        std::f64::consts::FRAC_PI_2 * (rng.next() * 4.0).floor(),
                    ),
                ),
                _ => rng.pose(0.5),
            },
            axis: rng.axis(),
            mass: if rng.next() < 0.2 { 0.0 } else { 5.0 * rng.next() },
            com: rng.vector(0.2),
            limits: None,
            tau_max: None,
            tau_min: None,
            drive: Default::default(),
        })
        .collect();
    robot.base = rng.pose(1.0);
    robot.tool = rng.pose(0.2);
    // Along z (the kernel's short path) or tilted.
    robot.gravity = if rng.next() < 0.5 {
        Vector3::new(0.0, 0.0, -9.81)
    } else {
        Vector3::new(rng.signed(1.0), rng.signed(1.0), -9.81)
    };
    robot
}

fn close(got: f64, want: f64, scale: f64) -> bool {
    (got - want).abs() <= 1e-12 * scale.max(1.0)
}

#[test]
fn random_chains_match_the_general_path() {
    let mut rng = Rng(7);
    for trial in 0..300 {
        let n = 1 + trial % 8;
        let planar = trial % 5 == 0;
        let mut robot = random_robot(&mut rng, n, planar);
        if trial % 7 == 3 {
            let three = [Component::X, Component::Z, Component::Ry];
            robot.task_space = TaskSpace::new(&three).unwrap();
        }
        let kernel = TorqueKernel::new(&robot).unwrap();
        let mut s = kernel.scratch();
        let mut ws = Workspace::new(&robot);
        let m = robot.task_space.len();
        // Rows of q (several turns and prismatic strokes), and a wrench per row.
        let rows = 1 + trial % 11;
        let q: Vec<f64> = (0..rows * n).map(|_| rng.signed(7.0)).collect();
        let w: Vec<f64> = (0..rows * m).map(|_| rng.signed(50.0)).collect();
        let frame = if trial % 2 == 0 { Frame::World } else { Frame::Tool };
        let load = match trial % 4 {
            0 => Load::gravity(),
            1 => Load::none(),
            _ => Load {
                payload: 3.0 * rng.next(),
                payload_com: rng.vector(0.1).into(),
                ..Load::gravity()
            },
        };
        let mut tau = vec![f64::NAN; rows * n];
        let mut g = vec![f64::NAN; rows * n];
        kernel
            .torques(
                &mut s,
                &q,
                Wrenches::PerRow(&w),
                (frame, load),
                &mut tau,
                Some(&mut g),
            )
            .unwrap();
        for r in 0..rows {
            let qr = &q[r * n..(r + 1) * n];
            let want = joint_torques(&robot, &mut ws, qr, &w[r * m..(r + 1) * m], frame, load)
                .unwrap()
                .clone();
            let scale = want.amax() + ws.gravity.amax();
            for j in 0..n {
                assert!(
                    close(tau[r * n + j], want[j], scale) && close(g[r * n + j], ws.gravity[j], scale),
                    "trial {trial}, row {r}, joint {j}: tau {} vs {}, G {} vs {}",
                    tau[r * n + j],
                    want[j],
                    g[r * n + j],
                    ws.gravity[j]
                );
            }
        }
    }
}

#[test]
fn a_configuration_gets_the_same_bits_in_any_lane_and_alone() {
    let mut rng = Rng(11);
    let robot = random_robot(&mut rng, 7, false);
    let kernel = TorqueKernel::new(&robot).unwrap();
    let mut s = kernel.scratch();
    let rows = 2 * WIDTH + 3;
    let q: Vec<f64> = (0..rows * 7).map(|_| rng.signed(3.0)).collect();
    let w = [1.0, -2.0, 3.0, 0.5, -0.25, 0.125];
    let load = Load::with_payload(1.5);
    let mut all = vec![0.0; rows * 7];
    kernel
        .torques(&mut s, &q, Wrenches::One(&w), (Frame::Tool, load), &mut all, None)
        .unwrap();
    // The same rows shifted by one lane, and each alone.
    let mut shifted = vec![0.0; (rows - 1) * 7];
    kernel
        .torques(
            &mut s,
            &q[7..],
            Wrenches::One(&w),
            (Frame::Tool, load),
            &mut shifted,
            None,
        )
        .unwrap();
    for r in 0..rows {
        let mut one = [0.0; 7];
        kernel
            .torques(
                &mut s,
                &q[r * 7..(r + 1) * 7],
                Wrenches::One(&w),
                (Frame::Tool, load),
                &mut one,
                None,
            )
            .unwrap();
        for j in 0..7 {
            assert_eq!(one[j].to_bits(), all[r * 7 + j].to_bits(), "row {r}, joint {j}");
            if r > 0 {
                assert_eq!(shifted[(r - 1) * 7 + j].to_bits(), one[j].to_bits());
            }
        }
    }
}

/// Example B of the reference by hand: the vertical 2R arm at (60, -90) deg holds
/// G = (562.3142, 169.9142) N m; no wrench and no mass give exact zeros.
#[test]
fn the_vertical_2r_arm_by_hand() {
    let robot = builtin::load("vertical-2r").unwrap();
    let kernel = TorqueKernel::new(&robot).unwrap();
    let mut s = kernel.scratch();
    let (m1, m2, l, g) = (100.0, 50.0, 0.8, 9.81);
    let (t1, t2) = (60_f64.to_radians(), -90_f64.to_radians());
    let want = [
        (m1 / 2.0 + m2) * g * l * t1.cos() + m2 / 2.0 * g * l * (t1 + t2).cos(),
        m2 / 2.0 * g * l * (t1 + t2).cos(),
    ];
    let mut tau = [0.0; 2];
    kernel
        .torques(
            &mut s,
            &[t1, t2],
            Wrenches::None,
            (Frame::World, Load::gravity()),
            &mut tau,
            None,
        )
        .unwrap();
    assert!(
        (tau[0] - want[0]).abs() < 1e-10 && (tau[1] - want[1]).abs() < 1e-10,
        "{tau:?}"
    );
    assert!((tau[0] - 562.3142).abs() < 1e-4);
    kernel
        .torques(
            &mut s,
            &[t1, t2],
            Wrenches::None,
            (Frame::World, Load::none()),
            &mut tau,
            None,
        )
        .unwrap();
    assert_eq!(tau, [0.0, 0.0]);
}

#[test]
fn coupled_chains_take_the_general_path() {
    let mut robot = builtin::load("puma560").unwrap();
    robot.coupling = Some(crate::model::Coupling {
        chain: robot.joints.clone(),
        follows: Vec::new(),
        branches: Vec::new(),
        written_as: "<mimic>",
    });
    assert!(TorqueKernel::new(&robot).is_none());
}

#[test]
fn lengths_that_do_not_fit_are_an_error() {
    let robot = builtin::load("puma560").unwrap();
    let kernel = TorqueKernel::new(&robot).unwrap();
    let mut s = kernel.scratch();
    let how = (Frame::World, Load::gravity());
    let mut tau = [0.0; 12];
    let q = [0.1; 12];
    assert!(kernel
        .torques(&mut s, &q[..11], Wrenches::None, how, &mut tau[..11], None)
        .is_err());
    assert!(kernel
        .torques(&mut s, &q, Wrenches::None, how, &mut tau[..6], None)
        .is_err());
    assert!(kernel
        .torques(&mut s, &q, Wrenches::One(&[1.0; 5]), how, &mut tau, None)
        .is_err());
    assert!(kernel
        .torques(&mut s, &q, Wrenches::PerRow(&[1.0; 6]), how, &mut tau, None)
        .is_err());
    let mut g = [0.0; 6];
    assert!(kernel
        .torques(&mut s, &q, Wrenches::None, how, &mut tau, Some(&mut g))
        .is_err());
    assert!(kernel
        .torques(&mut s, &q, Wrenches::PerRow(&[1.0; 12]), how, &mut tau, None)
        .is_ok());
}

/// The loop compiled for AVX2 and the baseline one give the same bits (on a processor
/// without AVX2 both runs take the baseline: the test then checks nothing new).
#[test]
fn the_avx2_build_gives_the_baseline_bits() {
    let mut rng = Rng(5);
    for trial in 0..40 {
        let robot = random_robot(&mut rng, 1 + trial % 8, false);
        let fast = TorqueKernel::new(&robot).unwrap();
        let plain = TorqueKernel {
            avx2: false,
            ..fast.clone()
        };
        let n = robot.dof();
        let rows = 1 + trial % 9;
        let q: Vec<f64> = (0..rows * n).map(|_| rng.signed(4.0)).collect();
        let w: Vec<f64> = (0..rows * 6).map(|_| rng.signed(20.0)).collect();
        let load = Load::with_payload(rng.next());
        let mut out = [vec![0.0; rows * n], vec![0.0; rows * n]];
        for (kernel, tau) in [&fast, &plain].into_iter().zip(&mut out) {
            let mut s = kernel.scratch();
            kernel
                .torques(&mut s, &q, Wrenches::PerRow(&w), (Frame::Tool, load), tau, None)
                .unwrap();
        }
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&out[0]), bits(&out[1]), "trial {trial}");
    }
}

//! Physical identities checked on the built-in robots through the library API. Every
//! expected value comes from an independent route: finite differences of forward kinematics,
//! the potential energy, a hand-written DH chain, or the textbook.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::{DVector, Matrix4, UnitQuaternion, Vector3, Vector6};
use statics::algo::fk::forward_kinematics;
use statics::algo::gravity::gravity_torques;
use statics::algo::jacobian::tool_jacobian;
use statics::algo::linalg::condition_number;
use statics::algo::torques::{joint_torques, wrench_from_torques, Load};
use statics::load::builtin;
use statics::model::{Frame, Robot, Workspace};

mod common;
use common::Rng;

fn tool_pose(robot: &Robot, ws: &mut Workspace, q: &[f64]) -> (Vector3<f64>, UnitQuaternion<f64>) {
    let t = *forward_kinematics(robot, ws, q).unwrap();
    (t.translation.vector, t.rotation)
}

const H: f64 = 1e-6;

/// Tool twist (linear; angular, world axes) for joint rates `dq`, by a central difference of
/// FK alone: `(p(q + h dq) - p(q - h dq)) / 2h` and `log(R(q + h dq) R(q - h dq)^T) / 2h`.
fn fd_twist(robot: &Robot, ws: &mut Workspace, q: &[f64], dq: &[f64]) -> Vector6<f64> {
    let qp: Vec<f64> = q.iter().zip(dq).map(|(a, b)| a + H * b).collect();
    let qm: Vec<f64> = q.iter().zip(dq).map(|(a, b)| a - H * b).collect();
    let (pp, rp) = tool_pose(robot, ws, &qp);
    let (pm, rm) = tool_pose(robot, ws, &qm);
    let v = (pp - pm) / (2.0 * H);
    let w = (rp * rm.inverse()).scaled_axis() / (2.0 * H);
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

/// Central difference of a scalar function of q along joint `i`.
fn fd_partial(q: &[f64], i: usize, mut f: impl FnMut(&[f64]) -> f64) -> f64 {
    let (mut qp, mut qm) = (q.to_vec(), q.to_vec());
    qp[i] += H;
    qm[i] -= H;
    (f(&qp) - f(&qm)) / (2.0 * H)
}

fn unit(n: usize, i: usize) -> Vec<f64> {
    (0..n).map(|k| if k == i { 1.0 } else { 0.0 }).collect()
}

/// Every column of the geometric Jacobian equals the central difference of FK: the linear
/// rows from the tool position, the angular rows from `log(R(q+h) R(q-h)^T) / 2h`.
#[test]
fn jacobian_matches_finite_differences_of_fk_for_every_builtin() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for name in builtin::NAMES {
        let robot = builtin::load(name).unwrap();
        let mut ws = Workspace::new(&robot);
        for _ in 0..25 {
            let q = rng.q(&robot);
            forward_kinematics(&robot, &mut ws, &q).unwrap();
            tool_jacobian(&robot, &mut ws, Frame::World);
            let j = ws.jacobian.clone();
            for i in 0..robot.dof() {
                let fd = fd_twist(&robot, &mut ws, &q, &unit(robot.dof(), i));
                let err = (j.column(i) - fd).amax();
                assert!(err < 1e-6, "{name} q={q:?} column {i}: error {err}");
            }
        }
    }
}

/// Rotates a 6-vector (force; moment) from world axes into tool axes.
fn to_tool(r: &UnitQuaternion<f64>, f: &Vector6<f64>) -> Vector6<f64> {
    let inv = r.inverse();
    let a = inv * Vector3::new(f[0], f[1], f[2]);
    let b = inv * Vector3::new(f[3], f[4], f[5]);
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// The same physical wrench, given in world axes or in tool axes, needs the same torques.
#[test]
fn world_and_tool_frames_give_the_same_torques() {
    let mut rng = Rng(42);
    for name in builtin::NAMES {
        let robot = builtin::load(name).unwrap();
        let comps = robot.task_space.components().to_vec();
        let mut ws = Workspace::new(&robot);
        for _ in 0..25 {
            let q = rng.q(&robot);
            let mut full = Vector6::zeros();
            for c in &comps {
                full[c.row()] = rng.range(-50.0, 50.0);
            }
            let (_, r) = tool_pose(&robot, &mut ws, &q);
            let tool_full = to_tool(&r, &full);
            // Planar arms rotate about z only, so the task components stay closed under R.
            let f_world: Vec<f64> = comps.iter().map(|c| full[c.row()]).collect();
            let f_tool: Vec<f64> = comps.iter().map(|c| tool_full[c.row()]).collect();
            let a = joint_torques(&robot, &mut ws, &q, &f_world, Frame::World, Load::default())
                .unwrap()
                .clone();
            let b = joint_torques(&robot, &mut ws, &q, &f_tool, Frame::Tool, Load::default())
                .unwrap()
                .clone();
            assert!((&a - &b).amax() < 1e-9, "{name} q={q:?}: {a} vs {b}");
        }
    }
}

/// Virtual work: F . (J dq) = (tau - G) . dq, with J dq from a finite difference of FK
/// (so this also ties the statics to the kinematics, not to the Jacobian code).
#[test]
fn virtual_work_balances() {
    let mut rng = Rng(7);
    for name in builtin::NAMES {
        let robot = builtin::load(name).unwrap();
        let comps = robot.task_space.components().to_vec();
        let mut ws = Workspace::new(&robot);
        for _ in 0..25 {
            let q = rng.q(&robot);
            let f: Vec<f64> = comps.iter().map(|_| rng.range(-20.0, 20.0)).collect();
            let dq: Vec<f64> = q.iter().map(|_| rng.range(-1.0, 1.0)).collect();
            let tau = joint_torques(
                &robot,
                &mut ws,
                &q,
                &f,
                Frame::World,
                Load {
                    gravity: statics::Gravity::Off,
                    payload: 0.0,
                    payload_com: [0.0; 3],
                },
            )
            .unwrap()
            .clone();
            let twist = fd_twist(&robot, &mut ws, &q, &dq);
            let tool_work: f64 = comps.iter().zip(&f).map(|(c, fi)| fi * twist[c.row()]).sum();
            let joint_work: f64 = tau.iter().zip(&dq).map(|(t, d)| t * d).sum();
            assert!(
                (tool_work - joint_work).abs() < 1e-6 * (1.0 + joint_work.abs()),
                "{name}"
            );
        }
    }
}

/// `G(q) = dV/dq` with `V = - sum m_k g . c_k(q)` from forward kinematics alone.
#[test]
fn gravity_is_the_gradient_of_potential_energy_for_every_builtin() {
    let mut rng = Rng(99);
    for name in builtin::NAMES {
        let robot = builtin::load(name).unwrap();
        let mut ws = Workspace::new(&robot);
        let energy = |q: &[f64], ws: &mut Workspace| -> f64 {
            forward_kinematics(&robot, ws, q).unwrap();
            robot
                .joints
                .iter()
                .zip(&ws.coms)
                .map(|(j, c)| -j.mass * robot.gravity.dot(c))
                .sum()
        };
        for _ in 0..25 {
            let q = rng.q(&robot);
            forward_kinematics(&robot, &mut ws, &q).unwrap();
            gravity_torques(&robot, &mut ws, 0.0);
            let g = ws.gravity.clone();
            for i in 0..robot.dof() {
                let fd = fd_partial(&q, i, |q| energy(q, &mut ws));
                assert!(
                    (g[i] - fd).abs() < 1e-5,
                    "{name} joint {i}: G = {}, dV/dq = {fd}",
                    g[i]
                );
            }
        }
    }
}

/// A standard-DH link transform written out as its 4x4 matrix, independent of the loader.
fn dh(theta: f64, d: f64, a: f64, alpha: f64) -> Matrix4<f64> {
    let (st, ct, sa, ca) = (theta.sin(), theta.cos(), alpha.sin(), alpha.cos());
    Matrix4::new(
        ct,
        -st * ca,
        st * sa,
        a * ct,
        st,
        ct * ca,
        -ct * sa,
        a * st,
        0.0,
        sa,
        ca,
        d,
        0.0,
        0.0,
        0.0,
        1.0,
    )
}

/// PUMA 560 gravity torques against the potential energy of a hand-written DH chain with
/// the published parameters (Corke's mdl_puma560), at a few poses; plus the toolbox's
/// published value at q = 0 (gravload(qz) = [0, 37.4837, 0.2489, 0, 0, 0] N m).
#[test]
fn puma560_gravity_matches_independent_potential_energy() {
    let a = [0.0, 0.4318, 0.0203, 0.0, 0.0, 0.0];
    let d = [0.0, 0.0, 0.15005, 0.4318, 0.0, 0.0];
    let alpha = [90.0_f64, 0.0, -90.0, 90.0, -90.0, 0.0].map(f64::to_radians);
    let m = [0.0, 17.4, 4.8, 0.82, 0.34, 0.09];
    let r = [
        [0.0, 0.0, 0.0],
        [-0.3638, 0.006, 0.2275],
        [-0.0203, -0.0141, 0.070],
        [0.0, 0.019, 0.0],
        [0.0, 0.0, 0.0],
        [0.0, 0.0, 0.032],
    ];
    let energy = |q: &[f64]| -> f64 {
        let mut t = Matrix4::identity();
        let mut v = 0.0;
        for i in 0..6 {
            t *= dh(q[i], d[i], a[i], alpha[i]);
            let c = t * nalgebra::Vector4::new(r[i][0], r[i][1], r[i][2], 1.0);
            v += m[i] * 9.81 * c.z;
        }
        v
    };
    let robot = builtin::load("puma560").unwrap();
    let mut ws = Workspace::new(&robot);
    let poses: [[f64; 6]; 4] = [
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 45.0, -90.0, 0.0, 30.0, 0.0],
        [20.0, -30.0, 60.0, 45.0, -45.0, 90.0],
        [-90.0, 120.0, -150.0, 10.0, 80.0, -30.0],
    ];
    for pose in poses {
        let q: Vec<f64> = pose.iter().map(|v| v.to_radians()).collect();
        forward_kinematics(&robot, &mut ws, &q).unwrap();
        gravity_torques(&robot, &mut ws, 0.0);
        for i in 0..6 {
            let want = fd_partial(&q, i, energy);
            assert!(
                (ws.gravity[i] - want).abs() < 1e-6,
                "pose {pose:?} joint {}: {} vs {want}",
                i + 1,
                ws.gravity[i]
            );
        }
    }
    forward_kinematics(&robot, &mut ws, &[0.0; 6]).unwrap();
    gravity_torques(&robot, &mut ws, 0.0);
    let published = [0.0, 37.4837, 0.2489, 0.0, 0.0, 0.0];
    for (i, (got, want)) in ws.gravity.iter().zip(published).enumerate() {
        assert!((got - want).abs() < 1e-4, "joint {}: {got}", i + 1);
    }
}

/// torques -> wrench returns the wrench, wherever J is square and well conditioned.
#[test]
fn torques_then_wrench_round_trips() {
    let mut rng = Rng(2024);
    for name in builtin::NAMES {
        let robot = builtin::load(name).unwrap();
        let m = robot.task_space.len();
        assert_eq!(
            m,
            robot.dof(),
            "{name}: every built-in has a square task Jacobian"
        );
        let mut ws = Workspace::new(&robot);
        let mut checked = 0;
        while checked < 20 {
            let q = rng.q(&robot);
            forward_kinematics(&robot, &mut ws, &q).unwrap();
            tool_jacobian(&robot, &mut ws, Frame::World);
            if condition_number(&ws.task_jacobian) > 1e4 {
                continue;
            }
            let f: Vec<f64> = (0..m).map(|_| rng.range(-30.0, 30.0)).collect();
            for frame in [Frame::World, Frame::Tool] {
                let tau = joint_torques(&robot, &mut ws, &q, &f, frame, Load::default())
                    .unwrap()
                    .clone();
                let sol = wrench_from_torques(
                    &robot,
                    &mut ws,
                    &q,
                    tau.as_slice(),
                    frame,
                    Load::default(),
                    statics::Inversion::Exact,
                )
                .unwrap();
                let err = (&sol.x - DVector::from_vec(f.clone())).amax();
                assert!(err < 1e-8, "{name} {frame}: error {err}");
            }
            checked += 1;
        }
    }
}

/// A payload off the tool point: what it adds to G is the gradient of its potential energy
/// -m g . p(q), p(q) = T_tool(q) c from forward kinematics alone, by central differences.
#[test]
fn an_offset_payload_adds_the_gradient_of_its_potential() {
    use statics::algo::gravity::gravity_torques_of;
    let mut rng = Rng(0x5eed);
    for name in ["puma560", "ur5", "stanford", "planar-pr"] {
        let robot = builtin::load(name).unwrap();
        let mut ws = Workspace::new(&robot);
        let (m, c) = (2.5, [0.03, -0.05, 0.12]);
        for _ in 0..10 {
            let q = rng.q(&robot);
            forward_kinematics(&robot, &mut ws, &q).unwrap();
            gravity_torques_of(&robot, &mut ws, m, &c);
            let with = ws.gravity.clone();
            gravity_torques(&robot, &mut ws, 0.0);
            let without = ws.gravity.clone();
            for i in 0..robot.dof() {
                let g = robot.gravity;
                let potential = |qq: &[f64]| {
                    let t = *forward_kinematics(&robot, &mut Workspace::new(&robot), qq).unwrap();
                    -m * g.dot(&t.transform_point(&nalgebra::Point3::from(c)).coords)
                };
                let want = fd_partial(&q, i, potential);
                let got = with[i] - without[i];
                assert!(
                    (got - want).abs() < 1e-6 * (1.0 + want.abs()),
                    "{name} joint {i}: {got} vs {want}"
                );
            }
        }
    }
}

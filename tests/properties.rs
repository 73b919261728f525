//! Property tests over random robots (planar, dh, mdh; 1 to 7 joints; revolute and
//! prismatic; random base and tool, masses and centres of mass) at random configurations.
//! Each identity is checked against an independent route: finite differences of forward
//! kinematics, the potential energy, the other DH convention.
//!
//! 1,000 cases per property in `cargo test`; `PROPTEST_CASES=100000 cargo test --release
//! --test properties` runs many more.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::{Isometry3, Vector6};
use proptest::prelude::*;
use statics::algo::fk::forward_kinematics;
use statics::algo::gravity::gravity_torques;
use statics::algo::ik::{self, IkOptions, IkWorkspace};
use statics::algo::jacobian::tool_jacobian;
use statics::algo::linalg::condition_number;
use statics::algo::torques::{joint_torques, wrench_from_torques, Load};
use statics::load::yaml;
use statics::model::transform::{placement, rot_x, rpy_from_rotation, trans_x};
use statics::model::{Frame, Robot, Workspace};

#[derive(Debug, Clone)]
struct JointSpec {
    prismatic: bool,
    a: f64,
    alpha: f64,
    d: f64,
    theta: f64,
    offset: f64,
    mass: f64,
    com: [f64; 3],
}

#[derive(Debug, Clone)]
struct ArmSpec {
    joints: Vec<JointSpec>,
    base: ([f64; 3], [f64; 3]),
    tool: ([f64; 3], [f64; 3]),
    q: Vec<f64>,
}

fn v3(r: f64) -> impl Strategy<Value = [f64; 3]> {
    [-r..r, -r..r, -r..r]
}

fn joint() -> impl Strategy<Value = JointSpec> {
    (
        any::<bool>(),
        -1.0..1.0,
        -180.0..180.0,
        -1.0..1.0,
        -180.0..180.0,
        -90.0..90.0,
        0.0..10.0,
        v3(0.5),
    )
        .prop_map(|(p, a, alpha, d, theta, offset, mass, com)| JointSpec {
            // One joint in four prismatic.
            prismatic: p && (a * 1e6) as i64 % 2 == 0,
            a,
            alpha,
            d,
            theta,
            offset: if p { offset / 180.0 } else { offset },
            mass,
            com,
        })
}

fn arm() -> impl Strategy<Value = ArmSpec> {
    (1usize..=7)
        .prop_flat_map(|n| {
            (
                prop::collection::vec(joint(), n),
                (v3(1.0), v3(180.0)),
                (v3(0.3), v3(180.0)),
                prop::collection::vec(-3.0..3.0, n),
            )
        })
        .prop_map(|(joints, base, tool, q)| ArmSpec {
            joints,
            base,
            tool,
            q,
        })
}

fn num(v: f64) -> String {
    format!("{v:?}")
}

fn list(v: [f64; 3]) -> String {
    format!("[{}, {}, {}]", num(v[0]), num(v[1]), num(v[2]))
}

fn kind(j: &JointSpec) -> &'static str {
    if j.prismatic {
        "prismatic"
    } else {
        "revolute"
    }
}

/// The arm in standard DH.
fn dh_yaml(s: &ArmSpec) -> String {
    let mut t = format!(
        "name: p\nconvention: dh\nbase: {{xyz: {}, rpy: {}}}\ntool: {{xyz: {}, rpy: {}}}\njoints:\n",
        list(s.base.0),
        list(s.base.1),
        list(s.tool.0),
        list(s.tool.1)
    );
    for j in &s.joints {
        let var = if j.prismatic {
            format!("theta: {}", num(j.theta))
        } else {
            format!("d: {}", num(j.d))
        };
        t += &format!(
            "  - {{type: {}, a: {}, alpha: {}, {var}, offset: {}, mass: {}, com: {}}}\n",
            kind(j),
            num(j.a),
            num(j.alpha),
            num(j.offset),
            num(j.mass),
            list(j.com)
        );
    }
    t
}

/// The same arm in Craig's modified DH: joint i takes a and alpha of DH link i-1, the last
/// link's Tx(a) Rx(alpha) moves into the tool, and each centre of mass moves from DH frame i
/// to MDH frame i (DH frame i = MDH frame i Tx(a_i) Rx(alpha_i)).
fn mdh_yaml(s: &ArmSpec) -> String {
    let n = s.joints.len();
    let last = &s.joints[n - 1];
    let tool =
        trans_x(last.a) * rot_x(last.alpha.to_radians()) * placement(s.tool.0, s.tool.1.map(f64::to_radians));
    let rpy = rpy_from_rotation(&tool.rotation).map(f64::to_degrees);
    let tv = tool.translation.vector;
    let mut t = format!(
        "name: p\nconvention: mdh\nbase: {{xyz: {}, rpy: {}}}\ntool: {{xyz: {}, rpy: {}}}\njoints:\n",
        list(s.base.0),
        list(s.base.1),
        list([tv.x, tv.y, tv.z]),
        list(rpy)
    );
    for (i, j) in s.joints.iter().enumerate() {
        let (a, alpha) = if i == 0 {
            (0.0, 0.0)
        } else {
            (s.joints[i - 1].a, s.joints[i - 1].alpha)
        };
        let var = if j.prismatic {
            format!("theta: {}", num(j.theta))
        } else {
            format!("d: {}", num(j.d))
        };
        let c = trans_x(j.a) * rot_x(j.alpha.to_radians()) * nalgebra::Point3::from(j.com);
        t += &format!(
            "  - {{type: {}, a: {}, alpha: {}, {var}, offset: {}, mass: {}, com: {}}}\n",
            kind(j),
            num(a),
            num(alpha),
            num(j.offset),
            num(j.mass),
            list([c.x, c.y, c.z])
        );
    }
    t
}

/// A planar arm from the same numbers: base turned about z only, so that the task space
/// (x, y, rz) is closed under the tool rotation.
fn planar_yaml(s: &ArmSpec) -> String {
    let mut t = format!(
        "name: p\nconvention: planar\nbase: {{xyz: {}, rpy: [0, 0, {}]}}\ntool: {{xyz: [{}, {}, 0], rpy: [0, 0, {}]}}\njoints:\n",
        list(s.base.0),
        num(s.base.1[2]),
        num(s.tool.0[0]),
        num(s.tool.0[1]),
        num(s.tool.1[2])
    );
    for j in &s.joints {
        let shape = if j.prismatic {
            format!("theta: {}", num(j.theta))
        } else {
            format!("a: {}", num(j.a))
        };
        t += &format!(
            "  - {{type: {}, {shape}, offset: {}, mass: {}, com: {}}}\n",
            kind(j),
            num(j.offset),
            num(j.mass),
            list(j.com)
        );
    }
    t
}

fn robots(s: &ArmSpec) -> Vec<Robot> {
    [dh_yaml(s), mdh_yaml(s), planar_yaml(s)]
        .iter()
        .map(|t| yaml::parse(t, "prop").unwrap())
        .collect()
}

const H: f64 = 1e-6;

fn twist(robot: &Robot, ws: &mut Workspace, q: &[f64], dq: &[f64]) -> Vector6<f64> {
    let qp: Vec<f64> = q.iter().zip(dq).map(|(a, b)| a + H * b).collect();
    let qm: Vec<f64> = q.iter().zip(dq).map(|(a, b)| a - H * b).collect();
    let tp = *forward_kinematics(robot, ws, &qp).unwrap();
    let tm = *forward_kinematics(robot, ws, &qm).unwrap();
    let v = (tp.translation.vector - tm.translation.vector) / (2.0 * H);
    let w = (tp.rotation * tm.rotation.inverse()).scaled_axis() / (2.0 * H);
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

fn energy(robot: &Robot, ws: &mut Workspace, q: &[f64]) -> f64 {
    forward_kinematics(robot, ws, q).unwrap();
    robot
        .joints
        .iter()
        .zip(&ws.coms)
        .map(|(j, c)| -j.mass * robot.gravity.dot(c))
        .sum()
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(1000),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn jacobian_is_the_derivative_of_fk(s in arm()) {
        for robot in robots(&s) {
            let mut ws = Workspace::new(&robot);
            forward_kinematics(&robot, &mut ws, &s.q).unwrap();
            tool_jacobian(&robot, &mut ws, Frame::World);
            let j = ws.jacobian.clone();
            for i in 0..robot.dof() {
                let e: Vec<f64> = (0..robot.dof()).map(|k| if k == i { 1.0 } else { 0.0 }).collect();
                let fd = twist(&robot, &mut ws, &s.q, &e);
                let err = (j.column(i) - fd).amax();
                prop_assert!(err < 1e-6, "{} column {i}: {err}", robot.convention);
            }
        }
    }

    #[test]
    fn virtual_work_balances(s in arm(), seed in any::<u64>()) {
        for robot in robots(&s) {
            let mut ws = Workspace::new(&robot);
            let m = robot.task_space.len();
            let f: Vec<f64> = (0..m).map(|k| ((seed >> (k * 8)) & 0xff) as f64 / 12.8 - 10.0).collect();
            let dq: Vec<f64> = (0..robot.dof()).map(|k| ((seed >> ((k * 5) % 60)) & 0x1f) as f64 / 16.0 - 1.0).collect();
            let tau = joint_torques(&robot, &mut ws, &s.q, &f, Frame::World, Load { gravity: statics::Gravity::Off, payload: 0.0, payload_com: [0.0; 3] }).unwrap().clone();
            let t = twist(&robot, &mut ws, &s.q, &dq);
            let tool_work: f64 = robot.task_space.components().iter().zip(&f).map(|(c, fi)| fi * t[c.row()]).sum();
            let joint_work: f64 = tau.iter().zip(&dq).map(|(a, b)| a * b).sum();
            prop_assert!((tool_work - joint_work).abs() < 1e-5 * (1.0 + joint_work.abs()), "{tool_work} vs {joint_work}");
        }
    }

    #[test]
    fn gravity_is_the_gradient_of_potential_energy(s in arm()) {
        for robot in robots(&s) {
            let mut ws = Workspace::new(&robot);
            forward_kinematics(&robot, &mut ws, &s.q).unwrap();
            gravity_torques(&robot, &mut ws, 0.0);
            let g = ws.gravity.clone();
            for i in 0..robot.dof() {
                let (mut qp, mut qm) = (s.q.clone(), s.q.clone());
                qp[i] += H;
                qm[i] -= H;
                let fd = (energy(&robot, &mut ws, &qp) - energy(&robot, &mut ws, &qm)) / (2.0 * H);
                prop_assert!((g[i] - fd).abs() < 1e-5 * (1.0 + fd.abs()), "{} joint {i}: {} vs {fd}", robot.convention, g[i]);
            }
        }
    }

    #[test]
    fn world_and_tool_frames_agree(s in arm(), seed in any::<u64>()) {
        for robot in robots(&s) {
            let mut ws = Workspace::new(&robot);
            let comps = robot.task_space.components().to_vec();
            let mut full = Vector6::zeros();
            for (k, c) in comps.iter().enumerate() {
                full[c.row()] = ((seed >> (k * 9)) & 0x1ff) as f64 / 25.6 - 10.0;
            }
            let tool: Isometry3<f64> = *forward_kinematics(&robot, &mut ws, &s.q).unwrap();
            let inv = tool.rotation.inverse();
            let fl = inv * nalgebra::Vector3::new(full[0], full[1], full[2]);
            let ml = inv * nalgebra::Vector3::new(full[3], full[4], full[5]);
            let in_tool = [fl.x, fl.y, fl.z, ml.x, ml.y, ml.z];
            let fw: Vec<f64> = comps.iter().map(|c| full[c.row()]).collect();
            let ft: Vec<f64> = comps.iter().map(|c| in_tool[c.row()]).collect();
            let a = joint_torques(&robot, &mut ws, &s.q, &fw, Frame::World, Load::default()).unwrap().clone();
            let b = joint_torques(&robot, &mut ws, &s.q, &ft, Frame::Tool, Load::default()).unwrap().clone();
            prop_assert!((&a - &b).amax() < 1e-9 * (1.0 + a.amax()), "{} {a} vs {b}", robot.convention);
        }
    }

    #[test]
    fn torques_then_wrench_round_trip(s in arm(), seed in any::<u64>()) {
        for robot in robots(&s) {
            let m = robot.task_space.len();
            if m != robot.dof() {
                continue;
            }
            let mut ws = Workspace::new(&robot);
            forward_kinematics(&robot, &mut ws, &s.q).unwrap();
            tool_jacobian(&robot, &mut ws, Frame::World);
            if condition_number(&ws.task_jacobian) > 1e6 {
                continue;
            }
            let f: Vec<f64> = (0..m).map(|k| ((seed >> (k * 7)) & 0x7f) as f64 / 6.4 - 10.0).collect();
            let tau = joint_torques(&robot, &mut ws, &s.q, &f, Frame::World, Load::default()).unwrap().clone();
            let sol = wrench_from_torques(&robot, &mut ws, &s.q, tau.as_slice(), Frame::World, Load::default(), statics::Inversion::Exact).unwrap();
            let err = sol.x.iter().zip(&f).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            prop_assert!(err < 1e-6 * (1.0 + tau.amax()), "{} error {err}", robot.convention);
        }
    }

    #[test]
    fn dh_and_mdh_are_the_same_arm(s in arm()) {
        let rs = robots(&s);
        let (dh, mdh) = (&rs[0], &rs[1]);
        let (mut wa, mut wb) = (Workspace::new(dh), Workspace::new(mdh));
        let ta = *forward_kinematics(dh, &mut wa, &s.q).unwrap();
        let tb = *forward_kinematics(mdh, &mut wb, &s.q).unwrap();
        prop_assert!((ta.translation.vector - tb.translation.vector).amax() < 1e-9);
        prop_assert!(ta.rotation.angle_to(&tb.rotation) < 1e-9);
        let f = vec![1.5; 6];
        let a = joint_torques(dh, &mut wa, &s.q, &f, Frame::World, Load::default()).unwrap().clone();
        let b = joint_torques(mdh, &mut wb, &s.q, &f, Frame::World, Load::default()).unwrap().clone();
        prop_assert!((&a - &b).amax() < 1e-9 * (1.0 + a.amax()), "tau {a} vs {b}");
        prop_assert!((&wa.gravity - &wb.gravity).amax() < 1e-9 * (1.0 + wa.gravity.amax()), "G");
    }

    #[test]
    fn ik_reaches_what_it_claims(s in arm()) {
        for robot in robots(&s) {
            let mut ws = Workspace::new(&robot);
            let mut iws = IkWorkspace::new(&robot);
            let target = *forward_kinematics(&robot, &mut ws, &s.q).unwrap();
            let opts = IkOptions { restarts: 3, ..IkOptions::default() };
            let mut q = vec![0.0; robot.dof()];
            if ik::solve(&robot, &mut ws, &mut iws, &target, &opts, &mut q).is_ok() {
                let (pe, oe) = ik::residual(&robot, &mut ws, &target, &q);
                prop_assert!(pe < 1e-9 && oe < 1e-9, "{}: residual {pe} m, {oe} rad", robot.convention);
            }
        }
    }
}

//! Inverse kinematics round trips on every built-in robot: random reachable q -> fk -> ik
//! must return joint values whose fk matches the target; closed form and numerical agree.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::Isometry3;
use statics::algo::fk::forward_kinematics;
use statics::algo::ik::{self, Elbow, IkOptions, IkWorkspace};
use statics::load::builtin;
use statics::model::{Robot, Workspace};

mod common;
use common::Rng;

/// Task-space agreement of two poses: position to 1e-9 m, orientation to 1e-9 rad, on the
/// robot's task components.
fn assert_same_task_pose(robot: &Robot, a: &Isometry3<f64>, b: &Isometry3<f64>, what: &str) {
    let dp = a.translation.vector - b.translation.vector;
    let dr = (a.rotation * b.rotation.inverse()).scaled_axis();
    for c in robot.task_space.components() {
        let r = c.row();
        let err = if r < 3 { dp[r] } else { dr[r - 3] };
        assert!(err.abs() < 1e-9, "{}: {what}: {c} error {err}", robot.name);
    }
}

#[test]
fn ik_round_trips_on_every_builtin() {
    let mut rng = Rng(0x51ed_2701);
    for name in builtin::NAMES {
        let robot = builtin::load(name).unwrap();
        let mut ws = Workspace::new(&robot);
        let mut iws = IkWorkspace::new(&robot);
        let opts = IkOptions::default();
        let mut q = vec![0.0; robot.dof()];
        for trial in 0..15 {
            let q0 = rng.q(&robot);
            let target = *forward_kinematics(&robot, &mut ws, &q0).unwrap();
            ik::solve(&robot, &mut ws, &mut iws, &target, &opts, &mut q)
                .unwrap_or_else(|e| panic!("{name} trial {trial} q0={q0:?}: {e}"));
            let reached = *forward_kinematics(&robot, &mut ws, &q).unwrap();
            assert_same_task_pose(&robot, &reached, &target, &format!("trial {trial}"));
            for (j, v) in robot.joints.iter().zip(&q) {
                if let Some((lo, hi)) = j.limits {
                    assert!(*v >= lo - 1e-12 && *v <= hi + 1e-12, "{name}: {v} outside limits");
                }
            }
        }
    }
}

/// A warm start next to the answer converges to that answer (the sweep relies on it).
#[test]
fn seeded_ik_stays_on_the_seeded_branch() {
    let mut rng = Rng(77);
    for name in ["puma560", "ur5", "stanford"] {
        let robot = builtin::load(name).unwrap();
        let mut ws = Workspace::new(&robot);
        let mut iws = IkWorkspace::new(&robot);
        let mut q = vec![0.0; robot.dof()];
        for _ in 0..10 {
            let q0 = rng.q(&robot);
            let target = *forward_kinematics(&robot, &mut ws, &q0).unwrap();
            let seed: Vec<f64> = q0.iter().map(|v| v + 0.01).collect();
            let opts = IkOptions {
                seed: Some(seed),
                ..IkOptions::default()
            };
            ik::solve(&robot, &mut ws, &mut iws, &target, &opts, &mut q).unwrap();
            let mut want = q0.clone();
            ik::normalize(&robot, &mut want);
            for (a, b) in q.iter().zip(&want) {
                assert!((a - b).abs() < 1e-7, "{name}: {q:?} vs {want:?}");
            }
        }
    }
}

#[test]
fn closed_form_and_numerical_agree_on_planar_arms() {
    let mut rng = Rng(5);
    for name in ["planar-3r", "vertical-2r"] {
        let robot = builtin::load(name).unwrap();
        let mut ws = Workspace::new(&robot);
        let mut iws = IkWorkspace::new(&robot);
        assert!(iws.closed_form(), "{name}");
        let mut numeric = vec![0.0; robot.dof()];
        for _ in 0..20 {
            let q0 = rng.q(&robot);
            let target = *forward_kinematics(&robot, &mut ws, &q0).unwrap();
            let closed = ik::solve_all(&robot, &mut ws, &mut iws, &target, &IkOptions::default()).unwrap();
            ik::solve_numerically(&robot, &mut ws, &target, &IkOptions::default(), &mut numeric).unwrap();
            let matches = closed
                .iter()
                .any(|s| s.q.iter().zip(&numeric).all(|(a, b)| (a - b).abs() < 1e-7));
            assert!(
                matches,
                "{name}: numerical {numeric:?} is neither closed-form branch {closed:?}"
            );
            // And the generated q is one of the two branches.
            let mut q0n = q0.clone();
            ik::normalize(&robot, &mut q0n);
            assert!(closed
                .iter()
                .any(|s| s.q.iter().zip(&q0n).all(|(a, b)| (a - b).abs() < 1e-7)));
        }
    }
}

#[test]
fn elbow_up_is_the_branch_of_example_a() {
    let robot = builtin::load("planar-3r").unwrap();
    let mut ws = Workspace::new(&robot);
    let mut iws = IkWorkspace::new(&robot);
    let target = Isometry3::from_parts(
        nalgebra::Translation3::new(0.6, 0.0, 0.0),
        nalgebra::UnitQuaternion::from_axis_angle(&nalgebra::Vector3::z_axis(), -90_f64.to_radians()),
    );
    let mut q = [0.0; 3];
    for (elbow, sign) in [(Elbow::Up, -1.0), (Elbow::Down, 1.0)] {
        let opts = IkOptions {
            elbow,
            ..IkOptions::default()
        };
        ik::solve(&robot, &mut ws, &mut iws, &target, &opts, &mut q).unwrap();
        assert_eq!(q[1].signum(), sign);
    }
}

#[test]
fn unreachable_pose_is_an_error_not_a_wrong_answer() {
    for name in ["puma560", "planar-pr", "vertical-2r"] {
        let robot = builtin::load(name).unwrap();
        let mut ws = Workspace::new(&robot);
        let mut iws = IkWorkspace::new(&robot);
        let target = Isometry3::translation(5.0, 0.0, 0.3);
        let mut q = vec![0.0; robot.dof()];
        let r = ik::solve(&robot, &mut ws, &mut iws, &target, &IkOptions::default(), &mut q);
        assert!(r.is_err(), "{name}: {q:?}");
    }
}

/// `ik` lists first, and marks `chosen`, the solution that `torques --pose` (and every other
/// command) uses for the same pose and options; the others are not chosen.
#[test]
fn ik_marks_the_solution_the_other_commands_use() {
    for (robot, pose, extra) in [
        ("planar-3r", "x=0.6,y=0,phi=-90", ""),
        ("planar-3r", "x=0.6,y=0,phi=-90", " --elbow down"),
        ("puma560", "x=0.4,y=0.1,z=0.3,roll=0,pitch=90,yaw=0", ""),
        ("ur5", "x=0.3,y=0.2,z=0.4,roll=180,pitch=0,yaw=30", ""),
    ] {
        let ik = common::json_line(&format!("ik --robot {robot} --pose {pose}{extra} --format json"));
        let list = ik.as_array().unwrap();
        assert!(list.len() > 1, "{robot}: {ik}");
        assert_eq!(list[0]["chosen"], true, "{robot}{extra}: {ik}");
        assert!(
            list[1..].iter().all(|s| s["chosen"] == false),
            "{robot}{extra}: {ik}"
        );
        let t = common::json_line(&format!(
            "torques --robot {robot} --pose {pose}{extra} --format json"
        ));
        for i in 1..=list[0]
            .as_object()
            .unwrap()
            .keys()
            .filter(|k| k.starts_with('q'))
            .count()
        {
            let (a, b) = (
                list[0][format!("q{i}")].as_f64().unwrap(),
                t[format!("q{i}")].as_f64().unwrap(),
            );
            let d = (a - b).rem_euclid(360.0);
            assert!(d.min(360.0 - d) < 1e-6, "{robot}{extra} q{i}: {a} vs {b}");
        }
    }
}

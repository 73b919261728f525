//! Inverse kinematics by decomposition: the complete solution sets of 100 poses of four 6R
//! arms against EAIK, an independent solver (tests/data/ik_reference.json, written by
//! scripts/ik_reference.py), random poses whose every solution reaches them, the numerical
//! solver's solutions among them, the chosen-solution rule, and singular poses.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion};
use statics::algo::fk::forward_kinematics;
use statics::algo::ik::analytic::{Analytic, Class, Solutions};
use statics::algo::ik::{self, choice, IkOptions, IkWorkspace};
use statics::load::{resolve, ChainChoice};
use statics::model::{Robot, Workspace};

mod common;
use common::Rng;

fn robot(spec: &str) -> Robot {
    resolve(spec, &ChainChoice::default()).unwrap().robot
}

fn wrapped(x: f64) -> f64 {
    let t = x.rem_euclid(std::f64::consts::TAU);
    if t > std::f64::consts::PI {
        t - std::f64::consts::TAU
    } else {
        t
    }
}

/// Equal joint by joint modulo a turn.
fn same(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| wrapped(x - y).abs() < tol)
}

/// Position and orientation distance between two poses.
fn pose_error(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    (
        (a.translation.vector - b.translation.vector).norm(),
        a.rotation.angle_to(&b.rotation),
    )
}

fn reaches(robot: &Robot, ws: &mut Workspace, q: &[f64], target: &Isometry3<f64>) -> bool {
    let at = *forward_kinematics(robot, ws, q).unwrap();
    let (p, o) = pose_error(&at, target);
    p < 1e-10 && o < 1e-10
}

#[test]
fn each_arm_gets_its_class() {
    let class = |spec: &str| Analytic::from_robot(&robot(spec)).map(|a| a.class);
    assert_eq!(class("ur5"), Some(Class::ThreeParallel));
    assert_eq!(class("robots/ur5.urdf"), Some(Class::ThreeParallel));
    for spherical in [
        "puma560",
        "robots/kr6-like.yaml",
        "robots/irb120-like.yaml",
        "robots/puma560.xml",
    ] {
        assert_eq!(class(spherical), Some(Class::SphericalWrist), "{spherical}");
    }
    // A prismatic joint, a planar arm: no decomposition, the numerical solver stays.
    for other in ["stanford", "planar-3r", "vertical-2r"] {
        assert_eq!(class(other), None, "{other}");
    }
}

/// The reference's poses, its solution sets and ours, limits not applied: the same sets.
#[test]
fn solution_sets_equal_an_independent_solver() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/ik_reference.json"
    ))
    .unwrap();
    let data: serde_json::Value = serde_json::from_str(&text).unwrap();
    let mut total = 0;
    for case in data["robots"].as_array().unwrap() {
        let spec = case["robot"].as_str().unwrap();
        let arm = robot(spec);
        let solver = Analytic::from_robot(&arm).unwrap();
        let mut ws = Workspace::new(&arm);
        let mut ours = Solutions::default();
        for (k, pose) in case["poses"].as_array().unwrap().iter().enumerate() {
            let m: Vec<f64> = pose["pose"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            let r = Matrix3::new(m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]);
            let target = Isometry3::from_parts(
                Translation3::new(m[3], m[7], m[11]),
                UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r)),
            );
            let q0: Vec<f64> = pose["q0"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            // The reference's forward kinematics is ours: the same arm.
            assert!(reaches(&arm, &mut ws, &q0, &target), "{spec} pose {k}");
            let theirs: Vec<Vec<f64>> = pose["solutions"]
                .as_array()
                .unwrap()
                .iter()
                .map(|s| {
                    s.as_array()
                        .unwrap()
                        .iter()
                        .map(|v| v.as_f64().unwrap())
                        .collect()
                })
                .collect();
            solver.solve(&target, &mut ours);
            assert!(!ours.singular, "{spec} pose {k}");
            for q in &ours.q {
                assert!(reaches(&arm, &mut ws, q, &target), "{spec} pose {k}: {q:?}");
            }
            assert_eq!(
                ours.q.len(),
                theirs.len(),
                "{spec} pose {k}: {:?} vs {theirs:?}",
                ours.q
            );
            for t in &theirs {
                assert!(
                    ours.q.iter().any(|q| same(q, t, 1e-8)),
                    "{spec} pose {k}: {t:?} missing"
                );
            }
            assert!(
                ours.q.iter().any(|q| same(q, &q0, 1e-8)),
                "{spec} pose {k}: q0 missing"
            );
            total += theirs.len();
        }
    }
    assert!(total >= 700, "{total} solutions compared");
}

/// Within the limits: every solution reaches the pose, the configuration the pose came
/// from is among them, and so is every solution the numerical solver finds.
#[test]
fn random_poses_within_limits_and_the_numerical_solver() {
    let mut rng = Rng(0x1c0_ffee);
    for spec in [
        "ur5",
        "puma560",
        "robots/kr6-like.yaml",
        "robots/irb120-like.yaml",
    ] {
        let arm = robot(spec);
        let mut ws = Workspace::new(&arm);
        let mut iws = IkWorkspace::new(&arm);
        assert!(iws.closed_form());
        for k in 0..40 {
            let q0 = rng.q(&arm);
            let target = *forward_kinematics(&arm, &mut ws, &q0).unwrap();
            let all = ik::solve_all(&arm, &mut ws, &mut iws, &target, &IkOptions::default()).unwrap();
            assert!(all.len() <= 8);
            for s in &all {
                assert!(reaches(&arm, &mut ws, &s.q, &target), "{spec} {k}");
                assert!(arm.within_limits(&s.q), "{spec} {k}: {:?}", s.q);
            }
            assert!(
                all.iter().any(|s| same(&s.q, &q0, 1e-8)),
                "{spec} {k}: q0 {q0:?} not in {all:?}"
            );
            if k < 6 {
                let opts = IkOptions {
                    max_solutions: 16,
                    ..IkOptions::default()
                };
                let numeric = numeric_solutions(&arm, &mut ws, &target, &opts);
                for n in &numeric {
                    assert!(
                        all.iter().any(|s| same(&s.q, n, 1e-6)),
                        "{spec} {k}: numerical {n:?} missing"
                    );
                }
            }
        }
    }
}

/// Every distinct solution the multi-start numerical solver converges to.
fn numeric_solutions(
    arm: &Robot,
    ws: &mut Workspace,
    target: &Isometry3<f64>,
    opts: &IkOptions,
) -> Vec<Vec<f64>> {
    let mut out: Vec<Vec<f64>> = Vec::new();
    let mut q = vec![0.0; arm.dof()];
    let mut rng = Rng(7);
    for _ in 0..24 {
        let seed = rng.q(arm);
        let o = IkOptions {
            seed: Some(seed),
            strategy: ik::Strategy::Continue,
            restarts: 0,
            ..opts.clone()
        };
        if ik::solve_numerically(arm, ws, target, &o, &mut q).is_ok()
            && !out.iter().any(|f| same(f, &q, 1e-6))
        {
            out.push(q.clone());
        }
    }
    out
}

/// The chosen solution is the one nearest the seed (else the home configuration), and it is
/// the one the numerical solver chose wherever that found it.
#[test]
fn the_chosen_solution_is_the_nearest() {
    let mut rng = Rng(0xc405e);
    for spec in ["ur5", "puma560"] {
        let arm = robot(spec);
        let mut ws = Workspace::new(&arm);
        let mut iws = IkWorkspace::new(&arm);
        let mut q = vec![0.0; 6];
        let mut numeric = vec![0.0; 6];
        for _ in 0..8 {
            let q0 = rng.q(&arm);
            let target = *forward_kinematics(&arm, &mut ws, &q0).unwrap();
            let all = ik::solve_all(&arm, &mut ws, &mut iws, &target, &IkOptions::default()).unwrap();
            ik::solve(&arm, &mut ws, &mut iws, &target, &IkOptions::default(), &mut q).unwrap();
            let zeros = [0.0; 6];
            let best = all
                .iter()
                .min_by(|a, b| {
                    choice::distance(&arm, &a.q, &zeros).total_cmp(&choice::distance(&arm, &b.q, &zeros))
                })
                .unwrap();
            assert!(same(&q, &best.q, 1e-12));
            if ik::solve_numerically(&arm, &mut ws, &target, &IkOptions::default(), &mut numeric).is_ok() {
                assert!(same(&q, &numeric, 1e-6), "{spec}: {q:?} vs numerical {numeric:?}");
            }
            // With a seed near one solution, that one.
            let seeded = IkOptions {
                seed: Some(all[all.len() - 1].q.iter().map(|v| v + 0.02).collect()),
                ..IkOptions::default()
            };
            ik::solve(&arm, &mut ws, &mut iws, &target, &seeded, &mut q).unwrap();
            assert!(same(&q, &all[all.len() - 1].q, 1e-12));
        }
    }
}

/// Wrist aligned (q5 = 0) and the wrist centre on the first axis: said singular, and every
/// representative still reaches the pose.
#[test]
fn singular_poses_give_representatives_and_say_so() {
    // The joints a family keeps: with q5 = 0 a spherical wrist turns q4 against q6 only; on
    // the UR5 axis 6 then lies parallel to axes 2-4, and q2..q4 move with q6.
    for (spec, q0, kept) in [
        ("ur5", [0.3, -1.0, 1.2, -0.4, 0.0, 0.5], &[0, 4][..]),
        ("puma560", [0.3, 0.8, -1.0, 0.4, 0.0, 0.5], &[0, 1, 2, 4][..]),
        (
            "robots/kr6-like.yaml",
            [0.2, -0.5, 0.4, 0.6, 0.0, 0.1],
            &[0, 1, 2, 4][..],
        ),
    ] {
        let arm = robot(spec);
        let solver = Analytic::from_robot(&arm).unwrap();
        let mut ws = Workspace::new(&arm);
        let target = *forward_kinematics(&arm, &mut ws, &q0).unwrap();
        let mut out = Solutions::default();
        solver.solve(&target, &mut out);
        assert!(out.singular, "{spec}");
        assert!(!out.q.is_empty());
        for q in &out.q {
            assert!(reaches(&arm, &mut ws, q, &target), "{spec}: {q:?}");
        }
        // The family of q0 is represented.
        assert!(
            out.q
                .iter()
                .any(|q| kept.iter().all(|&i| wrapped(q[i] - q0[i]).abs() < 1e-7)),
            "{spec}: {:?}",
            out.q
        );
    }
}

#[test]
fn the_cli_says_a_singular_pose_is_singular() {
    let pose = common::json(&[
        "fk",
        "--robot",
        "ur5",
        "--q",
        "10,-60,80,-30,0,20",
        "--format",
        "json",
    ]);
    let text: Vec<String> = ["x", "y", "z", "roll", "pitch", "yaw"]
        .iter()
        .map(|k| format!("{k}={}", pose[*k].as_f64().unwrap()))
        .collect();
    let out = common::run(&["ik", "--robot", "ur5", "--pose", &text.join(",")]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(out.stderr.contains("the pose is singular"), "{}", out.stderr);
    assert!(out.stdout.contains("(closed form)"));
}

#[test]
fn check_names_the_method_each_robot_gets() {
    let method = |spec: &str| {
        let out = common::run(&["check", "--robot", spec]);
        assert_eq!(out.code, 0, "{}", out.stderr);
        let line = out.stdout.lines().find(|l| l.starts_with("inverse kinematics: "));
        line.unwrap_or_else(|| panic!("{spec}: no method line in\n{}", out.stdout))
            .to_string()
    };
    assert!(method("puma560").contains("by subproblems (a spherical wrist,"));
    assert!(method("ur5").contains("by subproblems (axes 2-4 parallel"));
    assert!(method("planar-3r").contains("planar arm"));
    assert!(method("stanford").contains("numerical search"));
}

/// The chosen solution (what `torques --pose`, sweeps and batch rows use) is the nearest to
/// the reference of all the solutions that pass, whether found by checking every one or by
/// checking the nearest first: the same bits on random poses, limits applied, with and
/// without a seed, brute force by distance over the full set.
#[test]
fn the_chosen_solution_is_the_nearest_of_every_solution() {
    let mut rng = Rng(0x5eed_1234_abcd_0042);
    for spec in ["puma560", "ur5", "robots/kr6-like.yaml"] {
        let robot = robot(spec);
        let mut ws = Workspace::new(&robot);
        let mut iws = IkWorkspace::new(&robot);
        for k in 0..300 {
            let q0: Vec<f64> = (0..6)
                .map(|_| (rng.next() - 0.5) * 2.0 * std::f64::consts::PI)
                .collect();
            let target = *forward_kinematics(&robot, &mut ws, &q0).unwrap();
            let seed: Option<Vec<f64>> =
                (k % 2 == 1).then(|| (0..6).map(|_| (rng.next() - 0.5) * 6.0).collect());
            let opts = IkOptions {
                seed: seed.clone(),
                ..IkOptions::default()
            };
            let every = ik::solve_all(&robot, &mut ws, &mut iws, &target, &opts);
            let mut q = vec![0.0; 6];
            let one = ik::solve(&robot, &mut ws, &mut iws, &target, &opts, &mut q);
            match every {
                Ok(every) => {
                    one.unwrap();
                    let zeros = [0.0; 6];
                    let reference = seed.as_deref().unwrap_or(&zeros);
                    let best = every
                        .iter()
                        .min_by(|a, b| {
                            choice::distance(&robot, &a.q, reference)
                                .total_cmp(&choice::distance(&robot, &b.q, reference))
                        })
                        .unwrap();
                    assert_eq!(q, best.q, "{spec} pose {k}");
                }
                Err(_) => assert!(one.is_err(), "{spec} pose {k}"),
            }
        }
    }
}

//! Tool loads: the load diagram's hand numbers, its closed-form worst direction against a
//! brute force over directions, the load check's over-range search against random
//! configurations, and load files against the single payload they add up to.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use statics::algo::gravity::gravity_torques_of;
use statics::algo::tool_load::{self, Body};
use statics::model::{Robot, Workspace};

const MASSLESS: &str = "tests/data/vertical-2r-massless.yaml";

fn write(dir: &tempfile::TempDir, name: &str, text: &str) -> String {
    let path = dir.path().join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// The reference's hand case: m*(r) = min(60 / (9.81 (1 + r)), 20 / (9.81 (0.5 + r))),
/// joint 2 governing, at q = (0, 0) and over the whole range alike.
#[test]
fn the_hand_load_diagram() {
    let dir = tempfile::tempdir().unwrap();
    let poses = write(&dir, "p.csv", "q1,q2\n0,0\n");
    let hand = |r: f64| (60.0 / (9.81 * (1.0 + r))).min(20.0 / (9.81 * (0.5 + r)));
    for source in [vec!["--poses", poses.as_str()], vec!["--over-range", "500"]] {
        let mut args = vec![
            "load-diagram",
            "--robot",
            MASSLESS,
            "--radial",
            "0,0.25,0.5",
            "--axial",
            "0",
            "--format",
            "json",
        ];
        args.extend(&source);
        let doc = common::json(&args);
        let rows = doc["rows"].as_array().unwrap();
        assert_eq!(rows.len(), 3);
        for (row, r) in rows.iter().zip([0.0, 0.25, 0.5]) {
            let m = row["max_payload"].as_f64().unwrap();
            assert!(
                (m - hand(r)).abs() < 1e-12,
                "{source:?} r = {r}: {m} vs {}",
                hand(r)
            );
            assert_eq!(row["governing_joint"], 2);
        }
        assert!((hand(0.0) - 4.077).abs() < 5e-4 && (hand(0.5) - 2.039).abs() < 5e-4);
    }
}

fn loaded(spec: &str) -> Robot {
    statics::load::resolve(spec, &Default::default()).unwrap().robot
}

/// The largest payload at one offset direction, from the torques of the payload placed
/// there (no per-kg decomposition): each limited joint's margin over its torque per kg.
fn at_direction(robot: &Robot, ws: &mut Workspace, poses: &[Vec<f64>], c: [f64; 3]) -> f64 {
    let mut best = f64::INFINITY;
    for q in poses {
        statics::forward_kinematics(robot, ws, q).unwrap();
        gravity_torques_of(robot, ws, 0.0, &[0.0; 3]);
        let arm = ws.gravity.clone();
        gravity_torques_of(robot, ws, 1.0, &c);
        for (j, joint) in robot.joints.iter().enumerate() {
            let Some((lo, hi)) = joint.effort_range() else {
                continue;
            };
            let per_kg = ws.gravity[j] - arm[j];
            let m = if per_kg > 0.0 {
                (hi - arm[j]) / per_kg
            } else if per_kg < 0.0 {
                (lo - arm[j]) / per_kg
            } else {
                f64::INFINITY
            };
            best = best.min(m);
        }
    }
    best
}

/// Every cell of a UR5 diagram over a pose set, against the least over 3,600 directions of
/// the radial offset: never below the closed form, and as close as the directions' spacing
/// allows (the worst direction falls between two of them: a relative gap below
/// (pi / 3600)^2 / 2 times the radial share).
#[test]
fn the_worst_direction_in_closed_form_matches_a_brute_force() {
    let robot = loaded("robots/ur5.yaml");
    let mut ws = Workspace::new(&robot);
    let mut rng = common::Rng(0x5eed);
    let poses: Vec<Vec<f64>> = (0..12).map(|_| rng.q(&robot)).collect();
    let loads: Vec<_> = poses
        .iter()
        .map(|q| tool_load::pose_loads(&robot, &mut ws, q, (0.0, [0.0; 3])).unwrap())
        .collect();
    for (r, z) in [(0.0, 0.0), (0.05, 0.0), (0.12, 0.1), (0.3, -0.05), (0.2, 0.25)] {
        let closed = tool_load::cell(&robot, &loads, r, z, 1.0).max_payload;
        let brute = (0..3600)
            .map(|k| {
                let psi = std::f64::consts::TAU * k as f64 / 3600.0;
                at_direction(&robot, &mut ws, &poses, [r * psi.cos(), r * psi.sin(), z])
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            brute >= closed * (1.0 - 1e-12),
            "r {r} z {z}: brute {brute} below closed {closed}"
        );
        assert!(
            brute - closed <= 1e-6 * closed,
            "r {r} z {z}: brute {brute}, closed {closed}"
        );
    }
}

/// The over-range search is never less severe than any of 5,000 random configurations.
#[test]
fn the_over_range_check_bounds_random_configurations() {
    let dir = tempfile::tempdir().unwrap();
    let load = write(&dir, "tool.yaml", "bodies:\n  - {name: gripper, mass: 1.2, com: [0, 0, 0.06]}\n  - {name: part, mass: 0.8, com: [0.02, 0, 0.15]}\n");
    let doc = common::json(&[
        "load-check",
        "--robot",
        "robots/ur5.yaml",
        "--load",
        &load,
        "--over-range",
        "3000",
        "--rad",
        "--format",
        "json",
    ]);
    let robot = loaded("robots/ur5.yaml");
    let bodies = statics::load::tool_load::read(std::path::Path::new(&load)).unwrap();
    let combined = tool_load::combined(&bodies);
    let mut rng = common::Rng(0xabcdef);
    let random: Vec<Vec<f64>> = (0..5000).map(|_| rng.q(&robot)).collect();
    let worst = tool_load::check(&robot, &random, combined, 1.0).unwrap();
    let mut ws = Workspace::new(&robot);
    for j in doc["joints"].as_array().unwrap() {
        let i = j["joint"].as_u64().unwrap() as usize - 1;
        let reported = j["utilisation"].as_f64().unwrap();
        let w = worst[i].as_ref().unwrap();
        assert!(
            reported >= w.utilisation - 1e-12,
            "joint {}: {reported} < random {}",
            i + 1,
            w.utilisation
        );
        // The configuration reported reproduces the utilisation reported.
        let q: Vec<f64> = j["q"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let u = tool_load::utilisations(&robot, &mut ws, &q, combined, 1.0).unwrap()[i]
            .unwrap()
            .0;
        assert!((u - reported).abs() < 1e-12, "joint {}: {u} vs {reported}", i + 1);
    }
}

/// A load of two bodies checks as the one payload they add up to, and the torque a check
/// reports is the one `torques --payload` gives at its configuration.
#[test]
fn a_load_file_is_the_payload_it_adds_up_to() {
    let dir = tempfile::tempdir().unwrap();
    let two = write(&dir, "two.yaml", "bodies:\n  - {name: gripper, mass: 1.2, com: [0, 0, 0.03], at: [0, 0, 0.03]}\n  - {name: part, mass: 0.8, com: [0.02, 0, 0.15]}\n");
    let one = write(
        &dir,
        "one.yaml",
        "bodies:\n  - {name: all, mass: 2.0, com: [0.008, 0, 0.096]}\n",
    );
    let poses = write(
        &dir,
        "p.csv",
        "q1,q2,q3,q4,q5,q6\n10,-60,80,-30,45,20\n-45,-100,30,60,-90,0\n",
    );
    let check = |load: &str| {
        common::json(&[
            "load-check",
            "--robot",
            "robots/ur5.yaml",
            "--load",
            load,
            "--poses",
            &poses,
            "--format",
            "json",
        ])
    };
    let (a, b) = (check(&two), check(&one));
    assert!((a["combined_mass"].as_f64().unwrap() - 2.0).abs() < 1e-15);
    for (x, y) in a["joints"]
        .as_array()
        .unwrap()
        .iter()
        .zip(b["joints"].as_array().unwrap())
    {
        let (u, v) = (
            x["utilisation"].as_f64().unwrap(),
            y["utilisation"].as_f64().unwrap(),
        );
        assert!((u - v).abs() < 1e-12, "{u} vs {v}");
        assert_eq!(x["q"], y["q"]);
        let q: Vec<String> = x["q"].as_array().unwrap().iter().map(|v| v.to_string()).collect();
        let t = common::json(&[
            "torques",
            "--robot",
            "robots/ur5.yaml",
            "--q",
            &q.join(","),
            "--payload",
            "2",
            "--payload-com",
            "0.008,0,0.096",
            "--format",
            "json",
        ]);
        let k = x["joint"].as_u64().unwrap();
        let tau = t[format!("tau{k}")].as_f64().unwrap();
        assert!(
            (tau - x["tau"].as_f64().unwrap()).abs() < 1e-9,
            "joint {k}: {tau} vs {}",
            x["tau"]
        );
    }
}

#[test]
fn strict_margin_and_bad_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let load = write(
        &dir,
        "tool.yaml",
        "bodies:\n  - {name: part, mass: 2.0, com: [0.008, 0, 0.096]}\n",
    );
    // 2 kg at 0.508 m asks 9.967 N m of the elbow (20 N m): 2.5 times is 124.6 %.
    let ok = common::run(&["load-check", "--robot", MASSLESS, "--load", &load, "--strict"]);
    assert_eq!(ok.code, 0, "{}", ok.stderr);
    assert!(
        ok.stdout.contains("49.8 %") && ok.stdout.contains("governing joint: 2 (elbow)"),
        "{}",
        ok.stdout
    );
    let over = common::run(&[
        "load-check",
        "--robot",
        MASSLESS,
        "--load",
        &load,
        "--margin",
        "2.5",
        "--strict",
    ]);
    assert_eq!(over.code, 1);
    assert!(
        over.stderr
            .contains("joint 2 (elbow) exceeds its effort range with this load: 124.6 %"),
        "{}",
        over.stderr
    );
    for (args, words) in [
        (
            vec!["--margin", "0.5"],
            "--margin: 0.5 must be a finite factor >= 1",
        ),
        (vec!["--over-range", "0"], "--over-range: 0 configurations"),
    ] {
        let mut all = vec!["load-check", "--robot", MASSLESS, "--load", &load];
        all.extend(&args);
        let out = common::run(&all);
        assert_eq!(out.code, 1, "{args:?}");
        assert!(out.stderr.contains(words), "{}", out.stderr);
    }
    let out = common::run(&["load-check", "--robot", "puma560", "--load", &load]);
    assert!(
        out.stderr.contains("no joint with an effort limit"),
        "{}",
        out.stderr
    );
    let out = common::run(&["load-diagram", "--robot", MASSLESS, "--radial", "-0.1,0.2"]);
    assert!(
        out.stderr.contains("a radial offset is a distance"),
        "{}",
        out.stderr
    );
    let bad = write(&dir, "bad.yaml", "bodies:\n  - {name: part, mass: -2}\n");
    let out = common::run(&["load-check", "--robot", MASSLESS, "--load", &bad]);
    assert!(
        out.stderr.contains("bodies[0] (part): mass -2 kg is not a mass"),
        "{}",
        out.stderr
    );
}

/// The massless combination helper agrees with the one of the library under test only by
/// the definition of a centre of mass, written out here.
#[test]
fn combined_centre_of_mass_by_hand() {
    let bodies = [
        Body {
            name: "a".into(),
            mass: 3.0,
            com: [1.0, 0.0, 0.0],
        },
        Body {
            name: "b".into(),
            mass: 1.0,
            com: [0.0, 2.0, -4.0],
        },
    ];
    assert_eq!(tool_load::combined(&bodies), (4.0, [0.75, 0.5, -1.0]));
}

/// `--load FILE` wherever `--payload` is taken: the reference's gripper (1.2 kg at (0, 0,
/// 0.06)) and part (0.8 kg at (0.02, 0, 0.15)) make 2.0 kg at (0.008, 0, 0.096) by hand,
/// and every command (and a spec entry) gives what that single payload gives, bit for bit.
#[test]
fn a_load_file_is_the_payload_it_adds_up_to_everywhere() {
    let dir = tempfile::tempdir().unwrap();
    let load = write(
        &dir,
        "tool.yaml",
        "bodies:\n  - {name: gripper, mass: 1.2, com: [0, 0, 0.06]}\n  - {name: part, mass: 0.8, com: [0.02, 0, 0.15]}\n",
    );
    let (mass, com) = (
        1.2 + 0.8,
        [0.8 * 0.02 / 2.0, 0.0, (1.2 * 0.06 + 0.8 * 0.15) / 2.0],
    );
    let payload = [
        "--payload".to_string(),
        mass.to_string(),
        "--payload-com".into(),
        format!("{},{},{}", com[0], com[1], com[2]),
    ];
    let q = ["--robot", "ur5", "--q", "10,-60,80,-100,-90,20"];
    let commands: [&[&str]; 4] = [
        &["torques"],
        &["capacity", "--direction", "fz=-1"],
        &["polytope"],
        &[
            "sweep",
            "--vary",
            "q2=-90:0",
            "--points",
            "5",
            "--q",
            "10,-60,80,-100,-90,20",
        ],
    ];
    for cmd in commands {
        let base: Vec<&str> = if cmd[0] == "sweep" {
            let mut v = cmd.to_vec();
            v.extend(["--robot", "ur5"]);
            v
        } else {
            cmd.iter().copied().chain(q).collect()
        };
        let with_file = common::run(&[&base[..], &["--load", &load, "--format", "json"]].concat());
        assert_eq!(with_file.code, 0, "{cmd:?}: {}", with_file.stderr);
        assert!(
            with_file.stderr.contains("2 kg centred at (0.008, 0, 0.096) m from the tool point, tool axes (2 bodies combined: gripper, part)"),
            "{}",
            with_file.stderr
        );
        let payload: Vec<&str> = payload.iter().map(String::as_str).collect();
        let given = common::run(&[&base[..], &payload[..], &["--format", "json"]].concat());
        assert_eq!(given.code, 0, "{cmd:?}: {}", given.stderr);
        assert_eq!(with_file.stdout, given.stdout, "{cmd:?}");
    }
    let both = common::run(&[
        "torques",
        "--robot",
        "ur5",
        "--q",
        "0,0,0,0,0,0",
        "--load",
        &load,
        "--payload",
        "1",
    ]);
    assert_eq!(both.code, 2, "{}", both.stderr);
    // A spec's `load:` is read beside the spec, and means the same.
    std::fs::write(
        dir.path().join("s.yaml"),
        format!(
            "robot: ur5\nqueries:\n  - name: file\n    torques: {{q: [10, -60, 80, -100, -90, 20], load: tool.yaml}}\n  \
             - name: payload\n    torques: {{q: [10, -60, 80, -100, -90, 20], payload: {mass}, payload_com: [{}, {}, {}]}}\n",
            com[0], com[1], com[2]
        ),
    )
    .unwrap();
    let v = common::json(&[
        "run",
        dir.path().join("s.yaml").to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(v[0]["result"], v[1]["result"], "{v}");
    assert!(v[0]["result"]["tau2"].as_f64().is_some());
}

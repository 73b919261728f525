//! A SCARA's task space [x, y, z, rz]: poses by position and heading (`yaw`), solved by
//! inverse kinematics, against forward kinematics and a hand derivation of its Jacobian.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;
use common::{field, json, run};

const SCARA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/scara.yaml");
const L1: f64 = 0.325;
const L2: f64 = 0.275;

fn fk(q: &str) -> serde_json::Value {
    json(&["fk", "--robot", SCARA, "--q", q, "--format", "json"])
}

fn pose(v: &serde_json::Value, yaw: f64) -> String {
    format!(
        "x={},y={},z={},yaw={yaw}",
        field(v, "x"),
        field(v, "y"),
        field(v, "z")
    )
}

/// The difference of two angles in degrees, wrapped into (-180, 180].
fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    if d > 180.0 {
        d - 360.0
    } else {
        d
    }
}

#[test]
fn poses_with_a_heading_solve_to_configurations_that_reach_them() {
    for q in ["30,45,0.1,20", "-100,-60,0.02,170", "10,120,0.19,-300"] {
        let at = fk(q);
        // The heading by hand: the quill points down (roll 180), so yaw = q1 + q2 - q4.
        let v: Vec<f64> = q.split(',').map(|x| x.parse().unwrap()).collect();
        let yaw = v[0] + v[1] - v[3];
        assert!(angle_gap(field(&at, "yaw"), yaw).abs() < 1e-9, "{at}");
        assert!((field(&at, "roll").abs() - 180.0).abs() < 1e-9, "{at}");
        // A heading given as any of its turns is the same heading.
        for given in [yaw, yaw + 360.0] {
            let ik = json(&[
                "ik",
                "--robot",
                SCARA,
                "--pose",
                &pose(&at, given),
                "--format",
                "json",
            ]);
            let solutions = ik.as_array().unwrap();
            assert!(!solutions.is_empty(), "{ik}");
            for s in solutions {
                let qs: Vec<String> = (1..=4).map(|k| field(s, &format!("q{k}")).to_string()).collect();
                let reached = fk(&qs.join(","));
                for c in ["x", "y", "z"] {
                    assert!(
                        (field(&reached, c) - field(&at, c)).abs() < 1e-9,
                        "{q}: {c} of {s}"
                    );
                }
                assert!(
                    angle_gap(field(&reached, "yaw"), yaw).abs() < 1e-7,
                    "{q}: yaw of {s}"
                );
            }
        }
        // torques --pose answers at the solution ik marks as chosen.
        let ik = json(&[
            "ik",
            "--robot",
            SCARA,
            "--pose",
            &pose(&at, yaw),
            "--format",
            "json",
        ]);
        let chosen = ik
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["chosen"] == serde_json::Value::Bool(true))
            .unwrap()
            .clone();
        let by_pose = json(&[
            "torques",
            "--robot",
            SCARA,
            "--pose",
            &pose(&at, yaw),
            "--force",
            "fx=5,mz=0.5",
            "--format",
            "json",
        ]);
        for k in 1..=4 {
            let name = format!("q{k}");
            assert!(
                (field(&by_pose, &name) - field(&chosen, &name)).abs() < 1e-9,
                "{by_pose} vs {chosen}"
            );
        }
    }
}

#[test]
fn the_jacobian_gravity_and_manipulability_by_hand() {
    let (t1, t2) = (30f64.to_radians(), 45f64.to_radians());
    let j = json(&[
        "jacobian",
        "--robot",
        SCARA,
        "--q",
        "30,45,0.1,20",
        "--format",
        "json",
    ]);
    // Rows x, y, z, rz; columns q1..q4. The quill moves along -z0 and the wrist turns about it.
    let want = [
        [
            -L1 * t1.sin() - L2 * (t1 + t2).sin(),
            -L2 * (t1 + t2).sin(),
            0.0,
            0.0,
        ],
        [
            L1 * t1.cos() + L2 * (t1 + t2).cos(),
            L2 * (t1 + t2).cos(),
            0.0,
            0.0,
        ],
        [0.0, 0.0, -1.0, 0.0],
        [1.0, 1.0, 0.0, -1.0],
    ];
    assert_eq!(j["rows"], serde_json::json!(["x", "y", "z", "rz"]));
    for (r, row) in want.iter().enumerate() {
        for (k, w) in row.iter().enumerate() {
            let got = j["jacobian"][r][k].as_f64().unwrap();
            assert!((got - w).abs() < 1e-12, "row {r}, q{}: {j}", k + 1);
        }
    }
    // det J = det(planar 2x2) * det(diag(-1, -1)) = l1 l2 sin(q2).
    assert!(
        (field(&j, "manipulability") - L1 * L2 * t2.sin()).abs() < 1e-12,
        "{j}"
    );
    // Gravity: vertical axes carry none; the quill holds its own and the wrist's weight.
    let g = json(&[
        "torques",
        "--robot",
        SCARA,
        "--q",
        "30,45,0.1,20",
        "--format",
        "json",
    ]);
    for k in [1, 2, 4] {
        assert!(field(&g, &format!("g{k}")).abs() < 1e-12, "{g}");
    }
    assert!((field(&g, "g3") + (1.5 + 0.5) * 9.81).abs() < 1e-12, "{g}");
}

#[test]
fn sweeps_batches_and_contact_points_take_the_heading() {
    let at = fk("30,45,0.1,20");
    let rest = format!(
        "x={},y={},z={}",
        field(&at, "x"),
        field(&at, "y"),
        field(&at, "z")
    );
    let out = run(&[
        "sweep",
        "--robot",
        SCARA,
        "--vary",
        "yaw=0:90:30",
        "--pose",
        &rest,
        "--format",
        "json",
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let rows: Vec<serde_json::Value> = serde_json::from_str(&out.stdout).unwrap();
    assert_eq!(rows.len(), 4);
    for r in &rows {
        let qs: Vec<String> = (1..=4).map(|k| field(r, &format!("q{k}")).to_string()).collect();
        let reached = fk(&qs.join(","));
        assert!(
            angle_gap(field(&reached, "yaw"), field(r, "yaw")).abs() < 1e-7,
            "{r}"
        );
    }
    // Pose columns x, y, z, yaw in a batch.
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("poses.csv");
    std::fs::write(
        &log,
        format!(
            "x,y,z,yaw\n{},{},{},55\n",
            field(&at, "x"),
            field(&at, "y"),
            field(&at, "z")
        ),
    )
    .unwrap();
    let out = run(&[
        "torques",
        "--robot",
        SCARA,
        "--format",
        "json",
        "--input",
        log.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let rows: Vec<serde_json::Value> = serde_json::from_str(&out.stdout).unwrap();
    let qs: Vec<String> = (1..=4)
        .map(|k| field(&rows[0], &format!("q{k}")).to_string())
        .collect();
    let reached = fk(&qs.join(","));
    assert!(
        angle_gap(field(&reached, "yaw"), 55.0).abs() < 1e-7,
        "{}",
        rows[0]
    );
    assert!(
        (field(&reached, "x") - field(&at, "x")).abs() < 1e-9,
        "{}",
        rows[0]
    );
    // A contact point off the tool point with a pose: the heading fixes where it is.
    let plain = json(&[
        "torques",
        "--robot",
        SCARA,
        "--q",
        "30,45,0.1,20",
        "--force",
        "fy=10,mz=0.5",
        "--frame",
        "tool",
        "--format",
        "json",
    ]);
    let moved = json(&[
        "torques",
        "--robot",
        SCARA,
        "--pose",
        &pose(&at, 55.0),
        "--force",
        "fy=10",
        "--frame",
        "tool",
        "--at",
        "0.05,0,0",
        "--format",
        "json",
    ]);
    // 10 N along tool y at 0.05 m along tool x is 0.5 N m about tool z at the tool point.
    for k in 1..=4 {
        let name = format!("tau{k}");
        assert!(
            (field(&moved, &name) - field(&plain, &name)).abs() < 1e-6,
            "{name}: {moved} vs {plain}"
        );
    }
    let bad = run(&[
        "torques",
        "--robot",
        SCARA,
        "--pose",
        "x=0.3,y=0.2,z=0.2,roll=180,yaw=0",
    ]);
    assert_eq!(bad.code, 1);
    assert!(
        bad.stderr.contains("'roll' is not a pose component of scara"),
        "{}",
        bad.stderr
    );
}

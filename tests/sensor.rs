//! A wrist force/torque sensor (6.4.2): readings synthesized from a known end-effector,
//! bias and contact wrench, with the sensor's orientation taken from forward kinematics of
//! the same arm with its tool at the sensor, are turned back into the contact wrench and
//! into the calibration.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::needless_range_loop
)]

mod common;
use common::{field, json, json_line, run};
use nalgebra::{Rotation3, Vector3};
use std::path::{Path, PathBuf};

const MASS: f64 = 1.5;
const COM: [f64; 3] = [0.01, 0.0, 0.04];
const BIAS: [f64; 6] = [1.0, -2.0, 0.5, 0.02, -0.01, 0.03];

/// The PUMA 560 with a sensor 5 cm out from its flange, turned 30 degrees about z; and the
/// same arm with its tool frame at the sensor instead (for the sensor's pose).
fn arms(dir: &Path) -> (PathBuf, PathBuf) {
    let base = std::fs::read_to_string("robots/puma560.yaml").unwrap();
    let with = dir.join("with-sensor.yaml");
    std::fs::write(
        &with,
        format!(
            "{base}sensor: {{xyz: [0, 0, 0.05], rpy: [0, 0, 30], load: {{mass: {MASS}, com: [{}, {}, {}]}}, bias: [{}]}}\n",
            COM[0],
            COM[1],
            COM[2],
            BIAS.map(|b| b.to_string()).join(", ")
        ),
    )
    .unwrap();
    let at = dir.join("tool-at-sensor.yaml");
    std::fs::write(
        &at,
        format!("{base}tool: {{xyz: [0, 0, 0.05], rpy: [0, 0, 30]}}\n"),
    )
    .unwrap();
    (with, at)
}

/// World pose (rotation, origin) of a robot's tool at `q`, by `fk`.
fn pose(robot: &Path, q: &str) -> (Rotation3<f64>, Vector3<f64>) {
    let v = json(&[
        "fk",
        "--robot",
        robot.to_str().unwrap(),
        "--q",
        q,
        "--format",
        "json",
    ]);
    let r = Rotation3::from_euler_angles(
        field(&v, "roll").to_radians(),
        field(&v, "pitch").to_radians(),
        field(&v, "yaw").to_radians(),
    );
    (r, Vector3::new(field(&v, "x"), field(&v, "y"), field(&v, "z")))
}

/// What the sensor reads at `q` when the tool exerts `contact` (world axes, at the tool
/// point of the arm without the sensor offset).
fn reading(with: &Path, at: &Path, q: &str, contact: [f64; 6]) -> Vec<f64> {
    let (rs, ps) = pose(at, q);
    let (_, pt) = pose(with, q);
    let g = rs.inverse() * Vector3::new(0.0, 0.0, -9.81);
    let w = g * MASS;
    let c = Vector3::from(COM);
    // The contact in sensor axes, moved to the sensor origin: M_s = M_t + p x F.
    let f = rs.inverse() * Vector3::new(contact[0], contact[1], contact[2]);
    let m_t = rs.inverse() * Vector3::new(contact[3], contact[4], contact[5]);
    let p = rs.inverse() * (pt - ps);
    let m_s = m_t + p.cross(&f);
    // R = W - F (about the sensor origin), plus the bias.
    let force = w - f;
    let moment = c.cross(&w) - m_s;
    (0..6)
        .map(|k| if k < 3 { force[k] } else { moment[k - 3] } + BIAS[k])
        .collect()
}

/// A calibration log: the free-air reading at each pose.
fn free_air(with: &Path, at: &Path, poses: &[&str]) -> String {
    let mut csv = String::from("q1,q2,q3,q4,q5,q6,fx,fy,fz,mx,my,mz\n");
    for q in poses {
        let r = reading(with, at, q, [0.0; 6]);
        let cells: Vec<String> = r.iter().map(|v| v.to_string()).collect();
        csv += &format!("{q},{}\n", cells.join(","));
    }
    csv
}

fn reading_arg(r: &[f64]) -> String {
    ["fx", "fy", "fz", "mx", "my", "mz"]
        .iter()
        .zip(r)
        .map(|(n, v)| format!("{n}={v}"))
        .collect::<Vec<_>>()
        .join(",")
}

#[test]
fn a_reading_becomes_the_contact_wrench() {
    let dir = tempfile::tempdir().unwrap();
    let (with, at) = arms(dir.path());
    for (q, contact) in [
        ("10,20,-90,20,30,40", [0.0; 6]),
        ("10,20,-90,20,30,40", [3.0, -4.0, -20.0, 0.5, 0.2, -0.3]),
        ("-40,60,-120,90,-45,10", [10.0, 0.0, 5.0, 0.0, -1.0, 0.0]),
    ] {
        let r = reading(&with, &at, q, contact);
        let v = json_line(&format!(
            "sensor --robot {} --q {q} --reading {} --format json",
            with.display(),
            reading_arg(&r)
        ));
        for (k, n) in ["fx", "fy", "fz", "mx", "my", "mz"].iter().enumerate() {
            assert!(
                (field(&v, n) - contact[k]).abs() < 1e-9,
                "{q} {n}: {v} vs {contact:?}"
            );
        }
    }
}

#[test]
fn the_end_effector_counts_in_gravity() {
    let dir = tempfile::tempdir().unwrap();
    let (with, _) = arms(dir.path());
    // The same load as a payload at a tool placed at its centre of mass (rpy 0 keeps the
    // sensor's z along the flange's; the 30 degree turn moves com_x into x and y).
    let base = std::fs::read_to_string("robots/puma560.yaml").unwrap();
    let a = 30f64.to_radians();
    let (cx, cy) = (
        COM[0] * a.cos() - COM[1] * a.sin(),
        COM[0] * a.sin() + COM[1] * a.cos(),
    );
    let payload_at = dir.path().join("payload.yaml");
    std::fs::write(
        &payload_at,
        format!("{base}tool: {{xyz: [{cx}, {cy}, {}]}}\n", 0.05 + COM[2]),
    )
    .unwrap();
    let q = "10,20,-90,20,30,40";
    let s = json_line(&format!(
        "torques --robot {} --q {q} --format json",
        with.display()
    ));
    let p = json_line(&format!(
        "torques --robot {} --q {q} --payload {MASS} --format json",
        payload_at.display()
    ));
    for k in 1..=6 {
        let n = format!("g{k}");
        assert!((field(&s, &n) - field(&p, &n)).abs() < 1e-9, "{n}: {s} vs {p}");
    }
}

/// A `sensor-calibrate` entry of a spec reads its CSV beside the spec, checks the mass and
/// the centre of mass and bias the readings were made from, and gives what its
/// command line gives.
#[test]
fn a_calibration_in_a_spec_checks_the_load_it_was_made_from() {
    let dir = tempfile::tempdir().unwrap();
    let (with, at) = arms(dir.path());
    let poses = [
        "0,0,-90,0,0,0",
        "10,20,-90,20,30,40",
        "-40,60,-120,90,-45,10",
        "90,45,-150,10,-60,-90",
    ];
    std::fs::write(dir.path().join("free-air.csv"), free_air(&with, &at, &poses)).unwrap();
    let spec = dir.path().join("s.yaml");
    std::fs::write(
        &spec,
        format!(
            "robot: with-sensor.yaml\nqueries:\n  - name: cal\n    sensor-calibrate: {{measurements: free-air.csv}}\n    \
             expect: {{mass: {MASS}, com_x: {}, com_z: {}, bias_fy: {}, tol: 1e-9}}\n",
            COM[0], COM[2], BIAS[1]
        ),
    )
    .unwrap();
    let v = json(&["run", spec.to_str().unwrap(), "--format", "json"]);
    assert_eq!(v[0]["check"]["pass"], true, "{v}");
    let direct = json(&[
        "sensor-calibrate",
        "--robot",
        with.to_str().unwrap(),
        "--measurements",
        dir.path().join("free-air.csv").to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(v[0]["result"], direct);
}

#[test]
fn calibration_recovers_bias_mass_and_centre_of_mass() {
    let dir = tempfile::tempdir().unwrap();
    let (with, at) = arms(dir.path());
    let poses = [
        "0,0,-90,0,0,0",
        "10,20,-90,20,30,40",
        "-40,60,-120,90,-45,10",
        "30,-10,-60,-70,80,20",
        "90,45,-150,10,-60,-90",
        "0,30,-90,0,90,0",
    ];
    let csv = free_air(&with, &at, &poses);
    let file = dir.path().join("free-air.csv");
    std::fs::write(&file, csv).unwrap();
    let v = json_line(&format!(
        "sensor-calibrate --robot {} --measurements {} --format json",
        with.display(),
        file.display()
    ));
    assert!((field(&v, "mass") - MASS).abs() < 1e-9, "{v}");
    for (k, n) in ["com_x", "com_y", "com_z"].iter().enumerate() {
        assert!((field(&v, n) - COM[k]).abs() < 1e-9, "{n}: {v}");
    }
    for (k, n) in ["fx", "fy", "fz", "mx", "my", "mz"].iter().enumerate() {
        assert!(
            (field(&v, &format!("bias_{n}")) - BIAS[k]).abs() < 1e-9,
            "{n}: {v}"
        );
    }
    assert!(
        field(&v, "residual_force") < 1e-9 && field(&v, "residual_moment") < 1e-9,
        "{v}"
    );
    // Turning the tool about the vertical only (joint 1 of the PUMA is vertical) shows the
    // sensor gravity from one direction: nothing can be told apart.
    let turned: Vec<String> = [0, 30, 60, 90]
        .iter()
        .map(|q1| format!("{q1},20,-90,20,30,40"))
        .collect();
    let csv = free_air(&with, &at, &turned.iter().map(String::as_str).collect::<Vec<_>>());
    std::fs::write(&file, csv).unwrap();
    let out = run(&[
        "sensor-calibrate",
        "--robot",
        with.to_str().unwrap(),
        "--measurements",
        file.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr
            .contains("turning the tool about the vertical changes nothing"),
        "{}",
        out.stderr
    );
}

#[test]
fn a_spec_entry_reads_the_sensor() {
    let dir = tempfile::tempdir().unwrap();
    let (with, at) = arms(dir.path());
    let contact = [3.0, -4.0, -20.0, 0.5, 0.2, -0.3];
    let r = reading(&with, &at, "10,20,-90,20,30,40", contact);
    let pairs: Vec<String> = ["fx", "fy", "fz", "mx", "my", "mz"]
        .iter()
        .zip(&r)
        .map(|(n, v)| format!("{n}: {v}"))
        .collect();
    let spec = dir.path().join("spec.yaml");
    std::fs::write(
        &spec,
        format!("robot: with-sensor.yaml\nqueries:\n  - name: contact\n    sensor: {{q: [10, 20, -90, 20, 30, 40], reading: {{{}}}}}\n    expect: {{fz: -20, mx: 0.5, tol: 1e-9}}\n", pairs.join(", ")),
    )
    .unwrap();
    let out = run(&["run", spec.to_str().unwrap()]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
}

#[test]
fn a_calibration_writes_the_robot_back() {
    let dir = tempfile::tempdir().unwrap();
    let (with, at) = arms(dir.path());
    let poses = [
        "0,0,-90,0,0,0",
        "10,20,-90,20,30,40",
        "-40,60,-120,90,-45,10",
        "30,-10,-60,-70,80,20",
    ];
    let csv = free_air(&with, &at, &poses);
    let file = dir.path().join("free-air.csv");
    std::fs::write(&file, csv).unwrap();
    // A robot whose sensor starts with a wrong load and no bias.
    let base = std::fs::read_to_string("robots/puma560.yaml").unwrap();
    let guess = dir.path().join("guess.yaml");
    std::fs::write(
        &guess,
        format!("{base}sensor: {{xyz: [0, 0, 0.05], rpy: [0, 0, 30], load: {{mass: 9}}}}\n"),
    )
    .unwrap();
    let out_path = dir.path().join("calibrated.yaml");
    let out = run(&[
        "sensor-calibrate",
        "--robot",
        guess.to_str().unwrap(),
        "--measurements",
        file.to_str().unwrap(),
        "-o",
        out_path.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    // The written robot reads a free-air pose as no contact at all.
    let r = reading(&with, &at, "90,45,-150,10,-60,-90", [0.0; 6]);
    let v = json_line(&format!(
        "sensor --robot {} --q 90,45,-150,10,-60,-90 --reading {} --format json",
        out_path.display(),
        reading_arg(&r)
    ));
    for n in ["fx", "fy", "fz", "mx", "my", "mz"] {
        assert!(field(&v, n).abs() < 1e-8, "{n}: {v}");
    }
    let refused = run(&[
        "sensor-calibrate",
        "--robot",
        guess.to_str().unwrap(),
        "--measurements",
        file.to_str().unwrap(),
        "-o",
        guess.to_str().unwrap(),
    ]);
    assert_eq!(refused.code, 1);
    assert!(
        refused.stderr.contains("is the robot file itself"),
        "{}",
        refused.stderr
    );
}

#[test]
fn batch_rows_read_the_sensor() {
    let dir = tempfile::tempdir().unwrap();
    let (with, at) = arms(dir.path());
    let contact = [3.0, -4.0, -20.0, 0.5, 0.2, -0.3];
    let r = reading(&with, &at, "10,20,-90,20,30,40", contact);
    let log = dir.path().join("log.csv");
    let cells: Vec<String> = r.iter().map(|v| v.to_string()).collect();
    std::fs::write(
        &log,
        format!(
            "t,q1,q2,q3,q4,q5,q6,fx,fy,fz,mx,my,mz\n0.5,10,20,-90,20,30,40,{}\n",
            cells.join(",")
        ),
    )
    .unwrap();
    let out = run(&[
        "sensor",
        "--robot",
        with.to_str().unwrap(),
        "--input",
        log.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let lines: Vec<&str> = out.stdout.lines().collect();
    assert!(
        lines[0].starts_with("t,q1,q2,q3,q4,q5,q6,input_fx,input_fy,input_fz,input_mx,input_my,input_mz,fx,"),
        "{}",
        lines[0]
    );
    let values: Vec<f64> = lines[1]
        .split(',')
        .skip(13)
        .take(6)
        .map(|c| c.parse().unwrap())
        .collect();
    for k in 0..6 {
        assert!((values[k] - contact[k]).abs() < 1e-9, "{}", lines[1]);
    }
}

/// A planar arm whose task space holds forces only: free-air readings are m g_s + b with
/// g_s = Rz(q1 + q2)^T g, worked out here by hand.
fn force_only_calibration(dir: &Path) -> (PathBuf, PathBuf) {
    let robot = dir.join("planar-sensor.yaml");
    std::fs::write(
        &robot,
        "name: planar-sensor\nconvention: planar\ngravity: [0, -9.81, 0]\njoints:\n  - {name: a, type: revolute, a: 0.4, mass: 2, com: [-0.2, 0, 0]}\n  - {name: b, type: revolute, a: 0.3, mass: 1, com: [-0.15, 0, 0]}\nsensor: {xyz: [0, 0, 0], rpy: [0, 0, 0], load: {mass: 0.4, com: [0.05, 0, 0]}, bias: [0, 0]}\n",
    )
    .unwrap();
    let (m, b) = (0.5, [0.3, -0.2]);
    let mut csv = String::from("q1,q2,fx,fy\n");
    for (q1, q2) in [(0.0, 0.0), (30.0, 45.0), (-60.0, 100.0), (120.0, -30.0)] {
        let t = f64::to_radians(q1 + q2);
        let g = [-9.81 * t.sin(), -9.81 * t.cos()];
        csv += &format!("{q1},{q2},{},{}\n", m * g[0] + b[0], m * g[1] + b[1]);
    }
    let log = dir.join("force-only.csv");
    std::fs::write(&log, csv).unwrap();
    (robot, log)
}

#[test]
fn a_force_only_calibration_keeps_the_centre_of_mass_it_cannot_see() {
    let dir = tempfile::tempdir().unwrap();
    let (robot, log) = force_only_calibration(dir.path());
    let out_path = dir.path().join("calibrated.yaml");
    let out = run(&[
        "sensor-calibrate",
        "--robot",
        robot.to_str().unwrap(),
        "--measurements",
        log.to_str().unwrap(),
        "-o",
        out_path.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stdout.contains(
            "centre of mass: not observable from force-only readings; kept [0.05, 0, 0] from the file"
        ),
        "{}",
        out.stdout
    );
    // No moment was read, so no moment residual is shown.
    assert!(!out.stdout.contains("N m"), "{}", out.stdout);
    let written: serde_yaml::Value =
        serde_yaml::from_str(&std::fs::read_to_string(&out_path).unwrap()).unwrap();
    let load = &written["sensor"]["load"];
    let com: Vec<f64> = load["com"]
        .as_sequence()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(com, vec![0.05, 0.0, 0.0]);
    assert!((load["mass"].as_f64().unwrap() - 0.5).abs() < 1e-12, "{load:?}");
    let v = json_line(&format!(
        "sensor-calibrate --robot {} --measurements {} --format json",
        robot.display(),
        log.display()
    ));
    assert!(v.get("residual_moment").is_none(), "{v}");
    assert!(v.get("com_x").is_none(), "{v}");
    assert!((field(&v, "bias_fx") - 0.3).abs() < 1e-12, "{v}");
}

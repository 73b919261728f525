//! `statics polytope` from the command line: the 2R arm worked by hand, the JSON and CSV
//! forms, a capacity along each vertex direction, the origin-outside warning and --strict,
//! and the picture written only when whole.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;
use common::{field, json, run};
use std::path::{Path, PathBuf};

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

const TWO_R: &str = "name: two-r\nconvention: planar\ngravity: [0, -9.81, 0]\njoints:\n  \
    - {name: a, type: revolute, a: 1, tau_max: 1}\n  - {name: b, type: revolute, a: 1, tau_max: 1}\n";

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// q = (0, 90 deg), unit links and limits, no gravity: tau1 = -fx + fy, tau2 = -fx, so the
/// corners are where (tau1, tau2) = (+-1, +-1).
#[test]
fn the_2r_arm_by_hand_in_json_and_csv() {
    let dir = tempfile::tempdir().unwrap();
    let arm = write(dir.path(), "two-r.yaml", TWO_R);
    let arm = arm.to_str().unwrap();
    let v = json(&[
        "polytope",
        "--robot",
        arm,
        "--q",
        "0,90",
        "--no-gravity",
        "--format",
        "json",
    ]);
    assert_eq!(v["components"], serde_json::json!(["fx", "fy"]));
    let verts: Vec<Vec<f64>> = v["vertices"].as_array().unwrap().iter().map(numbers).collect();
    let want = [[1.0, 0.0], [1.0, 2.0], [-1.0, 0.0], [-1.0, -2.0]];
    let start = verts
        .iter()
        .position(|p| (p[0] - 1.0).abs() < 1e-9 && p[1].abs() < 1e-9)
        .unwrap();
    for (k, w) in want.iter().enumerate() {
        let p = &verts[(start + k) % 4];
        assert!(
            (p[0] - w[0]).abs() < 1e-9 && (p[1] - w[1]).abs() < 1e-9,
            "{verts:?}"
        );
    }
    assert!((field(&v, "area") - 4.0).abs() < 1e-9);
    assert!((field(&v, "inscribed_radius") - 0.5_f64.sqrt()).abs() < 1e-12);
    assert!(v.get("volume").is_none());
    let faces = v["faces"].as_array().unwrap();
    let r = 0.5_f64.sqrt();
    for (f, (joint, bound, normal, offset)) in faces.iter().zip([
        (1, "upper", [-r, r], r),
        (1, "lower", [r, -r], r),
        (2, "upper", [-1.0, 0.0], 1.0),
        (2, "lower", [1.0, 0.0], 1.0),
    ]) {
        assert_eq!(f["joint"], joint);
        assert_eq!(f["bound"], bound);
        let n = numbers(&f["normal"]);
        assert!((n[0] - normal[0]).abs() < 1e-12 && (n[1] - normal[1]).abs() < 1e-12);
        assert!((field(f, "offset") - offset).abs() < 1e-12);
        assert_eq!(f["vertices"].as_array().unwrap().len(), 2);
    }
    let csv = run(&[
        "polytope",
        "--robot",
        arm,
        "--q",
        "0,90",
        "--no-gravity",
        "--format",
        "csv",
    ]);
    assert_eq!(csv.code, 0);
    let lines: Vec<&str> = csv.stdout.lines().collect();
    assert_eq!(lines[0], "vertex,fx,fy");
    assert_eq!(lines.len(), 5);
}

/// `capacity` along the direction of each vertex reaches exactly that vertex: the ray
/// from the origin leaves P there.
#[test]
fn capacity_toward_each_vertex_reaches_it() {
    let v = json(&[
        "polytope",
        "--robot",
        "robots/ur5.yaml",
        "--q",
        "10,-60,80,-100,-90,0",
        "--format",
        "json",
    ]);
    for p in v["vertices"].as_array().unwrap().iter().map(numbers) {
        let norm = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        let dir = format!("fx={},fy={},fz={}", p[0], p[1], p[2]);
        let c = json(&[
            "capacity",
            "--robot",
            "robots/ur5.yaml",
            "--q",
            "10,-60,80,-100,-90,0",
            "--direction",
            &dir,
            "--format",
            "json",
        ]);
        assert!(
            (field(&c, "capacity") - norm).abs() < 1e-8 * norm,
            "{} vs {norm}",
            field(&c, "capacity")
        );
    }
    assert!(field(&v, "volume") > 0.0 && field(&v, "inscribed_radius") > 0.0);
}

/// Gravity alone past joint 1's limit: exit 0 with the polytope, a warning and no radius;
/// --strict makes it an error and leaves an existing picture as it was.
#[test]
fn the_origin_outside_warns_and_strict_refuses() {
    let dir = tempfile::tempdir().unwrap();
    let arm = write(
        dir.path(),
        "heavy.yaml",
        "name: heavy\nconvention: planar\ngravity: [0, -9.81, 0]\njoints:\n  \
         - {name: a, type: revolute, a: 1, mass: 3, com: [-0.5, 0, 0], tau_max: 10}\n  \
         - {name: b, type: revolute, a: 1, tau_max: 10}\n",
    );
    let arm = arm.to_str().unwrap();
    let out = run(&["polytope", "--robot", arm, "--q", "0,90", "--format", "json"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stderr
            .contains("gravity alone takes joint 1 (a) past its tau_max"),
        "{}",
        out.stderr
    );
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    assert!(v["inscribed_radius"].is_null());
    assert_eq!(v["gravity_overloads"], serde_json::json!([1]));
    // Turned over (link 1 along -x), gravity asks -14.7 N m: past the lower limit, -10.
    let under = run(&["polytope", "--robot", arm, "--q", "180,90", "--format", "json"]);
    assert!(
        under
            .stderr
            .contains("gravity alone takes joint 1 (a) past its tau_min -10 N m"),
        "{}",
        under.stderr
    );
    let plot = dir.path().join("p.svg");
    std::fs::write(&plot, "before").unwrap();
    let out = run(&[
        "polytope",
        "--robot",
        arm,
        "--q",
        "0,90",
        "--strict",
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.starts_with("error: --strict: gravity alone"),
        "{}",
        out.stderr
    );
    assert_eq!(std::fs::read_to_string(&plot).unwrap(), "before");
}

#[test]
fn the_picture_has_the_polygon_and_its_labels() {
    let dir = tempfile::tempdir().unwrap();
    let arm = write(dir.path(), "two-r.yaml", TWO_R);
    let plot = dir.path().join("p.svg");
    let out = run(&[
        "polytope",
        "--robot",
        arm.to_str().unwrap(),
        "--q",
        "0,90",
        "--no-gravity",
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let svg = std::fs::read_to_string(&plot).unwrap();
    for label in [
        "j1 upper",
        "j1 lower",
        "j2 upper",
        "j2 lower",
        "fx (N)",
        "fy (N)",
        "inscribed circle",
    ] {
        assert!(svg.contains(label), "{label}");
    }
    // Three views for three components.
    let plot3 = dir.path().join("p3.svg");
    let out = run(&[
        "polytope",
        "--robot",
        "robots/ur5.yaml",
        "--q",
        "10,-60,80,-100,-90,0",
        "--plot",
        plot3.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let svg = std::fs::read_to_string(&plot3).unwrap();
    assert!(svg.contains("fx (N)") && svg.contains("fz (N)") && svg.contains("fy (N)"));
}

/// `sweep --polytope` gives at each point the inscribed radius and volume that `polytope`
/// gives there.
#[test]
fn sweep_columns_are_the_polytope_at_each_point() {
    let out = run(&[
        "sweep",
        "--robot",
        "robots/ur5.yaml",
        "--vary",
        "q2=-90:0:45",
        "--q",
        "0,-60,80,-100,-90,0",
        "--polytope",
        "--format",
        "json",
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let rows: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), 3);
    for (row, q2) in rows.iter().zip(["-90", "-45", "0"]) {
        let q = format!("0,{q2},80,-100,-90,0");
        let p = json(&[
            "polytope",
            "--robot",
            "robots/ur5.yaml",
            "--q",
            &q,
            "--format",
            "json",
        ]);
        assert_eq!(field(row, "inscribed_radius"), field(&p, "inscribed_radius"));
        assert_eq!(field(row, "volume"), field(&p, "volume"));
    }
}

/// Asymmetric limits, by hand: the 2R arm of the first test with joint 1 in [-0.5, 1]:
/// tau2 = -fx = -+1 at fx = +-1, and tau1 = -fx + fy in [-0.5, 1] there gives fy in
/// [0.5, 2] and [-1.5, 0]: corners (1, 0.5), (1, 2), (-1, 0), (-1, -1.5); the lower face of
/// joint 1 lies 0.5/sqrt(2) from the origin.
#[test]
fn asymmetric_limits_by_hand() {
    let dir = tempfile::tempdir().unwrap();
    let arm = write(
        dir.path(),
        "asym.yaml",
        "name: asym\nconvention: planar\njoints:\n  - {name: a, type: revolute, a: 1, tau_max: 1, tau_min: -0.5}\n  \
         - {name: b, type: revolute, a: 1, tau_max: 1}\n",
    );
    let arm = arm.to_str().unwrap();
    let v = json(&[
        "polytope",
        "--robot",
        arm,
        "--q",
        "0,90",
        "--no-gravity",
        "--format",
        "json",
    ]);
    let verts: Vec<Vec<f64>> = v["vertices"].as_array().unwrap().iter().map(numbers).collect();
    for want in [[1.0, 0.5], [1.0, 2.0], [-1.0, 0.0], [-1.0, -1.5]] {
        assert!(
            verts
                .iter()
                .any(|p| (p[0] - want[0]).abs() < 1e-9 && (p[1] - want[1]).abs() < 1e-9),
            "{want:?} in {verts:?}"
        );
    }
    // A parallelogram 2 wide in fx between the joint-2 faces, 1.5 tall in fy.
    assert!((field(&v, "area") - 3.0).abs() < 1e-9);
    assert!((field(&v, "inscribed_radius") - 0.5 / 2_f64.sqrt()).abs() < 1e-12);
    let lower = &v["faces"].as_array().unwrap()[1];
    assert_eq!(
        (lower["joint"].as_u64(), lower["bound"].as_str()),
        (Some(1), Some("lower"))
    );
    assert!((field(lower, "offset") - 0.5 / 2_f64.sqrt()).abs() < 1e-12);
    // capacity along -fy (tau1 = -s) stops at joint 1's tau_min: s = 0.5.
    let c = json(&[
        "capacity",
        "--robot",
        arm,
        "--q",
        "0,90",
        "--direction",
        "fy=-1",
        "--format",
        "json",
    ]);
    assert!((field(&c, "capacity") - 0.5).abs() < 1e-12 && c["limiting_joint"] == 1);
    // torques past tau_min warn with it; utilisation is against the limit on that side.
    let out = run(&[
        "torques", "--robot", arm, "--q", "0,90", "--force", "fy=-0.8", "--format", "json",
    ]);
    assert!(
        out.stderr.contains("beyond its tau_min of -0.5"),
        "{}",
        out.stderr
    );
    let t: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    assert!((field(&t, "util1") - 0.8 / 0.5).abs() < 1e-12);
}

//! `--at x,y,z`: a wrench at another point of the tool is, by hand, the same wrench at the
//! tool point with its moment moved: m_tool = m_at + a x f (tool axes). Each command with
//! `--at` against the same command on the tool point given that moved wrench.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;
use common::{field, json, run};

const Q: &str = "10,-60,45,-30,80,20";
const A: [f64; 3] = [0.02, -0.01, 0.1];

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn wrench_text(f: [f64; 3], m: [f64; 3]) -> String {
    format!(
        "fx={},fy={},fz={},mx={},my={},mz={}",
        f[0], f[1], f[2], m[0], m[1], m[2]
    )
}

fn at() -> String {
    format!("{},{},{}", A[0], A[1], A[2])
}

#[test]
fn torques_at_a_point_are_the_moved_wrench_at_the_tool_point() {
    let (f, m) = ([10.0, -4.0, 6.0], [0.5, -0.2, 1.0]);
    let moved = cross(A, f);
    let m_tool = [m[0] + moved[0], m[1] + moved[1], m[2] + moved[2]];
    let args = |force: &str, extra: &[&str]| {
        let mut v = vec![
            "torques",
            "--robot",
            "ur5",
            "--q",
            Q,
            "--frame",
            "tool",
            "--payload",
            "2",
        ];
        v.extend(
            ["--force", force, "--format", "json"]
                .iter()
                .copied()
                .chain(extra.iter().copied()),
        );
        v.into_iter().map(String::from).collect::<Vec<_>>()
    };
    let with_at = args(&wrench_text(f, m), &["--at", &at()]);
    let plain = args(&wrench_text(f, m_tool), &[]);
    let a = json(&with_at.iter().map(String::as_str).collect::<Vec<_>>());
    let b = json(&plain.iter().map(String::as_str).collect::<Vec<_>>());
    for k in 1..=6 {
        for name in [format!("tau{k}"), format!("g{k}")] {
            assert!(
                (field(&a, &name) - field(&b, &name)).abs() < 1e-9,
                "{name}: {a} vs {b}"
            );
        }
    }
    // The same pose as --pose: the configuration is the one that puts the tool point there.
    let fk = json(&["fk", "--robot", "ur5", "--q", Q, "--format", "json"]);
    let pose = format!(
        "x={},y={},z={},roll={},pitch={},yaw={}",
        field(&fk, "x"),
        field(&fk, "y"),
        field(&fk, "z"),
        field(&fk, "roll"),
        field(&fk, "pitch"),
        field(&fk, "yaw")
    );
    let by_pose = json(&[
        "torques",
        "--robot",
        "ur5",
        "--pose",
        &pose,
        "--at",
        &at(),
        "--format",
        "json",
    ]);
    let by_q = json(&["torques", "--robot", "ur5", "--pose", &pose, "--format", "json"]);
    for k in 1..=6 {
        let name = format!("q{k}");
        assert!(
            (field(&by_pose, &name) - field(&by_q, &name)).abs() < 1e-6,
            "{by_pose} vs {by_q}"
        );
    }
}

#[test]
fn the_wrench_and_the_mass_at_a_point() {
    let tau = "12,-30,8,2,-1,0.5";
    let w_at = json(&[
        "wrench",
        "--robot",
        "ur5",
        "--q",
        Q,
        "--tau",
        tau,
        "--frame",
        "tool",
        "--at",
        &at(),
        "--format",
        "json",
    ]);
    let w = json(&[
        "wrench", "--robot", "ur5", "--q", Q, "--tau", tau, "--frame", "tool", "--format", "json",
    ]);
    let f = [field(&w_at, "fx"), field(&w_at, "fy"), field(&w_at, "fz")];
    let moved = cross(A, f);
    for (k, name) in ["fx", "fy", "fz"].iter().enumerate() {
        assert!((field(&w, name) - f[k]).abs() < 1e-9, "{name}");
    }
    for (k, name) in ["mx", "my", "mz"].iter().enumerate() {
        assert!(
            (field(&w, name) - (field(&w_at, name) + moved[k])).abs() < 1e-9,
            "{name}: {w} vs {w_at}"
        );
    }
    // An object of 3 kg whose centre is at the point weighs 3 kg there.
    let t = json(&[
        "torques",
        "--robot",
        "ur5",
        "--q",
        Q,
        "--payload",
        "3",
        "--payload-com",
        &at(),
        "--format",
        "json",
    ]);
    let taus: Vec<String> = (1..=6)
        .map(|k| field(&t, &format!("tau{k}")).to_string())
        .collect();
    let mass = json(&[
        "estimate-mass",
        "--robot",
        "ur5",
        "--q",
        Q,
        "--tau",
        &taus.join(","),
        "--at",
        &at(),
        "--format",
        "json",
    ]);
    assert!((field(&mass, "mass") - 3.0).abs() < 1e-9, "{mass}");
}

#[test]
fn capacity_at_a_point_and_what_is_refused() {
    // A pure push along x at the point is, at the tool point, the push and a x (1, 0, 0).
    let d = cross(A, [1.0, 0.0, 0.0]);
    let spec = robots_ur5();
    let c_at = json(&[
        "capacity",
        "--robot",
        &spec,
        "--q",
        Q,
        "--frame",
        "tool",
        "--direction",
        "fx=1",
        "--at",
        &at(),
        "--format",
        "json",
    ]);
    let dir = format!("fx=1,mx={},my={},mz={}", d[0], d[1], d[2]);
    let c = json(&[
        "capacity",
        "--robot",
        &spec,
        "--q",
        Q,
        "--frame",
        "tool",
        "--direction",
        &dir,
        "--format",
        "json",
    ]);
    assert!(
        (field(&c_at, "capacity") - field(&c, "capacity")).abs() < 1e-9,
        "{c_at} vs {c}"
    );
    let out = run(&["torques", "--robot", "ur5", "--q", Q, "--at", "1,2"]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr
            .contains("--at: ur5 takes 3 numbers (x,y,z) in m, 2 given"),
        "{}",
        out.stderr
    );
    let out = run(&["torques", "--robot", "ur5", "--input", "-", "--at", &at()]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.contains("--at is not available with --input yet"),
        "{}",
        out.stderr
    );
}

fn robots_ur5() -> String {
    format!("{}/robots/ur5.yaml", env!("CARGO_MANIFEST_DIR"))
}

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

/// The efforts that hold a 3 kg object centred at the point A at Q, as numbers for --tau.
fn centred_object_efforts() -> Vec<String> {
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
    (1..=6)
        .map(|k| field(&t, &format!("tau{k}")).to_string())
        .collect()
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
    let taus = centred_object_efforts();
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
}

/// Runs a command that must succeed and parses its stdout as JSON rows.
fn rows(args: &[&str]) -> Vec<serde_json::Value> {
    match json(args) {
        serde_json::Value::Array(v) => v,
        other => panic!("not rows: {other}"),
    }
}

fn pose_of(q: &str) -> String {
    let fk = json(&["fk", "--robot", "ur5", "--q", q, "--format", "json"]);
    ["x", "y", "z", "roll", "pitch", "yaw"]
        .iter()
        .map(|c| format!("{c}={}", field(&fk, c)))
        .collect::<Vec<_>>()
        .join(",")
}

#[test]
fn batch_rows_take_the_point_and_pose_columns_still_place_the_tool_point() {
    let (f, m) = ([10.0, -4.0, 6.0], [0.5, -0.2, 1.0]);
    let moved = cross(A, f);
    let m_tool = [m[0] + moved[0], m[1] + moved[1], m[2] + moved[2]];
    let qs = ["10,-60,45,-30,80,20", "-35,-100,70,10,-40,60"];
    let dir = tempfile::tempdir().unwrap();
    let by_q = dir.path().join("q.csv");
    let mut text = String::from("q1,q2,q3,q4,q5,q6\n");
    qs.iter().for_each(|q| text.push_str(&format!("{q}\n")));
    std::fs::write(&by_q, text).unwrap();
    let by_pose = dir.path().join("pose.csv");
    let mut text = String::from("x,y,z,roll,pitch,yaw\n");
    for q in qs {
        let values: Vec<String> = pose_of(q)
            .split(',')
            .map(|p| p[p.find('=').unwrap() + 1..].to_string())
            .collect();
        text.push_str(&format!("{}\n", values.join(",")));
    }
    std::fs::write(&by_pose, text).unwrap();
    // Each row against the same rows on the tool point with the moment moved by hand (pose
    // rows solve to the configurations that put the tool point at the pose, either way).
    let batch = |input: &std::path::Path, wrench: &str, at_point: bool| {
        let at_text = at();
        let mut v = vec![
            "torques",
            "--robot",
            "ur5",
            "--frame",
            "tool",
            "--payload",
            "2",
            "--force",
            wrench,
        ];
        v.extend(["--format", "json", "--input", input.to_str().unwrap()]);
        if at_point {
            v.extend(["--at", at_text.as_str()]);
        }
        rows(&v)
    };
    for input in [&by_q, &by_pose] {
        let with_at = batch(input, &wrench_text(f, m), true);
        let by_hand = batch(input, &wrench_text(f, m_tool), false);
        assert_eq!(with_at.len(), qs.len());
        for (a, b) in with_at.iter().zip(&by_hand) {
            for k in 1..=6 {
                for name in [format!("q{k}"), format!("tau{k}"), format!("g{k}")] {
                    assert!(
                        (field(a, &name) - field(b, &name)).abs() < 1e-9,
                        "{name}: {a} vs {b}"
                    );
                }
            }
        }
    }
    // And the q rows against single queries.
    let first = batch(&by_q, &wrench_text(f, m), true);
    let single = json(&[
        "torques",
        "--robot",
        "ur5",
        "--q",
        qs[0],
        "--frame",
        "tool",
        "--payload",
        "2",
        "--force",
        &wrench_text(f, m),
        "--at",
        &at(),
        "--format",
        "json",
    ]);
    assert!((field(&first[0], "tau2") - field(&single, "tau2")).abs() < 1e-9);
    // Efforts read back: the wrench at the point (moment moved back by hand) and, for a 3 kg
    // object centred at the point, its mass.
    let tau = "12,-30,8,2,-1,0.5";
    let measured = dir.path().join("tau.csv");
    std::fs::write(
        &measured,
        format!("q1,q2,q3,q4,q5,q6,tau1,tau2,tau3,tau4,tau5,tau6\n{Q},{tau}\n"),
    )
    .unwrap();
    let w = rows(&[
        "wrench",
        "--robot",
        "ur5",
        "--frame",
        "tool",
        "--at",
        &at(),
        "--format",
        "json",
        "--input",
        measured.to_str().unwrap(),
    ]);
    let plain = json(&[
        "wrench", "--robot", "ur5", "--q", Q, "--tau", tau, "--frame", "tool", "--format", "json",
    ]);
    let fw = [field(&w[0], "fx"), field(&w[0], "fy"), field(&w[0], "fz")];
    let back = cross(A, fw);
    for (k, name) in ["mx", "my", "mz"].iter().enumerate() {
        assert!(
            (field(&plain, name) - (field(&w[0], name) + back[k])).abs() < 1e-9,
            "{name}"
        );
    }
    let taus = centred_object_efforts();
    std::fs::write(
        &measured,
        format!(
            "q1,q2,q3,q4,q5,q6,tau1,tau2,tau3,tau4,tau5,tau6\n{Q},{}\n",
            taus.join(",")
        ),
    )
    .unwrap();
    let mass = rows(&[
        "estimate-mass",
        "--robot",
        "ur5",
        "--at",
        &at(),
        "--format",
        "json",
        "--input",
        measured.to_str().unwrap(),
    ]);
    assert!((field(&mass[0], "mass") - 3.0).abs() < 1e-9, "{:?}", mass);
    // Pose columns where the task space leaves the orientation free: refused before any row.
    let points = dir.path().join("xy.csv");
    std::fs::write(&points, "x,y\n1.0,0.5\n1.2,0.3\n").unwrap();
    let out = run(&[
        "torques",
        "--robot",
        "vertical-2r",
        "--at",
        "0.1,0",
        "--format",
        "csv",
        "--input",
        points.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 1, "{}", out.stdout);
    assert!(out.stdout.is_empty(), "{}", out.stdout);
    assert!(
        out.stderr
            .contains("pose columns with --at: the task space [x, y] leaves the tool's orientation free"),
        "{}",
        out.stderr
    );
}

#[test]
fn sweeps_take_the_point_along_joints_and_poses() {
    let (f, m) = ([10.0, -4.0, 6.0], [0.5, -0.2, 1.0]);
    let moved = cross(A, f);
    let m_tool = [m[0] + moved[0], m[1] + moved[1], m[2] + moved[2]];
    let sweep = |vary: &str, place: [&str; 2], wrench: &str, at_point: bool| {
        let at_text = at();
        let mut v = vec![
            "sweep", "--robot", "ur5", "--vary", vary, place[0], place[1], "--frame", "tool",
        ];
        v.extend(["--payload", "2", "--force", wrench, "--format", "json"]);
        if at_point {
            v.extend(["--at", at_text.as_str()]);
        }
        rows(&v)
    };
    let pose = pose_of(Q);
    // The pose without x, which the sweep varies about the pose's own x.
    let rest: Vec<&str> = pose.split(',').filter(|p| !p.starts_with("x=")).collect();
    let rest = rest.join(",");
    let x = pose
        .split(',')
        .next()
        .unwrap()
        .trim_start_matches("x=")
        .parse::<f64>()
        .unwrap();
    let x_range = format!("x={}:{}:0.01", x - 0.02, x + 0.02);
    for (vary, place) in [
        ("q2=-70:-50:5", ["--q", Q]),
        (x_range.as_str(), ["--pose", rest.as_str()]),
    ] {
        let with_at = sweep(vary, place, &wrench_text(f, m), true);
        let by_hand = sweep(vary, place, &wrench_text(f, m_tool), false);
        assert_eq!(with_at.len(), 5, "{vary}: {with_at:?}");
        assert_eq!(with_at.len(), by_hand.len());
        for (a, b) in with_at.iter().zip(&by_hand) {
            for k in 1..=6 {
                for name in [format!("q{k}"), format!("tau{k}"), format!("g{k}")] {
                    assert!(
                        (field(a, &name) - field(b, &name)).abs() < 1e-6,
                        "{vary} {name}: {a} vs {b}"
                    );
                }
            }
        }
    }
}

fn robots_ur5() -> String {
    format!("{}/robots/ur5.yaml", env!("CARGO_MANIFEST_DIR"))
}

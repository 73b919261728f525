//! The binary on the textbook's worked examples in every format, and on bad inputs: each
//! must give one `error: ...` line naming what is wrong, and the documented exit code.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::io::Write;

const Q_A: &str = "61.9974,-105.0701,-46.9273";

mod common;
use common::{field, json, json_line, line, run, run_line};

fn error_line(args: &[&str], code: i32) -> String {
    let out = run(args);
    assert_eq!(
        out.code, code,
        "{args:?}: stdout {:?} stderr {:?}",
        out.stdout, out.stderr
    );
    assert!(out.stdout.is_empty(), "{args:?} printed {:?}", out.stdout);
    let lines: Vec<&str> = out.stderr.lines().collect();
    assert!(lines[0].starts_with("error: "), "{args:?}: {:?}", out.stderr);
    if code == 1 {
        assert_eq!(lines.len(), 1, "{args:?}: {:?}", out.stderr);
    }
    assert!(!out.stderr.contains("panicked") && !out.stderr.contains("RUST_BACKTRACE"));
    lines[0].to_string()
}

fn yaml_file(text: &str) -> tempfile::NamedTempFile {
    let mut f = tempfile::Builder::new().suffix(".yaml").tempfile().unwrap();
    f.write_all(text.as_bytes()).unwrap();
    f
}

// ---- Example A (textbook example 6.1): planar 3R pushing a pin ----

#[test]
fn example_a_world_and_tool_frame_json() {
    for args in [
        ["--force", "fy=-10", "--frame", "world"],
        ["--force", "fx=10", "--frame", "tool"],
    ] {
        let mut all = vec!["torques", "--robot", "planar-3r", "--q", Q_A, "--format", "json"];
        all.extend(args);
        let v = json(&all);
        assert!((field(&v, "tau1") + 6.0).abs() < 1e-4, "{v}");
        assert!((field(&v, "tau2") + 3.6524).abs() < 1e-4, "{v}");
        assert!(field(&v, "tau3").abs() < 1e-9, "{v}");
        assert_eq!(field(&v, "q2"), -105.0701, "q is echoed as given");
    }
}

#[test]
fn example_a_table_shows_four_decimals() {
    let out = run_line("torques --robot planar-3r --q 61.9974,-105.0701,-46.9273 --force fy=-10");
    assert_eq!(out.code, 0);
    for want in [
        "-6.0000",
        "-3.6524",
        "| j3    | revolute |  -46.9273 deg |  0.0000 |  N m |",
    ] {
        assert!(out.stdout.contains(want), "missing {want:?} in\n{}", out.stdout);
    }
    let out =
        run_line("torques --robot planar-3r --q 61.9974,-105.0701,-46.9273 --force fy=-10 --precision 2");
    assert!(out.stdout.contains("-3.65 "), "{}", out.stdout);
}

#[test]
fn example_a_csv_has_header_and_full_precision() {
    let out =
        run_line("torques --robot planar-3r --q 61.9974,-105.0701,-46.9273 --force fy=-10 --format csv");
    assert_eq!(out.code, 0);
    let mut lines = out.stdout.lines();
    assert_eq!(lines.next(), Some("q1,q2,q3,tau1,tau2,tau3,g1,g2,g3"));
    let row: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(row.len(), 9);
    assert!((row[3] + 6.0).abs() < 1e-4 && (row[4] + 3.652438).abs() < 1e-5);
    assert!(lines.next().is_none());
}

#[test]
fn example_a_jacobian_transposes_in_both_frames() {
    let world = json_line("jacobian --robot planar-3r --q 61.9974,-105.0701,-46.9273 --format json");
    let tool =
        json_line("jacobian --robot planar-3r --q 61.9974,-105.0701,-46.9273 --frame tool --format json");
    // The reference gives J^T (rows = joints, columns = x, y, phi).
    let world_t = [[0.0, 0.6, 1.0], [0.4415, 0.3652, 1.0], [0.1, 0.0, 1.0]];
    let tool_t = [[-0.6, 0.0, 1.0], [-0.3652, 0.4415, 1.0], [0.0, 0.1, 1.0]];
    for (v, want) in [(world, world_t), (tool, tool_t)] {
        assert_eq!(v["rows"], serde_json::json!(["x", "y", "rz"]));
        for (joint, row) in want.iter().enumerate() {
            for (comp, w) in row.iter().enumerate() {
                let got = v["jacobian"][comp][joint].as_f64().unwrap();
                assert!((got - w).abs() < 1e-4, "J[{comp}][{joint}] = {got}, want {w}");
            }
        }
    }
    let out = run_line("jacobian --robot planar-3r --q 61.9974,-105.0701,-46.9273");
    assert!(
        out.stdout.contains("| j2    | 0.4415 | 0.3652 | 1.0000 |"),
        "{}",
        out.stdout
    );
    let out = run_line("jacobian --robot planar-3r --q 61.9974,-105.0701,-46.9273 --format csv");
    assert_eq!(out.stdout.lines().next(), Some("row,q1,q2,q3"));
}

#[test]
fn example_a_fk_reaches_the_pin() {
    let v = json_line("fk --robot planar-3r --q 61.9974,-105.0701,-46.9273 --format json");
    assert!((field(&v, "x") - 0.6).abs() < 1e-4 && field(&v, "y").abs() < 1e-4);
    assert!((field(&v, "phi") + 90.0).abs() < 1e-3);
    let v = json_line("fk --robot planar-3r --q 0,0,0 --format json");
    assert!((field(&v, "x") - 1.1).abs() < 1e-12);
}

#[test]
fn radians_are_accepted_and_echoed() {
    let q = format!(
        "{},{},{}",
        61.9974_f64.to_radians(),
        (-105.0701_f64).to_radians(),
        (-46.9273_f64).to_radians()
    );
    let v = json(&[
        "torques",
        "--robot",
        "planar-3r",
        "--rad",
        "--q",
        &q,
        "--force",
        "fy=-10",
        "--format",
        "json",
    ]);
    assert!((field(&v, "tau1") + 6.0).abs() < 1e-4);
    assert!((field(&v, "q1") - 61.9974_f64.to_radians()).abs() < 1e-15);
}

#[test]
fn horizontal_arm_has_no_gravity_torque() {
    let v = json_line("torques --robot planar-3r --q -10,20,30 --format json");
    for k in ["tau1", "tau2", "tau3"] {
        assert_eq!(field(&v, k), 0.0);
    }
}

// ---- Example B (textbook example 6.2): weighing a held object ----

#[test]
fn example_b_gravity_torques() {
    let v = json_line("torques --robot vertical-2r --q 60,-90 --format json");
    assert!((field(&v, "tau1") - 562.3142).abs() < 1e-4);
    assert!((field(&v, "tau2") - 169.9142).abs() < 1e-4);
    let v = json_line("torques --robot vertical-2r --q 60,-90 --no-gravity --format json");
    assert_eq!(field(&v, "tau1"), 0.0);
}

#[test]
fn example_b_wrench_and_mass_in_every_format() {
    let v = json_line("wrench --robot vertical-2r --q 60,-90 --tau 616,204 --format json");
    assert!((field(&v, "fx") - 0.0860).abs() < 1e-4 && (field(&v, "fy") - 49.1490).abs() < 1e-4);
    let v = json_line("estimate-mass --robot vertical-2r --q 60,-90 --tau 616,204 --format json");
    assert!((field(&v, "mass") - 5.0101).abs() < 1e-4);
    assert!((field(&v, "fy") - 49.1490).abs() < 1e-4);
    let v = json_line("estimate-mass --robot vertical-2r --q 60,-90 --tau 615.9170,203.8970 --format json");
    assert!((field(&v, "mass") - 5.0).abs() < 1e-4 && field(&v, "fx").abs() < 1e-3);
    assert!((field(&v, "fy") - 49.05).abs() < 1e-3);

    let out = run_line("estimate-mass --robot vertical-2r --q 60,-90 --tau 616,204 --format csv");
    let mut lines = out.stdout.lines();
    assert_eq!(lines.next(), Some("mass,fx,fy,cond"));
    let row: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!((row[0] - 5.0101).abs() < 1e-4);
    let out = run_line("estimate-mass --robot vertical-2r --q 60,-90 --tau 616,204");
    assert!(out.stdout.contains("mass: 5.0101 kg"), "{}", out.stdout);
    assert!(
        out.stdout.contains("| fy        | 49.1490 |    N |"),
        "{}",
        out.stdout
    );
    let out = run_line("wrench --robot vertical-2r --q 60,-90 --tau 616,204 --format csv");
    assert_eq!(out.stdout.lines().next(), Some("fx,fy,cond"));
    // Equal links at a right-angled elbow: J^T J has eigenvalues in the ratio phi^4, so the
    // condition number is phi^2 = (3 + sqrt 5) / 2.
    let cond: f64 = out
        .stdout
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .nth(2)
        .unwrap()
        .parse()
        .unwrap();
    assert!((cond - (3.0 + 5f64.sqrt()) / 2.0).abs() < 1e-12, "{cond}");
}

/// The torques of a payload, fed back to `estimate-mass`, weigh that payload.
#[test]
fn payload_torques_weigh_back_to_the_payload() {
    let v = json_line("torques --robot vertical-2r --q 60,-90 --payload 5 --format json");
    let tau = format!("{},{}", field(&v, "tau1"), field(&v, "tau2"));
    // The reference: a 5 kg object exactly reads tau = (615.9170, 203.8970).
    assert!((field(&v, "tau1") - 615.9170).abs() < 1e-4 && (field(&v, "tau2") - 203.8970).abs() < 1e-4);
    let m = json(&[
        "estimate-mass",
        "--robot",
        "vertical-2r",
        "--q",
        "60,-90",
        "--tau",
        &tau,
        "--format",
        "json",
    ]);
    assert!((field(&m, "mass") - 5.0).abs() < 1e-9);
}

#[test]
fn torques_fed_to_wrench_return_the_force() {
    let v = json_line(
        "torques --robot puma560 --q 10,40,-70,20,35,-15 --force fx=3,fy=-4,fz=12,mz=0.5 --format json",
    );
    let tau: Vec<String> = (1..=6)
        .map(|i| field(&v, &format!("tau{i}")).to_string())
        .collect();
    let w = json(&[
        "wrench",
        "--robot",
        "puma560",
        "--q",
        "10,40,-70,20,35,-15",
        "--tau",
        &tau.join(","),
        "--format",
        "json",
    ]);
    for (k, want) in [
        ("fx", 3.0),
        ("fy", -4.0),
        ("fz", 12.0),
        ("mx", 0.0),
        ("my", 0.0),
        ("mz", 0.5),
    ] {
        assert!((field(&w, k) - want).abs() < 1e-8, "{k}: {}", field(&w, k));
    }
}

#[test]
fn prismatic_joint_reports_a_force_in_newtons() {
    let out = run_line("torques --robot planar-pr --q 0.4,30");
    assert_eq!(out.code, 0);
    assert!(out.stdout.contains("prismatic |    0.4000 m"), "{}", out.stdout);
    let v = json_line("torques --robot planar-pr --q 0.4,30 --format json");
    // Lift carries carriage and link: (10 + 4) kg x 9.81 m/s^2.
    assert!((field(&v, "tau1") - 14.0 * 9.81).abs() < 1e-9);
    // Link: 4 kg at 0.25 m, horizontal lever 0.25 cos 30 deg.
    assert!((field(&v, "tau2") - 4.0 * 9.81 * 0.25 * 30_f64.to_radians().cos()).abs() < 1e-9);
}

#[test]
fn pinv_answers_with_a_warning() {
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/three-joint-2d-task.yaml");
    let file = file.to_str().unwrap();
    let e = error_line(
        &["wrench", "--robot", file, "--q", "10,20,30", "--tau", "1,2,3"],
        1,
    );
    assert!(
        e.contains("3 joints but its task space [x, y] has 2 components") && e.contains("--pinv"),
        "{e}"
    );
    let out = run(&[
        "wrench", "--robot", file, "--q", "10,20,30", "--tau", "1,2,3", "--pinv", "--format", "json",
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stderr.starts_with("warning: --pinv: least-squares"),
        "{}",
        out.stderr
    );
}

#[test]
fn robots_lists_and_prints() {
    let out = run_line("robots");
    for name in [
        "planar-3r",
        "vertical-2r",
        "planar-pr",
        "puma560",
        "stanford",
        "ur5",
    ] {
        assert!(out.stdout.contains(name), "{name}");
    }
    let out = run_line("robots stanford");
    assert!(out.stdout.contains("type: prismatic"));
    let out = run_line("check --robot ur5");
    assert!(out.stdout.starts_with("ur5: ok"), "{}", out.stdout);
    assert!(
        out.stdout.contains("total link mass 16.9939 kg"),
        "{}",
        out.stdout
    );
}

#[test]
fn a_robot_file_works_like_a_builtin() {
    let f = yaml_file(
        &statics::load::builtin::source("vertical-2r")
            .unwrap()
            .replace("name: vertical-2r", "name: mine"),
    );
    let v = json(&[
        "torques",
        "--robot",
        f.path().to_str().unwrap(),
        "--q",
        "60,-90",
        "--format",
        "json",
    ]);
    assert!((field(&v, "tau1") - 562.3142).abs() < 1e-4);
    let out = run(&["check", "--robot", f.path().to_str().unwrap()]);
    assert!(out.stdout.starts_with("mine: ok"));
}

// ---- Bad inputs ----

#[test]
fn bad_command_line_values() {
    let cases: &[(&str, &str)] = &[
        ("torques --robot planar-3r --q 10,20", "error: --q: planar-3r has 3 joints, so it needs 3 joint values, but 2 were given"),
        ("torques --robot planar-3r --q 10,abc,30", "error: --q: value 2 'abc' is not a number"),
        ("torques --robot planar-3r --q 10,NaN,30", "error: --q: value 2 'NaN' is not a finite number"),
        ("torques --robot planar-3r --q 10,inf,30", "error: --q: value 2 'inf' is not a finite number"),
        ("torques --robot planar-3r --q 10,20,30 --force fz=1", "error: --force: 'fz' is not in the task space [x, y, rz] of planar-3r; valid components: fx, fy, mz"),
        ("torques --robot planar-3r --q 10,20,30 --force push=1", "error: --force: 'push' is not a wrench component; valid components: fx, fy, mz"),
        ("torques --robot planar-3r --q 10,20,30 --force fy", "error: --force: 'fy' needs a value: write it as name=value, e.g. fy=-10"),
        ("torques --robot planar-3r --q 10,20,30 --force fy=inf", "error: --force: 'fy' 'inf' is not a finite number"),
        ("torques --robot planar-3r --q 10,20,30 --payload -2", "error: --payload: mass -2 kg is negative"),
        ("wrench --robot vertical-2r --q 60,-90 --tau 1,2,3", "error: --tau: vertical-2r has 2 joints, so it needs 2 joint efforts, but 3 were given"),
        ("wrench --robot vertical-2r --q 60,-90 --tau 1,x", "error: --tau: value 2 'x' is not a number"),
        ("estimate-mass --robot planar-3r --q 1,2,3 --tau 1,2,3", "error: the mass is not observable: gravity [0.0, 0.0, -9.81] m/s^2 has no component in the task space [x, y, rz] of planar-3r (its joints do not feel the object's weight)"),
        ("torques --robot r2d2 --q 1", "error: no built-in robot or file named 'r2d2' (built-in robots: planar-3r, vertical-2r, planar-pr, puma560, stanford, ur5)"),
        ("torques --robot missing/arm.yaml --q 1", "error: cannot read missing/arm.yaml: no such file"),
        ("torques --robot tests/ --q 1", "error: cannot read tests/: it is a directory"),
        ("robots r2d2", "error: no built-in robot or file named 'r2d2' (built-in robots: planar-3r, vertical-2r, planar-pr, puma560, stanford, ur5)"),
    ];
    for (cmd, want) in cases {
        assert_eq!(&error_line(&line(cmd), 1), want, "{cmd}");
    }
}

#[test]
fn singular_inversion_gives_the_condition_number() {
    let e = error_line(&line("wrench --robot vertical-2r --q 60,0 --tau 1,1"), 1);
    assert!(
        e.contains("singular") && e.contains("condition number") && e.contains("--pinv"),
        "{e}"
    );
    // Weighing at a singular pose fits in torque space; where the weight loads no joint (the
    // arm stretched straight up) the mass is not identified.
    let e = error_line(&line("estimate-mass --robot vertical-2r --q 90,0 --tau 1,1"), 1);
    assert!(e.contains("not identified"), "{e}");
    let out = run_line("wrench --robot vertical-2r --q 60,0 --tau 1,1 --pinv --format json");
    assert_eq!(out.code, 0);
    assert!(out.stderr.contains("minimum-norm"), "{}", out.stderr);
    assert!(!out.stdout.contains("NaN"), "{}", out.stdout);
    // The wrench is a number; the condition number at the singularity is infinite: null.
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    assert!(
        v["fx"].is_number() && v["fy"].is_number() && v["cond"].is_null(),
        "{v}"
    );
}

#[test]
fn usage_errors_exit_2() {
    for cmd in [
        "torques --robot planar-3r --frobnicate",
        "torques --robot planar-3r",
        "torques --robot planar-3r --q 1,2,3 --format xml",
        "torques --robot planar-3r --q 1,2,3 --frame base",
        "torques --robot planar-3r --q 1,2,3 --no-gravity --payload 1",
        "launch",
    ] {
        error_line(&line(cmd), 2);
    }
}

#[test]
fn bad_robot_files_name_file_line_and_what() {
    let base = "name: t\nconvention: planar\njoints:\n";
    let cases: &[(String, &str)] = &[
        (format!("{base}  - {{type: revolute, a: 1, lenght: 2}}\n"), ":4:"),
        (
            format!("{base}  - {{type: revolute, a: \"90\"}}\n"),
            "invalid type: string \"90\", expected a number",
        ),
        (format!("{base}  - {{type: revolute, a: [1\n"), ":4:"),
        (format!("{base}  - {{type: hinge}}\n"), "unknown variant `hinge`"),
        (
            format!("{base}  - {{type: revolute, mass: -3}}\n"),
            "joints[0] (j1): mass -3 must be a finite number >= 0",
        ),
        (
            format!("{base}  - {{type: revolute, mass: .nan}}\n"),
            "mass NaN must be a finite number >= 0",
        ),
        (
            format!("{base}  - {{type: revolute, com: [0, .inf, 0]}}\n"),
            "com [0.0, inf, 0.0] is not finite",
        ),
        (
            "name: t\nname: u\nconvention: planar\njoints: []\n".to_string(),
            "duplicate",
        ),
        (format!("{base}  []\n"), "the robot has no joints"),
        ("".to_string(), "the file is empty"),
        ("# only a comment\n".to_string(), "the file is empty"),
        (
            "convention: planar\njoints:\n  - {type: revolute}\n".to_string(),
            "missing field `name`",
        ),
        (
            format!("{base}  - {{type: revolute, limits: [10, -10]}}\n"),
            "lower <= upper",
        ),
    ];
    for (text, want) in cases {
        let f = yaml_file(text);
        let path = f.path().to_str().unwrap();
        let e = error_line(&["check", "--robot", path], 1);
        assert!(e.starts_with(&format!("error: {path}")), "{e}");
        assert!(e.contains(want), "{text:?}: {e}");
    }
    let e = error_line(
        &[
            "check",
            "--robot",
            yaml_file(&format!("{base}  - {{type: revolute, lenght: 2}}\n"))
                .path()
                .to_str()
                .unwrap(),
        ],
        1,
    );
    assert!(e.contains("unknown field `lenght`"), "{e}");
}

#[test]
fn binary_and_oversized_files_are_refused() {
    let mut f = tempfile::Builder::new().suffix(".yaml").tempfile().unwrap();
    f.write_all(&[0xff, 0xfe, 0x13, 0x37]).unwrap();
    let e = error_line(&["check", "--robot", f.path().to_str().unwrap()], 1);
    assert!(e.contains("not UTF-8"), "{e}");
    let mut f = tempfile::Builder::new().suffix(".yaml").tempfile().unwrap();
    f.write_all(&vec![b'#'; 9 * 1024 * 1024]).unwrap();
    let e = error_line(&["check", "--robot", f.path().to_str().unwrap()], 1);
    assert!(e.contains("larger than 8 MiB"), "{e}");
}

#[test]
fn negative_values_need_no_quotes() {
    let v = json_line("torques --robot vertical-2r --q -10,-20 --format json");
    assert_eq!(field(&v, "q1"), -10.0);
    let v = json_line("torques --robot planar-3r --q 0,0,0 --force fy=-10,mz=-1 --format json");
    assert!((field(&v, "tau1") + 11.0 + 1.0).abs() < 1e-12, "{v}");
}

#[test]
fn check_csv_lists_joints_with_limits() {
    let out = run_line("check --robot planar-pr --format csv");
    assert_eq!(
        out.stdout,
        "joint,name,type,mass,lower,upper,tau_max\n1,lift,prismatic,10.0,0.0,1.2,800.0\n2,arm,revolute,4.0,-170.0,170.0,40.0\n"
    );
}

#[test]
fn negative_mass_is_reported_with_a_warning() {
    // Joints reading less than the arm's own gravity torques: something pushes the tool up.
    let out = run_line("estimate-mass --robot vertical-2r --q 60,-90 --tau 500,150 --format json");
    assert_eq!(out.code, 0);
    assert!(
        out.stderr.starts_with("warning: the estimated mass is negative"),
        "{}",
        out.stderr
    );
}

#[test]
fn closed_pipe_is_not_an_error() {
    use std::process::{Command as Std, Stdio};
    let mut child = Std::new(assert_cmd::cargo::cargo_bin("statics"))
        .args(["robots"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(out.stderr.is_empty(), "{}", String::from_utf8_lossy(&out.stderr));
}

/// Example A from the pose alone: inverse kinematics recovers the textbook's joint angles.
#[test]
fn example_a_from_the_pose() {
    let v = json_line("torques --robot planar-3r --pose x=0.6,y=0,phi=-90 --force fy=-10 --format json");
    for (k, want) in [("q1", 61.9974), ("q2", -105.0701), ("q3", -46.9273)] {
        assert!((field(&v, k) - want).abs() < 1e-4, "{k} = {}", field(&v, k));
    }
    assert!((field(&v, "tau1") + 6.0).abs() < 1e-9 && (field(&v, "tau2") + 3.652).abs() < 1e-3);
    assert!(field(&v, "tau3").abs() < 1e-9);
    let down = json_line("torques --robot planar-3r --pose x=0.6,y=0,phi=-90 --elbow down --format json");
    assert!(field(&down, "q2") > 0.0);
    // The same pose works for every command that takes --q.
    for cmd in ["jacobian", "fk"] {
        let out = run_line(&format!(
            "{cmd} --robot planar-3r --pose x=0.6,y=0,phi=-90 --format json"
        ));
        assert_eq!(out.code, 0, "{cmd}: {}", out.stderr);
    }
    let v = json_line("estimate-mass --robot vertical-2r --pose x=0.8,y=0.4 --tau 100,20 --format json");
    assert!(field(&v, "mass").is_finite());
}

#[test]
fn pose_and_q_are_exclusive_and_one_is_needed() {
    error_line(
        &line("torques --robot planar-3r --q 1,2,3 --pose x=0.6,y=0,phi=0"),
        2,
    );
    error_line(&line("torques --robot planar-3r"), 2);
    let e = error_line(&line("torques --robot planar-3r --pose x=0.6,y=0"), 1);
    assert_eq!(
        e,
        "error: --pose: a pose of planar-3r needs x, y, phi; missing: phi"
    );
    let e = error_line(&line("torques --robot puma560 --pose x=0.6,y=0,phi=0"), 1);
    assert!(e.contains("'phi' is not a pose component of puma560"), "{e}");
    let e = error_line(&line("ik --robot vertical-2r --pose x=1.7,y=0.2"), 1);
    assert!(e.contains("out of reach by 0.111724 m"), "{e}");
    let e = error_line(
        &line("ik --robot puma560 --pose x=3,y=0,z=0,roll=0,pitch=0,yaw=0"),
        1,
    );
    assert!(
        e.contains("no joint values of puma560 reach the pose (solved in closed form): it is out of reach"),
        "{e}"
    );
}

#[test]
fn ik_lists_both_elbows_in_every_format() {
    let out = run_line("ik --robot planar-3r --pose x=0.6,y=0,phi=-90 --format csv");
    let lines: Vec<&str> = out.stdout.lines().collect();
    assert_eq!(
        lines[0],
        "solution,q1,q2,q3,position_error,orientation_error,chosen"
    );
    assert_eq!(lines.len(), 3);
    let v: serde_json::Value =
        serde_json::from_str(&run_line("ik --robot planar-3r --pose x=0.6,y=0,phi=-90 --format json").stdout)
            .unwrap();
    let q2: Vec<f64> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["q2"].as_f64().unwrap())
        .collect();
    assert!(
        (q2[0] + 105.0701).abs() < 1e-4 && (q2[1] - 105.0701).abs() < 1e-4,
        "{q2:?}"
    );
}

/// Near a singularity the wrench is still computed but comes with a warning and the
/// condition number, rather than silently huge numbers.
#[test]
fn near_singular_wrench_warns_with_the_condition_number() {
    let out = run_line("wrench --robot vertical-2r --q 60,0.00001 --tau 100,50 --format json");
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stderr
            .starts_with("warning: the Jacobian is near-singular here (condition number ")
            && out
                .stderr
                .contains("small torque errors give large wrench errors"),
        "{}",
        out.stderr
    );
}

/// Every format writes a negative zero as 0.0: the PUMA 560's Jacobian at this pose has
/// entries that round to -0.0, which the JSON document once printed as `-0.0`.
#[test]
fn negative_zero_is_written_as_zero_everywhere() {
    for format in ["json", "csv"] {
        for cmd in [
            format!("jacobian --robot puma560 --q 0,45,-90,0,30,0 --format {format}"),
            format!("ellipsoid --robot puma560 --q 0,45,-90,0,30,0 --format {format}"),
            format!("ik --robot planar-3r --pose x=0.6,y=0,phi=-90 --format {format}"),
            format!("torques --robot puma560 --q 0,45,-90,0,30,0 --force fz=-20 --format {format}"),
        ] {
            let out = run_line(&cmd);
            assert_eq!(out.code, 0, "{cmd}: {}", out.stderr);
            assert!(
                !out.stdout.contains("-0.0,")
                    && !out.stdout.contains("-0.0]")
                    && !out.stdout.contains("-0.0\n")
                    && !out.stdout.contains("-0.0}"),
                "{cmd}: {}",
                out.stdout
            );
        }
    }
}

/// The exit codes read the same in `--help`, `sweep --help`, the manual page and the README.
#[test]
fn exit_codes_are_listed_alike_everywhere() {
    let squash = |s: &str| s.split_whitespace().collect::<Vec<_>>().join(" ");
    let help = run_line("--help").stdout;
    let from = help.find("Exit codes:").expect("--help lists the exit codes");
    let sentence = squash(&help[from..]);
    assert!(sentence.contains("130 interrupted"), "{sentence}");
    let sweep = run_line("sweep --help").stdout;
    assert!(squash(&sweep).contains(&sentence), "sweep --help");
    let man = run_line("man").stdout.replace("\\-", "-").replace("\\*(Aq", "'");
    assert!(squash(&man).contains(&sentence), "the manual page");
    let readme = std::fs::read_to_string("README.md").unwrap();
    assert!(squash(&readme).contains(&sentence), "README: {sentence}");
}

/// Completion scripts offer the built-in robot names for --robot (beside files).
#[test]
fn completions_know_the_built_in_robots() {
    for shell in ["bash", "zsh", "fish"] {
        let script = run_line(&format!("completions {shell}")).stdout;
        for name in statics::builtin::NAMES {
            assert!(script.contains(name), "{shell}: {name}");
        }
    }
    // bash, run for real where it is installed: `statics torques --robot pla<TAB>`.
    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("statics.bash");
    std::fs::write(&script, run_line("completions bash").stdout).unwrap();
    let probe = format!(
        "source {}\nCOMP_WORDS=(statics torques --robot pla); COMP_CWORD=3\n_statics statics pla --robot\nprintf '%s\\n' \"${{COMPREPLY[@]}}\"\n",
        script.display()
    );
    match std::process::Command::new("bash")
        .arg("-c")
        .arg(&probe)
        .current_dir(dir.path())
        .output()
    {
        Ok(out) => {
            let offered = String::from_utf8_lossy(&out.stdout);
            assert!(
                offered.lines().any(|l| l == "planar-3r") && offered.lines().any(|l| l == "planar-pr"),
                "{offered}"
            );
        }
        Err(_) => eprintln!("bash is not installed: the completion script was only read"),
    }
}

/// A manual page per command, each with its options and the exit status, readable by man.
#[test]
fn every_command_has_a_manual_page() {
    let dir = tempfile::tempdir().unwrap();
    let out = run(&["man", "--dir", dir.path().to_str().unwrap()]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    for (page, option) in [
        ("statics-torques.1", "currents"),
        ("statics-sweep.1", "vary"),
        ("statics-run.1", "only"),
        ("statics-stiffness.1", "force"),
    ] {
        let text = std::fs::read_to_string(dir.path().join(page)).unwrap();
        assert!(
            text.contains(&format!("\\-\\-{option}")),
            "{page} documents --{option}"
        );
        assert!(text.contains(".SH \"EXIT STATUS\""), "{page}");
        if let Ok(shown) = std::process::Command::new("man")
            .arg("-l")
            .arg(dir.path().join(page))
            .env("MANPAGER", "cat")
            .output()
        {
            if shown.status.success() {
                assert!(
                    String::from_utf8_lossy(&shown.stdout).contains("EXIT STATUS"),
                    "{page} as man shows it"
                );
            }
        }
    }
    let one = run_line("man wrench").stdout;
    assert!(one.contains(".TH statics-wrench 1"), "{one}");
    // Examples are set as written (no fill, no justified gaps), and the exit codes stand
    // once, in their own section.
    let lines: Vec<&str> = one.lines().collect();
    let example = lines
        .iter()
        .position(|l| l.starts_with("  statics "))
        .expect("an example line");
    assert_eq!(
        lines[..example].iter().rev().find(|l| l.starts_with('.')),
        Some(&".nf")
    );
    assert_eq!(one.matches("Exit codes:").count(), 1, "{one}");
    let out = run_line("man nope");
    assert_eq!(out.code, 1);
    assert!(
        out.stderr
            .contains("man: no command 'nope' (commands: torques, wrench,"),
        "{}",
        out.stderr
    );
}

/// Joint numbers are integers in JSON and CSV: `4`, not `4.0` (a script comparing with a
/// string, or indexing with it, gets what it expects).
#[test]
fn joint_numbers_are_integers() {
    let v = json(&[
        "capacity",
        "--robot",
        "ur5",
        "--q",
        "0,-90,90,-90,-90,0",
        "--direction",
        "fz=-1",
        "--format",
        "json",
    ]);
    assert!(
        v["limiting_joint"].is_u64() && v["payload_limiting_joint"].is_u64(),
        "{v}"
    );
    let out = run(&[
        "sweep",
        "--robot",
        "ur5",
        "--vary",
        "q2=-90:0:45",
        "--q",
        "0,-60,80,-100,-90,0",
        "--capacity",
        "fz=-1",
        "--format",
        "csv",
    ]);
    let last: Vec<&str> = out
        .stdout
        .lines()
        .map(|l| l.rsplit(',').next().unwrap())
        .collect();
    assert_eq!(last[0], "limiting_joint");
    assert!(last[1..].iter().all(|c| c.parse::<u32>().is_ok()), "{last:?}");
}

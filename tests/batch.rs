//! Batch mode: a controller's torque log of the vertical 2R arm (generated here from a known
//! payload with example B's closed forms) gives back every row's wrench and mass; input from
//! a pipe is answered row by row; bad rows are reported and carried through.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use assert_cmd::cargo::cargo_bin;
use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};

mod common;

const G: f64 = 9.81;

/// Torques of the vertical 2R arm holding `m` kg still at (t1, t2) degrees: example B's
/// G(q) plus J^T (0, m g), with J's y row (l1 c1 + l2 c12, l2 c12).
fn torques(t1: f64, t2: f64, m: f64) -> (f64, f64) {
    let (m1, m2, l1, l2) = (100.0, 50.0, 0.8, 0.8);
    let (c1, c12) = (t1.to_radians().cos(), (t1 + t2).to_radians().cos());
    let g1 = (m1 / 2.0 + m2) * G * l1 * c1 + m2 / 2.0 * G * l2 * c12;
    let g2 = m2 / 2.0 * G * l2 * c12;
    (g1 + m * G * (l1 * c1 + l2 * c12), g2 + m * G * l2 * c12)
}

/// A log of `rows` samples: time stamp, joint angles sweeping through the workspace, and
/// the torques of a payload that changes every 1,000 samples.
fn log(rows: usize) -> (String, Vec<(f64, f64, f64)>) {
    let mut text = String::from("t,q1,q2,tau1,tau2\n");
    let mut truth = Vec::with_capacity(rows);
    for i in 0..rows {
        let t1 = -60.0 + 120.0 * (i as f64 * 0.001).sin().abs();
        let t2 = 30.0 + 100.0 * (i as f64 * 0.0007).cos().abs();
        let m = 2.0 + (i / 1000 % 7) as f64;
        let (a, b) = torques(t1, t2, m);
        text.push_str(&format!("{:.3},{t1:?},{t2:?},{a:?},{b:?}\n", i as f64 * 0.001));
        truth.push((t1, t2, m));
    }
    (text, truth)
}

fn run_file(args: &[&str], input: &std::path::Path) -> (i32, String, String) {
    let out = Command::new(cargo_bin("statics"))
        .args(args)
        .arg("--input")
        .arg(input)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn a_long_torque_log_weighs_every_row() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("log.csv");
    let (text, truth) = log(100_000);
    std::fs::write(&path, text).unwrap();
    let (code, out, err) = run_file(&["estimate-mass", "--robot", "vertical-2r"], &path);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    // Rows repeat their joint values and efforts, then the answer and its conditioning.
    assert_eq!(lines.next(), Some("t,q1,q2,tau1,tau2,mass,fx,fy,cond,error"));
    let mut count = 0;
    for (i, (line, (_, _, m))) in lines.zip(&truth).enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(
            cells[0],
            format!("{:.3}", i as f64 * 0.001),
            "the time stamp passes through"
        );
        let (mass, fx, fy): (f64, f64, f64) = (
            cells[5].parse().unwrap(),
            cells[6].parse().unwrap(),
            cells[7].parse().unwrap(),
        );
        // To 1e-9 relative: the log's torques (~1e3 N m) carry rounding of ~1e-13 N m that
        // J^-T amplifies where the arm is less well conditioned.
        let tol = 1e-9 * (m * G);
        assert!((mass - m).abs() < 1e-9 * m, "row {i}: {mass} vs {m}");
        assert!(
            fx.abs() < tol && (fy - m * G).abs() < tol,
            "row {i}: F = ({fx}, {fy})"
        );
        assert_eq!(cells[9], "");
        count += 1;
    }
    assert_eq!(count, truth.len());
}

/// Peak memory of a batch run does not grow with the log.
#[test]
fn batch_memory_is_flat() {
    let dir = tempfile::tempdir().unwrap();
    let peak = |rows: usize| -> Option<f64> {
        let path = dir.path().join(format!("log{rows}.csv"));
        std::fs::write(&path, log(rows).0).unwrap();
        let args = ["wrench", "--robot", "vertical-2r", "--input"].map(std::ffi::OsStr::new);
        let (kb, _, _) = common::peak_kb(&[&args[..], &[path.as_os_str()]].concat())?;
        Some(kb)
    };
    let (Some(small), Some(large)) = (peak(10_000), peak(100_000)) else {
        return;
    };
    assert!(
        (large - small).abs() <= 0.1 * small,
        "peak RSS {small} kB for 1e4 rows, {large} kB for 1e5"
    );
}

#[test]
fn a_pipe_is_answered_row_by_row() {
    let mut child = Command::new(cargo_bin("statics"))
        .args(["wrench", "--robot", "vertical-2r", "--input", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    let mut line = String::new();
    writeln!(stdin, "t,q1,q2,tau1,tau2").unwrap();
    stdout.read_line(&mut line).unwrap();
    assert_eq!(line, "t,q1,q2,tau1,tau2,fx,fy,cond,error\n");
    for (k, m) in [(1, 3.0), (2, 4.5)] {
        let (a, b) = torques(60.0, -90.0, m);
        writeln!(stdin, "{k},60,-90,{a:?},{b:?}").unwrap();
        stdin.flush().unwrap();
        // The answer arrives while the pipe is still open.
        line.clear();
        stdout.read_line(&mut line).unwrap();
        let cells: Vec<&str> = line.trim_end().split(',').collect();
        assert_eq!(cells[0], k.to_string());
        let fy: f64 = cells[6].parse().unwrap();
        assert!((fy - m * G).abs() < 1e-9, "{line}");
    }
    drop(stdin);
    assert!(child.wait().unwrap().success());
}

#[test]
fn bad_rows_are_carried_through_and_counted() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mixed.csv");
    let (a, b) = torques(60.0, -90.0, 5.0);
    std::fs::write(
        &path,
        format!(
            "t,q1,q2,tau1,tau2\n1,60,-90,{a:?},{b:?}\n2,90,0,1,1\n3,sixty,-90,1,1\n4,60,-90,{a:?},{b:?}\n"
        ),
    )
    .unwrap();
    let (code, out, err) = run_file(&["estimate-mass", "--robot", "vertical-2r"], &path);
    assert_eq!(code, 3, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 5);
    let mass: f64 = lines[1].split(',').nth(5).unwrap().parse().unwrap();
    assert!((mass - 5.0).abs() < 1e-9, "{}", lines[1]);
    assert!(
        lines[2].starts_with("2,90,0,1,1,,,,,") && lines[2].contains("line 3: the mass is not identified"),
        "{}",
        lines[2]
    );
    assert!(
        lines[3].starts_with("3,sixty,-90,1,1,,,,,line 4: q1 'sixty' is not a number"),
        "{}",
        lines[3]
    );
    assert!(lines[4].starts_with("4,"), "{}", lines[4]);
    assert!(
        err.contains("mixed.csv:3: the mass is not identified") && err.contains("mixed.csv:4: q1 'sixty'"),
        "{err}"
    );
    assert!(
        err.trim_end()
            .ends_with("error: 2 of 4 rows could not be computed (their `error` cells say why)"),
        "{err}"
    );
    let (code, out, err) = run_file(&["estimate-mass", "--robot", "vertical-2r", "--strict"], &path);
    assert_eq!(code, 1);
    assert_eq!(
        out.lines().count(),
        2,
        "the header and the good row before the bad one: {out}"
    );
    assert!(
        err.starts_with("error: --strict:") && err.contains("mixed.csv:3"),
        "{err}"
    );
}

#[test]
fn command_line_values_apply_to_rows_without_the_column() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("forces.csv");
    std::fs::write(&path, "label,fy\nup,10\ndown,-10\n").unwrap();
    let (code, out, err) = run_file(
        &[
            "torques",
            "--robot",
            "planar-3r",
            "--q",
            "61.9974,-105.0701,-46.9273",
            "--force",
            "fx=1",
            "--no-gravity",
        ],
        &path,
    );
    assert_eq!(code, 0, "{err}");
    let rows: Vec<Vec<String>> = out
        .lines()
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    // Every input column first, in order (the used q columns restate the results q1..q3).
    assert_eq!(rows[0][..6], ["label", "fy", "q1", "q2", "q3", "tau1"]);
    // tau1 = J_x1 fx + J_y1 fy with J_x1 = 0 (the pin is level with joint 1) and J_y1 = 0.6.
    let tau1: f64 = rows[2][5].parse().unwrap();
    assert!((tau1 + 6.0).abs() < 1e-4, "{tau1}");
    assert_eq!(rows[2][0], "down");
    // JSON carries the same rows, with text columns as strings.
    let (code, out, _) = run_file(
        &[
            "torques",
            "--robot",
            "planar-3r",
            "--q",
            "10,20,30",
            "--format",
            "json",
        ],
        &path,
    );
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v[1]["label"], "down");
    assert!(v[1]["error"].is_null());
}

#[test]
fn a_header_without_joint_columns_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("nothing.csv");
    std::fs::write(&path, "t,tau1,tau2\n0,1,2\n").unwrap();
    let (code, _, err) = run_file(&["wrench", "--robot", "vertical-2r"], &path);
    assert_eq!(code, 1);
    assert!(
        err.contains("the header needs columns q1..q2 or the joint names shoulder, elbow (or the pose columns x, y), or give --q or --pose"),
        "{err}"
    );
    let (code, _, err) = run_file(&["fk", "--robot", "vertical-2r"], &path);
    assert_eq!(code, 1);
    assert!(
        err.contains("--input works with torques, wrench, estimate-mass, jacobian and sensor, not fk"),
        "{err}"
    );
}

#[test]
fn completions_and_man_page() {
    for shell in ["bash", "zsh", "fish"] {
        let out = Command::new(cargo_bin("statics"))
            .args(["completions", shell])
            .output()
            .unwrap();
        assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(
            text.contains("estimate-mass") && text.contains("robot"),
            "{shell}"
        );
    }
    let out = Command::new(cargo_bin("statics")).arg("man").output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.starts_with(".ie") && text.contains(".TH statics 1"),
        "{}",
        &text[..80]
    );
}

/// Rows answered in parallel blocks come out in input order, byte for byte the same with one
/// thread and with every core, bad rows included; under --strict the output ends just before
/// the first bad row, however deep in the file it is.
#[test]
fn parallel_blocks_keep_the_input_order() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("long.csv");
    let (mut text, _) = log(20_000);
    // A bad row deep in the file (past several 1,024-row blocks), and one more later.
    text = text
        .lines()
        .enumerate()
        .map(|(i, l)| match i {
            12_345 | 17_000 => format!("{i},sixty,-90,1,1\n"),
            _ => format!("{l}\n"),
        })
        .collect();
    std::fs::write(&path, &text).unwrap();
    let run = |threads: &str, strict: bool| {
        let mut cmd = Command::new(cargo_bin("statics"));
        cmd.args(["wrench", "--robot", "vertical-2r", "--format", "csv", "--input"])
            .arg(&path)
            .env("RAYON_NUM_THREADS", threads);
        if strict {
            cmd.arg("--strict");
        }
        cmd.output().unwrap()
    };
    let (one, many) = (run("1", false), run("2", false));
    assert_eq!(
        one.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&one.stderr)
    );
    assert!(
        one.stdout == many.stdout,
        "rows differ between one thread and two"
    );
    assert_eq!(one.stderr, many.stderr);
    let out = String::from_utf8(many.stdout).unwrap();
    let ids: Vec<&str> = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(ids.len(), 20_000);
    let input_ids: Vec<&str> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(ids, input_ids, "rows out of order");
    let strict = run("2", true);
    assert_eq!(strict.status.code(), Some(1));
    let kept = String::from_utf8(strict.stdout).unwrap();
    assert_eq!(
        kept.lines().count(),
        1 + 12_344,
        "the header and the rows before the bad one"
    );
    let stderr = String::from_utf8(strict.stderr).unwrap();
    assert!(stderr.contains(":12346: "), "{stderr}");
}

/// Torque rows from joint values take a path of their own (no query per row); each row
/// must read exactly as the single query `statics torques --q ...` reads, utilisation of
/// tau_max and wrench columns included, and bad rows must fail with the same words.
#[test]
fn torque_rows_match_single_queries() {
    let robot = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/vertical-2r-limits.yaml");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("q.csv");
    // Row b pushes joint 2 past its tau_max of 600 N m.
    let rows = [("a", "10,-20", "5"), ("b", "0,0", "600"), ("c", "45,-45", "0")];
    let mut text = String::from("id,q1,q2,fy\n");
    for (id, q, fy) in rows {
        text.push_str(&format!("{id},{q},{fy}\n"));
    }
    text.push_str("d,1,x,0\n");
    std::fs::write(&path, &text).unwrap();
    let run = |args: &[&str]| {
        let out = Command::new(cargo_bin("statics")).args(args).output().unwrap();
        (
            out.status.code(),
            String::from_utf8(out.stdout).unwrap(),
            String::from_utf8(out.stderr).unwrap(),
        )
    };
    let input = path.to_str().unwrap();
    let (code, batch, stderr) = run(&[
        "torques", "--robot", robot, "--force", "fx=3", "--format", "csv", "--input", input,
    ]);
    assert_eq!(code, Some(3), "{stderr}");
    let lines: Vec<&str> = batch.lines().collect();
    // The input's columns as they are, then the results they do not restate.
    assert_eq!(lines[0], "id,q1,q2,fy,tau1,tau2,g1,g2,util1,util2,error");
    for (k, (_, q, fy)) in rows.iter().enumerate() {
        let force = format!("fx=3,fy={fy}");
        let (_, single, warning) = run(&[
            "torques", "--robot", robot, "--q", q, "--force", &force, "--format", "csv",
        ]);
        // The single answer's results (after q1, q2) are the batch row's (after id, q1, q2, fy).
        let single_row: Vec<&str> = single.lines().nth(1).unwrap().split(',').collect();
        let batch_row: Vec<&str> = lines[k + 1].split(',').collect();
        assert_eq!(
            batch_row[4..],
            [&single_row[2..], &[""]].concat()[..],
            "row {}",
            k + 1
        );
        let given: Vec<f64> = q.split(',').map(|v| v.parse().unwrap()).collect();
        let shown: Vec<f64> = batch_row[1..3].iter().map(|v| v.parse().unwrap()).collect();
        assert_eq!(given, shown, "row {}", k + 1);
        if k == 1 {
            // The same sentence for the first joint past its limit.
            let first = warning.lines().next().unwrap();
            let sentence = first.trim_start_matches("warning: ");
            assert!(stderr.contains(&format!(":3: {sentence}")), "{stderr}\n{warning}");
        }
    }
    assert!(
        lines[4].ends_with("line 5: q2 'x' is not a number"),
        "{}",
        lines[4]
    );
    assert!(stderr.contains(":5: q2 'x' is not a number"), "{stderr}");
}

/// A wrench log of a redundant arm (a PUMA 560 with the task space [x, y, z]: J^T is 6 x 3)
/// cannot be answered row by row without the pseudo-inverse: one refusal before any row,
/// not an error cell per row; with --pinv the rows are answered.
#[test]
fn a_wrench_log_without_an_inverse_is_refused_once() {
    let dir = tempfile::tempdir().unwrap();
    let arm = dir.path().join("puma-xyz.yaml");
    let base = std::fs::read_to_string("robots/puma560.yaml").unwrap();
    std::fs::write(&arm, format!("{base}task_space: [x, y, z]\n")).unwrap();
    let log = dir.path().join("log.csv");
    std::fs::write(&log, "q1,q2,q3,q4,q5,q6,tau1,tau2,tau3,tau4,tau5,tau6\n0,40,-80,10,30,0,1,2,3,0,0,0\n10,40,-80,10,30,0,1,2,3,0,0,0\n").unwrap();
    let (code, out, err) = run_file(&["wrench", "--robot", arm.to_str().unwrap()], &log);
    assert_eq!(code, 1, "{out}");
    assert!(out.is_empty(), "{out}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("cannot invert J^T") && err.contains("--pinv"),
        "{err}"
    );
    let (code, out, err) = run_file(&["wrench", "--robot", arm.to_str().unwrap(), "--pinv"], &log);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().count(), 3, "{out}");
}

/// `-o FILE` for batch rows: written whole (rows with errors included, exit 3), its
/// extension naming the format, never an input, and left as it was when --strict stops.
#[test]
fn batch_rows_go_to_a_file() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("q.csv");
    std::fs::write(&input, "q1,q2,q3\n10,20,30\n1,2\n").unwrap();
    let input = input.to_str().unwrap();
    let at = |n: &str| dir.path().join(n).to_str().unwrap().to_string();
    let out = common::run(&[
        "torques",
        "--robot",
        "planar-3r",
        "--input",
        input,
        "-o",
        &at("rows.json"),
    ]);
    assert_eq!(out.code, 3, "{}", out.stderr);
    assert!(out.stdout.is_empty());
    let rows: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(at("rows.json")).unwrap()).unwrap();
    assert_eq!(rows.as_array().unwrap().len(), 2);
    assert!(rows[1]["error"].as_str().unwrap().contains("2 fields"));
    let out = common::run(&["torques", "--robot", "planar-3r", "--input", input, "-o", input]);
    assert!(
        out.code == 1 && out.stderr.contains("an output may not replace an input"),
        "{}",
        out.stderr
    );
    let out = common::run(&[
        "torques",
        "--robot",
        "planar-3r",
        "--input",
        input,
        "-o",
        &at("rows.json"),
        "--format",
        "csv",
    ]);
    assert!(
        out.code == 1 && out.stderr.contains("does not match the CSV"),
        "{}",
        out.stderr
    );
    std::fs::write(at("keep.csv"), "old").unwrap();
    let out = common::run(&[
        "torques",
        "--robot",
        "planar-3r",
        "--input",
        input,
        "-o",
        &at("keep.csv"),
        "--strict",
    ]);
    assert_eq!(out.code, 1);
    assert_eq!(std::fs::read_to_string(at("keep.csv")).unwrap(), "old");
}

/// Joint columns may be named by the robot's joints, in any order (a ROS `joint_states`
/// export): the torques are example B's closed-form G row by row, and a weighing from such a
/// file finds the payload its torques were made with; a header naming joints both ways is
/// refused.
#[test]
fn joint_columns_may_be_the_joints_names_in_any_order() {
    let dir = tempfile::tempdir().unwrap();
    let poses = [(60.0, -90.0), (10.0, 35.0), (-20.0, 100.0)];
    let mut by_name = String::from("elbow,stamp,shoulder\n");
    let mut weighed = String::from("tau2,elbow,tau1,shoulder\n");
    for (k, (t1, t2)) in poses.iter().enumerate() {
        by_name += &format!("{t2},{k},{t1}\n");
        let (tau1, tau2) = torques(*t1, *t2, 4.0);
        weighed += &format!("{tau2},{t2},{tau1},{t1}\n");
    }
    let file = dir.path().join("states.csv");
    std::fs::write(&file, &by_name).unwrap();
    let out = common::run(&[
        "torques",
        "--robot",
        "vertical-2r",
        "--input",
        file.to_str().unwrap(),
        "--format",
        "csv",
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let lines: Vec<&str> = out.stdout.lines().collect();
    // The input's columns as they are, then q1, q2 (named columns do not restate them).
    assert!(
        lines[0].starts_with("elbow,stamp,shoulder,q1,q2,tau1,tau2"),
        "{}",
        lines[0]
    );
    for (line, (t1, t2)) in lines[1..].iter().zip(poses) {
        let cells: Vec<f64> = line.split(',').take(7).map(|c| c.parse().unwrap()).collect();
        let (g1, g2) = torques(t1, t2, 0.0);
        assert_eq!((cells[3], cells[4]), (t1, t2));
        assert!(
            (cells[5] - g1).abs() < 1e-9 && (cells[6] - g2).abs() < 1e-9,
            "{line}"
        );
    }
    let log = dir.path().join("weighed.csv");
    std::fs::write(&log, &weighed).unwrap();
    let v = common::json(&[
        "estimate-mass",
        "--robot",
        "vertical-2r",
        "--measurements",
        log.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!((common::field(&v, "mass") - 4.0).abs() < 1e-9, "{v}");
    std::fs::write(&file, "q1,q2,elbow\n1,2,3\n").unwrap();
    let out = common::run(&[
        "torques",
        "--robot",
        "vertical-2r",
        "--input",
        file.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr
            .contains("both as q1..q2 and by the joints' names (elbow)"),
        "{}",
        out.stderr
    );
}

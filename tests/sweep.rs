//! `statics sweep` end to end: joint and pose sweeps against closed-form expectations
//! (textbook figures 6.2 and 6.3, example 6.2's gravity formula), skipped and strict
//! points, every format, atomic -o, and the SVG plot.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use assert_cmd::Command;
use std::path::Path;

mod common;
use common::{run, run_line};

fn csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

fn col(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"))
}

const FIG: &str = "sweep --robot planar-3r --vary x=0.2:1.1:0.01 --pose y=0,phi=0 --format csv";

/// Figure 6.2: pushing up with 10 N, tau1 = 10 px and tau3 = 1 N m on every row.
#[test]
fn figure_6_2() {
    let out = run_line(&format!("{FIG} --force fy=10"));
    assert_eq!(out.code, 0, "{}", out.stderr);
    let (h, rows) = csv(&out.stdout);
    assert_eq!(h[..4], ["x", "q1", "q2", "q3"]);
    assert_eq!(rows.len(), 91);
    assert_eq!(rows[90][0], 1.1, "STOP is included");
    let (t1, t3) = (col(&h, "tau1"), col(&h, "tau3"));
    for r in &rows {
        assert!(
            (r[t1] - 10.0 * r[0]).abs() < 1e-9,
            "x = {}: tau1 = {}",
            r[0],
            r[t1]
        );
        assert!((r[t3] - 1.0).abs() < 1e-9, "x = {}: tau3 = {}", r[0], r[t3]);
    }
}

/// Figure 6.3: pushing right with 10 N, tau1 = tau3 = 0 and tau2 falls to 0 at full reach.
#[test]
fn figure_6_3() {
    let out = run_line(&format!("{FIG} --force fx=10"));
    assert_eq!(out.code, 0, "{}", out.stderr);
    let (h, rows) = csv(&out.stdout);
    let (t1, t2, t3) = (col(&h, "tau1"), col(&h, "tau2"), col(&h, "tau3"));
    for r in &rows {
        assert!(r[t1].abs() < 1e-9 && r[t3].abs() < 1e-9, "x = {}: {r:?}", r[0]);
    }
    for w in rows.windows(2) {
        assert!(
            w[1][t2] < w[0][t2],
            "tau2 must fall as the arm extends: {} then {}",
            w[0][t2],
            w[1][t2]
        );
    }
    // tau2 = 10 N times the elbow's height: 5 N m at x = 0.2 (wrist at 0.1 m), 0 at x = 1.1.
    let elbow_height = (0.5f64.powi(2) - 0.05f64.powi(2)).sqrt();
    assert!((rows[0][t2] - 10.0 * elbow_height).abs() < 1e-9);
    assert!(rows[90][t2].abs() < 1e-6);
}

/// A joint sweep of the vertical 2R arm against example 6.2's closed-form gravity torques.
#[test]
fn joint_sweep_matches_closed_form_gravity() {
    let out = run_line("sweep --robot vertical-2r --vary q1=-90:90:15 --q 0,30 --format csv");
    assert_eq!(out.code, 0, "{}", out.stderr);
    let (h, rows) = csv(&out.stdout);
    assert_eq!(h[..3], ["swept_q1", "q1", "q2"]);
    assert_eq!(rows.len(), 13);
    let (m1, m2, l1, l2, g) = (100.0, 50.0, 0.8, 0.8, 9.81);
    for r in &rows {
        assert_eq!(r[0], r[1], "the swept column is q1");
        assert_eq!(r[2], 30.0, "q2 comes from --q");
        let (t1, t12) = (r[1].to_radians(), (r[1] + r[2]).to_radians());
        let g1 = (m1 / 2.0 + m2) * g * l1 * t1.cos() + m2 / 2.0 * g * l2 * t12.cos();
        let g2 = m2 / 2.0 * g * l2 * t12.cos();
        assert!((r[col(&h, "tau1")] - g1).abs() < 1e-9 && (r[col(&h, "tau2")] - g2).abs() < 1e-9);
    }
}

#[test]
fn unreachable_points_are_skipped_or_strict() {
    let out = run_line("sweep --robot planar-3r --vary x=0.9:1.3:0.1 --pose y=0,phi=0 --format csv");
    assert_eq!(out.code, 0);
    assert_eq!(csv(&out.stdout).1.len(), 3);
    assert!(
        out.stderr
            .starts_with("warning: 2 of 5 points skipped (first at x = 1.2"),
        "{}",
        out.stderr
    );
    assert!(out.stderr.contains("last at x = 1.3") && out.stderr.contains("out of reach by"));
    let out = run_line("sweep --robot planar-3r --vary x=0.9:1.3:0.1 --pose y=0,phi=0 --format csv --strict");
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.starts_with("error: --strict: point x = 1.2"),
        "{}",
        out.stderr
    );
    let out = run_line("sweep --robot planar-3r --vary x=2:3:0.5 --pose y=0,phi=0");
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.contains("no point of the sweep could be computed"),
        "{}",
        out.stderr
    );
}

#[test]
fn numerical_ik_sweep_stays_continuous() {
    let out = run_line(
        "sweep --robot puma560 --vary z=0.1:0.4:0.01 --pose x=0.45,y=0.15,roll=0,pitch=90,yaw=0 --format csv",
    );
    assert_eq!(out.code, 0, "{}", out.stderr);
    let (_, rows) = csv(&out.stdout);
    assert_eq!(rows.len(), 31);
    for w in rows.windows(2) {
        for (j, (a, b)) in w[0].iter().zip(&w[1]).enumerate().take(7).skip(1) {
            assert!((b - a).abs() < 10.0, "joint {j} jumps from {a} to {b}");
        }
    }
}

#[test]
fn every_format_carries_the_same_rows() {
    let base = "sweep --robot vertical-2r --vary x=0.5:1.0:0.25 --pose y=0.3";
    let (h, rows) = csv(&run_line(&format!("{base} --format csv")).stdout);
    let json: serde_json::Value =
        serde_json::from_str(&run_line(&format!("{base} --format json")).stdout).unwrap();
    let list = json.as_array().unwrap();
    assert_eq!(list.len(), rows.len());
    for (obj, row) in list.iter().zip(&rows) {
        for (name, v) in h.iter().zip(row) {
            assert_eq!(obj[name].as_f64().unwrap(), *v, "{name}");
        }
    }
    let table = run_line(&format!("{base} --format table --precision 3")).stdout;
    let lines: Vec<&str> = table.lines().collect();
    assert_eq!(lines.len(), 2 + rows.len());
    assert!(lines[0].contains("tau2") && lines[2].contains(&format!("{:.3}", rows[0][col(&h, "tau1")])));
}

#[test]
fn output_file_is_atomic() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("fig.csv");
    let p = path.to_str().unwrap();
    std::fs::write(&path, "precious\n").unwrap();
    // A failing run leaves the existing file alone and no temporary file behind.
    let out = run_line(&format!(
        "sweep --robot planar-3r --vary x=0.9:1.3:0.1 --pose y=0,phi=0 --strict -o {p}"
    ));
    assert_eq!(out.code, 1);
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "precious\n");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    // A good run replaces it, as CSV because of the extension, and prints nothing.
    let out = run_line(&format!(
        "sweep --robot planar-3r --vary x=0.5:0.7:0.1 --pose y=0,phi=0 -o {p}"
    ));
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(out.stdout.is_empty());
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.starts_with("x,q1,q2,q3,tau1"), "{text}");
    assert_eq!(csv(&text).1.len(), 3);
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn bad_output_paths_are_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    let out = run_line(&format!(
        "sweep --robot planar-3r --vary x=0.5:0.7:0.1 --pose y=0,phi=0 -o {d}"
    ));
    assert_eq!(out.code, 1);
    assert!(out.stderr.contains("it is a directory"), "{}", out.stderr);
    let out = run_line(&format!(
        "sweep --robot planar-3r --vary x=0.5:0.7:0.1 --pose y=0,phi=0 -o {d}/no/such.csv"
    ));
    assert_eq!(out.code, 1);
    assert!(out.stderr.contains("does not exist"), "{}", out.stderr);
}

#[test]
fn bad_sweeps_name_the_problem() {
    let cases = [
        (
            "sweep --robot planar-3r --vary x=0:1:0 --pose y=0,phi=0",
            "STEP is zero",
        ),
        (
            "sweep --robot planar-3r --vary x=1:0:0.1 --pose y=0,phi=0",
            "the range is empty",
        ),
        (
            "sweep --robot planar-3r --vary x=0:1:1e-12 --pose y=0,phi=0",
            "--points N",
        ),
        (
            "sweep --robot planar-3r --vary x=0.2:1.1:0.1 --pose y=0",
            "missing: phi",
        ),
        (
            "sweep --robot planar-3r --vary z=0:1:0.1 --pose y=0,phi=0",
            "neither a pose component",
        ),
        (
            "sweep --robot planar-3r --vary q4=0:1:0.1 --q 0,0,0",
            "q1..q3, not q4",
        ),
        ("sweep --robot planar-3r --vary q1=0:90:10", "needs --q"),
        (
            "sweep --robot planar-3r --vary x=0.2:1:0.1 --pose y=0,phi=0,x=1",
            "swept by --vary",
        ),
    ];
    for (cmd, want) in cases {
        let out = run_line(cmd);
        assert_eq!(out.code, 1, "{cmd}: {}", out.stderr);
        assert!(
            out.stderr.starts_with("error: ") && out.stderr.contains(want),
            "{cmd}: {}",
            out.stderr
        );
        assert_eq!(out.stderr.lines().count(), 1);
    }
}

#[test]
fn points_replace_the_step() {
    let out = run_line("sweep --robot planar-3r --vary x=0.2:1.1 --points 4 --pose y=0,phi=0 --format csv");
    let (_, rows) = csv(&out.stdout);
    let xs: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(xs.len(), 4);
    assert!((xs[1] - 0.5).abs() < 1e-12 && xs[3] == 1.1);
}

#[test]
fn svg_plot_has_one_line_per_joint() {
    let dir = tempfile::tempdir().unwrap();
    let svg_path = dir.path().join("fig.svg");
    let out = run(&[
        "sweep",
        "--robot",
        "puma560",
        "--vary",
        "q2=-45:225:5",
        "--q",
        "0,0,-90,0,0,0",
        "--force",
        "fz=20",
        "--plot",
        svg_path.to_str().unwrap(),
        "--format",
        "csv",
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let text = std::fs::read_to_string(&svg_path).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    // Data lines: thick polylines (2 px on screen, drawn at four times the resolution) with
    // more than two points (legend swatches have two).
    let lines = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke-width") == Some("8"))
        .filter(|n| {
            n.attribute("points")
                .is_some_and(|p| p.split_whitespace().count() > 2)
        })
        .count();
    assert_eq!(lines, 6);
    let texts: Vec<String> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text())
        .map(|t| t.trim().to_string())
        .collect();
    for want in [
        "tau1 (j1)",
        "tau6 (j6)",
        "q2 (deg)",
        "joint torque (N m)",
        "puma560: joint efforts, fz = 20.00 N (world frame), gravity on, no payload",
    ] {
        assert!(texts.iter().any(|t| t == want), "no text {want:?} in {texts:?}");
    }
    assert!(Path::new(&svg_path).exists());
}

/// Ctrl-C in the middle of a long sweep: exit 130, the existing file untouched, and no
/// partial file left beside it.
#[test]
fn interrupted_sweep_leaves_no_partial_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("long.csv");
    std::fs::write(&path, "precious\n").unwrap();
    let child = std::process::Command::new(assert_cmd::cargo::cargo_bin("statics"))
        .args([
            "sweep",
            "--robot",
            "planar-3r",
            "--vary",
            "x=0.2:1.1",
            "--points",
            "100000000",
            "--pose",
            "y=0,phi=0",
        ])
        .arg("-o")
        .arg(&path)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until rows are being written to the temporary file.
    let started = std::time::Instant::now();
    while std::fs::read_dir(dir.path()).unwrap().count() < 2 && started.elapsed().as_secs() < 20 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_millis(200));
    let killed = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(130),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).starts_with("error: interrupted;"));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "precious\n");
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
}

/// A long sweep runs in parallel chunks: rows still come in order, complete, identical from
/// run to run and across formats.
#[test]
fn long_sweeps_are_ordered_deterministic_and_format_independent() {
    let cmd = "sweep --robot planar-3r --vary x=0.2:1.1 --points 40000 --pose y=0,phi=0 --force fy=10";
    let a = run_line(&format!("{cmd} --format csv"));
    let b = run_line(&format!("{cmd} --format csv"));
    assert_eq!(a.code, 0, "{}", a.stderr);
    assert_eq!(a.stdout, b.stdout, "identical across runs");
    let (h, rows) = csv(&a.stdout);
    assert_eq!(rows.len(), 40000);
    let t1 = col(&h, "tau1");
    for w in rows.windows(2) {
        assert!(w[1][0] > w[0][0], "rows out of order at x = {}", w[0][0]);
    }
    assert!(rows.iter().all(|r| (r[t1] - 10.0 * r[0]).abs() < 1e-9));
    let json: serde_json::Value =
        serde_json::from_str(&run_line(&format!("{cmd} --format json")).stdout).unwrap();
    let list = json.as_array().unwrap();
    assert_eq!(list.len(), rows.len());
    for (obj, row) in list.iter().zip(&rows).step_by(997) {
        for (name, v) in h.iter().zip(row) {
            assert_eq!(obj[name].as_f64().unwrap(), *v, "{name}");
        }
    }
}

/// Joint-value differences with revolute angles compared modulo 360 degrees (rows wrap
/// angles into (-180, 180]).
fn joint_step(a: f64, b: f64) -> f64 {
    let d = (b - a).rem_euclid(360.0);
    d.min(360.0 - d)
}

/// A numerical-IK sweep of many chunks (2,048 points each, run in parallel) stays on the
/// branch its seed chose: here the wrist-flipped one (q5 > 0), where a chunk that started
/// from a generic seed would land on the other wrist (q5 < 0, checked below with a one-off
/// query). The rows are byte-identical with one thread and with every core.
#[test]
fn long_numerical_sweeps_stay_on_one_branch() {
    let cmd =
        "sweep --robot puma560 --vary x=0.3:0.6 --points 12000 --pose y=0.2,z=0.3,roll=0,pitch=90,yaw=0 \
               --seed-q 58.28,-16.64,30.79,120.93,97.38,167.9 --format csv";
    let out = run_line(cmd);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let one_thread = Command::cargo_bin("statics")
        .unwrap()
        .args(common::line(cmd))
        .env("RAYON_NUM_THREADS", "1")
        .output()
        .unwrap();
    assert!(one_thread.status.success());
    assert!(
        String::from_utf8(one_thread.stdout).unwrap() == out.stdout,
        "rows differ between one thread and several"
    );
    let (h, rows) = csv(&out.stdout);
    assert_eq!(rows.len(), 12000);
    let q5 = col(&h, "q5");
    for (k, w) in rows.windows(2).enumerate() {
        for (j, (a, b)) in w[0].iter().zip(&w[1]).enumerate().take(7).skip(1) {
            assert!(joint_step(*a, *b) < 0.1, "row {k}: q{j} jumps from {a} to {b}");
        }
    }
    assert!(
        rows.iter().all(|r| r[q5] > 0.0),
        "a row left the wrist-flipped branch"
    );
    // What a restart from a generic seed finds at the first point of the second chunk.
    let x = rows[2048][0];
    let generic = run_line(&format!(
        "torques --robot puma560 --pose x={x},y=0.2,z=0.3,roll=0,pitch=90,yaw=0 --format csv"
    ));
    let (gh, g) = csv(&generic.stdout);
    assert!(
        g[0][col(&gh, "q5")] < 0.0,
        "the generic solution is on the other wrist"
    );
}

/// A plot's title says "gravity on" only where gravity loads the arm: the horizontal
/// planar 3R arm's title says G = 0 and why, the vertical 2R arm's says gravity on.
#[test]
fn plot_titles_say_whether_gravity_loads_the_arm() {
    let dir = tempfile::tempdir().unwrap();
    for (robot, pose, says) in [
        ("planar-3r", "y=0,phi=0", "G = 0 (gravity out of the plane)"),
        ("vertical-2r", "y=0.5", "gravity on, no payload"),
    ] {
        let svg = dir.path().join(format!("{robot}.svg"));
        let out = common::run(&[
            "sweep",
            "--robot",
            robot,
            "--vary",
            "x=0.5:0.9:0.1",
            "--pose",
            pose,
            "--force",
            "fy=10",
            "--plot",
            svg.to_str().unwrap(),
            "-o",
            dir.path().join(format!("{robot}.csv")).to_str().unwrap(),
        ]);
        assert_eq!(out.code, 0, "{}", out.stderr);
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(text.contains(says), "{robot}: {}", &text[..text.len().min(600)]);
    }
}

/// A sweep of more than 100,000 points to a terminal is refused before it starts, unless
/// --yes; to a pipe it runs. The terminal is a pseudo-terminal made by util-linux `script`.
#[test]
fn a_huge_sweep_to_a_terminal_is_refused() {
    let bin = assert_cmd::cargo::cargo_bin("statics");
    let huge = format!(
        "{} sweep --robot planar-3r --vary q1=0:200000:1 --q 0,0,0",
        bin.display()
    );
    let Ok(out) = std::process::Command::new("script")
        .args(["-qec", &huge, "/dev/null"])
        .output()
    else {
        panic!("util-linux `script` is needed for a pseudo-terminal");
    };
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("error: --vary: 200001 points would be printed to the terminal"),
        "{text}"
    );
    let small = format!(
        "{} sweep --robot planar-3r --vary q1=0:20:1 --q 0,0,0",
        bin.display()
    );
    let out = std::process::Command::new("script")
        .args(["-qec", &small, "/dev/null"])
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&out.stdout).contains("swept_q1"));
    let piped = run_line("sweep --robot planar-3r --vary q1=0:200000:1 --q 0,0,0 --format csv");
    assert_eq!((piped.code, piped.stdout.lines().count()), (0, 200_002));
}

/// `--limits` adds lines at tau_max and tau_min for each limited joint (two per joint) and
/// says so.
#[test]
fn limits_draw_each_joints_tau_max() {
    let dir = tempfile::tempdir().unwrap();
    let with = dir.path().join("with.svg");
    let without = dir.path().join("without.svg");
    let base = [
        "sweep",
        "--robot",
        "ur5",
        "--vary",
        "q2=-180:0:10",
        "--q",
        "0,0,0,0,0,0",
        "--plot",
    ];
    let mut a: Vec<&str> = base.to_vec();
    a.extend([with.to_str().unwrap(), "--limits"]);
    assert_eq!(common::run(&a).code, 0);
    let mut b: Vec<&str> = base.to_vec();
    b.push(without.to_str().unwrap());
    assert_eq!(common::run(&b).code, 0);
    let (with, without) = (
        std::fs::read_to_string(with).unwrap(),
        std::fs::read_to_string(without).unwrap(),
    );
    assert!(with.contains("thin lines: tau_max, tau_min") && !without.contains("thin lines"));
    // The limit lines are the translucent ones.
    let lines = |svg: &str| svg.matches("<polyline fill=\"none\" opacity=\"0.7\"").count();
    assert_eq!(
        (lines(&with), lines(&without)),
        (12, 0),
        "two lines for each of ur5's six limited joints"
    );
}

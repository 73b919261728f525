//! `statics run`: the chapter 6 problem set passes and writes both figures; each entry gives
//! what its command line gives; wrong answers and bad specs are reported with their lines.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use assert_cmd::cargo::cargo_bin;
use std::path::Path;
use std::process::Command;

mod common;

fn statics(args: &[&str], cwd: &Path) -> (i32, String, String) {
    let out = Command::new(cargo_bin("statics"))
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// A copy of examples/chapter6.yaml in a fresh folder, so that its figures land there.
fn chapter6() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let spec = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/chapter6.yaml"))
        .unwrap();
    std::fs::write(dir.path().join("chapter6.yaml"), spec).unwrap();
    dir
}

#[test]
fn chapter6_passes_and_writes_both_figures() {
    let dir = chapter6();
    let (code, out, err) = statics(&["run", "chapter6.yaml"], dir.path());
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(
        out.trim_end()
            .ends_with("8 of 8 entries ran; 6 of the 6 with checks passed them, 2 had no checks"),
        "{out}"
    );
    for f in ["fig6-2.csv", "fig6-2.svg", "fig6-3.csv", "fig6-3.svg"] {
        assert!(dir.path().join(f).exists(), "{f} not written");
    }
    let fig = std::fs::read_to_string(dir.path().join("fig6-2.csv")).unwrap();
    assert_eq!(fig.lines().count(), 92);
}

/// One code path: every entry's result equals what its printed command line gives.
#[test]
fn every_entry_matches_its_command_line_twin() {
    let dir = chapter6();
    assert_twins(dir.path(), "chapter6.yaml", 8);
}

/// Runs `spec` (in `dir`, of `entries` entries) and each entry's command line, which must
/// give the same result; a sweep's file must be the one its command line writes.
fn assert_twins(dir: &Path, spec: &str, entries: usize) {
    let (code, json, err) = statics(&["run", spec, "--format", "json"], dir);
    assert_eq!(code, 0, "{err}");
    let results: serde_json::Value = serde_json::from_str(&json).unwrap();
    let (_, commands, _) = statics(&["run", spec, "--commands"], dir);
    let lines: Vec<&str> = commands.lines().collect();
    assert_eq!(lines.len(), entries);
    assert_eq!(lines.len(), results.as_array().unwrap().len());
    for (line, entry) in lines.iter().zip(results.as_array().unwrap()) {
        let mut words: Vec<String> = line.split_whitespace().skip(1).map(String::from).collect();
        if words[0] == "sweep" {
            let written = words.iter().position(|w| w == "-o").map(|i| words[i + 1].clone());
            let Some(written) = written else { continue };
            let before = std::fs::read_to_string(dir.join(&written)).unwrap();
            let at = words.iter().position(|w| w == "-o").unwrap();
            words.drain(at..at + 2);
            words.extend(["--format".into(), "csv".into()]);
            let args: Vec<&str> = words.iter().map(String::as_str).collect();
            let (code, out, err) = statics(&args, dir);
            assert_eq!(code, 0, "{line}: {err}");
            assert_eq!(out, before, "{line}");
            continue;
        }
        words.extend(["--format".into(), "json".into()]);
        let args: Vec<&str> = words.iter().map(String::as_str).collect();
        let (code, out, err) = statics(&args, dir);
        assert_eq!(code, 0, "{line}: {err}");
        let direct: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(direct, entry["result"], "{line}");
    }
}

/// `at` and `payload_com` in a spec mean what `--at` and `--payload-com` mean: example A's
/// push 5 cm beside the pin adds 10 N x 0.05 m = 0.5 N m to every joint (by hand), by joint
/// values, by pose and along a sweep; and each entry is its command line's twin.
#[test]
fn contact_points_and_payload_centres_in_a_spec() {
    let dir = tempfile::tempdir().unwrap();
    let springs = Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/ur5-springs.yaml");
    let text = format!(
        "robot: planar-3r
queries:
  - name: push beside the pin
    torques: {{q: [61.9974, -105.0701, -46.9273], force: {{fy: -10}}, at: [0, 0.05]}}
    expect: {{tau1: -6.5, tau2: -4.1524, tau3: -0.5, tol: 0.001}}
  - name: the same by pose
    torques: {{pose: {{x: 0.6, y: 0, phi: -90}}, force: {{fy: -10}}, at: [0, 0.05]}}
    expect: {{q1: 61.9974, tau1: -6.5, tau3: -0.5, tol: 0.001}}
  - name: along x
    sweep: {{vary: {{x: [0.5, 0.7, 0.1]}}, pose: {{y: 0, phi: -90}}, force: {{fy: -10}}, at: [0, 0.05]}}
    output: sweep.csv
  - name: an object off the tool point
    robot: ur5
    torques: {{q: [10, -60, 45, -30, 80, 20], payload: 3, payload_com: [0.02, -0.01, 0.1]}}
  - name: weighed where it is
    robot: ur5
    capacity: {{q: [10, -60, 45, -30, 80, 20], direction: {{fz: 1}}, payload: 3, payload_com: [0.02, -0.01, 0.1], at: [0, 0, 0.05]}}
  - name: a measured wrench at a point
    robot: ur5
    wrench: {{q: [10, -60, 45, -30, 80, 20], tau: [12, -30, 8, 2, -1, 0.5], at: [0.02, -0.01, 0.1]}}
  - name: compliance about a point
    robot: {}
    stiffness: {{q: [10, -60, 45, -30, 80, 20], at: [0, 0, 0.1]}}
",
        springs.display()
    );
    std::fs::write(dir.path().join("s.yaml"), text).unwrap();
    let (code, out, err) = statics(&["run", "s.yaml"], dir.path());
    assert_eq!(code, 0, "{out}\n{err}");
    // By hand along the sweep: tau3 = -0.5 N m at every point.
    let sweep = std::fs::read_to_string(dir.path().join("sweep.csv")).unwrap();
    for row in sweep.lines().skip(1) {
        let tau3: f64 = row.split(',').nth(6).unwrap().parse().unwrap();
        assert!((tau3 + 0.5).abs() < 1e-12, "{row}");
    }
    assert_twins(dir.path(), "s.yaml", 7);
    let (code, err, _) =
        spec_error("robot: planar-3r\nqueries:\n  - name: a\n    torques: {q: [1, 2, 3], at: [1, 2, 3]}\n");
    assert_eq!(code, 1);
    assert!(
        err.contains("at: planar-3r takes 2 numbers (x,y) in m, 3 given"),
        "{err}"
    );
    let (code, err, _) = spec_error(
        "robot: ur5\nqueries:\n  - name: a\n    torques: {q: [1, 2, 3, 4, 5, 6], payload_com: [0, 0, 0.1]}\n",
    );
    assert_eq!(code, 1);
    assert!(
        err.contains("payload_com: a centre of mass without a payload moves nothing"),
        "{err}"
    );
}

fn spec_error(text: &str) -> (i32, String, String) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("s.yaml"), text).unwrap();
    statics(&["run", "s.yaml"], dir.path())
}

#[test]
fn a_wrong_expectation_fails_and_shows_both_values() {
    let (code, out, err) = spec_error(
        "robot: vertical-2r\nqueries:\n  - name: wrong on purpose\n    torques: {q: [60, -90]}\n    expect: {tau1: 500, tol: 0.01}\n",
    );
    assert_eq!(code, 1);
    assert!(
        out.contains("| tau1  |    500.0 | 562.314184222507 |    62.3142 |   FAIL |"),
        "{out}"
    );
    assert_eq!(err, "error: 1 of 1 entries failed: 'wrong on purpose'\n");
}

/// A spec of many failing entries names the first 20 and counts the rest (the message stays
/// one readable line however long the spec).
#[test]
fn many_failures_are_named_then_counted() {
    let mut text = String::from("robot: vertical-2r\nqueries:\n");
    for k in 0..25 {
        text.push_str(&format!(
            "  - name: e{k}\n    torques: {{q: [60, -90]}}\n    expect: {{tau1: 500}}\n"
        ));
    }
    let (code, _, err) = spec_error(&text);
    assert_eq!(code, 1);
    let named: Vec<String> = (0..20).map(|k| format!("'e{k}'")).collect();
    assert_eq!(
        err,
        format!(
            "error: 25 of 25 entries failed: {}, and 5 more\n",
            named.join(", ")
        )
    );
}

#[test]
fn bad_specs_name_the_entry_and_line() {
    let cases = [
        ("robot: planar-3r\nqueries:\n  - name: a\n    torques: {q: [1, 2, 3], colour: red}\n", "s.yaml:4:", "unknown field `colour`"),
        ("robot: r2d2\nqueries:\n  - name: a\n    torques: {q: [1, 2, 3]}\n", "s.yaml:3: entry 'a'", "no built-in robot or file named"),
        (
            "robot: planar-3r\nqueries:\n  - name: two\n    torques: {q: [1, 2, 3]}\n    fk: {q: [1, 2, 3]}\n",
            "s.yaml:3: entry 'two'",
            "names 2 commands (torques, fk)",
        ),
        ("robot: planar-3r\nqueries:\n  - name: none\n", "s.yaml:3: entry 'none'", "names no command"),
        (
            "robot: planar-3r\nqueries:\n  - name: s\n    sweep: {pose: {y: 0, phi: 0}}\n    output: o.csv\n",
            "s.yaml:3: entry 's'",
            "a sweep needs `vary`",
        ),
        (
            "robot: planar-3r\nqueries:\n  - name: e\n    torques: {q: [1, 2, 3]}\n    expect: {tau4: 1}\n",
            "s.yaml:3: entry 'e'",
            "`expect` names `tau4`, which torques does not produce here",
        ),
        ("robot: planar-3r\nqueries:\n  - name: t\n    fk: {q: [1, 2, 3], tau: [1, 2, 3]}\n", "s.yaml:3: entry 't'", "fk takes no `tau`"),
    ];
    for (text, at, want) in cases {
        let (code, out, err) = spec_error(text);
        assert_eq!(code, 1, "{text}");
        let all = format!("{out}{err}");
        assert!(all.contains(at) && all.contains(want), "{text}\n---\n{all}");
    }
    let (code, _, err) = spec_error("robot: planar-3r\nqueries: []\n");
    assert_eq!(code, 1);
    assert!(err.contains("`queries` is empty"), "{err}");
}

#[test]
fn only_runs_one_entry() {
    let dir = chapter6();
    let (code, out, _) = statics(
        &[
            "run",
            "chapter6.yaml",
            "--only",
            "the pin's position",
            "--format",
            "csv",
        ],
        dir.path(),
    );
    assert_eq!(code, 0);
    assert!(
        out.starts_with("name,command,field,value,expected,difference,pass\n"),
        "{out}"
    );
    assert!(out.contains("the pin's position,fk,x,"), "{out}");
    assert!(!dir.path().join("fig6-2.csv").exists());
    let (code, _, err) = statics(&["run", "chapter6.yaml", "--only", "nope"], dir.path());
    assert_eq!(code, 1);
    assert!(err.contains("no entry named 'nope'"));
}

/// `tip:` and `root:` at the top of a spec and per entry end the chain as --tip and --root
/// do: each entry equals its command-line twin, and the two tips give two tool points.
#[test]
fn specs_choose_the_chain_ends() {
    let dir = tempfile::tempdir().unwrap();
    let urdf =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/ur5.urdf")).unwrap();
    std::fs::write(dir.path().join("ur5.urdf"), urdf).unwrap();
    std::fs::write(
        dir.path().join("s.yaml"),
        "robot: ur5.urdf\ntip: wrist_3_link\nroot: base_link\nqueries:\n  - name: wrist\n    fk: {q: [10, -60, 80, -20, 30, 40]}\n  - name: flange\n    tip: tool0\n    fk: {q: [10, -60, 80, -20, 30, 40]}\n",
    )
    .unwrap();
    let (code, json, err) = statics(&["run", "s.yaml", "--format", "json"], dir.path());
    assert_eq!(code, 0, "{err}");
    let results: serde_json::Value = serde_json::from_str(&json).unwrap();
    let (_, commands, _) = statics(&["run", "s.yaml", "--commands"], dir.path());
    let lines: Vec<&str> = commands.lines().collect();
    assert!(
        lines[0].contains("--tip wrist_3_link --root base_link"),
        "{}",
        lines[0]
    );
    assert!(lines[1].contains("--tip tool0 --root base_link"), "{}", lines[1]);
    for (line, entry) in lines.iter().zip(results.as_array().unwrap()) {
        let mut args: Vec<&str> = line.split_whitespace().skip(1).collect();
        args.extend(["--format", "json"]);
        let (code, out, err) = statics(&args, dir.path());
        assert_eq!(code, 0, "{line}: {err}");
        let direct: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(direct, entry["result"], "{line}");
    }
    assert_ne!(results[0]["result"], results[1]["result"]);
}

/// A spec's memory is a small multiple of its size, whatever its number of entries: entries
/// are read one at a time and each outcome is written as it comes. Before, a spec held
/// every parsed entry and every rendered outcome (about 5 kB per entry here, 45 bytes per
/// byte of spec).
#[test]
fn a_long_spec_runs_in_memory_a_small_multiple_of_its_size() {
    let dir = tempfile::tempdir().unwrap();
    let peak = |entries: usize| -> Option<(f64, f64)> {
        let mut text = String::from("robot: planar-3r\nqueries:\n");
        for k in 0..entries {
            text.push_str(&format!(
                "  - name: entry {k}\n    torques: {{q: [{}, -105.0701, -46.9273], force: {{fy: -10}}}}\n    expect: {{q1: {}, tol: 0.001}}\n",
                k % 90,
                k % 90
            ));
        }
        let path = dir.path().join(format!("s{entries}.yaml"));
        std::fs::write(&path, &text).unwrap();
        let (kb, ok, stderr) = common::peak_kb(&["run".as_ref(), path.as_os_str()])?;
        assert!(ok, "{stderr}");
        Some((kb * 1024.0, text.len() as f64))
    };
    let Some((small, small_size)) = peak(200) else {
        return;
    };
    let Some((large, large_size)) = peak(4000) else {
        return;
    };
    let per_byte = (large - small) / (large_size - small_size);
    assert!(
        per_byte < 10.0,
        "{per_byte:.1} bytes of memory per byte of spec ({small} B at {small_size} B, {large} B at {large_size} B)"
    );
}

/// Example B's vertical 2R arm with joint limits, and three rigid joints ending in a
/// compliant wrist device whose centre of compliance sits 0.05 m behind the tool point
/// along the tool's z (by construction of the device).
fn polytope_insertion_and_centre(dir: &Path, expect_centre: &str, expect_wedges: &str) {
    std::fs::write(
        dir.join("arm.yaml"),
        "name: vertical-2r-limits\nconvention: planar\ngravity: [0, -9.81, 0]\njoints:\n  \
         - {name: shoulder, type: revolute, a: 0.8, mass: 100, com: [-0.4, 0, 0], tau_max: 1500}\n  \
         - {name: elbow, type: revolute, a: 0.8, mass: 50, com: [-0.4, 0, 0], tau_max: 600}\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("rcc.yaml"),
        "name: rcc-alone\nconvention: dh\njoints:\n  - {type: revolute, d: 0.3, alpha: 90}\n  \
         - {type: revolute, a: 0.4}\n  - {type: revolute, a: 0.3}\ntask_space: [x, y, z, rx, ry, rz]\n\
         tool: {xyz: [0, 0, 0.2]}\n\
         rcc: {xyz: [0, 0, 0.05], centre: 0.1, lateral: 2000, axial: 50000, cocking: 40, torsional: 90}\n",
    )
    .unwrap();
    // At q = (30, 60) deg link 2 is vertical: its weight loads the shoulder only, and the
    // elbow's limit of 600 N m over its 0.8 m lever bounds fx to +-750 N. The shoulder's
    // gravity torque G1 leaves (1500 - G1) N m over the lever |J1| for a force in every
    // direction; the force that holds the arm's weight alone is (0, -G1 / (0.8 cos 30)).
    let (c30, s30) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let g1 = 9.81 * (100.0 * 0.4 * c30 + 50.0 * 0.8 * c30);
    let lever = 0.8 * ((s30 + 1.0).powi(2) + c30.powi(2)).sqrt();
    let radius = (1500.0 - g1) / lever;
    let centre_y = -g1 / (0.8 * c30);
    std::fs::write(
        dir.join("s.yaml"),
        format!(
            "robot: arm.yaml\nqueries:\n  \
             - name: polytope\n    polytope: {{q: [30, 60]}}\n    \
               expect: {{inscribed_radius: {radius}, limit_ellipsoid.centre: [0, {centre_y}], tol: 1e-9}}\n  \
             - name: peg\n    insertion: {{peg_diameter: 0.012, hole_diameter: 0.0121, friction: 0.15, \
               lateral_stiffness: 8000, angular_stiffness: 15, support_distance: 0.02, chamfer: 0.0008, \
               initial_offset: 0.0005, initial_tilt: 5, depths: [0, 0.01], points: 3}}\n    \
               expect: {{wedges: {expect_wedges}, two_point_onset.depth: 0.0010905, two_point_onset.tilt: 5.254, tol: 1e-4}}\n  \
             - name: centre\n    robot: rcc.yaml\n    stiffness: {{q: [0.3, 0.5, -0.8], rad: true, frame: tool}}\n    \
               expect: {{centre_of_compliance: {expect_centre}, device: true, tol: 1e-12}}\n"
        ),
    )
    .unwrap();
}

/// The cells after the field's name in its row of a checks table, single-spaced.
fn check_row(out: &str, field: &str) -> String {
    let line = out
        .lines()
        .find(|l| l.starts_with(&format!("| {field} ")))
        .unwrap_or_else(|| panic!("no check of {field}: {out}"));
    let cells: Vec<&str> = line
        .split('|')
        .map(str::trim)
        .filter(|c| !c.is_empty())
        .skip(1)
        .collect();
    format!("{} |", cells.join(" | "))
}

/// Polytopes, insertions and vector checks in a spec: the expected numbers by hand (the
/// polytope), from the insertion model's exact onset (1.0905 mm at 5.254 deg, above
/// c/mu = 3.157 deg: it wedges) and from the device's construction (the centre); each entry
/// gives what its command line gives.
#[test]
fn polytope_insertion_and_vector_checks_in_a_spec() {
    let dir = tempfile::tempdir().unwrap();
    polytope_insertion_and_centre(dir.path(), "[0, 0, -0.05]", "true");
    let (code, out, err) = statics(&["run", "s.yaml"], dir.path());
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(
        out.ends_with("3 of 3 entries ran and passed their checks\n"),
        "{out}"
    );
    let centre = check_row(&out, "centre_of_compliance");
    assert!(
        centre.starts_with("[0.0, 0.0, -0.05] |") && centre.ends_with("| pass |"),
        "{out}"
    );
    assert!(
        check_row(&out, "wedges").ends_with("true | true | - | pass |"),
        "{out}"
    );
    assert_twins(dir.path(), "s.yaml", 3);
}

/// A vector that is off in one element and a wrong verdict fail, with both values shown in
/// every format; a list of the wrong length is refused, naming the field.
#[test]
fn vector_and_verdict_checks_fail_with_both_values() {
    let dir = tempfile::tempdir().unwrap();
    polytope_insertion_and_centre(dir.path(), "[0, 0, 0.05]", "false");
    let (code, out, err) = statics(&["run", "s.yaml"], dir.path());
    assert_eq!(code, 1, "{out}");
    assert_eq!(check_row(&out, "wedges"), "false | true | - | FAIL |", "{out}");
    let centre = check_row(&out, "centre_of_compliance");
    assert!(
        centre.starts_with("[0.0, 0.0, 0.05] |") && centre.ends_with("| -0.1000 | FAIL |"),
        "{out}"
    );
    assert!(
        err.ends_with("error: 2 of 3 entries failed: 'peg', 'centre'\n"),
        "{err}"
    );
    assert!(
        out.ends_with("3 of 3 entries ran; 1 of the 3 with checks passed them\n"),
        "{out}"
    );
    let (_, json, _) = statics(&["run", "s.yaml", "--format", "json"], dir.path());
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let centre = &v[2]["check"]["fields"][0];
    assert_eq!(centre["field"], "centre_of_compliance");
    assert_eq!(centre["expected"], serde_json::json!([0.0, 0.0, 0.05]));
    let d: Vec<f64> = centre["difference"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(
        d[0].abs() < 1e-12 && d[1].abs() < 1e-12 && (d[2] + 0.1).abs() < 1e-12,
        "{d:?}"
    );
    let (_, csv, _) = statics(&["run", "s.yaml", "--format", "csv"], dir.path());
    assert!(csv.contains("peg,insertion,two_point_onset.depth,"), "{csv}");
    assert!(csv.contains("peg,insertion,wedges,true,false,,false\n"), "{csv}");
    polytope_insertion_and_centre(dir.path(), "[0, -0.05]", "true");
    let (code, out, _) = statics(&["run", "s.yaml", "--only", "centre"], dir.path());
    assert_eq!(code, 1);
    assert!(
        out.contains("`expect` gives `centre_of_compliance` a list of 2 numbers, but the result's `centre_of_compliance` is a list of 3 numbers"),
        "{out}"
    );
}

/// The new commands' parameters are checked as the others are: a missing one is named in
/// the spec's words, one a command does not take is refused with the list it takes.
#[test]
fn insertion_and_calibration_entries_name_what_is_missing() {
    let (code, out, _) =
        spec_error("queries:\n  - name: peg\n    insertion: {peg_diameter: 0.012, friction: 0.1, tilt: 2}\n");
    assert_eq!(code, 1);
    assert!(
        out.contains("entry 'peg': insertion needs `hole_diameter`\n"),
        "{out}"
    );
    assert!(
        !out.contains("Usage") && !out.contains("--hole-diameter"),
        "{out}"
    );
    let (code, out, _) = spec_error(
        "robot: vertical-2r\nqueries:\n  - name: p\n    polytope: {q: [30, 60], peg_diameter: 0.01}\n",
    );
    assert_eq!(code, 1);
    assert!(
        out.contains("polytope takes no `peg_diameter` (it takes: q, pose,"),
        "{out}"
    );
    let (code, out, _) = spec_error(
        "robot: puma560\nqueries:\n  - name: c\n    sensor-calibrate: {measurements: missing.csv}\n",
    );
    assert_eq!(code, 1);
    assert!(out.contains("entry 'c'") && out.contains("missing.csv"), "{out}");
    let (code, out, _) = spec_error(
        "queries:\n  - name: d\n    insertion: {peg_diameter: 0.012, hole_diameter: 0.0121, friction: 0.1, depths: [0.01]}\n",
    );
    assert_eq!(code, 1);
    assert!(
        out.contains("s.yaml:2: entry 'd': depths: give [from, to] in m"),
        "{out}"
    );
    let (code, out, _) = spec_error(
        "queries:\n  - name: d\n    insertion: {peg_diameter: 0.012, hole_diameter: 0.0121, friction: 0.1, depths: [0, 0.01]}\n",
    );
    assert_eq!(code, 1);
    assert!(
        out.contains("entry 'd': `depths`: an insertion needs `initial_offset` and a support"),
        "{out}"
    );
}

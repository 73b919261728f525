//! `statics insertion` from the command line: the fit's tilts and the two-point depth by
//! hand, a point on the jamming diagram, one-point contact with the compliance centre at
//! the tip, the support taken from a robot's compliance, and the refusals.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;
use common::{field, json, run};

const FIT: [&str; 7] = [
    "insertion",
    "--peg-diameter",
    "0.02",
    "--hole-diameter",
    "0.0202",
    "--friction",
    "0.2",
];

fn with(extra: &[&str]) -> Vec<String> {
    FIT.iter().chain(extra).map(|s| s.to_string()).collect()
}

fn json_of(extra: &[&str]) -> serde_json::Value {
    let args = with(extra);
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    json(&refs)
}

#[test]
fn the_fit_and_a_tilt_by_hand() {
    let v = json_of(&["--tilt", "1", "--format", "json"]);
    let c = 0.0002 / 0.0202;
    assert!((field(&v, "clearance_ratio") - c).abs() < 1e-15);
    assert!((field(&v, "max_entry_tilt") - (0.02_f64 / 0.0202).acos().to_degrees()).abs() < 1e-12);
    assert!((field(&v, "wedging_tilt") - (c / 0.2).to_degrees()).abs() < 1e-12);
    let t = 1_f64.to_radians();
    let want = (0.0202 - 0.01 * (t.cos() + 1.0 / t.cos())) / t.tan();
    assert!((field(&v, "two_point_depth") - want).abs() < 1e-15);
    assert_eq!(v["wedging"], false);
    let v = json_of(&["--tilt", "3", "--format", "json"]);
    assert_eq!(v["wedging"], true);
    let v = json_of(&["--tilt", "-1", "--format", "json"]);
    assert!(v["two_point_depth"].is_null());
}

/// At 10 mm, lambda = 0.01 / (0.2 * 0.02) = 2.5; (X, Y) = (0.2, -0.1) is inside, a
/// moment turning the top hard toward the wall (Y = -8 at X = 0.2, below
/// -lambda - mu (1 + lambda) X = -2.64) is outside.
#[test]
fn a_point_on_the_jamming_diagram() {
    let v = json_of(&[
        "--depth",
        "0.01",
        "--lateral-force",
        "2",
        "--insertion-force",
        "10",
        "--moment",
        "-0.01",
        "--format",
        "json",
    ]);
    assert!((field(&v, "lambda") - 2.5).abs() < 1e-12);
    assert_eq!(
        v["jamming_diagram"],
        serde_json::json!([[5.0, -6.0], [5.0, -1.0], [-5.0, 6.0], [-5.0, 1.0]])
    );
    assert!((field(&v, "X") - 0.2).abs() < 1e-15 && (field(&v, "Y") + 0.1).abs() < 1e-15);
    assert_eq!(v["jams"], false);
    let v = json_of(&[
        "--depth",
        "0.01",
        "--lateral-force",
        "2",
        "--insertion-force",
        "10",
        "--moment",
        "-0.8",
        "--format",
        "json",
    ]);
    assert_eq!(v["jams"], true);
    // Pushing sideways harder than friction can follow: beyond a vertical side.
    let v = json_of(&[
        "--depth",
        "0.01",
        "--lateral-force",
        "60",
        "--insertion-force",
        "10",
        "--moment",
        "0",
        "--format",
        "json",
    ]);
    assert_eq!(v["jams"], true);
}

#[test]
fn one_point_contact_with_the_centre_at_the_tip() {
    let v = json_of(&[
        "--initial-offset",
        "0.0008",
        "--lateral-stiffness",
        "5000",
        "--angular-stiffness",
        "20",
        "--support-distance",
        "0",
        "--depths",
        "0.001:0.004",
        "--points",
        "4",
        "--format",
        "json",
    ]);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for r in rows {
        assert_eq!(r["state"], "one-point-tip");
        let want = 0.2 * 5000.0 * (0.0008 - 0.0001);
        assert!((field(r, "insertion_force") - want).abs() < 1e-12, "{r}");
    }
    let csv = run(&with(&[
        "--initial-offset",
        "0.0008",
        "--lateral-stiffness",
        "5000",
        "--angular-stiffness",
        "20",
        "--support-distance",
        "0",
        "--depths",
        "0.001:0.004",
        "--points",
        "4",
        "--format",
        "csv",
    ])
    .iter()
    .map(String::as_str)
    .collect::<Vec<_>>());
    assert_eq!(
        csv.stdout.lines().next().unwrap(),
        "depth,state,insertion_force,lateral_force,moment,tilt,f1,f2,X,Y,jams,wedged"
    );
}

/// robots/ur5-rcc.yaml at a pose with the tool pointing down: the support is the arm and
/// device's compliance in the tool's x-z plane; its centre and stiffnesses are those that
/// `statics stiffness --frame tool --at` gives at that point.
#[test]
fn the_support_from_a_robot() {
    let q = "0,-90,90,-90,-90,0";
    let v = json_of(&[
        "--robot",
        "robots/ur5-rcc.yaml",
        "--q",
        q,
        "--initial-offset",
        "0.0003",
        "--depths",
        "0:0.01",
        "--points",
        "3",
        "--format",
        "json",
    ]);
    let s = &v["support"];
    let lg = field(s, "support_distance");
    // The device's centre is 0.05 m behind the tool point; the arm's springs move it a little.
    assert!((lg - 0.05).abs() < 0.005, "{lg}");
    let at = format!("0,0,{}", -lg);
    let c = json(&[
        "stiffness",
        "--robot",
        "robots/ur5-rcc.yaml",
        "--q",
        q,
        "--frame",
        "tool",
        "--at",
        &at,
        "--format",
        "json",
    ]);
    let m = &c["compliance"];
    let cxx = m[0][0].as_f64().unwrap();
    let cyy = m[4][4].as_f64().unwrap();
    assert!((field(s, "lateral_stiffness") - 1.0 / cxx).abs() < 1e-9 / cxx);
    assert!((field(s, "angular_stiffness") - 1.0 / cyy).abs() < 1e-9 / cyy);
    // There a moment about tool y moves the point neither along x nor z.
    assert!(m[0][4].as_f64().unwrap().abs() < 1e-12 * cxx.max(cyy));
}

#[test]
fn the_refusals() {
    let out = run(&[
        "insertion",
        "--peg-diameter",
        "0.03",
        "--hole-diameter",
        "0.02",
        "--friction",
        "0.2",
    ]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.contains("is not smaller than --hole-diameter"),
        "{}",
        out.stderr
    );
    let out = run(&with(&["--depths", "0:0.01"])
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>());
    assert_eq!(out.code, 1);
    assert!(
        out.stderr
            .contains("an insertion needs --initial-offset and a support"),
        "{}",
        out.stderr
    );
    let out = run(&with(&[
        "--robot",
        "planar-3r",
        "--q",
        "0,0,0",
        "--initial-offset",
        "0",
        "--depths",
        "0:0.01",
    ])
    .iter()
    .map(String::as_str)
    .collect::<Vec<_>>());
    assert_eq!(out.code, 1);
    assert!(out.stderr.contains("is planar"), "{}", out.stderr);
}

/// The verdict, the onset and the transitions do not depend on `--points` (the tool once
/// judged wedging at the sampled depths only); two-point contact begins where the reference
/// puts it, 1.0905 mm and 5.254 deg, with a row there.
#[test]
fn wedging_does_not_depend_on_the_sample_grid() {
    let case = [
        "insertion",
        "--peg-diameter",
        "0.012",
        "--hole-diameter",
        "0.0121",
        "--friction",
        "0.15",
        "--lateral-stiffness",
        "8000",
        "--angular-stiffness",
        "15",
        "--support-distance",
        "0.02",
        "--chamfer",
        "0.0008",
        "--initial-offset",
        "0.0005",
        "--initial-tilt",
        "5",
        "--depths",
        "0:0.01",
        "--points",
    ];
    let mut first: Option<serde_json::Value> = None;
    for points in ["2", "3", "5", "6", "11", "50", "1000"] {
        let mut args = case.to_vec();
        args.extend([points, "--format", "json"]);
        let v = json(&args);
        let onset = &v["two_point_onset"];
        let depth = onset["depth"].as_f64().unwrap();
        assert!((depth - 1.0905e-3).abs() < 5e-8, "{points}: {depth}");
        assert!((onset["tilt"].as_f64().unwrap() - 5.254).abs() < 5e-4);
        assert_eq!(v["wedges"], true);
        assert_eq!(v["wedging_depth"].as_f64(), Some(depth));
        let rows = v["rows"].as_array().unwrap();
        assert_eq!(rows.len(), points.parse::<usize>().unwrap() + 1);
        let at = rows.iter().find(|r| r["depth"].as_f64() == Some(depth)).unwrap();
        assert_eq!(at["state"], "two-point");
        let verdict = |v: &serde_json::Value| {
            (
                v["transitions"].clone(),
                v["two_point_onset"].clone(),
                v["wedges"].clone(),
                v["wedging_depth"].clone(),
            )
        };
        match &first {
            None => first = Some(v),
            Some(f) => assert_eq!(verdict(f), verdict(&v), "--points {points}"),
        }
    }
    let t = &first.unwrap()["transitions"][0];
    assert_eq!(
        (t["from"].as_str(), t["to"].as_str()),
        (Some("one-point-mouth"), Some("two-point"))
    );
    // The table says it in words and the warning names the onset.
    let mut args = case.to_vec();
    args.push("3");
    let out = run(&args);
    let text = &out.stdout;
    assert!(
        text.contains(
            "two-point contact begins at a depth of 0.0010905 m, tilted 5.2539 deg, above c/mu = 3.1568 deg"
        ),
        "{text}"
    );
    assert!(out.stderr.contains("the peg wedges at a depth of 0.0010905 m"));
}

/// `--strict` makes every verdict against the insertion an exit 1 (and draws nothing): a
/// wedge found over `--depths`, a jam at a `--depth` check, a chamfer the peg misses. A peg
/// that misses the chamfer is said on stderr and gets no rows: it never entered.
#[test]
fn strict_refuses_wedging_jamming_and_a_missed_chamfer() {
    let dir = tempfile::tempdir().unwrap();
    let line = |args: &str| {
        let argv: Vec<&str> = args.split_whitespace().collect();
        run(&argv)
    };
    let wedging =
        "insertion --peg-diameter 0.012 --hole-diameter 0.0121 --friction 0.15 --lateral-stiffness 8000 \
                   --angular-stiffness 15 --support-distance 0.02 --chamfer 0.0008 --initial-offset 0.0005 \
                   --initial-tilt 5 --depths 0:0.01 --points 6";
    let loose = run(&wedging.split_whitespace().collect::<Vec<_>>());
    assert_eq!(loose.code, 0, "{}", loose.stderr);
    assert!(
        loose.stderr.contains("the peg wedges at a depth of 0.0010905 m"),
        "{}",
        loose.stderr
    );
    let plot = dir.path().join("w.svg");
    let strict = line(&format!("{wedging} --strict --plot {}", plot.display()));
    assert_eq!(strict.code, 1);
    assert!(
        strict.stderr.starts_with("error: --strict: the peg wedges"),
        "{}",
        strict.stderr
    );
    assert!(!plot.exists(), "a refused insertion draws nothing");

    let check = "insertion --peg-diameter 0.02 --hole-diameter 0.0202 --friction 0.2 --depth 0.01 \
                 --lateral-force 2 --insertion-force 10 --strict --moment";
    assert_eq!(line(&format!("{check} -0.01")).code, 0);
    let jams = line(&format!("{check} -0.8"));
    assert_eq!(jams.code, 1);
    assert!(
        jams.stderr.contains("the peg jams at a depth of 0.01 m"),
        "{}",
        jams.stderr
    );

    // 3 mm off the axis: beyond a 0.8 mm chamfer and half the 0.1 mm clearance.
    let miss =
        "insertion --peg-diameter 0.012 --hole-diameter 0.0121 --friction 0.15 --lateral-stiffness 8000 \
                --angular-stiffness 15 --support-distance 0.02 --chamfer 0.0008 --initial-offset 0.003 \
                --depths 0:0.01 --format json";
    let out = line(miss);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stderr.contains("warning: the peg misses the chamfer"),
        "{}",
        out.stderr
    );
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    assert_eq!(
        (&v["enters"], &v["rows"]),
        (&serde_json::json!(false), &serde_json::json!([]))
    );
    assert!(v.get("wedges").is_none() && v.get("transitions").is_none(), "{v}");
    assert_eq!(line(&format!("{miss} --strict")).code, 1);
    let inside = line(&miss.replace("0.003", "0.0005"));
    let v: serde_json::Value = serde_json::from_str(&inside.stdout).unwrap();
    assert_eq!(v["enters"], true);
    assert!(!v["rows"].as_array().unwrap().is_empty());
}

/// Diameters over 1 m look like millimetres, a clearance over half the hole like mixed units:
/// each warns, as a 500 m link does in a robot file.
#[test]
fn lengths_that_look_like_millimetres_warn() {
    let mm = run(&[
        "insertion",
        "--peg-diameter",
        "12",
        "--hole-diameter",
        "12.1",
        "--friction",
        "0.15",
    ]);
    assert_eq!(mm.code, 0);
    assert!(
        mm.stderr
            .contains("--peg-diameter 12 m is over 1 m: lengths are metres; is it millimetres (0.012 m)?")
            && mm.stderr.contains("--hole-diameter 12.1 m"),
        "{}",
        mm.stderr
    );
    let loose = run(&[
        "insertion",
        "--peg-diameter",
        "0.004",
        "--hole-diameter",
        "0.0121",
        "--friction",
        "0.15",
    ]);
    assert!(
        loose.stderr.contains("clearance D - d = 0.0081 m is over half"),
        "{}",
        loose.stderr
    );
    let fine = run(&[
        "insertion",
        "--peg-diameter",
        "0.012",
        "--hole-diameter",
        "0.0121",
        "--friction",
        "0.15",
    ]);
    assert_eq!(fine.stderr, "");
}

//! URDF robots: the same arm as DH YAML and as URDF agrees; the hand-written URDFs of the
//! textbook arms reproduce examples A and B; a test arm with every URDF feature matches
//! values derived by hand; malformed files give one clear error line.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use statics::load::{resolve, ChainChoice};
use statics::model::Robot;

const ARM: &str = "tests/data/urdf/arm.urdf";

mod common;
use common::{assert_same_arm, field as f, json_line, run_line};

fn load(spec: &str) -> Robot {
    resolve(spec, &ChainChoice::default()).unwrap().robot
}

#[test]
fn dh_yaml_and_urdf_describe_the_same_arms() {
    assert_same_arm(&load("ur5"), &load("robots/ur5.urdf"), 11);
    assert_same_arm(&load("planar-3r"), &load("robots/planar-3r-urdf.yaml"), 12);
    assert_same_arm(&load("vertical-2r"), &load("robots/vertical-2r-urdf.yaml"), 13);
}

#[test]
fn urdf_arms_reproduce_examples_a_and_b() {
    let q = "61.9974,-105.0701,-46.9273";
    for extra in ["--force fy=-10", "--frame tool --force fx=10"] {
        let v = json_line(&format!(
            "torques --robot robots/planar-3r-urdf.yaml --q {q} {extra} --format json"
        ));
        assert!((f(&v, "tau1") + 6.0).abs() < 1e-4 && (f(&v, "tau2") + 3.6524).abs() < 1e-4);
        assert!(f(&v, "tau3").abs() < 1e-12);
    }
    let v = json_line("torques --robot robots/planar-3r-urdf.yaml --pose x=0.6,y=0,phi=-90 --format json");
    assert!((f(&v, "q2") + 105.0701).abs() < 1e-4);
    let v = json_line(
        "estimate-mass --robot robots/vertical-2r-urdf.yaml --q 60,-90 --tau 616,204 --format json",
    );
    assert!((f(&v, "mass") - 5.0101).abs() < 1e-4);
    assert!((f(&v, "fx") - 0.0860).abs() < 1e-4 && (f(&v, "fy") - 49.1490).abs() < 1e-4);
    let v = json_line("torques --robot robots/vertical-2r-urdf.yaml --q 60,-90 --format json");
    assert!((f(&v, "tau1") - 562.3142).abs() < 1e-4 && (f(&v, "tau2") - 169.9142).abs() < 1e-4);
}

/// The test arm's layout (tests/data/urdf/arm.urdf), worked out by hand in the base frame:
/// the mount lifts the base 0.5 m and turns it 90 deg about z, the shoulder axis "0 2 0" is
/// the base's y axis, and both arm joints rotate about y, so link directions are
/// u1 = (cos t1, 0, -sin t1) and u2 = (cos t12, 0, -sin t12). Masses: upper 2 kg at 0.3 u1,
/// camera 0.5 kg at 0.1 u1 + 0.05 w1 (w1 = (sin t1, 0, cos t1)), fore 1 kg at 0.6 u1 + 0.2 u2,
/// carriage none (no <inertial>), tool0 0.3 kg at the tool point 0.6 u1 + (0.45 + s) u2.
/// Potential energy / g: -1.43 sin t1 + 0.025 cos t1 - (0.335 + 0.3 s) sin t12.
fn arm_expectations(t1: f64, t2: f64, s: f64) -> ([f64; 3], [f64; 3]) {
    let g = 9.81;
    let t12 = t1 + t2;
    let gt = [
        g * (-1.43 * t1.cos() - 0.025 * t1.sin() - (0.335 + 0.3 * s) * t12.cos()),
        g * (-(0.335 + 0.3 * s) * t12.cos()),
        g * (-0.3 * t12.sin()),
    ];
    // Tool point in the base frame, then world = (0, 0, 0.5) + Rz(90 deg) p.
    let r = 0.45 + s;
    let (bx, bz) = (0.6 * t1.cos() + r * t12.cos(), -0.6 * t1.sin() - r * t12.sin());
    (gt, [0.0, bx, 0.5 + bz])
}

#[test]
fn test_arm_matches_hand_derivation() {
    for (d1, d2, s) in [
        (0.0, 0.0, 0.0),
        (30.0, -60.0, 0.1),
        (-45.0, 120.0, 0.2),
        (80.0, 10.0, 0.05),
    ] {
        let (t1, t2) = (f64::to_radians(d1), f64::to_radians(d2));
        let (g, p) = arm_expectations(t1, t2, s);
        let q = format!("{d1},{d2},{s}");
        let v = json_line(&format!(
            "torques --robot {ARM} --tip tool0 --q {q} --format json"
        ));
        for (i, want) in g.iter().enumerate() {
            let got = f(&v, &format!("tau{}", i + 1));
            assert!(
                (got - want).abs() < 1e-9,
                "q = {q}: tau{} = {got}, by hand {want}",
                i + 1
            );
        }
        let pose = json_line(&format!("fk --robot {ARM} --tip tool0 --q {q} --format json"));
        for (k, want) in ["x", "y", "z"].iter().zip(p) {
            assert!(
                (f(&pose, k) - want).abs() < 1e-12,
                "q = {q}: {k} = {}, by hand {want}",
                f(&pose, k)
            );
        }
    }
}

/// With the tip at the forearm, the slide and flange beyond it are carried by the elbow,
/// held at s = 0.
#[test]
fn links_beyond_the_tip_are_carried() {
    let (t1, t2) = (f64::to_radians(25.0), f64::to_radians(-40.0));
    let (g, _) = arm_expectations(t1, t2, 0.0);
    let v = json_line(&format!(
        "torques --robot {ARM} --tip fore --q 25,-40 --format json"
    ));
    assert!(
        (f(&v, "tau1") - g[0]).abs() < 1e-9 && (f(&v, "tau2") - g[1]).abs() < 1e-9,
        "{v} vs {g:?}"
    );
    let pose = json_line(&format!("fk --robot {ARM} --tip fore --q 25,-40 --format json"));
    assert!((f(&pose, "y") - 0.6 * t1.cos()).abs() < 1e-12);
}

#[test]
fn missing_inertial_is_massless_with_one_warning() {
    let out = run_line(&format!(
        "torques --robot {ARM} --tip tool0 --q 0,0,0 --format json"
    ));
    assert_eq!(out.code, 0);
    assert_eq!(
        out.stderr,
        format!("warning: {ARM}: no <inertial> on link carriage: taken as massless\n")
    );
    let out = run_line(&format!("check --robot {ARM} --tip tool0"));
    assert!(out.stdout.contains("chain: world -> tool0"), "{}", out.stdout);
    assert!(
        out.stdout.contains("| 3     | slide    | prismatic | x    |"),
        "{}",
        out.stdout
    );
    // The root's 5 kg move no joint and are accepted; 2 + 0.5, 1, 0.3 kg are carried.
    assert!(out.stdout.contains("total link mass 3.8000 kg"), "{}", out.stdout);
}

#[test]
fn urdf_limits_and_effort_become_limits_and_tau_max() {
    let r = resolve(
        ARM,
        &ChainChoice {
            tip: Some("tool0".into()),
            root: None,
        },
    )
    .unwrap()
    .robot;
    assert_eq!(r.joints[0].limits, Some((-3.0, 3.0)));
    assert_eq!(r.joints[0].tau_max, Some(120.0));
    assert_eq!(r.joints[1].limits, None, "continuous");
    assert_eq!(r.joints[2].limits, Some((0.0, 0.2)));
    assert_eq!(r.joints[2].tau_max, Some(100.0));
    assert!((r.joints[0].axis.y - 1.0).abs() < 1e-15, "axis 0 2 0 normalised");
}

#[test]
fn choosing_the_chain() {
    // Two leaves (camera, tool0): the tool0 link is the tool flange by convention.
    let v = json_line(&format!("check --robot {ARM} --format json"));
    assert_eq!(v["tip"], "tool0");
    assert!(
        v["tip_rule"].as_str().unwrap().starts_with("the tool0 link"),
        "{v}"
    );
    let v = json_line(&format!(
        "check --robot {ARM} --root base --tip camera --format json"
    ));
    assert_eq!(v["dof"], 1);
    assert_eq!(v["root"], "base");
    let out = run_line(&format!("check --robot {ARM} --tip nowhere"));
    assert!(
        out.stderr.contains("--tip: no link named 'nowhere'"),
        "{}",
        out.stderr
    );
    let out = run_line(&format!("check --robot {ARM} --root fore --tip camera"));
    assert!(
        out.stderr.contains("does not hang from the root link 'fore'"),
        "{}",
        out.stderr
    );
    let out = run_line("check --robot puma560 --tip tool0");
    assert!(
        out.stderr
            .contains("--tip and --root choose links or bodies of a URDF or MJCF model"),
        "{}",
        out.stderr
    );
}

#[test]
fn malformed_urdfs_give_one_clear_line() {
    let cases = [
        ("bad-xml.urdf", "bad-xml.urdf:4:1: not well-formed XML"),
        (
            "missing-parent.urdf",
            "joint 'j' names parent link 'ghost', which is not defined",
        ),
        ("cycle.urdf", "the joints form a cycle through links a, b"),
        (
            "unknown-type.urdf",
            "unknown-type.urdf:4:3: joint 'hinge' has unknown type 'ball'",
        ),
        ("floating.urdf", "joint 'free' is floating"),
        (
            "nan-origin.urdf",
            "nan-origin.urdf:6:5: <origin> of joint 'j': xyz=\"0 NaN 0\" must be 3 finite numbers",
        ),
        ("zero-axis.urdf", "joint 'j' has a zero-length axis"),
    ];
    for (file, want) in cases {
        let out = run_line(&format!("torques --robot tests/data/urdf/{file} --q 0"));
        assert_eq!(out.code, 1, "{file}");
        assert_eq!(out.stderr.lines().count(), 1, "{file}: {}", out.stderr);
        assert!(
            out.stderr.starts_with("error: ") && out.stderr.contains(want),
            "{file}: {}",
            out.stderr
        );
        assert!(!out.stderr.contains("panicked"));
    }
    let out = run_line("check --robot tests/data/urdf/none.urdf");
    assert!(out.stderr.contains("no such file"), "{}", out.stderr);
}

#[test]
fn yaml_wrapper_checks_its_keys() {
    let dir = tempfile::tempdir().unwrap();
    let arm = std::fs::canonicalize(ARM).unwrap();
    std::fs::copy(&arm, dir.path().join("arm.urdf")).unwrap();
    let write = |text: &str| {
        let p = dir.path().join("w.yaml");
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let p = write("name: wrapped\nurdf: arm.urdf\ntip: tool0\ngravity: [0, 0, -1]\n");
    let v = json_line(&format!("torques --robot {p} --q 0,0,0 --format json"));
    // Gravity 1 m/s^2 instead of 9.81: the hand values scale down.
    let (g, _) = arm_expectations(0.0, 0.0, 0.0);
    assert!((f(&v, "tau1") - g[0] / 9.81).abs() < 1e-12);
    let p = write("name: wrapped\nurdf: arm.urdf\nconvention: dh\n");
    let out = run_line(&format!("check --robot {p}"));
    assert!(
        out.stderr
            .contains("a URDF wrapper takes no `convention` or `joints`"),
        "{}",
        out.stderr
    );
    let p = write("name: wrapped\nconvention: planar\ntip: x\njoints:\n  - {type: revolute}\n");
    let out = run_line(&format!("check --robot {p}"));
    assert!(
        out.stderr
            .contains("`tip` and `root` belong to a URDF or MJCF wrapper"),
        "{}",
        out.stderr
    );
    let p = write("name: wrapped\njoints:\n  - {type: revolute}\n");
    let out = run_line(&format!("check --robot {p}"));
    assert!(out.stderr.contains("missing `convention`"), "{}", out.stderr);
}

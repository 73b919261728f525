//! Beyond the textbook: joint torque limits, force capacity, force ellipsoids and weighing
//! from several poses, each against a hand derivation or a closed form.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

const P3: &str = "tests/data/planar-3r-limits.yaml";
const V2: &str = "tests/data/vertical-2r-limits.yaml";
const Q_A: &str = "61.9974,-105.0701,-46.9273";

mod common;
use common::{field as f, json_line, run, run_line};

#[test]
fn capacity_at_example_a_matches_hand_derivation() {
    let q1 = 61.9974_f64.to_radians();
    let (x2, y2) = (0.5 * q1.cos(), 0.5 * q1.sin());
    let limits = [10.0, 5.0, 2.0];
    // Pushing down (-y): lever arms are the x distances from each joint to the pin.
    let arms_down = [0.6, 0.6 - x2, 0.0];
    // Joint 3 is straight above the pin: a vertical push gives it no torque.
    let want_down = (0..3)
        .filter(|i| arms_down[*i] > 0.0)
        .map(|i| (limits[i] / arms_down[i], i + 1))
        .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a });
    let v = json_line(&format!(
        "capacity --robot {P3} --q {Q_A} --direction fy=-1 --format json"
    ));
    assert!(
        (f(&v, "capacity") - want_down.0).abs() < 1e-3,
        "{v} vs {want_down:?}"
    );
    assert_eq!(f(&v, "limiting_joint") as usize, want_down.1);
    assert_eq!(want_down.1, 2, "the hand derivation names joint 2");
    // Pushing along +x: lever arms are the heights of the joints, 0, y2 and 0.1.
    let arms_x = [0.0, y2, 0.1];
    let want_x = (limits[1] / arms_x[1]).min(limits[2] / arms_x[2]);
    let v = json_line(&format!(
        "capacity --robot {P3} --q {Q_A} --direction fx=1 --format json"
    ));
    assert!((f(&v, "capacity") - want_x).abs() < 1e-3, "{v} vs {want_x}");
    assert_eq!(f(&v, "limiting_joint"), 2.0);
    // A pure moment loads every joint with 1 N m per N m: the weakest joint (3, 2 N m) gives.
    let v = json_line(&format!(
        "capacity --robot {P3} --q {Q_A} --direction mz=1 --format json"
    ));
    assert!((f(&v, "capacity") - 2.0).abs() < 1e-9 && f(&v, "limiting_joint") == 3.0);
    assert!((f(&v, "util3") - 1.0).abs() < 1e-12 && (f(&v, "util1") - 0.2).abs() < 1e-9);
}

#[test]
fn capacity_is_the_same_in_world_and_tool_frames() {
    // At example A the tool's x axis points along -y0: world -y is tool +x.
    let w = json_line(&format!(
        "capacity --robot {P3} --q {Q_A} --direction fy=-1 --format json"
    ));
    let t = json_line(&format!(
        "capacity --robot {P3} --q {Q_A} --direction fx=1 --frame tool --format json"
    ));
    assert!((f(&w, "capacity") - f(&t, "capacity")).abs() < 1e-6, "{w} vs {t}");
    let w = json_line("capacity --robot ur5 --q 10,-80,70,-60,-90,20 --direction fx=1,fz=1 --format json");
    let out = run_line("fk --robot ur5 --q 10,-80,70,-60,-90,20 --format json");
    let pose: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    let (r, p, y) = (
        f(&pose, "roll").to_radians(),
        f(&pose, "pitch").to_radians(),
        f(&pose, "yaw").to_radians(),
    );
    let rot = nalgebra::Rotation3::from_euler_angles(r, p, y);
    let d_tool = rot.inverse() * nalgebra::Vector3::new(1.0, 0.0, 1.0);
    let t = json_line(&format!(
        "capacity --robot ur5 --q 10,-80,70,-60,-90,20 --frame tool --format json --direction fx={},fy={},fz={}",
        d_tool.x, d_tool.y, d_tool.z
    ));
    assert!((f(&w, "capacity") - f(&t, "capacity")).abs() < 1e-6, "{w} vs {t}");
}

/// Pushing straight up with a payload held: the payload's weight takes its share, so the
/// capacity drops by exactly m |g|.
#[test]
fn payload_lowers_upward_capacity_by_its_weight() {
    let base = format!("capacity --robot {V2} --q 30,40 --direction fy=1 --format json");
    let free = json_line(&base);
    let loaded = json_line(&format!("{base} --payload 12"));
    let drop = f(&free, "capacity") - f(&loaded, "capacity");
    assert!((drop - 12.0 * 9.81).abs() < 1e-9, "drop {drop}");
    // And the heaviest payload is the upward capacity over |g|.
    assert!((f(&free, "payload_capacity") - f(&free, "capacity") / 9.81).abs() < 1e-9);
}

#[test]
fn capacity_needs_every_tau_max() {
    let out = run_line("capacity --robot puma560 --q 0,0,0,0,0,0 --direction fz=1");
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.contains("joint 1 (j1) of puma560 has no tau_max"),
        "{}",
        out.stderr
    );
    let out = run_line(&format!("capacity --robot {P3} --q {Q_A} --direction fz=1"));
    assert!(
        out.stderr.contains("'fz' is not in the task space"),
        "{}",
        out.stderr
    );
}

/// Closed form for a 2R arm: sigma1^2 + sigma2^2 = |J|_F^2 = l1^2 + 2 l2^2 + 2 l1 l2 cos t2,
/// sigma1 sigma2 = |det J| = l1 l2 |sin t2|.
#[test]
fn planar_2r_ellipsoid_matches_closed_form() {
    let (l1, l2) = (0.8_f64, 0.8_f64);
    for (d1, d2) in [(30.0_f64, 60.0_f64), (-20.0, 120.0), (75.0, -35.0)] {
        let t2 = d2.to_radians();
        let fro = l1 * l1 + 2.0 * l2 * l2 + 2.0 * l1 * l2 * t2.cos();
        let det = l1 * l2 * t2.sin().abs();
        let disc = (fro * fro - 4.0 * det * det).sqrt();
        let (s_big, s_small) = (((fro + disc) / 2.0).sqrt(), ((fro - disc) / 2.0).sqrt());
        let v = json_line(&format!(
            "ellipsoid --robot vertical-2r --q {d1},{d2} --format json"
        ));
        let axes = v["axes"].as_array().unwrap();
        let sig: Vec<f64> = axes.iter().map(|a| a["sigma"].as_f64().unwrap()).collect();
        assert!(
            (sig[0] - s_small).abs() < 1e-12 && (sig[1] - s_big).abs() < 1e-12,
            "{sig:?}"
        );
        let fpe = axes[0]["force_per_effort"].as_f64().unwrap();
        assert!((fpe - 1.0 / s_small).abs() < 1e-9);
        assert!((f(&v, "manipulability") - det).abs() < 1e-12);
        assert!((f(&v, "condition_number") - s_big / s_small).abs() < 1e-9);
        assert_eq!(v["singular"], false);
    }
    let out = run_line("ellipsoid --robot vertical-2r --q 30,0 --format json");
    assert_eq!(out.code, 0);
    assert!(out.stderr.contains("singular configuration"), "{}", out.stderr);
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    assert_eq!(v["singular"], true);
    assert!(v["axes"][0]["force_per_effort"].is_null());
}

/// Box-Muller normals from a fixed-seed generator.
struct Noise(u64);

impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
}

/// Three poses of the vertical 2R arm holding 5 kg, torques from example B's closed forms
/// (G(q) and J^T (0, m g)) plus 0.5 N m of noise: the fit finds 5 kg within its standard
/// error.
#[test]
fn weighing_from_three_noisy_poses() {
    let (m1, m2, l1, l2, g, payload) = (100.0, 50.0, 0.8, 0.8, 9.81, 5.0);
    let mut noise = Noise(2026);
    let mut args: Vec<String> = vec!["estimate-mass".into(), "--robot".into(), "vertical-2r".into()];
    for (d1, d2) in [(60.0_f64, -90.0_f64), (20.0, 45.0), (-30.0, 100.0)] {
        let (t1, t12) = (d1.to_radians(), (d1 + d2).to_radians());
        let g1 = (m1 / 2.0 + m2) * g * l1 * t1.cos() + m2 / 2.0 * g * l2 * t12.cos();
        let g2 = m2 / 2.0 * g * l2 * t12.cos();
        // Holding the payload is pushing up with m g: tau = J^T (0, m g), J's y row is
        // (l1 c1 + l2 c12, l2 c12).
        let p1 = payload * g * (l1 * t1.cos() + l2 * t12.cos());
        let p2 = payload * g * l2 * t12.cos();
        let tau1 = g1 + p1 + 0.5 * noise.normal();
        let tau2 = g2 + p2 + 0.5 * noise.normal();
        args.extend([
            "--q".into(),
            format!("{d1},{d2}"),
            "--tau".into(),
            format!("{tau1},{tau2}"),
        ]);
    }
    args.extend(["--format".into(), "json".into()]);
    let out = run(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(out.code, 0, "{}", out.stderr);
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    let (m, se) = (f(&v, "mass"), f(&v, "mass_std_error"));
    assert!((m - payload).abs() <= se, "mass {m} +- {se}");
    assert!(se > 0.0 && se < 0.2, "standard error {se}");
    assert_eq!(v["measurements"].as_array().unwrap().len(), 3);
    assert!(f(&v["measurements"][0], "angle_off_gravity") < 5.0);
}

#[test]
fn weighing_from_a_csv_and_warning_on_contact() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m.csv");
    // Two measurements; the second has a sideways push of ~29 N on top of the 5 kg.
    std::fs::write(
        &path,
        "t,q1,q2,tau1,tau2\n0.0,60,-90,615.9170,203.8970\n0.5,60,-90,590.0,180.0\n",
    )
    .unwrap();
    let out = run(&[
        "estimate-mass",
        "--robot",
        "vertical-2r",
        "--measurements",
        path.to_str().unwrap(),
        "--format",
        "csv",
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stdout
            .starts_with("measurement,mass,mass_std_error,residual_std_error,fx,fy,angle_off_gravity,cond\n"),
        "{}",
        out.stdout
    );
    assert!(
        out.stderr.contains("measurement 2: the force points"),
        "{}",
        out.stderr
    );
    std::fs::write(&path, "q1,q2,tau1\n60,-90,1\n").unwrap();
    let out = run(&[
        "estimate-mass",
        "--robot",
        "vertical-2r",
        "--measurements",
        path.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 1);
    assert!(out.stderr.contains("no column 'tau2'"), "{}", out.stderr);
    std::fs::write(&path, "q1,q2,tau1,tau2\n60,-90,1,x\n").unwrap();
    let out = run(&[
        "estimate-mass",
        "--robot",
        "vertical-2r",
        "--measurements",
        path.to_str().unwrap(),
    ]);
    assert!(
        out.stderr.contains("m.csv:2: tau2 'x' is not a number"),
        "{}",
        out.stderr
    );
    let out = run_line("estimate-mass --robot vertical-2r --q 60,-90 --q 30,30 --tau 1,2");
    assert!(out.stderr.contains("2 poses but 1 --tau"), "{}", out.stderr);
}

#[test]
fn torque_limits_are_flagged() {
    let out = run_line(&format!(
        "torques --robot {V2} --q 0,0 --force fy=-100 --format json"
    ));
    assert_eq!(out.code, 0);
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    // Example B's G1 at q = 0: (m1/2 + m2) g l1 + m2/2 g l2 = 981.0 N m; pushing down with
    // 100 N at 1.6 m takes 160 N m off it.
    let tau1 = (50.0 + 50.0) * 9.81 * 0.8 + 25.0 * 9.81 * 0.8 - 100.0 * 1.6;
    assert!((f(&v, "tau1") - tau1).abs() < 1e-9, "{v}");
    assert!((f(&v, "util1") - tau1.abs() / 1500.0).abs() < 1e-12);
    let out = run_line(&format!("torques --robot {V2} --q 0,0 --force fy=500"));
    assert_eq!(out.code, 0);
    assert!(
        out.stderr.contains("joint 1 (shoulder) needs")
            && out.stderr.contains("beyond its tau_max of 1500 N m"),
        "{}",
        out.stderr
    );
    assert!(out.stdout.contains("OVER"), "{}", out.stdout);
    let out = run_line(&format!("torques --robot {V2} --q 0,0 --force fy=500 --strict"));
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.starts_with("error: --strict: joint 1 (shoulder)"),
        "{}",
        out.stderr
    );
    let out = run_line(&format!(
        "sweep --robot {V2} --vary q1=-90:90:30 --q 0,0 --payload 150 --format csv"
    ));
    assert_eq!(out.code, 0);
    assert!(
        out.stdout.lines().next().unwrap().ends_with("util1,util2"),
        "{}",
        out.stdout
    );
    assert!(out.stderr.contains("exceeds its tau_max at"), "{}", out.stderr);
    let out = run_line(&format!(
        "sweep --robot {V2} --vary x=0.4:1.5:0.1 --pose y=0 --capacity fy=1 --format csv"
    ));
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(out
        .stdout
        .lines()
        .next()
        .unwrap()
        .ends_with("capacity,limiting_joint"));
}

/// A URDF wrapper's `joint_properties` override the file's effort limits and range.
#[test]
fn wrapper_joint_properties_override_limits() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/vertical-2r.urdf");
    let wrapper = dir.path().join("wrap.yaml");
    std::fs::write(
        &wrapper,
        format!(
            "name: wrapped\nurdf: {}\ngravity: [0, -9.81, 0]\ntask_space: [x, y]\njoint_properties:\n  \
             shoulder: {{tau_max: 900, tau_min: -700, limits: [-90, 90]}}\n",
            urdf.display()
        ),
    )
    .unwrap();
    let out = common::run(&["check", "--robot", wrapper.to_str().unwrap(), "--format", "json"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    let j = &v["joints"][0];
    assert_eq!(
        (j["tau_max"].as_f64(), j["tau_min"].as_f64()),
        (Some(900.0), Some(-700.0))
    );
    assert_eq!(j["limits"], serde_json::json!([-90.0, 90.0]));
    // The file's own effort limit stays on the other joint, symmetric.
    assert_eq!(
        v["joints"][1]["tau_min"].as_f64(),
        Some(-v["joints"][1]["tau_max"].as_f64().unwrap())
    );
}

/// A direction mixing forces and moments is taken as given: doubling it halves the capacity,
/// and at the capacity the limiting joint is at its limit (efforts from `torques`).
#[test]
fn a_mixed_direction_is_a_multiple_of_itself() {
    let q = "0,-90,90,-90,-90,0";
    let cap = |d: &str| {
        let v = json_line(&format!(
            "capacity --robot ur5 --q {q} --direction {d} --format json"
        ));
        (f(&v, "capacity"), v["limiting_joint"].as_u64().unwrap() as usize)
    };
    let (s1, j1) = cap("fz=-1,mx=0.1");
    let (s2, j2) = cap("fz=-2,mx=0.2");
    assert!((s1 - 2.0 * s2).abs() < 1e-9 * s1 && j1 == j2);
    let force = format!("fz={},mx={}", -s1, 0.1 * s1);
    let t = json_line(&format!(
        "torques --robot ur5 --q {q} --force {force} --format json"
    ));
    let util = f(&t, &format!("util{j1}"));
    assert!((util - 1.0).abs() < 1e-9, "{util}");
    // A pure force keeps the unit-vector rule.
    let (p1, _) = cap("fz=-1");
    let (p2, _) = cap("fz=-5");
    assert!((p1 - p2).abs() < 1e-9 * p1);
}

//! Open-loop force control from motor currents (section 6.4.1): currents for a wrench,
//! wrenches and masses from currents, and the exact worst-case errors that friction bands
//! and measurement errors give, checked against a hand derivation on the vertical 2R arm
//! and against every corner of the effort intervals.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::needless_range_loop
)]

mod common;
use common::{field, json_line};

/// 100:1 gears at 80 %, 0.1 N m/A motors: 8 N m per ampere; friction 5 and 2 N m.
const ARM: &str = "robots/vertical-2r-motors.yaml";
const PER_AMPERE: f64 = 100.0 * 0.8 * 0.1;
const FRICTION: [f64; 2] = [5.0, 2.0];
const G: f64 = 9.81;

/// The vertical 2R arm's J^-T at (60, -90) degrees, by hand: links of 0.8 m,
/// J = [[-l s1 - l s12, -l s12], [l c1 + l c12, l c12]], inverted as a 2x2 matrix.
fn inverse_transpose() -> [[f64; 2]; 2] {
    let l = 0.8;
    let (t1, t12) = (60f64.to_radians(), (60f64 - 90.0).to_radians());
    let j = [
        [-l * t1.sin() - l * t12.sin(), -l * t12.sin()],
        [l * t1.cos() + l * t12.cos(), l * t12.cos()],
    ];
    // J^T = [[j00, j10], [j01, j11]]; its inverse:
    let det = j[0][0] * j[1][1] - j[1][0] * j[0][1];
    [[j[1][1] / det, -j[1][0] / det], [-j[0][1] / det, j[0][0] / det]]
}

#[test]
fn currents_give_the_torques_of_a_push() {
    let v = json_line(&format!(
        "torques --robot {ARM} --q 60,-90 --force fx=10,fy=-20 --currents --format json"
    ));
    for k in 1..=2 {
        let (tau, i) = (field(&v, &format!("tau{k}")), field(&v, &format!("i{k}")));
        assert!((i * PER_AMPERE - tau).abs() < 1e-12, "{v}");
    }
    // The same push from the arm without motors: the torques do not depend on the drive.
    let plain = json_line("torques --robot vertical-2r --q 60,-90 --force fx=10,fy=-20 --format json");
    assert!((field(&plain, "tau1") - field(&v, "tau1")).abs() < 1e-12);
    // The currents within which the effort is tau up to the friction: (tau -+ f) / 8 A.
    for k in 1..=2 {
        let tau = field(&v, &format!("tau{k}"));
        let (lo, hi) = (field(&v, &format!("i{k}_min")), field(&v, &format!("i{k}_max")));
        let f = FRICTION[k - 1];
        assert!(
            (lo - (tau - f) / PER_AMPERE).abs() < 1e-12 && (hi - (tau + f) / PER_AMPERE).abs() < 1e-12,
            "{v}"
        );
    }
}

/// A push given in tool axes is also shown in world axes: on the planar 3R arm at
/// (10, 20, 30) deg the tool is turned by 60 deg, so 10 N along its x is (5, 8.660) N.
#[test]
fn a_tool_frame_push_is_also_shown_in_world_axes() {
    let v = json_line("torques --robot planar-3r --q 10,20,30 --force fx=10,mz=2 --frame tool --format json");
    let c = 60_f64.to_radians();
    assert!((field(&v, "fx_world") - 10.0 * c.cos()).abs() < 1e-12, "{v}");
    assert!((field(&v, "fy_world") - 10.0 * c.sin()).abs() < 1e-12, "{v}");
    assert!((field(&v, "mz_world") - 2.0).abs() < 1e-12, "{v}");
    let world = json_line("torques --robot planar-3r --q 10,20,30 --force fx=10,mz=2 --format json");
    assert!(world.get("fx_world").is_none(), "{world}");
}

/// Batch rows give the same: currents and their bands, and the tool-axes push in world axes,
/// checked by hand as above (one refusal, not one per row, for an arm without motors).
#[test]
fn batch_rows_carry_currents_and_world_axes() {
    let dir = std::env::temp_dir().join(format!("statics-currents-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = dir.join("q.csv");
    std::fs::write(&input, "id,q1,q2\na,60,-90\nb,10,20\n").unwrap();
    let file = input.to_str().unwrap();
    let rows = json_line(&format!(
        "torques --robot {ARM} --force fx=10,fy=-20 --currents --format json --input {file}"
    ));
    let single = json_line(&format!(
        "torques --robot {ARM} --q 60,-90 --force fx=10,fy=-20 --currents --format json"
    ));
    let row = &rows[0];
    for k in 1..=2 {
        let tau = field(row, &format!("tau{k}"));
        assert!(
            (field(row, &format!("i{k}")) * PER_AMPERE - tau).abs() < 1e-12,
            "{row}"
        );
        let f = FRICTION[k - 1];
        assert!(
            (field(row, &format!("i{k}_min")) - (tau - f) / PER_AMPERE).abs() < 1e-12,
            "{row}"
        );
        assert!(
            (field(row, &format!("i{k}_max")) - (tau + f) / PER_AMPERE).abs() < 1e-12,
            "{row}"
        );
        for name in [format!("i{k}"), format!("i{k}_min"), format!("i{k}_max")] {
            assert_eq!(field(row, &name), field(&single, &name), "{name}");
        }
    }
    std::fs::write(&input, "q1,q2,q3\n10,20,30\n0,0,0\n").unwrap();
    let rows = json_line(&format!(
        "torques --robot planar-3r --force fx=10,mz=2 --frame tool --format json --input {file}"
    ));
    let c = 60_f64.to_radians();
    assert!(
        (field(&rows[0], "fx_world") - 10.0 * c.cos()).abs() < 1e-12,
        "{}",
        rows[0]
    );
    assert!(
        (field(&rows[0], "fy_world") - 10.0 * c.sin()).abs() < 1e-12,
        "{}",
        rows[0]
    );
    assert!((field(&rows[1], "fx_world") - 10.0).abs() < 1e-12, "{}", rows[1]);
    assert!((field(&rows[1], "mz_world") - 2.0).abs() < 1e-12, "{}", rows[1]);
    let out = common::run_line(&format!(
        "torques --robot planar-3r --currents --format csv --input {file}"
    ));
    assert_eq!(out.code, 1, "{}", out.stdout);
    assert!(out.stdout.is_empty(), "{}", out.stdout);
    assert_eq!(out.stderr.lines().count(), 1, "{}", out.stderr);
    assert!(
        out.stderr
            .contains("--currents: joint 1 (j1) has no torque_constant"),
        "{}",
        out.stderr
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_wrench_from_currents_carries_the_friction_bands() {
    // Example B's efforts (616, 204) N m come from 77 A and 25.5 A.
    let from_i = json_line(&format!(
        "wrench --robot {ARM} --q 60,-90 --current 77,25.5 --format json"
    ));
    let from_tau = json_line(&format!(
        "wrench --robot {ARM} --q 60,-90 --tau 616,204 --format json"
    ));
    for c in ["fx", "fy"] {
        assert!(
            (field(&from_i, c) - field(&from_tau, c)).abs() < 1e-9,
            "{from_i} {from_tau}"
        );
    }
    // A measured joint torque has no friction band: no error fields without --tau-error.
    assert!(from_tau.get("fx_err").is_none(), "{from_tau}");
    // By hand: err_k = sum_i |(J^-T)_ki| e_i, with e = friction (+ the measurement error).
    let a = inverse_transpose();
    for (extra, args) in [(0.0, ""), (1.5, " --tau-error 1.5,1.5")] {
        let v = json_line(&format!(
            "wrench --robot {ARM} --q 60,-90 --current 77,25.5{args} --format json"
        ));
        for (k, c) in ["fx_err", "fy_err"].iter().enumerate() {
            let want: f64 = (0..2).map(|i| a[k][i].abs() * (FRICTION[i] + extra)).sum();
            assert!((field(&v, c) - want).abs() < 1e-9, "{c}: {v} vs {want}");
        }
    }
    let v = json_line(&format!(
        "wrench --robot {ARM} --q 60,-90 --tau 616,204 --tau-error 1,3 --format json"
    ));
    let want: f64 = a[1][0].abs() * 1.0 + a[1][1].abs() * 3.0;
    assert!((field(&v, "fy_err") - want).abs() < 1e-9, "{v}");
}

/// The mass at efforts `tau` (per measurement), by the command under test.
fn mass(measurements: &[([f64; 2], [f64; 2])]) -> f64 {
    let mut cmd = format!("estimate-mass --robot {ARM} --format json");
    for (q, tau) in measurements {
        cmd += &format!(" --q {},{} --tau {},{}", q[0], q[1], tau[0], tau[1]);
    }
    field(&json_line(&cmd), "mass")
}

#[test]
fn the_mass_interval_is_the_worst_corner() {
    // One pose, by hand: the mass is fy / g, so its error is that of fy over g.
    let v = json_line(&format!(
        "estimate-mass --robot {ARM} --q 60,-90 --current 77,25.5 --format json"
    ));
    let a = inverse_transpose();
    let by_hand = (a[1][0].abs() * FRICTION[0] + a[1][1].abs() * FRICTION[1]) / G;
    assert!((field(&v, "mass_err") - by_hand).abs() < 1e-9, "{v} vs {by_hand}");
    assert!((field(&v, "mass") - 5.0101).abs() < 5e-4, "example B");
    // Two poses: the least-squares mass is linear in all four efforts, so its worst case
    // is at a corner of their box; try all 16.
    let poses = [([60.0, -90.0], [616.0, 204.0]), ([30.0, -60.0], [700.0, 250.0])];
    let cmd = format!(
        "estimate-mass --robot {ARM} --q 60,-90 --current {},{} --q 30,-60 --current {},{} --tau-error 0.5,0.5 --format json",
        616.0 / PER_AMPERE,
        204.0 / PER_AMPERE,
        700.0 / PER_AMPERE,
        250.0 / PER_AMPERE
    );
    let v = json_line(&cmd);
    let centre = mass(&poses);
    let bands = [FRICTION[0] + 0.5, FRICTION[1] + 0.5];
    let mut worst: f64 = 0.0;
    for corner in 0..16u32 {
        let sign = |bit: u32| if corner >> bit & 1 == 1 { 1.0 } else { -1.0 };
        let moved: Vec<([f64; 2], [f64; 2])> = poses
            .iter()
            .enumerate()
            .map(|(m, (q, t))| {
                (
                    *q,
                    [
                        t[0] + sign(2 * m as u32) * bands[0],
                        t[1] + sign(2 * m as u32 + 1) * bands[1],
                    ],
                )
            })
            .collect();
        worst = worst.max((mass(&moved) - centre).abs());
    }
    assert!(
        (field(&v, "mass_err") - worst).abs() < 1e-9,
        "{v} vs corners {worst}"
    );
    assert!((field(&v, "mass") - centre).abs() < 1e-9);
}

#[test]
fn a_urdf_wrapper_gives_the_drives_by_joint_name() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy("robots/vertical-2r.urdf", dir.path().join("arm.urdf")).unwrap();
    let drives = "joint_properties:\n  shoulder: {gear_ratio: 100, efficiency: 0.8, torque_constant: 0.1, friction: 5}\n  elbow: {gear_ratio: 100, efficiency: 0.8, torque_constant: 0.1, friction: 2}\n";
    let wrapper = dir.path().join("arm.yaml");
    std::fs::write(
        &wrapper,
        format!("name: wrapped\nurdf: arm.urdf\ngravity: [0, -9.81, 0]\ntask_space: [x, y]\n{drives}"),
    )
    .unwrap();
    let w = wrapper.to_str().unwrap();
    let a = json_line(&format!(
        "estimate-mass --robot {w} --q 60,-90 --current 77,25.5 --format json"
    ));
    let b = json_line(&format!(
        "estimate-mass --robot {ARM} --q 60,-90 --current 77,25.5 --format json"
    ));
    for f in ["mass", "mass_err"] {
        assert!((field(&a, f) - field(&b, f)).abs() < 1e-9, "{f}: {a} vs {b}");
    }
    std::fs::write(
        &wrapper,
        "name: wrapped\nurdf: arm.urdf\njoint_properties:\n  wrist: {torque_constant: 0.1}\n",
    )
    .unwrap();
    let out = common::run(&["check", "--robot", w]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr
            .contains("joint_properties: no joint 'wrist' on the chain (its joints: shoulder, elbow)"),
        "{}",
        out.stderr
    );
}

#[test]
fn a_spec_asks_for_currents_and_intervals() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(ARM, dir.path().join("arm.yaml")).unwrap();
    let spec = dir.path().join("spec.yaml");
    std::fs::write(
        &spec,
        "robot: arm.yaml\nqueries:\n  - name: push\n    torques: {q: [60, -90], force: {fx: 10}, currents: true}\n  - name: weigh\n    estimate-mass: {q: [60, -90], current: [77, 25.5], tau_error: [1, 1]}\n",
    )
    .unwrap();
    let out = common::run(&["run", spec.to_str().unwrap(), "--format", "json"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    let push = &v[0]["result"];
    assert!(
        (push["i1"].as_f64().unwrap() * PER_AMPERE - push["tau1"].as_f64().unwrap()).abs() < 1e-12,
        "{push}"
    );
    let direct = json_line(&format!(
        "estimate-mass --robot {ARM} --q 60,-90 --current 77,25.5 --tau-error 1,1 --format json"
    ));
    assert!(
        (v[1]["result"]["mass_err"].as_f64().unwrap() - field(&direct, "mass_err")).abs() < 1e-12,
        "{v}"
    );
    let out = common::run(&["run", spec.to_str().unwrap(), "--commands"]);
    assert!(
        out.stdout.contains("--current 77.0,25.5 --tau-error 1.0,1.0"),
        "{}",
        out.stdout
    );
    assert!(out.stdout.contains("--currents"), "{}", out.stdout);
}

#[test]
fn batch_rows_take_motor_currents() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("log.csv");
    std::fs::write(&input, "t,q1,q2,i1,i2\n1,60,-90,77,25.5\n2,30,-60,87.5,31.25\n").unwrap();
    let out = common::run(&[
        "estimate-mass",
        "--robot",
        ARM,
        "--input",
        input.to_str().unwrap(),
    ]);
    let lines: Vec<&str> = out.stdout.lines().collect();
    assert_eq!(
        lines[0], "t,q1,q2,i1,i2,tau1,tau2,mass,mass_err,fx,fy,cond,error",
        "{}",
        out.stdout
    );
    for (row, (q, i)) in lines[1..]
        .iter()
        .zip([("60,-90", "77,25.5"), ("30,-60", "87.5,31.25")])
    {
        let one = json_line(&format!(
            "estimate-mass --robot {ARM} --q {q} --current {i} --format json"
        ));
        let cells: Vec<f64> = row
            .split(',')
            .skip(7)
            .take(2)
            .map(|c| c.parse().unwrap())
            .collect();
        assert!(
            (cells[0] - field(&one, "mass")).abs() < 1e-12
                && (cells[1] - field(&one, "mass_err")).abs() < 1e-12,
            "{row} vs {one}"
        );
    }
}

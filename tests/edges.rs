//! Questions at the edges, where a calculator could be confidently wrong: ill-conditioned
//! inversions, null directions, singular ellipsoids, joints outside their limits, task
//! spaces an arm cannot act in, the uncertainty of a weighing. Expected values come from
//! hand derivations, SVDs computed here, or a Monte Carlo with a fixed seed.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;
use common::{json_line, run, run_line, Rng};
use nalgebra::{DMatrix, Matrix2};
use statics::algo::weighing::{weigh, Measurement};
use statics::{builtin, joint_torques, ComFit, Frame, Inversion, Load, Workspace};

/// The vertical 2R arm's Jacobian by hand (l1 = l2 = 0.8 m).
fn jacobian_2r(q1: f64, q2: f64) -> Matrix2<f64> {
    let (l1, l2) = (0.8, 0.8);
    let (s1, c1, s12, c12) = (q1.sin(), q1.cos(), (q1 + q2).sin(), (q1 + q2).cos());
    Matrix2::new(-l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12)
}

fn cond_2x2(j: Matrix2<f64>) -> f64 {
    let s = j.svd(false, false).singular_values;
    s.max() / s.min()
}

/// Item 1: near a singularity the wrench comes with its condition number and a warning that
/// says what it means; --strict refuses; an ordinary pose is quiet.
#[test]
fn ill_conditioned_wrench_warns_and_strict_refuses() {
    let out = run_line("wrench --robot vertical-2r --q 30,0.001 --tau 100,50 --format json");
    assert_eq!(out.code, 0, "{}", out.stderr);
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    let want = cond_2x2(jacobian_2r(30f64.to_radians(), 0.001f64.to_radians()));
    let got = v["cond"].as_f64().unwrap();
    assert!((got / want - 1.0).abs() < 1e-6, "cond {got} vs {want}");
    assert!(want > 1e5, "the pose is ill-conditioned: {want}");
    assert!(
        out.stderr.contains("near-singular")
            && out
                .stderr
                .contains("a 1 % error in the torques can change F by up to"),
        "{}",
        out.stderr
    );
    let strict = run_line("wrench --robot vertical-2r --q 30,0.001 --tau 100,50 --strict");
    assert_eq!(strict.code, 1);
    assert!(
        strict
            .stderr
            .starts_with("error: --strict: the Jacobian is near-singular"),
        "{}",
        strict.stderr
    );
    let quiet = run_line("wrench --robot vertical-2r --q 60,-90 --tau 616,204");
    assert_eq!((quiet.code, quiet.stderr.as_str()), (0, ""));
    // A looser threshold silences it; estimate-mass reports and warns the same way.
    let loose = run_line("wrench --robot vertical-2r --q 30,0.001 --tau 100,50 --max-cond 1e9");
    assert_eq!((loose.code, loose.stderr.as_str()), (0, ""));
    let mass = run_line("estimate-mass --robot vertical-2r --q 30,0.001 --tau 100,50 --format json");
    assert!(mass.stderr.contains("near-singular"), "{}", mass.stderr);
}

/// Item 2: a direction in the null space of J^T is unbounded, not a huge number from
/// round-off; a direction the joints feel gives the hand-derived capacity.
#[test]
fn null_directions_are_unbounded() {
    let out = run_line("capacity --robot planar-pr --q 0.4,0 --direction fx=1");
    assert_eq!(out.code, 1, "{}", out.stdout);
    assert!(out.stderr.contains("unbounded"), "{}", out.stderr);
    // A stretched 2R arm pushing along itself: no joint resists; across it, joint 1 (lever
    // 1.6 m) or joint 2 (lever 0.8 m) reaches its limit first.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("arm.yaml");
    std::fs::write(
        &path,
        "name: arm\nconvention: planar\ngravity: [0, 0, -9.81]\njoints:\n  - {type: revolute, a: 0.8, tau_max: 100}\n  - {type: revolute, a: 0.8, tau_max: 30}\n",
    )
    .unwrap();
    let arm = path.to_str().unwrap();
    let along = run(&["capacity", "--robot", arm, "--q", "0,0", "--direction", "fx=1"]);
    assert_eq!(along.code, 1);
    assert!(along.stderr.contains("unbounded"), "{}", along.stderr);
    let v = common::json(&[
        "capacity",
        "--robot",
        arm,
        "--q",
        "0,0",
        "--direction",
        "fy=1",
        "--format",
        "json",
    ]);
    // tau1 = 1.6 F <= 100 -> 62.5 N; tau2 = 0.8 F <= 30 -> 37.5 N.
    assert!((v["capacity"].as_f64().unwrap() - 37.5).abs() < 1e-9, "{v}");
    assert_eq!(v["limiting_joint"].as_f64(), Some(2.0));
}

/// Item 3: the ellipsoid comes from an SVD of J and agrees with `jacobian` and `wrench` on
/// singularity; its singular values match an SVD computed here.
#[test]
fn ellipsoid_jacobian_and_wrench_agree_on_singularity() {
    let e = json_line("ellipsoid --robot vertical-2r --q -45,0 --format json");
    assert_eq!(e["singular"], true, "{e}");
    assert!(e["condition_number"].is_null(), "{e}");
    let j = json_line("jacobian --robot vertical-2r --q -45,0 --format json");
    assert!(j["condition_number"].is_null(), "{j}");
    let w = run_line("wrench --robot vertical-2r --q -45,0 --tau 1,1");
    assert_eq!(w.code, 1);
    assert!(w.stderr.contains("singular"), "{}", w.stderr);
    // A generic pose: sigma from the hand-built Jacobian's SVD.
    let e = json_line("ellipsoid --robot vertical-2r --q 30,-70 --format json");
    let s = jacobian_2r(30f64.to_radians(), (-70f64).to_radians())
        .svd(false, false)
        .singular_values;
    let mut want = [s[0], s[1]];
    want.sort_by(f64::total_cmp);
    for (axis, w) in e["axes"].as_array().unwrap().iter().zip(want) {
        let got = axis["sigma"].as_f64().unwrap();
        assert!((got - w).abs() < 1e-12, "{got} vs {w}");
    }
}

/// Item 3: with a characteristic length the 6-D ellipsoid is that of (f, m / L): the SVD
/// of J with its angular rows times L, computed here from `jacobian`'s own matrix.
#[test]
fn scaled_ellipsoid_uses_the_characteristic_length() {
    let q = "10,40,-100,20,30,40";
    let j = json_line(&format!("jacobian --robot puma560 --q {q} --format json"));
    let rows: Vec<Vec<f64>> = j["jacobian"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect()
        })
        .collect();
    let length = 0.25;
    let mut m = DMatrix::zeros(6, 6);
    for (r, row) in rows.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            m[(r, c)] = if r >= 3 { v * length } else { *v };
        }
    }
    let mut want: Vec<f64> = m.svd(false, false).singular_values.iter().copied().collect();
    want.sort_by(f64::total_cmp);
    let e = json_line(&format!(
        "ellipsoid --robot puma560 --q {q} --length {length} --format json"
    ));
    assert_eq!(e["length"].as_f64(), Some(length));
    for (axis, w) in e["axes"].as_array().unwrap().iter().zip(&want) {
        let got = axis["sigma"].as_f64().unwrap();
        assert!((got - w).abs() < 1e-9 * w.max(1.0), "{got} vs {w}");
    }
    let plain = run_line(&format!("ellipsoid --robot puma560 --q {q}"));
    assert!(
        plain.stdout.contains("forces in N and moments in N m, unscaled"),
        "{}",
        plain.stdout
    );
}

/// Item 4: joint values outside the limits are named with their limits; --strict refuses.
#[test]
fn joints_outside_their_limits_are_named() {
    let out = run_line("torques --robot puma560 --q 0,400,0,0,0,0");
    assert_eq!(out.code, 0);
    assert!(
        out.stderr
            .contains("warning: joint 2 (j2) is at 400 deg, outside its limits [-45, 225] deg"),
        "{}",
        out.stderr
    );
    let strict = run_line("torques --robot puma560 --q 0,400,0,0,0,0 --strict");
    assert_eq!(strict.code, 1);
    assert!(
        strict
            .stderr
            .starts_with("error: --strict: joint 2 (j2) is at 400 deg"),
        "{}",
        strict.stderr
    );
    // A quill with limits [0, 0.2] m given 50 (millimetres meant as metres).
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("scara.yaml");
    std::fs::write(
        &path,
        "name: scara\nconvention: dh\njoints:\n  - {type: revolute, a: 0.35, limits: [-130, 130]}\n  - {type: revolute, a: 0.3, alpha: 180, limits: [-145, 145]}\n  - {name: quill, type: prismatic, limits: [0, 0.2]}\n  - {type: revolute, limits: [-360, 360]}\n",
    )
    .unwrap();
    let out = run(&["fk", "--robot", path.to_str().unwrap(), "--q", "0,0,50,0"]);
    assert!(
        out.stderr
            .contains("joint 3 (quill) is at 50 m, outside its limits [0, 0.2] m"),
        "{}",
        out.stderr
    );
    let inside = run_line("torques --robot puma560 --q 0,45,-90,0,30,0");
    assert_eq!(inside.stderr, "");
}

/// Item 6: a planar arm cannot act in z: such a task space is refused at load time.
#[test]
fn a_task_space_the_arm_cannot_act_in_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("flat.yaml");
    std::fs::write(
        &path,
        "name: flat\nconvention: planar\ntask_space: [x, y, z]\njoints:\n  - {type: revolute, a: 0.5}\n  - {type: revolute, a: 0.5}\n  - {type: revolute, a: 0.1}\n",
    )
    .unwrap();
    let out = run(&["check", "--robot", path.to_str().unwrap()]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.contains("asks for z, which this arm cannot act in")
            && out.stderr.contains("it can act in x, y and rz"),
        "{}",
        out.stderr
    );
}

/// Item 8: several measurements are fitted where the noise is, in joint space, and the
/// standard error means what it says: over many noisy weighings with independent torque
/// errors, the true mass lies within one standard error about 68 % of the time.
#[test]
fn weighing_standard_errors_are_calibrated() {
    for name in ["vertical-2r", "puma560", "ur5", "stanford"] {
        let robot = builtin::load(name).unwrap();
        let mut ws = Workspace::new(&robot);
        let mut rng = Rng(0x5eed_0000 + name.len() as u64);
        let (mass, sigma, trials, poses) = (5.0, 0.3, 400, 6);
        let (mut inside, mut rse_sum) = (0, 0.0);
        for _ in 0..trials {
            let ms: Vec<Measurement> = (0..poses)
                .map(|_| {
                    let q = rng.q(&robot);
                    let zero = vec![0.0; robot.task_space.len()];
                    let tau =
                        joint_torques(&robot, &mut ws, &q, &zero, Frame::World, Load::with_payload(mass))
                            .unwrap()
                            .clone();
                    // Gaussian noise by Box-Muller.
                    let noisy = tau
                        .iter()
                        .map(|t| {
                            let (u1, u2) = (rng.next().max(1e-300), rng.next());
                            t + sigma * (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
                        })
                        .collect();
                    Measurement { q, tau: noisy }
                })
                .collect();
            let w = weigh(&robot, &mut ws, &ms, ComFit::AtTool, Inversion::Exact).unwrap();
            let se = w.mass_std_error.unwrap();
            if (w.mass - mass).abs() <= se {
                inside += 1;
            }
            rse_sum += w.residual_std_error.unwrap();
        }
        // The residual standard error estimates the noise (N m) it came from.
        let rse = rse_sum / f64::from(trials);
        assert!(
            (rse / sigma - 1.0).abs() < 0.1,
            "{name}: mean residual {rse} vs noise {sigma}"
        );
        let share = f64::from(inside) / f64::from(trials);
        assert!(
            (0.60..=0.76).contains(&share),
            "{name}: {share} of weighings within one standard error"
        );
    }
}

/// Item 9: a planar arm's weighing fits the centre of mass in its plane from the moment
/// about z, and says it cannot see the offset along z.
#[test]
fn planar_arms_fit_the_in_plane_centre_of_mass() {
    let robot = statics::load::yaml::parse(
        "name: v3r\nconvention: planar\ngravity: [0, -9.81, 0]\njoints:\n  - {type: revolute, a: 0.5, mass: 3, com: [-0.25, 0, 0]}\n  - {type: revolute, a: 0.4, mass: 2, com: [-0.2, 0, 0]}\n  - {type: revolute, a: 0.1, mass: 0.5, com: [-0.05, 0, 0]}\n",
        "v3r",
    )
    .unwrap();
    let mut ws = Workspace::new(&robot);
    let (m, r) = (2.0, [0.05, -0.03, 0.02]);
    let g = robot.gravity;
    let ms: Vec<Measurement> = [
        [10.0, 20.0, -40.0],
        [40.0, -30.0, 60.0],
        [-20.0, 70.0, 10.0],
        [5.0, 5.0, 95.0],
    ]
    .iter()
    .map(|deg| {
        let q: Vec<f64> = deg.iter().map(|d: &f64| d.to_radians()).collect();
        // The wrench the tool exerts to hold the object, by hand: it supports the weight,
        // -m g, and the weight's moment about the tool point, (R r) x (-m g) along z.
        let phi: f64 = q.iter().sum();
        let (c, s) = (phi.cos(), phi.sin());
        let rw = [c * r[0] - s * r[1], s * r[0] + c * r[1]];
        let mz = -(rw[0] * (m * g.y) - rw[1] * (m * g.x));
        let f = [-m * g.x, -m * g.y, mz];
        let tau = joint_torques(&robot, &mut ws, &q, &f, Frame::World, Load::gravity())
            .unwrap()
            .clone();
        Measurement {
            q,
            tau: tau.as_slice().to_vec(),
        }
    })
    .collect();
    let w = weigh(&robot, &mut ws, &ms, ComFit::Estimate, Inversion::Exact).unwrap();
    assert!((w.mass - m).abs() < 1e-9, "{}", w.mass);
    let com = w.com.unwrap();
    assert!(
        (com[0].unwrap() - r[0]).abs() < 1e-9 && (com[1].unwrap() - r[1]).abs() < 1e-9,
        "{com:?}"
    );
    assert_eq!(com[2], None, "a planar arm cannot see the offset along z");
}

/// Item 10: with several measurements CSV carries the fit's fields as JSON does.
#[test]
fn several_measurements_carry_the_same_fields_in_csv_and_json() {
    let args = "estimate-mass --robot vertical-2r --q 60,-90 --tau 615.9,203.9 --q 20,45 --tau 874.1,99.3 --q -30,100 --tau 794.0,80.8";
    let json = json_line(&format!("{args} --format json"));
    let csv = run_line(&format!("{args} --format csv")).stdout;
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for field in ["mass", "mass_std_error", "residual_std_error"] {
        assert!(
            json[field].is_number() && header.contains(&field),
            "{field}: {header:?} {json}"
        );
    }
    for field in ["fx", "fy", "angle_off_gravity", "cond"] {
        assert!(
            json["measurements"][0][field].is_number() && header.contains(&field),
            "{field}"
        );
    }
}

/// Item 11: batch torques carry util columns and stop under --strict at a row over a limit;
/// a ';'-separated file gets a message that says what was seen and how to read it.
#[test]
fn batch_torques_know_their_limits_and_delimiters() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("log.csv");
    std::fs::write(&path, "t,q1,q2\n1,0.4,30\n2,0.4,30\n").unwrap();
    let p = path.to_str().unwrap();
    let ok = run(&["torques", "--robot", "planar-pr", "--input", p]);
    assert_eq!(ok.code, 0, "{}", ok.stderr);
    assert!(
        ok.stdout
            .starts_with("t,q1,q2,tau1,tau2,g1,g2,util1,util2,error\n"),
        "{}",
        ok.stdout
    );
    let over = run(&[
        "torques",
        "--robot",
        "planar-pr",
        "--input",
        p,
        "--payload",
        "200",
    ]);
    assert_eq!(over.code, 0);
    assert!(
        over.stderr
            .contains("2 of 2 rows need more than a joint's tau_max"),
        "{}",
        over.stderr
    );
    let strict = run(&[
        "torques",
        "--robot",
        "planar-pr",
        "--input",
        p,
        "--payload",
        "200",
        "--strict",
    ]);
    assert_eq!(strict.code, 1);
    assert!(
        strict.stderr.contains("--strict: ") && strict.stderr.contains("log.csv:2: joint"),
        "{}",
        strict.stderr
    );
    std::fs::write(&path, "q1;q2\n0.4;30\n").unwrap();
    let semi = run(&["torques", "--robot", "planar-pr", "--input", p]);
    assert_eq!(semi.code, 1);
    assert!(
        semi.stderr.contains("one column named `q1;q2`") && semi.stderr.contains("--delimiter"),
        "{}",
        semi.stderr
    );
    let read = run(&[
        "torques",
        "--robot",
        "planar-pr",
        "--input",
        p,
        "--delimiter",
        ";",
    ]);
    assert_eq!(read.code, 0, "{}", read.stderr);
}

/// Item 12: a key without its colon is reported on its own line, in plain words.
#[test]
fn a_missing_colon_is_reported_on_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("r.yaml");
    std::fs::write(
        &path,
        "name: x\nconvention planar\njoints:\n  - {type: revolute, a: 1}\n",
    )
    .unwrap();
    let out = run(&["check", "--robot", path.to_str().unwrap()]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr
            .contains("r.yaml:2:1: `convention planar` needs a ':' after its key"),
        "{}",
        out.stderr
    );
}

/// Item 5: units may be written on joint and pose values; degrees that look like radians,
/// on the command line or in a DH table, draw a hint.
#[test]
fn units_can_be_written_and_radians_are_noticed() {
    // Example A with its angles in radians, its pose in millimetres: the same torques.
    let deg =
        json_line("torques --robot planar-3r --q 61.9974,-105.0701,-46.9273 --force fy=-10 --format json");
    let q_rad: Vec<String> = [61.9974f64, -105.0701, -46.9273]
        .iter()
        .map(|d| format!("{}rad", d.to_radians()))
        .collect();
    let rad = json_line(&format!(
        "torques --robot planar-3r --q {} --force fy=-10 --format json",
        q_rad.join(",")
    ));
    for k in ["tau1", "tau2", "tau3"] {
        assert!(
            (deg[k].as_f64().unwrap() - rad[k].as_f64().unwrap()).abs() < 1e-12,
            "{k}"
        );
    }
    let mm =
        json_line("torques --robot planar-3r --pose x=600mm,y=0mm,phi=-90deg --force fy=-10 --format json");
    assert!((mm["tau1"].as_f64().unwrap() + 6.0).abs() < 1e-9, "{mm}");
    let pr = json_line("torques --robot planar-pr --q 400mm,30deg --format json");
    assert_eq!((pr["q1"].as_f64(), pr["q2"].as_f64()), (Some(0.4), Some(30.0)));
    let wrong = run_line("torques --robot planar-pr --q 400deg,30");
    assert_eq!(wrong.code, 1);
    assert!(
        wrong
            .stderr
            .contains("has the unit of a revolute joint, but joint 1 (lift) is prismatic"),
        "{}",
        wrong.stderr
    );
    let hint = run_line("torques --robot planar-3r --q 1.08,-1.83,-0.82");
    assert!(
        hint.stderr
            .starts_with("hint: the joint values 1.08,-1.83,-0.82 are read as degrees"),
        "{}",
        hint.stderr
    );
    for quiet in [
        "torques --robot planar-3r --q 10,20,30",
        "torques --robot planar-3r --q 1.08rad,-1.83rad,-0.82rad",
        "torques --robot planar-3r --q 1.08,-1.83,-0.82 --rad",
    ] {
        assert_eq!(run_line(quiet).stderr, "", "{quiet}");
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("dh.yaml");
    std::fs::write(&path, "name: dh\nconvention: dh\njoints:\n  - {type: revolute, d: 0.3, alpha: 1.5708}\n  - {type: revolute, a: 0.4}\n").unwrap();
    let out = run(&["check", "--robot", path.to_str().unwrap()]);
    assert!(
        out.stderr
            .contains("joints[0] (j1): alpha 1.5708 looks like radians (1 pi/2)")
            && out.stderr.contains("write 90"),
        "{}",
        out.stderr
    );
}

const PLANAR_4R: &str = "name: p4r\nconvention: planar\ntask_space: [x, y, rz]\njoints:\n  - {type: revolute, a: 0.3, limits: [-170, 170]}\n  - {type: revolute, a: 0.3, limits: [-170, 170]}\n  - {type: revolute, a: 0.2, limits: [-170, 170]}\n  - {type: revolute, a: 0.1, limits: [-170, 170]}\n";

fn wrapped_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            let d = (x - y).to_radians().rem_euclid(std::f64::consts::TAU);
            d.min(std::f64::consts::TAU - d)
        })
        .map(|d| d * d)
        .sum::<f64>()
        .sqrt()
}

fn solutions(v: &serde_json::Value, n: usize) -> Vec<Vec<f64>> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|s| (1..=n).map(|i| s[format!("q{i}")].as_f64().unwrap()).collect())
        .collect()
}

/// Item 7: a redundant arm's ik says so and lists a few well-separated solutions, nearest
/// to home first, none repeated modulo a turn.
#[test]
fn redundant_arms_list_well_separated_solutions() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p4r.yaml");
    std::fs::write(&path, PLANAR_4R).unwrap();
    let arm = path.to_str().unwrap();
    let table = run(&["ik", "--robot", arm, "--pose", "x=0.6,y=0.3,phi=0"]);
    assert_eq!(table.code, 0, "{}", table.stderr);
    assert!(
        table
            .stdout
            .contains("the arm is redundant (4 joints for 3 task components)"),
        "{}",
        table.stdout
    );
    let v = common::json(&[
        "ik",
        "--robot",
        arm,
        "--pose",
        "x=0.6,y=0.3,phi=0",
        "--format",
        "json",
    ]);
    let sols = solutions(&v, 4);
    assert!(!sols.is_empty() && sols.len() <= 8, "{}", sols.len());
    let home = [0.0; 4];
    for pair in sols.windows(2) {
        assert!(
            wrapped_distance(&pair[0], &home) <= wrapped_distance(&pair[1], &home) + 1e-9,
            "{sols:?}"
        );
    }
    for (i, a) in sols.iter().enumerate() {
        for b in &sols[i + 1..] {
            assert!(wrapped_distance(a, b) > 0.05, "near-duplicates {a:?} {b:?}");
        }
    }
    let three = common::json(&[
        "ik",
        "--robot",
        arm,
        "--pose",
        "x=0.6,y=0.3,phi=0",
        "--max-solutions",
        "3",
        "--format",
        "json",
    ]);
    assert_eq!(three.as_array().unwrap().len(), 3);
}

/// Item 7: the same pose gives the same joints in every command: torques, ik's first
/// solution, a batch row of pose columns and a sweep's first point; with `home` in the
/// description, the solution nearest to it.
#[test]
fn the_same_pose_gives_the_same_joints_everywhere() {
    let dir = tempfile::tempdir().unwrap();
    let p4r = dir.path().join("p4r.yaml");
    std::fs::write(&p4r, PLANAR_4R).unwrap();
    let homed = dir.path().join("homed.yaml");
    std::fs::write(&homed, format!("{PLANAR_4R}home: [60, -60, -30, 30]\n")).unwrap();
    for (arm, pose, n) in [
        (p4r.to_str().unwrap(), ["x", "0.6", "y", "0.3", "phi", "0"], 4),
        (homed.to_str().unwrap(), ["x", "0.6", "y", "0.3", "phi", "0"], 4),
        ("puma560", ["x", "0.5", "y", "0.2", "z", "0.3"], 6),
    ] {
        let full = if n == 6 {
            format!(
                "{}={},{}={},{}={},roll=0,pitch=90,yaw=0",
                pose[0], pose[1], pose[2], pose[3], pose[4], pose[5]
            )
        } else {
            format!(
                "{}={},{}={},{}={}",
                pose[0], pose[1], pose[2], pose[3], pose[4], pose[5]
            )
        };
        let ik = solutions(
            &common::json(&["ik", "--robot", arm, "--pose", &full, "--format", "json"]),
            n,
        )[0]
        .clone();
        let t = common::json(&["torques", "--robot", arm, "--pose", &full, "--format", "json"]);
        let tq: Vec<f64> = (1..=n).map(|i| t[format!("q{i}")].as_f64().unwrap()).collect();
        assert!(
            wrapped_distance(&ik, &tq) < 1e-6,
            "{arm}: ik {ik:?} vs torques {tq:?}"
        );
        // A batch row with the pose as columns (used, so not passed through: q1 comes first).
        let names: Vec<&str> = full.split(',').map(|kv| kv.split('=').next().unwrap()).collect();
        let vals: Vec<&str> = full.split(',').map(|kv| kv.split('=').nth(1).unwrap()).collect();
        let log = dir.path().join("poses.csv");
        std::fs::write(&log, format!("{}\n{}\n", names.join(","), vals.join(","))).unwrap();
        let b = run(&["torques", "--robot", arm, "--input", log.to_str().unwrap()]);
        assert_eq!(b.code, 0, "{}", b.stderr);
        let row: Vec<f64> = b
            .stdout
            .lines()
            .nth(1)
            .unwrap()
            .split(',')
            // The pose columns come first, as given.
            .skip(names.len())
            .take(n)
            .map(|c| c.parse().unwrap())
            .collect();
        assert!(
            wrapped_distance(&ik, &row) < 1e-6,
            "{arm}: ik {ik:?} vs batch {row:?}"
        );
        // A sweep whose first point is this pose.
        let (swept, rest): (Vec<&str>, Vec<&str>) = (vec![names[0]], full.split(',').skip(1).collect());
        let vary = format!(
            "{}={}:{}:0.01",
            swept[0],
            vals[0],
            vals[0].parse::<f64>().unwrap() + 0.02
        );
        let s = run(&[
            "sweep",
            "--robot",
            arm,
            "--vary",
            &vary,
            "--pose",
            &rest.join(","),
            "--format",
            "csv",
        ]);
        assert_eq!(s.code, 0, "{}", s.stderr);
        let first: Vec<f64> = s
            .stdout
            .lines()
            .nth(1)
            .unwrap()
            .split(',')
            .skip(1)
            .take(n)
            .map(|c| c.parse().unwrap())
            .collect();
        assert!(
            wrapped_distance(&ik, &first) < 1e-6,
            "{arm}: ik {ik:?} vs sweep {first:?}"
        );
    }
    // The home configuration decides which of the solutions comes first.
    let plain = solutions(
        &common::json(&[
            "ik",
            "--robot",
            p4r.to_str().unwrap(),
            "--pose",
            "x=0.6,y=0.3,phi=0",
            "--format",
            "json",
        ]),
        4,
    );
    let near_home = solutions(
        &common::json(&[
            "ik",
            "--robot",
            homed.to_str().unwrap(),
            "--pose",
            "x=0.6,y=0.3,phi=0",
            "--format",
            "json",
        ]),
        4,
    );
    let home = [60.0, -60.0, -30.0, 30.0];
    assert!(
        wrapped_distance(&near_home[0], &home)
            <= plain
                .iter()
                .map(|s| wrapped_distance(s, &home))
                .fold(f64::INFINITY, f64::min)
                + 1e-9
    );
}

/// Item 2 at a spatial singularity: the UR5 with its elbow straight loses a direction; the
/// null direction of J^T (from an SVD computed here) is unbounded, not a round-off number.
#[test]
fn ur5_elbow_singularity_has_an_unbounded_direction() {
    let q = "10,-60,0,-30,45,20";
    let j = json_line(&format!("jacobian --robot ur5 --q {q} --format json"));
    assert!(
        j["condition_number"].is_null(),
        "the straight elbow is singular: {j}"
    );
    let mut m = DMatrix::zeros(6, 6);
    for (r, row) in j["jacobian"].as_array().unwrap().iter().enumerate() {
        for (c, v) in row.as_array().unwrap().iter().enumerate() {
            m[(r, c)] = v.as_f64().unwrap();
        }
    }
    let svd = m.svd(true, false);
    let k = svd.singular_values.imin();
    let u = svd.u.unwrap().column(k).into_owned();
    let names = ["fx", "fy", "fz", "mx", "my", "mz"];
    let dir: Vec<String> = names
        .iter()
        .zip(u.iter())
        .map(|(n, v)| format!("{n}={v}"))
        .collect();
    let out = run(&[
        "capacity",
        "--robot",
        "ur5",
        "--q",
        q,
        "--direction",
        &dir.join(","),
    ]);
    assert_eq!(out.code, 1, "{}", out.stdout);
    assert!(out.stderr.contains("unbounded"), "{}", out.stderr);
}

/// A 2R arm (0.4 m and 0.3 m) at full stretch: the pose x = 0.7, y = 0 is the configuration
/// q = (0, 0), whose Jacobian [[0, 0], [0.7, 0.3]] has no inverse. Given as a pose or as
/// joint values, the answer is the same: the exact boundary configuration, and a refusal.
#[test]
fn full_stretch_as_a_pose_is_the_full_stretch_configuration() {
    let dir = tempfile::tempdir().unwrap();
    let arm = dir.path().join("two.yaml");
    std::fs::write(
        &arm,
        "name: two\nconvention: planar\ngravity: [0, 0, -9.81]\njoints:\n  - {name: a, type: revolute, a: 0.4}\n  - {name: b, type: revolute, a: 0.3}\n",
    )
    .unwrap();
    let arm = arm.to_str().unwrap();
    let ik = json_line(&format!("ik --robot {arm} --pose x=0.7,y=0 --format json"));
    let q = &ik[0];
    assert_eq!(
        (q["q1"].as_f64(), q["q2"].as_f64()),
        (Some(0.0), Some(0.0)),
        "{ik}"
    );
    let by_pose = run_line(&format!("wrench --robot {arm} --pose x=0.7,y=0 --tau 25,5"));
    let by_q = run_line(&format!("wrench --robot {arm} --q 0,0 --tau 25,5"));
    assert_eq!(by_pose.code, 1, "{}", by_pose.stdout);
    assert_eq!(by_pose.stderr, by_q.stderr);
    assert!(by_pose.stderr.contains("singular"), "{}", by_pose.stderr);
    let pinv = run_line(&format!(
        "wrench --robot {arm} --pose x=0.7,y=0 --tau 25,5 --pinv --format json"
    ));
    assert_eq!(pinv.code, 0, "{}", pinv.stderr);
    // Minimum norm by hand: tau = J^T F with J^T = [[0, 0.7], [0, 0.3]], so only fy acts,
    // fy = (0.7 * 25 + 0.3 * 5) / (0.7^2 + 0.3^2).
    let v: serde_json::Value = serde_json::from_str(&pinv.stdout).unwrap();
    let fy = (0.7 * 25.0 + 0.3 * 5.0) / (0.49 + 0.09);
    assert!(v["fx"].as_f64().unwrap().abs() < 1e-9, "{v}");
    assert!((v["fy"].as_f64().unwrap() - fy).abs() < 1e-9, "{v}");
}

/// Beyond a condition number of 1e8 no torque measurement determines the wrench: refused as
/// at an exact singularity (the hand-computed condition number of the pose is checked to be
/// past the rule), whatever --max-cond says; --pinv answers. A weighing there fits in
/// torque space, as at an exact singularity.
#[test]
fn a_condition_number_past_1e8_is_refused_like_a_singularity() {
    let q2 = 1e-6_f64;
    let cond = cond_2x2(jacobian_2r(30f64.to_radians(), q2.to_radians()));
    assert!(cond > 1e8 && cond < 1e10, "{cond}");
    for cmd in [
        format!("wrench --robot vertical-2r --q 30,{q2} --tau 100,50"),
        format!("wrench --robot vertical-2r --q 30,{q2} --tau 100,50 --max-cond 1e12"),
    ] {
        let out = run_line(&cmd);
        assert_eq!(out.code, 1, "{cmd}: {}", out.stdout);
        assert!(
            out.stderr
                .starts_with("error: the Jacobian is singular at this configuration"),
            "{cmd}: {}",
            out.stderr
        );
    }
    let pinv = run_line(&format!(
        "wrench --robot vertical-2r --q 30,{q2} --tau 100,50 --pinv"
    ));
    assert_eq!(pinv.code, 0, "{}", pinv.stderr);
}

/// Weighing where J^T has no inverse: at full stretch (vertical 2R at q = 0, where the
/// weight still loads both joints) and on a redundant arm (a PUMA 560 with the task space
/// [x, y, z]: J^T is 6 x 3). One measurement fits the mass in torque space and says so;
/// nothing speaks of --pinv, which was not asked for; several measurements neither.
#[test]
fn weighing_without_an_inverse_fits_in_torque_space_quietly() {
    let one = run_line("estimate-mass --robot vertical-2r --q 0,0 --tau 1000,300");
    assert_eq!(one.code, 0, "{}", one.stderr);
    assert!(
        one.stdout
            .contains("fitted in torque space: J^T has no inverse here"),
        "{}",
        one.stdout
    );
    assert!(!one.stderr.contains("pinv"), "{}", one.stderr);
    let v = json_line("estimate-mass --robot vertical-2r --q 0,0 --tau 1000,300 --format json");
    for name in ["mass", "mass_std_error", "residual_std_error", "fx", "fy"] {
        assert!(v[name].is_number(), "{name}: {v}");
    }
    let twice = json_line(
        "estimate-mass --robot vertical-2r --q 0,0 --tau 1000,300 --q 0,0 --tau 1000,300 --format json",
    );
    assert!((twice["mass"].as_f64().unwrap() - v["mass"].as_f64().unwrap()).abs() < 1e-12);

    let dir = tempfile::tempdir().unwrap();
    let arm = dir.path().join("puma-xyz.yaml");
    let base = std::fs::read_to_string("robots/puma560.yaml").unwrap();
    std::fs::write(&arm, format!("{base}task_space: [x, y, z]\n")).unwrap();
    let arm = arm.to_str().unwrap();
    let poses = ["0,40,-80,10,30,0", "20,30,-60,-40,60,30", "-30,50,-100,70,-40,80"];
    let mut args = String::new();
    for q in poses {
        // The efforts of a 2 kg payload: what the weighing must give back.
        let t = json_line(&format!(
            "torques --robot {arm} --q {q} --payload 2 --format json"
        ));
        let tau: Vec<String> = (1..=6).map(|i| t[format!("tau{i}")].to_string()).collect();
        args += &format!(" --q {q} --tau {}", tau.join(","));
        if args.matches("--q").count() == 1 {
            let single = run_line(&format!("estimate-mass --robot {arm}{args} --format json"));
            assert_eq!(single.code, 0, "{}", single.stderr);
            assert!(!single.stderr.contains("pinv"), "{}", single.stderr);
            let v: serde_json::Value = serde_json::from_str(&single.stdout).unwrap();
            assert!((v["mass"].as_f64().unwrap() - 2.0).abs() < 1e-9, "{v}");
        }
    }
    let several = run_line(&format!("estimate-mass --robot {arm}{args} --format json"));
    assert_eq!(several.code, 0, "{}", several.stderr);
    assert!(!several.stderr.contains("pinv"), "{}", several.stderr);
    let v: serde_json::Value = serde_json::from_str(&several.stdout).unwrap();
    assert!((v["mass"].as_f64().unwrap() - 2.0).abs() < 1e-9, "{v}");
}

/// Where G is zero whatever q is, the header says so instead of "with gravity": no link
/// has mass, or gravity is perpendicular to the plane a planar arm moves in; the second,
/// with masses on the links and no `gravity` in the file (a vertical arm that forgot its
/// gravity), also warns and says how to set it. A file that states gravity along z means a
/// horizontal arm: no warning, and a payload query passes `--strict`. An arm whose plane holds
/// gravity keeps "with gravity".
#[test]
fn a_zero_g_says_why() {
    let dir = tempfile::tempdir().unwrap();
    let arm = |name: &str, gravity: &str, mass: f64| {
        let path = dir.path().join(format!("{name}.yaml"));
        std::fs::write(
            &path,
            format!("name: {name}\nconvention: planar\n{gravity}\njoints:\n  - {{name: a, type: revolute, a: 0.8, mass: {mass}, com: [-0.4, 0, 0]}}\n  - {{name: b, type: revolute, a: 0.8, mass: {mass}, com: [-0.4, 0, 0]}}\n"),
        )
        .unwrap();
        path.to_str().unwrap().to_string()
    };
    let forgot = run_line(&format!("torques --robot {} --q 10,20", arm("forgot", "", 5.0)));
    assert_eq!(forgot.code, 0, "{}", forgot.stderr);
    assert!(
        forgot
            .stdout
            .lines()
            .next()
            .unwrap()
            .ends_with("gravity out of the arm's plane: G = 0"),
        "{}",
        forgot.stdout
    );
    assert!(
        forgot.stderr.contains("G is zero") && forgot.stderr.contains("gravity: [0, -9.81, 0]"),
        "{}",
        forgot.stderr
    );
    assert!(!forgot.stderr.contains("--no-gravity"), "{}", forgot.stderr);
    let meant = run_line(&format!(
        "torques --robot {} --q 10,20 --payload 2 --strict",
        arm("meant", "gravity: [0, 0, -9.81]", 5.0)
    ));
    assert_eq!((meant.code, meant.stderr.as_str()), (0, ""), "{}", meant.stdout);
    let massless = run_line(&format!(
        "torques --robot {} --q 10,20",
        arm("massless", "gravity: [0, -9.81, 0]", 0.0)
    ));
    assert!(
        massless
            .stdout
            .lines()
            .next()
            .unwrap()
            .ends_with("no link has mass: G = 0"),
        "{}",
        massless.stdout
    );
    assert_eq!(massless.stderr, "");
    let vertical = run_line(&format!(
        "torques --robot {} --q 10,20",
        arm("vertical", "gravity: [0, -9.81, 0]", 5.0)
    ));
    assert!(
        vertical.stdout.lines().next().unwrap().ends_with("with gravity"),
        "{}",
        vertical.stdout
    );
    // G by hand at q = (10, 20) deg: (m/2 + m) g l c1 + (m/2) g l c12, (m/2) g l c12.
    let (c1, c12) = (10f64.to_radians().cos(), 30f64.to_radians().cos());
    let v = json_line(&format!(
        "torques --robot {} --q 10,20 --format json",
        arm("vertical", "gravity: [0, -9.81, 0]", 5.0)
    ));
    assert!(
        (v["g1"].as_f64().unwrap() - (7.5 * 9.81 * 0.8 * c1 + 2.5 * 9.81 * 0.8 * c12)).abs() < 1e-9,
        "{v}"
    );
}

/// The out-of-reach message names the point it measures: the tool point of a 2R arm, the
/// wrist (joint 3) of a 3R arm, which for planar-3r (0.5, 0.5, 0.1 m) pointing along +x at
/// x = 1.2 sits 0.1 m short of the tip, 1.1 m from joint 1, beyond the 1.0 m it reaches.
/// Pose angles that look like radians get the hint, naming the multiple of pi.
#[test]
fn out_of_reach_names_its_point_and_radian_poses_are_noticed() {
    let two = run_line("ik --robot vertical-2r --pose x=2,y=0");
    assert_eq!(
        two.stderr.trim_end(),
        "error: the pose is out of reach by 0.400000 m: the tool point is 2.000000 m from joint 1; the arm reaches 1.600000 m"
    );
    let three = run_line("ik --robot planar-3r --pose x=1.2,y=0,phi=0");
    assert_eq!(
        three.stderr.trim_end(),
        "error: the pose is out of reach by 0.100000 m: the wrist point (joint 3), 0.100000 m short of the tool tip x=1.2, y=0, is 1.100000 m from joint 1; the arm reaches 1.000000 m"
    );
    let hinted = run_line("ik --robot planar-3r --pose x=0.6,y=0,phi=-1.5708");
    assert!(
        hinted
            .stderr
            .contains("--pose phi=-1.5708 is read as degrees but looks like radians (-pi/2)"),
        "{}",
        hinted.stderr
    );
    for quiet in [
        "ik --robot planar-3r --pose x=0.6,y=0,phi=-90",
        "ik --robot planar-3r --pose x=0.6,y=0,phi=-1.5708 --rad",
        "ik --robot planar-3r --pose x=0.6,y=0,phi=-1.5708rad",
    ] {
        assert!(!run_line(quiet).stderr.contains("hint"), "{quiet}");
    }
}

/// check warns of the link mistakes students make, naming the joint: a planar link's centre
/// of mass outside the link (the sign slip com: [a/2, 0, 0]) and a length in millimetres;
/// no built-in robot warns; the JSON gives each link's centre of mass in its joint's moving
/// frame (vertical 2R: mid-link, 0.4 m along the 0.8 m link from its joint).
#[test]
fn check_warns_of_link_mistakes() {
    let dir = tempfile::tempdir().unwrap();
    let arm = dir.path().join("slip.yaml");
    std::fs::write(
        &arm,
        "name: slip\nconvention: planar\ngravity: [0, -9.81, 0]\njoints:\n  - {name: shoulder, type: revolute, a: 0.8, mass: 10, com: [0.4, 0, 0]}\n  - {name: elbow, type: revolute, a: 800, mass: 5, com: [-400, 0, 0]}\n",
    )
    .unwrap();
    let out = run_line(&format!("check --robot {}", arm.display()));
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stderr
            .contains("joints[0] (shoulder): com x = 0.4 lies outside its link")
            && out.stderr.contains("com: [-0.4, 0, 0]"),
        "{}",
        out.stderr
    );
    assert!(
        out.stderr
            .contains("joints[1] (elbow): a = 800 m is longer than 20 m")
            && out.stderr.contains("(0.8 m)"),
        "{}",
        out.stderr
    );
    for name in statics::builtin::NAMES {
        let out = run_line(&format!("check --robot {name}"));
        assert_eq!((out.code, out.stderr.as_str()), (0, ""), "{name}");
    }
    let v = json_line("check --robot vertical-2r --format json");
    for j in 0..2 {
        let com: Vec<f64> = v["joints"][j]["com"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(com, [0.4, 0.0, 0.0], "{v}");
    }
}

/// Gravity with an upward component (+z for a spatial arm, +y for a planar one) is a sign
/// slip more often than not: it warns once, naming the way to hang an arm from a ceiling.
/// Gravity pointing down, and a ceiling mount written as a base rotation, say nothing.
#[test]
fn gravity_that_points_up_is_questioned() {
    let dir = tempfile::tempdir().unwrap();
    let arm = |name: &str, head: &str| {
        let path = dir.path().join(format!("{name}.yaml"));
        let joints = if head.contains("planar") {
            "  - {name: a, type: revolute, a: 0.5, mass: 1, com: [-0.25, 0, 0]}\n"
        } else {
            "  - {name: a, type: revolute, a: 0.5, alpha: 90, d: 0.2, mass: 1, com: [-0.25, 0, 0]}\n"
        };
        std::fs::write(&path, format!("name: {name}\n{head}\njoints:\n{joints}")).unwrap();
        run_line(&format!("torques --robot {} --q 30", path.display()))
    };
    let up = arm("up", "convention: dh\ngravity: [0, 0, 9.81]");
    assert_eq!(up.code, 0, "{}", up.stderr);
    assert!(
        up.stderr
            .contains("gravity [0, 0, 9.81] m/s^2 points up (a positive z component)")
            && up.stderr.contains("`base:` rotation"),
        "{}",
        up.stderr
    );
    let planar = arm("planar-up", "convention: planar\ngravity: [0, 9.81, 0]");
    assert!(
        planar.stderr.contains("positive y component"),
        "{}",
        planar.stderr
    );
    for (name, head) in [
        ("down", "convention: dh\ngravity: [0, 0, -9.81]"),
        ("planar-down", "convention: planar\ngravity: [0, -9.81, 0]"),
        (
            "ceiling",
            "convention: dh\ngravity: [0, 0, -9.81]\nbase: {xyz: [0, 0, 2], rpy: [180, 0, 0]}",
        ),
    ] {
        let quiet = arm(name, head);
        assert_eq!((quiet.code, quiet.stderr.as_str()), (0, ""), "{name}");
    }
}

/// A DH or MDH arm whose joints all turn about parallel z axes, written without `task_space`,
/// acts in its plane's components (at most one per joint, forces first), as a planar-convention
/// arm does: no refusal over a default the user never wrote.
#[test]
fn a_planar_dh_arm_takes_its_task_space_from_its_geometry() {
    let dir = tempfile::tempdir().unwrap();
    let arm = |convention: &str, n: usize| {
        let path = dir.path().join(format!("{convention}{n}.yaml"));
        let joint = "  - {type: revolute, a: 0.5, alpha: 0, d: 0, mass: 1, com: [-0.25, 0, 0]}\n";
        std::fs::write(
            &path,
            format!(
                "name: flat\nconvention: {convention}\ngravity: [0, -9.81, 0]\njoints:\n{}",
                joint.repeat(n)
            ),
        )
        .unwrap();
        path.display().to_string()
    };
    for (convention, n, space) in [("dh", 2, "[x, y]"), ("dh", 3, "[x, y, rz]"), ("mdh", 2, "[x, y]")] {
        let check = run_line(&format!("check --robot {}", arm(convention, n)));
        assert_eq!(check.code, 0, "{}", check.stderr);
        assert!(
            check.stdout.contains(&format!("task space {space}")),
            "{}",
            check.stdout
        );
    }
    // tau = J^T F + G by hand for links of 0.5 m, 1 kg at mid-link, q = (30, 40) deg, F = -10 N in y.
    let v = json_line(&format!(
        "torques --robot {} --q 30,40 --force fy=-10 --format json",
        arm("dh", 2)
    ));
    let (c1, c12) = (30f64.to_radians().cos(), 70f64.to_radians().cos());
    let g1 = 9.81 * (0.25 * c1 + 0.5 * c1 + 0.25 * c12);
    let tau1 = -10.0 * (0.5 * c1 + 0.5 * c12) + g1;
    let tau2 = -10.0 * 0.5 * c12 + 9.81 * 0.25 * c12;
    assert!((v["tau1"].as_f64().unwrap() - tau1).abs() < 1e-12, "{v}");
    assert!((v["tau2"].as_f64().unwrap() - tau2).abs() < 1e-12, "{v}");
}

/// A URDF wrapper without `name:` takes the model's own name; a chain of joints still needs one.
#[test]
fn a_wrapper_without_a_name_takes_the_models() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy("robots/vertical-2r.urdf", dir.path().join("arm.urdf")).unwrap();
    let wrapper = dir.path().join("wrap.yaml");
    std::fs::write(
        &wrapper,
        "urdf: arm.urdf\ngravity: [0, -9.81, 0]\ntask_space: [x, y]\n",
    )
    .unwrap();
    let out = run_line(&format!("check --robot {}", wrapper.display()));
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(out.stdout.starts_with("vertical-2r: ok"), "{}", out.stdout);
    let chain = dir.path().join("chain.yaml");
    std::fs::write(
        &chain,
        "convention: planar\njoints:\n  - {type: revolute, a: 1}\n",
    )
    .unwrap();
    let out = run_line(&format!("check --robot {}", chain.display()));
    assert_eq!(out.code, 1);
    assert!(out.stderr.contains("missing field `name`"), "{}", out.stderr);
}

/// Joint efforts of the vertical 2R (links of 0.8 m, 100 and 50 kg at mid-link) holding
/// `m` kg centred `off` (tool axes) from the tool point, by hand: each joint holds the
/// moment of every weight beyond it about its own axis (the horizontal lever times the weight).
fn vertical_2r_efforts(q: [f64; 2], m: f64, off: [f64; 2]) -> [f64; 2] {
    let g = 9.81;
    let (a1, a12) = (q[0].to_radians(), (q[0] + q[1]).to_radians());
    let elbow_x = 0.8 * a1.cos();
    let tool_x = elbow_x + 0.8 * a12.cos();
    let object_x = tool_x + off[0] * a12.cos() - off[1] * a12.sin();
    let link2_x = elbow_x + 0.4 * a12.cos();
    [
        g * (100.0 * 0.4 * a1.cos() + 50.0 * link2_x + m * object_x),
        g * (50.0 * (link2_x - elbow_x) + m * (object_x - elbow_x)),
    ]
}

fn weighing_args(robot: &str, poses: &[[f64; 2]], m: f64, off: [f64; 2]) -> Vec<String> {
    let mut args = vec!["estimate-mass".to_string(), "--robot".into(), robot.into()];
    for q in poses {
        let t = vertical_2r_efforts(*q, m, off);
        args.extend([
            "--q".into(),
            format!("{},{}", q[0], q[1]),
            "--tau".into(),
            format!("{},{}", t[0], t[1]),
        ]);
    }
    args
}

/// The centre of mass is fitted in joint efforts, so the arm's own geometry decides what is
/// observable, not the components its task space reports: the vertical 2R with the task space
/// [x, y] finds 2 kg at (0.05, 0.02) m, as the same arm with [x, y, rz] does; the measured
/// forces lean off vertical (the weight's moment seen as a force), which is no contact.
#[test]
fn the_centre_of_mass_is_observed_through_the_joints_not_the_task_space() {
    let dir = tempfile::tempdir().unwrap();
    let with_rz = dir.path().join("v2r-rz.yaml");
    let text = std::fs::read_to_string("robots/vertical-2r.yaml").unwrap();
    std::fs::write(&with_rz, format!("{text}task_space: [x, y, rz]\n")).unwrap();
    let poses = [[30.0, 40.0], [-20.0, 70.0], [60.0, -30.0]];
    for robot in ["vertical-2r", with_rz.to_str().unwrap()] {
        let mut args = weighing_args(robot, &poses, 2.0, [0.05, 0.02]);
        args.extend(["--com".into(), "--format".into(), "json".into()]);
        let out = run(&args.iter().map(String::as_str).collect::<Vec<_>>());
        assert_eq!((out.code, out.stderr.as_str()), (0, ""), "{robot}");
        let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
        let f = |k: &str| v[k].as_f64().unwrap();
        assert!((f("mass") - 2.0).abs() < 1e-9, "{robot}: {v}");
        assert!(
            (f("com_x") - 0.05).abs() < 1e-9 && (f("com_y") - 0.02).abs() < 1e-9,
            "{robot}: {v}"
        );
        assert!(
            v["com_z"].is_null(),
            "no joint of a planar arm feels an offset along z"
        );
    }
}

/// Where the fit is in joint efforts and J^T has no inverse (two joints, three task
/// components), each measurement shows the fitted object's wrench, vertical by construction,
/// and is judged on the efforts it leaves unexplained, not on a minimum-norm wrench's lean.
/// A measurement with a push on top of the weight is still caught.
#[test]
fn a_fit_in_joint_efforts_is_judged_on_its_efforts() {
    let dir = tempfile::tempdir().unwrap();
    let with_rz = dir.path().join("v2r-rz.yaml");
    let text = std::fs::read_to_string("robots/vertical-2r.yaml").unwrap();
    std::fs::write(&with_rz, format!("{text}task_space: [x, y, rz]\n")).unwrap();
    let robot = with_rz.to_str().unwrap();
    let mut one = weighing_args(robot, &[[30.0, 40.0]], 5.0, [0.0, 0.0]);
    one.extend(["--format".into(), "json".into()]);
    let out = run(&one.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!((out.code, out.stderr.as_str()), (0, ""));
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    assert!((v["mass"].as_f64().unwrap() - 5.0).abs() < 1e-9, "{v}");
    let c = |k: &str| v[k].as_f64().unwrap();
    assert!(c("fx").abs() < 1e-9 && c("mz").abs() < 1e-9, "{v}");
    assert!((c("fy") - 5.0 * 9.81).abs() < 1e-9, "{v}");

    let poses = [[30.0, 40.0], [-20.0, 70.0], [60.0, -30.0]];
    let mut args = weighing_args(robot, &poses, 2.0, [0.05, 0.02]);
    args.push("--com".into());
    assert_eq!(
        run(&args.iter().map(String::as_str).collect::<Vec<_>>()).stderr,
        ""
    );
    // Measurement 2 pushed: 40 N m more on the shoulder than the object explains.
    let t = vertical_2r_efforts(poses[1], 2.0, [0.05, 0.02]);
    let tau2 = args
        .iter()
        .position(|a| *a == format!("{},{}", t[0], t[1]))
        .unwrap();
    args[tau2] = format!("{},{}", t[0] + 40.0, t[1]);
    let out = run(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(
        out.stderr.contains("measurement 2: the fitted object leaves"),
        "{}",
        out.stderr
    );
}

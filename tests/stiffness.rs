//! Joint stiffness and tool compliance (6.4.3): C = J K^-1 J^T against a hand derivation on
//! the planar 2R arm, K_x = C^-1, principal stiffnesses as eigenpairs, rigid directions, and
//! the first-order deflection against the exact static equilibrium K dq = J(q0 + dq)^T (-F)
//! solved by Newton's method.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::needless_range_loop
)]

mod common;
use common::{field, json_line, run};
use statics::algo::torques::{joint_torques, Load};
use statics::model::{Frame, Workspace};
use std::path::{Path, PathBuf};

fn arm(dir: &Path, name: &str, joints: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, format!("name: {name}\nconvention: planar\njoints:\n{joints}")).unwrap();
    p
}

fn matrix(v: &serde_json::Value, key: &str) -> Vec<Vec<f64>> {
    v[key]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        })
        .collect()
}

#[test]
fn compliance_of_the_planar_2r_arm_by_hand() {
    let dir = tempfile::tempdir().unwrap();
    let (l1, l2, k1, k2) = (0.6, 0.4, 3000.0, 800.0);
    let p = arm(dir.path(), "two.yaml", &format!("  - {{type: revolute, a: {l1}, stiffness: {k1}}}\n  - {{type: revolute, a: {l2}, stiffness: {k2}}}\n"));
    let v = json_line(&format!(
        "stiffness --robot {} --q 40,70 --format json",
        p.display()
    ));
    // By hand: J = [[-l1 s1 - l2 s12, -l2 s12], [l1 c1 + l2 c12, l2 c12]], C = J K^-1 J^T.
    let (t1, t12) = (40f64.to_radians(), 110f64.to_radians());
    let j = [
        [-l1 * t1.sin() - l2 * t12.sin(), -l2 * t12.sin()],
        [l1 * t1.cos() + l2 * t12.cos(), l2 * t12.cos()],
    ];
    let c = matrix(&v, "compliance");
    for r in 0..2 {
        for s in 0..2 {
            let want = j[r][0] * j[s][0] / k1 + j[r][1] * j[s][1] / k2;
            assert!(
                (c[r][s] - want).abs() < 1e-15,
                "C[{r}][{s}] = {} vs {want}",
                c[r][s]
            );
        }
    }
    // K_x C = I, and each principal pair is an eigenpair of K_x with a unit direction.
    let k = matrix(&v, "stiffness");
    for r in 0..2 {
        for s in 0..2 {
            let prod: f64 = (0..2).map(|m| k[r][m] * c[m][s]).sum();
            assert!((prod - if r == s { 1.0 } else { 0.0 }).abs() < 1e-9, "{prod}");
        }
    }
    let principal = v["principal"].as_array().unwrap();
    let mut last = 0.0;
    for pr in principal {
        let s = pr["stiffness"].as_f64().unwrap();
        let d: Vec<f64> = pr["direction"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert!(s >= last, "ascending");
        last = s;
        assert!((d.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
        for r in 0..2 {
            let kd: f64 = (0..2).map(|m| k[r][m] * d[m]).sum();
            assert!((kd - s * d[r]).abs() < 1e-6 * s, "K d = {kd} vs {s} d");
        }
    }
}

#[test]
fn a_rigid_joint_leaves_the_tool_rigid_along_some_direction() {
    let dir = tempfile::tempdir().unwrap();
    let p = arm(
        dir.path(),
        "one-spring.yaml",
        "  - {type: revolute, a: 0.6, stiffness: 3000}\n  - {type: revolute, a: 0.4}\n",
    );
    let v = json_line(&format!(
        "stiffness --robot {} --q 40,70 --format json",
        p.display()
    ));
    assert!(v["stiffness"].is_null(), "{v}");
    assert!(
        v["principal"][1]["stiffness"].is_null(),
        "the rigid direction is infinitely stiff: {v}"
    );
    let p = arm(dir.path(), "rigid.yaml", "  - {type: revolute, a: 0.6}\n");
    let out = run(&["stiffness", "--robot", p.to_str().unwrap(), "--q", "10"]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr
            .contains("no joint has a stiffness, so the arm is rigid"),
        "{}",
        out.stderr
    );
}

#[test]
fn first_order_deflection_matches_the_exact_equilibrium() {
    let dir = tempfile::tempdir().unwrap();
    let stiff = [2000.0, 1000.0, 500.0];
    let p = arm(
        dir.path(),
        "three.yaml",
        &format!(
            "  - {{type: revolute, a: 0.5, stiffness: {}}}\n  - {{type: revolute, a: 0.4, stiffness: {}}}\n  - {{type: revolute, a: 0.3, stiffness: {}}}\n",
            stiff[0], stiff[1], stiff[2]
        ),
    );
    let robot = statics::load::resolve(p.to_str().unwrap(), &Default::default())
        .unwrap()
        .robot;
    let mut ws = Workspace::new(&robot);
    let q0 = [30f64.to_radians(), 60f64.to_radians(), -45f64.to_radians()];
    for scale in [1.0, 4.0] {
        let f = [0.0, -10.0 * scale, 2.0 * scale];
        let v = json_line(&format!(
            "stiffness --robot {} --q {},{},{} --force fy={},mz={} --rad --format json",
            p.display(),
            q0[0],
            q0[1],
            q0[2],
            f[1],
            f[2]
        ));
        // Exact: K dq = J(q0 + dq)^T (-F), F fixed in world axes; Newton's method with a
        // finite-difference Jacobian of the residual, from the classical first guess.
        let residual = |dq: &[f64], ws: &mut Workspace| -> Vec<f64> {
            let q: Vec<f64> = q0.iter().zip(dq).map(|(a, b)| a + b).collect();
            let tau = joint_torques(&robot, ws, &q, &f, Frame::World, Load::none())
                .unwrap()
                .clone();
            (0..3).map(|i| stiff[i] * dq[i] + tau[i]).collect()
        };
        let mut dq = vec![0.0; 3];
        for _ in 0..20 {
            let r = residual(&dq, &mut ws);
            let h = 1e-7;
            let mut jac = nalgebra::Matrix3::zeros();
            for c in 0..3 {
                let mut d = dq.clone();
                d[c] += h;
                let rp = residual(&d, &mut ws);
                for row in 0..3 {
                    jac[(row, c)] = (rp[row] - r[row]) / h;
                }
            }
            let step = jac.try_inverse().unwrap() * nalgebra::Vector3::from_column_slice(&r);
            for i in 0..3 {
                dq[i] -= step[i];
            }
        }
        let first: Vec<f64> = (1..=3).map(|i| field(&v, &format!("dq{i}"))).collect();
        let classical: Vec<f64> = (1..=3).map(|i| field(&v, &format!("dq{i}_classical"))).collect();
        let norm = |a: &[f64]| a.iter().map(|x| x * x).sum::<f64>().sqrt();
        let diff = |a: &[f64]| norm(&a.iter().zip(&dq).map(|(x, y)| x - y).collect::<Vec<_>>());
        // The first-order answer errs by O(|F|^2); the classical one by O(|F|^2) plus the
        // K_g term's O(|F|^2) that the first-order one has taken in, so it is worse.
        assert!(
            diff(&first) < 5e-3 * norm(&dq) * scale,
            "scale {scale}: {first:?} vs exact {dq:?}"
        );
        assert!(
            diff(&classical) > 2.0 * diff(&first),
            "scale {scale}: classical {classical:?}, first {first:?}, exact {dq:?}"
        );
    }
}

#[test]
fn a_wrench_in_tool_axes_is_the_same_load() {
    let dir = tempfile::tempdir().unwrap();
    let p = arm(
        dir.path(),
        "two.yaml",
        "  - {type: revolute, a: 0.6, stiffness: 3000}\n  - {type: revolute, a: 0.4, stiffness: 800}\n",
    );
    // The tool turns by q1 + q2 = 110 degrees: the world's (3, -10) N is, in tool axes,
    // R(-110 deg) applied to it.
    let a = 110f64.to_radians();
    let (fx, fy) = (3.0 * a.cos() + -10.0 * a.sin(), -3.0 * a.sin() + -10.0 * a.cos());
    let world = json_line(&format!(
        "stiffness --robot {} --q 40,70 --force fx=3,fy=-10 --format json",
        p.display()
    ));
    let tool = json_line(&format!(
        "stiffness --robot {} --q 40,70 --frame tool --force fx={fx},fy={fy} --format json",
        p.display()
    ));
    for k in ["dq1", "dq2"] {
        assert!(
            (field(&world, k) - field(&tool, k)).abs() < 1e-12,
            "{k}: {world} vs {tool}"
        );
    }
}

/// A task space of forces alone holds one unit: the report says m/N and N/m, and no word of
/// mixed units; with moments too it says both and warns of the mix.
#[test]
fn a_force_only_stiffness_mixes_no_units() {
    let dir = tempfile::tempdir().unwrap();
    let arm = dir.path().join("springy.yaml");
    std::fs::write(
        &arm,
        "name: springy\nconvention: planar\ngravity: [0, -9.81, 0]\ntask_space: [x, y]\njoints:\n  - {name: a, type: revolute, a: 0.5, stiffness: 100}\n  - {name: b, type: revolute, a: 0.5, stiffness: 100}\n",
    )
    .unwrap();
    let out = common::run(&["stiffness", "--robot", arm.to_str().unwrap(), "--q", "10,40"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stdout
            .lines()
            .next()
            .unwrap()
            .ends_with("(joint springs; about the tool point, world axes; m/N)"),
        "{}",
        out.stdout
    );
    assert!(
        out.stdout.contains("Stiffness K_x = C^-1 (N/m):") && !out.stdout.contains("mixes"),
        "{}",
        out.stdout
    );
    let mixed = common::run(&[
        "stiffness",
        "--robot",
        "robots/planar-3r-springs.yaml",
        "--q",
        "10,40,20",
    ]);
    assert!(mixed.stdout.contains("mixes N/m and N m/rad"), "{}", mixed.stdout);
}

/// The CSV carries the compliance matrix entry by entry and the centre of compliance under
/// named columns, the same numbers as the JSON's arrays, for a spatial and a planar arm.
#[test]
fn csv_carries_the_compliance_matrix_and_the_centre() {
    for (robot, q) in [
        ("robots/ur5-springs.yaml", "0,-90,90,-90,-90,0"),
        ("robots/planar-3r-springs.yaml", "10,20,30"),
    ] {
        let ask = |format: &str| {
            let out = common::run(&["stiffness", "--robot", robot, "--q", q, "--format", format]);
            assert_eq!(out.code, 0, "{}", out.stderr);
            out.stdout
        };
        let v: serde_json::Value = serde_json::from_str(&ask("json")).unwrap();
        let csv = ask("csv");
        let mut lines = csv.lines();
        let head: Vec<&str> = lines.next().unwrap().split(',').collect();
        let cells: Vec<f64> = lines
            .next()
            .unwrap()
            .split(',')
            .map(|c| c.parse().unwrap())
            .collect();
        let cell = |name: &str| {
            cells[head
                .iter()
                .position(|h| *h == name)
                .unwrap_or_else(|| panic!("{name}: {head:?}"))]
        };
        let rows: Vec<&str> = v["rows"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r.as_str().unwrap())
            .collect();
        for (r, row) in rows.iter().enumerate() {
            for (k, col) in rows.iter().enumerate() {
                assert_eq!(
                    cell(&format!("c_{row}_{col}")),
                    v["compliance"][r][k].as_f64().unwrap()
                );
            }
        }
        let centre = v["centre_of_compliance"].as_array().unwrap();
        for (i, axis) in ["x", "y", "z"].iter().take(centre.len()).enumerate() {
            assert_eq!(cell(&format!("centre_{axis}")), centre[i].as_f64().unwrap());
        }
    }
}

//! The polytope against a hand derivation, a brute force over joint-limit combinations
//! solved by LU, a Monte Carlo volume, the capacity kernel's radial function, and the
//! ellipsoid's containment.

use super::*;
use crate::algo::capacity::capacity;
use crate::algo::gravity::gravity_torques;
use crate::load::yaml::parse;
use nalgebra::{DVector, Vector6};

const X: Component = Component::X;
const Y: Component = Component::Y;
const Z: Component = Component::Z;

fn arm(yaml: &str) -> Robot {
    parse(yaml, "test").unwrap()
}

const TWO_R: &str = "name: two-r\nconvention: planar\ngravity: [0, -9.81, 0]\njoints:\n  \
    - {name: a, type: revolute, a: 1, tau_max: 1}\n  - {name: b, type: revolute, a: 1, tau_max: 1}\n";

/// A 2R arm at q = (0, 90 deg), unit links and limits, no gravity: J^T = [[-1, 1], [-1, 0]],
/// so tau1 = -fx + fy and tau2 = -fx; the four corners solve tau = (+-1, +-1).
#[test]
fn a_2r_arm_by_hand() {
    let robot = arm(TWO_R);
    let mut ws = Workspace::new(&robot);
    let q = [0.0, std::f64::consts::FRAC_PI_2];
    let p = force_polytope(&robot, &mut ws, &q, &[X, Y], Frame::World, Load::none()).unwrap();
    let want = [[1.0, 0.0], [1.0, 2.0], [-1.0, 0.0], [-1.0, -2.0]];
    assert_eq!(p.vertices.len(), 4);
    // Counter-clockwise from wherever it starts.
    let start = p
        .vertices
        .iter()
        .position(|v| (v[0] - 1.0).abs() < 1e-12 && v[1].abs() < 1e-12)
        .unwrap();
    for (k, w) in want.iter().enumerate() {
        let v = &p.vertices[(start + k) % 4];
        assert!(
            (v[0] - w[0]).abs() < 1e-12 && (v[1] - w[1]).abs() < 1e-12,
            "{v:?} vs {w:?}"
        );
    }
    assert!((p.measure - 4.0).abs() < 1e-12);
    assert!((p.inscribed_radius.unwrap() - 0.5_f64.sqrt()).abs() < 1e-12);
    let r = 0.5_f64.sqrt();
    let expect = [
        (0, Bound::Upper, [-r, r], r),
        (0, Bound::Lower, [r, -r], r),
        (1, Bound::Upper, [-1.0, 0.0], 1.0),
        (1, Bound::Lower, [1.0, 0.0], 1.0),
    ];
    assert_eq!(p.faces.len(), 4);
    for (f, (joint, bound, normal, offset)) in p.faces.iter().zip(expect) {
        assert_eq!((f.joint, f.bound), (joint, bound));
        assert!((f.normal[0] - normal[0]).abs() < 1e-12 && (f.normal[1] - normal[1]).abs() < 1e-12);
        assert!((f.offset - offset).abs() < 1e-12);
        // Each edge's ends lie on its line, and run counter-clockwise (next index).
        let [a, b] = f.vertices[..] else { panic!() };
        assert_eq!((a + 1) % 4, b);
        for v in [a, b] {
            let x = &p.vertices[v];
            assert!((f.normal[0] * x[0] + f.normal[1] * x[1] - f.offset).abs() < 1e-12);
        }
    }
}

/// A random spatial arm with effort limits, as YAML: `n` revolute DH joints.
fn random_arm(seed: u64, n: usize) -> Robot {
    let mut state = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut yaml = format!("name: random-{seed}\nconvention: dh\ngravity: [0, 0, -9.81]\njoints:\n");
    for i in 0..n {
        yaml += &format!(
            "  - {{name: j{i}, type: revolute, a: {:.3}, d: {:.3}, alpha: {:.1}, mass: {:.2}, com: [{:.2}, 0, 0], tau_max: {:.1}}}\n",
            0.1 + 0.5 * next(),
            0.3 * next(),
            [90.0, -90.0, 0.0, 90.0][(next() * 4.0) as usize % 4],
            0.5 + 1.5 * next(),
            -0.1 * next(),
            150.0 + 300.0 * next(),
        );
    }
    arm(&yaml)
}

fn constraints(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    comps: &[Component],
) -> (DMatrix<f64>, Vec<f64>, Vec<f64>) {
    forward_kinematics(robot, ws, q).unwrap();
    tool_jacobian(robot, ws, Frame::World);
    gravity_torques(robot, ws, 0.0);
    let js = DMatrix::from_fn(comps.len(), robot.dof(), |r, i| ws.jacobian[(comps[r].row(), i)]);
    let t: Vec<f64> = robot.joints.iter().map(|j| j.tau_max.unwrap()).collect();
    (js, ws.gravity.as_slice().to_vec(), t)
}

fn feasible(js: &DMatrix<f64>, g: &[f64], t: &[f64], f: &[f64], slack: f64) -> bool {
    (0..g.len()).all(|i| {
        let tau = g[i] + (0..f.len()).map(|r| js[(r, i)] * f[r]).sum::<f64>();
        tau.abs() <= t[i] + slack
    })
}

/// Every choice of 3 joints and of which limit each is at, solved by LU: the feasible
/// solutions are the vertices.
fn brute_force_vertices(js: &DMatrix<f64>, g: &[f64], t: &[f64]) -> Vec<Vec<f64>> {
    let n = g.len();
    let mut out: Vec<Vec<f64>> = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                for signs in 0..8 {
                    let rows = [i, j, k];
                    let a = DMatrix::from_fn(3, 3, |r, c| js[(c, rows[r])]);
                    let b = DVector::from_fn(3, |r, _| {
                        let s = if signs >> r & 1 == 1 { 1.0 } else { -1.0 };
                        s * t[rows[r]] - g[rows[r]]
                    });
                    let Some(x) = a.lu().solve(&b) else { continue };
                    let x: Vec<f64> = x.iter().copied().collect();
                    if feasible(js, g, t, &x, 1e-7)
                        && !out.iter().any(|v| (0..3).all(|m| (v[m] - x[m]).abs() < 1e-6))
                    {
                        out.push(x);
                    }
                }
            }
        }
    }
    out
}

#[test]
fn random_arms_match_a_brute_force_and_a_monte_carlo_volume() {
    for seed in 0..12 {
        let robot = random_arm(seed, 4 + (seed as usize % 4));
        let mut ws = Workspace::new(&robot);
        let q: Vec<f64> = (0..robot.dof())
            .map(|i| 0.3 + 0.7 * (i as f64 + seed as f64).sin())
            .collect();
        let comps = [X, Y, Z];
        let p = match force_polytope(&robot, &mut ws, &q, &comps, Frame::World, Load::gravity()) {
            Ok(p) => p,
            Err(e) => panic!("seed {seed}: {e}"),
        };
        let (js, g, t) = constraints(&robot, &mut ws, &q, &comps);
        let brute = brute_force_vertices(&js, &g, &t);
        assert_eq!(brute.len(), p.vertices.len(), "seed {seed}");
        for v in &brute {
            assert!(p
                .vertices
                .iter()
                .any(|w| (0..3).all(|m| (v[m] - w[m]).abs() < 1e-6 * (1.0 + v[m].abs()))));
        }
        // Euler: V - E + F = 2, each edge on two faces.
        let edges: usize = p.faces.iter().map(|f| f.vertices.len()).sum::<usize>() / 2;
        assert_eq!(p.vertices.len() + p.faces.len(), edges + 2, "seed {seed}");
        // Each face is its joint's limit: every vertex of it puts that joint at that bound.
        for f in &p.faces {
            let sign = if f.bound == Bound::Upper { 1.0 } else { -1.0 };
            for &v in &f.vertices {
                let x = &p.vertices[v];
                let tau = g[f.joint] + (0..3).map(|r| js[(r, f.joint)] * x[r]).sum::<f64>();
                assert!((tau - sign * t[f.joint]).abs() < 1e-7 * t[f.joint], "seed {seed}");
            }
        }
        // Monte Carlo over the vertices' bounding box, with a 4-sigma margin.
        let lo: Vec<f64> = (0..3)
            .map(|m| p.vertices.iter().map(|v| v[m]).fold(f64::INFINITY, f64::min))
            .collect();
        let hi: Vec<f64> = (0..3)
            .map(|m| p.vertices.iter().map(|v| v[m]).fold(f64::NEG_INFINITY, f64::max))
            .collect();
        let boxv: f64 = (0..3).map(|m| hi[m] - lo[m]).product();
        let mut state = 99u64 + seed;
        let samples = 40_000;
        let mut hits = 0;
        for _ in 0..samples {
            let f: Vec<f64> = (0..3)
                .map(|m| {
                    state = state
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    lo[m] + (hi[m] - lo[m]) * ((state >> 11) as f64 / (1u64 << 53) as f64)
                })
                .collect();
            hits += feasible(&js, &g, &t, &f, 0.0) as usize;
        }
        let frac = hits as f64 / samples as f64;
        let sigma = (frac * (1.0 - frac) / samples as f64).sqrt();
        assert!(
            (p.measure / boxv - frac).abs() < 4.0 * sigma + 1e-3,
            "seed {seed}: {} vs {}",
            p.measure / boxv,
            frac
        );
    }
}

/// Along any direction, the capacity kernel (its own loop over the joints) gives where the
/// ray leaves P: the radial function of the faces, min offset / (n . d) over faces facing d.
#[test]
fn capacity_is_the_radial_function_and_the_ellipsoid_lies_inside() {
    for seed in 0..8 {
        let robot = random_arm(100 + seed, 5 + seed as usize % 3);
        let mut ws = Workspace::new(&robot);
        let q: Vec<f64> = (0..robot.dof())
            .map(|i| 0.2 - 0.5 * (i as f64 * 1.3 + seed as f64).cos())
            .collect();
        let comps = [X, Y, Z];
        let p = force_polytope(&robot, &mut ws, &q, &comps, Frame::World, Load::gravity()).unwrap();
        let (js, g, t) = constraints(&robot, &mut ws, &q, &comps);
        for k in 0..20 {
            let a = k as f64 * 0.7 + seed as f64;
            let d = [
                a.cos() * (1.3 * a).sin(),
                a.sin() * (1.3 * a).sin(),
                (1.3 * a).cos(),
            ];
            let radial = p
                .faces
                .iter()
                .filter_map(|f| {
                    let nd: f64 = (0..3).map(|r| f.normal[r] * d[r]).sum();
                    (nd > 1e-12).then(|| f.offset / nd)
                })
                .fold(f64::INFINITY, f64::min);
            let six = Vector6::new(d[0], d[1], d[2], 0.0, 0.0, 0.0);
            let c = capacity(&robot, &mut ws, &q, &six, Frame::World, 0.0).unwrap();
            assert!(
                (c.magnitude - radial).abs() < 1e-9 * radial,
                "seed {seed}: {} vs {radial}",
                c.magnitude
            );
        }
        let e = p
            .ellipsoid
            .expect("the limit ellipsoid exists with gravity held well within the limits");
        for k in 0..200 {
            let (u, v) = (k as f64 * 0.37, k as f64 * 0.91);
            let s = [u.cos() * v.sin(), u.sin() * v.sin(), v.cos()];
            let f: Vec<f64> = (0..3)
                .map(|m| {
                    e.centre[m]
                        + e.axes
                            .iter()
                            .zip(s)
                            .map(|((semi, dir), w)| semi * w * dir[m])
                            .sum::<f64>()
                })
                .collect();
            assert!(feasible(
                &js,
                &g,
                &t,
                &f,
                1e-9 * t.iter().cloned().fold(0.0, f64::max)
            ));
        }
        // The ellipsoid touches its ball: on its surface the weighted norm is 1.
        let f: Vec<f64> = (0..3)
            .map(|m| e.centre[m] + e.axes[0].0 * e.axes[0].1[m])
            .collect();
        let norm: f64 = (0..g.len())
            .map(|i| ((g[i] + (0..3).map(|r| js[(r, i)] * f[r]).sum::<f64>()) / t[i]).powi(2))
            .sum();
        assert!((norm - 1.0).abs() < 1e-9);
    }
}

#[test]
fn the_refusals_name_what_fails() {
    let robot = arm(TWO_R);
    let mut ws = Workspace::new(&robot);
    // Stretched out along x: no joint resists fx.
    let e = force_polytope(&robot, &mut ws, &[0.0, 0.0], &[X, Y], Frame::World, Load::none()).unwrap_err();
    assert!(
        e.to_string().contains("unbounded") && e.to_string().contains("(1.0000, 0.0000)")
            || e.to_string().contains("(-1.0000, 0.0000)"),
        "{e}"
    );
    // A third link of no length: fx, fy do not load joint 3, and its link's weight needs more
    // than its tau_max.
    let three = arm("name: t\nconvention: planar\ngravity: [0, -9.81, 0]\njoints:\n  \
        - {name: a, type: revolute, a: 1, tau_max: 100}\n  - {name: b, type: revolute, a: 1, tau_max: 100}\n  \
        - {name: c, type: revolute, a: 0, mass: 2, com: [0.5, 0, 0], tau_max: 5}\n");
    let mut ws = Workspace::new(&three);
    let q = [0.0, std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2];
    let e = force_polytope(&three, &mut ws, &q, &[X, Y], Frame::World, Load::gravity()).unwrap_err();
    assert!(e.to_string().contains("empty: joint 3 (c) cannot be held"), "{e}");
    let none = crate::load::builtin::load("planar-3r").unwrap();
    let mut ws = Workspace::new(&none);
    let e = force_polytope(
        &none,
        &mut ws,
        &[0.1, 0.2, 0.3],
        &[X, Y],
        Frame::World,
        Load::none(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("has no tau_max"), "{e}");
}

/// Gravity past joint 1's limit, which fy helps: P exists but leaves out the origin.
#[test]
fn the_origin_outside_has_no_inscribed_radius() {
    let robot = arm(
        "name: heavy\nconvention: planar\ngravity: [0, -9.81, 0]\njoints:\n  \
        - {name: a, type: revolute, a: 1, mass: 3, com: [-0.5, 0, 0], tau_max: 10}\n  \
        - {name: b, type: revolute, a: 1, tau_max: 10}\n",
    );
    let mut ws = Workspace::new(&robot);
    // Out along x: joint 1 holds 3 kg at 0.5 m, 14.7 N m, past its 10.
    let q = [0.0, std::f64::consts::FRAC_PI_2];
    let p = force_polytope(&robot, &mut ws, &q, &[X, Y], Frame::World, Load::gravity()).unwrap();
    assert!(p.inscribed_radius.is_none());
    assert_eq!(
        p.overloaded
            .iter()
            .map(|o| (o.joint, o.upper, o.limit))
            .collect::<Vec<_>>(),
        vec![(0, true, 10.0)]
    );
    assert!(p.measure > 0.0);
}

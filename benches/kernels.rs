//! Per-point kernels: FK, Jacobian, G(q), torques (J^T F + G), closed-form IK and warm-started
//! numerical IK, on planar-3r, puma560 and a 7-joint arm. Run: `cargo bench --bench kernels`.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use statics::algo::fk::forward_kinematics;
use statics::algo::gravity::gravity_torques;
use statics::algo::ik::{self, IkOptions, IkWorkspace};
use statics::algo::jacobian::tool_jacobian;
use statics::algo::torques::{joint_torques, Load};
use statics::load::{builtin, yaml};
use statics::model::{Frame, Robot, Workspace};

/// A 7-joint arm with the kinematic layout of a KUKA LBR iiwa 7 (standard DH) and made-up
/// masses: a benchmark load, not a model of the real arm.
const SEVEN: &str = "name: seven
convention: dh
joints:
  - {type: revolute, d: 0.34, alpha: -90, mass: 4, com: [0, 0.03, -0.1]}
  - {type: revolute, alpha: 90, mass: 4, com: [0, 0.1, 0.03]}
  - {type: revolute, d: 0.4, alpha: 90, mass: 3, com: [0, 0.03, -0.1]}
  - {type: revolute, alpha: -90, mass: 2.7, com: [0, 0.1, 0.03]}
  - {type: revolute, d: 0.4, alpha: -90, mass: 1.7, com: [0, 0.02, -0.1]}
  - {type: revolute, alpha: 90, mass: 1.8, com: [0, 0.0, 0.0]}
  - {type: revolute, d: 0.126, mass: 0.3, com: [0, 0, -0.02]}
";

fn robots() -> Vec<Robot> {
    vec![
        builtin::load("planar-3r").unwrap(),
        builtin::load("puma560").unwrap(),
        yaml::parse(SEVEN, "seven").unwrap(),
    ]
}

fn kernels(c: &mut Criterion) {
    for robot in robots() {
        let mut ws = Workspace::new(&robot);
        let q: Vec<f64> = (0..robot.dof()).map(|i| 0.2 + 0.15 * i as f64).collect();
        let f: Vec<f64> = (0..robot.task_space.len()).map(|i| 1.0 + i as f64).collect();
        let name = robot.name.clone();
        c.bench_function(&format!("{name}/fk"), |b| {
            b.iter(|| *forward_kinematics(&robot, &mut ws, black_box(&q)).unwrap())
        });
        c.bench_function(&format!("{name}/jacobian"), |b| {
            b.iter(|| {
                forward_kinematics(&robot, &mut ws, black_box(&q)).unwrap();
                tool_jacobian(&robot, &mut ws, Frame::World);
                ws.task_jacobian[(0, 0)]
            })
        });
        c.bench_function(&format!("{name}/gravity"), |b| {
            b.iter(|| {
                forward_kinematics(&robot, &mut ws, black_box(&q)).unwrap();
                gravity_torques(&robot, &mut ws, 0.0);
                ws.gravity[0]
            })
        });
        c.bench_function(&format!("{name}/torques"), |b| {
            b.iter(|| {
                joint_torques(
                    &robot,
                    &mut ws,
                    black_box(&q),
                    black_box(&f),
                    Frame::World,
                    Load::default(),
                )
                .unwrap()[0]
            })
        });
    }
    let planar = builtin::load("planar-3r").unwrap();
    let mut ws = Workspace::new(&planar);
    let mut iws = IkWorkspace::new(&planar);
    let target = *forward_kinematics(&planar, &mut ws, &[0.4, -0.9, 0.2]).unwrap();
    let mut q = vec![0.0; 3];
    c.bench_function("planar-3r/ik_closed_form", |b| {
        b.iter(|| {
            ik::solve(
                &planar,
                &mut ws,
                &mut iws,
                black_box(&target),
                &IkOptions::default(),
                &mut q,
            )
            .unwrap()
        })
    });
    // Warm start: the seed is the solution of a pose about 1 mm and 0.5 deg away.
    let puma = builtin::load("puma560").unwrap();
    let mut ws = Workspace::new(&puma);
    let mut iws = IkWorkspace::new(&puma);
    let q0 = [0.2, 0.7, -1.2, 0.3, 0.5, -0.4];
    let target = *forward_kinematics(&puma, &mut ws, &q0).unwrap();
    let opts = IkOptions {
        strategy: ik::Strategy::Continue,
        seed: Some(q0.iter().map(|v| v + 0.005).collect()),
        tolerance: 1e-6,
        ..IkOptions::default()
    };
    let mut q = vec![0.0; 6];
    c.bench_function("puma560/ik_warm_start", |b| {
        b.iter(|| ik::solve(&puma, &mut ws, &mut iws, black_box(&target), &opts, &mut q).unwrap())
    });
    // Every solution of one pose by decomposition (limits not applied), and through the
    // library's solve_all (each solution checked by forward kinematics, limits applied).
    for name in ["ur5", "puma560"] {
        let robot = builtin::load(name).unwrap();
        let mut ws = Workspace::new(&robot);
        let target = *forward_kinematics(&robot, &mut ws, &[0.2, -0.7, 1.2, 0.3, 0.5, -0.4]).unwrap();
        let solver = ik::analytic::Analytic::from_robot(&robot).unwrap();
        let mut out = ik::analytic::Solutions::default();
        c.bench_function(&format!("{name}/ik_all_solutions"), |b| {
            b.iter(|| solver.solve(black_box(&target), &mut out))
        });
        let mut iws = IkWorkspace::new(&robot);
        c.bench_function(&format!("{name}/ik_solve_all_checked"), |b| {
            b.iter(|| {
                ik::solve_all(
                    &robot,
                    &mut ws,
                    &mut iws,
                    black_box(&target),
                    &IkOptions::default(),
                )
                .unwrap()
            })
        });
    }
}

/// The force polytope (fx, fy, fz) of the 7-joint arm with the Panda's published effort
/// limits (87 N m for joints 1-4, 12 N m for 5-7), and of a URDF given in
/// `STATICS_BENCH_URDF` (with `STATICS_BENCH_TIP`), e.g. the Panda's.
fn polytopes(c: &mut Criterion) {
    use statics::algo::polytope::force_polytope;
    use statics::model::Component;
    let limits = [87, 87, 87, 87, 12, 12, 12];
    let mut seven = String::from(SEVEN);
    for t in limits {
        // Each insertion takes its joint out of the matches: the next match is the next joint.
        let at = seven.find("{type: revolute").unwrap();
        seven.insert_str(at + 1, &format!("tau_max: {t}, "));
    }
    let mut robots = vec![yaml::parse(&seven, "seven").unwrap()];
    if let Ok(path) = std::env::var("STATICS_BENCH_URDF") {
        let choice = statics::load::ChainChoice {
            tip: std::env::var("STATICS_BENCH_TIP").ok(),
            root: None,
        };
        robots.push(statics::load::resolve(&path, &choice).unwrap().robot);
    }
    let comps = [Component::X, Component::Y, Component::Z];
    for robot in robots {
        let mut ws = Workspace::new(&robot);
        let q: Vec<f64> = (0..robot.dof()).map(|i| 0.2 + 0.15 * i as f64).collect();
        c.bench_function(&format!("{}/force_polytope", robot.name), |b| {
            b.iter(|| {
                force_polytope(
                    &robot,
                    &mut ws,
                    black_box(&q),
                    &comps,
                    Frame::World,
                    Load::default(),
                )
                .unwrap()
                .measure
            })
        });
    }
}

/// The batched kernel on 1024 configurations per iteration (divide the time by 1024 for
/// one), gravity alone and with a wrench per row, on puma560, the 7-joint arm and a URDF
/// given in `STATICS_BENCH_URDF`; one core.
fn packed(c: &mut Criterion) {
    use statics::algo::packed::{TorqueKernel, Wrenches};
    let mut robots = robots();
    robots.remove(0);
    if let Ok(path) = std::env::var("STATICS_BENCH_URDF") {
        let choice = statics::load::ChainChoice {
            tip: std::env::var("STATICS_BENCH_TIP").ok(),
            root: None,
        };
        robots.push(statics::load::resolve(&path, &choice).unwrap().robot);
    }
    const ROWS: usize = 1024;
    for robot in robots {
        let kernel = TorqueKernel::new(&robot).unwrap();
        let mut s = kernel.scratch();
        let n = robot.dof();
        let q: Vec<f64> = (0..ROWS * n).map(|i| (i as f64 * 0.618).sin() * 2.5).collect();
        let w: Vec<f64> = (0..ROWS * robot.task_space.len())
            .map(|i| (i % 7) as f64 - 3.0)
            .collect();
        let mut tau = vec![0.0; ROWS * n];
        let how = (Frame::World, Load::default());
        c.bench_function(&format!("{}/packed_gravity_x1024", robot.name), |b| {
            b.iter(|| {
                kernel
                    .torques(&mut s, black_box(&q), Wrenches::None, how, &mut tau, None)
                    .unwrap();
                tau[0]
            })
        });
        c.bench_function(&format!("{}/packed_torques_x1024", robot.name), |b| {
            b.iter(|| {
                kernel
                    .torques(&mut s, black_box(&q), Wrenches::PerRow(&w), how, &mut tau, None)
                    .unwrap();
                tau[0]
            })
        });
    }
}

criterion_group!(benches, kernels, polytopes, packed);
criterion_main!(benches);

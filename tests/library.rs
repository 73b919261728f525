//! The library as a library user sees it: every entry point refuses wrong lengths with an
//! error (never a panic), queries answer what the kernels and the textbook say, and the
//! sweep and batch engines run without the command line.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use statics::algo::capacity::{capacity, payload_capacity};
use statics::algo::ellipsoid::force_ellipsoid;
use statics::algo::ik::{self, IkWorkspace};
use statics::algo::weighing::{weigh, Measurement};
use statics::batch::{Batch, Job, OnRowError, Output};
use statics::input::range::SweepRange;
use statics::query::Measured;
use statics::report::{Format, RowFormat};
use statics::sweep::{End, OnFailure, Sweep, Swept};
use statics::{
    builtin, forward_kinematics, joint_torques, wrench_from_torques, AngleUnit, Answer, ComFit, Error,
    Evaluator, Frame, IkOptions, Inversion, Joints, Load, Query, Workspace,
};
use std::sync::atomic::AtomicBool;

fn is_dimension(r: Result<impl std::fmt::Debug, Error>, expected: usize, got: usize) {
    match r {
        Err(Error::Dimension {
            expected: e, got: g, ..
        }) => assert_eq!((e, g), (expected, got)),
        other => panic!("expected a dimension error, got {other:?}"),
    }
}

#[test]
fn every_entry_point_refuses_wrong_lengths() {
    let robot = builtin::load("vertical-2r").unwrap();
    let mut ws = Workspace::new(&robot);
    let q = [0.3, 0.4];
    let load = Load::gravity();
    // Short and long q, short tau, short wrench.
    is_dimension(forward_kinematics(&robot, &mut ws, &[0.1]), 2, 1);
    is_dimension(forward_kinematics(&robot, &mut ws, &[0.1, 0.2, 0.3]), 2, 3);
    is_dimension(
        joint_torques(&robot, &mut ws, &[0.1], &[0.0, 0.0], Frame::World, load),
        2,
        1,
    );
    is_dimension(
        joint_torques(&robot, &mut ws, &q, &[1.0], Frame::World, load),
        2,
        1,
    );
    is_dimension(
        joint_torques(&robot, &mut ws, &q, &[1.0, 2.0, 3.0], Frame::World, load),
        2,
        3,
    );
    is_dimension(
        wrench_from_torques(&robot, &mut ws, &q, &[1.0], Frame::World, load, Inversion::Exact),
        2,
        1,
    );
    is_dimension(
        wrench_from_torques(
            &robot,
            &mut ws,
            &[0.1],
            &[1.0, 2.0],
            Frame::World,
            load,
            Inversion::Exact,
        ),
        2,
        1,
    );
    let short = [Measurement {
        q: vec![0.1, 0.2],
        tau: vec![1.0],
    }];
    is_dimension(
        weigh(&robot, &mut ws, &short, ComFit::AtTool, Inversion::Exact),
        2,
        1,
    );
    is_dimension(force_ellipsoid(&robot, &mut ws, &[0.1], Frame::World), 2, 1);
    let up = nalgebra::Vector6::new(0.0, 1.0, 0.0, 0.0, 0.0, 0.0);
    let planar_pr = builtin::load("planar-pr").unwrap();
    let mut pws = Workspace::new(&planar_pr);
    is_dimension(
        capacity(&planar_pr, &mut pws, &[0.1], &up, Frame::World, 0.0),
        2,
        1,
    );
    is_dimension(payload_capacity(&planar_pr, &mut pws, &[0.1, 0.2, 0.3]), 2, 3);
    let mut iws = IkWorkspace::new(&robot);
    let target = nalgebra::Isometry3::translation(1.0, 0.5, 0.0);
    is_dimension(
        ik::solve(
            &robot,
            &mut ws,
            &mut iws,
            &target,
            &IkOptions::default(),
            &mut [0.0],
        ),
        2,
        1,
    );
    let seeded = IkOptions {
        seed: Some(vec![0.0]),
        ..IkOptions::default()
    };
    is_dimension(ik::solve_all(&robot, &mut ws, &mut iws, &target, &seeded), 2, 1);
    is_dimension(Joints::given(&robot, vec![1.0], AngleUnit::Degrees), 2, 1);
    // The evaluator checks what queries carry.
    let mut eval = Evaluator::new(&robot);
    let joints = Joints::Values {
        internal: vec![0.1],
        shown: vec![0.1],
    };
    is_dimension(eval.answer(&Query::torques(joints, vec![0.0, 0.0])), 2, 1);
    let good = Joints::radians(&robot, q.to_vec()).unwrap();
    is_dimension(eval.answer(&Query::torques(good.clone(), vec![0.0])), 2, 1);
    is_dimension(
        eval.answer(&Query::wrench(good.clone(), vec![1.0, 2.0, 3.0])),
        2,
        3,
    );
    is_dimension(
        eval.answer(&Query::mass(vec![Measured {
            joints: good,
            tau: vec![1.0],
        }])),
        2,
        1,
    );
    is_dimension(eval.torques(&q, &[1.0], Frame::World, load), 2, 1);
}

/// Example B by hand (REFERENCE section 4): G(q) closed form and F from the rounded torques.
#[test]
fn queries_answer_example_b() {
    let robot = builtin::load("vertical-2r").unwrap();
    let mut eval = Evaluator::new(&robot);
    let at = Joints::given(&robot, vec![60.0, -90.0], AngleUnit::Degrees).unwrap();
    let Answer::Torques(t) = eval.answer(&Query::torques(at.clone(), vec![0.0, 0.0])).unwrap() else {
        panic!("not torques")
    };
    let (t1, t12) = (60f64.to_radians(), (-30f64).to_radians());
    let g1 = (50.0 + 50.0) * 9.81 * 0.8 * t1.cos() + 25.0 * 9.81 * 0.8 * t12.cos();
    let g2 = 25.0 * 9.81 * 0.8 * t12.cos();
    assert!((t.tau[0] - g1).abs() < 1e-9 && (t.tau[1] - g2).abs() < 1e-9);
    assert_eq!(
        t.at.shown,
        vec![60.0, -90.0],
        "the caller's numbers are kept as given"
    );
    let Answer::Wrench(w) = eval.answer(&Query::wrench(at, vec![616.0, 204.0])).unwrap() else {
        panic!("not a wrench")
    };
    // F = J^-T (tau - G) by the closed-form inverse of the reference.
    let (s1, c1, s12, c12, s2) = (
        t1.sin(),
        t1.cos(),
        t12.sin(),
        t12.cos(),
        (-90f64).to_radians().sin(),
    );
    let (b1, b2) = (616.0 - g1, 204.0 - g2);
    let det = 0.8 * 0.8 * s2;
    let fx = (0.8 * c12 * b1 + (-0.8 * c1 - 0.8 * c12) * b2) / det;
    let fy = (0.8 * s12 * b1 + (-0.8 * s1 - 0.8 * s12) * b2) / det;
    assert!((w.solution.x[0] - fx).abs() < 1e-9 && (w.solution.x[1] - fy).abs() < 1e-9);
    assert!((fy - 49.1490).abs() < 1e-4);
}

/// A planar 3R written as standard DH (alpha = d = 0) with an in-plane task space is the
/// same arm as the `planar` convention's: it takes poses with phi, solved in closed form.
#[test]
fn dh_described_planar_arm_takes_planar_poses() {
    let text = "name: dh-3r\nconvention: dh\ntask_space: [x, y, rz]\njoints:\n  - {type: revolute, a: 0.5}\n  - {type: revolute, a: 0.5}\n  - {type: revolute, a: 0.1}\n";
    let robot = statics::load::yaml::parse(text, "dh-3r").unwrap();
    assert!(robot.planar);
    let template = statics::input::pose::PoseTemplate::parse(
        &robot,
        Some("x=0.6,y=0,phi=-90"),
        None,
        AngleUnit::Degrees,
    )
    .unwrap();
    let mut eval = Evaluator::new(&robot);
    assert!(eval.closed_form());
    let joints = Joints::pose(template.target(None), IkOptions::default(), AngleUnit::Degrees);
    let at = eval.resolve(&joints).unwrap();
    // Example A's elbow-up solution.
    for (got, want) in at.shown.iter().zip([61.9974, -105.0701, -46.9273]) {
        assert!((got - want).abs() < 1e-4, "{got} vs {want}");
    }
}

/// Figure 6.2 from the library's sweep engine: tau1 = 10 px and tau3 = 1 N m at every point.
#[test]
fn sweep_engine_runs_without_the_command_line() {
    let robot = builtin::load("planar-3r").unwrap();
    let template = statics::input::pose::PoseTemplate::parse(
        &robot,
        Some("y=0,phi=0"),
        Some(statics::input::pose::PoseComp::X),
        AngleUnit::Degrees,
    )
    .unwrap();
    let sweep = Sweep {
        robot: &robot,
        range: SweepRange::parse("x=0.2:1.1:0.1", None).unwrap(),
        swept: Swept::Pose {
            comp: statics::input::pose::PoseComp::X,
            template,
            ik: IkOptions::default(),
        },
        wrench: vec![0.0, 10.0, 0.0],
        frame: Frame::World,
        load: Load::gravity(),
        unit: AngleUnit::Degrees,
        capacity: None,
        polytope: None,
        on_failure: OnFailure::Skip,
    };
    let format = RowFormat::new(Format::Csv, sweep.columns(), 4);
    let mut text = Vec::new();
    let summary = sweep
        .run(&format, 0, &AtomicBool::new(false), |b| {
            text.extend_from_slice(&b.bytes);
            Ok(())
        })
        .unwrap();
    assert_eq!(summary.end, End::Complete);
    assert_eq!(summary.tally.written, 10);
    for line in String::from_utf8(text).unwrap().lines() {
        let v: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        assert!((v[4] - 10.0 * v[0]).abs() < 1e-9, "tau1 = 10 px: {line}");
        assert!((v[6] - 1.0).abs() < 1e-9, "tau3 = 1: {line}");
    }
    // A raised stop flag ends the run at once, without rows.
    let stop = AtomicBool::new(true);
    let summary = sweep.run(&format, 0, &stop, |_| Ok(())).unwrap();
    assert_eq!(summary.end, End::Interrupted);
    assert_eq!(summary.tally.written, 0);
}

/// The batch engine reads CSV rows and writes one answer per row, bad rows included.
#[test]
fn batch_engine_answers_rows() {
    let robot = builtin::load("vertical-2r").unwrap();
    let batch = Batch {
        robot: &robot,
        job: Job::Mass {
            tau: None,
            inversion: Inversion::Exact,
        },
        unit: AngleUnit::Degrees,
        ik: IkOptions::default(),
        fixed: None,
        at: None,
        on_error: OnRowError::Continue,
        delimiter: b',',
        explain: |e| e.to_string(),
    };
    let input = "id,q1,q2,tau1,tau2\na,60,-90,615.9170,203.8970\nb,90,0,1,1\n";
    let mut out = Vec::new();
    let mut bad = Vec::new();
    let summary = batch
        .run(
            input.as_bytes(),
            "log",
            Output {
                writer: &mut out,
                name: "memory",
                format: Format::Csv,
                flush_each_row: false,
            },
            &mut |m| bad.push(m.to_string()),
        )
        .unwrap();
    assert_eq!((summary.total, summary.failed), (2, 1));
    let text = String::from_utf8(out).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "id,q1,q2,tau1,tau2,mass,fx,fy,cond,error");
    let mass: f64 = lines[1].split(',').nth(5).unwrap().parse().unwrap();
    assert!((mass - 5.0).abs() < 1e-4, "{mass}");
    assert!(
        lines[2].starts_with("b,90,0,1,1,,,,,line 3: the mass is not identified"),
        "{}",
        lines[2]
    );
    assert!(bad[0].starts_with("log:3: "), "{bad:?}");
}

/// A raised cancel flag ends a numerical search between starts, with its own error.
#[test]
fn a_cancelled_search_says_so() {
    static RAISED: AtomicBool = AtomicBool::new(true);
    let robot = statics::builtin::load("stanford").unwrap();
    let mut ws = Workspace::new(&robot);
    let mut iws = IkWorkspace::new(&robot);
    let target = nalgebra::Isometry3::translation(5.0, 0.0, 0.0);
    let opts = statics::IkOptions {
        cancel: Some(&RAISED),
        ..Default::default()
    };
    let mut q = vec![0.0; 6];
    let e = ik::solve(&robot, &mut ws, &mut iws, &target, &opts, &mut q).unwrap_err();
    assert!(matches!(e, Error::Cancelled), "{e}");
}

/// The sweep and batch engines may be called from inside a rayon pool (a caller's own
/// parallel loop), even one of a single thread: they must not wait on work that only the
/// waiting thread could run.
#[test]
fn engines_run_inside_a_one_thread_pool() {
    let robot = builtin::load("vertical-2r").unwrap();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    let robot_for_pool = robot.clone();
    std::thread::spawn(move || {
        let robot = robot_for_pool;
        let rows = pool.install(|| {
            let sweep = Sweep {
                robot: &robot,
                range: SweepRange::parse("q2=0:90", Some(50_000)).unwrap(),
                swept: Swept::joint(&robot, 1, vec![0.0, 0.0], AngleUnit::Degrees).unwrap(),
                wrench: vec![0.0, 0.0],
                frame: Frame::World,
                load: Load::gravity(),
                unit: AngleUnit::Degrees,
                capacity: None,
                polytope: None,
                on_failure: OnFailure::Skip,
            };
            let format = RowFormat::new(Format::Csv, sweep.columns(), 4);
            let summary = sweep
                .run(&format, 0, &AtomicBool::new(false), |_| Ok(()))
                .unwrap();
            let batch = Batch {
                robot: &robot,
                job: Job::Torques {
                    force: vec![0.0, 0.0],
                    frame: Frame::World,
                    load: Load::gravity(),
                    currents: false,
                },
                unit: AngleUnit::Degrees,
                ik: IkOptions::default(),
                fixed: None,
                at: None,
                on_error: OnRowError::Continue,
                delimiter: b',',
                explain: |e| e.to_string(),
            };
            let input: String = std::iter::once("q1,q2\n".to_string())
                .chain((0..5000).map(|k| format!("{k},1\n")))
                .collect();
            let out = Output {
                writer: Vec::new(),
                name: "memory",
                format: Format::Csv,
                flush_each_row: false,
            };
            let batched = batch
                .run(std::io::Cursor::new(input.into_bytes()), "rows", out, &mut |_| {})
                .unwrap();
            (summary.tally.written, batched.total)
        });
        let _ = tx.send(rows);
    });
    let rows = rx
        .recv_timeout(std::time::Duration::from_secs(60))
        .expect("the engines finished inside a one-thread pool");
    assert_eq!(rows, (50_000, 5000));
}

//! A sweep's points never touch the heap, on the closed-form path and through the general
//! evaluator. A sweep runs on every core, so its allocations are counted for the whole
//! process: hence a test binary of its own, with one test.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "common/counting.rs"]
mod counting;

use counting::allocations_in_process;
use statics::algo::ik::IkOptions;
use statics::algo::torques::Load;
use statics::input::pose::{PoseComp, PoseTemplate};
use statics::input::range::SweepRange;
use statics::load::builtin;
use statics::model::{Frame, Robot};
use statics::report::{Format, RowFormat};
use statics::sweep::{OnFailure, Sweep, Swept};
use statics::AngleUnit;
use std::sync::atomic::AtomicBool;

/// The figure 6.2 sweep (the closed-form path) or a puma560 joint sweep (the general
/// evaluator) of `points` points.
fn sweep(robot: &Robot, points: u64) -> Sweep<'_> {
    let (range, swept, wrench) = if robot.dof() == 3 {
        let template =
            PoseTemplate::parse(robot, Some("y=0,phi=0"), Some(PoseComp::X), AngleUnit::Degrees).unwrap();
        let ik = IkOptions::default();
        let swept = Swept::Pose {
            comp: PoseComp::X,
            template,
            ik,
        };
        ("x=0.2:1.1", swept, vec![0.0, 10.0, 0.0])
    } else {
        let values = vec![10.0, 0.0, -90.0, 20.0, 30.0, 40.0];
        let swept = Swept::joint(robot, 1, values, AngleUnit::Degrees).unwrap();
        ("q2=-45:225", swept, vec![5.0, 0.0, -20.0, 0.0, 0.0, 0.0])
    };
    Sweep {
        robot,
        range: SweepRange::parse(range, Some(points)).unwrap(),
        swept,
        wrench,
        frame: Frame::World,
        load: Load::gravity(),
        unit: AngleUnit::Degrees,
        capacity: None,
        polytope: None,
        on_failure: OnFailure::Skip,
    }
}

/// Allocations of a whole run of `sweep`.
fn run(sweep: &Sweep) -> usize {
    let format = RowFormat::new(Format::Csv, sweep.columns(), 4);
    allocations_in_process(|| {
        let summary = sweep
            .run(&format, 0, &AtomicBool::new(false), |_| Ok(()))
            .unwrap();
        assert_eq!(summary.tally.written, sweep.range.count);
    })
}

/// A sweep allocates per chunk (its tally, its message, its row buffer while it grows),
/// never per point: 30,000 more points in 3 more chunks of 8,192 cost a few dozen
/// allocations per chunk at most, not one per point.
#[test]
fn sweep_points_do_not_allocate() {
    for name in ["planar-3r", "puma560"] {
        let robot = builtin::load(name).unwrap();
        let (few, many) = (run(&sweep(&robot, 10_000)), run(&sweep(&robot, 40_000)));
        assert!(
            many.saturating_sub(few) < 50 * 5,
            "{name}: {few} allocations for 10,000 points, {many} for 40,000"
        );
    }
}

//! Per-point evaluation never touches the heap: a counting allocator watches joint
//! torques (FK + Jacobian + G + J^T F) and a warm-started numerical IK solve.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "common/counting.rs"]
mod counting;

use counting::allocations;
use statics::algo::fk::forward_kinematics;
use statics::algo::ik::{self, IkOptions, IkWorkspace};
use statics::algo::torques::{joint_torques, Load};
use statics::load::builtin;
use statics::model::{Frame, Workspace};

#[test]
fn the_counter_sees_allocations() {
    assert!(
        allocations(|| {
            std::hint::black_box(vec![1u8; 8]);
        }) >= 1
    );
}

#[test]
fn torques_do_not_allocate() {
    for name in builtin::NAMES {
        let robot = builtin::load(name).unwrap();
        let mut ws = Workspace::new(&robot);
        let q = vec![0.3; robot.dof()];
        let f = vec![1.0; robot.task_space.len()];
        let load = Load {
            gravity: statics::Gravity::On,
            payload: 1.5,
            payload_com: [0.0; 3],
        };
        let n = allocations(|| {
            for frame in [Frame::World, Frame::Tool] {
                for _ in 0..100 {
                    std::hint::black_box(joint_torques(&robot, &mut ws, &q, &f, frame, load).unwrap());
                }
            }
        });
        assert_eq!(n, 0, "{name}: {n} allocations");
    }
}

#[test]
fn warm_started_ik_does_not_allocate() {
    let robot = builtin::load("puma560").unwrap();
    let mut ws = Workspace::new(&robot);
    let mut iws = IkWorkspace::new(&robot);
    let q0 = [0.2, 0.7, -1.2, 0.3, 0.5, -0.4];
    let target = *forward_kinematics(&robot, &mut ws, &q0).unwrap();
    let opts = IkOptions {
        strategy: ik::Strategy::Continue,
        seed: Some(q0.iter().map(|v| v + 0.01).collect()),
        ..IkOptions::default()
    };
    let mut q = vec![0.0; 6];
    let n = allocations(|| {
        ik::solve(&robot, &mut ws, &mut iws, &target, &opts, &mut q).unwrap();
    });
    assert_eq!(n, 0, "{n} allocations");
    let planar = builtin::load("planar-3r").unwrap();
    let mut pws = Workspace::new(&planar);
    let mut piws = IkWorkspace::new(&planar);
    let t = *forward_kinematics(&planar, &mut pws, &[0.4, -0.9, 0.2]).unwrap();
    let mut pq = vec![0.0; 3];
    let n = allocations(|| {
        ik::solve(&planar, &mut pws, &mut piws, &t, &IkOptions::default(), &mut pq).unwrap();
    });
    assert_eq!(n, 0, "closed form: {n} allocations");
}

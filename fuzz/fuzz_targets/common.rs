// Shared by the fuzz targets: whatever a loader accepts must also survive every query.
use statics::algo::{ellipsoid, ik, torques as st};
use statics::model::{Frame, Robot, Workspace};
use statics::Inversion;

pub fn exercise(robot: &Robot) {
    let mut ws = Workspace::new(robot);
    let n = robot.dof();
    let q: Vec<f64> = (0..n).map(|i| 0.3 * i as f64 - 0.5).collect();
    let f = vec![1.0; robot.task_space.len()];
    for frame in [Frame::World, Frame::Tool] {
        let Ok(tau) = st::joint_torques(robot, &mut ws, &q, &f, frame, st::Load::default()).cloned() else {
            return;
        };
        for inversion in [Inversion::Exact, Inversion::PseudoInverse] {
            let _ = st::wrench_from_torques(robot, &mut ws, &q, tau.as_slice(), frame, st::Load::default(), inversion);
        }
    }
    let _ = ellipsoid::force_ellipsoid(robot, &mut ws, &q, Frame::World);
    let Ok(target) = statics::algo::fk::forward_kinematics(robot, &mut ws, &q).copied() else {
        return;
    };
    let mut iws = ik::IkWorkspace::new(robot);
    let opts = ik::IkOptions {
        restarts: 2,
        max_iterations: 20,
        ..ik::IkOptions::default()
    };
    let mut out = vec![0.0; n];
    let _ = ik::solve(robot, &mut ws, &mut iws, &target, &opts, &mut out);
}

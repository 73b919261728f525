//! Poses as quaternions: the same tool pose as roll, pitch, yaw gives the same answer on
//! the command line and in batch columns (the quaternion built here from the angles by
//! hand, Rz(yaw) Ry(pitch) Rx(roll)); a quaternion that is not one, mixed with angles, or
//! on an arm without a full orientation is refused.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;
use common::run;

/// The quaternion (w, x, y, z) of Rz(yaw) Ry(pitch) Rx(roll), angles in degrees.
fn quaternion(roll: f64, pitch: f64, yaw: f64) -> [f64; 4] {
    let (r, p, y) = (
        roll.to_radians() / 2.0,
        pitch.to_radians() / 2.0,
        yaw.to_radians() / 2.0,
    );
    let (cr, sr, cp, sp, cy, sy) = (r.cos(), r.sin(), p.cos(), p.sin(), y.cos(), y.sin());
    [
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ]
}

fn numbers(csv: &str) -> Vec<f64> {
    csv.lines()
        .nth(1)
        .unwrap()
        .split(',')
        .filter_map(|c| c.parse().ok())
        .collect()
}

#[test]
fn a_quaternion_pose_is_the_same_pose_as_its_angles() {
    let (roll, pitch, yaw) = (20.0, 70.0, -35.0);
    let [w, x, y, z] = quaternion(roll, pitch, yaw);
    let by_angles = run(&[
        "torques",
        "--robot",
        "puma560",
        "--pose",
        &format!("x=0.4,y=0.1,z=0.3,roll={roll},pitch={pitch},yaw={yaw}"),
        "--force",
        "fz=-10",
        "--format",
        "csv",
    ]);
    let by_quaternion = run(&[
        "torques",
        "--robot",
        "puma560",
        "--pose",
        &format!("x=0.4,y=0.1,z=0.3,qw={w},qx={x},qy={y},qz={z}"),
        "--force",
        "fz=-10",
        "--format",
        "csv",
    ]);
    assert_eq!(by_angles.code, 0, "{}", by_angles.stderr);
    assert_eq!(by_quaternion.code, 0, "{}", by_quaternion.stderr);
    for (a, b) in numbers(&by_angles.stdout)
        .iter()
        .zip(numbers(&by_quaternion.stdout))
    {
        assert!((a - b).abs() < 1e-9 * (1.0 + a.abs()), "{a} vs {b}");
    }
    // The same in batch columns; the quaternion's sign does not matter.
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("poses.csv");
    std::fs::write(
        &input,
        format!("x,y,z,qw,qx,qy,qz\n0.4,0.1,0.3,{},{},{},{}\n", -w, -x, -y, -z),
    )
    .unwrap();
    let batch = run(&[
        "torques",
        "--robot",
        "puma560",
        "--input",
        input.to_str().unwrap(),
        "--force",
        "fz=-10",
    ]);
    assert_eq!(batch.code, 0, "{}", batch.stderr);
    let head: Vec<&str> = batch.stdout.lines().next().unwrap().split(',').collect();
    let row: Vec<&str> = batch.stdout.lines().nth(1).unwrap().split(',').collect();
    let tau = |cells: &[&str], names: &[&str], k: usize| -> f64 {
        cells[names.iter().position(|n| *n == format!("tau{k}")).unwrap()]
            .parse()
            .unwrap()
    };
    let single_head: Vec<&str> = by_angles.stdout.lines().next().unwrap().split(',').collect();
    let single: Vec<&str> = by_angles.stdout.lines().nth(1).unwrap().split(',').collect();
    for k in 1..=6 {
        let (a, b) = (tau(&single, &single_head, k), tau(&row, &head, k));
        assert!((a - b).abs() < 1e-9 * (1.0 + a.abs()), "tau{k}: {a} vs {b}");
    }
}

#[test]
fn quaternions_that_cannot_be_are_refused() {
    let pose = |p: &str| run(&["torques", "--robot", "puma560", "--pose", p]);
    let out = pose("x=0.4,y=0.1,z=0.3,qw=0.8,qx=0,qy=0.7,qz=0");
    assert!(
        out.code == 1 && out.stderr.contains("has norm 1.063015, not 1"),
        "{}",
        out.stderr
    );
    let out = pose("x=0.4,y=0.1,z=0.3,qw=1,qx=0,qy=0,qz=0,yaw=10");
    assert!(
        out.code == 1 && out.stderr.contains("'yaw' beside a quaternion"),
        "{}",
        out.stderr
    );
    let out = pose("x=0.4,y=0.1,z=0.3,qw=1,qx=0,qy=0");
    assert!(
        out.code == 1 && out.stderr.contains("needs all of qw, qx, qy, qz"),
        "{}",
        out.stderr
    );
    let out = run(&[
        "torques",
        "--robot",
        "planar-3r",
        "--pose",
        "x=0.4,y=0.1,qw=1,qx=0,qy=0,qz=0",
    ]);
    assert!(
        out.code == 1 && out.stderr.contains("takes no orientation as a quaternion"),
        "{}",
        out.stderr
    );
}

//! The weighing's unit tests: the textbook's example, round trips, and the torque-space and
//! centre-of-mass fits against hand derivations and synthetic logs.

use super::*;
use crate::algo::torques::joint_torques;
use crate::load::builtin;

fn deg(v: &[f64]) -> Vec<f64> {
    v.iter().map(|d| d.to_radians()).collect()
}

fn one(q: &[f64], tau: &[f64]) -> Vec<Measurement> {
    vec![Measurement {
        q: deg(q),
        tau: tau.to_vec(),
    }]
}

/// Example B: from the rounded torques the exact answer is 5.0101 kg, from the torques
/// of exactly 5 kg it is 5 kg.
#[test]
fn example_b_weighs_the_object() {
    let robot = builtin::load("vertical-2r").unwrap();
    let mut ws = Workspace::new(&robot);
    let w = weigh(
        &robot,
        &mut ws,
        &one(&[60.0, -90.0], &[616.0, 204.0]),
        ComFit::AtTool,
        Inversion::Exact,
    )
    .unwrap();
    assert!((w.measurements[0].wrench.x[0] - 0.0860).abs() < 1e-4);
    assert!((w.measurements[0].wrench.x[1] - 49.1490).abs() < 1e-4);
    assert!((w.mass - 5.0101).abs() < 1e-4);
    let w = weigh(
        &robot,
        &mut ws,
        &one(&[60.0, -90.0], &[615.9170, 203.8970]),
        ComFit::AtTool,
        Inversion::Exact,
    )
    .unwrap();
    assert!((w.mass - 5.0).abs() < 1e-4);
}

/// A payload of m kg must read back as m kg: `--payload` and the weighing agree.
#[test]
fn payload_round_trips() {
    let robot = builtin::load("vertical-2r").unwrap();
    let mut ws = Workspace::new(&robot);
    let q = deg(&[25.0, 70.0]);
    let load = Load {
        gravity: crate::algo::torques::Gravity::On,
        payload: 3.25,
        payload_com: [0.0; 3],
    };
    let tau = joint_torques(&robot, &mut ws, &q, &[0.0, 0.0], Frame::World, load)
        .unwrap()
        .clone();
    let m = vec![Measurement {
        q,
        tau: tau.as_slice().to_vec(),
    }];
    let w = weigh(&robot, &mut ws, &m, ComFit::AtTool, Inversion::Exact).unwrap();
    assert!((w.mass - 3.25).abs() < 1e-9);
    assert!(w.measurements[0].angle_off_gravity.unwrap() < 1e-9);
}

/// A small deterministic disturbance, for "measured" efforts.
fn noise(k: usize) -> f64 {
    // A fixed sequence in [-1, 1] (Weyl's equidistribution), not random but unstructured.
    ((k as f64 * 0.618_033_988_749_895).fract() - 0.5) * 2.0
}

/// Efforts of the PUMA 560 holding `mass` kg whose centre of mass sits at `r_tool` (tool
/// axes) from the tool point, at six orientations: the weight -m g at the offset point
/// is a force and its moment about the tool point. `sigma` scales the disturbance.
fn offset_object(mass: f64, r_tool: Vector3<f64>, sigma: f64) -> (Robot, Vec<Measurement>) {
    let robot = builtin::load("puma560").unwrap();
    let mut ws = Workspace::new(&robot);
    let poses = [
        [0.0, 40.0, -80.0, 10.0, 30.0, 0.0],
        [20.0, 30.0, -60.0, -40.0, 60.0, 30.0],
        [-30.0, 50.0, -100.0, 70.0, -40.0, 80.0],
        [45.0, 20.0, -120.0, 0.0, 90.0, -60.0],
        [-60.0, 60.0, -50.0, -90.0, 20.0, 120.0],
        [10.0, 10.0, -140.0, 30.0, -70.0, 10.0],
    ];
    let mut ms = Vec::new();
    for (k, p) in poses.iter().enumerate() {
        let q = deg(p);
        crate::algo::fk::forward_kinematics(&robot, &mut ws, &q).unwrap();
        let force = -robot.gravity * mass;
        let moment = (ws.tool.rotation * r_tool).cross(&force);
        let f = [force.x, force.y, force.z, moment.x, moment.y, moment.z];
        let tau = joint_torques(&robot, &mut ws, &q, &f, Frame::World, Load::default()).unwrap();
        let tau = tau
            .iter()
            .enumerate()
            .map(|(i, t)| t + sigma * noise(6 * k + i))
            .collect();
        ms.push(Measurement { q, tau });
    }
    (robot, ms)
}

/// A 1.7 kg object 8 cm off the tool point: the point-mass fit is biased, the test of a
/// centre of mass says so and its fit gives the mass back; at the tool point, with the
/// same disturbance, nothing is reported.
#[test]
fn an_offset_centre_of_mass_is_noticed() {
    let r = Vector3::new(0.0, 0.08, 0.0);
    for sigma in [0.0, 0.01] {
        let (robot, ms) = offset_object(1.7, r, sigma);
        let mut ws = Workspace::new(&robot);
        let w = weigh(&robot, &mut ws, &ms, ComFit::AtTool, Inversion::Exact).unwrap();
        let e = w.offset.as_ref().expect("an offset is reported");
        assert!(e.p_value < OFFSET_TEST_LEVEL, "{}", e.p_value);
        assert!(
            (e.mass_with_com - 1.7).abs() < 10.0 * sigma + 1e-9,
            "{}",
            e.mass_with_com
        );
        let with = weigh(&robot, &mut ws, &ms, ComFit::Estimate, Inversion::Exact).unwrap();
        assert!((with.mass - e.mass_with_com).abs() < 1e-12);
        assert!(with.offset.is_none());
    }
    for sigma in [0.0, 0.01] {
        let (robot, ms) = offset_object(1.7, Vector3::zeros(), sigma);
        let mut ws = Workspace::new(&robot);
        let w = weigh(&robot, &mut ws, &ms, ComFit::AtTool, Inversion::Exact).unwrap();
        assert!(w.offset.is_none(), "sigma {sigma}: {:?}", w.offset);
        assert!((w.mass - 1.7).abs() < 10.0 * sigma + 1e-9, "{}", w.mass);
    }
}

/// Vertical 2R at full stretch (q = 0): J^T = [[0, 1.6], [0, 0.8]] has no inverse, yet
/// the weight loads both joints: m = (1.6 e1 + 0.8 e2) / (g (1.6^2 + 0.8^2)) with
/// e = tau - G, G = ((m1/2 + m2) g l1 + (m2/2) g l2, (m2/2) g l2) by hand.
#[test]
fn one_measurement_without_an_inverse_fits_in_torque_space() {
    let robot = builtin::load("vertical-2r").unwrap();
    let mut ws = Workspace::new(&robot);
    let g = 9.81;
    let gravity = [(50.0 + 50.0) * g * 0.8 + 25.0 * g * 0.8, 25.0 * g * 0.8];
    let tau = [1000.0, 300.0];
    let e = [tau[0] - gravity[0], tau[1] - gravity[1]];
    let want = (1.6 * e[0] + 0.8 * e[1]) / (g * (1.6 * 1.6 + 0.8 * 0.8));
    let once = one(&[0.0, 0.0], &tau);
    let w = weigh(&robot, &mut ws, &once, ComFit::AtTool, Inversion::Exact).unwrap();
    assert_eq!(w.space, FitSpace::Torque);
    assert!((w.mass - want).abs() < 1e-12, "{} vs {want}", w.mass);
    assert!(w.mass_std_error.is_some() && w.residual_std_error.is_some());
    // The fitted wrench is the object's weight.
    let f = &w.measurements[0].wrench.x;
    assert!(f[0].abs() < 1e-12 && (f[1] - want * g).abs() < 1e-9, "{f}");
    let twice = [once[0].clone(), once[0].clone()];
    let w2 = weigh(&robot, &mut ws, &twice, ComFit::AtTool, Inversion::Exact).unwrap();
    assert!((w2.mass - w.mass).abs() < 1e-12);
    // Where J^T has an inverse, one measurement keeps the textbook's method.
    let textbook = one(&[60.0, -90.0], &[616.0, 204.0]);
    let w = weigh(&robot, &mut ws, &textbook, ComFit::AtTool, Inversion::Exact).unwrap();
    assert_eq!(w.space, FitSpace::Wrench);
}

#[test]
fn horizontal_arm_cannot_weigh() {
    let robot = builtin::load("planar-3r").unwrap();
    let mut ws = Workspace::new(&robot);
    let e = weigh(
        &robot,
        &mut ws,
        &one(&[10.0, 20.0, 30.0], &[1.0, 1.0, 1.0]),
        ComFit::AtTool,
        Inversion::Exact,
    );
    assert!(e.is_err_and(|e| e.to_string().contains("not observable")));
}

/// An object whose centre of mass sits off the tool point, held by a 6-joint arm in
/// several orientations: mass and offset come back.
#[test]
fn centre_of_mass_offset_is_recovered() {
    let robot = builtin::load("puma560").unwrap();
    let mut ws = Workspace::new(&robot);
    let (mass, r_tool) = (2.0, Vector3::new(0.03, -0.02, 0.08));
    let poses = [
        [0.0, 40.0, -80.0, 10.0, 30.0, 0.0],
        [20.0, 30.0, -60.0, -40.0, 60.0, 30.0],
        [-30.0, 50.0, -100.0, 70.0, -40.0, 80.0],
    ];
    let mut ms = Vec::new();
    for p in poses {
        let q = deg(&p);
        crate::algo::fk::forward_kinematics(&robot, &mut ws, &q).unwrap();
        // Weight -m g at the offset point: a force, and its moment about the tool point.
        let r_world = ws.tool.rotation * r_tool;
        let force = -robot.gravity * mass;
        let moment = r_world.cross(&force);
        let f = [force.x, force.y, force.z, moment.x, moment.y, moment.z];
        let tau = joint_torques(&robot, &mut ws, &q, &f, Frame::World, Load::default())
            .unwrap()
            .clone();
        ms.push(Measurement {
            q,
            tau: tau.as_slice().to_vec(),
        });
    }
    let w = weigh(&robot, &mut ws, &ms, ComFit::Estimate, Inversion::Exact).unwrap();
    assert!((w.mass - mass).abs() < 1e-9, "{}", w.mass);
    let c = w.com.unwrap().map(Option::unwrap);
    assert!((nalgebra::Vector3::from(c) - r_tool).norm() < 1e-9, "{:?}", w.com);
    // Position-only task space: the offset cannot be seen.
    let planar = builtin::load("vertical-2r").unwrap();
    let mut pws = Workspace::new(&planar);
    let e = weigh(
        &planar,
        &mut pws,
        &one(&[60.0, -90.0], &[616.0, 204.0]),
        ComFit::Estimate,
        Inversion::Exact,
    );
    assert!(e.is_err_and(|e| e.to_string().contains("not observable")));
}

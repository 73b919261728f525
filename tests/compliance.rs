//! Passive compliance with a compliant wrist device (section 6.4.3): an RCC alone against
//! its matrices by hand, at and away from its centre; arm and device in series against a
//! finite-difference deflection of the same model (forward kinematics and exact rotations,
//! not the transport formulas); the centre of compliance from the command line.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::needless_range_loop
)]

mod common;
use common::{json, run};
use nalgebra::{Rotation3, Vector3, Vector6};
use statics::algo::fk::forward_kinematics;
use statics::algo::jacobian::tool_jacobian;
use statics::algo::stiffness::compliance_at;
use statics::load::yaml::parse;
use statics::model::{Frame, Workspace};

/// Three revolute joints, rigid (no stiffness), then a plate at the flange 0.05 m out, the
/// compliance centre 0.1 m beyond it, the tool 0.2 m out: the tool point is 0.05 m past the
/// centre along the plate's z (the flange's z).
const RCC_ALONE: &str = "name: rcc-alone\nconvention: dh\njoints:\n  \
    - {type: revolute, d: 0.3, alpha: 90}\n  - {type: revolute, a: 0.4}\n  - {type: revolute, a: 0.3}\n\
    task_space: [x, y, z, rx, ry, rz]\ntool: {xyz: [0, 0, 0.2]}\n\
    rcc: {xyz: [0, 0, 0.05], centre: 0.1, lateral: 2000, axial: 50000, cocking: 40, torsional: 90}\n";

#[test]
fn an_rcc_alone_by_hand() {
    let robot = parse(RCC_ALONE, "rcc").unwrap();
    let mut ws = Workspace::new(&robot);
    let q = [0.3, 0.5, -0.8];
    let (kl, ka, kc, kt) = (2000.0, 50000.0, 40.0, 90.0);
    // At the centre (0.05 m back along the tool's z), in tool axes: the diagonal.
    let c = compliance_at(&robot, &mut ws, &q, Frame::Tool, [0.0, 0.0, -0.05]).unwrap();
    let diag = [1.0 / kl, 1.0 / kl, 1.0 / ka, 1.0 / kc, 1.0 / kc, 1.0 / kt];
    for r in 0..6 {
        for k in 0..6 {
            let want = if r == k { diag[r] } else { 0.0 };
            assert!(
                (c.compliance[(r, k)] - want).abs() < 1e-12,
                "({r},{k}) {} vs {want}",
                c.compliance[(r, k)]
            );
        }
    }
    let centre = c.centre.as_ref().unwrap();
    assert!(centre.iter().all(|v| v.abs() < 1e-12), "{centre:?}");
    assert!(c.coupling_at_centre.unwrap().abs().max() < 1e-15);
    // At the tool point, L = 0.05 m past the centre: a force fx there is also a moment
    // L fx about y at the centre, turning the device by L fx / kc, which carries the tool
    // L * that along x. So C_xx = 1/kl + L^2/kc and dx per my = L/kc (sign: +my turns z
    // toward +x); likewise C_yy = 1/kl + L^2/kc and dy per mx = -L/kc.
    let l = 0.05;
    let t = compliance_at(&robot, &mut ws, &q, Frame::Tool, [0.0; 3]).unwrap();
    let m = &t.compliance;
    assert!((m[(0, 0)] - (1.0 / kl + l * l / kc)).abs() < 1e-12);
    assert!((m[(1, 1)] - (1.0 / kl + l * l / kc)).abs() < 1e-12);
    assert!((m[(0, 4)] - l / kc).abs() < 1e-12 && (m[(4, 0)] - l / kc).abs() < 1e-12);
    assert!((m[(1, 3)] + l / kc).abs() < 1e-12);
    assert!((m[(2, 2)] - 1.0 / ka).abs() < 1e-12 && (m[(5, 5)] - 1.0 / kt).abs() < 1e-12);
    // The centre from the tool point is 0.05 m back along z.
    let r = t.centre.as_ref().unwrap();
    assert!(
        (r[0]).abs() < 1e-12 && r[1].abs() < 1e-12 && (r[2] + l).abs() < 1e-12,
        "{r:?}"
    );
}

/// The small motion of the tool under the reaction -F, by finite differences of the model:
/// the joints yield dq = K^-1 J^T (-F) (forward kinematics at q + eps dq), and the device
/// yields its own compliance times the reaction's wrench at its centre, applied as an exact
/// rotation about the centre and a translation. Their sum is C (-F).
#[test]
fn arm_and_device_in_series_match_a_finite_difference_deflection() {
    let robot = parse(
        &RCC_ALONE
            .replace(
                "{type: revolute, d: 0.3, alpha: 90}",
                "{type: revolute, d: 0.3, alpha: 90, stiffness: 900}",
            )
            .replace(
                "{type: revolute, a: 0.4}",
                "{type: revolute, a: 0.4, stiffness: 600}",
            )
            .replace(
                "{type: revolute, a: 0.3}",
                "{type: revolute, a: 0.3, stiffness: 300}",
            ),
        "series",
    )
    .unwrap();
    let mut ws = Workspace::new(&robot);
    let q = [0.3, 0.5, -0.8];
    let f = Vector6::new(3.0, -2.0, 5.0, 0.4, -0.3, 0.2);
    let c = compliance_at(&robot, &mut ws, &q, Frame::World, [0.0; 3]).unwrap();
    let want = c.compliance.clone() * nalgebra::DVector::from_iterator(6, f.iter().map(|v| -v));

    let eps = 1e-6;
    let tool0 = *forward_kinematics(&robot, &mut ws, &q).unwrap();
    tool_jacobian(&robot, &mut ws, Frame::World);
    let stiff = [900.0, 600.0, 300.0];
    let dq: Vec<f64> = (0..3)
        .map(|i| ws.jacobian.column(i).dot(&(-f)) / stiff[i])
        .collect();
    let qe: Vec<f64> = (0..3).map(|i| q[i] + eps * dq[i]).collect();
    let tool1 = *forward_kinematics(&robot, &mut ws, &qe).unwrap();
    let arm_dx = (tool1.translation.vector - tool0.translation.vector) / eps;
    let arm_rot = (tool1.rotation * tool0.rotation.inverse()).scaled_axis() / eps;

    let rcc = robot.rcc.as_ref().unwrap();
    let flange = tool0 * robot.tool.inverse();
    let centre = flange * rcc.centre_frame();
    let lever = tool0.translation.vector - centre.translation.vector;
    let force = -f.fixed_rows::<3>(0).into_owned();
    let moment = -f.fixed_rows::<3>(3).into_owned() + lever.cross(&force);
    let rc = centre.rotation;
    let local_f = rc.inverse() * force;
    let local_m = rc.inverse() * moment;
    let d = rcc.diagonal;
    let dx_c = rc * Vector3::new(d[0] * local_f.x, d[1] * local_f.y, d[2] * local_f.z);
    let dth = rc * Vector3::new(d[3] * local_m.x, d[4] * local_m.y, d[5] * local_m.z);
    let turned = Rotation3::from_scaled_axis(dth * eps) * lever;
    let dev_dx = (dx_c * eps + turned - lever) / eps;

    let got = [arm_dx + dev_dx, arm_rot + dth];
    for k in 0..3 {
        assert!(
            (got[0][k] - want[k]).abs() < 1e-6 * want.amax(),
            "dx{k}: {} vs {}",
            got[0][k],
            want[k]
        );
        assert!(
            (got[1][k] - want[3 + k]).abs() < 1e-6 * want.amax(),
            "dr{k}: {} vs {}",
            got[1][k],
            want[3 + k]
        );
    }
}

#[test]
fn the_centre_of_compliance_from_the_command_line() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("rcc.yaml");
    std::fs::write(&p, RCC_ALONE).unwrap();
    let v = json(&[
        "stiffness",
        "--robot",
        p.to_str().unwrap(),
        "--rad",
        "--q",
        "0.3,0.5,-0.8",
        "--frame",
        "tool",
        "--format",
        "json",
    ]);
    assert_eq!(v["device"], true);
    let r: Vec<f64> = v["centre_of_compliance"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!((r[2] + 0.05).abs() < 1e-12 && r[0].abs() < 1e-12, "{r:?}");
    // From the centre itself, the centre is where we stand.
    let v = json(&[
        "stiffness",
        "--robot",
        p.to_str().unwrap(),
        "--rad",
        "--q",
        "0.3,0.5,-0.8",
        "--frame",
        "tool",
        "--at",
        "0,0,-0.05",
        "--format",
        "json",
    ]);
    let r: Vec<f64> = v["centre_of_compliance"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(r.iter().all(|x| x.abs() < 1e-12), "{r:?}");
    assert_eq!(v["at"], serde_json::json!([0.0, 0.0, -0.05]));
    // A planar arm whose task space has no rotation has no centre, and says why.
    let planar = dir.path().join("p.yaml");
    std::fs::write(
        &planar,
        "name: p\nconvention: planar\ntask_space: [x, y]\njoints:\n  - {type: revolute, a: 0.5, stiffness: 100}\n  \
         - {type: revolute, a: 0.5, stiffness: 100}\n",
    )
    .unwrap();
    let out = run(&["stiffness", "--robot", planar.to_str().unwrap(), "--q", "10,40"]);
    assert!(
        out.stdout
            .contains("centre of compliance: none (the task space has no rotation)"),
        "{}",
        out.stdout
    );
    let v = json(&[
        "stiffness",
        "--robot",
        planar.to_str().unwrap(),
        "--q",
        "10,40",
        "--format",
        "json",
    ]);
    assert!(v["centre_of_compliance"].is_null());
}

/// A planar 3R arm with springs: from the centre the command line reports, C's coupling
/// (translation per moment, the mz column) is zero.
#[test]
fn a_planar_centre_makes_the_coupling_vanish() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("p.yaml");
    std::fs::write(
        &p,
        "name: p\nconvention: planar\njoints:\n  - {type: revolute, a: 0.5, stiffness: 100}\n  \
         - {type: revolute, a: 0.4, stiffness: 50}\n  - {type: revolute, a: 0.1, stiffness: 20}\n",
    )
    .unwrap();
    let v = json(&[
        "stiffness",
        "--robot",
        p.to_str().unwrap(),
        "--q",
        "10,40,30",
        "--frame",
        "tool",
        "--format",
        "json",
    ]);
    let r: Vec<f64> = v["centre_of_compliance"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let at = format!("{},{}", r[0], r[1]);
    let w = json(&[
        "stiffness",
        "--robot",
        p.to_str().unwrap(),
        "--q",
        "10,40,30",
        "--frame",
        "tool",
        "--at",
        &at,
        "--format",
        "json",
    ]);
    let c = &w["compliance"];
    assert!(
        c[0][2].as_f64().unwrap().abs() < 1e-12 && c[1][2].as_f64().unwrap().abs() < 1e-12,
        "{c}"
    );
}

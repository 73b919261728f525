//! URDF `<mimic>` joints: a joint that follows another takes no entry of q, moves by
//! `multiplier * q + offset`, and its effort folds into its coordinate by virtual work.
//! Checked against hand derivations (an arm in the x-z plane whose wrist follows its
//! elbow), against the same file read without the mimic (J = J_joints A, G = A^T G_joints),
//! and through the command line (`check`, `torques`, `ik`).

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::needless_range_loop
)]

mod common;
use common::{field, json, run, Rng};
use statics::algo::jacobian::tool_jacobian;
use statics::load::{resolve, ChainChoice};
use statics::model::{Frame, Robot, Workspace};
use statics::{forward_kinematics, joint_torques, Load};
use std::path::Path;

const G: f64 = 9.81;
// Link lengths, centres of mass along each link, masses.
const L: [f64; 3] = [0.5, 0.45, 0.3];
const C: [f64; 3] = [0.25, 0.2, 0.1];
const M: [f64; 3] = [2.0, 1.5, 0.5];
// The wrist follows the elbow: q_wrist = K q_elbow + B.
const K: f64 = 0.5;
const B: f64 = 0.3;

/// Three links in the x-z plane, each turning about -y (a positive angle lifts it): the
/// shoulder and elbow are free, the wrist mimics the elbow (or, with `mimic` false, is a
/// joint of its own).
fn lift(mimic: bool) -> String {
    let link = |name: &str, k: usize| {
        format!("<link name=\"{name}\"><inertial><origin xyz=\"{} 0 0\"/><mass value=\"{}\"/></inertial></link>\n", C[k], M[k])
    };
    let tag = if mimic {
        format!("<mimic joint=\"elbow\" multiplier=\"{K}\" offset=\"{B}\"/>")
    } else {
        String::new()
    };
    format!(
        "<robot name=\"lift\">\n<link name=\"base\"/>\n{}{}{}<link name=\"tip\"/>\n\
         <joint name=\"shoulder\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/><axis xyz=\"0 -1 0\"/>\
         <limit lower=\"-2\" upper=\"2\" effort=\"200\" velocity=\"1\"/></joint>\n\
         <joint name=\"elbow\" type=\"revolute\"><parent link=\"l1\"/><child link=\"l2\"/><origin xyz=\"{} 0 0\"/>\
         <axis xyz=\"0 -1 0\"/><limit lower=\"-2.5\" upper=\"2.5\" effort=\"100\" velocity=\"1\"/></joint>\n\
         <joint name=\"wrist\" type=\"revolute\"><parent link=\"l2\"/><child link=\"l3\"/><origin xyz=\"{} 0 0\"/>\
         <axis xyz=\"0 -1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"20\" velocity=\"1\"/>{tag}</joint>\n\
         <joint name=\"flange\" type=\"fixed\"><parent link=\"l3\"/><child link=\"tip\"/><origin xyz=\"{} 0 0\"/></joint>\n\
         </robot>\n",
        link("l1", 0),
        link("l2", 1),
        link("l3", 2),
        L[0],
        L[1],
        L[2]
    )
}

/// An arm (yaw, two pitches) with a two-finger gripper: `drive` moves finger a, `follower`
/// (on the chain to finger b's tip) mimics it with multiplier -1 and its own limits.
fn gripper(mimic: bool) -> String {
    let tag = if mimic {
        "<mimic joint=\"drive\" multiplier=\"-1\"/>"
    } else {
        ""
    };
    let joint = |name: &str, parent: &str, child: &str, xyz: &str, axis: &str, limit: &str, extra: &str| {
        format!(
            "<joint name=\"{name}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
             <origin xyz=\"{xyz}\" rpy=\"0.1 0.2 0.3\"/><axis xyz=\"{axis}\"/><limit {limit} effort=\"10\" velocity=\"1\"/>{extra}</joint>\n"
        )
    };
    let link = |name: &str, m: f64| {
        format!("<link name=\"{name}\"><inertial><origin xyz=\"0.05 0.01 0.02\"/><mass value=\"{m}\"/></inertial></link>\n")
    };
    let mut s = String::from("<robot name=\"gripper\">\n<link name=\"base\"/>\n");
    for (name, m) in [
        ("a1", 3.0),
        ("a2", 2.0),
        ("a3", 1.0),
        ("finger_a", 0.2),
        ("finger_b", 0.2),
    ] {
        s += &link(name, m);
    }
    s += "<link name=\"tip_b\"/>\n";
    s += &joint(
        "yaw",
        "base",
        "a1",
        "0 0 0.3",
        "0 0 1",
        "lower=\"-3\" upper=\"3\"",
        "",
    );
    s += &joint(
        "pitch1",
        "a1",
        "a2",
        "0 0 0.2",
        "0 1 0",
        "lower=\"-2\" upper=\"2\"",
        "",
    );
    s += &joint(
        "pitch2",
        "a2",
        "a3",
        "0.4 0 0",
        "0 1 0",
        "lower=\"-2\" upper=\"2\"",
        "",
    );
    s += &joint(
        "drive",
        "a3",
        "finger_a",
        "0.1 0.02 0",
        "1 0 0",
        "lower=\"0\" upper=\"1\"",
        "",
    );
    s += &joint(
        "follower",
        "a3",
        "finger_b",
        "0.1 -0.02 0",
        "1 0 0",
        "lower=\"-0.5\" upper=\"0.2\"",
        tag,
    );
    s += "<joint name=\"pad\" type=\"fixed\"><parent link=\"finger_b\"/><child link=\"tip_b\"/><origin xyz=\"0.06 0 0\"/></joint>\n";
    s + "</robot>\n"
}

fn load(dir: &Path, file: &str, text: &str, tip: Option<&str>) -> (Robot, Vec<String>) {
    let path = dir.join(file);
    std::fs::write(&path, text).unwrap();
    let choice = ChainChoice {
        tip: tip.map(str::to_string),
        root: None,
    };
    let loaded = resolve(path.to_str().unwrap(), &choice).unwrap();
    (loaded.robot, loaded.warnings)
}

/// Absolute angles of the three links at coordinates (shoulder, elbow).
fn angles(q: [f64; 2]) -> [f64; 3] {
    [q[0], q[0] + q[1], q[0] + q[1] + K * q[1] + B]
}

#[test]
fn a_wrist_that_follows_the_elbow_matches_the_hand_derivation() {
    let dir = tempfile::tempdir().unwrap();
    let (robot, _) = load(dir.path(), "lift.urdf", &lift(true), None);
    assert_eq!(robot.dof(), 2);
    assert_eq!(robot.chain().len(), 3);
    // The wrist's limits [-1, 1] bound the elbow to [(-1 - B) / K, (1 - B) / K].
    let (lo, hi) = robot.joints[1].limits.unwrap();
    assert!((lo + 2.5).abs() < 1e-12 && (hi - 1.4).abs() < 1e-12, "{lo} {hi}");
    let mut ws = Workspace::new(&robot);
    let mut rng = Rng(7);
    for _ in 0..20 {
        let q = [rng.range(-2.0, 2.0), rng.range(-2.5, 1.4)];
        let phi = angles(q);
        // Tool point: the sum of the links; d(phi)/dq per link, for each coordinate.
        let rates = [[1.0, 1.0, 1.0], [0.0, 1.0, 1.0 + K]];
        let tool = forward_kinematics(&robot, &mut ws, &q)
            .unwrap()
            .translation
            .vector;
        let x: f64 = (0..3).map(|k| L[k] * phi[k].cos()).sum();
        let z: f64 = (0..3).map(|k| L[k] * phi[k].sin()).sum();
        assert!((tool.x - x).abs() < 1e-12 && tool.y.abs() < 1e-12 && (tool.z - z).abs() < 1e-12);
        // G from the potential energy V = g sum m_k z_k, z_k the height of link k's centre.
        let g: Vec<f64> = (0..2)
            .map(|i| {
                let mut reach = 0.0;
                let mut dv = 0.0;
                for k in 0..3 {
                    dv += M[k] * (reach + rates[i][k] * C[k] * phi[k].cos());
                    reach += rates[i][k] * L[k] * phi[k].cos();
                }
                G * dv
            })
            .collect();
        // tau = J^T F + G with F = (fx, fz) = (3, -7).
        let (fx, fz) = (3.0, -7.0);
        let want: Vec<f64> = (0..2)
            .map(|i| {
                let dx: f64 = (0..3).map(|k| -rates[i][k] * L[k] * phi[k].sin()).sum();
                let dz: f64 = (0..3).map(|k| rates[i][k] * L[k] * phi[k].cos()).sum();
                fx * dx + fz * dz + g[i]
            })
            .collect();
        let wrench = [fx, 0.0, fz, 0.0, 0.0, 0.0];
        let tau = joint_torques(&robot, &mut ws, &q, &wrench, Frame::World, Load::gravity()).unwrap();
        for i in 0..2 {
            assert!(
                (tau[i] - want[i]).abs() < 1e-10,
                "q {q:?}: tau{} = {}, want {}",
                i + 1,
                tau[i],
                want[i]
            );
        }
    }
}

/// The same chain with every joint free, at the joint values the coordinates give.
fn compare_with_free_joints(coupled: &Robot, free: &Robot, a: &[Vec<f64>], b: &[f64], seed: u64, load: Load) {
    let mut wc = Workspace::new(coupled);
    let mut wf = Workspace::new(free);
    let mut rng = Rng(seed);
    for _ in 0..30 {
        let q = rng.q(coupled);
        let joints: Vec<f64> = (0..free.dof())
            .map(|j| b[j] + (0..coupled.dof()).map(|i| a[j][i] * q[i]).sum::<f64>())
            .collect();
        let tc = *forward_kinematics(coupled, &mut wc, &q).unwrap();
        let tf = *forward_kinematics(free, &mut wf, &joints).unwrap();
        assert!((tc.translation.vector - tf.translation.vector).norm() < 1e-12);
        assert!(tc.rotation.angle_to(&tf.rotation) < 1e-12);
        for frame in [Frame::World, Frame::Tool] {
            tool_jacobian(coupled, &mut wc, frame);
            tool_jacobian(free, &mut wf, frame);
            for i in 0..coupled.dof() {
                let folded = (0..free.dof()).fold(nalgebra::Vector6::zeros(), |s, j| {
                    s + wf.jacobian.column(j) * a[j][i]
                });
                assert!(
                    (wc.jacobian.column(i) - folded).norm() < 1e-12,
                    "{frame} column {i}"
                );
            }
        }
        let wrench: Vec<f64> = (0..6).map(|_| rng.range(-10.0, 10.0)).collect();
        let tc = joint_torques(coupled, &mut wc, &q, &wrench, Frame::World, load)
            .unwrap()
            .clone();
        let tf = joint_torques(free, &mut wf, &joints, &wrench, Frame::World, load)
            .unwrap()
            .clone();
        for i in 0..coupled.dof() {
            let folded: f64 = (0..free.dof()).map(|j| a[j][i] * tf[j]).sum();
            assert!(
                (tc[i] - folded).abs() < 1e-10,
                "tau{}: {} vs {folded}",
                i + 1,
                tc[i]
            );
        }
    }
}

#[test]
fn coupled_efforts_fold_by_virtual_work() {
    let dir = tempfile::tempdir().unwrap();
    let (coupled, _) = load(dir.path(), "lift.urdf", &lift(true), None);
    let (free, _) = load(dir.path(), "lift-free.urdf", &lift(false), None);
    let a = vec![vec![1.0, 0.0], vec![0.0, 1.0], vec![0.0, K]];
    compare_with_free_joints(&coupled, &free, &a, &[0.0, 0.0, B], 11, Load::with_payload(0.7));
}

#[test]
fn a_master_off_the_chain_is_the_coordinate_in_its_followers_place() {
    let dir = tempfile::tempdir().unwrap();
    let (coupled, warnings) = load(dir.path(), "gripper.urdf", &gripper(true), Some("tip_b"));
    let (free, _) = load(dir.path(), "gripper-free.urdf", &gripper(false), Some("tip_b"));
    let names: Vec<&str> = coupled.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["yaw", "pitch1", "pitch2", "drive"]);
    // drive in [0, 1]; the follower (-drive) in [-0.5, 0.2]: drive in [-0.2, 0.5].
    assert_eq!(coupled.joints[3].limits, Some((0.0, 0.5)));
    // finger a moves with drive off the chain: a branch of the coordinate, not held still.
    assert!(
        warnings.iter().all(|w| !w.contains("held at their zero")),
        "{warnings:?}"
    );
    let branches = &coupled.coupling.as_ref().unwrap().branches;
    assert_eq!(branches.len(), 1);
    assert_eq!(
        (branches[0].joint.name.as_str(), branches[0].follow.coordinate),
        ("drive", 3)
    );
    let mut a = vec![vec![0.0; 4]; 4];
    for (i, row) in a.iter_mut().enumerate() {
        row[i] = if i == 3 { -1.0 } else { 1.0 };
    }
    // Without the mimic, finger a is held at zero; with it, it moves: their G differ by
    // finger a's weight (links_off_the_chain_move_with_their_coordinate_in_gravity checks
    // that G), so only J^T F is compared here.
    compare_with_free_joints(&coupled, &free, &a, &[0.0; 4], 12, Load::none());
}

#[test]
fn check_marks_the_coupled_joints() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("gripper.urdf");
    std::fs::write(&path, gripper(true)).unwrap();
    let p = path.to_str().unwrap();
    let out = run(&["check", "--robot", p, "--tip", "tip_b"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stdout.contains("| 4     | follower | revolute"),
        "{}",
        out.stdout
    );
    assert!(out.stdout.contains("-1.0 x q4 (drive)"), "{}", out.stdout);
    assert!(out.stdout.contains("so --q takes 4 values"), "{}", out.stdout);
    assert!(
        out.stdout.contains("q4 drive: range [0.0000, 28.6479] deg"),
        "{}",
        out.stdout
    );
    let v = json(&["check", "--robot", p, "--tip", "tip_b", "--format", "json"]);
    assert_eq!(v["dof"], 4);
    assert_eq!(v["chain"][3]["name"], "follower");
    assert_eq!(v["chain"][3]["coordinate"], 4);
    assert_eq!(v["chain"][3]["multiplier"], -1.0);
    // Four values, named after the coordinates; a fifth is refused, saying why.
    let t = json(&[
        "torques",
        "--robot",
        p,
        "--tip",
        "tip_b",
        "--q",
        "10,20,30,20",
        "--format",
        "json",
    ]);
    assert!(t.get("tau4").is_some() && t.get("tau5").is_none(), "{t}");
    let out = run(&["torques", "--robot", p, "--tip", "tip_b", "--q", "10,20,30,20,5"]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr
            .contains("4 independent joints (its chain of 4 has 1 that follows another by <mimic>)"),
        "{}",
        out.stderr
    );
    // 0.5 rad = 28.6 deg is as far as the follower lets drive go.
    let out = run(&["torques", "--robot", p, "--tip", "tip_b", "--q", "10,20,30,40"]);
    assert!(out.stderr.contains("drive"), "{}", out.stderr);
    assert!(out.stderr.contains("outside"), "{}", out.stderr);
}

#[test]
fn inverse_kinematics_solves_for_the_coordinates() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("lift.urdf"), lift(true)).unwrap();
    let wrapper = dir.path().join("lift.yaml");
    std::fs::write(&wrapper, "name: lift\nurdf: lift.urdf\ntask_space: [x, z]\n").unwrap();
    let w = wrapper.to_str().unwrap();
    let q = [0.4_f64, -0.9_f64];
    let phi = angles(q);
    let x: f64 = (0..3).map(|k| L[k] * phi[k].cos()).sum();
    let z: f64 = (0..3).map(|k| L[k] * phi[k].sin()).sum();
    let pose = format!("x={x},z={z}");
    let seed = "20,-45";
    let v = json(&[
        "ik", "--robot", w, "--pose", &pose, "--seed-q", seed, "--format", "json",
    ]);
    // The solution nearest the seed comes first.
    let v = &v[0];
    let got = [field(v, "q1").to_radians(), field(v, "q2").to_radians()];
    let reached = angles(got);
    let gx: f64 = (0..3).map(|k| L[k] * reached[k].cos()).sum();
    let gz: f64 = (0..3).map(|k| L[k] * reached[k].sin()).sum();
    assert!((gx - x).abs() < 1e-6 && (gz - z).abs() < 1e-6, "{v}");
}

/// The arm of [`lift`] as MJCF, the wrist coupled by `<equality><joint>` (`polycoef` a0 = B,
/// a1 = K), tool point at a site.
fn lift_mjcf() -> String {
    let inertial = |k: usize| {
        format!(
            "<inertial pos=\"{} 0 0\" mass=\"{}\" diaginertia=\"0.001 0.001 0.001\"/>",
            C[k], M[k]
        )
    };
    format!(
        "<mujoco model=\"lift\"><compiler angle=\"radian\"/><worldbody>\n\
         <body name=\"l1\"><joint name=\"shoulder\" axis=\"0 -1 0\" range=\"-2 2\"/>{}\n\
         <body name=\"l2\" pos=\"{} 0 0\"><joint name=\"elbow\" axis=\"0 -1 0\" range=\"-2.5 2.5\"/>{}\n\
         <body name=\"l3\" pos=\"{} 0 0\"><joint name=\"wrist\" axis=\"0 -1 0\" range=\"-1 1\"/>{}\n\
         <site name=\"tip\" pos=\"{} 0 0\"/></body></body></body></worldbody>\n\
         <equality><joint joint1=\"wrist\" joint2=\"elbow\" polycoef=\"{B} {K} 0 0 0\"/></equality></mujoco>\n",
        inertial(0),
        L[0],
        inertial(1),
        L[1],
        inertial(2),
        L[2]
    )
}

#[test]
fn mjcf_joint_equalities_couple_like_urdf_mimics() {
    let dir = tempfile::tempdir().unwrap();
    let (urdf, _) = load(dir.path(), "lift.urdf", &lift(true), None);
    let (mjcf, _) = load(dir.path(), "lift.xml", &lift_mjcf(), Some("tip"));
    assert_eq!(mjcf.dof(), 2);
    assert_eq!(mjcf.joints[1].limits, urdf.joints[1].limits);
    let (mut wu, mut wm) = (Workspace::new(&urdf), Workspace::new(&mjcf));
    let mut rng = Rng(5);
    for _ in 0..20 {
        let q = rng.q(&urdf);
        let wrench: Vec<f64> = (0..6).map(|_| rng.range(-10.0, 10.0)).collect();
        let a = joint_torques(&urdf, &mut wu, &q, &wrench, Frame::Tool, Load::gravity())
            .unwrap()
            .clone();
        let b = joint_torques(&mjcf, &mut wm, &q, &wrench, Frame::Tool, Load::gravity()).unwrap();
        assert!((a - b).norm() < 1e-10, "{q:?}");
    }
}

#[test]
fn mjcf_equality_offsets_count_from_each_joints_ref() {
    // q1 - ref1 = a0 + a1 (q2 - ref2): offset ref1 + a0 - a1 ref2, with refs in degrees.
    let text = "<mujoco><worldbody><body name=\"a\"><joint name=\"j2\" axis=\"0 0 1\" ref=\"20\"/>\
                <body name=\"b\" pos=\"1 0 0\"><joint name=\"j1\" axis=\"0 0 1\" ref=\"10\"/>\
                <inertial pos=\"0.5 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/></body></body></worldbody>\
                <equality><joint joint1=\"j1\" joint2=\"j2\" polycoef=\"0.05 2\"/></equality></mujoco>";
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("refs.xml");
    std::fs::write(&path, text).unwrap();
    let v = json(&["check", "--robot", path.to_str().unwrap(), "--format", "json"]);
    assert_eq!(v["dof"], 1);
    let offset = v["chain"][1]["offset"].as_f64().unwrap();
    let want = 10.0 + 0.05_f64.to_degrees() - 2.0 * 20.0;
    assert!((offset - want).abs() < 1e-9, "{offset} vs {want}");
    assert_eq!(v["chain"][1]["multiplier"], 2.0);
}

/// A gripper on a one-joint arm in the x-z plane: `lift` turns about y at the origin and
/// carries a 1 m link; finger a slides along the hand's z on the chain, finger b, off the
/// chain, follows it along -z (`<mimic>` with multiplier `k`). Potential energy by hand,
/// V = g (ma (-s + d c) + mb (-s - k d c)) with s, c of the lift angle and d finger a's
/// travel, gives G = dV/dq: G_lift = g (ma (-c - d s) + mb (-c + k d s)), G_d = g c (ma -
/// k mb). With the fingers alike (k = 1) the weight loads the finger coordinate not at all.
fn two_fingers(k: f64) -> String {
    format!(
        r#"<robot name="grip"><link name="base"/>
<link name="arm"/><link name="hand"/>
<link name="finger_a"><inertial><origin xyz="0 0 0"/><mass value="0.3"/></inertial></link>
<link name="finger_b"><inertial><origin xyz="0 0 0"/><mass value="0.2"/></inertial></link>
<link name="pad_b"><inertial><origin xyz="0 0 0.1"/><mass value="0.1"/></inertial></link>
<joint name="lift" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
<joint name="wrist" type="fixed"><parent link="arm"/><child link="hand"/><origin xyz="1 0 0"/></joint>
<joint name="a" type="prismatic"><parent link="hand"/><child link="finger_a"/><axis xyz="0 0 1"/><limit lower="0" upper="0.05" effort="10" velocity="1"/></joint>
<joint name="b" type="prismatic"><parent link="hand"/><child link="finger_b"/><axis xyz="0 0 -1"/><limit lower="-1" upper="1" effort="10" velocity="1"/><mimic joint="a" multiplier="{k}"/></joint>
<joint name="pad" type="fixed"><parent link="finger_b"/><child link="pad_b"/></joint>
</robot>
"#
    )
}

#[test]
fn links_off_the_chain_move_with_their_coordinate_in_gravity() {
    let dir = tempfile::tempdir().unwrap();
    // Finger b carries its pad 0.1 m along the hand's z: it adds mp (-s + 0.1 c - k d c).
    let (ma, mb, mp) = (0.3, 0.2, 0.1);
    for k in [1.0, 0.5] {
        let (robot, warnings) = load(dir.path(), "grip.urdf", &two_fingers(k), Some("finger_a"));
        assert!(
            warnings.iter().all(|w| !w.contains("held at their zero")),
            "{warnings:?}"
        );
        let mut ws = Workspace::new(&robot);
        for (t, d) in [(0.3, 0.02), (-1.1, 0.045), (2.0, 0.0)] {
            let tau = joint_torques(&robot, &mut ws, &[t, d], &[0.0; 6], Frame::World, Load::default())
                .unwrap()
                .clone();
            let (s, c) = (f64::sin(t), f64::cos(t));
            let lift = G * (ma * (-c - d * s) + mb * (-c + k * d * s) + mp * (-c - 0.1 * s + k * d * s));
            let finger = G * c * (ma - k * (mb + mp));
            assert!(
                (tau[0] - lift).abs() < 1e-12,
                "k {k} q ({t}, {d}): {} vs {lift}",
                tau[0]
            );
            assert!(
                (tau[1] - finger).abs() < 1e-12,
                "k {k} q ({t}, {d}): {} vs {finger}",
                tau[1]
            );
        }
    }
}

/// The same gripper in MJCF, finger b coupled by `<equality><joint>`, and a 2 kg arm whose
/// centre of mass is 0.5 m out (adding 2 g (-0.5 c) to G_lift): the same hand derivation.
#[test]
fn mjcf_fingers_off_the_chain_move_with_their_coordinate_in_gravity() {
    let dir = tempfile::tempdir().unwrap();
    let (ma, mb, mp, arm) = (0.3, 0.2, 0.1, 2.0);
    let inertia = r#"diaginertia="1e-4 1e-4 1e-4""#;
    for k in [1.0, 0.5] {
        let text = format!(
            r#"<mujoco model="grip"><compiler angle="radian"/><worldbody><body name="arm"><joint name="lift" axis="0 1 0"/><inertial pos="0.5 0 0" mass="{arm}" {inertia}/>
<body name="hand" pos="1 0 0"><body name="finger_a"><joint name="a" type="slide" axis="0 0 1" range="0 0.05"/><inertial pos="0 0 0" mass="{ma}" {inertia}/></body>
<body name="finger_b"><joint name="b" type="slide" axis="0 0 -1"/><inertial pos="0 0 0" mass="{mb}" {inertia}/><body name="pad_b" pos="0 0 0.1"><inertial pos="0 0 0" mass="{mp}" {inertia}/></body></body></body></body></worldbody>
<equality><joint joint1="b" joint2="a" polycoef="0 {k} 0 0 0"/></equality></mujoco>
"#
        );
        let (robot, warnings) = load(dir.path(), "grip.xml", &text, Some("finger_a"));
        assert!(
            warnings.iter().all(|w| !w.contains("held at their zero")),
            "{warnings:?}"
        );
        let mut ws = Workspace::new(&robot);
        for (t, d) in [(0.3, 0.02), (-1.1, 0.045)] {
            let tau = joint_torques(&robot, &mut ws, &[t, d], &[0.0; 6], Frame::World, Load::default())
                .unwrap()
                .clone();
            let (s, c) = (f64::sin(t), f64::cos(t));
            let lift = G
                * (arm * -0.5 * c
                    + ma * (-c - d * s)
                    + mb * (-c + k * d * s)
                    + mp * (-c - 0.1 * s + k * d * s));
            let finger = G * c * (ma - k * (mb + mp));
            assert!((tau[0] - lift).abs() < 1e-12, "k {k}: {} vs {lift}", tau[0]);
            assert!((tau[1] - finger).abs() < 1e-12, "k {k}: {} vs {finger}", tau[1]);
        }
    }
}

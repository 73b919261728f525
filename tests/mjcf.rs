//! MuJoCo (MJCF) models: the shipped MJCF arms agree with the same arms as DH tables; each
//! MJCF feature (joint pos and ref, orientation forms, default classes, several joints in a
//! body, mass inferred from geoms, includes) matches a hand derivation or an equivalent
//! model written another way; bad models give one clear line.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;
use common::{assert_same_arm, field, json, run};
use nalgebra::{UnitQuaternion, Vector3};
use statics::load::{resolve, ChainChoice};
use statics::model::Robot;
use std::path::{Path, PathBuf};

fn load(spec: &str, tip: Option<&str>) -> Robot {
    let choice = ChainChoice {
        tip: tip.map(str::to_string),
        root: None,
    };
    resolve(spec, &choice).unwrap().robot
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    if let Some(parent) = p.parent() {
        std::fs::create_dir_all(parent).unwrap();
    }
    std::fs::write(&p, text).unwrap();
    p
}

fn model(dir: &Path, name: &str, body: &str) -> PathBuf {
    write(
        dir,
        name,
        &format!("<mujoco model=\"{name}\">\n{body}\n</mujoco>\n"),
    )
}

fn error(args: &[&str]) -> String {
    let out = run(args);
    assert_eq!(out.code, 1, "{}", out.stderr);
    assert_eq!(out.stderr.lines().count(), 1, "{}", out.stderr);
    out.stderr
}

/// Torques as JSON for `args` after `torques --robot PATH`.
fn torques(path: &Path, args: &str) -> serde_json::Value {
    let mut all = vec!["torques", "--robot", path.to_str().unwrap(), "--format", "json"];
    all.extend(args.split_whitespace());
    json(&all)
}

#[test]
fn shipped_mjcf_arms_match_their_dh_tables() {
    assert_same_arm(&load("ur5", None), &load("robots/ur5.xml", Some("tool0")), 21);
    assert_same_arm(&load("puma560", None), &load("robots/puma560.xml", None), 22);
    let dir = tempfile::tempdir().unwrap();
    // The textbook's vertical 2R arm: links 0.8 m, 100 kg and 50 kg at mid-link, gravity -y.
    let p = model(
        dir.path(),
        "v2r.xml",
        r#"<compiler angle="radian"/><option gravity="0 -9.81 0"/>
<worldbody><body name="upper"><joint name="shoulder"/><inertial pos="0.4 0 0" mass="100" diaginertia="1 1 1"/>
  <body name="fore" pos="0.8 0 0"><joint name="elbow"/><inertial pos="0.4 0 0" mass="50" diaginertia="1 1 1"/>
    <site name="tip" pos="0.8 0 0"/></body></body></worldbody>"#,
    );
    let v2r = load(p.to_str().unwrap(), Some("tip"));
    assert_eq!(
        v2r.task_space.to_string(),
        "[x, y]",
        "a two-joint arm in the x-y plane acts in x and y"
    );
    assert_same_arm(&load("vertical-2r", None), &v2r, 23);
}

#[test]
fn a_joint_turns_about_its_pos_from_its_ref() {
    let dir = tempfile::tempdir().unwrap();
    // A hinge about y through (0.5, 0, 0) of a body at height 1, placed as written at
    // q = ref = 0.3 rad; mass 2 kg and a site at (1, 0, 0) of the body, gravity 10 down.
    let p = model(
        dir.path(),
        "pivot.xml",
        r#"<compiler angle="radian"/><option gravity="0 0 -10"/>
<worldbody><body name="b" pos="0 0 1"><joint name="j" axis="0 1 0" pos="0.5 0 0" ref="0.3" range="-3 3"/>
  <inertial pos="1 0 0" mass="2" diaginertia="1 1 1"/><site name="s" pos="1 0 0"/></body></worldbody>"#,
    );
    for q in [0.3, 1.0, -0.7] {
        let theta: f64 = q - 0.3;
        // By hand: the site swings on a 0.5 m radius about the pivot (0.5, 0, 1); the weight
        // 20 N at lever 0.5 cos(theta) turns it by +10 cos(theta) about y, so holding takes
        // -10 cos(theta).
        let v = json(&[
            "fk",
            "--robot",
            p.to_str().unwrap(),
            "--tip",
            "s",
            "--rad",
            "--q",
            &q.to_string(),
            "--format",
            "json",
        ]);
        assert!((field(&v, "x") - (0.5 + 0.5 * theta.cos())).abs() < 1e-12, "{v}");
        assert!((field(&v, "z") - (1.0 - 0.5 * theta.sin())).abs() < 1e-12, "{v}");
        let v = torques(&p, &format!("--tip s --rad --q {q}"));
        assert!((field(&v, "tau1") + 10.0 * theta.cos()).abs() < 1e-12, "{v}");
    }
}

#[test]
fn every_orientation_form_gives_the_same_arm() {
    let dir = tempfile::tempdir().unwrap();
    let deg = std::f64::consts::PI / 180.0;
    // One rotation, Rx(10) Ry(20) Rz(30) (degrees), written in each form MJCF has.
    let r = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 10.0 * deg)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 20.0 * deg)
        * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 30.0 * deg);
    let (axis, angle) = r.axis_angle().unwrap();
    let m = r.to_rotation_matrix();
    let forms = [
        ("", format!("quat=\"{} {} {} {}\"", r.w, r.i, r.j, r.k)),
        (
            "",
            format!("axisangle=\"{} {} {} {}\"", axis.x, axis.y, axis.z, angle / deg),
        ),
        ("", "euler=\"10 20 30\"".to_string()),
        (r#"<compiler eulerseq="ZYX"/>"#, "euler=\"30 20 10\"".to_string()),
        (r#"<compiler eulerseq="XYZ"/>"#, "euler=\"-1 -2 -3\"".to_string()),
        (
            "",
            format!(
                "xyaxes=\"{} {} {} {} {} {}\"",
                m[(0, 0)],
                m[(1, 0)],
                m[(2, 0)],
                2.0 * m[(0, 1)],
                2.0 * m[(1, 1)],
                2.0 * m[(2, 1)]
            ),
        ),
    ];
    let arm = |compiler: &str, orient: &str| {
        format!(
            r#"{compiler}<worldbody><body name="b1" pos="0 0 0.2"><joint name="j1"/><inertial pos="0.1 0 0" mass="3" diaginertia="1 1 1"/>
<body name="b2" pos="0.3 0 0" {orient}><joint name="j2" axis="1 0 0"/><inertial pos="0.05 0.02 0.1" mass="2" diaginertia="1 1 1"/>
<site name="tip" pos="0.1 0.05 0.02"/></body></body></worldbody>"#
        )
    };
    let reference = torques(
        &model(dir.path(), "ref.xml", &arm(forms[0].0, &forms[0].1)),
        "--tip tip --q 20,-35 --force fx=3,fy=-2,fz=5,mx=1",
    );
    for (k, (compiler, orient)) in forms.iter().enumerate().skip(1) {
        let p = model(dir.path(), &format!("form{k}.xml"), &arm(compiler, orient));
        let v = torques(&p, "--tip tip --q 20,-35 --force fx=3,fy=-2,fz=5,mx=1");
        if k == 4 {
            // Fixed axes X, Y, Z by -1, -2, -3 is another rotation: the check must see it.
            assert!(
                (field(&v, "tau2") - field(&reference, "tau2")).abs() > 1e-3,
                "{orient}"
            );
            continue;
        }
        for t in ["tau1", "tau2"] {
            assert!(
                (field(&v, t) - field(&reference, t)).abs() < 1e-9,
                "{orient}: {v} vs {reference}"
            );
        }
    }
    // zaxis is the shortest turn from z: zaxis="0 1 0" is -90 degrees about x.
    let za = torques(
        &model(dir.path(), "za.xml", &arm("", "zaxis=\"0 1 0\"")),
        "--tip tip --q 20,-35 --force fx=3,fz=5",
    );
    let aa = torques(
        &model(dir.path(), "aa.xml", &arm("", "axisangle=\"1 0 0 -90\"")),
        "--tip tip --q 20,-35 --force fx=3,fz=5",
    );
    assert!(
        (field(&za, "tau2") - field(&aa, "tau2")).abs() < 1e-9,
        "{za} vs {aa}"
    );
    let e = error(&[
        "check",
        "--robot",
        model(
            dir.path(),
            "two.xml",
            &arm("", "quat=\"1 0 0 0\" euler=\"0 0 0\""),
        )
        .to_str()
        .unwrap(),
    ]);
    assert!(e.contains("gives its orientation twice (quat and euler)"), "{e}");
}

#[test]
fn default_classes_and_several_joints_in_a_body() {
    let dir = tempfile::tempdir().unwrap();
    // Axes, types and refs from classes (nested, childclass, explicit class, main)...
    let classes = model(
        dir.path(),
        "classes.xml",
        r#"<compiler angle="radian"/>
<default><joint axis="0 1 0"/>
  <default class="arm"><joint axis="1 0 0"/><default class="wrist"><joint ref="0.2"/></default></default>
  <default class="rail"><joint type="slide" axis="0 0 1"/></default></default>
<worldbody><body name="a" childclass="arm"><joint name="lift" class="rail"/><inertial pos="0.1 0 0" mass="1" diaginertia="1 1 1"/>
  <body name="b" pos="0 0 0.3"><joint name="j1"/><inertial pos="0 0.2 0" mass="1" diaginertia="1 1 1"/>
    <body name="c" pos="0 0.4 0" childclass="wrist"><joint name="j2"/><joint name="j3" class="main"/>
      <inertial pos="0.1 0.1 0.1" mass="1" diaginertia="1 1 1"/><site name="tip" pos="0.2 0 0.1"/></body></body></body></worldbody>"#,
    );
    // ... and the same arm with everything written out, the two joints of body c split
    // over a massless body each.
    let plain = model(
        dir.path(),
        "plain.xml",
        r#"<compiler angle="radian"/>
<worldbody><body name="a"><joint name="lift" type="slide" axis="0 0 1"/><inertial pos="0.1 0 0" mass="1" diaginertia="1 1 1"/>
  <body name="b" pos="0 0 0.3"><joint name="j1" axis="1 0 0"/><inertial pos="0 0.2 0" mass="1" diaginertia="1 1 1"/>
    <body name="c1" pos="0 0.4 0"><joint name="j2" axis="1 0 0" ref="0.2"/>
      <body name="c"><joint name="j3" axis="0 1 0"/>
      <inertial pos="0.1 0.1 0.1" mass="1" diaginertia="1 1 1"/><site name="tip" pos="0.2 0 0.1"/></body></body></body></body></worldbody>"#,
    );
    assert_same_arm(
        &load(plain.to_str().unwrap(), Some("tip")),
        &load(classes.to_str().unwrap(), Some("tip")),
        24,
    );
    let bad = model(
        dir.path(),
        "bad-class.xml",
        r#"<worldbody><body name="a"><joint class="nope"/></body></worldbody>"#,
    );
    let e = error(&["check", "--robot", bad.to_str().unwrap()]);
    assert!(
        e.contains("bad-class.xml:2:")
            && e.contains("<joint> names default class 'nope', which is not defined"),
        "{e}"
    );
}

#[test]
fn mass_is_inferred_from_geoms_where_no_inertial_is_given() {
    let dir = tempfile::tempdir().unwrap();
    let p = model(
        dir.path(),
        "geoms.xml",
        r#"<compiler angle="radian" inertiagrouprange="0 3"/><option gravity="0 0 -10"/>
<default><geom density="500"/></default>
<worldbody><body name="arm"><joint name="j" axis="0 1 0"/>
  <geom type="sphere" size="0.1" pos="0.3 0 0"/>
  <geom type="box" size="0.05 0.05 0.05" pos="0.6 0 0" mass="2"/>
  <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.02" density="1000"/>
  <geom type="cylinder" size="0.03 0.1" pos="0.2 0 0.5"/>
  <geom type="box" size="1 1 1" pos="5 0 0" group="4"/>
  <body name="hand" pos="1 0 0"><inertial pos="0 0 0" mass="0.5" diaginertia="1 1 1"/><geom type="box" size="1 1 1" pos="3 0 0"/></body>
</body></worldbody>"#,
    );
    // By hand, each weight m at x from the y axis needs -m g x to hold (z does not matter):
    let pi = std::f64::consts::PI;
    let sphere = 500.0 * 4.0 / 3.0 * pi * 0.1f64.powi(3);
    let capsule = 1000.0 * (pi * 0.02f64.powi(2) * 0.4 + 4.0 / 3.0 * pi * 0.02f64.powi(3));
    let cylinder = 500.0 * pi * 0.03f64.powi(2) * 0.2;
    // the group-4 box is left out; the hand's <inertial> counts, not its geom.
    let moment = sphere * 0.3 + 2.0 * 0.6 + capsule * 0.2 + cylinder * 0.2 + 0.5 * 1.0;
    let v = torques(&p, "--tip hand --q 0");
    assert!(
        (field(&v, "tau1") + 10.0 * moment).abs() < 1e-9,
        "{v} vs {}",
        -10.0 * moment
    );
    let mesh = model(
        dir.path(),
        "mesh.xml",
        r#"<worldbody><body name="base"><geom type="mesh" mesh="m"/><body name="l"><joint name="j"/><geom type="mesh" mesh="m"/></body></body></worldbody>"#,
    );
    // The base is fixed to the world: its mesh does not matter; the moving link's does.
    let e = error(&["check", "--robot", mesh.to_str().unwrap()]);
    assert!(
        e.contains("mesh.xml:2:")
            && e.contains("body 'l' has no <inertial>, and its mass would come from a mesh geom"),
        "{e}"
    );
}

#[test]
fn includes_are_spliced_in_and_loops_refused() {
    let dir = tempfile::tempdir().unwrap();
    write(
        dir.path(),
        "parts/arm.xml",
        r#"<mujoco><body name="l1" pos="0 0 0.1"><joint name="j1" axis="0 1 0"/><inertial pos="0.2 0 0" mass="3" diaginertia="1 1 1"/></body></mujoco>"#,
    );
    write(
        dir.path(),
        "parts/options.xml",
        r#"<mujoco><option gravity="0 0 -2"/></mujoco>"#,
    );
    let p = model(
        dir.path(),
        "main.xml",
        r#"<include file="parts/options.xml"/><worldbody><include file="parts/arm.xml"/></worldbody>"#,
    );
    let v = torques(&p, "--q 0");
    assert!((field(&v, "tau1") + 2.0 * 3.0 * 0.2).abs() < 1e-12, "{v}");
    write(dir.path(), "a.xml", r#"<mujoco><include file="b.xml"/></mujoco>"#);
    write(dir.path(), "b.xml", r#"<mujoco><include file="a.xml"/></mujoco>"#);
    let e = error(&["check", "--robot", dir.path().join("a.xml").to_str().unwrap()]);
    assert!(
        e.contains(
            "b.xml:1:9: <include file=\"a.xml\"> includes a file that is already being read: an include loop"
        ),
        "{e}"
    );
}

#[test]
fn the_chain_refuses_what_is_not_a_serial_arm() {
    let dir = tempfile::tempdir().unwrap();
    let p = model(
        dir.path(),
        "ball.xml",
        r#"<worldbody><body name="a"><joint name="j1"/><body name="b"><joint name="wrist" type="ball"/><inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/></body></body>
<body name="object" pos="1 0 0"><freejoint/><inertial pos="0 0 0" mass="9" diaginertia="1 1 1"/></body></worldbody>"#,
    );
    let e = error(&["check", "--robot", p.to_str().unwrap()]);
    assert!(
        e.contains("ball.xml:2:") && e.contains("joint 'wrist' on the chain is a ball joint"),
        "{e}"
    );
    let e = error(&["check", "--robot", p.to_str().unwrap(), "--tip", "nowhere"]);
    assert!(e.contains("--tip: no body or site named 'nowhere'"), "{e}");
    // A ball joint off the chain is held at qpos0; a free body does not hang from the arm.
    let p = model(
        dir.path(),
        "held.xml",
        r#"<option gravity="0 0 -10"/><worldbody><body name="a"><joint name="j1" axis="0 1 0"/><site name="s"/>
<body name="b" pos="0.5 0 0"><joint type="ball"/><inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
<body name="c" pos="0.5 0 0"><freejoint/><inertial pos="0 0 0" mass="7" diaginertia="1 1 1"/></body></body></body></worldbody>"#,
    );
    let v = torques(&p, "--tip s --q 0");
    assert!((field(&v, "tau1") + 10.0 * 0.5).abs() < 1e-12, "{v}");
}

/// A model of 100,000 sibling elements loads in linear time (each element's line is found
/// by one pass over the file, not by counting from the start every time: that took minutes).
#[test]
fn a_wide_model_is_read_in_linear_time() {
    let dir = tempfile::tempdir().unwrap();
    let geoms = r#"<geom type="sphere" size="0.01"/>"#.repeat(100_000);
    let p = model(
        dir.path(),
        "wide.xml",
        &format!(r#"<worldbody><body name="a"><joint name="j"/>{geoms}</body></worldbody>"#),
    );
    let start = std::time::Instant::now();
    let out = run(&["check", "--robot", p.to_str().unwrap()]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        start.elapsed() < std::time::Duration::from_secs(10),
        "{:?}",
        start.elapsed()
    );
}

/// The MJCF tip: a site or body with a conventional end-effector name before the deepest
/// leaf; moving fingers propose their hand; a wrong --tip speaks of bodies and sites and
/// suggests the nearest.
#[test]
fn the_mjcf_tip_follows_the_end_effector_names() {
    let dir = tempfile::tempdir().unwrap();
    let inertial = r#"<inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>"#;
    let p = model(
        dir.path(),
        "flange.xml",
        &format!(
            r#"<worldbody><body name="a"><joint name="j1" axis="0 0 1"/>{inertial}<body name="b" pos="1 0 0"><joint name="j2" axis="0 0 1"/>{inertial}<site name="attachment_site" pos="0.1 0 0"/><body name="c" pos="0.5 0 0"><joint name="j3" axis="0 0 1"/>{inertial}</body></body></body></worldbody>"#
        ),
    );
    let v = json(&["check", "--robot", p.to_str().unwrap(), "--format", "json"]);
    assert_eq!(v["tip"], "attachment_site", "{v}");
    assert!(
        v["tip_rule"]
            .as_str()
            .unwrap()
            .contains("site named as an end effector"),
        "{v}"
    );
    // tau = J^T F at the site: a push of 10 N along y at q = 0, 1.1 m from joint 1 and 0.1 m
    // from joint 2, needs (11, 1) N m; joint 3, beyond the site, is not on the chain.
    let t = torques(&p, "--q 0,0 --force fy=10 --no-gravity");
    for (k, want) in [(1, 11.0), (2, 1.0)] {
        assert!(
            (t[format!("tau{k}")].as_f64().unwrap() - want).abs() < 1e-12,
            "{t}"
        );
    }
    let e = error(&["check", "--robot", p.to_str().unwrap(), "--tip", "atachment_site"]);
    assert!(
        e.contains("--tip: no body or site named 'atachment_site'; did you mean 'attachment_site'?"),
        "{e}"
    );
    let p = model(
        dir.path(),
        "fingers.xml",
        &format!(
            r#"<worldbody><body name="a"><joint name="j1" axis="0 0 1"/>{inertial}<body name="hand" pos="1 0 0">{inertial}<body name="left"><joint name="l" type="slide" axis="0 1 0"/>{inertial}</body><body name="right"><joint name="r" type="slide" axis="0 1 0"/>{inertial}</body></body></body></worldbody>"#
        ),
    );
    let e = error(&["check", "--robot", p.to_str().unwrap()]);
    assert!(e.contains("--tip hand, the link they all hang from"), "{e}");
}

/// Effort limits from actuators, by hand: joint a has a motor of gear 2 and force range
/// +-5 from its default class (+-10 N m); b a position actuator that is not force-limited
/// and its own actuatorfrcrange [-3, 4]; c two motors of +-1 (sum +-2) clamped by its
/// actuatorfrcrange to +-1.5; d a motor of gear -2 on [-1, 3] ([-6, 2]); a tendon actuator
/// is named and not mapped. Capacity and the polytope then need no wrapper.
#[test]
fn actuator_force_ranges_become_effort_limits() {
    let dir = tempfile::tempdir().unwrap();
    let path = model(
        dir.path(),
        "driven.xml",
        r#"<default><default class="strong"><motor forcerange="-5 5" gear="2"/></default></default>
<worldbody><body name="l1"><joint name="a" axis="0 0 1"/><geom size="0.1" mass="1"/>
<body name="l2" pos="0.5 0 0"><joint name="b" axis="0 1 0" actuatorfrcrange="-3 4"/><geom size="0.1" mass="1"/>
<body name="l3" pos="0.5 0 0"><joint name="c" axis="0 1 0" actuatorfrcrange="-1.5 1.5"/><geom size="0.1" mass="1"/>
<body name="l4" pos="0.5 0 0"><joint name="d" axis="1 0 0"/><geom size="0.1" mass="1"/>
<site name="tip" pos="0.2 0 0"/></body></body></body></body></worldbody>
<tendon><fixed name="t"><joint joint="b" coef="1"/></fixed></tendon>
<actuator><motor class="strong" joint="a"/><position joint="b" kp="10" forcelimited="false" forcerange="-99 99"/>
<motor joint="c" forcerange="-1 1"/><motor joint="c" forcerange="-1 1"/>
<motor joint="d" gear="-2 0 0 0 0 0" forcerange="-1 3"/><motor name="pull" tendon="t" forcerange="-7 7"/></actuator>"#,
    );
    let loaded = resolve(path.to_str().unwrap(), &ChainChoice::default()).unwrap();
    let efforts: Vec<(Option<f64>, Option<f64>)> = loaded
        .robot
        .joints
        .iter()
        .map(|j| (j.tau_max, j.tau_min))
        .collect();
    assert_eq!(
        efforts,
        [
            (Some(10.0), None),
            (Some(4.0), Some(-3.0)),
            (Some(1.5), None),
            (Some(2.0), Some(-6.0))
        ]
    );
    assert_eq!(
        loaded.warnings,
        ["actuator 'pull' acts through a tendon: its force range is not mapped onto joint effort limits"]
    );
    let out = run(&[
        "polytope",
        "--robot",
        path.to_str().unwrap(),
        "--q",
        "0,30,-20,10",
        "--format",
        "json",
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let out = run(&["check", "--robot", path.to_str().unwrap()]);
    assert!(
        out.stderr.contains("actuator 'pull' acts through a tendon"),
        "{}",
        out.stderr
    );
}

/// A YAML wrapper around an MJCF model, as around a URDF: the chain from the model; name,
/// gravity, tool offset and joint properties (limits and effort overriding the file's) from
/// the wrapper. The wrapped arm's tool is the model's tool moved by the offset, so a push
/// along the tool's z loads the joints as a push on the bare model 0.1 m further out
/// (moments about the model's tool point: m = r x f with r = 0.1 z_tool).
#[test]
fn a_yaml_wrapper_wraps_an_mjcf_model() {
    let dir = tempfile::tempdir().unwrap();
    let xml = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/ur5.xml")).unwrap();
    write(dir.path(), "ur5.xml", &xml);
    let wrapper = write(
        dir.path(),
        "wrapped.yaml",
        "name: wrapped\nmjcf: ur5.xml\ngravity: [0, 0, -9.8]\ntool: {xyz: [0, 0, 0.1]}\n\
         joint_properties:\n  shoulder_pan_joint: {tau_max: 100, limits: [-90, 90]}\n",
    );
    let bare = load(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("robots/ur5.xml")
            .to_str()
            .unwrap(),
        None,
    );
    let wrapped = load(wrapper.to_str().unwrap(), None);
    assert_eq!(wrapped.name, "wrapped");
    assert_eq!(wrapped.gravity, Vector3::new(0.0, 0.0, -9.8));
    assert_eq!(wrapped.joints[0].tau_max, Some(100.0));
    let (lo, hi) = wrapped.joints[0].limits.unwrap();
    assert!(
        (lo + std::f64::consts::FRAC_PI_2).abs() < 1e-12 && (hi - std::f64::consts::FRAC_PI_2).abs() < 1e-12
    );
    assert_eq!(wrapped.joints[1].tau_max, bare.joints[1].tau_max);
    let q = "10,-60,45,-30,80,20";
    let w = torques(
        &wrapper,
        &format!("--q {q} --frame tool --force fz=20 --no-gravity"),
    );
    let b = torques(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("robots/ur5.xml")
            .as_path(),
        &format!("--q {q} --frame tool --force fz=20 --no-gravity"),
    );
    // The same push 0.1 m further along z: no moment about z, so the torques are equal
    // up to the moment arm, which for a force along the offset itself is zero.
    for k in 1..=6 {
        let name = format!("tau{k}");
        assert!(
            (field(&w, &name) - field(&b, &name)).abs() < 1e-9,
            "{name}: {w} vs {b}"
        );
    }
    let wx = torques(
        &wrapper,
        &format!("--q {q} --frame tool --force fx=20 --no-gravity"),
    );
    let bx = torques(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("robots/ur5.xml")
            .as_path(),
        &format!("--q {q} --frame tool --force fx=20,my=2 --no-gravity"),
    );
    for k in 1..=6 {
        let name = format!("tau{k}");
        assert!(
            (field(&wx, &name) - field(&bx, &name)).abs() < 1e-9,
            "{name}: {wx} vs {bx}"
        );
    }
    let both = write(dir.path(), "both.yaml", "name: x\nurdf: a.urdf\nmjcf: ur5.xml\n");
    assert!(error(&["check", "--robot", both.to_str().unwrap()]).contains("`urdf:` or `mjcf:`, not both"));
    let wrong = write(dir.path(), "wrong.yaml", "name: x\nurdf: ur5.xml\n");
    assert!(error(&["check", "--robot", wrong.to_str().unwrap()]).contains("wrap it with `mjcf:`"));
}

//! URDF files as they come from robot-description packages: everything statics does not
//! use is ignored, what it uses is checked with its line, the format is told from the
//! content, the tool link is chosen by stated rules, and hostile files are refused quickly.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;
use common::{field, json, run};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// A two-link vertical arm; `extra` goes inside the first link, `top` beside the links.
fn arm(extra: &str, top: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
<robot name="two" xmlns:xacro="http://www.ros.org/wiki/xacro">
  {top}
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="100" velocity="1"/>
  </joint>
  <link name="l1">
    {extra}
    <inertial><origin xyz="0.5 0 0"/><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="1 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="100" velocity="1"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0.25 0 0"/><mass value="1"/></inertial>
  </link>
</robot>
"#
    )
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn tau(path: &Path) -> (f64, f64) {
    let v = json(&[
        "torques",
        "--robot",
        path.to_str().unwrap(),
        "--q",
        "0,0",
        "--format",
        "json",
    ]);
    (field(&v, "tau1"), field(&v, "tau2"))
}

fn error(args: &[&str]) -> String {
    let out = run(args);
    assert_eq!(out.code, 1, "{}", out.stderr);
    assert_eq!(out.stderr.lines().count(), 1, "{}", out.stderr);
    out.stderr
}

#[test]
fn what_statics_does_not_use_never_refuses_a_file() {
    let dir = tempfile::tempdir().unwrap();
    let plain = write(dir.path(), "plain.urdf", &arm("", ""));
    // Held along +x with gravity along -z and the axes along +y: weight m g at distance d
    // turns the link by (d, 0, 0) x (0, 0, -m g) = +m g d about y, so holding it takes
    // -m g d: tau2 = -1 * 0.25 g, tau1 = -(2 * 0.5 + 1 * 1.25) g.
    let (t1, t2) = tau(&plain);
    let g = 9.81;
    assert!((t1 + (2.0 * 0.5 + 1.25) * g).abs() < 1e-9, "{t1}");
    assert!((t2 + 0.25 * g).abs() < 1e-9, "{t2}");
    let visual = r#"<visual><origin xyz="nan 0 0"/><geometry><mesh filename="package://x.dae"/></geometry>
        <material><texture/></material></visual>
        <collision><geometry><box size="a b c"/></geometry></collision>"#;
    let top = r#"<material name="grey"><texture/></material>
        <gazebo reference="l1"><plugin name="p"><deep><deeper x="1"/></deep></plugin></gazebo>
        <transmission name="t"><type>x</type><joint name="j1"/></transmission>
        <ros2_control name="r" type="system"><hardware><plugin>h</plugin></hardware></ros2_control>
        <!-- <joint name="commented" type="ball"/> -->"#;
    let noisy = write(dir.path(), "noisy.urdf", &arm(visual, top));
    assert_eq!(tau(&noisy), (t1, t2));
}

#[test]
fn what_statics_uses_is_checked_with_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let text = arm("", "").replace(r#"<mass value="1"/>"#, r#"<mass value="one"/>"#);
    let p = write(dir.path(), "bad-mass.urdf", &text);
    let e = error(&["check", "--robot", p.to_str().unwrap()]);
    assert!(e.contains("bad-mass.urdf:18:39:"), "{e}");
    assert!(
        e.contains(r#"<mass> in <inertial> of link 'l2': value="one" must be a finite number"#),
        "{e}"
    );
    // A second <origin> (seen in a published xArm7 description) is ambiguous.
    let text = arm("", "").replace(
        r#"<origin xyz="1 0 0"/>"#,
        "<origin xyz=\"1 0 0\"/>\n    <origin xyz=\"0 0 1\"/>",
    );
    let p = write(dir.path(), "two-origins.urdf", &text);
    let e = error(&["check", "--robot", p.to_str().unwrap()]);
    assert!(
        e.contains("two-origins.urdf:16:5: joint 'j2' has a second <origin> here"),
        "{e}"
    );
    let text = arm("", "").replace(r#"<link name="l2">"#, "<link>");
    let p = write(dir.path(), "nameless.urdf", &text);
    let e = error(&["check", "--robot", p.to_str().unwrap()]);
    assert!(
        e.contains("nameless.urdf:17:3: <link> of robot 'two' has no name=\"...\""),
        "{e}"
    );
}

#[test]
fn the_format_comes_from_the_content() {
    let dir = tempfile::tempdir().unwrap();
    let reference = tau(&write(dir.path(), "arm.urdf", &arm("", "")));
    assert_eq!(tau(&write(dir.path(), "arm.xml", &arm("", ""))), reference);
    assert_eq!(tau(&write(dir.path(), "arm", &arm("", ""))), reference);
    let xacro = arm("", r#"<xacro:property name="l" value="1"/>"#);
    let p = write(dir.path(), "arm.urdf.xacro", &xacro);
    let e = error(&["check", "--robot", p.to_str().unwrap()]);
    assert!(e.contains("expand it first, e.g. `xacro "), "{e}");
    assert!(e.contains("statics never runs xacro"), "{e}");
    // An MJCF model is read as one, whatever its name, and `urdf:` does not wrap it.
    let p = write(dir.path(), "model", "<mujoco model='m'><worldbody/></mujoco>\n");
    let e = error(&["check", "--robot", p.to_str().unwrap()]);
    assert!(e.contains("no body hangs from 'world'"), "{e}");
    let w = write(dir.path(), "wm.yaml", "name: w\nurdf: model\n");
    let e = error(&["check", "--robot", w.to_str().unwrap()]);
    assert!(
        e.contains("MuJoCo (MJCF) model: wrap it with `mjcf:`, not `urdf:`"),
        "{e}"
    );
    // A wrapper that names a xacro file says the same.
    let w = write(dir.path(), "w.yaml", "name: w\nurdf: arm.urdf.xacro\n");
    let e = error(&["check", "--robot", w.to_str().unwrap()]);
    assert!(e.contains("expand it first"), "{e}");
}

/// A tree: base -j1(rev)- a -j2(rev)- b, with leaves hung below as `leaves` says (name,
/// parent, type).
fn tree(leaves: &[(&str, &str, &str)]) -> String {
    let mut s = String::from(
        r#"<robot name="t"><link name="base"/><link name="a"/><link name="b"/>
<joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
<joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>
"#,
    );
    for (name, parent, kind) in leaves {
        s += &format!(
            "<link name=\"{name}\"/><joint name=\"to_{name}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{name}\"/><origin xyz=\"0.1 0 0\"/><axis xyz=\"0 0 1\"/></joint>\n"
        );
    }
    s + "</robot>\n"
}

fn tip_of(path: &Path) -> (String, String) {
    let v = json(&["check", "--robot", path.to_str().unwrap(), "--format", "json"]);
    (
        v["tip"].as_str().unwrap().into(),
        v["tip_rule"].as_str().unwrap().into(),
    )
}

#[test]
fn the_tool_link_is_chosen_by_stated_rules() {
    let dir = tempfile::tempdir().unwrap();
    // The ROS-Industrial layout: a fixed `base` frame off the root and tool0 at the end.
    let p = write(
        dir.path(),
        "rosi.urdf",
        &tree(&[("base_frame", "base", "fixed"), ("tool0", "b", "fixed")]),
    );
    let (tip, rule) = tip_of(&p);
    assert_eq!(tip, "tool0");
    assert!(rule.contains("tool flange"), "{rule}");
    // The leaf with the most movable joints above it.
    let p = write(
        dir.path(),
        "most.urdf",
        &tree(&[("camera", "a", "fixed"), ("c", "b", "revolute")]),
    );
    assert_eq!(tip_of(&p).0, "c");
    // Tied leaves that all hang by fixed joints from b: b.
    let p = write(
        dir.path(),
        "fixed-tie.urdf",
        &tree(&[("ee", "b", "fixed"), ("ee_kuka", "b", "fixed")]),
    );
    let (tip, rule) = tip_of(&p);
    assert_eq!(tip, "b");
    assert!(rule.contains("hang from by fixed joints (ee, ee_kuka)"), "{rule}");
    let text = std::process::Command::new(assert_cmd::cargo::cargo_bin("statics"))
        .args(["check", "--robot", p.to_str().unwrap()])
        .output()
        .unwrap();
    let text = String::from_utf8(text.stdout).unwrap();
    assert!(text.contains("\ntip: the link that the 2 leaves"), "{text}");
    // Two fingers that move: a real tie, listed.
    let p = write(
        dir.path(),
        "fingers.urdf",
        &tree(&[("left", "b", "prismatic"), ("right", "b", "prismatic")]),
    );
    let e = error(&["check", "--robot", p.to_str().unwrap()]);
    assert!(
        e.contains("no single tool link: 2 leaves tie with 3 movable joints above each (left, right): choose the tool link with --tip (or `tip:` in a YAML wrapper): --tip b, the link they all hang from, or one of them"),
        "{e}"
    );
    // Fingers on a hand fixed to the flange: the hand is proposed.
    let p = write(
        dir.path(),
        "hand.urdf",
        &tree(&[
            ("hand", "b", "fixed"),
            ("left", "hand", "prismatic"),
            ("right", "hand", "prismatic"),
        ]),
    );
    let e = error(&["check", "--robot", p.to_str().unwrap()]);
    assert!(e.contains("--tip hand, the link they all hang from"), "{e}");
    // Leaves fixed below a plate and a gripper: the deepest link they share, not the topmost.
    let p = write(
        dir.path(),
        "deep-tie.urdf",
        &tree(&[
            ("plate", "b", "fixed"),
            ("grip", "plate", "fixed"),
            ("l", "grip", "fixed"),
            ("r", "grip", "fixed"),
        ]),
    );
    let (tip, rule) = tip_of(&p);
    assert_eq!(tip, "grip", "{rule}");
    assert!(rule.contains("the deepest they share"), "{rule}");
}

/// Conventional end-effector names come after tool0 and before the leaf rules, in their
/// order, matched whole or as an `_`-suffix, ignoring case; two links with the same name tie.
#[test]
fn conventional_end_effector_names_choose_the_tip() {
    let dir = tempfile::tempdir().unwrap();
    // A camera leaf ties with the end-effector leaf by the leaf rule (both fixed to b).
    let p = write(
        dir.path(),
        "gen3-like.urdf",
        &tree(&[
            ("bracelet", "b", "fixed"),
            ("end_effector_link", "bracelet", "fixed"),
            ("camera", "b", "fixed"),
        ]),
    );
    let (tip, rule) = tip_of(&p);
    assert_eq!(tip, "end_effector_link");
    assert!(rule.contains("'end_effector_link'"), "{rule}");
    // A moving leaf has more joints above it, but the TCP is named.
    let p = write(
        dir.path(),
        "tcp.urdf",
        &tree(&[("Link_TCP", "b", "fixed"), ("finger", "b", "revolute")]),
    );
    assert_eq!(tip_of(&p).0, "Link_TCP");
    // The order of the names decides, not the depth.
    let p = write(
        dir.path(),
        "order.urdf",
        &tree(&[("ee_link", "b", "fixed"), ("x_end_effector_link", "a", "fixed")]),
    );
    assert_eq!(tip_of(&p).0, "x_end_effector_link");
    // A name inside a word is no match: `mytcp` is an ordinary leaf.
    let p = write(dir.path(), "word.urdf", &tree(&[("mytcp", "b", "fixed")]));
    assert!(tip_of(&p).1.contains("only leaf"));
    // Two grippers' tool frames tie.
    let p = write(
        dir.path(),
        "pr2-like.urdf",
        &tree(&[("l_tool_frame", "b", "fixed"), ("r_tool_frame", "a", "fixed")]),
    );
    let e = error(&["check", "--robot", p.to_str().unwrap()]);
    assert!(
        e.contains("no single tool link: 2 links carry the end-effector name 'tool_frame' (l_tool_frame, r_tool_frame): choose one with --tip"),
        "{e}"
    );
    // tool0 still comes first; a wrong --tip suggests the nearest links.
    let p = write(
        dir.path(),
        "both.urdf",
        &tree(&[("tool0", "b", "fixed"), ("tcp", "b", "fixed")]),
    );
    assert_eq!(tip_of(&p).0, "tool0");
    let e = error(&["check", "--robot", p.to_str().unwrap(), "--tip", "TCP_"]);
    assert!(
        e.contains("--tip: no link named 'TCP_'; did you mean 'tcp'?"),
        "{e}"
    );
}

/// Files built to exhaust a parser are refused within a second, with one short line (the
/// 40,000-leaf file takes 0.3 s in a release build; a debug build is about eight times
/// slower, and CI runs tests side by side, so a debug build is allowed ten seconds).
#[test]
fn hostile_urdfs_are_refused_quickly() {
    let limit = Duration::from_secs(if cfg!(debug_assertions) { 10 } else { 1 });
    let dir = tempfile::tempdir().unwrap();
    let deep = format!(
        "<robot name='d'>{}{}</robot>",
        "<a>".repeat(20_000),
        "</a>".repeat(20_000)
    );
    let many_attributes: String = (0..200_000).map(|k| format!(" a{k}=\"1\"")).collect();
    let wide = format!("<robot name='w'><link name='x'{many_attributes}/></robot>");
    let mut leaves = String::from("<robot name='l'><link name='root'/>");
    for k in 0..40_000 {
        leaves += &format!("<link name='leaf{k}'/><joint name='j{k}' type='revolute'><parent link='root'/><child link='leaf{k}'/></joint>");
    }
    leaves += "</robot>";
    for (name, text, says) in [
        ("deep.urdf", deep, "nested deeper than 256 levels"),
        ("wide.urdf", wide, "more than 256 attributes"),
        (
            "leaves.urdf",
            leaves,
            "40000 leaves tie with 1 movable joints above each (leaf0, leaf1,",
        ),
    ] {
        let p = write(dir.path(), name, &text);
        let start = Instant::now();
        let e = error(&["check", "--robot", p.to_str().unwrap()]);
        assert!(start.elapsed() < limit, "{name}: {:?}", start.elapsed());
        assert!(e.contains(says), "{name}: {e}");
        assert!(e.len() < 400, "{name}: {} bytes", e.len());
    }
}

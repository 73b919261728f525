//! How `check` shows a coupled chain (URDF `<mimic>`): what each joint moves as, and what
//! the coordinates are.

use statics::model::{Follow, Joint, Robot};
use statics::report::{number, table};

/// How a coupled chain joint moves: `q7` for a coordinate's own joint, `-1 x q7 (name) +
/// 0.5000 deg` for one that follows it.
pub fn moves_as(robot: &Robot, joint: &Joint, f: Follow, p: usize) -> String {
    let q = format!("q{}", f.coordinate + 1);
    let coordinate = &robot.joints[f.coordinate];
    if coordinate.name == joint.name {
        return q;
    }
    let mut text = format!("{} x {q} ({})", number(f.multiplier), coordinate.name);
    if f.offset != 0.0 {
        let unit = statics::AngleUnit::Degrees;
        let offset = unit.joint_to_user(joint.kind, f.offset);
        text += &format!(" + {} {}", table::fixed(offset, p), unit.joint_symbol(joint.kind));
    }
    text
}

/// What a coupled chain's user needs beyond the table: how many values --q takes, and each
/// coupled coordinate's range (its joints' limits together).
pub fn text(robot: &Robot, p: usize) -> String {
    let Some(c) = &robot.coupling else {
        return String::new();
    };
    let followers = robot.followers();
    let mut text = format!(
        "\ncoupled ({}): {followers} joint{} of the chain follow{} another, so --q takes {} values, one per \
         number in the joint column\n",
        c.written_as,
        if followers == 1 { "" } else { "s" },
        if followers == 1 { "s" } else { "" },
        robot.dof()
    );
    for (i, j) in robot.joints.iter().enumerate() {
        // A coordinate is coupled when some other joint of the chain follows it.
        if c.followers(i).any(|(f, _)| f.name != j.name) {
            let range = if j.limits.is_some() {
                super::joint_text::limits_text(j, p)
            } else {
                "unlimited".into()
            };
            text += &format!("q{} {}: range {range}\n", i + 1, j.name);
        }
    }
    for b in &c.branches {
        text += &format!(
            "off the chain: joint {} ({}) moves {} kg of links with q{} (x {}), in G\n",
            b.joint.name,
            b.joint.kind.name(),
            table::fixed(b.joint.mass, p),
            b.follow.coordinate + 1,
            b.follow.multiplier
        );
    }
    text
}

//! The parts of a URDF document that statics uses, read straight from the XML tree: each
//! link's name and `<inertial>` (mass and centre of mass), each joint's name, type, parent,
//! child, `<origin>`, `<axis>`, `<limit>` and `<mimic>`. Everything else (visual,
//! collision, material, gazebo, transmission, ros2_control, sensors) is never looked at,
//! so it can never refuse a file; what is read is checked strictly, with its line.

use crate::error::{Error, Result};
use crate::load::xml::Skimmed;
use crate::model::transform::placement;
use nalgebra::Isometry3;
use roxmltree::{Document, Node};

/// A link and its mass, if it states one.
pub struct Link<'a> {
    pub name: &'a str,
    /// Mass (kg) and centre of mass in the link frame; `None` without `<inertial>`.
    pub inertial: Option<(f64, [f64; 3])>,
}

/// How a URDF joint moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    /// `floating` or `planar`: accepted off the chain (held still), refused on it.
    Unsupported(&'static str),
}

impl Kind {
    /// True for joints that become coordinates of the chain.
    pub fn is_movable(self) -> bool {
        matches!(self, Kind::Revolute | Kind::Continuous | Kind::Prismatic)
    }
}

/// A joint's `<limit>` attributes, each only if written.
#[derive(Debug, Clone, Copy, Default)]
pub struct WrittenLimit {
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    pub effort: Option<f64>,
}

/// A joint as written.
pub struct UrdfJoint<'a> {
    pub name: &'a str,
    pub kind: Kind,
    pub parent: &'a str,
    pub child: &'a str,
    pub origin: Isometry3<f64>,
    pub axis: [f64; 3],
    pub limit: Option<WrittenLimit>,
    /// `<mimic>`: this joint follows another in the robot.
    pub mimic: Option<Mimic<'a>>,
    /// Byte offset of the joint element, for messages about it (the line is counted only
    /// when there is something to say).
    pub at: usize,
}

/// `<mimic joint multiplier offset>`: the joint's value is `multiplier * q_joint + offset`.
#[derive(Debug, Clone, Copy)]
pub struct Mimic<'a> {
    pub joint: &'a str,
    pub multiplier: f64,
    pub offset: f64,
    /// Byte offset of the element.
    pub at: usize,
}

/// The robot's name, links and joints, in file order.
pub struct Description<'a> {
    pub name: &'a str,
    pub links: Vec<Link<'a>>,
    pub joints: Vec<UrdfJoint<'a>>,
}

/// Reads a `<robot>` document.
pub fn description<'a>(doc: &'a Document, skimmed: &Skimmed, source: &str) -> Result<Description<'a>> {
    let root = doc.root_element();
    let err = |node: Node, message: String| skimmed.error_at(source, node, message);
    if root.tag_name().name() != "robot" {
        return Err(err(
            root,
            format!("the top element is <{}>, not <robot>", root.tag_name().name()),
        ));
    }
    let mut out = Description {
        name: root.attribute("name").unwrap_or(""),
        links: Vec::new(),
        joints: Vec::new(),
    };
    for node in root.children().filter(Node::is_element) {
        match node.tag_name().name() {
            "link" => out.links.push(link(node, &err)?),
            "joint" => out.joints.push(joint(node, &err)?),
            _ => {}
        }
    }
    Ok(out)
}

type ErrAt<'e> = dyn Fn(Node, String) -> Error + 'e;

/// What a node is, for messages: `<origin> of joint 'elbow'`.
fn describe(node: Node) -> String {
    let tag = node.tag_name().name();
    let mut owner = node.parent_element();
    // `<origin>` of an `<inertial>` is named after the link.
    let mut via = String::new();
    if let Some(p) = owner.filter(|p| p.has_tag_name("inertial")) {
        via = " in <inertial>".into();
        owner = p.parent_element();
    }
    match owner {
        Some(p) => {
            let name = p.attribute("name").map(|n| format!(" '{n}'")).unwrap_or_default();
            format!("<{tag}>{via} of {}{name}", p.tag_name().name())
        }
        None => format!("<{tag}>"),
    }
}

/// The one child element called `tag`, if any; a second one is ambiguous.
fn only_child<'a, 'i>(node: Node<'a, 'i>, tag: &str, err: &ErrAt) -> Result<Option<Node<'a, 'i>>> {
    let mut found = node.children().filter(|c| c.has_tag_name(tag));
    let first = found.next();
    if let Some(second) = found.next() {
        let owner = node
            .attribute("name")
            .map(|n| format!(" '{n}'"))
            .unwrap_or_default();
        return Err(err(
            second,
            format!(
                "{}{owner} has a second <{tag}> here: it is ambiguous which one holds",
                node.tag_name().name()
            ),
        ));
    }
    Ok(first)
}

/// An attribute's numbers, strictly: exactly `N` finite numbers.
fn numbers<const N: usize>(node: Node, attr: &str, err: &ErrAt) -> Result<Option<[f64; N]>> {
    let Some(text) = node.attribute(attr) else {
        return Ok(None);
    };
    let mut out = [0.0; N];
    let mut words = text.split_whitespace();
    let ok = out.iter_mut().all(|slot| {
        let v = words.next().and_then(|w| w.parse::<f64>().ok());
        v.filter(|v| v.is_finite()).map(|v| *slot = v).is_some()
    }) && words.next().is_none();
    if !ok {
        let what = if N == 1 {
            "a finite number".to_string()
        } else {
            format!("{N} finite numbers")
        };
        let shown: String = text.chars().take(40).flat_map(char::escape_default).collect();
        return Err(err(
            node,
            format!("{}: {attr}=\"{shown}\" must be {what}", describe(node)),
        ));
    }
    Ok(Some(out))
}

fn required<'a>(node: Node<'a, '_>, attr: &str, err: &ErrAt) -> Result<&'a str> {
    node.attribute(attr)
        .ok_or_else(|| err(node, format!("{} has no {attr}=\"...\"", describe(node))))
}

/// `<origin xyz rpy>`, both optional (zeros).
fn origin(node: Option<Node>, err: &ErrAt) -> Result<Isometry3<f64>> {
    let Some(node) = node else {
        return Ok(Isometry3::identity());
    };
    let xyz = numbers::<3>(node, "xyz", err)?.unwrap_or_default();
    let rpy = numbers::<3>(node, "rpy", err)?.unwrap_or_default();
    Ok(placement(xyz, rpy))
}

fn link<'a>(node: Node<'a, '_>, err: &ErrAt) -> Result<Link<'a>> {
    let name = required(node, "name", err)?;
    let inertial = match only_child(node, "inertial", err)? {
        None => None,
        Some(inertial) => {
            let com = match only_child(inertial, "origin", err)? {
                Some(o) => numbers::<3>(o, "xyz", err)?.unwrap_or_default(),
                None => [0.0; 3],
            };
            let Some(mass) = only_child(inertial, "mass", err)? else {
                return Err(err(
                    inertial,
                    format!("<inertial> of link '{name}' has no <mass>"),
                ));
            };
            let [m] = numbers::<1>(mass, "value", err)?
                .ok_or_else(|| err(mass, format!("{} has no value=\"...\"", describe(mass))))?;
            if m < 0.0 {
                return Err(err(mass, format!("{}: mass {m} is negative", describe(mass))));
            }
            Some((m, com))
        }
    };
    Ok(Link { name, inertial })
}

fn joint<'a>(node: Node<'a, '_>, err: &ErrAt) -> Result<UrdfJoint<'a>> {
    let name = required(node, "name", err)?;
    let kind = match node.attribute("type") {
        Some("revolute") => Kind::Revolute,
        Some("continuous") => Kind::Continuous,
        Some("prismatic") => Kind::Prismatic,
        Some("fixed") => Kind::Fixed,
        Some("floating") => Kind::Unsupported("floating"),
        Some("planar") => Kind::Unsupported("planar"),
        Some(t) => {
            let t: String = t.chars().take(24).flat_map(char::escape_default).collect();
            return Err(err(node, format!("joint '{name}' has unknown type '{t}'")));
        }
        None => return Err(err(node, format!("joint '{name}' has no type"))),
    };
    let link_of = |tag: &str| -> Result<&'a str> {
        let Some(n) = only_child(node, tag, err)? else {
            return Err(err(node, format!("joint '{name}' has no <{tag}>")));
        };
        required(n, "link", err)
    };
    let (parent, child) = (link_of("parent")?, link_of("child")?);
    let origin = origin(only_child(node, "origin", err)?, err)?;
    let axis = match only_child(node, "axis", err)? {
        Some(a) => numbers::<3>(a, "xyz", err)?.unwrap_or([1.0, 0.0, 0.0]),
        None => [1.0, 0.0, 0.0],
    };
    let limit = match only_child(node, "limit", err)? {
        None => None,
        Some(l) => {
            let get = |a: &str| numbers::<1>(l, a, err).map(|v| v.map(|[x]| x));
            numbers::<1>(l, "velocity", err)?;
            Some(WrittenLimit {
                lower: get("lower")?,
                upper: get("upper")?,
                effort: get("effort")?,
            })
        }
    };
    let mimic = match only_child(node, "mimic", err)? {
        Some(m) => {
            let multiplier = numbers::<1>(m, "multiplier", err)?.map_or(1.0, |[v]| v);
            if multiplier == 0.0 {
                return Err(err(
                    m,
                    format!(
                        "{} has multiplier=\"0\": the joint would not move; make it fixed",
                        describe(m)
                    ),
                ));
            }
            Some(Mimic {
                joint: required(m, "joint", err)?,
                multiplier,
                offset: numbers::<1>(m, "offset", err)?.map_or(0.0, |[v]| v),
                at: m.range().start,
            })
        }
        None => None,
    };
    Ok(UrdfJoint {
        name,
        kind,
        parent,
        child,
        origin,
        axis,
        limit,
        mimic,
        at: node.range().start,
    })
}

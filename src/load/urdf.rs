//! URDF robots: the tree of links read with urdf-rs, checked with positions by roxmltree
//! (which also tells a missing `<inertial>` from a zero one, since urdf-rs fills in zeros),
//! then reduced to the serial chain from the root link to the tip link. Fixed joints fold
//! into placements; every link's mass is carried by the joint that moves it, including links
//! on branches off the path (held at their zero position) and links beyond the tip.

use crate::error::{Error, Result};
use crate::model::transform::placement;
use crate::model::{unit_axis, ChainEnds, Joint, JointKind, Robot, TaskSpace};
use nalgebra::{Isometry3, Point3, Vector3};
use std::collections::{HashMap, HashSet};

/// Which part of the tree becomes the chain.
#[derive(Debug, Clone, Default)]
pub struct ChainChoice {
    /// The tool link; default: the single leaf of the tree.
    pub tip: Option<String>,
    /// The base link; default: the root of the tree.
    pub root: Option<String>,
}

/// A model and what the user should hear about how it was built.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The model.
    pub robot: Robot,
    /// One sentence each, e.g. links taken as massless.
    pub warnings: Vec<String>,
}

/// Facts that urdf-rs does not keep: which links have `<inertial>`, which joints state
/// their limits and effort.
#[derive(Default)]
struct Presence {
    inertial: HashSet<String>,
    limits: HashMap<String, WrittenLimit>,
}

/// A joint's `<limit>` attributes, each only if written.
#[derive(Debug, Clone, Copy)]
struct WrittenLimit {
    lower: Option<f64>,
    upper: Option<f64>,
    effort: Option<f64>,
}

fn err_at(source: &str, doc: &roxmltree::Document, node: roxmltree::Node, message: String) -> Error {
    let pos = doc.text_pos_at(node.range().start);
    Error::Parse {
        location: format!("{source}:{}:{}", pos.row, pos.col),
        message,
    }
}

/// What a node is, for messages: `<origin> of joint 'elbow'`.
fn describe(node: roxmltree::Node) -> String {
    let tag = node.tag_name().name();
    match node.parent_element() {
        Some(p) => {
            let owner = p.attribute("name").map(|n| format!(" '{n}'")).unwrap_or_default();
            format!("<{tag}> of {}{owner}", p.tag_name().name())
        }
        None => format!("<{tag}>"),
    }
}

/// Numbers in an attribute, strictly: every word must be a finite number.
fn numbers(text: &str, count: usize) -> Option<Vec<f64>> {
    let v: Vec<f64> = text
        .split_whitespace()
        .map(|w| w.parse::<f64>().ok())
        .collect::<Option<_>>()?;
    (v.len() == count && v.iter().all(|x| x.is_finite())).then_some(v)
}

/// Well-formed XML, a `<robot>` root, finite numbers everywhere, supported joint types.
fn check(text: &str, source: &str) -> Result<Presence> {
    let doc = roxmltree::Document::parse(text).map_err(|e| {
        let pos = e.pos();
        Error::Parse {
            location: format!("{source}:{}:{}", pos.row, pos.col),
            message: format!("not well-formed XML: {e}"),
        }
    })?;
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(err_at(
            source,
            &doc,
            root,
            format!("the top element is <{}>, not <robot>", root.tag_name().name()),
        ));
    }
    let mut presence = Presence::default();
    for node in doc.descendants().filter(|n| n.is_element()) {
        let tag = node.tag_name().name();
        let attrs: &[(&str, usize)] = match tag {
            "origin" => &[("xyz", 3), ("rpy", 3)],
            "axis" => &[("xyz", 3)],
            "mass" => &[("value", 1)],
            "limit" => &[("lower", 1), ("upper", 1), ("effort", 1), ("velocity", 1)],
            _ => &[],
        };
        for (attr, count) in attrs {
            if let Some(v) = node.attribute(*attr) {
                if numbers(v, *count).is_none() {
                    let what = if *count == 1 {
                        "a finite number".to_string()
                    } else {
                        format!("{count} finite numbers")
                    };
                    return Err(err_at(
                        source,
                        &doc,
                        node,
                        format!("{}: {attr}=\"{v}\" must be {what}", describe(node)),
                    ));
                }
            }
        }
        if tag == "mass" {
            if let Some(m) = node.attribute("value").and_then(|v| numbers(v, 1)) {
                if m[0] < 0.0 {
                    return Err(err_at(
                        source,
                        &doc,
                        node,
                        format!("{}: mass {} is negative", describe(node), m[0]),
                    ));
                }
            }
        }
        if tag == "link" && node.parent_element() == Some(root) {
            if let Some(name) = node.attribute("name") {
                if node.children().any(|c| c.has_tag_name("inertial")) {
                    presence.inertial.insert(name.to_string());
                }
            }
        }
        if tag == "joint" && node.parent_element() == Some(root) {
            let name = node.attribute("name").unwrap_or("");
            match node.attribute("type") {
                Some("revolute" | "continuous" | "prismatic" | "fixed") => {}
                Some(t @ ("floating" | "planar" | "spherical")) => {
                    return Err(err_at(
                        source,
                        &doc,
                        node,
                        format!("joint '{name}' is {t}: only revolute, continuous, prismatic and fixed joints form a serial arm"),
                    ))
                }
                Some(t) => return Err(err_at(source, &doc, node, format!("joint '{name}' has unknown type '{t}'"))),
                None => return Err(err_at(source, &doc, node, format!("joint '{name}' has no type"))),
            }
            if let Some(limit) = node.children().find(|c| c.has_tag_name("limit")) {
                let get = |a: &str| limit.attribute(a).and_then(|v| numbers(v, 1)).map(|v| v[0]);
                let written = WrittenLimit {
                    lower: get("lower"),
                    upper: get("upper"),
                    effort: get("effort"),
                };
                presence.limits.insert(name.to_string(), written);
            }
        }
    }
    Ok(presence)
}

fn pose(p: &urdf_rs::Pose) -> Isometry3<f64> {
    placement(p.xyz.0, p.rpy.0)
}

/// The link tree of a URDF: every link, each child link's joint, each link's child joints.
struct Tree<'u> {
    links: HashMap<&'u str, &'u urdf_rs::Link>,
    parent_of: HashMap<&'u str, &'u urdf_rs::Joint>,
    children: HashMap<&'u str, Vec<&'u urdf_rs::Joint>>,
    root: &'u str,
}

impl<'u> Tree<'u> {
    /// Indexes the links and joints, refusing duplicates, dangling names, several roots and
    /// cycles.
    fn new(urdf: &'u urdf_rs::Robot, model_err: &dyn Fn(String) -> Error) -> Result<Tree<'u>> {
        let mut links: HashMap<&str, &urdf_rs::Link> = HashMap::new();
        for l in &urdf.links {
            if links.insert(l.name.as_str(), l).is_some() {
                return Err(model_err(format!("link '{}' is defined twice", l.name)));
            }
        }
        if links.is_empty() {
            return Err(model_err("the URDF has no links".into()));
        }
        let mut parent_of: HashMap<&str, &urdf_rs::Joint> = HashMap::new();
        let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
        let mut joint_names = HashSet::new();
        for j in &urdf.joints {
            if !joint_names.insert(j.name.as_str()) {
                return Err(model_err(format!("joint '{}' is defined twice", j.name)));
            }
            for (role, link) in [("parent", &j.parent.link), ("child", &j.child.link)] {
                if !links.contains_key(link.as_str()) {
                    return Err(model_err(format!(
                        "joint '{}' names {role} link '{link}', which is not defined",
                        j.name
                    )));
                }
            }
            if let Some(other) = parent_of.insert(j.child.link.as_str(), j) {
                return Err(model_err(format!(
                    "link '{}' is the child of two joints ('{}' and '{}'): a URDF must be a tree",
                    j.child.link, other.name, j.name
                )));
            }
            children.entry(j.parent.link.as_str()).or_default().push(j);
        }
        let roots: Vec<&str> = urdf
            .links
            .iter()
            .map(|l| l.name.as_str())
            .filter(|n| !parent_of.contains_key(n))
            .collect();
        let root = match roots.as_slice() {
            [r] => *r,
            [] => {
                return Err(model_err(
                    "the joints form a cycle: every link has a parent".into(),
                ))
            }
            many => {
                let names: Vec<String> = many.iter().map(|r| format!("'{r}'")).collect();
                return Err(model_err(format!(
                    "the links do not form one tree: {} have no parent joint",
                    names.join(", ")
                )));
            }
        };
        let tree = Tree {
            links,
            parent_of,
            children,
            root,
        };
        // Every link must hang from the root: a cycle elsewhere leaves links unreachable.
        let reachable = tree.below(root);
        if reachable.len() != tree.links.len() {
            let mut lost: Vec<&str> = tree
                .links
                .keys()
                .copied()
                .filter(|l| !reachable.contains(l))
                .collect();
            lost.sort_unstable();
            return Err(model_err(format!(
                "the joints form a cycle through links {}",
                lost.join(", ")
            )));
        }
        Ok(tree)
    }

    /// `link` and every link below it.
    fn below(&self, link: &'u str) -> HashSet<&'u str> {
        let mut seen = HashSet::new();
        let mut stack = vec![link];
        while let Some(l) = stack.pop() {
            if seen.insert(l) {
                stack.extend(
                    self.children
                        .get(l)
                        .into_iter()
                        .flatten()
                        .map(|j| j.child.link.as_str()),
                );
            }
        }
        seen
    }

    /// The chain's root and tip links: the chosen ones, else the tree's root and its single
    /// leaf below the root.
    fn ends(&self, choice: &ChainChoice, source: &str) -> Result<(&'u str, String)> {
        let no_link = |role: &'static str, name: &str| Error::NoSuchLink {
            source_name: source.to_string(),
            role,
            name: name.to_string(),
        };
        let root = match &choice.root {
            Some(r) => {
                *self
                    .links
                    .get_key_value(r.as_str())
                    .ok_or_else(|| no_link("root", r))?
                    .0
            }
            None => self.root,
        };
        let tip = match &choice.tip {
            Some(t) if self.links.contains_key(t.as_str()) => t.clone(),
            Some(t) => return Err(no_link("tip", t)),
            None => {
                let mut leaves: Vec<&str> = self
                    .below(root)
                    .into_iter()
                    .filter(|l| !self.children.contains_key(l))
                    .collect();
                leaves.sort_unstable();
                match leaves.as_slice() {
                    [one] => one.to_string(),
                    many => {
                        return Err(Error::AmbiguousTip {
                            source_name: source.to_string(),
                            leaves: many.iter().map(|l| l.to_string()).collect(),
                        })
                    }
                }
            }
        };
        Ok((root, tip))
    }

    /// The joints from `root` down to `tip`, in order.
    fn path(
        &self,
        root: &str,
        tip: &str,
        model_err: &dyn Fn(String) -> Error,
    ) -> Result<Vec<&'u urdf_rs::Joint>> {
        let mut path = Vec::new();
        let mut at = tip;
        while at != root {
            let Some(j) = self.parent_of.get(at) else {
                return Err(model_err(format!(
                    "the tip link '{tip}' does not hang from the root link '{root}'"
                )));
            };
            path.push(*j);
            at = j.parent.link.as_str();
        }
        path.reverse();
        Ok(path)
    }
}

/// A path link: its name, the model joint that moves it (None before the first movable
/// joint), and its pose in that joint's moving frame.
type LinkBody<'u> = (&'u str, Option<usize>, Isometry3<f64>);

/// The model joints along `path`: fixed joints fold into the next placement; what is left
/// after the last movable joint is the tool transform.
fn chain<'u>(
    path: &[&'u urdf_rs::Joint],
    root: &'u str,
    presence: &Presence,
    model_err: &dyn Fn(String) -> Error,
) -> Result<(Vec<Joint>, Vec<LinkBody<'u>>, Isometry3<f64>)> {
    let mut joints: Vec<Joint> = Vec::new();
    let mut pending = Isometry3::identity();
    let mut link_body: Vec<LinkBody> = vec![(root, None, Isometry3::identity())];
    for j in path {
        let origin = pose(&j.origin);
        let kind = match j.joint_type {
            urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => JointKind::Revolute,
            urdf_rs::JointType::Prismatic => JointKind::Prismatic,
            _ => {
                pending *= origin;
                let body = link_body.last().and_then(|b| b.1);
                link_body.push((j.child.link.as_str(), body, pending));
                continue;
            }
        };
        let axis = unit_axis(Vector3::from(j.axis.xyz.0)).ok_or_else(|| {
            model_err(format!(
                "joint '{}' has a zero-length axis {:?}",
                j.name, j.axis.xyz.0
            ))
        })?;
        let written = presence.limits.get(&j.name);
        let limits = match (&j.joint_type, written) {
            (urdf_rs::JointType::Continuous, _) => None,
            (
                _,
                Some(WrittenLimit {
                    lower: Some(lo),
                    upper: Some(hi),
                    ..
                }),
            ) if lo < hi => Some((*lo, *hi)),
            _ => None,
        };
        joints.push(Joint {
            name: j.name.clone(),
            kind,
            placement: pending * origin,
            axis,
            mass: 0.0,
            com: Vector3::zeros(),
            limits,
            tau_max: written.and_then(|w| w.effort).filter(|e| *e > 0.0),
        });
        pending = Isometry3::identity();
        link_body.push((
            j.child.link.as_str(),
            Some(joints.len() - 1),
            Isometry3::identity(),
        ));
    }
    Ok((joints, link_body, pending))
}

/// Gives each joint the mass and centre of mass of every link it carries: the path links,
/// and everything hanging off them that is not on the path (branches, and the links beyond
/// the tip), at zero joint values. Returns the carried links that have no `<inertial>`.
fn carry_masses(
    tree: &Tree,
    link_body: &[LinkBody],
    on_path: &HashSet<&str>,
    presence: &Presence,
    joints: &mut [Joint],
) -> Vec<String> {
    let mut bodies: Vec<(f64, Vector3<f64>)> = vec![(0.0, Vector3::zeros()); joints.len()];
    let mut massless = Vec::new();
    let mut stack: Vec<LinkBody> = link_body.to_vec();
    while let Some((name, body, frame)) = stack.pop() {
        if let Some(link) = tree.links.get(name) {
            let m = link.inertial.mass.value;
            if !presence.inertial.contains(name) && body.is_some() {
                massless.push(name.to_string());
            }
            // Links fixed to the root move no joint.
            if let (Some(b), true) = (body, m > 0.0) {
                let c = frame
                    .transform_point(&Point3::from(link.inertial.origin.xyz.0))
                    .coords;
                bodies[b].0 += m;
                bodies[b].1 += c * m;
            }
        }
        for child in tree.children.get(name).into_iter().flatten() {
            let c = child.child.link.as_str();
            if !on_path.contains(c) {
                stack.push((c, body, frame * pose(&child.origin)));
            }
        }
    }
    for (joint, (m, moment)) in joints.iter_mut().zip(&bodies) {
        joint.mass = *m;
        joint.com = if *m > 0.0 { moment / *m } else { Vector3::zeros() };
    }
    massless.sort_unstable();
    massless
}

/// Parses a URDF into the chain from `choice.root` (or the tree's root) to `choice.tip` (or
/// its single leaf). Gravity is the default [0, 0, -9.81] and the task space all six
/// components; a YAML wrapper may set both.
pub fn parse(text: &str, source: &str, choice: &ChainChoice) -> Result<Loaded> {
    let presence = check(text, source)?;
    let urdf = urdf_rs::read_from_string(text).map_err(|e| Error::Parse {
        location: source.to_string(),
        message: format!("not a valid URDF: {e}"),
    })?;
    let model_err = |message: String| Error::Model {
        source_name: source.to_string(),
        message,
    };
    let tree = Tree::new(&urdf, &model_err)?;
    let (root, tip) = tree.ends(choice, source)?;
    let path = tree.path(root, &tip, &model_err)?;
    let on_path: HashSet<&str> = std::iter::once(root)
        .chain(path.iter().map(|j| j.child.link.as_str()))
        .collect();
    let (mut joints, link_body, tool) = chain(&path, root, &presence, &model_err)?;
    let massless = carry_masses(&tree, &link_body, &on_path, &presence, &mut joints);
    if joints.is_empty() {
        return Err(model_err(format!(
            "no revolute, continuous or prismatic joint between '{root}' and '{tip}'"
        )));
    }
    let mut warnings = Vec::new();
    if !massless.is_empty() {
        warnings.push(format!(
            "{source}: no <inertial> on link{} {}: taken as massless",
            if massless.len() == 1 { "" } else { "s" },
            massless.join(", ")
        ));
    }
    let mut robot = Robot {
        name: urdf.name.clone(),
        convention: "urdf".into(),
        description: None,
        joints,
        base: Isometry3::identity(),
        tool,
        gravity: Vector3::new(0.0, 0.0, -9.81),
        task_space: TaskSpace::full(),
        planar: false,
        home: None,
        chain_ends: Some(ChainEnds {
            root: root.to_string(),
            tip,
        }),
    };
    // A URDF names no task space: an arm whose joints all move in one plane acts in that
    // plane's components (a wrapper may choose others).
    if robot.moves_in_plane() {
        robot.task_space = TaskSpace::planar(robot.dof());
    }
    robot.planar = robot.is_planar();
    robot.validate(source)?;
    Ok(Loaded { robot, warnings })
}

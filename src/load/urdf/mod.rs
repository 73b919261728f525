//! URDF robots: the links and joints that statics uses, read from the XML tree
//! (`read`), indexed as a tree whose chain ends are chosen by `tree`, then reduced to
//! the serial chain from the root link to the tip link. Fixed joints fold into placements;
//! every link's mass is carried by the joint that moves it, including links on branches
//! off the path (held at their zero position) and links beyond the tip.

mod read;
mod tree;

use crate::error::{Error, Result};
use crate::load::coupling::{couple, with_branches, Known, Lead, Leads};
use crate::model::{unit_axis, Branch, ChainEnds, Follow, Joint, JointKind, Mount, Robot, TaskSpace};
use nalgebra::{Isometry3, Point3, Vector3};
use read::{Kind, UrdfJoint};
use std::collections::{HashMap, HashSet};
use tree::Tree;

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

/// A path link: its name, the model joint that moves it (None before the first movable
/// joint), and its pose in that joint's moving frame.
type LinkBody<'a> = (&'a str, Option<usize>, Isometry3<f64>);

/// The model joints along `path`: fixed joints fold into the next placement; what is left
/// after the last movable joint is the tool transform.
fn chain<'a>(
    path: &[&UrdfJoint<'a>],
    root: &'a str,
    (skimmed, source): (&crate::load::xml::Skimmed, &str),
    model_err: &dyn Fn(String) -> Error,
) -> Result<(Vec<Joint>, Vec<LinkBody<'a>>, Isometry3<f64>)> {
    let mut joints: Vec<Joint> = Vec::new();
    let mut pending = Isometry3::identity();
    let mut link_body: Vec<LinkBody> = vec![(root, None, Isometry3::identity())];
    for j in path {
        let kind = match j.kind {
            Kind::Revolute | Kind::Continuous => JointKind::Revolute,
            Kind::Prismatic => JointKind::Prismatic,
            Kind::Unsupported(t) => {
                return Err(Error::Parse {
                    location: skimmed.location(source, j.at),
                    message: format!(
                        "joint '{}' is {t}: only revolute, continuous, prismatic and fixed joints form a serial arm",
                        j.name
                    ),
                })
            }
            Kind::Fixed => {
                pending *= j.origin;
                let body = link_body.last().and_then(|b| b.1);
                link_body.push((j.child, body, pending));
                continue;
            }
        };
        let axis = unit_axis(Vector3::from(j.axis))
            .ok_or_else(|| model_err(format!("joint '{}' has a zero-length axis {:?}", j.name, j.axis)))?;
        let (_, limits, tau_max) = motion_of(j);
        joints.push(Joint {
            name: j.name.to_string(),
            kind,
            placement: pending * j.origin,
            axis,
            mass: 0.0,
            com: Vector3::zeros(),
            limits,
            tau_max,
            tau_min: None,
            drive: Default::default(),
        });
        pending = Isometry3::identity();
        link_body.push((j.child, Some(joints.len() - 1), Isometry3::identity()));
    }
    Ok((joints, link_body, pending))
}

/// A movable joint's kind, limits (none for continuous joints, or when not both written
/// with lower < upper) and effort limit.
fn motion_of(j: &UrdfJoint) -> (JointKind, Option<(f64, f64)>, Option<f64>) {
    let written = j.limit.unwrap_or_default();
    let limits = match (j.kind, written.lower, written.upper) {
        (Kind::Continuous, ..) => None,
        (_, Some(lo), Some(hi)) if lo < hi => Some((lo, hi)),
        _ => None,
    };
    let kind = match j.kind {
        Kind::Prismatic => JointKind::Prismatic,
        _ => JointKind::Revolute,
    };
    (kind, limits, written.effort.filter(|e| *e > 0.0))
}

/// Gives each joint the mass and centre of mass of every link it carries: the path links,
/// and everything hanging off them that is not on the path (branches, and the links beyond
/// the tip), at zero joint values, except below a joint that `follow_of` says moves with
/// the coordinates: that joint is a [`Branch`] and carries its own links. Returns the
/// carried links that have no `<inertial>`, and the branches (parents first).
fn carry_masses(
    tree: &Tree,
    link_body: &[LinkBody],
    on_path: &HashSet<&str>,
    joints: &mut [Joint],
    follow_of: &dyn Fn(&str) -> Option<Follow>,
) -> (Vec<String>, Vec<Branch>) {
    let mut bodies: Vec<(f64, Vector3<f64>)> = vec![(0.0, Vector3::zeros()); joints.len()];
    let mut branches: Vec<Branch> = Vec::new();
    let mut branch_bodies: Vec<(f64, Vector3<f64>)> = Vec::new();
    let mut massless = Vec::new();
    let mut stack: Vec<(&str, Mount, Isometry3<f64>)> = link_body
        .iter()
        .map(|(name, body, frame)| (*name, body.map_or(Mount::Base, Mount::Chain), *frame))
        .collect();
    while let Some((name, mount, frame)) = stack.pop() {
        if let Some(link) = tree.links.get(name) {
            let into = match mount {
                // Links fixed to the root move no joint.
                Mount::Base => None,
                Mount::Chain(b) => Some(&mut bodies[b]),
                Mount::Branch(k) => Some(&mut branch_bodies[k]),
            };
            match (link.inertial, into) {
                (None, Some(_)) => massless.push(name.to_string()),
                (Some((m, com)), Some(into)) if m > 0.0 => {
                    let c = frame.transform_point(&Point3::from(com)).coords;
                    into.0 += m;
                    into.1 += c * m;
                }
                _ => {}
            }
        }
        for child in tree.children.get(name).into_iter().flatten() {
            if on_path.contains(child.child) {
                continue;
            }
            let axis = unit_axis(Vector3::from(child.axis));
            match (child.kind.is_movable(), follow_of(child.name), axis) {
                (true, Some(follow), Some(axis)) => {
                    let (kind, ..) = motion_of(child);
                    branches.push(Branch {
                        mount,
                        joint: Joint {
                            name: child.name.to_string(),
                            kind,
                            placement: frame * child.origin,
                            axis,
                            mass: 0.0,
                            com: Vector3::zeros(),
                            limits: None,
                            tau_max: None,
                            tau_min: None,
                            drive: Default::default(),
                        },
                        follow,
                    });
                    branch_bodies.push((0.0, Vector3::zeros()));
                    stack.push((
                        child.child,
                        Mount::Branch(branches.len() - 1),
                        Isometry3::identity(),
                    ));
                }
                _ => stack.push((child.child, mount, frame * child.origin)),
            }
        }
    }
    let branch_joints = branches.iter_mut().map(|b| &mut b.joint);
    for (joint, (m, moment)) in joints
        .iter_mut()
        .chain(branch_joints)
        .zip(bodies.iter().chain(&branch_bodies))
    {
        joint.mass = *m;
        joint.com = if *m > 0.0 { moment / *m } else { Vector3::zeros() };
    }
    massless.sort_unstable();
    (massless, branches)
}

/// The warning for links without `<inertial>` that the chain carries.
fn massless_warning(source: &str, massless: &[String]) -> Option<String> {
    (!massless.is_empty()).then(|| {
        format!(
            "{source}: no <inertial> on link{} {}: taken as massless",
            if massless.len() == 1 { "" } else { "s" },
            crate::error::name_list(massless)
        )
    })
}

/// The elements [`read`] looks at: links with their `<inertial>`, and joints. Visual and
/// collision geometry, materials, gazebo, transmission and ros2_control blocks are never
/// parsed, which keeps a large description about as cheap to load as a small one.
fn used_by_statics(open: &[&[u8]], name: &[u8]) -> bool {
    match open {
        [] => true,
        [_] => matches!(name, b"link" | b"joint"),
        [_, b"link"] => name == b"inertial",
        [_, b"link", b"inertial"] => matches!(name, b"origin" | b"mass"),
        [_, b"joint"] => matches!(
            name,
            b"origin" | b"parent" | b"child" | b"axis" | b"limit" | b"mimic"
        ),
        _ => true,
    }
}

/// Parses a URDF into the chain from `choice.root` (or the tree's root) to `choice.tip` (or
/// the link the tip rules of `tree` choose). Gravity is the default [0, 0, -9.81] and the
/// task space all six components (the in-plane three for an arm that moves in a plane); a
/// YAML wrapper may set both.
pub fn parse(text: &str, source: &str, choice: &ChainChoice) -> Result<Loaded> {
    let skimmed = crate::load::xml::skim(text, source, &used_by_statics)?;
    let doc = skimmed.parse(source)?;
    let urdf = read::description(&doc, &skimmed, source)?;
    let model_err = |message: String| Error::Model {
        source_name: source.to_string(),
        message,
    };
    let tree = Tree::new(&urdf, &model_err)?;
    let (root, tip, tip_rule) = tree.ends(choice, source)?;
    let path = tree.path(root, &tip, &model_err)?;
    let on_path: HashSet<&str> = std::iter::once(root)
        .chain(path.iter().map(|j| j.child))
        .collect();
    let (joints, link_body, tool) = chain(&path, root, (&skimmed, source), &model_err)?;
    if joints.is_empty() {
        return Err(model_err(format!(
            "no revolute, continuous or prismatic joint between '{root}' and '{tip}'"
        )));
    }
    let mut warnings = Vec::new();
    let (joints, coupling) = {
        let by_name: HashMap<&str, &UrdfJoint> = urdf.joints.iter().map(|j| (j.name, j)).collect();
        let known = |name: &str| {
            by_name.get(name).map(|j| match j.kind.is_movable() {
                true => {
                    let (kind, limits, tau_max) = motion_of(j);
                    Known::Moves(kind, limits, tau_max)
                }
                false => Known::Still,
            })
        };
        let locate = |at: usize| skimmed.location(source, at);
        let leads = Leads {
            tag: "<mimic>",
            of: (urdf.joints.iter())
                .filter_map(|j| {
                    j.mimic.map(|m| {
                        (
                            j.name,
                            Lead {
                                master: m.joint,
                                multiplier: m.multiplier,
                                offset: m.offset,
                                at: m.at,
                            },
                        )
                    })
                })
                .collect(),
            known: &known,
            locate: &locate,
        };
        let (mut joints, mut coupling) = couple(joints, &leads)?;
        let coordinates = joints.clone();
        let follow_of = |name: &str| leads.follow(name, &coordinates);
        let chain = coupling.as_mut().map_or(&mut joints[..], |c| &mut c.chain[..]);
        let (massless, branches) = carry_masses(&tree, &link_body, &on_path, chain, &follow_of);
        warnings.extend(massless_warning(source, &massless));
        let off_chain = (urdf.joints.iter())
            .filter(|j| j.kind.is_movable() && !on_path.contains(j.child))
            .filter(|j| branches.iter().all(|b| b.joint.name != j.name))
            .map(|j| j.name);
        warnings.extend(leads.held_still(source, &joints, off_chain));
        let coupling = with_branches(&joints, coupling, branches, leads.tag);
        (joints, coupling)
    };
    let mut robot = Robot {
        name: urdf.name.to_string(),
        convention: "urdf".into(),
        description: None,
        joints,
        base: Isometry3::identity(),
        tool,
        // URDF's world is z-up (REP 103): its default gravity is a statement, not an omission.
        gravity: Vector3::new(0.0, 0.0, -9.81),
        gravity_default: false,
        task_space: TaskSpace::full(),
        planar: false,
        home: None,
        sensor: None,
        rcc: None,
        coupling,
        chain_ends: Some(ChainEnds {
            root: root.to_string(),
            tip,
            tip_rule,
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

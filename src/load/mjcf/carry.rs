//! What each joint of an MJCF chain carries: the bodies on the path and those hanging off
//! it, at qpos0, except below an off-chain joint that moves with the chain's coordinates
//! (`<equality><joint>`), which becomes a branch carrying its own bodies.

use super::{equality, model_joint, unreferenced, Body, Kind, MjJoint};
use crate::error::{Error, Result};
use crate::load::coupling::{couple, with_branches, Known, Lead, Leads};
use crate::model::{Branch, Coupling, Follow, Joint, JointKind, Mount};
use nalgebra::{Isometry3, Point3, Vector3};
use std::collections::{HashMap, HashSet};

/// The chain as the loader found it: the body tree, each path body with the model joint
/// that moves it (None before the first) and its pose in that joint's moving frame, and
/// which bodies are on the path.
pub(super) struct Chain<'b> {
    pub bodies: &'b [Body],
    pub carried: &'b [(usize, Option<usize>, Isometry3<f64>)],
    pub on_path: &'b HashSet<usize>,
}

/// The chain's coordinates where `<equality><joint>` couples its joints, with the mass
/// each joint carries and the branches that coupled joints off the chain move; warnings
/// for gravcomp, for joints off the chain held still, and for loops closed on the chain.
pub(super) fn couple_and_carry(
    chain: &Chain,
    joints: Vec<Joint>,
    equalities: &equality::Equalities,
    warnings: &mut Vec<String>,
    source: &str,
) -> Result<(Vec<Joint>, Option<Coupling>)> {
    let (bodies, on_path) = (chain.bodies, chain.on_path);
    let all: HashMap<&str, &MjJoint> = bodies
        .iter()
        .flat_map(|b| &b.joints)
        .map(|j| (j.name.as_str(), j))
        .collect();
    let refs = |n: &str| all.get(n).map_or(0.0, |j| j.reference);
    let mut of = HashMap::new();
    for (k, e) in equalities.joints.iter().enumerate() {
        let on_chain = joints.iter().any(|j| j.name == e.joint1);
        let Some((master, multiplier, offset)) = e.linear(refs, on_chain)? else {
            continue;
        };
        let lead = Lead {
            master,
            multiplier,
            offset,
            at: k,
        };
        if of.insert(e.joint1.as_str(), lead).is_some() && on_chain {
            return Err(Error::Parse {
                location: e.at.clone(),
                message: format!(
                    "joint '{}' is coupled twice by <equality><joint>: keep one",
                    e.joint1
                ),
            });
        }
    }
    let known = |n: &str| {
        all.get(n).map(|j| match j.kind {
            Kind::Hinge => Known::Moves(JointKind::Revolute, j.range, None),
            Kind::Slide => Known::Moves(JointKind::Prismatic, j.range, None),
            _ => Known::Still,
        })
    };
    let locate = |k: usize| equalities.joints[k].at.clone();
    let leads = Leads {
        tag: "<equality><joint>",
        of,
        known: &known,
        locate: &locate,
    };
    let (mut joints, mut coupling) = couple(joints, &leads)?;
    let coordinates = joints.clone();
    let follow_of = |name: &str| leads.follow(name, &coordinates);
    let on_chain = coupling.as_mut().map_or(&mut joints[..], |c| &mut c.chain[..]);
    let (branches, gravcomp) = carry(chain, on_chain, &follow_of)?;
    if !gravcomp.is_empty() {
        warnings.push(format!(
            "{source}: gravcomp on bod{} {} is ignored: G is the torque that holds the arm against gravity",
            if gravcomp.len() == 1 { "y" } else { "ies" },
            crate::error::name_list(&gravcomp)
        ));
    }
    let off_chain = (0..bodies.len())
        .filter(|b| !on_path.contains(b))
        .flat_map(|b| &bodies[b].joints)
        .map(|j| j.name.as_str())
        .filter(|n| branches.iter().all(|b| b.joint.name != *n));
    warnings.extend(leads.held_still(source, &joints, off_chain));
    let coupling = with_branches(&joints, coupling, branches, leads.tag);
    for (tag, [a, b]) in &equalities.ties {
        if on_path
            .iter()
            .any(|&k| bodies[k].name == *a || bodies[k].name == *b)
        {
            warnings.push(format!(
                "{source}: <equality><{tag}> ties bodies '{a}' and '{b}' into a loop with the chain; statics models an open \
                 chain and ignores it, so the force the loop carries is not in the answers"
            ));
        }
    }
    Ok((joints, coupling))
}

/// The one joint of body `c` that moves with the coordinates, as `follow_of` says, when
/// it is the body's only joint and hinges or slides.
fn branch_joint<'j>(
    body: &'j Body,
    follow_of: &dyn Fn(&str) -> Option<Follow>,
) -> Option<(&'j MjJoint, Follow)> {
    match body.joints.as_slice() {
        [j] if matches!(j.kind, Kind::Hinge | Kind::Slide) => follow_of(&j.name).map(|f| (j, f)),
        _ => None,
    }
}

/// Sets the mass each chain joint carries: the path bodies and every body hanging off them
/// at qpos0, except below a free joint (which does not hang) and below a joint that moves
/// with the coordinates (a branch, which carries its own). Returns the branches (parents
/// first) and the bodies with gravcomp.
fn carry(
    chain: &Chain,
    joints: &mut [Joint],
    follow_of: &dyn Fn(&str) -> Option<Follow>,
) -> Result<(Vec<Branch>, Vec<String>)> {
    let bodies = chain.bodies;
    let mut out = vec![(0.0, Vector3::zeros()); joints.len()];
    let mut branches: Vec<Branch> = Vec::new();
    let mut branch_out: Vec<(f64, Vector3<f64>)> = Vec::new();
    let mut gravcomp = Vec::new();
    let mut stack: Vec<(usize, Mount, Isometry3<f64>)> = chain
        .carried
        .iter()
        .map(|(b, j, f)| (*b, j.map_or(Mount::Base, Mount::Chain), *f))
        .collect();
    while let Some((b, mount, frame)) = stack.pop() {
        let body = &bodies[b];
        let into = match mount {
            // Bodies fixed to the root move no joint.
            Mount::Base => None,
            Mount::Chain(i) => Some(&mut out[i]),
            Mount::Branch(k) => Some(&mut branch_out[k]),
        };
        if let Some(into) = into {
            if body.gravcomp {
                gravcomp.push(body.name.clone());
            }
            if let Some((m, com)) = body.mass.clone().map_err(Error::input)? {
                into.0 += m;
                into.1 += frame.transform_point(&Point3::from(com)).coords * m;
            }
        }
        for &c in &body.children {
            let free = bodies[c].joints.iter().any(|j| j.kind == Kind::Free);
            if chain.on_path.contains(&c) || free {
                continue;
            }
            let at = frame * bodies[c].frame;
            match branch_joint(&bodies[c], follow_of) {
                Some((j, follow)) => {
                    let through = Isometry3::translation(j.pos.x, j.pos.y, j.pos.z);
                    let joint = model_joint(j, at * through * unreferenced(j))?;
                    branches.push(Branch { mount, joint, follow });
                    branch_out.push((0.0, Vector3::zeros()));
                    stack.push((c, Mount::Branch(branches.len() - 1), through.inverse()));
                }
                None => stack.push((c, mount, at)),
            }
        }
    }
    let branch_joints = branches.iter_mut().map(|b| &mut b.joint);
    for (joint, (m, moment)) in joints
        .iter_mut()
        .chain(branch_joints)
        .zip(out.iter().chain(&branch_out))
    {
        joint.mass = *m;
        joint.com = if *m > 0.0 { moment / *m } else { Vector3::zeros() };
    }
    gravcomp.sort_unstable();
    gravcomp.dedup();
    Ok((branches, gravcomp))
}

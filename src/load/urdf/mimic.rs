//! `<mimic>` on the chain: a joint that follows another (`q = multiplier * q_master +
//! offset`) takes no entry of q. The chain's coordinates are its independent joints, each
//! numbered where it sits on the path, or, for a master off the path, where its first
//! follower sits; a follower's limits narrow its coordinate's range.

use super::read::UrdfJoint;
use crate::error::{Error, Result};
use crate::load::xml::Skimmed;
use crate::model::{Coupling, Follow, Joint, JointKind};
use std::collections::HashMap;

/// The coordinate joint `j` follows in the end, through any mimics of mimics, and how:
/// `q_j = multiplier * q_root + offset`.
fn resolve<'u, 'a>(
    j: &'u UrdfJoint<'a>,
    by_name: &HashMap<&str, &'u UrdfJoint<'a>>,
    at: &dyn Fn(usize, String) -> Error,
) -> Result<(&'u UrdfJoint<'a>, f64, f64)> {
    let (mut current, mut multiplier, mut offset) = (j, 1.0, 0.0);
    let mut seen = vec![j.name];
    while let Some(m) = current.mimic {
        let Some(&master) = by_name.get(m.joint) else {
            return Err(at(
                m.at,
                format!(
                    "joint '{}' mimics joint '{}', which is not defined",
                    current.name, m.joint
                ),
            ));
        };
        if seen.contains(&master.name) {
            seen.push(master.name);
            return Err(at(
                m.at,
                format!("joints mimic each other in a loop: {}", seen.join(" -> ")),
            ));
        }
        if !master.kind.is_movable() {
            return Err(at(
                m.at,
                format!(
                    "joint '{}' mimics '{}', which does not move: only a revolute, continuous or prismatic joint can lead",
                    current.name, master.name
                ),
            ));
        }
        offset += multiplier * m.offset;
        multiplier *= m.multiplier;
        seen.push(master.name);
        current = master;
    }
    Ok((current, multiplier, offset))
}

/// URDF's unit of a joint value.
fn unit(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Revolute => "rad",
        JointKind::Prismatic => "m",
    }
}

/// The range of coordinate values that keeps a follower with `limits` inside them.
fn preimage((lo, hi): (f64, f64), multiplier: f64, offset: f64) -> (f64, f64) {
    let (a, b) = ((lo - offset) / multiplier, (hi - offset) / multiplier);
    (a.min(b), a.max(b))
}

/// The chain's coordinates and its coupling, given the model joints of the path's movable
/// joints `movable` (in path order). `None` when no joint on the path mimics another.
pub(super) fn couple(
    movable: &[&UrdfJoint],
    chain: Vec<Joint>,
    all: &[UrdfJoint],
    (skimmed, source): (&Skimmed, &str),
) -> Result<(Vec<Joint>, Option<Coupling>)> {
    if movable.iter().all(|j| j.mimic.is_none()) {
        return Ok((chain, None));
    }
    let at = |offset: usize, message: String| Error::Parse {
        location: skimmed.location(source, offset),
        message,
    };
    let by_name: HashMap<&str, &UrdfJoint> = all.iter().map(|j| (j.name, j)).collect();
    let roots = movable
        .iter()
        .map(|j| resolve(j, &by_name, &at))
        .collect::<Result<Vec<_>>>()?;
    // Each coordinate where its master sits on the path, else at its first follower.
    let mut anchors: Vec<(usize, &str)> = Vec::new();
    for (i, (root, ..)) in roots.iter().enumerate() {
        if anchors.iter().all(|(_, name)| *name != root.name) {
            let own = movable.iter().position(|j| j.name == root.name);
            anchors.push((own.unwrap_or(i), root.name));
        }
    }
    anchors.sort_unstable();
    let mut coordinates = Vec::with_capacity(anchors.len());
    for &(anchor, name) in &anchors {
        let master = by_name[name];
        let mut c = chain[anchor].clone();
        if c.name != name {
            let (kind, limits, tau_max) = super::motion_of(master);
            c.name = name.to_string();
            c.kind = kind;
            c.limits = limits;
            c.tau_max = tau_max;
        }
        coordinates.push(c);
    }
    let mut follows = Vec::with_capacity(chain.len());
    for (i, (root, multiplier, offset)) in roots.iter().enumerate() {
        let coordinate = anchors
            .iter()
            .position(|(_, n)| *n == root.name)
            .unwrap_or_default();
        follows.push(Follow {
            coordinate,
            multiplier: *multiplier,
            offset: *offset,
        });
        let (Some(own), true) = (chain[i].limits, chain[i].name != root.name) else {
            continue;
        };
        let (lo, hi) = preimage(own, *multiplier, *offset);
        let c = &mut coordinates[coordinate];
        let (clo, chi) = c.limits.unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
        let narrowed = (clo.max(lo), chi.min(hi));
        if narrowed.0 > narrowed.1 {
            return Err(at(
                movable[i].at,
                format!(
                    "joint '{}' follows '{}' (<mimic>) but can never be within its limits [{}, {}] {} while '{}' is within [{clo}, {chi}] {}",
                    chain[i].name,
                    c.name,
                    own.0,
                    own.1,
                    unit(chain[i].kind),
                    c.name,
                    unit(c.kind)
                ),
            ));
        }
        c.limits = Some(narrowed);
    }
    Ok((coordinates, Some(Coupling { chain, follows })))
}

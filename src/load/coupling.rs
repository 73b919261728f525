//! Joints that follow others, as descriptions write them (URDF `<mimic>`, MJCF
//! `<equality><joint>`): `q = multiplier * q_master + offset`. A follower on the chain takes
//! no entry of q. The chain's coordinates are its independent joints, each numbered where it
//! sits on the path, or, for a master off the path, where its first follower sits; a
//! follower's limits narrow its coordinate's range.

use crate::error::{Error, Result};
use crate::model::{Branch, Coupling, Follow, Joint, JointKind};
use std::collections::HashMap;

/// One joint's link to the joint it follows.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Lead<'a> {
    pub master: &'a str,
    pub multiplier: f64,
    pub offset: f64,
    /// Where the link is written: a position the loader's `locate` turns into a location.
    pub at: usize,
}

/// What a description says about a joint named as a master.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Known {
    /// A one-axis joint: its kind, limits and effort limit.
    Moves(JointKind, Option<(f64, f64)>, Option<f64>),
    /// A fixed, floating, ball or planar joint: nothing can follow it.
    Still,
}

/// The links of a description, the tag that writes them (for messages), and how to find
/// what it says about a joint and where a link is written.
pub(crate) struct Leads<'a, 'f> {
    pub tag: &'static str,
    pub of: HashMap<&'a str, Lead<'a>>,
    pub known: &'f dyn Fn(&str) -> Option<Known>,
    pub locate: &'f dyn Fn(usize) -> String,
}

impl Leads<'_, '_> {
    fn error(&self, at: usize, message: String) -> Error {
        Error::Parse {
            location: (self.locate)(at),
            message,
        }
    }

    /// The joint `name` follows in the end, through any followers of followers, and how:
    /// `q_name = multiplier * q_root + offset`.
    fn resolve<'n>(&self, name: &'n str) -> Result<(&'n str, f64, f64)>
    where
        Self: 'n,
    {
        let (mut current, mut multiplier, mut offset) = (name, 1.0, 0.0);
        let mut seen = vec![name];
        while let Some(lead) = self.of.get(current) {
            let tag = self.tag;
            let what = match (self.known)(lead.master) {
                None => Some("which is not defined"),
                Some(Known::Still) => {
                    Some("which does not turn or slide about one axis, so nothing can follow it")
                }
                Some(Known::Moves(..)) => None,
            };
            if let Some(what) = what {
                let message = format!(
                    "joint '{current}' follows joint '{}' ({tag}), {what}",
                    lead.master
                );
                return Err(self.error(lead.at, message));
            }
            if seen.contains(&lead.master) {
                seen.push(lead.master);
                let message = format!(
                    "joints follow each other in a loop ({tag}): {}",
                    seen.join(" -> ")
                );
                return Err(self.error(lead.at, message));
            }
            offset += multiplier * lead.offset;
            multiplier *= lead.multiplier;
            seen.push(lead.master);
            current = lead.master;
        }
        Ok((current, multiplier, offset))
    }

    /// The warning for the joints in `off_chain` that move with the chain's `coordinates`
    /// (each one, or a direct follower of one): a one-chain model holds their links still.
    pub fn held_still<'n>(
        &self,
        source: &str,
        coordinates: &[Joint],
        off_chain: impl Iterator<Item = &'n str>,
    ) -> Option<String> {
        let coordinate = |n: &str| coordinates.iter().any(|c| c.name == n);
        let names: Vec<&str> = off_chain
            .filter(|n| coordinate(n) || self.of.get(n).is_some_and(|l| coordinate(l.master)))
            .collect();
        let one = names.len() == 1;
        (!names.is_empty()).then(|| {
            format!(
                "{source}: joint{} {} off the chain move{} with its coordinates ({}), but the links {} are held at their zero position in G",
                if one { "" } else { "s" },
                crate::error::name_list(&names),
                if one { "s" } else { "" },
                self.tag,
                if one { "it moves" } else { "they move" },
            )
        })
    }
}

impl Leads<'_, '_> {
    /// How the off-chain joint `name` moves with the chain's `coordinates`, if it does: it
    /// is one of them (a master off the chain) or follows one, directly or through others.
    pub fn follow(&self, name: &str, coordinates: &[Joint]) -> Option<Follow> {
        let (root, multiplier, offset) = self.resolve(name).ok()?;
        let coordinate = coordinates.iter().position(|c| c.name == root)?;
        Some(Follow {
            coordinate,
            multiplier,
            offset,
        })
    }
}

/// The coupling with `branches` added: where no chain joint follows another, one in which
/// each chain joint is its own coordinate.
pub(crate) fn with_branches(
    coordinates: &[Joint],
    coupling: Option<Coupling>,
    branches: Vec<Branch>,
    tag: &'static str,
) -> Option<Coupling> {
    if branches.is_empty() {
        return coupling;
    }
    let mut c = coupling.unwrap_or_else(|| Coupling {
        chain: coordinates.to_vec(),
        follows: (0..coordinates.len())
            .map(|coordinate| Follow {
                coordinate,
                multiplier: 1.0,
                offset: 0.0,
            })
            .collect(),
        branches: Vec::new(),
        written_as: tag,
    });
    c.branches = branches;
    Some(c)
}

/// A joint value's unit, for messages.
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

/// The chain's coordinates and its coupling, given the model joints of the path in order.
/// `None` when no joint on the path follows another.
pub(crate) fn couple(chain: Vec<Joint>, leads: &Leads) -> Result<(Vec<Joint>, Option<Coupling>)> {
    if chain.iter().all(|j| !leads.of.contains_key(j.name.as_str())) {
        return Ok((chain, None));
    }
    let roots = chain
        .iter()
        .map(|j| leads.resolve(&j.name).map(|(r, m, b)| (r.to_string(), m, b)))
        .collect::<Result<Vec<_>>>()?;
    // Each coordinate where its master sits on the path, else at its first follower.
    let mut anchors: Vec<(usize, &str)> = Vec::new();
    for (i, (root, ..)) in roots.iter().enumerate() {
        if anchors.iter().all(|(_, name)| name != root) {
            let own = chain.iter().position(|j| &j.name == root);
            anchors.push((own.unwrap_or(i), root));
        }
    }
    anchors.sort_unstable();
    let mut coordinates = Vec::with_capacity(anchors.len());
    for &(anchor, name) in &anchors {
        let mut c = chain[anchor].clone();
        if c.name != name {
            if let Some(Known::Moves(kind, limits, tau_max)) = (leads.known)(name) {
                (c.kind, c.limits, c.tau_max) = (kind, limits, tau_max);
            }
            c.name = name.to_string();
        }
        coordinates.push(c);
    }
    let mut follows = Vec::with_capacity(chain.len());
    for (i, (root, multiplier, offset)) in roots.iter().enumerate() {
        let coordinate = anchors.iter().position(|(_, n)| n == root).unwrap_or_default();
        follows.push(Follow {
            coordinate,
            multiplier: *multiplier,
            offset: *offset,
        });
        let (Some(own), true) = (chain[i].limits, &chain[i].name != root) else {
            continue;
        };
        let (lo, hi) = preimage(own, *multiplier, *offset);
        let c = &mut coordinates[coordinate];
        let (clo, chi) = c.limits.unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
        let narrowed = (clo.max(lo), chi.min(hi));
        if narrowed.0 > narrowed.1 {
            let at = leads.of.get(chain[i].name.as_str()).map_or(0, |l| l.at);
            let message = format!(
                "joint '{}' follows '{}' ({}) but can never be within its limits [{}, {}] {} while '{}' is within [{clo}, {chi}] {}",
                chain[i].name,
                c.name,
                leads.tag,
                own.0,
                own.1,
                unit(chain[i].kind),
                c.name,
                unit(c.kind)
            );
            return Err(leads.error(at, message));
        }
        c.limits = Some(narrowed);
    }
    Ok((
        coordinates,
        Some(Coupling {
            chain,
            follows,
            branches: Vec::new(),
            written_as: leads.tag,
        }),
    ))
}

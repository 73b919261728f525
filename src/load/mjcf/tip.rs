//! The chain's tip in an MJCF model: the body or site the user names, else a site or body
//! with a conventional end-effector name, else the deepest leaf body.

use super::{Body, Kind};
use crate::error::{Error, Result};
use crate::load::tip_names;
use crate::load::urdf::ChainChoice;
use nalgebra::Isometry3;

/// The tip: a body or a site, and the body that carries it.
pub(super) struct Tip {
    pub name: String,
    pub body: usize,
    /// The site's frame in its body, for a site.
    pub offset: Isometry3<f64>,
    pub rule: String,
}

/// The error for a body or site `name` that the model does not have, with the nearest
/// names it has.
pub(super) fn no_such(bodies: &[Body], source: &str, role: &'static str, name: &str) -> Error {
    let names = bodies
        .iter()
        .flat_map(|b| std::iter::once(b.name.as_str()).chain(b.sites.iter().map(|(n, _)| n.as_str())));
    Error::NoSuchLink {
        source_name: source.into(),
        role,
        what: if role == "tip" { "body or site" } else { "body" },
        name: name.to_string(),
        nearest: tip_names::nearest(name, names)
            .into_iter()
            .map(str::to_string)
            .collect(),
    }
}

/// Hinge and slide joints from `root` (exclusive) down to `body`, or None if `body` does not
/// hang from `root`.
fn movable_between(bodies: &[Body], root: usize, mut body: usize) -> Option<usize> {
    let mut n = 0;
    while body != root {
        n += bodies[body]
            .joints
            .iter()
            .filter(|j| matches!(j.kind, Kind::Hinge | Kind::Slide))
            .count();
        body = bodies[body].parent?;
    }
    Some(n)
}

/// `body` and the bodies above it up to `root`.
fn ancestors(bodies: &[Body], root: usize, mut body: usize) -> Vec<usize> {
    let mut up = vec![body];
    while body != root {
        let Some(p) = bodies[body].parent else { break };
        body = p;
        up.push(body);
    }
    up
}

/// The deepest body that all of `tied` hang from (or are).
fn deepest_common(bodies: &[Body], root: usize, tied: &[usize]) -> usize {
    let others: Vec<Vec<usize>> = tied[1..].iter().map(|&b| ancestors(bodies, root, b)).collect();
    ancestors(bodies, root, tied[0])
        .into_iter()
        .find(|a| others.iter().all(|o| o.contains(a)))
        .unwrap_or(root)
}

/// The tip the user chose.
fn chosen(bodies: &[Body], t: &str, source: &str) -> Result<Tip> {
    if let Some(b) = bodies.iter().position(|b| b.name == t) {
        return Ok(Tip {
            name: t.to_string(),
            body: b,
            offset: Isometry3::identity(),
            rule: "chosen".into(),
        });
    }
    for (b, body) in bodies.iter().enumerate() {
        if let Some((_, f)) = body.sites.iter().find(|(n, _)| n == t) {
            return Ok(Tip {
                name: t.to_string(),
                body: b,
                offset: *f,
                rule: "chosen (a site)".into(),
            });
        }
    }
    Err(no_such(bodies, source, "tip", t))
}

/// A site or body below `root` with the first conventional end-effector name that any of
/// them carries; several with that name are an error.
fn conventional(bodies: &[Body], root: usize, source: &str) -> Result<Option<Tip>> {
    // (name, body, offset in the body) of every site and body below the root.
    let mut frames: Vec<(&str, usize, Isometry3<f64>)> = Vec::new();
    for (b, body) in bodies.iter().enumerate() {
        if b == root || movable_between(bodies, root, b).is_none() {
            continue;
        }
        frames.push((body.name.as_str(), b, Isometry3::identity()));
        frames.extend(body.sites.iter().map(|(n, f)| (n.as_str(), b, *f)));
    }
    let names: Vec<&str> = frames.iter().map(|f| f.0).collect();
    let Some((wanted, hits)) = tip_names::first_conventional(&names, &tip_names::MJCF_NAMES) else {
        return Ok(None);
    };
    let [one] = hits.as_slice() else {
        return Err(Error::AmbiguousTip {
            source_name: source.into(),
            why: format!(
                "{} bodies or sites carry the end-effector name '{wanted}'",
                hits.len()
            ),
            leaves: hits.iter().map(|h| h.to_string()).collect(),
            common: None,
        });
    };
    let Some(&(name, body, offset)) = frames.iter().find(|f| f.0 == *one) else {
        return Ok(None);
    };
    let kind = if offset == Isometry3::identity() && bodies[body].name == name {
        "body"
    } else {
        "site"
    };
    Ok(Some(Tip {
        name: name.to_string(),
        body,
        offset,
        rule: format!("the {kind} named as an end effector ('{wanted}')"),
    }))
}

/// The chain's tip: chosen, else by conventional name, else the leaf body with the most
/// hinge and slide joints above it; leaves that tie and are all welded to one body give the
/// deepest body they share; any other tie is an error that proposes the body they all hang
/// from.
pub(super) fn choose(bodies: &[Body], root: usize, choice: &ChainChoice, source: &str) -> Result<Tip> {
    if let Some(t) = &choice.tip {
        return chosen(bodies, t, source);
    }
    if let Some(tip) = conventional(bodies, root, source)? {
        return Ok(tip);
    }
    let leaves: Vec<(usize, usize)> = (0..bodies.len())
        .filter(|&b| bodies[b].children.is_empty() && b != root)
        .filter_map(|b| movable_between(bodies, root, b).map(|n| (n, b)))
        .collect();
    let most = leaves.iter().map(|l| l.0).max().unwrap_or(0);
    let tied: Vec<usize> = leaves.iter().filter(|l| l.0 == most).map(|l| l.1).collect();
    // The body a leaf is fixed to: itself where it has joints, else the nearest one up
    // that has (or the root).
    let fixed_to = |mut b: usize| {
        while b != root && bodies[b].joints.is_empty() {
            b = bodies[b].parent.unwrap_or(root);
        }
        b
    };
    let names: Vec<&str> = tied.iter().map(|&l| bodies[l].name.as_str()).collect();
    if tied.len() > 1 {
        let common = deepest_common(bodies, root, &tied);
        if tied.iter().all(|&l| fixed_to(l) == fixed_to(tied[0])) {
            return Ok(Tip {
                name: bodies[common].name.clone(),
                body: common,
                offset: Isometry3::identity(),
                rule: format!(
                    "the body that the {} leaf bodies with the most hinge and slide joints ({most}) are fixed to ({}), the deepest they share",
                    tied.len(),
                    crate::error::name_list(&names)
                ),
            });
        }
        return Err(Error::AmbiguousTip {
            source_name: source.into(),
            why: format!(
                "{} leaf bodies tie with {most} hinge and slide joints above each",
                tied.len()
            ),
            leaves: names.iter().map(|n| n.to_string()).collect(),
            common: tip_names::is_hand(movable_between(bodies, root, common).unwrap_or(0), most)
                .then(|| bodies[common].name.clone()),
        });
    }
    match tied.as_slice() {
        [one] => Ok(Tip {
            name: bodies[*one].name.clone(),
            body: *one,
            offset: Isometry3::identity(),
            rule: if leaves.len() == 1 {
                "the only leaf body".into()
            } else {
                format!(
                    "of {} leaf bodies, the one with the most hinge and slide joints ({most}) above it",
                    leaves.len()
                )
            },
        }),
        _ => Err(Error::Model {
            source_name: source.into(),
            message: format!("no body hangs from '{}'", bodies[root].name),
        }),
    }
}

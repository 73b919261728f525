//! The link tree of a URDF and the choice of the chain's two ends in it.

use super::read::{Description, Link, UrdfJoint};
use super::ChainChoice;
use crate::error::{Error, Result};
use crate::load::tip_names;
use std::collections::{HashMap, HashSet};

/// The link every ROS-Industrial description (KUKA, ABB, Fanuc, UR, ...) names for the
/// tool flange.
const FLANGE: &str = "tool0";

/// Every link, each child link's joint, each link's child joints.
pub struct Tree<'u, 'a> {
    pub links: HashMap<&'a str, &'u Link<'a>>,
    pub parent_of: HashMap<&'a str, &'u UrdfJoint<'a>>,
    pub children: HashMap<&'a str, Vec<&'u UrdfJoint<'a>>>,
    pub root: &'a str,
}

impl<'u, 'a> Tree<'u, 'a> {
    /// Indexes the links and joints, refusing duplicates, dangling names, several roots and
    /// cycles.
    pub fn new(urdf: &'u Description<'a>, model_err: &dyn Fn(String) -> Error) -> Result<Self> {
        let mut links: HashMap<&str, &Link> = HashMap::new();
        for l in &urdf.links {
            if links.insert(l.name, l).is_some() {
                return Err(model_err(format!("link '{}' is defined twice", l.name)));
            }
        }
        if links.is_empty() {
            return Err(model_err("the URDF has no links".into()));
        }
        let mut parent_of: HashMap<&str, &UrdfJoint> = HashMap::new();
        let mut children: HashMap<&str, Vec<&UrdfJoint>> = HashMap::new();
        let mut joint_names = HashSet::new();
        for j in &urdf.joints {
            if !joint_names.insert(j.name) {
                return Err(model_err(format!("joint '{}' is defined twice", j.name)));
            }
            for (role, link) in [("parent", j.parent), ("child", j.child)] {
                if !links.contains_key(link) {
                    return Err(model_err(format!(
                        "joint '{}' names {role} link '{link}', which is not defined",
                        j.name
                    )));
                }
            }
            if let Some(other) = parent_of.insert(j.child, j) {
                return Err(model_err(format!(
                    "link '{}' is the child of two joints ('{}' and '{}'): a URDF must be a tree",
                    j.child, other.name, j.name
                )));
            }
            children.entry(j.parent).or_default().push(j);
        }
        let roots: Vec<&str> = urdf
            .links
            .iter()
            .map(|l| l.name)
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
                return Err(model_err(format!(
                    "the links do not form one tree: {} have no parent joint",
                    crate::error::name_list(many)
                )))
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
                crate::error::name_list(&lost)
            )));
        }
        Ok(tree)
    }

    /// `link` and every link below it.
    pub fn below(&self, link: &'a str) -> HashSet<&'a str> {
        let mut seen = HashSet::new();
        let mut stack = vec![link];
        while let Some(l) = stack.pop() {
            if seen.insert(l) {
                stack.extend(self.children.get(l).into_iter().flatten().map(|j| j.child));
            }
        }
        seen
    }

    /// Movable joints between `root` and `link` (which hangs from it).
    fn movable_above(&self, root: &str, mut link: &'a str) -> usize {
        let mut n = 0;
        while link != root {
            let Some(j) = self.parent_of.get(link) else { break };
            n += usize::from(j.kind.is_movable());
            link = j.parent;
        }
        n
    }

    /// The link that `link` hangs from by fixed joints only: itself when its own joint moves.
    fn fixed_to(&self, root: &str, mut link: &'a str) -> &'a str {
        while link != root {
            match self.parent_of.get(link) {
                Some(j) if !j.kind.is_movable() => link = j.parent,
                _ => break,
            }
        }
        link
    }

    /// `link` and the links above it, up to and including `root`.
    fn ancestors(&self, root: &str, mut link: &'a str) -> Vec<&'a str> {
        let mut up = vec![link];
        while link != root {
            let Some(j) = self.parent_of.get(link) else { break };
            link = j.parent;
            up.push(link);
        }
        up
    }

    /// The deepest link that every one of `links` hangs from (or is).
    fn deepest_common(&self, root: &'a str, links: &[&'a str]) -> &'a str {
        let Some((first, rest)) = links.split_first() else {
            return root;
        };
        let others: Vec<HashSet<&str>> = rest
            .iter()
            .map(|l| self.ancestors(root, l).into_iter().collect())
            .collect();
        self.ancestors(root, first)
            .into_iter()
            .find(|a| others.iter().all(|o| o.contains(a)))
            .unwrap_or(root)
    }

    /// The chain's root and tip links, and the rule that chose the tip.
    ///
    /// The tip, unless chosen: the `tool0` link where there is one below the root; else the
    /// one link with the first conventional end-effector name of
    /// [`tip_names::URDF_NAMES`] (several with that name are an error); else the leaf
    /// whose path from the root has the most movable joints; where several leaves tie and
    /// all hang by fixed joints from one link, the deepest link they share. Any other tie
    /// is an error listing the tied leaves, proposing the link they all hang from.
    pub fn ends(&self, choice: &ChainChoice, source: &str) -> Result<(&'a str, String, String)> {
        let no_link = |role: &'static str, name: &str| Error::NoSuchLink {
            source_name: source.to_string(),
            role,
            what: "link",
            name: name.to_string(),
            nearest: tip_names::nearest(name, self.links.keys().copied())
                .into_iter()
                .map(str::to_string)
                .collect(),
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
        if let Some(t) = &choice.tip {
            if !self.links.contains_key(t.as_str()) {
                return Err(no_link("tip", t));
            }
            return Ok((root, t.clone(), "chosen".into()));
        }
        let below = self.below(root);
        if below.contains(FLANGE) {
            let rule = format!("the {FLANGE} link: the ROS-Industrial name for the tool flange");
            return Ok((root, FLANGE.into(), rule));
        }
        let mut names: Vec<&str> = below.iter().copied().filter(|l| *l != root).collect();
        names.sort_unstable();
        if let Some((wanted, hits)) = tip_names::first_conventional(&names, &tip_names::URDF_NAMES) {
            if let [one] = hits.as_slice() {
                let rule = format!("the link named as an end effector ('{wanted}')");
                return Ok((root, one.to_string(), rule));
            }
            return Err(Error::AmbiguousTip {
                source_name: source.to_string(),
                why: format!("{} links carry the end-effector name '{wanted}'", hits.len()),
                leaves: hits.iter().map(|l| l.to_string()).collect(),
                common: None,
            });
        }
        let leaves: Vec<&str> = names
            .into_iter()
            .filter(|l| !self.children.contains_key(l))
            .collect();
        if let [one] = leaves.as_slice() {
            return Ok((root, one.to_string(), "the only leaf of the tree".into()));
        }
        let counted: Vec<(usize, &str)> = leaves.iter().map(|l| (self.movable_above(root, l), *l)).collect();
        let most = counted.iter().map(|c| c.0).max().unwrap_or(0);
        let tied: Vec<&str> = counted.iter().filter(|c| c.0 == most).map(|c| c.1).collect();
        if let [one] = tied.as_slice() {
            let rule = format!(
                "of {} leaves, the one with the most movable joints ({most}) above it",
                leaves.len()
            );
            return Ok((root, one.to_string(), rule));
        }
        let common = self.deepest_common(root, &tied);
        let anchor = self.fixed_to(root, tied[0]);
        if tied.iter().all(|l| self.fixed_to(root, l) == anchor) {
            let rule = format!(
                "the link that the {} leaves with the most movable joints ({most}) hang from by fixed joints ({}), the deepest they share",
                tied.len(),
                crate::error::name_list(&tied)
            );
            return Ok((root, common.to_string(), rule));
        }
        Err(Error::AmbiguousTip {
            source_name: source.to_string(),
            why: format!("{} leaves tie with {most} movable joints above each", tied.len()),
            leaves: tied.iter().map(|l| l.to_string()).collect(),
            common: tip_names::is_hand(self.movable_above(root, common), most).then(|| common.to_string()),
        })
    }

    /// The joints from `root` down to `tip`, in order.
    pub fn path(
        &self,
        root: &str,
        tip: &str,
        model_err: &dyn Fn(String) -> Error,
    ) -> Result<Vec<&'u UrdfJoint<'a>>> {
        let mut path = Vec::new();
        let mut at = tip;
        while at != root {
            let Some(j) = self.parent_of.get(at) else {
                return Err(model_err(format!(
                    "the tip link '{tip}' does not hang from the root link '{root}'"
                )));
            };
            path.push(*j);
            at = j.parent;
        }
        path.reverse();
        Ok(path)
    }
}

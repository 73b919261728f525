//! MuJoCo (MJCF) models: the body tree under `<worldbody>` read with its default classes,
//! compiler settings and includes, then reduced to the serial chain from the world (or a
//! root body) to a tip body or site, as the URDF loader does for links. Hinge joints become
//! revolute and slide joints prismatic, in path order; every body the chain carries counts
//! in G, including bodies off the path (held at qpos0) and beyond the tip.

mod actuators;
mod attrs;
mod carry;
mod equality;
mod inertia;
mod tip;
mod tree;

use crate::error::{Error, Result};
use crate::load::urdf::{ChainChoice, Loaded};
use crate::model::{unit_axis, ChainEnds, Joint, JointKind, Robot, TaskSpace};
use attrs::{Compiler, Defaults};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use std::collections::HashMap;
use std::path::Path;
use tree::El;

/// How a MuJoCo joint moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Hinge,
    Slide,
    Ball,
    Free,
}

/// A joint of a body: its axis through `pos`, both in the body frame.
struct MjJoint {
    name: String,
    kind: Kind,
    axis: Vector3<f64>,
    pos: Vector3<f64>,
    /// The joint value at which the body sits where the file puts it (rad or m).
    reference: f64,
    /// Range in internal units, where the joint is limited.
    range: Option<(f64, f64)>,
    /// `actuatorfrcrange`, where it limits (N m or N).
    effort: Option<(f64, f64)>,
    at: String,
}

/// A body: where it sits in its parent at qpos0, its joints, its mass, its sites.
struct Body {
    name: String,
    parent: Option<usize>,
    frame: Isometry3<f64>,
    joints: Vec<MjJoint>,
    /// Mass and centre of mass in the body frame, or why they cannot be known: an error
    /// only where the chain carries the body (a mesh-only base fixed to the world is fine).
    mass: std::result::Result<Option<(f64, Vector3<f64>)>, String>,
    sites: Vec<(String, Isometry3<f64>)>,
    gravcomp: bool,
    children: Vec<usize>,
}

/// What the reading of the body tree needs at hand.
struct Reader<'m> {
    compiler: Compiler,
    defaults: Defaults,
    bodies: Vec<Body>,
    source: &'m str,
}

impl Reader<'_> {
    fn body(&mut self, el: &El, parent: usize, childclass: &str) -> Result<()> {
        let name = el
            .get("name")
            .map_or_else(|| format!("body{}", self.bodies.len()), str::to_string);
        let childclass = el.get("childclass").unwrap_or(childclass).to_string();
        if !self.defaults.has(&childclass) {
            return Err(el.error(format!(
                "body '{name}' has childclass '{childclass}', which is not defined"
            )));
        }
        let frame = self.defaults.resolve(el, "main")?.frame(&self.compiler)?;
        let mut joints = Vec::new();
        for j in el
            .children
            .iter()
            .filter(|c| c.tag == "joint" || c.tag == "freejoint")
        {
            joints.push(self.joint(j, &name, &childclass, joints.len())?);
        }
        let mass = self.mass(el, &name, &childclass).map_err(|e| e.to_string());
        let mut sites = Vec::new();
        for s in el.all("site") {
            let r = self.defaults.resolve(s, &childclass)?;
            let site_name = s
                .get("name")
                .map_or_else(|| format!("{name}_site{}", sites.len()), str::to_string);
            sites.push((site_name, r.frame(&self.compiler)?));
        }
        let gravcomp = attrs::numbers::<1>(el, "gravcomp", el.get("gravcomp"))?.is_some_and(|[g]| g != 0.0);
        let index = self.bodies.len();
        self.bodies.push(Body {
            name,
            parent: Some(parent),
            frame,
            joints,
            mass,
            sites,
            gravcomp,
            children: Vec::new(),
        });
        self.bodies[parent].children.push(index);
        for child in el.all("body") {
            self.body(child, index, &childclass)?;
        }
        Ok(())
    }

    fn joint(&self, el: &El, body: &str, childclass: &str, k: usize) -> Result<MjJoint> {
        let r = self.defaults.resolve(el, childclass)?;
        let name = el
            .get("name")
            .map_or_else(|| format!("{body}_joint{k}"), str::to_string);
        let kind = match (el.tag.as_str(), r.get("type").unwrap_or("hinge")) {
            ("freejoint", _) | (_, "free") => Kind::Free,
            (_, "hinge") => Kind::Hinge,
            (_, "slide") => Kind::Slide,
            (_, "ball") => Kind::Ball,
            (_, other) => return Err(el.error(format!("joint '{name}' has unknown type '{other}'"))),
        };
        let axis = Vector3::from(r.numbers::<3>("axis")?.unwrap_or([0.0, 0.0, 1.0]));
        let axis = match kind {
            Kind::Hinge | Kind::Slide => unit_axis(axis)
                .ok_or_else(|| el.error(format!("joint '{name}' has a zero-length axis")))?
                .into_inner(),
            _ => axis,
        };
        let to_internal = |v: f64| {
            if kind == Kind::Hinge {
                self.compiler.angle(v)
            } else {
                v
            }
        };
        let reference = to_internal(r.numbers::<1>("ref")?.map_or(0.0, |[v]| v));
        let range = r.numbers::<2>("range")?;
        let limited = match r.get("limited").unwrap_or("auto") {
            "true" => true,
            "false" => false,
            _ => range.is_some(),
        };
        let range = match range {
            Some([lo, hi]) if limited && lo < hi => Some((to_internal(lo), to_internal(hi))),
            Some([lo, hi]) if limited => {
                return Err(el.error(format!("joint '{name}': range {lo} {hi} is empty")))
            }
            _ => None,
        };
        Ok(MjJoint {
            name,
            kind,
            axis,
            pos: Vector3::from(r.numbers::<3>("pos")?.unwrap_or_default()),
            reference,
            range,
            effort: actuators::joint_range(el, |a| r.get(a))?,
            at: el.at.clone(),
        })
    }

    /// The body's `<inertial>`, or what its geoms weigh (per `inertiafromgeom`).
    fn mass(&self, el: &El, name: &str, childclass: &str) -> Result<Option<(f64, Vector3<f64>)>> {
        let mut inertials = el.all("inertial");
        let stated = match inertials.next() {
            Some(i) => {
                if let Some(second) = inertials.next() {
                    return Err(second.error(format!("body '{name}' has a second <inertial>")));
                }
                let Some([m]) = attrs::numbers::<1>(i, "mass", i.get("mass"))? else {
                    return Err(i.error(format!("<inertial> of body '{name}' has no mass")));
                };
                if m < 0.0 {
                    return Err(i.error(format!("<inertial> of body '{name}': mass {m} is negative")));
                }
                let pos = attrs::numbers::<3>(i, "pos", i.get("pos"))?
                    .ok_or_else(|| i.error(format!("<inertial> of body '{name}' has no pos")))?;
                Some((m, Vector3::from(pos)))
            }
            None => None,
        };
        match (self.compiler.inertia_from_geom.as_str(), stated) {
            ("false", s) => Ok(s),
            ("true", _) | ("auto", None) => {
                inertia::from_geoms(el, name, childclass, &self.defaults, &self.compiler)
            }
            (_, s) => Ok(s),
        }
    }
}

/// Reads a model; `path` is its file, for `<include>`s beside it.
pub fn parse(text: &str, source: &str, path: Option<&Path>, choice: &ChainChoice) -> Result<Loaded> {
    let root = tree::read(text, source, path)?;
    let mut reader = Reader {
        compiler: Compiler::read(&root)?,
        defaults: Defaults::read(&root)?,
        bodies: vec![world()],
        source,
    };
    let mut gravity = Vector3::new(0.0, 0.0, -9.81);
    for option in root.all("option") {
        if let Some(g) = attrs::numbers::<3>(option, "gravity", option.get("gravity"))? {
            gravity = Vector3::from(g);
        }
    }
    for wb in root.all("worldbody") {
        for b in wb.all("body") {
            reader.body(b, 0, "main")?;
        }
    }
    let name = root.get("model").map_or_else(|| stem(source), str::to_string);
    let equalities = equality::read(&root)?;
    let own: actuators::JointRanges = reader
        .bodies
        .iter()
        .flat_map(|b| &b.joints)
        .filter_map(|j| Some((j.name.clone(), j.effort?)))
        .collect();
    let mut warnings = Vec::new();
    let efforts = actuators::effort_ranges(&root, &reader.defaults, &own, &mut warnings)?;
    let mut loaded = build(reader, name, gravity, choice, &equalities)?;
    set_efforts(&mut loaded.robot, &efforts, &mut warnings);
    warnings.append(&mut loaded.warnings);
    loaded.warnings = warnings;
    loaded.robot.validate(source)?;
    Ok(loaded)
}

/// Each coordinate's effort range from `efforts` (by joint name); a range that does not
/// hold 0 inside cannot be a limit each way and is left out, with a warning.
fn set_efforts(robot: &mut Robot, efforts: &HashMap<String, (f64, f64)>, warnings: &mut Vec<String>) {
    for j in &mut robot.joints {
        let Some(&(lo, hi)) = efforts.get(&j.name) else {
            continue;
        };
        if lo < 0.0 && hi > 0.0 {
            j.tau_max = Some(hi);
            j.tau_min = (lo != -hi).then_some(lo);
        } else {
            warnings.push(format!(
                "joint '{}': its actuators' effort range [{lo}, {hi}] does not hold 0 inside, so it is not used as a limit",
                j.name
            ));
        }
    }
}

fn world() -> Body {
    Body {
        name: "world".into(),
        parent: None,
        frame: Isometry3::identity(),
        joints: Vec::new(),
        mass: Ok(None),
        sites: Vec::new(),
        gravcomp: false,
        children: Vec::new(),
    }
}

fn stem(source: &str) -> String {
    Path::new(source)
        .file_stem()
        .map_or("mjcf".into(), |s| s.to_string_lossy().into_owned())
}

/// The motion of a joint at its reference value undone: the file places the body at
/// q = ref, and statics counts q from the joint's zero (MuJoCo's qpos).
fn unreferenced(j: &MjJoint) -> Isometry3<f64> {
    match j.kind {
        Kind::Hinge => Isometry3::from_parts(
            Translation3::identity(),
            UnitQuaternion::from_scaled_axis(j.axis * -j.reference),
        ),
        _ => Isometry3::from_parts(
            Translation3::from(j.axis * -j.reference),
            UnitQuaternion::identity(),
        ),
    }
}

/// The bodies from below `root` down to `tip`, in order from the root.
fn chain_path(bodies: &[Body], root: usize, tip: usize, tip_name: &str, source: &str) -> Result<Vec<usize>> {
    let mut path = Vec::new();
    let mut at = tip;
    while at != root {
        path.push(at);
        at = bodies[at].parent.ok_or_else(|| Error::Model {
            source_name: source.into(),
            message: format!(
                "the tip '{tip_name}' does not hang from the root body '{}'",
                bodies[root].name
            ),
        })?;
    }
    path.reverse();
    Ok(path)
}

/// The model joint of a hinge or slide, placed in its parent joint's frame; its mass is
/// filled in once the bodies it carries are known.
fn model_joint(j: &MjJoint, placement: Isometry3<f64>) -> Result<Joint> {
    let kind = match j.kind {
        Kind::Hinge => JointKind::Revolute,
        Kind::Slide => JointKind::Prismatic,
        k => {
            return Err(Error::Parse {
                location: j.at.clone(),
                message: format!(
                    "joint '{}' on the chain is a {} joint: only hinge and slide joints form a serial arm",
                    j.name,
                    if k == Kind::Ball { "ball" } else { "free" }
                ),
            })
        }
    };
    Ok(Joint {
        name: j.name.clone(),
        kind,
        placement,
        axis: nalgebra::Unit::new_unchecked(j.axis),
        mass: 0.0,
        com: Vector3::zeros(),
        limits: j.range,
        tau_max: None,
        tau_min: None,
        drive: Default::default(),
    })
}

fn build(
    reader: Reader,
    name: String,
    gravity: Vector3<f64>,
    choice: &ChainChoice,
    equalities: &equality::Equalities,
) -> Result<Loaded> {
    let Reader { bodies, source, .. } = reader;
    let root = match &choice.root {
        Some(r) => bodies
            .iter()
            .position(|b| &b.name == r)
            .ok_or_else(|| tip::no_such(&bodies, source, "root", r))?,
        None => 0,
    };
    let tip = tip::choose(&bodies, root, choice, source)?;
    let path = chain_path(&bodies, root, tip.body, &tip.name, source)?;
    // The root's pose in the world at qpos0: the chain is placed there.
    let mut base = Isometry3::identity();
    let mut b = root;
    while let Some(p) = bodies[b].parent {
        base = bodies[b].frame * base;
        b = p;
    }
    let mut joints: Vec<Joint> = Vec::new();
    let mut pending = Isometry3::identity();
    // Each path body: the model joint that moves it, and its frame in that joint's frame.
    let mut carried: Vec<(usize, Option<usize>, Isometry3<f64>)> = Vec::new();
    for &b in &path {
        pending *= bodies[b].frame;
        for j in &bodies[b].joints {
            let through = Isometry3::translation(j.pos.x, j.pos.y, j.pos.z);
            joints.push(model_joint(j, pending * through * unreferenced(j))?);
            pending = through.inverse();
        }
        carried.push((b, joints.len().checked_sub(1), pending));
    }
    let tool = pending * tip.offset;
    let on_path: std::collections::HashSet<usize> = path.iter().copied().collect();
    if joints.is_empty() {
        return Err(Error::Model {
            source_name: source.into(),
            message: format!(
                "no hinge or slide joint between '{}' and '{}'",
                bodies[root].name, tip.name
            ),
        });
    }
    let mut warnings = Vec::new();
    let chain = carry::Chain {
        bodies: &bodies,
        carried: &carried,
        on_path: &on_path,
    };
    let (joints, coupling) = carry::couple_and_carry(&chain, joints, equalities, &mut warnings, source)?;
    let mut robot = Robot {
        name,
        convention: "mjcf".into(),
        description: None,
        joints,
        base,
        tool,
        gravity,
        // MuJoCo's default gravity is part of the format, as meant as a stated one.
        gravity_default: false,
        task_space: TaskSpace::full(),
        planar: false,
        home: None,
        sensor: None,
        rcc: None,
        coupling,
        chain_ends: Some(ChainEnds {
            root: bodies[root].name.clone(),
            tip: tip.name,
            tip_rule: tip.rule,
        }),
    };
    if robot.moves_in_plane() {
        robot.task_space = TaskSpace::planar(robot.dof());
    }
    robot.planar = robot.is_planar();
    robot.validate(source)?;
    Ok(Loaded { robot, warnings })
}

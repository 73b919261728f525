//! Spec entries (`statics run SPEC.yaml`) as typed queries and sweeps: the same checks and
//! defaults as the command line, without going through command-line text.

use super::{Entry, Params, Spec};
use crate::algo::ik::{Elbow, IkOptions};
use crate::algo::linalg::Inversion;
use crate::algo::torques::{check_q, Gravity, Load};
use crate::algo::weighing::ComFit;
use crate::error::{Error, Result};
use crate::input::pose::{self, PoseTemplate};
use crate::input::range::SweepRange;
use crate::input::values;
use crate::model::AngleUnit;
use crate::model::{Frame, Robot};
use crate::query::{ContactPoint, Joints, Measured, Query};
use crate::sweep::{OnFailure, Sweep, Swept};
use std::collections::BTreeMap;

/// An entry's parameters with the spec's defaults applied.
pub struct Resolved<'a> {
    spec: &'a Spec,
    entry: &'a Entry,
    params: &'a Params,
    contact: Option<ContactPoint>,
    /// The spec's folder, where its relative paths start.
    dir: std::path::PathBuf,
}

fn pairs(m: &BTreeMap<String, f64>) -> Vec<(String, f64)> {
    m.iter().map(|(k, v)| (k.clone(), *v)).collect()
}

fn flag_on(v: Option<bool>) -> bool {
    v == Some(true)
}

impl<'a> Resolved<'a> {
    /// `params` of `entry` in `spec`.
    pub fn new(spec: &'a Spec, entry: &'a Entry, params: &'a Params) -> Resolved<'a> {
        Resolved {
            spec,
            entry,
            params,
            contact: None,
            dir: std::path::PathBuf::new(),
        }
    }

    /// The same entry, its relative paths (`load`) read from `dir`.
    pub fn beside(mut self, dir: &std::path::Path) -> Resolved<'a> {
        self.dir = dir.to_path_buf();
        self
    }

    /// The unit of joint values and angles.
    pub fn unit(&self) -> AngleUnit {
        if flag_on(self.params.rad.or(self.spec.rad)) {
            AngleUnit::Radians
        } else {
            AngleUnit::Degrees
        }
    }

    /// Tables' decimals are the command line's default.
    pub fn frame(&self) -> Result<Frame> {
        let f = self
            .params
            .frame
            .as_ref()
            .or(self.entry.frame.as_ref())
            .or(self.spec.frame.as_ref());
        match f.map(String::as_str) {
            None | Some("world") => Ok(Frame::World),
            Some("tool") => Ok(Frame::Tool),
            Some(other) => Err(Error::input(format!("frame: '{other}' is not world or tool"))),
        }
    }

    fn ik(&self, robot: &Robot) -> Result<IkOptions> {
        let elbow = match self
            .params
            .elbow
            .as_ref()
            .or(self.spec.elbow.as_ref())
            .map(String::as_str)
        {
            None | Some("up") => Elbow::Up,
            Some("down") => Elbow::Down,
            Some(other) => return Err(Error::input(format!("elbow: '{other}' is not up or down"))),
        };
        let seed = match &self.params.seed_q {
            Some(s) => {
                check_q(robot, s).map_err(|e| Error::input(format!("seed_q: {e}")))?;
                Some(self.unit().to_internal(robot, s))
            }
            None => None,
        };
        Ok(IkOptions {
            elbow,
            seed,
            ..IkOptions::default()
        })
    }

    /// The entry's joints: `q`, or `pose` solved by inverse kinematics.
    pub fn joints(&self, robot: &Robot) -> Result<Joints> {
        if let Some(q) = &self.params.q {
            return Joints::given(robot, q.clone(), self.unit()).map_err(|e| Error::input(format!("q: {e}")));
        }
        let Some(p) = &self.params.pose else {
            return Err(Error::input("give `q` or `pose`"));
        };
        let template = self.aimed(
            PoseTemplate::from_pairs(robot, &pairs(p), None, self.unit())?,
            robot,
        )?;
        Ok(Joints::pose(template.target(None), self.ik(robot)?, self.unit()))
    }

    fn aimed(&self, template: PoseTemplate, robot: &Robot) -> Result<PoseTemplate> {
        match self.contact {
            Some(c) => template.aimed_at(robot, c.at),
            None => Ok(template),
        }
    }

    fn wrench(&self, robot: &Robot, m: &Option<BTreeMap<String, f64>>, name: &str) -> Result<Vec<f64>> {
        match m {
            Some(m) => values::wrench_from_pairs(name, robot, &pairs(m)),
            None => Ok(vec![0.0; robot.task_space.len()]),
        }
    }

    /// Gravity and the payload, seen from the tool point of the robot the query is asked
    /// of (moved to `at`, if given: the payload stays where it hangs).
    fn load(&self, robot: &Robot) -> Result<Load> {
        let load = match &self.params.load {
            Some(file) => {
                if self.params.payload.is_some() || self.params.payload_com.is_some() {
                    return Err(Error::input(
                        "load: a load file replaces `payload` and `payload_com`; give one or the other",
                    ));
                }
                let bodies = crate::load::tool_load::read(&self.dir.join(file))?;
                let (payload, payload_com) = crate::algo::tool_load::combined(&bodies);
                Load {
                    gravity: self.gravity(),
                    payload,
                    payload_com,
                }
            }
            None => self.given_payload(robot)?,
        };
        Ok(match self.contact {
            Some(c) => c.load(load),
            None => load,
        })
    }

    fn given_payload(&self, robot: &Robot) -> Result<Load> {
        let payload = self.params.payload.unwrap_or(0.0);
        if !payload.is_finite() || payload < 0.0 {
            return Err(Error::input(format!(
                "payload: mass {payload} kg must be a finite number >= 0"
            )));
        }
        let com = self.params.payload_com.as_deref().map(super::list);
        Ok(Load {
            gravity: self.gravity(),
            payload,
            payload_com: values::payload_com("payload_com", robot, com.as_deref(), payload)?,
        })
    }

    /// The point `at` of the tool where the wrench acts, where the entry gives one (not for
    /// `stiffness`, whose `at` is its matrices' reference point): ask the query of the robot
    /// this moves ([`ContactPoint::robot`]) through [`Resolved::at_contact`].
    pub fn contact(&self, robot: &Robot, command: &str) -> Result<Option<ContactPoint>> {
        match (&self.params.at, command) {
            (Some(v), c) if c != "stiffness" => Ok(Some(ContactPoint {
                at: values::offset("at", robot, &super::list(v))?,
            })),
            _ => Ok(None),
        }
    }

    /// The same entry about the robot whose tool point `contact` moved: poses still place
    /// the tool point, the payload stays where it hangs.
    pub fn at_contact(mut self, contact: Option<ContactPoint>) -> Resolved<'a> {
        self.contact = contact;
        self
    }

    fn gravity(&self) -> Gravity {
        if flag_on(self.params.no_gravity) {
            Gravity::Off
        } else {
            Gravity::On
        }
    }

    fn inversion(&self) -> Inversion {
        if flag_on(self.params.pinv) {
            Inversion::PseudoInverse
        } else {
            Inversion::Exact
        }
    }

    /// The efforts and their bands: from `current` (with the drives' friction) or `tau`,
    /// plus `tau_error`.
    fn efforts(&self, robot: &Robot) -> Result<(Vec<f64>, Option<Vec<f64>>)> {
        if self.params.current.is_some() && self.params.tau.is_some() {
            return Err(Error::input("give `tau` or `current`, not both"));
        }
        let tau = match &self.params.current {
            Some(i) => {
                values::per_joint("current", robot, i, "motor currents")?;
                crate::algo::drive::efforts(robot, i)?
            }
            None => self.tau(robot)?,
        };
        let from_currents = self.params.current.is_some();
        let bands = match (&self.params.tau_error, from_currents) {
            (None, false) => None,
            (errors, _) => {
                if let Some(e) = errors {
                    values::per_joint("tau_error", robot, e, "effort errors")?;
                }
                Some(crate::algo::drive::effort_bands(
                    robot,
                    from_currents,
                    errors.as_deref(),
                )?)
            }
        };
        Ok((tau, bands))
    }

    fn tau(&self, robot: &Robot) -> Result<Vec<f64>> {
        let tau = self
            .params
            .tau
            .clone()
            .ok_or_else(|| Error::input("give `tau`"))?;
        values::per_joint("tau", robot, &tau, "joint efforts")?;
        Ok(tau)
    }

    /// The query of a command other than `sweep`.
    pub fn query(&self, robot: &Robot, command: &str) -> Result<Query> {
        Ok(match command {
            "torques" => Query::Torques {
                joints: self.joints(robot)?,
                wrench: self.wrench(robot, &self.params.force, "force")?,
                frame: self.frame()?,
                load: self.load(robot)?,
                currents: flag_on(self.params.currents),
            },
            "wrench" => {
                let (tau, bands) = self.efforts(robot)?;
                Query::Wrench {
                    joints: self.joints(robot)?,
                    tau,
                    frame: self.frame()?,
                    gravity: self.gravity(),
                    inversion: self.inversion(),
                    bands,
                }
            }
            "estimate-mass" => {
                let (tau, bands) = self.efforts(robot)?;
                Query::Mass {
                    measurements: vec![Measured {
                        joints: self.joints(robot)?,
                        tau,
                    }],
                    fit: ComFit::AtTool,
                    inversion: self.inversion(),
                    bands,
                }
            }
            "sensor" => Query::Sensor {
                joints: self.joints(robot)?,
                reading: match &self.params.reading {
                    Some(_) => self.wrench(robot, &self.params.reading, "reading")?,
                    None => return Err(Error::input("give `reading`")),
                },
                frame: self.frame()?,
            },
            "stiffness" => Query::Stiffness {
                joints: self.joints(robot)?,
                frame: self.frame()?,
                wrench: match &self.params.force {
                    Some(_) => Some(self.wrench(robot, &self.params.force, "force")?),
                    None => None,
                },
                at: match &self.params.at {
                    Some(v) => Some(values::offset("at", robot, &super::list(v))?),
                    None => None,
                },
            },
            "jacobian" => Query::Jacobian {
                joints: self.joints(robot)?,
                frame: self.frame()?,
            },
            "ellipsoid" => Query::Ellipsoid {
                joints: self.joints(robot)?,
                frame: self.frame()?,
                length: None,
            },
            "fk" => Query::Fk {
                joints: self.joints(robot)?,
            },
            "ik" => match self.joints(robot)? {
                Joints::Pose(goal) => Query::Ik { goal },
                Joints::Values { .. } => return Err(Error::input("ik needs `pose`")),
            },
            "capacity" => {
                crate::algo::capacity::effort_limits(robot)?;
                let direction = self.wrench(robot, &self.params.direction, "direction")?;
                if direction.iter().all(|v| *v == 0.0) {
                    return Err(Error::input(
                        "direction: the direction is zero; name at least one component",
                    ));
                }
                Query::Capacity {
                    joints: self.joints(robot)?,
                    direction,
                    frame: self.frame()?,
                    payload: self.load(robot)?.payload,
                    payload_com: self.load(robot)?.payload_com,
                }
            }
            "polytope" => {
                crate::algo::capacity::effort_limits_for(robot, "the force polytope needs")?;
                let names = self.params.components.as_ref().map(|c| c.join(","));
                Query::Polytope {
                    joints: self.joints(robot)?,
                    components: values::polytope_components("components", robot, names.as_deref())?,
                    frame: self.frame()?,
                    load: self.load(robot)?,
                }
            }
            other => return Err(Error::input(format!("{other} is not a query"))),
        })
    }

    /// True when effort limits are errors rather than warnings (`strict`).
    pub fn strict(&self) -> bool {
        flag_on(self.params.strict)
    }

    /// The entry's sweep.
    pub fn sweep<'r>(&self, robot: &'r Robot) -> Result<Sweep<'r>> {
        let Some((name, r)) = self.params.vary.as_ref().and_then(|v| v.iter().next()) else {
            return Err(Error::input("a sweep needs `vary`"));
        };
        let parts: Vec<String> = r.iter().map(|x| crate::output::number(*x)).collect();
        let range = SweepRange::parse(&format!("{name}={}", parts.join(":")), self.params.points)?;
        let unit = self.unit();
        let swept = match name.strip_prefix('q').and_then(|k| k.parse::<usize>().ok()) {
            Some(k) => {
                let q = self
                    .params
                    .q
                    .clone()
                    .ok_or_else(|| Error::input(format!("vary {name} needs `q`")))?;
                Swept::joint(robot, k.saturating_sub(1), q, unit)?
            }
            None => {
                let comp = pose::components(robot)?
                    .into_iter()
                    .find(|c| c.name() == name)
                    .ok_or_else(|| {
                        Error::input(format!(
                            "vary: '{name}' is not a pose component of {}",
                            robot.name
                        ))
                    })?;
                let p = self.params.pose.as_ref().map(pairs).unwrap_or_default();
                Swept::Pose {
                    comp,
                    template: self.aimed(PoseTemplate::from_pairs(robot, &p, Some(comp), unit)?, robot)?,
                    ik: self.ik(robot)?,
                }
            }
        };
        let capacity = match &self.params.capacity {
            Some(_) => {
                crate::algo::capacity::effort_limits(robot)?;
                Some(self.wrench(robot, &self.params.capacity, "capacity")?)
            }
            None => None,
        };
        Ok(Sweep {
            robot,
            range,
            swept,
            wrench: self.wrench(robot, &self.params.force, "force")?,
            frame: self.frame()?,
            load: self.load(robot)?,
            unit,
            capacity,
            polytope: None,
            on_failure: if self.strict() {
                OnFailure::Stop
            } else {
                OnFailure::Skip
            },
        })
    }
}

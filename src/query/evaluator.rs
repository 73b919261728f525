//! The evaluator: one robot, its scratch space, and an answer for any [`Query`].

use super::answer::*;
use super::tracker::SeedTracker;
use super::{Joints, Measured, PoseGoal, Query};
use crate::algo::capacity::{capacity_of, payload_capacity, Capacity};
use crate::algo::ellipsoid::force_ellipsoid_scaled;
use crate::algo::fk::fk_unchecked;
use crate::algo::ik::{self, IkOptions, IkWorkspace};
use crate::algo::jacobian::tool_jacobian;
use crate::algo::linalg::Inversion;
use crate::algo::linalg::{condition_number, manipulability};
use crate::algo::packed::{KernelScratch, TorqueKernel, Wrenches};
use crate::algo::plane::PlaneChain;
use crate::algo::polytope::force_polytope;
use crate::algo::torques::{check_q, check_wrench, torques_unchecked, wrench_from_torques, Gravity, Load};
use crate::algo::weighing::ComFit;
use crate::algo::weighing::{weigh, Measurement};
use crate::error::{Error, Result};
use crate::model::transform::rpy_from_rotation;
use crate::model::{Frame, Robot, Workspace};
use nalgebra::{DVector, Vector6};

/// Answers queries on one robot. Holds the per-query scratch space ([`Workspace`], the IK
/// solver's workspace), so that asking many questions allocates no more than their answers.
///
/// ```
/// use statics::{builtin, Answer, AngleUnit, Evaluator, Joints, Query};
/// let robot = builtin::load("vertical-2r")?;
/// let mut eval = Evaluator::new(&robot);
/// // Example B: weigh the object from the torques measured at (60, -90) deg.
/// let at = Joints::given(&robot, vec![60.0, -90.0], AngleUnit::Degrees)?;
/// let query = Query::mass(vec![statics::query::Measured { joints: at, tau: vec![616.0, 204.0] }]);
/// let Answer::Mass(m) = eval.answer(&query)? else { unreachable!() };
/// assert!((m.weighing.mass - 5.0101).abs() < 1e-4);
/// # Ok::<(), statics::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct Evaluator<'r> {
    robot: &'r Robot,
    ws: Workspace,
    iws: IkWorkspace,
    /// Carries IK seeds from query to query when the evaluator walks a path.
    tracker: Option<SeedTracker>,
    /// The chain in plane coordinates, for an arm that moves in the xy plane.
    plane: Option<PlaneChain>,
    /// The batched torque kernel and its scratch, for a chain without coupled joints:
    /// [`Evaluator::torques`] answers with it, so that a query, a batch row and the Python
    /// module's batches give the same bits.
    kernel: Option<(TorqueKernel, KernelScratch)>,
}

impl<'r> Evaluator<'r> {
    /// An evaluator whose every pose is solved on its own.
    pub fn new(robot: &'r Robot) -> Evaluator<'r> {
        Evaluator {
            robot,
            ws: Workspace::new(robot),
            iws: IkWorkspace::new(robot),
            tracker: None,
            plane: PlaneChain::of(robot),
            kernel: TorqueKernel::new(robot).map(|k| {
                let s = k.scratch();
                (k, s)
            }),
        }
    }

    /// An evaluator for a path of poses (sweeps, logs): each numerical IK solve starts
    /// from the previous answer, so the branch stays continuous.
    pub fn tracking(robot: &'r Robot) -> Evaluator<'r> {
        Evaluator {
            tracker: Some(SeedTracker::new()),
            ..Evaluator::new(robot)
        }
    }

    /// The robot.
    pub fn robot(&self) -> &'r Robot {
        self.robot
    }

    /// The scratch space after the last evaluation (frames, Jacobian, G, tau).
    pub fn workspace(&self) -> &Workspace {
        &self.ws
    }

    /// True when this robot's poses are solved in closed form.
    pub fn closed_form(&self) -> bool {
        self.iws.closed_form()
    }

    /// Solves a pose into `q` (internal units), carrying the seed when tracking.
    /// Allocation-free from a warm start.
    pub fn solve_pose(&mut self, goal: &PoseGoal, q: &mut [f64]) -> Result<()> {
        match &mut self.tracker {
            Some(t) => t.solve(self.robot, &mut self.ws, &mut self.iws, &goal.target, &goal.ik, q),
            None => ik::solve(self.robot, &mut self.ws, &mut self.iws, &goal.target, &goal.ik, q),
        }
    }

    /// When tracking, the next pose is solved from `seed` (else afresh with the goal's own
    /// options), as if the path so far had ended there.
    pub fn continue_from(&mut self, opts: &IkOptions, seed: Option<&[f64]>) {
        if let Some(t) = &mut self.tracker {
            t.continue_from(opts, seed);
        }
    }

    /// [`Evaluator::solve_pose`] and then [`Evaluator::torques`] for a caller that checked
    /// every length once (a sweep): the per-point path, with no check repeated.
    pub(crate) fn pose_torques_unchecked(
        &mut self,
        goal: Option<&PoseGoal>,
        q: &mut [f64],
        wrench: &[f64],
        frame: Frame,
        load: Load,
    ) -> Result<&DVector<f64>> {
        // (A sweep of a closed-form planar arm that gravity does not load takes its own
        // path, crate::sweep::closed_form, and does not come here.)
        if let Some(goal) = goal {
            if self.iws.branch_fixed() {
                ik::solve_unchecked(self.robot, &mut self.ws, &mut self.iws, &goal.target, &goal.ik, q)?;
            } else {
                self.solve_pose(goal, q)?;
            }
        }
        if let Some(plane) = self.plane.as_ref().filter(|p| p.gravity_free(load)) {
            // A point of a sweep reads tau and G only.
            plane.torques(q, wrench, frame, self.ws.tau.as_mut_slice());
            self.ws.gravity.fill(0.0);
            return Ok(&self.ws.tau);
        }
        Ok(torques_unchecked(
            self.robot,
            &mut self.ws,
            q,
            wrench,
            frame,
            load,
        ))
    }

    /// The configuration a query's joints stand for.
    pub fn resolve(&mut self, joints: &Joints) -> Result<Configuration> {
        match joints {
            Joints::Values { internal, shown } => {
                check_q(self.robot, internal)?;
                Ok(Configuration {
                    q: internal.clone(),
                    shown: shown.clone(),
                })
            }
            Joints::Pose(goal) => {
                let mut q = vec![0.0; self.robot.dof()];
                self.solve_pose(goal, &mut q)?;
                let shown = goal.unit.to_user(self.robot, &q);
                Ok(Configuration { q, shown })
            }
        }
    }

    /// `tau = J^T F + G(q)` into the workspace's `tau` and `gravity` (see
    /// [`crate::joint_torques`]), from the batched kernel ([`crate::algo::packed`]) unless
    /// joints are coupled; lengths are checked, nothing is allocated. The workspace's
    /// frames and Jacobian are left as they were.
    pub fn torques(&mut self, q: &[f64], wrench: &[f64], frame: Frame, load: Load) -> Result<&DVector<f64>> {
        check_q(self.robot, q)?;
        check_wrench(self.robot, wrench)?;
        if let Some((kernel, scratch)) = &mut self.kernel {
            kernel.torques(
                scratch,
                q,
                Wrenches::One(wrench),
                (frame, load),
                self.ws.tau.as_mut_slice(),
                Some(self.ws.gravity.as_mut_slice()),
            )?;
            return Ok(&self.ws.tau);
        }
        Ok(torques_unchecked(
            self.robot,
            &mut self.ws,
            q,
            wrench,
            frame,
            load,
        ))
    }

    /// The force capacity along `direction` (six components) at `q`; see
    /// [`crate::algo::capacity::capacity`].
    pub fn capacity(
        &mut self,
        q: &[f64],
        direction: &Vector6<f64>,
        frame: Frame,
        load: Load,
    ) -> Result<Capacity> {
        capacity_of(
            self.robot,
            &mut self.ws,
            q,
            direction,
            frame,
            load.payload,
            &load.payload_com,
        )
    }

    /// Every solution of a pose, the one the other commands would use first.
    fn ik(&mut self, goal: &PoseGoal) -> Result<IkAnswer> {
        super::ik_answer::every_solution(
            self.robot,
            &mut self.ws,
            &mut self.iws,
            goal,
            self.tracker.as_mut(),
        )
    }

    /// The force polytope at `q` (internal units, checked by the caller), for sweeps.
    pub fn polytope_at(
        &mut self,
        q: &[f64],
        components: &[crate::model::Component],
        frame: Frame,
        load: Load,
    ) -> Result<crate::algo::polytope::Polytope> {
        force_polytope(self.robot, &mut self.ws, q, components, frame, load)
    }

    /// The force polytope at `joints`.
    fn polytope(
        &mut self,
        joints: &Joints,
        components: &[crate::model::Component],
        frame: Frame,
        load: Load,
    ) -> Result<PolytopeAnswer> {
        let at = self.resolve(joints)?;
        let polytope = force_polytope(self.robot, &mut self.ws, &at.q, components, frame, load)?;
        Ok(PolytopeAnswer { at, polytope })
    }

    /// Answers `query`.
    pub fn answer(&mut self, query: &Query) -> Result<Answer> {
        let robot = self.robot;
        Ok(match query {
            Query::Torques {
                joints,
                wrench,
                frame,
                load,
                currents,
            } => Answer::Torques(self.torques_answer(joints, wrench, *frame, *load, *currents)?),
            Query::Wrench {
                joints,
                tau,
                frame,
                gravity,
                inversion,
                bands,
            } => Answer::Wrench(self.wrench_answer(
                joints,
                tau,
                *frame,
                *gravity,
                *inversion,
                bands.as_deref(),
            )?),
            Query::Mass {
                measurements,
                fit,
                inversion,
                bands,
            } => Answer::Mass(self.mass(measurements, *fit, *inversion, bands.as_deref())?),
            Query::Jacobian { joints, frame } => Answer::Jacobian(self.jacobian(joints, *frame)?),
            Query::Fk { joints } => Answer::Fk(self.fk(joints)?),
            Query::Ik { goal } => Answer::Ik(self.ik(goal)?),
            Query::Capacity {
                joints,
                direction,
                frame,
                payload,
                payload_com,
            } => {
                check_wrench(robot, direction)?;
                let at = self.resolve(joints)?;
                let six = robot.task_space.to_six(direction);
                let capacity = capacity_of(robot, &mut self.ws, &at.q, &six, *frame, *payload, payload_com)?;
                let payload = payload_capacity(robot, &mut self.ws, &at.q)?;
                Answer::Capacity(CapacityAnswer {
                    at,
                    capacity,
                    payload,
                })
            }
            Query::Polytope {
                joints,
                components,
                frame,
                load,
            } => Answer::Polytope(self.polytope(joints, components, *frame, *load)?),
            Query::Ellipsoid {
                joints,
                frame,
                length,
            } => {
                let at = self.resolve(joints)?;
                let ellipsoid = force_ellipsoid_scaled(robot, &mut self.ws, &at.q, *frame, *length)?;
                Answer::Ellipsoid(EllipsoidAnswer { at, ellipsoid })
            }
            Query::Sensor {
                joints,
                reading,
                frame,
            } => {
                let at = self.resolve(joints)?;
                let wrench =
                    crate::algo::sensor::contact_wrench(robot, &mut self.ws, &at.q, reading, *frame)?;
                Answer::Sensor(super::SensorAnswer { at, wrench })
            }
            Query::Stiffness {
                joints,
                frame,
                wrench,
                at,
            } => Answer::Stiffness(self.stiffness_answer(
                joints,
                *frame,
                wrench.as_deref(),
                at.unwrap_or_default(),
            )?),
        })
    }

    fn torques_answer(
        &mut self,
        joints: &Joints,
        wrench: &[f64],
        frame: Frame,
        load: Load,
        currents: bool,
    ) -> Result<TorquesAnswer> {
        let robot = self.robot;
        let at = self.resolve(joints)?;
        let tau = self.torques(&at.q, wrench, frame, load)?.as_slice().to_vec();
        let (currents, current_bands) = match currents {
            true => (
                Some(crate::algo::drive::currents(robot, &tau)?),
                Some(crate::algo::drive::current_bands(robot, &tau)?),
            ),
            false => (None, None),
        };
        let utilisation = robot
            .joints
            .iter()
            .zip(&tau)
            .map(|(j, t)| j.utilisation(*t))
            .collect();
        let wrench_world = match frame {
            Frame::Tool => Some(self.in_world_axes(&at.q, wrench)?),
            Frame::World => None,
        };
        Ok(TorquesAnswer {
            at,
            tau,
            gravity: self.ws.gravity.as_slice().to_vec(),
            utilisation,
            currents,
            current_bands,
            wrench_world,
        })
    }

    /// A task-space wrench in tool axes at `q`, turned into world axes (the components the
    /// task space lacks taken as zero, the answer's components the task space's).
    fn in_world_axes(&mut self, q: &[f64], wrench: &[f64]) -> Result<Vec<f64>> {
        let mut out = Vec::with_capacity(wrench.len());
        self.world_axes_into(q, wrench, &mut out)?;
        Ok(out)
    }

    /// [`Self::in_world_axes`], appended to `out` (no allocation of its own, for batch rows).
    pub(crate) fn world_axes_into(&mut self, q: &[f64], wrench: &[f64], out: &mut Vec<f64>) -> Result<()> {
        let turn = crate::algo::fk::forward_kinematics(self.robot, &mut self.ws, q)?.rotation;
        let comps = self.robot.task_space.components();
        let mut six = [0.0; 6];
        for (c, v) in comps.iter().zip(wrench) {
            six[c.row()] = *v;
        }
        let f = turn * nalgebra::Vector3::new(six[0], six[1], six[2]);
        let m = turn * nalgebra::Vector3::new(six[3], six[4], six[5]);
        let world = [f.x, f.y, f.z, m.x, m.y, m.z];
        out.extend(comps.iter().map(|c| world[c.row()]));
        Ok(())
    }

    fn wrench_answer(
        &mut self,
        joints: &Joints,
        tau: &[f64],
        frame: Frame,
        gravity: Gravity,
        inversion: Inversion,
        bands: Option<&[f64]>,
    ) -> Result<WrenchAnswer> {
        let at = self.resolve(joints)?;
        let load = Load {
            gravity,
            ..Load::default()
        };
        let solution = wrench_from_torques(self.robot, &mut self.ws, &at.q, tau, frame, load, inversion)?;
        let err = match bands {
            Some(bands) => Some(self.wrench_error(&at.q, tau, &solution.x, frame, load, inversion, bands)?),
            None => None,
        };
        Ok(WrenchAnswer { at, solution, err })
    }

    fn stiffness_answer(
        &mut self,
        joints: &Joints,
        frame: Frame,
        wrench: Option<&[f64]>,
        point: [f64; 3],
    ) -> Result<StiffnessAnswer> {
        let at = self.resolve(joints)?;
        let compliance =
            crate::algo::stiffness::compliance_at(self.robot, &mut self.ws, &at.q, frame, point)?;
        let deflection = match wrench {
            Some(w) => Some(crate::algo::stiffness::deflection(
                self.robot,
                &mut self.ws,
                &at.q,
                w,
                frame,
                point,
            )?),
            None => None,
        };
        Ok(StiffnessAnswer {
            at,
            compliance,
            deflection,
        })
    }

    /// The worst-case change of the wrench `x` solved from `tau` when each effort may be off
    /// by its band.
    #[allow(clippy::too_many_arguments)]
    fn wrench_error(
        &mut self,
        q: &[f64],
        tau: &[f64],
        x: &DVector<f64>,
        frame: Frame,
        load: Load,
        inversion: Inversion,
        bands: &[f64],
    ) -> Result<Vec<f64>> {
        let robot = self.robot;
        crate::algo::torques::check_tau(robot, bands)?;
        // F is linear in tau: column i of its sensitivity is what a unit change of effort i
        // does (gravity cancels in the difference).
        let mut columns = Vec::with_capacity(robot.dof());
        for i in 0..robot.dof() {
            let mut t = tau.to_vec();
            t[i] += 1.0;
            let moved = wrench_from_torques(robot, &mut self.ws, q, &t, frame, load, inversion)?;
            columns.push((&moved.x - x).as_slice().to_vec());
        }
        Ok(crate::algo::drive::worst_case(&columns, bands))
    }

    fn mass(
        &mut self,
        measurements: &[Measured],
        fit: ComFit,
        inversion: Inversion,
        bands: Option<&[f64]>,
    ) -> Result<MassAnswer> {
        let at = measurements
            .iter()
            .map(|m| self.resolve(&m.joints))
            .collect::<Result<Vec<_>>>()?;
        let ms: Vec<Measurement> = at
            .iter()
            .zip(measurements)
            .map(|(c, m)| Measurement {
                q: c.q.clone(),
                tau: m.tau.clone(),
            })
            .collect();
        let weighing = weigh(self.robot, &mut self.ws, &ms, fit, inversion)?;
        let mass_err = match bands {
            Some(bands) => {
                crate::algo::torques::check_tau(self.robot, bands)?;
                // The fitted mass is linear in every measured effort: its worst case adds
                // |d mass / d tau| times each effort's band, over measurements and joints.
                let mut err = 0.0;
                for k in 0..ms.len() {
                    for (i, band) in bands.iter().enumerate() {
                        let mut moved = ms.clone();
                        moved[k].tau[i] += 1.0;
                        let m = weigh(self.robot, &mut self.ws, &moved, fit, inversion)?.mass;
                        err += (m - weighing.mass).abs() * band;
                    }
                }
                Some(err)
            }
            None => None,
        };
        Ok(MassAnswer {
            at,
            tau: measurements.iter().map(|m| m.tau.clone()).collect(),
            weighing,
            mass_err,
        })
    }

    fn jacobian(&mut self, joints: &Joints, frame: Frame) -> Result<JacobianAnswer> {
        let at = self.resolve(joints)?;
        fk_unchecked(self.robot, &mut self.ws, &at.q);
        tool_jacobian(self.robot, &mut self.ws, frame);
        let matrix = self.ws.task_jacobian.clone();
        if matrix.iter().any(|v| !v.is_finite()) {
            return Err(Error::input("the Jacobian is not finite at this configuration"));
        }
        Ok(JacobianAnswer {
            at,
            condition: condition_number(&matrix),
            manipulability: manipulability(&matrix),
            matrix,
        })
    }

    fn fk(&mut self, joints: &Joints) -> Result<FkAnswer> {
        let robot = self.robot;
        let at = self.resolve(joints)?;
        let tool = *fk_unchecked(robot, &mut self.ws, &at.q);
        let phi = robot.planar.then(|| {
            // In-plane tool angle relative to the base: the planar arm's orientation
            // coordinate.
            let rel = (robot.base.rotation.inverse() * tool.rotation).to_rotation_matrix();
            rel[(1, 0)].atan2(rel[(0, 0)])
        });
        Ok(FkAnswer {
            at,
            tool,
            rpy: rpy_from_rotation(&tool.rotation),
            phi,
        })
    }
}

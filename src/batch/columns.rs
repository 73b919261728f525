//! A batch file's column layout: where each row's joint values, efforts, currents and
//! wrench come from, what passes through, and the output's column names.

#[allow(clippy::wildcard_imports)]
use super::*;

/// Where a row's joint values come from.
pub(super) enum JointSource {
    /// Columns q1..qn.
    Columns(Vec<usize>),
    /// Pose columns (all of the robot's pose components), solved by inverse kinematics.
    Pose(Vec<(usize, String)>),
    /// The same values for every row.
    Fixed(Vec<f64>),
}

pub(super) struct Layout {
    pub(super) joints: JointSource,
    /// Columns tau1..taun, if present.
    pub(super) tau: Option<Vec<usize>>,
    /// Columns i1..in (motor currents), where there are no tau columns.
    pub(super) currents: Option<Vec<usize>>,
    /// Wrench columns present: (column, index in the task space).
    pub(super) force: Vec<(usize, usize)>,
    /// Columns passed through, in input order: every column of the input.
    pub(super) passthrough: Vec<usize>,
    /// Input columns that hold a result's very quantity under its name (q1 given as joint
    /// 1's value): that result is left out, the input column stands for it.
    pub(super) restated: Vec<String>,
    /// For each result column, whether it is written (not restated by an input column).
    pub(super) keep: Vec<bool>,
}

pub(super) fn columns(header: &csv::StringRecord, prefix: &str, n: usize) -> Option<Vec<usize>> {
    let found: Vec<Option<usize>> = (1..=n)
        .map(|i| header.iter().position(|h| h == format!("{prefix}{i}")))
        .collect();
    found
        .iter()
        .all(Option::is_some)
        .then(|| found.into_iter().flatten().collect())
}

/// The header's joint-value columns: q1..qn, or the robot's joint names in any order (as a
/// ROS `joint_states` export writes them); `None` where neither set is complete. A header
/// with some of each is an error: which column is which joint would be a guess.
pub(crate) fn joint_columns(
    header: &csv::StringRecord,
    robot: &Robot,
    source: &str,
) -> Result<Option<Vec<usize>>> {
    let n = robot.dof();
    let at = |name: &str| header.iter().position(|h| h == name);
    let numbered: Vec<Option<usize>> = (1..=n).map(|i| at(&format!("q{i}"))).collect();
    let named: Vec<Option<usize>> = robot.joints.iter().map(|j| at(&j.name)).collect();
    let complete = |v: &[Option<usize>]| {
        v.iter()
            .all(Option::is_some)
            .then(|| v.iter().flatten().copied().collect())
    };
    let (by_number, by_name): (Option<Vec<usize>>, Option<Vec<usize>>) =
        (complete(&numbered), complete(&named));
    // A joint named q2 is its own column either way.
    let extra_names: Vec<&str> = robot
        .joints
        .iter()
        .zip(&named)
        .filter(|(_, c)| c.is_some_and(|c| !numbered.contains(&Some(c))))
        .map(|(j, _)| j.name.as_str())
        .collect();
    let any_numbered = numbered.iter().any(Option::is_some);
    if any_numbered && !extra_names.is_empty() && by_number != by_name {
        return Err(Error::input(format!(
            "{source}: the header names joint columns both as q1..q{n} and by the joints' names ({}): keep one way",
            extra_names.join(", ")
        )));
    }
    Ok(by_number.or(by_name))
}

/// The names of the input columns that hold a result's very quantity under its name: q_k
/// columns used as joint k's value, tau_k columns used as joint k's effort.
fn restated(header: &csv::StringRecord, joints: &JointSource, tau: Option<&[usize]>) -> Vec<String> {
    let named = |cols: &[usize], prefix: &str| -> Vec<String> {
        cols.iter()
            .enumerate()
            .filter(|(k, c)| header[**c] == format!("{prefix}{}", k + 1))
            .map(|(_, c)| header[*c].to_string())
            .collect()
    };
    let mut out = match joints {
        JointSource::Columns(c) => named(c, "q"),
        _ => Vec::new(),
    };
    if let Some(c) = tau {
        out.extend(named(c, "tau"));
    }
    out
}

/// Refuses a one-column header that holds another separator: the file is not comma-separated.
pub(super) fn check_separator(header: &csv::StringRecord, source: &str) -> Result<()> {
    if header.len() != 1 {
        return Ok(());
    }
    let only = &header[0];
    match [';', '\t', '|'].into_iter().find(|d| only.contains(*d)) {
        Some(d) => {
            let shown = if d == '\t' {
                "a tab".to_string()
            } else {
                format!("'{d}'")
            };
            Err(Error::input(format!(
                "{source}: the header is one column named `{only}`: the values seem to be separated by {shown}, not ','; \
                 give the separator (the command line's --delimiter) or convert the file"
            )))
        }
        None => Ok(()),
    }
}

impl Batch<'_> {
    pub(super) fn layout(&self, header: &csv::StringRecord, source: &str) -> Result<Layout> {
        let robot = self.robot;
        let n = robot.dof();
        let mut used = vec![false; header.len()];
        let mut pose_names: Vec<String> = pose::components(robot)
            .map(|c| c.iter().map(|p| p.name().to_string()).collect())
            .unwrap_or_default();
        // An orientation may come as a quaternion: qw, qx, qy, qz columns for roll, pitch, yaw.
        let angles = ["roll", "pitch", "yaw"];
        if pose_names.iter().any(|n| n == "yaw")
            && pose::QUATERNION.iter().all(|q| header.iter().any(|h| h == *q))
        {
            pose_names.retain(|n| !angles.contains(&n.as_str()));
            pose_names.extend(pose::QUATERNION.iter().map(|q| q.to_string()));
        }
        let pose_cols: Vec<(usize, String)> = pose_names
            .iter()
            .filter_map(|p| header.iter().position(|h| h == p).map(|i| (i, p.clone())))
            .collect();
        check_separator(header, source)?;
        if let Job::Torques { currents: true, .. } = self.job {
            crate::algo::drive::check_motors(robot).map_err(|e| Error::input(format!("--currents: {e}")))?;
        }
        let joints = if let Some(cols) = joint_columns(header, robot, source)? {
            JointSource::Columns(cols)
        } else if !pose_cols.is_empty() {
            if pose_cols.len() != pose_names.len() {
                return Err(Error::input(format!(
                    "{source}: the header has some pose columns but not all of {}",
                    pose_names.join(", ")
                )));
            }
            if self.at.is_some() {
                robot.check_orientation_fixed(&format!("{source}: pose columns with --at"))?;
            }
            JointSource::Pose(pose_cols)
        } else if let Some(q) = &self.fixed {
            JointSource::Fixed(q.clone())
        } else {
            return Err(Error::MissingColumns {
                source_name: source.to_string(),
                columns: format!(
                    "q1..q{n} or the joint names {} (or the pose columns {})",
                    robot
                        .joints
                        .iter()
                        .map(|j| j.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", "),
                    pose_names.join(", ")
                ),
                instead: "joint values or a pose",
            });
        };
        match &joints {
            JointSource::Columns(c) => c.iter().for_each(|i| used[*i] = true),
            JointSource::Pose(c) => c.iter().for_each(|(i, _)| used[*i] = true),
            JointSource::Fixed(_) => {}
        }
        let tau = match &self.job {
            Job::Wrench { tau: default, .. } | Job::Mass { tau: default, .. } => {
                let cols = columns(header, "tau", n);
                if cols.is_none() && default.is_none() && columns(header, "i", n).is_none() {
                    return Err(Error::MissingColumns {
                        source_name: source.to_string(),
                        columns: format!("tau1..tau{n} (or motor currents i1..i{n})"),
                        instead: "joint efforts",
                    });
                }
                cols
            }
            _ => None,
        };
        if let Some(c) = &tau {
            c.iter().for_each(|i| used[*i] = true);
        }
        let currents = match (&self.job, &tau) {
            (Job::Wrench { .. } | Job::Mass { .. }, None) => columns(header, "i", n),
            _ => None,
        };
        if let Some(c) = &currents {
            c.iter().for_each(|i| used[*i] = true);
        }
        let force = self.force_columns(header, source, &mut used)?;
        let passthrough = (0..header.len()).collect();
        let restated = restated(header, &joints, tau.as_deref());
        Ok(Layout {
            joints,
            tau,
            currents,
            force,
            passthrough,
            restated,
            keep: Vec::new(),
        })
    }

    /// Where a row's wrench is: the sensor's reading (required, and left in the
    /// passthrough so that the rows keep it beside the answer) or a torque row's own
    /// wrench (optional, in place of the command line's).
    pub(super) fn force_columns(
        &self,
        header: &csv::StringRecord,
        source: &str,
        used: &mut [bool],
    ) -> Result<Vec<(usize, usize)>> {
        let robot = self.robot;
        let mut force = Vec::new();
        for (k, c) in robot.task_space.components().iter().enumerate() {
            let at = header.iter().position(|h| h == c.wrench_name());
            match (&self.job, at) {
                (Job::Sensor { .. }, Some(i)) => force.push((i, k)),
                (Job::Sensor { .. }, None) => {
                    return Err(Error::MissingColumns {
                        source_name: source.to_string(),
                        columns: robot.task_space.wrench_names(),
                        instead: "a sensor reading",
                    })
                }
                (Job::Torques { .. }, Some(i)) => {
                    used[i] = true;
                    force.push((i, k));
                }
                _ => {}
            }
        }
        Ok(force)
    }

    /// The names of the result columns, after the passed-through ones.
    pub fn result_names(&self) -> Vec<String> {
        self.names(false)
    }

    /// The result columns; `errors`: rows carry worst-case errors (efforts from currents).
    pub(super) fn names(&self, errors: bool) -> Vec<String> {
        let names = self.plain_names();
        if !errors {
            return names;
        }
        // Each error right after its value, as in a single query's record.
        let erred: Vec<String> = match self.job {
            Job::Mass { .. } => vec!["mass".into()],
            _ => self
                .robot
                .task_space
                .components()
                .iter()
                .map(|c| c.wrench_name().to_string())
                .collect(),
        };
        names
            .into_iter()
            .flat_map(|n| {
                let err = erred.contains(&n).then(|| format!("{n}_err"));
                std::iter::once(n).chain(err)
            })
            .collect()
    }

    pub(super) fn plain_names(&self) -> Vec<String> {
        let robot = self.robot;
        let n = robot.dof();
        let comps = robot.task_space.components();
        let wrench = || comps.iter().map(|c| c.wrench_name().to_string());
        let joint_and_tau = || {
            (1..=n)
                .map(|i| format!("q{i}"))
                .chain((1..=n).map(|i| format!("tau{i}")))
        };
        match &self.job {
            Job::Torques { frame, currents, .. } => (1..=n)
                .map(|i| format!("q{i}"))
                .chain((1..=n).map(|i| format!("tau{i}")))
                .chain((1..=n).map(|i| format!("g{i}")))
                .chain(
                    (0..n)
                        .filter(|i| robot.joints[*i].tau_max.is_some())
                        .map(|i| format!("util{}", i + 1)),
                )
                .chain((1..=n).filter(|_| *currents).map(|i| format!("i{i}")))
                .chain(
                    (1..=n)
                        .filter(|_| *currents)
                        .flat_map(|i| [format!("i{i}_min"), format!("i{i}_max")]),
                )
                .chain(
                    wrench()
                        .filter(|_| *frame == Frame::Tool)
                        .map(|w| format!("{w}_world")),
                )
                .collect(),
            // Each row repeats its joint values and efforts, so that results join back.
            Job::Wrench { .. } => joint_and_tau()
                .chain(wrench())
                .chain(["cond".to_string()])
                .collect(),
            Job::Mass { .. } => joint_and_tau()
                .chain(std::iter::once("mass".to_string()))
                .chain(wrench())
                .chain(["cond".to_string()])
                .collect(),
            Job::Sensor { .. } => (1..=n).map(|i| format!("q{i}")).chain(wrench()).collect(),
            Job::Jacobian { .. } => comps
                .iter()
                .flat_map(|c| (1..=n).map(move |j| format!("{}_q{j}", c.name())))
                .chain(["condition_number".to_string(), "manipulability".to_string()])
                .collect(),
        }
    }
}

/// The output's column names: every input column (renamed `input_NAME` where a written
/// result has that name, as a measured tau1 in a torques log), the results an input column
/// does not restate, and `error`. Sets `layout.keep`.
pub(super) fn output_names(
    header: &csv::StringRecord,
    layout: &mut Layout,
    results: &[String],
) -> Vec<String> {
    layout.keep = results.iter().map(|r| !layout.restated.contains(r)).collect();
    let written: Vec<&String> = results
        .iter()
        .zip(&layout.keep)
        .filter(|(_, k)| **k)
        .map(|(r, _)| r)
        .collect();
    let mut names: Vec<String> = layout
        .passthrough
        .iter()
        .map(|i| {
            let h = &header[*i];
            if written.iter().any(|r| *r == h) || h == "error" {
                format!("input_{h}")
            } else {
                h.to_string()
            }
        })
        .collect();
    names.extend(written.into_iter().cloned());
    names.push("error".into());
    names
}

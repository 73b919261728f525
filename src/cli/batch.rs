//! Batch mode (`--input FILE` or `--input -`): one query per CSV row, streamed row by row,
//! for torques, wrench, estimate-mass and jacobian. Columns the query does not use pass
//! through; a row that cannot be computed gets an `error` cell and the run exits 3.

use super::{warn, Format};
use crate::report::{json_number, number};
use statics::algo::fk::forward_kinematics;
use statics::algo::ik::{self, IkWorkspace};
use statics::algo::jacobian::tool_jacobian;
use statics::algo::linalg::{condition_number, manipulability};
use statics::algo::statics::{joint_torques, wrench_from_torques, Load};
use statics::algo::weighing::{weigh, Measurement};
use statics::input::pose::{self, PoseTemplate};
use statics::input::values;
use statics::model::{Frame, Robot, Workspace};
use statics::{Error, Result};
use std::io::{BufRead, Write};

/// What each row computes, with the command line's defaults.
pub enum Job {
    Torques {
        force: Vec<f64>,
        frame: Frame,
        load: Load,
    },
    Wrench {
        tau: Option<Vec<f64>>,
        frame: Frame,
        load: Load,
        pinv: bool,
    },
    Mass {
        tau: Option<Vec<f64>>,
        pinv: bool,
    },
    Jacobian {
        frame: Frame,
    },
}

/// Where a row's joint values come from.
enum JointSource {
    /// Columns q1..qn.
    Columns(Vec<usize>),
    /// Pose columns (all of the robot's pose components), solved by inverse kinematics.
    Pose(Vec<(usize, String)>),
    /// The command line's --q or --pose, for every row.
    Fixed(Vec<f64>),
}

struct Layout {
    joints: JointSource,
    /// Columns tau1..taun, if present.
    tau: Option<Vec<usize>>,
    /// Wrench columns present: (column, index in the task space).
    force: Vec<(usize, usize)>,
    /// Columns passed through, in input order.
    passthrough: Vec<usize>,
}

fn columns(header: &csv::StringRecord, prefix: &str, n: usize) -> Option<Vec<usize>> {
    let found: Vec<Option<usize>> = (1..=n)
        .map(|i| header.iter().position(|h| h == format!("{prefix}{i}")))
        .collect();
    found
        .iter()
        .all(Option::is_some)
        .then(|| found.into_iter().flatten().collect())
}

fn layout(
    robot: &Robot,
    job: &Job,
    header: &csv::StringRecord,
    fixed_q: Option<Vec<f64>>,
    source: &str,
) -> Result<Layout> {
    let n = robot.dof();
    let mut used = vec![false; header.len()];
    let pose_names: Vec<String> = pose::components(robot)
        .map(|c| c.iter().map(|p| p.name().to_string()).collect())
        .unwrap_or_default();
    let pose_cols: Vec<(usize, String)> = pose_names
        .iter()
        .filter_map(|p| header.iter().position(|h| h == p).map(|i| (i, p.clone())))
        .collect();
    let joints = if let Some(cols) = columns(header, "q", n) {
        JointSource::Columns(cols)
    } else if !pose_cols.is_empty() {
        if pose_cols.len() != pose_names.len() {
            return Err(Error::input(format!(
                "{source}: the header has some pose columns but not all of {}",
                pose_names.join(", ")
            )));
        }
        JointSource::Pose(pose_cols)
    } else if let Some(q) = fixed_q {
        JointSource::Fixed(q)
    } else {
        return Err(Error::input(format!(
            "{source}: the header needs columns q1..q{n} (or the pose columns {}), or give --q or --pose for every row",
            pose_names.join(", ")
        )));
    };
    match &joints {
        JointSource::Columns(c) => c.iter().for_each(|i| used[*i] = true),
        JointSource::Pose(c) => c.iter().for_each(|(i, _)| used[*i] = true),
        JointSource::Fixed(_) => {}
    }
    let tau = match job {
        Job::Wrench { tau: default, .. } | Job::Mass { tau: default, .. } => {
            let cols = columns(header, "tau", n);
            if cols.is_none() && default.is_none() {
                return Err(Error::input(format!(
                    "{source}: the header needs columns tau1..tau{n}, or give --tau for every row"
                )));
            }
            cols
        }
        _ => None,
    };
    if let Some(c) = &tau {
        c.iter().for_each(|i| used[*i] = true);
    }
    let mut force = Vec::new();
    if matches!(job, Job::Torques { .. }) {
        for (k, c) in robot.task_space.components().iter().enumerate() {
            if let Some(i) = header.iter().position(|h| h == c.wrench_name()) {
                used[i] = true;
                force.push((i, k));
            }
        }
    }
    let passthrough = (0..header.len()).filter(|i| !used[*i]).collect();
    Ok(Layout {
        joints,
        tau,
        force,
        passthrough,
    })
}

fn result_names(robot: &Robot, job: &Job) -> Vec<String> {
    let n = robot.dof();
    let comps = robot.task_space.components();
    let wrench = || comps.iter().map(|c| c.wrench_name().to_string());
    match job {
        Job::Torques { .. } => (1..=n)
            .map(|i| format!("q{i}"))
            .chain((1..=n).map(|i| format!("tau{i}")))
            .chain((1..=n).map(|i| format!("g{i}")))
            .collect(),
        Job::Wrench { .. } => wrench().collect(),
        Job::Mass { .. } => std::iter::once("mass".to_string()).chain(wrench()).collect(),
        Job::Jacobian { .. } => comps
            .iter()
            .flat_map(|c| (1..=n).map(move |j| format!("{}_q{j}", c.name())))
            .chain(["condition_number".to_string(), "manipulability".to_string()])
            .collect(),
    }
}

/// Per-row scratch space.
struct Row<'a> {
    robot: &'a Robot,
    ws: Workspace,
    iws: IkWorkspace,
    rad: bool,
    opts: ik::IkOptions,
}

impl Row<'_> {
    fn cell(record: &csv::StringRecord, i: usize, name: &str) -> std::result::Result<f64, String> {
        let text = record.get(i).unwrap_or("");
        values::number("", name, text).map_err(|e| e.to_string().trim_start_matches(": ").to_string())
    }

    fn joints(
        &mut self,
        layout: &Layout,
        record: &csv::StringRecord,
    ) -> std::result::Result<(Vec<f64>, Vec<f64>), String> {
        match &layout.joints {
            JointSource::Columns(cols) => {
                let user: Vec<f64> = cols
                    .iter()
                    .enumerate()
                    .map(|(k, i)| Row::cell(record, *i, &format!("q{}", k + 1)))
                    .collect::<std::result::Result<_, _>>()?;
                let internal = values::joints_to_internal(self.robot, &user, self.rad);
                Ok((user, internal))
            }
            JointSource::Pose(cols) => {
                let text: Vec<String> = cols
                    .iter()
                    .map(|(i, name)| Row::cell(record, *i, name).map(|v| format!("{name}={v}")))
                    .collect::<std::result::Result<_, _>>()?;
                let template = PoseTemplate::parse(self.robot, Some(&text.join(",")), None, self.rad)
                    .map_err(|e| e.to_string())?;
                let mut q = vec![0.0; self.robot.dof()];
                ik::solve(
                    self.robot,
                    &mut self.ws,
                    &mut self.iws,
                    &template.target(None),
                    &self.opts,
                    &mut q,
                )
                .map_err(|e| e.to_string())?;
                if !self.iws.closed_form() {
                    self.opts.seed = Some(q.clone());
                }
                Ok((values::joints_to_user(self.robot, &q, self.rad), q))
            }
            JointSource::Fixed(q) => Ok((values::joints_to_user(self.robot, q, self.rad), q.clone())),
        }
    }

    fn tau(
        layout: &Layout,
        record: &csv::StringRecord,
        default: &Option<Vec<f64>>,
    ) -> std::result::Result<Vec<f64>, String> {
        match (&layout.tau, default) {
            (Some(cols), _) => cols
                .iter()
                .enumerate()
                .map(|(k, i)| Row::cell(record, *i, &format!("tau{}", k + 1)))
                .collect(),
            (None, Some(t)) => Ok(t.clone()),
            (None, None) => Err("no joint efforts".into()),
        }
    }

    /// The result cells of one row, or why it cannot be computed.
    fn compute(
        &mut self,
        job: &Job,
        layout: &Layout,
        record: &csv::StringRecord,
    ) -> std::result::Result<Vec<f64>, String> {
        let (user_q, q) = self.joints(layout, record)?;
        let robot = self.robot;
        let out = match job {
            Job::Torques { force, frame, load } => {
                let mut f = force.clone();
                for (i, k) in &layout.force {
                    f[*k] = Row::cell(record, *i, robot.task_space.components()[*k].wrench_name())?;
                }
                joint_torques(robot, &mut self.ws, &q, &f, *frame, *load);
                user_q
                    .iter()
                    .chain(self.ws.tau.iter())
                    .chain(self.ws.gravity.iter())
                    .copied()
                    .collect()
            }
            Job::Wrench {
                tau,
                frame,
                load,
                pinv,
            } => {
                let t = Row::tau(layout, record, tau)?;
                let sol = wrench_from_torques(robot, &mut self.ws, &q, &t, *frame, *load, *pinv)
                    .map_err(|e| e.to_string())?;
                sol.x.iter().copied().collect()
            }
            Job::Mass { tau, pinv } => {
                let t = Row::tau(layout, record, tau)?;
                let w = weigh(robot, &mut self.ws, &[Measurement { q, tau: t }], false, *pinv)
                    .map_err(|e| e.to_string())?;
                std::iter::once(w.mass)
                    .chain(w.measurements[0].wrench.x.iter().copied())
                    .collect()
            }
            Job::Jacobian { frame } => {
                forward_kinematics(robot, &mut self.ws, &q);
                tool_jacobian(robot, &mut self.ws, *frame);
                let j = &self.ws.task_jacobian;
                let mut v: Vec<f64> = (0..j.nrows())
                    .flat_map(|r| (0..j.ncols()).map(move |c| (r, c)))
                    .map(|(r, c)| j[(r, c)])
                    .collect();
                v.push(condition_number(j));
                v.push(manipulability(j));
                v
            }
        };
        // An infinite condition number is a fact about a singular pose, not a failure.
        let finite = match job {
            Job::Jacobian { .. } => out[..out.len() - 2].iter().all(|v| v.is_finite()),
            _ => out.iter().all(|v| v.is_finite()),
        };
        if !finite {
            return Err("the result is not finite at this configuration".into());
        }
        Ok(out)
    }
}

/// Rows out: CSV through the csv crate (it quotes passed-through text as needed), or a JSON
/// array of objects streamed one per row.
enum Sink<W: Write> {
    Csv(Box<csv::Writer<W>>),
    Json { out: W, rows: u64 },
}

impl<W: Write> Sink<W> {
    fn write(
        &mut self,
        names: &[String],
        text: &[String],
        nums: &[Option<f64>],
        error: Option<&str>,
    ) -> std::io::Result<()> {
        match self {
            Sink::Csv(w) => {
                let mut cells: Vec<String> = text.to_vec();
                cells.extend(
                    nums.iter()
                        .map(|v| v.filter(|x| x.is_finite()).map(number).unwrap_or_default()),
                );
                cells.push(error.unwrap_or("").to_string());
                w.write_record(&cells).map_err(std::io::Error::other)
            }
            Sink::Json { out, rows } => {
                let mut obj = serde_json::Map::new();
                let (text_names, rest) = names.split_at(text.len());
                for (n, t) in text_names.iter().zip(text) {
                    obj.insert(n.clone(), serde_json::Value::String(t.clone()));
                }
                for (n, v) in rest.iter().zip(nums) {
                    obj.insert(
                        n.clone(),
                        v.map_or(serde_json::Value::Null, |x| json_number(x + 0.0)),
                    );
                }
                obj.insert(
                    "error".into(),
                    error.map_or(serde_json::Value::Null, |e| serde_json::Value::String(e.into())),
                );
                let sep = if *rows == 0 { "[\n" } else { ",\n" };
                *rows += 1;
                write!(out, "{sep}{}", serde_json::Value::Object(obj))
            }
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match self {
            Sink::Csv(w) => w.flush(),
            Sink::Json { out, .. } => out.flush(),
        }
    }

    fn finish(mut self) -> std::io::Result<()> {
        if let Sink::Json { out, rows } = &mut self {
            out.write_all(if *rows == 0 { b"[]\n" } else { b"\n]\n" })?;
        }
        self.flush()
    }
}

/// [`run`] for a command with the shared joint arguments: their --q or --pose (if any)
/// applies to rows without joint columns, and their IK settings to pose rows.
pub fn run_with(
    robot: &Robot,
    job: &Job,
    input: &str,
    joints: &super::JointArgs,
    format: Format,
    strict: bool,
) -> Result<String> {
    let fixed = joints.fixed(robot)?;
    run(
        robot,
        job,
        input,
        joints.ik.rad,
        joints.ik.options(robot)?,
        fixed,
        format,
        strict,
    )
}

/// Runs `job` for every row of `input` (a path, or `-` for stdin). Exit status: Ok when
/// every row succeeded; `Error::RowsFailed` (exit 3) when some did; with `strict`, the first
/// bad row is an error (exit 1) and nothing more is written.
#[allow(clippy::too_many_arguments)]
pub fn run(
    robot: &Robot,
    job: &Job,
    input: &str,
    rad: bool,
    opts: ik::IkOptions,
    fixed_q: Option<Vec<f64>>,
    format: Format,
    strict: bool,
) -> Result<String> {
    let from_stdin = input == "-";
    let source = if from_stdin {
        "stdin".to_string()
    } else {
        input.to_string()
    };
    let reader: Box<dyn BufRead> = if from_stdin {
        Box::new(std::io::stdin().lock())
    } else {
        let file = std::fs::File::open(input).map_err(|e| Error::Io {
            path: input.to_string(),
            reason: statics::load::describe_io(&e),
        })?;
        Box::new(std::io::BufReader::with_capacity(1 << 16, file))
    };
    let mut csv_in = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(reader);
    let header = csv_in
        .headers()
        .map_err(|e| Error::input(format!("{source}: {e}")))?
        .clone();
    if header.is_empty() {
        return Err(Error::input(format!("{source}: no header row")));
    }
    let layout = layout(robot, job, &header, fixed_q, &source)?;
    let results = result_names(robot, job);
    // A passed-through column named like a result (tau1 in a torques log) keeps its data
    // under a distinct name.
    let mut names: Vec<String> = layout
        .passthrough
        .iter()
        .map(|i| {
            let h = &header[*i];
            if results.iter().any(|r| r == h) || h == "error" {
                format!("input_{h}")
            } else {
                h.to_string()
            }
        })
        .collect();
    names.extend(results.iter().cloned());
    let stdout = std::io::stdout().lock();
    let out = std::io::BufWriter::with_capacity(1 << 16, stdout);
    let mut sink = match format {
        Format::Csv => {
            let mut w = csv::WriterBuilder::new().from_writer(out);
            let mut head = names.clone();
            head.push("error".into());
            w.write_record(&head).map_err(|e| Error::input(e.to_string()))?;
            Sink::Csv(Box::new(w))
        }
        Format::Json => Sink::Json { out, rows: 0 },
        Format::Table => {
            return Err(Error::input(
                "--input writes csv or json rows: add --format csv or --format json",
            ))
        }
    };
    let io_err = |e: std::io::Error| Error::Write {
        path: "stdout".into(),
        reason: e.to_string(),
    };
    if from_stdin {
        // Whoever feeds a pipe row by row wants each answer as soon as it exists.
        sink.flush().map_err(io_err)?;
    }
    let mut row = Row {
        robot,
        ws: Workspace::new(robot),
        iws: IkWorkspace::new(robot),
        rad,
        opts,
    };
    let (mut total, mut failed) = (0u64, 0u64);
    let mut record = csv::StringRecord::new();
    loop {
        let line = csv_in.position().line();
        match csv_in.read_record(&mut record) {
            Ok(false) => break,
            Ok(true) => {}
            Err(e) => {
                // A malformed record (wrong field count): report it and carry on.
                total += 1;
                failed += 1;
                let why = e.to_string();
                if strict {
                    return Err(Error::input(format!("--strict: {source}:{line}: {why}")));
                }
                eprintln!("error: {source}:{line}: {why}");
                continue;
            }
        }
        let line = record.position().map_or(line, |p| p.line());
        total += 1;
        let text: Vec<String> = layout
            .passthrough
            .iter()
            .map(|i| record.get(*i).unwrap_or("").to_string())
            .collect();
        match row.compute(job, &layout, &record) {
            Ok(v) => {
                let nums: Vec<Option<f64>> = v.into_iter().map(Some).collect();
                sink.write(&names, &text, &nums, None).map_err(io_err)?;
            }
            Err(why) => {
                failed += 1;
                if strict {
                    sink.flush().map_err(io_err)?;
                    return Err(Error::input(format!("--strict: {source}:{line}: {why}")));
                }
                eprintln!("error: {source}:{line}: {why}");
                let nums = vec![None; results.len()];
                sink.write(&names, &text, &nums, Some(&format!("line {line}: {why}")))
                    .map_err(io_err)?;
            }
        }
        if from_stdin {
            sink.flush().map_err(io_err)?;
        }
    }
    sink.finish().map_err(io_err)?;
    if total == 0 {
        warn(&format!("{source}: no rows after the header"));
    }
    if failed > 0 {
        return Err(Error::RowsFailed { failed, total });
    }
    Ok(String::new())
}

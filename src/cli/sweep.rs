//! `statics sweep`: torques across a range of poses (inverse kinematics at every point,
//! each seeded from the last) or of one joint's values, streamed as rows, optionally plotted.

use super::{warn, Format, IkArgs, LoadingArgs, RobotArg};
use crate::report::atomic::{AtomicFile, BUFFER_BYTES};
use crate::report::plot::Plot;
use crate::report::stream::{RowFormat, RowWriter};
use crate::report::table;
use clap::Args;
use statics::algo::ik::{self, IkWorkspace};
use statics::algo::statics::{joint_torques, Load};
use statics::input::pose::{self, PoseComp, PoseTemplate};
use statics::input::range::SweepRange;
use statics::input::values;
use statics::model::{Frame, JointKind, Robot, Workspace};
use statics::{Error, Result};
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};

#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    robot: RobotArg,
    /// What to sweep, from START to STOP (included when the step lands on it) by STEP: a pose
    /// component (x y z phi roll pitch yaw; inverse kinematics at every point) or a joint
    /// (q1..qn; the other joints from --q)
    #[arg(long, value_name = "NAME=START:STOP[:STEP]", allow_hyphen_values = true)]
    vary: String,
    /// Evenly spaced points from START to STOP, instead of a STEP (also lifts the limit of
    /// 10,000,000 points)
    #[arg(long, value_name = "N")]
    points: Option<u64>,
    /// Joint values for a joint sweep (the swept joint's entry is ignored)
    #[arg(long, value_name = "Q1,Q2,..", allow_hyphen_values = true)]
    q: Option<String>,
    #[command(flatten)]
    ik: IkArgs,
    #[command(flatten)]
    loading: LoadingArgs,
    /// Output format [default: from the -o file's extension (.csv, .json), else table]
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Decimals shown in tables (csv and json always carry full precision)
    #[arg(long, default_value_t = 4, value_name = "N", value_parser = clap::value_parser!(u8).range(0..=15))]
    precision: u8,
    /// Write the rows to FILE instead of stdout; FILE is replaced only when the sweep succeeds
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    out_file: Option<PathBuf>,
    /// Also draw the joint efforts against the swept variable as an SVG plot
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Stop with an error at the first point that cannot be solved, or where a joint needs
    /// more than its tau_max, instead of skipping or warning
    #[arg(long)]
    strict: bool,
    /// Add the force capacity along this direction (see `statics capacity`) and the joint
    /// that limits it as columns `capacity`, `limiting_joint`
    #[arg(long, value_name = "fx=..,fy=..", allow_hyphen_values = true)]
    capacity: Option<String>,
}

/// What varies along the sweep.
enum Swept {
    /// Joint index (0-based) and the fixed joint values as given and in internal units.
    Joint(usize, Vec<f64>, Vec<f64>),
    /// A pose component, the rest of the pose fixed.
    Pose(PoseComp, PoseTemplate),
}

fn swept(args: &SweepArgs, robot: &Robot, name: &str) -> Result<Swept> {
    let rad = args.ik.rad;
    let joint = name.strip_prefix('q').and_then(|k| k.parse::<usize>().ok());
    if let Some(k) = joint {
        if k == 0 || k > robot.dof() {
            return Err(Error::input(format!(
                "--vary: {} has joints q1..q{}, not {name}",
                robot.name,
                robot.dof()
            )));
        }
        if args.ik.pose.is_some() {
            return Err(Error::input(
                "--pose is for pose sweeps; a joint sweep takes --q for the other joints",
            ));
        }
        let Some(text) = &args.q else {
            return Err(Error::input(format!(
                "--vary {name} needs --q with the other joints' values (the entry for {name} is ignored)"
            )));
        };
        let (user, internal) = values::joint_values("--q", robot, text, rad)?;
        return Ok(Swept::Joint(k - 1, user, internal));
    }
    let comps = pose::components(robot)?;
    let Some(comp) = comps.iter().copied().find(|c| c.name() == name) else {
        return Err(Error::input(format!(
            "--vary: '{name}' is neither a pose component of {} ({}) nor a joint (q1..q{})",
            robot.name,
            pose::component_names(robot)?,
            robot.dof()
        )));
    };
    if args.q.is_some() {
        return Err(Error::input(
            "--q is for joint sweeps; a pose sweep takes --pose (and --seed-q)",
        ));
    }
    Ok(Swept::Pose(
        comp,
        PoseTemplate::parse(robot, args.ik.pose.as_deref(), Some(comp), rad)?,
    ))
}

fn unit_of(swept: &Swept, robot: &Robot, rad: bool) -> &'static str {
    let angle = if rad { "rad" } else { "deg" };
    match swept {
        Swept::Joint(k, ..) => values::joint_unit(robot.joints[*k].kind, rad),
        Swept::Pose(PoseComp::X | PoseComp::Y | PoseComp::Z, _) => "m",
        Swept::Pose(..) => angle,
    }
}

fn effort_label(robot: &Robot) -> &'static str {
    let revolute = robot
        .joints
        .iter()
        .filter(|j| j.kind == JointKind::Revolute)
        .count();
    match revolute {
        0 => "joint force (N)",
        r if r == robot.dof() => "joint torque (N m)",
        _ => "joint torque (N m) or force (N)",
    }
}

/// What the points of a run of the sweep came to, merged in order across chunks.
#[derive(Default)]
struct Tally {
    written: u64,
    skipped: u64,
    /// First skipped value and why it failed, and the last skipped value.
    first_skip: Option<(f64, String)>,
    last_skip: f64,
    /// Per joint: points past tau_max, and the first such value.
    over: Vec<(u64, f64)>,
    /// The `--strict` error that stopped the run.
    stop: Option<String>,
}

impl Tally {
    fn new(n: usize) -> Tally {
        Tally {
            over: vec![(0, 0.0); n],
            ..Tally::default()
        }
    }

    fn skip(&mut self, v: f64, why: String) {
        self.skipped += 1;
        self.first_skip.get_or_insert((v, why));
        self.last_skip = v;
    }

    /// Adds `later`, whose points all come after this tally's.
    fn merge(&mut self, later: &mut Tally) {
        self.written += later.written;
        self.skipped += later.skipped;
        if self.first_skip.is_none() {
            self.first_skip = later.first_skip.take();
        }
        if later.skipped > 0 {
            self.last_skip = later.last_skip;
        }
        for (mine, theirs) in self.over.iter_mut().zip(&later.over) {
            if mine.0 == 0 {
                mine.1 = theirs.1;
            }
            mine.0 += theirs.0;
        }
        *later = Tally::new(self.over.len());
    }
}

/// A plotted point (its index, x and joint efforts) or a break in the lines.
enum Sample {
    Point(u64, f64, Vec<f64>),
    Gap,
}

/// Everything a point needs, shared read-only by the threads that evaluate points.
struct Plan<'a> {
    robot: &'a Robot,
    swept: &'a Swept,
    range: &'a SweepRange,
    f: &'a [f64],
    load: Load,
    frame: Frame,
    rad: bool,
    /// Joints with a tau_max, in column order.
    limited: &'a [usize],
    direction: Option<nalgebra::Vector6<f64>>,
    strict: bool,
    width: usize,
    /// Every how many points the plot keeps one (0: no plot).
    plot_stride: u64,
}

/// One thread's scratch space; it carries the inverse-kinematics seed from point to point.
struct Evaluator {
    ws: Workspace,
    iws: IkWorkspace,
    q: Vec<f64>,
    opts: ik::IkOptions,
    row: Vec<f64>,
    numbers: ryu::Buffer,
}

impl Evaluator {
    fn new(plan: &Plan, opts: &ik::IkOptions) -> Evaluator {
        let q = match plan.swept {
            Swept::Joint(_, _, internal) => internal.clone(),
            Swept::Pose(..) => opts.seed.clone().unwrap_or_else(|| vec![0.0; plan.robot.dof()]),
        };
        Evaluator {
            ws: Workspace::new(plan.robot),
            iws: IkWorkspace::new(plan.robot),
            q,
            opts: opts.clone(),
            row: vec![0.0; plan.width],
            numbers: ryu::Buffer::new(),
        }
    }

    /// Evaluates point `i` into `self.row`; `Err` says why it cannot be computed.
    fn point(&mut self, plan: &Plan, i: u64, tally: &mut Tally) -> std::result::Result<(), String> {
        let robot = plan.robot;
        let n = robot.dof();
        let v = plan.range.value(i);
        match plan.swept {
            Swept::Joint(k, ..) => {
                self.q[*k] = match robot.joints[*k].kind {
                    JointKind::Revolute if !plan.rad => v.to_radians(),
                    _ => v,
                };
            }
            Swept::Pose(comp, template) => {
                let target = template.target(Some((*comp, v)));
                ik::solve(
                    robot,
                    &mut self.ws,
                    &mut self.iws,
                    &target,
                    &self.opts,
                    &mut self.q,
                )
                .map_err(|e| e.to_string())?;
                if !self.iws.closed_form() {
                    // Seed the next point from this one, so the branch stays continuous.
                    match &mut self.opts.seed {
                        Some(seed) => seed.copy_from_slice(&self.q),
                        None => self.opts.seed = Some(self.q.clone()),
                    }
                }
            }
        }
        let tau = joint_torques(robot, &mut self.ws, &self.q, plan.f, plan.frame, plan.load);
        if !tau.iter().all(|t| t.is_finite()) {
            return Err("the joint torques are not finite here".into());
        }
        let row = &mut self.row;
        row[0] = v;
        for (j, joint) in robot.joints.iter().enumerate() {
            row[1 + j] = match (plan.swept, joint.kind) {
                // Joint values as the user wrote them, not back from radians.
                (Swept::Joint(k, ..), _) if *k == j => v,
                (Swept::Joint(_, user, _), _) => user[j],
                (_, JointKind::Revolute) if !plan.rad => self.q[j].to_degrees(),
                _ => self.q[j],
            };
            row[1 + n + j] = self.ws.tau[j];
            row[1 + 2 * n + j] = self.ws.gravity[j];
        }
        for (k, &j) in plan.limited.iter().enumerate() {
            let u = self.ws.tau[j].abs() / robot.joints[j].tau_max.unwrap_or(f64::INFINITY);
            row[1 + 3 * n + k] = u;
            if u > 1.0 {
                if plan.strict {
                    tally.stop = Some(format!(
                        "--strict: point {} = {}: joint {} ({}) needs {:.1} % of its tau_max",
                        plan.range.name,
                        tidy(v),
                        j + 1,
                        robot.joints[j].name,
                        u * 100.0
                    ));
                    return Ok(());
                }
                if tally.over[j].0 == 0 {
                    tally.over[j].1 = v;
                }
                tally.over[j].0 += 1;
            }
        }
        if let Some(d) = &plan.direction {
            let c = statics::algo::capacity::capacity(
                robot,
                &mut self.ws,
                &self.q,
                d,
                plan.frame,
                plan.load.payload,
            )
            .map_err(|e| e.to_string())?;
            row[plan.width - 2] = c.magnitude;
            row[plan.width - 1] = (c.limiting_joint + 1) as f64;
        }
        Ok(())
    }
}

/// A block of consecutive points with its own evaluator and output buffer.
struct Chunk {
    eval: Evaluator,
    start: u64,
    end: u64,
    bytes: Vec<u8>,
    tally: Tally,
    samples: Vec<Sample>,
}

impl Chunk {
    /// Evaluates and formats points `start..end`, stopping at a `--strict` failure.
    fn run(&mut self, plan: &Plan, format: &RowFormat) {
        self.bytes.clear();
        self.samples.clear();
        for i in self.start..self.end {
            match self.eval.point(plan, i, &mut self.tally) {
                Ok(()) if self.tally.stop.is_some() => return,
                Ok(()) => {
                    // Writing into a Vec cannot fail.
                    let _ = format.write_row(&mut self.eval.numbers, &mut self.bytes, &self.eval.row);
                    self.tally.written += 1;
                    let last = i + 1 == plan.range.count;
                    if plan.plot_stride > 0 && (i % plan.plot_stride == 0 || last) {
                        let n = plan.robot.dof();
                        self.samples.push(Sample::Point(
                            i,
                            self.eval.row[0],
                            self.eval.row[1 + n..1 + 2 * n].to_vec(),
                        ));
                    }
                }
                Err(why) => {
                    let v = plan.range.value(i);
                    if plan.strict {
                        self.tally.stop = Some(format!(
                            "--strict: point {} = {}: {why}",
                            plan.range.name,
                            tidy(v)
                        ));
                        return;
                    }
                    self.tally.skip(v, why);
                    if plan.plot_stride > 0 {
                        self.samples.push(Sample::Gap);
                    }
                }
            }
        }
    }
}

/// Points per chunk: large enough to keep threads busy, small enough to bound memory.
const CHUNK: u64 = 8192;

pub fn run(args: &SweepArgs) -> Result<String> {
    let robot = args.robot.load()?;
    let range = SweepRange::parse(&args.vary, args.points)?;
    let swept = swept(args, &robot, &range.name)?;
    let rad = args.ik.rad;
    let f = args.loading.wrench(&robot)?;
    let load = args.loading.load()?;
    let frame = Frame::from(args.loading.frame);
    let opts = args.ik.options(&robot)?;
    let n = robot.dof();

    // A joint sweep's variable is also one of the q columns; a distinct name keeps JSON keys
    // unique.
    let mut names = vec![match swept {
        Swept::Joint(..) => format!("swept_{}", range.name),
        Swept::Pose(..) => range.name.clone(),
    }];
    names.extend((1..=n).map(|i| format!("q{i}")));
    names.extend((1..=n).map(|i| format!("tau{i}")));
    names.extend((1..=n).map(|i| format!("g{i}")));
    // Utilisation columns for the joints that have a limit.
    let limited: Vec<usize> = (0..n).filter(|i| robot.joints[*i].tau_max.is_some()).collect();
    names.extend(limited.iter().map(|i| format!("util{}", i + 1)));
    let direction = match &args.capacity {
        Some(text) => {
            statics::algo::capacity::effort_limits(&robot)?;
            let d = values::wrench("--capacity", &robot, Some(text))?;
            if d.iter().all(|v| *v == 0.0) {
                return Err(Error::input(
                    "--capacity: the direction is zero; name at least one component",
                ));
            }
            names.push("capacity".into());
            names.push("limiting_joint".into());
            Some(values::to_six(&robot, &d))
        }
        None => None,
    };
    let width = names.len();

    let file = args.out_file.as_deref().map(AtomicFile::create).transpose()?;
    let plot_file = args.plot.as_deref().map(AtomicFile::create).transpose()?;
    let sink: Box<dyn Write> = match &file {
        Some(f) => Box::new(f.writer()?),
        None => Box::new(std::io::BufWriter::with_capacity(
            BUFFER_BYTES,
            std::io::stdout().lock(),
        )),
    };
    let io_err = |e: std::io::Error| Error::Write {
        path: args
            .out_file
            .as_ref()
            .map_or("stdout".into(), |p| p.display().to_string()),
        reason: e.to_string(),
    };
    let format = args.format.unwrap_or_else(|| {
        match args
            .out_file
            .as_ref()
            .and_then(|p| p.extension())
            .and_then(|e| e.to_str())
        {
            Some(e) if e.eq_ignore_ascii_case("csv") => Format::Csv,
            Some(e) if e.eq_ignore_ascii_case("json") => Format::Json,
            _ => Format::Table,
        }
    });
    let mut writer =
        RowWriter::new(sink, RowFormat::new(format, names, usize::from(args.precision))).map_err(io_err)?;

    let mut plot = args
        .plot
        .as_ref()
        .map(|_| new_plot(&robot, &f, frame, &range, &swept, rad));
    let progress = (std::io::stderr().is_terminal() && range.count >= 200_000).then(|| {
        let bar = indicatif::ProgressBar::new(range.count);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} points, {eta} left")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    });

    // Ctrl-C stops the sweep between chunks, so that the temporary files are removed and
    // no output file is replaced by a partial one.
    static INTERRUPTED: AtomicBool = AtomicBool::new(false);
    if file.is_some() || plot_file.is_some() {
        // Best effort: without a handler, SIGINT still leaves the target files untouched.
        let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed));
    }
    let plan = Plan {
        robot: &robot,
        swept: &swept,
        range: &range,
        f: &f,
        load,
        frame,
        rad,
        limited: &limited,
        direction,
        strict: args.strict,
        width,
        plot_stride: plot.as_ref().map_or(0, Plot::stride),
    };
    // Points are independent unless numerical inverse kinematics seeds each from the last:
    // then one evaluator walks them in order; otherwise chunks run on every core.
    let sequential = matches!(swept, Swept::Pose(..)) && !IkWorkspace::new(&robot).closed_form();
    let threads = if sequential || range.count < 4 * CHUNK {
        1
    } else {
        rayon::current_num_threads().max(1)
    };
    // A sequential sweep keeps one evaluator, so that its IK seed carries across chunks.
    let slots = if sequential { 1 } else { threads * 2 };
    let mut chunks: Vec<Chunk> = (0..slots)
        .map(|_| Chunk {
            eval: Evaluator::new(&plan, &opts),
            start: 0,
            end: 0,
            bytes: Vec::new(),
            tally: Tally::new(n),
            samples: Vec::new(),
        })
        .collect();
    let mut total = Tally::new(n);
    let mut next = 0u64;
    while next < range.count {
        if INTERRUPTED.load(Ordering::Relaxed) {
            let mut what: Vec<String> = Vec::new();
            what.extend(args.out_file.iter().map(|p| p.display().to_string()));
            what.extend(args.plot.iter().map(|p| p.display().to_string()));
            return Err(Error::Interrupted {
                what: (!what.is_empty()).then(|| what.join(" and ")),
            });
        }
        for c in chunks.iter_mut() {
            c.start = next.min(range.count);
            c.end = (next + CHUNK).min(range.count);
            next = c.end;
        }
        let row_format = writer.format();
        if threads > 1 {
            use rayon::prelude::*;
            chunks.par_iter_mut().for_each(|c| c.run(&plan, row_format));
        } else {
            for c in chunks.iter_mut() {
                c.run(&plan, row_format);
                if c.tally.stop.is_some() {
                    break;
                }
            }
        }
        for c in chunks.iter_mut() {
            writer.rows_formatted(&c.bytes, c.tally.written).map_err(io_err)?;
            if let Some(p) = &mut plot {
                for s in c.samples.drain(..) {
                    match s {
                        Sample::Point(i, x, ys) => p.add(i, i + 1 == range.count, x, &ys),
                        Sample::Gap => p.gap(),
                    }
                }
            }
            if let Some(stop) = c.tally.stop.take() {
                writer.finish().map_err(io_err)?;
                return Err(Error::input(stop));
            }
            total.merge(&mut c.tally);
        }
        if let Some(bar) = &progress {
            bar.set_position(next);
        }
    }
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    drop(writer.finish().map_err(io_err)?);
    if let Some((first, reason)) = &total.first_skip {
        warn(&format!(
            "{} of {} points skipped (first at {} = {}, last at {} = {}): {reason}",
            total.skipped,
            range.count,
            range.name,
            tidy(*first),
            range.name,
            tidy(total.last_skip)
        ));
    }
    for (j, (count, first)) in total.over.iter().enumerate() {
        if *count > 0 {
            warn(&format!(
                "joint {} ({}) exceeds its tau_max at {count} of {} points (first at {} = {})",
                j + 1,
                robot.joints[j].name,
                total.written,
                range.name,
                tidy(*first)
            ));
        }
    }
    if let (Some(p), Some(target)) = (&plot, plot_file) {
        let svg = p.render()?;
        let mut w = target.writer()?;
        w.write_all(svg.as_bytes())
            .and_then(|()| w.flush())
            .map_err(|e| Error::Write {
                path: args
                    .plot
                    .as_ref()
                    .map_or(String::new(), |p| p.display().to_string()),
                reason: e.to_string(),
            })?;
        drop(w);
        target.commit()?;
    }
    if let Some(file) = file {
        file.commit()?;
    }
    if total.written == 0 {
        return Err(Error::NoSolution(format!(
            "no point of the sweep could be computed ({} of {} skipped)",
            total.skipped, range.count
        )));
    }
    Ok(String::new())
}

fn new_plot(robot: &Robot, f: &[f64], frame: Frame, range: &SweepRange, swept: &Swept, rad: bool) -> Plot {
    let wrench: Vec<String> = robot
        .task_space
        .components()
        .iter()
        .zip(f)
        .filter(|(_, v)| **v != 0.0)
        .map(|(c, v)| {
            format!(
                "{} = {} {}",
                c.wrench_name(),
                table::fixed(*v, 2),
                c.wrench_unit()
            )
        })
        .collect();
    let force = if wrench.is_empty() {
        "no wrench".to_string()
    } else {
        wrench.join(", ")
    };
    Plot::new(
        format!("{}: joint efforts, {force} ({frame} frame)", robot.name),
        format!("{} ({})", range.name, unit_of(swept, robot, rad)),
        effort_label(robot).to_string(),
        robot
            .joints
            .iter()
            .enumerate()
            .map(|(i, j)| format!("tau{} ({})", i + 1, j.name))
            .collect(),
        range.count,
    )
}

/// A swept value for messages: at most 12 decimals, no trailing zeros (1.2, not
/// 1.2000000000000002).
fn tidy(v: f64) -> String {
    let s = format!("{v:.12}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

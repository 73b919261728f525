//! `statics sweep`: torques across a range of poses (inverse kinematics at every point,
//! each seeded from the last) or of one joint's values, streamed as rows, optionally plotted.

use super::{warn, Format, FrameArg, IkArgs, RobotArg};
use crate::report::atomic::{AtomicFile, BUFFER_BYTES};
use crate::report::plot::Plot;
use crate::report::stream::RowWriter;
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
    /// Wrench the tool exerts on its environment at every point (see `statics torques`)
    #[arg(long, value_name = "fx=..,mz=..", allow_hyphen_values = true)]
    force: Option<String>,
    /// Axes the wrench is given in
    #[arg(long, value_enum, default_value_t = FrameArg::World)]
    frame: FrameArg,
    /// Mass of an object held at the tool point, kg
    #[arg(
        long,
        value_name = "KG",
        allow_hyphen_values = true,
        conflicts_with = "no_gravity"
    )]
    payload: Option<String>,
    /// Leave out gravity
    #[arg(long)]
    no_gravity: bool,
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

/// Skipped points: how many, the first and last value, and why the first failed.
#[derive(Default)]
struct Skipped {
    count: u64,
    first: Option<(f64, String)>,
    last: f64,
}

pub fn run(args: &SweepArgs) -> Result<String> {
    let robot = args.robot.load()?;
    let range = SweepRange::parse(&args.vary, args.points)?;
    let swept = swept(args, &robot, &range.name)?;
    let rad = args.ik.rad;
    let f = values::wrench("--force", &robot, args.force.as_deref())?;
    let payload = values::payload(args.payload.as_deref())?;
    let load = Load {
        gravity: !args.no_gravity,
        payload,
    };
    let frame = Frame::from(args.frame);
    let mut opts = args.ik.options(&robot)?;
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
    let mut writer = RowWriter::new(sink, format, names, usize::from(args.precision)).map_err(io_err)?;

    let mut plot = args.plot.as_ref().map(|_| {
        let wrench: Vec<String> = robot
            .task_space
            .components()
            .iter()
            .zip(&f)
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
            format!("{} ({})", range.name, unit_of(&swept, &robot, rad)),
            effort_label(&robot).to_string(),
            robot
                .joints
                .iter()
                .enumerate()
                .map(|(i, j)| format!("tau{} ({})", i + 1, j.name))
                .collect(),
            range.count,
        )
    });
    let progress = (std::io::stderr().is_terminal() && range.count >= 200_000).then(|| {
        let bar = indicatif::ProgressBar::new(range.count);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} points, {eta} left")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    });

    // Ctrl-C stops the sweep between rows, so that the temporary files are removed and
    // no output file is replaced by a partial one.
    static INTERRUPTED: AtomicBool = AtomicBool::new(false);
    if file.is_some() || plot_file.is_some() {
        // Best effort: without a handler, SIGINT still leaves the target files untouched.
        let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed));
    }
    let mut ws = Workspace::new(&robot);
    let mut iws = IkWorkspace::new(&robot);
    let mut q = match &swept {
        Swept::Joint(_, _, internal) => internal.clone(),
        Swept::Pose(..) => opts.seed.clone().unwrap_or_else(|| vec![0.0; n]),
    };
    let mut row = vec![0.0; width];
    // Per joint: how many points exceed tau_max, and the first such value.
    let mut over: Vec<(u64, f64)> = vec![(0, 0.0); n];
    let mut skipped = Skipped::default();
    let mut written = 0u64;
    for i in 0..range.count {
        if INTERRUPTED.load(Ordering::Relaxed) {
            let mut what: Vec<String> = Vec::new();
            what.extend(args.out_file.iter().map(|p| p.display().to_string()));
            what.extend(args.plot.iter().map(|p| p.display().to_string()));
            return Err(Error::Interrupted {
                what: (!what.is_empty()).then(|| what.join(" and ")),
            });
        }
        let v = range.value(i);
        let solved = match &swept {
            Swept::Joint(k, ..) => {
                q[*k] = match robot.joints[*k].kind {
                    JointKind::Revolute if !rad => v.to_radians(),
                    _ => v,
                };
                Ok(())
            }
            Swept::Pose(comp, template) => {
                let target = template.target(Some((*comp, v)));
                let r = ik::solve(&robot, &mut ws, &mut iws, &target, &opts, &mut q);
                if r.is_ok() && !iws.closed_form() {
                    // Seed the next point from this one, so the branch stays continuous.
                    match &mut opts.seed {
                        Some(seed) => seed.copy_from_slice(&q),
                        None => opts.seed = Some(q.clone()),
                    }
                }
                r
            }
        };
        let result = solved.and_then(|()| {
            let tau = joint_torques(&robot, &mut ws, &q, &f, frame, load);
            if !tau.iter().all(|t| t.is_finite()) {
                return Err(Error::input("the joint torques are not finite here"));
            }
            Ok(())
        });
        if let Err(e) = result {
            if args.strict {
                return Err(Error::input(format!(
                    "--strict: point {} = {}: {e}",
                    range.name,
                    tidy(v)
                )));
            }
            skipped.count += 1;
            skipped.first.get_or_insert((v, e.to_string()));
            skipped.last = v;
            if let Some(p) = &mut plot {
                p.gap();
            }
            continue;
        }
        row[0] = v;
        for (j, joint) in robot.joints.iter().enumerate() {
            row[1 + j] = match (&swept, joint.kind) {
                // Joint values as the user wrote them, not back from radians.
                (Swept::Joint(k, ..), _) if *k == j => v,
                (Swept::Joint(_, user, _), _) => user[j],
                (_, JointKind::Revolute) if !rad => q[j].to_degrees(),
                _ => q[j],
            };
            row[1 + n + j] = ws.tau[j];
            row[1 + 2 * n + j] = ws.gravity[j];
        }
        for (k, &j) in limited.iter().enumerate() {
            let u = ws.tau[j].abs() / robot.joints[j].tau_max.unwrap_or(f64::INFINITY);
            row[1 + 3 * n + k] = u;
            if u > 1.0 {
                if args.strict {
                    return Err(Error::input(format!(
                        "--strict: point {} = {}: joint {} ({}) needs {:.1} % of its tau_max",
                        range.name,
                        tidy(v),
                        j + 1,
                        robot.joints[j].name,
                        u * 100.0
                    )));
                }
                if over[j].0 == 0 {
                    over[j].1 = v;
                }
                over[j].0 += 1;
            }
        }
        if let Some(d) = &direction {
            match statics::algo::capacity::capacity(&robot, &mut ws, &q, d, frame, payload) {
                Ok(c) => {
                    row[width - 2] = c.magnitude;
                    row[width - 1] = (c.limiting_joint + 1) as f64;
                }
                Err(e) => {
                    if args.strict {
                        return Err(Error::input(format!(
                            "--strict: point {} = {}: {e}",
                            range.name,
                            tidy(v)
                        )));
                    }
                    skipped.count += 1;
                    skipped.first.get_or_insert((v, e.to_string()));
                    skipped.last = v;
                    if let Some(p) = &mut plot {
                        p.gap();
                    }
                    continue;
                }
            }
        }
        writer.row(&row).map_err(io_err)?;
        written += 1;
        if let Some(p) = &mut plot {
            p.add(i, i + 1 == range.count, v, &row[1 + n..1 + 2 * n]);
        }
        if let Some(bar) = &progress {
            if i % 4096 == 0 {
                bar.set_position(i);
            }
        }
    }
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    drop(writer.finish().map_err(io_err)?);
    if let Some((first, reason)) = &skipped.first {
        warn(&format!(
            "{} of {} points skipped (first at {} = {}, last at {} = {}): {reason}",
            skipped.count,
            range.count,
            range.name,
            tidy(*first),
            range.name,
            tidy(skipped.last)
        ));
    }
    for (j, (count, first)) in over.iter().enumerate() {
        if *count > 0 {
            warn(&format!(
                "joint {} ({}) exceeds its tau_max at {count} of {written} points (first at {} = {})",
                j + 1,
                robot.joints[j].name,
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
            .map_err(|e| Error::Io {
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
    if written == 0 {
        return Err(Error::NoSolution(format!(
            "no point of the sweep could be computed ({} of {} skipped)",
            skipped.count, range.count
        )));
    }
    Ok(String::new())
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

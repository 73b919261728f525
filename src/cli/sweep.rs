//! `statics sweep`: torques across a range of poses (inverse kinematics at every point,
//! each seeded from the last) or of one joint's values, streamed as rows, optionally plotted.

use super::{warn, FormatArg, IkArgs, LoadingArgs, Result, RobotArg};
use clap::Args;
use statics::input::pose::{self, PoseTemplate};
use statics::input::range::SweepRange;
use statics::input::values;
use statics::model::{Frame, Robot};
use statics::report::atomic::{AtomicFile, BUFFER_BYTES};
use statics::report::{Format, RowFormat, RowWriter};
use statics::sweep::{End, OnFailure, Sample, Sweep, Swept};
use statics::Error;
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
    format: Option<FormatArg>,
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

fn swept(args: &SweepArgs, robot: &Robot, name: &str) -> Result<Swept> {
    let rad = args.ik.rad;
    let joint = name.strip_prefix('q').and_then(|k| k.parse::<usize>().ok());
    if let Some(k) = joint {
        if k == 0 || k > robot.dof() {
            return Err(Error::input(format!(
                "--vary: {} has joints q1..q{}, not {name}",
                robot.name,
                robot.dof()
            ))
            .into());
        }
        if args.ik.pose.is_some() {
            return Err(Error::input(
                "--pose is for pose sweeps; a joint sweep takes --q for the other joints",
            )
            .into());
        }
        let Some(text) = &args.q else {
            return Err(Error::input(format!(
                "--vary {name} needs --q with the other joints' values (the entry for {name} is ignored)"
            ))
            .into());
        };
        let (user, _) = values::joint_values("--q", robot, text, rad)?;
        return Ok(Swept::joint(robot, k - 1, user, args.ik.unit())?);
    }
    let comps = pose::components(robot)?;
    let Some(comp) = comps.iter().copied().find(|c| c.name() == name) else {
        return Err(Error::input(format!(
            "--vary: '{name}' is neither a pose component of {} ({}) nor a joint (q1..q{})",
            robot.name,
            pose::component_names(robot)?,
            robot.dof()
        ))
        .into());
    };
    if args.q.is_some() {
        return Err(Error::input("--q is for joint sweeps; a pose sweep takes --pose (and --seed-q)").into());
    }
    Ok(Swept::Pose {
        comp,
        template: PoseTemplate::parse(robot, args.ik.pose.as_deref(), Some(comp), args.ik.unit())?,
        ik: args.ik.options(robot)?,
    })
}

/// The sweep the flags describe.
fn plan<'r>(args: &SweepArgs, robot: &'r Robot) -> Result<Sweep<'r>> {
    let range = SweepRange::parse(&args.vary, args.points)?;
    let swept = swept(args, robot, &range.name)?;
    let capacity = match &args.capacity {
        Some(text) => {
            statics::algo::capacity::effort_limits(robot)?;
            let d = values::wrench("--capacity", robot, Some(text))?;
            if d.iter().all(|v| *v == 0.0) {
                return Err(
                    Error::input("--capacity: the direction is zero; name at least one component").into(),
                );
            }
            Some(d)
        }
        None => None,
    };
    Ok(Sweep {
        robot,
        range,
        swept,
        wrench: args.loading.wrench(robot)?,
        frame: Frame::from(args.loading.frame),
        load: args.loading.load()?,
        unit: args.ik.unit(),
        capacity,
        on_failure: if args.strict {
            OnFailure::Stop
        } else {
            OnFailure::Skip
        },
    })
}

/// The format asked for, else the one the -o file's extension names, else a table.
pub fn format_for(format: Option<FormatArg>, out: Option<&std::path::Path>) -> Format {
    if let Some(f) = format {
        return f.into();
    }
    match out.and_then(|p| p.extension()).and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("csv") => Format::Csv,
        Some(e) if e.eq_ignore_ascii_case("json") => Format::Json,
        _ => Format::Table,
    }
}

fn progress_bar(count: u64) -> Option<indicatif::ProgressBar> {
    (std::io::stderr().is_terminal() && count >= 200_000).then(|| {
        let bar = indicatif::ProgressBar::new(count);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} points, {eta} left")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    })
}

/// Ctrl-C stops a sweep within a point, so that the temporary files are removed and no
/// output file is replaced by a partial one.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

pub fn run(args: &SweepArgs) -> Result<String> {
    let robot = args.robot.load()?;
    let sweep = plan(args, &robot)?;
    write(
        &sweep,
        args.out_file.as_deref(),
        args.plot.as_deref(),
        args.format,
        args.precision,
    )
}

/// Runs `sweep`, writing its rows to `out` (or stdout) and its plot to `plot`; files are
/// replaced only when the whole sweep succeeds.
pub fn write(
    sweep: &Sweep,
    out: Option<&std::path::Path>,
    plot_path: Option<&std::path::Path>,
    format: Option<FormatArg>,
    precision: u8,
) -> Result<String> {
    let file = out.map(AtomicFile::create).transpose()?;
    let plot_file = plot_path.map(AtomicFile::create).transpose()?;
    let sink: Box<dyn Write> = match &file {
        Some(f) => Box::new(f.writer()?),
        None => Box::new(std::io::BufWriter::with_capacity(
            BUFFER_BYTES,
            std::io::stdout().lock(),
        )),
    };
    let shown = out.map_or("stdout".into(), |p| p.display().to_string());
    let io_err = |e: std::io::Error| Error::write(shown.clone(), e);
    let row_format = RowFormat::new(format_for(format, out), sweep.columns(), usize::from(precision));
    let mut writer = RowWriter::new(sink, row_format.clone()).map_err(io_err)?;
    let mut plot = plot_path.map(|_| sweep.plot());
    let progress = progress_bar(sweep.range.count);
    if file.is_some() || plot_file.is_some() {
        // Best effort: without a handler, SIGINT still leaves the target files untouched.
        let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed));
    }
    let count = sweep.range.count;
    let stride = plot.as_ref().map_or(0, |p| p.stride());
    let summary = sweep
        .run(&row_format, stride, &INTERRUPTED, |block| {
            writer.rows_formatted(&block.bytes, block.rows)?;
            if let Some(p) = &mut plot {
                for s in block.samples.drain(..) {
                    match s {
                        Sample::Point(i, x, ys) => p.add(i, i + 1 == count, x, &ys),
                        Sample::Gap => p.gap(),
                    }
                }
            }
            if let Some(bar) = &progress {
                bar.set_position(block.done);
            }
            Ok(())
        })
        .map_err(io_err)?;
    match summary.end {
        End::Complete => {}
        End::Failed(why) => {
            writer.finish().map_err(io_err)?;
            return Err(Error::input(format!("--strict: {why}")).into());
        }
        End::Interrupted => {
            let what: Vec<String> = out
                .iter()
                .chain(plot_path.iter())
                .map(|p| p.display().to_string())
                .collect();
            return Err(super::Failure::Interrupted {
                what: (!what.is_empty()).then(|| what.join(" and ")),
            });
        }
    }
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    drop(writer.finish().map_err(io_err)?);
    for w in summary.warnings(sweep) {
        warn(&w);
    }
    if let (Some(p), Some(target), Some(path)) = (&plot, plot_file, plot_path) {
        let svg = p.render()?;
        let mut w = target.writer()?;
        w.write_all(svg.as_bytes())
            .and_then(|()| w.flush())
            .map_err(|e| Error::write(path.display().to_string(), e))?;
        drop(w);
        target.commit()?;
    }
    if let Some(file) = file {
        file.commit()?;
    }
    if summary.tally.written == 0 {
        return Err(Error::NoSolution(format!(
            "no point of the sweep could be computed ({} of {} skipped)",
            summary.tally.skipped, count
        ))
        .into());
    }
    Ok(String::new())
}

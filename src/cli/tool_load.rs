//! `statics load-check` and `statics load-diagram`: what a tool load asks of the joints,
//! over a set of poses.

use super::{OutputArgs, Result, RobotArg};
use clap::Args;
use rayon::prelude::*;
use statics::algo::tool_load::{self, Body, PoseLoads};
use statics::model::{AngleUnit, Robot, Workspace};
use statics::report::tool_load::{check_report, diagram_report, DiagramCell, PoseSource};
use statics::Error;
use std::path::PathBuf;

/// The poses a check or a diagram covers.
#[derive(Debug, Args)]
pub struct PoseSetArgs {
    /// A CSV of configurations (columns q1..qn or the joint names; degrees unless --rad,
    /// metres for prismatic joints), one row per pose
    #[arg(long, value_name = "FILE.csv", conflicts_with = "over_range")]
    poses: Option<PathBuf>,
    /// The worst case over the joints' limits, from N sampled configurations (the corners
    /// of the limits among them) [the default, with 10000]
    #[arg(long, value_name = "N", num_args = 0..=1, default_missing_value = "10000")]
    over_range: Option<usize>,
    /// The --poses file's angles in radians
    #[arg(long)]
    rad: bool,
}

impl PoseSetArgs {
    fn unit(&self) -> AngleUnit {
        if self.rad {
            AngleUnit::Radians
        } else {
            AngleUnit::Degrees
        }
    }

    fn poses(&self, robot: &Robot) -> Result<(Vec<Vec<f64>>, PoseSource)> {
        if let Some(path) = &self.poses {
            let shown = path.display().to_string();
            let text = statics::load::read_text(path)?;
            let q = statics::batch::configurations_from_csv(robot, &text, &shown, self.unit())?;
            return Ok((q, PoseSource::File(shown)));
        }
        let n = self.over_range.unwrap_or(10_000);
        if n == 0 {
            return Err(Error::input("--over-range: 0 configurations; give at least 1").into());
        }
        Ok((tool_load::over_range(robot, n)?, PoseSource::OverRange(n)))
    }
}

/// `--load FILE` and `--margin`.
fn margin(v: f64) -> Result<f64> {
    if v.is_finite() && v >= 1.0 {
        Ok(v)
    } else {
        Err(Error::input(format!(
            "--margin: {v} must be a finite factor >= 1 (the load counted that many times)"
        ))
        .into())
    }
}

fn limited(robot: &Robot) -> Result<()> {
    if robot.chain().iter().all(|j| j.effort_range().is_none()) {
        return Err(Error::input(format!(
            "{} has no joint with an effort limit (tau_max): a load can only be checked against limits",
            robot.name
        ))
        .into());
    }
    Ok(())
}

#[derive(Debug, Args)]
pub struct LoadCheckArgs {
    #[command(flatten)]
    robot: RobotArg,
    /// The tool load: a YAML file of `bodies:`, each with name, mass (kg), com (tool axes,
    /// m) and optionally `at` (where it is mounted, tool axes, m)
    #[arg(long, value_name = "FILE.yaml")]
    load: PathBuf,
    #[command(flatten)]
    poses: PoseSetArgs,
    /// Count the load F times (>= 1): an allowance for accelerations, which this static
    /// check leaves out
    #[arg(long, value_name = "F", default_value_t = 1.0)]
    margin: f64,
    /// Exit 1 when a joint exceeds its effort range
    #[arg(long)]
    strict: bool,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn check(args: &LoadCheckArgs) -> Result<String> {
    let robot = args.robot.load()?;
    limited(&robot)?;
    let margin = margin(args.margin)?;
    let bodies = statics::load::tool_load::read(&args.load)?;
    let load = tool_load::combined(&bodies);
    let (poses, source) = args.poses.poses(&robot)?;
    let worst = worst_of(&robot, &poses, load, margin)?;
    let worst = if matches!(source, PoseSource::OverRange(_)) {
        worst
            .par_iter()
            .map(|w| tool_load::refine(&robot, w, load, margin))
            .collect::<statics::Result<Vec<_>>>()?
    } else {
        worst
    };
    let style = args.output.style(args.poses.unit());
    let report = check_report(
        &robot,
        &bodies,
        load,
        margin,
        &source,
        poses.len(),
        &worst,
        &style,
    );
    let exceeded = worst.iter().any(|w| w.utilisation > 1.0);
    let out = super::emit(&report, args.output.format)?;
    if args.strict && exceeded {
        print!("{out}");
        return Err(
            Error::input("--strict: a joint exceeds its effort range with this load (see above)").into(),
        );
    }
    Ok(out)
}

/// Each limited joint's worst over the poses, in parallel over blocks of poses.
fn worst_of(
    robot: &Robot,
    poses: &[Vec<f64>],
    load: (f64, [f64; 3]),
    margin: f64,
) -> Result<Vec<tool_load::Worst>> {
    let blocks: Vec<Vec<Option<tool_load::Worst>>> = poses
        .par_chunks(512)
        .map(|block| tool_load::check(robot, block, load, margin))
        .collect::<statics::Result<_>>()?;
    let mut worst: Vec<Option<tool_load::Worst>> = vec![None; robot.dof()];
    for block in blocks {
        for (j, w) in block.into_iter().enumerate() {
            if let Some(w) = w {
                if worst[j].as_ref().is_none_or(|b| w.utilisation > b.utilisation) {
                    worst[j] = Some(w);
                }
            }
        }
    }
    Ok(worst.into_iter().flatten().collect())
}

#[derive(Debug, Args)]
pub struct LoadDiagramArgs {
    #[command(flatten)]
    robot: RobotArg,
    /// Bodies the tool always carries besides the payload (a tool changer, a gripper): a
    /// YAML file of `bodies:`
    #[arg(long, value_name = "FILE.yaml")]
    load: Option<PathBuf>,
    #[command(flatten)]
    poses: PoseSetArgs,
    /// Radial offsets of the payload's centre of gravity in the tool's x-y plane, m:
    /// START:STOP:STEP, START:STOP with --points, or a list a,b,c
    #[arg(
        long,
        value_name = "RANGE",
        default_value = "0:0.3",
        allow_hyphen_values = true
    )]
    radial: String,
    /// Axial offsets along tool z, m, as --radial
    #[arg(
        long,
        value_name = "RANGE",
        default_value = "0,0.1,0.2",
        allow_hyphen_values = true
    )]
    axial: String,
    /// Points of a START:STOP range
    #[arg(long, value_name = "N", default_value_t = 31)]
    points: usize,
    /// Count the payload and the fixed bodies F times (>= 1): an allowance for
    /// accelerations, which this static chart leaves out
    #[arg(long, value_name = "F", default_value_t = 1.0)]
    margin: f64,
    /// Also draw the chart: payload (kg) against the radial offset (mm), one curve per
    /// axial offset, the limiting joint marked (SVG, or PNG for a .png name)
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    output: OutputArgs,
}

/// Offsets from `text`: a list, or a range with a step or `points`.
fn offsets(flag: &str, text: &str, points: usize) -> Result<Vec<f64>> {
    let number = |s: &str| -> Result<f64> {
        let v: f64 = s
            .trim()
            .parse()
            .map_err(|_| Error::input(format!("{flag} {text}: '{s}' is not a number (m)")))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(Error::input(format!("{flag} {text}: {s} is not finite")).into())
        }
    };
    let values: Vec<f64> = if text.contains(',') || !text.contains(':') {
        text.split(',').map(number).collect::<Result<_>>()?
    } else {
        let parts: Vec<&str> = text.split(':').collect();
        let (start, stop) = (number(parts[0])?, number(parts[1])?);
        match parts.len() {
            2 => {
                if points < 2 {
                    vec![start]
                } else {
                    (0..points)
                        .map(|i| start + (stop - start) * i as f64 / (points - 1) as f64)
                        .collect()
                }
            }
            3 => {
                let step = number(parts[2])?;
                if step <= 0.0 || stop < start {
                    return Err(Error::input(format!(
                        "{flag} {text}: START:STOP:STEP rises from START to STOP by a positive STEP"
                    ))
                    .into());
                }
                let count = ((stop - start) / step + 1e-9).floor() as usize + 1;
                if count > 10_000 {
                    return Err(
                        Error::input(format!("{flag} {text}: {count} offsets; at most 10000")).into(),
                    );
                }
                (0..count).map(|i| start + step * i as f64).collect()
            }
            _ => {
                return Err(Error::input(format!(
                    "{flag} {text}: START:STOP:STEP, START:STOP with --points, or a list a,b,c"
                ))
                .into())
            }
        }
    };
    if let Some(v) = values.iter().find(|v| **v < 0.0 && flag == "--radial") {
        return Err(Error::input(format!(
            "{flag} {text}: {v} is negative; a radial offset is a distance (its direction is the worst one)"
        ))
        .into());
    }
    Ok(values)
}

pub fn diagram(args: &LoadDiagramArgs) -> Result<String> {
    if let Some(path) = &args.plot {
        super::svg_file::check(path)?;
    }
    let robot = args.robot.load()?;
    limited(&robot)?;
    let margin = margin(args.margin)?;
    let radial = offsets("--radial", &args.radial, args.points)?;
    let axial = offsets("--axial", &args.axial, args.points)?;
    let fixed: Vec<Body> = match &args.load {
        Some(path) => statics::load::tool_load::read(path)?,
        None => Vec::new(),
    };
    let fixed_load = tool_load::combined(&fixed);
    let (poses, source) = args.poses.poses(&robot)?;
    let scaled = (fixed_load.0 * margin, fixed_load.1);
    let loads: Vec<PoseLoads> = poses
        .par_chunks(256)
        .map_init(
            || Workspace::new(&robot),
            |ws, block| {
                block
                    .iter()
                    .map(|q| tool_load::pose_loads(&robot, ws, q, scaled))
                    .collect::<statics::Result<Vec<_>>>()
            },
        )
        .collect::<statics::Result<Vec<_>>>()?
        .into_iter()
        .flatten()
        .collect();
    let grid: Vec<(f64, f64)> = axial
        .iter()
        .flat_map(|z| radial.iter().map(move |r| (*r, *z)))
        .collect();
    let cells: Vec<DiagramCell> = grid
        .par_iter()
        .map(|&(r, z)| {
            let c = tool_load::cell(&robot, &loads, r, z, margin);
            DiagramCell {
                radial: r,
                axial: z,
                max_payload: c.max_payload,
                joint: c.joint,
                q: poses[c.pose].clone(),
                overloaded: c.overloaded,
            }
        })
        .collect();
    if let Some(c) = cells.iter().find(|c| !c.max_payload.is_finite()) {
        return Err(Error::input(format!(
            "no joint's effort limit bounds the payload at r = {} m, z = {} m: the limited joints carry none of its weight",
            c.radial, c.axial
        ))
        .into());
    }
    let style = args.output.style(args.poses.unit());
    let report = diagram_report(
        &robot,
        &fixed,
        fixed_load,
        margin,
        &source,
        poses.len(),
        &radial,
        &axial,
        &cells,
        &style,
    );
    if let Some(path) = &args.plot {
        let svg = statics::report::load_diagram_plot::render(&robot.name, &radial, &axial, &cells)?;
        super::svg_file::write(path, svg)?;
    }
    super::emit(&report, args.output.format)
}

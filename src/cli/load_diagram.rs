//! `statics load-diagram`: the largest payload against the offset of its centre of gravity,
//! over a set of poses, with the joint that limits each cell.

use super::pose_set::{limited, margin, PoseSetArgs};
use super::{OutputArgs, Result, RobotArg};
use clap::Args;
use rayon::prelude::*;
use statics::algo::tool_load::{self, Body, PoseLoads};
use statics::model::Workspace;
use statics::report::tool_load::{diagram_report, DiagramCell};
use statics::Error;
use std::path::PathBuf;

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

pub fn run(args: &LoadDiagramArgs) -> Result<String> {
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

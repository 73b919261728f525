//! `statics load-check`: each joint's worst static utilisation of its effort range with a
//! tool load, over a set of poses.

use super::pose_set::{limited, margin, PoseSetArgs};
use super::{OutputArgs, Result, RobotArg};
use clap::Args;
use rayon::prelude::*;
use statics::algo::tool_load;
use statics::model::Robot;
use statics::report::tool_load::{check_report, PoseSource};
use statics::Error;
use std::path::PathBuf;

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

pub fn run(args: &LoadCheckArgs) -> Result<String> {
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

//! What `statics load-check` and `statics load-diagram` share: the pose set they cover, the
//! load margin, and the refusal of an arm without effort limits.

use super::Result;
use clap::Args;
use statics::algo::tool_load;
use statics::model::{AngleUnit, Robot};
use statics::report::tool_load::PoseSource;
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
    pub fn unit(&self) -> AngleUnit {
        if self.rad {
            AngleUnit::Radians
        } else {
            AngleUnit::Degrees
        }
    }

    pub fn poses(&self, robot: &Robot) -> Result<(Vec<Vec<f64>>, PoseSource)> {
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
pub fn margin(v: f64) -> Result<f64> {
    if v.is_finite() && v >= 1.0 {
        Ok(v)
    } else {
        Err(Error::input(format!(
            "--margin: {v} must be a finite factor >= 1 (the load counted that many times)"
        ))
        .into())
    }
}

pub fn limited(robot: &Robot) -> Result<()> {
    if robot.chain().iter().all(|j| j.effort_range().is_none()) {
        return Err(Error::input(format!(
            "{} has no joint with an effort limit (tau_max): a load can only be checked against limits",
            robot.name
        ))
        .into());
    }
    Ok(())
}

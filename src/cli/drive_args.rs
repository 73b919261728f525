//! Efforts from motor currents and their uncertainty, for `wrench` and `estimate-mass`.

use super::Result;
use clap::{ArgAction, Args};
use statics::input::values;
use statics::model::Robot;

#[derive(Debug, Args)]
pub struct DriveArgs {
    /// Measured motor currents instead of --tau, one per joint (A): each joint's drive gives
    /// tau = N * eta * kt * i (gear_ratio, efficiency, torque_constant in the robot file),
    /// and its friction band becomes the effort's uncertainty
    #[arg(long, value_name = "I1,I2,..", allow_hyphen_values = true, action = ArgAction::Append, conflicts_with = "tau")]
    pub current: Vec<String>,
    /// Measurement error of each effort (N m or N), added to the friction bands of
    /// --current: with either, every result gets its exact worst-case error (`fx_err`, ...,
    /// `mass_err`)
    #[arg(long, value_name = "E1,E2,..")]
    pub tau_error: Option<String>,
}

impl DriveArgs {
    /// The efforts the `k`-th `--current` gives.
    pub fn efforts(&self, robot: &Robot, k: usize) -> Result<Option<Vec<f64>>> {
        let Some(text) = self.current.get(k) else {
            return Ok(None);
        };
        let i = values::numbers("--current", text)?;
        values::per_joint("--current", robot, &i, "motor currents")?;
        Ok(Some(statics::algo::drive::efforts(robot, &i)?))
    }

    /// The effort bands, where currents or errors are given.
    pub fn bands(&self, robot: &Robot) -> Result<Option<Vec<f64>>> {
        let errors = match &self.tau_error {
            Some(text) => {
                let e = values::numbers("--tau-error", text)?;
                values::per_joint("--tau-error", robot, &e, "effort errors")?;
                Some(e)
            }
            None => None,
        };
        if self.current.is_empty() && errors.is_none() {
            return Ok(None);
        }
        Ok(Some(statics::algo::drive::effort_bands(
            robot,
            !self.current.is_empty(),
            errors.as_deref(),
        )?))
    }
}

//! How a joint is driven: the motor, the gearbox and its friction (section 6.4.1 of the
//! statics chapter: open-loop force control from motor currents, imprecise because of
//! gearbox friction).

/// A joint's drive. The effort at the joint output from a motor current `i` is
/// `tau = N * eta * kt * i` (the motoring convention, used whichever way power flows), and
/// the true effort lies within `friction` of that.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    /// Gear ratio N (motor turns per joint turn; 1 for a direct drive).
    pub gear_ratio: f64,
    /// Torque constant kt on the motor side: N m/A (N/A for a linear motor); `None` when
    /// not known.
    pub torque_constant: Option<f64>,
    /// Gearbox efficiency eta, 0 < eta <= 1.
    pub efficiency: f64,
    /// Half-width of the Coulomb friction band at the joint output (N m or N).
    pub friction: f64,
    /// Joint stiffness (N m/rad or N/m: gearbox and servo springs); `None` for a rigid
    /// joint.
    pub stiffness: Option<f64>,
}

impl Default for Drive {
    fn default() -> Drive {
        Drive {
            gear_ratio: 1.0,
            torque_constant: None,
            efficiency: 1.0,
            friction: 0.0,
            stiffness: None,
        }
    }
}

impl Drive {
    /// Joint effort per ampere, `N * eta * kt`, where the torque constant is known.
    pub fn effort_per_ampere(&self) -> Option<f64> {
        self.torque_constant
            .map(|kt| self.gear_ratio * self.efficiency * kt)
    }

    /// Why the values cannot describe a drive, if they cannot.
    pub fn problem(&self) -> Option<String> {
        if !(self.gear_ratio.is_finite() && self.gear_ratio != 0.0) {
            return Some(format!(
                "gear_ratio {} must be a finite non-zero number",
                self.gear_ratio
            ));
        }
        if let Some(kt) = self.torque_constant {
            if !(kt.is_finite() && kt > 0.0) {
                return Some(format!("torque_constant {kt} must be positive"));
            }
        }
        if !(self.efficiency > 0.0 && self.efficiency <= 1.0) {
            return Some(format!("efficiency {} must be in (0, 1]", self.efficiency));
        }
        if !(self.friction.is_finite() && self.friction >= 0.0) {
            return Some(format!("friction {} must be zero or positive", self.friction));
        }
        if let Some(k) = self.stiffness {
            if !(k.is_finite() && k > 0.0) {
                return Some(format!(
                    "stiffness {k} must be positive (leave it out for a rigid joint)"
                ));
            }
        }
        None
    }
}

//! A compliant wrist device (a remote centre of compliance, RCC) between the flange and the
//! tool: a plate whose compliance is diagonal about a centre on its axis.

use nalgebra::{Isometry3, Matrix6, Translation3};

/// A compliant device: its plate in the last joint's moving frame, its compliance centre
/// `centre` metres along the plate's z axis (the insertion axis), and its compliance at that
/// centre in plate axes, diag(1/lateral, 1/lateral, 1/axial, 1/cocking, 1/cocking,
/// 1/torsional) (0 where rigid).
#[derive(Debug, Clone, PartialEq)]
pub struct Rcc {
    /// The plate in the last joint's moving frame.
    pub plate: Isometry3<f64>,
    /// Distance of the compliance centre along the plate's z axis, m.
    pub centre: f64,
    /// The compliance at the centre in plate axes: m/N for the forces, rad/(N m) for the
    /// moments; 0 where the device is rigid.
    pub diagonal: [f64; 6],
}

impl Rcc {
    /// The compliance centre's frame (plate axes) in the last joint's moving frame.
    pub fn centre_frame(&self) -> Isometry3<f64> {
        self.plate * Translation3::new(0.0, 0.0, self.centre)
    }

    /// The compliance at the centre in plate axes.
    pub fn matrix(&self) -> Matrix6<f64> {
        Matrix6::from_diagonal(&self.diagonal.into())
    }
}

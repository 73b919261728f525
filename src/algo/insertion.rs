//! Peg-in-hole insertion, quasi-static and planar, after Whitney ("Quasi-static assembly of
//! compliantly supported rigid parts", 1982): the clearance, the entry and wedging tilts, the
//! depth of two-point contact, the jamming diagram, and an insertion's contact states and
//! forces depth by depth for a peg held by a compliant support.
//!
//! The model: rigid peg and hole, first order in small angles (lever arms at their untilted
//! lengths, products of a tilt and a contact force dropped), Coulomb friction `mu` at every
//! contact, the peg sliding in. Axes: x toward the wall the peg meets, z up out of the hole,
//! the hole's mouth at z = 0, its walls at x = +-D/2. The peg's state is its tip centre's
//! offset `e` and its tilt `theta` (positive when its top leans toward +x); its tip centre
//! is `depth` below the mouth. The support holds the peg at its compliance centre, `lg`
//! above the tip on the peg's axis, with a lateral spring `kx` and an angular spring `kth`;
//! unloaded, the peg would sit at `e0`, `theta0`. Forces on the peg: the support's lateral
//! push `Fx = -kx dx` and moment `kth dtheta` at the centre (dx, dtheta its deflection), the
//! push `Fz` down the hole, and at each contact a normal force and the friction `mu N`
//! upward. Moments are about the tip centre, counter-clockwise (turning the top toward -x)
//! positive: the support's is `M = kth dtheta + lg kx dx`.
//!
//! One-point contact is at the mouth edge of a wall while the peg's top leans toward that
//! wall, and at the tip corner otherwise; two-point contact (mouth edge of one wall, tip
//! corner on the other) begins where depth x tilt closes the clearance D - d.

use crate::error::{Error, Result};

/// The peg and hole.
#[derive(Debug, Clone, Copy)]
pub struct Fit {
    /// Peg diameter d, m.
    pub peg: f64,
    /// Hole diameter D, m.
    pub hole: f64,
    /// Coulomb friction coefficient at every contact.
    pub mu: f64,
}

/// The compliant support: stiffnesses at its compliance centre, `lg` above the peg's tip.
#[derive(Debug, Clone, Copy)]
pub struct Support {
    /// Lateral stiffness, N/m.
    pub kx: f64,
    /// Angular stiffness, N m/rad.
    pub kth: f64,
    /// Height of the compliance centre above the tip on the peg's axis, m.
    pub lg: f64,
}

/// Where the unloaded peg would be: tip offset toward the wall it meets (m) and tilt (rad).
#[derive(Debug, Clone, Copy)]
pub struct Start {
    /// e0, m.
    pub offset: f64,
    /// theta0, rad.
    pub tilt: f64,
}

/// The contact state at a depth.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// No contact.
    None,
    /// One contact, at the tip corner.
    OnePointTip,
    /// One contact, at the mouth edge.
    OnePointMouth,
    /// The peg's side flush against one wall, touching it at the tip corner and the mouth
    /// edge (the tilt passing through zero between mouth and tip contact).
    Flush,
    /// Mouth edge of one wall and tip corner on the other.
    TwoPoint,
}

impl State {
    /// The name in the output.
    pub fn name(self) -> &'static str {
        match self {
            State::None => "none",
            State::OnePointTip => "one-point-tip",
            State::OnePointMouth => "one-point-mouth",
            State::Flush => "flush",
            State::TwoPoint => "two-point",
        }
    }
}

/// One depth of an insertion.
#[derive(Debug, Clone, Copy)]
pub struct Step {
    /// Depth of the tip centre below the mouth, m.
    pub depth: f64,
    /// The contact state.
    pub state: State,
    /// The push down the hole that keeps the peg sliding, N.
    pub insertion_force: f64,
    /// The support's lateral push on the peg, N.
    pub lateral_force: f64,
    /// The support's moment about the tip centre, N m.
    pub moment: f64,
    /// The tilt, rad.
    pub tilt: f64,
    /// The tip centre's offset, m.
    pub offset: f64,
    /// Normal force at the mouth edge, N.
    pub f1: f64,
    /// Normal force at the tip corner, N.
    pub f2: f64,
    /// `Fx / Fz` and `M / (r Fz)`: NaN without contact.
    pub x: f64,
    /// See `x`.
    pub y: f64,
    /// True when (X, Y) lies outside the jamming diagram on the side of the current tilt.
    pub jams: bool,
    /// True in two-point contact at a tilt above the wedging tilt.
    pub wedged: bool,
}

impl Fit {
    /// Checks the numbers: diameters and friction positive and finite, the peg narrower.
    pub fn check(&self) -> Result<()> {
        for (name, v) in [
            ("--peg-diameter", self.peg),
            ("--hole-diameter", self.hole),
            ("--friction", self.mu),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::input(format!("{name}: {v} must be a finite number > 0")));
            }
        }
        if self.peg >= self.hole {
            return Err(Error::input(format!(
                "--peg-diameter {} m is not smaller than --hole-diameter {} m: the peg does not fit",
                self.peg, self.hole
            )));
        }
        Ok(())
    }

    /// Numbers that fit but look mistaken: a diameter over 1 m (millimetres written as
    /// metres), or a clearance over half the hole (no press or slip fit is so loose).
    pub fn doubts(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (name, v) in [("--peg-diameter", self.peg), ("--hole-diameter", self.hole)] {
            if v > 1.0 {
                out.push(format!(
                    "{name} {v} m is over 1 m: lengths are metres; is it millimetres ({} m)?",
                    crate::output::tidy(v / 1000.0)
                ));
            }
        }
        let clearance = self.hole - self.peg;
        if clearance > 0.5 * self.hole {
            out.push(format!(
                "the clearance D - d = {} m is over half the hole's diameter {} m: is one of the diameters in other units?",
                crate::output::tidy(clearance),
                crate::output::tidy(self.hole)
            ));
        }
        out
    }

    /// c = (D - d) / D.
    pub fn clearance_ratio(&self) -> f64 {
        (self.hole - self.peg) / self.hole
    }

    /// acos(d / D), rad: a peg tilted more does not fit at all.
    pub fn max_entry_tilt(&self) -> f64 {
        (self.peg / self.hole).acos()
    }

    /// c / mu, rad: two-point contact at a larger tilt can wedge.
    pub fn wedging_tilt(&self) -> f64 {
        self.clearance_ratio() / self.mu
    }

    /// The depth at which a peg tilted by `tilt` touches both walls, exactly:
    /// l tan T = D - (d/2)(cos T + sec T); None for T <= 0 or T >= the entry tilt.
    pub fn two_point_depth(&self, tilt: f64) -> Option<f64> {
        if tilt <= 0.0 || tilt >= self.max_entry_tilt() {
            return None;
        }
        Some((self.hole - 0.5 * self.peg * (tilt.cos() + 1.0 / tilt.cos())) / tilt.tan())
    }

    /// lambda = l / (mu d).
    pub fn lambda(&self, depth: f64) -> f64 {
        depth / (self.mu * self.peg)
    }

    /// Whitney's parallelogram in (X, Y) at `depth`, counter-clockwise.
    pub fn jamming_diagram(&self, depth: f64) -> [[f64; 2]; 4] {
        let (m, l) = (self.mu, self.lambda(depth));
        [
            [1.0 / m, -1.0 - 2.0 * l],
            [1.0 / m, -1.0],
            [-1.0 / m, 1.0 + 2.0 * l],
            [-1.0 / m, 1.0],
        ]
    }

    /// Whether (X, Y) lies outside the parallelogram at `depth`: beyond a vertical side
    /// (|X| > 1/mu), or beyond the slanted side of a tilt sign (`tilt` > 0: the lower, < 0:
    /// the upper, 0: either).
    pub fn outside(&self, depth: f64, x: f64, y: f64, tilt: f64) -> bool {
        let (m, l) = (self.mu, self.lambda(depth));
        let tol = 1e-9 * (1.0 + x.abs() + y.abs() + l);
        let below = y < -l - m * (1.0 + l) * x - tol;
        let above = y > l - m * (1.0 + l) * x + tol;
        x.abs() > 1.0 / m + tol || (tilt >= 0.0 && below) || (tilt <= 0.0 && above)
    }

    /// True when a peg whose tip is `offset` from the hole's axis lands on a chamfer of
    /// width `chamfer` (or in the hole).
    pub fn chamfer_catches(&self, offset: f64, chamfer: f64) -> bool {
        offset.abs() <= chamfer + 0.5 * (self.hole - self.peg)
    }
}

/// The support's push and moment for a peg at (`e`, `theta`).
fn support_forces(s: &Support, start: &Start, e: f64, theta: f64) -> (f64, f64) {
    let dx = e - start.offset + s.lg * (theta - start.tilt);
    let dth = theta - start.tilt;
    (-s.kx * dx, s.kth * dth + s.lg * s.kx * dx)
}

/// Which contact a peg is in: the state and, for a contact, the wall it presses (+1 toward
/// +x, -1 toward -x; for two-point contact, the wall of the mouth-edge contact is -side).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Kind {
    /// No contact.
    Free,
    /// The tip corner on wall `side`.
    Tip(f64),
    /// The mouth edge of wall `side`.
    Mouth(f64),
    /// The side flush against wall `side`.
    Flush(f64),
    /// Tip corner on wall `-side`, tilt of sign `side`.
    TwoPoint(f64),
    /// At the mouth with no other contact to find: the tip on wall `side`, untilted.
    Entry(f64),
}

impl Kind {
    pub(crate) fn state(self) -> State {
        match self {
            Kind::Free => State::None,
            Kind::Tip(_) | Kind::Entry(_) => State::OnePointTip,
            Kind::Mouth(_) => State::OnePointMouth,
            Kind::Flush(_) => State::Flush,
            Kind::TwoPoint(_) => State::TwoPoint,
        }
    }
}

/// A contact state with its offset, tilt and normal forces.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Candidate {
    pub(crate) kind: Kind,
    e: f64,
    theta: f64,
    f1: f64,
    f2: f64,
}

/// One-point contact on wall `side` (+1 or -1) at height `h` above the tip (0: the tip
/// corner, the depth: the mouth edge). With e = side g - h theta, moment balance is
/// kth dtheta + kx dx (lg - mu r - h) = 0, linear in theta.
fn one_point(fit: &Fit, s: &Support, start: &Start, side: f64, h: f64) -> Option<(f64, f64, f64)> {
    let (g, r) = (0.5 * (fit.hole - fit.peg), 0.5 * fit.peg);
    let arm = s.lg - fit.mu * r - h;
    let denominator = s.kth + s.kx * arm * (s.lg - h);
    if denominator.is_nan() || denominator <= 0.0 {
        return None;
    }
    let theta =
        (s.kth * start.tilt - s.kx * arm * (side * g - start.offset - s.lg * start.tilt)) / denominator;
    let e = side * g - h * theta;
    let (fx, _) = support_forces(s, start, e, theta);
    Some((e, theta, side * fx))
}

/// The peg in contact `kind` at depth `l` (>= 0) as its equations give it, whether or not
/// its forces and geometry allow it there (see `admits`); None where the equations have no
/// solution.
pub(crate) fn candidate(fit: &Fit, s: &Support, start: &Start, kind: Kind, l: f64) -> Option<Candidate> {
    let (g, r) = (0.5 * (fit.hole - fit.peg), 0.5 * fit.peg);
    let c = |e, theta, f1, f2| {
        Some(Candidate {
            kind,
            e,
            theta,
            f1,
            f2,
        })
    };
    match kind {
        Kind::Free => c(start.offset, start.tilt, 0.0, 0.0),
        Kind::Tip(side) => {
            let (e, theta, n) = one_point(fit, s, start, side, 0.0)?;
            c(e, theta, 0.0, n)
        }
        Kind::Mouth(side) => {
            let (e, theta, n) = one_point(fit, s, start, side, l)?;
            c(e, theta, n, 0.0)
        }
        // x: Fx = side (f_tip + f_mouth); moment: M + side (f_tip mu r + f_mouth (mu r + l)) = 0.
        Kind::Flush(side) => {
            if l <= 0.0 {
                return None;
            }
            let (fx, m) = support_forces(s, start, side * g, 0.0);
            let mouth = -side * (m + fit.mu * r * fx) / l;
            c(side * g, 0.0, mouth, side * fx - mouth)
        }
        // x: Fx - side f1 + side f2 = 0; moment: M + side f1 (mu r + l) - side mu r f2 = 0.
        Kind::TwoPoint(side) => {
            if l <= 0.0 {
                return None;
            }
            let (e, theta) = (-side * g, 2.0 * side * g / l);
            let (fx, m) = support_forces(s, start, e, theta);
            let f1 = -side * (m + fit.mu * r * fx) / l;
            c(e, theta, f1, f1 - side * fx)
        }
        Kind::Entry(side) => {
            let (fx, _) = support_forces(s, start, side * g, start.tilt);
            c(side * g, start.tilt, 0.0, side * fx)
        }
    }
}

/// Whether the peg can be in candidate `c` at depth `l`: it stays within the walls, its
/// normal forces push, and a one-point contact is at the end its tilt leans toward.
fn admits(fit: &Fit, s: &Support, c: &Candidate, l: f64) -> bool {
    let g = 0.5 * (fit.hole - fit.peg);
    let tol = 1e-12 * (1.0 + g);
    let fits = c.e.abs() <= g + tol && (c.e + l * c.theta).abs() <= g + tol;
    let pushes = |f: f64| f >= -tol * s.kx;
    match c.kind {
        Kind::Free => fits,
        Kind::Tip(side) => pushes(c.f2) && (side * c.theta <= 0.0 || l == 0.0) && fits,
        Kind::Mouth(side) => pushes(c.f1) && side * c.theta > 0.0 && l > 0.0 && fits,
        Kind::Flush(_) => pushes(c.f1) && pushes(c.f2),
        Kind::TwoPoint(_) | Kind::Entry(_) => true,
    }
}

/// The contacts tried at every depth, in the order tried: the first one admitted holds.
pub(crate) const TRIED: [Kind; 7] = [
    Kind::Free,
    Kind::Tip(1.0),
    Kind::Mouth(1.0),
    Kind::Tip(-1.0),
    Kind::Mouth(-1.0),
    Kind::Flush(1.0),
    Kind::Flush(-1.0),
];

/// The contact at depth `l`: the first of `TRIED` admitted; else at the mouth the tip, and
/// inside two-point contact with the tilt sign whose normal forces are both non-negative
/// (else the one nearer to it).
pub(crate) fn contact(fit: &Fit, s: &Support, start: &Start, l: f64) -> Candidate {
    let l = l.max(0.0);
    let g = 0.5 * (fit.hole - fit.peg);
    let admitted = TRIED
        .iter()
        .find_map(|&kind| candidate(fit, s, start, kind, l).filter(|c| admits(fit, s, c, l)));
    if let Some(c) = admitted {
        return c;
    }
    let two_point = |side| candidate(fit, s, start, Kind::TwoPoint(side), l);
    match (two_point(1.0), two_point(-1.0)) {
        (Some(a), Some(b)) => {
            if a.f1.min(a.f2) >= b.f1.min(b.f2) {
                a
            } else {
                b
            }
        }
        _ => {
            let side = if start.offset < 0.0 { -1.0 } else { 1.0 };
            let entry = Candidate {
                kind: Kind::Entry(side),
                e: side * g,
                theta: start.tilt,
                f1: 0.0,
                f2: 0.0,
            };
            candidate(fit, s, start, Kind::Entry(side), l).unwrap_or(entry)
        }
    }
}

/// The state and forces at `depth`.
pub fn step(fit: &Fit, s: &Support, start: &Start, depth: f64) -> Step {
    finish(fit, s, start, depth, contact(fit, s, start, depth))
}

/// The row of candidate `c` at `depth`: its normal forces clamped at zero, the support's
/// forces, the insertion force and where they fall on the jamming diagram.
pub(crate) fn finish(fit: &Fit, s: &Support, start: &Start, depth: f64, c: Candidate) -> Step {
    let (r, l) = (0.5 * fit.peg, depth.max(0.0));
    let (f1, f2) = (c.f1.max(0.0), c.f2.max(0.0));
    let (f1, f2) = match c.kind {
        // Two-point forces are kept as solved: a negative one is what the chosen side lacks.
        Kind::TwoPoint(_) => (c.f1, c.f2),
        _ => (f1, f2),
    };
    let state = c.kind.state();
    let (fx, m) = support_forces(s, start, c.e, c.theta);
    let fz = fit.mu * (f1 + f2);
    let (x, y) = if state == State::None || fz <= 0.0 {
        (f64::NAN, f64::NAN)
    } else {
        (fx / fz, m / (r * fz))
    };
    Step {
        depth,
        state,
        insertion_force: fz,
        lateral_force: fx,
        moment: m,
        tilt: c.theta,
        offset: c.e,
        f1,
        f2,
        x,
        y,
        jams: state != State::None && (fz < 0.0 || (fz > 0.0 && fit.outside(l, x, y, c.theta))),
        wedged: state == State::TwoPoint && c.theta.abs() > fit.wedging_tilt(),
    }
}

/// The support a robot gives, from its 6x6 compliance at the tool point in tool axes, tool z
/// the insertion axis: in the tool's x-z plane (the diagram's x = tool x, z = -tool z,
/// M = +my), the point on the axis where moments cause no translation is the compliance
/// centre, `lg` above the tip (toward -tool z); kx = 1/C_xx and kth = 1/C_thth there.
pub fn support_from_compliance(c: &nalgebra::Matrix6<f64>) -> Result<Support> {
    let (cxx, cxt, czt, ctt) = (c[(0, 0)], c[(0, 4)], c[(2, 4)], c[(4, 4)]);
    if ctt.is_nan() || cxx.is_nan() || ctt <= 0.0 || cxx <= 0.0 {
        return Err(Error::input(
            "the arm and device do not yield both sideways and in tilt about tool y at the tool point: no lateral or \
             angular compliance to insert with (give joints a stiffness or the robot an rcc)",
        ));
    }
    // Moved by (rx, 0, rz) in the x-z plane, the translation per my is
    // (C_x,thy + rz C_thth, C_z,thy - rx C_thth): zero at the centre.
    let (rx, rz) = (czt / ctt, -cxt / ctt);
    if rx.abs() > 1e-3 {
        return Err(Error::input(format!(
            "the centre of compliance is {:.4} m off the tool's z axis (more than 1 mm): the insertion model needs \
             it on the peg's axis",
            rx
        )));
    }
    let at_centre = super::transport::move_compliance(c, &nalgebra::Vector3::new(rx, 0.0, rz));
    Ok(Support {
        kx: 1.0 / at_centre[(0, 0)],
        kth: 1.0 / ctt,
        lg: -rz,
    })
}

mod curve;
mod poly;

pub use curve::{insert, Curve, Transition};

#[cfg(test)]
mod tests;

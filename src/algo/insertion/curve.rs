//! An insertion over a range of depths, with every change of contact state found where the
//! model's own equations put it, not where the depths were sampled: each condition that
//! decides a contact (the peg within the walls, a normal force pushing, a tilt leaning toward
//! the contact, the two-point side chosen) is the sign of a polynomial in the depth, so the
//! state is constant between their roots and changes only at some of them.

use super::poly::Poly;
use super::{candidate, contact, finish, one_point, support_forces, Fit, Kind, Start, State, Step, Support};

/// A change of contact state at a depth.
#[derive(Debug, Clone, Copy)]
pub struct Transition {
    /// Depth of the tip centre below the mouth, m.
    pub depth: f64,
    /// The state just above it.
    pub from: State,
    /// The state just below it (the same name when the peg changes walls).
    pub to: State,
    /// The tilt entering the new state, rad.
    pub tilt: f64,
}

/// The rows of an insertion and what happens along it.
#[derive(Debug, Clone)]
pub struct Curve {
    /// The requested depths and every transition depth within the range, in depth order;
    /// a transition's row is in the state it enters.
    pub steps: Vec<Step>,
    /// The changes of state within the range, in depth order.
    pub transitions: Vec<Transition>,
    /// Where two-point contact first begins on the way down to the deepest depth (from the
    /// mouth, even above the range): depth (m) and tilt (rad).
    pub two_point_onset: Option<(f64, f64)>,
    /// The depth of the first two-point contact that begins above the wedging tilt.
    pub wedging_depth: Option<f64>,
}

impl Curve {
    /// True when two-point contact begins at a tilt above c/mu somewhere on the way.
    pub fn wedges(&self) -> bool {
        self.wedging_depth.is_some()
    }
}

/// Two depths this close are one: far below the 1e-12 m the transitions are located to.
const SAME_DEPTH: f64 = 1e-13;

/// The polynomials in the depth l whose signs decide the contact state: for each contact, the
/// conditions `admits` checks and the forces `contact` compares, multiplied through by
/// positive (or sign-checked) denominators.
fn conditions(fit: &Fit, s: &Support, start: &Start) -> Vec<Poly> {
    let (g, r, mu) = (0.5 * (fit.hole - fit.peg), 0.5 * fit.peg, fit.mu);
    let (e0, th0) = (start.offset, start.tilt);
    let l = Poly::linear(0.0, 1.0);
    // Free: |e0 + l th0| <= g.
    let mut out = vec![Poly::linear(e0 - g, th0), Poly::linear(e0 + g, th0)];
    let mut two_point = Vec::new();
    for side in [1.0, -1.0] {
        // Tip: e and theta do not depend on l; the top corner stays within the walls.
        if let Some((e, theta, _)) = one_point(fit, s, start, side, 0.0) {
            out.push(Poly::linear(e - g, theta));
            out.push(Poly::linear(e + g, theta));
        }
        // Mouth: theta = N / D with the contact at height l; e = side g - l theta; the
        // normal force is side Fx, Fx D = -kx (B D + (lg - l) N).
        let arm = Poly::linear(s.lg - mu * r, -1.0);
        let above = Poly::linear(s.lg, -1.0);
        let d = Poly::constant(s.kth).add(&arm.mul(&above).scale(s.kx));
        let b = side * g - e0 - s.lg * th0;
        let n = Poly::constant(s.kth * th0).sub(&arm.scale(s.kx * b));
        let ed = d.scale(side * g).sub(&l.mul(&n));
        let fxd = d.scale(b).add(&above.mul(&n)).scale(-s.kx);
        out.push(ed.sub(&d.scale(g)));
        out.push(ed.add(&d.scale(g)));
        out.extend([d, n, fxd]);
        // Flush: l times the tip corner's force.
        let (fx, m) = support_forces(s, start, side * g, 0.0);
        out.push(Poly::linear(side * (m + mu * r * fx), side * fx));
        // Two-point: l^2 f1 and l^2 f2, from l dx and l dtheta at theta = 2 side g / l.
        let ldx = Poly::linear(2.0 * side * g * s.lg, -side * g - e0 - s.lg * th0);
        let ldth = Poly::linear(2.0 * side * g, -th0);
        let lfx = ldx.scale(-s.kx);
        let lm = ldth.scale(s.kth).add(&ldx.scale(s.lg * s.kx));
        let f1 = lm.add(&lfx.scale(mu * r)).scale(-side);
        let f2 = f1.sub(&l.mul(&lfx).scale(side));
        two_point.extend([f1, f2]);
    }
    // Which two-point side is chosen changes only where two of its four forces are equal.
    for i in 0..two_point.len() {
        for j in i + 1..two_point.len() {
            out.push(two_point[i].sub(&two_point[j]));
        }
    }
    out
}

/// The contact state on each piece of (0, to) between the roots of the conditions, with the
/// pieces' ends: `kinds[i]` holds between `knots[i]` and `knots[i + 1]`.
fn pieces(fit: &Fit, s: &Support, start: &Start, to: f64) -> (Vec<f64>, Vec<Kind>) {
    let mut knots: Vec<f64> = conditions(fit, s, start)
        .iter()
        .flat_map(|p| p.sign_changes(0.0, to))
        .collect();
    knots.push(0.0);
    knots.push(to);
    knots.sort_by(f64::total_cmp);
    knots.dedup_by(|a, b| (*a - *b).abs() < SAME_DEPTH);
    if let Some(last) = knots.last_mut() {
        *last = to;
    }
    let kinds = knots
        .windows(2)
        .map(|w| contact(fit, s, start, 0.5 * (w[0] + w[1])).kind)
        .collect();
    (knots, kinds)
}

/// The steps over `points` depths from `from` to `to` (0 <= from <= to), with a row at each
/// change of contact state besides.
pub fn insert(fit: &Fit, s: &Support, start: &Start, from: f64, to: f64, points: usize) -> Curve {
    let (knots, kinds) = pieces(fit, s, start, to);
    let mut all = Vec::new();
    for i in 1..kinds.len() {
        if kinds[i] == kinds[i - 1] {
            continue;
        }
        let depth = knots[i];
        let entered =
            candidate(fit, s, start, kinds[i], depth).unwrap_or_else(|| contact(fit, s, start, depth));
        all.push((
            Transition {
                depth,
                from: kinds[i - 1].state(),
                to: kinds[i].state(),
                tilt: entered.theta,
            },
            finish(fit, s, start, depth, entered),
        ));
    }
    let into_two_point = || all.iter().map(|(t, _)| t).filter(|t| t.to == State::TwoPoint);
    let two_point_onset = into_two_point().next().map(|t| (t.depth, t.tilt));
    let wedging_depth = into_two_point()
        .find(|t| t.tilt.abs() > fit.wedging_tilt())
        .map(|t| t.depth);
    let within: Vec<(Transition, Step)> = all
        .into_iter()
        .filter(|(t, _)| t.depth >= from - SAME_DEPTH && t.depth <= to)
        .collect();
    let mut steps: Vec<Step> = (0..points)
        .map(|k| {
            let t = if points > 1 {
                k as f64 / (points - 1) as f64
            } else {
                0.0
            };
            from + (to - from) * t
        })
        .filter(|d| within.iter().all(|(t, _)| (t.depth - d).abs() >= SAME_DEPTH))
        .map(|d| super::step(fit, s, start, d))
        .collect();
    steps.extend(within.iter().map(|(_, row)| *row));
    steps.sort_by(|a, b| a.depth.total_cmp(&b.depth));
    Curve {
        steps,
        transitions: within.into_iter().map(|(t, _)| t).collect(),
        two_point_onset,
        wedging_depth,
    }
}

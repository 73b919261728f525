//! The insertion model against independent solutions: the one-point force with the
//! compliance centre at the tip by hand, a numerical equilibrium with stiff penalty walls
//! solved by Newton's method (no contact-state logic, no closed forms), the jamming diagram
//! against a feasibility check of contact forces within friction cones, and the two-point
//! depth against the exact geometry of a tilted rectangle.

use super::*;

const FIT: Fit = Fit {
    peg: 0.0200,
    hole: 0.0202,
    mu: 0.2,
};

fn g() -> f64 {
    0.5 * (FIT.hole - FIT.peg)
}

#[test]
fn the_always_fields_by_hand() {
    assert!((FIT.clearance_ratio() - 0.0002 / 0.0202).abs() < 1e-15);
    assert!((FIT.max_entry_tilt() - (0.02_f64 / 0.0202).acos()).abs() < 1e-15);
    assert!((FIT.wedging_tilt() - 0.0002 / 0.0202 / 0.2).abs() < 1e-15);
    assert!((FIT.lambda(0.01) - 0.01 / (0.2 * 0.02)).abs() < 1e-15);
    assert!(FIT.two_point_depth(0.0).is_none() && FIT.two_point_depth(0.5).is_none());
    assert!(FIT.chamfer_catches(0.001, 0.001) && !FIT.chamfer_catches(0.0012, 0.001));
}

/// With the compliance centre at the tip, the angular spring exerts no lateral force there:
/// the tip is pushed back by e0 - (D - d)/2 against kx, and friction asks mu times that.
#[test]
fn one_point_contact_with_the_centre_at_the_tip() {
    let s = Support {
        kx: 5000.0,
        kth: 20.0,
        lg: 0.0,
    };
    let start = Start {
        offset: 0.0008,
        tilt: 0.0,
    };
    let step = step(&FIT, &s, &start, 0.002);
    assert_eq!(step.state, State::OnePointTip);
    let want = 0.2 * 5000.0 * (0.0008 - g());
    assert!(
        (step.insertion_force - want).abs() < 1e-12 * want,
        "{} vs {want}",
        step.insertion_force
    );
    assert!((step.x - 5.0).abs() < 1e-9 && (step.y + 1.0).abs() < 1e-9);
    assert!(!step.jams);
}

/// The same peg held by the same springs, but the walls are stiff springs `kw` acting on the
/// four points that can touch (tip and mouth against each wall), friction mu N upward at each;
/// (e, theta) found by Newton's method on the lateral and moment balance. As kw grows it
/// tends to the rigid-wall answer.
fn penalty_equilibrium(s: &Support, start: &Start, l: f64, kw: f64) -> (f64, f64, f64) {
    let (g, r, mu) = (g(), 0.5 * FIT.peg, FIT.mu);
    // The residual (lateral, moment), its Jacobian in (e, theta), and the sum of the normal
    // forces; piecewise linear, so Newton's method ends once the touching points settle.
    let residual = |e: f64, th: f64| {
        let dx = e - start.offset + s.lg * (th - start.tilt);
        let mut res = [-s.kx * dx, s.kth * (th - start.tilt) + s.lg * s.kx * dx];
        let mut jac = [[-s.kx, -s.kx * s.lg], [s.lg * s.kx, s.kth + s.lg * s.lg * s.kx]];
        let mut sum_n = 0.0;
        // (side, height above the tip, penetration, its gradient in (e, theta))
        for (side, h, pen, grad) in [
            (1.0, 0.0, e - g, [1.0, 0.0]),
            (-1.0, 0.0, -g - e, [-1.0, 0.0]),
            (1.0, l, e + l * th - g, [1.0, l]),
            (-1.0, l, -g - e - l * th, [-1.0, -l]),
        ] {
            if pen <= 0.0 {
                continue;
            }
            let n = kw * pen;
            sum_n += n;
            // Normal -side n at (side r, h), friction mu n up: its moment side n (mu r + h).
            res[0] -= side * n;
            res[1] += side * n * (mu * r + h);
            for k in 0..2 {
                jac[0][k] -= side * kw * grad[k];
                jac[1][k] += side * (mu * r + h) * kw * grad[k];
            }
        }
        (res, jac, sum_n)
    };
    let (mut e, mut th) = (start.offset, start.tilt);
    for _ in 0..100 {
        let (res, j, _) = residual(e, th);
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        let de = (res[0] * j[1][1] - res[1] * j[0][1]) / det;
        let dt = (j[0][0] * res[1] - j[1][0] * res[0]) / det;
        e -= de;
        th -= dt;
        if de.abs() < 1e-18 && dt.abs() < 1e-16 {
            break;
        }
    }
    let (res, _, n) = residual(e, th);
    assert!(
        res[0].abs() < 1e-6 && res[1].abs() < 1e-8,
        "no equilibrium: {res:?}"
    );
    (e, th, mu * n)
}

#[test]
fn insertions_match_a_penalty_equilibrium() {
    let cases = [
        (
            Support {
                kx: 5000.0,
                kth: 20.0,
                lg: 0.0,
            },
            Start {
                offset: 0.0008,
                tilt: 0.0,
            },
        ),
        (
            Support {
                kx: 8000.0,
                kth: 5.0,
                lg: 0.03,
            },
            Start {
                offset: 0.0006,
                tilt: 0.004,
            },
        ),
        (
            Support {
                kx: 2000.0,
                kth: 50.0,
                lg: 0.08,
            },
            Start {
                offset: 0.0003,
                tilt: 0.01,
            },
        ),
        (
            Support {
                kx: 20000.0,
                kth: 2.0,
                lg: 0.01,
            },
            Start {
                offset: 0.0005,
                tilt: -0.003,
            },
        ),
        (
            Support {
                kx: 3000.0,
                kth: 8.0,
                lg: 0.02,
            },
            Start {
                offset: 0.00005,
                tilt: 0.005,
            },
        ),
    ];
    let mut states = std::collections::BTreeSet::new();
    for (s, start) in cases {
        for k in 1..40 {
            let l = 0.0005 * k as f64;
            let got = step(&FIT, &s, &start, l);
            states.insert(got.state.name());
            let (e, th, fz) = penalty_equilibrium(&s, &start, l, 1e10);
            let scale = 1e-3 * (1.0 + got.insertion_force);
            assert!(
                (got.insertion_force - fz).abs() < scale,
                "l {l}: {:?} Fz {} vs {fz}",
                got.state,
                got.insertion_force
            );
            assert!(
                (got.tilt - th).abs() < 1e-6 + 1e-4 * th.abs(),
                "l {l}: tilt {} vs {th}",
                got.tilt
            );
            assert!((got.offset - e).abs() < 1e-8, "l {l}: e {} vs {e}", got.offset);
        }
    }
    // Every state was exercised.
    assert_eq!(states.len(), 5, "{states:?}");
}

/// Static equilibrium of the applied (X, 1, Y r) in two-point contact with friction anywhere
/// in the cones: one free unknown (the first contact's friction t1) after the three balance
/// equations, every constraint an interval on it.
fn two_point_holds(x: f64, y: f64, l: f64, side: f64) -> bool {
    let (r, mu) = (0.5 * FIT.peg, FIT.mu);
    let (fx, m) = (side * x, side * y * r);
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    let mut need = |a: f64, b: f64| {
        // a t + b >= 0
        if a.abs() < 1e-300 {
            if b < 0.0 {
                lo = 1.0;
                hi = 0.0;
            }
        } else if a > 0.0 {
            lo = lo.max(-b / a);
        } else {
            hi = hi.min(-b / a);
        }
    };
    // f2 = A t1 + B, f1 = f2 + Fx, t2 = 1 - t1.
    let (a, b) = (-2.0 * r / l, (r - m - l * fx) / l);
    need(a, b);
    need(a, b + fx);
    need(mu * a - 1.0, mu * (b + fx));
    need(mu * a + 1.0, mu * (b + fx));
    need(mu * a + 1.0, mu * b - 1.0);
    need(mu * a - 1.0, mu * b + 1.0);
    lo <= hi
}

#[test]
fn the_jamming_diagram_is_where_contact_forces_can_hold_the_peg() {
    let mut state = 7u64;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    // Deep enough for the diagram's sliding friction to be the whole story (lambda > 1; at
    // smaller depths the peg can wedge, which the diagram leaves to the wedging tilt).
    for depth in [0.005, 0.01, 0.03] {
        let l = FIT.lambda(depth);
        assert!(l > 1.0);
        for _ in 0..5000 {
            let x = (2.0 * next() - 1.0) * 2.0 / FIT.mu;
            let y = (2.0 * next() - 1.0) * (3.0 + 3.0 * l);
            let holds = x.abs() > 1.0 / FIT.mu
                || two_point_holds(x, y, depth, 1.0)
                || two_point_holds(x, y, depth, -1.0);
            assert_eq!(FIT.outside(depth, x, y, 0.0), holds, "depth {depth}: ({x}, {y})");
        }
    }
}

/// The depth at which a rectangle of width d, tilted by T with its tip centre at depth l,
/// touches both walls, by bisection on its exact corners and sides.
#[test]
fn the_two_point_depth_is_the_exact_geometry() {
    let (d, big_d) = (FIT.peg, FIT.hole);
    for tilt in [0.001, 0.004, 0.008, 0.05] {
        // The span the peg occupies between z = -l and the mouth, for tip centre at x = 0.
        let span = |l: f64| {
            let (s, c) = (f64::sin(tilt), f64::cos(tilt));
            let left = -0.5 * d * c; // the -x corner, above the tip centre
                                     // The +x side passes through the +x corner (d/2 c, -l - d/2 s) along (s, c).
            let right = 0.5 * d * c + (l + 0.5 * d * s) * s / c;
            right - left
        };
        let (mut lo, mut hi) = (0.0, 10.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if span(mid) < big_d {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        match FIT.two_point_depth(tilt) {
            Some(l) => assert!((l - lo).abs() < 1e-12, "tilt {tilt}: {l} vs {lo}"),
            None => assert!(tilt >= FIT.max_entry_tilt()),
        }
    }
}

/// A state and the sign of its tilt, as a row shows it: what a change of contact changes.
fn seen(st: &Step) -> (State, bool) {
    (st.state, st.tilt > 0.0)
}

/// The changes of state over (0, to) found without the polynomials: `step` on a fine grid,
/// each change narrowed by bisection on `step` itself.
fn scanned_transitions(fit: &Fit, s: &Support, start: &Start, to: f64, n: usize) -> Vec<(f64, State, State)> {
    let at = |l: f64| step(fit, s, start, l);
    let mut out = Vec::new();
    let mut prev = at(to / n as f64 * 0.5);
    for k in 1..n {
        let l = to * (k as f64 + 0.5) / n as f64;
        let here = at(l);
        if seen(&here) != seen(&prev) {
            let (mut lo, mut hi) = (l - to / n as f64, l);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if seen(&at(mid)) == seen(&prev) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            out.push((0.5 * (lo + hi), prev.state, here.state));
        }
        prev = here;
    }
    out
}

/// The case the tool once judged on its sample grid: two-point contact begins at 1.0905 mm,
/// where the tilt is 2 delta / l, and the verdict, onset and transitions do not depend on
/// how many depths are asked for.
#[test]
fn wedging_is_found_at_its_onset_whatever_the_grid() {
    let cases = [
        // d, D, mu, kx, kth, lg, e0, theta0 (deg), onset depth (m) to half its last digit,
        // onset tilt (deg)
        (
            0.012,
            0.0121,
            0.15,
            8000.0,
            15.0,
            0.02,
            0.0005,
            5.0,
            (1.0905e-3, 5e-8),
            5.254,
        ),
        (
            0.02,
            0.0202,
            0.2,
            5000.0,
            20.0,
            0.05,
            0.0003,
            4.0,
            (2.751e-3, 5e-7),
            4.166,
        ),
    ];
    for (d, big_d, mu, kx, kth, lg, e0, th0, (depth, within), tilt) in cases {
        let fit = Fit {
            peg: d,
            hole: big_d,
            mu,
        };
        let s = Support { kx, kth, lg };
        let start = Start {
            offset: e0,
            tilt: f64::to_radians(th0),
        };
        let reference = insert(&fit, &s, &start, 0.0, 0.01, 50);
        let (l, t) = reference.two_point_onset.unwrap();
        assert!((l - depth).abs() < within, "onset {l} vs {depth}");
        assert!(
            (t.to_degrees() - tilt).abs() < 5e-4,
            "tilt {} vs {tilt}",
            t.to_degrees()
        );
        // At two-point onset the tip corner touches the far wall: l theta = D - d.
        assert!((l * t - (big_d - d)).abs() < 1e-15);
        assert!(reference.wedges() && reference.wedging_depth == Some(l));
        for points in [1, 2, 3, 5, 6, 11, 50, 1000] {
            let c = insert(&fit, &s, &start, 0.0, 0.01, points);
            assert_eq!(c.two_point_onset, reference.two_point_onset, "{points} points");
            assert_eq!(c.wedging_depth, reference.wedging_depth, "{points} points");
            assert_eq!(c.transitions.len(), reference.transitions.len());
            for (a, b) in c.transitions.iter().zip(&reference.transitions) {
                assert!(a.depth == b.depth && a.from == b.from && a.to == b.to);
            }
            // A row sits at the onset, in the state entered, and the rows are in depth order.
            let row = c.steps.iter().find(|r| r.depth == l).unwrap();
            assert_eq!(row.state, State::TwoPoint);
            assert!(row.wedged);
            assert!(c.steps.windows(2).all(|w| w[0].depth < w[1].depth));
            assert_eq!(c.steps.len(), points + 1);
        }
    }
}

/// Random supports and starts, tilted either way: every change of state the curve reports is
/// where bisection on `step` finds it, and none is missed. `step` admits normal forces down to
/// -1e-12 kx N (a 1e-12 m deflection), which moves its boundaries by up to about 1e-12 l/g
/// (the depth over the half-clearance), some 1e-10 m, from the exact roots.
#[test]
fn transitions_match_bisection_on_random_supports() {
    let mut seed: u64 = 0x5eed_1982;
    let mut uniform = |lo: f64, hi: f64| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((seed >> 11) as f64 / (1u64 << 53) as f64)
    };
    let mut states = std::collections::BTreeSet::<String>::new();
    let mut wedged = 0;
    for case in 0..120 {
        let d = uniform(0.005, 0.03);
        let fit = Fit {
            peg: d,
            hole: d * (1.0 + uniform(0.002, 0.02)),
            mu: uniform(0.05, 0.4),
        };
        let s = Support {
            kx: uniform(1000.0, 30000.0),
            kth: uniform(2.0, 60.0),
            lg: uniform(-0.01, 0.08),
        };
        let g = 0.5 * (fit.hole - fit.peg);
        let start = Start {
            offset: uniform(-3.0, 3.0) * g,
            tilt: uniform(-3.0, 3.0).to_radians(),
        };
        let to = 0.03;
        let curve = insert(&fit, &s, &start, 0.0, to, 7);
        let scanned = scanned_transitions(&fit, &s, &start, to, 20_000);
        let exact: Vec<_> = curve
            .transitions
            .iter()
            .filter(|t| t.depth > to / 20_000.0)
            .collect();
        assert_eq!(
            exact.len(),
            scanned.len(),
            "case {case}: {exact:?} vs {scanned:?} ({fit:?} {s:?} {start:?})"
        );
        for (t, (l, from, into)) in exact.iter().zip(&scanned) {
            assert!((t.depth - l).abs() < 1e-9, "case {case}: {} vs {l}", t.depth);
            assert_eq!((t.from, t.to), (*from, *into), "case {case}");
            states.insert(format!("{} -> {}", t.from.name(), t.to.name()));
        }
        let onset = scanned.iter().find(|t| t.2 == State::TwoPoint);
        assert_eq!(curve.two_point_onset.is_some(), onset.is_some(), "case {case}");
        if let (Some((l, tilt)), Some(o)) = (curve.two_point_onset, onset) {
            assert!((l - o.0).abs() < 1e-9);
            assert_eq!(curve.wedges(), tilt.abs() > fit.wedging_tilt());
            wedged += usize::from(curve.wedges());
        }
    }
    assert!(states.len() >= 4, "{states:?}");
    assert!(wedged > 0);
}

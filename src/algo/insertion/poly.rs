//! Polynomials of low degree in the depth, and their real roots in an interval: the contact
//! model's conditions are signs of such polynomials, so where they change sign is where the
//! contact state can change.

/// Coefficients, constant term first.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Poly(pub(super) Vec<f64>);

impl Poly {
    pub(super) fn constant(c: f64) -> Poly {
        Poly(vec![c])
    }

    /// c0 + c1 l.
    pub(super) fn linear(c0: f64, c1: f64) -> Poly {
        Poly(vec![c0, c1])
    }

    fn at(&self, x: f64) -> f64 {
        self.0.iter().rev().fold(0.0, |acc, c| acc * x + c)
    }

    pub(super) fn scale(&self, k: f64) -> Poly {
        Poly(self.0.iter().map(|c| c * k).collect())
    }

    pub(super) fn add(&self, o: &Poly) -> Poly {
        let n = self.0.len().max(o.0.len());
        let get = |p: &Poly, i: usize| p.0.get(i).copied().unwrap_or(0.0);
        Poly((0..n).map(|i| get(self, i) + get(o, i)).collect())
    }

    pub(super) fn sub(&self, o: &Poly) -> Poly {
        self.add(&o.scale(-1.0))
    }

    pub(super) fn mul(&self, o: &Poly) -> Poly {
        let mut out = vec![0.0; self.0.len() + o.0.len() - 1];
        for (i, a) in self.0.iter().enumerate() {
            for (j, b) in o.0.iter().enumerate() {
                out[i + j] += a * b;
            }
        }
        Poly(out)
    }

    fn derivative(&self) -> Poly {
        Poly(
            self.0
                .iter()
                .enumerate()
                .skip(1)
                .map(|(i, c)| i as f64 * c)
                .collect(),
        )
    }

    /// The points of (a, b) where the polynomial changes sign, ascending: each monotone piece
    /// between the roots of the derivative is bisected to the last bit. A root where the
    /// polynomial only touches zero is not a change of sign and is not listed.
    pub(super) fn sign_changes(&self, a: f64, b: f64) -> Vec<f64> {
        let degree = self.0.iter().rposition(|&c| c != 0.0).unwrap_or(0);
        if degree == 0 || self.0.iter().any(|c| !c.is_finite()) || a >= b {
            return Vec::new();
        }
        if degree == 1 {
            let x = -self.0[0] / self.0[1];
            return if x > a && x < b { vec![x] } else { Vec::new() };
        }
        let mut knots = vec![a];
        knots.extend(Poly(self.0[..=degree].to_vec()).derivative().sign_changes(a, b));
        knots.push(b);
        let mut out = Vec::new();
        for w in knots.windows(2) {
            let (mut lo, mut hi) = (w[0], w[1]);
            let (flo, fhi) = (self.at(lo), self.at(hi));
            // A zero at a knot inside (a, b) is an extremum touching zero: no change of sign.
            if flo == 0.0 || fhi == 0.0 || flo.signum() == fhi.signum() {
                continue;
            }
            let rising = fhi > 0.0;
            loop {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if (self.at(mid) > 0.0) == rising {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            out.push(0.5 * (lo + hi));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::Poly;

    #[test]
    fn roots_of_products_of_known_factors() {
        // (x - 0.001)(x - 0.002)(x - 0.007), expanded by hand.
        let p = Poly(vec![-1.4e-8, 2.3e-5, -0.01, 1.0]);
        let r = p.sign_changes(0.0, 0.01);
        assert_eq!(r.len(), 3, "{r:?}");
        for (got, want) in r.iter().zip([0.001, 0.002, 0.007]) {
            assert!((got - want).abs() < 1e-15, "{got} vs {want}");
        }
        assert_eq!(p.sign_changes(0.003, 0.006), Vec::<f64>::new());
        // A double root touches zero without a change of sign.
        let touch = Poly(vec![0.25, -1.0, 1.0]);
        assert!(touch.sign_changes(0.0, 1.0).is_empty());
        assert_eq!(Poly::linear(-3.0, 2.0).sign_changes(0.0, 2.0), vec![1.5]);
        assert!(Poly::constant(1.0).sign_changes(0.0, 1.0).is_empty());
        let m = Poly::linear(-1.0, 1.0)
            .mul(&Poly::linear(-2.0, 1.0))
            .add(&Poly::constant(0.0));
        assert_eq!(m.0, vec![2.0, -3.0, 1.0]);
    }
}

//! The one distribution the fits need: Fisher's F, for telling whether a larger model
//! explains significantly more than a smaller one.

/// `ln Gamma(x)` for `x > 0`, by Lanczos' approximation (g = 7, nine terms; relative error
/// near 1e-15).
fn ln_gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        // Reflection keeps the series where it converges.
        let pi = std::f64::consts::PI;
        return (pi / (pi * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let t = x + G + 0.5;
    let series = C[1..]
        .iter()
        .enumerate()
        .fold(C[0], |s, (i, c)| s + c / (x + i as f64 + 1.0));
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + series.ln()
}

/// The continued fraction of the incomplete beta function (modified Lentz), valid for
/// `x < (a + 1) / (a + b + 2)`.
fn beta_fraction(a: f64, b: f64, x: f64) -> f64 {
    const TINY: f64 = 1e-300;
    let mut c = 1.0;
    let mut d = 1.0 - (a + b) * x / (a + 1.0);
    d = 1.0 / if d.abs() < TINY { TINY } else { d };
    let mut h = d;
    for m in 1..500 {
        let m = m as f64;
        let m2 = 2.0 * m;
        // Even and odd steps of the fraction.
        for num in [
            m * (b - m) * x / ((a + m2 - 1.0) * (a + m2)),
            -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0)),
        ] {
            d = 1.0 + num * d;
            d = 1.0 / if d.abs() < TINY { TINY } else { d };
            c = 1.0 + num / c;
            if c.abs() < TINY {
                c = TINY;
            }
            h *= d * c;
        }
        if (d * c - 1.0).abs() < 1e-15 {
            break;
        }
    }
    h
}

/// The regularised incomplete beta function `I_x(a, b)`, `0 <= x <= 1`.
pub fn incomplete_beta(a: f64, b: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x >= 1.0 {
        return 1.0;
    }
    let front = (ln_gamma(a + b) - ln_gamma(a) - ln_gamma(b) + a * x.ln() + b * (1.0 - x).ln()).exp();
    if x < (a + 1.0) / (a + b + 2.0) {
        front * beta_fraction(a, b, x) / a
    } else {
        1.0 - front * beta_fraction(b, a, 1.0 - x) / b
    }
}

/// `P(F > f)` for Fisher's F with `d1` and `d2` degrees of freedom: the p-value of an
/// F-test.
pub fn f_survival(f: f64, d1: f64, d2: f64) -> f64 {
    if f <= 0.0 {
        return 1.0;
    }
    if f.is_infinite() {
        return 0.0;
    }
    incomplete_beta(d2 / 2.0, d1 / 2.0, d2 / (d2 + d1 * f))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ln_gamma_matches_factorials() {
        let mut factorial = 1.0_f64;
        for n in 1..20 {
            // Gamma(n) = (n - 1)!
            assert!((ln_gamma(n as f64) - factorial.ln()).abs() < 1e-12, "{n}");
            factorial *= n as f64;
        }
        // Gamma(1/2) = sqrt(pi).
        let half = std::f64::consts::PI.sqrt().ln();
        assert!((ln_gamma(0.5) - half).abs() < 1e-13);
    }

    /// Closed forms: with d1 = 2, P(F > f) = (1 + 2 f / d2)^(-d2 / 2); with d1 = d2 = 1
    /// (the square of a Cauchy variable), P(F > f) = 1 - (2 / pi) atan(sqrt(f)).
    #[test]
    fn f_survival_matches_closed_forms() {
        for d2 in [1.0_f64, 2.0, 5.0, 17.0, 120.0] {
            for f in [0.01, 0.5, 1.0, 3.0, 20.0, 400.0] {
                let want = (1.0 + 2.0 * f / d2).powf(-d2 / 2.0);
                let got = f_survival(f, 2.0, d2);
                assert!(
                    (got - want).abs() < 1e-12 * want.max(1e-3),
                    "d2 {d2} f {f}: {got} vs {want}"
                );
            }
        }
        for f in [0.01, 0.3, 1.0, 9.0, 1e4] {
            let want = 1.0 - 2.0 / std::f64::consts::PI * f64::sqrt(f).atan();
            let got = f_survival(f, 1.0, 1.0);
            assert!((got - want).abs() < 1e-12, "f {f}: {got} vs {want}");
        }
        assert_eq!(f_survival(0.0, 3.0, 10.0), 1.0);
        assert_eq!(f_survival(f64::INFINITY, 3.0, 10.0), 0.0);
    }
}

//! Sweep ranges: `--vary NAME=START:STOP[:STEP]` and `--points N`, checked before any work.

use crate::{Error, Result};

/// Largest sweep accepted from a STEP: a typo in the step (0.00001 for 0.01) must not start
/// a run of hours. An explicit `--points N` may ask for more.
pub const MAX_POINTS: u64 = 10_000_000;

/// Evenly spaced values from `start`, `count` of them, `step` apart; the last is `stop`
/// exactly when the step lands on it.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRange {
    /// The swept variable (`x`, `q2`, ...).
    pub name: String,
    /// The first value.
    pub start: f64,
    /// The distance between values (negative for a falling range).
    pub step: f64,
    /// How many values, at least 1.
    pub count: u64,
    /// Replaces the last value when the step lands on STOP, so rounding never moves it.
    last: f64,
    /// Decimal places of START and STEP as written: values are rounded to them, so that
    /// 0.2 + 7 x 0.01 prints as 0.27 and not 0.27000000000000002.
    decimals: Option<i32>,
    /// With `--points`: values are interpolated between START and this STOP (no step is
    /// formed, so no difference can overflow).
    interpolate_to: Option<f64>,
}

/// Digits after the point in a plain decimal number; `None` with an exponent or too many.
fn decimals(text: &str) -> Option<i32> {
    let t = text.trim();
    if t.contains(['e', 'E']) {
        return None;
    }
    let d = t.split_once('.').map_or(0, |(_, frac)| frac.len());
    (d <= 12).then_some(d as i32)
}

impl SweepRange {
    /// Parses `NAME=START:STOP:STEP`, or `NAME=START:STOP` with `points`.
    ///
    /// ```
    /// use statics::input::range::SweepRange;
    /// let r = SweepRange::parse("x=0.2:1.1:0.01", None)?;
    /// assert_eq!((r.name.as_str(), r.count), ("x", 91));
    /// assert!((r.value(90) - 1.1).abs() < 1e-12);
    /// assert!(SweepRange::parse("x=0:1:0", None).is_err());
    /// # Ok::<(), statics::Error>(())
    /// ```
    pub fn parse(text: &str, points: Option<u64>) -> Result<SweepRange> {
        let bad = |why: &str| Error::input(format!("--vary '{text}': {why}"));
        let (name, spec) = text
            .split_once('=')
            .ok_or_else(|| bad("write it as NAME=START:STOP:STEP, e.g. x=0.2:1.1:0.01"))?;
        let name = name.trim().to_ascii_lowercase();
        if name.is_empty() {
            return Err(bad("the name before '=' is empty"));
        }
        let parts: Vec<&str> = spec.split(':').collect();
        let num = |what: &str, s: &str| super::values::number("--vary", what, s);
        match (parts.as_slice(), points) {
            ([a, b, c], None) => {
                let (start, stop, step) = (num("START", a)?, num("STOP", b)?, num("STEP", c)?);
                if step == 0.0 {
                    return Err(bad("STEP is zero"));
                }
                let span = stop - start;
                if span != 0.0 && span.signum() != step.signum() {
                    return Err(bad(&format!(
                        "STEP {step} goes away from STOP {stop}: the range is empty (use a {} step)",
                        if span > 0.0 { "positive" } else { "negative" }
                    )));
                }
                // A small allowance so that 0.2:1.1:0.01 includes 1.1 despite rounding.
                let intervals = (span / step * (1.0 + 1e-12) + 1e-9).floor();
                let within = intervals < MAX_POINTS as f64;
                if !within {
                    return Err(bad(&format!(
                        "that is {:.3e} points, more than the {MAX_POINTS} a STEP may ask for; \
                         use a larger STEP, or ask for them explicitly with NAME=START:STOP and --points N",
                        intervals + 1.0
                    )));
                }
                let count = intervals as u64 + 1;
                let end = start + intervals * step;
                // STOP replaces the last value only when the step lands on it; a single
                // point is START.
                let last = if intervals >= 1.0 && (end - stop).abs() <= 1e-9 * step.abs() {
                    stop
                } else {
                    end
                };
                let decimals = decimals(a).zip(decimals(c)).map(|(x, y)| x.max(y));
                Ok(SweepRange {
                    name,
                    start,
                    step,
                    count,
                    last,
                    decimals,
                    interpolate_to: None,
                })
            }
            ([a, b], Some(n)) => {
                let (start, stop) = (num("START", a)?, num("STOP", b)?);
                if n == 0 {
                    return Err(bad("--points must be at least 1"));
                }
                if n == 1 && start != stop {
                    return Err(bad("one point needs START = STOP; ask for at least 2 points"));
                }
                let intervals = n.saturating_sub(1) as f64;
                // Halves first, so that the spacing of +-1e308 ranges does not overflow.
                let step = if n == 1 {
                    0.0
                } else {
                    (stop / 2.0 - start / 2.0) / intervals * 2.0
                };
                let ulp = start.abs().max(stop.abs()) * f64::EPSILON;
                if n > 1 && step.abs() <= ulp {
                    return Err(bad(&format!(
                        "{n} points between {start} and {stop} are closer together than a double can tell apart; \
                         ask for fewer points"
                    )));
                }
                Ok(SweepRange {
                    name,
                    start,
                    step,
                    count: n,
                    last: stop,
                    decimals: None,
                    interpolate_to: Some(stop),
                })
            }
            ([_, _, _], Some(_)) => Err(bad("give either a STEP or --points, not both")),
            ([_, _], None) => Err(bad("give a STEP (NAME=START:STOP:STEP) or --points N")),
            _ => Err(bad(
                "write it as NAME=START:STOP:STEP or NAME=START:STOP with --points N",
            )),
        }
    }

    /// The i-th value (`i < count`).
    pub fn value(&self, i: u64) -> f64 {
        if i + 1 == self.count {
            return self.last;
        }
        if let Some(stop) = self.interpolate_to {
            let t = i as f64 / (self.count - 1) as f64;
            return self.start * (1.0 - t) + stop * t;
        }
        let v = self.start + i as f64 * self.step;
        match self.decimals {
            Some(d) => {
                let scale = 10f64.powi(d);
                (v * scale).round() / scale
            }
            None => v,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stop_is_included_when_the_step_lands_on_it() {
        let r = SweepRange::parse("x=0.2:1.1:0.01", None).unwrap();
        assert_eq!(r.count, 91);
        assert_eq!(r.value(0), 0.2);
        assert_eq!(r.value(90), 1.1);
        assert!((r.value(45) - 0.65).abs() < 1e-15);
        for i in 0..91 {
            let want: f64 = format!("{:.2}", 0.2 + i as f64 / 100.0).parse().unwrap();
            assert_eq!(r.value(i), want, "point {i} prints as typed");
        }
        let r = SweepRange::parse("x=0:1:0.3", None).unwrap();
        assert_eq!(r.count, 4);
        assert!((r.value(3) - 0.9).abs() < 1e-15);
    }

    #[test]
    fn descending_and_single_point_ranges() {
        let r = SweepRange::parse("q2=90:-90:-45", None).unwrap();
        assert_eq!((r.count, r.value(4)), (5, -90.0));
        let r = SweepRange::parse("x=0.5:0.5:0.1", None).unwrap();
        assert_eq!(r.count, 1);
        let r = SweepRange::parse("x=0:1", Some(5)).unwrap();
        assert_eq!((r.count, r.value(1), r.value(4)), (5, 0.25, 1.0));
    }

    /// Ranges at the edges of the doubles: a step longer than the range gives START, not
    /// STOP; the widest range has no NaN; points too close to tell apart are refused.
    #[test]
    fn ranges_do_not_overflow() {
        let r = SweepRange::parse("x=0.5:0.6:1e9", None).unwrap();
        assert_eq!((r.count, r.value(0)), (1, 0.5));
        let r = SweepRange::parse("q1=-1e308:1e308", Some(3)).unwrap();
        assert_eq!((r.value(0), r.value(1), r.value(2)), (-1e308, 0.0, 1e308));
        assert!(SweepRange::parse("x=0.5:0.6", Some(1 << 63)).is_err());
        assert!(SweepRange::parse("x=-1e308:1e308:1", None).is_err());
    }

    #[test]
    fn bad_ranges_are_refused() {
        let e = |t: &str, p: Option<u64>| SweepRange::parse(t, p).unwrap_err().to_string();
        assert_eq!(e("x=0:1:0", None), "--vary 'x=0:1:0': STEP is zero");
        assert!(e("x=0:1:-0.1", None).contains("the range is empty (use a positive step)"));
        assert!(e("x=0:1:1e-12", None).contains("more than the 10000000"));
        assert!(e("x=0:1", None).contains("give a STEP"));
        assert!(e("x=0:1:0.1", Some(3)).contains("not both"));
        assert!(e("x=0:nan:0.1", None).contains("not a finite number"));
        assert!(e("x=0:1", Some(0)).contains("at least 1"));
        assert!(e("0:1:0.1", None).contains("NAME=START:STOP:STEP"));
        // An explicit --points may be as large as the user likes.
        assert_eq!(
            SweepRange::parse("x=0:1", Some(1_000_000_000_000)).unwrap().count,
            1_000_000_000_000
        );
    }
}

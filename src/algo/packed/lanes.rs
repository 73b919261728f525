//! Several configurations side by side: a number per lane, operated on lane by lane so
//! that the compiler puts the lanes in SIMD registers, and a sine and cosine made of the
//! same plain operations (the platform's `sin_cos` is a call per number).
//!
//! Every operation is a lone IEEE add, subtract, multiply or bit operation on each lane,
//! never fused: a configuration gets the same bits in any lane, and alone.

use std::ops::{Add, Mul, Neg, Sub};

/// How many configurations go through the kernel together.
pub const WIDTH: usize = 4;

/// One number per configuration.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct V(pub [f64; WIDTH]);

impl V {
    /// The same number in every lane.
    #[inline(always)]
    pub fn splat(x: f64) -> V {
        V([x; WIDTH])
    }

    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> V {
        let mut out = self.0;
        for x in &mut out {
            *x = f(*x);
        }
        V(out)
    }

    #[inline(always)]
    fn zip(self, other: V, f: impl Fn(f64, f64) -> f64) -> V {
        let mut out = self.0;
        for (x, y) in out.iter_mut().zip(other.0) {
            *x = f(*x, y);
        }
        V(out)
    }
}

impl Add for V {
    type Output = V;
    #[inline(always)]
    fn add(self, o: V) -> V {
        self.zip(o, |a, b| a + b)
    }
}

impl Sub for V {
    type Output = V;
    #[inline(always)]
    fn sub(self, o: V) -> V {
        self.zip(o, |a, b| a - b)
    }
}

impl Mul for V {
    type Output = V;
    #[inline(always)]
    fn mul(self, o: V) -> V {
        self.zip(o, |a, b| a * b)
    }
}

impl Mul<f64> for V {
    type Output = V;
    #[inline(always)]
    fn mul(self, k: f64) -> V {
        self.map(|a| a * k)
    }
}

impl Neg for V {
    type Output = V;
    #[inline(always)]
    fn neg(self) -> V {
        self.map(|a| -a)
    }
}

/// A vector of lanes.
pub type V3 = [V; 3];

#[inline(always)]
pub fn add3(a: &V3, b: &V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[inline(always)]
pub fn sub3(a: &V3, b: &V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline(always)]
pub fn scale3(a: &V3, k: V) -> V3 {
    [a[0] * k, a[1] * k, a[2] * k]
}

#[inline(always)]
pub fn dot3(a: &V3, b: &V3) -> V {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline(always)]
pub fn cross3(a: &V3, b: &V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// A rotation matrix of lanes, by columns.
pub type M3 = [V3; 3];

/// `r * v` for a constant `v`.
#[inline(always)]
pub fn apply(r: &M3, v: &[f64; 3]) -> V3 {
    [
        r[0][0] * v[0] + r[1][0] * v[1] + r[2][0] * v[2],
        r[0][1] * v[0] + r[1][1] * v[1] + r[2][1] * v[2],
        r[0][2] * v[0] + r[1][2] * v[1] + r[2][2] * v[2],
    ]
}

/// `r * v` for a vector of lanes.
#[inline(always)]
pub fn apply3(r: &M3, v: &V3) -> V3 {
    [
        r[0][0] * v[0] + r[1][0] * v[1] + r[2][0] * v[2],
        r[0][1] * v[0] + r[1][1] * v[1] + r[2][1] * v[2],
        r[0][2] * v[0] + r[1][2] * v[1] + r[2][2] * v[2],
    ]
}

/// `r * m` for a constant rotation `m` given by columns.
#[inline(always)]
pub fn compose(r: &M3, m: &[[f64; 3]; 3]) -> M3 {
    [apply(r, &m[0]), apply(r, &m[1]), apply(r, &m[2])]
}

// Minimax polynomials for sin and cos on [-pi/4, pi/4] (the classic fdlibm coefficients),
// and pi/2 in three parts of 33 bits and a tail, so that k * part is exact for the
// quadrant counts k of any angle below REDUCED_UP_TO.
#[allow(clippy::excessive_precision)] // as published; they round to the same doubles
const S: [f64; 6] = [
    -1.666_666_666_666_663_243_48e-1,
    8.333_333_333_322_489_461_24e-3,
    -1.984_126_982_985_794_931_34e-4,
    2.755_731_370_707_006_767_89e-6,
    -2.505_076_025_340_686_341_95e-8,
    1.589_690_995_211_550_102_21e-10,
];
#[allow(clippy::excessive_precision)]
const C: [f64; 6] = [
    4.166_666_666_666_660_190_37e-2,
    -1.388_888_888_887_410_957_49e-3,
    2.480_158_728_947_672_941_78e-5,
    -2.755_731_435_139_066_330_35e-7,
    2.087_572_321_298_174_827_90e-9,
    -1.135_964_755_778_819_482_65e-11,
];
#[allow(clippy::excessive_precision)]
const PIO2_1: f64 = 1.570_796_326_734_125_614_17;
#[allow(clippy::excessive_precision)]
const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
#[allow(clippy::excessive_precision)]
const PIO2_2T: f64 = 2.022_266_248_795_950_631_54e-21;
/// Adding this rounds to an integer and leaves it in the low bits of the mantissa.
const ROUNDER: f64 = 6_755_399_441_055_744.0;
/// Beyond this angle (rad) the platform's `sin_cos` answers: the reduction above is exact
/// for quadrant counts below 2^20.
pub const REDUCED_UP_TO: f64 = 1.0e5;

/// `(sin x, cos x)` lane by lane for lanes within [`REDUCED_UP_TO`], each step on all
/// lanes at once so that it runs in SIMD registers; see [`sin_cos_far`] for the others.
#[inline(always)]
pub fn sin_cos(x: V) -> (V, V) {
    let shifted = x * std::f64::consts::FRAC_2_PI + V::splat(ROUNDER);
    let k = shifted - V::splat(ROUNDER);
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_2T;
    let z = r * r;
    let poly = |c: &[f64; 6]| {
        let mut acc = V::splat(c[5]);
        for &ci in c[..5].iter().rev() {
            acc = V::splat(ci) + z * acc;
        }
        acc
    };
    let s = r + z * r * poly(&S);
    let half = z * 0.5;
    let w = V::splat(1.0) - half;
    let c = w + (((V::splat(1.0) - w) - half) + z * (z * poly(&C)));
    let mut sin = [0.0; WIDTH];
    let mut cos = [0.0; WIDTH];
    for l in 0..WIDTH {
        // Quadrant n: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s).
        let quadrant = shifted.0[l].to_bits();
        let swap = 0_u64.wrapping_sub(quadrant & 1);
        let (sb, cb) = (s.0[l].to_bits(), c.0[l].to_bits());
        sin[l] = f64::from_bits(((cb & swap) | (sb & !swap)) ^ ((quadrant & 2) << 62));
        cos[l] = f64::from_bits(((sb & swap) | (cb & !swap)) ^ (((quadrant + 1) & 2) << 62));
    }
    (V(sin), V(cos))
}

/// True for an angle [`sin_cos`] does not answer: beyond [`REDUCED_UP_TO`], or NaN.
#[inline(always)]
pub fn is_far(x: f64) -> bool {
    x.is_nan() || x.abs() > REDUCED_UP_TO
}

/// [`sin_cos`], with the platform's answer in lanes beyond [`REDUCED_UP_TO`] (or not
/// finite). Kept apart because the call it may make costs the others their registers.
#[inline(always)]
pub fn sin_cos_far(x: V) -> (V, V) {
    let (mut s, mut c) = sin_cos(x);
    for l in 0..WIDTH {
        if is_far(x.0[l]) {
            (s.0[l], c.0[l]) = x.0[l].sin_cos();
        }
    }
    (s, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Units in the last place between two numbers of the same sign.
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        if a.signum() != b.signum() {
            return u64::MAX;
        }
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    #[test]
    fn sine_and_cosine_agree_with_the_platform() {
        // A deterministic spread of angles: joint ranges, many turns, near multiples of
        // pi/2 and tiny ones.
        let mut angles = vec![0.0, -0.0, 1e-300, -1e-8, 1e-3, 99_999.0, -99_999.9];
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        for i in 0..200_000 {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            let scale = [4.0, 40.0, 4000.0, 1e-4][i % 4];
            angles.push((2.0 * u - 1.0) * scale);
            angles.push(f64::from(i as u32 % 400) * std::f64::consts::FRAC_PI_2 * (1.0 + 1e-15 * u));
        }
        let mut worst = 0.0_f64;
        for x in angles {
            let (s, c) = sin_cos(V::splat(x));
            let (s, c) = (s.0[0], c.0[0]);
            let (ws, wc) = x.sin_cos();
            for (got, want) in [(s, ws), (c, wc)] {
                assert!(ulps(got, want) <= 2, "x = {x:e}: {got:e} against {want:e}");
                let abs = (got - want).abs();
                worst = worst.max(abs);
            }
        }
        assert!(worst <= 2.3e-16, "worst absolute difference {worst:e}");
    }

    #[test]
    fn lanes_agree_with_one_another_and_far_angles_fall_back() {
        let values = [0.3, 2e5, f64::NAN, -7.0];
        for start in 0..values.len() {
            let x = V(std::array::from_fn(|l| values[(start + l) % values.len()]));
            let (s, c) = sin_cos_far(x);
            for l in 0..WIDTH {
                let (ws, wc) = sin_cos_far(V::splat(x.0[l]));
                assert_eq!(s.0[l].to_bits(), ws.0[0].to_bits());
                assert_eq!(c.0[l].to_bits(), wc.0[WIDTH - 1].to_bits());
                if x.0[l] == 2e5 {
                    assert_eq!((s.0[l], c.0[l]), 2e5_f64.sin_cos());
                }
                if x.0[l].is_nan() {
                    assert!(s.0[l].is_nan() && c.0[l].is_nan());
                }
            }
        }
    }
}

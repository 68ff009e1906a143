//! Portable, fast elementary functions. Small angles (the usual case on an
//! approach: α, bank, flight-path and Euler angles) take series in `+ − × ÷`
//! only: sin/cos for |x| ≤ 0.8 rad, atan for |t| ≤ 0.3 (within a few ulp of
//! `std`, checked in the tests). Larger arguments use wave-motion's portable
//! `fmath` (sin/cos, exp, ln, powf) or argument halving (atan), never the
//! platform's libm: with IEEE-754 `+ − × ÷ sqrt` correctly rounded everywhere,
//! the same seed gives the same bits on every platform (as wave-motion's
//! records do).

#![allow(clippy::excessive_precision)]

/// Two `f64` lanes with lane-wise IEEE-754 `+ − ×` (SSE2 on x86-64, part of
/// its baseline; plain scalars elsewhere): each lane gets exactly the bits
/// the same scalar operation gives, so code on lanes is bit-identical to the
/// scalar code it replaces, on every platform.
#[cfg(target_arch = "x86_64")]
mod lanes {
    use core::arch::x86_64::{
        __m128d, _mm_add_pd, _mm_cvtsd_f64, _mm_div_pd, _mm_mul_pd, _mm_set1_pd, _mm_set_pd,
        _mm_sub_pd, _mm_unpackhi_pd,
    };

    #[derive(Clone, Copy)]
    pub struct F2(__m128d);

    impl F2 {
        #[inline(always)]
        pub fn new(lo: f64, hi: f64) -> Self {
            // SAFETY: SSE2 is part of the x86-64 baseline (every x86-64 CPU has it).
            F2(unsafe { _mm_set_pd(hi, lo) })
        }
        #[inline(always)]
        pub fn splat(v: f64) -> Self {
            // SAFETY: as in `new`.
            F2(unsafe { _mm_set1_pd(v) })
        }
        #[inline(always)]
        pub fn lanes(self) -> (f64, f64) {
            // SAFETY: as in `new`.
            unsafe {
                (
                    _mm_cvtsd_f64(self.0),
                    _mm_cvtsd_f64(_mm_unpackhi_pd(self.0, self.0)),
                )
            }
        }
    }

    impl core::ops::Add for F2 {
        type Output = F2;
        #[inline(always)]
        fn add(self, o: F2) -> F2 {
            // SAFETY: as in `new`.
            F2(unsafe { _mm_add_pd(self.0, o.0) })
        }
    }
    impl core::ops::Sub for F2 {
        type Output = F2;
        #[inline(always)]
        fn sub(self, o: F2) -> F2 {
            // SAFETY: as in `new`.
            F2(unsafe { _mm_sub_pd(self.0, o.0) })
        }
    }
    impl core::ops::Mul for F2 {
        type Output = F2;
        #[inline(always)]
        fn mul(self, o: F2) -> F2 {
            // SAFETY: as in `new`.
            F2(unsafe { _mm_mul_pd(self.0, o.0) })
        }
    }
    impl core::ops::Div for F2 {
        type Output = F2;
        #[inline(always)]
        fn div(self, o: F2) -> F2 {
            // SAFETY: as in `new`.
            F2(unsafe { _mm_div_pd(self.0, o.0) })
        }
    }
}

#[cfg(not(target_arch = "x86_64"))]
mod lanes {
    #[derive(Clone, Copy)]
    pub struct F2(f64, f64);

    impl F2 {
        #[inline(always)]
        pub fn new(lo: f64, hi: f64) -> Self {
            F2(lo, hi)
        }
        #[inline(always)]
        pub fn splat(v: f64) -> Self {
            F2(v, v)
        }
        #[inline(always)]
        pub fn lanes(self) -> (f64, f64) {
            (self.0, self.1)
        }
    }

    impl core::ops::Add for F2 {
        type Output = F2;
        #[inline(always)]
        fn add(self, o: F2) -> F2 {
            F2(self.0 + o.0, self.1 + o.1)
        }
    }
    impl core::ops::Sub for F2 {
        type Output = F2;
        #[inline(always)]
        fn sub(self, o: F2) -> F2 {
            F2(self.0 - o.0, self.1 - o.1)
        }
    }
    impl core::ops::Mul for F2 {
        type Output = F2;
        #[inline(always)]
        fn mul(self, o: F2) -> F2 {
            F2(self.0 * o.0, self.1 * o.1)
        }
    }
    impl core::ops::Div for F2 {
        type Output = F2;
        #[inline(always)]
        fn div(self, o: F2) -> F2 {
            F2(self.0 / o.0, self.1 / o.1)
        }
    }
}

use lanes::F2;

/// The nested Taylor factors of sin (lane 0) and cos (lane 1), innermost
/// first: level k maps t to 1 − z c_k t (z = x²). sin is to x¹⁵, cos to
/// x¹⁶: sin has one level fewer, so its innermost c is 0 (1 − z·0·1 = 1
/// exactly).
const SIN_COS_LEVELS: [(f64, f64); 8] = [
    (0.0, 1.0 / 240.0),
    (1.0 / 210.0, 1.0 / 182.0),
    (1.0 / 156.0, 1.0 / 132.0),
    (1.0 / 110.0, 1.0 / 90.0),
    (1.0 / 72.0, 1.0 / 56.0),
    (1.0 / 42.0, 1.0 / 30.0),
    (1.0 / 20.0, 1.0 / 12.0),
    (1.0 / 6.0, 0.5),
];

/// [`SIN_COS_LEVELS`] to x¹¹ / x¹⁰, for |x| ≤ [`SIN_COS_X5`].
const SIN_COS_LEVELS_5: [(f64, f64); 5] = [
    (1.0 / 110.0, 1.0 / 90.0),
    (1.0 / 72.0, 1.0 / 56.0),
    (1.0 / 42.0, 1.0 / 30.0),
    (1.0 / 20.0, 1.0 / 12.0),
    (1.0 / 6.0, 0.5),
];

/// [`SIN_COS_LEVELS`] to x⁹ / x⁸, for |x| ≤ [`SIN_COS_X4`].
const SIN_COS_LEVELS_4: [(f64, f64); 4] = [
    (1.0 / 72.0, 1.0 / 56.0),
    (1.0 / 42.0, 1.0 / 30.0),
    (1.0 / 20.0, 1.0 / 12.0),
    (1.0 / 6.0, 0.5),
];

/// Largest |x| of the 4-level series: the first omitted terms, relative,
/// x¹⁰/11! (sin) and x¹⁰/10! (cos), are < 3e-20 here (a 4000th of an ulp).
const SIN_COS_X4: f64 = 0.05;
/// Largest |x| of the 5-level series: x¹²/13! and x¹²/12! < 3e-19.
const SIN_COS_X5: f64 = 0.15;

/// The nesting of `levels` on the lanes (sin, cos), z = x² in both.
#[inline(always)]
fn sin_cos_nest<const N: usize>(z: F2, levels: &[(f64, f64); N]) -> F2 {
    let one = F2::splat(1.0);
    let mut t = one;
    for &(cs, cc) in levels {
        t = one - z * F2::new(cs, cc) * t;
    }
    t
}

/// (sin x, cos x).
///
/// |x| ≤ 0.8: the Taylor series, nested, sin and cos evaluated side by side
/// on two lanes: to x¹⁵ / x¹⁶ (remainder < 1e-16 at |x| = 0.8), shorter
/// where fewer terms reach the same accuracy (to x⁹ / x⁸ for |x| ≤ 0.05, to
/// x¹¹ / x¹⁰ for |x| ≤ 0.15: the omitted terms < 3e-19 relative; the usual
/// α and bank are below 0.05 rad).
#[inline]
#[allow(clippy::neg_cmp_op_on_partial_ord)] // one comparison for "larger, or NaN"
pub fn sin_cos(x: f64) -> (f64, f64) {
    let a = x.abs();
    if !(a <= 0.8) {
        return wave_motion::fmath::sin_cos(x);
    }
    let z = F2::splat(x * x);
    let t = if a <= SIN_COS_X4 {
        sin_cos_nest(z, &SIN_COS_LEVELS_4)
    } else if a <= SIN_COS_X5 {
        sin_cos_nest(z, &SIN_COS_LEVELS_5)
    } else {
        sin_cos_nest(z, &SIN_COS_LEVELS)
    };
    (t * F2::new(x, 1.0)).lanes()
}

/// Largest |t| of the series to t¹³ in [`atan_small`]: the first omitted
/// term, relative, t¹⁴/15 < 5e-20 here.
const ATAN_T7: f64 = 0.05;
/// Largest |t| of the series to t¹⁷: t¹⁸/19 < 2e-18.
const ATAN_T9: f64 = 0.12;

/// The odd series of atan to t^(2N−1) as p(z) with atan t ≈ t p(t²), nested
/// on two lanes.
#[inline(always)]
fn atan_nest<const N: usize>(z: F2) -> F2 {
    let mut p = F2::splat(1.0 / (2 * N - 1) as f64);
    for k in (0..N - 1).rev() {
        p = F2::splat(1.0 / (2 * k + 1) as f64) - z * p;
    }
    p
}

/// atan t for |t| ≤ 0.3 on the lanes of `t` (series to t²⁷, remainder <
/// 3e-16; to t¹³ for |t| ≤ 0.05 and t¹⁷ for |t| ≤ 0.12 in both lanes, the
/// omitted terms < 2e-18 relative there).
#[inline(always)]
fn atan_small2(t: F2) -> F2 {
    let (t0, t1) = t.lanes();
    let a = t0.abs().max(t1.abs());
    let z = t * t;
    let p = if a <= ATAN_T7 {
        atan_nest::<7>(z)
    } else if a <= ATAN_T9 {
        atan_nest::<9>(z)
    } else {
        atan_nest::<14>(z)
    };
    t * p
}

/// atan t for |t| ≤ 0.3 ([`atan_small2`] on one lane).
#[inline]
fn atan_small(t: f64) -> f64 {
    atan_small2(F2::new(t, 0.0)).lanes().0
}

/// Whether [`atan2`] takes [`atan_small`] of y/x directly.
#[inline(always)]
fn atan2_is_small(y: f64, x: f64) -> bool {
    x > 0.0 && x < f64::INFINITY && y.abs() <= 0.3 * x
}

/// (atan2(y0, x0), atan2(y1, x1)): when both are in [`atan_small`]'s
/// range, its series on two lanes (as many terms as the larger |y/x| needs,
/// so a lane may carry more terms than [`atan2`] alone: the same value
/// within its accuracy, not always the same bits); otherwise one by one.
#[inline]
pub fn atan2_2(y0: f64, x0: f64, y1: f64, x1: f64) -> (f64, f64) {
    if atan2_is_small(y0, x0) && atan2_is_small(y1, x1) {
        return atan_small2(F2::new(y0, y1) / F2::new(x0, x1)).lanes();
    }
    (atan2(y0, x0), atan2(y1, x1))
}

/// atan t for any t: halve the angle, atan t = 2 atan(t/(1 + √(1 + t²))),
/// until |t| ≤ 0.3 (at most 4 halvings for finite t).
fn atan_any(t: f64) -> f64 {
    if t.is_nan() {
        return t;
    }
    if t.is_infinite() {
        return t.signum() * std::f64::consts::FRAC_PI_2;
    }
    let (mut t, mut k) = (t, 1.0);
    while t.abs() > 0.3 {
        t /= 1.0 + (1.0 + t * t).sqrt();
        k *= 2.0;
    }
    k * atan_small(t)
}

/// atan2(y, x) (quadrant-correct; signed zeros as IEEE 754: atan2(±0, +0) = ±0,
/// atan2(±0, −0) = ±π).
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, PI};
    if atan2_is_small(y, x) {
        return atan_small(y / x);
    }
    if y.is_nan() || x.is_nan() {
        return f64::NAN;
    }
    if x == 0.0 {
        // IEEE 754: atan2(±0, +0) = ±0, atan2(±0, −0) = ±π
        return if y != 0.0 {
            FRAC_PI_2.copysign(y)
        } else if x.is_sign_negative() {
            PI.copysign(y)
        } else {
            y
        };
    }
    if x.is_infinite() && y.is_infinite() {
        let a = if x > 0.0 { 0.25 * PI } else { 0.75 * PI };
        return a.copysign(y);
    }
    // |y/x| ≤ 1 keeps the quotient accurate; the complement otherwise.
    let a = if y.abs() <= x.abs() {
        atan_any(y / x)
    } else {
        (FRAC_PI_2.copysign(y / x)) - atan_any(x / y)
    };
    if x > 0.0 {
        a
    } else if y.is_sign_positive() {
        a + PI
    } else {
        a - PI
    }
}

/// `x` limited to [lo, hi] as `f64::clamp` does it (the same two
/// comparisons, so the same bits; NaN stays NaN), without its `lo <= hi`
/// assertion: the bounds are validated configuration, and the hot path has
/// no panic branch.
#[inline(always)]
pub fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    let mut x = x;
    if x < lo {
        x = lo;
    }
    if x > hi {
        x = hi;
    }
    x
}

/// tan x (= sin/cos).
pub fn tan(x: f64) -> f64 {
    let (s, c) = sin_cos(x);
    s / c
}

pub use wave_motion::fmath::{exp, ln, powf};

/// atan x.
#[inline]
pub fn atan(x: f64) -> f64 {
    atan2(x, 1.0)
}

/// The arguments (y, x) with asin s = atan2(y, x) for |s| ≤ 1 (s clamped
/// to [−1, 1]): asin is `atan2` (or a lane of [`atan2_2`]) of these.
#[inline]
pub fn asin_atan2_args(s: f64) -> (f64, f64) {
    let s = s.clamp(-1.0, 1.0);
    (s, (1.0 - s * s).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The scalar nesting to x¹⁵ / x¹⁶ (the reference of the lanes and of
    /// the shorter series).
    fn sin_cos_scalar(x: f64) -> (f64, f64) {
        if x.is_nan() || x.abs() > 0.8 {
            return wave_motion::fmath::sin_cos(x);
        }
        let z = x * x;
        let s = x
            * (1.0
                - z * (1.0 / 6.0)
                    * (1.0
                        - z * (1.0 / 20.0)
                            * (1.0
                                - z * (1.0 / 42.0)
                                    * (1.0
                                        - z * (1.0 / 72.0)
                                            * (1.0
                                                - z * (1.0 / 110.0)
                                                    * (1.0
                                                        - z * (1.0 / 156.0)
                                                            * (1.0 - z * (1.0 / 210.0))))))));
        let c = 1.0
            - z * 0.5
                * (1.0
                    - z * (1.0 / 12.0)
                        * (1.0
                            - z * (1.0 / 30.0)
                                * (1.0
                                    - z * (1.0 / 56.0)
                                        * (1.0
                                            - z * (1.0 / 90.0)
                                                * (1.0
                                                    - z * (1.0 / 132.0)
                                                        * (1.0
                                                            - z * (1.0 / 182.0)
                                                                * (1.0 - z * (1.0 / 240.0))))))));
        (s, c)
    }

    /// Distance in ulps (adjacent doubles of one sign: 1).
    fn ulp_dist(a: f64, b: f64) -> u64 {
        if a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()) {
            return 0;
        }
        if a.is_sign_negative() != b.is_sign_negative() {
            return if a == b { 0 } else { u64::MAX };
        }
        a.to_bits().abs_diff(b.to_bits())
    }

    /// The long series of atan (to t²⁷, the nesting before the shorter
    /// ones), the reference of the shorter ones.
    fn atan_small_long(t: f64) -> f64 {
        let z = t * t;
        let mut p = 1.0 / 27.0;
        for k in (0..13).rev() {
            p = 1.0 / (2 * k + 1) as f64 - z * p;
        }
        t * p
    }

    #[test]
    fn atan_tiers_and_pairs_agree_with_the_long_series() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut u = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        // the shorter series within 1 ulp of the long one, the same bits
        // where the long one is used (|t| > 0.12)
        let (mut n, mut equal) = (0u32, 0u32);
        let mut t = -0.3;
        while t <= 0.3 {
            let (a, b) = (atan_small(t), atan_small_long(t));
            assert!(ulp_dist(a, b) <= 1, "atan_small({t:e}) {a:e} vs {b:e}");
            if t.abs() > ATAN_T9 {
                assert_eq!(a.to_bits(), b.to_bits(), "atan_small({t:e})");
            }
            n += 1;
            equal += (a.to_bits() == b.to_bits()) as u32;
            t += 1e-6;
        }
        println!("atan tiers: {equal} of {n} bit-equal to the long series");
        // pairs against atan2 one by one: within 1 ulp (a lane may carry
        // the other's longer series), the same bits on the general path
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.3,
            -0.3,
            f64::INFINITY,
            f64::NAN,
            1e-300,
        ];
        let mut pts: Vec<(f64, f64)> = Vec::new();
        for _ in 0..400_000 {
            let x = (u() * 8.0 - 4.0).exp2();
            let y = x * (0.7 * u() - 0.35);
            pts.push((y, x));
            pts.push((u() * 4.0 - 2.0, u() * 4.0 - 2.0));
        }
        for a in specials {
            for b in specials {
                pts.push((a, b));
            }
        }
        for w in pts.windows(2) {
            let ((y0, x0), (y1, x1)) = (w[0], w[1]);
            let (a0, a1) = atan2_2(y0, x0, y1, x1);
            assert!(
                ulp_dist(a0, atan2(y0, x0)) <= 1 && ulp_dist(a1, atan2(y1, x1)) <= 1,
                "({y0:e}, {x0:e}), ({y1:e}, {x1:e})"
            );
            if !(atan2_is_small(y0, x0) && atan2_is_small(y1, x1)) {
                assert!(ulp_dist(a0, atan2(y0, x0)) == 0 && ulp_dist(a1, atan2(y1, x1)) == 0);
            }
        }
    }

    #[test]
    fn sin_cos_tiers_agree_with_the_long_scalar_series() {
        let mut x = 0.0f64;
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        // within 1 ulp everywhere; the same bits where the long series is
        // used (the lanes do the scalar nesting's operations)
        let check = |x: f64| {
            let (a, b) = (sin_cos(x), sin_cos_scalar(x));
            assert!(
                ulp_dist(a.0, b.0) <= 1 && ulp_dist(a.1, b.1) <= 1,
                "sin_cos({x:e}): {a:?} vs {b:?}"
            );
            if x.is_nan() || x.abs() > SIN_COS_X5 {
                assert!(
                    ulp_dist(a.0, b.0) == 0 && ulp_dist(a.1, b.1) == 0,
                    "sin_cos({x:e}): {a:?} vs {b:?}"
                );
            }
        };
        // a fine sweep, random arguments, the edges and special values
        while x <= 1.0 {
            check(x);
            check(-x);
            x += 1e-6;
        }
        for _ in 0..1_000_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            check(1.6 * u - 0.8);
            check((u * 40.0 - 30.0).exp2().copysign(u - 0.5));
        }
        for x in [
            0.8,
            -0.8,
            0.8f64.next_up(),
            0.0,
            -0.0,
            f64::MIN_POSITIVE,
            5e-324,
            3.0,
            -1e6,
            f64::NAN,
            f64::INFINITY,
        ] {
            check(x);
        }
    }

    #[test]
    fn clamp_is_std_clamp_bit_for_bit() {
        let vals = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            -2.5,
            1e300,
            -1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            5e-324,
        ];
        for &x in &vals {
            for &lo in &vals {
                for &hi in &vals {
                    if lo <= hi {
                        assert_eq!(
                            clamp(x, lo, hi).to_bits(),
                            x.clamp(lo, hi).to_bits(),
                            "clamp({x}, {lo}, {hi})"
                        );
                    }
                }
            }
        }
    }

    fn asin(s: f64) -> f64 {
        let (y, x) = asin_atan2_args(s);
        atan2(y, x)
    }

    fn ulps(a: f64, b: f64) -> f64 {
        (a - b).abs() / (f64::EPSILON * b.abs().max(1e-300))
    }

    #[test]
    fn agree_with_std_within_a_few_ulp() {
        let n = 200_001;
        for i in 0..n {
            let x = -1.0 + 2.0 * i as f64 / (n - 1) as f64;
            let (s, c) = sin_cos(x);
            assert!(
                ulps(s, x.sin()) < 4.0 || (s - x.sin()).abs() < 1e-17,
                "sin {x}"
            );
            assert!(ulps(c, x.cos()) < 4.0, "cos {x}");
            let y = 0.5 * x;
            assert!(
                ulps(atan2(y, 1.3), y.atan2(1.3)) < 4.0 || y == 0.0,
                "atan2 {y}"
            );
            assert!(
                ulps(asin(0.4 * x), (0.4 * x).asin()) < 4.0 || x == 0.0,
                "asin {x}"
            );
        }
        assert!(sin_cos(f64::NAN).0.is_nan());
        // Every quadrant and magnitude of the fallback.
        for i in 0..20_000 {
            let a = -3.1 + 6.2 * i as f64 / 20_000.0;
            for r in [1e-3, 1.0, 7.0, 1e6] {
                let (y, x) = (r * a.sin(), r * a.cos());
                let e = (atan2(y, x) - y.atan2(x)).abs();
                assert!(
                    e < 8.0 * f64::EPSILON * y.atan2(x).abs().max(1e-3),
                    "atan2({y}, {x}) off by {e}"
                );
            }
        }
        for (y, x) in [
            (0.0, 0.0),
            (-0.0, 0.0),
            (0.0, -0.0),
            (-0.0, -0.0),
            (1.0, -0.0),
            (-1.0, -0.0),
            (1.0, 0.0),
            (-1.0, 0.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (f64::INFINITY, 1.0),
            (1.0, f64::NEG_INFINITY),
            (f64::INFINITY, f64::INFINITY),
        ] {
            // bits: the sign of a zero result counts
            assert_eq!(
                atan2(y, x).to_bits(),
                f64::atan2(y, x).to_bits(),
                "atan2({y}, {x})"
            );
        }
        assert!(atan2(f64::NAN, 1.0).is_nan());
        assert!((tan(0.3) - 0.3f64.tan()).abs() < 4.0 * f64::EPSILON);
    }
}

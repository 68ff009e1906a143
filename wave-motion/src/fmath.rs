//! Portable elementary functions built only from IEEE-754 `+ − × ÷` and
//! `sqrt`, which are correctly rounded on every conforming platform.
//!
//! `f64::exp`, `ln`, `sin`, `cos` in `std` call the platform's libm, whose
//! last-ulp results differ between operating systems and libm versions. Every
//! number that feeds a synthesised record (spectrum values, discretisation,
//! spreading, phases, RAOs, the phasor recurrence and its re-anchoring) goes
//! through this module instead, so a record is bit-for-bit identical from the
//! seed on any platform with IEEE-754 binary64 arithmetic (Rust does not
//! contract `a*b+c` into FMA, and x86-64/aarch64 use SSE2/NEON, not x87).
//!
//! Accuracy: within about 2 ulp of the correctly rounded result over the
//! ranges used here (checked against `std` in the unit tests), except `ln`
//! near x = 1, where up to 2.66 ulp was measured. `sin_cos`
//! uses a three-part Cody–Waite reduction by π/2 and is accurate for
//! |x| < 1e6 rad; beyond that the error grows with |x|.

#![allow(clippy::excessive_precision)] // fdlibm constants, kept digit for digit

const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1;
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
const INV_LN2: f64 = std::f64::consts::LOG2_E;

/// `x.round()` (half away from zero) from `+ −` only: `f64::round` is a libm
/// call on baseline x86-64 (no SSE4.1), and the argument reductions below
/// call it on every evaluation. Exact for every finite x (|x| ≥ 2^52 is
/// already an integer); the same result as `f64::round` bit for bit.
#[inline]
fn round(x: f64) -> f64 {
    const TWO52: f64 = 4_503_599_627_370_496.0;
    let a = x.abs();
    if a.is_nan() || a >= TWO52 {
        return x; // integral, ±∞ or NaN
    }
    // a + 2^52 rounds to an integer (ties to even); a tie rounded down is
    // corrected upwards (away from zero)
    let mut r = (a + TWO52) - TWO52;
    if r - a == -0.5 {
        r += 1.0;
    }
    r.copysign(x)
}

/// 2^k for integer k in the normal range [-1022, 1023].
fn pow2i(k: i64) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// Portable e^x.
pub fn exp(x: f64) -> f64 {
    if x.abs() < EXP_SERIES_ONLY {
        return exp_series(x);
    }
    exp_reduced(x)
}

/// e^x by the reduction x = k ln2 + r (every x; [`exp`] skips it where
/// k = 0).
fn exp_reduced(x: f64) -> f64 {
    if x.is_nan() {
        return x;
    }
    if x > 709.782_712_893_384 {
        return f64::INFINITY;
    }
    if x < -745.2 {
        return 0.0;
    }
    // x = k ln2 + r, |r| <= ln2/2
    let k = round(x * INV_LN2);
    let r = (x - k * LN2_HI) - k * LN2_LO;
    let p = exp_series(r);
    let k = k as i64;
    if k < -1021 {
        // subnormal result: scale in two steps
        p * pow2i(k + 600) * pow2i(-600)
    } else if k > 1023 {
        p * pow2i(k - 1) * 2.0
    } else {
        p * pow2i(k)
    }
}

/// Largest |x| for which [`exp`] takes its series directly: below it
/// x·log2(e) rounds to k = 0, so the reduction gives r = x exactly and the
/// scale is 2^0 = 1 (the same bits as the general path; 0.34 < ln2/2).
const EXP_SERIES_ONLY: f64 = 0.34;

/// e^r by its Taylor series to r^14 (truncation < 1e-17 for |r| <= 0.35).
#[inline(always)]
fn exp_series(r: f64) -> f64 {
    let mut p = 1.0 / 87_178_291_200.0; // 1/14!
    let inv_fact = [
        1.0 / 6_227_020_800.0,
        1.0 / 479_001_600.0,
        1.0 / 39_916_800.0,
        1.0 / 3_628_800.0,
        1.0 / 362_880.0,
        1.0 / 40_320.0,
        1.0 / 5_040.0,
        1.0 / 720.0,
        1.0 / 120.0,
        1.0 / 24.0,
        1.0 / 6.0,
        0.5,
        1.0,
        1.0,
    ];
    for c in inv_fact {
        p = p * r + c;
    }
    p
}

/// Portable natural logarithm; `ln(0) = -inf`, negative or NaN gives NaN.
/// Up to 2.66 ulp near x = 1 (measured), ≈ 2 ulp elsewhere.
pub fn ln(x: f64) -> f64 {
    if x.is_nan() || x < 0.0 {
        return f64::NAN;
    }
    if x == 0.0 {
        return f64::NEG_INFINITY;
    }
    if x.is_infinite() {
        return x;
    }
    let mut bits = x.to_bits();
    let mut e: i64 = 0;
    if bits >> 52 == 0 {
        // subnormal: scale by 2^54
        bits = (x * 18_014_398_509_481_984.0).to_bits();
        e -= 54;
    }
    e += ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mut m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    if m > std::f64::consts::SQRT_2 {
        m *= 0.5;
        e += 1;
    }
    // ln m = 2 atanh(f), f = (m-1)/(m+1), |f| <= 0.1716
    let f = (m - 1.0) / (m + 1.0);
    let f2 = f * f;
    let mut s = 1.0 / 23.0;
    for d in [21.0, 19.0, 17.0, 15.0, 13.0, 11.0, 9.0, 7.0, 5.0, 3.0, 1.0] {
        s = s * f2 + 1.0 / d;
    }
    let e = e as f64;
    e * LN2_HI + (2.0 * f * s + e * LN2_LO)
}

/// Portable x^y for x > 0 (as `exp(y ln x)`); x = 0 gives 0 for y > 0.
pub fn powf(x: f64, y: f64) -> f64 {
    if x == 0.0 && y > 0.0 {
        return 0.0;
    }
    exp(y * ln(x))
}

const PIO2_1: f64 = 1.570_796_326_734_125_614_17e0;
const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
const PIO2_3: f64 = 2.022_266_248_711_166_455_80e-21;
const PIO2_3T: f64 = 8.478_427_660_368_899_569_97e-32;
const TWO_OVER_PI: f64 = std::f64::consts::FRAC_2_PI;

fn sin_poly(r: f64) -> f64 {
    // Taylor to r^17 on |r| <= pi/4: sin r = r + r^3 q(r^2)
    let r2 = r * r;
    let mut q = 1.0 / 355_687_428_096_000.0; // 1/17!
    for c in [
        -1.0 / 1_307_674_368_000.0,
        1.0 / 6_227_020_800.0,
        -1.0 / 39_916_800.0,
        1.0 / 362_880.0,
        -1.0 / 5_040.0,
        1.0 / 120.0,
        -1.0 / 6.0,
    ] {
        q = q * r2 + c;
    }
    r + r * r2 * q
}

fn cos_poly(r: f64) -> f64 {
    // Taylor to r^18 on |r| <= pi/4
    let r2 = r * r;
    let mut p = -1.0 / 6_402_373_705_728_000.0; // -1/18!
    for c in [
        1.0 / 20_922_789_888_000.0,
        -1.0 / 87_178_291_200.0,
        1.0 / 479_001_600.0,
        -1.0 / 3_628_800.0,
        1.0 / 40_320.0,
        -1.0 / 720.0,
        1.0 / 24.0,
    ] {
        p = p * r2 + c;
    }
    let hr2 = 0.5 * r2;
    (1.0 - hr2) + r2 * r2 * p
}

/// Largest |x| [rad] for which [`sin_cos`] keeps its accuracy (module doc):
/// `PIO2_1` has 31 significant bits, so k·PIO2_1 is exact for |k| < 2²², i.e.
/// |x| < 2²² π/2 ≈ 6.6e6 rad; 1e6 rad is the range the unit test checks
/// (`sin_cos_match_std`, within 2e-15 (1 + 1e-11 |x|) of `std`). Angles given
/// as inputs (the sea's mean direction) are bounded by it.
pub const SIN_COS_MAX_ARG: f64 = 1.0e6;

/// Largest |x| for which [`sin_cos`] takes its series directly: below it
/// x·2/π rounds to k = 0, so the reduction gives r = x exactly and the
/// quadrant is 0 (the same bits as the general path; 0.78 < π/4).
const SIN_COS_SERIES_ONLY: f64 = 0.78;

/// Portable `(sin x, cos x)`.
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() < SIN_COS_SERIES_ONLY {
        // r = x + 0: the reduction's x − (±0)·π/2 (−0 becomes +0 there too)
        let r = x + 0.0;
        return (sin_poly(r), cos_poly(r));
    }
    sin_cos_reduced(x)
}

/// (sin x, cos x) by the reduction by π/2 (every x; [`sin_cos`] skips it
/// where k = 0).
fn sin_cos_reduced(x: f64) -> (f64, f64) {
    if !x.is_finite() {
        return (f64::NAN, f64::NAN);
    }
    let k = round(x * TWO_OVER_PI);
    let r = (((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3) - k * PIO2_3T;
    let (s, c) = (sin_poly(r), cos_poly(r));
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_is_std_round_bit_for_bit() {
        let mut v = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            -1.5,
            2.5,
            -2.5,
            0.49999999999999994,
            -0.49999999999999994,
            4503599627370495.5,
            -4503599627370495.5,
            4503599627370496.0,
            1e300,
            -1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MIN_POSITIVE,
            1e-310,
        ];
        let mut z = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..100_000 {
            z = z
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = (z >> 11) as f64 / (1u64 << 53) as f64;
            v.push((u - 0.5) * 2e3);
            v.push(((u - 0.5) * 2e3).floor() + 0.5); // ties
        }
        for x in v {
            assert_eq!(round(x).to_bits(), x.round().to_bits(), "{x}");
        }
        assert!(round(f64::NAN).is_nan());
    }

    fn rel(a: f64, b: f64) -> f64 {
        if b == 0.0 {
            a.abs()
        } else {
            ((a - b) / b).abs()
        }
    }

    /// The direct series where the reduction has k = 0 are the reduced
    /// path's bits (random arguments, the thresholds' neighbours, ±0).
    #[test]
    fn series_only_paths_are_the_reduced_bits() {
        let mut state = 0x853c_49e6_748f_ea9bu64;
        let mut args = vec![
            0.0,
            -0.0,
            1e-300,
            -5e-324,
            EXP_SERIES_ONLY,
            SIN_COS_SERIES_ONLY,
        ];
        for t in [EXP_SERIES_ONLY, SIN_COS_SERIES_ONLY] {
            args.extend([t.next_down(), -t.next_down(), -t]);
        }
        for _ in 0..2_000_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            args.push(1.6 * u - 0.8);
            args.push((u * 60.0 - 58.0).exp2().copysign(u - 0.5));
        }
        for x in args {
            assert_eq!(exp(x).to_bits(), exp_reduced(x).to_bits(), "exp({x:e})");
            let (a, b) = (sin_cos(x), sin_cos_reduced(x));
            assert_eq!(
                (a.0.to_bits(), a.1.to_bits()),
                (b.0.to_bits(), b.1.to_bits()),
                "sin_cos({x:e})"
            );
        }
    }

    #[test]
    fn exp_ln_match_std() {
        let mut x = -700.0;
        while x < 700.0 {
            assert!(rel(exp(x), x.exp()) < 5e-16, "exp({x})");
            x += 0.137;
        }
        let mut y = 1e-300;
        while y < 1e300 {
            assert!(
                (ln(y) - y.ln()).abs() <= 4e-16 * y.ln().abs().max(1.0),
                "ln({y})"
            );
            y *= 1.37;
        }
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(ln(1.0), 0.0);
        assert!(ln(-1.0).is_nan());
    }

    #[test]
    fn sin_cos_match_std() {
        let mut x = -2.0e5;
        while x < 2.0e5 {
            let (s, c) = sin_cos(x);
            assert!(
                (s - x.sin()).abs() < 2e-15 * (1.0 + x.abs() * 1e-11),
                "sin({x})"
            );
            assert!(
                (c - x.cos()).abs() < 2e-15 * (1.0 + x.abs() * 1e-11),
                "cos({x})"
            );
            x += 0.3711;
        }
        // up to SIN_COS_MAX_ARG (and its ends)
        for i in 0..=20_000 {
            for x in [
                SIN_COS_MAX_ARG - 37.1 * i as f64,
                -SIN_COS_MAX_ARG + 41.3 * i as f64,
                4.0e5 + 29.9 * i as f64,
            ] {
                let (s, c) = sin_cos(x);
                let tol = 2e-15 * (1.0 + x.abs() * 1e-11);
                assert!((s - x.sin()).abs() < tol, "sin({x})");
                assert!((c - x.cos()).abs() < tol, "cos({x})");
            }
        }
    }
}

//! How a number is shown in an error message: the shortest text that reads
//! back to the same f64 (Rust's `{}` and `{:e}` both are), in plain decimal
//! for magnitudes in [1e-4, 1e9) and zero, in exponent form outside
//! (`1e300`, `1e-300`, `-2.5e-7`) — Rust's `{}` alone writes 1e300 as 301
//! digits and 1e-300 as a 302-character decimal. Every range error of the
//! workspace (parameters, sea, aircraft, the offshore inputs) shows its
//! value through [`Shown`]; `NaN`, `inf` and `-inf` as `{}` writes them.

use std::fmt;

/// Smallest magnitude shown in plain decimal (assumed, readability).
pub const PLAIN_MIN: f64 = 1e-4;
/// Magnitudes from here on are shown in exponent form (assumed, readability).
pub const PLAIN_MAX: f64 = 1e9;

/// A number as error messages show it (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shown(pub f64);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if !a.is_finite() || a == 0.0 || (PLAIN_MIN..PLAIN_MAX).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// [`Shown`] as a `String`.
pub fn shown(v: f64) -> String {
    Shown(v).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiny_and_huge_values_are_short_and_round_trip() {
        for (v, s) in [
            (1e-300, "1e-300"),
            (1e300, "1e300"),
            (-1e300, "-1e300"),
            (f64::MIN_POSITIVE, "2.2250738585072014e-308"),
            (5e-324, "5e-324"),
            (f64::MAX, "1.7976931348623157e308"),
            (2.5e-7, "2.5e-7"),
            (1e9, "1e9"),
            (123456789.5, "123456789.5"),
            (1e-4, "0.0001"),
            (0.1, "0.1"),
            (-2.0, "-2"),
            (0.0, "0"),
            (-0.0, "-0"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(shown(v), s, "{v:?}");
            if v.is_finite() {
                assert_eq!(s.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{s}");
            }
        }
        // never long: at most the 17 significant digits, sign, point, exponent
        for k in -330..=308 {
            for m in [1.0, 1.2345678901234567, 9.999999999999999] {
                let v = m * 10f64.powi(k);
                let s = shown(v);
                assert!(s.len() <= 24, "{v:e}: {s}");
                if v.is_finite() && v != 0.0 {
                    assert_eq!(s.parse::<f64>().unwrap(), v, "{s}");
                }
            }
        }
    }
}

//! The one error type: a named field outside its allowed range.

use elektrail_model::number::Shown;

/// A value outside its allowed range: names the field, the value and the range.
///
/// Also used for a state that became non-finite during a step
/// (`field = "state.vel"`, `allowed = "finite"`).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("`{field}` = {} is invalid: allowed {allowed}", elektrail_model::number::Shown(*.value))]
pub struct AircraftError {
    /// Dotted field name, as in the serialised configuration.
    pub field: String,
    /// The rejected value (the first offending component of a vector).
    pub value: f64,
    /// The allowed range, in words.
    pub allowed: String,
}

impl AircraftError {
    pub(crate) fn new(field: &str, value: f64, allowed: &str) -> Self {
        Self {
            field: field.to_string(),
            value,
            allowed: allowed.to_string(),
        }
    }
}

/// `Ok` if `lo <= value <= hi` and finite, else the named error.
#[inline]
pub(crate) fn check_range(field: &str, value: f64, lo: f64, hi: f64) -> Result<(), AircraftError> {
    // finite bounds (the usual constants: folded) imply a finite value
    let finite = (lo.is_finite() && hi.is_finite()) || value.is_finite();
    if value >= lo && value <= hi && finite {
        Ok(())
    } else {
        Err(range_error(field, value, lo, hi))
    }
}

#[cold]
fn range_error(field: &str, value: f64, lo: f64, hi: f64) -> AircraftError {
    AircraftError::new(field, value, &format!("[{}, {}]", Shown(lo), Shown(hi)))
}

/// `Ok` if `lo < value <= hi` and finite, else the named error.
pub(crate) fn check_pos(field: &str, value: f64, hi: f64) -> Result<(), AircraftError> {
    if value.is_finite() && value > 0.0 && value <= hi {
        Ok(())
    } else {
        Err(AircraftError::new(
            field,
            value,
            &format!("(0, {}]", Shown(hi)),
        ))
    }
}

/// `Ok` if every component is finite with magnitude ≤ `max_norm` (finite;
/// compared squared: a NaN or ±∞ component makes |v|² NaN or ∞, which fails
/// too).
#[inline]
pub(crate) fn check_vec(
    field: &str,
    v: &nalgebra::Vector3<f64>,
    max_norm: f64,
) -> Result<(), AircraftError> {
    if v.norm_squared() <= max_norm * max_norm && max_norm.is_finite() {
        Ok(())
    } else {
        Err(vec_error(field, v, max_norm))
    }
}

#[cold]
fn vec_error(field: &str, v: &nalgebra::Vector3<f64>, max_norm: f64) -> AircraftError {
    if let Some(bad) = v.iter().find(|c| !c.is_finite()) {
        return AircraftError::new(field, *bad, "finite components");
    }
    AircraftError::new(field, v.norm(), &format!("magnitude ≤ {}", Shown(max_norm)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    /// Non-finite values and components are refused whatever the bounds;
    /// finite ones by their range (the checks' short forms).
    #[test]
    fn checks_refuse_non_finite_and_out_of_range() {
        let inf = f64::INFINITY;
        for v in [f64::NAN, inf, -inf] {
            assert!(check_range("x", v, -1.0, 1.0).is_err());
            assert!(check_range("x", v, -inf, inf).is_err(), "{v}");
            assert!(check_range("x", v, 0.0, inf).is_err(), "{v}");
            for i in 0..3 {
                let mut w = Vector3::new(0.5, -0.5, 0.25);
                w[i] = v;
                let e = check_vec("w", &w, 10.0).unwrap_err();
                assert_eq!(e.allowed, "finite components");
                assert!(e.value.is_nan() || e.value == v);
            }
        }
        assert!(check_range("x", 1.0, -1.0, 1.0).is_ok());
        assert!(check_range("x", -1.0, -1.0, 1.0).is_ok());
        assert!(check_range("x", 1.0f64.next_up(), -1.0, 1.0).is_err());
        assert!(check_range("x", 1e300, 0.0, inf).is_ok());
        assert!(check_range("x", -1e300, -inf, 0.0).is_ok());
        // |v|² overflows for a huge finite component: refused by magnitude
        let e = check_vec("w", &Vector3::new(1e200, 0.0, 0.0), 10.0).unwrap_err();
        assert!(e.allowed.starts_with("magnitude"), "{}", e.allowed);
        assert!(check_vec("w", &Vector3::new(3.0, 4.0, 0.0), 5.0).is_ok());
        assert!(check_vec("w", &Vector3::new(3.0, 4.0, 1e-3), 5.0).is_err());
        assert!(check_vec("w", &Vector3::zeros(), 0.0).is_ok());
    }
}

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
    if value.is_finite() && value >= lo && value <= hi {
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

/// `Ok` if every component is finite with magnitude ≤ `max_norm`.
#[inline]
pub(crate) fn check_vec(
    field: &str,
    v: &nalgebra::Vector3<f64>,
    max_norm: f64,
) -> Result<(), AircraftError> {
    let (x, y, z) = (v.x, v.y, v.z);
    if x.is_finite() && y.is_finite() && z.is_finite() && v.norm() <= max_norm {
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

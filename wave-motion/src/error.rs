//! Error type of the crate: every rejected input names the field and the allowed range.

use thiserror::Error;

/// Errors returned by constructors and importers of this crate.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum WaveError {
    /// A numeric parameter is outside its allowed range (or is NaN / infinite).
    #[error("invalid {field} = {}: allowed {allowed}", elektrail_model::number::Shown(*.value))]
    InvalidParameter {
        /// Name of the parameter, e.g. `"hs"` or `"gamma"`.
        field: &'static str,
        /// The rejected value.
        value: f64,
        /// Human-readable allowed range, e.g. `"1 <= gamma <= 10"`.
        allowed: &'static str,
    },
    /// A table (CSV) could not be parsed or is inconsistent.
    #[error("{source_name}: {message}")]
    Table {
        /// File name or other description of the table.
        source_name: String,
        /// What is wrong, including the line number where known.
        message: String,
    },
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, WaveError>;

/// Rejects non-finite values and values that fail `ok`.
pub(crate) fn check(
    field: &'static str,
    value: f64,
    allowed: &'static str,
    ok: bool,
) -> Result<f64> {
    if value.is_finite() && ok {
        Ok(value)
    } else {
        Err(WaveError::InvalidParameter {
            field,
            value,
            allowed,
        })
    }
}

/// `value > 0` and finite.
pub(crate) fn positive(field: &'static str, value: f64, allowed: &'static str) -> Result<f64> {
    check(field, value, allowed, value > 0.0)
}

/// `lo <= value <= hi` and finite.
pub(crate) fn in_range(
    field: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    allowed: &'static str,
) -> Result<f64> {
    check(field, value, allowed, value >= lo && value <= hi)
}

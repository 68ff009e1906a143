//! Errors: bad input names the field, the value and the allowed range. A
//! landing that fails is not an error (it is a record with `result = failed`).
//! Numbers are shown by [`Shown`] (shortest round-trip, exponent form
//! outside 1e-4…1e9), as in every range error of the workspace.

pub use elektrail_model::number::Shown;

/// Why a landing or take-off could not be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum OffshoreError {
    /// An input outside its allowed range.
    #[error("`{field}` = {value} is invalid: allowed {allowed}")]
    Input {
        /// Dotted field name in [`crate::LandingInputs`] / [`crate::LaunchInputs`].
        field: String,
        /// The rejected value, formatted.
        value: String,
        /// The allowed range, in words.
        allowed: String,
    },
    /// The carriage model rejected its configuration or failed.
    #[error("carriage model: {0}")]
    Model(String),
    /// The sea state or platform was rejected.
    #[error("sea state: {0}")]
    Sea(String),
    /// The aircraft, wind, navigation or tether configuration was rejected.
    #[error("aircraft: {0}")]
    Aircraft(String),
    /// The aircraft model refused the state a sample asks it to fly from or
    /// flew into: no trimmed glide exists in the mean wind drawn at the
    /// approach start (field `mean_wind`); an approach, release or climb-out
    /// state outside its envelope or non-finite (e.g. `state.alpha`). Raised
    /// only after the inputs were validated (so the configuration checks
    /// these calls repeat cannot be the cause): a property of the sample. A
    /// campaign counts it as a failed sample named by the field
    /// (`approach_wind` for `mean_wind`, else `approach_refused:FIELD` /
    /// `takeoff_refused:FIELD`); a single `land`/`launch` reports it as an
    /// error.
    #[error("aircraft: {0}")]
    Refused(elektrail_aircraft::AircraftError),
}

impl OffshoreError {
    /// An [`OffshoreError::Aircraft`] error from any displayable one.
    pub(crate) fn aircraft(e: impl std::fmt::Display) -> Self {
        Self::Aircraft(e.to_string())
    }

    /// An [`OffshoreError::Model`] error from any displayable one.
    pub(crate) fn model(e: impl std::fmt::Display) -> Self {
        Self::Model(e.to_string())
    }

    /// An [`OffshoreError::Input`] error (an f64 `value`: pass [`Shown`]).
    pub fn input(field: &str, value: impl std::fmt::Display, allowed: &str) -> Self {
        OffshoreError::Input {
            field: field.to_string(),
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
    }
}

/// Check `lo <= v <= hi` (or `lo < v` when `lo_open`), finite.
pub(crate) fn check(
    field: &str,
    v: f64,
    lo: f64,
    hi: f64,
    lo_open: bool,
    words: &str,
) -> Result<(), OffshoreError> {
    check_lazy(
        || field.to_string(),
        v,
        lo,
        hi,
        lo_open,
        || words.to_string(),
    )
}

/// [`check`] with the field's name and the allowed range built only when
/// the check fails (validation runs once per landing in campaigns: no
/// formatting or allocation on the way through).
pub(crate) fn check_lazy(
    field: impl FnOnce() -> String,
    v: f64,
    lo: f64,
    hi: f64,
    lo_open: bool,
    words: impl FnOnce() -> String,
) -> Result<(), OffshoreError> {
    let ok = v.is_finite() && (if lo_open { v > lo } else { v >= lo }) && v <= hi;
    if ok {
        Ok(())
    } else {
        Err(OffshoreError::input(&field(), Shown(v), &words()))
    }
}

//! # wave-motion
//!
//! From a sea state to the platform's motion to the rail's kinematics,
//! reproducibly (bit-for-bit from a seed) and fast. SI units throughout;
//! angular frequency ω [rad/s] everywhere.
//!
//! * [`spectrum`]: JONSWAP / Pierson–Moskowitz (DNV-RP-C205 §3.5.5), tabulated spectra.
//! * [`spreading`]: cos-2s directional spreading, equal-energy direction bins.
//! * [`synthesis`]: seeded random-phase synthesis, phasor-recurrence evaluation.
//! * [`rao`]: complex RAOs — parametric mass–spring–damper modes and CSV tables.
//! * [`hydro`]: BEM hydrodynamic databases (added mass, damping, excitation, mooring,
//!   viscous damping) and the RAO tables they give; the presets' tables.
//! * [`platform`]: presets and [`PlatformMotion`], the stepping API.
//! * [`deck`]: deck-point and rail kinematics (`deck.pitch`, `deck.accel_along`, `deck.accel_normal`).
//! * [`stats`]: spectral moments, Hs, Tz, Tp, significant rates, crossing rates, Welch PSD.
//! * [`spectral_fit`]: Tp (and γ) of a record by a JONSWAP/PM least-squares fit to its Welch PSD.
//! * [`validity`]: DNV-RP-C205 limiting steepness, small-angle range of the linear model.
//! * [`fmath`]: portable exp/ln/sin/cos used on the synthesis path.
//!
//! ```
//! use wave_motion::{PlatformMotion, PlatformMotionConfig, PlatformPreset, RailConfig};
//!
//! let mut cfg = PlatformMotionConfig::preset(2.5, 8.0, PlatformPreset::SemiSub, 11)?;
//! cfg.rail = RailConfig { x_m: 20.0, y_m: 0.0, z_m: 15.0, axis_heading_rad: 0.0 };
//! let motion = PlatformMotion::new(cfg)?;
//!
//! // Arbitrary-time evaluation (what an FMU doStep or a coupling calls):
//! let k = motion.sample(12.3);
//! let (pitch, along, normal) = (k.rail.pitch_rad, k.rail.accel_along, k.rail.accel_normal);
//! assert!(pitch.abs() < 0.5 && along.is_finite() && normal.is_finite());
//!
//! // Long records: phasor recurrence, same values to round-off.
//! let series = motion.time_series(0.0, 0.1, 200)?;
//! assert!((series[123].motion.disp[2] - motion.sample(12.3).motion.disp[2]).abs() < 1e-9);
//! # Ok::<(), wave_motion::WaveError>(())
//! ```

pub mod complex;
pub mod deck;
pub mod error;
pub mod fmath;
pub mod hydro;
pub mod platform;
pub mod rao;
pub mod spectral_fit;
pub mod spectrum;
pub mod spreading;
pub mod stats;
pub mod synthesis;
mod table;
pub mod validity;

pub use complex::Complex;
pub use deck::{rail_kinematics, rail_kinematics_sc, RailConfig, RailKinematics, RigidMotion};
pub use error::{Result, WaveError};
pub use hydro::{HydroDb, Mat6, RaoGridOptions};
pub use platform::{
    response_moments, DeckKinematics, MotionSeries, PlatformMotion, PlatformMotionConfig,
    PlatformPreset, RigidSeries,
};
pub use rao::{
    box_heave_factor, box_slope_factor, Dof, ParametricMode, ParametricPlatform, RaoSet, RaoTable,
    ResponseModel, G,
};
pub use spectral_fit::{fit_jonswap, fit_jonswap_record, FitOptions, JonswapFit};
pub use spectrum::{dnv_gamma, Jonswap, Normalisation, Spectrum, TabulatedSpectrum};
pub use spreading::CosineSpreading;
pub use stats::{RunningStats, SeriesStats, SpectralMoments};
pub use synthesis::{
    EnergyGrid, FrequencyMode, PhasorSynth, SeaState, SynthesisConfig, WaveComponent, WaveField,
};

//! Inputs of one landing or take-off, and how the one seed splits.

use elektrail_aircraft::{
    AircraftParams, AutopilotConfig, DispersionSigma, NavConfig, TetherLaw, WindConfig,
};
use elektrail_model::Parameters;
use serde::{Deserialize, Serialize};
use wave_motion::PlatformMotionConfig;

use crate::criteria::Tolerances;
use crate::error::{check, OffshoreError};
use crate::interface::InterfaceConfig;

/// The final approach: aircraft, autopilot, where it starts, how it is dispersed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ApproachSetup {
    /// Initial distance before the capture point [m]. Default 200 m (8 s at
    /// 25 m/s, assumed): with the default dispersion (σ_y 2 m, σ heading 3°)
    /// and the autopilot's lateral gain (k_y 0.25 /s) a 120 m final left the
    /// lateral offset beyond the interface's reach in 8 of 50 calm-sea landings.
    pub distance_m: f64,
    /// σ of the initial dispersion (drawn from the landing's seed).
    pub dispersion: DispersionSigma,
    /// Autopilot targets and gains.
    pub autopilot: AutopilotConfig,
    /// The aircraft (AP3-like defaults).
    pub aircraft: AircraftParams,
}

impl Default for ApproachSetup {
    fn default() -> Self {
        Self {
            distance_m: 200.0,
            dispersion: DispersionSigma::default(),
            autopilot: AutopilotConfig::default(),
            aircraft: AircraftParams::default(),
        }
    }
}

/// Where the tether's ground station is: a deck point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TetherAnchor {
    /// Rail coordinate x of the ground station [m]. Assumed 0: the rail's
    /// start, behind the capture zone (the paper, §2.1, leads the tether
    /// through the carriage to a fixed ground generator; its place is open).
    pub rail_x_m: f64,
    /// Height of the anchor above the rail [m]. Assumed 0.
    pub height_m: f64,
}

impl Default for TetherAnchor {
    fn default() -> Self {
        Self {
            rail_x_m: 0.0,
            height_m: 0.0,
        }
    }
}

/// Time steps and tolerances of the coupling (see the convergence tests).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Coupling {
    /// Aircraft step on the approach until the release is planned (≥ 2 s
    /// before the predicted window) [s].
    pub dt_approach_s: f64,
    /// Aircraft/coupling step from the release planning on, outside the window [s].
    pub dt_s: f64,
    /// Coupling step inside the synchronisation window [s].
    pub dt_window_s: f64,
    /// Carriage coupling step outside the window [s] (deck and wind held at
    /// the interval's midpoint).
    pub dt_rail_s: f64,
    /// Relative tolerance of the carriage integrator.
    pub rtol: f64,
    /// Spacing of the deck-motion synthesis nodes [s].
    pub deck_node_s: f64,
    /// Longest simulated time [s] (a bound, not a physical limit).
    pub t_max_s: f64,
}

impl Default for Coupling {
    fn default() -> Self {
        Self {
            dt_approach_s: 0.04,
            dt_s: 0.02,
            dt_window_s: 0.005,
            dt_rail_s: 0.05,
            rtol: 1e-6,
            deck_node_s: 0.2,
            t_max_s: 120.0,
        }
    }
}

/// Most coupling steps a landing may be asked for, t_max_s over the smallest
/// step (assumed bound: 20× the fine reference's 2.4e5; a trace of 5e6 rows
/// is ≈ 0.7 GB). A replayed file can set any coupling; without the bound
/// `t_max_s` 600 s at 1e-5 s steps would be 6e7 steps.
pub const MAX_COUPLING_STEPS: f64 = 5e6;

/// Where the landing is in its step schedule: the carriage-side state the
/// landing's coupling step depends on ([`Coupling::step_at`]). The landing's
/// controller reports it (`LandingController::schedule`); ElektRail.fmu's
/// landing mode outputs it (`landing.planned`, `landing.fine_from`,
/// `landing.window_end`) so that UavApproach.fmu steps its aircraft on the
/// landing's own grid by the same rule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepSchedule {
    /// The release has been planned (the first stroke plan exists).
    pub planned: bool,
    /// The fine window steps start here [s] (+∞ until the release).
    pub fine_from_s: f64,
    /// The synchronisation window ends here [s] (+∞ until it has opened).
    pub window_end_s: f64,
}

impl Default for StepSchedule {
    /// The approach: no plan, no window (every step is `dt_approach_s`).
    fn default() -> Self {
        Self {
            planned: false,
            fine_from_s: f64::INFINITY,
            window_end_s: f64::INFINITY,
        }
    }
}

impl Coupling {
    /// A fine reference: 2 ms / 0.5 ms / 2 ms steps, rtol 1e-10, deck at full rate.
    pub fn reference() -> Self {
        Self {
            dt_approach_s: 0.002,
            dt_s: 0.002,
            dt_window_s: 0.0005,
            dt_rail_s: 0.002,
            rtol: 1e-10,
            deck_node_s: 0.0,
            t_max_s: 120.0,
        }
    }

    /// The landing's coupling step from time `t` [s] in schedule `s`: the
    /// approach step until the release is planned, the planned step until
    /// the fine window steps (shortened to end at the window's end), the rail
    /// step after the window. The one rule `land` (through
    /// `LandingController::step_size`) and UavApproach.fmu step on.
    pub fn step_at(&self, t: f64, s: &StepSchedule) -> f64 {
        let window_end = s.window_end_s;
        let fine = t >= s.fine_from_s - 1e-12 && t < window_end - 1e-12;
        let after_window = t >= window_end - 1e-12;
        if fine {
            self.dt_window_s.min(window_end - t).max(1e-6)
        } else if !s.planned {
            self.dt_approach_s
        } else if after_window {
            self.dt_rail_s
        } else {
            self.dt_s
        }
    }

    pub fn validate(&self) -> Result<(), OffshoreError> {
        check(
            "coupling.dt_approach_s",
            self.dt_approach_s,
            1e-5,
            0.1,
            false,
            "[1e-5, 0.1] s",
        )?;
        check(
            "coupling.dt_rail_s",
            self.dt_rail_s,
            1e-5,
            0.1,
            false,
            "[1e-5, 0.1] s",
        )?;
        check(
            "coupling.dt_s",
            self.dt_s,
            1e-5,
            0.05,
            false,
            "[1e-5, 0.05] s",
        )?;
        check(
            "coupling.dt_window_s",
            self.dt_window_s,
            1e-5,
            self.dt_s,
            false,
            "[1e-5, coupling.dt_s] s",
        )?;
        check(
            "coupling.rtol",
            self.rtol,
            1e-12,
            1e-3,
            false,
            "[1e-12, 1e-3]",
        )?;
        check(
            "coupling.deck_node_s",
            self.deck_node_s,
            0.0,
            0.5,
            false,
            "[0, 0.5] s (0 = synthesise at every step)",
        )?;
        check(
            "coupling.t_max_s",
            self.t_max_s,
            1.0,
            600.0,
            false,
            "[1, 600] s",
        )?;
        // the steps a landing may take, and so its time and trace rows
        // (≈ 140 B each): bounded now that inputs can come from a file
        let h_min = self.dt_approach_s.min(self.dt_s).min(self.dt_window_s);
        check(
            "coupling.t_max_s",
            self.t_max_s,
            1.0,
            MAX_COUPLING_STEPS * h_min,
            false,
            "t_max_s / min(dt_approach_s, dt_s, dt_window_s) <= 5e6 steps",
        )
    }
}

/// Largest sea-state start time [`LandingInputs::t_sea_start_s`] accepted [s]
/// (11.6 days of sea; assumed, far beyond any record length). PlatformMotion.fmu's
/// `sea.t_start` declares the same range.
pub const T_SEA_START_MAX_S: f64 = 1e6;

/// Everything one landing needs besides its seed. `Default` = the paper's
/// system on fixed ground in calm air, the slack tether, ideal-ish navigation.
///
/// Serialised in every record (`inputs`) and read back by
/// [`crate::replay`]: a field missing from the input takes its `Default`
/// value (a record written before a field was added replays as it ran if the
/// new field's default is the old behaviour), an unknown field is an error;
/// the types with constructor invariants (spectra, spreading, RAO tables,
/// the platform configuration) are checked by their constructors on the way
/// in, the rest by [`LandingInputs::validate`] (the check [`crate::land`]
/// makes).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LandingInputs {
    /// Carriage + BLLS parameters (Tables 4–7).
    pub params: Parameters,
    /// Sea state and platform (its `rail` is the capture zone on the deck; its
    /// synthesis seed is replaced by the one derived from the landing's seed).
    /// `None` = fixed ground.
    pub sea: Option<PlatformMotionConfig>,
    /// Sea-state time of the landing's t = 0 [s] (which waves it meets), ≥ 0.
    pub t_sea_start_s: f64,
    /// Mean wind, shear, turbulence, gust.
    pub wind: WindConfig,
    /// Tether tension law (default slack).
    pub tether: TetherLaw,
    /// The tether's ground station.
    pub tether_anchor: TetherAnchor,
    /// Navigation sensor the synchronisation uses.
    pub nav: NavConfig,
    /// Capture tolerances.
    pub tolerances: Tolerances,
    /// Interface geometry and actuators.
    pub interface: InterfaceConfig,
    /// The final approach.
    pub approach: ApproachSetup,
    /// Rail length [m]; `None` = this model's fixed-ground system length (eq. 30).
    pub rail_length_m: Option<f64>,
    /// Position of the waiting deceleration trolley x_br,i [m]; `None` = the
    /// model's default (both operations fit on fixed ground).
    pub x_br_i: Option<f64>,
    /// Steps and tolerances.
    pub coupling: Coupling,
}

impl Default for LandingInputs {
    fn default() -> Self {
        Self {
            params: Parameters::default(),
            sea: None,
            t_sea_start_s: 0.0,
            wind: WindConfig::default(),
            tether: TetherLaw::default(),
            tether_anchor: TetherAnchor::default(),
            nav: NavConfig::default(),
            tolerances: Tolerances::default(),
            interface: InterfaceConfig::default(),
            approach: ApproachSetup::default(),
            rail_length_m: None,
            x_br_i: None,
            coupling: Coupling::default(),
        }
    }
}

impl LandingInputs {
    /// Calm, fixed ground, no turbulence, no dispersion, perfect navigation:
    /// the case that must reproduce the fixed-ground `Run`.
    pub fn calm_ideal() -> Self {
        let mut s = Self::default();
        s.approach.dispersion = DispersionSigma {
            x_m: 0.0,
            y_m: 0.0,
            z_m: 0.0,
            speed_m_s: 0.0,
            heading_rad: 0.0,
        };
        s.nav = NavConfig {
            sigma_pos_h_m: 0.0,
            sigma_pos_v_m: 0.0,
            sigma_vel_m_s: 0.0,
            latency_s: 0.0,
            rate_hz: 100.0,
            sigma_yaw_rad: 0.0,
        };
        s
    }

    /// Check everything (errors name the field and the allowed range).
    pub fn validate(&self) -> Result<(), OffshoreError> {
        self.params.validate().map_err(|e| {
            OffshoreError::input(&format!("params.{}", e.field), e.value, &e.allowed)
        })?;
        check(
            "params.t_sync",
            self.params.t_sync,
            0.0,
            5.0,
            true,
            "(0, 5] s (the synchronisation window)",
        )?;
        check(
            "t_sea_start_s",
            self.t_sea_start_s,
            0.0,
            T_SEA_START_MAX_S,
            false,
            "[0, 1e6] s",
        )?;
        if let Some(sea) = &self.sea {
            validate_sea(sea)?;
        }
        self.wind
            .validate()
            .map_err(|e| OffshoreError::Aircraft(format!("wind: {e}")))?;
        self.nav
            .validate()
            .map_err(|e| OffshoreError::Aircraft(format!("nav: {e}")))?;
        self.tether
            .validate()
            .map_err(|e| OffshoreError::Aircraft(format!("tether: {e}")))?;
        check(
            "tether_anchor.rail_x_m",
            self.tether_anchor.rail_x_m,
            -1e3,
            1e3,
            false,
            "[-1000, 1000] m",
        )?;
        check(
            "tether_anchor.height_m",
            self.tether_anchor.height_m,
            -100.0,
            100.0,
            false,
            "[-100, 100] m",
        )?;
        self.tolerances.validate()?;
        self.interface.validate()?;
        check(
            "approach.distance_m",
            self.approach.distance_m,
            30.0,
            5000.0,
            false,
            "[30, 5000] m",
        )?;
        self.approach
            .dispersion
            .validate()
            .map_err(|e| OffshoreError::Aircraft(e.to_string()))?;
        self.approach
            .aircraft
            .validate()
            .map_err(|e| OffshoreError::Aircraft(e.to_string()))?;
        self.approach
            .autopilot
            .validate(&self.approach.aircraft)
            .map_err(|e| OffshoreError::Aircraft(e.to_string()))?;
        if let Some(l) = self.rail_length_m {
            check("rail_length_m", l, 1.0, 1000.0, false, "[1, 1000] m")?;
        }
        if let Some(x) = self.x_br_i {
            check("x_br_i", x, 0.0, 1000.0, true, "(0, 1000] m")?;
        }
        self.coupling.validate()
    }
}

/// The sea configuration's numbers that the landing relies on.
pub(crate) fn validate_sea(sea: &PlatformMotionConfig) -> Result<(), OffshoreError> {
    if let wave_motion::Spectrum::Jonswap(j) = &sea.sea.spectrum {
        check("sea.hs_m", j.hs(), 0.0, 30.0, true, "(0, 30] m")?;
        check("sea.tp_s", j.tp(), 0.0, 40.0, true, "(0, 40] s")?;
    }
    check(
        "sea.rail.x_m",
        sea.rail.x_m,
        -1e3,
        1e3,
        false,
        "[-1000, 1000] m",
    )?;
    check(
        "sea.rail.z_m",
        sea.rail.z_m,
        -1e3,
        1e3,
        false,
        "[-1000, 1000] m",
    )?;
    Ok(())
}

/// The one u64 seed of a landing, split into independent streams by
/// SplitMix64 (Steele, Lea & Flood 2014) of `seed ⊕ (stream · φ₆₄)`: the sea
/// phases, the turbulence, the navigation noise and the initial dispersion.
/// The same seed gives the same streams on any machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Seeds {
    pub sea: u64,
    pub turbulence: u64,
    pub nav: u64,
    pub dispersion: u64,
}

fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Seeds {
    /// Streams 1 (sea), 2 (turbulence), 3 (nav), 4 (dispersion) of `seed`.
    pub fn split(seed: u64) -> Self {
        let s = |k: u64| splitmix64(seed ^ k.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        Self {
            sea: s(1),
            turbulence: s(2),
            nav: s(3),
            dispersion: s(4),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The landing's step rule: approach until planned, the planned step,
    /// the window step from `fine_from` (shortened to end at the window's
    /// end), the rail step after the window.
    #[test]
    fn step_schedule_rule() {
        let c = Coupling::default();
        let mut s = StepSchedule::default();
        assert_eq!(c.step_at(3.0, &s), c.dt_approach_s);
        s.planned = true;
        assert_eq!(c.step_at(3.0, &s), c.dt_s);
        s.fine_from_s = 7.8;
        assert_eq!(c.step_at(7.78, &s), c.dt_s);
        assert_eq!(c.step_at(7.8, &s), c.dt_window_s);
        s.window_end_s = 8.002;
        assert!(
            (c.step_at(8.0, &s) - 0.002).abs() < 1e-12,
            "shortened to the end"
        );
        assert_eq!(c.step_at(8.002, &s), c.dt_rail_s);
        // within 1e-12 s of the end: after the window; a short remainder is at least 1 µs
        assert_eq!(c.step_at(8.002 - 1e-13, &s), c.dt_rail_s);

        assert_eq!(c.step_at(8.002 - 1e-7, &s), 1e-6);
    }

    #[test]
    fn seeds_are_distinct_and_stable() {
        let a = Seeds::split(7);
        assert_eq!(a, Seeds::split(7));
        let v = [a.sea, a.turbulence, a.nav, a.dispersion];
        for i in 0..4 {
            for j in 0..i {
                assert_ne!(v[i], v[j]);
            }
        }
        assert_ne!(Seeds::split(8).sea, a.sea);
        // pinned: a change of the derivation changes every campaign's samples
        assert_eq!(splitmix64(0), 0xE220_A839_7B1D_CDAF);
    }
}

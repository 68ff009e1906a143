//! AP3-like aircraft parameters (mass, wing, aerodynamic polar, propulsion,
//! response times, limits) with their sources.
//!
//! Aerodynamics: the Ampyx **AP2** identification of Licitra et al. (2019), in
//! the form the awebox project carries it (`awebox/opts/kite_data/ampyx_data.py`,
//! `aero()`: control-frame force coefficients
//! C_X = −0.0293 + 0.4784 α + 2.5549 α², C_Z = −0.5526 − 5.0676 α + 5.7736 α²
//! (awebox lists the α-coefficients as `[0.4784, 2.5549]` and
//! `[-5.0676, 5.7736]`, which its `collect_contributions` evaluates as a
//! polynomial in α), valid for −6° ≤ α ≤ 9°; cited there as Malz et al.,
//! *Renewable Energy* 2019), turned into wind-axis coefficients
//! C_L = −C_Z cos α + C_X sin α, C_D = −C_X cos α − C_Z sin α.
//! C_L(α) is curved (the α² term): the linear C_L = C_L0 + C_Lα α used here
//! is the least-squares fit over −3° … 6° (the approach's trim, flare and gust
//! band; max. error 0.023 there, 0.063 for a fit over the whole −6° … 9°),
//! held within [C_L,min, C_L,max] = [C_L(−6°), C_L(9°)] = [−0.036, 1.208] of
//! the curve (so the usable C_L and the stall speed, 17.1 m/s at 317 kg, are
//! the data's; the α at which C_L,max is reached, 8.0° instead of 9°, is the
//! fit's). Drag: C_D = C_D0 + k (C_L − C_L,md)² fitted over −6° … 9°
//! (max. error 6·10⁻⁴). (Until review 13, finding 3, the α² term of C_Z was
//! dropped: C_L0 0.5536, C_Lα 5.049, C_L,max 1.349, C_L,min 0.027, stall
//! 16.2 m/s.)
//! The dimensionless coefficients are carried over to the AP3 unscaled
//! (assumed geometric similarity: the AP2's aspect ratio 5.5²/3 = 10.1, the AP3's
//! 12 m span (Wind Power NL, 19 May 2021) on the paper's 14.4 m² gives 10.0;
//! Reynolds-number effects ignored).

use serde::{Deserialize, Serialize};

use crate::error::{check_pos, check_range, AircraftError};

/// Parameters of the point-mass aircraft. SI units, angles in rad.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AircraftParams {
    /// Mass m_uav [kg]. Paper Table 5: 317 kg.
    pub m: f64,
    /// Wing reference area A_uav [m²]. Paper Table 5: 14.4 m².
    pub s_ref: f64,
    /// Lift coefficient at α = 0, C_L0 [-]. AP2 fit over −3° … 6° (module docs): 0.5450.
    pub c_l0: f64,
    /// Lift slope C_Lα [1/rad]. AP2 fit: 4.748.
    pub c_l_alpha: f64,
    /// Largest usable C_L [-]: the AP2 identification's upper validity bound
    /// α = 9° gives 1.208. Beyond it C_L is held (no post-stall model); the paper's
    /// C_l = 1.5 "with high-lift system" (Table 5) is not used in flight.
    pub c_l_max: f64,
    /// Smallest usable C_L [-]: α = −6° (lower validity bound) gives −0.036.
    pub c_l_min: f64,
    /// Minimum drag coefficient C_D0 [-] of the polar C_D0 + k (C_L − C_L,md)². AP2 fit: 0.02889.
    pub c_d0: f64,
    /// Polar curvature k [-]. AP2 fit: 0.0995 (includes the tail and the
    /// identified α-dependence, so it exceeds 1/(π e AR) ≈ 0.04).
    pub k_induced: f64,
    /// C_L of minimum drag, C_L,md [-]. AP2 fit: 0.4797 (0 gives the plain C_D0 + k C_L²).
    pub c_l_min_drag: f64,
    /// Largest thrust [N]. Assumed 1200 N (T/W ≈ 0.39: a climb-out of ~8 m/s at 25 m/s).
    pub thrust_max: f64,
    /// Smallest thrust [N]; negative = propeller braking (windmilling/regenerative).
    /// Assumed −300 N: at L/D ≈ 19 a 3° glide at 25 m/s needs ≈ 0 N, so holding the
    /// airspeed in a gust or steeper path needs some braking.
    pub thrust_min: f64,
    /// Air density ρ [kg/m³]. Paper Table 5: 1.225.
    pub rho: f64,
    /// Gravitational acceleration g [m/s²]. Standard gravity 9.80665.
    pub g: f64,
    /// First-order time constant of the angle of attack towards its command,
    /// τ_α [s] (short-period mode reduced to first order). Assumed 0.2 s.
    pub tau_alpha: f64,
    /// First-order time constant of the bank angle, τ_φ [s] (roll mode). Assumed 0.5 s.
    pub tau_phi: f64,
    /// First-order time constant of the thrust, τ_T [s] (electric drive + propeller). Assumed 0.3 s.
    pub tau_thrust: f64,
    /// Largest load factor the autopilot commands, n_z = L/(m g) [-]. Assumed 2.5.
    pub n_z_max: f64,
    /// Largest bank angle the autopilot commands [rad]. Assumed 30°.
    pub bank_max: f64,
}

impl Default for AircraftParams {
    fn default() -> Self {
        Self {
            m: 317.0,
            s_ref: 14.4,
            c_l0: 0.5450,
            c_l_alpha: 4.748,
            c_l_max: 1.208,
            c_l_min: -0.036,
            c_d0: 0.02889,
            k_induced: 0.0995,
            c_l_min_drag: 0.4797,
            thrust_max: 1200.0,
            thrust_min: -300.0,
            rho: 1.225,
            g: 9.80665,
            tau_alpha: 0.2,
            tau_phi: 0.5,
            tau_thrust: 0.3,
            n_z_max: 2.5,
            bank_max: 30f64.to_radians(),
        }
    }
}

impl AircraftParams {
    /// Check every field against its allowed range.
    pub fn validate(&self) -> Result<(), AircraftError> {
        check_pos("aircraft.m", self.m, 1e5)?;
        check_pos("aircraft.s_ref", self.s_ref, 1e3)?;
        check_range("aircraft.c_l0", self.c_l0, -1.0, 2.0)?;
        check_pos("aircraft.c_l_alpha", self.c_l_alpha, 10.0)?;
        check_range(
            "aircraft.c_l_max",
            self.c_l_max,
            self.c_l0.max(0.0) + 1e-3,
            4.0,
        )?;
        check_range(
            "aircraft.c_l_min",
            self.c_l_min,
            -2.0,
            self.c_l0.min(self.c_l_max) - 1e-3,
        )?;
        check_pos("aircraft.c_d0", self.c_d0, 1.0)?;
        check_range("aircraft.k_induced", self.k_induced, 0.0, 1.0)?;
        check_range("aircraft.c_l_min_drag", self.c_l_min_drag, -1.0, 2.0)?;
        check_pos("aircraft.thrust_max", self.thrust_max, 1e6)?;
        check_range(
            "aircraft.thrust_min",
            self.thrust_min,
            -self.thrust_max,
            self.thrust_max,
        )?;
        check_range("aircraft.rho", self.rho, 0.5, 1.5)?;
        check_range("aircraft.g", self.g, 9.7, 9.9)?;
        check_range("aircraft.tau_alpha", self.tau_alpha, 0.01, 5.0)?;
        check_range("aircraft.tau_phi", self.tau_phi, 0.01, 5.0)?;
        check_range("aircraft.tau_thrust", self.tau_thrust, 0.01, 5.0)?;
        check_range("aircraft.n_z_max", self.n_z_max, 1.1, 10.0)?;
        check_range("aircraft.bank_max", self.bank_max, 0.0, 1.2)?;
        Ok(())
    }

    /// Angle of attack at C_L,max [rad] (upper limit of the autopilot's α command).
    pub fn alpha_max(&self) -> f64 {
        (self.c_l_max - self.c_l0) / self.c_l_alpha
    }

    /// Angle of attack at C_L,min [rad].
    pub fn alpha_min(&self) -> f64 {
        (self.c_l_min - self.c_l0) / self.c_l_alpha
    }

    /// Lift coefficient C_L(α) = C_L0 + C_Lα α, held within [C_L,min, C_L,max].
    #[inline]
    pub fn c_l(&self, alpha: f64) -> f64 {
        crate::fmath::clamp(
            self.c_l0 + self.c_l_alpha * alpha,
            self.c_l_min,
            self.c_l_max,
        )
    }

    /// Drag coefficient C_D = C_D0 + k (C_L − C_L,md)² (parabolic polar).
    #[inline]
    pub fn c_d(&self, c_l: f64) -> f64 {
        let d = c_l - self.c_l_min_drag;
        self.c_d0 + self.k_induced * d * d
    }

    /// Weight m g [N].
    pub fn weight(&self) -> f64 {
        self.m * self.g
    }

    /// Lift coefficient that carries the weight in level flight at airspeed `v`:
    /// C_L = 2 m g / (ρ V² S). At 25 m/s with the defaults ≈ 0.564.
    pub fn c_l_level(&self, v: f64) -> f64 {
        2.0 * self.weight() / (self.rho * v * v * self.s_ref)
    }

    /// Stall speed √(2 m g / (ρ S C_L,max)) [m/s] (≈ 17.1 m/s with the defaults).
    pub fn v_stall(&self) -> f64 {
        (2.0 * self.weight() / (self.rho * self.s_ref * self.c_l_max)).sqrt()
    }
}

//! The autopilot: airspeed hold by thrust, glide path and flare by lift
//! (angle of attack), lateral track by bank; wave-off and climb-out.
//!
//! All laws are dynamic inversions of the point-mass equations with first-order
//! error dynamics, evaluated once per step (sample and hold, like a digital
//! autopilot) from the true state (the aircraft's own navigation error is
//! assumed small against the carriage's; the carriage uses [`crate::NavSensor`]).
//!
//! * Glide path: z_ref(x) = z_cap + tan γ_gs (x_aim − x); commanded vertical
//!   speed v_z,c = −v_x tan γ_gs + k_h (z_ref − z).
//! * Flare (exponential, entered when h = z − z_cap < h_flare):
//!   v_z,c = −(s_cap + h/τ_f), so the sink rate decays from the glide's to s_cap,
//!   reached at h = 0. τ_f is re-planned at every step from the current h and
//!   time to go t_go = −x/v_x so the flare ends at the capture point x = 0
//!   ([`flare_tau`]; ground speed changes from shear or turbulence are absorbed),
//!   and held once t_go < [`T_GO_FREEZE`]. Below z_cap the aircraft keeps sinking
//!   at s_cap until captured or waved off. The glide's aim point x_aim is placed
//!   (at construction, from the ground speed then) so that the nominal flare
//!   starts on the glide path and ends at x = 0.
//! * Vertical speed → lift: a_z,c = k_vz (v_z,c − v_z) + dv_z,c/dt (in the flare
//!   dv_z,c/dt = −v_z/τ_f, the command's rate along the flight),
//!   L_c = (m (g + a_z,c) − T e_x,z − D_z − F_ext,z)/e_l,z, C_L,c = L_c/(q S),
//!   held within [C_L,min, C_L,max] and n_z,max.
//! * Airspeed: T_c = (D − (m g⃗ + F_ext)·e_v + m k_V (V_ref − V))/cos α within
//!   [T_min, T_max].
//! * Track: v_y,c = −k_y (y − y_track), course χ_c = atan2(v_y,c, v_x),
//!   φ_c = −atan(V_g k_χ (χ_c − χ)/g) within ±φ_max (coordinated turn).
//! * Wave-off / climb-out: v_z,c = min(climb_rate, 0.8 (T_max cos α − D) V/(m g)).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::aero::AeroForces;
use crate::error::{check_pos, check_range, AircraftError};
use crate::fmath;
use crate::params::AircraftParams;

/// Autopilot targets and gains. SI units, angles in rad.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AutopilotConfig {
    /// Airspeed to hold [m/s]. Paper: v_sync = 25 m/s (Table 6).
    pub airspeed_ref: f64,
    /// Glide-path angle γ_gs below the horizon [rad], > 0. Assumed 3° (the
    /// usual ILS glide path, ICAO Annex 10; at L/D ≈ 19 it needs ≈ 0 N thrust).
    pub glide_slope: f64,
    /// Height above the capture height where the flare starts [m]. Assumed 3 m.
    pub flare_height: f64,
    /// Height of the aircraft's reference point at capture, above z = 0 (the
    /// interface point's mean height) [m]. Assumed 0 m.
    pub capture_height: f64,
    /// Sink rate at capture (> 0 = descending) [m/s]. Assumed 0.3 m/s.
    pub sink_rate_at_capture: f64,
    /// Lateral track to hold, y [m]. 0 = the rail's centre line.
    pub track_y: f64,
    /// Climb rate after a wave-off or release [m/s]. Assumed 3 m/s.
    pub climb_rate: f64,
    /// Height error → vertical-speed gain k_h [1/s]. Assumed 0.4.
    pub k_h: f64,
    /// Vertical-speed error → vertical-acceleration gain k_vz [1/s]. Assumed 2.5
    /// (with τ_α = 0.2 s: damping ratio ζ = 1/(2√(k_vz τ_α)) = 0.71).
    pub k_vz: f64,
    /// Airspeed error → acceleration gain k_V [1/s]. Assumed 0.5.
    pub k_v: f64,
    /// Cross-track error → lateral-speed gain k_y [1/s]. Assumed 0.25.
    pub k_y: f64,
    /// Course error → turn-rate gain k_χ [1/s]. Assumed 1.0 (with τ_φ = 0.5 s:
    /// damping ratio 0.71).
    pub k_chi: f64,
    /// Largest commanded vertical speed magnitude [m/s]. Assumed 5 m/s.
    pub vz_limit: f64,
    /// Largest commanded lateral speed magnitude [m/s]. Assumed 3 m/s.
    pub vy_limit: f64,
}

impl Default for AutopilotConfig {
    fn default() -> Self {
        Self {
            airspeed_ref: 25.0,
            glide_slope: 3f64.to_radians(),
            flare_height: 3.0,
            capture_height: 0.0,
            sink_rate_at_capture: 0.3,
            track_y: 0.0,
            climb_rate: 3.0,
            k_h: 0.4,
            k_vz: 2.5,
            k_v: 0.5,
            k_y: 0.25,
            k_chi: 1.0,
            vz_limit: 5.0,
            vy_limit: 3.0,
        }
    }
}

impl AutopilotConfig {
    /// Check every field against its allowed range (the airspeed also against
    /// 1.1 × the stall speed of `p`).
    pub fn validate(&self, p: &AircraftParams) -> Result<(), AircraftError> {
        check_range(
            "autopilot.airspeed_ref",
            self.airspeed_ref,
            1.1 * p.v_stall(),
            80.0,
        )?;
        check_range("autopilot.glide_slope", self.glide_slope, 0.005, 0.3)?;
        check_range("autopilot.flare_height", self.flare_height, 0.0, 50.0)?;
        check_range("autopilot.capture_height", self.capture_height, -10.0, 10.0)?;
        check_range(
            "autopilot.sink_rate_at_capture",
            self.sink_rate_at_capture,
            0.01,
            5.0,
        )?;
        check_range("autopilot.track_y", self.track_y, -100.0, 100.0)?;
        check_range("autopilot.climb_rate", self.climb_rate, 0.1, 20.0)?;
        check_pos("autopilot.k_h", self.k_h, 10.0)?;
        check_pos("autopilot.k_vz", self.k_vz, 50.0)?;
        check_pos("autopilot.k_v", self.k_v, 50.0)?;
        check_pos("autopilot.k_y", self.k_y, 10.0)?;
        check_pos("autopilot.k_chi", self.k_chi, 50.0)?;
        check_pos("autopilot.vz_limit", self.vz_limit, 50.0)?;
        check_pos("autopilot.vy_limit", self.vy_limit, 50.0)?;
        Ok(())
    }

    /// Nominal flare: (τ_f [s], flare distance [m]) at ground speed `v_g`, or
    /// `None` when the glide's sink rate is already ≤ the capture sink rate.
    pub fn nominal_flare(&self, v_g: f64) -> Option<(f64, f64)> {
        let s_gs = v_g * fmath::tan(self.glide_slope);
        let s_c = self.sink_rate_at_capture;
        if self.flare_height <= 0.0 || s_gs <= s_c {
            return None;
        }
        let tau = self.flare_height / (s_gs - s_c);
        Some((tau, v_g * tau * fmath::ln(s_gs / s_c)))
    }

    /// Glide-path aim point x_aim [m]: where the straight glide path reaches the
    /// capture height, placed so that the nominal flare at ground speed `v_g`
    /// ends at x = 0. The vertical loop follows the flare's command with a lag of
    /// about 1/k_vz + τ_α (`tau_alpha` [s]); the flare's start is moved that much
    /// later (v_g (1/k_vz + τ_α) further along) to compensate.
    pub fn aim_x(&self, v_g: f64, tau_alpha: f64) -> f64 {
        match self.nominal_flare(v_g) {
            Some((_, x_f)) => {
                self.flare_height / fmath::tan(self.glide_slope) - x_f
                    + v_g * (1.0 / self.k_vz + tau_alpha)
            }
            None => 0.0,
        }
    }
}

/// Time to go to the capture point below which the flare's plan is held [s]
/// (assumed: the re-planning would otherwise become stiff as t_go → 0).
pub const T_GO_FREEZE: f64 = 1.5;

/// Flare time constant τ with τ ln(1 + h/(s τ)) = t_go: the exponential flare
/// ḣ = −(s + h/τ) from height h reaches 0 after t_go with sink rate s. Requires
/// t_go s < h (then a unique τ > 0 exists: the left side grows from 0 to h/s).
/// Newton from `tau0` (the previous plan), bisection-safe, ≤ 8 iterations.
pub fn flare_tau(h: f64, s: f64, t_go: f64, tau0: f64) -> f64 {
    let (mut lo, mut hi) = (1e-3, 1e4);
    let mut tau = if tau0.is_finite() && tau0 > lo && tau0 < hi {
        tau0
    } else {
        t_go
    };
    for _ in 0..8 {
        // f(τ) = τ ln(1 + r) − t_go and f'(τ) = ln(1 + r) − r/(1 + r), r = h/(s τ):
        // one logarithm for both
        let r = h / (s * tau);
        let ln_1r = fmath::ln(1.0 + r);
        let v = tau * ln_1r - t_go;
        if v.abs() < 1e-9 * t_go.max(1.0) {
            break;
        }
        if v > 0.0 {
            hi = tau;
        } else {
            lo = tau;
        }
        let d = ln_1r - r / (1.0 + r);
        let next = tau - v / d;
        tau = if next > lo && next < hi {
            next
        } else {
            0.5 * (lo + hi)
        };
    }
    tau
}

/// What the autopilot is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FlightMode {
    /// On the glide path towards the capture point.
    Approach,
    /// Exponential flare to the capture sink rate.
    Flare,
    /// Go-around climb after a missed capture.
    WaveOff,
    /// Climb after release from the carriage (take-off).
    ClimbOut,
}

/// Commands to the three first-order actuators.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Commands {
    pub alpha: f64,
    pub bank: f64,
    pub thrust: f64,
}

/// Guidance memory: the mode, the glide aim point, the flare time constant
/// (both fixed at construction from the ground speed then, so the flare's
/// shape does not depend on the turbulence at its entry).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Guidance {
    pub mode: FlightMode,
    pub aim_x: f64,
    pub tau_flare: f64,
    /// tan γ_gs of the configuration it was built for (taken once).
    pub tan_gs: f64,
}

impl Guidance {
    /// Guidance in `mode` for a final approach flown at ground speed `v_g`.
    pub fn new(cfg: &AutopilotConfig, p: &AircraftParams, mode: FlightMode, v_g: f64) -> Self {
        let v_g = v_g.max(1.0);
        Self {
            mode,
            aim_x: cfg.aim_x(v_g, p.tau_alpha),
            tau_flare: cfg.nominal_flare(v_g).map_or(0.0, |(tau, _)| tau),
            tan_gs: fmath::tan(cfg.glide_slope),
        }
    }

    /// Commanded vertical speed and its rate of change along the path
    /// ([m/s], [m/s²], the latter as feedforward); may switch Approach → Flare.
    fn vz_command(
        &mut self,
        cfg: &AutopilotConfig,
        p: &AircraftParams,
        pos: &Vector3<f64>,
        vel: &Vector3<f64>,
        aero: &AeroForces,
        thrust_cos: f64,
    ) -> (f64, f64) {
        let h = pos.z - cfg.capture_height;
        let tan_gs = self.tan_gs;
        let s_c = cfg.sink_rate_at_capture;
        if self.mode == FlightMode::Approach && h < cfg.flare_height {
            self.mode = FlightMode::Flare;
        }
        let (vz, dvz) = match self.mode {
            FlightMode::Approach => {
                let z_ref = cfg.capture_height + tan_gs * (self.aim_x - pos.x);
                (-vel.x.max(0.0) * tan_gs + cfg.k_h * (z_ref - pos.z), 0.0)
            }
            FlightMode::Flare => {
                // Re-plan the exponential through (x, h) to end at (0, 0) with the
                // sink rate s_cap, while the time to go is long enough to do so
                // smoothly; then hold the last plan.
                // The vertical loop lags its command by about δ = 1/k_vz + τ_α:
                // planning for an arrival δ/2 later lets the flown flare end near
                // x = 0 in still air (the factor 1/2 is empirical, assumed).
                let t_go = -pos.x / vel.x.max(1.0) + 0.5 * (1.0 / cfg.k_vz + p.tau_alpha);
                if h > 0.0 && t_go > T_GO_FREEZE {
                    if t_go * s_c >= h {
                        // Low: a straight line to (0, 0) needs less than s_cap.
                        self.tau_flare = f64::INFINITY;
                        return (fmath::clamp(-h / t_go, -cfg.vz_limit, cfg.vz_limit), 0.0);
                    }
                    self.tau_flare = flare_tau(h, s_c, t_go, self.tau_flare);
                }
                if h > 0.0 && self.tau_flare.is_finite() {
                    (-(s_c + h / self.tau_flare), -vel.z / self.tau_flare)
                } else if h > 0.0 && t_go > 1e-3 {
                    // Low plan held: the straight line, never steeper than s_cap.
                    (-(h / t_go).min(s_c), 0.0)
                } else {
                    (-s_c, 0.0)
                }
            }
            FlightMode::WaveOff | FlightMode::ClimbOut => {
                let excess = (p.thrust_max * thrust_cos - aero.drag_n) / p.weight();
                (
                    cfg.climb_rate
                        .min(0.8 * excess * aero.frame.airspeed)
                        .max(0.0),
                    0.0,
                )
            }
        };
        (fmath::clamp(vz, -cfg.vz_limit, cfg.vz_limit), dvz)
    }

    /// The three commands at the current state; `cos_alpha` =
    /// `fmath::sin_cos(aero.frame.alpha).1` (the caller has it from the frame).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn commands(
        &mut self,
        cfg: &AutopilotConfig,
        p: &AircraftParams,
        pos: &Vector3<f64>,
        vel: &Vector3<f64>,
        thrust: f64,
        aero: &AeroForces,
        cos_alpha: f64,
        f_ext: &Vector3<f64>,
    ) -> Commands {
        let fr = &aero.frame;
        let ca = cos_alpha;
        let m = p.m;
        // Longitudinal: vertical speed by lift.
        let (vz_c, dvz_c) = self.vz_command(cfg, p, pos, vel, aero, ca);
        let a_zc = cfg.k_vz * (vz_c - vel.z) + dvz_c;
        let lz = fr.e_l.z.max(0.2);
        let l_c = (m * (p.g + a_zc) - thrust * fr.e_x.z - aero.drag.z - f_ext.z) / lz;
        let qs = (aero.dynamic_pressure_pa * p.s_ref).max(1e-9);
        let c_l_c = fmath::clamp(
            (l_c / qs).min(p.n_z_max * p.weight() / qs),
            p.c_l_min,
            p.c_l_max,
        );
        let alpha = (c_l_c - p.c_l0) / p.c_l_alpha;
        // Airspeed by thrust.
        let along = -m * p.g * fr.e_v.z + f_ext.dot(&fr.e_v);
        let t_c =
            (aero.drag_n - along + m * cfg.k_v * (cfg.airspeed_ref - fr.airspeed)) / ca.max(0.5);
        let thrust_c = fmath::clamp(t_c, p.thrust_min, p.thrust_max);
        // Lateral track by bank.
        let vy_c = fmath::clamp(
            -cfg.k_y * (pos.y - cfg.track_y),
            -cfg.vy_limit,
            cfg.vy_limit,
        );
        let vx = vel.x.max(1.0);
        let (chi_c, chi) = fmath::atan2_2(vy_c, vx, vel.y, vel.x);
        let mut dchi = chi_c - chi;
        if dchi > std::f64::consts::PI {
            dchi -= std::f64::consts::TAU;
        } else if dchi < -std::f64::consts::PI {
            dchi += std::f64::consts::TAU;
        }
        let v_g = vel.xy().norm();
        let bank = -fmath::atan(v_g * cfg.k_chi * dchi / p.g);
        Commands {
            alpha,
            bank: fmath::clamp(bank, -p.bank_max, p.bank_max),
            thrust: thrust_c,
        }
    }
}

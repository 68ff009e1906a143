//! Wind at the aircraft and the carriage: mean wind with a power-law shear,
//! Dryden turbulence and an optional 1 − cosine gust. Seeded and deterministic.
//!
//! Direction: `from_rad` = where the wind comes from, relative to the rail:
//! 0 = pure headwind (the air moves in −x), +π/2 = from the left (air moves in
//! −y). Height above the sea h = z + `origin_height_m` (frame A's origin, the
//! mean interface point, is that high above the mean sea level).
//! Mean speed U(h) = W20 (h / 6.096 m)^α (power law; W20 = speed at 20 ft,
//! the reference height of MIL-HDBK-1797's turbulence model), h floored at 1 m.
//! Turbulence components (u, v, w) are along the mean flow, to its left and up
//! (MIL-HDBK-1797 low altitude: mean-wind axes), one point process advanced with
//! the aircraft's airspeed and height (frozen field flown through) on a time
//! grid of its own ([`TURBULENCE_GRID_S`], aligned to t = 0; linear between
//! grid points), so its realisation does not depend on the steps the caller
//! takes; the carriage, near the aircraft around capture, sees the same values.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::dryden::{DrydenConfig, DrydenFilters, DrydenScales, DrydenStep};
use crate::error::{check_range, AircraftError};
use crate::fmath;
use crate::gust::OneMinusCosineGust;
use crate::noise::{stream, Gauss};

/// Reference height of W20: 20 ft [m].
pub const H20_M: f64 = 6.096;

/// Power-law exponent of the offshore mean-wind profile, U(h) = U_ref (h/h_ref)^α:
/// α = 0.12, DNV-RP-C205 (2010) §2.3.2, Table 2-1, "open sea with waves"
/// (the value as commonly quoted; the RP's text was not available to check
/// here). ISO 19901-1 uses 0.11 (as quoted in SINTEF's SIMO theory manual,
/// sima.sintef.no/doc/4.4.0/simo/theory/environment.html, which gives
/// 0.10–0.14 as the usual range); the difference moves W₂₀ from U₁₀ by
/// 0.5 % and the wind at 35 m from W₂₀ by 1.8 %. The one default of every
/// command and of the campaigns' U₁₀ → W₂₀ conversion.
pub const DEFAULT_SHEAR_EXPONENT: f64 = 0.12;

/// Vertical profile of the mean wind.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Shear {
    /// The same speed at every height.
    Uniform,
    /// U(h) = W20 (h/20 ft)^exponent. Default exponent
    /// [`DEFAULT_SHEAR_EXPONENT`] = 0.12 (DNV-RP-C205 open sea with waves).
    PowerLaw { exponent: f64 },
}

impl Default for Shear {
    fn default() -> Self {
        Shear::PowerLaw {
            exponent: DEFAULT_SHEAR_EXPONENT,
        }
    }
}

/// Wind settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WindConfig {
    /// Mean wind speed at 20 ft (6.096 m) above the sea, W20 [m/s].
    pub speed_w20_m_s: f64,
    /// Direction the wind comes from, relative to the rail [rad] (0 = headwind,
    /// +π/2 = from the left).
    pub from_rad: f64,
    /// Shear profile.
    pub shear: Shear,
    /// Height of frame A's origin (the mean interface point) above the mean sea
    /// level [m]. Assumed 10 m (a platform deck).
    pub origin_height_m: f64,
    /// Dryden turbulence; `None` = none.
    pub turbulence: Option<DrydenConfig>,
    /// A discrete gust; `None` = none.
    pub gust: Option<OneMinusCosineGust>,
}

impl Default for WindConfig {
    fn default() -> Self {
        Self {
            speed_w20_m_s: 0.0,
            from_rad: 0.0,
            shear: Shear::default(),
            origin_height_m: 10.0,
            turbulence: None,
            gust: None,
        }
    }
}

impl WindConfig {
    /// Check every field.
    pub fn validate(&self) -> Result<(), AircraftError> {
        check_range("wind.speed_w20_m_s", self.speed_w20_m_s, 0.0, 40.0)?;
        check_range("wind.from_rad", self.from_rad, -10.0, 10.0)?;
        if let Shear::PowerLaw { exponent } = self.shear {
            check_range("wind.shear.exponent", exponent, 0.0, 0.5)?;
        }
        check_range("wind.origin_height_m", self.origin_height_m, 0.5, 200.0)?;
        if let Some(t) = &self.turbulence {
            t.validate()?;
        }
        if let Some(g) = &self.gust {
            g.validate()?;
        }
        Ok(())
    }

    /// A steady wind of `speed_w20_m_s` from `from_rad`, default shear, no
    /// turbulence, no gust.
    pub fn steady(speed_w20_m_s: f64, from_rad: f64) -> Self {
        Self {
            speed_w20_m_s,
            from_rad,
            ..Self::default()
        }
    }

    /// Mean wind speed at height z (frame A) [m/s].
    pub fn mean_speed(&self, z: f64) -> f64 {
        let h = (z + self.origin_height_m).max(1.0);
        match self.shear {
            Shear::Uniform => self.speed_w20_m_s,
            Shear::PowerLaw { exponent } => self.speed_w20_m_s * fmath::powf(h / H20_M, exponent),
        }
    }

    /// Unit vector along which the mean wind moves the air (horizontal).
    pub fn flow_direction(&self) -> Vector3<f64> {
        let (s, c) = fmath::sin_cos(self.from_rad);
        Vector3::new(-c, -s, 0.0)
    }

    /// Mean air velocity at height z (frame A) [m/s].
    pub fn mean_velocity(&self, z: f64) -> Vector3<f64> {
        self.flow_direction() * self.mean_speed(z)
    }
}

/// Spacing of the turbulence's own time grid [s], aligned to t = 0.
/// **Assumed** 0.02 s: the Dryden filters are stepped exactly from grid point
/// to grid point (one set of normal draws per grid step), whatever steps the
/// aircraft takes, so the realisation does not depend on the aircraft's (or
/// the coupling's) step sequence. Between grid points the turbulence is
/// interpolated linearly. Why 0.02 s is fine enough: the shortest Dryden time
/// scale is T_w = L_w/V with L_w = h: at the lowest height the scales use
/// (h_min 10 ft) and 25 m/s, 0.12 s; at the bench's and the default
/// campaign's capture heights (6 m, 16 m above the sea) 0.24 s and 0.64 s,
/// i.e. 6–32 grid steps; the grid's Nyquist frequency (25 Hz, 157 rad/s) is
/// far above the aircraft's response to the air (its vertical loop ≈ 3.5
/// rad/s, τ_α = 0.2 s) and the carriage's; the samples at the grid points
/// have the exact variance, between them the interpolation lowers it by at
/// most (1 − ρ(Δ))/2 at mid-interval (ρ the autocorrelation at lag Δ, for w:
/// 1.5 % at T_w = 1 s, 2.3 % at 0.64 s, 5.9 % at 0.24 s, 11 % at the 0.12 s
/// floor), within what the aircraft, whose held air over a step is the
/// turbulence's mean, resolves: the landing statistics equal those of 5 ms
/// steps of the former per-step draws (docs/offshore-landing.md, "Speed",
/// session 6).
pub const TURBULENCE_GRID_S: f64 = 1.0 / GRID_RATE;

/// Grid points per second [1/s] (the grid position of time t is t · 50).
const GRID_RATE: f64 = 50.0;

/// How many grid steps back the turbulence's samples are kept at least
/// (before the start of the last advance; 1 s); earlier times get the
/// oldest kept sample.
const KEEP_STEPS: usize = 50;

/// Grid alignment tolerance [grid steps]: times within it of a grid point
/// are on it (sums of steps differ from k Δ in their last bits).
const GRID_EPS: f64 = 1e-6;

/// ⌊x⌋ for x ≥ 0 (as i64 truncation: no libm call on baseline x86-64).
#[inline]
fn floor_pos(x: f64) -> f64 {
    if x < 4_503_599_627_370_496.0 {
        (x as i64) as f64
    } else {
        x
    }
}

/// Grid index `x` (integral, 0 ≤ x < 2^52) as `usize`: through `i64`,
/// one conversion instruction on x86-64 where `as usize` takes several
/// (the same value in this range).
#[inline]
fn grid_k(x: f64) -> usize {
    x as i64 as usize
}

/// Grid index `k` (< 2^52) as `f64` (through `i64`, as [`grid_k`]).
#[inline]
fn grid_f(k: usize) -> f64 {
    k as i64 as f64
}

/// The wind field of one run: seeded turbulence on its own time grid
/// ([`TURBULENCE_GRID_S`]) and the settings.
#[derive(Clone, Debug)]
pub struct Wind {
    cfg: WindConfig,
    sigma_w: f64,
    filters: Option<DrydenFilters>,
    scales: DrydenScales,
    /// The turbulence at the clock `t`.
    turbulence: Vector3<f64>,
    e_u: Vector3<f64>,
    e_v: Vector3<f64>,
    /// Time the turbulence has been advanced to [s].
    t: f64,
    /// Grid index of `samples[0]`.
    k0: usize,
    /// Turbulence velocity (frame A) at the grid points k0, k0 + 1, … [m/s]
    /// (empty without turbulence); the last is at or after `t`.
    samples: Vec<Vector3<f64>>,
}

impl Wind {
    /// The wind for `cfg`, turbulence drawn from `seed` (ChaCha8; the same seed
    /// gives bit-identical values on every machine).
    pub fn new(cfg: WindConfig, seed: u64) -> Result<Self, AircraftError> {
        cfg.validate()?;
        let e_u = cfg.flow_direction();
        let e_v = Vector3::z().cross(&e_u);
        let (filters, sigma_w, h_min) = match &cfg.turbulence {
            Some(t) => (
                Some(DrydenFilters::new(Gauss::new(seed, stream::TURBULENCE))),
                t.sigma_w_m_s.unwrap_or(0.1 * cfg.speed_w20_m_s),
                t.h_min_m,
            ),
            None => (None, 0.0, 1.0),
        };
        let scales = DrydenScales::low_altitude(cfg.origin_height_m.max(h_min), sigma_w);
        let mut w = Self {
            cfg,
            sigma_w,
            filters,
            scales,
            turbulence: Vector3::zeros(),
            e_u,
            e_v,
            t: 0.0,
            k0: 0,
            samples: Vec::new(),
        };
        if w.filters.is_some() {
            let s0 = w.sample();
            w.samples.push(s0);
            w.turbulence = s0;
        }
        Ok(w)
    }

    /// The settings.
    pub fn config(&self) -> &WindConfig {
        &self.cfg
    }

    /// The Dryden scales of the newest turbulence sample.
    pub fn scales(&self) -> &DrydenScales {
        &self.scales
    }

    /// Time the turbulence has been advanced to [s] (0 at the start).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Advance the turbulence by `dt` [s] ([`Wind::advance_to`] of
    /// [`Wind::time`] + `dt`).
    pub fn advance(&mut self, dt: f64, airspeed: f64, z_m: f64) -> Result<(), AircraftError> {
        check_range("dt", dt, f64::MIN_POSITIVE, 3600.0)?;
        self.advance_to(self.t + dt, airspeed, z_m)
    }

    /// Advance the turbulence to time `t1` [s] (≥ [`Wind::time`], at most
    /// 3600 s on) for an aircraft at airspeed `airspeed` [m/s] at height
    /// `z_m` in frame A: the grid samples up to the first at or after `t1`
    /// are drawn, each by the exact filter step over [`TURBULENCE_GRID_S`]
    /// at this airspeed and height (the scales follow the height above the
    /// sea, floored at `h_min_m`).
    #[inline]
    pub fn advance_to(&mut self, t1: f64, airspeed: f64, z_m: f64) -> Result<(), AircraftError> {
        if !(t1 >= self.t && t1 - self.t <= 3600.0) {
            return Err(AircraftError::new(
                "t",
                t1,
                &format!("[{0}, {0} + 3600] s (the wind's time on)", self.t),
            ));
        }
        check_range("airspeed", airspeed, 0.0, 300.0)?;
        check_range("z_m", z_m, -1e4, 1e4)?;
        if let (Some(_), Some(t)) = (self.filters.as_ref(), self.cfg.turbulence.as_ref()) {
            // the first grid point at or after t1
            let x = t1 * GRID_RATE - GRID_EPS;
            let k_need = {
                let f = floor_pos(x.max(0.0));
                grid_k(if f < x { f + 1.0 } else { f })
            };
            let k_last = self.k0 + self.samples.len() - 1;
            if k_need > k_last {
                let h = (z_m + self.cfg.origin_height_m).max(t.h_min_m);
                self.scales = DrydenScales::low_altitude(h, self.sigma_w);
                let step = DrydenStep::new(TURBULENCE_GRID_S, airspeed, &self.scales);
                for _ in k_last..k_need {
                    if let Some(f) = self.filters.as_mut() {
                        f.advance(&step);
                    }
                    let s = self.sample();
                    self.samples.push(s);
                }
                // keep the samples from KEEP_STEPS before this advance's
                // start (dropped in blocks: amortised, no ring indexing)
                let keep =
                    grid_k(floor_pos((self.t * GRID_RATE).max(0.0))).saturating_sub(KEEP_STEPS);
                if keep >= self.k0 + 2 * KEEP_STEPS {
                    let n = (keep - self.k0).min(self.samples.len() - 2);
                    self.samples.drain(..n);
                    self.k0 += n;
                }
            }
            self.t = t1;
            self.turbulence = self.at_grid(t1 * GRID_RATE);
        } else {
            self.t = t1;
        }
        Ok(())
    }

    /// The filters' current output in frame A [m/s] with the current scales.
    fn sample(&self) -> Vector3<f64> {
        match &self.filters {
            Some(f) => {
                let [u, v, w] = f.velocity(&self.scales);
                self.e_u * u + self.e_v * v + Vector3::new(0.0, 0.0, w)
            }
            None => Vector3::zeros(),
        }
    }

    /// The turbulence at grid position `x` = t/Δ, linear between samples,
    /// held beyond the kept ones.
    #[inline(always)]
    fn at_grid(&self, x: f64) -> Vector3<f64> {
        let n = self.samples.len();
        let first = grid_f(self.k0);
        if x <= first + GRID_EPS {
            return self.samples[0];
        }
        let f = floor_pos(x);
        let i = grid_k(f) - self.k0;
        let r = x - f;
        if i + 1 >= n {
            return self.samples[n - 1];
        }
        let a = self.samples[i];
        if r < GRID_EPS {
            a
        } else if r > 1.0 - GRID_EPS {
            self.samples[i + 1]
        } else {
            a + (self.samples[i + 1] - a) * r
        }
    }

    /// The turbulence velocity (frame A) at time `t` [s]: the grid samples
    /// interpolated linearly (times after the newest sample get it; times
    /// more than 1 s before the last advance's start get the oldest kept).
    pub fn turbulence_at(&self, t: f64) -> Vector3<f64> {
        if t == self.t {
            return self.turbulence;
        }
        if self.samples.is_empty() {
            return Vector3::zeros();
        }
        self.at_grid(t * GRID_RATE)
    }

    /// The mean of [`Wind::turbulence_at`] over [t0, t1] [m/s] (exact for
    /// the piecewise-linear turbulence: the midpoint rule on each grid
    /// interval); the value at t0 when t1 ≤ t0.
    #[inline(always)]
    pub fn turbulence_mean(&self, t0: f64, t1: f64) -> Vector3<f64> {
        if self.samples.is_empty() {
            return Vector3::zeros();
        }
        let (x0, x1) = (t0 * GRID_RATE, t1 * GRID_RATE);
        let d = x1 - x0;
        if !(d > GRID_EPS && d.is_finite()) {
            return self.at_grid(x0);
        }
        // the grid interval of x0 (a point within GRID_EPS below a grid
        // point counts as on it)
        let c = floor_pos(x0.max(0.0) + GRID_EPS) + 1.0;
        if x1 <= c + GRID_EPS {
            // inside one interval: the midpoint's value
            return self.at_grid(0.5 * (x0 + x1));
        }
        // held before the first and after the last kept sample (so the
        // loop below runs over the kept samples only, whatever the span)
        let n = self.samples.len();
        let (first, last) = (grid_f(self.k0), grid_f(self.k0 + n - 1));
        let mut acc = Vector3::zeros();
        let mut a = x0;
        if a < first {
            let e = if x1 < first { x1 } else { first };
            acc += self.samples[0] * (e - a);
            a = e;
        }
        let mut end = x1;
        if end > last && a < last {
            acc += self.samples[n - 1] * (end - last);
            end = last;
        } else if end > last {
            acc += self.samples[n - 1] * (end - a);
            a = end;
        }
        while end - a > GRID_EPS {
            let c = floor_pos(a.max(0.0) + GRID_EPS) + 1.0;
            let b = if end - c < GRID_EPS { end } else { c };
            acc += self.at_grid(0.5 * (a + b)) * (b - a);
            a = b;
        }
        acc / d
    }

    /// The turbulence velocity (frame A) at [`Wind::time`] [m/s].
    pub fn turbulence(&self) -> &Vector3<f64> {
        &self.turbulence
    }

    /// Air velocity at time `t` and position `pos` (frame A) [m/s]: mean wind at
    /// `pos.z` + the turbulence at `t` + the gust at `t`.
    pub fn velocity_at(&self, t: f64, pos: &Vector3<f64>) -> Vector3<f64> {
        let mut v = self.e_u * self.cfg.mean_speed(pos.z) + self.turbulence_at(t);
        if let Some(g) = &self.cfg.gust {
            v += g.velocity(t);
        }
        v
    }

    /// The air velocity an aircraft at `pos` holds over a step [t, t1]
    /// (frame A) [m/s]: mean wind at `pos.z` + the turbulence's mean over
    /// the step ([`Wind::turbulence_mean`]) + the gust at `t`.
    #[inline]
    pub fn velocity_over(&self, t: f64, t1: f64, pos: &Vector3<f64>) -> Vector3<f64> {
        let mut v = self.e_u * self.cfg.mean_speed(pos.z) + self.turbulence_mean(t, t1);
        if let Some(g) = &self.cfg.gust {
            v += g.velocity(t);
        }
        v
    }
}

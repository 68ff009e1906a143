//! Navigation sensor: the relative position and velocity the synchronisation
//! controller measures, sampled at `rate_hz`, delayed by `latency_s`, with white
//! Gaussian noise. Seeded; memory bounded by latency × rate.
//!
//! Defaults are RTK-GNSS class (a moving-baseline RTK pair or vision at short
//! range): the u-blox ZED-F9P class of receiver states about 0.01 m + 1 ppm CEP
//! horizontal in RTK, 0.05 m/s velocity and up to 20 Hz; the σ values, the 50 ms
//! latency and the white (uncorrelated) error model are **assumed** (common-mode
//! errors of the two receivers are taken to cancel; multipath and RTK float
//! episodes are not modelled). Heading (yaw) is measured too, as by a
//! dual-antenna (moving-base) GNSS pair on the aircraft: σ 0.5° white,
//! same rate and latency, **assumed**; its noise comes from a stream of its
//! own, so the position and velocity noise does not depend on it.

use std::collections::VecDeque;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::error::{check_range, check_vec, AircraftError};
use crate::noise::{stream, Gauss};

/// ⌊x⌋ for the comparisons above without the libm call of `f64::floor` on
/// baseline x86-64: the same value for every x (±0 aside), NaN and ±∞ kept.
#[inline]
fn floor(x: f64) -> f64 {
    if x.abs() < 4_503_599_627_370_496.0 {
        let t = x as i64 as f64; // truncation toward zero, exact below 2^52
        if t > x {
            t - 1.0
        } else {
            t
        }
    } else {
        x // integral already, ±∞ or NaN
    }
}

/// Sensor settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NavConfig {
    /// σ of each horizontal position component [m]. Assumed 0.02 m.
    pub sigma_pos_h_m: f64,
    /// σ of the vertical position [m]. Assumed 0.03 m.
    pub sigma_pos_v_m: f64,
    /// σ of each velocity component [m/s]. Assumed 0.05 m/s.
    pub sigma_vel_m_s: f64,
    /// Delay from sampling to availability [s]. Assumed 0.05 s.
    pub latency_s: f64,
    /// Sampling rate [Hz]. Assumed 20 Hz.
    pub rate_hz: f64,
    /// σ of the heading (yaw) [rad]. Assumed 0.0087 rad (0.5°).
    pub sigma_yaw_rad: f64,
}

impl Default for NavConfig {
    fn default() -> Self {
        Self {
            sigma_pos_h_m: 0.02,
            sigma_pos_v_m: 0.03,
            sigma_vel_m_s: 0.05,
            latency_s: 0.05,
            rate_hz: 20.0,
            sigma_yaw_rad: 0.0087,
        }
    }
}

impl NavConfig {
    /// Check every field.
    pub fn validate(&self) -> Result<(), AircraftError> {
        check_range("nav.sigma_pos_h_m", self.sigma_pos_h_m, 0.0, 10.0)?;
        check_range("nav.sigma_pos_v_m", self.sigma_pos_v_m, 0.0, 10.0)?;
        check_range("nav.sigma_vel_m_s", self.sigma_vel_m_s, 0.0, 10.0)?;
        check_range("nav.latency_s", self.latency_s, 0.0, 2.0)?;
        check_range("nav.rate_hz", self.rate_hz, 1.0, 1000.0)?;
        check_range("nav.sigma_yaw_rad", self.sigma_yaw_rad, 0.0, 1.0)?;
        Ok(())
    }
}

/// One measurement.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NavMeasurement {
    /// Time the true state was sampled [s].
    pub t_sample: f64,
    /// Time it became available, t_sample + latency [s].
    pub t_available: f64,
    /// Measured position [m].
    pub pos: Vector3<f64>,
    /// Measured velocity [m/s].
    pub vel: Vector3<f64>,
    /// Measured heading (yaw) [rad] (the true one is 0 when fed by
    /// [`NavSensor::push`]).
    pub yaw: f64,
}

/// A seeded sensor. Feed it the true state with [`NavSensor::push`] (at any
/// rate, times non-decreasing); read the newest available measurement with
/// [`NavSensor::measured`].
#[derive(Clone, Debug)]
pub struct NavSensor {
    cfg: NavConfig,
    gauss: Gauss,
    gauss_yaw: Gauss,
    last: Option<(f64, Vector3<f64>, Vector3<f64>, f64)>,
    next_sample: f64,
    pending: VecDeque<NavMeasurement>,
    capacity: usize,
    current: Option<NavMeasurement>,
}

impl NavSensor {
    /// A sensor for `cfg`, noise from `seed` (own ChaCha stream).
    pub fn new(cfg: NavConfig, seed: u64) -> Result<Self, AircraftError> {
        cfg.validate()?;
        let capacity = (cfg.latency_s * cfg.rate_hz).ceil() as usize + 2;
        Ok(Self {
            cfg,
            gauss: Gauss::new(seed, stream::NAV),
            gauss_yaw: Gauss::new(seed, stream::NAV_YAW),
            last: None,
            next_sample: 0.0,
            pending: VecDeque::with_capacity(capacity),
            capacity,
            current: None,
        })
    }

    /// The settings.
    pub fn config(&self) -> &NavConfig {
        &self.cfg
    }

    /// Most measurements ever waiting for their latency to pass.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Measurements taken but not yet available.
    pub fn pending(&self) -> usize {
        self.pending.len()
    }

    /// The true state at time `t` without a heading (measured yaw = noise
    /// around 0); see [`NavSensor::push_with_yaw`].
    pub fn push(
        &mut self,
        t: f64,
        pos: &Vector3<f64>,
        vel: &Vector3<f64>,
    ) -> Result<(), AircraftError> {
        self.push_with_yaw(t, pos, vel, 0.0)
    }

    /// The true state and yaw [rad] at time `t`; samples falling between the
    /// previous push and this one are interpolated linearly (yaw along the
    /// shorter arc) and get their noise now.
    #[inline]
    pub fn push_with_yaw(
        &mut self,
        t: f64,
        pos: &Vector3<f64>,
        vel: &Vector3<f64>,
        yaw: f64,
    ) -> Result<(), AircraftError> {
        check_range("nav.t", t, -1e9, 1e9)?;
        check_vec("nav.pos", pos, 1e7)?;
        check_vec("nav.vel", vel, 1e4)?;
        check_range("nav.yaw", yaw, -1e3, 1e3)?;
        let dt_s = 1.0 / self.cfg.rate_hz;
        match self.last {
            None => {
                self.next_sample = t;
                self.sample(t, *pos, *vel, yaw);
                self.next_sample = t + dt_s;
            }
            Some((t0, p0, v0, y0)) => {
                if t < t0 {
                    return Err(AircraftError::new(
                        "nav.t",
                        t,
                        &format!("≥ the previous push time {t0}"),
                    ));
                }
                // Only the last `capacity` samples of a long gap can matter.
                let n = floor((t - self.next_sample) / dt_s);
                // (capacity ≤ 2002: through i64, one conversion instruction)
                let cap = self.capacity as i64 as f64;
                if n > cap {
                    self.next_sample += (n - cap) * dt_s;
                }
                // the yaw change along the shorter arc, when a sample needs it
                let dyaw = if self.next_sample <= t {
                    let tau = std::f64::consts::TAU;
                    let a = yaw - y0 + std::f64::consts::PI;
                    // rem_euclid is fmod (a libm call); in [0, 2π) it is the identity
                    let r = if (0.0..tau).contains(&a) {
                        a
                    } else {
                        a.rem_euclid(tau)
                    };
                    r - std::f64::consts::PI
                } else {
                    0.0
                };
                while self.next_sample <= t {
                    let ts = self.next_sample;
                    let w = if t > t0 { (ts - t0) / (t - t0) } else { 1.0 };
                    self.sample(ts, p0 + (pos - p0) * w, v0 + (vel - v0) * w, y0 + dyaw * w);
                    self.next_sample += dt_s;
                }
            }
        }
        self.last = Some((t, *pos, *vel, yaw));
        self.release(t);
        Ok(())
    }

    #[inline(always)]
    fn sample(&mut self, ts: f64, pos: Vector3<f64>, vel: Vector3<f64>, yaw: f64) {
        let c = &self.cfg;
        let g = &mut self.gauss;
        let noise_p = Vector3::new(
            c.sigma_pos_h_m * g.next(),
            c.sigma_pos_h_m * g.next(),
            c.sigma_pos_v_m * g.next(),
        );
        let noise_v = Vector3::new(g.next(), g.next(), g.next()) * c.sigma_vel_m_s;
        let noise_yaw = c.sigma_yaw_rad * self.gauss_yaw.next();
        if self.pending.len() == self.capacity {
            self.current = self.pending.pop_front();
        }
        self.pending.push_back(NavMeasurement {
            t_sample: ts,
            t_available: ts + c.latency_s,
            pos: pos + noise_p,
            vel: vel + noise_v,
            yaw: yaw + noise_yaw,
        });
    }

    #[inline(always)]
    fn release(&mut self, t: f64) {
        while self.pending.front().is_some_and(|m| m.t_available <= t) {
            self.current = self.pending.pop_front();
        }
    }

    /// The newest measurement available at time `t` (held until the next one),
    /// `None` before the first one is available.
    pub fn measured(&mut self, t: f64) -> Option<NavMeasurement> {
        if t.is_finite() {
            self.release(t);
        }
        self.current
    }
}

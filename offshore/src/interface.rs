//! The UAV–carriage interface's synchronisation actuators: lateral y, yaw Φ
//! (the paper's §1 names x, y and Φ; x is the carriage itself) and the
//! vertical one the paper suggests (§1: "a vertical actuator for residual
//! altitude and vertical velocity synchronisation").
//!
//! Each axis is a rate-limited first-order servo: ṗ = clamp(ω_b (c − p),
//! ±rate), p held within ±travel. Travel, rate and bandwidth are **assumed**
//! (no published values for the ElektRail interface): the defaults are of the
//! order of an industrial electric linear/rotary servo stage.

use serde::{Deserialize, Serialize};

use crate::error::{check, check_lazy, OffshoreError};

/// One actuator axis.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Actuator {
    /// Travel: |p| ≤ travel [m or rad].
    pub travel: f64,
    /// Rate limit |ṗ| ≤ rate [m/s or rad/s].
    pub rate: f64,
    /// Bandwidth ω_b of the first-order servo [rad/s].
    pub bandwidth_rad_s: f64,
}

impl Actuator {
    fn validate(&self, name: &str) -> Result<(), OffshoreError> {
        check_lazy(
            || format!("interface.{name}.travel"),
            self.travel,
            0.0,
            100.0,
            false,
            || "[0, 100] (m or rad)".into(),
        )?;
        check_lazy(
            || format!("interface.{name}.rate"),
            self.rate,
            0.0,
            1e3,
            false,
            || "[0, 1000] (m/s or rad/s)".into(),
        )?;
        check_lazy(
            || format!("interface.{name}.bandwidth_rad_s"),
            self.bandwidth_rad_s,
            0.0,
            1e4,
            true,
            || "(0, 1e4] rad/s".into(),
        )
    }
}

/// The interface: geometry and actuators.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct InterfaceConfig {
    /// Height of the interface point above the rail [m] (assumed 1.0 m).
    pub height_m: f64,
    /// Lateral actuator, along the rail's lateral axis: ±0.5 m, 1 m/s, 5 rad/s (assumed).
    pub lateral: Actuator,
    /// Vertical actuator, along the deck normal: ±1.0 m, 2 m/s, 5 rad/s (assumed;
    /// travel of the order of the heave at the rail in Hs 2–3 m on the barge;
    /// bandwidth well above the deck's (≤ 1.6 rad/s) but low enough not to
    /// chase the navigation noise: a 3 cm noise step moves it at ≤ 0.15 m/s).
    pub vertical: Actuator,
    /// Yaw actuator Φ: ±0.35 rad (20°), 1 rad/s, 20 rad/s (assumed; covers
    /// the crab angle in 8 m/s crosswind at 25 m/s, asin(8/25) = 0.33 rad).
    pub yaw: Actuator,
    /// Pitch of the cradle relative to the deck [rad] (aircraft convention,
    /// nose up): the aircraft's attitude the cradle is built for. `None`: the
    /// aircraft's trimmed pitch at the capture condition in calm air.
    pub cradle_pitch_rad: Option<f64>,
}

impl Default for InterfaceConfig {
    fn default() -> Self {
        Self {
            height_m: 1.0,
            lateral: Actuator {
                travel: 0.5,
                rate: 1.0,
                bandwidth_rad_s: 5.0,
            },
            vertical: Actuator {
                travel: 1.0,
                rate: 2.0,
                bandwidth_rad_s: 5.0,
            },
            yaw: Actuator {
                travel: 0.35,
                rate: 1.0,
                bandwidth_rad_s: 20.0,
            },
            cradle_pitch_rad: None,
        }
    }
}

impl InterfaceConfig {
    /// Check every field.
    pub fn validate(&self) -> Result<(), OffshoreError> {
        check(
            "interface.height_m",
            self.height_m,
            0.0,
            10.0,
            false,
            "[0, 10] m",
        )?;
        self.lateral.validate("lateral")?;
        self.vertical.validate("vertical")?;
        self.yaw.validate("yaw")?;
        if let Some(p) = self.cradle_pitch_rad {
            check(
                "interface.cradle_pitch_rad",
                p,
                -0.5,
                0.5,
                false,
                "[-0.5, 0.5] rad",
            )?;
        }
        Ok(())
    }
}

/// State of one axis: position and rate.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AxisState {
    pub pos: f64,
    pub rate: f64,
}

impl AxisState {
    /// Advance by `dt` [s] towards command `c` (exact for the rate-limited
    /// first-order law over a step: the rate is recomputed every step).
    pub fn step(&mut self, a: &Actuator, c: f64, dt: f64) {
        self.step_ff(a, c, 0.0, dt)
    }

    /// [`step`](Self::step) with a rate feed-forward `v_ff` [m/s or rad/s]
    /// (the command's own rate, e.g. the measured relative velocity), so a
    /// ramp is followed without lag: ṗ = clamp(ω_b (c − p) + v_ff, ±rate).
    pub fn step_ff(&mut self, a: &Actuator, c: f64, v_ff: f64, dt: f64) {
        let c = c.clamp(-a.travel, a.travel);
        // discrete first order, stable for any dt: p += (1 − e^{−ω dt})(c − p)
        let gain = 1.0 - (-a.bandwidth_rad_s * dt).exp();
        let dp = (gain * (c - self.pos) + v_ff * dt).clamp(-a.rate * dt, a.rate * dt);
        let p = (self.pos + dp).clamp(-a.travel, a.travel);
        self.rate = if dt > 0.0 { (p - self.pos) / dt } else { 0.0 };
        self.pos = p;
    }
}

/// Complementary filter of the measured aircraft height and vertical speed
/// that commands the vertical actuator (the deck's own motion at the
/// interface is known from the platform's motion sensors and added exactly).
///
/// ż_f = v_f + (z_m − z_f)/τ_z, v̇_f = (v_m − v_f)/τ_v, advanced exactly for
/// a held measurement over each step. The 20 Hz navigation samples carry
/// white noise (σ 0.03 m, 0.05 m/s, elektrail-aircraft `NavConfig`): fed raw,
/// they reversed the actuator rate by ≈ 0.4 m/s at every sample (review 13,
/// finding 4), i.e. the relative sink rate measured the noise. τ_z = 0.2 s,
/// τ_v = 0.3 s (**assumed**): the aircraft's vertical speed changes by
/// < 0.02 m/s over the 0.2 s window, the deck's heave period is ≥ 4 s, and
/// the position branch has no steady lag on a ramp (v_f feeds it).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VerticalFilter {
    /// Filtered height [m] and vertical speed [m/s]; `None` before the first sample.
    pub state: Option<(f64, f64)>,
}

impl VerticalFilter {
    /// Position time constant τ_z [s] (assumed).
    pub const TAU_Z_S: f64 = 0.2;
    /// Velocity time constant τ_v [s] (assumed).
    pub const TAU_V_S: f64 = 0.3;

    /// Advance by `dt` [s] with the measurement (`z_m`, `v_m`); returns the
    /// filtered (height, vertical speed).
    pub fn step(&mut self, z_m: f64, v_m: f64, dt: f64) -> (f64, f64) {
        let (z, v) = match self.state {
            None => (z_m, v_m),
            Some((z, v)) => {
                let gv = 1.0 - (-dt / Self::TAU_V_S).exp();
                let v1 = v + gv * (v_m - v);
                let gz = 1.0 - (-dt / Self::TAU_Z_S).exp();
                let zp = z + 0.5 * (v + v1) * dt;
                (zp + gz * (z_m - zp), v1)
            }
        };
        self.state = Some((z, v));
        (z, v)
    }
}

/// The three actuators' state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct InterfaceState {
    pub lateral: AxisState,
    pub vertical: AxisState,
    pub yaw: AxisState,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_respects_travel_rate_and_converges() {
        let a = Actuator {
            travel: 0.5,
            rate: 1.0,
            bandwidth_rad_s: 20.0,
        };
        let mut s = AxisState::default();
        let mut max_rate = 0.0f64;
        for _ in 0..3000 {
            s.step(&a, 2.0, 0.001);
            max_rate = max_rate.max(s.rate.abs());
            assert!(s.pos.abs() <= 0.5);
        }
        assert!(max_rate <= 1.0 + 1e-12);
        assert!((s.pos - 0.5).abs() < 1e-9, "stops at the travel");
        // small step: first-order response, time constant 1/ω_b
        let mut s = AxisState::default();
        for _ in 0..50 {
            s.step(&a, 0.01, 0.001);
        }
        let expect = 0.01 * (1.0 - (-20.0f64 * 0.05).exp());
        assert!((s.pos - expect).abs() < 1e-12);
    }

    /// On a ramp the filter has no steady lag; white noise is attenuated.
    #[test]
    fn vertical_filter_follows_a_ramp_and_smooths_noise() {
        let mut f = VerticalFilter::default();
        let dt = 0.005;
        let mut out = (0.0, 0.0);
        for k in 0..2000 {
            let t = k as f64 * dt;
            out = f.step(-0.3 * t, -0.3, dt);
        }
        let t_end = 1999.0 * dt;
        assert!(
            (out.0 + 0.3 * t_end).abs() < 1e-6 && (out.1 + 0.3).abs() < 1e-9,
            "{out:?}"
        );
        // ±0.05 m/s alternating every 50 ms (the navigation noise's order)
        let mut f = VerticalFilter::default();
        let mut worst = 0.0f64;
        for k in 0..2000 {
            let s = if (k / 10) % 2 == 0 { 0.05 } else { -0.05 };
            let o = f.step(0.0, s, dt);
            if k > 400 {
                worst = worst.max(o.1.abs());
            }
        }
        assert!(worst < 0.01, "{worst}");
    }

    #[test]
    fn bad_actuator_names_field() {
        let mut c = InterfaceConfig::default();
        c.vertical.bandwidth_rad_s = 0.0;
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains("interface.vertical.bandwidth_rad_s"), "{e}");
    }
}

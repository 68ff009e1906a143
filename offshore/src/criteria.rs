//! Capture tolerances and the criteria of a landing, each with its margin
//! (tolerance − |value|)/tolerance, so that margin ≥ 0 ⇔ the criterion holds.
//!
//! No published tolerances exist for the ElektRail UAV–carriage interface;
//! every capture tolerance is **assumed** (see docs/offshore-landing.md for
//! the reasoning). The structural limits are the paper's (§2.2: UAV 5 g,
//! carriage 10 g, cords within e_max, the rail length).

use serde::{Deserialize, Serialize};

use crate::error::{check_lazy, OffshoreError};

/// Capture tolerances, each > 0 (applied as |value| ≤ tolerance).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Tolerances {
    /// Along-track position of the aircraft's capture point relative to the
    /// interface [m]. Assumed 0.3 m.
    pub dx_m: f64,
    /// Lateral position [m]. Assumed 0.3 m (the DLR car-top landing reached
    /// 0.5 m; a mechanical interface is assumed to guide within 0.3 m).
    pub dy_m: f64,
    /// Along-track relative speed [m/s]. Assumed 0.5 m/s.
    pub dvx_m_s: f64,
    /// Relative sink rate (aircraft vertical speed minus the interface
    /// point's, actuator included) [m/s]. Assumed 0.5 m/s.
    pub sink_rate_m_s: f64,
    /// Relative height of the aircraft's capture point above the interface [m]. Assumed 0.15 m.
    pub dz_m: f64,
    /// Relative yaw [rad]. Assumed 0.087 rad (5°).
    pub dyaw_rad: f64,
    /// Relative pitch [rad]. Assumed 0.087 rad (5°).
    pub dpitch_rad: f64,
    /// Relative roll [rad]. Assumed 0.087 rad (5°).
    pub droll_rad: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Self {
            dx_m: 0.3,
            dy_m: 0.3,
            dvx_m_s: 0.5,
            sink_rate_m_s: 0.5,
            dz_m: 0.15,
            dyaw_rad: 0.087,
            dpitch_rad: 0.087,
            droll_rad: 0.087,
        }
    }
}

impl Tolerances {
    /// All tolerances as `(criterion, tolerance)`.
    pub fn list(&self) -> [(Criterion, f64); 8] {
        [
            (Criterion::Dx, self.dx_m),
            (Criterion::Dy, self.dy_m),
            (Criterion::Dvx, self.dvx_m_s),
            (Criterion::SinkRate, self.sink_rate_m_s),
            (Criterion::Dz, self.dz_m),
            (Criterion::Dyaw, self.dyaw_rad),
            (Criterion::Dpitch, self.dpitch_rad),
            (Criterion::Droll, self.droll_rad),
        ]
    }

    /// Every tolerance finite and in (0, its bound].
    pub fn validate(&self) -> Result<(), OffshoreError> {
        for (c, v) in self.list() {
            let hi = if c.key().ends_with("_rad") { 1.0 } else { 10.0 };
            check_lazy(
                || format!("tolerances.{}", c.key()),
                v,
                0.0,
                hi,
                true,
                || if hi == 1.0 { "(0, 1] rad" } else { "(0, 10]" }.into(),
            )?;
        }
        Ok(())
    }

    /// Every tolerance multiplied by `f` (> 0).
    pub fn scaled(&self, f: f64) -> Self {
        Self {
            dx_m: self.dx_m * f,
            dy_m: self.dy_m * f,
            dvx_m_s: self.dvx_m_s * f,
            sink_rate_m_s: self.sink_rate_m_s * f,
            dz_m: self.dz_m * f,
            dyaw_rad: self.dyaw_rad * f,
            dpitch_rad: self.dpitch_rad * f,
            droll_rad: self.droll_rad * f,
        }
    }
}

/// Every criterion a landing is judged by, in the order they are reported.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Criterion {
    /// Along-track position at capture.
    Dx,
    /// Lateral position at capture.
    Dy,
    /// Along-track relative speed at capture.
    Dvx,
    /// Relative sink rate at capture.
    SinkRate,
    /// Relative height at capture.
    Dz,
    /// Relative yaw at capture.
    Dyaw,
    /// Relative pitch at capture.
    Dpitch,
    /// Relative roll at capture.
    Droll,
    /// The carriage stops within the rail.
    StopWithinRail,
    /// Peak acceleration with the UAV on ≤ 5 g (§2.2).
    UavAccel,
    /// Peak carriage acceleration without the UAV ≤ 10 g (§2.2).
    CarriageAccel,
    /// Cord elongation within e_max (the validity of eq. 2).
    CordElongation,
    /// The window never opened: the aircraft never closed on the interface
    /// (measured ground speed ≤ the deck's along-track speed) or the carriage
    /// never reached the synchronisation phase. An outcome, not a margin.
    NeverSynchronised,
    /// No BLLS stroke reaches the required rail-relative target speed before
    /// the deceleration trolley. An outcome, not a margin.
    StrokeUnreachable,
    /// The landing reached `coupling.t_max_s` before it ended (the carriage
    /// stopped, or no stroke plan): the approach, the carriage or (take-off)
    /// the climb-out did not finish in the simulated time. An outcome, not
    /// a margin.
    TimeLimit,
}

impl Criterion {
    /// The eight capture criteria.
    pub const CAPTURE: [Criterion; 8] = [
        Criterion::Dx,
        Criterion::Dy,
        Criterion::Dvx,
        Criterion::SinkRate,
        Criterion::Dz,
        Criterion::Dyaw,
        Criterion::Dpitch,
        Criterion::Droll,
    ];

    /// Every criterion a landing record has a margin for, in this order: the
    /// eight capture criteria, then the stop, the two accelerations and the
    /// cord elongation (the record's `margins` keys; the campaign's columns
    /// and ElektRail.fmu's `landing.margin.*` outputs use it).
    pub const WITH_MARGIN: [Criterion; 12] = [
        Criterion::Dx,
        Criterion::Dy,
        Criterion::Dvx,
        Criterion::SinkRate,
        Criterion::Dz,
        Criterion::Dyaw,
        Criterion::Dpitch,
        Criterion::Droll,
        Criterion::StopWithinRail,
        Criterion::UavAccel,
        Criterion::CarriageAccel,
        Criterion::CordElongation,
    ];

    /// Name with unit, as in the record's `margins` / `at_capture` maps.
    pub fn key(&self) -> &'static str {
        match self {
            Criterion::Dx => "dx_m",
            Criterion::Dy => "dy_m",
            Criterion::Dvx => "dvx_m_s",
            Criterion::SinkRate => "sink_rate_m_s",
            Criterion::Dz => "dz_m",
            Criterion::Dyaw => "dyaw_rad",
            Criterion::Dpitch => "dpitch_rad",
            Criterion::Droll => "droll_rad",
            Criterion::StopWithinRail => "stop_x_m",
            Criterion::UavAccel => "uav_accel_m_s2",
            Criterion::CarriageAccel => "carriage_accel_m_s2",
            Criterion::CordElongation => "cord_strain",
            Criterion::NeverSynchronised => "never_synchronised",
            Criterion::StrokeUnreachable => "stroke_unreachable",
            Criterion::TimeLimit => "time_limit",
        }
    }
}

/// Margin (tolerance − |value|)/tolerance [-]: ≥ 0 holds, 1 = perfect, < 0 violated.
pub fn margin(value: f64, tolerance: f64) -> f64 {
    if value.is_nan() {
        return f64::NEG_INFINITY;
    }
    (tolerance - value.abs()) / tolerance
}

/// The eight relative quantities at one instant, SI.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Relative {
    pub dx_m: f64,
    pub dy_m: f64,
    pub dvx_m_s: f64,
    pub sink_rate_m_s: f64,
    pub dz_m: f64,
    pub dyaw_rad: f64,
    pub dpitch_rad: f64,
    pub droll_rad: f64,
}

impl Relative {
    /// Values in [`Criterion::CAPTURE`] order.
    pub fn values(&self) -> [f64; 8] {
        [
            self.dx_m,
            self.dy_m,
            self.dvx_m_s,
            self.sink_rate_m_s,
            self.dz_m,
            self.dyaw_rad,
            self.dpitch_rad,
            self.droll_rad,
        ]
    }

    /// Margins in [`Criterion::CAPTURE`] order.
    pub fn margins(&self, tol: &Tolerances) -> [f64; 8] {
        let v = self.values();
        let t = tol.list();
        std::array::from_fn(|i| margin(v[i], t[i].1))
    }

    /// Smallest margin and its criterion (first in order on ties).
    pub fn worst(&self, tol: &Tolerances) -> (Criterion, f64) {
        let m = self.margins(tol);
        let mut k = 0;
        for i in 1..8 {
            if m[i] < m[k] {
                k = i;
            }
        }
        (Criterion::CAPTURE[k], m[k])
    }
}

/// An angle difference wrapped to [−π, π] [rad] (yaw errors: a heading
/// near ±π on either side is a small error, not ≈ 2π). Arithmetic only (no
/// libm), correct for |a| < 3π, which covers any difference of two angles
/// in [−π, π].
pub fn wrap_pi(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    if a > PI {
        a - TAU
    } else if a < -PI {
        a + TAU
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::wrap_pi;

    /// Headings either side of ±π differ by a small angle (review 2, finding 6).
    #[test]
    fn yaw_differences_wrap_to_plus_minus_pi() {
        use std::f64::consts::PI;
        let (a, b) = (PI - 0.01, -PI + 0.02);
        assert!(
            (wrap_pi(a - b) - (-0.03)).abs() < 1e-12,
            "{}",
            wrap_pi(a - b)
        );
        assert!((wrap_pi(b - a) - 0.03).abs() < 1e-12);
        assert_eq!(wrap_pi(0.05), 0.05);
        assert_eq!(wrap_pi(-0.05), -0.05);
    }

    use super::*;

    #[test]
    fn margins_sign_and_worst() {
        assert_eq!(margin(0.0, 0.3), 1.0);
        assert!((margin(-0.15, 0.3) - 0.5).abs() < 1e-15);
        assert!(margin(0.6, 0.3) < 0.0);
        assert_eq!(margin(f64::NAN, 0.3), f64::NEG_INFINITY);
        let r = Relative {
            dx_m: 0.1,
            dz_m: -0.14,
            ..Relative::default()
        };
        let (c, m) = r.worst(&Tolerances::default());
        assert_eq!(c, Criterion::Dz);
        assert!(m > 0.0 && m < 0.1);
    }

    #[test]
    fn tolerance_not_positive_is_named() {
        for v in [0.0, -1.0, f64::NAN] {
            let t = Tolerances {
                sink_rate_m_s: v,
                ..Tolerances::default()
            };
            let e = t.validate().unwrap_err().to_string();
            assert!(e.contains("tolerances.sink_rate_m_s"), "{e}");
        }
        assert!(Tolerances::default().validate().is_ok());
    }
}

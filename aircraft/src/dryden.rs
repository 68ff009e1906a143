//! Dryden turbulence, MIL-HDBK-1797 / MIL-F-8785C low-altitude form, as forming
//! filters driven by white noise and discretised exactly.
//!
//! Scales (h in ft, L in ft; h clamped to [h_min, 1000 ft], the low-altitude
//! model's range): L_w = h, L_u = L_v = h/(0.177 + 0.000823 h)^1.2,
//! σ_w = 0.1 W20, σ_u/σ_w = σ_v/σ_w = 1/(0.177 + 0.000823 h)^0.4.
//! Spectra (spatial frequency Ω, Taylor's frozen field flown at airspeed V):
//! Φ_u = σ_u² (2L_u/π)/(1 + (L_u Ω)²);
//! Φ_v,w = σ² (L/π)(1 + 3(L Ω)²)/(1 + (L Ω)²)² (as the MathWorks "Dryden Wind
//! Turbulence Model" and the Modelica `DrydenContinuousTurbulence` documentation
//! state them). In time, with T = L/V: u is first order (autocorrelation
//! σ² e^{−τ/T}, integral length L_u); v and w are the second-order filter
//! (1 + √3 T s)/(1 + T s)² (autocorrelation σ² e^{−τ/T}(1 − τ/(2T)), integral
//! length L/2).
//!
//! Exact discretisation: the filters' states are scaled so their stationary
//! covariance does not depend on T (u: η ~ N(0, 1), y = σ_u η; v, w:
//! η ∈ ℝ², cov = I/4, y = σ (η₁ + √3 η₂), dη/dt = (1/T)[[0, 1], [−1, −2]] η + …),
//! and each step applies η ← Φ η + chol(Q) n with Φ = e^{A dt} and
//! Q = cov − Φ cov Φᵀ: the variance is exact for any dt (no dt dependence)
//! and the samples are those of the continuous process at the step times.
//! The filters start in their stationary distribution.

use serde::{Deserialize, Serialize};

use crate::error::{check_range, AircraftError};
use crate::fmath;
use crate::noise::Gauss;

/// ft → m.
const FT: f64 = 0.3048;
/// Upper end of the low-altitude model [m] (1000 ft).
pub const H_MAX_M: f64 = 1000.0 * FT;

/// Dryden turbulence settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DrydenConfig {
    /// σ_w [m/s]; `None` = 0.1 W20 from the mean wind (MIL-HDBK-1797 low altitude;
    /// light/moderate/severe turbulence correspond to W20 = 15/30/45 kt there).
    pub sigma_w_m_s: Option<f64>,
    /// Floor on the height above the sea used for the scales [m]. The
    /// low-altitude model is stated for h ≥ 10 ft; default 10 ft = 3.048 m
    /// (below it the scales are frozen at their 10 ft values, assumed).
    pub h_min_m: f64,
}

impl Default for DrydenConfig {
    fn default() -> Self {
        Self {
            sigma_w_m_s: None,
            h_min_m: 10.0 * FT,
        }
    }
}

impl DrydenConfig {
    /// Check the fields.
    pub fn validate(&self) -> Result<(), AircraftError> {
        if let Some(s) = self.sigma_w_m_s {
            check_range("wind.turbulence.sigma_w_m_s", s, 0.0, 10.0)?;
        }
        check_range("wind.turbulence.h_min_m", self.h_min_m, 0.5, 30.0)
    }
}

/// Length scales [m] and intensities [m/s] at one height.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DrydenScales {
    pub l_u_m: f64,
    pub l_v_m: f64,
    pub l_w_m: f64,
    pub sigma_u_m_s: f64,
    pub sigma_v_m_s: f64,
    pub sigma_w_m_s: f64,
}

impl DrydenScales {
    /// Low-altitude scales at height `h_m` above the sea (already floored by the
    /// caller; clamped here to [0.5 m, 1000 ft]) for σ_w = `sigma_w`.
    pub fn low_altitude(h_m: f64, sigma_w: f64) -> Self {
        let h_ft = h_m.clamp(0.5, H_MAX_M) / FT;
        let d = 0.177 + 0.000823 * h_ft;
        let d04 = fmath::exp(0.4 * fmath::ln(d)); // d^0.4; d^1.2 = (d^0.4)³
        let l_uv = h_ft / (d04 * d04 * d04) * FT;
        let ratio = 1.0 / d04;
        Self {
            l_u_m: l_uv,
            l_v_m: l_uv,
            l_w_m: h_ft * FT,
            sigma_u_m_s: sigma_w * ratio,
            sigma_v_m_s: sigma_w * ratio,
            sigma_w_m_s: sigma_w,
        }
    }
}

/// The three forming filters' (scaled) states and their noise source.
#[derive(Clone, Debug)]
pub(crate) struct DrydenFilters {
    eta_u: f64,
    eta_v: [f64; 2],
    eta_w: [f64; 2],
    gauss: Gauss,
}

/// The exact one-step matrices of the second-order filter for τ = Δt/T [-]:
/// Φ = e^{AΔt} and the Cholesky factor of Q = (I − Φ Φᵀ)/4.
#[derive(Clone, Copy, Debug)]
struct Step2 {
    p11: f64,
    p12: f64,
    p21: f64,
    p22: f64,
    l11: f64,
    l21: f64,
    l22: f64,
}

impl Step2 {
    /// For τ = Δt/T and `e` = e^{−τ}.
    #[inline]
    fn new(tau: f64, e: f64) -> Self {
        let (p11, p12, p21, p22) = (e * (1.0 + tau), e * tau, -e * tau, e * (1.0 - tau));
        let e2 = e * e;
        // Q = (I − Φ Φᵀ)/4 with Φ Φᵀ = e^{−2τ} [[1+2τ+2τ², −2τ²], [−2τ², 1−2τ+2τ²]].
        let t2 = tau * tau;
        let q11 = 0.25 * (1.0 - e2 * (1.0 + 2.0 * tau + 2.0 * t2));
        let q12 = 0.25 * (e2 * 2.0 * t2);
        let q22 = 0.25 * (1.0 - e2 * (1.0 - 2.0 * tau + 2.0 * t2));
        let l11 = q11.max(0.0).sqrt();
        let l21 = if l11 > 0.0 { q12 / l11 } else { 0.0 };
        let l22 = (q22 - l21 * l21).max(0.0).sqrt();
        Self {
            p11,
            p12,
            p21,
            p22,
            l11,
            l21,
            l22,
        }
    }

    /// η ← Φ η + L (n₁, n₂).
    #[inline]
    fn apply(&self, eta: &mut [f64; 2], n1: f64, n2: f64) {
        let (a, b) = (eta[0], eta[1]);
        eta[0] = self.p11 * a + self.p12 * b + self.l11 * n1;
        eta[1] = self.p21 * a + self.p22 * b + self.l21 * n1 + self.l22 * n2;
    }
}

/// The exact one-step update of the three filters for one step Δt [s] at one
/// airspeed and one set of scales: computed once and applied to every grid
/// step drawn with those inputs (its exponentials and square roots are most
/// of a step's cost).
#[derive(Clone, Copy, Debug)]
pub(crate) struct DrydenStep {
    /// u: e^{−τ_u} and √(1 − e^{−2τ_u}).
    a_u: f64,
    s_u: f64,
    v: Step2,
    w: Step2,
}

impl DrydenStep {
    /// The update over `dt` [s] at airspeed `v` [m/s] (floored at 1 m/s) with
    /// `scales` (τ = dt V/L per component).
    pub fn new(dt: f64, v: f64, scales: &DrydenScales) -> Self {
        let v = v.max(1.0);
        let tau_u = dt * v / scales.l_u_m;
        let tau_v = dt * v / scales.l_v_m;
        let tau_w = dt * v / scales.l_w_m;
        let e_u = fmath::exp(-tau_u);
        // L_u = L_v in the low-altitude model: one exponential for both
        let e_v = if tau_v == tau_u {
            e_u
        } else {
            fmath::exp(-tau_v)
        };
        Self {
            a_u: e_u,
            s_u: (1.0 - e_u * e_u).max(0.0).sqrt(),
            v: Step2::new(tau_v, e_v),
            w: Step2::new(tau_w, fmath::exp(-tau_w)),
        }
    }
}

impl DrydenFilters {
    /// Filters in their stationary distribution, noise from `gauss`.
    pub fn new(mut gauss: Gauss) -> Self {
        let eta_u = gauss.next();
        let eta_v = [0.5 * gauss.next(), 0.5 * gauss.next()];
        let eta_w = [0.5 * gauss.next(), 0.5 * gauss.next()];
        Self {
            eta_u,
            eta_v,
            eta_w,
            gauss,
        }
    }

    /// One exact step with the update `step` (five normal draws: u, v, v, w, w).
    pub fn advance(&mut self, step: &DrydenStep) {
        let g = &mut self.gauss;
        let n = [g.next(), g.next(), g.next(), g.next(), g.next()];
        self.eta_u = step.a_u * self.eta_u + step.s_u * n[0];
        step.v.apply(&mut self.eta_v, n[1], n[2]);
        step.w.apply(&mut self.eta_w, n[3], n[4]);
    }

    /// Turbulence (u along the mean flow, v lateral, w up) [m/s] for `scales`.
    pub fn velocity(&self, scales: &DrydenScales) -> [f64; 3] {
        let s3 = 3f64.sqrt();
        [
            scales.sigma_u_m_s * self.eta_u,
            scales.sigma_v_m_s * (self.eta_v[0] + s3 * self.eta_v[1]),
            scales.sigma_w_m_s * (self.eta_w[0] + s3 * self.eta_w[1]),
        ]
    }
}

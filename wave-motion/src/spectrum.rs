//! Wave energy spectra S(ω) [m²·s/rad] of the sea-surface elevation, as a
//! function of angular frequency ω [rad/s]. One-sided: variance
//! m0 = ∫₀^∞ S(ω) dω [m²], Hs = 4√m0.
//!
//! Parametric forms follow DNV-RP-C205 (2010+ editions) §3.5.5:
//!
//! * Pierson–Moskowitz, eq. (3.5.5.1):
//!   `S_PM(ω) = 5/16 · Hs² ωp⁴ ω⁻⁵ · exp(−5/4 (ω/ωp)⁻⁴)`, ωp = 2π/Tp.
//! * JONSWAP, eq. (3.5.5.2):
//!   `S_J(ω) = A_γ S_PM(ω) γ^exp(−½((ω−ωp)/(σ ωp))²)`,
//!   σ = σa = 0.07 for ω ≤ ωp, σ = σb = 0.09 for ω > ωp,
//!   normalising factor `A_γ = 1 − 0.287 ln γ` (§3.5.5.3).
//! * Default peak-enhancement factor γ from Tp/√Hs (§3.5.5.5), see [`dnv_gamma`].
//!
//! `A_γ` is an approximation; [`Normalisation::ExactHs`] rescales the
//! spectrum numerically so that 4√m0 equals Hs exactly (an option; not in DNV).
//!
//! All evaluation uses [`crate::fmath`] so spectra are bit-reproducible.

use std::path::Path;

use crate::error::{check, in_range, positive, Result, WaveError};
use crate::fmath;

/// Peak-enhancement factor γ from DNV-RP-C205 §3.5.5.5 (Hs [m], Tp [s]):
///
/// * γ = 5 for Tp/√Hs ≤ 3.6,
/// * γ = exp(5.75 − 1.15 Tp/√Hs) for 3.6 < Tp/√Hs < 5,
/// * γ = 1 for Tp/√Hs ≥ 5.
///
/// Returns an error if Hs or Tp is not finite and positive.
pub fn dnv_gamma(hs: f64, tp: f64) -> Result<f64> {
    positive("hs", hs, "hs > 0 m (finite)")?;
    positive("tp", tp, "tp > 0 s (finite)")?;
    let r = tp / hs.sqrt();
    Ok(if r <= 3.6 {
        5.0
    } else if r < 5.0 {
        fmath::exp(5.75 - 1.15 * r)
    } else {
        1.0
    })
}

/// How a JONSWAP spectrum is normalised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum Normalisation {
    /// DNV-RP-C205 §3.5.5.3: multiply by `A_γ = 1 − 0.287 ln γ` (approximate; error
    /// in Hs within ±1 % for 1 ≤ γ ≤ 7 (−0.9 % at γ = 7) but −3.5 % at γ = 10:
    /// use [`Normalisation::ExactHs`] above γ ≈ 7).
    #[default]
    Dnv,
    /// Rescale numerically so that 4√m0 = Hs exactly (m0 integrated over
    /// 0.2 ωp … 40 ωp plus the analytic ω⁻⁵ tail). Not part of DNV.
    ExactHs,
}

/// JONSWAP spectrum (Pierson–Moskowitz when γ = 1), DNV-RP-C205 eq. (3.5.5.2).
///
/// Deserialised through the constructors ([`Jonswap::with_gamma`],
/// [`Jonswap::with_sigma`], [`Jonswap::with_normalisation`]): the same range
/// checks, and the derived `scale` is recomputed (a `scale` in the input must
/// equal it bit for bit, else the input is rejected: it was written by a
/// different model and would not reproduce).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "JonswapFields")]
pub struct Jonswap {
    hs: f64,
    tp: f64,
    gamma: f64,
    sigma_a: f64,
    sigma_b: f64,
    /// Overall factor: `A_γ`, or `A_γ` times the exact-Hs correction.
    scale: f64,
    normalisation: Normalisation,
}

/// The serialised fields of a [`Jonswap`], before the constructors' checks.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct JonswapFields {
    hs: f64,
    tp: f64,
    gamma: f64,
    #[serde(default = "default_sigma_a")]
    sigma_a: f64,
    #[serde(default = "default_sigma_b")]
    sigma_b: f64,
    #[serde(default)]
    scale: Option<f64>,
    #[serde(default)]
    normalisation: Normalisation,
}

fn default_sigma_a() -> f64 {
    0.07
}
fn default_sigma_b() -> f64 {
    0.09
}

impl TryFrom<JonswapFields> for Jonswap {
    type Error = WaveError;
    fn try_from(f: JonswapFields) -> Result<Self> {
        let j = Self::with_gamma(f.hs, f.tp, f.gamma)?
            .with_sigma(f.sigma_a, f.sigma_b)?
            .with_normalisation(f.normalisation);
        match f.scale {
            Some(s) if s.to_bits() != j.scale.to_bits() => Err(WaveError::Table {
                source_name: "JONSWAP spectrum".into(),
                message: format!(
                    "scale = {s} but gamma, sigma_a/b and the normalisation give {} (scale is derived, not an input; omit it)",
                    j.scale
                ),
            }),
            _ => Ok(j),
        }
    }
}

impl Jonswap {
    /// JONSWAP with γ from the DNV rule [`dnv_gamma`]; Hs [m] > 0, Tp [s] > 0.
    pub fn new(hs: f64, tp: f64) -> Result<Self> {
        let g = dnv_gamma(hs, tp)?;
        Self::with_gamma(hs, tp, g)
    }

    /// JONSWAP with an explicit peak-enhancement factor, 1 ≤ γ ≤ 10.
    pub fn with_gamma(hs: f64, tp: f64, gamma: f64) -> Result<Self> {
        positive("hs", hs, "hs > 0 m (finite)")?;
        positive("tp", tp, "tp > 0 s (finite)")?;
        in_range("gamma", gamma, 1.0, 10.0, "1 <= gamma <= 10")?;
        Ok(Self {
            hs,
            tp,
            gamma,
            sigma_a: 0.07,
            sigma_b: 0.09,
            scale: 1.0 - 0.287 * fmath::ln(gamma),
            normalisation: Normalisation::Dnv,
        })
    }

    /// Pierson–Moskowitz spectrum, DNV-RP-C205 eq. (3.5.5.1) (γ = 1, `A_γ` = 1).
    pub fn pierson_moskowitz(hs: f64, tp: f64) -> Result<Self> {
        Self::with_gamma(hs, tp, 1.0)
    }

    /// Replace the spectral width parameters σa (ω ≤ ωp) and σb (ω > ωp),
    /// both in (0, 0.5]. DNV defaults: 0.07 and 0.09.
    pub fn with_sigma(mut self, sigma_a: f64, sigma_b: f64) -> Result<Self> {
        check(
            "sigma_a",
            sigma_a,
            "0 < sigma_a <= 0.5",
            sigma_a > 0.0 && sigma_a <= 0.5,
        )?;
        check(
            "sigma_b",
            sigma_b,
            "0 < sigma_b <= 0.5",
            sigma_b > 0.0 && sigma_b <= 0.5,
        )?;
        self.sigma_a = sigma_a;
        self.sigma_b = sigma_b;
        let n = self.normalisation;
        Ok(self.with_normalisation(n))
    }

    /// Choose the normalisation (DNV `A_γ` or exact Hs).
    pub fn with_normalisation(mut self, n: Normalisation) -> Self {
        self.normalisation = n;
        self.scale = 1.0 - 0.287 * fmath::ln(self.gamma);
        if n == Normalisation::ExactHs {
            let m0 = self.raw_m0() * self.scale;
            self.scale *= self.hs * self.hs / 16.0 / m0;
        }
        self
    }

    /// Significant wave height parameter Hs [m].
    pub fn hs(&self) -> f64 {
        self.hs
    }
    /// Peak period Tp [s].
    pub fn tp(&self) -> f64 {
        self.tp
    }
    /// Peak angular frequency ωp = 2π/Tp [rad/s].
    pub fn omega_p(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.tp
    }
    /// Peak-enhancement factor γ [-].
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// Spectral density without the overall factor (`A_γ` = 1).
    fn raw_density(&self, omega: f64) -> f64 {
        if omega <= 0.0 || omega.is_nan() {
            return 0.0;
        }
        let wp = self.omega_p();
        let x = wp / omega; // (ω/ωp)^-1
        let x2 = x * x;
        let x4 = x2 * x2;
        let inv_w = 1.0 / omega;
        let inv_w5 = inv_w * inv_w * inv_w * inv_w * inv_w;
        let pm =
            5.0 / 16.0 * self.hs * self.hs * (wp * wp * wp * wp) * inv_w5 * fmath::exp(-1.25 * x4);
        if self.gamma == 1.0 {
            return pm;
        }
        let sigma = if omega <= wp {
            self.sigma_a
        } else {
            self.sigma_b
        };
        let d = (omega - wp) / (sigma * wp);
        pm * fmath::exp(fmath::ln(self.gamma) * fmath::exp(-0.5 * d * d))
    }

    fn raw_m0(&self) -> f64 {
        let wp = self.omega_p();
        let (lo, hi) = (0.2 * wp, 40.0 * wp);
        let body = simpson(|w| self.raw_density(w), lo, hi, 20_000);
        // tail: ∫_hi^∞ 5/16 Hs² ωp⁴ ω⁻⁵ dω (γ-term = 1, exp-term ≈ 1)
        let tail = 5.0 / 64.0 * self.hs * self.hs * (wp / hi).powi(4);
        body + tail
    }

    /// Spectral density S(ω) [m²·s/rad] at angular frequency ω [rad/s]
    /// (zero for ω ≤ 0).
    pub fn density(&self, omega: f64) -> f64 {
        self.scale * self.raw_density(omega)
    }
}

/// A user spectrum tabulated at increasing ω, linearly interpolated, zero
/// outside the table. Deserialised through [`TabulatedSpectrum::new`].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "TabulatedFields")]
pub struct TabulatedSpectrum {
    omega: Vec<f64>,
    s: Vec<f64>,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct TabulatedFields {
    omega: Vec<f64>,
    s: Vec<f64>,
}

impl TryFrom<TabulatedFields> for TabulatedSpectrum {
    type Error = WaveError;
    fn try_from(f: TabulatedFields) -> Result<Self> {
        Self::new(f.omega, f.s)
    }
}

impl TabulatedSpectrum {
    /// From points (ω [rad/s] strictly increasing, ≥ 0; S [m²·s/rad] ≥ 0), at least 2.
    pub fn new(omega: Vec<f64>, s: Vec<f64>) -> Result<Self> {
        let table = |message: String| WaveError::Table {
            source_name: "tabulated spectrum".into(),
            message,
        };
        if omega.len() != s.len() {
            return Err(table(format!(
                "{} omega values but {} densities",
                omega.len(),
                s.len()
            )));
        }
        if omega.len() < 2 {
            return Err(table("need at least 2 rows".into()));
        }
        for (i, (&w, &v)) in omega.iter().zip(&s).enumerate() {
            check("omega_rad_s", w, "finite omega_rad_s >= 0", w >= 0.0)?;
            check("s_m2_s_rad", v, "finite s_m2_s_rad >= 0", v >= 0.0)?;
            if i > 0 && w <= omega[i - 1] {
                return Err(table(format!(
                    "row {}: omega_rad_s = {w} not greater than previous",
                    i + 1
                )));
            }
        }
        if s.iter().all(|&v| v == 0.0) {
            return Err(table("all densities are zero".into()));
        }
        Ok(Self { omega, s })
    }

    /// Read a CSV file with a header row containing the columns
    /// `omega_rad_s` (ω [rad/s]) and `s_m2_s_rad` (S(ω) [m²·s/rad]); other
    /// columns are ignored; `#` starts a comment line.
    pub fn from_csv_path(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| WaveError::Table {
            source_name: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_csv_str(&text, &path.display().to_string())
    }

    /// Parse CSV text (see [`TabulatedSpectrum::from_csv_path`]); `name` is used in errors.
    pub fn from_csv_str(text: &str, name: &str) -> Result<Self> {
        let cols = crate::table::read_columns(text, name, &["omega_rad_s", "s_m2_s_rad"])?;
        let mut it = cols.into_iter();
        let omega = it.next().unwrap_or_default();
        let s = it.next().unwrap_or_default();
        Self::new(omega, s).map_err(|e| match e {
            WaveError::Table { message, .. } => WaveError::Table {
                source_name: name.to_string(),
                message,
            },
            other => other,
        })
    }

    /// S(ω) [m²·s/rad], linear interpolation, zero outside the table.
    pub fn density(&self, omega: f64) -> f64 {
        let n = self.omega.len();
        if !(omega >= self.omega[0] && omega <= self.omega[n - 1]) {
            return 0.0;
        }
        let j = self.omega.partition_point(|&w| w <= omega).clamp(1, n - 1);
        let (w0, w1) = (self.omega[j - 1], self.omega[j]);
        let f = (omega - w0) / (w1 - w0);
        self.s[j - 1] + f * (self.s[j] - self.s[j - 1])
    }

    /// Tabulated frequencies [rad/s].
    pub fn omegas(&self) -> &[f64] {
        &self.omega
    }
}

/// A wave spectrum: parametric (DNV) or tabulated.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Spectrum {
    /// JONSWAP / Pierson–Moskowitz (DNV-RP-C205 §3.5.5).
    Jonswap(Jonswap),
    /// User table.
    Tabulated(TabulatedSpectrum),
}

impl Spectrum {
    /// JONSWAP with DNV default γ.
    pub fn jonswap(hs: f64, tp: f64) -> Result<Self> {
        Ok(Self::Jonswap(Jonswap::new(hs, tp)?))
    }

    /// S(ω) [m²·s/rad] at ω [rad/s].
    pub fn density(&self, omega: f64) -> f64 {
        match self {
            Self::Jonswap(j) => j.density(omega),
            Self::Tabulated(t) => t.density(omega),
        }
    }

    /// Default frequency band [rad/s] used for discretisation and moments:
    /// 0.5 ωp … 6 ωp for parametric spectra (at 0.5 ωp S_PM/S_PM(ωp) =
    /// 32 e^{−18.75} ≈ 2.3e-7, and smaller below;
    /// above 6 ωp lies 0.1 % of m0 — assumed adequate), the table range otherwise.
    pub fn omega_range(&self) -> (f64, f64) {
        match self {
            Self::Jonswap(j) => (0.5 * j.omega_p(), 6.0 * j.omega_p()),
            Self::Tabulated(t) => (t.omega[0], t.omega[t.omega.len() - 1]),
        }
    }

    /// Peak angular frequency ωp [rad/s] (analytic for JONSWAP, the largest
    /// tabulated value otherwise).
    pub fn peak_omega(&self) -> f64 {
        match self {
            Self::Jonswap(j) => j.omega_p(),
            Self::Tabulated(t) => {
                let mut best = 0;
                for i in 1..t.s.len() {
                    if t.s[i] > t.s[best] {
                        best = i;
                    }
                }
                t.omega[best]
            }
        }
    }
}

/// Composite Simpson rule of `f` on [a, b] with `n` (made even) intervals.
pub(crate) fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let n = (n.max(2) + 1) & !1;
    let h = (b - a) / n as f64;
    let mut sum = f(a) + f(b);
    for i in 1..n {
        let w = if i % 2 == 1 { 4.0 } else { 2.0 };
        sum += w * f(a + h * i as f64);
    }
    sum * h / 3.0
}

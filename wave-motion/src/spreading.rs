//! Directional spreading of wave energy, D(θ) [1/rad], ∫ D dθ = 1.
//!
//! Cosine-2s form (Longuet-Higgins et al. 1963; DNV-RP-C205 §3.5.8, the
//! frequency-independent cos-2s variant):
//!
//! `D(θ) = C(s) cos^{2s}((θ − θ̄)/2)`, |θ − θ̄| ≤ π,
//! `C(s) = Γ(s+1) / (2√π Γ(s+½))`.
//!
//! Here C(s) is obtained by numerical integration (no Γ function needed;
//! portable arithmetic only). Directions θ are *propagation* directions
//! (where the waves travel to), measured anticlockwise from the global x axis.

use crate::error::{check, Result};
use crate::fmath;

const GRID: usize = 4096;

/// cos-2s spreading about a mean direction (set on [`crate::SeaState`]).
/// Serialised as its exponent `{"s": …}`; deserialised through
/// [`CosineSpreading::new`] (range check, CDF rebuilt).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "SpreadingFields")]
pub struct CosineSpreading {
    s: f64,
    /// CDF of Δθ on a uniform grid over [−π, π].
    #[serde(skip)]
    cdf: Vec<f64>,
    #[serde(skip)]
    norm: f64,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct SpreadingFields {
    s: f64,
}

impl TryFrom<SpreadingFields> for CosineSpreading {
    type Error = crate::WaveError;
    fn try_from(f: SpreadingFields) -> Result<Self> {
        Self::new(f.s)
    }
}

impl CosineSpreading {
    /// Spreading exponent s [-], 0.5 ≤ s ≤ 200 (wind sea typically 2–10, swell 15–75).
    pub fn new(s: f64) -> Result<Self> {
        check(
            "spreading_s",
            s,
            "0.5 <= spreading_s <= 200",
            (0.5..=200.0).contains(&s),
        )?;
        let h = 2.0 * std::f64::consts::PI / GRID as f64;
        let mut cdf = Vec::with_capacity(GRID + 1);
        cdf.push(0.0);
        let shape = |d: f64| -> f64 {
            let (_, c) = fmath::sin_cos(0.5 * d);
            if c <= 0.0 {
                0.0
            } else {
                fmath::powf(c, 2.0 * s)
            }
        };
        let mut acc = 0.0;
        let mut prev = shape(-std::f64::consts::PI);
        for i in 1..=GRID {
            let d = -std::f64::consts::PI + h * i as f64;
            let cur = shape(d);
            acc += 0.5 * h * (prev + cur);
            cdf.push(acc);
            prev = cur;
        }
        let total = acc;
        for v in &mut cdf {
            *v /= total;
        }
        Ok(Self {
            s,
            cdf,
            norm: 1.0 / total,
        })
    }

    /// Spreading exponent s.
    pub fn s(&self) -> f64 {
        self.s
    }

    /// D(Δθ) [1/rad] for the offset Δθ = θ − θ̄ [rad] from the mean direction.
    pub fn density(&self, delta: f64) -> f64 {
        let (_, c) = fmath::sin_cos(0.5 * delta);
        if c <= 0.0 {
            0.0
        } else {
            self.norm * fmath::powf(c, 2.0 * self.s)
        }
    }

    /// Inverse CDF: the offset Δθ [rad] below which the fraction `p` ∈ [0, 1]
    /// of the energy lies.
    pub fn quantile(&self, p: f64) -> f64 {
        let p = p.clamp(0.0, 1.0);
        let j = self.cdf.partition_point(|&c| c < p).clamp(1, GRID);
        let (c0, c1) = (self.cdf[j - 1], self.cdf[j]);
        let f = if c1 > c0 { (p - c0) / (c1 - c0) } else { 0.5 };
        let h = 2.0 * std::f64::consts::PI / GRID as f64;
        -std::f64::consts::PI + h * ((j - 1) as f64 + f)
    }

    /// Centres (in energy) of `n` equal-energy direction bins: Δθ_k at CDF = (k+½)/n.
    pub fn equal_energy_offsets(&self, n: usize) -> Vec<f64> {
        (0..n)
            .map(|k| self.quantile((k as f64 + 0.5) / n as f64))
            .collect()
    }
}

//! Time-domain synthesis of a linear random sea and of any linear response.
//!
//! η(t) = Σᵢ aᵢ cos(ωᵢ t + φᵢ) at the reference point, where
//!
//! * **frequencies**: the band [ω_lo, ω_hi] is cut into N bins holding equal
//!   shares of the measure (1 − λ)·E(ω)/m0 + λ·(ω − ω_lo)/(ω_hi − ω_lo)
//!   (E = cumulative energy, λ = [`SynthesisConfig::bin_mix`]; λ = 0 gives
//!   strict equal-energy bins, each holding m0/N); ωᵢ is drawn uniformly in
//!   *energy* within the central fraction [`SynthesisConfig::jitter`] of bin i
//!   ([`FrequencyMode::RandomWithinBin`], default), so
//!   the frequencies are incommensurate and the record does not repeat, and
//!   with `jitter` = 1 (whole bin) the response variance Σ Eᵢ|H(ωᵢ)|² is an
//!   unbiased stratified estimate of ∫|H|²S dω; with the default `jitter` 0.5
//!   (central half of each bin) it is biased by O(bin width²·∂²|H|²/∂ω²) —
//!   small where |H|² varies slowly across a bin; or ωᵢ is the energy median of the bin ([`FrequencyMode::BinMedian`]);
//! * **amplitudes**: aᵢ = √(2 Eᵢ), Eᵢ = ∫_bin S dω (deterministic, default), or
//!   Rayleigh aᵢ = √(2 Eᵢ) · √(−ln U) (E[aᵢ²] = 2 Eᵢ);
//! * **phases**: φᵢ = 2π U, uniform;
//! * **directions** (short-crested seas): single-summation model, one
//!   direction per component (no phase locking): component i takes the
//!   direction at energy quantile frac(u0 + i/φ) of the spreading function
//!   (φ golden ratio, u0 uniform) — equal-energy direction sampling spread as
//!   evenly as possible over every frequency band, so direction-sensitive
//!   responses (roll) are not at the mercy of a random frequency–direction pairing.
//!
//! U are uniform numbers from ChaCha8 (`rand_chacha`, seeded with
//! `seed_from_u64`), with independent streams for frequencies (stream 0),
//! phases (1), amplitudes (2) and directions (3): enabling Rayleigh amplitudes
//! does not change the phases. Together with [`crate::fmath`] this makes a
//! record bit-for-bit reproducible from the seed on any IEEE-754 platform.
//!
//! Time series are evaluated with the phasor recurrence
//! z_i(t + Δt) = z_i(t) · e^{iωᵢΔt} (one complex multiply per component and
//! step, no sin/cos), re-anchored every `anchor_interval` steps to the exact
//! phasor e^{i(ωᵢ t + φᵢ)} so round-off drift of amplitude and phase stays
//! bounded for any record length (measured: 3.7e-12 relative to the direct
//! evaluation over a 3 h record; the tests assert < 1e-10).

use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::complex::Complex;
use crate::error::{check, Result};
use crate::fmath;
use crate::rao::G;
use crate::spectrum::Spectrum;
use crate::spreading::CosineSpreading;

/// A sea state: spectrum, mean propagation direction and optional spreading.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeaState {
    /// Point spectrum S(ω).
    pub spectrum: Spectrum,
    /// Mean wave propagation direction θ̄ [rad], anticlockwise from global x
    /// (direction the waves travel towards), within ±2π.
    pub mean_direction_rad: f64,
    /// Directional spreading; `None` = long-crested.
    pub spreading: Option<CosineSpreading>,
}

impl SeaState {
    /// Long-crested sea travelling towards global +x.
    pub fn long_crested(spectrum: Spectrum) -> Self {
        Self {
            spectrum,
            mean_direction_rad: 0.0,
            spreading: None,
        }
    }
}

/// Choice of component frequency within each equal-energy bin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum FrequencyMode {
    /// Uniformly random in energy within the bin (non-repeating record).
    #[default]
    RandomWithinBin,
    /// At the energy median of the bin (deterministic frequencies).
    BinMedian,
}

/// Discretisation and RNG settings.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SynthesisConfig {
    /// Number of wave components N (1 … 100 000). Default 200.
    pub n_components: usize,
    /// RNG seed.
    pub seed: u64,
    /// Frequency placement within bins.
    pub frequency_mode: FrequencyMode,
    /// Rayleigh-distributed amplitudes instead of deterministic ones.
    pub random_amplitudes: bool,
    /// Frequency band [rad/s]; default [`Spectrum::omega_range`].
    pub omega_range: Option<(f64, f64)>,
    /// Re-anchor the phasor recurrence every this many steps (≥ 1). Default 256.
    pub anchor_interval: usize,
    /// Bin mix λ ∈ [0, 1]: bins hold equal shares of (1 − λ)·energy + λ·bandwidth.
    /// 0 = strict equal-energy bins; the default 0.5 (assumed) keeps fine bins
    /// at the peak and caps bin width in the tails at 2(ω_hi − ω_lo)/N, so
    /// responses dominated by spectral tails (resonances) are resolved.
    pub bin_mix: f64,
    /// Jitter j ∈ (0, 1] for [`FrequencyMode::RandomWithinBin`]: ωᵢ is uniform in
    /// energy over the central fraction j of its bin. 1 = the whole bin; the
    /// default 0.5 (assumed) keeps neighbouring frequencies at least half a bin
    /// apart, so no pair beats slower than the bin spacing allows and the
    /// variance of a finite record is closer to the spectral value.
    pub jitter: f64,
}

impl Default for SynthesisConfig {
    fn default() -> Self {
        Self {
            n_components: 200,
            seed: 0,
            frequency_mode: FrequencyMode::default(),
            random_amplitudes: false,
            omega_range: None,
            anchor_interval: 256,
            bin_mix: 0.5,
            jitter: 0.5,
        }
    }
}

/// One regular wave component: a cos(ω t + φ) travelling towards `direction`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveComponent {
    /// Angular frequency ω [rad/s].
    pub omega: f64,
    /// Propagation direction θ [rad] (global, anticlockwise from x).
    pub direction: f64,
    /// Amplitude a [m].
    pub amplitude: f64,
    /// Phase φ [rad] at t = 0 at the origin.
    pub phase: f64,
}

/// A discretised random sea.
#[derive(Debug, Clone, PartialEq)]
pub struct WaveField {
    components: Vec<WaveComponent>,
    m0_band: f64,
    omega_range: (f64, f64),
}

const GRID: usize = 8192;

fn uniform(rng: &mut ChaCha8Rng) -> f64 {
    // 53 random bits, in (0, 1): never 0, so ln U is finite.
    ((rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / 9_007_199_254_740_992.0)
}

fn rng_stream(seed: u64, stream: u64) -> ChaCha8Rng {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    r.set_stream(stream);
    r
}

pub(crate) fn check_config(cfg: &SynthesisConfig) -> Result<()> {
    let n = cfg.n_components;
    check(
        "n_components",
        n as f64,
        "1 <= n_components <= 100000",
        (1..=100_000).contains(&n),
    )?;
    check(
        "anchor_interval",
        cfg.anchor_interval as f64,
        "anchor_interval >= 1",
        cfg.anchor_interval >= 1,
    )?;
    check(
        "bin_mix",
        cfg.bin_mix,
        "0 <= bin_mix <= 1",
        (0.0..=1.0).contains(&cfg.bin_mix),
    )?;
    check(
        "jitter",
        cfg.jitter,
        "0 < jitter <= 1",
        cfg.jitter > 0.0 && cfg.jitter <= 1.0,
    )?;
    Ok(())
}

/// The seed-independent part of a synthesis: the spectrum's cumulative
/// energy on a fine grid over the band (Simpson per interval), and the
/// frequency bins of the configuration it was built for.
#[derive(Debug, Clone, PartialEq)]
pub struct EnergyGrid {
    lo: f64,
    hi: f64,
    h: f64,
    cum: Vec<f64>,
    m0: f64,
    /// Bins for (n_components, bin_mix bits) of the building configuration.
    bins: Option<(usize, u64, Vec<Bin>)>,
}

/// One frequency bin: grid positions x0, x1 of its edges and the cumulative
/// energy e0 at x0 and its energy e1 − e0.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Bin {
    x0: f64,
    x1: f64,
    e0: f64,
    energy: f64,
}

/// Fractional grid position where the cumulative array `c` reaches `v`.
fn invert(c: &[f64], v: f64) -> f64 {
    let j = c.partition_point(|&x| x < v).clamp(1, GRID);
    let (c0, c1) = (c[j - 1], c[j]);
    let f = if c1 > c0 {
        ((v - c0) / (c1 - c0)).clamp(0.0, 1.0)
    } else {
        0.5
    };
    (j - 1) as f64 + f
}

/// The `n` bins of the mixed measure μ = (1 − λ) E/m0 + λ (ω − lo)/(hi − lo)
/// (λ = `bin_mix`) on the grid `cum` of total energy `m0`.
fn bins(cum: &[f64], m0: f64, n: usize, lambda: f64) -> Vec<Bin> {
    let mu: Vec<f64> = cum
        .iter()
        .enumerate()
        .map(|(k, &e)| (1.0 - lambda) * e / m0 + lambda * k as f64 / GRID as f64)
        .collect();
    let value_at = |c: &[f64], x: f64| -> f64 {
        let j = (x.floor() as usize).min(GRID - 1);
        let f = x - j as f64;
        c[j] + f * (c[j + 1] - c[j])
    };
    (0..n)
        .map(|i| {
            let x0 = if i == 0 {
                0.0
            } else {
                invert(&mu, i as f64 / n as f64)
            };
            let x1 = if i + 1 == n {
                GRID as f64
            } else {
                invert(&mu, (i + 1) as f64 / n as f64)
            };
            let (e0, e1) = (value_at(cum, x0), value_at(cum, x1));
            Bin {
                x0,
                x1,
                e0,
                energy: (e1 - e0).max(0.0),
            }
        })
        .collect()
}

/// The sea's mean direction and the synthesis band of `cfg`: the band
/// [ω_lo, ω_hi] of the synthesis (validated).
pub(crate) fn check_sea(sea: &SeaState, cfg: &SynthesisConfig) -> Result<(f64, f64)> {
    // Within the range where the portable sin/cos keeps its accuracy
    // (fmath::SIN_COS_MAX_ARG, 1e6 rad), not ±2π: the angle is used as given
    // (no reduction, which would change the last bits), so a record an older
    // binary wrote with any direction in that range (e.g. `--wave-heading
    // 720`, 4π) is accepted and its sea synthesised from the same angle;
    // 1e300 rad (the angle lost) is refused.
    // The CLI reduces degrees beyond ±360° before converting.
    check(
        "mean_direction_rad",
        sea.mean_direction_rad,
        "-1e6 <= mean_direction_rad <= 1e6",
        sea.mean_direction_rad.abs() <= crate::fmath::SIN_COS_MAX_ARG,
    )?;
    let (lo, hi) = cfg
        .omega_range
        .unwrap_or_else(|| sea.spectrum.omega_range());
    check(
        "omega_min",
        lo,
        "0 <= omega_min < omega_max",
        lo >= 0.0 && lo < hi,
    )?;
    check("omega_max", hi, "omega_max > omega_min, finite", hi > lo)?;
    Ok((lo, hi))
}

impl EnergyGrid {
    /// Grid of `sea` over the band of `cfg` (validates the band and the energy).
    pub fn new(sea: &SeaState, cfg: &SynthesisConfig) -> Result<Self> {
        let (lo, hi) = check_sea(sea, cfg)?;
        // cumulative energy on a fine grid, Simpson per interval
        let h = (hi - lo) / GRID as f64;
        let mut cum = Vec::with_capacity(GRID + 1);
        cum.push(0.0);
        let mut acc = 0.0;
        let mut f0 = sea.spectrum.density(lo);
        for k in 0..GRID {
            let w0 = lo + h * k as f64;
            let fm = sea.spectrum.density(w0 + 0.5 * h);
            let f1 = sea.spectrum.density(lo + h * (k + 1) as f64);
            acc += h / 6.0 * (f0 + 4.0 * fm + f1);
            cum.push(acc);
            f0 = f1;
        }
        let m0 = acc;
        check(
            "spectrum_m0",
            m0,
            "spectrum with positive energy inside the frequency band",
            m0 > 0.0,
        )?;
        let bins = (cfg.n_components >= 1 && cfg.n_components <= 100_000).then(|| {
            (
                cfg.n_components,
                cfg.bin_mix.to_bits(),
                bins(&cum, m0, cfg.n_components, cfg.bin_mix),
            )
        });
        Ok(Self {
            lo,
            hi,
            h,
            cum,
            m0,
            bins,
        })
    }
}

impl WaveField {
    /// Discretise `sea` into `cfg.n_components` components.
    pub fn synthesise(sea: &SeaState, cfg: &SynthesisConfig) -> Result<Self> {
        check_config(cfg)?;
        let grid = EnergyGrid::new(sea, cfg)?;
        Self::synthesise_on(sea, cfg, &grid)
    }

    /// [`synthesise`](Self::synthesise) on a precomputed [`EnergyGrid`] of the
    /// same sea and band (the seed-independent part: a caller drawing many
    /// seeds of one sea builds it once). Identical results.
    pub fn synthesise_on(sea: &SeaState, cfg: &SynthesisConfig, grid: &EnergyGrid) -> Result<Self> {
        check_config(cfg)?;
        let n = cfg.n_components;
        let (lo, hi, h, m0) = (grid.lo, grid.hi, grid.h, grid.m0);
        let cum = &grid.cum;
        // seed-independent bins: the grid's own if it was built for this n and mix
        let computed;
        let bins = match &grid.bins {
            Some((gn, mix, b)) if *gn == n && *mix == cfg.bin_mix.to_bits() => b,
            _ => {
                computed = bins(cum, m0, n, cfg.bin_mix);
                &computed
            }
        };
        let mut rf = rng_stream(cfg.seed, 0);
        let mut rp = rng_stream(cfg.seed, 1);
        let mut ra = rng_stream(cfg.seed, 2);
        let mut rd = rng_stream(cfg.seed, 3);
        // directions: energy quantiles of the spreading at the Kronecker
        // (golden-ratio) sequence frac(u0 + i/φ), random offset u0, so every
        // band of neighbouring frequencies sees the whole directional
        // distribution (low-discrepancy single-summation model)
        let dirs: Vec<f64> = match &sea.spreading {
            Some(sp) => {
                let u0 = uniform(&mut rd);
                (0..n)
                    .map(|i| {
                        let p = u0 + i as f64 * 0.618_033_988_749_894_8;
                        sp.quantile(p - p.floor())
                    })
                    .collect()
            }
            None => vec![0.0; n],
        };
        let mut components = Vec::with_capacity(n);
        for (i, dir) in dirs.iter().enumerate() {
            let uf = match cfg.frequency_mode {
                FrequencyMode::RandomWithinBin => 0.5 + cfg.jitter * (uniform(&mut rf) - 0.5),
                FrequencyMode::BinMedian => 0.5,
            };
            let Bin { x0, x1, e0, energy } = bins[i];
            // frequency uniform in *energy* within the central `jitter` fraction of
            // the bin (unbiased for any response only with jitter = 1)
            let x = if energy > 0.0 {
                invert(cum, e0 + uf * energy).clamp(x0, x1)
            } else {
                x0 + uf * (x1 - x0)
            };
            let omega = lo + h * x;
            let phase = 2.0 * std::f64::consts::PI * uniform(&mut rp);
            let a_bin = (2.0 * energy).sqrt();
            let amplitude = if cfg.random_amplitudes {
                a_bin * (-fmath::ln(uniform(&mut ra))).sqrt()
            } else {
                a_bin
            };
            components.push(WaveComponent {
                omega,
                direction: sea.mean_direction_rad + dir,
                amplitude,
                phase,
            });
        }
        Ok(Self {
            components,
            m0_band: m0,
            omega_range: (lo, hi),
        })
    }

    /// The components.
    pub fn components(&self) -> &[WaveComponent] {
        &self.components
    }

    /// Variance m0 [m²] of the spectrum inside the synthesis band.
    pub fn m0_band(&self) -> f64 {
        self.m0_band
    }

    /// Frequency band [rad/s] used.
    pub fn omega_range(&self) -> (f64, f64) {
        self.omega_range
    }

    /// Elevation η [m] at global (x, y) [m] and time t [s], deep-water
    /// dispersion k = ω²/g: η = Σ a cos(ω t − k(x cos θ + y sin θ) + φ).
    pub fn elevation_at(&self, x: f64, y: f64, t: f64) -> f64 {
        self.components
            .iter()
            .map(|c| {
                let k = c.omega * c.omega / G;
                let (s, co) = fmath::sin_cos(c.direction);
                let arg = c.omega * t - k * (x * co + y * s) + c.phase;
                c.amplitude * fmath::sin_cos(arg).1
            })
            .sum()
    }
}

/// Phasor-recurrence evaluator of several linear outputs of the same
/// components: output o at step n is `Re Σᵢ c_{o,i} e^{i(ωᵢ tₙ + φᵢ)}`,
/// tₙ = t0 + n Δt.
#[derive(Debug, Clone)]
pub struct PhasorSynth {
    omega: Vec<f64>,
    phase: Vec<f64>,
    zr: Vec<f64>,
    zi: Vec<f64>,
    rr: Vec<f64>,
    ri: Vec<f64>,
    cr: Vec<Vec<f64>>,
    ci: Vec<Vec<f64>>,
    t0: f64,
    dt: f64,
    step: usize,
    anchor_interval: usize,
}

const LANES: usize = 4;

impl PhasorSynth {
    /// `omega`, `phase` per component; `outputs[o][i]` = complex coefficient
    /// c_{o,i}; start time t0 [s], step dt [s] (> 0).
    pub fn new(
        omega: &[f64],
        phase: &[f64],
        outputs: &[Vec<Complex>],
        t0: f64,
        dt: f64,
        anchor_interval: usize,
    ) -> Result<Self> {
        check("dt", dt, "dt > 0 s (finite)", dt > 0.0)?;
        check("t0", t0, "finite t0", true)?;
        check(
            "anchor_interval",
            anchor_interval as f64,
            "anchor_interval >= 1",
            anchor_interval >= 1,
        )?;
        // trailing components without a coefficient in any output (e.g. above
        // an RAO table's last frequency) are left out, whole lanes' worth at a
        // time: every kept component keeps its lane and its place in the
        // summation, and the ones left out only ever added ±0, so the outputs
        // are the same bit for bit
        let used = outputs
            .iter()
            .filter_map(|o| o.iter().rposition(|c| c.re != 0.0 || c.im != 0.0))
            .max()
            .map_or(0, |i| i + 1);
        let n = used.div_ceil(LANES).saturating_mul(LANES).min(omega.len());
        let (omega, phase) = (&omega[..n], &phase[..n.min(phase.len())]);
        let padded = n.div_ceil(LANES) * LANES;
        let pad = |v: &[f64]| {
            let mut p = v.to_vec();
            p.resize(padded, 0.0);
            p
        };
        let omega_p = pad(omega);
        let phase_p = pad(phase);
        let mut rr = vec![1.0; padded];
        let mut ri = vec![0.0; padded];
        for i in 0..padded {
            let (s, c) = fmath::sin_cos(omega_p[i] * dt);
            rr[i] = c;
            ri[i] = s;
        }
        let mut cr = Vec::with_capacity(outputs.len());
        let mut ci = Vec::with_capacity(outputs.len());
        for o in outputs {
            let mut a = vec![0.0; padded];
            let mut b = vec![0.0; padded];
            for (i, c) in o.iter().enumerate().take(n) {
                a[i] = c.re;
                b[i] = c.im;
            }
            cr.push(a);
            ci.push(b);
        }
        Ok(Self {
            omega: omega_p,
            phase: phase_p,
            zr: vec![0.0; padded],
            zi: vec![0.0; padded],
            rr,
            ri,
            cr,
            ci,
            t0,
            dt,
            step: 0,
            anchor_interval,
        })
    }

    /// Number of outputs.
    pub fn n_outputs(&self) -> usize {
        self.cr.len()
    }

    /// Time [s] of the next sample.
    pub fn time(&self) -> f64 {
        self.t0 + self.step as f64 * self.dt
    }

    fn anchor(&mut self) {
        let t = self.time();
        for i in 0..self.omega.len() {
            let (s, c) = fmath::sin_cos(self.omega[i] * t + self.phase[i]);
            self.zr[i] = c;
            self.zi[i] = s;
        }
    }

    /// Write the outputs at the current time into `out` (length ≥ n_outputs)
    /// and advance one step.
    pub fn next_into(&mut self, out: &mut [f64]) {
        if self.step - (self.step / self.anchor_interval) * self.anchor_interval == 0 {
            self.anchor();
        }
        for (o, slot) in out.iter_mut().enumerate().take(self.cr.len()) {
            *slot = dot(&self.cr[o], &self.ci[o], &self.zr, &self.zi);
        }
        for (((zr, zi), &rr), &ri) in self
            .zr
            .iter_mut()
            .zip(self.zi.iter_mut())
            .zip(&self.rr)
            .zip(&self.ri)
        {
            let (a, b) = (*zr, *zi);
            *zr = a * rr - b * ri;
            *zi = a * ri + b * rr;
        }
        self.step += 1;
    }
}

/// Σ (cr·zr − ci·zi) with a fixed 4-lane summation order (vectorisable and
/// deterministic).
fn dot(cr: &[f64], ci: &[f64], zr: &[f64], zi: &[f64]) -> f64 {
    let mut acc = [0.0f64; LANES];
    for (((a, b), c), d) in cr
        .chunks_exact(LANES)
        .zip(ci.chunks_exact(LANES))
        .zip(zr.chunks_exact(LANES))
        .zip(zi.chunks_exact(LANES))
    {
        for l in 0..LANES {
            acc[l] += a[l] * c[l] - b[l] * d[l];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

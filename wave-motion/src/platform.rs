//! Platform presets and the sea → platform → rail motion model
//! ([`PlatformMotion`]), the stepping API for the FMU and the landing coupling.

use std::str::FromStr;

use crate::complex::Complex;
use crate::deck::{rail_kinematics, RailConfig, RailKinematics, RigidMotion};
use crate::error::{in_range, Result};
use crate::fmath;
use crate::rao::{Dof, ParametricMode, ParametricPlatform, ResponseModel};
use crate::stats::SpectralMoments;
use crate::synthesis::{EnergyGrid, PhasorSynth, SeaState, SynthesisConfig, WaveField};

/// Built-in platforms. The three main presets are **BEM results**: RAO tables
/// formed from hydrodynamic databases computed with Capytaine 3.0.0
/// (`scripts/bem/bem.py`, checked in as `wave-motion/data/<name>.hydro.json`)
/// with the geometry, mass, inertia, mooring stiffness and additional linear
/// (viscous) damping of their definition reports (sources in each file's
/// `notes` and in docs/wave-motion.md); see [`crate::hydro`]. The earlier
/// parametric mass–spring–damper stand-ins ([`ParametricMode`]) remain under
/// their own names (`*-parametric`) for comparison; how far they are from the
/// BEM tables is in docs/wave-motion.md.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlatformPreset {
    /// 40 m × 40 m × 4 m draft box barge (issue 12): mass as displaced, KG at
    /// the waterline, plate inertia, mooring springs for 60 s surge/sway/yaw and
    /// 5 % critical viscous damping in surge, sway, roll, pitch, yaw — all
    /// **assumed**; hydrodynamics from BEM (1.25 m panels, lid).
    Barge,
    /// OC4 DeepCwind semi-submersible with the NREL 5-MW turbine (Robertson et
    /// al. 2014, NREL/TP-5000-60601: geometry, platform mass and inertia,
    /// linearised mooring, Eq. 5-15); viscous damping **assumed** (the report's
    /// model uses Morison drag, no linear damping).
    SemiSub,
    /// OC3-Hywind spar with the NREL 5-MW turbine (Jonkman 2010,
    /// NREL/TP-500-47535: geometry, mass, inertia, mooring Eq. 5-3 and the
    /// additional linear damping and yaw spring of Table 5-1).
    Spar,
    /// The former parametric barge (all parameters assumed; see [`ParametricMode`]).
    BargeParametric,
    /// The former parametric OC4-like semi-submersible.
    SemiSubParametric,
    /// The former parametric OC3-like spar.
    SparParametric,
}

static BEM_DB: [std::sync::OnceLock<crate::hydro::HydroDb>; 3] = [
    std::sync::OnceLock::new(),
    std::sync::OnceLock::new(),
    std::sync::OnceLock::new(),
];
static BEM_RAO: [std::sync::OnceLock<crate::rao::RaoSet>; 3] = [
    std::sync::OnceLock::new(),
    std::sync::OnceLock::new(),
    std::sync::OnceLock::new(),
];

impl PlatformPreset {
    /// The BEM presets (the platforms used by default everywhere).
    pub const ALL: [PlatformPreset; 3] = [Self::Barge, Self::SemiSub, Self::Spar];
    /// The parametric stand-ins, in the same order as [`ALL`](Self::ALL).
    pub const PARAMETRIC: [PlatformPreset; 3] = [
        Self::BargeParametric,
        Self::SemiSubParametric,
        Self::SparParametric,
    ];

    /// CLI name: `barge`, `semisub`, `spar`, `barge-parametric`, `semisub-parametric`, `spar-parametric`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Barge => "barge",
            Self::SemiSub => "semisub",
            Self::Spar => "spar",
            Self::BargeParametric => "barge-parametric",
            Self::SemiSubParametric => "semisub-parametric",
            Self::SparParametric => "spar-parametric",
        }
    }

    fn bem_index(self) -> Option<usize> {
        match self {
            Self::Barge => Some(0),
            Self::SemiSub => Some(1),
            Self::Spar => Some(2),
            _ => None,
        }
    }

    /// The BEM hydrodynamic database of a BEM preset (`None` for the parametric ones);
    /// parsed once per process from the checked-in JSON.
    pub fn hydro_db(self) -> Option<&'static crate::hydro::HydroDb> {
        let i = self.bem_index()?;
        Some(BEM_DB[i].get_or_init(|| {
            let (text, name) = match i {
                0 => (
                    include_str!("../data/barge.hydro.json"),
                    "data/barge.hydro.json",
                ),
                1 => (
                    include_str!("../data/semisub.hydro.json"),
                    "data/semisub.hydro.json",
                ),
                _ => (
                    include_str!("../data/spar.hydro.json"),
                    "data/spar.hydro.json",
                ),
            };
            // checked in and covered by the tests: a failure here is a build defect
            crate::hydro::HydroDb::from_json_str(text, name)
                .unwrap_or_else(|e| panic!("built-in platform database: {e}"))
        }))
    }

    /// The parametric model: the preset's own for the `*-parametric` presets,
    /// the parametric counterpart for the BEM ones.
    pub fn parametric(self) -> ParametricPlatform {
        let m = |tn: f64, z: f64, d: f64| {
            Some(ParametricMode {
                natural_period_s: tn,
                damping_ratio: z,
                static_gain: 1.0,
                rolloff_depth_m: d,
                length_m: 0.0,
                beam_m: 0.0,
            })
        };
        // 40 m × 40 m box waterplane
        let b = |tn: f64, z: f64, d: f64| {
            m(tn, z, d).map(|p| ParametricMode {
                length_m: 40.0,
                beam_m: 40.0,
                ..p
            })
        };
        match self {
            // Rectangular barge, 40 m × 40 m, 4 m draft. All parameters **assumed**
            // (order of magnitude of a shallow-draft barge such as the ITI Energy
            // barge, Jonkman 2007, NREL/TP-500-41958); box factor L = B = 40 m.
            Self::Barge | Self::BargeParametric => ParametricPlatform {
                surge: b(60.0, 0.10, 2.0),
                sway: b(60.0, 0.10, 2.0),
                heave: b(5.0, 0.30, 4.0),
                roll: b(6.0, 0.25, 4.0),
                pitch: b(6.0, 0.25, 4.0),
            },
            // OC4-like: Tn from Robertson et al. 2014 (heave 17.3 s, roll/pitch
            // 26.8 s, surge 107 s); ζ and depths assumed.
            Self::SemiSub | Self::SemiSubParametric => ParametricPlatform {
                surge: m(107.0, 0.10, 13.0),
                sway: m(107.0, 0.10, 13.0),
                heave: m(17.3, 0.10, 20.0),
                roll: m(26.8, 0.08, 20.0),
                pitch: m(26.8, 0.08, 20.0),
            },
            // OC3-like: Tn rounded (Jonkman 2010); ζ and depths assumed.
            Self::Spar | Self::SparParametric => ParametricPlatform {
                surge: m(125.0, 0.05, 30.0),
                sway: m(125.0, 0.05, 30.0),
                heave: m(31.0, 0.05, 60.0),
                roll: m(29.0, 0.05, 30.0),
                pitch: m(29.0, 0.05, 30.0),
            },
        }
    }

    /// As a [`ResponseModel`]: the BEM RAO tables (with the database's viscous
    /// damping; built once per process) or the parametric modes.
    pub fn response(self) -> ResponseModel {
        match self.bem_index() {
            Some(i) => ResponseModel::Table(
                BEM_RAO[i]
                    .get_or_init(|| {
                        let db = self.hydro_db().expect("BEM preset");
                        db.rao_set(
                            &db.viscous_damping,
                            &crate::hydro::RaoGridOptions::default(),
                        )
                        .unwrap_or_else(|e| panic!("built-in platform database: {e}"))
                    })
                    .clone(),
            ),
            None => ResponseModel::Parametric(self.parametric()),
        }
    }

    /// The BEM preset's RAO tables with another additional linear (viscous)
    /// damping B_v per DOF [N/(m/s), N m/(rad/s)] (see [`crate::hydro`]).
    /// Errors for a parametric preset (its damping is its ζ) and for a negative
    /// or non-finite entry.
    pub fn response_with_damping(self, b_v: &[f64; 6]) -> Result<ResponseModel> {
        let db = self.hydro_db().ok_or_else(|| crate::WaveError::Table {
            source_name: self.name().into(),
            message: "additional viscous damping applies to BEM presets and hydrodynamic databases, not to parametric modes (set their damping_ratio)".into(),
        })?;
        Ok(ResponseModel::Table(
            db.rao_set(b_v, &crate::hydro::RaoGridOptions::default())?,
        ))
    }
}

impl FromStr for PlatformPreset {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s.trim().to_ascii_lowercase().as_str() {
            "barge" => Ok(Self::Barge),
            "semisub" | "semi-sub" | "semi" | "oc4" => Ok(Self::SemiSub),
            "spar" | "oc3" => Ok(Self::Spar),
            "barge-parametric" => Ok(Self::BargeParametric),
            "semisub-parametric" => Ok(Self::SemiSubParametric),
            "spar-parametric" => Ok(Self::SparParametric),
            other => Err(format!(
                "unknown platform `{other}`: allowed barge, semisub, spar (BEM) or barge-parametric, semisub-parametric, spar-parametric"
            )),
        }
    }
}

/// Everything [`PlatformMotion::new`] needs. Deserialised with
/// [`PlatformMotionConfig::validate`] (the checks [`PlatformMotion::new`]
/// makes before it synthesises), unknown fields rejected.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "PlatformMotionConfigFields")]
pub struct PlatformMotionConfig {
    /// Sea state.
    pub sea: SeaState,
    /// Discretisation / seed.
    pub synthesis: SynthesisConfig,
    /// Platform response.
    pub response: ResponseModel,
    /// Heading of the platform x axis [rad], anticlockwise from global x. The
    /// relative wave heading of component i is β = θᵢ − this.
    pub platform_heading_rad: f64,
    /// Rail position and axis.
    pub rail: RailConfig,
}

/// The serialised fields of a [`PlatformMotionConfig`], before validation.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct PlatformMotionConfigFields {
    sea: SeaState,
    synthesis: SynthesisConfig,
    response: ResponseModel,
    platform_heading_rad: f64,
    rail: RailConfig,
}

impl TryFrom<PlatformMotionConfigFields> for PlatformMotionConfig {
    type Error = crate::WaveError;
    fn try_from(f: PlatformMotionConfigFields) -> Result<Self> {
        let c = Self {
            sea: f.sea,
            synthesis: f.synthesis,
            response: f.response,
            platform_heading_rad: f.platform_heading_rad,
            rail: f.rail,
        };
        c.validate()?;
        Ok(c)
    }
}

impl PlatformMotionConfig {
    /// Check everything that does not need the synthesis (the spectrum's
    /// energy in the band is checked when the sea is synthesised): the rail,
    /// the headings, a parametric response's modes, the synthesis settings,
    /// an explicit frequency band. [`PlatformMotion::new`] calls it; errors
    /// name the field and the allowed range.
    pub fn validate(&self) -> Result<()> {
        self.rail.validate()?;
        in_range(
            "platform_heading_rad",
            self.platform_heading_rad,
            -std::f64::consts::TAU,
            std::f64::consts::TAU,
            "-2π <= platform_heading_rad <= 2π",
        )?;
        if let ResponseModel::Parametric(p) = &self.response {
            p.validate()?;
        }
        crate::synthesis::check_config(&self.synthesis)?;
        crate::synthesis::check_sea(&self.sea, &self.synthesis)?;
        Ok(())
    }

    /// A preset platform in a long-crested JONSWAP sea (DNV γ) travelling along
    /// the platform x axis, rail at the reference point along x.
    pub fn preset(hs: f64, tp: f64, preset: PlatformPreset, seed: u64) -> Result<Self> {
        Ok(Self {
            sea: SeaState::long_crested(crate::Spectrum::jonswap(hs, tp)?),
            synthesis: SynthesisConfig {
                seed,
                ..SynthesisConfig::default()
            },
            response: preset.response(),
            platform_heading_rad: 0.0,
            rail: RailConfig::default(),
        })
    }
}

/// Full state at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DeckKinematics {
    /// Time t [s].
    pub t: f64,
    /// Wave elevation η [m] at the motion reference point (undisturbed incident wave).
    pub eta: f64,
    /// Platform rigid-body motion.
    pub motion: RigidMotion,
    /// Rail point and attitude.
    pub rail: RailKinematics,
}

/// Sea state → platform motion → rail kinematics. Cheap to construct
/// (N components × 6 RAO evaluations) and to sample at arbitrary t
/// ([`sample`](Self::sample), N portable sin/cos); long records use the
/// phasor recurrence ([`for_each_sample`](Self::for_each_sample)).
#[derive(Debug, Clone)]
pub struct PlatformMotion {
    field: WaveField,
    /// a_i H_dof(ω_i, β_i) per DOF (empty when the DOF has no response).
    coef: [Vec<Complex>; 6],
    rail: RailConfig,
    anchor_interval: usize,
}

impl PlatformMotion {
    /// Build from a configuration (validates everything; errors name the field).
    pub fn new(config: PlatformMotionConfig) -> Result<Self> {
        Self::build(config, None)
    }

    /// [`new`](Self::new) on a precomputed [`EnergyGrid`] of `config.sea` and
    /// `config.synthesis`'s band (built once for many seeds of one sea;
    /// identical results).
    pub fn new_on_grid(config: PlatformMotionConfig, grid: &EnergyGrid) -> Result<Self> {
        Self::build(config, Some(grid))
    }

    fn build(config: PlatformMotionConfig, grid: Option<&EnergyGrid>) -> Result<Self> {
        config.validate()?;
        let field = match grid {
            Some(g) => WaveField::synthesise_on(&config.sea, &config.synthesis, g)?,
            None => WaveField::synthesise(&config.sea, &config.synthesis)?,
        };
        let points: Vec<(f64, f64)> = field
            .components()
            .iter()
            .map(|w| (w.omega, w.direction - config.platform_heading_rad))
            .collect();
        let mut coef = config.response.rao_points(&points);
        for c in coef.iter_mut() {
            for (z, w) in c.iter_mut().zip(field.components()) {
                *z = z.scale(w.amplitude);
            }
            if !c.iter().any(|z| z.re != 0.0 || z.im != 0.0) {
                *c = Vec::new();
            }
        }
        Ok(Self {
            field,
            coef,
            rail: config.rail,
            anchor_interval: config.synthesis.anchor_interval,
        })
    }

    /// The discretised sea.
    pub fn wave_field(&self) -> &WaveField {
        &self.field
    }

    /// Rail configuration.
    pub fn rail(&self) -> &RailConfig {
        &self.rail
    }

    /// Whether `dof` responds at all.
    pub fn has_dof(&self, dof: Dof) -> bool {
        !self.coef[dof.index()].is_empty()
    }

    /// State at time t [s] (direct evaluation, portable sin/cos; any t, any order).
    pub fn sample(&self, t: f64) -> DeckKinematics {
        let comps = self.field.components();
        let mut eta = 0.0;
        let mut m = RigidMotion::default();
        // phasors e^{i(ω t + φ)}
        let z: Vec<(f64, f64)> = comps
            .iter()
            .map(|c| {
                let (s, co) = fmath::sin_cos(c.omega * t + c.phase);
                eta += c.amplitude * co;
                (co, s)
            })
            .collect();
        for dof in Dof::ALL {
            let cf = &self.coef[dof.index()];
            if cf.is_empty() {
                continue;
            }
            let (mut x, mut v, mut a) = (0.0, 0.0, 0.0);
            for ((c, &(zr, zi)), w) in cf.iter().zip(&z).zip(comps) {
                let re = c.re * zr - c.im * zi; // Re(c z)
                let im = c.re * zi + c.im * zr; // Im(c z)
                x += re;
                v -= w.omega * im; // Re(iω c z)
                a -= w.omega * w.omega * re; // Re(−ω² c z)
            }
            m.disp[dof.index()] = x;
            m.vel[dof.index()] = v;
            m.acc[dof.index()] = a;
        }
        DeckKinematics {
            t,
            eta,
            motion: m,
            rail: rail_kinematics(&self.rail, &m),
        }
    }

    /// Evaluate `n` samples at t0, t0 + dt, … with the phasor recurrence and
    /// pass each to `f`. dt [s] > 0.
    pub fn for_each_sample(
        &self,
        t0: f64,
        dt: f64,
        n: usize,
        mut f: impl FnMut(&DeckKinematics),
    ) -> Result<()> {
        self.try_for_each_sample(t0, dt, n, |s| {
            f(s);
            Ok::<(), std::convert::Infallible>(())
        })
        .map(|r| r.unwrap_or_else(|e| match e {}))
    }

    /// As [`for_each_sample`](Self::for_each_sample), but `f` may stop the
    /// record early with an error (e.g. a full disk while streaming), which
    /// is returned as the inner `Err`.
    pub fn try_for_each_sample<E>(
        &self,
        t0: f64,
        dt: f64,
        n: usize,
        mut f: impl FnMut(&DeckKinematics) -> std::result::Result<(), E>,
    ) -> Result<std::result::Result<(), E>> {
        let mut series = self.series(t0, dt)?;
        for _ in 0..n {
            if let Err(e) = f(&series.next_sample()) {
                return Ok(Err(e));
            }
        }
        Ok(Ok(()))
    }

    /// The samples at t0, t0 + dt, … one at a time, by the phasor recurrence
    /// of [`for_each_sample`](Self::for_each_sample) (no sin/cos per sample
    /// after the first; re-anchored every `anchor_interval` samples). dt [s] > 0.
    pub fn series(&self, t0: f64, dt: f64) -> Result<MotionSeries> {
        let (synth, present) = self.synth(t0, dt, true)?;
        Ok(MotionSeries {
            buf: vec![0.0; synth.n_outputs()],
            synth,
            present,
            rail: self.rail,
        })
    }

    /// The rigid motions alone at t0, t0 + dt, … (dt [s] > 0): the
    /// displacement, velocity and acceleration of [`series`](Self::series)
    /// bit for bit, without the wave elevation's output and the reference
    /// rail's kinematics (for a caller that evaluates the rail elsewhere,
    /// e.g. where the carriage is).
    pub fn rigid_series(&self, t0: f64, dt: f64) -> Result<RigidSeries> {
        let (synth, present) = self.synth(t0, dt, false)?;
        Ok(RigidSeries {
            buf: vec![0.0; synth.n_outputs()],
            synth,
            present,
        })
    }

    /// The phasor evaluator of the responding DOFs' displacement, velocity
    /// and acceleration (outputs 3k, 3k + 1, 3k + 2 of DOF `present[k]`),
    /// after the elevation (output 0) when `eta`. Each output is its own
    /// dot product, so leaving the elevation out changes no other output.
    fn synth(&self, t0: f64, dt: f64, eta: bool) -> Result<(PhasorSynth, Vec<usize>)> {
        let comps = self.field.components();
        let omega: Vec<f64> = comps.iter().map(|c| c.omega).collect();
        let phase: Vec<f64> = comps.iter().map(|c| c.phase).collect();
        let mut outputs: Vec<Vec<Complex>> = Vec::with_capacity(19);
        if eta {
            outputs.push(
                comps
                    .iter()
                    .map(|c| Complex::new(c.amplitude, 0.0))
                    .collect(),
            );
        }
        let mut present = Vec::new();
        for dof in Dof::ALL {
            let cf = &self.coef[dof.index()];
            if cf.is_empty() {
                continue;
            }
            present.push(dof.index());
            outputs.push(cf.clone());
            outputs.push(
                cf.iter()
                    .zip(&omega)
                    .map(|(c, &w)| (Complex::I * *c).scale(w))
                    .collect(),
            );
            outputs.push(
                cf.iter()
                    .zip(&omega)
                    .map(|(c, &w)| c.scale(-w * w))
                    .collect(),
            );
        }
        let synth = PhasorSynth::new(&omega, &phase, &outputs, t0, dt, self.anchor_interval)?;
        Ok((synth, present))
    }

    /// `n` samples from t0 with step dt (see [`for_each_sample`](Self::for_each_sample)).
    pub fn time_series(&self, t0: f64, dt: f64, n: usize) -> Result<Vec<DeckKinematics>> {
        let mut v = Vec::with_capacity(n);
        self.for_each_sample(t0, dt, n, |s| v.push(*s))?;
        Ok(v)
    }

    /// A bound on the `n`-th time derivative of `dof`'s motion over all t:
    /// Σ |aᵢHᵢ| ωᵢⁿ (each component's amplitude of that derivative, all
    /// in phase at worst) [m/sⁿ or rad/sⁿ]; 0 for a DOF without response.
    /// E.g. n = 6 bounds the error of a quintic Hermite interpolant of the
    /// motion (offshore `deck::hermite5_error_bound`).
    pub fn derivative_bound(&self, dof: Dof, n: i32) -> f64 {
        self.coef[dof.index()]
            .iter()
            .zip(self.field.components())
            .map(|(c, w)| c.abs() * w.omega.powi(n))
            .sum()
    }

    /// Spectral moments of the *discretised* response of `dof`
    /// (Σ ½|aᵢHᵢ|² ωᵢⁿ): what an infinitely long record of this realisation gives.
    pub fn discrete_moments(&self, dof: Dof) -> SpectralMoments {
        let cf = &self.coef[dof.index()];
        SpectralMoments::from_lines(
            self.field
                .components()
                .iter()
                .zip(cf)
                .map(|(w, c)| (w.omega, 0.5 * c.norm_sqr())),
        )
    }
}

/// Successive platform samples at t0, t0 + dt, … ([`PlatformMotion::series`]).
#[derive(Debug, Clone)]
pub struct MotionSeries {
    synth: PhasorSynth,
    present: Vec<usize>,
    buf: Vec<f64>,
    rail: RailConfig,
}

impl MotionSeries {
    /// Time [s] of the next sample.
    pub fn time(&self) -> f64 {
        self.synth.time()
    }

    /// The next sample (and advance one step).
    pub fn next_sample(&mut self) -> DeckKinematics {
        let t = self.synth.time();
        self.synth.next_into(&mut self.buf);
        let m = unpack(&self.present, &self.buf[1..]);
        DeckKinematics {
            t,
            eta: self.buf[0],
            motion: m,
            rail: rail_kinematics(&self.rail, &m),
        }
    }
}

/// DOF `present[k]`'s displacement, velocity, acceleration at `buf[3k..3k + 3]`.
fn unpack(present: &[usize], buf: &[f64]) -> RigidMotion {
    let mut m = RigidMotion::default();
    for (k, &d) in present.iter().enumerate() {
        m.disp[d] = buf[3 * k];
        m.vel[d] = buf[3 * k + 1];
        m.acc[d] = buf[3 * k + 2];
    }
    m
}

/// Successive rigid motions at t0, t0 + dt, … ([`PlatformMotion::rigid_series`]).
#[derive(Debug, Clone)]
pub struct RigidSeries {
    synth: PhasorSynth,
    present: Vec<usize>,
    buf: Vec<f64>,
}

impl RigidSeries {
    /// Time [s] of the next sample.
    pub fn time(&self) -> f64 {
        self.synth.time()
    }

    /// The next rigid motion (and advance one step).
    pub fn next_motion(&mut self) -> RigidMotion {
        self.synth.next_into(&mut self.buf);
        unpack(&self.present, &self.buf)
    }
}

/// Spectral moments of the response of `dof` from the continuous spectra:
/// S_R(ω) = S(ω) ∫ |H(ω, θ̄ + Δ − ψ)|² D(Δ) dΔ, integrated over `omega_range`
/// [rad/s] with Simpson's rule (4000 intervals); the direction integral uses
/// 64 equal-energy direction bins of the spreading (exact for long-crested seas).
pub fn response_moments(
    sea: &SeaState,
    response: &ResponseModel,
    platform_heading_rad: f64,
    dof: Dof,
    omega_range: (f64, f64),
) -> SpectralMoments {
    let offsets = match &sea.spreading {
        Some(s) => s.equal_energy_offsets(64),
        None => vec![0.0],
    };
    let h2 = |w: f64| -> f64 {
        offsets
            .iter()
            .map(|d| {
                response
                    .rao(dof, w, sea.mean_direction_rad + d - platform_heading_rad)
                    .norm_sqr()
            })
            .sum::<f64>()
            / offsets.len() as f64
    };
    SpectralMoments::from_density(
        |w| h2(w) * sea.spectrum.density(w),
        omega_range.0,
        omega_range.1,
        4000,
    )
}

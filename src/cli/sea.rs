//! The sea-state options shared by every command that takes a sea (`waves`,
//! `run`, and `land`, `launch`, `campaign`): one set of names, help texts,
//! units and defaults, and one function that turns them into a
//! [`wave_motion::PlatformMotionConfig`].
//!
//! ```ignore
//! #[derive(clap::Args)]
//! struct MyArgs {
//!     #[command(flatten)]
//!     sea: elektrail::cli::sea::SeaArgs,
//! }
//! let sea = args.sea.build()?;   // Ok(None): fixed ground; Err: names the option
//! ```
//!
//! Sea options given without a sea state (`--platform barge` without `--hs`)
//! are an error, not silently ignored. Validity checks
//! ([`wave_motion::validity`]): steepness beyond DNV-RP-C205's limit or a roll
//! / pitch response beyond the small-angle range warn (stderr); a breaking
//! steepness (> 1/7) or a response beyond 30° is an error.

use std::path::PathBuf;

use serde_json::{json, Value};
use wave_motion::validity::{self, Severity};
use wave_motion::{
    CosineSpreading, HydroDb, Jonswap, PlatformMotion, PlatformMotionConfig, PlatformPreset,
    RailConfig, RaoGridOptions, RaoSet, ResponseModel, SeaState, Spectrum, SynthesisConfig,
    TabulatedSpectrum,
};

use super::verdict::CliError;

/// Default seed of the sea state.
pub const DEFAULT_SEED: u64 = 11;
/// Default platform preset.
pub const DEFAULT_PLATFORM: PlatformPreset = PlatformPreset::SemiSub;
/// Default rail reference point (x forward, y port, z up) [m]: the landing zone.
pub const DEFAULT_RAIL: [f64; 3] = [20.0, 0.0, 15.0];
/// Default number of wave components.
pub const DEFAULT_COMPONENTS: usize = 200;

/// Sea-state options (flatten into a command with `#[command(flatten)]`).
/// Defaults: seed 11, platform semisub, rail point (20, 0, 15) m, heading 0°.
#[derive(clap::Args, Debug, Clone, Default, PartialEq)]
#[command(next_help_heading = "Sea state (all need --hs and --tp, or --spectrum-csv)")]
pub struct SeaArgs {
    /// Significant wave height Hs [m], > 0 (JONSWAP, DNV-RP-C205 §3.5.5). Without it: fixed ground.
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    pub hs: Option<f64>,
    /// Peak period Tp [s], > 0 (with --hs).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub tp: Option<f64>,
    /// JONSWAP peak-enhancement factor γ [-], 1…10 [default: DNV rule from Tp/√Hs].
    #[arg(long, allow_negative_numbers = true)]
    pub gamma: Option<f64>,
    /// Tabulated spectrum CSV (columns omega_rad_s, s_m2_s_rad) instead of --hs/--tp.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["hs", "tp", "gamma"])]
    pub spectrum_csv: Option<PathBuf>,
    /// Mean wave propagation direction relative to the platform x axis [deg]
    /// (0 = towards +x, head/following seas along the rail; 90 = beam seas) [default: 0].
    #[arg(
        long,
        allow_negative_numbers = true,
        alias = "wave-dir-deg",
        value_name = "DEG"
    )]
    pub wave_heading: Option<f64>,
    /// cos-2s directional spreading exponent s [-], 0.5…200 [default: long-crested].
    #[arg(
        long,
        allow_negative_numbers = true,
        alias = "spreading-s",
        value_name = "S"
    )]
    pub spreading: Option<f64>,
    /// Platform preset: barge (40 m × 40 m × 4 m box), semisub (OC4 DeepCwind) or spar
    /// (OC3-Hywind) — RAO tables from Capytaine BEM databases — or the former parametric
    /// models barge-parametric, semisub-parametric, spar-parametric [default: semisub].
    /// Not with --rao-csv or --hydro-json.
    #[arg(long, conflicts_with_all = ["rao_csv", "hydro_json"])]
    pub platform: Option<String>,
    /// BEM hydrodynamic database JSON (mass, stiffness, mooring, A(ω), B(ω), excitation;
    /// format of wave-motion/data/*.hydro.json, written by scripts/bem/bem.py) instead of
    /// a preset: its RAOs are solved with its own or the --viscous-damping values.
    #[arg(long, value_name = "FILE", conflicts_with = "rao_csv")]
    pub hydro_json: Option<PathBuf>,
    /// Additional linear (viscous) damping B_v per DOF, six comma-separated values:
    /// surge,sway,heave [N/(m/s)],roll,pitch,yaw [N m/(rad/s)], each >= 0, replacing the
    /// BEM preset's or --hydro-json file's (B_v in [−ω²(M+A) + iω(B+B_v) + C+K] ξ = X).
    /// Not with --rao-csv (an RAO table has no impedance to add damping to) or a
    /// parametric preset.
    #[arg(
        long,
        value_name = "B1,…,B6",
        value_delimiter = ',',
        allow_negative_numbers = true,
        conflicts_with = "rao_csv"
    )]
    pub viscous_damping: Option<Vec<f64>>,
    /// RAO table CSV (dof, omega_rad_s, heading_rad, amp, phase_rad) instead of a preset.
    /// Headings must cover the circle (or use --rao-mirror); the RAO is zero above the
    /// table's highest omega.
    #[arg(long, value_name = "FILE")]
    pub rao_csv: Option<PathBuf>,
    /// The --rao-csv body is port–starboard symmetric: complete the table by β → −β
    /// (sway, roll, yaw sign-flipped), e.g. for a table over headings 0…π.
    #[arg(long, requires = "rao_csv")]
    pub rao_mirror: bool,
    /// Seed of the sea state (same seed → bit-identical record on any machine) [default: 11].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Number of wave components, 1…100000 [default: 200].
    #[arg(long)]
    pub components: Option<usize>,
    /// Rayleigh-distributed component amplitudes [default: deterministic].
    #[arg(long)]
    pub rayleigh: bool,
    /// Rail reference point x in platform axes [m], forward [default: 20].
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    pub rail_x: Option<f64>,
    /// Rail reference point y [m], to port [default: 0].
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    pub rail_y: Option<f64>,
    /// Rail reference point z [m], up, above the motion reference point [default: 15].
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    pub rail_z: Option<f64>,
    /// Rail axis heading on the deck [deg], anticlockwise from platform x [default: 0].
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "DEG",
        alias = "rail-heading-deg"
    )]
    pub rail_heading: Option<f64>,
}

/// A built sea: the configuration, the motion model and a one-line label.
#[derive(Debug, Clone)]
pub struct Sea {
    /// The configuration [`PlatformMotion`] was built from.
    pub config: PlatformMotionConfig,
    /// Sea state → platform → rail.
    pub motion: PlatformMotion,
    /// Platform name (`barge`, `semisub`, `spar`, `*-parametric`, `RAO table FILE` or `BEM database FILE`).
    pub platform: String,
    /// Validity warnings (already printed to stderr by [`SeaArgs::build`]).
    pub warnings: Vec<String>,
}

fn finite(name: &str, v: f64) -> Result<f64, CliError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(CliError::usage(format!(
            "--{name} {}: must be a finite number",
            elektrail_model::number::Shown(v)
        )))
    }
}

/// `--wave-heading DEG` in radians: any finite number of degrees, reduced
/// into [−360°, 360°] first when beyond (`%`, exact), so the radians are
/// within ±2π (the library accepts ±1e6 rad for `mean_direction_rad`); a heading
/// within ±360° converts as it always did (the same bits in a record).
fn wave_heading_rad(deg: f64) -> Result<f64, CliError> {
    let d = finite("wave-heading", deg)?;
    Ok(if d.abs() > 360.0 { d % 360.0 } else { d }.to_radians())
}

impl SeaArgs {
    /// Options given that only make sense with a sea state.
    fn sea_only_options(&self) -> Vec<&'static str> {
        let mut v = Vec::new();
        let mut add = |set: bool, n| {
            if set {
                v.push(n)
            }
        };
        add(self.gamma.is_some(), "--gamma");
        add(self.wave_heading.is_some(), "--wave-heading");
        add(self.spreading.is_some(), "--spreading");
        add(self.platform.is_some(), "--platform");
        add(self.rao_csv.is_some(), "--rao-csv");
        add(self.hydro_json.is_some(), "--hydro-json");
        add(self.viscous_damping.is_some(), "--viscous-damping");
        add(self.seed.is_some(), "--seed");
        add(self.components.is_some(), "--components");
        add(self.rayleigh, "--rayleigh");
        add(self.rail_x.is_some(), "--rail-x");
        add(self.rail_y.is_some(), "--rail-y");
        add(self.rail_z.is_some(), "--rail-z");
        add(self.rail_heading.is_some(), "--rail-heading");
        v
    }

    /// Whether a sea state is given (`--hs`/`--tp` or `--spectrum-csv`).
    pub fn has_sea(&self) -> bool {
        self.hs.is_some() || self.tp.is_some() || self.spectrum_csv.is_some()
    }

    /// The configuration, or `None` for fixed ground. Sea options without a
    /// sea state, a missing --tp/--hs, or an invalid value are errors naming
    /// the option.
    pub fn config(&self) -> Result<Option<PlatformMotionConfig>, CliError> {
        let Some(spectrum) = self.spectrum()? else {
            return Ok(None);
        };
        let response = self.response()?;
        self.assemble(spectrum, response).map(Some)
    }

    /// The spectrum, or `None` for fixed ground (sea options without a sea
    /// state are an error).
    fn spectrum(&self) -> Result<Option<Spectrum>, CliError> {
        if !self.has_sea() {
            let given = self.sea_only_options();
            if !given.is_empty() {
                return Err(CliError::usage(format!(
                    "{} given without a sea state: add --hs [m] and --tp [s] (or --spectrum-csv), \
                     or drop {} for fixed ground",
                    given.join(", "),
                    if given.len() == 1 { "it" } else { "them" }
                )));
            }
            return Ok(None);
        }
        let spectrum = match (&self.spectrum_csv, self.hs, self.tp) {
            (Some(path), _, _) => Spectrum::Tabulated(
                crate::input::read_text(path, MAX_RAO_CSV_BYTES, "a spectrum table")
                    .and_then(|t| {
                        TabulatedSpectrum::from_csv_str(&t, &path.display().to_string())
                            .map_err(|e| e.to_string())
                    })
                    .map_err(|e| CliError::usage(format!("--spectrum-csv: {e}")))?,
            ),
            (None, Some(hs), Some(tp)) => {
                let j = match self.gamma {
                    Some(g) => Jonswap::with_gamma(hs, tp, g),
                    None => Jonswap::new(hs, tp),
                };
                Spectrum::Jonswap(j.map_err(|e| {
                    CliError::usage(format!(
                        "--{}",
                        e.to_string().trim_start_matches("invalid ")
                    ))
                })?)
            }
            (None, Some(_), None) => {
                return Err(CliError::usage("--hs needs --tp [s] (the peak period)"))
            }
            (None, None, _) => {
                return Err(CliError::usage(
                    "--tp needs --hs [m] (the significant wave height)",
                ))
            }
        };
        Ok(Some(spectrum))
    }

    /// The platform response of the options: `--rao-csv` (read and parsed
    /// by [`rao_csv_response`]), `--hydro-json`, or the preset (with
    /// `--viscous-damping`).
    fn response(&self) -> Result<ResponseModel, CliError> {
        Ok(match (&self.rao_csv, &self.hydro_json) {
            (Some(path), _) => {
                let text =
                    read_rao_csv(path).map_err(|e| CliError::usage(format!("--rao-csv: {e}")))?;
                rao_csv_response(&text, &path.display().to_string(), self.rao_mirror)
                    .map_err(|e| CliError::usage(format!("--rao-csv: {e}")))?
            }
            (None, Some(path)) => {
                let db =
                    crate::input::read_text(path, MAX_RAO_CSV_BYTES, "a hydrodynamic database")
                        .and_then(|t| {
                            HydroDb::from_json_str(&t, &path.display().to_string())
                                .map_err(|e| e.to_string())
                        })
                        .map_err(|e| CliError::usage(format!("--hydro-json: {e}")))?;
                let b_v = self.viscous_damping()?.unwrap_or(db.viscous_damping);
                ResponseModel::Table(
                    db.rao_set(&b_v, &RaoGridOptions::default())
                        .map_err(|e| CliError::usage(format!("--hydro-json: {e}")))?,
                )
            }
            (None, None) => match self.viscous_damping()? {
                Some(b_v) => self
                    .preset()?
                    .response_with_damping(&b_v)
                    .map_err(|e| CliError::usage(format!("--viscous-damping: {e}")))?,
                None => self.preset()?.response(),
            },
        })
    }

    /// [`config`](Self::config) with the platform response already built
    /// (the response options are not read): a campaign's RAO table, read
    /// and parsed once ([`rao_csv_response`]), gives the configuration that
    /// `--rao-csv FILE [--rao-mirror]` with the same other options gives.
    pub fn config_with_response(
        &self,
        response: ResponseModel,
    ) -> Result<Option<PlatformMotionConfig>, CliError> {
        let Some(spectrum) = self.spectrum()? else {
            return Ok(None);
        };
        self.assemble(spectrum, response).map(Some)
    }

    /// The configuration of `spectrum` and `response` with the other options.
    fn assemble(
        &self,
        spectrum: Spectrum,
        response: ResponseModel,
    ) -> Result<PlatformMotionConfig, CliError> {
        let spreading = match self.spreading {
            Some(s) => Some(
                CosineSpreading::new(s)
                    .map_err(|e| CliError::usage(format!("--spreading: {e}")))?,
            ),
            None => None,
        };
        let components = self.components.unwrap_or(DEFAULT_COMPONENTS);
        if !(1..=100_000).contains(&components) {
            return Err(CliError::usage(format!(
                "--components {components}: allowed 1…100000"
            )));
        }
        let rail = RailConfig {
            x_m: finite("rail-x", self.rail_x.unwrap_or(DEFAULT_RAIL[0]))?,
            y_m: finite("rail-y", self.rail_y.unwrap_or(DEFAULT_RAIL[1]))?,
            z_m: finite("rail-z", self.rail_z.unwrap_or(DEFAULT_RAIL[2]))?,
            axis_heading_rad: finite("rail-heading", self.rail_heading.unwrap_or(0.0))?
                .to_radians(),
        };
        rail.validate()
            .map_err(|e| CliError::usage(format!("rail (--rail-x/-y/-z/--rail-heading): {e}")))?;
        Ok(PlatformMotionConfig {
            sea: SeaState {
                spectrum,
                mean_direction_rad: wave_heading_rad(self.wave_heading.unwrap_or(0.0))?,
                spreading,
            },
            synthesis: SynthesisConfig {
                n_components: components,
                seed: self.seed.unwrap_or(DEFAULT_SEED),
                random_amplitudes: self.rayleigh,
                ..SynthesisConfig::default()
            },
            response,
            platform_heading_rad: 0.0,
            rail,
        })
    }

    /// `--viscous-damping`: six finite values >= 0.
    fn viscous_damping(&self) -> Result<Option<[f64; 6]>, CliError> {
        let Some(v) = &self.viscous_damping else {
            return Ok(None);
        };
        let b: [f64; 6] = v.as_slice().try_into().map_err(|_| {
            CliError::usage(format!(
                "--viscous-damping: {} values given, need 6 (surge,sway,heave,roll,pitch,yaw)",
                v.len()
            ))
        })?;
        for (name, x) in ["surge", "sway", "heave", "roll", "pitch", "yaw"]
            .iter()
            .zip(b)
        {
            if !(x.is_finite() && x >= 0.0) {
                return Err(CliError::usage(format!(
                    "--viscous-damping {name} = {}: allowed finite >= 0",
                    elektrail_model::number::Shown(x)
                )));
            }
        }
        Ok(Some(b))
    }

    fn preset(&self) -> Result<PlatformPreset, CliError> {
        match &self.platform {
            None => Ok(DEFAULT_PLATFORM),
            Some(p) => p
                .parse::<PlatformPreset>()
                .map_err(|e| CliError::usage(format!("--platform: {e}"))),
        }
    }

    /// The configuration (or `None` for fixed ground) with its validity
    /// checked ([`validity::check`]): an error (breaking steepness, roll/pitch
    /// beyond the small-angle model) is returned, the warnings (DNV-RP-C205
    /// limiting steepness, small angles above 10°) are returned beside it.
    pub fn validated(&self) -> Result<Option<(PlatformMotionConfig, Vec<String>)>, CliError> {
        let Some(config) = self.config()? else {
            return Ok(None);
        };
        let warnings = validity_warnings(&config)?;
        Ok(Some((config, warnings)))
    }

    /// [`validated`](Self::validated) plus the RAO table's frequency
    /// coverage for the sea synthesised with `sea_seed` (the seed the
    /// operation draws its phases from: `land`/`launch` use
    /// `Seeds::split(seed).sea`), the warnings printed to stderr and
    /// returned for `--json`: what `land` and `launch` use, so every command
    /// taking a sea applies the same rule as [`build`](Self::build).
    pub fn checked_config(
        &self,
        sea_seed: u64,
    ) -> Result<Option<(PlatformMotionConfig, Vec<String>)>, CliError> {
        let Some((config, mut warnings)) = self.validated()? else {
            return Ok(None);
        };
        if self.table_option().is_some() {
            let mut c = config.clone();
            c.synthesis.seed = sea_seed;
            let motion = PlatformMotion::new(c).map_err(|e| CliError::usage(e.to_string()))?;
            warnings.extend(self.coverage_warning(&config, &motion));
        }
        for w in &warnings {
            eprintln!("warning: {w}");
        }
        Ok(Some((config, warnings)))
    }

    /// The option that gave a tabulated RAO set (`None` for the presets:
    /// tabulated to 3 rad/s, where their RAOs have decayed, docs/wave-motion.md).
    fn table_option(&self) -> Option<&'static str> {
        match (&self.rao_csv, &self.hydro_json) {
            (Some(_), _) => Some("--rao-csv"),
            (None, Some(_)) => Some("--hydro-json"),
            (None, None) => None,
        }
    }

    /// A warning when the wave components reach above a user table's last
    /// frequency (the RAO is zero there).
    fn coverage_warning(
        &self,
        config: &PlatformMotionConfig,
        motion: &PlatformMotion,
    ) -> Option<String> {
        coverage_warning(config, motion, self.table_option()?)
    }

    /// Build the sea (or `None` for fixed ground), check its validity
    /// (warnings to stderr, errors returned) and the RAO table's frequency
    /// coverage.
    pub fn build(&self) -> Result<Option<Sea>, CliError> {
        let Some((config, mut warnings)) = self.validated()? else {
            return Ok(None);
        };
        let motion =
            PlatformMotion::new(config.clone()).map_err(|e| CliError::usage(e.to_string()))?;
        warnings.extend(self.coverage_warning(&config, &motion));
        for w in &warnings {
            eprintln!("warning: {w}");
        }
        let platform = match (&self.rao_csv, &self.hydro_json) {
            (Some(p), _) => format!("RAO table {}", p.display()),
            (None, Some(p)) => format!("BEM database {}", p.display()),
            (None, None) => self.preset()?.name().to_string(),
        };
        Ok(Some(Sea {
            config,
            motion,
            platform,
            warnings,
        }))
    }
}

/// The validity rule every command taking a sea applies
/// ([`validity::check`]): an error (breaking steepness, roll/pitch beyond
/// the small-angle model) is returned, the warnings are returned (not
/// printed). `land --inputs` / `launch --inputs` apply it to the file's sea.
pub fn validity_warnings(config: &PlatformMotionConfig) -> Result<Vec<String>, CliError> {
    let mut warnings = Vec::new();
    for f in validity::check(config) {
        match f.severity {
            Severity::Error => return Err(CliError::usage(f.message)),
            Severity::Warning => warnings.push(f.message),
        }
    }
    Ok(warnings)
}

/// Largest RAO table file (`--rao-csv`, a scenario's `rao_csv`, whose text
/// is recorded in campaign.json): 64 MiB, **assumed** (a BEM database's six
/// DOFs on 200 frequencies × 72 headings are ≈ 7 MB of CSV).
pub const MAX_RAO_CSV_BYTES: u64 = 64 << 20;

/// The text of the RAO table file `path`, at most [`MAX_RAO_CSV_BYTES`]
/// (`/dev/zero` fails after that many bytes): the one reader of
/// `--rao-csv` and a scenario's `rao_csv`. Errors name the file.
pub fn read_rao_csv(path: &std::path::Path) -> Result<String, String> {
    crate::input::read_text(path, MAX_RAO_CSV_BYTES, "an RAO table")
}

/// An RAO table CSV's text (`name` in errors: its file) as the platform
/// response: `--rao-csv FILE [--rao-mirror]`, and a campaign scenario's
/// `rao_csv`/`rao_mirror` (the file read once, its text recorded), through
/// the one parser ([`RaoSet::from_csv_str`], mirrored with `mirror`: the
/// body port–starboard symmetric). Errors name the file and, for a bad row,
/// its line and column.
pub fn rao_csv_response(text: &str, name: &str, mirror: bool) -> Result<ResponseModel, String> {
    let set = if mirror {
        RaoSet::from_csv_str_mirrored(text, name)
    } else {
        RaoSet::from_csv_str(text, name)
    };
    set.map(ResponseModel::Table).map_err(|e| e.to_string())
}

/// The frequency-coverage warning of a (user) RAO table in `config`, named
/// `option` in the message, for the sea synthesised with `sea_seed`: the
/// rule of `--rao-csv` (`None` for a parametric response or a table that
/// covers every wave component).
pub fn table_coverage_warning(
    config: &PlatformMotionConfig,
    sea_seed: u64,
    option: &str,
) -> Result<Option<String>, CliError> {
    let ResponseModel::Table(_) = &config.response else {
        return Ok(None);
    };
    let mut c = config.clone();
    c.synthesis.seed = sea_seed;
    let motion = PlatformMotion::new(c).map_err(|e| CliError::usage(e.to_string()))?;
    Ok(coverage_warning(config, &motion, option))
}

/// The coverage warning of an RAO table given by `option` (the RAO is zero
/// above its last frequency): how much of the wave variance the components
/// above it carry.
fn coverage_warning(
    config: &PlatformMotionConfig,
    motion: &PlatformMotion,
    option: &str,
) -> Option<String> {
    let ResponseModel::Table(set) = &config.response else {
        return None;
    };
    let comps = motion.wave_field().components();
    let w_max = comps.iter().map(|c| c.omega).fold(0.0, f64::max);
    let w_rao = set.omega_max().filter(|&w| w < w_max)?;
    let total: f64 = comps.iter().map(|c| c.amplitude * c.amplitude).sum();
    let above: f64 = comps
        .iter()
        .filter(|c| c.omega > w_rao)
        .map(|c| c.amplitude * c.amplitude)
        .sum();
    Some(format!(
        "{option} ends at omega = {w_rao:.3} rad/s but wave components reach {w_max:.3} rad/s; \
         the RAO is zero above the table ({:.2} % of the wave variance gets no response)",
        100.0 * above / total.max(f64::MIN_POSITIVE)
    ))
}

/// The frequency-coverage warning of an RAO table read back from a record
/// (`land`/`launch --inputs`): the rule of `--rao-csv`/`--hydro-json` for
/// the sea synthesised with `sea_seed`, unless the table is a BEM preset's
/// (tabulated to 3 rad/s, where their RAOs have decayed: a direct run with a
/// preset does not check either). A preset with `--viscous-damping` is not
/// recognised as a preset, so its replay may warn where its direct run did
/// not.
pub fn replayed_table_warning(
    config: &PlatformMotionConfig,
    sea_seed: u64,
) -> Result<Option<String>, CliError> {
    let ResponseModel::Table(_) = &config.response else {
        return Ok(None);
    };
    if wave_motion::PlatformPreset::ALL
        .iter()
        .any(|p| p.response() == config.response)
    {
        return Ok(None);
    }
    table_coverage_warning(config, sea_seed, "the RAO table (inputs.sea.response)")
}

/// The options that set the sea state (all of [`SeaArgs`] but `--seed`):
/// with `land --inputs` / `launch --inputs` they conflict (the file has the sea).
pub const SEA_SCENARIO_ARGS: [&str; 17] = [
    "hs",
    "tp",
    "gamma",
    "spectrum_csv",
    "wave_heading",
    "spreading",
    "platform",
    "hydro_json",
    "viscous_damping",
    "rao_csv",
    "rao_mirror",
    "components",
    "rayleigh",
    "rail_x",
    "rail_y",
    "rail_z",
    "rail_heading",
];

impl Sea {
    /// Hs [m] (4√m₀ of the spectrum) and Tp [s] (its peak).
    pub fn hs_tp(&self) -> (f64, f64) {
        let sp = &self.config.sea.spectrum;
        let hs = match sp {
            Spectrum::Jonswap(j) => j.hs(),
            _ => wave_motion::SpectralMoments::of_spectrum(sp).hs(),
        };
        (hs, 2.0 * std::f64::consts::PI / sp.peak_omega())
    }

    /// One line for titles and reports: platform, Hs, Tp, heading, seed, rail point.
    pub fn label(&self) -> String {
        let (hs, tp) = self.hs_tp();
        let r = &self.config.rail;
        format!(
            "{}, Hs {} m, Tp {} s, waves {:.0}°{}, seed {}, rail ({}, {}, {}) m",
            self.platform,
            trim(hs),
            trim(tp),
            self.config.sea.mean_direction_rad.to_degrees(),
            if self.config.sea.spreading.is_some() {
                " spread"
            } else {
                ""
            },
            self.config.synthesis.seed,
            r.x_m,
            r.y_m,
            r.z_m
        )
    }

    /// The sea for a `--json` summary.
    pub fn json(&self) -> Value {
        let (hs, tp) = self.hs_tp();
        let r = &self.config.rail;
        json!({
            "platform": self.platform,
            "hs_m": hs,
            "tp_s": tp,
            "wave_heading_deg": self.config.sea.mean_direction_rad.to_degrees(),
            "seed": self.config.synthesis.seed,
            "rail_m": [r.x_m, r.y_m, r.z_m],
            "rail_heading_deg": r.axis_heading_rad.to_degrees(),
            "warnings": self.warnings,
        })
    }
}

/// Shortest of `{:.3}` with trailing zeros removed.
fn trim(x: f64) -> String {
    let s = format!("{x:.3}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(hs: Option<f64>, tp: Option<f64>) -> SeaArgs {
        SeaArgs {
            hs,
            tp,
            ..SeaArgs::default()
        }
    }

    #[test]
    fn no_sea_is_fixed_ground_and_stray_options_are_errors() {
        assert!(args(None, None).build().unwrap().is_none());
        let a = SeaArgs {
            platform: Some("barge".into()),
            seed: Some(3),
            ..SeaArgs::default()
        };
        let e = a.config().unwrap_err();
        assert!(
            e.message.contains("--platform, --seed") && e.message.contains("--hs"),
            "{e}"
        );
        assert!(args(Some(2.5), None)
            .config()
            .unwrap_err()
            .message
            .contains("--tp"));
    }

    /// `--wave-heading` beyond a turn reduces in degrees (the library bounds
    /// the radians to ±2π); within a turn the radians are the same bits as
    /// before the bound.
    #[test]
    fn wave_headings_beyond_a_turn_reduce_to_the_same_direction() {
        let dir = |d: f64| {
            let a = SeaArgs {
                wave_heading: Some(d),
                ..args(Some(2.0), Some(8.0))
            };
            a.config().unwrap().unwrap().sea.mean_direction_rad
        };
        for (d, r) in [
            (720.0, 0.0),
            (-720.0, -0.0),
            (400.0, 40.0),
            (-370.5, -10.5),
            (1e300, 1e300 % 360.0),
        ] {
            assert_eq!(dir(d).to_bits(), f64::to_radians(r).to_bits(), "{d}");
        }
        for d in [0.0, 30.0, -360.0, 360.0, 123.456, -359.999] {
            assert_eq!(dir(d).to_bits(), f64::to_radians(d).to_bits(), "{d}");
        }
    }

    #[test]
    fn one_set_of_defaults() {
        let c = args(Some(2.5), Some(8.0)).config().unwrap().unwrap();
        assert_eq!(c.synthesis.seed, DEFAULT_SEED);
        assert_eq!([c.rail.x_m, c.rail.y_m, c.rail.z_m], DEFAULT_RAIL);
        assert_eq!(c.synthesis.n_components, DEFAULT_COMPONENTS);
        assert_eq!(c.response, DEFAULT_PLATFORM.response());
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
        /// Any numbers: a sea or an error naming an option or the violated
        /// limit, never a panic; an accepted sea is never steeper than 1/7.
        #[test]
        fn any_sea_input_is_accepted_within_limits_or_rejected_by_name(
            hs in -5.0f64..400.0,
            tp in -2.0f64..40.0,
            gamma in proptest::option::of(0.0f64..12.0),
            heading in proptest::prop_oneof![-720.0f64..720.0, proptest::strategy::Just(f64::NAN)],
            platform in proptest::sample::select(vec!["barge", "semisub", "spar", "tanker"]),
        ) {
            let a = SeaArgs {
                hs: Some(hs),
                tp: Some(tp),
                gamma,
                wave_heading: Some(heading),
                platform: Some(platform.to_string()),
                ..SeaArgs::default()
            };
            match a.build() {
                Ok(Some(s)) => {
                    let (hs, tp) = s.hs_tp();
                    proptest::prop_assert!(validity::steepness(hs, tp) <= validity::BREAKING_STEEPNESS);
                }
                Ok(None) => proptest::prop_assert!(false, "a sea was given"),
                Err(e) => proptest::prop_assert!(
                    e.message.starts_with("--") || e.message.contains("steepness")
                        || e.message.contains("amplitude"),
                    "{}", e.message
                ),
            }
        }
    }

    #[test]
    fn impossible_sea_is_an_error_steep_sea_a_warning() {
        let e = args(Some(250.0), Some(12.0)).build().unwrap_err();
        assert!(
            e.message.contains("steepness") && e.message.contains("1/7"),
            "{e}"
        );
        let s = args(Some(8.0), Some(8.0)).build().unwrap().unwrap();
        assert!(s.warnings.iter().any(|w| w.contains("DNV-RP-C205")));
        assert!(
            s.label().contains("semisub, Hs 8 m, Tp 8 s"),
            "{}",
            s.label()
        );
    }
}

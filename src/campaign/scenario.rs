//! Campaign scenarios: TOML files (or the embedded default) naming the site's
//! sea states and their occurrence, the wind, the platform (a preset, or an
//! RAO table file: [`super::platform`]), the system and the sampling. Unknown
//! fields are rejected; every error names the file, line and field.

use serde::Deserialize;
use toml::Spanned;

use super::evaluator::Operation;
use super::platform::{Files, PlatformKey};
pub use super::platform::{Platform, RaoCsv, MAX_RAO_CSV_BYTES};
use super::site::LiGaoMoan;

/// The embedded default scenario (`elektrail campaign` with no file): the
/// Norway 5 site of Li, Gao & Moan (2013), see the file for every source.
pub const DEFAULT_SCENARIO: &str = include_str!("../../examples/scenarios/norway5.toml");
/// Label of the embedded default in messages and outputs.
pub const DEFAULT_LABEL: &str = "<built-in default: examples/scenarios/norway5.toml>";

/// Tolerance on Σ p of an explicit scatter diagram: |Σp − 1| ≤ 1e-6 passes
/// silently, ≤ [`SUM_TOLERANCE`] is renormalised with a warning (rounded
/// published tables), beyond that the file is rejected.
pub const SUM_TOLERANCE: f64 = 0.01;
/// Default samples per condition: autoland-certification practice of at
/// least 2000 Monte Carlo cases per condition where the interval must be
/// tight (issue 9); the Wilson 95 % half-width at p̂ = 0.99 is then ±0.5 %.
pub const DEFAULT_SAMPLES: u64 = 2000;
/// Default operational wind limit W₂₀ [m/s] for attempting a landing or a take-off:
/// **assumed** 15 m/s. The aircraft model refuses a mean wind at the
/// aircraft at or above the 25 m/s approach airspeed (no ground speed left on
/// the glide path), and the shear (exponent 0.12) raises W₂₀ by ~1.2 at
/// the ~35 m start of the final approach: W₂₀ = 20 m/s already fails there.
/// 15 m/s keeps ≥ 6 m/s of ground speed. Site models reach such winds
/// (Norway 5: P(U₁₀ > 16 m/s) ≈ 5 %); those samples count as failed (`w20_m_s`).
pub const DEFAULT_MAX_W20_M_S: f64 = 15.0;
/// Upper bound on samples per condition and on all samples (bounded work).
pub const MAX_SAMPLES_PER_CONDITION: u64 = 10_000_000;
pub const MAX_SAMPLES: u64 = 1_000_000_000;
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    name: Spanned<String>,
    #[serde(default)]
    description: Option<String>,
    #[serde(default)]
    master_seed: Option<Spanned<i64>>,
    #[serde(default)]
    samples_per_sea_state: Option<Spanned<i64>>,
    #[serde(default)]
    chunk_size: Option<Spanned<i64>>,
    #[serde(default)]
    operation: Option<Spanned<String>>,
    #[serde(default)]
    platform: Option<Spanned<String>>,
    /// An RAO table CSV instead of `platform` (`--rao-csv`), relative to the scenario file.
    #[serde(default)]
    rao_csv: Option<Spanned<String>>,
    /// Complete `rao_csv`'s half circle by β → −β (`--rao-mirror`).
    #[serde(default)]
    rao_mirror: Option<Spanned<bool>>,
    #[serde(default)]
    rail_heading_deg: Option<Spanned<f64>>,
    #[serde(default)]
    wind: Option<WindFile>,
    #[serde(default)]
    site: Option<SiteFile>,
    #[serde(default)]
    sea_state: Option<Vec<SeaStateFile>>,
    #[serde(default)]
    grid: Option<GridFile>,
    #[serde(default)]
    params: Option<Spanned<toml::Table>>,
    #[serde(default)]
    tolerances: Option<Spanned<toml::Table>>,
    #[serde(default)]
    coupling: Option<Spanned<toml::Table>>,
    #[serde(default)]
    sizing: Option<SizingFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct WindFile {
    #[serde(default)]
    source: Option<Spanned<String>>,
    #[serde(default)]
    u10_m_s: Option<Spanned<f64>>,
    #[serde(default)]
    from_deg: Option<Spanned<f64>>,
    #[serde(default)]
    turbulence: Option<bool>,
    #[serde(default)]
    shear_exponent: Option<Spanned<f64>>,
    #[serde(default)]
    max_w20_m_s: Option<Spanned<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SiteFile {
    model: Spanned<String>,
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    source: Option<String>,
    hs_edges_m: Spanned<Vec<f64>>,
    tp_edges_s: Spanned<Vec<f64>>,
    #[serde(default)]
    min_probability: Option<Spanned<f64>>,
    #[serde(default)]
    coefficients: Option<Spanned<LiGaoMoan>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SeaStateFile {
    hs_m: Spanned<f64>,
    tp_s: Spanned<f64>,
    #[serde(default)]
    probability: Option<Spanned<f64>>,
    #[serde(default)]
    u10_m_s: Option<Spanned<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct GridFile {
    hs_m: Spanned<Vec<f64>>,
    tp_s: Spanned<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SizingFile {
    #[serde(default)]
    target_success: Option<Spanned<f64>>,
}

/// Where the wind speed of a sample comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum WindSource {
    /// From the site model, conditional on the sea state's cell.
    Site,
    /// Fixed U₁₀ [m/s] (or a sea state's own `u10_m_s`).
    Fixed(f64),
}

/// Wind direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WindDirection {
    /// Collinear with the waves (the site model's assumption): the wind
    /// blows towards the mean wave direction.
    WithWaves,
    /// From this direction relative to the rail's +x axis [rad].
    FromRail(f64),
}

/// Sea states of a scenario.
#[derive(Debug, Clone, PartialEq)]
pub enum SeaStates {
    /// A joint site model discretised on bins.
    Site {
        model: Box<LiGaoMoan>,
        name: String,
        /// Citation of the model's coefficients.
        source: String,
        hs_edges_m: Vec<f64>,
        tp_edges_s: Vec<f64>,
        min_probability: f64,
    },
    /// Explicit list (hs, tp, probability, u10).
    List(Vec<(f64, f64, Option<f64>, Option<f64>)>),
}

/// A validated scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    pub name: String,
    pub description: String,
    pub master_seed: u64,
    pub samples_per_sea_state: u64,
    pub chunk_size: u64,
    pub operations: Vec<Operation>,
    /// The platform: a preset or an RAO table file.
    pub platform: Platform,
    /// Heading of the rail axis relative to the mean wave direction [rad]
    /// (0 = waves travel along the rail's +x; π = head seas for a landing along +x).
    pub rail_heading_rad: f64,
    /// The same heading as given, in degrees (passed to the shared sea options unchanged).
    pub rail_heading_deg: f64,
    pub wind_source: WindSource,
    pub wind_direction: WindDirection,
    pub turbulence: bool,
    /// Power-law exponent of the mean wind profile used for U₁₀ → W₂₀ and by
    /// the aircraft's wind (default: the aircraft model's,
    /// [`elektrail_aircraft::wind::DEFAULT_SHEAR_EXPONENT`]).
    pub shear_exponent: f64,
    /// Operational wind limit [m/s] (W₂₀): above it no landing is attempted
    /// and the sample counts as failed (criterion `w20_m_s`).
    pub max_w20_m_s: f64,
    pub sea: SeaStates,
    pub params: elektrail_model::Parameters,
    /// Capture tolerances (`[tolerances]`, any subset of the fields of
    /// `elektrail_offshore::Tolerances`; default: its defaults).
    pub tolerances: elektrail_offshore::Tolerances,
    /// The landings' coupling steps and tolerances (`[coupling]`, any subset
    /// of the fields of `elektrail_offshore::Coupling`; default: its
    /// defaults). For convergence checks of a campaign against finer steps
    /// (README, "What it does not do (yet)"); take-offs keep their own.
    pub coupling: elektrail_offshore::Coupling,
    pub target_success: f64,
    /// Warnings raised while validating (e.g. renormalised probabilities).
    pub warnings: Vec<String>,
}

/// A scenario error: file, line, column, field.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    pub file: String,
    pub line: usize,
    pub column: usize,
    pub field: String,
    pub message: String,
}

impl std::fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.field.is_empty() {
            write!(
                f,
                "{}:{}:{}: {}",
                self.file, self.line, self.column, self.message
            )
        } else {
            write!(
                f,
                "{}:{}:{}: `{}`: {}",
                self.file, self.line, self.column, self.field, self.message
            )
        }
    }
}

impl std::error::Error for ScenarioError {}

struct Ctx<'a> {
    text: &'a str,
    file: &'a str,
}

impl Ctx<'_> {
    fn at(&self, offset: usize) -> (usize, usize) {
        let before = &self.text[..offset.min(self.text.len())];
        let line = before.matches('\n').count() + 1;
        let col = before.len() - before.rfind('\n').map(|i| i + 1).unwrap_or(0) + 1;
        (line, col)
    }
    fn err(&self, span: std::ops::Range<usize>, field: &str, message: String) -> ScenarioError {
        let (line, column) = self.at(span.start);
        ScenarioError {
            file: self.file.to_string(),
            line,
            column,
            field: field.to_string(),
            message,
        }
    }
}

/// Whether (Hs, Tp) on `platform` is inside the sea-state and platform
/// model's range ([`wave_motion::validity`], the rule `elektrail land` and
/// `waves` apply): 0 ≤ Hs ≤ 20 m, 0 < Tp ≤ 40 s, the sea-state steepness
/// 2πHs/(gTp²) below the breaking limit 1/7, the platform's significant
/// roll/pitch within the small-angle model's limit (30°) — else `Err((Hs is
/// at fault, message))`. Inside it, the **warnings** (as `land` prints them):
/// steepness above DNV-RP-C205's limiting steepness (1/15 for Tp ≤ 8 s …
/// 1/25 for Tp ≥ 15 s) — a sea state that occurs at a site but is steeper
/// than the RP's design range is simulated, flagged and recorded, not
/// dropped — and significant roll/pitch above 10°.
///
/// On an RAO table (`rao_csv`) the same rules apply to the table's response,
/// and the table's frequency coverage is checked as `land --rao-csv` checks
/// it ([`crate::cli::sea::table_coverage_warning`], for the sea of seed 0 of
/// the campaign's synthesis; the components' frequencies move a little with
/// the seed): wave components above the table's last frequency get no
/// response, a warning (`rao_coverage`), the sea state simulated and flagged.
pub fn check_sea_state(
    hs: f64,
    tp: f64,
    platform: &Platform,
) -> Result<Vec<wave_motion::validity::Finding>, (bool, String)> {
    // Memoised: the small-angle check integrates the response spectrum, and a
    // campaign checks each sea state when parsing, planning and finalising
    // (≈ 6 % of a small campaign's CPU time before). Keyed by the exact bits.
    type Checked = Result<Vec<wave_motion::validity::Finding>, (bool, String)>;
    type Key = (u64, u64, PlatformKey);
    static MEMO: std::sync::Mutex<Vec<(Key, Checked)>> = std::sync::Mutex::new(Vec::new());
    let key = (hs.to_bits(), tp.to_bits(), platform.key());
    if let Some(r) = MEMO
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .iter()
        .find(|(k, _)| *k == key)
    {
        return r.1.clone();
    }
    let r = check_sea_state_uncached(hs, tp, platform);
    let mut m = MEMO.lock().unwrap_or_else(|e| e.into_inner());
    if m.len() >= 4096 {
        m.clear();
    }
    m.push((key, r.clone()));
    r
}

fn check_sea_state_uncached(
    hs: f64,
    tp: f64,
    platform: &Platform,
) -> Result<Vec<wave_motion::validity::Finding>, (bool, String)> {
    if !(hs.is_finite() && (0.0..=20.0).contains(&hs)) {
        return Err((true, format!("Hs = {hs} m: allowed 0 <= Hs <= 20 m")));
    }
    if !(tp.is_finite() && tp > 0.0 && tp <= 40.0) {
        return Err((false, format!("Tp = {tp} s: allowed 0 < Tp <= 40 s")));
    }
    if hs == 0.0 {
        return Ok(Vec::new());
    }
    if let Platform::RaoCsv(t) = platform {
        let (lo, hi) = t.period_range_s;
        if !(lo..=hi).contains(&tp) {
            return Err((
                false,
                format!(
                    "Tp = {tp} s: outside the period range of rao_csv {} ({lo:.3} <= Tp <= {hi:.3} s, 2π/ω over the frequencies its DOF tables cover): the response at the spectrum's peak would be extrapolated",
                    t.path
                ),
            ));
        }
    }
    let cfg = match platform {
        Platform::Preset(p) => wave_motion::PlatformMotionConfig::preset(hs, tp, *p, 0)
            .map_err(|e| (false, e.to_string()))?,
        // the campaign's sea of this state (src/campaign/offshore.rs) at seed 0
        Platform::RaoCsv(t) => crate::cli::sea::SeaArgs {
            hs: Some(hs),
            tp: Some(tp),
            seed: Some(0),
            ..Default::default()
        }
        .config_with_response(t.response.clone())
        .map_err(|e| (false, e.message))?
        .expect("a sea state"),
    };
    let mut warnings = Vec::new();
    for f in wave_motion::validity::check(&cfg) {
        match f.severity {
            wave_motion::validity::Severity::Error if f.quantity == "steepness" => {
                let tmin = (2.0 * std::f64::consts::PI * hs / (wave_motion::G * f.limit)).sqrt();
                return Err((
                    false,
                    format!(
                        "Tp = {tp} s is below the sea-state model's range at Hs = {hs} m (Tp >= {tmin:.2} s here): {}",
                        f.message
                    ),
                ));
            }
            wave_motion::validity::Severity::Error => {
                return Err((
                    false,
                    format!(
                        "outside the {} platform model's range: {}",
                        platform.name(),
                        f.message
                    ),
                ))
            }
            wave_motion::validity::Severity::Warning => warnings.push(f),
        }
    }
    if let Platform::RaoCsv(t) = platform {
        let w = crate::cli::sea::table_coverage_warning(&cfg, 0, &format!("rao_csv {}", t.path))
            .map_err(|e| (false, e.message))?;
        if let Some(message) = w {
            let w_rao = match &t.response {
                wave_motion::ResponseModel::Table(set) => set.omega_max().unwrap_or(f64::NAN),
                wave_motion::ResponseModel::Parametric(_) => f64::NAN,
            };
            warnings.push(wave_motion::validity::Finding {
                severity: wave_motion::validity::Severity::Warning,
                quantity: "rao_coverage",
                value: w_rao,
                limit: w_rao,
                message,
            });
        }
    }
    Ok(warnings)
}

/// The warnings of [`check_sea_state`] as one line each.
pub fn warning_lines(hs: f64, tp: f64, w: &[wave_motion::validity::Finding]) -> Vec<String> {
    w.iter()
        .map(|f| format!("Hs {hs} m, Tp {tp} s: {}", f.message))
        .collect()
}

impl Scenario {
    /// The embedded default.
    pub fn default_scenario() -> Scenario {
        Self::parse(DEFAULT_SCENARIO, DEFAULT_LABEL)
            .expect("the embedded default scenario is valid")
    }

    /// Parse and validate `text`; `file` names it in errors, and a file the
    /// scenario names (`rao_csv`) is read relative to `file`'s directory.
    pub fn parse(text: &str, file: &str) -> Result<Scenario, ScenarioError> {
        Self::parse_from(text, file, Files::Disk)
    }

    /// Parse and validate `text` with the files it names taken from `files`
    /// (path as written → text: campaign.json's `scenario_files`, as
    /// [`Scenario::files`] gave them), not from the disk: the campaign a
    /// directory holds, wherever it is finalised or merged.
    pub fn parse_recorded(
        text: &str,
        file: &str,
        files: &std::collections::BTreeMap<String, String>,
    ) -> Result<Scenario, ScenarioError> {
        Self::parse_from(text, file, Files::Recorded(files))
    }

    /// [`parse`](Self::parse) for `--resume`: a file the scenario names
    /// that does not exist (any more) is taken from `files` (the campaign
    /// directory's record of them), with a warning; a file that exists is
    /// read (a changed one makes a different campaign, refused by `--resume`).
    pub fn parse_resuming(
        text: &str,
        file: &str,
        files: &std::collections::BTreeMap<String, String>,
    ) -> Result<Scenario, ScenarioError> {
        Self::parse_from(text, file, Files::DiskElseRecorded(files))
    }

    /// The files the scenario read, by the path as written → their text.
    pub fn files(&self) -> std::collections::BTreeMap<String, String> {
        self.platform.files()
    }

    fn parse_from(text: &str, file: &str, files: Files) -> Result<Scenario, ScenarioError> {
        let cx = Ctx { text, file };
        let f: File = toml::from_str(text).map_err(|e| {
            let span = e.span().unwrap_or(0..0);
            let msg = e.message().to_string();
            let field = msg
                .split('`')
                .nth(1)
                .filter(|_| msg.starts_with("unknown field") || msg.starts_with("missing field"))
                .unwrap_or("")
                .to_string();
            cx.err(span, &field, msg)
        })?;
        let mut warnings = Vec::new();
        let name = f.name.get_ref().trim().to_string();
        if name.is_empty() || name.len() > 100 {
            return Err(cx.err(f.name.span(), "name", "must be 1–100 characters".into()));
        }
        let u = |v: &Option<Spanned<i64>>,
                 field: &str,
                 default: u64,
                 lo: u64,
                 hi: u64|
         -> Result<u64, ScenarioError> {
            match v {
                None => Ok(default),
                Some(s) => {
                    let x = *s.get_ref();
                    if x < lo as i64 || x as u64 > hi {
                        Err(cx.err(s.span(), field, format!("{x}: allowed {lo} ..= {hi}")))
                    } else {
                        Ok(x as u64)
                    }
                }
            }
        };
        let master_seed = match &f.master_seed {
            None => 1,
            Some(s) if *s.get_ref() < 0 => {
                return Err(cx.err(
                    s.span(),
                    "master_seed",
                    format!("{}: must be >= 0", s.get_ref()),
                ))
            }
            Some(s) => *s.get_ref() as u64,
        };
        let samples = u(
            &f.samples_per_sea_state,
            "samples_per_sea_state",
            DEFAULT_SAMPLES,
            1,
            MAX_SAMPLES_PER_CONDITION,
        )?;
        let chunk_size = u(&f.chunk_size, "chunk_size", 250, 1, 100_000)?;
        let operations = match &f.operation {
            None => vec![Operation::Landing],
            Some(s) => match s.get_ref().as_str() {
                "landing" => vec![Operation::Landing],
                "takeoff" => vec![Operation::Takeoff],
                "both" => vec![Operation::Landing, Operation::Takeoff],
                o => {
                    return Err(cx.err(
                        s.span(),
                        "operation",
                        format!("`{o}`: allowed landing, takeoff, both"),
                    ))
                }
            },
        };
        let platform = match (&f.platform, &f.rao_csv) {
            (Some(p), Some(_)) => {
                return Err(cx.err(
                    p.span(),
                    "platform",
                    "give `platform` (a preset) or `rao_csv` (an RAO table file), not both".into(),
                ))
            }
            (_, None) if f.rao_mirror.is_some() => {
                let m = f.rao_mirror.as_ref().unwrap();
                return Err(cx.err(
                    m.span(),
                    "rao_mirror",
                    "needs `rao_csv` (it completes an RAO table by β → −β)".into(),
                ));
            }
            (None, None) => Platform::Preset(wave_motion::PlatformPreset::SemiSub),
            (Some(p), None) => Platform::Preset(
                p.get_ref()
                    .parse()
                    .map_err(|e| cx.err(p.span(), "platform", e))?,
            ),
            (None, Some(r)) => {
                let path = r.get_ref().as_str();
                let mirror = f.rao_mirror.as_ref().is_some_and(|m| *m.get_ref());
                let bad = |m: String| cx.err(r.span(), "rao_csv", m);
                let (shown, text, note) = super::platform::read(path, file, files).map_err(bad)?;
                if let Some(w) = note {
                    warnings.push(format!("{file}: rao_csv: {w}"));
                }
                Platform::RaoCsv(Box::new(
                    RaoCsv::new(path, &shown, text, mirror).map_err(bad)?,
                ))
            }
        };
        let finite = |s: &Spanned<f64>,
                      field: &str,
                      lo: f64,
                      hi: f64,
                      unit: &str|
         -> Result<f64, ScenarioError> {
            let x = *s.get_ref();
            if x.is_finite() && x >= lo && x <= hi {
                Ok(x)
            } else {
                Err(cx.err(
                    s.span(),
                    field,
                    format!("{x}: allowed {lo} <= {field} <= {hi} {unit}"),
                ))
            }
        };
        let rail_heading_deg = match &f.rail_heading_deg {
            None => 0.0,
            Some(s) => finite(s, "rail_heading_deg", -360.0, 360.0, "deg")?,
        };
        let rail_heading_rad = rail_heading_deg.to_radians();
        let (mut wind_source, mut wind_direction, mut turbulence, mut shear) = (
            None,
            WindDirection::WithWaves,
            true,
            elektrail_aircraft::wind::DEFAULT_SHEAR_EXPONENT,
        );
        let mut max_w20 = DEFAULT_MAX_W20_M_S;
        if let Some(w) = &f.wind {
            if let Some(s) = &w.source {
                wind_source = Some(match s.get_ref().as_str() {
                    "site" => WindSource::Site,
                    "fixed" => {
                        let Some(u) = &w.u10_m_s else {
                            return Err(cx.err(
                                s.span(),
                                "wind.u10_m_s",
                                "missing: `source = \"fixed\"` needs `u10_m_s`".into(),
                            ));
                        };
                        WindSource::Fixed(finite(u, "wind.u10_m_s", 0.0, 40.0, "m/s")?)
                    }
                    o => {
                        return Err(cx.err(
                            s.span(),
                            "wind.source",
                            format!("`{o}`: allowed site, fixed"),
                        ))
                    }
                });
            } else if let Some(u) = &w.u10_m_s {
                wind_source = Some(WindSource::Fixed(finite(
                    u,
                    "wind.u10_m_s",
                    0.0,
                    40.0,
                    "m/s",
                )?));
            }
            if let Some(d) = &w.from_deg {
                wind_direction = WindDirection::FromRail(
                    finite(d, "wind.from_deg", -360.0, 360.0, "deg")?.to_radians(),
                );
            }
            if let Some(t) = w.turbulence {
                turbulence = t;
            }
            if let Some(m) = &w.max_w20_m_s {
                max_w20 = finite(m, "wind.max_w20_m_s", 1.0, 24.0, "m/s")?;
            }
            if let Some(a) = &w.shear_exponent {
                shear = finite(a, "wind.shear_exponent", 0.0, 0.5, "")?;
            }
        }
        let n_kinds = f.site.is_some() as u8 + f.sea_state.is_some() as u8 + f.grid.is_some() as u8;
        if n_kinds != 1 {
            return Err(cx.err(
                0..0,
                "",
                format!(
                    "give exactly one of [site], [[sea_state]] or [grid] ({} given)",
                    n_kinds
                ),
            ));
        }
        let sea = if let Some(s) = &f.site {
            if s.model.get_ref() != "li_gao_moan_2013" {
                return Err(cx.err(
                    s.model.span(),
                    "site.model",
                    format!("`{}`: allowed li_gao_moan_2013", s.model.get_ref()),
                ));
            }
            let model = match &s.coefficients {
                None => LiGaoMoan::NORWAY_5,
                Some(c) => {
                    c.get_ref()
                        .validate()
                        .map_err(|m| cx.err(c.span(), "site.coefficients", m))?;
                    c.get_ref().clone()
                }
            };
            let edges = |e: &Spanned<Vec<f64>>,
                         field: &str,
                         lo: f64,
                         hi: f64|
             -> Result<Vec<f64>, ScenarioError> {
                let v = e.get_ref();
                if v.len() < 2 || v.len() > 201 {
                    return Err(cx.err(
                        e.span(),
                        field,
                        format!("{} edges: allowed 2 ..= 201", v.len()),
                    ));
                }
                for w in v.windows(2) {
                    if w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater) {
                        return Err(cx.err(
                            e.span(),
                            field,
                            format!("edges must increase ({} then {})", w[0], w[1]),
                        ));
                    }
                }
                if !(v[0] >= lo && v[v.len() - 1] <= hi && v.iter().all(|x| x.is_finite())) {
                    return Err(cx.err(e.span(), field, format!("edges must lie in [{lo}, {hi}]")));
                }
                Ok(v.clone())
            };
            let min_probability = match &s.min_probability {
                None => 1e-4,
                Some(m) => finite(m, "site.min_probability", 0.0, 0.5, "")?,
            };
            SeaStates::Site {
                model: Box::new(model),
                name: s.name.clone().unwrap_or_else(|| "site".into()),
                source: s.source.clone().unwrap_or_default(),
                hs_edges_m: edges(&s.hs_edges_m, "site.hs_edges_m", 0.0, 20.0)?,
                tp_edges_s: edges(&s.tp_edges_s, "site.tp_edges_s", 0.0, 40.0)?,
                min_probability,
            }
        } else if let Some(list) = &f.sea_state {
            if list.is_empty() || list.len() > 10_000 {
                return Err(cx.err(
                    0..0,
                    "sea_state",
                    format!("{} sea states: allowed 1 ..= 10000", list.len()),
                ));
            }
            let mut out = Vec::new();
            let with_p = list.iter().filter(|s| s.probability.is_some()).count();
            if with_p != 0 && with_p != list.len() {
                let s = list.iter().find(|s| s.probability.is_none()).unwrap();
                return Err(cx.err(
                    s.hs_m.span(),
                    "sea_state.probability",
                    "missing: give a probability for every sea state or for none".into(),
                ));
            }
            for (i, s) in list.iter().enumerate() {
                let (hs, tp) = (*s.hs_m.get_ref(), *s.tp_s.get_ref());
                match check_sea_state(hs, tp, &platform) {
                    Err((is_hs, m)) => {
                        let (span, field) = if is_hs {
                            (s.hs_m.span(), "hs_m")
                        } else {
                            (s.tp_s.span(), "tp_s")
                        };
                        return Err(cx.err(span, &format!("sea_state[{i}].{field}"), m));
                    }
                    Ok(w) => warnings.extend(warning_lines(hs, tp, &w).into_iter().map(|w| {
                        format!("{file}: sea_state[{i}]: {w} (simulated, flagged in the summary)")
                    })),
                }
                let p = match &s.probability {
                    None => None,
                    Some(p) => Some(finite(
                        p,
                        &format!("sea_state[{i}].probability"),
                        0.0,
                        1.0,
                        "",
                    )?),
                };
                let u10 = match &s.u10_m_s {
                    None => None,
                    Some(u) => Some(finite(
                        u,
                        &format!("sea_state[{i}].u10_m_s"),
                        0.0,
                        40.0,
                        "m/s",
                    )?),
                };
                out.push((hs, tp, p, u10));
            }
            if with_p > 0 {
                let sum: f64 = out.iter().map(|s| s.2.unwrap()).sum();
                let dev = (sum - 1.0).abs();
                if dev > SUM_TOLERANCE {
                    return Err(cx.err(list[0].probability.as_ref().unwrap().span(), "sea_state.probability", format!(
                        "the probabilities sum to {sum}, not 1 (allowed |Σp − 1| <= {SUM_TOLERANCE}; within it they are renormalised with a warning)"
                    )));
                }
                if dev > 1e-6 {
                    warnings.push(format!(
                        "{file}: sea-state probabilities sum to {sum}: renormalised to 1 (allowed deviation {SUM_TOLERANCE})"
                    ));
                    for s in &mut out {
                        s.2 = s.2.map(|p| p / sum);
                    }
                }
            }
            SeaStates::List(out)
        } else {
            let g = f.grid.as_ref().unwrap();
            let (hs, tp) = (g.hs_m.get_ref(), g.tp_s.get_ref());
            if hs.is_empty() || tp.is_empty() || hs.len() * tp.len() > 10_000 {
                return Err(cx.err(
                    g.hs_m.span(),
                    "grid",
                    "1 ..= 10000 grid points allowed".into(),
                ));
            }
            let mut out = Vec::new();
            for &h in hs {
                for &t in tp {
                    match check_sea_state(h, t, &platform) {
                        Err((is_hs, m)) => {
                            let (span, field) = if is_hs {
                                (g.hs_m.span(), "grid.hs_m")
                            } else {
                                (g.tp_s.span(), "grid.tp_s")
                            };
                            return Err(cx.err(span, field, m));
                        }
                        Ok(w) => warnings.extend(warning_lines(h, t, &w).into_iter().map(|w| {
                            format!("{file}: grid: {w} (simulated, flagged in the summary)")
                        })),
                    }
                    out.push((h, t, None, None));
                }
            }
            SeaStates::List(out)
        };
        let wind_source = match wind_source {
            Some(WindSource::Site) if !matches!(sea, SeaStates::Site { .. }) => {
                let s = f.wind.as_ref().and_then(|w| w.source.as_ref()).unwrap();
                return Err(cx.err(s.span(), "wind.source", "`site` needs a [site] model (sea states given as a list or grid have no joint wind)".into()));
            }
            Some(w) => w,
            None if matches!(sea, SeaStates::Site { .. }) => WindSource::Site,
            None => WindSource::Fixed(0.0),
        };
        let params = match &f.params {
            None => elektrail_model::Parameters::default(),
            Some(t) => {
                let s = toml::to_string(t.get_ref())
                    .map_err(|e| cx.err(t.span(), "params", e.to_string()))?;
                elektrail_model::Parameters::from_toml_str(&s)
                    .map_err(|e| cx.err(t.span(), "params", e.to_string()))?
            }
        };
        let tolerances = match &f.tolerances {
            None => elektrail_offshore::Tolerances::default(),
            Some(t) => {
                let tol: elektrail_offshore::Tolerances = toml::Value::Table(t.get_ref().clone())
                    .try_into()
                    .map_err(|e: toml::de::Error| {
                        cx.err(t.span(), "tolerances", e.message().to_string())
                    })?;
                tol.validate()
                    .map_err(|e| cx.err(t.span(), "tolerances", e.to_string()))?;
                tol
            }
        };
        let coupling = match &f.coupling {
            None => elektrail_offshore::Coupling::default(),
            Some(t) => {
                let c: elektrail_offshore::Coupling =
                    toml::Value::Table(t.get_ref().clone()).try_into().map_err(
                        |e: toml::de::Error| cx.err(t.span(), "coupling", e.message().to_string()),
                    )?;
                // the steps with the system's window and approach (the work bound)
                elektrail_offshore::LandingInputs {
                    params: params.clone(),
                    tolerances,
                    coupling: c,
                    ..elektrail_offshore::LandingInputs::default()
                }
                .validate()
                .map_err(|e| cx.err(t.span(), "coupling", e.to_string()))?;
                c
            }
        };
        let target_success = match f.sizing.as_ref().and_then(|s| s.target_success.as_ref()) {
            None => 0.99,
            Some(t) => {
                let x = *t.get_ref();
                if !(x > 0.0 && x < 1.0) {
                    return Err(cx.err(
                        t.span(),
                        "sizing.target_success",
                        format!("{x}: allowed 0 < target < 1"),
                    ));
                }
                x
            }
        };
        let n_conditions = operations.len() as u64
            * match &sea {
                SeaStates::List(l) => l.len() as u64,
                SeaStates::Site {
                    hs_edges_m,
                    tp_edges_s,
                    ..
                } => ((hs_edges_m.len() - 1) * (tp_edges_s.len() - 1)) as u64,
            };
        if n_conditions.saturating_mul(samples) > MAX_SAMPLES {
            let span = f
                .samples_per_sea_state
                .as_ref()
                .map(|s| s.span())
                .unwrap_or(0..0);
            return Err(cx.err(
                span,
                "samples_per_sea_state",
                format!(
                "{samples} × {n_conditions} conditions exceeds the bound of {MAX_SAMPLES} samples"
            ),
            ));
        }
        Ok(Scenario {
            name,
            description: f.description.clone().unwrap_or_default(),
            master_seed,
            samples_per_sea_state: samples,
            chunk_size,
            operations,
            platform,
            rail_heading_rad,
            rail_heading_deg,
            wind_source,
            wind_direction,
            turbulence,
            shear_exponent: shear,
            max_w20_m_s: max_w20,
            sea,
            params,
            tolerances,
            coupling,
            target_success,
            warnings,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> ScenarioError {
        Scenario::parse(text, "s.toml").unwrap_err()
    }

    const BASE: &str = "name = \"t\"\n";

    #[test]
    fn the_default_parses() {
        let s = Scenario::default_scenario();
        assert!(matches!(s.sea, SeaStates::Site { .. }));
        assert_eq!(s.wind_source, WindSource::Site);
    }

    #[test]
    fn unknown_field_names_file_line_and_field() {
        let e = err(&format!(
            "{BASE}samples = 3\n[[sea_state]]\nhs_m = 1\ntp_s = 8\n"
        ));
        assert_eq!(
            (e.file.as_str(), e.line, e.field.as_str()),
            ("s.toml", 2, "samples"),
            "{e}"
        );
        let e = err(&format!(
            "{BASE}[[sea_state]]\nhs_m = 1\ntp_s = 8\nprob = 1\n"
        ));
        assert_eq!((e.line, e.field.as_str()), (5, "prob"), "{e}");
    }

    #[test]
    fn negative_hs_and_low_tp_are_rejected_with_their_line() {
        let e = err(&format!(
            "{BASE}[[sea_state]]\nhs_m = 1\ntp_s = 8\n[[sea_state]]\nhs_m = -1\ntp_s = 8\n"
        ));
        assert_eq!((e.line, e.field.as_str()), (6, "sea_state[1].hs_m"), "{e}");
        // Hs 4 m, Tp 4 s: steepness 0.160 > 1/7 (breaking): no linear sea
        let e = err(&format!("{BASE}[[sea_state]]\nhs_m = 4\ntp_s = 4\n"));
        assert_eq!((e.line, e.field.as_str()), (4, "sea_state[0].tp_s"), "{e}");
        assert!(
            e.message.contains("below the sea-state model's range") && e.message.contains("1/7"),
            "{e}"
        );
    }

    /// As `elektrail land`: a sea state steeper than DNV-RP-C205's limiting
    /// steepness but below breaking (Hs 4 m, Tp 5 s: 0.103 > 1/15) is
    /// accepted with a warning naming the limit, not rejected.
    #[test]
    fn dnv_steep_sea_states_warn_like_land() {
        let s = Scenario::parse(
            &format!(
                "{BASE}[[sea_state]]\nhs_m = 4\ntp_s = 5\n[[sea_state]]\nhs_m = 1\ntp_s = 8\n"
            ),
            "f.toml",
        )
        .unwrap();
        assert_eq!(s.warnings.len(), 1, "{:?}", s.warnings);
        assert!(
            s.warnings[0].contains("sea_state[0]") && s.warnings[0].contains("DNV-RP-C205"),
            "{:?}",
            s.warnings
        );
        let w = check_sea_state(
            4.0,
            5.0,
            &Platform::Preset(wave_motion::PlatformPreset::SemiSub),
        )
        .unwrap();
        assert_eq!(w[0].quantity, "steepness");
        // the same finding that `land`/`waves` warn with (wave_motion::validity)
        let cfg = wave_motion::PlatformMotionConfig::preset(
            4.0,
            5.0,
            wave_motion::PlatformPreset::SemiSub,
            0,
        )
        .unwrap();
        assert_eq!(w, wave_motion::validity::check(&cfg));
    }

    #[test]
    fn probabilities_must_sum_to_one() {
        let two = |a: f64, b: f64| {
            format!("{BASE}[[sea_state]]\nhs_m = 1\ntp_s = 8\nprobability = {a}\n[[sea_state]]\nhs_m = 2\ntp_s = 9\nprobability = {b}\n")
        };
        let e = err(&two(0.5, 0.4));
        assert!(e.message.contains("sum to 0.9"), "{e}");
        let s = Scenario::parse(&two(0.5, 0.505), "s.toml").unwrap();
        assert_eq!(s.warnings.len(), 1);
        let SeaStates::List(l) = &s.sea else { panic!() };
        assert!((l[0].2.unwrap() + l[1].2.unwrap() - 1.0).abs() < 1e-12);
        assert!(Scenario::parse(&two(0.5, 0.5), "s.toml")
            .unwrap()
            .warnings
            .is_empty());
    }

    /// `[coupling]` sets the landings' steps (a convergence check of a
    /// campaign); unknown fields and out-of-range steps are named.
    #[test]
    fn coupling_is_set_and_checked() {
        let grid = "[grid]\nhs_m = [1]\ntp_s = [8]\n";
        let s = Scenario::parse(
            &format!("{BASE}{grid}[coupling]\ndt_approach_s = 0.005\ndt_s = 0.005\n"),
            "s.toml",
        )
        .unwrap();
        let c = elektrail_offshore::Coupling::default();
        assert_eq!(
            s.coupling,
            elektrail_offshore::Coupling {
                dt_approach_s: 0.005,
                dt_s: 0.005,
                ..c
            }
        );
        assert_eq!(
            Scenario::parse(&format!("{BASE}{grid}"), "s.toml")
                .unwrap()
                .coupling,
            c
        );
        let e = err(&format!("{BASE}{grid}[coupling]\ndt_foo = 0.01\n"));
        assert_eq!(e.field, "coupling", "{e}");
        assert!(e.message.contains("dt_foo"), "{e}");
        let e = err(&format!("{BASE}{grid}[coupling]\ndt_s = 0.5\n"));
        assert_eq!((e.line, e.field.as_str()), (5, "coupling"), "{e}");
        assert!(e.message.contains("coupling.dt_s"), "{e}");
    }

    #[test]
    fn other_fields_are_checked() {
        let e = err(&format!(
            "{BASE}operation = \"hover\"\n[grid]\nhs_m = [1]\ntp_s = [8]\n"
        ));
        assert_eq!((e.line, e.field.as_str()), (2, "operation"));
        let e = err(&format!(
            "{BASE}platform = \"raft\"\n[grid]\nhs_m = [1]\ntp_s = [8]\n"
        ));
        assert_eq!(e.field, "platform");
        let e = err(&format!(
            "{BASE}samples_per_sea_state = 0\n[grid]\nhs_m = [1]\ntp_s = [8]\n"
        ));
        assert_eq!(e.field, "samples_per_sea_state");
        let e = err(&format!(
            "{BASE}[grid]\nhs_m = [1]\ntp_s = [8]\n[params]\nm_uav = -3.0\n"
        ));
        assert_eq!((e.line, e.field.as_str()), (5, "params"), "{e}");
        let e = err(BASE);
        assert!(e.message.contains("exactly one of"), "{e}");
        let e = err(&format!(
            "{BASE}[site]\nmodel = \"x\"\nhs_edges_m = [0, 1]\ntp_edges_s = [4, 8]\n"
        ));
        assert_eq!(e.field, "site.model");
        let e = err(&format!("{BASE}[site]\nmodel = \"li_gao_moan_2013\"\nhs_edges_m = [0, 1, 1]\ntp_edges_s = [4, 8]\n"));
        assert_eq!((e.line, e.field.as_str()), (4, "site.hs_edges_m"), "{e}");
    }

    /// A scratch directory of this test process.
    fn scratch(name: &str) -> std::path::PathBuf {
        let d =
            std::env::temp_dir().join(format!("elektrail-scenario-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// Heave and roll over headings 0 … π (a half circle), ω 0.1 … `w_max`.
    fn half_circle_csv(w_max: f64) -> String {
        let mut s = String::from("dof,omega_rad_s,heading_rad,amp,phase_rad\n");
        for h in [0.0, 0.25, 0.5, 0.75, 1.0] {
            let b = h * std::f64::consts::PI;
            let n = (w_max / 0.1).round() as usize;
            for k in 1..=n {
                let w = 0.1 * k as f64;
                s.push_str(&format!("heave,{w},{b},1,0\n"));
                s.push_str(&format!("roll,{w},{b},{},-1.5\n", 0.01 * b.sin().abs()));
            }
        }
        s
    }

    /// `rao_csv` (relative to the scenario file) with `rao_mirror`: the
    /// table is the one `--rao-csv FILE --rao-mirror` reads, its text is
    /// recorded, and parsing from the record gives the same scenario without
    /// the file; a table ending below the waves' frequencies warns (the
    /// coverage rule of `land --rao-csv`).
    #[test]
    fn an_rao_table_file_is_read_relative_to_the_scenario_and_recorded() {
        let d = scratch("ok");
        std::fs::create_dir_all(d.join("t")).unwrap();
        let csv = half_circle_csv(1.5);
        std::fs::write(d.join("t/half.csv"), &csv).unwrap();
        let text = "name = \"t\"\nrao_csv = \"t/half.csv\"\nrao_mirror = true\n[[sea_state]]\nhs_m = 1\ntp_s = 8\n";
        let file = d.join("s.toml").display().to_string();
        let s = Scenario::parse(text, &file).unwrap();
        let Platform::RaoCsv(t) = &s.platform else {
            panic!("{:?}", s.platform)
        };
        assert_eq!((t.path.as_str(), t.mirror), ("t/half.csv", true));
        assert_eq!(t.text, csv);
        let direct = crate::cli::sea::SeaArgs {
            hs: Some(1.0),
            tp: Some(8.0),
            rao_csv: Some(d.join("t/half.csv")),
            rao_mirror: true,
            ..Default::default()
        }
        .config()
        .unwrap()
        .unwrap();
        assert_eq!(t.response, direct.response);
        assert_eq!(s.files().get("t/half.csv"), Some(&csv));
        // from the record, wherever the file is (here: nowhere)
        std::fs::remove_dir_all(&d).unwrap();
        let again = Scenario::parse_recorded(text, &file, &s.files()).unwrap();
        assert_eq!(again, s);
        let e = Scenario::parse_recorded(text, "c", &Default::default()).unwrap_err();
        assert_eq!(e.field, "rao_csv", "{e}");
        // the table ends at 1.5 rad/s, the waves reach above: flagged, not refused
        assert!(
            s.warnings
                .iter()
                .any(|w| w.contains("rao_csv t/half.csv ends at omega = 1.500 rad/s")),
            "{:?}",
            s.warnings
        );
        let w = check_sea_state(1.0, 8.0, &s.platform).unwrap();
        assert_eq!(w.last().unwrap().quantity, "rao_coverage");
    }

    /// Tp is checked against the table's period range, 2π/ω over the
    /// frequencies every DOF table covers (here heave and roll 0.1 … 1.5
    /// rad/s: 4.189 … 62.83 s, the 40 s bound of every platform above it):
    /// below it an error naming `tp_s` (a site's cell: not simulated, counted
    /// as outside the model's range), inside it simulated.
    #[test]
    fn tp_is_checked_against_the_rao_tables_period_range() {
        let d = scratch("tp");
        std::fs::write(d.join("half.csv"), half_circle_csv(1.5)).unwrap();
        let file = d.join("s.toml").display().to_string();
        let scen = |tp: f64| {
            format!("name = \"t\"\nrao_csv = \"half.csv\"\nrao_mirror = true\n[[sea_state]]\nhs_m = 0.2\ntp_s = {tp}\n")
        };
        let s = Scenario::parse(&scen(4.3), &file).unwrap();
        let Platform::RaoCsv(t) = &s.platform else {
            panic!("{:?}", s.platform)
        };
        let two_pi = 2.0 * std::f64::consts::PI;
        assert_eq!(t.period_range_s, (two_pi / 1.5, two_pi / 0.1));
        let e = Scenario::parse(&scen(4.1), &file).unwrap_err();
        assert_eq!((e.line, e.field.as_str()), (6, "sea_state[0].tp_s"), "{e}");
        assert!(
            e.message
                .contains("outside the period range of rao_csv half.csv (4.189 <= Tp <= 62.832 s")
                && e.message.contains("Tp = 4.1 s"),
            "{e}"
        );
        // the same sea state on the semisub preset (its table reaches 3 rad/s) is simulated
        assert!(check_sea_state(
            0.2,
            4.1,
            &Platform::Preset(wave_motion::PlatformPreset::SemiSub)
        )
        .is_ok());
        let (is_hs, m) = check_sea_state(0.2, 4.1, &s.platform).unwrap_err();
        assert!(!is_hs && m.contains("period range"), "{m}");
        // the fixed 40 s bound still applies above the table's range
        assert!(check_sea_state(0.2, 45.0, &s.platform).is_err());
        // DOF tables that share no frequency: refused when the file is read
        std::fs::write(
            d.join("apart.csv"),
            "dof,omega_rad_s,heading_rad,amp,phase_rad\nheave,0.5,0,1,0\nheave,0.6,0,1,0\nroll,0.8,0,0.1,0\nroll,0.9,0,0.1,0\n",
        )
        .unwrap();
        let e = Scenario::parse(
            "name = \"t\"\nrao_csv = \"apart.csv\"\n[[sea_state]]\nhs_m = 1\ntp_s = 8\n",
            &file,
        )
        .unwrap_err();
        assert_eq!((e.line, e.field.as_str()), (2, "rao_csv"), "{e}");
        assert!(e.message.contains("share no frequency"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }

    /// A site's scatter diagram on a table ending at 1 rad/s (Tp >= 2π = 6.283
    /// s): the Tp 4–8 s cells (centre 6 s) are outside the model's range,
    /// counted as not simulated, the others simulated as on the preset.
    #[test]
    fn site_cells_outside_the_tables_period_range_are_not_simulated() {
        let d = scratch("site");
        std::fs::write(d.join("half.csv"), half_circle_csv(1.0)).unwrap();
        let file = d.join("s.toml").display().to_string();
        let site = "[site]\nmodel = \"li_gao_moan_2013\"\nhs_edges_m = [0, 1, 2, 3]\ntp_edges_s = [4, 8, 12, 16]\nmin_probability = 0\n";
        let table = Scenario::parse(
            &format!("name = \"t\"\nrao_csv = \"half.csv\"\nrao_mirror = true\n{site}"),
            &file,
        )
        .unwrap();
        let preset = Scenario::parse(&format!("name = \"t\"\n{site}"), &file).unwrap();
        let (pt, pp) = (
            crate::campaign::Plan::new(&table),
            crate::campaign::Plan::new(&preset),
        );
        let tp6: f64 = pp
            .conditions
            .iter()
            .filter(|c| c.tp_s < 8.0)
            .map(|c| c.probability.unwrap())
            .sum();
        assert!(tp6 > 0.01, "{tp6}");
        assert!(pt.conditions.iter().all(|c| c.tp_s > 8.0));
        assert_eq!(pt.conditions.len(), pp.conditions.len() - 3);
        let (ut, up) = (pt.unsimulated, pp.unsimulated);
        assert!(
            (ut.outside_model_range - (up.outside_model_range + tp6)).abs() < 1e-12,
            "{ut:?} {up:?} {tp6}"
        );
        let _ = std::fs::remove_dir_all(&d);
    }

    /// A missing file, a bad row, headings that do not cover the circle
    /// without `rao_mirror`, `platform` with `rao_csv`, `rao_mirror` alone:
    /// each an error naming the scenario's line and the field, and the RAO
    /// file and its line where the table is at fault.
    #[test]
    fn bad_rao_table_input_is_named() {
        let d = scratch("bad");
        let file = d.join("s.toml").display().to_string();
        let scen =
            |extra: &str| format!("name = \"t\"\n{extra}\n[[sea_state]]\nhs_m = 1\ntp_s = 8\n");
        let e = Scenario::parse(&scen("rao_csv = \"nope.csv\""), &file).unwrap_err();
        assert_eq!((e.line, e.field.as_str()), (2, "rao_csv"), "{e}");
        assert!(
            e.message.contains("nope.csv") && e.message.contains("No such file"),
            "{e}"
        );
        std::fs::write(
            d.join("bad.csv"),
            "dof,omega_rad_s,heading_rad,amp,phase_rad\nheave,0.5,0,1,0\nheave,0.6,0,x,0\n",
        )
        .unwrap();
        let e = Scenario::parse(&scen("\nrao_csv = \"bad.csv\""), &file).unwrap_err();
        assert_eq!((e.line, e.field.as_str()), (3, "rao_csv"), "{e}");
        assert!(
            e.message.contains("bad.csv")
                && e.message.contains("line 3")
                && e.message.contains("`amp`"),
            "{e}"
        );
        std::fs::write(d.join("half.csv"), half_circle_csv(2.0)).unwrap();
        let e = Scenario::parse(&scen("rao_csv = \"half.csv\""), &file).unwrap_err();
        assert_eq!(e.field, "rao_csv", "{e}");
        assert!(
            e.message.contains("headings cover only") && e.message.contains("`rao_mirror = true`"),
            "{e}"
        );
        let e = Scenario::parse(
            &scen("platform = \"barge\"\nrao_csv = \"half.csv\"\nrao_mirror = true"),
            &file,
        )
        .unwrap_err();
        assert_eq!((e.line, e.field.as_str()), (2, "platform"), "{e}");
        let e = Scenario::parse(&scen("rao_mirror = true"), &file).unwrap_err();
        assert_eq!((e.line, e.field.as_str()), (2, "rao_mirror"), "{e}");
        assert!(Scenario::parse(&scen("rao_csv = \"half.csv\"\nrao_mirror = true"), &file).is_ok());
        let _ = std::fs::remove_dir_all(&d);
    }
}

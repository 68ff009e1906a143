//! `elektrail land`: one coupled offshore landing (`elektrail_offshore::land`):
//! parse, call the library, print, write. The summary starts with
//! `result: success` or `result: failed (<first failed criterion>)`, then
//! the margins; exit 1 when the landing failed.

use std::path::{Path, PathBuf};

use elektrail_aircraft::{DrydenConfig, Shear, TetherLaw, WindConfig};
use elektrail_offshore::replay::{self, ReplayInputs};
use elektrail_offshore::{
    land, land_with_trace, LandingInputs, LandingRecord, Tolerances, TraceRow,
};
use serde_json::json;
use wave_motion::PlatformMotionConfig;

use super::sea::{SeaArgs, SEA_SCENARIO_ARGS};
use super::verdict::{CliError, Verdict};
use crate::output::{self, OutputPath};
use crate::plot::{Marker, Panel, Series};
use crate::say;

/// Wind options shared by `land` and `launch`.
#[derive(clap::Args, Debug, Clone, Default)]
#[command(next_help_heading = "Wind")]
pub struct WindArgs {
    /// Headwind along the rail: mean wind W20 [m/s] at 20 ft from ahead
    /// (negative: tailwind), in [−40, 40]. Not with --wind.
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "M_S",
        conflicts_with = "wind"
    )]
    pub headwind: Option<f64>,
    /// Mean wind speed W20 at 20 ft (6.1 m) [m/s], in [0, 40].
    #[arg(long, allow_negative_numbers = true, value_name = "M_S")]
    pub wind: Option<f64>,
    /// Direction the wind comes from relative to the rail [deg] (0 = headwind, 90 = from the left) [default: 0].
    #[arg(long, allow_negative_numbers = true, value_name = "DEG")]
    pub wind_from: Option<f64>,
    /// Dryden turbulence (MIL-HDBK-1797 low altitude, σ_w = 0.1 W20 unless --sigma-w).
    #[arg(long)]
    pub turbulence: bool,
    /// Vertical turbulence intensity σ_w [m/s] (implies --turbulence).
    #[arg(long, allow_negative_numbers = true, value_name = "M_S")]
    pub sigma_w: Option<f64>,
    /// Power-law shear exponent [-] [default: the aircraft crate's, 0.12].
    #[arg(long, allow_negative_numbers = true)]
    pub shear_exponent: Option<f64>,
}

impl WindArgs {
    /// The wind configuration (validated by the library).
    pub fn config(&self) -> Result<WindConfig, CliError> {
        let (w20, from) = match (self.headwind, self.wind) {
            (Some(h), _) => (h.abs(), if h < 0.0 { std::f64::consts::PI } else { 0.0 }),
            (None, Some(w)) => (w, 0.0),
            (None, None) => (0.0, 0.0),
        };
        let from = match self.wind_from {
            Some(d) if d.is_finite() => d.to_radians() + from,
            Some(d) => {
                return Err(CliError::usage(format!(
                    "--wind-from {}: a finite angle in deg",
                    elektrail_model::number::Shown(d)
                )))
            }
            None => from,
        };
        let mut c = WindConfig::steady(w20, from);
        if let Some(e) = self.shear_exponent {
            c.shear = Shear::PowerLaw { exponent: e };
        }
        if self.turbulence || self.sigma_w.is_some() {
            c.turbulence = Some(DrydenConfig {
                sigma_w_m_s: self.sigma_w,
                ..DrydenConfig::default()
            });
        }
        c.validate()
            .map_err(|e| CliError::usage(format!("wind: {e}")))?;
        Ok(c)
    }
}

/// The wind options ([`WindArgs`]): scenario options that conflict with `--inputs`.
pub const WIND_SCENARIO_ARGS: [&str; 6] = [
    "headwind",
    "wind",
    "wind_from",
    "turbulence",
    "sigma_w",
    "shear_exponent",
];

/// `own` + the wind and sea options: every option that sets a scenario, so
/// conflicts with `--inputs` (all but `--seed` and the output options).
pub fn scenario_args(own: &[&'static str]) -> Vec<&'static str> {
    own.iter()
        .chain(&WIND_SCENARIO_ARGS)
        .chain(&SEA_SCENARIO_ARGS)
        .copied()
        .collect()
}

/// `land`'s own scenario options.
const LAND_ARGS: [&str; 7] = [
    "params",
    "tolerances",
    "tol_scale",
    "tether_tension",
    "approach_distance",
    "rail_length",
    "t_sea_start",
];

#[derive(clap::Args, Debug)]
pub struct LandArgs {
    /// Replay a landing: a record JSON as `--record` writes it (its `seed`
    /// and `inputs`; the results in it are not read) or a bare inputs object
    /// with `--seed` (`-` = stdin). Writes the same outputs as a normal run:
    /// the record of a replayed record is byte-identical. Not with the
    /// scenario options (the file has the scenario); `--seed` overrides the
    /// record's seed.
    #[arg(long, value_name = "FILE", conflicts_with_all = scenario_args(&LAND_ARGS))]
    pub inputs: Option<PathBuf>,
    /// Parameter overrides (TOML); defaults are the paper's Tables 4–7 (`elektrail params`).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Capture tolerances (TOML: any of dx_m, dy_m, dvx_m_s, sink_rate_m_s, dz_m, dyaw_rad, dpitch_rad, droll_rad).
    #[arg(long, value_name = "FILE")]
    pub tolerances: Option<PathBuf>,
    /// Multiply every capture tolerance by this factor (> 0) [default: 1].
    #[arg(long, allow_negative_numbers = true)]
    pub tol_scale: Option<f64>,
    /// Constant tether tension on the aircraft (and on the carriage after capture) [N] [default: slack].
    #[arg(long, allow_negative_numbers = true, value_name = "N")]
    pub tether_tension: Option<f64>,
    /// Initial distance of the aircraft before the capture point [m] [default: 200].
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    pub approach_distance: Option<f64>,
    /// Rail length [m] [default: this model's fixed-ground system length, eq. 30].
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    pub rail_length: Option<f64>,
    /// Sea-state time of the landing's t = 0 [s], >= 0 (which waves it meets) [default: 0].
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub t_sea_start: Option<f64>,
    #[command(flatten)]
    pub wind: WindArgs,
    #[command(flatten)]
    pub sea: SeaArgs,
    #[command(flatten)]
    pub outputs: RecordOutputs,
}

/// The outputs `elektrail land` and `elektrail launch` share.
#[derive(clap::Args, Debug)]
pub struct RecordOutputs {
    /// CSV time series (`-` = stdout): t_s, uav_x_m, …, phase.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The record (JSON): result, first_failed, margins, …, seed and inputs.
    #[arg(long, value_name = "FILE")]
    pub record: Option<PathBuf>,
    /// Plot heights, relative position and speed (a landing: the window shaded), and the margins (FILE.svg or FILE.png).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Print the machine-readable summary (JSON) on stdout; the report goes to stderr.
    #[arg(long)]
    pub json: bool,
}

/// The CSV, record and plot paths, checked before anything is computed.
pub type OutputPaths = (Option<OutputPath>, Option<OutputPath>, Option<OutputPath>);

impl RecordOutputs {
    /// Parse and check the output paths (and claim stdout for `--json`).
    pub fn paths(&self) -> Result<OutputPaths, CliError> {
        let out = OutputPath::parse_opt("--out", self.out.as_deref(), output::CSV)?;
        let record = OutputPath::parse_opt("--record", self.record.as_deref(), output::JSON)?;
        let plot = OutputPath::parse_opt("--plot", self.plot.as_deref(), output::PLOT)?;
        if self.json {
            output::claim_stdout("--json")?;
        }
        Ok((out, record, plot))
    }
}

/// Write the CSV trace, the JSON record and the plot that were asked for
/// (paths from [`RecordOutputs::paths`]), and the verdict every landing or
/// take-off ends with: `result: success` or `result: failed (<first failed>)`.
pub fn write_outputs<R: serde::Serialize>(
    (out, record_out, plot_out): &OutputPaths,
    r: &R,
    trace: &[TraceRow],
    plot: impl Fn(&OutputPath, &R, &[TraceRow]) -> Result<(), CliError>,
) -> Result<(), CliError> {
    if let Some(o) = out {
        write_trace(o, trace)?;
        say!("wrote {} ({} rows)", o.display(), trace.len());
    }
    if let Some(o) = record_out {
        let s = serde_json::to_string_pretty(r).map_err(|e| o.io_error(e))?;
        o.write_bytes(format!("{s}\n").as_bytes())?;
        say!("wrote {}", o.display());
    }
    if let Some(o) = plot_out {
        plot(o, r, trace)?;
        say!("wrote {}", o.display());
    }
    Ok(())
}

/// `result: success`, or `result: failed (<first failed criterion>)`.
pub fn result_verdict(ok: bool, first_failed: Option<&str>) -> Verdict {
    if ok {
        Verdict::pass("result: success")
    } else {
        Verdict::fail(format!(
            "result: failed ({})",
            first_failed.unwrap_or("unknown")
        ))
    }
}

/// CSV header of a landing/take-off time series (units in the names).
pub const HEADER: &str =
    "t_s,uav_x_m,uav_y_m,uav_z_m,uav_vx_m_s,uav_vz_m_s,carriage_x_m,carriage_v_m_s,\
interface_x_m,interface_z_m,interface_vz_m_s,deck_pitch_rad,dx_m,dvx_m_s,dz_m,sink_rate_m_s,phase";

/// Write the trace as CSV through the one output module.
pub fn write_trace(o: &OutputPath, rows: &[TraceRow]) -> Result<(), CliError> {
    o.write_atomic(|w| {
        writeln!(w, "{HEADER}")?;
        for r in rows {
            writeln!(
                w,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                r.t_s,
                r.uav_x_m,
                r.uav_y_m,
                r.uav_z_m,
                r.uav_vx_m_s,
                r.uav_vz_m_s,
                r.carriage_x_m,
                r.carriage_v_m_s,
                r.interface_x_m,
                r.interface_z_m,
                r.interface_vz_m_s,
                r.deck_pitch_rad,
                r.dx_m,
                r.dvx_m_s,
                r.dz_m,
                r.sink_rate_m_s,
                r.phase.name()
            )?;
        }
        Ok(())
    })
}

/// `result: …` line, then one line per margin.
pub fn summary(
    ok: bool,
    first_failed: Option<&str>,
    margins: &std::collections::BTreeMap<String, f64>,
) -> String {
    let mut s = if ok {
        "result: success\n".to_string()
    } else {
        format!("result: failed ({})\n", first_failed.unwrap_or("unknown"))
    };
    s += "margins ((tolerance − |value|)/tolerance, ≥ 0 holds):\n";
    for (k, m) in margins {
        s += &format!(
            "  {k:<24} {m:>8.3}{}\n",
            if *m < 0.0 { "  FAIL" } else { "" }
        );
    }
    s
}

pub(crate) fn positive(name: &str, v: Option<f64>) -> Result<Option<f64>, CliError> {
    match v {
        Some(x) if !(x.is_finite() && x > 0.0) => Err(CliError::usage(format!(
            "{name} {}: must be finite and > 0",
            elektrail_model::number::Shown(x)
        ))),
        v => Ok(v),
    }
}

/// Largest `--inputs` file [bytes] (64 MiB; a record with a BEM preset's RAO
/// tables inline is ≈ 5 MB).
pub const MAX_INPUTS_BYTES: u64 = 64 << 20;

/// How `--inputs FILE` is named in messages (`stdin` for `-`).
fn inputs_name(file: &Path) -> String {
    if file.as_os_str() == "-" {
        "stdin".to_string()
    } else {
        file.display().to_string()
    }
}

/// An error of the operation run on replayed inputs (raised after the file
/// was read and validated, e.g. by the sea's synthesis or the carriage
/// model): named by the file, as the reading errors are (review 5, F2).
pub fn replay_run_error(file: Option<&Path>, e: elektrail_offshore::OffshoreError) -> CliError {
    match file {
        None => CliError::usage(e.to_string()),
        Some(f) => {
            let name = inputs_name(f);
            match e {
                elektrail_offshore::OffshoreError::Input {
                    field,
                    value,
                    allowed,
                } => CliError::usage(format!(
                    "--inputs {name}: inputs.{field}: {value} is invalid: allowed {allowed}"
                )),
                elektrail_offshore::OffshoreError::Sea(m) => {
                    CliError::usage(format!("--inputs {name}: inputs.sea: {m}"))
                }
                e => CliError::usage(format!("--inputs {name}: inputs: {e}")),
            }
        }
    }
}

/// `--inputs FILE` (`-` = stdin, both at most [`MAX_INPUTS_BYTES`]) read
/// back through [`elektrail_offshore::replay`]: the inputs, the seed
/// (`--seed`, else the record's) and the sea's validity warnings (the rule
/// of every sea option, [`super::sea::validity_warnings`], and a non-preset
/// RAO table's frequency coverage, [`super::sea::replayed_table_warning`];
/// printed to stderr). A bad file is a usage error naming the file and the field path.
/// With `--seed` the sea's `synthesis.seed` is set to it, as a direct run
/// with `--seed` writes it (the field is replaced by the landing's sea
/// stream, so only the record changes: it is the direct run's, review 5 F3).
pub fn replay_inputs<I: ReplayInputs>(
    file: &Path,
    seed: Option<u64>,
    sea: impl Fn(&mut I) -> Option<&mut PlatformMotionConfig>,
) -> Result<(I, u64, Vec<String>), CliError> {
    let stdin = file.as_os_str() == "-";
    let name = inputs_name(file);
    // bounded: `--inputs /dev/zero` must not exhaust memory
    let reader: Box<dyn std::io::Read> = if stdin {
        Box::new(std::io::stdin())
    } else {
        Box::new(
            std::fs::File::open(file)
                .map_err(|e| CliError::usage(format!("--inputs {name}: {e}")))?,
        )
    };
    let text = crate::input::read_text_from(
        reader,
        &name,
        MAX_INPUTS_BYTES,
        "a record (a BEM preset's is ≈ 5 MiB)",
    )
    .map_err(|e| CliError::usage(format!("--inputs {e}")))?;
    let mut r = replay::from_json::<I>(&text)
        .map_err(|e| CliError::usage(format!("--inputs {name}: {e}")))?;
    drop(text);
    if let (Some(s), Some(c)) = (seed, sea(&mut r.inputs)) {
        c.synthesis.seed = s;
    }
    let seed = seed.or(r.seed).ok_or_else(|| {
        CliError::usage(format!(
            "--inputs {name}: a bare inputs object has no seed: add --seed N"
        ))
    })?;
    // the rules of every sea option: validity, and a (non-preset) RAO
    // table's frequency coverage for the landing's own sea seed
    let warnings = match sea(&mut r.inputs) {
        Some(c) => {
            let named = |e: CliError| CliError::usage(format!("--inputs {name}: {}", e.message));
            let mut w = super::sea::validity_warnings(c).map_err(named)?;
            let sea_seed = elektrail_offshore::Seeds::split(seed).sea;
            w.extend(super::sea::replayed_table_warning(c, sea_seed).map_err(named)?);
            w
        }
        None => Vec::new(),
    };
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    Ok((r.inputs, seed, warnings))
}

/// The landing inputs from the arguments (what `elektrail land` computes).
pub fn inputs(a: &LandArgs) -> Result<(LandingInputs, u64, Vec<String>), CliError> {
    let mut i = LandingInputs {
        params: super::load_params(a.params.as_deref())?,
        wind: a.wind.config()?,
        ..LandingInputs::default()
    };
    if let Some(p) = &a.tolerances {
        let text = crate::input::read_text(p, super::MAX_TOML_BYTES, "a tolerance file")
            .map_err(|e| CliError::usage(format!("--tolerances {e}")))?;
        i.tolerances = toml::from_str::<Tolerances>(&text)
            .map_err(|e| CliError::usage(format!("--tolerances {}: {e}", p.display())))?;
    }
    if let Some(f) = positive("--tol-scale", a.tol_scale)? {
        i.tolerances = i.tolerances.scaled(f);
    }
    if let Some(t) = a.tether_tension {
        i.tether = TetherLaw::Constant { tension_n: t };
    }
    if let Some(d) = a.approach_distance {
        i.approach.distance_m = d;
    }
    i.rail_length_m = a.rail_length;
    if let Some(t) = a.t_sea_start {
        i.t_sea_start_s = t;
    }
    let seed = a.sea.seed.unwrap_or(super::sea::DEFAULT_SEED);
    let sea_seed = elektrail_offshore::Seeds::split(seed).sea;
    let (sea, warnings) = a.sea.checked_config(sea_seed)?.unzip();
    i.sea = sea;
    i.validate().map_err(|e| CliError::usage(e.to_string()))?;
    Ok((i, seed, warnings.unwrap_or_default()))
}

pub fn run(a: &LandArgs) -> Result<Verdict, CliError> {
    let paths = a.outputs.paths()?;
    let (inp, seed, warnings) = match &a.inputs {
        Some(f) => replay_inputs::<LandingInputs>(f, a.sea.seed, |i| i.sea.as_mut())?,
        None => inputs(a)?,
    };
    // the trace (one row per step) only when an output shows it (review 5, F1)
    let run = if paths.0.is_some() || paths.2.is_some() {
        land_with_trace(&inp, seed)
    } else {
        land(&inp, seed).map(|r| (r, Vec::new()))
    };
    let (r, trace) = run.map_err(|e| replay_run_error(a.inputs.as_deref(), e))?;
    let ok = r.result == elektrail_offshore::Outcome::Success;
    for line in summary(ok, r.first_failed.as_deref(), &r.margins).lines() {
        say!("{line}");
    }
    say!(
        "seed {seed}; release {}; window {}; capture {}; window held {:.3} s; v_sync {:.3} m/s",
        opt_s(r.release_time_s),
        opt_s(r.window_start_s),
        opt_s(r.capture_time_s),
        r.window_s,
        r.v_sync_m_s
    );
    say!(
        "stop x = {:.3} m of {:.3} m rail; peak accel UAV {:.2} m/s2, carriage {:.2} m/s2; hold-down {:.0} N; BLLS work {:.0} J{}",
        r.stop_x_m,
        r.rail_length_m,
        r.peak_uav_accel_m_s2,
        r.peak_carriage_accel_m_s2,
        r.hold_down_n,
        r.blls_acc_work_j,
        match r.wave_off_clearance_m {
            Some(c) if r.wave_off => format!(
                "; WAVE-OFF (climb-away clearance above the carriage/rail {c:.3} m{}; assumes the interface actuators frozen at the window's end, docs/offshore-landing.md)",
                if c < 0.0 { ": CONTACT" } else { "" }
            ),
            _ if r.wave_off => "; WAVE-OFF".to_string(),
            _ => String::new(),
        }
    );
    write_outputs(&paths, &r, &trace, plot)?;
    let v = result_verdict(ok, r.first_failed.as_deref());
    if a.outputs.json {
        let j = v.json(
            "land",
            json!({ "record": record_summary(&r), "warnings": warnings }),
        );
        output::emit_stdout("--json", &format!("{j:#}\n"))?;
    }
    Ok(v)
}

fn opt_s(t: Option<f64>) -> String {
    t.map_or("—".into(), |t| format!("t = {t:.3} s"))
}

fn record_summary(r: &LandingRecord) -> serde_json::Value {
    let mut v = serde_json::to_value(r).unwrap_or_default();
    if let Some(m) = v.as_object_mut() {
        m.remove("inputs");
    }
    v
}

fn plot(o: &OutputPath, r: &LandingRecord, trace: &[TraceRow]) -> Result<(), CliError> {
    // from 1 s before the release on (the approach is long and uneventful)
    let t0 = r.release_time_s.map_or(0.0, |t| t - 1.0);
    let rows: Vec<&TraceRow> = trace.iter().filter(|x| x.t_s >= t0).collect();
    let s = |name: &str, f: &dyn Fn(&TraceRow) -> f64| Series {
        name: name.into(),
        points: rows.iter().map(|x| (x.t_s, f(x))).collect(),
    };
    let mut ev = Vec::new();
    if let Some(t) = r.release_time_s {
        ev.push(Marker::vertical(t, "release"));
    }
    if let Some(t) = r.capture_time_s {
        ev.push(Marker::vertical(t, "capture"));
    }
    let panel = |title: &str, y: &str, series, extra: Vec<Marker>| Panel {
        title: title.into(),
        x_label: "t [s]".into(),
        y_label: y.into(),
        series,
        markers: ev.iter().cloned().chain(extra).collect(),
    };
    let tol = &r.inputs.tolerances;
    let margins = Panel {
        title: "margins (≥ 0 holds)".into(),
        x_label: "criterion".into(),
        y_label: "margin [-]".into(),
        series: r
            .margins
            .iter()
            .enumerate()
            .map(|(i, (k, m))| Series {
                name: format!("{k} {m:.2}"),
                points: vec![
                    (i as f64 - 0.35, m.max(-2.0)),
                    (i as f64 + 0.35, m.max(-2.0)),
                ],
            })
            .collect(),
        markers: vec![Marker::horizontal(0.0, "limit")],
    };
    let panels = vec![
        panel(
            "heights: aircraft and interface (frame A)",
            "z [m]",
            vec![
                s("aircraft z", &|x| x.uav_z_m),
                s("interface z", &|x| x.interface_z_m),
            ],
            vec![],
        ),
        panel(
            "along-track relative position",
            "dx [m]",
            vec![s("dx = x_uav − x_interface", &|x| x.dx_m)],
            vec![
                Marker::horizontal(tol.dx_m, "+tol"),
                Marker::horizontal(-tol.dx_m, "−tol"),
            ],
        ),
        panel(
            "along-track relative speed",
            "dvx [m/s]",
            vec![s("dvx", &|x| x.dvx_m_s)],
            vec![
                Marker::horizontal(tol.dvx_m_s, "+tol"),
                Marker::horizontal(-tol.dvx_m_s, "−tol"),
            ],
        ),
        margins,
    ];
    let window = r.window_start_s.map(|t| (t, t + r.inputs.params.t_sync));
    let title = format!(
        "ElektRail offshore landing, seed {}: {}{}",
        r.seed,
        match r.result {
            elektrail_offshore::Outcome::Success => "success".to_string(),
            elektrail_offshore::Outcome::Failed =>
                format!("failed ({})", r.first_failed.as_deref().unwrap_or("?")),
        },
        if window.is_some() {
            " — window shaded"
        } else {
            ""
        }
    );
    crate::plot::draw_shaded(o, &title, &panels, 2, window)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every option of `cmd` but `--inputs`, `--seed` and the outputs sets the
    /// scenario: it must be in the `--inputs` conflict list (a new scenario
    /// flag that is not would be silently ignored by a replay).
    fn every_scenario_option_conflicts_with_inputs(cmd: clap::Command) {
        let inputs = cmd
            .get_arguments()
            .find(|a| a.get_id() == "inputs")
            .expect("--inputs");
        let conflicts: Vec<String> = cmd
            .get_arguments()
            .filter(|a| {
                cmd.get_arg_conflicts_with(inputs)
                    .iter()
                    .any(|c| c.get_id() == a.get_id())
            })
            .map(|a| a.get_id().to_string())
            .collect();
        for a in cmd.get_arguments() {
            let id = a.get_id().as_str();
            if ["inputs", "seed", "out", "record", "plot", "json", "help"].contains(&id) {
                assert!(!conflicts.iter().any(|c| c == id), "{id} conflicts");
            } else {
                assert!(conflicts.iter().any(|c| c == id), "{id} not in conflicts");
            }
        }
    }

    #[test]
    fn scenario_options_conflict_with_inputs() {
        use clap::Args;
        let land = LandArgs::augment_args(clap::Command::new("land"));
        land.clone().debug_assert();
        every_scenario_option_conflicts_with_inputs(land);
        let launch = super::super::launch::LaunchArgs::augment_args(clap::Command::new("launch"));
        launch.clone().debug_assert();
        every_scenario_option_conflicts_with_inputs(launch);
    }
}

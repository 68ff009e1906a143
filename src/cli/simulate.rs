//! `elektrail simulate`: one paper phase's time series to CSV (and a plot).

use std::path::PathBuf;

use elektrail_model::phase::PaperPhase;
use elektrail_model::{simulate_phase, Tolerances};

use serde_json::json;

use crate::cli::verdict::{CliError, Exceedance, Verdict};
use crate::output::{self, OutputPath};
use crate::plot::{self, Panel, Series};
use crate::say;

/// The four phases of Table 1 with their own tables in §3.1.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum PhaseArg {
    LandingAcceleration,
    LandingDeceleration,
    TakeoffAcceleration,
    TakeoffDeceleration,
}

impl From<PhaseArg> for PaperPhase {
    fn from(p: PhaseArg) -> Self {
        match p {
            PhaseArg::LandingAcceleration => PaperPhase::LandingAcceleration,
            PhaseArg::LandingDeceleration => PaperPhase::LandingDeceleration,
            PhaseArg::TakeoffAcceleration => PaperPhase::TakeoffAcceleration,
            PhaseArg::TakeoffDeceleration => PaperPhase::TakeoffDeceleration,
        }
    }
}

#[derive(clap::Args, Debug)]
pub struct SimulateArgs {
    /// Phase to simulate.
    #[arg(long, value_enum)]
    pub phase: PhaseArg,
    /// CSV file (`-` = stdout) for the time series (t, x, v, a, x_bl, cord strain, cord force, each force term; SI units in the header).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Parameter overrides (TOML); defaults are the paper's Tables 4–7.
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Plot acceleration over distance and time to FILE.svg or FILE.png.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Relative and absolute integration tolerance, in (0, 1e-3].
    #[arg(long, default_value = "1e-10", allow_negative_numbers = true)]
    pub tol: f64,
    /// Largest integration step = largest sample spacing [s], in (0, 0.1].
    #[arg(long, default_value_t = 1e-3, allow_negative_numbers = true)]
    pub max_step: f64,
    /// Print the machine-readable summary (JSON) on stdout; the report goes to stderr.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &SimulateArgs) -> Result<Verdict, CliError> {
    let out = OutputPath::parse_opt("--out", args.out.as_deref(), output::CSV)?;
    let plot_out = OutputPath::parse_opt("--plot", args.plot.as_deref(), output::PLOT)?;
    if args.json {
        output::claim_stdout("--json")?;
    }
    if !(args.tol > 0.0 && args.tol <= 1e-3) {
        return Err(CliError::usage(format!(
            "--tol {:e}: allowed range (0, 1e-3]",
            args.tol
        )));
    }
    if !(args.max_step > 0.0 && args.max_step <= 0.1) {
        return Err(CliError::usage(format!(
            "--max-step {}: allowed range (0, 0.1] s",
            elektrail_model::number::Shown(args.max_step)
        )));
    }
    let p = super::load_params(args.params.as_deref())?;
    let tol = Tolerances {
        rtol: args.tol,
        atol: args.tol,
        h_max: args.max_step,
        ..Tolerances::default()
    };
    let phase: PaperPhase = args.phase.into();
    let r = simulate_phase(&p, phase, tol).map_err(|e| CliError::failed(e.to_string()))?;
    let exceed = Exceedance::find(
        r.samples.iter().map(|s| (s.t, s.x, s.a)),
        r.limit.limit_m_s2,
    );
    let verdict = match (&exceed, r.limit.exceeded) {
        (Some(e), _) => Verdict::fail(format!(
            "{}: limit EXCEEDED: {}",
            phase.key(),
            e.describe(p.g)
        )),
        (None, true) => Verdict::fail(format!(
            "{}: limit EXCEEDED between samples: peak |a| {:.2} m/s2 vs limit {:.2} m/s2",
            phase.key(),
            r.limit.peak_abs_m_s2,
            r.limit.limit_m_s2
        )),
        (None, false) => Verdict::pass(format!(
            "{}: within the {:.0} g limit (peak |a| {:.2} of {:.2} m/s2)",
            phase.key(),
            r.limit.limit_m_s2 / p.g,
            r.limit.peak_abs_m_s2,
            r.limit.limit_m_s2
        )),
    };
    say!(
        "{}: Δx = {:.4} m, Δv = {:.4} m/s, peak a = {:.3} m/s2, Δt = {:.4} s, e {:.4} -> {:.4}, work-energy residual {:.1e}",
        phase.key(),
        r.distance_m,
        r.delta_v_m_s,
        r.peak_accel_m_s2,
        r.duration_s,
        r.cord_strain_start,
        r.cord_strain_end,
        r.work.relative_residual
    );
    for e in &r.events {
        say!(
            "  event {:?} at t = {:.9} s, x = {:.6} m, v = {:.6} m/s",
            e.event,
            e.t,
            e.x,
            e.v
        );
    }
    say!("verdict: {}", verdict.text);
    if let Some(out) = &out {
        let rows: Vec<_> = r
            .samples
            .iter()
            .map(|s| {
                let seg = if s.x_bl.is_nan() {
                    "motor_only"
                } else {
                    "blls"
                };
                (seg.to_string(), *s)
            })
            .collect();
        output::write_samples_csv(out, &rows)?;
        say!("wrote {} ({} rows)", out.display(), rows.len());
    }
    if let Some(path) = &plot_out {
        let (x0, t0) = (r.samples[0].x, r.samples[0].t);
        let by = |f: &dyn Fn(&elektrail_model::segment::Sample) -> f64| Series {
            name: phase.key().replace('_', " "),
            points: r.samples.iter().map(|s| (f(s), s.a)).collect(),
        };
        let lim = r.limit.limit_m_s2;
        let limit_lines = || {
            let g = format!("{:.0} g limit", lim / p.g);
            vec![
                plot::Marker::horizontal(lim, &format!("+{g}")),
                plot::Marker::horizontal(-lim, &format!("−{g}")),
            ]
        };
        let panels = vec![
            Panel {
                title: "acceleration over distance".into(),
                x_label: "distance [m]".into(),
                y_label: "a [m/s²]".into(),
                series: vec![by(&|s| s.x - x0)],
                markers: limit_lines(),
            },
            Panel {
                title: "acceleration over time".into(),
                x_label: "time [s]".into(),
                y_label: "a [m/s²]".into(),
                series: vec![by(&|s| s.t - t0)],
                markers: limit_lines(),
            },
        ];
        plot::draw(
            path,
            &format!(
                "ElektRail {}{}: {}",
                phase.key().replace('_', " "),
                match &args.params {
                    Some(f) => format!(" (--params {})", f.display()),
                    None => " (paper parameters)".to_string(),
                },
                if verdict.ok {
                    "within limits"
                } else {
                    "limit EXCEEDED"
                }
            ),
            &panels,
            2,
        )?;
        say!("wrote {}", path.display());
    }
    if args.json {
        let j = verdict.json(
            "simulate",
            json!({
                "phase": phase.key(),
                "distance_m": r.distance_m,
                "delta_v_m_s": r.delta_v_m_s,
                "peak_accel_m_s2": r.peak_accel_m_s2,
                "duration_s": r.duration_s,
                "cord_strain_start": r.cord_strain_start,
                "cord_strain_end": r.cord_strain_end,
                "limit_m_s2": r.limit.limit_m_s2,
                "limit_exceeded": r.limit.exceeded,
                "exceedance": exceed.map(|e| json!({
                    "peak_abs_m_s2": e.peak_abs, "t_peak_s": e.t_peak, "x_peak_m": e.x_peak,
                    "over_by_m_s2": e.over_by(), "t_first_s": e.t_first, "time_above_s": e.time_above})),
                "work_energy_relative_residual": r.work.relative_residual,
                "events": r.events.iter().map(|e| json!({"event": format!("{:?}", e.event), "t_s": e.t, "x_m": e.x, "v_m_s": e.v})).collect::<Vec<_>>(),
                "out": out.as_ref().map(|o| o.display().to_string()),
            }),
        );
        output::emit_stdout("--json", &format!("{j:#}\n"))?;
    }
    Ok(verdict)
}

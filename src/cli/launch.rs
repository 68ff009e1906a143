//! `elektrail launch`: one take-off on the (moving) deck
//! (`elektrail_offshore::launch`): parse, call the library, print, write.
//! Same conventions as `elektrail land`.

use std::path::PathBuf;

use elektrail_offshore::{launch, launch_with_trace, LaunchInputs, LaunchRecord, TraceRow};
use serde_json::json;

use super::land::{
    replay_inputs, replay_run_error, result_verdict, scenario_args, summary, write_outputs,
    RecordOutputs, WindArgs,
};
use super::sea::SeaArgs;
use super::verdict::{CliError, Verdict};
use crate::output::{self, OutputPath};
use crate::plot::{Marker, Panel, Series};
use crate::say;

/// `launch`'s own scenario options.
const LAUNCH_ARGS: [&str; 5] = ["params", "x_br_i", "rail_length", "t_sea_start", "climb"];

#[derive(clap::Args, Debug)]
pub struct LaunchArgs {
    /// Replay a take-off: a record JSON as `--record` writes it (its `seed`
    /// and `inputs`) or a bare inputs object with `--seed` (`-` = stdin), as
    /// `elektrail land --inputs`. Not with the scenario options.
    #[arg(long, value_name = "FILE", conflicts_with_all = scenario_args(&LAUNCH_ARGS))]
    pub inputs: Option<PathBuf>,
    /// Parameter overrides (TOML); defaults are the paper's Tables 4–7 (`elektrail params`).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Rail position of the waiting deceleration trolley x_br,i [m] [default: the model's fixed-ground rail].
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    pub x_br_i: Option<f64>,
    /// Rail length [m] [default: this model's fixed-ground system length, eq. 30].
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    pub rail_length: Option<f64>,
    /// Sea-state time of the BLLS release [s], >= 0 [default: 0].
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub t_sea_start: Option<f64>,
    /// How long the climb is followed for the clearances [s] [default: 5].
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub climb: Option<f64>,
    #[command(flatten)]
    pub wind: WindArgs,
    #[command(flatten)]
    pub sea: SeaArgs,
    #[command(flatten)]
    pub outputs: RecordOutputs,
}

/// The take-off inputs from the arguments.
pub fn inputs(a: &LaunchArgs) -> Result<(LaunchInputs, u64, Vec<String>), CliError> {
    let mut i = LaunchInputs {
        params: super::load_params(a.params.as_deref())?,
        wind: a.wind.config()?,
        x_br_i: a.x_br_i,
        rail_length_m: a.rail_length,
        ..LaunchInputs::default()
    };
    if let Some(t) = a.t_sea_start {
        i.t_sea_start_s = t;
    }
    if let Some(c) = a.climb {
        i.climb_s = c;
    }
    let seed = a.sea.seed.unwrap_or(super::sea::DEFAULT_SEED);
    let sea_seed = elektrail_offshore::Seeds::split(seed).sea;
    let (sea, warnings) = a.sea.checked_config(sea_seed)?.unzip();
    i.sea = sea;
    i.validate().map_err(|e| CliError::usage(e.to_string()))?;
    Ok((i, seed, warnings.unwrap_or_default()))
}

pub fn run(a: &LaunchArgs) -> Result<Verdict, CliError> {
    let paths = a.outputs.paths()?;
    let (inp, seed, warnings) = match &a.inputs {
        Some(f) => replay_inputs::<LaunchInputs>(f, a.sea.seed, |i| i.sea.as_mut())?,
        None => inputs(a)?,
    };
    // the trace (one row per step) only when an output shows it (review 5, F1)
    let run = if paths.0.is_some() || paths.2.is_some() {
        launch_with_trace(&inp, seed)
    } else {
        launch(&inp, seed).map(|r| (r, Vec::new()))
    };
    let (r, trace) = run.map_err(|e| replay_run_error(a.inputs.as_deref(), e))?;
    let ok = r.result == elektrail_offshore::Outcome::Success;
    for line in summary(ok, r.first_failed.as_deref(), &r.margins).lines() {
        say!("{line}");
    }
    say!(
        "seed {seed}; release {}; airspeed {:.2} m/s, ground speed {:.2} m/s; deck pitch {:.4} rad, rate {:.4} rad/s; flight path {:.4} rad",
        r.release_time_s.map_or("—".into(), |t| format!("t = {t:.3} s")),
        r.release_airspeed_m_s,
        r.release_ground_speed_m_s,
        r.deck_pitch_at_release_rad,
        r.deck_pitch_rate_at_release_rad_s,
        r.flight_path_angle_rad
    );
    say!(
        "clearance: deck end {:.2} m, sea {:.2} m; stop x = {:.3} m of {:.3} m rail; peak accel UAV {:.2} m/s2, carriage {:.2} m/s2",
        r.min_clearance_deck_end_m,
        r.min_clearance_sea_m,
        r.stop_x_m,
        r.rail_length_m,
        r.peak_uav_accel_m_s2,
        r.peak_carriage_accel_m_s2
    );
    write_outputs(&paths, &r, &trace, plot)?;
    let v = result_verdict(ok, r.first_failed.as_deref());
    if a.outputs.json {
        let mut rec = serde_json::to_value(&r).unwrap_or_default();
        if let Some(m) = rec.as_object_mut() {
            m.remove("inputs");
        }
        let j = v.json("launch", json!({ "record": rec, "warnings": warnings }));
        output::emit_stdout("--json", &format!("{j:#}\n"))?;
    }
    Ok(v)
}

fn plot(o: &OutputPath, r: &LaunchRecord, trace: &[TraceRow]) -> Result<(), CliError> {
    let s = |name: &str, f: &dyn Fn(&TraceRow) -> f64| Series {
        name: name.into(),
        points: trace.iter().map(|x| (x.t_s, f(x))).collect(),
    };
    let ev: Vec<Marker> = r
        .release_time_s
        .map(|t| Marker::vertical(t, "release"))
        .into_iter()
        .collect();
    let panel = |title: &str, y: &str, series| Panel {
        title: title.into(),
        x_label: "t [s]".into(),
        y_label: y.into(),
        series,
        markers: ev.clone(),
    };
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
                    (i as f64 - 0.35, m.clamp(-2.0, 5.0)),
                    (i as f64 + 0.35, m.clamp(-2.0, 5.0)),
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
        ),
        panel(
            "carriage speed (rail-relative)",
            "v [m/s]",
            vec![s("carriage v", &|x| x.carriage_v_m_s)],
        ),
        panel(
            "deck pitch at the carriage",
            "pitch [rad]",
            vec![s("deck pitch", &|x| x.deck_pitch_rad)],
        ),
        margins,
    ];
    let title = format!(
        "ElektRail offshore take-off, seed {}: {}",
        r.seed,
        match r.result {
            elektrail_offshore::Outcome::Success => "success".to_string(),
            elektrail_offshore::Outcome::Failed =>
                format!("failed ({})", r.first_failed.as_deref().unwrap_or("?")),
        }
    );
    crate::plot::draw(o, &title, &panels, 2)
}

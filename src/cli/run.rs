//! `elektrail run`: one whole landing or take-off on the rail (the FMU's
//! physics, `elektrail_model::run::Run`), on fixed ground or on a deck moved
//! by a sea state (`wave-motion`), coupled by zero-order hold at `--dt`
//! (the coupling is library code: [`elektrail_offshore::rail::couple`]).

use std::io::Write as _;
use std::path::PathBuf;

use elektrail_model::number::Shown;
use elektrail_model::run::{default_x_br_i, Operation, Run, RunConfig, RunPhase};
use elektrail_model::{Parameters, Tolerances};
use serde_json::json;

use super::sea::{Sea, SeaArgs};
use super::verdict::{CliError, Verdict};
use crate::output::{self, OutputPath};
use crate::plot::{Marker, Panel, Series};
use crate::say;

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum OperationArg {
    Landing,
    Takeoff,
}

/// Largest allowed --t-max [s].
pub const T_MAX_LIMIT: f64 = 600.0;

#[derive(clap::Args, Debug)]
pub struct RunArgs {
    /// Operation on the rail.
    #[arg(long, value_enum, default_value = "landing")]
    pub operation: OperationArg,
    /// Parameter overrides (TOML); defaults are the paper's Tables 4–7 (`elektrail params` lists them).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Rail position of the waiting deceleration trolley x_br,i [m], > x_start
    /// [default: the shortest rail both operations fit on fixed ground: 17.63 m with the paper's parameters].
    #[arg(long, allow_negative_numbers = true, value_name = "M")]
    pub x_br_i: Option<f64>,
    /// Coupling (output) interval [s], in [1e-4, 0.1].
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    pub dt: f64,
    /// Cap on the simulated time [s], in (0, 600]: a run not at rest by then is "not finished" (exit 1).
    #[arg(long, default_value_t = 120.0, allow_negative_numbers = true)]
    pub t_max: f64,
    /// Sea-state time at which the BLLS is released [s], >= 0 (which waves the operation meets).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub t_release: f64,
    /// Headwind along the rail [m/s], in [−50, 50]; negative = tailwind (e.g. --headwind -30).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub headwind: f64,
    #[command(flatten)]
    pub sea: SeaArgs,
    /// CSV time series (`-` = stdout): t_s, x_m, v_m_s, a_m_s2, cord_force_n, phase, phase_name, uav_attached, deck inputs.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Plot x, v, a and the deck inputs to FILE.svg or FILE.png.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Print the machine-readable summary (JSON) on stdout; the report goes to stderr.
    #[arg(long)]
    pub json: bool,
}

/// Snake-case name of a run phase code (the CSV `phase_name` column; FMU output `phase`).
pub fn phase_name(code: i32) -> &'static str {
    match code {
        1 => "blls_acceleration",
        2 => "motor_acceleration",
        3 => "synchronisation",
        4 => "cruise",
        5 => "blls_deceleration",
        6 => "stopped",
        7 => "failed",
        _ => "unknown",
    }
}

pub use elektrail_offshore::rail::{Coupled, Row, StepExceedance};

/// The coupling (library: [`elektrail_offshore::rail::couple`]): `run`
/// driven by the deck (zero-order hold of its rail kinematics at
/// `t_release + t`) and the headwind, every `dt` up to `t_max`. Each row goes
/// to `on_row` as it is computed.
pub fn couple(
    run: Run,
    deck: Option<&Sea>,
    t_release: f64,
    headwind: f64,
    dt: f64,
    t_max: f64,
    on_row: impl FnMut(&Row) -> Result<(), CliError>,
) -> Result<Coupled, CliError> {
    elektrail_offshore::rail::couple(
        run,
        deck.map(|s| &s.motion),
        t_release,
        headwind,
        dt,
        t_max,
        on_row,
        CliError::failed,
    )
}

/// The verdict of a coupled run: which limit, when, by how much.
pub fn verdict(c: &Coupled, p: &Parameters, x_br_i: f64, t_max: f64) -> Verdict {
    let r = &c.run;
    let op = r.cfg.operation;
    let name = match op {
        Operation::Landing => "landing",
        Operation::Takeoff => "take-off",
    };
    let mut fail = Vec::new();
    if !c.finished {
        fail.push(format!(
            "not finished: still in {} at the t_max = {t_max} s cap (x = {:.3} m, v = {:.3} m/s; raise --t-max or check the parameters)",
            phase_name(r.phase as i32),
            r.y[0],
            r.y[1]
        ));
    }
    if r.phase == RunPhase::Failed {
        fail.push(match &r.failure {
            Some(f) => format!("FAILED: {f}"),
            None => format!("FAILED at t = {:.3} s, x = {:.3} m", r.t, r.y[0]),
        });
    }
    let switched = |ph: RunPhase| r.switches.iter().find(|(_, q)| *q == ph).map(|(t, _)| *t);
    match op {
        Operation::Landing if !r.uav_attached => {
            let why = match switched(RunPhase::Synchronisation) {
                None => match switched(RunPhase::BllsDeceleration) {
                    Some(t) => format!(
                        "synchronisation never started: the carriage met the deceleration trolley at x_br,i = {x_br_i:.3} m at t = {t:.3} s, before reaching v_sync = {} m/s",
                        p.v_sync
                    ),
                    None => "synchronisation never started".to_string(),
                },
                Some(t) => format!("synchronisation started at t = {t:.3} s but the window did not end in a capture"),
            };
            fail.push(format!("NOT CAPTURED: {why}"));
        }
        Operation::Takeoff if r.takeoff_overrun || r.uav_attached => {
            fail.push(format!(
                "NOT LIFTED OFF: the UAV was still on when the carriage met the deceleration trolley at x_br,i = {x_br_i:.3} m (rail too short for v_sync = {} m/s)",
                p.v_sync
            ));
        }
        _ => {}
    }
    if r.limits_exceeded {
        let mut s = String::from("acceleration limit EXCEEDED");
        if let Some(w) = c.worst_exceed {
            s += &format!(
                ": peak |a| {:.2} m/s2 ({:.2} g) in t ∈ [{:.3}, {:.3}] s ({}), over the {:.0} g limit {:.2} m/s2 by {:.2} m/s2 ({:.1} %)",
                w.peak,
                w.peak / p.g,
                w.t0,
                w.t1,
                phase_name(w.phase as i32),
                w.limit / p.g,
                w.limit,
                w.peak - w.limit,
                100.0 * (w.peak - w.limit) / w.limit
            );
        }
        if let Some(f) = c.first_exceed {
            s += &format!(
                "; first exceeded in t ∈ [{:.3}, {:.3}] s ({}), in {} step(s) of {:.4} s",
                f.t0,
                f.t1,
                phase_name(f.phase as i32),
                c.steps_exceeded,
                f.t1 - f.t0
            );
        }
        fail.push(s);
    }
    if fail.is_empty() {
        let what = match op {
            Operation::Landing => {
                let cut = switched(RunPhase::Synchronisation)
                    .zip(switched(RunPhase::BllsDeceleration))
                    .filter(|(ts, td)| td - ts < p.t_sync * (1.0 - 1e-9));
                match cut {
                    Some((ts, td)) => format!(
                        "captured on trolley impact at t = {td:.3} s (synchronisation window cut short: {:.3} of {} s)",
                        td - ts,
                        p.t_sync
                    ),
                    None => format!(
                        "captured at t = {:.3} s",
                        switched(RunPhase::Cruise).unwrap_or(r.t)
                    ),
                }
            }
            Operation::Takeoff => format!(
                "lifted off at t = {:.3} s",
                switched(RunPhase::Cruise).unwrap_or(r.t)
            ),
        };
        Verdict::pass(format!(
            "{name}: {what}; stopped at t = {:.3} s, x = {:.3} m; within limits (peak |a| {:.2} m/s2)",
            r.t, r.y[0], r.peak_abs_accel
        ))
    } else {
        Verdict::fail(format!("{name}: {}", fail.join("; ")))
    }
}

const HEADER: &str = "t_s,x_m,v_m_s,a_m_s2,cord_force_n,phase,phase_name,uav_attached,\
deck_pitch_rad,deck_accel_along_m_s2,deck_accel_normal_m_s2";

pub fn run(a: &RunArgs) -> Result<Verdict, CliError> {
    let out = OutputPath::parse_opt("--out", a.out.as_deref(), output::CSV)?;
    let plot_out = OutputPath::parse_opt("--plot", a.plot.as_deref(), output::PLOT)?;
    if a.json {
        output::claim_stdout("--json")?;
    }
    if !(1e-4..=0.1).contains(&a.dt) {
        return Err(CliError::usage(format!(
            "--dt {}: allowed range [1e-4, 0.1] s",
            Shown(a.dt)
        )));
    }
    if !(a.t_max > 0.0 && a.t_max <= T_MAX_LIMIT) {
        return Err(CliError::usage(format!(
            "--t-max {}: allowed range (0, {T_MAX_LIMIT}] s",
            Shown(a.t_max)
        )));
    }
    if !a.headwind.is_finite() || a.headwind.abs() > 50.0 {
        return Err(CliError::usage(format!(
            "--headwind {}: allowed range [-50, 50] m/s (negative = tailwind)",
            Shown(a.headwind)
        )));
    }
    if !(a.t_release.is_finite() && a.t_release >= 0.0) {
        return Err(CliError::usage(format!(
            "--t-release {}: allowed >= 0 s",
            Shown(a.t_release)
        )));
    }
    let sea = a.sea.build()?;
    let p = super::load_params(a.params.as_deref())?;
    let operation = match a.operation {
        OperationArg::Landing => Operation::Landing,
        OperationArg::Takeoff => Operation::Takeoff,
    };
    let x_br_i = match a.x_br_i {
        Some(x) => x,
        None => default_x_br_i(&p).map_err(|e| CliError::usage(e.to_string()))?,
    };
    let cfg = RunConfig {
        params: p.clone(),
        operation,
        x_br_i,
        tol: Tolerances::default(),
    };
    let r =
        Run::new(cfg).map_err(|e| CliError::usage(format!("--x-br-i {}: {e}", Shown(x_br_i))))?;
    let mut csv = match &out {
        Some(o) => {
            let mut w = o.streaming()?;
            writeln!(w, "{HEADER}").map_err(|e| o.io_error(e))?;
            Some((o, w))
        }
        None => None,
    };
    let keep = plot_out.is_some();
    let mut kept: Vec<Row> = Vec::new();
    let c = couple(
        r,
        sea.as_ref(),
        a.t_release,
        a.headwind,
        a.dt,
        a.t_max,
        |row| {
            if let Some((o, w)) = csv.as_mut() {
                let (q, e) = (&row.out, &row.env);
                writeln!(
                    w,
                    "{},{},{},{},{},{},{},{},{},{},{}",
                    row.t,
                    q.x,
                    q.v,
                    q.a,
                    q.f_e,
                    q.phase,
                    phase_name(q.phase),
                    q.uav_attached as u8,
                    e.pitch,
                    e.accel_along,
                    e.accel_normal
                )
                .map_err(|e| o.io_error(e))?;
            }
            if keep {
                kept.push(*row);
            }
            Ok(())
        },
    )?;
    let v = verdict(&c, &p, x_br_i, a.t_max);
    let r = &c.run;
    if let Some(s) = &sea {
        say!("deck: {}", s.label());
    }
    say!(
        "deceleration trolley at x_br,i = {x_br_i:.3} m ({})",
        if a.x_br_i.is_some() {
            "--x-br-i"
        } else {
            "default: the shortest rail both operations fit on fixed ground with these parameters"
        }
    );
    for (t, ph) in &r.switches {
        say!("  t = {t:8.4} s  -> {}", phase_name(*ph as i32));
    }
    if sea.is_some() {
        say!(
            "  deck: max |pitch| {:.2e} rad, max |accel_along| {:.2e} m/s2, max |accel_normal| {:.2e} m/s2",
            c.deck_max[0],
            c.deck_max[1],
            c.deck_max[2]
        );
    }
    say!("verdict: {}", v.text);
    if let Some((o, w)) = csv {
        w.commit()?;
        say!("wrote {} ({} rows)", o.display(), c.rows);
    }
    if let Some(path) = &plot_out {
        plot(path, &kept, &p, x_br_i, operation, sea.as_ref(), a)?;
        say!("wrote {}", path.display());
    }
    if a.json {
        let j = v.json(
            "run",
            json!({
                "operation": match operation { Operation::Landing => "landing", Operation::Takeoff => "takeoff" },
                "captured": (operation == Operation::Landing).then_some(r.uav_attached),
                "lifted_off": (operation == Operation::Takeoff).then_some(!r.uav_attached && !r.takeoff_overrun),
                "finished": c.finished,
                "final_phase": phase_name(r.phase as i32),
                "t_end_s": r.t,
                "x_end_m": r.y[0],
                "x_br_i_m": x_br_i,
                "peak_abs_accel_m_s2": r.peak_abs_accel,
                "limits_exceeded": r.limits_exceeded,
                "t_max_s": a.t_max,
                "headwind_m_s": a.headwind,
                "switches": r.switches.iter().map(|(t, ph)| json!({"t_s": t, "phase": phase_name(*ph as i32)})).collect::<Vec<_>>(),
                "sea": sea.as_ref().map(|s| s.json()),
                "deck_max": sea.as_ref().map(|_| json!({"pitch_rad": c.deck_max[0], "accel_along_m_s2": c.deck_max[1], "accel_normal_m_s2": c.deck_max[2]})),
                "out": out.as_ref().map(|o| o.display().to_string()),
            }),
        );
        output::emit_stdout("--json", &format!("{j:#}\n"))?;
    }
    Ok(v)
}

fn plot(
    path: &OutputPath,
    rows: &[Row],
    p: &Parameters,
    x_br_i: f64,
    op: Operation,
    sea: Option<&Sea>,
    a: &RunArgs,
) -> Result<(), CliError> {
    let s = |name: &str, f: &dyn Fn(&Row) -> f64| Series {
        name: name.into(),
        points: rows.iter().map(|r| (r.t, f(r))).collect(),
    };
    // phase switches as vertical markers on every panel
    let mut markers = Vec::new();
    for w in rows.windows(2) {
        if w[1].out.phase != w[0].out.phase {
            markers.push(Marker::vertical(w[1].t, phase_name(w[1].out.phase)));
        }
        if w[1].out.uav_attached != w[0].out.uav_attached {
            markers.push(Marker::vertical(
                w[1].t,
                if w[1].out.uav_attached {
                    "capture"
                } else {
                    "lift-off"
                },
            ));
        }
    }
    let panel = |title: &str, y: &str, series, extra: Vec<Marker>| Panel {
        title: title.into(),
        x_label: "t [s]".into(),
        y_label: y.into(),
        series,
        markers: markers.iter().cloned().chain(extra).collect(),
    };
    let g5 = p.a_max_uav;
    let g10 = p.a_max_carriage;
    let mut panels = vec![
        panel(
            "carriage position",
            "x [m]",
            vec![s("carriage.x", &|r| r.out.x)],
            vec![Marker::horizontal(x_br_i, "trolley x_br,i")],
        ),
        panel(
            "carriage speed",
            "v [m/s]",
            vec![s("carriage.v", &|r| r.out.v)],
            vec![Marker::horizontal(p.v_sync, "v_sync")],
        ),
        panel(
            "carriage acceleration",
            "a [m/s²]",
            vec![s("carriage.a", &|r| r.out.a)],
            vec![
                Marker::horizontal(g5, "+5 g (UAV)"),
                Marker::horizontal(-g5, "−5 g (UAV)"),
                Marker::horizontal(g10, "+10 g"),
                Marker::horizontal(-g10, "−10 g"),
            ],
        ),
    ];
    if sea.is_some() {
        panels.push(panel(
            "deck pitch at the rail",
            "pitch [rad]",
            vec![s("deck.pitch", &|r| r.env.pitch)],
            vec![],
        ));
        panels.push(panel(
            "deck accelerations (rail axes, gravity excluded)",
            "a [m/s²]",
            vec![
                s("deck.accel_along", &|r| r.env.accel_along),
                s("deck.accel_normal", &|r| r.env.accel_normal),
            ],
            vec![],
        ));
    }
    let op_name = match op {
        Operation::Landing => "landing",
        Operation::Takeoff => "take-off",
    };
    let title = match sea {
        Some(s) => format!(
            "ElektRail {op_name}: {}, release at t = {} s, headwind {} m/s",
            s.label(),
            a.t_release,
            a.headwind
        ),
        None => format!(
            "ElektRail {op_name}: fixed ground, headwind {} m/s",
            a.headwind
        ),
    };
    crate::plot::draw(path, &title, &panels, 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phase_names_match_the_model_codes() {
        for (ph, n) in [
            (RunPhase::BllsAcceleration, "blls_acceleration"),
            (RunPhase::MotorAcceleration, "motor_acceleration"),
            (RunPhase::Synchronisation, "synchronisation"),
            (RunPhase::Cruise, "cruise"),
            (RunPhase::BllsDeceleration, "blls_deceleration"),
            (RunPhase::Stopped, "stopped"),
            (RunPhase::Failed, "failed"),
        ] {
            assert_eq!(phase_name(ph as i32), n);
            assert_eq!(serde_json::to_value(ph).unwrap(), n, "serde name agrees");
        }
    }
}

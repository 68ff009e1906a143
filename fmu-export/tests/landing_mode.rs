//! ElektRail.fmu's landing mode (`operation = 3`) coupled with UavApproach.fmu
//! through the `fmi` crate (rust-fmi; Jacobi coupling, zero-order hold, as
//! tests/ssp_coupled.rs), compared with `elektrail_offshore::land` for the
//! same seeds (issue 10, items 1, 2 and 5).
//!
//! The platform's 6-DOF motion comes from an in-process
//! `wave_motion::PlatformMotion` on the sea of `land --seed S` (phases from
//! `Seeds::split(S).sea`, the library call land makes), passed as
//! ElektRail's `platform.*` inputs: the values PlatformMotion.fmu's
//! `platform.*` outputs carry with `sea.landing_seed = S` (written by
//! another engineer the same session; wiring that FMU in here is the SSP's
//! next step, not done).
//!
//! Tolerance: `coupling_tolerance` (docs/fmi-layer.md, "Coupling
//! tolerance"), derived from the communication step and the run's own
//! largest changes over one step.
mod common;
mod coupling_tolerance;

use coupling_tolerance::{
    deck_node_error, derived_tolerance, exact_deck, margins_of, sum, worst_ratio, Changes, SERIES,
};

use elektrail_aircraft::AircraftState;
use elektrail_fmu::models::elektrail::vr;
use elektrail_fmu::models::elektrail_landing::{
    first_failed_code, LandingFmuInputs, LandingMode, LandingOut, LandingParams, MARGIN_KEYS,
};
use elektrail_fmu::models::{self, ModelEntry};
use elektrail_fmu::variables::VarType;
use elektrail_offshore::criteria::margin;
use elektrail_offshore::{
    land, land_with_trace, LandingInputs, LandingRecord, Outcome, Seeds, TraceRow,
};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiInstance;
use wave_motion::{PlatformMotion, PlatformMotionConfig, PlatformPreset};

struct Fmu {
    entry: ModelEntry,
    inst: InstanceCS,
}

impl Fmu {
    fn new(name: &'static str) -> Self {
        let entry = models::find(name).unwrap();
        let path = common::model_fmu(name);
        let import: &'static Fmi2Import =
            Box::leak(Box::new(fmi::import::from_path(&path).unwrap()));
        let inst = import.instantiate_cs(name, false, false).unwrap();
        Self { entry, inst }
    }
    fn vr(&self, n: &str) -> (u32, VarType) {
        let v = self
            .entry
            .variables
            .iter()
            .find(|v| v.name == n)
            .unwrap_or_else(|| panic!("no variable {n}"));
        (v.value_reference, v.ty)
    }
    fn get(&mut self, n: &str) -> f64 {
        let (vr, ty) = self.vr(n);
        match ty {
            VarType::Real => {
                let mut x = [0.0];
                self.inst.get_real(&[vr], &mut x).unwrap();
                x[0]
            }
            VarType::Integer => {
                let mut x = [0];
                self.inst.get_integer(&[vr], &mut x).unwrap();
                x[0] as f64
            }
            _ => {
                let mut x = [0];
                self.inst.get_boolean(&[vr], &mut x).unwrap();
                x[0] as f64
            }
        }
    }
    /// A Real by value reference.
    fn get_vr(&mut self, vr: u32) -> f64 {
        let mut x = [0.0];
        self.inst.get_real(&[vr], &mut x).unwrap();
        x[0]
    }
    fn set(&mut self, n: &str, x: f64) {
        let (vr, ty) = self.vr(n);
        match ty {
            VarType::Real => self.inst.set_real(&[vr], &[x]).unwrap(),
            VarType::Integer => self.inst.set_integer(&[vr], &[x as i32]).unwrap(),
            _ => self.inst.set_boolean(&[vr], &[(x != 0.0) as i32]).unwrap(),
        };
    }
    fn init(&mut self) {
        FmiInstance::enter_initialization_mode(&mut self.inst, None, 0.0, None).unwrap();
        FmiInstance::exit_initialization_mode(&mut self.inst).unwrap();
    }
}

/// The coupled landing's outputs at the end, and the changes the tolerance
/// is derived from.
#[derive(Debug)]
struct Coupled {
    h: f64,
    result: i32,
    first_failed: i32,
    margins: [f64; 12],
    stop_x: f64,
    capture_time: f64,
    wave_off: bool,
    changes: Changes,
    /// The FMU side's judged quantities (dx, dvx, sink rate, dz; a
    /// `TraceRow`) at the probe instant `run_coupled` was given (land's
    /// capture on the exact deck), from [`FmuTwin`]; `None` without a probe
    /// or when the run ended before it.
    probe: Option<TraceRow>,
}

/// ElektRail.fmu's landing mode in-process, fed at every communication
/// point with the inputs the FMU holds (read back from the FMU by value
/// reference, so whatever the master set): the same controller
/// (`LandingMode`, the FMU's own state replay path), asserted to end with
/// the FMU's outputs bit for bit. Its controller is what the FMU's is at
/// every communication point, so a copy advanced over part of a
/// communication step with the same held inputs is the FMU inside that
/// step (`LandingController::advance_held` takes the landing's grid steps
/// up to the step's end; a probe instant on the grid ends one of them), and
/// its trace row there is what the FMU judged at that instant.
struct FmuTwin {
    mode: LandingMode,
}

impl FmuTwin {
    fn new(er: &mut Fmu, rtol: f64) -> Self {
        let mut mode = LandingMode {
            params: LandingParams {
                w20_m_s: er.get("wind.w20"),
                from_rad: er.get("wind.from"),
                origin_height_m: er.get("wind.origin_height"),
                rail: [
                    er.get("rail.x"),
                    er.get("rail.y"),
                    er.get("rail.z"),
                    er.get("rail.heading"),
                ],
            },
            ..LandingMode::default()
        };
        // ElektRail's parameters at their start values (eom_form 1)
        let p = elektrail_model::Parameters {
            eom_form: elektrail_model::EomForm::Consistent,
            ..Default::default()
        };
        mode.start(&p, None, rtol).unwrap();
        Self { mode }
    }
    /// The FMU's inputs now (what its next doStep holds) and its headwind.
    fn read_inputs(er: &mut Fmu) -> (LandingFmuInputs, f64) {
        let mut u = LandingFmuInputs::default();
        for (i, x) in u.uav.iter_mut().enumerate() {
            *x = er.get_vr(vr::UAV_X + i as u32);
        }
        for (i, x) in u.nav.iter_mut().enumerate() {
            *x = er.get_vr(vr::NAV_X + i as u32);
        }
        for (i, x) in u.platform.iter_mut().enumerate() {
            *x = er.get_vr(vr::PLATFORM + i as u32);
        }
        u.nav_valid = er.get("nav.valid") != 0.0;
        (u, er.get("wind.headwind"))
    }
    /// The judged row at `t_probe` in (t, t + h], the FMU's inputs `u` held
    /// from t (the step about to be taken), on a copy of the controller.
    fn probe(&self, u: &LandingFmuInputs, headwind: f64, t: f64, t_probe: f64) -> Option<TraceRow> {
        let mut c = self.mode.ctl.clone().expect("started");
        let held = u.held(headwind, 0.0);
        c.0.advance_held(t_probe - t, &held, &self.mode.params.wind())
            .ok()?;
        if (c.0.time() - t_probe).abs() > 1e-9 {
            return None; // the landing ended before the probe instant
        }
        let a = held.aircraft;
        let mut s = AircraftState::at(t_probe, a.pos + a.vel * (t_probe - t), a.vel);
        (s.roll, s.pitch, s.yaw) = (a.roll, a.pitch, a.yaw);
        Some(c.0.trace_row(&s))
    }
    fn step(&mut self, u: LandingFmuInputs, headwind: f64, t: f64, h: f64) {
        self.mode.inputs = u;
        self.mode.step(t, h, headwind, 0.0).unwrap();
    }
    fn out(&self) -> LandingOut {
        self.mode.out()
    }
}

fn barge(hs: f64) -> PlatformMotionConfig {
    let mut s = PlatformMotionConfig::preset(hs, 8.0, PlatformPreset::Barge, 0).unwrap();
    s.rail.x_m = 0.0;
    s.rail.z_m = 5.0;
    s
}

/// Where an ElektRail input of the SSP's connections
/// ([`elektrail_fmu::ssp::connections`]) comes from in this test: UavApproach's
/// output of that name, or the platform's motion in-process (the
/// PlatformMotion connections, `platform.<dof>`, `_rate`, `_acc`).
enum Source {
    Uav(&'static str),
    Platform { what: usize, dof: usize },
}

fn elektrail_inputs() -> Vec<(&'static str, Source)> {
    const DOFS: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];
    elektrail_fmu::ssp::connections()
        .into_iter()
        .filter(|c| c.2 == "ElektRail")
        .map(|(from, out, _, input)| {
            let src = match from {
                "UavApproach" => Source::Uav(out),
                "PlatformMotion" => {
                    let name = out.strip_prefix("platform.").expect("platform.*");
                    let (dof, what) = match name.split_once('_') {
                        None => (name, 0),
                        Some((d, "rate")) => (d, 1),
                        Some((d, "acc")) => (d, 2),
                        Some(_) => panic!("{out}"),
                    };
                    let dof = DOFS.iter().position(|d| *d == dof).expect("a DOF");
                    Source::Platform { what, dof }
                }
                other => panic!("{other} -> ElektRail"),
            };
            (input, src)
        })
        .collect()
}

/// UavApproach + ElektRail (operation 3) at communication step `h`, the
/// platform's motion in-process (module docs), until landing.result > 0;
/// the FMU side's judged quantities at `t_probe` ([`Coupled::probe`]).
fn run_coupled(inp: &LandingInputs, seed: u64, h: f64, t_probe: Option<f64>) -> Coupled {
    let sea = inp.sea.clone().expect("a sea");
    let mut cfg = sea.clone();
    cfg.synthesis.seed = Seeds::split(seed).sea;
    let motion = PlatformMotion::new(cfg).unwrap();
    let origin_height = sea.rail.z_m + inp.interface.height_m;

    let mut ua = Fmu::new("UavApproach");
    ua.set("seed", seed as f64);
    ua.set("wind.origin_height", origin_height);
    ua.init();
    let mut er = Fmu::new("ElektRail");
    er.set("operation", 3.0);
    er.set("solver.rtol", inp.coupling.rtol);
    er.set("wind.origin_height", origin_height);
    er.set("rail.x", sea.rail.x_m);
    er.set("rail.y", sea.rail.y_m);
    er.set("rail.z", sea.rail.z_m);
    er.set("rail.heading", sea.rail.axis_heading_rad);
    er.init();
    let mut twin = FmuTwin::new(&mut er, inp.coupling.rtol);
    let mut probe = None;

    let n_max = (30.0 / h).round() as u64;
    let mut changes = Changes::new(h);
    // the SSP's connections into ElektRail (UavApproach's outputs and the
    // platform's motion, computed here in-process)
    let inputs = elektrail_inputs();
    for k in 0..n_max {
        let t = k as f64 * h;
        // outputs at t -> inputs (Jacobi), then both step
        let m = motion.sample(inp.t_sea_start_s + t).motion;
        for (n, src) in &inputs {
            let x = match *src {
                Source::Uav(o) => ua.get(o),
                Source::Platform { what, dof } => [m.disp, m.vel, m.acc][what][dof],
            };
            er.set(n, x);
        }
        for n in elektrail_fmu::ssp::ELEKTRAIL_TO_UAV {
            let x = er.get(n);
            ua.set(n, x);
        }
        changes.note(
            t,
            er.get("landing.fine_from"),
            er.get("landing.window_end"),
            ua.get("nav.valid") == 1.0,
            SERIES.map(|n| ua.get(n)),
            m.acc,
        );
        let next = (k + 1) as f64 * h;
        let (u, headwind) = FmuTwin::read_inputs(&mut er);
        if let Some(tp) = t_probe.filter(|&tp| tp > t + 1e-9 && tp <= next + 1e-9) {
            probe = twin.probe(&u, headwind, t, tp);
        }
        ua.inst.do_step(t, next - t, true).unwrap();
        er.inst.do_step(t, next - t, true).unwrap();
        twin.step(u, headwind, t, next - t);
        if er.get("landing.result") != 0.0 {
            break;
        }
    }
    let mut margins = [0.0; 12];
    for (m, c) in margins.iter_mut().zip(MARGIN_KEYS) {
        *m = er.get(&format!("landing.margin.{}", c.key()));
    }
    // the twin is the FMU: the same outputs bit for bit
    let o = twin.out();
    assert_eq!(
        (
            o.result,
            o.first_failed,
            o.margins.map(f64::to_bits),
            o.capture_time.to_bits(),
            o.stop_x.to_bits(),
            o.wave_off
        ),
        (
            er.get("landing.result") as i32,
            er.get("landing.first_failed") as i32,
            margins.map(f64::to_bits),
            er.get("landing.capture_time").to_bits(),
            er.get("landing.stop_x").to_bits(),
            er.get("wave_off") != 0.0
        ),
        "seed {seed} H {h}: the in-process controller does not replay the FMU"
    );
    Coupled {
        h,
        result: er.get("landing.result") as i32,
        first_failed: er.get("landing.first_failed") as i32,
        margins,
        stop_x: er.get("landing.stop_x"),
        capture_time: er.get("landing.capture_time"),
        wave_off: er.get("wave_off") != 0.0,
        changes,
        probe,
    }
}

fn result_code(r: &LandingRecord) -> i32 {
    match r.result {
        Outcome::Success => 1,
        Outcome::Failed => 2,
    }
}

/// Largest |Δ margin| over the criteria (equal infinities count as 0).
fn margin_diff(a: &[f64; 12], b: &[f64; 12]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| if x == y { 0.0 } else { (x - y).abs() })
        .fold(0.0, f64::max)
}

/// One side of a comparison: its decision, capture instant and margins.
struct Side<'a> {
    name: &'a str,
    decision: (i32, i32, bool),
    capture_time: Option<f64>,
    margins: [f64; 12],
}

impl<'a> Side<'a> {
    fn of_land(r: &LandingRecord) -> Self {
        Side {
            name: "land",
            decision: (
                result_code(r),
                first_failed_code(r.first_failed.as_deref()),
                r.wave_off,
            ),
            capture_time: r.capture_time_s,
            margins: margins_of(r),
        }
    }
    fn of_coupled(c: &'a Coupled, name: &'a str) -> Self {
        Side {
            name,
            decision: (c.result, c.first_failed, c.wave_off),
            capture_time: (!c.wave_off && c.capture_time > 0.0).then_some(c.capture_time),
            margins: c.margins,
        }
    }
}

/// The edge band (in margin units): a criterion explains a decision flip as
/// an edge case only where its margin is within min(tol_i, MAX_EDGE_BAND)
/// of 0. A margin runs from 0 (the value at its tolerance) to 1 (the value
/// 0), so "m_i ≤ tol_i" alone says something only where tol_i is a small
/// part of that range: with tol_i ≥ 1 (dvx, sink rate at 20 ms, from the
/// worst case of the late navigation samples) every capture would be "at
/// the edge" and a flip of any cause would pass (review 6 F3). Capped at
/// 0.1, a flip is accepted only where the deciding value was within 10 % of
/// its tolerance of failing, on every criterion; a criterion with a loose
/// derived tolerance is not excluded (until 24 Dec 2026 it was: that made
/// "the decisions at 20 ms are equal" an assertion about the chosen seeds,
/// not a consequence of the derivation — a loose upper bound on |Δ margin|
/// does not make a small actual |Δ| impossible, and a capture is decided by
/// a criterion crossing 0, within one grid step's change of it, so a
/// capture one 5 ms step apart at that criterion's edge is the expected
/// edge case: barge Hs 4 seed 4 at the 80 ms approach step, H = 20 ms,
/// sink-rate margin at 7.955 s −0.006 in `land`, +0.010 through the FMUs:
/// |Δ| 0.016 against a derived 0.53; docs/fmi-layer.md). Measured (the
/// cases of `coupled_landing_mode_is_the_landing_at_1_and_20_ms`): at 1 and
/// 5 ms every capture criterion's tolerance is ≤ 0.03 margin units (the
/// band is the tolerance), at 20 ms dx, dvx, sink rate, dz are above 0.1
/// (the band is 0.1).
const MAX_EDGE_BAND: f64 = 0.1;

/// How two runs of the same landing compare against the tolerance `tol`
/// (in margin units) of their distance.
#[derive(Debug, PartialEq)]
enum Comparison {
    /// The same capture instant (or both without one): every margin within
    /// `tol` (`ratio` ≤ 1); the decisions equal, or different only where a
    /// margin is within its edge band min(tol_i, [`MAX_EDGE_BAND`]) of 0
    /// on both sides of 0.
    Same { ratio: f64, key: &'static str },
    /// Different capture instants (one a grid step later, or a wave-off):
    /// the margins are of different instants and not compared. Legitimate
    /// only at a criterion's edge: at the earlier capture every criterion
    /// held, and at that instant the other run failed one, i, so that run's
    /// margin m_i ≥ 0 is within tol_i of the other's < 0: some capture
    /// criterion's margin of the earlier capturer is ≤ its tolerance, and to
    /// say something ≤ [`MAX_EDGE_BAND`]. `edge` is min_i m_i / band_i of
    /// that run, band_i = min(tol_i, [`MAX_EDGE_BAND`]) (≤ 1 asserted).
    /// Both capturing, |Δt| ≤ [`capture_shift_bound`] (asserted in
    /// [`check`]); the later run's side at the earlier instant is checked by
    /// [`confirm_earlier_fmu_capture`] / [`confirm_earlier_land_capture`].
    CaptureMoved {
        earlier: String,
        edge: f64,
        key: &'static str,
    },
}

/// A criterion's edge band: min(tol_i, [`MAX_EDGE_BAND`]) margin units.
fn band(tol: f64) -> f64 {
    if tol.is_nan() {
        f64::NAN
    } else {
        tol.min(MAX_EDGE_BAND)
    }
}

fn compare(a: &Side, b: &Side, tol: &[f64; 12]) -> Comparison {
    let same_instant = match (a.capture_time, b.capture_time) {
        (Some(x), Some(y)) => (x - y).abs() < 1e-9,
        (None, None) => true,
        _ => false,
    };
    if same_instant {
        let (ratio, key) = worst_ratio(&a.margins, &b.margins, tol);
        return Comparison::Same { ratio, key };
    }
    let first = match (a.capture_time, b.capture_time) {
        (Some(x), Some(y)) if y < x => b,
        (None, Some(_)) => b,
        _ => a,
    };
    let (mut edge, mut key) = (f64::INFINITY, "no capture criterion with a tolerance");
    for (i, c) in MARGIN_KEYS.iter().enumerate().take(8) {
        if tol[i].is_nan() {
            continue;
        }
        let r = first.margins[i] / band(tol[i]);
        if r.is_nan() || r < edge {
            edge = if r.is_nan() { f64::INFINITY } else { r };
            key = c.key();
        }
    }
    Comparison::CaptureMoved {
        earlier: first.name.to_string(),
        edge,
        key,
    }
}

/// The largest |Δt_capture| the coupling can explain between a run at
/// communication steps `hs` (one per side: a run against `land`, which has
/// none, gives one) and the other side, judged on the window's grid
/// `dt_window` [s]. Every term of the derived tolerance is the effect of
/// inputs up to H old: (i) the judged aircraft is its state at the start of
/// the communication step, velocity held (a delay of ≤ H), position
/// extrapolated with it; (ii) a navigation sample reaches the actuators ≤ H
/// late; (iii) the deck's acceleration is extrapolated over τ_e ≤ H. A
/// criterion crossing 0 in one run thus crosses it in the other within the
/// inputs' age, ≤ H (Σ H of both sides between two coupled runs), and a
/// capture, the first grid point after every criterion has crossed, within
/// that rounded up to the grid: ≤ Σ H + dt_window. A capture further apart
/// is not an edge case of the coupling (review 8, F1: +0.2 m/s on uav.vz
/// at H = 20 ms moved a capture by 105 ms and passed).
fn capture_shift_bound(hs: &[f64], dt_window: f64) -> f64 {
    hs.iter().sum::<f64>() + dt_window
}

/// The statements on a comparison (`what` names it in the messages): see
/// [`Comparison`]. Returns whether the decisions differ (an edge case).
///
/// `dt_max` bounds |Δt_capture| where both capture at different instants
/// (asserted): see [`capture_shift_bound`].
fn check(
    what: &str,
    a: &Side,
    b: &Side,
    tol: &[f64; 12],
    dt_max: f64,
) -> (bool, f64, &'static str) {
    let flip = a.decision != b.decision;
    match compare(a, b, tol) {
        Comparison::Same { ratio, key } => {
            assert!(
                ratio <= 1.0,
                "{what}: {key} differs by {ratio} of its derived tolerance"
            );
            if flip {
                // a sign differs: only where both are within the edge band
                // of 0
                let straddles = (0..12).any(|i| {
                    (a.margins[i] >= 0.0) != (b.margins[i] >= 0.0)
                        && a.margins[i].abs() <= band(tol[i])
                        && b.margins[i].abs() <= band(tol[i])
                });
                assert!(
                    straddles,
                    "{what}: decisions {:?} vs {:?} differ, no margin within its edge band (its tolerance, at most {MAX_EDGE_BAND}) of 0",
                    a.decision, b.decision
                );
                println!(
                    "{what}: EDGE CASE at the same capture instant: {:?} vs {:?}",
                    a.decision, b.decision
                );
            }
            (flip, ratio, key)
        }
        Comparison::CaptureMoved { earlier, edge, key } => {
            println!(
                "{what}: capture instants differ ({:?} vs {:?}), decisions {:?} vs {:?}; the earlier capture ({earlier}) is at {key}'s edge: margin {edge:.3} of its edge band",
                a.capture_time, b.capture_time, a.decision, b.decision
            );
            assert!(
                edge <= 1.0,
                "{what}: capture instants {:?} vs {:?} differ but the earlier capture ({earlier}) has every margin beyond its edge band (smallest {key}: {edge})",
                a.capture_time,
                b.capture_time
            );
            if let (Some(x), Some(y)) = (a.capture_time, b.capture_time) {
                assert!(
                    (x - y).abs() <= dt_max + 1e-9,
                    "{what}: capture instants {x} vs {y} s are {:.4} s apart, more than the coupling can move a capture ({dt_max} s: the communication steps + one window step)",
                    (x - y).abs()
                );
            }
            (true, 0.0, key)
        }
    }
}

/// The decision statements on synthetic runs: a flip far from every
/// criterion's edge fails, one at an edge passes (and is counted).
#[test]
fn a_decision_flip_is_accepted_only_at_a_criterion_edge() {
    use std::panic::{catch_unwind, AssertUnwindSafe};
    let tol = [0.01; 12];
    // H = 20 ms, 5 ms window steps: a capture may move by ≤ 25 ms
    let dt = capture_shift_bound(&[0.02], 0.005);
    let side = |decision, capture_time, margins| Side {
        name: "x",
        decision,
        capture_time,
        margins,
    };
    let fails =
        |a: &Side, b: &Side| catch_unwind(AssertUnwindSafe(|| check("t", a, b, &tol, dt))).is_err();
    let captured = side((1, 0, false), Some(7.7), [0.5; 12]);
    let mut m = [0.5; 12];
    m[3] = -0.2;
    let waved_off = side((2, 4, true), None, m);
    // a capture with every margin 0.5 against a wave-off: not at an edge
    assert!(fails(&captured, &waved_off));
    assert!(fails(&waved_off, &captured));
    // the capture's sink-rate margin within its tolerance of 0: an edge case
    let mut m = [0.5; 12];
    m[3] = 0.004;
    let at_edge = side((1, 0, false), Some(7.7), m);
    assert!(check("t", &at_edge, &waved_off, &tol, dt).0);
    // a capture one step later is compared with the earlier one's margins
    let later = side((1, 0, false), Some(7.705), [0.5; 12]);
    assert!(fails(&captured, &later));
    assert!(check("t", &at_edge, &later, &tol, dt).0);
    // at an edge, but 100 ms apart: more than the coupling's inputs' age
    // (review 8, F1)
    let much_later = side((1, 0, false), Some(7.8), [0.5; 12]);
    assert!(fails(&at_edge, &much_later));
    assert!(fails(&much_later, &at_edge));
    // the same capture instant: margins within the tolerance; a flip only
    // where a margin straddles 0 within it
    let mut m = [0.5; 12];
    m[8] = -0.003;
    let stop_fails = side((2, 9, false), Some(7.7), m);
    let mut m = [0.5; 12];
    m[8] = 0.004;
    let stop_holds = side((1, 0, false), Some(7.7), m);
    assert!(check("t", &stop_holds, &stop_fails, &tol, dt).0);
    assert!(fails(&captured, &stop_fails));
    assert!(!check("t", &captured, &captured, &tol, dt).0);

    // The tolerances the coupled test derives at H = 20 ms (barge Hs 2
    // seed 1: dx 0.25, dvx 1.2, sink 0.9, dz 0.3 margin units): a tolerance
    // ≥ 1 would put every capture "at the edge"; the edge band caps each at
    // MAX_EDGE_BAND (0.1).
    let mut tol20 = [0.02; 12];
    tol20[0] = 0.25; // dx
    tol20[1] = 0.25; // dy
    tol20[2] = 1.2; // dvx
    tol20[3] = 0.9; // sink rate
    tol20[4] = 0.3; // dz
    let fails20 = |a: &Side, b: &Side| {
        catch_unwind(AssertUnwindSafe(|| check("t", a, b, &tol20, dt))).is_err()
    };
    // all margins 0.5 captured against a wave-off: must fail (0.5/1.2 ≤ 1
    // passed before the edge band)
    assert!(fails20(&captured, &waved_off));
    assert!(fails20(&waved_off, &captured));
    assert!(fails20(&captured, &later));
    // a sink margin inside its 20 ms tolerance (0.9) but beyond the band
    // (0.3 > 0.1) does not decide; one within the band (0.004) does
    let mut m = [0.5; 12];
    m[3] = 0.3;
    let inside_tol = side((1, 0, false), Some(7.7), m);
    assert!(fails20(&inside_tol, &waved_off));
    assert!(fails20(&inside_tol, &later));
    assert!(check("t", &at_edge, &waved_off, &tol20, dt).0);
    assert!(check("t", &at_edge, &later, &tol20, dt).0);
    // a margin whose 20 ms tolerance is small (dyaw 0.02): its band is its
    // tolerance (0.01 decides, 0.05 does not)
    let mut m = [0.5; 12];
    m[5] = 0.01;
    let yaw_edge = side((1, 0, false), Some(7.7), m);
    assert!(check("t", &yaw_edge, &waved_off, &tol20, dt).0);
    m[5] = 0.05;
    let yaw_beyond = side((1, 0, false), Some(7.7), m);
    assert!(fails20(&yaw_beyond, &waved_off));
    // the same instant: a flip straddling 0 on sink rate (tolerance 0.9)
    // at ±0.3 fails (beyond the band), at ±0.05 it is an edge case; on the
    // stop (tolerance 0.02) too
    let mut m = [0.5; 12];
    m[3] = -0.3;
    let sink_fails = side((2, 4, false), Some(7.7), m);
    let mut m = [0.5; 12];
    m[3] = 0.3;
    let sink_holds = side((1, 0, false), Some(7.7), m);
    assert!(fails20(&sink_holds, &sink_fails));
    let mut m = [0.5; 12];
    m[3] = -0.05;
    let sink_just_fails = side((2, 4, false), Some(7.7), m);
    m[3] = 0.05;
    let sink_just_holds = side((1, 0, false), Some(7.7), m);
    assert!(check("t", &sink_just_holds, &sink_just_fails, &tol20, dt).0);
    assert!(check("t", &stop_holds, &stop_fails, &tol20, dt).0);
}

/// Where the FMUs capture before `land` (on the exact deck), `land`'s own
/// trace at the FMUs' capture instant must show the edge case the
/// comparison inferred: some capture criterion of the trace (dx, dvx, sink
/// rate, dz) failed there in `land`, its margin within that criterion's
/// derived tolerance of the FMUs' (≥ 0) at the same instant, so the two
/// straddle 0 (the instant's other criteria are not in the trace: their
/// tolerances are small and the comparison's edge rule covers them).
/// `edge_key` is the criterion the comparison found at its edge: when it is
/// one of the trace's, land's margin of some trace criterion must be < 0
/// there (asserted). `None` when the FMUs did not capture first.
fn confirm_earlier_fmu_capture(
    what: &str,
    c: &Coupled,
    exact: &LandingRecord,
    trace: &[TraceRow],
    tol: &[f64; 12],
    edge_key: &str,
) -> Option<bool> {
    let (Some(t_land), false) = (exact.capture_time_s, c.wave_off) else {
        return None;
    };
    if c.capture_time <= 0.0 || c.capture_time >= t_land - 1e-9 {
        return None;
    }
    let Some(r) = trace.iter().find(|r| (r.t_s - c.capture_time).abs() < 1e-9) else {
        panic!(
            "{what}: no land trace row at the FMUs' capture {}",
            c.capture_time
        );
    };
    let t = exact.inputs.tolerances;
    // (margin index in MARGIN_KEYS order, land's margin at the instant)
    let at = [
        (0, margin(r.dx_m, t.dx_m)),
        (2, margin(r.dvx_m_s, t.dvx_m_s)),
        (3, margin(r.sink_rate_m_s, t.sink_rate_m_s)),
        (4, margin(r.dz_m, t.dz_m)),
    ];
    let mut straddled = false;
    for (i, m_land) in at {
        let m_fmu = c.margins[i];
        println!(
            "{what}: land at the FMUs' capture {:.4} s: {} margin {m_land:.4} (FMUs {m_fmu:.4}, |Δ| {:.4}, derived tolerance {:.4})",
            c.capture_time,
            MARGIN_KEYS[i].key(),
            (m_fmu - m_land).abs(),
            tol[i]
        );
        assert!(
            (m_fmu - m_land).abs() <= tol[i],
            "{what}: at the FMUs' capture {} s {} differs from land's by {} (> its tolerance {})",
            c.capture_time,
            MARGIN_KEYS[i].key(),
            (m_fmu - m_land).abs(),
            tol[i]
        );
        straddled |= straddles(m_fmu, m_land, tol[i]);
    }
    if at.iter().any(|(i, _)| MARGIN_KEYS[*i].key() == edge_key) {
        assert!(
            straddled,
            "{what}: the FMUs capture at {} s at {edge_key}'s edge, but land's trace fails none of dx, dvx, sink rate, dz there within its edge band",
            c.capture_time
        );
    }
    Some(straddled)
}

/// `held` ≥ 0 (the capturer's margin) and `failed` < 0 (the other run's at
/// the same instant), both within the edge band min(tol, [`MAX_EDGE_BAND`])
/// of 0: the flip the edge rule of a same-instant comparison accepts.
fn straddles(held: f64, failed: f64, tol: f64) -> bool {
    held >= 0.0 && failed < 0.0 && held <= band(tol) && -failed <= band(tol)
}

/// The FMU side's margins of dx, dvx, sink rate, dz at `land`'s capture
/// instant ([`Coupled::probe`]), in `MARGIN_KEYS` order.
fn probe_margins(c: &Coupled, exact: &LandingRecord) -> Option<[(usize, f64); 4]> {
    let r = c.probe.as_ref()?;
    let t = exact.inputs.tolerances;
    Some([
        (0, margin(r.dx_m, t.dx_m)),
        (2, margin(r.dvx_m_s, t.dvx_m_s)),
        (3, margin(r.sink_rate_m_s, t.sink_rate_m_s)),
        (4, margin(r.dz_m, t.dz_m)),
    ])
}

/// The mirror of [`confirm_earlier_fmu_capture`] (review 8, F1): where
/// `land` (on the exact deck) captures before the FMUs (or they wave off),
/// the FMU side's judged quantities at land's capture instant (the twin's
/// probe, [`FmuTwin`]) must be within each criterion's derived tolerance of
/// land's margins there, and the FMUs must fail some trace criterion (dx,
/// dvx, sink rate, dz) there within its edge band while land holds it within
/// the band (asserted when `edge_key`, the comparison's criterion at its
/// edge, is one of these four; the others are not in the trace, their
/// tolerances are small and the edge rule covers them). `None` when land did
/// not capture first.
fn confirm_earlier_land_capture(
    what: &str,
    c: &Coupled,
    exact: &LandingRecord,
    tol: &[f64; 12],
    edge_key: &str,
) -> Option<bool> {
    let t_land = exact.capture_time_s?;
    let fmu_later = c.wave_off || c.capture_time <= 0.0 || c.capture_time > t_land + 1e-9;
    if !fmu_later {
        return None;
    }
    let Some(at) = probe_margins(c, exact) else {
        panic!("{what}: no FMU judgement at land's capture {t_land} s");
    };
    let want = margins_of(exact);
    let mut straddled = false;
    for (i, m_fmu) in at {
        let m_land = want[i];
        println!(
            "{what}: the FMUs at land's capture {t_land:.4} s: {} margin {m_fmu:.4} (land {m_land:.4}, |Δ| {:.4}, derived tolerance {:.4}, edge band {:.4})",
            MARGIN_KEYS[i].key(),
            (m_fmu - m_land).abs(),
            tol[i],
            band(tol[i])
        );
        assert!(
            (m_fmu - m_land).abs() <= tol[i],
            "{what}: at land's capture {t_land} s the FMUs' {} differs from land's by {} (> its tolerance {})",
            MARGIN_KEYS[i].key(),
            (m_fmu - m_land).abs(),
            tol[i]
        );
        straddled |= straddles(m_land, m_fmu, tol[i]);
    }
    if at.iter().any(|(i, _)| MARGIN_KEYS[*i].key() == edge_key) {
        assert!(
            straddled,
            "{what}: land captures at {t_land} s at {edge_key}'s edge, but the FMUs fail none of dx, dvx, sink rate, dz there within its edge band"
        );
    }
    Some(straddled)
}

#[test]
fn coupled_landing_mode_is_the_landing_at_1_and_20_ms() {
    let cases: Vec<(&str, LandingInputs, Vec<u64>)> = vec![
        (
            "barge Hs 2",
            LandingInputs {
                sea: Some(barge(2.0)),
                ..LandingInputs::default()
            },
            vec![1, 2, 3],
        ),
        (
            "barge Hs 4",
            LandingInputs {
                sea: Some(barge(4.0)),
                ..LandingInputs::default()
            },
            // seeds 1–6: at the 80 ms approach step the first failing
            // landing of barge Hs 4 is seed 6 (seed 4 failed at 40 ms)
            vec![1, 2, 3, 4, 5, 6],
        ),
    ];
    let (mut worst_land, mut worst_step) = ((0.0f64, ""), (0.0f64, ""));
    let (mut worst_exact, mut worst_node) = ((0.0f64, ""), 0.0f64);
    let mut failed = 0;
    let mut edge_cases: Vec<String> = Vec::new();
    let mut probes_checked = 0;
    for (name, inp, seeds) in &cases {
        for &seed in seeds {
            let rec = land(inp, seed).unwrap();
            // the same landing on the exact deck (what the FMUs carry), and
            // land's own deck-node error against it (coupling_tolerance)
            let (exact, exact_trace) = land_with_trace(&exact_deck(inp), seed).unwrap();
            let node = deck_node_error(&rec, &exact);
            let node_max = node.iter().fold(0.0f64, |a, &b| a.max(b));
            worst_node = worst_node.max(node_max);
            println!(
                "{name} seed {seed}: land's deck nodes ({} s) against the exact deck: max |Δ margin| {node_max:.2e}, |Δ stop| {:.2e} m",
                rec.inputs.coupling.deck_node_s,
                (rec.stop_x_m - exact.stop_x_m).abs()
            );
            failed += (rec.result == Outcome::Failed) as usize;
            let dt_window = rec.inputs.coupling.dt_window_s;
            let want = margins_of(&rec);
            let runs: Vec<Coupled> = [0.001, 0.005, 0.02]
                .into_iter()
                .map(|h| run_coupled(inp, seed, h, exact.capture_time_s))
                .collect();
            let tols: Vec<[f64; 12]> = runs
                .iter()
                .map(|c| derived_tolerance(&c.changes, &rec))
                .collect();
            for (c, tol) in runs.iter().zip(&tols) {
                let h = c.h;
                // against the landing on the exact deck: the derived tolerance alone
                let (_, ratio, key) = check(
                    &format!("{name} seed {seed} H {h} against land on the exact deck"),
                    &Side::of_land(&exact),
                    &Side::of_coupled(c, "FMUs"),
                    tol,
                    capture_shift_bound(&[h], dt_window),
                );
                if ratio > worst_exact.0 {
                    worst_exact = (ratio, key);
                }
                confirm_earlier_fmu_capture(
                    &format!("{name} seed {seed} H {h}"),
                    c,
                    &exact,
                    &exact_trace,
                    tol,
                    key,
                );
                confirm_earlier_land_capture(
                    &format!("{name} seed {seed} H {h}"),
                    c,
                    &exact,
                    tol,
                    key,
                );
                // the probe is the FMU's judgement: where the FMUs capture at
                // land's instant it is their capture's dx, dvx, sink, dz
                if let (Some(at), Some(t_land)) = (probe_margins(c, &exact), exact.capture_time_s) {
                    if !c.wave_off && (c.capture_time - t_land).abs() < 1e-9 {
                        for (i, m) in at {
                            assert!(
                                (m - c.margins[i]).abs() <= 1e-9,
                                "{name} seed {seed} H {h}: the probe's {} margin {m} is not the FMUs' {} at their capture",
                                MARGIN_KEYS[i].key(),
                                c.margins[i]
                            );
                        }
                        probes_checked += 1;
                    }
                }
                // against land's record: plus its deck-node error
                let tol = &sum(tol, &node);
                let dm = margin_diff(&c.margins, &want);
                let (ratio, key) = worst_ratio(&c.margins, &want, tol);
                println!(
                    "{name} seed {seed} H {h}: land {:?} {:?} stop {:.6}; FMU result {} first_failed {} stop {:.6} capture {:.4} wave_off {}; max |Δ margin| {dm:.2e}, |Δ stop| {:.2e} m; worst |Δ|/tolerance {ratio:.3} ({key}); tolerance dx {:.1e} dvx {:.1e} sink {:.1e} dz {:.1e} dyaw {:.1e} stop {:.1e}",
                    rec.result, rec.first_failed, rec.stop_x_m,
                    c.result, c.first_failed, c.stop_x, c.capture_time, c.wave_off,
                    (c.stop_x - rec.stop_x_m).abs(), tol[0], tol[2], tol[3], tol[4], tol[5], tol[8]
                );
                let (edge, ratio, key) = check(
                    &format!("{name} seed {seed} H {h}"),
                    &Side::of_land(&rec),
                    &Side::of_coupled(c, "FMUs"),
                    tol,
                    capture_shift_bound(&[h], dt_window),
                );
                if edge {
                    edge_cases.push(format!("{name} seed {seed} H {h}"));
                }
                if ratio > worst_land.0 {
                    worst_land = (ratio, key);
                }
            }
            // 1 ms against 20 ms: within the sum of both tolerances (each is a
            // bound on the distance to the same landing)
            let (a, b) = (&runs[0], &runs[2]);
            let both = sum(&tols[0], &tols[2]);
            let (edge, ratio, key) = check(
                &format!("{name} seed {seed}: 1 ms vs 20 ms"),
                &Side::of_coupled(a, "FMUs at 1 ms"),
                &Side::of_coupled(b, "FMUs at 20 ms"),
                &both,
                capture_shift_bound(&[a.h, b.h], dt_window),
            );
            println!(
                "{name} seed {seed}: 1 ms vs 20 ms max |Δ margin| {:.2e}, |Δ stop| {:.2e} m, worst |Δ|/tolerance {ratio:.3} ({key})",
                margin_diff(&a.margins, &b.margins),
                (a.stop_x - b.stop_x).abs()
            );
            if edge {
                edge_cases.push(format!("{name} seed {seed}: 1 ms vs 20 ms"));
            }
            if ratio > worst_step.0 {
                worst_step = (ratio, key);
            }
        }
    }
    assert!(failed >= 1, "a failing landing among the cases");
    assert!(probes_checked > 0, "the probe checked against a capture");
    println!("{probes_checked} probes equal to the FMUs' capture margins");
    println!(
        "{} comparisons with different capture instants or decisions, each at a criterion's edge: {edge_cases:?}",
        edge_cases.len()
    );
    println!(
        "worst |Δ margin|/derived tolerance: vs land on the exact deck {:.3} ({}), vs land (+ its deck-node error, at most {worst_node:.2e}) {:.3} ({}), 1 ms vs 20 ms {:.3} ({})",
        worst_exact.0, worst_exact.1, worst_land.0, worst_land.1, worst_step.0, worst_step.1
    );
}

mod bad_calls {
    use super::common;
    use elektrail_fmu::harness::{Fmi2Api, Slave, Value};
    use elektrail_fmu::models::elektrail::{vr, ElektRail};
    use elektrail_fmu::sys::*;
    #[allow(unused_imports)]
    use elektrail_fmu::CoSimModel;

    const OK: fmi2Status = fmi2Status_fmi2OK;
    const ERR: fmi2Status = fmi2Status_fmi2Error;

    fn last_error(s: &Slave) -> String {
        s.sink
            .all()
            .iter()
            .rev()
            .find(|r| r.status == ERR)
            .map(|r| r.message.clone())
            .unwrap_or_default()
    }

    fn landing_slave(api: &Fmi2Api) -> Slave<'_> {
        let s = common::slave::<ElektRail>(api);
        s.set("operation", &Value::Integer(3)).unwrap();
        s
    }

    fn init(s: &Slave) {
        unsafe {
            assert_eq!(
                (s.api.setup_experiment.unwrap())(s.c, 0, 0.0, 0.0, 0, 0.0),
                OK
            );
            assert_eq!((s.api.enter_initialization_mode.unwrap())(s.c), OK);
            assert_eq!((s.api.exit_initialization_mode.unwrap())(s.c), OK);
        }
    }

    /// The generic bad calls on the landing mode: non-finite and
    /// out-of-range inputs rejected atomically, naming the variable; fixed
    /// parameters after initialisation; h ≤ 0 and a mismatched communication
    /// point; the FMU state (rollback and serialisation into a fresh instance)
    /// re-steps bit-identically; operation codes outside 1 ... 3 rejected.
    #[test]
    fn landing_mode_rejects_bad_calls_by_name() {
        common::with_both::<ElektRail>("landing-mode-bad", |api| unsafe {
            let set_real = api.set_real.unwrap();
            for (r, x, name) in [
                (vr::UAV_X, f64::NAN, "uav.x"),
                (vr::NAV_X + 3, f64::INFINITY, "nav.vx"),
                (vr::PLATFORM + 4, 2.0, "platform.pitch"),
                (vr::PLATFORM + 12, 1e4, "platform.surge_acc"),
                (vr::UAV_X + 3, 301.0, "uav.vx"),
            ] {
                let s = landing_slave(api);
                init(&s);
                let vrs = [vr::UAV_X + 2, r];
                let xs = [7.0, x];
                assert_eq!(
                    set_real(s.c, vrs.as_ptr(), 2, xs.as_ptr()),
                    ERR,
                    "{name} = {x}"
                );
                assert!(last_error(&s).contains(name), "{}", last_error(&s));
                assert_eq!(s.get_f64("uav.z").unwrap(), 0.0, "atomic: uav.z unchanged");
            }
            // fixed parameters after initialisation
            for (r, name) in [(vr::L_RAIL + 2, "rail.z"), (vr::L_W20, "wind.w20")] {
                let s = landing_slave(api);
                init(&s);
                assert_eq!(set_real(s.c, &r, 1, &1.0), ERR);
                assert!(last_error(&s).contains(name), "{}", last_error(&s));
            }
            // steps
            for (t, h) in [(0.0, 0.0), (0.0, -0.02), (0.0, f64::NAN), (1.0, 0.02)] {
                let s = landing_slave(api);
                init(&s);
                assert_eq!(
                    (api.do_step.unwrap())(s.c, t, h, 1),
                    ERR,
                    "doStep({t}, {h})"
                );
            }
            // operation outside 1 ... 3
            let s = common::slave::<ElektRail>(api);
            assert_eq!((api.set_integer.unwrap())(s.c, &vr::OPERATION, 1, &4), ERR);
            assert!(last_error(&s).contains("operation"), "{}", last_error(&s));
        });
    }

    /// A landing-mode instance stepped with inputs, its state taken, stepped
    /// on; restored (in memory, and serialised into a fresh instance) and
    /// stepped the same way it gives the same outputs bit for bit.
    #[test]
    fn landing_mode_state_replays_exactly() {
        common::with_both::<ElektRail>("landing-mode-state", |api| {
            let inputs = |s: &Slave, k: usize| {
                let t = k as f64 * 0.02;
                // an aircraft flying in at 25 m/s from 200 m, measured exactly
                let x = -200.0 + 25.0 * t;
                for (n, v) in [
                    ("uav.x", x),
                    ("uav.z", 6.0 - 0.03 * t),
                    ("uav.vx", 25.0),
                    ("uav.vz", -0.03),
                    ("nav.x", x),
                    ("nav.z", 6.0 - 0.03 * t),
                    ("nav.vx", 25.0),
                    ("nav.vz", -0.03),
                    ("nav.t_sample", t),
                    ("platform.heave", 0.3 * (0.8 * t).sin()),
                    ("platform.heave_rate", 0.24 * (0.8 * t).cos()),
                    ("platform.heave_acc", -0.192 * (0.8 * t).sin()),
                ] {
                    s.set(n, &Value::Real(v)).unwrap();
                }
                s.set("nav.valid", &Value::Boolean(true)).unwrap();
            };
            let outs = |s: &Slave| -> Vec<u64> {
                [
                    "carriage.x",
                    "carriage.v",
                    "landing.stop_x",
                    "landing.margin.dx_m",
                ]
                .iter()
                .map(|n| s.get_f64(n).unwrap().to_bits())
                .chain(
                    ["phase", "landing.result"]
                        .iter()
                        .map(|n| s.get_f64(n).unwrap() as u64),
                )
                .collect()
            };
            let s = landing_slave(api);
            init(&s);
            for k in 0..300 {
                inputs(&s, k);
                s.do_step(k as f64 * 0.02, 0.02).unwrap();
            }
            let bytes = s.serialize_state().unwrap();
            let mut want = Vec::new();
            for k in 300..500 {
                inputs(&s, k);
                s.do_step(k as f64 * 0.02, 0.02).unwrap();
                want.push(outs(&s));
            }
            assert!(
                s.get_f64("phase").unwrap() >= 1.0,
                "released within 10 s: phase {}",
                s.get_f64("phase").unwrap()
            );
            s.restore_state(&bytes).unwrap();
            let other = landing_slave(api);
            init(&other);
            other.restore_state(&bytes).unwrap();
            for inst in [&s, &other] {
                for (i, k) in (300..500).enumerate() {
                    inputs(inst, k);
                    inst.do_step(k as f64 * 0.02, 0.02).unwrap();
                    assert_eq!(outs(inst), want[i], "step {k}");
                }
            }
            println!("landing-mode state after 300 steps: {} bytes", bytes.len());
        });
    }
}

//! The carriage side of the offshore landing as a steppable controller: the
//! BLLS release planned from the measured track, the carriage run on the
//! moving rail (deck kinematics where the carriage is), the motor tracker,
//! the interface actuators, the capture judged inside the window, the
//! wave-off, the deceleration and the record's bookkeeping.
//!
//! It does not own the aircraft. Each coupling step `t → t + h`
//! ([`LandingController::step`], or its two halves) takes
//! * the navigation fix at `t` ([`NavFix`]: the latest measurement
//!   extrapolated over its age, as the synchronisation uses it),
//! * the air velocity field ([`AirVelocity`]: the planner uses the headwind
//!   at frame A's origin at `t`, the carriage the headwind at the interface
//!   at the midpoint of its advance, which ends at `t + h`: the field must
//!   answer up to `t + h` — `land` draws the turbulence to `t + h` before the
//!   step, ElektRail.fmu's landing mode holds its headwind input),
//! * the platform's rigid motion at its reference point ([`RigidMotionSource`]:
//!   the landing's deck sampler, or the motion an FMU master passes in),
//! * the true aircraft state at `t + h` (the free aircraft; after a capture
//!   the free "shadow" aircraft that keeps flying, for `window_s`),
//!
//! and returns what the aircraft has to do ([`StepEvents`]: captured, wave
//! off). [`crate::land`] runs the aircraft, its wind and its navigation
//! sensor and calls this controller (one path); ElektRail.fmu's landing mode
//! (fmu-export) calls the same controller with the aircraft, the navigation
//! fix and the platform motion as FMU inputs.
//!
//! Co-simulation ([`LandingController::advance_held`], ElektRail.fmu's
//! landing mode): a master's communication step is divided at the landing's
//! own step grid ([`LandingController::step_size`] from each grid point);
//! the release planning and the capture judgement run on that grid only, so
//! communication points add cuts (the carriage and the actuators are stepped
//! over them) but never move a decision. Inside a communication step the
//! platform's motion is extrapolated to second order, the navigation fix and
//! the aircraft's position with their velocities (docs/fmi-layer.md). After
//! a capture only navigation samples taken up to the capture are used (in
//! `land` the sensor receives no later ones), so a sensor that goes on
//! measuring the free aircraft gives the same fix.
//!
//! Time loop (fixed coupling steps, zero-order hold of the inputs over a
//! step, [`crate::Coupling`]): at the start of each step the deck at the
//! carriage, the wind, the tether and the motor command are evaluated; then
//! the carriage (`elektrail_model::Run`, events located inside) and the
//! actuators advance to the step's end, where — after the caller has advanced
//! the aircraft — the criteria are judged. The release instant is located
//! inside its step.
//!
//! Wave-off clearance: for [`WAVE_OFF_WATCH_S`] after the window closes
//! without a capture (the aircraft is then at capture height, sinking at the
//! capture sink rate, and climbs away), the height of the aircraft's capture
//! point above the carriage's interface point (actuators included) while it
//! is within [`CRADLE_HALF_LENGTH_M`] of it along the track, else above the
//! rail under it; the least value is `wave_off_clearance_m` (< 0: contact).
//! Reported, not a criterion (a wave-off has failed already).

use std::collections::BTreeMap;

use elektrail_aircraft::{AircraftState, TetherLaw, Wind};
use elektrail_model::cord;
use elektrail_model::run::{Inputs, Run, RunPhase};
use elektrail_model::{Environment, Tolerances as OdeTolerances};
use nalgebra::Vector3;
use wave_motion::RigidMotion;

use crate::criteria::{margin, wrap_pi, Criterion, Relative};
use crate::deck::{DeckPoint, DeckSampler};
use crate::error::OffshoreError;
use crate::fixed::{fixed_ground, FixedGround};
use crate::hold_down::hold_down_n;
use crate::interface::{InterfaceState, VerticalFilter};
use crate::landing::{tether_force, trimmed_capture_pitch, Platform};
use crate::record::{LandingRecord, Outcome, TracePhase, TraceRow};
use crate::scenario::{LandingInputs, Seeds};
use crate::sync::{plan_stroke, predict_window, run_config, StrokePlan, Tracker, REPLAN_LEAD_S};

/// Two instants closer than this are the same grid point [s] (a master's
/// communication points carry rounding; far below any coupling step).
const GRID_EPS_S: f64 = 1e-9;

/// Largest coupling step [`LandingController::control`] accepts [s]: well
/// above the landing's own steps (≤ 0.05 s, [`crate::Coupling`]); a caller
/// with longer communication steps uses
/// [`LandingController::advance_held`], which divides them.
pub const MAX_CONTROL_STEP_S: f64 = 1.0;

/// `h` finite in (0, [`MAX_CONTROL_STEP_S`]] (NaN, negative or huge steps
/// are refused before they reach the actuators or the deck sampler; review
/// 3, finding 5).
#[inline]
fn check_step(h: f64) -> Result<(), OffshoreError> {
    if h.is_finite() && h > 0.0 && h <= MAX_CONTROL_STEP_S {
        Ok(())
    } else {
        Err(bad_step(h))
    }
}

#[cold]
#[inline(never)]
fn bad_step(h: f64) -> OffshoreError {
    OffshoreError::input(
        "h",
        crate::error::Shown(h),
        &format!("(0, {MAX_CONTROL_STEP_S}] s"),
    )
}

/// Every component finite, else an input error naming `field`.
#[cold]
#[inline(never)]
fn finite_input(field: &str, v: &[f64]) -> Result<(), OffshoreError> {
    match v.iter().find(|x| !x.is_finite()) {
        None => Ok(()),
        Some(x) => Err(OffshoreError::input(
            field,
            crate::error::Shown(*x),
            "finite",
        )),
    }
}

/// Every component finite (branch-free: x·0 is 0 for finite x, NaN for ±∞
/// and NaN, so the sum is 0 only when all are finite); the fast path of the
/// checks above, [`finite_input`] names the field when it fails.
#[inline]
fn all_finite<const N: usize>(v: &[f64; N]) -> bool {
    v.iter().fold(0.0, |s, x| s + x * 0.0) == 0.0
}

/// How long after a wave-off the climb-away clearance is watched [s] (assumed:
/// the aircraft is well ahead of the decelerating carriage by then).
pub const WAVE_OFF_WATCH_S: f64 = 2.0;
/// Along-track half-length of the cradle over which the aircraft's clearance
/// is taken to the interface point rather than to the rail [m] (assumed).
pub const CRADLE_HALF_LENGTH_M: f64 = 1.0;

/// The platform's rigid-body motion at its reference point (frame A axes,
/// wave_motion's [`RigidMotion`]: displacement, velocity and acceleration of
/// surge, sway, heave [m], roll, pitch, yaw [rad]) at landing time `t` [s].
pub trait RigidMotionSource {
    /// The motion at landing time `t` [s].
    fn rigid(&mut self, t: f64) -> RigidMotion;
}

impl RigidMotionSource for DeckSampler {
    fn rigid(&mut self, t: f64) -> RigidMotion {
        DeckSampler::rigid(self, t)
    }
}

/// The rigid motion a co-simulation master passes at its communication
/// points: the latest (`t0`, `at_t0`) extrapolated to later `t` with its
/// velocity and acceleration (second-order Taylor: disp + vel τ + ½ acc τ²,
/// vel + acc τ, acc held; τ = t − t0; error O(jerk τ³) in displacement), and
/// an earlier `t` between two communication points of the last
/// [`MOTION_HISTORY_S`] interpolated by the quintic Hermite interpolant of
/// the two (as the landing's deck sampler interpolates its nodes; error
/// O(H⁶) for communication step H). The carriage's inputs are taken at the
/// middle of its step, up to half a rail step before the latest
/// communication point (docs/fmi-layer.md).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ExtrapolatedMotion {
    /// Time the latest motion was given [s].
    pub t0: f64,
    /// The motion at `t0`.
    pub at_t0: RigidMotion,
    /// The earlier communication points (ascending, within
    /// [`MOTION_HISTORY_S`] of `t0`); `given`: `at_t0` was passed (not the default).
    past: Vec<(f64, RigidMotion)>,
    given: bool,
}

/// How far back [`ExtrapolatedMotion`] keeps communication points [s]: the
/// longest rail step (`coupling.dt_rail_s` ≤ 0.1 s; the carriage's mid-step
/// inputs are at most half of it before its step's end), so they are
/// interpolated whenever a communication point lies between them and the
/// step's end.
pub const MOTION_HISTORY_S: f64 = 0.1;

/// Most communication points [`ExtrapolatedMotion`] keeps (0.1 s at 0.1 ms;
/// the controller is cloned once per communication step).
const MOTION_HISTORY_MAX: usize = 1000;

impl ExtrapolatedMotion {
    /// The motion `m` known at `t0` alone (no earlier communication points).
    pub fn at(t0: f64, m: RigidMotion) -> Self {
        let mut s = Self::default();
        s.give(t0, m);
        s
    }

    /// The motion `m` given at `t0` (the previous one, if later than
    /// [`MOTION_HISTORY_S`] before `t0` and earlier than `t0`, is kept for
    /// interpolation).
    pub fn give(&mut self, t0: f64, m: RigidMotion) {
        if self.given && self.t0 < t0 - 1e-12 {
            self.past.push((self.t0, self.at_t0));
        }
        let keep_from = t0 - MOTION_HISTORY_S;
        let drop = self.past.iter().take_while(|p| p.0 < keep_from).count();
        let drop = drop.max(self.past.len().saturating_sub(MOTION_HISTORY_MAX));
        self.past.drain(..drop);
        if !self.given || self.t0 > t0 {
            self.past.clear();
        }
        self.t0 = t0;
        self.at_t0 = m;
        self.given = true;
    }
}

impl RigidMotionSource for ExtrapolatedMotion {
    fn rigid(&mut self, t: f64) -> RigidMotion {
        if t < self.t0 {
            // between two kept communication points: interpolated
            let k = self.past.partition_point(|p| p.0 <= t);
            if k > 0 {
                let a = self.past[k - 1];
                let b = self.past.get(k).copied().unwrap_or((self.t0, self.at_t0));
                let h = b.0 - a.0;
                if h > 0.0 {
                    return crate::deck::hermite5_between(&a.1, &b.1, h, (t - a.0) / h);
                }
            }
        }
        taylor2(&self.at_t0, t - self.t0)
    }
}

/// The rigid motion `m` extrapolated by `tau` [s] to second order:
/// disp + vel τ + ½ acc τ², vel + acc τ, acc held (error O(jerk τ³) in
/// displacement).
fn taylor2(m: &RigidMotion, tau: f64) -> RigidMotion {
    let mut out = *m;
    for i in 0..6 {
        out.disp[i] = m.disp[i] + tau * (m.vel[i] + 0.5 * tau * m.acc[i]);
        out.vel[i] = m.vel[i] + tau * m.acc[i];
    }
    out
}

/// The air velocity field the controller needs [m/s, frame A]: the planner
/// takes minus its x at frame A's origin at `t` as the headwind, the carriage
/// minus its x at the interface point.
pub trait AirVelocity {
    /// Air velocity at time `t` [s] and position `pos` [m], frame A.
    fn velocity_at(&self, t: f64, pos: &Vector3<f64>) -> Vector3<f64>;
}

impl AirVelocity for Wind {
    fn velocity_at(&self, t: f64, pos: &Vector3<f64>) -> Vector3<f64> {
        Wind::velocity_at(self, t, pos)
    }
}

/// A navigation fix as the synchronisation uses it: the latest available
/// measurement extrapolated over its age with its velocity (frame A).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NavFix {
    /// Measured position, extrapolated to the step's start [m].
    pub pos: Vector3<f64>,
    /// Measured ground velocity [m/s].
    pub vel: Vector3<f64>,
    /// Measured heading [rad].
    pub yaw: f64,
    /// Time the measurement was taken (landing time) [s].
    pub t_sample: f64,
}

impl NavFix {
    /// Every component finite.
    #[inline]
    pub fn check(&self) -> Result<(), OffshoreError> {
        let (p, v) = (&self.pos, &self.vel);
        if all_finite(&[p.x, p.y, p.z, v.x, v.y, v.z, self.yaw, self.t_sample]) {
            return Ok(());
        }
        finite_input("fix.pos", self.pos.as_slice())?;
        finite_input("fix.vel", self.vel.as_slice())?;
        finite_input("fix.yaw", &[self.yaw, self.t_sample])
    }

    /// The same fix `dt` [s] later: the position extrapolated with the
    /// measured velocity (velocity, heading and sample time unchanged).
    pub fn advanced(self, dt: f64) -> Self {
        Self {
            pos: self.pos + self.vel * dt,
            ..self
        }
    }

    /// The fix at `t` from a navigation measurement (extrapolated over its age).
    pub fn at(m: &elektrail_aircraft::NavMeasurement, t: f64) -> Self {
        Self {
            pos: m.pos + m.vel * (t - m.t_sample),
            vel: m.vel,
            yaw: m.yaw,
            t_sample: m.t_sample,
        }
    }
}

/// The aircraft's true state as the controller needs it (frame A): the
/// reference point's position [m] and ground velocity [m/s], roll, pitch,
/// yaw [rad] (elektrail-aircraft's conventions).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AircraftSample {
    pub pos: Vector3<f64>,
    pub vel: Vector3<f64>,
    pub roll: f64,
    pub pitch: f64,
    pub yaw: f64,
}

impl AircraftSample {
    /// Every component finite (a NaN would make the margins NaN, which never
    /// count as failing).
    #[inline]
    pub fn check(&self) -> Result<(), OffshoreError> {
        let (p, v) = (&self.pos, &self.vel);
        if all_finite(&[
            p.x, p.y, p.z, v.x, v.y, v.z, self.roll, self.pitch, self.yaw,
        ]) {
            return Ok(());
        }
        finite_input("aircraft.pos", self.pos.as_slice())?;
        finite_input("aircraft.vel", self.vel.as_slice())?;
        finite_input("aircraft.attitude", &[self.roll, self.pitch, self.yaw])
    }
}

impl From<&AircraftState> for AircraftSample {
    fn from(s: &AircraftState) -> Self {
        Self {
            pos: s.pos,
            vel: s.vel,
            roll: s.roll,
            pitch: s.pitch,
            yaw: s.yaw,
        }
    }
}

/// What the aircraft has to do after a step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepEvents {
    /// The aircraft was captured at the step's end: the carriage carries it
    /// from now on (the caller keeps a free copy flying, the "shadow", for
    /// the window's bookkeeping, until [`LandingController::window_open`] is false).
    pub captured: bool,
    /// The window closed without a capture at the step's end: wave off.
    pub wave_off: bool,
}

/// Quantities of the interface at one instant (actuators included), frame A.
#[derive(Clone, Copy, Debug, Default)]
struct InterfaceNow {
    pos: Vector3<f64>,
    vel: Vector3<f64>,
    yaw: f64,
    pitch_ac: f64,
    roll: f64,
}

fn interface_now(d: &DeckPoint, ifs: &InterfaceState, cradle_pitch: f64) -> InterfaceNow {
    InterfaceNow {
        pos: Vector3::new(
            d.pos[0],
            d.pos[1] + ifs.lateral.pos,
            d.pos[2] + ifs.vertical.pos,
        ),
        vel: Vector3::new(
            d.vel[0],
            d.vel[1] + ifs.lateral.rate,
            d.vel[2] + ifs.vertical.rate,
        ),
        yaw: d.yaw + ifs.yaw.pos,
        // aircraft convention (nose up > 0); positive rail pitch lowers the +x end
        pitch_ac: cradle_pitch - d.rail.pitch_rad,
        roll: d.rail.roll_rad,
    }
}

fn relative(s: &AircraftSample, i: &InterfaceNow, capture_height: f64) -> Relative {
    Relative {
        dx_m: s.pos.x - i.pos.x,
        dy_m: s.pos.y - i.pos.y,
        dvx_m_s: s.vel.x - i.vel.x,
        sink_rate_m_s: -(s.vel.z - i.vel.z),
        dz_m: s.pos.z - capture_height - i.pos.z,
        dyaw_rad: wrap_pi(s.yaw - i.yaw),
        dpitch_rad: s.pitch - i.pitch_ac,
        droll_rad: s.roll - i.roll,
    }
}

/// The state at the start of a step of the landing's grid that the whole
/// grid step uses ([`LandingController::control`]): in `land` every step is
/// a grid step; a master's communication points cut grid steps, and the cut
/// steps use these values instead of their own, so the carriage, the motor
/// command and the actuators see what `land` sees.
#[derive(Clone, Copy, Debug, Default)]
struct GridStart {
    fine: bool,
    after_window: bool,
    attached: bool,
    /// The carriage's run existed at the grid step's start (else `dk` is no
    /// deck at a carriage: the release lies inside this grid step).
    running: bool,
    dk: DeckPoint,
    ifs: InterfaceState,
    ifn: InterfaceNow,
    meas: Option<(Vector3<f64>, Vector3<f64>)>,
    yaw_m: f64,
}

/// Window bookkeeping: when each criterion first failed, how long all held,
/// the best instant.
#[derive(Clone, Debug)]
struct WindowJudge {
    first_fail: [Option<f64>; 8],
    first_fail_margin: [f64; 8],
    /// The relative state at each criterion's first failure.
    first_fail_rel: [Relative; 8],
    all_held_s: f64,
    best: Option<(f64, Relative)>,
}

impl WindowJudge {
    fn new() -> Self {
        Self {
            first_fail: [None; 8],
            first_fail_margin: [0.0; 8],
            first_fail_rel: [Relative::default(); 8],
            all_held_s: 0.0,
            best: None,
        }
    }
    fn note(&mut self, t: f64, h: f64, rel: &Relative, tol: &crate::Tolerances) -> bool {
        let m = rel.margins(tol);
        let worst = m.iter().copied().fold(f64::INFINITY, f64::min);
        for (i, &mi) in m.iter().enumerate() {
            if mi < 0.0 && self.first_fail[i].is_none() {
                self.first_fail[i] = Some(t);
                self.first_fail_margin[i] = mi;
                self.first_fail_rel[i] = *rel;
            }
        }
        if self.best.as_ref().is_none_or(|(w, _)| worst > *w) {
            self.best = Some((worst, *rel));
        }
        let ok = worst >= 0.0;
        if ok {
            self.all_held_s += h;
        }
        ok
    }
    /// The relative state at the first failure of the first criterion to fail.
    fn at_first_failure(&self) -> Option<Relative> {
        let (_, c) = self.first_failed()?;
        let i = Criterion::CAPTURE.iter().position(|k| *k == c)?;
        Some(self.first_fail_rel[i])
    }
    /// First capture criterion to fail: earliest time, then lowest margin.
    fn first_failed(&self) -> Option<(f64, Criterion)> {
        let mut best: Option<(f64, f64, Criterion)> = None;
        for i in 0..8 {
            if let Some(t) = self.first_fail[i] {
                let cand = (t, self.first_fail_margin[i], Criterion::CAPTURE[i]);
                if best.is_none_or(|b| (cand.0, cand.1) < (b.0, b.1)) {
                    best = Some(cand);
                }
            }
        }
        best.map(|b| (b.0, b.2))
    }
}

fn trace_phase(run: Option<&Run>) -> TracePhase {
    match run.map(|r| r.phase) {
        None => TracePhase::Approach,
        Some(RunPhase::BllsAcceleration | RunPhase::MotorAcceleration) => TracePhase::Stroke,
        Some(RunPhase::Synchronisation) => TracePhase::Window,
        Some(RunPhase::Cruise) => TracePhase::Cruise,
        Some(RunPhase::BllsDeceleration) => TracePhase::Deceleration,
        Some(RunPhase::Stopped | RunPhase::Failed) => TracePhase::Stopped,
    }
}

/// Where and when the carriage read the air at its last advance (the
/// advance's midpoint, [`LandingController::carriage_air`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CarriageAir {
    /// The instant read [s] (the midpoint of the carriage's advance).
    pub t_s: f64,
    /// The interface point then (frame A) [m].
    pub pos: Vector3<f64>,
    /// Its velocity (frame A) [m/s].
    pub vel: Vector3<f64>,
    /// The air velocity read there (frame A) [m/s]; the carriage's headwind
    /// is minus its x.
    pub air: Vector3<f64>,
}

impl CarriageAir {
    /// The airspeed [m/s] and height (frame A) [m] of an aircraft carried at
    /// the interface point: what its turbulence samples are drawn with once
    /// no free aircraft flies (`land` after the window with the aircraft on).
    pub fn carried_airspeed_and_height(&self) -> (f64, f64) {
        ((self.vel - self.air).norm(), self.pos.z)
    }
}

/// The steppable landing controller (module docs). `S` is where the
/// platform's rigid motion comes from: the landing's [`DeckSampler`]
/// (synthesised from the sea and the seed), or [`ExtrapolatedMotion`] /
/// any other source (an FMU's inputs).
#[derive(Clone)]
pub struct LandingController<S: RigidMotionSource = DeckSampler> {
    inp: LandingInputs,
    seed: u64,
    seeds: Seeds,
    fg: FixedGround,
    x_br_i: f64,
    rail_length: f64,
    ode_tol: OdeTolerances,
    plat: Platform<S>,
    cradle_pitch: f64,
    tracker: Tracker,
    ifs: InterfaceState,
    vfilt: VerticalFilter,
    judge: WindowJudge,
    want_trace: bool,
    /// A copy of the landing's platform taken before anything sampled it:
    /// the deck of the trace rows before the release ([`Self::trace_row`];
    /// `land_with_trace` only). The landing's own sampler is never asked for
    /// them — its node recurrence starts at its first use, so an earlier
    /// sample would move that start and could change the record by
    /// round-off; this copy's nodes are its own.
    trace_deck: Option<Box<Platform<DeckSampler>>>,

    /// Time of the last completed step [s].
    t: f64,
    run: Option<Run>,
    plan: Option<StrokePlan>,
    release_time: Option<f64>,
    window_start: Option<f64>,
    capture: Option<(f64, Relative)>,
    waved_off: bool,
    peak_uav: f64,
    peak_car: f64,
    t_uav_over: Option<f64>,
    t_car_over: Option<f64>,
    t_rail_over: Option<f64>,
    hold_down: f64,
    peak_strain: f64,
    tether_x_at_capture: f64,
    no_plan_reason: Option<Criterion>,
    wave_off_t: Option<f64>,
    wave_off_clearance: Option<f64>,
    replanned: bool,
    /// Fine steps from shortly before the predicted window start
    /// ([`crate::Coupling::fine_lead_s`] before it) to its end.
    fine_from: f64,

    /// The landing's own step grid ([`Self::step_size`] from each grid point):
    /// the current grid step's start, length and end [s]. `land` steps on it;
    /// a master's communication points cut its steps, and the release
    /// planning and the judgement happen on it only (module docs).
    grid_start: f64,
    grid_h: f64,
    grid_next: f64,
    /// The release located inside the current grid step, not yet reached by
    /// a cut step: its instant [s] and the planned v_sync [m/s].
    pending_release: Option<(f64, f64)>,
    /// Of the current step (set by [`Self::control`]): its length, whether
    /// it is after the window, the platform's motion at its start.
    h: f64,
    after_window: bool,
    /// The carriage carried the aircraft at the current step's start.
    attached0: bool,
    rm: Option<RigidMotion>,
    /// The last navigation fix used and the time it was extrapolated to.
    last_fix: Option<(NavFix, f64)>,
    /// What the current grid step's start decided (a cut step inside it
    /// uses these, so that communication points move no decision).
    grid0: GridStart,
    /// The carriage's inputs at its last advance (for outputs).
    carriage_inputs: Inputs,
    /// Where and when the carriage read the air at its last advance.
    carriage_air: Option<CarriageAir>,
    /// At the last judged instant: the deck at the carriage and the interface.
    dk1: DeckPoint,
    ifn1: InterfaceNow,
    /// `dk1`/`ifn1` were sampled at the last judged instant (after the window
    /// the deck is sampled only when tracing; else they are not known).
    deck_known: bool,
}

impl LandingController<DeckSampler> {
    /// The controller of `land(inp, seed)`: the platform's motion synthesised
    /// from `inp.sea` with the sea stream of `Seeds::split(seed)`. `want_trace`
    /// only adds the deck evaluations a trace needs (same results).
    pub fn new(inp: LandingInputs, seed: u64, want_trace: bool) -> Result<Self, OffshoreError> {
        inp.validate()?;
        let seeds = Seeds::split(seed);
        let fg = fixed_ground(&inp.params)?;
        let plat = Platform::new(
            inp.sea.as_ref(),
            &seeds,
            inp.t_sea_start_s,
            inp.coupling.deck_node_s,
            fg.x_capture,
            inp.interface.height_m,
        )?;
        let trace_deck = (want_trace && inp.sea.is_some()).then(|| Box::new(plat.clone()));
        let mut c = Self::build(inp, seed, seeds, fg, plat, want_trace)?;
        c.trace_deck = trace_deck;
        Ok(c)
    }
}

impl<S: RigidMotionSource> LandingController<S> {
    /// A controller whose platform motion comes from `source` (e.g. an FMU's
    /// inputs) with the rail at `rail` in platform axes (`inp.sea` is not
    /// used: the sea is wherever the motion comes from).
    pub fn with_motion_source(
        inp: LandingInputs,
        seed: u64,
        source: S,
        rail: wave_motion::RailConfig,
    ) -> Result<Self, OffshoreError> {
        inp.validate()?;
        let seeds = Seeds::split(seed);
        let fg = fixed_ground(&inp.params)?;
        rail.validate()
            .map_err(|e| OffshoreError::Sea(e.to_string()))?;
        let plat = Platform::with_source(source, rail, fg.x_capture, inp.interface.height_m);
        Self::build(inp, seed, seeds, fg, plat, false)
    }

    /// Sample the deck after the window too, so that [`Self::trace_row`]
    /// gives the deck, the interface and the relative quantities there (off
    /// by default for [`Self::with_motion_source`]: the record does not need
    /// them; [`LandingController::new`] takes it as an argument). Does not
    /// change the record.
    pub fn with_trace(mut self, on: bool) -> Self {
        self.want_trace = on;
        self
    }

    fn build(
        inp: LandingInputs,
        seed: u64,
        seeds: Seeds,
        fg: FixedGround,
        plat: Platform<S>,
        want_trace: bool,
    ) -> Result<Self, OffshoreError> {
        let c = inp.coupling;
        let x_br_i = inp.x_br_i.unwrap_or(fg.x_br_i);
        let rail_length = inp.rail_length_m.unwrap_or(fg.system_length_m);
        let ode_tol = OdeTolerances {
            rtol: c.rtol,
            atol: c.rtol,
            h_max: c.dt_rail_s,
            ..OdeTolerances::default()
        };
        let cradle_pitch = match inp.interface.cradle_pitch_rad {
            Some(v) => v,
            None => trimmed_capture_pitch(&inp.approach.aircraft, &inp.approach.autopilot)?,
        };
        let peak_strain = inp.params.e_i;
        Ok(Self {
            seed,
            seeds,
            fg,
            x_br_i,
            rail_length,
            ode_tol,
            plat,
            cradle_pitch,
            tracker: Tracker::default(),
            ifs: InterfaceState::default(),
            vfilt: VerticalFilter::default(),
            judge: WindowJudge::new(),
            want_trace,
            trace_deck: None,
            t: 0.0,
            run: None,
            plan: None,
            release_time: None,
            window_start: None,
            capture: None,
            waved_off: false,
            peak_uav: 0.0,
            peak_car: 0.0,
            t_uav_over: None,
            t_car_over: None,
            t_rail_over: None,
            hold_down: 0.0,
            peak_strain,
            tether_x_at_capture: 0.0,
            no_plan_reason: None,
            wave_off_t: None,
            wave_off_clearance: None,
            replanned: false,
            fine_from: f64::INFINITY,
            grid_start: 0.0,
            grid_h: 0.0,
            grid_next: 0.0,
            pending_release: None,
            h: 0.0,
            after_window: false,
            attached0: false,
            rm: None,
            last_fix: None,
            grid0: GridStart::default(),
            carriage_inputs: Inputs::default(),
            carriage_air: None,
            dk1: DeckPoint::default(),
            deck_known: false,
            ifn1: InterfaceNow::default(),
            inp,
        })
    }

    /// The inputs the controller was built with.
    pub fn inputs(&self) -> &LandingInputs {
        &self.inp
    }

    /// Time of the last completed step [s] (0 at the start).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The platform's motion source, to be changed before the next step (the
    /// deck answer cached for the last query is forgotten, so the new motion
    /// is the one used at the current time too; review 3, finding 1).
    pub fn motion_source_mut(&mut self) -> &mut S {
        self.plat.source_mut()
    }

    /// The landing's own next coupling step from [`Self::time`] [s]
    /// ([`crate::Coupling`]: the approach step until the release is planned,
    /// the planned step until the fine window steps, the rail step after the
    /// window).
    pub fn step_size(&self) -> f64 {
        self.inp.coupling.step_at(self.t, &self.schedule())
    }

    /// Where the landing is in its step schedule at [`Self::time`] (what
    /// [`Self::step_size`] depends on besides the time; ElektRail.fmu outputs
    /// it so that UavApproach.fmu steps its aircraft on this grid).
    pub fn schedule(&self) -> crate::scenario::StepSchedule {
        crate::scenario::StepSchedule {
            planned: self.plan.is_some(),
            fine_from_s: self.fine_from,
            window_end_s: self.run.as_ref().map_or(f64::INFINITY, |r| r.t_sync_end),
        }
    }

    /// The carriage carries the aircraft (captured).
    pub fn attached(&self) -> bool {
        self.run.as_ref().is_some_and(|r| r.uav_attached)
    }

    /// The carriage has stopped (or failed): nothing more to step.
    pub fn is_finished(&self) -> bool {
        self.run.as_ref().is_some_and(|r| r.is_finished())
    }

    /// The landing cannot go on (no stroke plan reaches the window): the
    /// record is final.
    pub fn aborted(&self) -> bool {
        self.no_plan_reason.is_some()
    }

    /// The capture window is open at the last judged instant.
    pub fn window_open(&self) -> bool {
        self.run
            .as_ref()
            .is_some_and(|r| self.window_start.is_some() && self.t <= r.t_sync_end + 1e-12)
    }

    /// The tether's force on a free aircraft at `pos`, `vel` at the current
    /// step's start (zero when slack), anchored at the deck point
    /// `inp.tether_anchor` moving with the platform at that instant (its
    /// position and velocity from the platform's rigid motion at t, also on
    /// the approach before the release and after the window).
    pub fn tether_force_on(&mut self, pos: &Vector3<f64>, vel: &Vector3<f64>) -> Vector3<f64> {
        if matches!(self.inp.tether, TetherLaw::Slack) {
            return Vector3::zeros();
        }
        // before the release and after the window the step has not asked for
        // the deck at the carriage: the platform's motion at t all the same
        let rm = match self.rm {
            Some(m) => m,
            None => self.plat.sampler.rigid(self.t),
        };
        let rm = Some(rm);
        tether_force(
            &self.inp.tether,
            &self.plat,
            rm.as_ref(),
            &self.inp.tether_anchor,
            pos,
            vel,
        )
    }

    /// One coupling step `t → t + h` with all its inputs: [`Self::control`]
    /// then [`Self::judge`]. `aircraft` is the true state at `t + h` of the
    /// free aircraft (after a capture: the shadow that keeps flying; `None`
    /// once there is none). Returns `None` when the landing is aborted.
    pub fn step(
        &mut self,
        h: f64,
        fix: Option<NavFix>,
        air: &impl AirVelocity,
        aircraft: Option<&AircraftSample>,
    ) -> Result<Option<StepEvents>, OffshoreError> {
        if !self.control(h, fix, air)? {
            return Ok(None);
        }
        self.judge(aircraft, aircraft).map(Some)
    }

    /// The first half of a step `t → t + h` (`t` = [`Self::time`]): the
    /// release planning, the carriage and the actuators, from the navigation
    /// fix at `t` and the air (at `t` for the planning, at the midpoint of
    /// the carriage's advance, before `t + h`, for the carriage: `air` must
    /// know it, [`Self::carriage_air`]). `false`: the landing is aborted (no
    /// stroke plan) and must not be stepped further. The caller then advances
    /// the aircraft over the same step and calls [`Self::judge`].
    pub fn control(
        &mut self,
        h: f64,
        fix: Option<NavFix>,
        air: &impl AirVelocity,
    ) -> Result<bool, OffshoreError> {
        check_step(h)?;
        if let Some(f) = &fix {
            f.check()?;
        }
        let t = self.t;
        // a grid point: the landing's own step starts here (always in `land`)
        let on_grid = t >= self.grid_next - GRID_EPS_S;
        if on_grid {
            self.grid_start = t;
            self.grid_h = self.step_size();
            self.grid_next = t + self.grid_h;
        }
        let (hg, t1g) = (self.grid_h, self.grid_next);
        let c = self.inp.coupling;
        let p = &self.inp.params;
        let ap = &self.inp.approach.autopilot;
        let fg = &self.fg;
        let (x_br_i, ode_tol) = (self.x_br_i, self.ode_tol);
        let cradle_pitch = self.cradle_pitch;
        let plat = &mut self.plat;
        let window_end = self.run.as_ref().map_or(f64::INFINITY, |r| r.t_sync_end);
        let fine = t >= self.fine_from - 1e-12 && t < window_end - 1e-12;
        // after the window only the carriage (and a waved-off aircraft) go on
        let after_window = t >= window_end - 1e-12;
        let t1 = t + h;
        self.h = h;
        self.after_window = after_window;

        // --- the deck at the carriage (extrapolated to t), the interface, the wind ---
        let attached = self.run.as_ref().is_some_and(|r| r.uav_attached);
        self.attached0 = attached;
        let (rm, dk) = match self.run.as_ref() {
            Some(r) if !after_window => {
                let (m, d) = plat.at(t, r.y[0] + r.y[1] * (t - r.t), r.y[1]);
                (Some(m), d)
            }
            _ => (None, DeckPoint::default()),
        };
        self.rm = rm;
        let ifs = &mut self.ifs;
        let ifn = interface_now(&dk, ifs, cradle_pitch);
        // latest measurement, extrapolated over its age (latency compensation);
        // after a capture only samples taken up to the capture count (the
        // landing's sensor measures no carried aircraft: its last sample goes
        // on being extrapolated), so a sensor that keeps measuring the free
        // aircraft (UavApproach.fmu) gives the same fix
        let fix = match (fix, self.capture) {
            (Some(f), Some((t_c, _))) if f.t_sample > t_c => {
                self.last_fix.map(|(g, t_g)| g.advanced(t - t_g))
            }
            _ => fix,
        };
        if let Some(f) = fix {
            self.last_fix = Some((f, t));
        }
        let meas = fix.map(|m| (m.pos, m.vel));
        let yaw_m = fix.map_or(0.0, |m| m.yaw);
        if on_grid {
            self.grid0 = GridStart {
                fine,
                after_window,
                attached,
                running: self.run.is_some(),
                dk,
                ifs: *ifs,
                ifn,
                meas,
                yaw_m,
            };
        }
        let g0 = self.grid0;
        self.after_window = g0.after_window;
        let ifs = &mut self.ifs;

        // --- release planning (from the measured track and the deck at
        // planning time; release law in crate::sync) ---
        if self.run.is_none() && on_grid && self.pending_release.is_none() {
            if let Some((xm, vm)) = meas {
                if vm.x > 1.0 {
                    let plan_for = |v_sync: f64| {
                        let hw = -air.velocity_at(t, &Vector3::zeros()).x;
                        let cfg = run_config(p, x_br_i, v_sync.clamp(5.0, 40.0), ode_tol);
                        plan_stroke(&cfg, hw)
                    };
                    if self.plan.is_none() && -xm.x / vm.x < crate::scenario::PLAN_LEAD_S {
                        // first plan: v_sync = the measured ground speed
                        match plan_for(vm.x) {
                            Ok(pl) => self.plan = Some(pl),
                            Err(_) => self.no_plan_reason = Some(Criterion::StrokeUnreachable),
                        }
                    }
                    if let Some(pl) = self.plan {
                        let predict = |plat: &mut Platform<S>, pl: &StrokePlan| {
                            let x_a = pl.x_sync_m - fg.x_capture;
                            let (_, d) = plat.at(t, pl.x_sync_m, 0.0);
                            predict_window(x_a, d.pos[0] - x_a, d.vel[0], d.acc[0], xm.x, vm.x)
                        };
                        let mut pl = pl;
                        let mut pred = predict(plat, &pl);
                        if let (false, Some(w)) = (self.replanned, pred) {
                            if w.tau_s - pl.t_stroke_s < REPLAN_LEAD_S + hg {
                                // final plan: the deck-corrected rail-relative target
                                self.replanned = true;
                                match plan_for(vm.x - w.delta_dot_at_window) {
                                    Ok(p2) => {
                                        pl = p2;
                                        self.plan = Some(p2);
                                        pred = predict(plat, &pl);
                                    }
                                    Err(_) => {
                                        self.no_plan_reason = Some(Criterion::StrokeUnreachable)
                                    }
                                }
                            }
                        }
                        match pred {
                            Some(w) if self.no_plan_reason.is_none() => {
                                let t_rel = t + w.tau_s - pl.t_stroke_s;
                                if self.replanned && t_rel < t1g {
                                    self.pending_release = Some((t_rel.max(t), pl.v_sync));
                                }
                            }
                            Some(_) => {}
                            None => self.no_plan_reason = Some(Criterion::NeverSynchronised),
                        }
                    }
                }
            }
            if self.no_plan_reason.is_some() {
                return Ok(false);
            }
        }
        // the release, once the step that contains it is reached
        if let Some((t0, v_sync)) = self.pending_release {
            if t0 < t1 {
                let cfg = run_config(p, x_br_i, v_sync, ode_tol);
                let mut r = Run::new_at(cfg, t0).map_err(OffshoreError::model)?;
                r.caller_captures = true;
                r.carry_step = true;
                self.release_time = Some(t0);
                let t_stroke = self.plan.map_or(0.0, |pl| pl.t_stroke_s);
                self.fine_from = t0 + t_stroke - c.fine_lead_s();
                self.run = Some(r);
                self.pending_release = None;
            }
        }

        // --- the carriage: every dt_rail (every step in the window), inputs at
        // the interval's midpoint (second-order accurate hold) ---
        if let Some(r) = self.run.as_mut() {
            let span = t1 - r.t;
            // spans ≤ dt_rail: advance now if the next step would exceed it
            // outside the window only at the end of a step of the landing's
            // grid, with the grid's step (a master's communication points cut
            // grid steps but do not move the carriage's steps; in `land`
            // every step is a grid step)
            let grid_end = t1 >= t1g - GRID_EPS_S;
            if grid_end && (g0.fine || span >= c.dt_rail_s - 1e-9 || span + hg > c.dt_rail_s + 1e-9)
            {
                let tm = r.t + 0.5 * span;
                let (rmm, dm) = plat.at(tm, r.y[0] + 0.5 * span * r.y[1], r.y[1]);
                let im = interface_now(&dm, &g0.ifs, cradle_pitch);
                let w_if = air.velocity_at(tm, &im.pos);
                self.carriage_air = Some(CarriageAir {
                    t_s: tm,
                    pos: im.pos,
                    vel: im.vel,
                    air: w_if,
                });
                let mut env = Environment {
                    pitch: dm.rail.pitch_rad,
                    accel_along: dm.rail.accel_along,
                    accel_normal: dm.rail.accel_normal,
                    headwind: -w_if.x,
                };
                let mut inputs = Inputs {
                    env,
                    ..Inputs::default()
                };
                if r.uav_attached {
                    let f = tether_force(
                        &self.inp.tether,
                        plat,
                        Some(&rmm),
                        &self.inp.tether_anchor,
                        &im.pos,
                        &im.vel,
                    );
                    if f.x != 0.0 {
                        let mg = r.spec(&inputs).group.mass(p);
                        env.accel_along -= f.x / mg; // as an equivalent frame acceleration
                        inputs.env = env;
                    }
                }
                if r.phase == RunPhase::Synchronisation {
                    if let Some((xm, vm)) = g0.meas {
                        inputs.motor_external = true;
                        inputs.motor_force_cmd = self.tracker.force(
                            r,
                            &inputs,
                            xm.x - g0.ifn.pos.x,
                            vm.x - g0.ifn.vel.x,
                        );
                    }
                }
                let before = r.phase;
                self.carriage_inputs = inputs;
                r.peak_abs_accel = 0.0;
                r.advance(t1, &inputs).map_err(OffshoreError::model)?;
                // |rail-relative| + |deck's along-rail| acceleration (the tether,
                // passed to the Run as a frame acceleration, is already in the
                // rail-relative one: not counted twice)
                let step_peak = r.peak_abs_accel + dm.rail.accel_along.abs();
                if r.uav_attached {
                    self.peak_uav = self.peak_uav.max(step_peak);
                    if step_peak > p.a_max_uav * (1.0 + 1e-12) && self.t_uav_over.is_none() {
                        self.t_uav_over = Some(t1);
                    }
                } else {
                    self.peak_car = self.peak_car.max(step_peak);
                    if step_peak > p.a_max_carriage * (1.0 + 1e-12) && self.t_car_over.is_none() {
                        self.t_car_over = Some(t1);
                    }
                }
                self.hold_down = self.hold_down.max(hold_down_n(r, &inputs));
                let o = r.outputs(&inputs);
                self.peak_strain = self.peak_strain.max(o.strain);
                if r.y[0] > self.rail_length && self.t_rail_over.is_none() {
                    self.t_rail_over = Some(t1);
                }
                if before != RunPhase::Synchronisation && r.phase == RunPhase::Synchronisation {
                    self.window_start = r
                        .switches
                        .iter()
                        .rev()
                        .find(|s| s.1 == RunPhase::Synchronisation)
                        .map(|s| s.0);
                    self.fine_from = self.fine_from.min(t1);
                }
            }
        }

        // --- actuators: track the measured aircraft while it flies; once per
        // grid step, at its start, over the grid step (a release inside the
        // grid step counts: in `land` it has happened by now) ---
        let released = self.run.is_some() || self.pending_release.is_some();
        if on_grid && released && !g0.attached && !g0.after_window {
            // in the grid step that contains the release the actuators start
            // at the release instant t0, from the deck at the carriage then
            // (waiting at its start, at rest; the platform's motion at the
            // grid start extrapolated to t0 to second order, as a master's
            // motion inside a communication step is, so that ElektRail.fmu
            // asks for no motion beyond its inputs) and the fix extrapolated
            // to t0, over the rest of the grid step: not over the whole grid
            // step against no deck (the grid start had no carriage), which
            // gave the first step a command off by the deck's heave and so a
            // lag of up to one grid step's rate-limited travel (the default
            // schedule's step bias against 5 ms steps, review 7 F6;
            // docs/offshore-landing.md "Numerics")
            let (t_a, dk, meas) = if g0.running {
                (t, g0.dk, g0.meas)
            } else {
                let t0 = self
                    .pending_release
                    .map_or(self.release_time.unwrap_or(t), |p| p.0)
                    .clamp(t, t1g);
                let (m, _) = plat.at(t, self.fg.x_start, 0.0);
                let d = DeckPoint::at(&plat.geom, &taylor2(&m, t0 - t), self.fg.x_start, 0.0);
                (t0, d, g0.meas.map(|(x, v)| (x + v * (t0 - t), v)))
            };
            let (yaw_m, h) = (g0.yaw_m, t1g - t_a);
            if let (Some((xm, vm)), true) = (meas, h > 0.0) {
                let ia = &self.inp.interface;
                // position feedback + measured relative velocity feed-forward
                ifs.lateral
                    .step_ff(&ia.lateral, xm.y - dk.pos[1], vm.y - dk.vel[1], h);
                // vertical: the filtered aircraft height/speed (navigation
                // noise not passed to the servo) against the known deck motion
                let (zf, vzf) = self.vfilt.step(xm.z, vm.z, h);
                ifs.vertical.step_ff(
                    &ia.vertical,
                    zf - ap.capture_height - dk.pos[2],
                    vzf - dk.vel[2],
                    h,
                );
                // yaw: the measured heading (nav sensor, dual-antenna GNSS class)
                ifs.yaw.step(&ia.yaw, wrap_pi(yaw_m - dk.yaw), h);
            }
        }
        Ok(true)
    }

    /// The second half of the step begun by [`Self::control`]: time moves to
    /// `t + h`, where the capture criteria are judged on `subject` (the free
    /// aircraft, or after a capture its shadow; `None` when there is none)
    /// and the wave-off clearance is watched on `free` (the aircraft that
    /// flies on: before a capture the same as `subject`).
    pub fn judge(
        &mut self,
        subject: Option<&AircraftSample>,
        free: Option<&AircraftSample>,
    ) -> Result<StepEvents, OffshoreError> {
        for a in [subject, free].into_iter().flatten() {
            a.check()?;
        }
        let t = self.t + self.h;
        self.t = t;
        let mut ev = StepEvents::default();
        // judged on the landing's grid only (a cut step ends inside a grid step)
        if t < self.grid_next - GRID_EPS_S {
            return Ok(ev);
        }
        let h = self.grid_h;
        let ap = &self.inp.approach.autopilot;
        let tol = self.inp.tolerances;
        let Some(r) = self.run.as_ref() else {
            return Ok(ev);
        };
        let (x1, v1) = (r.y[0] + r.y[1] * (t - r.t), r.y[1]);
        // the deck at t1 is needed in the window (and for the trace) only
        self.deck_known = self.want_trace || !self.after_window;
        let (rm1, dk1) = if self.deck_known {
            self.plat.at(t, x1, v1)
        } else {
            Default::default()
        };
        let ifn1 = interface_now(&dk1, &self.ifs, self.cradle_pitch);
        self.dk1 = dk1;
        self.ifn1 = ifn1;
        let window_open = self.window_start.is_some() && t <= r.t_sync_end + 1e-12;
        if window_open {
            if let Some(s) = subject {
                let rel = relative(s, &ifn1, ap.capture_height);
                let ws = self.window_start.unwrap_or(t - h);
                let overlap = (t.min(r.t_sync_end) - (t - h).max(ws)).max(0.0);
                let ok = self.judge.note(t, overlap, &rel, &tol);
                if ok && self.capture.is_none() && r.phase == RunPhase::Synchronisation {
                    self.capture = Some((t, rel));
                    let v_rel = s.vel.x - (dk1.vel[0] - v1);
                    let f_t = tether_force(
                        &self.inp.tether,
                        &self.plat,
                        Some(&rm1),
                        &self.inp.tether_anchor,
                        &s.pos,
                        &s.vel,
                    );
                    self.tether_x_at_capture = f_t.x;
                    ev.captured = true;
                    let r = self.run.as_mut().expect("run");
                    r.capture_uav(v_rel);
                }
            }
        }
        let r = self.run.as_ref().expect("run");
        if self.window_start.is_some()
            && self.capture.is_none()
            && !self.waved_off
            && t >= r.t_sync_end - 1e-12
        {
            self.waved_off = true;
            ev.wave_off = true;
            if let Some(s) = free {
                self.tether_x_at_capture = tether_force(
                    &self.inp.tether,
                    &self.plat,
                    Some(&rm1),
                    &self.inp.tether_anchor,
                    &s.pos,
                    &s.vel,
                )
                .x;
            }
            self.wave_off_t = Some(t);
        }
        // climb-away clearance after a wave-off (module docs)
        if let Some(s) = free {
            if self
                .wave_off_t
                .is_some_and(|t_wo| t <= t_wo + WAVE_OFF_WATCH_S + 1e-12)
            {
                let r = self.run.as_ref().expect("run");
                let cp_z = s.pos.z - ap.capture_height;
                let (x1, v1) = (r.y[0] + r.y[1] * (t - r.t), r.y[1]);
                let (rm_c, dk_c) = self.plat.at(t, x1, v1);
                let carriage = interface_now(&dk_c, &self.ifs, self.cradle_pitch);
                let c = if (s.pos.x - carriage.pos.x).abs() <= CRADLE_HALF_LENGTH_M {
                    cp_z - carriage.pos.z
                } else {
                    // the rail under the aircraft (interface height below the cradle)
                    let rail = self.plat.point(&rm_c, s.pos.x - carriage.pos.x + x1, 0.0);
                    cp_z - rail.pos[2]
                };
                self.wave_off_clearance =
                    Some(self.wave_off_clearance.map_or(c, |m: f64| m.min(c)));
            }
        }
        Ok(ev)
    }

    /// The trace row at the last judged instant for the free aircraft in
    /// state `s` (after a capture: the interface's position and velocity).
    /// After the window without tracing ([`Self::with_trace`] off) the deck
    /// is not sampled: the deck, interface and relative columns (and the
    /// aircraft's, while it rides the interface) are NaN, not a zero deck
    /// (review 3, finding 4).
    pub fn trace_row(&mut self, s: &AircraftState) -> TraceRow {
        // before the release: the deck at the waiting carriage from the
        // trace's own copy of the platform (at rest without one: fixed
        // ground, or an external motion source)
        let dk0 = match (self.run.is_none(), self.trace_deck.as_mut()) {
            (true, Some(p)) => p.at(self.t, self.fg.x_start, 0.0).1,
            _ => DeckPoint::default(),
        };
        let ap = &self.inp.approach.autopilot;
        match self.run.as_ref() {
            None => row(
                self.t,
                s,
                None,
                &dk0,
                &self.ifs,
                None,
                self.cradle_pitch,
                ap.capture_height,
                self.fg.x_start,
            ),
            Some(r) => {
                // the free aircraft up to and including the capture instant
                let s = if self.attached0 {
                    let mut s = s.clone();
                    s.pos = self.ifn1.pos;
                    s.vel = self.ifn1.vel;
                    s
                } else {
                    s.clone()
                };
                let mut row = row(
                    self.t,
                    &s,
                    Some(r),
                    &self.dk1,
                    &self.ifs,
                    Some(&self.ifn1),
                    self.cradle_pitch,
                    ap.capture_height,
                    self.fg.x_start,
                );
                if !self.deck_known {
                    row.forget_deck(self.attached0);
                }
                row
            }
        }
    }

    /// The landing ran out of time (`coupling.t_max_s`) before the carriage stopped.
    pub fn timed_out(&self) -> bool {
        self.t > self.inp.coupling.t_max_s
    }

    /// The carriage's run (none before the release).
    pub fn run(&self) -> Option<&Run> {
        self.run.as_ref()
    }

    /// The carriage's inputs (deck, headwind, tether, motor) at its last advance.
    pub fn carriage_inputs(&self) -> &Inputs {
        &self.carriage_inputs
    }

    /// Where and when the carriage read the air at its last advance (`None`
    /// before the first): the instant is the advance's midpoint, up to half
    /// an advance's span before the end of the step that advanced it (the
    /// air at that instant must be known when [`Self::control`] runs: `land`
    /// draws the turbulence to the step's end first).
    pub fn carriage_air(&self) -> Option<&CarriageAir> {
        self.carriage_air.as_ref()
    }

    /// The capture time so far [s].
    pub fn capture_time(&self) -> Option<f64> {
        self.capture.map(|c| c.0)
    }

    /// The carriage's position on the rail at its last step [m] (its start
    /// before the release).
    pub fn carriage_x(&self) -> f64 {
        self.run.as_ref().map_or(self.fg.x_start, |r| r.y[0])
    }

    /// The landing's record at the current time (final once
    /// [`Self::is_finished`] or [`Self::aborted`]; before that, the
    /// bookkeeping so far judged as if the landing ended now).
    pub fn record(&self) -> LandingRecord {
        self.record_with(self.inp.clone())
    }

    /// The record, consuming the controller (no copy of the inputs).
    pub fn into_record(self) -> LandingRecord {
        let mut s = self;
        let inp = std::mem::take(&mut s.inp);
        s.record_with(inp)
    }

    fn record_with(&self, inputs: LandingInputs) -> LandingRecord {
        let p = &inputs.params;
        let tol = inputs.tolerances;
        let t = self.t;
        let fg = &self.fg;
        let rail_length = self.rail_length;
        let judge = &self.judge;
        let capture = self.capture;
        let window_start = self.window_start;
        let mut peak_strain = self.peak_strain;
        let (peak_uav, peak_car) = (self.peak_uav, self.peak_car);
        let r = self.run.as_ref();
        let stop_x = r.map_or(fg.x_start, |r| r.y[0]);
        let finished_ok = r.is_some_and(|r| r.phase == RunPhase::Stopped);
        let cord_failed = r.is_some_and(|r| r.phase == RunPhase::Failed) && {
            let rr = r.expect("run");
            rr.y[1].abs() > 1e-6 || peak_strain >= p.e_max * (1.0 - 1e-9)
        };
        if let Some(r) = r {
            if r.phase == RunPhase::Stopped && r.y[0] > self.x_br_i {
                let e = cord::x_e(r.y[0] - self.x_br_i) / p.bls_dec.b0;
                peak_strain = peak_strain.max(e);
            }
        }
        let blls = |ph: RunPhase| {
            r.map_or(0.0, |r| {
                r.phase_work
                    .iter()
                    .filter(|w| w.0 == ph)
                    .map(|w| w.1[0])
                    .sum::<f64>()
            })
        };
        let best = judge.best.map(|b| b.1).unwrap_or_default();
        let at_cap = capture.map(|c| c.1);
        let shown = at_cap.unwrap_or(best);
        // capture margins: at the capture instant; for a wave-off at the instant
        // the first criterion to fail first failed (so its margin is < 0)
        let judged = at_cap.or_else(|| judge.at_first_failure()).unwrap_or(best);
        let mut margins = BTreeMap::new();
        let mv = judged.margins(&tol);
        for (i, cr) in Criterion::CAPTURE.iter().enumerate() {
            margins.insert(
                cr.key().to_string(),
                if window_start.is_some() {
                    mv[i]
                } else {
                    f64::NEG_INFINITY
                },
            );
        }
        margins.insert(
            Criterion::StopWithinRail.key().into(),
            margin(stop_x, rail_length),
        );
        margins.insert(
            Criterion::UavAccel.key().into(),
            margin(peak_uav, p.a_max_uav),
        );
        margins.insert(
            Criterion::CarriageAccel.key().into(),
            margin(peak_car, p.a_max_carriage),
        );
        margins.insert(
            Criterion::CordElongation.key().into(),
            margin(peak_strain, p.e_max),
        );
        // failures in time order
        let mut fails: Vec<(f64, Criterion)> = Vec::new();
        if let Some(c) = self.no_plan_reason {
            fails.push((t, c));
        }
        // the simulated time ran out before the landing ended (the carriage
        // stopped or no stroke plan): said so (pushed last, so that a
        // criterion failed by the same instant comes first), not "never
        // synchronised" or "not stopped within the rail"
        // (`inputs`, not `self.inp`: `into_record` has taken those)
        let out_of_time = t > inputs.coupling.t_max_s && !self.is_finished() && !self.aborted();
        if capture.is_none() {
            match judge.first_failed() {
                Some(f) => fails.push(f),
                None if out_of_time => {}
                None => fails.push((t, Criterion::NeverSynchronised)),
            }
        }
        if let Some(tt) = self.t_uav_over {
            fails.push((tt, Criterion::UavAccel));
        }
        if let Some(tt) = self.t_car_over {
            fails.push((tt, Criterion::CarriageAccel));
        }
        if let Some(tt) = self.t_rail_over {
            fails.push((tt, Criterion::StopWithinRail));
        }
        if cord_failed || peak_strain > p.e_max * (1.0 + 1e-12) {
            fails.push((t, Criterion::CordElongation));
        } else if !finished_ok && r.is_some() && !out_of_time {
            fails.push((t, Criterion::StopWithinRail));
        }
        if out_of_time {
            fails.push((t, Criterion::TimeLimit));
        }
        fails.sort_by(|a, b| a.0.total_cmp(&b.0));
        let first_failed = fails.first().map(|f| f.1.key().to_string());
        let plan = self.plan;
        LandingRecord {
            result: if first_failed.is_none() {
                Outcome::Success
            } else {
                Outcome::Failed
            },
            first_failed,
            margins,
            at_capture: at_cap,
            best_in_window: shown,
            capture_time_s: capture.map(|c| c.0),
            window_start_s: window_start,
            window_s: judge.all_held_s,
            wave_off: self.waved_off,
            wave_off_clearance_m: self.wave_off_clearance,
            peak_uav_accel_m_s2: peak_uav,
            peak_carriage_accel_m_s2: peak_car,
            peak_cord_strain: peak_strain,
            stop_x_m: stop_x,
            rail_length_m: rail_length,
            hold_down_n: self.hold_down,
            release_time_s: self.release_time,
            v_sync_m_s: plan.map_or(f64::NAN, |p| p.v_sync),
            blls_acc_work_j: blls(RunPhase::BllsAcceleration),
            stroke_work_total_j: r.map_or(0.0, |r| {
                r.phase_work
                    .iter()
                    .find(|w| w.0 == RunPhase::BllsAcceleration)
                    .map_or(0.0, |w| w.1.iter().sum())
            }),
            stroke_kinetic_energy_j: plan.map_or(0.0, |pl| {
                0.5 * p.mass(true, true, false) * pl.v_sync * pl.v_sync
            }),
            blls_dec_work_j: blls(RunPhase::BllsDeceleration),
            tether_force_x_n: self.tether_x_at_capture,
            seed: self.seed,
            seeds: self.seeds,
            inputs,
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn row(
    t: f64,
    s: &AircraftState,
    r: Option<&Run>,
    dk: &DeckPoint,
    ifs: &InterfaceState,
    ifn: Option<&InterfaceNow>,
    cradle_pitch: f64,
    capture_height: f64,
    x_start: f64,
) -> TraceRow {
    let ifn = ifn
        .copied()
        .unwrap_or_else(|| interface_now(dk, ifs, cradle_pitch));
    let rel = relative(&AircraftSample::from(s), &ifn, capture_height);
    TraceRow {
        t_s: t,
        uav_x_m: s.pos.x,
        uav_y_m: s.pos.y,
        uav_z_m: s.pos.z,
        uav_vx_m_s: s.vel.x,
        uav_vz_m_s: s.vel.z,
        carriage_x_m: r.map_or(x_start, |r| r.y[0] + r.y[1] * (t - r.t)),
        carriage_v_m_s: r.map_or(0.0, |r| r.y[1]),
        interface_x_m: ifn.pos.x,
        interface_z_m: ifn.pos.z,
        interface_vz_m_s: ifn.vel.z,
        deck_pitch_rad: dk.rail.pitch_rad,
        dx_m: rel.dx_m,
        dvx_m_s: rel.dvx_m_s,
        dz_m: rel.dz_m,
        sink_rate_m_s: rel.sink_rate_m_s,
        phase: trace_phase(r),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default schedule's step bias (review 7 F6): in the grid step that
    /// contains the release the actuators were stepped over the whole grid
    /// step against a zero deck (no carriage at the grid's start), so their
    /// first move depended on the grid step and ignored the deck's heave.
    /// Now they start at the release instant from the deck at the waiting
    /// carriage: their state after that step is the servo law stepped from
    /// rest over [t_release, t1] against that deck, and moves at most
    /// rate × (t1 − t_release), at 20 ms and at 5 ms grid steps.
    #[test]
    fn actuators_start_at_the_release_against_the_deck() {
        let mut sea = wave_motion::PlatformMotionConfig::preset(
            4.0,
            8.0,
            wave_motion::PlatformPreset::BargeParametric,
            0,
        )
        .unwrap();
        sea.rail.x_m = 0.0;
        sea.rail.z_m = 5.0;
        let mut checked = 0;
        for dt_s in [0.02, 0.005] {
            let mut inp = LandingInputs {
                sea: Some(sea.clone()),
                ..LandingInputs::default()
            };
            inp.coupling.dt_s = dt_s;
            for seed in 0..8 {
                let seeds = Seeds::split(seed);
                let (mut ac, mut wind, mut nav) = crate::approach::start(&inp, &seeds).unwrap();
                let mut ctl = LandingController::new(inp.clone(), seed, false).unwrap();
                loop {
                    let t = ctl.time();
                    assert!(t < 60.0, "no release");
                    let h = ctl.step_size();
                    let fix = nav.measured(t).map(|m| NavFix::at(&m, t));
                    let before = ctl.run.is_some();
                    assert!(ctl.control(h, fix, &wind).unwrap());
                    if !before && ctl.run.is_some() {
                        let t0 = ctl.release_time.unwrap();
                        let t1 = t + h;
                        assert!(t0 >= t && t0 < t1, "{t} {t0} {t1}");
                        let (xm, vm) = ctl.grid0.meas.unwrap();
                        let xm = xm + vm * (t0 - t);
                        let m = ctl.plat.at(t, ctl.fg.x_start, 0.0).0;
                        let m = taylor2(&m, t0 - t);
                        let d = DeckPoint::at(&ctl.plat.geom, &m, ctl.fg.x_start, 0.0);
                        // the extrapolation is the deck at t0 within 1e-5 m
                        let exact = ctl.plat.at(t0, ctl.fg.x_start, 0.0).1;
                        assert!((d.pos[2] - exact.pos[2]).abs() < 1e-5, "{d:?} {exact:?}");
                        assert!(d.pos[2].abs() > 1e-3, "the deck heaves at the rail");
                        let ia = ctl.inp.interface;
                        let cap = ctl.inp.approach.autopilot.capture_height;
                        let mut v = crate::interface::AxisState::default();
                        v.step_ff(
                            &ia.vertical,
                            xm.z - cap - d.pos[2],
                            vm.z - d.vel[2],
                            t1 - t0,
                        );
                        let mut l = crate::interface::AxisState::default();
                        l.step_ff(&ia.lateral, xm.y - d.pos[1], vm.y - d.vel[1], t1 - t0);
                        assert_eq!(ctl.ifs.vertical, v, "seed {seed} dt_s {dt_s}");
                        assert_eq!(ctl.ifs.lateral, l, "seed {seed} dt_s {dt_s}");
                        assert!(
                            ctl.ifs.vertical.pos.abs()
                                <= ia.vertical.rate * (t1 - t0) * (1.0 + 1e-12),
                            "moved before the release"
                        );
                        checked += 1;
                        break;
                    }
                    crate::approach::advance_aircraft(&mut ac, &mut wind, t, h, &Vector3::zeros())
                        .unwrap();
                    let s1 = ac.state();
                    nav.push_with_yaw(t + h, &s1.pos, &s1.vel, s1.yaw).unwrap();
                    let a = AircraftSample::from(ac.state());
                    ctl.judge(Some(&a), Some(&a)).unwrap();
                }
            }
        }
        assert_eq!(checked, 16);
    }

    /// Review 3, finding 5: a NaN, negative, zero, infinite or huge step and
    /// non-finite navigation fixes, aircraft states or held inputs are input
    /// errors naming the field (before: NaN/negative h panicked in the
    /// actuators, h = ∞ synthesised 10⁷ deck nodes, a NaN fix was accepted).
    #[test]
    fn bad_steps_and_non_finite_inputs_are_named_errors() {
        let src = ExtrapolatedMotion::default();
        let rail = wave_motion::RailConfig::default();
        let mut ctl =
            LandingController::with_motion_source(LandingInputs::default(), 1, src, rail).unwrap();
        let air = HeadwindWithShear {
            headwind_origin_m_s: 0.0,
            wind: &elektrail_aircraft::WindConfig::default(),
        };
        let field = |e: OffshoreError| match e {
            OffshoreError::Input { field, .. } => field,
            e => panic!("not an input error: {e}"),
        };
        for h in [
            f64::NAN,
            -0.01,
            0.0,
            f64::INFINITY,
            2.0 * MAX_CONTROL_STEP_S,
        ] {
            assert_eq!(
                field(ctl.control(h, None, &air).unwrap_err()),
                "h",
                "h = {h}"
            );
        }
        let mut fix = NavFix {
            pos: Vector3::new(-100.0, 0.0, 5.0),
            vel: Vector3::new(25.0, 0.0, -1.0),
            yaw: 0.0,
            t_sample: 0.0,
        };
        fix.pos.y = f64::NAN;
        assert_eq!(
            field(ctl.control(0.04, Some(fix), &air).unwrap_err()),
            "fix.pos"
        );
        assert_eq!(ctl.time(), 0.0, "a refused step does not advance the clock");
        fix.pos.y = 0.0;
        assert!(ctl.control(0.04, Some(fix), &air).unwrap());
        let mut ac = AircraftSample {
            pos: fix.pos,
            vel: fix.vel,
            ..Default::default()
        };
        ac.vel.z = f64::INFINITY;
        assert_eq!(
            field(ctl.judge(Some(&ac), Some(&ac)).unwrap_err()),
            "aircraft.vel"
        );
        let held = HeldInputs {
            aircraft: AircraftSample::default(),
            fix: None,
            headwind_origin_m_s: f64::NAN,
            platform: RigidMotion::default(),
        };
        let w = elektrail_aircraft::WindConfig::default();
        assert_eq!(
            field(ctl.advance_held(0.02, &held, &w).unwrap_err()),
            "headwind_origin_m_s"
        );
        let held = HeldInputs {
            headwind_origin_m_s: 0.0,
            ..held
        };
        assert_eq!(
            field(ctl.advance_held(f64::NAN, &held, &w).unwrap_err()),
            "communication step"
        );
    }

    /// Review 3, finding 1: the deck answer cached for the last query
    /// (t, x, v) must not survive a change of the motion source through
    /// [`LandingController::motion_source_mut`] (the FMU sets the platform's
    /// motion at t, then asks for the deck at the same t).
    #[test]
    fn a_changed_motion_source_is_seen_at_the_same_instant() {
        let src = ExtrapolatedMotion::default();
        let rail = wave_motion::RailConfig::default();
        let mut ctl =
            LandingController::with_motion_source(LandingInputs::default(), 1, src, rail).unwrap();
        let (_, d0) = ctl.plat.at(0.0, 5.0, 1.0);
        let mut m = RigidMotion::default();
        m.disp[2] = 3.0;
        *ctl.motion_source_mut() = ExtrapolatedMotion::at(0.0, m);
        let (m1, d1) = ctl.plat.at(0.0, 5.0, 1.0);
        assert_eq!(m1.disp[2], 3.0);
        assert!(
            (d1.pos[2] - d0.pos[2] - 3.0).abs() < 1e-12,
            "{} vs {}",
            d1.pos[2],
            d0.pos[2]
        );
    }

    /// Between two communication points the platform's motion is the
    /// quintic Hermite interpolant of the two (a quintic heave is reproduced
    /// to rounding), after the latest one the second-order extrapolation;
    /// points older than MOTION_HISTORY_S are dropped.
    #[test]
    fn extrapolated_motion_interpolates_between_communication_points() {
        // heave z(t) = t^5 - 2 t^3 + t
        let at = |t: f64| {
            let mut m = RigidMotion::default();
            m.disp[2] = t.powi(5) - 2.0 * t.powi(3) + t;
            m.vel[2] = 5.0 * t.powi(4) - 6.0 * t * t + 1.0;
            m.acc[2] = 20.0 * t.powi(3) - 12.0 * t;
            m
        };
        let mut src = ExtrapolatedMotion::default();
        for k in 0..=10 {
            let t = 0.02 * k as f64;
            src.give(t, at(t));
        }
        assert_eq!(src.past.len(), 5, "0.1 s kept before t0 = 0.2 s");
        for t in [0.105, 0.131, 0.1999] {
            let (got, want) = (src.rigid(t), at(t));
            assert!((got.disp[2] - want.disp[2]).abs() < 1e-14, "{t}: {got:?}");
            assert!((got.vel[2] - want.vel[2]).abs() < 1e-12);
            assert!((got.acc[2] - want.acc[2]).abs() < 1e-10);
        }
        let m0 = at(0.2);
        let got = src.rigid(0.21);
        let want = m0.disp[2] + 0.01 * m0.vel[2] + 0.5e-4 * m0.acc[2];
        assert_eq!(got.disp[2], want, "extrapolated after t0");
        // before the kept points: extrapolated from t0 too
        assert_eq!(src.rigid(0.05).acc[2], m0.acc[2]);
    }

    /// Review finding: with a tether under tension, the free aircraft's
    /// tether force on the approach (before the release, no carriage run)
    /// and after the window used the platform's MEAN position for the anchor.
    /// On a heaving platform (heave 0.8 m, heave rate 1.2 m/s) the force must
    /// be the law's at the anchor raised by 0.8 m and moving up at 1.2 m/s:
    /// the anchor here is computed by hand (pure heave moves every deck point
    /// by the heave), not by the deck kinematics.
    #[test]
    fn tether_anchor_moves_with_the_platform_before_the_release() {
        let mut inp = LandingInputs::default();
        let law = TetherLaw::Winch {
            t0_n: 100.0,
            k_n_per_m: 20.0,
            l0_m: 20.0,
            c_n_s_per_m: 30.0,
            t_max_n: 400.0,
        };
        inp.tether = law;
        let (heave, heave_rate) = (0.8, 1.2);
        let mut m = RigidMotion::default();
        m.disp[2] = heave;
        m.vel[2] = heave_rate;
        let src = ExtrapolatedMotion::at(0.0, m);
        let rail = wave_motion::RailConfig::default();
        let mut ctl =
            LandingController::with_motion_source(inp.clone(), 1, src.clone(), rail).unwrap();
        assert!(ctl.run.is_none(), "on the approach");
        let pos = Vector3::new(-150.0, 1.0, 8.0);
        let vel = Vector3::new(25.0, 0.0, -1.0);
        let f = ctl.tether_force_on(&pos, &vel);
        let fg = fixed_ground(&inp.params).unwrap();
        let a = &inp.tether_anchor;
        // frame A: origin at the mean interface point, which is the interface
        // height above the rail at the capture point
        let mean = Vector3::new(
            a.rail_x_m - fg.x_capture,
            0.0,
            a.height_m - inp.interface.height_m,
        );
        let moving = mean + Vector3::new(0.0, 0.0, heave);
        let expected = law.force(&pos, &vel, &moving, &Vector3::new(0.0, 0.0, heave_rate));
        let at_mean = law.force(&pos, &vel, &mean, &Vector3::zeros());
        assert!(
            (f - expected).norm() < 1e-9 * expected.norm(),
            "{f:?} vs {expected:?}"
        );
        assert!(
            (expected - at_mean).norm() > 1.0,
            "the heave must matter here: {expected:?} vs mean {at_mean:?}"
        );
        // slack: no force, no deck evaluation needed
        inp.tether = TetherLaw::Slack;
        let mut ctl = LandingController::with_motion_source(inp, 1, src, rail).unwrap();
        assert_eq!(ctl.tether_force_on(&pos, &vel), Vector3::zeros());
    }
}

/// What a co-simulation master passes at the start `t` of a communication
/// step (values at `t`, held over the step): the aircraft's true state, the
/// navigation fix, the headwind at frame A's origin and the platform's rigid
/// motion at its reference point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HeldInputs {
    pub aircraft: AircraftSample,
    pub fix: Option<NavFix>,
    /// Headwind at frame A's origin (minus the air velocity's x) [m/s].
    pub headwind_origin_m_s: f64,
    pub platform: RigidMotion,
}

/// The air velocity from the headwind at frame A's origin plus the mean wind
/// profile's change to the height asked for ([`WindConfig::mean_speed`]);
/// the turbulence (and any gust) is the origin's, held. Only x is given
/// (the controller uses nothing else); y and z are 0.
#[derive(Clone, Copy, Debug)]
pub struct HeadwindWithShear<'a> {
    pub headwind_origin_m_s: f64,
    pub wind: &'a elektrail_aircraft::WindConfig,
}

impl AirVelocity for HeadwindWithShear<'_> {
    fn velocity_at(&self, _t: f64, pos: &Vector3<f64>) -> Vector3<f64> {
        let e = self.wind.flow_direction();
        let shear = self.wind.mean_speed(pos.z) - self.wind.mean_speed(0.0);
        Vector3::new(-self.headwind_origin_m_s + e.x * shear, 0.0, 0.0)
    }
}

impl LandingController<ExtrapolatedMotion> {
    /// One communication step `[t, t + big_h]` (`t` = [`Self::time`]) from
    /// inputs held at `t` (a master's zero-order hold), divided into the
    /// landing's own coupling steps ([`Self::step_size`], the last one
    /// shortened to end at `t + big_h`). Inside the step the platform's
    /// motion is extrapolated to second order ([`ExtrapolatedMotion`]), the
    /// navigation fix and the aircraft's position with their velocities
    /// (attitude held), the headwind held ([`HeadwindWithShear`] with `wind`'s
    /// mean profile). Returns the events of the step (a capture or a wave-off
    /// inside it). Steps after the landing has finished, aborted or run out of
    /// time only advance the clock.
    pub fn advance_held(
        &mut self,
        big_h: f64,
        u: &HeldInputs,
        wind: &elektrail_aircraft::WindConfig,
    ) -> Result<StepEvents, OffshoreError> {
        if !(big_h.is_finite() && big_h > 0.0) {
            return Err(OffshoreError::input(
                "communication step",
                crate::error::Shown(big_h),
                "finite and > 0 s",
            ));
        }
        u.aircraft.check()?;
        if let Some(f) = &u.fix {
            f.check()?;
        }
        finite_input("headwind_origin_m_s", &[u.headwind_origin_m_s])?;
        finite_input("platform.disp", &u.platform.disp)?;
        finite_input("platform.vel", &u.platform.vel)?;
        finite_input("platform.acc", &u.platform.acc)?;
        let t0 = self.t;
        let t_end = t0 + big_h;
        self.plat.source_mut().give(t0, u.platform);
        let air = HeadwindWithShear {
            headwind_origin_m_s: u.headwind_origin_m_s,
            wind,
        };
        let mut ev = StepEvents::default();
        // a sub-step shorter than this is merged into the one before [s]
        let merge = 1e-9 * t_end.abs().max(1.0);
        while self.t < t_end - merge && !self.is_finished() && !self.aborted() && !self.timed_out()
        {
            let tau = self.t;
            let h_grid = if tau >= self.grid_next - GRID_EPS_S {
                self.step_size()
            } else {
                self.grid_next - tau
            };
            let mut h = h_grid.min(t_end - tau);
            if t_end - (tau + h) <= merge {
                h = t_end - tau;
            }
            let fix = u.fix.map(|f| f.advanced(tau - t0));
            if !self.control(h, fix, &air)? {
                break;
            }
            let ac = AircraftSample {
                pos: u.aircraft.pos + u.aircraft.vel * (tau + h - t0),
                ..u.aircraft
            };
            let e = self.judge(Some(&ac), Some(&ac))?;
            ev.captured |= e.captured;
            ev.wave_off |= e.wave_off;
        }
        // the master's clock (no drift between communication points); a
        // landing that has ended keeps its end time (the record's)
        if !(self.is_finished() || self.aborted() || self.timed_out()) {
            self.t = t_end;
        }
        Ok(ev)
    }
}

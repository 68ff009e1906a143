//! The coupled offshore landing: the aircraft's final approach, the BLLS
//! release timed from its measured track, the carriage on the moving rail
//! (deck kinematics where the carriage is), the interface actuators, the
//! capture judged inside the window, the deceleration with the aircraft on
//! (or, after a wave-off, of the empty carriage), and the record.
//!
//! [`land`] runs the aircraft (its wind, its navigation sensor) and steps
//! the carriage side, [`crate::landing_controller::LandingController`], with
//! it: one path, which ElektRail.fmu's landing mode also calls. The time
//! loop, the coupling steps and the wave-off clearance are documented there.

use elektrail_aircraft::{Aircraft, TetherLaw};
use nalgebra::Vector3;
use wave_motion::{EnergyGrid, PlatformMotion, RigidMotion};

use crate::deck::{DeckPoint, DeckSampler, RailGeometry};
use crate::error::OffshoreError;
use crate::landing_controller::{AircraftSample, LandingController, NavFix, RigidMotionSource};
use crate::record::{LandingRecord, TraceRow};
use crate::scenario::{LandingInputs, Seeds};

pub use crate::landing_controller::{CRADLE_HALF_LENGTH_M, WAVE_OFF_WATCH_S};

/// One landing: the record (a failed landing is `Ok` with `result = failed`).
pub fn land(inputs: &LandingInputs, seed: u64) -> Result<LandingRecord, OffshoreError> {
    simulate(inputs, seed, false).map(|(r, _)| r)
}

/// One landing with its time series (the same computation as [`land`]).
pub fn land_with_trace(
    inputs: &LandingInputs,
    seed: u64,
) -> Result<(LandingRecord, Vec<TraceRow>), OffshoreError> {
    simulate(inputs, seed, true)
}

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

thread_local! {
    static GRIDS: std::cell::RefCell<Vec<(wave_motion::SeaState, wave_motion::SynthesisConfig, std::rc::Rc<EnergyGrid>)>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// The seed-independent spectral grid of a sea (cached per thread, last 16
/// seas): ~8000 spectrum evaluations that would otherwise dominate a landing.
fn energy_grid(
    c: &wave_motion::PlatformMotionConfig,
) -> Result<std::rc::Rc<EnergyGrid>, wave_motion::WaveError> {
    let mut key = c.synthesis.clone();
    key.seed = 0;
    if let Some(g) = GRIDS.with(|v| {
        v.borrow()
            .iter()
            .find(|(s, k, _)| *s == c.sea && *k == key)
            .map(|e| e.2.clone())
    }) {
        return Ok(g);
    }
    let g = std::rc::Rc::new(EnergyGrid::new(&c.sea, &c.synthesis)?);
    GRIDS.with(|v| {
        let mut v = v.borrow_mut();
        if v.len() >= 16 {
            v.remove(0);
        }
        v.push((c.sea.clone(), key, g.clone()));
    });
    Ok(g)
}

/// One sea level for the wind and the sea surface: with a sea, frame A's
/// origin (the mean interface point) is `rail.z_m + interface height` above
/// the mean waterline (the platform's motion reference point is taken at the
/// waterline, assumed), and that replaces `wind.origin_height_m` for the
/// shear profile and the Dryden scales; on fixed ground the wind's own
/// `origin_height_m` (default 10 m) is used.
pub(crate) fn origin_height_m(
    wind: &elektrail_aircraft::WindConfig,
    sea: Option<&wave_motion::PlatformMotionConfig>,
    interface_height_m: f64,
) -> f64 {
    sea.map_or(wind.origin_height_m, |s| {
        (s.rail.z_m + interface_height_m).clamp(0.5, 200.0)
    })
}

/// The wind configuration with [`origin_height_m`] applied.
pub(crate) fn wind_config(
    wind: &elektrail_aircraft::WindConfig,
    sea: Option<&wave_motion::PlatformMotionConfig>,
    interface_height_m: f64,
) -> elektrail_aircraft::WindConfig {
    elektrail_aircraft::WindConfig {
        origin_height_m: origin_height_m(wind, sea, interface_height_m),
        ..wind.clone()
    }
}

/// Deck sampler + geometry: the platform as the coupling sees it. `S` is
/// the source of the platform's rigid motion (the landing's [`DeckSampler`],
/// or an FMU's inputs).
#[derive(Clone)]
pub(crate) struct Platform<S = DeckSampler> {
    pub sampler: S,
    pub geom: RailGeometry,
    /// The last [`Platform::at`] query and its answer (the loop asks for the
    /// same instant and carriage state at a step's end and the next one's start).
    last: Option<([f64; 3], RigidMotion, DeckPoint)>,
}

impl Platform<DeckSampler> {
    pub fn new(
        sea: Option<&wave_motion::PlatformMotionConfig>,
        seeds: &Seeds,
        t_sea0: f64,
        node_s: f64,
        x_capture: f64,
        interface_height_m: f64,
    ) -> Result<Self, OffshoreError> {
        let motion = match sea {
            Some(c) => {
                let mut c = c.clone();
                c.synthesis.seed = seeds.sea;
                let se = |e: wave_motion::WaveError| OffshoreError::Sea(e.to_string());
                let grid = energy_grid(&c).map_err(se)?;
                Some(PlatformMotion::new_on_grid(c, &grid).map_err(se)?)
            }
            None => None,
        };
        let rail = sea.map(|s| s.rail).unwrap_or_default();
        let mut sampler = DeckSampler::new(motion, t_sea0, node_s.max(1e-3), 0.0);
        sampler.full_rate = node_s == 0.0;
        Ok(Self::with_source(
            sampler,
            rail,
            x_capture,
            interface_height_m,
        ))
    }
}

impl<S: RigidMotionSource> Platform<S> {
    /// The platform from a motion source and the rail's geometry.
    pub fn with_source(
        sampler: S,
        rail: wave_motion::RailConfig,
        x_capture: f64,
        interface_height_m: f64,
    ) -> Self {
        Self {
            sampler,
            geom: RailGeometry::new(rail, x_capture, interface_height_m),
            last: None,
        }
    }

    /// The motion source, to be changed (the last answer is forgotten).
    pub fn source_mut(&mut self) -> &mut S {
        self.last = None;
        &mut self.sampler
    }

    /// Deck at the carriage (rail x, speed v) at time t.
    pub fn at(&mut self, t: f64, x: f64, v: f64) -> (RigidMotion, DeckPoint) {
        let key = [t, x, v];
        if let Some((k, m, d)) = &self.last {
            if *k == key {
                return (*m, *d);
            }
        }
        let m = self.sampler.rigid(t);
        let d = DeckPoint::at(&self.geom, &m, x, v);
        self.last = Some((key, m, d));
        (m, d)
    }

    /// A deck point at rail x, `height` above the rail (e.g. the tether
    /// anchor), in frame A (whose origin is the interface point's mean, so a
    /// point at rail level sits at z = −interface height).
    pub fn point(&self, m: &RigidMotion, x: f64, height: f64) -> DeckPoint {
        let g = RailGeometry {
            interface_height_m: height,
            ..self.geom
        };
        let mut d = DeckPoint::at(&g, m, x, 0.0);
        d.pos[2] += height - self.geom.interface_height_m;
        d
    }
}

/// Tether force on a body at (pos, vel) from the anchor (zero when slack:
/// no deck evaluation needed).
pub(crate) fn tether_force<S: RigidMotionSource>(
    law: &TetherLaw,
    plat: &Platform<S>,
    m: Option<&RigidMotion>,
    anchor: &crate::scenario::TetherAnchor,
    pos: &Vector3<f64>,
    vel: &Vector3<f64>,
) -> Vector3<f64> {
    if matches!(law, TetherLaw::Slack) {
        return Vector3::zeros();
    }
    let rm = m.copied().unwrap_or_default();
    let a = plat.point(&rm, anchor.rail_x_m, anchor.height_m);
    law.force(pos, vel, &v3(a.pos), &v3(a.vel))
}

/// The aircraft's trimmed pitch at the capture condition in calm air [rad]
/// (the default cradle pitch): the calm glide's angle of attack (same lift
/// coefficient to first order) plus the flight-path angle at capture.
/// The last parameters' answer is kept per thread (a campaign's landings share
/// them; the trim's eight autopilot iterations cost ≈ 12 k instructions).
pub(crate) fn trimmed_capture_pitch(
    acp: &elektrail_aircraft::AircraftParams,
    ap: &elektrail_aircraft::AutopilotConfig,
) -> Result<f64, OffshoreError> {
    type Key = (
        elektrail_aircraft::AircraftParams,
        elektrail_aircraft::AutopilotConfig,
    );
    thread_local! {
        static LAST: std::cell::RefCell<Option<(Key, f64)>> = const { std::cell::RefCell::new(None) };
    }
    if let Some(v) = LAST.with_borrow(|l| {
        l.as_ref()
            .and_then(|((p, a), v)| (p == acp && a == ap).then_some(*v))
    }) {
        return Ok(v);
    }
    let v = trim_capture_pitch(acp, ap)?;
    LAST.with_borrow_mut(|l| *l = Some(((acp.clone(), ap.clone()), v)));
    Ok(v)
}

fn trim_capture_pitch(
    acp: &elektrail_aircraft::AircraftParams,
    ap: &elektrail_aircraft::AutopilotConfig,
) -> Result<f64, OffshoreError> {
    let a = Aircraft::on_final(
        acp.clone(),
        ap.clone(),
        100.0,
        &Default::default(),
        &Vector3::zeros(),
    )
    .map_err(OffshoreError::aircraft)?;
    Ok(a.state().alpha - (ap.sink_rate_at_capture / ap.airspeed_ref).atan())
}

fn simulate(
    inp: &LandingInputs,
    seed: u64,
    want_trace: bool,
) -> Result<(LandingRecord, Vec<TraceRow>), OffshoreError> {
    let ctl = LandingController::new(inp.clone(), seed, want_trace)?;
    fly(ctl, inp, seed, want_trace)
}

/// The landing loop: the aircraft (its wind, its navigation sensor) and the
/// carriage side `ctl`, whatever its motion source.
pub(crate) fn fly<S: RigidMotionSource>(
    ctl: LandingController<S>,
    inp: &LandingInputs,
    seed: u64,
    want_trace: bool,
) -> Result<(LandingRecord, Vec<TraceRow>), OffshoreError> {
    fly_observed(ctl, inp, seed, want_trace, |_, _| {})
}

/// [`fly`], calling `observe` with the controller and the wind after each
/// step's [`LandingController::control`] (tests).
pub(crate) fn fly_observed<S: RigidMotionSource>(
    mut ctl: LandingController<S>,
    inp: &LandingInputs,
    seed: u64,
    want_trace: bool,
    mut observe: impl FnMut(&LandingController<S>, &elektrail_aircraft::Wind),
) -> Result<(LandingRecord, Vec<TraceRow>), OffshoreError> {
    let seeds = Seeds::split(seed);
    let c = inp.coupling;
    let (mut ac, mut wind, mut nav) = crate::approach::start(inp, &seeds)?;
    // the free aircraft after capture, for window_s
    let mut shadow: Option<Aircraft> = None;
    let mut trace = Vec::new();
    let mut steps = 0usize;
    // bounded by the simulated time (a landing still going at t_max_s is
    // recorded as failed `time_limit`) and the work guard below
    loop {
        steps += 1;
        let t = ctl.time();
        if t > c.t_max_s {
            break;
        }
        // the bound of the work whatever the schedule does (validate refuses
        // a coupling whose schedule asks for more: Coupling::landing_steps)
        if steps as f64 > crate::scenario::MAX_COUPLING_STEPS + 10.0 {
            let end = ctl.schedule().window_end_s;
            let h = ctl.step_size();
            if let (true, Some(r)) = (t > end + crate::scenario::STOP_SPAN_S, ctl.run()) {
                // the rail after the window ran past its counted span
                return Err(crate::scenario::steps_beyond_the_stop_span(
                    "dt_rail_s",
                    steps,
                    t,
                    h,
                    "the window's end",
                    t - end,
                    crate::scenario::STOP_SPAN_S,
                    (r.y[0], r.y[1]),
                ));
            }
            return Err(crate::scenario::too_many_steps(steps, t, h));
        }
        let h = ctl.step_size();
        let t1 = t + h;
        let attached = ctl.attached();
        let fix = nav.measured(t).map(|m| NavFix::at(&m, t));
        // the turbulence drawn to t1 first (review 8 F5): the carriage reads
        // the air at its advance's midpoint, up to t1, and the wind answers
        // a time past its newest grid sample with that sample. Drawn with
        // the free aircraft's airspeed and height at t, as
        // `approach::advance_aircraft` draws them (which then draws nothing):
        // the same realisation. With the aircraft on the carriage and no
        // shadow flying (after the window) with those of the carried
        // aircraft at the carriage's last advance (before: not drawn at all,
        // the carriage held the last sample through the deceleration).
        let drawn_for = if attached { shadow.as_ref() } else { Some(&ac) };
        let (v_air, z_air) = match (drawn_for, ctl.carriage_air()) {
            (Some(a), _) => (a.state().airspeed, a.state().pos.z),
            (None, Some(c)) => c.carried_airspeed_and_height(),
            (None, None) => (ac.state().airspeed, ac.state().pos.z),
        };
        wind.advance_to(t1.max(wind.time()), v_air, z_air)
            .map_err(OffshoreError::Refused)?;
        // the carriage side: planning (air at t), carriage (air at its
        // advance's midpoint), actuators
        if !ctl.control(h, fix, &wind)? {
            break;
        }
        observe(&ctl, &wind);
        // --- the aircraft (free, or the shadow after capture) ---
        let free_ac: Option<&mut Aircraft> = if attached {
            shadow.as_mut()
        } else {
            Some(&mut ac)
        };
        if let Some(a) = free_ac {
            let s = a.state();
            let f_t = ctl.tether_force_on(&s.pos, &s.vel);
            crate::approach::advance_aircraft(a, &mut wind, t, h, &f_t)?;
            if !attached {
                let s = a.state();
                nav.push_with_yaw(t1, &s.pos, &s.vel, s.yaw)
                    .map_err(OffshoreError::aircraft)?;
            }
        }
        // --- judge at t1 (the carriage is at t1 whenever the window is open) ---
        let subject = if ctl.attached() {
            shadow.as_ref()
        } else {
            Some(&ac)
        };
        let subject = subject.map(|a| AircraftSample::from(a.state()));
        let free = AircraftSample::from(ac.state());
        let ev = ctl.judge(subject.as_ref(), Some(&free))?;
        if ev.captured {
            shadow = Some(ac.clone());
        } else if shadow.is_some() && !ctl.window_open() {
            shadow = None;
        }
        if ev.wave_off {
            ac.wave_off();
        }
        if want_trace {
            trace.push(ctl.trace_row(ac.state()));
        }
        if ctl.is_finished() {
            break;
        }
    }
    Ok((ctl.into_record(), trace))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Review 3, finding 4: with an external motion source the trace after
    /// the window showed a zero deck (tracing was off and the deck not
    /// sampled). Now: untraced rows there are NaN, never a made-up deck, and
    /// with `with_trace(true)` an external source that is the landing's own
    /// deck gives exactly `land_with_trace`'s rows and record.
    #[test]
    fn external_motion_source_trace_is_the_deck_or_nan() {
        let inp = LandingInputs {
            sea: Some(
                wave_motion::PlatformMotionConfig::preset(
                    2.0,
                    8.0,
                    wave_motion::PlatformPreset::BargeParametric,
                    0,
                )
                .unwrap(),
            ),
            ..LandingInputs::default()
        };
        let seed = 3;
        let (rec, trace) = crate::land_with_trace(&inp, seed).unwrap();
        let external = || {
            let c = inp.coupling;
            let fg = crate::fixed::fixed_ground(&inp.params).unwrap();
            let p = Platform::new(
                inp.sea.as_ref(),
                &Seeds::split(seed),
                inp.t_sea_start_s,
                c.deck_node_s,
                fg.x_capture,
                inp.interface.height_m,
            )
            .unwrap();
            let rail = inp.sea.as_ref().unwrap().rail;
            LandingController::with_motion_source(inp.clone(), seed, p.sampler, rail).unwrap()
        };
        let (rec2, trace2) = fly(external().with_trace(true), &inp, seed, true).unwrap();
        assert_eq!(rec2, rec);
        // from the release on the same rows; before it (no carriage run)
        // `land_with_trace` shows the deck from its own copy of the platform,
        // an external source the deck at rest
        let approach = |r: &TraceRow| r.phase == crate::record::TracePhase::Approach;
        assert_eq!(trace2.len(), trace.len());
        for (a, b) in trace2.iter().zip(&trace) {
            if approach(b) {
                assert_eq!(a.deck_pitch_rad, 0.0);
                assert_eq!(
                    (a.t_s, a.uav_x_m, a.carriage_x_m),
                    (b.t_s, b.uav_x_m, b.carriage_x_m)
                );
            } else {
                assert_eq!(a, b);
            }
        }
        let after = |r: &TraceRow| {
            rec.window_start_s
                .is_some_and(|w| r.t_s > w + inp.params.t_sync + 1e-9)
        };
        // the deck moves after the window (so a zero deck would be wrong)
        assert!(trace
            .iter()
            .filter(|r| after(r))
            .any(|r| r.deck_pitch_rad != 0.0));
        let (rec3, trace3) = fly(external(), &inp, seed, true).unwrap();
        assert_eq!(rec3, rec, "tracing does not change the record");
        assert_eq!(trace3.len(), trace.len());
        let mut n_after = 0;
        for (a, b) in trace3.iter().zip(&trace) {
            if after(a) {
                n_after += 1;
                assert!(
                    a.deck_pitch_rad.is_nan() && a.interface_z_m.is_nan() && a.dz_m.is_nan(),
                    "{a:?}"
                );
                assert_eq!(
                    (a.t_s, a.carriage_x_m, a.phase),
                    (b.t_s, b.carriage_x_m, b.phase)
                );
            } else if !approach(b) {
                assert_eq!(a, b);
            }
        }
        assert!(n_after > 10, "{n_after} rows after the window");
    }

    /// Review 8 F5: the carriage read the air at its advance's midpoint
    /// before the wind had been drawn past the step's start, so beyond the
    /// newest grid sample it got that sample held (review 8: rms 0.077 m/s
    /// headwind error; measured with this test on the old order, 40 seeds,
    /// the reads checked here: rms 0.028 m/s, max 0.50 m/s, rms 0.055 m/s
    /// over those past that sample), and after the window, with the
    /// aircraft carried and no shadow flying, the wind was not advanced at
    /// all (those reads are never checked on the old order). Now the
    /// turbulence is drawn to the step's end first: every headwind the
    /// carriage is given equals the wind's value at that instant and place
    /// as the wind answers it once drawn well past it (linear between its
    /// grid samples), also where the instant lies past the first grid point
    /// after the step's start, in the window and after it.
    #[test]
    fn the_carriage_reads_the_air_where_the_wind_is_drawn() {
        let mut sea = wave_motion::PlatformMotionConfig::preset(
            2.0,
            8.0,
            wave_motion::PlatformPreset::SemiSub,
            0,
        )
        .unwrap();
        sea.rail.x_m = 0.0;
        sea.rail.z_m = 5.0;
        let inp = LandingInputs {
            sea: Some(sea),
            wind: elektrail_aircraft::WindConfig {
                turbulence: Some(elektrail_aircraft::DrydenConfig::default()),
                ..elektrail_aircraft::WindConfig::steady(8.0, 0.0)
            },
            ..LandingInputs::default()
        };
        let grid = elektrail_aircraft::TURBULENCE_GRID_S;
        let (mut checked, mut beyond, mut carried, mut captures, mut behind) = (0, 0, 0, 0, 0);
        for seed in 0..4 {
            // (instant, place, headwind given, past the grid point after the
            // step's start, carried after the window)
            let mut pending: Vec<(f64, Vector3<f64>, f64, bool, bool)> = Vec::new();
            let mut last_t = f64::NAN;
            let ctl = LandingController::new(inp.clone(), seed, false).unwrap();
            let (rec, _) = fly_observed(ctl, &inp, seed, false, |c, w| {
                let t = c.time();
                behind += usize::from(w.time() <= t);
                pending.retain(|&(tm, pos, hw, past, after)| {
                    if w.time() < tm + 2.0 * grid {
                        return true;
                    }
                    let want = -w.velocity_at(tm, &pos).x;
                    assert_eq!(hw, want, "seed {seed}: headwind at {tm} s");
                    checked += 1;
                    beyond += usize::from(past);
                    carried += usize::from(after);
                    false
                });
                if let Some(a) = c.carriage_air().filter(|a| a.t_s != last_t) {
                    last_t = a.t_s;
                    let hw = c.carriage_inputs().env.headwind;
                    assert_eq!(hw, -a.air.x);
                    let first_after_t = (t / grid - 1e-6).ceil() * grid;
                    let past = a.t_s > first_after_t + 1e-9;
                    let after = c.attached() && !c.window_open();
                    pending.push((a.t_s, a.pos, hw, past, after));
                }
            })
            .unwrap();
            captures += usize::from(rec.capture_time_s.is_some());
        }
        eprintln!("{checked} headwinds checked, {beyond} past the grid point after the step's start, {carried} carried after the window");
        assert_eq!(behind, 0, "steps whose wind was not drawn past their start");
        assert!(checked > 250, "{checked} headwinds checked");
        assert!(
            beyond > 100,
            "{beyond} read past the step start's grid point"
        );
        assert!(carried > 50, "{carried} read carried after the window");
        assert!(captures >= 3, "{captures} captures");
    }

    /// Review 8 F4: the fine window steps began `dt_rail_s` before the
    /// predicted window start, at the first grid point at or after it, so at
    /// `dt_rail_s` < `dt_s` the window opened inside a coarse 20 ms step on
    /// most seeds (77 % at 5 ms, semisub windy): `dt_rail_s` changed the
    /// window's coupling (tracker, judging, aircraft steps), not only the
    /// carriage's integration. Now they begin `Coupling::fine_lead_s` (at
    /// least 2 `dt_s`) before it: at every `dt_rail_s` the window opens
    /// inside the fine steps.
    #[test]
    fn the_window_opens_inside_the_fine_steps_at_every_rail_step() {
        for (hs, preset) in [
            (2.0, wave_motion::PlatformPreset::SemiSub),
            (4.0, wave_motion::PlatformPreset::Barge),
        ] {
            let mut sea = wave_motion::PlatformMotionConfig::preset(hs, 8.0, preset, 0).unwrap();
            sea.rail.x_m = 0.0;
            sea.rail.z_m = 5.0;
            for dt_rail_s in [0.005, 0.01, 0.02, 0.05] {
                let mut inp = LandingInputs {
                    sea: Some(sea.clone()),
                    wind: elektrail_aircraft::WindConfig {
                        turbulence: Some(elektrail_aircraft::DrydenConfig::default()),
                        ..elektrail_aircraft::WindConfig::steady(8.0, 0.0)
                    },
                    ..LandingInputs::default()
                };
                inp.coupling.dt_rail_s = dt_rail_s;
                let mut windows = 0;
                for seed in 0..12 {
                    let mut first_fine = f64::INFINITY;
                    let ctl = LandingController::new(inp.clone(), seed, false).unwrap();
                    let (rec, _) = fly_observed(ctl, &inp, seed, false, |c, _| {
                        let t = c.time();
                        if t >= c.schedule().fine_from_s - 1e-12 {
                            first_fine = first_fine.min(t);
                        }
                    })
                    .unwrap();
                    let Some(ws) = rec.window_start_s else {
                        continue;
                    };
                    windows += 1;
                    assert!(
                        ws >= first_fine,
                        "Hs {hs} dt_rail_s {dt_rail_s} seed {seed}: window at {ws} s, \
                         fine steps from {first_fine} s"
                    );
                    assert!(ws - first_fine <= inp.coupling.fine_lead_s() + 0.02);
                }
                assert!(windows >= 10, "{windows} windows");
            }
        }
    }

    /// Harden (issue 13 leftovers, closing note 4): trace rows before the
    /// release showed the deck at rest. Now they show the deck at the
    /// waiting carriage, from a copy of the platform the landing never
    /// samples: the record is the untraced landing's byte for byte (here and
    /// in tests/replay_cli.rs), the deck moves before the release and joins
    /// the landing's own deck at the release continuously.
    #[test]
    fn the_trace_shows_the_deck_before_the_release() {
        for (preset, hs) in [
            (wave_motion::PlatformPreset::BargeParametric, 2.0),
            (wave_motion::PlatformPreset::SemiSub, 3.0),
        ] {
            let inp = LandingInputs {
                sea: Some(wave_motion::PlatformMotionConfig::preset(hs, 8.0, preset, 0).unwrap()),
                ..LandingInputs::default()
            };
            for seed in [1, 7] {
                let rec = crate::land(&inp, seed).unwrap();
                let (rec_t, trace) = crate::land_with_trace(&inp, seed).unwrap();
                assert_eq!(
                    serde_json::to_string(&rec).unwrap(),
                    serde_json::to_string(&rec_t).unwrap(),
                    "tracing changed the record"
                );
                let n = trace
                    .iter()
                    .position(|r| r.phase != crate::record::TracePhase::Approach)
                    .unwrap();
                let before = &trace[..n];
                assert!(before.len() > 100);
                let (lo, hi) = before.iter().fold((f64::MAX, f64::MIN), |(lo, hi), r| {
                    (lo.min(r.deck_pitch_rad), hi.max(r.deck_pitch_rad))
                });
                assert!(
                    hi - lo > 1e-3,
                    "the deck moves before the release: {lo} {hi}"
                );
                assert!(before.iter().all(|r| r.interface_z_m.is_finite()));
                // continuous at the release: the change over the step there
                // is of the order of the change over the step before
                let jump = |i: usize| (trace[i].deck_pitch_rad - trace[i - 1].deck_pitch_rad).abs();
                assert!(
                    jump(n) < 3.0 * jump(n - 1) + 1e-4,
                    "{} vs {}",
                    jump(n),
                    jump(n - 1)
                );
                let dz = (trace[n].interface_z_m - trace[n - 1].interface_z_m).abs();
                assert!(dz < 0.1, "interface z jumps by {dz} m at the release");
            }
        }
    }
}

//! ElektRail.fmu's landing mode (`operation = 3`): variable mapping only.
//! The synchronisation, the carriage, the interface actuators, the capture
//! judgement and the wave-off are
//! [`elektrail_offshore::landing_controller::LandingController`], the
//! controller `elektrail land` (`elektrail_offshore::land`) calls; its inputs
//! here are UavApproach's `uav.*` (true state) and `nav.*` (measurement) and
//! PlatformMotion's `platform.*` (6-DOF rigid motion at the motion reference
//! point), held over a communication step and extrapolated inside it by
//! [`LandingController::advance_held`] (docs/fmi-layer.md, "ElektRail landing
//! mode").
//!
//! FMU state: the parameters and the log of every doStep (t, h, inputs);
//! deserialising replays it through the same controller (deterministic in
//! its inputs), as UavApproach does.

use elektrail_aircraft::WindConfig;
use elektrail_offshore::landing_controller::{
    AircraftSample, ExtrapolatedMotion, HeldInputs, LandingController, NavFix,
};
use elektrail_offshore::{Criterion, LandingInputs, LandingRecord, Outcome};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use wave_motion::{RailConfig, RigidMotion};

/// Most communication steps one landing-mode instance records (its FMU state
/// replays them): 500,000 (at 1 ms, 500 s of landing; assumed).
pub const MAX_STEPS: usize = 500_000;

/// `landing.first_failed` codes: 0 none, else the index in this table + 1
/// (the record's `first_failed` key in brackets).
pub const FIRST_FAILED_CODES: [Criterion; 15] = [
    Criterion::Dx,                // 1 dx_m
    Criterion::Dy,                // 2 dy_m
    Criterion::Dvx,               // 3 dvx_m_s
    Criterion::SinkRate,          // 4 sink_rate_m_s
    Criterion::Dz,                // 5 dz_m
    Criterion::Dyaw,              // 6 dyaw_rad
    Criterion::Dpitch,            // 7 dpitch_rad
    Criterion::Droll,             // 8 droll_rad
    Criterion::StopWithinRail,    // 9 stop_x_m
    Criterion::UavAccel,          // 10 uav_accel_m_s2
    Criterion::CarriageAccel,     // 11 carriage_accel_m_s2
    Criterion::CordElongation,    // 12 cord_strain
    Criterion::NeverSynchronised, // 13 never_synchronised
    Criterion::StrokeUnreachable, // 14 stroke_unreachable
    Criterion::TimeLimit,         // 15 time_limit
];

/// `landing.margin.<key>` while the window has not opened (the record's −∞;
/// FMU outputs must be finite).
pub const MARGIN_NOT_JUDGED: f64 = -1e300;

/// `landing.fine_from` / `landing.window_end` while the instant is not yet
/// known (the schedule's +∞; FMU outputs must be finite). UavApproach's
/// inputs of the same names take it as "not yet" through the same rule
/// ([`elektrail_offshore::Coupling::step_at`] compares times only).
pub const SCHEDULE_NOT_YET: f64 = 1e300;

/// The margins output as `landing.margin.<key>`, in value-reference order.
pub const MARGIN_KEYS: [Criterion; 12] = Criterion::WITH_MARGIN;

/// The `landing.first_failed` code of a record's `first_failed` key.
pub fn first_failed_code(key: Option<&str>) -> i32 {
    key.and_then(|k| FIRST_FAILED_CODES.iter().position(|c| c.key() == k))
        .map_or(0, |i| i as i32 + 1)
}

/// Landing-mode parameters (fixed after initialisation).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LandingParams {
    /// Mean wind at 20 ft [m/s] and the direction it comes from [rad], and
    /// frame A's origin height [m]: UavApproach's `wind.w20`, `wind.from`,
    /// `wind.origin_height` (the carriage's headwind is `wind.headwind` at
    /// the origin plus the mean shear to the interface's height).
    pub w20_m_s: f64,
    pub from_rad: f64,
    pub origin_height_m: f64,
    /// The rail's reference point and heading in platform axes (PlatformMotion's `rail.*`).
    pub rail: [f64; 4],
}

impl Default for LandingParams {
    fn default() -> Self {
        Self {
            w20_m_s: 0.0,
            from_rad: 0.0,
            origin_height_m: 10.0,
            rail: [0.0; 4],
        }
    }
}

impl LandingParams {
    /// The wind configuration whose mean profile the carriage's headwind uses.
    pub fn wind(&self) -> WindConfig {
        let mut w = WindConfig::steady(self.w20_m_s, self.from_rad);
        w.origin_height_m = self.origin_height_m;
        w
    }
    pub fn rail(&self) -> RailConfig {
        RailConfig {
            x_m: self.rail[0],
            y_m: self.rail[1],
            z_m: self.rail[2],
            axis_heading_rad: self.rail[3],
        }
    }
}

/// The landing-mode inputs, as set by the master (plain data).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LandingFmuInputs {
    /// uav.x, y, z, vx, vy, vz, roll, pitch, yaw.
    pub uav: [f64; 9],
    pub nav_valid: bool,
    /// nav.x, y, z, vx, vy, vz, yaw, t_sample (master time).
    pub nav: [f64; 8],
    /// platform.surge … yaw, _rate, _acc.
    pub platform: [f64; 18],
}

impl LandingFmuInputs {
    /// Every value (and the headwind `wind.headwind`, when given) finite and inside its
    /// variable's declared [min, max] in ElektRail's table — the bounds
    /// fmi2SetReal holds a live input to, so a replayed step log cannot
    /// drive the controller with values a live call would refuse (review 4,
    /// F3; before, a log was held to ±1e9 only). Errors name the variable.
    pub fn check(&self, headwind: Option<f64>) -> Result<(), String> {
        use super::elektrail::{vr, ElektRail};
        use crate::CoSimModel;
        let blocks: [(u32, &[f64]); 3] = [
            (vr::UAV_X, &self.uav),
            (vr::NAV_X, &self.nav),
            (vr::PLATFORM, &self.platform),
        ];
        for v in ElektRail::variables() {
            let r = v.value_reference;
            let x = if r == vr::HEADWIND {
                match headwind {
                    Some(h) => h,
                    None => continue,
                }
            } else {
                match blocks
                    .iter()
                    .find(|(r0, xs)| (*r0..*r0 + xs.len() as u32).contains(&r))
                {
                    Some((r0, xs)) => xs[(r - r0) as usize],
                    None => continue,
                }
            };
            v.check_value(x).map_err(|e| format!("'{}': {e}", v.name))?;
        }
        Ok(())
    }

    /// The controller's held inputs at local time τ = t − startTime.
    pub fn held(&self, headwind: f64, start_time: f64) -> HeldInputs {
        let u = &self.uav;
        let n = &self.nav;
        let mut m = RigidMotion::default();
        m.disp.copy_from_slice(&self.platform[0..6]);
        m.vel.copy_from_slice(&self.platform[6..12]);
        m.acc.copy_from_slice(&self.platform[12..18]);
        HeldInputs {
            aircraft: AircraftSample {
                pos: Vector3::new(u[0], u[1], u[2]),
                vel: Vector3::new(u[3], u[4], u[5]),
                roll: u[6],
                pitch: u[7],
                yaw: u[8],
            },
            fix: self.nav_valid.then(|| NavFix {
                pos: Vector3::new(n[0], n[1], n[2]),
                vel: Vector3::new(n[3], n[4], n[5]),
                yaw: n[6],
                t_sample: n[7] - start_time,
            }),
            headwind_origin_m_s: headwind,
            platform: m,
        }
    }
}

/// One recorded doStep.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StepLog {
    pub t: f64,
    pub h: f64,
    pub inputs: LandingFmuInputs,
    pub headwind: f64,
}

/// What the outputs read (from the controller's record after each step).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LandingOut {
    /// 0 running, 1 success, 2 failed.
    pub result: i32,
    pub first_failed: i32,
    pub margins: [f64; 12],
    /// Capture time in master time [s], −1 when none.
    pub capture_time: f64,
    pub stop_x: f64,
    pub wave_off: bool,
    /// The landing's step schedule at the step's end
    /// ([`LandingController::schedule`]): planned, and the fine-step start
    /// and window end in master time ([`SCHEDULE_NOT_YET`] while unknown),
    /// for UavApproach's `landing.*` inputs.
    pub planned: bool,
    pub fine_from: f64,
    pub window_end: f64,
}

/// A schedule instant in master time, [`SCHEDULE_NOT_YET`] for +∞.
fn schedule_time(t: f64, start_time: f64) -> f64 {
    if t.is_finite() {
        t + start_time
    } else {
        SCHEDULE_NOT_YET
    }
}

impl LandingOut {
    fn of(
        rec: &LandingRecord,
        finished: bool,
        start_time: f64,
        schedule: &elektrail_offshore::StepSchedule,
    ) -> Self {
        let mut margins = [0.0; 12];
        for (m, c) in margins.iter_mut().zip(MARGIN_KEYS) {
            *m = rec
                .margins
                .get(c.key())
                .copied()
                .unwrap_or(f64::NEG_INFINITY)
                .max(MARGIN_NOT_JUDGED);
        }
        Self {
            result: match (finished, rec.result) {
                (false, _) => 0,
                (true, Outcome::Success) => 1,
                (true, Outcome::Failed) => 2,
            },
            first_failed: if finished {
                first_failed_code(rec.first_failed.as_deref())
            } else {
                0
            },
            margins,
            capture_time: rec.capture_time_s.map_or(-1.0, |t| t + start_time),
            stop_x: rec.stop_x_m,
            wave_off: rec.wave_off,
            planned: schedule.planned,
            fine_from: schedule_time(schedule.fine_from_s, start_time),
            window_end: schedule_time(schedule.window_end_s, start_time),
        }
    }
}

/// The controller over FMU inputs (cloneable, not serialised: rebuilt by replay).
#[derive(Clone)]
pub struct Controller(pub Box<LandingController<ExtrapolatedMotion>>);

impl std::fmt::Debug for Controller {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "LandingController(t = {})", self.0.time())
    }
}

/// The landing mode's running part.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct LandingMode {
    /// Initialised (exitInitializationMode passed): the controller exists.
    pub started: bool,
    pub params: LandingParams,
    pub inputs: LandingFmuInputs,
    pub log: Vec<StepLog>,
    pub out: Option<LandingOut>,
    #[serde(skip)]
    pub ctl: Option<Controller>,
}

impl LandingMode {
    /// The landing inputs of the controller: the landing's defaults with the
    /// FMU's paper parameters and solver tolerance (`solver.rtol` = the
    /// landing's `coupling.rtol`; set 1e-4, `Coupling::default().rtol`, to match
    /// `elektrail land`).
    pub fn landing_inputs(
        params: &elektrail_model::Parameters,
        x_br_i: Option<f64>,
        rtol: f64,
    ) -> LandingInputs {
        let mut inp = LandingInputs {
            params: params.clone(),
            x_br_i,
            ..LandingInputs::default()
        };
        inp.coupling.rtol = rtol;
        inp
    }

    /// Start the controller (exitInitializationMode).
    pub fn start(
        &mut self,
        params: &elektrail_model::Parameters,
        x_br_i: Option<f64>,
        rtol: f64,
    ) -> Result<(), String> {
        let inp = Self::landing_inputs(params, x_br_i, rtol);
        let ctl = LandingController::with_motion_source(
            inp,
            0,
            ExtrapolatedMotion::default(),
            self.params.rail(),
        )
        .map_err(|e| e.to_string())?;
        self.ctl = Some(Controller(Box::new(ctl)));
        self.started = true;
        self.log.clear();
        self.out = None;
        Ok(())
    }

    /// One communication step (atomic: the state changes only on success).
    pub fn step(&mut self, t: f64, h: f64, headwind: f64, start_time: f64) -> Result<(), String> {
        if self.ended() {
            // the landing has finished, aborted or timed out: a step only
            // moves the master's clock (the controller keeps its end time),
            // so it is neither logged nor counted against MAX_STEPS — a
            // master may step on past the end for as long as it likes
            // (review 4, F1: fmi2Error at 500 000 steps after the end)
            self.inputs.check(Some(headwind))?;
            return Ok(());
        }
        if self.log.len() >= MAX_STEPS {
            return Err(format!(
                "{MAX_STEPS} communication steps recorded (the FMU state replays them): the limit of one instance"
            ));
        }
        self.inputs.check(Some(headwind))?;
        let ctl = self.ctl.as_ref().ok_or("doStep before initialisation")?;
        let mut next = ctl.clone();
        let held = self.inputs.held(headwind, start_time);
        Self::advance(&mut next, h, &held, &self.params)?;
        let out = Self::output(&next, start_time);
        self.ctl = Some(next);
        self.out = Some(out);
        self.log.push(StepLog {
            t,
            h,
            inputs: self.inputs,
            headwind,
        });
        Ok(())
    }

    fn advance(
        c: &mut Controller,
        h: f64,
        held: &HeldInputs,
        p: &LandingParams,
    ) -> Result<(), String> {
        c.0.advance_held(h, held, &p.wind())
            .map(|_| ())
            .map_err(|e| e.to_string())
    }

    /// The controller exists and its landing has ended (finished, aborted
    /// or out of time).
    pub fn ended(&self) -> bool {
        self.ctl
            .as_ref()
            .is_some_and(|c| c.0.is_finished() || c.0.aborted() || c.0.timed_out())
    }

    fn output(c: &Controller, start_time: f64) -> LandingOut {
        let finished = c.0.is_finished() || c.0.aborted() || c.0.timed_out();
        LandingOut::of(&c.0.record(), finished, start_time, &c.0.schedule())
    }

    /// Rebuild the controller from the log (FMU state deserialisation).
    pub fn replay(
        &mut self,
        params: &elektrail_model::Parameters,
        x_br_i: Option<f64>,
        rtol: f64,
        start_time: f64,
    ) -> Result<(), String> {
        let log = std::mem::take(&mut self.log);
        if log.len() > MAX_STEPS {
            return Err(format!("{} step records (at most {MAX_STEPS})", log.len()));
        }
        let inputs = self.inputs;
        self.start(params, x_br_i, rtol)?;
        for l in &log {
            if !(l.t.is_finite() && l.h.is_finite() && l.h > 0.0) {
                return Err(format!("invalid step record at t = {}", l.t));
            }
            self.inputs = l.inputs;
            self.step(l.t, l.h, l.headwind, start_time)?;
        }
        self.inputs = inputs;
        Ok(())
    }

    /// Plain-data consistency of a deserialised landing mode: finite values,
    /// no steps before initialisation (the replay checks the rest).
    pub fn check(&self) -> Result<(), String> {
        let p = &self.params;
        for (n, x) in [
            ("wind.w20", p.w20_m_s),
            ("wind.from", p.from_rad),
            ("wind.origin_height", p.origin_height_m),
        ] {
            if !x.is_finite() {
                return Err(format!("{n} = {x} is not finite"));
            }
        }
        if p.rail.iter().any(|x| !x.is_finite()) {
            return Err("rail.* not finite".into());
        }
        self.inputs.check(None)?;
        if !self.started && !self.log.is_empty() {
            return Err("steps recorded before initialisation".into());
        }
        if self.log.len() > MAX_STEPS {
            return Err(format!(
                "{} step records (at most {MAX_STEPS})",
                self.log.len()
            ));
        }
        for l in &self.log {
            l.inputs
                .check(Some(l.headwind))
                .map_err(|e| format!("step record at t = {}: {e}", l.t))?;
        }
        Ok(())
    }

    /// The step log against the restored clock (`time`, `start_time`): the
    /// steps follow on from startTime and end at `time`, or before it once
    /// the landing has ended (later steps are not logged). Call after
    /// [`Self::replay`].
    pub fn check_times(&self, time: f64, start_time: f64) -> Result<(), String> {
        if !self.started {
            return Ok(());
        }
        crate::state_bytes::check_step_times(
            self.log.iter().map(|l| (l.t, l.h)),
            start_time,
            time,
            self.ended(),
        )
    }

    /// The outputs (running placeholders before the first step).
    pub fn out(&self) -> LandingOut {
        self.out.unwrap_or(LandingOut {
            result: 0,
            first_failed: 0,
            margins: [MARGIN_NOT_JUDGED; 12],
            capture_time: -1.0,
            stop_x: self.ctl.as_ref().map_or(0.0, |c| c.0.carriage_x()),
            wave_off: false,
            planned: false,
            fine_from: SCHEDULE_NOT_YET,
            window_end: SCHEDULE_NOT_YET,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Review 4, F5: every `Criterion` has exactly one `landing.first_failed`
    /// code, in the documented order, and a record's key maps to it (the
    /// exhaustive match fails to compile when a criterion is added to the
    /// offshore crate without a code here).
    #[test]
    fn every_criterion_has_one_first_failed_code() {
        fn code(c: Criterion) -> i32 {
            match c {
                Criterion::Dx => 1,
                Criterion::Dy => 2,
                Criterion::Dvx => 3,
                Criterion::SinkRate => 4,
                Criterion::Dz => 5,
                Criterion::Dyaw => 6,
                Criterion::Dpitch => 7,
                Criterion::Droll => 8,
                Criterion::StopWithinRail => 9,
                Criterion::UavAccel => 10,
                Criterion::CarriageAccel => 11,
                Criterion::CordElongation => 12,
                Criterion::NeverSynchronised => 13,
                Criterion::StrokeUnreachable => 14,
                Criterion::TimeLimit => 15,
            }
        }
        let mut keys: Vec<&str> = FIRST_FAILED_CODES.iter().map(|c| c.key()).collect();
        for (i, c) in FIRST_FAILED_CODES.iter().enumerate() {
            assert_eq!(code(*c), i as i32 + 1, "{}", c.key());
            assert_eq!(first_failed_code(Some(c.key())), i as i32 + 1);
        }
        keys.sort_unstable();
        keys.dedup();
        assert_eq!(keys.len(), FIRST_FAILED_CODES.len(), "keys unique");
        assert_eq!(first_failed_code(None), 0);
        assert_eq!(first_failed_code(Some("no_such_criterion")), 0);
        for c in MARGIN_KEYS {
            assert!(FIRST_FAILED_CODES.contains(&c), "{}", c.key());
        }
    }

    /// Review 4, F1: once the landing has ended (here: out of time, the
    /// aircraft never measured), further doSteps are not logged, so a master
    /// can step past the end without reaching [`MAX_STEPS`]; bad inputs are
    /// still refused there.
    #[test]
    fn steps_after_the_end_are_not_logged() {
        let mut m = LandingMode::default();
        m.start(&elektrail_model::Parameters::default(), None, 1e-6)
            .unwrap();
        let mut t = 0.0;
        let mut n = 0;
        while !m.ended() {
            m.step(t, 1.0, 0.0, 0.0).unwrap();
            t += 1.0;
            n += 1;
            assert!(n < 10_000, "the landing never ended");
        }
        let logged = m.log.len();
        assert_eq!(logged, n, "every step up to the end is logged");
        let out = m.out();
        for _ in 0..1000 {
            m.step(t, 1.0, 0.0, 0.0).unwrap();
            t += 1.0;
        }
        assert_eq!(m.log.len(), logged);
        assert_eq!(m.out(), out, "outputs unchanged after the end");
        assert!(m.step(t, 1.0, f64::NAN, 0.0).is_err());
        m.inputs.uav[0] = f64::INFINITY;
        assert!(m.step(t, 1.0, 0.0, 0.0).is_err());
    }
}

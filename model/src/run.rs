//! A whole landing or take-off on the rail, steppable in time for
//! co-simulation: BLLS release and acceleration, synchronisation at the target
//! speed, travel to the far BLLS, deceleration, stop. Phase switches are
//! located events inside [`Run::advance`], so results do not depend on how
//! the caller slices time. Inputs (deck motion, headwind, motor command) are
//! held constant over each `advance` call (zero-order hold).
//!
//! Rail geometry: eq. 20 places the carriage's start at
//! x₀ = l_BLLS,acc − 2 e_i b0; the deceleration trolley waits at x_br,i (eq. 24).

use serde::{Deserialize, Serialize};

use crate::cord::{self, Branch};
use crate::forces::{Environment, Group, Side};
use crate::ode::Tolerances;
use crate::params::Parameters;
use crate::phase::{l_blls_acc, simulate_phase, ModelError, PaperPhase};
use crate::segment::{self, Drive, Event, SegmentSpec, State, NY};

/// Which operation the run performs (FMU `operation`: 1 landing, 2 take-off).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Operation {
    Landing = 1,
    Takeoff = 2,
}

impl Operation {
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            1 => Some(Operation::Landing),
            2 => Some(Operation::Takeoff),
            _ => None,
        }
    }
}

/// Take-off: a carriage that meets the deceleration trolley within this
/// relative distance of v_sync has lifted the UAV off (a tie of the TargetSpeed
/// and Position events, see `Run::meet_trolley`), not overrun the rail.
pub const TAKEOFF_TIE_RTOL: f64 = 1e-6;

/// Phase of a run (FMU output `phase`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RunPhase {
    /// Trolley pushes the carriage (Table 1, acceleration).
    BllsAcceleration = 1,
    /// Stroke ended before v_sync: motor (and thrust) only.
    MotorAcceleration = 2,
    /// Landing: carriage holds v_sync for t_sync, UAV captured at the end.
    Synchronisation = 3,
    /// Carriage holds v_sync until it meets the deceleration trolley.
    Cruise = 4,
    /// Deceleration BLLS with motor braking (Table 1, deceleration).
    BllsDeceleration = 5,
    /// At rest: run complete.
    Stopped = 6,
    /// Run cannot continue: cord elongation beyond e_max, or the carriage came
    /// to rest before reaching the deceleration BLLS.
    Failed = 7,
}

/// Largest number of segments (phase switches + communication-point ends) one
/// [`Run::advance`] call may integrate. A run has at most six phases, so a
/// call needing more cannot progress: [`ModelError::NoProgress`].
pub const MAX_SEGMENTS_PER_ADVANCE: usize = 64;

/// Why a run entered [`RunPhase::Failed`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, thiserror::Error)]
#[serde(rename_all = "snake_case")]
pub enum Failure {
    /// The carriage came to rest (or was held by friction) before it reached
    /// the deceleration trolley at x_br,i.
    #[error("carriage came to rest at t = {} s, x = {} m in phase {phase:?}, before the deceleration trolley at x_br_i = {} m: the drive cannot overcome drag, friction and slope", crate::number::Shown(*.t), crate::number::Shown(*.x), crate::number::Shown(*.x_br_i))]
    RestBeforeDeceleration {
        t: f64,
        x: f64,
        x_br_i: f64,
        phase: RunPhase,
    },
    /// The cord elongation reached e_max, beyond the validity of eq. 2.
    #[error("cord elongation reached e_max = {} at t = {} s, x = {} m in phase {phase:?}: the eq. 2 polynomials are not valid beyond it", crate::number::Shown(*.e_max), crate::number::Shown(*.t), crate::number::Shown(*.x))]
    CordLimit {
        t: f64,
        x: f64,
        e_max: f64,
        phase: RunPhase,
    },
}

/// Inputs of a run, held over each `advance` call.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Rail-frame environment (deck pitch, rail-point accelerations, headwind).
    pub env: Environment,
    /// When true, the motor force is `motor_force_cmd` (clamped to [−F_br, F_m])
    /// in every phase instead of the built-in schedule.
    pub motor_external: bool,
    /// Commanded motor force along x [N].
    pub motor_force_cmd: f64,
}

/// Fixed configuration of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunConfig {
    pub params: Parameters,
    pub operation: Operation,
    /// Rail position of the waiting deceleration trolley x_br,i [m].
    pub x_br_i: f64,
    pub tol: Tolerances,
}

impl RunConfig {
    /// Paper parameters, the given operation, and the rail from [`default_x_br_i`].
    pub fn new(params: Parameters, operation: Operation) -> Result<Self, ModelError> {
        let x_br_i = default_x_br_i(&params)?;
        Ok(Self {
            params,
            operation,
            x_br_i,
            tol: Tolerances::default(),
        })
    }
}

/// Carriage start x₀ = l_BLLS,acc − 2 e_i b0 [m] (eqs. 1, 20, 23).
pub fn x_start(p: &Parameters) -> f64 {
    l_blls_acc(p) - cord::x_bl_for_strain(p.e_i, p.bls_acc.b0)
}

/// Where the deceleration trolley waits so that both operations fit on one
/// rail on fixed ground [m]: the larger of the landing's position after the
/// sync window (x₀ + Δx_la + v_sync t_sync), the take-off's position at
/// v_sync (x₀ + Δx_ta) and the end of the acceleration BLLS (eq. 27's first
/// term, measured from the rail origin instead of the carriage start).
pub fn default_x_br_i(p: &Parameters) -> Result<f64, ModelError> {
    let tol = Tolerances::default();
    let la = simulate_phase(p, PaperPhase::LandingAcceleration, tol)?;
    let ta = simulate_phase(p, PaperPhase::TakeoffAcceleration, tol)?;
    Ok(x_br_i_for(p, la.distance_m, ta.distance_m))
}

/// [`default_x_br_i`] from already simulated paper-phase distances Δx_la and
/// Δx_ta [m] (Tables 8, 10).
pub fn x_br_i_for(p: &Parameters, dx_la: f64, dx_ta: f64) -> f64 {
    let x0 = x_start(p);
    (x0 + dx_la + p.v_sync * p.t_sync)
        .max(x0 + dx_ta)
        .max(l_blls_acc(p))
}

/// The outputs of a run at its current time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Outputs {
    pub x: f64,
    pub v: f64,
    pub a: f64,
    /// Trolley position in BLLS coordinates of the coupled trolley [m]; 0 when none.
    pub x_bl: f64,
    /// Cord strain of the coupled trolley [-]; 0 when none.
    pub strain: f64,
    /// Total cord force F_e (eq. 3) [N]; 0 when no trolley is coupled.
    pub f_e: f64,
    /// Motor force along x [N].
    pub f_motor: f64,
    pub phase: i32,
    pub uav_attached: bool,
    /// Latched: some acceleration exceeded its limit (5 g with UAV, 10 g without).
    pub limits_exceeded: bool,
}

/// A landing or take-off in progress. Plain data: clone it to save the state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Run {
    pub cfg: RunConfig,
    /// Time [s].
    pub t: f64,
    pub phase: RunPhase,
    /// `[x, v, W…]` of the active segment.
    pub y: State,
    pub uav_attached: bool,
    /// End of the landing synchronisation window [s].
    pub t_sync_end: f64,
    pub limits_exceeded: bool,
    /// Largest |a| so far [m/s²].
    pub peak_abs_accel: f64,
    /// Energy absorbed by the trolley's shock absorber at impact [J].
    pub impact_loss_j: f64,
    /// Take-off only: the carriage met the deceleration trolley before v_sync.
    pub takeoff_overrun: bool,
    /// Located phase switches: (time [s], phase entered).
    pub switches: Vec<(f64, RunPhase)>,
    /// Why the run is [`RunPhase::Failed`], if it is.
    #[serde(default)]
    pub failure: Option<Failure>,
    /// Landing only: the caller decides the capture ([`Run::capture_uav`]);
    /// the window's end then does not attach the UAV (a wave-off: the empty
    /// carriage cruises on and decelerates). Default false: the UAV is
    /// captured at the end of the window, as in the paper.
    #[serde(default)]
    pub caller_captures: bool,
    /// Work done by each force term [J] in each phase, pushed when the phase
    /// is left: (phase, [W_cord, W_motor, W_thrust, W_drag, W_friction,
    /// W_gravity, W_frame]) (segment state order).
    #[serde(default)]
    pub phase_work: Vec<(RunPhase, [f64; NY - 2])>,
    /// Carry the integrator's step-size proposal from one [`Run::advance`]
    /// call to the next while the segment goes on (reset at every phase
    /// switch, [`Run::capture_uav`] and the time-triggered end of the
    /// synchronisation window included).
    /// Default false (each call starts at 0.1 h_max, as the FMU and `elektrail
    /// run` do); the offshore coupling, which advances in many short
    /// intervals, sets it: same error control, no step-size ramp-up per call.
    #[serde(default)]
    pub carry_step: bool,
    /// The carried proposal [s] (`None`: start afresh).
    #[serde(default)]
    pub h_next: Option<f64>,
}

impl Run {
    /// A run at t = 0 at rest at the carriage start, ready to release the BLLS.
    pub fn new(cfg: RunConfig) -> Result<Self, ModelError> {
        Self::new_at(cfg, 0.0)
    }

    /// A run whose BLLS release happens at time `t0` [s].
    pub fn new_at(cfg: RunConfig, t0: f64) -> Result<Self, ModelError> {
        cfg.params.validate()?;
        if !(cfg.x_br_i.is_finite() && cfg.x_br_i > x_start(&cfg.params)) {
            return Err(ModelError::Param(crate::params::ParamError {
                field: "x_br_i".into(),
                value: crate::number::shown(cfg.x_br_i),
                allowed: format!(
                    "finite and > carriage start x0 = {} m",
                    x_start(&cfg.params)
                ),
            }));
        }
        let mut y = [0.0; NY];
        y[0] = x_start(&cfg.params);
        let uav = cfg.operation == Operation::Takeoff;
        if !t0.is_finite() {
            return Err(ModelError::Param(crate::params::ParamError {
                field: "start_time".into(),
                value: crate::number::shown(t0),
                allowed: "a finite time in s".into(),
            }));
        }
        Ok(Self {
            cfg,
            t: t0,
            phase: RunPhase::BllsAcceleration,
            y,
            uav_attached: uav,
            t_sync_end: f64::INFINITY,
            limits_exceeded: false,
            peak_abs_accel: 0.0,
            impact_loss_j: 0.0,
            takeoff_overrun: false,
            switches: vec![(t0, RunPhase::BllsAcceleration)],
            failure: None,
            caller_captures: false,
            phase_work: Vec::new(),
            carry_step: false,
            h_next: None,
        })
    }

    fn group(&self) -> Group {
        let trolley = matches!(
            self.phase,
            RunPhase::BllsAcceleration | RunPhase::BllsDeceleration
        );
        Group {
            trolley,
            carriage: true,
            uav: self.uav_attached,
        }
    }

    /// The segment the run is in, for the given inputs.
    pub fn spec(&self, inputs: &Inputs) -> SegmentSpec {
        let p = &self.cfg.params;
        let thrust = if self.uav_attached && self.cfg.operation == Operation::Takeoff {
            p.thrust
        } else {
            0.0
        };
        let mut drive = match self.phase {
            RunPhase::BllsAcceleration | RunPhase::MotorAcceleration => {
                Drive::accelerating(p, thrust)
            }
            RunPhase::Synchronisation | RunPhase::Cruise => Drive::HoldSpeed { thrust },
            RunPhase::BllsDeceleration => Drive::decelerating(p, thrust),
            RunPhase::Stopped | RunPhase::Failed => Drive::Constant {
                f_motor: 0.0,
                thrust: 0.0,
            },
        };
        if inputs.motor_external {
            drive = Drive::Constant {
                f_motor: inputs.motor_force_cmd.clamp(-p.f_br, p.f_m),
                thrust,
            };
        }
        let side = match self.phase {
            RunPhase::BllsAcceleration => Some(Side::Acceleration),
            RunPhase::BllsDeceleration => Some(Side::Deceleration),
            _ => None,
        };
        // TargetSpeed, StrokeEnd, Rest, Position, CordLimit
        // Rest before the deceleration BLLS means the run cannot be completed.
        let events = match self.phase {
            RunPhase::BllsAcceleration => [true, true, true, true, true],
            RunPhase::MotorAcceleration => [true, false, true, true, false],
            RunPhase::Synchronisation | RunPhase::Cruise => [false, false, true, true, false],
            RunPhase::BllsDeceleration => [false, false, true, false, true],
            RunPhase::Stopped | RunPhase::Failed => [false; 5],
        };
        SegmentSpec {
            group: self.group(),
            side,
            drive,
            l_acc: l_blls_acc(p),
            x_br_i: self.cfg.x_br_i,
            v_target: p.v_sync,
            x_stop: self.cfg.x_br_i,
            branch_hold: if side == Some(Side::Deceleration) {
                Branch::Stretch
            } else {
                Branch::Rebound
            },
            events,
        }
    }

    /// Advance to `t_end` [s] with `inputs` held, switching phases at located events.
    /// Bounded work: each segment has the step budget of [`crate::ode::Budget`],
    /// samples are not stored (O(1) memory), and at most
    /// [`MAX_SEGMENTS_PER_ADVANCE`] segments are integrated per call.
    pub fn advance(&mut self, t_end: f64, inputs: &Inputs) -> Result<(), ModelError> {
        if t_end.is_nan() {
            return Err(ModelError::Param(crate::params::ParamError {
                field: "t_end".into(),
                value: crate::number::shown(t_end),
                allowed: "a time in s, not NaN".into(),
            }));
        }
        let mut segments = 0usize;
        while self.t < t_end && !self.is_finished() {
            segments += 1;
            if segments > MAX_SEGMENTS_PER_ADVANCE {
                return Err(ModelError::NoProgress {
                    t: self.t,
                    t_end,
                    segments: MAX_SEGMENTS_PER_ADVANCE,
                    phase: self.phase as i32,
                });
            }
            let before_decel = !matches!(self.phase, RunPhase::BllsDeceleration);
            if before_decel && self.y[0] >= self.cfg.x_br_i {
                // Already at (or past) the waiting trolley: meet it now.
                self.meet_trolley();
                continue;
            }
            let spec = self.spec(inputs);
            let p = &self.cfg.params;
            let t_stop = if self.phase == RunPhase::Synchronisation {
                t_end.min(self.t_sync_end)
            } else {
                t_end
            };
            // Peak |a| over the samples a recorded segment would hold; the last
            // one is held back because an event end replaces it by the snapped state.
            let mut peak = 0.0_f64;
            let mut last: Option<f64> = None;
            let h0 = if self.carry_step { self.h_next } else { None };
            // (the acceleration of each sampled state is the integrator's rate dy[1])
            let seg = segment::run_with_rates(
                spec,
                p,
                &inputs.env,
                self.t,
                self.y,
                t_stop,
                self.cfg.tol,
                h0,
                |_, _, dy| {
                    if let Some(a) = last.replace(dy[1]) {
                        peak = peak.max(a.abs());
                    }
                    Ok(())
                },
            )?;
            let a_last = if seg.end == Event::EndTime {
                last.unwrap_or(0.0)
            } else {
                segment::sample(&spec, p, &inputs.env, seg.t1, &seg.y1).a
            };
            peak = peak.max(a_last.abs());
            let accel_limit = spec.group.accel_limit(p);
            let (t_sync, e_max) = (p.t_sync, p.e_max);
            self.peak_abs_accel = self.peak_abs_accel.max(peak);
            if peak > accel_limit * (1.0 + 1e-12) {
                self.limits_exceeded = true;
            }
            // EndTime: the interval is done, also when it was shorter than the
            // integrator resolves (≤ 1e-15 relative, e.g. t_end one ulp past t)
            self.t = if seg.end == Event::EndTime {
                t_stop
            } else {
                seg.t1
            };
            self.y = seg.y1;
            self.h_next = (seg.end == Event::EndTime).then_some(seg.h_next);
            match seg.end {
                Event::EndTime => {
                    if self.phase == RunPhase::Synchronisation && self.t >= self.t_sync_end {
                        // captured at the end of the window, unless the caller
                        // decides (then no capture by now is a wave-off)
                        self.uav_attached |= !self.caller_captures;
                        self.switch(RunPhase::Cruise);
                    }
                }
                Event::TargetSpeed => {
                    if self.cfg.operation == Operation::Takeoff {
                        self.uav_attached = false; // lift-off at v_sync
                        self.switch(RunPhase::Cruise);
                    } else {
                        self.t_sync_end = self.t + t_sync;
                        self.switch(RunPhase::Synchronisation);
                    }
                }
                Event::StrokeEnd => self.switch(RunPhase::MotorAcceleration),
                Event::Position => self.meet_trolley(),
                Event::Rest if self.phase == RunPhase::BllsDeceleration => {
                    self.switch(RunPhase::Stopped)
                }
                Event::Rest => self.fail(Failure::RestBeforeDeceleration {
                    t: self.t,
                    x: self.y[0],
                    x_br_i: self.cfg.x_br_i,
                    phase: self.phase,
                }),
                Event::CordLimit => self.fail(Failure::CordLimit {
                    t: self.t,
                    x: self.y[0],
                    e_max,
                    phase: self.phase,
                }),
            }
        }
        // A finished run holds its state while the clock goes on.
        if self.is_finished() {
            self.t = self.t.max(t_end);
        }
        Ok(())
    }

    fn fail(&mut self, why: Failure) {
        self.failure = Some(why);
        self.switch(RunPhase::Failed);
    }

    fn meet_trolley(&mut self) {
        if self.cfg.operation == Operation::Takeoff && self.uav_attached {
            if self.y[1] >= self.cfg.params.v_sync * (1.0 - TAKEOFF_TIE_RTOL) {
                // v_sync and the trolley are reached at the same point (the
                // default rail puts the trolley exactly at the take-off's v_sync
                // point): which event is located first is integration noise
                // that depends on the communication grid. Lift-off first, as
                // when TargetSpeed fires just before Position.
                self.uav_attached = false;
                self.switch(RunPhase::Cruise);
            } else {
                self.takeoff_overrun = true;
            }
        }
        if self.phase == RunPhase::Synchronisation && !self.caller_captures {
            self.uav_attached = true; // window cut short by the rail: captured on impact
        }
        self.impact();
        self.switch(RunPhase::BllsDeceleration);
    }

    /// Perfectly plastic impact with the waiting trolley (momentum conserved;
    /// the shock absorber of §2.1 takes the energy difference): assumed.
    fn impact(&mut self) {
        let p = &self.cfg.params;
        let m = p.mass(false, true, self.uav_attached);
        let v = self.y[1];
        let v_after = m * v / (m + p.m_bt);
        self.impact_loss_j += 0.5 * m * v * v - 0.5 * (m + p.m_bt) * v_after * v_after;
        self.y[1] = v_after;
    }

    /// Capture the UAV now (landing with [`Run::caller_captures`], during the
    /// synchronisation window): a perfectly plastic along-rail impact of the
    /// UAV arriving at rail-relative speed `v_uav` [m/s] (momentum conserved,
    /// assumed), then the carriage cruises to the deceleration trolley.
    /// Returns false (and changes nothing) outside the window or when the UAV
    /// is already on.
    pub fn capture_uav(&mut self, v_uav: f64) -> bool {
        if self.phase != RunPhase::Synchronisation || self.uav_attached || !v_uav.is_finite() {
            return false;
        }
        let p = &self.cfg.params;
        let m_c = p.mass(false, true, false);
        self.y[1] = (m_c * self.y[1] + p.m_uav * v_uav) / (m_c + p.m_uav);
        self.uav_attached = true;
        self.switch(RunPhase::Cruise);
        true
    }

    fn switch(&mut self, to: RunPhase) {
        let mut w = [0.0; NY - 2];
        w.copy_from_slice(&self.y[2..]);
        self.phase_work.push((self.phase, w));
        self.phase = to;
        self.switches.push((self.t, to));
        self.y[2..].iter_mut().for_each(|w| *w = 0.0);
        // a new phase (also the time-triggered end of synchronisation and a
        // capture, which change the mass and the speed) starts afresh
        self.h_next = None;
    }

    /// Outputs at the current time for the inputs in force.
    pub fn outputs(&self, inputs: &Inputs) -> Outputs {
        let spec = self.spec(inputs);
        let moving = !matches!(self.phase, RunPhase::Stopped | RunPhase::Failed);
        let s = segment::sample(&spec, &self.cfg.params, &inputs.env, self.t, &self.y);
        Outputs {
            x: self.y[0],
            v: self.y[1],
            a: if moving { s.a } else { 0.0 },
            x_bl: if s.x_bl.is_nan() { 0.0 } else { s.x_bl },
            strain: if s.strain.is_nan() { 0.0 } else { s.strain },
            f_e: s.forces.f_e,
            f_motor: if moving { s.forces.f_motor } else { 0.0 },
            phase: self.phase as i32,
            uav_attached: self.uav_attached,
            limits_exceeded: self.limits_exceeded,
        }
    }

    pub fn is_finished(&self) -> bool {
        matches!(self.phase, RunPhase::Stopped | RunPhase::Failed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The run failures show their numbers through [`crate::number::Shown`]
    /// (`{}` wrote 1e-300 as a 302-character decimal and 1e300 as 301 digits).
    #[test]
    fn failures_show_tiny_and_huge_numbers_in_exponent_form() {
        let (a, b) = (1e-300, 1e300);
        for (e, want) in [
            (
                Failure::RestBeforeDeceleration {
                    t: a,
                    x: -b,
                    x_br_i: b,
                    phase: RunPhase::MotorAcceleration,
                },
                ["t = 1e-300 s", "x = -1e300 m", "x_br_i = 1e300 m"],
            ),
            (
                Failure::CordLimit {
                    t: b,
                    x: a,
                    e_max: a,
                    phase: RunPhase::BllsAcceleration,
                },
                ["e_max = 1e-300 at", "t = 1e300 s", "x = 1e-300 m"],
            ),
        ] {
            let s = e.to_string();
            for w in want {
                assert!(s.contains(w), "{w:?} in {s}");
            }
            assert!(!s.contains("00000000"), "{s}");
            assert!(s.len() < 250, "{s}");
        }
    }

    fn full(op: Operation, dt: f64) -> (Run, Vec<(f64, Outputs)>) {
        let cfg = RunConfig::new(Parameters::default(), op).unwrap();
        let mut r = Run::new(cfg).unwrap();
        let inp = Inputs::default();
        let mut out = vec![(0.0, r.outputs(&inp))];
        let mut k = 0u64;
        while !r.is_finished() && k < 100_000 {
            k += 1;
            r.advance(k as f64 * dt, &inp).unwrap();
            out.push((r.t, r.outputs(&inp)));
        }
        (r, out)
    }

    /// An interval shorter than the integrator resolves (t_end one ulp past
    /// t, or t_end = t) is done at once, in every phase, not "no progress".
    #[test]
    fn sub_ulp_and_zero_intervals_are_done() {
        let cfg = RunConfig::new(Parameters::default(), Operation::Landing).unwrap();
        let inp = Inputs::default();
        let mut r = Run::new(cfg).unwrap();
        let mut t = 0.0;
        let mut phases = Vec::new();
        while !r.is_finished() && t < 30.0 {
            t += 0.01;
            r.advance(t, &inp).unwrap();
            let (x, t_now) = (r.y[0], r.t);
            let t1 = t_now.next_up();
            r.advance(t1, &inp).unwrap();
            assert_eq!(r.t, t1, "{:?}", r.phase);
            assert!((r.y[0] - x).abs() < 1e-9, "{:?}", r.phase);
            r.advance(r.t, &inp).unwrap();
            assert_eq!(r.t, t1);
            t = r.t;
            if phases.last() != Some(&r.phase) {
                phases.push(r.phase);
            }
        }
        assert_eq!(r.phase, RunPhase::Stopped, "{phases:?}");
        assert!(phases.contains(&RunPhase::Synchronisation));
    }

    /// Carrying the step-size proposal across calls keeps the results within
    /// the integrator's tolerance and takes fewer steps.
    #[test]
    fn carried_step_size_agrees_with_fresh_starts() {
        let cfg = RunConfig::new(Parameters::default(), Operation::Landing).unwrap();
        let inp = Inputs::default();
        let mut a = Run::new(cfg.clone()).unwrap();
        let mut b = Run::new(cfg).unwrap();
        b.carry_step = true;
        let mut k = 0;
        while !(a.is_finished() && b.is_finished()) && k < 10_000 {
            k += 1;
            let t = k as f64 * 0.05;
            a.advance(t, &inp).unwrap();
            b.advance(t, &inp).unwrap();
            assert_eq!(a.phase, b.phase, "t = {t}");
            assert!((a.y[0] - b.y[0]).abs() < 1e-5, "t = {t}");
        }
        let sw = |r: &Run| r.switches.iter().map(|s| s.1).collect::<Vec<_>>();
        assert_eq!(sw(&a), sw(&b));
        for (x, y) in a.switches.iter().zip(&b.switches) {
            assert!((x.0 - y.0).abs() < 1e-6, "{x:?} {y:?}");
        }
    }

    #[test]
    fn landing_runs_through_all_phases() {
        let (r, _) = full(Operation::Landing, 0.01);
        let seq: Vec<_> = r.switches.iter().map(|s| s.1).collect();
        assert_eq!(
            seq,
            [
                RunPhase::BllsAcceleration,
                RunPhase::Synchronisation,
                RunPhase::Cruise,
                RunPhase::BllsDeceleration,
                RunPhase::Stopped
            ]
        );
        assert!(r.uav_attached);
        let sync = r.switches[1].0;
        let cruise = r.switches[2].0;
        assert!((cruise - sync - 0.2).abs() < 1e-12);
        assert!(r.impact_loss_j > 0.0);
    }

    #[test]
    fn takeoff_releases_uav_at_sync_speed() {
        let (r, _) = full(Operation::Takeoff, 0.01);
        let seq: Vec<_> = r.switches.iter().map(|s| s.1).collect();
        assert_eq!(
            seq,
            [
                RunPhase::BllsAcceleration,
                RunPhase::MotorAcceleration,
                RunPhase::Cruise,
                RunPhase::BllsDeceleration,
                RunPhase::Stopped
            ]
        );
        assert!(!r.uav_attached && !r.takeoff_overrun);
        assert!(
            r.limits_exceeded,
            "take-off peak exceeds 5 g on the paper's parameters"
        );
    }

    #[test]
    fn takeoff_lift_off_does_not_depend_on_the_communication_step() {
        // The default rail puts the deceleration trolley at the take-off's
        // v_sync point: the TargetSpeed/Position tie must resolve the same way
        // on every grid (it resolved to an overrun on a 1 ms grid before).
        for dt in [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1] {
            let (r, _) = full(Operation::Takeoff, dt);
            assert!(!r.uav_attached && !r.takeoff_overrun, "dt = {dt}");
            let seq: Vec<_> = r.switches.iter().map(|s| s.1).collect();
            assert_eq!(
                seq[1..],
                [
                    RunPhase::MotorAcceleration,
                    RunPhase::Cruise,
                    RunPhase::BllsDeceleration,
                    RunPhase::Stopped
                ],
                "dt = {dt}"
            );
        }
    }

    #[test]
    fn communication_step_does_not_change_results() {
        for op in [Operation::Landing, Operation::Takeoff] {
            let (_, a) = full(op, 0.001);
            let (_, b) = full(op, 0.05);
            let mut n = 0;
            for (tb, ob) in &b {
                if let Some((_, oa)) = a.iter().find(|(ta, _)| (ta - tb).abs() < 1e-12) {
                    assert!(
                        (oa.x - ob.x).abs() < 1e-6 && (oa.v - ob.v).abs() < 1e-6,
                        "{op:?} t={tb}"
                    );
                    n += 1;
                }
            }
            assert!(n > 10, "{op:?}: {n} common points");
        }
    }

    #[test]
    fn caller_capture_and_wave_off() {
        let cfg = RunConfig::new(Parameters::default(), Operation::Landing).unwrap();
        let inp = Inputs::default();
        // Caller captures mid-window at equal speed: same stop as the paper run.
        let (paper, _) = full(Operation::Landing, 0.01);
        let mut r = Run::new(cfg.clone()).unwrap();
        r.caller_captures = true;
        assert!(!r.capture_uav(25.0), "no capture before the window");
        let mut k = 0;
        while r.phase != RunPhase::Synchronisation {
            k += 1;
            r.advance(k as f64 * 0.01, &inp).unwrap();
        }
        assert!(r.capture_uav(r.y[1]));
        assert!(!r.capture_uav(r.y[1]), "captured once");
        while !r.is_finished() {
            k += 1;
            r.advance(k as f64 * 0.01, &inp).unwrap();
        }
        assert_eq!(r.phase, RunPhase::Stopped);
        assert!(r.uav_attached);
        assert!(
            (r.y[0] - paper.y[0]).abs() < 1e-6,
            "{} vs {}",
            r.y[0],
            paper.y[0]
        );
        // Cord work of the stroke is logged when the stroke ends.
        let (ph, w) = r.phase_work[0];
        assert_eq!(ph, RunPhase::BllsAcceleration);
        assert!(w[0] > 1e5, "stroke cord work {} J", w[0]);

        // No capture: the window ends with the carriage empty (wave-off), which
        // then stops shorter (less mass into the deceleration BLLS).
        let mut r = Run::new(cfg).unwrap();
        r.caller_captures = true;
        let mut k = 0;
        while !r.is_finished() {
            k += 1;
            r.advance(k as f64 * 0.01, &inp).unwrap();
        }
        assert_eq!(r.phase, RunPhase::Stopped);
        assert!(!r.uav_attached);
        assert!(r.y[0] < paper.y[0] - 0.1);
    }
}

//! The four phases of §3.1 (Tables 8–11), each as the paper poses it: the
//! coupled group of Table 1 starts at the phase's initial state and runs to its
//! end event. Acceleration phases whose trolley stroke ends before the target
//! speed continue under motor (and thrust) force alone (§2.1); the trolley that
//! leaves the carriage is followed by eq. 19.

use serde::Serialize;

use crate::cord::{self, Branch};
use crate::forces::{Environment, Group, Side};
use crate::ode::{OdeError, Tolerances};
use crate::params::{ParamError, Parameters};
use crate::segment::{self, Drive, Event, Sample, SegmentRun, SegmentSpec};

/// A phase of Table 1 with its own table in §3.1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PaperPhase {
    /// Table 8: BT + C from rest, F_er + F_m, to v_sync.
    LandingAcceleration,
    /// Table 9: BT + C + UAV from v_sync, F_es + F_br, to rest.
    LandingDeceleration,
    /// Table 10: BT + C + UAV from rest, F_er + F_m + T, to v_sync.
    TakeoffAcceleration,
    /// Table 11: BT + C from v_sync, F_es + F_br, to rest.
    TakeoffDeceleration,
}

impl PaperPhase {
    pub const ALL: [PaperPhase; 4] = [
        PaperPhase::LandingAcceleration,
        PaperPhase::LandingDeceleration,
        PaperPhase::TakeoffAcceleration,
        PaperPhase::TakeoffDeceleration,
    ];

    /// Key used in JSON and on the command line (`landing_acceleration`, …).
    pub fn key(&self) -> &'static str {
        match self {
            PaperPhase::LandingAcceleration => "landing_acceleration",
            PaperPhase::LandingDeceleration => "landing_deceleration",
            PaperPhase::TakeoffAcceleration => "takeoff_acceleration",
            PaperPhase::TakeoffDeceleration => "takeoff_deceleration",
        }
    }

    pub fn is_acceleration(&self) -> bool {
        matches!(
            self,
            PaperPhase::LandingAcceleration | PaperPhase::TakeoffAcceleration
        )
    }

    /// The coupled group at the start of the phase (Table 1).
    pub fn group(&self) -> Group {
        match self {
            PaperPhase::LandingAcceleration | PaperPhase::TakeoffDeceleration => Group::BT_C,
            PaperPhase::LandingDeceleration | PaperPhase::TakeoffAcceleration => Group::BT_C_UAV,
        }
    }
}

/// What ended a segment that should have reached its target speed, for
/// [`ModelError::TargetUnreachable`].
pub fn unreached(end: Event) -> &'static str {
    match end {
        Event::Rest => {
            "the carriage came to rest (motor and thrust cannot overcome drag and friction)"
        }
        Event::EndTime => "the time limit was reached",
        Event::StrokeEnd => "the stroke ended",
        Event::Position => "the carriage met the deceleration trolley",
        Event::CordLimit => "a cord reached its elongation limit",
        Event::TargetSpeed => "the target speed was reached",
    }
}

/// Model failure.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModelError {
    #[error(transparent)]
    Param(#[from] ParamError),
    #[error(transparent)]
    Ode(#[from] OdeError),
    #[error("{phase}: the target speed {} m/s is not reached: {ended} at {} m/s (time limit {} s)", crate::number::Shown(*.v_target), crate::number::Shown(*.v), crate::number::Shown(*.t_max))]
    TargetUnreachable {
        phase: &'static str,
        v_target: f64,
        t_max: f64,
        v: f64,
        /// What ended the segment instead (from [`unreached`]).
        ended: &'static str,
    },
    #[error("run cannot progress at t = {} s (t_end = {} s, phase {phase}): more than {segments} segments in one advance call", crate::number::Shown(*.t), crate::number::Shown(*.t_end))]
    NoProgress {
        t: f64,
        t_end: f64,
        segments: usize,
        phase: i32,
    },
    #[error("{phase}: cord elongation reached e_max = {} at x_bl = {} m before the carriage stopped; the eq. 2 polynomials are not valid beyond it", crate::number::Shown(*.e_max), crate::number::Shown(*.x_bl))]
    CordLimit {
        phase: &'static str,
        e_max: f64,
        x_bl: f64,
    },
}

/// Work done by each force term over a phase [J] and the balance against ΔKE.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct WorkBalance {
    pub cord_j: f64,
    pub motor_j: f64,
    pub thrust_j: f64,
    pub drag_j: f64,
    pub friction_j: f64,
    pub gravity_j: f64,
    pub frame_j: f64,
    /// Σ over segments of ½m(v₁² − v₀²) [J].
    pub delta_ke_j: f64,
    /// |ΔKE − ΣW| / max|W| [-].
    pub relative_residual: f64,
}

impl WorkBalance {
    /// Accumulate the segments of a phase.
    pub fn of(p: &Parameters, segs: &[SegmentRun]) -> Self {
        let mut w = WorkBalance::default();
        let mut resid = 0.0;
        let mut scale: f64 = 0.0;
        for s in segs {
            let d = |i: usize| s.y1[i] - s.y0[i];
            w.cord_j += d(2);
            w.motor_j += d(3);
            w.thrust_j += d(4);
            w.drag_j += d(5);
            w.friction_j += d(6);
            w.gravity_j += d(7);
            w.frame_j += d(8);
            w.delta_ke_j += s.delta_ke(p);
            resid += (s.delta_ke(p) - s.work()).abs();
            scale = scale.max(s.work_scale());
        }
        w.relative_residual = if scale > 0.0 { resid / scale } else { 0.0 };
        w
    }
}

/// The limit check of §2.2 for one phase.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LimitCheck {
    /// Applicable limit [m/s²]: 5 g with the UAV coupled, 10 g without.
    pub limit_m_s2: f64,
    /// Largest |ẍ| [m/s²].
    pub peak_abs_m_s2: f64,
    pub exceeded: bool,
}

/// An event located during a phase.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct EventRecord {
    pub t: f64,
    pub event: Event,
    pub x: f64,
    pub v: f64,
}

impl EventRecord {
    /// The event that ended a segment.
    pub fn end_of(s: &SegmentRun) -> Self {
        Self {
            t: s.t1,
            event: s.end,
            x: s.y1[0],
            v: s.y1[1],
        }
    }
}

/// The trolley after it leaves the carriage, eq. 19.
#[derive(Clone, Debug, Serialize)]
pub struct FreeTrolley {
    /// Samples of the free trolley (x is its rail position).
    pub samples: Vec<Sample>,
    /// Trolley acceleration right after decoupling, eq. 19 [m/s²].
    pub initial_accel_m_s2: f64,
    /// Acceleration of the coupled group just before decoupling [m/s²]. When
    /// the free trolley's is larger, it cannot separate: it keeps pushing.
    pub group_accel_at_release_m_s2: f64,
}

impl FreeTrolley {
    /// The trolley would stay in contact (it is pulled forward harder than the carriage).
    pub fn keeps_pushing(&self) -> bool {
        self.initial_accel_m_s2 > self.group_accel_at_release_m_s2
    }
}

/// Outcome of one paper phase: the quantities of Tables 8–11 and the evidence.
#[derive(Clone, Debug, Serialize)]
pub struct PhaseResult {
    pub phase: PaperPhase,
    /// Carriage time series (all segments, continuous time).
    pub samples: Vec<Sample>,
    /// Phase-ending and segment-ending events.
    pub events: Vec<EventRecord>,
    /// Δx [m].
    pub distance_m: f64,
    /// Δv [m/s].
    pub delta_v_m_s: f64,
    /// ẍ of largest magnitude, signed [m/s²].
    pub peak_accel_m_s2: f64,
    /// Δt [s].
    pub duration_s: f64,
    /// e at the start (eq. 1) [-].
    pub cord_strain_start: f64,
    /// e at the end of the trolley's contact with the carriage (eq. 1) [-].
    pub cord_strain_end: f64,
    /// Stroke end before the target speed: distance/time under motor only [m], [s].
    pub motor_only_distance_m: f64,
    pub motor_only_duration_s: f64,
    /// Speed when the trolley stroke ended, if it ended before the target [m/s].
    pub v_at_stroke_end_m_s: Option<f64>,
    pub work: WorkBalance,
    pub limit: LimitCheck,
    pub free_trolley: Option<FreeTrolley>,
    /// True if the normal force of eq. 8 came out negative anywhere.
    pub normal_force_negative: bool,
}

/// l_BLLS = b0 (1 + e) (eq. 23) for the acceleration BLLS at e_i.
pub fn l_blls_acc(p: &Parameters) -> f64 {
    p.bls_acc.b0 * (1.0 + p.e_i)
}

/// Simulate one paper phase on fixed ground (no offshore inputs).
pub fn simulate_phase(
    p: &Parameters,
    phase: PaperPhase,
    tol: Tolerances,
) -> Result<PhaseResult, ModelError> {
    simulate_phase_in(p, phase, tol, &Environment::default())
}

/// [`simulate_phase`] with the rail-frame inputs `env` held constant (e.g. a
/// steady headwind, which changes only the airspeed of eqs. 6, 7, 9).
pub fn simulate_phase_in(
    p: &Parameters,
    phase: PaperPhase,
    tol: Tolerances,
    env: &Environment,
) -> Result<PhaseResult, ModelError> {
    p.validate()?;
    if !env.is_finite() {
        return Err(ModelError::Param(ParamError {
            field: "environment".into(),
            value: format!("{env:?}"),
            allowed: "finite pitch, accelerations and headwind".into(),
        }));
    }
    let env = *env;
    let l_acc = l_blls_acc(p);
    let group = phase.group();
    let thrust = if phase == PaperPhase::TakeoffAcceleration {
        p.thrust
    } else {
        0.0
    };
    let t_max = 120.0;
    let mut segs: Vec<SegmentRun> = Vec::new();
    let mut events = Vec::new();
    let mut free_trolley = None;
    let mut v_stroke = None;
    let name = phase.key();

    if phase.is_acceleration() {
        // Eq. 20 with x_bl,0 = 2 e_i b0 (eq. 1): the carriage starts at x = l_BLLS − x_bl,0.
        let x_bl0 = cord::x_bl_for_strain(p.e_i, p.bls_acc.b0);
        let spec = SegmentSpec {
            group,
            side: Some(Side::Acceleration),
            drive: Drive::accelerating(p, thrust),
            l_acc,
            x_br_i: 0.0,
            v_target: p.v_sync,
            x_stop: f64::INFINITY,
            branch_hold: Branch::Rebound,
            events: [true, true, true, false, true],
        };
        let y0 = [l_acc - x_bl0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let s1 = segment::run(spec, p, &env, 0.0, y0, t_max, tol, true)?;
        events.push(EventRecord::end_of(&s1));
        match s1.end {
            Event::TargetSpeed => {
                free_trolley = Some(follow_free_trolley(p, &env, &s1, tol)?);
                segs.push(s1);
            }
            Event::StrokeEnd => {
                v_stroke = Some(s1.y1[1]);
                // Trolley stops at its relaxed position; the carriage goes on alone.
                let spec2 = SegmentSpec {
                    group: Group {
                        trolley: false,
                        ..group
                    },
                    side: None,
                    events: [true, false, true, false, false],
                    ..spec
                };
                let mut y = s1.y1;
                y[2..].iter_mut().for_each(|w| *w = 0.0);
                let s2 = segment::run(spec2, p, &env, s1.t1, y, t_max, tol, true)?;
                events.push(EventRecord::end_of(&s2));
                if s2.end != Event::TargetSpeed {
                    return Err(ModelError::TargetUnreachable {
                        phase: name,
                        v_target: p.v_sync,
                        t_max,
                        v: s2.y1[1],
                        ended: unreached(s2.end),
                    });
                }
                segs.push(s1);
                segs.push(s2);
            }
            Event::CordLimit => {
                return Err(ModelError::CordLimit {
                    phase: name,
                    e_max: p.e_max,
                    x_bl: spec.x_bl(s1.y1[0]).unwrap_or(0.0),
                });
            }
            _ => {
                return Err(ModelError::TargetUnreachable {
                    phase: name,
                    v_target: p.v_sync,
                    t_max,
                    v: s1.y1[1],
                    ended: unreached(s1.end),
                })
            }
        }
    } else {
        // Eq. 24 with x_br,i = 0: the group meets the waiting trolley at x_bl = 0 with v_sync.
        let spec = SegmentSpec {
            group,
            side: Some(Side::Deceleration),
            drive: Drive::decelerating(p, 0.0),
            l_acc,
            x_br_i: 0.0,
            v_target: f64::INFINITY,
            x_stop: f64::INFINITY,
            branch_hold: Branch::Stretch,
            events: [false, false, true, false, true],
        };
        let y0 = [0.0, p.v_sync, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let s1 = segment::run(spec, p, &env, 0.0, y0, t_max, tol, true)?;
        events.push(EventRecord::end_of(&s1));
        match s1.end {
            Event::Rest => segs.push(s1),
            Event::CordLimit => {
                return Err(ModelError::CordLimit {
                    phase: name,
                    e_max: p.e_max,
                    x_bl: s1.y1[0],
                });
            }
            _ => {
                return Err(ModelError::TargetUnreachable {
                    phase: name,
                    v_target: 0.0,
                    t_max,
                    v: s1.y1[1],
                    ended: unreached(s1.end),
                })
            }
        }
    }
    Ok(summarise(p, phase, segs, events, free_trolley, v_stroke))
}

fn summarise(
    p: &Parameters,
    phase: PaperPhase,
    segs: Vec<SegmentRun>,
    events: Vec<EventRecord>,
    free_trolley: Option<FreeTrolley>,
    v_stroke: Option<f64>,
) -> PhaseResult {
    let first = &segs[0];
    let last = &segs[segs.len() - 1];
    let mut samples: Vec<Sample> = Vec::new();
    for s in &segs {
        samples.extend(s.samples.iter().copied());
    }
    let peak = samples
        .iter()
        .map(|s| s.a)
        .fold(0.0, |m: f64, a| if a.abs() > m.abs() { a } else { m });
    let strain_start = first.spec.strain(p, first.y0[0]).unwrap_or(f64::NAN);
    let strain_end = first
        .spec
        .strain(p, first.y1[0])
        .unwrap_or(f64::NAN)
        .max(0.0);
    let (mo_dx, mo_dt) = if segs.len() > 1 {
        (last.y1[0] - last.y0[0], last.t1 - last.t0)
    } else {
        (0.0, 0.0)
    };
    let limit = first.spec.group.accel_limit(p);
    let normal_force_negative = samples.iter().any(|s| s.forces.normal <= 0.0);
    PhaseResult {
        phase,
        distance_m: last.y1[0] - first.y0[0],
        delta_v_m_s: last.y1[1] - first.y0[1],
        peak_accel_m_s2: peak,
        duration_s: last.t1 - first.t0,
        cord_strain_start: strain_start,
        cord_strain_end: strain_end,
        motor_only_distance_m: mo_dx,
        motor_only_duration_s: mo_dt,
        v_at_stroke_end_m_s: v_stroke,
        work: WorkBalance::of(p, &segs),
        limit: LimitCheck {
            limit_m_s2: limit,
            peak_abs_m_s2: peak.abs(),
            exceeded: peak.abs() > limit,
        },
        free_trolley,
        normal_force_negative,
        samples,
        events,
    }
}

/// Eq. 19: the trolley alone after it leaves the carriage at the target-speed
/// event, followed until its cords relax (x_bl = 0) or it stops.
fn follow_free_trolley(
    p: &Parameters,
    env: &Environment,
    s1: &SegmentRun,
    tol: Tolerances,
) -> Result<FreeTrolley, ModelError> {
    let spec = SegmentSpec {
        group: Group::BT,
        drive: Drive::Constant {
            f_motor: 0.0,
            thrust: 0.0,
        },
        events: [false, true, true, false, false],
        ..s1.spec
    };
    let mut y = s1.y1;
    y[2..].iter_mut().for_each(|w| *w = 0.0);
    let run = segment::run(spec, p, env, s1.t1, y, s1.t1 + 10.0, tol, true)?;
    let a0 = run.samples.first().map(|s| s.a).unwrap_or(0.0);
    let a_group = s1.samples.last().map(|s| s.a).unwrap_or(0.0);
    Ok(FreeTrolley {
        samples: run.samples,
        initial_accel_m_s2: a0,
        group_accel_at_release_m_s2: a_group,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The phase errors show their numbers through [`crate::number::Shown`]
    /// (`{}` wrote 1e-300 as a 302-character decimal and 1e300 as 301 digits).
    #[test]
    fn phase_errors_show_tiny_and_huge_numbers_in_exponent_form() {
        let (a, b) = (1e-300, 1e300);
        for (e, want) in [
            (
                ModelError::TargetUnreachable {
                    phase: "landing acceleration",
                    v_target: a,
                    t_max: b,
                    v: -a,
                    ended: unreached(Event::Rest),
                },
                ["speed 1e-300 m/s", "at -1e-300 m/s", "limit 1e300 s"],
            ),
            (
                ModelError::NoProgress {
                    t: a,
                    t_end: b,
                    segments: 64,
                    phase: 3,
                },
                ["t = 1e-300 s", "t_end = 1e300 s", "more than 64 segments"],
            ),
            (
                ModelError::CordLimit {
                    phase: "landing deceleration",
                    e_max: a,
                    x_bl: b,
                },
                [
                    "e_max = 1e-300 at",
                    "x_bl = 1e300 m",
                    "landing deceleration",
                ],
            ),
        ] {
            let s = e.to_string();
            for w in want {
                assert!(s.contains(w), "{w:?} in {s}");
            }
            assert!(!s.contains("00000000"), "{s}");
            assert!(s.len() < 200, "{s}");
        }
    }
}

//! Inputs of one landing or take-off, and how the one seed splits.

use elektrail_aircraft::{
    AircraftParams, AutopilotConfig, DispersionSigma, NavConfig, TetherLaw, WindConfig,
};
use elektrail_model::Parameters;
use serde::{Deserialize, Serialize};
use wave_motion::PlatformMotionConfig;

use crate::criteria::Tolerances;
use crate::error::{check, check_lazy, OffshoreError, Shown};
use crate::interface::InterfaceConfig;

/// The final approach: aircraft, autopilot, where it starts, how it is dispersed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ApproachSetup {
    /// Initial distance before the capture point [m]. Default 200 m (8 s at
    /// 25 m/s, assumed): with the default dispersion (σ_y 2 m, σ heading 3°)
    /// and the autopilot's lateral gain (k_y 0.25 /s) a 120 m final left the
    /// lateral offset beyond the interface's reach in 8 of 50 calm-sea landings.
    pub distance_m: f64,
    /// σ of the initial dispersion (drawn from the landing's seed).
    pub dispersion: DispersionSigma,
    /// Autopilot targets and gains.
    pub autopilot: AutopilotConfig,
    /// The aircraft (AP3-like defaults).
    pub aircraft: AircraftParams,
}

impl Default for ApproachSetup {
    fn default() -> Self {
        Self {
            distance_m: 200.0,
            dispersion: DispersionSigma::default(),
            autopilot: AutopilotConfig::default(),
            aircraft: AircraftParams::default(),
        }
    }
}

/// Where the tether's ground station is: a deck point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TetherAnchor {
    /// Rail coordinate x of the ground station [m]. Assumed 0: the rail's
    /// start, behind the capture zone (the paper, §2.1, leads the tether
    /// through the carriage to a fixed ground generator; its place is open).
    pub rail_x_m: f64,
    /// Height of the anchor above the rail [m]. Assumed 0.
    pub height_m: f64,
}

impl Default for TetherAnchor {
    fn default() -> Self {
        Self {
            rail_x_m: 0.0,
            height_m: 0.0,
        }
    }
}

/// Time steps and tolerances of the coupling (see the convergence tests).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Coupling {
    /// Aircraft step on the approach until the release is planned (≥ 2 s
    /// before the predicted window) [s]. Default 0.08 s (assumed, from a
    /// convergence study against 5 ms / 10 ms aircraft steps: 20 000 seeds
    /// of the windy turbulent semi-sub and barge Hs 4 m, 2000 of four
    /// scenarios, the default campaign: successes and the deciding margins'
    /// means as at 0.04 s, the campaign nearer 5 ms's; docs/offshore-landing.md,
    /// "Speed", sessions 6 and 7; 0.04 s until 24 Dec 2026).
    pub dt_approach_s: f64,
    /// Aircraft/coupling step from the release planning on, outside the window [s].
    pub dt_s: f64,
    /// Coupling step inside the synchronisation window [s].
    pub dt_window_s: f64,
    /// Carriage coupling step outside the window [s] (deck and wind held at
    /// the interval's midpoint); also the carriage integrator's largest
    /// step, the coupling step after the window and, when longer than
    /// 2 `dt_s`, the fine steps' lead ([`Self::fine_lead_s`]).
    pub dt_rail_s: f64,
    /// Relative (and absolute) tolerance of the carriage integrator.
    /// Default 1e-4 (assumed, from a convergence study against rtol 1e-10:
    /// 2000 seeds each of barge Hs 2 m and 4 m, semisub Hs 2 m with 8 m/s
    /// headwind and Dryden, calm: no per-seed result change, |Δ stop_x_m|
    /// ≤ 1.1e-5 m, every margin within 4.3e-5; docs/offshore-landing.md,
    /// "Speed").
    pub rtol: f64,
    /// Spacing of the deck-motion synthesis nodes [s] (quintic Hermite in
    /// between). Default 0.4 s (0.2 s until 24 Dec 2026; assumed, from a
    /// convergence study against synthesis at every evaluation: 2000 seeds
    /// each of calm, barge Hs 2 m and 4 m, semisub Hs 2 m with 8 m/s
    /// headwind and Dryden: no per-seed result change, capture quantities
    /// within 1.8e-5, every margin within 3.6e-5; docs/offshore-landing.md,
    /// "Speed").
    pub deck_node_s: f64,
    /// Longest simulated time [s] (a bound, not a physical limit).
    pub t_max_s: f64,
}

impl Default for Coupling {
    fn default() -> Self {
        Self {
            dt_approach_s: 0.08,
            dt_s: 0.02,
            dt_window_s: 0.005,
            dt_rail_s: 0.05,
            rtol: 1e-4,
            deck_node_s: 0.4,
            t_max_s: 120.0,
        }
    }
}

/// Where the landing is in its step schedule: the carriage-side state the
/// landing's coupling step depends on ([`Coupling::step_at`]). The landing's
/// controller reports it (`LandingController::schedule`); ElektRail.fmu's
/// landing mode outputs it (`landing.planned`, `landing.fine_from`,
/// `landing.window_end`) so that UavApproach.fmu steps its aircraft on the
/// landing's own grid by the same rule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepSchedule {
    /// The release has been planned (the first stroke plan exists).
    pub planned: bool,
    /// The fine window steps start here [s] (+∞ until the release).
    pub fine_from_s: f64,
    /// The synchronisation window ends here [s] (+∞ until it has opened).
    pub window_end_s: f64,
}

impl Default for StepSchedule {
    /// The approach: no plan, no window (every step is `dt_approach_s`).
    fn default() -> Self {
        Self {
            planned: false,
            fine_from_s: f64::INFINITY,
            window_end_s: f64::INFINITY,
        }
    }
}

impl Coupling {
    /// Set one step/tolerance field by its name (`dt_approach_s`, `dt_s`,
    /// `dt_window_s`, `dt_rail_s`, `rtol`, `deck_node_s`), as the evidence
    /// tools' `COUPLING` specs (`field=value,…`) name them; not validated
    /// here ([`Self::validate`] is). Err names an unknown field.
    pub fn set_field(&mut self, name: &str, value: f64) -> Result<(), String> {
        let f = match name {
            "dt_approach_s" => &mut self.dt_approach_s,
            "dt_s" => &mut self.dt_s,
            "dt_window_s" => &mut self.dt_window_s,
            "dt_rail_s" => &mut self.dt_rail_s,
            "rtol" => &mut self.rtol,
            "deck_node_s" => &mut self.deck_node_s,
            other => return Err(format!("unknown coupling field {other}")),
        };
        *f = value;
        Ok(())
    }

    /// A fine reference: 2 ms / 0.5 ms / 2 ms steps, rtol 1e-10, deck at full rate.
    pub fn reference() -> Self {
        Self {
            dt_approach_s: 0.002,
            dt_s: 0.002,
            dt_window_s: 0.0005,
            dt_rail_s: 0.002,
            rtol: 1e-10,
            deck_node_s: 0.0,
            t_max_s: 120.0,
        }
    }

    /// The landing's coupling step from time `t` [s] in schedule `s`: the
    /// approach step until the release is planned, the planned step until
    /// the fine window steps (shortened to end at the window's end), the rail
    /// step after the window. The one rule `land` (through
    /// `LandingController::step_size`) and UavApproach.fmu step on.
    pub fn step_at(&self, t: f64, s: &StepSchedule) -> f64 {
        let window_end = s.window_end_s;
        let fine = t >= s.fine_from_s - 1e-12 && t < window_end - 1e-12;
        let after_window = t >= window_end - 1e-12;
        if fine {
            self.dt_window_s.min(window_end - t).max(1e-6)
        } else if !s.planned {
            self.dt_approach_s
        } else if after_window {
            self.dt_rail_s
        } else {
            self.dt_s
        }
    }

    pub fn validate(&self) -> Result<(), OffshoreError> {
        check(
            "coupling.dt_approach_s",
            self.dt_approach_s,
            1e-5,
            0.1,
            false,
            "[1e-5, 0.1] s",
        )?;
        check(
            "coupling.dt_rail_s",
            self.dt_rail_s,
            1e-5,
            0.1,
            false,
            "[1e-5, 0.1] s",
        )?;
        check(
            "coupling.dt_s",
            self.dt_s,
            1e-5,
            0.05,
            false,
            "[1e-5, 0.05] s",
        )?;
        check(
            "coupling.dt_window_s",
            self.dt_window_s,
            1e-5,
            self.dt_s,
            false,
            "[1e-5, coupling.dt_s] s",
        )?;
        check(
            "coupling.rtol",
            self.rtol,
            1e-12,
            1e-3,
            false,
            "[1e-12, 1e-3]",
        )?;
        check(
            "coupling.deck_node_s",
            self.deck_node_s,
            0.0,
            0.5,
            false,
            "[0, 0.5] s (0 = synthesise at every step)",
        )?;
        check(
            "coupling.t_max_s",
            self.t_max_s,
            1.0,
            600.0,
            false,
            "[1, 600] s",
        )
    }
}

/// Time to go at which a landing first plans the release [s]: the approach
/// step `dt_approach_s` ends there, `dt_s` begins (the controller's rule).
pub const PLAN_LEAD_S: f64 = 2.0;

/// Longest span bounded for the planned steps `dt_s` of a landing, from the
/// first plan to the fine window steps [s]: [`PLAN_LEAD_S`] + 2 s (assumed
/// margin; measured 1.64–1.92 s in calm, barge Hs 2/4, semisub windy
/// turbulent, spar, tether and wave-off landings).
pub const PLANNED_SPAN_S: f64 = PLAN_LEAD_S + 2.0;

/// Margin on the span of a landing's fine window steps `dt_window_s` [s]
/// beyond [`Coupling::fine_lead_s`] (`dt_rail_s` at the defaults) + `t_sync` (assumed; measured 0.229–0.244 s in all,
/// for 0.25 s of dt_rail + t_sync at the defaults).
pub const FINE_SPAN_MARGIN_S: f64 = 1.0;

/// Longest span bounded for the rail steps `dt_rail_s` of a landing, from
/// the synchronisation window's end to the carriage's stop (the cruise to
/// the waiting trolley and the deceleration) [s]: assumed 20 s, about 15×
/// what is measured (window end to the landing's end ≤ 1.30 s over 40 seeds
/// each of calm, barge Hs 2 and 4 m, semisub Hs 2 m (also with 8 m/s
/// headwind and Dryden, and a 1000 m approach; with 3 and 5 m/s tailwind),
/// spar Hs 3 m; fix, session 6). A landing whose carriage
/// takes longer (a far x_br_i, a slow v_sync, weak cords and brake) is
/// followed to its end all the same — the bound counts the work, it does not
/// cut the landing —, and at a `dt_rail_s` fine enough for that to exceed
/// [`MAX_COUPLING_STEPS`] the run-time guard stops it with a named error
/// saying so (`coupling.dt_rail_s`: the steps, the time since the window,
/// the carriage's position and speed; [`steps_beyond_the_stop_span`]). The
/// take-off's empty carriage likewise after the lift-off, over the longer
/// of `climb_s` and this span at `dt_s`.
pub const STOP_SPAN_S: f64 = 20.0;

/// One kind of step in a schedule's bound: `steps` = ⌈`span_s` / `dt_s`⌉.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepPart {
    /// The coupling field(s) of the step, e.g. `dt_window_s`.
    pub step: &'static str,
    /// The step [s].
    pub dt_s: f64,
    /// The longest time spent at it [s].
    pub span_s: f64,
}

/// Two steps that share `t_max` = `t` [s] in disjoint spans, counted for the
/// most steps either way: when the `finer` step (name, dt [s], longest span
/// [s]) is finer than the `other` (name, dt [s]), it takes its longest span
/// (within `t`) and the other the rest; else the other all of `t`, named
/// `other_alone`. ([`Coupling::landing_steps`]: the rail after the window
/// and the approach; [`Coupling::launch_steps`]: the flight and the roll.)
fn shared_span(
    finer: (&'static str, f64, f64),
    other: (&'static str, f64),
    other_alone: &'static str,
    t: f64,
) -> Vec<StepPart> {
    let (f_step, f_dt, f_span) = finer;
    let (o_step, o_dt) = other;
    let mut parts = Vec::with_capacity(4);
    if f_dt < o_dt {
        let span_s = f_span.min(t);
        parts.push(StepPart {
            step: f_step,
            dt_s: f_dt,
            span_s,
        });
        if t > span_s {
            parts.push(StepPart {
                step: o_step,
                dt_s: o_dt,
                span_s: t - span_s,
            });
        }
    } else {
        parts.push(StepPart {
            step: other_alone,
            dt_s: o_dt,
            span_s: t,
        });
    }
    parts
}

impl StepPart {
    /// Steps of this kind [-].
    pub fn steps(&self) -> f64 {
        (self.span_s / self.dt_s).ceil()
    }
}

/// An upper bound of the coupling steps a landing or take-off is set up
/// for ([`Coupling::landing_steps`], [`Coupling::launch_steps`]): the sum of
/// its parts, or `cap` if lower.
#[derive(Clone, Debug, PartialEq)]
pub struct StepBound {
    pub parts: Vec<StepPart>,
    /// `t_max_s` over the smallest step + 2 [-]: a bound of every schedule
    /// (each step is at least the smallest but the two a window's end may
    /// shorten), the bound before the schedule was counted; lower than the
    /// parts' sum when every step is about as small.
    pub cap: f64,
}

impl StepBound {
    /// The bound [-].
    pub fn total(&self) -> f64 {
        self.parts
            .iter()
            .map(StepPart::steps)
            .sum::<f64>()
            .min(self.cap)
    }

    /// `1.2e6 steps of dt_approach_s = 1e-4 s over 120 s + …` (for messages).
    pub fn describe(&self) -> String {
        let parts: Vec<String> = self
            .parts
            .iter()
            .map(|p| {
                format!(
                    "{} steps of {} = {} s over {} s",
                    Shown(p.steps()),
                    p.step,
                    Shown(p.dt_s),
                    Shown(p.span_s)
                )
            })
            .collect();
        format!("{} steps ({})", Shown(self.total()), parts.join(" + "))
    }

    /// Refuse a bound above [`MAX_COUPLING_STEPS`], naming the steps.
    pub fn check(&self) -> Result<(), OffshoreError> {
        let n = self.total();
        if n.is_nan() || n > MAX_COUPLING_STEPS {
            return Err(OffshoreError::input(
                "coupling.t_max_s",
                self.describe(),
                "<= 1e6 steps (bound of the work: coarsen the step of the largest part or shorten t_max_s)",
            ));
        }
        Ok(())
    }
}

/// Most coupling steps a landing or take-off may be set up for
/// ([`Coupling::landing_steps`], [`Coupling::launch_steps`]: what the
/// schedule does, each kind of step over the longest time it can last).
/// Assumed bound of the work (review 5, F1): about 4× the fine reference
/// counted as `t_max_s` over its smallest step (120 s / 0.5 ms = 240 000);
/// a trace has one row per step, so it also bounds a trace to 10⁶ rows. A
/// landing whose steps exceed it anyway (a schedule beyond the bound's
/// spans) stops with this error at run time. Measured at the bound
/// (a 2400 m approach, every step 0.1 ms, `t_max_s` 100: 972 491 steps):
/// `land --inputs` 2.6 s and 7 MB RSS, with `--out` 8.6 s, 136 MB RSS and a
/// 212 MB CSV (wall clock on the shared 2-core machine).
pub const MAX_COUPLING_STEPS: f64 = 1e6;

/// The run-time guard's error of a landing or take-off loop that reached
/// [`MAX_COUPLING_STEPS`] (+ 10) steps, `steps`, at time `t` [s] with the
/// step `h` [s]: a schedule beyond what its bound counted.
pub(crate) fn too_many_steps(steps: usize, t: f64, h: f64) -> OffshoreError {
    OffshoreError::input(
        "coupling.t_max_s",
        format!(
            "{steps} steps at t = {} s (step now {} s)",
            Shown(t),
            Shown(h)
        ),
        "<= 1e6 steps (bound of the work: coarsen a step or shorten t_max_s)",
    )
}

/// The run-time guard's error when the carriage is still moving beyond the
/// span its steps were counted for ([`STOP_SPAN_S`]): `steps` steps at time
/// `t` [s] with the step `h` [s] of the coupling field `field`, `since_s` [s]
/// after `event` (the window's end, the lift-off), the carriage at `x_m` [m]
/// moving at `v_m_s` [m/s], over a `span_s` [s] bound.
#[allow(clippy::too_many_arguments)]
pub(crate) fn steps_beyond_the_stop_span(
    field: &str,
    steps: usize,
    t: f64,
    h: f64,
    event: &str,
    since_s: f64,
    span_s: f64,
    (x_m, v_m_s): (f64, f64),
) -> OffshoreError {
    OffshoreError::input(
        &format!("coupling.{field}"),
        format!(
            "{steps} steps at t = {} s (step {} s): the carriage still moving at x = {} m, v = {} m/s, {} s after {event}, beyond the {} s its steps were counted for (STOP_SPAN_S, assumed)",
            Shown(t),
            Shown(h),
            Shown(x_m),
            Shown(v_m_s),
            Shown(since_s),
            Shown(span_s)
        ),
        "<= 1e6 steps (bound of the work): a coarser step for this long a stop",
    )
}

/// Most deck-motion synthesis work a landing or take-off may be set up for,
/// [`Coupling::max_deck_samples`] × `sea.synthesis.n_components` (an
/// estimate: at full rate the deck is synthesised where it is sampled, not
/// at every step). Assumed bound of the work (review 5, F1): the reference's
/// full-rate deck with the default 200 components is 4.8 × 10⁷; the largest
/// full-rate deck with the default steps (24 000 × 100 000 components,
/// 2.4 × 10⁹) ran in 2.7 s; 600 s of full-rate deck at 100 000 components
/// (1.2 × 10¹⁰) is refused.
pub const MAX_DECK_COMPONENT_SAMPLES: f64 = 1e10;

impl Coupling {
    /// How long before the predicted window start the fine window steps
    /// `dt_window_s` begin [s]: `dt_rail_s`, at least 2 `dt_s`. They begin
    /// at the first grid point at or after that instant, up to one `dt_s`
    /// later, so at least one `dt_s` before the predicted window start: the
    /// margin for the prediction's error (window start − predicted
    /// measured within ±1.1 ms semisub windy, ±8.7 ms barge Hs 2 m, ±16 ms
    /// barge Hs 4 m, 2000 seeds each; one `dt_s`, 20 ms by default, is
    /// assumed enough) — a window opening inside a coarse step would run
    /// its first part at the coarse coupling (the motor tracker first
    /// commanded at that step's end, the capture judged only there, the
    /// aircraft and the actuators at `dt_s`). Until 24 Dec 2026 `dt_rail_s`
    /// alone, which at `dt_rail_s` < `dt_s` opened 77 % of semisub windy
    /// windows inside a 20 ms step (`dt_rail_s` 0.005) and made `dt_rail_s`
    /// change the window's coupling, not only the carriage's integration
    /// (review 8 F4; docs/offshore-landing.md "Numerics"). At the defaults
    /// (0.05 s ≥ 2 × 0.02 s) unchanged.
    pub fn fine_lead_s(&self) -> f64 {
        self.dt_rail_s.max(2.0 * self.dt_s)
    }

    /// Upper bound of a landing's coupling steps with a synchronisation
    /// window of `t_sync_s` [s], by what its schedule ([`Self::step_at`])
    /// does. The approach (`dt_approach_s`, until the first plan) and the
    /// rail after the window (`dt_rail_s`, over at most [`STOP_SPAN_S`])
    /// are disjoint spans within `t_max_s`: when `dt_rail_s` is the finer,
    /// the rail takes its longest span and the approach the rest, else the
    /// approach all of `t_max_s` (the most steps either way). The planned
    /// steps `dt_s` over [`PLANNED_SPAN_S`]; the fine steps `dt_window_s`
    /// over [`Self::fine_lead_s`] + `t_sync_s` + [`FINE_SPAN_MARGIN_S`]
    /// (`dt_rail_s` + … until 24 Dec 2026, the lead then); each span
    /// within `t_max_s`; `t_max_s` over the smallest step + 2 if lower. (Was
    /// `t_max_s` over the smallest step alone, which refused legitimate
    /// fine-window runs, 1e-4 s window steps at `t_max_s` 120 s; then the
    /// approach and the rail both at the finer of their steps over
    /// `t_max_s`, which refused 1e-4 s rail steps at 120 s (review 6, F8).
    /// The cap keeps the oldest bound, so nothing accepted before is
    /// refused.)
    pub fn landing_steps(&self, t_sync_s: f64) -> StepBound {
        let (approach, rail) = (self.dt_approach_s, self.dt_rail_s);
        let t = self.t_max_s;
        let mut parts = shared_span(
            ("dt_rail_s (after the window)", rail, STOP_SPAN_S),
            ("dt_approach_s", approach),
            "dt_approach_s (≤ dt_rail_s)",
            t,
        );
        parts.push(StepPart {
            step: "dt_s",
            dt_s: self.dt_s,
            span_s: PLANNED_SPAN_S.min(t),
        });
        parts.push(StepPart {
            step: "dt_window_s",
            dt_s: self.dt_window_s,
            span_s: (self.fine_lead_s() + t_sync_s + FINE_SPAN_MARGIN_S).min(t),
        });
        StepBound {
            parts,
            cap: self.smallest_step_bound(),
        }
    }

    /// `t_max_s` over the smallest step + 2 (see [`StepBound::cap`]).
    fn smallest_step_bound(&self) -> f64 {
        self.smallest_step_count().ceil() + 2.0
    }

    /// `t_max_s` over the smallest of `dt_approach_s`, `dt_s`,
    /// `dt_window_s`, `dt_rail_s` [-].
    pub fn smallest_step_count(&self) -> f64 {
        let min = self
            .dt_approach_s
            .min(self.dt_s)
            .min(self.dt_window_s)
            .min(self.dt_rail_s);
        self.t_max_s / min
    }

    /// The step of a take-off's loop on the rail [s]: `dt_window_s`, or
    /// `dt_rail_s` up to 10 ms when longer (`dt_s` while the aircraft flies).
    pub fn launch_rail_step(&self) -> f64 {
        self.dt_window_s.max(self.dt_rail_s.min(0.01))
    }

    /// Upper bound of a take-off's coupling steps, its loop followed for
    /// `climb_s` [s] after the lift-off: the roll at
    /// [`Self::launch_rail_step`] until the lift-off and `dt_s` from the
    /// lift-off on, until the climb has been followed for `climb_s` and the
    /// empty carriage has stopped (at most the longer of `climb_s` and
    /// [`STOP_SPAN_S`]); disjoint spans within `t_max_s`, the finer step
    /// taking its longest span (as [`Self::landing_steps`]); `t_max_s` over
    /// the smallest step + 2 if lower. (Was the loop's own cap, `t_max_s`
    /// over the rail step + 10, which cut the climb short, uncounted, when
    /// `dt_s` was the finer.)
    pub fn launch_steps(&self, climb_s: f64) -> StepBound {
        let (roll, flight) = (self.launch_rail_step(), self.dt_s);
        let parts = shared_span(
            ("dt_s (from the lift-off)", flight, climb_s.max(STOP_SPAN_S)),
            ("max(dt_window_s, min(dt_rail_s, 0.01 s)) (the roll)", roll),
            "max(dt_window_s, min(dt_rail_s, 0.01 s)) (≤ dt_s)",
            self.t_max_s,
        );
        StepBound {
            parts,
            cap: self.smallest_step_bound(),
        }
    }

    /// Upper bound of the deck-motion samples [-]: the nodes
    /// `t_max_s / deck_node_s`, or when `deck_node_s` = 0 (synthesis where
    /// sampled) one per step of the smallest step over `t_max_s`
    /// ([`Self::smallest_step_count`]; not the schedule's count of
    /// [`Self::landing_steps`]: the deck is sampled several times per step,
    /// and a 5000 m approach of 600 s with 100 000 components at full rate,
    /// 1.5·10⁹ component samples by the schedule's count, took 15 s of CPU).
    pub fn max_deck_samples(&self) -> f64 {
        if self.deck_node_s > 0.0 {
            self.t_max_s / self.deck_node_s
        } else {
            self.smallest_step_count()
        }
    }

    /// The bound of the work (review 5, F1): every value can be in its range
    /// while together they ask for hours and gigabytes. The operation's
    /// steps (`steps`, [`StepBound::check`]), the deck nodes, the wave
    /// components × deck samples. Checked after [`Self::validate`] by
    /// [`LandingInputs::validate`] and [`crate::LaunchInputs::validate`], with
    /// the sea's number of wave components (`None` = fixed ground, no
    /// synthesis).
    pub fn validate_work(
        &self,
        steps: &StepBound,
        n_components: Option<usize>,
    ) -> Result<(), OffshoreError> {
        steps.check()?;
        let samples = self.max_deck_samples();
        if samples.is_nan() || samples > MAX_COUPLING_STEPS {
            return Err(OffshoreError::input(
                "coupling.t_max_s / coupling.deck_node_s",
                format!("{samples:.4e} deck nodes"),
                "<= 1e6 deck nodes (bound of the work; deck_node_s = 0 synthesises at every step)",
            ));
        }
        if let Some(n) = n_components {
            let work = samples * n as f64;
            if work.is_nan() || work > MAX_DECK_COMPONENT_SAMPLES {
                return Err(OffshoreError::input(
                    "sea.synthesis.n_components × deck samples (coupling.t_max_s / coupling.deck_node_s, or the steps when 0)",
                    format!("{n} × {samples:.4e} = {work:.4e}"),
                    "<= 1e10 component samples (bound of the work; fewer components, a longer deck_node_s or a shorter t_max_s)",
                ));
            }
        }
        Ok(())
    }
}

/// Largest sea-state start time [`LandingInputs::t_sea_start_s`] accepted [s]
/// (11.6 days of sea; assumed, far beyond any record length). PlatformMotion.fmu's
/// `sea.t_start` declares the same range.
pub const T_SEA_START_MAX_S: f64 = 1e6;

/// Everything one landing needs besides its seed. `Default` = the paper's
/// system on fixed ground in calm air, the slack tether, ideal-ish navigation.
///
/// Serialised in every record (`inputs`) and read back by
/// [`crate::replay`]: a field missing from the input takes its `Default`
/// value (a record written before a field was added replays as it ran if the
/// new field's default is the old behaviour), an unknown field is an error;
/// the types with constructor invariants (spectra, spreading, RAO tables,
/// the platform configuration) are checked by their constructors on the way
/// in, the rest by [`LandingInputs::validate`] (the check [`crate::land`]
/// makes).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LandingInputs {
    /// Carriage + BLLS parameters (Tables 4–7).
    pub params: Parameters,
    /// Sea state and platform (its `rail` is the capture zone on the deck; its
    /// synthesis seed is replaced by the one derived from the landing's seed).
    /// `None` = fixed ground.
    pub sea: Option<PlatformMotionConfig>,
    /// Sea-state time of the landing's t = 0 [s] (which waves it meets), ≥ 0.
    pub t_sea_start_s: f64,
    /// Mean wind, shear, turbulence, gust.
    pub wind: WindConfig,
    /// Tether tension law (default slack).
    pub tether: TetherLaw,
    /// The tether's ground station.
    pub tether_anchor: TetherAnchor,
    /// Navigation sensor the synchronisation uses.
    pub nav: NavConfig,
    /// Capture tolerances.
    pub tolerances: Tolerances,
    /// Interface geometry and actuators.
    pub interface: InterfaceConfig,
    /// The final approach.
    pub approach: ApproachSetup,
    /// Rail length [m]; `None` = this model's fixed-ground system length (eq. 30).
    pub rail_length_m: Option<f64>,
    /// Position of the waiting deceleration trolley x_br,i [m]; `None` = the
    /// model's default (both operations fit on fixed ground).
    pub x_br_i: Option<f64>,
    /// Steps and tolerances.
    pub coupling: Coupling,
}

impl Default for LandingInputs {
    fn default() -> Self {
        Self {
            params: Parameters::default(),
            sea: None,
            t_sea_start_s: 0.0,
            wind: WindConfig::default(),
            tether: TetherLaw::default(),
            tether_anchor: TetherAnchor::default(),
            nav: NavConfig::default(),
            tolerances: Tolerances::default(),
            interface: InterfaceConfig::default(),
            approach: ApproachSetup::default(),
            rail_length_m: None,
            x_br_i: None,
            coupling: Coupling::default(),
        }
    }
}

impl LandingInputs {
    /// Calm, fixed ground, no turbulence, no dispersion, perfect navigation:
    /// the case that must reproduce the fixed-ground `Run`.
    pub fn calm_ideal() -> Self {
        let mut s = Self::default();
        s.approach.dispersion = DispersionSigma {
            x_m: 0.0,
            y_m: 0.0,
            z_m: 0.0,
            speed_m_s: 0.0,
            heading_rad: 0.0,
        };
        s.nav = NavConfig {
            sigma_pos_h_m: 0.0,
            sigma_pos_v_m: 0.0,
            sigma_vel_m_s: 0.0,
            latency_s: 0.0,
            rate_hz: 100.0,
            sigma_yaw_rad: 0.0,
        };
        s
    }

    /// Check everything (errors name the field and the allowed range).
    pub fn validate(&self) -> Result<(), OffshoreError> {
        self.params.validate().map_err(|e| {
            OffshoreError::input(&format!("params.{}", e.field), e.value, &e.allowed)
        })?;
        check(
            "params.t_sync",
            self.params.t_sync,
            0.0,
            5.0,
            true,
            "(0, 5] s (the synchronisation window)",
        )?;
        check(
            "t_sea_start_s",
            self.t_sea_start_s,
            0.0,
            T_SEA_START_MAX_S,
            false,
            "[0, 1e6] s",
        )?;
        if let Some(sea) = &self.sea {
            validate_sea(sea)?;
        }
        self.wind
            .validate()
            .map_err(|e| OffshoreError::Aircraft(format!("wind: {e}")))?;
        self.nav
            .validate()
            .map_err(|e| OffshoreError::Aircraft(format!("nav: {e}")))?;
        self.tether
            .validate()
            .map_err(|e| OffshoreError::Aircraft(format!("tether: {e}")))?;
        check(
            "tether_anchor.rail_x_m",
            self.tether_anchor.rail_x_m,
            -1e3,
            1e3,
            false,
            "[-1000, 1000] m",
        )?;
        check(
            "tether_anchor.height_m",
            self.tether_anchor.height_m,
            -100.0,
            100.0,
            false,
            "[-100, 100] m",
        )?;
        self.tolerances.validate()?;
        self.interface.validate()?;
        check(
            "approach.distance_m",
            self.approach.distance_m,
            30.0,
            5000.0,
            false,
            "[30, 5000] m",
        )?;
        self.approach
            .dispersion
            .validate()
            .map_err(|e| OffshoreError::Aircraft(e.to_string()))?;
        self.approach
            .aircraft
            .validate()
            .map_err(|e| OffshoreError::Aircraft(e.to_string()))?;
        self.approach
            .autopilot
            .validate(&self.approach.aircraft)
            .map_err(|e| OffshoreError::Aircraft(e.to_string()))?;
        self.check_t_max_covers_the_approach()?;
        check_rail_and_coupling(
            &self.params,
            self.rail_length_m,
            self.x_br_i,
            &self.coupling,
            &self.coupling.landing_steps(self.params.t_sync),
            self.sea.as_ref(),
        )
    }
}

/// Largest mean ground speed of an approach (its distance over its
/// duration), as a multiple of the airspeed reference plus the mean
/// tailwind at the approach's start height [-]: assumed 1.25, for the
/// initial airspeed dispersion, turbulence, gusts and the autopilot's
/// airspeed excursions: measured ≤ 1.056 (40 seeds each of the cases of
/// [`STOP_SPAN_S`], the 3 and 5 m/s tailwinds included: the time to the
/// capture point was ≥ 1.31 × [`LandingInputs::shortest_approach_s`]).
/// Only for the check that
/// `coupling.t_max_s` can cover the approach
/// ([`LandingInputs::shortest_approach_s`]).
pub const APPROACH_GROUND_SPEED_FACTOR: f64 = 1.25;

impl LandingInputs {
    /// A lower bound of the time the approach takes to reach the capture
    /// point [s]: the distance less the 4σ along-track dispersion (the draw
    /// is truncated there) over [`APPROACH_GROUND_SPEED_FACTOR`] × (airspeed
    /// reference + the mean tailwind at the start's height, 4σ above the
    /// glide path: the highest, so the strongest wind of a sheared
    /// profile). Review 6, F6.
    pub fn shortest_approach_s(&self) -> f64 {
        let a = &self.approach;
        let ap = &a.autopilot;
        let wind =
            crate::landing::wind_config(&self.wind, self.sea.as_ref(), self.interface.height_m);
        let z_start =
            ap.capture_height + a.distance_m * ap.glide_slope.tan() + 4.0 * a.dispersion.z_m;
        let tailwind = wind.flow_direction().x.max(0.0) * wind.mean_speed(z_start);
        let v_max = APPROACH_GROUND_SPEED_FACTOR * (ap.airspeed_ref + tailwind);
        (a.distance_m - 4.0 * a.dispersion.x_m).max(0.0) / v_max
    }

    /// Review 6, F6: `coupling.t_max_s` must leave the approach time to
    /// reach the capture point ([`Self::shortest_approach_s`]); a landing
    /// that cannot would only end `time_limit`.
    fn check_t_max_covers_the_approach(&self) -> Result<(), OffshoreError> {
        let need = self.shortest_approach_s();
        if self.coupling.t_max_s < need {
            return Err(OffshoreError::input(
                "coupling.t_max_s",
                Shown(self.coupling.t_max_s).to_string(),
                &format!(
                    ">= {} s, the shortest time the approach of approach.distance_m = {} m can take \
                     (the distance less its 4σ dispersion over {APPROACH_GROUND_SPEED_FACTOR} × \
                     (airspeed_ref + mean tailwind)): raise coupling.t_max_s or shorten the approach",
                    Shown((need * 1e3).ceil() / 1e3),
                    Shown(self.approach.distance_m)
                ),
            ));
        }
        Ok(())
    }
}

/// The checks a landing and a take-off share: rail length, the waiting
/// trolley's position (above the carriage start x0, the carriage model's own
/// bound) and the coupling with the work it implies.
pub(crate) fn check_rail_and_coupling(
    params: &Parameters,
    rail_length_m: Option<f64>,
    x_br_i: Option<f64>,
    coupling: &Coupling,
    steps: &StepBound,
    sea: Option<&PlatformMotionConfig>,
) -> Result<(), OffshoreError> {
    if let Some(l) = rail_length_m {
        check("rail_length_m", l, 1.0, 1000.0, false, "[1, 1000] m")?;
    }
    if let Some(x) = x_br_i {
        let x0 = elektrail_model::run::x_start(params);
        check_lazy(
            || "x_br_i".into(),
            x,
            x0,
            1000.0,
            true,
            || format!("(x0, 1000] m, x0 = {x0} m the carriage start"),
        )?;
    }
    coupling.validate()?;
    coupling.validate_work(steps, sea.map(|s| s.synthesis.n_components))
}

/// The sea configuration's numbers that the landing relies on.
pub(crate) fn validate_sea(sea: &PlatformMotionConfig) -> Result<(), OffshoreError> {
    if let wave_motion::Spectrum::Jonswap(j) = &sea.sea.spectrum {
        // lower bounds assumed (review 5, F2): below them the spectrum's
        // energy underflows (Hs 1e-300 m: m0 = 0) or leaves every band
        // (Tp 1e-300 s: m0 = NaN); a sea below 1 mm is calm (`sea` = null)
        check("sea.hs_m", j.hs(), 1e-3, 30.0, false, "[0.001, 30] m")?;
        check("sea.tp_s", j.tp(), 1.0, 40.0, false, "[1, 40] s")?;
    }
    check(
        "sea.rail.x_m",
        sea.rail.x_m,
        -1e3,
        1e3,
        false,
        "[-1000, 1000] m",
    )?;
    check(
        "sea.rail.y_m",
        sea.rail.y_m,
        -1e3,
        1e3,
        false,
        "[-1000, 1000] m",
    )?;
    check(
        "sea.rail.z_m",
        sea.rail.z_m,
        -1e3,
        1e3,
        false,
        "[-1000, 1000] m",
    )?;
    Ok(())
}

/// The one u64 seed of a landing, split into independent streams by
/// SplitMix64 (Steele, Lea & Flood 2014) of `seed ⊕ (stream · φ₆₄)`: the sea
/// phases, the turbulence, the navigation noise and the initial dispersion.
/// The same seed gives the same streams on any machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Seeds {
    pub sea: u64,
    pub turbulence: u64,
    pub nav: u64,
    pub dispersion: u64,
}

fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Seeds {
    /// Streams 1 (sea), 2 (turbulence), 3 (nav), 4 (dispersion) of `seed`.
    pub fn split(seed: u64) -> Self {
        let s = |k: u64| splitmix64(seed ^ k.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        Self {
            sea: s(1),
            turbulence: s(2),
            nav: s(3),
            dispersion: s(4),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coupling_fields_are_set_by_name_and_unknown_names_refused() {
        let mut c = Coupling::default();
        for (k, v) in [
            ("dt_approach_s", 0.08),
            ("dt_s", 0.01),
            ("dt_window_s", 0.002),
            ("dt_rail_s", 0.03),
            ("rtol", 1e-6),
            ("deck_node_s", 0.0),
        ] {
            c.set_field(k, v).unwrap();
        }
        assert_eq!(
            (
                c.dt_approach_s,
                c.dt_s,
                c.dt_window_s,
                c.dt_rail_s,
                c.rtol,
                c.deck_node_s
            ),
            (0.08, 0.01, 0.002, 0.03, 1e-6, 0.0)
        );
        assert!(c.set_field("t_max", 1.0).unwrap_err().contains("t_max"));
    }

    /// The landing's step rule: approach until planned, the planned step,
    /// the window step from `fine_from` (shortened to end at the window's
    /// end), the rail step after the window.
    #[test]
    fn step_schedule_rule() {
        let c = Coupling::default();
        let mut s = StepSchedule::default();
        assert_eq!(c.step_at(3.0, &s), c.dt_approach_s);
        s.planned = true;
        assert_eq!(c.step_at(3.0, &s), c.dt_s);
        s.fine_from_s = 7.8;
        assert_eq!(c.step_at(7.78, &s), c.dt_s);
        assert_eq!(c.step_at(7.8, &s), c.dt_window_s);
        s.window_end_s = 8.002;
        assert!(
            (c.step_at(8.0, &s) - 0.002).abs() < 1e-12,
            "shortened to the end"
        );
        assert_eq!(c.step_at(8.002, &s), c.dt_rail_s);
        // within 1e-12 s of the end: after the window; a short remainder is at least 1 µs
        assert_eq!(c.step_at(8.002 - 1e-13, &s), c.dt_rail_s);

        assert_eq!(c.step_at(8.002 - 1e-7, &s), 1e-6);
    }

    #[test]
    fn seeds_are_distinct_and_stable() {
        let a = Seeds::split(7);
        assert_eq!(a, Seeds::split(7));
        let v = [a.sea, a.turbulence, a.nav, a.dispersion];
        for i in 0..4 {
            for j in 0..i {
                assert_ne!(v[i], v[j]);
            }
        }
        assert_ne!(Seeds::split(8).sea, a.sea);
        // pinned: a change of the derivation changes every campaign's samples
        assert_eq!(splitmix64(0), 0xE220_A839_7B1D_CDAF);
    }

    fn barge_parametric() -> PlatformMotionConfig {
        PlatformMotionConfig::preset(2.0, 8.0, wave_motion::PlatformPreset::BargeParametric, 5)
            .unwrap()
    }

    fn field_of(e: OffshoreError) -> String {
        match e {
            OffshoreError::Input { field, .. } => field,
            e => panic!("not an input error: {e}"),
        }
    }

    /// Review 5, F1 (/tmp/rv5cmp/slow4.json, slow5.json, slow6.json): every
    /// value in its range, together hours of work and gigabytes of trace.
    #[test]
    fn the_work_of_a_coupling_is_bounded() {
        let fine = Coupling {
            dt_approach_s: 1e-5,
            dt_s: 1e-5,
            dt_window_s: 1e-5,
            dt_rail_s: 1e-5,
            t_max_s: 600.0,
            ..Coupling::default()
        };
        // each value is in its range, together 6e7 steps
        fine.validate().unwrap();
        let steps = fine.landing_steps(0.2);
        assert_eq!(steps.total(), 6e7 + 2.0);
        assert_eq!(
            field_of(fine.validate_work(&steps, None).unwrap_err()),
            "coupling.t_max_s"
        );
        let mut i = LandingInputs {
            sea: Some(barge_parametric()),
            coupling: fine,
            ..LandingInputs::default()
        };
        assert_eq!(field_of(i.validate().unwrap_err()), "coupling.t_max_s");
        // dt_rail_s alone is enough to ask for the steps
        i.coupling = Coupling {
            dt_rail_s: 1e-5,
            ..Coupling::default()
        };
        assert_eq!(field_of(i.validate().unwrap_err()), "coupling.t_max_s");
        // tiny deck nodes: 1.2e11 nodes kept in memory
        i.coupling = Coupling {
            deck_node_s: 1e-9,
            ..Coupling::default()
        };
        assert_eq!(
            field_of(i.validate().unwrap_err()),
            "coupling.t_max_s / coupling.deck_node_s"
        );
        // full-rate deck, 100 000 components, 600 s: 1.2e10 component samples
        // (the deck's work counts the smallest step over t_max_s, not the
        // schedule: deck600far in the docs)
        let mut sea = barge_parametric();
        sea.synthesis.n_components = 100_000;
        i.sea = Some(sea.clone());
        i.coupling = Coupling {
            deck_node_s: 0.0,
            t_max_s: 600.0,
            ..Coupling::default()
        };
        assert!(field_of(i.validate().unwrap_err()).starts_with("sea.synthesis.n_components"));
        // ... the same at 120 s (2.4e9, 2.7 s) and every coupling the code uses pass
        i.coupling.t_max_s = 120.0;
        // the rail's 0.05 s over STOP_SPAN_S and the approach's 0.08 s the
        // rest (dt_rail_s is the finer), 200 planned, 250 fine
        assert_eq!(
            i.coupling.landing_steps(0.2).total(),
            400.0 + 1250.0 + 200.0 + 250.0
        );
        i.validate().unwrap();
        for c in [Coupling::default(), Coupling::reference()] {
            let i = LandingInputs {
                sea: Some(barge_parametric()),
                coupling: c,
                ..LandingInputs::default()
            };
            i.validate().unwrap();
        }
        // fixed ground: no deck synthesis, the step bound still holds
        let i = LandingInputs {
            coupling: fine,
            ..LandingInputs::default()
        };
        assert!(i.validate().is_err());
        // the take-off: the same bound
        let l = crate::LaunchInputs {
            coupling: fine,
            ..crate::LaunchInputs::default()
        };
        assert_eq!(field_of(l.validate().unwrap_err()), "coupling.t_max_s");
        let l = crate::LaunchInputs {
            sea: Some(sea),
            coupling: Coupling {
                deck_node_s: 0.0,
                t_max_s: 600.0,
                ..Coupling::default()
            },
            ..crate::LaunchInputs::default()
        };
        assert!(field_of(l.validate().unwrap_err()).starts_with("sea.synthesis.n_components"));
    }

    /// Review 5, F2: x_br_i in (0, 1000] passed validate and was refused by
    /// the carriage model (x_br_i > x0); hs and tp near 0 passed and ran
    /// into m0 = 0 / NaN in the synthesis.
    #[test]
    fn x_br_i_and_the_sea_are_checked_where_the_model_needs_them() {
        let x0 = elektrail_model::run::x_start(&Parameters::default());
        for x in [1e-300, x0] {
            let i = LandingInputs {
                x_br_i: Some(x),
                ..LandingInputs::default()
            };
            assert_eq!(field_of(i.validate().unwrap_err()), "x_br_i");
            let l = crate::LaunchInputs {
                x_br_i: Some(x),
                ..crate::LaunchInputs::default()
            };
            assert_eq!(field_of(l.validate().unwrap_err()), "x_br_i");
        }
        LandingInputs {
            x_br_i: Some(x0 + 1.0),
            ..LandingInputs::default()
        }
        .validate()
        .unwrap();
        for (hs, tp, field) in [(1e-300, 8.0, "sea.hs_m"), (2.0, 1e-300, "sea.tp_s")] {
            let Ok(sea) = PlatformMotionConfig::preset(
                hs,
                tp,
                wave_motion::PlatformPreset::BargeParametric,
                5,
            ) else {
                continue; // the constructor refuses it already
            };
            let i = LandingInputs {
                sea: Some(sea),
                ..LandingInputs::default()
            };
            assert_eq!(field_of(i.validate().unwrap_err()), field);
        }
    }

    /// Harden (issue 13 leftovers): every range error shows its value by
    /// `elektrail_model::number::Shown` — 1e300 and 1e-300 in exponent form,
    /// not as 300-digit decimals — whichever crate checks it (offshore's
    /// `check`, the aircraft's, the carriage parameters', the sea's).
    #[test]
    fn range_errors_show_tiny_and_huge_values_in_exponent_form() {
        let shown = |e: OffshoreError| {
            let s = e.to_string();
            assert!(s.len() < 200, "{s}");
            assert!(!s.contains("0000000000"), "{s}");
            s
        };
        for (v, text) in [(1e300, "1e300"), (-1e-300, "-1e-300"), (-1e300, "-1e300")] {
            // offshore's own check
            let mut i = LandingInputs::default();
            i.tolerances.dx_m = v;
            let e = shown(i.validate().unwrap_err());
            assert!(
                e.contains(&format!("`tolerances.dx_m` = {text} is invalid")),
                "{e}"
            );
            let mut i = LandingInputs::default();
            i.coupling.dt_window_s = v;
            let e = shown(i.validate().unwrap_err());
            assert!(e.contains(&format!("= {text} is invalid")), "{e}");
            // the aircraft's
            let mut i = LandingInputs::default();
            i.approach.autopilot.k_h = v;
            let e = shown(i.validate().unwrap_err());
            assert!(
                e.contains(&format!("`autopilot.k_h` = {text} is invalid")),
                "{e}"
            );
            // the carriage parameters'
            let mut i = LandingInputs::default();
            i.params.d = v;
            let e = shown(i.validate().unwrap_err());
            assert!(e.contains(&format!("params.d` = {text} is invalid")), "{e}");
        }
        // the sea's (checked when the platform is built)
        for (v, text) in [(1e300, "1e300"), (-1e-300, "-1e-300")] {
            let mut i = LandingInputs {
                sea: Some(barge_parametric()),
                ..LandingInputs::default()
            };
            let wave_motion::ResponseModel::Parametric(p) = &mut i.sea.as_mut().unwrap().response
            else {
                panic!("parametric preset")
            };
            p.heave.as_mut().unwrap().static_gain = v;
            let e = shown(crate::land(&i, 1).unwrap_err());
            assert!(e.contains(&format!("static_gain = {text}: allowed")), "{e}");
        }
    }

    /// Harden (issue 13 leftovers): the step bound counts what the schedule
    /// does. Fine window steps of 1e-4 s at t_max_s 120 s were refused
    /// (120 s / 1e-4 s = 1.2e6 > 1e6) though the window lasts 0.2 s: now
    /// 400 rail (0.05 s over STOP_SPAN_S), 1250 approach (0.08 s the rest),
    /// 200 planned and 12 500 fine steps. A take-off with
    /// fine window steps likewise (its loop steps 10 ms on the rail). The
    /// message names each kind of step, its step and span, and the total.
    #[test]
    fn the_step_bound_counts_the_schedule() {
        let c = Coupling {
            dt_window_s: 1e-4,
            ..Coupling::default()
        };
        let b = c.landing_steps(0.2);
        assert_eq!(b.total(), 400.0 + 1250.0 + 200.0 + 12_500.0);
        LandingInputs {
            sea: Some(barge_parametric()),
            coupling: c,
            ..LandingInputs::default()
        }
        .validate()
        .unwrap();
        crate::LaunchInputs {
            coupling: c,
            ..crate::LaunchInputs::default()
        }
        .validate()
        .unwrap();
        assert_eq!(c.launch_steps(5.0).total(), 12_000.0);
        // every step 1e-4 s: the approach alone is 1.2e6 steps, refused and said
        let all = Coupling {
            dt_approach_s: 1e-4,
            dt_s: 1e-4,
            dt_window_s: 1e-4,
            dt_rail_s: 1e-4,
            ..Coupling::default()
        };
        let e = LandingInputs {
            coupling: all,
            ..LandingInputs::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("`coupling.t_max_s` = 120000")
                && e.contains("steps of dt_approach_s (≤ dt_rail_s) = 0.0001 s over 120 s")
                && e.contains("40000 steps of dt_s = 0.0001 s over 4 s")
                && e.contains("12002 steps of dt_window_s = 0.0001 s over 1.2002 s")
                && e.contains("<= 1e6 steps"),
            "{e}"
        );
        // the bound is an upper bound of what a landing does: the steps of
        // real landings (calm, barge Hs 2) stay below it
        for sea in [None, Some(barge_parametric())] {
            let i = LandingInputs {
                sea,
                ..LandingInputs::default()
            };
            let (_, trace) = crate::land_with_trace(&i, 3).unwrap();
            let b = i.coupling.landing_steps(i.params.t_sync);
            assert!(
                (trace.len() as f64) < b.total(),
                "{} {}",
                trace.len(),
                b.total()
            );
            for part in &b.parts {
                // each kind of step: its rows within its part
                let n = trace
                    .windows(2)
                    .filter(|w| ((w[1].t_s - w[0].t_s) - part.dt_s).abs() < 1e-9)
                    .count() as f64;
                assert!(n <= part.steps(), "{}: {n} > {}", part.step, part.steps());
            }
        }
    }

    /// Review 6, F8: the bound counted the approach and the rail after the
    /// window both at the finer of their steps over t_max_s, so 1e-4 s rail
    /// steps at t_max_s 120 s were refused (1.2e6 steps) though the carriage
    /// stops within seconds of the window. Now the rail counts over
    /// STOP_SPAN_S (20 s: 200 000 steps) and the approach the rest of
    /// t_max_s at its own step; such landings run, within each part of the
    /// bound. Still refused: 1e-5 s rail steps (2e6), every step 1e-4 s.
    /// The take-off likewise: dt_s 1e-4 s (its climb) over max(climb_s,
    /// STOP_SPAN_S), the roll the rest.
    #[test]
    fn fine_rail_steps_count_over_the_stop_span() {
        let c = Coupling {
            dt_rail_s: 1e-4,
            ..Coupling::default()
        };
        let b = c.landing_steps(0.2);
        let rail = (STOP_SPAN_S / 1e-4).ceil();
        let approach = ((120.0 - STOP_SPAN_S) / c.dt_approach_s).ceil();
        // the fine steps from 2 dt_s (> dt_rail_s here) before the window
        assert_eq!(c.fine_lead_s(), 0.04);
        let window = ((0.04 + 0.2 + FINE_SPAN_MARGIN_S) / 0.005).ceil();
        assert_eq!(
            b.total(),
            rail + approach + 200.0 + window,
            "{}",
            b.describe()
        );
        assert!(b.total() < MAX_COUPLING_STEPS, "{}", b.describe());
        assert!(
            b.describe()
                .contains("steps of dt_rail_s (after the window) = 0.0001 s over 20 s"),
            "{}",
            b.describe()
        );
        // never above the former bound (the cap)
        let old_outer = (120.0f64 / 1e-4).ceil();
        assert!(b.total() < old_outer, "{}", b.describe());
        for sea in [None, Some(barge_parametric())] {
            let i = LandingInputs {
                sea,
                coupling: c,
                ..LandingInputs::default()
            };
            i.validate().unwrap();
            let (rec, trace) = crate::land_with_trace(&i, 3).unwrap();
            assert_ne!(rec.first_failed.as_deref(), Some("time_limit"));
            assert!((trace.len() as f64) < b.total());
            for part in &b.parts {
                let n = trace
                    .windows(2)
                    .filter(|w| ((w[1].t_s - w[0].t_s) - part.dt_s).abs() < 1e-9)
                    .count() as f64;
                assert!(n <= part.steps(), "{}: {n} > {}", part.step, part.steps());
            }
        }
        // the other side: still refused, named
        for (dt_rail, dt_approach) in [(1e-5, 0.04), (1e-4, 1e-4)] {
            let c = Coupling {
                dt_rail_s: dt_rail,
                dt_approach_s: dt_approach,
                ..Coupling::default()
            };
            let e = LandingInputs {
                coupling: c,
                ..LandingInputs::default()
            }
            .validate()
            .unwrap_err();
            assert_eq!(field_of(e.clone()), "coupling.t_max_s", "{e}");
            assert!(e.to_string().contains("<= 1e6 steps"), "{e}");
        }
        // the take-off: fine climb steps
        let c = Coupling {
            dt_s: 1e-4,
            dt_window_s: 1e-4,
            ..Coupling::default()
        };
        let b = c.launch_steps(5.0);
        assert_eq!(
            b.total(),
            (STOP_SPAN_S / 1e-4).ceil() + ((120.0 - STOP_SPAN_S) / 0.01).ceil(),
            "{}",
            b.describe()
        );
        let l = crate::LaunchInputs {
            coupling: c,
            ..crate::LaunchInputs::default()
        };
        l.validate().unwrap();
        let (rec, trace) = crate::launch_with_trace(&l, 1).unwrap();
        assert!((trace.len() as f64) < b.total());
        let t_end = trace.last().unwrap().t_s;
        assert!(t_end > rec.release_time_s.unwrap() + l.climb_s, "{t_end}");
    }

    /// Review 6, F6: approach.distance_m was not checked against
    /// coupling.t_max_s: a 5000 m approach at 120 s ran and failed (first
    /// `never_synchronised`, then `time_limit`). Now refused by name when
    /// the approach cannot reach the capture point within t_max_s even at
    /// APPROACH_GROUND_SPEED_FACTOR × (airspeed + tailwind); a tailwind
    /// shortens the time the check allows for; a t_max_s that covers it passes.
    #[test]
    fn t_max_must_cover_the_approach() {
        let mut i = LandingInputs::default();
        i.approach.distance_m = 5000.0;
        let need = i.shortest_approach_s();
        // (5000 m − 4 × 5 m) / (1.25 × 25 m/s)
        assert!((need - 4980.0 / 31.25).abs() < 1e-9, "{need}");
        let e = i.validate().unwrap_err();
        assert_eq!(field_of(e.clone()), "coupling.t_max_s");
        let text = e.to_string();
        assert!(
            text.contains(">= 159.36 s") && text.contains("approach.distance_m = 5000 m"),
            "{text}"
        );
        i.coupling.t_max_s = 160.0;
        i.validate().unwrap();
        // a tailwind: the aircraft may arrive sooner, so less time is required
        i.coupling.t_max_s = 120.0;
        i.wind = elektrail_aircraft::WindConfig::steady(10.0, std::f64::consts::PI);
        assert!(
            i.shortest_approach_s() < 120.0,
            "{}",
            i.shortest_approach_s()
        );
        i.validate().unwrap();
        // a headwind does not lengthen what is required (only a tailwind counts)
        i.wind = elektrail_aircraft::WindConfig::steady(10.0, 0.0);
        assert_eq!(i.shortest_approach_s(), need);
        // the default approach: (200 m − 20 m) / 31.25 m/s = 5.76 s
        let mut d = LandingInputs::default();
        assert!((d.shortest_approach_s() - 5.76).abs() < 1e-9);
        d.coupling.t_max_s = 6.0;
        d.validate().unwrap();
        d.coupling.t_max_s = 5.5;
        assert_eq!(field_of(d.validate().unwrap_err()), "coupling.t_max_s");
    }
}

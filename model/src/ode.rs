//! Explicit Dormand–Prince 5(4) integrator with terminal-event location.
//!
//! Why hand-written: the hybrid system switches its right-hand side at every
//! located event, and the FMU must serialise the integrator state exactly
//! (pointer-free, bit-identical rollback). A fixed-size, allocation-free
//! DOPRI5 on `[f64; N]` gives both in ~200 auditable lines; see the README's
//! dependency notes for the trade-off against `diffsol`.
//!
//! Events are located by an Illinois (modified regula falsi) iteration on the
//! step length τ ∈ (0, h], where each trial evaluates a *real* RK step of length
//! τ from the accepted step start, so the event state is as accurate as any
//! accepted step (not an interpolant). Times are located to [`Tolerances::t_event`].
//!
//! Bounded work by construction: every [`Integrator::advance`] call has a
//! [`Budget`] of RK step attempts derived from the interval and the minimum
//! mean step `h_max /` [`STEPS_PER_H_MAX`] (capped at [`MAX_STEPS_PER_CALL`]); a
//! step that does not advance time, non-finite inputs or invalid tolerances are
//! errors. So no input can make one call loop or allocate without bound.

/// Integration tolerances.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Tolerances {
    /// Relative tolerance per component [-].
    pub rtol: f64,
    /// Absolute tolerance per component [state units].
    pub atol: f64,
    /// Largest step [s]; also bounds the spacing of recorded samples.
    pub h_max: f64,
    /// Event-time tolerance [s].
    pub t_event: f64,
}

impl Tolerances {
    /// Check that the tolerances can drive the integrator: all finite,
    /// `rtol` ≥ 0, `atol` ≥ 0 and not both 0, `h_max` > 0, `t_event` > 0.
    pub fn validate(&self) -> Result<(), OdeError> {
        let bad = |field: &'static str, value: f64, allowed: &'static str| {
            Err(OdeError::InvalidTolerance {
                field,
                value,
                allowed,
            })
        };
        if !(self.rtol.is_finite() && self.rtol >= 0.0) {
            return bad("rtol", self.rtol, "finite and >= 0");
        }
        if !(self.atol.is_finite() && self.atol >= 0.0) {
            return bad("atol", self.atol, "finite and >= 0");
        }
        if self.rtol == 0.0 && self.atol == 0.0 {
            return bad("atol", self.atol, "> 0 when rtol = 0");
        }
        if !(self.h_max.is_finite() && self.h_max > 0.0) {
            return bad("h_max", self.h_max, "finite and > 0 s");
        }
        if !(self.t_event.is_finite() && self.t_event > 0.0) {
            return bad("t_event", self.t_event, "finite and > 0 s");
        }
        Ok(())
    }
}

/// Smallest relative (= absolute) tolerance the integrator is trusted with:
/// over 274 random valid parameter sets (defaults × 0.3…1.7, e_i 0.2…1, both
/// operations), rtol = 1e-14 ends 15 runs with a step-size underflow, 5e-14
/// one, 1e-13 none; the floor keeps a factor 10 (test
/// `tolerance_floor_completes_random_runs` in tests/bounded_work.rs).
pub const RTOL_MIN: f64 = 1e-12;

/// Mean RK steps (accepted + rejected) allowed per `h_max` of simulated
/// interval: the budget assumes the mean step stays above `h_max / 64`.
/// Normal runs take about one step per `h_max` (the step is `h_max`-limited);
/// assumed margin, checked by `tests::normal_runs_use_a_fraction_of_the_budget`.
pub const STEPS_PER_H_MAX: f64 = 64.0;
/// Steps every call may take on top of the interval-derived share (events,
/// start-up, rejected steps near discontinuities).
pub const STEP_BUDGET_BASE: u64 = 10_000;
/// Absolute cap on the RK step attempts of one `advance` call (≈ 2–4 s of
/// CPU): bounds the work of a call over a huge interval.
pub const MAX_STEPS_PER_CALL: u64 = 2_000_000;

/// Work limit of one [`Integrator::advance`] call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Budget {
    /// RK step attempts (accepted and rejected) allowed.
    pub max_steps: u64,
}

impl Budget {
    /// `STEP_BUDGET_BASE + STEPS_PER_H_MAX · ⌈interval / h_max⌉`, at most
    /// [`MAX_STEPS_PER_CALL`].
    pub fn for_interval(interval: f64, tol: &Tolerances) -> Self {
        let per = (interval.max(0.0) / tol.h_max).ceil() * STEPS_PER_H_MAX;
        let extra = if per.is_finite() {
            per.min(MAX_STEPS_PER_CALL as f64) as u64
        } else {
            MAX_STEPS_PER_CALL
        };
        Self {
            max_steps: (STEP_BUDGET_BASE + extra).min(MAX_STEPS_PER_CALL),
        }
    }
}

impl Default for Tolerances {
    fn default() -> Self {
        Self {
            rtol: 1e-10,
            atol: 1e-10,
            h_max: 1e-3,
            t_event: 1e-13,
        }
    }
}

/// Butcher tableau of Dormand & Prince (1980), DOPRI5 (Hairer, Nørsett & Wanner, Table 5.2).
mod tableau {
    pub const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
    pub const A: [[f64; 6]; 7] = [
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
        [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
        [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
        [
            19372.0 / 6561.0,
            -25360.0 / 2187.0,
            64448.0 / 6561.0,
            -212.0 / 729.0,
            0.0,
            0.0,
        ],
        [
            9017.0 / 3168.0,
            -355.0 / 33.0,
            46732.0 / 5247.0,
            49.0 / 176.0,
            -5103.0 / 18656.0,
            0.0,
        ],
        [
            35.0 / 384.0,
            0.0,
            500.0 / 1113.0,
            125.0 / 192.0,
            -2187.0 / 6784.0,
            11.0 / 84.0,
        ],
    ];
    /// 5th-order weights (FSAL: equal to the last row of A).
    pub const B: [f64; 7] = [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
        0.0,
    ];
    /// Error weights b − b̂.
    pub const E: [f64; 7] = [
        71.0 / 57600.0,
        0.0,
        -71.0 / 16695.0,
        71.0 / 1920.0,
        -17253.0 / 339200.0,
        22.0 / 525.0,
        -1.0 / 40.0,
    ];
}

/// One DOPRI5 step of length `h` from `(t, y)`; returns (y_new, error estimate).
pub fn rk_step<const N: usize>(
    f: &impl Fn(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    h: f64,
) -> ([f64; N], [f64; N]) {
    let k1 = f(t, y);
    let s = rk_step_from(f, t, y, h, &k1);
    (s.y1, s.err)
}

/// A DOPRI5 step with its last stage (see [`rk_step_from`]).
struct RkStep<const N: usize> {
    y1: [f64; N],
    err: [f64; N],
    /// f(t + h, y_7) of the seventh stage.
    k7: [f64; N],
    /// y_7 equals y1 bit for bit (DOPRI5 is FSAL: its last stage is taken at
    /// the new solution), so `k7` = f(t + h, y1).
    fsal: bool,
}

/// [`rk_step`] with the first stage k1 = f(t, y) given (reused by a retried
/// step, the event location and, first same as last, the next step): the
/// same arithmetic, so the same bits.
fn rk_step_from<const N: usize>(
    f: &impl Fn(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    h: f64,
    k1: &[f64; N],
) -> RkStep<N> {
    use tableau::*;
    let mut k = [[0.0; N]; 7];
    k[0] = *k1;
    let mut y7 = *y;
    for s in 1..7 {
        let mut ys = *y;
        for (j, kj) in k.iter().enumerate().take(s) {
            let a = A[s][j];
            if a != 0.0 {
                for i in 0..N {
                    ys[i] += h * a * kj[i];
                }
            }
        }
        k[s] = f(t + C[s] * h, &ys);
        if s == 6 {
            y7 = ys;
        }
    }
    let mut y1 = *y;
    let mut err = [0.0; N];
    for s in 0..7 {
        for i in 0..N {
            y1[i] += h * B[s] * k[s][i];
            err[i] += h * E[s] * k[s][i];
        }
    }
    let fsal = y1.iter().zip(&y7).all(|(a, b)| a.to_bits() == b.to_bits());
    RkStep {
        y1,
        err,
        k7: k[6],
        fsal,
    }
}

/// Why an integration stopped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stop {
    /// Reached the requested end time.
    EndTime,
    /// Event function `index` crossed zero.
    Event(usize),
}

/// Integration failure.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum OdeError {
    #[error("step size underflow at t = {} s (h = {} s): the right-hand side is not smooth enough or not finite", crate::number::Shown(*.t), crate::number::Shown(*.h))]
    StepUnderflow { t: f64, h: f64 },
    #[error("non-finite state at t = {} s", crate::number::Shown(*.t))]
    NonFinite { t: f64 },
    #[error("step at t = {} s of h = {} s does not advance time (t + h == t in floating point)", crate::number::Shown(*.t), crate::number::Shown(*.h))]
    NoProgress { t: f64, h: f64 },
    #[error("step budget of {steps} RK steps exhausted at t = {} s before t_end = {} s: the mean step fell below h_max/64, the run cannot progress", crate::number::Shown(*.t), crate::number::Shown(*.t_end))]
    StepBudget { t: f64, t_end: f64, steps: u64 },
    #[error(
        "stored-sample budget of {samples} samples exhausted at t = {} s before t_end = {} s",
        crate::number::Shown(*.t),
        crate::number::Shown(*.t_end)
    )]
    SampleBudget { t: f64, t_end: f64, samples: usize },
    #[error("non-finite integration input at the start: t = {} s, t_end = {} s, or a state component", crate::number::Shown(*.t), crate::number::Shown(*.t_end))]
    NonFiniteInput { t: f64, t_end: f64 },
    #[error("tolerance `{field}` = {} is invalid: allowed {allowed}", crate::number::Shown(*.value))]
    InvalidTolerance {
        field: &'static str,
        value: f64,
        allowed: &'static str,
    },
}

/// Adaptive integrator state; plain data so it can be cloned and serialised.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Integrator<const N: usize> {
    pub t: f64,
    pub y: [f64; N],
    /// Step-size proposal for the next step [s].
    pub h: f64,
    pub tol: Tolerances,
}

impl<const N: usize> Integrator<N> {
    pub fn new(t: f64, y: [f64; N], tol: Tolerances) -> Self {
        Self {
            t,
            y,
            h: (tol.h_max * 0.1).max(1e-9),
            tol,
        }
    }

    fn error_norm(&self, y0: &[f64; N], y1: &[f64; N], err: &[f64; N]) -> f64 {
        let mut s = 0.0;
        for i in 0..N {
            let sc = self.tol.atol + self.tol.rtol * y0[i].abs().max(y1[i].abs());
            s += (err[i] / sc).powi(2);
        }
        (s / N as f64).sqrt()
    }

    /// Integrate until `t_end` or until one of the event functions `g` changes
    /// sign (terminal). `on_step` is called after every accepted step with the
    /// new `(t, y)`. `g` must be non-zero at the start, or its sign at the start
    /// is taken from the first step. Work is bounded by
    /// [`Budget::for_interval`]`(t_end − t)`.
    pub fn advance<const M: usize>(
        &mut self,
        f: &impl Fn(f64, &[f64; N]) -> [f64; N],
        g: &impl Fn(f64, &[f64; N]) -> [f64; M],
        t_end: f64,
        mut on_step: impl FnMut(f64, &[f64; N]),
    ) -> Result<Stop, OdeError> {
        let budget = Budget::for_interval(t_end - self.t, &self.tol);
        self.advance_bounded(f, g, t_end, budget, |t, y| {
            on_step(t, y);
            std::ops::ControlFlow::Continue(())
        })
    }

    /// [`Integrator::advance`] with an explicit budget; `on_step` may stop the
    /// integration by returning `Break(e)`, which is returned as the error.
    pub fn advance_bounded<const M: usize>(
        &mut self,
        f: &impl Fn(f64, &[f64; N]) -> [f64; N],
        g: &impl Fn(f64, &[f64; N]) -> [f64; M],
        t_end: f64,
        budget: Budget,
        mut on_step: impl FnMut(f64, &[f64; N]) -> std::ops::ControlFlow<OdeError>,
    ) -> Result<Stop, OdeError> {
        self.advance_with_rates(f, g, t_end, budget, None, |t, y, _| on_step(t, y))
    }

    /// [`Integrator::advance_bounded`] that also hands `on_step` the
    /// derivative f(t, y) at each accepted state (the step's last stage when
    /// DOPRI5's first-same-as-last property holds bit for bit, else a fresh
    /// evaluation), and takes f(t, y) at the start as `rate0` if the caller
    /// has it (it must be f(self.t, self.y)). The first stage of every step
    /// is the previous step's last one where that holds, and a retried step
    /// or the event location reuse the step's first stage: fewer evaluations
    /// of f, the same arithmetic, so the same bits as without the reuse.
    pub fn advance_with_rates<const M: usize>(
        &mut self,
        f: &impl Fn(f64, &[f64; N]) -> [f64; N],
        g: &impl Fn(f64, &[f64; N]) -> [f64; M],
        t_end: f64,
        budget: Budget,
        rate0: Option<[f64; N]>,
        mut on_step: impl FnMut(f64, &[f64; N], &[f64; N]) -> std::ops::ControlFlow<OdeError>,
    ) -> Result<Stop, OdeError> {
        self.tol.validate()?;
        if !(self.t.is_finite() && t_end.is_finite() && self.y.iter().all(|v| v.is_finite())) {
            return Err(OdeError::NonFiniteInput { t: self.t, t_end });
        }
        if !(self.h.is_finite() && self.h > 0.0) {
            self.h = (self.tol.h_max * 0.1).max(1e-9);
        }
        let mut steps: u64 = 0;
        let mut g0 = g(self.t, &self.y);
        // f(self.t, self.y), evaluated when first needed
        let mut k1 = rate0;
        loop {
            let remaining = t_end - self.t;
            if remaining <= 1e-15 * t_end.abs().max(1.0) {
                return Ok(Stop::EndTime);
            }
            let k1v = *k1.get_or_insert_with(|| f(self.t, &self.y));
            let mut h = self.h.min(self.tol.h_max).min(remaining);
            let (y1, h_used, last) = loop {
                steps += 1;
                if steps > budget.max_steps {
                    return Err(OdeError::StepBudget {
                        t: self.t,
                        t_end,
                        steps: budget.max_steps,
                    });
                }
                let st = rk_step_from(f, self.t, &self.y, h, &k1v);
                let (y1, err) = (st.y1, st.err);
                let en = self.error_norm(&self.y, &y1, &err);
                if !en.is_finite() {
                    h *= 0.1;
                } else if en <= 1.0 {
                    let fac = if en == 0.0 {
                        5.0
                    } else {
                        (0.9 * en.powf(-0.2)).clamp(0.2, 5.0)
                    };
                    self.h = h * fac;
                    break (y1, h, st.fsal.then_some(st.k7));
                } else {
                    h *= (0.9 * en.powf(-0.2)).clamp(0.1, 0.9);
                }
                if h.is_nan() || h < 1e-14 * self.t.abs().max(1.0) {
                    return Err(OdeError::StepUnderflow { t: self.t, h });
                }
            };
            if y1.iter().any(|v| !v.is_finite()) {
                return Err(OdeError::NonFinite { t: self.t + h_used });
            }
            let t1 = if h_used == remaining {
                t_end
            } else {
                self.t + h_used
            };
            if t1 <= self.t {
                return Err(OdeError::NoProgress {
                    t: self.t,
                    h: h_used,
                });
            }
            let g1 = g(t1, &y1);
            // Earliest sign change among the event functions.
            let mut best: Option<(usize, f64, [f64; N])> = None;
            for m in 0..M {
                let crossed = (g0[m] < 0.0 && g1[m] >= 0.0) || (g0[m] > 0.0 && g1[m] <= 0.0);
                if crossed {
                    let (tau, ye) = self.locate(f, g, m, (g0[m], g1[m]), h_used, &k1v, &y1);
                    if best.as_ref().is_none_or(|b| tau < b.1) {
                        best = Some((m, tau, ye));
                    }
                }
            }
            if let Some((m, tau, ye)) = best {
                self.t += tau;
                self.y = ye;
                let dy = f(self.t, &self.y);
                if let std::ops::ControlFlow::Break(e) = on_step(self.t, &self.y, &dy) {
                    return Err(e);
                }
                return Ok(Stop::Event(m));
            }
            // the last stage was taken at (self.t + h_used, y1)
            let dy = match last {
                Some(k7) if t1 == self.t + h_used => k7,
                _ => f(t1, &y1),
            };
            self.t = t1;
            self.y = y1;
            g0 = g1;
            k1 = Some(dy);
            if let std::ops::ControlFlow::Break(e) = on_step(self.t, &self.y, &dy) {
                return Err(e);
            }
        }
    }

    /// Illinois iteration on τ with real RK sub-steps from the step start
    /// (`k1` = f at the step start; `y1` the accepted step of length `h`,
    /// the bracket's far end, with `(ga, gb)` the event function at both ends).
    #[allow(clippy::too_many_arguments)]
    fn locate<const M: usize>(
        &self,
        f: &impl Fn(f64, &[f64; N]) -> [f64; N],
        g: &impl Fn(f64, &[f64; N]) -> [f64; M],
        m: usize,
        (ga, gb): (f64, f64),
        h: f64,
        k1: &[f64; N],
        y1: &[f64; N],
    ) -> (f64, [f64; N]) {
        let (mut a, mut fa) = (0.0_f64, ga);
        let (mut b, mut fb) = (h, gb);
        let mut yb = *y1;
        let mut side = 0i8;
        for _ in 0..200 {
            if (b - a).abs() <= self.tol.t_event {
                break;
            }
            let mut c = (a * fb - b * fa) / (fb - fa);
            if !c.is_finite() || c <= a.min(b) || c >= a.max(b) {
                c = 0.5 * (a + b);
            }
            let yc = rk_step_from(f, self.t, &self.y, c, k1).y1;
            let fc = g(self.t + c, &yc)[m];
            if fc == 0.0 {
                return (c, yc);
            }
            if (fc > 0.0) == (fb > 0.0) {
                b = c;
                fb = fc;
                yb = yc;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            } else {
                a = c;
                fa = fc;
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            }
        }
        // Return the end on the far side of the surface so the event has happened.
        (b, yb)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 13 leftovers (fix, item 4): every time in an integration error
    /// is shown by [`crate::number::Shown`] (1e-300 was a 302-character
    /// decimal).
    #[test]
    fn ode_errors_show_tiny_times_in_exponent_form() {
        let (t, h) = (1e-300, -1e-300);
        for e in [
            OdeError::StepUnderflow { t, h },
            OdeError::NonFinite { t },
            OdeError::NoProgress { t, h },
            OdeError::StepBudget {
                t,
                t_end: h,
                steps: 7,
            },
            OdeError::SampleBudget {
                t,
                t_end: h,
                samples: 7,
            },
            OdeError::NonFiniteInput { t, t_end: h },
        ] {
            let s = e.to_string();
            assert!(s.contains("t = 1e-300 s"), "{s}");
            assert!(!s.contains("00000000"), "{s}");
            assert!(s.len() < 200, "{s}");
        }
    }

    #[test]
    fn exponential_decay_matches_analytic() {
        let f = |_t: f64, y: &[f64; 1]| [-y[0]];
        let g = |_t: f64, _y: &[f64; 1]| [1.0];
        let mut it = Integrator::new(0.0, [1.0], Tolerances::default());
        let stop = it.advance(&f, &g, 2.0, |_, _| {}).unwrap();
        assert_eq!(stop, Stop::EndTime);
        assert!((it.y[0] - (-2.0f64).exp()).abs() < 1e-9);
        assert_eq!(it.t, 2.0);
    }

    /// The rates handed to `on_step` are f at the reported state bit for bit
    /// (also for a t-dependent f and at the interval's end), the reuse of
    /// stages leaves the states those of fresh steps (a reference loop
    /// calling `rk_step` with the same step sizes), and it saves evaluations.
    #[test]
    fn reused_stages_give_the_same_bits_and_fewer_evaluations() {
        use std::cell::Cell;
        let calls = Cell::new(0u64);
        let f = |t: f64, y: &[f64; 2]| {
            calls.set(calls.get() + 1);
            [y[1], -y[0] + 0.3 * (2.0 * t).sin()]
        };
        let g = |_t: f64, _y: &[f64; 2]| [1.0];
        let tol = Tolerances {
            rtol: 1e-8,
            atol: 1e-8,
            h_max: 0.05,
            t_event: 1e-13,
        };
        let mut it = Integrator::new(0.0, [1.0, 0.0], tol);
        let mut states = vec![(it.t, it.y)];
        let budget = Budget::for_interval(3.7, &tol);
        let stop = it
            .advance_with_rates(&f, &g, 3.7, budget, None, |t, y, dy| {
                assert_eq!(dy.map(f64::to_bits), f(t, y).map(f64::to_bits), "t = {t}");
                states.push((t, *y));
                std::ops::ControlFlow::Continue(())
            })
            .unwrap();
        assert_eq!(stop, Stop::EndTime);
        let n_steps = states.len() as u64 - 1;
        // 6 new stages per accepted step (+ the check calls above, 1 per
        // step, + the first stage and rejected tries)
        assert!(
            calls.get() <= 7 * n_steps + 10,
            "{} calls, {n_steps} steps",
            calls.get()
        );
        for w in states.windows(2) {
            let ((t0, y0), (t1, y1)) = (w[0], w[1]);
            let (y_ref, _) = rk_step(&f, t0, &y0, t1 - t0);
            // the step length t1 - t0 may differ from the one taken by an ulp
            for i in 0..2 {
                assert!((y_ref[i] - y1[i]).abs() < 1e-15, "t = {t1}");
            }
        }
    }

    #[test]
    fn event_located_on_harmonic_oscillator() {
        // y = cos t crosses zero at π/2.
        let f = |_t: f64, y: &[f64; 2]| [y[1], -y[0]];
        let g = |_t: f64, y: &[f64; 2]| [y[0]];
        let mut it = Integrator::new(0.0, [1.0, 0.0], Tolerances::default());
        let stop = it.advance(&f, &g, 10.0, |_, _| {}).unwrap();
        assert_eq!(stop, Stop::Event(0));
        assert!(
            (it.t - std::f64::consts::FRAC_PI_2).abs() < 1e-9,
            "{}",
            it.t
        );
    }
}

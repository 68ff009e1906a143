//! Synchronisation of the carriage with the aircraft: the BLLS release timed
//! from the aircraft's predicted arrival, and the motor tracking the
//! aircraft's along-track position and speed during the window.
//!
//! * **Stroke plan.** The stroke's duration T_s and end point x_s for a
//!   rail-relative target speed are predicted by the carriage model itself
//!   on a calm, level rail with the mean headwind ([`plan_stroke`]). The
//!   deck's motion *during* the stroke does not enter the carriage's
//!   prediction (the stroke is short against the platform's periods); it is
//!   absorbed by the tracking.
//! * **Release law** ([`predict_window`]). Where the capture zone will be at
//!   the window's start is predicted from the deck's state *at planning
//!   time* (the platform's own motion sensors are assumed to give it without
//!   error): the interface's along-track offset δ from its rail position
//!   x_s − x_capture (surge, pitch × interface height, yaw lever arm), its
//!   rate δ̇ and acceleration δ̈. With the measured (latency-compensated)
//!   position x̂ and ground speed v̂ of the aircraft, the time to the window
//!   τ solves x̂ + v̂ τ = (x_s − x_capture) + δ + δ̇ τ + ½ δ̈ τ² (one fixed-point
//!   correction of the first-order solution τ₁ = (X + δ − x̂)/(v̂ − δ̇)), and
//!   the carriage is released at t_rel = t + τ − T_s, located inside the
//!   coupling step (the carriage run starts at that instant, not on the step
//!   grid).
//! * **Stroke target.** The interface's inertial speed is v_rail + δ̇, so the
//!   stroke's rail-relative target is v_sync = v̂ − δ̇(t_w), with
//!   δ̇(t_w) ≈ δ̇ + δ̈ τ. The stroke is planned first with v_sync = v̂ (to know
//!   x_s, T_s roughly) and re-planned once with the deck-corrected target
//!   shortly before the release ([`REPLAN_LEAD_S`]), so the prediction
//!   horizon is ≈ T_s + 0.1 s ≈ 0.5 s, short against platform periods ≥ 4 s.
//! * **Tracking.** In the window the motor force is
//!   F = F_ff + m (ω² Δx + 2ζω Δv), clamped to [−F_br, F_m] (Table 4), with
//!   F_ff cancelling the other along-rail forces except the deck's frame
//!   inertia −m a_along (so the carriage holds its *inertial* speed, as the
//!   aircraft it follows does, not its speed relative to the moving deck),
//!   and Δx, Δv the measured along-track offset and relative speed.
//!   ω = 8 rad/s, ζ = 0.9 (assumed).

use elektrail_model::run::{Inputs, Operation, Run, RunConfig, RunPhase};
use elektrail_model::{Environment, ModelError, Parameters, Tolerances};

/// The predicted stroke of a release.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StrokePlan {
    /// Target speed [m/s].
    pub v_sync: f64,
    /// Time from release to v_sync [s].
    pub t_stroke_s: f64,
    /// Rail position at v_sync [m].
    pub x_sync_m: f64,
}

/// How long before the predicted release the stroke is re-planned with the
/// deck-corrected target speed [s] (assumed; ≥ the approach step: 0.08 s
/// by default since 24 Dec 2026, at most 0.1 s by validation).
pub const REPLAN_LEAD_S: f64 = 0.1;

/// The predicted window start of a release plan, from the deck at planning
/// time (module docs, release law).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowPrediction {
    /// Time from now to the window's start τ [s].
    pub tau_s: f64,
    /// Predicted along-track deck velocity of the interface at the window's
    /// start δ̇(t_w) [m/s].
    pub delta_dot_at_window: f64,
}

/// The release law's prediction: `x_rail_a` = x_s − x_capture, the capture
/// zone's frame-A position on a still deck [m]; `delta`, `delta_dot`,
/// `delta_ddot` the interface's along-track deck displacement [m], velocity
/// [m/s] and acceleration [m/s²] at planning time; `x_hat`, `v_hat` the
/// measured aircraft position [m] and ground speed [m/s]. `None` if the
/// aircraft does not close on the interface (v̂ ≤ δ̇).
pub fn predict_window(
    x_rail_a: f64,
    delta: f64,
    delta_dot: f64,
    delta_ddot: f64,
    x_hat: f64,
    v_hat: f64,
) -> Option<WindowPrediction> {
    let closing = v_hat - delta_dot;
    if closing <= 0.0 {
        return None;
    }
    let tau1 = (x_rail_a + delta - x_hat) / closing;
    let tau = (x_rail_a + delta + 0.5 * delta_ddot * tau1 * tau1 - x_hat) / closing;
    Some(WindowPrediction {
        tau_s: tau,
        delta_dot_at_window: delta_dot + delta_ddot * tau.max(0.0),
    })
}

/// The carriage's configuration for a landing with target speed `v_sync`.
pub fn run_config(params: &Parameters, x_br_i: f64, v_sync: f64, tol: Tolerances) -> RunConfig {
    let mut p = params.clone();
    p.v_sync = v_sync;
    RunConfig {
        params: p,
        operation: Operation::Landing,
        x_br_i,
        tol,
    }
}

/// Predict the stroke to `cfg.params.v_sync` on a level rail with `headwind` [m/s].
pub fn plan_stroke(cfg: &RunConfig, headwind: f64) -> Result<StrokePlan, ModelError> {
    let mut r = Run::new(cfg.clone())?;
    r.carry_step = true;
    let inp = Inputs {
        env: Environment {
            headwind,
            ..Environment::default()
        },
        ..Inputs::default()
    };
    // the stroke is ~1 s; bounded loop
    let mut t = 0.0;
    while !matches!(
        r.phase,
        RunPhase::Synchronisation | RunPhase::Stopped | RunPhase::Failed | RunPhase::Cruise
    ) && t < 30.0
    {
        t += 0.5;
        r.advance(t, &inp)?;
        if r.phase == RunPhase::Synchronisation {
            break;
        }
    }
    let (t_s, _) = *r
        .switches
        .iter()
        .find(|s| s.1 == RunPhase::Synchronisation)
        .ok_or_else(|| {
            ModelError::Param(elektrail_model::ParamError {
                field: "v_sync".into(),
                value: cfg.params.v_sync.to_string(),
                allowed: "reachable by the carriage before the deceleration trolley".into(),
            })
        })?;
    // the window holds the speed exactly: step back to the switch
    Ok(StrokePlan {
        v_sync: cfg.params.v_sync,
        t_stroke_s: t_s,
        x_sync_m: r.y[0] - r.y[1] * (r.t - t_s),
    })
}

/// Motor tracking law of the window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tracker {
    /// Bandwidth ω [rad/s].
    pub omega: f64,
    /// Damping ratio ζ.
    pub zeta: f64,
}

impl Default for Tracker {
    fn default() -> Self {
        Self {
            omega: 8.0,
            zeta: 0.9,
        }
    }
}

impl Tracker {
    /// Motor force command [N] for the run's current state and inputs, with
    /// measured along-track offset `dx` = x_uav − x_interface [m] and relative
    /// speed `dv` [m/s].
    pub fn force(&self, run: &Run, inputs: &Inputs, dx: f64, dv: f64) -> f64 {
        let p = &run.cfg.params;
        let spec = run.spec(inputs);
        let f = spec.forces(p, &inputs.env, run.y[0], run.y[1]);
        // not the frame inertia −m a_along: the carriage follows an inertial aircraft
        let f_ff = -(f.total() - f.f_motor - f.f_frame);
        let m = spec.group.mass(p);
        let w = self.omega;
        (f_ff + m * (w * w * dx + 2.0 * self.zeta * w * dv)).clamp(-p.f_br, p.f_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use elektrail_model::run::default_x_br_i;

    #[test]
    fn stroke_plan_matches_the_run_and_shortens_with_headwind() {
        let p = Parameters::default();
        let xb = default_x_br_i(&p).unwrap();
        let cfg = run_config(&p, xb, 25.0, Tolerances::default());
        let a = plan_stroke(&cfg, 0.0).unwrap();
        // the paper's landing acceleration: Δx_la ≈ 5 m (Table 8), ~0.4 s
        let x0 = elektrail_model::run::x_start(&p);
        assert!((a.x_sync_m - x0 - 5.0).abs() < 0.5, "{a:?}");
        let cfg = run_config(&p, xb, 17.0, Tolerances::default());
        let b = plan_stroke(&cfg, 8.0).unwrap();
        assert!(b.t_stroke_s < a.t_stroke_s && b.x_sync_m < a.x_sync_m);
    }

    /// On a deck moving at constant velocity the prediction is exact: the
    /// aircraft and the interface meet at τ.
    #[test]
    fn window_prediction_meets_a_moving_interface() {
        let (x_a, d, dd, xh, vh) = (100.0, -0.3, 0.4, -400.0, 25.0);
        let p = predict_window(x_a, d, dd, 0.0, xh, vh).unwrap();
        assert!(((xh + vh * p.tau_s) - (x_a + d + dd * p.tau_s)).abs() < 1e-9);
        assert_eq!(p.delta_dot_at_window, dd);
        // with acceleration: the corrected τ meets the quadratic motion
        // better than the first-order one
        let a = 0.5;
        let q = predict_window(x_a, d, dd, a, 0.0 + 90.0, vh).unwrap();
        let miss = |tau: f64| (90.0 + vh * tau) - (x_a + d + dd * tau + 0.5 * a * tau * tau);
        let tau1 = (x_a + d - 90.0) / (vh - dd);
        assert!(
            miss(q.tau_s).abs() < 0.1 * miss(tau1).abs(),
            "{} {}",
            miss(q.tau_s),
            miss(tau1)
        );
        assert!(predict_window(x_a, d, 30.0, 0.0, xh, vh).is_none());
    }
}

//! Flight physics and autopilot: work–energy balance and its convergence,
//! glide-path and track convergence, approaches in wind, turbulence, gusts and
//! with a tether, climb-out after release, hold-down on the carriage.

use elektrail_aircraft::*;
use nalgebra::Vector3;

/// What an approach did.
#[derive(Debug)]
struct Flown {
    /// State at the first step with x ≥ 0 (the capture point).
    at_capture: AircraftState,
    max_abs_y: f64,
    /// Largest |y| over the last 100 m before the capture point.
    max_abs_y_final: f64,
    min_airspeed: f64,
    max_airspeed: f64,
    max_alpha: f64,
    max_accel: f64,
    energy_residual_j: f64,
    work_scale_j: f64,
}

/// Ground station (tether anchor) on the platform, ahead at the rail's end
/// (assumed position).
const ANCHOR: Vector3<f64> = Vector3::new(25.0, 0.0, -1.0);

fn fly(ac: &mut Aircraft, wind: &mut Wind, tether: &TetherLaw, dt: f64, x_end: f64) -> Flown {
    let anchor = ANCHOR;
    let mut f = Flown {
        at_capture: ac.state().clone(),
        max_abs_y: 0.0,
        max_abs_y_final: 0.0,
        min_airspeed: f64::INFINITY,
        max_airspeed: 0.0,
        max_alpha: f64::NEG_INFINITY,
        max_accel: 0.0,
        energy_residual_j: 0.0,
        work_scale_j: 0.0,
    };
    let mut captured = false;
    while ac.state().pos.x < x_end {
        let s = ac.state().clone();
        let w = wind.velocity_at(s.t, &s.pos);
        let ft = tether.force(&s.pos, &s.vel, &anchor, &Vector3::zeros());
        ac.step(dt, &w, &ft).unwrap();
        wind.advance(dt, s.airspeed, s.pos.z).unwrap();
        let s = ac.state();
        if s.t > 2.0 {
            // after the initial correction
            f.max_abs_y = f.max_abs_y.max(s.pos.y.abs());
            if s.pos.x > -100.0 && s.pos.x < 0.0 {
                f.max_abs_y_final = f.max_abs_y_final.max(s.pos.y.abs());
            }
        }
        f.min_airspeed = f.min_airspeed.min(s.airspeed);
        f.max_airspeed = f.max_airspeed.max(s.airspeed);
        f.max_alpha = f.max_alpha.max(s.alpha);
        f.max_accel = f.max_accel.max(s.accel.norm());
        if !captured && s.pos.x >= 0.0 {
            f.at_capture = s.clone();
            captured = true;
        }
        assert!(s.t < 400.0, "approach did not end");
    }
    let w = &ac.state().work;
    f.energy_residual_j = ac.energy_residual();
    f.work_scale_j = w.thrust_j.abs() + w.lift_j.abs() + w.drag_j.abs() + w.ext_j.abs();
    f
}

fn approach(wind_cfg: WindConfig, seed: u64, d: &InitialDispersion, dist: f64) -> (Aircraft, Wind) {
    let wind = Wind::new(wind_cfg, seed).unwrap();
    let start = Vector3::new(-dist, 0.0, 0.05 * dist);
    let w0 = wind.config().mean_velocity(start.z);
    let ac = Aircraft::on_final(
        AircraftParams::default(),
        AutopilotConfig::default(),
        dist,
        d,
        &w0,
    )
    .unwrap();
    (ac, wind)
}

fn dispersed() -> InitialDispersion {
    InitialDispersion {
        dx_m: 2.0,
        dy_m: 3.0,
        dz_m: 2.0,
        dspeed_m_s: 1.0,
        dheading_rad: 0.04,
    }
}

fn turbulent(w20: f64, from: f64) -> WindConfig {
    WindConfig {
        turbulence: Some(DrydenConfig::default()),
        ..WindConfig::steady(w20, from)
    }
}

#[test]
fn work_energy_balance_closes_and_converges_at_fourth_order() {
    let tether = TetherLaw::Constant { tension_n: 300.0 };
    let mut res = Vec::new();
    for dt in [0.04, 0.02, 0.01] {
        let (mut ac, mut wind) = approach(turbulent(8.0, 0.4), 5, &dispersed(), 500.0);
        let f = fly(&mut ac, &mut wind, &tether, dt, 0.0);
        let rel = f.energy_residual_j.abs() / f.work_scale_j;
        eprintln!(
            "dt {dt}: residual {:.3e} J of {:.3e} J",
            f.energy_residual_j, f.work_scale_j
        );
        assert!(
            rel < 1e-5 * (dt / 0.04).powi(4) * 1.5 + 1e-9,
            "dt {dt}: relative residual {rel}"
        );
        // The anchor is ahead: the tether pulls along the motion (positive work).
        assert!(ac.state().work.ext_j > 0.0);
        res.push(f.energy_residual_j.abs());
    }
    // RK4: halving dt divides the accumulated error by ~16; ask for > 6.
    assert!(
        res[0] / res[1] > 6.0 && res[1] / res[2] > 6.0,
        "residuals {res:?}"
    );
}

#[test]
fn in_still_air_lift_does_no_work() {
    let (mut ac, mut wind) = approach(WindConfig::default(), 1, &dispersed(), 400.0);
    let f = fly(&mut ac, &mut wind, &TetherLaw::Slack, 0.01, 0.0);
    let w = ac.state().work;
    assert!(
        w.lift_j.abs() < 1e-6 * f.work_scale_j,
        "lift work {}",
        w.lift_j
    );
    // Descending ~21 m at constant speed: drag + thrust work ≈ −m g Δz.
    assert!(w.drag_j < 0.0);
}

#[test]
fn glide_path_and_track_errors_decay() {
    let ap = AutopilotConfig::default();
    for d in [
        InitialDispersion {
            dz_m: 6.0,
            ..Default::default()
        },
        InitialDispersion {
            dz_m: -6.0,
            ..Default::default()
        },
        InitialDispersion {
            dy_m: 10.0,
            dheading_rad: -0.1,
            ..Default::default()
        },
    ] {
        let (mut ac, _) = approach(WindConfig::default(), 1, &d, 1000.0);
        let err = |ac: &Aircraft| {
            let s = ac.state();
            let z_ref = ap.capture_height + ap.glide_slope.tan() * (ac.aim_x() - s.pos.x);
            (s.pos.z - z_ref).abs() + s.pos.y.abs()
        };
        let e0 = err(&ac);
        // Signed error along the initial offset's direction: crossing to the other
        // side by more than 10 % of the offset would be a poorly damped response.
        let signed = |ac: &Aircraft| {
            let s = ac.state();
            let z_ref = ap.capture_height + ap.glide_slope.tan() * (ac.aim_x() - s.pos.x);
            (s.pos.z - z_ref) * d.dz_m.signum() + s.pos.y * d.dy_m.signum()
        };
        let mut envelope = Vec::new();
        let mut overshoot: f64 = 0.0;
        for _ in 0..6 {
            let mut m: f64 = 0.0;
            for _ in 0..500 {
                ac.step(0.01, &Vector3::zeros(), &Vector3::zeros()).unwrap();
                m = m.max(err(&ac));
                overshoot = overshoot.max(-signed(&ac));
            }
            envelope.push(m);
        }
        assert!(overshoot < 0.1 * e0, "{d:?}: overshoot {overshoot} of {e0}");
        // Each 5 s window's largest error is smaller than the previous one's, and
        // after 30 s the error is < 1 % of the initial offset.
        assert!(
            envelope.windows(2).all(|w| w[1] < w[0]),
            "{d:?}: {envelope:?}"
        );
        assert!(err(&ac) < 0.01 * e0, "{d:?}: {} of {e0}", err(&ac));
        assert!(ac.state().airspeed > 24.9 && ac.state().airspeed < 25.1);
    }
}

#[test]
fn trajectory_converges_as_the_step_shrinks() {
    // State after 20 s (before the flare's mode switch), from a dispersed start in
    // a crosswind: the commands are held over a step, so the error is O(dt).
    let at_20s = |dt: f64| {
        let (mut ac, _) = approach(WindConfig::steady(6.0, 0.3), 1, &dispersed(), 700.0);
        let w = WindConfig::steady(6.0, 0.3);
        for _ in 0..(20.0 / dt).round() as usize {
            let s = ac.state().clone();
            ac.step(dt, &w.mean_velocity(s.pos.z), &Vector3::zeros())
                .unwrap();
        }
        ac.state().pos
    };
    let (a, b, c, d) = (at_20s(0.04), at_20s(0.02), at_20s(0.01), at_20s(0.005));
    let (d1, d2, d3) = ((a - b).norm(), (b - c).norm(), (c - d).norm());
    eprintln!("position after 20 s: differences {d1:.2e} {d2:.2e} {d3:.2e} m");
    assert!(d3 < 0.01, "dt 10 ms vs 5 ms differ by {d3} m");
    // First order: each halving about halves the difference.
    assert!(d2 < 0.7 * d1 && d3 < 0.7 * d2, "{d1} {d2} {d3}");
}

#[test]
fn headwind_lowers_the_ground_speed_not_the_airspeed() {
    let mut vx = Vec::new();
    for w20 in [0.0, 5.0, 10.0] {
        let (mut ac, mut wind) = approach(
            WindConfig::steady(w20, 0.0),
            1,
            &InitialDispersion::default(),
            500.0,
        );
        let f = fly(&mut ac, &mut wind, &TetherLaw::Slack, 0.01, 0.0);
        let s = &f.at_capture;
        let u = wind.config().mean_speed(s.pos.z);
        // Descending through the shear (less headwind lower down) bleeds a little
        // airspeed that the speed loop recovers with a lag.
        assert!((s.airspeed - 25.0).abs() < 0.2, "airspeed {}", s.airspeed);
        // Ground speed = airspeed · cos γ_a − headwind at the aircraft's height.
        let expect = s.airspeed * s.gamma_air.cos() - u;
        assert!(
            (s.vel.x - expect).abs() < 0.05,
            "W20 {w20}: vx {} vs {expect}",
            s.vel.x
        );
        assert!(
            s.pos.z.abs() < 0.3,
            "W20 {w20}: height at capture {}",
            s.pos.z
        );
        assert!(
            (-s.vel.z - 0.3).abs() < 0.15,
            "W20 {w20}: sink {}",
            -s.vel.z
        );
        vx.push(s.vel.x);
    }
    assert!(vx[0] > vx[1] && vx[1] > vx[2], "{vx:?}");
}

#[test]
fn crosswind_is_flown_crabbed_on_the_centre_line() {
    let (mut ac, mut wind) = approach(
        WindConfig::steady(7.0, 60f64.to_radians()),
        1,
        &dispersed(),
        600.0,
    );
    let f = fly(&mut ac, &mut wind, &TetherLaw::Slack, 0.01, 0.0);
    let s = &f.at_capture;
    assert!(s.pos.y.abs() < 0.05, "cross-track error {}", s.pos.y);
    assert!(s.vel.y.abs() < 0.05, "lateral drift {}", s.vel.y);
    // Wind from the left: the nose points left (yaw > 0) by the crab angle
    // asin(U_cross / V_horizontal).
    let u_cross = wind.config().mean_speed(s.pos.z) * 60f64.to_radians().sin();
    let crab = (u_cross / (s.airspeed * s.gamma_air.cos())).asin();
    assert!((s.yaw - crab).abs() < 0.01, "yaw {} vs crab {crab}", s.yaw);
    assert!(s.roll.abs() < 0.01);
}

/// What the turbulent approaches of [`turbulence_statistics`] did, over the
/// seeds: per-seed violations of the hard bounds, and the distribution.
#[derive(Debug, Default)]
struct TurbulenceStats {
    seeds: usize,
    /// Per-seed statements that must never fail (empty when all hold).
    hard: Vec<String>,
    /// Seeds whose airspeed left the (20, 30) m/s band at any step.
    outside_band: usize,
    /// Seeds whose α reached the C_L,max angle (C_L held beyond it: no
    /// post-stall model) at any step.
    alpha_max_reached: usize,
    min_airspeed: f64,
    max_airspeed: f64,
    worst_accel: f64,
    worst_y: f64,
    worst_y_final: f64,
    /// Fraction of seeds with |y| > 2 m over the last 100 m.
    frac_y_final_over_2: f64,
    /// Fraction of seeds with |z| > 1 m at the capture point.
    frac_dz_over_1: f64,
    mean_sink: f64,
    sd_sink: f64,
    worst_dz: f64,
    sink_range: (f64, f64),
    /// 0.9-quantiles over the seeds of the largest |y| over the last 100 m
    /// [m], of |z| at the capture point [m] and of the largest |a| [m/s²].
    q90_y_final: f64,
    q90_dz: f64,
    q90_accel: f64,
}

/// The q-quantile of `v` (the smallest value with at least a fraction q of
/// the values at or below it).
fn quantile(v: &mut [f64], q: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    let i = ((q * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1;
    v[i]
}

/// Never-exceed airspeed for the turbulence statistics [m/s]. **Assumed**
/// 35 m/s = 1.4 × the 25 m/s approach airspeed: `AircraftParams` has no
/// structural or never-exceed speed (none is published for the AP3), and a
/// speed hold that lets a W20 10 m/s Dryden gust (σ_u ≈ 1.9 m/s at the
/// approach's heights) carry the aircraft 10 m/s (≈ 5 σ_u) above its
/// reference is broken.
const V_NE_ASSUMED: f64 = 35.0;

/// Largest fraction of seeds whose airspeed may leave (20, 30) m/s at some
/// step of the 700 m approach in W20 10 m/s turbulence. Measured over seeds
/// 0–399: 15 (3.75 %) with the polar draws, 8 (2.0 %) with the ziggurat's;
/// with p = 3.75 % the count's standard deviation over 400 seeds is 3.8, so
/// 6 % (24 seeds) is ≈ 3 σ above the measured rate.
const MAX_FRACTION_OUTSIDE_BAND: f64 = 0.06;

/// `n` turbulent approaches (W20 10 m/s, from 0.2 rad, σ_w scaled by
/// `sigma_scale` from the default 0.1 W20, dispersion drawn per seed) with
/// autopilot `ap`: the hard per-seed bounds and the distribution.
fn turbulence_statistics(ap: &AutopilotConfig, sigma_scale: f64, n: u64) -> TurbulenceStats {
    let p = AircraftParams::default();
    let v_stall = p.v_stall();
    let mut cfg = turbulent(10.0, 0.2);
    cfg.turbulence = Some(DrydenConfig {
        sigma_w_m_s: Some(sigma_scale * 0.1 * 10.0),
        ..DrydenConfig::default()
    });
    let mut st = TurbulenceStats {
        seeds: n as usize,
        min_airspeed: f64::INFINITY,
        sink_range: (f64::INFINITY, f64::NEG_INFINITY),
        ..TurbulenceStats::default()
    };
    let (mut sum_sink, mut sum_sink2) = (0.0, 0.0);
    let (mut n_y2, mut n_dz1) = (0usize, 0usize);
    let (mut ys, mut dzs, mut accels) = (Vec::new(), Vec::new(), Vec::new());
    for seed in 0..n {
        let d = DispersionSigma::default().draw(seed).unwrap();
        let wind = Wind::new(cfg.clone(), seed).unwrap();
        let dist = 700.0;
        let start = Vector3::new(-dist, 0.0, 0.05 * dist);
        let w0 = wind.config().mean_velocity(start.z);
        let mut wind = wind;
        let mut ac = Aircraft::on_final(p.clone(), ap.clone(), dist, &d, &w0).unwrap();
        // `fly` asserts arrival (x ≥ 0 before t = 400 s) per seed
        let f = fly(&mut ac, &mut wind, &TetherLaw::Slack, 0.01, 0.0);
        let s = &f.at_capture;
        let mut hard = |ok: bool, what: String| {
            if !ok {
                st.hard.push(format!("seed {seed}: {what}"));
            }
        };
        // Physical bounds, per seed, for any realisation: above the stall
        // speed from C_L,max (17.1 m/s), below the assumed never-exceed
        // speed, the approach stable (|y| < 10 m after the initial correction), the
        // work–energy balance closed.
        hard(
            f.min_airspeed > v_stall,
            format!(
                "airspeed {} below the stall speed {v_stall}",
                f.min_airspeed
            ),
        );
        hard(
            f.max_airspeed < V_NE_ASSUMED,
            format!("airspeed {} above {V_NE_ASSUMED} m/s", f.max_airspeed),
        );
        hard(f.max_abs_y < 10.0, format!("|y| up to {}", f.max_abs_y));
        // Gust-induced lift is bounded by C_L,max only (no load-factor limit
        // on what the air does): ½ ρ V² S C_L,max − m g at V_NE.
        let a_max = (V_NE_ASSUMED / v_stall).powi(2) * p.g - p.g;
        hard(
            f.max_accel < a_max,
            format!("accel {} above the C_L,max bound {a_max}", f.max_accel),
        );
        hard(
            f.energy_residual_j.abs() < 1e-6 * f.work_scale_j,
            format!("energy residual {} J", f.energy_residual_j),
        );
        st.alpha_max_reached += (f.max_alpha >= p.alpha_max()) as usize;
        let outside = !(f.min_airspeed > 20.0 && f.max_airspeed < 30.0);
        st.outside_band += outside as usize;
        st.min_airspeed = st.min_airspeed.min(f.min_airspeed);
        st.max_airspeed = st.max_airspeed.max(f.max_airspeed);
        st.worst_accel = st.worst_accel.max(f.max_accel);
        st.worst_y = st.worst_y.max(f.max_abs_y);
        st.worst_y_final = st.worst_y_final.max(f.max_abs_y_final);
        n_y2 += (f.max_abs_y_final > 2.0) as usize;
        n_dz1 += (s.pos.z.abs() > 1.0) as usize;
        st.worst_dz = st.worst_dz.max(s.pos.z.abs());
        ys.push(f.max_abs_y_final);
        dzs.push(s.pos.z.abs());
        accels.push(f.max_accel);
        let sink = -s.vel.z;
        st.sink_range = (st.sink_range.0.min(sink), st.sink_range.1.max(sink));
        sum_sink += sink;
        sum_sink2 += sink * sink;
    }
    let nf = n as f64;
    st.mean_sink = sum_sink / nf;
    st.sd_sink = (sum_sink2 / nf - st.mean_sink * st.mean_sink)
        .max(0.0)
        .sqrt();
    st.frac_y_final_over_2 = n_y2 as f64 / nf;
    st.frac_dz_over_1 = n_dz1 as f64 / nf;
    st.q90_y_final = quantile(&mut ys, 0.9);
    st.q90_dz = quantile(&mut dzs, 0.9);
    st.q90_accel = quantile(&mut accels, 0.9);
    st
}

/// The statements of the turbulent-approach test on `st` (empty: all hold).
/// Per seed only physical bounds (`hard`); the rest is a statement about
/// the distribution over the seeds, so another realisation of the same
/// turbulence (a different normal sampler, more seeds) passes and a broken
/// autopilot or a stronger turbulence does not.
fn turbulence_failures(st: &TurbulenceStats) -> Vec<String> {
    let mut v = st.hard.clone();
    let frac = st.outside_band as f64 / st.seeds as f64;
    if frac > MAX_FRACTION_OUTSIDE_BAND {
        v.push(format!(
            "{} of {} seeds ({frac:.3}) leave (20, 30) m/s (bound {MAX_FRACTION_OUTSIDE_BAND})",
            st.outside_band, st.seeds
        ));
    }
    // A gust may carry α to the C_L,max angle (0.130 rad) for an instant
    // (the model holds C_L there); in at most 1 % of the seeds (measured
    // over seeds 0–399: 0 with the polar draws, 1 with the ziggurat's, at
    // 0.144 rad).
    let frac_alpha = st.alpha_max_reached as f64 / st.seeds as f64;
    if frac_alpha > 0.01 {
        v.push(format!(
            "α reached α_max in {} of {} seeds",
            st.alpha_max_reached, st.seeds
        ));
    }
    // The track is recovered before capture: |y| over the last 100 m above
    // 2 m in at most 2 % of the seeds; the height at capture off by more than
    // 1 m in at most 2 %.
    if st.frac_y_final_over_2 > 0.02 {
        v.push(format!(
            "|y| > 2 m in the last 100 m: fraction {}",
            st.frac_y_final_over_2
        ));
    }
    if st.frac_dz_over_1 > 0.02 {
        v.push(format!(
            "|z| > 1 m at capture: fraction {}",
            st.frac_dz_over_1
        ));
    }
    // Distribution of the tracking errors and loads (review 6 F2): the
    // 0.9-quantiles over the seeds at ≈ 1.5 × measured (seeds 0–399, polar
    // normals: |y| over the last 100 m 0.316 m, |z| at capture 0.349 m,
    // peak |a| 7.53 m/s², worst single seed 10.47 m/s²; 100 seeds: 0.291 m,
    // 0.380 m, 7.56 m/s²; ziggurat normals, 400 seeds: 0.333 m, 0.318 m,
    // 7.64 m/s²), so another realisation passes and a lateral loop
    // that has lost its damping or half its course gain does not.
    if st.q90_y_final > 0.47 {
        v.push(format!(
            "0.9-quantile of |y| over the last 100 m {} m (bound 0.47 m)",
            st.q90_y_final
        ));
    }
    if st.q90_dz > 0.52 {
        v.push(format!(
            "0.9-quantile of |z| at capture {} m (bound 0.52 m)",
            st.q90_dz
        ));
    }
    if st.q90_accel > 11.3 {
        v.push(format!(
            "0.9-quantile of the peak acceleration {} m/s² (bound 11.3 m/s²)",
            st.q90_accel
        ));
    }
    // σ_w = 1 m/s with L_w ≈ 10 m near the sea moves the aircraft vertically
    // by several tenths of a m/s at capture (it may even be climbing): the
    // capture criteria, not the autopilot, have to judge that. The mean stays
    // on the 0.3 m/s target, its spread below 0.5 m/s.
    if (st.mean_sink - 0.3).abs() > 0.1 {
        v.push(format!("mean sink rate {}", st.mean_sink));
    }
    if st.sd_sink > 0.5 {
        v.push(format!("sink rate spread {}", st.sd_sink));
    }
    v
}

/// Approaches from 700 m in W20 10 m/s Dryden turbulence over 400 seeds
/// (statements: [`turbulence_failures`]); then the same statements must
/// fail for a broken speed hold (k_V 0.5 → 0.02 1/s), for doubled
/// turbulence (σ_w 1 → 2 m/s) and for a halved course gain (k_χ 1 → 0.5
/// 1/s: 0.9-quantile of |y| over the last 100 m 0.62 m (polar), 0.65 m
/// (ziggurat) against the bound
/// 0.47 m), 100 seeds each. Not caught (review 6 F2, measured over seeds
/// 0–399 with the polar normals, 0.9-quantiles of |y| last 100 m / |z| at
/// capture / peak |a|): default 0.316 m / 0.349 m / 7.53 m/s²; k_y halved
/// 0.381 / 0.352 / 7.53 (|y| +20 %); k_vz halved 0.314 / 0.465 / 7.22 (|z|
/// +33 %); k_h halved 0.316 / 0.346 / 7.48 (no statistic moves). Bounds at
/// ≈ 1.5 × measured, which another realisation of the turbulence must pass,
/// cannot see a 20–33 % change; k_h's effect (the slow glide-path loop)
/// is below the turbulence's at every quantity measured here.
#[test]
fn approaches_in_turbulence_stay_stable_and_reach_the_capture_point() {
    let ap = AutopilotConfig::default();
    let st = turbulence_statistics(&ap, 1.0, 400);
    eprintln!("W20 10 m/s turbulence, 400 seeds: {st:?}");
    let failures = turbulence_failures(&st);
    assert!(failures.is_empty(), "{failures:#?}");
    let broken = AutopilotConfig {
        k_v: 0.02,
        ..ap.clone()
    };
    let slow_turn = AutopilotConfig {
        k_chi: ap.k_chi / 2.0,
        ..ap.clone()
    };
    for (name, ap, scale) in [
        ("k_V 0.02", &broken, 1.0),
        ("σ_w doubled", &ap, 2.0),
        ("k_χ halved", &slow_turn, 1.0),
    ] {
        let st = turbulence_statistics(ap, scale, 100);
        let f = turbulence_failures(&st);
        eprintln!("{name}: {} statements fail: {f:?}", f.len());
        assert!(
            !f.is_empty(),
            "{name} passes the turbulence statements: {st:?}"
        );
    }
}

#[test]
fn a_downdraft_gust_is_ridden_out() {
    let gust = OneMinusCosineGust {
        amplitude_m_s: 3.0,
        ramp_s: 1.0,
        start_s: 10.0,
        direction: Vector3::new(0.0, 0.0, -1.0),
    };
    let cfg = WindConfig {
        gust: Some(gust),
        ..WindConfig::default()
    };
    let (mut ac, mut wind) = approach(cfg, 1, &InitialDispersion::default(), 600.0);
    let ap = ac.autopilot().clone();
    let mut max_dev: f64 = 0.0;
    while ac.state().t < 20.0 {
        let s = ac.state().clone();
        ac.step(0.01, &wind.velocity_at(s.t, &s.pos), &Vector3::zeros())
            .unwrap();
        wind.advance(0.01, s.airspeed, s.pos.z).unwrap();
        let s = ac.state();
        let z_ref = ap.capture_height + ap.glide_slope.tan() * (ac.aim_x() - s.pos.x);
        max_dev = max_dev.max((s.pos.z - z_ref).abs());
        if (10.8..11.2).contains(&s.t) {
            assert!(s.alpha < ac.params().alpha_max(), "α {}", s.alpha);
        }
    }
    let s = ac.state();
    let z_ref = ap.capture_height + ap.glide_slope.tan() * (ac.aim_x() - s.pos.x);
    eprintln!("3 m/s downdraft: largest glide-path deviation {max_dev:.3} m");
    assert!(
        max_dev > 0.05,
        "the gust must push the aircraft off the path"
    );
    assert!(
        max_dev < 2.0 && (s.pos.z - z_ref).abs() < 0.05,
        "deviation {max_dev}, end {}",
        s.pos.z - z_ref
    );
}

#[test]
fn a_tether_pull_is_compensated_by_thrust_until_braking_runs_out() {
    let run = |tension_n: f64| {
        let (mut ac, mut w) = approach(
            WindConfig::default(),
            1,
            &InitialDispersion::default(),
            500.0,
        );
        let law = if tension_n > 0.0 {
            TetherLaw::Constant { tension_n }
        } else {
            TetherLaw::Slack
        };
        fly(&mut ac, &mut w, &law, 0.01, 0.0)
    };
    let s0 = run(0.0).at_capture;
    // The anchor is ahead of and below the aircraft: the pull acts forward and
    // down; the autopilot brakes (thrust < 0) and lifts more, and still meets the
    // capture point at the reference airspeed.
    let s1 = run(250.0).at_capture;
    eprintln!(
        "250 N tether: thrust {:.1} vs {:.1} N, z {:.3} vs {:.3} m, sink {:.3} vs {:.3} m/s",
        s1.thrust, s0.thrust, s1.pos.z, s0.pos.z, -s1.vel.z, -s0.vel.z
    );
    assert!(
        s1.thrust < s0.thrust - 200.0,
        "thrust {} vs {}",
        s1.thrust,
        s0.thrust
    );
    assert!((s1.pos.z - s0.pos.z).abs() < 0.1 && (s1.airspeed - s0.airspeed).abs() < 0.2);
    assert!((s1.vel.z - s0.vel.z).abs() < 0.1);
    // 400 N exceeds what the propeller can brake (thrust_min = −300 N at a 3°
    // glide with L/D ≈ 19): the thrust saturates and the aircraft speeds up.
    let s2 = run(400.0).at_capture;
    let p = AircraftParams::default();
    assert!(s2.thrust < p.thrust_min + 1.0, "thrust {}", s2.thrust);
    assert!(
        s2.airspeed > s0.airspeed + 0.5,
        "airspeed {} vs {}",
        s2.airspeed,
        s0.airspeed
    );
}

#[test]
fn climb_out_after_release_from_the_carriage() {
    let p = AircraftParams::default();
    // Released at 25 m/s ground speed into a 5 m/s headwind (30 m/s airspeed), α 2°.
    let wind = Vector3::new(-5.0, 0.0, 0.0);
    let mut s = AircraftState::at(
        0.0,
        Vector3::new(20.0, 0.0, 0.5),
        Vector3::new(25.0, 0.0, 0.0),
    );
    s.alpha = 2f64.to_radians();
    s.thrust = p.thrust_max;
    let mut ac = Aircraft::from_release(p.clone(), AutopilotConfig::default(), s, &wind).unwrap();
    assert_eq!(ac.mode(), FlightMode::ClimbOut);
    let mut z_prev = ac.state().pos.z;
    for k in 0..1000 {
        ac.step(0.01, &wind, &Vector3::zeros()).unwrap();
        let s = ac.state();
        if k > 50 {
            assert!(
                s.pos.z > z_prev - 1e-9,
                "sinks after release at t = {}",
                s.t
            );
        }
        assert!(s.airspeed > 1.1 * p.v_stall() && s.alpha < p.alpha_max());
        z_prev = s.pos.z;
    }
    let s = ac.state();
    assert!(
        (s.vel.z - 3.0).abs() < 0.1 && (s.airspeed - 25.0).abs() < 0.3,
        "vz {} V {}",
        s.vel.z,
        s.airspeed
    );
}

#[test]
fn hold_down_on_the_carriage_grows_with_airspeed() {
    let p = AircraftParams::default();
    let alpha_mount = 3f64.to_radians();
    let hold = |v_air: f64| {
        AeroForces::at(
            &p,
            &Vector3::new(v_air, 0.0, 0.0),
            &Vector3::zeros(),
            alpha_mount,
            0.0,
        )
        .hold_down_n(&p)
    };
    let (h20, h25, h33) = (hold(20.0), hold(25.0), hold(33.0));
    assert!(h20 < h25 && h25 < h33);
    // At 25 m/s airspeed, α = 3°: C_L = 0.818 → lift 1.45 W, hold-down ≈ 0.45 W.
    let c_l = p.c_l0 + p.c_l_alpha * alpha_mount;
    let expect = 0.5 * p.rho * 625.0 * p.s_ref * c_l - p.weight();
    assert!((h25 - expect).abs() < 1e-9, "{h25} vs {expect}");
    // No airspeed, no lift: the interface carries the weight.
    assert!((hold(0.0) + p.weight()).abs() < 1e-9);
}

#[test]
fn a_low_start_levels_towards_the_capture_point_without_diving() {
    // Starting 110 m out only ~1.5 m above the capture height (well below the
    // glide path): the flare plan is the straight line, never steeper than s_cap.
    let ap = AutopilotConfig::default();
    let d = InitialDispersion {
        dz_m: -2.5,
        ..Default::default()
    };
    let (mut ac, mut wind) = approach(WindConfig::default(), 1, &d, 110.0);
    assert!(ac.state().pos.z < ap.flare_height);
    let mut max_sink: f64 = 0.0;
    while ac.state().pos.x < 0.0 {
        let s = ac.state().clone();
        ac.step(0.01, &wind.velocity_at(s.t, &s.pos), &Vector3::zeros())
            .unwrap();
        wind.advance(0.01, s.airspeed, s.pos.z).unwrap();
        if ac.state().t > 1.5 {
            max_sink = max_sink.max(-ac.state().vel.z);
        }
    }
    let s = ac.state();
    eprintln!(
        "low start: z at capture {:.3} m, sink {:.3} m/s, largest sink {max_sink:.3} m/s",
        s.pos.z, -s.vel.z
    );
    assert_eq!(ac.mode(), FlightMode::Flare);
    assert!(
        max_sink < ap.sink_rate_at_capture + 0.15,
        "sink up to {max_sink}"
    );
    assert!(s.pos.z.abs() < 0.3, "height at capture {}", s.pos.z);
}

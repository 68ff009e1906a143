//! Whole offshore landings: the issue-13 item-10 checks.
#![allow(clippy::field_reassign_with_default)]

use elektrail_offshore::{land, land_with_trace, LandingInputs, OffshoreError, Outcome};
use wave_motion::{PlatformMotionConfig, PlatformPreset};

fn sea(hs: f64, tp: f64, p: PlatformPreset) -> PlatformMotionConfig {
    let mut c = PlatformMotionConfig::preset(hs, tp, p, 0).unwrap();
    c.rail.x_m = 0.0;
    c.rail.z_m = 5.0;
    c
}

#[test]
fn calm_ideal_landing_succeeds() {
    let r = land(&LandingInputs::calm_ideal(), 1).unwrap();
    assert_eq!(r.result, Outcome::Success, "{:?}", r.first_failed);
    assert!(r.capture_time_s.is_some() && !r.wave_off);
    assert!(r.stop_x_m < r.rail_length_m);
}

#[test]
fn same_seed_gives_bit_identical_records() {
    let mut inp = LandingInputs::default();
    inp.sea = Some(sea(2.0, 8.0, PlatformPreset::Barge));
    inp.wind = elektrail_aircraft::WindConfig::steady(6.0, 0.2);
    let a = land(&inp, 42).unwrap();
    let b = land(&inp, 42).unwrap();
    assert_eq!(
        serde_json::to_string(&a).unwrap(),
        serde_json::to_string(&b).unwrap()
    );
    let (c, trace) = land_with_trace(&inp, 42).unwrap();
    assert_eq!(
        serde_json::to_string(&a).unwrap(),
        serde_json::to_string(&c).unwrap(),
        "the trace does not change the computation"
    );
    assert!(trace.len() > 100);
    let d = land(&inp, 43).unwrap();
    assert_ne!(a.seeds, d.seeds);
}

fn field_of(e: OffshoreError) -> String {
    e.to_string()
}

#[test]
fn bad_input_is_named() {
    let mut i = LandingInputs::default();
    i.params.t_sync = 0.0;
    assert!(field_of(land(&i, 1).unwrap_err()).contains("t_sync"));
    let mut i = LandingInputs::default();
    i.tolerances.dz_m = 0.0;
    assert!(field_of(land(&i, 1).unwrap_err()).contains("tolerances.dz_m"));
    let mut i = LandingInputs::default();
    i.t_sea_start_s = f64::NAN;
    assert!(field_of(land(&i, 1).unwrap_err()).contains("t_sea_start_s"));
    let mut i = LandingInputs::default();
    i.approach.distance_m = f64::NAN;
    assert!(field_of(land(&i, 1).unwrap_err()).contains("approach.distance_m"));
    // negative Hs and unknown platforms are refused where they are built
    assert!(PlatformMotionConfig::preset(-1.0, 8.0, PlatformPreset::Barge, 0).is_err());
    assert!("raft".parse::<PlatformPreset>().is_err());
}

/// Calm sea, no wind, no turbulence: the fixed-ground `Run` of `elektrail
/// run` (rtol 1e-10, 1 ms coupling, the paper's window) stops at the same
/// place within 1 mm when it cruises at the speed the coupled carriage has
/// after capture (the capture conserves momentum: carriage at v_sync, the
/// aircraft at its own ground speed, which the flare raises by a few mm/s
/// as the flight path shallows, so v_sync itself differs by that much).
#[test]
fn calm_landing_is_the_fixed_ground_run() {
    use elektrail_model::run::{default_x_br_i, Inputs, Operation, Run, RunConfig};
    let (r, trace) = land_with_trace(&LandingInputs::calm_ideal(), 3).unwrap();
    assert_eq!(r.result, Outcome::Success);
    // the autopilot holds 25 m/s airspeed to within 0.1 m/s
    assert!((r.v_sync_m_s - 25.0).abs() < 0.1, "{}", r.v_sync_m_s);
    let tc = r.capture_time_s.unwrap();
    let v_after = trace
        .iter()
        .find(|x| (x.t_s - tc).abs() < 1e-9)
        .unwrap()
        .carriage_v_m_s;
    // it is the momentum mean of v_sync and the aircraft's speed
    assert!((v_after - r.v_sync_m_s).abs() < 0.02, "{v_after}");
    let mut p = elektrail_model::Parameters::default();
    // the rail of the paper's parameters (x_br,i depends on v_sync)
    let x_br_i = default_x_br_i(&p).unwrap();
    p.v_sync = v_after;
    let cfg = RunConfig {
        x_br_i,
        ..RunConfig::new(p, Operation::Landing).unwrap()
    };
    let mut run = Run::new(cfg).unwrap();
    let mut k = 0;
    while !run.is_finished() {
        k += 1;
        run.advance(k as f64 * 1e-3, &Inputs::default()).unwrap();
    }
    assert!(
        (run.y[0] - r.stop_x_m).abs() < 1e-3,
        "stop {} vs fixed-ground run {}",
        r.stop_x_m,
        run.y[0]
    );
}

fn barge(hs: f64) -> PlatformMotionConfig {
    // fixed γ = 3.3 so the deck motion scales exactly with Hs for a given seed
    let mut c = sea(hs, 8.0, PlatformPreset::Barge);
    c.sea.spectrum =
        wave_motion::Spectrum::Jonswap(wave_motion::Jonswap::with_gamma(hs, 8.0, 3.3).unwrap());
    c
}

fn successes(inp: &LandingInputs, seeds: std::ops::Range<u64>) -> usize {
    seeds
        .filter(|&s| land(inp, s).unwrap().result == Outcome::Success)
        .count()
}

/// Over 50 fixed seeds: success never rises with Hs (barge, 0.5 → 4 m),
/// nearly all succeed at 0.5 m, and the severe sea makes some fail.
#[test]
fn success_never_rises_with_hs_and_the_model_can_say_no() {
    let mut counts = Vec::new();
    for hs in [0.5, 1.0, 2.0, 3.0, 4.0] {
        let inp = LandingInputs {
            sea: Some(barge(hs)),
            ..LandingInputs::default()
        };
        counts.push((hs, successes(&inp, 0..50)));
    }
    println!("successes of 50 by Hs [m]: {counts:?}");
    for w in counts.windows(2) {
        assert!(w[1].1 <= w[0].1, "success rose with Hs: {counts:?}");
    }
    assert!(counts[0].1 >= 45, "Hs 0.5 m: {counts:?}");
    assert!(counts[4].1 < 50, "Hs 4 m: nothing failed: {counts:?}");
}

/// Over 50 fixed seeds in a moderate sea: success never falls as the capture
/// tolerances widen.
#[test]
fn success_never_falls_as_tolerances_widen() {
    let mut counts = Vec::new();
    for f in [0.5, 1.0, 2.0] {
        let mut inp = LandingInputs {
            sea: Some(barge(2.0)),
            ..LandingInputs::default()
        };
        inp.tolerances = inp.tolerances.scaled(f);
        counts.push((f, successes(&inp, 100..150)));
    }
    println!("successes of 50 by tolerance factor at Hs 2 m: {counts:?}");
    for w in counts.windows(2) {
        assert!(
            w[1].1 >= w[0].1,
            "success fell as tolerances widened: {counts:?}"
        );
    }
    assert!(
        counts[0].1 < counts[2].1,
        "tolerances had no effect: {counts:?}"
    );
}

/// The record's sink rate (and dz) are those recomputed from the time series
/// at the capture instant.
#[test]
fn record_matches_the_time_series() {
    let inp = LandingInputs {
        sea: Some(barge(1.5)),
        ..LandingInputs::default()
    };
    let (r, trace) = land_with_trace(&inp, 11).unwrap();
    let tc = r.capture_time_s.expect("captured");
    let row = trace
        .iter()
        .find(|x| (x.t_s - tc).abs() < 1e-9)
        .expect("a row at the capture instant");
    let cap = r.at_capture.unwrap();
    let sink = -(row.uav_vz_m_s - row.interface_vz_m_s);
    assert!(
        (sink - cap.sink_rate_m_s).abs() < 1e-12,
        "{sink} vs {}",
        cap.sink_rate_m_s
    );
    let dz = row.uav_z_m - inp.approach.autopilot.capture_height - row.interface_z_m;
    assert!((dz - cap.dz_m).abs() < 1e-12);
    assert!((row.uav_x_m - row.interface_x_m - cap.dx_m).abs() < 1e-12);
    // the window: every criterion held for at most t_sync, at least one step
    assert!(r.window_s > 0.0 && r.window_s <= inp.params.t_sync + 1e-9);
}

/// The recorded sink rate agrees with the finite difference of the recorded
/// *positions* (aircraft and interface, actuator included) over the step
/// ending at capture, over several seeds and seas: catches a wrong interface
/// velocity (actuator rate sign, a missing lever-arm term, a misaligned
/// time). The backward difference over one 5 ms window step is exact for the
/// piecewise-linear actuator and has an error ½ h |a| for the aircraft and
/// the deck (a few mm/s). (dvx is not checked over the capture step: it
/// usually straddles the stroke's end, where the carriage decelerates from
/// ~50 m/s², so a one-step difference of dx is not the end-point dvx; see
/// the next test.)
#[test]
fn sink_rate_matches_finite_differences_of_positions() {
    let mut checked = 0;
    for (hs, seed) in [(1.5, 11), (2.0, 3), (2.0, 7), (3.0, 5)] {
        let inp = LandingInputs {
            sea: Some(barge(hs)),
            ..LandingInputs::default()
        };
        let (r, trace) = land_with_trace(&inp, seed).unwrap();
        let Some(tc) = r.capture_time_s else { continue };
        let k = trace
            .iter()
            .position(|x| (x.t_s - tc).abs() < 1e-9)
            .expect("a row at the capture instant");
        let (a, b) = (&trace[k - 1], &trace[k]);
        let h = b.t_s - a.t_s;
        assert!(h > 0.0 && h <= inp.coupling.dt_window_s + 1e-12, "{h}");
        let fd_uav = (b.uav_z_m - a.uav_z_m) / h;
        let fd_if = (b.interface_z_m - a.interface_z_m) / h;
        let sink_fd = -(fd_uav - fd_if);
        let cap = r.at_capture.unwrap();
        assert!(
            (sink_fd - cap.sink_rate_m_s).abs() < 0.02,
            "Hs {hs} seed {seed}: sink from positions {sink_fd} vs record {}",
            cap.sink_rate_m_s
        );
        checked += 1;
    }
    assert!(checked >= 3, "{checked} captures checked");
}

/// The recorded along-track relative speed dvx against the positions: the
/// second-order backward difference (3 x_k − 4 x_{k−1} + x_{k−2})/(2h) of
/// uav_x_m − interface_x_m over the two 5 ms window steps before the capture
/// row (exact for a quadratic relative motion; the tracker's force is held
/// over a step, so the error is of order h² |jerk|). Only captures at least
/// two steps into the window: the window's first step starts at the stroke's
/// end, where the carriage's acceleration jumps (see above).
#[test]
fn dvx_matches_finite_differences_of_positions() {
    let mut checked = 0;
    let cases = [1.0, 2.0, 3.0]
        .into_iter()
        .flat_map(|hs| (0..40u64).map(move |seed| (hs, seed)));
    for (hs, seed) in cases {
        let inp = LandingInputs {
            sea: Some(barge(hs)),
            ..LandingInputs::default()
        };
        let (r, trace) = land_with_trace(&inp, seed).unwrap();
        let (Some(tc), Some(tw)) = (r.capture_time_s, r.window_start_s) else {
            continue;
        };
        let k = trace
            .iter()
            .position(|x| (x.t_s - tc).abs() < 1e-9)
            .expect("a row at the capture instant");
        let (a, b, c) = (&trace[k - 2], &trace[k - 1], &trace[k]);
        if a.t_s < tw + 1e-9 {
            continue; // the stencil would reach back to the stroke
        }
        let h = c.t_s - b.t_s;
        assert!((b.t_s - a.t_s - h).abs() < 1e-9 && h <= inp.coupling.dt_window_s + 1e-12);
        let d = |x: &elektrail_offshore::TraceRow| x.uav_x_m - x.interface_x_m;
        let dvx_fd = (3.0 * d(c) - 4.0 * d(b) + d(a)) / (2.0 * h);
        let cap = r.at_capture.unwrap();
        println!(
            "Hs {hs} seed {seed}: dvx from positions {dvx_fd:.5} vs record {:.5} m/s",
            cap.dvx_m_s
        );
        assert!(
            (dvx_fd - cap.dvx_m_s).abs() < 0.01,
            "Hs {hs} seed {seed}: dvx from positions {dvx_fd} vs record {}",
            cap.dvx_m_s
        );
        checked += 1;
    }
    assert!(checked >= 3, "{checked} captures checked");
}

/// A headwind lowers the ground speed the carriage must match, so the
/// stroke's cord work falls; each stroke closes its work–energy balance.
#[test]
fn headwind_lowers_the_blls_work() {
    let calm = land(&LandingInputs::calm_ideal(), 1).unwrap();
    let mut windy = LandingInputs::calm_ideal();
    windy.wind = elektrail_aircraft::WindConfig::steady(8.0, 0.0);
    let w = land(&windy, 1).unwrap();
    assert_eq!(w.result, Outcome::Success, "{:?}", w.first_failed);
    assert!(
        w.v_sync_m_s < calm.v_sync_m_s - 5.0,
        "{} vs {}",
        w.v_sync_m_s,
        calm.v_sync_m_s
    );
    assert!(w.blls_acc_work_j < calm.blls_acc_work_j - 20e3);
    for r in [&calm, &w] {
        let rel =
            (r.stroke_work_total_j - r.stroke_kinetic_energy_j).abs() / r.stroke_kinetic_energy_j;
        assert!(rel < 1e-4, "work–energy residual {rel}");
    }
    // and the deceleration cords take less too
    assert!(w.blls_dec_work_j > calm.blls_dec_work_j);
}

/// No capture inside the window (tolerances too tight): a wave-off; the
/// empty carriage still stops on the rail within 10 g.
#[test]
fn wave_off_stops_the_empty_carriage() {
    let mut inp = LandingInputs {
        sea: Some(barge(1.0)),
        ..LandingInputs::default()
    };
    inp.tolerances = inp.tolerances.scaled(0.01);
    let r = land(&inp, 5).unwrap();
    assert_eq!(r.result, Outcome::Failed);
    assert!(r.wave_off && r.capture_time_s.is_none() && r.at_capture.is_none());
    let ff = r.first_failed.clone().unwrap();
    assert!(r.margins[&ff] < 0.0, "{ff}: {:?}", r.margins);
    assert!(r.peak_carriage_accel_m_s2 < 98.1 && r.peak_uav_accel_m_s2 == 0.0);
    assert!(r.stop_x_m < r.rail_length_m && r.margins["stop_x_m"] > 0.0);
    // the climb-away clearance: at most the height at the window's end (the
    // aircraft climbs, the interface does not rise), and the climb clears
    let (r, trace) = land_with_trace(&inp, 5).unwrap();
    let c = r.wave_off_clearance_m.expect("a wave-off has a clearance");
    let end = trace
        .iter()
        .find(|x| x.t_s >= r.window_start_s.unwrap() + inp.params.t_sync - 1e-9)
        .unwrap();
    println!(
        "wave-off clearance {c:.3} m, dz at the window's end {:.3} m",
        end.dz_m
    );
    assert!(c.is_finite() && c <= end.dz_m + 1e-9, "{c} vs {}", end.dz_m);
    assert!(c > -0.5, "the climb-away clears the carriage: {c}");
    let captured = land(&LandingInputs::calm_ideal(), 1).unwrap();
    assert!(captured.wave_off_clearance_m.is_none());
}

/// Convergence of the coupling, over 100 seeds at Hs 2 and 4 m on the barge:
/// the default (carriage every 50 ms with the deck and wind at mid-interval,
/// 5 ms in the window, rtol 1e-4, deck nodes every 0.2 s) against (a) a fine
/// coupling (0.5 ms window, 2 ms carriage, rtol 1e-10, deck synthesised at
/// every evaluation) with the same aircraft steps and (b) the full reference
/// (aircraft steps 2 ms too: the autopilot samples 10–20× faster, so the
/// trajectory itself changes). Compared as a campaign sees them: per-seed
/// results (flips ≤ 3 of 100), and over the seeds captured by both: per seed
/// |Δ stop| < 2 cm where (a) captures at the same instant (the criteria hold
/// first at the same grid point); the 0.9-quantile of |Δ stop| below 1 cm
/// (a) and 8 cm (b), its median below 3 mm (a) and 25 mm (b); the mean *absolute* margin difference of every
/// criterion below 0.1 (a) and 0.12 (b). Where the capture instant moved,
/// a criterion that holds one window step earlier or later changes the
/// relative speed at the capture and so the stop, by an amount that depends
/// on the realisation (the ziggurat normals moved one seed's capture by
/// 23.5 ms and its stop by 4.2 cm at Hs 2 m): there only a loose per-seed
/// cap, |Δ stop| < 5 cm (a) and 20 cm (b), so that an error confined to a
/// few seeds (a rare branch: a replan, a wave-off, one deck phase), which
/// the quantiles cannot see, still fails when it is gross.
///
/// Measured (polar draws / ziggurat draws), Hs 2 / Hs 4: flips (a) 0 / 1
/// and 0 / 0, (b) 0 / 1 and 0 / 1; same-instant max |Δ stop| (a) 9.7 / 1.8
/// mm and 1.5 / 2.2 mm; 0.9-quantile (a) 2.2 / 4.8 mm and 4.3 / 6.6 mm, (b)
/// 36.5 / 63.3 mm and 36.5 / 51.1 mm; max |Δ stop| (a) 9.7 / 11.7 mm and
/// 42.2 / 24.1 mm, (b) 73.9 / 113.9 mm and 67.4 / 100.5 mm; median (a) 0.7 /
/// 1.5 mm and 0.7 / 1.3 mm, (b) 13.4 / 15.6 mm and 16.3 / 15.5 mm. A carriage
/// fed the deck and wind 2 spans before its step instead of at its midpoint
/// (a deliberately broken hold) gives (a) medians 4.2 / 8.0 mm and
/// 0.9-quantiles 9.7 / 18.6 mm, and fails.
///
/// The bounds were measured on the parametric barge, which this test keeps
/// (`BargeParametric`).
#[test]
fn coarse_coupling_converges_to_the_fine_reference() {
    use elektrail_offshore::Coupling;
    const N: u64 = 100;
    const Q: f64 = 0.9;
    for hs in [2.0, 4.0] {
        let mut sea = barge(hs);
        sea.response = PlatformPreset::BargeParametric.response();
        let coarse = LandingInputs {
            sea: Some(sea),
            ..LandingInputs::default()
        };
        let d = coarse.coupling;
        let fine_coupling = Coupling {
            dt_approach_s: d.dt_approach_s,
            dt_s: d.dt_s,
            ..Coupling::reference()
        };
        let seeds = 0..N;
        let a: Vec<_> = seeds.clone().map(|s| land(&coarse, s).unwrap()).collect();
        for (name, c, same_aircraft, max_flips, stop_tol, cap, q_tol, median_tol, m_tol) in [
            (
                "fine coupling",
                fine_coupling,
                true,
                3,
                0.02,
                0.05,
                0.01,
                0.003,
                0.1,
            ),
            (
                "full reference",
                Coupling::reference(),
                false,
                3,
                0.08,
                0.20,
                0.08,
                0.025,
                0.12,
            ),
        ] {
            let fine = LandingInputs {
                coupling: c,
                ..coarse.clone()
            };
            let b: Vec<_> = seeds.clone().map(|s| land(&fine, s).unwrap()).collect();
            let flips = a
                .iter()
                .zip(&b)
                .filter(|(x, y)| x.result != y.result)
                .count();
            assert!(
                flips <= max_flips,
                "Hs {hs} {name}: {flips}/{N} results differ"
            );
            let both: Vec<_> = a
                .iter()
                .zip(&b)
                .filter(|(x, y)| x.capture_time_s.is_some() && y.capture_time_s.is_some())
                .collect();
            assert!(
                both.len() as u64 >= N / 2,
                "Hs {hs}: {} captured by both",
                both.len()
            );
            let n = both.len() as f64;
            // Per seed only where both capture at the same instant (|Δt|
            // below half the default's window step): the stop within
            // `stop_tol`. Where the capture instant moved (a criterion held
            // a window step earlier or later: the relative speed at the
            // capture, and so the stop, changes by what the aircraft and
            // the carriage did in that step) over the seeds: the
            // `Q`-quantile of |Δ stop| below `stop_tol`. Holds for any
            // realisation of the noise and turbulence; a wrong coupling
            // (a stale deck, a wrong window step) moves all of them.
            let mut ds_all = Vec::new();
            let (mut d_same, mut n_same) = (0.0f64, 0);
            for (x, y) in &both {
                let dt = (x.capture_time_s.unwrap() - y.capture_time_s.unwrap()).abs();
                let ds = (x.stop_x_m - y.stop_x_m).abs();
                ds_all.push(ds);
                assert!(
                    ds < cap,
                    "Hs {hs} {name} seed {}: |Δ stop| {ds} m (capture {} vs {} s) beyond the per-seed cap {cap} m",
                    x.seed,
                    x.capture_time_s.unwrap(),
                    y.capture_time_s.unwrap()
                );
                if same_aircraft && dt < 1e-6 {
                    n_same += 1;
                    d_same = d_same.max(ds);
                    assert!(
                        ds < stop_tol,
                        "Hs {hs} {name} seed {}: |Δ stop| {ds} m at the same capture instant",
                        x.seed
                    );
                }
            }
            ds_all.sort_by(f64::total_cmp);
            let q = ds_all[((Q * n) as usize).min(ds_all.len() - 1)];
            println!(
                "Hs {hs} {name}: {flips}/{N} flips; {} captured by both, {n_same} at the same instant (max |Δ stop| {d_same:.4} m); |Δ stop| quantile {Q}: {q:.4} m, median {:.4} m, max {:.4} m",
                both.len(),
                ds_all[ds_all.len() / 2],
                ds_all[ds_all.len() - 1]
            );
            let median = ds_all[ds_all.len() / 2];
            assert!(q < q_tol, "Hs {hs} {name}: |Δ stop| quantile {Q} {q} m");
            assert!(
                median < median_tol,
                "Hs {hs} {name}: median |Δ stop| {median} m"
            );
            for k in a[0].margins.keys() {
                let dm = both
                    .iter()
                    .map(|(x, y)| (x.margins[k] - y.margins[k]).abs())
                    .sum::<f64>()
                    / n;
                assert!(dm < m_tol, "Hs {hs} {name}: mean |Δ margin| {k} {dm}");
            }
        }
    }
}

/// The tether (issue 13, 2b), ground station at the rail's start (behind the
/// capture zone): a constant 150 N pulls the captured aircraft back and
/// shortens the stop; 500 N during the approach (the station is ahead of the
/// aircraft until the last metres) exceeds drag + propeller braking
/// (thrust_min −300 N): the aircraft speeds up, v_sync rises and the heavier
/// stop fails. The slack default has no force.
#[test]
fn tether_tension_changes_the_window_and_the_stop() {
    let slack = land(&LandingInputs::calm_ideal(), 2).unwrap();
    assert_eq!(slack.tether_force_x_n, 0.0);
    let mut i = LandingInputs::calm_ideal();
    i.tether = elektrail_aircraft::TetherLaw::Constant { tension_n: 150.0 };
    let r = land(&i, 2).unwrap();
    assert_eq!(r.result, Outcome::Success, "{:?}", r.first_failed);
    assert!(r.tether_force_x_n < -140.0, "{}", r.tether_force_x_n);
    assert!((r.v_sync_m_s - slack.v_sync_m_s).abs() < 0.05);
    assert!(
        r.stop_x_m < slack.stop_x_m - 0.02,
        "{} vs {}",
        r.stop_x_m,
        slack.stop_x_m
    );
    i.tether = elektrail_aircraft::TetherLaw::Constant { tension_n: 500.0 };
    let r = land(&i, 2).unwrap();
    assert!(r.v_sync_m_s > slack.v_sync_m_s + 2.0, "{}", r.v_sync_m_s);
    assert_eq!(r.result, Outcome::Failed);
}

/// The hold-down is the carriage model's own UAV lift (the paper's C_l,uav)
/// in excess of the weight: in calm air at the capture speed
/// C_l A ½ ρ v² − m g ≈ 5.1 kN (the trimmed polar would give ≈ 0 N), and the
/// same lift in a headwind is at the airspeed v_sync + headwind.
#[test]
fn hold_down_is_the_carriage_models_lift_minus_weight() {
    let p = elektrail_model::Parameters::default();
    let lift_excess =
        |v_aero: f64| p.c_l_uav * p.a_uav * 0.5 * p.rho_air * v_aero * v_aero - p.m_uav * p.g;
    let calm = land(&LandingInputs::calm_ideal(), 1).unwrap();
    let mut windy = LandingInputs::calm_ideal();
    windy.wind = elektrail_aircraft::WindConfig::steady(8.0, 0.0);
    let w = land(&windy, 1).unwrap();
    // calm: airspeed = ground speed; headwind: the autopilot's 25 m/s airspeed
    for (r, v_aero, tol) in [(&calm, calm.v_sync_m_s, 0.02), (&w, 25.0, 0.03)] {
        let expect = lift_excess(v_aero);
        // the largest value is at the first carriage step after capture
        // (the post-capture speed differs from v_sync by mm/s): within 2 %
        assert!(
            (r.hold_down_n - expect).abs() < tol * expect,
            "{} vs {expect}",
            r.hold_down_n
        );
    }
    assert!(calm.hold_down_n > 5000.0, "{}", calm.hold_down_n);
}

/// One sea level: with a sea the wind's height reference is the rail height
/// plus the interface height above the waterline (here 5 + 1 m), not the
/// wind's default 10 m: the stroke's target matches that of a fixed-ground landing
/// whose wind is referenced at 6 m (up to the deck's along-track velocity at
/// Hs 0.5 m), not at 10 m (U(10 m) − U(6 m) ≈ 0.5 m/s in 8 m/s).
#[test]
fn wind_height_is_the_rail_height_above_the_sea() {
    let wind = elektrail_aircraft::WindConfig::steady(8.0, 0.0);
    let mut inp = LandingInputs {
        sea: Some(barge(0.5)),
        ..LandingInputs::calm_ideal()
    };
    inp.wind = wind.clone();
    let v_sea = land(&inp, 1).unwrap().v_sync_m_s;
    let fixed = |origin: f64| {
        let mut i = LandingInputs::calm_ideal();
        i.wind = elektrail_aircraft::WindConfig {
            origin_height_m: origin,
            ..wind.clone()
        };
        land(&i, 1).unwrap().v_sync_m_s
    };
    let (v6, v10) = (fixed(6.0), fixed(10.0));
    assert!(v6 - v10 > 0.3, "{v6} {v10}");
    assert!(
        (v_sea - v6).abs() < 0.2 && (v_sea - v6).abs() < (v_sea - v10).abs(),
        "v_sync at sea {v_sea}, fixed ground with the wind at 6 m {v6}, at 10 m {v10}"
    );
}

/// Issue 13 leftovers (fix, item 1): the landing loop had its own cap,
/// t_max_s / dt_window_s + 10 steps, which ended a landing early, without
/// saying so, whenever dt_approach_s or dt_rail_s is below dt_window_s:
/// a 1000 m approach at 1 ms steps stopped after 24 010 steps (24 s, the
/// aircraft still 400 m out) and was recorded `never_synchronised`. Now
/// only t_max_s (and the work guard) bound it: it lands.
#[test]
fn fine_approach_steps_are_not_cut_short() {
    let mut inp = LandingInputs::calm_ideal();
    inp.approach.distance_m = 1000.0;
    inp.coupling.dt_approach_s = 1e-3;
    inp.coupling.dt_window_s = 5e-3;
    let (rec, trace) = land_with_trace(&inp, 1).unwrap();
    assert_eq!(rec.result, Outcome::Success, "{:?}", rec.first_failed);
    let t_end = trace.last().unwrap().t_s;
    assert!(t_end > 40.0 && t_end < inp.coupling.t_max_s, "{t_end}");
    assert!(trace.len() > 24_010, "{}", trace.len());
}

/// Issue 13 leftovers (fix, item 1): a landing still going at t_max_s is a
/// failure that says so, `time_limit` (was `never_synchronised` when the
/// aircraft had not arrived, `stop_x_m` when the carriage was still moving).
/// A landing that ends within t_max_s is not affected.
#[test]
fn a_landing_out_of_time_fails_time_limit() {
    let inp = LandingInputs::calm_ideal();
    let done = land(&inp, 1).unwrap();
    assert_eq!(done.result, Outcome::Success);
    let capture = done.capture_time_s.unwrap();
    // the aircraft has not arrived yet; the carriage is still decelerating
    for (t_max, captured) in [(capture - 1.0, false), (capture + 0.3, true)] {
        let mut i = inp.clone();
        i.coupling.t_max_s = t_max;
        let rec = land(&i, 1).unwrap();
        assert_eq!(rec.result, Outcome::Failed);
        assert_eq!(rec.first_failed.as_deref(), Some("time_limit"), "{t_max}");
        assert_eq!(rec.capture_time_s.is_some(), captured, "{t_max}");
    }
    // ... and with time to spare the same landing as before
    let mut i = inp.clone();
    i.coupling.t_max_s = 60.0;
    let rec = land(&i, 1).unwrap();
    assert_eq!(rec.result, Outcome::Success);
    assert_eq!(rec.stop_x_m, done.stop_x_m);
}

/// STOP_SPAN_S (20 s, assumed) bounds the counted work, it does not cut the
/// landing: with the waiting trolley 1000 m down the rail the carriage
/// cruises ≈ 39 s after the window and is followed to its stop (the trace
/// ends with it at rest, > 20 s after the window, also at 0.1 ms rail steps);
/// at 30 µs rail steps that exceeds the 1e6-step guard, which names
/// `coupling.dt_rail_s`, the time since the window and the carriage's state
/// (was a `coupling.t_max_s` error saying neither).
#[test]
fn a_stop_longer_than_the_stop_span_is_followed_or_named() {
    use elektrail_offshore::scenario::STOP_SPAN_S;
    let mut inp = LandingInputs::calm_ideal();
    inp.x_br_i = Some(1000.0);
    inp.rail_length_m = Some(1000.0);
    let (rec, trace) = land_with_trace(&inp, 1).unwrap();
    let window_end = rec.window_start_s.unwrap() + rec.window_s;
    let last = trace.last().unwrap();
    assert!(
        last.t_s - window_end > STOP_SPAN_S + 10.0,
        "followed {} s after the window",
        last.t_s - window_end
    );
    assert!(
        last.carriage_v_m_s.abs() < 1e-6,
        "at rest: {}",
        last.carriage_v_m_s
    );
    assert!(rec.stop_x_m > 1000.0, "{}", rec.stop_x_m);
    assert_ne!(rec.first_failed.as_deref(), Some("time_limit"));
    // 0.1 ms rail steps: ≈ 4e5 steps, beyond the 2e5 of its counted span,
    // within the guard: the same landing's end
    let mut fine = inp.clone();
    fine.coupling.dt_rail_s = 1e-4;
    let r = land(&fine, 1).unwrap();
    assert_eq!(r.first_failed, rec.first_failed);
    assert!(
        (r.stop_x_m - rec.stop_x_m).abs() < 0.5,
        "{} vs {}",
        r.stop_x_m,
        rec.stop_x_m
    );
    // 30 µs: accepted (20 s counted), stopped by the guard with its reason
    let mut finer = inp.clone();
    finer.coupling.dt_rail_s = 3e-5;
    let e = land(&finer, 1).unwrap_err();
    let s = e.to_string();
    assert!(
        matches!(&e, OffshoreError::Input { field, .. } if field == "coupling.dt_rail_s"),
        "{s}"
    );
    for w in [
        "after the window's end",
        "still moving at x = ",
        "STOP_SPAN_S",
        "(step 3e-5 s)",
    ] {
        assert!(s.contains(w), "{w:?} in {s}");
    }
}

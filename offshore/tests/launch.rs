//! Take-off on the moving deck (issue 13, item 7).
#![allow(clippy::field_reassign_with_default)]

use elektrail_offshore::{launch, launch_with_trace, LaunchInputs, Outcome};
use wave_motion::{PlatformMotionConfig, PlatformPreset};

#[test]
fn fixed_ground_takeoff_reaches_the_airspeed_but_exceeds_5g() {
    let r = launch(&LaunchInputs::default(), 1).unwrap();
    assert!(
        (r.release_airspeed_m_s - 25.0).abs() < 0.05,
        "{}",
        r.release_airspeed_m_s
    );
    // the paper's take-off peak is 5.10 g (README): the model says no
    assert_eq!(r.first_failed.as_deref(), Some("uav_accel_m_s2"));
    assert!(
        (r.peak_uav_accel_m_s2 / 9.81 - 5.10).abs() < 0.05,
        "{}",
        r.peak_uav_accel_m_s2 / 9.81
    );
    // with a 5.2 g limit the take-off succeeds and climbs clear
    let mut i = LaunchInputs::default();
    i.params.a_max_uav = 5.2 * 9.81;
    let r = launch(&i, 1).unwrap();
    assert_eq!(
        r.result,
        Outcome::Success,
        "{:?} {:?}",
        r.first_failed,
        r.margins
    );
    assert!(r.min_clearance_sea_m > 2.0 && r.stop_x_m < r.rail_length_m);
    // the reference point leaves 1 m above the rail and climbs over the deck's end
    assert!(
        r.min_clearance_deck_end_m > 1.0,
        "{}",
        r.min_clearance_deck_end_m
    );
    assert!(r.flight_path_angle_rad.abs() < 0.05);
    // hold-down from the carriage model's lift: C_l A ½ρ v_sync² − W at lift-off
    let p = &i.params;
    let expect = p.c_l_uav * p.a_uav * 0.5 * p.rho_air * r.v_sync_m_s.powi(2) - p.m_uav * p.g;
    assert!(
        r.hold_down_n <= expect * (1.0 + 1e-6) && r.hold_down_n > 0.95 * expect,
        "{} vs {expect}",
        r.hold_down_n
    );
}

#[test]
fn takeoff_on_a_pitching_deck_records_the_deck_and_climbs() {
    let mut i = LaunchInputs::default();
    i.params.a_max_uav = 5.2 * 9.81;
    let mut s = PlatformMotionConfig::preset(2.0, 8.0, PlatformPreset::Barge, 0).unwrap();
    s.rail.x_m = 0.0;
    s.rail.z_m = 5.0;
    i.sea = Some(s);
    // the default rail puts the waiting trolley exactly at the fixed-ground
    // v_sync point: on a moving deck the carriage can meet it first (no
    // lift-off, the model says so)
    let r = launch(&i, 3).unwrap();
    if r.release_time_s.is_none() {
        assert_eq!(r.first_failed.as_deref(), Some("release_airspeed_m_s"));
    }
    let x_br_i = elektrail_model::run::default_x_br_i(&i.params).unwrap();
    i.x_br_i = Some(x_br_i + 2.0);
    i.rail_length_m = Some(30.0);
    let (r, trace) = launch_with_trace(&i, 3).unwrap();
    assert!(r.release_time_s.is_some());
    assert!(r.deck_pitch_at_release_rad != 0.0 && r.deck_pitch_rate_at_release_rad_s != 0.0);
    // the airspeed at release is the target within what the deck adds
    assert!(
        (r.release_airspeed_m_s - 25.0).abs() < 1.0,
        "{}",
        r.release_airspeed_m_s
    );
    assert!(r.min_clearance_sea_m.is_finite() && r.min_clearance_sea_m > 0.0);
    let last = trace.last().unwrap();
    assert!(last.uav_z_m > 5.0, "climbed: z = {}", last.uav_z_m);
    // headwind: the carriage's target (rail-relative) speed drops by it
    let mut w = LaunchInputs::default();
    w.wind = elektrail_aircraft::WindConfig::steady(8.0, 0.0);
    let rw = launch(&w, 1).unwrap();
    let r0 = launch(&LaunchInputs::default(), 1).unwrap();
    assert!(rw.v_sync_m_s < r0.v_sync_m_s - 5.0);
    assert!((rw.release_airspeed_m_s - 25.0).abs() < 0.1);
}

#[test]
fn bad_launch_input_is_named() {
    let mut i = LaunchInputs::default();
    i.climb_s = 0.0;
    assert!(launch(&i, 1).unwrap_err().to_string().contains("climb_s"));
    let mut i = LaunchInputs::default();
    i.params.f_m = f64::NAN;
    assert!(launch(&i, 1).unwrap_err().to_string().contains("f_m"));
}

/// Issue 13 leftovers (fix, item 1): the take-off loop had its own cap,
/// t_max_s / max(dt_window_s, min(dt_rail_s, 10 ms)) + 10 steps, which
/// ended the climb-out early, without saying so, when dt_s is finer (2 ms
/// at t_max_s 10 s: 1010 steps, ≈ 1.7 s of the 5 s climb followed). Now
/// the climb is followed for climb_s; a take-off still going at t_max_s
/// fails `time_limit`.
#[test]
fn the_climb_is_followed_for_climb_s_or_the_take_off_runs_out_of_time() {
    let mut inp = LaunchInputs::default();
    inp.coupling.dt_s = 2e-3;
    inp.coupling.dt_window_s = 2e-3;
    inp.coupling.t_max_s = 10.0;
    let (rec, trace) = launch_with_trace(&inp, 1).unwrap();
    let t_rel = rec.release_time_s.unwrap();
    let t_end = trace.last().unwrap().t_s;
    assert!(
        t_end > t_rel + inp.climb_s,
        "{t_end} vs {t_rel} + {}",
        inp.climb_s
    );
    assert_ne!(rec.first_failed.as_deref(), Some("time_limit"));
    // t_max_s within the climb: out of time, said so (limits raised so that
    // the paper's 5.10 g take-off peak does not fail first)
    inp.params.a_max_uav = 100.0;
    inp.params.a_max_carriage = 200.0;
    inp.coupling.t_max_s = t_rel + 1.0;
    let rec = launch(&inp, 1).unwrap();
    assert_eq!(rec.result, Outcome::Failed);
    assert_eq!(rec.first_failed.as_deref(), Some("time_limit"));
}

/// The take-off's empty carriage after the lift-off: counted over the longer
/// of climb_s and STOP_SPAN_S at dt_s; with the trolley 1000 m down the rail
/// at 30 µs steps it runs past that span into the 1e6-step guard, which
/// names `coupling.dt_s`, the time since the lift-off and the carriage's
/// state (was a `coupling.t_max_s` error saying neither); at the default
/// steps the same take-off is followed until the carriage stops.
#[test]
fn an_empty_carriage_stop_longer_than_the_span_is_followed_or_named() {
    let mut i = LaunchInputs::default();
    i.x_br_i = Some(1000.0);
    i.rail_length_m = Some(1000.0);
    let (r, trace) = launch_with_trace(&i, 1).unwrap();
    let last = trace.last().unwrap();
    assert!(last.t_s - r.release_time_s.unwrap() > 30.0, "{}", last.t_s);
    assert!(
        last.carriage_v_m_s.abs() < 1e-6,
        "at rest: {}",
        last.carriage_v_m_s
    );
    assert!(r.stop_x_m > 1000.0, "{}", r.stop_x_m);
    i.coupling.dt_s = 3e-5;
    i.coupling.dt_window_s = 3e-5;
    let e = launch(&i, 1).unwrap_err();
    let s = e.to_string();
    for w in [
        "coupling.dt_s",
        "after the lift-off",
        "still moving at x = ",
        "STOP_SPAN_S",
    ] {
        assert!(s.contains(w), "{w:?} in {s}");
    }
}

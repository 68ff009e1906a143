//! Per-seed landing records of the realisation/accuracy evidence cases
//! (docs/offshore-landing.md, "Speed"): one JSON line per seed with the
//! result, first failure, the capture (or best-in-window) quantities, the
//! stop and every margin, for comparing two builds with
//! `scripts/compare-seed-records.py`.
//!
//! `cargo run --release -p elektrail-offshore --example seed_records -- CASE N [COUPLING] > out.jsonl`
//! with CASE one of `barge_hs2`, `barge_hs4`, `semisub_windy` (Hs 2 m, Tp 8 s,
//! W20 8 m/s headwind, Dryden), seeds 0 … N−1 (the bench's scenarios, rail
//! point (0, 0, 5) m); COUPLING (optional) sets `Coupling` fields on top of
//! the defaults, `field=value,…` (e.g. `dt_approach_s=0.005,dt_s=0.005`).
//!
//! Take-offs (`launch`): CASE `launch_semisub_windy`, `launch_barge_hs4_windy`
//! (the sea and wind of `semisub_windy`, resp. barge Hs 4 m with that wind)
//! or `launch_barge_hs4` (no wind), with the take-off of
//! offshore/tests/launch.rs on a pitching deck (a_max_uav 5.2 g, x_br,i 2 m
//! past the default, rail 30 m); "captured" is the lift-off,
//! "capture_time_s" its time.
use elektrail_aircraft::{DrydenConfig, WindConfig};
use elektrail_offshore::{land, launch, LandingInputs, LaunchInputs};
use wave_motion::{PlatformMotionConfig, PlatformPreset};

fn sea(hs: f64, p: PlatformPreset) -> PlatformMotionConfig {
    let mut s = PlatformMotionConfig::preset(hs, 8.0, p, 0).unwrap();
    s.rail.x_m = 0.0;
    s.rail.z_m = 5.0;
    s
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let case = args.get(1).map(String::as_str).unwrap_or("barge_hs2");
    let n: u64 = args.get(2).and_then(|v| v.parse().ok()).unwrap_or(500);
    if let Some(sea_case) = case.strip_prefix("launch_") {
        launches(sea_case, n, args.get(3).map_or("", String::as_str));
        return;
    }
    let inp = match case {
        "barge_hs2" => LandingInputs {
            sea: Some(sea(2.0, PlatformPreset::Barge)),
            ..LandingInputs::default()
        },
        "barge_hs4" => LandingInputs {
            sea: Some(sea(4.0, PlatformPreset::Barge)),
            ..LandingInputs::default()
        },
        "semisub_windy" => LandingInputs {
            sea: Some(sea(2.0, PlatformPreset::SemiSub)),
            wind: WindConfig {
                turbulence: Some(DrydenConfig::default()),
                ..WindConfig::steady(8.0, 0.0)
            },
            ..LandingInputs::default()
        },
        other => {
            eprintln!("unknown case {other}: barge_hs2, barge_hs4 or semisub_windy");
            std::process::exit(2);
        }
    };
    let mut inp = inp;
    for kv in args
        .get(3)
        .map_or("", String::as_str)
        .split(',')
        .filter(|s| !s.is_empty())
    {
        let (k, v) = kv.split_once('=').expect("COUPLING: field=value,…");
        let v: f64 = v.parse().expect("COUPLING: a number");
        inp.coupling
            .set_field(k, v)
            .unwrap_or_else(|e| panic!("COUPLING: {e}"));
    }
    for s in 0..n {
        let r = land(&inp, s).unwrap();
        let rel = r.at_capture.unwrap_or(r.best_in_window);
        let q = serde_json::json!({
            "seed": s,
            "success": r.result == elektrail_offshore::Outcome::Success,
            "first_failed": r.first_failed,
            "captured": r.capture_time_s.is_some(),
            "capture_time_s": r.capture_time_s,
            "dx_m": rel.dx_m,
            "dy_m": rel.dy_m,
            "dvx_m_s": rel.dvx_m_s,
            "sink_rate_m_s": rel.sink_rate_m_s,
            "dz_m": rel.dz_m,
            "dyaw_rad": rel.dyaw_rad,
            "dpitch_rad": rel.dpitch_rad,
            "droll_rad": rel.droll_rad,
            "stop_x_m": r.stop_x_m,
            "margins": r.margins.iter().map(|(k, v)| (k.clone(), if v.is_finite() { *v } else { -1e300 })).collect::<std::collections::BTreeMap<_, _>>(),
        });
        println!("{q}");
    }
}

/// The take-off cases (see the module doc).
fn launches(case: &str, n: u64, coupling: &str) {
    let windy = WindConfig {
        turbulence: Some(DrydenConfig::default()),
        ..WindConfig::steady(8.0, 0.0)
    };
    let (sea, wind) = match case {
        "semisub_windy" => (sea(2.0, PlatformPreset::SemiSub), windy),
        "barge_hs4_windy" => (sea(4.0, PlatformPreset::Barge), windy),
        "barge_hs4" => (sea(4.0, PlatformPreset::Barge), WindConfig::default()),
        other => {
            eprintln!(
                "unknown case launch_{other}: launch_semisub_windy, launch_barge_hs4_windy or launch_barge_hs4"
            );
            std::process::exit(2);
        }
    };
    let mut inp = LaunchInputs {
        sea: Some(sea),
        wind,
        ..LaunchInputs::default()
    };
    inp.params.a_max_uav = 5.2 * 9.81;
    inp.x_br_i = Some(elektrail_model::run::default_x_br_i(&inp.params).unwrap() + 2.0);
    inp.rail_length_m = Some(30.0);
    for kv in coupling.split(',').filter(|s| !s.is_empty()) {
        let (k, v) = kv.split_once('=').expect("COUPLING: field=value,…");
        let v: f64 = v.parse().expect("COUPLING: a number");
        inp.coupling
            .set_field(k, v)
            .unwrap_or_else(|e| panic!("COUPLING: {e}"));
    }
    let fin = |v: f64| if v.is_finite() { v } else { 1e300 };
    for s in 0..n {
        let r = launch(&inp, s).unwrap();
        let q = serde_json::json!({
            "seed": s,
            "success": r.result == elektrail_offshore::Outcome::Success,
            "first_failed": r.first_failed,
            "captured": r.release_time_s.is_some(),
            "capture_time_s": r.release_time_s,
            "release_airspeed_m_s": r.release_airspeed_m_s,
            "flight_path_angle_rad": r.flight_path_angle_rad,
            "min_clearance_deck_end_m": fin(r.min_clearance_deck_end_m),
            "min_clearance_sea_m": fin(r.min_clearance_sea_m),
            "peak_uav_accel_m_s2": r.peak_uav_accel_m_s2,
            "stop_x_m": r.stop_x_m,
            "margins": r.margins.iter().map(|(k, v)| (k.clone(), if v.is_finite() { *v } else { -1e300 })).collect::<std::collections::BTreeMap<_, _>>(),
        });
        println!("{q}");
    }
}

//! One whole offshore landing in-process (approach, turbulence, deck motion,
//! window, deceleration): the figure the Monte Carlo campaigns rest on
//! (target ≤ 0.5 ms per landing on one core, ≥ 2000 landings/s/core).
//!
//! `cargo bench -p elektrail-offshore --bench landing` prints, before the
//! criterion figures (wall clock):
//! 1. per scenario (calm fixed ground; barge Hs 2 m Tp 8 s; semisub Hs 2 m
//!    Tp 8 s + W20 8 m/s headwind + Dryden), the thread's CPU time and the
//!    wall time per landing over `N_TIME` seeds, with the load average;
//! 2. the error of the sparse deck sampling (default `deck_node_s`) against
//!    full-rate synthesis (`deck_node_s = 0`) over `N_ERR` seeds per sea:
//!    result flips and max |Δ| of the capture quantities, the margins and
//!    `stop_x_m`; also for barge Hs 4 m Tp 8 s (error only, not timed),
//!    where results flip.
//!
//! Options after `--`: `--quick` (the table only, no criterion), `--n N`
//! (landings timed per scenario), `--only NAME` (scenarios whose name
//! contains NAME), `--no-error` (skip the deck-sampling comparison; with
//! `--quick --n 20 --only …` a run small enough for `valgrind --tool=callgrind`).
//!
//! `--coupling SPEC` times (and checks) every scenario with that coupling
//! (`field=value,…` as below) instead of the defaults.
//!
//! `--records N` prints each record's result, first failure and numbers
//! ([`quantities_with`]) alone, one line per landing (for a comparison of
//! two builds).
//!
//! `--dump N` prints the records and time series (JSON) of seeds 0…N−1 of
//! the four scenarios below and of two take-offs (fixed ground; barge Hs
//! 2 m): `md5sum` of the output before and after a change shows whether the
//! change is bit-identical. `--dump` and `--records` honour `--coupling SPEC`
//! (landings and take-offs alike), so a bit-identity check at a coupling other
//! than the default is possible (without `--coupling` the output is what it
//! was before this option, so older builds' md5s still compare).
//!
//! `--compare A B [--seeds N]` (nothing else is run): the evidence for a
//! numerical setting, two `Coupling`s given as `field=value,…` on top of
//! the defaults (`default` for none; fields `rtol`, `deck_node_s`, `dt_s`,
//! `dt_window_s`, `dt_rail_s`, `dt_approach_s`), over seeds 0…N−1 (default
//! 500) of four scenarios (the three above and barge Hs 4 m Tp 8 s):
//! successes of A and B, per-seed result flips (result or first failed
//! criterion differ) and, over the seeds without a flip, max |Δ| of every
//! record quantity (capture quantities, margins, times, peaks, stop, works).

use std::time::{Duration, Instant};

use criterion::{black_box, Criterion};
use elektrail_aircraft::{DrydenConfig, WindConfig};
use elektrail_offshore::{land, LandingInputs, LandingRecord};
use wave_motion::{PlatformMotionConfig, PlatformPreset};

/// Landings timed per scenario (default; `--n`).
const N_TIME: u64 = 2000;
/// Seeds per sea for the deck-sampling error.
const N_ERR: u64 = 50;

fn sea(hs: f64, p: PlatformPreset) -> PlatformMotionConfig {
    let mut s = PlatformMotionConfig::preset(hs, 8.0, p, 0).unwrap();
    s.rail.x_m = 0.0;
    s.rail.z_m = 5.0;
    s
}

/// The three scenarios: name and inputs.
fn scenarios() -> Vec<(&'static str, LandingInputs)> {
    let calm = LandingInputs::default();
    let barge = LandingInputs {
        sea: Some(sea(2.0, PlatformPreset::Barge)),
        ..LandingInputs::default()
    };
    let wind = LandingInputs {
        sea: Some(sea(2.0, PlatformPreset::SemiSub)),
        wind: WindConfig {
            turbulence: Some(DrydenConfig::default()),
            ..WindConfig::steady(8.0, 0.0)
        },
        ..LandingInputs::default()
    };
    vec![
        ("calm_fixed_ground", calm),
        ("barge_hs2_tp8", barge),
        ("semisub_hs2_tp8_wind8_turbulence", wind),
    ]
}

/// CPU time of this thread so far (Linux: /proc/thread-self/schedstat, ns).
fn thread_cpu() -> Option<Duration> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: u64 = s.split_whitespace().next()?.parse().ok()?;
    Some(Duration::from_nanos(ns))
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

fn timing(name: &str, inp: &LandingInputs, n: u64) {
    for s in 0..20 {
        land(inp, 1_000_000 + s).unwrap(); // warm the per-thread caches
    }
    let (c0, w0) = (thread_cpu(), Instant::now());
    let mut fails = 0;
    for s in 0..n {
        let r = black_box(land(inp, s).unwrap());
        fails += (r.result != elektrail_offshore::Outcome::Success) as u32;
    }
    let wall = w0.elapsed().as_secs_f64() / n as f64;
    let cpu = thread_cpu()
        .zip(c0)
        .map(|(c1, c0)| (c1 - c0).as_secs_f64() / n as f64);
    let cpu_s = cpu.map_or("n/a".into(), |c| {
        format!("{:7.3} ms ({:5.0} /s)", c * 1e3, 1.0 / c)
    });
    println!(
        "  {name:34} cpu {cpu_s}   wall {:7.3} ms   failed {fails}/{n}",
        wall * 1e3
    );
}

/// Capture quantities (or the best instant's), margins and the stop.
fn quantities(r: &LandingRecord) -> Vec<(String, f64)> {
    quantities_with(r, false)
}

/// [`quantities`], with `all`: also every other number of the record
/// (times, peaks, works, hold-down; `None` as NaN).
fn quantities_with(r: &LandingRecord, all: bool) -> Vec<(String, f64)> {
    let rel = r.at_capture.unwrap_or(r.best_in_window);
    let mut q = vec![
        ("dx_m".to_string(), rel.dx_m),
        ("dy_m".into(), rel.dy_m),
        ("dvx_m_s".into(), rel.dvx_m_s),
        ("sink_rate_m_s".into(), rel.sink_rate_m_s),
        ("dz_m".into(), rel.dz_m),
        ("dyaw_rad".into(), rel.dyaw_rad),
        ("dpitch_rad".into(), rel.dpitch_rad),
        ("droll_rad".into(), rel.droll_rad),
        ("stop_x_m".into(), r.stop_x_m),
    ];
    for (k, v) in &r.margins {
        q.push((format!("margin.{k}"), *v));
    }
    if all {
        let o = |v: Option<f64>| v.unwrap_or(f64::NAN);
        q.extend([
            ("capture_time_s".to_string(), o(r.capture_time_s)),
            ("window_start_s".into(), o(r.window_start_s)),
            ("window_s".into(), r.window_s),
            ("release_time_s".into(), o(r.release_time_s)),
            ("v_sync_m_s".into(), r.v_sync_m_s),
            ("peak_uav_accel_m_s2".into(), r.peak_uav_accel_m_s2),
            (
                "peak_carriage_accel_m_s2".into(),
                r.peak_carriage_accel_m_s2,
            ),
            ("peak_cord_strain".into(), r.peak_cord_strain),
            ("hold_down_n".into(), r.hold_down_n),
            ("wave_off_clearance_m".into(), o(r.wave_off_clearance_m)),
            ("blls_acc_work_j".into(), r.blls_acc_work_j),
            ("stroke_work_total_j".into(), r.stroke_work_total_j),
            ("blls_dec_work_j".into(), r.blls_dec_work_j),
            ("tether_force_x_n".into(), r.tether_force_x_n),
        ]);
    }
    q
}

/// `field=value,…` on top of the default coupling (`default`: none).
fn coupling_spec(spec: &str) -> elektrail_offshore::Coupling {
    let mut c = elektrail_offshore::Coupling::default();
    for kv in spec.split(',').filter(|s| !s.is_empty() && *s != "default") {
        let (k, v) = kv
            .split_once('=')
            .unwrap_or_else(|| panic!("coupling spec {kv}: field=value"));
        let v: f64 = v
            .parse()
            .unwrap_or_else(|_| panic!("coupling spec {kv}: not a number"));
        c.set_field(k, v)
            .unwrap_or_else(|e| panic!("coupling spec: {e}"));
    }
    c
}

/// The bench's scenarios and the barge at Hs 4 m (the evidence runs' fourth case).
fn scenarios_and_barge_hs4() -> Vec<(&'static str, LandingInputs)> {
    let mut sc = scenarios();
    sc.push((
        "barge_hs4_tp8",
        LandingInputs {
            sea: Some(sea(4.0, PlatformPreset::Barge)),
            ..LandingInputs::default()
        },
    ));
    sc
}

/// `--dump N`: records and traces as JSON lines.
fn dump(n: u64, traces: bool, spec: Option<&str>) {
    let coupling = spec.map(coupling_spec);
    let mut sc = scenarios_and_barge_hs4();
    if let Some(c) = coupling {
        for (_, inp) in sc.iter_mut() {
            inp.coupling = c;
        }
    }
    for (name, inp) in &sc {
        for s in 0..n {
            if !traces {
                // the result and every number of the record, not its inputs
                // (which hold the platform's RAO tables, ≈ 0.3 MB)
                let r = land(inp, s).unwrap();
                let q: Vec<String> = quantities_with(&r, true)
                    .iter()
                    .map(|(k, v)| format!("{k}={v:e}"))
                    .collect();
                let ff = r.first_failed.as_deref().unwrap_or("-");
                println!("{name} {s} {:?} {ff} {}", r.result, q.join(" "));
                continue;
            }
            let (r, t) = elektrail_offshore::land_with_trace(inp, s).unwrap();
            println!("{name} {s} {}", serde_json::to_string(&r).unwrap());
            println!("{name} {s} {}", serde_json::to_string(&t).unwrap());
        }
    }
    if !traces {
        return;
    }
    let mut launches = [
        elektrail_offshore::LaunchInputs::default(),
        elektrail_offshore::LaunchInputs {
            sea: Some(sea(2.0, PlatformPreset::Barge)),
            ..elektrail_offshore::LaunchInputs::default()
        },
    ];
    if let Some(c) = coupling {
        for inp in launches.iter_mut() {
            inp.coupling = c;
        }
    }
    for (k, inp) in launches.iter().enumerate() {
        for s in 0..n.min(5) {
            let (r, t) = elektrail_offshore::launch_with_trace(inp, s).unwrap();
            println!("launch{k} {s} {}", serde_json::to_string(&r).unwrap());
            println!("launch{k} {s} {}", serde_json::to_string(&t).unwrap());
        }
    }
}

/// `--compare A B`: successes, flips and max |Δ| of every record quantity.
fn compare(a: &str, b: &str, seeds: u64, only: &str) {
    let (ca, cb) = (coupling_spec(a), coupling_spec(b));
    println!("compare A = {a} vs B = {b}, seeds 0..{seeds}");
    let sc = scenarios_and_barge_hs4();
    for (name, inp) in sc.iter().filter(|s| s.0.contains(only)) {
        let (mut ia, mut ib) = (inp.clone(), inp.clone());
        ia.coupling = ca;
        ib.coupling = cb;
        let (mut sa, mut sb, mut flips, mut flip_seeds) = (0, 0, 0, Vec::new());
        let mut max: Vec<(String, f64, u64)> = Vec::new();
        for s in 0..seeds {
            let ra = land(&ia, s).unwrap();
            let rb = land(&ib, s).unwrap();
            let ok = |r: &LandingRecord| r.result == elektrail_offshore::Outcome::Success;
            sa += ok(&ra) as u32;
            sb += ok(&rb) as u32;
            if ra.result != rb.result || ra.first_failed != rb.first_failed {
                flips += 1;
                if flip_seeds.len() < 8 {
                    flip_seeds.push(format!(
                        "{s} ({} -> {})",
                        ra.first_failed.as_deref().unwrap_or("success"),
                        rb.first_failed.as_deref().unwrap_or("success")
                    ));
                }
                continue;
            }
            let (qa, qb) = (quantities_with(&ra, true), quantities_with(&rb, true));
            for ((k, x), (_, y)) in qa.into_iter().zip(qb) {
                // equal (−∞ margins, both None) → 0; one None → ∞
                let d = if x == y || (x.is_nan() && y.is_nan()) {
                    0.0
                } else if x.is_nan() || y.is_nan() {
                    f64::INFINITY
                } else {
                    (x - y).abs()
                };
                match max.iter_mut().find(|e| e.0 == k) {
                    Some(e) if d > e.1 => (e.1, e.2) = (d, s),
                    Some(_) => {}
                    None => max.push((k, d, s)),
                }
            }
        }
        println!(
            "  {name}: successes A {sa}, B {sb} of {seeds}; flips {flips} {}",
            flip_seeds.join(", ")
        );
        for chunk in max.chunks(4) {
            let line: Vec<String> = chunk
                .iter()
                .map(|(k, d, s)| format!("{k} {d:.2e} (seed {s})"))
                .collect();
            println!("    max |Δ| {}", line.join(", "));
        }
    }
}

fn deck_error(name: &str, inp: &LandingInputs) {
    let mut full = inp.clone();
    full.coupling.deck_node_s = 0.0;
    let mut flips = 0;
    let mut max: Vec<(String, f64)> = Vec::new();
    for s in 0..N_ERR {
        let a = land(inp, s).unwrap();
        let b = land(&full, s).unwrap();
        flips += (a.result != b.result) as u32;
        for ((k, x), (_, y)) in quantities(&a).into_iter().zip(quantities(&b)) {
            // −∞ margins (window never opened) compare equal when both are
            let d = if x == y { 0.0 } else { (x - y).abs() };
            match max.iter_mut().find(|e| e.0 == k) {
                Some(e) => e.1 = e.1.max(d),
                None => max.push((k, d)),
            }
        }
    }
    println!(
        "  {name} (deck_node_s {} s vs 0): result flips {flips}/{N_ERR}",
        inp.coupling.deck_node_s
    );
    for chunk in max.chunks(4) {
        let line: Vec<String> = chunk.iter().map(|(k, d)| format!("{k} {d:.2e}")).collect();
        println!("    max |Δ| {}", line.join(", "));
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let has = |f: &str| args.iter().any(|a| a == f);
    let value = |f: &str| {
        args.iter()
            .position(|a| a == f)
            .and_then(|i| args.get(i + 1).cloned())
    };
    let n = value("--n").and_then(|v| v.parse().ok()).unwrap_or(N_TIME);
    let only = value("--only").unwrap_or_default();
    let spec = value("--coupling");
    if let Some(n) = value("--dump").and_then(|v| v.parse::<u64>().ok()) {
        dump(n, true, spec.as_deref());
        return;
    }
    if let Some(n) = value("--records").and_then(|v| v.parse::<u64>().ok()) {
        dump(n, false, spec.as_deref());
        return;
    }
    if let Some(i) = args.iter().position(|a| a == "--compare") {
        let (a, b) = (&args[i + 1], &args[i + 2]);
        let seeds = value("--seeds").and_then(|v| v.parse().ok()).unwrap_or(500);
        compare(a, b, seeds, &only);
        return;
    }
    let sc: Vec<_> = scenarios()
        .into_iter()
        .filter(|s| s.0.contains(only.as_str()))
        .map(|(name, mut inp)| {
            if let Some(spec) = &spec {
                inp.coupling = coupling_spec(spec);
            }
            (name, inp)
        })
        .collect();
    println!(
        "landing bench: one whole landing (200 m final approach, defaults of \
         LandingInputs / Coupling); load average {} on {} cores",
        load_average(),
        std::thread::available_parallelism().map_or(0, |n| n.get())
    );
    println!("time per landing over {n} seeds (cpu = this thread's CPU time):");
    for (name, inp) in &sc {
        timing(name, inp, n);
    }
    if !has("--no-error") {
        println!("deck sampling error against full-rate synthesis, {N_ERR} seeds:");
        for (name, inp) in sc.iter().filter(|s| s.1.sea.is_some()) {
            deck_error(name, inp);
        }
        // and where results flip (review 2): barge Hs 4 m, error only
        let hs4 = "barge_hs4_tp8";
        if hs4.contains(only.as_str()) {
            let inp = LandingInputs {
                sea: Some(sea(4.0, PlatformPreset::Barge)),
                ..LandingInputs::default()
            };
            deck_error(hs4, &inp);
        }
    }
    println!("load average after: {}", load_average());
    if has("--quick") {
        return;
    }
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(4))
        .configure_from_args();
    for (name, inp) in &sc {
        let mut seed = 0u64;
        c.bench_function(&format!("landing/{name}"), |b| {
            b.iter(|| {
                seed += 1;
                black_box(land(inp, seed).unwrap())
            })
        });
    }
    c.final_summary();
}

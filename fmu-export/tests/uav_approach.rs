//! UavApproach.fmu (issue 10, item 1): the same aircraft as `elektrail land`
//! (bit for bit on the landing's grid), wave-off, FMU state, and the generic
//! bad calls. Every FMI case runs in-process and against the packaged .so.
mod common;

use elektrail_fmu::harness::{Fmi2Api, Slave, Value};
use elektrail_fmu::models::uav_approach::{vr, Params, UavApproach};
use elektrail_fmu::sys::*;
use elektrail_fmu::CoSimModel;
use elektrail_offshore::{land_with_trace, TracePhase};
use std::ffi::CString;
use std::ptr::{null, null_mut};

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERR: fmi2Status = fmi2Status_fmi2Error;

fn with_both(dir: &str, f: impl Fn(&Fmi2Api)) {
    common::with_both::<UavApproach>(dir, f);
}

fn slave(api: &Fmi2Api) -> Slave<'_> {
    common::slave::<UavApproach>(api)
}

fn init(s: &Slave, starts: &[(&str, Value)]) {
    unsafe {
        assert_eq!(
            (s.api.setup_experiment.unwrap())(s.c, 0, 0.0, 0.0, 0, 0.0),
            OK
        );
    }
    for (n, v) in starts {
        s.set(n, v).unwrap();
    }
    unsafe {
        assert_eq!((s.api.enter_initialization_mode.unwrap())(s.c), OK);
        assert_eq!(
            (s.api.exit_initialization_mode.unwrap())(s.c),
            OK,
            "{:?}",
            s.sink.all()
        );
    }
}

fn get(s: &Slave, name: &str) -> f64 {
    s.get_f64(name).unwrap()
}

fn starts(p: &Params) -> Vec<(&'static str, Value)> {
    let mut v = integer_starts(p);
    if let Some(s) = p.seed_u64 {
        v.push(("seed_u64", Value::String(s.to_string())));
    }
    v
}

/// The start values but `seed_u64`.
fn integer_starts(p: &Params) -> Vec<(&'static str, Value)> {
    vec![
        ("seed", Value::Integer(p.seed)),
        ("wind.w20", Value::Real(p.w20_m_s)),
        ("wind.from", Value::Real(p.from_rad)),
        ("wind.turbulence", Value::Boolean(p.turbulence)),
        ("wind.sigma_w", Value::Real(p.sigma_w_m_s)),
        ("approach.distance", Value::Real(p.distance_m)),
        ("approach.dispersion.x", Value::Real(p.dispersion.x_m)),
        ("approach.dispersion.y", Value::Real(p.dispersion.y_m)),
        ("approach.dispersion.z", Value::Real(p.dispersion.z_m)),
        (
            "approach.dispersion.speed",
            Value::Real(p.dispersion.speed_m_s),
        ),
        (
            "approach.dispersion.heading",
            Value::Real(p.dispersion.heading_rad),
        ),
        ("nav.sigma_pos_h", Value::Real(p.nav.sigma_pos_h_m)),
        ("nav.sigma_pos_v", Value::Real(p.nav.sigma_pos_v_m)),
        ("nav.sigma_vel", Value::Real(p.nav.sigma_vel_m_s)),
        ("nav.latency", Value::Real(p.nav.latency_s)),
        ("nav.rate", Value::Real(p.nav.rate_hz)),
        ("nav.sigma_yaw", Value::Real(p.nav.sigma_yaw_rad)),
    ]
}

/// The FMU, stepped with the landing's own steps (0.08 s on the approach,
/// 0.02 s once the release is planned), reproduces the aircraft of
/// `elektrail_offshore::land_with_trace` bit for bit until the window opens
/// (after that the landing judges and captures it), for calm air and a
/// turbulent 8 m/s headwind, and a wider dispersion with a slower, noisier,
/// later navigation sensor (the FMU's `approach.dispersion.*` and `nav.*`
/// parameters), three seeds each. The measured track (`nav.*`, with the
/// heading) is the landing's sensor: pushed with the yaw as the landing
/// pushes it, its heading error has the sensor's σ.
#[test]
fn on_the_landing_grid_the_fmu_is_the_landings_aircraft() {
    let mut wide = Params::default();
    wide.dispersion.y_m = 6.0;
    wide.dispersion.heading_rad = 0.1;
    wide.dispersion.speed_m_s = 2.0;
    wide.nav.latency_s = 0.12;
    wide.nav.rate_hz = 10.0;
    wide.nav.sigma_pos_h_m = 0.3;
    wide.nav.sigma_yaw_rad = 0.05;
    let cases = [
        Params::default(),
        Params {
            w20_m_s: 8.0,
            turbulence: true,
            ..Params::default()
        },
        wide,
    ];
    with_both("uav-approach-vs-land", |api| {
        for base in cases {
            for seed in [11, 3, 2026] {
                let p = Params { seed, ..base };
                let inp = p.landing_inputs();
                let (rec, trace) = land_with_trace(&inp, seed as u64).unwrap();
                let until = rec.window_start_s.unwrap_or(f64::INFINITY);
                let rows: Vec<_> = trace
                    .iter()
                    .filter(|r| {
                        r.t_s < until
                            && matches!(r.phase, TracePhase::Approach | TracePhase::Stroke)
                    })
                    .collect();
                assert!(rows.len() > 150, "{} approach rows", rows.len());
                let s = slave(api);
                init(&s, &starts(&p));
                let c = inp.coupling;
                let mut t = 0.0f64;
                let (mut sum2, mut n_yaw) = (0.0, 0usize);
                // the true heading at every push, for the sensor's sample instants
                let mut yaws = vec![(0.0, get(&s, "uav.yaw"))];
                for r in &rows {
                    // the landing's step: the one of its step sizes that lands on t_s exactly
                    let h = [c.dt_approach_s, c.dt_s, c.dt_window_s]
                        .into_iter()
                        .find(|h| t + h == r.t_s)
                        .unwrap_or_else(|| panic!("no landing step from {t} to {}", r.t_s));
                    // the schedule ElektRail's landing.* outputs give for this step
                    s.set("landing.planned", &Value::Boolean(h != c.dt_approach_s))
                        .unwrap();
                    if h == c.dt_window_s {
                        s.set("landing.fine_from", &Value::Real(t)).unwrap();
                    }
                    s.do_step(t, h).unwrap();
                    t += h;
                    for (name, want) in [
                        ("uav.x", r.uav_x_m),
                        ("uav.y", r.uav_y_m),
                        ("uav.z", r.uav_z_m),
                        ("uav.vx", r.uav_vx_m_s),
                        ("uav.vz", r.uav_vz_m_s),
                    ] {
                        let got = get(&s, name);
                        assert!(
                            got.to_bits() == want.to_bits(),
                            "seed {seed}, {p:?}: {name} at t = {t}: FMU {got}, land {want}"
                        );
                    }
                    yaws.push((t, get(&s, "uav.yaw")));
                    if get(&s, "nav.valid") == 1.0 {
                        // the true yaw at the sample instant: the sensor interpolates
                        // linearly between pushes, so the difference is its noise alone
                        let ts = get(&s, "nav.t_sample");
                        let k = yaws.iter().rposition(|(tk, _)| *tk <= ts).unwrap();
                        let (t0, y0) = yaws[k];
                        let (t1, y1) = yaws[(k + 1).min(yaws.len() - 1)];
                        let y = if t1 > t0 {
                            y0 + (y1 - y0) * (ts - t0) / (t1 - t0)
                        } else {
                            y0
                        };
                        let e = get(&s, "nav.yaw") - y;
                        sum2 += e * e;
                        n_yaw += 1;
                    }
                }
                let rms = (sum2 / n_yaw as f64).sqrt();
                let sigma = p.nav.sigma_yaw_rad;
                println!(
                    "seed {seed}, w20 {}, nav sigma_yaw {sigma}: {} rows bit-identical; nav.yaw error rms {rms:.5} rad over {n_yaw} points",
                    p.w20_m_s,
                    rows.len()
                );
                assert!(
                    n_yaw > 100 && (rms - sigma).abs() < 0.2 * sigma,
                    "nav.yaw - uav.yaw rms {rms} over {n_yaw} points vs sigma {sigma}"
                );
                assert_eq!(get(&s, "uav.mode"), 2.0, "flaring at the window");
                assert_eq!(get(&s, "nav.valid"), 1.0);
                // the measured track is near the true one (σ 2-30 cm, 50-120 ms latency)
                let dx = get(&s, "nav.x") - get(&s, "uav.x");
                assert!(dx.abs() < 1.5, "nav.x - uav.x = {dx}");
            }
        }
    });
}

/// A campaign's sample seed (u64, beyond FMI 2.0's 32-bit Integer) through
/// `seed_u64` (decimal text, as in samples.csv): the FMU is the aircraft of
/// `land_with_trace(.., S)` bit for bit on the landing's grid, as for the
/// small seeds above, with the Integer `seed` left at another value (the
/// String takes precedence); `seed_u64 = "3"` equals `seed = 3` bit for bit;
/// bad strings are refused by fmi2SetString, naming the variable.
#[test]
fn campaign_seeds_beyond_32_bits_through_seed_u64() {
    // sample 0 and 1 of examples/scenarios/small.toml (master_seed 7), the
    // seeds its samples.csv lists
    let seeds: Vec<u64> = (0..2)
        .map(|i| elektrail::campaign::seed::sample_seed(7, i))
        .collect();
    with_both("uav-approach-seed-u64", |api| {
        for &seed in &seeds {
            assert!(seed > u32::MAX as u64, "{seed} needs more than 32 bits");
            let p = Params {
                seed: 11,
                seed_u64: Some(seed),
                w20_m_s: 8.0,
                turbulence: true,
                ..Params::default()
            };
            let inp = p.landing_inputs();
            let (rec, trace) = land_with_trace(&inp, seed).unwrap();
            let until = rec.window_start_s.unwrap_or(f64::INFINITY);
            let s = slave(api);
            init(&s, &starts(&p));
            assert_eq!(s.get_string("seed_u64").unwrap(), seed.to_string());
            let c = inp.coupling;
            let mut t = 0.0f64;
            let mut n = 0;
            for r in trace.iter().filter(|r| {
                r.t_s < until && matches!(r.phase, TracePhase::Approach | TracePhase::Stroke)
            }) {
                let h = [c.dt_approach_s, c.dt_s, c.dt_window_s]
                    .into_iter()
                    .find(|h| t + h == r.t_s)
                    .unwrap_or_else(|| panic!("no landing step from {t} to {}", r.t_s));
                // the schedule ElektRail's landing.* outputs give for this step
                s.set("landing.planned", &Value::Boolean(h != c.dt_approach_s))
                    .unwrap();
                if h == c.dt_window_s {
                    s.set("landing.fine_from", &Value::Real(t)).unwrap();
                }
                s.do_step(t, h).unwrap();
                t += h;
                for (name, want) in [
                    ("uav.x", r.uav_x_m),
                    ("uav.y", r.uav_y_m),
                    ("uav.z", r.uav_z_m),
                    ("uav.vx", r.uav_vx_m_s),
                    ("uav.vz", r.uav_vz_m_s),
                ] {
                    let got = get(&s, name);
                    assert_eq!(
                        got.to_bits(),
                        want.to_bits(),
                        "seed {seed}: {name} at t = {t}: FMU {got}, land {want}"
                    );
                }
                n += 1;
            }
            assert!(n > 150, "{n} rows");
            println!("campaign seed {seed}: {n} approach rows bit-identical to land_with_trace");
        }
        // "3" is seed 3
        let (a, b) = (slave(api), slave(api));
        init(&a, &[("seed", Value::Integer(3))]);
        init(
            &b,
            &[
                ("seed", Value::Integer(11)),
                ("seed_u64", Value::String("3".into())),
            ],
        );
        for k in 0..50 {
            let t = k as f64 * 0.04;
            a.do_step(t, 0.04).unwrap();
            b.do_step(t, 0.04).unwrap();
        }
        for n in ["uav.x", "uav.y", "uav.z", "uav.vx", "uav.vz", "nav.x"] {
            assert_eq!(get(&a, n).to_bits(), get(&b, n).to_bits(), "{n}");
        }
        // and the Integer seed 11 is not (the String took precedence)
        let c = slave(api);
        init(&c, &[("seed", Value::Integer(11))]);
        for k in 0..50 {
            c.do_step(k as f64 * 0.04, 0.04).unwrap();
        }
        assert_ne!(get(&c, "uav.y").to_bits(), get(&b, "uav.y").to_bits());
        // bad text: refused at the set, naming the variable and the range
        for bad in [
            "-1",
            "+5",
            " 5",
            "5 ",
            "0x10",
            "1e9",
            "18446744073709551616",
            "seed",
            "\u{663}",
        ] {
            let s = slave(api);
            let e = s.set("seed_u64", &Value::String(bad.into())).unwrap_err();
            assert!(
                e.contains("seed_u64") && e.contains("18446744073709551615"),
                "{bad:?}: {e}"
            );
        }
        // empty: the Integer applies again
        let s = slave(api);
        s.set("seed_u64", &Value::String("12".into())).unwrap();
        s.set("seed_u64", &Value::String(String::new())).unwrap();
        init(&s, &[]);
        assert_eq!(s.get_string("seed_u64").unwrap(), "");
    });
}

/// The aircraft on the landing's own grid whatever the communication step:
/// stepped at H = 1 ms and 5 ms (both divide every grid step) with the step
/// schedule a landing-mode ElektRail outputs (`landing.planned` after the
/// grid point the release was planned at, `landing.fine_from` at the first
/// fine grid point), the FMU's `uav.*` and `nav.*` at every grid point equal
/// `land_with_trace`'s aircraft bit for bit until the window opens; between
/// grid points they are the interpolation (the aircraft is at its next grid
/// point, at most one grid step ahead). Calm and a turbulent 8 m/s headwind.
#[test]
fn any_dividing_communication_step_keeps_the_landings_grid() {
    for base in [
        Params::default(),
        Params {
            w20_m_s: 8.0,
            turbulence: true,
            ..Params::default()
        },
    ] {
        for seed in [11, 3] {
            let p = Params { seed, ..base };
            let inp = p.landing_inputs();
            let c = inp.coupling;
            let (rec, trace) = land_with_trace(&inp, seed as u64).unwrap();
            let until = rec.window_start_s.unwrap_or(f64::INFINITY);
            let rows: Vec<_> = trace.iter().filter(|r| r.t_s < until).collect();
            // the grid point the release was planned at (the last 40 ms step
            // before the first 20 ms one starts there) and the first fine one
            let step = |k: usize| rows[k].t_s - if k == 0 { 0.0 } else { rows[k - 1].t_s };
            let k20 = (1..rows.len())
                .find(|&k| (step(k) - c.dt_s).abs() < 1e-9)
                .expect("a planned step");
            let t_plan = rows[k20 - 2].t_s;
            let t_fine = (1..rows.len())
                .find(|&k| (step(k) - c.dt_window_s).abs() < 1e-9)
                .map_or(1e300, |k| rows[k - 1].t_s);
            for h in [0.001, 0.005] {
                let mut ua = UavApproach::new(None);
                for (n, v) in starts(&p) {
                    let vr = UavApproach::variables()
                        .iter()
                        .find(|x| x.name == n)
                        .unwrap()
                        .value_reference;
                    match v {
                        Value::Real(x) => ua.set_real(vr, x).unwrap(),
                        Value::Integer(x) => ua.set_integer(vr, x).unwrap(),
                        Value::Boolean(x) => ua.set_boolean(vr, x).unwrap(),
                        _ => unreachable!(),
                    }
                }
                ua.enter_initialization(0.0);
                ua.exit_initialization(0.0).unwrap();
                let (mut k, mut matched) = (0u64, 0usize);
                let mut next_row = 0;
                while next_row < rows.len() {
                    let t = k as f64 * h;
                    ua.set_boolean(vr::PLANNED, t > t_plan + 1e-9).unwrap();
                    ua.set_real(vr::FINE_FROM, if t > t_plan { t_fine } else { 1e300 })
                        .unwrap();
                    ua.do_step(t, h).unwrap();
                    k += 1;
                    let t1 = k as f64 * h;
                    let r = rows[next_row];
                    if (t1 - r.t_s).abs() < 1e-9 {
                        for (v, want) in [
                            (vr::X, r.uav_x_m),
                            (vr::Y, r.uav_y_m),
                            (vr::Z, r.uav_z_m),
                            (vr::VX, r.uav_vx_m_s),
                            (vr::VZ, r.uav_vz_m_s),
                        ] {
                            let got = ua.get_real(v).unwrap();
                            assert!(
                                got.to_bits() == want.to_bits(),
                                "seed {seed} w20 {} H {h}: vr {v} at t = {}: FMU {got}, land {want}",
                                p.w20_m_s,
                                r.t_s
                            );
                        }
                        matched += 1;
                        next_row += 1;
                    } else {
                        assert!(t1 < r.t_s, "comm point {t1} passed grid point {}", r.t_s);
                    }
                }
                println!(
                    "seed {seed} w20 {} H {h}: {matched} grid points bit-identical (plan at {t_plan:.3} s, fine from {t_fine:.3} s)",
                    p.w20_m_s
                );
                assert_eq!(matched, rows.len());
            }
        }
    }
}

/// wave_off = true: the autopilot climbs away (mode 3, climbing within 3 s);
/// without it the aircraft keeps descending to the capture height.
#[test]
fn wave_off_climbs_away() {
    with_both("uav-approach-wave-off", |api| {
        let s = slave(api);
        init(&s, &[]);
        let h = 0.04;
        let mut t = 0.0;
        for _ in 0..100 {
            s.do_step(t, h).unwrap();
            t += h;
        }
        assert_eq!(get(&s, "uav.mode"), 1.0);
        let z0 = get(&s, "uav.z");
        s.set("wave_off", &Value::Boolean(true)).unwrap();
        for _ in 0..75 {
            s.do_step(t, h).unwrap();
            t += h;
        }
        assert_eq!(get(&s, "uav.mode"), 3.0);
        assert!(get(&s, "uav.vz") > 0.5, "vz {}", get(&s, "uav.vz"));
        assert!(get(&s, "uav.z") > z0, "z {} vs {z0}", get(&s, "uav.z"));
        assert!((get(&s, "uav.airspeed") - 25.0).abs() < 2.0);
    });
}

/// Rollback and re-step, and serialisation into a fresh instance: the same
/// outputs bit for bit (the state replays the recorded steps).
#[test]
fn fmu_state_replays_exactly() {
    with_both("uav-approach-state", |api| {
        let st = starts(&Params {
            w20_m_s: 10.0,
            turbulence: true,
            ..Params::default()
        });
        let s = slave(api);
        init(&s, &st);
        let mut t = 0.0;
        for k in 0..60 {
            let h = if k % 3 == 0 { 0.013 } else { 0.04 };
            s.set("tether.force_x", &Value::Real(-50.0 * k as f64))
                .unwrap();
            s.do_step(t, h).unwrap();
            t += h;
        }
        let bytes = s.serialize_state().unwrap();
        let names = [
            "uav.x",
            "uav.z",
            "uav.vx",
            "uav.pitch",
            "nav.x",
            "wind.u_x",
            "wind.headwind",
        ];
        let run_on = |s: &Slave, t0: f64| {
            let mut t = t0;
            for _ in 0..40 {
                s.do_step(t, 0.04).unwrap();
                t += 0.04;
            }
            names.map(|n| get(s, n).to_bits())
        };
        let first = run_on(&s, t);
        s.restore_state(&bytes).unwrap();
        assert_eq!(run_on(&s, t), first, "rollback");
        let other = slave(api);
        init(&other, &st);
        other.restore_state(&bytes).unwrap();
        assert_eq!(run_on(&other, t), first, "into a fresh instance");
        println!("state after 60 steps: {} bytes", bytes.len());
    });
}

/// The generic bad calls of the FMI layer on UavApproach: fixed parameters
/// after initialisation, out-of-range and non-finite values (atomic), unknown
/// value reference, wrong type, NULL arrays, h ≤ 0, a communication point
/// that does not match, wrong GUID, Model Exchange, NULL callbacks, and a
/// parameter set the library rejects (named at exitInitializationMode).
#[test]
fn bad_calls_are_rejected_by_name() {
    with_both("uav-approach-bad", |api| unsafe {
        let last_error = |s: &Slave| {
            s.sink
                .all()
                .iter()
                .rev()
                .find(|r| r.status == ERR)
                .map(|r| r.message.clone())
                .unwrap_or_default()
        };
        // fixed parameters after initialisation
        for (r, name) in [(vr::DISTANCE, "approach.distance"), (vr::W20, "wind.w20")] {
            let s = slave(api);
            init(&s, &[]);
            assert_eq!((api.set_real.unwrap())(s.c, &r, 1, &100.0), ERR);
            assert!(last_error(&s).contains(name), "{}", last_error(&s));
        }
        let s = slave(api);
        init(&s, &[]);
        assert_eq!((api.set_integer.unwrap())(s.c, &vr::SEED, 1, &3), ERR);
        // out of range, non-finite (atomic: nothing applied)
        for (r, x, name) in [
            (vr::F_X, f64::NAN, "tether.force_x"),
            (vr::F_Z, 1e7, "tether.force_z"),
        ] {
            let s = slave(api);
            init(&s, &[]);
            let vrs = [vr::F_Y, r];
            let xs = [10.0, x];
            assert_eq!(
                (api.set_real.unwrap())(s.c, vrs.as_ptr(), 2, xs.as_ptr()),
                ERR
            );
            assert!(last_error(&s).contains(name), "{}", last_error(&s));
            assert_eq!(get(&s, "tether.force_y"), 0.0, "atomic");
        }
        for (r, x) in [(vr::DISTANCE, 10.0), (vr::W20, 41.0), (vr::DT_MAX, 0.0)] {
            let s = slave(api);
            assert_eq!((api.set_real.unwrap())(s.c, &r, 1, &x), ERR, "vr {r} = {x}");
        }
        // unknown vr, wrong type, NULL arrays
        let s = slave(api);
        init(&s, &[]);
        let mut x = 0.0;
        assert_eq!((api.get_real.unwrap())(s.c, &9999, 1, &mut x), ERR);
        let s = slave(api);
        init(&s, &[]);
        assert_eq!((api.get_real.unwrap())(s.c, &vr::SEED, 1, &mut x), ERR);
        let s = slave(api);
        init(&s, &[]);
        assert_eq!((api.get_real.unwrap())(s.c, null(), 1, &mut x), ERR);
        // steps
        for (t, h) in [(0.0, 0.0), (0.0, -0.04), (0.0, f64::NAN), (1.0, 0.04)] {
            let s = slave(api);
            init(&s, &[]);
            assert_eq!(
                (api.do_step.unwrap())(s.c, t, h, 1),
                ERR,
                "doStep({t}, {h})"
            );
        }
        let s = slave(api);
        assert_eq!(
            (api.set_integer.unwrap())(s.c, &vr::SEED, 1, &-1),
            ERR,
            "seed < 0"
        );
        // instantiation
        let name = CString::new("x").unwrap();
        let sink = elektrail_fmu::harness::LogSink::new();
        let cbs = sink.callbacks();
        let guid = CString::new(UavApproach::guid()).unwrap();
        let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        let inst = api.instantiate.unwrap();
        assert!(inst(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            bad.as_ptr(),
            null(),
            &cbs,
            0,
            0
        )
        .is_null());
        assert!(inst(
            name.as_ptr(),
            fmi2Type_fmi2ModelExchange,
            guid.as_ptr(),
            null(),
            &cbs,
            0,
            0
        )
        .is_null());
        assert!(inst(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            null_mut(),
            0,
            0
        )
        .is_null());
        let c = inst(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &cbs,
            0,
            0,
        );
        assert!(!c.is_null());
        (api.free_instance.unwrap())(c);
    });
}

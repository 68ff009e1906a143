//! Robustness properties of both FMUs (issue 7), explored with proptest and
//! kept in CI at a modest case count (`PROPTEST_CASES` raises it):
//!
//! - any parameter set inside the declared [min, max], any communication-step
//!   sequence: every FMI call returns a valid status (OK or Error, never Fatal)
//!   within a time bound, outputs read after an OK are finite;
//! - mutated serialized states: rejected, or accepted and then stepped under
//!   the same guarantees;
//! - the "Found" cases 1 and 3 as named regression tests (2 and 5 are
//!   in tests/states.rs, 4 in tests/fmpy.rs).
//!
//! Runs in-process (the same generic layer and model code as the .so); the
//! packaged .so is exercised by the named cases.
mod common;

use std::time::{Duration, Instant};

use elektrail_fmu::harness::{Fmi2Api, Slave, Value};
use elektrail_fmu::models::elektrail::ElektRail;
use elektrail_fmu::models::platform_motion::PlatformMotion;
use elektrail_fmu::sys::{self, fmi2Status};
use elektrail_fmu::variables::{Causality, VarType};
use elektrail_fmu::{CoSimModel, Variable};
use proptest::prelude::*;
use sha2::Digest;

const OK: fmi2Status = sys::fmi2Status_fmi2OK;
const ERR: fmi2Status = sys::fmi2Status_fmi2Error;
/// Wall-clock bound of any one FMI call [s]: generous for a loaded 2-core
/// machine; the work guard bounds a call at ~2·10⁶ RK steps (≈ 2–4 s).
const CALL_BOUND: Duration = Duration::from_secs(20);

/// The slowest call seen so far (printed by [`explore`]).
static SLOWEST: std::sync::Mutex<(Duration, String)> =
    std::sync::Mutex::new((Duration::ZERO, String::new()));

/// Peak resident set size of this process [kB] (Linux).
fn peak_rss_kb() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Memory bound of the whole test process [kB]: far below what one runaway
/// call used to take (4.8 GB, issue 7).
const PEAK_RSS_BOUND_KB: u64 = 1_500_000;

fn cases(n: u32) -> ProptestConfig {
    let n = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(n);
    ProptestConfig {
        cases: n,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// Time one FMI call and check its status is OK or Error.
fn timed(what: &str, f: impl FnOnce() -> fmi2Status) -> Result<fmi2Status, TestCaseError> {
    let t = Instant::now();
    let st = f();
    let dt = t.elapsed();
    let mut m = SLOWEST.lock().unwrap();
    if dt > m.0 {
        *m = (dt, what.to_string());
    }
    drop(m);
    prop_assert!(dt < CALL_BOUND, "{what} took {dt:?}");
    prop_assert!(st == OK || st == ERR, "{what} returned status {st}");
    Ok(st)
}

/// A value inside the declared range of `v`: a bound, the start value, or a
/// log-uniform draw (unbounded maxima are explored up to 10⁴ × max(start, 1)).
fn value_in_range(v: &'static Variable) -> BoxedStrategy<f64> {
    let start = match v.start {
        Some(elektrail_fmu::Start::Real(x)) => x,
        Some(elektrail_fmu::Start::Integer(i)) => f64::from(i),
        _ => 0.0,
    };
    let lo = v.min.unwrap_or(-1e4 * start.abs().max(1.0));
    let hi = v.max.unwrap_or(1e4 * start.abs().max(1.0));
    let int = v.ty == VarType::Integer;
    let draw = (0.0f64..=1.0).prop_map(move |u| {
        let x = if lo > 0.0 {
            (lo.max(1e-12).ln() + u * (hi.ln() - lo.max(1e-12).ln())).exp()
        } else {
            lo + u * (hi - lo)
        };
        x.clamp(lo, hi)
    });
    let s = prop_oneof![
        1 => Just(lo),
        1 => Just(hi),
        2 => Just(start.clamp(lo, hi)),
        // near the start value: the region where runs complete
        4 => (0.3f64..=1.7).prop_map(move |k| (start * k).clamp(lo, hi)),
        2 => draw,
    ];
    if int {
        s.prop_map(|x| x.round()).boxed()
    } else {
        s.boxed()
    }
}

/// One value per Real/Integer parameter of `M`, inside its declared range
/// (String parameters, e.g. the u64 seeds, have no range; their bad values
/// are in platform_motion.rs / uav_approach.rs).
fn parameter_set<M: CoSimModel>() -> impl Strategy<Value = Vec<(&'static Variable, f64)>> {
    let vars: Vec<&'static Variable> = M::variables()
        .iter()
        .filter(|v| {
            v.causality == Causality::Parameter && matches!(v.ty, VarType::Real | VarType::Integer)
        })
        .collect();
    let strategies: Vec<_> = vars.iter().map(|v| value_in_range(v)).collect();
    strategies.prop_map(move |xs| vars.iter().copied().zip(xs).collect())
}

fn set_value(s: &Slave, v: &Variable, x: f64) -> fmi2Status {
    let r = v.value_reference;
    unsafe {
        match v.ty {
            VarType::Real => (s.api.set_real.unwrap())(s.c, &r, 1, &x),
            _ => {
                let i = x as i32;
                (s.api.set_integer.unwrap())(s.c, &r, 1, &i)
            }
        }
    }
}

/// Every Real/Integer/Boolean output and calculated parameter of `M`.
fn read_outputs<M: CoSimModel>(s: &Slave) -> Result<(), TestCaseError> {
    for v in M::variables() {
        if !matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        ) {
            continue;
        }
        let x = s.get_f64(v.name);
        prop_assert!(x.is_ok(), "get {}: {:?}", v.name, x);
        let x = x.unwrap();
        prop_assert!(x.is_finite(), "{} = {x}", v.name);
    }
    Ok(())
}

fn init(s: &Slave, t0: f64) -> Result<fmi2Status, TestCaseError> {
    let api = s.api;
    let st = timed("fmi2SetupExperiment", || unsafe {
        (api.setup_experiment.unwrap())(s.c, 0, 0.0, t0, 0, 0.0)
    })?;
    prop_assert_eq!(st, OK);
    timed("fmi2EnterInitializationMode", || unsafe {
        (api.enter_initialization_mode.unwrap())(s.c)
    })?;
    timed("fmi2ExitInitializationMode", || unsafe {
        (api.exit_initialization_mode.unwrap())(s.c)
    })
}

/// Step with `steps` from `t0`; stop at the first Error. Returns the end time.
fn step_all<M: CoSimModel>(s: &Slave, t0: f64, steps: &[f64]) -> Result<f64, TestCaseError> {
    let mut t = t0;
    for &h in steps {
        let st = timed("fmi2DoStep", || unsafe {
            (s.api.do_step.unwrap())(s.c, t, h, 1)
        })?;
        if st != OK {
            break;
        }
        t += h;
        read_outputs::<M>(s)?;
    }
    Ok(t)
}

fn instantiate<M: CoSimModel>(api: &Fmi2Api) -> Slave<'_> {
    Slave::instantiate(api, M::variables(), &M::guid(), None, "prop").unwrap()
}

/// Communication steps: a mix of tiny, ordinary and long steps.
fn steps(max_n: usize) -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(
        prop_oneof![
            1 => 1e-6f64..1e-3,
            4 => 1e-3f64..0.05,
            1 => 0.05f64..1.5,
        ],
        1..max_n,
    )
}

/// Run `test` on `cases` draws of `strategy`; `test` returns a label counted
/// in the printed statistics (so a suite that only ever exercises the error
/// path is visible, and asserted against).
fn explore<S: Strategy>(
    name: &str,
    n: u32,
    strategy: S,
    test: impl Fn(S::Value) -> Result<&'static str, TestCaseError>,
) -> std::collections::BTreeMap<&'static str, usize> {
    use std::cell::RefCell;
    let counts = RefCell::new(std::collections::BTreeMap::new());
    let mut runner = proptest::test_runner::TestRunner::new(cases(n));
    let t = Instant::now();
    let r = runner.run(&strategy, |v| {
        let label = test(v)?;
        *counts.borrow_mut().entry(label).or_insert(0) += 1;
        Ok(())
    });
    if let Err(e) = r {
        panic!("{name}: {e}");
    }
    let counts = counts.into_inner();
    let slowest = SLOWEST.lock().unwrap().clone();
    let rss = peak_rss_kb();
    println!(
        "{name}: {counts:?} in {:?}; slowest call so far {:?} ({}); peak RSS {rss:?} kB",
        t.elapsed(),
        slowest.0,
        slowest.1
    );
    if let Some(kb) = rss {
        assert!(kb < PEAK_RSS_BOUND_KB, "peak RSS {kb} kB");
    }
    counts
}

/// ElektRail: parameters anywhere in the declared ranges, random steps and
/// start times.
#[test]
fn elektrail_any_declared_parameters_and_steps() {
    let strategy = (
        parameter_set::<ElektRail>(),
        steps(40),
        prop_oneof![Just(0.0), -100.0f64..100.0],
    );
    let counts = explore(
        "ElektRail parameters",
        120,
        strategy,
        |(params, steps, t0)| {
            let api = Fmi2Api::in_process::<ElektRail>();
            let s = instantiate::<ElektRail>(&api);
            for (v, x) in &params {
                let st = timed(v.name, || set_value(&s, v, *x))?;
                prop_assert_eq!(
                    st,
                    OK,
                    "{} = {} is inside the declared range: {:?}",
                    v.name,
                    x,
                    s.sink.all()
                );
            }
            if init(&s, t0)? != OK {
                // Rejected: the log names why, at exitInitializationMode.
                let log = s.sink.all();
                prop_assert!(
                    log.iter().any(
                        |r| r.status == ERR && r.message.contains("fmi2ExitInitializationMode")
                    ),
                    "{log:?}"
                );
                return Ok("rejected at exitInitializationMode");
            }
            read_outputs::<ElektRail>(&s)?;
            let t = step_all::<ElektRail>(&s, t0, &steps)?;
            let phase = s.get_f64("phase").unwrap();
            Ok(if t < t0 + steps.iter().sum::<f64>() - 1e-9 {
                let log = s.sink.all();
                let e = log.iter().rev().find(|r| r.status == ERR);
                println!("fmi2DoStep error: {:?}", e.map(|r| &r.message));
                "fmi2DoStep error"
            } else if phase == 6.0 {
                "stepped to the stop"
            } else if phase == 7.0 {
                "stepped, run failed (phase 7)"
            } else {
                "stepped, still moving"
            })
        },
    );
    let stepped: usize = counts
        .iter()
        .filter(|(k, _)| k.starts_with("stepped"))
        .map(|(_, n)| n)
        .sum();
    assert!(
        stepped * 5 >= counts.values().sum::<usize>(),
        "too few cases reach the stepping: {counts:?}"
    );
}

/// PlatformMotion: parameters anywhere in the declared ranges, random steps.
#[test]
fn platform_motion_any_declared_parameters_and_steps() {
    let counts = explore(
        "PlatformMotion parameters",
        60,
        (parameter_set::<PlatformMotion>(), steps(12)),
        |(params, steps)| {
            let api = Fmi2Api::in_process::<PlatformMotion>();
            let s = instantiate::<PlatformMotion>(&api);
            for (v, x) in &params {
                let st = timed(v.name, || set_value(&s, v, *x))?;
                prop_assert_eq!(st, OK, "{} = {}", v.name, x);
            }
            if init(&s, 0.0)? != OK {
                return Ok("rejected at exitInitializationMode");
            }
            read_outputs::<PlatformMotion>(&s)?;
            step_all::<PlatformMotion>(&s, 0.0, &steps)?;
            Ok("stepped")
        },
    );
    assert!(
        counts.get("stepped").copied().unwrap_or(0) > 0,
        "{counts:?}"
    );
}

/// Mutated serialized states (1–4 bytes): without a valid checksum always
/// rejected; resealed (as a deliberate edit would be) rejected, or accepted
/// and then stepped with valid statuses, finite outputs, bounded time.
#[test]
fn mutated_states_are_rejected_or_safe() {
    let strategy = (
        0.0f64..3.0,
        proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..5),
        any::<bool>(),
        1i32..=2,
    );
    let counts = explore(
        "mutated states",
        150,
        strategy,
        |(t_save, edits, reseal, operation)| {
            let api = Fmi2Api::in_process::<ElektRail>();
            let s = instantiate::<ElektRail>(&api);
            s.set("operation", &Value::Integer(operation)).unwrap();
            prop_assert_eq!(init(&s, 0.0)?, OK);
            let n = (t_save / 0.01) as usize;
            for k in 0..n {
                s.do_step(k as f64 * 0.01, 0.01).unwrap();
            }
            let good = s.serialize_state().unwrap();
            let mut bad = good.clone();
            for (i, b) in &edits {
                let i = i.index(bad.len());
                bad[i] ^= b | 1;
            }
            if reseal {
                let m = bad.len() - 32;
                let sum: [u8; 32] = sha2::Sha256::digest(&bad[..m]).into();
                bad[m..].copy_from_slice(&sum);
            }
            let other = instantiate::<ElektRail>(&api);
            other.set("operation", &Value::Integer(operation)).unwrap();
            let t = Instant::now();
            let r = other.restore_state(&bad);
            prop_assert!(t.elapsed() < CALL_BOUND);
            match r {
                Err(e) => {
                    prop_assert!(e.contains("returned status 3"), "{e}");
                    if !reseal {
                        prop_assert!(
                            e.contains("checksum") || e.contains("header") || e.contains("version"),
                            "{e}"
                        );
                        return Ok("not resealed: rejected");
                    }
                    Ok("resealed: rejected")
                }
                Ok(()) => {
                    prop_assert!(reseal, "a changed byte passed the checksum");
                    read_outputs::<ElektRail>(&other)?;
                    // Step on from the restored clock (found by trying the 10 ms grid).
                    let mut tc = f64::NAN;
                    for k in 0..400 {
                        let tk = k as f64 * 0.01;
                        let st = unsafe { (api.do_step.unwrap())(other.c, tk, 0.01, 1) };
                        if st == OK {
                            tc = tk;
                            break;
                        }
                    }
                    if tc.is_finite() {
                        step_all::<ElektRail>(&other, tc + 0.01, &[0.01; 30])?;
                    }
                    Ok("resealed: accepted, stepped")
                }
            }
        },
    );
    assert!(counts.contains_key("not resealed: rejected"), "{counts:?}");
}

/// Found 1: `F_m = 0` with automatic rail sizing made exitInitializationMode
/// loop and allocate until the host died; now fmi2Error names the phase, in
/// well under a second, through the packaged ElektRail.so.
#[test]
fn found_1_f_m_zero_fails_exit_initialization_promptly() {
    let so = common::extracted_model_so("ElektRail", "elektrail-robustness");
    let lib = unsafe { Fmi2Api::load(&so) }.unwrap();
    for f_m in [0.0, 5.0, 10.0] {
        let s = instantiate::<ElektRail>(&lib.api);
        s.set("F_m", &Value::Real(f_m)).unwrap();
        let t = Instant::now();
        let st = unsafe {
            (lib.api.setup_experiment.unwrap())(s.c, 0, 0.0, 0.0, 0, 0.0);
            (lib.api.enter_initialization_mode.unwrap())(s.c);
            (lib.api.exit_initialization_mode.unwrap())(s.c)
        };
        let dt = t.elapsed();
        assert_eq!(st, ERR, "F_m = {f_m}");
        assert!(dt < Duration::from_secs(5), "F_m = {f_m}: {dt:?}");
        let msg = s.sink.all().last().unwrap().message.clone();
        assert!(
            msg.contains("takeoff_acceleration") && msg.contains("not reached"),
            "{msg}"
        );
        println!("F_m = {f_m}: fmi2Error after {dt:?}: {msg}");
    }
}

/// Found 3: every declared bound is an accepted value. Each parameter at its
/// min and at its max (the others at their defaults) is accepted by fmi2Set*,
/// and exitInitializationMode never rejects it as out of range (it may still
/// fail on a cross-parameter rule or because the run is infeasible, named).
#[test]
fn found_3_every_declared_bound_is_accepted() {
    fn check<M: CoSimModel>() {
        let api = Fmi2Api::in_process::<M>();
        for v in M::variables() {
            if v.causality != Causality::Parameter || v.ty == VarType::Boolean {
                continue;
            }
            for x in [v.min, v.max].into_iter().flatten() {
                let s = instantiate::<M>(&api);
                assert_eq!(set_value(&s, v, x), OK, "{} = {x}", v.name);
                let st = unsafe {
                    (api.setup_experiment.unwrap())(s.c, 0, 0.0, 0.0, 0, 0.0);
                    (api.enter_initialization_mode.unwrap())(s.c);
                    (api.exit_initialization_mode.unwrap())(s.c)
                };
                if st != OK {
                    let msg = s.sink.all().last().unwrap().message.clone();
                    let own = format!("`{}` = ", v.name);
                    let own_pm = format!("parameter {} = ", v.name);
                    assert!(
                        !msg.contains(&own) && !msg.contains(&own_pm),
                        "{} = {x} is declared but rejected: {msg}",
                        v.name
                    );
                }
            }
        }
    }
    check::<ElektRail>();
    check::<PlatformMotion>();
}

/// Found 3: solver.rtol at its declared floor completes a landing and a
/// take-off (1.45e-14, inside the old min of 1e-14, underflowed).
#[test]
fn found_3_tolerance_floor_completes_both_operations() {
    let api = Fmi2Api::in_process::<ElektRail>();
    let floor = elektrail_model::ode::RTOL_MIN;
    for op in [1, 2] {
        let s = instantiate::<ElektRail>(&api);
        s.set("solver.rtol", &Value::Real(floor)).unwrap();
        s.set("operation", &Value::Integer(op)).unwrap();
        s.set("rail.x_br_i", &Value::Real(30.0)).unwrap();
        unsafe {
            (api.setup_experiment.unwrap())(s.c, 0, 0.0, 0.0, 0, 0.0);
            (api.enter_initialization_mode.unwrap())(s.c);
            assert_eq!((api.exit_initialization_mode.unwrap())(s.c), OK);
        }
        for k in 0..400 {
            s.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
        assert_eq!(s.get_f64("phase").unwrap(), 6.0, "operation {op} stopped");
    }
    let s = instantiate::<ElektRail>(&api);
    assert!(s.set("solver.rtol", &Value::Real(floor * 0.9)).is_err());
}

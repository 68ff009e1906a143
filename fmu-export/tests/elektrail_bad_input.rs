//! Bad input against ElektRail's C ABI (issue 3, item 4): the model-specific
//! cases (fixed parameters after initialisation, NaN/inf inputs, invalid
//! parameter values caught at fmi2ExitInitializationMode with the FMU variable
//! named, operation outside {1, 2, 3}, the gaps of its value-reference table,
//! inputs beyond their declared bounds). Every case runs against the generic
//! in-process functions and against the packaged ElektRail.so. The generic
//! bad-call suite (NULL and foreign components, instantiation and resource
//! URIs, NULL arrays, variability, atomic rejection, step size and
//! communication point, state machine, status queries, logging, FMU state,
//! independent instances) runs on ElektRail too: `bad_calls.rs`.
mod common;

use elektrail_fmu::harness::{Fmi2Api, Slave};
use elektrail_fmu::models::elektrail::{vr, ElektRail};
use elektrail_fmu::sys::*;
use std::ptr::{null, null_mut};

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERR: fmi2Status = fmi2Status_fmi2Error;

fn with_both(f: impl Fn(&Fmi2Api)) {
    common::with_both::<ElektRail>("elektrail-bad-input", f);
}

fn slave(api: &Fmi2Api) -> Slave<'_> {
    common::slave::<ElektRail>(api)
}

fn enter_init(api: &Fmi2Api, s: &Slave) {
    unsafe {
        assert_eq!(
            (api.setup_experiment.unwrap())(s.c, 0, 0.0, 0.0, 0, 0.0),
            OK
        );
        assert_eq!((api.enter_initialization_mode.unwrap())(s.c), OK);
    }
}

fn exit_init(api: &Fmi2Api, s: &Slave) -> fmi2Status {
    unsafe { (api.exit_initialization_mode.unwrap())(s.c) }
}

/// Instantiated -> StepComplete at t = 0 with the defaults (paper landing).
fn initialized(api: &Fmi2Api) -> Slave<'_> {
    let s = slave(api);
    enter_init(api, &s);
    assert_eq!(exit_init(api, &s), OK, "{:?}", s.sink.all());
    s
}

fn last_error(s: &Slave) -> String {
    let recs = s.sink.all();
    let r = recs
        .iter()
        .rev()
        .find(|r| r.status == ERR)
        .unwrap_or_else(|| panic!("no error logged: {recs:?}"));
    assert_eq!(r.instance, "inst");
    assert_eq!(r.category, "logStatusError");
    r.message.clone()
}

fn expect_err(s: &Slave, status: fmi2Status, needles: &[&str]) {
    assert_eq!(status, ERR, "expected fmi2Error for {needles:?}");
    let m = last_error(s);
    for n in needles {
        assert!(m.contains(n), "log '{m}' should contain '{n}'");
    }
}

fn get_real(api: &Fmi2Api, s: &Slave, r: u32) -> f64 {
    let mut x = f64::NAN;
    assert_eq!(unsafe { (api.get_real.unwrap())(s.c, &r, 1, &mut x) }, OK);
    x
}

fn set_real(api: &Fmi2Api, s: &Slave, r: u32, x: f64) -> fmi2Status {
    unsafe { (api.set_real.unwrap())(s.c, &r, 1, &x) }
}

fn set_integer(api: &Fmi2Api, s: &Slave, r: u32, x: i32) -> fmi2Status {
    unsafe { (api.set_integer.unwrap())(s.c, &r, 1, &x) }
}

fn do_step(api: &Fmi2Api, s: &Slave, t: f64, h: f64) -> fmi2Status {
    unsafe { (api.do_step.unwrap())(s.c, t, h, 1) }
}

#[test]
fn fixed_parameters_cannot_be_set_after_initialisation() {
    with_both(|api| {
        for (r, name) in [
            (vr::M_UAV, "m_uav"),
            (vr::V_SYNC, "v_sync"),
            (vr::RTOL, "solver.rtol"),
        ] {
            let s = initialized(api);
            let before = get_real(api, &s, r);
            expect_err(
                &s,
                set_real(api, &s, r, before * 1.1),
                &[
                    name,
                    "variability=Fixed",
                    "only inputs and tunable parameters",
                ],
            );
            assert_eq!(get_real(api, &s, r), before, "{name} unchanged");
        }
        for (r, name) in [(vr::OPERATION, "operation"), (vr::ACC_N_E, "bls_acc.n_e")] {
            let s = initialized(api);
            expect_err(&s, set_integer(api, &s, r, 2), &[name, "cannot be set"]);
        }
        // Inputs stay settable while stepping (Real and Boolean).
        let s = initialized(api);
        assert_eq!(set_real(api, &s, vr::PITCH, 0.01), OK);
        assert_eq!(set_real(api, &s, vr::MOTOR_CMD, 1000.0), OK);
        let on = 1;
        assert_eq!(
            unsafe { (api.set_boolean.unwrap())(s.c, &vr::MOTOR_EXTERNAL, 1, &on) },
            OK
        );
        assert_eq!(do_step(api, &s, 0.0, 0.01), OK);
        assert_eq!(get_real(api, &s, vr::MOTOR_FORCE), 1000.0);
        // Outputs are never settable.
        expect_err(
            &s,
            set_real(api, &s, vr::X, 1.0),
            &["carriage.x", "cannot be set"],
        );
    });
}

#[test]
fn non_finite_inputs_are_rejected_atomically() {
    with_both(|api| {
        for r in [
            vr::PITCH,
            vr::ACCEL_ALONG,
            vr::ACCEL_NORMAL,
            vr::HEADWIND,
            vr::MOTOR_CMD,
        ] {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let s = initialized(api);
                let vrs = [vr::HEADWIND, r];
                let vals = [3.0, bad];
                let st = unsafe { (api.set_real.unwrap())(s.c, vrs.as_ptr(), 2, vals.as_ptr()) };
                expect_err(&s, st, &["not finite"]);
                assert_eq!(get_real(api, &s, vr::HEADWIND), 0.0, "nothing applied");
                // The instance is in the error state: no more steps.
                assert_eq!(do_step(api, &s, 0.0, 0.01), ERR);
            }
        }
        // Non-finite parameters, before initialisation.
        let s = slave(api);
        expect_err(
            &s,
            set_real(api, &s, vr::M_UAV, f64::NAN),
            &["m_uav", "not finite"],
        );
    });
}

#[test]
fn invalid_parameters_fail_exit_initialization_naming_the_variable() {
    with_both(|api| {
        // Issue 7: the declared [min, max] is the accepted set. The "> 0"
        // bounds are declared as min = MIN_POSITIVE, so 0 is rejected by
        // fmi2SetReal already (naming the range) ...
        for (r, name) in [
            (vr::D, "'d'"),
            (vr::RHO_AIR, "rho_air"),
            (vr::G, "'g'"),
            (vr::V_SYNC, "v_sync"),
            (vr::E_I, "e_i"),
            (vr::E_MAX, "e_max"),
            (vr::A_MAX_UAV, "a_max_uav"),
            (vr::A_MAX_C, "a_max_carriage"),
        ] {
            let s = slave(api);
            expect_err(
                &s,
                set_real(api, &s, r, 0.0),
                &[name, "outside [2.2250738585072014e-308"],
            );
            // ... and the smallest declared value is accepted.
            let s = slave(api);
            assert_eq!(set_real(api, &s, r, f64::MIN_POSITIVE), OK, "{name}");
        }
        // Issue 13 leftovers (fix, item 5): the masses in [1, 1e4] kg and the
        // forces in [0, 1e5] N (assumed), declared as min/max
        for (r, name, lo, hi) in [
            (vr::M_C, "m_c", 1.0, 1e4),
            (vr::M_UAV, "m_uav", 1.0, 1e4),
            (vr::M_BT, "m_bt", 1.0, 1e4),
            (vr::F_M, "F_m", 0.0, 1e5),
            (vr::THRUST, "'T'", 0.0, 1e5),
            (vr::F_BR, "F_br", 0.0, 1e5),
            // session 7 (fix, item 4): the areas in [0, 1e3] m² and the
            // acceleration limits <= 1e3 m/s² (assumed)
            (vr::A_C, "A_c", 0.0, 1e3),
            (vr::A_UAV, "A_uav", 0.0, 1e3),
        ] {
            let range = format!("outside [{}, {}]", lo, hi);
            for bad in [lo - 1e-3, hi * (1.0 + 1e-9)] {
                let s = slave(api);
                expect_err(&s, set_real(api, &s, r, bad), &[name, range.as_str()]);
            }
            for ok in [lo, hi] {
                let s = slave(api);
                assert_eq!(set_real(api, &s, r, ok), OK, "{name} = {ok}");
            }
        }
        // b0 has a physical floor of 0.1 m (assumed), declared as min.
        for r in [vr::ACC_B0, vr::DEC_B0] {
            let s = slave(api);
            expect_err(
                &s,
                set_real(api, &s, r, 0.09),
                &["b0", "outside [0.1, 100]"],
            );
            let s = slave(api);
            assert_eq!(set_real(api, &s, r, 0.1), OK);
        }
        // Only the cross-parameter rules are left to exitInitializationMode:
        // fmi2Error leaves the instance in Error: no stepping until fmi2Reset.
        let s = slave(api);
        assert_eq!(set_real(api, &s, vr::E_MAX, 0.5), OK);
        enter_init(api, &s);
        expect_err(&s, exit_init(api, &s), &["`e_i` = 0.8", "e_max = 0.5"]);
        assert_eq!(do_step(api, &s, 0.0, 0.01), ERR);
        assert_eq!(unsafe { (api.reset.unwrap())(s.c) }, OK);
        enter_init(api, &s);
        assert_eq!(exit_init(api, &s), OK, "{:?}", s.sink.all());
        assert_eq!(do_step(api, &s, 0.0, 0.01), OK);
        // The upper bounds of the model's validation are declared as max in the
        // XML, so fmi2SetReal rejects them already (naming the range).
        for (r, x) in [
            (vr::RHO_AIR, 5.0),
            (vr::C_D_C, 11.0),
            (vr::D, 10.5),
            (vr::G, 31.0),
            (vr::V_SYNC, 201.0),
            (vr::T_SYNC, 61.0),
            (vr::ACC_B0, 101.0),
            (vr::E_MAX, 1.5),
            (vr::E_I, 1.01),
            (vr::RTOL, 9e-13),
            (vr::A_MAX_UAV, 1000.001),
            (vr::A_MAX_C, 1000.001),
        ] {
            let s = slave(api);
            expect_err(&s, set_real(api, &s, r, x), &["outside ["]);
        }
        // the acceleration limits' upper bound 1e3 m/s² (assumed) is accepted
        for r in [vr::A_MAX_UAV, vr::A_MAX_C] {
            let s = slave(api);
            assert_eq!(set_real(api, &s, r, 1e3), OK);
            enter_init(api, &s);
            assert_eq!(exit_init(api, &s), OK, "{:?}", s.sink.all());
        }
        // A user rail that leaves no room for the acceleration (x0 = 1 m).
        let s = slave(api);
        assert_eq!(set_real(api, &s, vr::X_BR_I, 0.5), OK);
        enter_init(api, &s);
        expect_err(&s, exit_init(api, &s), &["`rail.x_br_i` = 0.5"]);
    });
}

#[test]
fn operation_and_eom_form_outside_their_codes_are_rejected() {
    with_both(|api| {
        for bad in [0, 4, -1] {
            let s = slave(api);
            expect_err(
                &s,
                set_integer(api, &s, vr::OPERATION, bad),
                &["operation", "outside [1, 3]"],
            );
            let mut op = 0;
            unsafe { (api.get_integer.unwrap())(s.c, &vr::OPERATION, 1, &mut op) };
            assert_eq!(op, 1, "operation unchanged");
        }
        let s = slave(api);
        expect_err(
            &s,
            set_integer(api, &s, vr::EOM_FORM, 3),
            &["eom_form", "outside [1, 2]"],
        );
        let s = slave(api);
        expect_err(
            &s,
            set_integer(api, &s, vr::DEC_N_E, 0),
            &["bls_dec.n_e", "outside [1, 1000]"],
        );
        // Take-off is accepted and starts with the UAV on.
        let s = slave(api);
        assert_eq!(set_integer(api, &s, vr::OPERATION, 2), OK);
        enter_init(api, &s);
        assert_eq!(exit_init(api, &s), OK);
        let mut b = 0;
        unsafe { (api.get_boolean.unwrap())(s.c, &vr::UAV_ATTACHED, 1, &mut b) };
        assert_eq!(b, 1);
    });
}

#[test]
fn unknown_references_null_pointers_and_wrong_types() {
    with_both(|api| unsafe {
        let mut x = 0.0;
        let mut i = 0;
        for r in [0u32, 32, 46, 999, u32::MAX] {
            let s = initialized(api);
            expect_err(
                &s,
                (api.get_real.unwrap())(s.c, &r, 1, &mut x),
                &[&format!("unknown value reference {r}")],
            );
        }
        let s = initialized(api);
        expect_err(
            &s,
            set_real(api, &s, 12345, 1.0),
            &["unknown value reference 12345"],
        );
        let s = initialized(api);
        expect_err(
            &s,
            (api.get_integer.unwrap())(s.c, &vr::X, 1, &mut i),
            &["not Integer"],
        );
        let s = initialized(api);
        expect_err(
            &s,
            (api.get_real.unwrap())(s.c, &vr::PHASE, 1, &mut x),
            &["not Real"],
        );
        let s = initialized(api);
        expect_err(
            &s,
            (api.get_real.unwrap())(s.c, null(), 1, &mut x),
            &["vr[] is NULL"],
        );
        let s = initialized(api);
        expect_err(
            &s,
            (api.get_real.unwrap())(s.c, &vr::X, 1, null_mut()),
            &["value[] is NULL"],
        );
        let s = initialized(api);
        expect_err(
            &s,
            (api.set_real.unwrap())(s.c, &vr::PITCH, 1, null()),
            &["value[] is NULL"],
        );
        // NULL component: fmi2Error, nobody to tell.
        assert_eq!((api.do_step.unwrap())(null_mut(), 0.0, 0.1, 1), ERR);
        assert_eq!((api.get_real.unwrap())(null_mut(), &vr::X, 1, &mut x), ERR);
    });
}

/// Inputs outside their declared (assumed) bounds are rejected by name: a
/// headwind of 1.8e159 m/s (found by `mutated_states_are_rejected_or_safe` in a
/// resealed state) made the drag infinite and `carriage.a` read −inf.
#[test]
fn inputs_beyond_their_declared_bounds_are_rejected() {
    with_both(|api| {
        for (r, name, bad, ok) in [
            (vr::HEADWIND, "wind.headwind", 1.757388200993436e159, 100.0),
            (vr::HEADWIND, "wind.headwind", -100.5, -100.0),
            (vr::PITCH, "deck.pitch", 1.6, -1.5),
            (vr::ACCEL_ALONG, "deck.accel_along", 1e6, 1000.0),
            (vr::ACCEL_NORMAL, "deck.accel_normal", -1001.0, -1000.0),
        ] {
            let s = initialized(api);
            expect_err(&s, set_real(api, &s, r, bad), &[name]);
            let s = initialized(api);
            assert_eq!(set_real(api, &s, r, ok), OK, "{name} = {ok}");
        }
    });
}

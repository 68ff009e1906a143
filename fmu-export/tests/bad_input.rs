//! The Oscillator-only bad-input cases through the C ABI (in-process and the
//! packaged Oscillator.so): a panic inside the model becomes fmi2Fatal,
//! String variables round-trip, and logEvents reports the zero crossings
//! located inside a step. The generic bad-call suite runs on every FMU,
//! this test model included, in `bad_calls.rs` (`tests/common/bad_calls.rs`).
#![cfg(feature = "test-model")]
mod common;

use common::bad_calls::{self as suite, initialized, last_error, slave, Subject, Val};
use elektrail_fmu::harness::{Fmi2Api, Value};
use elektrail_fmu::models::oscillator::{vr, Oscillator};
use elektrail_fmu::sys::*;
use elektrail_fmu::CoSimModel;
use std::ffi::CString;

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERR: fmi2Status = fmi2Status_fmi2Error;
const FATAL: fmi2Status = fmi2Status_fmi2Fatal;

fn with_both(f: impl Fn(&Fmi2Api)) {
    let inproc = Fmi2Api::in_process::<Oscillator>();
    f(&inproc);
    let so = common::extracted_so("bad_input");
    let lib = unsafe { Fmi2Api::load(&so) }.unwrap();
    f(&lib.api);
}

/// The Oscillator as the suite describes it (only `vars`/`guid` are used here).
fn subject() -> Subject {
    Subject {
        vars: Oscillator::variables(),
        guid: Oscillator::guid,
        outputs: &[vr::X],
        int_outputs: &[],
        input: Some((vr::F, [0.3, -0.2])),
        bool_input: None,
        fixed: &[(vr::K, 9.0)],
        fixed_other: None,
        tunable: None,
        atomic: (true, vr::C, 0.7, vr::F, None),
        out_of_range: &[],
        invalid_at_exit: &[],
        h: 0.1,
        variant: (vr::K, Val::Real(25.0)),
    }
}

#[test]
fn panics_become_fatal() {
    let s = subject();
    with_both(|api| unsafe {
        let sl = slave(api, &s);
        sl.set("label", &Value::String("panic".into())).unwrap();
        assert_eq!((api.enter_initialization_mode.unwrap())(sl.c), OK);
        assert_eq!((api.exit_initialization_mode.unwrap())(sl.c), OK);
        assert_eq!((api.do_step.unwrap())(sl.c, 0.0, 0.1, 1), FATAL);
        let m = last_error(&sl);
        assert!(
            m.contains("panic") && m.contains("requested a panic"),
            "{m}"
        );
        let mut x = 0.0;
        assert_eq!(
            (api.get_real.unwrap())(sl.c, &vr::X, 1, &mut x),
            ERR,
            "fatal: nothing but FreeInstance"
        );
        assert_eq!((api.reset.unwrap())(sl.c), ERR);
        // FreeInstance in Drop must work
    });
}

/// logEvents on: the zero crossings located inside a step are reported
/// (the generic `debug_logging_categories` covers logCalls, all off, NULL
/// and unknown categories).
#[test]
fn event_logging_reports_zero_crossings() {
    let s = subject();
    with_both(|api| unsafe {
        let sl = initialized(api, &s);
        let ev = CString::new("logEvents").unwrap();
        let evs = [ev.as_ptr()];
        assert_eq!((api.do_step.unwrap())(sl.c, 0.0, 0.5, 1), OK);
        assert!(
            !sl.sink.take().iter().any(|r| r.category == "logEvents"),
            "logEvents is off"
        );
        assert_eq!(
            (api.set_debug_logging.unwrap())(sl.c, 1, 1, evs.as_ptr()),
            OK
        );
        assert_eq!((api.do_step.unwrap())(sl.c, 0.5, 1.0, 1), OK);
        let recs = sl.sink.take();
        assert!(
            recs.iter()
                .any(|r| r.category == "logEvents" && r.message.contains("crossed zero")),
            "{recs:?}"
        );
    });
}

#[test]
fn strings_round_trip() {
    let s = subject();
    with_both(|api| suite::strings_round_trip(api, vr::LABEL, &s, "héllo 100% \"x\""));
}

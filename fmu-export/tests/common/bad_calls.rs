//! The generic bad-call suite of the FMI layer, parameterised over the FMUs
//! (`tests/bad_calls.rs` runs it on Oscillator, ElektRail, PlatformMotion
//! and UavApproach; `bad_input.rs` keeps the Oscillator-only cases: panics,
//! strings, event logging). Each function takes the API (in-process or a
//! packaged .so) and a [`Subject`]: the few value references and values a
//! case needs. The assertions are those of the former per-model copies
//! (`bad_input.rs` for the Oscillator, `uav_approach_bad_input.rs`).
#![allow(dead_code)]

use elektrail_fmu::harness::{Fmi2Api, LogSink, Slave};
use elektrail_fmu::sys::*;
use elektrail_fmu::{Start, VarType, Variable};
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const ERR: fmi2Status = fmi2Status_fmi2Error;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const FATAL: fmi2Status = fmi2Status_fmi2Fatal;

/// A scalar value for a fixed parameter of any settable type.
#[derive(Clone, Copy, Debug)]
pub enum Val {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// What the generic cases need to know about one FMU.
pub struct Subject {
    pub vars: &'static [Variable],
    pub guid: fn() -> String,
    /// Real outputs compared bit for bit between runs.
    pub outputs: &'static [u32],
    /// Integer outputs compared too.
    pub int_outputs: &'static [u32],
    /// A Real input settable in every phase and two values `run` alternates
    /// it between, step by step (None: the FMU has no Real input).
    pub input: Option<(u32, [f64; 2])>,
    /// A Boolean input, settable after initialisation (None: none).
    pub bool_input: Option<u32>,
    /// Fixed Real parameters, with a valid value other than the start value.
    pub fixed: &'static [(u32, f64)],
    /// A fixed parameter of another type, refused after initialisation
    /// (a value to set).
    pub fixed_other: Option<(u32, Val)>,
    /// A tunable parameter settable after initialisation, with a value.
    pub tunable: Option<(u32, f64)>,
    /// Two Reals set in one call, the second bad: `(after initialisation?,
    /// first, a new value for it, second, a finite value outside the
    /// second's range if it has one)`. The first must keep its start value.
    pub atomic: (bool, u32, f64, u32, Option<f64>),
    /// Values outside the declared range, refused by fmi2Set* with the range.
    pub out_of_range: &'static [(u32, Val, &'static str)],
    /// Values inside the declared range refused at exitInitializationMode,
    /// with a needle of the message.
    pub invalid_at_exit: &'static [(u32, Val, &'static str)],
    /// A valid communication step [s].
    pub h: f64,
    /// A fixed parameter value that gives a different run (another instance).
    pub variant: (u32, Val),
}

impl Subject {
    fn var(&self, r: u32) -> &'static Variable {
        self.vars
            .iter()
            .find(|v| v.value_reference == r)
            .unwrap_or_else(|| panic!("no variable {r}"))
    }
    fn name(&self, r: u32) -> &'static str {
        self.var(r).name
    }
    fn start_real(&self, r: u32) -> f64 {
        match self.var(r).start {
            Some(Start::Real(x)) => x,
            s => panic!("{}: start {s:?}", self.name(r)),
        }
    }
    /// A Real output to probe with.
    fn probe(&self) -> u32 {
        self.outputs[0]
    }
}

pub fn slave<'a>(api: &'a Fmi2Api, s: &Subject) -> Slave<'a> {
    Slave::instantiate(api, s.vars, &(s.guid)(), None, "inst").unwrap()
}

/// Instantiated -> StepComplete at t = 0 with the defaults.
pub fn initialized<'a>(api: &'a Fmi2Api, s: &Subject) -> Slave<'a> {
    let sl = slave(api, s);
    init(api, &sl);
    sl
}

fn init(api: &Fmi2Api, s: &Slave) {
    unsafe {
        assert_eq!(
            (api.setup_experiment.unwrap())(s.c, 0, 0.0, 0.0, 0, 0.0),
            OK
        );
        assert_eq!((api.enter_initialization_mode.unwrap())(s.c), OK);
        assert_eq!(
            (api.exit_initialization_mode.unwrap())(s.c),
            OK,
            "{:?}",
            s.sink.all()
        );
    }
}

pub fn last_error(s: &Slave) -> String {
    let recs = s.sink.all();
    let r = recs
        .iter()
        .rev()
        .find(|r| r.status == ERR || r.status == FATAL)
        .unwrap_or_else(|| panic!("no error logged: {recs:?}"));
    assert_eq!(r.instance, "inst");
    assert!(
        r.category == "logStatusError" || r.category == "logStatusFatal",
        "{}",
        r.category
    );
    r.message.clone()
}

pub fn expect_err(s: &Slave, status: fmi2Status, needle: &str) {
    assert_eq!(status, ERR, "expected fmi2Error for '{needle}'");
    let m = last_error(s);
    assert!(m.contains(needle), "log '{m}' should contain '{needle}'");
}

pub fn get_real(api: &Fmi2Api, c: fmi2Component, r: u32) -> f64 {
    let mut x = f64::NAN;
    assert_eq!(unsafe { (api.get_real.unwrap())(c, &r, 1, &mut x) }, OK);
    x
}

pub fn set_real(api: &Fmi2Api, c: fmi2Component, r: u32, x: f64) -> fmi2Status {
    unsafe { (api.set_real.unwrap())(c, &r, 1, &x) }
}

fn set_val(api: &Fmi2Api, c: fmi2Component, r: u32, v: Val) -> fmi2Status {
    unsafe {
        match v {
            Val::Real(x) => (api.set_real.unwrap())(c, &r, 1, &x),
            Val::Integer(i) => (api.set_integer.unwrap())(c, &r, 1, &i),
            Val::Boolean(b) => (api.set_boolean.unwrap())(c, &r, 1, &(b as i32)),
        }
    }
}

/// The subject's outputs, as bits.
pub fn outputs(api: &Fmi2Api, c: fmi2Component, s: &Subject) -> Vec<u64> {
    let mut v = vec![0.0; s.outputs.len()];
    assert_eq!(
        unsafe { (api.get_real.unwrap())(c, s.outputs.as_ptr(), v.len(), v.as_mut_ptr()) },
        OK
    );
    let mut n = vec![0; s.int_outputs.len()];
    if !n.is_empty() {
        assert_eq!(
            unsafe {
                (api.get_integer.unwrap())(c, s.int_outputs.as_ptr(), n.len(), n.as_mut_ptr())
            },
            OK
        );
    }
    v.iter()
        .map(|x| x.to_bits())
        .chain(n.iter().map(|&i| i as u64))
        .collect()
}

/// Steps from `t0` (the input alternating, if any), the outputs after each.
pub fn run(api: &Fmi2Api, c: fmi2Component, s: &Subject, t0: f64, steps: &[f64]) -> Vec<Vec<u64>> {
    run_from(api, c, s, t0, 0, steps)
}

/// [`run`] whose first step is step number `k0` of the input's alternation.
fn run_from(
    api: &Fmi2Api,
    c: fmi2Component,
    s: &Subject,
    t0: f64,
    k0: usize,
    steps: &[f64],
) -> Vec<Vec<u64>> {
    let mut t = t0;
    let mut out = Vec::new();
    for (k, h) in steps.iter().enumerate() {
        if let Some((r, xs)) = s.input {
            assert_eq!(set_real(api, c, r, xs[(k0 + k) % 2]), OK);
        }
        let st = unsafe { (api.do_step.unwrap())(c, t, *h, 1) };
        assert_eq!(st, OK, "doStep({t}, {h})");
        t += h;
        out.push(outputs(api, c, s));
    }
    out
}

fn instantiate_raw(
    api: &Fmi2Api,
    name: Option<&str>,
    ty: fmi2Type,
    guid: Option<&str>,
    res: Option<&str>,
    cb: *const fmi2CallbackFunctions,
) -> fmi2Component {
    let name = name.map(|n| CString::new(n).unwrap());
    let guid = guid.map(|n| CString::new(n).unwrap());
    let res = res.map(|n| CString::new(n).unwrap());
    let p = |s: &Option<CString>| s.as_ref().map_or(null(), |s| s.as_ptr());
    unsafe { (api.instantiate.unwrap())(p(&name), ty, p(&guid), p(&res), cb, 0, 0) }
}

/// A NULL and a foreign (junk) component in all 34 functions: fmi2Error, no
/// crash; FreeInstance of them is a no-op.
pub fn null_and_foreign_components_everywhere(api: &Fmi2Api, s: &Subject) {
    let mut junk = [0u64; 64];
    for c in [null_mut(), junk.as_mut_ptr() as fmi2Component] {
        let r = s.probe();
        let (mut x, mut i) = (0.0, 0);
        let mut st = null_mut();
        let mut sz = 0usize;
        let mut p: fmi2String = null();
        let mut status = 0;
        unsafe {
            assert_eq!((api.set_debug_logging.unwrap())(c, 1, 0, null()), ERR);
            assert_eq!((api.setup_experiment.unwrap())(c, 0, 0.0, 0.0, 0, 0.0), ERR);
            assert_eq!((api.enter_initialization_mode.unwrap())(c), ERR);
            assert_eq!((api.exit_initialization_mode.unwrap())(c), ERR);
            assert_eq!((api.terminate.unwrap())(c), ERR);
            assert_eq!((api.reset.unwrap())(c), ERR);
            assert_eq!((api.get_real.unwrap())(c, &r, 1, &mut x), ERR);
            assert_eq!((api.get_integer.unwrap())(c, &r, 1, &mut i), ERR);
            assert_eq!((api.get_boolean.unwrap())(c, &r, 1, &mut i), ERR);
            assert_eq!((api.get_string.unwrap())(c, &r, 1, &mut p), ERR);
            assert_eq!((api.set_real.unwrap())(c, &r, 1, &x), ERR);
            assert_eq!((api.set_integer.unwrap())(c, &r, 1, &i), ERR);
            assert_eq!((api.set_boolean.unwrap())(c, &r, 1, &i), ERR);
            assert_eq!((api.set_string.unwrap())(c, &r, 1, &p), ERR);
            assert_eq!((api.get_fmu_state.unwrap())(c, &mut st), ERR);
            assert_eq!((api.set_fmu_state.unwrap())(c, st), ERR);
            assert_eq!((api.free_fmu_state.unwrap())(c, &mut st), ERR);
            assert_eq!(
                (api.serialized_fmu_state_size.unwrap())(c, st, &mut sz),
                ERR
            );
            assert_eq!(
                (api.serialize_fmu_state.unwrap())(c, st, null_mut(), 0),
                ERR
            );
            assert_eq!(
                (api.deserialize_fmu_state.unwrap())(c, null(), 0, &mut st),
                ERR
            );
            assert_eq!(
                (api.get_directional_derivative.unwrap())(c, &r, 1, &r, 1, &x, &mut x),
                ERR
            );
            assert_eq!(
                (api.set_real_input_derivatives.unwrap())(c, &r, 1, &i, &x),
                ERR
            );
            assert_eq!(
                (api.get_real_output_derivatives.unwrap())(c, &r, 1, &i, &mut x),
                ERR
            );
            assert_eq!((api.do_step.unwrap())(c, 0.0, 0.1, 1), ERR);
            assert_eq!((api.cancel_step.unwrap())(c), ERR);
            assert_eq!((api.get_status.unwrap())(c, 0, &mut status), ERR);
            assert_eq!((api.get_real_status.unwrap())(c, 2, &mut x), ERR);
            assert_eq!((api.get_integer_status.unwrap())(c, 0, &mut i), ERR);
            assert_eq!((api.get_boolean_status.unwrap())(c, 3, &mut i), ERR);
            assert_eq!((api.get_string_status.unwrap())(c, 1, &mut p), ERR);
            (api.free_instance.unwrap())(c); // a no-op, no crash
        }
    }
}

/// NULL callbacks or logger, wrong GUID, NULL GUID, Model Exchange, an
/// invalid fmuType, NULL or empty instance names, bad resource URIs: NULL
/// with the reason logged; valid URIs (and none) accepted.
pub fn instantiate_rejections_and_resource_uris(api: &Fmi2Api, s: &Subject) {
    let guid = (s.guid)();
    let g = Some(guid.as_str());
    let cs = fmi2Type_fmi2CoSimulation;
    // NULL callbacks / NULL logger: NULL, nobody to tell
    assert!(instantiate_raw(api, Some("i"), cs, g, None, null()).is_null());
    let sink = LogSink::new();
    let mut cb = sink.callbacks();
    cb.logger = None;
    assert!(instantiate_raw(api, Some("i"), cs, g, None, &cb).is_null());
    let cb = sink.callbacks();
    let reject = |name: Option<&str>, ty, guid: Option<&str>, res: Option<&str>, needle: &str| {
        sink.take();
        let c = instantiate_raw(api, name, ty, guid, res, &cb);
        assert!(c.is_null(), "{needle}");
        let recs = sink.take();
        assert!(
            recs.iter()
                .any(|r| r.status == ERR && r.message.contains(needle)),
            "{needle}: {recs:?}"
        );
    };
    reject(
        Some("i"),
        cs,
        Some("{00000000-0000-0000-0000-000000000000}"),
        None,
        "does not match",
    );
    reject(Some("i"), cs, None, None, "fmuGUID is NULL");
    reject(
        Some("i"),
        fmi2Type_fmi2ModelExchange,
        g,
        None,
        "fmi2ModelExchange",
    );
    reject(Some("i"), 7, g, None, "invalid value 7");
    reject(None, cs, g, None, "instanceName is NULL");
    reject(Some(""), cs, g, None, "instanceName is empty");
    reject(
        Some("i"),
        cs,
        g,
        Some("http://example.invalid/res"),
        "not a file: URI",
    );
    reject(
        Some("i"),
        cs,
        g,
        Some("file://server/share/res"),
        "remote host",
    );
    reject(Some("i"), cs, g, Some("file:relative/res"), "absolute path");
    reject(
        Some("i"),
        cs,
        g,
        Some("file:///tmp/bad%zz"),
        "percent-encoding",
    );
    for ok in [
        None,
        Some(""),
        Some("file:/tmp/some%20dir/resources"),
        Some("file:///tmp/some%20dir/resources/"),
        Some("file://localhost/tmp/r%C3%A9s"),
    ] {
        let c = instantiate_raw(api, Some("i"), cs, g, ok, &cb);
        assert!(!c.is_null(), "{ok:?}: {:?}", sink.take());
        unsafe { (api.free_instance.unwrap())(c) };
    }
}

/// NULL arrays (nvr = 0 with NULL is fine), a NULL string, unknown value
/// references, a Real read as Integer, NULL FMU-state pointers.
pub fn null_pointers_unknown_references_and_wrong_types(api: &Fmi2Api, s: &Subject) {
    unsafe {
        let sl = initialized(api, s);
        let r = s.probe();
        let mut x = 0.0;
        assert_eq!((api.get_real.unwrap())(sl.c, null(), 0, null_mut()), OK);
        assert_eq!((api.set_real.unwrap())(sl.c, null(), 0, null()), OK);
        expect_err(
            &sl,
            (api.get_real.unwrap())(sl.c, null(), 1, &mut x),
            "vr[] is NULL",
        );
        let sl = initialized(api, s);
        expect_err(
            &sl,
            (api.get_real.unwrap())(sl.c, &r, 1, null_mut()),
            "value[] is NULL",
        );
        // a Real settable now: the input, else (before initialisation) a parameter
        let (sl, settable) = match s.input {
            Some((i, _)) => (initialized(api, s), i),
            None => (slave(api, s), s.fixed[0].0),
        };
        expect_err(
            &sl,
            (api.set_real.unwrap())(sl.c, &settable, 1, null()),
            "value[] is NULL",
        );
        let sl = initialized(api, s);
        expect_err(
            &sl,
            (api.set_real.unwrap())(sl.c, null(), 1, &x),
            "vr[] is NULL",
        );
        if let Some(sv) = s.vars.iter().find(|v| v.ty == VarType::String) {
            let sl = slave(api, s);
            let p: fmi2String = null();
            expect_err(
                &sl,
                (api.set_string.unwrap())(sl.c, &sv.value_reference, 1, &p),
                "NULL",
            );
        }
        let sl = initialized(api, s);
        expect_err(
            &sl,
            (api.get_real.unwrap())(sl.c, &999, 1, &mut x),
            "unknown value reference 999",
        );
        let sl = initialized(api, s);
        expect_err(
            &sl,
            set_real(api, sl.c, 12345, 1.0),
            "unknown value reference 12345",
        );
        let sl = initialized(api, s);
        let mut i = 0;
        expect_err(
            &sl,
            (api.get_integer.unwrap())(sl.c, &r, 1, &mut i),
            "not Integer",
        );
        let sl = initialized(api, s);
        let mut st = null_mut();
        expect_err(&sl, (api.get_fmu_state.unwrap())(sl.c, null_mut()), "NULL");
        let sl = initialized(api, s);
        expect_err(&sl, (api.set_fmu_state.unwrap())(sl.c, null_mut()), "NULL");
        let sl = initialized(api, s);
        expect_err(&sl, (api.free_fmu_state.unwrap())(sl.c, null_mut()), "NULL");
        let sl = initialized(api, s);
        assert_eq!(
            (api.free_fmu_state.unwrap())(sl.c, &mut st),
            OK,
            "*state NULL is a no-op"
        );
        let mut sz = 0;
        expect_err(
            &sl,
            (api.serialized_fmu_state_size.unwrap())(sl.c, null_mut(), &mut sz),
            "NULL",
        );
        let sl = initialized(api, s);
        expect_err(
            &sl,
            (api.deserialize_fmu_state.unwrap())(sl.c, null(), 4, &mut st),
            "NULL",
        );
        let sl = initialized(api, s);
        expect_err(&sl, (api.get_status.unwrap())(sl.c, 0, null_mut()), "NULL");
    }
}

/// Fixed parameters and inputs settable before initialisation, outputs
/// never; after it every listed fixed parameter is refused (named, the
/// value unchanged) and so is the other-typed one; tunable parameters and
/// inputs are fine.
pub fn variability_rules(api: &Fmi2Api, s: &Subject) {
    let sl = slave(api, s);
    for &(r, x) in s.fixed {
        assert_eq!(set_real(api, sl.c, r, x), OK, "{}", s.name(r));
    }
    if let Some((r, xs)) = s.input {
        assert_eq!(set_real(api, sl.c, r, xs[0]), OK);
    }
    expect_err(&sl, set_real(api, sl.c, s.probe(), 1.0), "cannot be set");
    let sl = initialized(api, s);
    for &(r, x) in s.fixed {
        let before = get_real(api, sl.c, r);
        expect_err(
            &sl,
            set_real(api, sl.c, r, x),
            "only inputs and tunable parameters",
        );
        assert!(last_error(&sl).contains(s.name(r)));
        assert_eq!(get_real(api, sl.c, r).to_bits(), before.to_bits());
        // the refusal moved the instance to Error: recover for the next case
        unsafe {
            assert_eq!((api.reset.unwrap())(sl.c), OK);
            assert_eq!((api.enter_initialization_mode.unwrap())(sl.c), OK);
            assert_eq!((api.exit_initialization_mode.unwrap())(sl.c), OK);
        }
    }
    if let Some((r, v)) = s.fixed_other {
        let sl = initialized(api, s);
        expect_err(&sl, set_val(api, sl.c, r, v), s.name(r));
    }
    let sl = initialized(api, s);
    if let Some((r, x)) = s.tunable {
        assert_eq!(set_real(api, sl.c, r, x), OK);
    }
    if let Some((r, xs)) = s.input {
        assert_eq!(set_real(api, sl.c, r, xs[1]), OK);
    }
    if let Some(r) = s.bool_input {
        assert_eq!(
            set_val(api, sl.c, r, Val::Boolean(true)),
            OK,
            "{}",
            s.name(r)
        );
    }
}

/// NaN, ±∞ (and a finite value outside the range) as the second of two
/// values in one fmi2SetReal: refused, the first not applied; values
/// outside the declared ranges refused naming the range.
pub fn non_finite_and_out_of_range_values_are_rejected_atomically(api: &Fmi2Api, s: &Subject) {
    let (after_init, first, new, second, outside) = s.atomic;
    let start = s.start_real(first);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY]
        .into_iter()
        .chain(outside)
    {
        let sl = if after_init {
            initialized(api, s)
        } else {
            slave(api, s)
        };
        let vrs = [first, second];
        let vals = [new, bad];
        let st = unsafe { (api.set_real.unwrap())(sl.c, vrs.as_ptr(), 2, vals.as_ptr()) };
        expect_err(
            &sl,
            st,
            if bad.is_finite() {
                "outside ["
            } else {
                "not finite"
            },
        );
        assert!(last_error(&sl).contains(s.name(second)));
        assert_eq!(
            get_real(api, sl.c, first).to_bits(),
            start.to_bits(),
            "first element must not be applied"
        );
        assert_eq!(
            get_real(api, sl.c, second).to_bits(),
            s.start_real(second).to_bits(),
            "the bad element must not be applied"
        );
    }
    for &(r, v, needle) in s.out_of_range {
        let sl = slave(api, s);
        expect_err(&sl, set_val(api, sl.c, r, v), needle);
        assert!(last_error(&sl).contains(s.name(r)));
    }
}

/// Values inside the declared ranges that the model refuses at
/// exitInitializationMode, naming them; no stepping afterwards.
pub fn invalid_parameters_fail_at_exit_initialization(api: &Fmi2Api, s: &Subject) {
    for &(r, v, needle) in s.invalid_at_exit {
        let sl = slave(api, s);
        assert_eq!(set_val(api, sl.c, r, v), OK, "{}", s.name(r));
        unsafe {
            assert_eq!((api.enter_initialization_mode.unwrap())(sl.c), OK);
            expect_err(&sl, (api.exit_initialization_mode.unwrap())(sl.c), needle);
            assert_eq!((api.do_step.unwrap())(sl.c, 0.0, s.h, 1), ERR);
        }
    }
}

/// h ≤ 0 / NaN / ∞, a communication point off the FMU time (and NaN),
/// variable steps with float drift accepted, stopTime enforced.
pub fn step_size_communication_point_and_stop_time(api: &Fmi2Api, s: &Subject) {
    let f = api.do_step.unwrap();
    for h in [0.0, -s.h, f64::NAN, f64::INFINITY] {
        let sl = initialized(api, s);
        expect_err(&sl, unsafe { f(sl.c, 0.0, h, 1) }, "communicationStepSize");
    }
    let sl = initialized(api, s);
    expect_err(
        &sl,
        unsafe { f(sl.c, 0.5, s.h, 1) },
        "does not match the FMU time 0",
    );
    let sl = initialized(api, s);
    expect_err(&sl, unsafe { f(sl.c, f64::NAN, s.h, 1) }, "does not match");
    let sl = initialized(api, s);
    let mut t = 0.0;
    for h in [s.h, 0.037, 0.1, 1e-5, 0.25] {
        assert_eq!(unsafe { f(sl.c, t, h, 0) }, OK, "doStep({t}, {h})");
        t += h;
    }
    assert_eq!(unsafe { f(sl.c, t * (1.0 + 1e-12), s.h, 1) }, OK);
    expect_err(&sl, unsafe { f(sl.c, t, s.h, 1) }, "does not match");
    // ten steps of 0.1 end at 0.9999999999999999: the master's 1.0 is accepted
    let sl = initialized(api, s);
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(unsafe { f(sl.c, t, 0.1, 1) }, OK);
        t += 0.1;
    }
    assert_ne!(t, 1.0);
    assert_eq!(unsafe { f(sl.c, 1.0, 0.1, 1) }, OK);
    let sl = slave(api, s);
    unsafe {
        assert_eq!(
            (api.setup_experiment.unwrap())(sl.c, 0, 0.0, 0.0, 1, 1.0),
            OK
        );
        assert_eq!((api.enter_initialization_mode.unwrap())(sl.c), OK);
        assert_eq!((api.exit_initialization_mode.unwrap())(sl.c), OK);
        assert_eq!(f(sl.c, 0.0, 1.0, 1), OK);
        expect_err(&sl, f(sl.c, 1.0, s.h, 1), "stopTime");
    }
}

/// Calls out of sequence refused; in Error DoStep refused and GetReal
/// allowed; rollback to a state saved before the error re-steps bit for
/// bit; Reset recovers to the start values (same run again) and takes new
/// parameters; after Terminate only getters.
pub fn state_machine_is_enforced_and_error_state_recovers(api: &Fmi2Api, s: &Subject) {
    unsafe {
        let mut x = 0.0;
        let r = s.probe();
        let sl = slave(api, s);
        expect_err(
            &sl,
            (api.do_step.unwrap())(sl.c, 0.0, s.h, 1),
            "illegal call sequence",
        );
        let sl = slave(api, s);
        expect_err(
            &sl,
            (api.get_real.unwrap())(sl.c, &r, 1, &mut x),
            "illegal call sequence",
        );
        let sl = slave(api, s);
        expect_err(
            &sl,
            (api.exit_initialization_mode.unwrap())(sl.c),
            "illegal call sequence",
        );
        let sl = slave(api, s);
        expect_err(&sl, (api.terminate.unwrap())(sl.c), "illegal call sequence");
        let sl = initialized(api, s);
        expect_err(
            &sl,
            (api.setup_experiment.unwrap())(sl.c, 0, 0.0, 0.0, 0, 0.0),
            "illegal call sequence",
        );
        let sl = initialized(api, s);
        expect_err(
            &sl,
            (api.enter_initialization_mode.unwrap())(sl.c),
            "illegal call sequence",
        );
        let h = s.h;
        let reference = run(api, initialized(api, s).c, s, 0.0, &[h; 25]);
        let sl = initialized(api, s);
        let first = run(api, sl.c, s, 0.0, &[h; 10]);
        assert_eq!(first, reference[..10]);
        let mut saved = null_mut();
        assert_eq!((api.get_fmu_state.unwrap())(sl.c, &mut saved), OK);
        assert_eq!(set_real(api, sl.c, 999, 0.0), ERR);
        let t10 = (0..10).fold(0.0, |t, _| t + h);
        expect_err(&sl, (api.do_step.unwrap())(sl.c, t10, h, 1), "state Error");
        assert_eq!((api.get_real.unwrap())(sl.c, &r, 1, &mut x), OK);
        assert_eq!((api.set_fmu_state.unwrap())(sl.c, saved), OK);
        assert_eq!(run(api, sl.c, s, t10, &[h; 15]), reference[10..]);
        assert_eq!((api.free_fmu_state.unwrap())(sl.c, &mut saved), OK);
        assert!(saved.is_null());
        // Reset recovers too, back to the start values
        assert_eq!(set_real(api, sl.c, 999, 0.0), ERR);
        assert_eq!((api.reset.unwrap())(sl.c), OK);
        let (p, x1) = s.fixed[0];
        assert_eq!((api.enter_initialization_mode.unwrap())(sl.c), OK);
        assert_eq!(get_real(api, sl.c, p), s.start_real(p));
        assert_eq!((api.exit_initialization_mode.unwrap())(sl.c), OK);
        assert_eq!(run(api, sl.c, s, 0.0, &[h; 25]), reference);
        // ... and takes new parameters
        assert_eq!((api.reset.unwrap())(sl.c), OK);
        assert_eq!(set_real(api, sl.c, p, x1), OK);
        assert_eq!((api.enter_initialization_mode.unwrap())(sl.c), OK);
        assert_eq!((api.exit_initialization_mode.unwrap())(sl.c), OK);
        assert_eq!(get_real(api, sl.c, p), x1);
        assert_eq!((api.do_step.unwrap())(sl.c, 0.0, h, 1), OK);
        // terminate, then only getters
        assert_eq!((api.terminate.unwrap())(sl.c), OK);
        assert_eq!((api.get_real.unwrap())(sl.c, &r, 1, &mut x), OK);
        expect_err(
            &sl,
            (api.do_step.unwrap())(sl.c, h, h, 1),
            "state Terminated",
        );
    }
}

/// Directional derivatives, input/output derivatives and CancelStep refused
/// with the capability named; the status queries (Discard for the
/// asynchronous ones, the last successful time, not terminated; an invalid
/// kind is an error).
pub fn unsupported_functions_and_status_queries(api: &Fmi2Api, s: &Subject) {
    unsafe {
        let r = s.probe();
        let known = s.input.map_or(r, |(i, _)| i);
        let (mut x, mut i) = (0.0, 0i32);
        let sl = initialized(api, s);
        expect_err(
            &sl,
            (api.get_directional_derivative.unwrap())(sl.c, &r, 1, &known, 1, &x, &mut x),
            "providesDirectionalDerivative",
        );
        let sl = initialized(api, s);
        expect_err(
            &sl,
            (api.set_real_input_derivatives.unwrap())(sl.c, &known, 1, &1, &x),
            "canInterpolateInputs",
        );
        let sl = initialized(api, s);
        expect_err(
            &sl,
            (api.get_real_output_derivatives.unwrap())(sl.c, &r, 1, &1, &mut x),
            "maxOutputDerivativeOrder",
        );
        let sl = initialized(api, s);
        expect_err(
            &sl,
            (api.cancel_step.unwrap())(sl.c),
            "canRunAsynchronuously",
        );
        let sl = initialized(api, s);
        assert_eq!((api.do_step.unwrap())(sl.c, 0.0, 0.25, 1), OK);
        let mut st = 99;
        assert_eq!(
            (api.get_status.unwrap())(sl.c, fmi2StatusKind_fmi2DoStepStatus, &mut st),
            DISCARD
        );
        let mut sp: fmi2String = null();
        assert_eq!(
            (api.get_string_status.unwrap())(sl.c, fmi2StatusKind_fmi2PendingStatus, &mut sp),
            DISCARD
        );
        assert_eq!((api.get_integer_status.unwrap())(sl.c, 0, &mut i), DISCARD);
        assert_eq!(
            (api.get_real_status.unwrap())(sl.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut x),
            OK
        );
        assert_eq!(x, 0.25);
        i = 7;
        assert_eq!(
            (api.get_boolean_status.unwrap())(sl.c, fmi2StatusKind_fmi2Terminated, &mut i),
            OK
        );
        assert_eq!(i, 0);
        // discard does not change the state; an invalid kind is an error
        assert_eq!((api.do_step.unwrap())(sl.c, 0.25, 0.25, 1), OK);
        expect_err(
            &sl,
            (api.get_real_status.unwrap())(sl.c, 42, &mut x),
            "invalid fmi2StatusKind",
        );
    }
}

/// logCalls on: doStep logged; all off: nothing; NULL categories and an
/// unknown category refused.
pub fn debug_logging_categories(api: &Fmi2Api, s: &Subject) {
    unsafe {
        let sl = initialized(api, s);
        let cat = |n: &str| CString::new(n).unwrap();
        let (a, b) = (cat("logCalls"), cat("logNoSuchThing"));
        let ok = [a.as_ptr()];
        assert_eq!(
            (api.set_debug_logging.unwrap())(sl.c, 1, 1, ok.as_ptr()),
            OK
        );
        sl.sink.take();
        assert_eq!((api.do_step.unwrap())(sl.c, 0.0, s.h, 1), OK);
        let recs = sl.sink.take();
        assert!(
            recs.iter()
                .any(|r| r.category == "logCalls" && r.message.contains("fmi2DoStep")),
            "{recs:?}"
        );
        assert!(
            !recs.iter().any(|r| r.category == "logEvents"),
            "logEvents is off"
        );
        assert_eq!((api.set_debug_logging.unwrap())(sl.c, 0, 0, null()), OK);
        assert_eq!((api.do_step.unwrap())(sl.c, s.h, s.h, 1), OK);
        assert!(sl.sink.take().is_empty(), "all categories off");
        expect_err(
            &sl,
            (api.set_debug_logging.unwrap())(sl.c, 1, 1, null()),
            "categories[] is NULL",
        );
        let sl = initialized(api, s);
        let bad = [b.as_ptr()];
        expect_err(
            &sl,
            (api.set_debug_logging.unwrap())(sl.c, 1, 1, bad.as_ptr()),
            "unknown log category 'logNoSuchThing'",
        );
    }
}

/// Rollback and re-stepping, re-use of a state object, serialisation into a
/// fresh instance (still Instantiated): bit for bit; a wrong buffer size, a
/// corrupted header and a truncated buffer refused.
pub fn fmu_state_rollback_and_serialization_are_bit_exact(api: &Fmi2Api, s: &Subject) {
    unsafe {
        let steps = [0.1, 0.033, 0.2, 0.0071, 0.5, 0.05];
        let sl = initialized(api, s);
        run(api, sl.c, s, 0.0, &[0.3, 0.4]);
        let t1 = 0.3 + 0.4;
        let mut st = null_mut();
        assert_eq!((api.get_fmu_state.unwrap())(sl.c, &mut st), OK);
        let first = run(api, sl.c, s, t1, &steps);
        assert_eq!((api.set_fmu_state.unwrap())(sl.c, st), OK);
        let again = run(api, sl.c, s, t1, &steps);
        assert_eq!(first, again, "rollback + re-step must be bit-identical");
        // re-use of an existing state object (re-captured at t1)
        assert_eq!((api.set_fmu_state.unwrap())(sl.c, st), OK);
        let st_before = st;
        assert_eq!((api.get_fmu_state.unwrap())(sl.c, &mut st), OK);
        assert_eq!(st, st_before);
        let mut size = 0;
        assert_eq!(
            (api.serialized_fmu_state_size.unwrap())(sl.c, st, &mut size),
            OK
        );
        let mut buf = vec![0 as fmi2Byte; size];
        expect_err(
            &sl,
            (api.serialize_fmu_state.unwrap())(sl.c, st, buf.as_mut_ptr(), size - 1),
            "differs",
        );
        assert_eq!(
            (api.set_fmu_state.unwrap())(sl.c, st),
            OK,
            "rollback out of Error"
        );
        assert_eq!(
            (api.serialize_fmu_state.unwrap())(sl.c, st, buf.as_mut_ptr(), size),
            OK
        );
        assert_eq!((api.free_fmu_state.unwrap())(sl.c, &mut st), OK);
        let other = slave(api, s); // Instantiated: deserialisation restores stepComplete
        let mut st2 = null_mut();
        assert_eq!(
            (api.deserialize_fmu_state.unwrap())(other.c, buf.as_ptr(), size, &mut st2),
            OK
        );
        assert_eq!((api.set_fmu_state.unwrap())(other.c, st2), OK);
        let third = run(api, other.c, s, t1, &steps);
        assert_eq!(first, third, "serialized round trip must be bit-identical");
        assert_eq!((api.free_fmu_state.unwrap())(other.c, &mut st2), OK);
        let mut bad = buf.clone();
        bad[0] ^= 1;
        let mut st3 = null_mut();
        expect_err(
            &other,
            (api.deserialize_fmu_state.unwrap())(other.c, bad.as_ptr(), size, &mut st3),
            "bad header",
        );
        let other = slave(api, s);
        expect_err(
            &other,
            (api.deserialize_fmu_state.unwrap())(other.c, buf.as_ptr(), size - 3, &mut st3),
            "truncated",
        );
        assert!(st3.is_null());
    }
}

/// Two instances with different parameters stepped interleaved differ; a
/// third with the first's parameters reproduces it exactly; an error of one
/// does not reach the other's logger; instances on threads reproduce it.
pub fn independent_instances_and_component_environment(api: &Fmi2Api, s: &Subject) {
    let h = s.h;
    let a = initialized(api, s);
    let b = slave(api, s);
    let (r, v) = s.variant;
    assert_eq!(set_val(api, b.c, r, v), OK);
    unsafe {
        assert_eq!((api.enter_initialization_mode.unwrap())(b.c), OK);
        assert_eq!((api.exit_initialization_mode.unwrap())(b.c), OK);
    }
    let (mut ra, mut rb) = (vec![], vec![]);
    let mut t = 0.0;
    for k in 0..20 {
        ra.extend(run_from(api, a.c, s, t, k, &[h]));
        rb.extend(run_from(api, b.c, s, t, k, &[h]));
        t += h;
    }
    assert_ne!(ra, rb, "{} changed: another run", s.name(r));
    let c = initialized(api, s);
    assert_eq!(run(api, c.c, s, 0.0, &[h; 20]), ra);
    a.sink.take();
    b.sink.take();
    assert_eq!(set_real(api, b.c, 4242, 0.0), ERR);
    assert!(
        a.sink.all().is_empty(),
        "errors of b must not reach a's environment"
    );
    assert!(b.sink.all().iter().any(|r| r.message.contains("4242")));
    std::thread::scope(|sc| {
        let hs: Vec<_> = (0..3)
            .map(|_| {
                sc.spawn(|| {
                    let sl = initialized(api, s);
                    run(api, sl.c, s, 0.0, &[h; 20])
                })
            })
            .collect();
        for j in hs {
            assert_eq!(j.join().unwrap(), ra);
        }
    });
}

/// Strings: a String parameter round-trips through fmi2SetString/GetString
/// (UTF-8, `%`, quotes).
pub fn strings_round_trip(api: &Fmi2Api, r: u32, s: &Subject, value: &str) {
    unsafe {
        let sl = slave(api, s);
        let v = CString::new(value).unwrap();
        let p = v.as_ptr();
        assert_eq!((api.set_string.unwrap())(sl.c, &r, 1, &p), OK);
        assert_eq!((api.enter_initialization_mode.unwrap())(sl.c), OK);
        let mut out: fmi2String = null();
        assert_eq!((api.get_string.unwrap())(sl.c, &r, 1, &mut out), OK);
        assert_eq!(CStr::from_ptr(out).to_str().unwrap(), value);
    }
}

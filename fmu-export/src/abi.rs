//! The FMI 2.0 functions, generic over the model. [`crate::export_fmi2!`] wraps
//! each in a `#[no_mangle] extern "C"` symbol; tests and the in-process harness
//! call these generic versions directly (e.g. `abi::fmi2DoStep::<MyModel>`).
//!
//! Conventions (see docs/fmi-layer.md):
//! - a NULL or foreign component pointer returns `fmi2Error` without logging;
//! - every other `fmi2Error` is logged (category `logStatusError`) and moves the
//!   instance to the FMI *error* state (only Get*, FMU-state functions, Reset,
//!   FreeInstance and SetDebugLogging are allowed there);
//! - a panic anywhere returns `fmi2Fatal`, is logged, and moves the instance to
//!   the *fatal* state (only FreeInstance allowed).
#![allow(non_snake_case, clippy::missing_safety_doc)]

use crate::instance::{
    deserialize_snapshot, mask, serialize_snapshot, type_name, Category, FmuState, Instance,
    LogConfig, Lookup, MachineState, Magic, LOG_CATEGORIES,
};
use crate::sys::{self, fmi2Component, fmi2Status, fmi2String, fmi2ValueReference};
use crate::variables::{SetPhase, Start, VarType, Variable};
use crate::CoSimModel;
use std::any::Any;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

const OK: fmi2Status = sys::fmi2Status_fmi2OK;
const ERROR: fmi2Status = sys::fmi2Status_fmi2Error;
const FATAL: fmi2Status = sys::fmi2Status_fmi2Fatal;

/// Relative/absolute tolerance for matching `currentCommunicationPoint`.
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0) + 1e-12
}

fn panic_message(e: &(dyn Any + Send)) -> String {
    if let Some(s) = e.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = e.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// The instance behind `c`, if it is non-NULL, aligned and carries this model's
/// magic (a component of another model's `.so` carries another magic).
unsafe fn instance_ptr<M: CoSimModel>(c: fmi2Component) -> Option<*mut Instance<M>> {
    let p = c as *mut Instance<M>;
    if p.is_null() || !(p as usize).is_multiple_of(std::mem::align_of::<Instance<M>>()) {
        return None;
    }
    if unsafe { ptr::read(p as *const u64) } != Magic::<M>::INSTANCE {
        return None;
    }
    Some(p)
}

/// Run `f` on the instance after the state check, catching panics.
unsafe fn guard<M: CoSimModel>(
    c: fmi2Component,
    func: &'static str,
    allowed: u32,
    f: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    let Some(p) = (unsafe { instance_ptr::<M>(c) }) else {
        return ERROR;
    };
    let r = catch_unwind(AssertUnwindSafe(|| {
        let inst = unsafe { &mut *p };
        if let Err(s) = inst.check_state(func, allowed) {
            return s;
        }
        f(inst)
    }));
    match r {
        Ok(s) => s,
        Err(e) => unsafe { on_panic(p, func, e) },
    }
}

unsafe fn on_panic<M: CoSimModel>(
    p: *mut Instance<M>,
    func: &str,
    e: Box<dyn Any + Send>,
) -> fmi2Status {
    let msg = panic_message(&*e);
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let inst = unsafe { &mut *p };
        inst.state = MachineState::Fatal;
        inst.log(
            FATAL,
            Category::StatusFatal,
            &format!("{func}: internal error (panic): {msg}; the instance is unusable, call fmi2FreeInstance"),
        );
    }));
    let _ = catch_unwind(AssertUnwindSafe(move || drop(e)));
    FATAL
}

type Logger = unsafe extern "C" fn(
    sys::fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);

unsafe fn log_raw(
    logger: Logger,
    env: sys::fmi2ComponentEnvironment,
    name: &CStr,
    status: fmi2Status,
    cat: Category,
    msg: &str,
) {
    let text = CString::new(msg.replace('%', "%%").replace('\0', " ")).unwrap_or_default();
    let c_cat = CString::new(cat.name()).unwrap_or_default();
    unsafe { logger(env, name.as_ptr(), status, c_cat.as_ptr(), text.as_ptr()) };
}

// ---------------------------------------------------------------------------
// Common functions
// ---------------------------------------------------------------------------

pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    sys::fmi2TypesPlatform.as_ptr() as *const c_char
}

pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
    sys::fmi2Version.as_ptr() as *const c_char
}

pub unsafe extern "C" fn fmi2SetDebugLogging<M: CoSimModel>(
    c: fmi2Component,
    logging_on: sys::fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2SetDebugLogging", mask::SET_DEBUG_LOGGING, |inst| {
            let on = logging_on != 0;
            if n_categories == 0 {
                inst.log = LogConfig::new(on);
                return OK;
            }
            if categories.is_null() {
                return inst.error("fmi2SetDebugLogging", "categories[] is NULL");
            }
            let mut cfg = inst.log;
            for i in 0..n_categories {
                let cp = *categories.add(i);
                if cp.is_null() {
                    return inst.error("fmi2SetDebugLogging", &format!("categories[{i}] is NULL"));
                }
                let name = CStr::from_ptr(cp).to_string_lossy();
                match LOG_CATEGORIES.iter().position(|(n, _)| *n == name) {
                    Some(k) => cfg.enabled[k] = on,
                    None => {
                        let known: Vec<_> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
                        return inst.error(
                            "fmi2SetDebugLogging",
                            &format!(
                                "unknown log category '{name}' (known: {})",
                                known.join(", ")
                            ),
                        );
                    }
                }
            }
            inst.log = cfg;
            OK
        })
    }
}

pub unsafe extern "C" fn fmi2Instantiate<M: CoSimModel>(
    instance_name: fmi2String,
    fmu_type: sys::fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const sys::fmi2CallbackFunctions,
    _visible: sys::fmi2Boolean,
    logging_on: sys::fmi2Boolean,
) -> fmi2Component {
    catch_unwind(AssertUnwindSafe(|| unsafe {
        instantiate_inner::<M>(
            instance_name,
            fmu_type,
            guid,
            resource_location,
            functions,
            logging_on,
        )
    }))
    .unwrap_or(ptr::null_mut())
}

unsafe fn instantiate_inner<M: CoSimModel>(
    instance_name: fmi2String,
    fmu_type: sys::fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const sys::fmi2CallbackFunctions,
    logging_on: sys::fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return ptr::null_mut(); // nobody to tell
    }
    let f = unsafe { &*functions };
    let Some(logger) = f.logger else {
        return ptr::null_mut(); // nobody to tell
    };
    let env = f.componentEnvironment;
    let name_owned = if instance_name.is_null() {
        None
    } else {
        Some(unsafe { CStr::from_ptr(instance_name) }.to_owned())
    };
    let log_name = name_owned.clone().unwrap_or_else(|| c"(null)".to_owned());
    let fail = |msg: &str| {
        unsafe {
            log_raw(
                logger,
                env,
                &log_name,
                ERROR,
                Category::StatusError,
                &format!("fmi2Instantiate: {msg}"),
            )
        };
        ptr::null_mut()
    };
    let name = match name_owned {
        Some(n) if !n.as_bytes().is_empty() => n,
        Some(_) => return fail("instanceName is empty"),
        None => return fail("instanceName is NULL"),
    };
    if fmu_type != sys::fmi2Type_fmi2CoSimulation {
        let what = if fmu_type == sys::fmi2Type_fmi2ModelExchange {
            "fmi2ModelExchange".to_string()
        } else {
            format!("invalid value {fmu_type}")
        };
        return fail(&format!(
            "fmuType is {what}; this FMU only supports fmi2CoSimulation"
        ));
    }
    let expected = M::guid();
    if guid.is_null() {
        return fail(&format!("fmuGUID is NULL (expected {expected})"));
    }
    let given = unsafe { CStr::from_ptr(guid) }.to_string_lossy();
    if given != expected {
        return fail(&format!(
            "fmuGUID '{given}' does not match this binary's GUID '{expected}': modelDescription.xml and binary are from different builds"
        ));
    }
    let resource_dir = if resource_location.is_null() {
        None
    } else {
        let loc = unsafe { CStr::from_ptr(resource_location) }.to_string_lossy();
        if loc.is_empty() {
            None
        } else {
            match crate::uri::file_uri_to_path(&loc) {
                Ok(p) => Some(p),
                Err(e) => return fail(&format!("fmuResourceLocation: {e}")),
            }
        }
    };
    let vars = M::variables();
    if let Err(problems) = crate::variables::validate_table(vars) {
        return fail(&format!("invalid variable table: {}", problems.join("; ")));
    }
    let model = match catch_unwind(AssertUnwindSafe(|| M::new(resource_dir.clone()))) {
        Ok(m) => m,
        Err(e) => {
            return fail(&format!(
                "model construction panicked: {}",
                panic_message(&*e)
            ))
        }
    };
    let inst = Box::new(Instance::<M> {
        magic: Magic::<M>::INSTANCE,
        name,
        logger,
        env,
        log: LogConfig::new(logging_on != 0),
        state: MachineState::Instantiated,
        time: 0.0,
        start_time: 0.0,
        stop_time: None,
        resource_dir,
        lookup: Lookup::new(vars),
        vars,
        model,
        strings: Vec::new(),
    });
    if inst.calls_on() {
        inst.log(
            OK,
            Category::Calls,
            &format!(
                "fmi2Instantiate: {} instance created (resources: {:?})",
                M::MODEL_NAME,
                inst.resource_dir
            ),
        );
    }
    Box::into_raw(inst) as fmi2Component
}

pub unsafe extern "C" fn fmi2FreeInstance<M: CoSimModel>(c: fmi2Component) {
    let Some(p) = (unsafe { instance_ptr::<M>(c) }) else {
        return;
    };
    let _ = catch_unwind(AssertUnwindSafe(|| unsafe {
        let inst = &mut *p;
        if inst
            .check_state("fmi2FreeInstance", mask::FREE_INSTANCE)
            .is_err()
        {
            return;
        }
        if inst.calls_on() {
            inst.log(OK, Category::Calls, "fmi2FreeInstance");
        }
        inst.magic = 0;
        drop(Box::from_raw(p));
    }));
}

pub unsafe extern "C" fn fmi2SetupExperiment<M: CoSimModel>(
    c: fmi2Component,
    tolerance_defined: sys::fmi2Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: sys::fmi2Boolean,
    stop_time: f64,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2SetupExperiment", mask::SETUP_EXPERIMENT, |inst| {
            const F: &str = "fmi2SetupExperiment";
            if inst.calls_on() {
                inst.log(OK, Category::Calls, &format!(
                    "{F}(toleranceDefined={tolerance_defined}, tolerance={tolerance}, startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time})"));
            }
            if !start_time.is_finite() {
                return inst.error(F, &format!("startTime {start_time} is not finite"));
            }
            let stop = if stop_time_defined != 0 {
                if !stop_time.is_finite() || stop_time < start_time {
                    return inst.error(
                        F,
                        &format!(
                            "stopTime {stop_time} is not finite or before startTime {start_time}"
                        ),
                    );
                }
                Some(stop_time)
            } else {
                None
            };
            let mut status = OK;
            if tolerance_defined != 0 {
                if !tolerance.is_finite() || tolerance <= 0.0 {
                    return inst.error(
                        F,
                        &format!("tolerance {tolerance} must be finite and > 0 (toleranceDefined = true)"),
                    );
                }
                match inst.model.set_tolerance(tolerance) {
                    Err(e) => return inst.error(F, &e),
                    Ok(Some(w)) => {
                        inst.log(sys::fmi2Status_fmi2Warning, Category::StatusWarning, &format!("{F}: {w}"));
                        status = sys::fmi2Status_fmi2Warning;
                    }
                    Ok(None) if !M::uses_tolerance() => inst.log(
                        OK,
                        Category::Events,
                        &format!("{F}: tolerance {tolerance} does not apply: {} has no error-controlled solver", M::MODEL_NAME),
                    ),
                    Ok(None) => {}
                }
            }
            inst.start_time = start_time;
            inst.time = start_time;
            inst.stop_time = stop;
            status
        })
    }
}

pub unsafe extern "C" fn fmi2EnterInitializationMode<M: CoSimModel>(
    c: fmi2Component,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2EnterInitializationMode", mask::ENTER_INIT, |inst| {
            if inst.calls_on() {
                inst.log(OK, Category::Calls, "fmi2EnterInitializationMode");
            }
            let t0 = inst.start_time;
            inst.model.enter_initialization(t0);
            inst.state = MachineState::InitializationMode;
            OK
        })
    }
}

pub unsafe extern "C" fn fmi2ExitInitializationMode<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2ExitInitializationMode", mask::EXIT_INIT, |inst| {
            if inst.calls_on() {
                inst.log(OK, Category::Calls, "fmi2ExitInitializationMode");
            }
            let t0 = inst.start_time;
            match inst.model.exit_initialization(t0) {
                Ok(()) => {
                    inst.flush_events();
                    if let Some(e) = crate::instance::non_finite_output(&inst.model) {
                        return inst.error("fmi2ExitInitializationMode", &e);
                    }
                    inst.state = MachineState::StepComplete;
                    OK
                }
                Err(e) => {
                    inst.flush_events();
                    inst.error("fmi2ExitInitializationMode", &e)
                }
            }
        })
    }
}

pub unsafe extern "C" fn fmi2Terminate<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2Terminate", mask::TERMINATE, |inst| {
            if inst.calls_on() {
                inst.log(OK, Category::Calls, "fmi2Terminate");
            }
            inst.state = MachineState::Terminated;
            OK
        })
    }
}

pub unsafe extern "C" fn fmi2Reset<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2Reset", mask::RESET, |inst| {
            if inst.calls_on() {
                inst.log(OK, Category::Calls, "fmi2Reset");
            }
            inst.model = M::new(inst.resource_dir.clone());
            inst.state = MachineState::Instantiated;
            inst.time = 0.0;
            inst.start_time = 0.0;
            inst.stop_time = None;
            inst.strings.clear();
            OK
        })
    }
}

// ---------------------------------------------------------------------------
// Getters and setters
// ---------------------------------------------------------------------------

/// Look up `vr` and check its type.
fn typed_var<M: CoSimModel>(
    inst: &mut Instance<M>,
    func: &str,
    vr: u32,
    ty: VarType,
) -> Result<&'static Variable, fmi2Status> {
    match inst.var(vr) {
        None => Err(inst.error(func, &format!("unknown value reference {vr}"))),
        Some(v) if v.ty != ty => Err(inst.error(
            func,
            &format!(
                "value reference {vr} ('{}') is a {} variable, not {}",
                v.name,
                type_name(v.ty),
                type_name(ty)
            ),
        )),
        Some(v) => Ok(v),
    }
}

unsafe fn get_values<M: CoSimModel, T: Copy>(
    c: fmi2Component,
    func: &'static str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    get: impl Fn(&mut Instance<M>, u32) -> Result<T, String>,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, func, mask::GET, |inst| {
            if inst.calls_on() {
                inst.log(OK, Category::Calls, &format!("{func}(nvr={nvr})"));
            }
            if nvr == 0 {
                return OK;
            }
            if vr.is_null() {
                return inst.error(func, "vr[] is NULL");
            }
            if value.is_null() {
                return inst.error(func, "value[] is NULL");
            }
            let vrs = std::slice::from_raw_parts(vr, nvr);
            for (i, &r) in vrs.iter().enumerate() {
                let v = match typed_var(inst, func, r, ty) {
                    Ok(v) => v,
                    Err(s) => return s,
                };
                match get(inst, r) {
                    Ok(x) => *value.add(i) = x,
                    Err(e) => return inst.error(func, &format!("'{}': {e}", v.name)),
                }
            }
            OK
        })
    }
}

pub unsafe extern "C" fn fmi2GetReal<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut f64,
) -> fmi2Status {
    unsafe {
        get_values::<M, f64>(c, "fmi2GetReal", VarType::Real, vr, nvr, value, |i, r| {
            i.model.get_real(r)
        })
    }
}

pub unsafe extern "C" fn fmi2GetInteger<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut sys::fmi2Integer,
) -> fmi2Status {
    unsafe {
        get_values::<M, i32>(
            c,
            "fmi2GetInteger",
            VarType::Integer,
            vr,
            nvr,
            value,
            |i, r| i.model.get_integer(r),
        )
    }
}

pub unsafe extern "C" fn fmi2GetBoolean<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut sys::fmi2Boolean,
) -> fmi2Status {
    unsafe {
        get_values::<M, i32>(
            c,
            "fmi2GetBoolean",
            VarType::Boolean,
            vr,
            nvr,
            value,
            |i, r| i.model.get_boolean(r).map(|b| b as i32),
        )
    }
}

pub unsafe extern "C" fn fmi2GetString<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // Returned pointers stay valid until the next fmi2GetString call (or FreeInstance/Reset).
    if let Some(p) = unsafe { instance_ptr::<M>(c) } {
        let _ = catch_unwind(AssertUnwindSafe(|| unsafe { (*p).strings.clear() }));
    }
    unsafe {
        get_values::<M, fmi2String>(
            c,
            "fmi2GetString",
            VarType::String,
            vr,
            nvr,
            value,
            |i, r| {
                let s = i.model.get_string(r)?;
                let cs = CString::new(s.replace('\0', " ")).unwrap_or_default();
                let p = cs.as_ptr();
                i.strings.push(cs);
                Ok(p)
            },
        )
    }
}

fn phase(state: MachineState) -> SetPhase {
    match state {
        MachineState::Instantiated => SetPhase::Instantiated,
        MachineState::InitializationMode => SetPhase::InitializationMode,
        _ => SetPhase::StepComplete,
    }
}

/// Validate every element first (so a rejected call changes nothing), then apply.
#[allow(clippy::too_many_arguments)]
unsafe fn set_values<M: CoSimModel, T: Copy>(
    c: fmi2Component,
    func: &'static str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    check: impl Fn(&Variable, T) -> Result<(), String>,
    set: impl Fn(&mut M, u32, T) -> Result<(), String>,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, func, mask::SET, |inst| {
            if inst.calls_on() {
                inst.log(OK, Category::Calls, &format!("{func}(nvr={nvr})"));
            }
            if nvr == 0 {
                return OK;
            }
            if vr.is_null() {
                return inst.error(func, "vr[] is NULL");
            }
            if value.is_null() {
                return inst.error(func, "value[] is NULL");
            }
            let vrs = std::slice::from_raw_parts(vr, nvr);
            let vals = std::slice::from_raw_parts(value, nvr);
            let ph = phase(inst.state);
            for (&r, &x) in vrs.iter().zip(vals) {
                let v = match typed_var(inst, func, r, ty) {
                    Ok(v) => v,
                    Err(s) => return s,
                };
                if !v.settable_in(ph) {
                    let st = inst.state;
                    let why = match ph {
                        SetPhase::StepComplete => "after initialization only inputs and tunable parameters can be set",
                        SetPhase::InitializationMode => "in initialization mode only inputs and variables with initial=exact can be set",
                        SetPhase::Instantiated => "before initialization only inputs and variables with initial=exact/approx can be set",
                    };
                    return inst.error(
                        func,
                        &format!(
                            "'{}' (vr {r}, causality={:?}, variability={:?}) cannot be set in state {st:?}: {why}",
                            v.name, v.causality, v.variability
                        ),
                    );
                }
                if let Err(e) = check(v, x) {
                    return inst.error(func, &format!("'{}' (vr {r}): {e}", v.name));
                }
            }
            for (&r, &x) in vrs.iter().zip(vals) {
                if let Err(e) = set(&mut inst.model, r, x) {
                    let name = inst.var(r).map(|v| v.name).unwrap_or("?");
                    return inst.error(func, &format!("'{name}' (vr {r}): {e}"));
                }
            }
            OK
        })
    }
}

pub unsafe extern "C" fn fmi2SetReal<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const f64,
) -> fmi2Status {
    unsafe {
        set_values::<M, f64>(
            c,
            "fmi2SetReal",
            VarType::Real,
            vr,
            nvr,
            value,
            |v, x| v.check_value(x),
            |m, r, x| m.set_real(r, x),
        )
    }
}

pub unsafe extern "C" fn fmi2SetInteger<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const sys::fmi2Integer,
) -> fmi2Status {
    unsafe {
        set_values::<M, i32>(
            c,
            "fmi2SetInteger",
            VarType::Integer,
            vr,
            nvr,
            value,
            |v, x| v.check_value(x as f64),
            |m, r, x| m.set_integer(r, x),
        )
    }
}

pub unsafe extern "C" fn fmi2SetBoolean<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const sys::fmi2Boolean,
) -> fmi2Status {
    unsafe {
        set_values::<M, i32>(
            c,
            "fmi2SetBoolean",
            VarType::Boolean,
            vr,
            nvr,
            value,
            |_, _| Ok(()),
            |m, r, x| m.set_boolean(r, x != 0),
        )
    }
}

pub unsafe extern "C" fn fmi2SetString<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        set_values::<M, fmi2String>(
            c,
            "fmi2SetString",
            VarType::String,
            vr,
            nvr,
            value,
            |_, p| {
                if p.is_null() {
                    return Err("string value is NULL".into());
                }
                CStr::from_ptr(p)
                    .to_str()
                    .map(|_| ())
                    .map_err(|e| format!("string is not UTF-8: {e}"))
            },
            |m, r, p| m.set_string(r, CStr::from_ptr(p).to_str().unwrap_or_default()),
        )
    }
}

// ---------------------------------------------------------------------------
// FMU state
// ---------------------------------------------------------------------------

unsafe fn state_ref<'a, M: CoSimModel>(s: sys::fmi2FMUstate) -> Option<&'a mut FmuState<M>> {
    let p = s as *mut FmuState<M>;
    if p.is_null() || !(p as usize).is_multiple_of(std::mem::align_of::<FmuState<M>>()) {
        return None;
    }
    // Read the first word before forming a reference: a state of another
    // model has another layout (the magic is the first field of both).
    if unsafe { ptr::read(p as *const u64) } != Magic::<M>::STATE {
        return None;
    }
    Some(unsafe { &mut *p })
}

pub unsafe extern "C" fn fmi2GetFMUstate<M: CoSimModel>(
    c: fmi2Component,
    state: *mut sys::fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2GetFMUstate", mask::FMU_STATE, |inst| {
            const F: &str = "fmi2GetFMUstate";
            if inst.calls_on() {
                inst.log(OK, Category::Calls, F);
            }
            if state.is_null() {
                return inst.error(F, "FMUstate pointer is NULL");
            }
            if (*state).is_null() {
                let b = Box::new(FmuState::<M> {
                    magic: Magic::<M>::STATE,
                    snapshot: inst.snapshot(),
                });
                *state = Box::into_raw(b) as sys::fmi2FMUstate;
                OK
            } else {
                match state_ref::<M>(*state) {
                    Some(s) => {
                        s.snapshot = inst.snapshot();
                        OK
                    }
                    None => inst.error(F, "*FMUstate is not NULL and not an FMU state of this FMU"),
                }
            }
        })
    }
}

pub unsafe extern "C" fn fmi2SetFMUstate<M: CoSimModel>(
    c: fmi2Component,
    state: sys::fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2SetFMUstate", mask::FMU_STATE, |inst| {
            const F: &str = "fmi2SetFMUstate";
            if inst.calls_on() {
                inst.log(OK, Category::Calls, F);
            }
            if state.is_null() {
                return inst.error(F, "FMUstate is NULL");
            }
            match state_ref::<M>(state) {
                Some(s) => {
                    if let Err(e) = inst.model.check_restore(&s.snapshot.model) {
                        return inst.error(F, &format!("FMU state rejected: {e}"));
                    }
                    inst.restore(&s.snapshot);
                    OK
                }
                None => inst.error(F, "FMUstate is not an FMU state of this FMU (or was freed)"),
            }
        })
    }
}

pub unsafe extern "C" fn fmi2FreeFMUstate<M: CoSimModel>(
    c: fmi2Component,
    state: *mut sys::fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2FreeFMUstate", mask::FMU_STATE, |inst| {
            const F: &str = "fmi2FreeFMUstate";
            if inst.calls_on() {
                inst.log(OK, Category::Calls, F);
            }
            if state.is_null() {
                return inst.error(F, "FMUstate pointer is NULL");
            }
            if (*state).is_null() {
                return OK;
            }
            match state_ref::<M>(*state) {
                Some(s) => {
                    s.magic = 0;
                    drop(Box::from_raw(s as *mut FmuState<M>));
                    *state = ptr::null_mut();
                    OK
                }
                None => inst.error(
                    F,
                    "*FMUstate is not an FMU state of this FMU (or was freed)",
                ),
            }
        })
    }
}

pub unsafe extern "C" fn fmi2SerializedFMUstateSize<M: CoSimModel>(
    c: fmi2Component,
    state: sys::fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2SerializedFMUstateSize", mask::FMU_STATE, |inst| {
            const F: &str = "fmi2SerializedFMUstateSize";
            if size.is_null() {
                return inst.error(F, "size pointer is NULL");
            }
            let Some(s) = state_ref::<M>(state) else {
                return inst.error(F, "FMUstate is NULL or not an FMU state of this FMU");
            };
            *size = serialize_snapshot(&s.snapshot, &M::guid()).len();
            OK
        })
    }
}

pub unsafe extern "C" fn fmi2SerializeFMUstate<M: CoSimModel>(
    c: fmi2Component,
    state: sys::fmi2FMUstate,
    buffer: *mut sys::fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2SerializeFMUstate", mask::FMU_STATE, |inst| {
            const F: &str = "fmi2SerializeFMUstate";
            if buffer.is_null() {
                return inst.error(F, "serializedState buffer is NULL");
            }
            let Some(s) = state_ref::<M>(state) else {
                return inst.error(F, "FMUstate is NULL or not an FMU state of this FMU");
            };
            let bytes = serialize_snapshot(&s.snapshot, &M::guid());
            if bytes.len() != size {
                return inst.error(
                    F,
                    &format!(
                        "size {size} differs from fmi2SerializedFMUstateSize = {}",
                        bytes.len()
                    ),
                );
            }
            ptr::copy_nonoverlapping(bytes.as_ptr(), buffer as *mut u8, size);
            OK
        })
    }
}

pub unsafe extern "C" fn fmi2DeSerializeFMUstate<M: CoSimModel>(
    c: fmi2Component,
    buffer: *const sys::fmi2Byte,
    size: usize,
    state: *mut sys::fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2DeSerializeFMUstate", mask::FMU_STATE, |inst| {
            const F: &str = "fmi2DeSerializeFMUstate";
            if buffer.is_null() {
                return inst.error(F, "serializedState buffer is NULL");
            }
            if state.is_null() {
                return inst.error(F, "FMUstate pointer is NULL");
            }
            let bytes = std::slice::from_raw_parts(buffer as *const u8, size);
            let snap = match deserialize_snapshot::<M>(bytes, &M::guid()) {
                Ok(s) => s,
                Err(e) => return inst.error(F, &e),
            };
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(FmuState::<M> {
                    magic: Magic::<M>::STATE,
                    snapshot: snap,
                })) as sys::fmi2FMUstate;
                OK
            } else {
                match state_ref::<M>(*state) {
                    Some(s) => {
                        s.snapshot = snap;
                        OK
                    }
                    None => inst.error(F, "*FMUstate is not NULL and not an FMU state of this FMU"),
                }
            }
        })
    }
}

// ---------------------------------------------------------------------------
// Unsupported optional functions
// ---------------------------------------------------------------------------

pub unsafe extern "C" fn fmi2GetDirectionalDerivative<M: CoSimModel>(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const f64,
    _dv_unknown: *mut f64,
) -> fmi2Status {
    unsafe {
        guard::<M>(
            c,
            "fmi2GetDirectionalDerivative",
            mask::DIRECTIONAL,
            |inst| {
                inst.error(
                    "fmi2GetDirectionalDerivative",
                    "not supported (providesDirectionalDerivative=false in modelDescription.xml)",
                )
            },
        )
    }
}

pub unsafe extern "C" fn fmi2SetRealInputDerivatives<M: CoSimModel>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const sys::fmi2Integer,
    _value: *const f64,
) -> fmi2Status {
    unsafe {
        guard::<M>(
            c,
            "fmi2SetRealInputDerivatives",
            mask::SET_INPUT_DERIVATIVES,
            |inst| {
                inst.error(
                "fmi2SetRealInputDerivatives",
                "not supported (canInterpolateInputs=false: inputs are held constant over a communication step)",
            )
            },
        )
    }
}

pub unsafe extern "C" fn fmi2GetRealOutputDerivatives<M: CoSimModel>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const sys::fmi2Integer,
    _value: *mut f64,
) -> fmi2Status {
    unsafe {
        guard::<M>(
            c,
            "fmi2GetRealOutputDerivatives",
            mask::GET_OUTPUT_DERIVATIVES,
            |inst| {
                inst.error(
                    "fmi2GetRealOutputDerivatives",
                    "not supported (maxOutputDerivativeOrder=0)",
                )
            },
        )
    }
}

pub unsafe extern "C" fn fmi2CancelStep<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2CancelStep", u32::MAX, |inst| {
            inst.error(
                "fmi2CancelStep",
                "not supported: fmi2DoStep always completes synchronously (canRunAsynchronuously=false), so no step is ever in progress",
            )
        })
    }
}

// ---------------------------------------------------------------------------
// Co-simulation
// ---------------------------------------------------------------------------

pub unsafe extern "C" fn fmi2DoStep<M: CoSimModel>(
    c: fmi2Component,
    t: f64,
    h: f64,
    no_set_prior: sys::fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, "fmi2DoStep", mask::DO_STEP, |inst| {
            const F: &str = "fmi2DoStep";
            if inst.calls_on() {
                inst.log(OK, Category::Calls, &format!(
                    "{F}(currentCommunicationPoint={t}, communicationStepSize={h}, noSetFMUStatePriorToCurrentPoint={no_set_prior})"));
            }
            if !(h.is_finite() && h > 0.0) {
                return inst.error(
                    F,
                    &format!("communicationStepSize must be finite and > 0, got {h}"),
                );
            }
            let tol = time_tolerance(inst.time);
            if !t.is_finite() || (t - inst.time).abs() > tol {
                let now = inst.time;
                return inst.error(
                    F,
                    &format!(
                        "currentCommunicationPoint {t} does not match the FMU time {now} (|difference| {:e} > tolerance {tol:e})",
                        (t - now).abs()
                    ),
                );
            }
            if let Some(stop) = inst.stop_time {
                if t + h > stop + time_tolerance(stop) {
                    return inst.error(F, &format!("step to {} would pass stopTime {stop}", t + h));
                }
            }
            let res = inst.model.do_step(t, h);
            inst.flush_events();
            match res {
                Ok(()) => {
                    if let Some(e) = crate::instance::non_finite_output(&inst.model) {
                        return inst.error(F, &format!("step from {t} by {h} failed: {e}"));
                    }
                    inst.time = t + h;
                    OK
                }
                Err(e) => inst.error(F, &format!("step from {t} by {h} failed: {e}")),
            }
        })
    }
}

const KIND_NAMES: [&str; 4] = [
    "fmi2DoStepStatus",
    "fmi2PendingStatus",
    "fmi2LastSuccessfulTime",
    "fmi2Terminated",
];

/// Common part of the fmi2Get*Status functions: state, NULL and kind checks.
unsafe fn status_query<M: CoSimModel, T>(
    c: fmi2Component,
    func: &'static str,
    kind: sys::fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&mut Instance<M>, &'static str) -> Option<T>,
) -> fmi2Status {
    unsafe {
        guard::<M>(c, func, mask::GET_STATUS, |inst| {
            if value.is_null() {
                return inst.error(func, "value pointer is NULL");
            }
            let Some(kname) = KIND_NAMES.get(kind as usize).copied() else {
                return inst.error(func, &format!("invalid fmi2StatusKind {kind}"));
            };
            match answer(inst, kname) {
                Some(v) => {
                    *value = v;
                    OK
                }
                None => inst.discard(
                    func,
                    &format!("status {kname} is not available: fmi2DoStep never returns fmi2Pending or fmi2Discard in this FMU"),
                ),
            }
        })
    }
}

pub unsafe extern "C" fn fmi2GetStatus<M: CoSimModel>(
    c: fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe { status_query::<M, fmi2Status>(c, "fmi2GetStatus", kind, value, |_, _| None) }
}

pub unsafe extern "C" fn fmi2GetRealStatus<M: CoSimModel>(
    c: fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut f64,
) -> fmi2Status {
    unsafe {
        status_query::<M, f64>(c, "fmi2GetRealStatus", kind, value, |inst, _| {
            (kind == sys::fmi2StatusKind_fmi2LastSuccessfulTime).then_some(inst.time)
        })
    }
}

pub unsafe extern "C" fn fmi2GetIntegerStatus<M: CoSimModel>(
    c: fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut sys::fmi2Integer,
) -> fmi2Status {
    unsafe { status_query::<M, i32>(c, "fmi2GetIntegerStatus", kind, value, |_, _| None) }
}

pub unsafe extern "C" fn fmi2GetBooleanStatus<M: CoSimModel>(
    c: fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut sys::fmi2Boolean,
) -> fmi2Status {
    unsafe {
        status_query::<M, i32>(c, "fmi2GetBooleanStatus", kind, value, |_, _| {
            // The slave never asks to terminate the simulation.
            (kind == sys::fmi2StatusKind_fmi2Terminated).then_some(0)
        })
    }
}

pub unsafe extern "C" fn fmi2GetStringStatus<M: CoSimModel>(
    c: fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe { status_query::<M, fmi2String>(c, "fmi2GetStringStatus", kind, value, |_, _| None) }
}

/// Start value of a variable as a display string (used by docs and XML).
pub fn start_string(s: &Start) -> String {
    match s {
        Start::Real(x) => crate::xml::fmt_real(*x),
        Start::Integer(i) => i.to_string(),
        Start::Boolean(b) => b.to_string(),
        Start::String(s) => s.to_string(),
    }
}

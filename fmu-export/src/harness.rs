//! A minimal FMI 2.0 CS master used by the packager (reference results) and the
//! tests: a function table that points either at the generic in-process functions
//! ([`Fmi2Api::in_process`]) or at a loaded shared library ([`Fmi2Api::load`]),
//! a collecting logger, and an experiment runner with fmpy-compatible input handling.

use crate::sys;
use crate::variables::{VarType, Variability, Variable};
use crate::CoSimModel;
use std::ffi::{c_char, c_void, CStr, CString};
use std::fmt::Write as _;
use std::sync::Mutex;

macro_rules! api_table {
    ($($field:ident : $ty:ident = $sym:ident),* $(,)?) => {
        /// All 34 FMI 2.0 common + CS functions (fields typed by the header's `...TYPE`).
        #[derive(Clone, Copy)]
        pub struct Fmi2Api { $(pub $field: sys::$ty,)* }

        impl Fmi2Api {
            /// The generic functions of this crate, monomorphized for `M` (no shared library).
            pub fn in_process<M: CoSimModel>() -> Self {
                use crate::abi::*;
                Fmi2Api { $($field: Some(api_table!(@f $sym M)),)* }
            }
            /// Resolve every symbol from a loaded library (error if one is missing).
            ///
            /// # Safety
            /// The library must be an FMI 2.0 binary.
            pub unsafe fn from_library(lib: &libloading::Library) -> Result<Self, String> {
                Ok(Fmi2Api { $($field: Some(unsafe {
                    *lib.get(concat!(stringify!($sym), "\0").as_bytes())
                        .map_err(|e| format!("{}: {e}", stringify!($sym)))?
                }),)* })
            }
        }
    };
    (@f fmi2GetTypesPlatform $m:ident) => { fmi2GetTypesPlatform };
    (@f fmi2GetVersion $m:ident) => { fmi2GetVersion };
    (@f $sym:ident $m:ident) => { $sym::<$m> };
}

api_table! {
    get_types_platform: fmi2GetTypesPlatformTYPE = fmi2GetTypesPlatform,
    get_version: fmi2GetVersionTYPE = fmi2GetVersion,
    set_debug_logging: fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging,
    instantiate: fmi2InstantiateTYPE = fmi2Instantiate,
    free_instance: fmi2FreeInstanceTYPE = fmi2FreeInstance,
    setup_experiment: fmi2SetupExperimentTYPE = fmi2SetupExperiment,
    enter_initialization_mode: fmi2EnterInitializationModeTYPE = fmi2EnterInitializationMode,
    exit_initialization_mode: fmi2ExitInitializationModeTYPE = fmi2ExitInitializationMode,
    terminate: fmi2TerminateTYPE = fmi2Terminate,
    reset: fmi2ResetTYPE = fmi2Reset,
    get_real: fmi2GetRealTYPE = fmi2GetReal,
    get_integer: fmi2GetIntegerTYPE = fmi2GetInteger,
    get_boolean: fmi2GetBooleanTYPE = fmi2GetBoolean,
    get_string: fmi2GetStringTYPE = fmi2GetString,
    set_real: fmi2SetRealTYPE = fmi2SetReal,
    set_integer: fmi2SetIntegerTYPE = fmi2SetInteger,
    set_boolean: fmi2SetBooleanTYPE = fmi2SetBoolean,
    set_string: fmi2SetStringTYPE = fmi2SetString,
    get_fmu_state: fmi2GetFMUstateTYPE = fmi2GetFMUstate,
    set_fmu_state: fmi2SetFMUstateTYPE = fmi2SetFMUstate,
    free_fmu_state: fmi2FreeFMUstateTYPE = fmi2FreeFMUstate,
    serialized_fmu_state_size: fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize,
    serialize_fmu_state: fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate,
    deserialize_fmu_state: fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate,
    get_directional_derivative: fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative,
    set_real_input_derivatives: fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives,
    get_real_output_derivatives: fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives,
    do_step: fmi2DoStepTYPE = fmi2DoStep,
    cancel_step: fmi2CancelStepTYPE = fmi2CancelStep,
    get_status: fmi2GetStatusTYPE = fmi2GetStatus,
    get_real_status: fmi2GetRealStatusTYPE = fmi2GetRealStatus,
    get_integer_status: fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus,
    get_boolean_status: fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus,
    get_string_status: fmi2GetStringStatusTYPE = fmi2GetStringStatus,
}

/// A loaded FMU binary together with its function table.
pub struct LoadedBinary {
    pub api: Fmi2Api,
    _lib: libloading::Library,
}

impl Fmi2Api {
    /// Load a shared library and resolve all 34 functions.
    ///
    /// # Safety
    /// Loading runs the library's initializers.
    pub unsafe fn load(path: &std::path::Path) -> Result<LoadedBinary, String> {
        let lib = unsafe { libloading::Library::new(path) }
            .map_err(|e| format!("loading {}: {e}", path.display()))?;
        let api = unsafe { Fmi2Api::from_library(&lib)? };
        Ok(LoadedBinary { api, _lib: lib })
    }
}

/// One message received through the logger callback.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    pub instance: String,
    pub status: sys::fmi2Status,
    pub category: String,
    pub message: String,
}

/// Collects log messages; its address is the `componentEnvironment`.
#[derive(Debug, Default)]
pub struct LogSink {
    pub records: Mutex<Vec<LogRecord>>,
    /// Echo every message to stderr.
    pub echo: bool,
}

impl LogSink {
    pub fn new() -> Box<Self> {
        Box::new(LogSink {
            records: Mutex::new(Vec::new()),
            echo: std::env::var_os("ELEKTRAIL_FMU_LOG").is_some(),
        })
    }
    pub fn take(&self) -> Vec<LogRecord> {
        std::mem::take(&mut *self.records.lock().unwrap())
    }
    pub fn all(&self) -> Vec<LogRecord> {
        self.records.lock().unwrap().clone()
    }
    /// The callbacks struct for `fmi2Instantiate`, with this sink as componentEnvironment.
    pub fn callbacks(&self) -> sys::fmi2CallbackFunctions {
        sys::fmi2CallbackFunctions {
            logger: Some(collecting_logger_ptr()),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: self as *const LogSink as *mut c_void,
        }
    }
}

unsafe extern "C" fn collecting_logger(
    env: sys::fmi2ComponentEnvironment,
    name: sys::fmi2String,
    status: sys::fmi2Status,
    category: sys::fmi2String,
    message: sys::fmi2String,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            "(null)".to_string()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let rec = LogRecord {
        instance: s(name),
        status,
        category: s(category),
        // The FMU passes the message as a printf format with '%' escaped.
        message: s(message).replace("%%", "%"),
    };
    if env.is_null() {
        eprintln!("[logger called with NULL componentEnvironment] {rec:?}");
        return;
    }
    let sink = unsafe { &*(env as *const LogSink) };
    if sink.echo {
        eprintln!(
            "[{}] {} {}: {}",
            rec.instance, rec.status, rec.category, rec.message
        );
    }
    if let Ok(mut r) = sink.records.lock() {
        r.push(rec);
    }
}

/// The logger type is variadic; ours reads the five named arguments only, which is
/// call-compatible on the SysV x86-64 and AArch64 Linux ABIs (the FMU never passes
/// variadic arguments: messages arrive pre-formatted with '%' escaped).
fn collecting_logger_ptr() -> unsafe extern "C" fn(
    sys::fmi2ComponentEnvironment,
    sys::fmi2String,
    sys::fmi2Status,
    sys::fmi2String,
    sys::fmi2String,
    ...
) {
    type Fixed = unsafe extern "C" fn(
        sys::fmi2ComponentEnvironment,
        sys::fmi2String,
        sys::fmi2Status,
        sys::fmi2String,
        sys::fmi2String,
    );
    let f: Fixed = collecting_logger;
    unsafe { std::mem::transmute::<Fixed, _>(f) }
}

/// A value for a start value or an input.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// Input signals: `rows[i] = [t_i, v_1, ..., v_n]` for the variables `names`.
/// Continuous Real inputs are interpolated linearly (fmpy's formula); all other
/// inputs are sample-and-hold (value of the last row with `t_i <= t`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct InputTable {
    pub names: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl InputTable {
    /// Value of column `col` at time `t` (linear interpolation or sample-and-hold).
    pub fn value(&self, col: usize, t: f64, interpolate: bool) -> f64 {
        let rows = &self.rows;
        let n = rows.len();
        if n == 0 {
            return f64::NAN;
        }
        // first index with rows[i][0] >= t (numpy searchsorted 'left')
        let i0 = rows.partition_point(|r| r[0] < t);
        if i0 == 0 {
            return rows[0][col + 1];
        }
        if i0 == n {
            return rows[n - 1][col + 1];
        }
        if !interpolate {
            let j = if rows[i0][0] == t { i0 } else { i0 - 1 };
            return rows[j][col + 1];
        }
        let (r0, r1) = (&rows[i0 - 1], &rows[i0]);
        let w0 = (r1[0] - t) / (r1[0] - r0[0]);
        let w1 = 1.0 - w0;
        w0 * r0[col + 1] + w1 * r1[col + 1]
    }

    /// CSV in the FMI cross-check format (`"time","u1",...`).
    pub fn to_csv(&self) -> String {
        let mut s = String::from("\"time\"");
        for n in &self.names {
            let _ = write!(s, ",\"{n}\"");
        }
        s.push('\n');
        for r in &self.rows {
            let cells: Vec<String> = r.iter().map(|x| fmt_csv(*x)).collect();
            s.push_str(&cells.join(","));
            s.push('\n');
        }
        s
    }
}

fn fmt_csv(x: f64) -> String {
    // shortest exact representation
    format!("{x:?}")
}

/// A simulation experiment (drives the reference files and the tests).
#[derive(Debug, Clone, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: f64,
    /// Communication step size (= output interval).
    pub step_size: f64,
    /// Relative tolerance written to `_ref.opt` (passed to fmi2SetupExperiment).
    pub rel_tolerance: f64,
    /// Start values by variable name (set in Instantiated / InitializationMode like fmpy).
    pub start_values: Vec<(String, Value)>,
    pub inputs: InputTable,
    /// Recorded variables (Real, Integer or Boolean), by name.
    pub outputs: Vec<String>,
}

impl Experiment {
    /// `_ref.opt` in the FMI cross-check format.
    /// The `<DefaultExperiment>` of this experiment (start, stop, step, tolerance).
    pub fn default_experiment(&self) -> crate::xml::DefaultExperiment {
        crate::xml::DefaultExperiment {
            start_time: self.start_time,
            stop_time: self.stop_time,
            step_size: self.step_size,
            tolerance: self.rel_tolerance,
        }
    }

    pub fn to_opt(&self) -> String {
        format!(
            "StartTime,{}\nStopTime,{}\nStepSize,{}\nRelTol,{}\n",
            fmt_csv(self.start_time),
            fmt_csv(self.stop_time),
            fmt_csv(self.step_size),
            fmt_csv(self.rel_tolerance)
        )
    }
}

/// Recorded results: `rows[i] = [t_i, y_1(t_i), ...]`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ResultTable {
    pub names: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl ResultTable {
    pub fn to_csv(&self) -> String {
        InputTable {
            names: self.names.clone(),
            rows: self.rows.clone(),
        }
        .to_csv()
    }
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(self.rows.iter().map(|r| r[i + 1]).collect())
    }
}

fn find<'a>(vars: &'a [Variable], name: &str) -> Result<&'a Variable, String> {
    vars.iter()
        .find(|v| v.name == name)
        .ok_or_else(|| format!("no variable named '{name}'"))
}

fn check(status: sys::fmi2Status, what: &str, sink: &LogSink) -> Result<(), String> {
    if status == sys::fmi2Status_fmi2OK || status == sys::fmi2Status_fmi2Warning {
        Ok(())
    } else {
        let msgs: Vec<String> = sink.all().into_iter().map(|r| r.message).collect();
        Err(format!("{what} returned status {status}; log: {msgs:?}"))
    }
}

/// An instance driven through a function table (freed on drop).
pub struct Slave<'a> {
    pub api: &'a Fmi2Api,
    pub c: sys::fmi2Component,
    pub sink: Box<LogSink>,
    pub vars: &'static [Variable],
}

impl<'a> Slave<'a> {
    pub fn instantiate(
        api: &'a Fmi2Api,
        vars: &'static [Variable],
        guid: &str,
        resource_uri: Option<&str>,
        name: &str,
    ) -> Result<Self, String> {
        let sink = LogSink::new();
        let cb = sink.callbacks();
        let name_c = CString::new(name).unwrap();
        let guid_c = CString::new(guid).unwrap();
        let res_c = resource_uri.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            (api.instantiate.unwrap())(
                name_c.as_ptr(),
                sys::fmi2Type_fmi2CoSimulation,
                guid_c.as_ptr(),
                res_c.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                &cb,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err(format!("fmi2Instantiate returned NULL: {:?}", sink.all()));
        }
        Ok(Slave { api, c, sink, vars })
    }

    pub fn set(&self, name: &str, value: &Value) -> Result<(), String> {
        let v = find(self.vars, name)?;
        let vr = [v.value_reference];
        let st = unsafe {
            match value {
                Value::Real(x) => (self.api.set_real.unwrap())(self.c, vr.as_ptr(), 1, x),
                Value::Integer(i) => (self.api.set_integer.unwrap())(self.c, vr.as_ptr(), 1, i),
                Value::Boolean(b) => {
                    let b = *b as i32;
                    (self.api.set_boolean.unwrap())(self.c, vr.as_ptr(), 1, &b)
                }
                Value::String(s) => {
                    let cs = CString::new(s.as_str()).unwrap();
                    let p = cs.as_ptr();
                    (self.api.set_string.unwrap())(self.c, vr.as_ptr(), 1, &p)
                }
            }
        };
        check(st, &format!("set {name}"), &self.sink)
    }

    /// Read a Real/Integer/Boolean variable as f64.
    pub fn get_f64(&self, name: &str) -> Result<f64, String> {
        let v = find(self.vars, name)?;
        let vr = [v.value_reference];
        unsafe {
            match v.ty {
                VarType::Real => {
                    let mut x = 0.0;
                    check(
                        (self.api.get_real.unwrap())(self.c, vr.as_ptr(), 1, &mut x),
                        name,
                        &self.sink,
                    )?;
                    Ok(x)
                }
                VarType::Integer | VarType::Boolean => {
                    let mut x = 0i32;
                    let f = if v.ty == VarType::Integer {
                        self.api.get_integer.unwrap()
                    } else {
                        self.api.get_boolean.unwrap()
                    };
                    check(f(self.c, vr.as_ptr(), 1, &mut x), name, &self.sink)?;
                    Ok(x as f64)
                }
                VarType::String => Err(format!("{name} is a String")),
            }
        }
    }

    /// Read a String variable (copied before the next fmi2GetString).
    pub fn get_string(&self, name: &str) -> Result<String, String> {
        let v = find(self.vars, name)?;
        if v.ty != VarType::String {
            return Err(format!("{name} is not a String"));
        }
        let vr = [v.value_reference];
        let mut p: sys::fmi2String = std::ptr::null();
        unsafe {
            check(
                (self.api.get_string.unwrap())(self.c, vr.as_ptr(), 1, &mut p),
                name,
                &self.sink,
            )?;
            if p.is_null() {
                return Err(format!("{name}: fmi2GetString returned NULL"));
            }
            Ok(CStr::from_ptr(p).to_string_lossy().into_owned())
        }
    }

    /// `fmi2GetFMUstate` + `fmi2SerializeFMUstate` (+ free): the state as bytes.
    pub fn serialize_state(&self) -> Result<Vec<u8>, String> {
        let api = self.api;
        unsafe {
            let mut st: sys::fmi2FMUstate = std::ptr::null_mut();
            check(
                (api.get_fmu_state.unwrap())(self.c, &mut st),
                "fmi2GetFMUstate",
                &self.sink,
            )?;
            let mut size = 0usize;
            let r = check(
                (api.serialized_fmu_state_size.unwrap())(self.c, st, &mut size),
                "fmi2SerializedFMUstateSize",
                &self.sink,
            );
            let mut buf = vec![0u8; size];
            let r = r.and_then(|_| {
                check(
                    (api.serialize_fmu_state.unwrap())(
                        self.c,
                        st,
                        buf.as_mut_ptr() as *mut sys::fmi2Byte,
                        size,
                    ),
                    "fmi2SerializeFMUstate",
                    &self.sink,
                )
            });
            (api.free_fmu_state.unwrap())(self.c, &mut st);
            r.map(|_| buf)
        }
    }

    /// `fmi2DeSerializeFMUstate` + `fmi2SetFMUstate` (+ free) of `bytes`.
    pub fn restore_state(&self, bytes: &[u8]) -> Result<(), String> {
        let api = self.api;
        unsafe {
            let mut st: sys::fmi2FMUstate = std::ptr::null_mut();
            check(
                (api.deserialize_fmu_state.unwrap())(
                    self.c,
                    bytes.as_ptr() as *const sys::fmi2Byte,
                    bytes.len(),
                    &mut st,
                ),
                "fmi2DeSerializeFMUstate",
                &self.sink,
            )?;
            let r = check(
                (api.set_fmu_state.unwrap())(self.c, st),
                "fmi2SetFMUstate",
                &self.sink,
            );
            (api.free_fmu_state.unwrap())(self.c, &mut st);
            r
        }
    }

    pub fn do_step(&self, t: f64, h: f64) -> Result<(), String> {
        let st = unsafe { (self.api.do_step.unwrap())(self.c, t, h, 1) };
        check(st, &format!("fmi2DoStep({t}, {h})"), &self.sink)
    }

    fn apply_inputs(&self, inputs: &InputTable, t: f64) -> Result<(), String> {
        for (i, n) in inputs.names.iter().enumerate() {
            let v = find(self.vars, n)?;
            let interp = v.ty == VarType::Real && v.variability == Variability::Continuous;
            let x = inputs.value(i, t, interp);
            let val = match v.ty {
                VarType::Real => Value::Real(x),
                VarType::Integer => Value::Integer(x as i32),
                VarType::Boolean => Value::Boolean(x != 0.0),
                VarType::String => return Err(format!("String input {n} not supported")),
            };
            self.set(n, &val)?;
        }
        Ok(())
    }

    /// Run an experiment in the same call order as `fmpy.simulate_fmu` (FMI 2 CS).
    pub fn run(&self, exp: &Experiment) -> Result<ResultTable, String> {
        let api = self.api;
        unsafe {
            check(
                (api.setup_experiment.unwrap())(
                    self.c,
                    1,
                    exp.rel_tolerance,
                    exp.start_time,
                    1,
                    exp.stop_time,
                ),
                "fmi2SetupExperiment",
                &self.sink,
            )?;
        }
        for (n, v) in &exp.start_values {
            self.set(n, v)?;
        }
        unsafe {
            check(
                (api.enter_initialization_mode.unwrap())(self.c),
                "enterInit",
                &self.sink,
            )?;
        }
        self.apply_inputs(&exp.inputs, exp.start_time)?;
        unsafe {
            check(
                (api.exit_initialization_mode.unwrap())(self.c),
                "exitInit",
                &self.sink,
            )?;
        }
        let mut table = ResultTable {
            names: exp.outputs.clone(),
            rows: Vec::new(),
        };
        let record = |t: f64, table: &mut ResultTable| -> Result<(), String> {
            let mut row = vec![t];
            for n in &exp.outputs {
                row.push(self.get_f64(n)?);
            }
            table.rows.push(row);
            Ok(())
        };
        let mut t = exp.start_time;
        record(t, &mut table)?;
        let mut n: u64 = 0;
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0);
        while !(t > exp.stop_time || close(t, exp.stop_time)) {
            let mut next = exp.start_time + (n + 1) as f64 * exp.step_size;
            if next > exp.stop_time && !close(next, exp.stop_time) {
                next = exp.stop_time;
            }
            self.apply_inputs(&exp.inputs, t)?;
            self.do_step(t, next - t)?;
            t = next;
            n += 1;
            record(t, &mut table)?;
        }
        unsafe {
            check(
                (api.terminate.unwrap())(self.c),
                "fmi2Terminate",
                &self.sink,
            )?;
        }
        Ok(table)
    }
}

impl Drop for Slave<'_> {
    fn drop(&mut self) {
        unsafe { (self.api.free_instance.unwrap())(self.c) };
    }
}

/// Run `exp` on model `M` in-process through the generic FMI functions.
pub fn run_in_process<M: CoSimModel>(exp: &Experiment) -> Result<ResultTable, String> {
    let api = Fmi2Api::in_process::<M>();
    let s = Slave::instantiate(&api, M::variables(), &M::guid(), None, "reference")?;
    s.run(exp)
}

/// Compare two result tables column by column (`|a-b| <= atol + rtol*|b|`).
pub fn compare(a: &ResultTable, b: &ResultTable, rtol: f64, atol: f64) -> Result<f64, String> {
    if a.names != b.names || a.rows.len() != b.rows.len() {
        return Err(format!(
            "shape differs: {:?} x {} vs {:?} x {}",
            a.names,
            a.rows.len(),
            b.names,
            b.rows.len()
        ));
    }
    let mut worst: f64 = 0.0;
    for (ra, rb) in a.rows.iter().zip(&b.rows) {
        for (j, (x, y)) in ra.iter().zip(rb).enumerate() {
            let d = (x - y).abs();
            worst = worst.max(d);
            if d > atol + rtol * y.abs() {
                let col = if j == 0 { "time" } else { &a.names[j - 1] };
                return Err(format!("{col} at t={}: {x} vs {y}", ra[0]));
            }
        }
    }
    Ok(worst)
}

//! Per-instance data of the generic layer: state machine, logging, value lookup.
//! Nothing here is global: every `fmi2Instantiate` creates one `Instance<M>`.

use crate::sys;
use crate::variables::{VarType, Variable};
use crate::CoSimModel;
use std::ffi::{c_char, CString};
use std::path::PathBuf;

const INSTANCE_MAGIC: u64 = 0x454c_4b46_4d49_3249; // "ELKFMI2I"
const STATE_MAGIC: u64 = 0x454c_4b46_4d49_3253; // "ELKFMI2S"

/// FNV-1a (64 bit), continuing from `h`.
const fn fnv1a(bytes: &[u8], mut h: u64) -> u64 {
    let mut i = 0;
    while i < bytes.len() {
        h ^= bytes[i] as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    h
}

/// Per-model magic words. Every model's `.so` shares this layer, so a shared
/// magic would let a component (or FMU state) of one model pass the check of
/// another model's `.so` and be used with the wrong layout. The tag mixes the
/// model name, the layer version and the model's size into the magic.
pub(crate) struct Magic<M>(std::marker::PhantomData<M>);

impl<M: CoSimModel> Magic<M> {
    const TAG: u64 = {
        let h = fnv1a(M::MODEL_NAME.as_bytes(), 0xcbf2_9ce4_8422_2325);
        let h = fnv1a(&[0], h);
        let h = fnv1a(env!("CARGO_PKG_VERSION").as_bytes(), h);
        fnv1a(&(std::mem::size_of::<M>() as u64).to_le_bytes(), h)
    };
    /// First word of every live `Instance<M>`.
    pub(crate) const INSTANCE: u64 = INSTANCE_MAGIC ^ Self::TAG;
    /// First word of every live `FmuState<M>`.
    pub(crate) const STATE: u64 = STATE_MAGIC ^ Self::TAG;
}

/// FMI 2.0 Co-Simulation states (section 4.2.4). `StepInProgress` and
/// `StepCanceled` are never entered: asynchronous doStep is not supported.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum MachineState {
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 3,
    StepFailed = 4,
    Terminated = 5,
    Error = 6,
    Fatal = 7,
}

impl MachineState {
    pub(crate) fn bit(self) -> u32 {
        1 << (self as u8)
    }
    pub(crate) fn from_u8(b: u8) -> Option<Self> {
        use MachineState::*;
        Some(match b {
            1 => Instantiated,
            2 => InitializationMode,
            3 => StepComplete,
            4 => StepFailed,
            5 => Terminated,
            6 => Error,
            7 => Fatal,
            _ => return None,
        })
    }
}

/// Masks of the states in which each function may be called (FMI 2.0 CS table).
pub(crate) mod mask {
    use super::MachineState::*;
    const fn b(s: super::MachineState) -> u32 {
        1 << (s as u8)
    }
    pub const SET_DEBUG_LOGGING: u32 = b(Instantiated)
        | b(InitializationMode)
        | b(StepComplete)
        | b(StepFailed)
        | b(Terminated)
        | b(Error);
    pub const FREE_INSTANCE: u32 = SET_DEBUG_LOGGING | b(Fatal);
    pub const SETUP_EXPERIMENT: u32 = b(Instantiated);
    pub const ENTER_INIT: u32 = b(Instantiated);
    pub const EXIT_INIT: u32 = b(InitializationMode);
    pub const TERMINATE: u32 = b(StepComplete) | b(StepFailed);
    pub const RESET: u32 = SET_DEBUG_LOGGING;
    pub const GET: u32 =
        b(InitializationMode) | b(StepComplete) | b(StepFailed) | b(Terminated) | b(Error);
    pub const SET: u32 = b(Instantiated) | b(InitializationMode) | b(StepComplete);
    pub const FMU_STATE: u32 = SET_DEBUG_LOGGING;
    pub const DIRECTIONAL: u32 = GET;
    pub const SET_INPUT_DERIVATIVES: u32 =
        b(Instantiated) | b(InitializationMode) | b(StepComplete);
    pub const GET_OUTPUT_DERIVATIVES: u32 =
        b(StepComplete) | b(StepFailed) | b(Terminated) | b(Error);
    pub const DO_STEP: u32 = b(StepComplete);
    pub const GET_STATUS: u32 = b(StepComplete) | b(StepFailed) | b(Terminated);
}

/// Log categories (listed in `LogCategories` of the XML).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    StatusWarning = 1,
    StatusDiscard = 2,
    StatusError = 3,
    StatusFatal = 4,
    Calls = 5,
    All = 6,
}

pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logEvents",
        "Model events (phase changes, events located inside fmi2DoStep)",
    ),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Calls that return fmi2Discard"),
    (
        "logStatusError",
        "Calls that return fmi2Error (always logged)",
    ),
    (
        "logStatusFatal",
        "Calls that return fmi2Fatal (always logged)",
    ),
    ("logCalls", "Every FMI function call with its arguments"),
    ("logAll", "All of the above"),
];

impl Category {
    pub fn name(self) -> &'static str {
        LOG_CATEGORIES[self as usize].0
    }
}

#[derive(Debug, Clone, Copy)]
pub(crate) struct LogConfig {
    pub(crate) enabled: [bool; 7],
}

impl LogConfig {
    pub(crate) fn new(on: bool) -> Self {
        LogConfig { enabled: [on; 7] }
    }
    pub(crate) fn is_on(&self, c: Category) -> bool {
        matches!(c, Category::StatusError | Category::StatusFatal)
            || self.enabled[c as usize]
            || self.enabled[Category::All as usize]
    }
}

#[derive(Clone, Copy)]
pub(crate) struct VarIndex {
    pub(crate) idx: u32,
}

/// Value-reference lookup table, built once per instance.
pub(crate) enum Lookup {
    Dense(Vec<Option<VarIndex>>),
    Sparse(std::collections::HashMap<u32, VarIndex>),
}

impl Lookup {
    pub(crate) fn new(vars: &[Variable]) -> Self {
        let max = vars.iter().map(|v| v.value_reference).max().unwrap_or(0);
        if (max as usize) < 4 * vars.len() + 64 {
            let mut t = vec![None; max as usize + 1];
            for (i, v) in vars.iter().enumerate() {
                t[v.value_reference as usize] = Some(VarIndex { idx: i as u32 });
            }
            Lookup::Dense(t)
        } else {
            Lookup::Sparse(
                vars.iter()
                    .enumerate()
                    .map(|(i, v)| (v.value_reference, VarIndex { idx: i as u32 }))
                    .collect(),
            )
        }
    }
    #[inline]
    pub(crate) fn get(&self, vr: u32) -> Option<VarIndex> {
        match self {
            Lookup::Dense(t) => t.get(vr as usize).copied().flatten(),
            Lookup::Sparse(m) => m.get(&vr).copied(),
        }
    }
}

/// The `fmi2Component` behind the C pointer. `#[repr(C)]` with the magic
/// first: a foreign pointer is recognised by reading its first word.
#[repr(C)]
pub struct Instance<M: CoSimModel> {
    pub(crate) magic: u64,
    pub(crate) name: CString,
    pub(crate) logger: unsafe extern "C" fn(
        sys::fmi2ComponentEnvironment,
        sys::fmi2String,
        sys::fmi2Status,
        sys::fmi2String,
        sys::fmi2String,
        ...
    ),
    pub(crate) env: sys::fmi2ComponentEnvironment,
    pub(crate) log: LogConfig,
    pub(crate) state: MachineState,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) resource_dir: Option<PathBuf>,
    pub(crate) lookup: Lookup,
    pub(crate) vars: &'static [Variable],
    pub(crate) model: M,
    /// Keeps strings returned by fmi2GetString alive until the next call.
    pub(crate) strings: Vec<CString>,
}

/// What `fmi2GetFMUstate` hands out: a deep copy (no pointers into the instance).
/// `#[repr(C)]` with the magic first, as [`Instance`].
#[repr(C)]
pub(crate) struct FmuState<M: CoSimModel> {
    pub(crate) magic: u64,
    pub(crate) snapshot: Snapshot<M>,
}

#[derive(Clone)]
pub(crate) struct Snapshot<M: CoSimModel> {
    pub(crate) state: MachineState,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) model: M,
}

impl<M: CoSimModel> Instance<M> {
    /// Send a message through the master's logger, with the master's componentEnvironment.
    pub(crate) fn log(&self, status: sys::fmi2Status, cat: Category, msg: &str) {
        if !self.log.is_on(cat) {
            return;
        }
        // The message is passed as the printf format: escape '%'.
        let text = msg.replace('%', "%%").replace('\0', " ");
        let c_msg = CString::new(text).unwrap_or_default();
        let c_cat = CString::new(cat.name()).unwrap_or_default();
        unsafe {
            (self.logger)(
                self.env,
                self.name.as_ptr(),
                status,
                c_cat.as_ptr(),
                c_msg.as_ptr() as *const c_char,
            )
        };
    }

    pub(crate) fn calls_on(&self) -> bool {
        self.log.is_on(Category::Calls)
    }

    /// Log an error and move to the FMI error state.
    pub(crate) fn error(&mut self, func: &str, msg: &str) -> sys::fmi2Status {
        self.log(
            sys::fmi2Status_fmi2Error,
            Category::StatusError,
            &format!("{func}: {msg}"),
        );
        if self.state != MachineState::Fatal {
            self.state = MachineState::Error;
        }
        sys::fmi2Status_fmi2Error
    }

    pub(crate) fn discard(&self, func: &str, msg: &str) -> sys::fmi2Status {
        self.log(
            sys::fmi2Status_fmi2Discard,
            Category::StatusDiscard,
            &format!("{func}: {msg}"),
        );
        sys::fmi2Status_fmi2Discard
    }

    /// Check the call is allowed in the current state.
    pub(crate) fn check_state(&mut self, func: &str, allowed: u32) -> Result<(), sys::fmi2Status> {
        if self.state.bit() & allowed != 0 {
            Ok(())
        } else {
            let st = self.state;
            Err(self.error(
                func,
                &format!("illegal call sequence: not allowed in state {st:?}"),
            ))
        }
    }

    pub(crate) fn var(&self, vr: u32) -> Option<&'static Variable> {
        let vars = self.vars;
        self.lookup.get(vr).map(|i| &vars[i.idx as usize])
    }

    pub(crate) fn flush_events(&mut self) {
        let events = self.model.drain_events();
        for e in events {
            self.log(sys::fmi2Status_fmi2OK, Category::Events, &e);
        }
    }

    pub(crate) fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            model: self.model.clone(),
        }
    }

    pub(crate) fn restore(&mut self, s: &Snapshot<M>) {
        self.state = s.state;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.model = s.model.clone();
    }
}

/// Every Real and Integer parameter and input of `model` is finite and inside
/// its declared [min, max] (what the setters enforce).
pub(crate) fn check_declared_ranges<M: CoSimModel>(model: &M) -> Result<(), String> {
    use crate::variables::Causality;
    for v in M::variables() {
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            continue;
        }
        let x = match v.ty {
            VarType::Real => model.get_real(v.value_reference)?,
            VarType::Integer => f64::from(model.get_integer(v.value_reference)?),
            _ => continue,
        };
        v.check_value(x)
            .map_err(|e| format!("serialized state holds '{}' = {x}: {e}", v.name))?;
    }
    Ok(())
}

/// The first Real output or calculated parameter of `model` that is not
/// finite, as a message: the layer never returns fmi2OK with a NaN or an
/// infinity in an output (e.g. a strain x_e/b0 with b0 near the smallest
/// positive double).
pub(crate) fn non_finite_output<M: CoSimModel>(model: &M) -> Option<String> {
    use crate::variables::Causality;
    for v in M::variables() {
        if v.ty != VarType::Real
            || !matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter
            )
        {
            continue;
        }
        match model.get_real(v.value_reference) {
            Ok(x) if x.is_finite() => {}
            Ok(x) => {
                return Some(format!(
                    "output '{}' = {x} is not finite: the parameters or inputs are outside the model's numerical range",
                    v.name
                ))
            }
            Err(e) => return Some(format!("output '{}': {e}", v.name)),
        }
    }
    None
}

pub(crate) fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// Serialized FMU state layout (all little endian):
/// `b"ELKFMU2S"`, format version u32, GUID (len u64 + bytes), machine state u8,
/// time f64, start time f64, stop-time flag u8 + f64, model bytes (len u64 +
/// bytes), then the SHA-256 of all bytes before it (32 bytes).
///
/// Deserialisation checks, in order: header, version, length and checksum
/// (any changed byte is rejected), GUID, machine state, finite times, the
/// model's own checks ([`CoSimModel::deserialize`]), that every Real and
/// Integer parameter and input is finite and inside its declared [min, max],
/// and that the model's own record of time agrees with the restored clock
/// ([`CoSimModel::check_restored_time`]).
pub(crate) const SER_HEADER: &[u8; 8] = b"ELKFMU2S";
/// Format version: 1 without checksum (no longer accepted), 2 with.
pub(crate) const SER_VERSION: u32 = 2;
/// Length of the trailing checksum.
const SER_CHECKSUM_LEN: usize = 32;

fn checksum(bytes: &[u8]) -> [u8; SER_CHECKSUM_LEN] {
    use sha2::Digest;
    sha2::Sha256::digest(bytes).into()
}

pub(crate) fn serialize_snapshot<M: CoSimModel>(s: &Snapshot<M>, guid: &str) -> Vec<u8> {
    let mut w = crate::state_bytes::ByteWriter::new();
    w.bytes.extend_from_slice(SER_HEADER);
    w.u32(SER_VERSION)
        .str(guid)
        .u8(s.state as u8)
        .f64(s.time)
        .f64(s.start_time)
        .bool(s.stop_time.is_some())
        .f64(s.stop_time.unwrap_or(0.0))
        .bytes(&s.model.serialize());
    let sum = checksum(&w.bytes);
    w.bytes.extend_from_slice(&sum);
    w.finish()
}

pub(crate) fn deserialize_snapshot<M: CoSimModel>(
    bytes: &[u8],
    guid: &str,
) -> Result<Snapshot<M>, String> {
    if bytes.len() < 8 || &bytes[..8] != SER_HEADER {
        return Err("not a serialized state of this FMU (bad header)".into());
    }
    let mut r = crate::state_bytes::ByteReader::new(&bytes[8..]);
    let ver = r.u32()?;
    if ver != SER_VERSION {
        return Err(format!(
            "unsupported serialized state format version {ver} (this FMU reads version {SER_VERSION})"
        ));
    }
    if bytes.len() < 12 + SER_CHECKSUM_LEN {
        return Err(format!(
            "serialized state of {} bytes is truncated",
            bytes.len()
        ));
    }
    let (body, sum) = bytes.split_at(bytes.len() - SER_CHECKSUM_LEN);
    if checksum(body)[..] != sum[..] {
        return Err(format!(
            "serialized state checksum mismatch: the {} bytes were changed or truncated after fmi2SerializeFMUstate",
            bytes.len()
        ));
    }
    let mut r = crate::state_bytes::ByteReader::new(&body[12..]);
    let g = r.str()?;
    if g != guid {
        return Err(format!(
            "serialized state belongs to GUID {g}, this FMU is {guid}"
        ));
    }
    let st = r.u8()?;
    let state = MachineState::from_u8(st)
        .filter(|s| *s != MachineState::Fatal)
        .ok_or_else(|| format!("invalid machine state {st} in serialized state"))?;
    let time = r.f64()?;
    let start_time = r.f64()?;
    let has_stop = r.bool()?;
    let stop = r.f64()?;
    let model_bytes = r.bytes()?;
    r.finish()?;
    if !(time.is_finite() && start_time.is_finite() && (!has_stop || stop.is_finite())) {
        return Err(format!(
            "serialized state has a non-finite time (time {time}, start {start_time}, stop {stop})"
        ));
    }
    let model = M::deserialize(model_bytes)?;
    check_declared_ranges(&model)?;
    model
        .check_restored_time(time, start_time)
        .map_err(|e| format!("serialized state rejected: {e}"))?;
    Ok(Snapshot {
        state,
        time,
        start_time,
        stop_time: has_stop.then_some(stop),
        model,
    })
}

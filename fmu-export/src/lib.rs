//! Generic FMI 2.0 Co-Simulation layer for ElektRail models.
//!
//! A model implements [`CoSimModel`] (a variable table plus get/set/step/serialize),
//! and a one-line cdylib target invokes [`export_fmi2!`] to export the 34 FMI 2.0
//! common + Co-Simulation functions. `modelDescription.xml` is generated from the
//! same metadata by [`model_description_xml`]. See `docs/fmi-layer.md`.

pub mod abi;
mod export;
pub use export::EXPORTED_FUNCTIONS;
pub mod glibc;
pub mod harness;
mod instance;
pub mod models;
pub mod packaging;
pub mod ssp;
pub mod state_bytes;
pub mod sys;
pub mod uri;
pub mod variables;
pub mod xml;

pub use variables::{Causality, Initial, Start, VarType, Variability, Variable};
pub use xml::model_description_xml;

/// A model that can be exported as an FMI 2.0 Co-Simulation FMU.
///
/// The generic layer owns the FMI state machine, argument checking, logging,
/// time keeping and FMU-state handling; the model only sees validated calls:
/// - `set_*` is only called for a known value reference of the right type that is
///   settable in the current state, with a finite value inside `[min, max]`;
/// - `get_*` only for known value references of the right type;
/// - `do_step(t, h)` only after `exit_initialization` succeeded, with `h > 0` and
///   `t` equal to the end of the previous step (within float drift).
///
/// Every `Err(msg)` becomes `fmi2Error` with `msg` logged (category
/// `logStatusError`) and puts the instance in the FMI error state; a panic becomes
/// `fmi2Fatal`.
pub trait CoSimModel: Clone + Send + 'static {
    /// `modelName` and `modelIdentifier`: gives `<MODEL_NAME>.fmu` and
    /// `binaries/linux64/<MODEL_NAME>.so`.
    const MODEL_NAME: &'static str;
    const DESCRIPTION: &'static str;

    /// The variable table (unique value references across all types; no aliases).
    fn variables() -> &'static [Variable];

    /// GUID written into the XML and checked by `fmi2Instantiate`.
    /// Default: a hash of the model name, this crate's version and the whole
    /// variable table (so any change of the interface changes the GUID).
    fn guid() -> String {
        xml::default_guid::<Self>()
    }

    /// `<DefaultExperiment>` of the modelDescription (startTime, stopTime,
    /// stepSize, tolerance): what a master uses when the user gives nothing.
    /// Default: none.
    fn default_experiment() -> Option<xml::DefaultExperiment> {
        None
    }

    /// `fmi2SetupExperiment(toleranceDefined = true, tolerance)`: use
    /// `tolerance` (finite, > 0; the layer checked that) as the relative error
    /// tolerance of the model's error-controlled solver. `Ok(None)`: applied;
    /// `Ok(Some(msg))`: applied with an adjustment (e.g. clamped to the
    /// solver's range), returned as fmi2Warning with `msg` logged; `Err`:
    /// fmi2Error. Called in Instantiated only, so a later `fmi2Set*` of the
    /// model's own tolerance parameter overrides it. Default: the model has no
    /// error-controlled solver and the tolerance does not apply (`Ok(None)`;
    /// logged under logEvents by the layer).
    fn set_tolerance(&mut self, _tolerance: f64) -> Result<Option<String>, String> {
        Ok(None)
    }

    /// Whether [`CoSimModel::set_tolerance`] uses the tolerance (for the log
    /// and the documentation page). Default: false.
    fn uses_tolerance() -> bool {
        false
    }

    /// Fresh instance with all variables at their start values.
    /// `resource_dir` is the decoded `fmuResourceLocation` (None if the master passed none).
    fn new(resource_dir: Option<std::path::PathBuf>) -> Self;

    fn get_real(&self, vr: u32) -> Result<f64, String>;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;
    fn get_integer(&self, vr: u32) -> Result<i32, String> {
        Err(format!("no Integer variable with value reference {vr}"))
    }
    fn set_integer(&mut self, vr: u32, _value: i32) -> Result<(), String> {
        Err(format!("no Integer variable with value reference {vr}"))
    }
    fn get_boolean(&self, vr: u32) -> Result<bool, String> {
        Err(format!("no Boolean variable with value reference {vr}"))
    }
    fn set_boolean(&mut self, vr: u32, _value: bool) -> Result<(), String> {
        Err(format!("no Boolean variable with value reference {vr}"))
    }
    fn get_string(&self, vr: u32) -> Result<String, String> {
        Err(format!("no String variable with value reference {vr}"))
    }
    fn set_string(&mut self, vr: u32, _value: &str) -> Result<(), String> {
        Err(format!("no String variable with value reference {vr}"))
    }

    /// Called by `fmi2EnterInitializationMode` with the `startTime` of
    /// `fmi2SetupExperiment` (0 if not called). Outputs read in Initialization
    /// Mode must be the calculated initial values (FMI 2.0 InitialUnknowns), so
    /// a model whose outputs depend on the start time needs it here. Default: nothing.
    fn enter_initialization(&mut self, _start_time: f64) {}

    /// Called by `fmi2ExitInitializationMode`: validate parameters, build internal state.
    /// `start_time` is the `startTime` of `fmi2SetupExperiment` (0 if not called).
    fn exit_initialization(&mut self, start_time: f64) -> Result<(), String>;

    /// Advance from `t` to `t + h` (events are located inside the step).
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String>;

    /// Pointer-free, exact (bit-identical) snapshot of the complete model state.
    fn serialize(&self) -> Vec<u8>;
    /// Inverse of [`CoSimModel::serialize`]. Must reject (never panic on, never
    /// loop on) any byte string: check lengths, finite values and physical
    /// ranges, and the consistency of derived state with the parameters. The
    /// layer has already verified the checksum, and checks the declared
    /// [min, max] of parameters and inputs afterwards.
    fn deserialize(bytes: &[u8]) -> Result<Self, String>;

    /// Called on a deserialised state (after [`CoSimModel::deserialize`] and
    /// the declared-range check) with the layer's restored clock: `time`
    /// (the current communication point) and `start_time`. Reject a state
    /// whose own record of time disagrees, e.g. a step log whose steps do not
    /// follow on from each other or do not add up to `time`
    /// ([`crate::state_bytes::check_step_times`]). Default: accept.
    fn check_restored_time(&self, _time: f64, _start_time: f64) -> Result<(), String> {
        Ok(())
    }

    /// Called by `fmi2SetFMUstate` before `state` replaces `self`: reject a
    /// state whose configuration does not fit this instance (e.g. a take-off
    /// state into a landing instance). Default: accept.
    fn check_restore(&self, _state: &Self) -> Result<(), String> {
        Ok(())
    }

    /// Messages about events since the last call (logged under `logEvents` after
    /// `exit_initialization` and each `do_step`). Default: none.
    fn drain_events(&mut self) -> Vec<String> {
        Vec::new()
    }
}

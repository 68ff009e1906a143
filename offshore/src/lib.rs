//! # elektrail-offshore
//!
//! The coupled offshore landing and take-off of an AP3-like tethered aircraft
//! on the ElektRail carriage on a floating platform (issue 13): the one path
//! the CLI (`elektrail land`, `elektrail launch`), the campaigns, the tests
//! and the benchmarks call. Physics from `elektrail-model` (carriage + BLLS,
//! Müller, Elhashash & Gollnick 2022), `wave-motion` (sea → platform → deck)
//! and `elektrail-aircraft` (aircraft, wind, navigation, tether). No I/O.
//!
//! Modules, named for the concepts: [`approach`] (the free aircraft's start
//! and coupling step, shared with UavApproach.fmu), [`deck`] (deck kinematics where the
//! carriage is, sampled sparsely), [`sync`] (release timing, motor
//! tracking), [`interface`] (lateral, vertical, yaw actuators), [`criteria`]
//! (tolerances, margins), [`hold_down`] (lift in excess of the weight on the
//! carriage), [`record`], [`scenario`] (inputs, seeds),
//! [`landing`] (the landing: aircraft + controller), [`landing_controller`]
//! (the steppable carriage side: release, carriage, actuators, capture
//! judgement, wave-off; ElektRail.fmu's landing mode calls it too), [`launch`] (take-off on the moving deck),
//! [`rail`] (the carriage alone on a moving rail: `elektrail run`),
//! [`replay`] (a record's seed and inputs read back).
//! Models, assumptions and limits: docs/offshore-landing.md.

pub mod approach;
pub mod criteria;
pub mod deck;
pub mod error;
pub mod fixed;
pub mod hold_down;
pub mod interface;
pub mod landing;
pub mod landing_controller;
pub mod launch;
pub mod rail;
pub mod record;
pub mod replay;
pub mod scenario;
pub mod sync;

pub use criteria::{Criterion, Relative, Tolerances};
pub use error::OffshoreError;
pub use interface::{Actuator, InterfaceConfig};
pub use landing::{land, land_with_trace};
pub use launch::{launch, launch_with_trace, LaunchInputs, LaunchRecord};
pub use record::{LandingRecord, Outcome, TracePhase, TraceRow};
pub use replay::{Replay, ReplayError};
pub use scenario::{ApproachSetup, Coupling, LandingInputs, Seeds, StepSchedule, TetherAnchor};

//! # elektrail-model
//!
//! System dynamics of the ElektRail carriage with bungee launch-and-landing
//! boosters (BLLS), after Müller, Elhashash & Gollnick, *Energies* 2022, 15, 2502,
//! §2.2 (eqs. 1–26, Tables 1–7) and §3.1 (eqs. 27–31, Tables 8–13).
//! Physics only: no I/O, no FFI. SI units throughout.
//!
//! ```
//! use elektrail_model::{simulate_phase, PaperPhase, Parameters, Tolerances};
//! let p = Parameters::default(); // Tables 4–7
//! let r = simulate_phase(&p, PaperPhase::LandingDeceleration, Tolerances::default()).unwrap();
//! assert!(r.delta_v_m_s < -24.9 && r.distance_m > 9.0);
//! assert!(r.work.relative_residual < 1e-6); // work–energy balance closes
//! ```
//!
//! Modules follow the physical concepts: [`cord`] (eqs. 1–3), [`forces`]
//! (eqs. 4–12), [`segment`] (eqs. 13–22, 24–26 for one coupled group),
//! [`phase`] (Table 1 phases), [`sizing`] (eqs. 23, 27–31), [`run`] (a whole
//! landing or take-off, steppable for co-simulation), [`reproduction`]
//! (Tables 8–13 side by side), [`ode`] (the integrator); [`number`] shows
//! numbers in error messages.

pub mod cord;
pub mod forces;
pub mod number;
pub mod ode;
pub mod params;
pub mod phase;
pub mod reproduction;
pub mod run;
pub mod segment;
pub mod sizing;

pub use forces::{Environment, Group, Side};
pub use ode::Tolerances;
pub use params::{Blls, EomForm, MotorLaw, ParamError, Parameters};
pub use phase::{simulate_phase, ModelError, PaperPhase, PhaseResult};
pub use reproduction::{reproduce, Reproduction};
pub use run::{Inputs, Operation, Outputs, Run, RunConfig, RunPhase};

//! # elektrail-aircraft
//!
//! An AP3-like tethered aircraft on final approach to the ElektRail carriage,
//! and its environment: point-mass 3-D flight physics ([`aero`], [`aircraft`]),
//! an autopilot ([`autopilot`]), wind with shear, Dryden turbulence and a
//! 1 − cosine gust ([`wind`], [`dryden`], [`gust`]), the navigation sensor the
//! synchronisation uses ([`nav`]), the tether's force law ([`tether`]) and the
//! initial dispersion on final ([`dispersion`]). Physics only: no I/O, no FFI.
//! SI units, angles in rad.
//!
//! ## Frame A (approach frame) and conventions
//! Inertial, fixed to the platform's *mean* position (no wave motion); origin at
//! the mean position of the capture zone's interface point; x horizontal along
//! the rail in the landing direction, y to the left (port), z up. The aircraft
//! moves in +x when landing. Wind direction `from_rad` is relative to the rail:
//! 0 = pure headwind (air moving in −x), +π/2 = from the left. Attitude: body
//! axes x forward, y left, z up; roll > 0 right wing down, pitch > 0 nose up,
//! yaw > 0 nose left of +x (about +z).
//!
//! ## Trim, and the paper's C_l
//! At 25 m/s the aircraft carries its weight with C_L = 2 m g/(ρ V² S) ≈ 0.564
//! (Table 5: m = 317 kg, S = 14.4 m², ρ = 1.225 kg/m³); the paper's
//! C_l,uav = 1.5 "with high-lift system" would give 2.66 × the weight, so the
//! approach here flies trimmed on the AP2-derived polar ([`params`]).
//!
//! ```
//! use elektrail_aircraft::{Aircraft, AircraftParams, AutopilotConfig, InitialDispersion,
//!                          TetherLaw, Wind, WindConfig};
//! use nalgebra::Vector3;
//! // 8 m/s headwind at 20 ft, no turbulence; 600 m before the capture point.
//! let mut wind = Wind::new(WindConfig::steady(8.0, 0.0), 7).unwrap();
//! let w0 = wind.velocity_at(0.0, &Vector3::new(-600.0, 0.0, 30.0));
//! let mut ac = Aircraft::on_final(AircraftParams::default(), AutopilotConfig::default(),
//!                                 600.0, &InitialDispersion::default(), &w0).unwrap();
//! let tether = TetherLaw::Slack;
//! let dt = 0.01;
//! while ac.state().pos.x < 0.0 {
//!     let s = ac.state().clone();
//!     let w = wind.velocity_at(s.t, &s.pos);
//!     let f = tether.force(&s.pos, &s.vel, &Vector3::zeros(), &Vector3::zeros());
//!     ac.step(dt, &w, &f).unwrap();
//!     wind.advance(dt, s.airspeed, s.pos.z).unwrap();
//! }
//! let s = ac.state();
//! assert!((s.airspeed - 25.0).abs() < 0.5);        // airspeed held
//! assert!(s.vel.x < 20.0);                          // the headwind lowers the ground speed
//! assert!(s.pos.z.abs() < 0.5 && s.pos.y.abs() < 0.1);
//! ```

pub mod aero;
pub mod aircraft;
pub mod autopilot;
pub mod dispersion;
pub mod dryden;
pub mod error;
mod fmath;
pub mod gust;
pub mod nav;
mod noise;
pub mod params;
pub mod state;
pub mod tether;
pub mod wind;

pub use aero::{AeroForces, AirFrame};
pub use aircraft::Aircraft;
pub use autopilot::{AutopilotConfig, FlightMode};
pub use dispersion::{DispersionSigma, InitialDispersion};
pub use dryden::{DrydenConfig, DrydenScales};
pub use error::AircraftError;
pub use gust::OneMinusCosineGust;
pub use nav::{NavConfig, NavMeasurement, NavSensor};
pub use params::AircraftParams;
pub use state::{AircraftState, Work};
pub use tether::TetherLaw;
pub use wind::{Shear, Wind, WindConfig, TURBULENCE_GRID_S};

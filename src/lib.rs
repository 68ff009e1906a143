//! ElektRail offshore toolkit: the `elektrail` CLI's commands, plotting and
//! output formats over the model crates (`elektrail-model`, `wave-motion`).
pub mod campaign;
pub mod cli;
pub mod input;
pub mod optimise;
pub mod output;
pub mod plot;

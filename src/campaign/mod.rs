//! Monte Carlo landing-success campaigns: over a site's sea states and
//! winds, how often does the offshore landing (or take-off) succeed, why does
//! it fail, what operability does that give, and what rail and window does a
//! target success rate need.
//!
//! * [`scenario`]: the TOML scenario (and the embedded default), validated with file/line/field errors;
//!   [`platform`]: its platform, a preset or an RAO table file (recorded in campaign.json).
//! * [`site`]: a joint wind–Hs–Tp site model (Li, Gao & Moan 2013) discretised to a scatter diagram.
//! * [`plan`]: conditions, samples and chunks; [`seed`]: per-sample seeds from the master seed and index.
//! * [`evaluator`]: the one-sample interface the campaign is generic over; [`offshore`]: the real one (one coupled offshore landing per sample).
//! * [`cpu`]: process and thread CPU clocks (the campaign's CPU-time report).
//! * [`runner`]: parallel, resumable, sharded runs and merging; [`store`]: the directory layout.
//! * [`record`], [`results`], [`stats`], [`plots`]: samples.csv, summaries, Wilson intervals, figures.
pub mod cpu;
pub mod evaluator;
pub mod offshore;
pub mod plan;
pub mod platform;
pub mod plots;
pub mod record;
pub mod results;
pub mod runner;
pub mod scenario;
pub mod seed;
pub mod site;
pub mod stats;
pub mod store;

pub use evaluator::{Condition, Evaluator, Operation, Outcome, Sample, WindDist};
pub use plan::Plan;
pub use runner::{merge, run, Options, Report, Shard};
pub use scenario::{Scenario, ScenarioError};

//! A campaign's plan: the conditions (sea state × operation) in order, the
//! samples of each, and how they are cut into chunks. Sample `i` belongs to
//! condition `i / samples_per_condition`; its seed is
//! [`sample_seed`](super::seed::sample_seed)`(master_seed, i)`.

use std::sync::Arc;

use super::evaluator::{Condition, Sample, WindDist};
use super::scenario::{check_sea_state, Scenario, SeaStates, WindDirection, WindSource};
use super::seed::{sample_seed, uniform};
use super::site::{discretise, wind_quantile};

/// Stream tag of the campaign's wind-speed draw (see [`uniform`]).
const WIND_STREAM: u64 = 0x5749_4E44; // "WIND"
/// MIL-HDBK-1797's W₂₀ reference height: 20 ft [m] (the aircraft model's).
pub use elektrail_aircraft::wind::H20_M;

/// (Hs, Tp, occurrence, Hs bin, Tp bin, wind, validity warnings) of one sea state.
type SeaRow = (
    f64,
    f64,
    Option<f64>,
    Option<(f64, f64)>,
    Option<(f64, f64)>,
    WindDist,
    Vec<wave_motion::validity::Finding>,
);

/// Occurrence that the campaign does not simulate (counted as not operable).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct Unsimulated {
    /// Outside the scatter diagram's grid.
    pub outside_grid: f64,
    /// Cells below the scenario's `min_probability`.
    pub below_min_probability: f64,
    /// Cells outside the sea-state/platform model's range ([`check_sea_state`]).
    pub outside_model_range: f64,
    /// Where the published joint fit is not a distribution.
    pub invalid_fit: f64,
}

/// The plan.
#[derive(Debug, Clone)]
pub struct Plan {
    pub conditions: Vec<Condition>,
    pub samples_per_condition: u64,
    pub chunk_size: u64,
    pub master_seed: u64,
    pub unsimulated: Unsimulated,
    /// Whether the sea states carry occurrence probabilities.
    pub has_occurrence: bool,
    rail_heading_rad: f64,
    direction: WindDirection,
    shear_exponent: f64,
}

impl Plan {
    /// Build the plan of a validated scenario.
    pub fn new(s: &Scenario) -> Plan {
        let mut sea: Vec<SeaRow> = Vec::new();
        let mut un = Unsimulated::default();
        let mut has_occurrence = true;
        let platform = &s.platform;
        match &s.sea {
            SeaStates::Site {
                model,
                hs_edges_m,
                tp_edges_s,
                min_probability,
                ..
            } => {
                let d = discretise(model, hs_edges_m, tp_edges_s);
                un.outside_grid = d.outside_mass;
                un.invalid_fit = d.invalid_mass;
                let edges = Arc::new(d.wind_edges_m_s.clone());
                for c in d.cells {
                    let check = check_sea_state(c.hs_m, c.tp_s, platform);
                    if check.is_err() {
                        un.outside_model_range += c.probability;
                    } else if c.probability < *min_probability {
                        un.below_min_probability += c.probability;
                    } else {
                        let wind = match s.wind_source {
                            WindSource::Site => WindDist::Cdf {
                                cdf: c.wind_cdf.clone(),
                                edges: edges.clone(),
                            },
                            WindSource::Fixed(u) => WindDist::Fixed(u),
                        };
                        sea.push((
                            c.hs_m,
                            c.tp_s,
                            Some(c.probability),
                            Some(c.hs_bin_m),
                            Some(c.tp_bin_s),
                            wind,
                            check.unwrap_or_default(),
                        ));
                    }
                }
            }
            SeaStates::List(l) => {
                has_occurrence = l.iter().all(|x| x.2.is_some());
                for &(hs, tp, p, u10) in l {
                    let u = match (u10, &s.wind_source) {
                        (Some(u), _) => u,
                        (None, WindSource::Fixed(u)) => *u,
                        (None, WindSource::Site) => 0.0,
                    };
                    // validated by the scenario: only its warnings remain
                    let w = check_sea_state(hs, tp, platform).unwrap_or_default();
                    sea.push((hs, tp, p, None, None, WindDist::Fixed(u), w));
                }
            }
        }
        let mut conditions = Vec::new();
        for &op in &s.operations {
            for (hs, tp, p, hb, tb, w, v) in &sea {
                conditions.push(Condition {
                    id: conditions.len(),
                    operation: op,
                    hs_m: *hs,
                    tp_s: *tp,
                    probability: *p,
                    hs_bin_m: *hb,
                    tp_bin_s: *tb,
                    wind: w.clone(),
                    validity: v.clone(),
                });
            }
        }
        Plan {
            conditions,
            samples_per_condition: s.samples_per_sea_state,
            chunk_size: s.chunk_size,
            master_seed: s.master_seed,
            unsimulated: un,
            has_occurrence,
            rail_heading_rad: s.rail_heading_rad,
            direction: s.wind_direction,
            shear_exponent: s.shear_exponent,
        }
    }

    /// Total number of samples.
    pub fn n_samples(&self) -> u64 {
        self.conditions.len() as u64 * self.samples_per_condition
    }

    /// Number of chunks.
    pub fn n_chunks(&self) -> u64 {
        self.n_samples().div_ceil(self.chunk_size)
    }

    /// Sample indices of chunk `c`.
    pub fn chunk_range(&self, c: u64) -> std::ops::Range<u64> {
        let a = c * self.chunk_size;
        a..(a + self.chunk_size).min(self.n_samples())
    }

    /// Condition of sample `i`.
    pub fn condition_of(&self, i: u64) -> &Condition {
        &self.conditions[(i / self.samples_per_condition) as usize]
    }

    /// Direction the wind comes from relative to the rail's +x [rad].
    pub fn wind_from_rad(&self) -> f64 {
        match self.direction {
            // waves travel along global +x; the rail axis is at rail_heading from
            // it; wind blowing with the waves comes from the opposite direction.
            WindDirection::WithWaves => wrap(std::f64::consts::PI - self.rail_heading_rad),
            WindDirection::FromRail(a) => wrap(a),
        }
    }

    /// The campaign's draws for sample `i`: seed and wind.
    pub fn sample(&self, i: u64) -> Sample {
        let seed = sample_seed(self.master_seed, i);
        let u10 = match &self.condition_of(i).wind {
            WindDist::Fixed(u) => *u,
            WindDist::Cdf { cdf, edges } => wind_quantile(cdf, edges, uniform(seed, WIND_STREAM)),
        };
        Sample {
            index: i,
            seed,
            u10_m_s: u10,
            w20_m_s: u10 * (H20_M / 10.0).powf(self.shear_exponent),
            wind_from_rad: self.wind_from_rad(),
        }
    }
}

/// Wrap an angle into (−π, π].
fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let mut x = a.rem_euclid(t);
    if x > std::f64::consts::PI {
        x -= t;
    }
    x
}

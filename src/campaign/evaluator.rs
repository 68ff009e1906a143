//! What a campaign samples: one condition (sea state, wind, operation) and
//! one seed in, one judged landing or take-off out. The campaign machinery is
//! generic over the [`Evaluator`], so it is tested with synthetic evaluators
//! and runs the real offshore landing through the same path.

use std::sync::Arc;

/// Operation on the rail.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Operation {
    Landing,
    Takeoff,
}

impl Operation {
    /// Name in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Landing => "landing",
            Self::Takeoff => "takeoff",
        }
    }
}

/// Wind speed of a condition: fixed, or drawn per sample from the
/// conditional distribution of U₁₀ in the sea state's cell.
#[derive(Debug, Clone, PartialEq)]
pub enum WindDist {
    /// U₁₀ [m/s].
    Fixed(f64),
    /// CDF at the upper edges of `edges` [m/s] (len(edges) = len(cdf) + 1).
    Cdf { cdf: Vec<f64>, edges: Arc<Vec<f64>> },
}

/// One condition of a campaign: a sea state with its occurrence, the wind
/// distribution and the operation. Samples are grouped by condition.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    /// Index in the plan.
    pub id: usize,
    pub operation: Operation,
    /// Significant wave height Hs [m] (0 = calm: fixed-ground deck).
    pub hs_m: f64,
    /// Peak period Tp [s].
    pub tp_s: f64,
    /// Occurrence probability of the sea state (None for a grid without occurrences).
    pub probability: Option<f64>,
    /// Scatter-diagram bins when the sea state is a cell [m], [s].
    pub hs_bin_m: Option<(f64, f64)>,
    pub tp_bin_s: Option<(f64, f64)>,
    pub wind: WindDist,
    /// Validity warnings of the sea state (`wave_motion::validity`, as
    /// `elektrail land` prints them: DNV-RP-C205 limiting steepness, small
    /// angles above 10°): simulated, flagged in the summaries.
    pub validity: Vec<wave_motion::validity::Finding>,
}

/// The per-sample inputs drawn by the campaign.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Global index in the campaign.
    pub index: u64,
    /// Seed handed to the landing model ([`super::seed::sample_seed`]).
    pub seed: u64,
    /// 1-hour mean wind speed at 10 m, U₁₀ [m/s].
    pub u10_m_s: f64,
    /// Mean wind at 20 ft (6.096 m), W₂₀ [m/s] (MIL-HDBK-1797's reference).
    pub w20_m_s: f64,
    /// Direction the wind comes from, relative to the rail's +x axis [rad]
    /// (0 = headwind for an aircraft moving along +x).
    pub wind_from_rad: f64,
}

/// A judged sample, as the campaign records it.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub success: bool,
    /// First criterion to fail (time order), None on success.
    pub first_failed: Option<String>,
    /// (tolerance − |value|)/tolerance per criterion, in [`Evaluator::criteria`] order.
    pub margins: Vec<f64>,
    /// Capture instant after the window opened [s]; NaN when nothing was captured.
    pub capture_time_s: f64,
    /// How long every criterion held together inside the window [s].
    pub window_s: f64,
    /// Where the carriage stopped on the rail [m] and the rail length [m].
    pub stop_x_m: f64,
    pub rail_length_m: f64,
    pub peak_uav_accel_m_s2: f64,
    pub peak_carriage_accel_m_s2: f64,
    /// Hold-down force the interface must provide [N].
    pub hold_down_n: f64,
}

/// One landing (or take-off) judged for a condition and a sample.
pub trait Evaluator: Sync {
    /// Names of the criteria whose margins [`Outcome::margins`] holds, in order.
    fn criteria(&self) -> Vec<String>;
    /// Name of the criterion "the carriage stops within the rail" (for sizing), if any.
    fn rail_criterion(&self) -> Option<String>;
    /// Where the carriage stops in the model's calm fixed-ground landing with
    /// the same system (rail coordinate [m]), the reference of the sizing.
    fn fixed_ground_stop_m(&self) -> Option<f64> {
        None
    }
    /// Judge one sample. An `Err` is a model error (not a failed landing):
    /// it stops the campaign, naming the sample.
    fn evaluate(&self, condition: &Condition, sample: &Sample) -> Result<Outcome, String>;
    /// Whether the landing (or take-off) of outcome `o` was attempted: false
    /// for a sample judged failed without one (e.g. the wind over the
    /// scenario's limit), which the campaign's report counts apart.
    fn attempted(&self, o: &Outcome) -> bool {
        let _ = o;
        true
    }
}

//! The results of a finished campaign, computed from its chunk files only
//! (so a single run and a merge of shards write the same bytes): samples.csv,
//! the per-sea-state summary (CSV + JSON), operability over the scatter
//! diagram, sizing, plots, and `manifest.json` last.

use std::collections::BTreeMap;
use std::path::Path;

use serde::Serialize;

use super::offshore::not_attempted_reason;
use super::plan::{Plan, Unsimulated};
use super::record::{header, Record};
use super::scenario::Scenario;
use super::stats::{percentile, weighted_operability, wilson, Interval, Stratum, Z95};
use super::store::{write_atomic, Dir, Meta, RESULT_FILES};
use crate::cli::verdict::CliError;

/// Margin percentiles reported per criterion.
pub const PERCENTILES: [(&str, f64); 4] =
    [("p01", 0.01), ("p05", 0.05), ("p50", 0.50), ("p95", 0.95)];
/// The paper's rail lengths for landing and take-off, L_l and L_t (Table 12 / eqs. 27–28) [m].
pub const PAPER_L_LANDING_M: f64 = 19.3;
pub const PAPER_L_TAKEOFF_M: f64 = 18.3;

/// Percentiles of one criterion's margin in one condition.
#[derive(Debug, Clone, Serialize)]
pub struct MarginStats {
    pub criterion: String,
    /// Samples where the criterion held (margin ≥ 0).
    pub held: u64,
    /// Samples where it was evaluated (margin not NaN).
    pub evaluated: u64,
    pub min: f64,
    pub p01: f64,
    pub p05: f64,
    pub p50: f64,
    pub p95: f64,
}

/// One condition's summary.
#[derive(Debug, Clone, Serialize)]
pub struct ConditionSummary {
    pub condition: usize,
    pub operation: String,
    pub hs_m: f64,
    pub tp_s: f64,
    pub hs_bin_m: Option<(f64, f64)>,
    pub tp_bin_s: Option<(f64, f64)>,
    pub probability: Option<f64>,
    pub n: u64,
    pub successes: u64,
    /// Success probability with its Wilson 95 % interval.
    pub success: Interval,
    /// Count of samples per first-failed criterion (every criterion listed).
    pub first_failed: BTreeMap<String, u64>,
    pub margins: Vec<MarginStats>,
    pub mean_u10_m_s: f64,
    pub sizing: Sizing,
    /// Validity warnings of the sea state (DNV-RP-C205 limiting steepness,
    /// small angles above 10°; `wave_motion::validity`): the sea state was
    /// simulated, its results are flagged.
    pub validity_warnings: Vec<String>,
}

impl ConditionSummary {
    /// The warned quantities (`steepness`, `roll`, `pitch`), `;`-joined: the
    /// `validity_warning` column of summary.csv (empty: none).
    pub fn validity_flag(&self) -> String {
        self.validity_warnings
            .iter()
            .map(|w| w.split(':').next().unwrap_or(""))
            .collect::<Vec<_>>()
            .join(";")
    }
}

/// What the current design needs in one condition, sized on the samples
/// where a landing (or take-off) was attempted: a sample the campaign judged
/// without running one ([`not_attempted_reason`]: over the wind limit, or
/// refused by the aircraft model) has no stop and no capture, and no rail or
/// window could change that, so it is counted apart ([`Self::not_attempted`],
/// [`Self::not_attempted_fraction`]) instead of making every windy sea state
/// "not reached". Of the attempted landings, only the captured ones size
/// the rail (their carriages stop an aircraft); the others' empty carriages
/// are reported beside it ([`Self::uncaptured_stop_max_m`]).
#[derive(Debug, Clone, Serialize)]
pub struct Sizing {
    pub target_success: f64,
    /// Samples where a landing (take-off) was attempted: the sizing's `n`.
    pub attempted: u64,
    /// Samples not attempted, per reason (their `first_failed`: `w20_m_s`,
    /// `approach_wind`, `approach_refused:FIELD`, `takeoff_refused:FIELD`).
    pub not_attempted: BTreeMap<String, u64>,
    /// Share of the condition's samples not attempted [-] (0 … 1): the
    /// share of the sea state's time the landing is not attempted.
    pub not_attempted_fraction: f64,
    /// Shortest rail on which at least the target share of the carriages
    /// that have to stop an aircraft stop [m]. A landing: over the
    /// *captured* landings of the attempted ones ([`Self::captured`]), the
    /// ⌈target·captured⌉-th smallest stop position; an uncaptured landing's
    /// `stop_x_m` is the empty carriage's (a wave-off) or its start (never
    /// launched), shorter than a loaded one, so it is never part of this
    /// quantile (it is reported apart, [`Self::uncaptured_stop_max_m`]). A
    /// take-off: over the attempted take-offs, the ⌈target·attempted⌉-th
    /// smallest stop of the carriage after the release. The carriage's
    /// motion does not depend on the rail length simulated (it only judges
    /// `stop_x_m`), so a stop past its end is the rail that sample needs; a
    /// carriage without a stop position counts as longer than any. None when
    /// that order statistic is such a carriage ("not reached"), when no
    /// landing was captured ("none captured") or nothing was attempted.
    pub rail_needed_m: Option<f64>,
    /// Attempted landings captured inside the simulated window: the `n` of
    /// the landing's rail quantile (None for a take-off).
    pub captured: Option<u64>,
    /// The farthest stop of the carriages of the attempted landings that
    /// were not captured (the empty carriage after a wave-off; a carriage
    /// never launched stays at its start) [m]: the rail must hold these
    /// too, so it is reported beside [`Self::rail_needed_m`] — not folded
    /// into it, a maximum is not a quantile. None for a take-off or when
    /// every attempted landing was captured (or none has a stop position).
    pub uncaptured_stop_max_m: Option<f64>,
    /// Fraction of *all* the condition's samples captured inside the
    /// simulated window (None for a take-off: nothing is captured).
    pub captured_fraction: Option<f64>,
    /// Fraction of the attempted samples captured inside the simulated
    /// window (None for a take-off or when nothing was attempted).
    pub captured_fraction_of_attempted: Option<f64>,
    /// Shortest synchronisation window (from its opening) inside which at
    /// least the target share of the *attempted* landings were captured
    /// [s]: the ⌈target·attempted⌉-th smallest capture time. None ("not
    /// reached") when fewer were captured inside the simulated window (a
    /// longer window, `[params] t_sync`, would have to be simulated to size
    /// it), when nothing was attempted, and for a take-off.
    pub window_needed_s: Option<f64>,
}

/// [`Sizing::rail_needed_m`] / [`Sizing::window_needed_s`] in words.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SizingStatus {
    /// Sized: the value is the order statistic.
    Reached,
    /// Rail: more than 1 − target of the carriages sized (a landing's:
    /// the captured ones) have no stop position. Window: fewer than the
    /// target share of the attempted landings were captured inside the
    /// simulated window.
    NotReached,
    /// Rail of a landing: landings were attempted, none was captured, so
    /// no carriage stopped an aircraft: nothing to size (never a number
    /// from the empty carriages' stops).
    NoneCaptured,
    /// No sample of the condition was attempted: nothing to size.
    NoneAttempted,
    /// A take-off's window: nothing is captured.
    NotApplicable,
}

impl SizingStatus {
    /// The `rail_status` / `window_status` value of sizing.csv.
    pub fn name(self) -> &'static str {
        match self {
            Self::Reached => "reached",
            Self::NotReached => "not_reached",
            Self::NoneCaptured => "none_captured",
            Self::NoneAttempted => "none_attempted",
            Self::NotApplicable => "not_applicable",
        }
    }
    /// As the printed report shows it, `value` when reached.
    fn shown(self, value: Option<f64>, decimals: usize) -> String {
        match (self, value) {
            (Self::Reached, Some(v)) => format!("{v:.decimals$}"),
            (Self::NotReached, _) => "not reached".into(),
            (Self::NoneCaptured, _) => "none captured".into(),
            (Self::NoneAttempted, _) => "none attempted".into(),
            _ => "-".into(),
        }
    }
}

impl Sizing {
    fn status(&self, value: Option<f64>) -> SizingStatus {
        if value.is_some() {
            SizingStatus::Reached
        } else if self.attempted == 0 {
            SizingStatus::NoneAttempted
        } else {
            SizingStatus::NotReached
        }
    }
    /// Whether [`Self::rail_needed_m`] was reached.
    pub fn rail_status(&self) -> SizingStatus {
        if self.rail_needed_m.is_none() && self.attempted > 0 && self.captured == Some(0) {
            SizingStatus::NoneCaptured
        } else {
            self.status(self.rail_needed_m)
        }
    }
    /// Whether [`Self::window_needed_s`] was reached (not applicable to a take-off).
    pub fn window_status(&self) -> SizingStatus {
        if self.captured_fraction.is_none() {
            SizingStatus::NotApplicable
        } else {
            self.status(self.window_needed_s)
        }
    }
    /// `reason=count;…` of the samples not attempted (empty: none), the
    /// `not_attempted_reasons` column of sizing.csv.
    pub fn not_attempted_reasons(&self) -> String {
        self.not_attempted
            .iter()
            .map(|(k, n)| format!("{k}={n}"))
            .collect::<Vec<_>>()
            .join(";")
    }
}

/// Operability of one operation over the scatter diagram.
#[derive(Debug, Clone, Serialize)]
pub struct Operability {
    pub operation: String,
    /// Occurrence of the simulated sea states.
    pub simulated_probability: f64,
    /// Occurrence-weighted success over the simulated sea states, with a
    /// Wilson 95 % interval at Kish's effective sample size.
    pub over_simulated: Interval,
    pub effective_samples: f64,
    /// Over the whole site: unsimulated occurrence counted as not operable
    /// (= simulated_probability × over_simulated).
    pub over_site: Interval,
    pub unsimulated: Unsimulated,
}

/// `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub scenario: String,
    pub criteria: Vec<String>,
    pub samples: u64,
    pub conditions: Vec<ConditionSummary>,
    pub operability: Vec<Operability>,
    /// Reference rail lengths [m]: the paper's and this model's on fixed ground.
    pub paper_rail_landing_m: f64,
    pub paper_rail_takeoff_m: f64,
    pub model_fixed_ground_landing_m: f64,
    pub model_fixed_ground_takeoff_m: f64,
    /// L = max(L_l, L_t) (eq. 30), the landing model's default rail length.
    pub model_fixed_ground_system_m: f64,
    /// Where the carriage stops in the calm fixed-ground landing of the same
    /// model and system (rail coordinate) [m]: the like-for-like reference of
    /// `rail_needed_m`.
    pub fixed_ground_stop_m: Option<f64>,
    pub t_sync_s: f64,
}

impl Summary {
    /// The sizing's target success probability (the scenario's
    /// `target_success`, as each condition's sizing records it; 0.99 for a
    /// summary without conditions).
    pub fn target_success(&self) -> f64 {
        self.conditions
            .first()
            .map(|c| c.sizing.target_success)
            .unwrap_or(0.99)
    }
}

fn sizing(recs: &[&Record], target: f64, takeoff: bool) -> Sizing {
    let n = recs.len();
    let mut not_attempted: BTreeMap<String, u64> = BTreeMap::new();
    let mut attempted: Vec<&Record> = Vec::with_capacity(n);
    for r in recs {
        match not_attempted_reason(&r.first_failed) {
            Some(why) => *not_attempted.entry(why.to_string()).or_insert(0) += 1,
            None => attempted.push(r),
        }
    }
    let m = attempted.len();
    // the ⌈target·len⌉-th smallest of `v` (1-based; `v` sorted, `of` the
    // samples it is over, those missing from `v` longer than any)
    let kth = |v: &[f64], of: usize| {
        let k = ((target * of as f64) - 1e-9).ceil().max(1.0) as usize;
        if of == 0 {
            None
        } else {
            v.get(k - 1).copied()
        }
    };
    let sorted = |it: &mut dyn Iterator<Item = f64>| {
        let mut v: Vec<f64> = it.filter(|x| x.is_finite()).collect();
        v.sort_by(f64::total_cmp);
        v
    };
    let caps = sorted(&mut attempted.iter().map(|r| r.capture_time_s));
    // the carriages that stop an aircraft: a take-off's every attempted
    // one, a landing's the captured ones
    let (loaded, empty): (Vec<&Record>, Vec<&Record>) = attempted
        .iter()
        .partition(|r| takeoff || r.capture_time_s.is_finite());
    let stops = sorted(&mut loaded.iter().map(|r| r.stop_x_m));
    let empty_max = sorted(&mut empty.iter().map(|r| r.stop_x_m))
        .last()
        .copied();
    Sizing {
        target_success: target,
        attempted: m as u64,
        not_attempted,
        not_attempted_fraction: (n - m) as f64 / n.max(1) as f64,
        rail_needed_m: kth(&stops, loaded.len()),
        captured: (!takeoff).then_some(loaded.len() as u64),
        uncaptured_stop_max_m: if takeoff { None } else { empty_max },
        captured_fraction: (!takeoff).then(|| caps.len() as f64 / n.max(1) as f64),
        captured_fraction_of_attempted: (!takeoff && m > 0).then(|| caps.len() as f64 / m as f64),
        window_needed_s: if takeoff { None } else { kth(&caps, m) },
    }
}

/// The summary of one condition from its records (all of them, in index order).
fn summarise_condition(
    scenario: &Scenario,
    c: &super::Condition,
    criteria: &[String],
    recs: &[&Record],
) -> ConditionSummary {
    let n = recs.len() as u64;
    let successes = recs.iter().filter(|r| r.success).count() as u64;
    let mut first_failed: BTreeMap<String, u64> = criteria.iter().map(|c| (c.clone(), 0)).collect();
    for r in recs {
        if !r.success {
            *first_failed.entry(r.first_failed.clone()).or_insert(0) += 1;
        }
    }
    let mut v: Vec<f64> = Vec::with_capacity(recs.len());
    let margins = criteria
        .iter()
        .enumerate()
        .map(|(j, name)| {
            v.clear();
            v.extend(recs.iter().map(|r| r.margins[j]).filter(|m| !m.is_nan()));
            v.sort_by(f64::total_cmp);
            MarginStats {
                criterion: name.clone(),
                held: v.iter().filter(|&&m| m >= 0.0).count() as u64,
                evaluated: v.len() as u64,
                min: v.first().copied().unwrap_or(f64::NAN),
                p01: percentile(&v, PERCENTILES[0].1),
                p05: percentile(&v, PERCENTILES[1].1),
                p50: percentile(&v, PERCENTILES[2].1),
                p95: percentile(&v, PERCENTILES[3].1),
            }
        })
        .collect();
    ConditionSummary {
        condition: c.id,
        operation: c.operation.name().to_string(),
        hs_m: c.hs_m,
        tp_s: c.tp_s,
        hs_bin_m: c.hs_bin_m,
        tp_bin_s: c.tp_bin_s,
        probability: c.probability,
        n,
        successes,
        success: wilson(successes as f64, n as f64, Z95),
        first_failed,
        margins,
        mean_u10_m_s: recs.iter().map(|r| r.u10_m_s).sum::<f64>() / n as f64,
        validity_warnings: c
            .validity
            .iter()
            .map(|f| format!("{}: {}", f.quantity, f.message))
            .collect(),
        sizing: sizing(
            recs,
            scenario.target_success,
            c.operation == super::Operation::Takeoff,
        ),
    }
}

/// Bins of the pooled margin histograms (`margins.svg`) over [−1, 1].
pub const MARGIN_BINS: usize = 40;

/// Per criterion, the count of samples per margin bin over all samples
/// (margins clipped to ±1; NaN not counted): what `margins.svg` draws,
/// accumulated while the chunks are read so no sample is held.
#[derive(Debug, Clone, Default)]
pub struct MarginHistograms {
    pub counts: Vec<[u64; MARGIN_BINS]>,
}

impl MarginHistograms {
    pub fn new(n_criteria: usize) -> Self {
        MarginHistograms {
            counts: vec![[0; MARGIN_BINS]; n_criteria],
        }
    }
    /// Count the margins of `r`.
    pub fn add(&mut self, r: &Record) {
        for (c, &m) in self.counts.iter_mut().zip(&r.margins) {
            if m.is_nan() {
                continue;
            }
            let b = (((m.clamp(-1.0, 0.9999) + 1.0) / 2.0) * MARGIN_BINS as f64) as usize;
            c[b.min(MARGIN_BINS - 1)] += 1;
        }
    }
}

/// Summaries built while the records are read in index order (sample `i`
/// is of condition `i / samples_per_condition`, [`Plan::condition_of`]).
///
/// Memory bound: one condition's records are held at a time, i.e.
/// `samples_per_sea_state` × the size of a [`Record`] (≈ 0.3–0.4 KB with
/// its strings and margins for the offshore evaluator's criteria), whatever
/// the number of conditions; a condition's summary (its percentiles and
/// sizing sort a copy of one column, 8 B per sample) and the histograms of
/// `margins.svg` ([`MarginHistograms`], counted as the records pass) are
/// all that is kept of it. `samples_per_sea_state` is at most
/// [`MAX_SAMPLES_PER_CONDITION`](super::scenario::MAX_SAMPLES_PER_CONDITION).
pub struct Summariser<'a> {
    scenario: &'a Scenario,
    plan: &'a Plan,
    criteria: &'a [String],
    conditions: Vec<ConditionSummary>,
    current: Vec<Record>,
    histograms: MarginHistograms,
    samples: u64,
}

impl<'a> Summariser<'a> {
    pub fn new(scenario: &'a Scenario, plan: &'a Plan, criteria: &'a [String]) -> Self {
        Summariser {
            scenario,
            plan,
            criteria,
            conditions: Vec::with_capacity(plan.conditions.len()),
            current: Vec::new(),
            histograms: MarginHistograms::new(criteria.len()),
            samples: 0,
        }
    }

    /// Add the next record (index order: the caller checks the indices).
    pub fn push(&mut self, r: Record) {
        let per = self.plan.samples_per_condition as usize;
        if self.current.capacity() == 0 {
            self.current.reserve_exact(per);
        }
        self.histograms.add(&r);
        self.samples += 1;
        self.current.push(r);
        if self.current.len() == per {
            let ci = self.conditions.len();
            let recs: Vec<&Record> = self.current.iter().collect();
            let cs = summarise_condition(
                self.scenario,
                &self.plan.conditions[ci],
                self.criteria,
                &recs,
            );
            drop(recs);
            self.conditions.push(cs);
            self.current.clear();
        }
    }

    /// The summary, after every record was pushed.
    pub fn finish(self, meta: &Meta) -> Result<(Summary, MarginHistograms), CliError> {
        if !self.current.is_empty() || self.conditions.len() != self.plan.conditions.len() {
            return Err(format!(
                "{} samples summarised, {} conditions × {} expected",
                self.samples,
                self.plan.conditions.len(),
                self.plan.samples_per_condition
            )
            .into());
        }
        let s = summary_of(
            self.scenario,
            self.plan,
            meta,
            self.conditions,
            self.samples,
        )?;
        Ok((s, self.histograms))
    }
}

/// The summary of the condition summaries: operability and the references.
fn summary_of(
    scenario: &Scenario,
    plan: &Plan,
    meta: &Meta,
    conditions: Vec<ConditionSummary>,
    samples: u64,
) -> Result<Summary, CliError> {
    let criteria = &meta.criteria;
    let mut operability = Vec::new();
    if plan.has_occurrence {
        for op in &scenario.operations {
            let strata: Vec<Stratum> = conditions
                .iter()
                .filter(|c| c.operation == op.name())
                .map(|c| Stratum {
                    weight: c.probability.unwrap_or(0.0),
                    successes: c.successes,
                    n: c.n,
                })
                .collect();
            let simulated: f64 = strata.iter().map(|s| s.weight).sum();
            if let Some((iv, n_eff)) = weighted_operability(&strata, Z95) {
                let sc = |x: f64| x * simulated.min(1.0);
                operability.push(Operability {
                    operation: op.name().to_string(),
                    simulated_probability: simulated,
                    over_simulated: iv,
                    effective_samples: n_eff,
                    over_site: Interval {
                        p: sc(iv.p),
                        lo: sc(iv.lo),
                        hi: sc(iv.hi),
                    },
                    unsimulated: plan.unsimulated,
                });
            }
        }
    }
    let lengths =
        elektrail_model::reproduce(&scenario.params, elektrail_model::Tolerances::default())
            .map_err(|e| format!("fixed-ground rail length of the scenario's parameters: {e}"))?
            .lengths;
    Ok(Summary {
        scenario: scenario.name.clone(),
        criteria: criteria.clone(),
        samples,
        conditions,
        operability,
        paper_rail_landing_m: PAPER_L_LANDING_M,
        paper_rail_takeoff_m: PAPER_L_TAKEOFF_M,
        model_fixed_ground_landing_m: lengths.landing_m,
        model_fixed_ground_takeoff_m: lengths.takeoff_m,
        model_fixed_ground_system_m: lengths.system_m,
        fixed_ground_stop_m: meta.fixed_ground_stop_m,
        t_sync_s: scenario.params.t_sync,
    })
}

fn opt(x: Option<f64>) -> String {
    x.map(|v| format!("{v}")).unwrap_or_default()
}

/// `summary.csv`: one row per condition.
pub fn summary_csv(s: &Summary) -> String {
    let mut h = vec![
        "condition",
        "operation",
        "hs_m",
        "tp_s",
        "probability",
        "n",
        "successes",
        "p_success",
        "wilson95_lo",
        "wilson95_hi",
        "mean_wind_u10_m_s",
        "rail_needed_m",
        "window_needed_s",
        "validity_warning",
    ]
    .into_iter()
    .map(String::from)
    .collect::<Vec<_>>();
    for c in &s.criteria {
        h.push(format!("first_failed_{c}"));
    }
    for c in &s.criteria {
        for (p, _) in PERCENTILES {
            h.push(format!("margin_{p}_{c}"));
        }
    }
    // added after the margins (the columns before keep their positions)
    h.push("attempted".into());
    h.push("not_attempted_fraction".into());
    let mut out = h.join(",") + "\n";
    for c in &s.conditions {
        let mut row = vec![
            c.condition.to_string(),
            c.operation.clone(),
            format!("{}", c.hs_m),
            format!("{}", c.tp_s),
            opt(c.probability),
            c.n.to_string(),
            c.successes.to_string(),
            format!("{}", c.success.p),
            format!("{}", c.success.lo),
            format!("{}", c.success.hi),
            format!("{}", c.mean_u10_m_s),
            opt(c.sizing.rail_needed_m),
            opt(c.sizing.window_needed_s),
            c.validity_flag(),
        ];
        for k in &s.criteria {
            row.push(c.first_failed.get(k).copied().unwrap_or(0).to_string());
        }
        for m in &c.margins {
            for x in [m.p01, m.p05, m.p50, m.p95] {
                row.push(if x.is_nan() {
                    String::new()
                } else {
                    format!("{x}")
                });
            }
        }
        row.push(c.sizing.attempted.to_string());
        row.push(c.sizing.not_attempted_fraction.to_string());
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}

/// `sizing.csv`, one row per condition. The first twelve columns are the
/// original ones (same names and order; `window_needed_s` is now sized on
/// the attempted samples, a landing's `rail_needed_m` on its captured ones,
/// see [`Sizing`]); the columns after `t_sync_s` were added: `n`, `attempted`,
/// `not_attempted_fraction`, `not_attempted_reasons` (`reason=count;…`),
/// `p_success_of_attempted`, `fixed_ground_stop_m` (the
/// calm fixed-ground stop of this model: the like-for-like reference of
/// `rail_needed_m`), `rail_status`, `captured_fraction_of_attempted`,
/// `window_status` (`reached`, `not_reached`, `none_captured` (rail only),
/// `none_attempted`, `not_applicable`: [`SizingStatus`]), `captured` (the
/// attempted landings captured: the `n` of a landing's `rail_needed_m`, which
/// is over the captured landings only; empty for a take-off) and
/// `uncaptured_stop_max_m` (the farthest stop of the empty carriages of the
/// attempted landings not captured, reported beside the rail, not in it).
pub fn sizing_csv(s: &Summary) -> String {
    let mut out = String::from(
        "condition,operation,hs_m,tp_s,target_success,p_success,rail_needed_m,captured_fraction,window_needed_s,paper_rail_m,model_fixed_ground_rail_m,t_sync_s,\
         n,attempted,not_attempted_fraction,not_attempted_reasons,p_success_of_attempted,fixed_ground_stop_m,rail_status,captured_fraction_of_attempted,window_status,captured,uncaptured_stop_max_m\n",
    );
    for c in &s.conditions {
        let takeoff = c.operation == "takeoff";
        let (paper, model) = if takeoff {
            (s.paper_rail_takeoff_m, s.model_fixed_ground_takeoff_m)
        } else {
            (s.paper_rail_landing_m, s.model_fixed_ground_landing_m)
        };
        let z = &c.sizing;
        out.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            c.condition,
            c.operation,
            c.hs_m,
            c.tp_s,
            z.target_success,
            c.success.p,
            opt(z.rail_needed_m),
            opt(z.captured_fraction),
            opt(z.window_needed_s),
            paper,
            model,
            s.t_sync_s,
            c.n,
            z.attempted,
            z.not_attempted_fraction,
            z.not_attempted_reasons(),
            opt((z.attempted > 0).then(|| c.successes as f64 / z.attempted as f64)),
            // the calm fixed-ground stop is the landing's
            opt(s.fixed_ground_stop_m.filter(|_| !takeoff)),
            z.rail_status().name(),
            opt(z.captured_fraction_of_attempted),
            z.window_status().name(),
            z.captured.map(|c| c.to_string()).unwrap_or_default(),
            opt(z.uncaptured_stop_max_m),
        ));
    }
    out
}

/// What to do about a bad chunk file (appended to its error).
pub const BAD_CHUNK_HINT: &str = "remove it and run --resume to recompute it";

/// Read every chunk of the campaign in `dir`, in order, one chunk in memory
/// at a time (each at most [`Dir::max_chunk_bytes`]), checking that each
/// sample index appears exactly once and that each row's seed is the one
/// the campaign draws for its index ([`sample_seed`](super::seed::sample_seed)`(master_seed, index)`:
/// a row of a campaign with another master seed is refused; a chunk of
/// another build, or of a campaign with the same seed, is refused before,
/// by `--resume` and `merge`, which recompute each chunk's first row,
/// [`super::runner`]'s `check_chunk`): each chunk's rows as written go
/// to `rows` (samples.csv's body), each parsed record to `record`. Returns
/// the number of samples. A bad chunk's error names the file (and line)
/// and ends with [`BAD_CHUNK_HINT`].
pub fn read_records(
    dir: &Dir,
    meta: &Meta,
    master_seed: u64,
    mut rows: impl FnMut(&str) -> Result<(), CliError>,
    mut record: impl FnMut(Record),
) -> Result<u64, CliError> {
    let head = header(&meta.criteria);
    let mut next: u64 = 0;
    for c in 0..meta.n_chunks {
        let p = dir.chunk(c);
        let bad = |what: String| CliError::usage(format!("{what}: {BAD_CHUNK_HINT}"));
        let text = dir.read_chunk(meta, c).map_err(bad)?;
        let mut lines = text.lines();
        if lines.next() != Some(head.as_str()) {
            return Err(bad(format!(
                "{}: header differs from the campaign's",
                p.display()
            )));
        }
        let body = text[head.len()..].trim_start_matches('\n');
        if !body.is_empty() && !body.ends_with('\n') {
            return Err(bad(format!("{}: last row not terminated", p.display())));
        }
        for (ln, l) in lines.enumerate() {
            let at = || format!("{}:{}", p.display(), ln + 2);
            let r =
                Record::parse(l, meta.criteria.len()).map_err(|e| bad(format!("{}: {e}", at())))?;
            if r.index != next || next >= meta.n_samples {
                return Err(bad(format!(
                    "{}: sample {} where {} was expected",
                    at(),
                    r.index,
                    next
                )));
            }
            let seed = super::seed::sample_seed(master_seed, r.index);
            if r.seed != seed {
                return Err(bad(format!(
                    "{}: sample {} has seed {}, the campaign's (master seed {master_seed}) is {seed}: the row is of a campaign with another master seed",
                    at(),
                    r.index,
                    r.seed
                )));
            }
            next += 1;
            record(r);
        }
        rows(body)?;
    }
    if next != meta.n_samples {
        return Err(format!("{next} samples in the chunks, {} expected", meta.n_samples).into());
    }
    Ok(next)
}

/// `manifest.json`: the result files with their sizes; written last.
#[derive(Serialize)]
struct Manifest<'a> {
    complete: bool,
    scenario: &'a str,
    samples: u64,
    files: Vec<(String, u64)>,
}

/// Write the results of the complete campaign in `dir`.
pub fn finalise(dir: &Path) -> Result<Summary, CliError> {
    let d = Dir(dir.to_path_buf());
    let meta = d
        .read_meta()?
        .ok_or_else(|| format!("{}: no campaign.json", dir.display()))?;
    let scenario = Scenario::parse_recorded(
        &meta.scenario_toml,
        "campaign.json scenario",
        &meta.scenario_files,
    )
    .map_err(|e| e.to_string())?;
    let plan = Plan::new(&scenario);
    if meta.n_samples != plan.n_samples() || meta.n_conditions != plan.conditions.len() as u64 {
        return Err(format!(
            "{}: n_samples {} and n_conditions {} differ from its scenario's {} and {}",
            d.meta().display(),
            meta.n_samples,
            meta.n_conditions,
            plan.n_samples(),
            plan.conditions.len()
        )
        .into());
    }
    // samples.csv = the header, then the chunks' rows as written (every row
    // is parsed and checked by read_records; rows are in Rust's shortest
    // round-trip form, so formatting the parsed records again would give the
    // same bytes), streamed to its temporary file chunk by chunk; the
    // summaries are accumulated one condition at a time.
    let out = crate::output::OutputPath::parse("--out", &dir.join(RESULT_FILES[0]), &[])?;
    let mut w = out.streaming()?;
    let mut bytes: u64 = 0;
    let mut put = |w: &mut crate::output::StreamingWriter, t: &str| {
        use std::io::Write;
        bytes += t.len() as u64;
        w.write_all(t.as_bytes()).map_err(|e| out.io_error(e))
    };
    put(&mut w, &(header(&meta.criteria) + "\n"))?;
    let mut acc = Summariser::new(&scenario, &plan, &meta.criteria);
    read_records(
        &d,
        &meta,
        plan.master_seed,
        |rows| put(&mut w, rows),
        |r| acc.push(r),
    )?;
    let (summary, histograms) = acc.finish(&meta)?;
    w.commit_now()?;
    let mut listed = vec![(RESULT_FILES[0].to_string(), bytes)];
    let json = |v: &dyn erased::Ser| v.to_json();
    let files: [(&str, Vec<u8>); 4] = [
        ("summary.csv", summary_csv(&summary).into_bytes()),
        ("summary.json", json(&summary).into_bytes()),
        ("operability.json", json(&summary.operability).into_bytes()),
        ("sizing.csv", sizing_csv(&summary).into_bytes()),
    ];
    for (name, bytes) in &files {
        write_atomic(&dir.join(name), bytes)?;
        listed.push((name.to_string(), bytes.len() as u64));
    }
    for name in &RESULT_FILES[5..] {
        let p = dir.join(name);
        super::plots::draw(name, &p, &summary, &histograms)?;
        listed.push((
            name.to_string(),
            std::fs::metadata(&p).map(|m| m.len()).unwrap_or(0),
        ));
    }
    let m = Manifest {
        complete: true,
        scenario: &summary.scenario,
        samples: summary.samples,
        files: listed,
    };
    super::store::write_manifest(
        &d.manifest(),
        (serde_json::to_string_pretty(&m).map_err(|e| e.to_string())? + "\n").as_bytes(),
    )?;
    Ok(summary)
}

mod erased {
    pub trait Ser {
        fn to_json(&self) -> String;
    }
    impl<T: serde::Serialize> Ser for T {
        fn to_json(&self) -> String {
            serde_json::to_string_pretty(self).unwrap_or_default() + "\n"
        }
    }
}

/// The printed report: one line per condition, operability, sizing.
pub fn report(s: &Summary) -> String {
    use std::fmt::Write;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{:>9} {:>6} {:>6} {:>8} {:>6} {:>8}  {:>24}  {:>22}  {:>14}  {:>14}  not attempted",
        "operation",
        "Hs[m]",
        "Tp[s]",
        "P(occ)",
        "n",
        "captured",
        "P(success) [95% Wilson]",
        "most frequent failure",
        "rail[m]*",
        "window[s]*"
    );
    for c in &s.conditions {
        let top = c
            .first_failed
            .iter()
            .filter(|(_, &n)| n > 0)
            .max_by_key(|(_, &n)| n)
            .map(|(k, n)| format!("{k} ({n})"))
            .unwrap_or_else(|| "-".into());
        let z = &c.sizing;
        let not_attempted = if z.not_attempted.is_empty() {
            "-".to_string()
        } else {
            let why: Vec<String> = z
                .not_attempted
                .iter()
                .map(|(k, n)| format!("{k} {n}"))
                .collect();
            format!(
                "{:.1} % ({})",
                100.0 * z.not_attempted_fraction,
                why.join(", ")
            )
        };
        let _ = writeln!(
            o,
            "{:>9} {:>6.2} {:>6.2} {:>8} {:>6} {:>8}  {:>7.4} [{:.4}, {:.4}]  {:>22}  {:>14}  {:>14}  {}{}",
            c.operation,
            c.hs_m,
            c.tp_s,
            c.probability
                .map(|p| format!("{p:.4}"))
                .unwrap_or_else(|| "-".into()),
            c.n,
            z.captured.map(|n| n.to_string()).unwrap_or_else(|| "-".into()),
            c.success.p,
            c.success.lo,
            c.success.hi,
            top,
            z.rail_status().shown(z.rail_needed_m, 2),
            z.window_status().shown(z.window_needed_s, 3),
            not_attempted,
            if c.validity_warnings.is_empty() {
                String::new()
            } else {
                format!("  ! {}", c.validity_flag())
            },
        );
    }
    let flagged: Vec<&ConditionSummary> = s
        .conditions
        .iter()
        .filter(|c| !c.validity_warnings.is_empty())
        .collect();
    if let Some(c) = flagged.first() {
        let _ = writeln!(
            o,
            "! {} condition(s) outside the range the sea-state/platform model is recommended for (simulated, flagged in summary.csv `validity_warning`), e.g. {}",
            flagged.len(),
            c.validity_warnings[0]
        );
    }
    for op in &s.operability {
        let _ = writeln!(
            o,
            "operability ({}): {:.4} [{:.4}, {:.4}] over the simulated sea states ({:.1} % of the time, n_eff {:.0}); {:.4} [{:.4}, {:.4}] over the whole site (the rest counted as not operable)",
            op.operation,
            op.over_simulated.p,
            op.over_simulated.lo,
            op.over_simulated.hi,
            100.0 * op.simulated_probability,
            op.effective_samples,
            op.over_site.p,
            op.over_site.lo,
            op.over_site.hi
        );
    }
    for line in no_success_lines(s) {
        let _ = writeln!(o, "{line}");
    }
    let rail_needed = rail_needed_by_operation(s);
    let count = |op: &str, f: &dyn Fn(&Sizing) -> bool| {
        s.conditions
            .iter()
            .filter(|c| c.operation == op && f(&c.sizing))
            .count()
    };
    let landings = count("landing", &|_| true);
    let target = s.target_success();
    let with_not_attempted = s
        .conditions
        .iter()
        .filter(|c| !c.sizing.not_attempted.is_empty())
        .count();
    let none_attempted = s
        .conditions
        .iter()
        .filter(|c| c.sizing.attempted == 0)
        .count();
    let most_not_attempted = s
        .conditions
        .iter()
        .map(|c| c.sizing.not_attempted_fraction)
        .fold(0.0, f64::max);
    let rail_unreached: usize = s
        .conditions
        .iter()
        .filter(|c| c.sizing.rail_status() == SizingStatus::NotReached)
        .count();
    let none_captured = count("landing", &|z| {
        z.rail_status() == SizingStatus::NoneCaptured
    });
    // the empty carriages of the uncaptured landings: the farthest stop, and
    // the sea states where it lies beyond the rail sized on the captured ones
    let uncaptured_max = s
        .conditions
        .iter()
        .filter_map(|c| c.sizing.uncaptured_stop_max_m)
        .fold(f64::NAN, f64::max);
    let uncaptured_beyond = count(
        "landing",
        &|z| matches!((z.uncaptured_stop_max_m, z.rail_needed_m), (Some(u), Some(r)) if u > r),
    );
    let ops = operations(s);
    let sized_carriages = match (ops.contains(&"landing"), ops.contains(&"takeoff")) {
        (true, true) => "captured landings / attempted take-offs",
        (false, true) => "attempted take-offs",
        _ => "captured landings",
    };
    let weighted: Vec<String> = ops
        .iter()
        .filter_map(|op| {
            let share = not_attempted_time_share(s, op)?;
            Some(format!(
                "{:.2} % of the simulated time ({op})",
                100.0 * share
            ))
        })
        .collect();
    let not_attempted_line = if with_not_attempted == 0 {
        "every sample attempted".to_string()
    } else {
        format!(
            "not attempted (over the wind limit or refused by the aircraft model: no rail or window changes that, so left out of the sizing and shown apart) in {} of {} sea states, at most {:.1} % of a sea state's samples{}{}",
            with_not_attempted,
            s.conditions.len(),
            100.0 * most_not_attempted,
            if weighted.is_empty() {
                String::new()
            } else {
                format!(", occurrence-weighted {}", weighted.join(", "))
            },
            if none_attempted > 0 {
                format!("; {none_attempted} sea state(s) with none attempted")
            } else {
                String::new()
            },
        )
    };
    let _ = writeln!(
        o,
        "sizing per sea state (rail[m]*: the stop position of {:.1} % of the carriages that stop an aircraft — a landing's over its captured landings, the `captured` column, a take-off's over the attempted ones; window[s]*: the capture time of {:.1} % of the attempted landings; neither a length giving P(success) >= {target}); {not_attempted_line}",
        100.0 * target,
        100.0 * target,
    );
    let _ = writeln!(
        o,
        "  rail for {:.1} % of the carriages of the {} to stop, the largest over the sea states: {} (the calm fixed-ground landing of this model stops at {}, the like-for-like reference; eq. 27–30 lengths: paper L_l {} m, this model L_l {:.2} m, L_t {:.2} m, L {:.2} m = the rail simulated); {} sea state(s) not reached (more than {:.1} % of those carriages without a stop position){}",
        100.0 * target,
        sized_carriages,
        rail_needed,
        s.fixed_ground_stop_m.map(|x| format!("{x:.2} m")).unwrap_or_else(|| "-".into()),
        s.paper_rail_landing_m,
        s.model_fixed_ground_landing_m,
        s.model_fixed_ground_takeoff_m,
        s.model_fixed_ground_system_m,
        rail_unreached,
        100.0 * (1.0 - target),
        if none_captured > 0 {
            format!(", {none_captured} with no landing captured (no rail sized: none captured)")
        } else {
            String::new()
        },
    );
    if uncaptured_max.is_finite() {
        let _ = writeln!(
            o,
            "  the carriages of the landings not captured (empty after a wave-off, or never launched) stop within {uncaptured_max:.2} m (the farthest over the sea states, sizing.csv `uncaptured_stop_max_m`, not part of the rail above); past the sea state's rail in {uncaptured_beyond} of the sea states with a rail",
        );
    }
    if landings > 0 {
        let _ = writeln!(
            o,
            "  window: {} of {} landing sea states capture {:.1} % of the attempted landings inside the simulated t_sync = {} s; {} not reached (simulate a longer window, `[params] t_sync`, to size them)",
            count("landing", &|z| z.window_status() == SizingStatus::Reached),
            landings,
            100.0 * target,
            s.t_sync_s,
            count("landing", &|z| z.window_status() == SizingStatus::NotReached),
        );
    }
    o
}

/// The occurrence-weighted share of the simulated time in which `op` is
/// not attempted [-]: Σ pᵢ·fᵢ / Σ pᵢ over the operation's sea states, with
/// pᵢ the occurrence and fᵢ [`Sizing::not_attempted_fraction`]; None without
/// occurrence (a sea-state list without probabilities) or sea states of `op`.
pub fn not_attempted_time_share(s: &Summary, op: &str) -> Option<f64> {
    let (mut w, mut wf) = (0.0, 0.0);
    for c in s.conditions.iter().filter(|c| c.operation == op) {
        let p = c.probability?;
        w += p;
        wf += p * c.sizing.not_attempted_fraction;
    }
    (w > 0.0).then(|| wf / w)
}

/// The operations of the summary's conditions, in their order.
fn operations(s: &Summary) -> Vec<&str> {
    let mut ops: Vec<&str> = Vec::new();
    for c in &s.conditions {
        if !ops.contains(&c.operation.as_str()) {
            ops.push(&c.operation);
        }
    }
    ops
}

/// The rail needed ([`Sizing::rail_needed_m`], largest over the sea states)
/// per operation, e.g. `25.10 m (landing), 31.02 m (takeoff)`: a landing's
/// and a take-off's stops are different strokes, so one maximum over both
/// would be printed beside the landing's calm stop for the wrong operation.
fn rail_needed_by_operation(s: &Summary) -> String {
    let ops = operations(s);
    let parts: Vec<String> = ops
        .iter()
        .map(|op| {
            let worst = s
                .conditions
                .iter()
                .filter(|c| c.operation == *op)
                .filter_map(|c| c.sizing.rail_needed_m)
                .fold(f64::NAN, f64::max);
            let v = if worst.is_nan() {
                "-".to_string()
            } else {
                format!("{worst:.2} m")
            };
            if ops.len() > 1 {
                format!("{v} ({op})")
            } else {
                v
            }
        })
        .collect();
    if parts.is_empty() {
        "-".to_string()
    } else {
        parts.join(", ")
    }
}

/// One line per operation of which no sample succeeded in any sea state,
/// naming the criteria that failed first and how often, e.g. with the
/// paper's parameters every take-off fails `uav_accel_m_s2` (its stroke
/// peaks at 5.10 g, docs/paper-reproduction.md), so the take-off
/// operability is 0 whatever the sea.
fn no_success_lines(s: &Summary) -> Vec<String> {
    let ops = operations(s);
    ops.into_iter()
        .filter_map(|op| {
            let cs: Vec<&ConditionSummary> =
                s.conditions.iter().filter(|c| c.operation == op).collect();
            let n: u64 = cs.iter().map(|c| c.n).sum();
            if n == 0 || cs.iter().any(|c| c.successes > 0) {
                return None;
            }
            let mut failed: BTreeMap<&str, u64> = BTreeMap::new();
            for c in &cs {
                for (k, m) in &c.first_failed {
                    if *m > 0 {
                        *failed.entry(k.as_str()).or_insert(0) += m;
                    }
                }
            }
            let mut by: Vec<(&str, u64)> = failed.into_iter().collect();
            by.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(b.0)));
            let list: Vec<String> = by.iter().map(|(k, m)| format!("{k} {m}")).collect();
            Some(format!(
                "! no {op} succeeded: {n} of {n} samples failed in every sea state (first failed: {}); {op} operability is 0",
                list.join(", ")
            ))
        })
        .collect()
}

/// The `--json` view of a finished campaign's summary (`campaign --json`,
/// `merge --json`): operability per operation with its interval, and per
/// condition the success probability with its interval and failure counts
/// (the full tables are in `summary.json`).
pub fn json_summary(s: &Summary) -> serde_json::Value {
    let conditions: Vec<serde_json::Value> = s
        .conditions
        .iter()
        .map(|c| {
            serde_json::json!({
                "condition": c.condition,
                "operation": c.operation,
                "hs_m": c.hs_m,
                "tp_s": c.tp_s,
                "probability": c.probability,
                "n": c.n,
                "successes": c.successes,
                "success": c.success,
                "first_failed": c.first_failed.iter().filter(|(_, &n)| n > 0).collect::<BTreeMap<_, _>>(),
                "rail_needed_m": c.sizing.rail_needed_m,
                "window_needed_s": c.sizing.window_needed_s,
                "attempted": c.sizing.attempted,
                "not_attempted": c.sizing.not_attempted,
                "not_attempted_fraction": c.sizing.not_attempted_fraction,
                "rail_status": c.sizing.rail_status().name(),
                "captured": c.sizing.captured,
                "uncaptured_stop_max_m": c.sizing.uncaptured_stop_max_m,
                "window_status": c.sizing.window_status().name(),
                "validity_warnings": c.validity_warnings,
            })
        })
        .collect();
    serde_json::json!({
        "scenario": s.scenario,
        "samples": s.samples,
        "operability": s.operability,
        "conditions": conditions,
        "fixed_ground_stop_m": s.fixed_ground_stop_m,
    })
}

/// The `--json` view of a campaign run ([`super::runner::Report`]): what ran,
/// how long it took, where the results are, and — when the campaign is
/// complete — [`json_summary`] (`operability` is null before that).
pub fn json_report(
    r: &super::runner::Report,
    scenario: &str,
    label: &str,
    out: &Path,
    threads: usize,
    shard: super::runner::Shard,
    warnings: &[String],
) -> serde_json::Value {
    let secs = r.elapsed.as_secs_f64();
    let mut j = match &r.summary {
        Some(s) => json_summary(s),
        None => serde_json::json!({ "scenario": scenario, "operability": null }),
    };
    let extra = serde_json::json!({
        "scenario_source": label,
        "landings_run": r.attempted(),
        "samples_not_attempted": r.not_attempted,
        "already_complete": r.already_complete,
        "resumed": r.resumed,
        "shard_samples": r.shard_samples,
        "wall_time_s": secs,
        "landings_per_s": r.computed as f64 / secs.max(1e-9),
        "cpu": super::runner::cpu_figures(r),
        "threads": threads,
        "shard": { "k": shard.k, "n": shard.n },
        "complete": r.finished,
        "shard_complete": r.shard_complete,
        "out": out,
        "warnings": warnings,
    });
    if let (Some(m), serde_json::Value::Object(e)) = (j.as_object_mut(), extra) {
        m.extend(e);
    }
    j
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A landing sample: `first_failed` ("" = success), stop [m], capture [s]
    /// (NaN: none), the other fields as a not-attempted row leaves them.
    fn rec(first_failed: &str, stop_x_m: f64, capture_time_s: f64) -> Record {
        Record {
            index: 0,
            condition: 0,
            operation: "landing".into(),
            hs_m: 2.0,
            tp_s: 8.0,
            u10_m_s: 10.0,
            w20_m_s: 10.0,
            wind_from_deg: 0.0,
            seed: 1,
            success: first_failed.is_empty(),
            first_failed: first_failed.into(),
            capture_time_s,
            window_s: 0.0,
            stop_x_m,
            rail_length_m: 26.8,
            peak_uav_accel_m_s2: f64::NAN,
            peak_carriage_accel_m_s2: f64::NAN,
            hold_down_n: f64::NAN,
            margins: vec![],
        }
    }

    /// Review rv9 F1: a sea state where some samples are over the wind limit
    /// (or refused) is sized over the attempted ones — the 99 % order
    /// statistic of their stops and captures — and the not-attempted share
    /// is reported beside it. Counting every sample (the earlier sizing)
    /// made this state "not reached": 4 of 10 samples have no stop.
    #[test]
    fn sizing_counts_only_the_attempted_samples() {
        let nan = f64::NAN;
        let mut recs = vec![
            rec("w20_m_s", nan, nan),
            rec("w20_m_s", nan, nan),
            rec("w20_m_s", nan, nan),
            rec("approach_wind", nan, nan),
        ];
        // six attempted landings, stops 25.0 … 20.0 m, captures 0.06 … 0.01 s
        for i in 0..6 {
            let fails = if i == 0 { "sink_rate_m_s" } else { "" };
            recs.push(rec(fails, 25.0 - i as f64, 0.06 - 0.01 * i as f64));
        }
        let refs: Vec<&Record> = recs.iter().collect();
        let z = sizing(&refs, 0.99, false);
        assert_eq!(z.attempted, 6);
        assert_eq!(z.not_attempted_fraction, 0.4);
        assert_eq!(z.not_attempted_reasons(), "approach_wind=1;w20_m_s=3");
        // ⌈0.99·6⌉ = 6th smallest of the attempted
        assert_eq!(z.rail_needed_m, Some(25.0));
        assert_eq!(z.window_needed_s, Some(0.06));
        assert_eq!(z.rail_status(), SizingStatus::Reached);
        assert_eq!(z.captured_fraction, Some(0.6));
        assert_eq!(z.captured_fraction_of_attempted, Some(1.0));
        // at 50 %: the 3rd smallest
        let z = sizing(&refs, 0.5, false);
        assert_eq!(z.rail_needed_m, Some(22.0));
        assert!((z.window_needed_s.unwrap() - 0.03).abs() < 1e-15);

        // a wave-off among the attempted (a stop, no capture): the rail is
        // sized, the window is not reached inside the simulated one
        recs.push(rec("dz_m", 21.5, nan));
        let refs: Vec<&Record> = recs.iter().collect();
        let z = sizing(&refs, 0.99, false);
        assert_eq!(z.attempted, 7);
        assert_eq!(z.rail_needed_m, Some(25.0));
        assert_eq!(z.window_needed_s, None);
        assert_eq!(z.window_status(), SizingStatus::NotReached);
        assert_eq!(z.window_status().shown(z.window_needed_s, 3), "not reached");
        // the rail is over the 6 captured; the wave-off's empty carriage beside it
        assert_eq!(z.captured, Some(6));
        assert_eq!(z.uncaptured_stop_max_m, Some(21.5));

        // nothing attempted: nothing to size, said so
        let z = sizing(&refs[..4], 0.99, false);
        assert_eq!((z.attempted, z.not_attempted_fraction), (0, 1.0));
        assert_eq!(z.rail_status(), SizingStatus::NoneAttempted);
        assert_eq!(z.window_status(), SizingStatus::NoneAttempted);
        // a take-off has no window
        let z = sizing(&refs, 0.99, true);
        assert_eq!(z.window_status(), SizingStatus::NotApplicable);
        assert_eq!(z.rail_needed_m, Some(25.0));
        assert_eq!((z.captured, z.uncaptured_stop_max_m), (None, None));
    }

    /// Review rv10 M1, /tmp/rv10/aw.toml: every attempted landing fails
    /// `time_limit`, none captured, the carriage never launched (its stop is
    /// its start, 1 m). No carriage stopped an aircraft, so there is no rail:
    /// "none captured", with the empty carriages' 1 m beside it. The earlier
    /// sizing took the quantile over every attempted stop: a rail of 1.00 m,
    /// "reached".
    #[test]
    fn no_capture_sizes_no_rail_from_the_empty_carriages() {
        let nan = f64::NAN;
        let mut recs: Vec<Record> = (0..7).map(|_| rec("approach_wind", nan, nan)).collect();
        recs.extend((0..3).map(|_| rec("time_limit", 1.0, nan)));
        let refs: Vec<&Record> = recs.iter().collect();
        let z = sizing(&refs, 0.99, false);
        assert_eq!(z.attempted, 3);
        assert_eq!(z.rail_needed_m, None);
        assert_eq!(z.rail_status(), SizingStatus::NoneCaptured);
        assert_eq!(z.rail_status().name(), "none_captured");
        assert_eq!(z.rail_status().shown(z.rail_needed_m, 2), "none captured");
        assert_eq!(z.captured, Some(0));
        assert_eq!(z.uncaptured_stop_max_m, Some(1.0));
        assert_eq!(z.window_status(), SizingStatus::NotReached);
    }

    /// Review rv10 M1, a mixed state: 100 captured landings stop at 23.00,
    /// 23.01 … 23.99 m, 200 wave-offs' empty carriages at 20.00 … 21.99 m.
    /// The rail is the ⌈0.99·100⌉ = 99th captured stop, 23.98 m; over all
    /// 300 attempted (the earlier sizing) the 297th is the 97th captured,
    /// 23.96 m: short. A captured carriage without a stop position counts
    /// as longer than any, and an empty carriage past the rail is reported,
    /// never folded into the quantile.
    #[test]
    fn the_rail_is_over_the_captured_landings_only() {
        let nan = f64::NAN;
        let cap = |i: usize| rec("", 23.0 + 0.01 * i as f64, 0.1);
        let mut recs: Vec<Record> = (0..100).map(cap).collect();
        recs.extend((0..200).map(|j| rec("dz_m", 20.0 + 0.01 * j as f64, nan)));
        let refs: Vec<&Record> = recs.iter().collect();
        let z = sizing(&refs, 0.99, false);
        assert_eq!(z.rail_needed_m, Some(23.0 + 0.01 * 98.0));
        assert_eq!((z.attempted, z.captured), (300, Some(100)));
        assert_eq!(z.rail_status(), SizingStatus::Reached);
        assert_eq!(z.uncaptured_stop_max_m, Some(20.0 + 0.01 * 199.0));
        // an empty carriage beyond every loaded stop: reported, rail unchanged
        recs.push(rec("dz_m", 30.0, nan));
        let refs: Vec<&Record> = recs.iter().collect();
        let z = sizing(&refs, 0.99, false);
        assert_eq!(z.rail_needed_m, Some(23.0 + 0.01 * 98.0));
        assert_eq!(z.uncaptured_stop_max_m, Some(30.0));
        // two captured carriages without a stop (of 102): the 101st is one
        recs.extend((0..2).map(|_| rec("stop_x_m", nan, 0.1)));
        let refs: Vec<&Record> = recs.iter().collect();
        let z = sizing(&refs, 0.99, false);
        assert_eq!(z.captured, Some(102));
        assert_eq!(z.rail_needed_m, None);
        assert_eq!(z.rail_status(), SizingStatus::NotReached);
    }
}

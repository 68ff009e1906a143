//! The campaign's evaluator: one coupled offshore landing
//! ([`elektrail_offshore::land`]) or one take-off ([`elektrail_offshore::launch`])
//! per sample — the same library calls as `elektrail land` and
//! `elektrail launch`, with the inputs built here from the scenario, the
//! condition and the sample's draws.

use std::collections::BTreeMap;

use super::evaluator::{Condition, Evaluator, Operation, Outcome, Sample};
use super::scenario::{Platform, Scenario};
use elektrail_aircraft::{DrydenConfig, Shear, WindConfig};
use elektrail_offshore::{
    land, launch, Criterion, LandingInputs, LandingRecord, LaunchInputs, LaunchRecord,
    OffshoreError,
};

/// The campaign's own criterion, checked before a landing is attempted: the
/// mean wind W₂₀ within the operational limit ([`Scenario::max_w20_m_s`]).
pub const WIND_CRITERION: &str = "w20_m_s";

/// The campaign's name for a sample whose approach cannot be started: the
/// wind at the aircraft's start point (mean + the Dryden turbulence drawn
/// for t = 0, with which `elektrail_offshore` trims the approach) leaves no
/// ground speed at the approach airspeed, so the aircraft model refuses it
/// (an input error for a single `elektrail land`, exit 2). In a campaign it
/// is a failed sample, not an error that ends the campaign: near the
/// operational W₂₀ limit a gust at the start does this (default campaign
/// with the polar normals, sample 66062: W₂₀ 14.9 m/s, 24.5 m/s at the
/// aircraft).
pub const APPROACH_WIND: &str = "approach_wind";

/// The campaign's name for a take-off sample the aircraft model refuses
/// (`elektrail_offshore::launch` returns [`OffshoreError::Refused`]: the release
/// state or the climb's wind of this sample outside the aircraft model's
/// range — an input error for a single `elektrail launch`, exit 2). As for
/// the landing's [`APPROACH_WIND`] it is a failed sample, not an error that
/// ends the campaign; its first-failed name is
/// `takeoff_refused:FIELD` with the refused field (e.g.
/// `takeoff_refused:state.alpha`), so the reason is in samples.csv. None was
/// seen in 300 default take-offs (independent review, 15 Dec 2026). A
/// carriage-model or sea error still ends the campaign (a model error, as
/// for a landing).
pub const TAKEOFF_REFUSED: &str = "takeoff_refused";

/// The campaign's name for a landing sample whose approach state the
/// aircraft model refuses after the start (`approach_refused:FIELD`, e.g. a
/// state outside its envelope in turbulence); none was seen in the default
/// campaign. A refused start trim is [`APPROACH_WIND`].
pub const APPROACH_REFUSED: &str = "approach_refused";

/// Why a sample was not attempted, from its first-failed name: the
/// campaign's names for a sample judged without running a landing or
/// take-off — the wind limit [`WIND_CRITERION`], a start the aircraft model
/// refuses [`APPROACH_WIND`], and the refusals [`APPROACH_REFUSED`]`:FIELD`
/// / [`TAKEOFF_REFUSED`]`:FIELD` — else None (the sample was attempted:
/// successful, or failed by a landing or take-off criterion).
pub fn not_attempted_reason(first_failed: &str) -> Option<&str> {
    let refused = |prefix: &str| {
        first_failed
            .strip_prefix(prefix)
            .is_some_and(|rest| rest.is_empty() || rest.starts_with(':'))
    };
    (first_failed == WIND_CRITERION
        || first_failed == APPROACH_WIND
        || refused(APPROACH_REFUSED)
        || refused(TAKEOFF_REFUSED))
    .then_some(first_failed)
}

/// `prefix:FIELD` for a refusal, the field reduced to one samples.csv token.
fn refused_name(prefix: &str, a: &elektrail_aircraft::AircraftError) -> String {
    let field: String = a
        .field
        .chars()
        .filter(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '.'))
        .collect();
    format!("{prefix}:{field}")
}

/// The first-failed name of a take-off error `e` if it is the aircraft model
/// refusing the sample ([`OffshoreError::Refused`]): [`TAKEOFF_REFUSED`]`:FIELD`.
pub fn takeoff_refused(e: &OffshoreError) -> Option<String> {
    match e {
        OffshoreError::Refused(a) => Some(refused_name(TAKEOFF_REFUSED, a)),
        _ => None,
    }
}

/// The first-failed name of a landing error `e` if it is the aircraft model
/// refusing the sample: [`APPROACH_WIND`] for the start trim (`mean_wind`),
/// else [`APPROACH_REFUSED`]`:FIELD`.
pub fn approach_refused(e: &OffshoreError) -> Option<String> {
    match e {
        OffshoreError::Refused(a) if a.field == "mean_wind" => Some(APPROACH_WIND.to_string()),
        OffshoreError::Refused(a) => Some(refused_name(APPROACH_REFUSED, a)),
        _ => None,
    }
}

/// All criteria of a landing record, in the order of [`Criterion`].
pub const CRITERIA: [Criterion; 12] = Criterion::WITH_MARGIN;

/// The criteria of a take-off record ([`LaunchRecord::margins`]) that a
/// landing does not have; the rail, acceleration and cord criteria are the
/// landing's ([`CRITERIA`]) under the same names.
pub const TAKEOFF_ONLY_CRITERIA: [&str; 3] = [
    "release_airspeed_m_s",
    "clearance_deck_end_m",
    "clearance_sea_m",
];

/// The take-off record's criteria, in the order of the campaign's columns.
pub const TAKEOFF_CRITERIA: [&str; 7] = [
    "release_airspeed_m_s",
    "clearance_deck_end_m",
    "clearance_sea_m",
    "stop_x_m",
    "uav_accel_m_s2",
    "carriage_accel_m_s2",
    "cord_strain",
];

/// One offshore landing or take-off per sample.
pub struct OffshoreEvaluator {
    base: LandingInputs,
    base_takeoff: LaunchInputs,
    /// The campaign's criteria: `w20_m_s`, then the landing's (if the
    /// scenario lands), then the take-off's not yet listed (if it takes off).
    criteria: Vec<String>,
    fixed_ground_stop_m: Option<f64>,
    platform: Platform,
    rail_heading_deg: f64,
    turbulence: bool,
    shear_exponent: f64,
    max_w20_m_s: f64,
}

impl OffshoreEvaluator {
    /// From a validated scenario (rejects what the landing model cannot run).
    pub fn new(s: &Scenario) -> Result<Self, String> {
        let base = LandingInputs {
            params: s.params.clone(),
            tolerances: s.tolerances,
            coupling: s.coupling,
            ..LandingInputs::default()
        };
        let base_takeoff = LaunchInputs {
            params: s.params.clone(),
            ..LaunchInputs::default()
        };
        let lands = s.operations.contains(&Operation::Landing);
        let mut criteria = vec![WIND_CRITERION.to_string()];
        if lands {
            criteria.extend(CRITERIA.iter().map(|k| k.key().to_string()));
        }
        if s.operations.contains(&Operation::Takeoff) {
            for k in TAKEOFF_CRITERIA {
                if !criteria.iter().any(|c| c == k) {
                    criteria.push(k.to_string());
                }
            }
        }
        let fixed_ground_stop_m = if lands {
            let calm = LandingInputs {
                params: base.params.clone(),
                ..LandingInputs::calm_ideal()
            };
            Some(
                land(&calm, 0)
                    .map_err(|e| {
                        format!("the calm fixed-ground landing of the scenario's system: {e}")
                    })?
                    .stop_x_m,
            )
        } else {
            None
        };
        Ok(Self {
            base,
            base_takeoff,
            criteria,
            fixed_ground_stop_m,
            platform: s.platform.clone(),
            rail_heading_deg: s.rail_heading_deg,
            turbulence: s.turbulence,
            shear_exponent: s.shear_exponent,
            max_w20_m_s: s.max_w20_m_s,
        })
    }

    /// The sea of one sample: the shared sea options (src/cli/sea.rs), the
    /// same configuration, defaults included, as `elektrail land|launch --hs
    /// --tp --platform --rail-heading --seed` (an RAO table: `--rao-csv FILE
    /// [--rao-mirror]` instead of `--platform`, the table read once when the
    /// scenario was parsed); `None` for Hs = 0 (fixed ground).
    fn sea(
        &self,
        c: &Condition,
        s: &Sample,
    ) -> Result<Option<wave_motion::PlatformMotionConfig>, String> {
        if c.hs_m > 0.0 {
            let args = crate::cli::sea::SeaArgs {
                hs: Some(c.hs_m),
                tp: Some(c.tp_s),
                rail_heading: Some(self.rail_heading_deg),
                seed: Some(s.seed),
                ..Default::default()
            };
            match &self.platform {
                Platform::Preset(p) => crate::cli::sea::SeaArgs {
                    platform: Some(p.name().to_string()),
                    ..args
                }
                .config(),
                Platform::RaoCsv(t) => args.config_with_response(t.response.clone()),
            }
            .map_err(|e| e.message)
        } else {
            Ok(None)
        }
    }

    /// The wind of one sample (as `--wind W20 --wind-from DEG [--turbulence]
    /// --shear-exponent E`).
    fn wind(&self, s: &Sample) -> WindConfig {
        WindConfig {
            speed_w20_m_s: s.w20_m_s,
            from_rad: s.wind_from_rad,
            shear: Shear::PowerLaw {
                exponent: self.shear_exponent,
            },
            turbulence: self.turbulence.then(DrydenConfig::default),
            ..WindConfig::default()
        }
    }

    /// The landing inputs of one sample (what `elektrail land` with the same
    /// sea state, wind and seed builds).
    pub fn inputs(&self, c: &Condition, s: &Sample) -> Result<LandingInputs, String> {
        let mut i = self.base.clone();
        i.sea = self.sea(c, s)?;
        i.wind = self.wind(s);
        Ok(i)
    }

    /// The take-off inputs of one sample (what `elektrail launch` with the
    /// same sea state, wind and seed builds).
    pub fn takeoff_inputs(&self, c: &Condition, s: &Sample) -> Result<LaunchInputs, String> {
        let mut i = self.base_takeoff.clone();
        i.sea = self.sea(c, s)?;
        i.wind = self.wind(s);
        Ok(i)
    }

    /// The landing record of one sample.
    pub fn record(&self, c: &Condition, s: &Sample) -> Result<LandingRecord, OffshoreError> {
        land(&self.inputs(c, s).map_err(OffshoreError::Sea)?, s.seed)
    }

    /// The take-off record of one sample.
    pub fn takeoff_record(&self, c: &Condition, s: &Sample) -> Result<LaunchRecord, OffshoreError> {
        launch(
            &self.takeoff_inputs(c, s).map_err(OffshoreError::Sea)?,
            s.seed,
        )
    }
}

impl OffshoreEvaluator {
    /// Sample `index` of `plan` as a file `elektrail land --inputs` (a
    /// landing) or `elektrail launch --inputs` (a take-off) replays: the
    /// record's `seed` and `inputs` — the inputs this evaluator runs
    /// ([`Self::inputs`], [`Self::takeoff_inputs`]) — with its `operation`,
    /// `index` and `condition`, and `not_attempted` (the campaign's reason)
    /// when the campaign judged the sample without running it: over the wind
    /// limit (a replay runs it anyway) or refused by the aircraft model (a
    /// replay is refused the same way, exit 2). The replayed record's
    /// `result`, `first_failed` and `margins` are the sample's row
    /// (tests/replay_cli.rs).
    pub fn sample_replay(
        &self,
        plan: &super::Plan,
        index: u64,
    ) -> Result<serde_json::Value, String> {
        let n = plan.n_samples();
        if index >= n {
            return Err(format!(
                "sample {index}: the campaign has {n} samples (indices 0 … {})",
                n.saturating_sub(1)
            ));
        }
        let (c, s) = (plan.condition_of(index), plan.sample(index));
        let inputs = match c.operation {
            Operation::Landing => serde_json::to_value(self.inputs(c, &s)?),
            Operation::Takeoff => serde_json::to_value(self.takeoff_inputs(c, &s)?),
        }
        .map_err(|e| e.to_string())?;
        let o = self.evaluate(c, &s)?;
        let not_attempted = (!self.attempted(&o)).then_some(o.first_failed).flatten();
        Ok(serde_json::json!({
            "operation": c.operation.name(),
            "index": index,
            "condition": c.id,
            "not_attempted": not_attempted,
            "seed": s.seed,
            "inputs": inputs,
        }))
    }

    /// A sample not attempted because of `why` (the wind limit, the
    /// approach or the take-off the aircraft model refuses): failed, every criterion but the
    /// wind's unevaluated (NaN).
    fn not_attempted(&self, why: &str, wind_margin: f64) -> Outcome {
        let mut margins = vec![f64::NAN; self.criteria.len()];
        margins[0] = wind_margin;
        Outcome {
            success: false,
            first_failed: Some(why.to_string()),
            margins,
            capture_time_s: f64::NAN,
            window_s: 0.0,
            stop_x_m: f64::NAN,
            rail_length_m: f64::NAN,
            peak_uav_accel_m_s2: f64::NAN,
            peak_carriage_accel_m_s2: f64::NAN,
            hold_down_n: f64::NAN,
        }
    }
}

/// Margins in the order of `criteria`: the wind margin first, then each
/// criterion's margin from `margins` (NaN where the operation has no such
/// criterion: not evaluated).
fn margins_in_order(
    criteria: &[String],
    wind_margin: f64,
    margins: &BTreeMap<String, f64>,
) -> Vec<f64> {
    std::iter::once(wind_margin)
        .chain(
            criteria[1..]
                .iter()
                .map(|k| margins.get(k).copied().unwrap_or(f64::NAN)),
        )
        .collect()
}

/// The campaign's view of a landing record (the wind criterion held with
/// `wind_margin`), margins in the order of `criteria`.
pub fn outcome(r: &LandingRecord, criteria: &[String], wind_margin: f64) -> Outcome {
    Outcome {
        success: r.first_failed.is_none()
            && matches!(r.result, elektrail_offshore::Outcome::Success),
        first_failed: r.first_failed.clone(),
        margins: margins_in_order(criteria, wind_margin, &r.margins),
        capture_time_s: match (r.capture_time_s, r.window_start_s) {
            (Some(t), Some(w)) => t - w,
            _ => f64::NAN,
        },
        window_s: r.window_s,
        stop_x_m: r.stop_x_m,
        rail_length_m: r.rail_length_m,
        peak_uav_accel_m_s2: r.peak_uav_accel_m_s2,
        peak_carriage_accel_m_s2: r.peak_carriage_accel_m_s2,
        hold_down_n: r.hold_down_n,
    }
}

/// The campaign's view of a take-off record: no capture and no window (NaN).
pub fn takeoff_outcome(r: &LaunchRecord, criteria: &[String], wind_margin: f64) -> Outcome {
    Outcome {
        success: r.first_failed.is_none()
            && matches!(r.result, elektrail_offshore::Outcome::Success),
        first_failed: r.first_failed.clone(),
        margins: margins_in_order(criteria, wind_margin, &r.margins),
        capture_time_s: f64::NAN,
        window_s: f64::NAN,
        stop_x_m: r.stop_x_m,
        rail_length_m: r.rail_length_m,
        peak_uav_accel_m_s2: r.peak_uav_accel_m_s2,
        peak_carriage_accel_m_s2: r.peak_carriage_accel_m_s2,
        hold_down_n: r.hold_down_n,
    }
}

impl Evaluator for OffshoreEvaluator {
    fn criteria(&self) -> Vec<String> {
        self.criteria.clone()
    }
    fn rail_criterion(&self) -> Option<String> {
        Some(Criterion::StopWithinRail.key().to_string())
    }
    fn fixed_ground_stop_m(&self) -> Option<f64> {
        self.fixed_ground_stop_m
    }
    /// Not attempted: the mean wind over the limit or a sample the aircraft
    /// model refused, by its first-failed name ([`not_attempted_reason`]).
    fn attempted(&self, o: &Outcome) -> bool {
        o.first_failed
            .as_deref()
            .and_then(not_attempted_reason)
            .is_none()
    }
    fn evaluate(&self, c: &Condition, s: &Sample) -> Result<Outcome, String> {
        let wind_margin = (self.max_w20_m_s - s.w20_m_s.abs()) / self.max_w20_m_s;
        if wind_margin < 0.0 {
            return Ok(self.not_attempted(WIND_CRITERION, wind_margin));
        }
        match c.operation {
            Operation::Landing => match self.record(c, s) {
                Ok(r) => Ok(outcome(&r, &self.criteria, wind_margin)),
                Err(e) => match approach_refused(&e) {
                    Some(why) => Ok(self.not_attempted(&why, wind_margin)),
                    None => Err(e.to_string()),
                },
            },
            Operation::Takeoff => match self.takeoff_record(c, s) {
                Ok(r) => Ok(takeoff_outcome(&r, &self.criteria, wind_margin)),
                Err(e) => match takeoff_refused(&e) {
                    Some(why) => Ok(self.not_attempted(&why, wind_margin)),
                    None => Err(e.to_string()),
                },
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario(op: &str) -> Scenario {
        Scenario::parse(
            &format!(
                "name = \"t\"\nsamples_per_sea_state = 2\noperation = \"{op}\"\n[wind]\nu10_m_s = 5.0\n[[sea_state]]\nhs_m = 1.0\ntp_s = 8.0\n"
            ),
            "test",
        )
        .unwrap()
    }

    /// The criteria columns: landing = the landing record's; take-off = its
    /// own; both = the landing's then the take-off-only ones, no name twice.
    #[test]
    fn criteria_follow_the_operations() {
        let l = OffshoreEvaluator::new(&scenario("landing")).unwrap();
        assert_eq!(l.criteria().len(), 1 + CRITERIA.len());
        assert!(l.fixed_ground_stop_m().is_some());
        let t = OffshoreEvaluator::new(&scenario("takeoff")).unwrap();
        assert_eq!(t.criteria()[0], WIND_CRITERION);
        assert_eq!(&t.criteria()[1..], TAKEOFF_CRITERIA);
        let b = OffshoreEvaluator::new(&scenario("both")).unwrap();
        let c = b.criteria();
        assert_eq!(c.len(), 1 + CRITERIA.len() + TAKEOFF_ONLY_CRITERIA.len());
        let mut u = c.clone();
        u.sort();
        u.dedup();
        assert_eq!(u.len(), c.len());
        for k in TAKEOFF_CRITERIA {
            assert!(c.iter().any(|x| x == k), "{k}");
        }
    }

    /// A gust at the approach start that the aircraft model refuses is a
    /// failed sample named `approach_wind`, not an error ending the
    /// campaign; `elektrail land` refuses the same inputs as an input error.
    /// Which sample it is depends on the realisation of the turbulence (it
    /// moves whenever the normal sampler or the seeding changes), so the
    /// test names no sample: it searches the default campaign's 400 windiest
    /// landings within the W₂₀ limit for the first refused one (a statement
    /// about the distribution: near the limit some gust at the start is
    /// refused) and prints its index and W₂₀.
    #[test]
    fn a_refused_approach_is_a_failed_sample() {
        let s = Scenario::default_scenario();
        let plan = crate::campaign::Plan::new(&s);
        let ev = OffshoreEvaluator::new(&s).unwrap();
        let mut windy: Vec<(f64, u64)> = (0..plan.n_samples())
            .filter(|&i| plan.condition_of(i).operation == Operation::Landing)
            .map(|i| (plan.sample(i).w20_m_s.abs(), i))
            .filter(|&(w, _)| w <= s.max_w20_m_s)
            .collect();
        windy.sort_by(|a, b| b.0.total_cmp(&a.0));
        const WINDIEST: usize = 400;
        let i = windy
            .iter()
            .take(WINDIEST)
            .map(|&(_, i)| i)
            .find(|&i| {
                matches!(ev.record(plan.condition_of(i), &plan.sample(i)),
                    Err(OffshoreError::Refused(ref a)) if a.field == "mean_wind")
            })
            .unwrap_or_else(|| {
                panic!("no refused approach among the {WINDIEST} windiest landings")
            });
        let (c, smp) = (plan.condition_of(i), plan.sample(i));
        println!("sample {i}: W20 {} m/s refused", smp.w20_m_s);
        let e = ev.record(c, &smp).unwrap_err();
        assert!(
            matches!(&e, OffshoreError::Refused(a) if a.field == "mean_wind"),
            "{e:?}"
        );
        assert!(e.to_string().starts_with("aircraft: `mean_wind`"), "{e}");
        let o = ev.evaluate(c, &smp).unwrap();
        assert!(!o.success);
        assert_eq!(o.first_failed.as_deref(), Some(APPROACH_WIND));
        assert!(o.margins[0] >= 0.0, "within the W20 limit");
        assert!(o.margins[1..].iter().all(|m| m.is_nan()));
    }

    /// A launch error from the aircraft model (a release state with
    /// α = 0.6 rad, outside its ±0.5 rad, in the aircraft crate's error
    /// format) names the refused field; a carriage model error is not a
    /// refusal (it ends the campaign).
    #[test]
    fn a_refused_takeoff_is_named_by_its_field() {
        let e = elektrail_aircraft::AircraftError {
            field: "state.alpha".into(),
            value: 0.6,
            allowed: "[-0.5, 0.5]".into(),
        };
        let refused = OffshoreError::Refused(e.clone());
        assert_eq!(
            takeoff_refused(&refused).as_deref(),
            Some("takeoff_refused:state.alpha"),
            "{refused}"
        );
        assert!(
            refused.to_string().contains("`state.alpha` = 0.6"),
            "{refused}"
        );
        // a configuration or carriage-model error is not a refusal: it ends the campaign
        assert!(takeoff_refused(&OffshoreError::Aircraft(e.to_string())).is_none());
        assert!(takeoff_refused(&OffshoreError::Model("step size underflow".into())).is_none());
        let line = takeoff_refused(&refused).unwrap();
        assert!(!line.contains(','), "one samples.csv column");
        // the landing names the same refusal by its field; the start trim is approach_wind
        assert_eq!(
            approach_refused(&refused).as_deref(),
            Some("approach_refused:state.alpha")
        );
        let wind = OffshoreError::Refused(elektrail_aircraft::AircraftError {
            field: "mean_wind".into(),
            value: 26.0,
            allowed: "slower than the airspeed".into(),
        });
        assert_eq!(approach_refused(&wind).as_deref(), Some(APPROACH_WIND));
        assert!(approach_refused(&OffshoreError::Sea("x".into())).is_none());
    }

    /// A take-off sample's margins are the launch record's, in column order,
    /// and the landing-only ones are not evaluated (NaN).
    #[test]
    fn a_takeoff_sample_carries_the_launch_records_margins() {
        let s = scenario("both");
        let ev = OffshoreEvaluator::new(&s).unwrap();
        let plan = crate::campaign::Plan::new(&s);
        let i = plan.samples_per_condition; // first sample of the take-off condition
        let (c, smp) = (plan.condition_of(i), plan.sample(i));
        assert_eq!(c.operation, Operation::Takeoff);
        let r = ev.takeoff_record(c, &smp).unwrap();
        let o = ev.evaluate(c, &smp).unwrap();
        for (k, m) in ev.criteria().iter().zip(&o.margins).skip(1) {
            match r.margins.get(k) {
                Some(x) => assert_eq!(x.to_bits(), m.to_bits(), "{k}"),
                None => assert!(m.is_nan(), "{k} is a landing criterion"),
            }
        }
        assert_eq!(o.first_failed, r.first_failed);
        assert_eq!(o.stop_x_m, r.stop_x_m);
        assert!(o.capture_time_s.is_nan());
    }

    /// The not-attempted names are exactly the campaign's: the wind limit,
    /// the refused start and the refusals with their field; a landing or
    /// take-off criterion (even one starting like a refusal) is attempted.
    #[test]
    fn not_attempted_names_the_campaigns_reasons() {
        for f in [
            WIND_CRITERION,
            APPROACH_WIND,
            "approach_refused:state.alpha",
            "takeoff_refused:state.alpha",
            TAKEOFF_REFUSED,
        ] {
            assert_eq!(not_attempted_reason(f), Some(f), "{f}");
        }
        for f in [
            "",
            "sink_rate_m_s",
            "stop_x_m",
            "w20_m_s_x",
            "takeoff_refusedx",
        ] {
            assert_eq!(not_attempted_reason(f), None, "{f}");
        }
    }
}

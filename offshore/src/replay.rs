//! Reading "the seed and inputs that reproduce it" back (issue 13, item 6):
//! a record as `elektrail land|launch --record` writes it (an object with
//! `seed` and `inputs`, the other fields — the results — are not read), or a
//! bare inputs object (then the seed comes from elsewhere, e.g. `--seed`).
//!
//! One validation path: the types with constructor invariants (JONSWAP and
//! tabulated spectra, cos-2s spreading, RAO tables, the platform
//! configuration) deserialise through their constructors (`try_from`), the
//! rest is plain data checked afterwards by the operation's own `validate`
//! ([`LandingInputs::validate`], [`LaunchInputs::validate`]: what
//! [`crate::land`] and [`crate::launch`] call). An error names the field
//! path in the file (`inputs.sea.sea.spectrum.Jonswap: invalid hs = -1: …`),
//! the value and the allowed range. Missing fields take their defaults,
//! unknown fields are errors.
//!
//! Floats: records are written by `serde_json` (shortest round-trip form)
//! and read with its `float_roundtrip` feature (workspace Cargo.toml), so
//! every f64 reads back bit for bit and a replay writes the same bytes.
//! No I/O here: the caller reads the file.

use serde::de::DeserializeOwned;
use serde_json::Value;

use crate::error::OffshoreError;
use crate::launch::LaunchInputs;
use crate::scenario::LandingInputs;

/// Inputs read back, and the seed if the text was a record.
#[derive(Clone, Debug, PartialEq)]
pub struct Replay<I> {
    pub inputs: I,
    /// The record's `seed` (`None`: a bare inputs object).
    pub seed: Option<u64>,
}

/// Why a text could not be replayed: where (a dotted field path in the
/// JSON, empty for the whole text) and what.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}{message}", if path.is_empty() { String::new() } else { format!("{path}: ") })]
pub struct ReplayError {
    pub path: String,
    pub message: String,
}

fn err(path: impl Into<String>, message: impl Into<String>) -> ReplayError {
    ReplayError {
        path: path.into(),
        message: message.into(),
    }
}

/// What the operations have in common for reading back.
pub trait ReplayInputs: DeserializeOwned {
    /// `landing` or `take-off`.
    const KIND: &'static str;
    /// A top-level record field only this operation's record has.
    const MARKER: &'static str;
    /// The `operation` a campaign's replay file names.
    const OPERATION: &'static str;
    /// The command that replays the other operation's records.
    const OTHER: (&'static str, &'static str);
    fn check(&self) -> Result<(), OffshoreError>;
}

impl ReplayInputs for LandingInputs {
    const KIND: &'static str = "landing";
    const MARKER: &'static str = "wave_off";
    const OPERATION: &'static str = "landing";
    const OTHER: (&'static str, &'static str) = ("release_airspeed_m_s", "elektrail launch");
    fn check(&self) -> Result<(), OffshoreError> {
        self.validate()
    }
}

impl ReplayInputs for LaunchInputs {
    const KIND: &'static str = "take-off";
    const MARKER: &'static str = "release_airspeed_m_s";
    const OPERATION: &'static str = "takeoff";
    const OTHER: (&'static str, &'static str) = ("wave_off", "elektrail land");
    fn check(&self) -> Result<(), OffshoreError> {
        self.validate()
    }
}

/// A landing's inputs (and seed) from a record or a bare inputs object.
pub fn landing_from_json(text: &str) -> Result<Replay<LandingInputs>, ReplayError> {
    from_json(text)
}

/// A take-off's inputs (and seed) from a record or a bare inputs object.
pub fn launch_from_json(text: &str) -> Result<Replay<LaunchInputs>, ReplayError> {
    from_json(text)
}

/// [`landing_from_json`] / [`launch_from_json`] for either operation.
pub fn from_json<I: ReplayInputs>(text: &str) -> Result<Replay<I>, ReplayError> {
    let v: Value =
        serde_json::from_str(text).map_err(|e| err("", format!("not valid JSON: {e}")))?;
    let Value::Object(mut obj) = v else {
        return Err(err(
            "",
            format!(
                "expected a JSON object: a {} record (with `seed` and `inputs`) or its inputs",
                I::KIND
            ),
        ));
    };
    let other_op = obj
        .get("operation")
        .and_then(Value::as_str)
        .is_some_and(|o| o != I::OPERATION);
    if other_op || obj.contains_key(I::OTHER.0) {
        return Err(err(
            "",
            format!(
                "this is not a {} record: replay it with `{} --inputs`",
                I::KIND,
                I::OTHER.1
            ),
        ));
    }
    if obj.contains_key("command") && obj.contains_key("record") {
        return Err(err(
            "",
            "this is a `--json` summary, which leaves the inputs out: replay the file written by `--record FILE`",
        ));
    }
    let (prefix, seed, body) = match obj.remove("inputs") {
        Some(inputs) => {
            let seed = match obj.get("seed") {
                None | Some(Value::Null) => None,
                Some(s) => Some(s.as_u64().ok_or_else(|| {
                    err("seed", format!("{s} is not an integer in [0, 2^64 − 1]"))
                })?),
            };
            ("inputs", seed, inputs)
        }
        None if obj.contains_key(I::MARKER) || obj.contains_key("seeds") => {
            return Err(err(
                "inputs",
                format!("missing: this {} record has no inputs to replay", I::KIND),
            ))
        }
        None => ("", None, Value::Object(obj)),
    };
    let inputs: I = serde_path_to_error::deserialize(body).map_err(|e| {
        let p = e.path().to_string();
        let path = match (prefix, p.as_str()) {
            (a, ".") => a.to_string(),
            ("", b) => b.to_string(),
            (a, b) => format!("{a}.{b}"),
        };
        err(path, e.into_inner().to_string())
    })?;
    inputs.check().map_err(|e| match e {
        OffshoreError::Input {
            field,
            value,
            allowed,
        } => err(
            if prefix.is_empty() {
                field
            } else {
                format!("{prefix}.{field}")
            },
            format!("{value} is invalid: allowed {allowed}"),
        ),
        other => err(prefix, other.to_string()),
    })?;
    Ok(Replay { inputs, seed })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sea_inputs() -> LandingInputs {
        LandingInputs {
            sea: Some(
                wave_motion::PlatformMotionConfig::preset(
                    2.0,
                    8.0,
                    wave_motion::PlatformPreset::BargeParametric,
                    3,
                )
                .unwrap(),
            ),
            ..LandingInputs::default()
        }
    }

    #[test]
    fn bare_inputs_and_records_read_back_equal() {
        let i = sea_inputs();
        let text = serde_json::to_string(&i).unwrap();
        let r = landing_from_json(&text).unwrap();
        assert_eq!(r.inputs, i);
        assert_eq!(r.seed, None);
        let rec =
            serde_json::json!({"result": "success", "wave_off": false, "seed": 7u64, "inputs": i});
        let r = landing_from_json(&rec.to_string()).unwrap();
        assert_eq!((r.inputs, r.seed), (i, Some(7)));
        // a default object: every field defaults
        assert_eq!(
            landing_from_json("{}").unwrap().inputs,
            LandingInputs::default()
        );
    }

    #[test]
    fn bad_files_name_the_path_and_the_range() {
        let i = sea_inputs();
        let mut v = serde_json::to_value(&i).unwrap();
        // Hs < 0: the JONSWAP constructor's check
        v["sea"]["sea"]["spectrum"]["Jonswap"]["hs"] = (-1.0).into();
        let e = landing_from_json(&v.to_string()).unwrap_err();
        assert!(e.path.starts_with("sea.sea.spectrum.Jonswap"), "{e}");
        assert!(e.message.contains("hs") && e.message.contains("> 0"), "{e}");
        // spreading exponent out of range
        let mut v = serde_json::to_value(&i).unwrap();
        v["sea"]["sea"]["spreading"] = serde_json::json!({"s": 500.0});
        let e = landing_from_json(&v.to_string()).unwrap_err();
        assert!(e.path.starts_with("sea.sea.spreading"), "{e}");
        assert!(e.message.contains("0.5 <= spreading_s <= 200"), "{e}");
        // unknown field, with the record prefix
        let mut v = serde_json::to_value(&i).unwrap();
        v["tolerances"]["dx_mm"] = 1.0.into();
        let rec = serde_json::json!({"seed": 1, "inputs": v});
        let e = landing_from_json(&rec.to_string()).unwrap_err();
        assert!(e.path.starts_with("inputs.tolerances"), "{e}");
        assert!(e.message.contains("dx_mm"), "{e}");
        // a tolerance <= 0: validate's named field, prefixed
        let mut v = serde_json::to_value(&i).unwrap();
        v["tolerances"]["dx_m"] = 0.0.into();
        let rec = serde_json::json!({"seed": 1, "inputs": v});
        let e = landing_from_json(&rec.to_string()).unwrap_err();
        assert_eq!(e.path, "inputs.tolerances.dx_m", "{e}");
        // a take-off record is not a landing
        let e = landing_from_json(r#"{"release_airspeed_m_s": 25, "inputs": {}}"#).unwrap_err();
        assert!(e.message.contains("elektrail launch"), "{e}");
        // a coupling that would take more than 1e6 steps
        let e = landing_from_json(
            r#"{"coupling": {"dt_approach_s": 1e-5, "dt_s": 1e-5, "dt_window_s": 1e-5, "t_max_s": 600}}"#,
        )
        .unwrap_err();
        assert_eq!(e.path, "coupling.t_max_s", "{e}");
        assert!(e.message.contains("1e6 steps"), "{e}");
        // the --json summary has no inputs
        let e = landing_from_json(r#"{"command": "land", "record": {}}"#).unwrap_err();
        assert!(e.message.contains("--record"), "{e}");
        // a negative seed
        let e = landing_from_json(r#"{"seed": -1, "inputs": {}}"#).unwrap_err();
        assert_eq!(e.path, "seed");
        assert!(landing_from_json("[1]").is_err());
        assert!(landing_from_json("{").unwrap_err().message.contains("JSON"));
    }

    #[test]
    fn rao_tables_deserialise_through_their_constructor() {
        let mut i = sea_inputs();
        let c = i.sea.as_mut().unwrap();
        c.response = wave_motion::PlatformPreset::Barge.response();
        let text = serde_json::to_string(&i).unwrap();
        assert_eq!(landing_from_json(&text).unwrap().inputs, i);
        // non-monotone frequency grid
        let mut v: Value = serde_json::from_str(&text).unwrap();
        let tables = v["sea"]["response"]["Table"]["tables"]
            .as_array_mut()
            .unwrap();
        let t = tables.iter_mut().find(|t| !t.is_null()).unwrap();
        let w = t["omega"].as_array_mut().unwrap();
        w.swap(0, 1);
        let e = landing_from_json(&v.to_string()).unwrap_err();
        assert!(e.path.starts_with("sea.response.Table.tables"), "{e}");
        assert!(e.message.contains("strictly increasing"), "{e}");
    }

    #[test]
    fn launch_inputs_read_back_equal() {
        let i = LaunchInputs {
            sea: sea_inputs().sea,
            climb_s: 4.0,
            ..LaunchInputs::default()
        };
        let rec = serde_json::json!({"seed": 9, "release_airspeed_m_s": 25.0, "inputs": i});
        let r = launch_from_json(&rec.to_string()).unwrap();
        assert_eq!((r.inputs, r.seed), (i, Some(9)));
        let e = launch_from_json(r#"{"wave_off": true, "inputs": {}}"#).unwrap_err();
        assert!(e.message.contains("elektrail land"), "{e}");
    }

    use proptest::prelude::*;

    fn presets() -> Vec<wave_motion::PlatformPreset> {
        use wave_motion::PlatformPreset::*;
        vec![BargeParametric, SemiSubParametric, SparParametric]
    }

    /// Hs, Tp, γ, spreading s, wave heading, components, exact-Hs normalisation.
    type DrawnSea = (f64, f64, Option<f64>, Option<f64>, f64, usize, bool);

    /// A valid landing's inputs from a few drawn numbers (validated).
    #[allow(clippy::too_many_arguments)]
    fn drawn(
        sea: Option<DrawnSea>,
        preset: wave_motion::PlatformPreset,
        w20: f64,
        from: f64,
        turbulence: bool,
        tol: f64,
        tension: Option<f64>,
        distance: f64,
    ) -> LandingInputs {
        let mut i = LandingInputs::default();
        if let Some((hs, tp, gamma, spread, heading, n, exact)) = sea {
            let mut j = match gamma {
                Some(g) => wave_motion::Jonswap::with_gamma(hs, tp, g).unwrap(),
                None => wave_motion::Jonswap::new(hs, tp).unwrap(),
            };
            if exact {
                j = j.with_normalisation(wave_motion::Normalisation::ExactHs);
            }
            let mut c = wave_motion::PlatformMotionConfig::preset(hs, tp, preset, 1).unwrap();
            c.sea.spectrum = wave_motion::Spectrum::Jonswap(j);
            c.sea.spreading = spread.map(|s| wave_motion::CosineSpreading::new(s).unwrap());
            c.sea.mean_direction_rad = heading;
            c.synthesis.n_components = n;
            i.sea = Some(c);
        }
        i.wind.speed_w20_m_s = w20;
        i.wind.from_rad = from;
        if turbulence {
            i.wind.turbulence = Some(Default::default());
        }
        i.tolerances = i.tolerances.scaled(tol);
        if let Some(t) = tension {
            i.tether = elektrail_aircraft::TetherLaw::Constant { tension_n: t };
        }
        i.approach.distance_m = distance;
        i
    }

    fn sea_strategy() -> impl Strategy<Value = Option<DrawnSea>> {
        proptest::option::of((
            0.2f64..4.0,
            5.0f64..14.0,
            proptest::option::of(1.0f64..7.0),
            proptest::option::of(0.5f64..200.0),
            -3.1f64..3.1,
            10usize..400,
            any::<bool>(),
        ))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]

        /// Arbitrary valid inputs: serialise → read back → equal, and written
        /// again to the same bytes.
        #[test]
        fn valid_inputs_round_trip(
            sea in sea_strategy(),
            preset in proptest::sample::select(presets()),
            w20 in 0.0f64..15.0,
            from in -3.1f64..3.1,
            turbulence in any::<bool>(),
            tol in 0.3f64..3.0,
            tension in proptest::option::of(0.0f64..500.0),
            distance in 60.0f64..1000.0,
            seed in any::<u64>(),
        ) {
            let i = drawn(sea, preset, w20, from, turbulence, tol, tension, distance);
            prop_assume!(i.validate().is_ok());
            let text = serde_json::to_string(&i).unwrap();
            let back = landing_from_json(&text).unwrap().inputs;
            prop_assert_eq!(&back, &i);
            prop_assert_eq!(serde_json::to_string(&back).unwrap(), text);
            let rec = serde_json::json!({"seed": seed, "inputs": i});
            let r = landing_from_json(&rec.to_string()).unwrap();
            prop_assert_eq!(r.seed, Some(seed));
        }

        /// Arbitrary mutations of a valid inputs JSON (values replaced by
        /// other JSON, keys removed or added) never panic: an error or
        /// inputs that validate.
        #[test]
        fn mutated_inputs_never_panic(
            sea in sea_strategy(),
            picks in proptest::collection::vec((any::<proptest::sample::Index>(), 0usize..14), 1..6),
        ) {
            let i = drawn(sea, wave_motion::PlatformPreset::SemiSubParametric, 5.0, 0.0, true, 1.0, None, 200.0);
            let mut v = serde_json::to_value(&i).unwrap();
            for (at, what) in picks {
                let paths = leaves(&v, String::new());
                let p = &paths[at.index(paths.len())];
                mutate(&mut v, p, what);
            }
            match landing_from_json(&v.to_string()) {
                Ok(r) => prop_assert!(r.inputs.validate().is_ok()),
                Err(e) => prop_assert!(!e.message.is_empty()),
            }
        }
    }

    /// JSON pointers of every value in `v`.
    fn leaves(v: &Value, at: String) -> Vec<String> {
        let mut out = vec![at.clone()];
        match v {
            Value::Object(m) => {
                for (k, x) in m {
                    out.extend(leaves(x, format!("{at}/{k}")));
                }
            }
            Value::Array(a) => {
                for (k, x) in a.iter().enumerate() {
                    out.extend(leaves(x, format!("{at}/{k}")));
                }
            }
            _ => {}
        }
        out
    }

    fn mutate(v: &mut Value, pointer: &str, what: usize) {
        let replacement = match what {
            0 => Value::Null,
            1 => (-1.0).into(),
            2 => 0.0.into(),
            3 => 1e308.into(),
            4 => (-1e308).into(),
            5 => "x".into(),
            6 => true.into(),
            7 => Value::Array(vec![]),
            8 => serde_json::json!({}),
            9 => u64::MAX.into(),
            10 => 1e-300.into(),
            11 => (-7i64).into(),
            // 12: remove the key, 13: add an unknown key beside it
            _ => Value::Null,
        };
        if what >= 12 {
            let (parent, key) = pointer.rsplit_once('/').unwrap_or(("", ""));
            if let Some(Value::Object(m)) = v.pointer_mut(parent) {
                if what == 12 {
                    m.remove(key);
                } else {
                    m.insert("no_such_field".into(), 1.0.into());
                }
            }
            return;
        }
        if let Some(x) = v.pointer_mut(pointer) {
            *x = replacement;
        }
    }
}

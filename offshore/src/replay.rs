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
    /// The command that replays the other operation's records.
    const OTHER: (&'static str, &'static str);
    fn check(&self) -> Result<(), OffshoreError>;
}

impl ReplayInputs for LandingInputs {
    const KIND: &'static str = "landing";
    const MARKER: &'static str = "wave_off";
    const OTHER: (&'static str, &'static str) = ("release_airspeed_m_s", "elektrail launch");
    fn check(&self) -> Result<(), OffshoreError> {
        self.validate()
    }
}

impl ReplayInputs for LaunchInputs {
    const KIND: &'static str = "take-off";
    const MARKER: &'static str = "release_airspeed_m_s";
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
    if obj.contains_key(I::OTHER.0) {
        return Err(err(
            "",
            format!(
                "this is not a {} record (it has `{}`): replay it with `{} --inputs`",
                I::KIND,
                I::OTHER.0,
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
}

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

use serde::de::{self, DeserializeOwned};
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
///
/// Memory stays of the order of the text and the inputs read (review 5,
/// F6): the text is read twice without building a JSON tree. The first
/// pass keeps only which top-level fields there are (and the small `seed`
/// and `operation`), skipping every other value unparsed into memory; the
/// second deserialises `inputs` (or the bare object) straight into the
/// inputs type, field paths tracked by `serde_path_to_error`.
pub fn from_json<I: ReplayInputs>(text: &str) -> Result<Replay<I>, ReplayError> {
    let top = {
        let mut de = serde_json::Deserializer::from_str(text);
        let top = de::DeserializeSeed::deserialize(
            TopSeed {
                marker: I::MARKER,
                other: I::OTHER.0,
            },
            &mut de,
        )
        .and_then(|t| de.end().map(|()| t));
        match top {
            Ok(t) => t,
            Err(e) if e.classify() == serde_json::error::Category::Data => {
                return Err(err(
                    "",
                    format!(
                    "expected a JSON object: a {} record (with `seed` and `inputs`) or its inputs",
                    I::KIND
                ),
                ))
            }
            Err(e) => return Err(err("", format!("not valid JSON: {e}"))),
        }
    };
    let other_op = top.operation.as_deref().is_some_and(|o| o != I::OPERATION);
    if other_op || top.other {
        return Err(err(
            "",
            format!(
                "this is not a {} record: replay it with `{} --inputs`",
                I::KIND,
                I::OTHER.1
            ),
        ));
    }
    if top.command && top.record {
        return Err(err(
            "",
            "this is a `--json` summary, which leaves the inputs out: replay the file written by `--record FILE`",
        ));
    }
    let (prefix, seed) = if top.inputs {
        let seed = match top.seed {
            None | Some(Scalar::Null) => None,
            Some(Scalar::U64(s)) => Some(s),
            Some(other) => {
                return Err(err(
                    "seed",
                    format!("{} is not an integer in [0, 2^64 − 1]", other.shown()),
                ))
            }
        };
        ("inputs", seed)
    } else if top.marker || top.seeds {
        return Err(err(
            "inputs",
            format!("missing: this {} record has no inputs to replay", I::KIND),
        ));
    } else {
        ("", None)
    };
    let mut path = None;
    let mut de = serde_json::Deserializer::from_str(text);
    let read = if top.inputs {
        de::DeserializeSeed::deserialize(
            InputsField::<I> {
                path: &mut path,
                _i: std::marker::PhantomData,
            },
            &mut de,
        )
    } else {
        de::DeserializeSeed::deserialize(
            Tracked::<I> {
                path: &mut path,
                _i: std::marker::PhantomData,
            },
            &mut de,
        )
    };
    let inputs: I = read.map_err(|e| {
        let p = path.map(|p| p.to_string()).unwrap_or_else(|| ".".into());
        let path = match (prefix, p.as_str()) {
            (a, ".") => a.to_string(),
            ("", b) => b.to_string(),
            (a, b) => format!("{a}.{b}"),
        };
        err(path, e.to_string())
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

/// What the first pass keeps of the top-level object.
#[derive(Default)]
struct Top {
    inputs: bool,
    seed: Option<Scalar>,
    operation: Option<String>,
    /// The other operation's marker field.
    other: bool,
    /// This operation's marker field.
    marker: bool,
    seeds: bool,
    command: bool,
    record: bool,
}

/// A top-level value kept small: a number, string, null or bool (arrays and
/// objects are skipped, only named).
enum Scalar {
    Null,
    U64(u64),
    Str(String),
    /// How another value is shown in a message.
    Shown(String),
}

impl Scalar {
    /// The value as a message shows it (long strings cut).
    fn shown(&self) -> String {
        let s = match self {
            Scalar::Null => "null".to_string(),
            Scalar::U64(u) => u.to_string(),
            Scalar::Str(s) => Value::String(s.clone()).to_string(),
            Scalar::Shown(s) => s.clone(),
        };
        if s.chars().count() > 40 {
            format!("{}…", s.chars().take(40).collect::<String>())
        } else {
            s
        }
    }
}

impl<'de> de::Deserialize<'de> for Scalar {
    fn deserialize<D: de::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> de::Visitor<'de> for V {
            type Value = Scalar;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("any JSON value")
            }
            fn visit_unit<E>(self) -> Result<Scalar, E> {
                Ok(Scalar::Null)
            }
            fn visit_none<E>(self) -> Result<Scalar, E> {
                Ok(Scalar::Null)
            }
            fn visit_bool<E>(self, b: bool) -> Result<Scalar, E> {
                Ok(Scalar::Shown(b.to_string()))
            }
            fn visit_u64<E>(self, u: u64) -> Result<Scalar, E> {
                Ok(Scalar::U64(u))
            }
            fn visit_i64<E>(self, i: i64) -> Result<Scalar, E> {
                Ok(Scalar::Shown(i.to_string()))
            }
            fn visit_f64<E>(self, x: f64) -> Result<Scalar, E> {
                Ok(Scalar::Shown(Value::from(x).to_string()))
            }
            fn visit_str<E>(self, s: &str) -> Result<Scalar, E> {
                Ok(Scalar::Str(s.to_string()))
            }
            fn visit_seq<A: de::SeqAccess<'de>>(self, mut a: A) -> Result<Scalar, A::Error> {
                while a.next_element::<de::IgnoredAny>()?.is_some() {}
                Ok(Scalar::Shown("an array".into()))
            }
            fn visit_map<A: de::MapAccess<'de>>(self, mut a: A) -> Result<Scalar, A::Error> {
                while a.next_entry::<de::IgnoredAny, de::IgnoredAny>()?.is_some() {}
                Ok(Scalar::Shown("an object".into()))
            }
        }
        d.deserialize_any(V)
    }
}

/// A top-level key the first pass looks for (anything else: `Skip`).
enum Key {
    Inputs,
    Seed,
    Operation,
    Other,
    Marker,
    Seeds,
    Command,
    Record,
    Skip,
}

/// Reads a key without keeping it.
struct KeySeed {
    marker: &'static str,
    other: &'static str,
}

impl<'de> de::DeserializeSeed<'de> for KeySeed {
    type Value = Key;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<Key, D::Error> {
        d.deserialize_str(self)
    }
}

impl<'de> de::Visitor<'de> for KeySeed {
    type Value = Key;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a field name")
    }
    fn visit_str<E>(self, k: &str) -> Result<Key, E> {
        Ok(match k {
            "inputs" => Key::Inputs,
            "seed" => Key::Seed,
            "operation" => Key::Operation,
            "seeds" => Key::Seeds,
            "command" => Key::Command,
            "record" => Key::Record,
            k if k == self.other => Key::Other,
            k if k == self.marker => Key::Marker,
            _ => Key::Skip,
        })
    }
}

/// The first pass: which top-level fields there are.
struct TopSeed {
    marker: &'static str,
    other: &'static str,
}

impl<'de> de::DeserializeSeed<'de> for TopSeed {
    type Value = Top;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<Top, D::Error> {
        d.deserialize_map(self)
    }
}

impl<'de> de::Visitor<'de> for TopSeed {
    type Value = Top;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a JSON object")
    }
    fn visit_map<A: de::MapAccess<'de>>(self, mut m: A) -> Result<Top, A::Error> {
        let mut t = Top::default();
        while let Some(k) = m.next_key_seed(KeySeed {
            marker: self.marker,
            other: self.other,
        })? {
            // the last of repeated keys counts (as a JSON object read whole)
            match k {
                Key::Seed => t.seed = Some(m.next_value()?),
                Key::Operation => {
                    t.operation = match m.next_value()? {
                        Scalar::Str(s) => Some(s),
                        _ => None,
                    }
                }
                k => {
                    m.next_value::<de::IgnoredAny>()?;
                    match k {
                        Key::Inputs => t.inputs = true,
                        Key::Other => t.other = true,
                        Key::Marker => t.marker = true,
                        Key::Seeds => t.seeds = true,
                        Key::Command => t.command = true,
                        Key::Record => t.record = true,
                        _ => {}
                    }
                }
            }
        }
        Ok(t)
    }
}

/// The inputs deserialised with their field path tracked (kept in `path`
/// on an error).
struct Tracked<'p, I> {
    path: &'p mut Option<serde_path_to_error::Path>,
    _i: std::marker::PhantomData<I>,
}

impl<'de, I: DeserializeOwned> de::DeserializeSeed<'de> for Tracked<'_, I> {
    type Value = I;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<I, D::Error> {
        let mut track = serde_path_to_error::Track::new();
        match I::deserialize(serde_path_to_error::Deserializer::new(d, &mut track)) {
            Ok(i) => Ok(i),
            Err(e) => {
                *self.path = Some(track.path());
                Err(e)
            }
        }
    }
}

/// The second pass over a record: its `inputs` field (the last one, if
/// repeated), every other value skipped.
struct InputsField<'p, I> {
    path: &'p mut Option<serde_path_to_error::Path>,
    _i: std::marker::PhantomData<I>,
}

impl<'de, I: DeserializeOwned> de::DeserializeSeed<'de> for InputsField<'_, I> {
    type Value = I;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<I, D::Error> {
        d.deserialize_map(self)
    }
}

impl<'de, I: DeserializeOwned> de::Visitor<'de> for InputsField<'_, I> {
    type Value = I;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a JSON object")
    }
    fn visit_map<A: de::MapAccess<'de>>(self, mut m: A) -> Result<I, A::Error> {
        let mut inputs = None;
        while let Some(k) = m.next_key_seed(KeySeed {
            marker: "",
            other: "",
        })? {
            match k {
                Key::Inputs => {
                    inputs = Some(m.next_value_seed(Tracked::<I> {
                        path: &mut *self.path,
                        _i: std::marker::PhantomData,
                    })?)
                }
                _ => {
                    m.next_value::<de::IgnoredAny>()?;
                }
            }
        }
        inputs.ok_or_else(|| de::Error::missing_field("inputs"))
    }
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

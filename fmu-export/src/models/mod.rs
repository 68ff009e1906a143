//! Registry of exportable models (the side table the packager and tests use).

pub mod elektrail;
pub mod elektrail_landing;
#[cfg(feature = "test-model")]
pub mod oscillator;
pub mod platform_motion;
pub mod uav_approach;

use crate::harness::{Experiment, ResultTable};
use crate::CoSimModel;

/// A landing seed given as a String parameter `field` (FMI 2.0 Integers are
/// 32-bit, a campaign's sample seeds are u64): `""` = not given (the
/// model's Integer seed applies), else the decimal digits of a u64, nothing
/// else (no sign, spaces, `0x` or exponent), so the text of a samples.csv
/// `seed` cell is taken as it is and a typo is an error, not another seed.
pub fn parse_seed_u64(field: &str, text: &str) -> Result<Option<u64>, String> {
    if text.is_empty() {
        return Ok(None);
    }
    let shown: String = text.chars().take(40).collect();
    let more = if text.chars().count() > 40 { "..." } else { "" };
    let bad = || {
        format!(
            "invalid parameter {field} = \"{shown}{more}\": allowed the decimal digits of a seed 0 ... {} (no sign or spaces), or empty to use the Integer seed",
            u64::MAX
        )
    };
    if !text.bytes().all(|b| b.is_ascii_digit()) {
        return Err(bad());
    }
    text.parse::<u64>().map(Some).map_err(|_| bad())
}

/// The String value of a seed parsed by [`parse_seed_u64`] (`""` = not given).
pub fn seed_u64_text(seed: Option<u64>) -> String {
    seed.map_or_else(String::new, |s| s.to_string())
}

/// Everything the packager needs to know about one model.
#[derive(Clone, Copy)]
pub struct ModelEntry {
    pub model_name: &'static str,
    /// The `[[example]]` cdylib target in fmu-export/Cargo.toml that exports this model.
    pub cdylib_target: &'static str,
    /// Shipped models are packaged by default; test models only on request.
    pub ships: bool,
    /// Checked-in copy of modelDescription.xml, relative to the workspace root.
    pub checked_in_xml: &'static str,
    pub model_description: fn() -> String,
    pub guid: fn() -> String,
    /// Reference experiment for `<MODEL>_ref.csv`, `_ref.opt`, `_in.csv`.
    pub reference: Option<fn() -> Experiment>,
    pub run_in_process: fn(&Experiment) -> Result<ResultTable, String>,
    /// Extra HTML for documentation/index.html.
    pub doc_html: &'static str,
    pub variables: &'static [crate::Variable],
    /// [`crate::variables::check_start_values`] for this model.
    pub check_start_values: fn() -> Result<(), Vec<String>>,
}

impl ModelEntry {
    pub fn new<M: CoSimModel>(
        cdylib_target: &'static str,
        ships: bool,
        checked_in_xml: &'static str,
        reference: Option<fn() -> Experiment>,
        doc_html: &'static str,
    ) -> Self {
        ModelEntry {
            model_name: M::MODEL_NAME,
            cdylib_target,
            ships,
            checked_in_xml,
            model_description: crate::model_description_xml::<M>,
            guid: M::guid,
            reference,
            run_in_process: crate::harness::run_in_process::<M>,
            doc_html,
            variables: M::variables(),
            check_start_values: crate::variables::check_start_values::<M>,
        }
    }
}

/// All models this crate can export.
#[allow(clippy::vec_init_then_push)]
pub fn registry() -> Vec<ModelEntry> {
    #[allow(unused_mut)]
    let mut v = Vec::new();
    v.push(ModelEntry::new::<elektrail::ElektRail>(
        "elektrail_fmu",
        true,
        "modelDescription/ElektRail.xml",
        Some(elektrail::reference),
        elektrail::DOC_HTML,
    ));
    v.push(ModelEntry::new::<platform_motion::PlatformMotion>(
        "platform_motion_fmu",
        true,
        "modelDescription/PlatformMotion.xml",
        Some(platform_motion::reference),
        platform_motion::DOC_HTML,
    ));
    v.push(ModelEntry::new::<uav_approach::UavApproach>(
        "uav_approach_fmu",
        true,
        "modelDescription/UavApproach.xml",
        Some(uav_approach::reference),
        uav_approach::DOC_HTML,
    ));
    #[cfg(feature = "test-model")]
    v.push(ModelEntry::new::<oscillator::Oscillator>(
        "oscillator_fmu",
        false,
        "fmu-export/tests/data/Oscillator.xml",
        Some(oscillator_reference),
        "<p>Test model of the ElektRail FMI layer; not shipped.</p>",
    ));
    v
}

pub fn find(name: &str) -> Option<ModelEntry> {
    registry().into_iter().find(|e| e.model_name == name)
}

#[cfg(feature = "test-model")]
pub fn oscillator_reference() -> Experiment {
    use crate::harness::{InputTable, Value};
    let (t0, t1, h): (f64, f64, f64) = (0.0, 10.0, 0.01);
    let n = ((t1 - t0) / h).round() as usize;
    let rows = (0..=n)
        .map(|i| {
            let t = t0 + i as f64 * h;
            let f = if t < 3.0 {
                0.0
            } else {
                0.5 * (t - 3.0).min(2.0)
            };
            vec![t, f, 0.0]
        })
        .collect();
    Experiment {
        start_time: t0,
        stop_time: t1,
        step_size: h,
        rel_tolerance: 1e-6,
        start_values: vec![
            ("spring.k".into(), Value::Real(9.0)),
            ("damper.c".into(), Value::Real(0.3)),
            ("x0".into(), Value::Real(0.5)),
            ("label".into(), Value::String("reference run".into())),
        ],
        inputs: InputTable {
            names: vec!["F".into(), "brake".into()],
            rows,
        },
        outputs: vec![
            "x".into(),
            "v".into(),
            "a".into(),
            "energy".into(),
            "crossings".into(),
            "moving_right".into(),
            "last_crossing_time".into(),
        ],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_strings() {
        assert_eq!(parse_seed_u64("seed_u64", ""), Ok(None));
        assert_eq!(parse_seed_u64("seed_u64", "0"), Ok(Some(0)));
        assert_eq!(parse_seed_u64("seed_u64", "007"), Ok(Some(7)));
        assert_eq!(
            parse_seed_u64("seed_u64", "18446744073709551615"),
            Ok(Some(u64::MAX))
        );
        for bad in [
            "18446744073709551616",
            "-1",
            "+1",
            " 1",
            "1 ",
            "0x10",
            "1e3",
            "1.0",
            "abc",
            "\u{663}",
        ] {
            let e = parse_seed_u64("sea.landing_seed_u64", bad).unwrap_err();
            assert!(
                e.contains("sea.landing_seed_u64") && e.contains("18446744073709551615"),
                "{e}"
            );
        }
        let long = "9".repeat(10_000);
        let e = parse_seed_u64("seed_u64", &long).unwrap_err();
        assert!(e.len() < 300, "the message shows a prefix only: {e}");
        assert_eq!(seed_u64_text(None), "");
        assert_eq!(seed_u64_text(Some(u64::MAX)), "18446744073709551615");
    }
}

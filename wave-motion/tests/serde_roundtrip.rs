//! Deserialize of the sea types (read back from a landing record): what is
//! written reads back equal and synthesises the same sea, bit for bit; what
//! the constructors refuse is refused on the way in, naming the field.

use wave_motion::{
    CosineSpreading, FrequencyMode, Jonswap, Normalisation, PlatformMotion, PlatformMotionConfig,
    PlatformPreset, RaoSet, ResponseModel, Spectrum, TabulatedSpectrum,
};

fn round_trip(c: &PlatformMotionConfig) -> PlatformMotionConfig {
    let text = serde_json::to_string(c).unwrap();
    let back: PlatformMotionConfig = serde_json::from_str(&text).unwrap();
    assert_eq!(&back, c);
    assert_eq!(
        serde_json::to_string(&back).unwrap(),
        text,
        "same bytes again"
    );
    back
}

fn same_motion(a: &PlatformMotionConfig, b: &PlatformMotionConfig) {
    let (ma, mb) = (
        PlatformMotion::new(a.clone()).unwrap(),
        PlatformMotion::new(b.clone()).unwrap(),
    );
    for k in 0..50 {
        let t = 0.37 * k as f64;
        let (x, y) = (ma.sample(t), mb.sample(t));
        assert_eq!(format!("{x:?}"), format!("{y:?}"), "t = {t}");
    }
}

#[test]
fn every_kind_of_sea_reads_back_equal_and_synthesises_the_same() {
    // JONSWAP with explicit γ, σ and exact-Hs normalisation, spread, a
    // parametric platform, Rayleigh amplitudes, bin medians, a band
    let mut c =
        PlatformMotionConfig::preset(2.5, 9.0, PlatformPreset::SemiSubParametric, 4).unwrap();
    c.sea.spectrum = Spectrum::Jonswap(
        Jonswap::with_gamma(2.5, 9.0, 2.7)
            .unwrap()
            .with_sigma(0.06, 0.11)
            .unwrap()
            .with_normalisation(Normalisation::ExactHs),
    );
    c.sea.spreading = Some(CosineSpreading::new(7.5).unwrap());
    c.sea.mean_direction_rad = 0.4;
    c.synthesis.random_amplitudes = true;
    c.synthesis.frequency_mode = FrequencyMode::BinMedian;
    c.synthesis.omega_range = Some((0.3, 2.9));
    c.platform_heading_rad = -0.2;
    c.rail.y_m = 3.0;
    let back = round_trip(&c);
    same_motion(&c, &back);
    // a tabulated spectrum and a BEM preset's RAO tables
    let mut c = PlatformMotionConfig::preset(1.0, 8.0, PlatformPreset::Barge, 9).unwrap();
    c.sea.spectrum = Spectrum::Tabulated(
        TabulatedSpectrum::new(vec![0.3, 0.6, 0.8, 1.2, 2.0], vec![0.0, 0.2, 0.5, 0.1, 0.0])
            .unwrap(),
    );
    let back = round_trip(&c);
    same_motion(&c, &back);
    // an RAO table read from CSV (full circle listed twice, the duplicate dropped)
    let csv = "dof,omega_rad_s,heading_rad,amp,phase_rad\n\
               heave,0.5,0,1,0\nheave,1.5,0,0.5,0.3\n\
               heave,0.5,3.141592653589793,1,0\nheave,1.5,3.141592653589793,0.4,0.2\n\
               heave,0.5,6.283185307179586,1,0\nheave,1.5,6.283185307179586,0.5,0.3\n";
    c.response = ResponseModel::Table(RaoSet::from_csv_str(csv, "t").unwrap());
    let back = round_trip(&c);
    same_motion(&c, &back);
}

fn refused(c: &PlatformMotionConfig, edit: impl Fn(&mut serde_json::Value)) -> String {
    let mut v = serde_json::to_value(c).unwrap();
    edit(&mut v);
    serde_json::from_value::<PlatformMotionConfig>(v)
        .unwrap_err()
        .to_string()
}

#[test]
fn what_the_constructors_refuse_is_refused_by_name() {
    let c = PlatformMotionConfig::preset(2.0, 8.0, PlatformPreset::BargeParametric, 1).unwrap();
    let e = refused(&c, |v| {
        v["sea"]["spectrum"]["Jonswap"]["tp"] = (-8.0).into()
    });
    assert!(e.contains("tp") && e.contains("tp > 0"), "{e}");
    let e = refused(&c, |v| {
        v["sea"]["spectrum"]["Jonswap"]["gamma"] = 12.0.into()
    });
    assert!(e.contains("1 <= gamma <= 10"), "{e}");
    let e = refused(&c, |v| {
        v["sea"]["spreading"] = serde_json::json!({"s": 0.1})
    });
    assert!(e.contains("spreading_s"), "{e}");
    let e =
        refused(
            &c,
            |v| {
                v["sea"]["spectrum"] =
                    serde_json::json!({"Tabulated": {"omega": [1.0, 0.5], "s": [1.0, 1.0]}})
            },
        );
    assert!(e.contains("not greater than previous"), "{e}");
    let e = refused(&c, |v| {
        v["response"]["Parametric"]["heave"]["damping_ratio"] = 3.0.into()
    });
    assert!(e.contains("0.01 <= damping_ratio < 2"), "{e}");
    let e = refused(&c, |v| v["synthesis"]["jitter"] = 0.0.into());
    assert!(e.contains("0 < jitter <= 1"), "{e}");
    let e = refused(&c, |v| {
        v["synthesis"]["omega_range"] = serde_json::json!([2.0, 1.0])
    });
    assert!(e.contains("omega_min"), "{e}");
    let e = refused(&c, |v| v["synthesis"]["seeds"] = 1.into());
    assert!(e.contains("unknown field `seeds`"), "{e}");
    let e = refused(&c, |v| v["rail"]["x"] = 1.into());
    assert!(e.contains("unknown field `x`"), "{e}");
    let mut t = c.clone();
    t.response = PlatformPreset::Spar.response();
    let e = refused(&t, |v| {
        let tables = v["response"]["Table"]["tables"].as_array_mut().unwrap();
        let h = tables.iter_mut().find(|x| !x.is_null()).unwrap();
        h["values"].as_array_mut().unwrap().pop();
    });
    assert!(e.contains("grid incomplete"), "{e}");
}

//! Time-domain synthesis: statistics of 3-hour records (Hs, Tp by spectral fit), response variance,
//! reproducibility, recurrence vs direct evaluation, crossing rates.

use std::f64::consts::PI;
use wave_motion::stats::{level_crossing_rate, welch_psd};
use wave_motion::*;

const DT: f64 = 0.5;
const THREE_HOURS: f64 = 10_800.0;

fn motion(hs: f64, tp: f64, preset: PlatformPreset, seed: u64) -> PlatformMotion {
    PlatformMotion::new(PlatformMotionConfig::preset(hs, tp, preset, seed).unwrap()).unwrap()
}

fn record(m: &PlatformMotion, dt: f64, duration: f64) -> Vec<DeckKinematics> {
    m.time_series(0.0, dt, (duration / dt) as usize).unwrap()
}

/// Welch PSD used in the Tp checks: 512-sample Hann segments (256 s at
/// dt = 0.5 s → Δω = 0.0245 rad/s, 3 % of ωp at Tp 8 s), 50 % overlap.
const SEG: usize = 512;

/// Width [rad/s] of the synthesis frequency bin at ωp: the bins hold equal
/// shares 1/N of μ = (1 − λ)E/m0 + λ(ω − ω_lo)/(ω_hi − ω_lo), so the width at
/// ω is 1/(N dμ/dω) with dμ/dω = (1 − λ)S(ω)/m0 + λ/(ω_hi − ω_lo).
fn synthesis_bin_at_peak(m: &PlatformMotion, cfg: &PlatformMotionConfig) -> f64 {
    let wp = cfg.sea.spectrum.peak_omega();
    let (lo, hi) = m.wave_field().omega_range();
    let lambda = cfg.synthesis.bin_mix;
    let dmu = (1.0 - lambda) * cfg.sea.spectrum.density(wp) / m.wave_field().m0_band()
        + lambda / (hi - lo);
    1.0 / (cfg.synthesis.n_components as f64 * dmu)
}

/// Tp errors of one 3 h record: (fit error in synthesis bins, fit error in
/// Welch bins, Welch-peak error in Welch bins, fitted γ, Hs from the record).
fn tp_errors(hs: f64, tp: f64, seed: u64) -> (f64, f64, f64, f64, f64) {
    let cfg = PlatformMotionConfig::preset(hs, tp, PlatformPreset::SemiSub, seed).unwrap();
    let m = PlatformMotion::new(cfg.clone()).unwrap();
    let eta: Vec<f64> = record(&m, DT, THREE_HOURS).iter().map(|k| k.eta).collect();
    let psd = welch_psd(&eta, DT, SEG).unwrap();
    let fit = fit_jonswap(&psd, &FitOptions::default()).unwrap();
    let wp = 2.0 * PI / tp;
    let dw = psd.resolution();
    (
        (fit.omega_p - wp) / synthesis_bin_at_peak(&m, &cfg),
        (fit.omega_p - wp) / dw,
        (psd.peak_omega_refined(1) - wp) / dw,
        fit.gamma,
        SeriesStats::new(&eta, DT).hs(),
    )
}

/// Sea states of the Hs/Tp validation: JONSWAP with the DNV γ (3.16, 2.87, 5.0)
/// and Pierson–Moskowitz (γ = 1: Tp/√Hs ≥ 5).
const SEAS: [(f64, f64); 6] = [
    (4.0, 8.0),
    (6.0, 10.0),
    (3.0, 6.0),
    (2.5, 8.0),
    (1.0, 6.0),
    (2.0, 12.0),
];

#[test]
fn hs_and_tp_recovered_over_three_hours() {
    // Tp from the record only: JONSWAP/PM least-squares fit (Tp, γ free) to the
    // Welch PSD of η (wave_motion::spectral_fit). Criterion (issue 4): within one
    // frequency bin — asserted for the synthesis bin at ωp (0.25–0.33 % of ωp for
    // these JONSWAP seas, 0.6 % for PM; 4–12× narrower than the Welch bin), hence
    // also within one Welch bin.
    for &(hs, tp) in &SEAS {
        let gamma = dnv_gamma(hs, tp).unwrap();
        for seed in 1..=5 {
            let (syn, welch, peak, g, hs_rec) = tp_errors(hs, tp, seed);
            let ctx = format!("Hs {hs} Tp {tp} γ {gamma:.2} seed {seed}");
            assert!((hs_rec / hs - 1.0).abs() < 0.02, "{ctx}: Hs {hs_rec}");
            assert!(
                syn.abs() <= 1.0,
                "{ctx}: fitted Tp off by {syn:.2} synthesis bins ({welch:.3} Welch bins)"
            );
            assert!(welch.abs() <= 1.0, "{ctx}: {welch} Welch bins");
            assert!(
                (g / gamma - 1.0).abs() < 0.1,
                "{ctx}: fitted γ {g:.3} vs {gamma:.3}"
            );
            // the plain Welch peak (3-bin smoothing, parabola) is good to one
            // Welch bin for peaked JONSWAP seas only; PM peaks are too flat
            // (d²ln S/dω² = −20/ωp²: up to 1.6 bins off), so no check there
            if gamma > 1.0 {
                assert!(peak.abs() <= 1.0, "{ctx}: Welch peak off by {peak} bins");
            }
        }
    }
}

/// Survey of the Tp estimators over more seeds (prints a table):
/// `cargo test -p wave-motion --release --test synthesis -- --ignored --nocapture tp_survey`
#[test]
#[ignore]
fn tp_survey() {
    let (mut all_syn, mut n) = (0.0, 0.0);
    for &(hs, tp) in &SEAS {
        let (mut w_syn, mut w_welch, mut w_peak, mut g_lo, mut g_hi) =
            (0.0f64, 0.0f64, 0.0f64, f64::MAX, 0.0f64);
        for seed in 1..=10 {
            let (syn, welch, peak, g, _) = tp_errors(hs, tp, seed);
            println!("Hs {hs} Tp {tp} seed {seed}: fit {syn:+.3} synthesis bins = {welch:+.3} Welch bins; Welch peak {peak:+.3} Welch bins; γ {g:.3}");
            w_syn = w_syn.max(syn.abs());
            w_welch = w_welch.max(welch.abs());
            w_peak = w_peak.max(peak.abs());
            (g_lo, g_hi) = (g_lo.min(g), g_hi.max(g));
            all_syn += syn * syn;
            n += 1.0;
        }
        println!(
            "== Hs {hs} Tp {tp} γ {:.2}: worst fit {w_syn:.3} synthesis bins / {w_welch:.3} Welch bins; worst Welch peak {w_peak:.3} Welch bins; fitted γ {g_lo:.2}…{g_hi:.2}",
            dnv_gamma(hs, tp).unwrap()
        );
    }
    println!(
        "rms fit error {:.3} synthesis bins over {n} records",
        (all_syn / n).sqrt()
    );
}

fn variance(x: impl Iterator<Item = f64>) -> f64 {
    let v: Vec<f64> = x.collect();
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    v.iter().map(|a| (a - mean) * (a - mean)).sum::<f64>() / n
}

#[test]
fn response_variance_matches_spectral_integral() {
    // (preset, Hs, Tp, wave direction relative to the platform [rad], spreading s)
    let cases = [
        (PlatformPreset::SemiSub, 4.0, 8.0, 0.0, None),
        (PlatformPreset::SemiSub, 6.0, 12.0, 0.5, None),
        (PlatformPreset::Barge, 2.5, 8.0, 0.6, None),
        (PlatformPreset::Spar, 6.0, 14.0, 0.3, None),
        (PlatformPreset::Barge, 3.0, 7.0, 0.4, Some(6.0)),
    ];
    for (preset, hs, tp, dir, spread) in cases {
        for seed in 1..=3 {
            let mut cfg = PlatformMotionConfig::preset(hs, tp, preset, seed).unwrap();
            cfg.sea.mean_direction_rad = dir;
            cfg.sea.spreading = spread.map(|s| CosineSpreading::new(s).unwrap());
            let m = PlatformMotion::new(cfg.clone()).unwrap();
            let r = record(&m, DT, THREE_HOURS);
            for dof in [Dof::Surge, Dof::Sway, Dof::Heave, Dof::Roll, Dof::Pitch] {
                let mom = response_moments(
                    &cfg.sea,
                    &cfg.response,
                    0.0,
                    dof,
                    m.wave_field().omega_range(),
                );
                let v = variance(r.iter().map(|k| k.motion.disp[dof.index()]));
                if mom.m0 == 0.0 {
                    // e.g. roll in head seas (symmetric hulls; BEM round-off
                    // removed by HydroDb::symmetrize)
                    assert_eq!(v, 0.0);
                    continue;
                }
                let ratio = v / mom.m0;
                assert!(
                    (ratio - 1.0).abs() < 0.03,
                    "{preset:?} Hs {hs} Tp {tp} dir {dir} s {spread:?} seed {seed} {dof:?}: var {v:e} vs ∫|H|²S {:e} (ratio {ratio})",
                    mom.m0
                );
                // velocity variance vs m2 (significant rate)
                let vv = variance(r.iter().map(|k| k.motion.vel[dof.index()]));
                assert!(
                    (vv / mom.m2 - 1.0).abs() < 0.05,
                    "{preset:?} {dof:?} seed {seed}: vel var ratio {}",
                    vv / mom.m2
                );
            }
        }
    }
}

#[test]
fn same_seed_identical_bits_and_golden_values() {
    // the parametric semisub: the golden bits pinned before the BEM presets
    let par = PlatformPreset::SemiSubParametric;
    let a = record(&motion(2.5, 8.0, par, 11), 0.1, 300.0);
    let b = record(&motion(2.5, 8.0, par, 11), 0.1, 300.0);
    let c = record(&motion(2.5, 8.0, par, 12), 0.1, 300.0);
    let bits = |r: &[DeckKinematics]| -> Vec<u64> {
        r.iter()
            .flat_map(|k| {
                [
                    k.eta,
                    k.motion.disp[2],
                    k.motion.disp[4],
                    k.rail.accel_along,
                    k.rail.accel_normal,
                ]
            })
            .map(f64::to_bits)
            .collect()
    };
    assert_eq!(bits(&a), bits(&b));
    assert_ne!(bits(&a), bits(&c));
    // Golden values: portable arithmetic only, so these bits hold on any IEEE-754 platform.
    let k = &a[1234];
    let golden = [
        k.eta.to_bits(),
        k.motion.disp[2].to_bits(),
        k.motion.disp[4].to_bits(),
    ];
    assert_eq!(golden, GOLDEN);
    // the BEM semisub (table lookups, 6 × 6 solves from the parsed JSON: + − × ÷
    // only, correctly rounded parsing), pinned when the BEM presets were introduced
    let p = record(&motion(2.5, 8.0, PlatformPreset::SemiSub, 11), 0.1, 300.0);
    let k = &p[1234];
    assert_eq!(
        [
            k.eta.to_bits(),
            k.motion.disp[2].to_bits(),
            k.motion.disp[4].to_bits()
        ],
        GOLDEN_BEM
    );
}

const GOLDEN_BEM: [u64; 3] = [
    4587110350530283432,
    4577582512900514014,
    13785522023441368659,
];

const GOLDEN: [u64; 3] = [
    4587110350530283432,
    4584734882735636835,
    4538594197061828960,
];

/// The rigid-motion series (no elevation, no rail) is the full series'
/// motion bit for bit, across re-anchoring, for a sea that moves all DOFs.
/// The semisub's BEM tables end at 3 rad/s inside the band (4.7 rad/s): the
/// rigid series leaves the components above out of its phasor sums (no
/// output needs them), the full one keeps them for the elevation.
#[test]
fn rigid_series_is_the_series_motion_bit_for_bit() {
    let mut cfg = PlatformMotionConfig::preset(3.0, 8.0, PlatformPreset::SemiSub, 5).unwrap();
    cfg.sea.mean_direction_rad = 0.7;
    cfg.synthesis.anchor_interval = 7;
    let m = PlatformMotion::new(cfg).unwrap();
    let above = m
        .wave_field()
        .components()
        .iter()
        .filter(|c| c.omega > 3.0)
        .count();
    assert!(above >= 8, "components above the tables: {above}");
    let (mut full, mut rigid) = (
        m.series(12.5, 0.2).unwrap(),
        m.rigid_series(12.5, 0.2).unwrap(),
    );
    let mut moved = [false; 6];
    for _ in 0..50 {
        assert_eq!(full.time().to_bits(), rigid.time().to_bits());
        let (a, b) = (full.next_sample().motion, rigid.next_motion());
        for (i, m) in moved.iter_mut().enumerate() {
            assert_eq!(a.disp[i].to_bits(), b.disp[i].to_bits());
            assert_eq!(a.vel[i].to_bits(), b.vel[i].to_bits());
            assert_eq!(a.acc[i].to_bits(), b.acc[i].to_bits());
            *m |= a.disp[i] != 0.0;
        }
    }
    assert!(
        moved[..5].iter().all(|&x| x),
        "surge … pitch respond: {moved:?}"
    );
}

#[test]
fn recurrence_matches_direct_evaluation() {
    let mut cfg = PlatformMotionConfig::preset(4.0, 9.0, PlatformPreset::Barge, 3).unwrap();
    cfg.rail = RailConfig {
        x_m: 15.0,
        y_m: -4.0,
        z_m: 8.0,
        axis_heading_rad: 0.3,
    };
    cfg.sea.mean_direction_rad = 0.7;
    cfg.synthesis.anchor_interval = 1000;
    let m = PlatformMotion::new(cfg).unwrap();
    let dt = 0.05;
    let n = (THREE_HOURS / dt) as usize;
    let mut worst: f64 = 0.0;
    let mut i = 0usize;
    m.for_each_sample(0.0, dt, n, |k| {
        if i.is_multiple_of(997) {
            let d = m.sample(k.t);
            for (x, y) in [
                (k.eta, d.eta),
                (k.motion.disp[2], d.motion.disp[2]),
                (k.motion.vel[3], d.motion.vel[3]),
                (k.motion.acc[4], d.motion.acc[4]),
                (k.rail.accel_along, d.rail.accel_along),
                (k.rail.pitch_rad, d.rail.pitch_rad),
            ] {
                worst = worst.max((x - y).abs());
            }
        }
        i += 1;
    })
    .unwrap();
    assert!(worst < 1e-10, "max |recurrence − direct| = {worst:e}");
}

#[test]
fn crossing_rates_and_periods_match_spectrum() {
    for seed in 1..=3 {
        let cfg = PlatformMotionConfig::preset(4.0, 8.0, PlatformPreset::SemiSub, seed).unwrap();
        let m = PlatformMotion::new(cfg.clone()).unwrap();
        let dt = 0.2;
        let r = record(&m, dt, THREE_HOURS);
        let eta: Vec<f64> = r.iter().map(|k| k.eta).collect();
        let mom = SpectralMoments::from_density(
            |w| cfg.sea.spectrum.density(w),
            m.wave_field().omega_range().0,
            m.wave_field().omega_range().1,
            4000,
        );
        let st = SeriesStats::new(&eta, dt);
        assert!(
            (st.tz() / mom.tz() - 1.0).abs() < 0.03,
            "Tz {} vs {}",
            st.tz(),
            mom.tz()
        );
        // tolerance grows with level: ~250 crossings of 2σ in 3 h (Poisson ±6 %)
        for (level, tol) in [(0.0, 0.05), (0.5, 0.08), (1.0, 0.10), (2.0, 0.20)] {
            let level = level * mom.std_dev();
            let ts = level_crossing_rate(&eta, dt, level);
            let rice = mom.upcrossing_rate(level);
            assert!(
                (ts / rice - 1.0).abs() < tol,
                "seed {seed} level {level}: {ts} vs Rice {rice}"
            );
        }
        // significant heave rate from the record vs 2√m2 of the heave response
        let heave = response_moments(
            &cfg.sea,
            &cfg.response,
            0.0,
            Dof::Heave,
            m.wave_field().omega_range(),
        );
        let vz: Vec<f64> = r.iter().map(|k| k.motion.vel[2]).collect();
        let shr = SeriesStats::new(&vz, dt).significant_amplitude();
        assert!((shr / heave.significant_rate() - 1.0).abs() < 0.03);
    }
}

#[test]
fn rayleigh_amplitudes_keep_phases_and_energy() {
    let mut sum = 0.0;
    for seed in 0..20 {
        let mut cfg = PlatformMotionConfig::preset(3.0, 9.0, PlatformPreset::Spar, seed).unwrap();
        let det = PlatformMotion::new(cfg.clone()).unwrap();
        cfg.synthesis.random_amplitudes = true;
        let ray = PlatformMotion::new(cfg).unwrap();
        let (a, b) = (det.wave_field().components(), ray.wave_field().components());
        assert!(a
            .iter()
            .zip(b)
            .all(|(x, y)| x.phase == y.phase && x.omega == y.omega));
        assert!(a.iter().zip(b).any(|(x, y)| x.amplitude != y.amplitude));
        sum += b
            .iter()
            .map(|c| 0.5 * c.amplitude * c.amplitude)
            .sum::<f64>()
            / det.wave_field().m0_band();
    }
    let mean = sum / 20.0;
    assert!((mean - 1.0).abs() < 0.05, "mean energy ratio {mean}");
}

#[test]
fn frequencies_are_not_on_a_regular_grid() {
    let m = motion(2.5, 8.0, PlatformPreset::SemiSub, 5);
    let w: Vec<f64> = m
        .wave_field()
        .components()
        .iter()
        .map(|c| c.omega)
        .collect();
    assert!(w.windows(2).all(|p| p[1] > p[0]));
    // spacings differ (no common period): min/max spacing ratio far from 1
    let d: Vec<f64> = w.windows(2).map(|p| p[1] - p[0]).collect();
    let (lo, hi) = d
        .iter()
        .fold((f64::MAX, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
    assert!(lo / hi < 0.5);
}

#[test]
fn bad_synthesis_inputs_rejected() {
    let field = |e: WaveError| match e {
        WaveError::InvalidParameter { field, .. } => field,
        other => panic!("{other:?}"),
    };
    let mut cfg = PlatformMotionConfig::preset(2.5, 8.0, PlatformPreset::SemiSub, 1).unwrap();
    cfg.synthesis.n_components = 0;
    assert_eq!(
        field(PlatformMotion::new(cfg.clone()).unwrap_err()),
        "n_components"
    );
    cfg.synthesis.n_components = 200;
    cfg.synthesis.omega_range = Some((1.0, 0.5));
    assert_eq!(
        field(PlatformMotion::new(cfg.clone()).unwrap_err()),
        "omega_min"
    );
    cfg.synthesis.omega_range = None;
    cfg.rail.x_m = f64::NAN;
    assert_eq!(
        field(PlatformMotion::new(cfg.clone()).unwrap_err()),
        "rail_x_m"
    );
    cfg.rail.x_m = 0.0;
    for (bin_mix, jitter, want) in [
        (-0.1, 0.5, "bin_mix"),
        (1.5, 0.5, "bin_mix"),
        (f64::NAN, 0.5, "bin_mix"),
        (0.5, 0.0, "jitter"),
        (0.5, 1.01, "jitter"),
        (0.5, f64::NAN, "jitter"),
    ] {
        let mut c = cfg.clone();
        c.synthesis.bin_mix = bin_mix;
        c.synthesis.jitter = jitter;
        let e = PlatformMotion::new(c).unwrap_err();
        assert!(e.to_string().contains(want), "{e}");
        assert_eq!(field(e), want);
    }
    for (bin_mix, jitter) in [(0.0, 1.0), (1.0, 1e-3)] {
        let mut c = cfg.clone();
        c.synthesis.bin_mix = bin_mix;
        c.synthesis.jitter = jitter;
        assert!(PlatformMotion::new(c).is_ok());
    }
    let m = PlatformMotion::new(cfg).unwrap();
    assert_eq!(field(m.time_series(0.0, 0.0, 10).unwrap_err()), "dt");
    assert_eq!(field(m.time_series(0.0, f64::NAN, 10).unwrap_err()), "dt");
    assert_eq!(
        field(PlatformMotionConfig::preset(2.5, -8.0, PlatformPreset::Spar, 1).unwrap_err()),
        "tp"
    );
}

#[test]
fn a_shared_energy_grid_gives_identical_motion() {
    use wave_motion::{EnergyGrid, PlatformMotion, PlatformMotionConfig, PlatformPreset};
    let c = PlatformMotionConfig::preset(2.5, 9.0, PlatformPreset::Barge, 5).unwrap();
    let g = EnergyGrid::new(&c.sea, &c.synthesis).unwrap();
    let a = PlatformMotion::new(c.clone()).unwrap();
    for seed in [5, 6] {
        let mut c2 = c.clone();
        c2.synthesis.seed = seed;
        let b = PlatformMotion::new_on_grid(c2.clone(), &g).unwrap();
        let r = PlatformMotion::new(c2).unwrap();
        assert_eq!(b.sample(3.7), r.sample(3.7));
        assert_eq!(b.sample(3.7) == a.sample(3.7), seed == 5);
    }
}

/// A grid built for another component count or bin mix still gives the
/// synthesis of the configuration used (its precomputed bins are not used).
#[test]
fn an_energy_grid_of_another_configuration_still_synthesises_right() {
    use wave_motion::{EnergyGrid, PlatformMotionConfig, PlatformPreset, WaveField};
    let c = PlatformMotionConfig::preset(2.5, 9.0, PlatformPreset::Barge, 5).unwrap();
    let g = EnergyGrid::new(&c.sea, &c.synthesis).unwrap();
    for (n, mix) in [
        (50, c.synthesis.bin_mix),
        (200, 0.5 * c.synthesis.bin_mix + 0.25),
    ] {
        let mut s = c.synthesis.clone();
        s.n_components = n;
        s.bin_mix = mix;
        let on = WaveField::synthesise_on(&c.sea, &s, &g).unwrap();
        let fresh = WaveField::synthesise(&c.sea, &s).unwrap();
        assert_eq!(on.components(), fresh.components(), "n {n} mix {mix}");
    }
}

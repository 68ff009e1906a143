//! Dryden turbulence against its specification: intensities and integral
//! length scales from long simulated records, no dependence of the variance
//! on the step, bit-identical records from one seed.

use elektrail_aircraft::*;
use nalgebra::Vector3;

const V: f64 = 25.0;
/// Frame-A height giving h = 30 m above the sea (origin 10 m above it).
const Z: f64 = 20.0;

fn wind(seed: u64) -> Wind {
    let cfg = WindConfig {
        speed_w20_m_s: 0.0,
        turbulence: Some(DrydenConfig {
            sigma_w_m_s: Some(1.0),
            ..Default::default()
        }),
        ..Default::default()
    };
    Wind::new(cfg, seed).unwrap()
}

/// Record of the (u, v, w) components (mean wind from 0 rad: u = −x, v = −y).
fn record(seed: u64, dt: f64, n: usize) -> [Vec<f64>; 3] {
    let mut w = wind(seed);
    let mut out = [
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
    ];
    for _ in 0..n {
        w.advance(dt, V, Z).unwrap();
        let t = w.turbulence();
        out[0].push(-t.x);
        out[1].push(-t.y);
        out[2].push(t.z);
    }
    out
}

fn std_dev(x: &[f64]) -> f64 {
    let m = x.iter().sum::<f64>() / x.len() as f64;
    (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len() as f64).sqrt()
}

/// Normalised autocorrelation at lags 0..=max_lag.
fn autocorr(x: &[f64], max_lag: usize) -> Vec<f64> {
    let n = x.len();
    let m = x.iter().sum::<f64>() / n as f64;
    let d: Vec<f64> = x.iter().map(|v| v - m).collect();
    let r0 = d.iter().map(|v| v * v).sum::<f64>() / n as f64;
    (0..=max_lag)
        .map(|k| {
            d[..n - k]
                .iter()
                .zip(&d[k..])
                .map(|(a, b)| a * b)
                .sum::<f64>()
                / (n - k) as f64
                / r0
        })
        .collect()
}

fn scales() -> DrydenScales {
    DrydenScales::low_altitude(30.0, 1.0)
}

#[test]
fn low_altitude_scales_follow_the_handbook_formulas() {
    // At 1000 ft the low-altitude model becomes isotropic: L_u = L_v = L_w = 1000 ft, σ_u = σ_v = σ_w.
    let s = DrydenScales::low_altitude(304.8, 2.0);
    assert!((s.l_u_m - 304.8).abs() < 1e-9 && (s.l_w_m - 304.8).abs() < 1e-9);
    assert!((s.sigma_u_m_s - 2.0).abs() < 1e-12 && (s.sigma_v_m_s - 2.0).abs() < 1e-12);
    // Near the surface the horizontal components are stronger and longer than w.
    let s = DrydenScales::low_altitude(10.0, 1.0);
    let h_ft = 10.0 / 0.3048;
    let d: f64 = 0.177 + 0.000823 * h_ft;
    assert!((s.sigma_u_m_s - d.powf(-0.4)).abs() < 1e-12 && s.sigma_u_m_s > 1.5);
    assert!((s.l_u_m - h_ft / d.powf(1.2) * 0.3048).abs() < 1e-9 && s.l_u_m > 5.0 * s.l_w_m);
    // σ_w = 0.1 W20 when not given.
    let cfg = WindConfig {
        turbulence: Some(DrydenConfig::default()),
        ..WindConfig::steady(12.0, 0.0)
    };
    let w = Wind::new(cfg, 1).unwrap();
    assert!((w.scales().sigma_w_m_s - 1.2).abs() < 1e-12);
}

#[test]
fn intensities_and_integral_length_scales_match_the_spec() {
    let dt = 0.25;
    let n = 1_600_000; // 4·10⁵ s ≈ 6.6·10⁴ T_u
    let rec = record(17, dt, n);
    let s = scales();
    let sig = [s.sigma_u_m_s, s.sigma_v_m_s, s.sigma_w_m_s];
    // Integral length: u → L_u (first order); v, w → L/2 (the Dryden transverse form).
    let len = [s.l_u_m, s.l_v_m / 2.0, s.l_w_m / 2.0];
    let t_corr = [s.l_u_m / V, s.l_v_m / V, s.l_w_m / V];
    for c in 0..3 {
        let sd = std_dev(&rec[c]);
        eprintln!("component {c}: σ {sd:.4} (spec {:.4})", sig[c]);
        assert!(
            (sd / sig[c] - 1.0).abs() < 0.03,
            "component {c}: σ {sd} vs {}",
            sig[c]
        );
        let max_lag = (10.0 * t_corr[c] / dt) as usize;
        let r = autocorr(&rec[c], max_lag);
        // Trapezoidal integral of R/σ² times V = integral length.
        let integral = (r.iter().sum::<f64>() - 0.5 * r[0] - 0.5 * r[max_lag]) * dt * V;
        eprintln!(
            "component {c}: integral length {integral:.2} m (spec {:.2} m)",
            len[c]
        );
        assert!(
            (integral / len[c] - 1.0).abs() < 0.06,
            "component {c}: length {integral} vs {}",
            len[c]
        );
        // Shape: R(T) = e⁻¹ (u) or e⁻¹/2 (v, w).
        let k = (t_corr[c] / dt).round() as usize;
        let tau = k as f64 * dt / t_corr[c];
        let expect = if c == 0 {
            (-tau).exp()
        } else {
            (-tau).exp() * (1.0 - tau / 2.0)
        };
        assert!(
            (r[k] - expect).abs() < 0.03,
            "component {c}: R(T) {} vs {expect}",
            r[k]
        );
    }
}

#[test]
fn variance_does_not_depend_on_the_step() {
    let s = scales();
    let sig = [s.sigma_u_m_s, s.sigma_v_m_s, s.sigma_w_m_s];
    for (dt, seed) in [(0.005, 1), (0.1, 2), (1.0, 3), (5.0, 4)] {
        let n = (6e4 / dt) as usize;
        let rec = record(seed, dt, n);
        for c in 0..3 {
            let sd = std_dev(&rec[c]);
            assert!(
                (sd / sig[c] - 1.0).abs() < 0.04,
                "dt {dt} component {c}: σ {sd} vs {}",
                sig[c]
            );
        }
    }
}

#[test]
fn same_seed_same_bits_other_seed_other_values() {
    let a = record(42, 0.01, 5000);
    let b = record(42, 0.01, 5000);
    let c = record(43, 0.01, 5000);
    for k in 0..3 {
        assert!(a[k]
            .iter()
            .zip(&b[k])
            .all(|(x, y)| x.to_bits() == y.to_bits()));
        assert!(a[k].iter().zip(&c[k]).any(|(x, y)| x != y));
    }
}

#[test]
fn wind_velocity_is_mean_plus_shear_plus_turbulence_plus_gust() {
    let gust = OneMinusCosineGust {
        amplitude_m_s: 4.0,
        ramp_s: 1.5,
        start_s: 10.0,
        direction: Vector3::new(0.0, 0.0, -2.0),
    };
    let cfg = WindConfig {
        gust: Some(gust),
        ..WindConfig::steady(10.0, std::f64::consts::FRAC_PI_2)
    };
    let w = Wind::new(cfg.clone(), 1).unwrap();
    // From the left: the air moves in −y; at 20 ft (z = 6.096 − 10) the speed is W20.
    let v = w.velocity_at(0.0, &Vector3::new(0.0, 0.0, 6.096 - 10.0));
    assert!((v - Vector3::new(0.0, -10.0, 0.0)).norm() < 1e-9);
    // Shear: faster higher up, by (h/20 ft)^0.12.
    let hi = w.velocity_at(0.0, &Vector3::new(0.0, 0.0, 50.0)).norm();
    assert!((hi - 10.0 * (60.0f64 / 6.096).powf(0.12)).abs() < 1e-9);
    // Gust: a downdraft of A at the peak, 0 outside [t0, t0 + 2 t_r], integral A t_r.
    let at = |t: f64| w.velocity_at(t, &Vector3::new(0.0, 0.0, 6.096 - 10.0)).z;
    assert_eq!(at(9.999), 0.0);
    assert_eq!(at(13.001), 0.0);
    assert!((at(11.5) + 4.0).abs() < 1e-12);
    assert!(
        (at(10.7) - at(12.3)).abs() < 1e-12,
        "symmetric about the peak"
    );
    let n = 30_000;
    let integral: f64 = (0..n)
        .map(|i| at(10.0 + (i as f64 + 0.5) * 3.0 / n as f64))
        .sum::<f64>()
        * 3.0
        / n as f64;
    assert!((integral + 4.0 * 1.5).abs() < 1e-6);
}

/// The turbulence has a time grid of its own (`TURBULENCE_GRID_S`): the
/// realisation does not depend on the caller's steps. Advanced in 5 ms
/// steps or in 80 ms steps (at the same airspeed and height), the values at
/// common instants agree to round-off, and the mean over a long step equals
/// the mean of the short steps' means in it (the piecewise-linear process);
/// that mean is the process's integral (checked by a fine quadrature).
#[test]
fn the_realisation_does_not_depend_on_the_callers_steps() {
    let (mut a, mut b) = (wind(5), wind(5));
    let mut t = 0.0;
    let mut worst = 0.0f64;
    let mut worst_mean = 0.0f64;
    for k in 1..=200 {
        let t1 = k as f64 * 0.08;
        b.advance_to(t1, V, Z).unwrap();
        let mut sum = Vector3::zeros();
        for j in 1..=16 {
            let tj = t1 - 0.08 + j as f64 * 0.005;
            a.advance_to(tj, V, Z).unwrap();
            sum += a.turbulence_mean(tj - 0.005, tj) * 0.005;
        }
        worst = worst.max((a.turbulence_at(t1) - b.turbulence_at(t1)).norm());
        worst = worst.max((a.turbulence() - b.turbulence()).norm());
        let mb = b.turbulence_mean(t, t1);
        worst_mean = worst_mean.max((sum / 0.08 - mb).norm());
        // the mean is the integral of the interpolated process
        let n = 4000;
        let q: Vector3<f64> = (0..n)
            .map(|i| b.turbulence_at(t + (i as f64 + 0.5) * 0.08 / n as f64))
            .sum::<Vector3<f64>>()
            / n as f64;
        assert!((q - mb).norm() < 1e-7, "quadrature {q:?} vs mean {mb:?}");
        t = t1;
    }
    assert!(worst < 1e-12, "values differ by {worst}");
    assert!(worst_mean < 1e-12, "means differ by {worst_mean}");
    // at the grid points the samples themselves, between them linear
    let w = wind(9);
    let mut w2 = w.clone();
    w2.advance_to(0.04, V, Z).unwrap();
    let (s0, s1, s2) = (
        w2.turbulence_at(0.0),
        w2.turbulence_at(0.02),
        w2.turbulence_at(0.04),
    );
    assert_eq!(s0, *w.turbulence());
    assert!((w2.turbulence_at(0.03) - (s1 + s2) * 0.5).norm() < 1e-14);
    assert!((w2.turbulence_mean(0.0, 0.04) - (s0 + s1 * 2.0 + s2) * 0.25).norm() < 1e-14);
    // a step back in time is refused by name
    assert_eq!(w2.advance_to(0.03, V, Z).unwrap_err().field, "t");
    assert_eq!(w2.advance_to(f64::NAN, V, Z).unwrap_err().field, "t");
}

/// Means over spans beyond the kept samples end (held values, no loop over
/// the span): an hour-long or infinite span is answered, not a hang.
#[test]
fn long_and_infinite_spans_are_answered() {
    let mut w = wind(3);
    w.advance_to(10.0, V, Z).unwrap();
    let m = w.turbulence_mean(0.0, 3.6e3);
    assert!(m.iter().all(|v| v.is_finite()));
    assert!((m - *w.turbulence()).norm() < 1e-2 * (1.0 + w.turbulence().norm()));
    let _ = w.turbulence_mean(0.0, f64::INFINITY);
    let _ = w.turbulence_mean(f64::NAN, 1.0);
}

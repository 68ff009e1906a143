//! RAO tables (CSV round trip, interpolation, errors) and deck/rail kinematics.

use std::f64::consts::PI;
use wave_motion::*;

fn sample_set() -> RaoSet {
    let p = PlatformPreset::SemiSub.parametric();
    let omegas: Vec<f64> = (1..=40).map(|k| 0.05 * k as f64).collect();
    let headings = vec![-PI / 2.0, 0.0, PI / 4.0, PI / 2.0, PI];
    let mut set = RaoSet::new();
    for dof in [Dof::Heave, Dof::Roll, Dof::Pitch] {
        let mut vals = Vec::new();
        for &h in &headings {
            for &w in &omegas {
                vals.push(p.eval(dof, w, h));
            }
        }
        set.insert(
            dof,
            RaoTable::new(omegas.clone(), headings.clone(), vals).unwrap(),
        );
    }
    set
}

#[test]
fn rao_csv_round_trip() {
    let set = sample_set();
    let text = set.to_csv_string();
    assert!(text.starts_with("dof,omega_rad_s,heading_rad,amp,phase_rad\n"));
    let back = RaoSet::from_csv_str(&text, "roundtrip.csv").unwrap();
    for dof in [Dof::Heave, Dof::Roll, Dof::Pitch] {
        let (a, b) = (set.get(dof).unwrap(), back.get(dof).unwrap());
        assert_eq!(a.omegas(), b.omegas());
        assert_eq!(a.headings(), b.headings());
        for h in 0..a.headings().len() {
            for w in 0..a.omegas().len() {
                let (x, y) = (a.node(h, w), b.node(h, w));
                assert!(
                    (x - y).abs() <= 1e-15 * x.abs().max(1e-300) + 1e-300,
                    "{dof:?} {h} {w}: {x:?} vs {y:?}"
                );
            }
        }
    }
    assert!(back.get(Dof::Surge).is_none());
    assert_eq!(back.eval(Dof::Yaw, 0.5, 0.0), Complex::ZERO);
}

#[test]
fn rao_interpolation() {
    let set = sample_set();
    let p = PlatformPreset::SemiSub.parametric();
    // at nodes: exact; between: close to the analytic model
    let t = set.get(Dof::Pitch).unwrap();
    assert_eq!(t.eval(0.5, 0.0), p.eval(Dof::Pitch, 0.5, 0.0));
    let mid = t.eval(0.525, 0.0);
    let exact = p.eval(Dof::Pitch, 0.525, 0.0);
    assert!((mid - exact).abs() < 0.02 * exact.abs());
    // heading periodicity: π and −π are the same heading; between π and −π/2 (+2π) wraps
    assert!((t.eval(0.5, -PI) - t.eval(0.5, PI)).abs() < 1e-12);
    let wrap = t.eval(0.5, 1.25 * PI); // between π and 3π/2 ≡ −π/2
    let lin = t.eval(0.5, PI) + (t.eval(0.5, -PI / 2.0) - t.eval(0.5, PI)).scale(0.5);
    assert!((wrap - lin).abs() < 1e-12);
    // ω held below the table, zero above its highest ω (documented)
    assert_eq!(t.eval(0.01, 0.0), t.eval(0.05, 0.0));
    assert_eq!(t.omega_max(), 2.0);
    assert_eq!(set.omega_max(), Some(2.0));
    assert_ne!(t.eval(2.0, 0.0), Complex::ZERO);
    assert_eq!(t.eval(2.0 + 1e-9, 0.0), Complex::ZERO);
    assert_eq!(t.eval(10.0, 0.3), Complex::ZERO);
    // single-heading table ignores heading
    let one = RaoTable::new(vec![0.5, 1.0], vec![0.0], vec![Complex::ONE, Complex::I]).unwrap();
    assert_eq!(one.eval(0.75, 2.0), Complex::new(0.5, 0.5));
    assert_eq!(one.eval(1.5, 2.0), Complex::ZERO);
}

/// CSV of the semisub parametric model for `dofs` at `headings`.
fn parametric_csv(headings: &[f64], dofs: &[Dof]) -> String {
    let p = PlatformPreset::SemiSub.parametric();
    let mut s = String::from("dof,omega_rad_s,heading_rad,amp,phase_rad\n");
    for &dof in dofs {
        for &h in headings {
            for k in 1..=30 {
                let w = 0.05 * k as f64;
                let v = p.eval(dof, w, h);
                s.push_str(&format!("{},{w},{h},{},{}\n", dof.name(), v.abs(), v.arg()));
            }
        }
    }
    s
}

#[test]
fn half_circle_rao_rejected_unless_mirrored() {
    let half: Vec<f64> = (0..=4).map(|k| k as f64 * PI / 4.0).collect(); // 0 … π
    let dofs = [Dof::Surge, Dof::Sway, Dof::Heave, Dof::Roll, Dof::Pitch];
    let text = parametric_csv(&half, &dofs);
    // 0 … π only: the wrap gap π > 1.5 × π/4 → clear error naming the gap
    let e = RaoSet::from_csv_str(&text, "half.csv")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("half.csv")
            && e.contains("headings cover only 0 … 3.14159")
            && e.contains("mirror"),
        "{e}"
    );
    // mirrored (port–starboard symmetric body): β → −β, sway/roll/yaw sign-flipped
    let m = RaoSet::from_csv_str_mirrored(&text, "half.csv").unwrap();
    let p = PlatformPreset::SemiSub.parametric();
    assert_eq!(m.get(Dof::Roll).unwrap().headings().len(), 8);
    for &dof in &dofs {
        for b in [-PI / 4.0, -PI / 2.0, -3.0 * PI / 4.0, 5.0 * PI / 4.0, -0.3] {
            for w in [0.3, 0.55, 1.0] {
                let (got, want) = (m.eval(dof, w, b), p.eval(dof, w, b));
                // at nodes exact; between headings linear interpolation error
                let tol = if (b / (PI / 4.0)).fract().abs() < 1e-12 {
                    1e-12
                } else {
                    0.1
                };
                assert!(
                    (got - want).abs() <= tol * want.abs().max(1e-9),
                    "{dof:?} w {w} b {b}: {got:?} vs {want:?}"
                );
            }
        }
    }
    // roll and sway at −β are minus those at +β (a linear wrap over π … 2π would
    // have given roll ≈ 0 at −π/2)
    for dof in [Dof::Roll, Dof::Sway] {
        let (a, b) = (m.eval(dof, 0.5, -PI / 2.0), m.eval(dof, 0.5, PI / 2.0));
        assert!(
            a.abs() > 1e-6 && (a + b).abs() < 1e-15,
            "{dof:?} {a:?} {b:?}"
        );
    }
    // file path variant
    let path = std::env::temp_dir().join(format!("wm_half_{}.csv", std::process::id()));
    std::fs::write(&path, &text).unwrap();
    assert!(RaoSet::from_csv_path(&path).is_err());
    assert_eq!(RaoSet::from_csv_path_mirrored(&path).unwrap(), m);
    std::fs::remove_file(&path).ok();
    // full circle listing both 0 and 2π: accepted when the rows agree …
    let full: Vec<f64> = (0..=8).map(|k| k as f64 * PI / 4.0).collect();
    let f = RaoSet::from_csv_str(&parametric_csv(&full, &[Dof::Roll]), "full.csv").unwrap();
    assert_eq!(f.get(Dof::Roll).unwrap().headings().len(), 8);
    assert!((f.eval(Dof::Roll, 0.5, -PI / 2.0) - p.eval(Dof::Roll, 0.5, -PI / 2.0)).abs() < 1e-12);
    // … rejected when they differ
    let mut bad = parametric_csv(&full, &[Dof::Heave]);
    bad = bad.replacen(
        &format!("heave,0.05,{},", 2.0 * PI),
        &format!("heave,0.05,{},0.5,0\nx,", 2.0 * PI),
        1,
    );
    let bad: String = bad
        .lines()
        .filter(|l| !l.starts_with("x,"))
        .map(|l| format!("{l}\n"))
        .collect();
    let e = RaoSet::from_csv_str(&bad, "full.csv")
        .unwrap_err()
        .to_string();
    assert!(e.contains("same heading"), "{e}");
    // gaps up to 1.5 × the interior spacing are fine (−π/2 … π in steps ≤ π/2)
    assert!(RaoSet::from_csv_str(&sample_set().to_csv_string(), "ok.csv").is_ok());
}

#[test]
fn rao_csv_errors_are_specific() {
    let cases = [
        ("omega_rad_s,heading_rad,amp,phase_rad\n0.5,0,1,0\n", "missing column `dof`"),
        ("dof,omega_rad_s,heading_rad,amp,phase_rad\nheav,0.5,0,1,0\n", "unknown dof `heav`"),
        ("dof,omega_rad_s,heading_rad,amp,phase_rad\nheave,x,0,1,0\n", "line 2"),
        ("dof,omega_rad_s,heading_rad,amp,phase_rad\nheave,0.5,0,-1,0\n", "amp"),
        ("dof,omega_rad_s,heading_rad,amp,phase_rad\nheave,0,0,1,0\n", "omega_rad_s"),
        (
            "dof,omega_rad_s,heading_rad,amp,phase_rad\nheave,0.5,0,1,0\nheave,1.0,0,1,0\nheave,0.5,1,1,0\n",
            "grid must be complete",
        ),
        ("dof,omega_rad_s,heading_rad,amp,phase_rad\n", "no data rows"),
    ];
    for (text, want) in cases {
        let e = RaoSet::from_csv_str(text, "bad.csv")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("bad.csv") && e.contains(want),
            "`{e}` should mention `{want}`"
        );
    }
    // a missing row is named by its (omega, heading) pair
    let e = RaoSet::from_csv_str(
        "dof,omega_rad_s,heading_rad,amp,phase_rad\nheave,0.5,0,1,0\nheave,1.0,0,1,0\nheave,0.5,1.5,1,0\n",
        "gap.csv",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("missing (omega_rad_s 1, heading_rad 1.5)"),
        "{e}"
    );
    // a duplicate row is named too
    let e = RaoSet::from_csv_str(
        "dof,omega_rad_s,heading_rad,amp,phase_rad\nheave,0.5,0,1,0\nheave,0.5,0,1,0\n",
        "dup.csv",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("duplicate row omega_rad_s 0.5, heading_rad 0"),
        "{e}"
    );
    // headings in degrees: whatever else is wrong, the error says they look like degrees
    let mut deg = String::from("dof,omega_rad_s,heading_rad,amp,phase_rad\n");
    for h in (0..=12).map(|k| 15 * k) {
        for w in [0.5, 1.0] {
            deg.push_str(&format!("heave,{w},{h},1,0\n"));
        }
    }
    for mirror in [false, true] {
        let e = if mirror {
            RaoSet::from_csv_str_mirrored(&deg, "deg.csv")
        } else {
            RaoSet::from_csv_str(&deg, "deg.csv")
        }
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("look like degrees") && e.contains("π/180"),
            "mirror {mirror}: {e}"
        );
    }
    // WAMIT mode numbers accepted
    let ok = RaoSet::from_csv_str(
        "dof,omega_rad_s,heading_rad,amp,phase_rad\n3,0.5,0,1,0\n",
        "m.csv",
    )
    .unwrap();
    assert!(ok.get(Dof::Heave).is_some());
}

#[test]
fn table_response_model_drives_platform_motion() {
    // a CSV-imported copy of the parametric model gives (nearly) the same motion
    let mut cfg =
        PlatformMotionConfig::preset(3.0, 9.0, PlatformPreset::SemiSubParametric, 4).unwrap();
    cfg.sea.mean_direction_rad = PI / 4.0;
    let para = PlatformMotion::new(cfg.clone()).unwrap();
    let set = RaoSet::from_csv_str(&sample_set().to_csv_string(), "t.csv").unwrap();
    cfg.response = ResponseModel::Table(set);
    let tab = PlatformMotion::new(cfg).unwrap();
    let (a, b) = (
        para.discrete_moments(Dof::Pitch),
        tab.discrete_moments(Dof::Pitch),
    );
    assert!((a.m0 / b.m0 - 1.0).abs() < 0.02, "{} vs {}", a.m0, b.m0);
}

#[test]
fn parametric_mode_limits_and_signs() {
    let p = PlatformPreset::SemiSub.parametric();
    // long waves: heave → 1, pitch → i k cos β (bow down as the crest passes the bow... see docs)
    let w = 0.005;
    let k = w * w / G;
    assert!((p.eval(Dof::Heave, w, 0.0) - Complex::ONE).abs() < 1e-2);
    let pitch = p.eval(Dof::Pitch, w, 0.0);
    assert!((pitch - Complex::new(0.0, k)).abs() < 1e-2 * k);
    let roll = p.eval(Dof::Roll, w, PI / 2.0);
    assert!((roll - Complex::new(0.0, -k)).abs() < 1e-2 * k);
    assert!(p.eval(Dof::Roll, 0.5, 0.0).abs() < 1e-15);
    // surge/sway: horizontal particle displacement −i cos β / −i sin β times the
    // compliant-mooring factor −r²/(1 − r² + 2iζr) and e^{−kd}
    let w = 1.0;
    let k = w * w / G;
    let r = w * 107.0 / (2.0 * PI);
    let mooring = Complex::new(-r * r, 0.0) / Complex::new(1.0 - r * r, 2.0 * 0.10 * r);
    let expect = Complex::new(0.0, -1.0) * mooring.scale((-k * 13.0).exp());
    assert!((p.eval(Dof::Surge, w, 0.0) - expect).abs() < 1e-12);
    // well above the surge natural frequency: ≈ −i e^{−kd} (free floating)
    assert!((p.eval(Dof::Surge, w, 0.0) - Complex::new(0.0, -(-k * 13.0).exp())).abs() < 0.01);
    let b = 0.7;
    let (sway, surge) = (p.eval(Dof::Sway, w, b), p.eval(Dof::Surge, w, b));
    assert!((sway - expect.scale(b.sin())).abs() < 1e-12);
    assert!((surge - expect.scale(b.cos())).abs() < 1e-12);
    // below it the mooring holds the hull: |H| ∝ r² → 0
    let wl = 0.2 * 2.0 * PI / 107.0;
    assert!(p.eval(Dof::Surge, wl, 0.0).abs() < 0.05);
    assert_eq!(p.eval(Dof::Yaw, w, 0.5), Complex::ZERO);
    // resonance: |H| peaks near the natural frequency
    let wn = 2.0 * PI / 17.3;
    assert!(p.eval(Dof::Heave, wn, 0.0).abs() > p.eval(Dof::Heave, 0.8 * wn, 0.0).abs());
    // phase lag of 90° at resonance (relative to the excitation)
    let h = p.eval(Dof::Heave, wn, 0.0);
    assert!((h.arg() + PI / 2.0).abs() < 1e-9);
    // bad parameters name the field
    let bad = ParametricMode {
        natural_period_s: 10.0,
        damping_ratio: 0.0,
        static_gain: 1.0,
        rolloff_depth_m: 1.0,
        length_m: 0.0,
        beam_m: 0.0,
    };
    match bad.validate().unwrap_err() {
        WaveError::InvalidParameter { field, .. } => assert_eq!(field, "damping_ratio"),
        e => panic!("{e:?}"),
    }
    // Issue 13 leftovers (fix, item 5): ζ → 0 made the resonant response
    // unbounded (1/(2ζ)); below DAMPING_RATIO_MIN it is refused, at it the
    // response at resonance is G/(2ζ) = 50 G
    let z_min = wave_motion::rao::DAMPING_RATIO_MIN;
    for z in [1e-300, 0.5 * z_min, z_min * (1.0 - 1e-12)] {
        let m = ParametricMode {
            damping_ratio: z,
            ..bad
        };
        match m.validate().unwrap_err() {
            WaveError::InvalidParameter { field, .. } => assert_eq!(field, "damping_ratio"),
            e => panic!("{e:?}"),
        }
    }
    let light = ParametricMode {
        damping_ratio: z_min,
        rolloff_depth_m: 0.0,
        ..bad
    };
    light.validate().unwrap();
    let peak = light.eval(Dof::Heave, 2.0 * PI / 10.0, 0.0).abs();
    assert!((peak - 1.0 / (2.0 * z_min)).abs() < 1e-9, "{peak}");
    assert_eq!(
        "semisub".parse::<PlatformPreset>().unwrap(),
        PlatformPreset::SemiSub
    );
    assert!("tanker"
        .parse::<PlatformPreset>()
        .unwrap_err()
        .contains("barge, semisub, spar"));
}

#[test]
fn long_wave_deck_point_follows_surface() {
    // In very long waves a parametric platform follows the surface: a deck point
    // at x moves like η(x) ≈ η(0) + x ∂η/∂x.
    let w: f64 = 0.05;
    let k = w * w / G;
    // lightly damped, stiff platform (no phase lag at ω ≪ ωn; the lightest
    // damping accepted, so a 1 s natural period keeps the lag 2ζω/ωn small)
    let mode = ParametricMode {
        natural_period_s: 1.0,
        damping_ratio: wave_motion::rao::DAMPING_RATIO_MIN,
        static_gain: 1.0,
        rolloff_depth_m: 0.0,
        length_m: 0.0,
        beam_m: 0.0,
    };
    let p = ParametricPlatform {
        surge: None,
        sway: None,
        heave: Some(mode),
        roll: Some(mode),
        pitch: Some(mode),
    };
    let m = RigidMotion {
        disp: [
            0.0,
            0.0,
            p.eval(Dof::Heave, w, 0.0).re,
            0.0,
            p.eval(Dof::Pitch, w, 0.0).re,
            0.0,
        ],
        ..Default::default()
    };
    // t = 0, unit amplitude: η(x) = cos(−kx) ≈ 1, and quarter period later sin term
    let rail = RailConfig {
        x_m: 200.0,
        ..Default::default()
    };
    let r = rail_kinematics(&rail, &m);
    assert!((r.displacement_m[2] - (k * 200.0).cos()).abs() < 0.01);
    let q = RigidMotion {
        disp: [
            0.0,
            0.0,
            -p.eval(Dof::Heave, w, 0.0).im,
            0.0,
            -p.eval(Dof::Pitch, w, 0.0).im,
            0.0,
        ],
        ..Default::default()
    };
    // at ωt = π/2: η(x) = cos(π/2 − kx) = sin(kx)
    let r = rail_kinematics(&rail, &q);
    assert!(
        (r.displacement_m[2] - (k * 200.0).sin()).abs() < 0.01 * (k * 200.0).sin(),
        "{}",
        r.displacement_m[2]
    );
}

#[test]
fn rigid_body_transform_and_rail_axes() {
    let rail = RailConfig {
        x_m: 10.0,
        y_m: 2.0,
        z_m: 5.0,
        axis_heading_rad: 0.0,
    };
    // pure pitch 0.01 rad: point moves down at +x, forward at +z
    let mut m = RigidMotion::default();
    m.disp[Dof::Pitch.index()] = 0.01;
    m.acc[Dof::Pitch.index()] = 0.1;
    let r = rail_kinematics(&rail, &m);
    assert!((r.displacement_m[2] + 0.1).abs() < 1e-15);
    assert!((r.displacement_m[0] - 0.05).abs() < 1e-15);
    assert_eq!(r.pitch_rad, 0.01);
    assert!((r.accel_along - 0.5).abs() < 1e-15); // 0.1 rad/s² × z 5 m
    assert!((r.accel_normal + 1.0).abs() < 1e-15); // −0.1 × x 10 m
                                                   // pure roll: rail along x sees it as rail roll; rail across (ψ = 90°) as pitch −roll
    let mut m = RigidMotion::default();
    m.disp[Dof::Roll.index()] = 0.02;
    m.acc[Dof::Heave.index()] = 0.3;
    let r = rail_kinematics(&rail, &m);
    assert!((r.displacement_m[2] - 0.04).abs() < 1e-15);
    assert_eq!(r.roll_rad, 0.02);
    assert!(r.pitch_rad.abs() < 1e-18);
    assert!((r.accel_normal - 0.3).abs() < 1e-15);
    let across = RailConfig {
        axis_heading_rad: PI / 2.0,
        ..rail
    };
    let r = rail_kinematics(&across, &m);
    assert!((r.pitch_rad + 0.02).abs() < 1e-15);
    // gravity helpers: at rest the accelerometer reads +g normal
    let rest = rail_kinematics(&rail, &RigidMotion::default());
    let f = rest.specific_force(G);
    assert!(f[0].abs() < 1e-15 && f[1].abs() < 1e-15 && (f[2] - G).abs() < 1e-12);
    // positive rail pitch (along end down): gravity pulls along +x_r
    let mut m = RigidMotion::default();
    m.disp[Dof::Pitch.index()] = 0.05;
    let g = rail_kinematics(&rail, &m).gravity_in_rail_axes(G);
    assert!((g[0] - G * 0.05f64.sin()).abs() < 1e-12);
}

#[test]
fn rail_velocity_and_acceleration_are_time_derivatives() {
    let mut cfg = PlatformMotionConfig::preset(3.0, 7.0, PlatformPreset::Barge, 9).unwrap();
    cfg.sea.mean_direction_rad = 0.8;
    cfg.rail = RailConfig {
        x_m: 12.0,
        y_m: 3.0,
        z_m: 6.0,
        axis_heading_rad: 0.4,
    };
    let m = PlatformMotion::new(cfg).unwrap();
    let h = 1e-4;
    for &t in &[3.0, 100.0, 1234.5] {
        let (a, b, c) = (m.sample(t - h), m.sample(t), m.sample(t + h));
        for i in 0..3 {
            let v = (c.rail.displacement_m[i] - a.rail.displacement_m[i]) / (2.0 * h);
            assert!((v - b.rail.velocity_m_s[i]).abs() < 1e-6, "v{i} at {t}");
            let acc = (c.rail.velocity_m_s[i] - a.rail.velocity_m_s[i]) / (2.0 * h);
            assert!(
                (acc - b.rail.acceleration_m_s2[i]).abs() < 1e-6,
                "a{i} at {t}"
            );
        }
        let pr = (c.rail.pitch_rad - a.rail.pitch_rad) / (2.0 * h);
        assert!((pr - b.rail.pitch_rate_rad_s).abs() < 1e-8);
    }
}

#[test]
fn box_wave_averaging_factor_limits_and_zeros() {
    // → 1 in long waves (kL → 0), continuous across the small-u branch
    for u in [0.0, 1e-6, 1e-3, 9.9e-3, 1.01e-2, 1e-4, 1.01e-4] {
        assert!((box_heave_factor(u) - 1.0).abs() < 1e-4, "S({u})");
        assert!((box_slope_factor(u) - 1.0).abs() < 2e-5, "P({u})");
    }
    let (s, p) = (box_heave_factor(0.3), box_slope_factor(0.3));
    assert!((s - 0.3f64.sin() / 0.3).abs() < 1e-15);
    assert!((p - 3.0 * (0.3f64.sin() - 0.3 * 0.3f64.cos()) / 0.027).abs() < 1e-14);
    // even in u (β and β + π give the same amplitude)
    assert_eq!(box_heave_factor(-0.7), box_heave_factor(0.7));
    assert_eq!(box_slope_factor(-0.7), box_slope_factor(0.7));
    // first zero of sin u / u at u = π (kL = 2π, L = λ), sign change across it
    assert!(box_heave_factor(PI).abs() < 1e-15);
    assert!(box_heave_factor(PI - 0.01) > 0.0 && box_heave_factor(PI + 0.01) < 0.0);
    assert!(box_heave_factor(2.0 * PI).abs() < 1e-15);
    // first zero of 3(sin u − u cos u)/u³ at tan u = u, u = 4.493409457909064
    let u1 = 4.493_409_457_909_064;
    assert!(box_slope_factor(u1).abs() < 1e-14);
    assert!(box_slope_factor(u1 - 0.01) > 0.0 && box_slope_factor(u1 + 0.01) < 0.0);
    // no zero before it
    assert!((1..449).all(|i| box_slope_factor(i as f64 * 0.01) > 0.0));

    // applied per heading with the projected length: a 40 m × 40 m box
    let mode = ParametricMode {
        natural_period_s: 6.0,
        damping_ratio: 0.2,
        static_gain: 1.0,
        rolloff_depth_m: 0.0,
        length_m: 40.0,
        beam_m: 40.0,
    };
    let point = ParametricMode {
        length_m: 0.0,
        beam_m: 0.0,
        ..mode
    };
    // head seas, λ = L: heave cancels; pitch cancels at kL = 8.987
    let w_heave = (2.0 * PI / 40.0 * G).sqrt();
    assert!(mode.eval(Dof::Heave, w_heave, 0.0).abs() < 1e-12);
    let w_pitch = (2.0 * u1 / 40.0 * G).sqrt();
    assert!(mode.eval(Dof::Pitch, w_pitch, 0.0).abs() < 1e-12);
    assert!(point.eval(Dof::Pitch, w_pitch, 0.0).abs() > 1e-3);
    // beam seas: pitch excitation is zero anyway, roll sees the beam
    assert!(mode.eval(Dof::Roll, w_pitch, PI / 2.0).abs() < 1e-12);
    // oblique: factor = P(kL cos β / 2) S(kB sin β / 2) times the point-body RAO
    let (w, b): (f64, f64) = (0.9, 0.6);
    let k = w * w / G;
    let f = box_slope_factor(20.0 * k * b.cos()) * box_heave_factor(20.0 * k * b.sin());
    let (h, h0) = (mode.eval(Dof::Pitch, w, b), point.eval(Dof::Pitch, w, b));
    assert!((h - h0.scale(f)).abs() < 1e-14);
    // long waves: box ≈ point body
    let (h, h0) = (
        mode.eval(Dof::Heave, 0.1, b),
        point.eval(Dof::Heave, 0.1, b),
    );
    assert!((h - h0).abs() < 1e-3 * h0.abs());
    // invalid length names the field
    let bad = ParametricMode {
        length_m: -1.0,
        ..mode
    };
    match bad.validate().unwrap_err() {
        WaveError::InvalidParameter { field, .. } => assert_eq!(field, "length_m"),
        e => panic!("{e:?}"),
    }
}

#[test]
fn barge_pitch_sanity_bound() {
    // Sanity bound only (not a validated value): with the 40 m box averaging
    // and ζ 0.25 the barge's significant pitch amplitude 2√m0 in Hs 2.5 m,
    // Tp 8 s head seas stays within a few degrees. The bound is loose on
    // purpose; it catches a regression to resonant pitch, not a modelling error.
    let cfg = PlatformMotionConfig::preset(2.5, 8.0, PlatformPreset::Barge, 11).unwrap();
    let m = response_moments(&cfg.sea, &cfg.response, 0.0, Dof::Pitch, (0.05, 4.0));
    let sig_deg = 2.0 * m.m0.sqrt() * 180.0 / PI;
    println!("barge significant pitch amplitude {sig_deg:.2} deg");
    assert!(sig_deg > 0.5 && sig_deg < 6.0, "{sig_deg}");
}

/// Review 5, F2: a parametric mode's natural period of 1e300 s gave a NaN
/// response (inf/inf) and a heading of ±1e300 rad lost the angle in the
/// portable sin/cos (the carriage then failed with "step size underflow"):
/// both are refused by name now, on the constructor path a replay uses.
#[test]
fn huge_periods_and_headings_are_refused_by_name() {
    use wave_motion::{PlatformMotion, PlatformMotionConfig, PlatformPreset, ResponseModel};
    let base = PlatformMotionConfig::preset(2.0, 8.0, PlatformPreset::BargeParametric, 5).unwrap();
    let refused = |c: PlatformMotionConfig, field: &str| {
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
        let e = PlatformMotion::new(c).unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
    };
    let mut c = base.clone();
    let ResponseModel::Parametric(p) = &mut c.response else {
        panic!("parametric preset")
    };
    p.heave.as_mut().unwrap().natural_period_s = 1e300;
    refused(c, "natural_period_s");
    for h in [1e300, -1e300, 7.0] {
        let mut c = base.clone();
        c.rail.axis_heading_rad = h;
        refused(c, "rail_axis_heading_rad");
        let mut c = base.clone();
        c.platform_heading_rad = h;
        refused(c, "platform_heading_rad");
    }
    // one turn either way is fine, and so is the preset's own 60 s surge
    let mut c = base.clone();
    c.rail.axis_heading_rad = -std::f64::consts::TAU;
    c.platform_heading_rad = std::f64::consts::TAU;
    c.sea.mean_direction_rad = std::f64::consts::TAU;
    PlatformMotion::new(c).unwrap();
}

/// Harden (issue 13 leftovers): the sea's mean direction is bounded to the
/// range where the portable sin/cos keeps its accuracy (±1e6 rad,
/// `fmath::SIN_COS_MAX_ARG`; it was only checked finite, so 1e300 rad lost
/// the angle; review 6 F1: not ±2π, which refused records older binaries
/// wrote with `--wave-heading 720`, 4π), and a parametric mode's static gain to [0, 10]
/// (1e300 moved the deck by 1e300 m: a meaningless failed landing). Both are
/// refused by name, with the value in exponent form.
#[test]
fn sea_direction_and_static_gain_are_bounded() {
    use wave_motion::{PlatformMotion, PlatformMotionConfig, PlatformPreset, ResponseModel};
    let base = PlatformMotionConfig::preset(2.0, 8.0, PlatformPreset::BargeParametric, 5).unwrap();
    let refused = |c: PlatformMotionConfig, what: &str| {
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains(what), "{e}");
        let e = PlatformMotion::new(c).unwrap_err().to_string();
        assert!(e.contains(what), "{e}");
    };
    assert_eq!(wave_motion::fmath::SIN_COS_MAX_ARG, 1e6);
    for (d, shown) in [
        (1e300, "1e300"),
        (-1e300, "-1e300"),
        (1e6 + 0.5, "1000000.5"),
        (f64::INFINITY, "inf"),
    ] {
        let mut c = base.clone();
        c.sea.mean_direction_rad = d;
        refused(
            c,
            &format!("mean_direction_rad = {shown}: allowed -1e6 <= mean_direction_rad <= 1e6"),
        );
    }
    // what older binaries wrote for --wave-heading 720 / -1080 is accepted: the
    // angle is used as given (not reduced), within ulps of the reduced one
    let motion = |d: f64| {
        let mut c = base.clone();
        c.sea.mean_direction_rad = d;
        let s = PlatformMotion::new(c).unwrap().sample(7.3);
        (s.motion.disp[2], s.motion.disp[4])
    };
    let (h0, p0) = motion(0.7);
    for d in [
        0.7 + 2.0 * std::f64::consts::TAU,
        0.7 - 3.0 * std::f64::consts::TAU,
    ] {
        let (h, p) = motion(d);
        assert!(
            (h - h0).abs() < 1e-9 && (p - p0).abs() < 1e-9,
            "{d}: {h} {p} vs {h0} {p0}"
        );
    }
    for d in [-1e6, 1e6] {
        let mut c = base.clone();
        c.sea.mean_direction_rad = d;
        PlatformMotion::new(c).unwrap();
    }
    for (g, shown) in [(1e300, "1e300"), (10.5, "10.5"), (-1e-300, "-1e-300")] {
        for dof in 0..3 {
            let mut c = base.clone();
            let ResponseModel::Parametric(p) = &mut c.response else {
                panic!("parametric preset")
            };
            let m = [&mut p.heave, &mut p.pitch, &mut p.surge][dof]
                .as_mut()
                .unwrap();
            m.static_gain = g;
            refused(
                c,
                &format!("static_gain = {shown}: allowed 0 <= static_gain <= 10"),
            );
        }
    }
    let mut c = base.clone();
    let ResponseModel::Parametric(p) = &mut c.response else {
        panic!("parametric preset")
    };
    p.heave.as_mut().unwrap().static_gain = wave_motion::rao::STATIC_GAIN_MAX;
    c.sea.mean_direction_rad = -std::f64::consts::TAU;
    PlatformMotion::new(c).unwrap();
}

/// `RaoSet::eval_points` (the grid search from the previous point's cell,
/// the heading bracket reused for an equal β) is `RaoSet::eval` bit for bit:
/// ascending frequencies as a synthesis gives them, descending, jumps,
/// the grid's nodes and ends, outside it, NaN, one β and changing β.
#[test]
fn eval_points_is_eval_bit_for_bit() {
    let bem = match PlatformPreset::SemiSub.response() {
        ResponseModel::Table(t) => t,
        _ => panic!("the semisub preset is a BEM table set"),
    };
    for set in [bem, sample_set()] {
        let grid = Dof::ALL
            .iter()
            .find_map(|&d| set.get(d))
            .unwrap()
            .omegas()
            .to_vec();
        let (lo, hi) = (grid[0], grid[grid.len() - 1]);
        let mut x = 0.123_456_789_f64;
        let mut next = || {
            x = (x * 9301.0 + 0.497).fract();
            x
        };
        let mut points = Vec::new();
        for k in 0..400 {
            points.push((lo * 0.5 + (hi * 1.1 - lo * 0.5) * k as f64 / 399.0, 0.3));
        }
        for k in (0..50).rev() {
            points.push((lo + (hi - lo) * k as f64 / 49.0, 0.3));
        }
        for _ in 0..200 {
            let w = lo + (hi - lo) * next();
            let b = if next() < 0.5 {
                0.3
            } else {
                7.0 * next() - 3.5
            };
            points.push((w, b));
        }
        points.extend(grid.iter().map(|&w| (w, -2.0)));
        points.extend([(f64::NAN, 0.3), (1.0, f64::NAN), (0.0, 0.3), (hi, PI)]);
        let got = set.eval_points(&points);
        for dof in Dof::ALL {
            for (k, &(w, b)) in points.iter().enumerate() {
                let (e, g) = (set.eval(dof, w, b), got[dof.index()][k]);
                assert!(
                    e.re.to_bits() == g.re.to_bits() && e.im.to_bits() == g.im.to_bits(),
                    "{dof:?} at ({w}, {b}): {e:?} vs {g:?}"
                );
            }
        }
    }
}

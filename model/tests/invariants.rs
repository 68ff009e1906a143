//! Physics invariants: work–energy balance, convergence, hysteresis branch,
//! event location, limits, parameter validation.

use elektrail_model::cord::Branch;
use elektrail_model::forces::{Environment, Group};
use elektrail_model::segment::{self, Drive, Event, SegmentSpec};
use elektrail_model::{simulate_phase, EomForm, ModelError, PaperPhase, Parameters, Tolerances};

/// The carriage alone under 4 kN of motor force until 25 m/s.
fn motor_only_to_25() -> SegmentSpec {
    SegmentSpec {
        group: Group::C,
        side: None,
        drive: Drive::Constant {
            f_motor: 4000.0,
            thrust: 0.0,
        },
        l_acc: 9.0,
        x_br_i: 0.0,
        v_target: 25.0,
        x_stop: f64::INFINITY,
        branch_hold: Branch::Rebound,
        events: [true, false, false, false, false],
    }
}

/// Integrate `spec` from rest at x = 0 for up to 100 s, unrecorded.
fn from_rest(spec: SegmentSpec, p: &Parameters, env: &Environment) -> segment::SegmentRun {
    segment::run(
        spec,
        p,
        env,
        0.0,
        [0.0; segment::NY],
        100.0,
        Tolerances::default(),
        false,
    )
    .unwrap()
}

#[test]
fn work_energy_balance_closes_in_every_phase_and_form() {
    for form in [EomForm::Consistent, EomForm::AsPrinted] {
        let p = Parameters {
            eom_form: form,
            ..Parameters::default()
        };
        for ph in PaperPhase::ALL {
            let r = simulate_phase(&p, ph, Tolerances::default()).unwrap();
            assert!(
                r.work.relative_residual < 1e-6,
                "{form:?} {ph:?}: residual {}",
                r.work.relative_residual
            );
            // The cord does positive work in acceleration, negative in deceleration.
            assert_eq!(r.work.cord_j > 0.0, ph.is_acceleration(), "{ph:?}");
        }
    }
}

#[test]
fn cord_work_matches_the_polynomial_energy() {
    // Independent of the integrator's bookkeeping: over the full take-off
    // stroke (x_e 4 m -> 0) the cords can give at most n_bl n_e ∫F_er,1 dx_e;
    // cos β < 1 near the pulley takes a little less.
    let p = Parameters::default();
    let r = simulate_phase(&p, PaperPhase::TakeoffAcceleration, Tolerances::default()).unwrap();
    let e = p.bls_acc.n_cords()
        * p.bls_acc
            .cord()
            .energy(4.0, elektrail_model::cord::Branch::Rebound);
    assert!((e - 46.0 * 4936.08).abs() < 1.0, "{e}");
    let ratio = r.work.cord_j / e;
    assert!(ratio < 1.0 && ratio > 0.99, "W_cord / E = {ratio}");
}

#[test]
fn results_converge_as_tolerance_tightens() {
    let p = Parameters::default();
    for ph in PaperPhase::ALL {
        let run = |tol: f64| {
            let t = Tolerances {
                rtol: tol,
                atol: tol,
                h_max: 1.0, // step size set by the error control, not by the sampling cap
                ..Tolerances::default()
            };
            simulate_phase(&p, ph, t).unwrap()
        };
        let (a, b, c) = (run(1e-6), run(1e-9), run(1e-12));
        let e1 = (a.distance_m - c.distance_m).abs() + (a.duration_s - c.duration_s).abs();
        let e2 = (b.distance_m - c.distance_m).abs() + (b.duration_s - c.duration_s).abs();
        assert!(
            e2 <= e1 + 1e-12,
            "{ph:?}: error must not grow as tolerance tightens ({e1} -> {e2})"
        );
        assert!(e2 < 1e-7, "{ph:?}: 1e-9 vs 1e-12 differ by {e2}");
        assert!(
            e1 > 0.0,
            "{ph:?}: the loose tolerance must actually differ (else the test shows nothing)"
        );
    }
}

#[test]
fn event_times_located_to_1e_9_s() {
    let p = Parameters::default();
    for ph in PaperPhase::ALL {
        let t = |tol: f64| {
            let tt = Tolerances {
                rtol: tol,
                atol: tol,
                h_max: 1.0, // step size set by the error control, not by the sampling cap
                ..Tolerances::default()
            };
            simulate_phase(&p, ph, tt).unwrap().events
        };
        let (a, b) = (t(1e-10), t(1e-13));
        assert_eq!(a.len(), b.len());
        for (ea, eb) in a.iter().zip(&b) {
            assert_eq!(ea.event, eb.event);
            assert!(
                (ea.t - eb.t).abs() < 1e-9,
                "{ph:?} {:?}: {} vs {}",
                ea.event,
                ea.t,
                eb.t
            );
        }
    }
}

#[test]
fn event_time_matches_analytic_constant_acceleration() {
    // Motor only, no drag, no friction: v = F t / m, target reached at t* = v m / F.
    let p = Parameters {
        mu: 0.0,
        c_d_c: 0.0,
        ..Parameters::default()
    };
    let spec = motor_only_to_25();
    let r = from_rest(spec, &p, &Environment::default());
    assert_eq!(r.end, Event::TargetSpeed);
    let t_star = 25.0 * 550.0 / 4000.0;
    assert!((r.t1 - t_star).abs() < 1e-9, "{} vs {t_star}", r.t1);
    assert!((r.y1[0] - 0.5 * 4000.0 / 550.0 * t_star * t_star).abs() < 1e-8);
}

#[test]
fn hysteresis_branch_per_phase() {
    let p = Parameters::default();
    for ph in PaperPhase::ALL {
        let r = simulate_phase(&p, ph, Tolerances::default()).unwrap();
        let blls = if ph.is_acceleration() {
            &p.bls_acc
        } else {
            &p.bls_dec
        };
        let c = blls.cord();
        let branch = if ph.is_acceleration() {
            Branch::Rebound
        } else {
            Branch::Stretch
        };
        let mut checked = 0;
        for s in r
            .samples
            .iter()
            .filter(|s| !s.x_bl.is_nan() && s.x_bl > 0.01)
        {
            let expect = blls.n_cords() * c.f_e1(s.x_bl / 2.0, branch);
            assert!(
                (s.forces.f_e - expect).abs() <= 1e-9 * expect.max(1.0),
                "{ph:?} at t={}",
                s.t
            );
            checked += 1;
        }
        assert!(checked > 50, "{ph:?}: too few cord samples ({checked})");
    }
}

#[test]
fn limits_enforced_and_reported() {
    let p = Parameters::default();
    let ta = simulate_phase(&p, PaperPhase::TakeoffAcceleration, Tolerances::default()).unwrap();
    assert_eq!(ta.limit.limit_m_s2, 49.05);
    let la = simulate_phase(&p, PaperPhase::LandingAcceleration, Tolerances::default()).unwrap();
    assert_eq!(la.limit.limit_m_s2, 98.1);
    assert!(!la.limit.exceeded);
    // Twice the cords exceed the carriage's 10 g.
    let mut q = Parameters::default();
    q.bls_acc.n_e = 46;
    let la2 = simulate_phase(&q, PaperPhase::LandingAcceleration, Tolerances::default()).unwrap();
    assert!(la2.limit.exceeded, "peak {}", la2.limit.peak_abs_m_s2);
}

#[test]
fn cord_validity_bound_stops_an_overlong_deceleration() {
    let mut p = Parameters::default();
    p.bls_dec.n_e = 5; // too weak: the cords would be stretched past e_max = 1
    let e = simulate_phase(&p, PaperPhase::LandingDeceleration, Tolerances::default()).unwrap_err();
    assert!(e.to_string().contains("e_max"), "{e}");
}

#[test]
fn parameter_validation_names_field_and_range() {
    let cases: Vec<(Parameters, &str)> = vec![
        (
            Parameters {
                m_c: 0.0,
                ..Parameters::default()
            },
            "m_c",
        ),
        (
            Parameters {
                m_uav: -1.0,
                ..Parameters::default()
            },
            "m_uav",
        ),
        (
            Parameters {
                mu: f64::NAN,
                ..Parameters::default()
            },
            "mu",
        ),
        (
            Parameters {
                e_i: 1.2,
                ..Parameters::default()
            },
            "e_i",
        ),
        (
            Parameters {
                rho_air: f64::INFINITY,
                ..Parameters::default()
            },
            "rho_air",
        ),
        (
            {
                let mut p = Parameters::default();
                p.bls_acc.n_e = 0;
                p
            },
            "bls_acc.n_e",
        ),
        (
            {
                let mut p = Parameters::default();
                p.bls_dec.b0 = -5.0;
                p
            },
            "bls_dec.b0",
        ),
    ];
    for (p, field) in cases {
        let e = p.validate().unwrap_err();
        assert_eq!(e.field, field);
        assert!(e.to_string().contains("allowed"), "{e}");
        assert!(
            simulate_phase(&p, PaperPhase::LandingAcceleration, Tolerances::default()).is_err()
        );
    }
}

#[test]
fn toml_overrides_and_rejects() {
    let p = Parameters::from_toml_str("m_uav = 300.0\n[bls_dec]\nb0 = 5.5\nn_bl = 2\nn_e = 16\n")
        .unwrap();
    assert_eq!(p.m_uav, 300.0);
    assert_eq!(p.bls_dec.n_e, 16);
    assert_eq!(p.m_c, 550.0);
    let e = Parameters::from_toml_str("m_c = 0.0").unwrap_err();
    assert!(e.to_string().contains("m_c"), "{e}");
    let e = Parameters::from_toml_str("m_cc = 1.0").unwrap_err();
    assert!(e.to_string().contains("m_cc"), "{e}");
}

#[test]
fn as_printed_form_changes_only_small_terms() {
    let p = Parameters {
        eom_form: EomForm::AsPrinted,
        ..Parameters::default()
    };
    let q = Parameters::default();
    let a = simulate_phase(&p, PaperPhase::LandingDeceleration, Tolerances::default()).unwrap();
    let b = simulate_phase(&q, PaperPhase::LandingDeceleration, Tolerances::default()).unwrap();
    // Eq. 18's lift-friction sign: friction larger as printed, so a shorter stop.
    assert!(a.distance_m < b.distance_m);
    assert!((a.distance_m - b.distance_m).abs() < 0.3);
}

#[test]
fn offshore_inputs_enter_the_force_balance() {
    use elektrail_model::run::{Inputs, Operation, Run, RunConfig};
    // A rail pitched +0.05 rad (the +x end lower) and a rising deck: gravity
    // helps the carriage along, the normal force grows with the deck's heave
    // acceleration, and the work of every term still balances ΔKE.
    let p = Parameters::default();
    let env = Environment {
        pitch: 0.05,
        accel_along: 0.3,
        accel_normal: 1.0,
        headwind: 5.0,
    };
    let base = motor_only_to_25();
    let still = from_rest(base, &p, &Environment::default());
    let wavy = from_rest(base, &p, &env);
    let dke = wavy.delta_ke(&p);
    assert!((dke - wavy.work()).abs() < 1e-6 * wavy.work_scale());
    let w_grav = wavy.y1[7];
    assert!((w_grav - 550.0 * 9.81 * 0.05f64.sin() * wavy.y1[0]).abs() < 1e-6 * w_grav.abs());
    assert!(
        wavy.y1[8] < 0.0,
        "the rail frame accelerating forward opposes the carriage"
    );
    assert!(wavy.t1 != still.t1);
    // Whole runs accept the same inputs.
    let mut r = Run::new(RunConfig::new(p, Operation::Landing).unwrap()).unwrap();
    r.advance(
        5.0,
        &Inputs {
            env,
            ..Inputs::default()
        },
    )
    .unwrap();
    assert!(r.is_finished());
}

#[test]
fn user_supplied_cord_coefficients_are_used() {
    // A linear cord of 2000 N per metre of elongation for the deceleration BLLS.
    let toml = "[bls_dec]\nb0 = 5.5\nn_bl = 2\nn_e = 15\n[bls_dec.coefficients]\n\
                rebound = [0.0, 1500.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]\n\
                stretch = [0.0, 2000.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]\n";
    let p = Parameters::from_toml_str(toml).unwrap();
    let r = simulate_phase(&p, PaperPhase::LandingDeceleration, Tolerances::default()).unwrap();
    for s in r.samples.iter().filter(|s| s.x_bl > 0.0) {
        assert!((s.forces.f_e - 30.0 * 2000.0 * s.x_bl / 2.0).abs() < 1e-6 * s.forces.f_e.max(1.0));
    }
    let bad = "[bls_acc]\nb0 = 5.0\nn_bl = 2\nn_e = 23\n[bls_acc.coefficients]\nrebound = [1.0, 2.0]\nstretch = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]\n";
    assert!(
        Parameters::from_toml_str(bad).is_err(),
        "nine coefficients are required"
    );
}

#[test]
fn partial_toml_tables_keep_the_other_defaults() {
    let p = Parameters::from_toml_str("[bls_dec]\nn_e = 16\n").unwrap();
    assert_eq!((p.bls_dec.b0, p.bls_dec.n_bl, p.bls_dec.n_e), (5.5, 2, 16));
    assert_eq!(p.bls_acc, Parameters::default().bls_acc);
    let e = Parameters::from_toml_str("[bls_dec]\nn_ee = 16\n").unwrap_err();
    assert!(e.to_string().contains("n_ee"), "{e}");
}

#[test]
fn e_max_cannot_exceed_the_tables_validity() {
    let e = Parameters::from_toml_str("e_max = 3.0\ne_i = 2.5\n").unwrap_err();
    assert!(e.to_string().contains("e_max"), "{e}");
}

#[test]
fn too_weak_drive_is_an_error_not_a_hang() {
    // Motor and thrust off: after the stroke the carriage coasts to rest.
    let p = Parameters {
        f_m: 0.0,
        thrust: 0.0,
        ..Parameters::default()
    };
    let e = simulate_phase(&p, PaperPhase::TakeoffAcceleration, Tolerances::default()).unwrap_err();
    assert!(e.to_string().contains("not reached"), "{e}");
    // The same in a whole run: it ends Failed instead of chattering at v = 0.
    use elektrail_model::run::{Inputs, Operation, Run, RunConfig, RunPhase};
    let cfg = RunConfig {
        x_br_i: 1000.0,
        ..RunConfig::new(Parameters::default(), Operation::Takeoff).unwrap()
    };
    let cfg = RunConfig { params: p, ..cfg };
    let mut r = Run::new(cfg).unwrap();
    r.advance(60.0, &Inputs::default()).unwrap();
    assert_eq!(r.phase, RunPhase::Failed);
}

/// Issue 13 leftovers (fix, item 5): the masses and forces have assumed
/// ranges (m_c = 1e-300 kg ended in the integrator's "step size
/// underflow"; no upper bound at all). Outside: a named error. At each
/// bound, one value at a time (and the largest forces on the smallest
/// masses), every paper phase ends by its own events or a named model
/// outcome, never an integrator failure.
#[test]
fn masses_and_forces_have_ranges_and_their_bounds_run() {
    use elektrail_model::params::{FORCE_MAX_N, MASS_MAX_KG, MASS_MIN_KG};
    type Set = fn(&mut Parameters, f64);
    let masses: [(&str, Set); 3] = [
        ("m_uav", |p, v| p.m_uav = v),
        ("m_c", |p, v| p.m_c = v),
        ("m_bt", |p, v| p.m_bt = v),
    ];
    let forces: [(&str, Set); 3] = [
        ("f_m", |p, v| p.f_m = v),
        ("thrust", |p, v| p.thrust = v),
        ("f_br", |p, v| p.f_br = v),
    ];
    for (name, set) in masses {
        for v in [1e-300, 0.999, 1.0001e4, 1e300, f64::NAN] {
            let mut p = Parameters::default();
            set(&mut p, v);
            let e = p.validate().unwrap_err();
            assert_eq!(e.field, name);
            assert!(e.to_string().contains("[1, 1e4] kg (assumed)"), "{e}");
        }
    }
    for (name, set) in forces {
        for v in [-1e-300, 1.0001e5, 1e300] {
            let mut p = Parameters::default();
            set(&mut p, v);
            let e = p.validate().unwrap_err();
            assert_eq!(e.field, name);
            assert!(e.to_string().contains("[0, 1e5] N (assumed)"), "{e}");
        }
    }
    let phases = [
        PaperPhase::LandingAcceleration,
        PaperPhase::LandingDeceleration,
        PaperPhase::TakeoffAcceleration,
        PaperPhase::TakeoffDeceleration,
    ];
    let mut cases: Vec<(String, Parameters)> = Vec::new();
    for (name, set) in masses {
        for v in [MASS_MIN_KG, MASS_MAX_KG] {
            let mut p = Parameters::default();
            set(&mut p, v);
            cases.push((format!("{name} = {v}"), p));
        }
    }
    for (name, set) in forces {
        let mut p = Parameters::default();
        set(&mut p, FORCE_MAX_N);
        cases.push((format!("{name} = {FORCE_MAX_N}"), p.clone()));
        for (m, setm) in masses {
            let mut q = p.clone();
            setm(&mut q, MASS_MIN_KG);
            cases.push((format!("{name} = {FORCE_MAX_N}, {m} = {MASS_MIN_KG}"), q));
        }
    }
    for (what, p) in &cases {
        p.validate().unwrap();
        for ph in phases {
            match simulate_phase(p, ph, Tolerances::default()) {
                Ok(_)
                | Err(ModelError::TargetUnreachable { .. })
                | Err(ModelError::CordLimit { .. }) => {}
                Err(e) => panic!("{what}, {ph:?}: {e}"),
            }
        }
    }
}

/// The areas A_c, A_uav in [0, 1e3] m² and the acceleration limits a_max_uav,
/// a_max_carriage in (0, 1e3] m/s² (assumed; `AREA_MAX_M2`,
/// `ACCEL_LIMIT_MAX_M_S2`): beyond them a named error; at them every phase of
/// the paper's system runs (or ends by its named events), also with the
/// largest area on the smallest masses.
#[test]
fn areas_and_acceleration_limits_have_ranges_and_their_bounds_run() {
    use elektrail_model::params::{ACCEL_LIMIT_MAX_M_S2, AREA_MAX_M2, MASS_MIN_KG};
    type Set = fn(&mut Parameters, f64);
    let areas: [(&str, Set); 2] = [("a_c", |p, v| p.a_c = v), ("a_uav", |p, v| p.a_uav = v)];
    let limits: [(&str, Set); 2] = [
        ("a_max_uav", |p, v| p.a_max_uav = v),
        ("a_max_carriage", |p, v| p.a_max_carriage = v),
    ];
    for (name, set) in areas {
        for v in [-1e-300, 1.0001e3, 1e300, f64::INFINITY, f64::NAN] {
            let mut p = Parameters::default();
            set(&mut p, v);
            let e = p.validate().unwrap_err();
            assert_eq!(e.field, name);
            assert!(
                e.to_string().contains("[0, 1e3] m² (upper bound assumed)"),
                "{e}"
            );
        }
    }
    for (name, set) in limits {
        for v in [0.0, -1.0, 1.0001e3, 1e300, f64::INFINITY, f64::NAN] {
            let mut p = Parameters::default();
            set(&mut p, v);
            let e = p.validate().unwrap_err();
            assert_eq!(e.field, name);
            assert!(
                e.to_string()
                    .contains("(0, 1e3] m/s² (upper bound assumed)"),
                "{e}"
            );
        }
    }
    let phases = [
        PaperPhase::LandingAcceleration,
        PaperPhase::LandingDeceleration,
        PaperPhase::TakeoffAcceleration,
        PaperPhase::TakeoffDeceleration,
    ];
    let mut cases: Vec<(String, Parameters)> = Vec::new();
    for (name, set) in areas {
        for v in [0.0, AREA_MAX_M2] {
            let mut p = Parameters::default();
            set(&mut p, v);
            cases.push((format!("{name} = {v}"), p.clone()));
            if v > 0.0 {
                let mut q = p.clone();
                (q.m_uav, q.m_c, q.m_bt) = (MASS_MIN_KG, MASS_MIN_KG, MASS_MIN_KG);
                cases.push((format!("{name} = {v}, all masses {MASS_MIN_KG}"), q));
            }
        }
    }
    let mut p = Parameters::default();
    (p.a_c, p.a_uav) = (AREA_MAX_M2, AREA_MAX_M2);
    cases.push(("both areas at the bound".into(), p));
    for (name, set) in limits {
        for v in [f64::MIN_POSITIVE, ACCEL_LIMIT_MAX_M_S2] {
            let mut p = Parameters::default();
            set(&mut p, v);
            cases.push((format!("{name} = {v}"), p));
        }
    }
    for (what, p) in &cases {
        p.validate().unwrap();
        for ph in phases {
            match simulate_phase(p, ph, Tolerances::default()) {
                Ok(_)
                | Err(ModelError::TargetUnreachable { .. })
                | Err(ModelError::CordLimit { .. }) => {}
                Err(e) => panic!("{what}, {ph:?}: {e}"),
            }
        }
    }
}

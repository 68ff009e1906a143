//! In-process counterpart of the FMU property tests (issue 7): over the ranges
//! `Parameters::validate` accepts (edges included), both operations, the
//! automatic or a random rail, random inputs and random advance steps, every
//! call returns (Ok or a named error) within a time bound, and the state and
//! outputs after an Ok are finite. `PROPTEST_CASES` raises the case count.

use std::time::{Duration, Instant};

use elektrail_model::forces::Environment;
use elektrail_model::params::{B0_MIN, MASS_MAX_KG, MASS_MIN_KG};
use elektrail_model::{Inputs, Operation, Parameters, Run, RunConfig, Tolerances};
use proptest::prelude::*;

/// Wall-clock bound of one call [s]: the work guard bounds a segment at
/// ~2·10⁶ RK steps; generous for a loaded 2-core machine.
const CALL_BOUND: Duration = Duration::from_secs(20);

/// A value in [lo, hi]: an edge, near `typical`, or log-uniform.
fn in_range(lo: f64, hi: f64, typical: f64) -> BoxedStrategy<f64> {
    let lo_pos = lo.max(1e-300);
    prop_oneof![
        1 => Just(lo),
        1 => Just(hi),
        4 => (0.3f64..=1.7).prop_map(move |k| (typical * k).clamp(lo, hi)),
        2 => (0.0f64..=1.0).prop_map(move |u| (lo_pos.ln() + u * (hi.ln() - lo_pos.ln())).exp().clamp(lo, hi)),
    ]
    .boxed()
}

/// "> 0" ranges start at the smallest positive normal double.
const GT0: f64 = f64::MIN_POSITIVE;

fn parameters() -> impl Strategy<Value = Parameters> {
    let d = Parameters::default();
    // the masses' validated range [1, 1e4] kg (session 6; drawn from "> 0"
    // before, 3 in 4 parameter sets were rejected and the test ran out of
    // proptest's 1024 global rejects in some runs)
    let masses = (
        in_range(MASS_MIN_KG, MASS_MAX_KG, d.m_uav),
        in_range(MASS_MIN_KG, MASS_MAX_KG, d.m_c),
        in_range(MASS_MIN_KG, 1e3, d.m_bt),
    );
    let aero = (
        in_range(0.0, 10.0, d.a_c),
        in_range(0.0, 100.0, d.a_uav),
        in_range(0.0, 10.0, d.c_d_c),
        in_range(0.0, 10.0, d.c_d_uav),
        in_range(0.0, 10.0, d.c_l_uav),
        in_range(GT0, 2.0, d.rho_air),
    );
    let drive = (
        in_range(0.0, 1e5, d.f_m),
        in_range(0.0, 1e4, d.thrust),
        in_range(0.0, 1e5, d.f_br),
        in_range(0.0, 1.0, d.mu),
        in_range(GT0, 10.0, d.d),
        in_range(GT0, 30.0, d.g),
    );
    let blls = (
        in_range(B0_MIN, 100.0, 5.0),
        1u32..=4,
        1u32..=60,
        in_range(B0_MIN, 100.0, 5.5),
        1u32..=4,
        1u32..=60,
    );
    let run = (
        in_range(GT0, 1.0, 0.8),
        in_range(GT0, 1.0, 1.0),
        in_range(GT0, 200.0, d.v_sync),
        in_range(0.0, 60.0, d.t_sync),
        any::<bool>(),
    );
    (masses, aero, drive, blls, run).prop_map(|(m, a, dr, b, r)| {
        let mut p = Parameters::default();
        (p.m_uav, p.m_c, p.m_bt) = m;
        (p.a_c, p.a_uav, p.c_d_c, p.c_d_uav, p.c_l_uav, p.rho_air) = a;
        (p.f_m, p.thrust, p.f_br, p.mu, p.d, p.g) = dr;
        (p.bls_acc.b0, p.bls_acc.n_bl, p.bls_acc.n_e) = (b.0, b.1, b.2);
        (p.bls_dec.b0, p.bls_dec.n_bl, p.bls_dec.n_e) = (b.3, b.4, b.5);
        (p.e_i, p.e_max, p.v_sync, p.t_sync) = (r.0, r.1, r.2, r.3);
        if r.4 {
            p.eom_form = elektrail_model::EomForm::AsPrinted;
        }
        p
    })
}

fn inputs() -> impl Strategy<Value = Inputs> {
    (
        prop_oneof![3 => Just(0.0), 1 => -0.3f64..0.3],
        prop_oneof![3 => Just(0.0), 1 => -5.0f64..5.0],
        prop_oneof![3 => Just(0.0), 1 => -5.0f64..5.0],
        prop_oneof![3 => Just(0.0), 1 => -20.0f64..20.0],
        prop_oneof![4 => Just(false), 1 => Just(true)],
        -1e4f64..1e4,
    )
        .prop_map(|(pitch, along, normal, headwind, ext, cmd)| Inputs {
            env: Environment {
                pitch,
                accel_along: along,
                accel_normal: normal,
                headwind,
            },
            motor_external: ext,
            motor_force_cmd: cmd,
        })
}

fn timed<T>(what: &str, f: impl FnOnce() -> T) -> Result<T, TestCaseError> {
    let t = Instant::now();
    let r = f();
    prop_assert!(t.elapsed() < CALL_BOUND, "{what} took {:?}", t.elapsed());
    Ok(r)
}

fn cases(n: u32) -> ProptestConfig {
    ProptestConfig {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(n),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(cases(150))]

    #[test]
    fn any_valid_parameters_inputs_and_steps_are_bounded_and_finite(
        p in parameters(),
        takeoff in any::<bool>(),
        rail in prop_oneof![Just(None), (0.0f64..200.0).prop_map(Some)],
        inp in inputs(),
        steps in proptest::collection::vec(prop_oneof![4 => 1e-3f64..0.05, 1 => 0.05f64..2.0], 1..40),
    ) {
        prop_assume!(p.validate().is_ok()); // e_i <= e_max
        let op = if takeoff { Operation::Takeoff } else { Operation::Landing };
        let cfg = match rail {
            None => match timed("RunConfig::new", || RunConfig::new(p.clone(), op))? {
                Ok(c) => c,
                Err(e) => {
                    prop_assert!(!e.to_string().is_empty());
                    return Ok(());
                }
            },
            Some(x) => RunConfig { params: p.clone(), operation: op, x_br_i: x, tol: Tolerances::default() },
        };
        let mut r = match Run::new(cfg) {
            Ok(r) => r,
            Err(e) => {
                // Only the rail position can be refused here (x_br_i <= x0).
                prop_assert!(e.to_string().contains("x_br_i"), "{e}");
                return Ok(());
            }
        };
        let mut t = 0.0;
        for h in steps {
            t += h;
            match timed("Run::advance", || r.advance(t, &inp))? {
                Ok(()) => {
                    prop_assert!(r.t.is_finite() && r.y.iter().all(|v| v.is_finite()), "state {:?}", r.y);
                    let o = r.outputs(&inp);
                    for (name, v) in [("x", o.x), ("v", o.v), ("a", o.a), ("x_bl", o.x_bl),
                                      ("strain", o.strain), ("f_e", o.f_e), ("f_motor", o.f_motor)] {
                        prop_assert!(v.is_finite(), "output {name} = {v} at t = {}", r.t);
                    }
                    if r.phase == elektrail_model::RunPhase::Failed {
                        prop_assert!(r.failure.is_some(), "Failed without a reason");
                    }
                }
                Err(e) => {
                    prop_assert!(!e.to_string().is_empty());
                    break;
                }
            }
        }
    }
}

//! The generic bad-call suite (`tests/common/bad_calls.rs`) on every FMU:
//! the Oscillator test model and the shipped ElektRail, PlatformMotion and
//! UavApproach, each case in-process and against the packaged .so. One
//! module per FMU, one test per case; the FMU-specific cases are in
//! `bad_input.rs` (Oscillator: panics, strings, event logging),
//! `elektrail_bad_input.rs`, `platform_motion.rs`, `uav_approach.rs`.
mod common;

use common::bad_calls::{self as suite, Subject, Val};
use elektrail_fmu::CoSimModel;

/// One test per suite case for `$model` with the subject `$subject`.
macro_rules! suite_for {
    ($module:ident, $model:ty, $subject:expr) => {
        mod $module {
            use super::*;
            fn each(case: &str, f: fn(&elektrail_fmu::harness::Fmi2Api, &Subject)) {
                let s: Subject = $subject;
                let dir = format!("bad-calls-{}-{case}", stringify!($module));
                common::with_both::<$model>(&dir, |api| f(api, &s));
            }
            #[test]
            fn null_and_foreign_components_everywhere() {
                each("null", suite::null_and_foreign_components_everywhere);
            }
            #[test]
            fn instantiate_rejections_and_resource_uris() {
                each(
                    "instantiate",
                    suite::instantiate_rejections_and_resource_uris,
                );
            }
            #[test]
            fn null_pointers_unknown_references_and_wrong_types() {
                each(
                    "pointers",
                    suite::null_pointers_unknown_references_and_wrong_types,
                );
            }
            #[test]
            fn variability_rules() {
                each("variability", suite::variability_rules);
            }
            #[test]
            fn non_finite_and_out_of_range_values_are_rejected_atomically() {
                each(
                    "atomic",
                    suite::non_finite_and_out_of_range_values_are_rejected_atomically,
                );
            }
            #[test]
            fn invalid_parameters_fail_at_exit_initialization() {
                each(
                    "exit",
                    suite::invalid_parameters_fail_at_exit_initialization,
                );
            }
            #[test]
            fn step_size_communication_point_and_stop_time() {
                each("steps", suite::step_size_communication_point_and_stop_time);
            }
            #[test]
            fn state_machine_is_enforced_and_error_state_recovers() {
                each(
                    "state-machine",
                    suite::state_machine_is_enforced_and_error_state_recovers,
                );
            }
            #[test]
            fn unsupported_functions_and_status_queries() {
                each(
                    "unsupported",
                    suite::unsupported_functions_and_status_queries,
                );
            }
            #[test]
            fn debug_logging_categories() {
                each("logging", suite::debug_logging_categories);
            }
            #[test]
            fn fmu_state_rollback_and_serialization_are_bit_exact() {
                each(
                    "fmu-state",
                    suite::fmu_state_rollback_and_serialization_are_bit_exact,
                );
            }
            #[test]
            fn independent_instances_and_component_environment() {
                each(
                    "instances",
                    suite::independent_instances_and_component_environment,
                );
            }
        }
    };
}

#[cfg(feature = "test-model")]
suite_for!(oscillator, elektrail_fmu::models::oscillator::Oscillator, {
    use elektrail_fmu::models::oscillator::{vr, Oscillator};
    Subject {
        vars: Oscillator::variables(),
        guid: Oscillator::guid,
        outputs: &[vr::X, vr::V, vr::A, vr::ENERGY, vr::LAST_CROSSING],
        int_outputs: &[vr::CROSSINGS],
        input: Some((vr::F, [0.3, -0.2])),
        bool_input: Some(vr::BRAKE),
        fixed: &[(vr::K, 9.0), (vr::M, 2.0)],
        fixed_other: Some((vr::INTEGRATOR, Val::Integer(1))),
        tunable: Some((vr::C, 0.1)),
        atomic: (true, vr::C, 0.7, vr::F, None),
        out_of_range: &[
            (vr::K, Val::Real(-1.0), "outside [0, inf]"),
            (vr::INTEGRATOR, Val::Integer(3), "outside [1, 2]"),
        ],
        invalid_at_exit: &[(vr::M, Val::Real(0.0), "mass.m must be > 0")],
        h: 0.1,
        variant: (vr::K, Val::Real(25.0)),
    }
});

suite_for!(elektrail, elektrail_fmu::models::elektrail::ElektRail, {
    use elektrail_fmu::models::elektrail::{vr, ElektRail};
    Subject {
        vars: ElektRail::variables(),
        guid: ElektRail::guid,
        outputs: &[vr::X, vr::V, vr::A],
        int_outputs: &[vr::PHASE],
        input: Some((vr::HEADWIND, [3.0, -2.0])),
        bool_input: Some(vr::MOTOR_EXTERNAL),
        fixed: &[(vr::V_SYNC, 24.0), (vr::M_UAV, 300.0), (vr::RTOL, 1e-7)],
        fixed_other: Some((vr::OPERATION, Val::Integer(2))),
        tunable: None,
        atomic: (true, vr::HEADWIND, 3.0, vr::PITCH, Some(1.6)),
        out_of_range: &[
            (
                vr::V_SYNC,
                Val::Real(0.0),
                "outside [2.2250738585072014e-308",
            ),
            (vr::V_SYNC, Val::Real(201.0), "outside ["),
            (vr::OPERATION, Val::Integer(4), "outside [1, 3]"),
        ],
        invalid_at_exit: &[
            (vr::E_MAX, Val::Real(0.5), "e_max = 0.5"),
            (vr::X_BR_I, Val::Real(0.5), "`rail.x_br_i` = 0.5"),
        ],
        h: 0.01,
        variant: (vr::M_C, Val::Real(500.0)),
    }
});

suite_for!(
    platform_motion,
    elektrail_fmu::models::platform_motion::PlatformMotion,
    {
        use elektrail_fmu::models::platform_motion::{vr, PlatformMotion};
        Subject {
            vars: PlatformMotion::variables(),
            guid: PlatformMotion::guid,
            outputs: &[
                vr::ETA,
                vr::HEAVE,
                vr::PITCH,
                vr::DECK_PITCH,
                vr::DECK_ACCEL_NORMAL,
            ],
            int_outputs: &[],
            input: None,
            bool_input: None,
            fixed: &[(vr::HS, 3.0), (vr::TP, 9.0), (vr::T_SEA_START, 10.0)],
            fixed_other: Some((vr::SEED, Val::Integer(3))),
            tunable: None,
            atomic: (false, vr::HS, 3.0, vr::TP, Some(-1.0)),
            out_of_range: &[
                (vr::HS, Val::Real(0.0), "outside ["),
                (vr::T_SEA_START, Val::Real(-1.0), "outside [0, "),
                (vr::PRESET, Val::Integer(4), "outside [1, 3]"),
                (vr::LANDING_SEED, Val::Integer(-2), "outside [-1, "),
            ],
            invalid_at_exit: &[(vr::GAMMA, Val::Real(0.5), "1 <= sea.gamma <= 10")],
            h: 0.1,
            variant: (vr::SEED, Val::Integer(3)),
        }
    }
);

suite_for!(
    uav_approach,
    elektrail_fmu::models::uav_approach::UavApproach,
    {
        use elektrail_fmu::models::uav_approach::{vr, UavApproach};
        Subject {
            vars: UavApproach::variables(),
            guid: UavApproach::guid,
            outputs: &[vr::X, vr::Y, vr::Z, vr::VX, vr::VZ, vr::NAV_X, vr::NAV_YAW],
            int_outputs: &[vr::MODE],
            input: Some((vr::F_X, [0.0, 0.0])),
            bool_input: Some(vr::WAVE_OFF),
            fixed: &[
                (vr::DISTANCE, 150.0),
                (vr::DISP_Y, 1.0),
                (vr::NAV_SIGMA_YAW, 0.004),
                (vr::NAV_LATENCY, 0.1),
            ],
            fixed_other: Some((vr::TURBULENCE, Val::Boolean(true))),
            tunable: None,
            atomic: (true, vr::F_Y, 7.0, vr::F_X, Some(1e9)),
            out_of_range: &[
                (vr::NAV_RATE, Val::Real(0.5), "outside [1, 1000]"),
                (vr::DISP_HEADING, Val::Real(0.2), "outside [0, 0.125]"),
                (vr::NAV_LATENCY, Val::Real(-0.01), "outside [0, 2]"),
                (vr::SEED, Val::Integer(-1), "outside [0, "),
            ],
            invalid_at_exit: &[],
            h: 0.04,
            variant: (vr::SEED, Val::Integer(3)),
        }
    }
);

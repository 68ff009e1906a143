//! `ElektRail`: the carriage + BLLS model of `elektrail-model` as an FMI 2.0
//! Co-Simulation slave. Only the variable mapping lives here; the physics is
//! `elektrail_model::Run` (one whole landing or take-off, events located
//! inside each step). `operation = 3` is the offshore landing mode: the
//! synchronisation controller and the capture judgement of
//! `elektrail_offshore::land` over UavApproach's and PlatformMotion's outputs
//! ([`super::elektrail_landing`]).

use elektrail_model::forces::Environment;
use elektrail_model::run::{default_x_br_i, Inputs, Operation, Run, RunConfig, RunPhase};
use elektrail_model::{EomForm, Parameters, Tolerances};
use serde::{Deserialize, Serialize};

use super::elektrail_landing::{LandingMode, MARGIN_KEYS};
use crate::{CoSimModel, Variable};

/// Value references.
pub mod vr {
    pub const M_UAV: u32 = 1;
    pub const M_C: u32 = 2;
    pub const M_BT: u32 = 3;
    pub const A_C: u32 = 4;
    pub const A_UAV: u32 = 5;
    pub const C_D_C: u32 = 6;
    pub const C_D_UAV: u32 = 7;
    pub const C_L_UAV: u32 = 8;
    pub const D: u32 = 9;
    pub const MU: u32 = 10;
    pub const RHO_AIR: u32 = 11;
    pub const F_M: u32 = 12;
    pub const THRUST: u32 = 13;
    pub const F_BR: u32 = 14;
    pub const G: u32 = 15;
    pub const ACC_B0: u32 = 16;
    pub const ACC_N_BL: u32 = 17;
    pub const ACC_N_E: u32 = 18;
    pub const DEC_B0: u32 = 19;
    pub const DEC_N_BL: u32 = 20;
    pub const DEC_N_E: u32 = 21;
    pub const E_I: u32 = 22;
    pub const V_SYNC: u32 = 23;
    pub const T_SYNC: u32 = 24;
    pub const A_MAX_UAV: u32 = 25;
    pub const A_MAX_C: u32 = 26;
    pub const E_MAX: u32 = 27;
    pub const EOM_FORM: u32 = 28;
    pub const OPERATION: u32 = 29;
    pub const X_BR_I: u32 = 30;
    pub const RTOL: u32 = 31;
    pub const PITCH: u32 = 40;
    pub const ACCEL_ALONG: u32 = 41;
    pub const ACCEL_NORMAL: u32 = 42;
    pub const HEADWIND: u32 = 43;
    pub const MOTOR_EXTERNAL: u32 = 44;
    pub const MOTOR_CMD: u32 = 45;
    pub const X: u32 = 60;
    pub const V: u32 = 61;
    pub const A: u32 = 62;
    pub const X_BL: u32 = 63;
    pub const STRAIN: u32 = 64;
    pub const CORD_FORCE: u32 = 65;
    pub const MOTOR_FORCE: u32 = 66;
    pub const PHASE: u32 = 67;
    pub const UAV_ATTACHED: u32 = 68;
    pub const LIMITS_EXCEEDED: u32 = 69;
    pub const PEAK_ACCEL: u32 = 70;
    pub const IMPACT_LOSS: u32 = 71;
    pub const X_BR_I_USED: u32 = 72;
    // landing mode (operation = 3): inputs
    pub const UAV_X: u32 = 100; // .. UAV_X + 8: uav.x y z vx vy vz roll pitch yaw
    pub const NAV_VALID: u32 = 109;
    pub const NAV_X: u32 = 110; // .. NAV_X + 7: nav.x y z vx vy vz yaw t_sample
    pub const PLATFORM: u32 = 120; // .. PLATFORM + 17: platform.surge .. yaw, _rate, _acc
                                   // landing mode: parameters
    pub const L_W20: u32 = 140;
    pub const L_WIND_FROM: u32 = 141;
    pub const L_ORIGIN_HEIGHT: u32 = 142;
    pub const L_RAIL: u32 = 143; // .. L_RAIL + 3: rail.x y z heading
                                 // landing mode: outputs
    pub const LANDING_RESULT: u32 = 160;
    pub const LANDING_FIRST_FAILED: u32 = 161;
    pub const LANDING_CAPTURE_TIME: u32 = 162;
    pub const LANDING_STOP_X: u32 = 163;
    pub const WAVE_OFF: u32 = 164;
    pub const LANDING_PLANNED: u32 = 165;
    pub const LANDING_FINE_FROM: u32 = 166;
    pub const LANDING_WINDOW_END: u32 = 167;
    pub const LANDING_MARGIN: u32 = 170; // .. LANDING_MARGIN + 11, MARGIN_KEYS order
}

macro_rules! par {
    ($name:expr, $vr:expr, $start:expr, $unit:expr, $min:expr, $desc:expr) => {
        Variable::real($name, $vr)
            .parameter()
            .start_real($start)
            .unit($unit)
            .min($min)
            .description($desc)
    };
    // With the upper bound of `Parameters::validate` (inclusive, as there).
    ($name:expr, $vr:expr, $start:expr, $unit:expr, $min:expr, $max:expr, $desc:expr) => {
        par!($name, $vr, $start, $unit, $min, $desc).max($max)
    };
}

/// A landing-mode Real input bounded by ±`max`.
macro_rules! lin {
    ($name:expr, $vr:expr, $unit:expr, $max:expr, $desc:expr) => {
        Variable::real($name, $vr)
            .input()
            .start_real(0.0)
            .unit($unit)
            .min(-$max)
            .max($max)
            .description($desc)
    };
}

/// A landing-mode Real output (no direct feedthrough: it changes in doStep).
macro_rules! lout {
    ($name:expr, $vr:expr, $unit:expr, $desc:expr) => {
        Variable::real($name, $vr)
            .output()
            .depends_on(&[])
            .unit($unit)
            .description($desc)
    };
}

/// Inputs that enter the carriage's force balance at a communication point.
const ACCEL_DEPS: &[u32] = &[
    vr::PITCH,
    vr::ACCEL_ALONG,
    vr::ACCEL_NORMAL,
    vr::HEADWIND,
    vr::MOTOR_EXTERNAL,
    vr::MOTOR_CMD,
];
/// Inputs of the motor force.
const MOTOR_DEPS: &[u32] = &[vr::MOTOR_EXTERNAL, vr::MOTOR_CMD];

/// `> 0` lower bound, see [`crate::variables::MIN_POSITIVE`].
const GT0: f64 = crate::variables::MIN_POSITIVE;
/// Declared input bounds (assumed, far beyond any operating condition; they
/// keep every force term finite: a mutated FMU state with a headwind of
/// 1.8e159 m/s was accepted and read `carriage.a = -inf`, proptest
/// `mutated_states_are_rejected_or_safe`). |deck.pitch| [rad]:
const INPUT_PITCH_MAX: f64 = std::f64::consts::FRAC_PI_2;
/// |deck.accel_along|, |deck.accel_normal| [m/s²] (≈ 100 g).
const INPUT_ACCEL_MAX: f64 = 1000.0;
/// |wind.headwind| [m/s].
const INPUT_WIND_MAX: f64 = 100.0;
/// Landing-mode input bounds (assumed, far beyond any landing; they keep
/// the controller's arithmetic finite): |uav.x/y/z|, |nav.x/y/z| [m]:
const INPUT_POS_MAX: f64 = 1e5;
/// |uav.v*|, |nav.v*| [m/s] (the aircraft model's airspeed range is 0 ... 300 m/s).
const INPUT_VEL_MAX: f64 = 300.0;
/// |attitude| [rad] (uav.roll/pitch/yaw, nav.yaw; yaw is wrapped by the controller).
const INPUT_ANGLE_MAX: f64 = 100.0;
/// |nav.t_sample| [s].
const INPUT_TIME_MAX: f64 = 1e9;
/// |platform.surge/sway/heave| [m], |roll/pitch/yaw| [rad] (FRAC_PI_2).
const INPUT_DISP_MAX: f64 = 100.0;
/// |platform.*_rate| [m/s, rad/s].
const INPUT_RATE_MAX: f64 = 100.0;

/// Largest `solver.rtol` (and fmi2SetupExperiment tolerance used as is) [-].
const RTOL_MAX: f64 = 1e-3;

// The declared [min, max] of every parameter is the set `Parameters::validate`
// accepts (exclusive "> 0" bounds as min = GT0). Two rules couple parameters
// and are stated in the descriptions (and fmu-export/README.md): e_i <= e_max,
// and rail.x_br_i = 0 (automatic) or > x0 = bls_acc.b0 (1 - e_i).
static VARIABLES: &[Variable] = &[
    par!("m_uav", vr::M_UAV, 317.0, "kg", elektrail_model::params::MASS_MIN_KG, elektrail_model::params::MASS_MAX_KG, "UAV mass (Table 5), 1 ... 1e4 (range assumed)"),
    par!("m_c", vr::M_C, 550.0, "kg", elektrail_model::params::MASS_MIN_KG, elektrail_model::params::MASS_MAX_KG, "Carriage mass (Table 5), 1 ... 1e4 (range assumed)"),
    par!("m_bt", vr::M_BT, 40.0, "kg", elektrail_model::params::MASS_MIN_KG, elektrail_model::params::MASS_MAX_KG, "Bungee trolley mass (Table 5), 1 ... 1e4 (range assumed)"),
    par!("A_c", vr::A_C, 1.53, "m2", 0.0, elektrail_model::params::AREA_MAX_M2, "Cross-sectional area of the carriage (Table 5), 0 ... 1e3 (upper bound assumed)"),
    par!("A_uav", vr::A_UAV, 14.4, "m2", 0.0, elektrail_model::params::AREA_MAX_M2, "Aerodynamic surface of the wing (Table 5), 0 ... 1e3 (upper bound assumed)"),
    par!("C_d_c", vr::C_D_C, 0.82, "1", 0.0, 10.0, "Drag coefficient of the carriage (Table 5), 0 ... 10"),
    par!("C_d_uav", vr::C_D_UAV, 0.15, "1", 0.0, 10.0, "Drag coefficient of the UAV with high-lift system (Table 5), 0 ... 10"),
    par!("C_l_uav", vr::C_L_UAV, 1.5, "1", 0.0, 10.0, "Lift coefficient of the UAV with high-lift system (Table 5), 0 ... 10"),
    par!("d", vr::D, 0.25, "m", GT0, 10.0, "Vertical offset between bungee trolley and pulleys (Table 5), > 0, <= 10"),
    Variable::real("mu", vr::MU).parameter().start_real(0.1).unit("1").min(0.0).max(1.0).description("Rolling friction coefficient (Table 5), 0 ... 1"),
    par!("rho_air", vr::RHO_AIR, 1.225, "kg/m3", GT0, 2.0, "Air density (Table 5), > 0, <= 2"),
    par!("F_m", vr::F_M, 4000.0, "N", 0.0, elektrail_model::params::FORCE_MAX_N, "Electric motor forwards force (Table 4), 0 ... 1e5 (upper bound assumed). With rail.x_br_i = 0 the automatic rail sizing runs both acceleration phases: F_m + T too weak to reach v_sync fails at exitInitializationMode"),
    par!("T", vr::THRUST, 750.0, "N", 0.0, elektrail_model::params::FORCE_MAX_N, "UAV thrust force during take-off (Table 4), 0 ... 1e5 (upper bound assumed)"),
    par!("F_br", vr::F_BR, 4000.0, "N", 0.0, elektrail_model::params::FORCE_MAX_N, "Motor braking force (Table 4), 0 ... 1e5 (upper bound assumed)"),
    par!("g", vr::G, 9.81, "m/s2", GT0, 30.0, "Gravitational acceleration (assumed 9.81: the paper's 5 g = 49.05 m/s2), > 0, <= 30"),
    par!("bls_acc.b0", vr::ACC_B0, 5.0, "m", elektrail_model::params::B0_MIN, 100.0, "Acceleration BLLS: relaxed cord length (Table 6), 0.1 ... 100 (lower bound assumed)"),
    Variable::integer("bls_acc.n_bl", vr::ACC_N_BL).parameter().start_integer(2).min(1.0).max(1000.0).description("Acceleration BLLS: BLLSs in parallel (Table 6), 1 ... 1000"),
    Variable::integer("bls_acc.n_e", vr::ACC_N_E).parameter().start_integer(23).min(1.0).max(1000.0).description("Acceleration BLLS: cords per BLLS (Table 6), 1 ... 1000"),
    par!("bls_dec.b0", vr::DEC_B0, 5.5, "m", elektrail_model::params::B0_MIN, 100.0, "Deceleration BLLS: relaxed cord length (Table 7), 0.1 ... 100 (lower bound assumed)"),
    Variable::integer("bls_dec.n_bl", vr::DEC_N_BL).parameter().start_integer(2).min(1.0).max(1000.0).description("Deceleration BLLS: BLLSs in parallel (Table 7), 1 ... 1000"),
    Variable::integer("bls_dec.n_e", vr::DEC_N_E).parameter().start_integer(15).min(1.0).max(1000.0).description("Deceleration BLLS: cords per BLLS (Table 7), 1 ... 1000"),
    par!("e_i", vr::E_I, 0.8, "1", GT0, 1.0, "Initial cord elongation, fraction of b0 (Tables 8, 10), > 0 and <= e_max (cross-parameter rule, checked at exitInitializationMode)"),
    par!("v_sync", vr::V_SYNC, 25.0, "m/s", GT0, 200.0, "Target (take-off/landing) speed (section 2.2), > 0, <= 200"),
    par!("t_sync", vr::T_SYNC, 0.2, "s", 0.0, 60.0, "Landing synchronisation window (section 2.2), 0 ... 60"),
    par!("a_max_uav", vr::A_MAX_UAV, 49.05, "m/s2", GT0, elektrail_model::params::ACCEL_LIMIT_MAX_M_S2, "UAV acceleration limit for limits.exceeded, 5 g (section 2.2), > 0, <= 1e3 (upper bound assumed)"),
    par!("a_max_carriage", vr::A_MAX_C, 98.1, "m/s2", GT0, elektrail_model::params::ACCEL_LIMIT_MAX_M_S2, "Carriage acceleration limit for limits.exceeded without UAV, 10 g (section 2.2), > 0, <= 1e3 (upper bound assumed)"),
    par!("e_max", vr::E_MAX, 1.0, "1", GT0, 1.0, "Largest cord elongation where the eq. 2 polynomials are trusted (assumed), > 0, <= 1, and >= e_i (cross-parameter rule)"),
    Variable::integer("eom_form", vr::EOM_FORM).parameter().start_integer(1).min(1.0).max(2.0).description("1: eqs. 8-10 consistent force balance, 2: eqs. 15-19 as printed"),
    Variable::integer("operation", vr::OPERATION).parameter().start_integer(1).min(1.0).max(3.0).description("1: landing, 2: take-off (fixed schedules from startTime), 3: offshore landing mode (the synchronisation and capture of elektrail land over the uav.*, nav.* and platform.* inputs; see landing.*)"),
    par!("rail.x_br_i", vr::X_BR_I, 0.0, "m", 0.0, "Rail position of the waiting deceleration trolley: 0 = automatic (both operations fit on fixed ground), else > x0 = bls_acc.b0 (1 - e_i), the carriage start (eqs. 20, 23; cross-parameter rule, checked at exitInitializationMode)"),
    Variable::real("solver.rtol", vr::RTOL).parameter().start_real(1e-10).unit("1").min(elektrail_model::ode::RTOL_MIN).max(RTOL_MAX).description("Relative and absolute tolerance of the internal integrator, 1e-12 ... 1e-3 (the floor is where the integrator completes every tested run); fmi2SetupExperiment's tolerance, when defined, sets it (clamped to this range)"),
    Variable::real("deck.pitch", vr::PITCH).input().start_real(0.0).unit("rad").min(-INPUT_PITCH_MAX).max(INPUT_PITCH_MAX).description("Rail inclination: right-handed about the rail lateral axis (x forward, z up); positive lowers the +x end (wave-motion convention)"),
    Variable::real("deck.accel_along", vr::ACCEL_ALONG).input().start_real(0.0).unit("m/s2").min(-INPUT_ACCEL_MAX).max(INPUT_ACCEL_MAX).description("Kinematic acceleration of the rail point along the rail, gravity excluded"),
    Variable::real("deck.accel_normal", vr::ACCEL_NORMAL).input().start_real(0.0).unit("m/s2").min(-INPUT_ACCEL_MAX).max(INPUT_ACCEL_MAX).description("Kinematic acceleration of the rail point along the rail normal (up), gravity excluded"),
    Variable::real("wind.headwind", vr::HEADWIND).input().start_real(0.0).unit("m/s").min(-INPUT_WIND_MAX).max(INPUT_WIND_MAX).description("Headwind added to the carriage speed for drag and lift"),
    Variable::boolean("motor.external", vr::MOTOR_EXTERNAL).input().start_boolean(false).description("true: the motor force is motor.force_cmd instead of the built-in schedule"),
    Variable::real("motor.force_cmd", vr::MOTOR_CMD).input().start_real(0.0).unit("N").description("Commanded motor force along x, clamped to [-F_br, F_m]"),
    Variable::real("carriage.x", vr::X).output().depends_on(&[]).unit("m").description("Carriage rail position (eqs. 20, 24)"),
    Variable::real("carriage.v", vr::V).output().depends_on(&[]).unit("m/s").description("Carriage velocity along the rail"),
    Variable::real("carriage.a", vr::A).output().depends_on(ACCEL_DEPS).unit("m/s2").description("Carriage acceleration along the rail"),
    Variable::real("trolley.x_bl", vr::X_BL).output().depends_on(&[]).unit("m").description("Coupled trolley position in BLLS coordinates, 0 when none"),
    Variable::real("cord.strain", vr::STRAIN).output().depends_on(&[]).unit("1").description("Cord elongation x_e/b0 of the coupled BLLS (eq. 1), 0 when none"),
    Variable::real("cord.force", vr::CORD_FORCE).output().depends_on(&[]).unit("N").description("Total cord force F_e (eq. 3), 0 when no trolley is coupled"),
    Variable::real("motor.force", vr::MOTOR_FORCE).output().depends_on(MOTOR_DEPS).unit("N").description("Motor force along x"),
    Variable::integer("phase", vr::PHASE).output().depends_on(&[]).description("1 BLLS acceleration, 2 motor acceleration, 3 synchronisation, 4 cruise, 5 BLLS deceleration, 6 stopped, 7 failed; 0 in the landing mode (operation = 3) until the release"),
    Variable::boolean("uav.attached", vr::UAV_ATTACHED).output().depends_on(&[]).description("UAV on the carriage"),
    Variable::boolean("limits.exceeded", vr::LIMITS_EXCEEDED).output().depends_on(&[]).description("Latched: |carriage.a| exceeded a_max_uav (UAV on) or a_max_carriage (UAV off), from t0 on"),
    Variable::real("carriage.peak_accel", vr::PEAK_ACCEL).output().depends_on(&[]).unit("m/s2").description("Largest |carriage.a| so far, from |a(t0)| at initialisation"),
    Variable::real("impact.energy", vr::IMPACT_LOSS).output().depends_on(&[]).unit("J").description("Energy absorbed by the trolley shock absorber at impact (plastic impact, assumed)"),
    Variable::real("rail.x_br_i_used", vr::X_BR_I_USED).calculated_parameter().unit("m").description("Deceleration trolley position in use: rail.x_br_i, or the automatic position if rail.x_br_i = 0"),
    // --- landing mode (operation = 3) ---
    lin!("uav.x", vr::UAV_X, "m", INPUT_POS_MAX, "Landing mode: aircraft position, frame A x (UavApproach uav.x)"),
    lin!("uav.y", vr::UAV_X + 1, "m", INPUT_POS_MAX, "Landing mode: aircraft position, frame A y (UavApproach uav.y)"),
    lin!("uav.z", vr::UAV_X + 2, "m", INPUT_POS_MAX, "Landing mode: aircraft position, frame A z (UavApproach uav.z)"),
    lin!("uav.vx", vr::UAV_X + 3, "m/s", INPUT_VEL_MAX, "Landing mode: aircraft ground velocity, frame A x (UavApproach uav.vx)"),
    lin!("uav.vy", vr::UAV_X + 4, "m/s", INPUT_VEL_MAX, "Landing mode: aircraft ground velocity, frame A y (UavApproach uav.vy)"),
    lin!("uav.vz", vr::UAV_X + 5, "m/s", INPUT_VEL_MAX, "Landing mode: aircraft ground velocity, frame A z (UavApproach uav.vz)"),
    lin!("uav.roll", vr::UAV_X + 6, "rad", INPUT_ANGLE_MAX, "Landing mode: aircraft roll (UavApproach uav.roll)"),
    lin!("uav.pitch", vr::UAV_X + 7, "rad", INPUT_ANGLE_MAX, "Landing mode: aircraft pitch (UavApproach uav.pitch)"),
    lin!("uav.yaw", vr::UAV_X + 8, "rad", INPUT_ANGLE_MAX, "Landing mode: aircraft yaw (UavApproach uav.yaw)"),
    Variable::boolean("nav.valid", vr::NAV_VALID).input().start_boolean(false).description("Landing mode: a navigation measurement is available (UavApproach nav.valid)"),
    lin!("nav.x", vr::NAV_X, "m", INPUT_POS_MAX, "Landing mode: measured position extrapolated over its age, frame A x (UavApproach nav.x)"),
    lin!("nav.y", vr::NAV_X + 1, "m", INPUT_POS_MAX, "Landing mode: measured position, frame A y (UavApproach nav.y)"),
    lin!("nav.z", vr::NAV_X + 2, "m", INPUT_POS_MAX, "Landing mode: measured position, frame A z (UavApproach nav.z)"),
    lin!("nav.vx", vr::NAV_X + 3, "m/s", INPUT_VEL_MAX, "Landing mode: measured ground velocity, frame A x (UavApproach nav.vx)"),
    lin!("nav.vy", vr::NAV_X + 4, "m/s", INPUT_VEL_MAX, "Landing mode: measured ground velocity, frame A y (UavApproach nav.vy)"),
    lin!("nav.vz", vr::NAV_X + 5, "m/s", INPUT_VEL_MAX, "Landing mode: measured ground velocity, frame A z (UavApproach nav.vz)"),
    lin!("nav.yaw", vr::NAV_X + 6, "rad", INPUT_ANGLE_MAX, "Landing mode: measured heading for the interface's yaw actuator (UavApproach nav.yaw)"),
    lin!("nav.t_sample", vr::NAV_X + 7, "s", INPUT_TIME_MAX, "Landing mode: time the measurement was taken, master time (UavApproach nav.t_sample): after a capture only samples up to the capture are used, as in elektrail land"),
    lin!("platform.surge", vr::PLATFORM, "m", INPUT_DISP_MAX, "Landing mode: platform surge at the motion reference point (PlatformMotion platform.surge; wave_motion RigidMotion disp[0])"),
    lin!("platform.sway", vr::PLATFORM + 1, "m", INPUT_DISP_MAX, "Landing mode: platform sway (to port)"),
    lin!("platform.heave", vr::PLATFORM + 2, "m", INPUT_DISP_MAX, "Landing mode: platform heave (up)"),
    lin!("platform.roll", vr::PLATFORM + 3, "rad", INPUT_PITCH_MAX, "Landing mode: platform roll, right-handed about x"),
    lin!("platform.pitch", vr::PLATFORM + 4, "rad", INPUT_PITCH_MAX, "Landing mode: platform pitch, right-handed about y (positive lowers the bow)"),
    lin!("platform.yaw", vr::PLATFORM + 5, "rad", INPUT_PITCH_MAX, "Landing mode: platform yaw, right-handed about z"),
    lin!("platform.surge_rate", vr::PLATFORM + 6, "m/s", INPUT_RATE_MAX, "Landing mode: platform surge velocity"),
    lin!("platform.sway_rate", vr::PLATFORM + 7, "m/s", INPUT_RATE_MAX, "Landing mode: platform sway velocity"),
    lin!("platform.heave_rate", vr::PLATFORM + 8, "m/s", INPUT_RATE_MAX, "Landing mode: platform heave velocity"),
    lin!("platform.roll_rate", vr::PLATFORM + 9, "rad/s", INPUT_RATE_MAX, "Landing mode: platform roll rate"),
    lin!("platform.pitch_rate", vr::PLATFORM + 10, "rad/s", INPUT_RATE_MAX, "Landing mode: platform pitch rate"),
    lin!("platform.yaw_rate", vr::PLATFORM + 11, "rad/s", INPUT_RATE_MAX, "Landing mode: platform yaw rate"),
    lin!("platform.surge_acc", vr::PLATFORM + 12, "m/s2", INPUT_ACCEL_MAX, "Landing mode: platform surge acceleration (kinematic)"),
    lin!("platform.sway_acc", vr::PLATFORM + 13, "m/s2", INPUT_ACCEL_MAX, "Landing mode: platform sway acceleration"),
    lin!("platform.heave_acc", vr::PLATFORM + 14, "m/s2", INPUT_ACCEL_MAX, "Landing mode: platform heave acceleration (kinematic, gravity excluded)"),
    lin!("platform.roll_acc", vr::PLATFORM + 15, "rad/s2", INPUT_ACCEL_MAX, "Landing mode: platform roll acceleration"),
    lin!("platform.pitch_acc", vr::PLATFORM + 16, "rad/s2", INPUT_ACCEL_MAX, "Landing mode: platform pitch acceleration"),
    lin!("platform.yaw_acc", vr::PLATFORM + 17, "rad/s2", INPUT_ACCEL_MAX, "Landing mode: platform yaw acceleration"),
    Variable::real("wind.w20", vr::L_W20).parameter().start_real(0.0).unit("m/s").min(0.0).max(40.0).description("Landing mode: mean wind at 20 ft, 0 ... 40 m/s, as UavApproach wind.w20 (for the shear between frame A's origin, where wind.headwind is given, and the moving interface)"),
    Variable::real("wind.from", vr::L_WIND_FROM).parameter().start_real(0.0).unit("rad").min(-10.0).max(10.0).description("Landing mode: direction the wind comes from, as UavApproach wind.from"),
    Variable::real("wind.origin_height", vr::L_ORIGIN_HEIGHT).parameter().start_real(10.0).unit("m").min(0.5).max(200.0).description("Landing mode: height of frame A's origin above the sea or ground, 0.5 ... 200 m, as UavApproach wind.origin_height (rail.z + 1 m interface height with a sea)"),
    Variable::real("rail.x", vr::L_RAIL).parameter().start_real(0.0).unit("m").min(-1e4).max(1e4).description("Landing mode: rail reference point x in platform axes, as PlatformMotion rail.x"),
    Variable::real("rail.y", vr::L_RAIL + 1).parameter().start_real(0.0).unit("m").min(-1e4).max(1e4).description("Landing mode: rail reference point y in platform axes, as PlatformMotion rail.y"),
    Variable::real("rail.z", vr::L_RAIL + 2).parameter().start_real(0.0).unit("m").min(-1e4).max(1e4).description("Landing mode: rail reference point z in platform axes, as PlatformMotion rail.z"),
    Variable::real("rail.heading", vr::L_RAIL + 3).parameter().start_real(0.0).unit("rad").min(-std::f64::consts::TAU).max(std::f64::consts::TAU).description("Landing mode: rail axis heading on the deck, as PlatformMotion rail.heading (within +-2 pi)"),
    Variable::integer("landing.result", vr::LANDING_RESULT).output().depends_on(&[]).description("Landing mode: 0 running, 1 success, 2 failed (the record's result once the carriage has stopped or the landing has ended)"),
    Variable::integer("landing.first_failed", vr::LANDING_FIRST_FAILED).output().depends_on(&[]).description("Landing mode: the record's first_failed: 0 none (or running), 1 dx_m, 2 dy_m, 3 dvx_m_s, 4 sink_rate_m_s, 5 dz_m, 6 dyaw_rad, 7 dpitch_rad, 8 droll_rad, 9 stop_x_m, 10 uav_accel_m_s2, 11 carriage_accel_m_s2, 12 cord_strain, 13 never_synchronised, 14 stroke_unreachable, 15 time_limit"),
    lout!("landing.capture_time", vr::LANDING_CAPTURE_TIME, "s", "Landing mode: capture time, master time; -1 while none"),
    lout!("landing.stop_x", vr::LANDING_STOP_X, "m", "Landing mode: the carriage's rail position (its stop once landing.result > 0)"),
    Variable::boolean("wave_off", vr::WAVE_OFF).output().depends_on(&[]).description("Landing mode: the window closed without a capture (latched). Connect to UavApproach wave_off"),
    Variable::boolean("landing.planned", vr::LANDING_PLANNED).output().depends_on(&[]).description("Landing mode: the release has been planned (the landing's step schedule, elektrail_offshore::StepSchedule). Connect to UavApproach landing.planned"),
    lout!("landing.fine_from", vr::LANDING_FINE_FROM, "s", "Landing mode: master time from which the landing steps finely (coupling.dt_window_s; the step schedule), 1e300 while not yet known. Connect to UavApproach landing.fine_from"),
    lout!("landing.window_end", vr::LANDING_WINDOW_END, "s", "Landing mode: master time the synchronisation window ends (the step schedule), 1e300 while not yet known. Connect to UavApproach landing.window_end"),
    lout!("landing.margin.dx_m", vr::LANDING_MARGIN, "1", "Landing mode: margin (tolerance - |value|)/tolerance of dx_m at the capture (or a wave-off's first failure), as the record; -1e300 (the record's -inf) while the window has not opened"),
    lout!("landing.margin.dy_m", vr::LANDING_MARGIN + 1, "1", "Landing mode: margin of dy_m, as the record"),
    lout!("landing.margin.dvx_m_s", vr::LANDING_MARGIN + 2, "1", "Landing mode: margin of dvx_m_s, as the record"),
    lout!("landing.margin.sink_rate_m_s", vr::LANDING_MARGIN + 3, "1", "Landing mode: margin of sink_rate_m_s, as the record"),
    lout!("landing.margin.dz_m", vr::LANDING_MARGIN + 4, "1", "Landing mode: margin of dz_m, as the record"),
    lout!("landing.margin.dyaw_rad", vr::LANDING_MARGIN + 5, "1", "Landing mode: margin of dyaw_rad, as the record"),
    lout!("landing.margin.dpitch_rad", vr::LANDING_MARGIN + 6, "1", "Landing mode: margin of dpitch_rad, as the record"),
    lout!("landing.margin.droll_rad", vr::LANDING_MARGIN + 7, "1", "Landing mode: margin of droll_rad, as the record"),
    lout!("landing.margin.stop_x_m", vr::LANDING_MARGIN + 8, "1", "Landing mode: margin of the stop within the rail, as the record"),
    lout!("landing.margin.uav_accel_m_s2", vr::LANDING_MARGIN + 9, "1", "Landing mode: margin of the peak UAV acceleration, as the record"),
    lout!("landing.margin.carriage_accel_m_s2", vr::LANDING_MARGIN + 10, "1", "Landing mode: margin of the peak carriage acceleration, as the record"),
    lout!("landing.margin.cord_strain", vr::LANDING_MARGIN + 11, "1", "Landing mode: margin of the peak cord strain, as the record"),
];

/// FMU variable name of a `Parameters` field (the TOML names differ in case
/// for a few fields, and `x_br_i` lives under `rail.`).
fn fmu_name(field: &str) -> &str {
    match field {
        "a_c" => "A_c",
        "a_uav" => "A_uav",
        "c_d_c" => "C_d_c",
        "c_d_uav" => "C_d_uav",
        "c_l_uav" => "C_l_uav",
        "f_m" => "F_m",
        "thrust" => "T",
        "f_br" => "F_br",
        "x_br_i" => "rail.x_br_i",
        other => other,
    }
}

/// A parameter error worded with the FMU's variable name.
fn fmu_param_error(e: &elektrail_model::params::ParamError) -> String {
    format!(
        "parameter `{}` = {} is invalid: allowed {}",
        fmu_name(&e.field),
        e.value,
        e.allowed
    )
}

fn model_error(e: &elektrail_model::phase::ModelError) -> String {
    match e {
        elektrail_model::phase::ModelError::Param(p) => fmu_param_error(p),
        other => other.to_string(),
    }
}

/// The ElektRail slave: parameters until initialisation, then a running [`Run`].
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ElektRail {
    params: Parameters,
    operation: i32,
    eom_form: i32,
    x_br_i: f64,
    rtol: f64,
    inputs: Inputs,
    run: Option<Run>,
    /// Operation 3: the landing mode (parameters, inputs, step log, outputs;
    /// its controller is rebuilt from the log on deserialisation).
    landing: LandingMode,
    /// `startTime`, known from `fmi2EnterInitializationMode` on.
    start_time: f64,
    /// Entries of `run.switches` already reported under logEvents.
    switches_reported: usize,
    /// Outputs at the current state and inputs, computed on the first get after
    /// a change (a master reads several outputs per step; each would otherwise
    /// evaluate all force terms again). Not part of the FMU state: a function
    /// of the fields above.
    #[serde(skip)]
    cache: std::cell::Cell<Option<Derived>>,
    /// Initialization Mode only: the run built from the current parameters and
    /// inputs, so outputs read there are the calculated initial values (FMI 2.0
    /// InitialUnknowns). Built on the first get, dropped by every set_*, and
    /// reused by `exit_initialization`. `Err`: invalid parameters (outputs read
    /// as placeholders; exit_initialization reports the error).
    #[serde(skip)]
    init_run: std::cell::RefCell<Option<Result<Run, String>>>,
}

/// What the getters read: the run's outputs plus its monitors.
#[derive(Clone, Copy, Debug)]
struct Derived {
    o: elektrail_model::Outputs,
    peak: f64,
    impact: f64,
    x_br_i_used: f64,
}

impl Derived {
    fn of(r: &Run, inputs: &Inputs) -> Self {
        Derived {
            o: r.outputs(inputs),
            peak: r.peak_abs_accel,
            impact: r.impact_loss_j,
            x_br_i_used: r.cfg.x_br_i,
        }
    }
}

/// Name of a phase in logEvents messages.
fn phase_name(p: RunPhase) -> &'static str {
    match p {
        RunPhase::BllsAcceleration => "BLLS acceleration",
        RunPhase::MotorAcceleration => "Motor acceleration",
        RunPhase::Synchronisation => "Synchronisation",
        RunPhase::Cruise => "Cruise",
        RunPhase::BllsDeceleration => "BLLS deceleration",
        RunPhase::Stopped => "Stopped",
        RunPhase::Failed => "Failed",
    }
}

/// The Real parameters and inputs, listed once: `(value reference, path)`.
macro_rules! real_fields {
    ($self:ident, $vr:expr, $($mut:tt)?) => {
        Some(match $vr {
            vr::M_UAV => & $($mut)? $self.params.m_uav,
            vr::M_C => & $($mut)? $self.params.m_c,
            vr::M_BT => & $($mut)? $self.params.m_bt,
            vr::A_C => & $($mut)? $self.params.a_c,
            vr::A_UAV => & $($mut)? $self.params.a_uav,
            vr::C_D_C => & $($mut)? $self.params.c_d_c,
            vr::C_D_UAV => & $($mut)? $self.params.c_d_uav,
            vr::C_L_UAV => & $($mut)? $self.params.c_l_uav,
            vr::D => & $($mut)? $self.params.d,
            vr::MU => & $($mut)? $self.params.mu,
            vr::RHO_AIR => & $($mut)? $self.params.rho_air,
            vr::F_M => & $($mut)? $self.params.f_m,
            vr::THRUST => & $($mut)? $self.params.thrust,
            vr::F_BR => & $($mut)? $self.params.f_br,
            vr::G => & $($mut)? $self.params.g,
            vr::ACC_B0 => & $($mut)? $self.params.bls_acc.b0,
            vr::DEC_B0 => & $($mut)? $self.params.bls_dec.b0,
            vr::E_I => & $($mut)? $self.params.e_i,
            vr::V_SYNC => & $($mut)? $self.params.v_sync,
            vr::T_SYNC => & $($mut)? $self.params.t_sync,
            vr::A_MAX_UAV => & $($mut)? $self.params.a_max_uav,
            vr::A_MAX_C => & $($mut)? $self.params.a_max_carriage,
            vr::E_MAX => & $($mut)? $self.params.e_max,
            vr::X_BR_I => & $($mut)? $self.x_br_i,
            vr::RTOL => & $($mut)? $self.rtol,
            vr::PITCH => & $($mut)? $self.inputs.env.pitch,
            vr::ACCEL_ALONG => & $($mut)? $self.inputs.env.accel_along,
            vr::ACCEL_NORMAL => & $($mut)? $self.inputs.env.accel_normal,
            vr::HEADWIND => & $($mut)? $self.inputs.env.headwind,
            vr::MOTOR_CMD => & $($mut)? $self.inputs.motor_force_cmd,
            _ => return None,
        })
    };
}

impl ElektRail {
    fn real_ref(&self, vr: u32) -> Option<&f64> {
        real_fields!(self, vr,)
    }

    fn real_mut(&mut self, vr: u32) -> Option<&mut f64> {
        real_fields!(self, vr, mut)
    }

    /// Every set_* changes parameters or inputs: drop what was derived from them.
    fn invalidate(&mut self) {
        self.cache.set(None);
        *self.init_run.get_mut() = None;
    }

    fn outputs(&self) -> elektrail_model::Outputs {
        self.derived().o
    }

    fn derived(&self) -> Derived {
        if let Some(d) = self.cache.get() {
            return d;
        }
        let d = self.compute_derived();
        self.cache.set(Some(d));
        d
    }

    fn compute_derived(&self) -> Derived {
        if let Some(r) = &self.run {
            return Derived::of(r, &self.inputs);
        }
        if self.operation == LANDING_MODE {
            // the controller's run (none before the release: waiting, phase 0)
            if let Some(c) = &self.landing.ctl {
                if let Some(r) = c.0.run() {
                    return Derived::of(r, c.0.carriage_inputs());
                }
            }
            return Derived {
                o: elektrail_model::Outputs {
                    x: elektrail_model::run::x_start(&self.params),
                    phase: 0,
                    ..Default::default()
                },
                peak: 0.0,
                impact: 0.0,
                x_br_i_used: self.x_br_i,
            };
        }
        // Initialization Mode: the calculated initial values of the run that
        // exit_initialization will start.
        let mut slot = self.init_run.borrow_mut();
        let built = slot.get_or_insert_with(|| self.build_run(self.start_time));
        match built {
            Ok(r) => Derived::of(r, &self.inputs),
            // Invalid parameters: placeholders (exit_initialization reports the error).
            Err(_) => Derived {
                o: elektrail_model::Outputs {
                    x: elektrail_model::run::x_start(&self.params),
                    phase: 1,
                    uav_attached: self.operation == 2,
                    ..Default::default()
                },
                peak: 0.0,
                impact: 0.0,
                x_br_i_used: self.x_br_i,
            },
        }
    }

    /// The run released at `start_time` from the current parameters, with the
    /// monitors seeded at t0 (peak |a| = |a(t0)|, limit flag as after a step).
    fn build_run(&self, start_time: f64) -> Result<Run, String> {
        let mut params = self.params.clone();
        params.eom_form = match self.eom_form {
            1 => EomForm::Consistent,
            2 => EomForm::AsPrinted,
            v => {
                return Err(format!(
                    "eom_form = {v}: allowed 1 (consistent) or 2 (as printed)"
                ))
            }
        };
        let operation = Operation::from_code(self.operation).ok_or_else(|| {
            format!(
                "operation = {}: allowed 1 (landing), 2 (take-off) or 3 (offshore landing mode)",
                self.operation
            )
        })?;
        params.validate().map_err(|e| fmu_param_error(&e))?;
        let x_br_i = if self.x_br_i == 0.0 {
            default_x_br_i(&params).map_err(|e| model_error(&e))?
        } else {
            self.x_br_i
        };
        let cfg = RunConfig {
            params,
            operation,
            x_br_i,
            tol: Tolerances {
                rtol: self.rtol,
                atol: self.rtol,
                ..Tolerances::default()
            },
        };
        // The BLLS is released at the experiment start time.
        let mut run = Run::new_at(cfg, start_time).map_err(|e| model_error(&e))?;
        let a0 = run.outputs(&self.inputs).a.abs();
        run.peak_abs_accel = a0;
        let limit = run.spec(&self.inputs).group.accel_limit(&run.cfg.params);
        if a0 > limit * (1.0 + 1e-12) {
            run.limits_exceeded = true;
        }
        Ok(run)
    }
}

/// `operation` of the offshore landing mode.
const LANDING_MODE: i32 = 3;

impl ElektRail {
    /// The landing mode's paper parameters (eom_form, x_br_i applied), checked.
    fn landing_params(&self) -> Result<(Parameters, Option<f64>), String> {
        let mut params = self.params.clone();
        params.eom_form = match self.eom_form {
            1 => EomForm::Consistent,
            2 => EomForm::AsPrinted,
            v => {
                return Err(format!(
                    "eom_form = {v}: allowed 1 (consistent) or 2 (as printed)"
                ))
            }
        };
        params.validate().map_err(|e| fmu_param_error(&e))?;
        Ok((params, (self.x_br_i != 0.0).then_some(self.x_br_i)))
    }

    fn landing_real(&self, vr: u32) -> Option<f64> {
        let l = &self.landing;
        let o = || l.out();
        Some(match vr {
            v if (vr::UAV_X..vr::UAV_X + 9).contains(&v) => l.inputs.uav[(v - vr::UAV_X) as usize],
            v if (vr::NAV_X..vr::NAV_X + 8).contains(&v) => l.inputs.nav[(v - vr::NAV_X) as usize],
            v if (vr::PLATFORM..vr::PLATFORM + 18).contains(&v) => {
                l.inputs.platform[(v - vr::PLATFORM) as usize]
            }
            vr::L_W20 => l.params.w20_m_s,
            vr::L_WIND_FROM => l.params.from_rad,
            vr::L_ORIGIN_HEIGHT => l.params.origin_height_m,
            v if (vr::L_RAIL..vr::L_RAIL + 4).contains(&v) => {
                l.params.rail[(v - vr::L_RAIL) as usize]
            }
            vr::LANDING_CAPTURE_TIME => o().capture_time,
            vr::LANDING_STOP_X => o().stop_x,
            vr::LANDING_FINE_FROM => o().fine_from,
            vr::LANDING_WINDOW_END => o().window_end,
            v if (vr::LANDING_MARGIN..vr::LANDING_MARGIN + MARGIN_KEYS.len() as u32)
                .contains(&v) =>
            {
                o().margins[(v - vr::LANDING_MARGIN) as usize]
            }
            _ => return None,
        })
    }

    fn landing_real_mut(&mut self, vr: u32) -> Option<&mut f64> {
        let l = &mut self.landing;
        Some(match vr {
            v if (vr::UAV_X..vr::UAV_X + 9).contains(&v) => {
                &mut l.inputs.uav[(v - vr::UAV_X) as usize]
            }
            v if (vr::NAV_X..vr::NAV_X + 8).contains(&v) => {
                &mut l.inputs.nav[(v - vr::NAV_X) as usize]
            }
            v if (vr::PLATFORM..vr::PLATFORM + 18).contains(&v) => {
                &mut l.inputs.platform[(v - vr::PLATFORM) as usize]
            }
            vr::L_W20 => &mut l.params.w20_m_s,
            vr::L_WIND_FROM => &mut l.params.from_rad,
            vr::L_ORIGIN_HEIGHT => &mut l.params.origin_height_m,
            v if (vr::L_RAIL..vr::L_RAIL + 4).contains(&v) => {
                &mut l.params.rail[(v - vr::L_RAIL) as usize]
            }
            _ => return None,
        })
    }
}

/// Largest |carriage.v| a valid state may hold, as a multiple of v_sync:
/// generous (the paper's runs stay ≤ 1.0 v_sync), assumed.
const V_STATE_MAX_FACTOR: f64 = 10.0;
/// Margin on the carriage position range a valid state may hold [m], assumed.
const X_STATE_MARGIN: f64 = 1.0;
/// Most phase switches a run can record (six phases + margin).
const MAX_SWITCHES: usize = 16;

impl ElektRail {
    /// Finite values, physical ranges and consistency of a deserialised state.
    fn check_state(&self) -> Result<(), String> {
        let finite = |name: &str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(format!("{name} = {v} is not finite"))
            }
        };
        finite("start_time", self.start_time)?;
        finite("deck.pitch", self.inputs.env.pitch)?;
        finite("deck.accel_along", self.inputs.env.accel_along)?;
        finite("deck.accel_normal", self.inputs.env.accel_normal)?;
        finite("wind.headwind", self.inputs.env.headwind)?;
        finite("motor.force_cmd", self.inputs.motor_force_cmd)?;
        self.landing
            .check()
            .map_err(|e| format!("landing mode: {e}"))?;
        if self.operation == LANDING_MODE && self.run.is_some() {
            return Err("a fixed-schedule run in the landing mode".into());
        }
        for b in [&self.params.bls_acc, &self.params.bls_dec] {
            if b.coefficients.is_some() {
                return Err("cord coefficients are not FMU parameters".into());
            }
        }
        let Some(r) = &self.run else {
            if self.switches_reported != 0 {
                return Err("events reported before initialisation".into());
            }
            return Ok(());
        };
        // The run is what build_run makes of the instance's parameters.
        let p = &r.cfg.params;
        p.validate().map_err(|e| fmu_param_error(&e))?;
        let mut own = self.params.clone();
        own.eom_form = p.eom_form;
        if own != *p || (p.eom_form as i32 + 1) != self.eom_form {
            return Err("the run's parameters differ from the FMU parameters".into());
        }
        if r.cfg.operation as i32 != self.operation {
            return Err(format!(
                "the run's operation {} differs from operation = {}",
                r.cfg.operation as i32, self.operation
            ));
        }
        let tol = Tolerances {
            rtol: self.rtol,
            atol: self.rtol,
            ..Tolerances::default()
        };
        if r.cfg.tol != tol {
            return Err(format!(
                "the run's solver tolerances {:?} are not those of solver.rtol = {}",
                r.cfg.tol, self.rtol
            ));
        }
        let x0 = elektrail_model::run::x_start(p);
        let x_br_i = r.cfg.x_br_i;
        if self.x_br_i != 0.0 && x_br_i != self.x_br_i {
            return Err(format!(
                "the run's x_br_i = {x_br_i} m differs from rail.x_br_i = {} m",
                self.x_br_i
            ));
        }
        if !(x_br_i.is_finite() && x_br_i > x0) {
            return Err(format!("x_br_i = {x_br_i} m is not > x0 = {x0} m"));
        }
        finite("t", r.t)?;
        if r.t < self.start_time {
            return Err(format!(
                "t = {} s before start time {} s",
                r.t, self.start_time
            ));
        }
        let x_hi = x_br_i + cord_reach(p) + X_STATE_MARGIN;
        let (x, v) = (r.y[0], r.y[1]);
        if !(x >= x0 - X_STATE_MARGIN && x <= x_hi) {
            return Err(format!(
                "carriage.x = {x} m outside [{}, {x_hi}] m",
                x0 - X_STATE_MARGIN
            ));
        }
        let v_max = V_STATE_MAX_FACTOR * p.v_sync;
        if v.is_nan() || v.abs() > v_max {
            return Err(format!(
                "carriage.v = {v} m/s outside [-{v_max}, {v_max}] m/s"
            ));
        }
        for (i, w) in r.y[2..].iter().enumerate() {
            finite(&format!("work term {i}"), *w)?;
        }
        if !(r.t_sync_end == f64::INFINITY
            || (r.t_sync_end.is_finite() && r.t_sync_end >= self.start_time))
        {
            return Err(format!("t_sync_end = {} s", r.t_sync_end));
        }
        for (name, m) in [
            ("carriage.peak_accel", r.peak_abs_accel),
            ("impact.energy", r.impact_loss_j),
        ] {
            if !(m.is_finite() && m >= 0.0) {
                return Err(format!("{name} = {m} is not finite and >= 0"));
            }
        }
        if r.switches.is_empty() || r.switches.len() > MAX_SWITCHES {
            return Err(format!("{} phase switches", r.switches.len()));
        }
        let mut t_prev = self.start_time;
        for &(t, _) in &r.switches {
            if !(t.is_finite() && t >= t_prev && t <= r.t) {
                return Err(format!("phase switch at t = {t} s out of order"));
            }
            t_prev = t;
        }
        if r.switches.last().map(|s| s.1) != Some(r.phase) {
            return Err("the last phase switch is not the current phase".into());
        }
        if r.failure.is_some() != (r.phase == RunPhase::Failed) {
            return Err("failure reason and phase disagree".into());
        }
        if r.phase_work.len() >= r.switches.len()
            || r.phase_work
                .iter()
                .any(|(_, w)| w.iter().any(|x| !x.is_finite()))
        {
            return Err("per-phase work log inconsistent or not finite".into());
        }
        if r.caller_captures {
            return Err("caller-decided capture is not an FMU mode".into());
        }
        if self.switches_reported > r.switches.len() {
            return Err("more events reported than happened".into());
        }
        Ok(())
    }
}

/// Largest trolley travel beyond x_br,i: x_bl = 2 e_max b0 (eq. 1) [m].
fn cord_reach(p: &Parameters) -> f64 {
    2.0 * p.e_max * p.bls_dec.b0
}

impl CoSimModel for ElektRail {
    const MODEL_NAME: &'static str = "ElektRail";
    const DESCRIPTION: &'static str = "ElektRail carriage with bungee launch-and-landing boosters (Mueller et al., Energies 2022, 15, 2502): one landing or take-off on the rail, phases switched at events located inside each step";

    fn variables() -> &'static [Variable] {
        VARIABLES
    }

    /// The reference experiment: 0–2.5 s, 10 ms, tolerance 1e-10 (= solver.rtol's start).
    fn default_experiment() -> Option<crate::xml::DefaultExperiment> {
        Some(reference().default_experiment())
    }

    /// The tolerance sets `solver.rtol` (relative and absolute tolerance of the
    /// Dormand–Prince integrator), clamped to its declared range
    /// [`elektrail_model::ode::RTOL_MIN`], 1e-3 with a warning.
    fn set_tolerance(&mut self, tolerance: f64) -> Result<Option<String>, String> {
        let (lo, hi) = (elektrail_model::ode::RTOL_MIN, RTOL_MAX);
        let used = tolerance.clamp(lo, hi);
        self.rtol = used;
        self.invalidate();
        Ok((used != tolerance).then(|| {
            format!("tolerance {tolerance:e} outside solver.rtol's range [{lo:e}, {hi:e}]: solver.rtol = {used:e}")
        }))
    }

    fn uses_tolerance() -> bool {
        true
    }

    fn new(_resource_dir: Option<std::path::PathBuf>) -> Self {
        Self {
            params: Parameters::default(),
            operation: 1,
            eom_form: 1,
            x_br_i: 0.0,
            rtol: 1e-10,
            inputs: Inputs {
                env: Environment::default(),
                motor_external: false,
                motor_force_cmd: 0.0,
            },
            run: None,
            landing: LandingMode::default(),
            start_time: 0.0,
            switches_reported: 0,
            cache: Default::default(),
            init_run: Default::default(),
        }
    }

    fn get_real(&self, vr: u32) -> Result<f64, String> {
        if let Some(x) = self.landing_real(vr) {
            return Ok(x);
        }
        if !(vr::X..=vr::X_BR_I_USED).contains(&vr) {
            return self
                .real_ref(vr)
                .copied()
                .ok_or_else(|| format!("no Real variable with value reference {vr}"));
        }
        let d = self.derived();
        let o = d.o;
        Ok(match vr {
            vr::X => o.x,
            vr::V => o.v,
            vr::A => o.a,
            vr::X_BL => o.x_bl,
            vr::STRAIN => o.strain,
            vr::CORD_FORCE => o.f_e,
            vr::MOTOR_FORCE => o.f_motor,
            vr::PEAK_ACCEL => d.peak,
            vr::IMPACT_LOSS => d.impact,
            vr::X_BR_I_USED => d.x_br_i_used,
            _ => return Err(format!("no Real variable with value reference {vr}")),
        })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        self.invalidate();
        if let Some(slot) = self.landing_real_mut(vr) {
            *slot = value;
            return Ok(());
        }
        let slot = self
            .real_mut(vr)
            .ok_or_else(|| format!("Real variable {vr} cannot be set"))?;
        *slot = value;
        Ok(())
    }

    fn get_integer(&self, vr: u32) -> Result<i32, String> {
        Ok(match vr {
            vr::ACC_N_BL => self.params.bls_acc.n_bl as i32,
            vr::ACC_N_E => self.params.bls_acc.n_e as i32,
            vr::DEC_N_BL => self.params.bls_dec.n_bl as i32,
            vr::DEC_N_E => self.params.bls_dec.n_e as i32,
            vr::EOM_FORM => self.eom_form,
            vr::OPERATION => self.operation,
            vr::PHASE => self.outputs().phase,
            vr::LANDING_RESULT => self.landing.out().result,
            vr::LANDING_FIRST_FAILED => self.landing.out().first_failed,
            _ => return Err(format!("no Integer variable with value reference {vr}")),
        })
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        self.invalidate();
        let as_count = |v: i32| u32::try_from(v).map_err(|_| format!("value {v} must be >= 1"));
        match vr {
            vr::ACC_N_BL => self.params.bls_acc.n_bl = as_count(value)?,
            vr::ACC_N_E => self.params.bls_acc.n_e = as_count(value)?,
            vr::DEC_N_BL => self.params.bls_dec.n_bl = as_count(value)?,
            vr::DEC_N_E => self.params.bls_dec.n_e = as_count(value)?,
            vr::EOM_FORM => self.eom_form = value,
            vr::OPERATION => self.operation = value,
            _ => return Err(format!("Integer variable {vr} cannot be set")),
        }
        Ok(())
    }

    fn get_boolean(&self, vr: u32) -> Result<bool, String> {
        Ok(match vr {
            vr::UAV_ATTACHED => self.outputs().uav_attached,
            vr::LIMITS_EXCEEDED => self.outputs().limits_exceeded,
            vr::MOTOR_EXTERNAL => self.inputs.motor_external,
            vr::NAV_VALID => self.landing.inputs.nav_valid,
            vr::WAVE_OFF => self.landing.out().wave_off,
            vr::LANDING_PLANNED => self.landing.out().planned,
            _ => return Err(format!("no Boolean variable with value reference {vr}")),
        })
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        self.invalidate();
        match vr {
            vr::MOTOR_EXTERNAL => self.inputs.motor_external = value,
            vr::NAV_VALID => self.landing.inputs.nav_valid = value,
            _ => return Err(format!("Boolean variable {vr} cannot be set")),
        }
        Ok(())
    }

    fn enter_initialization(&mut self, start_time: f64) {
        self.start_time = start_time;
        self.invalidate();
    }

    fn exit_initialization(&mut self, start_time: f64) -> Result<(), String> {
        self.cache.set(None);
        if self.operation == LANDING_MODE {
            let (params, x_br_i) = self.landing_params()?;
            *self.init_run.get_mut() = None;
            self.landing.start(&params, x_br_i, self.rtol)?;
            self.start_time = start_time;
            self.run = None;
            self.switches_reported = 0;
            return Ok(());
        }
        // Reuse the run built for reads in Initialization Mode, if any.
        let run = match self.init_run.get_mut().take() {
            Some(Ok(r)) if r.t.to_bits() == start_time.to_bits() => r,
            _ => self.build_run(start_time)?,
        };
        self.start_time = start_time;
        self.params.eom_form = run.cfg.params.eom_form;
        self.run = Some(run);
        self.switches_reported = 0;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.cache.set(None);
        if self.operation == LANDING_MODE {
            let headwind = self.inputs.env.headwind;
            return self.landing.step(t, h, headwind, self.start_time);
        }
        let inputs = self.inputs;
        let run = self.run.as_mut().ok_or("doStep before initialisation")?;
        if !inputs.env.is_finite() || !inputs.motor_force_cmd.is_finite() {
            return Err("non-finite input".into());
        }
        // The layer has checked that t matches its clock within float drift and
        // sets its clock to the master's t + h: advance to exactly that point,
        // so the run's grid is the master's grid and no drift accumulates.
        run.advance(t + h, &inputs).map_err(|e| e.to_string())
    }

    fn serialize(&self) -> Vec<u8> {
        bincode::serialize(self).expect("plain data serialises")
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, String> {
        // The limit bounds every allocation by the buffer size (a corrupted
        // Vec length cannot request gigabytes).
        use bincode::Options;
        let mut m: Self = bincode::options()
            .with_fixint_encoding()
            .allow_trailing_bytes()
            .with_limit(bytes.len() as u64)
            .deserialize(bytes)
            .map_err(|e| format!("FMU state bytes are not an ElektRail state: {e}"))?;
        m.check_state()
            .map_err(|e| format!("FMU state rejected: {e}"))?;
        if m.operation == LANDING_MODE && m.landing.started {
            let (params, x_br_i) = m
                .landing_params()
                .map_err(|e| format!("FMU state rejected: {e}"))?;
            let (rtol, t0) = (m.rtol, m.start_time);
            m.landing
                .replay(&params, x_br_i, rtol, t0)
                .map_err(|e| format!("FMU state rejected: landing mode: {e}"))?;
        }
        Ok(m)
    }

    /// Operations 1 and 2: the run's time is the restored clock (`do_step`
    /// advances it to exactly the layer's new clock t + h) and its startTime
    /// the layer's. Landing mode: the step log against the restored clock
    /// (and startTime).
    fn check_restored_time(&self, time: f64, start_time: f64) -> Result<(), String> {
        if self.operation != LANDING_MODE {
            return match &self.run {
                Some(r)
                    if r.t.to_bits() != time.to_bits()
                        || self.start_time.to_bits() != start_time.to_bits() =>
                {
                    Err(format!(
                        "operation {}: the run is at t = {} s from startTime {} s, the state's clock at {} s from {} s",
                        self.operation,
                        elektrail_model::number::Shown(r.t),
                        elektrail_model::number::Shown(self.start_time),
                        elektrail_model::number::Shown(time),
                        elektrail_model::number::Shown(start_time)
                    ))
                }
                _ => Ok(()),
            };
        }
        if !self.landing.started {
            return Ok(());
        }
        if self.start_time.to_bits() != start_time.to_bits() {
            return Err(format!(
                "landing mode: startTime {} differs from the layer's {start_time}",
                self.start_time
            ));
        }
        self.landing
            .check_times(time, start_time)
            .map_err(|e| format!("landing mode: {e}"))
    }

    /// The configuration (operation, eom_form) is the instance's own: a
    /// take-off state does not load into a landing instance.
    fn check_restore(&self, state: &Self) -> Result<(), String> {
        for (name, mine, theirs) in [
            ("operation", self.operation, state.operation),
            ("eom_form", self.eom_form, state.eom_form),
        ] {
            if mine != theirs {
                return Err(format!(
                    "the state has {name} = {theirs}, this instance {name} = {mine}; set {name} = {theirs} first to restore it"
                ));
            }
        }
        Ok(())
    }

    /// Phase switches since the last call, e.g. `t = 0.3733 s: phase 3 (Synchronisation)`.
    fn drain_events(&mut self) -> Vec<String> {
        let Some(r) = &self.run else {
            return Vec::new();
        };
        let from = self.switches_reported.min(r.switches.len());
        let new = r.switches[from..]
            .iter()
            .map(|&(t, p)| format!("t = {t:.4} s: phase {} ({})", p as i32, phase_name(p)))
            .collect();
        self.switches_reported = r.switches.len();
        new
    }
}

/// Extra HTML for the FMU's documentation/index.html.
pub const DOC_HTML: &str = "<p>One landing (operation = 1) or take-off (operation = 2) of the ElektRail carriage with \
bungee launch-and-landing boosters, after M&uuml;ller, Elhashash &amp; Gollnick, Energies 2022, 15, 2502. \
The physics is the elektrail-model crate; phase switches (target speed, stroke end, sync window, trolley impact, rest) \
are events located inside fmi2DoStep. Inputs deck.pitch, deck.accel_along, deck.accel_normal and wind.headwind default \
to the paper's fixed ground in still air; motor.external/motor.force_cmd let a master command the motor. \
See docs/paper-reproduction.md for where the model and the paper differ.</p>";

/// Reference experiment (`ElektRail_ref.csv`): the paper's landing on fixed
/// ground in still air, 10 ms communication steps. The `wind.headwind` input
/// column (all 0) exercises the input path; tests/fmpy.rs adds a take-off with
/// time-varying inputs.
pub fn reference() -> crate::harness::Experiment {
    use crate::harness::{Experiment, InputTable};
    let (t1, h): (f64, f64) = (2.5, 0.01);
    let n = (t1 / h).round() as usize;
    Experiment {
        start_time: 0.0,
        stop_time: t1,
        step_size: h,
        rel_tolerance: 1e-10,
        start_values: vec![],
        inputs: InputTable {
            names: vec!["wind.headwind".into()],
            rows: (0..=n).map(|i| vec![i as f64 * h, 0.0]).collect(),
        },
        outputs: vec![
            "carriage.x".into(),
            "carriage.v".into(),
            "carriage.a".into(),
            "trolley.x_bl".into(),
            "cord.strain".into(),
            "cord.force".into(),
            "phase".into(),
            "uav.attached".into(),
            "limits.exceeded".into(),
        ],
    }
}

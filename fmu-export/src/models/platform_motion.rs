//! `PlatformMotion`: sea state → floating-platform motion → rail kinematics
//! (`wave-motion`) as an FMI 2.0 Co-Simulation slave. Only the variable
//! mapping lives here; the physics is `wave_motion::PlatformMotion`, built once
//! (on the first read in Initialization Mode, else at
//! `fmi2ExitInitializationMode`) and evaluated with
//! [`PlatformMotion::sample`] at every communication point.
//!
//! The outputs `deck.pitch`, `deck.accel_along` and `deck.accel_normal` have
//! the names, units and sign conventions of ElektRail.fmu's inputs (positive
//! pitch lowers the rail's +along end; accelerations are kinematic, gravity
//! excluded), so a master connects them one to one.
//!
//! `platform.{surge,sway,heave,roll,pitch,yaw}` with `_rate` and `_acc` are
//! the platform's 6-DOF rigid-body motion at its motion reference point
//! ([`wave_motion::RigidMotion`] `disp`/`vel`/`acc`, unchanged): m, m/s,
//! m/s² for surge/sway/heave along x forward, y port, z up (earth-fixed axes
//! along the platform's mean axes; to first order the body axes); rad,
//! rad/s, rad/s² for roll/pitch/yaw, right-handed about x/y/z (small angles):
//! positive roll lowers the starboard side, positive pitch lowers the bow,
//! positive yaw turns the bow to port. These are what the offshore landing
//! evaluates the deck at the carriage from (`elektrail_offshore::deck::DeckPoint`).
//!
//! `sea.landing_seed` S >= 0 draws the phases from
//! [`Seeds::split`]`(S).sea`, the stream `elektrail land --seed S` gives its
//! sea, so a system can bind the landing's sea; `sea.landing_seed_u64` (a
//! String, decimal) does the same for any u64 seed (a campaign's sample
//! seeds, which FMI 2.0's 32-bit Integer cannot hold) and takes precedence
//! when non-empty. `sea.t_start` is the sea's time at the FMU's startTime,
//! [`LandingInputs::t_sea_start_s`](elektrail_offshore::LandingInputs) (`land
//! --t-sea-start`): the FMU samples the sea at `sea.t_start + (t - startTime)`,
//! as the landing samples it at `t_sea_start_s + τ` with its own time τ
//! (`elektrail_offshore::deck::DeckSampler::sea_time`) and ElektRail.fmu's
//! landing mode runs on τ = t - startTime.
//! `platform.viscous_damping_*` set the additional linear damping B_v per DOF
//! through [`PlatformPreset::response_with_damping`] (-1: the preset's value).

use crate::state_bytes::{ByteReader, ByteWriter};
use crate::{CoSimModel, Variable};
use elektrail_offshore::scenario::T_SEA_START_MAX_S;
use elektrail_offshore::Seeds;
use wave_motion::{
    DeckKinematics, Jonswap, PlatformMotion as Motion, PlatformMotionConfig, PlatformPreset,
    RailConfig, Spectrum, WaveError,
};

/// Value references.
pub mod vr {
    pub const HS: u32 = 1;
    pub const TP: u32 = 2;
    pub const GAMMA: u32 = 3;
    pub const HEADING: u32 = 4;
    pub const SEED: u32 = 5;
    pub const N_COMPONENTS: u32 = 6;
    pub const PRESET: u32 = 7;
    pub const RAIL_X: u32 = 8;
    pub const RAIL_Y: u32 = 9;
    pub const RAIL_Z: u32 = 10;
    pub const RAIL_HEADING: u32 = 11;
    pub const LANDING_SEED: u32 = 12;
    /// `platform.viscous_damping_surge` … `_yaw`: `VISCOUS_DAMPING + dof index`.
    pub const VISCOUS_DAMPING: u32 = 13;
    /// `sea.t_start` [s].
    pub const T_SEA_START: u32 = 19;
    /// `sea.landing_seed_u64` (String).
    pub const LANDING_SEED_U64: u32 = 80;
    pub const ETA: u32 = 20;
    pub const HEAVE: u32 = 21;
    pub const ROLL: u32 = 22;
    pub const PITCH: u32 = 23;
    pub const HEAVE_RATE: u32 = 24;
    pub const DISP_X: u32 = 30;
    pub const DISP_Y: u32 = 31;
    pub const DISP_Z: u32 = 32;
    pub const VEL_X: u32 = 33;
    pub const VEL_Y: u32 = 34;
    pub const VEL_Z: u32 = 35;
    pub const ACC_X: u32 = 36;
    pub const ACC_Y: u32 = 37;
    pub const ACC_Z: u32 = 38;
    pub const RAIL_ROLL: u32 = 39;
    pub const RAIL_PITCH_RATE: u32 = 40;
    pub const DECK_PITCH: u32 = 50;
    pub const DECK_ACCEL_ALONG: u32 = 51;
    pub const DECK_ACCEL_LATERAL: u32 = 52;
    pub const DECK_ACCEL_NORMAL: u32 = 53;
    pub const SURGE: u32 = 60;
    pub const SWAY: u32 = 61;
    pub const YAW: u32 = 62;
    pub const SURGE_RATE: u32 = 63;
    pub const SWAY_RATE: u32 = 64;
    pub const ROLL_RATE: u32 = 65;
    pub const PITCH_RATE: u32 = 66;
    pub const YAW_RATE: u32 = 67;
    pub const SURGE_ACC: u32 = 70;
    pub const SWAY_ACC: u32 = 71;
    pub const HEAVE_ACC: u32 = 72;
    pub const ROLL_ACC: u32 = 73;
    pub const PITCH_ACC: u32 = 74;
    pub const YAW_ACC: u32 = 75;
}

macro_rules! par {
    ($name:expr, $vr:expr, $start:expr, $unit:expr, $desc:expr) => {
        Variable::real($name, $vr)
            .parameter()
            .start_real($start)
            .unit($unit)
            .description($desc)
    };
    ($name:expr, $vr:expr, $start:expr, $unit:expr, $min:expr, $max:expr, $desc:expr) => {
        par!($name, $vr, $start, $unit, $desc).min($min).max($max)
    };
}

macro_rules! out {
    ($name:expr, $vr:expr, $unit:expr, $desc:expr) => {
        Variable::real($name, $vr)
            .output()
            .unit($unit)
            .description($desc)
    };
}

// The declared [min, max] is the set the setters and wave-motion's validation
// accept (checked at fmi2ExitInitializationMode, errors name the variable),
// with one documented exception: sea.gamma in (0, 1) is inside [0, 10] but
// rejected (0 selects the DNV rule, else 1 <= gamma <= 10). Hs and Tp are
// open at 0 (min = MIN_POSITIVE); a sea whose spectrum has no energy in the
// frequency band (extreme Hs/Tp) fails at exitInitializationMode, named.
const GT0: f64 = crate::variables::MIN_POSITIVE;

static VARIABLES: &[Variable] = &[
    par!("sea.Hs", vr::HS, 2.5, "m", "Significant wave height Hs of the JONSWAP sea (DNV-RP-C205 3.5.5), > 0").min(GT0),
    par!("sea.Tp", vr::TP, 8.0, "s", "Spectral peak period Tp, > 0").min(GT0),
    par!("sea.gamma", vr::GAMMA, 0.0, "1", 0.0, 10.0, "JONSWAP peak-enhancement factor: 0 = DNV-RP-C205 rule from Tp/sqrt(Hs) (5 / exp(5.75 - 1.15 Tp/sqrt(Hs)) / 1), else 1 <= gamma <= 10 (values in (0, 1) are rejected at exitInitializationMode)"),
    par!("sea.heading", vr::HEADING, 0.0, "rad", -wave_motion::fmath::SIN_COS_MAX_ARG, wave_motion::fmath::SIN_COS_MAX_ARG, "Wave propagation direction relative to the platform x axis (0: waves travel towards +x; long-crested); within +-1e6 rad, the portable sin/cos's accurate range, used as given (not reduced)"),
    Variable::integer("sea.seed", vr::SEED).parameter().start_integer(0).min(0.0).max(2147483647.0).description("RNG seed of the wave phases and frequencies, >= 0 (same seed: bit-identical motion on any machine)"),
    Variable::integer("sea.n_components", vr::N_COMPONENTS).parameter().start_integer(200).min(1.0).max(100000.0).description("Number of wave components, 1 ... 100000"),
    Variable::integer("platform.preset", vr::PRESET).parameter().start_integer(2).min(1.0).max(3.0).description("Platform preset, RAO tables from Capytaine BEM databases: 1 barge (40 m x 40 m box, 4 m draft), 2 OC4 DeepCwind semi-submersible (heave Tn 17.3 s), 3 OC3-Hywind spar; see docs/wave-motion.md"),
    par!("rail.x", vr::RAIL_X, 0.0, "m", "Rail reference point x in platform axes (forward of the motion reference point)"),
    par!("rail.y", vr::RAIL_Y, 0.0, "m", "Rail reference point y in platform axes (to port)"),
    par!("rail.z", vr::RAIL_Z, 0.0, "m", "Rail reference point z in platform axes (up, above the motion reference point)"),
    par!("rail.heading", vr::RAIL_HEADING, 0.0, "rad", -std::f64::consts::TAU, std::f64::consts::TAU, "Rail axis heading on the deck, anticlockwise from platform x, within +-2 pi"),
    Variable::integer("sea.landing_seed", vr::LANDING_SEED).parameter().start_integer(-1).min(-1.0).max(2147483647.0).description("-1 (default): unused, the phases are drawn from sea.seed. S >= 0: the sea of elektrail land --seed S (phases drawn from elektrail_offshore::Seeds::split(S).sea, as the landing draws them; sea.seed is then ignored); ignored when sea.landing_seed_u64 is non-empty"),
    par!("sea.t_start", vr::T_SEA_START, 0.0, "s", 0.0, T_SEA_START_MAX_S, "Sea-state time at the FMU's startTime, 0 ... 1e6 s: the FMU samples the sea at sea.t_start + (t - startTime), the meaning of elektrail land --t-sea-start (LandingInputs t_sea_start_s, the sea's time at the landing's t = 0)"),
    Variable::string("sea.landing_seed_u64", vr::LANDING_SEED_U64).parameter().start_string("").description("Landing seed as a decimal string, 0 ... 18446744073709551615 (the seed column of a campaign's samples.csv; FMI 2.0 Integers stop at 2147483647): non-empty, it takes precedence over sea.landing_seed and sea.seed and draws the phases from elektrail_offshore::Seeds::split(S).sea; empty (default): sea.landing_seed applies"),
    par!("platform.viscous_damping_surge", vr::VISCOUS_DAMPING, -1.0, "N.s/m", -1.0, 1e13, "Additional linear (viscous) damping B_v of surge, added to the BEM radiation damping: [-w^2 (M+A) + i w (B+B_v) + C+K] xi = X; -1 = the preset's value (docs/wave-motion.md), else >= 0"),
    par!("platform.viscous_damping_sway", vr::VISCOUS_DAMPING + 1, -1.0, "N.s/m", -1.0, 1e13, "Additional linear (viscous) damping B_v of sway; -1 = the preset's value, else >= 0"),
    par!("platform.viscous_damping_heave", vr::VISCOUS_DAMPING + 2, -1.0, "N.s/m", -1.0, 1e13, "Additional linear (viscous) damping B_v of heave; -1 = the preset's value, else >= 0"),
    par!("platform.viscous_damping_roll", vr::VISCOUS_DAMPING + 3, -1.0, "N.m.s/rad", -1.0, 1e15, "Additional linear (viscous) damping B_v of roll; -1 = the preset's value, else >= 0"),
    par!("platform.viscous_damping_pitch", vr::VISCOUS_DAMPING + 4, -1.0, "N.m.s/rad", -1.0, 1e15, "Additional linear (viscous) damping B_v of pitch; -1 = the preset's value, else >= 0"),
    par!("platform.viscous_damping_yaw", vr::VISCOUS_DAMPING + 5, -1.0, "N.m.s/rad", -1.0, 1e15, "Additional linear (viscous) damping B_v of yaw; -1 = the preset's value, else >= 0"),
    out!("sea.eta", vr::ETA, "m", "Wave elevation of the undisturbed incident wave at the motion reference point"),
    out!("platform.surge", vr::SURGE, "m", "Platform surge at the motion reference point (x forward; earth-fixed axes along the platform's mean axes, origin at the mean position of the motion reference point, the waterline on the centreline for the presets)"),
    out!("platform.sway", vr::SWAY, "m", "Platform sway at the motion reference point (y to port)"),
    out!("platform.heave", vr::HEAVE, "m", "Platform heave (up)"),
    out!("platform.roll", vr::ROLL, "rad", "Platform roll, right-handed about x (x forward, y port, z up)"),
    out!("platform.pitch", vr::PITCH, "rad", "Platform pitch, right-handed about y (positive lowers the bow)"),
    out!("platform.yaw", vr::YAW, "rad", "Platform yaw, right-handed about z (positive turns the bow to port)"),
    out!("platform.surge_rate", vr::SURGE_RATE, "m/s", "Time derivative of platform.surge"),
    out!("platform.sway_rate", vr::SWAY_RATE, "m/s", "Time derivative of platform.sway"),
    out!("platform.heave_rate", vr::HEAVE_RATE, "m/s", "Platform heave velocity"),
    out!("platform.roll_rate", vr::ROLL_RATE, "rad/s", "Time derivative of platform.roll"),
    out!("platform.pitch_rate", vr::PITCH_RATE, "rad/s", "Time derivative of platform.pitch"),
    out!("platform.yaw_rate", vr::YAW_RATE, "rad/s", "Time derivative of platform.yaw"),
    out!("platform.surge_acc", vr::SURGE_ACC, "m/s2", "Second time derivative of platform.surge (kinematic, gravity excluded)"),
    out!("platform.sway_acc", vr::SWAY_ACC, "m/s2", "Second time derivative of platform.sway (kinematic, gravity excluded)"),
    out!("platform.heave_acc", vr::HEAVE_ACC, "m/s2", "Second time derivative of platform.heave (kinematic, gravity excluded)"),
    out!("platform.roll_acc", vr::ROLL_ACC, "rad/s2", "Second time derivative of platform.roll"),
    out!("platform.pitch_acc", vr::PITCH_ACC, "rad/s2", "Second time derivative of platform.pitch"),
    out!("platform.yaw_acc", vr::YAW_ACC, "rad/s2", "Second time derivative of platform.yaw"),
    out!("rail.disp_x", vr::DISP_X, "m", "Displacement of the rail reference point, x (mean platform axes)"),
    out!("rail.disp_y", vr::DISP_Y, "m", "Displacement of the rail reference point, y"),
    out!("rail.disp_z", vr::DISP_Z, "m", "Displacement of the rail reference point, z (vertical)"),
    out!("rail.vel_x", vr::VEL_X, "m/s", "Velocity of the rail reference point, x"),
    out!("rail.vel_y", vr::VEL_Y, "m/s", "Velocity of the rail reference point, y"),
    out!("rail.vel_z", vr::VEL_Z, "m/s", "Velocity of the rail reference point, z (vertical)"),
    out!("rail.acc_x", vr::ACC_X, "m/s2", "Kinematic acceleration of the rail reference point, x (gravity excluded)"),
    out!("rail.acc_y", vr::ACC_Y, "m/s2", "Kinematic acceleration of the rail reference point, y (gravity excluded)"),
    out!("rail.acc_z", vr::ACC_Z, "m/s2", "Kinematic acceleration of the rail reference point, z (vertical, gravity excluded)"),
    out!("rail.roll", vr::RAIL_ROLL, "rad", "Rail roll about its own axis"),
    out!("rail.pitch_rate", vr::RAIL_PITCH_RATE, "rad/s", "Time derivative of deck.pitch"),
    out!("deck.pitch", vr::DECK_PITCH, "rad", "Rail inclination: right-handed about the rail lateral axis (x forward, z up); positive lowers the +x end (wave-motion convention). Connect to ElektRail deck.pitch"),
    out!("deck.accel_along", vr::DECK_ACCEL_ALONG, "m/s2", "Kinematic acceleration of the rail point along the rail, gravity excluded. Connect to ElektRail deck.accel_along"),
    out!("deck.accel_lateral", vr::DECK_ACCEL_LATERAL, "m/s2", "Kinematic acceleration of the rail point across the rail (to port of the rail axis), gravity excluded"),
    out!("deck.accel_normal", vr::DECK_ACCEL_NORMAL, "m/s2", "Kinematic acceleration of the rail point along the rail normal (up), gravity excluded. Connect to ElektRail deck.accel_normal"),
];

/// The fixed parameters: everything the motion is rebuilt from.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Params {
    hs: f64,
    tp: f64,
    gamma: f64,
    heading: f64,
    seed: i32,
    n_components: i32,
    preset: i32,
    rail: RailConfig,
    /// `sea.landing_seed`: -1 = unused, else the landing seed whose sea stream
    /// ([`Seeds::split`]`(S).sea`) replaces `seed`.
    landing_seed: i32,
    /// `sea.landing_seed_u64`: when set, the landing seed (overrides
    /// `landing_seed` and `seed`).
    landing_seed_u64: Option<u64>,
    /// `sea.t_start`: the sea's time at startTime [s].
    t_sea_start: f64,
    /// `platform.viscous_damping_*` [N/(m/s), N m/(rad/s)]; -1 = the preset's.
    viscous_damping: [f64; 6],
}

/// `platform.viscous_damping_<dof>` in DOF order (surge … yaw).
const DAMPING_NAMES: [&str; 6] = [
    "platform.viscous_damping_surge",
    "platform.viscous_damping_sway",
    "platform.viscous_damping_heave",
    "platform.viscous_damping_roll",
    "platform.viscous_damping_pitch",
    "platform.viscous_damping_yaw",
];

/// The PlatformMotion slave: parameters until initialisation, then the
/// synthesised sea and platform response, sampled at the communication points.
#[derive(Clone, Debug)]
pub struct PlatformMotion {
    p: Params,
    /// Built at exitInitializationMode (None before).
    motion: Option<Motion>,
    /// Time of the current communication point [s] (master time).
    t: f64,
    /// startTime of the experiment [s] (the sea is at `sea.t_start` there).
    start: f64,
    /// `motion.sample(t)` after initialisation (all zero before).
    k: DeckKinematics,
    /// Initialization Mode only: the motion built from the current parameters
    /// and its sample at the start time, so outputs read there are the
    /// calculated initial values (FMI 2.0 InitialUnknowns). Built on the first
    /// get, dropped by every set_*, reused by `exit_initialization`. `Err`:
    /// invalid parameters (outputs read 0; exit_initialization reports the error).
    init: std::cell::RefCell<Option<Result<(Motion, DeckKinematics), String>>>,
}

/// The output `vr` of the kinematics `k`.
fn output(k: &DeckKinematics, vr: u32) -> Result<f64, String> {
    let (m, r) = (&k.motion, &k.rail);
    Ok(match vr {
        vr::ETA => k.eta,
        vr::SURGE => m.disp[0],
        vr::SWAY => m.disp[1],
        vr::HEAVE => m.disp[2],
        vr::ROLL => m.disp[3],
        vr::PITCH => m.disp[4],
        vr::YAW => m.disp[5],
        vr::SURGE_RATE => m.vel[0],
        vr::SWAY_RATE => m.vel[1],
        vr::HEAVE_RATE => m.vel[2],
        vr::ROLL_RATE => m.vel[3],
        vr::PITCH_RATE => m.vel[4],
        vr::YAW_RATE => m.vel[5],
        vr::SURGE_ACC => m.acc[0],
        vr::SWAY_ACC => m.acc[1],
        vr::HEAVE_ACC => m.acc[2],
        vr::ROLL_ACC => m.acc[3],
        vr::PITCH_ACC => m.acc[4],
        vr::YAW_ACC => m.acc[5],
        vr::DISP_X => r.displacement_m[0],
        vr::DISP_Y => r.displacement_m[1],
        vr::DISP_Z => r.displacement_m[2],
        vr::VEL_X => r.velocity_m_s[0],
        vr::VEL_Y => r.velocity_m_s[1],
        vr::VEL_Z => r.velocity_m_s[2],
        vr::ACC_X => r.acceleration_m_s2[0],
        vr::ACC_Y => r.acceleration_m_s2[1],
        vr::ACC_Z => r.acceleration_m_s2[2],
        vr::RAIL_ROLL => r.roll_rad,
        vr::RAIL_PITCH_RATE => r.pitch_rate_rad_s,
        vr::DECK_PITCH => r.pitch_rad,
        vr::DECK_ACCEL_ALONG => r.accel_along,
        vr::DECK_ACCEL_LATERAL => r.accel_lateral,
        vr::DECK_ACCEL_NORMAL => r.accel_normal,
        _ => return Err(format!("no Real variable with value reference {vr}")),
    })
}

/// The FMU variable name of a wave-motion field.
fn fmu_name(field: &str) -> &str {
    match field {
        "hs" => "sea.Hs",
        "tp" => "sea.Tp",
        "gamma" => "sea.gamma",
        "mean_direction_rad" => "sea.heading",
        "n_components" => "sea.n_components",
        "rail_x_m" => "rail.x",
        "rail_y_m" => "rail.y",
        "rail_z_m" => "rail.z",
        "rail_axis_heading_rad" => "rail.heading",
        other => other,
    }
}

/// A wave-motion error in terms of the FMU's variables.
fn wave_error(e: WaveError) -> String {
    match e {
        WaveError::InvalidParameter {
            field,
            value,
            allowed,
        } => {
            let name = fmu_name(field);
            let mut allowed = allowed.replace(field, name);
            if field == "gamma" {
                allowed.push_str(", or 0 for the DNV-RP-C205 rule from Tp/sqrt(Hs)");
            }
            format!("invalid parameter {name} = {value}: allowed {allowed}")
        }
        other => other.to_string(),
    }
}

impl Params {
    /// The landing seed in use: `sea.landing_seed_u64` when set, else
    /// `sea.landing_seed` when >= 0, else none (`sea.seed` draws the phases).
    fn landing_seed(&self) -> Option<u64> {
        self.landing_seed_u64
            .or((self.landing_seed >= 0).then_some(self.landing_seed as u64))
    }

    /// The wave-motion configuration (validates the FMU-level fields; wave-motion
    /// validates the rest in [`Motion::new`]).
    fn config(&self) -> Result<PlatformMotionConfig, String> {
        let preset = match self.preset {
            1 => PlatformPreset::Barge,
            2 => PlatformPreset::SemiSub,
            3 => PlatformPreset::Spar,
            v => {
                return Err(format!(
                "invalid parameter platform.preset = {v}: allowed 1 (barge), 2 (semisub), 3 (spar)"
            ))
            }
        };
        if self.seed < 0 {
            return Err(format!(
                "invalid parameter sea.seed = {}: allowed 0 <= sea.seed <= {}",
                self.seed,
                i32::MAX
            ));
        }
        if self.n_components < 1 {
            return Err(format!(
                "invalid parameter sea.n_components = {}: allowed 1 <= sea.n_components <= 100000",
                self.n_components
            ));
        }
        if self.landing_seed < -1 {
            return Err(format!(
                "invalid parameter sea.landing_seed = {}: allowed -1 (unused) or 0 <= sea.landing_seed <= {}",
                self.landing_seed,
                i32::MAX
            ));
        }
        let t0 = self.t_sea_start;
        if !(t0.is_finite() && (0.0..=T_SEA_START_MAX_S).contains(&t0)) {
            return Err(format!(
                "invalid parameter sea.t_start = {t0}: allowed 0 <= sea.t_start <= {T_SEA_START_MAX_S:e} s"
            ));
        }
        // the phases: sea.seed, or the sea stream of the landing seed exactly
        // as elektrail_offshore's landing draws it
        let seed = match self.landing_seed() {
            Some(s) => Seeds::split(s).sea,
            None => self.seed as u64,
        };
        let mut cfg =
            PlatformMotionConfig::preset(self.hs, self.tp, preset, seed).map_err(wave_error)?;
        // additional viscous damping: -1 keeps the preset's value per DOF
        if self.viscous_damping != [-1.0; 6] {
            let db = preset
                .hydro_db()
                .ok_or("platform.preset has no hydrodynamic database")?;
            let mut b_v = db.viscous_damping;
            for (j, &b) in self.viscous_damping.iter().enumerate() {
                if b == -1.0 {
                    continue;
                }
                if !(b.is_finite() && b >= 0.0) {
                    return Err(format!(
                        "invalid parameter {} = {b}: allowed -1 (the preset's value) or >= 0",
                        DAMPING_NAMES[j]
                    ));
                }
                b_v[j] = b;
            }
            cfg.response = preset.response_with_damping(&b_v).map_err(wave_error)?;
        }
        if self.gamma != 0.0 {
            cfg.sea.spectrum = Spectrum::Jonswap(
                Jonswap::with_gamma(self.hs, self.tp, self.gamma).map_err(wave_error)?,
            );
        }
        cfg.sea.mean_direction_rad = self.heading;
        cfg.synthesis.n_components = self.n_components as usize;
        cfg.rail = self.rail;
        Ok(cfg)
    }

    fn build(&self) -> Result<Motion, String> {
        Motion::new(self.config()?).map_err(wave_error)
    }
}

impl PlatformMotion {
    /// The sea's time at master time `t` [s]: `sea.t_start + (t - startTime)`,
    /// as the landing's `t_sea_start_s + τ`.
    fn sea_time(&self, t: f64) -> f64 {
        self.p.t_sea_start + (t - self.start)
    }

    /// The wave-motion model in use (after initialisation).
    pub fn motion(&self) -> Option<&Motion> {
        self.motion.as_ref()
    }

    /// The kinematics the outputs read: after initialisation the current
    /// sample, in Initialization Mode the (lazily built) sample at the start time.
    fn with_kinematics<R>(&self, f: impl FnOnce(&DeckKinematics) -> R) -> R {
        if self.motion.is_some() {
            return f(&self.k);
        }
        let mut slot = self.init.borrow_mut();
        let built = slot.get_or_insert_with(|| {
            let m = self.p.build()?;
            let k = m.sample(self.sea_time(self.t));
            Ok((m, k))
        });
        match built {
            Ok((_, k)) => f(k),
            Err(_) => f(&DeckKinematics::default()),
        }
    }

    fn real_param(&mut self, vr: u32) -> Option<&mut f64> {
        Some(match vr {
            vr::HS => &mut self.p.hs,
            vr::TP => &mut self.p.tp,
            vr::GAMMA => &mut self.p.gamma,
            vr::HEADING => &mut self.p.heading,
            vr::RAIL_X => &mut self.p.rail.x_m,
            vr::RAIL_Y => &mut self.p.rail.y_m,
            vr::RAIL_Z => &mut self.p.rail.z_m,
            vr::RAIL_HEADING => &mut self.p.rail.axis_heading_rad,
            vr::T_SEA_START => &mut self.p.t_sea_start,
            v if (vr::VISCOUS_DAMPING..vr::VISCOUS_DAMPING + 6).contains(&v) => {
                &mut self.p.viscous_damping[(v - vr::VISCOUS_DAMPING) as usize]
            }
            _ => return None,
        })
    }
}

impl CoSimModel for PlatformMotion {
    const MODEL_NAME: &'static str = "PlatformMotion";
    const DESCRIPTION: &'static str = "Floating-platform motion in a seeded JONSWAP sea (DNV-RP-C205) and the kinematics of a rail on its deck, outputs named like ElektRail's deck.* inputs";

    fn variables() -> &'static [Variable] {
        VARIABLES
    }

    /// The reference experiment: 0–60 s, 0.1 s. The motion is a sum of
    /// harmonics evaluated in closed form, so no tolerance applies.
    fn default_experiment() -> Option<crate::xml::DefaultExperiment> {
        Some(reference().default_experiment())
    }

    fn new(_resource_dir: Option<std::path::PathBuf>) -> Self {
        Self {
            p: Params {
                hs: 2.5,
                tp: 8.0,
                gamma: 0.0,
                heading: 0.0,
                seed: 0,
                n_components: 200,
                preset: 2,
                rail: RailConfig::default(),
                landing_seed: -1,
                landing_seed_u64: None,
                t_sea_start: 0.0,
                viscous_damping: [-1.0; 6],
            },
            motion: None,
            t: 0.0,
            start: 0.0,
            k: DeckKinematics::default(),
            init: Default::default(),
        }
    }

    fn get_real(&self, vr: u32) -> Result<f64, String> {
        let p = &self.p;
        Ok(match vr {
            vr::HS => p.hs,
            vr::TP => p.tp,
            vr::GAMMA => p.gamma,
            vr::HEADING => p.heading,
            vr::RAIL_X => p.rail.x_m,
            vr::RAIL_Y => p.rail.y_m,
            vr::RAIL_Z => p.rail.z_m,
            vr::RAIL_HEADING => p.rail.axis_heading_rad,
            vr::T_SEA_START => p.t_sea_start,
            v if (vr::VISCOUS_DAMPING..vr::VISCOUS_DAMPING + 6).contains(&v) => {
                p.viscous_damping[(v - vr::VISCOUS_DAMPING) as usize]
            }
            _ => return self.with_kinematics(|k| output(k, vr)),
        })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        *self.init.get_mut() = None;
        let slot = self
            .real_param(vr)
            .ok_or_else(|| format!("Real variable {vr} cannot be set"))?;
        *slot = value;
        Ok(())
    }

    fn get_integer(&self, vr: u32) -> Result<i32, String> {
        Ok(match vr {
            vr::SEED => self.p.seed,
            vr::N_COMPONENTS => self.p.n_components,
            vr::PRESET => self.p.preset,
            vr::LANDING_SEED => self.p.landing_seed,
            _ => return Err(format!("no Integer variable with value reference {vr}")),
        })
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        *self.init.get_mut() = None;
        match vr {
            vr::SEED => self.p.seed = value,
            vr::N_COMPONENTS => self.p.n_components = value,
            vr::PRESET => self.p.preset = value,
            vr::LANDING_SEED => self.p.landing_seed = value,
            _ => return Err(format!("Integer variable {vr} cannot be set")),
        }
        Ok(())
    }

    fn get_string(&self, vr: u32) -> Result<String, String> {
        match vr {
            vr::LANDING_SEED_U64 => Ok(super::seed_u64_text(self.p.landing_seed_u64)),
            _ => Err(format!("no String variable with value reference {vr}")),
        }
    }

    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), String> {
        *self.init.get_mut() = None;
        match vr {
            vr::LANDING_SEED_U64 => {
                self.p.landing_seed_u64 = super::parse_seed_u64("sea.landing_seed_u64", value)?
            }
            _ => return Err(format!("String variable {vr} cannot be set")),
        }
        Ok(())
    }

    fn enter_initialization(&mut self, start_time: f64) {
        self.t = start_time;
        self.start = start_time;
        *self.init.get_mut() = None;
    }

    fn exit_initialization(&mut self, start_time: f64) -> Result<(), String> {
        // Reuse the motion built for reads in Initialization Mode, if any.
        let (motion, k) = match self.init.get_mut().take() {
            Some(Ok(built))
                if self.t.to_bits() == start_time.to_bits()
                    && self.start.to_bits() == start_time.to_bits() =>
            {
                built
            }
            _ => {
                self.start = start_time;
                let m = self.p.build()?;
                let k = m.sample(self.sea_time(start_time));
                (m, k)
            }
        };
        self.t = start_time;
        self.start = start_time;
        self.k = k;
        self.motion = Some(motion);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let motion = self.motion.as_ref().ok_or("doStep before initialisation")?;
        // Outputs at the communication point t + h (the master's clock).
        self.t = t + h;
        self.k = motion.sample(self.p.t_sea_start + (self.t - self.start));
        Ok(())
    }

    /// After initialisation the sampled time is the layer's clock and the
    /// start time its startTime (the outputs are the motion at that time).
    fn check_restored_time(&self, time: f64, start_time: f64) -> Result<(), String> {
        if self.motion.is_some()
            && (self.t.to_bits() != time.to_bits() || self.start.to_bits() != start_time.to_bits())
        {
            return Err(format!(
                "PlatformMotion state: sampled at t = {} from startTime {}, the state's time is {time} from {start_time}",
                self.t, self.start
            ));
        }
        Ok(())
    }

    /// Parameters + time: the motion is a deterministic function of the
    /// parameters, so deserialising rebuilds it and re-samples at `t`.
    fn serialize(&self) -> Vec<u8> {
        let p = &self.p;
        let mut w = ByteWriter::new();
        w.u32(STATE_VERSION);
        for x in [
            p.hs,
            p.tp,
            p.gamma,
            p.heading,
            p.rail.x_m,
            p.rail.y_m,
            p.rail.z_m,
            p.rail.axis_heading_rad,
        ]
        .into_iter()
        .chain(p.viscous_damping)
        .chain([p.t_sea_start])
        {
            w.f64(x);
        }
        w.i32(p.seed)
            .i32(p.n_components)
            .i32(p.preset)
            .i32(p.landing_seed);
        w.bool(p.landing_seed_u64.is_some())
            .u64(p.landing_seed_u64.unwrap_or(0));
        w.bool(self.motion.is_some()).f64(self.t).f64(self.start);
        w.finish()
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, String> {
        let mut r = ByteReader::new(bytes);
        let v = r.u32()?;
        if v != STATE_VERSION {
            return Err(format!(
                "PlatformMotion state version {v}, expected {STATE_VERSION}"
            ));
        }
        let mut f = [0.0; 15];
        for x in &mut f {
            *x = r.f64()?;
        }
        let p = Params {
            hs: f[0],
            tp: f[1],
            gamma: f[2],
            heading: f[3],
            rail: RailConfig {
                x_m: f[4],
                y_m: f[5],
                z_m: f[6],
                axis_heading_rad: f[7],
            },
            viscous_damping: [f[8], f[9], f[10], f[11], f[12], f[13]],
            t_sea_start: f[14],
            seed: r.i32()?,
            n_components: r.i32()?,
            preset: r.i32()?,
            landing_seed: r.i32()?,
            landing_seed_u64: {
                let set = r.bool()?;
                let s = r.u64()?;
                set.then_some(s)
            },
        };
        let initialized = r.bool()?;
        let t = r.f64()?;
        let start = r.f64()?;
        r.finish()?;
        if !(t.is_finite() && start.is_finite()) {
            return Err(format!(
                "PlatformMotion state: non-finite time {t} or start time {start}"
            ));
        }
        let mut m = Self {
            p,
            motion: None,
            t,
            start,
            k: DeckKinematics::default(),
            init: Default::default(),
        };
        if initialized {
            let motion = p
                .build()
                .map_err(|e| format!("FMU state holds invalid parameters: {e}"))?;
            m.k = motion.sample(m.sea_time(t));
            m.motion = Some(motion);
        }
        Ok(m)
    }
}

/// 2: with `sea.landing_seed` and `platform.viscous_damping_*`; 3: with
/// `sea.t_start`, `sea.landing_seed_u64` and the start time.
const STATE_VERSION: u32 = 3;

/// Extra HTML for the FMU's documentation/index.html.
pub const DOC_HTML: &str = "<p>Motion of a floating platform in a long-crested JONSWAP sea (DNV-RP-C205 &sect;3.5.5, \
seeded random-phase synthesis, bit-for-bit reproducible from <code>sea.seed</code>) and the kinematics of a rail on its deck, \
from the wave-motion crate. <code>platform.preset</code>: 1 barge (40 m x 40 m x 4 m box), 2 semi-submersible (OC4 DeepCwind), 3 spar (OC3-Hywind); \
RAO tables formed from Capytaine BEM hydrodynamic databases with the reports' mass, mooring and viscous damping, see docs/wave-motion.md. The motion is built at fmi2ExitInitializationMode (invalid parameters are \
reported there, naming the variable and its range) and evaluated exactly at every communication point; the FMU has no inputs. \
Outputs <code>deck.pitch</code>, <code>deck.accel_along</code>, <code>deck.accel_normal</code> connect one to one to \
ElektRail.fmu's inputs of the same names: positive pitch lowers the rail's +x end, accelerations are kinematic (gravity excluded), \
taken at the rail reference point (<code>rail.x</code>, <code>rail.y</code>, <code>rail.z</code>). Outputs read in \
initialization mode are the motion at the start time (0 if the parameters are invalid).</p>\
<p>Outputs <code>platform.surge</code> &hellip; <code>platform.yaw</code> with <code>_rate</code> and <code>_acc</code>: the platform's rigid-body \
motion at its motion reference point (waterline, centreline), x forward, y port, z up, roll/pitch/yaw right-handed about x/y/z \
(positive pitch lowers the bow, positive yaw turns the bow to port), small-angle linear model. \
<code>sea.landing_seed</code> = S &gt;= 0 draws the wave phases as <code>elektrail land --seed S</code> does \
(<code>Seeds::split(S).sea</code>; <code>sea.seed</code> is then ignored). <code>platform.viscous_damping_surge</code> &hellip; \
<code>_yaw</code>: additional linear damping B_v [N/(m/s), N m/(rad/s)] in [&minus;&omega;&sup2;(M+A) + i&omega;(B+B_v) + C+K] &xi; = X; \
&minus;1 keeps the preset's value (docs/wave-motion.md).</p>";

/// Reference experiment (`PlatformMotion_ref.csv`): the default parameters
/// (Hs 2.5 m, Tp 8 s, semi-submersible, seed 0, rail at the motion reference
/// point), 60 s at 0.1 s.
pub fn reference() -> crate::harness::Experiment {
    use crate::harness::{Experiment, InputTable};
    // Default start values only: `_ref.opt` carries no start values, so a
    // master following the Reference-FMUs convention simulates the defaults
    // (issue 7: the file once came from Hs 2.5 m, seed 11, rail at (20, 0, 15) m).
    Experiment {
        start_time: 0.0,
        stop_time: 60.0,
        step_size: 0.1,
        rel_tolerance: 1e-6,
        start_values: vec![],
        inputs: InputTable {
            names: vec![],
            rows: vec![],
        },
        outputs: vec![
            "sea.eta".into(),
            "platform.heave".into(),
            "platform.roll".into(),
            "platform.pitch".into(),
            "rail.disp_z".into(),
            "rail.vel_z".into(),
            "rail.acc_z".into(),
            "deck.pitch".into(),
            "deck.accel_along".into(),
            "deck.accel_normal".into(),
        ],
    }
}

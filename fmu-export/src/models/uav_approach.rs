//! `UavApproach`: the AP3-like aircraft's final approach (autopilot, wind with
//! shear and Dryden turbulence, navigation sensor with noise and latency,
//! initial dispersion; seeded) as an FMI 2.0 Co-Simulation slave. Only the
//! variable mapping lives here: the aircraft is started by
//! [`elektrail_offshore::approach::start`] and stepped by
//! [`elektrail_offshore::approach::advance_aircraft`], the functions
//! `elektrail land` (`elektrail_offshore::land`) calls, from the landing's
//! [`LandingInputs`] with the same seed split ([`Seeds::split`]). The
//! aircraft steps on the landing's own grid ([`Coupling::step_at`], the rule
//! `land` steps on, with the step schedule a landing-mode ElektRail outputs
//! as the `landing.*` inputs), whatever the communication step; its outputs
//! equal the landing's aircraft bit for bit at every grid point until the
//! window opens, and are interpolated between grid points
//! (tests/uav_approach.rs, docs/fmi-layer.md).
//!
//! Frame A (elektrail-aircraft): inertial, origin at the mean interface
//! point of the capture zone, x along the rail in the landing direction, y to
//! port, z up. `wind.headwind` is the headwind at frame A's origin, for
//! ElektRail.fmu's `wind.headwind` (the landing evaluates it at the moving
//! interface point; the difference is the shear over the deck's heave).
//!
//! FMU state: the parameters and the log of every doStep (t, h, inputs);
//! deserialising replays it through the same functions, which is exact
//! because the aircraft, wind and sensor are deterministic functions of the
//! seed and the inputs (elektrail-aircraft's types are not serde types).

use crate::models::elektrail_landing::SCHEDULE_NOT_YET;
use crate::state_bytes::{ByteReader, ByteWriter};
use crate::{CoSimModel, Variable};
use elektrail_aircraft::{
    Aircraft, DispersionSigma, DrydenConfig, FlightMode, NavConfig, NavSensor, Wind, WindConfig,
};
use elektrail_offshore::{approach, Coupling, LandingInputs, Seeds, StepSchedule};
use nalgebra::Vector3;

/// Value references.
pub mod vr {
    pub const SEED: u32 = 1;
    pub const DISTANCE: u32 = 2;
    pub const W20: u32 = 3;
    pub const WIND_FROM: u32 = 4;
    pub const TURBULENCE: u32 = 5;
    pub const SIGMA_W: u32 = 6;
    pub const ORIGIN_HEIGHT: u32 = 7;
    pub const DT_MAX: u32 = 8;
    pub const DISP_X: u32 = 9;
    pub const DISP_Y: u32 = 10;
    pub const DISP_Z: u32 = 11;
    pub const DISP_SPEED: u32 = 12;
    pub const DISP_HEADING: u32 = 13;
    pub const NAV_SIGMA_POS_H: u32 = 14;
    pub const NAV_SIGMA_POS_V: u32 = 15;
    pub const NAV_SIGMA_VEL: u32 = 16;
    pub const NAV_LATENCY: u32 = 17;
    pub const NAV_RATE: u32 = 18;
    pub const NAV_SIGMA_YAW: u32 = 19;
    pub const F_X: u32 = 20;
    pub const F_Y: u32 = 21;
    pub const F_Z: u32 = 22;
    pub const WAVE_OFF: u32 = 23;
    pub const PLANNED: u32 = 24;
    pub const FINE_FROM: u32 = 25;
    pub const WINDOW_END: u32 = 26;
    pub const X: u32 = 40;
    pub const Y: u32 = 41;
    pub const Z: u32 = 42;
    pub const VX: u32 = 43;
    pub const VY: u32 = 44;
    pub const VZ: u32 = 45;
    pub const ROLL: u32 = 46;
    pub const PITCH: u32 = 47;
    pub const YAW: u32 = 48;
    pub const AIRSPEED: u32 = 49;
    pub const ALPHA: u32 = 50;
    pub const MODE: u32 = 51;
    pub const NAV_VALID: u32 = 60;
    pub const NAV_X: u32 = 61;
    pub const NAV_Y: u32 = 62;
    pub const NAV_Z: u32 = 63;
    pub const NAV_VX: u32 = 64;
    pub const NAV_VY: u32 = 65;
    pub const NAV_VZ: u32 = 66;
    pub const NAV_T: u32 = 67;
    pub const NAV_YAW: u32 = 68;
    pub const HEADWIND: u32 = 70;
    pub const WIND_X: u32 = 71;
    pub const WIND_Y: u32 = 72;
    pub const WIND_Z: u32 = 73;
    /// `seed_u64` (String).
    pub const SEED_U64: u32 = 80;
}

/// Largest component of the tether force input [N] (elektrail-aircraft
/// accepts |f_ext| ≤ 1e6 N).
const F_MAX: f64 = 5e5;
/// Most doStep calls an instance records (its FMU state replays them):
/// 500,000 × 56 bytes ≈ 28 MB; further calls are an error, named.
const MAX_STEPS: usize = 500_000;

macro_rules! out {
    ($name:expr, $vr:expr, $unit:expr, $desc:expr) => {
        Variable::real($name, $vr)
            .output()
            .unit($unit)
            .depends_on(&[])
            .description($desc)
    };
}

static VARIABLES: &[Variable] = &[
    Variable::integer("seed", vr::SEED).parameter().start_integer(11).min(0.0).max(2147483647.0).description("Landing seed, as elektrail land --seed (default 11): split into the turbulence, navigation-noise and initial-dispersion streams exactly as the landing does (elektrail_offshore::Seeds::split); ignored when seed_u64 is non-empty"),
    Variable::string("seed_u64", vr::SEED_U64).parameter().start_string("").description("Landing seed as a decimal string, 0 ... 18446744073709551615 (the seed column of a campaign's samples.csv; FMI 2.0 Integers stop at 2147483647): non-empty, it takes precedence over the Integer seed; empty (default): seed applies"),
    Variable::real("approach.distance", vr::DISTANCE).parameter().start_real(200.0).unit("m").min(30.0).max(5000.0).description("Initial distance before the capture point, 30 ... 5000 m (landing default 200 m)"),
    Variable::real("wind.w20", vr::W20).parameter().start_real(0.0).unit("m/s").min(0.0).max(40.0).description("Mean wind speed at 20 ft, 0 ... 40 m/s (elektrail land --wind; --headwind H is w20 = |H|, wind.from = 0 or pi)"),
    Variable::real("wind.from", vr::WIND_FROM).parameter().start_real(0.0).unit("rad").min(-10.0).max(10.0).description("Direction the wind comes from relative to the rail: 0 = headwind, pi/2 = from the left (port)"),
    Variable::boolean("wind.turbulence", vr::TURBULENCE).parameter().start_boolean(false).description("Dryden turbulence (MIL-HDBK-1797 low altitude), as elektrail land --turbulence"),
    Variable::real("wind.sigma_w", vr::SIGMA_W).parameter().start_real(0.0).unit("m/s").min(0.0).max(10.0).description("Vertical turbulence intensity sigma_w, 0 ... 10 m/s; 0 = 0.1 W20 (the MIL-HDBK-1797 rule, elektrail land without --sigma-w)"),
    Variable::real("wind.origin_height", vr::ORIGIN_HEIGHT).parameter().start_real(10.0).unit("m").min(0.5).max(200.0).description("Height of frame A's origin (the mean interface point) above the ground or sea, 0.5 ... 200 m, for the shear profile and the Dryden scales: 10 m on fixed ground (elektrail land without a sea); with a sea set rail.z + interface height (15 + 1 m by default), as the landing does"),
    Variable::real("solver.dt_max", vr::DT_MAX).parameter().start_real(0.08).unit("s").min(1e-4).max(0.1).description("The aircraft's step on the approach, 1e-4 ... 0.1 s (the landing's coupling.dt_approach_s, 0.08 s): the aircraft steps on the landing's own grid (elektrail_offshore::Coupling::step_at with the landing.* inputs; 0.02 s once planned, 0.005 s in the window, 0.05 s after it), independent of the communication step; outputs between grid points are interpolated"),
    Variable::real("approach.dispersion.x", vr::DISP_X).parameter().start_real(5.0).unit("m").min(0.0).max(250.0).description("sigma of the initial along-track offset, 0 ... 250 m (LandingInputs approach.dispersion.x_m; landing default 5 m, assumed)"),
    Variable::real("approach.dispersion.y", vr::DISP_Y).parameter().start_real(2.0).unit("m").min(0.0).max(25.0).description("sigma of the initial cross-track offset, 0 ... 25 m (approach.dispersion.y_m; default 2 m, assumed)"),
    Variable::real("approach.dispersion.z", vr::DISP_Z).parameter().start_real(1.0).unit("m").min(0.0).max(12.5).description("sigma of the initial height offset, 0 ... 12.5 m (approach.dispersion.z_m; default 1 m, assumed)"),
    Variable::real("approach.dispersion.speed", vr::DISP_SPEED).parameter().start_real(1.0).unit("m/s").min(0.0).max(2.0).description("sigma of the initial airspeed offset, 0 ... 2 m/s (approach.dispersion.speed_m_s; default 1 m/s, assumed)"),
    Variable::real("approach.dispersion.heading", vr::DISP_HEADING).parameter().start_real(3f64.to_radians()).unit("rad").min(0.0).max(0.125).description("sigma of the initial heading offset, 0 ... 0.125 rad (approach.dispersion.heading_rad; default 3 deg, assumed)"),
    Variable::real("nav.sigma_pos_h", vr::NAV_SIGMA_POS_H).parameter().start_real(0.02).unit("m").min(0.0).max(10.0).description("Navigation noise: sigma of each horizontal position component, 0 ... 10 m (LandingInputs nav.sigma_pos_h_m; default 0.02 m, assumed)"),
    Variable::real("nav.sigma_pos_v", vr::NAV_SIGMA_POS_V).parameter().start_real(0.03).unit("m").min(0.0).max(10.0).description("Navigation noise: sigma of the vertical position, 0 ... 10 m (nav.sigma_pos_v_m; default 0.03 m, assumed)"),
    Variable::real("nav.sigma_vel", vr::NAV_SIGMA_VEL).parameter().start_real(0.05).unit("m/s").min(0.0).max(10.0).description("Navigation noise: sigma of each velocity component, 0 ... 10 m/s (nav.sigma_vel_m_s; default 0.05 m/s, assumed)"),
    Variable::real("nav.latency", vr::NAV_LATENCY).parameter().start_real(0.05).unit("s").min(0.0).max(2.0).description("Navigation latency from sampling to availability, 0 ... 2 s (nav.latency_s; default 0.05 s, assumed)"),
    Variable::real("nav.rate", vr::NAV_RATE).parameter().start_real(20.0).unit("Hz").min(1.0).max(1000.0).description("Navigation sampling rate, 1 ... 1000 Hz (nav.rate_hz; default 20 Hz, assumed)"),
    Variable::real("nav.sigma_yaw", vr::NAV_SIGMA_YAW).parameter().start_real(0.0087).unit("rad").min(0.0).max(1.0).description("Navigation noise: sigma of the measured heading, 0 ... 1 rad (nav.sigma_yaw_rad; default 0.0087 rad = 0.5 deg, assumed)"),
    Variable::real("tether.force_x", vr::F_X).input().start_real(0.0).unit("N").min(-F_MAX).max(F_MAX).description("External (tether) force on the aircraft, frame A x, held over the communication step"),
    Variable::real("tether.force_y", vr::F_Y).input().start_real(0.0).unit("N").min(-F_MAX).max(F_MAX).description("External (tether) force on the aircraft, frame A y (port)"),
    Variable::real("tether.force_z", vr::F_Z).input().start_real(0.0).unit("N").min(-F_MAX).max(F_MAX).description("External (tether) force on the aircraft, frame A z (up)"),
    Variable::boolean("wave_off", vr::WAVE_OFF).input().start_boolean(false).description("Go around: once true at the start of a communication step, the autopilot leaves the approach from its next grid point and climbs holding the airspeed (latched; the landing commands it when the window closes without capture)"),
    Variable::boolean("landing.planned", vr::PLANNED).input().start_boolean(false).description("The landing's step schedule: the release has been planned (steps of 0.02 s from the next grid point). Connect from ElektRail landing.planned; unconnected, the aircraft keeps the approach step solver.dt_max"),
    Variable::real("landing.fine_from", vr::FINE_FROM).input().start_real(SCHEDULE_NOT_YET).unit("s").min(-1e9).max(SCHEDULE_NOT_YET).description("The landing's step schedule: master time of the first fine (0.005 s) step, 1e300 = not yet known. Connect from ElektRail landing.fine_from"),
    Variable::real("landing.window_end", vr::WINDOW_END).input().start_real(SCHEDULE_NOT_YET).unit("s").min(-1e9).max(SCHEDULE_NOT_YET).description("The landing's step schedule: master time the synchronisation window ends (0.05 s steps after it), 1e300 = not yet known. Connect from ElektRail landing.window_end"),
    out!("uav.x", vr::X, "m", "Aircraft position, frame A x (negative before the capture point)"),
    out!("uav.y", vr::Y, "m", "Aircraft position, frame A y (port)"),
    out!("uav.z", vr::Z, "m", "Aircraft position, frame A z (up, 0 = the mean interface point)"),
    out!("uav.vx", vr::VX, "m/s", "Aircraft ground velocity, frame A x"),
    out!("uav.vy", vr::VY, "m/s", "Aircraft ground velocity, frame A y"),
    out!("uav.vz", vr::VZ, "m/s", "Aircraft ground velocity, frame A z (up)"),
    out!("uav.roll", vr::ROLL, "rad", "Roll attitude (> 0 right wing down)"),
    out!("uav.pitch", vr::PITCH, "rad", "Pitch attitude (> 0 nose up)"),
    out!("uav.yaw", vr::YAW, "rad", "Yaw (> 0 nose left of +x)"),
    out!("uav.airspeed", vr::AIRSPEED, "m/s", "True airspeed"),
    out!("uav.alpha", vr::ALPHA, "rad", "Angle of attack"),
    Variable::integer("uav.mode", vr::MODE).output().depends_on(&[]).description("Autopilot mode: 1 approach, 2 flare, 3 wave-off, 4 climb-out"),
    Variable::boolean("nav.valid", vr::NAV_VALID).output().depends_on(&[]).description("A navigation measurement is available (false until the first one has passed the latency)"),
    out!("nav.x", vr::NAV_X, "m", "Measured position, frame A x: the latest available measurement extrapolated over its age with its velocity (as the landing's synchronisation uses it); 0 while nav.valid is false"),
    out!("nav.y", vr::NAV_Y, "m", "Measured position, frame A y (extrapolated)"),
    out!("nav.z", vr::NAV_Z, "m", "Measured position, frame A z (extrapolated)"),
    out!("nav.vx", vr::NAV_VX, "m/s", "Measured ground velocity, frame A x"),
    out!("nav.vy", vr::NAV_VY, "m/s", "Measured ground velocity, frame A y"),
    out!("nav.vz", vr::NAV_VZ, "m/s", "Measured ground velocity, frame A z"),
    out!("nav.yaw", vr::NAV_YAW, "rad", "Measured heading of the latest available measurement (true yaw + noise nav.sigma_yaw, not extrapolated; as the landing's yaw actuator uses it); 0 while nav.valid is false"),
    out!("nav.t_sample", vr::NAV_T, "s", "Time the latest available measurement was taken (master time)"),
    out!("wind.headwind", vr::HEADWIND, "m/s", "Headwind at frame A's origin (the mean interface point): minus the air velocity's x. Connect to ElektRail wind.headwind"),
    out!("wind.u_x", vr::WIND_X, "m/s", "Air velocity at the aircraft, frame A x (mean + turbulence + gust)"),
    out!("wind.u_y", vr::WIND_Y, "m/s", "Air velocity at the aircraft, frame A y"),
    out!("wind.u_z", vr::WIND_Z, "m/s", "Air velocity at the aircraft, frame A z"),
];

/// The fixed parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// `seed` (Integer).
    pub seed: i32,
    /// `seed_u64` (String): when set, the landing seed (overrides `seed`).
    pub seed_u64: Option<u64>,
    pub distance_m: f64,
    pub w20_m_s: f64,
    pub from_rad: f64,
    pub turbulence: bool,
    pub sigma_w_m_s: f64,
    pub origin_height_m: f64,
    pub dt_max_s: f64,
    /// σ of the initial dispersion (the landing's `approach.dispersion`).
    pub dispersion: DispersionSigma,
    /// The navigation sensor (the landing's `nav`).
    pub nav: NavConfig,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            seed: 11,
            seed_u64: None,
            distance_m: 200.0,
            w20_m_s: 0.0,
            from_rad: 0.0,
            turbulence: false,
            sigma_w_m_s: 0.0,
            origin_height_m: 10.0,
            dt_max_s: 0.08,
            dispersion: LandingInputs::default().approach.dispersion,
            nav: LandingInputs::default().nav,
        }
    }
}

impl Params {
    /// The landing seed in use: `seed_u64` when set, else `seed`.
    pub fn landing_seed(&self) -> u64 {
        self.seed_u64.unwrap_or(self.seed as u64)
    }

    /// The landing inputs these parameters stand for (every other field at
    /// the landing's default; no sea: the height reference is
    /// `wind.origin_height`).
    pub fn landing_inputs(&self) -> LandingInputs {
        let mut inp = LandingInputs::default();
        inp.approach.distance_m = self.distance_m;
        inp.approach.dispersion = self.dispersion;
        inp.nav = self.nav;
        let mut w = WindConfig::steady(self.w20_m_s, self.from_rad);
        w.origin_height_m = self.origin_height_m;
        if self.turbulence {
            w.turbulence = Some(DrydenConfig {
                sigma_w_m_s: (self.sigma_w_m_s > 0.0).then_some(self.sigma_w_m_s),
                ..DrydenConfig::default()
            });
        }
        inp.wind = w;
        inp.coupling.dt_approach_s = self.dt_max_s;
        inp
    }
}

/// The dispersion and navigation parameter `vr` in `p`.
fn sigma_slot(p: &mut Params, vr: u32) -> Option<&mut f64> {
    let (d, n) = (&mut p.dispersion, &mut p.nav);
    Some(match vr {
        vr::DISP_X => &mut d.x_m,
        vr::DISP_Y => &mut d.y_m,
        vr::DISP_Z => &mut d.z_m,
        vr::DISP_SPEED => &mut d.speed_m_s,
        vr::DISP_HEADING => &mut d.heading_rad,
        vr::NAV_SIGMA_POS_H => &mut n.sigma_pos_h_m,
        vr::NAV_SIGMA_POS_V => &mut n.sigma_pos_v_m,
        vr::NAV_SIGMA_VEL => &mut n.sigma_vel_m_s,
        vr::NAV_LATENCY => &mut n.latency_s,
        vr::NAV_RATE => &mut n.rate_hz,
        vr::NAV_SIGMA_YAW => &mut n.sigma_yaw_rad,
        _ => return None,
    })
}

/// The eleven dispersion and navigation parameters in state order.
const SIGMA_VRS: [u32; 11] = [
    vr::DISP_X,
    vr::DISP_Y,
    vr::DISP_Z,
    vr::DISP_SPEED,
    vr::DISP_HEADING,
    vr::NAV_SIGMA_POS_H,
    vr::NAV_SIGMA_POS_V,
    vr::NAV_SIGMA_VEL,
    vr::NAV_LATENCY,
    vr::NAV_RATE,
    vr::NAV_SIGMA_YAW,
];

/// One recorded doStep: master time, step, inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
struct StepLog {
    t: f64,
    h: f64,
    f: [f64; 3],
    wave_off: bool,
    sched: Sched,
}

/// The `landing.*` schedule inputs as set (master time).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Sched {
    planned: bool,
    fine_from: f64,
    window_end: f64,
}

impl Default for Sched {
    fn default() -> Self {
        Self {
            planned: false,
            fine_from: SCHEDULE_NOT_YET,
            window_end: SCHEDULE_NOT_YET,
        }
    }
}

impl Sched {
    /// The library's schedule in local time τ = t − startTime.
    fn local(&self, start_time: f64) -> StepSchedule {
        StepSchedule {
            planned: self.planned,
            fine_from_s: self.fine_from - start_time,
            window_end_s: self.window_end - start_time,
        }
    }
}

/// A master time and a grid point closer than this are the same instant [s]
/// (as the landing controller's grid comparison).
const GRID_EPS_S: f64 = 1e-9;

/// The aircraft's outputs at one point of its grid.
#[derive(Clone, Copy, Debug, Default)]
struct GridOut {
    /// Local time τ of the grid point [s].
    t: f64,
    pos: [f64; 3],
    vel: [f64; 3],
    att: [f64; 3],
    airspeed: f64,
    alpha: f64,
    mode: i32,
    headwind: f64,
    wind: [f64; 3],
}

impl GridOut {
    fn of(t: f64, ac: &Aircraft, wind: &Wind) -> Self {
        let s = ac.state();
        let w = wind.velocity_at(t, &s.pos);
        Self {
            t,
            pos: [s.pos.x, s.pos.y, s.pos.z],
            vel: [s.vel.x, s.vel.y, s.vel.z],
            att: [s.roll, s.pitch, s.yaw],
            airspeed: s.airspeed,
            alpha: s.alpha,
            mode: match ac.mode() {
                FlightMode::Approach => 1,
                FlightMode::Flare => 2,
                FlightMode::WaveOff => 3,
                FlightMode::ClimbOut => 4,
            },
            headwind: -wind.velocity_at(t, &Vector3::zeros()).x,
            wind: [w.x, w.y, w.z],
        }
    }

    /// The outputs at τ between grid points `a` and `b` (a.t ≤ τ ≤ b.t):
    /// position by the cubic Hermite interpolant of the end positions and
    /// velocities, velocity by its derivative (errors O(h⁴), O(h³) in the
    /// grid step h), attitude (yaw along the shorter arc), airspeed, α and
    /// the wind linearly; the mode of the grid point before.
    fn between(a: &Self, b: &Self, tau: f64) -> Self {
        let hg = b.t - a.t;
        let s = ((tau - a.t) / hg).clamp(0.0, 1.0);
        let (s2, s3) = (s * s, s * s * s);
        let (h00, h10, h01, h11) = (
            2.0 * s3 - 3.0 * s2 + 1.0,
            s3 - 2.0 * s2 + s,
            3.0 * s2 - 2.0 * s3,
            s3 - s2,
        );
        let (d00, d10, d01, d11) = (
            6.0 * s2 - 6.0 * s,
            3.0 * s2 - 4.0 * s + 1.0,
            6.0 * s - 6.0 * s2,
            3.0 * s2 - 2.0 * s,
        );
        let lin = |x: f64, y: f64| x + (y - x) * s;
        let mut o = *a;
        o.t = tau;
        for i in 0..3 {
            o.pos[i] = h00 * a.pos[i] + h10 * hg * a.vel[i] + h01 * b.pos[i] + h11 * hg * b.vel[i];
            o.vel[i] = (d00 * a.pos[i] + d01 * b.pos[i]) / hg + d10 * a.vel[i] + d11 * b.vel[i];
            o.wind[i] = lin(a.wind[i], b.wind[i]);
        }
        o.att[0] = lin(a.att[0], b.att[0]);
        o.att[1] = lin(a.att[1], b.att[1]);
        let dyaw = (b.att[2] - a.att[2] + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI;
        o.att[2] = a.att[2] + dyaw * s;
        o.airspeed = lin(a.airspeed, b.airspeed);
        o.alpha = lin(a.alpha, b.alpha);
        o.headwind = lin(a.headwind, b.headwind);
        o
    }
}

/// The running approach: the aircraft on the landing's own grid
/// ([`Coupling::step_at`]), at its first grid point at or after the master
/// time (a communication point inside a grid step is interpolated).
#[derive(Clone, Debug)]
struct Sim {
    ac: Aircraft,
    wind: Wind,
    nav: NavSensor,
    /// The landing's coupling steps (the approach step = `solver.dt_max`).
    coupling: Coupling,
    /// The outputs at the aircraft's grid point (its state's time) and at the
    /// grid point before it.
    at_g: GridOut,
    prev: Option<GridOut>,
    /// Local master time τ = t − startTime (the landing starts at τ = 0) [s].
    tau: f64,
}

impl Sim {
    fn start(p: &Params) -> Result<Self, String> {
        let inp = p.landing_inputs();
        inp.validate().map_err(|e| e.to_string())?;
        let seeds = Seeds::split(p.landing_seed());
        let (ac, wind, nav) = approach::start(&inp, &seeds).map_err(|e| e.to_string())?;
        let at_g = GridOut::of(0.0, &ac, &wind);
        Ok(Self {
            ac,
            wind,
            nav,
            coupling: inp.coupling,
            at_g,
            prev: None,
            tau: 0.0,
        })
    }

    /// The master's step `τ → τ + h`: the aircraft takes the landing's grid
    /// steps ([`Coupling::step_at`] in the schedule `sched`) from its grid
    /// point until it is at or past τ + h, the inputs held; each step is
    /// [`approach::advance_aircraft`] followed by the navigation push at its
    /// end, as in `land`. A wave-off takes effect from the aircraft's next
    /// grid point.
    fn step(
        &mut self,
        h: f64,
        sched: &StepSchedule,
        f: &Vector3<f64>,
        wave_off: bool,
    ) -> Result<(), String> {
        if wave_off {
            self.ac.wave_off();
        }
        let c = &self.coupling;
        let dt_min = c
            .dt_approach_s
            .min(c.dt_s)
            .min(c.dt_window_s)
            .min(c.dt_rail_s);
        let target = self.tau + h;
        let n = (target - self.at_g.t) / dt_min;
        if n > 1e7 {
            return Err(format!(
                "communication step {h} s needs {n:.0} aircraft steps of at least {dt_min} s (at most 1e7)"
            ));
        }
        let mut g = self.at_g.t;
        // + 2: the window's shortened last step (≥ 1e-6 s) and rounding
        let mut left = n.max(0.0) as usize + 2;
        while g < target - GRID_EPS_S {
            let hg = self.coupling.step_at(g, sched);
            approach::advance_aircraft(&mut self.ac, &mut self.wind, g, hg, f)
                .map_err(|e| e.to_string())?;
            g += hg;
            let s = self.ac.state();
            self.nav
                .push_with_yaw(g, &s.pos, &s.vel, s.yaw)
                .map_err(|e| e.to_string())?;
            self.prev = Some(self.at_g);
            self.at_g = GridOut::of(g, &self.ac, &self.wind);
            left = left.saturating_sub(1);
            if left == 0 && hg < dt_min {
                return Err(format!(
                    "aircraft grid step {hg} s at τ = {g} s: too many steps"
                ));
            }
        }
        self.tau = target;
        Ok(())
    }
}

/// Outputs at one instant (computed once per change).
#[derive(Clone, Copy, Debug, Default)]
struct Out {
    a: GridOut,
    nav: Option<([f64; 3], [f64; 3], f64, f64)>,
}

fn outputs(sim: &mut Sim, t0: f64) -> Out {
    let tau = sim.tau;
    // at a grid point its own time, which is the landing's bit for bit (the
    // same sum of the same steps; the master's clock may differ in the last
    // bits, and a sample's availability can fall exactly on a grid point)
    let t_nav = if (tau - sim.at_g.t).abs() <= GRID_EPS_S {
        sim.at_g.t
    } else {
        tau
    };
    let meas = sim.nav.measured(t_nav).map(|m| {
        (
            m.pos + m.vel * (t_nav - m.t_sample),
            m.vel,
            m.t_sample,
            m.yaw,
        )
    });
    let a = match &sim.prev {
        Some(p) if tau < sim.at_g.t - GRID_EPS_S => GridOut::between(p, &sim.at_g, tau),
        _ => sim.at_g,
    };
    Out {
        a,
        nav: meas.map(|(p, v, ts, yaw)| ([p.x, p.y, p.z], [v.x, v.y, v.z], ts + t0, yaw)),
    }
}

/// The UavApproach slave.
#[derive(Clone, Debug)]
pub struct UavApproach {
    p: Params,
    f: [f64; 3],
    wave_off: bool,
    sched: Sched,
    start_time: f64,
    sim: Option<Sim>,
    log: Vec<StepLog>,
    /// Outputs of the current state (after initialisation) or of the start
    /// built from the current parameters (Initialization Mode; Err: invalid
    /// parameters, outputs read 0 and exitInitializationMode reports it).
    out: std::cell::RefCell<Option<Result<Out, String>>>,
}

impl UavApproach {
    /// The parameters in use.
    pub fn params(&self) -> &Params {
        &self.p
    }

    fn out(&self) -> Out {
        let mut slot = self.out.borrow_mut();
        let o = slot.get_or_insert_with(|| match &self.sim {
            Some(s) => Ok(outputs(&mut s.clone(), self.start_time)),
            None => Sim::start(&self.p).map(|mut s| outputs(&mut s, self.start_time)),
        });
        o.clone().unwrap_or_default()
    }

    fn invalidate(&mut self) {
        *self.out.get_mut() = None;
    }

    fn replay(p: Params, start_time: f64, log: &[StepLog]) -> Result<Sim, String> {
        let mut sim = Sim::start(&p)?;
        for l in log {
            sim.step(
                l.h,
                &l.sched.local(start_time),
                &Vector3::from(l.f),
                l.wave_off,
            )?;
        }
        Ok(sim)
    }
}

/// 2: with the dispersion and navigation parameters; 3: with `seed_u64`;
/// 4: with the schedule inputs (the aircraft on the landing's grid).
const STATE_VERSION: u32 = 4;

impl CoSimModel for UavApproach {
    const MODEL_NAME: &'static str = "UavApproach";
    const DESCRIPTION: &'static str = "AP3-like tethered aircraft on final approach to the ElektRail carriage (elektrail-aircraft: autopilot, wind shear, Dryden turbulence, navigation sensor, initial dispersion; seeded as elektrail land), frame A outputs and the measured track the synchronisation uses";

    fn variables() -> &'static [Variable] {
        VARIABLES
    }

    /// The reference experiment: the calm default approach from 200 m, 10 s
    /// (past the capture point: the aircraft flies on without a carriage) at
    /// the landing's 0.08 s approach step (no schedule connected: the
    /// approach grid throughout); the aircraft's steps are the landing's
    /// grid, so no tolerance applies.
    fn default_experiment() -> Option<crate::xml::DefaultExperiment> {
        Some(reference().default_experiment())
    }

    fn new(_resource_dir: Option<std::path::PathBuf>) -> Self {
        Self {
            p: Params::default(),
            f: [0.0; 3],
            wave_off: false,
            sched: Sched::default(),
            start_time: 0.0,
            sim: None,
            log: Vec::new(),
            out: Default::default(),
        }
    }

    fn get_real(&self, vr: u32) -> Result<f64, String> {
        if let Some(x) = sigma_slot(&mut self.p.clone(), vr) {
            return Ok(*x);
        }
        let p = &self.p;
        Ok(match vr {
            vr::DISTANCE => p.distance_m,
            vr::W20 => p.w20_m_s,
            vr::WIND_FROM => p.from_rad,
            vr::SIGMA_W => p.sigma_w_m_s,
            vr::ORIGIN_HEIGHT => p.origin_height_m,
            vr::DT_MAX => p.dt_max_s,
            vr::F_X => self.f[0],
            vr::F_Y => self.f[1],
            vr::F_Z => self.f[2],
            vr::FINE_FROM => self.sched.fine_from,
            vr::WINDOW_END => self.sched.window_end,
            _ => {
                let out = self.out();
                let nav = out.nav.unwrap_or_default();
                let o = out.a;
                match vr {
                    vr::X => o.pos[0],
                    vr::Y => o.pos[1],
                    vr::Z => o.pos[2],
                    vr::VX => o.vel[0],
                    vr::VY => o.vel[1],
                    vr::VZ => o.vel[2],
                    vr::ROLL => o.att[0],
                    vr::PITCH => o.att[1],
                    vr::YAW => o.att[2],
                    vr::AIRSPEED => o.airspeed,
                    vr::ALPHA => o.alpha,
                    vr::NAV_X => nav.0[0],
                    vr::NAV_Y => nav.0[1],
                    vr::NAV_Z => nav.0[2],
                    vr::NAV_VX => nav.1[0],
                    vr::NAV_VY => nav.1[1],
                    vr::NAV_VZ => nav.1[2],
                    vr::NAV_T => nav.2,
                    vr::NAV_YAW => nav.3,
                    vr::HEADWIND => o.headwind,
                    vr::WIND_X => o.wind[0],
                    vr::WIND_Y => o.wind[1],
                    vr::WIND_Z => o.wind[2],
                    _ => return Err(format!("no Real variable with value reference {vr}")),
                }
            }
        })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        self.invalidate();
        let p = &mut self.p;
        match vr {
            vr::DISTANCE => p.distance_m = value,
            vr::W20 => p.w20_m_s = value,
            vr::WIND_FROM => p.from_rad = value,
            vr::SIGMA_W => p.sigma_w_m_s = value,
            vr::ORIGIN_HEIGHT => p.origin_height_m = value,
            vr::DT_MAX => p.dt_max_s = value,
            // inputs act on the next step; outputs have no direct feedthrough
            vr::F_X => self.f[0] = value,
            vr::F_Y => self.f[1] = value,
            vr::F_Z => self.f[2] = value,
            vr::FINE_FROM => self.sched.fine_from = value,
            vr::WINDOW_END => self.sched.window_end = value,
            v => match sigma_slot(p, v) {
                Some(x) => *x = value,
                None => return Err(format!("Real variable {vr} cannot be set")),
            },
        }
        Ok(())
    }

    fn get_integer(&self, vr: u32) -> Result<i32, String> {
        match vr {
            vr::SEED => Ok(self.p.seed),
            vr::MODE => Ok(self.out().a.mode),
            _ => Err(format!("no Integer variable with value reference {vr}")),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        self.invalidate();
        match vr {
            vr::SEED => self.p.seed = value,
            _ => return Err(format!("Integer variable {vr} cannot be set")),
        }
        Ok(())
    }

    fn get_string(&self, vr: u32) -> Result<String, String> {
        match vr {
            vr::SEED_U64 => Ok(super::seed_u64_text(self.p.seed_u64)),
            _ => Err(format!("no String variable with value reference {vr}")),
        }
    }

    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), String> {
        self.invalidate();
        match vr {
            vr::SEED_U64 => self.p.seed_u64 = super::parse_seed_u64("seed_u64", value)?,
            _ => return Err(format!("String variable {vr} cannot be set")),
        }
        Ok(())
    }

    fn get_boolean(&self, vr: u32) -> Result<bool, String> {
        match vr {
            vr::TURBULENCE => Ok(self.p.turbulence),
            vr::WAVE_OFF => Ok(self.wave_off),
            vr::PLANNED => Ok(self.sched.planned),
            vr::NAV_VALID => Ok(self.out().nav.is_some()),
            _ => Err(format!("no Boolean variable with value reference {vr}")),
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        self.invalidate();
        match vr {
            vr::TURBULENCE => self.p.turbulence = value,
            vr::WAVE_OFF => self.wave_off = value,
            vr::PLANNED => self.sched.planned = value,
            _ => return Err(format!("Boolean variable {vr} cannot be set")),
        }
        Ok(())
    }

    fn enter_initialization(&mut self, start_time: f64) {
        self.start_time = start_time;
        self.invalidate();
    }

    fn exit_initialization(&mut self, start_time: f64) -> Result<(), String> {
        self.start_time = start_time;
        self.sim = Some(Sim::start(&self.p)?);
        self.log.clear();
        self.invalidate();
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let sched = self.sched.local(self.start_time);
        let sim = self.sim.as_mut().ok_or("doStep before initialisation")?;
        if self.log.len() >= MAX_STEPS {
            return Err(format!(
                "{MAX_STEPS} communication steps recorded (the FMU state replays them): the limit of one instance"
            ));
        }
        let mut next = sim.clone();
        next.step(h, &sched, &Vector3::from(self.f), self.wave_off)?;
        *sim = next;
        self.log.push(StepLog {
            t,
            h,
            f: self.f,
            wave_off: self.wave_off,
            sched: self.sched,
        });
        self.invalidate();
        Ok(())
    }

    /// The step log follows on from startTime and ends at the restored time.
    fn check_restored_time(&self, time: f64, start_time: f64) -> Result<(), String> {
        if self.sim.is_none() {
            return Ok(());
        }
        if self.start_time.to_bits() != start_time.to_bits() {
            return Err(format!(
                "UavApproach state: startTime {} differs from the layer's {start_time}",
                self.start_time
            ));
        }
        crate::state_bytes::check_step_times(
            self.log.iter().map(|l| (l.t, l.h)),
            start_time,
            time,
            false,
        )
        .map_err(|e| format!("UavApproach state: {e}"))
    }

    fn serialize(&self) -> Vec<u8> {
        let p = &self.p;
        let mut w = ByteWriter::new();
        w.u32(STATE_VERSION);
        w.i32(p.seed);
        w.bool(p.seed_u64.is_some()).u64(p.seed_u64.unwrap_or(0));
        for x in [
            p.distance_m,
            p.w20_m_s,
            p.from_rad,
            p.sigma_w_m_s,
            p.origin_height_m,
            p.dt_max_s,
        ] {
            w.f64(x);
        }
        w.bool(p.turbulence);
        let mut q = *p;
        for v in SIGMA_VRS {
            w.f64(*sigma_slot(&mut q, v).expect("a sigma vr"));
        }
        w.f64(self.f[0])
            .f64(self.f[1])
            .f64(self.f[2])
            .bool(self.wave_off);
        write_sched(&mut w, &self.sched);
        w.f64(self.start_time).bool(self.sim.is_some());
        w.u64(self.log.len() as u64);
        for l in &self.log {
            w.f64(l.t)
                .f64(l.h)
                .f64(l.f[0])
                .f64(l.f[1])
                .f64(l.f[2])
                .bool(l.wave_off);
            write_sched(&mut w, &l.sched);
        }
        w.finish()
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, String> {
        let mut r = ByteReader::new(bytes);
        let v = r.u32()?;
        if v != STATE_VERSION {
            return Err(format!(
                "UavApproach state version {v}, expected {STATE_VERSION}"
            ));
        }
        let seed = r.i32()?;
        let seed_u64 = {
            let set = r.bool()?;
            let s = r.u64()?;
            set.then_some(s)
        };
        let mut x = [0.0; 6];
        for v in &mut x {
            *v = r.f64()?;
        }
        let mut p = Params {
            seed,
            seed_u64,
            distance_m: x[0],
            w20_m_s: x[1],
            from_rad: x[2],
            sigma_w_m_s: x[3],
            origin_height_m: x[4],
            dt_max_s: x[5],
            turbulence: r.bool()?,
            ..Params::default()
        };
        for v in SIGMA_VRS {
            *sigma_slot(&mut p, v).expect("a sigma vr") = r.f64()?;
        }
        let f = [r.f64()?, r.f64()?, r.f64()?];
        let wave_off = r.bool()?;
        let sched = read_sched(&mut r)?;
        let start_time = r.f64()?;
        let running = r.bool()?;
        let n = r.u64()?;
        // 58 bytes per record: the count must fit in what is left
        if n > MAX_STEPS as u64 || n.saturating_mul(58) > bytes.len() as u64 {
            return Err(format!("UavApproach state: {n} step records (at most {MAX_STEPS}, and as many as the bytes hold)"));
        }
        let mut log = Vec::with_capacity(n as usize);
        for _ in 0..n {
            let l = StepLog {
                t: r.f64()?,
                h: r.f64()?,
                f: [r.f64()?, r.f64()?, r.f64()?],
                wave_off: r.bool()?,
                sched: read_sched(&mut r)?,
            };
            if !(l.t.is_finite() && l.h.is_finite() && l.h > 0.0) {
                return Err(format!("UavApproach state: invalid step record {l:?}"));
            }
            // the logged inputs within their declared bounds, as fmi2SetReal holds them
            for (i, &f) in l.f.iter().enumerate() {
                crate::variables::check_declared(VARIABLES, vr::F_X + i as u32, f)
                    .map_err(|e| format!("UavApproach state: step record at t = {}: {e}", l.t))?;
            }
            log.push(l);
        }
        r.finish()?;
        if !start_time.is_finite() || seed < 0 {
            return Err("UavApproach state: invalid start time or seed".into());
        }
        if !running && !log.is_empty() {
            return Err("UavApproach state: steps recorded before initialisation".into());
        }
        // replay (bounded: at most MAX_STEPS steps, each checked by the library)
        let sim = if running {
            Some(Self::replay(p, start_time, &log)?)
        } else {
            None
        };
        Ok(Self {
            p,
            f,
            wave_off,
            sched,
            start_time,
            sim,
            log,
            out: Default::default(),
        })
    }
}

fn write_sched(w: &mut ByteWriter, s: &Sched) {
    w.bool(s.planned).f64(s.fine_from).f64(s.window_end);
}

/// The schedule inputs of a state: times finite and within the declared range.
fn read_sched(r: &mut ByteReader) -> Result<Sched, String> {
    let s = Sched {
        planned: r.bool()?,
        fine_from: r.f64()?,
        window_end: r.f64()?,
    };
    for x in [s.fine_from, s.window_end] {
        if !(x.is_finite() && (-1e9..=SCHEDULE_NOT_YET).contains(&x)) {
            return Err(format!(
                "UavApproach state: landing schedule time {x} outside [-1e9, 1e300]"
            ));
        }
    }
    Ok(s)
}

pub const DOC_HTML: &str = "<p>The AP3-like aircraft's final approach to the ElektRail carriage (elektrail-aircraft), \
started and stepped by the functions <code>elektrail land</code> uses (elektrail_offshore::approach), seeded as the landing \
(<code>seed</code> = <code>elektrail land --seed</code>; seeds beyond 2147483647, e.g. a campaign's, as decimal text in \
<code>seed_u64</code>, which takes precedence when non-empty). Frame A: origin at the mean interface point, x along the rail in the \
landing direction, y to port, z up. Inputs: the tether force and the wave-off command, held over a step. Outputs: the true \
state, the measured track (latest navigation sample, latency and noise included, extrapolated over its age) and the wind; \
<code>wind.headwind</code> connects to ElektRail's <code>wind.headwind</code>. The aircraft steps on the landing's own grid \
(<code>solver.dt_max</code> = the landing's 0.08 s approach step; 0.02 s once <code>landing.planned</code>, 0.005 s from \
<code>landing.fine_from</code> to <code>landing.window_end</code>, 0.05 s after it: connect these from ElektRail's outputs of \
the same names), whatever the communication step; between grid points the outputs are interpolated. Outputs have no direct feedthrough. \
<code>approach.dispersion.*</code> (initial-dispersion sigmas) and <code>nav.*</code> parameters (sensor noise, latency, rate) \
are the landing's <code>LandingInputs</code> fields with their defaults (all assumed); <code>nav.yaw</code> is the measured heading.</p>";

/// Reference experiment (`UavApproach_ref.csv`): the default approach from
/// 200 m in still air (seed 11, dispersion and navigation noise on), 10 s at
/// 0.08 s (the approach step).
pub fn reference() -> crate::harness::Experiment {
    use crate::harness::{Experiment, InputTable};
    Experiment {
        start_time: 0.0,
        stop_time: 10.0,
        step_size: 0.08,
        rel_tolerance: 1e-6,
        start_values: vec![],
        inputs: InputTable {
            names: vec![],
            rows: vec![],
        },
        outputs: [
            "uav.x",
            "uav.y",
            "uav.z",
            "uav.vx",
            "uav.vz",
            "uav.pitch",
            "uav.airspeed",
            "uav.mode",
            "nav.valid",
            "nav.x",
            "nav.z",
            "wind.headwind",
        ]
        .map(String::from)
        .to_vec(),
    }
}

//! The point-mass aircraft: state, fixed-step integration (RK4) and the
//! constructors for final approach, a given state and release from the carriage.
//!
//! Equations of motion (frame A, inertial):
//! m v̇ = L e_l − D e_v + T e_x + F_ext − m g ẑ, ṗ = v;
//! ϑ̇ = (α_c − α)/τ_α with α = ϑ − γ_a (pitch attitude ϑ: a sudden change of the
//! relative wind's direction, a vertical gust, changes α at once and decays with
//! τ_α), φ̇ = (φ_c − φ)/τ_φ, Ṫ = (T_c − T)/τ_T. The commands (α_c, φ_c, T_c) are
//! held over a step; the air velocity and F_ext are held over a step too. The
//! integrator carries α itself, α̇ = (α_c − α)/τ_α − γ̇_a with γ̇_a from the
//! acceleration (no trigonometry in the stages), and applies the jump of α
//! (ϑ continuous) when the air's velocity changes between steps.

use nalgebra::{SVector, Vector3};

use crate::aero::{AeroForces, AirFrame, WindAxes, AIRSPEED_MIN};
use crate::autopilot::{AutopilotConfig, Commands, FlightMode, Guidance};
use crate::dispersion::InitialDispersion;
use crate::error::{check_range, check_vec, AircraftError};
use crate::fmath;
use crate::params::AircraftParams;
use crate::state::{AircraftState, Work};

/// Largest step [s].
pub const DT_MAX: f64 = 0.1;
/// Largest air-velocity magnitude accepted by [`Aircraft::step`] [m/s].
pub const WIND_MAX: f64 = 100.0;
/// Largest external force accepted by [`Aircraft::step`] [N].
pub const F_EXT_MAX: f64 = 1e6;

type Y = SVector<f64, 13>;

/// The air velocity, wind axes, forces, (sin α, cos α) and (sin φ, cos φ)
/// of a refresh.
#[derive(Clone, Copy, Debug)]
struct LastAir {
    wind: Vector3<f64>,
    axes: Option<WindAxes>,
    aero: AeroForces,
    sc: (f64, f64),
    bank_sc: (f64, f64),
}

/// An AP3-like aircraft under its autopilot.
#[derive(Clone, Debug)]
pub struct Aircraft {
    params: AircraftParams,
    autopilot: AutopilotConfig,
    guidance: Guidance,
    state: AircraftState,
    /// Pitch attitude ϑ = α + γ_a [rad].
    theta: f64,
    /// Mechanical energy ½ m v² + m g z at construction [J].
    energy0: f64,
    /// The air velocity, wind axes, forces, (sin α, cos α) and (sin φ, cos φ)
    /// of the last [`Self::refresh_derived`] (a speed cache: the next step in
    /// the same air reuses them bit for bit, in other air the bank's; set
    /// at construction).
    last_air: LastAir,
    /// Constants of the right-hand side (from `params`, which never change).
    rates: Rates,
}

impl Aircraft {
    /// An aircraft in state `init` (position, ground velocity, α, bank and thrust
    /// are used; the derived fields are recomputed) in air moving at `wind`,
    /// flying the approach; the glide aim point is placed from `init.vel.x`.
    pub fn new(
        params: AircraftParams,
        autopilot: AutopilotConfig,
        init: AircraftState,
        wind: &Vector3<f64>,
    ) -> Result<Self, AircraftError> {
        let v_g = init.vel.x;
        Self::build(params, autopilot, init, wind, FlightMode::Approach, v_g)
    }

    /// An aircraft `distance_to_capture_m` before the capture point (x < 0), on
    /// the glide path, at the reference airspeed in the air moving at
    /// `mean_wind`, trimmed (α and thrust for the steady glide), then displaced by
    /// `dispersion` (position offsets, airspeed offset, heading offset of the
    /// air-relative velocity).
    pub fn on_final(
        params: AircraftParams,
        autopilot: AutopilotConfig,
        distance_to_capture_m: f64,
        dispersion: &InitialDispersion,
        mean_wind: &Vector3<f64>,
    ) -> Result<Self, AircraftError> {
        params.validate()?;
        autopilot.validate(&params)?;
        check_range(
            "distance_to_capture_m",
            distance_to_capture_m,
            1.0,
            20_000.0,
        )?;
        dispersion.validate()?;
        check_vec("mean_wind", mean_wind, WIND_MAX)?;
        let t = fmath::tan(autopilot.glide_slope);
        let v_gx = ground_speed_on_path(autopilot.airspeed_ref, t, mean_wind).ok_or_else(|| {
            AircraftError::new(
                "mean_wind",
                mean_wind.norm(),
                "slower than the airspeed so that the glide path can be flown",
            )
        })?;
        let mut g = Guidance::new(&autopilot, &params, FlightMode::Approach, v_gx);
        let aim_x = g.aim_x;
        let x0 = -distance_to_capture_m;
        let z0 = autopilot.capture_height + t * (aim_x - x0);
        let v_g = Vector3::new(v_gx, 0.0, -v_gx * t);
        // Dispersion: airspeed and heading of the air-relative velocity.
        let va = v_g - mean_wind;
        let va = va * ((autopilot.airspeed_ref + dispersion.dspeed_m_s) / va.norm());
        let (s, c) = fmath::sin_cos(dispersion.dheading_rad);
        let va = Vector3::new(c * va.x - s * va.y, s * va.x + c * va.y, va.z);
        let pos = Vector3::new(x0 + dispersion.dx_m, dispersion.dy_m, z0 + dispersion.dz_m);
        let mut init = AircraftState::at(0.0, pos, va + mean_wind);
        // Trim α and thrust at the undispersed glide (fixed-point iteration of the
        // autopilot's inversion with zero errors).
        let on_path = Vector3::new(x0, 0.0, z0);
        let (mut alpha, mut thrust) = (0.0, 0.0);
        for _ in 0..8 {
            let aero = AeroForces::at(&params, &v_g, mean_wind, alpha, 0.0);
            let cmd = g.commands(
                &autopilot,
                &params,
                &on_path,
                &v_g,
                thrust,
                &aero,
                fmath::sin_cos(aero.frame.alpha).1,
                &Vector3::zeros(),
            );
            g.mode = FlightMode::Approach;
            alpha = cmd.alpha;
            thrust = cmd.thrust;
        }
        init.alpha = alpha;
        init.thrust = thrust;
        Self::build(
            params,
            autopilot,
            init,
            mean_wind,
            FlightMode::Approach,
            v_gx,
        )
    }

    /// The aircraft just released from the carriage (take-off): state `state`
    /// (position, ground velocity, α, bank, thrust), air moving at `wind`; the
    /// autopilot holds the airspeed and climbs out at `climb_rate`.
    pub fn from_release(
        params: AircraftParams,
        autopilot: AutopilotConfig,
        state: AircraftState,
        wind: &Vector3<f64>,
    ) -> Result<Self, AircraftError> {
        let v_g = state.vel.x;
        Self::build(params, autopilot, state, wind, FlightMode::ClimbOut, v_g)
    }

    fn build(
        params: AircraftParams,
        autopilot: AutopilotConfig,
        init: AircraftState,
        wind: &Vector3<f64>,
        mode: FlightMode,
        v_g: f64,
    ) -> Result<Self, AircraftError> {
        params.validate()?;
        autopilot.validate(&params)?;
        check_range("state.t", init.t, -1e9, 1e9)?;
        check_vec("state.pos", &init.pos, 1e6)?;
        check_vec("state.vel", &init.vel, 200.0)?;
        check_vec("wind", wind, WIND_MAX)?;
        check_range("state.alpha", init.alpha, -0.5, 0.5)?;
        check_range("state.bank", init.bank, -1.5, 1.5)?;
        check_range(
            "state.thrust",
            init.thrust,
            params.thrust_min,
            params.thrust_max,
        )?;
        let frame = AirFrame::new(&init.vel, wind, init.alpha, init.bank).ok_or_else(|| {
            AircraftError::new(
                "state.vel",
                (init.vel - wind).norm(),
                &format!("airspeed |vel − wind| ≥ {AIRSPEED_MIN} m/s"),
            )
        })?;
        let theta = init.alpha + frame.gamma_air;
        let mut a = Self {
            guidance: Guidance::new(&autopilot, &params, mode, v_g),
            energy0: 0.0,
            theta,
            state: AircraftState {
                work: Work::default(),
                accel: Vector3::zeros(),
                ..init
            },
            rates: Rates::new(&params),
            // placeholder, set by the refresh below before any use
            last_air: LastAir {
                wind: Vector3::repeat(f64::NAN),
                axes: None,
                aero: AeroForces::zero(init.alpha, init.bank),
                sc: (0.0, 1.0),
                bank_sc: (0.0, 1.0),
            },
            params,
            autopilot,
        };
        a.energy0 = a.energy();
        a.refresh_derived(wind);
        Ok(a)
    }

    /// The current state.
    pub fn state(&self) -> &AircraftState {
        &self.state
    }

    /// The aircraft's parameters.
    pub fn params(&self) -> &AircraftParams {
        &self.params
    }

    /// The autopilot configuration.
    pub fn autopilot(&self) -> &AutopilotConfig {
        &self.autopilot
    }

    /// What the autopilot is doing.
    pub fn mode(&self) -> FlightMode {
        self.guidance.mode
    }

    /// Glide-path aim point x_aim [m] (where the straight glide path would reach
    /// the capture height; the flare then ends near x = 0).
    pub fn aim_x(&self) -> f64 {
        self.guidance.aim_x
    }

    /// Go around: the autopilot stops the approach and climbs at `climb_rate`
    /// holding the airspeed (no effect after release or a previous wave-off).
    pub fn wave_off(&mut self) {
        if matches!(self.guidance.mode, FlightMode::Approach | FlightMode::Flare) {
            self.guidance.mode = FlightMode::WaveOff;
        }
    }

    /// Lift and drag at the current state in air moving at `wind`.
    pub fn aero(&self, wind: &Vector3<f64>) -> AeroForces {
        self.aero_axes(wind).0
    }

    /// [`Self::aero`], the wind axes it used (`None` below [`AIRSPEED_MIN`])
    /// and (sin α, cos α) of its α. In the air of the last refresh (bit-equal
    /// `wind`, same velocity) the axes and γ_a are those computed then, and the
    /// forces too when α = ϑ − γ_a rounds back to the same α: the same numbers
    /// as computing them anew.
    #[inline(always)]
    fn aero_axes(&self, wind: &Vector3<f64>) -> (AeroForces, Option<WindAxes>, (f64, f64)) {
        let bank = self.state.bank;
        let la = &self.last_air;
        if la
            .wind
            .iter()
            .zip(wind.iter())
            .all(|(a, b)| a.to_bits() == b.to_bits())
        {
            let a = &la.aero;
            return match &la.axes {
                Some(ax) => {
                    let g = a.frame.gamma_air;
                    let alpha = self.theta - g;
                    if alpha == a.frame.alpha {
                        (*a, Some(*ax), la.sc)
                    } else {
                        let (f, sc) = AirFrame::from_axes_bank_sc(ax, g, alpha, bank, la.bank_sc);
                        (AeroForces::new(&self.params, f), Some(*ax), sc)
                    }
                }
                None => self.aero_zero(),
            };
        }
        // the bank is the refresh's (a step changes it only there)
        let bsc = la.bank_sc;
        match WindAxes::new(&(self.state.vel - wind)) {
            Some(ax) => {
                let g = ax.gamma_air();
                let (f, sc) = AirFrame::from_axes_bank_sc(&ax, g, self.theta - g, bank, bsc);
                (AeroForces::new(&self.params, f), Some(ax), sc)
            }
            None => self.aero_zero(),
        }
    }

    /// No aerodynamic force (airspeed below [`AIRSPEED_MIN`]): α = ϑ.
    fn aero_zero(&self) -> (AeroForces, Option<WindAxes>, (f64, f64)) {
        (
            AeroForces::zero(self.theta, self.state.bank),
            None,
            fmath::sin_cos(self.theta),
        )
    }

    /// Mechanical energy ½ m |v|² + m g z [J] (ground velocity, frame A).
    pub fn energy(&self) -> f64 {
        let s = &self.state;
        0.5 * self.params.m * s.vel.norm_squared() + self.params.m * self.params.g * s.pos.z
    }

    /// Work–energy residual: energy change since construction minus the work of
    /// all forces [J]; 0 up to the integration error.
    pub fn energy_residual(&self) -> f64 {
        self.energy() - self.energy0 - self.state.work.total()
    }

    /// Advance by `dt` [s] (0 < dt ≤ [`DT_MAX`]) with the air moving at `wind`
    /// [m/s] at the aircraft and an external force `f_ext` [N] (e.g. the tether's
    /// pull) on it, both held over the step. One autopilot update, one RK4 step.
    /// On error (bad input, non-finite result) the state is left unchanged.
    pub fn step(
        &mut self,
        dt: f64,
        wind: &Vector3<f64>,
        f_ext: &Vector3<f64>,
    ) -> Result<(), AircraftError> {
        if !(dt > 0.0 && dt <= DT_MAX) {
            return Err(AircraftError::new("dt", dt, &format!("(0, {DT_MAX}] s")));
        }
        check_vec("wind", wind, WIND_MAX)?;
        check_vec("f_ext", f_ext, F_EXT_MAX)?;
        let p = &self.params;
        let s = &self.state;
        let (aero, axes, (_, cos_alpha)) = self.aero_axes(wind);
        let guidance0 = self.guidance;
        let cmd = self.guidance.commands(
            &self.autopilot,
            p,
            &s.pos,
            &s.vel,
            s.thrust,
            &aero,
            cos_alpha,
            f_ext,
        );
        // The air's velocity may have changed since the last step: α jumps with the
        // relative wind's direction (ϑ is continuous), then the RK4 carries α.
        let y0 = self.pack(aero.frame.alpha);
        let r = &self.rates;
        // the first stage at the step's start: the axes and banked directions of
        // `aero` (the same inputs: velocity, air, α, bank)
        let f0 = &aero.frame;
        let k1 = deriv_at(
            p,
            r,
            &y0,
            &cmd,
            f_ext,
            axes.as_ref().map(|ax| (ax, (f0.e_l, f0.e_x))),
        );
        let k2 = deriv(p, r, &(y0 + k1 * (0.5 * dt)), &cmd, wind, f_ext);
        let k3 = deriv(p, r, &(y0 + k2 * (0.5 * dt)), &cmd, wind, f_ext);
        let k4 = deriv(p, r, &(y0 + k3 * dt), &cmd, wind, f_ext);
        let y1 = y0 + (k1 + (k2 + k3) * 2.0 + k4) * (dt / 6.0);
        // every component finite iff Σ y·0 = 0 (±∞ · 0 and NaN give NaN)
        let finite = (y1 * 0.0).sum() == 0.0;
        if let Some(i) = (!finite)
            .then(|| y1.iter().position(|v| !v.is_finite()))
            .flatten()
        {
            self.guidance = guidance0;
            let field = [
                "state.pos",
                "state.vel",
                "state.alpha",
                "state.bank",
                "state.thrust",
                "state.work",
            ][match i {
                0..=2 => 0,
                3..=5 => 1,
                6 => 2,
                7 => 3,
                8 => 4,
                _ => 5,
            }];
            return Err(AircraftError::new(
                field,
                y1[i],
                "finite (the step diverged)",
            ));
        }
        let v0 = self.state.vel;
        self.unpack(&y1);
        self.state.t += dt;
        self.state.accel = (self.state.vel - v0) / dt;
        self.refresh_derived(wind);
        Ok(())
    }

    fn pack(&self, alpha: f64) -> Y {
        let s = &self.state;
        let w = &s.work;
        Y::from_column_slice(&[
            s.pos.x, s.pos.y, s.pos.z, s.vel.x, s.vel.y, s.vel.z, alpha, s.bank, s.thrust,
            w.thrust_j, w.lift_j, w.drag_j, w.ext_j,
        ])
    }

    fn unpack(&mut self, y: &Y) {
        let s = &mut self.state;
        s.pos = Vector3::new(y[0], y[1], y[2]);
        s.vel = Vector3::new(y[3], y[4], y[5]);
        s.alpha = y[6];
        s.bank = y[7];
        s.thrust = y[8];
        s.work = Work {
            thrust_j: y[9],
            lift_j: y[10],
            drag_j: y[11],
            ext_j: y[12],
        };
    }

    /// Recompute the derived fields (and ϑ = α + γ_a) from position, velocity,
    /// α, bank and thrust in air moving at `wind`.
    #[inline(always)]
    fn refresh_derived(&mut self, wind: &Vector3<f64>) {
        let s = &self.state;
        // as AeroForces::at, keeping the axes
        let axes = WindAxes::new(&(s.vel - wind));
        let bank_sc = fmath::sin_cos(s.bank);
        let (a, sc, (roll, pitch, yaw)) = match &axes {
            Some(ax) => {
                // γ_a with the Euler angles (their atan2 pairwise); the
                // directions and forces do not depend on it
                let (mut f, sc) = AirFrame::from_axes_bank_sc(ax, 0.0, s.alpha, s.bank, bank_sc);
                let (gamma, euler) = f.gamma_and_euler_sc(ax, sc);
                f.gamma_air = gamma;
                (AeroForces::new(&self.params, f), sc, euler)
            }
            None => {
                let a = AeroForces::zero(s.alpha, s.bank);
                let sc = fmath::sin_cos(s.alpha);
                (a, sc, a.frame.euler_sc(sc))
            }
        };
        self.last_air = LastAir {
            wind: *wind,
            axes,
            aero: a,
            sc,
            bank_sc,
        };
        let s = &mut self.state;
        let f = a.frame;
        self.theta = f.alpha + f.gamma_air;
        s.airspeed = f.airspeed;
        s.gamma_air = f.gamma_air;
        s.lift_n = a.lift_n;
        s.drag_n = a.drag_n;
        s.roll = roll;
        s.pitch = pitch;
        s.yaw = yaw;
    }
}

/// Right-hand side of the equations of motion (module docs) and the powers,
/// with α as the state: α̇ = (α_c − α)/τ_α − γ̇_a (ϑ̇ = (α_c − α)/τ_α), where
/// γ̇_a = (a_z − (a·e_v) e_v,z)/(V cos γ_a) with the air held over the step.
/// No trigonometry beyond the sin/cos of α and φ.
#[inline(always)]
fn deriv(
    p: &AircraftParams,
    k: &Rates,
    y: &Y,
    cmd: &Commands,
    wind: &Vector3<f64>,
    f_ext: &Vector3<f64>,
) -> Y {
    let vel = Vector3::new(y[3], y[4], y[5]);
    let axes = WindAxes::new(&(vel - wind));
    let banked = axes.as_ref().map(|ax| (ax, ax.banked(y[6], y[7])));
    deriv_at(p, k, y, cmd, f_ext, banked)
}

/// The banked lift and thrust directions (e_l, e_x) of [`WindAxes::banked`].
type Banked = (Vector3<f64>, Vector3<f64>);

/// [`deriv`] with the wind axes of `y`'s air-relative velocity and the banked
/// lift and thrust directions (e_l, e_x) at `y`'s α and bank given (`None`
/// below [`AIRSPEED_MIN`]).
#[inline(always)]
fn deriv_at(
    p: &AircraftParams,
    k: &Rates,
    y: &Y,
    cmd: &Commands,
    f_ext: &Vector3<f64>,
    axes: Option<(&WindAxes, Banked)>,
) -> Y {
    let vel = Vector3::new(y[3], y[4], y[5]);
    let (alpha, bank, thrust) = (y[6], y[7], y[8]);
    let (lift, drag, t_vec) = match &axes {
        Some((ax, (e_l, e_x))) => {
            let qs = k.half_rho_s * ax.airspeed * ax.airspeed;
            let c_l = p.c_l(alpha);
            (e_l * (qs * c_l), ax.e_v * (-qs * p.c_d(c_l)), e_x * thrust)
        }
        None => (Vector3::zeros(), Vector3::zeros(), Vector3::x() * thrust),
    };
    let mut f = lift + drag + t_vec + f_ext;
    f.z -= k.weight;
    let acc = f * k.inv_m;
    let gamma_dot = match &axes {
        Some((ax, _)) if ax.cos_gamma > 1e-6 => {
            (acc.z - acc.dot(&ax.e_v) * ax.e_v.z) / (ax.airspeed * ax.cos_gamma)
        }
        _ => 0.0,
    };
    Y::from_column_slice(&[
        vel.x,
        vel.y,
        vel.z,
        acc.x,
        acc.y,
        acc.z,
        (cmd.alpha - alpha) * k.inv_tau_alpha - gamma_dot,
        (cmd.bank - bank) * k.inv_tau_phi,
        (cmd.thrust - thrust) * k.inv_tau_thrust,
        t_vec.dot(&vel),
        lift.dot(&vel),
        drag.dot(&vel),
        f_ext.dot(&vel),
    ])
}

/// Constants of the right-hand side, computed once (no divisions in the
/// stages).
#[derive(Clone, Debug)]
struct Rates {
    inv_m: f64,
    weight: f64,
    half_rho_s: f64,
    inv_tau_alpha: f64,
    inv_tau_phi: f64,
    inv_tau_thrust: f64,
}

impl Rates {
    fn new(p: &AircraftParams) -> Self {
        Self {
            inv_m: 1.0 / p.m,
            weight: p.m * p.g,
            half_rho_s: 0.5 * p.rho * p.s_ref,
            inv_tau_alpha: 1.0 / p.tau_alpha,
            inv_tau_phi: 1.0 / p.tau_phi,
            inv_tau_thrust: 1.0 / p.tau_thrust,
        }
    }
}

/// Ground speed along x on a path descending at slope `t` = tan γ with airspeed
/// `v` in air moving at `w`: the positive root of |(v_x − w_x, −w_y, −v_x t − w_z)| = v.
fn ground_speed_on_path(v: f64, t: f64, w: &Vector3<f64>) -> Option<f64> {
    let a = 1.0 + t * t;
    let b = -2.0 * w.x + 2.0 * t * w.z;
    let c = w.norm_squared() - v * v;
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    let vx = (-b + disc.sqrt()) / (2.0 * a);
    (vx > 1.0).then_some(vx)
}

//! Aerodynamic forces of the point-mass aircraft in wind axes.
//!
//! The air-relative velocity v_a = v − w (ground velocity minus the air's
//! velocity) defines the wind axes: e_v = v_a/|v_a|, the horizontal left axis
//! e_y = ẑ × e_v / |ẑ × e_v| and the zero-bank lift axis e_l0 = e_v × e_y. Bank φ
//! (positive = right wing down, turning to −y) tilts the lift axis:
//! e_l = cos φ e_l0 − sin φ e_y. The body x-axis (thrust line) lies α above e_v
//! in the symmetry plane: e_x = cos α e_v + sin α e_l. Zero sideslip is assumed
//! (the aircraft points into the relative wind at once).

use nalgebra::Vector3;

use crate::fmath;
use crate::params::AircraftParams;

/// Airspeed below which no aerodynamic force is computed [m/s] (directions undefined).
pub const AIRSPEED_MIN: f64 = 1e-3;

/// Wind axes and angles at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AirFrame {
    /// Airspeed |v_a| [m/s].
    pub airspeed: f64,
    /// Air-relative flight-path angle γ_a = atan2(v_a,z, |v_a,xy|) [rad].
    pub gamma_air: f64,
    /// Angle of attack α [rad].
    pub alpha: f64,
    /// Bank angle φ [rad].
    pub bank: f64,
    /// Unit vector along v_a.
    pub e_v: Vector3<f64>,
    /// Unit lateral (left, horizontal) wind axis.
    pub e_y: Vector3<f64>,
    /// Unit lift direction (perpendicular to e_v, banked).
    pub e_l: Vector3<f64>,
    /// Unit body x-axis (thrust line).
    pub e_x: Vector3<f64>,
}

impl AirFrame {
    /// Wind axes for ground velocity `vel`, air velocity `wind`, angle of attack
    /// `alpha` and bank `bank`. `None` below [`AIRSPEED_MIN`].
    pub fn new(vel: &Vector3<f64>, wind: &Vector3<f64>, alpha: f64, bank: f64) -> Option<Self> {
        let a = WindAxes::new(&(vel - wind))?;
        Some(Self::from_axes(&a, a.gamma_air(), alpha, bank))
    }

    /// As [`AirFrame::new`] but with the pitch attitude ϑ = α + γ_a given instead
    /// of α (a change of the relative wind's direction changes α at once).
    pub fn from_theta(
        vel: &Vector3<f64>,
        wind: &Vector3<f64>,
        theta: f64,
        bank: f64,
    ) -> Option<Self> {
        let a = WindAxes::new(&(vel - wind))?;
        let gamma_air = a.gamma_air();
        Some(Self::from_axes(&a, gamma_air, theta - gamma_air, bank))
    }

    /// The frame on the axes `a` with γ_a = `gamma_air` (= `a.gamma_air()`).
    #[inline]
    pub(crate) fn from_axes(a: &WindAxes, gamma_air: f64, alpha: f64, bank: f64) -> Self {
        Self::from_axes_sc(a, gamma_air, alpha, bank).0
    }

    /// [`Self::from_axes`] and (sin α, cos α), the values it used.
    #[inline]
    pub(crate) fn from_axes_sc(
        a: &WindAxes,
        gamma_air: f64,
        alpha: f64,
        bank: f64,
    ) -> (Self, (f64, f64)) {
        Self::from_axes_bank_sc(a, gamma_air, alpha, bank, fmath::sin_cos(bank))
    }

    /// [`Self::from_axes_sc`] with (sin φ, cos φ) of `bank` given
    /// (= `fmath::sin_cos(bank)`).
    #[inline]
    pub(crate) fn from_axes_bank_sc(
        a: &WindAxes,
        gamma_air: f64,
        alpha: f64,
        bank: f64,
        bank_sc: (f64, f64),
    ) -> (Self, (f64, f64)) {
        let (e_l, e_x, sc) = a.banked_with(alpha, bank_sc);
        let f = Self {
            airspeed: a.airspeed,
            gamma_air,
            alpha,
            bank,
            e_v: a.e_v,
            e_y: a.e_y,
            e_l,
            e_x,
        };
        (f, sc)
    }

    /// Euler angles (roll, pitch, yaw) of the body frame (x forward, y left,
    /// z up; R = R_z(yaw) R_y(−pitch) R_x(roll)): roll > 0 right wing down,
    /// pitch > 0 nose up, yaw > 0 nose left of +x.
    pub fn euler(&self) -> (f64, f64, f64) {
        self.euler_sc(fmath::sin_cos(self.alpha))
    }

    /// [`Self::euler`] with (sin α, cos α) given (= `fmath::sin_cos(self.alpha)`).
    #[inline]
    pub(crate) fn euler_sc(&self, sc: (f64, f64)) -> (f64, f64, f64) {
        let (x, y, z) = self.body_axes(sc);
        let (ps, pc) = fmath::asin_atan2_args(x.z);
        let (pitch, yaw) = fmath::atan2_2(ps, pc, x.y, x.x);
        let roll = fmath::atan2(y.z, z.z);
        (roll, pitch, yaw)
    }

    /// γ_a of the axes `a` (= `a.gamma_air()`) and [`Self::euler_sc`], the
    /// four atan2 on two pairs of lanes (the same bits).
    #[inline]
    pub(crate) fn gamma_and_euler_sc(
        &self,
        a: &WindAxes,
        sc: (f64, f64),
    ) -> (f64, (f64, f64, f64)) {
        let (x, y, z) = self.body_axes(sc);
        let (ps, pc) = fmath::asin_atan2_args(x.z);
        let (pitch, yaw) = fmath::atan2_2(ps, pc, x.y, x.x);
        let (gamma, roll) = fmath::atan2_2(a.e_v.z, a.cos_gamma, y.z, z.z);
        (gamma, (roll, pitch, yaw))
    }

    /// The body axes (x forward, y left, z up) with (sin α, cos α) given.
    #[inline]
    fn body_axes(&self, (sa, ca): (f64, f64)) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let x = self.e_x;
        let z = self.e_l * ca - self.e_v * sa;
        (x, z.cross(&x), z)
    }
}

/// Wind axes without angles (no trigonometry).
#[derive(Clone, Copy, Debug)]
pub(crate) struct WindAxes {
    pub airspeed: f64,
    pub e_v: Vector3<f64>,
    /// |e_v,xy| = cos γ_a.
    pub cos_gamma: f64,
    pub e_y: Vector3<f64>,
    pub e_l0: Vector3<f64>,
}

impl WindAxes {
    /// Axes of the air-relative velocity `va`; `None` below [`AIRSPEED_MIN`].
    #[inline]
    pub fn new(va: &Vector3<f64>) -> Option<Self> {
        let airspeed = va.norm();
        if airspeed.is_nan() || airspeed < AIRSPEED_MIN {
            return None;
        }
        let e_v = va * (1.0 / airspeed);
        let cos_gamma = (e_v.x * e_v.x + e_v.y * e_v.y).sqrt();
        let e_y = if cos_gamma > 1e-9 {
            let r = 1.0 / cos_gamma;
            Vector3::new(-e_v.y * r, e_v.x * r, 0.0)
        } else {
            Vector3::y()
        };
        let e_l0 = e_v.cross(&e_y);
        Some(Self {
            airspeed,
            e_v,
            cos_gamma,
            e_y,
            e_l0,
        })
    }

    /// γ_a = atan2(e_v,z, cos γ_a).
    pub fn gamma_air(&self) -> f64 {
        fmath::atan2(self.e_v.z, self.cos_gamma)
    }

    /// Lift axis e_l = cos φ e_l0 − sin φ e_y and thrust line e_x = cos α e_v + sin α e_l.
    #[inline]
    pub fn banked(&self, alpha: f64, bank: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (e_l, e_x, _) = self.banked_sc(alpha, bank);
        (e_l, e_x)
    }

    /// [`Self::banked`] and (sin α, cos α).
    #[inline]
    pub fn banked_sc(&self, alpha: f64, bank: f64) -> (Vector3<f64>, Vector3<f64>, (f64, f64)) {
        self.banked_with(alpha, fmath::sin_cos(bank))
    }

    /// [`Self::banked_sc`] with (sin φ, cos φ) given.
    #[inline]
    pub fn banked_with(
        &self,
        alpha: f64,
        (sp, cp): (f64, f64),
    ) -> (Vector3<f64>, Vector3<f64>, (f64, f64)) {
        let e_l = self.e_l0 * cp - self.e_y * sp;
        let (sa, ca) = fmath::sin_cos(alpha);
        (e_l, self.e_v * ca + e_l * sa, (sa, ca))
    }
}

/// Lift and drag at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroForces {
    /// Lift vector [N] (perpendicular to the relative wind, along e_l).
    pub lift: Vector3<f64>,
    /// Drag vector [N] (along −e_v).
    pub drag: Vector3<f64>,
    /// |lift| = q S C_L [N].
    pub lift_n: f64,
    /// |drag| = q S C_D [N].
    pub drag_n: f64,
    /// Lift coefficient C_L [-].
    pub c_l: f64,
    /// Drag coefficient C_D [-].
    pub c_d: f64,
    /// Dynamic pressure q = ½ ρ V² [Pa].
    pub dynamic_pressure_pa: f64,
    /// The wind axes used.
    pub frame: AirFrame,
}

impl AeroForces {
    /// Lift and drag for the wind axes `frame`.
    #[inline]
    pub fn new(p: &AircraftParams, frame: AirFrame) -> Self {
        let q = 0.5 * p.rho * frame.airspeed * frame.airspeed;
        let c_l = p.c_l(frame.alpha);
        let c_d = p.c_d(c_l);
        let lift_n = q * p.s_ref * c_l;
        let drag_n = q * p.s_ref * c_d;
        Self {
            lift: frame.e_l * lift_n,
            drag: -frame.e_v * drag_n,
            lift_n,
            drag_n,
            c_l,
            c_d,
            dynamic_pressure_pa: q,
            frame,
        }
    }

    /// Lift and drag of an aircraft moving at ground velocity `vel` in air of
    /// velocity `wind` at angle of attack `alpha` and bank `bank` (e.g. held on
    /// the carriage); zero force below [`AIRSPEED_MIN`].
    pub fn at(
        p: &AircraftParams,
        vel: &Vector3<f64>,
        wind: &Vector3<f64>,
        alpha: f64,
        bank: f64,
    ) -> Self {
        match AirFrame::new(vel, wind, alpha, bank) {
            Some(f) => Self::new(p, f),
            None => Self::zero(alpha, bank),
        }
    }

    pub(crate) fn zero(alpha: f64, bank: f64) -> Self {
        Self {
            lift: Vector3::zeros(),
            drag: Vector3::zeros(),
            lift_n: 0.0,
            drag_n: 0.0,
            c_l: 0.0,
            c_d: 0.0,
            dynamic_pressure_pa: 0.0,
            frame: AirFrame {
                airspeed: 0.0,
                gamma_air: 0.0,
                alpha,
                bank,
                e_v: Vector3::x(),
                e_y: Vector3::y(),
                e_l: Vector3::z(),
                e_x: Vector3::x(),
            },
        }
    }

    /// Vertical aerodynamic force in excess of the weight, (L + D)_z − m g [N]:
    /// the force an interface must hold down when the aircraft sits on the
    /// carriage (> 0 = it would lift off).
    pub fn hold_down_n(&self, p: &AircraftParams) -> f64 {
        self.lift.z + self.drag.z - p.weight()
    }
}

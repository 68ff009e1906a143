//! Force terms acting on a group of coupled bodies, resolved along the rail
//! (+x forward, ElektRail coordinates): eqs. 3–12 assembled as in eqs. 13/14.

use crate::cord::{self, Branch};
use crate::params::{EomForm, Parameters};

/// Which bodies move together as one (Table 1; "coupled bodies are treated as one body").
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Group {
    /// Bungee trolley (BT) coupled.
    pub trolley: bool,
    /// Carriage (C) coupled.
    pub carriage: bool,
    /// UAV mounted on the carriage.
    pub uav: bool,
}

impl Group {
    pub const BT_C: Group = Group {
        trolley: true,
        carriage: true,
        uav: false,
    };
    pub const BT_C_UAV: Group = Group {
        trolley: true,
        carriage: true,
        uav: true,
    };
    pub const C: Group = Group {
        trolley: false,
        carriage: true,
        uav: false,
    };
    pub const C_UAV: Group = Group {
        trolley: false,
        carriage: true,
        uav: true,
    };
    pub const BT: Group = Group {
        trolley: true,
        carriage: false,
        uav: false,
    };

    /// Mass of the group [kg].
    pub fn mass(&self, p: &Parameters) -> f64 {
        p.mass(self.trolley, self.carriage, self.uav)
    }

    /// Acceleration limit that applies [m/s²]: 5 g with the UAV on, else 10 g (§2.2).
    pub fn accel_limit(&self, p: &Parameters) -> f64 {
        if self.uav {
            p.a_max_uav
        } else {
            p.a_max_carriage
        }
    }
}

/// Which BLLS end the trolley belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// Acceleration BLLS: x = l_BLLS − x_bl (eq. 20); cords pull forward.
    Acceleration,
    /// Deceleration BLLS: x = x_br,i + x_bl (eq. 24); cords pull backward.
    Deceleration,
}

/// Rail-frame environment of the carriage. The defaults are the paper's fixed
/// ground in still air.
#[derive(Clone, Copy, Debug, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Environment {
    /// Rail inclination [rad]: right-handed rotation about the rail's lateral
    /// axis (x forward, z up), so positive pitch lowers the +x end and gravity
    /// pulls the carriage forward with g·sin(pitch). Same convention as
    /// `wave-motion`'s `RailKinematics::pitch_rad`.
    pub pitch: f64,
    /// Kinematic acceleration of the rail point along the rail axis, gravity excluded [m/s²].
    pub accel_along: f64,
    /// Kinematic acceleration of the rail point along the rail normal (up), gravity excluded [m/s²].
    pub accel_normal: f64,
    /// Headwind speed [m/s], added to the rail-relative speed to give v_aero.
    pub headwind: f64,
}

impl Environment {
    pub fn is_finite(&self) -> bool {
        self.pitch.is_finite()
            && self.accel_along.is_finite()
            && self.accel_normal.is_finite()
            && self.headwind.is_finite()
    }
}

/// Cord geometry and branch for a group that carries the trolley.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CordState {
    pub side: Side,
    /// Trolley position in BLLS coordinates [m].
    pub x_bl: f64,
    pub branch: Branch,
}

/// All force terms along +x [N] (and the normal force), one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct Forces {
    /// Group mass [kg].
    pub mass: f64,
    /// `F_e` [N]: total cord force n_bl·n_e·F_e,1 (eq. 3).
    pub f_e: f64,
    /// `F_e,c` [N]: effective cord force on the group along x, ±F_e/2·cos β (eqs. 4–5, 12).
    pub f_e_c: f64,
    /// `F_m` or `−F_br` [N]: motor force along x (Table 4).
    pub f_motor: f64,
    /// `T` [N]: UAV thrust along x (Table 4).
    pub f_thrust: f64,
    /// `F_drag,c` [N]: carriage drag along x (eq. 6).
    pub f_drag_c: f64,
    /// `R_x` [N]: UAV drag along x (eq. 7).
    pub r_x: f64,
    /// `R_z` [N]: UAV lift, upward (eq. 9).
    pub r_z: f64,
    /// `N` [N]: normal force magnitude on the rail (eq. 8), floored at zero.
    pub normal: f64,
    /// `F_μ` [N]: friction along x (eq. 10).
    pub f_mu: f64,
    /// Weight component along the inclined rail, +m·g·sin(pitch) [N] (offshore extension).
    pub f_gravity: f64,
    /// Inertial force of the accelerating rail frame, −m·a_along [N] (offshore extension).
    pub f_frame: f64,
}

impl Forces {
    /// Resultant along x [N].
    pub fn total(&self) -> f64 {
        self.f_e_c
            + self.f_motor
            + self.f_thrust
            + self.f_drag_c
            + self.r_x
            + self.f_mu
            + self.f_gravity
            + self.f_frame
    }
    /// Rail-relative acceleration ẍ [m/s²] (eqs. 13/14 solved for the inertial term).
    pub fn accel(&self) -> f64 {
        self.total() / self.mass
    }
}

/// √(x² + y²) without undue overflow or underflow, in IEEE operations only
/// (the same bits on every machine, unlike the platform libm's `hypot`):
/// Borges' corrected algorithm ("An improved algorithm for hypot(a, b)",
/// ACM TOMS 2020, MyHypot3) with the scaling and thresholds of glibc ≥ 2.35's
/// generic `hypot` (of which it gives the bits where that is built without
/// FMA, as on x86-64; measured equal over 10⁸ random pairs, see the test).
/// Error < 1 ulp.
pub fn hypot(x: f64, y: f64) -> f64 {
    // powers of two by their exponent bits
    const SCALE: f64 = f64::from_bits((1023 - 600) << 52); // 2⁻⁶⁰⁰
    const LARGE: f64 = f64::from_bits((1023 + 511) << 52); // 2⁵¹¹
    const TINY: f64 = f64::from_bits((1023 - 511) << 52); // 2⁻⁵¹¹
    const EPS: f64 = f64::from_bits((1023 - 54) << 52); // 2⁻⁵⁴
                                                        // ax ≥ ay ≥ 0, squares representable
    fn kernel(ax: f64, ay: f64) -> f64 {
        let mut h = (ax * ax + ay * ay).sqrt();
        let (t1, t2);
        if h <= 2.0 * ay {
            let delta = h - ay;
            t1 = ax * (2.0 * delta - ax);
            t2 = (delta - 2.0 * (ax - ay)) * delta;
        } else {
            let delta = h - ax;
            t1 = 2.0 * delta * (ax - 2.0 * ay);
            t2 = (4.0 * delta - ay) * ay + delta * delta;
        }
        h -= (t1 + t2) / (2.0 * h);
        h
    }
    if !(x.is_finite() && y.is_finite()) {
        return if x.is_infinite() || y.is_infinite() {
            f64::INFINITY
        } else {
            x + y
        };
    }
    let (x, y) = (x.abs(), y.abs());
    let (ax, ay) = if x < y { (y, x) } else { (x, y) };
    if ax > LARGE {
        if ay <= ax * EPS {
            return ax + ay;
        }
        return kernel(ax * SCALE, ay * SCALE) / SCALE;
    }
    if ay < TINY {
        if ax >= ay / EPS {
            return ax + ay;
        }
        return kernel(ax / SCALE, ay / SCALE) * SCALE;
    }
    if ay <= ax * EPS {
        return ax + ay;
    }
    kernel(ax, ay)
}

/// `sin β`, `cos β` of the rope to the pulley (eqs. 11–12), with |x_bl| as in eqs. 15–19.
pub fn beta(x_bl: f64, d: f64) -> (f64, f64) {
    let r = hypot(x_bl, d);
    if r == 0.0 {
        (0.0, 1.0)
    } else {
        (d / r, x_bl.abs() / r)
    }
}

/// Dynamic pressure × area helper: ½ ρ v|v| [N/m²].
fn q(rho: f64, v: f64) -> f64 {
    0.5 * rho * v * v.abs()
}

/// Evaluate every force term on `group` moving at rail-relative speed `v` [m/s].
/// `f_motor` and `thrust` are the drive forces along x [N]; `direction` is the
/// sign used for friction when v = 0 (the direction the group starts to move).
#[allow(clippy::too_many_arguments)]
pub fn forces(
    p: &Parameters,
    group: Group,
    cord: Option<CordState>,
    v: f64,
    f_motor: f64,
    thrust: f64,
    env: &Environment,
    direction: f64,
) -> (Forces, f64) {
    let trig = pitch_sin_cos(env.pitch);
    forces_trig(p, group, cord, v, f_motor, thrust, env, trig, direction)
}

/// (sin θ, cos θ) of the rail pitch θ = `env.pitch` [rad] as [`forces`] uses
/// them; fixed ground (θ = 0, the common case) without trigonometry. The
/// last pitch's pair is kept per thread: a coupling step holds one pitch
/// over the carriage's segment, its outputs and the motor command, which
/// all ask for it (the same values, so the same bits).
pub fn pitch_sin_cos(pitch: f64) -> (f64, f64) {
    use std::cell::Cell;
    thread_local! {
        // (θ bits, (sin θ, cos θ)); the initial key, +0, is answered above
        static LAST: Cell<(u64, (f64, f64))> = const { Cell::new((0, (0.0, 1.0))) };
    }
    if pitch == 0.0 {
        return (0.0, 1.0);
    }
    let bits = pitch.to_bits();
    LAST.with(|l| {
        let (k, sc) = l.get();
        if k == bits {
            sc
        } else {
            let sc = pitch.sin_cos();
            l.set((bits, sc));
            sc
        }
    })
}

/// [`forces`] with `(sin θ, cos θ)` = [`pitch_sin_cos`]`(env.pitch)` given:
/// a segment holds `env` over its interval, so its right-hand side takes
/// them once instead of at every evaluation (the same values).
#[allow(clippy::too_many_arguments)]
pub fn forces_trig(
    p: &Parameters,
    group: Group,
    cord: Option<CordState>,
    v: f64,
    f_motor: f64,
    thrust: f64,
    env: &Environment,
    (sin_p, cos_p): (f64, f64),
    direction: f64,
) -> (Forces, f64) {
    let m = group.mass(p);
    let s = if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        direction.signum()
    };
    let v_aero = v + env.headwind;
    let qa = q(p.rho_air, v_aero);
    let f_drag_c = if group.carriage {
        -p.c_d_c * p.a_c * qa
    } else {
        0.0
    };
    let (r_x, r_z) = if group.uav {
        (
            -p.c_d_uav * p.a_uav * qa,
            p.c_l_uav * p.a_uav * 0.5 * p.rho_air * v_aero * v_aero,
        )
    } else {
        (0.0, 0.0)
    };
    let g_n = p.g * cos_p + env.accel_normal;
    let (mut f_e, mut f_e_c, mut cord_normal, mut side) = (0.0, 0.0, 0.0, None);
    if let (true, Some(c)) = (group.trolley, cord) {
        let blls = match c.side {
            Side::Acceleration => &p.bls_acc,
            Side::Deceleration => &p.bls_dec,
        };
        f_e = blls.n_cords() * blls.f_e1(cord::x_e(c.x_bl), c.branch);
        let (sin_b, cos_b) = beta(c.x_bl, p.d);
        let along = 0.5 * f_e * cos_b;
        f_e_c = match c.side {
            Side::Acceleration => along,
            Side::Deceleration => -along,
        };
        cord_normal = 0.5 * f_e * sin_b;
        side = Some(c.side);
    }
    let raw_normal = m * g_n + cord_normal - r_z;
    let normal = raw_normal.max(0.0);
    let f_mu = match (p.eom_form, side) {
        (EomForm::AsPrinted, Some(sd)) => {
            // Eqs. 15–19 as printed: −(|x_bl| + μd)… and ±μ C_l terms with fixed signs.
            let weight = -p.mu * (m * g_n).max(0.0) * s;
            let cord_term = match sd {
                Side::Acceleration => p.mu * cord_normal,
                Side::Deceleration => -p.mu * cord_normal,
            };
            let lift_term = match sd {
                Side::Acceleration => p.mu * r_z * s,
                Side::Deceleration => -p.mu * r_z * s,
            };
            weight + cord_term + lift_term
        }
        _ => -p.mu * normal * s,
    };
    let f = Forces {
        mass: m,
        f_e,
        f_e_c,
        f_motor,
        f_thrust: thrust,
        f_drag_c,
        r_x,
        r_z,
        normal,
        f_mu,
        f_gravity: m * p.g * sin_p,
        f_frame: -m * env.accel_along,
    };
    (f, raw_normal)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pairs (x, y) of random sign, mantissa and exponent in 2^[lo, hi).
    fn pairs(n: usize, lo: i32, hi: i32) -> impl Iterator<Item = (f64, f64)> {
        let mut st = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            st ^= st << 13;
            st ^= st >> 7;
            st ^= st << 17;
            st
        };
        let mut draw = move || {
            let (m, e) = (next(), next());
            let exp = lo + (e % (hi - lo) as u64) as i32;
            let v = (1.0 + (m >> 12) as f64 / (1u64 << 52) as f64) * 2f64.powi(exp);
            if m & 1 == 1 {
                -v
            } else {
                v
            }
        };
        (0..n).map(move |_| (draw(), draw()))
    }

    /// √(x² + y²) to ≈ 1e-32 relative: x² + y² exactly as a double-double
    /// (fused multiply–adds), one Newton correction of the rounded root.
    /// For |x|, |y| in 2^[−500, 500) (no over/underflow of the squares).
    fn hypot_ref(x: f64, y: f64) -> f64 {
        let (xx, yy) = (x * x, y * y);
        let (ex, ey) = (x.mul_add(x, -xx), y.mul_add(y, -yy));
        let s = xx + yy;
        let bb = s - xx;
        let err = (xx - (s - bb)) + (yy - bb); // two-sum
        let lo = err + ex + ey;
        let r = s.sqrt();
        // (s + lo − r²) / 2r, r² exactly by fma
        let res = (s - r * r) - r.mul_add(r, -(r * r)) + lo;
        r + res / (2.0 * r)
    }

    #[test]
    fn hypot_is_within_an_ulp_and_handles_the_edges() {
        let (mut worst, mut not_nearest, mut libm_worst) = (0.0f64, 0, 0.0f64);
        for (x, y) in pairs(200_000, -60, 60).chain(pairs(50_000, -500, 500)) {
            let (h, r) = (hypot(x, y), hypot_ref(x, y));
            // the spacing of doubles at r (below a power of two: the finer one)
            let ulp = r - f64::from_bits(r.to_bits() - 1);
            let e = (h - r).abs() / ulp;
            worst = worst.max(e);
            not_nearest += (e > 0.5) as usize;
            libm_worst = libm_worst.max((x.hypot(y) - r).abs() / ulp);
        }
        println!("worst {worst} ulp, {not_nearest} of 250000 not the nearest; platform libm's worst {libm_worst} ulp");
        // Borges: correctly rounded in most cases, within 1 ulp always
        assert!(
            worst <= 1.0 && not_nearest < 250,
            "hypot off by {worst} ulp, {not_nearest} not the nearest"
        );
        // widely varying and equal magnitudes, exact cases
        assert_eq!(hypot(3.0, -4.0), 5.0);
        assert_eq!(hypot(-0.0, 0.0), 0.0);
        assert_eq!(hypot(1e10, 1e-10), 1e10);
        assert_eq!(hypot(-7.5, 0.0), 7.5);
        // beyond the squares' range: scaled, no overflow or underflow
        assert_eq!(hypot(3e300, 4e300), 5e300);
        let big = hypot(f64::MAX, f64::MAX);
        assert!(big.is_infinite(), "{big}");
        assert!((hypot(f64::MAX, 1.0) - f64::MAX).abs() == 0.0);
        let tiny = hypot(3e-320, 4e-320);
        assert!((tiny - 5e-320).abs() <= 1e-323, "{tiny:e}");
        assert!((hypot(3e-200, 4e-200) - 5e-200).abs() <= 1e-215);
        assert_eq!(hypot(f64::INFINITY, f64::NAN), f64::INFINITY);
        assert_eq!(hypot(f64::NAN, f64::NEG_INFINITY), f64::INFINITY);
        assert!(hypot(f64::NAN, 1.0).is_nan());
    }

    /// A measurement of this machine, not a property of the model: the
    /// portable hypot against the platform's (glibc ≥ 2.35 without FMA gives
    /// the same bits; other libms may not). `cargo test -p elektrail-model
    /// --release -- --ignored hypot_bits`
    #[test]
    #[ignore]
    fn hypot_bits_match_the_platform_libm() {
        let mut differ = 0;
        let n = 100_000_000;
        for (x, y) in pairs(n, -30, 30) {
            differ += (hypot(x, y).to_bits() != x.hypot(y).to_bits()) as usize;
        }
        println!("{differ} of {n} pairs differ from the platform libm's hypot");
        assert_eq!(differ, 0);
    }

    #[test]
    fn beta_geometry() {
        let (s, c) = beta(8.0, 0.25);
        assert!((s * s + c * c - 1.0).abs() < 1e-15);
        assert!((s - 0.25 / (64.0f64 + 0.0625).sqrt()).abs() < 1e-15);
    }

    #[test]
    fn drag_and_lift_at_sync_speed() {
        let p = Parameters::default();
        let (f, _) = forces(
            &p,
            Group::C_UAV,
            None,
            25.0,
            0.0,
            0.0,
            &Environment::default(),
            1.0,
        );
        // eqs. 6, 7, 9 by hand
        assert!((f.f_drag_c + 0.82 * 1.225 * 1.53 * 625.0 / 2.0).abs() < 1e-9);
        assert!((f.r_x + 0.15 * 1.225 * 14.4 * 625.0 / 2.0).abs() < 1e-9);
        assert!((f.r_z - 1.5 * 1.225 * 14.4 * 625.0 / 2.0).abs() < 1e-9);
        // lift relieves the normal force (eq. 8, C and UAV)
        assert!((f.normal - (867.0 * 9.81 - f.r_z)).abs() < 1e-9);
        assert!((f.f_mu + 0.1 * f.normal).abs() < 1e-9);
    }

    #[test]
    fn as_printed_flips_only_documented_terms() {
        let mut p = Parameters::default();
        let c = CordState {
            side: Side::Acceleration,
            x_bl: 6.0,
            branch: Branch::Rebound,
        };
        let (a, _) = forces(
            &p,
            Group::BT_C,
            Some(c),
            10.0,
            4000.0,
            0.0,
            &Environment::default(),
            1.0,
        );
        p.eom_form = EomForm::AsPrinted;
        let (b, _) = forces(
            &p,
            Group::BT_C,
            Some(c),
            10.0,
            4000.0,
            0.0,
            &Environment::default(),
            1.0,
        );
        let cord_normal = 0.5 * a.f_e * beta(6.0, 0.25).0;
        assert!((b.f_mu - a.f_mu - 2.0 * 0.1 * cord_normal).abs() < 1e-9);
    }
}

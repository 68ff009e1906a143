//! The coupling tolerance of the offshore landing through the FMUs
//! (docs/fmi-layer.md, "Coupling tolerance"), shared by tests/landing_mode.rs
//! and tests/ssp_coupled.rs: how far a coupled run's margins may be from
//! `elektrail land`'s, derived from the communication step H and the run's
//! own largest changes over one step.
//!
//! UavApproach steps its aircraft on the landing's own grid (the step
//! schedule ElektRail outputs, `elektrail_offshore::Coupling::step_at`), and
//! the controller takes its decisions, carriage steps and actuator steps on
//! that grid too, so what is left is the extrapolation of the held inputs
//! over H:
//!
//! (i) the aircraft judged at a grid point is extrapolated from the start of
//! its communication step: position error ≤ ½ |Δv| H (= ½ a H²), velocity ≤
//! |Δv| (= a H), attitude ≤ |Δatt| (= ω H), each over its criterion's
//! tolerance;
//!
//! (ii) only when a grid step does not consist of whole communication steps
//! (H does not divide 40, 20, 5 and 50 ms): a navigation sample the landing
//! uses at a grid point inside a communication step reaches the actuators up
//! to H late, so their command differs by its innovation J for ≤ H: the
//! lateral servo (bandwidth ω_b, rate feed-forward) ends off by ≤
//! (1 − e^{−ω_b H}) J_y + H J_vy, the yaw servo by ≤ (1 − e^{−ω_b H}) J_yaw,
//! the vertical one's complementary filter (τ_z, τ_v) by ≤ (H/τ_z) J_z in
//! height and (H/τ_v) J_vz in speed; each error decays with its time
//! constant, and one sample comes per 1/rate, so at worst (all of one sign)
//! they add up to 1/(1 − e^{−ω/rate}) times one; the vertical servo follows
//! the filter: position ≤ Δz_f + Δv_f/ω_b, rate ≤ 2 (ω_b Δz_f + Δv_f);
//!
//! (iii) the carriage's mid-step platform inputs in the window's steps are
//! extrapolated over τ_e = H − dt_window/2 when that is > 0 (otherwise
//! interpolated between communication points, O(H⁶)): the deck's
//! acceleration at the carriage is off by ≤ j τ_e (j: the platform's linear
//! jerk plus its angular jerk over the lever arm to the rail's far end) for
//! at most the fine span T: the carriage's position by ≤ ½ j τ_e T², its
//! speed by ≤ j τ_e T (added to dx and dvx);
//!
//! the carriage's margins (stop, peak accelerations, cord strain) are
//! quantities of the BLLS deceleration that scale at most with the square of
//! the relative speed v at the capture: ≤ (1 − margin) 2 Δv/v, Δv the dvx
//! error, plus the carriage position error over the rail length.
//!
//! These bound a coupled run's distance to the landing on the platform's
//! exact motion, which is what the FMUs carry (PlatformMotion's outputs at
//! every communication point). `land` itself interpolates its deck between
//! nodes `coupling.deck_node_s` apart (quintic Hermite, error O(node⁶) in
//! displacement, O(node⁴) in acceleration): against `land`'s record a
//! coupled run may differ by that too, the landing's own deck-node error,
//! measured per landing as the margins' distance to the same landing on the
//! exact deck ([`exact_deck`], [`deck_node_error`]; triangle inequality).
#![allow(dead_code)]

use elektrail_fmu::models::elektrail_landing::{MARGIN_KEYS, MARGIN_NOT_JUDGED};
use elektrail_offshore::criteria::wrap_pi;
use elektrail_offshore::interface::VerticalFilter;
use elektrail_offshore::{LandingInputs, LandingRecord};

/// UavApproach's outputs the tolerance needs at one communication point.
pub const SERIES: [&str; 13] = [
    "uav.vx",
    "uav.vy",
    "uav.vz",
    "uav.roll",
    "uav.pitch",
    "uav.yaw",
    "nav.x",
    "nav.y",
    "nav.z",
    "nav.vx",
    "nav.vy",
    "nav.vz",
    "nav.yaw",
];

/// The largest changes of UavApproach's outputs and the platform's
/// accelerations between consecutive communication points from the start
/// of the fine steps to the end of the window (where the criteria are judged
/// and the actuators track).
#[derive(Clone, Debug, Default)]
pub struct Changes {
    /// The communication step [s].
    pub h: f64,
    /// max |Δ uav.vx|, |Δ uav.vy|, |Δ uav.vz| [m/s]
    pub dv: [f64; 3],
    /// max |Δ uav.roll|, |Δ uav.pitch|, |Δ uav.yaw| [rad]
    pub datt: [f64; 3],
    /// The navigation innovation: max |Δ nav.p − nav.v H| [m] (x, y, z),
    /// max |Δ nav.v| [m/s], max |Δ nav.yaw| [rad].
    pub j_pos: [f64; 3],
    pub j_vel: [f64; 3],
    pub j_yaw: f64,
    /// max |Δ platform.*_acc| (surge, sway, heave [m/s²], roll, pitch, yaw
    /// [rad/s²]).
    pub dacc: [f64; 6],
    /// The fine span's length (window end − fine start) [s].
    pub t_fine: f64,
    prev: Option<([f64; 13], [f64; 6])>,
}

impl Changes {
    pub fn new(h: f64) -> Self {
        Self {
            h,
            ..Self::default()
        }
    }

    /// One communication point at master time `t`: ElektRail's
    /// `landing.fine_from` and `landing.window_end`, UavApproach's
    /// `nav.valid` and [`SERIES`], the platform's accelerations.
    pub fn note(
        &mut self,
        t: f64,
        fine_from: f64,
        window_end: f64,
        nav_valid: bool,
        row: [f64; 13],
        acc: [f64; 6],
    ) {
        let h = self.h;
        if !(t >= fine_from - h && t <= window_end + h && nav_valid) {
            return;
        }
        if let Some((p, a)) = &self.prev {
            let mut c = [0.0; 13];
            for i in 0..13 {
                c[i] = if (6..9).contains(&i) {
                    row[i] - p[i] - p[i + 3] * h
                } else if i == 5 || i == 12 {
                    wrap_pi(row[i] - p[i])
                } else {
                    row[i] - p[i]
                }
                .abs();
            }
            let mx = |x: &mut f64, y: f64| *x = x.max(y);
            for i in 0..3 {
                mx(&mut self.dv[i], c[i]);
                mx(&mut self.datt[i], c[3 + i]);
                mx(&mut self.j_pos[i], c[6 + i]);
                mx(&mut self.j_vel[i], c[9 + i]);
            }
            mx(&mut self.j_yaw, c[12]);
            for i in 0..6 {
                mx(&mut self.dacc[i], (acc[i] - a[i]).abs());
            }
        }
        self.prev = Some((row, acc));
        self.t_fine = window_end - fine_from;
    }
}

/// The derived tolerance of every margin (in `MARGIN_KEYS` order) of a
/// coupled run with changes `c` against the landing `rec` (module docs).
pub fn derived_tolerance(c: &Changes, rec: &LandingRecord) -> [f64; 12] {
    let h = c.h;
    let tol = rec.inputs.tolerances;
    let ia = &rec.inputs.interface;
    let cp = rec.inputs.coupling;
    let divides = [cp.dt_approach_s, cp.dt_s, cp.dt_window_s, cp.dt_rail_s]
        .iter()
        .all(|g| ((g / h).round() * h - g).abs() < 1e-9);
    // (ii) only when a grid point lies strictly inside a communication step
    let late = if divides { 0.0 } else { 1.0 };
    let gain = |w: f64| 1.0 - (-w * h).exp();
    // one late sample's error decays as e^{-w t}; one sample per 1/rate,
    // all of the same sign at worst: the errors add up to 1/(1 - e^{-w/rate})
    let t_s = 1.0 / rec.inputs.nav.rate_hz;
    let acc = |w: f64| 1.0 / (1.0 - (-w * t_s).exp());
    let (tau_z, tau_v) = (VerticalFilter::TAU_Z_S, VerticalFilter::TAU_V_S);
    let e_pos = |i: usize| 0.5 * c.dv[i] * h;
    let w_lat = ia.lateral.bandwidth_rad_s;
    let lat = late * (gain(w_lat) * c.j_pos[1] + h * c.j_vel[1]) * acc(w_lat);
    // the filter's height and speed errors, then the servo following them
    // (|e| ≤ |e_c| + |e_ff|/ω, |ė| ≤ 2ω|e_c| + 2|e_ff|)
    let dz_f = (h / tau_z) * c.j_pos[2] * acc(1.0 / tau_z);
    let dv_f = (h / tau_v) * c.j_vel[2] * acc(1.0 / tau_v);
    let w_v = ia.vertical.bandwidth_rad_s;
    let vert_pos = late * (dz_f + dv_f / w_v);
    let vert_rate = late * 2.0 * (w_v * dz_f + dv_f);
    let w_yaw = ia.yaw.bandwidth_rad_s;
    let yaw = late * gain(w_yaw) * c.j_yaw * acc(w_yaw);
    // the along-track motor tracker (ω_t, ζ_t): a late sample's command is
    // off by m (ω_t² J_x + 2 ζ_t ω_t J_vx) for ≤ H (the clamp at F_m, F_br
    // only lowers it), the carriage's speed by ≤ H a_e and position by
    // ≤ ½ H² a_e; the closed loop then carries a speed error Δv₀ with
    // |v| ≤ Δv₀ e^{−ζ ω t} / √(1 − ζ²) and |x| ≤ Δv₀ / ω_d, ω_d = ω √(1 − ζ²)
    let tr = elektrail_offshore::sync::Tracker::default();
    let (w_t, z_t) = (tr.omega, tr.zeta);
    let sq = (1.0 - z_t * z_t).sqrt();
    let a_e = w_t * w_t * c.j_pos[0] + 2.0 * z_t * w_t * c.j_vel[0];
    let track_vel = late * h * a_e / sq * acc(z_t * w_t);
    let track_pos = late * (0.5 * h * h * a_e + h * a_e / (w_t * sq)) * acc(z_t * w_t);
    // (iii)
    let sea = rec.inputs.sea.as_ref().expect("a sea");
    let lever = sea.rail.x_m.abs() + rec.rail_length_m + sea.rail.z_m.abs();
    let jerk = (c.dacc[0] + c.dacc[2] + lever * (c.dacc[3] + c.dacc[4])) / h;
    let tau_e = (h - 0.5 * cp.dt_window_s).max(0.0);
    let car_pos = 0.5 * jerk * tau_e * c.t_fine * c.t_fine;
    let car_vel = jerk * tau_e * c.t_fine;
    let dv_x = c.dv[0] + car_vel + track_vel;
    let capture = |m: f64| {
        (1.0 - m).max(0.0) * 2.0 * dv_x / rec.v_sync_m_s + (car_pos + track_pos) / rec.rail_length_m
    };
    let mut t = [
        (e_pos(0) + car_pos + track_pos) / tol.dx_m,
        (e_pos(1) + lat) / tol.dy_m,
        dv_x / tol.dvx_m_s,
        (c.dv[2] + vert_rate) / tol.sink_rate_m_s,
        (e_pos(2) + vert_pos) / tol.dz_m,
        (c.datt[2] + yaw) / tol.dyaw_rad,
        c.datt[1] / tol.dpitch_rad,
        c.datt[0] / tol.droll_rad,
        0.0,
        0.0,
        0.0,
        0.0,
    ];
    for (i, k) in MARGIN_KEYS.iter().enumerate().skip(8) {
        t[i] = capture(rec.margins[k.key()]);
    }
    t
}

/// `inp` on the platform's exact motion: the deck synthesised at every
/// evaluation (`coupling.deck_node_s = 0`) instead of interpolated between
/// nodes, as the FMUs get it.
pub fn exact_deck(inp: &LandingInputs) -> LandingInputs {
    let mut e = inp.clone();
    e.coupling.deck_node_s = 0.0;
    e
}

/// A record's margins in `MARGIN_KEYS` order (a criterion not judged, −∞ in
/// the record, as the FMU outputs it: `MARGIN_NOT_JUDGED`).
pub fn margins_of(r: &LandingRecord) -> [f64; 12] {
    let mut m = [0.0; 12];
    for (v, c) in m.iter_mut().zip(MARGIN_KEYS) {
        *v = r.margins[c.key()].max(MARGIN_NOT_JUDGED);
    }
    m
}

/// The landing's own deck-node error per margin (module docs): |Δ margin|
/// between `land`'s record `rec` and the same landing on the exact deck
/// `exact` (`land(&exact_deck(inp), seed)`). Panics unless both decide the
/// same at the same capture instant (then the deck nodes moved the capture,
/// and the margins of the two are of different instants: not an error bound).
pub fn deck_node_error(rec: &LandingRecord, exact: &LandingRecord) -> [f64; 12] {
    let instant = match (rec.capture_time_s, exact.capture_time_s) {
        (Some(x), Some(y)) => (x - y).abs() < 1e-9,
        (x, y) => x == y,
    };
    assert!(
        instant
            && (rec.result, &rec.first_failed, rec.wave_off)
                == (exact.result, &exact.first_failed, exact.wave_off),
        "the landing's deck nodes (deck_node_s {} s) move its decision or capture instant: {:?} {:?} {:?} at {:?} against {:?} {:?} {:?} at {:?} on the exact deck",
        rec.inputs.coupling.deck_node_s,
        rec.result,
        rec.first_failed,
        rec.wave_off,
        rec.capture_time_s,
        exact.result,
        exact.first_failed,
        exact.wave_off,
        exact.capture_time_s
    );
    let (a, b) = (margins_of(rec), margins_of(exact));
    std::array::from_fn(|i| {
        if a[i] == b[i] {
            0.0
        } else {
            (a[i] - b[i]).abs()
        }
    })
}

/// Largest ratio |Δ margin| / tolerance over the criteria (equal margins,
/// e.g. both −1e300, count 0) and its criterion. A NaN anywhere (a margin of
/// either run, or the tolerance) is infinitely far: it must fail the
/// `ratio <= 1` assertions, not count as 0 (review 5 F5).
pub fn worst_ratio(a: &[f64; 12], b: &[f64; 12], tol: &[f64; 12]) -> (f64, &'static str) {
    let mut w = (0.0, "");
    for i in 0..12 {
        let r = if a[i].is_nan() || b[i].is_nan() || tol[i].is_nan() {
            f64::INFINITY
        } else if a[i] == b[i] {
            0.0
        } else {
            (a[i] - b[i]).abs() / tol[i]
        };
        if r > w.0 || (r.is_infinite() && w.1.is_empty()) {
            w = (r, MARGIN_KEYS[i].key());
        }
    }
    w
}

/// `a + b` elementwise (the tolerance between two coupled runs: each is a
/// bound on its distance to the same landing).
pub fn sum(a: &[f64; 12], b: &[f64; 12]) -> [f64; 12] {
    std::array::from_fn(|i| a[i] + b[i])
}

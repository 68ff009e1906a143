//! Deck kinematics where the carriage is.
//!
//! The platform's rigid-body motion is synthesised sparsely (every
//! [`DeckSampler::node_s`], default 0.4 s = `Coupling::deck_node_s`; the
//! successive nodes by the phasor recurrence of
//! `wave_motion::PlatformMotion::rigid_series`, no sin/cos per node, only
//! the six DOFs' outputs: no wave elevation, no reference-rail kinematics) and
//! interpolated in between with
//! quintic Hermite polynomials that match displacement, velocity and
//! acceleration at both nodes (the synthesis gives all three exactly), so the
//! interpolated velocity and acceleration are the derivatives of the
//! interpolated displacement. Platform periods are ≥ 4 s; the error is
//! bounded by the motion's sixth derivative ([`hermite5_error_bound`]) and
//! measured against full-rate synthesis in the tests and the landing
//! benchmark.
//!
//! From the rigid motion, [`DeckPoint::at`] gives the rail kinematics at the
//! carriage's *current* position along the rail (the lever arm of pitch and
//! roll, `wave_motion::rail_kinematics` at a moved reference point) and the
//! interface point's position, velocity and attitude in the approach frame A
//! (inertial, platform mean position; origin at the mean capture-zone
//! interface point; x along the mean rail axis, y left, z up).

use wave_motion::{
    rail_kinematics_sc, PlatformMotion, RailConfig, RailKinematics, RigidMotion, RigidSeries,
};

/// Quintic Hermite basis and its first two derivatives at s ∈ [0, 1]:
/// `[x0, h v0, h² a0, x1, h v1, h² a1]` weights (the definition
/// [`Hermite5`]'s power form is checked against).
#[cfg(test)]
fn hermite5(s: f64) -> ([f64; 6], [f64; 6], [f64; 6]) {
    let s2 = s * s;
    let s3 = s2 * s;
    let s4 = s3 * s;
    let s5 = s4 * s;
    let h = [
        1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5,
        s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5,
        0.5 * (s2 - 3.0 * s3 + 3.0 * s4 - s5),
        10.0 * s3 - 15.0 * s4 + 6.0 * s5,
        -4.0 * s3 + 7.0 * s4 - 3.0 * s5,
        0.5 * (s3 - 2.0 * s4 + s5),
    ];
    let d = [
        -30.0 * s2 + 60.0 * s3 - 30.0 * s4,
        1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s4,
        0.5 * (2.0 * s - 9.0 * s2 + 12.0 * s3 - 5.0 * s4),
        30.0 * s2 - 60.0 * s3 + 30.0 * s4,
        -12.0 * s2 + 28.0 * s3 - 15.0 * s4,
        0.5 * (3.0 * s2 - 8.0 * s3 + 5.0 * s4),
    ];
    let dd = [
        -60.0 * s + 180.0 * s2 - 120.0 * s3,
        -36.0 * s + 96.0 * s2 - 60.0 * s3,
        0.5 * (2.0 - 18.0 * s + 36.0 * s2 - 20.0 * s3),
        60.0 * s - 180.0 * s2 + 120.0 * s3,
        -24.0 * s + 84.0 * s2 - 60.0 * s3,
        0.5 * (6.0 * s - 24.0 * s2 + 20.0 * s3),
    ];
    (h, d, dd)
}

/// Sparse, lazily extended samples of the platform's rigid-body motion,
/// interpolated to any time (quintic Hermite). `None` motion = fixed ground.
#[derive(Debug, Clone)]
pub struct DeckSampler {
    motion: Option<PlatformMotion>,
    /// Sea-state time of landing time 0 [s].
    t_sea0: f64,
    /// Node spacing [s].
    pub node_s: f64,
    /// Nodes k0, k0 + 1, … (node k at landing time `t_first + k node_s`),
    /// synthesised on first use.
    nodes: Vec<RigidMotion>,
    /// The recurrence that gives the next node (from node k0 on).
    series: Option<RigidSeries>,
    k0: Option<usize>,
    t_first: f64,
    /// Full-rate evaluation (every call synthesises): the reference for the
    /// interpolation error.
    pub full_rate: bool,
    /// Number of synthesised samples so far.
    pub n_synthesised: usize,
    /// The last interpolated instant and its motion.
    last: Option<(f64, RigidMotion)>,
    /// The interval of the last interpolation and its polynomial.
    interval: Option<(usize, Hermite5)>,
}

impl DeckSampler {
    /// Sampler of `motion` (or fixed ground); landing time t maps to sea time
    /// `t_sea0 + t`; nodes every `node_s` [s] from landing time `t_first`.
    pub fn new(motion: Option<PlatformMotion>, t_sea0: f64, node_s: f64, t_first: f64) -> Self {
        Self {
            motion,
            t_sea0,
            node_s,
            nodes: Vec::new(),
            series: None,
            k0: None,
            t_first,
            full_rate: false,
            n_synthesised: 0,
            last: None,
            interval: None,
        }
    }

    /// The platform motion model, if any.
    pub fn motion(&self) -> Option<&PlatformMotion> {
        self.motion.as_ref()
    }

    /// Sea-state time of landing time `t` [s].
    pub fn sea_time(&self, t: f64) -> f64 {
        self.t_sea0 + t
    }

    fn synth(&mut self, k: usize) -> RigidMotion {
        let t = self.t_first + k as f64 * self.node_s;
        self.n_synthesised += 1;
        self.motion
            .as_ref()
            .map(|m| m.sample(self.t_sea0 + t).motion)
            .unwrap_or_default()
    }

    fn node(&mut self, k: usize) -> RigidMotion {
        let k0 = *self.k0.get_or_insert(k);
        if k < k0 {
            return self.synth(k); // earlier than the first use: not cached
        }
        if self.series.is_none() {
            let t0 = self.t_sea0 + self.t_first + k0 as f64 * self.node_s;
            self.series = self
                .motion
                .as_ref()
                .and_then(|m| m.rigid_series(t0, self.node_s).ok());
        }
        while self.nodes.len() <= k - k0 {
            let m = match self.series.as_mut() {
                Some(s) => {
                    self.n_synthesised += 1;
                    s.next_motion()
                }
                None => self.synth(k0 + self.nodes.len()),
            };
            self.nodes.push(m);
        }
        self.nodes[k - k0]
    }

    /// Rigid-body motion at landing time `t` [s].
    pub fn rigid(&mut self, t: f64) -> RigidMotion {
        let Some(m) = &self.motion else {
            return RigidMotion::default();
        };
        if self.full_rate {
            self.n_synthesised += 1;
            return m.sample(self.t_sea0 + t).motion;
        }
        if let Some((tl, m)) = self.last {
            if tl == t {
                return m;
            }
        }
        let u = ((t - self.t_first) / self.node_s).max(0.0);
        // u ≥ 0 (NaN → 0 by the max): truncation is ⌊u⌋ without libm's floor
        let k = (u as usize).min(10_000_000);
        let s = (u - k as f64).clamp(0.0, 1.0);
        // the interval's polynomial in place (≈ 0.7 kB: not copied per call)
        if !matches!(self.interval, Some((ki, _)) if ki == k) {
            let (a, b) = (self.node(k), self.node(k + 1));
            self.interval = Some((k, Hermite5::new(&a, &b, self.node_s)));
        }
        let out = self
            .interval
            .as_ref()
            .map_or_else(RigidMotion::default, |(_, poly)| poly.at(s));
        self.last = Some((t, out));
        out
    }
}

/// The rigid motion at fraction `s` ∈ [0, 1] of an interval of length `h`
/// [s] between the motions `a` and `b` at its ends: the quintic Hermite
/// interpolant of displacement, velocity and acceleration (exact for
/// quintics; error O(h⁶) in displacement). The deck sampler's nodes and a
/// co-simulation's communication points ([`crate::landing_controller::ExtrapolatedMotion`]).
pub(crate) fn hermite5_between(a: &RigidMotion, b: &RigidMotion, h: f64, s: f64) -> RigidMotion {
    Hermite5::new(a, b, h).at(s)
}

/// Bounds on the error of the quintic Hermite interpolant ([`Hermite5`]) of
/// a function f over an interval of length `h` [s] in (displacement,
/// velocity, acceleration), given `m6` ≥ max |f⁽⁶⁾| on it (for platform
/// motion `wave_motion::PlatformMotion::derivative_bound(dof, 6)`):
/// `m6 h⁶/46080`, `m6 h⁵/1920`, `m6 h⁴/96`.
///
/// The error e = f − p and its first two derivatives vanish at both ends, so
/// (Hermite's remainder) e(t) = f⁽⁶⁾(ξ)/6! (t−a)³(t−b)³, at most (h/2)⁶
/// in the product. By Rolle e′ has a third zero c inside, so p′ interpolates
/// f′ at a, a, c, b, b: e′ = f⁽⁶⁾(ξ′)/5! (t−a)²(t−c)(t−b)², ≤ (h/2)⁴ h; and
/// e″ has zeros a < d₁ < d₂ < b (Rolle on e′), so e″ = f⁽⁶⁾(ξ″)/4!
/// (t−a)(t−d₁)(t−d₂)(t−b), ≤ (h/2)² h². The error scales as h⁶, h⁵, h⁴.
pub fn hermite5_error_bound(m6: f64, h: f64) -> [f64; 3] {
    let h2 = h * h;
    let h4 = h2 * h2;
    [m6 * h4 * h2 / 46080.0, m6 * h4 * h / 1920.0, m6 * h4 / 96.0]
}

/// The quintic Hermite interpolant of one interval in power form: per DOF
/// the polynomial in s ∈ [0, 1] of the displacement and of its first two
/// derivatives (divided by h and h², so they are the velocity and the
/// acceleration), for evaluation by Horner's rule. The coefficients are the
/// Hermite basis of [`hermite5`] expanded in powers of s; built once per
/// interval, so an interval's many evaluations pay only the Horner sums.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Hermite5 {
    /// x(s) = Σ p[j] s^j.
    p: [[f64; 6]; 6],
    /// v(s) = Σ dp[j] s^j = x'(s) / h.
    dp: [[f64; 5]; 6],
    /// a(s) = Σ ddp[j] s^j = x''(s) / h².
    ddp: [[f64; 4]; 6],
    /// Whether the DOF moves: false where every coefficient is +0 (a DOF the
    /// sea does not excite), whose Horner sums are +0 for any finite s, the
    /// default [`RigidMotion`]'s value: not evaluated.
    live: [bool; 6],
}

impl Hermite5 {
    /// The interpolant between the motions `a` and `b` at the ends of an
    /// interval of length `h` [s].
    pub(crate) fn new(a: &RigidMotion, b: &RigidMotion, h: f64) -> Self {
        let mut out = Hermite5 {
            p: [[0.0; 6]; 6],
            dp: [[0.0; 5]; 6],
            ddp: [[0.0; 4]; 6],
            live: [true; 6],
        };
        let (ih, ih2) = (1.0 / h, 1.0 / (h * h));
        for i in 0..6 {
            let (x0, v0, a0) = (a.disp[i], h * a.vel[i], h * h * a.acc[i]);
            let (x1, v1, a1) = (b.disp[i], h * b.vel[i], h * h * b.acc[i]);
            let p = [
                x0,
                v0,
                0.5 * a0,
                -10.0 * x0 - 6.0 * v0 - 1.5 * a0 + 10.0 * x1 - 4.0 * v1 + 0.5 * a1,
                15.0 * x0 + 8.0 * v0 + 1.5 * a0 - 15.0 * x1 + 7.0 * v1 - a1,
                -6.0 * x0 - 3.0 * v0 - 0.5 * a0 + 6.0 * x1 - 3.0 * v1 + 0.5 * a1,
            ];
            out.p[i] = p;
            // h > 0: all p +0 makes dp and ddp +0 too
            out.live[i] = p.iter().any(|c| c.to_bits() != 0);
            out.dp[i] = [p[1], 2.0 * p[2], 3.0 * p[3], 4.0 * p[4], 5.0 * p[5]].map(|c| c * ih);
            out.ddp[i] = [2.0 * p[2], 6.0 * p[3], 12.0 * p[4], 20.0 * p[5]].map(|c| c * ih2);
        }
        out
    }

    /// The motion at fraction `s` ∈ [0, 1] of the interval.
    pub(crate) fn at(&self, s: f64) -> RigidMotion {
        fn horner<const N: usize>(c: &[f64; N], s: f64) -> f64 {
            c.iter().rev().fold(0.0, |acc, &c| acc * s + c)
        }
        let mut out = RigidMotion::default();
        for i in (0..6).filter(|&i| self.live[i]) {
            out.disp[i] = horner(&self.p[i], s);
            out.vel[i] = horner(&self.dp[i], s);
            out.acc[i] = horner(&self.ddp[i], s);
        }
        out
    }
}

/// Geometry of the rail on the deck: where the capture zone is and how high
/// the interface sits above the rail.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailGeometry {
    /// The rail's reference point = the capture zone (body axes) and axis heading.
    pub rail: RailConfig,
    /// Rail coordinate x of the capture zone [m] (the carriage's x at the
    /// start of the synchronisation window on fixed ground).
    pub x_capture: f64,
    /// Height of the interface point above the rail [m].
    pub interface_height_m: f64,
    /// sin/cos of the rail's axis heading, kept with the heading they are of
    /// (recomputed by [`DeckPoint::at`] if `rail.axis_heading_rad` changed).
    pub heading_trig: HeadingTrig,
}

impl RailGeometry {
    /// The geometry of `rail` with the capture zone at rail x `x_capture`
    /// [m] and the interface `interface_height_m` [m] above the rail.
    pub fn new(rail: RailConfig, x_capture: f64, interface_height_m: f64) -> Self {
        Self {
            rail,
            x_capture,
            interface_height_m,
            heading_trig: HeadingTrig::of(rail.axis_heading_rad),
        }
    }
}

/// (sin ψ, cos ψ) of a rail axis heading ψ [rad] as [`DeckPoint::at`] uses
/// them (for the frame-A rotation and the rail kinematics alike), computed
/// once per geometry instead of per deck point. Portable
/// (`wave_motion::fmath::sin_cos`, not the platform's libm), so a landing's
/// records at a heading ≠ 0 are the same bits on every platform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadingTrig {
    /// ψ [rad] they are of.
    psi: f64,
    sc: (f64, f64),
}

impl HeadingTrig {
    /// The sines and cosines of `psi` [rad].
    pub fn of(psi: f64) -> Self {
        Self {
            psi,
            sc: wave_motion::fmath::sin_cos(psi),
        }
    }

    /// Those of `psi`: the kept ones if `psi` is the heading they are of
    /// (bit for bit), else computed.
    fn for_heading(&self, psi: f64) -> Self {
        if self.psi.to_bits() == psi.to_bits() {
            *self
        } else {
            Self::of(psi)
        }
    }
}

/// Deck quantities at the carriage, one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DeckPoint {
    /// Rail kinematics at the carriage's rail point (for the carriage model),
    /// with the Coriolis term −2 θ̇_r v of moving along the pitching rail
    /// added to `accel_normal`.
    pub rail: RailKinematics,
    /// Interface point (actuators at zero) in frame A [m].
    pub pos: [f64; 3],
    /// Its velocity in frame A [m/s] (carriage speed along the rail included).
    pub vel: [f64; 3],
    /// The deck's kinematic acceleration at the interface point in frame A
    /// [m/s²] (the carriage's own motion along the rail excluded).
    pub acc: [f64; 3],
    /// Deck yaw at the rail [rad].
    pub yaw: f64,
}

impl DeckPoint {
    /// Deck at carriage rail coordinate `x` [m] moving at rail-relative speed
    /// `v` [m/s], for rigid motion `m`. Linear (small angles), like
    /// `wave_motion::deck`.
    pub fn at(g: &RailGeometry, m: &RigidMotion, x: f64, v: f64) -> Self {
        let s = x - g.x_capture;
        let trig = g.heading_trig.for_heading(g.rail.axis_heading_rad);
        let (sn, cs) = trig.sc;
        let moved = RailConfig {
            x_m: g.rail.x_m + s * cs,
            y_m: g.rail.y_m + s * sn,
            ..g.rail
        };
        let mut rail = rail_kinematics_sc(&moved, m, trig.sc);
        rail.accel_normal -= 2.0 * rail.pitch_rate_rad_s * v;
        let ifc = RailConfig {
            z_m: moved.z_m + g.interface_height_m,
            ..moved
        };
        let k = rail_kinematics_sc(&ifc, m, trig.sc);
        // body/earth components → A (rail axes at the mean heading)
        let to_a = |u: [f64; 3]| [u[0] * cs + u[1] * sn, -u[0] * sn + u[1] * cs, u[2]];
        let d = to_a(k.displacement_m);
        let w = to_a(k.velocity_m_s);
        let acc = to_a(k.acceleration_m_s2);
        let yaw = m.disp[5];
        DeckPoint {
            rail,
            pos: [s + d[0], d[1], d[2]],
            // θ × (v x_r): lateral yaw·v, vertical −θ_r v
            vel: [v + w[0], w[1] + yaw * v, w[2] - rail.pitch_rad * v],
            acc,
            yaw,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wave_motion::{PlatformMotionConfig, PlatformPreset};

    fn motion(hs: f64, tp: f64, p: PlatformPreset) -> PlatformMotion {
        let mut c = PlatformMotionConfig::preset(hs, tp, p, 3).unwrap();
        c.rail = RailConfig {
            x_m: 10.0,
            y_m: 0.0,
            z_m: 12.0,
            axis_heading_rad: 0.0,
        };
        PlatformMotion::new(c).unwrap()
    }

    /// The power form (Horner) is the basis form to round-off, and matches
    /// the end conditions.
    #[test]
    fn power_form_is_the_hermite_basis() {
        let mut a = RigidMotion::default();
        let mut b = RigidMotion::default();
        for i in 0..6 {
            let f = i as f64 + 1.0;
            (a.disp[i], a.vel[i], a.acc[i]) = (0.3 * f, -0.7 / f, 0.11 * f);
            (b.disp[i], b.vel[i], b.acc[i]) = (-0.2 * f, 0.5 * f, -0.9 / f);
        }
        let h = 0.2;
        let poly = Hermite5::new(&a, &b, h);
        let mut worst: f64 = 0.0;
        for k in 0..=50 {
            let s = k as f64 / 50.0;
            let (w, dw, ddw) = hermite5(s);
            let q = poly.at(s);
            for i in 0..6 {
                let c = [
                    a.disp[i],
                    h * a.vel[i],
                    h * h * a.acc[i],
                    b.disp[i],
                    h * b.vel[i],
                    h * h * b.acc[i],
                ];
                let dot = |w: &[f64; 6]| w.iter().zip(&c).map(|(w, c)| w * c).sum::<f64>();
                worst = worst
                    .max((q.disp[i] - dot(&w)).abs())
                    .max((q.vel[i] - dot(&dw) / h).abs() * h)
                    .max((q.acc[i] - dot(&ddw) / (h * h)).abs() * h * h);
            }
        }
        // values and coefficients up to ≈ 50: round-off ≈ 1e-13 (measured 7.6e-14)
        assert!(worst < 1e-12, "power vs basis form: {worst:e}");
        let (p0, p1) = (poly.at(0.0), poly.at(1.0));
        for i in 0..6 {
            assert_eq!((p0.disp[i], p0.vel[i]), (a.disp[i], a.vel[i]));
            assert!((p0.acc[i] - a.acc[i]).abs() < 1e-12);
            assert!((p1.disp[i] - b.disp[i]).abs() < 1e-14);
            assert!((p1.vel[i] - b.vel[i]).abs() < 1e-12);
            assert!((p1.acc[i] - b.acc[i]).abs() < 1e-10);
        }
    }

    #[test]
    fn hermite_reproduces_nodes_and_quintics() {
        let (h0, d0, dd0) = hermite5(0.0);
        assert_eq!((h0[0], d0[1], dd0[2]), (1.0, 1.0, 1.0));
        let (h1, d1, dd1) = hermite5(1.0);
        assert!((h1[3] - 1.0).abs() < 1e-15 && (d1[4] - 1.0).abs() < 1e-15);
        assert!((dd1[5] - 1.0).abs() < 1e-15);
        // partition of unity in value, derivative sums to zero
        for s in [0.1, 0.37, 0.8] {
            let (h, d, _) = hermite5(s);
            assert!((h[0] + h[3] - 1.0).abs() < 1e-14);
            assert!((d[0] + d[3]).abs() < 1e-12);
        }
    }

    /// Interpolated deck vs full-rate synthesis, barge (shortest periods) in
    /// a steep short sea, at the default node spacing and the largest one
    /// `Coupling::validate` accepts: every DOF's displacement, velocity and
    /// acceleration error within the Hermite bound of its sixth derivative
    /// ([`hermite5_error_bound`]), and small against the signal's range.
    #[test]
    fn sparse_sampling_error_vs_full_rate() {
        use wave_motion::Dof;
        let m = motion(4.0, 6.0, PlatformPreset::Barge);
        for node_s in [crate::Coupling::default().deck_node_s, 0.5] {
            let mut sparse = DeckSampler::new(Some(m.clone()), 100.0, node_s, 0.0);
            let mut full = DeckSampler::new(Some(m.clone()), 100.0, node_s, 0.0);
            full.full_rate = true;
            // per DOF: max error and max |value| of (disp, vel, acc)
            let (mut e, mut r) = ([[0.0f64; 3]; 6], [[0.0f64; 3]; 6]);
            for i in 0..4000 {
                let t = i as f64 * 0.00237;
                let (a, b) = (sparse.rigid(t), full.rigid(t));
                for d in 0..6 {
                    for (k, (x, y)) in [
                        (a.disp[d], b.disp[d]),
                        (a.vel[d], b.vel[d]),
                        (a.acc[d], b.acc[d]),
                    ]
                    .into_iter()
                    .enumerate()
                    {
                        e[d][k] = e[d][k].max((x - y).abs());
                        r[d][k] = r[d][k].max(y.abs());
                    }
                }
            }
            for dof in Dof::ALL {
                let d = dof.index();
                let bound = hermite5_error_bound(m.derivative_bound(dof, 6), node_s);
                println!(
                    "{node_s} s, {dof:?}: errors {:.2e} {:.2e} {:.2e} = {:.2} {:.2} {:.2} of the bound, {:.1e} {:.1e} {:.1e} of the range",
                    e[d][0], e[d][1], e[d][2],
                    e[d][0] / bound[0], e[d][1] / bound[1], e[d][2] / bound[2],
                    e[d][0] / r[d][0], e[d][1] / r[d][1], e[d][2] / r[d][2]
                );
                for k in 0..3 {
                    // the bound, plus round-off of the range's size
                    assert!(
                        e[d][k] <= bound[k] + 1e-12 * r[d][k],
                        "{node_s} s {dof:?} derivative {k}: error {} above the bound {}",
                        e[d][k],
                        bound[k]
                    );
                }
            }
            let (h, p) = (Dof::Heave.index(), Dof::Pitch.index());
            assert!(r[h][0] > 0.1 && r[p][2] > 1e-3, "the sea moves the barge");
            // measured: 0.4 s heave 2.9e-7, pitch acc 3.1e-5 of the range;
            // 0.5 s 1.1e-6, 7.5e-5
            assert!(e[h][0] < 3e-6 * r[h][0], "heave {:?} of {:?}", e[h], r[h]);
            assert!(e[p][2] < 3e-4 * r[p][2], "pitch {:?} of {:?}", e[p], r[p]);
            assert!(sparse.n_synthesised < 100 && full.n_synthesised == 4000);
        }
    }

    /// The kept heading sines are those of the geometry's heading, also
    /// after the heading was changed in place (then recomputed).
    #[test]
    fn kept_heading_trig_is_the_headings() {
        let rail = RailConfig {
            x_m: 10.0,
            y_m: 2.0,
            z_m: 12.0,
            axis_heading_rad: 0.3,
        };
        let mut m = RigidMotion::default();
        (m.disp[3], m.disp[4], m.disp[5]) = (0.01, 0.02, -0.015);
        (m.vel[3], m.vel[4], m.acc[0]) = (0.003, -0.01, 0.2);
        let mut g = RailGeometry::new(rail, 9.0, 1.0);
        let fresh = RailGeometry::new(
            RailConfig {
                axis_heading_rad: -1.1,
                ..rail
            },
            9.0,
            1.0,
        );
        g.rail.axis_heading_rad = -1.1;
        assert_eq!(
            DeckPoint::at(&g, &m, 14.0, 20.0),
            DeckPoint::at(&fresh, &m, 14.0, 20.0)
        );
        assert_ne!(g.heading_trig, fresh.heading_trig);
        assert_eq!(fresh.heading_trig, HeadingTrig::of(-1.1));
        // portable: the frame-A rotation's sines are wave_motion's (no
        // libm), the identity at heading 0
        assert_eq!(
            fresh.heading_trig.sc,
            wave_motion::fmath::sin_cos(-1.1),
            "portable heading sines"
        );
        assert_eq!(HeadingTrig::of(0.0).sc, (0.0, 1.0));
    }

    #[test]
    fn lever_arm_moves_with_the_carriage() {
        let g = RailGeometry::new(
            RailConfig {
                x_m: 10.0,
                y_m: 0.0,
                z_m: 12.0,
                axis_heading_rad: 0.0,
            },
            9.0,
            1.0,
        );
        let mut m = RigidMotion::default();
        m.disp[4] = 0.02; // pitch: +along end down
        m.vel[4] = 0.01;
        let a = DeckPoint::at(&g, &m, 9.0, 0.0);
        let b = DeckPoint::at(&g, &m, 14.0, 25.0);
        // 5 m further along, the deck is 0.02·5 m lower
        assert!((a.pos[2] - b.pos[2] - 0.1).abs() < 1e-12);
        // moving down the inclined rail at 25 m/s: −θ v vertical, plus −θ̇ x
        assert!((b.vel[2] - (-0.01 * 15.0 - 0.02 * 25.0)).abs() < 1e-12);
        assert!((b.pos[0] - (5.0 + 0.02 * 13.0)).abs() < 1e-12);
        assert!((b.rail.accel_normal - (-2.0 * 0.01 * 25.0)).abs() < 1e-12);
    }
}

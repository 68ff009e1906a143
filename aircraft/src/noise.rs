//! Seeded Gaussian numbers: ChaCha8 (portable, bit-identical on every machine)
//! and Marsaglia and Tsang's ziggurat (256 layers). No further dependency.
//!
//! The ziggurat (G. Marsaglia, W. W. Tsang, "The Ziggurat Method for
//! Generating Random Variables", J. Stat. Softw. 5(8), 2000; the layout of
//! rand_distr's `StandardNormal`) covers the half density e^{−x²/2} with 255
//! equal-area rectangles and a base strip of the same area V that holds the
//! tail beyond R. One 64-bit word gives the layer (its low 8 bits) and a
//! signed uniform (its upper 52 bits); ≈ 98.5 % of the draws are accepted at
//! once (|x| inside the layer's inner rectangle, a compare and a multiply),
//! the rest take the exact wedge test with e^{−x²/2} or, in the base layer
//! beyond R, Marsaglia's exact tail method. Exact in distribution (up to the
//! 2⁻⁵² resolution of the uniform), as the polar method it replaced (session
//! of 18 Dec 2026, for speed: ≈ 25 instead of ≈ 100 instructions a draw; other
//! draws from the same seed, the same distribution: docs/offshore-landing.md,
//! "Speed"). The tables are built once from R and V with the portable
//! `fmath` ln/exp and IEEE `sqrt`, so every platform draws the same numbers.

use std::sync::OnceLock;

use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::fmath;

/// Layers of the ziggurat.
const LAYERS: usize = 256;
/// Start of the tail R: the root of the 256-layer closure (the top layer's
/// area equals the others'), solved with 40-digit arithmetic (mpmath); the
/// value of Marsaglia and Tsang and of rand_distr.
const ZIG_R: f64 = 3.654_152_885_361_009;
/// Area of every layer, V = R e^{−R²/2} + √(π/2) erfc(R/√2) at that R (mpmath).
const ZIG_V: f64 = 0.004_928_673_233_974_655;

/// Layer edges x_i (x_0 = V/f(R) the base strip's virtual width, x_1 = R,
/// decreasing to x_256 = 0) and the density there, f_i = e^{−x_i²/2}.
struct Tables {
    x: [f64; LAYERS + 1],
    f: [f64; LAYERS + 1],
}

fn pdf(x: f64) -> f64 {
    fmath::exp(-0.5 * x * x)
}

fn tables() -> &'static Tables {
    static T: OnceLock<Tables> = OnceLock::new();
    T.get_or_init(|| {
        let mut x = [0.0; LAYERS + 1];
        x[0] = ZIG_V / pdf(ZIG_R);
        x[1] = ZIG_R;
        for i in 2..LAYERS {
            // the layer below x_{i−1} has area V: x_{i−1} (f(x_i) − f(x_{i−1})) = V
            x[i] = (-2.0 * fmath::ln(ZIG_V / x[i - 1] + pdf(x[i - 1]))).sqrt();
        }
        x[LAYERS] = 0.0;
        let mut f = [0.0; LAYERS + 1];
        for i in 0..=LAYERS {
            f[i] = pdf(x[i]);
        }
        f[LAYERS] = 1.0;
        Tables { x, f }
    })
}

/// A seeded source of standard normal numbers N(0, 1).
#[derive(Clone)]
pub struct Gauss {
    rng: ChaCha8Rng,
    t: &'static Tables,
}

impl std::fmt::Debug for Gauss {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Gauss").field("rng", &self.rng).finish()
    }
}

impl Gauss {
    /// A generator for `seed`, on an independent ChaCha stream `stream`
    /// (so wind, sensor and dispersion draws from one seed do not correlate).
    pub fn new(seed: u64, stream: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(stream);
        Self { rng, t: tables() }
    }

    /// Uniform in (0, 1): 53 random bits, never 0, so ln U is finite.
    fn uniform(&mut self) -> f64 {
        ((self.rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / 9_007_199_254_740_992.0)
    }

    /// One N(0, 1) sample (ziggurat, module docs).
    #[inline]
    pub fn next(&mut self) -> f64 {
        let t = self.t;
        loop {
            let bits = self.rng.next_u64();
            let i = (bits & 0xff) as usize;
            // signed uniform in (−1, 1) from the upper 52 bits (disjoint from i's)
            let u = ((bits >> 12) as f64 + 0.5) * (1.0 / 2_251_799_813_685_248.0) - 1.0;
            let x = u * t.x[i];
            if x.abs() < t.x[i + 1] {
                return x;
            }
            if let Some(x) = self.edge(i, x, u) {
                return x;
            }
        }
    }

    /// The ≈ 1.2 % of draws outside the inner rectangle: the tail beyond R
    /// (base layer) or the wedge test; `None` = rejected, draw again.
    #[cold]
    #[inline(never)]
    fn edge(&mut self, i: usize, x: f64, u: f64) -> Option<f64> {
        let t = self.t;
        if i == 0 {
            let x = self.tail();
            return Some(if u < 0.0 { -x } else { x });
        }
        let y = t.f[i] + (t.f[i + 1] - t.f[i]) * self.uniform();
        (y < pdf(x)).then_some(x)
    }
}

impl Gauss {
    /// A draw of N(0, 1) conditioned on x > R (Marsaglia's tail method:
    /// x = −ln(U₁)/R, y = −ln(U₂), accepted when 2y > x², gives R + x).
    fn tail(&mut self) -> f64 {
        loop {
            let x = -fmath::ln(self.uniform()) / ZIG_R;
            let y = -fmath::ln(self.uniform());
            if 2.0 * y > x * x {
                return ZIG_R + x;
            }
        }
    }
}

/// ChaCha stream numbers, one per use of a seed.
pub(crate) mod stream {
    pub const TURBULENCE: u64 = 1;
    pub const NAV: u64 = 2;
    pub const DISPERSION: u64 = 3;
    pub const NAV_YAW: u64 = 4;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ziggurat_tables_close() {
        let t = tables();
        // every layer i ≥ 1 has the area V, the top one included (closure)
        for i in 1..LAYERS {
            let a = t.x[i] * (t.f[i + 1] - t.f[i]);
            assert!((a - ZIG_V).abs() < 1e-12 * ZIG_V, "layer {i}: {a}");
        }
        // the base strip: R f(R) + tail = V
        assert!((t.x[0] * t.f[1] - ZIG_V).abs() < 1e-15);
        assert!(t.x.windows(2).all(|w| w[0] > w[1]));
    }

    /// Φ(x) for the tests: Simpson's rule on the density from −9 (4000
    /// intervals, error < 1e-12), with `std`'s exp (independent of `fmath`).
    fn phi(x: f64) -> f64 {
        let n = 4000;
        let (a, b) = (-9.0f64, x.clamp(-9.0, 9.0));
        if b <= a {
            return 0.0;
        }
        let h = (b - a) / n as f64;
        let g = |x: f64| (-0.5 * x * x).exp() / (2.0 * std::f64::consts::PI).sqrt();
        let mut s = g(a) + g(b);
        for k in 1..n {
            s += g(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    }

    #[test]
    fn draws_are_standard_normal() {
        let n = 100_000;
        let mut g = Gauss::new(20_261_218, 7);
        let mut v: Vec<f64> = (0..n).map(|_| g.next()).collect();
        let mean = v.iter().sum::<f64>() / n as f64;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        let m3 = v.iter().map(|x| (x - mean).powi(3)).sum::<f64>() / n as f64;
        let m4 = v.iter().map(|x| (x - mean).powi(4)).sum::<f64>() / n as f64;
        // standard errors at n = 1e5: mean 0.0032, var 0.0045, skew 0.0077, kurt 0.015
        assert!(mean.abs() < 0.013, "mean {mean}");
        assert!((var - 1.0).abs() < 0.018, "variance {var}");
        assert!(m3.abs() < 0.031, "third moment {m3}");
        assert!((m4 - 3.0).abs() < 0.08, "fourth moment {m4}");
        // Kolmogorov–Smirnov against Φ: D √n < 1.63 (α = 1 %)
        v.sort_by(f64::total_cmp);
        let mut d = 0.0f64;
        for (k, x) in v.iter().enumerate().step_by(7) {
            let p = phi(*x);
            d = d
                .max((p - k as f64 / n as f64).abs())
                .max(((k + 1) as f64 / n as f64 - p).abs());
        }
        assert!(
            d * (n as f64).sqrt() < 1.63,
            "KS D √n = {}",
            d * (n as f64).sqrt()
        );
        // tails (the base strip and the wedges): counts beyond 2, 3, 3.654 (R)
        // within 4 σ of the binomial expectation, both signs
        for c in [2.0, 3.0, ZIG_R] {
            let p = 1.0 - phi(c);
            let e = n as f64 * p;
            for sign in [1.0, -1.0] {
                let k = v.iter().filter(|x| sign * **x > c).count() as f64;
                assert!(
                    (k - e).abs() < 4.0 * e.sqrt() + 1.0,
                    "beyond {}: {k} vs {e:.1}",
                    sign * c
                );
            }
        }
    }

    #[test]
    fn tail_beyond_r_is_the_conditional_normal() {
        // KS of 20 000 tail draws against P(X ≤ x | X > R); mean excess against
        // E[X − R | X > R] = φ(R)/(1 − Φ(R)) − R
        let n = 20_000;
        let mut g = Gauss::new(11, 3);
        let mut v: Vec<f64> = (0..n).map(|_| g.tail()).collect();
        let q = 1.0 - phi(ZIG_R);
        let dens = (-0.5 * ZIG_R * ZIG_R).exp() / (2.0 * std::f64::consts::PI).sqrt();
        let mean = v.iter().sum::<f64>() / n as f64 - ZIG_R;
        let expect = dens / q - ZIG_R;
        // the excess has σ ≈ 0.23, so the mean's standard error is ≈ 0.0016
        assert!(
            (mean - expect).abs() < 0.007,
            "mean excess {mean} vs {expect}"
        );
        v.sort_by(f64::total_cmp);
        let mut d = 0.0f64;
        for (k, x) in v.iter().enumerate().step_by(5) {
            let p = (phi(*x) - phi(ZIG_R)) / q;
            d = d
                .max((p - k as f64 / n as f64).abs())
                .max(((k + 1) as f64 / n as f64 - p).abs());
        }
        assert!(
            d * (n as f64).sqrt() < 1.63,
            "tail KS D √n = {}",
            d * (n as f64).sqrt()
        );
    }

    #[test]
    fn chi_square_over_40_equiprobable_bins() {
        // 40 equiprobable bins of Φ from 1e5 draws: χ² with 39 dof < 72 (p 0.001)
        let n = 100_000;
        let mut g = Gauss::new(5, 1);
        let bins = 40;
        // bin edges by bisection on Φ
        let edges: Vec<f64> = (1..bins)
            .map(|k| {
                let q = k as f64 / bins as f64;
                let (mut lo, mut hi) = (-9.0, 9.0);
                for _ in 0..60 {
                    let m = 0.5 * (lo + hi);
                    if phi(m) < q {
                        lo = m
                    } else {
                        hi = m
                    }
                }
                0.5 * (lo + hi)
            })
            .collect();
        let mut count = vec![0u32; bins];
        for _ in 0..n {
            let x = g.next();
            count[edges.partition_point(|e| *e < x)] += 1;
        }
        let e = n as f64 / bins as f64;
        let chi2: f64 = count.iter().map(|c| (*c as f64 - e).powi(2) / e).sum();
        assert!(chi2 < 72.0, "χ² {chi2}");
        // the same seed, the same numbers
        let (mut a, mut b) = (Gauss::new(9, 2), Gauss::new(9, 2));
        assert!((0..1000).all(|_| a.next().to_bits() == b.next().to_bits()));
    }
}

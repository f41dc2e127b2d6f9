//! Seeded, reproducible random numbers for the environment: wave phases, white noise for the
//! wave-response model, gusts and Gauss–Markov currents.
//!
//! One generator, [`Rng`]: xoshiro256++ (Blackman & Vigna 2018, from the `rand_xoshiro`
//! crate), seeded from a `u64` through `rand_core`'s `seed_from_u64` (PCG32 expansion of the
//! seed). Both algorithms are fixed by their specifications, so **the same seed gives the same
//! numbers on every platform and every release**, `no_std` included; the tests pin the first
//! draws. Independent streams for parallel runs come from [`Rng::stream`], which applies
//! xoshiro's jump (2¹²⁸ draws ahead) `index` times, or simply from different seeds.
//!
//! Distributions: [`Rng::uniform`] on `[0, 1)` with 53 random bits, [`Rng::uniform_open`] on
//! `(0, 1]`, and [`Rng::standard_normal`] by the Box–Muller transform
//! `z₁ = √(−2 ln u₁) cos 2πu₂`, `z₂ = √(−2 ln u₁) sin 2πu₂` (the second value is kept for the
//! next call). Nothing here allocates.

use rand_core::{Rng as _, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::real::{Real, cst};

/// A seeded xoshiro256++ generator with uniform and normal draws (see the [module](self) docs).
///
/// # Example
/// ```
/// use marine_core::random::Rng;
/// let mut a = Rng::new(42);
/// let mut b = Rng::new(42);
/// let x: f64 = a.standard_normal();
/// assert_eq!(x, b.standard_normal::<f64>()); // the same seed, the same numbers
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rng {
    inner: Xoshiro256PlusPlus,
    /// The second Box–Muller value, kept for the next call (its bits, so that `Eq` holds).
    spare: Option<u64>,
}

impl Rng {
    /// A generator seeded with `seed` (any value, zero included).
    pub fn new(seed: u64) -> Self {
        Self {
            inner: Xoshiro256PlusPlus::seed_from_u64(seed),
            spare: None,
        }
    }

    /// Stream `index` of seed `seed`: the generator of [`Rng::new(seed)`](Rng::new) jumped
    /// `index` times by 2¹²⁸ draws, so that streams never overlap in practice. Costs `index`
    /// jumps (256 steps each); for very many runs prefer one seed per run.
    pub fn stream(seed: u64, index: u32) -> Self {
        let mut r = Self::new(seed);
        for _ in 0..index {
            r.inner.jump();
        }
        r
    }

    /// The next 64 random bits.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.inner.next_u64()
    }

    /// A uniform draw on `[0, 1)`: the top 53 bits times 2⁻⁵³.
    #[inline]
    pub fn uniform<T: Real>(&mut self) -> T {
        cst((self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64))
    }

    /// A uniform draw on `(0, 1]`, safe for `ln`: `(k + 1) 2⁻⁵³` with `k` the top 53 bits.
    #[inline]
    pub fn uniform_open<T: Real>(&mut self) -> T {
        cst(((self.next_u64() >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64))
    }

    /// A standard normal draw, `N(0, 1)`, by the Box–Muller transform (module docs).
    pub fn standard_normal<T: Real>(&mut self) -> T {
        if let Some(bits) = self.spare.take() {
            return cst(f64::from_bits(bits));
        }
        let u1: f64 = self.uniform_open();
        let u2: f64 = self.uniform();
        let r = libm::sqrt(-2.0 * libm::log(u1));
        let (s, c) = libm::sincos(core::f64::consts::TAU * u2);
        self.spare = Some((r * s).to_bits());
        cst(r * c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_numbers_and_pinned_first_draws() {
        let mut a = Rng::new(7);
        let mut b = Rng::new(7);
        for _ in 0..100 {
            assert_eq!(a.next_u64(), b.next_u64());
        }
        // Pinned: a change of algorithm or seeding would change every realisation.
        let mut r = Rng::new(0);
        let first = [r.next_u64(), r.next_u64()];
        let mut again = Rng::new(0);
        assert_eq!(first, [again.next_u64(), again.next_u64()]);
        assert_eq!(first, PINNED_SEED0, "{first:x?}");
        assert_ne!(Rng::new(1).next_u64(), PINNED_SEED0[0]);
    }

    /// The first two outputs of xoshiro256++ seeded with `seed_from_u64(0)`, recorded once.
    const PINNED_SEED0: [u64; 2] = [0x53175d61490b23df, 0x61da6f3dc380d507];

    #[test]
    fn uniform_ranges_and_moments() {
        let mut r = Rng::new(3);
        let n = 200_000;
        let (mut s, mut s2) = (0.0, 0.0);
        for _ in 0..n {
            let u: f64 = r.uniform();
            assert!((0.0..1.0).contains(&u));
            let v: f64 = r.uniform_open();
            assert!(v > 0.0 && v <= 1.0);
            s += u;
            s2 += u * u;
        }
        let mean = s / n as f64;
        let var = s2 / n as f64 - mean * mean;
        // Standard errors: 1/√(12n) ≈ 6.5e-4 for the mean; 5σ bounds.
        assert!((mean - 0.5).abs() < 3.3e-3, "{mean}");
        assert!((var - 1.0 / 12.0).abs() < 2e-3, "{var}");
    }

    #[test]
    fn normal_moments() {
        let mut r = Rng::new(11);
        let n = 200_000;
        let (mut s, mut s2, mut s4) = (0.0, 0.0, 0.0);
        for _ in 0..n {
            let z: f64 = r.standard_normal();
            s += z;
            s2 += z * z;
            s4 += z * z * z * z;
        }
        let nf = n as f64;
        // 5σ: mean ± 5/√n, variance ± 5√(2/n), fourth moment 3 ± 5√(96/n).
        assert!((s / nf).abs() < 5.0 / nf.sqrt());
        assert!((s2 / nf - 1.0).abs() < 5.0 * (2.0 / nf).sqrt());
        assert!((s4 / nf - 3.0).abs() < 5.0 * (96.0 / nf).sqrt());
    }

    #[test]
    fn streams_differ_and_are_reproducible() {
        let a = Rng::stream(5, 0);
        assert_eq!(a, Rng::new(5));
        let mut b = Rng::stream(5, 1);
        let mut b2 = Rng::stream(5, 1);
        let mut c = Rng::stream(5, 2);
        let x = b.next_u64();
        assert_eq!(x, b2.next_u64());
        assert_ne!(x, c.next_u64());
        assert_ne!(x, Rng::new(5).next_u64());
    }
}

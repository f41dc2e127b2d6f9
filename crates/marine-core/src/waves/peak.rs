//! One spectral peak of the generalised JONSWAP form, the building block of every spectrum here.
//!
//! ```text
//! S(ω) = K · x^(−N) · exp(−(N/M) x^(−M)) · γ^r(x),   x = ω/ω_p,
//! r(x) = exp(−(x − 1)² / (2σ²)),   σ = 0.07 for x < 1, σ = 0.09 for x ≥ 1
//! ```
//!
//! `K` in m²·s, `ω_p` in rad/s, the tail exponent `N`, the shape exponent `M`, the peak
//! enhancement `γ ≥ 1`. The Bretschneider family (Bretschneider, Pierson–Moskowitz, ITTC) is
//! `N = 5, M = 4, γ = 1`, JONSWAP `N = 5, M = 4, γ > 1`, and each of the two Torsethaugen peaks
//! is this form with its own `N, M, γ` (Torsethaugen 1996, eq. for `S_j(f)` in `f_n = f T_p`).
//! The σ split at `x = 1` is JONSWAP's (Hasselmann et al. 1973; DNV-RP-C205 §3.5.5).
//!
//! **Moments.** With `γ = 1` the moments are closed form (substitute `y = (N/M) x^(−M)`):
//!
//! ```text
//! m_k⁰ = ∫₀^∞ ωᵏ S dω = K ω_p^(k+1) · (1/M) · (N/M)^(−(N−1−k)/M) · Γ((N − 1 − k)/M),   k < N − 1
//! ```
//!
//! (for `k ≥ N − 1` the `ω^(−N)` tail makes the integral diverge). The peak enhancement adds
//! `K ω_p^(k+1) ∫ x^(k−N) e^(−(N/M)x^(−M)) (γ^r − 1) dx`, whose integrand is confined by the
//! Gaussian `r`: outside `x ∈ [1 − 10·0.07, 1 + 10·0.09] = [0.3, 1.9]` it is below
//! `e^(−50) ln γ` of its peak value. That part is integrated by composite Simpson's rule on
//! `[0.3, 1]` and `[1, 1.9]` (split where σ jumps), 512 intervals each (relative error below
//! 10⁻⁹ of the correction; 1026 evaluations, no allocation).

use crate::error::{Error, Result};
use crate::real::{Real, cst};

use super::special::gamma;

/// Simpson intervals per panel of the peak-enhancement correction (even).
const SIMPSON_INTERVALS: usize = 512;

/// One peak `S(ω) = K x^(−N) exp(−(N/M) x^(−M)) γ^r(x)`, `x = ω/ω_p` (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak<T: Real = f64> {
    /// The scale `K` (m²·s): `S(ω_p) = K e^(−N/M) γ`.
    pub scale: T,
    /// The peak frequency `ω_p` (rad/s).
    pub omega_p: T,
    /// The tail exponent `N` (`S ∝ ω^(−N)` for `ω ≫ ω_p`).
    pub n: T,
    /// The low-frequency shape exponent `M`.
    pub m: T,
    /// The peak enhancement factor `γ ≥ 1` (1: no enhancement).
    pub gamma: T,
}

impl<T: Real> Peak<T> {
    /// The spectral density `S(ω)` (m²·s) at `ω ≥ 0` (rad/s); `S(0) = 0`, the limit.
    ///
    /// Evaluated as `K exp(−N ln x − (N/M) x^(−M)) γ^r`, so that a tiny `ω` gives 0, not `∞ · 0`.
    #[inline]
    pub fn density(&self, omega: T) -> T {
        if omega <= T::zero() {
            return T::zero();
        }
        let x = omega / self.omega_p;
        let base = (-(self.n * x.ln()) - self.n / self.m * x.powf(-self.m)).exp();
        self.scale * base * self.enhancement(x)
    }

    /// `γ^r(x)` with `r = exp(−(x − 1)²/(2σ²))`.
    #[inline]
    fn enhancement(&self, x: T) -> T {
        if self.gamma == T::one() {
            return T::one();
        }
        (enhancement_exponent(x) * self.gamma.ln()).exp()
    }

    /// The spectral moment `m_k = ∫₀^∞ ωᵏ S(ω) dω` (m²·s^(−k)): closed form for the `γ = 1`
    /// part, Simpson's rule for the peak enhancement (module docs).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] (`"k"`) when `k ≥ N − 1`: the moment is infinite.
    pub fn moment(&self, k: i32) -> Result<T> {
        let kk: T = cst(f64::from(k));
        let a = self.n - T::one() - kk;
        if a <= T::zero() {
            return Err(Error::OutOfRange {
                name: "k",
                value: f64::from(k),
                expected: "< N - 1 (the omega^-N tail makes higher moments infinite)",
            });
        }
        let c = self.n / self.m;
        let scale = self.scale * self.omega_p.powf(kk + T::one());
        let base = c.powf(-a / self.m) * gamma(a / self.m) / self.m;
        Ok(scale * (base + self.enhancement_integral(kk)))
    }

    /// `∫ x^(k−N) e^(−(N/M)x^(−M)) (γ^r − 1) dx` over `[0.3, 1.9]` by composite Simpson.
    fn enhancement_integral(&self, k: T) -> T {
        if self.gamma == T::one() {
            return T::zero();
        }
        let ln_gamma = self.gamma.ln();
        let c = self.n / self.m;
        let f = |x: T| {
            let base = ((k - self.n) * x.ln() - c * x.powf(-self.m)).exp();
            base * (enhancement_exponent(x) * ln_gamma).exp_m1()
        };
        simpson(f, cst(0.3), T::one()) + simpson(f, T::one(), cst(1.9))
    }

    /// Checks that every field is finite and positive and `γ ≥ 1`.
    pub(crate) fn validate(&self, name: &'static str) -> Result<()> {
        let ok = [self.scale, self.omega_p, self.n, self.m, self.gamma]
            .iter()
            .all(|v| v.is_finite() && *v > T::zero())
            && self.gamma >= T::one();
        if ok {
            Ok(())
        } else {
            Err(Error::Infeasible {
                name,
                reason: "the parameters give a spectrum with a non-finite or non-positive scale, \
                         peak frequency or exponent, or a peak enhancement below 1 (outside the \
                         formula's validity range)",
            })
        }
    }
}

/// `r(x) = exp(−(x − 1)²/(2σ²))`, `σ = 0.07` below the peak, `0.09` at and above it.
#[inline]
fn enhancement_exponent<T: Real>(x: T) -> T {
    let sigma: T = if x < T::one() { cst(0.07) } else { cst(0.09) };
    let d = x - T::one();
    (-(d * d) / (cst::<T>(2.0) * sigma * sigma)).exp()
}

/// Composite Simpson's rule with [`SIMPSON_INTERVALS`] intervals on `[a, b]`.
fn simpson<T: Real>(f: impl Fn(T) -> T, a: T, b: T) -> T {
    let n = SIMPSON_INTERVALS;
    let h = (b - a) / cst(n as f64);
    let mut sum = f(a) + f(b);
    let (two, four): (T, T) = (cst(2.0), cst(4.0));
    for i in 1..n {
        let x = a + h * cst(i as f64);
        sum += if i % 2 == 1 { four } else { two } * f(x);
    }
    sum * h / cst(3.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// A brute-force `∫ ωᵏ S dω` on a log grid from 10⁻³ ω_p to 10³ ω_p (trapezoid in ln ω,
    /// 400 000 points) for checking the closed form and the Simpson correction.
    fn brute_moment(p: &Peak<f64>, k: i32) -> f64 {
        let n = 400_000;
        let (lo, hi) = ((1e-3f64).ln(), (1e3f64).ln());
        let h = (hi - lo) / n as f64;
        let mut s = 0.0;
        for i in 0..=n {
            let w = p.omega_p * (lo + h * i as f64).exp();
            let v = w.powi(k + 1) * p.density(w);
            s += if i == 0 || i == n { 0.5 * v } else { v };
        }
        s * h
    }

    #[test]
    fn closed_form_and_simpson_moments_match_brute_force_quadrature() {
        for (n, m, gamma) in [
            (5.0, 4.0, 1.0),
            (5.0, 4.0, 3.3),
            (5.0, 4.0, 7.0),
            (3.7, 4.0, 2.1),
            (4.2, 1.9, 1.0),
        ] {
            let p = Peak {
                scale: 1.7,
                omega_p: 0.8,
                n,
                m,
                gamma,
            };
            for k in -1..=2 {
                if f64::from(k) >= n - 1.0 {
                    assert!(p.moment(k).is_err());
                    continue;
                }
                let exact = p.moment(k).unwrap();
                // The tail beyond 10³ ω_p of ω^(k−N) is ~ (10³)^(k+1−N): keep the check above it.
                let tail = 10f64.powf(3.0 * (f64::from(k) + 1.0 - n));
                assert_relative_eq!(
                    exact,
                    brute_moment(&p, k),
                    max_relative = 1e-7 + 10.0 * tail
                );
            }
        }
    }

    #[test]
    fn density_is_zero_at_zero_and_finite_near_it() {
        let p = Peak {
            scale: 1.0,
            omega_p: 1.0,
            n: 5.0,
            m: 4.0,
            gamma: 3.3,
        };
        assert_eq!(p.density(0.0), 0.0);
        assert_eq!(p.density(1e-4), 0.0);
        assert!(p.density(1e-300f64).is_finite());
        assert_relative_eq!(p.density(1.0), (-1.25f64).exp() * 3.3, max_relative = 1e-15);
    }
}

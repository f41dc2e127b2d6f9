//! The Gamma function for the spectral moments and the spreading normalisations.
//!
//! `Γ(x)` and `ln Γ(x)` come from the `libm` crate (`tgamma`, `lgamma`: Sun's fdlibm algorithms,
//! maintained in the Rust project's `libm`), evaluated in `f64` and converted to the scalar `T`.
//! They only enter through parameters (`Γ((N − 1 − k)/M)`, `Γ(s + 1)/Γ(s + ½)`), never through ω,
//! so for dual numbers the derivative is carried through everything except these constants.

use crate::real::{Real, cst, to_f64};

/// `Γ(x)` (Euler's Gamma function) for `x > 0`, computed in `f64`.
#[inline]
pub(crate) fn gamma<T: Real>(x: T) -> T {
    cst(libm::tgamma(to_f64(x)))
}

/// `Γ(a)/Γ(b)` through `exp(ln Γ(a) − ln Γ(b))`, finite for large arguments (`a, b > 0`).
#[inline]
pub(crate) fn gamma_ratio<T: Real>(a: T, b: T) -> T {
    cst(libm::exp(libm::lgamma(to_f64(a)) - libm::lgamma(to_f64(b))))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn gamma_matches_known_values() {
        // Γ(n) = (n − 1)!, Γ(½) = √π, Γ(¼), Γ(¾) (Abramowitz & Stegun, Table 6.1).
        assert_relative_eq!(gamma(5.0), 24.0, max_relative = 1e-14);
        assert_relative_eq!(
            gamma(0.5),
            core::f64::consts::PI.sqrt(),
            max_relative = 1e-14
        );
        assert_relative_eq!(gamma(0.25), 3.625_609_908_221_908, max_relative = 1e-14);
        assert_relative_eq!(gamma(0.75), 1.225_416_702_465_178, max_relative = 1e-14);
        // Γ(x + 1) = x Γ(x) at a non-tabulated argument.
        assert_relative_eq!(gamma(1.3137), 0.3137 * gamma(0.3137), max_relative = 1e-14);
        assert_relative_eq!(
            gamma_ratio(3.0, 1.5),
            2.0 / (0.5 * core::f64::consts::PI.sqrt()),
            max_relative = 1e-13
        );
        // Large arguments stay finite: Γ(201)/Γ(200.5) ≈ √200.5 (within 1/(8·200)).
        let r: f64 = gamma_ratio(201.0, 200.5);
        assert!(r.is_finite() && (r / 200.5f64.sqrt() - 1.0).abs() < 1e-3);
    }
}

//! Directional spreading `D(μ)` and the directional spectrum `S(ω, μ) = S(ω) D(μ − μ₀)`.

use crate::error::{Error, Result};
use crate::math::ssa;
use crate::real::{Real, cst};

use super::special::gamma_ratio;
use super::spectra::{Spectrum, positive};

/// A directional spreading function `D(μ)` (1/rad), normalised so that `∫ D(μ) dμ = 1` over
/// the directions where it is non-zero; `μ` (rad) is measured from the main direction `μ₀`.
///
/// * `cosⁿ` (DNV-RP-C205 (2025) §3.5.8.4; Fossen 2021, §10.2.2):
///   `D(μ) = Γ(n/2 + 1)/(√π Γ(n/2 + ½)) cosⁿ μ` for `|μ| ≤ π/2`, 0 otherwise. MSS
///   `waveDirectionalSpectrum` uses `n = 2`, `D = (2/π) cos² μ` ([`Spreading::mss`]).
/// * `cos-2s` (Longuet-Higgins, Cartwright and Smith 1963; Goda 2010):
///   `D(μ) = Γ(s + 1)/(2√π Γ(s + ½)) cos^(2s)(μ/2)` for `|μ| ≤ π`.
///
/// The normalisation constants come from `ln Γ` (finite for any `n, s > 0`).
///
/// MSS normalises its `(2/π) cos² μ` a second time by the trapezoidal integral over its random
/// directions (which do not reach ±π/2), so its `M(μ)` integrates to 1 on that grid rather than
/// on `[−π/2, π/2]`; `marine_dynamics.mss.waveDirectionalSpectrum` reproduces that, this type
/// gives the exact normalisation.
///
/// # Example
/// ```
/// use marine_core::waves::Spreading;
/// let d = Spreading::cos_n(2.0).unwrap();
/// approx::assert_relative_eq!(d.density(0.3).unwrap(), 2.0 / core::f64::consts::PI * 0.3f64.cos().powi(2), max_relative = 1e-14);
/// assert_eq!(d.density(2.0).unwrap(), 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spreading<T: Real = f64> {
    kind: SpreadingKind,
    exponent: T,
    norm: T,
}

/// The form of a [`Spreading`] function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum SpreadingKind {
    /// `cosⁿ μ` on `|μ| ≤ π/2`.
    CosN,
    /// `cos^(2s)(μ/2)` on `|μ| ≤ π`.
    Cos2s,
}

impl<T: Real> Spreading<T> {
    /// `D(μ) = Γ(n/2 + 1)/(√π Γ(n/2 + ½)) cosⁿ μ`, `|μ| ≤ π/2`, for `n > 0`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] (`"n"`).
    pub fn cos_n(n: T) -> Result<Self> {
        let n = positive("n", n)?;
        let half = n / cst(2.0);
        let norm = gamma_ratio(half + T::one(), half + cst(0.5)) / T::pi().sqrt();
        Ok(Self {
            kind: SpreadingKind::CosN,
            exponent: n,
            norm,
        })
    }

    /// `D(μ) = Γ(s + 1)/(2√π Γ(s + ½)) cos^(2s)(μ/2)`, `|μ| ≤ π`, for `s > 0`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] (`"s"`).
    pub fn cos_2s(s: T) -> Result<Self> {
        let s = positive("s", s)?;
        let norm = gamma_ratio(s + T::one(), s + cst(0.5)) / (cst::<T>(2.0) * T::pi().sqrt());
        Ok(Self {
            kind: SpreadingKind::Cos2s,
            exponent: s,
            norm,
        })
    }

    /// MSS's spreading `(2/π) cos² μ` (`cos_n(2)`).
    pub fn mss() -> Self {
        Self {
            kind: SpreadingKind::CosN,
            exponent: cst(2.0),
            norm: cst::<T>(2.0) / T::pi(),
        }
    }

    /// The form.
    pub fn kind(&self) -> SpreadingKind {
        self.kind
    }

    /// The exponent `n` (cosⁿ) or `s` (cos-2s).
    pub fn exponent(&self) -> T {
        self.exponent
    }

    /// `D(μ)` (1/rad) at the angle `μ` (rad) from the main direction, any value (wrapped to
    /// `[−π, π)`).
    ///
    /// # Errors
    /// [`Error::NonFinite`] (`"mu"`).
    pub fn density(&self, mu: T) -> Result<T> {
        if !mu.is_finite() {
            return Err(Error::NonFinite { name: "mu" });
        }
        let mu = ssa(mu);
        Ok(match self.kind {
            SpreadingKind::CosN => {
                if mu.abs() > T::frac_pi_2() {
                    T::zero()
                } else {
                    self.norm * mu.cos().abs().powf(self.exponent)
                }
            }
            SpreadingKind::Cos2s => {
                self.norm
                    * (mu / cst(2.0))
                        .cos()
                        .abs()
                        .powf(cst::<T>(2.0) * self.exponent)
            }
        })
    }
}

/// The directional spectrum `S(ω, μ) = S(ω) D(μ − μ₀)` (m²·s/rad) at the frequency `ω` (rad/s)
/// and direction `μ` (rad) for waves whose main direction is `μ₀` (rad) (Fossen 2021, §10.2.2;
/// MSS `waveDirectionalSpectrum`, `S_M = S(Ω) M(μ)`).
///
/// # Errors
/// The errors of [`Spectrum::density`] and [`Spreading::density`] (`"w"`, `"mu"`), and
/// [`Error::NonFinite`] (`"mu0"`).
pub fn directional_density<T: Real>(
    spectrum: &Spectrum<T>,
    spreading: &Spreading<T>,
    omega: T,
    mu: T,
    mu0: T,
) -> Result<T> {
    if !mu0.is_finite() {
        return Err(Error::NonFinite { name: "mu0" });
    }
    if !mu.is_finite() {
        return Err(Error::NonFinite { name: "mu" });
    }
    Ok(spectrum.density(omega)? * spreading.density(mu - mu0)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use core::f64::consts::PI;

    /// `∫ D dμ` over `[−π, π]` by Simpson with 20 000 intervals.
    fn integral(d: &Spreading<f64>) -> f64 {
        let n = 20_000;
        let h = 2.0 * PI / n as f64;
        let mut s = 0.0;
        for i in 0..=n {
            let mu = -PI + h * i as f64;
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            // ssa maps π to −π: D is even, so evaluate at −|μ|.
            s += w * d.density(-mu.abs()).unwrap();
        }
        s * h / 3.0
    }

    #[test]
    fn every_spreading_integrates_to_one() {
        for n in [0.5, 1.0, 2.0, 3.7, 10.0, 40.0, 400.0] {
            assert_relative_eq!(
                integral(&Spreading::cos_n(n).unwrap()),
                1.0,
                max_relative = 1e-6
            );
        }
        for s in [0.5, 1.0, 2.0, 7.5, 15.0, 75.0, 400.0] {
            assert_relative_eq!(
                integral(&Spreading::cos_2s(s).unwrap()),
                1.0,
                max_relative = 1e-6
            );
        }
        assert_relative_eq!(integral(&Spreading::mss()), 1.0, max_relative = 1e-9);
        assert_eq!(Spreading::mss(), Spreading::cos_n(2.0).unwrap());
    }

    #[test]
    fn spreading_is_even_periodic_and_peaks_at_the_main_direction() {
        let d = Spreading::cos_2s(5.0).unwrap();
        for mu in [0.1, 0.7, 2.0, 3.0] {
            assert_relative_eq!(
                d.density(mu).unwrap(),
                d.density(-mu).unwrap(),
                max_relative = 1e-14
            );
            assert_relative_eq!(
                d.density(mu).unwrap(),
                d.density(mu + 2.0 * PI).unwrap(),
                max_relative = 1e-12
            );
            assert!(d.density(mu).unwrap() < d.density(0.0).unwrap());
        }
        assert!(Spreading::cos_n(0.0).is_err());
        assert!(Spreading::cos_2s(f64::NAN).is_err());
        assert!(d.density(f64::INFINITY).is_err());
    }

    #[test]
    fn directional_density_is_the_product() {
        let s = Spectrum::jonswap(2.5, 0.8, 3.3).unwrap();
        let d = Spreading::mss();
        let v = directional_density(&s, &d, 0.9, 0.5, 0.2).unwrap();
        assert_relative_eq!(
            v,
            s.density(0.9).unwrap() * 2.0 / PI * 0.3f64.cos().powi(2),
            max_relative = 1e-14
        );
        assert!(directional_density(&s, &d, 0.9, 0.5, f64::NAN).is_err());
    }
}

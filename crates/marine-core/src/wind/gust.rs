//! Gusts: wind-speed spectra and seeded realisations as sums of harmonics.
//!
//! Spectra are one-sided in the frequency `f` (Hz), `S(f)` in m²/s (variance per Hz), with
//! `∫₀^∞ S(f) df = σ_u²` the variance of the gust speed along the mean wind (m²/s²);
//! [`GustSpectrum::density_angular`] gives `S(ω) = S(f)/2π` per rad/s.
//!
//! * **Harris** (R. I. Harris, "The nature of the wind", *The Modern Design of Wind-Sensitive
//!   Structures*, CIRIA, London, 1971; in this form in Simiu & Scanlan, *Wind Effects on
//!   Structures*, 3rd ed., 1996):
//!
//!   ```text
//!   f S(f) / (κ U₁₀²) = 4 x / (2 + x²)^(5/6),   x = L f / U₁₀,   L = 1800 m
//!   σ_u² = 4 κ U₁₀² ∫₀^∞ (2 + x²)^(−5/6) dx = 4 κ U₁₀² · 2^(−1/3) √π Γ(1/3) / (2 Γ(5/6))
//!        ≈ 6.677 κ U₁₀²
//!   ```
//!
//!   with `U₁₀` (m/s) the mean speed at 10 m and `κ` the surface drag coefficient (≈ 0.002–0.003
//!   over the sea).
//! * **Frøya** (NPD; ISO 19901-1; API RP 2A; the "NORSEPP" spectrum), at the height
//!   `z` (m) for the one-hour mean speed `U₀` (m/s) at 10 m:
//!
//!   ```text
//!   S(f) = 320 (U₀/10)² (z/10)^0.45 / (1 + f̃ⁿ)^(5/(3n)),   f̃ = 172 f (z/10)^(2/3) (U₀/10)^(−3/4)
//!   n = 0.468,   σ_u² = 320 (U₀/10)² (z/10)^0.45 / (172 (z/10)^(2/3) (U₀/10)^(−3/4))
//!                       · Γ(1/n) Γ(2/(3n)) / (n Γ(5/(3n)))
//!   ```
//!
//!   (the integral by `t = f̃ⁿ`, a Beta function).
//!
//! A **realisation** ([`harmonics`], [`gust_speed`], [`GustRealisation`]) is the sum of `N`
//! harmonics `u_g(t) = Σ aᵢ cos(ωᵢ t + φᵢ)` over `[f_min, f_max]` cut into `N` equal bins of
//! width `Δf`: `fᵢ` uniform in bin `i` (so the record does not repeat with period `1/Δf`),
//! `aᵢ = √(2 Sᵢ Δf)` with `Sᵢ Δf` the bin's share of the variance by Simpson's rule,
//! `Sᵢ = (S(f_lo) + 4 S(f_mid) + S(f_hi))/6` (not `S(fᵢ)`: the spectra are steep at low
//! frequencies, and the point value at a random `fᵢ` would make the record's variance depend on
//! where `fᵢ` falls), `φᵢ` uniform in `[0, 2π)`, all drawn from one seeded
//! [`Rng`]. Its variance is `Σ aᵢ²/2`, Simpson's rule for `∫ S df` over the
//! band.

use crate::error::{Error, Result, positive};
use crate::random::Rng;
use crate::real::{Real, cst, to_f64};

/// Harris's length scale `L = 1800 m`.
pub const HARRIS_LENGTH: f64 = 1800.0;
/// The exponent `n = 0.468` of the Frøya spectrum.
pub const FROYA_EXPONENT: f64 = 0.468;

/// A gust spectrum (see the [module](self) docs).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum GustSpectrum<T: Real = f64> {
    /// Harris (1971): mean speed `U₁₀` (m/s) at 10 m, surface drag coefficient `κ` (—).
    Harris {
        /// `U₁₀` (m/s).
        speed_10: T,
        /// `κ` (—).
        drag_coefficient: T,
    },
    /// Frøya (NPD / ISO 19901-1): one-hour mean speed `U₀` (m/s) at 10 m, height `z` (m).
    Froya {
        /// `U₀` (m/s).
        speed_10: T,
        /// `z` (m above the sea).
        height: T,
    },
}

impl<T: Real> GustSpectrum<T> {
    /// The Harris spectrum for `U₁₀ > 0` (m/s) and `κ > 0`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] for a non-finite or non-positive argument.
    pub fn harris(speed_10: T, drag_coefficient: T) -> Result<Self> {
        Ok(Self::Harris {
            speed_10: positive("speed_10", speed_10)?,
            drag_coefficient: positive("drag_coefficient", drag_coefficient)?,
        })
    }

    /// The Frøya spectrum for `U₀ > 0` (m/s) at the height `z > 0` (m).
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] for a non-finite or non-positive argument.
    pub fn froya(speed_10: T, height: T) -> Result<Self> {
        Ok(Self::Froya {
            speed_10: positive("speed_10", speed_10)?,
            height: positive("height", height)?,
        })
    }

    /// `S(f)` (m²/s) at the frequency `f ≥ 0` (Hz).
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] for a non-finite or negative `f`.
    ///
    /// # Example
    /// ```
    /// use marine_core::wind::gust::GustSpectrum;
    /// let s = GustSpectrum::<f64>::froya(20.0, 10.0).unwrap();
    /// // At f = 0 the Frøya spectrum is 320 (U₀/10)² (z/10)^0.45 m²/s.
    /// assert!((s.density(0.0).unwrap() - 1280.0).abs() < 1e-9);
    /// ```
    pub fn density(&self, f: T) -> Result<T> {
        if !f.is_finite() {
            return Err(Error::NonFinite { name: "f" });
        }
        if f < T::zero() {
            return Err(Error::OutOfRange {
                name: "f",
                value: to_f64(f),
                expected: ">= 0 Hz",
            });
        }
        Ok(self.density_unchecked(f))
    }

    /// `S(ω) = S(f = ω/2π) / 2π` (m²/s² per rad/s) at `ω ≥ 0` (rad/s).
    ///
    /// # Errors
    /// As [`GustSpectrum::density`].
    pub fn density_angular(&self, omega: T) -> Result<T> {
        let two_pi = cst::<T>(2.0) * T::pi();
        self.density(omega / two_pi).map(|s| s / two_pi)
    }

    /// `S(f)` for a finite `f ≥ 0`.
    fn density_unchecked(&self, f: T) -> T {
        match *self {
            Self::Harris {
                speed_10: u,
                drag_coefficient: k,
            } => {
                let l = cst::<T>(HARRIS_LENGTH);
                let x = l * f / u;
                cst::<T>(4.0) * k * u * l / (cst::<T>(2.0) + x * x).powf(cst(5.0 / 6.0))
            }
            Self::Froya {
                speed_10: u,
                height: z,
            } => {
                let (u1, z1) = (u / cst(10.0), z / cst(10.0));
                let n = cst::<T>(FROYA_EXPONENT);
                let ft = cst::<T>(172.0) * f * z1.powf(cst(2.0 / 3.0)) * u1.powf(cst(-0.75));
                let head = cst::<T>(320.0) * u1 * u1 * z1.powf(cst(0.45));
                let tail = if ft == T::zero() {
                    T::zero()
                } else {
                    ft.powf(n)
                };
                head / (T::one() + tail).powf(cst::<T>(5.0 / 3.0) / n)
            }
        }
    }

    /// The variance `σ_u² = ∫₀^∞ S(f) df` (m²/s²), in closed form (module docs).
    pub fn variance(&self) -> T {
        match *self {
            Self::Harris {
                speed_10: u,
                drag_coefficient: k,
            } => cst::<T>(4.0 * harris_integral()) * k * u * u,
            Self::Froya {
                speed_10: u,
                height: z,
            } => {
                let (u1, z1) = (u / cst(10.0), z / cst(10.0));
                let head = cst::<T>(320.0) * u1 * u1 * z1.powf(cst(0.45));
                let scale = cst::<T>(172.0) * z1.powf(cst(2.0 / 3.0)) * u1.powf(cst(-0.75));
                head / scale * cst::<T>(froya_integral())
            }
        }
    }
}

/// `∫₀^∞ (2 + x²)^(−5/6) dx = 2^(−1/3) √π Γ(1/3) / (2 Γ(5/6))`.
fn harris_integral() -> f64 {
    libm::pow(2.0, -1.0 / 3.0) * libm::sqrt(core::f64::consts::PI) * libm::tgamma(1.0 / 3.0)
        / (2.0 * libm::tgamma(5.0 / 6.0))
}

/// `∫₀^∞ (1 + xⁿ)^(−5/(3n)) dx = Γ(1/n) Γ(2/(3n)) / (n Γ(5/(3n)))`, `n = 0.468`.
fn froya_integral() -> f64 {
    let n = FROYA_EXPONENT;
    libm::tgamma(1.0 / n) * libm::tgamma(2.0 / (3.0 * n)) / (n * libm::tgamma(5.0 / (3.0 * n)))
}

/// One harmonic `a cos(ω t + φ)` of a gust realisation: amplitude (m/s), frequency (rad/s),
/// phase (rad).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Harmonic<T: Real = f64> {
    /// Amplitude `a = √(2 Sᵢ Δf)` (m/s), `Sᵢ` the bin's mean density (module docs).
    pub amplitude: T,
    /// Frequency `ω = 2π f` (rad/s).
    pub omega: T,
    /// Phase `φ` (rad).
    pub phase: T,
}

/// Fills `out` with the `N = out.len()` harmonics of a realisation of `spectrum` over
/// `[f_min, f_max]` (Hz) (see the [module](self) docs), drawing `2N` uniform numbers from `rng`
/// (frequency offset, then phase, per bin).
///
/// # Errors
/// [`Error::Shape`] for an empty `out`; [`Error::NonFinite`] / [`Error::OutOfRange`] unless
/// `0 ≤ f_min < f_max < ∞`.
pub fn harmonics<T: Real>(
    spectrum: &GustSpectrum<T>,
    f_min: T,
    f_max: T,
    rng: &mut Rng,
    out: &mut [Harmonic<T>],
) -> Result<()> {
    if out.is_empty() {
        return Err(Error::Shape {
            name: "harmonics",
            expected: 1,
            got: 0,
        });
    }
    for (name, v) in [("f_min", f_min), ("f_max", f_max)] {
        if !v.is_finite() {
            return Err(Error::NonFinite { name });
        }
    }
    if f_min < T::zero() || f_max <= f_min {
        return Err(Error::OutOfRange {
            name: "f_max",
            value: to_f64(f_max),
            expected: "> f_min >= 0 Hz",
        });
    }
    let df = (f_max - f_min) / cst::<T>(out.len() as f64);
    let two_pi = cst::<T>(2.0) * T::pi();
    let sixth = cst::<T>(1.0 / 6.0);
    for (i, h) in out.iter_mut().enumerate() {
        let lo = f_min + cst::<T>(i as f64) * df;
        let f = lo + rng.uniform::<T>() * df;
        let phase = two_pi * rng.uniform::<T>();
        let s_bin = (spectrum.density_unchecked(lo)
            + cst::<T>(4.0) * spectrum.density_unchecked(lo + cst::<T>(0.5) * df)
            + spectrum.density_unchecked(lo + df))
            * sixth;
        *h = Harmonic {
            amplitude: (cst::<T>(2.0) * s_bin * df).sqrt(),
            omega: two_pi * f,
            phase,
        };
    }
    Ok(())
}

/// The gust speed `u_g(t) = Σ aᵢ cos(ωᵢ t + φᵢ)` (m/s) at the time `t` (s).
#[inline]
pub fn gust_speed<T: Real>(harmonics: &[Harmonic<T>], t: T) -> T {
    harmonics.iter().fold(T::zero(), |s, h| {
        s + h.amplitude * (h.omega * t + h.phase).cos()
    })
}

/// The variance of a realisation, `Σ aᵢ²/2` (m²/s²).
pub fn realisation_variance<T: Real>(harmonics: &[Harmonic<T>]) -> T {
    harmonics
        .iter()
        .fold(T::zero(), |s, h| s + h.amplitude * h.amplitude)
        * cst::<T>(0.5)
}

/// A gust realisation of `N` harmonics stored inline (no allocation).
///
/// # Example
/// ```
/// use marine_core::wind::gust::{GustRealisation, GustSpectrum};
/// use marine_core::random::Rng;
/// let s = GustSpectrum::froya(15.0, 20.0).unwrap();
/// let g: GustRealisation<f64, 200> = GustRealisation::new(&s, 1e-4, 1.0, &mut Rng::new(7)).unwrap();
/// let again: GustRealisation<f64, 200> = GustRealisation::new(&s, 1e-4, 1.0, &mut Rng::new(7)).unwrap();
/// assert_eq!(g.speed(12.5), again.speed(12.5)); // the same seed, the same gusts
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GustRealisation<T: Real, const N: usize> {
    harmonics: [Harmonic<T>; N],
}

impl<T: Real, const N: usize> GustRealisation<T, N> {
    /// `N` harmonics of `spectrum` over `[f_min, f_max]` (Hz) from `rng` ([`harmonics`]).
    ///
    /// # Errors
    /// As [`harmonics`].
    pub fn new(spectrum: &GustSpectrum<T>, f_min: T, f_max: T, rng: &mut Rng) -> Result<Self> {
        let mut h = [Harmonic {
            amplitude: T::zero(),
            omega: T::zero(),
            phase: T::zero(),
        }; N];
        harmonics(spectrum, f_min, f_max, rng, &mut h)?;
        Ok(Self { harmonics: h })
    }

    /// The gust speed `u_g(t)` (m/s) at `t` (s).
    #[inline]
    pub fn speed(&self, t: T) -> T {
        gust_speed(&self.harmonics, t)
    }

    /// The harmonics.
    pub fn harmonics(&self) -> &[Harmonic<T>; N] {
        &self.harmonics
    }

    /// The realisation's variance `Σ aᵢ²/2` (m²/s²).
    pub fn variance(&self) -> T {
        realisation_variance(&self.harmonics)
    }
}

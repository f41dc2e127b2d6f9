//! The eight wave spectra of MSS `waveSpectrum`, their moments and characteristic periods.

use crate::error::{Error, Result};
use crate::real::{Real, cst, to_f64};

use super::peak::Peak;
use super::torsethaugen::torsethaugen_peaks;

/// Which spectrum a [`Spectrum`] is; the discriminant is MSS's `spectrumType` (1–8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum SpectrumKind {
    /// 1: Bretschneider `S = A ω⁻⁵ exp(−B ω⁻⁴)`.
    Bretschneider = 1,
    /// 2: Pierson–Moskowitz from the wind speed 20 m above the sea.
    PiersonMoskowitz = 2,
    /// 3: ITTC-modified Pierson–Moskowitz from `H_s` and the modal period `T₀`.
    IttcModal = 3,
    /// 4: ITTC-modified Pierson–Moskowitz from `H_s` and the mean period `T₁`.
    IttcMean = 4,
    /// 5: ITTC-modified Pierson–Moskowitz from `H_s` and the zero-crossing period `T_z`.
    IttcZeroCrossing = 5,
    /// 6: JONSWAP from the wind speed 10 m above the sea and the fetch.
    JonswapFetch = 6,
    /// 7: JONSWAP from `H_s`, `ω₀`, `γ` with DNV's normalisation.
    Jonswap = 7,
    /// 8: Torsethaugen's two-peaked spectrum from `H_s`, `ω₀`.
    Torsethaugen = 8,
}

impl SpectrumKind {
    /// MSS's `spectrumType` number (1–8).
    pub fn mss_type(self) -> u8 {
        self as u8
    }
}

/// A one-sided wave-elevation spectrum `S(ω)` (m²·s, ω in rad/s): one of the eight types of MSS
/// `waveSpectrum` (Fossen 2021, §10.2), with its spectral moments and periods.
///
/// Every type is a sum of one or two [`Peak`]s of the generalised JONSWAP form
/// `K x^(−N) exp(−(N/M) x^(−M)) γ^r(x)`, `x = ω/ω_p` (module [`peak`](super::peak)), so the
/// moments `m_k = ∫₀^∞ ωᵏ S dω` are closed form for the Bretschneider family and closed form
/// plus a fixed 1026-point Simpson correction for the peak enhancement of JONSWAP and
/// Torsethaugen. Derived quantities (Fossen 2021, §10.2; DNV-RP-C205 §3.5.5):
///
/// ```text
/// H_s = 4 √m₀ (m),   T₁ = 2π m₀/m₁ (s),   T_z = 2π √(m₀/m₂) (s),   T_p = 2π/ω_p (s)
/// ```
///
/// Gravity `g` (m/s²) is an argument where a formula needs it; MSS uses 9.81, the value of
/// [`Environment::default`](crate::Environment::default) too, so `Environment::default().gravity`
/// reproduces MSS.
///
/// # Example
/// ```
/// use marine_core::waves::Spectrum;
/// // JONSWAP, H_s = 3 m, ω₀ = 0.7 rad/s, γ = 3.3 (MSS waveSpectrum(7, [3 0.7 3.3], w)).
/// let s = Spectrum::<f64>::jonswap(3.0, 0.7, 3.3).unwrap();
/// let hs = s.significant_height().unwrap();
/// assert!((hs / 3.0 - 1.0).abs() < 0.01); // DNV's normalisation is an approximation
/// assert!(s.density(0.7).unwrap() > s.density(0.6).unwrap());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spectrum<T: Real = f64> {
    kind: SpectrumKind,
    peaks: [Option<Peak<T>>; 2],
    omega_0: T,
}

pub(super) use crate::error::positive;

/// Constants of the Bretschneider family: `N = 5`, `M = 4`.
const N5: f64 = 5.0;
const M4: f64 = 4.0;

impl<T: Real> Spectrum<T> {
    fn single(kind: SpectrumKind, peak: Peak<T>) -> Result<Self> {
        peak.validate("parameters")?;
        Ok(Self {
            kind,
            peaks: [Some(peak), None],
            omega_0: peak.omega_p,
        })
    }

    /// `A ω⁻⁵ exp(−B ω⁻⁴)` as a [`Peak`]: `ω_p = (4B/5)^(1/4)`, `K = A ω_p⁻⁵`.
    fn bretschneider_form(kind: SpectrumKind, a: T, b: T) -> Result<Self> {
        let wp = (cst::<T>(0.8) * b).powf(cst(0.25));
        let peak = Peak {
            scale: a / wp.powi(5),
            omega_p: wp,
            n: cst(N5),
            m: cst(M4),
            gamma: T::one(),
        };
        Self::single(kind, peak)
    }

    /// Bretschneider (MSS type 1): `S(ω) = A ω⁻⁵ exp(−B ω⁻⁴)`, `A` in m²·s⁻⁴, `B` in s⁻⁴, both
    /// `> 0` (Bretschneider 1959; Lewis 1989, *PNA* vol. III, §3.4). Peak at `ω_p = (4B/5)^(1/4)`;
    /// `m₀ = A/(4B)`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] naming `"A"` or `"B"`.
    pub fn bretschneider(a: T, b: T) -> Result<Self> {
        Self::bretschneider_form(
            SpectrumKind::Bretschneider,
            positive("A", a)?,
            positive("B", b)?,
        )
    }

    /// Pierson–Moskowitz (MSS type 2) from the mean wind speed `V` (m/s) 20 m above the sea
    /// (Pierson and Moskowitz 1964 measured at 19.5 m): `A = 8.1·10⁻³ g²`, `B = 0.74 (g/V)⁴`
    /// (Fossen 2021, §10.2.1; Lewis 1989). `H_s = 2 √(A/B) = 0.2092 V²/g` (compare
    /// [`significant_height_from_wind`](super::significant_height_from_wind), `0.21 V²/g`).
    ///
    /// MSS's help text writes `A = 8.1 ecp(−3 * g^2)`: a typo for `8.1·10⁻³ g²`, which its code
    /// uses and so does this function.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] naming `"Vwind20"` or `"g"`.
    pub fn pierson_moskowitz(wind_speed_20: T, g: T) -> Result<Self> {
        let v = positive("Vwind20", wind_speed_20)?;
        let g = positive("g", g)?;
        let a = cst::<T>(8.1e-3) * g * g;
        let b = cst::<T>(0.74) * (g / v).powi(4);
        Self::bretschneider_form(SpectrumKind::PiersonMoskowitz, a, b)
    }

    fn ittc(
        kind: SpectrumKind,
        hs: T,
        period: T,
        period_name: &'static str,
        ca: f64,
        cb: f64,
    ) -> Result<Self> {
        let hs = positive("Hs", hs)?;
        let t4 = positive(period_name, period)?.powi(4);
        Self::bretschneider_form(kind, cst::<T>(ca) * hs * hs / t4, cst::<T>(cb) / t4)
    }

    /// ITTC-modified Pierson–Moskowitz from `H_s` (m) and the modal period `T₀ = 2π/ω₀` (s)
    /// (MSS type 3): `A = 487 H_s²/T₀⁴`, `B = 1949/T₀⁴` (Lloyd 1998, *Seakeeping*, §4; ITTC 1978).
    /// With these rounded constants `m₀ = H_s²/16.008` and the peak is at `2π/T₀ · 1.0001`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] naming `"Hs"` or `"T0"`.
    pub fn ittc_modal(hs: T, t0: T) -> Result<Self> {
        Self::ittc(SpectrumKind::IttcModal, hs, t0, "T0", 487.0, 1949.0)
    }

    /// ITTC-modified Pierson–Moskowitz from `H_s` (m) and the mean period `T₁ = 2π m₀/m₁` (s)
    /// (MSS type 4): `A = 173 H_s²/T₁⁴`, `B = 691/T₁⁴` (Lloyd 1998; Fossen 2021, §10.2.1). With
    /// these constants `m₀ = H_s²/15.977` and the moments give back `T₁ · 1.00007`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] naming `"Hs"` or `"T1"`.
    pub fn ittc_mean(hs: T, t1: T) -> Result<Self> {
        Self::ittc(SpectrumKind::IttcMean, hs, t1, "T1", 173.0, 691.0)
    }

    /// ITTC-modified Pierson–Moskowitz from `H_s` (m) and the zero-crossing period
    /// `T_z = 2π √(m₀/m₂)` (s) (MSS type 5): `A = 123 H_s²/T_z⁴`, `B = 495/T_z⁴` (Lloyd 1998;
    /// Fossen 2021, §10.2.1). With these constants `m₀ = H_s²/16.098` and the moments give back
    /// `T_z · 1.0006`. MSS's help text defines `T_z = 2π (m₀/m₁)^½`; the zero-crossing period is
    /// `2π (m₀/m₂)^½` (Rice 1944), which is what these constants belong to.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] naming `"Hs"` or `"Tz"`.
    pub fn ittc_zero_crossing(hs: T, tz: T) -> Result<Self> {
        Self::ittc(SpectrumKind::IttcZeroCrossing, hs, tz, "Tz", 123.0, 495.0)
    }

    /// JONSWAP from the wind speed `V₁₀` (m/s) 10 m above the sea and the fetch `F` (m) (MSS
    /// type 6; Hasselmann et al. 1973 as given by Ochi 1998, *Ocean Waves*, §4.3):
    ///
    /// ```text
    /// x̃ = g F/V₁₀²,  ω₀ = 2π · 3.5 (g/V₁₀) x̃^(−0.33),  α = 0.076 x̃^(−0.22),  γ = 3.3
    /// S(ω) = α g² ω⁻⁵ exp(−(5/4)(ω₀/ω)⁴) γ^r(ω/ω₀)
    /// ```
    ///
    /// (no normalisation factor: `α` is the fetch-law Phillips constant).
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] naming `"Vwind10"`, `"fetch"` or `"g"`.
    pub fn jonswap_fetch(wind_speed_10: T, fetch: T, g: T) -> Result<Self> {
        let v = positive("Vwind10", wind_speed_10)?;
        let f = positive("fetch", fetch)?;
        let g = positive("g", g)?;
        let x = g * f / (v * v);
        let wp = T::two_pi() * cst::<T>(3.5) * (g / v) * x.powf(cst(-0.33));
        let alpha = cst::<T>(0.076) * x.powf(cst(-0.22));
        let peak = Peak {
            scale: alpha * g * g / wp.powi(5),
            omega_p: wp,
            n: cst(N5),
            m: cst(M4),
            gamma: cst(3.3),
        };
        Self::single(SpectrumKind::JonswapFetch, peak)
    }

    /// JONSWAP from `H_s` (m), the peak frequency `ω₀` (rad/s) and the peak enhancement
    /// `1 ≤ γ ≤ 7` (MSS type 7; DNV-RP-C205 (2025) §3.5.5):
    ///
    /// ```text
    /// S(ω) = A_γ (5/16) H_s² ω₀⁴ ω⁻⁵ exp(−(5/4)(ω₀/ω)⁴) γ^r(ω/ω₀),   A_γ = 1 − 0.287 ln γ
    /// ```
    ///
    /// `A_γ` is DNV's approximate normalisation: `m₀ = H_s²/16` to within 0.5 % for γ ≤ 5 and
    /// 1.8 % at γ = 7 (unit tests). With `γ = 1` it is exactly the ITTC/Bretschneider spectrum
    /// with the same `H_s` and `ω₀`. For DNV's recommended `γ` use [`Spectrum::jonswap_dnv`].
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] naming `"Hs"`, `"w0"` or `"gamma"`.
    pub fn jonswap(hs: T, omega0: T, gamma: T) -> Result<Self> {
        let hs = positive("Hs", hs)?;
        let wp = positive("w0", omega0)?;
        if !gamma.is_finite() {
            return Err(Error::NonFinite { name: "gamma" });
        }
        if gamma < T::one() || gamma > cst(7.0) {
            return Err(Error::OutOfRange {
                name: "gamma",
                value: to_f64(gamma),
                expected: "in [1, 7]",
            });
        }
        let a_gamma = T::one() - cst::<T>(0.287) * gamma.ln();
        let peak = Peak {
            scale: a_gamma * cst::<T>(5.0 / 16.0) * hs * hs / wp,
            omega_p: wp,
            n: cst(N5),
            m: cst(M4),
            gamma,
        };
        Self::single(SpectrumKind::Jonswap, peak)
    }

    /// JONSWAP with DNV's peak enhancement [`dnv_peak_enhancement`]`(H_s, ω₀)` (what MSS type 7
    /// does when `γ` is 0 or outside `[1, 7]`).
    ///
    /// # Errors
    /// As [`Spectrum::jonswap`].
    pub fn jonswap_dnv(hs: T, omega0: T) -> Result<Self> {
        let gamma = dnv_peak_enhancement(positive("Hs", hs)?, positive("w0", omega0)?);
        Self::jonswap(hs, omega0, gamma)
    }

    /// Torsethaugen's two-peaked spectrum (wind sea and swell) from `H_s` (m) and the peak
    /// frequency `ω₀` (rad/s) (MSS type 8, `torsetSpectrum`; Torsethaugen 1996, 2004; formulas in
    /// module [`torsethaugen`](super::torsethaugen)). `g` (m/s²) enters the steepness of the
    /// wind sea; MSS uses 9.81.
    ///
    /// MSS picks σ = 0.07/0.09 by the index of the last frequency below the peak, which assumes
    /// an ascending `W`; here σ is chosen per frequency (the same for an ascending grid).
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] naming `"Hs"`, `"w0"` or `"g"`;
    /// [`Error::Infeasible`] where the formulas leave their validity range (a peak enhancement
    /// below 1, where MSS's output turns complex and MSS returns zeros).
    pub fn torsethaugen(hs: T, omega0: T, g: T) -> Result<Self> {
        let hs = positive("Hs", hs)?;
        let w0 = positive("w0", omega0)?;
        let g = positive("g", g)?;
        let peaks = torsethaugen_peaks(hs, w0, g)?;
        Ok(Self {
            kind: SpectrumKind::Torsethaugen,
            peaks,
            omega_0: w0,
        })
    }

    /// The spectrum of MSS `waveSpectrum(spectrumType, Parameter, W)`: `spectrum_type` 1–8 and
    /// `parameters` as MSS takes them (type 1 `[A, B]`, 2 `[Vwind20]`, 3 `[Hs, T0]`,
    /// 4 `[Hs, T1]`, 5 `[Hs, Tz]`, 6 `[Vwind10, fetch]`, 7 `[Hs, w0, gamma]`, 8 `[Hs, w0]`).
    /// For type 7 a `γ` outside `[1, 7]` (0 by convention) selects DNV's `γ`, as in MSS.
    ///
    /// # Errors
    /// [`Error::UnknownName`] (`"spectrumType"`) for a type outside 1–8, [`Error::Shape`]
    /// (`"Parameter"`) for a wrong number of parameters, and the errors of each constructor.
    pub fn from_mss(spectrum_type: i64, parameters: &[T], g: T) -> Result<Self> {
        let count = match spectrum_type {
            2 => 1,
            1 | 3 | 4 | 5 | 6 | 8 => 2,
            7 => 3,
            _ => {
                return Err(Error::UnknownName {
                    name: "spectrumType",
                    expected: "1, 2, ..., 8",
                });
            }
        };
        if parameters.len() != count {
            return Err(Error::Shape {
                name: "Parameter",
                expected: count,
                got: parameters.len(),
            });
        }
        let p = parameters;
        match spectrum_type {
            1 => Self::bretschneider(p[0], p[1]),
            2 => Self::pierson_moskowitz(p[0], g),
            3 => Self::ittc_modal(p[0], p[1]),
            4 => Self::ittc_mean(p[0], p[1]),
            5 => Self::ittc_zero_crossing(p[0], p[1]),
            6 => Self::jonswap_fetch(p[0], p[1], g),
            7 => {
                let gamma = p[2];
                if gamma.is_finite() && gamma >= T::one() && gamma <= cst(7.0) {
                    Self::jonswap(p[0], p[1], gamma)
                } else if gamma.is_finite() {
                    Self::jonswap_dnv(p[0], p[1])
                } else {
                    Err(Error::NonFinite { name: "gamma" })
                }
            }
            _ => Self::torsethaugen(p[0], p[1], g),
        }
    }

    /// Which of the eight types this is.
    pub fn kind(&self) -> SpectrumKind {
        self.kind
    }

    /// The spectrum's peaks: one, or two for Torsethaugen (wind sea, then swell).
    pub fn peaks(&self) -> impl Iterator<Item = &Peak<T>> {
        self.peaks.iter().flatten()
    }

    /// The spectral density `S(ω)` (m²·s) at `ω ≥ 0` (rad/s). `S(0) = 0`, the limit (MSS
    /// replaces a first frequency of 0 by 10⁻⁴ rad/s, where every MSS spectrum is 0 in
    /// floating point too).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] (`"w"`, `≥ 0`).
    pub fn density(&self, omega: T) -> Result<T> {
        if !omega.is_finite() {
            return Err(Error::NonFinite { name: "w" });
        }
        if omega < T::zero() {
            return Err(Error::OutOfRange {
                name: "w",
                value: to_f64(omega),
                expected: ">= 0",
            });
        }
        Ok(self.peaks().fold(T::zero(), |s, p| s + p.density(omega)))
    }

    /// The spectral moment `m_k = ∫₀^∞ ωᵏ S(ω) dω` (m²·s^(−k)), for `k` below the tail exponent
    /// minus one (`k ≤ 3` for the `ω⁻⁵` spectra, `k ≤ 2` for Torsethaugen).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] (`"k"`) where the moment is infinite.
    pub fn moment(&self, k: i32) -> Result<T> {
        self.peaks()
            .try_fold(T::zero(), |s, p| Ok(s + p.moment(k)?))
    }

    /// The significant wave height `H_s = 4 √m₀` (m).
    ///
    /// # Errors
    /// None in practice (`m₀` is finite for every spectrum); the `Result` is [`Self::moment`]'s.
    pub fn significant_height(&self) -> Result<T> {
        Ok(cst::<T>(4.0) * self.moment(0)?.sqrt())
    }

    /// The mean period `T₁ = 2π m₀/m₁` (s).
    ///
    /// # Errors
    /// As [`Self::moment`].
    pub fn mean_period(&self) -> Result<T> {
        Ok(T::two_pi() * self.moment(0)? / self.moment(1)?)
    }

    /// The mean zero-crossing period `T_z = 2π √(m₀/m₂)` (s).
    ///
    /// # Errors
    /// As [`Self::moment`].
    pub fn zero_crossing_period(&self) -> Result<T> {
        Ok(T::two_pi() * (self.moment(0)? / self.moment(2)?).sqrt())
    }

    /// The peak frequency `ω_p` (rad/s): the maximum of `S` for the single-peaked types, the
    /// parameter `ω₀` for Torsethaugen (the maximum of the sum lies close to it, not exactly on
    /// it: the other peak's flank tilts it).
    pub fn peak_frequency(&self) -> T {
        self.omega_0
    }

    /// The peak period `T_p = 2π/ω_p` (s).
    pub fn peak_period(&self) -> T {
        T::two_pi() / self.omega_0
    }
}

/// DNV's peak enhancement factor for JONSWAP (DNV-RP-C205 (2025) §3.5.5.5), with
/// `κ = T_p/√H_s = 2π/(ω₀ √H_s)` (s/√m):
///
/// ```text
/// γ = 5 for κ ≤ 3.6,   γ = exp(5.75 − 1.15 κ) for 3.6 < κ < 5,   γ = 1 for κ ≥ 5
/// ```
///
/// `hs` in m, `omega0` in rad/s. MSS type 7 uses it when its `γ` is 0 or outside `[1, 7]`.
pub fn dnv_peak_enhancement<T: Real>(hs: T, omega0: T) -> T {
    let kappa = T::two_pi() / (omega0 * hs.sqrt());
    if kappa <= cst(3.6) {
        cst(5.0)
    } else if kappa <= cst(5.0) {
        (cst::<T>(5.75) - cst::<T>(1.15) * kappa).exp()
    } else {
        T::one()
    }
}

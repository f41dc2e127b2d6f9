//! Ocean waves: spectra, directional spreading, wind ↔ wave height, encounter frequency
//! (Fossen 2021, *Handbook of Marine Craft Hydrodynamics and Motion Control*, 2nd ed., ch. 10;
//! MSS `LIBRARY/environment`, commit 736a3d1).
//!
//! * [`Spectrum`] (`spectra`): the eight spectra of MSS `waveSpectrum` — Bretschneider,
//!   Pierson–Moskowitz, the three ITTC-modified Pierson–Moskowitz forms, JONSWAP from wind and
//!   fetch and from `(H_s, ω₀, γ)` with DNV's normalisation, Torsethaugen's two-peaked
//!   spectrum — with `S(ω)`, the moments `m_k`, `H_s`, `T₁`, `T_z`, `T_p`;
//!   [`dnv_peak_enhancement`].
//! * [`Peak`] (`peak`): the one shape all of them are built from,
//!   `K x^(−N) exp(−(N/M) x^(−M)) γ^r(x)`, with its closed-form moments.
//! * [`torsethaugen`]: the parameters of Torsethaugen's wind-sea and swell peaks.
//! * [`Spreading`], [`directional_density`] (`spreading`): `cosⁿ` and `cos-2s` spreading,
//!   `S(ω, μ) = S(ω) D(μ − μ₀)` (MSS `waveDirectionalSpectrum`).
//! * [`significant_height_from_wind`], [`wind_speed_from_significant_height`] (`wind`): MSS
//!   `vw2hs`, `hs2vw`.
//! * [`WaveField`], [`WaveKinematics`], [`RegularWave`], [`wave_number`] (`field`): linear
//!   (Airy) kinematics — elevation, particle velocity and acceleration, dynamic pressure — in
//!   deep and finite water, and the interface sea states implement and wave loads consume.
//! * [`SeaSpec`], [`Sea`], [`SeaView`], [`SeaComponent`] (`sea`) and [`WaveResponse`],
//!   [`WaveFrequencyMotion`] (`response`): seeded long- and short-crested sea-state realisations
//!   as sums of harmonics, and Fossen's linear wave-response model fitted to a spectrum with the
//!   wave-frequency motion `η_WF` it drives.
//! * [`loads`]: wave loads without frequency-domain data — Morison loads on slender members
//!   ([`loads::WaveMember`], the members of the Morison damping) and Froude–Krylov loads on
//!   submerged bodies, box barges and vertical cylinders — as the external force `w` in `{b}`.
//! * [`encounter_frequency`], [`wave_frequencies`] (`encounter`): `ω_e = ω − ω² U cos χ / g`
//!   and its multi-valued inverse (MSS `encounter`).
//!
//! **Conventions.** Frequencies `ω` in rad/s, spectra one-sided in m²·s (`∫₀^∞ S dω = m₀`, the
//! elevation variance in m²), directions in rad, spreading functions in 1/rad with
//! `∫ D dμ = 1`. Gravity `g` is an argument wherever it enters (take it from
//! [`Environment`](crate::Environment); its default 9.81 m/s² is MSS's value too). Everything
//! here is plain arithmetic on the scalar `T`, `no_std` and allocation-free; the Gamma function
//! comes from the `libm` crate (module `special`).
//!
//! **Where this differs from MSS** (each also said at the function): MSS's help text for the
//! Pierson–Moskowitz `A` (`8.1 ecp(−3 * g^2)`, a typo for `8.1·10⁻³ g²`) and for `T_z`
//! (`2π (m₀/m₁)^½`, should be `m₂`); a negative frequency is an error (MSS returns a negative
//! "density"); Torsethaugen's σ is chosen per frequency, not by the position in an ascending
//! vector, and an input outside its validity range is an error (MSS returns zeros); the
//! spreading function is normalised exactly (MSS renormalises on its random direction grid).

mod encounter;
pub mod field;
pub mod loads;
pub mod peak;
pub mod response;
pub mod sea;
mod special;
mod spectra;
mod spreading;
pub mod torsethaugen;
mod wind;

pub use encounter::{WaveFrequencies, encounter_frequency, wave_frequencies};
pub use field::{RegularWave, WaveField, WaveKinematics, wave_number};
pub use peak::Peak;
pub use response::{DiscreteWaveResponse, WaveFrequencyMotion, WaveResponse};
#[cfg(feature = "alloc")]
pub use sea::Sea;
pub use sea::{DirectionSampling, SeaComponent, SeaSpec, SeaView};
pub use spectra::{Spectrum, SpectrumKind, dnv_peak_enhancement};
pub use spreading::{Spreading, SpreadingKind, directional_density};
pub use wind::{significant_height_from_wind, wind_speed_from_significant_height};

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_sea;

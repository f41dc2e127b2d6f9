//! Wind: the mean wind and its altitude profile, gusts from a spectrum, the relative wind, and
//! the wind loads on a vessel from coefficient models (Fossen 2021, *Handbook of Marine Craft
//! Hydrodynamics and Motion Control*, 2nd ed., §10.1 "Wind forces and moments"; MSS
//! `LIBRARY/environment/isherwood72.m`, `blendermann94.m`, commit 736a3d1).
//!
//! * [`relative_wind`], [`RelativeWind`] (`relative`): `u_rw = u − V_w cos(β_w − ψ)`,
//!   `v_rw = v − V_w sin(β_w − ψ)`, `V_rw = √(u_rw² + v_rw²)`, `γ_rw = −atan2(v_rw, u_rw)`.
//! * [`WindCoefficients`], [`WindAreas`], [`wind_load`], the [`WindCoefficientModel`] trait
//!   (`coefficients`): `τ_wind = ½ ρ_a V_rw² [C_X A_Fw, C_Y A_Lw, 0, C_K A_Lw H, 0, C_N A_Lw L_oa]`.
//! * [`Isherwood`] (`isherwood`): Isherwood's (1972) regression for merchant ships (MSS
//!   `isherwood72`), with the published coefficient table.
//! * [`Blendermann`], [`ShipType`] (`blendermann`): Blendermann's (1994) formulas with his
//!   per-ship-type parameters (MSS `blendermann94`).
//! * [`CoefficientTable`] (`table`): user tables `C_X, C_Y, C_K, C_N (γ_rw)`, periodic linear
//!   interpolation, optionally mirrored from `[0, π]` for a port–starboard symmetric vessel.
//! * [`profile`]: the power-law, logarithmic and Frøya mean-wind profiles `U(z)`.
//! * [`gust`]: the Harris and Frøya (NPD / ISO 19901-1, "NORSEPP") gust spectra and seeded
//!   realisations as sums of harmonics.
//!
//! # Conventions
//! * **Wind direction `β_w`** (rad, from North towards East) is the direction the wind blows
//!   **towards**, as for waves ([`waves::field`](crate::waves::field)) and currents
//!   ([`Current`](crate::Current)): the wind velocity in `{n}` is `V_w [cos β_w, sin β_w]`, so
//!   that `u_w = V_w cos(β_w − ψ)`, `v_w = V_w sin(β_w − ψ)` are its body components
//!   (Fossen 2021, eq. 10.10). A meteorological direction (where the wind comes *from*, as
//!   weather reports give it) is converted by [`direction_towards`]: `β_w = β_from + π`.
//! * **Relative wind angle `γ_rw`** (rad, wrapped to `(−π, π]`) is Fossen's angle of attack
//!   `γ_rw = −atan2(v_rw, u_rw)`: `γ_rw = 0` is a relative wind from dead ahead, `±π` from
//!   astern, and `γ_rw = +π/2` a relative wind **from port** (blowing towards starboard, so that
//!   `C_Y(π/2) > 0` pushes the vessel to starboard, +y). Every coefficient model here follows
//!   this sign convention (that of Blendermann 1994 and of MSS since 2008).
//! * **Loads** are in `{b}` about the coordinate origin, `[X, Y, Z, K, M, N]` (N, N·m), with
//!   `Z = M = 0` (the wind's heave force and pitch moment are neglected, as in Fossen 2021
//!   §10.1.1).
//! * **Air density `ρ_a`** (kg/m³) is an argument; [`AIR_DENSITY`] is the ISO 2533 standard
//!   atmosphere at sea level (15 °C, 101.325 kPa); MSS hard-codes [`MSS_AIR_DENSITY`].
//!
//! Everything here is plain arithmetic on the scalar `T`, `no_std` and allocation-free: tables
//! are borrowed slices or `const` arrays, realisations are caller-provided slices or arrays.
//!
//! **Where this differs from MSS** (each also said at the item): `isherwood72` gives `τ_Y`, `τ_N`
//! the sign of the raw angle, which is wrong for `γ_r ∈ (π, 2π)` (a relative wind from
//! starboard written as a positive angle); here the sign is that of the wrapped angle.
//! `blendermann94`'s help text swaps `sH` and `sL` (its formulas use `sH` as the *height* of the
//! lateral-area centroid, in `C_K`, and `sL` as its *longitudinal* position, in `C_N`), and its
//! `C_N` is not odd in `γ_r` for negative angles; here `C_N(−γ) = −C_N(γ)`.

pub mod blendermann;
pub mod coefficients;
pub mod gust;
pub mod isherwood;
pub mod profile;
pub mod relative;
pub mod table;

pub use blendermann::{BLENDERMANN_TABLE, Blendermann, BlendermannParameters, ShipType};
pub use coefficients::{WindAreas, WindCoefficientModel, WindCoefficients, wind_load};
pub use isherwood::{ISHERWOOD_A, ISHERWOOD_ANGLES_DEG, ISHERWOOD_B, ISHERWOOD_C, Isherwood};
pub use relative::{RelativeWind, direction_towards, relative_wind};
pub use table::{CoefficientTable, TableSymmetry};

/// Density of air `ρ_a = 1.225 kg/m³`: the ISO 2533 (1975) standard atmosphere at sea level,
/// 15 °C and 101.325 kPa (ideal gas, `ρ = p / (R_s T)` with `R_s = 287.05 J/(kg·K)`).
pub const AIR_DENSITY: f64 = 1.225;

/// The air density hard-coded in MSS `isherwood72` and `blendermann94`, `1.224 kg/m³` (its
/// comment says "at 20 °C"; the ideal-gas value at 20 °C and 101.325 kPa is 1.204 kg/m³).
pub const MSS_AIR_DENSITY: f64 = 1.224;

#[cfg(test)]
mod tests;

//! Mean-wind profiles `U(z)`: the speed of the mean wind at the height `z` above the sea surface.
//!
//! * [`power_law`]: `U(z) = U_r (z/z_r)^α` (DNV-RP-C205, *Environmental conditions and
//!   environmental loads*, 2010, §2.3.2; α ≈ 0.12 over the open sea).
//! * [`logarithmic`]: `U(z) = U_r ln(z/z₀) / ln(z_r/z₀)` with the terrain roughness `z₀` (DNV-RP-C205
//!   §2.3.2, written there as `U(z) = U(H) [1 + ln(z/H)/ln(H/z₀)]`; `z₀ ≈ 10⁻⁴–10⁻³ m` over the
//!   open sea).
//! * [`froya`]: the Frøya profile of the Norwegian Petroleum Directorate (NPD), adopted in the
//!   wind annex of ISO 19901-1 (2015) and in DNV-RP-C205 §2.3 for strong winds over the North Sea
//!   (Andersen & Løvseth, *The Frøya database and maritime boundary layer wind description*,
//!   Marine Structures 19, 2006):
//!
//! ```text
//! U(z, t) = U₀ [1 + C ln(z/10)] [1 − 0.41 I_u(z) ln(t/t₀)],   t ≤ t₀ = 3600 s
//! C = 5.73·10⁻² √(1 + 0.148 U₀),   I_u(z) = 0.06 (1 + 0.043 U₀) (z/10)^−0.22
//! ```
//!
//! with `U₀` (m/s) the one-hour mean speed at 10 m and `t` (s) the averaging time.
//!
//! Heights `z` are in metres **above** the mean sea surface (positive up, unlike `{n}`'s `z`).

use crate::error::{Error, Result, positive};
use crate::real::{Real, cst, to_f64};

fn non_negative<T: Real>(name: &'static str, v: T) -> Result<T> {
    if !v.is_finite() {
        return Err(Error::NonFinite { name });
    }
    if v < T::zero() {
        return Err(Error::OutOfRange {
            name,
            value: to_f64(v),
            expected: ">= 0",
        });
    }
    Ok(v)
}

/// The power-law profile `U(z) = U_r (z/z_r)^α` (m/s) from the speed `U_r ≥ 0` (m/s) at the
/// reference height `z_r > 0` (m, usually 10 m), at the height `z ≥ 0` (m), with the exponent
/// `α ≥ 0` (DNV-RP-C205 §2.3.2).
///
/// # Errors
/// [`Error::NonFinite`] / [`Error::OutOfRange`] for a non-finite or out-of-range argument.
///
/// # Example
/// ```
/// use marine_core::wind::profile::power_law;
/// let u = power_law(10.0, 10.0, 40.0, 0.12).unwrap();
/// assert!((u - 10.0 * 4f64.powf(0.12)).abs() < 1e-12);
/// ```
pub fn power_law<T: Real>(speed_ref: T, height_ref: T, height: T, alpha: T) -> Result<T> {
    let u = non_negative("speed_ref", speed_ref)?;
    let zr = positive("height_ref", height_ref)?;
    let z = non_negative("height", height)?;
    let a = non_negative("alpha", alpha)?;
    if z == T::zero() {
        return Ok(if a == T::zero() { u } else { T::zero() });
    }
    Ok(u * (z / zr).powf(a))
}

/// The logarithmic profile `U(z) = U_r ln(z/z₀) / ln(z_r/z₀)` (m/s) from the speed `U_r ≥ 0` at
/// the reference height `z_r > z₀` (m), at the height `z ≥ z₀` (m), with the roughness length
/// `z₀ > 0` (m) (DNV-RP-C205 §2.3.2). `U(z₀) = 0`.
///
/// # Errors
/// [`Error::NonFinite`] / [`Error::OutOfRange`] for a non-finite argument, `z₀ ≤ 0`,
/// `z_r ≤ z₀` or `z < z₀`.
pub fn logarithmic<T: Real>(speed_ref: T, height_ref: T, height: T, roughness: T) -> Result<T> {
    let u = non_negative("speed_ref", speed_ref)?;
    let z0 = positive("roughness", roughness)?;
    let zr = positive("height_ref", height_ref)?;
    let z = non_negative("height", height)?;
    if zr <= z0 {
        return Err(Error::OutOfRange {
            name: "height_ref",
            value: to_f64(zr),
            expected: "> the roughness length z0",
        });
    }
    if z < z0 {
        return Err(Error::OutOfRange {
            name: "height",
            value: to_f64(z),
            expected: ">= the roughness length z0",
        });
    }
    Ok(u * (z / z0).ln() / (zr / z0).ln())
}

/// The Frøya turbulence intensity `I_u(z) = 0.06 (1 + 0.043 U₀) (z/10)^−0.22` (—) for the
/// one-hour mean speed `U₀ ≥ 0` (m/s) at 10 m, at the height `z > 0` (m) (the Frøya model; ISO 19901-1).
///
/// # Errors
/// [`Error::NonFinite`] / [`Error::OutOfRange`] for a non-finite or out-of-range argument.
pub fn froya_turbulence_intensity<T: Real>(speed_10: T, height: T) -> Result<T> {
    let u0 = non_negative("speed_10", speed_10)?;
    let z = positive("height", height)?;
    Ok(cst::<T>(0.06) * (T::one() + cst::<T>(0.043) * u0) * (z / cst(10.0)).powf(cst(-0.22)))
}

/// The Frøya mean-wind speed `U(z, t)` (m/s; see the [module](self) docs) for the one-hour mean
/// speed `U₀ ≥ 0` (m/s) at 10 m, at the height `z > 0` (m), averaged over `0 < t ≤ 3600 s`.
/// `U(10, 3600) = U₀`.
///
/// # Errors
/// [`Error::NonFinite`] / [`Error::OutOfRange`] for a non-finite or out-of-range argument.
pub fn froya<T: Real>(speed_10: T, height: T, averaging_time: T) -> Result<T> {
    let u0 = non_negative("speed_10", speed_10)?;
    let z = positive("height", height)?;
    let t = positive("averaging_time", averaging_time)?;
    let t0 = cst::<T>(3600.0);
    if t > t0 {
        return Err(Error::OutOfRange {
            name: "averaging_time",
            value: to_f64(t),
            expected: "<= 3600 s",
        });
    }
    let c = cst::<T>(5.73e-2) * (T::one() + cst::<T>(0.148) * u0).sqrt();
    let iu = froya_turbulence_intensity(u0, z)?;
    Ok(u0
        * (T::one() + c * (z / cst(10.0)).ln())
        * (T::one() - cst::<T>(0.41) * iu * (t / t0).ln()))
}

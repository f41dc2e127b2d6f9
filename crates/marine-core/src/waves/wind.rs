//! Significant wave height ↔ wind speed of a fully developed sea.

use crate::error::{Error, Result};
use crate::real::{Real, cst, to_f64};

fn checked<T: Real>(name: &'static str, v: T, g: T) -> Result<()> {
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
    if !(g.is_finite() && g > T::zero()) {
        return Err(Error::OutOfRange {
            name: "g",
            value: to_f64(g),
            expected: "> 0 and finite",
        });
    }
    Ok(())
}

/// The significant wave height of a fully developed sea, `H_s = 0.21 V²/g` (m), from the mean
/// wind speed `V ≥ 0` (m/s, about 20 m above the sea) and `g` (m/s², MSS 9.81) (Fossen 2021,
/// §10.2.1, from the Pierson–Moskowitz spectrum, whose own `H_s` is `0.2092 V²/g`; MSS `vw2hs`).
///
/// # Example
/// ```
/// use marine_core::waves::{significant_height_from_wind, wind_speed_from_significant_height};
/// let hs = significant_height_from_wind(15.0, 9.81).unwrap();
/// approx::assert_relative_eq!(wind_speed_from_significant_height(hs, 9.81).unwrap(), 15.0, max_relative = 1e-15);
/// ```
///
/// # Errors
/// [`Error::NonFinite`] / [`Error::OutOfRange`] (`"Vw"`, `"g"`).
#[doc(alias = "vw2hs")]
pub fn significant_height_from_wind<T: Real>(wind_speed: T, g: T) -> Result<T> {
    checked("Vw", wind_speed, g)?;
    Ok(cst::<T>(0.21) * wind_speed * wind_speed / g)
}

/// The wind speed of a fully developed sea of significant height `H_s ≥ 0` (m),
/// `V = √(g H_s/0.21)` (m/s), the inverse of [`significant_height_from_wind`] (MSS `hs2vw`).
///
/// # Errors
/// [`Error::NonFinite`] / [`Error::OutOfRange`] (`"Hs"`, `"g"`).
#[doc(alias = "hs2vw")]
pub fn wind_speed_from_significant_height<T: Real>(hs: T, g: T) -> Result<T> {
    checked("Hs", hs, g)?;
    Ok((g * hs / cst(0.21)).sqrt())
}

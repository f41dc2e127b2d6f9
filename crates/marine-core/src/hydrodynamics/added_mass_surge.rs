//! Söding's approximation of the surge added mass (Söding 1982, *Prediction of ship steering
//! capabilities*, Schiffstechnik 29; Fossen 2021, eq. 6.70; MSS `addedMassSurge`).

use super::{density, positive};
use crate::Environment;
use crate::error::Result;
use crate::real::{Real, cst};

/// The surge added mass `A₁₁ = −X_u̇` (kg) of a craft of mass `m` (kg) and length `L` (m):
///
/// ```text
/// A₁₁ = 2.7 ρ ∇^(5/3) / L²,    ∇ = m / ρ  (m³)
/// ```
///
/// with the water density `ρ` (kg/m³) from `env` (MSS's default is 1025). The ratio `A₁₁/m`,
/// MSS's second output, is typically 0.05–0.15 for ships and AUVs.
///
/// # Errors
/// [`Error::OutOfRange`](crate::Error::OutOfRange) / [`Error::NonFinite`](crate::Error::NonFinite)
/// unless `m`, `L` and `ρ` are finite and `> 0`.
///
/// # Example
/// ```
/// use marine_core::{hydrodynamics::added_mass_surge, Environment};
/// let a11 = added_mass_surge(30.0, 1.6, &Environment::default()).unwrap();
/// let nabla: f64 = 30.0 / 1025.0;
/// approx::assert_relative_eq!(a11, 2.7 * 1025.0 * nabla.powf(5.0 / 3.0) / 1.6_f64.powi(2), epsilon = 1e-12);
/// assert!(a11 / 30.0 > 0.05 && a11 / 30.0 < 0.15);
/// ```
#[doc(alias = "addedMassSurge")]
#[inline]
pub fn added_mass_surge<T: Real>(m: T, length: T, env: &Environment<T>) -> Result<T> {
    let (m, l, rho) = (positive("m", m)?, positive("L", length)?, density(env)?);
    let nabla = m / rho;
    Ok(cst::<T>(2.7) * rho * nabla.powf(cst(5.0 / 3.0)) / (l * l))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn scales_as_l_to_the_minus_two() {
        let env = Environment::default();
        let a = added_mass_surge(2000.0, 5.0, &env).unwrap();
        let b = added_mass_surge(2000.0, 10.0, &env).unwrap();
        assert_relative_eq!(a / b, 4.0, epsilon = 1e-12);
        assert!(added_mass_surge(0.0, 1.0, &env).is_err());
        let f = added_mass_surge(30.0f32, 1.6, &Environment::default()).unwrap();
        assert_relative_eq!(f, 3.004_992, epsilon = 1e-4);
    }
}

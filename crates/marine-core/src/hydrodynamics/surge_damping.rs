//! Surge damping blended from linear (low speed) to quadratic (high speed) (Fossen 2021, §6.4.2;
//! MSS `forceSurgeDamping`).
//!
//! ```text
//! X_u = −(m − X_u̇) / T₁,   X_u̇ = −A₁₁ (Söding, [`added_mass_surge`])
//! X_|u|u = −½ ρ S (1 + k) C_f(R_n),  C_f = 0.075 / (log₁₀(R_n + 10⁻¹⁰) − 2)²,  R_n = L |u_r| / ν
//!    (or X_|u|u = −τ_max / u_max² from the maximum thrust)
//! σ = 1 − tanh(|u_r| / u_cross),   u_cross = 2 m/s,   k = 0.1
//! X = σ X_u u_r + (1 − σ) X_|u|u |u_r| u_r
//! ```

use super::{added_mass_surge, density, finite, positive, viscosity};
use crate::Environment;
use crate::error::Result;
use crate::real::{Real, cst};

/// The crossover speed `u_cross` (m/s) of the blend `σ = 1 − tanh(|u_r|/u_cross)` (as MSS).
pub const SURGE_CROSSOVER_SPEED: f64 = 2.0;

/// The form factor `k` of the ITTC resistance in [`surge_damping`] (as MSS).
pub const SURGE_FORM_FACTOR: f64 = 0.1;

/// Where the quadratic coefficient `X_|u|u` of [`surge_damping`] comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SurgeQuadratic<T: Real = f64> {
    /// The ITTC-57 line at the current speed: `X_|u|u = −½ ρ S (1 + k) C_f(R_n)` (MSS with 8
    /// arguments; MSS's `u_max` is not used then).
    Ittc57,
    /// From the maximum thrust `τ_max` (N) reached at the maximum speed `u_max` (m/s):
    /// `X_|u|u = −τ_max / u_max²` (MSS with the 9th argument `thrust_max`).
    MaxThrust {
        /// Maximum speed `u_max > 0` (m/s).
        u_max: T,
        /// Maximum thrust `τ_max > 0` (N).
        thrust_max: T,
    },
}

/// The surge damping force and its coefficients (SNAME signs: negative).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurgeDamping<T: Real = f64> {
    /// The damping force `X` (N) on the craft, opposing `u_r`.
    pub x: T,
    /// The linear coefficient `X_u` (kg/s).
    pub x_u: T,
    /// The quadratic coefficient `X_|u|u` (kg/m).
    pub x_uu: T,
}

/// Blended surge damping (equations in the module documentation) of a craft of mass `m` (kg),
/// wetted surface `S` (m²), length `L` (m) and surge time constant `T₁` (s) at the relative
/// surge speed `u_r` (m/s); `ρ` and `ν` from `env` (MSS takes ρ as an argument and hard-codes
/// `ν = 10⁻⁶ m²/s`). MSS returns `[X, Xuu, Xu]` in that order.
///
/// **Difference from MSS:** MSS blends with `σ = 1 − tanh(u_r/u_cross)`, which exceeds 1 astern;
/// then `1 − σ < 0` and, at large reverse speed, `X` pushes the craft along its motion (MSS gives
/// `X = −1296 N` at `u_r = −2.5 m/s`). Here `σ` uses `|u_r|`, so `X(−u) = −X(u)` opposes the
/// motion for either sign; ahead (`u_r ≥ 0`) the result is MSS's.
///
/// # Errors
/// [`Error::OutOfRange`](crate::Error::OutOfRange) unless `m`, `S`, `L`, `T₁`, `ρ`, `ν` (and
/// `u_max`, `τ_max`) are `> 0`; [`Error::NonFinite`](crate::Error::NonFinite) for `u_r`.
///
/// # Example
/// ```
/// use marine_core::{hydrodynamics::{surge_damping, SurgeQuadratic}, Environment};
/// let env = Environment { kinematic_viscosity: 1e-6, ..Environment::default() };
/// let ahead = surge_damping(1.5, 30.0, 0.67, 1.6, 20.0, SurgeQuadratic::Ittc57, &env).unwrap();
/// let astern = surge_damping(-1.5, 30.0, 0.67, 1.6, 20.0, SurgeQuadratic::Ittc57, &env).unwrap();
/// assert!(ahead.x < 0.0 && ahead.x_u < 0.0 && ahead.x_uu < 0.0);
/// approx::assert_relative_eq!(astern.x, -ahead.x);
/// ```
#[doc(alias = "forceSurgeDamping")]
#[inline(always)]
pub fn surge_damping<T: Real>(
    u_r: T,
    m: T,
    wetted_surface: T,
    length: T,
    t1: T,
    quadratic: SurgeQuadratic<T>,
    env: &Environment<T>,
) -> Result<SurgeDamping<T>> {
    let u = finite("u_r", u_r)?;
    let m = positive("m", m)?;
    let s = positive("S", wetted_surface)?;
    let l = positive("L", length)?;
    let t1 = positive("T1", t1)?;
    let rho = density(env)?;
    let a11 = added_mass_surge(m, l, env)?;
    let x_u = -(m + a11) / t1;
    let x_uu = match quadratic {
        SurgeQuadratic::Ittc57 => {
            let rn = l / viscosity(env)? * u.abs();
            // MSS's 1e-10 keeps log10 finite at u_r = 0 (where X_|u|u multiplies |u|u = 0).
            let d = (rn + cst(1e-10)).log10() - cst(2.0);
            let cf = cst::<T>(0.075) / (d * d);
            -cst::<T>(0.5) * rho * s * (T::one() + cst(SURGE_FORM_FACTOR)) * cf
        }
        SurgeQuadratic::MaxThrust { u_max, thrust_max } => {
            let umax = positive("u_max", u_max)?;
            -positive("thrust_max", thrust_max)? / (umax * umax)
        }
    };
    Ok(SurgeDamping {
        x: surge_damping_blend(u, x_u, x_uu),
        x_u,
        x_uu,
    })
}

/// The blend of [`surge_damping`] for given coefficients: `X = σ X_u u_r + (1 − σ) X_|u|u |u_r| u_r`
/// (N), `σ = 1 − tanh(|u_r|/u_cross)`, with `X_u` (kg/s) and `X_|u|u` (kg/m). A model whose
/// coefficients do not depend on the speed (`SurgeQuadratic::MaxThrust`) computes them once
/// with [`surge_damping`] and evaluates only this; the result is bit for bit the same.
#[inline(always)]
pub fn surge_damping_blend<T: Real>(u_r: T, x_u: T, x_uu: T) -> T {
    let sigma = T::one() - (u_r.abs() / cst(SURGE_CROSSOVER_SPEED)).tanh();
    sigma * x_u * u_r + (T::one() - sigma) * x_uu * u_r.abs() * u_r
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn env() -> Environment<f64> {
        Environment {
            kinematic_viscosity: 1e-6,
            ..Environment::default()
        }
    }

    #[test]
    fn opposes_motion_both_ways() {
        for &q in &[
            SurgeQuadratic::Ittc57,
            SurgeQuadratic::MaxThrust {
                u_max: 2.0,
                thrust_max: 50.0,
            },
        ] {
            for &u in &[-6.0, -2.5, -1.0, -0.1, 0.1, 1.0, 2.5, 6.0] {
                let d = surge_damping(u, 30.0, 0.67, 1.6, 20.0, q, &env()).unwrap();
                assert!(d.x * u < 0.0, "u = {u}: X = {}", d.x);
                let back = surge_damping(-u, 30.0, 0.67, 1.6, 20.0, q, &env()).unwrap();
                assert_relative_eq!(back.x, -d.x, epsilon = 1e-12);
            }
            let z = surge_damping(0.0, 30.0, 0.67, 1.6, 20.0, q, &env()).unwrap();
            assert_eq!(z.x, 0.0);
            if let SurgeQuadratic::MaxThrust { .. } = q {
                // Speed-independent coefficients: the blend alone is bit for bit the same.
                for &u in &[-3.0, -0.2, 0.0, 0.7, 4.0] {
                    let d = surge_damping(u, 30.0, 0.67, 1.6, 20.0, q, &env()).unwrap();
                    assert_eq!((d.x_u, d.x_uu), (z.x_u, z.x_uu));
                    assert_eq!(surge_damping_blend(u, z.x_u, z.x_uu), d.x);
                }
            }
        }
    }

    #[test]
    fn linear_at_low_speed_quadratic_at_high_speed() {
        let q = SurgeQuadratic::MaxThrust {
            u_max: 2.0,
            thrust_max: 50.0,
        };
        let d = surge_damping(1e-6, 30.0, 0.67, 1.6, 20.0, q, &env()).unwrap();
        assert_relative_eq!(d.x, d.x_u * 1e-6, max_relative = 1e-5);
        let d = surge_damping(40.0, 30.0, 0.67, 1.6, 20.0, q, &env()).unwrap();
        assert_relative_eq!(d.x, d.x_uu * 1600.0, max_relative = 1e-6);
        let f = surge_damping(
            1.5f32,
            30.0,
            0.67,
            1.6,
            20.0,
            SurgeQuadratic::Ittc57,
            &Environment::default(),
        );
        assert!(f.unwrap().x < 0.0);
        assert!(surge_damping(1.0, 30.0, 0.67, 1.6, 0.0, q, &env()).is_err());
    }
}

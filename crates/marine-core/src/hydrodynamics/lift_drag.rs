//! Lift and drag of a hull or a fin with stall (Hoerner 1965; Beard and McLain 2012, *Small
//! Unmanned Aircraft*, §4.2, the blended flat-plate stall model; Fossen 2021, §8.4; MSS
//! `coeffLiftDrag`, `forceLiftDrag`).
//!
//! ```text
//! AR = b²/S,   C_L_α = π AR / (1 + √(1 + (AR/2)²))
//! C_L(α) = (1 − σ) C_L_α α + σ · 2 sgn(α) sin²α cos α
//! C_D(α) = C_D0 + C_L(α)² / (π e AR),   e = 0.3
//! ```
//!
//! `b` the span (m), `S` the planform area (m²), `C_D0` the parasitic drag coefficient, `α` the
//! angle of attack (rad), `σ ∈ [0, 1]` the stall blending (0 = linear lift, 1 = flat plate past
//! stall) and `e` the Oswald efficiency number (0.3, MSS's value for low-aspect-ratio hulls and fins).

use nalgebra::Vector6;

use super::{density, finite, positive};
use crate::Environment;
use crate::error::{Error, Result};
use crate::real::{Real, cst, to_f64};

/// The Oswald efficiency number `e` used by [`lift_drag_coefficients`] (as in MSS).
pub const OSWALD_EFFICIENCY: f64 = 0.3;

/// Lift and drag coefficients (dimensionless, based on the planform area `S`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiftDragCoefficients<T: Real = f64> {
    /// Lift coefficient `C_L`.
    pub cl: T,
    /// Drag coefficient `C_D ≥ C_D0`.
    pub cd: T,
}

/// `C_L(α)` and `C_D(α)` of a lifting surface of span `b` (m) and area `S` (m²) with parasitic
/// drag `C_D0 ≥ 0`, at angle of attack `α` (rad) and stall blending `σ ∈ [0, 1]` (formulas in
/// the module documentation). MSS takes a vector of `α`; here call it per angle.
///
/// # Errors
/// [`Error::OutOfRange`] for `b ≤ 0`, `S ≤ 0`, `C_D0 < 0` or `σ ∉ [0, 1]`; [`Error::NonFinite`].
///
/// # Example
/// ```
/// use marine_core::hydrodynamics::lift_drag_coefficients;
/// let c = lift_drag_coefficients(0.2, 0.36, 0.1, 0.05, 0.0).unwrap();
/// assert!(c.cl > 0.0 && c.cd > 0.1);
/// let s = lift_drag_coefficients(0.2, 0.36, 0.1, -0.05, 0.0).unwrap();
/// approx::assert_relative_eq!(s.cl, -c.cl);         // lift is odd in α, drag even
/// approx::assert_relative_eq!(s.cd, c.cd);
/// ```
#[doc(alias = "coeffLiftDrag")]
pub fn lift_drag_coefficients<T: Real>(
    span: T,
    area: T,
    cd0: T,
    alpha: T,
    sigma: T,
) -> Result<LiftDragCoefficients<T>> {
    let p = Wing::new(span, area, cd0, sigma)?;
    let alpha = finite("alpha", alpha)?;
    let (sa, ca) = alpha.sin_cos();
    Ok(p.coefficients(alpha, sa, ca))
}

/// The checked wing parameters: `C_D0`, the aspect ratio `AR = b²/S`, the lift slope
/// `C_Lα = π AR / (1 + √(1 + (AR/2)²))` and `σ`.
#[derive(Clone, Copy)]
struct Wing<T> {
    cd0: T,
    ar: T,
    cl_alpha: T,
    sigma: T,
}

impl<T: Real> Wing<T> {
    #[inline]
    fn new(span: T, area: T, cd0: T, sigma: T) -> Result<Self> {
        let b = positive("b", span)?;
        let s = positive("S", area)?;
        let cd0 = finite("CD_0", cd0)?;
        let sigma = finite("sigma", sigma)?;
        if cd0 < T::zero() {
            return Err(Error::OutOfRange {
                name: "CD_0",
                value: to_f64(cd0),
                expected: ">= 0",
            });
        }
        if sigma < T::zero() || sigma > T::one() {
            return Err(Error::OutOfRange {
                name: "sigma",
                value: to_f64(sigma),
                expected: "in [0, 1]",
            });
        }
        let ar = b * b / s;
        let half_ar = ar / cst::<T>(2.0);
        let cl_alpha = T::pi() * ar / (T::one() + (T::one() + half_ar * half_ar).sqrt());
        Ok(Self {
            cd0,
            ar,
            cl_alpha,
            sigma,
        })
    }

    /// `C_L`, `C_D` at `α` with `sin α`, `cos α`.
    #[inline]
    fn coefficients(&self, alpha: T, sa: T, ca: T) -> LiftDragCoefficients<T> {
        let (sigma, two) = (self.sigma, cst::<T>(2.0));
        // sgn(0) = 0 in MSS; the flat-plate term is 0 there anyway (sin 0 = 0).
        let cl = (T::one() - sigma) * self.cl_alpha * alpha
            + sigma * two * alpha.signum() * sa * sa * ca;
        let cd = self.cd0 + cl * cl / (T::pi() * cst::<T>(OSWALD_EFFICIENCY) * self.ar);
        LiftDragCoefficients { cl, cd }
    }
}

/// The lift and drag force on a hull or fin in `{b}` (N): with the dynamic pressure
/// `q = ½ ρ U_r² S`, `F_D = q C_D(α)`, `F_L = q C_L(α)`,
///
/// ```text
/// τ = [−F_D cos α + F_L sin α,  0,  −F_D sin α − F_L cos α,  0, 0, 0]
/// ```
///
/// the drag along the flow and the lift normal to it, rotated from the flow axes to `{b}` by the
/// angle of attack `α = atan2(w_r, u_r)` (rad). `U_r` (m/s) is the relative speed, `σ` the stall
/// blending of [`lift_drag_coefficients`] (MSS `forceLiftDrag` uses σ = 0), `ρ` from `env` (MSS
/// hard-codes 1026 kg/m³). Moments are zero: apply the force at the centre of pressure yourself.
///
/// # Errors
/// As [`lift_drag_coefficients`]; [`Error::NonFinite`] for `U_r`.
///
/// # Example
/// ```
/// use marine_core::{hydrodynamics::lift_drag_force, Environment};
/// // Positive α (flow from below): the lift points up (−z), the drag aft (−x).
/// let tau = lift_drag_force(0.2, 0.36, 0.1, 0.1, 1.5, 0.0, &Environment::default()).unwrap();
/// assert!(tau[0] < 0.0 && tau[2] < 0.0);
/// ```
#[doc(alias = "forceLiftDrag")]
pub fn lift_drag_force<T: Real>(
    span: T,
    area: T,
    cd0: T,
    alpha: T,
    u_r: T,
    sigma: T,
    env: &Environment<T>,
) -> Result<Vector6<T>> {
    let alpha = finite("alpha", alpha)?;
    let (sa, ca) = alpha.sin_cos();
    force_at(
        Wing::new(span, area, cd0, sigma)?,
        area,
        alpha,
        sa,
        ca,
        u_r,
        env,
    )
}

/// [`lift_drag_force`] at the relative velocity `(u_r, w_r)` in the body's xz-plane (m/s) and
/// the relative speed `U_r` (m/s): `α = atan2(w_r, u_r)`, with `sin α = w_r/√(u_r² + w_r²)` and
/// `cos α = u_r/√(u_r² + w_r²)` taken from the velocity rather than from `α` (the same to
/// rounding, without two sine–cosine evaluations; at `u_r = w_r = 0` from `α` itself).
///
/// # Errors
/// As [`lift_drag_force`]; [`Error::NonFinite`] for `u_r` or `w_r`.
///
/// # Example
/// ```
/// use marine_core::{hydrodynamics::{lift_drag_force, lift_drag_force_from_velocity}, Environment};
/// let env = Environment::default();
/// let (u, w) = (1.5, 0.1);
/// let a = lift_drag_force(0.2, 0.36, 0.1, f64::atan2(w, u), 1.6, 0.0, &env).unwrap();
/// let b = lift_drag_force_from_velocity(0.2, 0.36, 0.1, u, w, 1.6, 0.0, &env).unwrap();
/// approx::assert_relative_eq!(a, b, max_relative = 1e-14);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn lift_drag_force_from_velocity<T: Real>(
    span: T,
    area: T,
    cd0: T,
    u_r: T,
    w_r: T,
    speed: T,
    sigma: T,
    env: &Environment<T>,
) -> Result<Vector6<T>> {
    let u = finite("u_r", u_r)?;
    let w = finite("w_r", w_r)?;
    let alpha = w.atan2(u);
    let h = (u * u + w * w).sqrt();
    let (sa, ca) = if h > T::zero() && h.is_finite() {
        (w / h, u / h)
    } else {
        alpha.sin_cos()
    };
    force_at(
        Wing::new(span, area, cd0, sigma)?,
        area,
        alpha,
        sa,
        ca,
        speed,
        env,
    )
}

/// The force of the wing `p` of area `S` at `α` (with `sin α`, `cos α`) and the speed `U_r`.
#[inline]
fn force_at<T: Real>(
    p: Wing<T>,
    area: T,
    alpha: T,
    sa: T,
    ca: T,
    u_r: T,
    env: &Environment<T>,
) -> Result<Vector6<T>> {
    let c = p.coefficients(alpha, sa, ca);
    let u = finite("U_r", u_r)?;
    let rho = density(env)?;
    let q = cst::<T>(0.5) * rho * u * u * area;
    let (fd, fl) = (q * c.cd, q * c.cl);
    Ok(Vector6::new(
        -ca * fd + sa * fl,
        T::zero(),
        -sa * fd - ca * fl,
        T::zero(),
        T::zero(),
        T::zero(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn velocity_form_equals_the_angle_form() {
        let env = Environment::default();
        for &(u, w) in &[
            (1.5, 0.1),
            (-0.7, 0.3),
            (0.0, -0.4),
            (0.2, 0.0),
            (-1.0, -1e-3),
            (0.0, 0.0),
            (-0.0, 0.0),
            (1e-300, 1e-300),
        ] {
            for sigma in [0.0, 0.3, 1.0] {
                let a =
                    lift_drag_force(0.19, 0.8, 0.2, f64::atan2(w, u), 1.3, sigma, &env).unwrap();
                let b =
                    lift_drag_force_from_velocity(0.19, 0.8, 0.2, u, w, 1.3, sigma, &env).unwrap();
                assert_relative_eq!(a, b, epsilon = 1e-12, max_relative = 1e-13);
            }
        }
        assert!(
            lift_drag_force_from_velocity(0.19, 0.8, 0.2, f64::NAN, 0.0, 1.0, 0.0, &env).is_err()
        );
    }

    #[test]
    fn linear_lift_slope_and_induced_drag() {
        let c = lift_drag_coefficients(1.0, 1.0, 0.0, 1e-3, 0.0).unwrap();
        let cl_alpha = core::f64::consts::PI / (1.0 + 1.25f64.sqrt());
        assert_relative_eq!(c.cl, cl_alpha * 1e-3, epsilon = 1e-15);
        assert_relative_eq!(
            c.cd,
            c.cl * c.cl / (core::f64::consts::PI * 0.3),
            epsilon = 1e-18
        );
    }

    #[test]
    fn stall_flat_plate_limit() {
        // σ = 1: flat plate, C_L = 2 sin²α cos α, maximal at α = atan(√2) and 0 at 90°.
        let a = 2f64.sqrt().atan();
        let c = lift_drag_coefficients(0.2, 0.36, 0.1, a, 1.0).unwrap();
        assert_relative_eq!(c.cl, 2.0 * a.sin().powi(2) * a.cos(), epsilon = 1e-15);
        let c90 =
            lift_drag_coefficients(0.2, 0.36, 0.1, core::f64::consts::FRAC_PI_2, 1.0).unwrap();
        assert!(c90.cl.abs() < 1e-15);
        // Past stall, the blended lift is below the linear one.
        // (A high-aspect-ratio fin, AR = 9.)
        let lin = lift_drag_coefficients(1.8, 0.36, 0.1, 0.6, 0.0).unwrap();
        let stalled = lift_drag_coefficients(1.8, 0.36, 0.1, 0.6, 0.8).unwrap();
        assert!(stalled.cl < lin.cl && stalled.cl > 0.0);
        assert!(lift_drag_coefficients(0.2, 0.36, 0.1, 0.6, 1.5).is_err());
        assert!(lift_drag_coefficients(0.0, 0.36, 0.1, 0.6, 0.5).is_err());
    }

    #[test]
    fn force_signs_and_dissipation() {
        let env = Environment::default();
        for &a in &[-0.3f64, -0.05, 0.0, 0.05, 0.3] {
            let tau = lift_drag_force(0.2, 0.36, 0.1, a, 2.0, 0.0, &env).unwrap();
            // The drag does negative work on the flow direction (u_r, w_r) ∝ (cos α, sin α).
            let power = tau[0] * a.cos() + tau[2] * a.sin();
            let c = lift_drag_coefficients(0.2, 0.36, 0.1, a, 0.0).unwrap();
            assert_relative_eq!(power, -0.5 * 1025.0 * 4.0 * 0.36 * c.cd, epsilon = 1e-9);
            // The lift is normal to the flow: −sin α X + cos α Z = −F_L.
            assert_relative_eq!(
                -a.sin() * tau[0] + a.cos() * tau[2],
                -0.5 * 1025.0 * 4.0 * 0.36 * c.cl,
                epsilon = 1e-9
            );
        }
        let t32 =
            lift_drag_force(0.2f32, 0.36, 0.1, 0.1, 1.5, 0.0, &Environment::default()).unwrap();
        let t64 = lift_drag_force(0.2, 0.36, 0.1, 0.1, 1.5, 0.0, &env).unwrap();
        assert_relative_eq!(t32[2] as f64, t64[2], max_relative = 1e-5);
    }
}

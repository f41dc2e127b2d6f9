//! Ocean-current effects (Fossen 2021, §10.3; Antonelli §2.4.3 and §2.7.1).
//!
//! For a current that is constant and irrotational in `{n}`, with velocity `v_cⁿ` (m/s; see
//! [`crate::Current::velocity_ned`]), the hydrodynamic terms (added mass, damping) act on the
//! relative velocity `ν_r = ν − ν_c` with `ν_c = [Rᵀ v_cⁿ; 0₃]`, and
//! `ν̇_c = [−S(ω) Rᵀ v_cⁿ; 0₃]`. The regressor forms model the current instead as a disturbance
//! `τ_C` on the left-hand side, merged with the restoring forces into the "persistent" terms that
//! act on a vehicle at rest.
//!
//! Currents that vary:
//!
//! * [`GaussMarkov`], [`GaussMarkovCurrent`] (`gauss_markov`): Fossen's first-order
//!   Gauss–Markov speed, direction (and vertical component) `V̇_c + μ V_c = w` with limits,
//!   seeded and reproducible, exact and Euler discretisations, Fossen's limiter.
//! * [`PowerLaw`], [`DepthScaled`], [`TabulatedProfile`] (`profile`): depth profiles for
//!   underwater vehicles, the 1/7 power law and the linear wind-generated profile of
//!   DNV-RP-C205 §4.1.4, and measured profiles on slices.
//! * [`CurrentField`], [`CurrentState`], [`CurrentSegment`], [`CurrentSeries`],
//!   [`current_acceleration_varying`], [`current_in_body_field`] (`varying`): any current
//!   `v_cⁿ(t, p)` in the relative-velocity equations,
//!   `ν̇_c = [−S(ω) Rᵀ v_cⁿ + Rᵀ (∂v_cⁿ/∂t + ∂v_cⁿ/∂z ż); 0₃]`.
//!
//! Everything here is `no_std` and allocation-free.

pub mod gauss_markov;
pub mod profile;
pub mod varying;

pub use gauss_markov::{Discretisation, GaussMarkov, GaussMarkovCurrent, Limiter};
pub use profile::{DepthScaled, PowerLaw, TabulatedProfile};
pub use varying::{
    CurrentField, CurrentSegment, CurrentSeries, CurrentState, current_acceleration_varying,
    current_in_body_field,
};

use nalgebra::{Matrix3, SMatrix, Vector3, Vector6};

use crate::math::skew;
use crate::real::Real;

/// The current velocity in `{b}` as a 6-vector, `ν_c = [Rᵀ v_cⁿ; 0₃]` (m/s).
///
/// `r` is the rotation from `{b}` to `{n}` (from Euler angles or a quaternion alike).
pub fn current_velocity<T: Real>(r: &Matrix3<T>, v_c_ned: &Vector3<T>) -> Vector6<T> {
    let v = r.transpose() * v_c_ned;
    Vector6::new(v.x, v.y, v.z, T::zero(), T::zero(), T::zero())
}

/// The relative velocity `ν_r = ν − [Rᵀ v_cⁿ; 0₃]` (m/s, rad/s) (Antonelli eq. 2.41).
///
/// # Example
/// ```
/// use marine_core::current::relative_velocity;
/// use nalgebra::{Matrix3, Vector3, Vector6};
/// // Heading north at 2 m/s into a 0.5 m/s current flowing north: 1.5 m/s through the water.
/// let nu = Vector6::new(2.0, 0.0, 0.0, 0.0, 0.0, 0.0);
/// let nu_r = relative_velocity(&nu, &Matrix3::identity(), &Vector3::new(0.5, 0.0, 0.0));
/// assert_eq!(nu_r[0], 1.5);
/// ```
pub fn relative_velocity<T: Real>(
    nu: &Vector6<T>,
    r: &Matrix3<T>,
    v_c_ned: &Vector3<T>,
) -> Vector6<T> {
    nu - current_velocity(r, v_c_ned)
}

/// The rate of the body-frame current velocity, `ν̇_c = [−S(ω) Rᵀ v_cⁿ; 0₃]` (m/s²), for a
/// current constant in `{n}` (from `d/dt Rᵀ = −S(ω) Rᵀ`, since `Ṙ = R S(ω)`).
pub fn current_acceleration<T: Real>(
    nu: &Vector6<T>,
    r: &Matrix3<T>,
    v_c_ned: &Vector3<T>,
) -> Vector6<T> {
    let omega = nu.fixed_rows::<3>(3).into_owned();
    let a = -(skew(&omega) * (r.transpose() * v_c_ned));
    Vector6::new(a.x, a.y, a.z, T::zero(), T::zero(), T::zero())
}

/// The regressor of a current disturbance constant in `{n}` (Antonelli eq. 2.43):
/// `τ_C = Φ_C(R) θ_C` with `Φ_C = diag(Rᵀ, Rᵀ)` and `θ_C` the force (N) and moment (N·m) in `{n}`.
/// (A disturbance constant in `{b}` has the trivial regressor `I₆`, eq. 2.44.)
pub fn disturbance_regressor<T: Real>(r: &Matrix3<T>) -> SMatrix<T, 6, 6> {
    let mut phi = SMatrix::<T, 6, 6>::zeros();
    let rt = r.transpose();
    phi.fixed_view_mut::<3, 3>(0, 0).copy_from(&rt);
    phi.fixed_view_mut::<3, 3>(3, 3).copy_from(&rt);
    phi
}

/// The 6×10 regressor of the persistent terms with the current constant in `{b}` (Antonelli
/// eq. 2.55): `g(R) + τ_C = Φ_P′(R) θ_P′` with
///
/// ```text
///          ⎡ −Rᵀz     0₃ₓ₃      I₃   0₃ₓ₃ ⎤
/// Φ_P′ =   ⎣  0₃ₓ₁   S(Rᵀz)    0₃ₓ₃   I₃  ⎦,
/// θ_P′ = [W − B, x_g W − x_b B, y_g W − y_b B, z_g W − z_b B, τ_C (6)]
/// ```
///
/// `z = [0, 0, 1]` (down). The seed prints `+Rᵀz` in the first column (and in eq. 2.47); that
/// sign contradicts its own Euler-angle form (2.45), whose surge entry is `+(W − B) sin θ`
/// while `(Rᵀz)₁ = −sin θ`: the tests check this regressor against the restoring forces.
pub fn persistent_regressor_body<T: Real>(r: &Matrix3<T>) -> SMatrix<T, 6, 10> {
    let rz = r.transpose().column(2).into_owned();
    let mut phi = SMatrix::<T, 6, 10>::zeros();
    phi.fixed_view_mut::<3, 1>(0, 0).copy_from(&(-rz));
    phi.fixed_view_mut::<3, 3>(3, 1).copy_from(&skew(&rz));
    phi.fixed_view_mut::<3, 3>(0, 4)
        .copy_from(&Matrix3::identity());
    phi.fixed_view_mut::<3, 3>(3, 7)
        .copy_from(&Matrix3::identity());
    phi
}

/// The 6×9 regressor of the persistent terms with the current constant in `{n}` (Antonelli
/// eq. 2.56): `g(R) + Φ_C(R) θ_C = Φ_P(R) θ_P` with
///
/// ```text
///        ⎡  0₃ₓ₃     Rᵀ   0₃ₓ₃ ⎤
/// Φ_P =  ⎣ S(Rᵀz)  0₃ₓ₃    Rᵀ  ⎦,
/// θ_P = [r_g W − r_b B (3), f_C − (W − B) z (3), m_C (3)]
/// ```
///
/// where `f_C`, `m_C` are the current force and moment in `{n}`: the net vertical weight is a force
/// constant in `{n}` and merges with the current's.
pub fn persistent_regressor_ned<T: Real>(r: &Matrix3<T>) -> SMatrix<T, 6, 9> {
    let rt = r.transpose();
    let rz = rt.column(2).into_owned();
    let mut phi = SMatrix::<T, 6, 9>::zeros();
    phi.fixed_view_mut::<3, 3>(3, 0).copy_from(&skew(&rz));
    phi.fixed_view_mut::<3, 3>(0, 3).copy_from(&rt);
    phi.fixed_view_mut::<3, 3>(3, 6).copy_from(&rt);
    phi
}

#[cfg(test)]
mod tests;

/// The shared check of a current table: `speed ≥ 0` everywhere and the abscissa (`"depth"` or
/// `"time"`) strictly increasing; [`Error::OutOfRange`](crate::Error::OutOfRange) naming the
/// column otherwise. (Finiteness is checked by the callers, column by column.)
fn check_table<T: crate::Real>(
    axis_name: &'static str,
    axis: &[T],
    speed: &[T],
) -> crate::error::Result<()> {
    use crate::real::to_f64;
    if let Some(v) = speed.iter().find(|v| **v < T::zero()) {
        return Err(crate::Error::OutOfRange {
            name: "speed",
            value: to_f64(*v),
            expected: ">= 0",
        });
    }
    if let Some(w) = axis.windows(2).find(|w| w[1] <= w[0]) {
        return Err(crate::Error::OutOfRange {
            name: axis_name,
            value: to_f64(w[1]),
            expected: "strictly increasing",
        });
    }
    Ok(())
}

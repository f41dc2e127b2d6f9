//! The Coriolis–centripetal matrix `C(ν)` of any system inertia matrix `M`, by the theorem of
//! Sagatun and Fossen (1991) (Fossen 2021, Theorem 3.2; seed slides pp. 10, 13 and 18).
//!
//! A body, or a body and the fluid it drags along, with kinetic energy `T = ½ νᵀ M ν` moves in
//! `{b}` by Kirchhoff's equations (Kirchhoff 1869; seed slides p. 18):
//!
//! ```text
//! d/dt ∂T/∂ν₁ + S(ν₂) ∂T/∂ν₁                 = τ₁
//! d/dt ∂T/∂ν₂ + S(ν₂) ∂T/∂ν₂ + S(ν₁) ∂T/∂ν₁  = τ₂
//! ```
//!
//! with `ν₁ = [u, v, w]`, `ν₂ = [p, q, r]`, `τ₁ = [X, Y, Z]`, `τ₂ = [K, M, N]`. Collecting the
//! velocity terms as `C(ν) ν` with a skew-symmetric `C(ν)` gives [`from_mass_matrix`] (MSS
//! `m2c`). Skew symmetry, `xᵀ C(ν) x = 0` for every x, is the statement that Coriolis and
//! centripetal forces do no work: without damping and external forces `T` stays constant.
//!
//! Every function here uses the symmetric part `(M + Mᵀ)/2` of `M`, as MSS `m2c` does, because
//! the kinetic energy only sees the symmetric part: measured or strip-theory added-mass matrices
//! are often slightly asymmetric.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use crate::math::skew;
use crate::real::{Real, cst};

/// The two halves of the momentum `∂T/∂ν = M_s ν` of the symmetric part `M_s = (M + Mᵀ)/2`:
/// `(M₁₁ν₁ + M₁₂ν₂, M₂₁ν₁ + M₂₂ν₂)` (N·s, N·m·s).
#[inline(always)]
fn momentum<T: Real>(m: &Matrix6<T>, nu: &Vector6<T>) -> (Vector3<T>, Vector3<T>) {
    split((crate::math::mul6(m, nu) + crate::math::tr_mul6(m, nu)) * cst::<T>(0.5))
}

#[inline]
fn split<T: Real>(p: Vector6<T>) -> (Vector3<T>, Vector3<T>) {
    // Built from the entries: `fixed_rows().into_owned()` went through an outlined iterator
    // and a memory round trip that stalled the loads after it.
    (
        Vector3::new(p[0], p[1], p[2]),
        Vector3::new(p[3], p[4], p[5]),
    )
}

#[inline]
fn assemble<T: Real>(a: &Vector3<T>, b: &Vector3<T>) -> Matrix6<T> {
    let sa = -skew(a);
    let sb = -skew(b);
    let mut c = Matrix6::zeros();
    c.fixed_view_mut::<3, 3>(0, 3).copy_from(&sa);
    c.fixed_view_mut::<3, 3>(3, 0).copy_from(&sa);
    c.fixed_view_mut::<3, 3>(3, 3).copy_from(&sb);
    c
}

#[inline(always)]
fn kirchhoff_terms<T: Real>(a: &Vector3<T>, b: &Vector3<T>, nu: &Vector6<T>) -> Vector6<T> {
    let v = Vector3::new(nu[0], nu[1], nu[2]);
    let w = Vector3::new(nu[3], nu[4], nu[5]);
    let f1 = w.cross(a);
    let f2 = w.cross(b) + v.cross(a);
    Vector6::new(f1.x, f1.y, f1.z, f2.x, f2.y, f2.z)
}

/// [`from_mass_matrix`] for a matrix the caller knows to be symmetric (no symmetrisation).
#[inline]
pub(crate) fn from_symmetric_mass_matrix<T: Real>(m: &Matrix6<T>, nu: &Vector6<T>) -> Matrix6<T> {
    let (a, b) = split(m * nu);
    assemble(&a, &b)
}

/// [`force`] for a matrix the caller knows to be symmetric (no symmetrisation).
#[inline(always)]
pub(crate) fn force_symmetric<T: Real>(m: &Matrix6<T>, nu: &Vector6<T>) -> Vector6<T> {
    let (a, b) = split(crate::math::mul6(m, nu));
    kirchhoff_terms(&a, &b, nu)
}

/// The skew-symmetric Coriolis–centripetal matrix of a 6×6 system inertia matrix `M` (kg, kg·m,
/// kg·m²) at the body velocity `ν = [u, v, w, p, q, r]` (m/s, rad/s), by the Sagatun–Fossen
/// theorem (Sagatun and Fossen 1991; Fossen 2021, Theorem 3.2; seed slides p. 10):
///
/// ```text
///        ⎡  0₃ₓ₃              −S(M₁₁ν₁ + M₁₂ν₂) ⎤
/// C(ν) = ⎣ −S(M₁₁ν₁ + M₁₂ν₂)  −S(M₂₁ν₁ + M₂₂ν₂) ⎦ ,   C(ν) = −C(ν)ᵀ
/// ```
///
/// where `Mᵢⱼ` are the 3×3 blocks of the symmetric part `(M + Mᵀ)/2` (an asymmetric `M` is
/// symmetrised first, as in MSS `m2c`), so that `M₂₁ = M₁₂ᵀ`. `C(ν) ν` (N, N·m) are the
/// velocity terms of Kirchhoff's equations (see [`force`]). Because the formula is linear in `M`,
/// `C(ν)` of `M_RB + M_A` is `C_RB(ν) + C_A(ν)`. MSS: `m2c` (6-DOF branch).
///
/// # Example
/// ```
/// use marine_core::coriolis;
/// use nalgebra::{Matrix6, Vector6};
/// // A neutrally buoyant sphere at CG: M = diag(m, m, m, I, I, I) has no Coriolis force.
/// let m = Matrix6::from_diagonal(&Vector6::new(10.0, 10.0, 10.0, 0.4, 0.4, 0.4));
/// let nu = Vector6::new(1.0, 0.2, -0.1, 0.05, 0.3, -0.2);
/// let c = coriolis::from_mass_matrix(&m, &nu);
/// approx::assert_abs_diff_eq!(c + c.transpose(), Matrix6::zeros());
/// // The force is m ω × v in translation, ω × Iω = 0 in rotation.
/// let f = c * nu;
/// let w = nu.fixed_rows::<3>(3).into_owned();
/// let v = nu.fixed_rows::<3>(0).into_owned();
/// approx::assert_relative_eq!(f.fixed_rows::<3>(0).into_owned(), w.cross(&v) * 10.0, epsilon = 1e-12);
/// ```
#[doc(alias = "m2c")]
pub fn from_mass_matrix<T: Real>(m: &Matrix6<T>, nu: &Vector6<T>) -> Matrix6<T> {
    let (a, b) = momentum(m, nu);
    assemble(&a, &b)
}

/// The Coriolis–centripetal force `C(ν) ν` (N, N·m) of a 6×6 system inertia matrix `M`,
/// without forming the matrix: the velocity terms of Kirchhoff's equations (seed slides p. 18),
///
/// ```text
///          ⎡ S(ν₂) ∂T/∂ν₁               ⎤   ⎡ ν₂ × a          ⎤   a = M₁₁ν₁ + M₁₂ν₂
/// C(ν) ν = ⎣ S(ν₂) ∂T/∂ν₂ + S(ν₁) ∂T/∂ν₁ ⎦ = ⎣ ν₂ × b + ν₁ × a ⎦ ,  b = M₂₁ν₁ + M₂₂ν₂
/// ```
///
/// with `∂T/∂ν = [a; b] = M_s ν` for `T = ½ νᵀ M ν` and `M_s = (M + Mᵀ)/2`. The result equals
/// `from_mass_matrix(m, nu) * nu` (and the product with every other skew-symmetric
/// parametrisation).
///
/// # Example
/// ```
/// use marine_core::coriolis;
/// use nalgebra::{Matrix6, Vector6};
/// let mut m = Matrix6::from_diagonal(&Vector6::new(30.0, 50.0, 50.0, 1.0, 8.0, 8.0));
/// m[(1, 5)] = 2.0; m[(5, 1)] = 2.0;
/// let nu = Vector6::new(1.5, 0.1, 0.05, 0.02, -0.03, 0.1);
/// approx::assert_relative_eq!(coriolis::force(&m, &nu), coriolis::from_mass_matrix(&m, &nu) * nu, epsilon = 1e-12);
/// ```
#[inline]
pub fn force<T: Real>(m: &Matrix6<T>, nu: &Vector6<T>) -> Vector6<T> {
    let (a, b) = momentum(m, nu);
    kirchhoff_terms(&a, &b, nu)
}

/// The 3-DOF (surge, sway, yaw) Coriolis–centripetal matrix of a 3×3 system inertia matrix `M`
/// (kg, kg·m, kg·m²) at `ν = [u, v, r]` (m/s, m/s, rad/s):
///
/// ```text
///        ⎡  0    0   −a₂ ⎤    a₁ = M₁₁u + M₁₂v + M₁₃r
/// C(ν) = ⎢  0    0    a₁ ⎥ ,  a₂ = M₂₁u + M₂₂v + M₂₃r,    C(ν) = −C(ν)ᵀ
///        ⎣  a₂  −a₁   0  ⎦
/// ```
///
/// with `Mᵢⱼ` the elements of `(M + Mᵀ)/2`. This is the 6-DOF theorem ([`from_mass_matrix`])
/// restricted to the rows and columns of u, v, r with `w = p = q = 0`, the horizontal-plane
/// maneuvering model of seed ch6 §6.2.1. For the usual xz-plane-symmetric matrix with `M₁₂ = M₁₃ = 0`
/// it is exactly the 3-DOF branch of MSS `m2c`, which assumes that structure: for a surge–sway
/// coupled `M` MSS drops `M₁₂v + M₁₃r` and `M₂₁u`, and this function keeps them so that
/// `C(ν)ν` stays the Kirchhoff force.
///
/// # Example
/// ```
/// use marine_core::coriolis;
/// use nalgebra::{Matrix3, Vector3};
/// // Otter-like 3-DOF M with sway-yaw coupling.
/// let m = Matrix3::new(80.0, 0.0, 0.0, 0.0, 120.0, 8.0, 0.0, 8.0, 40.0);
/// let nu = Vector3::new(1.5, 0.2, 0.1);
/// let c = coriolis::from_mass_matrix_3dof(&m, &nu);
/// approx::assert_relative_eq!(c[(0, 2)], -(120.0 * 0.2 + 8.0 * 0.1));
/// approx::assert_relative_eq!(c[(1, 2)], 80.0 * 1.5);
/// approx::assert_abs_diff_eq!(c + c.transpose(), Matrix3::zeros());
/// ```
#[doc(alias = "m2c")]
pub fn from_mass_matrix_3dof<T: Real>(m: &Matrix3<T>, nu: &Vector3<T>) -> Matrix3<T> {
    let ms = (m + m.transpose()) * cst::<T>(0.5);
    let a1 = ms[(0, 0)] * nu.x + ms[(0, 1)] * nu.y + ms[(0, 2)] * nu.z;
    let a2 = ms[(1, 0)] * nu.x + ms[(1, 1)] * nu.y + ms[(1, 2)] * nu.z;
    let z = T::zero();
    Matrix3::new(z, z, -a2, z, z, a1, a2, -a1, z)
}

/// The kinetic energy `T = ½ νᵀ M ν` (J) of a 6×6 system inertia matrix `M` at the body
/// velocity `ν` (seed slides pp. 18–19: `T_RB = ½ νᵀ M_RB ν`, fluid kinetic energy
/// `T_A = ½ νᵀ M_A ν` after Lamb 1932). Only the symmetric part of `M` contributes.
///
/// # Example
/// ```
/// use marine_core::coriolis;
/// use nalgebra::{Matrix6, Vector6};
/// let m = Matrix6::from_diagonal(&Vector6::new(2.0, 2.0, 2.0, 1.0, 1.0, 1.0));
/// let nu = Vector6::new(3.0, 0.0, 0.0, 0.0, 0.0, 2.0);
/// approx::assert_relative_eq!(coriolis::kinetic_energy(&m, &nu), 0.5 * 2.0 * 9.0 + 0.5 * 4.0);
/// ```
pub fn kinetic_energy<T: Real>(m: &Matrix6<T>, nu: &Vector6<T>) -> T {
    nu.dot(&(m * nu)) * cst::<T>(0.5)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    fn arb_matrix6() -> impl Strategy<Value = Matrix6<f64>> {
        proptest::collection::vec(-10.0..10.0f64, 36).prop_map(|v| Matrix6::from_column_slice(&v))
    }
    fn arb_vector6() -> impl Strategy<Value = Vector6<f64>> {
        proptest::collection::vec(-3.0..3.0f64, 6).prop_map(|v| Vector6::from_column_slice(&v))
    }

    /// The Sagatun–Fossen matrix written out element by element from the seed slides p. 22
    /// (`a₁ … b₃` with the opposite sign convention `aᵢ = −(M_A ν)ᵢ`, i.e. SNAME derivatives).
    fn seed_component_form(m: &Matrix6<f64>, nu: &Vector6<f64>) -> Matrix6<f64> {
        let ms = (m + m.transpose()) * 0.5;
        let d = -ms; // SNAME derivatives X_u̇ … N_ṙ
        let x = |i: usize| (0..6).map(|j| d[(i, j)] * nu[j]).sum::<f64>();
        let (a1, a2, a3, b1, b2, b3) = (x(0), x(1), x(2), x(3), x(4), x(5));
        #[rustfmt::skip]
        let c = Matrix6::new(
            0.0, 0.0, 0.0, 0.0, -a3, a2,
            0.0, 0.0, 0.0, a3, 0.0, -a1,
            0.0, 0.0, 0.0, -a2, a1, 0.0,
            0.0, -a3, a2, 0.0, -b3, b2,
            a3, 0.0, -a1, b3, 0.0, -b1,
            -a2, a1, 0.0, -b2, b1, 0.0,
        );
        c
    }

    proptest! {
        #[test]
        fn skew_symmetric_for_any_matrix(m in arb_matrix6(), nu in arb_vector6(), x in arb_vector6()) {
            let c = from_mass_matrix(&m, &nu);
            prop_assert!((c + c.transpose()).amax() == 0.0);
            let work = x.dot(&(c * x));
            prop_assert!(work.abs() <= 1e-10 * (1.0 + c.amax() * x.norm_squared()));
        }

        #[test]
        fn force_equals_matrix_times_velocity(m in arb_matrix6(), nu in arb_vector6()) {
            let f = force(&m, &nu);
            let g = from_mass_matrix(&m, &nu) * nu;
            prop_assert!((f - g).amax() <= 1e-10 * (1.0 + g.amax()));
        }

        #[test]
        fn matches_seed_component_form(m in arb_matrix6(), nu in arb_vector6()) {
            let c = from_mass_matrix(&m, &nu);
            let s = seed_component_form(&m, &nu);
            prop_assert!((c - s).amax() <= 1e-10 * (1.0 + c.amax()));
        }

        #[test]
        fn only_symmetric_part_matters(m in arb_matrix6(), nu in arb_vector6()) {
            let ms = (m + m.transpose()) * 0.5;
            prop_assert!((from_mass_matrix(&m, &nu) - from_mass_matrix(&ms, &nu)).amax() <= 1e-12 * (1.0 + m.amax()));
        }

        #[test]
        fn linear_in_m(a in arb_matrix6(), b in arb_matrix6(), nu in arb_vector6()) {
            let lhs = from_mass_matrix(&(a + b), &nu);
            let rhs = from_mass_matrix(&a, &nu) + from_mass_matrix(&b, &nu);
            prop_assert!((lhs - rhs).amax() <= 1e-10 * (1.0 + lhs.amax()));
        }

        #[test]
        fn three_dof_is_restriction_of_six_dof(
            v in proptest::collection::vec(-10.0..10.0f64, 9),
            u in -3.0..3.0f64, vv in -3.0..3.0f64, r in -3.0..3.0f64,
        ) {
            let m3 = Matrix3::from_column_slice(&v);
            let idx = [0usize, 1, 5];
            let mut m6 = Matrix6::zeros();
            for (i, &ii) in idx.iter().enumerate() {
                for (j, &jj) in idx.iter().enumerate() {
                    m6[(ii, jj)] = m3[(i, j)];
                }
            }
            let c3 = from_mass_matrix_3dof(&m3, &Vector3::new(u, vv, r));
            let c6 = from_mass_matrix(&m6, &Vector6::new(u, vv, 0.0, 0.0, 0.0, r));
            for (i, &ii) in idx.iter().enumerate() {
                for (j, &jj) in idx.iter().enumerate() {
                    prop_assert!((c3[(i, j)] - c6[(ii, jj)]).abs() <= 1e-12 * (1.0 + c6.amax()));
                }
            }
        }
    }

    /// With `M₁₂ = M₁₃ = 0` the 3-DOF form is MSS's 3-DOF branch, element by element.
    #[test]
    fn three_dof_matches_mss_structure() {
        let m = Matrix3::new(80.0, 0.0, 0.0, 0.0, 120.0, 8.0, 0.0, 7.0, 40.0);
        let nu = Vector3::new(1.5, -0.2, 0.1);
        let ms = (m + m.transpose()) * 0.5;
        let c = from_mass_matrix_3dof(&m, &nu);
        let c23 = -ms[(1, 1)] * nu.y - ms[(1, 2)] * nu.z;
        #[rustfmt::skip]
        let mss = Matrix3::new(
            0.0, 0.0, c23,
            0.0, 0.0, ms[(0, 0)] * nu.x,
            -c23, -ms[(0, 0)] * nu.x, 0.0,
        );
        assert_relative_eq!(c, mss, epsilon = 1e-12);
    }

    /// `m2c` works in single precision.
    #[test]
    fn m2c_in_f32() {
        let m = Matrix6::<f32>::from_diagonal(&Vector6::new(30.0, 50.0, 50.0, 1.0, 8.0, 8.0));
        let nu = Vector6::<f32>::new(1.5, 0.1, 0.05, 0.02, -0.03, 0.1);
        let c = from_mass_matrix(&m, &nu);
        assert_eq!((c + c.transpose()).amax(), 0.0);
        let f = force(&m, &nu);
        approx::assert_relative_eq!(c * nu, f, epsilon = 1e-5);
        // Heave–surge Munk term in pitch: (m₁₁ − m₃₃) u w.
        approx::assert_relative_eq!(
            f[4],
            (30.0 - 50.0) * 1.5 * 0.05 + (1.0 - 8.0) * 0.02 * 0.1,
            epsilon = 1e-5
        );
        let c3 = from_mass_matrix_3dof(&Matrix3::<f32>::identity(), &Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(c3[(1, 2)], 1.0);
    }
}

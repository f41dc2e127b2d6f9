//! Linear damping `D ν` (Fossen 2021, §6.4.1; seed slides pp. 29, 32, 59–60).

use nalgebra::{Matrix6, SymmetricEigen, Vector3, Vector6};

use super::{LINEAR_NAMES, check_derivative};
use crate::error::{Error, Result, check_finite};
use crate::math::h_matrix;
use crate::real::{Real, cst, to_f64};

/// Iteration budget of the symmetric eigen-solver in [`check_dissipative`] (a 6×6 matrix needs a
/// few dozen sweeps; the budget only guards against a non-converging input).
const EIGEN_MAX_ITERATIONS: usize = 10_000;

/// The smallest eigenvalue of the symmetric part `(D + Dᵀ)/2`, or `None` if the solver did not
/// converge.
pub(crate) fn min_symmetric_eigenvalue<T: Real>(d: &Matrix6<T>) -> Option<T> {
    let s = (d + d.transpose()) * cst::<T>(0.5);
    SymmetricEigen::try_new(s, T::default_epsilon(), EIGEN_MAX_ITERATIONS)
        .map(|e| e.eigenvalues.min())
}

/// Checks that a 6×6 damping matrix dissipates energy: `νᵀ D ν ≥ 0` for every ν, that is
/// `λ_min((D + Dᵀ)/2) ≥ 0` (Fossen 2021, Property 6.3; `D` itself need not be symmetric).
///
/// Round-off is allowed for: the test is `λ_min ≥ −64 ε max|(D + Dᵀ)/2|` with ε the machine
/// epsilon of `T`. Units are those of `D` (N·s/m, N·s, N·m·s/rad).
///
/// # Errors
/// [`Error::NonFinite`] for NaN or ∞, [`Error::NotDissipative`] (naming `name` and giving
/// `λ_min`) otherwise; also `NotDissipative` with a NaN eigenvalue if the eigen-solver fails to
/// converge.
///
/// # Example
/// ```
/// use marine_core::damping::check_dissipative;
/// use nalgebra::Matrix6;
/// let mut d = Matrix6::<f64>::identity();
/// d[(1, 5)] = 1.5; // an unsymmetric coupling Y_r ≠ N_v is fine while the symmetric part stays ⪰ 0
/// assert!(check_dissipative("D", &d).is_ok());
/// assert!(check_dissipative("D", &(-d)).is_err());
/// ```
pub fn check_dissipative<T: Real>(name: &'static str, d: &Matrix6<T>) -> Result<()> {
    check_finite(name, d.iter())?;
    let scale = ((d + d.transpose()) * cst::<T>(0.5)).amax();
    let tol = cst::<T>(64.0) * T::default_epsilon() * scale;
    match min_symmetric_eigenvalue(d) {
        Some(l) if l >= -tol => Ok(()),
        Some(l) => Err(Error::NotDissipative {
            name,
            min_eigenvalue: to_f64(l),
        }),
        None => Err(Error::NotDissipative {
            name,
            min_eigenvalue: f64::NAN,
        }),
    }
}

/// Transforms a damping matrix from a point P to the coordinate origin CO:
///
/// ```text
/// D_CO = H(r)ᵀ D_P H(r),    r = r_P (m), the position of P relative to CO in {b}
/// ```
///
/// `D_P` relates the force and moment at P to the velocity at P, `τ_P = −D_P ν_P`; with
/// `ν_P = H(r) ν` and `τ_CO = H(r)ᵀ τ_P` this gives `τ_CO = −D_CO ν` (seed slides pp. 59–61,
/// where P is the CG and `D_cg = −diag(X_u, …, N_r)`). A congruence transformation, so a
/// dissipative `D_P` gives a dissipative `D_CO`. Units as `D_P`. MSS: the old `Dmtrx(D_CG, r_g)`
/// of the seed slides (p. 62).
///
/// # Example
/// ```
/// use marine_core::damping::damping_about_origin;
/// use nalgebra::{Matrix6, Vector3, Vector6};
/// // Linear drag d = 100 N·s/m in sway at a point 2 m aft of CO: yaw couples with sway.
/// let d_p = Matrix6::from_diagonal(&Vector6::new(0.0, 100.0, 0.0, 0.0, 0.0, 0.0));
/// let d = damping_about_origin(&d_p, &Vector3::new(-2.0, 0.0, 0.0));
/// approx::assert_relative_eq!(d[(1, 5)], -200.0);     // Y from r: v_P = v − 2 r
/// approx::assert_relative_eq!(d[(5, 5)], 400.0);      // N from r: x_P² d
/// ```
pub fn damping_about_origin<T: Real>(d_p: &Matrix6<T>, r: &Vector3<T>) -> Matrix6<T> {
    let h = h_matrix(r);
    h.transpose() * d_p * h
}

/// Transforms a *nonlinear* damping matrix `D_n,P(ν_P)` from a point P (usually the CG) to the
/// coordinate origin CO:
///
/// ```text
/// D_n,CO(ν) = H(r)ᵀ D_n,P(H(r) ν) H(r),    r = r_P (m), P relative to CO in {b}
/// ```
///
/// The velocity-dependent matrix is evaluated at the velocity of P, `ν_P = H(r) ν`, not at `ν`:
/// `τ_P = −D_n,P(ν_P) ν_P` and `τ_CO = H(r)ᵀ τ_P` give `τ_CO = −D_n,CO(ν) ν`. `d_n_p` is any
/// function returning `D_n,P` for a velocity at P (e.g. `|v| QuadraticDamping::matrix`). Units
/// as `D_n,P`. The linear case is [`damping_about_origin`].
///
/// # Example
/// ```
/// use marine_core::damping::{nonlinear_damping_about_origin, QuadraticDamping};
/// use nalgebra::{Vector3, Vector6};
/// // Quadratic sway drag Y_|v|v = −50 at the CG, 2 m aft of CO; the craft yaws at r = 0.5 rad/s.
/// let dn = QuadraticDamping::new(Vector6::new(0.0, -50.0, 0.0, 0.0, 0.0, 0.0))?;
/// let r_g = Vector3::new(-2.0, 0.0, 0.0);
/// let nu = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.5);
/// let d = nonlinear_damping_about_origin(|v| dn.matrix(v), &r_g, &nu);
/// // v_CG = v + (ω × r_g)_y = x_g r = −1 m/s, so the drag at the CG is Y = +50 N (opposing);
/// // about CO it adds the moment N = x_g Y = −100 N·m.
/// let tau = -(d * nu);
/// approx::assert_relative_eq!(tau[1], 50.0, epsilon = 1e-12);
/// approx::assert_relative_eq!(tau[5], -2.0 * 50.0, epsilon = 1e-12);
/// # Ok::<(), marine_core::Error>(())
/// ```
pub fn nonlinear_damping_about_origin<T: Real, F>(
    d_n_p: F,
    r: &Vector3<T>,
    nu: &Vector6<T>,
) -> Matrix6<T>
where
    F: Fn(&Vector6<T>) -> Matrix6<T>,
{
    let h = h_matrix(r);
    h.transpose() * d_n_p(&(h * nu)) * h
}

/// A constant linear damping matrix `D` (6×6, in general not symmetric), validated to dissipate.
///
/// `D ν` is the linear damping term on the left-hand side of `M ν̇ + C ν + D ν + g = τ`, so the
/// hydrodynamic force on the craft is `−D ν`. For a craft with three planes of symmetry at low
/// speed `D = −diag(X_u, Y_v, Z_w, K_p, M_q, N_r)` (seed slides p. 32); for DP of a ship with
/// xz-symmetry `D = −[X_u 0 0; 0 Y_v Y_r; 0 N_v N_r]` in surge, sway and yaw (p. 29).
/// Units: N·s/m (force from linear velocity), N·s (force from angular velocity, moment from
/// linear velocity), N·m·s/rad (moment from angular velocity).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearDamping<T: Real = f64> {
    matrix: Matrix6<T>,
}

impl<T: Real> LinearDamping<T> {
    /// Validates `D`: finite and dissipative (`(D + Dᵀ)/2 ⪰ 0`, see [`check_dissipative`]).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::NotDissipative`] naming `"D"`.
    ///
    /// # Example
    /// ```
    /// use marine_core::damping::LinearDamping;
    /// use nalgebra::{Matrix6, Vector6};
    /// let d = LinearDamping::new(Matrix6::from_diagonal(&Vector6::repeat(10.0))).unwrap();
    /// approx::assert_relative_eq!(d.damping(&Vector6::repeat(1.0)), Vector6::repeat(10.0));
    /// ```
    pub fn new(d: Matrix6<T>) -> Result<Self> {
        check_dissipative("D", &d)?;
        Ok(Self { matrix: d })
    }

    /// Wraps `D` without any check.
    pub fn new_unchecked(d: Matrix6<T>) -> Self {
        Self { matrix: d }
    }

    /// The diagonal matrix `D = −diag(X_u, Y_v, Z_w, K_p, M_q, N_r)` from the six SNAME
    /// derivatives (each ≤ 0; N·s/m in surge/sway/heave, N·m·s/rad in roll/pitch/yaw).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a positive derivative, [`Error::NonFinite`]; both name it
    /// (`"Y_v"`, …).
    ///
    /// # Example
    /// ```
    /// use marine_core::damping::LinearDamping;
    /// use nalgebra::Vector6;
    /// let d = LinearDamping::from_derivatives(&Vector6::new(-1.0, -2.0, -3.0, -4.0, -5.0, -6.0)).unwrap();
    /// assert_eq!(d.matrix()[(3, 3)], 4.0);
    /// assert!(LinearDamping::from_derivatives(&Vector6::new(-1.0, 2.0, -3.0, -4.0, -5.0, -6.0)).is_err());
    /// ```
    pub fn from_derivatives(derivatives: &Vector6<T>) -> Result<Self> {
        for (i, name) in LINEAR_NAMES.iter().enumerate() {
            check_derivative(name, derivatives[i])?;
        }
        Ok(Self {
            matrix: Matrix6::from_diagonal(&(-derivatives)),
        })
    }

    /// The matrix `D`.
    pub fn matrix(&self) -> &Matrix6<T> {
        &self.matrix
    }

    /// The damping term `D ν_r` of the left-hand side (N, N·m) for the relative velocity
    /// `ν_r = [u, v, w, p, q, r]` (m/s, rad/s). The force on the craft is its negative.
    #[inline(always)]
    pub fn damping(&self, nu_r: &Vector6<T>) -> Vector6<T> {
        crate::math::mul6(&self.matrix, nu_r)
    }

    /// The same damping expressed at CO when `self` was given at a point P at `r` (m):
    /// `D_CO = H(r)ᵀ D_P H(r)` (see [`damping_about_origin`]); dissipation is preserved.
    pub fn about_origin(&self, r: &Vector3<T>) -> Self {
        Self {
            matrix: damping_about_origin(&self.matrix, r),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    #[test]
    fn errors_name_the_bad_input() {
        let mut d = Matrix6::<f64>::identity();
        d[(2, 2)] = -1e-3;
        assert!(matches!(
            LinearDamping::new(d),
            Err(Error::NotDissipative { name: "D", min_eigenvalue }) if (min_eigenvalue + 1e-3).abs() < 1e-12
        ));
        d[(2, 2)] = f64::NAN;
        assert_eq!(LinearDamping::new(d), Err(Error::NonFinite { name: "D" }));
        // A large skew-symmetric coupling is still dissipative: xᵀ S x = 0.
        let mut d = Matrix6::<f64>::identity();
        d[(1, 5)] = 50.0;
        d[(5, 1)] = -50.0;
        assert!(LinearDamping::new(d).is_ok());
        // An unsymmetric coupling that makes the symmetric part indefinite is not.
        d[(5, 1)] = 50.0;
        assert!(matches!(
            LinearDamping::new(d),
            Err(Error::NotDissipative { .. })
        ));
        let e = LinearDamping::from_derivatives(&Vector6::new(-1.0, -1.0, -1.0, 0.5, -1.0, -1.0));
        assert!(matches!(e, Err(Error::OutOfRange { name: "K_p", .. })));
    }

    /// The expansion of `H(r_g)ᵀ D_cg H(r_g)` printed on the seed slides p. 60, element by
    /// element (1-based DOFs in the comments), with `D_cg = −diag(X_u, Y_v, Z_w, K_p, M_q, N_r)`.
    #[test]
    fn cg_to_co_matches_slide_expansion() {
        let (xu, yv, zw, kp, mq, nr) = (-10.0, -20.0, -30.0, -4.0, -5.0, -6.0);
        let (xg, yg, zg) = (0.7, -0.3, 0.2);
        let d_cg = LinearDamping::from_derivatives(&Vector6::new(xu, yv, zw, kp, mq, nr)).unwrap();
        let d = d_cg.about_origin(&Vector3::new(xg, yg, zg));
        let m = d.matrix();
        let expect = [
            ((3, 1), zg * yv),                           // D₄₂ = z_g Y_v
            ((3, 2), -yg * zw),                          // D₄₃ = −y_g Z_w
            ((4, 0), -zg * xu),                          // D₅₁ = −z_g X_u
            ((4, 2), xg * zw),                           // D₅₃ = x_g Z_w
            ((5, 0), yg * xu),                           // D₆₁ = y_g X_u
            ((5, 1), -xg * yv),                          // D₆₂ = −x_g Y_v
            ((3, 3), -zg * zg * yv - yg * yg * zw - kp), // D₄₄
            ((3, 4), xg * yg * zw),                      // D₄₅
            ((3, 5), xg * zg * yv),                      // D₄₆
            ((4, 4), -zg * zg * xu - xg * xg * zw - mq), // D₅₅
            ((4, 5), yg * zg * xu),                      // D₅₆
            ((5, 5), -yg * yg * xu - xg * xg * yv - nr), // D₆₆
        ];
        for ((i, j), v) in expect {
            assert_relative_eq!(m[(i, j)], v, epsilon = 1e-12);
        }
        assert_relative_eq!(*m, m.transpose(), epsilon = 1e-12); // a diagonal D_cg stays symmetric
    }

    #[test]
    fn works_in_f32() {
        let d = LinearDamping::<f32>::from_derivatives(&Vector6::repeat(-2.0)).unwrap();
        let t = d.about_origin(&Vector3::new(1.0, 0.0, 0.5));
        check_dissipative("D", t.matrix()).unwrap();
    }

    proptest! {
        /// A point drag `f = −diag(d) v_P` at P (position r), with `v_P = v + ω × r`, gives at CO
        /// the force f and the moment r × f. That must equal `−D_CO ν` with `D_CO = H(r)ᵀ D_P H(r)`.
        #[test]
        fn transformation_to_co_matches_point_drag(
            dd in prop::array::uniform3(0.0..500.0f64),
            r in prop::array::uniform3(-10.0..10.0f64),
            nu in prop::array::uniform6(-3.0..3.0f64),
        ) {
            let (r, nu) = (Vector3::from(r), Vector6::from(nu));
            let dd = Vector3::from(dd);
            let mut d_p = Matrix6::zeros();
            d_p.fixed_view_mut::<3, 3>(0, 0).copy_from(&nalgebra::Matrix3::from_diagonal(&dd));
            let v_p = nu.fixed_rows::<3>(0) + nu.fixed_rows::<3>(3).cross(&r);
            let f = -dd.component_mul(&v_p);
            let m = r.cross(&f);
            let tau = Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z);
            let d_co = LinearDamping::new(d_p).unwrap().about_origin(&r);
            assert_relative_eq!(-d_co.damping(&nu), tau, epsilon = 1e-9, max_relative = 1e-12);
            // ...and it still dissipates (power −νᵀτ ≥ 0).
            prop_assert!(check_dissipative("D", d_co.matrix()).is_ok());
            prop_assert!(nu.dot(&d_co.damping(&nu)) >= -1e-9);
        }

        /// `Hᵀ D_n(H ν) H` against the point-force route: quadratic drag `f = −c ∘ |v_P| ∘ v_P`
        /// at P (velocity `v_P = v + ω × r`), moved to CO as `[f; r × f]`; and evaluated at `ν`
        /// instead of `H ν` it is wrong whenever ω ≠ 0.
        #[test]
        fn nonlinear_transform_is_the_point_force_at_p(
            c in prop::array::uniform3(1.0..500.0f64),
            r in prop::array::uniform3(-10.0..10.0f64),
            nu in prop::array::uniform6(-3.0..3.0f64),
        ) {
            let (r, nu, c) = (Vector3::from(r), Vector6::from(nu), Vector3::from(c));
            let dn = crate::damping::QuadraticDamping::new(Vector6::new(-c.x, -c.y, -c.z, 0.0, 0.0, 0.0)).unwrap();
            let d = nonlinear_damping_about_origin(|v| dn.matrix(v), &r, &nu);
            let v_p = nu.fixed_rows::<3>(0) + nu.fixed_rows::<3>(3).cross(&r);
            let f = -c.component_mul(&v_p.abs()).component_mul(&v_p);
            let m = r.cross(&f);
            let tau = Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z);
            let scale = 1.0 + tau.amax();
            prop_assert!((-(d * nu) - tau).amax() <= 1e-10 * scale);
            prop_assert!(nu.dot(&(d * nu)) >= -1e-9 * scale);
        }

        #[test]
        fn diagonal_from_derivatives_dissipates(
            x in prop::array::uniform6(-1e4..0.0f64),
            nu in prop::array::uniform6(-5.0..5.0f64),
        ) {
            let d = LinearDamping::from_derivatives(&Vector6::from(x)).unwrap();
            let nu = Vector6::from(nu);
            prop_assert!(nu.dot(&d.damping(&nu)) >= 0.0);
        }
    }
}

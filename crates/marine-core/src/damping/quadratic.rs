//! Quadratic (nonlinear) damping `D_n(ν) ν`: the diagonal form and the 6-DOF MIMO form
//! (Fossen 2021, §6.4; seed slides pp. 28, 30, 32; Antonelli §2.4.2).

use nalgebra::{Matrix6, Vector6};

use super::linear::min_symmetric_eigenvalue;
use super::{QUADRATIC_NAMES, check_derivative};
use crate::error::{Error, Result, check_finite};
use crate::real::{Real, cst, to_f64};

/// Diagonal quadratic damping (a Morison-like drag in each DOF, seed slides pp. 30 and 32):
///
/// ```text
/// D_n(ν) = −diag( X_|u|u |u|, Y_|v|v |v|, Z_|w|w |w|, K_|p|p |p|, M_|q|q |q|, N_|r|r |r| )
/// ```
///
/// The six SNAME derivatives `X_|u|u = ∂X/∂(|u|u)`, … are stored with their SNAME sign,
/// **negative** (≤ 0) for a dissipative term; the leading minus makes `D_n(ν)` positive
/// semi-definite, so `νᵀ D_n(ν) ν = −Σ X_|ν_i|ν_i |ν_i| ν_i² ≥ 0`. Units: N·s²/m² (surge, sway,
/// heave), N·m·s²/rad² (roll, pitch, yaw).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadraticDamping<T: Real = f64> {
    derivatives: Vector6<T>,
}

impl<T: Real> QuadraticDamping<T> {
    /// Validates `[X_|u|u, Y_|v|v, Z_|w|w, K_|p|p, M_|q|q, N_|r|r]`: finite and each ≤ 0.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a positive derivative (a drag that would push the craft),
    /// [`Error::NonFinite`]; both name the derivative (`"N_|r|r"`, …).
    ///
    /// # Example
    /// ```
    /// use marine_core::damping::QuadraticDamping;
    /// use nalgebra::Vector6;
    /// let dn = QuadraticDamping::new(Vector6::new(-50.0, -200.0, -200.0, -5.0, -80.0, -80.0)).unwrap();
    /// let nu = Vector6::new(-2.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    /// // D_n(ν) ν = −X_|u|u |u| u = −(−50)(2)(−2) = −200 N: it opposes the (astern) motion.
    /// approx::assert_relative_eq!(dn.damping(&nu)[0], -200.0);
    /// assert!(QuadraticDamping::new(Vector6::new(50.0, 0.0, 0.0, 0.0, 0.0, 0.0)).is_err());
    /// ```
    pub fn new(derivatives: Vector6<T>) -> Result<Self> {
        for (i, name) in QUADRATIC_NAMES.iter().enumerate() {
            check_derivative(name, derivatives[i])?;
        }
        Ok(Self { derivatives })
    }

    /// Wraps the derivatives without any check.
    pub fn new_unchecked(derivatives: Vector6<T>) -> Self {
        Self { derivatives }
    }

    /// The SNAME derivatives `[X_|u|u, …, N_|r|r]` (≤ 0).
    pub fn derivatives(&self) -> &Vector6<T> {
        &self.derivatives
    }

    /// The matrix `D_n(ν_r) = −diag(X_|u|u |u|, …, N_|r|r |r|)` at the relative velocity
    /// `ν_r` (m/s, rad/s); N·s/m and N·m·s/rad like a linear damping matrix.
    pub fn matrix(&self, nu_r: &Vector6<T>) -> Matrix6<T> {
        Matrix6::from_diagonal(&self.coefficients(nu_r))
    }

    /// The damping term `D_n(ν_r) ν_r` (N, N·m), whose i-th element is `−X_i |ν_i| ν_i`.
    #[inline(always)]
    pub fn damping(&self, nu_r: &Vector6<T>) -> Vector6<T> {
        self.coefficients(nu_r).component_mul(nu_r)
    }

    #[inline]
    fn coefficients(&self, nu_r: &Vector6<T>) -> Vector6<T> {
        -self.derivatives.component_mul(&nu_r.abs())
    }
}

/// The 6-DOF MIMO quadratic damping, "6 DOF quadratic drag" of the seed slides p. 28 (Fossen
/// 2021, §6.4): each row of `D_n(ν) ν` is a quadratic form in `|ν|` and `ν`,
///
/// ```text
///            ⎡ |ν|ᵀ D_n1 ν ⎤
/// D_n(ν) ν = ⎢     ⋮       ⎥ ,    D_n(ν) = [ |ν|ᵀ D_n1 ; … ; |ν|ᵀ D_n6 ]   (row k = |ν|ᵀ D_nk)
///            ⎣ |ν|ᵀ D_n6 ν ⎦
/// ```
///
/// so `(D_nk)_ij` multiplies `|ν_i| ν_j` in DOF k: in SNAME terms `(D_nk)_ij = −∂τ_k/∂(|ν_i| ν_j)`,
/// e.g. `(D_n2)_{6,2} = −Y_|r|v` and `(D_n6)_{2,6} = −N_|v|r` (1-based DOF indices). The same
/// model written by velocity instead of by force row is
///
/// ```text
/// D_n(ν) = Σ_i |ν_i| A_i,    (A_i)_kj = (D_nk)_ij = −∂τ_k/∂(|ν_i| ν_j)
/// ```
///
/// which is the form `D_n(ν) = −Σ_i |ν_i| D_ni` with SNAME-signed `D_ni = −A_i`. The diagonal
/// model [`QuadraticDamping`] is the special case `D_nk = −X_k e_k e_kᵀ`.
///
/// **Dissipation.** `νᵀ D_n(ν) ν = Σ_i |ν_i| νᵀ A_i ν`, which is ≥ 0 for every ν when each
/// `A_i` has a positive semi-definite symmetric part. [`MimoQuadraticDamping::new`] checks this
/// sufficient condition (it is not necessary: a model can fail it and still dissipate at the
/// velocities that occur; use [`MimoQuadraticDamping::new_unchecked`] then). Units of `D_nk`:
/// N·s²/m², N·s²/rad, N·m·s²/rad² as the products `|ν_i| ν_j` require.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MimoQuadraticDamping<T: Real = f64> {
    /// `d_n[k]` is `D_n(k+1)`, the matrix of force row k.
    d_n: [Matrix6<T>; 6],
}

impl<T: Real> MimoQuadraticDamping<T> {
    /// Validates the six matrices `[D_n1, …, D_n6]` (by force row): finite, and every
    /// `A_i = ∂D_n/∂|ν_i|` (built from them) with `(A_i + A_iᵀ)/2 ⪰ 0`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming `"D_n"`; [`Error::NotDissipative`] naming `"D_n"` with the
    /// smallest eigenvalue found over all `A_i`.
    ///
    /// # Example
    /// ```
    /// use marine_core::damping::MimoQuadraticDamping;
    /// use nalgebra::{Matrix6, Vector6};
    /// // Sway force Y = Y_|v|v |v| v + Y_|v|r |v| r with Y_|v|v = −300, Y_|v|r = −40.
    /// let mut d_n = [Matrix6::zeros(); 6];
    /// d_n[1][(1, 1)] = 300.0; // −Y_|v|v: multiplies |v| v in row 2
    /// d_n[1][(1, 5)] = 40.0;  // −Y_|v|r: multiplies |v| r in row 2
    /// d_n[5][(1, 5)] = 100.0; // −N_|v|r: multiplies |v| r in row 6
    /// let dn = MimoQuadraticDamping::new(d_n).unwrap();
    /// let nu = Vector6::new(0.0, -1.0, 0.0, 0.0, 0.0, 0.5);
    /// approx::assert_relative_eq!(dn.damping(&nu)[1], 300.0 * 1.0 * -1.0 + 40.0 * 1.0 * 0.5);
    /// ```
    pub fn new(d_n: [Matrix6<T>; 6]) -> Result<Self> {
        let s = Self { d_n };
        s.check()?;
        Ok(s)
    }

    /// Wraps the six matrices `[D_n1, …, D_n6]` without any check.
    pub fn new_unchecked(d_n: [Matrix6<T>; 6]) -> Self {
        Self { d_n }
    }

    /// The same model from the six velocity matrices `[A_1, …, A_6]` of
    /// `D_n(ν) = Σ_i |ν_i| A_i` (validated as in [`new`](Self::new)).
    ///
    /// # Errors
    /// As [`new`](Self::new).
    pub fn from_velocity_matrices(a: [Matrix6<T>; 6]) -> Result<Self> {
        Self::new(transpose_blocks(&a))
    }

    /// The diagonal model as a MIMO model: `D_nk = −X_k e_k e_kᵀ`.
    pub fn from_diagonal(q: &QuadraticDamping<T>) -> Self {
        let mut d_n = [Matrix6::zeros(); 6];
        for (k, m) in d_n.iter_mut().enumerate() {
            m[(k, k)] = -q.derivatives()[k];
        }
        Self { d_n }
    }

    /// The six matrices `[D_n1, …, D_n6]`, by force row.
    pub fn force_matrices(&self) -> &[Matrix6<T>; 6] {
        &self.d_n
    }

    /// The six matrices `[A_1, …, A_6]`, `A_i = ∂D_n(ν)/∂|ν_i|`, so that `D_n(ν) = Σ |ν_i| A_i`.
    pub fn velocity_matrices(&self) -> [Matrix6<T>; 6] {
        transpose_blocks(&self.d_n)
    }

    /// The matrix `D_n(ν_r)` (row k is `|ν_r|ᵀ D_nk`) at the relative velocity `ν_r`
    /// (m/s, rad/s).
    pub fn matrix(&self, nu_r: &Vector6<T>) -> Matrix6<T> {
        let a = nu_r.abs().transpose();
        let mut m = Matrix6::zeros();
        for (k, d) in self.d_n.iter().enumerate() {
            m.set_row(k, &(a * d));
        }
        m
    }

    /// The damping term `D_n(ν_r) ν_r` (N, N·m): element k is `|ν_r|ᵀ D_nk ν_r`.
    pub fn damping(&self, nu_r: &Vector6<T>) -> Vector6<T> {
        let a = nu_r.abs();
        Vector6::from_fn(|k, _| a.dot(&(self.d_n[k] * nu_r)))
    }

    fn check(&self) -> Result<()> {
        for m in &self.d_n {
            check_finite("D_n", m.iter())?;
        }
        let mut worst = T::zero();
        let mut scale = T::zero();
        for a in self.velocity_matrices().iter() {
            let l = min_symmetric_eigenvalue(a).ok_or(Error::NotDissipative {
                name: "D_n",
                min_eigenvalue: f64::NAN,
            })?;
            worst = worst.min(l);
            scale = scale.max(((a + a.transpose()) * cst::<T>(0.5)).amax());
        }
        if worst < -cst::<T>(64.0) * T::default_epsilon() * scale {
            Err(Error::NotDissipative {
                name: "D_n",
                min_eigenvalue: to_f64(worst),
            })
        } else {
            Ok(())
        }
    }
}

/// `(out_i)_kj = (in_k)_ij`: switches between the by-row and the by-velocity matrices.
fn transpose_blocks<T: Real>(m: &[Matrix6<T>; 6]) -> [Matrix6<T>; 6] {
    core::array::from_fn(|i| Matrix6::from_fn(|k, j| m[k][(i, j)]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    fn vec6() -> impl Strategy<Value = Vector6<f64>> {
        prop::array::uniform6(-5.0..5.0f64).prop_map(Vector6::from)
    }

    /// A random matrix with a positive semi-definite symmetric part: `L Lᵀ + K` with K skew.
    fn dissipative_matrix() -> impl Strategy<Value = Matrix6<f64>> {
        (
            prop::array::uniform32(-3.0..3.0f64),
            prop::array::uniform32(-3.0..3.0f64),
        )
            .prop_map(|(l, k)| {
                let l = Matrix6::from_fn(|i, j| if j <= i { l[(i * 5 + j) % 32] } else { 0.0 });
                let k = Matrix6::from_fn(|i, j| k[(i * 7 + j) % 32]);
                l * l.transpose() + (k - k.transpose())
            })
    }

    proptest! {
        #[test]
        fn diagonal_dissipates(x in prop::array::uniform6(-1e3..0.0f64), nu in vec6()) {
            let dn = QuadraticDamping::new(Vector6::from(x)).unwrap();
            prop_assert!(nu.dot(&dn.damping(&nu)) >= 0.0);
            assert_relative_eq!(dn.matrix(&nu) * nu, dn.damping(&nu), epsilon = 1e-9);
            // Each DOF opposes its own velocity: sign(D_n ν)_i = sign(ν_i).
            for i in 0..6 {
                prop_assert!(dn.damping(&nu)[i] * nu[i] >= 0.0);
            }
        }

        #[test]
        fn mimo_dissipates_and_rows_are_quadratic_forms(
            a in prop::array::uniform6(dissipative_matrix()),
            nu in vec6(),
        ) {
            let dn = MimoQuadraticDamping::from_velocity_matrices(a).unwrap();
            prop_assert!(nu.dot(&dn.damping(&nu)) >= -1e-9);
            // D_n(ν) = Σ |ν_i| A_i and D_n(ν)ν = [|ν|ᵀ D_nk ν].
            let sum = (0..6).fold(Matrix6::zeros(), |s, i| s + a[i] * nu[i].abs());
            assert_relative_eq!(dn.matrix(&nu), sum, epsilon = 1e-9);
            assert_relative_eq!(dn.matrix(&nu) * nu, dn.damping(&nu), epsilon = 1e-9);
            let rows = Vector6::from_fn(|k, _| (nu.abs().transpose() * dn.force_matrices()[k] * nu)[0]);
            assert_relative_eq!(rows, dn.damping(&nu), epsilon = 1e-9);
            // Round trip between the two parametrizations.
            prop_assert_eq!(dn.velocity_matrices(), a);
        }

        #[test]
        fn mimo_generalizes_diagonal(x in prop::array::uniform6(-1e3..0.0f64), nu in vec6()) {
            let q = QuadraticDamping::new(Vector6::from(x)).unwrap();
            let m = MimoQuadraticDamping::from_diagonal(&q);
            prop_assert!(MimoQuadraticDamping::new(*m.force_matrices()).is_ok());
            assert_relative_eq!(m.matrix(&nu), q.matrix(&nu), epsilon = 1e-12);
        }
    }

    #[test]
    fn non_dissipative_mimo_is_rejected() {
        let mut d_n = [Matrix6::<f64>::zeros(); 6];
        d_n[1][(1, 1)] = 1.0;
        d_n[5][(1, 5)] = -1.0; // N_|v|r > 0: |v| r pushes yaw
        assert!(matches!(
            MimoQuadraticDamping::new(d_n),
            Err(Error::NotDissipative { name: "D_n", .. })
        ));
        d_n[5][(1, 5)] = f64::NAN;
        assert_eq!(
            MimoQuadraticDamping::new(d_n),
            Err(Error::NonFinite { name: "D_n" })
        );
        assert!(matches!(
            QuadraticDamping::new(Vector6::new(0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0)),
            Err(Error::NonFinite { name: "Z_|w|w" })
        ));
    }

    #[test]
    fn works_in_f32() {
        let q = QuadraticDamping::<f32>::new(Vector6::repeat(-2.0)).unwrap();
        let nu = Vector6::new(1.0f32, -2.0, 0.5, 0.0, 0.1, -0.3);
        let m = MimoQuadraticDamping::from_diagonal(&q);
        assert_relative_eq!(m.damping(&nu), q.damping(&nu), epsilon = 1e-6);
    }
}

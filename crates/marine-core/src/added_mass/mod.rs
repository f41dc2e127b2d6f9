//! Hydrodynamic added mass: the 6×6 added-mass matrix `M_A` and its Coriolis–centripetal matrix
//! `C_A(ν_r)` (Fossen 2021, Ch. 6; seed slides pp. 17–25, 55–58; ch6 §6.2–6.3; Antonelli §2.4.1).
//!
//! A body accelerating through water must accelerate the water around it. In potential flow the
//! fluid's kinetic energy is `T_A = ½ νᵀ M_A ν` (Lamb 1932) with
//!
//! ```text
//!              ⎡ X_u̇  X_v̇  X_ẇ  X_ṗ  X_q̇  X_ṙ ⎤
//!              ⎢ Y_u̇  Y_v̇  Y_ẇ  Y_ṗ  Y_q̇  Y_ṙ ⎥
//! M_A = −      ⎢ Z_u̇  Z_v̇  Z_ẇ  Z_ṗ  Z_q̇  Z_ṙ ⎥     (SNAME 1950: X_u̇ = ∂X/∂u̇, usually < 0)
//!              ⎢ K_u̇  K_v̇  K_ẇ  K_ṗ  K_q̇  K_ṙ ⎥
//!              ⎢ M_u̇  M_v̇  M_ẇ  M_ṗ  M_q̇  M_ṙ ⎥
//!              ⎣ N_u̇  N_v̇  N_ẇ  N_ṗ  N_q̇  N_ṙ ⎦
//! ```
//!
//! and Kirchhoff's equations give the added-mass forces `τ_A = −M_A ν̇_r − C_A(ν_r) ν_r`, which
//! stay on the left-hand side of the equations of motion,
//! `[M_RB + M_A] ν̇ + … + C_A(ν_r) ν_r + … = τ`.
//!
//! * [`AddedMass`]: a validated `M_A` (positive semidefinite; asymmetric data accepted within a
//!   tolerance), its `C_A(ν_r)` by the Sagatun–Fossen theorem, moved between points with `H(r)`.
//! * [`CoriolisOption::WithoutMunkMoment`] / [`coriolis_without_munk`]: the `C_A` that MSS's
//!   REMUS 100 model uses, without the destabilising Munk moments.
//! * [`kirchhoff_component_form`]: the six scalar equations of Imlay (1961) (seed slides p. 20),
//!   the test oracle.
//! * [`sphere`], [`cylinder`]: closed-form added mass of simple bodies.

mod kirchhoff;
#[cfg(test)]
mod tests;

pub use kirchhoff::kirchhoff_component_form;

use nalgebra::{Matrix6, SymmetricEigen, Vector3, Vector6};

use crate::error::{Error, Result, check_finite};
use crate::real::{Real, cst, to_f64};
use crate::rigid_body::{system_matrix_to_co, system_matrix_to_point};

/// The default relative tolerance on the asymmetry of `M_A` accepted by [`AddedMass::new`]:
/// `max |M_A − M_Aᵀ| ≤ 10⁻⁶ · max |M_A|` (or 64 machine epsilons of `T` if that is larger).
pub const DEFAULT_ASYMMETRY_TOLERANCE: f64 = 1e-6;

/// The hydrodynamic added-mass matrix `M_A` (kg, kg·m, kg·m² blocks) about CO, with its symmetric
/// part computed once.
///
/// In an ideal fluid at zero speed and zero frequency `M_A = M_Aᵀ ≥ 0` (seed slides p. 23;
/// Antonelli eq. 2.40; "≥" because e.g. a sphere has no rotational added inertia). Matrices from
/// experiments or from strip theory at forward speed are often somewhat asymmetric
/// (`M_A(U) ≠ M_A(U)ᵀ`, Salvesen et al. 1970, seed slides pp. 23–24). `AddedMass` keeps the
/// matrix as given for the acceleration term `M_A ν̇_r`, and uses its symmetric part
/// `(M_A + M_Aᵀ)/2` wherever energy enters: for `C_A(ν_r)` (as MSS `m2c` does), for the kinetic
/// energy, and for the positive-semidefiniteness check. How much asymmetry is accepted is
/// explicit: [`AddedMass::new`] uses [`DEFAULT_ASYMMETRY_TOLERANCE`],
/// [`AddedMass::with_asymmetry_tolerance`] takes the caller's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AddedMass<T: Real = f64> {
    m_a: Matrix6<T>,
    sym: Matrix6<T>,
}

/// Which added-mass Coriolis–centripetal matrix to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum CoriolisOption {
    /// `C_A(ν_r)` of the Sagatun–Fossen theorem, complete (the potential-flow result).
    #[default]
    Full,
    /// `C_A(ν_r)` with the linear-velocity terms of the pitch and yaw rows removed, as in MSS
    /// `remus100.m`; see [`coriolis_without_munk`].
    WithoutMunkMoment,
}

/// Removes the Munk moments from an added-mass Coriolis–centripetal matrix `C_A` (6×6), the way
/// MSS's REMUS 100 model does after `imlay61`: the elements of the pitch and yaw rows (M, N) in
/// the columns of the linear velocities (u, v, w), and, to keep `C_A` skew-symmetric, their
/// transposed partners in the columns of q and r of the force rows,
///
/// ```text
/// C_A,ij = C_A,ji = 0   for i ∈ {M, N} (rows 5, 6) and j ∈ {X, Y, Z} (columns 1, 2, 3)
/// ```
///
/// For a diagonal `M_A = diag(A₁₁, …, A₆₆)` these are exactly the elements MSS zeroes,
/// `CA(5,1), CA(5,3), CA(6,1), CA(6,2)` and their transposes (the others of the set are zero
/// anyway). In `C_A(ν_r) ν_r`, on the left-hand side of the equations of motion, the removed
/// pitch and yaw terms are `(A₁₁ − A₃₃) u w = (Z_ẇ − X_u̇) u w` and
/// `(A₂₂ − A₁₁) u v = (X_u̇ − Y_v̇) u v`; the fluid exerts their negatives on the body, the Munk
/// moments of potential flow,
///
/// ```text
/// M_Munk = −(Z_ẇ − X_u̇) u w = (A₃₃ − A₁₁) u w
/// N_Munk = −(X_u̇ − Y_v̇) u v = (A₁₁ − A₂₂) u v
/// ```
///
/// which for a slender body (`A₃₃, A₂₂ ≫ A₁₁`) turn the nose further away from the flow: an
/// angle of attack `α = atan(w/u) > 0` gives a nose-up moment and a drift angle
/// `β = atan(v/u) > 0` a nose-to-port moment, both increasing the angle. This is the open-loop
/// instability of an unfinned streamlined hull. In a real fluid viscous cross-flow and the
/// fins' lift counteract it; a model without quadratic rotational damping or fin forces can
/// therefore blow up with the full `C_A` (MSS comment: "CA-terms in roll, pitch and yaw can
/// destabilize the model if quadratic rotational damping is missing"). The force-row terms
/// removed with them are, for a diagonal `M_A`, `A₃₃ w q − A₂₂ v r` in surge, `A₁₁ u r` in sway
/// and `−A₁₁ u q` in heave. Roll-row terms and the purely rotational block are kept. The result
/// is still skew-symmetric, so it still does no work; it is a modelling choice, not
/// potential-flow theory.
///
/// # Example
/// ```
/// use marine_core::added_mass::{coriolis_without_munk, AddedMass};
/// use nalgebra::Vector6;
/// // Slender body: A₁₁ = 2, A₂₂ = A₃₃ = 30 (kg), A₅₅ = A₆₆ = 5 (kg m²).
/// let ma = AddedMass::from_diagonal_derivatives(Vector6::new(-2.0, -30.0, -30.0, 0.0, -5.0, -5.0)).unwrap();
/// let nu = Vector6::new(2.0, 0.1, 0.2, 0.0, 0.0, 0.0);
/// let full = ma.coriolis(&nu) * nu;
/// approx::assert_relative_eq!(full[4], (2.0 - 30.0) * 2.0 * 0.2); // (A₁₁ − A₃₃) u w
/// let c = coriolis_without_munk(&ma.coriolis(&nu));
/// approx::assert_relative_eq!((c * nu)[4], 0.0);
/// approx::assert_abs_diff_eq!(c + c.transpose(), nalgebra::Matrix6::zeros());
/// ```
pub fn coriolis_without_munk<T: Real>(c_a: &Matrix6<T>) -> Matrix6<T> {
    let mut c = *c_a;
    for i in 4..6 {
        for j in 0..3 {
            c[(i, j)] = T::zero();
            c[(j, i)] = T::zero();
        }
    }
    c
}

/// The force `C_A'(ν) ν` (N, N·m) of [`coriolis_without_munk`]`(C_A(ν))` without forming a
/// matrix: with the momenta `[a; b] = M_s ν` of `M_s = (M_A + M_Aᵀ)/2` (as in
/// [`crate::coriolis::from_mass_matrix`]), the full `C_A(ν) ν = [ω × a; ω × b + v × a]` keeps
/// of the linear–angular coupling only the roll column and the roll row:
///
/// ```text
/// C_A'(ν) ν = [0,  −p a_z,  p a_y,  (v × a)_x + (ω × b)_x,  (ω × b)_y,  (ω × b)_z]
/// ```
///
/// equal to `coriolis_without_munk(&coriolis::from_mass_matrix(m_a, nu)) * nu` to rounding
/// (tested), at a fraction of the cost (the REMUS 100 and torpedo models use it).
#[inline]
pub fn coriolis_force_without_munk<T: Real>(m_a: &Matrix6<T>, nu: &Vector6<T>) -> Vector6<T> {
    let m = (m_a * nu + m_a.tr_mul(nu)) * cst::<T>(0.5);
    let (a, b) = (
        Vector3::new(m[0], m[1], m[2]),
        Vector3::new(m[3], m[4], m[5]),
    );
    let w = Vector3::new(nu[3], nu[4], nu[5]);
    let wb = w.cross(&b);
    let p = nu[3];
    Vector6::new(
        T::zero(),
        -p * a.z,
        p * a.y,
        (nu[1] * a.z - nu[2] * a.y) + wb.x,
        wb.y,
        wb.z,
    )
}

fn positive<T: Real>(name: &'static str, v: T) -> Result<()> {
    if !v.is_finite() {
        Err(Error::NonFinite { name })
    } else if v <= T::zero() {
        Err(Error::OutOfRange {
            name,
            value: to_f64(v),
            expected: "> 0",
        })
    } else {
        Ok(())
    }
}

impl<T: Real> AddedMass<T> {
    /// A validated added-mass matrix `M_A` (kg, kg·m, kg·m²), accepting an asymmetry up to
    /// [`DEFAULT_ASYMMETRY_TOLERANCE`] relative to `max |M_A|`.
    ///
    /// # Errors
    /// As [`AddedMass::with_asymmetry_tolerance`].
    ///
    /// # Example
    /// ```
    /// use marine_core::added_mass::AddedMass;
    /// use nalgebra::{Matrix6, Vector6};
    /// let ma = AddedMass::new(Matrix6::from_diagonal(&Vector6::new(5.0, 40.0, 40.0, 0.0, 8.0, 8.0))).unwrap();
    /// approx::assert_relative_eq!(ma.derivatives()[(1, 1)], -40.0); // Y_v̇
    /// assert!(AddedMass::new(Matrix6::from_diagonal(&Vector6::new(-5.0, 1.0, 1.0, 1.0, 1.0, 1.0))).is_err());
    /// ```
    pub fn new(m_a: Matrix6<T>) -> Result<Self> {
        Self::validate(m_a, cst(DEFAULT_ASYMMETRY_TOLERANCE), "m_a")
    }

    /// A validated added-mass matrix that may be asymmetric by up to `tolerance` relative to its
    /// largest element: `max |M_A − M_Aᵀ| ≤ max(tolerance, 64 ε) · max |M_A|` (e.g. `0.2` for
    /// strip-theory coefficients at speed). Its symmetric part must be positive semidefinite:
    /// smallest eigenvalue `≥ −384 ε max |M_A|` (the allowance for round-off in the
    /// eigen-decomposition).
    ///
    /// # Errors
    /// * `m_a`: [`Error::NonFinite`], [`Error::NotSymmetric`] beyond the tolerance,
    ///   [`Error::NotPositiveSemidefinite`] (with the smallest eigenvalue of the symmetric part),
    ///   [`Error::Infeasible`] if the eigen-decomposition does not converge;
    /// * `tolerance`: [`Error::OutOfRange`] unless finite and `≥ 0`.
    ///
    /// # Example
    /// ```
    /// use marine_core::added_mass::AddedMass;
    /// use nalgebra::{Matrix6, Vector6};
    /// let mut m = Matrix6::from_diagonal(&Vector6::new(5.0, 40.0, 40.0, 1.0, 8.0, 8.0));
    /// m[(1, 5)] = 2.0;
    /// m[(5, 1)] = 2.4; // Y_ṙ ≠ N_v̇ at speed
    /// assert!(AddedMass::new(m).is_err());
    /// let ma = AddedMass::with_asymmetry_tolerance(m, 0.05).unwrap();
    /// approx::assert_relative_eq!(ma.symmetric_part()[(1, 5)], 2.2);
    /// assert_eq!(ma.mass_matrix()[(5, 1)], 2.4); // kept as given for M_A ν̇
    /// ```
    pub fn with_asymmetry_tolerance(m_a: Matrix6<T>, tolerance: T) -> Result<Self> {
        if !tolerance.is_finite() || tolerance < T::zero() {
            return Err(Error::OutOfRange {
                name: "tolerance",
                value: to_f64(tolerance),
                expected: "finite and >= 0",
            });
        }
        Self::validate(m_a, tolerance, "m_a")
    }

    fn validate(m_a: Matrix6<T>, tolerance: T, name: &'static str) -> Result<Self> {
        check_finite(name, m_a.iter())?;
        let eps = T::default_epsilon();
        let scale = m_a.amax();
        let rel = tolerance.max(cst::<T>(64.0) * eps);
        let asym = (m_a - m_a.transpose()).amax();
        if asym > rel * scale {
            return Err(Error::NotSymmetric {
                name,
                asymmetry: to_f64(asym),
                tolerance: to_f64(rel * scale),
            });
        }
        let sym = (m_a + m_a.transpose()) * cst::<T>(0.5);
        let eig = SymmetricEigen::try_new(sym, eps, 1000).ok_or(Error::Infeasible {
            name,
            reason: "the symmetric eigen-decomposition did not converge",
        })?;
        let min = eig.eigenvalues.min();
        if min < -(cst::<T>(384.0) * eps * scale) {
            return Err(Error::NotPositiveSemidefinite {
                name,
                min_eigenvalue: to_f64(min),
            });
        }
        Ok(Self { m_a, sym })
    }

    /// An added-mass matrix **without any check**: the caller guarantees finite values and a
    /// positive semidefinite symmetric part (otherwise the total mass matrix may be singular or
    /// indefinite; nothing panics).
    pub fn new_unchecked(m_a: Matrix6<T>) -> Self {
        Self {
            m_a,
            sym: (m_a + m_a.transpose()) * cst::<T>(0.5),
        }
    }

    /// No added mass (`M_A = 0`), e.g. for a body in air.
    pub fn zero() -> Self {
        Self::new_unchecked(Matrix6::zeros())
    }

    /// `M_A` from the 36 SNAME added-mass derivatives (seed slides p. 19):
    /// `M_A = −[X_u̇ X_v̇ … X_ṙ; Y_u̇ …; …; N_u̇ … N_ṙ]`, the matrix `derivatives` holding
    /// `∂(X, Y, Z, K, M, N)/∂(u̇, v̇, ẇ, ṗ, q̇, ṙ)` row by row (force row, acceleration column),
    /// in kg, kg·m, kg·m² and with their SNAME signs (usually negative on the diagonal).
    ///
    /// # Errors
    /// As [`AddedMass::new`], named `"derivatives"`.
    ///
    /// # Example
    /// ```
    /// use marine_core::added_mass::AddedMass;
    /// use nalgebra::{Matrix6, Vector6};
    /// let mut d = Matrix6::from_diagonal(&Vector6::new(-5.0, -40.0, -40.0, -1.0, -8.0, -8.0));
    /// d[(1, 5)] = -2.0; // Y_ṙ
    /// d[(5, 1)] = -2.0; // N_v̇
    /// let ma = AddedMass::from_derivatives(d).unwrap();
    /// approx::assert_relative_eq!(ma.mass_matrix()[(5, 1)], 2.0);
    /// ```
    pub fn from_derivatives(derivatives: Matrix6<T>) -> Result<Self> {
        Self::validate(
            -derivatives,
            cst(DEFAULT_ASYMMETRY_TOLERANCE),
            "derivatives",
        )
    }

    /// The diagonal `M_A = −diag(X_u̇, Y_v̇, Z_ẇ, K_ṗ, M_q̇, N_ṙ)` (kg, kg·m²) of a body with three
    /// planes of symmetry at low speed (seed slides p. 25; Antonelli §2.4.1).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::NotPositiveSemidefinite`] (a positive derivative), named
    /// `"derivatives"`.
    ///
    /// # Example
    /// ```
    /// use marine_core::added_mass::AddedMass;
    /// use nalgebra::Vector6;
    /// let ma = AddedMass::from_diagonal_derivatives(Vector6::new(-5.0, -40.0, -40.0, 0.0, -8.0, -8.0)).unwrap();
    /// approx::assert_relative_eq!(ma.mass_matrix()[(4, 4)], 8.0);
    /// ```
    pub fn from_diagonal_derivatives(derivatives: Vector6<T>) -> Result<Self> {
        Self::from_derivatives(Matrix6::from_diagonal(&derivatives))
    }

    /// `M_A` as given (kg, kg·m, kg·m²), for the acceleration term `M_A ν̇_r`.
    pub fn mass_matrix(&self) -> &Matrix6<T> {
        &self.m_a
    }

    /// The symmetric part `(M_A + M_Aᵀ)/2`, which alone enters the energy and `C_A`.
    pub fn symmetric_part(&self) -> &Matrix6<T> {
        &self.sym
    }

    /// The SNAME derivatives `−M_A` (`[X_u̇ … N_ṙ]`, force row, acceleration column).
    pub fn derivatives(&self) -> Matrix6<T> {
        -self.m_a
    }

    /// The added-mass Coriolis–centripetal matrix by the Sagatun–Fossen theorem applied to the
    /// symmetric part `A = (M_A + M_Aᵀ)/2` (seed slides p. 22; MSS `m2c(MA, nu_r)`):
    ///
    /// ```text
    ///           ⎡  0₃                −S(A₁₁ν₁ + A₁₂ν₂) ⎤
    /// C_A(ν_r) = ⎣ −S(A₁₁ν₁ + A₁₂ν₂)  −S(A₂₁ν₁ + A₂₂ν₂) ⎦ ,   C_A = −C_Aᵀ
    /// ```
    ///
    /// at the relative velocity `ν_r = [ν₁; ν₂] = ν − ν_c` (m/s, rad/s). Elements in kg/s,
    /// kg·m/s, kg·m²/s.
    ///
    /// # Example
    /// ```
    /// use marine_core::added_mass::AddedMass;
    /// use nalgebra::Vector6;
    /// let ma = AddedMass::from_diagonal_derivatives(Vector6::new(-5.0, -40.0, -40.0, 0.0, -8.0, -8.0)).unwrap();
    /// let nu_r = Vector6::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.1);
    /// // Sway force of a yawing, surging body: A₁₁ u r (seed slides p. 25: −X_u̇ u in C_A(2, 6)).
    /// approx::assert_relative_eq!((ma.coriolis(&nu_r) * nu_r)[1], 5.0 * 1.0 * 0.1);
    /// ```
    #[doc(alias = "m2c")]
    pub fn coriolis(&self, nu_r: &Vector6<T>) -> Matrix6<T> {
        crate::coriolis::from_symmetric_mass_matrix(&self.sym, nu_r)
    }

    /// `C_A(ν_r)` with the chosen [`CoriolisOption`]: [`AddedMass::coriolis`], or that with the
    /// Munk moments removed ([`coriolis_without_munk`]).
    pub fn coriolis_with(&self, nu_r: &Vector6<T>, option: CoriolisOption) -> Matrix6<T> {
        let c = self.coriolis(nu_r);
        match option {
            CoriolisOption::Full => c,
            CoriolisOption::WithoutMunkMoment => coriolis_without_munk(&c),
        }
    }

    /// The full added-mass Coriolis–centripetal force `C_A(ν_r) ν_r` (N, N·m) without forming the
    /// matrix (see [`crate::coriolis::force`]).
    #[inline(always)]
    pub fn coriolis_force(&self, nu_r: &Vector6<T>) -> Vector6<T> {
        crate::coriolis::force_symmetric(&self.sym, nu_r)
    }

    /// `M_A ν̇_r + C_A(ν_r) ν_r` (N, N·m), the added-mass terms on the left-hand side of the
    /// equations of motion; the hydrodynamic force on the body is its negative. `ν̇_r` in m/s²,
    /// rad/s².
    ///
    /// # Example
    /// ```
    /// use marine_core::added_mass::{kirchhoff_component_form, AddedMass};
    /// use nalgebra::Vector6;
    /// let ma = AddedMass::from_diagonal_derivatives(Vector6::new(-5.0, -40.0, -40.0, -1.0, -8.0, -8.0)).unwrap();
    /// let (nu, nu_dot) = (Vector6::new(1.0, 0.1, 0.2, 0.0, 0.1, -0.1), Vector6::new(0.1, 0.0, 0.0, 0.0, 0.0, 0.05));
    /// let tau_a = kirchhoff_component_form(&ma.derivatives(), &nu, &nu_dot);
    /// approx::assert_relative_eq!(ma.forces(&nu, &nu_dot), -tau_a, epsilon = 1e-12);
    /// ```
    pub fn forces(&self, nu_r: &Vector6<T>, nu_r_dot: &Vector6<T>) -> Vector6<T> {
        self.m_a * nu_r_dot + self.coriolis_force(nu_r)
    }

    /// The fluid kinetic energy `T_A = ½ ν_rᵀ M_A ν_r` (J) (Lamb 1932; seed slides p. 19).
    pub fn kinetic_energy(&self, nu_r: &Vector6<T>) -> T {
        crate::coriolis::kinetic_energy(&self.sym, nu_r)
    }

    /// This matrix, given about a point P at `r_p` (m, in `{b}` from CO; e.g. the CG or the
    /// centre of a hydrodynamic computation), moved to CO (seed slides pp. 56–57, MSS `MAmtrx`):
    ///
    /// ```text
    /// M_A,CO = H(r_p)ᵀ M_A,P H(r_p)
    /// ```
    ///
    /// A congruence, so positive semidefiniteness is kept.
    ///
    /// # Errors
    /// [`Error::NonFinite`] (name `"r_p"`).
    ///
    /// # Example
    /// ```
    /// use marine_core::added_mass::AddedMass;
    /// use nalgebra::{Vector3, Vector6};
    /// let ma_cg = AddedMass::from_diagonal_derivatives(Vector6::new(-5.0, -40.0, -40.0, -1.0, -8.0, -8.0)).unwrap();
    /// let ma = ma_cg.to_co(&Vector3::new(0.0, 0.0, 0.1)).unwrap();
    /// approx::assert_relative_eq!(ma.mass_matrix()[(1, 3)], 0.1 * -40.0); // z_g Y_v̇ (seed p. 56)
    /// ```
    #[doc(alias = "MAmtrx")]
    pub fn to_co(&self, r_p: &Vector3<T>) -> Result<Self> {
        check_finite("r_p", r_p.iter())?;
        Ok(Self::new_unchecked(system_matrix_to_co(&self.m_a, r_p)))
    }

    /// This matrix, given about CO, moved to a point P at `r_p` (m):
    /// `M_A,P = H(r_p)⁻ᵀ M_A,CO H(r_p)⁻¹`, the inverse of [`AddedMass::to_co`].
    ///
    /// # Errors
    /// [`Error::NonFinite`] (name `"r_p"`).
    pub fn to_point(&self, r_p: &Vector3<T>) -> Result<Self> {
        check_finite("r_p", r_p.iter())?;
        Ok(Self::new_unchecked(system_matrix_to_point(&self.m_a, r_p)))
    }
}

/// The added mass of a sphere of radius `R` (m) in an unbounded ideal fluid of density `ρ`
/// (kg/m³), about its centre: half the displaced mass in each translation and nothing in
/// rotation,
///
/// ```text
/// M_A = diag(½ρV, ½ρV, ½ρV, 0, 0, 0),   V = 4/3 π R³
/// ```
///
/// (potential flow, Lamb 1932, *Hydrodynamics*; the zero rotational terms are the remark of
/// Antonelli §2.4.1: "a pure rotational motion of the sphere does not involve any fluid
/// movement"). Take `ρ` from [`Environment::water_density`](crate::Environment).
///
/// # Errors
/// [`Error::OutOfRange`] or [`Error::NonFinite`] for `radius` or `rho` not positive and finite.
///
/// # Example
/// ```
/// use marine_core::{added_mass, Environment};
/// let env = Environment::<f64>::default();
/// let ma = added_mass::sphere(0.5, env.water_density).unwrap();
/// let v = 4.0 / 3.0 * std::f64::consts::PI * 0.125;
/// approx::assert_relative_eq!(ma.mass_matrix()[(0, 0)], 0.5 * 1025.0 * v);
/// assert_eq!(ma.mass_matrix()[(3, 3)], 0.0);
/// ```
pub fn sphere<T: Real>(radius: T, rho: T) -> Result<AddedMass<T>> {
    positive("radius", radius)?;
    positive("rho", rho)?;
    let v = cst::<T>(4.0 / 3.0) * T::pi() * radius * radius * radius;
    let a = cst::<T>(0.5) * rho * v;
    let z = T::zero();
    AddedMass::new(Matrix6::from_diagonal(&Vector6::new(a, a, a, z, z, z)))
}

/// The added mass of a slender circular cylinder by strip theory, about its centre with the
/// x-axis along the cylinder (Antonelli §2.4.1, from the Fossen textbook cited there as \[127\]):
///
/// ```text
/// X_u̇ = −0.1 m̄,   Y_v̇ = Z_ẇ = −π ρ r̄² L̄,   K_ṗ = 0,   M_q̇ = N_ṙ = −π ρ r̄² L̄³ / 12
/// ```
///
/// with `m̄` the cylinder's (rigid-body) mass (kg), `r̄` its radius (m), `L̄` its length (m) and
/// `ρ` the water density (kg/m³): the 2-D added mass `π ρ r̄²` of a circle per unit length,
/// integrated along the length (and `∫ x² dx = L̄³/12` for the rotations); surge is an empirical
/// 10 % of the body mass. Meant for `L̄ ≫ r̄`. `M_A ≥ 0` is singular in roll.
///
/// # Errors
/// [`Error::OutOfRange`] or [`Error::NonFinite`] for `mass`, `radius`, `length` or `rho` not
/// positive and finite.
///
/// # Example
/// ```
/// use marine_core::{added_mass, Environment};
/// let rho = Environment::<f64>::default().water_density;
/// let ma = added_mass::cylinder(30.0, 0.1, 1.6, rho).unwrap();
/// approx::assert_relative_eq!(ma.derivatives()[(0, 0)], -3.0);
/// approx::assert_relative_eq!(ma.mass_matrix()[(1, 1)], std::f64::consts::PI * rho * 0.01 * 1.6);
/// ```
pub fn cylinder<T: Real>(mass: T, radius: T, length: T, rho: T) -> Result<AddedMass<T>> {
    positive("mass", mass)?;
    positive("radius", radius)?;
    positive("length", length)?;
    positive("rho", rho)?;
    let a2 = T::pi() * rho * radius * radius * length;
    let a5 = a2 * length * length / cst::<T>(12.0);
    AddedMass::from_diagonal_derivatives(Vector6::new(
        -(cst::<T>(0.1) * mass),
        -a2,
        -a2,
        T::zero(),
        -a5,
        -a5,
    ))
}

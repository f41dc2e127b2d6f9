//! Rigid-body kinetics: the Newton–Euler equations of a rigid craft about the body-fixed origin
//! CO (Fossen 2021, Ch. 3; seed slides pp. 2–13, 52–54; ch3 outline §3.1; Antonelli §2.3),
//!
//! ```text
//! M_RB ν̇ + C_RB(ν) ν = τ_RB
//! ```
//!
//! with `ν = [u, v, w, p, q, r]` (m/s, rad/s) and `τ_RB = [X, Y, Z, K, M, N]` (N, N·m) in `{b}`.
//!
//! * [`RigidBody`]: mass `m` (kg), CG position `r_g` (m, in `{b}` from CO) and inertia (kg·m²),
//!   validated; its `M_RB`, `C_RB(ν)`, kinetic energy, principal axes and the origin that makes
//!   the inertia diagonal.
//! * [`coriolis`] with [`CoriolisForm`]: five skew-symmetric parametrisations of `C_RB(ν)`; they
//!   give the same force `C_RB(ν) ν` but different matrices.
//! * [`rigid_body_forces_component_form`]: the six scalar equations of SNAME (1950) (seed slides
//!   p. 7), written out by hand; the test oracle of the matrix form.
//! * [`parallel_axis`], [`mass_matrix`], [`system_matrix_to_co`], [`system_matrix_to_point`]:
//!   moving inertia and system matrices between points with `H(r)`.
//! * [`inertia_from_radii_of_gyration`]: `I_g = m diag(R₄₄², R₅₅², R₆₆²)` (MSS `rbody`).

mod component_form;
mod coriolis_forms;
#[cfg(test)]
pub(crate) mod tests;

pub use component_form::rigid_body_forces_component_form;
pub use coriolis_forms::{CoriolisForm, coriolis};

use nalgebra::{Matrix3, Matrix6, Rotation3, SymmetricEigen, Vector3, Vector6};

use crate::error::{Error, Result, check_finite};
use crate::math::{h_matrix, h_matrix_inverse, skew};
use crate::real::{Real, cst, to_f64};

/// The relative tolerance, in units of the machine epsilon of `T`, of the checks on inertia
/// matrices (symmetry, positive definiteness, triangle inequality) and of the zero test in
/// [`RigidBody::diagonalising_origin`].
const TOL_EPS: f64 = 64.0;

/// A rigid craft: mass, centre of gravity and inertia, with its rigid-body system inertia matrix
/// `M_RB` computed once.
///
/// Built about CO (the origin of `{b}`), with the CG at `r_g = [x_g, y_g, z_g]` (m) from CO and
/// the inertia given either about the CG (`I_g`, [`RigidBody::new`]) or about CO (`I_b`,
/// [`RigidBody::from_inertia_co`]); the two are related by the parallel-axis theorem
/// `I_b = I_g − m S²(r_g)` (seed slides p. 6). Inertia matrices use the sign convention of the
/// seed slides p. 5,
///
/// ```text
///     ⎡  I_x   −I_xy  −I_xz ⎤
/// I = ⎢ −I_yx   I_y   −I_yz ⎥ ,   I_x = ∫(y² + z²) dm,   I_xy = ∫ x y dm,  …
///     ⎣ −I_zx  −I_zy   I_z  ⎦
/// ```
///
/// so products of inertia enter with a minus sign. The parameters are immutable: a validated
/// `RigidBody` always has `m > 0` and an `I_g` that is symmetric positive definite and satisfies
/// the triangle inequalities, so `M_RB = M_RBᵀ > 0` and every method is plain arithmetic.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBody<T: Real = f64> {
    mass: T,
    r_g: Vector3<T>,
    inertia_cg: Matrix3<T>,
    inertia_co: Matrix3<T>,
    mass_matrix: Matrix6<T>,
}

/// The principal axes of an inertia matrix: `I = R diag(I₁, I₂, I₃) Rᵀ` (seed ch3 §3.1.3,
/// approach (2): rotating the body axes until the inertia is diagonal).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrincipalAxes<T: Real = f64> {
    /// The principal moments `I₁ ≤ I₂ ≤ I₃` (kg·m²), sorted ascending.
    pub moments: Vector3<T>,
    /// The proper rotation `R` (det +1) whose columns are the principal axes, expressed in the
    /// frame the inertia was given in, in the order of `moments`. A vector `x'` in principal axes
    /// is `x = R x'` in the original frame.
    pub rotation: Rotation3<T>,
}

/// The parallel-axis (Huygens–Steiner) theorem: the inertia about CO of a body whose inertia
/// about its CG is `I_g` (kg·m²), with mass `m` (kg) and CG at `r_g` (m) from CO (seed slides
/// p. 6; Antonelli §2.3 writes the same as `I_O = I_C + m Sᵀ(r) S(r)`):
///
/// ```text
/// I_b = I_g − m S²(r_g) = I_g + m (|r_g|² I₃ − r_g r_gᵀ)
/// ```
///
/// For example `I_z = I_z,g + m (x_g² + y_g²)` and `I_xy = I_xy,g + m x_g y_g` (the product, which
/// enters `I_b` with a minus sign).
///
/// # Example
/// ```
/// use marine_core::rigid_body::parallel_axis;
/// use nalgebra::{Matrix3, Vector3};
/// // A point mass of 2 kg at (1, 2, 0) m: I_z = m (x² + y²) = 10 kg m², I_xy = m x y = 4 kg m².
/// let i = parallel_axis(2.0, &Vector3::new(1.0, 2.0, 0.0), &Matrix3::zeros());
/// approx::assert_relative_eq!(i[(2, 2)], 10.0);
/// approx::assert_relative_eq!(i[(0, 1)], -4.0);
/// ```
pub fn parallel_axis<T: Real>(mass: T, r_g: &Vector3<T>, inertia_cg: &Matrix3<T>) -> Matrix3<T> {
    let s = skew(r_g);
    inertia_cg - s * s * mass
}

/// The inverse of [`parallel_axis`]: the inertia about the CG from the inertia `I_b` about CO,
/// `I_g = I_b + m S²(r_g)` (kg·m²).
///
/// # Example
/// ```
/// use marine_core::rigid_body::{parallel_axis, parallel_axis_inverse};
/// use nalgebra::{Matrix3, Vector3};
/// let (m, r) = (5.0, Vector3::new(0.3, -0.1, 0.2));
/// let ig = Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 2.5));
/// approx::assert_relative_eq!(parallel_axis_inverse(m, &r, &parallel_axis(m, &r, &ig)), ig, epsilon = 1e-14);
/// ```
pub fn parallel_axis_inverse<T: Real>(
    mass: T,
    r_g: &Vector3<T>,
    inertia_co: &Matrix3<T>,
) -> Matrix3<T> {
    let s = skew(r_g);
    inertia_co + s * s * mass
}

/// The inertia about the CG from the radii of gyration `[R₄₄, R₅₅, R₆₆]` (m) about axes through
/// the CG parallel to `{b}`, which are taken as principal axes (Fossen 2021, Ch. 3; the
/// parametrisation of MSS `rbody` and of the MSS craft models):
///
/// ```text
/// I_g = m diag(R₄₄², R₅₅², R₆₆²)     (kg·m²),   R_ii = √(I_ii / m)
/// ```
///
/// with the mass `m` (kg). No checks: radii that violate the triangle inequality of the
/// principal moments (e.g. a slender body with `R₄₄ ≪ R₅₅ < R₆₆`, such that
/// `R₄₄² + R₅₅² < R₆₆²`) give an inertia no body has, which [`RigidBody::new`] rejects.
///
/// # Example
/// ```
/// use marine_core::rigid_body::{inertia_from_radii_of_gyration, RigidBody};
/// use nalgebra::Vector3;
/// // A solid sphere of radius a has R = √(2/5) a about every axis.
/// let (m, a) = (100.0, 0.5);
/// let r = (0.4f64).sqrt() * a;
/// let ig = inertia_from_radii_of_gyration(m, &Vector3::new(r, r, r));
/// approx::assert_relative_eq!(ig[(0, 0)], 0.4 * m * a * a, max_relative = 1e-15);
/// assert!(RigidBody::new(m, Vector3::zeros(), ig).is_ok());
/// ```
#[doc(alias = "rbody")]
pub fn inertia_from_radii_of_gyration<T: Real>(mass: T, radii: &Vector3<T>) -> Matrix3<T> {
    Matrix3::from_diagonal(&radii.component_mul(radii)) * mass
}

/// The rigid-body system inertia matrix about CO (seed slides p. 9; Antonelli §2.3.1):
///
/// ```text
///        ⎡ m I₃       −m S(r_g) ⎤
/// M_RB = ⎣ m S(r_g)    I_b      ⎦
/// ```
///
/// from the mass `m` (kg), the CG position `r_g` (m) and the inertia `I_b` about CO (kg·m²).
/// Equivalently `M_RB = H(r_g)ᵀ diag(m I₃, I_g) H(r_g)` (seed slides p. 52, MSS `MRBmtrx`; note
/// that the seed's expansion of that product on p. 52 prints the lower-right block as
/// `I_c + m S²(r_g)`, a lost minus sign: it is `I_c − m S²(r_g) = I_b`). No checks; see
/// [`RigidBody`] for a validated model.
///
/// # Example
/// ```
/// use marine_core::rigid_body::mass_matrix;
/// use nalgebra::{Matrix3, Vector3};
/// let m = mass_matrix(10.0, &Vector3::new(0.0, 0.0, 0.1), &Matrix3::identity());
/// approx::assert_relative_eq!(m[(0, 4)], 10.0 * 0.1); // m z_g
/// approx::assert_relative_eq!(m[(1, 3)], -10.0 * 0.1); // −m z_g
/// ```
pub fn mass_matrix<T: Real>(mass: T, r_g: &Vector3<T>, inertia_co: &Matrix3<T>) -> Matrix6<T> {
    let ms = skew(r_g) * mass;
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * mass));
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-ms));
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(&ms);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(inertia_co);
    m
}

/// Moves a 6×6 system matrix (`M`, `C(ν)`, `D`, …) given about a point P at `r_p` (m, in `{b}`
/// from CO) to CO (seed slides pp. 52, 56; MSS `Hmtrx` documentation):
///
/// ```text
/// M_CO = H(r_p)ᵀ M_P H(r_p),     ν_P = H(r_p) ν,   τ_CO = H(r_p)ᵀ τ_P
/// ```
///
/// For a velocity-dependent matrix evaluate it at `ν_P = H(r_p) ν` first: then
/// `C_CO(ν) ν = H(r_p)ᵀ C_P(ν_P) ν_P`. With P = CG this is `M_RB = H(r_g)ᵀ M_RB^CG H(r_g)`
/// (MSS `MRBmtrx`) and `M_A = H(r_g)ᵀ M_A^CG H(r_g)` (MSS `MAmtrx`).
///
/// # Example
/// ```
/// use marine_core::rigid_body::{mass_matrix, system_matrix_to_co};
/// use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
/// let (m, r_g) = (10.0, Vector3::new(0.2, 0.0, 0.1));
/// let ig = Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 2.0));
/// let m_cg = Matrix6::from_diagonal(&Vector6::new(m, m, m, 1.0, 2.0, 2.0));
/// let ib = marine_core::rigid_body::parallel_axis(m, &r_g, &ig);
/// approx::assert_relative_eq!(system_matrix_to_co(&m_cg, &r_g), mass_matrix(m, &r_g, &ib), epsilon = 1e-12);
/// ```
#[doc(alias = "MAmtrx")]
pub fn system_matrix_to_co<T: Real>(m_p: &Matrix6<T>, r_p: &Vector3<T>) -> Matrix6<T> {
    let h = h_matrix(r_p);
    h.transpose() * m_p * h
}

/// Moves a 6×6 system matrix given about CO to a point P at `r_p` (m, in `{b}` from CO), the
/// inverse of [`system_matrix_to_co`]:
///
/// ```text
/// M_P = H(r_p)⁻ᵀ M_CO H(r_p)⁻¹,   H(r)⁻¹ = H(−r)
/// ```
///
/// # Example
/// ```
/// use marine_core::rigid_body::{system_matrix_to_co, system_matrix_to_point};
/// use nalgebra::{Matrix6, Vector3, Vector6};
/// let m = Matrix6::from_diagonal(&Vector6::new(3.0, 4.0, 5.0, 1.0, 2.0, 3.0));
/// let r = Vector3::new(1.0, -0.5, 0.2);
/// approx::assert_relative_eq!(system_matrix_to_point(&system_matrix_to_co(&m, &r), &r), m, epsilon = 1e-12);
/// ```
pub fn system_matrix_to_point<T: Real>(m_co: &Matrix6<T>, r_p: &Vector3<T>) -> Matrix6<T> {
    let hi = h_matrix_inverse(r_p);
    hi.transpose() * m_co * hi
}

/// The principal moments and axes of a symmetric 3×3 inertia matrix (kg·m²) by symmetric
/// eigen-decomposition, `I = R diag(I₁, I₂, I₃) Rᵀ` with `I₁ ≤ I₂ ≤ I₃` and `det R = +1`
/// (seed ch3 §3.1.3: the eigenvalues of `I` and the modal matrix of its eigenvectors).
///
/// Only the symmetric part `(I + Iᵀ)/2` is used. For repeated moments the axes in the
/// degenerate subspace are one valid choice among many.
///
/// # Errors
/// [`Error::NonFinite`] (name `"inertia"`) for NaN or ∞; [`Error::Infeasible`] if the
/// eigen-decomposition does not converge.
///
/// # Example
/// ```
/// use marine_core::rigid_body::principal_axes;
/// use nalgebra::{Matrix3, Rotation3, Vector3};
/// let r = Rotation3::from_euler_angles(0.3, -0.2, 1.0);
/// let i = r.matrix() * Matrix3::from_diagonal(&Vector3::new(3.0, 1.0, 2.0)) * r.matrix().transpose();
/// let pa = principal_axes(&i).unwrap();
/// approx::assert_relative_eq!(pa.moments, Vector3::new(1.0, 2.0, 3.0), epsilon = 1e-12);
/// approx::assert_relative_eq!(pa.rotation.matrix().determinant(), 1.0, epsilon = 1e-12);
/// let d = pa.rotation.matrix().transpose() * i * pa.rotation.matrix();
/// approx::assert_relative_eq!(d, Matrix3::from_diagonal(&pa.moments), epsilon = 1e-12);
/// ```
pub fn principal_axes<T: Real>(inertia: &Matrix3<T>) -> Result<PrincipalAxes<T>> {
    check_finite("inertia", inertia.iter())?;
    let sym = (inertia + inertia.transpose()) * cst::<T>(0.5);
    let eig = eigen("inertia", sym)?;
    let mut idx = [0usize, 1, 2];
    idx.sort_unstable_by(|&a, &b| {
        eig.eigenvalues[a]
            .partial_cmp(&eig.eigenvalues[b])
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    let moments = Vector3::new(
        eig.eigenvalues[idx[0]],
        eig.eigenvalues[idx[1]],
        eig.eigenvalues[idx[2]],
    );
    let mut r = Matrix3::from_columns(&[
        eig.eigenvectors.column(idx[0]).into_owned(),
        eig.eigenvectors.column(idx[1]).into_owned(),
        eig.eigenvectors.column(idx[2]).into_owned(),
    ]);
    if r.determinant() < T::zero() {
        let c = -r.column(2).into_owned();
        r.set_column(2, &c);
    }
    Ok(PrincipalAxes {
        moments,
        rotation: Rotation3::from_matrix_unchecked(r),
    })
}

fn eigen<T: Real>(name: &'static str, sym: Matrix3<T>) -> Result<SymmetricEigen<T, nalgebra::U3>> {
    SymmetricEigen::try_new(sym, T::default_epsilon(), 1000).ok_or(Error::Infeasible {
        name,
        reason: "the symmetric eigen-decomposition did not converge",
    })
}

/// Checks a 3×3 inertia matrix and returns its symmetric part: finite, symmetric within
/// `64 ε max|I|`, positive definite (`I₁ > 64 ε I₃`) and physical (`I₁ + I₂ ≥ I₃` within
/// `64 ε tr I`).
fn check_inertia<T: Real>(name: &'static str, i: &Matrix3<T>) -> Result<Matrix3<T>> {
    check_finite(name, i.iter())?;
    let tol = cst::<T>(TOL_EPS) * T::default_epsilon();
    let asym = (i - i.transpose()).amax();
    let sym_tol = tol * i.amax();
    if asym > sym_tol {
        return Err(Error::NotSymmetric {
            name,
            asymmetry: to_f64(asym),
            tolerance: to_f64(sym_tol),
        });
    }
    let sym = (i + i.transpose()) * cst::<T>(0.5);
    let pa = principal_axes(&sym).map_err(|e| match e {
        Error::NonFinite { .. } => Error::NonFinite { name },
        Error::Infeasible { reason, .. } => Error::Infeasible { name, reason },
        other => other,
    })?;
    let [i1, i2, i3] = [pa.moments.x, pa.moments.y, pa.moments.z];
    if i1 <= tol * i3.abs() || i3 <= T::zero() {
        return Err(Error::NotPositiveDefinite { name });
    }
    if i1 + i2 < i3 - tol * (i1 + i2 + i3) {
        return Err(Error::NotPhysicalInertia {
            name,
            principal_moments: [to_f64(i1), to_f64(i2), to_f64(i3)],
        });
    }
    Ok(sym)
}

/// The one check of a mass (kg), shared by [`RigidBody::new`] and the bindings of the unchecked formulas
/// bindings: finite and `> 0`.
///
/// # Errors
/// [`Error::NonFinite`] or [`Error::OutOfRange`] (`"mass"`).
pub fn check_mass<T: Real>(mass: T) -> Result<()> {
    if !mass.is_finite() {
        Err(Error::NonFinite { name: "mass" })
    } else if mass <= T::zero() {
        Err(Error::OutOfRange {
            name: "mass",
            value: to_f64(mass),
            expected: "> 0",
        })
    } else {
        Ok(())
    }
}

impl<T: Real> RigidBody<T> {
    /// A rigid body of mass `m` (kg) with its CG at `r_g` (m, in `{b}` from CO) and the inertia
    /// `I_g` about the CG (kg·m², axes parallel to `{b}`); the inertia about CO follows from the
    /// parallel-axis theorem, `I_b = I_g − m S²(r_g)` ([`parallel_axis`]).
    ///
    /// `I_g` is stored as its symmetric part `(I_g + I_gᵀ)/2`.
    ///
    /// # Errors
    /// * `mass`: [`Error::NonFinite`], or [`Error::OutOfRange`] unless `m > 0`;
    /// * `r_g`: [`Error::NonFinite`];
    /// * `inertia_cg`: [`Error::NonFinite`]; [`Error::NotSymmetric`] if
    ///   `max|I − Iᵀ| > 64 ε max|I|`; [`Error::NotPositiveDefinite`] unless the smallest principal
    ///   moment exceeds `64 ε` times the largest; [`Error::NotPhysicalInertia`] if the principal
    ///   moments violate `I₁ + I₂ ≥ I₃` by more than `64 ε tr I` (no mass distribution has such
    ///   an inertia: `I₁ + I₂ − I₃ = 2 ∫ z'² dm ≥ 0` in principal axes).
    ///
    /// # Example
    /// ```
    /// use marine_core::rigid_body::RigidBody;
    /// use nalgebra::{Matrix3, Vector3};
    /// // A solid sphere (ρ_m = 1000 kg/m³, R = 0.5 m) with CG 0.1 m below CO.
    /// let m = 1000.0 * 4.0 / 3.0 * std::f64::consts::PI * 0.5f64.powi(3);
    /// let body = RigidBody::new(m, Vector3::new(0.0, 0.0, 0.1), Matrix3::identity() * (0.4 * m * 0.25)).unwrap();
    /// approx::assert_relative_eq!(body.inertia_co()[(0, 0)], 0.4 * m * 0.25 + m * 0.01);
    /// assert!(RigidBody::new(-1.0, Vector3::zeros(), Matrix3::identity()).is_err());
    /// ```
    pub fn new(mass: T, r_g: Vector3<T>, inertia_cg: Matrix3<T>) -> Result<Self> {
        check_mass(mass)?;
        check_finite("r_g", r_g.iter())?;
        let ig = check_inertia("inertia_cg", &inertia_cg)?;
        Ok(Self::new_unchecked(mass, r_g, ig))
    }

    /// A rigid body from the inertia `I_b` about CO (kg·m², e.g. from a CAD program that reports
    /// the inertia about the model origin): `I_g = I_b + m S²(r_g)` ([`parallel_axis_inverse`]).
    ///
    /// # Errors
    /// As [`RigidBody::new`], with the inertia errors named `"inertia_co"`; they are raised both
    /// for `I_b` itself and for the `I_g` it implies (an `I_b` smaller than the point-mass inertia
    /// `m (|r_g|² I₃ − r_g r_gᵀ)` of the CG is impossible).
    ///
    /// # Example
    /// ```
    /// use marine_core::rigid_body::RigidBody;
    /// use nalgebra::{Matrix3, Vector3};
    /// let a = RigidBody::new(10.0, Vector3::new(0.1, 0.0, 0.2), Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 2.5))).unwrap();
    /// let b = RigidBody::from_inertia_co(10.0, Vector3::new(0.1, 0.0, 0.2), *a.inertia_co()).unwrap();
    /// approx::assert_relative_eq!(b.inertia_cg(), a.inertia_cg(), epsilon = 1e-12);
    /// ```
    pub fn from_inertia_co(mass: T, r_g: Vector3<T>, inertia_co: Matrix3<T>) -> Result<Self> {
        check_mass(mass)?;
        check_finite("r_g", r_g.iter())?;
        let ib = check_inertia("inertia_co", &inertia_co)?;
        let ig = check_inertia("inertia_co", &parallel_axis_inverse(mass, &r_g, &ib))?;
        Ok(Self {
            mass,
            r_g,
            inertia_cg: ig,
            inertia_co: ib,
            mass_matrix: mass_matrix(mass, &r_g, &ib),
        })
    }

    /// A rigid body from `m` (kg), `r_g` (m) and `I_g` (kg·m²) **without any check**: the caller
    /// guarantees `m > 0`, finite values and a symmetric, positive definite, physical `I_g`.
    /// Otherwise `M_RB` may be indefinite or singular and the results meaningless (never a
    /// panic). `I_g` is used as given, not symmetrised.
    pub fn new_unchecked(mass: T, r_g: Vector3<T>, inertia_cg: Matrix3<T>) -> Self {
        let ib = parallel_axis(mass, &r_g, &inertia_cg);
        Self {
            mass,
            r_g,
            inertia_cg,
            inertia_co: ib,
            mass_matrix: mass_matrix(mass, &r_g, &ib),
        }
    }

    /// The mass `m` (kg).
    pub fn mass(&self) -> T {
        self.mass
    }

    /// The CG position `r_g = [x_g, y_g, z_g]` (m, in `{b}` from CO).
    pub fn r_g(&self) -> &Vector3<T> {
        &self.r_g
    }

    /// The inertia `I_g` about the CG (kg·m², axes parallel to `{b}`).
    pub fn inertia_cg(&self) -> &Matrix3<T> {
        &self.inertia_cg
    }

    /// The inertia `I_b = I_g − m S²(r_g)` about CO (kg·m²).
    pub fn inertia_co(&self) -> &Matrix3<T> {
        &self.inertia_co
    }

    /// The rigid-body system inertia matrix about CO, computed once at construction (see
    /// [`mass_matrix`]):
    ///
    /// ```text
    ///        ⎡ m I₃       −m S(r_g) ⎤
    /// M_RB = ⎣ m S(r_g)    I_b      ⎦  = H(r_g)ᵀ diag(m I₃, I_g) H(r_g)
    /// ```
    ///
    /// Units: kg (upper left), kg·m (off-diagonal blocks), kg·m² (lower right). MSS: `MRBmtrx`.
    ///
    /// # Example
    /// ```
    /// use marine_core::rigid_body::RigidBody;
    /// use nalgebra::{Matrix3, Vector3};
    /// let body = RigidBody::new(10.0, Vector3::new(0.1, 0.0, 0.2), Matrix3::identity()).unwrap();
    /// let m = body.mass_matrix();
    /// assert_eq!(m, &m.transpose());
    /// assert!(m.cholesky().is_some()); // positive definite
    /// ```
    #[doc(alias = "MRBmtrx")]
    pub fn mass_matrix(&self) -> &Matrix6<T> {
        &self.mass_matrix
    }

    /// `C_RB(ν)` in the parametrisation `form` at `ν = [u, v, w, p, q, r]` (m/s, rad/s); see
    /// [`coriolis`] and [`CoriolisForm`]. Every form is skew-symmetric and gives the same
    /// `C_RB(ν) ν` (N, N·m).
    ///
    /// # Example
    /// ```
    /// use marine_core::rigid_body::{CoriolisForm, RigidBody};
    /// use nalgebra::{Matrix3, Vector3, Vector6};
    /// let body = RigidBody::new(10.0, Vector3::new(0.1, 0.0, 0.2), Matrix3::identity()).unwrap();
    /// let nu = Vector6::new(1.0, 0.1, 0.0, 0.0, 0.05, 0.2);
    /// let f = body.coriolis(&nu, CoriolisForm::SagatunFossen) * nu;
    /// let g = body.coriolis(&nu, CoriolisForm::LinearVelocityIndependent) * nu;
    /// approx::assert_relative_eq!(f, g, epsilon = 1e-12);
    /// ```
    pub fn coriolis(&self, nu: &Vector6<T>, form: CoriolisForm) -> Matrix6<T> {
        coriolis_forms::coriolis_with_cg(
            self.mass,
            &self.r_g,
            &self.inertia_co,
            &self.inertia_cg,
            nu,
            form,
        )
    }

    /// The Coriolis–centripetal force `C_RB(ν) ν` (N, N·m), the same for every parametrisation:
    ///
    /// ```text
    /// C_RB(ν) ν = ⎡ m ν₂ × ν₁ + m ν₂ × (ν₂ × r_g)     ⎤
    ///             ⎣ ν₂ × (I_b ν₂) + m r_g × (ν₂ × ν₁) ⎦
    /// ```
    ///
    /// (seed slides p. 4, the velocity terms of the Newton–Euler equations).
    #[inline(always)]
    pub fn coriolis_force(&self, nu: &Vector6<T>) -> Vector6<T> {
        crate::coriolis::force_symmetric(&self.mass_matrix, nu)
    }

    /// The rigid-body forces `τ_RB = M_RB ν̇ + C_RB(ν) ν` (N, N·m) that produce the acceleration
    /// `ν̇` (m/s², rad/s²) at the velocity `ν` (inverse dynamics).
    ///
    /// # Example
    /// ```
    /// use marine_core::rigid_body::{rigid_body_forces_component_form, RigidBody};
    /// use nalgebra::{Matrix3, Vector3, Vector6};
    /// let body = RigidBody::new(10.0, Vector3::new(0.1, 0.0, 0.2), Matrix3::identity()).unwrap();
    /// let (nu, nu_dot) = (Vector6::new(1.0, 0.1, 0.0, 0.0, 0.05, 0.2), Vector6::new(0.1, 0.0, 0.0, 0.01, 0.0, 0.0));
    /// let oracle = rigid_body_forces_component_form(10.0, body.r_g(), body.inertia_co(), &nu, &nu_dot);
    /// approx::assert_relative_eq!(body.forces(&nu, &nu_dot), oracle, epsilon = 1e-12);
    /// ```
    pub fn forces(&self, nu: &Vector6<T>, nu_dot: &Vector6<T>) -> Vector6<T> {
        self.mass_matrix * nu_dot + self.coriolis_force(nu)
    }

    /// The kinetic energy `T_RB = ½ νᵀ M_RB ν` (J) at `ν` (seed slides p. 18).
    pub fn kinetic_energy(&self, nu: &Vector6<T>) -> T {
        crate::coriolis::kinetic_energy(&self.mass_matrix, nu)
    }

    /// The principal moments and axes of the inertia about the CG, `I_g = R diag(I₁, I₂, I₃) Rᵀ`
    /// (kg·m²; see [`principal_axes`]).
    ///
    /// # Errors
    /// [`Error::Infeasible`] if the decomposition does not converge (impossible for a validated
    /// body); [`Error::NonFinite`] for a non-finite `new_unchecked` body.
    pub fn principal_axes(&self) -> Result<PrincipalAxes<T>> {
        principal_axes(&self.inertia_cg)
    }

    /// The same body with its axes rotated onto the principal axes of `I_g` (seed ch3 §3.1.3,
    /// approach (2)), keeping the origin CO: returns the body in the new axes, with
    /// `r_g' = Rᵀ r_g` and `I_g' = diag(I₁, I₂, I₃)`, and the rotation `R` (vectors transform as
    /// `x = R x'`). The seed notes the drawback: the new axes no longer follow the hull's
    /// longitudinal, lateral and normal symmetry axes. With `r_g = 0` (CO at the CG) both `I_g'`
    /// and `I_b'` are diagonal.
    ///
    /// # Errors
    /// As [`RigidBody::principal_axes`].
    ///
    /// # Example
    /// ```
    /// use marine_core::rigid_body::RigidBody;
    /// use nalgebra::{Matrix3, Vector3};
    /// let ig: Matrix3<f64> = Matrix3::new(2.0, -0.3, 0.0, -0.3, 3.0, 0.1, 0.0, 0.1, 4.0);
    /// let body = RigidBody::new(10.0, Vector3::zeros(), ig).unwrap();
    /// let (p, r) = body.in_principal_axes().unwrap();
    /// assert!(p.inertia_co()[(0, 1)].abs() < 1e-12 && p.inertia_co()[(1, 2)].abs() < 1e-12);
    /// approx::assert_relative_eq!(r.matrix() * p.inertia_cg() * r.matrix().transpose(), ig, epsilon = 1e-12);
    /// ```
    pub fn in_principal_axes(&self) -> Result<(Self, Rotation3<T>)> {
        let pa = self.principal_axes()?;
        let r_g = pa.rotation.matrix().tr_mul(&self.r_g);
        Ok((
            Self::new_unchecked(self.mass, r_g, Matrix3::from_diagonal(&pa.moments)),
            pa.rotation,
        ))
    }

    /// The CG position `r_g` (m) relative to an origin that makes the inertia about that origin
    /// diagonal **without rotating the axes** (seed ch3 §3.1.3, approach (3): "translation of the
    /// origin O such that I_o becomes diagonal").
    ///
    /// By the parallel-axis theorem the off-diagonal elements of `I_b = I_g − m S²(r_g)` are
    /// `I_g,ij − m r_i r_j`, so the origin must satisfy
    ///
    /// ```text
    /// m x_g y_g = I_g,12,   m x_g z_g = I_g,13,   m y_g z_g = I_g,23
    /// ```
    ///
    /// (`I_g,12 = −I_xy` etc. in the sign convention of [`RigidBody`]). With `a, b, c` the right
    /// sides divided by `m`: if all three are nonzero the solution is
    /// `x_g = √(ab/c)`, `y_g = a/x_g`, `z_g = b/x_g` and needs `abc > 0`; if exactly one is
    /// nonzero (say `a`) the solutions form a family, and the one nearest the CG,
    /// `|x_g| = |y_g| = √|a|`, `z_g = 0`, is returned; if none is, `r_g = 0` (CO at the CG). `−r_g`
    /// is the other solution. The new origin lies at `self.r_g() − r_g` in the current `{b}`;
    /// build the moved body with `RigidBody::new(m, r_g, I_g)`. If the products of inertia are all
    /// zero the body already has principal axes parallel to `{b}`, and putting CO at the CG is
    /// the natural choice; this function is for bodies whose symmetry axes are not principal.
    ///
    /// Products below `64 ε tr I_g` count as zero.
    ///
    /// # Errors
    /// [`Error::Infeasible`] (name `"inertia_cg"`) when no real solution exists: all three
    /// products nonzero with `abc < 0`, or exactly two nonzero. [`Error::NonFinite`] or
    /// [`Error::OutOfRange`] for a `new_unchecked` body with invalid mass or inertia.
    ///
    /// # Example
    /// ```
    /// use marine_core::rigid_body::RigidBody;
    /// use nalgebra::{Matrix3, Vector3};
    /// let (m, r) = (10.0, Vector3::new(0.3, 0.2, -0.1));
    /// // I_g of a body whose inertia about the point at −r from its CG is diag(5, 6, 7).
    /// let ig = marine_core::rigid_body::parallel_axis_inverse(m, &r, &Matrix3::from_diagonal(&Vector3::new(5.0, 6.0, 7.0)));
    /// let body = RigidBody::new(m, Vector3::zeros(), ig).unwrap();
    /// let r_g = body.diagonalising_origin().unwrap();
    /// let moved = RigidBody::new(m, r_g, ig).unwrap();
    /// approx::assert_relative_eq!(*moved.inertia_co(), Matrix3::from_diagonal(&Vector3::new(5.0, 6.0, 7.0)), epsilon = 1e-12);
    /// ```
    pub fn diagonalising_origin(&self) -> Result<Vector3<T>> {
        check_mass(self.mass)?;
        check_finite("inertia_cg", self.inertia_cg.iter())?;
        let ig = &self.inertia_cg;
        let zero_tol = cst::<T>(TOL_EPS) * T::default_epsilon() * ig.trace().abs();
        let m = self.mass;
        let prods = [ig[(0, 1)] / m, ig[(0, 2)] / m, ig[(1, 2)] / m];
        let nz = [
            ig[(0, 1)].abs() > zero_tol,
            ig[(0, 2)].abs() > zero_tol,
            ig[(1, 2)].abs() > zero_tol,
        ];
        let z = T::zero();
        let infeasible = Error::Infeasible {
            name: "inertia_cg",
            reason: "no origin makes the inertia diagonal without rotating the axes: the products \
                     of inertia I_xy, I_xz, I_yz must all be zero, have exactly one nonzero, or \
                     be all nonzero with I_xy I_xz I_yz < 0",
        };
        match nz {
            [false, false, false] => Ok(Vector3::zeros()),
            [true, true, true] => {
                let [a, b, c] = prods;
                let x2 = a * b / c;
                if a * b * c <= z || x2 <= z {
                    return Err(infeasible);
                }
                let x = x2.sqrt();
                Ok(Vector3::new(x, a / x, b / x))
            }
            [true, false, false] => {
                let s = prods[0].abs().sqrt();
                Ok(Vector3::new(s, prods[0] / s, z))
            }
            [false, true, false] => {
                let s = prods[1].abs().sqrt();
                Ok(Vector3::new(s, z, prods[1] / s))
            }
            [false, false, true] => {
                let s = prods[2].abs().sqrt();
                Ok(Vector3::new(z, s, prods[2] / s))
            }
            _ => Err(infeasible),
        }
    }

    /// The same body described about another origin: a point P at `r_p` (m, in `{b}` from the
    /// current CO) becomes the new CO, so the CG is at `r_g − r_p` and `I_g` is unchanged. Its
    /// mass matrix is `M_RB,P = H(r_p)⁻ᵀ M_RB H(r_p)⁻¹` ([`system_matrix_to_point`]).
    ///
    /// # Errors
    /// [`Error::NonFinite`] (name `"r_p"`).
    ///
    /// # Example
    /// ```
    /// use marine_core::rigid_body::{system_matrix_to_point, RigidBody};
    /// use nalgebra::{Matrix3, Vector3};
    /// let body = RigidBody::new(10.0, Vector3::new(0.1, 0.0, 0.2), Matrix3::identity()).unwrap();
    /// let r_p = Vector3::new(-0.5, 0.1, 0.0);
    /// let at_p = body.at_point(&r_p).unwrap();
    /// approx::assert_relative_eq!(*at_p.mass_matrix(), system_matrix_to_point(body.mass_matrix(), &r_p), epsilon = 1e-12);
    /// ```
    pub fn at_point(&self, r_p: &Vector3<T>) -> Result<Self> {
        check_finite("r_p", r_p.iter())?;
        Ok(Self::new_unchecked(
            self.mass,
            self.r_g - r_p,
            self.inertia_cg,
        ))
    }
}

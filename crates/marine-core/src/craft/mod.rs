//! A generic marine craft assembled from the terms of the equations of motion (a
//! [`Vessel`]).
//!
//! ```text
//! η̇ = J(η) ν
//! M_RB ν̇ + C_RB(ν) ν + M_A ν̇_r + C_A(ν_r) ν_r + D(ν_r) ν_r + g(η) = τ + g_o + w
//! ```
//!
//! with `ν_r = ν − ν_c`, `ν_c = [Rᵀ v_cⁿ; 0₃]` and `ν̇_c = [−S(ω) Rᵀ v_cⁿ; 0₃]` for a current
//! constant in `{n}` (Fossen 2021, eq. 6.1 and §10.3). Solved for the acceleration:
//!
//! ```text
//! ν̇ = M⁻¹ (τ + g_o + w − C_RB(ν) ν − C_A(ν_r) ν_r − D(ν_r) ν_r − g(η) + M_A ν̇_c)
//! ```
//!
//! `M⁻¹` is computed once, when the craft is built.

mod earth_fixed;

pub use earth_fixed::{EarthFixedModel, earth_fixed_model, jacobian_derivative};

use nalgebra::{Matrix3, Matrix6, SVector, Vector3, Vector6};

use crate::added_mass::{AddedMass, CoriolisOption};
use crate::damping::{LinearDamping, MimoQuadraticDamping, QuadraticDamping};
use crate::environment::{Current, Environment};
use crate::error::{Error, Result, check_finite};
use crate::kinematics::pose::Pose;
use crate::model::{
    Body, FORCE_INPUTS, Forces, Model, Vessel, VesselSignature, replace_current, vessel_forms,
};

use crate::math::{h_matrix, h_matrix_inverse};
use crate::real::Real;
use crate::restoring::{FloatingHydrostatics, SubmergedBody};
use crate::rigid_body::RigidBody;

/// The nonlinear damping term `D_n(ν_r)` of a [`Craft`].
#[derive(Debug, Clone, PartialEq)]
pub enum NonlinearDamping<T: Real = f64> {
    /// No nonlinear damping.
    None,
    /// Diagonal quadratic damping `D_n = −diag(X_|u|u |u|, …, N_|r|r |r|)`.
    Diagonal(QuadraticDamping<T>),
    /// The 6-DOF MIMO quadratic form (seed slides p. 28).
    Mimo(MimoQuadraticDamping<T>),
}

/// The restoring term `g(η)` of a [`Craft`].
#[derive(Debug, Clone, PartialEq)]
pub enum Restoring<T: Real = f64> {
    /// No restoring forces (a craft in the horizontal plane, or `W = B` with `r_g = r_b`).
    None,
    /// A submerged body: weight, buoyancy, CG and CB (`g = −[Rᵀ(f_g + f_b); …]`, MSS `gRvect`).
    Submerged(SubmergedBody<T>),
    /// A floating craft: the nonlinear restoring of seed slides p. 42 from its hydrostatic data
    /// (uses `z`, `φ`, `θ` of the pose).
    Floating(FloatingHydrostatics<T>),
    /// A linear restoring matrix `G` (N/m, N·m/rad): `g = G η` with Euler angles.
    Linear(Matrix6<T>),
}

/// A marine craft built from its parts: rigid body, added mass, damping, restoring, environment.
///
/// Build it with [`Craft::new`] (validated) and the `with_*` methods. The inputs are the
/// generalised forces `τ` (N, N·m) themselves, `input_len() = 6`.
///
/// # Example
/// ```
/// use marine_core::craft::{Craft, Restoring};
/// use marine_core::rigid_body::RigidBody;
/// use marine_core::added_mass::AddedMass;
/// use marine_core::damping::LinearDamping;
/// use marine_core::kinematics::pose::Pose;
/// use nalgebra::{Matrix3, Vector3, Vector6};
///
/// let body = RigidBody::new(100.0, Vector3::zeros(), Matrix3::from_diagonal_element(10.0)).unwrap();
/// let craft = Craft::new(body)
///     .with_added_mass(AddedMass::from_diagonal_derivatives(Vector6::new(-10.0, -50.0, -50.0, -1.0, -5.0, -5.0)).unwrap())
///     .unwrap()
///     .with_linear_damping(LinearDamping::from_derivatives(&Vector6::new(-20.0, -80.0, -80.0, -5.0, -10.0, -10.0)).unwrap());
/// // Surge alone: (m − X_u̇) u̇ = X − (−X_u) u.
/// let a = craft.acceleration_at(&Pose::from_euler(&Vector6::zeros()).unwrap(),
///     &Vector6::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.0), &Vector6::new(100.0, 0.0, 0.0, 0.0, 0.0, 0.0)).unwrap();
/// approx::assert_relative_eq!(a[0], (100.0 - 20.0) / 110.0, epsilon = 1e-12);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Craft<T: Real = f64> {
    name: &'static str,
    rigid_body: RigidBody<T>,
    added_mass: AddedMass<T>,
    added_mass_coriolis: CoriolisOption,
    linear_damping: LinearDamping<T>,
    nonlinear_damping: NonlinearDamping<T>,
    restoring: Restoring<T>,
    environment: Environment<T>,
    mass: Matrix6<T>,
    mass_inverse: Matrix6<T>,
    /// `(M + Mᵀ)/2`, for `C(ν)ν = C_RB(ν)ν + C_A(ν)ν` in one pass when there is no current.
    mass_symmetric: Matrix6<T>,
    /// Whether the environment has a non-zero current.
    has_current: bool,
    /// The current's velocity `v_cⁿ` (m/s in `{n}`), kept with the environment so that a
    /// derivative evaluates no trigonometry for it.
    current_ned: Vector3<T>,
}

impl<T: Real> Craft<T> {
    /// A craft of a rigid body alone in the default [`Environment`] (no added mass, damping
    /// or restoring forces).
    pub fn new(rigid_body: RigidBody<T>) -> Self {
        let mass = *rigid_body.mass_matrix();
        // A validated rigid body has M_RB symmetric positive definite.
        let mass_inverse = mass
            .cholesky()
            .map(|c| c.inverse())
            .unwrap_or_else(Matrix6::zeros);
        Self {
            name: "craft",
            rigid_body,
            added_mass: AddedMass::zero(),
            added_mass_coriolis: CoriolisOption::Full,
            linear_damping: LinearDamping::new_unchecked(Matrix6::zeros()),
            nonlinear_damping: NonlinearDamping::None,
            restoring: Restoring::None,
            environment: Environment::default(),
            mass,
            mass_inverse,
            mass_symmetric: mass,
            has_current: false,
            current_ned: Vector3::zeros(),
        }
    }

    /// Adds the added mass `M_A` and recomputes `M = M_RB + M_A` and `M⁻¹`.
    ///
    /// # Errors
    /// [`Error::NotPositiveDefinite`] (`"M"`) when the symmetric part of `M_RB + M_A` is not
    /// positive definite.
    pub fn with_added_mass(mut self, added_mass: AddedMass<T>) -> Result<Self> {
        let m = self.rigid_body.mass_matrix() + added_mass.mass_matrix();
        let sym = (m + m.transpose()) * crate::real::cst::<T>(0.5);
        let chol = sym
            .cholesky()
            .ok_or(Error::NotPositiveDefinite { name: "M" })?;
        // M itself may be slightly asymmetric (measured M_A); invert it exactly when possible.
        self.mass_inverse = m.try_inverse().unwrap_or_else(|| chol.inverse());
        self.mass = m;
        self.mass_symmetric = sym;
        self.added_mass = added_mass;
        Ok(self)
    }

    /// Names the craft (its [`Vessel::signature`] name; `"craft"` by default).
    pub fn with_name(mut self, name: &'static str) -> Self {
        self.name = name;
        self
    }

    /// The craft's name.
    pub fn name(&self) -> &'static str {
        self.name
    }

    /// Chooses how `C_A(ν_r)` is formed: [`CoriolisOption::Full`] (default) or without the Munk
    /// moments, as MSS's REMUS 100 model does.
    pub fn with_added_mass_coriolis(mut self, option: CoriolisOption) -> Self {
        self.added_mass_coriolis = option;
        self
    }

    /// Sets the linear damping `D`.
    pub fn with_linear_damping(mut self, d: LinearDamping<T>) -> Self {
        self.linear_damping = d;
        self
    }

    /// Sets the nonlinear damping `D_n(ν_r)`.
    pub fn with_nonlinear_damping(mut self, d: NonlinearDamping<T>) -> Self {
        self.nonlinear_damping = d;
        self
    }

    /// Sets the restoring forces.
    pub fn with_restoring(mut self, g: Restoring<T>) -> Self {
        self.restoring = g;
        self
    }

    /// Sets the environment (water, gravity, current).
    ///
    /// # Errors
    /// As [`Environment::validate`].
    pub fn with_environment(mut self, env: Environment<T>) -> Result<Self> {
        env.validate()?;
        let c = env.current;
        self.has_current = c.speed != T::zero() || c.vertical != T::zero();
        self.current_ned = c.velocity_ned();
        self.environment = env;
        Ok(self)
    }

    /// The rigid body.
    pub fn rigid_body(&self) -> &RigidBody<T> {
        &self.rigid_body
    }

    /// The added mass.
    pub fn added_mass(&self) -> &AddedMass<T> {
        &self.added_mass
    }

    /// How `C_A` is formed.
    pub fn added_mass_coriolis(&self) -> CoriolisOption {
        self.added_mass_coriolis
    }

    /// The linear damping.
    pub fn linear_damping(&self) -> &LinearDamping<T> {
        &self.linear_damping
    }

    /// The nonlinear damping.
    pub fn nonlinear_damping(&self) -> &NonlinearDamping<T> {
        &self.nonlinear_damping
    }

    /// The restoring term.
    pub fn restoring_term(&self) -> &Restoring<T> {
        &self.restoring
    }

    /// `M⁻¹` (1/kg, 1/(kg·m²)), computed when the craft was built.
    pub fn mass_matrix_inverse(&self) -> &Matrix6<T> {
        &self.mass_inverse
    }

    /// `C_A(ν_r) ν_r` with the chosen option.
    #[inline]
    fn added_mass_coriolis_force(&self, nu_r: &Vector6<T>) -> Vector6<T> {
        match self.added_mass_coriolis {
            CoriolisOption::Full => self.added_mass.coriolis_force(nu_r),
            option => self.added_mass.coriolis_with(nu_r, option) * nu_r,
        }
    }

    /// The damping force `D(ν_r) ν_r` (N, N·m).
    #[inline(always)]
    pub fn damping_force(&self, nu_r: &Vector6<T>) -> Vector6<T> {
        let linear = self.linear_damping.damping(nu_r);
        match &self.nonlinear_damping {
            NonlinearDamping::None => linear,
            NonlinearDamping::Diagonal(d) => linear + d.damping(nu_r),
            NonlinearDamping::Mimo(d) => linear + d.damping(nu_r),
        }
    }

    /// `g(η)` from the rotation matrix and (for floating or linear restoring) the Euler pose.
    #[inline(always)]
    fn restoring_from(&self, r: &Matrix3<T>, eta_euler: impl Fn() -> Vector6<T>) -> Vector6<T> {
        match &self.restoring {
            Restoring::None => Vector6::zeros(),
            Restoring::Submerged(b) => b.restoring(r),
            Restoring::Floating(f) => f.restoring(&self.environment, &eta_euler()),
            Restoring::Linear(g) => g * eta_euler(),
        }
    }

    /// `g(η)` at the body's pose.
    #[inline]
    fn restoring_at(&self, body: &Body<'_, T>) -> Vector6<T> {
        self.restoring_from(&body.rotation, || body.pose.to_euler_array())
    }

    /// `M ν̇ = τ + w + M_A ν̇_c − C_RB(ν) ν − C_A(ν_r) ν_r − D(ν_r) ν_r − g(η)` for the total
    /// external force `f = τ + w`, from the parts of the state: `R`, a lazily built Euler pose,
    /// `ν`, `ν_c`, `ν̇_c` (the [`Body`] fields, or the same values computed in the form
    /// derivative). Not inlined on purpose: inlined into the derivative, the compiler kept the
    /// partial sums in memory and read them back across its own stores (store-forwarding
    /// stalls, the Euler derivative 13 % slower than before the model layer).
    #[inline(never)]
    fn net_force_from(
        &self,
        r: &Matrix3<T>,
        eta_euler: impl Fn() -> Vector6<T>,
        nu: &Vector6<T>,
        nu_c: &Vector6<T>,
        nu_c_dot: &Vector6<T>,
        f: &Vector6<T>,
    ) -> Vector6<T> {
        if self.has_current {
            // ν̇_c = [a_c; 0]: M_A ν̇_c needs the first three columns of M_A.
            let nu_r = nu - nu_c;
            let a_c = nu_c_dot.fixed_rows::<3>(0);
            f - self.rigid_body.coriolis_force(nu)
                - self.added_mass_coriolis_force(&nu_r)
                - self.damping_force(&nu_r)
                - self.restoring_from(r, eta_euler)
                + self.added_mass.mass_matrix().fixed_columns::<3>(0) * a_c
        } else {
            // ν_r = ν: C_RB(ν)ν + C_A(ν)ν = C(ν)ν of M = M_RB + M_A (m2c is linear in M).
            let coriolis = match self.added_mass_coriolis {
                CoriolisOption::Full => crate::coriolis::force_symmetric(&self.mass_symmetric, nu),
                _ => self.rigid_body.coriolis_force(nu) + self.added_mass_coriolis_force(nu),
            };
            f - coriolis - self.damping_force(nu) - self.restoring_from(r, eta_euler)
        }
    }

    /// `ν̇ = M⁻¹ (f + M_A ν̇_c − C − D − g)` for `f = τ + w` from the parts of the state (see
    /// [`Craft::net_force_from`]).
    #[inline(always)]
    fn nu_dot_from(
        &self,
        r: &Matrix3<T>,
        eta_euler: impl Fn() -> Vector6<T>,
        nu: &Vector6<T>,
        nu_c: &Vector6<T>,
        nu_c_dot: &Vector6<T>,
        f: &Vector6<T>,
    ) -> Result<Vector6<T>> {
        let nu_dot = crate::math::mul6(
            &self.mass_inverse,
            &self.net_force_from(r, eta_euler, nu, nu_c, nu_c_dot, f),
        );
        check_finite("nu_dot", nu_dot.iter())?;
        Ok(nu_dot)
    }

    /// The derivative of the Euler or the quaternion form (`vessel_forms!`'s `derivative`): the
    /// vessel kinematics of [`crate::model::vessel_derivative`] (the shared `η̇ = J(η) ν` and
    /// current transformation) with the dynamics evaluated on the state's parts instead of
    /// through a [`Body`]: the same operations in the same order, so bit for bit the shared
    /// derivative (tested), without the [`Body`] round trip through memory (the craft's
    /// dynamics are cheap, so the stalls on reading it back made its derivative 13–35 % slower).
    #[inline]
    pub(crate) fn form_derivative<const NX: usize, const NU: usize>(
        &self,
        form: crate::model::AttitudeForm,
        _t: T,
        x: &SVector<T, NX>,
        u: &SVector<T, NU>,
        w: &Vector6<T>,
    ) -> Result<SVector<T, NX>> {
        let (x, u) = (x.as_slice(), u.as_slice());
        check_finite("x", x.iter())?;
        check_finite("u", u.iter())?;
        check_finite("w", w.iter())?;
        let k = form.pose_len();
        let nu = Vector6::new(x[k], x[k + 1], x[k + 2], x[k + 3], x[k + 4], x[k + 5]);
        let mut xdot = SVector::<T, NX>::zeros();
        let (attitude, r) = crate::model::pose_rate_into(form, x, &nu, xdot.as_mut_slice())?;
        let (nu_c, nu_c_dot) = crate::model::current_in_body(&r, &nu, &self.current_ned);
        let position = Vector3::new(x[0], x[1], x[2]);
        let eta_euler = || Pose { position, attitude }.to_euler_array();
        let f = Vector6::from_column_slice(u) + w;
        let nu_dot = self.nu_dot_from(&r, eta_euler, &nu, &nu_c, &nu_c_dot, &f)?;
        xdot.as_mut_slice()[k..k + 6].copy_from_slice(nu_dot.as_slice());
        Ok(xdot)
    }

    /// The acceleration `ν̇` (m/s², rad/s²) at `pose` and `nu` under the total generalised force
    /// `f = τ + g_o + w` (N, N·m), including the current of the environment.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite inputs or a non-finite result.
    pub fn acceleration_at(
        &self,
        pose: &Pose<T>,
        nu: &Vector6<T>,
        f: &Vector6<T>,
    ) -> Result<Vector6<T>> {
        check_finite("nu", nu.iter())?;
        check_finite("f", f.iter())?;
        let body = Body::new(
            T::zero(),
            *pose,
            pose.rotation(),
            *nu,
            &self.environment.current,
            &[],
        );
        Vessel::acceleration(self, &body, f.as_slice(), &Vector6::zeros())
    }

    /// `ẋ = [J(η) ν; ν̇]` of the 12-state Euler-angle form `x = [η; ν]` under the total
    /// generalised force `f = τ + g_o + w`: the same as `self.euler().derivative(0, x, f)`.
    ///
    /// # Errors
    /// [`Error::EulerSingularity`] near θ = ±90°; [`Error::NonFinite`].
    pub fn derivative_euler(&self, x: &SVector<T, 12>, f: &Vector6<T>) -> Result<SVector<T, 12>> {
        Model::<T, 12, 6>::derivative(self, T::zero(), x, f)
    }

    /// `ẋ = [J_q(η) ν; ν̇]` of the 13-state quaternion form
    /// `x = [x, y, z, η, ε₁, ε₂, ε₃, u, v, w, p, q, r]`: the same as
    /// `self.quaternion().derivative(0, x, f)`.
    ///
    /// # Errors
    /// [`Error::NotUnitQuaternion`] when `|q|` is far from 1; [`Error::NonFinite`].
    pub fn derivative_quaternion(
        &self,
        x: &SVector<T, 13>,
        f: &Vector6<T>,
    ) -> Result<SVector<T, 13>> {
        Model::<T, 13, 6>::derivative(self, T::zero(), x, f)
    }

    /// The system matrices and restoring force at a point P at `r_p` (m, in `{b}` from CO)
    /// (seed slides pp. 49–51): with `ν_P = H(r_p) ν`,
    ///
    /// ```text
    /// M_P = H⁻ᵀ M H⁻¹,   C_P = H⁻ᵀ C(ν) H⁻¹,   D_P = H⁻ᵀ D(ν) H⁻¹,   g_P = H⁻ᵀ g,   τ_P = H⁻ᵀ τ
    /// ```
    ///
    /// so that `M_P ν̇_P + C_P ν_P + D_P ν_P + g_P = τ_P` holds whenever the equation at CO does
    /// (no current). Returns `(M_P, C_P, D_P, g_P)`.
    pub fn matrices_at_point(
        &self,
        r_p: &Vector3<T>,
        pose: &Pose<T>,
        nu: &Vector6<T>,
    ) -> (Matrix6<T>, Matrix6<T>, Matrix6<T>, Vector6<T>) {
        let hi = h_matrix_inverse(r_p);
        let hit = hi.transpose();
        (
            hit * self.mass * hi,
            hit * self.coriolis(nu) * hi,
            hit * self.damping(nu) * hi,
            hit * self.restoring(pose),
        )
    }

    /// The velocity of the point P at `r_p`: `ν_P = H(r_p) ν`.
    pub fn velocity_at_point(r_p: &Vector3<T>, nu: &Vector6<T>) -> Vector6<T> {
        h_matrix(r_p) * nu
    }

    /// The kinetic energy `½ νᵀ M ν` (J).
    pub fn kinetic_energy(&self, nu: &Vector6<T>) -> T {
        (nu.transpose() * self.mass * nu)[(0, 0)] * crate::real::cst::<T>(0.5)
    }
}

impl<T: Real> Craft<T> {
    /// The Coriolis–centripetal matrix `C(ν) = C_RB(ν) + C_A(ν)` without current (Sagatun–Fossen
    /// `C_RB`), skew-symmetric.
    pub fn coriolis(&self, nu: &Vector6<T>) -> Matrix6<T> {
        self.rigid_body
            .coriolis(nu, crate::rigid_body::CoriolisForm::SagatunFossen)
            + self.added_mass.coriolis_with(nu, self.added_mass_coriolis)
    }

    /// The damping matrix `D(ν_r) = D + D_n(ν_r)` (linear plus nonlinear).
    pub fn damping(&self, nu_r: &Vector6<T>) -> Matrix6<T> {
        let linear = *self.linear_damping.matrix();
        match &self.nonlinear_damping {
            NonlinearDamping::None => linear,
            NonlinearDamping::Diagonal(d) => linear + d.matrix(nu_r),
            NonlinearDamping::Mimo(d) => linear + d.matrix(nu_r),
        }
    }

    /// The restoring forces `g(η)` (N, N·m) on the left-hand side.
    pub fn restoring(&self, pose: &Pose<T>) -> Vector6<T> {
        self.restoring_from(&pose.rotation(), || pose.to_euler_array())
    }
}

/// Name and inputs of a [`Craft`]: the six components of `τ`, no actuator states.
pub const SIGNATURE: VesselSignature = VesselSignature {
    name: "craft",
    inputs: &FORCE_INPUTS,
    actuator_states: &[],
};

/// The terms of a craft: `coriolis = C_RB(ν) ν + C_A(ν_r) ν_r`, `damping = D(ν_r) ν_r`,
/// `restoring = g(η)`, `actuator = u = τ`, `current_inertia = M_A ν̇_c` (Fossen 2021 eq. 6.1:
/// `M_RB ν̇ + M_A ν̇_r = M ν̇ − M_A ν̇_c`).
impl<T: Real> Vessel<T> for Craft<T> {
    fn signature(&self) -> VesselSignature {
        VesselSignature {
            name: self.name,
            ..SIGNATURE
        }
    }

    fn mass_matrix(&self) -> Matrix6<T> {
        self.mass
    }

    fn inverse_mass_matrix(&self) -> Matrix6<T> {
        self.mass_inverse
    }

    fn environment(&self) -> &Environment<T> {
        &self.environment
    }

    fn set_current(&mut self, current: Current<T>) -> Result<()> {
        replace_current(&mut self.environment, current)?;
        self.has_current = current.speed != T::zero() || current.vertical != T::zero();
        self.current_ned = current.velocity_ned();
        Ok(())
    }

    /// The cached `v_cⁿ` of the environment's current.
    #[inline]
    fn current_velocity_at(&self, _t: T) -> Vector3<T> {
        self.current_ned
    }

    fn forces(&self, body: &Body<'_, T>, u: &[T]) -> Result<Forces<T>> {
        let nu_r = body.nu_r();
        let a_c = body.nu_c_dot.fixed_rows::<3>(0);
        Ok(Forces {
            coriolis: self.rigid_body.coriolis_force(&body.nu)
                + self.added_mass_coriolis_force(&nu_r),
            damping: self.damping_force(&nu_r),
            restoring: self.restoring_at(body),
            actuator: Vector6::from_column_slice(u),
            current_inertia: self.added_mass.mass_matrix().fixed_columns::<3>(0) * a_c,
        })
    }

    /// `ν̇ = M⁻¹ (τ + w + M_A ν̇_c − C − D − g)` without forming the terms separately when there
    /// is no current (`C(ν) ν` of `M` in one pass).
    fn acceleration(&self, body: &Body<'_, T>, u: &[T], w: &Vector6<T>) -> Result<Vector6<T>> {
        self.nu_dot_from(
            &body.rotation,
            || body.pose.to_euler_array(),
            &body.nu,
            &body.nu_c,
            &body.nu_c_dot,
            &(Vector6::from_column_slice(u) + w),
        )
    }

    fn coriolis_matrix(&self, nu: &Vector6<T>) -> Option<Matrix6<T>> {
        Some(self.coriolis(nu))
    }

    fn damping_matrix(&self, nu_r: &Vector6<T>) -> Option<Matrix6<T>> {
        Some(self.damping(nu_r))
    }
}

vessel_forms!(
    Craft,
    SIGNATURE,
    inputs = 6,
    euler = 12,
    quaternion = 13,
    derivative = Self::form_derivative
);

/// The craft on another scalar: rigid body (kg, m, kg·m²), added mass, linear and nonlinear
/// damping, restoring term and environment converted, and `M`, `M⁻¹` recomputed by the same
/// builder calls, so a cast to `f64` gives back `==` the craft.
impl<T: Real> crate::model::Cast for Craft<T> {
    type On<S: Real> = Craft<S>;

    fn cast<S: Real>(&self) -> Result<Craft<S>> {
        use crate::model::recast;
        let m = |x: T| recast::<T, S>(x);
        let rb = &self.rigid_body;
        let body = RigidBody::new_unchecked(m(rb.mass()), rb.r_g().map(m), rb.inertia_cg().map(m));
        let nonlinear = match &self.nonlinear_damping {
            NonlinearDamping::None => NonlinearDamping::None,
            NonlinearDamping::Diagonal(q) => {
                NonlinearDamping::Diagonal(QuadraticDamping::new_unchecked(q.derivatives().map(m)))
            }
            NonlinearDamping::Mimo(q) => NonlinearDamping::Mimo(
                MimoQuadraticDamping::new_unchecked(q.force_matrices().map(|d| d.map(m))),
            ),
        };
        let restoring = match &self.restoring {
            Restoring::None => Restoring::None,
            Restoring::Submerged(g) => Restoring::Submerged(SubmergedBody::new_unchecked(
                m(g.weight()),
                m(g.buoyancy()),
                g.r_g().map(m),
                g.r_b().map(m),
            )),
            Restoring::Floating(f) => Restoring::Floating(FloatingHydrostatics::new(
                m(f.volume()),
                m(f.waterplane_area()),
                m(f.gm_t()),
                m(f.gm_l()),
                m(f.lcf()),
            )?),
            Restoring::Linear(g) => Restoring::Linear(g.map(m)),
        };
        Craft::new(body)
            .with_added_mass(AddedMass::new_unchecked(
                self.added_mass.mass_matrix().map(m),
            ))?
            .with_added_mass_coriolis(self.added_mass_coriolis)
            .with_linear_damping(LinearDamping::new_unchecked(
                self.linear_damping.matrix().map(m),
            ))
            .with_nonlinear_damping(nonlinear)
            .with_restoring(restoring)
            .with_environment(crate::model::Cast::cast(&self.environment)?)
    }

    fn current(&self) -> Option<Current<f64>> {
        crate::model::vessel_current(self)
    }

    fn cast_in_current<S: Real>(&self, current: Current<S>) -> Result<Craft<S>> {
        crate::model::vessel_cast_in_current(self, current)
    }
}

#[cfg(test)]
mod tests;

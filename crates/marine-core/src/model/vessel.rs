//! The `Vessel` trait: the terms of the 6-DOF equations of motion of any marine craft, in `{b}`
//! about the coordinate origin CO.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use super::signature::{InputSpec, Quantity};
use crate::environment::{Current, Environment};
use crate::error::{Error, Result};
use crate::kinematics::pose::Pose;
use crate::real::Real;

/// What a 6-DOF vessel is beyond its rigid-body state: name, actuator inputs and actuator states.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VesselSignature {
    /// The model's name (`"remus100"`, `"otter"`, `"craft"`, …).
    pub name: &'static str,
    /// The actuator inputs `u`, in order.
    pub inputs: &'static [InputSpec],
    /// The actuator states that follow `[η; ν]` in the state (servo angles, shaft speeds).
    pub actuator_states: &'static [Quantity],
}

/// The rigid-body state of a vessel at one instant, read once per derivative by the state-space
/// adapters ([`Euler`](super::Euler), [`Quaternion`](super::Quaternion)) and given to every term
/// of [`Vessel`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body<'a, T: Real> {
    /// The time `t` (s).
    pub t: T,
    /// The pose `η` (attitude as the state carries it).
    pub pose: Pose<T>,
    /// `R` from `{b}` to `{n}` (`R(Θ)` or `R(q)`).
    pub rotation: Matrix3<T>,
    /// The body velocity `ν = [u, v, w, p, q, r]` (m/s, rad/s).
    pub nu: Vector6<T>,
    /// The current velocity in `{b}`, `ν_c = [Rᵀ v_cⁿ; 0₃]` (m/s), for a current constant and
    /// irrotational in `{n}`.
    pub nu_c: Vector6<T>,
    /// Its rate in `{b}`, `ν̇_c = [−ω × Rᵀ v_cⁿ; 0₃]` (m/s²).
    pub nu_c_dot: Vector6<T>,
    /// The actuator states (the state entries after `[η; ν]`).
    pub actuators: &'a [T],
}

impl<'a, T: Real> Body<'a, T> {
    /// The body at `pose` and `nu` in the current `current`, with the actuator states
    /// `actuators`: `ν_c` and `ν̇_c` are computed here (zero, with no trigonometry, when the
    /// current is zero).
    pub fn new(
        t: T,
        pose: Pose<T>,
        rotation: Matrix3<T>,
        nu: Vector6<T>,
        current: &Current<T>,
        actuators: &'a [T],
    ) -> Self {
        if current.speed == T::zero() && current.vertical == T::zero() {
            Self::with_current_velocity(t, pose, rotation, nu, &Vector3::zeros(), actuators)
        } else {
            Self::with_current_velocity(t, pose, rotation, nu, &current.velocity_ned(), actuators)
        }
    }

    /// [`Body::new`] with the current given by its velocity `v_cⁿ` in `{n}` (m/s), as
    /// [`Vessel::current_velocity_at`] gives it: `ν_c = [Rᵀ v_cⁿ; 0]`,
    /// `ν̇_c = [−ω × Rᵀ v_cⁿ; 0]` (zero, with no arithmetic, when `v_cⁿ = 0`).
    #[inline]
    pub fn with_current_velocity(
        t: T,
        pose: Pose<T>,
        rotation: Matrix3<T>,
        nu: Vector6<T>,
        current_ned: &Vector3<T>,
        actuators: &'a [T],
    ) -> Self {
        let terms = current_in_body(&rotation, &nu, current_ned);
        Self::with_current_terms(t, pose, rotation, nu, terms, actuators)
    }

    /// [`Body::new`] with the current terms `ν_c`, `ν̇_c` in `{b}` given (m/s, m/s²), as
    /// [`Vessel::current_in_body_at`] gives them.
    #[inline]
    pub fn with_current_terms(
        t: T,
        pose: Pose<T>,
        rotation: Matrix3<T>,
        nu: Vector6<T>,
        (nu_c, nu_c_dot): (Vector6<T>, Vector6<T>),
        actuators: &'a [T],
    ) -> Self {
        Self {
            t,
            pose,
            rotation,
            nu,
            nu_c,
            nu_c_dot,
            actuators,
        }
    }

    /// The velocity relative to the water, `ν_r = ν − ν_c` (m/s, rad/s).
    #[inline]
    pub fn nu_r(&self) -> Vector6<T> {
        self.nu - self.nu_c
    }

    /// `η = [x, y, z, φ, θ, ψ]` (m, rad), the Euler angles taken from the quaternion if the
    /// state has one.
    #[inline]
    pub fn eta_euler(&self) -> Vector6<T> {
        self.pose.to_euler_array()
    }
}

/// The current in `{b}` from its velocity `v_cⁿ` in `{n}` (m/s): `ν_c = [Rᵀ v_cⁿ; 0]` and
/// `ν̇_c = [−ω × Rᵀ v_cⁿ; 0]` (m/s, m/s²) for a constant `v_cⁿ`, both zero with no arithmetic when
/// `v_cⁿ = 0` (what [`Body::with_current_velocity`] stores).
#[inline(always)]
pub(crate) fn current_in_body<T: Real>(
    rotation: &Matrix3<T>,
    nu: &Vector6<T>,
    current_ned: &Vector3<T>,
) -> (Vector6<T>, Vector6<T>) {
    if current_ned.iter().all(|v| *v == T::zero()) {
        (Vector6::zeros(), Vector6::zeros())
    } else {
        let v_c = rotation.transpose() * current_ned;
        let omega = Vector3::new(nu[3], nu[4], nu[5]);
        let a_c = -omega.cross(&v_c);
        (
            Vector6::new(v_c.x, v_c.y, v_c.z, T::zero(), T::zero(), T::zero()),
            Vector6::new(a_c.x, a_c.y, a_c.z, T::zero(), T::zero(), T::zero()),
        )
    }
}

/// The generalised forces of the terms of the equations of motion at one state (N, N·m, in
/// `{b}` about the CO), split so that
///
/// ```text
/// M ν̇ + coriolis + damping + restoring = actuator + current_inertia + w
/// ```
///
/// holds term by term (`w` the external force given to the derivative):
///
/// * `coriolis`: `C_RB(ν) ν + C_A(ν_r) ν_r` (or the parametrisation the model's source uses; the
///   Munk moment is part of it unless the source removes it);
/// * `damping`: every dissipative hydrodynamic force on the left-hand side, `D(ν_r) ν_r` with
///   its linear and nonlinear parts, minus the hull lift and cross-flow drag a model adds on the
///   right (so these are in `damping` with the opposite sign);
/// * `restoring`: `g(η)`, gravity and buoyancy;
/// * `actuator`: `τ(x_act, u)`, rudders, fins, propellers and thrusters, or `τ` itself;
/// * `current_inertia`: the inertial force of the current's acceleration that the model moves to
///   the right (`M_A ν̇_c` when `M_RB ν̇ + M_A ν̇_r` is written out, `M ν̇_c` when the model
///   writes `M ν̇_r`); zero without a current.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Forces<T: Real> {
    /// Coriolis and centripetal forces (left-hand side).
    pub coriolis: Vector6<T>,
    /// Damping, lift and cross-flow drag forces (left-hand side).
    pub damping: Vector6<T>,
    /// Restoring forces `g(η)` (left-hand side).
    pub restoring: Vector6<T>,
    /// Actuator forces `τ` (right-hand side).
    pub actuator: Vector6<T>,
    /// The inertial force of the current's acceleration (right-hand side).
    pub current_inertia: Vector6<T>,
}

impl<T: Real> Forces<T> {
    /// All terms zero.
    pub fn zero() -> Self {
        Self {
            coriolis: Vector6::zeros(),
            damping: Vector6::zeros(),
            restoring: Vector6::zeros(),
            actuator: Vector6::zeros(),
            current_inertia: Vector6::zeros(),
        }
    }

    /// The net force `actuator + current_inertia + w − coriolis − damping − restoring`, which
    /// equals `M ν̇`.
    #[inline]
    pub fn net(&self, w: &Vector6<T>) -> Vector6<T> {
        self.actuator + self.current_inertia + w - self.coriolis - self.damping - self.restoring
    }
}

/// A 6-DOF marine craft described by the terms of Fossen's equations of motion
///
/// ```text
/// M ν̇ + C(ν, ν_r) + D(ν_r) + g(η) = τ(x_act, u) + τ_c + w,     ν_r = ν − ν_c
/// ```
///
/// in `{b}` about the CO (SI units), with the terms given as force *vectors* by
/// [`Vessel::forces`] (lift and cross-flow drag are not matrices; see [`Forces`] for the split),
/// the constant inertia `M = M_RB + M_A` by [`Vessel::mass_matrix`], and the actuator dynamics by
/// [`Vessel::actuator_rates`]. Matrices, where a model has them, are optional
/// ([`Vessel::coriolis_matrix`], [`Vessel::damping_matrix`]).
///
/// Every 6-DOF model of [`crate::models`] and [`Craft`](crate::craft::Craft) implements it; the
/// state-space forms `x = [η; ν; x_act]` come from the adapters [`Euler`](super::Euler) and
/// [`Quaternion`](super::Quaternion). The trait is dyn-compatible (`Box<dyn Vessel>` holds any
/// model) and its methods allocate nothing, so a model-based controller (feedback linearisation
/// `τ = M a + C + D + g − τ_c − w`, backstepping, MPC) is written once for every vessel.
///
/// Inputs `u` and actuator states are slices of the lengths in [`Vessel::signature`]; the
/// adapters check them, so an implementation may index them directly.
pub trait Vessel<T: Real = f64> {
    /// Name, inputs and actuator states.
    fn signature(&self) -> VesselSignature;

    /// The constant system inertia matrix `M = M_RB + M_A` about the CO (kg, kg·m, kg·m²).
    fn mass_matrix(&self) -> Matrix6<T>;

    /// `M⁻¹`, computed once when the model is built.
    fn inverse_mass_matrix(&self) -> Matrix6<T>;

    /// The water, gravity and current the craft moves in.
    fn environment(&self) -> &Environment<T>;

    /// Replaces the current (the density and gravity the model was built with stay), so a
    /// harness can change it between steps without rebuilding the model.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] for an invalid current; a borrowed vessel
    /// (`&V`) cannot change and returns [`Error::Unsupported`].
    fn set_current(&mut self, current: Current<T>) -> Result<()>;

    /// The current at time `t` (s) that the state-space forms use to build the [`Body`]. The
    /// default is the environment's constant current; [`TimeVaryingCurrent`] makes it a
    /// function of time.
    fn current_at(&self, t: T) -> Current<T> {
        let _ = t;
        self.environment().current
    }

    /// The limits `(min, max)` this vessel saturates input `i` to (unit of the input; `(−∞, ∞)`
    /// for none), `None` for an index past the inputs. The default reads the signature's
    /// [`InputSpec`]; a vessel whose limits are set at construction overrides it.
    fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
        self.signature().inputs.get(i).map(|s| (s.min, s.max))
    }

    /// The velocity of the current at time `t` (s) in `{n}`,
    /// `v_cⁿ = [V_c cos β_c, V_c sin β_c, w_c]` (m/s), which the state-space forms give the
    /// [`Body`]. The default is `current_at(t).velocity_ned()`; a vessel with a constant current
    /// may return it cached (it must be equal), which saves a sine and a cosine per evaluation.
    #[inline]
    fn current_velocity_at(&self, t: T) -> Vector3<T> {
        self.current_at(t).velocity_ned()
    }

    /// `(ν_c, ν̇_c)` in `{b}` (m/s, m/s²) at time `t` (s) for the craft at `position` (NED, m)
    /// with attitude `rotation` (`{b}` to `{n}`) and velocity `nu`: what the state-space forms
    /// give the [`Body`]. The default is the current of [`Vessel::current_velocity_at`], uniform
    /// in space and constant in `{n}` over the evaluation: `ν_c = [Rᵀ v_cⁿ; 0]`,
    /// `ν̇_c = [−ω × Rᵀ v_cⁿ; 0]`. [`InCurrentField`] evaluates a
    /// [`CurrentField`](crate::current::CurrentField) instead, with its time rate and depth
    /// shear: `ν̇_c = [−S(ω) Rᵀ v_cⁿ + Rᵀ (∂v_cⁿ/∂t + ∂v_cⁿ/∂z ż); 0]`.
    #[inline(always)]
    fn current_in_body_at(
        &self,
        t: T,
        position: &Vector3<T>,
        rotation: &Matrix3<T>,
        nu: &Vector6<T>,
    ) -> (Vector6<T>, Vector6<T>) {
        let _ = position;
        current_in_body(rotation, nu, &self.current_velocity_at(t))
    }

    /// The force terms at `body` under the inputs `u` (see [`Forces`]).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite intermediate force; what the model reports.
    fn forces(&self, body: &Body<'_, T>, u: &[T]) -> Result<Forces<T>>;

    /// The actuator-state rates (servo and shaft dynamics) into `rates` (length of the actuator
    /// states). The default has no actuator states.
    ///
    /// # Errors
    /// What the model reports.
    fn actuator_rates(&self, body: &Body<'_, T>, u: &[T], rates: &mut [T]) -> Result<()> {
        let _ = (body, u, rates);
        Ok(())
    }

    /// The acceleration `ν̇ = M⁻¹ (τ + τ_c + w − C − D − g)` (m/s², rad/s²) from
    /// [`Vessel::forces`]; models override it only to compute the same more cheaply (the tests
    /// check the identity for every model).
    ///
    /// # Errors
    /// As [`Vessel::forces`]; [`Error::NonFinite`] (`"nu_dot"`) for a non-finite result.
    fn acceleration(&self, body: &Body<'_, T>, u: &[T], w: &Vector6<T>) -> Result<Vector6<T>> {
        let f = self.forces(body, u)?;
        let nu_dot = self.inverse_mass_matrix() * f.net(w);
        crate::error::check_finite("nu_dot", nu_dot.iter())?;
        Ok(nu_dot)
    }

    /// The Coriolis–centripetal matrix `C(ν)` (no current), where the model has one.
    fn coriolis_matrix(&self, nu: &Vector6<T>) -> Option<Matrix6<T>> {
        let _ = nu;
        None
    }

    /// The damping matrix `D(ν_r)` (linear plus nonlinear), where the model has one.
    fn damping_matrix(&self, nu_r: &Vector6<T>) -> Option<Matrix6<T>> {
        let _ = nu_r;
        None
    }
}

macro_rules! forward_vessel {
    // The methods that do not concern the current, to the field `$f` (the wrappers that
    // replace the current: `TimeVaryingCurrent`, `InCurrentField`).
    (field $f:ident) => {
        fn signature(&self) -> VesselSignature {
            self.$f.signature()
        }
        fn mass_matrix(&self) -> Matrix6<T> {
            self.$f.mass_matrix()
        }
        fn inverse_mass_matrix(&self) -> Matrix6<T> {
            self.$f.inverse_mass_matrix()
        }
        fn environment(&self) -> &Environment<T> {
            self.$f.environment()
        }
        fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
            self.$f.input_limits(i)
        }
        fn forces(&self, body: &Body<'_, T>, u: &[T]) -> Result<Forces<T>> {
            self.$f.forces(body, u)
        }
        fn actuator_rates(&self, body: &Body<'_, T>, u: &[T], rates: &mut [T]) -> Result<()> {
            self.$f.actuator_rates(body, u, rates)
        }
        fn acceleration(&self, body: &Body<'_, T>, u: &[T], w: &Vector6<T>) -> Result<Vector6<T>> {
            self.$f.acceleration(body, u, w)
        }
        fn coriolis_matrix(&self, nu: &Vector6<T>) -> Option<Matrix6<T>> {
            self.$f.coriolis_matrix(nu)
        }
        fn damping_matrix(&self, nu_r: &Vector6<T>) -> Option<Matrix6<T>> {
            self.$f.damping_matrix(nu_r)
        }
    };
    () => {
        fn signature(&self) -> VesselSignature {
            (**self).signature()
        }
        fn mass_matrix(&self) -> Matrix6<T> {
            (**self).mass_matrix()
        }
        fn inverse_mass_matrix(&self) -> Matrix6<T> {
            (**self).inverse_mass_matrix()
        }
        fn environment(&self) -> &Environment<T> {
            (**self).environment()
        }
        fn current_at(&self, t: T) -> Current<T> {
            (**self).current_at(t)
        }
        fn current_velocity_at(&self, t: T) -> Vector3<T> {
            (**self).current_velocity_at(t)
        }
        #[inline(always)]
        fn current_in_body_at(
            &self,
            t: T,
            position: &Vector3<T>,
            rotation: &Matrix3<T>,
            nu: &Vector6<T>,
        ) -> (Vector6<T>, Vector6<T>) {
            (**self).current_in_body_at(t, position, rotation, nu)
        }
        fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
            (**self).input_limits(i)
        }
        fn forces(&self, body: &Body<'_, T>, u: &[T]) -> Result<Forces<T>> {
            (**self).forces(body, u)
        }
        fn actuator_rates(&self, body: &Body<'_, T>, u: &[T], rates: &mut [T]) -> Result<()> {
            (**self).actuator_rates(body, u, rates)
        }
        fn acceleration(&self, body: &Body<'_, T>, u: &[T], w: &Vector6<T>) -> Result<Vector6<T>> {
            (**self).acceleration(body, u, w)
        }
        fn coriolis_matrix(&self, nu: &Vector6<T>) -> Option<Matrix6<T>> {
            (**self).coriolis_matrix(nu)
        }
        fn damping_matrix(&self, nu_r: &Vector6<T>) -> Option<Matrix6<T>> {
            (**self).damping_matrix(nu_r)
        }
    };
}

impl<T: Real, V: Vessel<T> + ?Sized> Vessel<T> for &V {
    forward_vessel!();
    fn set_current(&mut self, _current: Current<T>) -> Result<()> {
        Err(Error::Unsupported {
            what: "set_current on a borrowed vessel",
        })
    }
}

#[cfg(feature = "alloc")]
impl<T: Real, V: Vessel<T> + ?Sized> Vessel<T> for alloc::boxed::Box<V> {
    forward_vessel!();
    fn set_current(&mut self, current: Current<T>) -> Result<()> {
        (**self).set_current(current)
    }
}

/// The constant inertia of a 6-DOF model about the CO, formed once when the model is built:
/// the rigid-body mass matrix `M_RB`, the added mass `M_A`, the system inertia
/// `M = M_RB + M_A` and its inverse `M⁻¹` (kg, kg·m, kg·m²). Every 6-DOF library model keeps
/// one in its field `inertia`, which `vessel_accessors!` and `relative_velocity_terms!` read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Inertia<T: Real> {
    /// `M_RB` about the CO.
    pub(crate) m_rb: Matrix6<T>,
    /// `M_A` about the CO.
    pub(crate) m_a: Matrix6<T>,
    /// `M = M_RB + M_A`.
    pub(crate) m: Matrix6<T>,
    /// `M⁻¹`.
    pub(crate) m_inv: Matrix6<T>,
}

impl<T: Real> Inertia<T> {
    /// `M = M_RB + M_A` and `M⁻¹`.
    ///
    /// # Errors
    /// [`Error::NotPositiveDefinite`] (`"M"`) if `M` cannot be inverted.
    pub(crate) fn new(m_rb: Matrix6<T>, m_a: Matrix6<T>) -> Result<Self> {
        let m = m_rb + m_a;
        let m_inv = m
            .try_inverse()
            .ok_or(Error::NotPositiveDefinite { name: "M" })?;
        Ok(Self {
            m_rb,
            m_a,
            m,
            m_inv,
        })
    }

    /// [`Inertia::new`] for an `M` that must be positive definite (a Cholesky factor exists).
    ///
    /// # Errors
    /// [`Error::NotPositiveDefinite`] (`"M_RB + M_A"`) if it is not, or cannot be inverted.
    pub(crate) fn positive_definite(m_rb: Matrix6<T>, m_a: Matrix6<T>) -> Result<Self> {
        let m = m_rb + m_a;
        if m.cholesky().is_none() {
            return Err(Error::NotPositiveDefinite { name: "M_RB + M_A" });
        }
        let m_inv = m
            .try_inverse()
            .ok_or(Error::NotPositiveDefinite { name: "M_RB + M_A" })?;
        Ok(Self {
            m_rb,
            m_a,
            m,
            m_inv,
        })
    }

    /// The four matrices on `S`, each element converted by
    /// [`recast`](crate::model::recast) (`M⁻¹` converted, not recomputed).
    pub(crate) fn cast<S: Real>(&self) -> Inertia<S> {
        let c = |a: &Matrix6<T>| a.map(super::recast::<T, S>);
        Inertia {
            m_rb: c(&self.m_rb),
            m_a: c(&self.m_a),
            m: c(&self.m),
            m_inv: c(&self.m_inv),
        }
    }
}

/// Checks a current and stores it in `env` (for [`Vessel::set_current`] implementations).
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite component, [`Error::OutOfRange`] for a negative speed.
pub fn replace_current<T: Real>(env: &mut Environment<T>, current: Current<T>) -> Result<()> {
    let mut e = *env;
    e.current = current;
    e.validate()?;
    *env = e;
    Ok(())
}

/// A vessel in a current field: any [`CurrentField`](crate::current::CurrentField) — a
/// Gauss–Markov record ([`CurrentSeries`](crate::current::CurrentSeries)), a depth profile, a
/// sum — evaluated at the craft's time and position, with the field's time rate and depth shear
/// in `ν̇_c` ([`current_in_body_field`](crate::current::current_in_body_field)). Everything else
/// is the vessel's own. Where no position is known ([`Vessel::current_at`],
/// [`Vessel::current_velocity_at`]) the field is read at the origin of `{n}`.
///
/// # Example
/// ```
/// use marine_core::current::{DepthScaled, PowerLaw};
/// use marine_core::model::{Euler, InCurrentField, Model};
/// use marine_core::models::remus100::Remus100;
/// use marine_core::{Current, Environment};
/// use nalgebra::{SVector, Vector3};
///
/// // A 1/7 power-law tidal current, 0.8 m/s at the surface, in 50 m of water.
/// let tide = DepthScaled {
///     surface: Current { speed: 0.8, direction: 0.0, vertical: 0.0 },
///     law: PowerLaw::tidal(50.0).unwrap(),
/// };
/// let auv = InCurrentField::new(Remus100::new(Environment::default()).unwrap(), tide);
/// let mut x = SVector::<f64, 12>::zeros();
/// x[2] = 40.0; // 40 m deep: a weaker current than at the surface
/// let model = Euler::<_, 12, 3>::new(&auv).unwrap();
/// let xdot = model.derivative(0.0, &x, &Vector3::new(0.0, 0.0, 0.0)).unwrap();
/// assert!(xdot[6].is_finite());
/// ```
#[derive(Debug, Clone)]
pub struct InCurrentField<V, F> {
    vessel: V,
    field: F,
}

impl<V, F> InCurrentField<V, F> {
    /// `vessel` in the current field `field`.
    pub fn new(vessel: V, field: F) -> Self {
        Self { vessel, field }
    }
    /// The vessel.
    pub fn vessel(&self) -> &V {
        &self.vessel
    }
    /// The current field.
    pub fn field(&self) -> &F {
        &self.field
    }
}

impl<T, V, F> Vessel<T> for InCurrentField<V, F>
where
    T: Real,
    V: Vessel<T>,
    F: crate::current::CurrentField<T>,
{
    forward_vessel!(field vessel);
    /// The current comes from the field: a constant one cannot be set.
    fn set_current(&mut self, _current: Current<T>) -> Result<()> {
        Err(Error::Unsupported {
            what: "set_current on a vessel in a current field",
        })
    }
    /// The field at the origin of `{n}`, as `(V_c, β_c, w_c)`.
    fn current_at(&self, t: T) -> Current<T> {
        let v = self.current_velocity_at(t);
        Current {
            speed: (v.x * v.x + v.y * v.y).sqrt(),
            direction: v.y.atan2(v.x),
            vertical: v.z,
        }
    }
    fn current_velocity_at(&self, t: T) -> Vector3<T> {
        self.field.at(t, &Vector3::zeros()).velocity
    }
    #[inline]
    fn current_in_body_at(
        &self,
        t: T,
        position: &Vector3<T>,
        rotation: &Matrix3<T>,
        nu: &Vector6<T>,
    ) -> (Vector6<T>, Vector6<T>) {
        crate::current::current_in_body_field(&self.field, t, position, rotation, nu)
    }
}

/// A library model's [`Environment`] with the velocity of its constant current in `{n}`,
/// `v_cⁿ = [V_c cos β_c, V_c sin β_c, w_c]` (m/s), computed once (at construction and at
/// [`Vessel::set_current`]) instead of at every evaluation: it dereferences to the
/// environment, and `vessel_accessors!` returns the cached `v_cⁿ` from
/// [`Vessel::current_velocity_at`] (bit for bit `current.velocity_ned()`; tested).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ModelEnvironment<T: Real> {
    env: Environment<T>,
    current_ned: Vector3<T>,
}

impl<T: Real> ModelEnvironment<T> {
    /// The cached `v_cⁿ` (m/s).
    #[inline(always)]
    pub(crate) fn current_ned(&self) -> Vector3<T> {
        self.current_ned
    }

    /// [`replace_current`], keeping the cache in step.
    pub(crate) fn replace_current(&mut self, current: Current<T>) -> Result<()> {
        replace_current(&mut self.env, current)?;
        self.current_ned = current.velocity_ned();
        Ok(())
    }
}

impl<T: Real> From<Environment<T>> for ModelEnvironment<T> {
    fn from(env: Environment<T>) -> Self {
        Self {
            env,
            current_ned: env.current.velocity_ned(),
        }
    }
}

impl<T: Real> core::ops::Deref for ModelEnvironment<T> {
    type Target = Environment<T>;
    #[inline(always)]
    fn deref(&self) -> &Environment<T> {
        &self.env
    }
}

/// A vessel in a current that changes with time: `current(t)` gives `V_c`, `β_c` and `w_c` at
/// each evaluation (a tidal cycle, a measured profile), in place of the environment's constant
/// current. Everything else is the vessel's own.
///
/// # Example
/// ```
/// use marine_core::model::{Model, Euler, TimeVaryingCurrent};
/// use marine_core::models::remus100::Remus100;
/// use marine_core::{Current, Environment};
/// use nalgebra::{SVector, Vector3};
///
/// let auv = Remus100::new(Environment::default()).unwrap();
/// // A tidal current towards the east, 0.5 m/s at its peak, period 12.42 h.
/// let tide = TimeVaryingCurrent::new(auv, |t: f64| Current {
///     speed: 0.5 * (2.0 * std::f64::consts::PI * t / 44712.0).sin().abs(),
///     direction: std::f64::consts::FRAC_PI_2,
///     vertical: 0.0,
/// });
/// let model = Euler::<_, 12, 3>::new(tide).unwrap();
/// let x = SVector::<f64, 12>::zeros();
/// let still = model.derivative(0.0, &x, &Vector3::zeros()).unwrap();
/// let flowing = model.derivative(11178.0, &x, &Vector3::zeros()).unwrap();
/// assert_eq!(still[7], 0.0);
/// assert!(flowing[7] > 0.0); // the water drags the AUV at rest towards the east (+v)
/// ```
#[derive(Debug, Clone, Copy)]
pub struct TimeVaryingCurrent<V, F> {
    vessel: V,
    current: F,
}

impl<V, F> TimeVaryingCurrent<V, F> {
    /// `vessel` in the current `current(t)`.
    pub fn new(vessel: V, current: F) -> Self {
        Self { vessel, current }
    }

    /// The vessel.
    pub fn vessel(&self) -> &V {
        &self.vessel
    }
}

impl<T: Real, V: Vessel<T>, F: Fn(T) -> Current<T>> Vessel<T> for TimeVaryingCurrent<V, F> {
    forward_vessel!(field vessel);
    /// The current comes from the function: a constant one cannot be set.
    fn set_current(&mut self, _current: Current<T>) -> Result<()> {
        Err(Error::Unsupported {
            what: "set_current on a vessel whose current is a function of time",
        })
    }
    fn current_at(&self, t: T) -> Current<T> {
        (self.current)(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::{
        npsauv::NpsAuv, osv::Osv, otter::Otter, remus100::Remus100,
        remus100_prestero::Remus100Prestero, torpedo::Torpedo,
    };

    /// The cached `v_cⁿ` of every library model is bit for bit `current.velocity_ned()`, at
    /// construction, after `set_current`, and after a failed `set_current` (which changes
    /// nothing).
    #[test]
    fn cached_current_velocity_is_the_current() {
        fn check<V: Vessel<f64>>(mut v: V) {
            let same = |v: &V| v.current_velocity_at(3.0) == v.current_at(3.0).velocity_ned();
            assert!(same(&v));
            let c = Current {
                speed: 0.7,
                direction: -2.1,
                vertical: 0.05,
            };
            v.set_current(c).unwrap();
            assert!(same(&v));
            assert_eq!(v.current_velocity_at(0.0), c.velocity_ned());
            let bad = Current { speed: -1.0, ..c };
            assert!(v.set_current(bad).is_err());
            assert_eq!(v.current_velocity_at(0.0), c.velocity_ned());
        }
        let env = Environment {
            current: Current {
                speed: 0.3,
                direction: 0.5,
                vertical: 0.0,
            },
            ..Environment::default()
        };
        check(Osv::new(Default::default(), env).unwrap());
        check(Remus100::new(env).unwrap());
        check(Remus100Prestero::new(env).unwrap());
        check(Torpedo::new(env).unwrap());
        check(NpsAuv::new(env).unwrap());
        check(Otter::new(25.0, nalgebra::Vector3::new(0.05, 0.0, -0.35), env).unwrap());
    }

    /// A vessel in a current field: the derivative is the vessel's own at the [`Body`] built
    /// with `current_in_body_field` (rate and shear included), and a uniform constant field
    /// gives the vessel in that constant current.
    #[test]
    fn in_current_field_uses_the_fields_rate_and_shear() {
        use crate::current::{
            CurrentField, CurrentSeries, DepthScaled, PowerLaw, current_in_body_field,
        };
        use crate::model::{Euler, Model};
        use nalgebra::SVector;
        let vessel = Remus100::new(Environment::default()).unwrap();
        // A current that ramps up in time (a two-sample series) and decays with depth.
        let times = [0.0, 10.0];
        let speeds = [0.2, 0.9];
        let dirs = [0.3, 0.5];
        let vert = [0.0, 0.0];
        let series = CurrentSeries::new(&times, &speeds, &dirs, &vert).unwrap();
        let field = DepthScaled {
            surface: series,
            law: PowerLaw::tidal(60.0).unwrap(),
        };
        let in_field = InCurrentField::new(vessel.clone(), field);
        let model = Euler::<_, 12, 3>::new(&in_field).unwrap();
        let x = SVector::<f64, 12>::from_column_slice(&[
            1.0, 2.0, 20.0, 0.05, -0.1, 0.7, 1.4, 0.1, 0.3, 0.01, 0.02, -0.03,
        ]);
        let u = nalgebra::Vector3::new(0.05, -0.02, 100.0);
        let t = 4.0;
        let got = model.derivative(t, &x, &u).unwrap();
        // By hand: the Body with the field's terms, the vessel's own acceleration.
        let theta = Vector3::new(x[3], x[4], x[5]);
        let r = crate::kinematics::euler::rotation(&theta);
        let nu = Vector6::new(x[6], x[7], x[8], x[9], x[10], x[11]);
        let p = Vector3::new(x[0], x[1], x[2]);
        let terms = current_in_body_field(&field, t, &p, &r, &nu);
        assert!(terms.1.norm() > 0.0);
        let s = field.at(t, &p);
        assert!(
            s.rate.norm() > 0.0 && s.shear.norm() > 0.0,
            "the test needs rate and shear"
        );
        let body = Body::with_current_terms(
            t,
            crate::kinematics::pose::Pose {
                position: p,
                attitude: crate::kinematics::pose::Attitude::Euler(theta),
            },
            r,
            nu,
            terms,
            &[],
        );
        let nu_dot = vessel
            .acceleration(&body, u.as_slice(), &Vector6::zeros())
            .unwrap();
        for i in 0..6 {
            assert_eq!(got[6 + i], nu_dot[i]);
        }
        // The rate and shear matter: a frozen field (no rate, no shear) gives another ν̇.
        let frozen = Current {
            speed: (s.velocity.x.powi(2) + s.velocity.y.powi(2)).sqrt(),
            direction: s.velocity.y.atan2(s.velocity.x),
            vertical: s.velocity.z,
        };
        let mut still = vessel.clone();
        still.set_current(frozen).unwrap();
        let plain = still.euler().derivative(t, &x, &u).unwrap();
        assert!((plain - got).norm() > 1e-6);
        // A constant uniform field is the vessel in that current (to rounding).
        let c = Current {
            speed: 0.4,
            direction: 1.0,
            vertical: 0.0,
        };
        let uniform = InCurrentField::new(vessel.clone(), c);
        let mut in_c = vessel.clone();
        in_c.set_current(c).unwrap();
        let a = Euler::<_, 12, 3>::new(&uniform)
            .unwrap()
            .derivative(t, &x, &u)
            .unwrap();
        let b = in_c.euler().derivative(t, &x, &u).unwrap();
        approx::assert_relative_eq!(a, b, epsilon = 1e-12);
        let mut moved = uniform;
        assert!(moved.set_current(c).is_err());
        assert!((moved.current_at(0.0).speed - 0.4).abs() < 1e-15);
    }
}

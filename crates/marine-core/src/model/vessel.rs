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
        let (nu_c, nu_c_dot) = current_in_body(&rotation, &nu, current_ned);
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
    fn signature(&self) -> VesselSignature {
        self.vessel.signature()
    }
    fn mass_matrix(&self) -> Matrix6<T> {
        self.vessel.mass_matrix()
    }
    fn inverse_mass_matrix(&self) -> Matrix6<T> {
        self.vessel.inverse_mass_matrix()
    }
    fn environment(&self) -> &Environment<T> {
        self.vessel.environment()
    }
    /// The current comes from the function: a constant one cannot be set.
    fn set_current(&mut self, _current: Current<T>) -> Result<()> {
        Err(Error::Unsupported {
            what: "set_current on a vessel whose current is a function of time",
        })
    }
    fn current_at(&self, t: T) -> Current<T> {
        (self.current)(t)
    }
    fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
        self.vessel.input_limits(i)
    }
    fn forces(&self, body: &Body<'_, T>, u: &[T]) -> Result<Forces<T>> {
        self.vessel.forces(body, u)
    }
    fn actuator_rates(&self, body: &Body<'_, T>, u: &[T], rates: &mut [T]) -> Result<()> {
        self.vessel.actuator_rates(body, u, rates)
    }
    fn acceleration(&self, body: &Body<'_, T>, u: &[T], w: &Vector6<T>) -> Result<Vector6<T>> {
        self.vessel.acceleration(body, u, w)
    }
    fn coriolis_matrix(&self, nu: &Vector6<T>) -> Option<Matrix6<T>> {
        self.vessel.coriolis_matrix(nu)
    }
    fn damping_matrix(&self, nu_r: &Vector6<T>) -> Option<Matrix6<T>> {
        self.vessel.damping_matrix(nu_r)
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
}

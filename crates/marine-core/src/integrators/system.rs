//! The system being integrated, `ẋ = f(t, x)`, and adapters that make one from a closure or add a
//! quaternion renormalisation.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OVector};

use crate::error::{Error, Result};
use crate::real::Real;

/// A system of ordinary differential equations `ẋ = f(t, x)` with an optional projection of the
/// state onto its manifold.
///
/// `t` is the time (s), `x` the state in whatever units its components have, and the derivative
/// has the units of `x` per second. The state is an nalgebra vector of dimension `D`: a
/// compile-time size (`SVector<T, 13>`, no allocation anywhere) or `Dyn` (`DVector`, for user
/// callbacks of arbitrary length).
///
/// `derivative` takes `&mut self` so that a system may count evaluations or cache work, and
/// returns a `Result` so that a model can report, for example, an Euler-angle singularity instead
/// of a huge number. The trait is object safe: `&mut dyn OdeSystem<f64, Dyn>` works with every
/// integrator.
///
/// # Example
/// ```
/// use marine_core::integrators::{euler, OdeSystem};
/// use marine_core::Result;
/// use nalgebra::{U1, Vector1};
///
/// /// Exponential decay `ẋ = −x / τ` with time constant τ (s).
/// struct Decay { tau: f64 }
///
/// impl OdeSystem<f64, U1> for Decay {
///     fn derivative(&mut self, _t: f64, x: &Vector1<f64>) -> Result<Vector1<f64>> {
///         Ok(-x / self.tau)
///     }
/// }
///
/// let x1 = euler(&mut Decay { tau: 2.0 }, 0.0, &Vector1::new(1.0), 0.1).unwrap();
/// approx::assert_relative_eq!(x1[0], 0.95);
/// ```
pub trait OdeSystem<T: Real, D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    /// The derivative `ẋ = f(t, x)` at time `t` (s).
    ///
    /// # Errors
    /// Whatever the model reports; the integrators pass it on unchanged. For `Dyn` states, a
    /// derivative of the wrong length is reported by the integrator as [`Error::Shape`].
    fn derivative(&mut self, t: T, x: &OVector<T, D>) -> Result<OVector<T, D>>;

    /// Projects a state built by an integrator back onto the system's manifold (for example
    /// `q ← q / |q|` for a unit quaternion). The default does nothing.
    ///
    /// # Errors
    /// Whatever the projection reports (for example a state too short to hold what it projects).
    fn project(&self, x: &mut OVector<T, D>) -> Result<()> {
        let _ = x;
        Ok(())
    }

    /// The derivative as far as semi-implicit Euler needs it for the position update: only the
    /// leading "position" components of the result are used. The default evaluates the full
    /// [`OdeSystem::derivative`]; a vessel model overrides it with the kinematics `η̇ = J(η) ν`
    /// alone, which saves one evaluation of the dynamics per step.
    ///
    /// # Errors
    /// As [`OdeSystem::derivative`].
    fn position_derivative(&mut self, t: T, x: &OVector<T, D>) -> Result<OVector<T, D>> {
        self.derivative(t, x)
    }

    /// One whole [`semi_implicit_euler`](super::semi_implicit_euler) step from `(t, x)` with step
    /// `h` (s) and `n_pos` positions, for a system that can take it with less work than
    /// [`OdeSystem::derivative`] followed by [`OdeSystem::position_derivative`] (a vessel in
    /// Euler angles evaluates `R(Θ)` and `T(Θ)` once: `η` is the same in both evaluations).
    /// `None`, the default, means "take the generic step". A system that returns `Some` must
    /// return what the generic step returns (the tests of the library models check it to the
    /// last bit); the integrator still checks the arguments before and the result after.
    ///
    /// # Errors
    /// As [`OdeSystem::derivative`].
    fn semi_implicit_euler_step(
        &mut self,
        t: T,
        x: &OVector<T, D>,
        h: T,
        n_pos: usize,
    ) -> Option<Result<OVector<T, D>>> {
        let _ = (t, x, h, n_pos);
        None
    }
}

impl<T: Real, D: Dim, S: OdeSystem<T, D> + ?Sized> OdeSystem<T, D> for &mut S
where
    DefaultAllocator: Allocator<D>,
{
    #[inline]
    fn derivative(&mut self, t: T, x: &OVector<T, D>) -> Result<OVector<T, D>> {
        (**self).derivative(t, x)
    }

    #[inline]
    fn project(&self, x: &mut OVector<T, D>) -> Result<()> {
        (**self).project(x)
    }

    #[inline]
    fn position_derivative(&mut self, t: T, x: &OVector<T, D>) -> Result<OVector<T, D>> {
        (**self).position_derivative(t, x)
    }

    #[inline]
    fn semi_implicit_euler_step(
        &mut self,
        t: T,
        x: &OVector<T, D>,
        h: T,
        n_pos: usize,
    ) -> Option<Result<OVector<T, D>>> {
        (**self).semi_implicit_euler_step(t, x, h, n_pos)
    }
}

/// A closure `f(t, x) → ẋ` used as an [`OdeSystem`] without projection.
///
/// # Example
/// ```
/// use marine_core::integrators::{heun, FnSystem};
/// use nalgebra::Vector1;
/// // ẋ = 2t, x(0) = 0, so x(t) = t²; Heun is exact for a linear-in-t derivative.
/// let mut sys = FnSystem(|t: f64, _x: &Vector1<f64>| Vector1::new(2.0 * t));
/// let x = heun(&mut sys, 0.0, &Vector1::new(0.0), 0.5).unwrap();
/// approx::assert_relative_eq!(x[0], 0.25);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct FnSystem<F>(pub F);

impl<T, D, F> OdeSystem<T, D> for FnSystem<F>
where
    T: Real,
    D: Dim,
    F: FnMut(T, &OVector<T, D>) -> OVector<T, D>,
    DefaultAllocator: Allocator<D>,
{
    #[inline]
    fn derivative(&mut self, t: T, x: &OVector<T, D>) -> Result<OVector<T, D>> {
        Ok((self.0)(t, x))
    }
}

/// A fallible closure `f(t, x) → Result<ẋ>` used as an [`OdeSystem`] without projection: the
/// first error it returns stops the integration and is passed on unchanged.
///
/// # Example
/// ```
/// use marine_core::integrators::{rk4, TryFnSystem};
/// use marine_core::kinematics::euler;
/// use nalgebra::{Vector3, Vector6};
/// // Euler-angle kinematics Θ̇ = T(Θ) ω at θ = 90°: the singularity is reported, not integrated.
/// let omega = Vector3::new(0.0, 0.1, 0.0);
/// let mut sys = TryFnSystem(|_t: f64, th: &Vector3<f64>| Ok(euler::transformation(th)? * omega));
/// let theta = Vector3::new(0.0, core::f64::consts::FRAC_PI_2, 0.0);
/// assert!(rk4(&mut sys, 0.0, &theta, 0.1).is_err());
/// ```
#[derive(Debug, Clone, Copy)]
pub struct TryFnSystem<F>(pub F);

impl<T, D, F> OdeSystem<T, D> for TryFnSystem<F>
where
    T: Real,
    D: Dim,
    F: FnMut(T, &OVector<T, D>) -> Result<OVector<T, D>>,
    DefaultAllocator: Allocator<D>,
{
    #[inline]
    fn derivative(&mut self, t: T, x: &OVector<T, D>) -> Result<OVector<T, D>> {
        (self.0)(t, x)
    }
}

/// Adds the renormalisation of a unit quaternion to a system: [`OdeSystem::project`] first runs
/// the inner system's projection, then replaces the four components `x[index..index + 4]`
/// (`q = [η, ε₁, ε₂, ε₃]`, scalar first) by `q / |q|`.
///
/// For the 13-state quaternion vessel state `[x y z η ε₁ ε₂ ε₃ u v w p q r]` the quaternion is at
/// [`QuaternionNormalized::VESSEL_INDEX`] = 3. Integrating `q̇ = T(q) ω` with any Runge–Kutta
/// method leaves `|q|` drifting by the local truncation error every step; renormalising each
/// combined stage keeps `|q| = 1` to round-off without changing the order of the method. The sign
/// of `q` is left alone (no `η ≥ 0` flip), so the trajectory stays continuous.
///
/// # Example
/// ```
/// use marine_core::integrators::{rk4, FnSystem, QuaternionNormalized};
/// use marine_core::kinematics::quaternion;
/// use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector4};
///
/// // q̇ = T(q) ω for a constant body rate ω (rad/s).
/// let w = Vector3::new(0.1, -0.2, 0.3);
/// let f = move |_t: f64, q: &Vector4<f64>| {
///     let q = UnitQuaternion::new_unchecked(Quaternion::new(q[0], q[1], q[2], q[3]));
///     quaternion::derivative(&q, &w)
/// };
/// let mut sys = QuaternionNormalized::new(FnSystem(f), 0);
/// let mut q = Vector4::new(1.0, 0.0, 0.0, 0.0);
/// for k in 0..1000 {
///     q = rk4(&mut sys, k as f64, &q, 1.0).unwrap();  // deliberately large steps
/// }
/// approx::assert_relative_eq!(q.norm(), 1.0, epsilon = 1e-14);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct QuaternionNormalized<S> {
    /// The system whose state holds the quaternion.
    pub system: S,
    /// The index of the scalar part `η` of the quaternion in the state.
    pub index: usize,
}

impl<S> QuaternionNormalized<S> {
    /// The index of the quaternion in the 13-state vessel state `[x y z η ε₁ ε₂ ε₃ u v w p q r]`.
    pub const VESSEL_INDEX: usize = 3;

    /// Wraps `system`, renormalising the quaternion `x[index..index + 4]`.
    ///
    /// The index is checked against the state length when the state is projected (a state shorter
    /// than `index + 4` gives [`Error::Shape`]).
    pub const fn new(system: S, index: usize) -> Self {
        Self { system, index }
    }

    /// Wraps the system of a 13-state vessel, whose quaternion is at index 3.
    pub const fn vessel(system: S) -> Self {
        Self::new(system, Self::VESSEL_INDEX)
    }
}

impl<T, D, S> OdeSystem<T, D> for QuaternionNormalized<S>
where
    T: Real,
    D: Dim,
    S: OdeSystem<T, D>,
    DefaultAllocator: Allocator<D>,
{
    #[inline]
    fn derivative(&mut self, t: T, x: &OVector<T, D>) -> Result<OVector<T, D>> {
        self.system.derivative(t, x)
    }

    #[inline]
    fn position_derivative(&mut self, t: T, x: &OVector<T, D>) -> Result<OVector<T, D>> {
        self.system.position_derivative(t, x)
    }

    fn project(&self, x: &mut OVector<T, D>) -> Result<()> {
        self.system.project(x)?;
        let n = x.len();
        if self.index > n || n - self.index < 4 {
            return Err(Error::Shape {
                name: "x",
                expected: self.index.saturating_add(4),
                got: n,
            });
        }
        // In bounds: checked above.
        let mut q = x.fixed_rows_mut::<4>(self.index);
        let inv_norm = T::one() / q.norm();
        q *= inv_norm;
        Ok(())
    }
}

//! The state-space forms of a [`Vessel`]: `x = [η; ν; x_act]` with zyx Euler angles or a unit
//! quaternion, and the vessel kinematics `η̇ = J(η) ν`, written once for every 6-DOF model.

use nalgebra::{SVector, Vector3, Vector4, Vector6};

use super::signature::{EULER_STATES, QUATERNION_STATES, Signature};
use super::vessel::{Body, Vessel};
use super::{AttitudeForm, Model};
use crate::error::{Error, Result, check_finite};
use crate::kinematics::pose::{Attitude, Pose};
use crate::kinematics::{euler, quaternion};
use crate::real::Real;

/// The [`Signature`] of the state-space form `form` of `vessel`.
pub fn form_signature<T: Real, V: Vessel<T> + ?Sized>(vessel: &V, form: AttitudeForm) -> Signature {
    let s = vessel.signature();
    let (head, positions): (&'static [_], usize) = match form {
        AttitudeForm::Euler => (&EULER_STATES, 6),
        AttitudeForm::Quaternion => (&QUATERNION_STATES, 7),
    };
    Signature {
        name: s.name,
        attitude: Some(form),
        head,
        tail: s.actuator_states,
        inputs: s.inputs,
        positions,
    }
}

/// Checks that `NX` states and `NU` inputs fit the form `form` of `vessel`.
///
/// # Errors
/// [`Error::Shape`] (`"x"` or `"u"`).
pub fn check_form<T: Real, V: Vessel<T> + ?Sized, const NX: usize, const NU: usize>(
    vessel: &V,
    form: AttitudeForm,
) -> Result<()> {
    let s = vessel.signature();
    let nx = form.pose_len() + 6 + s.actuator_states.len();
    if NX != nx {
        return Err(Error::Shape {
            name: "x",
            expected: nx,
            got: NX,
        });
    }
    if NU != s.inputs.len() {
        return Err(Error::Shape {
            name: "u",
            expected: s.inputs.len(),
            got: NU,
        });
    }
    Ok(())
}

/// `ẋ = [η̇; ν̇; ẋ_act]` of the vessel in the form `form` under the external force `w` (N, N·m in
/// `{b}`): the kinematics `η̇ = [R(Θ) v; T(Θ) ω]` (from one set of sines) or `[R(q) v; T(q) ω]`,
/// `ν̇` from [`Vessel::acceleration`] and the actuator rates from [`Vessel::actuator_rates`].
///
/// # Errors
/// [`Error::Shape`] if `NX`, `NU` do not fit the vessel; [`Error::NonFinite`] for a non-finite
/// `x`, `u` or `w`; [`Error::EulerSingularity`]; [`Error::NotUnitQuaternion`]; what the vessel
/// reports.
pub fn vessel_derivative<T, V, const NX: usize, const NU: usize>(
    vessel: &V,
    form: AttitudeForm,
    t: T,
    x: &SVector<T, NX>,
    u: &SVector<T, NU>,
    w: &Vector6<T>,
) -> Result<SVector<T, NX>>
where
    T: Real,
    V: Vessel<T> + ?Sized,
{
    check_form::<T, V, NX, NU>(vessel, form)?;
    vessel_derivative_sized(vessel, form, t, x, u, w)
}

/// [`vessel_derivative`] for sizes already known to fit (checked at compile time by
/// `vessel_forms!`).
#[inline]
pub(crate) fn vessel_derivative_sized<T, V, const NX: usize, const NU: usize>(
    vessel: &V,
    form: AttitudeForm,
    t: T,
    x: &SVector<T, NX>,
    u: &SVector<T, NU>,
    w: &Vector6<T>,
) -> Result<SVector<T, NX>>
where
    T: Real,
    V: Vessel<T> + ?Sized,
{
    let mut xdot = SVector::<T, NX>::zeros();
    derivative_unchecked(
        vessel,
        form,
        t,
        x.as_slice(),
        u.as_slice(),
        w,
        xdot.as_mut_slice(),
    )?;
    Ok(xdot)
}

/// [`vessel_derivative`] on slices of run-time length, for a vessel whose sizes are known only
/// at run time (`Box<dyn Vessel>`): writes `ẋ` into `xdot`.
///
/// # Errors
/// [`Error::Shape`] if `x`, `u` or `xdot` do not fit the vessel's form; as
/// [`vessel_derivative`] otherwise.
pub fn vessel_derivative_into<T, V>(
    vessel: &V,
    form: AttitudeForm,
    t: T,
    x: &[T],
    u: &[T],
    w: &Vector6<T>,
    xdot: &mut [T],
) -> Result<()>
where
    T: Real,
    V: Vessel<T> + ?Sized,
{
    let s = vessel.signature();
    let nx = form.pose_len() + 6 + s.actuator_states.len();
    for (name, expected, got) in [
        ("x", nx, x.len()),
        ("u", s.inputs.len(), u.len()),
        ("xdot", nx, xdot.len()),
    ] {
        if expected != got {
            return Err(Error::Shape {
                name,
                expected,
                got,
            });
        }
    }
    xdot.iter_mut().for_each(|v| *v = T::zero());
    derivative_unchecked(vessel, form, t, x, u, w, xdot)
}

/// The derivative with the sizes already checked; `xdot` is zero on entry.
#[inline(always)]
fn derivative_unchecked<T: Real, V: Vessel<T> + ?Sized>(
    vessel: &V,
    form: AttitudeForm,
    t: T,
    x: &[T],
    u: &[T],
    w: &Vector6<T>,
    xdot: &mut [T],
) -> Result<()> {
    check_finite("x", x.iter())?;
    check_finite("u", u.iter())?;
    check_finite("w", w.iter())?;
    let k = form.pose_len();
    let position = Vector3::new(x[0], x[1], x[2]);
    let nu = Vector6::new(x[k], x[k + 1], x[k + 2], x[k + 3], x[k + 4], x[k + 5]);
    let (attitude, rotation) = pose_rate_into(form, x, &nu, xdot)?;
    let current = vessel.current_in_body_at(t, &position, &rotation, &nu);
    let body = Body::with_current_terms(
        t,
        Pose { position, attitude },
        rotation,
        nu,
        current,
        &x[k + 6..],
    );
    let nu_dot = vessel.acceleration(&body, u, w)?;
    vessel.actuator_rates(&body, u, &mut xdot[k + 6..])?;
    xdot[k..k + 6].copy_from_slice(nu_dot.as_slice());
    Ok(())
}

/// One semi-implicit Euler step of a vessel in the Euler form ([`Model::semi_implicit_euler_step`]):
///
/// ```text
/// ν⁺ = ν + h ν̇(t, η, ν),  x_act⁺ = x_act + h ẋ_act,  η⁺ = η + h J(η) ν⁺
/// ```
///
/// with `R(Θ)` and `T(Θ)` evaluated once (the generic step evaluates them in the derivative and
/// again in the position rate, at the same `Θ`). Bit for bit the generic step: the same
/// operations in the same order.
#[inline]
pub(crate) fn vessel_semi_implicit_euler_sized<T, V, const NX: usize, const NU: usize>(
    vessel: &V,
    t: T,
    x: &SVector<T, NX>,
    u: &SVector<T, NU>,
    w: &Vector6<T>,
    h: T,
) -> Result<SVector<T, NX>>
where
    T: Real,
    V: Vessel<T> + ?Sized,
{
    let (x, u) = (x.as_slice(), u.as_slice());
    check_finite("x", x.iter())?;
    check_finite("u", u.iter())?;
    check_finite("w", w.iter())?;
    let position = Vector3::new(x[0], x[1], x[2]);
    let theta = Vector3::new(x[3], x[4], x[5]);
    let nu = Vector6::new(x[6], x[7], x[8], x[9], x[10], x[11]);
    let (r, tr) = euler::rotation_and_transformation(&theta)?;
    let current = vessel.current_in_body_at(t, &position, &r, &nu);
    let body = Body::with_current_terms(
        t,
        Pose {
            position,
            attitude: Attitude::Euler(theta),
        },
        r,
        nu,
        current,
        &x[12..],
    );
    let nu_dot = vessel.acceleration(&body, u, w)?;
    let mut k = SVector::<T, NX>::zeros();
    vessel.actuator_rates(&body, u, &mut k.as_mut_slice()[12..])?;
    k.as_mut_slice()[6..12].copy_from_slice(nu_dot.as_slice());
    let mut x1 = SVector::<T, NX>::from_column_slice(x);
    x1.rows_mut(6, NX - 6).axpy(h, &k.rows(6, NX - 6), T::one());
    let nu1 = Vector6::new(x1[6], x1[7], x1[8], x1[9], x1[10], x1[11]);
    let eta_dot = euler::eta_dot_from(&r, &tr, &nu1);
    x1.fixed_rows_mut::<6>(0).axpy(h, &eta_dot, T::one());
    Ok(x1)
}

/// Writes `η̇` into the first pose entries of `xdot` and returns the attitude and `R`.
#[inline(always)]
pub(crate) fn pose_rate_into<T: Real>(
    form: AttitudeForm,
    x: &[T],
    nu: &Vector6<T>,
    xdot: &mut [T],
) -> Result<(Attitude<T>, nalgebra::Matrix3<T>)> {
    match form {
        AttitudeForm::Euler => {
            let theta = Vector3::new(x[3], x[4], x[5]);
            let (r, t) = euler::rotation_and_transformation(&theta)?;
            xdot[..6].copy_from_slice(euler::eta_dot_from(&r, &t, nu).as_slice());
            Ok((Attitude::Euler(theta), r))
        }
        AttitudeForm::Quaternion => {
            let q = quaternion::from_array(&Vector4::new(x[3], x[4], x[5], x[6]))?;
            let r = quaternion::rotation(&q);
            let v = Vector3::new(nu[0], nu[1], nu[2]);
            let omega = Vector3::new(nu[3], nu[4], nu[5]);
            xdot[..3].copy_from_slice((r * v).as_slice());
            xdot[3..7].copy_from_slice(quaternion::derivative(&q, &omega).as_slice());
            Ok((Attitude::Quaternion(q), r))
        }
    }
}

/// The [`Body`] of the vessel state `x = [η; ν; x_act]` in the form `form` at time `t` (s) in
/// the current `current`: what a model-based controller evaluates the terms of [`Vessel`] at.
///
/// # Errors
/// [`Error::Shape`] if `x` cannot hold `[η; ν]`; [`Error::NonFinite`];
/// [`Error::NotUnitQuaternion`].
pub fn body_from_state<'a, T: Real>(
    form: AttitudeForm,
    t: T,
    x: &'a [T],
    current: &crate::environment::Current<T>,
) -> Result<Body<'a, T>> {
    let k = form.pose_len();
    if x.len() < k + 6 {
        return Err(Error::Shape {
            name: "x",
            expected: k + 6,
            got: x.len(),
        });
    }
    check_finite("x", x.iter())?;
    let position = Vector3::new(x[0], x[1], x[2]);
    let nu = Vector6::new(x[k], x[k + 1], x[k + 2], x[k + 3], x[k + 4], x[k + 5]);
    let (attitude, rotation) = match form {
        AttitudeForm::Euler => {
            let theta = Vector3::new(x[3], x[4], x[5]);
            (Attitude::Euler(theta), euler::rotation(&theta))
        }
        AttitudeForm::Quaternion => {
            let q = quaternion::from_array(&Vector4::new(x[3], x[4], x[5], x[6]))?;
            (Attitude::Quaternion(q), quaternion::rotation(&q))
        }
    };
    Ok(Body::new(
        t,
        Pose { position, attitude },
        rotation,
        nu,
        current,
        &x[k + 6..],
    ))
}

/// The kinematic part `[η̇; 0]` of a vessel state in the form `form` (m/s, rad/s), for
/// semi-implicit Euler ([`Model::position_rate`]); the other components are zero.
///
/// # Errors
/// [`Error::Shape`] if `NX` cannot hold `[η; ν]`; [`Error::NonFinite`];
/// [`Error::EulerSingularity`]; [`Error::NotUnitQuaternion`].
pub fn pose_rate<T: Real, const NX: usize>(
    form: AttitudeForm,
    x: &SVector<T, NX>,
) -> Result<SVector<T, NX>> {
    let k = form.pose_len();
    if NX < k + 6 {
        return Err(Error::Shape {
            name: "x",
            expected: k + 6,
            got: NX,
        });
    }
    check_finite("x", x.iter())?;
    let nu = Vector6::new(x[k], x[k + 1], x[k + 2], x[k + 3], x[k + 4], x[k + 5]);
    let mut xdot = SVector::<T, NX>::zeros();
    pose_rate_into(form, x.as_slice(), &nu, xdot.as_mut_slice())?;
    Ok(xdot)
}

macro_rules! form_adapter {
    ($(#[$doc:meta])* $name:ident, $form:expr) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct $name<V, const NX: usize, const NU: usize> {
            vessel: V,
        }

        impl<V, const NX: usize, const NU: usize> $name<V, NX, NU> {
            /// The form of `vessel`, checking that `NX` and `NU` fit it.
            ///
            /// # Errors
            /// [`Error::Shape`] (`"x"` or `"u"`).
            pub fn new<T: Real>(vessel: V) -> Result<Self>
            where
                V: Vessel<T>,
            {
                check_form::<T, V, NX, NU>(&vessel, $form)?;
                Ok(Self { vessel })
            }

            /// The form of `vessel` without the size check (the derivative checks it).
            pub const fn new_unchecked(vessel: V) -> Self {
                Self { vessel }
            }

            /// The vessel.
            pub fn vessel(&self) -> &V {
                &self.vessel
            }

            /// The vessel, mutably (to change its current between steps).
            pub fn vessel_mut(&mut self) -> &mut V {
                &mut self.vessel
            }

            /// The vessel back.
            pub fn into_inner(self) -> V {
                self.vessel
            }
        }

        impl<T, V, const NX: usize, const NU: usize> Model<T, NX, NU> for $name<V, NX, NU>
        where
            T: Real,
            V: Vessel<T>,
        {
            #[inline]
            fn derivative(&self, t: T, x: &SVector<T, NX>, u: &SVector<T, NU>) -> Result<SVector<T, NX>> {
                vessel_derivative(&self.vessel, $form, t, x, u, &Vector6::zeros())
            }

            #[inline]
            fn derivative_forced(
                &self,
                t: T,
                x: &SVector<T, NX>,
                u: &SVector<T, NU>,
                w: &Vector6<T>,
            ) -> Result<SVector<T, NX>> {
                vessel_derivative(&self.vessel, $form, t, x, u, w)
            }

            #[inline]
            fn position_rate(&self, _t: T, x: &SVector<T, NX>, _u: &SVector<T, NU>) -> Result<SVector<T, NX>> {
                pose_rate($form, x)
            }

            #[inline]
            fn semi_implicit_euler_step(
                &self,
                t: T,
                x: &SVector<T, NX>,
                u: &SVector<T, NU>,
                w: Option<&Vector6<T>>,
                h: T,
            ) -> Option<Result<SVector<T, NX>>> {
                match $form {
                    // The sizes are checked here as the derivative checks them.
                    AttitudeForm::Euler => Some(check_form::<T, V, NX, NU>(&self.vessel, $form).and_then(|()| {
                        vessel_semi_implicit_euler_sized(&self.vessel, t, x, u, w.unwrap_or(&Vector6::zeros()), h)
                    })),
                    AttitudeForm::Quaternion => None,
                }
            }

            fn signature(&self) -> Signature {
                form_signature(&self.vessel, $form)
            }

            fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
                self.vessel.input_limits(i)
            }

            fn quaternion_index(&self) -> Option<usize> {
                match $form {
                    AttitudeForm::Euler => None,
                    AttitudeForm::Quaternion => Some(3),
                }
            }

            fn position_len(&self) -> usize {
                $form.pose_len()
            }
        }
    };
}

form_adapter!(
    /// A [`Vessel`] as the state-space model `ẋ = f(t, x, u)` with zyx Euler angles,
    /// `x = [x, y, z, φ, θ, ψ, u, v, w, p, q, r, x_act…]` (`NX = 12 + actuator states`). Any
    /// vessel, including `&V` and `Box<dyn Vessel>`, turns into one; the library models give
    /// `model.euler()`.
    ///
    /// # Example
    /// ```
    /// use marine_core::model::{Euler, Model, Vessel};
    /// use marine_core::models::remus100::Remus100;
    /// use marine_core::Environment;
    /// use nalgebra::{SVector, Vector3};
    ///
    /// let boxed: Box<dyn Vessel> = Box::new(Remus100::new(Environment::default()).unwrap());
    /// let model = Euler::<_, 12, 3>::new(boxed).unwrap();
    /// let mut x = SVector::<f64, 12>::zeros();
    /// x[6] = 1.5;
    /// let xdot = model.derivative(0.0, &x, &Vector3::zeros()).unwrap();
    /// assert!(xdot[6] < 0.0); // no thrust: the AUV slows down
    /// assert!(Euler::<_, 13, 3>::new(model.into_inner()).is_err()); // 13 states is the other form
    /// ```
    Euler,
    AttitudeForm::Euler
);

form_adapter!(
    /// A [`Vessel`] as the state-space model `ẋ = f(t, x, u)` with a unit quaternion (scalar
    /// first) at index 3, `x = [x, y, z, η, ε₁, ε₂, ε₃, u, v, w, p, q, r, x_act…]`
    /// (`NX = 13 + actuator states`); the integrators renormalise the quaternion after each
    /// stage. The library models give `model.quaternion()`.
    Quaternion,
    AttitudeForm::Quaternion
);

/// Implements the two state-space forms of a 6-DOF model type `$ty<T>` (a [`Vessel`]) directly
/// on the type (so `simulate(&model, …)` needs no adapter), and the views `euler()` and
/// `quaternion()` that need no turbofish. `$ne`/`$nq` are the state counts of the Euler and
/// quaternion forms, `$nu` the input count; they are checked against the signature at compile
/// time by `$sig` (the model's `VesselSignature` constant).
macro_rules! vessel_forms {
    ($ty:ident, $sig:expr, inputs = $nu:literal, euler = $ne:literal, quaternion = $nq:literal) => {
        $crate::model::vessel_forms!(
            $ty, $sig, inputs = $nu, euler = $ne, quaternion = $nq,
            derivative = $crate::model::vessel_derivative_sized
        );
    };
    // `derivative = f`: a function with the signature of `vessel_derivative_sized` that the
    // model supplies for its derivative (bit for bit the shared one; `Craft` uses it to skip the
    // `Body` round trip through memory).
    (
        $ty:ident, $sig:expr, inputs = $nu:literal, euler = $ne:literal, quaternion = $nq:literal,
        derivative = $deriv:path
    ) => {
        const _: () = {
            assert!($sig.inputs.len() == $nu);
            assert!($sig.actuator_states.len() + 12 == $ne);
            assert!($sig.actuator_states.len() + 13 == $nq);
        };

        $crate::model::vessel_forms!(@form $ty, $ne, $nu, Euler, None, 6, $deriv);
        $crate::model::vessel_forms!(@form $ty, $nq, $nu, Quaternion, Some(3), 7, $deriv);

        impl<T: $crate::real::Real> $ty<T> {
            /// The model as the state-space model with Euler angles,
            #[doc = concat!("`x = [η; ν; x_act]` (", stringify!($ne), " states, ", stringify!($nu), " inputs).")]
            pub fn euler(&self) -> $crate::model::Euler<&Self, $ne, $nu> {
                $crate::model::Euler::new_unchecked(self)
            }

            /// The model as the state-space model with a unit quaternion,
            #[doc = concat!("`x = [p; q; ν; x_act]` (", stringify!($nq), " states, ", stringify!($nu), " inputs).")]
            pub fn quaternion(&self) -> $crate::model::Quaternion<&Self, $nq, $nu> {
                $crate::model::Quaternion::new_unchecked(self)
            }
        }
    };
    (@form $ty:ident, $nx:literal, $nu:literal, $form:ident, $quaternion:expr, $positions:literal, $deriv:path) => {
        impl<T: $crate::real::Real> $crate::model::Model<T, $nx, $nu> for $ty<T> {
            #[inline]
            fn derivative(
                &self,
                t: T,
                x: &nalgebra::SVector<T, $nx>,
                u: &nalgebra::SVector<T, $nu>,
            ) -> $crate::error::Result<nalgebra::SVector<T, $nx>> {
                $deriv(
                    self,
                    $crate::model::AttitudeForm::$form,
                    t,
                    x,
                    u,
                    &nalgebra::Vector6::zeros(),
                )
            }

            #[inline]
            fn derivative_forced(
                &self,
                t: T,
                x: &nalgebra::SVector<T, $nx>,
                u: &nalgebra::SVector<T, $nu>,
                w: &nalgebra::Vector6<T>,
            ) -> $crate::error::Result<nalgebra::SVector<T, $nx>> {
                $deriv(
                    self,
                    $crate::model::AttitudeForm::$form,
                    t,
                    x,
                    u,
                    w,
                )
            }

            #[inline]
            fn position_rate(
                &self,
                _t: T,
                x: &nalgebra::SVector<T, $nx>,
                _u: &nalgebra::SVector<T, $nu>,
            ) -> $crate::error::Result<nalgebra::SVector<T, $nx>> {
                $crate::model::pose_rate($crate::model::AttitudeForm::$form, x)
            }

            /// The Euler form shares `R(Θ)`, `T(Θ)` between the two evaluations; the
            /// quaternion form takes the generic step (its projection between them).
            #[inline]
            fn semi_implicit_euler_step(
                &self,
                t: T,
                x: &nalgebra::SVector<T, $nx>,
                u: &nalgebra::SVector<T, $nu>,
                w: Option<&nalgebra::Vector6<T>>,
                h: T,
            ) -> Option<$crate::error::Result<nalgebra::SVector<T, $nx>>> {
                match $crate::model::AttitudeForm::$form {
                    $crate::model::AttitudeForm::Euler => {
                        Some($crate::model::vessel_semi_implicit_euler_sized(
                            self,
                            t,
                            x,
                            u,
                            w.unwrap_or(&nalgebra::Vector6::zeros()),
                            h,
                        ))
                    }
                    $crate::model::AttitudeForm::Quaternion => None,
                }
            }

            fn signature(&self) -> $crate::model::Signature {
                $crate::model::form_signature(self, $crate::model::AttitudeForm::$form)
            }

            fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
                <Self as $crate::model::Vessel<T>>::input_limits(self, i)
            }

            fn quaternion_index(&self) -> Option<usize> {
                $quaternion
            }

            fn position_len(&self) -> usize {
                $positions
            }
        }
    };
}

pub(crate) use vessel_forms;

/// The five accessor methods of a [`Vessel`] impl for a model that stores its signature in a
/// constant, its [`Inertia`](super::Inertia) in the field `inertia` and the environment in the
/// field `env`, a `ModelEnvironment` (every 6-DOF library model): `signature`, `mass_matrix`,
/// `inverse_mass_matrix`, `environment`, `set_current`, `current_velocity_at` (the cached
/// `v_cⁿ`).
///
/// `vessel_accessors!(inherent: name, …)` writes instead the inherent getters of the same
/// fields, documented once here, for the names listed (each may carry more doc lines before
/// it): `environment` (`&self.env`), `mass_matrix` (`M = M_RB + M_A` of `self.inertia`),
/// `rigid_body_mass_matrix` (its `M_RB`), `added_mass_matrix` (its `M_A`), `weight`
/// (`self.hull.weight`, `W = m g`), `damping_matrix` (`&self.d`) and `restoring_matrix`
/// (`&self.g`). They return references where the [`Vessel`] methods of the same names return
/// values, and take precedence over them in method calls.
macro_rules! vessel_accessors {
    (inherent: $($(#[$doc:meta])* $name:ident),+ $(,)?) => {
        $($crate::model::vessel_accessors!(@getter $(#[$doc])* $name);)+
    };
    (@getter $(#[$doc:meta])* environment) => {
        /// The environment (density, gravity, viscosity, depth, current) the model was built with.
        $(#[$doc])*
        pub fn environment(&self) -> &$crate::Environment<T> {
            &self.env
        }
    };
    (@getter $(#[$doc:meta])* mass_matrix) => {
        /// The constant system inertia matrix `M = M_RB + M_A` about the CO (kg, kg·m, kg·m²).
        $(#[$doc])*
        pub fn mass_matrix(&self) -> &nalgebra::Matrix6<T> {
            &self.inertia.m
        }
    };
    (@getter $(#[$doc:meta])* rigid_body_mass_matrix) => {
        /// The rigid-body mass matrix `M_RB` about the CO (kg, kg·m, kg·m²).
        $(#[$doc])*
        pub fn rigid_body_mass_matrix(&self) -> &nalgebra::Matrix6<T> {
            &self.inertia.m_rb
        }
    };
    (@getter $(#[$doc:meta])* added_mass_matrix) => {
        /// The added-mass matrix `M_A = −[X_u̇ … ; … ; N_ṙ]` about the CO (kg, kg·m, kg·m²).
        $(#[$doc])*
        pub fn added_mass_matrix(&self) -> &nalgebra::Matrix6<T> {
            &self.inertia.m_a
        }
    };
    (@getter $(#[$doc:meta])* weight) => {
        /// The weight `W = m g` (N) of the hull; the vehicle is neutrally buoyant, `B = W`.
        $(#[$doc])*
        pub fn weight(&self) -> T {
            self.hull.weight
        }
    };
    (@getter $(#[$doc:meta])* damping_matrix) => {
        /// The linear damping matrix `D` about the CO (kg/s, kg·m/s, kg·m²/s).
        $(#[$doc])*
        pub fn damping_matrix(&self) -> &nalgebra::Matrix6<T> {
            &self.d
        }
    };
    (@getter $(#[$doc:meta])* restoring_matrix) => {
        /// The linear restoring matrix `G` about the CO (N/m, N·m/rad).
        $(#[$doc])*
        pub fn restoring_matrix(&self) -> &nalgebra::Matrix6<T> {
            &self.g
        }
    };
    ($sig:expr) => {
        fn signature(&self) -> $crate::model::VesselSignature {
            $sig
        }

        fn mass_matrix(&self) -> nalgebra::Matrix6<T> {
            self.inertia.m
        }

        fn inverse_mass_matrix(&self) -> nalgebra::Matrix6<T> {
            self.inertia.m_inv
        }

        fn environment(&self) -> &$crate::Environment<T> {
            &self.env
        }

        fn set_current(&mut self, current: $crate::Current<T>) -> $crate::error::Result<()> {
            self.env.replace_current(current)
        }

        /// The cached `v_cⁿ` of the environment's current.
        #[inline(always)]
        fn current_velocity_at(&self, _t: T) -> nalgebra::Vector3<T> {
            self.env.current_ned()
        }
    };
}

pub(crate) use vessel_accessors;

/// [`Vessel::forces`] and [`Vessel::acceleration`] of a model whose source writes its equations
/// in the relative velocity, `M ν̇_r + C + D + g = τ + w` with `ν̇_r = ν̇ − ν̇_c` (the REMUS 100,
/// the NPS AUV II, the torpedo, the Otter): given `terms`, the force terms with
/// `current_inertia = 0` (an expression in the names bound to the model, the [`Body`] and the
/// input `u`, ending in a [`Forces`]), `forces` adds `current_inertia = M ν̇_c` and
/// `acceleration`, `#[inline(always)]`, is `ν̇ = ν̇_c + M⁻¹ (τ + w − C − D − g)` (`M` and `M⁻¹`
/// from the field `inertia`), equal to the default from `forces` to rounding without forming `M ν̇_c`. With
/// `checked`, `forces` also reports a non-finite Coriolis, damping, actuator or current force.
/// Doc lines before the closure are added to those of `acceleration`.
macro_rules! relative_velocity_terms {
    ($(#[$doc:meta])* |$this:ident, $body:ident, $u:ident| $terms:expr) => {
        fn forces(
            &$this,
            $body: &$crate::model::Body<'_, T>,
            $u: &[T],
        ) -> $crate::error::Result<$crate::model::Forces<T>> {
            let mut f = $terms;
            f.current_inertia = $this.inertia.m * $body.nu_c_dot;
            Ok(f)
        }

        $crate::model::relative_velocity_terms!(@acceleration $(#[$doc])* |$this, $body, $u| $terms);
    };
    (checked $(#[$doc:meta])* |$this:ident, $body:ident, $u:ident| $terms:expr) => {
        fn forces(
            &$this,
            $body: &$crate::model::Body<'_, T>,
            $u: &[T],
        ) -> $crate::error::Result<$crate::model::Forces<T>> {
            let mut f = $terms;
            f.current_inertia = $this.inertia.m * $body.nu_c_dot;
            for v in [&f.coriolis, &f.damping, &f.actuator, &f.current_inertia] {
                $crate::error::check_finite("forces", v.iter())?;
            }
            Ok(f)
        }

        $crate::model::relative_velocity_terms!(@acceleration $(#[$doc])* |$this, $body, $u| $terms);
    };
    (@acceleration $(#[$doc:meta])* |$this:ident, $body:ident, $u:ident| $terms:expr) => {
        /// `ν̇ = ν̇_c + M⁻¹ (τ + w − C − D − g)`, equal to the default from [`Vessel::forces`] to
        /// rounding without forming `M ν̇_c`.
        $(#[$doc])*
        #[inline(always)]
        fn acceleration(
            &$this,
            $body: &$crate::model::Body<'_, T>,
            $u: &[T],
            w: &nalgebra::Vector6<T>,
        ) -> $crate::error::Result<nalgebra::Vector6<T>> {
            let f = $terms;
            let nu_dot = $body.nu_c_dot + $this.inertia.m_inv * f.net(w);
            $crate::error::check_finite("nu_dot", nu_dot.iter())?;
            Ok(nu_dot)
        }
    };
}

pub(crate) use relative_velocity_terms;

/// The state names of the quaternion form of a vessel from those of its Euler form,
/// `[x, y, z, eta, eps1, eps2, eps3, u, v, w, p, q, r, …]` from `[x, y, z, phi, theta, psi, u, …]`
/// (the actuator states unchanged), for a model's published name constants (`NQ = NE + 1`,
/// checked at compile time).
pub(crate) const fn quaternion_state_names<const NE: usize, const NQ: usize>(
    euler: &[&'static str; NE],
) -> [&'static str; NQ] {
    assert!(NQ == NE + 1 && NE >= 12);
    let head = ["x", "y", "z", "eta", "eps1", "eps2", "eps3"];
    let mut names = [""; NQ];
    let mut i = 0;
    while i < NQ {
        names[i] = if i < 7 { head[i] } else { euler[i - 1] };
        i += 1;
    }
    names
}

//! Rebuilding a model on another scalar type, next to the model's definition (the way
//! Pinocchio's `ModelTpl<Scalar>::cast<NewScalar>()` works).

use crate::environment::{Current, Environment};
use crate::error::{Error, Result};
use crate::real::{Real, cst, to_f64};

use super::Vessel;

/// A model (or a part of one) that can rebuild itself on another scalar type `S`: `f64` to
/// `f32` for an embedded target, `f32` back to `f64` to check it, and `f64` to dual numbers for
/// exact Jacobians ([`Linearize`](crate::linearization::Linearize) is implemented for every
/// `Model<f64, NX, NU> + Cast` whose cast on dual numbers is a model).
///
/// Every parameter `p` becomes `cst::<S>(p)` ([`recast`]; the real part for a dual number,
/// dual parts zero), every derived quantity (`M⁻¹`, products with `M⁻¹`) is recomputed or
/// converted the same way, so that casting an `f64` model to `f64` gives back a model `==` to
/// the original, customised parameters included (tested for every model). Units are those of
/// the model: casting changes the number type, never a value's meaning.
///
/// The model's ocean current is one of its parameters; linearisation perturbs it to get
/// `E = ∂f/∂v_cⁿ`, so a model with a current says so: [`Cast::current`] gives it and
/// [`Cast::cast_in_current`] rebuilds the model on `S` in another current (for a
/// [`Vessel`]: [`vessel_cast_in_current`], [`Cast::cast`] then [`Vessel::set_current`]).
/// Models without a current keep the defaults (`None`, and `E = 0`).
///
/// # Example
/// ```
/// use marine_core::model::{Cast, Model};
/// use marine_core::models::remus100::Remus100;
/// use marine_core::{Current, Environment};
/// use nalgebra::{SVector, Vector3};
///
/// let env = Environment { current: Current { speed: 0.3, direction: 1.0, vertical: 0.0 },
///     ..Environment::default() };
/// let auv = Remus100::new(env).unwrap();
/// let single: Remus100<f32> = auv.cast().unwrap();          // for a Cortex-M4F
/// assert_eq!(auv.cast::<f64>().unwrap(), auv);               // every parameter round-trips
/// assert_eq!(auv.current().unwrap().speed, 0.3);
///
/// let mut x = SVector::<f32, 12>::zeros();
/// x[6] = 1.5;
/// let xdot = single.derivative(0.0, &x, &Vector3::new(0.0, 0.0, 120.0)).unwrap();
/// let xdot64 = auv.derivative(0.0, &x.map(f64::from), &Vector3::new(0.0, 0.0, 120.0)).unwrap();
/// approx::assert_relative_eq!(f64::from(xdot[6]), xdot64[6], max_relative = 1e-4);
/// ```
pub trait Cast {
    /// The same model on the scalar type `S` (`Self` with `T` replaced by `S`).
    type On<S: Real>;

    /// The model rebuilt on `S`, every parameter converted by [`recast`].
    ///
    /// # Errors
    /// What the model's constructor reports on `S` (not for a model that was valid on its own
    /// scalar, unless rounding to `S` makes a parameter invalid).
    fn cast<S: Real>(&self) -> Result<Self::On<S>>;

    /// The ocean current the model moves in (real parts, in `f64`), or `None` for a model that
    /// has no current (the default).
    fn current(&self) -> Option<Current<f64>> {
        None
    }

    /// The model rebuilt on `S` with its current replaced by `current` (speed `V_c` in m/s,
    /// direction `β_c` in rad, vertical `w_c` in m/s); with dual parts on the current this gives
    /// the current column `E` of a linearisation.
    ///
    /// # Errors
    /// [`Error::Unsupported`] for a model without a current (the default); as [`Cast::cast`]
    /// and the model's `set_current` otherwise.
    fn cast_in_current<S: Real>(&self, current: Current<S>) -> Result<Self::On<S>> {
        let _ = current;
        Err(Error::Unsupported {
            what: "a current on a model that has none",
        })
    }
}

/// A scalar of type `T` on the scalar type `S`: `cst::<S>(x)` of the real part of `x`
/// (exact from `f64` to `f64`, rounded to `f32`, dual parts zero).
#[inline]
pub fn recast<T: Real, S: Real>(x: T) -> S {
    cst(to_f64(x))
}

impl<T: Real> Cast for Current<T> {
    type On<S: Real> = Current<S>;

    fn cast<S: Real>(&self) -> Result<Current<S>> {
        Ok(Current {
            speed: recast(self.speed),
            direction: recast(self.direction),
            vertical: recast(self.vertical),
        })
    }
}

impl<T: Real> Cast for Environment<T> {
    type On<S: Real> = Environment<S>;

    /// Density (kg/m³), gravity (m/s²), viscosity (m²/s), depth (m) and current on `S`.
    fn cast<S: Real>(&self) -> Result<Environment<S>> {
        Ok(Environment {
            water_density: recast(self.water_density),
            gravity: recast(self.gravity),
            kinematic_viscosity: recast(self.kinematic_viscosity),
            water_depth: recast(self.water_depth),
            current: self.current.cast()?,
        })
    }
}

/// The environment `env` on `S` with its current replaced by `current` (for
/// [`Cast::cast_in_current`] of a model built from an environment).
///
/// # Errors
/// None today (the result is validated by the model's constructor).
pub fn environment_in_current<T: Real, S: Real>(
    env: &Environment<T>,
    current: Current<S>,
) -> Result<Environment<S>> {
    let mut e = env.cast::<S>()?;
    e.current = current;
    Ok(e)
}

/// [`Cast::current`] of a [`Vessel`]: the current of its environment, in `f64`.
pub fn vessel_current<T: Real, V: Vessel<T> + ?Sized>(vessel: &V) -> Option<Current<f64>> {
    vessel.environment().current.cast().ok()
}

/// [`Cast::cast_in_current`] of a [`Vessel`]: [`Cast::cast`], then
/// [`Vessel::set_current`] on the cast vessel.
///
/// # Errors
/// As [`Cast::cast`] and [`Vessel::set_current`] (a negative or non-finite current).
pub fn vessel_cast_in_current<V, S>(vessel: &V, current: Current<S>) -> Result<V::On<S>>
where
    V: Cast + ?Sized,
    S: Real,
    V::On<S>: Vessel<S>,
{
    let mut m = vessel.cast::<S>()?;
    m.set_current(current)?;
    Ok(m)
}

/// Implements [`Cast`] for a 6-DOF model type `$ty<T>` that is a [`Vessel`] in its own
/// environment: `cast` is the block given (with `self` the model, `T` and `S` the two scalars),
/// [`Cast::current`] is [`vessel_current`] and [`Cast::cast_in_current`] is
/// [`vessel_cast_in_current`] (the cast, then [`Vessel::set_current`]), the same for every vessel.
macro_rules! vessel_cast {
    ($(#[$doc:meta])* $ty:ident, |$this:ident| $body:block) => {
        $(#[$doc])*
        impl<T: $crate::real::Real> $crate::model::Cast for $ty<T> {
            type On<S: $crate::real::Real> = $ty<S>;

            fn cast<S: $crate::real::Real>(&$this) -> $crate::error::Result<$ty<S>> $body

            fn current(&self) -> Option<$crate::environment::Current<f64>> {
                $crate::model::vessel_current(self)
            }

            fn cast_in_current<S: $crate::real::Real>(
                &self,
                current: $crate::environment::Current<S>,
            ) -> $crate::error::Result<$ty<S>> {
                $crate::model::vessel_cast_in_current(self, current)
            }
        }
    };
}

pub(crate) use vessel_cast;

macro_rules! form_cast {
    ($form:ident) => {
        /// The form of the vessel cast to `S` ([`Cast`] of the vessel).
        impl<V: Cast, const NX: usize, const NU: usize> Cast for super::$form<V, NX, NU> {
            type On<S: Real> = super::$form<V::On<S>, NX, NU>;

            fn cast<S: Real>(&self) -> Result<Self::On<S>> {
                Ok(super::$form::new_unchecked(self.vessel().cast()?))
            }

            fn current(&self) -> Option<Current<f64>> {
                self.vessel().current()
            }

            fn cast_in_current<S: Real>(&self, current: Current<S>) -> Result<Self::On<S>> {
                Ok(super::$form::new_unchecked(
                    self.vessel().cast_in_current(current)?,
                ))
            }
        }
    };
}
form_cast!(Euler);
form_cast!(Quaternion);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn environment_round_trips_and_rounds_to_f32() {
        let env = Environment {
            water_depth: 40.0,
            current: Current {
                speed: 0.4,
                direction: -2.0,
                vertical: 0.01,
            },
            ..Environment::default()
        };
        assert_eq!(env.cast::<f64>().unwrap(), env);
        let single = env.cast::<f32>().unwrap();
        assert_eq!(single.current.speed, 0.4f32);
        assert_eq!(single.cast::<f64>().unwrap().water_density, 1025.0);
    }
}

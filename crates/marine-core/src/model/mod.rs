//! The model layer: what every dynamical model of the crate is, and how a 6-DOF vessel becomes
//! one.
//!
//! * [`Model`] — any `ẋ = f(t, x, u)` with `NX` states and `NU` inputs (fixed sizes, no
//!   allocation), optionally under an external generalised force `w`
//!   ([`Model::derivative_forced`]). The simulation loops, the integrators (through
//!   [`ZeroOrderHold`](crate::simulation::ZeroOrderHold)), the trials, [`trim`](crate::trim)
//!   and [`linearization`](crate::linearization) run any `Model`.
//! * [`Vessel`] — a 6-DOF craft given by the terms of
//!   `M ν̇ + C + D + g = τ + τ_c + w` in `{b}` about the CO ([`Forces`]), with its actuator
//!   dynamics. Implemented by every 6-DOF model of [`crate::models`] and by
//!   [`Craft`](crate::craft::Craft); dyn-compatible.
//! * [`Euler`] and [`Quaternion`] — the state-space forms `x = [η; ν; x_act]` of any vessel:
//!   the vessel kinematics `η̇ = J(η) ν` live here once ([`vessel_derivative`]).
//! * [`Signature`] — what a model describes of itself: names, SI units and [`Role`]s of its states
//!   and inputs, input limits and sign conventions ([`InputSpec`]), the attitude layout.
//!
//! Lower-DOF models (the DSRV's pitch plane, the 3- and 4-DOF ships, the linear models)
//! implement [`Model`] directly.
//!
//! # Example: one heading autopilot for any vessel
//! ```
//! use marine_core::model::{Euler, Model, Role, Vessel};
//! use marine_core::models::remus100::Remus100;
//! use marine_core::Environment;
//! use nalgebra::{SVector, Vector3};
//!
//! let auv = Remus100::new(Environment::default()).unwrap();
//! let model = auv.euler();                        // x = [η; ν], 12 states
//! let sig = model.signature();
//! let psi = sig.state_index(Role::Yaw).unwrap();   // 5
//! let rudder = sig.input_index(Role::Rudder).unwrap();
//! let sign = f64::from(sig.inputs[rudder].sign);   // +1: a positive rudder turns to starboard
//! let mut x = SVector::<f64, 12>::zeros();
//! x[6] = 1.5;
//! let mut u = Vector3::new(0.0, 0.0, 120.0);
//! u[rudder] = sign * 0.2 * (0.5 - x[psi]);          // steer towards ψ = 0.5 rad
//! let xdot = model.derivative(0.0, &x, &u).unwrap();
//! assert!(xdot[11] > 0.0);                         // the yaw rate starts to grow to starboard
//! ```

mod cast;
#[cfg(feature = "alloc")]
mod erased;
mod forms;
pub(crate) mod planar;
mod signature;
#[cfg(test)]
pub(crate) mod testing;
mod vessel;

pub(crate) use cast::vessel_cast;
pub use cast::{Cast, environment_in_current, recast, vessel_cast_in_current, vessel_current};
#[cfg(all(feature = "alloc", feature = "linearize"))]
#[cfg_attr(docsrs, doc(cfg(feature = "linearize")))]
pub use erased::erase_exact;
#[cfg(feature = "alloc")]
#[cfg_attr(docsrs, doc(cfg(feature = "alloc")))]
pub use erased::{
    DynHold, DynLinear, DynModel, DynTrim, DynTrimSpec, VesselModel, erase, simulate_dyn,
};
pub use forms::{
    Euler, Quaternion, body_from_state, check_form, form_signature, pose_rate, vessel_derivative,
    vessel_derivative_into,
};
pub(crate) use forms::{
    pose_rate_into, quaternion_state_names, relative_velocity_terms, vessel_accessors,
    vessel_derivative_sized, vessel_forms, vessel_semi_implicit_euler_sized,
};
pub use planar::{horizontal_force, planar_position_rate};
pub use signature::{
    EULER_STATES, FORCE_INPUTS, InputSpec, QUATERNION_STATES, Quantity, Role, Signature,
};
pub use vessel::{
    Body, Forces, InCurrentField, TimeVaryingCurrent, Vessel, VesselSignature, replace_current,
};
pub(crate) use vessel::{Inertia, ModelEnvironment, current_in_body};

use nalgebra::{SVector, Vector6};

use crate::error::{Error, Result};
use crate::real::Real;

/// How a 6-DOF vessel state carries its attitude: `x = [x, y, z, φ, θ, ψ; ν; …]` (Euler
/// angles, pose of 6 numbers) or `x = [x, y, z, η, ε₁, ε₂, ε₃; ν; …]` (unit quaternion at
/// index 3, pose of 7 numbers).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AttitudeForm {
    /// zyx Euler angles.
    Euler,
    /// A unit quaternion, scalar first.
    Quaternion,
}

impl AttitudeForm {
    /// The number of pose states: 6 or 7.
    pub const fn pose_len(self) -> usize {
        match self {
            AttitudeForm::Euler => 6,
            AttitudeForm::Quaternion => 7,
        }
    }
}

/// A dynamical model `ẋ = f(t, x, u)` with `NX` states and `NU` inputs (fixed sizes, known at
/// compile time; nothing is allocated).
///
/// Vessel states are `[η; ν; actuator states]`: `η` first (6 numbers with Euler angles, 7 with
/// a quaternion at index 3), so that semi-implicit Euler can update the velocities first.
/// (Named `Model` rather than `StateSpace`, which python-control uses for a linear system.)
pub trait Model<T: Real, const NX: usize, const NU: usize> {
    /// The derivative `ẋ = f(t, x, u)` (units of `x` per second).
    ///
    /// # Errors
    /// Whatever the model reports (a singular attitude, a non-finite value).
    fn derivative(&self, t: T, x: &SVector<T, NX>, u: &SVector<T, NU>) -> Result<SVector<T, NX>>;

    /// The derivative under an external generalised force `w = [X, Y, Z, K, M, N]` (N, N·m in
    /// `{b}` about the CO: waves, a tether, contact). The default serves models without six
    /// degrees of freedom: `w = 0` gives [`Model::derivative`], anything else is refused.
    ///
    /// # Errors
    /// As [`Model::derivative`]; [`Error::Unsupported`] for a non-zero `w` on a model that does
    /// not take one.
    fn derivative_forced(
        &self,
        t: T,
        x: &SVector<T, NX>,
        u: &SVector<T, NU>,
        w: &Vector6<T>,
    ) -> Result<SVector<T, NX>> {
        if w.iter().all(|v| *v == T::zero()) {
            self.derivative(t, x, u)
        } else {
            Err(Error::Unsupported {
                what: "an external 6-DOF force w on this model",
            })
        }
    }

    /// The rate of the leading [`Model::position_len`] states (the kinematics
    /// `η̇ = J(η) ν`), for semi-implicit Euler; the other components are not used. The default
    /// evaluates the full [`Model::derivative`].
    ///
    /// # Errors
    /// As [`Model::derivative`].
    fn position_rate(
        &self,
        t: T,
        x: &SVector<T, NX>,
        u: &SVector<T, NU>,
    ) -> Result<SVector<T, NX>> {
        self.derivative(t, x, u)
    }

    /// One semi-implicit Euler step `ν⁺ = ν + h ν̇(t, x, u)`, `η⁺ = η + h η̇(η, ν⁺)` (with the
    /// force `w` if given) for a model that can share work between its two evaluations (the
    /// attitude's trigonometry: `η` is the same in both). `None`, the default, lets the
    /// integrator take its generic step with [`Model::derivative`] and [`Model::position_rate`].
    /// An override must return exactly what the generic step returns (bit for bit; the library
    /// models test it) and need not check that the result is finite: the integrator does.
    ///
    /// # Errors
    /// As [`Model::derivative`].
    fn semi_implicit_euler_step(
        &self,
        t: T,
        x: &SVector<T, NX>,
        u: &SVector<T, NU>,
        w: Option<&Vector6<T>>,
        h: T,
    ) -> Option<Result<SVector<T, NX>>> {
        let _ = (t, x, u, w, h);
        None
    }

    /// The limits `(min, max)` this instance saturates input `i` to, in the input's unit
    /// (`(−∞, ∞)` for none); `None` for `i ≥ NU`. The default reads the signature's constant
    /// [`InputSpec`]; a model whose limits are set at construction (a
    /// torpedo with other fins, an Otter under another gravity) reports its own.
    fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
        self.signature().inputs.get(i).map(|s| (s.min, s.max))
    }

    /// What the model is: names, units and roles of states and inputs, limits. The default is
    /// [`Signature::UNNAMED`].
    fn signature(&self) -> Signature {
        Signature::UNNAMED
    }

    /// The index of a unit quaternion `x[i..i + 4]` to renormalise after each stage, if any.
    fn quaternion_index(&self) -> Option<usize> {
        self.signature().quaternion_index()
    }

    /// The number of leading "position" states (`η`), for semi-implicit Euler.
    fn position_len(&self) -> usize {
        self.signature().positions
    }
}

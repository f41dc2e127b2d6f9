//! The crate's one error type.

use core::fmt;

/// Everything that can go wrong in `marine-core`.
///
/// Each variant carries the name of the offending argument or field and the value found, so that
/// the message can be shown to a user unchanged (the Python bindings raise it as `MarineError`).
#[non_exhaustive]
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// An argument holds NaN or ±∞.
    NonFinite {
        /// Name of the argument (`"eta"`, `"nu"`, `"x"`, …).
        name: &'static str,
    },
    /// The zyx Euler-angle transformation `T(Θ)` is singular: `|cos θ|` is below the tolerance.
    EulerSingularity {
        /// The pitch angle θ (rad).
        theta: f64,
        /// The tolerance on `|cos θ|` (≈ the distance in rad from ±90°).
        tolerance: f64,
    },
    /// A quaternion that must have unit norm does not.
    NotUnitQuaternion {
        /// Name of the argument.
        name: &'static str,
        /// Its Euclidean norm.
        norm: f64,
    },
    /// A matrix that must be skew-symmetric (`S = −Sᵀ`) is not.
    NotSkewSymmetric {
        /// Name of the argument.
        name: &'static str,
        /// The largest element of `|S + Sᵀ|`.
        asymmetry: f64,
    },
    /// A matrix that must be a rotation (orthonormal, det +1) is not.
    NotRotation {
        /// Name of the argument.
        name: &'static str,
        /// The largest element of `|RᵀR − I|`.
        deviation: f64,
    },
    /// A matrix that must be symmetric positive definite is not.
    NotPositiveDefinite {
        /// Name of the argument or field.
        name: &'static str,
    },
    /// A scalar lies outside its allowed range.
    OutOfRange {
        /// Name of the argument or field.
        name: &'static str,
        /// The value found.
        value: f64,
        /// The allowed range, in words (`"> 0"`, `"in [0, 1]"`).
        expected: &'static str,
    },
    /// An array has the wrong length (dynamically sized inputs only).
    Shape {
        /// Name of the argument.
        name: &'static str,
        /// The expected length.
        expected: usize,
        /// The length found.
        got: usize,
    },
    /// An integration produced a non-finite state.
    NonFiniteState {
        /// The time (s) at the start of the step that failed.
        t: f64,
    },
    /// The adaptive integrator could not meet its tolerance with a step above the minimum.
    StepSizeTooSmall {
        /// The time (s) where it stalled.
        t: f64,
        /// The step size (s) it needed.
        h: f64,
    },
    /// A simulation step failed; `reason` says why (for example a non-finite state).
    StepFailed {
        /// The index of the step (0 for the step from the initial state).
        step: usize,
        /// The time (s) at the start of that step.
        t: f64,
        /// What went wrong, in words.
        reason: &'static str,
    },
    /// The adaptive integrator used up its step budget before reaching the end time.
    TooManySteps {
        /// The time (s) it had reached.
        t: f64,
        /// The step budget.
        max_steps: usize,
    },
    /// A damping matrix is not dissipative: `(D + Dᵀ)/2` has a negative eigenvalue, so `νᵀ D ν < 0`
    /// for some ν and the "damping" would feed energy into the motion.
    NotDissipative {
        /// Name of the argument or field (`"D"`, `"D_n"`, …).
        name: &'static str,
        /// The smallest eigenvalue of `(D + Dᵀ)/2` (units of `D`).
        min_eigenvalue: f64,
    },
    /// A floating craft is not metacentrically stable: `GM < GM_min` (Fossen 2021, §4.2; seed slides
    /// p. 46).
    MetacentricallyUnstable {
        /// Which metacentric height (`"GM_T"` or `"GM_L"`).
        name: &'static str,
        /// The metacentric height found (m).
        gm: f64,
        /// The required minimum (m).
        gm_min: f64,
    },
    /// A name (of an integration method, a model, …) is not one of the accepted names.
    UnknownName {
        /// Name of the argument (`"method"`, …).
        name: &'static str,
        /// The accepted names, in words (`"\"euler\", \"heun\" or \"rk4\""`).
        expected: &'static str,
    },
    /// A matrix that must be symmetric (`A = Aᵀ`, within a tolerance) is not.
    NotSymmetric {
        /// Name of the argument or field.
        name: &'static str,
        /// The largest element of `|A − Aᵀ|`.
        asymmetry: f64,
        /// The largest asymmetry that was accepted.
        tolerance: f64,
    },
    /// A matrix that must be positive semidefinite (`xᵀ A x ≥ 0` for all x) is not.
    NotPositiveSemidefinite {
        /// Name of the argument or field.
        name: &'static str,
        /// The smallest eigenvalue of the symmetric part `(A + Aᵀ)/2`.
        min_eigenvalue: f64,
    },
    /// A 3×3 inertia matrix is symmetric positive definite but no mass distribution has it: its
    /// principal moments violate the triangle inequality `I₁ + I₂ ≥ I₃`.
    NotPhysicalInertia {
        /// Name of the argument or field.
        name: &'static str,
        /// The principal moments `I₁ ≤ I₂ ≤ I₃` (kg·m²).
        principal_moments: [f64; 3],
    },
    /// A requested construction has no solution for the given data.
    Infeasible {
        /// Name of the argument or field that makes it impossible.
        name: &'static str,
        /// Why, in words.
        reason: &'static str,
    },
    /// An iterative solver (a trim search) stopped before its residual met the tolerance.
    NotConverged {
        /// Name of the solver or argument (`"trim"`).
        name: &'static str,
        /// The iterations it made.
        iterations: usize,
        /// The largest remaining residual component, in the units of the residual.
        residual: f64,
        /// Why it stopped, in words.
        reason: &'static str,
    },
    /// A requested generalised force `τ` is outside the range of the thruster configuration
    /// matrix: no thruster command produces it, because the craft cannot actuate that direction.
    NotActuated {
        /// Name of the argument (`"tau"`).
        name: &'static str,
        /// The DOF (`"X"`, `"Y"`, `"Z"`, `"K"`, `"M"` or `"N"`) with the largest residual.
        dof: &'static str,
        /// The residual `τ − B K u` of the least-squares allocation in that DOF (N or N·m).
        residual: f64,
    },
    /// An operation the model or value does not support (`set_current` on a borrowed vessel,
    /// a 6-DOF external force on a model without six degrees of freedom).
    Unsupported {
        /// What was asked, in words.
        what: &'static str,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite { name } => write!(f, "{name} must be finite, got NaN or infinity"),
            Error::EulerSingularity { theta, tolerance } => write!(
                f,
                "Euler-angle transformation T(theta) is singular: pitch theta = {theta} rad is \
                 within {tolerance} of +-pi/2; use a unit quaternion instead"
            ),
            Error::NotUnitQuaternion { name, norm } => {
                write!(f, "{name} must be a unit quaternion, got norm {norm}")
            }
            Error::NotSkewSymmetric { name, asymmetry } => write!(
                f,
                "{name} must be a 3x3 skew-symmetric matrix, got max |S + S^T| = {asymmetry}"
            ),
            Error::NotRotation { name, deviation } => write!(
                f,
                "{name} must be a rotation matrix (orthonormal, det +1), got max |R^T R - I| = {deviation}"
            ),
            Error::NotPositiveDefinite { name } => {
                write!(f, "{name} must be symmetric positive definite")
            }
            Error::OutOfRange {
                name,
                value,
                expected,
            } => {
                write!(f, "{name} must be {expected}, got {value}")
            }
            Error::Shape {
                name,
                expected,
                got,
            } => {
                write!(f, "{name} must have length {expected}, got {got}")
            }
            Error::NonFiniteState { t } => {
                write!(
                    f,
                    "the state became non-finite in the step starting at t = {t} s"
                )
            }
            Error::StepSizeTooSmall { t, h } => write!(
                f,
                "adaptive step size fell to {h} s at t = {t} s without meeting the tolerance"
            ),
            Error::StepFailed { step, t, reason } => {
                write!(
                    f,
                    "simulation step {step} (starting at t = {t} s) failed: {reason}"
                )
            }
            Error::TooManySteps { t, max_steps } => write!(
                f,
                "adaptive integration stopped at t = {t} s after the step budget of {max_steps} steps"
            ),
            Error::NotDissipative {
                name,
                min_eigenvalue,
            } => write!(
                f,
                "{name} must be dissipative ((D + D^T)/2 positive semidefinite), got smallest \
                 eigenvalue {min_eigenvalue}"
            ),
            Error::MetacentricallyUnstable { name, gm, gm_min } => write!(
                f,
                "{name} = {gm} m is below the required minimum {gm_min} m: not metacentrically stable"
            ),
            Error::UnknownName { name, expected } => {
                write!(f, "{name} must be one of {expected}")
            }
            Error::NotSymmetric {
                name,
                asymmetry,
                tolerance,
            } => write!(
                f,
                "{name} must be symmetric, got max |A - A^T| = {asymmetry} (tolerance {tolerance})"
            ),
            Error::NotPositiveSemidefinite {
                name,
                min_eigenvalue,
            } => write!(
                f,
                "{name} must be positive semidefinite, got smallest eigenvalue {min_eigenvalue}"
            ),
            Error::NotPhysicalInertia {
                name,
                principal_moments: [i1, i2, i3],
            } => write!(
                f,
                "{name} is not the inertia of any mass distribution: principal moments \
                 [{i1}, {i2}, {i3}] kg m^2 violate the triangle inequality I1 + I2 >= I3"
            ),
            Error::Infeasible { name, reason } => write!(f, "{name}: {reason}"),
            Error::NotConverged {
                name,
                iterations,
                residual,
                reason,
            } => write!(
                f,
                "{name} did not converge after {iterations} iterations (largest residual \
                 {residual}): {reason}"
            ),
            Error::NotActuated {
                name,
                dof,
                residual,
            } => write!(
                f,
                "{name} cannot be produced by the thrusters: the configuration does not actuate \
                 {dof} independently (least-squares residual {residual} in {dof})"
            ),
            Error::Unsupported { what } => write!(f, "not supported: {what}"),
        }
    }
}

impl core::error::Error for Error {}

/// `Result` with the crate's [`Error`].
pub type Result<T> = core::result::Result<T, Error>;

/// `v` if it is finite and `> 0`; else [`Error::NonFinite`] or [`Error::OutOfRange`] naming
/// `name` (the check of a constructor's physical parameter).
pub(crate) fn positive<T: crate::Real>(name: &'static str, v: T) -> Result<T> {
    if !v.is_finite() {
        return Err(Error::NonFinite { name });
    }
    if v <= T::zero() {
        return Err(Error::OutOfRange {
            name,
            value: crate::real::to_f64(v),
            expected: "> 0",
        });
    }
    Ok(v)
}

/// Returns `Err(NonFinite { name })` unless every element is finite.
#[inline]
pub(crate) fn check_finite<'a, T: crate::Real + 'a>(
    name: &'static str,
    values: impl IntoIterator<Item = &'a T>,
) -> Result<()> {
    if crate::real::all_finite(values.into_iter()) {
        Ok(())
    } else {
        Err(Error::NonFinite { name })
    }
}

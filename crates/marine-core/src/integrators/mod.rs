//! Numerical integration of `ẋ = f(t, x)`: fixed-step methods, adaptive Dormand–Prince 5(4) and
//! the exact exponential-map update of a unit quaternion.
//!
//! The integrators know nothing about vessels: they see a state `x` (an nalgebra vector of any
//! [`Dim`](nalgebra::Dim), fixed-size on the hot path, `DVector` for user callbacks of arbitrary
//! length) and a derivative, through the [`OdeSystem`] trait. A system may also *project* a state
//! back onto its manifold; the integrators call [`OdeSystem::project`] on every state they build
//! from a combination of stages (each intermediate stage state and the final state). The
//! [`QuaternionNormalized`] adapter uses this to keep the unit quaternion of a 13-state vessel
//! `[x y z η ε₁ ε₂ ε₃ u v w p q r]` on `|q| = 1`.
//!
//! | method | order | `f` per step | MSS / PythonVehicleSimulator |
//! | --- | --- | --- | --- |
//! | [`euler`]: `x⁺ = x + h f(t, x)` | 1 | 1 | `euler2` |
//! | [`semi_implicit_euler`]: `ν⁺ = ν + h ν̇(η, ν)`, `η⁺ = η + h η̇(η, ν⁺)` | 1 | 2 | the vehicles' `sampleTime` loop |
//! | [`heun`] (explicit trapezoid) | 2 | 2 | |
//! | [`rk4`] (classical Runge–Kutta) | 4 | 4 | `rk4` |
//! | [`DormandPrince`] 5(4), adaptive, FSAL | 5 | 6 per attempted step | (`ode45`) |
//!
//! [`FixedStep`] names the fixed-step methods at run time (for the Python layer) and integrates
//! many steps, into a caller-provided slice ([`FixedStep::trajectory`]) or through a callback
//! ([`FixedStep::integrate_with`]), without allocating; [`DormandPrince`] has the same pair.
//! [`exp_map_update`] advances a [`UnitQuaternion`](nalgebra::UnitQuaternion) exactly for
//! constant body rates.
//!
//! Every function validates its inputs (`h` finite and `> 0`, finite state) and returns
//! [`Error::NonFiniteState`](crate::Error::NonFiniteState) instead of a state holding NaN or ±∞.
//! Nothing here allocates for fixed-size states; `DVector` states allocate as `DVector`
//! arithmetic does (that needs the `std` feature of nalgebra).
//!
//! # Example
//! ```
//! use marine_core::integrators::{rk4, FnSystem};
//! use nalgebra::Vector2;
//!
//! // Harmonic oscillator ẍ = −x, one period in 100 RK4 steps.
//! let mut sys = FnSystem(|_t: f64, x: &Vector2<f64>| Vector2::new(x[1], -x[0]));
//! let h = 2.0 * core::f64::consts::PI / 100.0;
//! let mut x = Vector2::new(1.0, 0.0);
//! for k in 0..100 {
//!     x = rk4(&mut sys, k as f64 * h, &x, h).unwrap();
//! }
//! approx::assert_relative_eq!(x, Vector2::new(1.0, 0.0), epsilon = 1e-6);
//! ```

mod attitude;
pub(crate) mod check;
mod dormand_prince;
mod euler;
mod fixed_step;
mod heun;
mod rk4;
mod semi_implicit_euler;
mod system;

#[cfg(test)]
mod test_problems;

pub use attitude::{exp_map_update, rotation_increment};
pub use dormand_prince::{DormandPrince, Stats};
pub use euler::euler;
pub use fixed_step::FixedStep;
pub use heun::heun;
pub use rk4::rk4;
pub use semi_implicit_euler::semi_implicit_euler;
pub use system::{FnSystem, OdeSystem, QuaternionNormalized, TryFnSystem};

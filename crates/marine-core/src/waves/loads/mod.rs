//! Wave loads without frequency-domain data: Morison loads on slender members and
//! Froude–Krylov loads on simple hulls, from the particle kinematics of any [`WaveField`](super::WaveField)
//! (Faltinsen 1990, *Sea Loads on Ships and Offshore Structures*, ch. 3 and 7; DNV-RP-C205
//! (2021) §6; Morison et al. 1950).
//!
//! * [`WaveMember`], [`members_load`] (`morison`): `f = ρ C_M A u̇_n + ½ ρ C_D D |u_n − v_n| (u_n − v_n)`
//!   per unit length on the wetted part of a [`MorisonMember`](crate::damping::MorisonMember) —
//!   the same member and `C_D` as the craft's Morison damping, whose still-water case it
//!   contains ([`WaveMember::wave_excess_load`] when the damping already has it) — and the
//!   member's added mass `M_A` ([`WaveMember::added_mass`]), the `−ρ C_A A v̇_n` term, which
//!   belongs on the left-hand side.
//! * [`SubmergedVolume`], [`BoxHull`], [`CylinderHull`] (`froude_krylov`): `−∫ p_d n dS` on a
//!   submerged body (`ρ V u̇`, exact for a sphere), a box barge and a vertical cylinder.
//! * [`Quadrature`] (`quadrature`): the composite Gauss–Legendre rule all of them use, fixed
//!   number of points, no allocation.
//!
//! **Into the equations of motion.** Each load is `τ = [F; M]` in `{b}` about CO (N, N·m) for
//! the pose `η`, the velocity `ν` over ground and the time `t` — the external force `w` of
//! [`Model::derivative_forced`](crate::model::Model::derivative_forced)
//! (`M ν̇ + C + D + g = τ + w`). Evaluate it at the state of each stage of the integrator:
//!
//! ```
//! use marine_core::craft::Craft;
//! use marine_core::damping::{DragCoefficient, MorisonMember};
//! use marine_core::kinematics::pose::Pose;
//! use marine_core::model::Model;
//! use marine_core::rigid_body::RigidBody;
//! use marine_core::waves::{RegularWave, loads::WaveMember};
//! use marine_core::Environment;
//! use nalgebra::{Matrix3, SVector, Vector3, Vector6};
//!
//! let craft = Craft::new(RigidBody::new(5.0e4, Vector3::zeros(),
//!     Matrix3::from_diagonal_element(1.0e6)).unwrap());
//! let leg = WaveMember::new(MorisonMember::new(Vector3::new(0.0, 0.0, 5.0), Vector3::z(),
//!     1.0, 10.0, DragCoefficient::Constant(1.0)).unwrap(), 1.0).unwrap();
//! let wave = RegularWave::new(1.0, 0.7, 0.0, 0.0, f64::INFINITY, 9.81).unwrap();
//! let x = SVector::<f64, 12>::zeros();
//! let pose = Pose::from_euler(&x.fixed_rows::<6>(0).into_owned()).unwrap();
//! let nu: Vector6<f64> = x.fixed_rows::<6>(6).into_owned();
//! let w = leg.load(&wave, 0.0, &pose, &nu, &Environment::default());
//! let xdot = craft.derivative_forced(0.0, &x, &Vector6::zeros(), &w).unwrap();
//! approx::assert_relative_eq!(xdot[6], w[0] / 5.0e4, max_relative = 1e-12);
//! ```
//!
//! **Scope.** Linear kinematics up to the mean free surface `z = 0` (no Wheeler stretching, no
//! splash zone, no re-cutting of a hull at the instantaneous water line); the Froude–Krylov
//! force of a large hull is only part of its wave force (diffraction and radiation need the
//! frequency-domain data of the seakeeping issue).

pub mod froude_krylov;
pub mod morison;
pub mod quadrature;

pub use froude_krylov::{BoxHull, CylinderHull, SubmergedVolume};
pub use morison::{WaveMember, members_load};
pub use quadrature::Quadrature;

#[cfg(test)]
mod tests;

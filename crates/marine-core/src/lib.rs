//! # marine-core
//!
//! Fossen's equations of motion for marine craft — ships, semi-submersibles, surface drones,
//! ROVs and AUVs — in SNAME notation, generic over the scalar type and usable without `std`:
//!
//! ```text
//! η̇ = J(η) ν,    M ν̇ + C(ν) ν + D(ν) ν + g(η) = τ + g_o + w
//! ```
//!
//! Conventions (fixed for the whole project): `{n}` is North-East-Down, `{b}` is body-fixed at
//! the coordinate origin CO (x forward, y starboard, z down); `η = [x, y, z, φ, θ, ψ]`,
//! `ν = [u, v, w, p, q, r]`, `τ = [X, Y, Z, K, M, N]`; SI units throughout (m, kg, s, N, N·m,
//! rad, rad/s); unit quaternions are `[η, ε₁, ε₂, ε₃]`, scalar first, Hamilton product, `R(q)`
//! mapping `{b}` to `{n}`.
//!
//! ## A tour
//! **The model layer** ([`model`]) is the centre: every dynamical model is a
//! [`Model`](model::Model) `ẋ = f(t, x, u)` (fixed sizes, no allocation, generic over the scalar),
//! and every 6-DOF craft is a [`Vessel`](model::Vessel) giving the terms of
//! `M ν̇ + C + D + g = τ + τ_c + w` as force vectors, turned into state-space form by
//! [`Euler`](model::Euler) or [`Quaternion`](model::Quaternion). Models describe themselves
//! ([`Signature`](model::Signature): names, units, [`Role`](model::Role)s, limits, signs), and
//! with `alloc` any of them is erased to a [`DynModel`](model::DynModel) or built by name
//! (`models::registry::by_name`).
//!
//! **The terms of the equations of motion**, one concept per module, named as Fossen names them:
//! * [`math`]: `S(a)` (`Smtrx`), `vex`, `H(r)` (`Hmtrx`), the smallest signed angle `ssa`.
//! * [`kinematics`]: zyx Euler angles (`Rzyx`, `Tzyx`, `J(η)`), unit quaternions (`Rquat`,
//!   `Tquat`), poses, WGS-84 geodetic coordinates and attitude determination (QUEST).
//! * [`rigid_body`]: `M_RB`, `C_RB(ν)` in five skew-symmetric forms (`rbody`).
//! * [`coriolis`]: `C(ν)` of any mass matrix by the Sagatun–Fossen theorem (`m2c`).
//! * [`added_mass`]: `M_A`, `C_A(ν_r)`, Kirchhoff's equations.
//! * [`damping`]: linear, quadratic, MIMO, Norrbin and Blanke damping, Morison drag.
//! * [`restoring`]: `g(η)` submerged and floating, `G`, metacentric heights (`gvect`, `Gmtrx`).
//! * [`current`]: `ν_r = ν − ν_c`, `ν̇_c`.
//! * [`environment`]: water, gravity, viscosity, depth, current — the only physical constants.
//! * [`waves`]: wave spectra (MSS `waveSpectrum`), spreading, encounter frequency.
//! * [`actuators`]: first-order lags, fins and rudders, propellers.
//! * [`thrusters`]: thruster configuration matrices and allocation (`thrConfig`).
//! * [`hydrodynamics`]: coefficients from geometry (spheroids, Hoerner cross-flow drag,
//!   lift and drag, Wageningen B-series, ITTC resistance, natural periods, modal analysis).
//!
//! **Models and what runs them:**
//! * [`craft`]: a [`Vessel`](model::Vessel) assembled from the parts above (TOML/JSON with the
//!   `config` feature, [`config`]).
//! * [`models`]: the library: REMUS 100 (MSS and Prestero), NPS AUV II, torpedo, Otter, OSV,
//!   semi-submersible, BlueROV2 Heavy, DSRV, supply vessel (DP and propelled), Clarke 1983,
//!   Mariner, container (nonlinear and linear), tanker, naval vessel, Norrbin heading models.
//! * [`integrators`]: Euler, semi-implicit Euler, Heun, RK4, adaptive Dormand–Prince 5(4), the
//!   exponential-map attitude update.
//! * [`simulation`]: fixed-step runs, closed loops with a control law, the zero-order hold
//!   that lets every integrator run every model.
//! * [`maneuvering`]: turning circle, zig-zag, pull-out, spirals, crash stop; IMO MSC.137(76).
//! * [`linearization`]: `A`, `B`, `E` exactly by dual numbers (feature `linearize`) or by
//!   central differences; [`trim`]: equilibrium states.
//! * [`standard_models`]: vessel-parallel, DP, Nomoto and maneuvering models; [`ballast`];
//!   [`identification`].
//!
//! The [`prelude`] imports the model layer, the environment and the simulation loops at once.
//!
//! ## Features
//! * `std` (default): the standard library; implies `alloc`. Also the maths backend: `sin`,
//!   `cos`, `sqrt`, … of [`Real`] come from `std`.
//! * `libm`: the maths backend without `std`, from the `libm` crate (nalgebra's `libm`); a
//!   bare-metal build enables it: `default-features = false, features = ["libm"]`. One of `std`
//!   and `libm` must be on (a compile error says so otherwise); with both, `std`'s maths is used
//!   and the numbers are those of a `std` build (see [`real`]).
//! * `alloc`: heap types without `std`: `Box<dyn Vessel>`, [`DynModel`](model::DynModel),
//!   the model registry.
//! * `config`: craft descriptions in TOML and JSON ([`config`]); needs `std`.
//! * `linearize`: exact Jacobians by forward-mode automatic differentiation (`num-dual`); needs
//!   `std`.
//!
//! With `default-features = false, features = ["libm"]` the crate is `no_std` and builds for
//! `thumbv7em-none-eabihf` (Cortex-M4F) in `f32` or `f64`. A REMUS 100 in `f32` plus one RK4
//! step takes 22 412 B of flash there (`tests/embedded`, `make flash-size`; the crate README's
//! "Embedded use" section has the details).
//!
//! ## Example: a vessel model and a model-based controller
//! ```
//! use marine_core::prelude::*;
//! use marine_core::models::remus100::Remus100;
//! use nalgebra::{SVector, Vector3, Vector6};
//!
//! let auv = Remus100::new(Environment::default()).unwrap();
//! let mut x = SVector::<f64, 12>::zeros();
//! x[6] = 1.5; // u = 1.5 m/s
//! let u = Vector3::new(0.0, 0.0, 100.0); // rudder, stern plane (rad), shaft (rad/s)
//!
//! // The terms of M ν̇ + C + D + g = τ + τ_c + w at this state.
//! let body = body_from_state(AttitudeForm::Euler, 0.0, x.as_slice(), &auv.environment().current).unwrap();
//! let f = auv.forces(&body, u.as_slice()).unwrap();
//! // Feedback linearisation: the external force w that gives the acceleration a.
//! let a = Vector6::new(0.1, 0.0, 0.0, 0.0, 0.0, 0.02);
//! let w = auv.mass_matrix() * a + f.coriolis + f.damping + f.restoring - f.actuator - f.current_inertia;
//! let xdot = auv.euler().derivative_forced(0.0, &x, &u, &w).unwrap();
//! approx::assert_relative_eq!(xdot.fixed_rows::<6>(6).into_owned(), a, epsilon = 1e-10);
//! ```
//!
//! ## Example: kinematics
//! ```
//! use marine_core::kinematics::euler;
//! use nalgebra::Vector6;
//!
//! // Pose and body velocity of a craft heading north-east, pitched 5° down.
//! let eta = Vector6::new(0.0, 0.0, 10.0, 0.0, -5f64.to_radians(), 45f64.to_radians());
//! let nu = Vector6::new(2.0, 0.0, 0.0, 0.0, 0.0, 0.1);
//! let eta_dot = euler::eta_dot(&eta, &nu).unwrap();         // η̇ = J(η) ν
//! assert!((eta_dot[0] - eta_dot[1]).abs() < 1e-12);         // equal north and east speed
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
#![doc(html_root_url = "https://docs.rs/marine-core/0.1.0")]
#![cfg_attr(docsrs, feature(doc_cfg))]

#[cfg(feature = "alloc")]
extern crate alloc;

pub mod actuators;
pub mod added_mass;
pub mod ballast;
#[cfg(feature = "config")]
#[cfg_attr(docsrs, doc(cfg(feature = "config")))]
pub mod config;
pub mod coriolis;
pub mod craft;
pub mod current;
pub mod damping;
pub mod environment;
pub mod environmental;
pub mod error;
pub mod hydrodynamics;
pub mod identification;
pub mod integrators;
pub mod kinematics;
pub mod linearization;
pub mod maneuvering;
pub mod math;
pub mod model;
pub mod models;
pub mod random;
pub mod real;
pub mod restoring;
pub mod rigid_body;
pub mod simulation;
pub mod standard_models;
pub mod thrusters;
pub mod trim;
pub mod waves;
pub mod wind;

pub use environment::{Current, Environment};
pub use error::{Error, Result};
pub use real::Real;

/// Re-export of the nalgebra version used in the public API.
pub use nalgebra;

/// The model layer, the environment and the simulation loops in one import:
/// `use marine_core::prelude::*;`.
pub mod prelude {
    pub use crate::craft::Craft;
    pub use crate::integrators::FixedStep;
    pub use crate::model::{
        AttitudeForm, Body, Euler, Forces, InputSpec, Model, Quantity, Quaternion, Role, Signature,
        Vessel, VesselSignature, body_from_state,
    };
    #[cfg(feature = "alloc")]
    pub use crate::model::{DynModel, VesselModel, erase};
    #[cfg(feature = "alloc")]
    pub use crate::models::registry::{Params, by_name};
    pub use crate::simulation::{ZeroOrderHold, simulate, simulate_closed_loop, step};
    pub use crate::{Current, Environment, Error, Real, Result};
}

/// The crate README's examples, compiled and run as doctests (the file is inside the package,
/// so the published crate tests them too).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

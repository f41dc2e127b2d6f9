//! An offshore supply vessel (OSV): 83 m long, 18 m beam, 5 m draft, with two bow tunnel
//! thrusters and two stern azimuth thrusters (MSS `CRAFT/SHIP/models/osv.m`, Fossen 2024; the
//! nonlinear 6-DOF model of Fossen 2021, eqs. 6.111–6.116).
//!
//! ```text
//! η̇ = J(η) ν
//! ν̇ = ν̇_c + M⁻¹ (τ_thr + τ_drag + τ_crossflow − (C_RB(ν_r) + C_A(ν_r) + D) ν_r − G η)
//! ```
//!
//! * `M = M_RB + M_A`: `M_RB` from the mass `m = ρ C_b L B T` and the radii of gyration
//!   `R₄₄ = 0.35 B`, `R₅₅ = R₆₆ = 0.25 L` about the CG at `r_bg = [−4.5, 0, −1.2]` m; `M_A` the
//!   low-frequency added mass MSS derived from its look-alike supply vessel (`supply.mat`,
//!   `computeManeuveringModel`).
//! * `G` the linear restoring matrix (MSS `Gmtrx`) from `∇`, `A_wp = C_w B L`, `GM_T`, `GM_L`
//!   (Munro-Smith's `I_T`, `KB` from Fossen 2021 eqs. 4.37–4.38, `I_L = 0.7 L³B/12`) and the
//!   centre of flotation at `x_F = −0.5 m`.
//! * `D` the linear damping of [`linear_damping_from_time_constants`] (MSS `Dmtrx`) with
//!   `T₁ = T₂ = 100 s`, `T₆ = 1 s`, `ζ₄ = 0.15`, `ζ₅ = 0.3` and its surge entry set to zero;
//!   surge is damped by [`surge_damping`](surge_damping()) (MSS `forceSurgeDamping`, quadratic coefficient from
//!   the maximum thrust `τ_max = K₃ + K₄` at `U_max = 7.7 m/s`).
//! * `τ_crossflow` the strip-theory cross-flow drag with Hoerner's coefficient
//!   ([`cross_flow_drag`](cross_flow_drag()), MSS `crossFlowDrag`).
//! * `τ_thr = [X, Y, 0, 0, 0, N]`, `[X, Y, N] = T(α) K |n| n` (MSS `thrConfig`), with the
//!   thruster coefficients `Kᵢ = T_max,i / n_max,i²`, so that each thruster gives its maximum
//!   thrust `T_max = [300, 300, 420, 655] kN` at its maximum speed
//!   `n_max = [140, 140, 150, 200] rpm`, at `l_x = [37, 35, −L/2, −L/2]` m,
//!   `l_y = [0, 0, 7, −7]` m.
//!
//! All parameters are the fields of [`OsvParameters`], whose [`Default`] is MSS's vessel.
//!
//! ## Differences from MSS (deliberate)
//! * **Parameters per vessel.** MSS keeps the vessel in a `persistent` variable, so every OSV in
//!   a MATLAB session has the same parameters (the first call fixes them). Here each [`Osv`]
//!   holds its own [`OsvParameters`].
//! * **`C_A(ν_r)`.** MSS evaluates the added-mass Coriolis matrix at `ν` and multiplies it by
//!   `ν_r`; the equations of motion (Fossen 2021, eq. 6.111) have `C_A(ν_r) ν_r`.
//! * **Units.** Propeller speeds in rad/s. MSS's help text says rps, but its `K_thr` divides by
//!   `n_max²` in rpm, so MSS's input is in rpm; the limits are converted once in [`Osv::new`].
//! * **Current in `{b}` at any attitude**: `ν_c = [R(Θ)ᵀ v_cⁿ; 0₃]` including a vertical
//!   current (MSS rotates the horizontal current by the yaw angle only; equal when
//!   `φ = θ = 0` and `w_c = 0`).
//! * Cross-flow drag by the trapezoidal rule, surge damping odd in `u_r` (see
//!   [`cross_flow_drag`](cross_flow_drag()) and [`surge_damping`](surge_damping())); one density and gravity from the
//!   [`Environment`] (MSS hard-codes 1025 kg/m³ and 9.81 m/s² in three files).
//!
//! Not changed (as MSS): the restoring force is linear, `G η`, with Euler angles; the 13-state
//! quaternion form evaluates that same `G η` at the Euler angles of its quaternion
//! (`Θ = Θ(q)`), so the two forms give the same trajectories, and only its kinematics are
//! singularity-free. No thruster saturation (MSS applies none either; the commands are the
//! caller's business).

use nalgebra::{Matrix3x4, Matrix6, SVector, Vector2, Vector3, Vector4, Vector6};

use crate::damping::{Hydrostatics, linear_damping_from_time_constants};
use crate::error::{Error, Result, check_finite};
use crate::hydrodynamics::{
    CrossFlowDragModel, SurgeQuadratic, cross_flow_drag, surge_damping, surge_damping_blend,
};
use crate::math::mul6;
use crate::model::{
    Body, Forces, Inertia, InputSpec, Role, Vessel, VesselSignature, relative_velocity_terms,
    vessel_accessors, vessel_cast, vessel_forms,
};
use crate::real::{Real, cst, to_f64};
use crate::restoring::restoring_matrix;
use crate::rigid_body::{RigidBody, inertia_from_radii_of_gyration};
use crate::thrusters::{ThrusterKind, configuration_matrix_3dof};
use crate::{Environment, coriolis};

/// Names of the 12 states `[η; ν]`, in order.
pub const STATE_NAMES: [&str; 12] = [
    "x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r",
];
/// Names of the six inputs: the speeds of bow tunnel thrusters 1, 2 and stern azimuth thrusters
/// 1, 2 (rad/s) and the two azimuth angles (rad).
pub const INPUT_NAMES: [&str; 6] = ["n1", "n2", "n3", "n4", "alpha1", "alpha2"];

const RPM: f64 = core::f64::consts::PI / 30.0;

/// The parameters of an [`Osv`] (SI units); [`Default`] is MSS `osv.m`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OsvParameters<T: Real = f64> {
    /// Length `L` (m); MSS 83.
    pub length: T,
    /// Beam `B` (m); MSS 18.
    pub beam: T,
    /// Draft `T` (m); MSS 5.
    pub draft: T,
    /// Block coefficient `C_b = ∇/(L B T)`, in (0, 1]; MSS 0.65.
    pub block_coefficient: T,
    /// Water-plane area coefficient `C_w = A_wp/(L B)`, in (0, 1]; MSS 0.8.
    pub waterplane_coefficient: T,
    /// CG relative to the CO `r_bg` (m); MSS `[−4.5, 0, −1.2]`.
    pub r_bg: Vector3<T>,
    /// Longitudinal centre of flotation `x_F` (m, from the CO); MSS −0.5.
    pub lcf: T,
    /// Radii of gyration `[R₄₄, R₅₅, R₆₆]` (m) about the CG; MSS `[0.35 B, 0.25 L, 0.25 L]`.
    pub radii_of_gyration: Vector3<T>,
    /// The added-mass matrix `M_A` (kg, kg·m, kg·m²), symmetric; MSS's low-frequency values
    /// from `supply.mat`.
    pub added_mass: Matrix6<T>,
    /// Time constants `[T₁, T₂, T₆]` (s) for the linear damping; MSS `[100, 100, 1]`.
    pub time_constants: Vector3<T>,
    /// Relative damping ratios `[ζ₄, ζ₅]` in roll and pitch; MSS `[0.15, 0.3]`.
    pub damping_ratios: Vector2<T>,
    /// Maximum thrust of each thruster (N); MSS `[300e3, 300e3, 420e3, 655e3]`.
    pub max_thrust: Vector4<T>,
    /// Speed of each thruster at its maximum thrust (rad/s); MSS `[140, 140, 150, 200]` rpm.
    pub max_shaft_speed: Vector4<T>,
    /// Thruster x-coordinates (m); MSS `[37, 35, −L/2, −L/2]`.
    pub thruster_x: Vector4<T>,
    /// Thruster y-coordinates (m); MSS `[0, 0, 7, −7]`.
    pub thruster_y: Vector4<T>,
    /// Maximum cruise speed at the maximum surge thrust (m/s); MSS 7.7.
    pub max_speed: T,
}

impl<T: Real> Default for OsvParameters<T> {
    fn default() -> Self {
        let c = |x: f64| cst::<T>(x);
        let (l, b) = (c(83.0), c(18.0));
        #[rustfmt::skip]
        let added_mass = Matrix6::new(
            c(0.0006), c(0.0), c(0.0), c(0.0), c(0.0), c(0.0),
            c(0.0), c(0.0020), c(0.0), c(0.0031), c(0.0), c(-0.0091),
            c(0.0), c(0.0), c(0.0083), c(0.0), c(0.0907), c(0.0),
            c(0.0), c(0.0031), c(0.0), c(0.0748), c(0.0), c(-0.1127),
            c(0.0), c(0.0), c(0.0907), c(0.0), c(3.9875), c(0.0),
            c(0.0), c(-0.0091), c(0.0), c(-0.1127), c(0.0), c(1.2416),
        ) * c(1e9);
        Self {
            length: l,
            beam: b,
            draft: c(5.0),
            block_coefficient: c(0.65),
            waterplane_coefficient: c(0.8),
            r_bg: Vector3::new(c(-4.5), c(0.0), c(-1.2)),
            lcf: c(-0.5),
            radii_of_gyration: Vector3::new(c(0.35) * b, c(0.25) * l, c(0.25) * l),
            added_mass,
            time_constants: Vector3::new(c(100.0), c(100.0), c(1.0)),
            damping_ratios: Vector2::new(c(0.15), c(0.3)),
            max_thrust: Vector4::new(c(300e3), c(300e3), c(420e3), c(655e3)),
            max_shaft_speed: Vector4::new(c(140.0), c(140.0), c(150.0), c(200.0)) * c(RPM),
            thruster_x: Vector4::new(c(37.0), c(35.0), -l / c(2.0), -l / c(2.0)),
            thruster_y: Vector4::new(c(0.0), c(0.0), c(7.0), c(-7.0)),
            max_speed: c(7.7),
        }
    }
}

/// The offshore supply vessel (MSS `osv`), a [`Vessel`] with the forms `Model<T, 12, 6>`
/// (Euler angles) and `Model<T, 13, 6>` (unit quaternion), with every constant matrix
/// computed once in [`new`](Osv::new).
///
/// State `x = [η; ν]` (Euler angles; 13 numbers with a quaternion), input `u = [n₁, n₂, n₃, n₄, α₁, α₂]`: the speeds of the
/// two bow tunnel and the two stern azimuth thrusters (rad/s; MSS: rpm) and the azimuth angles
/// (rad). See the [module documentation](self) for the equations and the differences from MSS.
///
/// # Example
/// ```
/// use marine_core::models::osv::{Osv, OsvParameters};
/// use marine_core::model::Model;
/// use marine_core::Environment;
/// use nalgebra::SVector;
///
/// let ship = Osv::new(OsvParameters::default(), Environment::default()).unwrap();
/// let rpm = core::f64::consts::PI / 30.0;
/// let u = SVector::<f64, 6>::from_column_slice(&[0.0, 0.0, 150.0 * rpm, 200.0 * rpm, 0.0, 0.0]);
/// let x = SVector::<f64, 12>::zeros(); // [η; ν] with Euler angles (13 states: quaternion)
/// let xdot = ship.derivative(0.0, &x, &u).unwrap();
/// // Full thrust of both azimuths from rest: X = 420 kN + 655 kN, and ν̇ = M⁻¹ τ_thr.
/// let tau = ship.thrust(&u).unwrap();
/// approx::assert_relative_eq!(tau[0], 1.075e6, max_relative = 1e-12);
/// let nu_dot = ship.mass_matrix().try_inverse().unwrap() * tau;
/// approx::assert_relative_eq!(xdot.fixed_rows::<6>(6).into_owned(), nu_dot, max_relative = 1e-9);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Osv<T: Real = f64> {
    params: OsvParameters<T>,
    env: crate::model::ModelEnvironment<T>,
    mass: T,
    wetted_surface: T,
    gm: Vector2<T>,
    body: RigidBody<T>,
    inertia: Inertia<T>,
    d: Matrix6<T>,
    g: Matrix6<T>,
    k_thr: Vector4<T>,
    thrust_max: T,
    /// The speed-independent surge damping coefficients `(X_u, X_|u|u)` (kg/s, kg/m).
    surge: (T, T),
}

fn positive<T: Real>(name: &'static str, x: T) -> Result<()> {
    check_finite(name, [x].iter())?;
    if x > T::zero() {
        Ok(())
    } else {
        Err(Error::OutOfRange {
            name,
            value: to_f64(x),
            expected: "> 0",
        })
    }
}

impl<T: Real> Osv<T> {
    /// Builds the vessel from `params` in `env` (density, gravity, current): the hydrostatics
    /// (`∇ = C_b L B T`, `m = ρ∇`, `A_wp`, `KB`, `BM`, `GM`), `G`, `M_RB`, `M`, `M⁻¹`, `D` and the
    /// thruster coefficients, following MSS `osv.m`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a dimension, radius, time constant, thrust, shaft speed or
    /// maximum speed `≤ 0`, a coefficient outside (0, 1] or a negative damping ratio;
    /// [`Error::NonFinite`]; [`Error::MetacentricallyUnstable`] when `GM_T ≤ 0` or `GM_L ≤ 0`;
    /// [`Error::NotSymmetric`] for an asymmetric `M_A`; [`Error::NotPositiveDefinite`] when
    /// `M_RB + M_A` is not; errors of [`Environment::validate`].
    pub fn new(params: OsvParameters<T>, env: Environment<T>) -> Result<Self> {
        env.validate()?;
        let p = params;
        let c = |x: f64| cst::<T>(x);
        for (name, v) in [
            ("length", p.length),
            ("beam", p.beam),
            ("draft", p.draft),
            ("block_coefficient", p.block_coefficient),
            ("waterplane_coefficient", p.waterplane_coefficient),
            ("max_speed", p.max_speed),
        ] {
            positive(name, v)?;
        }
        for (name, v) in [
            ("block_coefficient", p.block_coefficient),
            ("waterplane_coefficient", p.waterplane_coefficient),
        ] {
            if v > T::one() {
                return Err(Error::OutOfRange {
                    name,
                    value: to_f64(v),
                    expected: "in (0, 1]",
                });
            }
        }
        for v in p.radii_of_gyration.iter() {
            positive("radii_of_gyration", *v)?;
        }
        for v in p.time_constants.iter() {
            positive("time_constants", *v)?;
        }
        for v in p.max_thrust.iter() {
            positive("max_thrust", *v)?;
        }
        for v in p.max_shaft_speed.iter() {
            positive("max_shaft_speed", *v)?;
        }
        check_finite("r_bg", p.r_bg.iter())?;
        check_finite("lcf", [p.lcf].iter())?;
        check_finite("thruster_x", p.thruster_x.iter())?;
        check_finite("thruster_y", p.thruster_y.iter())?;
        check_finite("added_mass", p.added_mass.iter())?;
        check_finite("damping_ratios", p.damping_ratios.iter())?;
        let asym = (p.added_mass - p.added_mass.transpose()).amax();
        let tol = c(1e-9) * p.added_mass.amax();
        if asym > tol {
            return Err(Error::NotSymmetric {
                name: "added_mass",
                asymmetry: to_f64(asym),
                tolerance: to_f64(tol),
            });
        }

        let (l, b, t) = (p.length, p.beam, p.draft);
        let wetted_surface = l * b + c(2.0) * t * b;
        let nabla = p.block_coefficient * l * b * t;
        let mass = env.water_density * nabla;
        let cw = p.waterplane_coefficient;
        let awp = cw * b * l;
        let kb = (c(5.0) * t / c(2.0) - nabla / awp) / c(3.0);
        let k_munro_smith = c(6.0) * cw * cw * cw / ((T::one() + cw) * (T::one() + c(2.0) * cw));
        let r_bb_z = t - kb;
        let bg = r_bb_z - p.r_bg.z;
        let i_t = k_munro_smith * b * b * b * l / c(12.0);
        let i_l = c(0.7) * l * l * l * b / c(12.0);
        let gm_t = i_t / nabla - bg;
        let gm_l = i_l / nabla - bg;
        for (name, gm) in [("GM_T", gm_t), ("GM_L", gm_l)] {
            if gm <= T::zero() {
                return Err(Error::MetacentricallyUnstable {
                    name,
                    gm: to_f64(gm),
                    gm_min: 0.0,
                });
            }
        }
        let g = restoring_matrix(&env, nabla, awp, gm_t, gm_l, p.lcf, &Vector3::zeros())?;
        let inertia = inertia_from_radii_of_gyration(mass, &p.radii_of_gyration);
        let body = RigidBody::new(mass, p.r_bg, inertia)?;
        let m_rb = *body.mass_matrix();
        let inertia = Inertia::positive_definite(m_rb, p.added_mass)?;
        let mut d = linear_damping_from_time_constants(
            &p.time_constants,
            &p.damping_ratios,
            &m_rb,
            &p.added_mass,
            &Hydrostatics::floating(g),
        )?;
        // Surge is damped by the blended linear/quadratic surge damping instead.
        d[(0, 0)] = T::zero();
        let k_thr = p
            .max_thrust
            .component_div(&p.max_shaft_speed.component_mul(&p.max_shaft_speed));
        let thrust_max = p.max_thrust[2] + p.max_thrust[3];
        let surge = surge_damping(
            T::zero(),
            mass,
            wetted_surface,
            p.length,
            p.time_constants[0],
            SurgeQuadratic::MaxThrust {
                u_max: p.max_speed,
                thrust_max,
            },
            &env,
        )?;
        Ok(Self {
            params,
            env: env.into(),
            mass,
            wetted_surface,
            gm: Vector2::new(gm_t, gm_l),
            body,
            inertia,
            d,
            g,
            k_thr,
            thrust_max,
            surge: (surge.x_u, surge.x_uu),
        })
    }

    /// The parameters the vessel was built from.
    pub fn parameters(&self) -> &OsvParameters<T> {
        &self.params
    }

    /// The mass `m = ρ C_b L B T` (kg).
    pub fn mass(&self) -> T {
        self.mass
    }

    /// The metacentric heights `[GM_T, GM_L]` (m).
    pub fn metacentric_heights(&self) -> Vector2<T> {
        self.gm
    }

    /// The rigid body (mass, CG, inertia).
    pub fn rigid_body(&self) -> &RigidBody<T> {
        &self.body
    }

    vessel_accessors!(inherent:
        environment,
        /// MSS's third output.
        mass_matrix,
        rigid_body_mass_matrix,
        /// Here `D₁₁ = 0` (surge is in [`surge_damping`](surge_damping())).
        damping_matrix,
        restoring_matrix,
    );

    /// The thruster coefficients `Kᵢ = T_max,i / n_max,i²` (N·s²/rad²).
    pub fn thruster_coefficients(&self) -> &Vector4<T> {
        &self.k_thr
    }

    /// The speed `U = √(u² + v²)` (m/s), MSS's second output.
    pub fn speed(&self, x: &SVector<T, 12>) -> T {
        (x[6] * x[6] + x[7] * x[7]).sqrt()
    }

    /// The thrust `τ_thr = [X, Y, 0, 0, 0, N]` (N, N·m) for the input `u = [n₁…n₄, α₁, α₂]`:
    /// `[X, Y, N] = T(α) K |n| n`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite angles.
    pub fn thrust(&self, u: &SVector<T, 6>) -> Result<Vector6<T>> {
        let p = &self.params;
        let t: Matrix3x4<T> = configuration_matrix_3dof(
            &[
                ThrusterKind::Tunnel,
                ThrusterKind::Tunnel,
                ThrusterKind::Azimuth(u[4]),
                ThrusterKind::Azimuth(u[5]),
            ],
            &[
                p.thruster_x[0],
                p.thruster_x[1],
                p.thruster_x[2],
                p.thruster_x[3],
            ],
            &[
                p.thruster_y[0],
                p.thruster_y[1],
                p.thruster_y[2],
                p.thruster_y[3],
            ],
        )?;
        let f = Vector4::new(
            u[0].abs() * u[0],
            u[1].abs() * u[1],
            u[2].abs() * u[2],
            u[3].abs() * u[3],
        )
        .component_mul(&self.k_thr);
        let tau = t * f;
        Ok(Vector6::new(
            tau[0],
            tau[1],
            T::zero(),
            T::zero(),
            T::zero(),
            tau[2],
        ))
    }

    /// The force terms without the current's inertial force (see [`Vessel::forces`]); `G η`
    /// at the Euler angles of the pose (`Θ(q)` in the quaternion form).
    #[inline(always)]
    fn terms(&self, body: &Body<'_, T>, u: &SVector<T, 6>) -> Result<Forces<T>> {
        let p = &self.params;
        let nu_r = body.nu_r();
        // MSS `forceSurgeDamping` with the maximum-thrust quadratic coefficient: its
        // coefficients do not depend on the speed, so only the blend is evaluated here.
        let tau_drag = Vector6::new(
            surge_damping_blend(nu_r[0], self.surge.0, self.surge.1),
            T::zero(),
            T::zero(),
            T::zero(),
            T::zero(),
            T::zero(),
        );
        let tau_cf = cross_flow_drag(
            p.length,
            p.beam,
            p.draft,
            &nu_r,
            CrossFlowDragModel::Hoerner,
            &self.env,
        )?;
        // C_RB(ν_r) ν_r equals C_RB(ω) ν_r of MSS's linear-velocity-independent form.
        let c_rb = coriolis::force(&self.inertia.m_rb, &nu_r);
        let c_a = coriolis::force(&p.added_mass, &nu_r);
        Ok(Forces {
            coriolis: c_rb + c_a,
            damping: mul6(&self.d, &nu_r) - tau_drag - tau_cf,
            restoring: mul6(&self.g, &body.eta_euler()),
            actuator: self.thrust(u)?,
            current_inertia: Vector6::zeros(),
        })
    }
}

/// Name and inputs of the OSV (no actuator states, no saturation: MSS applies none). The
/// tunnel-thruster speeds `n₁`, `n₂` push to starboard and turn the bow to starboard
/// ([`Role::Other`]); the azimuth-thruster speeds `n₃`, `n₄` push ahead at `α = 0`
/// ([`Role::Shaft`], `sign = +1`); the azimuth angles `α₁`, `α₂` ([`Role::Other`]) turn the
/// thrust to starboard, so with thrust ahead a positive angle turns the ship to port.
pub const SIGNATURE: VesselSignature = VesselSignature {
    name: "osv",
    inputs: &[
        InputSpec::free("n1", "rad/s", Role::Other),
        InputSpec::free("n2", "rad/s", Role::Other),
        InputSpec::limited(
            "n3",
            "rad/s",
            Role::Shaft,
            f64::NEG_INFINITY,
            f64::INFINITY,
            1,
        ),
        InputSpec::limited(
            "n4",
            "rad/s",
            Role::Shaft,
            f64::NEG_INFINITY,
            f64::INFINITY,
            1,
        ),
        InputSpec::free("alpha1", "rad", Role::Other),
        InputSpec::free("alpha2", "rad", Role::Other),
    ],
    actuator_states: &[],
};

/// The terms of the OSV (MSS `osv`, Fossen 2021 eqs. 6.111–6.116), which writes
/// `M ν̇_r + C_RB(ν_r) ν_r + C_A(ν_r) ν_r + D ν_r + G η = τ_thr + τ_drag + τ_crossflow`: in
/// [`Forces`], `coriolis = C_RB(ν_r) ν_r + C_A(ν_r) ν_r` (MSS `m2c` of `M_RB` and `M_A`),
/// `damping = D ν_r − τ_drag − τ_crossflow` (the linear `D` with `D₁₁ = 0`, the blended surge
/// damping, the strip-theory cross-flow drag), `restoring = G η` (linear, at the Euler angles of
/// the pose), `actuator = τ_thr` and `current_inertia = M ν̇_c` (the model writes `M ν̇_r`).
impl<T: Real> Vessel<T> for Osv<T> {
    vessel_accessors!(SIGNATURE);

    relative_velocity_terms!(
        |self, body, u| self.terms(body, &SVector::<T, 6>::from_column_slice(u))?
    );
}

vessel_forms!(Osv, SIGNATURE, inputs = 6, euler = 12, quaternion = 13);

/// Names of the 13 quaternion states `[p; q; ν]` (scalar-first quaternion at index 3).
pub const STATE_NAMES_QUATERNION: [&str; 13] =
    crate::model::quaternion_state_names::<12, 13>(&STATE_NAMES);

/// The OSV parameters on another scalar, every field converted (same units).
impl<T: Real> crate::model::Cast for OsvParameters<T> {
    type On<S: Real> = OsvParameters<S>;

    fn cast<S: Real>(&self) -> Result<OsvParameters<S>> {
        use crate::model::recast;
        Ok(OsvParameters {
            length: recast(self.length),
            beam: recast(self.beam),
            draft: recast(self.draft),
            block_coefficient: recast(self.block_coefficient),
            waterplane_coefficient: recast(self.waterplane_coefficient),
            r_bg: self.r_bg.map(recast),
            lcf: recast(self.lcf),
            radii_of_gyration: self.radii_of_gyration.map(recast),
            added_mass: self.added_mass.map(recast),
            time_constants: self.time_constants.map(recast),
            damping_ratios: self.damping_ratios.map(recast),
            max_thrust: self.max_thrust.map(recast),
            max_shaft_speed: self.max_shaft_speed.map(recast),
            thruster_x: self.thruster_x.map(recast),
            thruster_y: self.thruster_y.map(recast),
            max_speed: recast(self.max_speed),
        })
    }
}

vessel_cast!(
    /// The OSV on another scalar with its own [`OsvParameters`] (every field converted).
    Osv,
    |self| {
        Osv::new(
            crate::model::Cast::cast(&self.params)?,
            crate::model::Cast::cast(self.environment())?,
        )
    }
);

#[cfg(test)]
mod quaternion_tests {
    use super::*;
    use crate::model::Model;
    use crate::model::testing::{check_same_trajectory, to_quaternion_state};

    #[test]
    fn euler_and_quaternion_forms_give_the_same_trajectory() {
        let env = Environment {
            current: crate::Current {
                speed: 0.4,
                direction: 0.8,
                vertical: 0.0,
            },
            ..Default::default()
        };
        let ship = Osv::new(OsvParameters::default(), env).unwrap();
        let x0 = SVector::<f64, 12>::from_column_slice(&[
            0.0, 0.0, 0.1, 0.05, -0.02, 0.3, 2.0, 0.2, 0.0, 0.01, 0.0, 0.02,
        ]);
        let cmd = SVector::<f64, 6>::from_column_slice(&[10.0, -5.0, 15.0, 15.0, 0.1, 0.1]);
        let e = check_same_trajectory::<_, 12, 13, 6>(&ship, &x0, &cmd, 0.05, 600, 1e-7);
        assert!(e[6] > 2.0, "the thrusters push the ship ahead");
        let mut bad = to_quaternion_state::<12, 13>(&x0);
        bad[3] = 2.0;
        assert!(Model::<f64, 13, 6>::derivative(&ship, 0.0, &bad, &cmd).is_err());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrators::FixedStep;
    use crate::model::Model;
    use crate::model::testing::{VesselCase, check_vessel_case, finite_f32_derivative};
    use crate::simulation::simulate;
    use approx::assert_relative_eq;

    fn ship() -> Osv<f64> {
        Osv::new(OsvParameters::default(), Environment::default()).unwrap()
    }

    fn u(v: [f64; 6]) -> SVector<f64, 6> {
        SVector::<f64, 6>::from_column_slice(&v)
    }

    #[test]
    fn shared_vessel_checks_with_a_current() {
        let mut s = ship();
        let rpm = core::f64::consts::PI / 30.0;
        let (a, b) = (140.0 * rpm, 3.0);
        let inputs = [
            (-a, a),
            (-a, a),
            (-150.0 * rpm, 150.0 * rpm),
            (-200.0 * rpm, 200.0 * rpm),
            (-b, b),
            (-b, b),
        ];
        let x = SVector::<f64, 12>::from_column_slice(&[
            0.0, 0.0, 0.1, 0.02, 0.01, 0.3, 3.0, 0.2, 0.0, 0.0, 0.0, 0.01,
        ]);
        let case = VesselCase::new(4.0, x, u([5.0, -3.0, 12.0, 14.0, 0.1, -0.1]), inputs).names(
            &STATE_NAMES,
            &STATE_NAMES_QUATERNION,
            &INPUT_NAMES,
        );
        check_vessel_case::<_, 12, 13, 6>(&mut s, &case);
        let sig = s.quaternion().signature();
        assert_eq!((sig.n_x(), sig.n_u()), (13, 6));
        assert_eq!(sig.input_index(crate::model::Role::Shaft), Some(2));
        // At forward speed: the azimuths push ahead (sign +1); with thrust ahead a positive
        // azimuth angle turns the ship to port, a bow tunnel thruster to starboard.
        let mut x0 = SVector::<f64, 12>::zeros();
        x0[6] = 3.0;
        let f = |v: [f64; 6]| s.euler().derivative(0.0, &x0, &u(v)).unwrap();
        let n = 150.0 * rpm;
        assert_eq!(sig.inputs[2].sign, 1);
        assert!(f([0.0, 0.0, n, n, 0.0, 0.0])[6] > f([0.0; 6])[6]);
        assert!(f([0.0, 0.0, n, n, 0.3, 0.3])[11] < 0.0);
        assert!(f([n, n, 0.0, 0.0, 0.0, 0.0])[11] > 0.0);
    }

    #[test]
    fn main_data_as_mss() {
        let s = ship();
        // MSS osv(): m = 1025 × 0.65 × 83 × 18 × 5, GM_T ≈ 2.3 m (its printed main data).
        assert_relative_eq!(s.mass(), 1025.0 * 0.65 * 83.0 * 18.0 * 5.0);
        let gm = s.metacentric_heights();
        assert!(gm[0] > 0.5 && gm[1] > 50.0, "{gm}");
        let mm = s.mass_matrix();
        assert_relative_eq!(*mm, mm.transpose(), epsilon = 1e-3);
        assert_eq!(s.damping_matrix()[(0, 0)], 0.0);
        // Each thruster reaches its maximum thrust at its maximum speed.
        let k = s.thruster_coefficients();
        let p = OsvParameters::<f64>::default();
        for i in 0..4 {
            assert_relative_eq!(k[i] * p.max_shaft_speed[i].powi(2), p.max_thrust[i]);
        }
        // Tunnel thrusters at full speed: sway force and yaw moment.
        let n1 = p.max_shaft_speed[0];
        let tau = s.thrust(&u([n1, n1, 0.0, 0.0, 0.0, 0.0])).unwrap();
        assert_relative_eq!(tau[1], 600e3);
        assert_relative_eq!(tau[5], 300e3 * 37.0 + 300e3 * 35.0);
    }

    #[test]
    fn two_vessels_with_different_parameters_differ() {
        // MSS keeps the parameters in a persistent variable: a second OSV cannot differ.
        let a = ship();
        let heavier = OsvParameters {
            block_coefficient: 0.75,
            max_thrust: Vector4::new(300e3, 300e3, 500e3, 700e3),
            ..OsvParameters::default()
        };
        let b = Osv::new(heavier, Environment::default()).unwrap();
        let x = SVector::<f64, 12>::from_column_slice(&[
            0.0, 0.0, 0.1, 0.02, 0.01, 0.3, 3.0, 0.2, 0.0, 0.0, 0.0, 0.01,
        ]);
        let rpm = core::f64::consts::PI / 30.0;
        let cmd = u([0.0, 0.0, 120.0 * rpm, 150.0 * rpm, 0.1, -0.1]);
        let fa = a.derivative(0.0, &x, &cmd).unwrap();
        let fb = b.derivative(0.0, &x, &cmd).unwrap();
        assert!((fa - fb).amax() > 1e-4, "{fa} vs {fb}");
        assert!(b.mass() > a.mass());
        // And the first is unchanged by building the second.
        assert_eq!(a.derivative(0.0, &x, &cmd).unwrap(), fa);
        assert_eq!(*a.parameters(), OsvParameters::default());
    }

    #[test]
    fn unforced_motion_decays() {
        let s = ship();
        let x0 = SVector::<f64, 12>::from_column_slice(&[
            0.0, 0.0, 0.5, 0.05, 0.02, 0.0, 2.0, 0.5, 0.1, 0.02, 0.01, 0.02,
        ]);
        let inputs = [SVector::<f64, 6>::zeros(); 600];
        let mut out = [SVector::<f64, 12>::zeros(); 601];
        simulate(&s, FixedStep::Rk4, 0.0, 0.1, &x0, &inputs, &mut out).unwrap();
        let energy = |x: &SVector<f64, 12>| {
            let nu: Vector6<f64> = x.fixed_rows::<6>(6).into_owned();
            let eta: Vector6<f64> = x.fixed_rows::<6>(0).into_owned();
            coriolis::kinetic_energy(s.mass_matrix(), &nu)
                + 0.5 * eta.dot(&(s.restoring_matrix() * eta))
        };
        let e0 = energy(&out[0]);
        let e1 = energy(&out[600]);
        assert!(e1 < 0.5 * e0, "{e0} -> {e1}");
    }

    #[test]
    fn bad_parameters_are_rejected() {
        let env = Environment::default();
        let bad = |p: OsvParameters<f64>| Osv::new(p, env).is_err();
        let d = OsvParameters::<f64>::default();
        assert!(bad(OsvParameters { length: 0.0, ..d }));
        assert!(bad(OsvParameters {
            block_coefficient: 1.2,
            ..d
        }));
        assert!(bad(OsvParameters {
            beam: f64::NAN,
            ..d
        }));
        assert!(bad(OsvParameters {
            max_shaft_speed: Vector4::new(1.0, 1.0, 0.0, 1.0),
            ..d
        }));
        let mut ma = d.added_mass;
        ma[(1, 5)] += 1e7;
        assert!(matches!(
            Osv::new(
                OsvParameters {
                    added_mass: ma,
                    ..d
                },
                env
            ),
            Err(Error::NotSymmetric { .. })
        ));
        // A CG far above the CB: negative GM_T.
        assert!(matches!(
            Osv::new(
                OsvParameters {
                    r_bg: Vector3::new(-4.5, 0.0, -12.0),
                    ..d
                },
                env
            ),
            Err(Error::MetacentricallyUnstable { .. })
        ));
        let s = ship();
        let mut x = SVector::<f64, 12>::zeros();
        x[7] = f64::NAN;
        assert!(s.derivative(0.0, &x, &SVector::zeros()).is_err());
    }

    #[test]
    fn runs_in_f32() {
        let s = Osv::<f32>::new(OsvParameters::default(), Environment::default()).unwrap();
        let u = SVector::<f32, 6>::from_column_slice(&[5.0, 5.0, 10.0, 10.0, 0.1, 0.1]);
        finite_f32_derivative::<_, 12, 6>(&s, 2.0, &[], &u);
    }
}

//! The REMUS 100 AUV: a 1.6 m, 19 cm diameter, 31.9 kg torpedo-shaped vehicle with one tail
//! rudder, a pair of stern planes and a single-screw propeller (MSS `CRAFT/AUV/models/remus100.m`,
//! Fossen 2021/2027 ch. 8; propulsion and drag calibrated with Allen, Vorus & Prestero, "Propulsion
//! system performance enhancements on REMUS AUVs", OCEANS 2000, doi:10.1109/OCEANS.2000.882209;
//! vehicle data from Prestero, MSc thesis, MIT/WHOI 2001, as cited by MSS).
//!
//! The hull is a prolate spheroid whose semi-axes are scaled by 1.0096 so that its displaced mass
//! is 31.9 kg; the vehicle is neutrally buoyant (`W = B`) with the CG 2 cm below the CO = CB.
//! Equations of motion (Fossen 2021, eq. 10.138 with an irrotational current):
//!
//! ```text
//! η̇ = J(η) ν
//! ν̇ = ν̇_c + M⁻¹ (τ + τ_liftdrag + τ_crossflow − C(ν, ν_r) ν_r − D ν_r − g(η))
//! ```
//!
//! with `M = M_RB + M_A`, `C = C_RB(ω) + C_A(ν_r)` (Munk moments removed as in MSS), `D` a linear
//! low-speed damping whose surge term fades as `exp(−3 U_g)`, `τ_liftdrag` the hull lift and
//! drag, `τ_crossflow` the cylinder cross-flow drag and `τ` the rudder, stern-plane and propeller
//! forces. The maximum speed 2.5 m/s is reached at 1525 rpm in still water (MSS).
//!
//! ## Differences from MSS (deliberate)
//! * **Speed over ground.** MSS computes `U_g = sqrt(u^1 + v²)` (an exponent 1 where a square is
//!   meant): it is wrong at every forward speed except 1 m/s and complex for any astern speed,
//!   so the derivative turns complex. Here `U_g = √(u² + v²)`, always real.
//! * **One density and one gravity.** MSS mixes ρ = 1026 kg/m³ (`remus100`, `imlay61`,
//!   `forceLiftDrag`) with 1025 kg/m³ (`spheroid`, `crossFlowDrag`) and uses the WGS-84 gravity at
//!   63.45° N. Here `ρ`, `g` and the kinematic viscosity all come from the [`Environment`]; the
//!   mass follows from `ρ` (`m = 4/3 π ρ a b²`, so the vehicle stays neutrally buoyant).
//! * **Cross-flow drag** is [`cross_flow_drag()`] with [`CrossFlowDragModel::Cylinder`]: the
//!   trapezoidal rule and a Reynolds number based on the diameter (see their documentation).
//! * **Current in `{b}` at any attitude.** MSS rotates the current by the yaw angle only,
//!   `v_c = [V_c cos(β_c − ψ), V_c sin(β_c − ψ), w_c]`, and keeps only the yaw-rate part of
//!   `ν̇_c`. Here `ν_c = [R(Θ)ᵀ v_cⁿ; 0₃]` and `ν̇_c = [−ω × v_c^b; 0₃]` (the project convention),
//!   which equal MSS's expressions when `φ = θ = 0` and `p = q = 0`.
//! * **Units.** The propeller speed input is in rad/s (MSS: rpm); the limit 1525 rpm is converted
//!   once in the constructor.
//!
//! Not changed (as MSS): the propeller advance speed uses the speed over ground `U`, not the
//! speed through the water; astern (`u_r < 0`) the hull lift model sees an angle of attack near
//! ±π, so it produces a lift force although the flow is along the hull axis.

use nalgebra::{SVector, Vector3, Vector6};

use crate::Environment;
use crate::added_mass::coriolis_force_without_munk;
use crate::error::Result;
use crate::hydrodynamics::{
    CrossFlowDragModel, cross_flow_drag, lift_drag_force_from_velocity, spheroid_added_mass,
    spheroid_coriolis_force, spheroid_inertia, spheroid_mass, spheroid_rigid_body,
};
use crate::model::{
    Body, Forces, Inertia, InputSpec, Role, Vessel, VesselSignature, relative_velocity_terms,
    vessel_accessors, vessel_cast, vessel_forms,
};
use crate::real::{Real, cst};
use crate::restoring::restoring_rotation;

/// Names of the 12 Euler-angle states `[η; ν]`, in order.
pub const STATE_NAMES_EULER: [&str; 12] = [
    "x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r",
];
/// Names of the 13 quaternion states `[p; q; ν]` (scalar-first quaternion at index 3), in order.
pub const STATE_NAMES_QUATERNION: [&str; 13] =
    crate::model::quaternion_state_names::<12, 13>(&STATE_NAMES_EULER);
/// Names of the three inputs: rudder angle (rad), stern-plane angle (rad), propeller speed (rad/s).
pub const INPUT_NAMES: [&str; 3] = ["delta_r", "delta_s", "n"];

/// The REMUS 100 AUV (MSS `remus100`), with every constant matrix computed once in [`new`].
///
/// State: `x = [η; ν]` with Euler angles (12 numbers, `Model<T, 12, 3>`) or with a unit
/// quaternion at index 3 (13 numbers, `Model<T, 13, 3>`). Input, in SI units:
/// `u = [δ_r, δ_s, n]` = rudder angle (rad), stern-plane angle (rad), propeller shaft speed (rad/s;
/// MSS takes rpm). The model saturates the input itself as MSS does: `|δ_r|, |δ_s| ≤ 20°` and
/// `|n| ≤ 1525 rpm = 159.7 rad/s`. The ocean current is `env.current` (MSS `Vc`, `betaVc`, `w_c`
/// are its `speed`, `direction` and `vertical`). See the [module documentation](self) for the
/// equations and the deliberate differences from MSS.
///
/// # Example
/// ```
/// use marine_core::models::remus100::Remus100;
/// use marine_core::model::Model;
/// use marine_core::Environment;
/// use nalgebra::{SVector, Vector3};
///
/// let auv = Remus100::new(Environment::default()).unwrap();
/// let mut x = SVector::<f64, 12>::zeros();
/// x[6] = 2.0; // u = 2 m/s
/// let n = 1525.0 * 2.0 * core::f64::consts::PI / 60.0; // full propeller speed (rad/s)
/// let xdot = auv.derivative(0.0, &x, &Vector3::new(0.0, 0.0, n)).unwrap();
/// assert!(xdot[6] > 0.0); // still accelerating towards 2.5 m/s
/// approx::assert_relative_eq!(auv.speed(&x), 2.0);
/// ```
///
/// [`new`]: Remus100::new
#[derive(Debug, Clone, PartialEq)]
pub struct Remus100<T: Real = f64> {
    env: crate::model::ModelEnvironment<T>,
    /// The spheroid hull: geometry, CG and CB, mass, inertia and weight.
    hull: SpheroidHull<T>,
    /// `M_RB` (spheroid about CO) and `M_A` (Imlay 1961 spheroid, `A₄₄ = 0.3 I_x`), remus100.m;
    /// `M = M_RB + M_A` and its inverse.
    inertia: Inertia<T>,
    /// Linear damping (MSS `Dmtrx` with `T₁ = T₂ = T₃ = 20 s`, `T₆ = 1 s`, `ζ₄ = 0.3`,
    /// `ζ₅ = 0.8`), before the surge term is faded with speed (remus100.m).
    d_diag: Vector6<T>,
    /// Propeller diameter 0.14 m (5.5 in), thrust deduction t = 0.1, wake: `V_a = 0.944 U`
    /// (remus100.m; Allen et al. 2000).
    d_prop: T,
    t_prop: T,
    wake_factor: T,
    /// Linearised Wageningen B3-71.8 open-water curves `K_T = K_T0 + (K_Tmax − K_T0) J/J_max`:
    /// K_T0 = 0.4566, K_Q0 = 0.0700 at J = 0; K_Tmax = 0.1798, K_Qmax = 0.0312 at
    /// J_max = 0.6632 (remus100.m, MSS `wageningen(J, 1, 0.718, 3)`; Allen et al. 2000).
    kt0: T,
    kq0: T,
    kt_max: T,
    kq_max: T,
    ja_max: T,
    /// Rudder: lift coefficient 0.5, area `A_r = 2 × 0.00665` m², at `x_r = −a` (remus100.m).
    cl_rudder: T,
    area_rudder: T,
    x_rudder: T,
    /// Stern planes: lift coefficient 0.7, area `A_s = 2 × 0.00665` m², at `x_s = −a` (remus100.m).
    cl_stern: T,
    area_stern: T,
    x_stern: T,
    /// Fin angle limit 20° (rad) and propeller speed limit 1525 rpm, converted to rad/s
    /// (remus100.m).
    delta_max: T,
    n_max: T,
}

impl<T: Real> Remus100<T> {
    /// Builds the model in the environment `env` (density, gravity, viscosity, current), computing
    /// the mass matrices, their inverse, the damping and the geometry once.
    ///
    /// # Errors
    /// As [`Environment::validate`]; [`Error::NotPositiveDefinite`](crate::error::Error::NotPositiveDefinite) if `M` cannot be inverted
    /// (not for a valid environment).
    pub fn new(env: Environment<T>) -> Result<Self> {
        env.validate()?;
        let c = |x: f64| cst::<T>(x);
        let (hull, inertia) = SpheroidHull::new(c(1.0096), &env)?;
        let (m, a, weight) = (inertia.m, hull.a, hull.weight);
        // MSS Dmtrx for a submerged vehicle: T₃ = T₂, ω₄,₅ = √(W (z_g − z_b) / M₄₄,₅₅).
        let (t1, t2, t6, z4, z5) = (c(20.0), c(20.0), c(1.0), c(0.3), c(0.8));
        let bg_z = hull.r_bg.z - hull.r_bb.z;
        let w4 = (weight * bg_z / m[(3, 3)]).sqrt();
        let w5 = (weight * bg_z / m[(4, 4)]).sqrt();
        let d_diag = Vector6::new(
            m[(0, 0)] / t1,
            m[(1, 1)] / t2,
            m[(2, 2)] / t2,
            m[(3, 3)] * c(2.0) * z4 * w4,
            m[(4, 4)] * c(2.0) * z5 * w5,
            m[(5, 5)] / t6,
        );
        let s_fin = c(0.00665);
        Ok(Self {
            env: env.into(),
            hull,
            inertia,
            d_diag,
            d_prop: c(0.14),
            t_prop: c(0.1),
            wake_factor: c(0.944),
            kt0: c(0.4566),
            kq0: c(0.0700),
            kt_max: c(0.1798),
            kq_max: c(0.0312),
            ja_max: c(0.6632),
            cl_rudder: c(0.5),
            area_rudder: c(2.0) * s_fin,
            x_rudder: -a,
            cl_stern: c(0.7),
            area_stern: c(2.0) * s_fin,
            x_stern: -a,
            delta_max: c(20.0) * T::pi() / c(180.0),
            n_max: c(1525.0) * c(2.0) * T::pi() / c(60.0),
        })
    }

    vessel_accessors!(inherent:
        environment,
        /// MSS: `[~,~,M] = remus100()`.
        mass_matrix,
        rigid_body_mass_matrix,
        added_mass_matrix,
        weight,
    );

    /// The input limits `(δ_max, n_max)`: 20° (rad) for both fins and 1525 rpm (rad/s).
    pub fn input_limits(&self) -> (T, T) {
        (self.delta_max, self.n_max)
    }

    /// The input after saturation, `[sat(δ_r, δ_max), sat(δ_s, δ_max), sat(n, n_max)]`.
    pub fn saturate(&self, u: &Vector3<T>) -> Vector3<T> {
        let s = |v: T, lim: T| v.max(-lim).min(lim);
        Vector3::new(
            s(u[0], self.delta_max),
            s(u[1], self.delta_max),
            s(u[2], self.n_max),
        )
    }

    /// The speed over ground `U = √(u² + v² + w²)` (m/s), MSS's second output. `ν` is read from
    /// the last six entries of `x`, so this works for both the 12- and the 13-state layout.
    pub fn speed<const NX: usize>(&self, x: &SVector<T, NX>) -> T {
        let nu = x.fixed_rows::<3>(NX - 6);
        nu.norm()
    }

    /// The force terms without the current's inertial force (see [`Vessel::forces`]).
    #[inline]
    fn terms(&self, body: &Body<'_, T>, u: &[T]) -> Result<Forces<T>> {
        let c = |x: f64| cst::<T>(x);
        let half = c(0.5);
        let rho = self.env.water_density;
        let us = self.saturate(&Vector3::new(u[0], u[1], u[2]));
        let (delta_r, delta_s) = (us[0], us[1]);
        let n_p = us[2] / (c(2.0) * T::pi()); // rev/s
        let nu = &body.nu;
        let nu_r = body.nu_r();
        let omega = Vector3::new(nu[3], nu[4], nu[5]);

        let u_r = (nu_r[0] * nu_r[0] + nu_r[1] * nu_r[1] + nu_r[2] * nu_r[2]).sqrt();
        let u_ground = (nu[0] * nu[0] + nu[1] * nu[1] + nu[2] * nu[2]).sqrt();

        // Propeller thrust and roll moment (Allen et al. 2000), linear K_T(J), K_Q(J) ahead.
        let d = self.d_prop;
        let d4 = d * d * d * d;
        let va = self.wake_factor * u_ground;
        let (x_prop, k_prop) = if n_p > T::zero() {
            let j_term = va / d * n_p.abs();
            (
                rho * d4
                    * (self.kt0 * n_p.abs() * n_p
                        + (self.kt_max - self.kt0) / self.ja_max * j_term),
                rho * d4
                    * d
                    * (self.kq0 * n_p.abs() * n_p
                        + (self.kq_max - self.kq0) / self.ja_max * j_term),
            )
        } else {
            (
                rho * d4 * self.kt0 * n_p.abs() * n_p,
                rho * d4 * d * self.kq0 * n_p.abs() * n_p,
            )
        };

        // Fins: lift proportional to the angle, induced drag to its square.
        let u_rh2 = nu_r[0] * nu_r[0] + nu_r[1] * nu_r[1];
        let u_rv2 = nu_r[0] * nu_r[0] + nu_r[2] * nu_r[2];
        let q_r = half * rho * u_rh2 * self.area_rudder * self.cl_rudder;
        let q_s = half * rho * u_rv2 * self.area_stern * self.cl_stern;
        let x_r = -q_r * delta_r * delta_r;
        let x_s = -q_s * delta_s * delta_s;
        let y_r = -q_r * delta_r;
        let z_s = -q_s * delta_s;
        let actuator = Vector6::new(
            (T::one() - self.t_prop) * x_prop + x_r + x_s,
            y_r,
            z_s,
            k_prop / c(10.0), // scaled down by 10 to match experiments (MSS)
            -self.x_stern * z_s,
            self.x_rudder * y_r,
        );

        let tau_ld = lift_drag_force_from_velocity(
            self.hull.diameter,
            self.hull.planform_area,
            self.hull.cd0,
            nu_r[0],
            nu_r[2],
            u_r,
            T::zero(),
            &self.env,
        )?;
        let tau_cf = cross_flow_drag(
            self.hull.length,
            self.hull.diameter,
            self.hull.diameter,
            &nu_r,
            CrossFlowDragModel::Cylinder,
            &self.env,
        )?;

        // Coriolis: C_RB(ω) ν_r with the linear-velocity-independent form of the spheroid
        // (`spheroid_rigid_body`), C_RB(ω) = Hᵀ(r_g) diag(m S(ω), −S(I_g ω)) H(r_g), evaluated
        // as vectors: a = v_r + ω × r_g, b = m ω × a, C_RB ν_r = [b; r_g × b − (I_g ω) × ω].
        // C_A(ν_r) without Munk moments.
        let c_rb_nu = self.rigid_body_coriolis(&omega, &nu_r);
        let c_a = coriolis_force_without_munk(&self.inertia.m_a, &nu_r);

        // Linear damping, the surge term fading with the speed over ground (fixed MSS bug).
        let u_g = (nu[0] * nu[0] + nu[1] * nu[1]).sqrt();
        let mut d_lin = self.d_diag;
        d_lin[0] *= (-c(3.0) * u_g).exp();
        let damping = d_lin.component_mul(&nu_r) - tau_ld - tau_cf;

        let restoring = restoring_rotation(
            self.hull.weight,
            self.hull.weight,
            &body.rotation,
            &self.hull.r_bg,
            &self.hull.r_bb,
        );
        Ok(Forces {
            coriolis: c_rb_nu + c_a,
            damping,
            restoring,
            actuator,
            current_inertia: Vector6::zeros(),
        })
    }

    /// `C_RB(ω) ν_r` (N, N·m) of the spheroid ([`spheroid_coriolis_force`]).
    #[inline]
    fn rigid_body_coriolis(&self, omega: &Vector3<T>, nu_r: &Vector6<T>) -> Vector6<T> {
        spheroid_coriolis_force(self.hull.mass, &self.hull.i_g, &self.hull.r_bg, omega, nu_r)
    }
}

/// The REMUS 100 hull as MSS (`remus100.m`) and PythonVehicleSimulator (`torpedo.py`) model
/// it, shared by [`Remus100`] and the [`Torpedo`](super::torpedo::Torpedo): a prolate spheroid,
/// neutrally buoyant (`B = W`), with the CG below the CO = CB.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SpheroidHull<T: Real> {
    /// Hull length L = 1.6 m and diameter D = 0.19 m (remus100.m; Prestero 2001).
    pub(crate) length: T,
    pub(crate) diameter: T,
    /// Spheroid semi-axes `a = s L/2`, `b = s D/2` (m), `s` the scale given to
    /// [`SpheroidHull::new`].
    pub(crate) a: T,
    pub(crate) b: T,
    /// Planform area S = 0.7 L D (m²) and parasitic drag coefficient `CD_0 = C_d π b² / S` with
    /// `C_d = 0.42` (remus100.m; Allen et al. 2000).
    pub(crate) planform_area: T,
    pub(crate) cd0: T,
    /// CG relative to the CO, `r_bg = [0, 0, 0.02]` m; the CB is at the CO (remus100.m).
    pub(crate) r_bg: Vector3<T>,
    pub(crate) r_bb: Vector3<T>,
    /// Mass `m = 4/3 π ρ a b²` (kg) and the spheroid's inertia about the CG,
    /// `I_g = diag(2/5 m b², 1/5 m (a² + b²), 1/5 m (a² + b²))` (kg·m²) (MSS `spheroid`).
    pub(crate) mass: T,
    pub(crate) i_g: Vector3<T>,
    /// Weight `W = m g` (N); buoyancy `B = W` (remus100.m).
    pub(crate) weight: T,
}

impl<T: Real> SpheroidHull<T> {
    /// The hull with semi-axes scaled by `scale` (1.0096 in remus100.m, so that m = 31.9 kg at
    /// ρ = 1025 kg/m³; 1 in torpedo.py) in `env`, and its inertia: `M_RB` of the spheroid about
    /// the CO and `M_A` (Imlay 1961 spheroid, `A₄₄ = 0.3 I_x`), remus100.m.
    ///
    /// # Errors
    /// As [`spheroid_rigid_body`], [`spheroid_added_mass`] and [`spheroid_mass`];
    /// [`Error::NotPositiveDefinite`](crate::error::Error::NotPositiveDefinite) if `M` cannot be inverted (not for a valid environment).
    pub(crate) fn new(scale: T, env: &Environment<T>) -> Result<(Self, Inertia<T>)> {
        let c = |x: f64| cst::<T>(x);
        let length = c(1.6);
        let diameter = c(0.19);
        let a = scale * length / c(2.0);
        let b = scale * diameter / c(2.0);
        let planform_area = c(0.7) * length * diameter;
        let cd0 = c(0.42) * T::pi() * b * b / planform_area;
        let r_bg = Vector3::new(T::zero(), T::zero(), c(0.02));
        let r_bb = Vector3::zeros();
        let (m_rb, _) = spheroid_rigid_body(a, b, &Vector3::zeros(), &r_bg, env)?;
        let m_a = spheroid_added_mass(a, b, c(0.3), env)?;
        let inertia = Inertia::new(m_rb, m_a)?;
        let mass = spheroid_mass(a, b, env)?;
        let weight = mass * env.gravity;
        let i_g = spheroid_inertia(mass, a, b);
        let hull = Self {
            length,
            diameter,
            a,
            b,
            planform_area,
            cd0,
            r_bg,
            r_bb,
            mass,
            i_g,
            weight,
        };
        Ok((hull, inertia))
    }
}

/// Name, inputs and units of the REMUS 100 (no actuator states).
pub const SIGNATURE: VesselSignature = VesselSignature {
    name: "remus100",
    inputs: &[
        InputSpec::limited("delta_r", "rad", Role::Rudder, -DELTA_MAX, DELTA_MAX, 1),
        InputSpec::limited(
            "delta_s",
            "rad",
            Role::SternPlane,
            -DELTA_MAX,
            DELTA_MAX,
            -1,
        ),
        InputSpec::limited("n", "rad/s", Role::Shaft, -N_MAX, N_MAX, 1),
    ],
    actuator_states: &[],
};

/// The fin limit 20° (rad), remus100.m.
const DELTA_MAX: f64 = 20.0 * core::f64::consts::PI / 180.0;
/// The propeller limit 1525 rpm in rad/s, remus100.m.
const N_MAX: f64 = 1525.0 * 2.0 * core::f64::consts::PI / 60.0;

/// The terms of the REMUS 100 (MSS `remus100`, Fossen 2021 eq. 10.138): in [`Forces`],
/// `coriolis = C_RB(ω) ν_r + C_A(ν_r) ν_r` (the spheroid's linear-velocity-independent `C_RB`,
/// Munk moments removed), `damping = D ν_r − τ_liftdrag − τ_crossflow`, `restoring = g(R)`,
/// `actuator` the rudder, stern planes and propeller, and `current_inertia = M ν̇_c` (the
/// model writes `M ν̇_r`, valid with the linear-velocity-independent `C_RB`).
impl<T: Real> Vessel<T> for Remus100<T> {
    vessel_accessors!(SIGNATURE);

    relative_velocity_terms!(|self, body, u| self.terms(body, u)?);
}

vessel_forms!(Remus100, SIGNATURE, inputs = 3, euler = 12, quaternion = 13);

vessel_cast!(
    /// The REMUS 100 on another scalar: [`Remus100::new`] in the cast environment (the model has no other parameters).
    Remus100,
    |self| { Remus100::new(crate::model::Cast::cast(&*self.env)?) }
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coriolis;
    use crate::error::Error;
    use crate::integrators::FixedStep;
    use crate::kinematics::euler;
    use crate::model::Model;
    use crate::model::testing::{
        VesselCase, check_vessel_case, finite_f32_derivative, to_quaternion_state,
    };
    use crate::simulation::simulate;
    use approx::assert_relative_eq;

    const RPM: f64 = 2.0 * core::f64::consts::PI / 60.0;

    fn auv() -> Remus100<f64> {
        Remus100::new(Environment::default()).unwrap()
    }

    fn euler_state() -> SVector<f64, 12> {
        SVector::<f64, 12>::from_column_slice(&[
            1.0, -2.0, 5.0, 0.1, -0.15, 0.7, 1.4, 0.1, -0.05, 0.02, -0.03, 0.05,
        ])
    }

    #[test]
    fn shared_vessel_checks_with_a_current() {
        let mut m = auv();
        let inputs = [(-0.4, 0.4), (-0.4, 0.4), (-50.0, 160.0)];
        let u = Vector3::new(0.1, -0.2, 1200.0 * RPM);
        let case = VesselCase::new(1.5, euler_state(), u, inputs).names(
            &STATE_NAMES_EULER,
            &STATE_NAMES_QUATERNION,
            &INPUT_NAMES,
        );
        check_vessel_case::<_, 12, 13, 3>(&mut m, &case);
        let sig = m.euler().signature();
        assert_eq!(sig.n_x(), 12);
        assert_eq!(sig.state_index(crate::model::Role::Yaw), Some(5));
        assert_eq!(sig.input_index(crate::model::Role::Shaft), Some(2));
        assert_relative_eq!(sig.inputs[2].max, m.input_limits().1);
        assert_eq!(m.quaternion().signature().quaternion_index(), Some(3));
        // A positive rudder turns to starboard (sign +1), a positive stern plane pitches down.
        let mut x0 = SVector::<f64, 12>::zeros();
        x0[6] = 1.5;
        let f = m
            .euler()
            .derivative(0.0, &x0, &Vector3::new(0.2, 0.2, 0.0))
            .unwrap();
        assert!(f[11] > 0.0 && f[10] < 0.0);
    }

    #[test]
    fn unforced_motion_does_not_gain_energy() {
        let m = auv();
        // Level start (minimum potential energy), moving and rotating.
        let x0 = SVector::<f64, 12>::from_column_slice(&[
            0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 1.5, 0.3, -0.2, 0.3, 0.2, -0.4,
        ]);
        let inputs = [Vector3::zeros(); 400];
        let mut out = [SVector::<f64, 12>::zeros(); 401];
        simulate(&m, FixedStep::Rk4, 0.0, 0.02, &x0, &inputs, &mut out).unwrap();
        let energy = |x: &SVector<f64, 12>| {
            let nu: Vector6<f64> = x.fixed_rows::<6>(6).into_owned();
            let r = euler::rotation(&Vector3::new(x[3], x[4], x[5]));
            let pe = m.weight() * m.hull.r_bg.z * (1.0 - r[(2, 2)]);
            (coriolis::kinetic_energy(m.mass_matrix(), &nu), pe)
        };
        let (ke0, _) = energy(&out[0]);
        let mut prev = ke0;
        for x in out.iter().skip(1) {
            let (ke, pe) = energy(x);
            assert!(
                ke <= ke0 * (1.0 + 1e-9),
                "kinetic energy grew: {ke} > {ke0}"
            );
            assert!(ke + pe <= prev * (1.0 + 1e-9) + 1e-12, "energy grew");
            prev = ke + pe;
        }
        assert!(prev < 0.5 * ke0, "the motion should be damped");
    }

    #[test]
    fn saturation_is_applied() {
        let m = auv();
        let x = euler_state();
        let (dmax, nmax) = m.input_limits();
        assert_relative_eq!(dmax, 20f64.to_radians());
        assert_relative_eq!(nmax, 1525.0 * RPM);
        let big = Vector3::new(1.0, -1.0, 3000.0 * RPM);
        let at_limit = Vector3::new(dmax, -dmax, nmax);
        assert_eq!(m.saturate(&big), at_limit);
        let f_big = Model::<f64, 12, 3>::derivative(&m, 0.0, &x, &big).unwrap();
        let f_lim = Model::<f64, 12, 3>::derivative(&m, 0.0, &x, &at_limit).unwrap();
        assert_eq!(f_big, f_lim);
        let small = Vector3::new(0.1, 0.05, 500.0 * RPM);
        assert_eq!(m.saturate(&small), small);
        let astern = Vector3::new(0.0, 0.0, -5000.0 * RPM);
        assert_relative_eq!(m.saturate(&astern)[2], -nmax);
    }

    #[test]
    fn astern_motion_is_real_and_resisted() {
        let m = auv();
        for u in [-0.3, -1.0, -2.0] {
            let mut x = SVector::<f64, 12>::zeros();
            x[6] = u;
            x[7] = 0.05;
            let f = Model::<f64, 12, 3>::derivative(&m, 0.0, &x, &Vector3::zeros()).unwrap();
            assert!(f.iter().all(|v| v.is_finite()));
            assert!(f[6] > 0.0, "astern surge must decelerate, got {}", f[6]);
            assert!(m.speed(&x) > 0.0);
        }
    }

    #[test]
    fn bad_states_are_reported() {
        let m = auv();
        let mut x = euler_state();
        x[4] = core::f64::consts::FRAC_PI_2;
        assert!(matches!(
            Model::<f64, 12, 3>::derivative(&m, 0.0, &x, &Vector3::zeros()),
            Err(Error::EulerSingularity { .. })
        ));
        let mut xq = to_quaternion_state::<12, 13>(&euler_state());
        xq[3] *= 2.0;
        assert!(Model::<f64, 13, 3>::derivative(&m, 0.0, &xq, &Vector3::zeros()).is_err());
        let mut x = euler_state();
        x[7] = f64::NAN;
        assert!(Model::<f64, 12, 3>::derivative(&m, 0.0, &x, &Vector3::zeros()).is_err());
    }

    #[test]
    fn vector_coriolis_equals_the_spheroid_matrix() {
        let m = auv();
        let omega = Vector3::new(0.3, -0.2, 0.5);
        let nu_r = Vector6::new(1.2, -0.3, 0.2, 0.1, -0.4, 0.25);
        let (_, c_rb) =
            spheroid_rigid_body(m.hull.a, m.hull.b, &omega, &m.hull.r_bg, &m.env).unwrap();
        assert_relative_eq!(
            m.rigid_body_coriolis(&omega, &nu_r),
            c_rb * nu_r,
            epsilon = 1e-12,
            max_relative = 1e-12
        );
    }

    #[test]
    fn mass_and_speed() {
        let m = auv();
        // 31.9 kg at ρ = 1025 kg/m³ (MSS's comment).
        assert_relative_eq!(
            m.rigid_body_mass_matrix()[(0, 0)],
            31.9,
            max_relative = 2e-3
        );
        let mm = m.mass_matrix();
        assert_relative_eq!(*mm, mm.transpose(), epsilon = 1e-12);
        assert!(mm.cholesky().is_some());
        let x = euler_state();
        assert_relative_eq!(m.speed(&x), (1.4f64 * 1.4 + 0.01 + 0.0025).sqrt());
        assert_relative_eq!(m.speed(&to_quaternion_state::<12, 13>(&x)), m.speed(&x));
    }

    #[test]
    fn builds_and_runs_in_f32() {
        let m = Remus100::<f32>::new(Environment::default()).unwrap();
        let u = Vector3::new(0.1, 0.1, 100.0);
        let f = finite_f32_derivative::<_, 12, 3>(&m, 1.5, &[], &u);
        let fq = finite_f32_derivative::<_, 13, 3>(&m, 1.5, &[], &u);
        assert!((f[6] - fq[7]).abs() < 1e-4);
    }
}

//! A torpedo-shaped AUV with configurable fins: the REMUS 100 hull (1.6 m, 19 cm diameter) with
//! four fins at arbitrary roll angles and lever arms, each behind a first-order servo, and a
//! propeller with first-order shaft dynamics (PythonVehicleSimulator `vehicles/torpedo.py` and
//! `lib/actuator.py`, B. Meyers; hull and propeller data from MSS `remus100.m`, Allen, Vorus and
//! Prestero, OCEANS 2000, doi:10.1109/OCEANS.2000.882209; Fossen 2021 §8.4.2).
//!
//! ```text
//! η̇ = J(η) ν
//! M ν̇_r + C(ν_r) ν_r + D(ν_r) ν_r + g(η) = τ_fins(δ, ν_r) + τ_prop(n, U) + τ_liftdrag + τ_cf
//! T_δ δ̇ᵢ + δᵢ = sat(δᵢ,cmd, ±15°),   T_n ṅ + n = sat(n_cmd, ±1525 rpm)      (T_δ = T_n = 0.1 s)
//! ```
//!
//! * Hull: a prolate spheroid with semi-axes `a = L/2`, `b = D/2`, mass `m = 4/3 π ρ a b²`
//!   (31.0 kg at ρ = 1026 kg/m³), CG 2 cm below the CO = CB, `W = B` ([`spheroid_rigid_body`]);
//!   added mass from Lamb's k-factors with `A₄₄ = 0.3 I_x` ([`spheroid_added_mass`]); `C_A`
//!   without the Munk moments ([`coriolis_without_munk`]).
//! * Damping: `D = diag(M₁₁/20 s, M₂₂/20 s, M₃₃/20 s, 2·0.3 ω₄ M₄₄, 2·0.8 ω₅ M₅₅, M₆₆/1 s)`,
//!   `ω₄,₅ = √(W (z_g − z_b)/M₄₄,₅₅)`, the surge and sway terms faded by `exp(−3 U_r)`; hull lift
//!   and drag ([`lift_drag_force`], `C_D0 = 0.42 π b²/S`, `S = 0.7 L D`); cross-flow drag of the
//!   cylinder in sway/yaw and heave/pitch ([`cross_flow_drag`], Hoerner's `C_d`).
//! * Fins ([`Fin`]): four fins of 0.00665 m² at `x = −a` and 0.1 m from the axis, rudders with
//!   `C_Lδ = 0.5` at `γ = 270°` (top) and `90°` (bottom), stern planes with `C_Lδ = 0.7` at
//!   `γ = 180°` (port) and `0°` (starboard); no induced drag, as PythonVehicleSimulator.
//!   [`Torpedo::with_fins`] takes any four fins.
//! * Propeller ([`Propeller`]): D = 0.14 m, straight-line Wageningen B3-71.8 fit `K_T0 = 0.4566`,
//!   `K_Tmax = 0.1798`, `K_Q0 = 0.0700`, `K_Qmax = 0.0312` at `J_max = 0.6632`, advance speed
//!   `V_a = 0.944 U` (speed over ground), thrust deduction 0.1, roll reaction `K = Q/10` (scaled
//!   down by 10 to match experiments, as MSS and PythonVehicleSimulator).
//!
//! State `x = [η; ν; δ₁, δ₂, δ₃, δ₄; n]` (17 numbers with Euler angles, 18 with a quaternion),
//! input `u = [δ₁,cmd, δ₂,cmd, δ₃,cmd, δ₄,cmd, n_cmd]` in rad and rad/s.
//!
//! ## Differences from PythonVehicleSimulator (deliberate)
//! * **Units.** Shaft speed in rad/s (PythonVehicleSimulator: rpm; the 1525 rpm limit is
//!   converted once).
//! * **Servo limits.** The commands are saturated (`T ẋ + x = sat(x_cmd)`, [`FirstOrderLag`]);
//!   PythonVehicleSimulator integrates towards the raw command and clips the fin state after
//!   each Euler step (and clips the propeller speed only inside the thrust formula). Inside the
//!   limits the two agree.
//! * **Cross-flow drag** in heave and pitch as well as sway and yaw (PythonVehicleSimulator's
//!   `crossFlowDrag` has sway and yaw only; MSS's has all four), with the trapezoidal rule and
//!   MSS's Hoerner table (PythonVehicleSimulator's copy is rounded to four digits).
//! * **Current at any attitude**: `ν_c = [R(Θ)ᵀ v_cⁿ; 0₃]`, `ν̇_c = [−ω × v_c^b; 0₃]`
//!   (PythonVehicleSimulator rotates by the yaw angle only and keeps the yaw-rate terms of `ν̇_c`;
//!   equal for `φ = θ = 0`, `p = q = 0`).
//! * **In-plane fin speed** `U_f² = u_r² + (n · v_r)²` (PythonVehicleSimulator:
//!   `u_r² + (v_r sin γ)² + (w_r cos γ)²`, which drops the cross term; equal at `γ` = 0°, 90°,
//!   180°, 270°).
//! * **Fin names.** PythonVehicleSimulator calls the fin at `γ = 0°` (centre of pressure at
//!   `y = +0.1` m, starboard) "port" and the one at `180°` "starboard"; here they are named by
//!   where they are, in PythonVehicleSimulator's input order.
//! * **Hull lift and drag** with MSS's Oswald efficiency `e = 0.3` ([`lift_drag_force`], as
//!   MSS `remus100`; PythonVehicleSimulator's `forceLiftDrag` uses 0.7).
//! * **One density** from the [`Environment`] (PythonVehicleSimulator: 1026 kg/m³ in the model
//!   and its helpers).
//!
//! [`spheroid_rigid_body`]: crate::hydrodynamics::spheroid_rigid_body
//! [`spheroid_added_mass`]: crate::hydrodynamics::spheroid_added_mass
//! [`coriolis_without_munk`]: crate::added_mass::coriolis_without_munk
//! [`lift_drag_force`]: crate::hydrodynamics::lift_drag_force
//! [`cross_flow_drag`]: crate::hydrodynamics::cross_flow_drag()

use nalgebra::{SVector, Vector3, Vector4, Vector6};

use crate::Environment;
use crate::actuators::{Fin, FirstOrderLag, Propeller, PropellerCurve};
use crate::added_mass::coriolis_force_without_munk;
use crate::error::Result;
use crate::hydrodynamics::{
    CrossFlowDragModel, cross_flow_drag, hoerner, lift_drag_force_from_velocity,
    spheroid_coriolis_force,
};
use crate::model::{
    Body, Forces, Inertia, InputSpec, Quantity, Role, Vessel, VesselSignature,
    relative_velocity_terms, vessel_accessors, vessel_cast, vessel_forms,
};
use crate::real::{Real, cst};
use crate::restoring::restoring_rotation;
use crate::thrusters::Thruster;

use super::remus100::SpheroidHull;

/// Names of the 17 Euler-angle states `[η; ν; δ₁…δ₄; n]`, in order.
pub const STATE_NAMES_EULER: [&str; 17] = [
    "x",
    "y",
    "z",
    "phi",
    "theta",
    "psi",
    "u",
    "v",
    "w",
    "p",
    "q",
    "r",
    "delta_r_top",
    "delta_r_bottom",
    "delta_s_port",
    "delta_s_starboard",
    "n",
];
/// Names of the 18 quaternion states `[p; q; ν; δ₁…δ₄; n]` (scalar-first quaternion at index 3).
pub const STATE_NAMES_QUATERNION: [&str; 18] =
    crate::model::quaternion_state_names::<17, 18>(&STATE_NAMES_EULER);
/// Names of the five inputs: four fin-angle commands (rad) and the shaft-speed command (rad/s),
/// in PythonVehicleSimulator's order.
pub const INPUT_NAMES: [&str; 5] = [
    "delta_r_top_cmd",
    "delta_r_bottom_cmd",
    "delta_s_port_cmd",
    "delta_s_starboard_cmd",
    "n_cmd",
];

/// The torpedo AUV of PythonVehicleSimulator with configurable fins, every constant matrix
/// computed once in the constructor. Equations, sources and deliberate differences in the
/// [module documentation](self).
///
/// # Example
/// ```
/// use marine_core::models::torpedo::Torpedo;
/// use marine_core::model::Model;
/// use marine_core::Environment;
/// use nalgebra::SVector;
///
/// let auv = Torpedo::new(Environment::default()).unwrap();
/// let mut x = SVector::<f64, 17>::zeros();
/// x[6] = 2.0;                                         // u = 2 m/s
/// x[16] = 1525.0 * 2.0 * core::f64::consts::PI / 60.0; // full shaft speed (rad/s)
/// let mut u = SVector::<f64, 5>::zeros();
/// u[4] = x[16];
/// u[0] = 0.1;                                         // top rudder command
/// let xdot = auv.derivative(0.0, &x, &u).unwrap();
/// assert!(xdot[6] > 0.0);                             // accelerating towards 2.5 m/s
/// approx::assert_relative_eq!(xdot[12], 0.1 / 0.1);   // servo rate (δ_cmd − δ)/T_δ
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Torpedo<T: Real = f64> {
    env: crate::model::ModelEnvironment<T>,
    /// The REMUS 100 spheroid hull with `a = L/2`, `b = D/2` (torpedo.py): geometry, CG and CB,
    /// mass, inertia and weight.
    hull: SpheroidHull<T>,
    /// The hull's constant 2-D cross-flow coefficient `C_d = Hoerner(D, D)` (MSS `Hoerner`),
    /// computed once for the hot path.
    cd_cross_flow: T,
    inertia: Inertia<T>,
    /// The linear damping diagonal before the `exp(−3 U_r)` fade of surge and sway.
    d_diag: Vector6<T>,
    fins: [Fin<T>; 4],
    fin_servo: FirstOrderLag<T>,
    propeller: Propeller<T>,
    shaft: FirstOrderLag<T>,
}

impl<T: Real> Torpedo<T> {
    /// The torpedo with PythonVehicleSimulator's four fins (see the module documentation), fin
    /// servos `T_δ = 0.1` s, `±15°`, and shaft dynamics `T_n = 0.1` s, `±1525` rpm.
    ///
    /// # Errors
    /// As [`Environment::validate`].
    pub fn new(env: Environment<T>) -> Result<Self> {
        let c = |x: f64| cst::<T>(x);
        let a = c(0.8);
        let (s_fin, cl_r, cl_s, radius) = (c(0.00665), c(0.5), c(0.7), c(0.1));
        let deg = T::pi() / c(180.0);
        let fins = [
            Fin::radial(s_fin, cl_r, T::zero(), -a, radius, c(270.0) * deg)?,
            Fin::radial(s_fin, cl_r, T::zero(), -a, radius, c(90.0) * deg)?,
            Fin::radial(s_fin, cl_s, T::zero(), -a, radius, c(180.0) * deg)?,
            Fin::radial(s_fin, cl_s, T::zero(), -a, radius, T::zero())?,
        ];
        Self::with_fins(fins, env)
    }

    /// The torpedo with four given fins (any areas, lift slopes, positions and roll angles; the
    /// [`Fin`] constructors reject zero or negative areas) and the default servos.
    ///
    /// # Errors
    /// As [`Environment::validate`]; [`Error::NotPositiveDefinite`](crate::error::Error::NotPositiveDefinite) if `M` cannot be inverted
    /// (not for a valid environment).
    pub fn with_fins(fins: [Fin<T>; 4], env: Environment<T>) -> Result<Self> {
        env.validate()?;
        let c = |x: f64| cst::<T>(x);
        let (hull, inertia) = SpheroidHull::new(T::one(), &env)?;
        let (m, a, weight) = (inertia.m, hull.a, hull.weight);
        let cd_cross_flow = hoerner(hull.diameter, hull.diameter)?;
        let bg_z = hull.r_bg.z - hull.r_bb.z;
        let w_roll = (weight * bg_z / m[(3, 3)]).sqrt();
        let w_pitch = (weight * bg_z / m[(4, 4)]).sqrt();
        let (t_surge, t_sway, t_yaw) = (c(20.0), c(20.0), T::one());
        let d_diag = Vector6::new(
            m[(0, 0)] / t_surge,
            m[(1, 1)] / t_sway,
            m[(2, 2)] / t_sway,
            m[(3, 3)] * c(2.0 * 0.3) * w_roll,
            m[(4, 4)] * c(2.0 * 0.8) * w_pitch,
            m[(5, 5)] / t_yaw,
        );
        let curve = PropellerCurve::LinearOpenWater {
            kt0: c(0.4566),
            kq0: c(0.0700),
            kt_max: c(0.1798),
            kq_max: c(0.0312),
            j_max: c(0.6632),
        };
        let placement = Thruster::main_propeller(Vector3::new(-a, T::zero(), T::zero()))?;
        let propeller = Propeller::new(c(0.14), curve, c(1.0 - 0.944), c(0.1), placement)?;
        let fin_servo = FirstOrderLag::symmetric(c(0.1), c(15.0) * T::pi() / c(180.0))?;
        let shaft = FirstOrderLag::symmetric(c(0.1), c(1525.0) * c(2.0) * T::pi() / c(60.0))?;
        Ok(Self {
            env: env.into(),
            hull,
            cd_cross_flow,
            inertia,
            d_diag,
            fins,
            fin_servo,
            propeller,
            shaft,
        })
    }

    /// The same vehicle with other fin-servo dynamics (one lag for all four fins, angles in rad).
    pub fn with_fin_servo(mut self, servo: FirstOrderLag<T>) -> Self {
        self.fin_servo = servo;
        self
    }

    /// The same vehicle with other shaft-speed dynamics (rad/s).
    pub fn with_shaft_dynamics(mut self, shaft: FirstOrderLag<T>) -> Self {
        self.shaft = shaft;
        self
    }

    vessel_accessors!(inherent: environment, mass_matrix, rigid_body_mass_matrix, added_mass_matrix, weight);

    /// The four fins.
    pub fn fins(&self) -> &[Fin<T>; 4] {
        &self.fins
    }

    /// The fin servo (time constant and angle limits, rad).
    pub fn fin_servo(&self) -> &FirstOrderLag<T> {
        &self.fin_servo
    }

    /// The propeller.
    pub fn propeller(&self) -> &Propeller<T> {
        &self.propeller
    }

    /// The shaft-speed dynamics (time constant and limits, rad/s).
    pub fn shaft_dynamics(&self) -> &FirstOrderLag<T> {
        &self.shaft
    }

    /// The speed over ground `U = √(u² + v² + w²)` (m/s), read from `ν` at index 6 (Euler) or 7
    /// (quaternion).
    pub fn speed<const NX: usize>(&self, x: &SVector<T, NX>) -> T {
        x.fixed_rows::<3>(NX - 11).norm()
    }

    /// The actuator force `τ = Σᵢ τ_fin,i(δᵢ, ν_r) + (1 − t) T [1, 0, 0, 0, 0, 0] + [0, 0, 0,
    /// Q/10, 0, 0]` (N, N·m) for the actual fin angles `δ` (rad, clipped to the servo limits), the
    /// actual shaft speed `n` (rad/s, clipped), the relative velocity `ν_r` and the speed over
    /// ground `U` (m/s).
    pub fn actuator_force(
        &self,
        delta: &Vector4<T>,
        n: T,
        nu_r: &Vector6<T>,
        speed: T,
    ) -> Vector6<T> {
        let mut tau = Vector6::zeros();
        for (fin, &d) in self.fins.iter().zip(delta.iter()) {
            tau += fin.force(self.fin_servo.output(d), nu_r, &self.env);
        }
        let (tp, q) = self.propeller.force(self.shaft.output(n), speed, &self.env);
        tau += tp;
        tau[3] += q / cst(10.0);
        tau
    }

    /// The force terms at `body` without the current's inertial force (see [`Vessel::forces`]),
    /// with the actual fin angles `δ = body.actuators[..4]` (rad) and shaft speed
    /// `n = body.actuators[4]` (rad/s), both clipped to their servo limits.
    ///
    /// # Errors
    /// As [`lift_drag_force`] and [`cross_flow_drag()`] (not for a finite state).
    #[inline]
    fn terms(&self, body: &Body<'_, T>) -> Result<Forces<T>> {
        let act = body.actuators;
        let nu = &body.nu;
        let nu_r = body.nu_r();
        let omega = Vector3::new(nu[3], nu[4], nu[5]);
        let u_r = (nu_r[0] * nu_r[0] + nu_r[1] * nu_r[1] + nu_r[2] * nu_r[2]).sqrt();
        let u_g = (nu[0] * nu[0] + nu[1] * nu[1] + nu[2] * nu[2]).sqrt();

        // C_RB(ω) ν_r of the spheroid, as vectors (the matrix of `spheroid_rigid_body`).
        let c_rb_nu = spheroid_coriolis_force(
            self.hull.mass,
            &self.hull.i_g,
            &self.hull.r_bg,
            &omega,
            &nu_r,
        );
        let c_a = coriolis_force_without_munk(&self.inertia.m_a, &nu_r);
        let fade = (-cst::<T>(3.0) * u_r).exp();
        let mut d = self.d_diag;
        d[0] *= fade;
        d[1] *= fade;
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
            // Hoerner(D, D), computed once in the constructor.
            CrossFlowDragModel::Constant(self.cd_cross_flow),
            &self.env,
        )?;
        let delta = Vector4::new(act[0], act[1], act[2], act[3]);
        Ok(Forces {
            coriolis: c_rb_nu + c_a,
            damping: d.component_mul(&nu_r) - tau_ld - tau_cf,
            restoring: restoring_rotation(
                self.hull.weight,
                self.hull.weight,
                &body.rotation,
                &self.hull.r_bg,
                &self.hull.r_bb,
            ),
            actuator: self.actuator_force(&delta, act[4], &nu_r, u_g),
            current_inertia: Vector6::zeros(),
        })
    }
}

/// The fin-servo limit 15° (rad) of [`Torpedo::new`] (torpedo.py).
const DELTA_MAX: f64 = 15.0 * core::f64::consts::PI / 180.0;
/// The shaft-speed limit 1525 rpm in rad/s of [`Torpedo::new`] (torpedo.py).
const N_MAX: f64 = 1525.0 * 2.0 * core::f64::consts::PI / 60.0;

/// Name, inputs (commands) and actuator states of the torpedo with the fins and servos of
/// [`Torpedo::new`]. Limits, roles and signs are those of the default vehicle: a model built with
/// [`Torpedo::with_fins`], [`Torpedo::with_fin_servo`] or [`Torpedo::with_shaft_dynamics`]
/// reports the same constant; its actual limits come from `input_limits` (of [`Vessel`] and of
/// its state-space forms), also in [`Torpedo::fin_servo`] and [`Torpedo::shaft_dynamics`], its
/// fins in [`Torpedo::fins`]. Signs, from the fins' lift
/// directions at `x = −a` (checked in the tests): a positive top rudder (`γ = 270°`, lift to
/// port) turns the vehicle to starboard (`+1`), a positive bottom rudder (`γ = 90°`) to port
/// (`−1`); a positive port stern plane (`γ = 180°`, lift down) pitches the nose up (`+1`), a
/// positive starboard stern plane (`γ = 0°`, lift up) pitches it down (`−1`).
pub const SIGNATURE: VesselSignature = VesselSignature {
    name: "torpedo",
    inputs: &[
        InputSpec::limited(
            "delta_r_top_cmd",
            "rad",
            Role::Rudder,
            -DELTA_MAX,
            DELTA_MAX,
            1,
        ),
        InputSpec::limited(
            "delta_r_bottom_cmd",
            "rad",
            Role::Rudder,
            -DELTA_MAX,
            DELTA_MAX,
            -1,
        ),
        InputSpec::limited(
            "delta_s_port_cmd",
            "rad",
            Role::SternPlane,
            -DELTA_MAX,
            DELTA_MAX,
            1,
        ),
        InputSpec::limited(
            "delta_s_starboard_cmd",
            "rad",
            Role::SternPlane,
            -DELTA_MAX,
            DELTA_MAX,
            -1,
        ),
        InputSpec::limited("n_cmd", "rad/s", Role::Shaft, -N_MAX, N_MAX, 1),
    ],
    actuator_states: &[
        Quantity::new("delta_r_top", "rad", Role::Rudder),
        Quantity::new("delta_r_bottom", "rad", Role::Rudder),
        Quantity::new("delta_s_port", "rad", Role::SternPlane),
        Quantity::new("delta_s_starboard", "rad", Role::SternPlane),
        Quantity::new("n", "rad/s", Role::Shaft),
    ],
};

/// The terms of the torpedo (PythonVehicleSimulator `torpedo.py`, Fossen 2021 §8.4.2), which
/// writes `M ν̇_r + C(ν_r) ν_r + D(ν_r) ν_r + g(η) = τ`. In [`Forces`]:
/// `coriolis = C_RB(ω) ν_r + C_A(ν_r) ν_r` (the spheroid's linear-velocity-independent `C_RB`,
/// Munk moments removed from `C_A`); `damping = D(ν_r) ν_r − τ_liftdrag − τ_crossflow` (the
/// faded linear damping, hull lift and drag, cross-flow drag); `restoring = g(R)`;
/// `actuator = τ_fins(δ, ν_r) + τ_prop(n, U)` ([`Torpedo::actuator_force`], at the servo-clipped
/// actuator states); `current_inertia = M ν̇_c` (the model writes `M ν̇_r`). The actuator rates
/// are the servo and shaft lags `ẋ = (sat(x_cmd) − x)/T` ([`FirstOrderLag::rate`]).
impl<T: Real> Vessel<T> for Torpedo<T> {
    vessel_accessors!(SIGNATURE);

    /// The four fins at the fin servo's limits (rad), the shaft at the shaft lag's (rad/s):
    /// those of this instance ([`Torpedo::with_fin_servo`], [`Torpedo::with_shaft_dynamics`]).
    fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
        let (lo, hi) = match i {
            0..=3 => self.fin_servo.limits(),
            4 => self.shaft.limits(),
            _ => return None,
        };
        Some((crate::real::to_f64(lo), crate::real::to_f64(hi)))
    }

    fn actuator_rates(&self, body: &Body<'_, T>, u: &[T], rates: &mut [T]) -> Result<()> {
        let act = body.actuators;
        for i in 0..4 {
            rates[i] = self.fin_servo.rate(act[i], u[i]);
        }
        rates[4] = self.shaft.rate(act[4], u[4]);
        Ok(())
    }

    relative_velocity_terms!(|self, body, _u| self.terms(body)?);
}

vessel_forms!(Torpedo, SIGNATURE, inputs = 5, euler = 17, quaternion = 18);

vessel_cast!(
    /// The torpedo on another scalar: `Torpedo::with_fins(fins, env)?.with_fin_servo(servo).with_shaft_dynamics(shaft)` with its four fins, fin servo and shaft lag cast ([`Fin`], [`FirstOrderLag`] implement [`Cast`](crate::model::Cast)). Everything else in a torpedo (hull, mass matrices, damping, propeller) is fixed by `with_fins` from the environment, so a cast to `f64` gives back `==` the torpedo (tested).
    Torpedo,
    |self| {
        let f = self.fins();
        let fins = [f[0].cast()?, f[1].cast()?, f[2].cast()?, f[3].cast()?];
        Ok(Torpedo::with_fins(fins, self.environment().cast()?)?
            .with_fin_servo(self.fin_servo().cast()?)
            .with_shaft_dynamics(self.shaft_dynamics().cast()?))
    }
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
        VesselCase, check_input_signs, check_vessel_case, finite_f32_derivative,
    };
    use crate::simulation::simulate;
    use approx::assert_relative_eq;
    use core::f64::consts::PI;

    const RPM: f64 = 2.0 * PI / 60.0;

    fn auv() -> Torpedo<f64> {
        Torpedo::new(Environment::default()).unwrap()
    }

    fn state() -> SVector<f64, 17> {
        SVector::<f64, 17>::from_column_slice(&[
            1.0,
            -2.0,
            5.0,
            0.1,
            -0.15,
            0.7,
            1.4,
            0.1,
            -0.05,
            0.02,
            -0.03,
            0.05,
            0.1,
            -0.1,
            0.05,
            -0.05,
            1200.0 * RPM,
        ])
    }

    #[test]
    fn zero_area_fins_are_typed_errors() {
        let ok = Fin::radial(0.00665, 0.5, 0.0, -0.8, 0.1, 0.0).unwrap();
        assert!(matches!(
            Fin::radial(0.0, 0.5, 0.0, -0.8, 0.1, 0.0),
            Err(Error::OutOfRange { name: "area", .. })
        ));
        assert!(Torpedo::with_fins([ok; 4], Environment::default()).is_ok());
        let bad = Environment {
            gravity: 0.0,
            ..Default::default()
        };
        assert!(Torpedo::new(bad).is_err());
        let mut x = state();
        x[14] = f64::NAN;
        assert!(Model::<f64, 17, 5>::derivative(&auv(), 0.0, &x, &SVector::zeros()).is_err());
    }

    #[test]
    fn shared_vessel_checks_with_a_current() {
        let mut m = auv();
        let fin = 15f64.to_radians();
        let (f, n) = (1.2 * fin, RPM);
        let inputs = [(-f, f), (-f, f), (-f, f), (-f, f), (-300.0 * n, 1600.0 * n)];
        let actuators = vec![(-fin, fin); 4];
        let u = SVector::<f64, 5>::from_column_slice(&[0.2, -0.2, 0.1, -0.1, 1000.0 * RPM]);
        let case = VesselCase::new(1.5, state(), u, inputs)
            .actuators([actuators, vec![(-200.0 * n, 1525.0 * n)]].concat())
            .names(&STATE_NAMES_EULER, &STATE_NAMES_QUATERNION, &INPUT_NAMES);
        check_vessel_case::<_, 17, 18, 5>(&mut m, &case);
    }

    #[test]
    fn signature_names_limits_and_signs() {
        use crate::model::Role;
        let m = auv();
        let sig = m.euler().signature();
        assert_eq!(sig.state_index(Role::Shaft), Some(16));
        assert_eq!(sig.input_index(Role::SternPlane), Some(2));
        let (fmin, fmax) = m.fin_servo().limits();
        let (nmin, nmax) = m.shaft_dynamics().limits();
        for (i, s) in sig.inputs.iter().enumerate() {
            let (lo, hi) = if i < 4 { (fmin, fmax) } else { (nmin, nmax) };
            assert_relative_eq!(s.min, lo, max_relative = 1e-15);
            assert_relative_eq!(s.max, hi, max_relative = 1e-15);
        }
        // Each sign from the derivative at 1.5 m/s, the actuator at its command: the top
        // rudder turns to starboard (ṙ > 0), the bottom one to port, the port stern plane
        // pitches the nose up (q̇ > 0), the starboard one down, more shaft speed accelerates.
        let n0 = 1000.0 * RPM;
        let mut x0 = SVector::<f64, 17>::zeros();
        x0[2] = 5.0;
        x0[6] = 1.5;
        x0[16] = n0;
        let mut u0 = SVector::<f64, 5>::zeros();
        u0[4] = n0;
        let steps = [(0, 0.1), (1, 0.1), (2, 0.1), (3, 0.1), (4, 1400.0 * RPM)];
        check_input_signs(&m.euler(), &x0, &u0, &steps);
    }

    #[test]
    fn servo_limits_and_rates() {
        let m = auv();
        let lim = 15f64.to_radians();
        let x0 = SVector::<f64, 17>::from_column_slice(&[
            0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        ]);
        let u = SVector::<f64, 5>::from_column_slice(&[1.0, -1.0, 0.5, -0.5, 5000.0 * RPM]);
        let inputs = [u; 100];
        let mut out = [SVector::<f64, 17>::zeros(); 101];
        simulate(&m, FixedStep::Rk4, 0.0, 0.01, &x0, &inputs, &mut out).unwrap();
        for x in out.iter() {
            for i in 12..16 {
                assert!(x[i].abs() <= lim + 1e-12);
            }
            assert!(x[16] <= 1525.0 * RPM + 1e-9);
        }
        assert_relative_eq!(out[100][12], lim, max_relative = 1e-4);
        assert_relative_eq!(out[100][13], -lim, max_relative = 1e-4);
        assert_relative_eq!(out[100][16], 1525.0 * RPM, max_relative = 1e-4);
    }

    #[test]
    fn rudder_pair_yaws_and_stern_pair_pitches_without_rolling() {
        // PythonVehicleSimulator's step input: rudders [δ, −δ], stern planes [−δ_s, δ_s] in its
        // order; with opposite deflections the pairs give no net roll moment.
        let m = auv();
        let nu_r = Vector6::new(1.5, 0.0, 0.0, 0.0, 0.0, 0.0);
        let d = 5f64.to_radians();
        let t = m.actuator_force(&Vector4::new(d, -d, 0.0, 0.0), 0.0, &nu_r, 1.5);
        assert!(t[1] < 0.0 && t[5] > 0.0); // −Y aft of the CO: bow to starboard
        assert_relative_eq!(t[3], 0.0, epsilon = 1e-12);
        let t = m.actuator_force(&Vector4::new(0.0, 0.0, d, -d), 0.0, &nu_r, 1.5);
        assert!(t[2] > 0.0 && t[4] > 0.0); // tail pushed down: nose up
        assert_relative_eq!(t[3], 0.0, epsilon = 1e-12);
        // The same deflection on both rudders: a pure roll moment and no net side force.
        let t = m.actuator_force(&Vector4::new(d, d, 0.0, 0.0), 0.0, &nu_r, 1.5);
        assert_relative_eq!(t[1], 0.0, epsilon = 1e-12);
        assert!(t[3].abs() > 1e-3);
    }

    #[test]
    fn unforced_motion_does_not_gain_energy() {
        let m = auv();
        let x0 = SVector::<f64, 17>::from_column_slice(&[
            0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 1.5, 0.3, -0.2, 0.3, 0.2, -0.4, 0.0, 0.0, 0.0, 0.0, 0.0,
        ]);
        let inputs = [SVector::<f64, 5>::zeros(); 400];
        let mut out = [SVector::<f64, 17>::zeros(); 401];
        simulate(&m, FixedStep::Rk4, 0.0, 0.02, &x0, &inputs, &mut out).unwrap();
        let energy = |x: &SVector<f64, 17>| {
            let nu: Vector6<f64> = x.fixed_rows::<6>(6).into_owned();
            let r = euler::rotation(&Vector3::new(x[3], x[4], x[5]));
            coriolis::kinetic_energy(m.mass_matrix(), &nu) + m.weight() * 0.02 * (1.0 - r[(2, 2)])
        };
        let e0 = energy(&out[0]);
        let mut prev = e0;
        for x in out.iter().skip(1) {
            let e = energy(x);
            assert!(
                e <= prev * (1.0 + 1e-9) + 1e-12,
                "energy grew: {e} > {prev}"
            );
            prev = e;
        }
        assert!(prev < 0.5 * e0);
    }

    #[test]
    fn runs_in_f32() {
        let m = Torpedo::<f32>::new(Environment::default()).unwrap();
        let actuators = [0.0, 0.0, 0.0, 0.0, 100.0];
        let f = finite_f32_derivative::<_, 17, 5>(&m, 1.5, &actuators, &SVector::repeat(0.1));
        assert!(f[6] > 0.0);
    }

    #[test]
    fn input_limits_are_the_instance_limits() {
        use crate::actuators::FirstOrderLag;
        use crate::model::{Model, erase};
        let m = auv();
        let (d, n) = (DELTA_MAX, N_MAX);
        for (i, expected) in [(0, (-d, d)), (3, (-d, d)), (4, (-n, n))] {
            let got = Model::<f64, 17, 5>::input_limits(&m, i).unwrap();
            assert_relative_eq!(got.0, expected.0, max_relative = 1e-15);
            assert_relative_eq!(got.1, expected.1, max_relative = 1e-15);
        }
        assert_eq!(Model::<f64, 17, 5>::input_limits(&m, 5), None);
        // Other fins and shaft: the instance says so, in both forms and erased; the signature
        // keeps the library's constants.
        let custom = auv()
            .with_fin_servo(FirstOrderLag::new(0.1, -0.2, 0.3, None).unwrap())
            .with_shaft_dynamics(FirstOrderLag::new(0.1, 0.0, 100.0, None).unwrap());
        assert_eq!(custom.euler().input_limits(1), Some((-0.2, 0.3)));
        assert_eq!(custom.quaternion().input_limits(4), Some((0.0, 100.0)));
        let erased = erase::<_, 18, 5>(custom.clone());
        assert_eq!(erased.input_limits(2), Some((-0.2, 0.3)));
        assert_eq!(erased.input_limits(4), Some((0.0, 100.0)));
        assert_eq!(erased.signature().inputs[4].max, N_MAX);
    }
}

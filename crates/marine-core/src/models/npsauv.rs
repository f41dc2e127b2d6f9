//! The NPS AUV II: a 5.3 m, 5443 kg torpedo-shaped vehicle of the Naval Postgraduate School with
//! a rudder, stern planes, two bow planes and a single propeller (Healey & Lienard, "Multivariable
//! sliding mode control for autonomous diving and steering of unmanned underwater vehicles",
//! IEEE J. Oceanic Eng. 18(3):327–339, 1993, doi:10.1109/48.262285; implemented as MSS
//! `CRAFT/AUV/models/npsauv.m`, Fossen 2024).
//!
//! Equations of motion, with the hydrodynamic derivatives of Healey & Lienard in the prime system
//! (Fossen 2021, App. D.2: forces scale with `½ρL²`, `½ρL³`, `½ρL⁴`, moments with one more `L`):
//!
//! ```text
//! η̇ = J(η) ν
//! ν̇ = ν̇_c + M⁻¹ (τ_control + τ_hydro(ν_r) − C_RB(ν_r) ν_r + τ_crossflow(ν_r) − g(η))
//! δ̇ = (sat(δ_c) − sat(δ)) / T_δ,   T_δ = 0.1 s
//! ```
//!
//! with `M = M_RB + M_A` (constant; `M_A` from the acceleration derivatives), `ν_r = ν − ν_c`,
//! `τ_hydro` the velocity-dependent derivatives (`X_vv`, `Y_v`, `Z_q`, …), `C_RB` the rigid-body
//! Coriolis–centripetal matrix (Sagatun–Fossen form of `M_RB`, which is exactly the
//! Newton–Euler rigid-body terms of Healey & Lienard), `τ_crossflow` Healey's strip-theory
//! cross-flow drag of a block-shaped hull (`C_dy = 0.5`, `C_dz = 0.6`, height = width = 0.53 m)
//! and `τ_control` the fin and propeller forces. The propulsion model is Healey's
//! `X_prop = C_d0 (|η_p| η_p − 1)`, `η_p = 0.012 n / u` (n in rad/s as in MSS), with the
//! correction factor `ε` scaling the propeller-wash terms `X_qδsn`, `Z_qn`, `M_qn`, …
//!
//! The vehicle is neutrally buoyant (`W = B = 53 400 N`) with the CG 6.1 cm below the CO = CB.
//!
//! **Valid range.** The derivatives are for cruising ahead (Healey & Lienard: about 1–3 m/s).
//! The propulsion ratio `η_p = 0.012 n/(u + 10⁻¹⁰)` is singular at `u = 0`: the model cannot
//! start from rest in a current, and astern (`u < 0`) it is not meaningful. This is the model of
//! the source; a state with `u + 10⁻¹⁰ = 0` is reported as [`Error::NonFinite`](crate::error::Error::NonFinite).
//!
//! ## Differences from MSS (deliberate)
//! * **Heave Coriolis sign.** MSS adds `+m (v_r p − u_r q + x_G p r + y_G q r − z_G (p² + q²))`
//!   to the heave force; the rigid-body term is its negative (the Newton–Euler equations, Fossen
//!   2021, ch. 3). MSS's sign makes the rigid-body Coriolis force do work
//!   (`νᵀ C_RB ν = 2 w (v p − u q) ≠ 0`).
//! * **Pitch Euler term.** MSS has `−(I_z − I_x) p r` in the pitch moment; Euler's equation
//!   gives `+(I_z − I_x) p r` (again `νᵀ C_RB ν ≠ 0` with MSS's sign). Here both rigid-body parts
//!   are `C_RB(ν_r) ν_r` from `M_RB`.
//! * **Cross-flow pitch moment.** MSS integrates `(w_r + x q)` for the pitch moment although the
//!   heave velocity of the strip at `x` is `w_r − x q` (MSS corrected the heave force in 2025 but
//!   not the moment). Here `M = ½ρ ∫ drag(x) (w_r − x q)/U_cf(x) x dx`, consistent with the heave
//!   force `Z = −½ρ ∫ drag(x) (w_r − x q)/U_cf(x) dx`.
//! * **Trapezoidal rule** for the cross-flow integrals over `[−L/2, L/2]` (11 stations; MSS gives
//!   the two end stations full weight, integrating over 1.1 L), as the project's
//!   [`cross_flow_drag`](crate::hydrodynamics::cross_flow_drag()).
//! * **No actuator wind-up.** MSS saturates the actuator *states* but integrates
//!   `δ̇ = (δ_c − sat(δ))/T_δ` with the raw command, so a command beyond the limit makes the
//!   state grow without bound (and the fin sticks at the limit long after the command returns).
//!   Here the command is saturated too, `δ̇ = (sat(δ_c) − sat(δ))/T_δ`: a state that starts inside
//!   the limits stays inside. Inside the limits this is MSS's model.
//! * **Current in `{b}` at any attitude**: `ν_c = [R(Θ)ᵀ v_cⁿ; 0₃]`, `ν̇_c = [−ω × v_c^b; 0₃]`
//!   (MSS rotates by the yaw angle only and keeps the yaw-rate part of `ν̇_c`; equal when
//!   `φ = θ = 0`, `p = q = 0`).
//! * **Units.** The propeller state and command are in rad/s (MSS: rpm; the limit 1500 rpm is
//!   converted once in [`NpsAuv::new`]). The state is `[η; ν; δ]` (MSS: `[ν; η; δ]`).
//! * **One density and gravity** from the [`Environment`]; the mass is `m = W/g`.

use nalgebra::{Matrix2x4, Matrix3, Matrix6, SVector, Vector3, Vector6};

use crate::error::Result;
use crate::model::{
    Body, Forces, Inertia, InputSpec, Quantity, Role, Vessel, VesselSignature,
    relative_velocity_terms, vessel_accessors, vessel_cast, vessel_forms,
};
use crate::real::{Real, cst};
use crate::restoring::restoring_rotation;
use crate::{Environment, coriolis};

/// Names of the 17 Euler-angle states `[η; ν; δ]`, in order.
pub const STATE_NAMES_EULER: [&str; 17] = [
    "x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r", "delta_r", "delta_s",
    "delta_bp", "delta_bs", "n",
];
/// Names of the 18 quaternion states `[p; q; ν; δ]` (scalar-first quaternion at index 3).
pub const STATE_NAMES_QUATERNION: [&str; 18] =
    crate::model::quaternion_state_names::<17, 18>(&STATE_NAMES_EULER);
/// Names of the five inputs: commanded rudder, stern-plane, port and starboard bow-plane angles
/// (rad) and propeller speed (rad/s).
pub const INPUT_NAMES: [&str; 5] = ["delta_r_c", "delta_s_c", "delta_bp_c", "delta_bs_c", "n_c"];

// Nondimensional (prime-system) hydrodynamic derivatives of the NPS AUV II, Healey & Lienard
// (1993), as tabulated in MSS npsauv.m.
const XPP: f64 = 7.0e-3;
const XQQ: f64 = -1.5e-2;
const XRR: f64 = 4.0e-3;
const XPR: f64 = 7.5e-4;
const XUDOT: f64 = -7.6e-3;
const XWQ: f64 = -2.0e-1;
const XVP: f64 = -3.0e-3;
const XVR: f64 = 2.0e-2;
const XQDS: f64 = 2.5e-2;
const XQDB2: f64 = -1.3e-3;
const XRDR: f64 = -1.0e-3;
const XVV: f64 = 5.3e-2;
const XWW: f64 = 1.7e-1;
const XVDR: f64 = 1.7e-3;
const XWDS: f64 = 4.6e-2;
const XWDB2: f64 = 0.5e-2;
const XDSDS: f64 = -1.0e-2;
const XDRDR: f64 = -1.0e-2;
const XQDSN: f64 = 2.0e-3;
const XWDSN: f64 = 3.5e-3;
const XDSDSN: f64 = -1.6e-3;

const YPDOT: f64 = 1.2e-4;
const YRDOT: f64 = 1.2e-3;
const YPQ: f64 = 4.0e-3;
const YQR: f64 = -6.5e-3;
const YVDOT: f64 = -5.5e-2;
const YP: f64 = 3.0e-3;
const YR: f64 = 3.0e-2;
const YVQ: f64 = 2.4e-2;
const YWP: f64 = 2.3e-1;
const YWR: f64 = -1.9e-2;
const YV: f64 = -1.0e-1;
const YVW: f64 = 6.8e-2;
const YDR: f64 = 2.7e-2;

const ZQDOT: f64 = -6.8e-3;
const ZPP: f64 = 1.3e-4;
const ZPR: f64 = 6.7e-3;
const ZRR: f64 = -7.4e-3;
const ZWDOT: f64 = -2.4e-1;
const ZQ: f64 = -1.4e-1;
const ZVP: f64 = -4.8e-2;
const ZVR: f64 = 4.5e-2;
const ZW: f64 = -3.0e-1;
const ZVV: f64 = -6.8e-2;
const ZDS: f64 = -7.3e-2;
const ZDB2: f64 = -1.3e-2;
const ZQN: f64 = -2.9e-3;
const ZWN: f64 = -5.1e-3;
const ZDSN: f64 = -1.0e-2;

const KPDOT: f64 = -1.0e-3;
const KRDOT: f64 = -3.4e-5;
const KPQ: f64 = -6.9e-5;
const KQR: f64 = 1.7e-2;
const KVDOT: f64 = 1.2e-4;
const KP: f64 = -1.1e-2;
const KR: f64 = -8.4e-4;
const KVQ: f64 = -5.1e-3;
const KWP: f64 = -1.3e-4;
const KWR: f64 = 1.4e-2;
const KV: f64 = 3.1e-3;
const KVW: f64 = -1.9e-1;
const KDB2: f64 = 0.0;
const KPN: f64 = -5.7e-4;
const KPROP: f64 = 0.0;

const MQDOT: f64 = -1.7e-2;
const MPP: f64 = 5.3e-5;
const MPR: f64 = 5.0e-3;
const MRR: f64 = 2.9e-3;
const MWDOT: f64 = -6.8e-3;
const MUQ: f64 = -6.8e-2;
const MVP: f64 = 1.2e-3;
const MVR: f64 = 1.7e-2;
const MUW: f64 = 1.0e-1;
const MVV: f64 = -2.6e-2;
const MDS: f64 = -4.1e-2;
const MDB2: f64 = 3.5e-3;
const MQN: f64 = -1.6e-3;
const MWN: f64 = -2.9e-3;
const MDSN: f64 = -5.2e-3;

const NPDOT: f64 = -3.4e-5;
const NRDOT: f64 = -3.4e-3;
const NPQ: f64 = -2.1e-2;
const NQR: f64 = 2.7e-3;
const NVDOT: f64 = 1.2e-3;
const NP: f64 = -8.4e-4;
const NR: f64 = -1.6e-2;
const NVQ: f64 = -1.0e-2;
const NWP: f64 = -1.7e-2;
const NWR: f64 = 7.4e-3;
const NV: f64 = -7.4e-3;
const NVW: f64 = -2.7e-2;
const NDR: f64 = -1.3e-2;
const NPROP: f64 = 0.0;

/// Sign with `sign(0) = 0` (MATLAB `sign`; `f64::signum(0) = 1`).
fn sign<T: Real>(x: T) -> T {
    if x > T::zero() {
        T::one()
    } else if x < T::zero() {
        -T::one()
    } else {
        T::zero()
    }
}

/// The NPS AUV II (Healey & Lienard 1993; MSS `npsauv`), with every constant matrix computed once
/// in [`new`](NpsAuv::new).
///
/// State: `x = [η; ν; δ]` with `δ = [δ_r, δ_s, δ_bp, δ_bs, n]` the actual rudder, stern-plane,
/// port and starboard bow-plane angles (rad) and propeller speed (rad/s): 17 numbers with Euler
/// angles (`Model<T, 17, 5>`) or 18 with a unit quaternion at index 3
/// (`Model<T, 18, 5>`). Input: the five commands `u = [δ_r,c, δ_s,c, δ_bp,c, δ_bs,c, n_c]`
/// (rad, rad/s; MSS: rpm). Each actuator is first order with `T_δ = 0.1 s` and saturated at
/// `|δ| ≤ 20°` and `|n| ≤ 1500 rpm = 157.08 rad/s` (MSS). The current is `env.current`. See the
/// [module documentation](self) for the equations and the deliberate differences from MSS.
///
/// # Example
/// ```
/// use marine_core::models::npsauv::NpsAuv;
/// use marine_core::model::Model;
/// use marine_core::Environment;
/// use nalgebra::SVector;
///
/// let auv = NpsAuv::new(Environment::default()).unwrap();
/// let rpm = 2.0 * core::f64::consts::PI / 60.0;
/// let mut x = SVector::<f64, 17>::zeros();
/// x[6] = 1.5;          // u = 1.5 m/s
/// x[16] = 500.0 * rpm; // propeller at 500 rpm
/// let u = SVector::<f64, 5>::from_column_slice(&[0.0, 0.0, 0.0, 0.0, 500.0 * rpm]);
/// let xdot = auv.derivative(0.0, &x, &u).unwrap();
/// assert!(xdot[6] < 0.0);              // slowing down at this propeller speed
/// assert_eq!(xdot[16], 0.0);           // the propeller is at its command
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct NpsAuv<T: Real = f64> {
    env: crate::model::ModelEnvironment<T>,
    /// Length L = 5.3 m (Healey & Lienard 1993; npsauv.m).
    length: T,
    /// Weight W = buoyancy B = 53 400 N (npsauv.m); mass `m = W/g`.
    weight: T,
    mass: T,
    /// CG `r_bg = [0, 0, 0.061]` m and CB `r_bb = 0` relative to the CO (npsauv.m).
    r_bg: Vector3<T>,
    r_bb: Vector3<T>,
    /// Prime-system scales `½ρL², ½ρL³, ½ρL⁴, ½ρL⁵`.
    r2: T,
    r3: T,
    r4: T,
    r5: T,
    /// `M_RB` with `I_x = 2038`, `I_y = I_z = 13 587`, `I_xy = I_yz = I_xz = −13.58` kg·m²
    /// (npsauv.m), `M_A = ½ρL³ T⁻¹ (−[derivatives]) T⁻¹`, `M`, `M⁻¹`.
    inertia: Inertia<T>,
    /// Cross-flow drag: `C_dy = 0.5`, `C_dz = 0.6`, mean height and width 0.53 m (npsauv.m).
    cd_y: T,
    cd_z: T,
    height: T,
    width: T,
    /// Propulsion: `C_d0 = 0.00385` (npsauv.m; Healey & Lienard 1993).
    cd0: T,
    /// Actuator limits (20° for the fins, 1500 rpm in rad/s) and time constant 0.1 s.
    limits: SVector<T, 5>,
    t_actuator: T,
}

impl<T: Real> NpsAuv<T> {
    /// Builds the model in `env` (density, gravity, current), computing `M_RB`, `M_A`, `M`, `M⁻¹`
    /// and the prime-system scales once; the propeller limit 1500 rpm is converted to rad/s.
    ///
    /// # Errors
    /// As [`Environment::validate`]; [`Error::NotPositiveDefinite`](crate::error::Error::NotPositiveDefinite) if `M` cannot be inverted.
    pub fn new(env: Environment<T>) -> Result<Self> {
        env.validate()?;
        let c = |x: f64| cst::<T>(x);
        let length = c(5.3);
        let weight = c(53400.0);
        let mass = weight / env.gravity;
        let r_bg = Vector3::new(T::zero(), T::zero(), c(0.061));
        let r_bb = Vector3::zeros();
        let half_rho = env.water_density / c(2.0);
        let l2 = length * length;
        let (r2, r3, r4, r5) = (
            half_rho * l2,
            half_rho * l2 * length,
            half_rho * l2 * l2,
            half_rho * l2 * l2 * length,
        );
        let (ix, iy, iz) = (c(2038.0), c(13587.0), c(13587.0));
        let (ixy, iyz, ixz) = (c(-13.58), c(-13.58), c(-13.58));
        let i_o = Matrix3::new(ix, -ixy, -ixz, -ixy, iy, -iyz, -ixz, -iyz, iz);
        let m_rb = crate::rigid_body::mass_matrix(mass, &r_bg, &i_o);
        let z = T::zero();
        #[rustfmt::skip]
        let derivs = Matrix6::new(
            c(XUDOT), z, z, z, z, z,
            z, c(YVDOT), z, c(YPDOT), z, c(YRDOT),
            z, z, c(ZWDOT), z, c(ZQDOT), z,
            z, c(KVDOT), z, c(KPDOT), z, c(KRDOT),
            z, z, c(MWDOT), z, c(MQDOT), z,
            z, c(NVDOT), z, c(NPDOT), z, c(NRDOT),
        );
        let t_inv = Matrix6::from_diagonal(&Vector6::new(
            T::one(),
            T::one(),
            T::one(),
            length,
            length,
            length,
        ));
        let m_a = t_inv * (-derivs) * t_inv * r3;
        let inertia = Inertia::new(m_rb, m_a)?;
        let fin = c(20.0) * T::pi() / c(180.0);
        let n_max = c(1500.0) * T::two_pi() / c(60.0);
        Ok(Self {
            env: env.into(),
            length,
            weight,
            mass,
            r_bg,
            r_bb,
            r2,
            r3,
            r4,
            r5,
            inertia,
            cd_y: c(0.5),
            cd_z: c(0.6),
            height: c(0.53),
            width: c(0.53),
            cd0: c(0.00385),
            limits: SVector::<T, 5>::from_column_slice(&[fin, fin, fin, fin, n_max]),
            t_actuator: c(0.1),
        })
    }

    vessel_accessors!(inherent:
        environment,
        /// MSS: `[~,~,M] = npsauv()`.
        mass_matrix,
        rigid_body_mass_matrix,
        /// Here `M_A = ½ρL³ T⁻¹ (−[X_u̇ …; …; N_ṙ]) T⁻¹`, `T⁻¹ = diag(1,1,1,L,L,L)`.
        added_mass_matrix,
    );

    /// The weight `W = B = 53 400 N` and the mass `m = W/g` (kg).
    pub fn weight_and_mass(&self) -> (T, T) {
        (self.weight, self.mass)
    }

    /// The length `L = 5.3 m`.
    pub fn length(&self) -> T {
        self.length
    }

    /// The actuator limits `[δ_max ×4 (rad), n_max (rad/s)] = [20°, 20°, 20°, 20°, 1500 rpm]`.
    pub fn actuator_limits(&self) -> &SVector<T, 5> {
        &self.limits
    }

    /// The actuator time constant `T_δ = 0.1 s` (all five actuators).
    pub fn actuator_time_constant(&self) -> T {
        self.t_actuator
    }

    /// Element-wise saturation `sat(δ)ᵢ = min(max(δᵢ, −δ_max,i), δ_max,i)` (rad, rad/s).
    pub fn saturate(&self, delta: &SVector<T, 5>) -> SVector<T, 5> {
        delta.zip_map(&self.limits, |v, lim| v.max(-lim).min(lim))
    }

    /// The actuator rates `δ̇ = (sat(δ_c) − sat(δ)) / T_δ` (rad/s, rad/s²) for the actuator
    /// states `δ` and the commands `δ_c`.
    pub fn actuator_rate(&self, delta: &SVector<T, 5>, command: &SVector<T, 5>) -> SVector<T, 5> {
        (self.saturate(command) - self.saturate(delta)) / self.t_actuator
    }

    /// The 2×4 input matrix `B_δ` of the control surfaces in pitch and yaw,
    /// `[τ₅; τ₆] = u² B_δ [δ_r, δ_s, δ_bp, δ_bs]ᵀ + b₀`, at propeller speed zero (`ε = −1`), as
    /// MSS's fourth output `[~,~,M,B_delta] = npsauv()`:
    /// `B_δ = ½ρL³ [0, M_δs − M_δsn, M_δb/2, M_δb/2; N_δr, 0, 0, 0]` (kg·m⁻¹ … N·m·s²/m²).
    pub fn pitch_yaw_input_matrix(&self) -> Matrix2x4<T> {
        let c = |x: f64| cst::<T>(x);
        let z = T::zero();
        let r3 = self.r3;
        Matrix2x4::new(
            z,
            r3 * (c(MDSN) * -T::one() + c(MDS)),
            r3 * c(MDB2),
            r3 * c(MDB2),
            r3 * c(NDR),
            z,
            z,
            z,
        )
    }

    /// The speed `U = √(u² + v² + w²)` (m/s), MSS's second output. `ν` is read at index
    /// `NX − 11` (after `η`), so this works for both state layouts.
    pub fn speed<const NX: usize>(&self, x: &SVector<T, NX>) -> T {
        x.fixed_rows::<3>(NX - 11).norm()
    }

    /// The force terms at `body` without the current's inertial force (see [`Vessel::forces`]),
    /// with the actual actuator states `δ = body.actuators` (saturated here as in MSS).
    #[inline(always)]
    fn terms(&self, body: &Body<'_, T>) -> Forces<T> {
        let c = |x: f64| cst::<T>(x);
        let a = body.actuators;
        let d = self.saturate(&SVector::<T, 5>::from_column_slice(&a[..5]));
        let (dr, ds, dbp, dbs, n_p) = (d[0], d[1], d[2], d[3], d[4]);
        let (r2, r3, r4, r5) = (self.r2, self.r3, self.r4, self.r5);

        // Current: ν_r = ν − ν_c with ν_c = [Rᵀ v_cⁿ; 0] from the body.
        let nu = &body.nu;
        let nu_r = body.nu_r();
        let (u, ur, vr, wr) = (nu[0], nu_r[0], nu_r[1], nu_r[2]);
        let (p, q, rr) = (nu[3], nu[4], nu[5]);

        // Propulsion (Healey & Lienard 1993): η_p = 0.012 n / u, X_prop = C_d0 (|η_p| η_p − 1),
        // and the correction factor ε of the propeller-wash terms.
        let eps_prop = c(1e-10);
        let prop = c(0.012) * n_p / (u + eps_prop);
        // X_prop = C_d0 (|η_p| η_p − 1) is thrust minus the axial hull drag: the thrust
        // C_d0 |η_p| η_p u_r² is in τ_control, the drag −C_d0 u_r² with the hull terms.
        let x_prop = self.cd0 * prop.abs() * prop;
        let l2 = self.length * self.length;
        let ct = c(0.008) * l2 * prop.abs() * prop / c(2.0);
        let ct1 = c(0.008) * l2 / c(2.0);
        let epsilon = -T::one()
            + sign(n_p) / sign(u + eps_prop) * ((ct + T::one()).sqrt() - T::one())
                / ((ct1 + T::one()).sqrt() - T::one() + eps_prop);

        let ur2 = ur * ur;
        let tau1 = r3 * (c(XRDR) * ur * rr * dr + (c(XQDS) * ds + c(XQDB2) * (dbp + dbs)) * ur * q)
            + r2 * (c(XVDR) * ur * vr * dr
                + (c(XWDS) * ds + c(XWDB2) * (dbs + dbp)) * ur * wr
                + (c(XDSDS) * ds * ds + c(XDRDR) * dr * dr) * ur2)
            + r3 * c(XQDSN) * ur * q * ds * epsilon
            + r2 * (c(XWDSN) * ur * wr * ds + c(XDSDSN) * ur2 * ds * ds) * epsilon
            + r2 * ur2 * x_prop;
        let tau2 = r2 * c(YDR) * ur2 * dr;
        let tau3 = r2 * ur2 * (c(ZDS) * ds + c(ZDB2) * (dbs + dbp))
            + r3 * c(ZQN) * ur * q * epsilon
            + r2 * (c(ZWN) * ur * wr + c(ZDSN) * ur2 * ds) * epsilon;
        let tau4 = r4 * c(KPN) * ur * p * epsilon
            + r3 * ur2 * ur * c(KPROP)
            + r3 * ur2 * c(KDB2) * (dbp + dbs);
        let tau5 = r4 * c(MQN) * ur * q * epsilon
            + r3 * (c(MWN) * wr * ur + c(MDSN) * ur2 * ds) * epsilon
            + r3 * ur2 * (c(MDS) * ds + c(MDB2) * (dbp + dbs));
        let tau6 = r3 * ur2 * c(NPROP) + r3 * ur2 * c(NDR) * dr;
        let tau_control = Vector6::new(tau1, tau2, tau3, tau4, tau5, tau6);

        // Velocity-dependent hydrodynamic derivatives (the rigid-body terms are in C_RB).
        let x_h = r2 * (c(XVV) * vr * vr + c(XWW) * wr * wr - self.cd0 * ur2)
            + r3 * (c(XVR) * vr * rr + c(XWQ) * wr * q + c(XVP) * vr * p)
            + r4 * (c(XQQ) * q * q + c(XRR) * rr * rr + c(XPR) * p * rr + c(XPP) * p * p);
        let y_h = r2 * (c(YV) * ur * vr + c(YVW) * vr * wr)
            + r3 * (c(YP) * ur * p
                + c(YR) * ur * rr
                + c(YVQ) * vr * q
                + c(YWP) * wr * p
                + c(YWR) * wr * rr)
            + r4 * (c(YPQ) * p * q + c(YQR) * q * rr);
        let z_h = r2 * (c(ZW) * wr * ur + c(ZVV) * vr * vr)
            + r3 * (c(ZQ) * ur * q + c(ZVP) * vr * p + c(ZVR) * vr * rr)
            + r4 * (c(ZPP) * p * p + c(ZPR) * p * rr + c(ZRR) * rr * rr);
        let k_h = r3 * (c(KV) * ur * vr + c(KVW) * vr * wr)
            + r4 * (c(KP) * ur * p
                + c(KR) * ur * rr
                + c(KVQ) * vr * q
                + c(KWP) * wr * p
                + c(KWR) * wr * rr)
            + r5 * (c(KPQ) * p * q + c(KQR) * q * rr);
        let m_h = r3 * (c(MUW) * ur * wr + c(MVV) * vr * vr)
            + r4 * (c(MUQ) * ur * q + c(MVP) * vr * p + c(MVR) * vr * rr)
            + r5 * (c(MPP) * p * p + c(MPR) * p * rr + c(MRR) * rr * rr);
        let n_h = r3 * (c(NV) * ur * vr + c(NVW) * vr * wr)
            + r4 * (c(NP) * ur * p
                + c(NR) * ur * rr
                + c(NVQ) * vr * q
                + c(NWP) * wr * p
                + c(NWR) * wr * rr)
            + r5 * (c(NPQ) * p * q + c(NQR) * q * rr);
        let tau_hydro = Vector6::new(x_h, y_h, z_h, k_h, m_h, n_h);

        let tau_cf = self.cross_flow(vr, wr, q, rr);
        Forces {
            coriolis: coriolis::force(&self.inertia.m_rb, &nu_r),
            damping: -(tau_hydro + tau_cf),
            restoring: restoring_rotation(
                self.weight,
                self.weight,
                &body.rotation,
                &self.r_bg,
                &self.r_bb,
            ),
            actuator: tau_control,
            current_inertia: Vector6::zeros(),
        }
    }

    /// Healey's strip-theory cross-flow drag (N, N·m) by the trapezoidal rule on 11 stations:
    ///
    /// ```text
    /// v(x) = v_r + x r,  w(x) = w_r − x q,  U_cf = √(v² + w²) + 10⁻⁶
    /// d(x) = C_dy h v(x)² + C_dz b w(x)²
    /// τ = −½ρ ∫ d(x)/U_cf [0, v, w, 0, −x w, x v] dx
    /// ```
    fn cross_flow(&self, vr: T, wr: T, q: T, r: T) -> Vector6<T> {
        let c = |x: f64| cst::<T>(x);
        let dx = self.length / c(10.0);
        let (mut cy, mut cz, mut cm, mut cn) = (T::zero(), T::zero(), T::zero(), T::zero());
        for i in 0..=10 {
            let x = -self.length / c(2.0) + dx * c(i as f64);
            let wgt = if i == 0 || i == 10 { dx / c(2.0) } else { dx };
            let vx = vr + x * r;
            let wx = wr - x * q;
            let ucf = (vx * vx + wx * wx).sqrt() + c(1e-6);
            let drag = self.cd_y * self.height * vx * vx + self.cd_z * self.width * wx * wx;
            let k = wgt * drag / ucf;
            cy += k * vx;
            cz += k * wx;
            cm += k * wx * x;
            cn += k * vx * x;
        }
        let h = self.env.water_density / c(2.0);
        Vector6::new(T::zero(), -h * cy, -h * cz, T::zero(), h * cm, -h * cn)
    }
}

/// The actuator limit of the four fins, 20° (rad) (npsauv.m).
const DELTA_MAX: f64 = 20.0 * core::f64::consts::PI / 180.0;
/// The propeller limit 1500 rpm in rad/s (npsauv.m).
const N_MAX: f64 = 1500.0 * 2.0 * core::f64::consts::PI / 60.0;

/// Name, inputs (commands) and actuator states of the NPS AUV II. The signs are those of the
/// model's derivatives (Healey & Lienard 1993): a positive rudder (`N_δr < 0`) turns the vehicle
/// to port, a positive stern plane (`M_δs < 0`) pitches the nose down, positive bow planes
/// (`M_δb/2 > 0`) pitch it up (checked in the tests).
pub const SIGNATURE: VesselSignature = VesselSignature {
    name: "npsauv",
    inputs: &[
        InputSpec::limited("delta_r_c", "rad", Role::Rudder, -DELTA_MAX, DELTA_MAX, -1),
        InputSpec::limited(
            "delta_s_c",
            "rad",
            Role::SternPlane,
            -DELTA_MAX,
            DELTA_MAX,
            -1,
        ),
        InputSpec::limited(
            "delta_bp_c",
            "rad",
            Role::BowPlane,
            -DELTA_MAX,
            DELTA_MAX,
            1,
        ),
        InputSpec::limited(
            "delta_bs_c",
            "rad",
            Role::BowPlane,
            -DELTA_MAX,
            DELTA_MAX,
            1,
        ),
        InputSpec::limited("n_c", "rad/s", Role::Shaft, -N_MAX, N_MAX, 1),
    ],
    actuator_states: &[
        Quantity::new("delta_r", "rad", Role::Rudder),
        Quantity::new("delta_s", "rad", Role::SternPlane),
        Quantity::new("delta_bp", "rad", Role::BowPlane),
        Quantity::new("delta_bs", "rad", Role::BowPlane),
        Quantity::new("n", "rad/s", Role::Shaft),
    ],
};

/// The terms of the NPS AUV II (Healey & Lienard 1993; MSS `npsauv`), which writes
/// `M ν̇_r = τ_control + τ_hydro(ν_r) + τ_crossflow(ν_r) − C_RB(ν_r) ν_r − g(η)`. In [`Forces`]:
/// `coriolis = C_RB(ν_r) ν_r` (Sagatun–Fossen form of `M_RB`, in the relative velocity as the
/// source writes it); `damping = −τ_hydro − τ_crossflow`, every velocity-dependent hydrodynamic
/// derivative (`X_vv`, `Y_v`, `Z_q`, `M_uw`, …; the source does not separate the added-mass
/// Coriolis and Munk terms from the damping, so they are all here), the axial hull drag
/// `−½ρL² C_d0 u_r²` (the `−1` of Healey's `X_prop = C_d0 (|η_p| η_p − 1)`) and the
/// strip-theory cross-flow drag; `restoring = g(R)`; `actuator = τ_control`, the fins and the
/// propeller thrust `½ρL² C_d0 |η_p| η_p u_r²` (including the propeller-wash terms `X_qδsn`,
/// `Z_qn`, `M_qn`, … scaled by `ε`) at the actual, saturated actuator states;
/// `current_inertia = M ν̇_c`. The actuator rates are
/// `δ̇ = (sat(δ_c) − sat(δ)) / T_δ`.
impl<T: Real> Vessel<T> for NpsAuv<T> {
    vessel_accessors!(SIGNATURE);

    fn actuator_rates(&self, body: &Body<'_, T>, u: &[T], rates: &mut [T]) -> Result<()> {
        let delta = SVector::<T, 5>::from_column_slice(&body.actuators[..5]);
        let command = SVector::<T, 5>::from_column_slice(&u[..5]);
        rates[..5].copy_from_slice(self.actuator_rate(&delta, &command).as_slice());
        Ok(())
    }

    relative_velocity_terms!(checked
        /// The model's own form.
        ///
        /// # Errors
        /// [`Error::NonFinite`](crate::error::Error::NonFinite) (`"nu_dot"`) for a non-finite result, for example at
        /// `u = −10⁻¹⁰` m/s, where the propulsion model is singular.
        |self, body, _u| self.terms(body)
    );
}

vessel_forms!(NpsAuv, SIGNATURE, inputs = 5, euler = 17, quaternion = 18);

vessel_cast!(
    /// The NPS AUV II on another scalar: [`NpsAuv::new`] in the cast environment (the model has no other parameters).
    NpsAuv,
    |self| { NpsAuv::new(crate::model::Cast::cast(self.environment())?) }
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;
    use crate::integrators::FixedStep;
    use crate::model::Model;
    use crate::model::testing::{
        VesselCase, check_input_signs, check_vessel_case, finite_f32_derivative,
        to_quaternion_state,
    };
    use crate::simulation::simulate;
    use approx::assert_relative_eq;

    const RPM: f64 = 2.0 * core::f64::consts::PI / 60.0;

    fn auv() -> NpsAuv<f64> {
        NpsAuv::new(Environment::default()).unwrap()
    }

    fn state() -> SVector<f64, 17> {
        SVector::<f64, 17>::from_column_slice(&[
            1.0,
            -2.0,
            5.0,
            0.1,
            -0.15,
            0.7,
            2.0,
            0.1,
            -0.05,
            0.02,
            -0.03,
            0.05,
            0.05,
            -0.1,
            0.08,
            0.06,
            700.0 * RPM,
        ])
    }

    fn cmd(v: [f64; 5]) -> SVector<f64, 5> {
        SVector::<f64, 5>::from_column_slice(&v)
    }

    #[test]
    fn shared_vessel_checks_with_a_current() {
        let mut m = auv();
        let fin = 20f64.to_radians();
        let (f, n) = (1.2 * fin, RPM);
        let inputs = [(-f, f), (-f, f), (-f, f), (-f, f), (300.0 * n, 1600.0 * n)];
        let actuators = vec![(-fin, fin); 4];
        let u = cmd([0.1, -0.05, 0.02, 0.03, 800.0 * RPM]);
        let case = VesselCase::new(2.0, state(), u, inputs)
            .actuators([actuators, vec![(300.0 * n, 1500.0 * n)]].concat())
            .names(&STATE_NAMES_EULER, &STATE_NAMES_QUATERNION, &INPUT_NAMES);
        check_vessel_case::<_, 17, 18, 5>(&mut m, &case);
    }

    #[test]
    fn signature_names_limits_and_signs() {
        use crate::model::Role;
        let m = auv();
        let sig = m.euler().signature();
        assert_eq!(sig.n_x(), 17);
        assert_eq!(sig.state_index(Role::Shaft), Some(16));
        assert_eq!(sig.input_index(Role::BowPlane), Some(2));
        for (s, lim) in sig.inputs.iter().zip(m.actuator_limits().iter()) {
            assert_relative_eq!(s.max, *lim, max_relative = 1e-15);
            assert_relative_eq!(s.min, -*lim, max_relative = 1e-15);
        }
        // Each sign from the derivative at 2 m/s, the actuator at its command: a positive
        // rudder turns to port (ṙ < 0), a positive stern plane pitches the nose down (q̇ < 0),
        // positive bow planes pitch it up (q̇ > 0), more shaft speed accelerates.
        let mut x0 = SVector::<f64, 17>::zeros();
        x0[6] = 2.0;
        x0[16] = 800.0 * RPM;
        let u0 = cmd([0.0, 0.0, 0.0, 0.0, 800.0 * RPM]);
        let steps = [(0, 0.1), (1, 0.1), (2, 0.1), (3, 0.1), (4, 1000.0 * RPM)];
        check_input_signs(&m.euler(), &x0, &u0, &steps);
    }

    /// The rigid-body terms on the right-hand side as npsauv.m writes them, with MSS's signs
    /// (`fixed = false`) or with the heave and pitch signs corrected (`fixed = true`).
    fn mss_rigid_body(m: &NpsAuv<f64>, nu: &Vector6<f64>, fixed: bool) -> Vector6<f64> {
        let mass = m.mass;
        let (ix, iy, iz, ixy, iyz, ixz) = (2038.0, 13587.0, 13587.0, -13.58, -13.58, -13.58);
        let (xg, yg, zg) = (0.0, 0.0, 0.061);
        let (u, v, w, p, q, r) = (nu[0], nu[1], nu[2], nu[3], nu[4], nu[5]);
        let s = if fixed { -1.0 } else { 1.0 };
        let x = mass * v * r - mass * w * q + mass * xg * (q * q + r * r)
            - mass * yg * p * q
            - mass * zg * p * r;
        let y = -mass * (u * r - w * p + xg * p * q - yg * (p * p + r * r) + zg * q * r);
        let z = s * mass * (v * p - u * q + xg * p * r + yg * q * r - zg * (p * p + q * q));
        let k = (iy - iz) * q * r - ixy * p * r - (r * r - q * q) * iyz + ixz * p * q
            - mass * (yg * (v * p - u * q) - zg * (u * r - w * p));
        let mm = -s * (iz - ix) * p * r + ixy * q * r - iyz * p * q - (p * p - r * r) * ixz
            + mass * (xg * (v * p - u * q) - zg * (w * q - v * r));
        let n = (ix - iy) * p * q + (p * p - q * q) * ixy + iyz * p * r
            - ixz * q * r
            - mass * (xg * (u * r - w * p) - yg * (w * q - v * r));
        Vector6::new(x, y, z, k, mm, n)
    }

    #[test]
    fn rigid_body_coriolis_is_newton_euler_and_does_no_work() {
        let m = auv();
        let nu = Vector6::new(1.2, 0.3, -0.4, 0.2, -0.3, 0.25);
        let ours = -coriolis::force(&m.inertia.m_rb, &nu);
        assert_relative_eq!(nu.dot(&ours), 0.0, epsilon = 1e-9);
        let fixed = mss_rigid_body(&m, &nu, true);
        assert_relative_eq!(ours, fixed, epsilon = 1e-9, max_relative = 1e-12);
        // MSS's signs: the "Coriolis" force does work, 2 w (v p − u q) m + 2 (I_x − I_z) p q r.
        let mss = mss_rigid_body(&m, &nu, false);
        assert!(nu.dot(&mss).abs() > 100.0, "{}", nu.dot(&mss));
    }

    #[test]
    fn actuators_are_first_order_and_saturated() {
        let m = auv();
        let mut x = SVector::<f64, 17>::zeros();
        x[6] = 2.0;
        x[16] = 600.0 * RPM;
        let lim = *m.actuator_limits();
        assert_relative_eq!(lim[0], 20f64.to_radians());
        assert_relative_eq!(lim[4], 1500.0 * RPM);
        // A command far beyond the limits: the states approach the limits and never exceed them.
        let u = cmd([1.0, -1.0, 2.0, -2.0, 5000.0 * RPM]);
        let inputs = [u; 200];
        let mut out = [SVector::<f64, 17>::zeros(); 201];
        simulate(&m, FixedStep::Rk4, 0.0, 0.01, &x, &inputs, &mut out).unwrap();
        for s in &out {
            for i in 0..5 {
                assert!(
                    s[12 + i].abs() <= lim[i] * (1.0 + 1e-12),
                    "actuator {i} = {}",
                    s[12 + i]
                );
            }
        }
        // After 2 s = 20 T the states are at the limits (e^-20).
        let last = out[200];
        assert_relative_eq!(last[12], lim[0], max_relative = 1e-6);
        assert_relative_eq!(last[13], -lim[1], max_relative = 1e-6);
        assert_relative_eq!(last[16], lim[4], max_relative = 1e-6);
        // Inside the limits, exactly first order: δ(t) = δ_c (1 − e^{−t/T}).
        let x0 = SVector::<f64, 17>::zeros();
        let d = m.actuator_rate(
            &x0.fixed_rows::<5>(12).into_owned(),
            &cmd([0.1, 0.0, 0.0, 0.0, 0.0]),
        );
        assert_relative_eq!(d[0], 1.0);
        // States beyond the limits act as the limits in the forces.
        let mut xs = state();
        let mut xl = state();
        xs[12] = 1.0;
        xl[12] = lim[0];
        let u0 = SVector::<f64, 5>::zeros();
        let nu_dot = |x: &SVector<f64, 17>| -> Vector6<f64> {
            Model::<f64, 17, 5>::derivative(&m, 0.0, x, &u0)
                .unwrap()
                .fixed_rows::<6>(6)
                .into_owned()
        };
        let a1 = nu_dot(&xs);
        let a2 = nu_dot(&xl);
        assert_eq!(a1, a2);
    }

    #[test]
    fn level_rest_is_equilibrium_and_pitch_restores() {
        let m = auv();
        let mut x = SVector::<f64, 17>::zeros();
        let f = Model::<f64, 17, 5>::derivative(&m, 0.0, &x, &SVector::zeros()).unwrap();
        assert!(f.iter().all(|v| v.abs() < 1e-12));
        x[4] = 0.2;
        let f = Model::<f64, 17, 5>::derivative(&m, 0.0, &x, &SVector::zeros()).unwrap();
        // Restoring moment −W z_G sin θ, through M⁻¹.
        let g = Vector6::new(0.0, 0.0, 0.0, 0.0, -53400.0 * 0.061 * 0.2f64.sin(), 0.0);
        let want = m.mass_matrix().try_inverse().unwrap() * g;
        for i in 0..6 {
            assert_relative_eq!(f[6 + i], want[i], epsilon = 1e-12);
        }
        assert!(f[10] < 0.0);
    }

    #[test]
    fn mass_matrix_and_input_matrix() {
        let m = auv();
        let mm = m.mass_matrix();
        assert_relative_eq!(*mm, mm.transpose(), epsilon = 1e-9);
        assert!(mm.cholesky().is_some());
        assert_relative_eq!(m.weight_and_mass().1, 53400.0 / 9.81);
        let b = m.pitch_yaw_input_matrix();
        assert_eq!(b[(0, 0)], 0.0);
        assert!(b[(1, 0)] < 0.0);
        assert_relative_eq!(m.speed(&state()), (4.0f64 + 0.01 + 0.0025).sqrt());
        assert_relative_eq!(
            m.speed(&to_quaternion_state::<17, 18>(&state())),
            m.speed(&state())
        );
    }

    #[test]
    fn bad_states_are_reported() {
        let m = auv();
        let u = SVector::<f64, 5>::zeros();
        let mut x = state();
        x[4] = core::f64::consts::FRAC_PI_2;
        assert!(matches!(
            Model::<f64, 17, 5>::derivative(&m, 0.0, &x, &u),
            Err(Error::EulerSingularity { .. })
        ));
        let mut x = state();
        x[6] = -1e-10;
        assert!(Model::<f64, 17, 5>::derivative(&m, 0.0, &x, &u).is_err());
        let mut x = state();
        x[15] = f64::NAN;
        assert!(Model::<f64, 17, 5>::derivative(&m, 0.0, &x, &u).is_err());
        let mut xq = to_quaternion_state::<17, 18>(&state());
        xq[3] *= 2.0;
        assert!(Model::<f64, 18, 5>::derivative(&m, 0.0, &xq, &u).is_err());
        let bad = Environment {
            water_density: -1.0,
            ..Default::default()
        };
        assert!(NpsAuv::new(bad).is_err());
    }

    #[test]
    fn runs_in_f32() {
        let m = NpsAuv::<f32>::new(Environment::default()).unwrap();
        let actuators = [0.0, 0.0, 0.0, 0.0, 50.0];
        finite_f32_derivative::<_, 17, 5>(&m, 1.5, &actuators, &SVector::repeat(0.05));
    }
}

//! The Maritime Robotics Otter USV: a 2.0 m, 1.08 m beam, 55 kg catamaran with two fixed
//! propellers, one in each pontoon (MSS `CRAFT/USV/models/otter.m`, Fossen 2021 §§6–9 and 13;
//! PythonVehicleSimulator `vehicles/otter.py` for the propeller-speed dynamics).
//!
//! A payload of mass `m_p ∈ [0, 45]` kg at `r_p` (m, from the CO) moves the CG and the inertia
//! and trims the craft. Equations of motion (Fossen 2021, eq. 6.101 with an irrotational current;
//! MSS `otter.m`):
//!
//! ```text
//! η̇ = J(η) ν
//! M ν̇_r + C(ν_r) ν_r + D(ν_r) ν_r + G η = τ + τ_cf + E g₀(η),      ν̇_r = ν̇ − ν̇_c
//! T_n ṅᵢ + nᵢ = sat(nᵢ,cmd),   i = 1, 2                  (PythonVehicleSimulator, T_n = 0.1 s)
//! ```
//!
//! * `M = M_RB + M_A`: `M_RB = H(r_g)ᵀ diag((m + m_p) I₃, I_g) H(r_g)` about the CO, with the
//!   total CG `r_g = (m r_g,hull + m_p r_p)/(m + m_p)` and `I_g = I_hull − m S(r_hull)² −
//!   m_p S(r_p − r_g)²` about it (hull radii of gyration `0.4 B`, `0.25 L`, `0.25 L`, hull CG
//!   `[0.2, 0, −0.2]` m); `M_A = diag(−X_u̇, 1.5 m, m, 0.2 I_g,xx, 0.8 I_g,yy, 1.7 I_g,zz)` with
//!   `X_u̇` from [`added_mass_surge`] (Söding) for the hull mass `m = 55` kg.
//! * `C(ν_r) = C_RB(ω) + C_A(ν_r)`: the linear-velocity-independent `C_RB` at the CG moved to the
//!   CO, so that `M_RB ν̇ + C_RB(ν) ν = M_RB ν̇_r + C_RB(ν_r) ν_r` (Fossen 2021, Property 8.1);
//!   `C_A` by [`coriolis::force`] (MSS `m2c`, with the Munk moment).
//! * `D(ν_r) ν_r = −[X_u u_r, Y_v v_r, Z_w w_r, K_p p_r, M_q q_r, N_r (1 + 10 |r_r|) r_r]`, with
//!   `X_u = −24.4 g / U_max` (`U_max = 6` kn), `Y_v = −M₂₂/1 s`, `N_r = −M₆₆/1 s`, and relative
//!   damping ratios 0.3, 0.2, 0.4 at the heave, roll and pitch natural frequencies
//!   `ωᵢ = √(Gᵢᵢ/Mᵢᵢ)` (pitch with the stiffness about the CF, `ρ g ∇ GM_L`, as MSS).
//! * `τ_cf`: strip-theory cross-flow drag of one pontoon beam (0.25 m) at the draft `T`
//!   ([`cross_flow_drag`], Hoerner's `C_d`).
//! * `G`: linear restoring of the two pontoons about the centre of flotation `x_F = −0.2` m
//!   ([`restoring_matrix`]); `∇ = (m + m_p)/ρ`, `T = ∇/(2 C_b B_pont L)` with `C_b = 0.4`,
//!   `C_w = 0.75`.
//! * `g₀ = [Rᵀ [0, 0, m_p g]; r_p × Rᵀ [0, 0, m_p g]]`, the payload weight, of which the heave,
//!   roll and pitch parts act (`E = diag(0, 0, 1, 1, 1, 0)`); `z = 0` is the draft without
//!   payload (13.4 cm), so the payload sinks and trims the craft to its equilibrium.
//! * `τ = [T₁ + T₂, 0, 0, 0, 0, 0.395 (T₁ − T₂)]`, `Tᵢ = k± nᵢ|nᵢ|` with the bollard-pull fit
//!   `k₊ = 0.02216/2`, `k₋ = 0.01289/2` N·s²/rad² ([`Propeller`], [`PropellerCurve::Quadratic`]),
//!   propeller 1 to port (left), 2 to starboard; shaft speeds limited to
//!   `n_min = −√(13.6 g / 2k₋) ≈ −101.7` rad/s, `n_max = √(24.4 g / 2k₊) ≈ 103.9` rad/s.
//!
//! ## Differences from MSS (deliberate)
//! * **Kinematics at the true attitude.** MSS shifts `η` by the trim `η₀` (from `G η₀ = g₀`)
//!   and then evaluates `J(η − η₀)`, so its `η̇` uses roll and pitch angles off by the trim
//!   (for any payload `θ₀ ≠ 0`, because the heave force acts away from the CF). Here
//!   `η̇ = J(η) ν`. The restoring term is the same: `G(η − η₀) = G η − E g₀` exactly, since `G`
//!   has no surge, sway or yaw rows.
//! * **Propeller-speed dynamics.** MSS takes the actual shaft speeds as input (12 states);
//!   here the two shaft speeds are states with the first-order lag of PythonVehicleSimulator
//!   (`T_n = 0.1` s), inputs are the commanded speeds (rad/s), saturated to `[n_min, n_max]`,
//!   so the state has 14 (Euler) or 15 (quaternion) numbers. MSS's `otter(x, n, …)` is the
//!   derivative at shaft states equal to MSS's `n` (the propellers see the actual speeds).
//! * **Current at any attitude.** MSS rotates the current into `{b}` by the yaw angle alone,
//!   `ν_c = [V_c cos(β_c − ψ), V_c sin(β_c − ψ), 0, 0, 0, 0]`; here `ν_c = [R(Θ)ᵀ v_cⁿ; 0₃]`, equal
//!   when `φ = θ = 0` (`ν̇_c = [−ω × v_c^b; 0₃]` in both). `env.current.vertical` is honoured (MSS
//!   has a 2-D current only).
//! * **Cross-flow drag** uses the trapezoidal rule ([`cross_flow_drag`]; MSS a rectangle rule
//!   over 1.05 L).
//! * **Environment.** `ρ` and `g` come from the [`Environment`] (MSS: 1025 kg/m³, 9.81 m/s²,
//!   the defaults); the bollard pulls 24.4 and 13.6 kgf and `X_u` use the same `g`.
//! * **Payload range.** MSS documents `0 ≤ m_p ≤ 45` kg but does not check it; [`Otter::new`]
//!   returns an error outside it.
//!
//! ## Differences from PythonVehicleSimulator (`otter.py`), where this model follows MSS
//! PythonVehicleSimulator uses `X_u̇ = −0.1 m`, the older inertia `I_hull − m S(r_g)² −
//! m_p S(r_p)²` (lever arms about the CO instead of the total CG), adds all six components of
//! `g₀` (also the surge and sway weight components and the yaw moment), keeps only the yaw-rate
//! part of `ν̇_c`, integrates with forward Euler inside the model, and clips the propeller states
//! rather than the commands.
//!
//! [`added_mass_surge`]: crate::hydrodynamics::added_mass_surge()
//! [`cross_flow_drag`]: crate::hydrodynamics::cross_flow_drag()
//! [`restoring_matrix`]: crate::restoring::restoring_matrix
//! [`coriolis::force`]: crate::coriolis::force

use nalgebra::{Matrix3, Matrix6, SVector, Vector2, Vector3, Vector6};

use crate::Environment;
use crate::actuators::{FirstOrderLag, Propeller, PropellerCurve};
use crate::coriolis;
use crate::error::{Error, Result, check_finite};
use crate::hydrodynamics::{CrossFlowDragModel, added_mass_surge, cross_flow_drag, hoerner};
use crate::math::{h_matrix, skew};
use crate::model::{
    Body, Forces, Inertia, InputSpec, Quantity, Role, Vessel, VesselSignature,
    relative_velocity_terms, vessel_accessors, vessel_cast, vessel_forms,
};
use crate::real::{Real, cst, to_f64};
use crate::restoring::restoring_matrix;
use crate::thrusters::Thruster;

/// Names of the 14 Euler-angle states `[η; ν; n₁, n₂]`, in order.
pub const STATE_NAMES_EULER: [&str; 14] = [
    "x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r", "n1", "n2",
];
/// Names of the 15 quaternion states `[p; q; ν; n₁, n₂]` (scalar-first quaternion at index 3).
pub const STATE_NAMES_QUATERNION: [&str; 15] =
    crate::model::quaternion_state_names::<14, 15>(&STATE_NAMES_EULER);
/// Names of the two inputs: commanded shaft speeds of the port (left) and starboard (right)
/// propellers (rad/s).
pub const INPUT_NAMES: [&str; 2] = ["n1_cmd", "n2_cmd"];

/// The largest payload MSS documents for the Otter (kg; otter.m).
pub const MAX_PAYLOAD: f64 = 45.0;

/// The Otter USV (MSS `otter`), with every constant matrix computed once in [`Otter::new`].
///
/// State: `x = [η; ν; n₁, n₂]` with Euler angles (14 numbers, `Model<T, 14, 2>`) or with a
/// unit quaternion at index 3 (15 numbers, `Model<T, 15, 2>`); `n₁`, `n₂` are the actual
/// shaft speeds (rad/s) of the port and starboard propellers. Input: the commanded shaft speeds
/// `u = [n₁,cmd, n₂,cmd]` (rad/s, as MSS). The ocean current is `env.current` (MSS `V_c`,
/// `beta_c` are its `speed` and `direction`). See the [module documentation](self) for the
/// equations, the sources of every constant and the deliberate differences from MSS.
///
/// # Example
/// ```
/// use marine_core::models::otter::Otter;
/// use marine_core::model::Model;
/// use marine_core::Environment;
/// use nalgebra::{SVector, Vector2, Vector3};
///
/// let usv = Otter::new(25.0, Vector3::zeros(), Environment::default()).unwrap();
/// let mut x = SVector::<f64, 14>::zeros();
/// x[12] = 80.0; x[13] = 80.0;                       // both shafts at 80 rad/s
/// let xdot = usv.derivative(0.0, &x, &Vector2::new(80.0, 80.0)).unwrap();
/// assert!(xdot[6] > 0.0);                            // accelerating ahead
/// assert!(xdot[11].abs() < 1e-12);                   // no yaw with equal thrust
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Otter<T: Real = f64> {
    env: crate::model::ModelEnvironment<T>,
    /// Hull length L = 2.0 m, beam B = 1.08 m (otter.m).
    length: T,
    beam: T,
    /// Hull mass m = 55 kg (otter.m) and payload m_p (kg) at r_p (m).
    hull_mass: T,
    payload_mass: T,
    payload_position: Vector3<T>,
    /// Total CG r_g (m) and inertia I_g about it (kg m²).
    r_g: Vector3<T>,
    inertia_cg: Matrix3<T>,
    m_total: T,
    /// Draft T (m) and pontoon beam B_pont = 0.25 m (otter.m).
    draft: T,
    pontoon_beam: T,
    /// The pontoons' constant 2-D cross-flow coefficient `Hoerner(B_pont, T)` (MSS `Hoerner`),
    /// computed once.
    cd_cross_flow: T,
    inertia: Inertia<T>,
    g_matrix: Matrix6<T>,
    /// Linear damping derivatives `[X_u, Y_v, Z_w, K_p, M_q, N_r]` (negative).
    damping: Vector6<T>,
    /// Port and starboard propellers (bollard-pull fit, lever arms ∓0.395 m).
    propellers: [Propeller<T>; 2],
    /// Shaft-speed lag: `T_n = 0.1 s` (otter.py), limits `[n_min, n_max]` (otter.m).
    shaft: FirstOrderLag<T>,
}

impl<T: Real> Otter<T> {
    /// Builds the Otter with a payload of `payload_mass` kg at `payload_position` (m, from the
    /// CO in `{b}`) in the environment `env` (density, gravity, current). MSS's defaults are
    /// `m_p = 25` kg at `r_p = 0`; PythonVehicleSimulator's `r_p = [0.05, 0, −0.35]` m.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `m_p ∉ [0, 45]` kg (`"payload_mass"`);
    /// [`Error::NonFinite`] for a non-finite payload mass or position; errors of
    /// [`Environment::validate`]; [`Error::NotPositiveDefinite`] if the mass matrix cannot be
    /// inverted and [`Error::OutOfRange`] if the hydrostatics are degenerate (neither happens in
    /// the valid payload range).
    pub fn new(payload_mass: T, payload_position: Vector3<T>, env: Environment<T>) -> Result<Self> {
        env.validate()?;
        if !payload_mass.is_finite() {
            return Err(Error::NonFinite {
                name: "payload_mass",
            });
        }
        check_finite("payload_position", payload_position.iter())?;
        if payload_mass < T::zero() || payload_mass > cst(MAX_PAYLOAD) {
            return Err(Error::OutOfRange {
                name: "payload_mass",
                value: to_f64(payload_mass),
                expected: "in [0, 45] kg",
            });
        }
        let c = |x: f64| cst::<T>(x);
        let (rho, g) = (env.water_density, env.gravity);
        let (length, beam, m) = (c(2.0), c(1.08), c(55.0));
        let mp = payload_mass;
        let rp = payload_position;
        let rg_hull = Vector3::new(c(0.2), T::zero(), c(-0.2));
        let (r44, r55, r66) = (c(0.4) * beam, c(0.25) * length, c(0.25) * length);
        let (t_sway, t_yaw) = (T::one(), T::one());
        let u_max = c(6.0 * 0.5144);
        let (b_pont, y_pont, cw_pont, cb_pont) = (c(0.25), c(0.395), c(0.75), c(0.4));

        // Inertia, displacement and draft.
        let m_total = m + mp;
        let nabla = m_total / rho;
        let draft = nabla / (c(2.0) * cb_pont * b_pont * length);
        let i_hull = Matrix3::from_diagonal(&Vector3::new(r44 * r44, r55 * r55, r66 * r66)) * m;
        let r_g = (rg_hull * m + rp * mp) / m_total;
        let s_hull = skew(&(rg_hull - r_g));
        let s_pay = skew(&(rp - r_g));
        let inertia_cg = i_hull - s_hull * s_hull * m - s_pay * s_pay * mp;

        let mut m_cg = Matrix6::zeros();
        m_cg.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * m_total));
        m_cg.fixed_view_mut::<3, 3>(3, 3).copy_from(&inertia_cg);
        let h = h_matrix(&r_g);
        let m_rb = h.transpose() * m_cg * h;

        let x_udot = -added_mass_surge(m, length, &env)?;
        let m_a = Matrix6::from_diagonal(&Vector6::new(
            -x_udot,
            c(1.5) * m,
            m,
            c(0.2) * inertia_cg[(0, 0)],
            c(0.8) * inertia_cg[(1, 1)],
            c(1.7) * inertia_cg[(2, 2)],
        ));
        let inertia = Inertia::new(m_rb, m_a)?;
        let mm = inertia.m;

        // Hydrostatics of the two pontoons (Fossen 2021, §4.2).
        let aw_pont = cw_pont * length * b_pont;
        let i_t = c(2.0 / 12.0)
            * length
            * b_pont
            * b_pont
            * b_pont
            * (c(6.0) * cw_pont * cw_pont * cw_pont
                / ((T::one() + cw_pont) * (T::one() + c(2.0) * cw_pont)))
            + c(2.0) * aw_pont * y_pont * y_pont;
        let i_l = c(0.8 * 2.0 / 12.0) * b_pont * length * length * length;
        let kb = (c(2.5) * draft - c(0.5) * nabla / (length * b_pont)) / c(3.0);
        let kg = draft - r_g.z;
        let gm_t = kb + i_t / nabla - kg;
        let gm_l = kb + i_l / nabla - kg;
        let lcf = c(-0.2);
        let g_matrix = restoring_matrix(
            &env,
            nabla,
            c(2.0) * aw_pont,
            gm_t,
            gm_l,
            lcf,
            &Vector3::zeros(),
        )?;

        // Natural frequencies and linear damping (otter.m).
        let w3 = (g_matrix[(2, 2)] / mm[(2, 2)]).sqrt();
        let w4 = (g_matrix[(3, 3)] / mm[(3, 3)]).sqrt();
        // MSS takes the pitch stiffness about the CF, G₅₅ = ρ g ∇ GM_L (not G's CO entry).
        let w5 = (rho * g * nabla * gm_l / mm[(4, 4)]).sqrt();
        let damping = Vector6::new(
            -c(24.4) * g / u_max,
            -mm[(1, 1)] / t_sway,
            -c(2.0 * 0.3) * w3 * mm[(2, 2)],
            -c(2.0 * 0.2) * w4 * mm[(3, 3)],
            -c(2.0 * 0.4) * w5 * mm[(4, 4)],
            -mm[(5, 5)] / t_yaw,
        );

        // Propellers: bollard-pull fit, k₊ = 0.02216/2, k₋ = 0.01289/2 (otter.m).
        let (k_pos, k_neg) = (c(0.02216 / 2.0), c(0.01289 / 2.0));
        let curve = PropellerCurve::Quadratic {
            k_forward: k_pos,
            k_reverse: k_neg,
            q_forward: T::zero(),
            q_reverse: T::zero(),
        };
        let port = Thruster::main_propeller(Vector3::new(T::zero(), -y_pont, T::zero()))?;
        let stbd = Thruster::main_propeller(Vector3::new(T::zero(), y_pont, T::zero()))?;
        let propellers = [
            Propeller::new(T::zero(), curve, T::zero(), T::zero(), port)?,
            Propeller::new(T::zero(), curve, T::zero(), T::zero(), stbd)?,
        ];
        let n_max = (c(0.5 * 24.4) * g / k_pos).sqrt();
        let n_min = -(c(0.5 * 13.6) * g / k_neg).sqrt();
        let shaft = FirstOrderLag::new(c(0.1), n_min, n_max, None)?;
        Ok(Self {
            env: env.into(),
            length,
            beam,
            hull_mass: m,
            payload_mass: mp,
            payload_position: rp,
            r_g,
            inertia_cg,
            m_total,
            draft,
            pontoon_beam: b_pont,
            cd_cross_flow: hoerner(b_pont, draft)?,
            inertia,
            g_matrix,
            damping,
            propellers,
            shaft,
        })
    }

    /// The same craft with another propeller time constant `T_n` (s; PythonVehicleSimulator:
    /// 0.1 s).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] / [`Error::NonFinite`] for `T_n ≤ 0` or non-finite.
    pub fn with_propeller_time_constant(mut self, time_constant: T) -> Result<Self> {
        let (lo, hi) = self.shaft.limits();
        self.shaft = FirstOrderLag::new(time_constant, lo, hi, None)?;
        Ok(self)
    }

    /// The propeller shaft-speed time constant `T_n` (s).
    pub fn propeller_time_constant(&self) -> T {
        self.shaft.time_constant()
    }

    vessel_accessors!(inherent:
        environment,
        /// MSS: `[~,~,M] = otter()`.
        mass_matrix,
        /// Hull and payload.
        rigid_body_mass_matrix,
        added_mass_matrix,
    );

    /// The linear restoring matrix `G` about the CO (N/m, N/rad, N·m/rad).
    pub fn restoring_matrix(&self) -> &Matrix6<T> {
        &self.g_matrix
    }

    /// The linear damping derivatives `[X_u, Y_v, Z_w, K_p, M_q, N_r]` (negative; kg/s, kg·m²/s);
    /// the yaw term is multiplied by `1 + 10 |r_r|`.
    pub fn damping_derivatives(&self) -> &Vector6<T> {
        &self.damping
    }

    /// The total mass `m + m_p` (kg), the total CG `r_g` (m) and the inertia about it (kg·m²).
    pub fn mass_properties(&self) -> (T, &Vector3<T>, &Matrix3<T>) {
        (self.m_total, &self.r_g, &self.inertia_cg)
    }

    /// The payload mass (kg) and position (m).
    pub fn payload(&self) -> (T, &Vector3<T>) {
        (self.payload_mass, &self.payload_position)
    }

    /// The draft `T = ∇/(2 C_b B_pont L)` (m) with the payload.
    pub fn draft(&self) -> T {
        self.draft
    }

    /// The shaft-speed limits `(n_min, n_max)` (rad/s), MSS's last two outputs.
    pub fn propeller_limits(&self) -> (T, T) {
        self.shaft.limits()
    }

    /// The propeller-speed lag (time constant and limits).
    pub fn propeller_lag(&self) -> &FirstOrderLag<T> {
        &self.shaft
    }

    /// The 2×2 input matrix `B_prop` mapping `[n₁|n₁|, n₂|n₂|]` to `[X, N]` ahead (MSS's fourth
    /// output): `k₊ [1, 1; 0.395, −0.395]`.
    pub fn input_matrix(&self) -> nalgebra::Matrix2<T> {
        let (mut b, k) = (nalgebra::Matrix2::zeros(), self.forward_coefficient());
        for (j, p) in self.propellers.iter().enumerate() {
            let col = p.placement().column();
            b[(0, j)] = col[0] * k;
            b[(1, j)] = col[5] * k;
        }
        b
    }

    fn forward_coefficient(&self) -> T {
        match self.propellers[0].curve() {
            PropellerCurve::Quadratic { k_forward, .. } => *k_forward,
            _ => T::zero(),
        }
    }

    /// The speed `U = √(u² + v² + w²)` (m/s), MSS's second output, read from `ν` at index 6 (Euler)
    /// or 7 (quaternion).
    pub fn speed<const NX: usize>(&self, x: &SVector<T, NX>) -> T {
        x.fixed_rows::<3>(NX - 8).norm()
    }

    /// The propeller force `τ = [T₁ + T₂, 0, 0, 0, 0, 0.395 (T₁ − T₂)]` (N, N·m) for the actual
    /// shaft speeds `n` (rad/s), saturated to `[n_min, n_max]` as MSS does.
    pub fn propeller_force(&self, n: &Vector2<T>) -> Vector6<T> {
        let mut tau = Vector6::zeros();
        for (p, &ni) in self.propellers.iter().zip(n.iter()) {
            tau += p.force(self.shaft.output(ni), T::zero(), &self.env).0;
        }
        tau
    }

    /// The rates `ṅ = [(sat(n₁,cmd) − n₁)/T_n, (sat(n₂,cmd) − n₂)/T_n]` (rad/s²).
    pub fn propeller_rates(&self, n: &Vector2<T>, n_cmd: &Vector2<T>) -> Vector2<T> {
        Vector2::new(
            self.shaft.rate(n[0], n_cmd[0]),
            self.shaft.rate(n[1], n_cmd[1]),
        )
    }

    /// The force terms without the current's inertial force (see [`Vessel::forces`]), for the
    /// actual shaft speeds in `body.actuators`; `G η` at the Euler angles of the pose (only
    /// `z`, `φ`, `θ` enter it).
    #[inline(always)]
    fn terms(&self, body: &Body<'_, T>) -> Result<Forces<T>> {
        let nu = &body.nu;
        let r = &body.rotation;
        let n = Vector2::new(body.actuators[0], body.actuators[1]);
        let nu_r = body.nu_r();
        let omega = Vector3::new(nu[3], nu[4], nu[5]);
        let v_r = Vector3::new(nu_r[0], nu_r[1], nu_r[2]);

        // C_RB(ω) ν_r = Hᵀ [m ω × (v_r + ω × r_g); −(I_g ω) × ω], without forming matrices.
        let f = omega.cross(&(v_r + omega.cross(&self.r_g))) * self.m_total;
        let mom = -(self.inertia_cg * omega).cross(&omega);
        let mom_co = self.r_g.cross(&f) + mom;
        let c_rb = Vector6::new(f.x, f.y, f.z, mom_co.x, mom_co.y, mom_co.z);
        let c_a = coriolis::force(&self.inertia.m_a, &nu_r);

        // D(ν_r) ν_r with the yaw term (1 + 10 |r_r|), minus the cross-flow drag.
        let d = &self.damping;
        let ten = cst::<T>(10.0);
        let d_nu = -Vector6::new(
            d[0] * nu_r[0],
            d[1] * nu_r[1],
            d[2] * nu_r[2],
            d[3] * nu_r[3],
            d[4] * nu_r[4],
            d[5] * (T::one() + ten * nu_r[5].abs()) * nu_r[5],
        );
        let tau_cf = cross_flow_drag(
            self.length,
            self.pontoon_beam,
            self.draft,
            &nu_r,
            // Hoerner(B_pont, T), computed once in the constructor.
            CrossFlowDragModel::Constant(self.cd_cross_flow),
            &self.env,
        )?;

        // Payload weight in {b}; its heave, roll and pitch parts (G has no other rows).
        let k = Vector3::new(r[(2, 0)], r[(2, 1)], r[(2, 2)]);
        let f_p = k * (self.payload_mass * self.env.gravity);
        let m_p = self.payload_position.cross(&f_p);
        let g0 = Vector6::new(T::zero(), T::zero(), f_p.z, m_p.x, m_p.y, T::zero());

        Ok(Forces {
            coriolis: c_rb + c_a,
            damping: d_nu - tau_cf,
            restoring: self.g_matrix * body.eta_euler() - g0,
            actuator: self.propeller_force(&n),
            current_inertia: Vector6::zeros(),
        })
    }
}

/// The shaft-speed limits `[n_min, n_max]` (rad/s) at the default gravity 9.81 m/s²:
/// `−√(13.6 g / 2k₋)` and `√(24.4 g / 2k₊)` (otter.m). [`Otter::new`] computes them from the
/// environment's gravity ([`Otter::propeller_limits`]); the signature carries these defaults.
const N_MIN: f64 = -101.736_665_503_816_92;
const N_MAX: f64 = 103.930_864_273_980_05;

/// Name, inputs and actuator states of the Otter: the commanded and the actual shaft speeds of
/// the port (1) and starboard (2) propellers. A positive speed pushes ahead (`sign = +1`); the
/// limits are those at the default gravity (see [`Otter::propeller_limits`] for the instance's).
pub const SIGNATURE: VesselSignature = VesselSignature {
    name: "otter",
    inputs: &[
        InputSpec::limited("n1_cmd", "rad/s", Role::Shaft, N_MIN, N_MAX, 1).with_yaw(1),
        InputSpec::limited("n2_cmd", "rad/s", Role::Shaft, N_MIN, N_MAX, 1).with_yaw(-1),
    ],
    actuator_states: &[
        Quantity::new("n1", "rad/s", Role::Shaft),
        Quantity::new("n2", "rad/s", Role::Shaft),
    ],
};

/// The terms of the Otter (MSS `otter`, Fossen 2021 eq. 6.101), which writes
/// `M ν̇_r + C(ν_r) ν_r + D(ν_r) ν_r + G η = τ + τ_cf + E g₀`: in [`Forces`],
/// `coriolis = C_RB(ω) ν_r + C_A(ν_r) ν_r` (the linear-velocity-independent `C_RB`, `C_A` with
/// the Munk moment), `damping = D(ν_r) ν_r − τ_cf` (linear, the yaw term times `1 + 10 |r_r|`,
/// minus the pontoon cross-flow drag), `restoring = G η − E g₀` (the pontoons' linear
/// restoring at the Euler angles of the pose, minus the heave, roll and pitch parts of the
/// payload weight), `actuator` the two propellers at the actual shaft speeds (the actuator
/// states, saturated to `[n_min, n_max]`), and `current_inertia = M ν̇_c` (the model writes
/// `M ν̇_r`). The actuator rates are the first-order lags `(sat(nᵢ,cmd) − nᵢ)/T_n`.
impl<T: Real> Vessel<T> for Otter<T> {
    vessel_accessors!(SIGNATURE);

    /// Both shafts at this instance's `[n_min, n_max]` (rad/s), which depend on the gravity.
    fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
        (i < 2).then(|| {
            let (lo, hi) = self.shaft.limits();
            (crate::real::to_f64(lo), crate::real::to_f64(hi))
        })
    }

    fn actuator_rates(&self, body: &Body<'_, T>, u: &[T], rates: &mut [T]) -> Result<()> {
        rates[0] = self.shaft.rate(body.actuators[0], u[0]);
        rates[1] = self.shaft.rate(body.actuators[1], u[1]);
        Ok(())
    }

    relative_velocity_terms!(|self, body, _u| self.terms(body)?);
}

vessel_forms!(Otter, SIGNATURE, inputs = 2, euler = 14, quaternion = 15);

vessel_cast!(
    /// The Otter on another scalar with its payload (mass in kg, position in m) and propeller time constant (s).
    Otter,
    |self| {
        let (mp, rp) = self.payload();
        Otter::new(
            crate::model::recast(mp),
            rp.map(crate::model::recast),
            crate::model::Cast::cast(self.environment())?,
        )?
        .with_propeller_time_constant(crate::model::recast(self.propeller_time_constant()))
    }
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrators::FixedStep;
    use crate::model::Model;
    use crate::model::testing::{VesselCase, check_vessel_case};
    use crate::simulation::simulate;
    use approx::assert_relative_eq;

    fn usv(mp: f64) -> Otter<f64> {
        Otter::new(mp, Vector3::new(0.05, 0.0, -0.35), Environment::default()).unwrap()
    }

    /// `ν̇` at the Euler pose `eta` and velocity `nu` with the shafts stopped (MSS `otter` with
    /// `n = 0`).
    fn nu_dot(m: &Otter<f64>, eta: &Vector6<f64>, nu: &Vector6<f64>) -> Vector6<f64> {
        let mut x = SVector::<f64, 14>::zeros();
        x.fixed_rows_mut::<6>(0).copy_from(eta);
        x.fixed_rows_mut::<6>(6).copy_from(nu);
        let f = Model::<f64, 14, 2>::derivative(m, 0.0, &x, &Vector2::zeros()).unwrap();
        f.fixed_rows::<6>(6).into_owned()
    }

    #[test]
    fn shared_vessel_checks_with_a_current() {
        let mut m =
            Otter::new(30.0, Vector3::new(0.1, -0.05, -0.3), Environment::default()).unwrap();
        let u = Vector2::new(60.0, -20.0);
        let case = VesselCase::new(1.5, general_state(), u, [(-110.0, 110.0); 2])
            .actuators(vec![(-100.0, 105.0); 2])
            .on_the_surface()
            .names(&STATE_NAMES_EULER, &STATE_NAMES_QUATERNION, &INPUT_NAMES)
            .epsilon(1e-10);
        check_vessel_case::<_, 14, 15, 2>(&mut m, &case);
        let sig = m.euler().signature();
        assert_eq!(sig.n_x(), 14);
        assert_eq!(sig.state_index(crate::model::Role::Shaft), Some(12));
        assert_eq!(m.quaternion().signature().state_named("n2"), Some(14));
        // The signature's limits are the model's at the default gravity.
        let (n_min, n_max) = usv(25.0).propeller_limits();
        assert_relative_eq!(sig.inputs[0].min, n_min, max_relative = 1e-14);
        assert_relative_eq!(sig.inputs[1].max, n_max, max_relative = 1e-14);
        // A positive command (sign +1) speeds the craft up at forward speed, through the lag.
        let mut x0 = SVector::<f64, 14>::zeros();
        x0[6] = 1.5;
        let run = |n: f64| {
            let inputs = [Vector2::new(n, n); 50];
            let mut out = [SVector::<f64, 14>::zeros(); 51];
            simulate(&m, FixedStep::Rk4, 0.0, 0.02, &x0, &inputs, &mut out).unwrap();
            out[50][6]
        };
        assert_eq!(sig.inputs[0].sign, 1);
        assert!(run(80.0) > run(0.0) + 0.05);
        assert!(run(-80.0) < run(0.0) - 0.05);
    }

    fn general_state() -> SVector<f64, 14> {
        SVector::<f64, 14>::from_column_slice(&[
            1.0, -2.0, 0.05, 0.04, -0.03, 0.7, 1.4, 0.1, -0.05, 0.02, -0.03, 0.05, 70.0, 90.0,
        ])
    }

    #[test]
    fn bad_parameters_are_typed_errors() {
        let env = Environment::default();
        assert!(matches!(
            Otter::new(-1.0, Vector3::zeros(), env),
            Err(Error::OutOfRange {
                name: "payload_mass",
                ..
            })
        ));
        assert!(matches!(
            Otter::new(46.0, Vector3::zeros(), env),
            Err(Error::OutOfRange { .. })
        ));
        assert!(matches!(
            Otter::new(f64::NAN, Vector3::zeros(), env),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            Otter::new(10.0, Vector3::new(0.0, f64::INFINITY, 0.0), env),
            Err(Error::NonFinite {
                name: "payload_position"
            })
        ));
        let bad_env = Environment {
            water_density: -1.0,
            ..env
        };
        assert!(Otter::new(10.0, Vector3::zeros(), bad_env).is_err());
        assert!(usv(25.0).with_propeller_time_constant(0.0).is_err());
        let m = usv(25.0);
        let mut x = general_state();
        x[13] = f64::NAN;
        assert!(Model::<f64, 14, 2>::derivative(&m, 0.0, &x, &Vector2::zeros()).is_err());
        let x = general_state();
        let u = Vector2::new(f64::INFINITY, 0.0);
        assert!(Model::<f64, 14, 2>::derivative(&m, 0.0, &x, &u).is_err());
    }

    #[test]
    fn mass_properties_and_limits() {
        let m = Otter::new(25.0, Vector3::zeros(), Environment::default()).unwrap();
        let mm = m.mass_matrix();
        assert_relative_eq!(*mm, mm.transpose(), epsilon = 1e-12);
        assert!(mm.cholesky().is_some());
        assert_relative_eq!(m.rigid_body_mass_matrix()[(0, 0)], 80.0);
        // Draft 13.4 cm empty (MSS comment), 19.5 cm with 25 kg.
        let empty = Otter::new(0.0, Vector3::zeros(), Environment::default()).unwrap();
        assert_relative_eq!(empty.draft(), 0.134, epsilon = 5e-4);
        assert_relative_eq!(m.draft(), 0.195, epsilon = 5e-4);
        let (n_min, n_max) = m.propeller_limits();
        assert_relative_eq!(
            n_max,
            (0.5 * 24.4 * 9.81 / 0.01108f64).sqrt(),
            epsilon = 1e-9
        );
        assert_relative_eq!(
            n_min,
            -(0.5 * 13.6 * 9.81 / 0.006445f64).sqrt(),
            epsilon = 1e-9
        );
        let b = m.input_matrix();
        assert_relative_eq!(b[(0, 0)], 0.01108);
        assert_relative_eq!(b[(1, 0)], 0.01108 * 0.395, epsilon = 1e-15);
        assert_relative_eq!(b[(1, 1)], -0.01108 * 0.395, epsilon = 1e-15);
    }

    #[test]
    fn propeller_thrust_is_asymmetric_and_saturated() {
        let m = usv(0.0);
        let (n_min, n_max) = m.propeller_limits();
        let t = m.propeller_force(&Vector2::new(50.0, 50.0));
        assert_relative_eq!(t[0], 2.0 * 0.01108 * 2500.0, epsilon = 1e-9);
        let t = m.propeller_force(&Vector2::new(-50.0, -50.0));
        assert_relative_eq!(t[0], -2.0 * 0.006445 * 2500.0, epsilon = 1e-9);
        // Port ahead, starboard stopped: yaw to starboard (N > 0).
        let t = m.propeller_force(&Vector2::new(50.0, 0.0));
        assert_relative_eq!(t[5], 0.395 * 0.01108 * 2500.0, epsilon = 1e-9);
        // Bollard pull at the limits: 24.4 kgf ahead, 13.6 kgf astern (two propellers).
        let t = m.propeller_force(&Vector2::new(1e4, 1e4));
        assert_relative_eq!(t[0], 24.4 * 9.81, epsilon = 1e-9);
        let t = m.propeller_force(&Vector2::new(-1e4, -1e4));
        assert_relative_eq!(t[0], -13.6 * 9.81, epsilon = 1e-9);
        // Lag: commands are saturated, the rate is (sat(n_cmd) − n)/T_n.
        let r = m.propeller_rates(&Vector2::new(0.0, 10.0), &Vector2::new(500.0, -500.0));
        assert_relative_eq!(r[0], n_max / 0.1, epsilon = 1e-9);
        assert_relative_eq!(r[1], (n_min - 10.0) / 0.1, epsilon = 1e-9);
    }

    #[test]
    fn shaft_speeds_stay_within_limits_in_simulation() {
        let m = usv(25.0);
        let (n_min, n_max) = m.propeller_limits();
        let x0 = SVector::<f64, 14>::zeros();
        let inputs = [Vector2::new(1e3, -1e3); 300];
        let mut out = [SVector::<f64, 14>::zeros(); 301];
        simulate(&m, FixedStep::Rk4, 0.0, 0.02, &x0, &inputs, &mut out).unwrap();
        for x in out.iter() {
            assert!(x[12] <= n_max + 1e-9 && x[13] >= n_min - 1e-9);
        }
        assert_relative_eq!(out[300][12], n_max, max_relative = 1e-6);
        assert_relative_eq!(out[300][13], n_min, max_relative = 1e-6);
    }

    #[test]
    fn hydrodynamic_forces_are_passive() {
        // Actuators off, no current, no payload: νᵀ(M ν̇ + G η) = νᵀ(−C ν − D ν + τ_cf) ≤ 0.
        let m = usv(0.0);
        let states = [
            [
                0.0, 0.0, 0.02, 0.05, -0.04, 0.3, 1.5, 0.3, -0.2, 0.3, 0.2, -0.4,
            ],
            [
                0.0, 0.0, -0.01, -0.1, 0.02, 2.0, -0.8, -0.5, 0.1, -0.2, 0.05, 0.6,
            ],
            [3.0, 1.0, 0.0, 0.0, 0.0, -1.0, 0.1, 0.9, 0.0, 0.0, 0.0, 0.05],
        ];
        for s in states {
            let eta = Vector6::from_column_slice(&s[..6]);
            let nu = Vector6::from_column_slice(&s[6..]);
            let a = nu_dot(&m, &eta, &nu);
            let power = nu.dot(&(m.mass_matrix() * a + m.restoring_matrix() * eta));
            assert!(power < 0.0, "hydrodynamic power {power} must be negative");
        }
    }

    #[test]
    fn unforced_motion_decays_to_the_trimmed_equilibrium() {
        let m = usv(25.0);
        let mut x0 = SVector::<f64, 14>::zeros();
        x0[6] = 1.0;
        x0[7] = 0.3;
        x0[11] = 0.2;
        let inputs = [Vector2::zeros(); 3000];
        let mut out = [SVector::<f64, 14>::zeros(); 3001];
        simulate(&m, FixedStep::Rk4, 0.0, 0.02, &x0, &inputs, &mut out).unwrap();
        let xf = out[3000];
        assert!(xf.fixed_rows::<6>(6).norm() < 1e-3);
        // At rest: G η = E g₀ (heave, roll and pitch balance the payload weight).
        let eta: Vector6<f64> = xf.fixed_rows::<6>(0).into_owned();
        let a = nu_dot(&m, &eta, &Vector6::zeros());
        assert!(a.norm() < 1e-3);
        assert!(eta[2] > 0.02, "the payload sinks the craft: z = {}", eta[2]);
    }

    #[test]
    fn runs_in_f32() {
        let m = Otter::<f32>::new(25.0, Vector3::zeros(), Environment::default()).unwrap();
        let mut x = SVector::<f32, 14>::zeros();
        x[6] = 1.5;
        x[12] = 80.0;
        x[13] = 60.0;
        let f = Model::<f32, 14, 2>::derivative(&m, 0.0, &x, &Vector2::new(80.0, 60.0)).unwrap();
        let m64 = Otter::new(25.0, Vector3::zeros(), Environment::default()).unwrap();
        let x64 = x.map(|v| v as f64);
        let f64_ =
            Model::<f64, 14, 2>::derivative(&m64, 0.0, &x64, &Vector2::new(80.0, 60.0)).unwrap();
        for i in 0..14 {
            assert!((f[i] as f64 - f64_[i]).abs() <= 1e-3 * (1.0 + f64_[i].abs()));
        }
    }

    #[test]
    fn input_limits_follow_the_gravity() {
        use crate::model::erase;
        let earth =
            Otter::new(25.0, Vector3::new(0.05, 0.0, -0.35), Environment::default()).unwrap();
        let (lo, hi) = earth.propeller_limits();
        assert_eq!(Model::<f64, 14, 2>::input_limits(&earth, 1), Some((lo, hi)));
        let env = Environment {
            gravity: 3.7,
            ..Default::default()
        };
        let mars = Otter::new(25.0, Vector3::new(0.05, 0.0, -0.35), env).unwrap();
        let (lo_m, hi_m) = Model::<f64, 15, 2>::input_limits(&mars, 0).unwrap();
        // n_max = √(24.4 g / 2k₊) scales with √g.
        assert_relative_eq!(hi_m / hi, (3.7f64 / 9.81).sqrt(), max_relative = 1e-3);
        assert!(lo_m > lo);
        assert_eq!(erase::<_, 14, 2>(mars).input_limits(1), Some((lo_m, hi_m)));
        assert_eq!(Model::<f64, 14, 2>::input_limits(&earth, 2), None);
    }
}

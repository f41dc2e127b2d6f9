//! Linear low-speed (dynamic positioning) model of a 76.2 m, 6000 t offshore supply vessel in
//! surge, sway and yaw (Fossen, Sagatun & Sørensen, "Identification of dynamically positioned
//! ships", *Control Engineering Practice* 4(3):369–376, 1996, doi:10.1016/0967-0661(96)00014-7;
//! MSS `CRAFT/SHIP/models/supply.m`, MSS commit 736a3d1).
//!
//! ```text
//! η̇ = R(ψ) ν,                    η = [x, y, ψ]   (m, m, rad), NED
//! M ν̇_r + D ν_r = τ,             ν = [u, v, r]   (m/s, m/s, rad/s), body
//! ν̇ = ν̇_c + M⁻¹ (τ − D ν_r),     ν_r = ν − ν_c,  τ = [X, Y, N]   (N, N, N·m)
//! ```
//!
//! **Coordinates.** The 1996 paper writes the model in *vessel-parallel* coordinates
//! (`η_p = Pᵀ(ψ) η`, for which the kinematics are linear, `η̇_p ≈ ν`); MSS's `supply.m` (since its
//! 2019 revision) and this model use *body* velocities `ν` with the exact 3-DOF kinematics
//! `η̇ = R(ψ) ν`, `R(ψ)` the rotation about the z axis. There is no Coriolis term: the model is a
//! low-speed model, valid for station keeping and `U = √(u² + v²) < 3 m/s` (MSS).
//!
//! **Bis scaling.** The source gives `M″` and `D″` in the bis system (mass unit `m`, length unit
//! `L`, time unit `√(L/g)`); they are made dimensional once in [`Supply::new`] by
//!
//! ```text
//! M = m T⁻¹ M″ T⁻¹,    D = m √(g/L) T⁻¹ D″ T⁻¹,    T = diag(1, 1, 1/L)
//! ```
//!
//! with the source's `L = 76.2 m`, `m = 6000 t` and `g = 9.81 m/s²`. The gravity here is part of
//! the identified data (the scaling the coefficients were estimated in), not the environment's
//! gravity, which this model does not use. `D″` is not symmetric (`D″₂₃ ≠ D″₃₂`): the identified
//! damping contains linearised lift and Coriolis-like sway–yaw coupling.
//!
//! **Current.** The ocean current comes from the [`Environment`] (`speed`, `direction`; the
//! vertical part is ignored in 3 DOF): `v_cᵇ = R(ψ)ᵀ v_cⁿ`, `ν_c = [v_cᵇ; 0]` and, for a current that
//! is constant in `{n}`, `ν̇_c = [r v_c,y, −r v_c,x, 0]`. MSS's `SIMsupply.m` passes `ν_r` in place
//! of `ν` and drops `ν̇_c`; the two agree when `r = 0`.
//!
//! Every constant (`M`, `D`, `M⁻¹`, `M⁻¹D`) is computed once in [`Supply::new`]; the derivative is
//! one `sin`/`cos` pair and two 3×3 matrix–vector products, and allocates nothing (this is the
//! model of the batch benchmark).

use nalgebra::{Matrix2, Matrix3, SMatrix, SVector, Vector3};

use crate::Environment;
use crate::error::{Error, Result};
use crate::model::Model;
use crate::model::planar::{self, SURGE_SWAY_YAW, position_rate_sc};
use crate::model::{InputSpec, Quantity, Role, Signature};
use crate::real::{Real, cst};

/// Names of the six states `[x, y, ψ, u, v, r]` (m, m, rad, m/s, m/s, rad/s), in order.
pub const STATE_NAMES: [&str; 6] = ["x", "y", "psi", "u", "v", "r"];
/// Names of the three inputs `τ = [X, Y, N]` (N, N, N·m), in order.
pub const INPUT_NAMES: [&str; 3] = ["X", "Y", "N"];

/// Names, units and roles of the 3-DOF supply vessel: `x = [x, y, ψ, u, v, r]`, `u = [X, Y, N]` (N, N·m).
pub const SIGNATURE: Signature = Signature::plain(
    "supply",
    &SURGE_SWAY_YAW,
    &[
        InputSpec::free("X", "N", Role::Force(0)),
        InputSpec::free("Y", "N", Role::Force(1)),
        InputSpec::free("N", "N m", Role::Force(5)),
    ],
    3,
);

/// Length between perpendiculars `L = 76.2 m` (supply.m).
pub const LENGTH: f64 = 76.2;
/// Mass `m = 6000 t` (supply.m).
pub const MASS: f64 = 6000e3;
/// The gravity of the bis scaling, `g = 9.81 m/s²` (supply.m).
pub const BIS_GRAVITY: f64 = 9.81;
/// Non-dimensional (bis) mass matrix `M″` (Fossen, Sagatun & Sørensen 1996; supply.m), row-major.
pub const M_BIS: [[f64; 3]; 3] = [
    [1.1274, 0.0, 0.0],
    [0.0, 1.8902, -0.0744],
    [0.0, -0.0744, 0.1278],
];
/// Non-dimensional (bis) damping matrix `D″` (Fossen, Sagatun & Sørensen 1996; supply.m),
/// row-major.
pub const D_BIS: [[f64; 3]; 3] = [
    [0.0358, 0.0, 0.0],
    [0.0, 0.1183, -0.0124],
    [0.0, -0.0041, 0.0308],
];

/// The linear DP model of a supply vessel (MSS `supply`), `Model<T, 6, 3>`.
///
/// State `x = [x, y, ψ, u, v, r]` (m, m, rad, m/s, m/s, rad/s); input `τ = [X, Y, N]` (N, N, N·m).
/// See the [module documentation](self) for the equations, the coordinates and the bis scaling.
///
/// # Example
/// ```
/// use marine_core::models::supply::Supply;
/// use marine_core::model::Model;
/// use marine_core::Environment;
/// use nalgebra::{SVector, Vector3};
///
/// let ship = Supply::new(Environment::default()).unwrap();
/// let x = SVector::<f64, 6>::from_column_slice(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
/// let xdot = ship.derivative(0.0, &x, &Vector3::zeros()).unwrap();
/// // Unforced surge decays: u̇ = −(D₁₁/M₁₁) u.
/// let d = ship.damping_matrix();
/// let m = ship.mass_matrix();
/// approx::assert_relative_eq!(xdot[3], -d[(0, 0)] / m[(0, 0)], epsilon = 1e-15);
/// approx::assert_relative_eq!(xdot[0], 1.0); // ẋ = u at ψ = 0
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Supply<T: Real = f64> {
    env: Environment<T>,
    /// Length `L` (m) and mass `m` (kg) of the bis scaling (supply.m).
    length: T,
    mass: T,
    /// Dimensional `M` (kg, kg·m, kg·m²) and `D` (kg/s, kg·m/s, kg·m²/s).
    m: Matrix3<T>,
    d: Matrix3<T>,
    /// `M⁻¹` and `M⁻¹D`, precomputed.
    m_inv: Matrix3<T>,
    m_inv_d: Matrix3<T>,
    /// The hot path uses the block structure of the source's `M″` and `D″` (surge decoupled from
    /// sway–yaw): `(M⁻¹)₁₁`, `(M⁻¹D)₁₁` and the 2×2 sway–yaw blocks of `M⁻¹` and `M⁻¹D`.
    surge_b: T,
    surge_a: T,
    sway_yaw_b: Matrix2<T>,
    sway_yaw_a: Matrix2<T>,
    /// Current velocity in `{n}` (north, east), m/s, and whether it is nonzero.
    vc_n: T,
    vc_e: T,
    has_current: bool,
}

impl<T: Real> Supply<T> {
    /// Builds the model, converting the bis matrices once (see the module documentation). Only the
    /// current of `env` is used.
    ///
    /// # Errors
    /// As [`Environment::validate`]; [`Error::NotPositiveDefinite`] if `M` cannot be inverted (not
    /// for the source's data).
    pub fn new(env: Environment<T>) -> Result<Self> {
        env.validate()?;
        let c = |x: f64| cst::<T>(x);
        let length = c(LENGTH);
        let mass = c(MASS);
        let g = c(BIS_GRAVITY);
        let tinv = Vector3::new(T::one(), T::one(), length);
        let scale =
            |a: &[[f64; 3]; 3], k: T| Matrix3::from_fn(|i, j| k * tinv[i] * c(a[i][j]) * tinv[j]);
        let m = scale(&M_BIS, mass);
        let d = scale(&D_BIS, mass * (g / length).sqrt());
        let m_inv = m
            .try_inverse()
            .ok_or(Error::NotPositiveDefinite { name: "M" })?;
        let m_inv_d = m_inv * d;
        let v = env.current.velocity_ned();
        let block = |a: &Matrix3<T>| Matrix2::new(a[(1, 1)], a[(1, 2)], a[(2, 1)], a[(2, 2)]);
        Ok(Self {
            surge_b: m_inv[(0, 0)],
            surge_a: m_inv_d[(0, 0)],
            sway_yaw_b: block(&m_inv),
            sway_yaw_a: block(&m_inv_d),
            has_current: v.x != T::zero() || v.y != T::zero(),
            vc_n: v.x,
            vc_e: v.y,
            env,
            length,
            mass,
            m,
            d,
            m_inv,
            m_inv_d,
        })
    }

    /// The environment the model was built with.
    pub fn environment(&self) -> &Environment<T> {
        &self.env
    }

    /// Length `L = 76.2 m` of the bis scaling.
    pub fn length(&self) -> T {
        self.length
    }

    /// Mass `m = 6·10⁶ kg` of the bis scaling.
    pub fn mass(&self) -> T {
        self.mass
    }

    /// The 3×3 mass matrix `M = m T⁻¹ M″ T⁻¹` (kg, kg·m, kg·m²); MSS `[~,~,M] = supply()`.
    pub fn mass_matrix(&self) -> &Matrix3<T> {
        &self.m
    }

    /// The 3×3 linear damping matrix `D = m √(g/L) T⁻¹ D″ T⁻¹` (kg/s, kg·m/s, kg·m²/s); MSS
    /// `[~,~,~,D] = supply()`.
    pub fn damping_matrix(&self) -> &Matrix3<T> {
        &self.d
    }

    /// `M⁻¹` (precomputed).
    pub fn mass_matrix_inverse(&self) -> &Matrix3<T> {
        &self.m_inv
    }

    /// The linear system `ẋ = A(ψ) x + B τ` of MSS `supply.m` for the current-free model:
    /// `A = [0 R(ψ); 0 −M⁻¹D]`, `B = [0; M⁻¹]`.
    pub fn linear_system(&self, psi: T) -> (SMatrix<T, 6, 6>, SMatrix<T, 6, 3>) {
        let (s, c) = psi.sin_cos();
        let mut a = SMatrix::<T, 6, 6>::zeros();
        a[(0, 3)] = c;
        a[(0, 4)] = -s;
        a[(1, 3)] = s;
        a[(1, 4)] = c;
        a[(2, 5)] = T::one();
        a.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-self.m_inv_d));
        let mut b = SMatrix::<T, 6, 3>::zeros();
        b.fixed_view_mut::<3, 3>(3, 0).copy_from(&self.m_inv);
        (a, b)
    }

    /// The body acceleration `ν̇ = ν̇_c + M⁻¹ τ − M⁻¹ D ν_r` (m/s², rad/s²) at heading `ψ` (rad) for
    /// `ν = [u, v, r]` and `τ = [X, Y, N]`; `ν_r` and `ν̇_c` as in the module documentation.
    #[inline]
    pub fn acceleration(&self, psi: T, nu: &Vector3<T>, tau: &Vector3<T>) -> Vector3<T> {
        let (s, c) = psi.sin_cos();
        self.acceleration_sc(s, c, nu, tau)
    }

    #[inline(always)]
    fn acceleration_sc(&self, s: T, c: T, nu: &Vector3<T>, tau: &Vector3<T>) -> Vector3<T> {
        // Surge is decoupled from sway–yaw in M″ and D″ (see the module constants).
        let (b, a) = (&self.sway_yaw_b, &self.sway_yaw_a);
        if self.has_current {
            // v_cᵇ = R(ψ)ᵀ v_cⁿ
            let ucx = c * self.vc_n + s * self.vc_e;
            let ucy = -s * self.vc_n + c * self.vc_e;
            let (ur, vr) = (nu.x - ucx, nu.y - ucy);
            Vector3::new(
                self.surge_b * tau.x - self.surge_a * ur + nu.z * ucy,
                b[(0, 0)] * tau.y + b[(0, 1)] * tau.z
                    - a[(0, 0)] * vr
                    - a[(0, 1)] * nu.z
                    - nu.z * ucx,
                b[(1, 0)] * tau.y + b[(1, 1)] * tau.z - a[(1, 0)] * vr - a[(1, 1)] * nu.z,
            )
        } else {
            Vector3::new(
                self.surge_b * tau.x - self.surge_a * nu.x,
                b[(0, 0)] * tau.y + b[(0, 1)] * tau.z - a[(0, 0)] * nu.y - a[(0, 1)] * nu.z,
                b[(1, 0)] * tau.y + b[(1, 1)] * tau.z - a[(1, 0)] * nu.y - a[(1, 1)] * nu.z,
            )
        }
    }

    /// The speed `U = √(u² + v²)` (m/s), MSS's second output.
    pub fn speed(&self, x: &SVector<T, 6>) -> T {
        planar::speed(x[3], x[4])
    }
}

impl<T: Real> Model<T, 6, 3> for Supply<T> {
    /// `ẋ = [R(ψ) ν; ν̇]` for `x = [x, y, ψ, u, v, r]`, `u = τ = [X, Y, N]`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if the derivative is not finite (a non-finite state or input).
    #[inline]
    fn derivative(&self, _t: T, x: &SVector<T, 6>, u: &SVector<T, 3>) -> Result<SVector<T, 6>> {
        let (s, c) = x[2].sin_cos();
        self.derivative_sc(s, c, x, u)
    }

    #[inline]
    fn position_rate(&self, _t: T, x: &SVector<T, 6>, _u: &SVector<T, 3>) -> Result<SVector<T, 6>> {
        let (s, c) = x[2].sin_cos();
        Ok(position_rate_sc(s, c, x))
    }

    /// The step with `sin ψ`, `cos ψ` evaluated once (`ψ` is the same in both evaluations).
    #[inline]
    fn semi_implicit_euler_step(
        &self,
        _t: T,
        x: &SVector<T, 6>,
        u: &SVector<T, 3>,
        w: Option<&nalgebra::Vector6<T>>,
        h: T,
    ) -> Option<Result<SVector<T, 6>>> {
        let tau = match w {
            None => *u,
            Some(w) => match planar::horizontal_force(w) {
                Ok(f) => u + f,
                Err(e) => return Some(Err(e)),
            },
        };
        let (s, c) = x[2].sin_cos();
        Some(
            self.derivative_sc(s, c, x, &tau)
                .map(|k| semi_implicit_euler_sc(s, c, x, &k, h)),
        )
    }

    /// `ẋ` under the external force `w`: its surge, sway and yaw components add to `τ`
    /// ([`horizontal_force`](crate::model::horizontal_force)).
    ///
    /// # Errors
    /// As [`Model::derivative`]; [`Error::Unsupported`] for a non-zero `Z`, `K` or `M`.
    #[inline]
    fn derivative_forced(
        &self,
        _t: T,
        x: &SVector<T, 6>,
        u: &SVector<T, 3>,
        w: &nalgebra::Vector6<T>,
    ) -> Result<SVector<T, 6>> {
        let tau = u + planar::horizontal_force(w)?;
        let (s, c) = x[2].sin_cos();
        self.derivative_sc(s, c, x, &tau)
    }

    fn position_len(&self) -> usize {
        3
    }

    fn signature(&self) -> Signature {
        SIGNATURE
    }
}

impl<T: Real> Supply<T> {
    /// `ẋ` of [`Model::derivative`] with `(sin ψ, cos ψ)` given.
    #[inline(always)]
    fn derivative_sc(
        &self,
        s: T,
        c: T,
        x: &SVector<T, 6>,
        u: &SVector<T, 3>,
    ) -> Result<SVector<T, 6>> {
        let nu = Vector3::new(x[3], x[4], x[5]);
        let a = self.acceleration_sc(s, c, &nu, u);
        planar::rates_3dof_sc(s, c, &nu, &a)
    }
}

/// Semi-implicit Euler from `x` with the derivative `k` at `x`: the velocity (and shaft) rows
/// first, then `[x, y, ψ]` with `R(ψ)` of the unchanged heading and the new velocities; the
/// operations of the generic step in its order.
#[inline(always)]
fn semi_implicit_euler_sc<T: Real, const N: usize>(
    s: T,
    c: T,
    x: &SVector<T, N>,
    k: &SVector<T, N>,
    h: T,
) -> SVector<T, N> {
    let mut x1 = *x;
    x1.rows_mut(3, N - 3).axpy(h, &k.rows(3, N - 3), T::one());
    let d = position_rate_sc(s, c, &x1);
    x1.rows_mut(0, 3).axpy(h, &d.rows(0, 3), T::one());
    x1
}

/// Names of the twelve states of [`SupplyPropelled`]: `[x, y, ψ, u, v, r]` and the six shaft
/// speeds (rad/s).
pub const PROPELLED_STATE_NAMES: [&str; 12] = [
    "x", "y", "psi", "u", "v", "r", "n1", "n2", "n3", "n4", "n5", "n6",
];
/// Names of the six inputs of [`SupplyPropelled`]: the commanded shaft speeds (rad/s).
pub const PROPELLED_INPUT_NAMES: [&str; 6] =
    ["n1_cmd", "n2_cmd", "n3_cmd", "n4_cmd", "n5_cmd", "n6_cmd"];

/// Names, units and roles of the six-propeller supply vessel: `x = [x, y, ψ, u, v, r, n₁…n₆]`,
/// `u = [n₁,c … n₆,c]` (rad/s; limits [`PROPELLER_N_MAX_RPM`]).
pub const PROPELLED_SIGNATURE: Signature = Signature::plain(
    "supply_propelled",
    &PROPELLED_STATES,
    &[
        planar::shaft_command("n1_cmd", Role::Other, 250.0, 0),
        planar::shaft_command("n2_cmd", Role::Other, 250.0, 0),
        planar::shaft_command("n3_cmd", Role::Other, 250.0, 0),
        planar::shaft_command("n4_cmd", Role::Other, 250.0, 0),
        planar::shaft_command("n5_cmd", Role::Shaft, 160.0, 1),
        planar::shaft_command("n6_cmd", Role::Shaft, 160.0, 1),
    ],
    3,
);
const PROPELLED_STATES: [Quantity; 12] = planar::states(
    &SURGE_SWAY_YAW,
    &[
        Quantity::new("n1", "rad/s", Role::Other),
        Quantity::new("n2", "rad/s", Role::Other),
        Quantity::new("n3", "rad/s", Role::Other),
        Quantity::new("n4", "rad/s", Role::Other),
        Quantity::new("n5", "rad/s", Role::Shaft),
        Quantity::new("n6", "rad/s", Role::Shaft),
    ],
);

/// Thrust coefficients `K_i` of the six propellers in N/rpm², `T_i = K_i n_i|n_i|` with `n_i`
/// in rpm: two bow and two stern tunnel thrusters (`3.2`, 200 kN at 250 rpm) and two main
/// propellers (`31.2`, 799 kN at 160 rpm) (PythonVehicleSimulator `supply.py`; Fossen 2021,
/// §11.2). Converted to N/(rad/s)² in [`SupplyPropelled::new`].
pub const PROPELLER_K_RPM: [f64; 6] = [3.2, 3.2, 3.2, 3.2, 31.2, 31.2];
/// The shaft-speed limits (rpm): 250 for the tunnel thrusters, 160 for the main propellers
/// (PythonVehicleSimulator `supply.py`).
pub const PROPELLER_N_MAX_RPM: [f64; 6] = [250.0, 250.0, 250.0, 250.0, 160.0, 160.0];
/// The thruster configuration `[X; Y; N]` per unit thrust: tunnel thrusters push in sway at
/// `x = 30, 22, −22, −30` m, the main propellers in surge at `y = ∓8` m
/// (PythonVehicleSimulator `supply.py`), row-major.
pub const PROPELLER_CONFIGURATION: [[f64; 6]; 3] = [
    [0.0, 0.0, 0.0, 0.0, 1.0, 1.0],
    [1.0, 1.0, 1.0, 1.0, 0.0, 0.0],
    [30.0, 22.0, -22.0, -30.0, -8.0, 8.0],
];
/// The shaft-speed time constant `T_n = 1 s` (PythonVehicleSimulator `supply.py`).
pub const PROPELLER_TIME_CONSTANT: f64 = 1.0;

/// The supply vessel of [`Supply`] driven by its six propellers, as PythonVehicleSimulator's
/// `supply.py`: state `x = [x, y, ψ, u, v, r, n₁ … n₆]` (m, rad, m/s, rad/s; shaft speeds in
/// rad/s), input the commanded shaft speeds `n_c` (rad/s).
///
/// ```text
/// τ = B K (n ∘ |n|),    B = PROPELLER_CONFIGURATION,  K = diag(K_i)  (N/(rad/s)²)
/// ν̇ = ν̇_c + M⁻¹ (τ − D ν_r)                         (as Supply)
/// ṅ = (sat(n_c) − n) / T_n,   |sat(n_c)_i| ≤ n_max,i
/// ```
///
/// The coefficients are those of `supply.py` (N/rpm², rpm), converted once to rad/s. Differences
/// from PythonVehicleSimulator (deliberate): the command is saturated before the lag (PVS clips
/// the shaft state in place after each step, which is the same for a state that starts inside
/// the limits), and `ν̇_c` of a current is kept (PVS drops it; equal without current).
#[derive(Debug, Clone, PartialEq)]
pub struct SupplyPropelled<T: Real = f64> {
    vessel: Supply<T>,
    /// `B K` (N/(rad/s)², N·m/(rad/s)²), 3×6.
    b_k: SMatrix<T, 3, 6>,
    /// Shaft-speed limits (rad/s) and `1/T_n` (1/s).
    n_max: SVector<T, 6>,
    inv_time_constant: T,
}

impl<T: Real> SupplyPropelled<T> {
    /// Builds the vessel ([`Supply::new`]) and its propellers.
    ///
    /// # Errors
    /// As [`Supply::new`].
    pub fn new(env: Environment<T>) -> Result<Self> {
        let vessel = Supply::new(env)?;
        let c = |x: f64| cst::<T>(x);
        let rpm = c(2.0) * T::pi() / c(60.0); // rad/s per rpm
        let b_k = SMatrix::<T, 3, 6>::from_fn(|i, j| {
            c(PROPELLER_CONFIGURATION[i][j]) * c(PROPELLER_K_RPM[j]) / (rpm * rpm)
        });
        let n_max = SVector::<T, 6>::from_fn(|i, _| c(PROPELLER_N_MAX_RPM[i]) * rpm);
        Ok(Self {
            vessel,
            b_k,
            n_max,
            inv_time_constant: T::one() / c(PROPELLER_TIME_CONSTANT),
        })
    }

    /// The vessel without its propellers.
    pub fn vessel(&self) -> &Supply<T> {
        &self.vessel
    }

    /// `B K` (3×6): `τ = B K (n ∘ |n|)` for shaft speeds in rad/s.
    pub fn thrust_matrix(&self) -> &SMatrix<T, 3, 6> {
        &self.b_k
    }

    /// The shaft-speed limits `n_max` (rad/s).
    pub fn shaft_limits(&self) -> &SVector<T, 6> {
        &self.n_max
    }

    /// The generalised force `τ = B K (n ∘ |n|)` (N, N, N·m) of the shaft speeds `n` (rad/s).
    pub fn thrust(&self, n: &SVector<T, 6>) -> Vector3<T> {
        self.b_k * n.map(|v| v * v.abs())
    }
}

impl<T: Real> Model<T, 12, 6> for SupplyPropelled<T> {
    /// `ẋ = [R(ψ) ν; ν̇; (sat(n_c) − n)/T_n]`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite state, command or derivative.
    #[inline]
    fn derivative(&self, _t: T, x: &SVector<T, 12>, u: &SVector<T, 6>) -> Result<SVector<T, 12>> {
        let (s, c) = x[2].sin_cos();
        self.derivative_sc(s, c, x, u, &Vector3::zeros())
    }

    /// The step with `sin ψ`, `cos ψ` evaluated once (`ψ` is the same in both evaluations).
    #[inline]
    fn semi_implicit_euler_step(
        &self,
        _t: T,
        x: &SVector<T, 12>,
        u: &SVector<T, 6>,
        w: Option<&nalgebra::Vector6<T>>,
        h: T,
    ) -> Option<Result<SVector<T, 12>>> {
        let f = match w.map(planar::horizontal_force) {
            None => Vector3::zeros(),
            Some(Ok(f)) => f,
            Some(Err(e)) => return Some(Err(e)),
        };
        let (s, c) = x[2].sin_cos();
        Some(
            self.derivative_sc(s, c, x, u, &f)
                .map(|k| semi_implicit_euler_sc(s, c, x, &k, h)),
        )
    }

    /// `ẋ` under the external force `w`: its surge, sway and yaw components add to the thrust
    /// ([`horizontal_force`](crate::model::horizontal_force)).
    ///
    /// # Errors
    /// As [`Model::derivative`]; [`Error::Unsupported`] for a non-zero `Z`, `K` or `M`.
    #[inline]
    fn derivative_forced(
        &self,
        _t: T,
        x: &SVector<T, 12>,
        u: &SVector<T, 6>,
        w: &nalgebra::Vector6<T>,
    ) -> Result<SVector<T, 12>> {
        let f = planar::horizontal_force(w)?;
        let (s, c) = x[2].sin_cos();
        self.derivative_sc(s, c, x, u, &f)
    }

    #[inline]
    fn position_rate(
        &self,
        _t: T,
        x: &SVector<T, 12>,
        _u: &SVector<T, 6>,
    ) -> Result<SVector<T, 12>> {
        let (s, c) = x[2].sin_cos();
        Ok(position_rate_sc(s, c, x))
    }

    fn position_len(&self) -> usize {
        3
    }

    fn signature(&self) -> Signature {
        PROPELLED_SIGNATURE
    }
}

impl<T: Real> SupplyPropelled<T> {
    /// `ẋ` of [`Model::derivative`] with `(sin ψ, cos ψ)` given and the external force `f`
    /// (`[X, Y, N]`) added to the thrust.
    #[inline(always)]
    fn derivative_sc(
        &self,
        s: T,
        c: T,
        x: &SVector<T, 12>,
        u: &SVector<T, 6>,
        f: &Vector3<T>,
    ) -> Result<SVector<T, 12>> {
        let n = x.fixed_rows::<6>(6).into_owned();
        let tau = self.thrust(&n) + f;
        let nu = Vector3::new(x[3], x[4], x[5]);
        let a = self.vessel.acceleration_sc(s, c, &nu, &tau);
        let mut xdot = position_rate_sc(s, c, x);
        xdot[3] = a.x;
        xdot[4] = a.y;
        xdot[5] = a.z;
        for i in 0..6 {
            let cmd = u[i].max(-self.n_max[i]).min(self.n_max[i]);
            xdot[6 + i] = (cmd - n[i]) * self.inv_time_constant;
        }
        if crate::real::all_finite(xdot.iter()) {
            Ok(xdot)
        } else {
            Err(Error::NonFinite { name: "x or u" })
        }
    }
}

/// The supply vessel on another scalar: [`Supply::new`] in the cast environment (density, current).
impl<T: Real> crate::model::Cast for Supply<T> {
    type On<S: Real> = Supply<S>;

    fn cast<S: Real>(&self) -> Result<Supply<S>> {
        Supply::new(crate::model::Cast::cast(self.environment())?)
    }

    fn current(&self) -> Option<crate::environment::Current<f64>> {
        crate::model::Cast::cast(&self.environment().current).ok()
    }

    fn cast_in_current<S: Real>(
        &self,
        current: crate::environment::Current<S>,
    ) -> Result<Supply<S>> {
        Supply::new(crate::model::environment_in_current(
            self.environment(),
            current,
        )?)
    }
}

/// The six-propeller supply vessel on another scalar: [`SupplyPropelled::new`] in the cast
/// environment (the propeller table is fixed).
impl<T: Real> crate::model::Cast for SupplyPropelled<T> {
    type On<S: Real> = SupplyPropelled<S>;

    fn cast<S: Real>(&self) -> Result<SupplyPropelled<S>> {
        SupplyPropelled::new(crate::model::Cast::cast(self.vessel.environment())?)
    }

    fn current(&self) -> Option<crate::environment::Current<f64>> {
        crate::model::Cast::cast(&self.vessel.environment().current).ok()
    }

    fn cast_in_current<S: Real>(
        &self,
        current: crate::environment::Current<S>,
    ) -> Result<SupplyPropelled<S>> {
        SupplyPropelled::new(crate::model::environment_in_current(
            self.vessel.environment(),
            current,
        )?)
    }
}

#[cfg(test)]
mod propelled_tests {
    use super::*;
    use approx::assert_relative_eq;

    const RPM: f64 = 2.0 * core::f64::consts::PI / 60.0;

    #[test]
    fn thrust_is_the_pvs_formula_in_rpm() {
        let m = SupplyPropelled::new(Environment::default()).unwrap();
        let n_rpm = [100.0, -50.0, 20.0, 250.0, 160.0, -80.0];
        let n = SVector::<f64, 6>::from_fn(|i, _| n_rpm[i] * RPM);
        let tau = m.thrust(&n);
        // Component form with the coefficients in rpm (PythonVehicleSimulator supply.py).
        let t: Vec<f64> = (0..6)
            .map(|i| PROPELLER_K_RPM[i] * n_rpm[i] * n_rpm[i].abs())
            .collect();
        assert_relative_eq!(tau.x, t[4] + t[5], max_relative = 1e-12);
        assert_relative_eq!(tau.y, t[0] + t[1] + t[2] + t[3], max_relative = 1e-12);
        let yaw = 30.0 * t[0] + 22.0 * t[1] - 22.0 * t[2] - 30.0 * t[3] - 8.0 * t[4] + 8.0 * t[5];
        assert_relative_eq!(tau.z, yaw, max_relative = 1e-12);
        // 200 kN and 799 kN at the limits (supply.py's comments).
        assert_relative_eq!(3.2 * 250.0 * 250.0, 200e3);
        assert_relative_eq!(m.shaft_limits()[4], 160.0 * RPM, max_relative = 1e-15);
    }

    #[test]
    fn equals_the_tau_model_with_the_same_thrust_and_lags_to_saturated_commands() {
        let env = Environment {
            current: crate::Current {
                speed: 0.5,
                direction: 0.7,
                vertical: 0.0,
            },
            ..Default::default()
        };
        let m = SupplyPropelled::new(env).unwrap();
        let x = SVector::<f64, 12>::from_column_slice(&[
            10.0, -5.0, 0.4, 1.0, 0.2, 0.01, 20.0, -20.0, 10.0, 0.0, 12.0, 15.0,
        ]);
        let u = SVector::<f64, 6>::from_column_slice(&[1e3, -1e3, 10.0, 0.0, 5.0, 16.0]);
        let f = m.derivative(0.0, &x, &u).unwrap();
        let n = x.fixed_rows::<6>(6).into_owned();
        let x6 = x.fixed_rows::<6>(0).into_owned();
        let f6 = m.vessel().derivative(0.0, &x6, &m.thrust(&n)).unwrap();
        assert_relative_eq!(f.fixed_rows::<6>(0).into_owned(), f6, max_relative = 1e-14);
        let lim = m.shaft_limits();
        assert_relative_eq!(f[6], lim[0] - 20.0, max_relative = 1e-14); // saturated up
        assert_relative_eq!(f[7], -lim[1] + 20.0, max_relative = 1e-14); // saturated down
        assert_relative_eq!(f[8], 0.0);
        assert_relative_eq!(f[10], 5.0 - 12.0, max_relative = 1e-14);
        // A state that starts within the limits stays there under any command (Euler steps).
        let mut xs = x;
        for _ in 0..2000 {
            let d = m.derivative(0.0, &xs, &u).unwrap();
            xs += d * 0.01;
            for i in 0..6 {
                assert!(xs[6 + i].abs() <= lim[i] * (1.0 + 1e-12));
            }
        }
        let mut bad = x;
        bad[7] = f64::NAN;
        assert!(m.derivative(0.0, &bad, &u).is_err());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Current;
    use crate::integrators::FixedStep;
    use crate::simulation::simulate;
    use approx::assert_relative_eq;

    fn ship() -> Supply<f64> {
        Supply::new(Environment::default()).unwrap()
    }

    #[test]
    fn bis_conversion_by_hand() {
        let s = ship();
        let (m, l, g) = (6000e3, 76.2, 9.81);
        let mm = s.mass_matrix();
        assert_relative_eq!(mm[(0, 0)], m * 1.1274);
        assert_relative_eq!(mm[(1, 1)], m * 1.8902);
        assert_relative_eq!(mm[(1, 2)], m * l * -0.0744);
        assert_relative_eq!(mm[(2, 1)], m * l * -0.0744);
        assert_relative_eq!(mm[(2, 2)], m * l * l * 0.1278);
        let d = s.damping_matrix();
        let k = m * (g / l).sqrt();
        assert_relative_eq!(d[(0, 0)], k * 0.0358);
        assert_relative_eq!(d[(1, 2)], k * l * -0.0124);
        assert_relative_eq!(d[(2, 1)], k * l * -0.0041);
        assert_relative_eq!(d[(2, 2)], k * l * l * 0.0308);
        assert!(mm.cholesky().is_some());
        // D is dissipative: its symmetric part is positive definite.
        assert!(((d + d.transpose()) * 0.5).cholesky().is_some());
    }

    #[test]
    fn block_structure_used_by_the_hot_path() {
        for m in [M_BIS, D_BIS] {
            assert_eq!([m[0][1], m[0][2], m[1][0], m[2][0]], [0.0; 4]);
        }
        // With a current, the block form equals the full 3×3 formula.
        let env = Environment {
            current: Current {
                speed: 0.7,
                direction: -2.0,
                vertical: 0.0,
            },
            ..Default::default()
        };
        let s = Supply::new(env).unwrap();
        let (psi, nu, tau) = (
            0.4,
            Vector3::new(1.0, -0.3, 0.02),
            Vector3::new(1e5, 2e4, -3e6),
        );
        let vc = s.environment().current.velocity_ned();
        let (sn, cs) = f64::sin_cos(psi);
        let vcb = Vector3::new(cs * vc.x + sn * vc.y, -sn * vc.x + cs * vc.y, 0.0);
        let nu_r = nu - vcb;
        let full = s.mass_matrix_inverse() * (tau - s.damping_matrix() * nu_r)
            + Vector3::new(nu.z * vcb.y, -nu.z * vcb.x, 0.0);
        assert_relative_eq!(s.acceleration(psi, &nu, &tau), full, max_relative = 1e-12);
    }

    #[test]
    fn linear_system_matches_derivative() {
        let s = ship();
        let x = SVector::<f64, 6>::from_column_slice(&[3.0, -2.0, 0.7, 1.2, -0.4, 0.01]);
        let tau = Vector3::new(1e5, -2e4, 3e6);
        let (a, b) = s.linear_system(x[2]);
        let f = s.derivative(0.0, &x, &tau).unwrap();
        assert_relative_eq!(f, a * x + b * tau, epsilon = 1e-12);
        let p = s.position_rate(0.0, &x, &tau).unwrap();
        assert_relative_eq!(p.fixed_rows::<3>(0), f.fixed_rows::<3>(0), epsilon = 1e-15);
    }

    #[test]
    fn steady_state_and_energy_decay() {
        let s = ship();
        // Constant τ: ν → D⁻¹ τ.
        let tau = Vector3::new(2e5, 1e4, 0.0);
        let inputs = [tau; 6000];
        let mut out = [SVector::<f64, 6>::zeros(); 6001];
        simulate(
            &s,
            FixedStep::Rk4,
            0.0,
            1.0,
            &SVector::zeros(),
            &inputs,
            &mut out,
        )
        .unwrap();
        let nu_ss = s.damping_matrix().try_inverse().unwrap() * tau;
        let last = out[6000];
        assert_relative_eq!(
            Vector3::new(last[3], last[4], last[5]),
            nu_ss,
            epsilon = 1e-6
        );
        // Unforced: the kinetic energy ½ νᵀ M_s ν of the symmetric M never grows.
        let x0 = SVector::<f64, 6>::from_column_slice(&[0.0, 0.0, 0.0, 2.0, 1.0, 0.02]);
        let zero = [Vector3::zeros(); 600];
        let mut out = [SVector::<f64, 6>::zeros(); 601];
        simulate(&s, FixedStep::Rk4, 0.0, 0.5, &x0, &zero, &mut out).unwrap();
        let ke = |x: &SVector<f64, 6>| {
            let nu = Vector3::new(x[3], x[4], x[5]);
            0.5 * nu.dot(&(s.mass_matrix() * nu))
        };
        for w in out.windows(2) {
            assert!(ke(&w[1]) <= ke(&w[0]) * (1.0 + 1e-12));
        }
        assert!(ke(&out[600]) < 0.5 * ke(&out[0]));
    }

    #[test]
    fn current_drifts_the_free_vessel_with_the_water() {
        let env = Environment {
            current: Current {
                speed: 0.5,
                direction: 20f64.to_radians(),
                vertical: 0.0,
            },
            ..Default::default()
        };
        let s = Supply::new(env).unwrap();
        // Moving with the current at any heading and yaw rate zero: no acceleration.
        let psi = 0.9;
        let vc = Vector3::new(
            0.5 * (20f64.to_radians() - psi).cos(),
            0.5 * (20f64.to_radians() - psi).sin(),
            0.0,
        );
        let a = s.acceleration(psi, &vc, &Vector3::zeros());
        assert_relative_eq!(a, Vector3::zeros(), epsilon = 1e-15);
        // Turning while drifting with the current: ν_r = [0, 0, r], ν̇ = ν̇_c − M⁻¹D ν_r.
        let nu = Vector3::new(vc.x, vc.y, 0.03);
        let a = s.acceleration(psi, &nu, &Vector3::zeros());
        let expect = Vector3::new(0.03 * vc.y, -0.03 * vc.x, 0.0)
            - s.mass_matrix_inverse() * s.damping_matrix() * Vector3::new(0.0, 0.0, 0.03);
        assert_relative_eq!(a, expect, epsilon = 1e-15);
    }

    #[test]
    fn non_finite_is_reported_and_f32_runs() {
        let s = ship();
        let mut x = SVector::<f64, 6>::zeros();
        x[4] = f64::NAN;
        assert!(matches!(
            s.derivative(0.0, &x, &Vector3::zeros()),
            Err(Error::NonFinite { .. })
        ));
        let s32 = Supply::<f32>::new(Environment::default()).unwrap();
        let x = SVector::<f32, 6>::from_column_slice(&[0.0, 0.0, 0.5, 1.0, 0.2, 0.01]);
        let f32d = s32
            .derivative(0.0, &x, &Vector3::new(1e5, 0.0, 0.0))
            .unwrap();
        let x64 = x.map(f64::from);
        let f64d = s
            .derivative(0.0, &x64, &Vector3::new(1e5, 0.0, 0.0))
            .unwrap();
        for i in 0..6 {
            assert!((f64::from(f32d[i]) - f64d[i]).abs() < 1e-5 * (1.0 + f64d[i].abs()));
        }
        assert_eq!(STATE_NAMES.len(), 6);
        assert_eq!(INPUT_NAMES.len(), 3);
    }

    #[test]
    fn fused_semi_implicit_euler_step_is_the_generic_step() {
        use crate::model::testing::{Rng, check_fused_step};
        let mut rng = Rng::new(0x51ed);
        for speed in [0.0, 0.4] {
            let env = Environment {
                current: Current {
                    speed,
                    direction: 1.1,
                    vertical: 0.0,
                },
                ..Default::default()
            };
            let (ship, propelled) = (
                Supply::new(env).unwrap(),
                SupplyPropelled::new(env).unwrap(),
            );
            for _ in 0..50 {
                let x = SVector::<f64, 12>::from_fn(|i, _| match i {
                    0..=1 => rng.uniform(-100.0, 100.0),
                    2 => rng.uniform(-7.0, 7.0),
                    3..=5 => rng.uniform(-2.0, 2.0) / if i == 5 { 50.0 } else { 1.0 },
                    _ => rng.uniform(-20.0, 20.0),
                });
                let n = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-30.0, 30.0));
                assert!(check_fused_step(&propelled, &x, &n, None));
                let x6 = x.fixed_rows::<6>(0).into_owned();
                let tau = Vector3::new(1e5, -2e4, 3e5) * rng.uniform(-1.0, 1.0);
                assert!(check_fused_step(&ship, &x6, &tau, None));
                // With a horizontal force, and with a heave force (refused by both steps).
                let w = nalgebra::Vector6::new(2e4, -1e4, 0.0, 0.0, 0.0, 5e5);
                assert!(check_fused_step(&ship, &x6, &tau, Some(w)));
                assert!(check_fused_step(&propelled, &x, &n, Some(w)));
                let heave = nalgebra::Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0);
                assert!(check_fused_step(&ship, &x6, &tau, Some(heave)));
            }
        }
    }

    #[test]
    fn external_force_acts_in_surge_sway_yaw() {
        // w = [X, Y, 0, 0, 0, N] is the same as adding [X, Y, N] to τ.
        let ship = ship();
        let x = SVector::<f64, 6>::new(1.0, 2.0, 0.3, 3.0, -0.2, 0.01);
        let tau = Vector3::new(1e5, 2e4, -3e5);
        let w = nalgebra::Vector6::new(5e4, -1e4, 0.0, 0.0, 0.0, 2e5);
        let forced = ship.derivative_forced(0.0, &x, &tau, &w).unwrap();
        let summed = ship
            .derivative(0.0, &x, &(tau + Vector3::new(5e4, -1e4, 2e5)))
            .unwrap();
        assert_relative_eq!(forced, summed, max_relative = 1e-15);
        // The propelled vessel: w adds M⁻¹ [X, Y, N] to the acceleration.
        let p = SupplyPropelled::new(Environment::default()).unwrap();
        let mut xp = SVector::<f64, 12>::zeros();
        xp.fixed_rows_mut::<6>(0).copy_from(&x);
        xp[10] = 10.0;
        let n = SVector::<f64, 6>::repeat(5.0);
        let free = p.derivative(0.0, &xp, &n).unwrap();
        let d = p.derivative_forced(0.0, &xp, &n, &w).unwrap();
        let expected = p.vessel().mass_matrix_inverse() * Vector3::new(5e4, -1e4, 2e5);
        for i in 0..3 {
            assert_relative_eq!(d[3 + i] - free[3 + i], expected[i], max_relative = 1e-9);
        }
        // Heave, roll and pitch have nothing to act on: refused, not dropped.
        for k in 2..5 {
            let mut bad = nalgebra::Vector6::zeros();
            bad[k] = 1.0;
            assert!(matches!(
                ship.derivative_forced(0.0, &x, &tau, &bad),
                Err(Error::Unsupported { .. })
            ));
            assert!(p.derivative_forced(0.0, &xp, &n, &bad).is_err());
        }
    }
}

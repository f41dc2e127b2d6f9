//! A high-speed single-screw container ship, L = 175 m, in surge, sway, roll and yaw, with rudder
//! and shaft dynamics (K. Son and K. Nomoto, "On the coupled motion of steering and rolling of a
//! high speed container ship", Naval Architecture and Ocean Engineering 20:73–83, 1982, from
//! J.S.N.A. Japan vol. 150, 1981; MSS `CRAFT/SHIP/models/container.m`), and its linearisation
//! about a straight run (MSS `Lcontainer.m`; Fossen 2021, Appendix D).
//!
//! # The nonlinear model ([`Container`])
//! The forces are Son & Nomoto's polynomials in the non-dimensional (prime) variables
//!
//! ```text
//! u' = u/U,  v' = v/U,  p' = p L/U,  r' = r L/U,  n' = n L/U,   U = √(u² + v²)
//! ```
//!
//! with a rudder force `F'_N` from the propeller slipstream (effective rudder inflow `u'_R`,
//! `v'_R`, angle `α_R = δ + atan(v'_R/u'_R)`) and a propeller thrust `T' = 2 D⁴ K_T(J) n|n|/(U²L²)`,
//! `K_T = 0.527 − 0.455 J`, `J = u'_P U/(n D)`. The equations of motion are (SI units)
//!
//! ```text
//! u̇ = (U²/L) X'/m'₁₁
//! [v̇; L ṗ; L ṙ] = (U²/L) [m'₂₂ m'₃₂ m'₄₂; m'₃₂ m'₃₃ 0; m'₄₂ 0 m'₄₄]⁻¹ [Y'; K'; N']
//! ẋ = u cos ψ − v cos φ sin ψ,   ẏ = u sin ψ + v cos φ cos ψ,   φ̇ = p,   ψ̇ = r cos φ
//! δ̇ = sat(sat(δ_c, 10°) − δ, 5°/s)                        (T_δ = 1 s)
//! ṅ = (sat(n_c, 160 rpm) − n)/T_m,  T_m = 5.65 s·rps/n  (n > 0.3 rps),  18.83 s otherwise
//! ```
//!
//! with `m'₁₁ = m' + m'_x`, `m'₂₂ = m' + m'_y`, `m'₃₂ = −m'_y l'_y`, `m'₄₂ = m'_y α_y`,
//! `m'₃₃ = I'_x + J'_x`, `m'₄₄ = I'_z + J'_z`. The roll restoring moment is `−W' GM' φ` with
//! `W' = ρ g ∇/(½ρL²U²)`, `∇ = 21 222 m³`, `GM = 0.3 m`: the density cancels, the gravity is the
//! [`Environment`]'s. The source has no current or depth effects.
//!
//! # State layout and the map to MSS
//! `x = [x, y, φ, ψ, u, v, p, r, δ, n]` (m, m, rad, rad, m/s, m/s, rad/s, rad/s, rad, rad/s), input
//! `[δ_c, n_c]` (rad, rad/s). MSS `container(x, ui)` uses
//! `x_MSS = [u, v, r, x, y, ψ, p, φ, δ, n_rpm]` and `ui = [δ_c, n_c,rpm]`:
//!
//! ```text
//! x = [x_MSS(4), x_MSS(5), x_MSS(8), x_MSS(6), x_MSS(1), x_MSS(2), x_MSS(7), x_MSS(3), x_MSS(9),
//!      x_MSS(10)·2π/60]
//! ```
//!
//! A positive rudder angle turns the ship to starboard (`ṙ > 0` from a straight run).
//!
//! ## Differences from MSS (deliberate)
//! * Shaft speeds in rad/s (MSS: rpm); the 160 rpm limit is converted once.
//! * `U = 0` and `n ≤ 0` are typed errors ([`Error::OutOfRange`] naming `U` or `n`), as MSS's
//!   `error` calls; a non-finite force (for example `u = v_R = 0`) is [`Error::NonFinite`].
//!
//! # External force (not in MSS)
//! [`Model::derivative_forced`] takes `w = [X, Y, Z, K, M, N]` (N, N·m in `{b}` about the CO).
//! Its `X`, `Y`, `K`, `N` enter Son & Nomoto's prime equations as `X' += X/(½ρU²L²)`,
//! `Y' += Y/(½ρU²L²)`, `K' += K/(½ρU²L³)`, `N' += N/(½ρU²L³)`, that is, in the order
//! `ν = [u, v, p, r]`,
//!
//! ```text
//! M Δν̇ = [X, Y, K, N],   M = ½ρL³ [m'₁₁ 0 0 0; 0 m'₂₂ L m'₃₂ L m'₄₂; 0 L m'₃₂ L² m'₃₃ 0; 0 L m'₄₂ 0 L² m'₄₄]
//! ```
//!
//! (kg, kg·m, kg·m²; the prime masses made dimensional with `½ρL³`, `½ρL⁴`, `½ρL⁵`; `m'½ρL³` is
//! the displaced mass `ρ∇` to the four digits of the source). `ρ` is the [`Environment`]'s water
//! density; the accelerations without `w` do not depend on it. The heave force `Z` and the
//! pitch moment `M` have no degree of freedom to act on and are refused
//! ([`Error::Unsupported`]). [`LinearContainer`] takes `Y`, `K`, `N` through the same inertia
//! (its surge speed is constant, so `X` is refused too).

use nalgebra::{Matrix3, Matrix4, SVector, Vector3, Vector4, Vector6};

use super::rudder::{RudderServo, positive, sat};
use crate::Environment;
use crate::error::{Error, Result, check_finite};
use crate::model::Model;
use crate::model::planar::{self, RUDDER_STATE, SHAFT_STATE, SURGE_SWAY_ROLL_YAW, kinematics_4dof};
use crate::model::{Quantity, Role, Signature};
use crate::real::{Real, cst, to_f64};

/// Names of the ten states of [`Container`], in order.
pub const STATE_NAMES: [&str; 10] = ["x", "y", "phi", "psi", "u", "v", "p", "r", "delta", "n"];
/// Names of the two inputs of [`Container`]: rudder command (rad), shaft speed command (rad/s).
pub const INPUT_NAMES: [&str; 2] = ["delta_c", "n_c"];

/// Names, units and roles of the container ship: `x = [x, y, φ, ψ, u, v, p, r, δ, n]`,
/// `u = [δ_c, n_c]` (rad ±10°, rad/s ±160 rpm).
pub const SIGNATURE: Signature = Signature::plain(
    "container",
    &STATES,
    &[
        planar::rudder_command(10.0, 1),
        planar::shaft_command("n_c", Role::Shaft, 160.0, 1),
    ],
    4,
);
const STATES: [Quantity; 10] = planar::states(&SURGE_SWAY_ROLL_YAW, &[RUDDER_STATE, SHAFT_STATE]);
/// Names of the nine states of [`LinearContainer`], in order.
pub const LINEAR_STATE_NAMES: [&str; 9] = ["x", "y", "phi", "psi", "u", "v", "p", "r", "delta"];
/// Name of the input of [`LinearContainer`]: the rudder command (rad).
pub const LINEAR_INPUT_NAMES: [&str; 1] = ["delta_c"];

/// Names, units and roles of the linearised container ship: `x = [x, y, φ, ψ, u, v, p, r, δ]`,
/// `u = [δ_c]` (rad ±10°).
pub const LINEAR_SIGNATURE: Signature = Signature::plain(
    "linear_container",
    &LINEAR_STATES,
    &[planar::rudder_command(10.0, 1)],
    4,
);
const LINEAR_STATES: [Quantity; 9] = planar::states(&SURGE_SWAY_ROLL_YAW, &[RUDDER_STATE]);
/// The ship length `L` = 175 m (container.m).
pub const LENGTH: f64 = 175.0;
/// The MSS default service speed of the linear model, `U₀` = 7 m/s (Lcontainer.m).
pub const LINEAR_NOMINAL_SPEED: f64 = 7.0;

const RPM: f64 = 2.0 * core::f64::consts::PI / 60.0;

/// Son & Nomoto's (1982) non-dimensional coefficients, as listed in MSS container.m.
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(clippy::struct_field_names)]
struct Coefficients<T: Real> {
    m: T,
    mx: T,
    my: T,
    lx: T,
    xuu: T,
    xvr: T,
    xrr: T,
    xphiphi: T,
    xvv: T,
    k: [T; 12],
    y: [T; 12],
    n: [T; 12],
    kk: T,
    epsilon: T,
    x_r: T,
    wp: T,
    tau: T,
    xp: T,
    cpv: T,
    cpr: T,
    ga: T,
    c_rr: T,
    c_rrrr: T,
    c_rrrv: T,
    c_rx: T,
    a_h: T,
    z_r: T,
    x_h: T,
    t: T,
    /// `6.13 Λ/(Λ + 2.25) · A_R/L²` (rudder normal-force slope times area ratio).
    f_n: T,
    /// Propeller diameter D (m).
    d: T,
}

/// The nonlinear container ship (MSS `container`, Son & Nomoto 1982): 4 DOF with rudder and shaft
/// dynamics, `Model<T, 10, 2>`.
///
/// State `x = [x, y, φ, ψ, u, v, p, r, δ, n]` (SI, shaft speed in rad/s), input `[δ_c, n_c]`
/// (rad, rad/s). See the [module documentation](self).
///
/// # Example
/// ```
/// use marine_core::models::container::Container;
/// use marine_core::model::Model;
/// use marine_core::Environment;
/// use nalgebra::{SVector, Vector2};
///
/// let ship = Container::new(Environment::default()).unwrap();
/// let n = 70.0 * 2.0 * core::f64::consts::PI / 60.0; // 70 rpm in rad/s
/// let mut x = SVector::<f64, 10>::zeros();
/// x[4] = 7.0; // u (m/s)
/// x[9] = n;
/// let xdot = ship.derivative(0.0, &x, &Vector2::new(0.0, n)).unwrap();
/// assert!(xdot[4] > 0.0); // 70 rpm accelerates the ship beyond 7 m/s
/// assert_eq!(xdot[7], 0.0); // no yaw without rudder
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Container<T: Real = f64> {
    env: Environment<T>,
    length: T,
    inv_length: T,
    rudder: RudderServo<T>,
    /// Shaft speed limit 160 rpm (rad/s).
    n_max: T,
    /// `1/m'₁₁` and the inverse of the sway–roll–yaw mass block.
    inv_m11: T,
    m_prime: Vector4<T>,
    m_sry: Matrix3<T>,
    inv_m_sry: Matrix3<T>,
    /// `2 g ∇ GM / L³` (the roll restoring `W' GM'` times `U²`).
    restoring: T,
    k: Coefficients<T>,
    /// The inverse of the dimensional inertia `M` (order `[u, v, p, r]`, module documentation)
    /// for an external force.
    m_dim_inv: Matrix4<T>,
}

impl<T: Real> Container<T> {
    /// Builds the model; only `env.gravity` enters (the prime system cancels the density), the
    /// other fields are validated and kept.
    ///
    /// # Errors
    /// As [`Environment::validate`].
    pub fn new(env: Environment<T>) -> Result<Self> {
        env.validate()?;
        let c = |x: f64| cst::<T>(x);
        let length = c(LENGTH);
        let (m, mx, my) = (c(0.00792), c(0.000238), c(0.007049));
        let (ix, alphay, lx, ly) = (c(0.0000176), c(0.05), c(0.0313), c(0.0313));
        let (iz, jx, jz) = (c(0.000456), c(0.0000034), c(0.000419));
        let m11 = m + mx;
        let m22 = m + my;
        let m32 = -my * ly;
        let m42 = my * alphay;
        let m33 = ix + jx;
        let m44 = iz + jz;
        let z = T::zero();
        let m_sry = Matrix3::new(m22, m32, m42, m32, m33, z, m42, z, m44);
        let inv_m_sry = m_sry
            .try_inverse()
            .ok_or(Error::NotPositiveDefinite { name: "M" })?;
        // Main dimensions (container.m): ∇ = 21222 m³, GM = 0.3 m, A_R = 33.0376 m²,
        // rudder aspect ratio Λ = 1.8219, propeller diameter D = 6.533 m.
        let nabla = c(21222.0);
        let gm = c(0.3);
        let a_r = c(33.0376);
        let lambda = c(1.8219);
        let restoring = c(2.0) * env.gravity * nabla * gm / (length * length * length);
        let k = Coefficients {
            m,
            mx,
            my,
            lx,
            xuu: c(-0.0004226),
            xvr: c(-0.00311),
            xrr: c(0.00020),
            xphiphi: c(-0.00020),
            xvv: c(-0.00386),
            // Order: v, r, p, φ, vvv, rrr, vvr, vrr, vvφ, vφφ, rrφ, rφφ.
            k: [
                0.0003026, -0.000063, -0.0000075, -0.000021, 0.002843, -0.0000462, -0.000588,
                0.0010565, -0.0012012, -0.0000793, -0.000243, 0.00003569,
            ]
            .map(c),
            y: [
                -0.0116, 0.00242, 0.0, -0.000063, -0.109, 0.00177, 0.0214, -0.0405, 0.04605,
                0.00304, 0.009325, -0.001368,
            ]
            .map(c),
            n: [
                -0.0038545, -0.00222, 0.000213, -0.0001424, 0.001492, -0.00229, -0.0424, 0.00156,
                -0.019058, -0.0053766, -0.0038592, 0.0024195,
            ]
            .map(c),
            kk: c(0.631),
            epsilon: c(0.921),
            x_r: c(-0.5),
            wp: c(0.184),
            tau: c(1.09),
            xp: c(-0.526),
            cpv: c(0.0),
            cpr: c(0.0),
            ga: c(0.088),
            c_rr: c(-0.156),
            c_rrrr: c(-0.275),
            c_rrrv: c(1.96),
            c_rx: c(0.71),
            a_h: c(0.237),
            z_r: c(0.033),
            x_h: c(-0.48),
            t: c(0.175),
            f_n: c(6.13) * lambda / (lambda + c(2.25)) * a_r / (length * length),
            d: c(6.533),
        };
        Self {
            env,
            length,
            inv_length: T::one() / length,
            rudder: RudderServo {
                max_angle: c(10.0) * T::pi() / c(180.0),
                max_rate: c(5.0) * T::pi() / c(180.0),
                time_constant: T::one(),
            },
            n_max: c(160.0 * RPM),
            inv_m11: T::one() / m11,
            m_prime: Vector4::new(m11, m22, m33, m44),
            m_sry,
            inv_m_sry,
            restoring,
            k,
            m_dim_inv: Matrix4::zeros(),
        }
        .with_inertia_inverse()
    }

    fn with_inertia_inverse(mut self) -> Result<Self> {
        self.m_dim_inv = planar::inertia_inverse(self.mass_matrix())?;
        Ok(self)
    }

    /// The dimensional inertia `M` (kg, kg·m, kg·m²) in the order `[u, v, p, r]`: the prime
    /// masses `[m'₁₁ 0 0 0; 0 m'₂₂ m'₃₂ m'₄₂; 0 m'₃₂ m'₃₃ 0; 0 m'₄₂ 0 m'₄₄]` made dimensional
    /// with `½ρL³`, `½ρL⁴`, `½ρL⁵` (module documentation); `M Δν̇ = [X, Y, K, N]` for an external
    /// force.
    pub fn mass_matrix(&self) -> Matrix4<T> {
        let (s, z) = (&self.m_sry, T::zero());
        let m_prime = Matrix4::new(
            self.m_prime[0],
            z,
            z,
            z,
            z,
            s[(0, 0)],
            s[(0, 1)],
            s[(0, 2)],
            z,
            s[(1, 0)],
            s[(1, 1)],
            s[(1, 2)],
            z,
            s[(2, 0)],
            s[(2, 1)],
            s[(2, 2)],
        );
        let angular = [false, false, true, true];
        planar::prime_mass_dimensional(&m_prime, self.env.water_density, self.length, angular)
    }

    /// The environment (only its gravity is used).
    pub fn environment(&self) -> &Environment<T> {
        &self.env
    }

    /// The ship length `L` = 175 m.
    pub fn length(&self) -> T {
        self.length
    }

    planar::rudder_accessors!(
        "The rudder servo: 10°, 5°/s, `T_δ` = 1 s (container.m).",
        " = 10°",
        " = 5°/s"
    );

    /// The shaft speed limit `n_max` = 160 rpm (rad/s).
    pub fn max_shaft_speed(&self) -> T {
        self.n_max
    }

    /// The non-dimensional sway–roll–yaw mass matrix `[m'₂₂ m'₃₂ m'₄₂; m'₃₂ m'₃₃ 0; m'₄₂ 0 m'₄₄]`
    /// (units `½ρL³`, `½ρL⁴`, `½ρL⁵`); [`Container::mass_prime`] gives the diagonal with `m'₁₁`.
    pub fn mass_matrix_prime(&self) -> &Matrix3<T> {
        &self.m_sry
    }

    /// The non-dimensional diagonal masses `[m'₁₁, m'₂₂, m'₃₃, m'₄₄]`.
    pub fn mass_prime(&self) -> &Vector4<T> {
        &self.m_prime
    }

    /// The speed `U = √(u² + v²)` (m/s) of the state `x`.
    pub fn speed(&self, x: &SVector<T, 10>) -> T {
        planar::speed(x[4], x[5])
    }

    /// The shaft acceleration `ṅ = (sat(n_c, n_max) − n)/T_m` (rad/s²), `T_m = 5.65/n_rps` s for
    /// `n_rps = n/2π > 0.3`, else 18.83 s (container.m).
    pub fn shaft_acceleration(&self, n: T, n_c: T) -> T {
        let nc = sat(n_c, self.n_max);
        let n_rps = n / (cst::<T>(2.0) * T::pi());
        let tm = if n_rps > cst(0.3) {
            cst::<T>(5.65) / n_rps
        } else {
            cst(18.83)
        };
        (nc - n) / tm
    }

    /// The acceleration `[u̇, v̇, ṗ, ṙ]` (m/s², m/s², rad/s², rad/s²) for `ν = [u, v, p, r]`, the roll
    /// angle `φ` (rad), the rudder angle `δ` (rad) and the shaft speed `n` (rad/s).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `U = 0` or `n ≤ 0`; [`Error::NonFinite`].
    pub fn acceleration(&self, nu: &Vector4<T>, phi: T, delta: T, n: T) -> Result<Vector4<T>> {
        check_finite("nu", nu.iter())?;
        check_finite("phi, delta, n", [phi, delta, n].iter())?;
        let uu = (nu[0] * nu[0] + nu[1] * nu[1]).sqrt();
        if uu <= T::zero() {
            return Err(Error::OutOfRange {
                name: "U",
                value: to_f64(uu),
                expected: "> 0 (the prime system is normalised by the speed)",
            });
        }
        if n <= T::zero() {
            return Err(Error::OutOfRange {
                name: "n",
                value: to_f64(n),
                expected: "> 0 (the propeller model divides by the shaft speed)",
            });
        }
        let k = &self.k;
        let c = |x: f64| cst::<T>(x);
        let one = T::one();
        let u = nu[0] / uu;
        let v = nu[1] / uu;
        let p = nu[2] * self.length / uu;
        let r = nu[3] * self.length / uu;
        let n_rps = n / (c(2.0) * T::pi());
        let w_gm = self.restoring / (uu * uu);

        let v_r = k.ga * v + k.c_rr * r + k.c_rrrr * r * r * r + k.c_rrrv * r * r * v;
        let vp = v + k.xp * r;
        let u_p = u * ((one - k.wp) + k.tau * (vp * vp + k.cpv * v + k.cpr * r));
        let j = u_p * uu / (n_rps * k.d);
        let kt = c(0.527) - c(0.455) * j;
        let u_r = u_p * k.epsilon * (one + c(8.0) * k.kk * kt / (T::pi() * j * j)).sqrt();
        let alpha_r = delta + (v_r / u_r).atan();
        let f_n = -k.f_n * (u_r * u_r + v_r * v_r) * alpha_r.sin();
        let d2 = k.d * k.d;
        let thrust =
            c(2.0) * d2 * d2 / (uu * uu * self.length * self.length) * kt * n_rps * n_rps.abs();
        let (sd, cd) = delta.sin_cos();

        let terms = [
            v,
            r,
            p,
            phi,
            v * v * v,
            r * r * r,
            v * v * r,
            v * r * r,
            v * v * phi,
            v * phi * phi,
            r * r * phi,
            r * phi * phi,
        ];
        let dot = |a: &[T; 12]| {
            a.iter()
                .zip(terms.iter())
                .fold(T::zero(), |s, (ai, ti)| s + *ai * *ti)
        };
        let fx = k.xuu * u * u
            + (one - k.t) * thrust
            + k.xvr * v * r
            + k.xvv * v * v
            + k.xrr * r * r
            + k.xphiphi * phi * phi
            + k.c_rx * f_n * sd
            + (k.m + k.my) * v * r;
        let fy = dot(&k.y) + (one + k.a_h) * f_n * cd - (k.m + k.mx) * u * r;
        let fk = dot(&k.k) - (one + k.a_h) * k.z_r * f_n * cd + k.mx * k.lx * u * r - w_gm * phi;
        let fnn = dot(&k.n) + (k.x_r + k.a_h * k.x_h) * f_n * cd;

        let scale = uu * uu * self.inv_length;
        let s = self.inv_m_sry * Vector3::new(fy, fk, fnn);
        let a = Vector4::new(
            fx * self.inv_m11 * scale,
            s[0] * scale,
            s[1] * scale * self.inv_length,
            s[2] * scale * self.inv_length,
        );
        check_finite("nu_dot", a.iter())?;
        Ok(a)
    }
}

impl<T: Real> Model<T, 10, 2> for Container<T> {
    /// `ẋ = [ẋ, ẏ, φ̇, ψ̇, u̇, v̇, ṗ, ṙ, δ̇, ṅ]` for `x = [x, y, φ, ψ, u, v, p, r, δ, n]`,
    /// `u = [δ_c, n_c]`.
    ///
    /// # Errors
    /// As [`Container::acceleration`].
    fn derivative(&self, _t: T, x: &SVector<T, 10>, u: &SVector<T, 2>) -> Result<SVector<T, 10>> {
        planar::check_state_and_input!(x, u);
        let a = self.acceleration(&Vector4::new(x[4], x[5], x[6], x[7]), x[2], x[8], x[9])?;
        let e = kinematics_4dof(x[2], x[3], x[4], x[5], x[6], x[7]);
        Ok(SVector::<T, 10>::from([
            e[0],
            e[1],
            e[2],
            e[3],
            a[0],
            a[1],
            a[2],
            a[3],
            self.rudder.rate(x[8], u[0]),
            self.shaft_acceleration(x[9], u[1]),
        ]))
    }

    /// `ẋ` under the external force `w`: `[u̇, v̇, ṗ, ṙ]` gain `M⁻¹ [X, Y, K, N]` (module
    /// documentation).
    ///
    /// # Errors
    /// As [`Model::derivative`]; [`Error::Unsupported`] for a non-zero `Z` or `M`;
    /// [`Error::NonFinite`] for a non-finite `X`, `Y`, `K` or `N`.
    fn derivative_forced(
        &self,
        t: T,
        x: &SVector<T, 10>,
        u: &SVector<T, 2>,
        w: &Vector6<T>,
    ) -> Result<SVector<T, 10>> {
        let f = planar::roll_plane_force(w)?;
        let mut xdot = self.derivative(t, x, u)?;
        planar::add_acceleration(&mut xdot, [4, 5, 6, 7], &self.m_dim_inv, &f)?;
        Ok(xdot)
    }

    fn position_rate(
        &self,
        _t: T,
        x: &SVector<T, 10>,
        _u: &SVector<T, 2>,
    ) -> Result<SVector<T, 10>> {
        check_finite("x", x.iter())?;
        Ok(planar::position_rate_4dof(x))
    }

    fn position_len(&self) -> usize {
        4
    }

    fn signature(&self) -> Signature {
        SIGNATURE
    }
}

/// The linearised container ship (MSS `Lcontainer`; Son & Nomoto 1982 linearised about a straight
/// run, Fossen 2021 Appendix D): sway, roll and yaw with rudder dynamics, `Model<T, 9, 1>`.
///
/// ```text
/// M'ᵀ ν̇ + (U/L) N'ᵀ ν + (U/L)² G'ᵀ η = (U²/L) b'ᵀ δ,   ν = [v, r, p],  η = [y, ψ, φ]
/// ```
///
/// where `A'ᵀ = T A' T⁻¹`, `T = diag(1, 1/L, 1/L)`, the prime matrices are those of MSS
/// Lcontainer.m, and `U = √(U₀² + v²)`. The state is `x = [x, y, φ, ψ, u, v, p, r, δ]` (the layout
/// of [`Container`] without the shaft); the surge speed is constant (`u̇ = 0`) and
/// `ẋ = u cos ψ − v cos φ sin ψ`, `ẏ = u sin ψ + v cos φ cos ψ`, `φ̇ = p`, `ψ̇ = r cos φ`. The rudder
/// is limited to 10° and 5°/s (`T_δ` = 1 s).
///
/// MSS `Lcontainer(x, ui, U0)` has `x_MSS = [u, v, r, x, y, ψ, p, φ, δ]`, ignores `x_MSS(1)` and
/// uses `U₀` in the position kinematics; here the kinematics use the state `u`, which equals
/// `U₀` when the model is used where it is valid (start the state with `u = U₀`).
///
/// **External force** (not in MSS). The states `v`, `p`, `r`, `φ`, `ψ` are the total values,
/// equal to their perturbations from the straight-run trim (`v = p = r = φ = 0`), and `u` is held
/// at its initial value. Multiplying the equation by `T⁻¹` gives
/// `M' [v̇, L ṙ, L ṗ]ᵀ = (U²/L) [Y', N', K']ᵀ`, Son & Nomoto's prime equations linearised, so
/// an external `[Y, K, N]` of `w = [X, Y, Z, K, M, N]` enters as in [`Container`]:
/// `M Δ[v̇, ṙ, ṗ] = [Y, N, K]` with `M = ½ρL³ [m'_vv L m'_vr L m'_vp; L m'_rv L² m'_rr L m'_rp;
/// L m'_pv L m'_pr L² m'_pp]` (kg, kg·m, kg·m²), the dimensional inertia of the nonlinear model
/// to the digits of Lcontainer.m. The density is `ρ = 1025 kg/m³` unless set with
/// [`LinearContainer::with_water_density`]; the accelerations without `w` do not depend on it.
/// `X` (the surge speed is constant), `Z` and `M` are refused ([`Error::Unsupported`]).
///
/// # Example
/// ```
/// use marine_core::models::container::LinearContainer;
/// use marine_core::model::Model;
/// use nalgebra::{SVector, Vector1};
///
/// let ship = LinearContainer::new(7.0).unwrap();
/// let mut x = SVector::<f64, 9>::zeros();
/// x[4] = 7.0;
/// x[8] = 0.05; // 0.05 rad of rudder
/// let xdot = ship.derivative(0.0, &x, &Vector1::new(0.05)).unwrap();
/// assert!(xdot[7] > 0.0); // positive rudder: yaw to starboard
/// ```
#[doc(alias = "Lcontainer")]
#[derive(Debug, Clone, PartialEq)]
pub struct LinearContainer<T: Real = f64> {
    u0: T,
    length: T,
    rudder: RudderServo<T>,
    /// `(T M' T⁻¹)⁻¹ T b'`, `(T M' T⁻¹)⁻¹ T N' T⁻¹`, `(T M' T⁻¹)⁻¹ T G' T⁻¹`.
    b: Vector3<T>,
    n: Matrix3<T>,
    g: Matrix3<T>,
    m_prime: Matrix3<T>,
    n_prime: Matrix3<T>,
    g_prime: Matrix3<T>,
    b_prime: Vector3<T>,
    /// Water density `ρ` (kg/m³) and the inverse of the dimensional inertia (order `[v, r, p]`)
    /// for an external force.
    rho: T,
    m_dim_inv: Matrix3<T>,
}

impl<T: Real> LinearContainer<T> {
    /// Builds the linear model for the service speed `u0` (m/s; MSS default
    /// [`LINEAR_NOMINAL_SPEED`] = 7 m/s), forming the scaled matrices and the inverse once.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] / [`Error::NonFinite`] unless `u0` is finite and `> 0`.
    pub fn new(u0: T) -> Result<Self> {
        let u0 = positive("u0", u0)?;
        let c = |x: f64| cst::<T>(x);
        let length = c(LENGTH);
        let z = T::zero();
        // Lcontainer.m (Fossen 2021, Appendix D), rows/columns in the order [v, r, p].
        let m_prime = Matrix3::new(
            c(0.01497),
            c(0.0003525),
            c(-0.0002205),
            c(0.0003525),
            c(0.000875),
            z,
            c(-0.0002205),
            z,
            c(0.0000210),
        );
        let n_prime = Matrix3::new(
            c(0.012035),
            c(0.00522),
            z,
            c(0.0038436),
            c(0.00243),
            c(-0.000213),
            c(-0.000314),
            c(0.0000692),
            c(0.0000075),
        );
        let g_prime = Matrix3::new(z, z, c(0.0000704), z, z, c(0.0001468), z, z, c(0.0004966));
        let b_prime = Vector3::new(c(-0.002578), c(0.00126), c(0.0000855));
        let t = Matrix3::from_diagonal(&Vector3::new(
            T::one(),
            T::one() / length,
            T::one() / length,
        ));
        let t_inv = Matrix3::from_diagonal(&Vector3::new(T::one(), length, length));
        let m_inv = (t * m_prime * t_inv)
            .try_inverse()
            .ok_or(Error::NotPositiveDefinite { name: "M" })?;
        Self {
            u0,
            length,
            rudder: RudderServo {
                max_angle: c(10.0) * T::pi() / c(180.0),
                max_rate: c(5.0) * T::pi() / c(180.0),
                time_constant: T::one(),
            },
            b: m_inv * t * b_prime,
            n: m_inv * t * n_prime * t_inv,
            g: m_inv * t * g_prime * t_inv,
            m_prime,
            n_prime,
            g_prime,
            b_prime,
            rho: T::one(),
            m_dim_inv: Matrix3::zeros(),
        }
        .with_water_density(planar::default_water_density())
    }

    /// The service speed `U₀` (m/s).
    pub fn nominal_speed(&self) -> T {
        self.u0
    }

    /// The rudder servo: 10°, 5°/s, `T_δ` = 1 s (Lcontainer.m).
    pub fn rudder(&self) -> &RudderServo<T> {
        &self.rudder
    }

    /// The non-dimensional matrices `(M', N', G', b')` of Lcontainer.m, order `[v, r, p]` and
    /// `η = [y, ψ, φ]`.
    pub fn prime_matrices(&self) -> (&Matrix3<T>, &Matrix3<T>, &Matrix3<T>, &Vector3<T>) {
        (&self.m_prime, &self.n_prime, &self.g_prime, &self.b_prime)
    }

    /// The dimensional inertia `M = ½ρL³ [m'_vv L m'_vr L m'_vp; L m'_rv L² m'_rr L m'_rp;
    /// L m'_pv L m'_pr L² m'_pp]` (kg, kg·m, kg·m²) in the order `[v, r, p]`:
    /// `M Δ[v̇, ṙ, ṗ] = [Y, N, K]` for an external force.
    pub fn mass_matrix(&self) -> Matrix3<T> {
        planar::prime_mass_dimensional(&self.m_prime, self.rho, self.length, [false, true, true])
    }

    planar::water_density_builder!("linear container ship", mass_matrix, Matrix3<T>);

    /// The speed `U = √(U₀² + v²)` (m/s) (MSS's second output).
    pub fn speed(&self, v: T) -> T {
        (self.u0 * self.u0 + v * v).sqrt()
    }

    /// The acceleration `[v̇, ṙ, ṗ]` for `ν = [v, r, p]`, `η = [y, ψ, φ]` and the rudder angle
    /// `δ` (rad):
    /// `ν̇ = (U²/L) M⁻¹b δ − (U/L) M⁻¹N ν − (U/L)² M⁻¹G η` (scaled matrices, SI units).
    pub fn acceleration(&self, nu: &Vector3<T>, eta: &Vector3<T>, delta: T) -> Vector3<T> {
        let uu = self.speed(nu[0]);
        let ul = uu / self.length;
        self.b * (uu * ul * delta) - self.n * nu * ul - self.g * eta * (ul * ul)
    }

    /// The state-space matrices at `v = 0` (`U = U₀`): `ν̇ = A_ν ν + A_η η + b δ` with
    /// `A_ν = −(U₀/L) M⁻¹N`, `A_η = −(U₀/L)² M⁻¹G`, `b = (U₀²/L) M⁻¹b'` (order `[v, r, p]`,
    /// `η = [y, ψ, φ]`; SI units).
    pub fn system_matrices(&self) -> (Matrix3<T>, Matrix3<T>, Vector3<T>) {
        let ul = self.u0 / self.length;
        (-self.n * ul, -self.g * (ul * ul), self.b * (self.u0 * ul))
    }
}

impl<T: Real> Model<T, 9, 1> for LinearContainer<T> {
    /// `ẋ = [ẋ, ẏ, φ̇, ψ̇, 0, v̇, ṗ, ṙ, δ̇]` for `x = [x, y, φ, ψ, u, v, p, r, δ]`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite state, input or derivative.
    fn derivative(&self, _t: T, x: &SVector<T, 9>, u: &SVector<T, 1>) -> Result<SVector<T, 9>> {
        planar::check_state_and_input!(x, u);
        let a = self.acceleration(
            &Vector3::new(x[5], x[7], x[6]),
            &Vector3::new(x[1], x[3], x[2]),
            x[8],
        );
        let e = kinematics_4dof(x[2], x[3], x[4], x[5], x[6], x[7]);
        let d = SVector::<T, 9>::from([
            e[0],
            e[1],
            e[2],
            e[3],
            T::zero(),
            a[0],
            a[2],
            a[1],
            self.rudder.rate(x[8], u[0]),
        ]);
        check_finite("xdot", d.iter())?;
        Ok(d)
    }

    /// `ẋ` under the external force `w`: `[v̇, ṙ, ṗ]` gain `M⁻¹ [Y, N, K]`
    /// ([`LinearContainer`]).
    ///
    /// # Errors
    /// As [`Model::derivative`]; [`Error::Unsupported`] for a non-zero `X`, `Z` or `M`;
    /// [`Error::NonFinite`] for a non-finite `Y`, `K` or `N`.
    fn derivative_forced(
        &self,
        t: T,
        x: &SVector<T, 9>,
        u: &SVector<T, 1>,
        w: &Vector6<T>,
    ) -> Result<SVector<T, 9>> {
        let f = planar::roll_plane_force(w)?;
        if f[0] != T::zero() {
            return Err(Error::Unsupported {
                what: "a surge force (w[0] non-zero) on the linear container ship (constant surge speed)",
            });
        }
        let mut xdot = self.derivative(t, x, u)?;
        let f = Vector3::new(f[1], f[3], f[2]); // [Y, N, K]
        planar::add_acceleration(&mut xdot, [5, 7, 6], &self.m_dim_inv, &f)?;
        Ok(xdot)
    }

    fn position_rate(&self, _t: T, x: &SVector<T, 9>, _u: &SVector<T, 1>) -> Result<SVector<T, 9>> {
        Ok(planar::position_rate_4dof(x))
    }

    fn position_len(&self) -> usize {
        4
    }

    fn signature(&self) -> Signature {
        LINEAR_SIGNATURE
    }
}

/// The container ship on another scalar: [`Container::new`] in the cast environment (its density and gravity; the model has no other parameters and no current: `E = 0`).
impl<T: Real> crate::model::Cast for Container<T> {
    type On<S: Real> = Container<S>;

    fn cast<S: Real>(&self) -> Result<Container<S>> {
        Container::new(crate::model::Cast::cast(self.environment())?)
    }
}

planar::cast_at_speed_and_density!(
    LinearContainer,
    "The linear container ship on another scalar: [`LinearContainer::new`] at the cast nominal \
     speed `U₀` (m/s) with the cast water density (kg/m³); no current (`E = 0`)."
);

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::{Matrix3x5, Vector1, Vector2};

    fn ship() -> Container<f64> {
        Container::new(Environment::default()).unwrap()
    }

    fn straight(u: f64, n: f64) -> SVector<f64, 10> {
        SVector::<f64, 10>::from([0.0, 0.0, 0.0, 0.0, u, 0.0, 0.0, 0.0, 0.0, n])
    }

    /// The shaft speed (rad/s) that holds `u` steady on a straight run (bisection on `u̇`).
    fn trim_shaft_speed(m: &Container<f64>, u: f64) -> f64 {
        let f = |n: f64| {
            m.derivative(0.0, &straight(u, n), &Vector2::new(0.0, n))
                .unwrap()[4]
        };
        let (mut lo, mut hi) = (20.0 * RPM, 160.0 * RPM);
        assert!(f(lo) < 0.0 && f(hi) > 0.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    }

    #[test]
    fn straight_run_is_steady_at_the_trim_shaft_speed() {
        let m = ship();
        let n = trim_shaft_speed(&m, 7.0);
        let f = m
            .derivative(0.0, &straight(7.0, n), &Vector2::new(0.0, n))
            .unwrap();
        assert!(f[4].abs() < 1e-12);
        for i in [1, 2, 3, 5, 6, 7, 8, 9] {
            assert_eq!(f[i], 0.0, "xdot[{i}]");
        }
        assert_relative_eq!(f[0], 7.0);
        // Son & Nomoto: about 7 m/s near 60-70 rpm.
        assert!(n / RPM > 40.0 && n / RPM < 90.0, "trim at {} rpm", n / RPM);
    }

    /// The Jacobian of the nonlinear `[v̇, ṙ, ṗ]` with respect to `[v, r, p, φ, δ]` at the
    /// straight-run trim, by central differences, against `Lcontainer`'s matrices.
    #[test]
    fn linear_model_is_the_linearisation() {
        let m = ship();
        let u0 = 7.0;
        let n = trim_shaft_speed(&m, u0);
        let x0 = straight(u0, n);
        let idx = [5, 7, 6, 2, 8]; // v, r, p, φ, δ
        let out = [5, 7, 6]; // v̇, ṙ, ṗ
        let mut jac = Matrix3x5::<f64>::zeros();
        for (j, &k) in idx.iter().enumerate() {
            let h = if k == 8 || k == 2 { 1e-6 } else { 1e-7 };
            let mut xp = x0;
            let mut xm = x0;
            xp[k] += h;
            xm[k] -= h;
            let fp = m.derivative(0.0, &xp, &Vector2::new(0.0, n)).unwrap();
            let fm = m.derivative(0.0, &xm, &Vector2::new(0.0, n)).unwrap();
            for (i, &o) in out.iter().enumerate() {
                jac[(i, j)] = (fp[o] - fm[o]) / (2.0 * h);
            }
        }
        let lin = LinearContainer::new(u0).unwrap();
        let (a_nu, a_eta, b) = lin.system_matrices();
        let mut jl = Matrix3x5::<f64>::zeros();
        jl.fixed_view_mut::<3, 3>(0, 0).copy_from(&a_nu);
        jl.set_column(3, &a_eta.column(2));
        jl.set_column(4, &b);
        // Column-wise relative agreement. Measured: v 1.0e-2, r 5.1e-3, p 5.1e-4, φ 1.0e-4 (the
        // prime matrices are given to 3-4 digits). The rudder column b' of Lcontainer is 14-16 %
        // weaker than the nonlinear model's ∂ν̇/∂δ at the 7 m/s trim (1.6e-1).
        let mut worst = 0.0f64;
        for (j, tol) in TOL.iter().enumerate() {
            let err = (jac.column(j) - jl.column(j)).norm() / jl.column(j).norm();
            worst = worst.max(err);
            assert!(
                err < *tol,
                "column {j}: nonlinear {} vs linear {} (rel. error {err})",
                jac.column(j),
                jl.column(j)
            );
        }
        assert!(worst > 0.0);
    }

    const TOL: [f64; 5] = [0.02, 0.01, 1e-3, 5e-4, 0.2];

    #[test]
    fn bad_state_is_reported() {
        let m = ship();
        let x = straight(0.0, 7.0);
        assert!(matches!(
            m.derivative(0.0, &x, &Vector2::new(0.0, 7.0)),
            Err(Error::OutOfRange { name: "U", .. })
        ));
        assert!(matches!(
            m.derivative(0.0, &straight(7.0, 0.0), &Vector2::new(0.0, 7.0)),
            Err(Error::OutOfRange { name: "n", .. })
        ));
        assert!(
            m.derivative(0.0, &straight(7.0, f64::NAN), &Vector2::new(0.0, 7.0))
                .is_err()
        );
        assert!(LinearContainer::new(-1.0).is_err());
        let l = LinearContainer::new(7.0).unwrap();
        let mut xl = SVector::<f64, 9>::zeros();
        xl[5] = f64::INFINITY;
        assert!(l.derivative(0.0, &xl, &Vector1::new(0.0)).is_err());
    }

    #[test]
    fn rudder_and_shaft_saturate() {
        let m = ship();
        let n = 80.0 * RPM;
        let mut x = straight(7.0, n);
        x[8] = 9.0f64.to_radians();
        let f = m.derivative(0.0, &x, &Vector2::new(1.0, 1000.0)).unwrap();
        assert_relative_eq!(f[8], 1.0f64.to_radians(), max_relative = 1e-12);
        let n_rps = n / (2.0 * core::f64::consts::PI);
        assert_relative_eq!(f[9], (160.0 * RPM - n) * n_rps / 5.65, max_relative = 1e-12);
        x[8] = 0.0;
        let f = m.derivative(0.0, &x, &Vector2::new(-1.0, n)).unwrap();
        assert_relative_eq!(f[8], -5.0f64.to_radians(), max_relative = 1e-12);
        assert_eq!(f[9], 0.0);
        // Slow shaft: T_m = 18.83 s.
        let x = straight(3.0, 15.0 * RPM);
        let f = m
            .derivative(0.0, &x, &Vector2::new(0.0, 10.0 * RPM))
            .unwrap();
        assert_relative_eq!(f[9], -5.0 * RPM / 18.83, max_relative = 1e-12);
    }

    #[test]
    fn linear_model_rudder_limits_and_steady_straight_run() {
        let l = LinearContainer::new(7.0).unwrap();
        let mut x = SVector::<f64, 9>::zeros();
        x[4] = 7.0;
        // Straight run at U₀ with the rudder amidships: steady, moving at U₀.
        let f = l.derivative(0.0, &x, &Vector1::new(0.0)).unwrap();
        assert_relative_eq!(f[0], 7.0);
        assert!(f.iter().skip(1).all(|v| *v == 0.0));
        // Rate limit 5°/s, angle limit 10°.
        let f = l.derivative(0.0, &x, &Vector1::new(1.0)).unwrap();
        assert_relative_eq!(f[8], 5f64.to_radians(), max_relative = 1e-12);
        x[8] = 9.5f64.to_radians();
        let f = l.derivative(0.0, &x, &Vector1::new(1.0)).unwrap();
        assert_relative_eq!(f[8], 0.5f64.to_radians(), max_relative = 1e-9);
        let lf = LinearContainer::<f32>::new(7.0).unwrap();
        let xf = SVector::<f32, 9>::from([0.0, 0.0, 0.05, 0.4, 7.0, 0.2, 0.01, 0.003, 0.02]);
        assert!(
            lf.derivative(0.0, &xf, &Vector1::new(0.05))
                .unwrap()
                .iter()
                .all(|v| v.is_finite())
        );
    }

    #[test]
    fn external_force_through_the_dimensional_prime_inertia() {
        use crate::model::planar::testing::check_forced;
        use crate::model::testing::Rng;
        let mut rng = Rng::new(0xc0e);
        let (l, rho) = (LENGTH, 1014.0);
        let m = Container::new(Environment {
            water_density: rho,
            ..Default::default()
        })
        .unwrap();
        // M by hand from container.m's prime masses (order u, v, p, r).
        let k = 0.5 * rho * l * l * l;
        let (mp, mx, my) = (0.00792, 0.000238, 0.007049);
        let (m32, m42) = (-my * 0.0313, my * 0.05);
        let mut m_dim = Matrix4::zeros();
        m_dim[(0, 0)] = k * (mp + mx);
        m_dim[(1, 1)] = k * (mp + my);
        m_dim[(1, 2)] = k * l * m32;
        m_dim[(2, 1)] = k * l * m32;
        m_dim[(1, 3)] = k * l * m42;
        m_dim[(3, 1)] = k * l * m42;
        m_dim[(2, 2)] = k * l * l * (0.0000176 + 0.0000034);
        m_dim[(3, 3)] = k * l * l * (0.000456 + 0.000419);
        assert_relative_eq!(m.mass_matrix(), m_dim, max_relative = 1e-12);
        // The prime mass made dimensional is the displaced mass ρ∇, ∇ = 21 222 m³.
        assert_relative_eq!(k * mp, rho * 21222.0, max_relative = 1e-4);
        let lin = LinearContainer::new(7.0)
            .unwrap()
            .with_water_density(rho)
            .unwrap();
        for _ in 0..20 {
            let mut x = straight(rng.uniform(4.0, 9.0), rng.uniform(4.0, 10.0));
            for (i, a) in [
                (2, 0.05),
                (3, 3.0),
                (5, 0.5),
                (6, 0.01),
                (7, 0.01),
                (8, 0.1),
            ] {
                x[i] = rng.uniform(-a, a);
            }
            let u = Vector2::new(rng.uniform(-0.2, 0.2), rng.uniform(4.0, 10.0));
            let f = Vector4::new(
                rng.uniform(-1e5, 1e5),
                rng.uniform(-1e5, 1e5),
                rng.uniform(-1e6, 1e6),
                rng.uniform(-1e7, 1e7),
            );
            check_forced(&m, &x, &u, [4, 5, 6, 7], [0, 1, 3, 5], &m_dim, &f);
            // The same as the equivalent prime force inside the equations: Y' += Y/(½ρU²L²).
            let uu = m.speed(&x);
            let free = m.derivative(0.0, &x, &u).unwrap();
            let w = Vector6::new(0.0, f.y, 0.0, 0.0, 0.0, 0.0);
            let forced = m.derivative_forced(0.0, &x, &u, &w).unwrap();
            let y_prime = f.y / (0.5 * rho * uu * uu * l * l);
            let s = m.mass_matrix_prime().try_inverse().unwrap() * Vector3::new(y_prime, 0.0, 0.0);
            let scale = uu * uu / l;
            assert_relative_eq!(forced[5] - free[5], s[0] * scale, max_relative = 1e-8);
            assert_relative_eq!(forced[6] - free[6], s[1] * scale / l, max_relative = 1e-8);
            // The linear model: the same inertia in the order [v, r, p] (Lcontainer.m's M' is
            // container.m's to its four digits).
            let perm = [1, 3, 2];
            let m_lin = Matrix3::from_fn(|i, j| m_dim[(perm[i], perm[j])]);
            assert_relative_eq!(lin.mass_matrix(), m_lin, max_relative = 2e-3);
            let mut xl = SVector::<f64, 9>::zeros();
            xl.fixed_rows_mut::<9>(0).copy_from(&x.fixed_rows::<9>(0));
            let fl = Vector3::new(f.y, f.w, f.z);
            let m_lin = lin.mass_matrix();
            check_forced(
                &lin,
                &xl,
                &Vector1::new(u.x),
                [5, 7, 6],
                [1, 5, 3],
                &m_lin,
                &fl,
            );
        }
        // The unforced derivatives do not depend on ρ.
        let x = straight(7.0, 8.0);
        let a = ship().derivative(0.0, &x, &Vector2::new(0.1, 8.0)).unwrap();
        let b = m.derivative(0.0, &x, &Vector2::new(0.1, 8.0)).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn linear_model_water_density_is_checked_and_cast() {
        use crate::model::Cast;
        let l = LinearContainer::new(7.0).unwrap();
        assert_eq!(l.water_density(), 1025.0);
        for rho in [0.0, -1.0, f64::NAN, 1e6] {
            assert!(l.clone().with_water_density(rho).is_err());
        }
        assert!(matches!(
            l.clone().with_water_density(f64::NAN),
            Err(Error::NonFinite { name: "rho" })
        ));
        let l = l.with_water_density(1000.0).unwrap();
        let l32: LinearContainer<f32> = l.cast().unwrap();
        assert_eq!(l32.water_density(), 1000.0);
        let unforced = LinearContainer::new(7.0).unwrap();
        let mut x = SVector::<f64, 9>::zeros();
        x[4] = 7.0;
        x[5] = 0.3;
        assert_eq!(
            l.derivative(0.0, &x, &Vector1::new(0.1)).unwrap(),
            unforced.derivative(0.0, &x, &Vector1::new(0.1)).unwrap()
        );
    }

    #[test]
    fn runs_in_f32() {
        let m = Container::<f32>::new(Environment::default()).unwrap();
        let mut x = SVector::<f32, 10>::zeros();
        x[4] = 7.0;
        x[5] = 0.2;
        x[7] = 0.003;
        x[9] = 8.0;
        let f = m.derivative(0.0, &x, &Vector2::new(0.1, 8.0)).unwrap();
        assert!(f.iter().all(|v| v.is_finite()));
    }
}

//! The Mariner-class cargo ship: a 160.93 m single-screw, single-rudder ship whose nonlinear
//! surge–sway–yaw maneuvering model was identified by planar-motion-mechanism tests (M. S.
//! Chislett and J. Strøm-Tejsen, "Planar motion mechanism tests and full-scale steering and
//! maneuvering predictions for a Mariner class vessel", Technical Report Hy-5, Hydro- and
//! Aerodynamics Laboratory, Lyngby, Denmark, 1965; MSS `CRAFT/SHIP/models/mariner.m` by T. Lauvdal
//! 1994, revised 2001–2024; nominal speed 15 kn = 7.7175 m/s).
//!
//! The hydrodynamic forces are third-order Taylor expansions (Abkowitz form) in the
//! non-dimensional ("prime", `½ρL²U²` for forces, `½ρL³U²` for moments, `½ρL³` for masses)
//! perturbation variables
//!
//! ```text
//! u' = (u − U₀)/U,   v' = v/U,   r' = r L/U,   U = √(u² + v²)
//! ```
//!
//! and the equations of motion are, in dimensional form (m/s², rad/s²),
//!
//! ```text
//! u̇ = (U²/L) X'(u', v', r', δ') / m'₁₁
//! [v̇; L ṙ] = (U²/L) [m'₂₂ m'₂₃; m'₃₂ m'₃₃]⁻¹ [Y'(u', v', r', δ'); N'(u', v', r', δ')]
//! ẋ = u cos ψ − v sin ψ,   ẏ = u sin ψ + v cos ψ,   ψ̇ = r
//! δ̇ = sat((sat(δ_c, δ_max) − δ)/T_δ, δ̇_max)
//! ```
//!
//! with `m'₁₁ = m' − X'_u̇`, `m'₂₂ = m' − Y'_v̇`, `m'₂₃ = m' x'_G − Y'_ṙ`, `m'₃₂ = m' x'_G − N'_v̇`,
//! `m'₃₃ = I'_z − N'_ṙ`; `δ_max = 40°`, `δ̇_max = 5°/s`, `T_δ = 1 s` (MSS). Because every term
//! scales with `½ρ`, the accelerations do not depend on the water density: the model needs no
//! [`Environment`](crate::Environment). It has no current or depth effects (the source has none).
//!
//! ## State layout and the map to MSS
//! The state is dimensional SI, `x = [x, y, ψ, u, v, r, δ]` (m, m, rad, m/s, m/s, rad/s, rad), with
//! `u` the **total** surge speed; the input is the commanded rudder angle `δ_c` (rad). MSS's
//! `mariner(x, ui, U0)` uses `x_MSS = [Δu, v, r, x, y, ψ, δ_MSS]` with the perturbation
//! `Δu = u − U₀` and an internal rudder angle of the opposite sign: it sets `δ_c,MSS = −ui`. So
//!
//! ```text
//! x = [x_MSS(4), x_MSS(5), x_MSS(6), U₀ + x_MSS(1), x_MSS(2), x_MSS(3), −x_MSS(7)],   δ_c = ui
//! ```
//!
//! and a positive rudder angle `δ` turns the ship to starboard (`r > 0`), as a positive `ui` does
//! in MSS. The hydrodynamic expansions of Chislett & Strøm-Tejsen are evaluated with their own
//! sign, `δ' = −δ`.
//!
//! ## Differences from MSS (deliberate)
//! * The rudder state has the sign of the command (see above): MSS's state `x(7)` is `−δ`.
//! * A state with `U = √(u² + v²) = 0` (the prime system is undefined) is reported as
//!   [`Error::OutOfRange`] instead of producing NaN.
//!
//! ## External force (not in MSS)
//! [`Model::derivative_forced`] takes `w = [X, Y, Z, K, M, N]` (N, N·m in `{b}` about the CO);
//! its `X`, `Y`, `N` enter the prime equations above as `X' += X/(½ρU²L²)`,
//! `Y' += Y/(½ρU²L²)`, `N' += N/(½ρU²L³)`, that is
//!
//! ```text
//! M Δν̇ = [X, Y, N],   M = ½ρL³ [m'₁₁ 0 0; 0 m'₂₂ L m'₂₃; 0 L m'₃₂ L² m'₃₃]   (kg, kg·m, kg·m²)
//! ```
//!
//! (the prime masses made dimensional with `½ρL³`, `½ρL⁴`, `½ρL⁵`). This needs a water density:
//! `ρ = 1025 kg/m³` unless set with [`Mariner::with_water_density`]. `Z`, `K` and `M` have no
//! degree of freedom to act on and are refused ([`Error::Unsupported`]).

use nalgebra::{Matrix2, Matrix3, SVector, Vector3, Vector6};

use super::rudder::{RudderServo, positive};
use crate::error::{Error, Result, check_finite};
use crate::model::Model;
use crate::model::Signature;
use crate::model::planar;
use crate::real::{Real, cst, to_f64};

/// Names of the seven states `[x, y, ψ, u, v, r, δ]`, in order.
pub const STATE_NAMES: [&str; 7] = ["x", "y", "psi", "u", "v", "r", "delta"];
/// Name of the single input: the commanded rudder angle `δ_c` (rad).
pub const INPUT_NAMES: [&str; 1] = ["delta_c"];

/// Names, units and roles of the Mariner: `x = [x, y, ψ, u, v, r, δ]` (`u` the surge perturbation from `U₀`), `u = [δ_c]` (rad, ±40°).
pub const SIGNATURE: Signature = Signature::plain(
    "mariner",
    &planar::SURGE_SWAY_YAW_RUDDER,
    &[planar::rudder_command(40.0, 1)],
    3,
);
/// The MSS default nominal speed `U₀` = 15 kn = 7.7175 m/s (mariner.m).
pub const NOMINAL_SPEED: f64 = 7.7175;
/// The length between perpendiculars `L` = 160.93 m (mariner.m; Chislett & Strøm-Tejsen 1965).
pub const LENGTH: f64 = 160.93;

/// The Mariner-class cargo ship (MSS `mariner`, Chislett & Strøm-Tejsen 1965), 3 DOF with a
/// rate-limited rudder servo: `Model<T, 7, 1>`.
///
/// State `x = [x, y, ψ, u, v, r, δ]` (m, m, rad, m/s, m/s, rad/s, rad) with `u` the total surge
/// speed; input `[δ_c]` (rad). See the [module documentation](self) for the equations, the map
/// to MSS's perturbation state and the deliberate differences.
///
/// # Example
/// ```
/// use marine_core::models::mariner::Mariner;
/// use marine_core::model::Model;
/// use nalgebra::{SVector, Vector1};
///
/// let ship = Mariner::new(7.7175).unwrap();
/// let x = SVector::<f64, 7>::from_column_slice(&[0.0, 0.0, 0.0, 7.7175, 0.0, 0.0, 0.0]);
/// let xdot = ship.derivative(0.0, &x, &Vector1::new(0.2)).unwrap();
/// approx::assert_relative_eq!(xdot[0], 7.7175);       // ẋ = u on a northerly heading
/// approx::assert_relative_eq!(xdot[6], 5f64.to_radians()); // the rudder moves at 5°/s
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Mariner<T: Real = f64> {
    /// Nominal speed `U₀` (m/s), the expansion point of the surge force.
    u0: T,
    /// Length `L` (m) and `1/L`.
    length: T,
    inv_length: T,
    /// The rudder servo: 40°, 5°/s, 1 s (mariner.m).
    rudder: RudderServo<T>,
    /// Non-dimensional mass matrix `[m'₁₁ 0 0; 0 m'₂₂ m'₂₃; 0 m'₃₂ m'₃₃]`.
    m_prime: Matrix3<T>,
    /// `1/m'₁₁` and the inverse of the sway–yaw block.
    inv_m11: T,
    inv_m_sy: Matrix2<T>,
    /// Hydrodynamic derivatives (×10⁻⁵ in the source), in the order of [`Coefficients`].
    k: Coefficients<T>,
    /// Water density `ρ` (kg/m³) and the inverse of the dimensional inertia `M` (module
    /// documentation) for an external force.
    rho: T,
    m_dim_inv: Matrix3<T>,
}

/// The non-dimensional hydrodynamic derivatives of Chislett & Strøm-Tejsen (1965) as listed in
/// MSS mariner.m (all ×10⁻⁵ there).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Coefficients<T: Real> {
    xu: T,
    xuu: T,
    xuuu: T,
    xvv: T,
    xrr: T,
    xdd: T,
    xudd: T,
    xrv: T,
    xvd: T,
    xuvd: T,
    yv: T,
    yr: T,
    yvvv: T,
    yvvr: T,
    yvu: T,
    yru: T,
    yd: T,
    yddd: T,
    yud: T,
    yuud: T,
    yvdd: T,
    yvvd: T,
    y0: T,
    y0u: T,
    y0uu: T,
    nv: T,
    nr: T,
    nvvv: T,
    nvvr: T,
    nvu: T,
    nru: T,
    nd: T,
    nddd: T,
    nud: T,
    nuud: T,
    nvdd: T,
    nvvd: T,
    n0: T,
    n0u: T,
    n0uu: T,
}

impl<T: Real> Mariner<T> {
    /// Builds the model for the nominal speed `u0` (m/s; MSS default [`NOMINAL_SPEED`] =
    /// 7.7175 m/s = 15 kn, the speed of the PMM tests), computing the mass matrix and its inverse
    /// once.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] / [`Error::NonFinite`] unless `u0` is finite and `> 0`.
    pub fn new(u0: T) -> Result<Self> {
        let u0 = positive("u0", u0)?;
        let c = |x: f64| cst::<T>(x);
        let e = |x: f64| cst::<T>(x * 1e-5);
        // Masses and moments of inertia (mariner.m, "replaced with correct values" 2001).
        let m = e(798.0);
        let iz = e(39.2);
        let xg = c(-0.023);
        let (xudot, yvdot, yrdot, nvdot, nrdot) =
            (e(-42.0), e(-748.0), e(-9.354), e(4.646), e(-43.8));
        let m11 = m - xudot;
        let m22 = m - yvdot;
        let m23 = m * xg - yrdot;
        let m32 = m * xg - nvdot;
        let m33 = iz - nrdot;
        let m_sy = Matrix2::new(m22, m23, m32, m33);
        let inv_m_sy = m_sy
            .try_inverse()
            .ok_or(Error::NotPositiveDefinite { name: "M" })?;
        let z = T::zero();
        let k = Coefficients {
            xu: e(-184.0),
            xuu: e(-110.0),
            xuuu: e(-215.0),
            xvv: e(-899.0),
            xrr: e(18.0),
            xdd: e(-95.0),
            xudd: e(-190.0),
            xrv: e(798.0),
            xvd: e(93.0),
            xuvd: e(93.0),
            yv: e(-1160.0),
            yr: e(-499.0),
            yvvv: e(-8078.0),
            yvvr: e(15356.0),
            yvu: e(-1160.0),
            yru: e(-499.0),
            yd: e(278.0),
            yddd: e(-90.0),
            yud: e(556.0),
            yuud: e(278.0),
            yvdd: e(-4.0),
            yvvd: e(1190.0),
            y0: e(-4.0),
            y0u: e(-8.0),
            y0uu: e(-4.0),
            nv: e(-264.0),
            nr: e(-166.0),
            nvvv: e(1636.0),
            nvvr: e(-5483.0),
            nvu: e(-264.0),
            nru: e(-166.0),
            nd: e(-139.0),
            nddd: e(45.0),
            nud: e(-278.0),
            nuud: e(-139.0),
            nvdd: e(13.0),
            nvvd: e(-489.0),
            n0: e(3.0),
            n0u: e(6.0),
            n0uu: e(3.0),
        };
        let length = c(LENGTH);
        Self {
            u0,
            length,
            inv_length: T::one() / length,
            rudder: RudderServo {
                max_angle: c(40.0) * T::pi() / c(180.0),
                max_rate: c(5.0) * T::pi() / c(180.0),
                time_constant: T::one(),
            },
            m_prime: Matrix3::new(m11, z, z, z, m22, m23, z, m32, m33),
            inv_m11: T::one() / m11,
            inv_m_sy,
            k,
            rho: T::one(),
            m_dim_inv: Matrix3::zeros(),
        }
        .with_water_density(planar::default_water_density())
    }

    planar::water_density_builder!("Mariner", mass_matrix, Matrix3<T>);

    /// The dimensional inertia `M = ½ρL³ [m'₁₁ 0 0; 0 m'₂₂ L m'₂₃; 0 L m'₃₂ L² m'₃₃]` (kg, kg·m,
    /// kg·m²) in the order `[u, v, r]`, with which an external force `[X, Y, N]` accelerates
    /// the ship: `M Δν̇ = [X, Y, N]` (module documentation).
    pub fn mass_matrix(&self) -> Matrix3<T> {
        planar::prime_mass_dimensional(&self.m_prime, self.rho, self.length, [false, false, true])
    }

    /// The nominal speed `U₀` (m/s).
    pub fn nominal_speed(&self) -> T {
        self.u0
    }

    /// The ship length `L` = 160.93 m.
    pub fn length(&self) -> T {
        self.length
    }

    planar::rudder_accessors!(
        "The rudder servo (40°, 5°/s, `T_δ` = 1 s; MSS mariner.m, where 40° replaced the \
         original 30° in 2003 to allow the IMO 35° turning circle).",
        " = 40°",
        " = 5°/s"
    );

    /// The non-dimensional (prime) mass matrix `[m'₁₁ 0 0; 0 m'₂₂ m'₂₃; 0 m'₃₂ m'₃₃]`, in units of
    /// `½ρL³` (mass), `½ρL⁴` (mass·length) and `½ρL⁵` (inertia); not symmetric (`m'₂₃ ≠ m'₃₂`).
    pub fn mass_matrix_prime(&self) -> &Matrix3<T> {
        &self.m_prime
    }

    /// The speed `U = √(u² + v²)` (m/s) of the state `x`.
    pub fn speed(&self, x: &SVector<T, 7>) -> T {
        planar::speed(x[3], x[4])
    }

    /// The body acceleration `[u̇, v̇, ṙ]` (m/s², m/s², rad/s²) for the velocity `ν = [u, v, r]`
    /// (m/s, m/s, rad/s; `u` total) and the actual rudder angle `δ` (rad).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite argument; [`Error::OutOfRange`] if `U = 0`.
    pub fn acceleration(&self, nu: &Vector3<T>, delta: T) -> Result<Vector3<T>> {
        check_finite("nu", nu.iter())?;
        check_finite("delta", core::iter::once(&delta))?;
        let uu = (nu[0] * nu[0] + nu[1] * nu[1]).sqrt();
        if uu <= T::zero() {
            return Err(Error::OutOfRange {
                name: "U",
                value: to_f64(uu),
                expected: "> 0 (the prime system is normalised by the speed)",
            });
        }
        let k = &self.k;
        let inv_u = T::one() / uu;
        let u = (nu[0] - self.u0) * inv_u;
        let v = nu[1] * inv_u;
        let r = nu[2] * self.length * inv_u;
        let d = -delta; // Chislett & Strøm-Tejsen's sign
        let (u2, v2, r2, d2) = (u * u, v * v, r * r, d * d);
        let x = k.xu * u
            + k.xuu * u2
            + k.xuuu * u2 * u
            + k.xvv * v2
            + k.xrr * r2
            + k.xrv * r * v
            + k.xdd * d2
            + k.xudd * u * d2
            + k.xvd * v * d
            + k.xuvd * u * v * d;
        let y = k.yv * v
            + k.yr * r
            + k.yvvv * v2 * v
            + k.yvvr * v2 * r
            + k.yvu * v * u
            + k.yru * r * u
            + k.yd * d
            + k.yddd * d2 * d
            + k.yud * u * d
            + k.yuud * u2 * d
            + k.yvdd * v * d2
            + k.yvvd * v2 * d
            + (k.y0 + k.y0u * u + k.y0uu * u2);
        let n = k.nv * v
            + k.nr * r
            + k.nvvv * v2 * v
            + k.nvvr * v2 * r
            + k.nvu * v * u
            + k.nru * r * u
            + k.nd * d
            + k.nddd * d2 * d
            + k.nud * u * d
            + k.nuud * u2 * d
            + k.nvdd * v * d2
            + k.nvvd * v2 * d
            + (k.n0 + k.n0u * u + k.n0uu * u2);
        let scale = uu * uu * self.inv_length; // U²/L
        let sy = self.inv_m_sy * nalgebra::Vector2::new(y, n);
        let a = Vector3::new(
            x * scale * self.inv_m11,
            sy[0] * scale,
            sy[1] * scale * self.inv_length,
        );
        check_finite("nu_dot", a.iter())?;
        Ok(a)
    }
}

impl<T: Real> Model<T, 7, 1> for Mariner<T> {
    /// `ẋ = [u cos ψ − v sin ψ, u sin ψ + v cos ψ, r, u̇, v̇, ṙ, δ̇]` for
    /// `x = [x, y, ψ, u, v, r, δ]` and `u = [δ_c]`.
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::OutOfRange`] if `u = v = 0`.
    fn derivative(&self, _t: T, x: &SVector<T, 7>, u: &SVector<T, 1>) -> Result<SVector<T, 7>> {
        planar::check_state_and_input!(x, u);
        let e = planar::planar_position_rate(x[2], x[3], x[4], x[5]);
        let a = self.acceleration(&Vector3::new(x[3], x[4], x[5]), x[6])?;
        let rate = self.rudder.rate(x[6], u[0]);
        Ok(SVector::<T, 7>::from([
            e[0], e[1], e[2], a[0], a[1], a[2], rate,
        ]))
    }

    /// `ẋ` under the external force `w`: `[u̇, v̇, ṙ]` gain `M⁻¹ [X, Y, N]` (module
    /// documentation).
    ///
    /// # Errors
    /// As [`Model::derivative`]; [`Error::Unsupported`] for a non-zero `Z`, `K` or `M`;
    /// [`Error::NonFinite`] for a non-finite `X`, `Y` or `N`.
    fn derivative_forced(
        &self,
        t: T,
        x: &SVector<T, 7>,
        u: &SVector<T, 1>,
        w: &Vector6<T>,
    ) -> Result<SVector<T, 7>> {
        let f = planar::horizontal_force(w)?;
        let mut xdot = self.derivative(t, x, u)?;
        planar::add_acceleration(&mut xdot, [3, 4, 5], &self.m_dim_inv, &f)?;
        Ok(xdot)
    }

    fn position_rate(&self, _t: T, x: &SVector<T, 7>, _u: &SVector<T, 1>) -> Result<SVector<T, 7>> {
        planar::checked_position_rate(x)
    }

    fn position_len(&self) -> usize {
        3
    }

    fn signature(&self) -> Signature {
        SIGNATURE
    }
}

planar::cast_at_speed_and_density!(
    Mariner,
    "The Mariner on another scalar: [`Mariner::new`] at the cast nominal speed `U₀` (m/s) with \
     the cast water density (kg/m³); no environment, no current (`E = 0`)."
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrators::FixedStep;
    use crate::simulation::{simulate, step};
    use approx::assert_relative_eq;
    use nalgebra::Vector1;

    fn input(delta_c: f64) -> Vector1<f64> {
        Vector1::new(delta_c)
    }

    fn ship() -> Mariner<f64> {
        Mariner::new(NOMINAL_SPEED).unwrap()
    }

    fn state(u: f64, v: f64, r: f64, delta: f64) -> SVector<f64, 7> {
        SVector::<f64, 7>::from_column_slice(&[10.0, -5.0, 0.3, u, v, r, delta])
    }

    #[test]
    fn straight_run_at_nominal_speed() {
        let m = ship();
        let f = m
            .derivative(0.0, &state(NOMINAL_SPEED, 0.0, 0.0, 0.0), &input(0.0))
            .unwrap();
        // X' = 0 at u' = v' = r' = δ = 0: no surge acceleration.
        assert_eq!(f[3], 0.0);
        // Sway and yaw see only the propeller asymmetry Y'₀ = −4e-5, N'₀ = 3e-5.
        let scale = NOMINAL_SPEED * NOMINAL_SPEED / LENGTH;
        let (y0, n0) = (-4e-5, 3e-5);
        let mp = m.mass_matrix_prime();
        let det = mp[(1, 1)] * mp[(2, 2)] - mp[(1, 2)] * mp[(2, 1)];
        assert_relative_eq!(
            f[4],
            (mp[(2, 2)] * y0 - mp[(1, 2)] * n0) / det * scale,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            f[5],
            (-mp[(2, 1)] * y0 + mp[(1, 1)] * n0) / det * scale / LENGTH,
            max_relative = 1e-12
        );
        assert_relative_eq!(f[0], NOMINAL_SPEED * 0.3f64.cos());
        assert_relative_eq!(f[1], NOMINAL_SPEED * 0.3f64.sin());
        assert_eq!(f[6], 0.0);
    }

    #[test]
    fn rudder_limits_are_honoured() {
        let m = ship();
        assert_relative_eq!(m.max_rudder_angle(), 40f64.to_radians());
        assert_relative_eq!(m.max_rudder_rate(), 5f64.to_radians());
        let x = state(7.0, 0.1, 0.001, 0.0);
        // Rate limit.
        let f = m.derivative(0.0, &x, &input(1.0)).unwrap();
        assert_relative_eq!(f[6], 5f64.to_radians());
        // Small error: first order with T = 1 s.
        let f = m.derivative(0.0, &x, &input(0.05)).unwrap();
        assert_relative_eq!(f[6], 0.05);
        // Angle limit: the rudder settles at 40° for a 60° command.
        let mut xk = x;
        for k in 0..4000 {
            xk = step(
                &m,
                FixedStep::Rk4,
                0.05 * k as f64,
                0.05,
                &xk,
                &input(60f64.to_radians()),
            )
            .unwrap();
            assert!(xk[6] <= 40f64.to_radians() + 1e-12);
        }
        assert_relative_eq!(xk[6], 40f64.to_radians(), epsilon = 1e-9);
        let mut xk = x;
        let mut prev = xk[6];
        for k in 0..200 {
            xk = step(&m, FixedStep::Rk4, 0.05 * k as f64, 0.05, &xk, &input(-1.0)).unwrap();
            assert!(prev - xk[6] <= 5f64.to_radians() * 0.05 * (1.0 + 1e-12));
            prev = xk[6];
        }
    }

    #[test]
    fn positive_rudder_turns_to_starboard() {
        let m = ship();
        let x0 = state(NOMINAL_SPEED, 0.0, 0.0, 0.0);
        let inputs = [input(35f64.to_radians()); 2000];
        let mut out = [SVector::<f64, 7>::zeros(); 2001];
        simulate(&m, FixedStep::Rk4, 0.0, 0.05, &x0, &inputs, &mut out).unwrap();
        let xf = out[2000];
        assert!(xf[5] > 0.0);
        assert!(xf[3] < NOMINAL_SPEED, "the ship slows down in the turn");
    }

    #[test]
    fn bad_input_is_reported() {
        assert!(matches!(
            Mariner::new(0.0),
            Err(Error::OutOfRange { name: "u0", .. })
        ));
        assert!(matches!(
            Mariner::new(f64::NAN),
            Err(Error::NonFinite { name: "u0" })
        ));
        let m = ship();
        assert!(matches!(
            m.derivative(0.0, &state(0.0, 0.0, 0.0, 0.0), &input(0.0)),
            Err(Error::OutOfRange { name: "U", .. })
        ));
        assert!(
            m.derivative(0.0, &state(f64::NAN, 0.0, 0.0, 0.0), &input(0.0))
                .is_err()
        );
        assert!(
            m.derivative(0.0, &state(7.0, 0.0, 0.0, 0.0), &input(f64::INFINITY))
                .is_err()
        );
        assert!(RudderServo::<f64>::from_degrees(-1.0, 1.0, 1.0).is_err());
    }

    #[test]
    fn external_force_through_the_dimensional_prime_inertia() {
        use crate::model::planar::testing::check_forced;
        use crate::model::testing::Rng;
        let mut rng = Rng::new(0x3a7);
        for rho in [1025.0, 1000.0] {
            let m = ship().with_water_density(rho).unwrap();
            assert_eq!(m.water_density(), rho);
            // M = ½ρL³ [m'₁₁ 0 0; 0 m'₂₂ L m'₂₃; 0 L m'₃₂ L² m'₃₃], by hand from mariner.m.
            let (l, e) = (LENGTH, 1e-5);
            let k = 0.5 * rho * l * l * l;
            let (mp, xg) = (798.0 * e, -0.023);
            let m_dim = Matrix3::new(
                k * (mp + 42.0 * e),
                0.0,
                0.0,
                0.0,
                k * (mp + 748.0 * e),
                k * l * (mp * xg + 9.354 * e),
                0.0,
                k * l * (mp * xg - 4.646 * e),
                k * l * l * (39.2 * e + 43.8 * e),
            );
            assert_relative_eq!(m.mass_matrix(), m_dim, max_relative = 1e-12);
            for _ in 0..20 {
                let x = SVector::<f64, 7>::from_fn(|i, _| match i {
                    3 => rng.uniform(3.0, 9.0),
                    4 => rng.uniform(-1.0, 1.0),
                    5 => rng.uniform(-0.02, 0.02),
                    6 => rng.uniform(-0.5, 0.5),
                    _ => rng.uniform(-100.0, 100.0),
                });
                let f = Vector3::new(
                    rng.uniform(-1e5, 1e5),
                    rng.uniform(-1e5, 1e5),
                    rng.uniform(-1e7, 1e7),
                );
                let u = input(rng.uniform(-0.5, 0.5));
                check_forced(&m, &x, &u, [3, 4, 5], [0, 1, 5], &m_dim, &f);
                // The same as the equivalent prime force inside the equations: with U²/L and
                // the prime inverse, Δu̇ = (U²/L) X'/m'₁₁ for X' = X/(½ρU²L²).
                let uu = m.speed(&x);
                let free = m.derivative(0.0, &x, &u).unwrap();
                let w = Vector6::new(f.x, 0.0, 0.0, 0.0, 0.0, 0.0);
                let forced = m.derivative_forced(0.0, &x, &u, &w).unwrap();
                let x_prime = f.x / (0.5 * rho * uu * uu * l * l);
                let du = uu * uu / l * x_prime / m.mass_matrix_prime()[(0, 0)];
                assert_relative_eq!(forced[3] - free[3], du, max_relative = 1e-8);
            }
        }
        // The unforced derivative does not depend on ρ.
        let x = state(7.0, 0.3, 0.004, 0.1);
        let a = ship().derivative(0.0, &x, &input(0.2)).unwrap();
        let b = ship()
            .with_water_density(1000.0)
            .unwrap()
            .derivative(0.0, &x, &input(0.2))
            .unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn water_density_is_checked_and_cast() {
        use crate::model::Cast;
        for rho in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(ship().with_water_density(rho).is_err());
        }
        assert!(matches!(
            ship().with_water_density(-1.0),
            Err(Error::OutOfRange { name: "rho", .. })
        ));
        assert_eq!(ship().water_density(), 1025.0);
        let m = ship().with_water_density(1010.0).unwrap();
        let m32: Mariner<f32> = m.cast().unwrap();
        assert_eq!(m32.water_density(), 1010.0);
        let back: Mariner<f64> = m32.cast().unwrap();
        assert_eq!(back.water_density(), 1010.0);
    }

    #[test]
    fn runs_in_f32() {
        let m = Mariner::<f32>::new(7.7175).unwrap();
        let x = SVector::<f32, 7>::from_column_slice(&[0.0, 0.0, 0.3, 7.0, 0.1, 0.002, 0.1]);
        let f32d = m.derivative(0.0, &x, &Vector1::new(0.2)).unwrap();
        let x64 = state(7.0, 0.1, 0.002, 0.1);
        let m64 = ship();
        let mut x64b = x64;
        x64b[0] = 0.0;
        x64b[1] = 0.0;
        let f64d = m64.derivative(0.0, &x64b, &input(0.2)).unwrap();
        for i in 0..7 {
            assert!((f64::from(f32d[i]) - f64d[i]).abs() <= 1e-5 * (1.0 + f64d[i].abs()));
        }
    }
}

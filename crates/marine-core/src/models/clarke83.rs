//! Linear maneuvering model of a ship from its main dimensions by the regression formulas of
//! Clarke, Gedling & Hine (1983), "The application of manoeuvring criteria in hull design using
//! linear theory", *Trans. RINA* 125:45–68 (MSS `CRAFT/SHIP/models/clarke83.m`, MSS commit
//! 736a3d1; the prime-to-SI scaling as in Fossen 2021, Appendix D, cited by clarke83.m).
//!
//! ```text
//! M ν̇ + N(U) ν = τ,    N(U) = N₀ + U N₁,    U = √(u² + v²)
//! (m − X_u̇) u̇ − X_u u                           = X
//! (m − Y_v̇) v̇ + (m x_g − Y_ṙ) ṙ − Y_v v − Y_r r = Y
//! (m x_g − N_v̇) v̇ + (I_z − N_ṙ) ṙ − N_v v − N_r r = N
//! ```
//!
//! The sway–yaw derivatives (prime system, `S = π (T/L)²`) are Clarke's regressions
//!
//! ```text
//! Y'_v̇ = −S (1 + 0.16 C_b B/T − 5.1 (B/L)²)      Y'_v = −S (1 + 0.4 C_b B/T)
//! Y'_ṙ = −S (0.67 B/L − 0.0033 (B/T)²)           Y'_r = −S (−1/2 + 2.2 B/L − 0.08 B/T)
//! N'_v̇ = −S (1.1 B/L − 0.041 B/T)                N'_v = −S (1/2 + 2.4 T/L)
//! N'_ṙ = −S (1/12 + 0.017 C_b B/T − 0.33 B/L)    N'_r = −S (1/4 + 0.039 B/T − 0.56 B/L)
//! ```
//!
//! made dimensional with `½ρL³` (`Y_v̇`), `½ρL⁴` (`Y_ṙ`, `N_v̇`), `½ρL⁵` (`N_ṙ`), `½ρL²U` (`Y_v`),
//! `½ρL³U` (`Y_r`, `N_v`) and `½ρL⁴U` (`N_r`). Surge: `X_u̇ = −A₁₁` by Söding's formula
//! ([`added_mass_surge()`]) and `X_u = −(m − X_u̇)/T_surge` (MSS; default `T_surge = L` read as
//! seconds). Rigid body: `m = ρ C_b L B T`, `I_z = m R₆₆² + m x_g²` (about the CO). `N(U)` holds the
//! linear damping and the linearised Coriolis terms, so the sway–yaw part scales with `U`.
//!
//! ## The rudder (not in Clarke et al. or MSS)
//! Clarke's regressions give no rudder derivatives, so the state-space form [`Clarke83`] adds a
//! rudder of area `A_R` (m²) with lift slope `C_Lδ` (1/rad) at `x_R` (m, negative aft):
//! `τ_δ = ½ρ U² A_R C_Lδ δ [0, −1, −x_R]` — a positive rudder angle `δ` turns the ship to
//! starboard (`r > 0`), the convention of [`mariner`](super::mariner). [`Rudder::estimate`] gives
//! the Det Norske Veritas minimum area `A_R = (L T/100)(1 + 25 (B/L)²)` and Prandtl's lifting-line
//! slope `C_Lδ = 2πΛ/(Λ + 2)`; pass measured values where they are known.
//!
//! ## Differences from MSS (deliberate)
//! * MSS adds 0.001 m/s to `U` before scaling ("avoid singularity for U = 0"); the dimensional
//!   `N(U)` has no singularity, so here `U` is used as it is (the sway–yaw damping differs by
//!   `0.001/U` relative).
//! * The water density comes from the [`Environment`] (MSS: 1025 kg/m³ hard-coded), and the
//!   current enters through `ν_r = ν − ν_c` with `ν̇_c = [r v_c,y, −r v_c,x, 0]` (MSS has none).

use nalgebra::{Matrix3, SVector, Vector2, Vector3};

use crate::Environment;
use crate::error::{Error, Result};
use crate::hydrodynamics::added_mass_surge;
use crate::model::Model;
use crate::model::planar;
use crate::model::{InputSpec, Role, Signature};
use crate::real::{Real, cst, to_f64};

/// Names of the six states `[x, y, ψ, u, v, r]` (m, m, rad, m/s, m/s, rad/s), in order.
pub const STATE_NAMES: [&str; 6] = ["x", "y", "psi", "u", "v", "r"];
/// Names of the two inputs: surge force `X` (N) and rudder angle `δ` (rad), in order.
pub const INPUT_NAMES: [&str; 2] = ["X", "delta"];

/// Names, units and roles of the Clarke 1983 ship: `x = [x, y, ψ, u, v, r]`, `u = [X, δ]` (N, rad; the rudder is not saturated).
pub const SIGNATURE: Signature = Signature::plain(
    "clarke83",
    &planar::SURGE_SWAY_YAW,
    &[
        InputSpec::free("X", "N", Role::Force(0)),
        InputSpec::limited(
            "delta",
            "rad",
            Role::Rudder,
            f64::NEG_INFINITY,
            f64::INFINITY,
            1,
        ),
    ],
    3,
);

/// A rudder of area `A_R` (m²), lift slope `C_Lδ = ∂C_L/∂δ` (1/rad) and position `x_R` (m from the
/// CO, negative aft), giving `Y = −½ρU²A_R C_Lδ δ`, `N = x_R Y`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rudder<T: Real = f64> {
    /// Rudder area `A_R` (m²).
    pub area: T,
    /// Lift slope `C_Lδ` (1/rad).
    pub lift_slope: T,
    /// Longitudinal position `x_R` (m), negative aft of the CO.
    pub x: T,
}

impl<T: Real> Rudder<T> {
    /// An estimate for a ship of length `L`, beam `B` and draft `T` (m): the Det Norske Veritas
    /// minimum rudder area `A_R = (L T/100)(1 + 25 (B/L)²)` (m²), Prandtl's lifting-line slope
    /// `C_Lδ = 2πΛ/(Λ + 2)` (1/rad) for the aspect ratio `Λ` (–) and `x_R = −L/2`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] unless `L`, `B`, `T` and `Λ` are finite and `> 0`.
    pub fn estimate(length: T, beam: T, draft: T, aspect_ratio: T) -> Result<Self> {
        let l = positive("L", length)?;
        let b = positive("B", beam)?;
        let t = positive("T", draft)?;
        let a = positive("aspect_ratio", aspect_ratio)?;
        let c = |x: f64| cst::<T>(x);
        Ok(Self {
            area: l * t / c(100.0) * (T::one() + c(25.0) * (b / l) * (b / l)),
            lift_slope: c(2.0) * T::pi() * a / (a + c(2.0)),
            x: -l / c(2.0),
        })
    }
}

/// Main dimensions and mass distribution for [`Clarke83`] (the arguments of MSS
/// `clarke83(U, L, B, T, Cb, R66, xg, T_surge)`), plus the rudder.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clarke83Params<T: Real = f64> {
    /// Length `L` (m).
    pub length: T,
    /// Beam `B` (m).
    pub beam: T,
    /// Draft `T` (m).
    pub draft: T,
    /// Block coefficient `C_b = ∇/(L B T)` (–), in `(0, 1]`.
    pub block_coefficient: T,
    /// Radius of gyration in yaw `R₆₆` (m); about 0.25 L for small vessels, 0.27 L for tankers.
    pub r66: T,
    /// Longitudinal CG position `x_g` (m from the CO).
    pub xg: T,
    /// Surge time constant `T_surge` (s); MSS's default is the number `L`.
    pub t_surge: T,
    /// The rudder.
    pub rudder: Rudder<T>,
}

impl<T: Real> Clarke83Params<T> {
    /// The ship of MSS `SIMclarke83.m`: `L = 100 m`, `B = 20 m`, `T = 10 m`, `C_b = 0.8`,
    /// `R₆₆ = 0.27 L`, `x_g = −3 m`, `T_surge = L`, with the rudder of
    /// [`Rudder::estimate`] for `Λ = 1.5`.
    pub fn mss_example() -> Self {
        let c = |x: f64| cst::<T>(x);
        let (l, b, t) = (c(100.0), c(20.0), c(10.0));
        Self {
            length: l,
            beam: b,
            draft: t,
            block_coefficient: c(0.8),
            r66: c(27.0),
            xg: c(-3.0),
            t_surge: l,
            // Cannot fail: the arguments are positive.
            rudder: Rudder {
                area: l * t / c(100.0) * (T::one() + c(25.0) * (b / l) * (b / l)),
                lift_slope: c(2.0) * T::pi() * c(1.5) / c(3.5),
                x: -l / c(2.0),
            },
        }
    }
}

fn positive<T: Real>(name: &'static str, v: T) -> Result<T> {
    if v.is_finite() && v > T::zero() {
        Ok(v)
    } else {
        Err(Error::OutOfRange {
            name,
            value: to_f64(v),
            expected: "finite and > 0",
        })
    }
}

/// The Clarke (1983) linear maneuvering model in state-space form, `Model<T, 6, 2>`.
///
/// State `x = [x, y, ψ, u, v, r]` (m, m, rad, m/s, m/s, rad/s); input `[X, δ]` (N, rad). The
/// kinematics are exact, `η̇ = R(ψ) ν`; the kinetics `M ν̇_r + N(U_r) ν_r = [X, 0, 0] + τ_δ(U_r)`
/// with `U_r = √(u_r² + v_r²)` (see the [module documentation](self)).
///
/// # Example
/// ```
/// use marine_core::models::clarke83::{Clarke83, Clarke83Params};
/// use marine_core::Environment;
///
/// let ship = Clarke83::new(Clarke83Params::mss_example(), Environment::default()).unwrap();
/// let (m, n) = ship.matrices(5.0); // MSS: [M, N] = clarke83(5, 100, 20, 10, 0.8, 27, -3)
/// assert!(m[(1, 1)] > ship.mass());
/// approx::assert_relative_eq!(n[(1, 1)], 2.0 * ship.matrices(2.5).1[(1, 1)], max_relative = 1e-12);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Clarke83<T: Real = f64> {
    env: Environment<T>,
    params: Clarke83Params<T>,
    mass: T,
    m: Matrix3<T>,
    m_inv: Matrix3<T>,
    /// `N₀` (speed-independent, surge) and `N₁` (per m/s, sway–yaw).
    n0: Matrix3<T>,
    n1: Matrix3<T>,
    /// `M⁻¹N₀`, `M⁻¹N₁`, and `M⁻¹` times the rudder force per `U² δ`.
    m_inv_n0: Matrix3<T>,
    m_inv_n1: Matrix3<T>,
    m_inv_rudder: Vector3<T>,
    vc_n: T,
    vc_e: T,
}

impl<T: Real> Clarke83<T> {
    /// Builds the model: the regressions, the prime-to-SI scaling, `M⁻¹` and the products with
    /// `M⁻¹` are computed once.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a non-positive or non-finite length, beam, draft, radius of
    /// gyration, surge time constant or rudder parameter, a block coefficient outside `(0, 1]`,
    /// a non-finite `x_g` or a rudder position not aft of the CO (`x_R ≥ 0`); as
    /// [`Environment::validate`]; [`Error::NotPositiveDefinite`] if `M` is singular.
    pub fn new(params: Clarke83Params<T>, env: Environment<T>) -> Result<Self> {
        env.validate()?;
        let p = params;
        let l = positive("length", p.length)?;
        let b = positive("beam", p.beam)?;
        let t = positive("draft", p.draft)?;
        let cb = positive("block_coefficient", p.block_coefficient)?;
        if cb > T::one() {
            return Err(Error::OutOfRange {
                name: "block_coefficient",
                value: to_f64(cb),
                expected: "in (0, 1]",
            });
        }
        let r66 = positive("r66", p.r66)?;
        let t_surge = positive("t_surge", p.t_surge)?;
        positive("rudder.area", p.rudder.area)?;
        positive("rudder.lift_slope", p.rudder.lift_slope)?;
        if !(p.rudder.x.is_finite() && p.rudder.x < T::zero()) {
            return Err(Error::OutOfRange {
                name: "rudder.x",
                value: to_f64(p.rudder.x),
                expected: "finite and < 0 (aft of the CO)",
            });
        }
        if !p.xg.is_finite() {
            return Err(Error::NonFinite { name: "xg" });
        }
        let c = |x: f64| cst::<T>(x);
        let rho = env.water_density;
        let xg = p.xg;
        let mass = rho * cb * l * b * t;
        let iz = mass * r66 * r66 + mass * xg * xg;
        let a11 = added_mass_surge(mass, l, &env)?;

        let s = T::pi() * (t / l) * (t / l);
        let (bl, bt, tl) = (b / l, b / t, t / l);
        let yvdot = -s * (T::one() + c(0.16) * cb * bt - c(5.1) * bl * bl);
        let yrdot = -s * (c(0.67) * bl - c(0.0033) * bt * bt);
        let nvdot = -s * (c(1.1) * bl - c(0.041) * bt);
        let nrdot = -s * (c(1.0 / 12.0) + c(0.017) * cb * bt - c(0.33) * bl);
        let yv = -s * (T::one() + c(0.4) * cb * bt);
        let yr = -s * (c(-0.5) + c(2.2) * bl - c(0.08) * bt);
        let nv = -s * (c(0.5) + c(2.4) * tl);
        let nr = -s * (c(0.25) + c(0.039) * bt - c(0.56) * bl);

        let q = c(0.5) * rho;
        let (l2, l3) = (l * l, l * l * l);
        let (l4, l5) = (l3 * l, l3 * l2);
        let m = Matrix3::new(
            mass + a11,
            T::zero(),
            T::zero(),
            T::zero(),
            mass - q * l3 * yvdot,
            mass * xg - q * l4 * yrdot,
            T::zero(),
            mass * xg - q * l4 * nvdot,
            iz - q * l5 * nrdot,
        );
        let mut n0 = Matrix3::zeros();
        n0[(0, 0)] = (mass + a11) / t_surge;
        let n1 = Matrix3::new(
            T::zero(),
            T::zero(),
            T::zero(),
            T::zero(),
            -q * l2 * yv,
            -q * l3 * yr,
            T::zero(),
            -q * l3 * nv,
            -q * l4 * nr,
        );
        let m_inv = m
            .try_inverse()
            .ok_or(Error::NotPositiveDefinite { name: "M" })?;
        let k = q * p.rudder.area * p.rudder.lift_slope;
        let rudder = Vector3::new(T::zero(), -k, -p.rudder.x * k);
        let v = env.current.velocity_ned();
        Ok(Self {
            vc_n: v.x,
            vc_e: v.y,
            env,
            params,
            mass,
            m,
            m_inv,
            n0,
            n1,
            m_inv_n0: m_inv * n0,
            m_inv_n1: m_inv * n1,
            m_inv_rudder: m_inv * rudder,
        })
    }

    /// The parameters the model was built with.
    pub fn params(&self) -> &Clarke83Params<T> {
        &self.params
    }

    /// The environment the model was built with.
    pub fn environment(&self) -> &Environment<T> {
        &self.env
    }

    /// Ship length `L` (m).
    pub fn length(&self) -> T {
        self.params.length
    }

    /// Displaced mass `m = ρ C_b L B T` (kg).
    pub fn mass(&self) -> T {
        self.mass
    }

    /// The constant mass matrix `M = M_RB + M_A` (kg, kg·m, kg·m²); MSS's first output.
    pub fn mass_matrix(&self) -> &Matrix3<T> {
        &self.m
    }

    /// `N(U) = N₀ + U N₁` (kg/s, kg·m/s, kg·m²/s) at the speed `U` (m/s); MSS's second output
    /// (MSS evaluates it at `U + 0.001`).
    pub fn damping_matrix(&self, speed: T) -> Matrix3<T> {
        self.n0 + self.n1 * speed
    }

    /// `(M, N(U))`, MSS `[M, N] = clarke83(U, L, B, T, Cb, R66, xg, T_surge)`.
    pub fn matrices(&self, speed: T) -> (Matrix3<T>, Matrix3<T>) {
        (self.m, self.damping_matrix(speed))
    }

    /// The rudder force and moment `τ_δ = [0, Y_δ, N_δ] δ` (N, N, N·m) at the speed `U` (m/s) for
    /// the rudder angle `δ` (rad).
    pub fn rudder_force(&self, speed: T, delta: T) -> Vector3<T> {
        self.m * self.m_inv_rudder * (speed * speed * delta)
    }

    /// The body acceleration `ν̇ = ν̇_c + M⁻¹([X, 0, 0] + τ_δ(U_r) − N(U_r) ν_r)` (m/s², rad/s²)
    /// at heading `ψ` (rad), `ν = [u, v, r]`, surge force `X` (N) and rudder angle `δ` (rad).
    #[inline]
    pub fn acceleration(&self, psi: T, nu: &Vector3<T>, input: &Vector2<T>) -> Vector3<T> {
        let (s, c) = psi.sin_cos();
        self.acceleration_sc(s, c, nu, input)
    }

    #[inline(always)]
    fn acceleration_sc(&self, s: T, c: T, nu: &Vector3<T>, input: &Vector2<T>) -> Vector3<T> {
        let ucx = c * self.vc_n + s * self.vc_e;
        let ucy = -s * self.vc_n + c * self.vc_e;
        let nu_r = Vector3::new(nu.x - ucx, nu.y - ucy, nu.z);
        let u2 = nu_r.x * nu_r.x + nu_r.y * nu_r.y;
        let speed = u2.sqrt();
        let mut a = self.m_inv.column(0) * input[0] + self.m_inv_rudder * (u2 * input[1])
            - self.m_inv_n0 * nu_r
            - self.m_inv_n1 * (nu_r * speed);
        a.x += nu.z * ucy;
        a.y -= nu.z * ucx;
        a
    }

    /// The speed `U = √(u² + v²)` (m/s).
    pub fn speed(&self, x: &SVector<T, 6>) -> T {
        planar::speed(x[3], x[4])
    }
}

impl<T: Real> Model<T, 6, 2> for Clarke83<T> {
    /// `ẋ = [R(ψ) ν; ν̇]` for `x = [x, y, ψ, u, v, r]`, input `[X, δ]`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if the derivative is not finite.
    #[inline]
    fn derivative(&self, _t: T, x: &SVector<T, 6>, u: &SVector<T, 2>) -> Result<SVector<T, 6>> {
        self.derivative_with(x, u, None)
    }

    /// `ẋ` under the external force `w`: `ν̇` gains `M⁻¹ [X, Y, N]`
    /// ([`horizontal_force`](crate::model::horizontal_force)).
    ///
    /// # Errors
    /// As [`Model::derivative`]; [`Error::Unsupported`] for a non-zero `Z`, `K` or `M`.
    #[inline]
    fn derivative_forced(
        &self,
        _t: T,
        x: &SVector<T, 6>,
        u: &SVector<T, 2>,
        w: &nalgebra::Vector6<T>,
    ) -> Result<SVector<T, 6>> {
        let f = planar::horizontal_force(w)?;
        self.derivative_with(x, u, Some(&f))
    }

    #[inline]
    fn position_rate(&self, _t: T, x: &SVector<T, 6>, _u: &SVector<T, 2>) -> Result<SVector<T, 6>> {
        let (s, c) = x[2].sin_cos();
        Ok(planar::position_rate_sc(s, c, x))
    }

    fn position_len(&self) -> usize {
        3
    }

    fn signature(&self) -> Signature {
        SIGNATURE
    }
}

impl<T: Real> Clarke83<T> {
    /// `ẋ = [R(ψ) ν; ν̇]`, with `M⁻¹ f` added to `ν̇` for an external force `f = [X, Y, N]`.
    #[inline(always)]
    fn derivative_with(
        &self,
        x: &SVector<T, 6>,
        u: &SVector<T, 2>,
        f: Option<&Vector3<T>>,
    ) -> Result<SVector<T, 6>> {
        let (s, c) = x[2].sin_cos();
        let nu = Vector3::new(x[3], x[4], x[5]);
        let mut a = self.acceleration_sc(s, c, &nu, u);
        if let Some(f) = f {
            a += self.m_inv * f;
        }
        planar::rates_3dof_sc(s, c, &nu, &a)
    }
}

/// The rudder on another scalar (area m², lift slope 1/rad, position m).
impl<T: Real> crate::model::Cast for Rudder<T> {
    type On<S: Real> = Rudder<S>;

    fn cast<S: Real>(&self) -> Result<Rudder<S>> {
        use crate::model::recast;
        Ok(Rudder {
            area: recast(self.area),
            lift_slope: recast(self.lift_slope),
            x: recast(self.x),
        })
    }
}

/// The main dimensions (m), block coefficient, `R₆₆` (m), `x_g` (m), `T_surge` (s) and rudder on
/// another scalar.
impl<T: Real> crate::model::Cast for Clarke83Params<T> {
    type On<S: Real> = Clarke83Params<S>;

    fn cast<S: Real>(&self) -> Result<Clarke83Params<S>> {
        use crate::model::recast;
        Ok(Clarke83Params {
            length: recast(self.length),
            beam: recast(self.beam),
            draft: recast(self.draft),
            block_coefficient: recast(self.block_coefficient),
            r66: recast(self.r66),
            xg: recast(self.xg),
            t_surge: recast(self.t_surge),
            rudder: self.rudder.cast()?,
        })
    }
}

/// The Clarke (1983) model on another scalar: [`Clarke83::new`] with the cast parameters and
/// environment; its current (`ν_r = ν − ν_c`) is perturbed by [`Cast::cast_in_current`](crate::model::Cast::cast_in_current).
impl<T: Real> crate::model::Cast for Clarke83<T> {
    type On<S: Real> = Clarke83<S>;

    fn cast<S: Real>(&self) -> Result<Clarke83<S>> {
        Clarke83::new(self.params.cast()?, self.env.cast()?)
    }

    fn current(&self) -> Option<crate::environment::Current<f64>> {
        crate::model::Cast::cast(&self.env.current).ok()
    }

    /// [`Clarke83::new`] with the current replaced (`ν_c`, `ν̇_c` follow from it).
    fn cast_in_current<S: Real>(
        &self,
        current: crate::environment::Current<S>,
    ) -> Result<Clarke83<S>> {
        Clarke83::new(
            crate::model::Cast::cast(&self.params)?,
            crate::model::environment_in_current(&self.env, current)?,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn ship() -> Clarke83<f64> {
        Clarke83::new(Clarke83Params::mss_example(), Environment::default()).unwrap()
    }

    #[test]
    fn rigid_body_and_surge_terms() {
        let s = ship();
        let m = 1025.0 * 0.8 * 100.0 * 20.0 * 10.0;
        assert_relative_eq!(s.mass(), m);
        let a11 = added_mass_surge(m, 100.0, &Environment::default()).unwrap();
        assert_relative_eq!(s.mass_matrix()[(0, 0)], m + a11);
        // X_u = −(m − X_u̇)/T_surge with T_surge = 100.
        assert_relative_eq!(s.damping_matrix(3.0)[(0, 0)], (m + a11) / 100.0);
        assert_relative_eq!(s.damping_matrix(0.0)[(0, 0)], (m + a11) / 100.0);
        // Sway damping −Y_v = ½ρL²U S (1 + 0.4 C_b B/T).
        let sc = core::f64::consts::PI * 0.01;
        assert_relative_eq!(
            s.damping_matrix(4.0)[(1, 1)],
            0.5 * 1025.0 * 1e4 * 4.0 * sc * (1.0 + 0.4 * 0.8 * 2.0),
            max_relative = 1e-14
        );
        // I_z − N_ṙ with I_z = m R₆₆² + m x_g².
        let nrdot = -sc * (1.0 / 12.0 + 0.017 * 0.8 * 2.0 - 0.33 * 0.2);
        assert_relative_eq!(
            s.mass_matrix()[(2, 2)],
            m * 27.0 * 27.0 + m * 9.0 - 0.5 * 1025.0 * 1e10 * nrdot,
            max_relative = 1e-14
        );
    }

    #[test]
    fn straight_line_stability_and_steady_speed() {
        let s = ship();
        // Steady surge speed under constant thrust: X = N₀₁₁ u.
        let x = SVector::<f64, 6>::from_column_slice(&[0.0, 0.0, 0.0, 5.0, 0.0, 0.0]);
        let n11 = s.damping_matrix(5.0)[(0, 0)];
        let f = s
            .derivative(0.0, &x, &Vector2::new(n11 * 5.0, 0.0))
            .unwrap();
        assert_relative_eq!(f[3], 0.0, epsilon = 1e-12);
        // Positive rudder turns to starboard: ṙ > 0 from rest in yaw.
        let f = s
            .derivative(0.0, &x, &Vector2::new(n11 * 5.0, 0.1))
            .unwrap();
        assert!(f[5] > 0.0);
        let tau = s.rudder_force(5.0, 0.1);
        assert!(tau[1] < 0.0 && tau[2] > 0.0);
        assert_relative_eq!(tau[2], -s.params().rudder.x * -tau[1], max_relative = 1e-12);
    }

    #[test]
    fn bad_parameters_are_errors() {
        let mut p = Clarke83Params::<f64>::mss_example();
        p.block_coefficient = 1.2;
        assert!(matches!(
            Clarke83::new(p, Environment::default()),
            Err(Error::OutOfRange {
                name: "block_coefficient",
                ..
            })
        ));
        let mut p = Clarke83Params::<f64>::mss_example();
        p.length = -1.0;
        assert!(Clarke83::new(p, Environment::default()).is_err());
        let mut p = Clarke83Params::<f64>::mss_example();
        p.rudder.x = 10.0;
        assert!(Clarke83::new(p, Environment::default()).is_err());
        let mut p = Clarke83Params::<f64>::mss_example();
        p.xg = f64::NAN;
        assert!(Clarke83::new(p, Environment::default()).is_err());
        assert!(Rudder::estimate(100.0, 20.0, 10.0, 0.0).is_err());
        let r = Rudder::estimate(100.0, 20.0, 10.0, 1.5).unwrap();
        assert_eq!(r, Clarke83Params::<f64>::mss_example().rudder);
        let s32 = Clarke83::<f32>::new(Clarke83Params::mss_example(), Environment::default());
        assert!(s32.is_ok());
    }

    #[test]
    fn external_force_adds_m_inverse_times_it() {
        let ship = ship();
        let x = SVector::<f64, 6>::new(0.0, 0.0, 0.4, 5.0, 0.2, 0.01);
        let u = nalgebra::Vector2::new(2e4, 0.1);
        let w = nalgebra::Vector6::new(1e4, -2e3, 0.0, 0.0, 0.0, 3e4);
        let free = ship.derivative(0.0, &x, &u).unwrap();
        let forced = ship.derivative_forced(0.0, &x, &u, &w).unwrap();
        let m = ship.mass_matrix();
        let dnu = Vector3::new(
            forced[3] - free[3],
            forced[4] - free[4],
            forced[5] - free[5],
        );
        // M Δν̇ = [X, Y, N].
        assert_relative_eq!(m * dnu, Vector3::new(1e4, -2e3, 3e4), max_relative = 1e-9);
        assert_eq!(forced.fixed_rows::<3>(0), free.fixed_rows::<3>(0));
        let mut heave = nalgebra::Vector6::zeros();
        heave[2] = 1.0;
        assert!(ship.derivative_forced(0.0, &x, &u, &heave).is_err());
    }
}

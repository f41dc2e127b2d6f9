//! The Esso 190 000 dwt tanker, L = 304.8 m, draft 18.46 m, in surge, sway and yaw with
//! rudder and shaft dynamics and shallow-water terms (W. B. Van Berlekom and T. A. Goddard,
//! "Maneuvering of large tankers", Transactions of SNAME 80:264–298, 1972, Appendix A; MSS
//! `CRAFT/SHIP/models/tanker.m`; design speed 8.23 m/s = 16 kn, nominal shaft speed 80 rpm).
//!
//! With the shaft speed `n` in rev/s (`n = n_state/2π`), `β = atan(v/u)`, the thrust function
//! `g_T = T_uu u²/L + T_un u n + L T_nn |n| n`, the effective rudder inflow
//! `c² = c_un u n + c_nn n²` and the depth parameter `z = T/(h − T)` (`T` the draft, `h` the water
//! depth; `z = 0` in deep water), the equations of motion are (SI units)
//!
//! ```text
//! m₁₁ u̇ = (1/L) (X_uu u² + L d₁₁ v r + X_vv v² + X_ccδδ c² δ² + X_ccβδ c² β δ + L g_T (1 − t)
//!               + X_uuz u² z + L X_vrz v r z + X_vvzz v² z²)
//! m₂₂ v̇ = (1/L) (Y_uv u v + Y_vv |v| v + Y_ccδ c² δ + L d₂₂ u r + Y_ccββδ c² |β| β |δ| + L Y_T g_T
//!               + L Y_urz u r z + Y_uvz u v z + Y_vvz |v| v z + Y_ccββδz c² |β| β |δ| z)
//! L² m₃₃ ṙ = N_uv u v + L N_vr |v| r + N_ccδ c² δ + L d₃₃ u r + N_ccββδ c² |β| β |δ| + L N_T g_T
//!            + L N_urz u r z + N_uvz u v z + L N_vrz |v| r z + N_ccββδz c² |β| β |δ| z
//! ẋ = u cos ψ − v sin ψ,  ẏ = u sin ψ + v cos ψ,  ψ̇ = r
//! δ̇ = sat(sat(δ_c, 10°) − δ, 2.33°/s),   ṅ = (sat(n_c, 80 rpm) − n)/T_m,  T_m = 50 s
//! ```
//!
//! with `m₁₁ = 1.050 − X_u̇z z`, `m₂₂ = 2.020 − Y_v̇z z`, `m₃₃ = 0.1232 − N_ṙz z` and
//! `Y_uvz = −0.85 (1 − 0.8/z)` for `z ≥ 0.8` (0 otherwise). The water depth is the
//! [`Environment`]'s `water_depth` (MSS passes it as the third input `h`), converted to `z` once in
//! [`Tanker::new`]. The source has no current effects.
//!
//! A positive rudder angle turns this ship to **port** (`N_ccδ < 0`), as in the source and MSS.
//!
//! # State layout and the map to MSS
//! `x = [x, y, ψ, u, v, r, δ, n]` (m, m, rad, m/s, m/s, rad/s, rad, rad/s), input `[δ_c, n_c]`
//! (rad, rad/s). MSS `tanker(x, ui)` uses `x_MSS = [u, v, r, x, y, ψ, δ, n_rpm]` and
//! `ui = [δ_c, n_c,rpm, h]`:
//! `x = [x_MSS(4), x_MSS(5), x_MSS(6), x_MSS(1), x_MSS(2), x_MSS(3), x_MSS(7), x_MSS(8)·2π/60]`.
//!
//! ## Differences from MSS (deliberate)
//! * Shaft speeds in rad/s (MSS: rpm); the 80 rpm limit is converted once.
//! * Water depth: MSS rejects `h < 18.5 m` (the draft rounded up), so it accepts depths
//!   between 18.46 and 18.5 m where `z` reaches ~460; [`Tanker::new`] rejects `h ≤ T = 18.46 m`
//!   (where `z` is infinite or negative) and accepts `h = +∞` (deep water, `z = 0`), which MSS
//!   cannot express.
//! * `c² < 0` (a reversed shaft with the ship moving ahead, `−c_un u/c_nn < n < 0`): MSS takes
//!   `sqrt` of a negative number and returns a complex derivative; here `c|c| = max(c², 0)`,
//!   no rudder inflow. Identical wherever MSS is real.
//! * `u ≤ 0` is a typed error ([`Error::OutOfRange`] naming `u`), as MSS's `error` call.
//!
//! ## External force (not in MSS)
//! The coefficients are normalised by the ship's **mass** `m` and length `L`, not by `½ρL³`:
//! `m₁₁ = 1 − X_u̇` (mass units), `m₃₃ = k_z² − N_ṙ` (`k_z` the yaw radius of gyration over `L`),
//! `d₁₁ = 1 + X_vr` (the Coriolis term `m v r` over `m`) — Norrbin's bis system (mass unit `m`,
//! length unit `L`), in which the equations above are the dimensional ones divided by `m`. An
//! external force `[X, Y, N]` (N, N, N·m) of `w = [X, Y, Z, K, M, N]` therefore adds
//!
//! ```text
//! M Δν̇ = [X, Y, N],   M = m diag(m₁₁, m₂₂, L² m₃₃)   (kg, kg, kg·m²; at the water depth)
//! ```
//!
//! Neither the source nor MSS gives `m` (the accelerations without `w` do not need it), so an
//! external force needs [`Tanker::with_mass`]; without it a non-zero `w` is
//! [`Error::Unsupported`]. `Z`, `K` and `M` have no degree of freedom to act on and are refused.

use nalgebra::{Matrix3, SVector, Vector3, Vector6};

use super::rudder::{RudderServo, positive, sat};
use crate::Environment;
use crate::error::{Error, Result, check_finite};
use crate::model::Model;
use crate::model::planar::{self, RUDDER_STATE, SHAFT_STATE, SURGE_SWAY_YAW};
use crate::model::{Quantity, Role, Signature};
use crate::real::{Real, cst, to_f64};

/// Names of the eight states `[x, y, ψ, u, v, r, δ, n]`, in order.
pub const STATE_NAMES: [&str; 8] = ["x", "y", "psi", "u", "v", "r", "delta", "n"];
/// Names of the two inputs: rudder command (rad), shaft speed command (rad/s).
pub const INPUT_NAMES: [&str; 2] = ["delta_c", "n_c"];

/// Names, units and roles of the tanker: `x = [x, y, ψ, u, v, r, δ, n]`, `u = [δ_c, n_c]` (rad ±10°, rad/s ±80 rpm).
pub const SIGNATURE: Signature = Signature::plain(
    "tanker",
    &STATES,
    &[
        planar::rudder_command(10.0, -1),
        planar::shaft_command("n_c", Role::Shaft, 80.0, 1),
    ],
    3,
);
const STATES: [Quantity; 8] = planar::states(&SURGE_SWAY_YAW, &[RUDDER_STATE, SHAFT_STATE]);
/// Length `L` = 304.8 m (tanker.m).
pub const LENGTH: f64 = 304.8;
/// Draft `T` = 18.46 m (tanker.m).
pub const DRAFT: f64 = 18.46;
/// Design speed 8.23 m/s (tanker.m).
pub const DESIGN_SPEED: f64 = 8.23;
/// Nominal shaft speed 80 rpm, in rad/s (tanker.m).
pub const NOMINAL_SHAFT_SPEED: f64 = 80.0 * 2.0 * core::f64::consts::PI / 60.0;

/// Van Berlekom & Goddard (1972) coefficients as listed in MSS tanker.m.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Coefficients<T: Real> {
    t: T,
    cun: T,
    cnn: T,
    tuu: T,
    tun: T,
    tnn: T,
    d11: T,
    d22: T,
    d33: T,
    xuu: T,
    xvv: T,
    xccdd: T,
    xccbd: T,
    xuuz: T,
    xvrz: T,
    xvvzz: T,
    yt: T,
    yvv: T,
    yuv: T,
    yurz: T,
    yvvz: T,
    yuvz: T,
    yccd: T,
    yccbbd: T,
    yccbbdz: T,
    nt: T,
    nvr: T,
    nuv: T,
    nurz: T,
    nvrz: T,
    nuvz: T,
    nccd: T,
    nccbbd: T,
    nccbbdz: T,
}

/// The Esso 190 000 dwt tanker (MSS `tanker`, Van Berlekom & Goddard 1972) with rudder and shaft
/// dynamics and shallow-water terms: `Model<T, 8, 2>`.
///
/// State `x = [x, y, ψ, u, v, r, δ, n]` (SI, shaft speed in rad/s), input `[δ_c, n_c]` (rad,
/// rad/s); the water depth comes from the [`Environment`]. See the [module documentation](self).
///
/// # Example
/// ```
/// use marine_core::models::tanker::{Tanker, NOMINAL_SHAFT_SPEED};
/// use marine_core::model::Model;
/// use marine_core::Environment;
/// use nalgebra::{SVector, Vector2};
///
/// let deep = Tanker::new(Environment::default()).unwrap(); // h = ∞
/// let shallow = Tanker::new(Environment { water_depth: 25.0, ..Default::default() }).unwrap();
/// let n = NOMINAL_SHAFT_SPEED;
/// let x = SVector::<f64, 8>::from([0.0, 0.0, 0.0, 7.0, 0.0, 0.01, 0.0, n]);
/// let r_deep = deep.derivative(0.0, &x, &Vector2::new(0.0, n)).unwrap()[5];
/// let r_shallow = shallow.derivative(0.0, &x, &Vector2::new(0.0, n)).unwrap()[5];
/// assert!(r_deep < 0.0 && r_shallow < 0.0); // yaw damping
/// assert!(r_shallow.abs() != r_deep.abs());   // changed by the depth
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Tanker<T: Real = f64> {
    env: Environment<T>,
    length: T,
    /// Depth parameter `z = T/(h − T)` (0 in deep water).
    z: T,
    rudder: RudderServo<T>,
    /// Shaft limit 80 rpm (rad/s) and time constant `T_m` = 50 s.
    n_max: T,
    tm: T,
    /// `m₁₁`, `m₂₂`, `m₃₃` at the depth.
    m: Vector3<T>,
    k: Coefficients<T>,
    /// The ship's mass `m` (kg), if given ([`Tanker::with_mass`]), and then
    /// `M⁻¹ = diag(1/(m m₁₁), 1/(m m₂₂), 1/(m L² m₃₃))` for an external force.
    mass: Option<T>,
    m_dim_inv: Option<Matrix3<T>>,
}

impl<T: Real> Tanker<T> {
    /// Builds the model at the water depth `env.water_depth` (m; `+∞` for deep water), computing
    /// `z = T/(h − T)`, the depth-dependent masses and `Y_uvz` once.
    ///
    /// # Errors
    /// As [`Environment::validate`]; [`Error::OutOfRange`] naming `water_depth` when `h` is at or
    /// below the draft 18.46 m.
    pub fn new(env: Environment<T>) -> Result<Self> {
        env.validate()?;
        let c = |x: f64| cst::<T>(x);
        let draft = c(DRAFT);
        let h = env.water_depth;
        if h <= draft {
            return Err(Error::OutOfRange {
                name: "water_depth",
                value: to_f64(h),
                expected: "> the draft T = 18.46 m",
            });
        }
        let z = if h.is_finite() {
            draft / (h - draft)
        } else {
            T::zero()
        };
        let yuvz = if z >= c(0.8) {
            c(-0.85) * (T::one() - c(0.8) / z)
        } else {
            T::zero()
        };
        let (xudotz, yvdotz, nrdotz) = (c(-0.05), c(-0.387), c(-0.0045));
        let m = Vector3::new(
            c(1.050) - xudotz * z,
            c(2.020) - yvdotz * z,
            c(0.1232) - nrdotz * z,
        );
        let k = Coefficients {
            t: c(0.22),
            cun: c(0.605),
            cnn: c(38.2),
            tuu: c(-0.00695),
            tun: c(-0.00063),
            tnn: c(0.0000354),
            d11: c(2.020),
            d22: c(-0.752),
            d33: c(-0.231),
            xuu: c(-0.0377),
            xvv: c(0.3),
            xccdd: c(-0.093),
            xccbd: c(0.152),
            xuuz: c(-0.0061),
            xvrz: c(0.387),
            xvvzz: c(0.0125),
            yt: c(0.04),
            yvv: c(-2.400),
            yuv: c(-1.205),
            yurz: c(0.182),
            yvvz: c(-1.5),
            yuvz,
            yccd: c(0.208),
            yccbbd: c(-2.16),
            yccbbdz: c(-0.191),
            nt: c(-0.02),
            nvr: c(-0.300),
            nuv: c(-0.451),
            nurz: c(-0.047),
            nvrz: c(-0.120),
            nuvz: c(-0.241),
            nccd: c(-0.098),
            nccbbd: c(0.688),
            nccbbdz: c(0.344),
        };
        let rpm = c(2.0) * T::pi() / c(60.0);
        Ok(Self {
            env,
            length: c(LENGTH),
            z,
            rudder: RudderServo {
                max_angle: c(10.0) * T::pi() / c(180.0),
                max_rate: c(2.33) * T::pi() / c(180.0),
                time_constant: T::one(),
            },
            n_max: c(80.0) * rpm,
            tm: c(50.0),
            m,
            k,
            mass: None,
            m_dim_inv: None,
        })
    }

    /// The tanker with its mass `m` (kg, the mass of the bis normalisation), so that
    /// [`Model::derivative_forced`] can take an external force: `M Δν̇ = [X, Y, N]` with
    /// `M = m diag(m₁₁, m₂₂, L² m₃₃)` (module documentation). The accelerations without `w` do
    /// not depend on it.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] (naming `mass`) unless `m` is finite and `> 0`.
    pub fn with_mass(mut self, mass: T) -> Result<Self> {
        let mass = positive("mass", mass)?;
        self.mass = Some(mass);
        self.m_dim_inv = Some(planar::inertia_inverse(self.dimensional_inertia(mass))?);
        Ok(self)
    }

    /// The ship's mass `m` (kg) given to [`Tanker::with_mass`], if any.
    pub fn mass(&self) -> Option<T> {
        self.mass
    }

    /// The dimensional inertia `M = m diag(m₁₁, m₂₂, L² m₃₃)` (kg, kg, kg·m²) in the order
    /// `[u, v, r]` at this depth, if the mass is known ([`Tanker::with_mass`]).
    pub fn mass_matrix(&self) -> Option<Matrix3<T>> {
        self.mass.map(|m| self.dimensional_inertia(m))
    }

    fn dimensional_inertia(&self, mass: T) -> Matrix3<T> {
        let l = self.length;
        Matrix3::from_diagonal(&Vector3::new(
            mass * self.m[0],
            mass * self.m[1],
            mass * l * l * self.m[2],
        ))
    }

    /// The environment (its water depth sets `z`).
    pub fn environment(&self) -> &Environment<T> {
        &self.env
    }

    /// The shallow-water parameter `z = T/(h − T)` (0 in deep water).
    pub fn depth_parameter(&self) -> T {
        self.z
    }

    /// The ship length `L` = 304.8 m.
    pub fn length(&self) -> T {
        self.length
    }

    planar::rudder_accessors!(
        "The rudder servo: 10°, 2.33°/s, `T_δ` = 1 s (tanker.m).",
        " = 10°",
        " = 2.33°/s"
    );

    /// The shaft speed limit 80 rpm (rad/s).
    pub fn max_shaft_speed(&self) -> T {
        self.n_max
    }

    /// The non-dimensional masses `[m₁₁, m₂₂, m₃₃]` at this depth (`1 − X_u̇`, `1 − Y_v̇`,
    /// `k_z² − N_ṙ` in the source's normalisation, plus the shallow-water terms).
    pub fn mass_prime(&self) -> &Vector3<T> {
        &self.m
    }

    /// The speed `U = √(u² + v²)` (m/s) of the state `x`.
    pub fn speed(&self, x: &SVector<T, 8>) -> T {
        planar::speed(x[3], x[4])
    }

    /// The shaft acceleration `ṅ = (sat(n_c, 80 rpm) − n)/50 s` (rad/s²).
    pub fn shaft_acceleration(&self, n: T, n_c: T) -> T {
        (sat(n_c, self.n_max) - n) / self.tm
    }

    /// The acceleration `[u̇, v̇, ṙ]` (m/s², m/s², rad/s²) for `ν = [u, v, r]`, the rudder angle
    /// `δ` (rad) and the shaft speed `n` (rad/s).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `u ≤ 0`; [`Error::NonFinite`].
    pub fn acceleration(&self, nu: &Vector3<T>, delta: T, n: T) -> Result<Vector3<T>> {
        check_finite("nu", nu.iter())?;
        check_finite("delta, n", [delta, n].iter())?;
        let (u, v, r) = (nu[0], nu[1], nu[2]);
        if u <= T::zero() {
            return Err(Error::OutOfRange {
                name: "u",
                value: to_f64(u),
                expected: "> 0 (the drift angle atan(v/u) needs headway)",
            });
        }
        let k = &self.k;
        let l = self.length;
        let z = self.z;
        let one = T::one();
        let n = n / (cst::<T>(2.0) * T::pi()); // rev/s
        let beta = (v / u).atan();
        let g_t = k.tuu * u * u / l + k.tun * u * n + l * k.tnn * n.abs() * n;
        let cc = (k.cun * u * n + k.cnn * n * n).max(T::zero()); // c|c|
        let bbd = cc * beta.abs() * beta * delta.abs();
        let gx = (k.xuu * u * u
            + l * k.d11 * v * r
            + k.xvv * v * v
            + k.xccdd * cc * delta * delta
            + k.xccbd * cc * beta * delta
            + l * g_t * (one - k.t)
            + k.xuuz * u * u * z
            + l * k.xvrz * v * r * z
            + k.xvvzz * v * v * z * z)
            / l;
        let gy = (k.yuv * u * v
            + k.yvv * v.abs() * v
            + k.yccd * cc * delta
            + l * k.d22 * u * r
            + k.yccbbd * bbd
            + k.yt * g_t * l
            + l * k.yurz * u * r * z
            + k.yuvz * u * v * z
            + k.yvvz * v.abs() * v * z
            + k.yccbbdz * bbd * z)
            / l;
        let gn = k.nuv * u * v
            + l * k.nvr * v.abs() * r
            + k.nccd * cc * delta
            + l * k.d33 * u * r
            + k.nccbbd * bbd
            + l * k.nt * g_t
            + l * k.nurz * u * r * z
            + k.nuvz * u * v * z
            + l * k.nvrz * v.abs() * r * z
            + k.nccbbdz * bbd * z;
        let a = Vector3::new(gx / self.m[0], gy / self.m[1], gn / (l * l * self.m[2]));
        check_finite("nu_dot", a.iter())?;
        Ok(a)
    }
}

impl<T: Real> Model<T, 8, 2> for Tanker<T> {
    /// `ẋ = [u cos ψ − v sin ψ, u sin ψ + v cos ψ, r, u̇, v̇, ṙ, δ̇, ṅ]` for
    /// `x = [x, y, ψ, u, v, r, δ, n]`, `u = [δ_c, n_c]`.
    ///
    /// # Errors
    /// As [`Tanker::acceleration`].
    fn derivative(&self, _t: T, x: &SVector<T, 8>, u: &SVector<T, 2>) -> Result<SVector<T, 8>> {
        planar::check_state_and_input!(x, u);
        let a = self.acceleration(&Vector3::new(x[3], x[4], x[5]), x[6], x[7])?;
        let e = planar::planar_position_rate(x[2], x[3], x[4], x[5]);
        Ok(SVector::<T, 8>::from([
            e[0],
            e[1],
            e[2],
            a[0],
            a[1],
            a[2],
            self.rudder.rate(x[6], u[0]),
            self.shaft_acceleration(x[7], u[1]),
        ]))
    }

    /// `ẋ` under the external force `w`: `[u̇, v̇, ṙ]` gain `M⁻¹ [X, Y, N]`,
    /// `M = m diag(m₁₁, m₂₂, L² m₃₃)` (module documentation).
    ///
    /// # Errors
    /// As [`Model::derivative`]; [`Error::Unsupported`] for a non-zero `Z`, `K` or `M`, or for
    /// any non-zero `w` when the mass is not set ([`Tanker::with_mass`]); [`Error::NonFinite`]
    /// for a non-finite `X`, `Y` or `N`.
    fn derivative_forced(
        &self,
        t: T,
        x: &SVector<T, 8>,
        u: &SVector<T, 2>,
        w: &Vector6<T>,
    ) -> Result<SVector<T, 8>> {
        let f = planar::horizontal_force(w)?;
        let mut xdot = self.derivative(t, x, u)?;
        match &self.m_dim_inv {
            Some(m_inv) => planar::add_acceleration(&mut xdot, [3, 4, 5], m_inv, &f)?,
            None if planar::is_zero(&f) => {}
            None => {
                return Err(Error::Unsupported {
                    what: "an external force on the tanker without its mass (set it with Tanker::with_mass)",
                });
            }
        }
        Ok(xdot)
    }

    fn position_rate(&self, _t: T, x: &SVector<T, 8>, _u: &SVector<T, 2>) -> Result<SVector<T, 8>> {
        planar::checked_position_rate(x)
    }

    fn position_len(&self) -> usize {
        3
    }

    fn signature(&self) -> Signature {
        SIGNATURE
    }
}

/// The tanker on another scalar: [`Tanker::new`] in the cast environment (its water depth gives
/// the shallow-water terms), with the cast mass (kg) if set; no current (`E = 0`).
impl<T: Real> crate::model::Cast for Tanker<T> {
    type On<S: Real> = Tanker<S>;

    fn cast<S: Real>(&self) -> Result<Tanker<S>> {
        let ship = Tanker::new(crate::model::Cast::cast(self.environment())?)?;
        match self.mass {
            Some(m) => ship.with_mass(crate::model::recast(m)),
            None => Ok(ship),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::{Matrix3, Vector2};

    fn at_depth(h: f64) -> Result<Tanker<f64>> {
        Tanker::new(Environment {
            water_depth: h,
            ..Default::default()
        })
    }

    fn straight(u: f64, n: f64) -> SVector<f64, 8> {
        SVector::<f64, 8>::from([0.0, 0.0, 0.0, u, 0.0, 0.0, 0.0, n])
    }

    #[test]
    fn depth_at_or_below_the_draft_is_an_error() {
        for h in [DRAFT, 18.0, 1.0] {
            assert!(matches!(
                at_depth(h),
                Err(Error::OutOfRange {
                    name: "water_depth",
                    ..
                })
            ));
        }
        assert!(at_depth(f64::NAN).is_err());
        let m = at_depth(DRAFT + 1.0).unwrap();
        assert_relative_eq!(m.depth_parameter(), DRAFT);
        assert_eq!(at_depth(f64::INFINITY).unwrap().depth_parameter(), 0.0);
        // Y_uvz switches on at z = 0.8, continuously.
        let h08 = DRAFT + DRAFT / 0.8;
        assert!(at_depth(h08).unwrap().k.yuvz.abs() < 1e-15);
        assert!(at_depth(h08 - 1.0).unwrap().k.yuvz < 0.0);
    }

    #[test]
    fn straight_run_near_the_design_point() {
        let m = at_depth(f64::INFINITY).unwrap();
        let n = NOMINAL_SHAFT_SPEED;
        let f = m
            .derivative(0.0, &straight(DESIGN_SPEED, n), &Vector2::new(0.0, n))
            .unwrap();
        // The shaft is at its command, the rudder at rest; the propeller's side force and moment
        // (Y_T g_T, N_T g_T) are the only lateral loads on a straight run.
        for i in [1, 2, 6, 7] {
            assert_eq!(f[i], 0.0, "xdot[{i}]");
        }
        let n_rps = n / (2.0 * core::f64::consts::PI);
        let u = DESIGN_SPEED;
        let g_t =
            -0.00695 * u * u / LENGTH - 0.00063 * u * n_rps + LENGTH * 0.0000354 * n_rps * n_rps;
        assert_relative_eq!(f[4], 0.04 * g_t / 2.020, max_relative = 1e-12);
        assert_relative_eq!(f[5], -0.02 * g_t / (LENGTH * 0.1232), max_relative = 1e-12);
        // The surge force is nearly balanced at 8.23 m/s and 80 rpm in deep water (measured
        // u̇ = −1.2e-5 m/s²).
        assert!(f[3].abs() < 2e-5, "u_dot = {}", f[3]);
    }

    #[test]
    fn rudder_and_shaft_limits() {
        let m = at_depth(100.0).unwrap();
        let n = NOMINAL_SHAFT_SPEED;
        let x = straight(7.0, n);
        let f = m.derivative(0.0, &x, &Vector2::new(1.0, 10.0 * n)).unwrap();
        assert_relative_eq!(f[6], 2.33f64.to_radians(), max_relative = 1e-12);
        assert_eq!(f[7], 0.0); // commanded beyond 80 rpm: stays at 80 rpm
        let mut x2 = x;
        x2[6] = 9.9f64.to_radians();
        let f = m.derivative(0.0, &x2, &Vector2::new(1.0, 0.0)).unwrap();
        assert_relative_eq!(f[6], 0.1f64.to_radians(), max_relative = 1e-9);
        assert_relative_eq!(f[7], -n / 50.0, max_relative = 1e-12);
        // Positive rudder turns to port.
        let mut x3 = x;
        x3[6] = 0.1;
        assert!(m.derivative(0.0, &x3, &Vector2::new(0.1, n)).unwrap()[5] < 0.0);
    }

    #[test]
    fn bad_state_and_reverse_shaft() {
        let m = at_depth(f64::INFINITY).unwrap();
        assert!(matches!(
            m.derivative(0.0, &straight(0.0, 5.0), &Vector2::new(0.0, 5.0)),
            Err(Error::OutOfRange { name: "u", .. })
        ));
        // c² < 0 (shaft slightly reversed while moving ahead): real, no rudder inflow.
        let mut x = straight(8.0, -0.3);
        x[6] = 0.1;
        let f = m.derivative(0.0, &x, &Vector2::new(0.1, -0.3)).unwrap();
        assert!(f.iter().all(|v| v.is_finite()));
        let mut x0 = x;
        x0[6] = 0.0;
        let f0 = m.derivative(0.0, &x0, &Vector2::new(0.1, -0.3)).unwrap();
        assert_eq!(f[5], f0[5], "no rudder force without inflow");
    }

    #[test]
    fn external_force_through_the_mass_normalised_inertia() {
        use crate::model::planar::testing::check_forced;
        use crate::model::testing::Rng;
        let mut rng = Rng::new(0x7a4);
        let mass = 2.2e8; // an arbitrary mass of the order of the ship's (kg)
        for h in [f64::INFINITY, 40.0] {
            let m = at_depth(h).unwrap().with_mass(mass).unwrap();
            let z = m.depth_parameter();
            // M = m diag(m₁₁, m₂₂, L² m₃₃) with tanker.m's depth-dependent masses.
            let m_dim = Matrix3::from_diagonal(&Vector3::new(
                mass * (1.050 + 0.05 * z),
                mass * (2.020 + 0.387 * z),
                mass * LENGTH * LENGTH * (0.1232 + 0.0045 * z),
            ));
            assert_relative_eq!(m.mass_matrix().unwrap(), m_dim, max_relative = 1e-14);
            for _ in 0..20 {
                let x = SVector::<f64, 8>::from_fn(|i, _| match i {
                    3 => rng.uniform(3.0, 9.0),
                    4 => rng.uniform(-1.0, 1.0),
                    5 => rng.uniform(-0.01, 0.01),
                    6 => rng.uniform(-0.2, 0.2),
                    7 => rng.uniform(2.0, 8.0),
                    _ => rng.uniform(-100.0, 100.0),
                });
                let f = Vector3::new(
                    rng.uniform(-1e6, 1e6),
                    rng.uniform(-1e6, 1e6),
                    rng.uniform(-1e8, 1e8),
                );
                let u = Vector2::new(rng.uniform(-0.2, 0.2), rng.uniform(2.0, 8.0));
                check_forced(&m, &x, &u, [3, 4, 5], [0, 1, 5], &m_dim, &f);
                // The same as the equivalent bis force inside the equations: gX += X/m.
                let free = m.derivative(0.0, &x, &u).unwrap();
                let w = Vector6::new(0.0, f.y, 0.0, 0.0, 0.0, 0.0);
                let forced = m.derivative_forced(0.0, &x, &u, &w).unwrap();
                let dv = (f.y / mass) / m.mass_prime()[1];
                assert_relative_eq!(forced[4] - free[4], dv, max_relative = 1e-8);
            }
        }
        // Without the mass: w = 0 is the unforced derivative, anything else is refused.
        let m = at_depth(f64::INFINITY).unwrap();
        let n = NOMINAL_SHAFT_SPEED;
        let x = straight(7.0, n);
        let u = Vector2::new(0.1, n);
        assert_eq!(
            m.derivative_forced(0.0, &x, &u, &Vector6::zeros()).unwrap(),
            m.derivative(0.0, &x, &u).unwrap()
        );
        let w = Vector6::new(1e5, 0.0, 0.0, 0.0, 0.0, 0.0);
        assert!(matches!(
            m.derivative_forced(0.0, &x, &u, &w),
            Err(Error::Unsupported { .. })
        ));
        assert_eq!(m.mass(), None);
        assert!(m.mass_matrix().is_none());
    }

    #[test]
    fn mass_is_checked_and_cast() {
        use crate::model::Cast;
        let m = at_depth(30.0).unwrap();
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(m.clone().with_mass(bad).is_err());
        }
        assert!(matches!(
            m.clone().with_mass(-1.0),
            Err(Error::OutOfRange { name: "mass", .. })
        ));
        let m = m.with_mass(2e8).unwrap();
        let m32: Tanker<f32> = m.cast().unwrap();
        assert_eq!(m32.mass(), Some(2e8));
        let none: Tanker<f32> = at_depth(30.0).unwrap().cast().unwrap();
        assert_eq!(none.mass(), None);
    }

    #[test]
    fn runs_in_f32() {
        let m = Tanker::<f32>::new(Environment {
            water_depth: 40.0,
            ..Default::default()
        })
        .unwrap();
        let x = SVector::<f32, 8>::from([0.0, 0.0, 0.0, 7.0, 0.2, 0.001, 0.05, 7.0]);
        let f = m.derivative(0.0, &x, &Vector2::new(0.1, 8.0)).unwrap();
        assert!(f.iter().all(|v| v.is_finite()));
    }
}

//! A multipurpose naval vessel, L = 51.5 m, in surge, sway, roll and yaw (M. Blanke and A.
//! Christensen, "Rudder-roll damping autopilot robustness to sway–yaw–roll couplings", 10th Ship
//! Control Systems Symposium, Ottawa, 1993; model from A. G. Jensen and M. S. Chislett, Danish
//! Maritime Institute, 1983–1989, adapted by M. Blanke, A. Tiano and T. Perez to the data of an
//! ADI Ltd. design; MSS `CRAFT/SHIP/models/navalvessel.m`; nominal speed 8 m/s ≈ 15 kn).
//!
//! The hydrodynamic derivatives are dimensional (SI). With `M` the 4×4 mass matrix (rigid body
//! plus added mass, in the order `[u, v, p, r]`):
//!
//! ```text
//! M [u̇, v̇, ṗ, ṙ]ᵀ = [X_h + X_c + X_e,  Y_h + Y_c + Y_e,  K_h + K_c + K_e,  N_h + N_c + N_e]ᵀ
//! X_h = X_u|u| u|u| + X_vr v r
//! Y_h = Y_|u|v |u|v + Y_ur u r + Y_v|v| v|v| + Y_v|r| v|r| + Y_r|v| r|v| + Y_φ|uv| φ|uv|
//!       + Y_φ|ur| φ|ur| + Y_φuu φ u²
//! K_h = K_|u|v |u|v + K_ur u r + K_v|v| v|v| + K_v|r| v|r| + K_r|v| r|v| + K_φ|uv| φ|uv|
//!       + K_φ|ur| φ|ur| + K_φuu φ u² + K_|u|p |u|p + K_p|p| p|p| + K_p p + K_φφφ φ³ − ρ g ∇ GM φ
//! N_h = N_|u|v |u|v + N_|u|r |u|r + N_r|r| r|r| + N_r|v| r|v| + N_φ|uv| φ|uv| + N_φu|r| φu|r|
//!       + N_φu|u| φu|u|
//! X_c = m (r v + x_G r² − z_G p r),  Y_c = −m u r,  K_c = m z_G u r,  N_c = −m x_G u r
//! ẋ = u cos ψ − v cos φ sin ψ,  ẏ = u sin ψ + v cos φ cos ψ,  φ̇ = p,  ψ̇ = r cos φ
//! ```
//!
//! The mass is `m = ρ ∇` with `∇ = 357 m³`, `I_xx = 2.3763·10⁶ kg m²`, `I_zz = 47.934·10⁶ kg m²`,
//! `x_G = −3.38 m`, `z_G = −(VCG − T) = −1.06 m`, `GM = 1.1 m`; `K_φφφ = −0.325 m g` and
//! `X_vr = 0.33 m` scale with the mass. The density and gravity are the [`Environment`]'s (MSS:
//! ρ = 1014 kg/m³, g = 9.81 m/s²). `M` is not symmetric (the PMM added-mass couplings
//! `Y_ṗ ≠ K_v̇`, `Y_ṙ ≠ N_v̇`), exactly as in the source; its inverse is formed once. The model has
//! no rudder machinery (MSS note 1): the input is the external force `τ_e = [X_e, Y_e, K_e, N_e]`
//! (N, N, N·m, N·m), for example from rudders and fins. The source has no current or depth
//! effects.
//!
//! # State layout and the map to MSS
//! `x = [x, y, φ, ψ, u, v, p, r]` (m, m, rad, rad, m/s, m/s, rad/s, rad/s). MSS
//! `navalvessel(x, tau)` has `x_MSS = [u, v, p, r, φ, ψ]` (no position):
//! `x = [x, y, x_MSS(5), x_MSS(6), x_MSS(1), x_MSS(2), x_MSS(3), x_MSS(4)]` for any `x`, `y`.
//!
//! ## Differences from MSS (deliberate)
//! * **The `N_φ|uv|` term.** MSS computes `Nbauv*b*abs(u*b)` (`φ|uφ|`), contradicting the
//!   coefficient's name and the corresponding sway and roll terms `Y_φ|uv| φ|uv|`,
//!   `K_φ|uv| φ|uv|`; here it is `N_φ|uv| φ|uv|`. The two agree when `|v| = |φ|`.
//! * **Yaw kinematics** `ψ̇ = r cos φ` (the zyx Euler-angle kinematics at `θ = 0`, as MSS's
//!   container model); MSS's navalvessel uses the small-roll form `ψ̇ = r`.
//! * **Position** `x, y` is part of the state (MSS's model has none).
//! * ρ and g come from the [`Environment`] (MSS hard-codes ρ = 1014 kg/m³; build with
//!   `water_density: 1014.0` to reproduce MSS).
//!
//! ## External force
//! The model is dimensional, so the components `[X, Y, K, N]` of an external generalised force
//! `w = [X, Y, Z, K, M, N]` (N, N·m in `{b}` about the CO) of [`Model::derivative_forced`] add
//! to `τ_e`, as MSS's `Xe`, `Ye`, `Ke`, `Ne`: `M Δν̇ = [X, Y, K, N]`. The heave force `Z` and the
//! pitch moment `M` have no degree of freedom to act on and are refused
//! ([`Error::Unsupported`]).

use nalgebra::{Matrix4, SVector, Vector4, Vector6};

use crate::Environment;
use crate::error::{Error, Result, check_finite};
use crate::model::Model;
use crate::model::planar::{self, kinematics_4dof};
use crate::model::{InputSpec, Role, Signature};
use crate::real::{Real, cst};

/// Names of the eight states `[x, y, φ, ψ, u, v, p, r]`, in order.
pub const STATE_NAMES: [&str; 8] = ["x", "y", "phi", "psi", "u", "v", "p", "r"];
/// Names of the four inputs: external surge force, sway force, roll moment, yaw moment.
pub const INPUT_NAMES: [&str; 4] = ["X", "Y", "K", "N"];

/// Names, units and roles of the naval vessel: `x = [x, y, φ, ψ, u, v, p, r]`, `u = [X, Y, K, N]` (N, N·m).
pub const SIGNATURE: Signature = Signature::plain(
    "navalvessel",
    &planar::SURGE_SWAY_ROLL_YAW,
    &[
        InputSpec::free("X", "N", Role::Force(0)),
        InputSpec::free("Y", "N", Role::Force(1)),
        InputSpec::free("K", "N m", Role::Force(3)),
        InputSpec::free("N", "N m", Role::Force(5)),
    ],
    4,
);
/// MSS's water density for this vessel, 1014 kg/m³ (navalvessel.m).
pub const MSS_WATER_DENSITY: f64 = 1014.0;
/// Nominal speed 8 m/s (navalvessel.m, "app. 15 kts").
pub const NOMINAL_SPEED: f64 = 8.0;

/// Dimensional derivatives of Blanke & Christensen (1993) as listed in MSS navalvessel.m.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Coefficients<T: Real> {
    xuau: T,
    xvr: T,
    /// Sway: |u|v, ur, v|v|, v|r|, r|v|, φ|uv|, φ|ur|, φuu.
    y: [T; 8],
    /// Roll: |u|v, ur, v|v|, v|r|, r|v|, φ|uv|, φ|ur|, φuu, |u|p, p|p|, p, φφφ.
    k: [T; 12],
    /// Yaw: |u|v, |u|r, r|r|, r|v|, φ|uv|, φu|r|, φu|u|.
    n: [T; 7],
    /// `ρ g ∇ GM` (N·m/rad).
    restoring: T,
}

/// The naval vessel of Blanke & Christensen (1993) (MSS `navalvessel`), 4 DOF:
/// `Model<T, 8, 4>`.
///
/// State `x = [x, y, φ, ψ, u, v, p, r]` (SI), input `τ_e = [X_e, Y_e, K_e, N_e]` (N, N·m). See the
/// [module documentation](self).
///
/// # Example
/// ```
/// use marine_core::models::navalvessel::NavalVessel;
/// use marine_core::model::Model;
/// use marine_core::Environment;
/// use nalgebra::{SVector, Vector4};
///
/// let ship = NavalVessel::new(Environment::default()).unwrap();
/// let x = SVector::<f64, 8>::from([0.0, 0.0, 0.1, 0.0, 8.0, 0.0, 0.0, 0.0]);
/// let xdot = ship.derivative(0.0, &x, &Vector4::zeros()).unwrap();
/// assert!(xdot[6] < 0.0); // heeled to starboard: the restoring moment rights the ship
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct NavalVessel<T: Real = f64> {
    env: Environment<T>,
    /// Mass `m = ρ ∇` (kg), CG `x_G`, `z_G` (m).
    mass: T,
    x_g: T,
    z_g: T,
    m: Matrix4<T>,
    m_inv: Matrix4<T>,
    k: Coefficients<T>,
}

impl<T: Real> NavalVessel<T> {
    /// Builds the model with the water density and gravity of `env`, forming `M` and `M⁻¹` once.
    ///
    /// # Errors
    /// As [`Environment::validate`]; [`Error::NotPositiveDefinite`] if `M` is singular (not for a
    /// valid environment).
    pub fn new(env: Environment<T>) -> Result<Self> {
        env.validate()?;
        let c = |x: f64| cst::<T>(x);
        let rho = env.water_density;
        let g = env.gravity;
        // Main particulars (navalvessel.m, "modified by T. Perez").
        let disp = c(357.0);
        let mass = disp * rho;
        let izz = c(47.934e6);
        let ixx = c(2.3763e6);
        let gm = c(1.1);
        let x_g = c(-3.38);
        let draught = c(2.3);
        let vcg = c(3.36);
        let z_g = -(vcg - draught);
        // Added mass (Blanke & Christensen 1993).
        let xudot = c(-17400.0);
        let (yvdot, ypdot, yrdot) = (c(-393000.0), c(-296000.0), c(-1400000.0));
        let (kvdot, kpdot, krdot) = (c(296000.0), c(-774000.0), T::zero());
        let (nvdot, npdot, nrdot) = (c(538000.0), T::zero(), c(-38.7e6));
        let z = T::zero();
        let m = Matrix4::new(
            mass - xudot,
            z,
            z,
            z,
            z,
            mass - yvdot,
            -(mass * z_g + ypdot),
            mass * x_g - yrdot,
            z,
            -(mass * z_g + kvdot),
            ixx - kpdot,
            -krdot,
            z,
            mass * x_g - nvdot,
            -npdot,
            izz - nrdot,
        );
        let m_inv = m
            .try_inverse()
            .ok_or(Error::NotPositiveDefinite { name: "M" })?;
        let k = Coefficients {
            xuau: c(-1.96e3),
            xvr: c(0.33) * mass,
            y: [
                -11800.0, 131000.0, -3700.0, -794000.0, -182000.0, 10800.0, 251000.0, -74.0,
            ]
            .map(c),
            k: [
                9260.0, -102000.0, 29300.0, 621000.0, 142000.0, -8400.0, -196000.0, -1180.0,
                -15500.0, -416000.0, -500000.0, 0.0,
            ]
            .map(c),
            n: [
                -92000.0,
                -4710000.0,
                -202000000.0,
                -15600000.0,
                -214000.0,
                -4980000.0,
                -8000.0,
            ]
            .map(c),
            restoring: rho * g * gm * disp,
        };
        let mut k = k;
        k.k[11] = c(-0.325) * mass * g; // K_φφφ
        Ok(Self {
            env,
            mass,
            x_g,
            z_g,
            m,
            m_inv,
            k,
        })
    }

    /// The environment (density and gravity).
    pub fn environment(&self) -> &Environment<T> {
        &self.env
    }

    /// The mass `m = ρ ∇` (kg).
    pub fn mass(&self) -> T {
        self.mass
    }

    /// The 4×4 mass matrix `M` (rigid body plus added mass) in the order `[u, v, p, r]` (kg,
    /// kg·m, kg·m²); MSS's `M` restricted to the velocities.
    pub fn mass_matrix(&self) -> &Matrix4<T> {
        &self.m
    }

    /// The speed `U = √(u² + v²)` (m/s) of the state `x`.
    pub fn speed(&self, x: &SVector<T, 8>) -> T {
        planar::speed(x[4], x[5])
    }

    /// The acceleration `[u̇, v̇, ṗ, ṙ]` (m/s², m/s², rad/s², rad/s²) for `ν = [u, v, p, r]`, the
    /// roll angle `φ` (rad) and the external force `τ_e = [X_e, Y_e, K_e, N_e]` (N, N·m).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite argument or result.
    pub fn acceleration(&self, nu: &Vector4<T>, phi: T, tau: &Vector4<T>) -> Result<Vector4<T>> {
        check_finite("nu", nu.iter())?;
        check_finite("phi", core::iter::once(&phi))?;
        check_finite("tau", tau.iter())?;
        let k = &self.k;
        let (u, v, p, r) = (nu[0], nu[1], nu[2], nu[3]);
        let b = phi;
        let (au, av, ar, ap) = (u.abs(), v.abs(), r.abs(), p.abs());
        let xh = k.xuau * u * au + k.xvr * v * r;
        let common = [
            au * v,
            u * r,
            v * av,
            v * ar,
            r * av,
            b * (u * v).abs(),
            b * (u * r).abs(),
            b * u * u,
        ];
        let yh =
            k.y.iter()
                .zip(common.iter())
                .fold(T::zero(), |s, (a, t)| s + *a * *t);
        let roll = [au * p, p * ap, p, b * b * b];
        let kh = k.k[..8]
            .iter()
            .zip(common.iter())
            .fold(T::zero(), |s, (a, t)| s + *a * *t)
            + k.k[8..]
                .iter()
                .zip(roll.iter())
                .fold(T::zero(), |s, (a, t)| s + *a * *t)
            - k.restoring * b;
        let yaw = [
            au * v,
            au * r,
            r * ar,
            r * av,
            b * (u * v).abs(),
            b * u * ar,
            b * u * au,
        ];
        let nh =
            k.n.iter()
                .zip(yaw.iter())
                .fold(T::zero(), |s, (a, t)| s + *a * *t);
        let m = self.mass;
        let xc = m * (r * v + self.x_g * r * r - self.z_g * p * r);
        let yc = -m * u * r;
        let kc = m * self.z_g * u * r;
        let nc = -m * self.x_g * u * r;
        let f = Vector4::new(
            xh + xc + tau[0],
            yh + yc + tau[1],
            kh + kc + tau[2],
            nh + nc + tau[3],
        );
        let a = self.m_inv * f;
        check_finite("nu_dot", a.iter())?;
        Ok(a)
    }
}

impl<T: Real> Model<T, 8, 4> for NavalVessel<T> {
    /// `ẋ = [ẋ, ẏ, φ̇, ψ̇, u̇, v̇, ṗ, ṙ]` for `x = [x, y, φ, ψ, u, v, p, r]`, `u = τ_e`.
    ///
    /// # Errors
    /// As [`NavalVessel::acceleration`].
    fn derivative(&self, _t: T, x: &SVector<T, 8>, u: &SVector<T, 4>) -> Result<SVector<T, 8>> {
        check_finite("x", x.iter())?;
        let a = self.acceleration(&Vector4::new(x[4], x[5], x[6], x[7]), x[2], u)?;
        let e = kinematics_4dof(x[2], x[3], x[4], x[5], x[6], x[7]);
        Ok(SVector::<T, 8>::from([
            e[0], e[1], e[2], e[3], a[0], a[1], a[2], a[3],
        ]))
    }

    /// `ẋ` under the external force `w`: `[X, Y, K, N]` add to `τ_e` (module documentation).
    ///
    /// # Errors
    /// As [`Model::derivative`]; [`Error::Unsupported`] for a non-zero `Z` or `M`;
    /// [`Error::NonFinite`] for a non-finite `X`, `Y`, `K` or `N`.
    fn derivative_forced(
        &self,
        t: T,
        x: &SVector<T, 8>,
        u: &SVector<T, 4>,
        w: &Vector6<T>,
    ) -> Result<SVector<T, 8>> {
        let f = planar::roll_plane_force(w)?;
        check_finite("w", f.iter())?;
        if planar::is_zero(&f) {
            self.derivative(t, x, u)
        } else {
            self.derivative(t, x, &(u + f))
        }
    }

    fn position_rate(&self, _t: T, x: &SVector<T, 8>, _u: &SVector<T, 4>) -> Result<SVector<T, 8>> {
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

/// The naval vessel on another scalar: [`NavalVessel::new`] in the cast environment; no current (`E = 0`).
impl<T: Real> crate::model::Cast for NavalVessel<T> {
    type On<S: Real> = NavalVessel<S>;

    fn cast<S: Real>(&self) -> Result<NavalVessel<S>> {
        NavalVessel::new(crate::model::Cast::cast(self.environment())?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrators::FixedStep;
    use crate::simulation::simulate;
    use approx::assert_relative_eq;

    fn ship() -> NavalVessel<f64> {
        NavalVessel::new(Environment::default()).unwrap()
    }

    #[test]
    fn straight_run_needs_the_resistance_force() {
        let m = ship();
        let u = NOMINAL_SPEED;
        let x = SVector::<f64, 8>::from([0.0, 0.0, 0.0, 0.0, u, 0.0, 0.0, 0.0]);
        // Thrust X_e = −X_u|u| u² holds the nominal speed exactly.
        let tau = Vector4::new(1.96e3 * u * u, 0.0, 0.0, 0.0);
        let f = m.derivative(0.0, &x, &tau).unwrap();
        for (i, v) in f.iter().enumerate() {
            if i != 0 {
                assert_eq!(*v, 0.0, "xdot[{i}]");
            }
        }
        assert_eq!(f[0], u);
    }

    #[test]
    fn roll_decays_when_unforced() {
        let m = ship();
        let x0 = SVector::<f64, 8>::from([0.0, 0.0, 0.2, 0.0, 0.0, 0.0, 0.0, 0.0]);
        let inputs = [Vector4::zeros(); 2000];
        let mut out = [SVector::<f64, 8>::zeros(); 2001];
        simulate(&m, FixedStep::Rk4, 0.0, 0.05, &x0, &inputs, &mut out).unwrap();
        // At rest the model is a damped roll oscillator.
        assert!(out[2000][2].abs() < 0.02, "phi = {}", out[2000][2]);
        assert!(out.iter().all(|x| x.iter().all(|v| v.is_finite())));
    }

    #[test]
    fn density_scales_the_mass() {
        let m = NavalVessel::new(Environment {
            water_density: MSS_WATER_DENSITY,
            ..Default::default()
        })
        .unwrap();
        assert_relative_eq!(m.mass(), 357.0 * 1014.0);
        assert!(
            NavalVessel::new(Environment {
                water_density: -1.0,
                ..Default::default()
            })
            .is_err()
        );
        let x = SVector::<f64, 8>::from([0.0, 0.0, 0.0, 0.0, 8.0, f64::NAN, 0.0, 0.0]);
        assert!(m.derivative(0.0, &x, &Vector4::zeros()).is_err());
    }

    #[test]
    fn external_force_adds_to_the_external_input() {
        use crate::model::planar::testing::check_forced;
        use crate::model::testing::Rng;
        let mut rng = Rng::new(0x4a7a1);
        let m = ship();
        // M by hand from navalvessel.m (order u, v, p, r).
        let mass = 357.0 * 1025.0;
        let (xg, zg) = (-3.38, -(3.36 - 2.3));
        let m_dim = Matrix4::new(
            mass + 17400.0,
            0.0,
            0.0,
            0.0,
            0.0,
            mass + 393000.0,
            -(mass * zg - 296000.0),
            mass * xg + 1400000.0,
            0.0,
            -(mass * zg + 296000.0),
            2.3763e6 + 774000.0,
            0.0,
            0.0,
            mass * xg - 538000.0,
            0.0,
            47.934e6 + 38.7e6,
        );
        assert_relative_eq!(*m.mass_matrix(), m_dim, max_relative = 1e-14);
        for _ in 0..20 {
            let x = SVector::<f64, 8>::from_fn(|i, _| match i {
                2 => rng.uniform(-0.2, 0.2),
                4 => rng.uniform(2.0, 10.0),
                5 => rng.uniform(-1.0, 1.0),
                6 | 7 => rng.uniform(-0.05, 0.05),
                _ => rng.uniform(-100.0, 100.0),
            });
            let tau = Vector4::from_fn(|_, _| rng.uniform(-1e4, 1e4));
            let f = Vector4::from_fn(|i, _| rng.uniform(-1e4, 1e4) * if i < 2 { 1.0 } else { 1e2 });
            check_forced(&m, &x, &tau, [4, 5, 6, 7], [0, 1, 3, 5], &m_dim, &f);
            let w = Vector6::new(f[0], f[1], 0.0, f[2], 0.0, f[3]);
            assert_eq!(
                m.derivative_forced(0.0, &x, &tau, &w).unwrap(),
                m.derivative(0.0, &x, &(tau + f)).unwrap()
            );
        }
    }

    #[test]
    fn runs_in_f32() {
        let m = NavalVessel::<f32>::new(Environment::default()).unwrap();
        let x = SVector::<f32, 8>::from([0.0, 0.0, 0.05, 0.0, 8.0, 0.3, 0.01, 0.01]);
        let f = m
            .derivative(0.0, &x, &Vector4::new(1e4, 1e4, 0.0, 1e5))
            .unwrap();
        assert!(f.iter().all(|v| v.is_finite()));
    }
}

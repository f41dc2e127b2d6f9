//! The Deep Submergence Rescue Vehicle (DSRV), a 5.0 m submersible, in the pitch plane: a
//! linear heave–pitch model at constant forward speed with a stern plane (Healey, *Marine
//! Vehicle Dynamics*, lecture notes and problem sets, Naval Postgraduate School, Monterey 1992;
//! implemented as MSS `CRAFT/AUV/models/DSRV.m`, Fossen 2001/2024).
//!
//! ```text
//! ⎡ m − Z_ẇ   −Z_q̇  ⎤ ⎡ẇ⎤   ⎡ Z_w w + Z_q q              + Z_δ δ_s ⎤
//! ⎣ −M_ẇ   I_y − M_q̇ ⎦ ⎣q̇⎦ = ⎣ M_w w + M_q q + M_θ θ      + M_δ δ_s ⎦
//! ẋ = U₀ cos θ + w sin θ,   ż = −U₀ sin θ + w cos θ,   θ̇ = q
//! ```
//!
//! with the cruise speed `U₀ = 4.11 m/s` (8 knots), `M_θ = −0.156276/U²`, `U = √(U₀² + w²)`, and
//! the stern plane saturated at `|δ_s| ≤ 30°`. The coefficients (`m = 0.036391`,
//! `I_y = 0.001925`, `Z_w = −0.043938`, …) are Healey's non-dimensional (prime-system) values;
//! as in MSS they multiply the dimensional `w` (m/s), `q` (rad/s) and `θ` (rad) directly, so the
//! model is Healey's linear model with its time and velocity scales set to one (it is *not* the
//! dimensional model `½ρL³ (m′ − Z′_ẇ) ẇ = ½ρL²U Z′_w w + …`). We keep MSS's equations so that
//! MSS results carry over; the coefficients are only valid near `U₀`.
//!
//! ## Differences from MSS
//! * **State order.** `x = [x, z, θ, w, q]` (`[η; ν]`, position first; MSS: `[w, q, x, z, θ]`).
//! * The cruise speed is a constructor argument (default MSS's 4.11 m/s); the coefficients are
//!   not rescaled with it.
//!
//! ## External force (not in MSS)
//! Because the model's left-hand side has its scales set to one, a force in newtons has no
//! place in it as it stands. [`Model::derivative_forced`] takes the heave force `Z` (N) and the
//! pitch moment `M` (N·m) of `w = [X, Y, Z, K, M, N]` through the vehicle's **dimensional**
//! inertia in Healey's prime system (`m = ½ρL³ m′`, `Z_ẇ = ½ρL³ Z′_ẇ`, `Z_q̇ = ½ρL⁴ Z′_q̇`,
//! `M_ẇ = ½ρL⁴ M′_ẇ`, `I_y = ½ρL⁵ I′_y`, `M_q̇ = ½ρL⁵ M′_q̇`), the inertia of the left-hand side
//! above made dimensional:
//!
//! ```text
//! M Δ[ẇ, q̇] = [Z, M],   M = ½ρL³ [m′ − Z′_ẇ, −L Z′_q̇; −L M′_ẇ, L² (I′_y − M′_q̇)]
//! ```
//!
//! (kg, kg·m, kg·m²) with `L = 5.0 m` (DSRV.m's normalisation length, [`LENGTH`]) and
//! `ρ = 1025 kg/m³` unless set with [`Dsrv::with_water_density`]: `m ≈ 2.33 t`. This is an
//! assumption of this crate (MSS has no external force), consistent with the model's own
//! left-hand side up to its missing scales. The model has no surge, sway, roll or yaw
//! dynamics, so `X`, `Y`, `K` and `N` are refused ([`Error::Unsupported`]); the accelerations
//! without `w` do not depend on `ρ`.

use nalgebra::{Matrix2, SVector, Vector1, Vector6};

use crate::error::{Error, Result, check_finite};
use crate::model::Model;
use crate::model::planar;
use crate::model::{InputSpec, Quantity, Role, Signature};
use crate::real::{Real, cst, to_f64};

/// Names of the five states `[x, z, θ, w, q]` (m, m, rad, m/s, rad/s).
pub const STATE_NAMES: [&str; 5] = ["x", "z", "theta", "w", "q"];
/// Name of the input: the stern-plane angle (rad).
pub const INPUT_NAMES: [&str; 1] = ["delta_s"];

/// Names, units and roles of the DSRV: `x = [x, z, θ, w, q]`, `u = [δ_s]` (rad, ±30°).
pub const SIGNATURE: Signature = Signature::plain(
    "dsrv",
    &[
        Quantity::new("x", "m", Role::North),
        Quantity::new("z", "m", Role::Down),
        Quantity::new("theta", "rad", Role::Pitch),
        Quantity::new("w", "m/s", Role::Heave),
        Quantity::new("q", "rad/s", Role::PitchRate),
    ],
    &[InputSpec::limited(
        "delta_s",
        "rad",
        Role::SternPlane,
        -30.0 * core::f64::consts::PI / 180.0,
        30.0 * core::f64::consts::PI / 180.0,
        -1,
    )],
    3,
);

/// The normalisation length `L = 5.0 m` of DSRV.m (the vehicle's length).
pub const LENGTH: f64 = 5.0;

/// The DSRV pitch-plane model (Healey 1992; MSS `DSRV`), `Model<T, 5, 1>`.
///
/// State `x = [x, z, θ, w, q]` (m, m, rad, m/s, rad/s), input `u = [δ_s]` (rad, saturated at
/// ±30°). The 2×2 mass matrix and its inverse are computed in [`new`](Dsrv::new). See the
/// [module documentation](self) for the equations.
///
/// # Example
/// ```
/// use marine_core::models::dsrv::Dsrv;
/// use marine_core::model::Model;
/// use nalgebra::{SVector, Vector1};
///
/// let dsrv = Dsrv::default();
/// let x = SVector::<f64, 5>::zeros();
/// let xdot = dsrv.derivative(0.0, &x, &Vector1::new(0.1)).unwrap();
/// approx::assert_relative_eq!(xdot[0], 4.11); // cruising at U₀
/// assert!(xdot[4] < 0.0); // a positive stern plane pitches the bow down (M_δ < 0)
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dsrv<T: Real = f64> {
    /// Cruise speed `U₀` (m/s); MSS: 4.11 m/s = 8 knots.
    u0: T,
    /// `[m − Z_ẇ, −Z_q̇; −M_ẇ, I_y − M_q̇]` and its inverse (DSRV.m; Healey 1992).
    m: Matrix2<T>,
    m_inv: Matrix2<T>,
    /// `Z_w, Z_q, Z_δ, M_w, M_q, M_δ` and `M_θ U²` (DSRV.m; Healey 1992).
    z_w: T,
    z_q: T,
    z_delta: T,
    m_w: T,
    m_q: T,
    m_delta: T,
    m_theta_u2: T,
    /// Stern-plane limit 30° (rad).
    delta_max: T,
    /// Water density `ρ` (kg/m³) and the inverse of the dimensional inertia (module
    /// documentation) for an external force.
    rho: T,
    m_dim_inv: Matrix2<T>,
}

impl<T: Real> Default for Dsrv<T> {
    /// MSS's DSRV at `U₀ = 4.11 m/s`.
    fn default() -> Self {
        Self::build(cst(4.11))
    }
}

impl<T: Real> Dsrv<T> {
    /// Builds the model at the cruise speed `u0` (m/s; MSS: 4.11).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] unless `u0 > 0`; [`Error::NonFinite`] for a non-finite `u0`.
    pub fn new(u0: T) -> Result<Self> {
        check_finite("U0", [u0].iter())?;
        if u0 <= T::zero() {
            return Err(Error::OutOfRange {
                name: "U0",
                value: to_f64(u0),
                expected: "> 0",
            });
        }
        Ok(Self::build(u0))
    }

    /// The model at a validated `u0`; the constant 2×2 mass matrix is inverted in closed form
    /// (its determinant, 2.376·10⁻⁴, is a constant of the model).
    fn build(u0: T) -> Self {
        let c = |x: f64| cst::<T>(x);
        let (iy, mass) = (c(0.001925), c(0.036391));
        let (m_qdot, z_qdot, m_wdot, z_wdot) =
            (c(-0.001573), c(-0.000130), c(-0.000146), c(-0.031545));
        let (m11, m12, m21, m22) = (mass - z_wdot, -z_qdot, -m_wdot, iy - m_qdot);
        let m = Matrix2::new(m11, m12, m21, m22);
        let det = m11 * m22 - m12 * m21;
        let m_inv = Matrix2::new(m22, -m12, -m21, m11) / det;
        let mut dsrv = Self {
            u0,
            m,
            m_inv,
            z_w: c(-0.043938),
            z_q: c(-0.017455),
            z_delta: c(0.027695),
            m_w: c(0.011175),
            m_q: c(-0.01131),
            m_delta: c(-0.012797),
            m_theta_u2: c(-0.156276),
            delta_max: c(30.0) * T::pi() / c(180.0),
            rho: planar::default_water_density(),
            m_dim_inv: Matrix2::zeros(),
        };
        dsrv.m_dim_inv = dsrv.closed_form_inertia_inverse();
        dsrv
    }

    planar::water_density_builder!("DSRV", dimensional_mass_matrix, Matrix2<T>);

    /// The dimensional inertia `M = ½ρL³ [m′ − Z′_ẇ, −L Z′_q̇; −L M′_ẇ, L² (I′_y − M′_q̇)]`
    /// (kg, kg·m, kg·m²) with `L` = [`LENGTH`]: `M Δ[ẇ, q̇] = [Z, M]` for an external force
    /// (module documentation).
    pub fn dimensional_mass_matrix(&self) -> Matrix2<T> {
        planar::prime_mass_dimensional(&self.m, self.rho, cst(LENGTH), [false, true])
    }

    /// The inverse of [`Dsrv::dimensional_mass_matrix`] by Cramer's rule, as nalgebra's
    /// `try_inverse` of a 2×2 matrix computes it (its determinant is `(½ρL³)² L²` times the
    /// constant 2.376·10⁻⁴ of the model, never zero for `ρ > 0`).
    fn closed_form_inertia_inverse(&self) -> Matrix2<T> {
        let m = self.dimensional_mass_matrix();
        let det = m[(0, 0)] * m[(1, 1)] - m[(1, 0)] * m[(0, 1)];
        Matrix2::new(m[(1, 1)], -m[(0, 1)], -m[(1, 0)], m[(0, 0)]) / det
    }

    /// The cruise speed `U₀` (m/s).
    pub fn cruise_speed(&self) -> T {
        self.u0
    }

    /// The 2×2 mass matrix `[m − Z_ẇ, −Z_q̇; −M_ẇ, I_y − M_q̇]` (non-dimensional, as MSS).
    pub fn mass_matrix(&self) -> &Matrix2<T> {
        &self.m
    }

    /// The stern-plane limit 30° (rad).
    pub fn input_limit(&self) -> T {
        self.delta_max
    }

    /// The speed `U = √(U₀² + w²)` (m/s), MSS's second output.
    pub fn speed(&self, x: &SVector<T, 5>) -> T {
        (self.u0 * self.u0 + x[3] * x[3]).sqrt()
    }

    /// `[ẇ, q̇]` for the state `x` and the stern-plane angle `δ_s` (rad, saturated at ±30°).
    pub fn acceleration(&self, x: &SVector<T, 5>, delta_s: T) -> nalgebra::Vector2<T> {
        let (theta, w, q) = (x[2], x[3], x[4]);
        let d = delta_s.max(-self.delta_max).min(self.delta_max);
        let u = self.speed(x);
        let m_theta = self.m_theta_u2 / (u * u);
        let z = self.z_q * q + self.z_w * w + self.z_delta * d;
        let m = self.m_q * q + self.m_w * w + m_theta * theta + self.m_delta * d;
        self.m_inv * nalgebra::Vector2::new(z, m)
    }
}

impl<T: Real> Model<T, 5, 1> for Dsrv<T> {
    /// `ẋ = [U₀ cos θ + w sin θ, −U₀ sin θ + w cos θ, q, ẇ, q̇]`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite state or input.
    #[inline]
    fn derivative(&self, _t: T, x: &SVector<T, 5>, u: &Vector1<T>) -> Result<SVector<T, 5>> {
        planar::check_state_and_input!(x, u);
        let (theta, w, q) = (x[2], x[3], x[4]);
        let (s, c) = theta.sin_cos();
        let a = self.acceleration(x, u[0]);
        Ok(SVector::<T, 5>::from_column_slice(&[
            c * self.u0 + s * w,
            -s * self.u0 + c * w,
            q,
            a[0],
            a[1],
        ]))
    }

    /// `ẋ` under the external force `w`: `[ẇ, q̇]` gain `M⁻¹ [Z, M]` with the dimensional
    /// inertia of the module documentation.
    ///
    /// # Errors
    /// As [`Model::derivative`]; [`Error::Unsupported`] for a non-zero `X`, `Y`, `K` or `N`;
    /// [`Error::NonFinite`] for a non-finite `Z` or `M`.
    fn derivative_forced(
        &self,
        t: T,
        x: &SVector<T, 5>,
        u: &Vector1<T>,
        w: &Vector6<T>,
    ) -> Result<SVector<T, 5>> {
        let f = planar::vertical_plane_force(w)?;
        let mut xdot = self.derivative(t, x, u)?;
        planar::add_acceleration(&mut xdot, [3, 4], &self.m_dim_inv, &f)?;
        Ok(xdot)
    }

    fn position_len(&self) -> usize {
        3
    }

    fn signature(&self) -> Signature {
        SIGNATURE
    }
}

planar::cast_at_speed_and_density!(
    Dsrv,
    "The DSRV on another scalar: [`Dsrv::new`] at the cast cruise speed `U₀` (m/s) with the cast \
     water density (kg/m³); no current (`E = 0`)."
);

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn closed_form_and_saturation() {
        let m = Dsrv::default();
        let x = SVector::<f64, 5>::from_column_slice(&[1.0, 2.0, 0.05, 0.1, -0.02]);
        let f = m.derivative(0.0, &x, &Vector1::new(0.1)).unwrap();
        // Cramer's rule on the 2×2 system, as DSRV.m.
        let (m11, m12, m21, m22) = (0.036391 + 0.031545, 0.000130, 0.000146, 0.001925 + 0.001573);
        let u2 = 4.11f64 * 4.11 + 0.01;
        let z = -0.017455 * -0.02 + -0.043938 * 0.1 + 0.027695 * 0.1;
        let mm = -0.01131 * -0.02 + 0.011175 * 0.1 - 0.156276 / u2 * 0.05 - 0.012797 * 0.1;
        let det = m11 * m22 - m12 * m21;
        assert_relative_eq!(f[3], (m22 * z - m12 * mm) / det, max_relative = 1e-12);
        assert_relative_eq!(f[4], (-m21 * z + m11 * mm) / det, max_relative = 1e-12);
        assert_relative_eq!(f[2], -0.02);
        assert_relative_eq!(m.speed(&x), u2.sqrt());
        let lim = m.input_limit();
        assert_relative_eq!(lim, 30f64.to_radians());
        let a = m.derivative(0.0, &x, &Vector1::new(2.0)).unwrap();
        let b = m.derivative(0.0, &x, &Vector1::new(lim)).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn unforced_pitch_motion_is_stable() {
        // The linear heave–pitch dynamics (M_θ < 0 restoring) decay to rest.
        let m = Dsrv::default();
        let mut x = SVector::<f64, 5>::from_column_slice(&[0.0, 0.0, 0.2, 0.3, 0.1]);
        let h = 0.05;
        for _ in 0..4000 {
            let k1 = m.derivative(0.0, &x, &Vector1::zeros()).unwrap();
            let k2 = m
                .derivative(0.0, &(x + k1 * (h / 2.0)), &Vector1::zeros())
                .unwrap();
            let k3 = m
                .derivative(0.0, &(x + k2 * (h / 2.0)), &Vector1::zeros())
                .unwrap();
            let k4 = m.derivative(0.0, &(x + k3 * h), &Vector1::zeros()).unwrap();
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        }
        assert!(
            x[2].abs() < 1e-3 && x[3].abs() < 1e-3 && x[4].abs() < 1e-3,
            "{x}"
        );
    }

    #[test]
    fn external_force_through_the_dimensional_inertia() {
        use crate::model::planar::testing::check_forced;
        use crate::model::testing::Rng;
        let mut rng = Rng::new(0xd5);
        for rho in [1025.0, 1000.0] {
            let m = Dsrv::default().with_water_density(rho).unwrap();
            // ½ρL³ [m′ − Z′_ẇ, −L Z′_q̇; −L M′_ẇ, L² (I′_y − M′_q̇)] by hand from DSRV.m.
            let (l, k) = (5.0, 0.5 * rho * 125.0);
            let m_dim = Matrix2::new(
                k * (0.036391 + 0.031545),
                k * l * 0.000130,
                k * l * 0.000146,
                k * l * l * (0.001925 + 0.001573),
            );
            assert_relative_eq!(m.dimensional_mass_matrix(), m_dim, max_relative = 1e-14);
            assert_relative_eq!(k * 0.036391 * 1025.0 / rho, 2331.3, max_relative = 1e-4); // m (kg)
            for _ in 0..20 {
                let x = SVector::<f64, 5>::from_fn(|i, _| match i {
                    2 => rng.uniform(-0.3, 0.3),
                    3 => rng.uniform(-0.5, 0.5),
                    4 => rng.uniform(-0.1, 0.1),
                    _ => rng.uniform(-50.0, 50.0),
                });
                let f = nalgebra::Vector2::new(rng.uniform(-1e3, 1e3), rng.uniform(-5e3, 5e3));
                let u = Vector1::new(rng.uniform(-0.6, 0.6));
                check_forced(&m, &x, &u, [3, 4], [2, 4], &m_dim, &f);
            }
        }
        // The unforced derivative does not depend on ρ.
        let x = SVector::<f64, 5>::from_column_slice(&[1.0, 2.0, 0.05, 0.1, -0.02]);
        let a = Dsrv::default()
            .derivative(0.0, &x, &Vector1::new(0.1))
            .unwrap();
        let b = Dsrv::default()
            .with_water_density(1000.0)
            .unwrap()
            .derivative(0.0, &x, &Vector1::new(0.1))
            .unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn water_density_is_checked_and_cast() {
        use crate::model::Cast;
        let d = Dsrv::<f64>::default();
        assert_eq!(d.water_density(), 1025.0);
        for rho in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(d.with_water_density(rho).is_err());
        }
        assert!(matches!(
            d.with_water_density(0.0),
            Err(Error::OutOfRange { name: "rho", .. })
        ));
        let d32: Dsrv<f32> = d.with_water_density(998.0).unwrap().cast().unwrap();
        assert_eq!(d32.water_density(), 998.0);
        // The default's closed-form inverse is the builder's, bit for bit.
        assert_eq!(d, d.with_water_density(1025.0).unwrap());
    }

    #[test]
    fn errors_and_f32() {
        assert!(Dsrv::<f64>::new(0.0).is_err());
        assert!(Dsrv::<f64>::new(f64::NAN).is_err());
        let m = Dsrv::default();
        let mut x = SVector::<f64, 5>::zeros();
        x[3] = f64::INFINITY;
        assert!(m.derivative(0.0, &x, &Vector1::zeros()).is_err());
        let m32 = Dsrv::<f32>::new(4.11).unwrap();
        let f = m32
            .derivative(0.0, &SVector::<f32, 5>::zeros(), &Vector1::new(0.1))
            .unwrap();
        assert!((f[0] - 4.11).abs() < 1e-5);
        assert_relative_eq!(Dsrv::new(3.0).unwrap().cruise_speed(), 3.0);
    }
}

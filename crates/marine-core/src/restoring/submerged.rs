//! Restoring forces of a submerged body (Fossen 2021, §4.1; seed slides pp. 34–37; Antonelli
//! §2.5, eqs. 2.45–2.47; MSS `gRvect`, `gvect`).
//!
//! In `{n}` the weight `f_gⁿ = [0, 0, W]` acts at the CG and the buoyancy `f_bⁿ = [0, 0, −B]` at
//! the CB (z down). With `R = R_bⁿ` mapping `{b}` to `{n}`, in `{b}` they are `Rᵀ f_gⁿ` and
//! `Rᵀ f_bⁿ`, and the left-hand-side restoring vector about CO is
//!
//! ```text
//! g(R) = −⎡ Rᵀ (f_gⁿ + f_bⁿ)             ⎤ = ⎡ −(W − B) k          ⎤ ,   k = Rᵀ e₃ = [R₃₁, R₃₂, R₃₃]ᵀ
//!         ⎣ r_g × Rᵀ f_gⁿ + r_b × Rᵀ f_bⁿ ⎦   ⎣ k × (W r_g − B r_b) ⎦
//! ```
//!
//! `k` is the direction of gravity (down) seen in `{b}`; for zyx Euler angles
//! `k = [−sθ, cθ sφ, cθ cφ]`. The function taking `R` serves every attitude representation (build
//! `R` from a unit quaternion with `UnitQuaternion::to_rotation_matrix`).

use nalgebra::{Matrix3, Matrix6, Matrix6x4, Vector3, Vector4, Vector6};

use super::check_positive;
use crate::environment::Environment;
use crate::error::{Result, check_finite};
use crate::math::skew;
use crate::real::Real;

/// The restoring vector of a submerged body from the rotation matrix `R` (`{b}` to `{n}`):
///
/// ```text
/// g(R) = [ −(W − B) k ;  k × (W r_g − B r_b) ],    k = [R₃₁, R₃₂, R₃₃]ᵀ
/// ```
///
/// `W = m g` and `B = ρ g ∇` in N, `r_g`, `r_b` the CG and CB relative to CO in `{b}` (m); the
/// result is in N (rows 1–3) and N·m (rows 4–6), on the left-hand side. No validation (plain
/// math; see [`SubmergedBody`] for a checked set of parameters). MSS: `gRvect(W,B,R,r_bg,r_bb)`,
/// same argument order.
///
/// # Example
/// ```
/// use marine_core::restoring::restoring_rotation;
/// use marine_core::kinematics::euler;
/// use nalgebra::Vector3;
/// let (w, b) = (1000.0, 1010.0);                 // 10 N positively buoyant
/// let r = euler::rotation(&Vector3::new(0.0, 0.0, 1.0));
/// let g = restoring_rotation(w, b, &r, &Vector3::new(0.0, 0.0, 0.1), &Vector3::zeros());
/// approx::assert_relative_eq!(g[2], 10.0);      // g₃ = −(W − B): the net force pulls up
/// ```
#[doc(alias = "gRvect")]
#[inline(always)]
pub fn restoring_rotation<T: Real>(
    weight: T,
    buoyancy: T,
    r: &Matrix3<T>,
    r_g: &Vector3<T>,
    r_b: &Vector3<T>,
) -> Vector6<T> {
    let k = Vector3::new(r[(2, 0)], r[(2, 1)], r[(2, 2)]);
    let f = k * (buoyancy - weight);
    let m = k.cross(&(r_g * weight - r_b * buoyancy));
    Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z)
}

/// The restoring vector of a submerged body from zyx Euler angles `Θ = [φ, θ, ψ]` (rad; ψ is not
/// used), in component form (seed slides p. 36; Antonelli eq. 2.45):
///
/// ```text
///        ⎡ (W − B) sθ                                        ⎤
///        ⎢ −(W − B) cθ sφ                                    ⎥
/// g(η) = ⎢ −(W − B) cθ cφ                                    ⎥
///        ⎢ −(y_g W − y_b B) cθ cφ + (z_g W − z_b B) cθ sφ    ⎥
///        ⎢ (z_g W − z_b B) sθ + (x_g W − x_b B) cθ cφ        ⎥
///        ⎣ −(x_g W − x_b B) cθ sφ − (y_g W − y_b B) sθ       ⎦
/// ```
///
/// Units and sign as [`restoring_rotation`], to which it is identical for `R = R(Θ)`. MSS:
/// `gvect(W,B,theta,phi,r_bg,r_bb)` — note MSS passes θ before φ; here the angles come as the
/// vector `[φ, θ, ψ]`.
///
/// # Example
/// ```
/// use marine_core::restoring::restoring_euler;
/// use nalgebra::Vector3;
/// // Neutrally buoyant, CG 5 cm below CB, rolled 10°: the roll moment W BG_z sin φ rights it.
/// let (w, phi) = (500.0, 10f64.to_radians());
/// let g = restoring_euler(w, w, &Vector3::new(phi, 0.0, 0.0), &Vector3::new(0.0, 0.0, 0.05), &Vector3::zeros());
/// approx::assert_relative_eq!(g[3], w * 0.05 * phi.sin());
/// ```
#[doc(alias = "gvect")]
pub fn restoring_euler<T: Real>(
    weight: T,
    buoyancy: T,
    theta: &Vector3<T>,
    r_g: &Vector3<T>,
    r_b: &Vector3<T>,
) -> Vector6<T> {
    let (sphi, cphi) = theta.x.sin_cos();
    let (sth, cth) = theta.y.sin_cos();
    let wb = weight - buoyancy;
    let mx = r_g.x * weight - r_b.x * buoyancy;
    let my = r_g.y * weight - r_b.y * buoyancy;
    let mz = r_g.z * weight - r_b.z * buoyancy;
    Vector6::new(
        wb * sth,
        -wb * cth * sphi,
        -wb * cth * cphi,
        -my * cth * cphi + mz * cth * sphi,
        mz * sth + mx * cth * cphi,
        -mx * cth * sphi - my * sth,
    )
}

/// The restoring parameters of Antonelli eq. (2.46), the constants in which `g` is linear:
///
/// ```text
/// θ_R = [ W − B,  x_g W − x_b B,  y_g W − y_b B,  z_g W − z_b B ]ᵀ     (N, N·m, N·m, N·m)
/// ```
///
/// # Example
/// ```
/// use marine_core::restoring::{restoring_parameters, restoring_regressor, restoring_rotation};
/// use nalgebra::{Matrix3, Vector3};
/// let (rg, rb) = (Vector3::new(0.1, 0.0, 0.2), Vector3::new(0.0, 0.0, 0.05));
/// let theta_r = restoring_parameters(100.0, 98.0, &rg, &rb);
/// let r = Matrix3::identity();
/// approx::assert_relative_eq!(restoring_regressor(&r) * theta_r, restoring_rotation(100.0, 98.0, &r, &rg, &rb));
/// ```
pub fn restoring_parameters<T: Real>(
    weight: T,
    buoyancy: T,
    r_g: &Vector3<T>,
    r_b: &Vector3<T>,
) -> Vector4<T> {
    let m = r_g * weight - r_b * buoyancy;
    Vector4::new(weight - buoyancy, m.x, m.y, m.z)
}

/// The 6×4 restoring regressor of Antonelli eq. (2.47), `g(R) = Φ_R(R) θ_R` with θ_R from
/// [`restoring_parameters`]:
///
/// ```text
/// Φ_R(R) = ⎡ −k   0₃ₓ₃ ⎤ ,    k = Rᵀ e₃ = [R₃₁, R₃₂, R₃₃]ᵀ  (dimensionless)
///          ⎣ 0₃   S(k) ⎦
/// ```
///
/// (The seed prints the first column as `+Rᵀ z`; with the restoring vector on the left-hand side
/// the force rows are `−(W − B) k`, hence `−k`: verified against eq. 2.45 in the tests.)
pub fn restoring_regressor<T: Real>(r: &Matrix3<T>) -> Matrix6x4<T> {
    let k = Vector3::new(r[(2, 0)], r[(2, 1)], r[(2, 2)]);
    let mut phi = Matrix6x4::zeros();
    phi.fixed_view_mut::<3, 1>(0, 0).copy_from(&(-k));
    phi.fixed_view_mut::<3, 3>(3, 1).copy_from(&skew(&k));
    phi
}

/// The Jacobian `G = ∂g/∂η` of the submerged restoring vector ([`restoring_euler`]) at
/// `φ = θ = 0` (any ψ), so that `g(η) ≈ g(0) + G η` for small roll and pitch:
///
/// ```text
///     ⎡ 0 0 0        0              W − B          0 ⎤
///     ⎢ 0 0 0     −(W − B)            0            0 ⎥
/// G = ⎢ 0 0 0        0                0            0 ⎥
///     ⎢ 0 0 0   z_g W − z_b B         0            0 ⎥
///     ⎢ 0 0 0        0          z_g W − z_b B      0 ⎥
///     ⎣ 0 0 0  −(x_g W − x_b B)  −(y_g W − y_b B)  0 ⎦
/// ```
///
/// (N/rad, N·m/rad). For a neutrally buoyant vehicle with the CG straight below the CB this is
/// `diag(0, 0, 0, W BG_z, W BG_z, 0)` with `BG_z = z_g − z_b` (seed slides p. 37, the small-angle
/// form of `[0, 0, 0, BG_z W cθ sφ, BG_z W sθ, 0]`). `G` is not symmetric in general: it is the
/// Jacobian with respect to Euler angles, not a Hessian of a potential in `η`.
///
/// # Example
/// ```
/// use marine_core::restoring::submerged_restoring_matrix;
/// use nalgebra::{Matrix6, Vector3, Vector6};
/// let w = 1000.0;
/// let g = submerged_restoring_matrix(w, w, &Vector3::new(0.0, 0.0, 0.03), &Vector3::zeros());
/// approx::assert_relative_eq!(g, Matrix6::from_diagonal(&Vector6::new(0.0, 0.0, 0.0, 30.0, 30.0, 0.0)));
/// ```
pub fn submerged_restoring_matrix<T: Real>(
    weight: T,
    buoyancy: T,
    r_g: &Vector3<T>,
    r_b: &Vector3<T>,
) -> Matrix6<T> {
    let p = restoring_parameters(weight, buoyancy, r_g, r_b);
    let mut g = Matrix6::zeros();
    g[(0, 4)] = p[0];
    g[(1, 3)] = -p[0];
    g[(3, 3)] = p[3];
    g[(4, 4)] = p[3];
    g[(5, 3)] = -p[1];
    g[(5, 4)] = -p[2];
    g
}

/// The validated gravity and buoyancy data of a submerged body.
///
/// `weight` `W = m g` and `buoyancy` `B = ρ g ∇` (N, both ≥ 0), the CG `r_g` and the CB `r_b`
/// relative to CO in `{b}` (m). A vehicle is neutrally buoyant when `W = B`; designs usually take
/// `B` slightly larger than `W` so that the vehicle surfaces on a power failure (seed slides
/// p. 36).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubmergedBody<T: Real = f64> {
    weight: T,
    buoyancy: T,
    r_g: Vector3<T>,
    r_b: Vector3<T>,
}

impl<T: Real> SubmergedBody<T> {
    /// Checks `W ≥ 0`, `B ≥ 0` (N) and that every input is finite.
    ///
    /// # Errors
    /// [`Error::NonFinite`](crate::Error::NonFinite) or
    /// [`Error::OutOfRange`](crate::Error::OutOfRange) naming `"weight"`, `"buoyancy"`, `"r_g"` or
    /// `"r_b"`.
    pub fn new(weight: T, buoyancy: T, r_g: Vector3<T>, r_b: Vector3<T>) -> Result<Self> {
        check_positive("weight", weight, true)?;
        check_positive("buoyancy", buoyancy, true)?;
        check_finite("r_g", r_g.iter())?;
        check_finite("r_b", r_b.iter())?;
        Ok(Self::new_unchecked(weight, buoyancy, r_g, r_b))
    }

    /// The same without any check.
    pub fn new_unchecked(weight: T, buoyancy: T, r_g: Vector3<T>, r_b: Vector3<T>) -> Self {
        Self {
            weight,
            buoyancy,
            r_g,
            r_b,
        }
    }

    /// From the mass `m` (kg) and the displaced volume `∇` (m³): `W = m g`, `B = ρ g ∇` with ρ and
    /// g from `env`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`](crate::Error::OutOfRange) for a negative `"mass"` or `"volume"`,
    /// [`Error::NonFinite`](crate::Error::NonFinite); errors of [`Environment::validate`].
    ///
    /// # Example
    /// ```
    /// use marine_core::{restoring::SubmergedBody, Environment};
    /// use nalgebra::Vector3;
    /// let env = Environment::default();
    /// let auv = SubmergedBody::from_mass_and_volume(30.0, 30.0 / 1025.0, Vector3::new(0.0, 0.0, 0.02), Vector3::zeros(), &env).unwrap();
    /// approx::assert_relative_eq!(auv.weight(), auv.buoyancy());   // neutrally buoyant
    /// assert!(SubmergedBody::from_mass_and_volume(30.0, -1.0, Vector3::zeros(), Vector3::zeros(), &env).is_err());
    /// ```
    pub fn from_mass_and_volume(
        mass: T,
        volume: T,
        r_g: Vector3<T>,
        r_b: Vector3<T>,
        env: &Environment<T>,
    ) -> Result<Self> {
        env.validate()?;
        check_positive("mass", mass, true)?;
        check_positive("volume", volume, true)?;
        Self::new(
            mass * env.gravity,
            env.water_density * env.gravity * volume,
            r_g,
            r_b,
        )
    }

    /// `W` (N).
    pub fn weight(&self) -> T {
        self.weight
    }

    /// `B` (N).
    pub fn buoyancy(&self) -> T {
        self.buoyancy
    }

    /// `r_g` (m).
    pub fn r_g(&self) -> &Vector3<T> {
        &self.r_g
    }

    /// `r_b` (m).
    pub fn r_b(&self) -> &Vector3<T> {
        &self.r_b
    }

    /// `g(R)`, see [`restoring_rotation`].
    pub fn restoring(&self, r: &Matrix3<T>) -> Vector6<T> {
        restoring_rotation(self.weight, self.buoyancy, r, &self.r_g, &self.r_b)
    }

    /// `g(η)` from `Θ = [φ, θ, ψ]`, see [`restoring_euler`].
    pub fn restoring_euler(&self, theta: &Vector3<T>) -> Vector6<T> {
        restoring_euler(self.weight, self.buoyancy, theta, &self.r_g, &self.r_b)
    }

    /// θ_R, see [`restoring_parameters`].
    pub fn parameters(&self) -> Vector4<T> {
        restoring_parameters(self.weight, self.buoyancy, &self.r_g, &self.r_b)
    }

    /// The linearisation at `φ = θ = 0`, see [`submerged_restoring_matrix`].
    pub fn restoring_matrix(&self) -> Matrix6<T> {
        submerged_restoring_matrix(self.weight, self.buoyancy, &self.r_g, &self.r_b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Error;
    use crate::kinematics::euler;
    use approx::assert_relative_eq;
    use nalgebra::{UnitQuaternion, Vector6};
    use proptest::prelude::*;

    fn v3(r: f64) -> impl Strategy<Value = Vector3<f64>> {
        prop::array::uniform3(-r..r).prop_map(Vector3::from)
    }

    fn angles() -> impl Strategy<Value = Vector3<f64>> {
        (-3.1..3.1f64, -1.5..1.5f64, -3.1..3.1f64).prop_map(|(a, b, c)| Vector3::new(a, b, c))
    }

    /// The definition, literally: `−[Rᵀ(f_g + f_b); r_g × Rᵀ f_g + r_b × Rᵀ f_b]`.
    fn by_definition(
        w: f64,
        b: f64,
        r: &Matrix3<f64>,
        rg: &Vector3<f64>,
        rb: &Vector3<f64>,
    ) -> Vector6<f64> {
        let fg = r.transpose() * Vector3::new(0.0, 0.0, w);
        let fb = r.transpose() * Vector3::new(0.0, 0.0, -b);
        let f = -(fg + fb);
        let m = -(rg.cross(&fg) + rb.cross(&fb));
        Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z)
    }

    proptest! {
        #[test]
        fn rotation_form_equals_euler_form_and_definition(
            w in 0.0..1e4f64, b in 0.0..1e4f64, rg in v3(2.0), rb in v3(2.0), th in angles(),
        ) {
            let r = euler::rotation(&th);
            let gr = restoring_rotation(w, b, &r, &rg, &rb);
            let tol = 1e-9 * (1.0 + w + b);
            assert_relative_eq!(gr, restoring_euler(w, b, &th, &rg, &rb), epsilon = tol);
            assert_relative_eq!(gr, by_definition(w, b, &r, &rg, &rb), epsilon = tol);
            // Regressor form (Antonelli 2.46–2.47).
            assert_relative_eq!(restoring_regressor(&r) * restoring_parameters(w, b, &rg, &rb), gr, epsilon = tol);
        }

        /// Euler and quaternion callers agree through the rotation matrix.
        #[test]
        fn euler_and_quaternion_inputs_agree(
            w in 0.0..1e4f64, b in 0.0..1e4f64, rg in v3(2.0), rb in v3(2.0), th in angles(),
        ) {
            let q = UnitQuaternion::from_euler_angles(th.x, th.y, th.z);
            let gq = restoring_rotation(w, b, &q.to_rotation_matrix().into_inner(), &rg, &rb);
            assert_relative_eq!(gq, restoring_euler(w, b, &th, &rg, &rb), epsilon = 1e-9 * (1.0 + w + b));
        }

        /// Neutral buoyancy: no net force at any attitude, the moment of slide p. 37; with the
        /// CG also at the CB, nothing at all.
        #[test]
        fn neutrally_buoyant_special_cases(w in 1.0..1e4f64, rg in v3(1.0), rb in v3(1.0), th in angles()) {
            let g = restoring_euler(w, w, &th, &rg, &rb);
            let tol = 1e-9 * w;
            assert_relative_eq!(g.fixed_rows::<3>(0).into_owned(), Vector3::zeros(), epsilon = tol);
            let bg = rg - rb;
            let (sphi, cphi) = th.x.sin_cos();
            let (sth, cth) = th.y.sin_cos();
            let p37 = Vector3::new(
                -bg.y * w * cth * cphi + bg.z * w * cth * sphi,
                bg.z * w * sth + bg.x * w * cth * cphi,
                -bg.x * w * cth * sphi - bg.y * w * sth,
            );
            assert_relative_eq!(g.fixed_rows::<3>(3).into_owned(), p37, epsilon = tol);
            assert_relative_eq!(restoring_euler(w, w, &th, &rg, &rg), Vector6::zeros(), epsilon = tol);
            // CG straight below the CB: [0, 0, 0, BG_z W cθ sφ, BG_z W sθ, 0].
            let rg2 = Vector3::new(rb.x, rb.y, rb.z + bg.z.abs());
            let g2 = restoring_euler(w, w, &th, &rg2, &rb);
            let expect = Vector6::new(0.0, 0.0, 0.0, bg.z.abs() * w * cth * sphi, bg.z.abs() * w * sth, 0.0);
            assert_relative_eq!(g2, expect, epsilon = tol);
        }

        /// With r_g = r_b = r and W ≠ B the net force (W − B) acts at r: moment = r × force on the
        /// craft, i.e. g_moment = r × g_force.
        #[test]
        fn coincident_centres_give_a_pure_point_force(w in 0.0..1e4f64, b in 0.0..1e4f64, r in v3(2.0), th in angles()) {
            let g = restoring_rotation(w, b, &euler::rotation(&th), &r, &r);
            let f = g.fixed_rows::<3>(0).into_owned();
            assert_relative_eq!(g.fixed_rows::<3>(3).into_owned(), r.cross(&f), epsilon = 1e-8 * (1.0 + w + b));
        }

        /// Central finite differences of g(η) at φ = θ = 0 (any ψ) give submerged_restoring_matrix.
        #[test]
        fn linearisation_matches_finite_differences(
            w in 1.0..1e4f64, b in 1.0..1e4f64, rg in v3(1.0), rb in v3(1.0), psi in -3.0..3.0f64,
        ) {
            let h = 1e-6;
            let g = |eta: &Vector6<f64>| restoring_euler(w, b, &Vector3::new(eta[3], eta[4], eta[5]), &rg, &rb);
            let eta0 = Vector6::new(0.3, -1.0, 5.0, 0.0, 0.0, psi);
            let jac = Matrix6::from_fn(|i, j| {
                let mut ep = eta0;
                let mut em = eta0;
                ep[j] += h;
                em[j] -= h;
                (g(&ep)[i] - g(&em)[i]) / (2.0 * h)
            });
            assert_relative_eq!(jac, submerged_restoring_matrix(w, b, &rg, &rb), epsilon = 1e-5 * (w + b));
        }
    }

    #[test]
    fn neutral_vertical_cg_gives_diagonal_g() {
        let body = SubmergedBody::new(
            2000.0,
            2000.0,
            Vector3::new(0.2, -0.1, 0.05),
            Vector3::new(0.2, -0.1, 0.0),
        )
        .unwrap();
        assert_relative_eq!(
            body.restoring_matrix(),
            Matrix6::from_diagonal(&Vector6::new(0.0, 0.0, 0.0, 100.0, 100.0, 0.0)),
            epsilon = 1e-12
        );
    }

    #[test]
    fn bad_inputs_are_named() {
        let env = Environment::<f64>::default();
        let z = Vector3::zeros();
        assert!(matches!(
            SubmergedBody::from_mass_and_volume(1.0, -0.1, z, z, &env),
            Err(Error::OutOfRange { name: "volume", .. })
        ));
        assert!(matches!(
            SubmergedBody::from_mass_and_volume(f64::NAN, 0.1, z, z, &env),
            Err(Error::NonFinite { name: "mass" })
        ));
        assert!(matches!(
            SubmergedBody::new(1.0, 1.0, Vector3::new(0.0, f64::INFINITY, 0.0), z),
            Err(Error::NonFinite { name: "r_g" })
        ));
        assert!(matches!(
            SubmergedBody::new(-1.0, 1.0, z, z),
            Err(Error::OutOfRange { name: "weight", .. })
        ));
    }

    #[test]
    fn works_in_f32() {
        let th = Vector3::new(0.3f32, -0.4, 1.0);
        let (rg, rb) = (
            Vector3::new(0.1f32, 0.02, 0.2),
            Vector3::new(0.0f32, 0.0, 0.05),
        );
        let (w, b) = (980.0f32, 1000.0f32);
        let gr = restoring_rotation(w, b, &euler::rotation(&th), &rg, &rb);
        assert_relative_eq!(gr, restoring_euler(w, b, &th, &rg, &rb), epsilon = 1e-3);
        let phi = restoring_regressor(&euler::rotation(&th));
        assert_relative_eq!(
            phi * restoring_parameters(w, b, &rg, &rb),
            gr,
            epsilon = 1e-3
        );
        let body =
            SubmergedBody::<f32>::from_mass_and_volume(100.0, 0.1, rg, rb, &Environment::default())
                .unwrap();
        assert!(body.restoring_euler(&th).iter().all(|v| v.is_finite()));
    }
}

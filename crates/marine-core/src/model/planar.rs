//! What the lower-DOF ship models of [`crate::models`] share: the horizontal-plane kinematics,
//! the split of an external generalised force `w = [X, Y, Z, K, M, N]` into the components a
//! model has degrees of freedom for, the prime-to-SI mass scaling, and the building blocks of
//! their [`Signature`](super::Signature)s.
//!
//! * Surge–sway–yaw kinematics (`η = [x, y, ψ]`, `ν = [u, v, r]`, m, rad, m/s, rad/s):
//!   `ẋ = u cos ψ − v sin ψ`, `ẏ = u sin ψ + v cos ψ`, `ψ̇ = r` ([`planar_position_rate`]).
//! * Surge–sway–roll–yaw kinematics at `θ = 0`, `q = 0` (`η = [x, y, φ, ψ]`):
//!   `ẋ = u cos ψ − v cos φ sin ψ`, `ẏ = u sin ψ + v cos φ cos ψ`, `φ̇ = p`, `ψ̇ = r cos φ`.
//! * An external force enters a model with `k` degrees of freedom as `Δν̇ = M⁻¹ f`, with `f` the
//!   components of `w` it has degrees of freedom for and `M` its dimensional `k×k` inertia
//!   (rigid body plus added mass; kg, kg·m, kg·m²). The other components are refused with
//!   [`Error::Unsupported`] (a non-zero or NaN value: NaN is not zero), never dropped.

use nalgebra::{SMatrix, SVector, Vector2, Vector3, Vector4, Vector6};

use super::{InputSpec, Quantity, Role};
use crate::error::{Error, Result, check_finite};
use crate::real::{Real, cst};

/// The horizontal-plane part `[X, Y, N]` (N, N, N·m) of a generalised force
/// `w = [X, Y, Z, K, M, N]` in `{b}`, for a surge–sway–yaw model's
/// [`Model::derivative_forced`](super::Model::derivative_forced).
///
/// # Errors
/// [`Error::Unsupported`] when `Z`, `K` or `M` is non-zero (or NaN): a 3-DOF model has no heave,
/// roll or pitch for them to act on (dropping them silently would hide a wave or tether load).
///
/// # Example
/// ```
/// use marine_core::model::horizontal_force;
/// use nalgebra::{Vector3, Vector6};
///
/// let w = Vector6::new(1e3, -2e3, 0.0, 0.0, 0.0, 5e4);
/// assert_eq!(horizontal_force(&w).unwrap(), Vector3::new(1e3, -2e3, 5e4));
/// assert!(horizontal_force(&Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0)).is_err());
/// ```
pub fn horizontal_force<T: Real>(w: &Vector6<T>) -> Result<Vector3<T>> {
    if w[2] == T::zero() && w[3] == T::zero() && w[4] == T::zero() {
        Ok(Vector3::new(w[0], w[1], w[5]))
    } else {
        Err(Error::Unsupported {
            what: "a heave force or a roll or pitch moment (w[2..5] non-zero) on a surge-sway-yaw model",
        })
    }
}

/// The part `[X, Y, K, N]` (N, N, N·m, N·m) of `w = [X, Y, Z, K, M, N]` that a
/// surge–sway–roll–yaw model has degrees of freedom for.
///
/// # Errors
/// [`Error::Unsupported`] when `Z` or `M` is non-zero (or NaN).
pub(crate) fn roll_plane_force<T: Real>(w: &Vector6<T>) -> Result<Vector4<T>> {
    if w[2] == T::zero() && w[4] == T::zero() {
        Ok(Vector4::new(w[0], w[1], w[3], w[5]))
    } else {
        Err(Error::Unsupported {
            what: "a heave force or a pitch moment (w[2] or w[4] non-zero) on a surge-sway-roll-yaw model",
        })
    }
}

/// The part `[Z, M]` (N, N·m) of `w = [X, Y, Z, K, M, N]` that a heave–pitch model has degrees
/// of freedom for.
///
/// # Errors
/// [`Error::Unsupported`] when `X`, `Y`, `K` or `N` is non-zero (or NaN).
pub(crate) fn vertical_plane_force<T: Real>(w: &Vector6<T>) -> Result<Vector2<T>> {
    if [0, 1, 3, 5].iter().all(|&i| w[i] == T::zero()) {
        Ok(Vector2::new(w[2], w[4]))
    } else {
        Err(Error::Unsupported {
            what: "a surge or sway force or a roll or yaw moment (w[0], w[1], w[3] or w[5] non-zero) on a heave-pitch model",
        })
    }
}

/// `true` when every component is exactly zero (the unforced derivative is then returned as it
/// is, bit for bit).
#[inline]
pub(crate) fn is_zero<T: Real, const K: usize>(f: &SVector<T, K>) -> bool {
    f.iter().all(|v| *v == T::zero())
}

/// Adds `Δν̇ = M⁻¹ f` to the rows `rows` of the derivative `xdot` (a no-op for `f = 0`, so that
/// the forced derivative equals the unforced one bit for bit).
///
/// # Errors
/// [`Error::NonFinite`] naming `w` for a non-finite `f`.
#[inline]
pub(crate) fn add_acceleration<T: Real, const NX: usize, const K: usize>(
    xdot: &mut SVector<T, NX>,
    rows: [usize; K],
    m_inv: &SMatrix<T, K, K>,
    f: &SVector<T, K>,
) -> Result<()> {
    check_finite("w", f.iter())?;
    if !is_zero(f) {
        let a = m_inv * f;
        for (k, &i) in rows.iter().enumerate() {
            xdot[i] += a[k];
        }
    }
    Ok(())
}

/// The dimensional inertia `M` (kg, kg·m, kg·m²) of a prime-system mass matrix `M'`:
/// `M_ij = ½ρL³ M'_ij · L^(a_i + a_j)` with `a_i = 1` for an angular velocity (`p`, `q`, `r`) and
/// `0` for a linear one (`u`, `v`, `w`) — the prime masses scale with `½ρL³`, the couplings with
/// `½ρL⁴` and the inertias with `½ρL⁵` (SNAME 1950 prime system; Fossen 2021, Appendix D). Then
/// `M ν̇ = f` for a dimensional force `f` is the prime equation `M' ν̇' = f'` with
/// `f' = f / (½ρU²L²)` (forces) or `f / (½ρU²L³)` (moments).
pub(crate) fn prime_mass_dimensional<T: Real, const K: usize>(
    m_prime: &SMatrix<T, K, K>,
    rho: T,
    length: T,
    angular: [bool; K],
) -> SMatrix<T, K, K> {
    let k3 = cst::<T>(0.5) * rho * length * length * length;
    let s = |i: usize| if angular[i] { length } else { T::one() };
    SMatrix::<T, K, K>::from_fn(|i, j| k3 * m_prime[(i, j)] * s(i) * s(j))
}

/// The inverse of a dimensional inertia.
///
/// # Errors
/// [`Error::NotPositiveDefinite`] naming `M` if it is singular.
pub(crate) fn inertia_inverse<T: Real, const K: usize>(
    m: SMatrix<T, K, K>,
) -> Result<SMatrix<T, K, K>> {
    m.try_inverse()
        .ok_or(Error::NotPositiveDefinite { name: "M" })
}

/// The horizontal-plane position rate `[ẋ, ẏ, ψ̇] = [u cos ψ − v sin ψ, u sin ψ + v cos ψ, r]`
/// (m/s, m/s, rad/s) at the heading `ψ` (rad) for the body velocities `u`, `v` (m/s) and `r`
/// (rad/s): `η̇ = R(ψ) ν` of a surge–sway–yaw model.
///
/// # Example
/// ```
/// use marine_core::model::planar_position_rate;
///
/// let d = planar_position_rate(core::f64::consts::FRAC_PI_2, 2.0, 0.5, 0.01);
/// approx::assert_relative_eq!(d[0], -0.5, epsilon = 1e-15); // heading east: sway points south
/// approx::assert_relative_eq!(d[1], 2.0);
/// assert_eq!(d[2], 0.01);
/// ```
#[inline]
pub fn planar_position_rate<T: Real>(psi: T, u: T, v: T, r: T) -> Vector3<T> {
    let (s, c) = psi.sin_cos();
    Vector3::new(c * u - s * v, s * u + c * v, r)
}

/// `[R(ψ) ν; 0]` of a state `[x, y, ψ, u, v, r, …]` given `(sin ψ, cos ψ)`: the kinematics
/// rows of [`Model::position_rate`](super::Model::position_rate) of a surge–sway–yaw model.
#[inline(always)]
pub(crate) fn position_rate_sc<T: Real, const N: usize>(
    s: T,
    c: T,
    x: &SVector<T, N>,
) -> SVector<T, N> {
    let mut d = SVector::<T, N>::zeros();
    d[0] = c * x[3] - s * x[4];
    d[1] = s * x[3] + c * x[4];
    d[2] = x[5];
    d
}

/// `ẋ = [R(ψ) ν; ν̇]` of a state `[x, y, ψ, u, v, r]` given `(sin ψ, cos ψ)`, `ν = [u, v, r]`
/// and the acceleration `ν̇`.
///
/// # Errors
/// [`Error::NonFinite`] naming `x or u` if the derivative is not finite.
#[inline(always)]
pub(crate) fn rates_3dof_sc<T: Real>(
    s: T,
    c: T,
    nu: &Vector3<T>,
    a: &Vector3<T>,
) -> Result<SVector<T, 6>> {
    let xdot = SVector::<T, 6>::new(
        c * nu.x - s * nu.y,
        s * nu.x + c * nu.y,
        nu.z,
        a.x,
        a.y,
        a.z,
    );
    if crate::real::all_finite(xdot.iter()) {
        Ok(xdot)
    } else {
        Err(Error::NonFinite { name: "x or u" })
    }
}

/// [`position_rate_sc`] for a state `[x, y, ψ, u, v, r, …]`, after checking that it is finite.
///
/// # Errors
/// [`Error::NonFinite`] naming `x`.
#[inline]
pub(crate) fn checked_position_rate<T: Real, const N: usize>(
    x: &SVector<T, N>,
) -> Result<SVector<T, N>> {
    check_finite("x", x.iter())?;
    let (s, c) = x[2].sin_cos();
    Ok(position_rate_sc(s, c, x))
}

/// Returns [`Error::NonFinite`] naming `x` or `u` unless the state `x` and the input `u` are
/// finite (in a function returning [`Result`]; the two checks written out, as before).
macro_rules! check_state_and_input {
    ($x:expr, $u:expr) => {
        crate::error::check_finite("x", $x.iter())?;
        crate::error::check_finite("u", $u.iter())?;
    };
}
pub(crate) use check_state_and_input;

/// 4-DOF kinematics `[ẋ, ẏ, φ̇, ψ̇]` at `θ = 0`, `q = 0`: `ẋ = u cos ψ − v cos φ sin ψ`,
/// `ẏ = u sin ψ + v cos φ cos ψ`, `φ̇ = p`, `ψ̇ = r cos φ` (m/s, rad/s).
#[inline]
pub(crate) fn kinematics_4dof<T: Real>(phi: T, psi: T, u: T, v: T, p: T, r: T) -> Vector4<T> {
    let (sp, cp) = psi.sin_cos();
    let cphi = phi.cos();
    Vector4::new(u * cp - v * cphi * sp, u * sp + v * cphi * cp, p, r * cphi)
}

/// `[ẋ, ẏ, φ̇, ψ̇, 0, …]` of a state `[x, y, φ, ψ, u, v, p, r, …]` ([`kinematics_4dof`]).
#[inline]
pub(crate) fn position_rate_4dof<T: Real, const N: usize>(x: &SVector<T, N>) -> SVector<T, N> {
    let e = kinematics_4dof(x[2], x[3], x[4], x[5], x[6], x[7]);
    let mut d = SVector::<T, N>::zeros();
    d.fixed_rows_mut::<4>(0).copy_from(&e);
    d
}

/// The horizontal speed `U = √(u² + v²)` (m/s).
#[inline]
pub(crate) fn speed<T: Real>(u: T, v: T) -> T {
    (u * u + v * v).sqrt()
}

/// The states `[x, y, ψ, u, v, r]` (m, m, rad, m/s, m/s, rad/s) of a surge–sway–yaw model.
pub(crate) const SURGE_SWAY_YAW: [Quantity; 6] = [
    Quantity::new("x", "m", Role::North),
    Quantity::new("y", "m", Role::East),
    Quantity::new("psi", "rad", Role::Yaw),
    Quantity::new("u", "m/s", Role::Surge),
    Quantity::new("v", "m/s", Role::Sway),
    Quantity::new("r", "rad/s", Role::YawRate),
];

/// The states `[x, y, φ, ψ, u, v, p, r]` (m, m, rad, rad, m/s, m/s, rad/s, rad/s) of a
/// surge–sway–roll–yaw model.
pub(crate) const SURGE_SWAY_ROLL_YAW: [Quantity; 8] = [
    Quantity::new("x", "m", Role::North),
    Quantity::new("y", "m", Role::East),
    Quantity::new("phi", "rad", Role::Roll),
    Quantity::new("psi", "rad", Role::Yaw),
    Quantity::new("u", "m/s", Role::Surge),
    Quantity::new("v", "m/s", Role::Sway),
    Quantity::new("p", "rad/s", Role::RollRate),
    Quantity::new("r", "rad/s", Role::YawRate),
];

/// The yaw moment `N` (N·m) of `w = [X, Y, Z, K, M, N]`, for a constant-speed heading model.
///
/// # Errors
/// [`Error::Unsupported`] when `X`, `Y`, `Z`, `K` or `M` is non-zero (or NaN).
pub(crate) fn yaw_moment<T: Real>(w: &Vector6<T>) -> Result<T> {
    if w.iter().take(5).all(|v| *v == T::zero()) {
        Ok(w[5])
    } else {
        Err(Error::Unsupported {
            what: "a force or a roll or pitch moment (w[0..5] non-zero) on a constant-speed heading model",
        })
    }
}

/// The rudder-angle state `δ` (rad).
pub(crate) const RUDDER_STATE: Quantity = Quantity::new("delta", "rad", Role::Rudder);
/// The shaft-speed state `n` (rad/s).
pub(crate) const SHAFT_STATE: Quantity = Quantity::new("n", "rad/s", Role::Shaft);

/// The states `[x, y, ψ, u, v, r, δ]` of a surge–sway–yaw ship with a rudder servo.
pub(crate) const SURGE_SWAY_YAW_RUDDER: [Quantity; 7] = states(&SURGE_SWAY_YAW, &[RUDDER_STATE]);

/// `head` followed by `tail`, as a constant array of `N = head.len() + tail.len()` states
/// (a mismatch fails to compile).
pub(crate) const fn states<const N: usize>(head: &[Quantity], tail: &[Quantity]) -> [Quantity; N] {
    assert!(
        head.len() + tail.len() == N,
        "states: N must be head.len() + tail.len()"
    );
    let mut out = [RUDDER_STATE; N];
    let mut i = 0;
    while i < head.len() {
        out[i] = head[i];
        i += 1;
    }
    let mut j = 0;
    while j < tail.len() {
        out[i + j] = tail[j];
        j += 1;
    }
    out
}

/// The rudder command `δ_c` (rad), saturated at `±max_deg` degrees, with the sign convention
/// `sign` (+1: a positive rudder turns to starboard).
pub(crate) const fn rudder_command(max_deg: f64, sign: i8) -> InputSpec {
    InputSpec::limited(
        "delta_c",
        "rad",
        Role::Rudder,
        -max_deg * core::f64::consts::PI / 180.0,
        max_deg * core::f64::consts::PI / 180.0,
        sign,
    )
}

/// A shaft-speed command `name` (rad/s) with the role `role`, saturated at `±max_rpm` rpm.
pub(crate) const fn shaft_command(
    name: &'static str,
    role: Role,
    max_rpm: f64,
    sign: i8,
) -> InputSpec {
    InputSpec::limited(
        name,
        "rad/s",
        role,
        -max_rpm * core::f64::consts::PI / 30.0,
        max_rpm * core::f64::consts::PI / 30.0,
        sign,
    )
}

/// The accessors of a ship's rudder servo (field `rudder: RudderServo<T>`): `rudder()`,
/// `max_rudder_angle()` and `max_rudder_rate()`, documented with the servo's doc and the limits
/// (`" = 40°"`, `" = 5°/s"`, or `""`).
macro_rules! rudder_accessors {
    ($servo_doc:expr, $angle:literal, $rate:literal) => {
        #[doc = $servo_doc]
        pub fn rudder(&self) -> &crate::models::rudder::RudderServo<T> {
            &self.rudder
        }

        #[doc = concat!("The maximum rudder angle `δ_max`", $angle, " (rad).")]
        pub fn max_rudder_angle(&self) -> T {
            self.rudder.max_angle
        }

        #[doc = concat!("The maximum rudder rate `δ̇_max`", $rate, " (rad/s).")]
        pub fn max_rudder_rate(&self) -> T {
            self.rudder.max_rate
        }
    };
}
pub(crate) use rudder_accessors;

/// The water density accessor and builder of a prime-system model without an
/// [`Environment`](crate::Environment) (fields `rho: T` and `m_dim_inv`, the inverse of the
/// dimensional inertia returned by the method `$inertia`, of type `$matrix`).
macro_rules! water_density_builder {
    ($model:literal, $inertia:ident, $matrix:ty) => {
        /// The water density `ρ` (kg/m³) that makes an external force `w` of
        /// [`Model::derivative_forced`](crate::model::Model::derivative_forced) dimensional
        /// (default `ρ = 1025 kg/m³`, sea water, as [`Environment::default`](crate::Environment)).
        /// The accelerations without `w` do not depend on it: every hydrodynamic term scales with
        /// `½ρ`.
        pub fn water_density(&self) -> T {
            self.rho
        }

        #[doc = concat!("The ", $model, " with the water density `rho` (kg/m³) for the external force `w` of")]
        /// [`Model::derivative_forced`](crate::model::Model::derivative_forced) (default
        /// 1025 kg/m³); the accelerations without `w` do not depend on it.
        ///
        /// # Errors
        /// As [`check_water_density`](crate::environment::check_water_density) (naming `rho`):
        /// [`Error::NonFinite`](crate::error::Error::NonFinite) or
        /// [`Error::OutOfRange`](crate::error::Error::OutOfRange) unless `0 < ρ ≤ 10⁵ kg/m³`.
        pub fn with_water_density(mut self, rho: T) -> crate::error::Result<Self> {
            self.rho = crate::environment::check_water_density("rho", rho)?;
            let m: $matrix = self.$inertia();
            self.m_dim_inv = crate::model::planar::inertia_inverse(m)?;
            Ok(self)
        }
    };
}
pub(crate) use water_density_builder;

/// The [`Cast`](crate::model::Cast) of a model built by `$model::new(u0)` (field `u0`, m/s) and
/// [`with_water_density`](water_density_builder) (field `rho`, kg/m³), documented with `$doc`.
macro_rules! cast_at_speed_and_density {
    ($model:ident, $doc:literal) => {
        #[doc = $doc]
        impl<T: Real> crate::model::Cast for $model<T> {
            type On<S: Real> = $model<S>;

            fn cast<S: Real>(&self) -> crate::error::Result<$model<S>> {
                use crate::model::recast;
                $model::new(recast(self.u0))?.with_water_density(recast(self.rho))
            }
        }
    };
}
pub(crate) use cast_at_speed_and_density;

/// The default water density `ρ = 1025 kg/m³` of [`Environment::default`](crate::Environment).
pub(crate) fn default_water_density<T: Real>() -> T {
    crate::Environment::<T>::default().water_density
}

#[cfg(test)]
pub(crate) mod testing {
    //! Checks shared by the tests of the lower-DOF ship models.

    use nalgebra::{SMatrix, SVector, Vector6};

    use crate::error::Error;
    use crate::model::Model;

    /// Checks `derivative_forced` of a model with the degrees of freedom `rows` (indices into
    /// `x`) driven by the components `comps` of `w` (indices into `w`), whose dimensional
    /// inertia is `m_dim`:
    /// * `w = 0` gives [`Model::derivative`] bit for bit;
    /// * `M Δν̇ = f` to rounding for `f = w[comps]`, and every other row is unchanged bit for bit;
    /// * each other component of `w` (1.0, or NaN) is [`Error::Unsupported`];
    /// * NaN in any component is an error.
    pub(crate) fn check_forced<M, const NX: usize, const NU: usize, const K: usize>(
        model: &M,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
        rows: [usize; K],
        comps: [usize; K],
        m_dim: &SMatrix<f64, K, K>,
        f: &SVector<f64, K>,
    ) where
        M: Model<f64, NX, NU>,
    {
        let free = model.derivative(0.0, x, u).unwrap();
        let zero = model
            .derivative_forced(0.0, x, u, &Vector6::zeros())
            .unwrap();
        assert_eq!(
            zero, free,
            "w = 0 must give the unforced derivative bit for bit"
        );
        let mut w = Vector6::zeros();
        for (k, &c) in comps.iter().enumerate() {
            w[c] = f[k];
        }
        let forced = model.derivative_forced(0.0, x, u, &w).unwrap();
        let dnu = SVector::<f64, K>::from_fn(|k, _| forced[rows[k]] - free[rows[k]]);
        let lhs = m_dim * dnu;
        let err = (lhs - f).amax() / f.amax();
        assert!(err < 1e-7, "M Δν̇ = {lhs} vs f = {f} (rel. error {err})");
        for i in (0..NX).filter(|i| !rows.contains(i)) {
            assert_eq!(forced[i], free[i], "row {i} must not change");
        }
        for c in (0..6).filter(|c| !comps.contains(c)) {
            for v in [1.0, f64::NAN] {
                let mut bad = Vector6::zeros();
                bad[c] = v;
                assert!(
                    matches!(
                        model.derivative_forced(0.0, x, u, &bad),
                        Err(Error::Unsupported { .. })
                    ),
                    "w[{c}] = {v} must be refused"
                );
            }
        }
        for c in 0..6 {
            let mut bad = w;
            bad[c] = f64::NAN;
            assert!(
                model.derivative_forced(0.0, x, u, &bad).is_err(),
                "NaN in w[{c}]"
            );
        }
    }
}

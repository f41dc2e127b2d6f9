//! Depth profiles of the current for underwater vehicles.
//!
//! * [`PowerLaw`]: the factor `f(z) = ((h − z)/h)^α` on `0 ≤ z ≤ h` (z the depth in `{n}`,
//!   positive down, m; h the water depth or the reference depth, m). DNV-RP-C205 (2010),
//!   §4.1.4 "Current profiles", gives the tidal current as
//!   `v_c,tide(z) = v_c,tide(0) ((d + z)/d)^α` with `α = 1/7` "typically" (z up from the still
//!   water level there; here `z ↦ −z`), and the wind-generated current as the linear
//!   `v_c,wind(z) = v_c,wind(0) (d₀ + z)/d₀` on `−d₀ ≤ z ≤ 0` with `d₀ = 50 m` — the same law
//!   with `α = 1` and `h = d₀` ([`PowerLaw::tidal`], [`PowerLaw::wind_generated`]). The
//!   factor is 1 above the surface (`z < 0`, e.g. a wave crest) and 0 below `h`.
//! * [`DepthScaled`]: any [`CurrentField`] (the surface current, constant or time-varying)
//!   times a [`PowerLaw`] factor of the vehicle's depth. DNV's total current is the sum of
//!   the tidal and the wind-generated part: the pair `(tidal, wind)`, which is a
//!   [`CurrentField`] too.
//! * [`TabulatedProfile`]: measured (depth, speed, direction) rows, on slices (no allocation),
//!   interpolated linearly in depth.
//!
//! The profiles scale the whole velocity vector `v_cⁿ` (a vertical component too, which thus
//! vanishes at the seabed). Each returns the shear `∂v_cⁿ/∂z` that the vehicle's own vertical
//! motion turns into a current acceleration ([`super::varying`]).

use nalgebra::Vector3;

use super::varying::{CurrentField, CurrentState};
use crate::error::{Error, Result};
use crate::math::ssa;
use crate::real::{Real, cst};

/// The power-law depth factor `f(z) = ((h − z)/h)^α` (DNV-RP-C205 §4.1.4; see the
/// [module](self) docs): 1 at the surface, 0 at `z = h`, 1 for `z < 0`, 0 for `z > h`.
///
/// # Example
/// ```
/// use marine_core::current::PowerLaw;
/// let p = PowerLaw::tidal(100.0).unwrap(); // 1/7 power law in 100 m of water
/// assert!((p.factor(50.0) - 0.5f64.powf(1.0 / 7.0)).abs() < 1e-15);
/// assert_eq!(p.factor(-1.0), 1.0);
/// assert_eq!(p.factor(120.0), 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerLaw<T: Real = f64> {
    depth: T,
    exponent: T,
}

impl<T: Real> PowerLaw<T> {
    /// The law with depth `depth = h > 0` (m) and exponent `exponent = α > 0`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] naming `depth` or `exponent`.
    pub fn new(depth: T, exponent: T) -> Result<Self> {
        crate::error::positive("depth", depth)?;
        crate::error::positive("exponent", exponent)?;
        Ok(Self { depth, exponent })
    }

    /// The tidal current's 1/7 power law in water of depth `depth` (m) (DNV-RP-C205 §4.1.4).
    pub fn tidal(depth: T) -> Result<Self> {
        Self::new(depth, cst(1.0 / 7.0))
    }

    /// The wind-generated current's linear law, `α = 1` over the reference depth
    /// `reference_depth = d₀` (m; DNV-RP-C205 §4.1.4 uses `d₀ = 50 m`).
    pub fn wind_generated(reference_depth: T) -> Result<Self> {
        Self::new(reference_depth, T::one())
    }

    /// h (m).
    pub fn depth(&self) -> T {
        self.depth
    }

    /// α.
    pub fn exponent(&self) -> T {
        self.exponent
    }

    /// `f(z) = ((h − z)/h)^α` at depth `z` (m, down), clamped to `0 ≤ z ≤ h`.
    pub fn factor(&self, z: T) -> T {
        if z <= T::zero() {
            T::one()
        } else if z >= self.depth {
            T::zero()
        } else {
            ((self.depth - z) / self.depth).powf(self.exponent)
        }
    }

    /// `df/dz = −(α/h) ((h − z)/h)^(α−1)` (1/m) on `0 < z < h`, 0 outside (where the factor
    /// is constant). For `α < 1` it grows without bound towards the seabed: the power law has
    /// infinite shear at `z = h` (where it is set to 0, the one-sided value below the bed).
    pub fn slope(&self, z: T) -> T {
        self.factor_and_slope(z).1
    }

    /// `(f(z), df/dz)` with one power: `df/dz = −(α/h) f / q`, `q = (h − z)/h`.
    #[inline]
    pub fn factor_and_slope(&self, z: T) -> (T, T) {
        if z <= T::zero() {
            (T::one(), T::zero())
        } else if z >= self.depth {
            (T::zero(), T::zero())
        } else {
            let q = (self.depth - z) / self.depth;
            let f = q.powf(self.exponent);
            (f, -(self.exponent / self.depth) * f / q)
        }
    }
}

/// A current field scaled by a [`PowerLaw`] of the depth: `v(t, p) = f(p_z) v_s(t, p)`, with
/// `∂v/∂t = f ∂v_s/∂t` and `∂v/∂z = f′ v_s + f ∂v_s/∂z` (see the [module](self) docs).
///
/// # Example
/// ```
/// use marine_core::current::{CurrentField, DepthScaled, PowerLaw};
/// use marine_core::Current;
/// use nalgebra::Vector3;
/// let surface = Current { speed: 1.0, direction: 0.0, vertical: 0.0 };
/// let profile = DepthScaled { surface, law: PowerLaw::tidal(128.0).unwrap() };
/// let s = profile.at(0.0, &Vector3::new(0.0, 0.0, 64.0));
/// assert!((s.velocity.x - 0.5f64.powf(1.0 / 7.0)).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DepthScaled<F, T: Real = f64> {
    /// The current at the surface (any [`CurrentField`]).
    pub surface: F,
    /// The depth law.
    pub law: PowerLaw<T>,
}

impl<T: Real, F: CurrentField<T>> CurrentField<T> for DepthScaled<F, T> {
    fn at(&self, t: T, position: &Vector3<T>) -> CurrentState<T> {
        let s = self.surface.at(t, position);
        let (f, df) = self.law.factor_and_slope(position.z);
        CurrentState {
            velocity: s.velocity * f,
            rate: s.rate * f,
            shear: s.velocity * df + s.shear * f,
        }
    }
}

/// A tabulated current profile: rows `(depth_i, speed_i, direction_i)` (m down, m/s ≥ 0,
/// rad towards, from North), held in slices, linearly interpolated in depth.
///
/// Between two rows, the speed and the direction are interpolated linearly, the direction
/// along the shorter arc (`β_i + s · ssa(β_{i+1} − β_i)`, so 350° to 10° passes through
/// North). Above the first row and below the last the end row holds (zero shear). The
/// velocity is horizontal: `v_cⁿ = [V cos β, V sin β, 0]`; its shear in a segment is
/// `∂v/∂z = V′ [cos β, sin β, 0] + V β′ [−sin β, cos β, 0]`, with `V′`, `β′` the segment's
/// slopes (at a row, the segment below it).
///
/// # Example
/// ```
/// use marine_core::current::{CurrentField, TabulatedProfile};
/// use nalgebra::Vector3;
/// let (z, v, b) = ([0.0, 10.0, 50.0], [1.0, 0.8, 0.2], [0.0, 0.0, 0.5]);
/// let p = TabulatedProfile::new(&z, &v, &b).unwrap();
/// assert!((p.speed_direction(5.0).0 - 0.9f64).abs() < 1e-15);
/// let s = p.at(0.0, &Vector3::new(0.0, 0.0, 30.0));
/// assert!((s.velocity.norm() - 0.5).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TabulatedProfile<'a, T: Real = f64> {
    depth: &'a [T],
    speed: &'a [T],
    direction: &'a [T],
}

impl<'a, T: Real> TabulatedProfile<'a, T> {
    /// The profile of the rows `depth` (strictly increasing, m), `speed` (≥ 0, m/s) and
    /// `direction` (rad), at least one row, all finite.
    ///
    /// # Errors
    /// [`Error::Shape`] for slices of different lengths (or none), [`Error::NonFinite`] naming
    /// the slice, [`Error::OutOfRange`] for a negative speed (`speed`) or depths that do not
    /// increase (`depth`).
    pub fn new(depth: &'a [T], speed: &'a [T], direction: &'a [T]) -> Result<Self> {
        let n = depth.len();
        if n == 0 {
            return Err(Error::Shape {
                name: "depth",
                expected: 1,
                got: 0,
            });
        }
        for (name, got) in [("speed", speed.len()), ("direction", direction.len())] {
            if got != n {
                return Err(Error::Shape {
                    name,
                    expected: n,
                    got,
                });
            }
        }
        for (name, s) in [("depth", depth), ("speed", speed), ("direction", direction)] {
            crate::error::check_finite(name, s.iter())?;
        }
        super::check_table("depth", depth, speed)?;
        Ok(Self {
            depth,
            speed,
            direction,
        })
    }

    /// The rows' depths (m).
    pub fn depths(&self) -> &'a [T] {
        self.depth
    }

    /// The segment containing `z` and the position in it: `(i, s, Δz)` with
    /// `z = z_i + s Δz`, `s ∈ [0, 1)`; `None` outside the table.
    fn segment(&self, z: T) -> Option<(usize, T, T)> {
        let n = self.depth.len();
        if n < 2 || z.partial_cmp(&z).is_none() || z < self.depth[0] || z >= self.depth[n - 1] {
            return None;
        }
        // The last row with depth ≤ z (binary search: bounded by log₂ n steps).
        let i = self.depth.partition_point(|d| *d <= z) - 1;
        let dz = self.depth[i + 1] - self.depth[i];
        Some((i, (z - self.depth[i]) / dz, dz))
    }

    /// The interpolated `(V, β)` at depth `z` (m/s, rad).
    pub fn speed_direction(&self, z: T) -> (T, T) {
        self.speed_direction_slopes(z).0
    }

    /// `((V, β), (V′, β′))` at depth `z`.
    fn speed_direction_slopes(&self, z: T) -> ((T, T), (T, T)) {
        let n = self.depth.len();
        match self.segment(z) {
            Some((i, s, dz)) => {
                let dv = self.speed[i + 1] - self.speed[i];
                let db = ssa(self.direction[i + 1] - self.direction[i]);
                (
                    (self.speed[i] + s * dv, self.direction[i] + s * db),
                    (dv / dz, db / dz),
                )
            }
            None => {
                let k = if n > 1 && z >= self.depth[n - 1] {
                    n - 1
                } else {
                    0
                };
                ((self.speed[k], self.direction[k]), (T::zero(), T::zero()))
            }
        }
    }
}

impl<T: Real> CurrentField<T> for TabulatedProfile<'_, T> {
    fn at(&self, _t: T, position: &Vector3<T>) -> CurrentState<T> {
        let ((v, b), (dv, db)) = self.speed_direction_slopes(position.z);
        let (sb, cb) = b.sin_cos();
        CurrentState {
            velocity: Vector3::new(v * cb, v * sb, T::zero()),
            rate: Vector3::zeros(),
            shear: Vector3::new(dv * cb - v * db * sb, dv * sb + v * db * cb, T::zero()),
        }
    }
}

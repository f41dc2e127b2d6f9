//! A pose `η` that carries its attitude either as zyx Euler angles or as a unit quaternion.

use nalgebra::{Matrix3, SVector, UnitQuaternion, Vector3, Vector6};

use crate::error::{Result, check_finite};
use crate::kinematics::{euler, quaternion};
use crate::real::Real;

/// An attitude: zyx Euler angles `Θ = [φ, θ, ψ]` (rad) or a unit quaternion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Attitude<T: Real = f64> {
    /// zyx Euler angles `[φ, θ, ψ]` (rad).
    Euler(Vector3<T>),
    /// A unit quaternion (flattened scalar first, `[η, ε₁, ε₂, ε₃]`).
    Quaternion(UnitQuaternion<T>),
}

impl<T: Real> Attitude<T> {
    /// The rotation matrix `R` from `{b}` to `{n}` (`R(Θ)` or `R(q)`).
    pub fn rotation(&self) -> Matrix3<T> {
        match self {
            Attitude::Euler(t) => euler::rotation(t),
            Attitude::Quaternion(q) => quaternion::rotation(q),
        }
    }

    /// The zyx Euler angles `[φ, θ, ψ]` (rad) of this attitude.
    #[inline(always)]
    pub fn to_euler(&self) -> Vector3<T> {
        match self {
            Attitude::Euler(t) => *t,
            Attitude::Quaternion(q) => quaternion::to_euler(q),
        }
    }

    /// The unit quaternion of this attitude (sign fixed by `η ≥ 0` when converted from Euler).
    pub fn to_quaternion(&self) -> UnitQuaternion<T> {
        match self {
            Attitude::Euler(t) => quaternion::from_euler(t),
            Attitude::Quaternion(q) => *q,
        }
    }

    /// Number of numbers in the flat form: 3 (Euler) or 4 (quaternion).
    pub fn len(&self) -> usize {
        match self {
            Attitude::Euler(_) => 3,
            Attitude::Quaternion(_) => 4,
        }
    }

    /// Always `false`; present for symmetry with [`Attitude::len`].
    pub fn is_empty(&self) -> bool {
        false
    }
}

/// A pose `η` in `{n}`: NED position `[x, y, z]` (m) of CO and the attitude of `{b}`.
///
/// Flat forms: `[x, y, z, φ, θ, ψ]` (6 numbers) or `[x, y, z, η, ε₁, ε₂, ε₃]` (7 numbers).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose<T: Real = f64> {
    /// NED position of CO (m).
    pub position: Vector3<T>,
    /// The attitude of `{b}` relative to `{n}`.
    pub attitude: Attitude<T>,
}

impl<T: Real> Pose<T> {
    /// A pose from `η = [x, y, z, φ, θ, ψ]` (m, rad).
    ///
    /// # Errors
    /// [`crate::Error::NonFinite`].
    pub fn from_euler(eta: &Vector6<T>) -> Result<Self> {
        check_finite("eta", eta.iter())?;
        Ok(Self {
            position: eta.fixed_rows::<3>(0).into_owned(),
            attitude: Attitude::Euler(eta.fixed_rows::<3>(3).into_owned()),
        })
    }

    /// A pose from `η = [x, y, z, η, ε₁, ε₂, ε₃]` (m, –).
    ///
    /// # Errors
    /// [`crate::Error::NonFinite`]; [`crate::Error::NotUnitQuaternion`] (see
    /// [`quaternion::from_array`]).
    pub fn from_quaternion(eta: &SVector<T, 7>) -> Result<Self> {
        check_finite("eta", eta.iter())?;
        Ok(Self {
            position: eta.fixed_rows::<3>(0).into_owned(),
            attitude: Attitude::Quaternion(quaternion::from_array(
                &eta.fixed_rows::<4>(3).into_owned(),
            )?),
        })
    }

    /// The rotation matrix from `{b}` to `{n}`.
    pub fn rotation(&self) -> Matrix3<T> {
        self.attitude.rotation()
    }

    /// The 6-element Euler form `[x, y, z, φ, θ, ψ]`.
    #[inline(always)]
    pub fn to_euler_array(&self) -> Vector6<T> {
        let t = self.attitude.to_euler();
        Vector6::new(
            self.position.x,
            self.position.y,
            self.position.z,
            t.x,
            t.y,
            t.z,
        )
    }

    /// The 7-element quaternion form `[x, y, z, η, ε₁, ε₂, ε₃]`.
    pub fn to_quaternion_array(&self) -> SVector<T, 7> {
        let q = quaternion::to_array(&self.attitude.to_quaternion());
        SVector::<T, 7>::from_column_slice(&[
            self.position.x,
            self.position.y,
            self.position.z,
            q[0],
            q[1],
            q[2],
            q[3],
        ])
    }

    /// The velocity of CO in `{n}`, `ṗ = R ν₁` (m/s), for body velocities `ν` (m/s, rad/s).
    pub fn linear_velocity_ned(&self, nu: &Vector6<T>) -> Vector3<T> {
        self.rotation() * nu.fixed_rows::<3>(0)
    }

    /// Writes the flat form (6 or 7 numbers, by the attitude kind) into `out` and returns the
    /// number written. `out` must hold at least 7 numbers.
    ///
    /// # Errors
    /// [`crate::Error::Shape`] when `out` is too short.
    pub fn write_flat(&self, out: &mut [T]) -> Result<usize> {
        let n = 3 + self.attitude.len();
        if out.len() < n {
            return Err(crate::Error::Shape {
                name: "out",
                expected: n,
                got: out.len(),
            });
        }
        match self.attitude {
            Attitude::Euler(_) => out[..6].copy_from_slice(self.to_euler_array().as_slice()),
            Attitude::Quaternion(_) => {
                out[..7].copy_from_slice(self.to_quaternion_array().as_slice())
            }
        }
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn both_forms_describe_the_same_pose() {
        let eta = Vector6::new(1.0, 2.0, 3.0, 0.1, -0.2, 2.5);
        let p = Pose::from_euler(&eta).unwrap();
        let pq = Pose::from_quaternion(&p.to_quaternion_array()).unwrap();
        assert_relative_eq!(p.rotation(), pq.rotation(), epsilon = 1e-12);
        assert_relative_eq!(pq.to_euler_array(), eta, epsilon = 1e-12);
        let nu = Vector6::new(1.0, 0.5, 0.0, 0.0, 0.0, 0.0);
        assert_relative_eq!(
            p.linear_velocity_ned(&nu),
            pq.linear_velocity_ned(&nu),
            epsilon = 1e-12
        );
        let mut out = [0.0; 7];
        assert_eq!(pq.write_flat(&mut out).unwrap(), 7);
        assert_eq!(p.write_flat(&mut out).unwrap(), 6);
        assert_eq!(&out[..6], eta.as_slice());
        assert!(p.write_flat(&mut [0.0; 5]).is_err());
    }

    #[test]
    fn bad_input_is_named() {
        let mut eta = Vector6::zeros();
        eta[2] = f64::NAN;
        assert_eq!(
            Pose::from_euler(&eta),
            Err(crate::Error::NonFinite { name: "eta" })
        );
    }
}

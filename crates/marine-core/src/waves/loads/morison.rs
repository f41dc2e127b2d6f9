//! Morison's equation on a slender member in waves and relative motion (Morison, O'Brien,
//! Johnson & Schaaf 1950; Faltinsen 1990, *Sea Loads on Ships and Offshore Structures*, §7.1;
//! DNV-RP-C205 (2021) §6.2–6.3).
//!
//! Per unit length, normal to the member axis `e` (the cross-flow principle), at a point of the
//! member with the water velocity `u` and local acceleration `u̇` and the member's own velocity
//! `v` (all in `{n}`, `(·)_n = (·) − ((·)·e) e`):
//!
//! ```text
//! f = ρ C_M A u̇_n − ρ C_A A v̇_n + ½ ρ C_D D |u_n − v_n| (u_n − v_n)      (N/m)
//! A = π D²/4,   C_M = 1 + C_A
//! ```
//!
//! `ρ A u̇_n` is the Froude–Krylov force of the undisturbed pressure gradient, `ρ C_A A u̇_n` the
//! diffraction (added-mass) part of the inertia force, the last term the drag.
//!
//! **Where `−ρ C_A A v̇_n` goes.** It is the member's added mass, proportional to the body's own
//! acceleration; the equations of motion keep added mass on the left-hand side
//! (`M_A ν̇_r`, CONVENTIONS), so [`WaveMember::load`] does **not** contain it. Its contribution
//! to `M_A` is [`WaveMember::added_mass`]
//! (`M_A,member = ∫ ρ C_A A Bᵀ (I − e eᵀ) B ds`, `B = [I₃, −S(r)]`): add it to the craft's `M_A`
//! unless `M_A` (from a panel code, a strip theory or an empirical formula) already includes the
//! member — never both, which would count it twice.
//!
//! **Relation to the Morison damping** ([`MorisonMember`], same member, same `C_D`). The still
//! water case `u = 0` (a current only) of the drag term is exactly that damping,
//! integrated along the member instead of lumped at its centre; with `ω = 0` and the member
//! fully wet the two are equal. So:
//! * a craft whose damping `D(ν_r)` does **not** contain the member takes [`WaveMember::load`]
//!   (inertia + drag on the relative velocity) as its `w`;
//! * a craft whose damping already contains it (as a [`MorisonMember`] or in a quadratic
//!   damping fitted to it) takes [`WaveMember::wave_excess_load`], the load minus its still-water
//!   value at the same `ν` (the inertia term and `f_D(u_w + v_c − v) − f_D(v_c − v)`), so that
//!   the damping is not counted twice.
//!
//! **Kinematics and the wetted part.** A member point `r = r_c + s e` (`s ∈ [−L/2, L/2]`, in
//! `{b}`) sits in `{n}` at `p_n = p + R r` and moves with `v = R (v_o + ω × r)` (rigid body). The
//! water velocity is the wave's particle velocity plus the environment's current `v_cⁿ`
//! (constant, no acceleration). Only the part **below the mean free surface** `z = 0` is
//! loaded (the interval of `s` with `z_n(s) ≥ 0`, found exactly): the linear kinematics are only
//! defined there, and the splash-zone load between `z = 0` and `ζ` is of second order in the wave
//! amplitude (no Wheeler stretching). The wetted interval is integrated with composite
//! Gauss–Legendre quadrature ([`Quadrature`], default 8 points, one segment; give more segments
//! for members longer than about a quarter of the shortest wave length or with drag reversals
//! along them). The force per point is turned into `{b}` and summed with its moment about CO:
//!
//! ```text
//! F = Σᵢ wᵢ Rᵀ f(sᵢ),   M = Σᵢ wᵢ rᵢ × Rᵀ f(sᵢ),   τ = [F; M]   (N, N·m in {b} at CO)
//! ```
//!
//! `C_D` is the member's [`DragCoefficient`] at the local cross-flow Reynolds number
//! `|u_n − v_n| D / ν`. Typical `C_A = 1` for a circular cylinder (potential flow; DNV-RP-C205
//! §6.7 gives `C_M` between 1.6 and 2 depending on the Keulegan–Carpenter number and roughness).

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use crate::damping::{DragCoefficient, MorisonMember, reynolds_number};
use crate::environment::Environment;
use crate::error::{Error, Result};
use crate::kinematics::pose::Pose;
use crate::math::skew;
use crate::real::{Real, cst, to_f64};
use crate::waves::field::WaveField;

use super::quadrature::Quadrature;

/// A slender member loaded by waves: a [`MorisonMember`] (geometry, `C_D`) with its added-mass
/// coefficient `C_A` and the quadrature along it (see the [module](self) docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveMember<T: Real = f64> {
    member: MorisonMember<T>,
    added_mass_coefficient: T,
    quadrature: Quadrature<T>,
}

impl<T: Real> WaveMember<T> {
    /// A member with the added-mass coefficient `C_A ≥ 0` (`C_M = 1 + C_A`; 1 for a circular
    /// cylinder in potential flow) and 8 Gauss–Legendre points along its wetted part.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] for a non-finite or negative `C_A`.
    ///
    /// # Example
    /// ```
    /// use marine_core::damping::{DragCoefficient, MorisonMember};
    /// use marine_core::kinematics::pose::Pose;
    /// use marine_core::waves::{RegularWave, loads::WaveMember};
    /// use marine_core::Environment;
    /// use nalgebra::{Vector3, Vector6};
    /// // A vertical column, D = 2 m, from 2 m above to 20 m below the water line.
    /// let column = MorisonMember::new(Vector3::new(0.0, 0.0, 9.0), Vector3::z(), 2.0, 22.0,
    ///                                 DragCoefficient::Constant(1.0)).unwrap();
    /// let member = WaveMember::new(column, 1.0).unwrap();
    /// let wave = RegularWave::new(1.0, 0.6, 0.0, 0.0, f64::INFINITY, 9.81).unwrap();
    /// let pose = Pose::from_euler(&Vector6::zeros()).unwrap();
    /// let tau = member.load(&wave, 0.0, &pose, &Vector6::zeros(), &Environment::default());
    /// assert!(tau[0] > 0.0); // under the crest the drag pushes the column along the wave
    /// ```
    pub fn new(member: MorisonMember<T>, added_mass_coefficient: T) -> Result<Self> {
        if !added_mass_coefficient.is_finite() {
            return Err(Error::NonFinite {
                name: "added_mass_coefficient",
            });
        }
        if added_mass_coefficient < T::zero() {
            return Err(Error::OutOfRange {
                name: "added_mass_coefficient",
                value: to_f64(added_mass_coefficient),
                expected: ">= 0",
            });
        }
        Ok(Self {
            member,
            added_mass_coefficient,
            quadrature: Quadrature::new(8, 1)?,
        })
    }

    /// The same member with another quadrature along its wetted part.
    pub fn with_quadrature(mut self, quadrature: Quadrature<T>) -> Self {
        self.quadrature = quadrature;
        self
    }

    /// The member (geometry, drag coefficient).
    pub fn member(&self) -> &MorisonMember<T> {
        &self.member
    }
    /// `C_A` (dimensionless).
    pub fn added_mass_coefficient(&self) -> T {
        self.added_mass_coefficient
    }
    /// `C_M = 1 + C_A` (dimensionless).
    pub fn inertia_coefficient(&self) -> T {
        T::one() + self.added_mass_coefficient
    }
    /// The quadrature along the wetted part.
    pub fn quadrature(&self) -> &Quadrature<T> {
        &self.quadrature
    }

    /// The wetted interval `[s₀, s₁]` of the axial coordinate (m from the member centre): the
    /// part with `z_n ≥ 0` at the pose `(p, R)`; `None` if the member is entirely dry.
    pub fn wetted_interval(&self, position: &Vector3<T>, rotation: &Matrix3<T>) -> Option<(T, T)> {
        let half = self.member.length() * cst(0.5);
        let z0 = position.z + (rotation * self.member.position()).z;
        let ez = (rotation * self.member.axis().into_inner()).z;
        wet_interval(z0, ez, half)
    }

    /// The wave load `τ = [F; M]` (N, N·m, in `{b}` about CO) on the member of a body at `pose`
    /// moving with `ν = [v_o; ω]` (m/s, rad/s, in `{b}`, over ground) at time `t` (s): inertia
    /// `ρ C_M A u̇_n` and drag on the velocity relative to the water (waves + current), along the
    /// wetted part (see the [module](self) docs). Without the added-mass term `−ρ C_A A v̇_n`
    /// ([`WaveMember::added_mass`]). `ρ`, `ν`, the current from `env`.
    pub fn load<W: WaveField<T> + ?Sized>(
        &self,
        field: &W,
        t: T,
        pose: &Pose<T>,
        nu: &Vector6<T>,
        env: &Environment<T>,
    ) -> Vector6<T> {
        self.load_at(field, t, &pose.position, &pose.rotation(), nu, env, false)
    }

    /// The load of [`WaveMember::load`] minus its still-water value (waves removed, current
    /// kept) at the same `ν`: for a craft whose damping already contains this member.
    pub fn wave_excess_load<W: WaveField<T> + ?Sized>(
        &self,
        field: &W,
        t: T,
        pose: &Pose<T>,
        nu: &Vector6<T>,
        env: &Environment<T>,
    ) -> Vector6<T> {
        self.load_at(field, t, &pose.position, &pose.rotation(), nu, env, true)
    }

    /// [`WaveMember::load`] (`excess = false`) or [`WaveMember::wave_excess_load`]
    /// (`excess = true`) with the pose given as the CO position `p` (m, `{n}`) and the rotation
    /// `R` from `{b}` to `{n}`, so that several members of one body share one `R`.
    #[allow(clippy::too_many_arguments)]
    pub fn load_at<W: WaveField<T> + ?Sized>(
        &self,
        field: &W,
        t: T,
        position: &Vector3<T>,
        rotation: &Matrix3<T>,
        nu: &Vector6<T>,
        env: &Environment<T>,
        excess: bool,
    ) -> Vector6<T> {
        let Some((s0, s1)) = self.wetted_interval(position, rotation) else {
            return Vector6::zeros();
        };
        let rho = env.water_density;
        let d = self.member.diameter();
        let half = cst::<T>(0.5);
        let area = T::pi() * d * d * cst(0.25);
        let inertia = rho * self.inertia_coefficient() * area;
        let drag = half * rho * d;
        let e_b = self.member.axis().into_inner();
        let e = rotation * e_b;
        let r_c = self.member.position();
        let v_o: Vector3<T> = nu.fixed_rows::<3>(0).into_owned();
        let omega: Vector3<T> = nu.fixed_rows::<3>(3).into_owned();
        let current = env.current.velocity_ned();
        let cd_of = self.member.drag_coefficient();
        let nu_k = env.kinematic_viscosity;
        let mut f = Vector3::zeros();
        let mut m = Vector3::zeros();
        self.quadrature.for_each(s0, s1, |s, w| {
            let r = r_c + e_b * s;
            let p = position + rotation * r;
            let kin = field.kinematics(t, &p);
            let v = rotation * (v_o + omega.cross(&r));
            let normal = |x: Vector3<T>| x - e * e.dot(&x);
            let mut fp = normal(kin.acceleration) * inertia;
            let rel = normal(kin.velocity + current - v);
            fp += drag_force(&rel, drag, d, nu_k, &cd_of);
            if excess {
                fp -= drag_force(&normal(current - v), drag, d, nu_k, &cd_of);
            }
            let fb = rotation.tr_mul(&fp) * w;
            f += fb;
            m += r.cross(&fb);
        });
        Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z)
    }

    /// The member's added mass about CO in `{b}` (kg, kg·m, kg·m²), 6×6 symmetric positive
    /// semi-definite, over its wetted part at `pose` (below `z = 0`):
    ///
    /// ```text
    /// M_A = ∫ ρ C_A A Bᵀ (I₃ − e eᵀ) B ds,   B = [I₃, −S(r)],   r = r_c + s e
    /// ```
    ///
    /// so that `−M_A ν̇` is the generalised force of `−ρ C_A A v̇_n` with `v̇ = v̇_o + ω̇ × r`
    /// (the rigid-body point acceleration without its centripetal part, which belongs to the
    /// Coriolis term). Add it to the craft's `M_A` (see the [module](self) docs).
    pub fn added_mass(&self, pose: &Pose<T>, env: &Environment<T>) -> Matrix6<T> {
        let rotation = pose.rotation();
        let mut ma = Matrix6::zeros();
        let Some((s0, s1)) = self.wetted_interval(&pose.position, &rotation) else {
            return ma;
        };
        let d = self.member.diameter();
        let per_length =
            env.water_density * self.added_mass_coefficient * T::pi() * d * d * cst(0.25);
        let e = self.member.axis().into_inner();
        let projector = Matrix3::identity() - e * e.transpose();
        let r_c = self.member.position();
        self.quadrature.for_each(s0, s1, |s, w| {
            let r = r_c + e * s;
            let sr = skew(&r);
            // B = [I, −S(r)], Bᵀ = [I; S] (Sᵀ = −S): Bᵀ P B = [P, −P S; S P, −S P S].
            let ps = projector * sr;
            let k = per_length * w;
            let mut blk = Matrix6::zeros();
            blk.fixed_view_mut::<3, 3>(0, 0).copy_from(&projector);
            blk.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-ps));
            blk.fixed_view_mut::<3, 3>(3, 0)
                .copy_from(&(sr * projector));
            blk.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-(sr * ps)));
            ma += blk * k;
        });
        // Exactly symmetric (the two off-diagonal blocks are transposes of each other up to rounding).
        (ma + ma.transpose()) * cst::<T>(0.5)
    }
}

/// The sum of the loads of several members of one body (one rotation matrix for all).
pub fn members_load<T: Real, W: WaveField<T> + ?Sized>(
    members: &[WaveMember<T>],
    field: &W,
    t: T,
    pose: &Pose<T>,
    nu: &Vector6<T>,
    env: &Environment<T>,
    excess: bool,
) -> Vector6<T> {
    let rotation = pose.rotation();
    members.iter().fold(Vector6::zeros(), |acc, m| {
        acc + m.load_at(field, t, &pose.position, &rotation, nu, env, excess)
    })
}

/// `½ ρ C_D D |u_r| u_r` (N/m) for the cross-flow relative velocity `u_r`, `drag = ½ ρ D`.
#[inline]
fn drag_force<T: Real>(
    rel: &Vector3<T>,
    drag: T,
    d: T,
    nu: T,
    cd: &DragCoefficient<T>,
) -> Vector3<T> {
    let speed = rel.norm();
    if speed <= T::zero() {
        return Vector3::zeros();
    }
    let c = match cd {
        DragCoefficient::Constant(c) => *c,
        DragCoefficient::CircularCylinder => cd.value(reynolds_number(speed, d, nu)),
    };
    rel * (drag * c * speed)
}

/// The part of `s ∈ [−h, h]` with `z0 + s ez ≥ 0`.
fn wet_interval<T: Real>(z0: T, ez: T, half: T) -> Option<(T, T)> {
    let (lo, hi) = (-half, half);
    if ez == T::zero() {
        return if z0 >= T::zero() {
            Some((lo, hi))
        } else {
            None
        };
    }
    let s_star = -z0 / ez;
    let (a, b) = if ez > T::zero() {
        (if s_star > lo { s_star } else { lo }, hi)
    } else {
        (lo, if s_star < hi { s_star } else { hi })
    };
    if a < b { Some((a, b)) } else { None }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wet_interval_cases() {
        assert_eq!(wet_interval(1.0, 0.0, 2.0), Some((-2.0, 2.0)));
        assert_eq!(wet_interval(-1.0, 0.0, 2.0), None);
        assert_eq!(wet_interval(0.5, 1.0, 2.0), Some((-0.5, 2.0)));
        assert_eq!(wet_interval(0.5, -1.0, 2.0), Some((-2.0, 0.5)));
        assert_eq!(wet_interval(5.0, 1.0, 2.0), Some((-2.0, 2.0)));
        assert_eq!(wet_interval(-5.0, 1.0, 2.0), None);
    }
}

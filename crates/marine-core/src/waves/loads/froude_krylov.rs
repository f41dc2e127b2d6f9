//! Froude–Krylov loads: the force of the undisturbed (incident-wave) dynamic pressure on a
//! body (Faltinsen 1990, *Sea Loads on Ships and Offshore Structures*, §3.2 and §7.1; Newman
//! 1977, *Marine Hydrodynamics*, §6.16).
//!
//! ```text
//! F_FK = −∫_S p_d n dS,   M_FK = −∫_S p_d (r × n) dS     (n the outward normal)
//! ```
//!
//! with the linear dynamic pressure `p_d = ρ · dynamic_pressure` of the [`WaveField`]. Only
//! `p_d`: the hydrostatic part `ρ g z` is the restoring force `g(η)` of the model, and the
//! diffraction and radiation forces need frequency-domain data (or, for slender members, the
//! inertia coefficient of [`WaveMember`](super::WaveMember)).
//!
//! * [`SubmergedVolume`]: a body under the surface, `F = ρ V u̇(c)` at its centre of volume —
//!   by Gauss's theorem `F_FK = −∫_V ∇p_d dV = ρ ∫_V u̇ dV` (linearised Euler equation
//!   `∇p_d = −ρ ∂u/∂t`), so `ρ V u̇(c)` is the long-wave limit for any shape and **exact for a
//!   sphere** of any size relative to the wave: each component of `u̇` is harmonic (potential
//!   flow), and a harmonic function's mean over a ball is its value at the centre.
//! * [`BoxHull`] (a box barge) and [`CylinderHull`] (a vertical circular column or spar):
//!   surface integration of `p_d` over the **mean wetted surface** (sides and bottom below the
//!   body's design water line `z_b = z_wl`), which moves with the body (the points are
//!   `p_n = p + R r`, the normals `R n_b`); the surface is not re-cut at the instantaneous water
//!   line (the difference is of second order in the motions and the wave amplitude; points that
//!   come above `z = 0` get the field's `z = 0` values). The quadrature is fixed: composite
//!   Gauss–Legendre ([`Quadrature`]) along every straight direction, the trapezoidal rule
//!   (spectrally accurate for periodic integrands) around the cylinder.
//!
//! The results are `τ = [F; M]` (N, N·m) in `{b}` about CO; since the normals are fixed in
//! `{b}`, `F = −Σ wᵢ ρ p_d(p + R rᵢ) n_b,i`, `M = Σ rᵢ × F_i`.

use nalgebra::{Matrix3, Vector3, Vector6};

use crate::environment::Environment;
use crate::error::{Error, Result, check_finite, positive};
use crate::kinematics::pose::Pose;
use crate::real::{Real, cst, to_f64};
use crate::waves::field::WaveField;

use super::quadrature::Quadrature;

/// The largest number of trapezoidal points around a [`CylinderHull`].
pub const MAX_ANGLES: usize = 256;

/// Sums `−ρ p_d n dA` and its moment about CO over points of a body surface.
struct PressureSum<'a, T: Real, W: WaveField<T> + ?Sized> {
    field: &'a W,
    t: T,
    position: Vector3<T>,
    rotation: Matrix3<T>,
    rho: T,
    f: Vector3<T>,
    m: Vector3<T>,
}

impl<'a, T: Real, W: WaveField<T> + ?Sized> PressureSum<'a, T, W> {
    fn new(field: &'a W, t: T, pose: &Pose<T>, env: &Environment<T>) -> Self {
        Self {
            field,
            t,
            position: pose.position,
            rotation: pose.rotation(),
            rho: env.water_density,
            f: Vector3::zeros(),
            m: Vector3::zeros(),
        }
    }

    /// A surface point `r` (m, `{b}`) with its outward normal times its area weight (m²).
    #[inline]
    fn add(&mut self, r: Vector3<T>, n_da: Vector3<T>) {
        let p = self.position + self.rotation * r;
        let pd = self.field.kinematics(self.t, &p).dynamic_pressure;
        let df = n_da * (-self.rho * pd);
        self.f += df;
        self.m += r.cross(&df);
    }

    fn result(&self) -> Vector6<T> {
        Vector6::new(self.f.x, self.f.y, self.f.z, self.m.x, self.m.y, self.m.z)
    }
}

/// A fully submerged body given by its volume `V` (m³) and centre of volume `c` (m, `{b}`):
/// `F = ρ (1 + C_A) V Rᵀ u̇(p + R c)`, `M = c × F` (see the [module](self) docs). With the
/// default `C_A = 0` this is the Froude–Krylov force alone — exact for a sphere, the long-wave
/// limit otherwise; a `C_A > 0` adds the long-wave diffraction force `ρ C_A V u̇` (G. I. Taylor's
/// approximation; `C_A = ½` for a sphere, 1 for a circular cylinder in cross flow, Faltinsen
/// 1990 table 4.2 and §7.1), which needs the body small against the wave length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubmergedVolume<T: Real = f64> {
    centroid: Vector3<T>,
    volume: T,
    added_mass_coefficient: T,
}

impl<T: Real> SubmergedVolume<T> {
    /// A body of `volume` (m³, > 0) centred at `centroid` (m, `{b}`), Froude–Krylov only.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::OutOfRange`] for `volume ≤ 0`.
    ///
    /// # Example
    /// ```
    /// use marine_core::kinematics::pose::Pose;
    /// use marine_core::waves::{RegularWave, WaveField, loads::SubmergedVolume};
    /// use marine_core::Environment;
    /// use nalgebra::{Vector3, Vector6};
    /// // A sphere of radius 1 m, 10 m deep: F = ρ V u̇ exactly.
    /// let v = 4.0 / 3.0 * std::f64::consts::PI;
    /// let body = SubmergedVolume::new(Vector3::zeros(), v).unwrap();
    /// let wave = RegularWave::new(1.0, 0.8, 0.0, 0.0, f64::INFINITY, 9.81).unwrap();
    /// let pose = Pose::from_euler(&Vector6::new(0.0, 0.0, 10.0, 0.0, 0.0, 0.0)).unwrap();
    /// let tau = body.load(&wave, 1.0, &pose, &Environment::default());
    /// let a = wave.kinematics(1.0, &Vector3::new(0.0, 0.0, 10.0)).acceleration;
    /// approx::assert_relative_eq!(tau[0], 1025.0 * v * a.x, max_relative = 1e-12);
    /// ```
    pub fn new(centroid: Vector3<T>, volume: T) -> Result<Self> {
        check_finite("centroid", centroid.iter())?;
        positive("volume", volume)?;
        Ok(Self {
            centroid,
            volume,
            added_mass_coefficient: T::zero(),
        })
    }

    /// Adds the long-wave diffraction force with the added-mass coefficient `C_A ≥ 0`.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::OutOfRange`] for `C_A < 0`.
    pub fn with_added_mass_coefficient(mut self, c_a: T) -> Result<Self> {
        if !c_a.is_finite() {
            return Err(Error::NonFinite {
                name: "added_mass_coefficient",
            });
        }
        if c_a < T::zero() {
            return Err(Error::OutOfRange {
                name: "added_mass_coefficient",
                value: to_f64(c_a),
                expected: ">= 0",
            });
        }
        self.added_mass_coefficient = c_a;
        Ok(self)
    }

    /// Volume `V` (m³).
    pub fn volume(&self) -> T {
        self.volume
    }
    /// Centre of volume `c` (m, `{b}`).
    pub fn centroid(&self) -> Vector3<T> {
        self.centroid
    }
    /// `C_A` (0: Froude–Krylov only).
    pub fn added_mass_coefficient(&self) -> T {
        self.added_mass_coefficient
    }

    /// The load `τ = [F; c × F]` (N, N·m in `{b}` about CO) at time `t` (s) and `pose`.
    pub fn load<W: WaveField<T> + ?Sized>(
        &self,
        field: &W,
        t: T,
        pose: &Pose<T>,
        env: &Environment<T>,
    ) -> Vector6<T> {
        let rotation = pose.rotation();
        let p = pose.position + rotation * self.centroid;
        let a = field.kinematics(t, &p).acceleration;
        let f = rotation.tr_mul(&a)
            * (env.water_density * (T::one() + self.added_mass_coefficient) * self.volume);
        let m = self.centroid.cross(&f);
        Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z)
    }
}

/// A box barge: the wetted box `x ∈ x_c ± L/2`, `y ∈ y_c ± B/2`, `z ∈ [z_wl, z_wl + d]` in
/// `{b}` around the water-line centre `c = [x_c, y_c, z_wl]` — four sides and the bottom (the
/// water plane is not wetted). Each face is integrated with the [`Quadrature`] in both of its
/// directions (`n² m²` points per face for `n` points on `m` segments).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxHull<T: Real = f64> {
    centre: Vector3<T>,
    length: T,
    beam: T,
    draft: T,
    quadrature: Quadrature<T>,
}

impl<T: Real> BoxHull<T> {
    /// A box of `length` `L`, `beam` `B` and `draft` `d` (m, all > 0) with its water-line centre
    /// at `waterline_centre` (m, `{b}`), 4 Gauss–Legendre points per direction.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::OutOfRange`] for a dimension `≤ 0`.
    pub fn new(waterline_centre: Vector3<T>, length: T, beam: T, draft: T) -> Result<Self> {
        check_finite("waterline_centre", waterline_centre.iter())?;
        Ok(Self {
            centre: waterline_centre,
            length: positive("length", length)?,
            beam: positive("beam", beam)?,
            draft: positive("draft", draft)?,
            quadrature: Quadrature::new(4, 1)?,
        })
    }

    /// The same box with another quadrature on its faces.
    pub fn with_quadrature(mut self, quadrature: Quadrature<T>) -> Self {
        self.quadrature = quadrature;
        self
    }

    /// `(L, B, d)` (m).
    pub fn dimensions(&self) -> (T, T, T) {
        (self.length, self.beam, self.draft)
    }
    /// The water-line centre (m, `{b}`).
    pub fn waterline_centre(&self) -> Vector3<T> {
        self.centre
    }
    /// The number of pressure evaluations per load.
    pub fn points(&self) -> usize {
        5 * self.quadrature.points() * self.quadrature.points()
    }

    /// The Froude–Krylov load `τ = [F; M]` (N, N·m in `{b}` about CO) at time `t` (s) and
    /// `pose`.
    pub fn load<W: WaveField<T> + ?Sized>(
        &self,
        field: &W,
        t: T,
        pose: &Pose<T>,
        env: &Environment<T>,
    ) -> Vector6<T> {
        let mut sum = PressureSum::new(field, t, pose, env);
        let half = cst::<T>(0.5);
        let c = self.centre;
        let (hl, hb) = (self.length * half, self.beam * half);
        let (x0, x1) = (c.x - hl, c.x + hl);
        let (y0, y1) = (c.y - hb, c.y + hb);
        let (z0, z1) = (c.z, c.z + self.draft);
        let q = &self.quadrature;
        let (o, i) = (T::zero(), T::one());
        q.for_each(z0, z1, |z, wz| {
            // Bow (+x) and stern (−x).
            q.for_each(y0, y1, |y, wy| {
                let w = wz * wy;
                sum.add(Vector3::new(x1, y, z), Vector3::new(w, o, o));
                sum.add(Vector3::new(x0, y, z), Vector3::new(-w, o, o));
            });
            // Starboard (+y) and port (−y).
            q.for_each(x0, x1, |x, wx| {
                let w = wz * wx;
                sum.add(Vector3::new(x, y1, z), Vector3::new(o, w, o));
                sum.add(Vector3::new(x, y0, z), Vector3::new(o, -w, o));
            });
        });
        // Bottom (+z, down).
        q.for_each(x0, x1, |x, wx| {
            q.for_each(y0, y1, |y, wy| {
                sum.add(Vector3::new(x, y, z1), Vector3::new(o, o, i * wx * wy));
            });
        });
        sum.result()
    }
}

/// A vertical circular cylinder (a column, a spar, a buoy): radius `R`, draft `d`, axis along
/// `z_b` through the water-line centre `c`; the side `r = c + [R cos α, R sin α, z]`,
/// `z ∈ [0, d]`, and the bottom disc at `z_b = z_wl + d`. The side uses `angles` trapezoidal
/// points around × the [`Quadrature`] down; the bottom the same angles × the quadrature in
/// radius (weight `ρ dρ`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CylinderHull<T: Real = f64> {
    centre: Vector3<T>,
    radius: T,
    draft: T,
    angles: usize,
    quadrature: Quadrature<T>,
}

impl<T: Real> CylinderHull<T> {
    /// A cylinder of `radius` and `draft` (m, > 0) at `waterline_centre` (m, `{b}`), with 16
    /// points around and 4 Gauss–Legendre points down and in radius.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::OutOfRange`] for a dimension `≤ 0`.
    pub fn new(waterline_centre: Vector3<T>, radius: T, draft: T) -> Result<Self> {
        check_finite("waterline_centre", waterline_centre.iter())?;
        Ok(Self {
            centre: waterline_centre,
            radius: positive("radius", radius)?,
            draft: positive("draft", draft)?,
            angles: 16,
            quadrature: Quadrature::new(4, 1)?,
        })
    }

    /// The same cylinder with `angles` points around (3 to [`MAX_ANGLES`]) and `quadrature`
    /// down the side and across the bottom.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `angles` outside `3..=256`.
    pub fn with_quadrature(mut self, angles: usize, quadrature: Quadrature<T>) -> Result<Self> {
        if !(3..=MAX_ANGLES).contains(&angles) {
            return Err(Error::OutOfRange {
                name: "angles",
                value: angles as f64,
                expected: "3 to 256 points around",
            });
        }
        self.angles = angles;
        self.quadrature = quadrature;
        Ok(self)
    }

    /// `(R, d)` (m).
    pub fn dimensions(&self) -> (T, T) {
        (self.radius, self.draft)
    }
    /// The water-line centre (m, `{b}`).
    pub fn waterline_centre(&self) -> Vector3<T> {
        self.centre
    }
    /// The number of pressure evaluations per load.
    pub fn points(&self) -> usize {
        2 * self.angles * self.quadrature.points()
    }

    /// The Froude–Krylov load `τ = [F; M]` (N, N·m in `{b}` about CO) at time `t` (s) and
    /// `pose`.
    pub fn load<W: WaveField<T> + ?Sized>(
        &self,
        field: &W,
        t: T,
        pose: &Pose<T>,
        env: &Environment<T>,
    ) -> Vector6<T> {
        let mut sum = PressureSum::new(field, t, pose, env);
        let c = self.centre;
        let rad = self.radius;
        let dalpha = T::two_pi() / cst(self.angles as f64);
        let (z0, z1) = (c.z, c.z + self.draft);
        let q = &self.quadrature;
        let o = T::zero();
        for j in 0..self.angles {
            let (s, co) = (dalpha * cst(j as f64)).sin_cos();
            q.for_each(z0, z1, |z, wz| {
                let w = wz * rad * dalpha;
                sum.add(
                    Vector3::new(c.x + rad * co, c.y + rad * s, z),
                    Vector3::new(co * w, s * w, o),
                );
            });
            q.for_each(o, rad, |r, wr| {
                sum.add(
                    Vector3::new(c.x + r * co, c.y + r * s, z1),
                    Vector3::new(o, o, wr * r * dalpha),
                );
            });
        }
        sum.result()
    }
}

//! Wind coefficients and the wind load they give (Fossen 2021, §10.1.1, eq. 10.7).

use nalgebra::Vector6;

use super::relative::RelativeWind;
use crate::error::{Error, Result, positive};
use crate::real::{Real, cst, to_f64};

/// The non-dimensional wind coefficients at one relative wind angle `γ_rw` (sign convention
/// of the [module](super)): surge `C_X`, sway `C_Y`, roll `C_K`, yaw `C_N`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WindCoefficients<T: Real = f64> {
    /// `C_X` (—), on `A_Fw`; negative in a head wind (the wind pushes the vessel astern).
    pub cx: T,
    /// `C_Y` (—), on `A_Lw`; positive for a wind from port (`γ_rw > 0`).
    pub cy: T,
    /// `C_K` (—), on `A_Lw H`; zero for models without a roll moment (Isherwood).
    pub ck: T,
    /// `C_N` (—), on `A_Lw L_oa`.
    pub cn: T,
}

/// The reference areas and lengths of the wind load: frontal and lateral projected areas above
/// the waterline, the length overall, and the reference height of the roll moment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindAreas<T: Real = f64> {
    frontal: T,
    lateral: T,
    length: T,
    height: T,
}

impl<T: Real> WindAreas<T> {
    /// `A_Fw > 0` (m², frontal projected area), `A_Lw > 0` (m², lateral projected area),
    /// `L_oa > 0` (m, length overall) and `H ≥ 0` (m, the reference height of `C_K`: Blendermann
    /// uses the mean height `H_M = A_Lw/L_oa`; 0 where the model has no roll moment).
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] for a non-finite, non-positive area or length,
    /// or a negative height.
    pub fn new(
        frontal_area: T,
        lateral_area: T,
        length_overall: T,
        roll_height: T,
    ) -> Result<Self> {
        let frontal = positive("frontal_area", frontal_area)?;
        let lateral = positive("lateral_area", lateral_area)?;
        let length = positive("length_overall", length_overall)?;
        if !roll_height.is_finite() {
            return Err(Error::NonFinite {
                name: "roll_height",
            });
        }
        if roll_height < T::zero() {
            return Err(Error::OutOfRange {
                name: "roll_height",
                value: to_f64(roll_height),
                expected: ">= 0 m",
            });
        }
        Ok(Self {
            frontal,
            lateral,
            length,
            height: roll_height,
        })
    }
    /// Frontal projected area `A_Fw` (m²).
    pub fn frontal_area(&self) -> T {
        self.frontal
    }
    /// Lateral projected area `A_Lw` (m²).
    pub fn lateral_area(&self) -> T {
        self.lateral
    }
    /// Length overall `L_oa` (m).
    pub fn length_overall(&self) -> T {
        self.length
    }
    /// Reference height of the roll moment `H` (m).
    pub fn roll_height(&self) -> T {
        self.height
    }
}

/// The wind load in `{b}` about the coordinate origin (Fossen 2021, eq. 10.7, with the heave
/// force and pitch moment neglected):
///
/// ```text
/// q = ½ ρ_a V_rw²
/// τ_wind = [q C_X A_Fw,  q C_Y A_Lw,  0,  q C_K A_Lw H,  0,  q C_N A_Lw L_oa]   (N, N·m)
/// ```
///
/// `V_rw` (m/s) is the relative wind speed, `ρ_a` (kg/m³) the air density (e.g.
/// [`AIR_DENSITY`](super::AIR_DENSITY)). Plain arithmetic: nothing is checked here (the
/// coefficient models and [`WindAreas::new`] validate their inputs).
#[inline]
pub fn wind_load<T: Real>(
    c: &WindCoefficients<T>,
    relative_speed: T,
    areas: &WindAreas<T>,
    air_density: T,
) -> Vector6<T> {
    let q = cst::<T>(0.5) * air_density * relative_speed * relative_speed;
    let ql = q * areas.lateral;
    Vector6::new(
        q * c.cx * areas.frontal,
        ql * c.cy,
        T::zero(),
        ql * c.ck * areas.height,
        T::zero(),
        ql * c.cn * areas.length,
    )
}

/// A wind-coefficient model: `C_X, C_Y, C_K, C_N` as functions of the relative wind angle, with
/// the reference areas they are normalised by. Implemented by [`Isherwood`](super::Isherwood),
/// [`Blendermann`](super::Blendermann) and [`CoefficientTable`](super::CoefficientTable).
pub trait WindCoefficientModel<T: Real> {
    /// The coefficients at the relative wind angle `γ_rw` (rad, any value; taken modulo 2π).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite angle.
    fn coefficients(&self, gamma_rw: T) -> Result<WindCoefficients<T>>;

    /// The reference areas and lengths of [`wind_load`].
    fn areas(&self) -> &WindAreas<T>;

    /// The wind load `τ_wind` ([`wind_load`]) for the relative wind `relative`
    /// ([`relative_wind`](super::relative_wind)) and air density `ρ_a > 0` (kg/m³).
    ///
    /// # Errors
    /// As [`coefficients`](Self::coefficients); [`Error::OutOfRange`] for `ρ_a ≤ 0` or a
    /// negative speed.
    fn load(&self, relative: &RelativeWind<T>, air_density: T) -> Result<Vector6<T>> {
        let rho = positive("air_density", air_density)?;
        if !relative.speed.is_finite() || relative.speed < T::zero() {
            return Err(Error::OutOfRange {
                name: "relative.speed",
                value: to_f64(relative.speed),
                expected: "finite and >= 0 m/s",
            });
        }
        let c = self.coefficients(relative.angle)?;
        Ok(wind_load(&c, relative.speed, self.areas(), rho))
    }

    /// The coefficients at every angle of `gamma_rw` into `out` (same length); allocates nothing.
    ///
    /// # Errors
    /// [`Error::Shape`] for different lengths; the first error of
    /// [`coefficients`](Self::coefficients).
    fn coefficients_into(&self, gamma_rw: &[T], out: &mut [WindCoefficients<T>]) -> Result<()> {
        if gamma_rw.len() != out.len() {
            return Err(Error::Shape {
                name: "out",
                expected: gamma_rw.len(),
                got: out.len(),
            });
        }
        for (g, o) in gamma_rw.iter().zip(out.iter_mut()) {
            *o = self.coefficients(*g)?;
        }
        Ok(())
    }
}

/// `Err(NonFinite)` unless `gamma` is finite.
#[inline]
pub(crate) fn finite_angle<T: Real>(gamma: T) -> Result<T> {
    if gamma.is_finite() {
        Ok(gamma)
    } else {
        Err(Error::NonFinite { name: "gamma_rw" })
    }
}

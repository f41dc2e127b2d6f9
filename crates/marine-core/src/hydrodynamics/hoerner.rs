//! Two-dimensional cross-flow drag coefficients: Hoerner's curve for ship-like sections and the
//! circular-cylinder curve with finite-length correction (MSS `HYDRO/Hoerner`,
//! `HYDRO/cylinderDrag`).
//!
//! These are the only table look-ups of the module: piecewise-linear interpolation in `const`
//! tables, held constant outside them. Each table is also built at compile time in `f32`
//! ([`Table`]), so an `f32` look-up converts nothing at run time.

use super::table::{StaticTable, Table};
use super::{finite, positive};
use crate::error::Result;
use crate::real::{Real, cst};

/// Hoerner's 2-D cross-flow drag coefficient of a ship section versus `B/(2T)`: points digitised
/// from S. F. Hoerner, *Fluid-Dynamic Drag* (1965), as used by Fossen 2021, Fig. 6.6 (the same
/// points as MSS `Hoerner`). Columns: `B/(2T)`, `C_d^2D`.
pub const HOERNER_TABLE: [(f64, f64); 20] = [
    (0.0108623, 1.96608),
    (0.176606, 1.96573),
    (0.353025, 1.89756),
    (0.451863, 1.78718),
    (0.472838, 1.58374),
    (0.492877, 1.27862),
    (0.493252, 1.21082),
    (0.558473, 1.08356),
    (0.646401, 0.998631),
    (0.833589, 0.87959),
    (0.988002, 0.828415),
    (1.30807, 0.759941),
    (1.63918, 0.691442),
    (1.85998, 0.657076),
    (2.31288, 0.630693),
    (2.59998, 0.596186),
    (3.00877, 0.586846),
    (3.45075, 0.585909),
    (3.7379, 0.559877),
    (4.00309, 0.559315),
];

/// Hoerner's 2-D cross-flow drag coefficient `C_d^2D(B/2T)` (dimensionless) of a section with beam
/// `B` (m) and draft `T` (m), interpolated linearly in [`HOERNER_TABLE`].
///
/// Outside the table the end values are held: `C_d = 0.559315` for `B/(2T) > 4.00309` (as in MSS)
/// and `C_d = 1.96608` for `B/(2T) < 0.0108623`, the flat-plate plateau (the first two points
/// differ by 0.02 %). **Difference from MSS:** MSS returns NaN below the table.
///
/// # Errors
/// [`Error::OutOfRange`](crate::Error::OutOfRange) for `T ≤ 0` or `B < 0`;
/// [`Error::NonFinite`](crate::Error::NonFinite) for NaN or ±∞.
///
/// # Example
/// ```
/// use marine_core::hydrodynamics::hoerner;
/// approx::assert_relative_eq!(hoerner(1.976004, 1.0).unwrap(), 0.828415, epsilon = 1e-12); // a table point
/// assert_eq!(hoerner(0.0, 1.0).unwrap(), 1.96608);   // defined below the table (MSS: NaN)
/// assert_eq!(hoerner(100.0, 1.0).unwrap(), 0.559315);
/// ```
#[doc(alias = "Hoerner")]
pub fn hoerner<T: Real>(beam: T, draft: T) -> Result<T> {
    let b = finite("B", beam)?;
    let t = positive("T", draft)?;
    if b < T::zero() {
        return Err(crate::Error::OutOfRange {
            name: "B",
            value: crate::real::to_f64(b),
            expected: ">= 0",
        });
    }
    Ok(HOERNER.interp(b / (cst::<T>(2.0) * t)))
}

/// [`HOERNER_TABLE`] in `f64` and `f32`.
pub(crate) static HOERNER: StaticTable<20> = StaticTable {
    f64: &Table::exact(HOERNER_TABLE),
    f32: &Table::rounded(HOERNER_TABLE),
};
/// [`CYLINDER_DRAG_TABLE`] in `f64` and `f32`.
pub(crate) static CYLINDER_DRAG: StaticTable<28> = StaticTable {
    f64: &Table::exact(CYLINDER_DRAG_TABLE),
    f32: &Table::rounded(CYLINDER_DRAG_TABLE),
};
/// [`CYLINDER_KAPPA_SUBCRITICAL`] in `f64` and `f32`.
pub(crate) static KAPPA_SUBCRITICAL: StaticTable<7> = StaticTable {
    f64: &Table::exact(CYLINDER_KAPPA_SUBCRITICAL),
    f32: &Table::rounded(CYLINDER_KAPPA_SUBCRITICAL),
};
/// [`CYLINDER_KAPPA_SUPERCRITICAL`] in `f64` and `f32`.
pub(crate) static KAPPA_SUPERCRITICAL: StaticTable<7> = StaticTable {
    f64: &Table::exact(CYLINDER_KAPPA_SUPERCRITICAL),
    f32: &Table::rounded(CYLINDER_KAPPA_SUPERCRITICAL),
};

/// Drag coefficient of an infinitely long smooth circular cylinder versus Reynolds number,
/// through the drag crisis (Hoerner 1965, ch. 3, Fig. 7; the same points as MSS `cylinderDrag`).
/// Columns: `Re`, `C_d`.
pub const CYLINDER_DRAG_TABLE: [(f64, f64); 28] = [
    (10211.0405297256, 1.20769),
    (15543.5423211490, 1.20369),
    (24434.8681540938, 1.20823),
    (35719.8807222993, 1.21060),
    (60880.7508493947, 1.21093),
    (86174.7436190610, 1.20901),
    (118086.431856986, 1.21134),
    (149262.255516420, 1.21148),
    (214708.876786124, 1.21171),
    (230940.445891927, 1.20109),
    (271581.385758833, 1.16918),
    (297098.185911873, 1.11163),
    (325252.018159382, 1.00926),
    (361942.848517458, 0.89411),
    (409798.156149477, 0.70855),
    (475302.392082697, 0.53155),
    (524734.960427919, 0.40785),
    (578921.928291835, 0.32683),
    (638292.879987135, 0.28422),
    (744046.366191920, 0.29711),
    (853237.628592033, 0.32280),
    (1068685.70450627, 0.38909),
    (1393381.37138896, 0.47033),
    (1831850.38455424, 0.53878),
    (2258395.50114555, 0.58372),
    (2899011.91287642, 0.62868),
    (3663279.03082383, 0.64803),
    (4937305.49552761, 0.67808),
];

/// Finite-length reduction factor `κ(L/D)` of a cylinder in subcritical flow (`Re < 2·10⁵`)
/// (Hoerner 1965, ch. 3; as in MSS `cylinderDrag`). Columns: `L/D`, `κ`.
pub const CYLINDER_KAPPA_SUBCRITICAL: [(f64, f64); 7] = [
    (2.0, 0.58),
    (5.0, 0.62),
    (10.0, 0.68),
    (20.0, 0.74),
    (40.0, 0.82),
    (50.0, 0.87),
    (100.0, 0.98),
];

/// Finite-length reduction factor `κ(L/D)` in supercritical flow (`Re ≥ 2·10⁵`). Columns as
/// [`CYLINDER_KAPPA_SUBCRITICAL`].
pub const CYLINDER_KAPPA_SUPERCRITICAL: [(f64, f64); 7] = [
    (2.0, 0.80),
    (5.0, 0.80),
    (10.0, 0.82),
    (20.0, 0.90),
    (40.0, 0.98),
    (50.0, 0.99),
    (100.0, 1.00),
];

/// The 2-D cross-flow drag coefficient of a finite circular cylinder (dimensionless),
///
/// ```text
/// C_d^2D = κ(L/D, Re) · C_d(Re)
/// ```
///
/// `C_d(Re)` from [`CYLINDER_DRAG_TABLE`] and `κ` from [`CYLINDER_KAPPA_SUBCRITICAL`]
/// (`Re < 2·10⁵`) or [`CYLINDER_KAPPA_SUPERCRITICAL`], all interpolated linearly and held at
/// their end values outside the tables (as MSS does). The caller forms the Reynolds number
/// `Re ≥ 0` (see [`cross_flow_drag`](super::cross_flow_drag()) for which length it uses);
/// `slenderness = L/D > 0`.
///
/// # Errors
/// [`Error::OutOfRange`](crate::Error::OutOfRange) for `Re < 0` or `L/D ≤ 0`;
/// [`Error::NonFinite`](crate::Error::NonFinite) for NaN or ±∞.
///
/// # Example
/// ```
/// use marine_core::hydrodynamics::cylinder_drag_2d;
/// // Subcritical, long cylinder: C_d ≈ 1.2, κ(100) = 0.98.
/// approx::assert_relative_eq!(cylinder_drag_2d(1e4, 200.0).unwrap(), 1.20769 * 0.98, epsilon = 1e-12);
/// ```
#[doc(alias = "cylinderDrag")]
pub fn cylinder_drag_2d<T: Real>(reynolds: T, slenderness: T) -> Result<T> {
    let re = finite("Re", reynolds)?;
    let ld = positive("L/D", slenderness)?;
    if re < T::zero() {
        return Err(crate::Error::OutOfRange {
            name: "Re",
            value: crate::real::to_f64(re),
            expected: ">= 0",
        });
    }
    let cd = CYLINDER_DRAG.interp(re);
    let kappa = if re < cst(2.0e5) {
        KAPPA_SUBCRITICAL.interp(ld)
    } else {
        KAPPA_SUPERCRITICAL.interp(ld)
    };
    Ok(cd * kappa)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn hoerner_hits_table_points_and_is_defined_everywhere() {
        for &(x, y) in HOERNER_TABLE.iter() {
            assert_relative_eq!(hoerner(2.0 * x, 1.0).unwrap(), y, epsilon = 1e-12);
        }
        assert_eq!(hoerner(1e-9, 1.0).unwrap(), 1.96608);
        assert!(hoerner(1.0, 0.0).is_err());
        assert!(hoerner(-1.0, 1.0).is_err());
        assert!(hoerner(f64::NAN, 1.0).is_err());
        let h32: f32 = hoerner(2.0f32, 0.4).unwrap();
        assert_relative_eq!(h32 as f64, hoerner(2.0, 0.4).unwrap(), max_relative = 1e-6);
    }

    #[test]
    fn cylinder_drag_crisis_and_kappa() {
        let sub = cylinder_drag_2d(1e5, 10.0).unwrap();
        let sup = cylinder_drag_2d(6e5, 10.0).unwrap();
        assert!(sup < 0.5 * sub);
        assert_relative_eq!(
            cylinder_drag_2d(1e8, 1.0).unwrap(),
            0.67808 * 0.8,
            epsilon = 1e-12
        );
        assert!(cylinder_drag_2d(-1.0, 1.0).is_err());
    }
}

//! Piecewise-linear coefficient tables stored in the scalar type itself.
//!
//! The coefficient curves of this module ([`HOERNER_TABLE`](super::hoerner::HOERNER_TABLE),
//! [`CYLINDER_DRAG_TABLE`](super::hoerner::CYLINDER_DRAG_TABLE), …) are published as `f64`
//! constants. Looking one up in an `f32` model must not convert `f64` rows on every call: on a
//! single-precision FPU (Cortex-M4F) each conversion is a soft-float library call. A [`Table`]
//! holds the rows as `T`, converted once; the library's own `f32` and `f64` tables are built at
//! compile time (`const`), so [`hoerner`](super::hoerner()) and
//! [`cylinder_drag_2d`](super::cylinder_drag_2d()) do no `f64` work for `T = f32`.

use core::any::Any;

use crate::error::{Error, Result};
use crate::real::{Real, cst, to_f64};

/// A piecewise-linear curve `y(x)` given by `N ≥ 1` rows `(x, y)` with strictly increasing,
/// finite `x`, evaluated by linear interpolation and held at its end values outside `[x₀, x_N]`
/// (MATLAB's `interp1(…, 'linear')` inside the table). The units of `x` and `y` are those of the
/// curve it holds.
///
/// # Example
/// ```
/// use marine_core::hydrodynamics::Table;
/// use marine_core::hydrodynamics::hoerner::CYLINDER_KAPPA_SUBCRITICAL;
/// // κ(L/D) in f32, converted once; every look-up is f32 only.
/// let kappa = Table::<f32, 7>::from_f64(&CYLINDER_KAPPA_SUBCRITICAL).unwrap();
/// approx::assert_relative_eq!(kappa.interp(7.5), 0.65, max_relative = 1e-6);
/// assert_eq!(kappa.interp(1e6), 0.98);   // held at the end value
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Table<T: Real, const N: usize> {
    rows: [(T, T); N],
}

impl<T: Real, const N: usize> Table<T, N> {
    /// The table of `rows`.
    ///
    /// # Errors
    /// [`Error::Shape`] for `N = 0`; [`Error::NonFinite`] for a NaN or infinite entry;
    /// [`Error::OutOfRange`] (name `"x"`) unless the `x` column is strictly increasing.
    pub fn new(rows: [(T, T); N]) -> Result<Self> {
        if N == 0 {
            return Err(Error::Shape {
                name: "table",
                expected: 1,
                got: 0,
            });
        }
        for &(x, y) in rows.iter() {
            if !x.is_finite() || !y.is_finite() {
                return Err(Error::NonFinite { name: "table" });
            }
        }
        for w in rows.windows(2) {
            if w[1].0 <= w[0].0 {
                return Err(Error::OutOfRange {
                    name: "x",
                    value: to_f64(w[1].0),
                    expected: "strictly increasing",
                });
            }
        }
        Ok(Self { rows })
    }

    /// The table of the `f64` rows `rows`, each converted once to `T` (rounded for `f32`).
    ///
    /// # Errors
    /// As [`Table::new`] (also when rounding to `T` makes two `x` values equal).
    pub fn from_f64(rows: &[(f64, f64); N]) -> Result<Self> {
        Self::new(rows.map(|(x, y)| (cst(x), cst(y))))
    }

    /// The rows `(x, y)`.
    pub fn rows(&self) -> &[(T, T); N] {
        &self.rows
    }

    /// `y(x)`: linear interpolation between the two rows around `x`, the first or last `y`
    /// outside the table (a NaN `x` gives the last `y`). Plain arithmetic in `T`.
    #[inline]
    pub fn interp(&self, x: T) -> T {
        // `new` guarantees N ≥ 1; `Table` has no other constructor.
        let Some(&(x0, y0)) = self.rows.first() else {
            return T::zero();
        };
        if x <= x0 {
            return y0;
        }
        for w in self.rows.windows(2) {
            let ((xa, ya), (xb, yb)) = (w[0], w[1]);
            if x <= xb {
                return ya + (x - xa) * ((yb - ya) / (xb - xa));
            }
        }
        self.rows[N - 1].1
    }
}

impl<const N: usize> Table<f64, N> {
    /// The table of `rows` as they are, at compile time. The rows must be finite with strictly
    /// increasing `x` (the library's tables are; the tests check them with [`Table::new`]).
    pub(crate) const fn exact(rows: [(f64, f64); N]) -> Self {
        Self { rows }
    }
}

impl<const N: usize> Table<f32, N> {
    /// The `f64` rows `rows` rounded to `f32` (as `cst::<f32>` rounds them), at compile time.
    /// As [`Table::exact`], the rounded rows must stay strictly increasing (tested).
    pub(crate) const fn rounded(rows: [(f64, f64); N]) -> Self {
        let mut out = [(0.0f32, 0.0f32); N];
        let mut i = 0;
        while i < N {
            out[i] = (rows[i].0 as f32, rows[i].1 as f32);
            i += 1;
        }
        Self { rows: out }
    }
}

/// One of the library's `const` tables in `f64` (exact) and `f32` (rounded), both built at
/// compile time. Two separate statics, so a firmware in `f32` links only the `f32` rows.
pub(crate) struct StaticTable<const N: usize> {
    /// The published rows.
    pub(crate) f64: &'static Table<f64, N>,
    /// The same rows rounded to `f32`.
    pub(crate) f32: &'static Table<f32, N>,
}

impl<const N: usize> StaticTable<N> {
    /// `y(x)` in `T`: from the `f64` or `f32` table when `T` is one of those (no conversion of
    /// the rows at run time), else converting the rows as it goes (dual numbers).
    #[inline]
    pub(crate) fn interp<T: Real>(&'static self, x: T) -> T {
        if let Some(t) = (self.f32 as &dyn Any).downcast_ref::<Table<T, N>>() {
            return t.interp(x);
        }
        if let Some(t) = (self.f64 as &dyn Any).downcast_ref::<Table<T, N>>() {
            return t.interp(x);
        }
        interp_converting(&self.f64.rows, x)
    }
}

/// [`Table::interp`] on `f64` rows, each converted to `T` where it is needed. The same
/// arithmetic in `T` as a `Table<T, N>` of the converted rows, so the results are identical.
fn interp_converting<T: Real>(table: &[(f64, f64)], x: T) -> T {
    let Some(&(x0, y0)) = table.first() else {
        return T::zero();
    };
    if x <= cst(x0) {
        return cst(y0);
    }
    for w in table.windows(2) {
        let ((xa, ya), (xb, yb)) = (w[0], w[1]);
        if x <= cst(xb) {
            let (xa, ya, xb, yb) = (cst::<T>(xa), cst::<T>(ya), cst::<T>(xb), cst::<T>(yb));
            return ya + (x - xa) * ((yb - ya) / (xb - xa));
        }
    }
    cst(table[table.len() - 1].1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hydrodynamics::hoerner::{
        CYLINDER_DRAG, CYLINDER_DRAG_TABLE, CYLINDER_KAPPA_SUBCRITICAL,
        CYLINDER_KAPPA_SUPERCRITICAL, HOERNER, HOERNER_TABLE, KAPPA_SUBCRITICAL,
        KAPPA_SUPERCRITICAL,
    };
    use num_dual::Dual64;

    fn check<const N: usize>(rows: &[(f64, f64); N], s: &'static StaticTable<N>) {
        // The const tables equal the run-time conversion and are valid in both precisions.
        assert_eq!(&Table::<f64, N>::from_f64(rows).unwrap(), s.f64);
        assert_eq!(&Table::<f32, N>::from_f64(rows).unwrap(), s.f32);
        let (lo, hi) = (rows[0].0, rows[N - 1].0);
        for k in 0..=400 {
            let x = lo - 0.1 * (hi - lo) + 1.2 * (hi - lo) * f64::from(k) / 400.0;
            // Bitwise the same as the per-call conversion, in f64, f32 and dual numbers.
            assert_eq!(s.interp(x).to_bits(), interp_converting(rows, x).to_bits());
            let x32 = x as f32;
            assert_eq!(
                s.interp(x32).to_bits(),
                interp_converting(rows, x32).to_bits()
            );
            let d = Dual64::new(x, 1.0);
            assert_eq!(s.interp(d), interp_converting(rows, d));
        }
    }

    #[test]
    fn static_tables_match_the_published_rows_bitwise() {
        check(&HOERNER_TABLE, &HOERNER);
        check(&CYLINDER_DRAG_TABLE, &CYLINDER_DRAG);
        check(&CYLINDER_KAPPA_SUBCRITICAL, &KAPPA_SUBCRITICAL);
        check(&CYLINDER_KAPPA_SUPERCRITICAL, &KAPPA_SUPERCRITICAL);
    }

    #[test]
    fn new_rejects_bad_tables() {
        assert!(matches!(Table::<f64, 0>::new([]), Err(Error::Shape { .. })));
        assert!(matches!(
            Table::new([(0.0, 1.0), (0.0, 2.0)]),
            Err(Error::OutOfRange { name: "x", .. })
        ));
        assert!(matches!(
            Table::new([(0.0, f64::NAN)]),
            Err(Error::NonFinite { .. })
        ));
        let t = Table::new([(1.0, 2.0)]).unwrap();
        assert_eq!((t.interp(0.0), t.interp(5.0)), (2.0, 2.0));
    }
}

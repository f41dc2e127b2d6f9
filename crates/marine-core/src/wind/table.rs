//! User wind-coefficient tables `C_X, C_Y, C_K, C_N (γ_rw)` with linear interpolation.

use super::coefficients::{WindAreas, WindCoefficientModel, WindCoefficients, finite_angle};
use super::relative::wrap_angle;
use crate::error::{Error, Result};
use crate::real::{Real, cst, to_f64};

/// How a [`CoefficientTable`] covers the circle of relative wind angles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableSymmetry {
    /// The table covers a whole period: angles `a₀ < a₁ < … < a_{n−1} ≤ a₀ + 2π`, and the
    /// interpolation is periodic (between `a_{n−1}` and `a₀ + 2π` it runs linearly back to the
    /// first row). Typical grids are `[−π, π]` and `[0, 2π)`; if the last angle is `a₀ + 2π`
    /// its row must equal the first.
    Periodic,
    /// A port–starboard symmetric vessel: the table covers `[0, π]` (first angle 0, last π) and
    /// `C_X(−γ) = C_X(γ)`, `C_Y, C_K, C_N (−γ) = −C_Y, C_K, C_N (γ)` (the convention of the
    /// [module](super)).
    Mirrored,
}

/// A table of wind coefficients against the relative wind angle `γ_rw` (rad), borrowed from the
/// caller's slices (no allocation; `no_std`), with the reference areas of its normalisation.
///
/// Between two tabulated angles each coefficient is interpolated linearly; the lookup is a
/// bisection of at most ⌈log₂ n⌉ + 1 steps.
///
/// # Example
/// ```
/// use marine_core::wind::{CoefficientTable, TableSymmetry, WindAreas, WindCoefficientModel};
/// use core::f64::consts::PI;
/// // A crude symmetric table at 0, 90 and 180 degrees.
/// let g = [0.0, PI / 2.0, PI];
/// let cx = [-0.6, 0.0, 0.5];
/// let cy = [0.0, 0.9, 0.0];
/// let zero = [0.0; 3];
/// let areas = WindAreas::new(200.0, 800.0, 80.0, 0.0).unwrap();
/// let t = CoefficientTable::new(&g, &cx, &cy, &zero, &zero, areas, TableSymmetry::Mirrored).unwrap();
/// let c = t.coefficients(-PI / 4.0).unwrap();
/// assert!((c.cx + 0.3).abs() < 1e-12 && (c.cy + 0.45).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoefficientTable<'a, T: Real = f64> {
    angles: &'a [T],
    columns: [&'a [T]; 4],
    areas: WindAreas<T>,
    symmetry: TableSymmetry,
}

impl<'a, T: Real> CoefficientTable<'a, T> {
    /// A table with the angles `γ` (rad, strictly increasing) and the coefficient columns
    /// `C_X, C_Y, C_K, C_N` (one value per angle), normalised by `areas`.
    ///
    /// # Errors
    /// [`Error::Shape`] for fewer than two angles or columns of another length;
    /// [`Error::NonFinite`] for a non-finite entry; [`Error::OutOfRange`] for angles that are
    /// not strictly increasing, span more than 2π ([`TableSymmetry::Periodic`]; a last row at
    /// exactly `a₀ + 2π` must equal the first), or do not run from 0 to π
    /// ([`TableSymmetry::Mirrored`], within 10⁻⁹ rad).
    pub fn new(
        angles: &'a [T],
        cx: &'a [T],
        cy: &'a [T],
        ck: &'a [T],
        cn: &'a [T],
        areas: WindAreas<T>,
        symmetry: TableSymmetry,
    ) -> Result<Self> {
        let n = angles.len();
        if n < 2 {
            return Err(Error::Shape {
                name: "angles",
                expected: 2,
                got: n,
            });
        }
        let columns = [cx, cy, ck, cn];
        for (name, c) in ["cx", "cy", "ck", "cn"].into_iter().zip(columns) {
            if c.len() != n {
                return Err(Error::Shape {
                    name,
                    expected: n,
                    got: c.len(),
                });
            }
            if !c.iter().all(|v| v.is_finite()) {
                return Err(Error::NonFinite { name });
            }
        }
        if !angles.iter().all(|v| v.is_finite()) {
            return Err(Error::NonFinite { name: "angles" });
        }
        for w in angles.windows(2) {
            if w[1] <= w[0] {
                return Err(Error::OutOfRange {
                    name: "angles",
                    value: to_f64(w[1]),
                    expected: "strictly increasing",
                });
            }
        }
        let two_pi = cst::<T>(2.0) * T::pi();
        let (first, last) = (angles[0], angles[n - 1]);
        match symmetry {
            TableSymmetry::Periodic => {
                if last - first > two_pi {
                    return Err(Error::OutOfRange {
                        name: "angles",
                        value: to_f64(last - first),
                        expected: "a span of at most 2 pi rad (one period)",
                    });
                }
                if last - first == two_pi && columns.iter().any(|c| c[0] != c[n - 1]) {
                    return Err(Error::OutOfRange {
                        name: "angles",
                        value: to_f64(last - first),
                        expected: "equal first and last rows when the table spans exactly 2 pi",
                    });
                }
            }
            TableSymmetry::Mirrored => {
                let tol = cst::<T>(1e-9);
                if first.abs() > tol || (last - T::pi()).abs() > tol {
                    return Err(Error::OutOfRange {
                        name: "angles",
                        value: to_f64(if first.abs() > tol { first } else { last }),
                        expected: "a mirrored table from 0 to pi rad",
                    });
                }
            }
        }
        Ok(Self {
            angles,
            columns,
            areas,
            symmetry,
        })
    }

    /// The tabulated angles (rad).
    pub fn angles(&self) -> &'a [T] {
        self.angles
    }

    /// How the table covers the circle.
    pub fn symmetry(&self) -> TableSymmetry {
        self.symmetry
    }

    /// The row `k` as coefficients.
    fn row(&self, k: usize) -> [T; 4] {
        [
            self.columns[0][k],
            self.columns[1][k],
            self.columns[2][k],
            self.columns[3][k],
        ]
    }

    /// The interpolated row at `x`, with `angles[0] ≤ x < angles[0] + 2π` (periodic) or
    /// `0 ≤ x ≤ π` (mirrored).
    fn interpolate(&self, x: T) -> [T; 4] {
        let a = self.angles;
        let n = a.len();
        if x >= a[n - 1] {
            // Periodic wrap segment from the last row back to the first at a₀ + 2π (mirrored
            // tables end at π, where x ≤ π; x = π lands here with a zero-length step).
            let span = a[0] + cst::<T>(2.0) * T::pi() - a[n - 1];
            let (r0, r1) = (self.row(n - 1), self.row(0));
            if self.symmetry == TableSymmetry::Mirrored || span <= T::zero() {
                return r0;
            }
            let w = (x - a[n - 1]) / span;
            return core::array::from_fn(|i| r0[i] + (r1[i] - r0[i]) * w);
        }
        // Bisection: a[lo] ≤ x < a[hi]; at most 64 steps for any slice length.
        let (mut lo, mut hi) = (0usize, n - 1);
        if x < a[0] {
            return self.row(0);
        }
        for _ in 0..64 {
            if hi - lo <= 1 {
                break;
            }
            let mid = lo + (hi - lo) / 2;
            if a[mid] <= x {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let w = (x - a[lo]) / (a[hi] - a[lo]);
        let (r0, r1) = (self.row(lo), self.row(hi));
        core::array::from_fn(|i| r0[i] + (r1[i] - r0[i]) * w)
    }
}

impl<T: Real> WindCoefficientModel<T> for CoefficientTable<'_, T> {
    /// The interpolated coefficients at `γ_rw` (rad), taken modulo 2π into the table's period
    /// (periodic) or mirrored onto `[0, π]` (mirrored).
    fn coefficients(&self, gamma_rw: T) -> Result<WindCoefficients<T>> {
        let g = finite_angle(gamma_rw)?;
        let two_pi = cst::<T>(2.0) * T::pi();
        let r = match self.symmetry {
            TableSymmetry::Periodic => {
                // Into [a₀, a₀ + 2π): the exact remainder, then one correction each way.
                let a0 = self.angles[0];
                let mut x = a0 + (g - a0) % two_pi;
                if x < a0 {
                    x += two_pi;
                }
                if x >= a0 + two_pi {
                    x -= two_pi;
                }
                self.interpolate(x)
            }
            TableSymmetry::Mirrored => {
                let w = wrap_angle(g);
                let r = self.interpolate(w.abs());
                if w < T::zero() {
                    [r[0], -r[1], -r[2], -r[3]]
                } else {
                    r
                }
            }
        };
        Ok(WindCoefficients {
            cx: r[0],
            cy: r[1],
            ck: r[2],
            cn: r[3],
        })
    }

    fn areas(&self) -> &WindAreas<T> {
        &self.areas
    }
}

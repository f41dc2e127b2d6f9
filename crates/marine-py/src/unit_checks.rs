//! The native half of the rpm-for-rad/s check of `marine_dynamics.unit_checks`.
//!
//! A model lists its shaft-speed inputs with their limits ([`crate::models::Row::shaft_inputs`]).
//! The native paths that read inputs (`Model.derivative`, and the `Simulator`'s `step`, `rhs`,
//! `simulate` and `simulate_batch`) find the largest `|u_i|` of each shaft column while they
//! check the inputs anyway, without allocating, and compare it with [`SHAFT_FACTOR`] times the
//! limit. Only a command beyond that calls back into Python
//! (`marine_dynamics.unit_checks._native_shaft_report`), which warns, raises or does nothing
//! according to the mode of `unit_checks.set_unit_checks`: the common path never touches Python.

use pyo3::prelude::*;

/// A shaft command above this multiple of its limit is reported; the same number as
/// `marine_dynamics.unit_checks.SHAFT_FACTOR` (a test checks both sides of it).
pub const SHAFT_FACTOR: f64 = 5.0;

/// A shaft input `(index, limit in rad/s)`, the limit finite or infinite and `> 0`.
pub type Shaft = (usize, f64);

/// A shaft command beyond [`SHAFT_FACTOR`] times its limit: the input index, the largest
/// `|u_i|` and the limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Excess {
    /// The input index.
    pub index: usize,
    /// The largest magnitude of the command (its unit, rad/s).
    pub worst: f64,
    /// The model's limit (rad/s).
    pub limit: f64,
}

/// The shaft inputs of a model's list that are real limits (`> 0`; `NaN` and `≤ 0` dropped).
pub fn valid(shafts: Vec<Shaft>) -> Vec<Shaft> {
    shafts.into_iter().filter(|&(_, lim)| lim > 0.0).collect()
}

/// What one pass over row-major inputs found: whether every value is finite, and the first
/// shaft command beyond [`SHAFT_FACTOR`] times its limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scan {
    /// Every value is finite.
    pub finite: bool,
    /// The first shaft input (in the order of the list) beyond the factor, if any.
    pub excess: Option<Excess>,
}

/// Up to this many inputs, [`scan`] makes one pass over the rows that keeps the largest
/// magnitude of every column; wider inputs are read once for finiteness and once per shaft.
const COLUMNS: usize = 16;

/// Clears the sign bit: for finite doubles the bits of `|v|` as an integer grow with `|v|`, and
/// infinities and NaN lie above [`INF_BITS`].
const ABS_BITS: u64 = !(1 << 63);
const INF_BITS: u64 = 0x7FF0_0000_0000_0000;

/// The bits of the largest `|v|` of each of the `NU` columns (integer maxima: branch-free).
fn column_max<const NU: usize>(data: &[f64]) -> [u64; COLUMNS] {
    let mut w = [0_u64; COLUMNS];
    for row in data.chunks_exact(NU) {
        for j in 0..NU {
            w[j] = w[j].max(row[j].to_bits() & ABS_BITS);
        }
    }
    w
}

/// One pass over `data` (row-major, `n_u` columns): whether it is finite, and the first shaft of
/// `shafts` whose largest `|u_i|` exceeds [`SHAFT_FACTOR`] times its limit (a column holding an
/// infinity or NaN is not compared; indices `≥ n_u` are ignored). No allocation.
pub fn scan(shafts: &[Shaft], data: &[f64], n_u: usize) -> Scan {
    macro_rules! by_width {
        ($($n:literal)+) => {
            match n_u {
                $($n => Some(column_max::<$n>(data)),)+
                _ => None,
            }
        };
    }
    let over = |index: usize, worst: f64, limit: f64| {
        (worst.is_finite() && worst > SHAFT_FACTOR * limit).then_some(Excess {
            index,
            worst,
            limit,
        })
    };
    let mut shafts = shafts.iter().filter(|&&(i, _)| i < n_u);
    match by_width!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16) {
        Some(w) => Scan {
            finite: w[..n_u].iter().all(|&b| b < INF_BITS),
            excess: shafts.find_map(|&(i, limit)| over(i, f64::from_bits(w[i]), limit)),
        },
        None => Scan {
            finite: data.iter().all(|v| v.is_finite()),
            excess: shafts.find_map(|&(i, limit)| {
                let worst = data
                    .iter()
                    .skip(i)
                    .step_by(n_u.max(1))
                    .fold(0.0_f64, |w, v| if v.abs() > w { v.abs() } else { w });
                over(i, worst, limit)
            }),
        },
    }
}

/// The shaft part of [`scan`].
pub fn excess(shafts: &[Shaft], data: &[f64], n_u: usize) -> Option<Excess> {
    scan(shafts, data, n_u).excess
}

static REPORT: pyo3::sync::PyOnceLock<Py<PyAny>> = pyo3::sync::PyOnceLock::new();

/// Reports `e` through `marine_dynamics.unit_checks` (a `MarineWarning`, a `MarineError` or
/// nothing, by its mode). `stacklevel` 1 attributes a warning to the Python code that called the
/// native function, 2 to its caller (for the methods the Python `Simulator` wraps).
///
/// # Errors
/// The `MarineError` of the `"raise"` mode, a warning turned into an error by a filter, or a
/// failure to import the module.
pub fn report(py: Python<'_>, e: Option<Excess>, stacklevel: u32) -> PyResult<()> {
    let Some(e) = e else {
        return Ok(());
    };
    let f = REPORT.import(py, "marine_dynamics.unit_checks", "_native_shaft_report")?;
    f.call1((e.index, e.worst, e.limit, stacklevel))?;
    Ok(())
}

/// [`excess`] then [`report`].
///
/// # Errors
/// As [`report`].
pub fn check(
    py: Python<'_>,
    shafts: &[Shaft],
    data: &[f64],
    n_u: usize,
    stacklevel: u32,
) -> PyResult<()> {
    report(py, excess(shafts, data, n_u), stacklevel)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_shaft_beyond_the_factor_is_reported() {
        let shafts = [(0, 10.0), (2, 100.0)];
        // Two rows of three inputs.
        let ok = [50.0, 1e9, -500.0, -49.0, 0.0, 499.0];
        assert_eq!(excess(&shafts, &ok, 3), None);
        let bad = [50.0, 0.0, -500.0, -49.0, 0.0, -501.0];
        assert_eq!(
            excess(&shafts, &bad, 3),
            Some(Excess {
                index: 2,
                worst: 501.0,
                limit: 100.0
            })
        );
        let both = [51.0, 0.0, 600.0];
        assert_eq!(excess(&shafts, &both, 3).map(|e| e.index), Some(0));
        // A column with an infinity or NaN is not compared (the callers report it); an index
        // beyond n_u is ignored.
        assert_eq!(excess(&shafts, &[f64::INFINITY, 0.0, f64::NAN], 3), None);
        assert_eq!(
            excess(&shafts, &[f64::NAN, 0.0, 0.0, 60.0, 0.0, 0.0], 3),
            None
        );
        assert_eq!(excess(&[(5, 1.0)], &[100.0, 100.0], 2), None);
        assert_eq!(excess(&shafts, &[], 3), None);
        assert_eq!(excess(&shafts, &[1e9], 0), None);
    }

    #[test]
    fn wide_inputs_are_scanned_by_column() {
        for n_u in [11, 40] {
            let shafts: Vec<Shaft> = (0..n_u).map(|i| (i, 1.0)).collect();
            let mut rows = vec![0.0; 3 * n_u];
            rows[2 * n_u + 10] = -6.0;
            assert_eq!(excess(&shafts, &rows, n_u).map(|e| e.index), Some(10));
            rows[2 * n_u + 10] = 5.0;
            assert_eq!(excess(&shafts, &rows, n_u), None);
            rows[n_u + 3] = f64::INFINITY; // a column with an infinity is skipped
            rows[3] = 100.0;
            assert_eq!(excess(&shafts, &rows, n_u), None);
        }
    }

    #[test]
    fn one_pass_finds_non_finite_values() {
        for n_u in [1, 6, 16, 17] {
            let mut data = vec![-1e308; 4 * n_u];
            assert!(scan(&[], &data, n_u).finite);
            for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
                data[3 * n_u + n_u - 1] = bad;
                assert!(!scan(&[(0, 1e300)], &data, n_u).finite, "{n_u} {bad}");
            }
        }
        assert!(scan(&[], &[], 0).finite);
    }

    #[test]
    fn invalid_limits_are_dropped() {
        assert_eq!(
            valid(vec![(0, 0.0), (1, f64::NAN), (2, -1.0), (3, 2.0)]),
            vec![(3, 2.0)]
        );
    }
}

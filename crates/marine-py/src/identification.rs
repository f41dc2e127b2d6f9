//! Bindings of `marine_core::identification` (least-squares identification of a craft with
//! diagonal mass and damping).
//!
//! Only conversions: the regressor, the normal equations and the identifiability analysis are
//! in the core.

use marine_core::identification::{self, Excitation, LeastSquares, N_PARAMETERS};
use marine_core::nalgebra::{Matrix3, Vector6};
use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{IntoPy, RealArg, array, marine_err, matrix, shape_text, to_py2, vector};

/// `Φ(R, ν, ν̇)`, shape (6, 22).
#[pyfunction]
pub fn identification_regressor<'py>(
    py: Python<'py>,
    rotation: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
    nu_dot: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let r: Matrix3<f64> = matrix(rotation, "rotation")?;
    let v: Vector6<f64> = vector(nu, "nu")?;
    let vd: Vector6<f64> = vector(nu_dot, "nu_dot")?;
    Ok(to_py2(py, &identification::regressor(&r, &v, &vd)))
}

fn samples(obj: &Bound<'_, PyAny>, name: &str, tail: &[usize]) -> PyResult<(usize, Vec<f64>)> {
    let (shape, data) = array(obj, name)?;
    if shape.len() != tail.len() + 1 || shape[1..] != *tail {
        let t: Vec<String> = tail.iter().map(|k| k.to_string()).collect();
        return Err(marine_err(format!(
            "{name} must have shape (n, {}), got {}",
            t.join(", "),
            shape_text(&shape)
        )));
    }
    Ok((shape[0], data))
}

/// Least-squares estimate from `n` samples: rotations `(n, 3, 3)`, `nu`, `nu_dot`, `tau`
/// `(n, 6)`. Returns a dict with `theta`, `eigenvalues`, `rank`, `sufficient`,
/// `rms_residual`, `unidentifiable` (shape `(22 − rank, 22)`) and `parameter_names`.
#[pyfunction]
#[pyo3(
    signature = (rotations, nu, nu_dot, tau, tolerance = RealArg::val(1e-12)),
    text_signature = "(rotations, nu, nu_dot, tau, tolerance=1e-12)"
)]
pub fn identify<'py>(
    py: Python<'py>,
    rotations: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
    nu_dot: &Bound<'py, PyAny>,
    tau: &Bound<'py, PyAny>,
    tolerance: RealArg,
) -> PyResult<Bound<'py, PyDict>> {
    let tolerance = tolerance.get("tolerance")?;
    let (n, r) = samples(rotations, "rotations", &[3, 3])?;
    let (n1, v) = samples(nu, "nu", &[6])?;
    let (n2, vd) = samples(nu_dot, "nu_dot", &[6])?;
    let (n3, t) = samples(tau, "tau", &[6])?;
    if n1 != n || n2 != n || n3 != n {
        return Err(marine_err(format!(
            "rotations, nu, nu_dot and tau must have the same number of samples, got {n}, {n1}, \
             {n2}, {n3}"
        )));
    }
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(marine_err(format!(
            "tolerance must be > 0, got {tolerance}"
        )));
    }
    let mut ls = LeastSquares::new();
    for k in 0..n {
        let rk = Matrix3::from_row_slice(&r[9 * k..9 * k + 9]);
        ls.add(
            &rk,
            &Vector6::from_column_slice(&v[6 * k..6 * k + 6]),
            &Vector6::from_column_slice(&vd[6 * k..6 * k + 6]),
            &Vector6::from_column_slice(&t[6 * k..6 * k + 6]),
        )
        .py()?;
    }
    let est = ls.estimate(tolerance).py()?;
    let hidden: Vec<_> = est.unidentifiable().collect();
    let un = Array2::from_shape_fn((hidden.len(), N_PARAMETERS), |(i, j)| hidden[i][j]);
    let d = PyDict::new(py);
    d.set_item("theta", PyArray1::from_slice(py, est.theta.as_slice()))?;
    d.set_item(
        "eigenvalues",
        PyArray1::from_slice(py, est.eigenvalues.as_slice()),
    )?;
    d.set_item("rank", est.rank)?;
    d.set_item("sufficient", est.excitation == Excitation::Sufficient)?;
    d.set_item("rms_residual", est.rms_residual)?;
    d.set_item("unidentifiable", PyArray2::from_owned_array(py, un))?;
    d.set_item("parameter_names", identification::PARAMETER_NAMES.to_vec())?;
    Ok(d)
}

/// Registers the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(identification_regressor, m)?)?;
    m.add_function(wrap_pyfunction!(identify, m)?)?;
    Ok(())
}

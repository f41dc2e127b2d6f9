//! Binding of `marine_core::trim`: the trim (equilibrium) of any bound model.
//!
//! Only conversions: the Python layer (`marine_dynamics.trim`) resolves state and input names
//! to the masks passed here.

use numpy::PyArray1;
use pyo3::prelude::*;

use crate::convert::{IntoPy, array, marine_err, shape_text};
use marine_core::model::DynTrimSpec;

/// A 1-D numpy array.
type A1<'py> = Bound<'py, PyArray1<f64>>;

/// `(x, u, x_dot, residual, iterations, exact)` of a trim.
type TrimTuple<'py> = (A1<'py>, A1<'py>, A1<'py>, f64, usize, bool);

/// Checks that `v` has `n` entries.
fn mask_len(v: &[bool], n: usize, name: &str) -> PyResult<()> {
    if v.len() == n {
        Ok(())
    } else {
        Err(marine_err(format!(
            "{name} must have {n} entries, got {}",
            v.len()
        )))
    }
}

/// The trim of `model` nearest to `(x0, u0)`; the attitude form is chosen by `len(x0)`.
#[pyfunction]
#[pyo3(signature = (model, x0, u0, free_states, free_inputs, constrained, target, tolerance, max_iterations))]
#[allow(clippy::too_many_arguments)]
pub fn trim<'py>(
    py: Python<'py>,
    model: &Bound<'py, PyAny>,
    x0: &Bound<'py, PyAny>,
    u0: &Bound<'py, PyAny>,
    free_states: Vec<bool>,
    free_inputs: Vec<bool>,
    constrained: Vec<bool>,
    target: &Bound<'py, PyAny>,
    tolerance: f64,
    max_iterations: usize,
) -> PyResult<TrimTuple<'py>> {
    let (xs, xd) = array(x0, "x0")?;
    let (us, ud) = array(u0, "u0")?;
    let (ts, td) = array(target, "target")?;
    let m = crate::linearization::form_of(model, xs.first().copied().filter(|_| xs.len() == 1))?;
    for (shape, n, name) in [
        (&xs, m.n_x(), "x0"),
        (&us, m.n_u(), "u0"),
        (&ts, m.n_x(), "target"),
    ] {
        if *shape != [n] {
            return Err(marine_err(format!(
                "{name} must have shape ({n},), got {}",
                shape_text(shape)
            )));
        }
    }
    for (v, name) in [(&xd, "x0"), (&ud, "u0"), (&td, "target")] {
        if let Some(i) = v.iter().position(|z| !z.is_finite()) {
            return Err(marine_err(format!(
                "{name} must be finite, got a non-finite value at index {i}"
            )));
        }
    }
    mask_len(&free_states, m.n_x(), "free_states")?;
    mask_len(&free_inputs, m.n_u(), "free_inputs")?;
    mask_len(&constrained, m.n_x(), "constrained")?;
    let spec = DynTrimSpec {
        free_states: &free_states,
        free_inputs: &free_inputs,
        constrained: &constrained,
        target: &td,
        tolerance,
        max_iterations,
    };
    let t = m.trim(&xd, &ud, &spec).py()?;
    Ok((
        PyArray1::from_slice(py, &t.x),
        PyArray1::from_slice(py, &t.u),
        PyArray1::from_slice(py, &t.x_dot),
        t.residual,
        t.iterations,
        t.exact,
    ))
}

/// Registers the function.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(trim, m)?)?;
    Ok(())
}

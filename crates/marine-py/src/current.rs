//! Bindings of `marine_core::current` (ocean current: relative velocity, current acceleration,
//! disturbance and persistent regressors) and `marine_core::Current::velocity_ned`.

use marine_core::nalgebra::{Matrix3, Vector3, Vector6};
use marine_core::{Current, Environment, current};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::convert::{IntoPy, RealArg, matrix, to_py1, to_py2, vector};

fn args(
    nu: &Bound<'_, PyAny>,
    r: &Bound<'_, PyAny>,
    v_c_ned: &Bound<'_, PyAny>,
) -> PyResult<(Vector6<f64>, Matrix3<f64>, Vector3<f64>)> {
    Ok((
        vector(nu, "nu")?,
        matrix(r, "R")?,
        vector(v_c_ned, "v_c_ned")?,
    ))
}

/// `v_cⁿ = [V_c cos β_c, V_c sin β_c, w_c]` of a current of speed `V_c ≥ 0` flowing towards `β_c`.
#[pyfunction]
#[pyo3(
    signature = (speed, direction, vertical = RealArg::val(0.0)),
    text_signature = "(speed, direction, vertical=0.0)"
)]
pub fn current_velocity_ned<'py>(
    py: Python<'py>,
    speed: RealArg,
    direction: RealArg,
    vertical: RealArg,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let speed = speed.get("speed")?;
    let direction = direction.get("direction")?;
    let vertical = vertical.get("vertical")?;
    let env = Environment {
        current: Current {
            speed,
            direction,
            vertical,
        },
        ..Environment::<f64>::default()
    };
    env.validate().py()?;
    Ok(to_py1(py, &env.current.velocity_ned()))
}

/// `ν_c = [Rᵀ v_cⁿ; 0₃]`.
#[pyfunction]
pub fn current_velocity_body<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v_c_ned: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (r, v) = (matrix::<3, 3>(r, "R")?, vector::<3>(v_c_ned, "v_c_ned")?);
    Ok(to_py1(py, &current::current_velocity(&r, &v)))
}

#[pyfunction]
pub fn current_relative_velocity<'py>(
    py: Python<'py>,
    nu: &Bound<'py, PyAny>,
    r: &Bound<'py, PyAny>,
    v_c_ned: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (nu, r, v) = args(nu, r, v_c_ned)?;
    Ok(to_py1(py, &current::relative_velocity(&nu, &r, &v)))
}

#[pyfunction]
pub fn current_acceleration<'py>(
    py: Python<'py>,
    nu: &Bound<'py, PyAny>,
    r: &Bound<'py, PyAny>,
    v_c_ned: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (nu, r, v) = args(nu, r, v_c_ned)?;
    Ok(to_py1(py, &current::current_acceleration(&nu, &r, &v)))
}

#[pyfunction]
pub fn current_disturbance_regressor<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    Ok(to_py2(
        py,
        &current::disturbance_regressor(&matrix::<3, 3>(r, "R")?),
    ))
}

#[pyfunction]
pub fn current_persistent_regressor_body<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    Ok(to_py2(
        py,
        &current::persistent_regressor_body(&matrix::<3, 3>(r, "R")?),
    ))
}

#[pyfunction]
pub fn current_persistent_regressor_ned<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    Ok(to_py2(
        py,
        &current::persistent_regressor_ned(&matrix::<3, 3>(r, "R")?),
    ))
}

/// Registers the functions of this file.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(current_velocity_ned, m)?)?;
    m.add_function(wrap_pyfunction!(current_velocity_body, m)?)?;
    m.add_function(wrap_pyfunction!(current_relative_velocity, m)?)?;
    m.add_function(wrap_pyfunction!(current_acceleration, m)?)?;
    m.add_function(wrap_pyfunction!(current_disturbance_regressor, m)?)?;
    m.add_function(wrap_pyfunction!(current_persistent_regressor_body, m)?)?;
    m.add_function(wrap_pyfunction!(current_persistent_regressor_ned, m)?)?;
    Ok(())
}

//! Bindings of `marine_core::current` (ocean current: relative velocity, current acceleration,
//! disturbance and persistent regressors) and `marine_core::Current::velocity_ned`.
//!
//! Every result is checked at this boundary: finite inputs whose result overflows (a 10³⁰⁸
//! current speed times a rotation entry above one) raise `MarineError` naming the function and
//! its inputs.

use marine_core::nalgebra::{Matrix3, Vector3, Vector6};
use marine_core::{Current, Environment, current};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::convert::{IntoPy, RealArg, matrix, to_py1_finite, to_py2_finite, vector};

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
    to_py1_finite(
        py,
        &env.current.velocity_ned(),
        "current_velocity_ned",
        "speed, direction and vertical",
    )
}

/// `ν_c = [Rᵀ v_cⁿ; 0₃]`.
#[pyfunction]
pub fn current_velocity_body<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v_c_ned: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (r, v) = (matrix::<3, 3>(r, "R")?, vector::<3>(v_c_ned, "v_c_ned")?);
    to_py1_finite(
        py,
        &current::current_velocity(&r, &v),
        "current_velocity_body",
        "R and v_c_ned",
    )
}

#[pyfunction]
pub fn current_relative_velocity<'py>(
    py: Python<'py>,
    nu: &Bound<'py, PyAny>,
    r: &Bound<'py, PyAny>,
    v_c_ned: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (nu, r, v) = args(nu, r, v_c_ned)?;
    to_py1_finite(
        py,
        &current::relative_velocity(&nu, &r, &v),
        "current_relative_velocity",
        "nu, R and v_c_ned",
    )
}

#[pyfunction]
pub fn current_acceleration<'py>(
    py: Python<'py>,
    nu: &Bound<'py, PyAny>,
    r: &Bound<'py, PyAny>,
    v_c_ned: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (nu, r, v) = args(nu, r, v_c_ned)?;
    to_py1_finite(
        py,
        &current::current_acceleration(&nu, &r, &v),
        "current_acceleration",
        "nu, R and v_c_ned",
    )
}

#[pyfunction]
pub fn current_disturbance_regressor<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &current::disturbance_regressor(&matrix::<3, 3>(r, "R")?),
        "current_disturbance_regressor",
        "R",
    )
}

#[pyfunction]
pub fn current_persistent_regressor_body<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &current::persistent_regressor_body(&matrix::<3, 3>(r, "R")?),
        "current_persistent_regressor_body",
        "R",
    )
}

#[pyfunction]
pub fn current_persistent_regressor_ned<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &current::persistent_regressor_ned(&matrix::<3, 3>(r, "R")?),
        "current_persistent_regressor_ned",
        "R",
    )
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

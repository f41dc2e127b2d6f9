//! Bindings of `marine_core::math` and `marine_core::kinematics`.

use marine_core::kinematics::{euler, quaternion};
use marine_core::math;
use marine_core::nalgebra::{UnitQuaternion, Vector3, Vector4};
use numpy::{PyArray1, PyArray2, PyArrayDyn};
use pyo3::prelude::*;

use crate::convert::{IntoPy, array, marine_err, matrix, to_py1_finite, to_py2_finite, vector};

/// A unit quaternion argument `[η, ε₁, ε₂, ε₃]` (norm within 1e-6 of 1, renormalised).
pub fn unit_quaternion(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<UnitQuaternion<f64>> {
    let q: Vector4<f64> = vector(obj, name)?;
    quaternion::from_array(&q).map_err(|_| {
        marine_err(format!(
            "{name} must be a unit quaternion [eta, eps1, eps2, eps3] (norm 1 within 1e-6), got norm {}",
            q.norm()
        ))
    })
}

#[pyfunction]
pub fn skew<'py>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(py, &math::skew(&vector::<3>(a, "a")?), "skew", "a")
}

#[pyfunction]
#[pyo3(name = "vex")]
pub fn vex_py<'py>(py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let m = matrix::<3, 3>(s, "S")?;
    to_py1_finite(py, &math::vex(&m).py()?, "vex", "S")
}

#[pyfunction]
pub fn h_matrix<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(py, &math::h_matrix(&vector::<3>(r, "r")?), "h_matrix", "r")
}

/// `ssa` elementwise over any array shape; `deg` selects degrees.
#[pyfunction]
#[pyo3(signature = (angle, deg = false))]
pub fn ssa_array<'py>(
    py: Python<'py>,
    angle: &Bound<'py, PyAny>,
    deg: bool,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let (shape, data) = array(angle, "angle")?;
    if data.iter().any(|v| !v.is_finite()) {
        return Err(marine_err("angle must be finite, got NaN or infinity"));
    }
    let out: Vec<f64> = data
        .iter()
        .map(|&a| if deg { math::ssa_deg(a) } else { math::ssa(a) })
        .collect();
    let arr = numpy::ndarray::ArrayD::from_shape_vec(shape, out)
        .map_err(|e| marine_err(format!("angle: {e}")))?;
    Ok(PyArrayDyn::from_owned_array(py, arr))
}

#[pyfunction]
pub fn euler_rotation<'py>(
    py: Python<'py>,
    theta: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &euler::rotation(&vector::<3>(theta, "angles")?),
        "euler_rotation",
        "angles",
    )
}

#[pyfunction]
pub fn euler_transformation<'py>(
    py: Python<'py>,
    theta: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &euler::transformation(&vector::<3>(theta, "angles")?).py()?,
        "euler_transformation",
        "angles",
    )
}

#[pyfunction]
pub fn euler_transformation_inverse<'py>(
    py: Python<'py>,
    theta: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &euler::transformation_inverse(&vector::<3>(theta, "angles")?),
        "euler_transformation_inverse",
        "angles",
    )
}

#[pyfunction]
pub fn euler_jacobian<'py>(
    py: Python<'py>,
    eta: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &euler::jacobian(&vector::<6>(eta, "eta")?).py()?,
        "euler_jacobian",
        "eta",
    )
}

#[pyfunction]
pub fn euler_jacobian_inverse<'py>(
    py: Python<'py>,
    eta: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &euler::jacobian_inverse(&vector::<6>(eta, "eta")?),
        "euler_jacobian_inverse",
        "eta",
    )
}

#[pyfunction]
pub fn euler_eta_dot<'py>(
    py: Python<'py>,
    eta: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (e, n) = (vector::<6>(eta, "eta")?, vector::<6>(nu, "nu")?);
    to_py1_finite(
        py,
        &euler::eta_dot(&e, &n).py()?,
        "euler_eta_dot",
        "eta and nu",
    )
}

#[pyfunction]
pub fn euler_body_velocity<'py>(
    py: Python<'py>,
    eta: &Bound<'py, PyAny>,
    eta_dot: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (e, d) = (vector::<6>(eta, "eta")?, vector::<6>(eta_dot, "eta_dot")?);
    to_py1_finite(
        py,
        &euler::body_velocity(&e, &d),
        "euler_body_velocity",
        "eta and eta_dot",
    )
}

#[pyfunction]
pub fn euler_from_rotation<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    to_py1_finite(
        py,
        &euler::from_rotation(&matrix::<3, 3>(r, "R")?),
        "euler_from_rotation",
        "R",
    )
}

#[pyfunction]
pub fn quat_rotation<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &quaternion::rotation(&unit_quaternion(q, "q")?),
        "quat_rotation",
        "q",
    )
}

#[pyfunction]
pub fn quat_transformation<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &quaternion::transformation(&unit_quaternion(q, "q")?),
        "quat_transformation",
        "q",
    )
}

#[pyfunction]
pub fn quat_derivative<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    omega: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = unit_quaternion(q, "q")?;
    to_py1_finite(
        py,
        &quaternion::derivative(&q, &vector::<3>(omega, "omega")?),
        "quat_derivative",
        "q and omega",
    )
}

#[pyfunction]
pub fn quat_angular_velocity<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    q_dot: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = unit_quaternion(q, "q")?;
    to_py1_finite(
        py,
        &quaternion::angular_velocity(&q, &vector::<4>(q_dot, "q_dot")?),
        "quat_angular_velocity",
        "q and q_dot",
    )
}

#[pyfunction]
pub fn quat_jacobian<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &quaternion::jacobian(&unit_quaternion(q, "q")?),
        "quat_jacobian",
        "q",
    )
}

#[pyfunction]
pub fn quat_eta_dot<'py>(
    py: Python<'py>,
    eta: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let e = vector::<7>(eta, "eta")?;
    let n = vector::<6>(nu, "nu")?;
    unit_quaternion(
        &PyArray1::from_slice(eta.py(), &e.as_slice()[3..7]).into_any(),
        "eta[3:7]",
    )?;
    to_py1_finite(
        py,
        &quaternion::eta_dot(&e, &n).py()?,
        "quat_eta_dot",
        "eta and nu",
    )
}

#[pyfunction]
#[pyo3(signature = (theta, canonical = true))]
pub fn quat_from_euler<'py>(
    py: Python<'py>,
    theta: &Bound<'py, PyAny>,
    canonical: bool,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let a = vector::<3>(theta, "angles")?;
    let q = if canonical {
        quaternion::from_euler(&a)
    } else {
        quaternion::from_euler_half_angles(&a)
    };
    to_py1_finite(py, &quaternion::to_array(&q), "quat_from_euler", "angles")
}

#[pyfunction]
pub fn quat_to_euler<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    to_py1_finite(
        py,
        &quaternion::to_euler(&unit_quaternion(q, "q")?),
        "quat_to_euler",
        "q",
    )
}

#[pyfunction]
pub fn quat_from_rotation<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = quaternion::from_rotation(&matrix::<3, 3>(r, "R")?).py()?;
    to_py1_finite(py, &quaternion::to_array(&q), "quat_from_rotation", "R")
}

#[pyfunction]
pub fn quat_product<'py>(
    py: Python<'py>,
    q1: &Bound<'py, PyAny>,
    q2: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let p = quaternion::product(&unit_quaternion(q1, "q1")?, &unit_quaternion(q2, "q2")?);
    to_py1_finite(py, &quaternion::to_array(&p), "quat_product", "q1 and q2")
}

#[pyfunction]
pub fn quat_canonical<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = quaternion::canonical(&unit_quaternion(q, "q")?);
    to_py1_finite(py, &quaternion::to_array(&q), "quat_canonical", "q")
}

#[pyfunction]
pub fn quat_attitude_error<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    q_d: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let e = quaternion::attitude_error(&unit_quaternion(q, "q")?, &unit_quaternion(q_d, "q_d")?);
    to_py1_finite(
        py,
        &quaternion::to_array(&e),
        "quat_attitude_error",
        "q and q_d",
    )
}

#[pyfunction]
pub fn quat_attitude_error_derivative<'py>(
    py: Python<'py>,
    q_error: &Bound<'py, PyAny>,
    omega: &Bound<'py, PyAny>,
    omega_d: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let qe = unit_quaternion(q_error, "q_error")?;
    let w: Vector3<f64> = vector(omega, "omega")?;
    let wd: Vector3<f64> = vector(omega_d, "omega_d")?;
    to_py1_finite(
        py,
        &quaternion::attitude_error_derivative(&qe, &w, &wd),
        "quat_attitude_error_derivative",
        "q_error, omega and omega_d",
    )
}

#[pyfunction]
pub fn quat_rate_matrix<'py>(
    py: Python<'py>,
    omega: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &quaternion::rate_matrix(&vector::<3>(omega, "omega")?),
        "quat_rate_matrix",
        "omega",
    )
}

/// Registers the functions of this file.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(skew, m)?)?;
    m.add_function(wrap_pyfunction!(vex_py, m)?)?;
    m.add_function(wrap_pyfunction!(h_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(ssa_array, m)?)?;
    m.add_function(wrap_pyfunction!(euler_rotation, m)?)?;
    m.add_function(wrap_pyfunction!(euler_transformation, m)?)?;
    m.add_function(wrap_pyfunction!(euler_transformation_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(euler_jacobian, m)?)?;
    m.add_function(wrap_pyfunction!(euler_jacobian_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(euler_eta_dot, m)?)?;
    m.add_function(wrap_pyfunction!(euler_body_velocity, m)?)?;
    m.add_function(wrap_pyfunction!(euler_from_rotation, m)?)?;
    m.add_function(wrap_pyfunction!(quat_rotation, m)?)?;
    m.add_function(wrap_pyfunction!(quat_transformation, m)?)?;
    m.add_function(wrap_pyfunction!(quat_derivative, m)?)?;
    m.add_function(wrap_pyfunction!(quat_angular_velocity, m)?)?;
    m.add_function(wrap_pyfunction!(quat_jacobian, m)?)?;
    m.add_function(wrap_pyfunction!(quat_eta_dot, m)?)?;
    m.add_function(wrap_pyfunction!(quat_from_euler, m)?)?;
    m.add_function(wrap_pyfunction!(quat_to_euler, m)?)?;
    m.add_function(wrap_pyfunction!(quat_from_rotation, m)?)?;
    m.add_function(wrap_pyfunction!(quat_product, m)?)?;
    m.add_function(wrap_pyfunction!(quat_rate_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(quat_canonical, m)?)?;
    m.add_function(wrap_pyfunction!(quat_attitude_error, m)?)?;
    m.add_function(wrap_pyfunction!(quat_attitude_error_derivative, m)?)?;
    Ok(())
}

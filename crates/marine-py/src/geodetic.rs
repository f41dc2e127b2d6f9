//! Bindings of `marine_core::kinematics::{geodetic, attitude_determination}`, the general
//! quaternion product, and the small helpers of issue 14 (`damping`, `standard_models`).

use marine_core::damping;
use marine_core::kinematics::attitude_determination as ad;
use marine_core::kinematics::geodetic::{self, Geodetic};
use marine_core::kinematics::quaternion;
use marine_core::nalgebra::Vector3;
use marine_core::standard_models as sm;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::convert::{IntoPy, RealArg, array, marine_err, scalar, to_py1, to_py2, vector};

type V3 = (f64, f64, f64);

fn llh(l: f64, mu: f64, h: f64, names: [&str; 3]) -> PyResult<Geodetic<f64>> {
    Ok(Geodetic::new(
        scalar(l, names[0])?,
        scalar(mu, names[1])?,
        scalar(h, names[2])?,
    ))
}

/// ECEF `(x, y, z)` (m) of longitude, latitude (rad) and height (m).
#[pyfunction]
pub fn geodetic_llh_to_ecef(l: RealArg, mu: RealArg, h: RealArg) -> PyResult<V3> {
    let l = l.get("l")?;
    let mu = mu.get("mu")?;
    let h = h.get("h")?;
    let p = geodetic::llh_to_ecef(&llh(l, mu, h, ["l", "mu", "h"])?).py()?;
    Ok((p.x, p.y, p.z))
}

/// `(l, mu, h)` (rad, rad, m) of an ECEF position (m).
#[pyfunction]
pub fn geodetic_ecef_to_llh(x: RealArg, y: RealArg, z: RealArg) -> PyResult<V3> {
    let x = x.get("x")?;
    let y = y.get("y")?;
    let z = z.get("z")?;
    let p = Vector3::new(scalar(x, "x")?, scalar(y, "y")?, scalar(z, "z")?);
    let g = geodetic::ecef_to_llh(&p).py()?;
    Ok((g.longitude, g.latitude, g.height))
}

/// The 3x3 rotation from NED to ECEF at `(l, mu)` (rad).
#[pyfunction]
pub fn geodetic_rotation_ned_to_ecef<'py>(
    py: Python<'py>,
    l: RealArg,
    mu: RealArg,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    // Named as the Python `rotation_ned_to_ecef(longitude, latitude)`, which passes them on.
    let l = l.get("longitude")?;
    let mu = mu.get("latitude")?;
    let r = geodetic::rotation_ned_to_ecef(l, mu);
    Ok(to_py2(py, &r))
}

/// Flat-Earth NED `(x, y, z)` (m) of `(l, mu, h)` relative to the origin `(l0, mu0, h_ref)`.
#[pyfunction]
pub fn geodetic_llh_to_flat(
    l: RealArg,
    mu: RealArg,
    h: RealArg,
    l0: RealArg,
    mu0: RealArg,
    h_ref: RealArg,
) -> PyResult<V3> {
    let l = l.get("l")?;
    let mu = mu.get("mu")?;
    let h = h.get("h")?;
    let l0 = l0.get("l0")?;
    let mu0 = mu0.get("mu0")?;
    let h_ref = h_ref.get("h_ref")?;
    let p = geodetic::llh_to_flat(
        &llh(l, mu, h, ["l", "mu", "h"])?,
        &llh(l0, mu0, h_ref, ["l0", "mu0", "h_ref"])?,
    )
    .py()?;
    Ok((p.x, p.y, p.z))
}

/// `(l, mu, h)` of a flat-Earth NED position (m) relative to the origin `(l0, mu0, h_ref)`.
#[pyfunction]
pub fn geodetic_flat_to_llh(
    x: RealArg,
    y: RealArg,
    z: RealArg,
    l0: RealArg,
    mu0: RealArg,
    h_ref: RealArg,
) -> PyResult<V3> {
    let x = x.get("x")?;
    let y = y.get("y")?;
    let z = z.get("z")?;
    let l0 = l0.get("l0")?;
    let mu0 = mu0.get("mu0")?;
    let h_ref = h_ref.get("h_ref")?;
    let p = Vector3::new(scalar(x, "x")?, scalar(y, "y")?, scalar(z, "z")?);
    let g = geodetic::flat_to_llh(&p, &llh(l0, mu0, h_ref, ["l0", "mu0", "h_ref"])?).py()?;
    Ok((g.longitude, g.latitude, g.height))
}

fn columns3(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<Vector3<f64>>> {
    let (shape, data) = array(obj, name)?;
    if shape.len() != 2 || shape[0] != 3 {
        return Err(marine_err(format!(
            "{name} must have shape (3, N) (one vector per column), got {shape:?}"
        )));
    }
    let n = shape[1];
    Ok((0..n)
        .map(|j| Vector3::new(data[j], data[n + j], data[2 * n + j]))
        .collect())
}

/// QUEST: the unit quaternion `q` (eta >= 0) with `W ~ R(q) V`, columns of (3, N) arrays.
#[pyfunction]
pub fn attitude_quest<'py>(
    py: Python<'py>,
    w: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (w, v) = (columns3(w, "W")?, columns3(v, "V")?);
    let q = ad::quest(&w, &v).py()?;
    Ok(to_py1(py, &quaternion::to_array(&q)))
}

fn three(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<[Vector3<f64>; 3]> {
    let v = vector::<9>(obj, name)?;
    Ok([
        v.fixed_rows::<3>(0).into_owned(),
        v.fixed_rows::<3>(3).into_owned(),
        v.fixed_rows::<3>(6).into_owned(),
    ])
}

/// `(eta, q)` from three marker measurements `y` (9,), body positions `mb` (9,) and the camera
/// position (3,).
#[pyfunction]
#[allow(clippy::type_complexity)]
pub fn attitude_quest6dof<'py>(
    py: Python<'py>,
    y: &Bound<'py, PyAny>,
    mb: &Bound<'py, PyAny>,
    rcamera: &Bound<'py, PyAny>,
) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>)> {
    let (y, m) = (three(y, "y")?, three(mb, "mb")?);
    let rc = vector::<3>(rcamera, "rcamera")?;
    let (eta, q) = ad::quest6dof(&y, &m, &rc).py()?;
    Ok((to_py1(py, &eta), to_py1(py, &quaternion::to_array(&q))))
}

/// The Hamilton product of any two (not necessarily unit) quaternions `[eta, eps1, eps2, eps3]`.
#[pyfunction]
pub fn quat_hamilton_product<'py>(
    py: Python<'py>,
    q1: &Bound<'py, PyAny>,
    q2: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let p = quaternion::hamilton_product(&vector::<4>(q1, "q1")?, &vector::<4>(q2, "q2")?);
    if !p.iter().all(|x| x.is_finite()) {
        return Err(marine_err("quatprod overflows: the product is not finite"));
    }
    Ok(to_py1(py, &p))
}

/// The PD rule of thumb `T = T_n / (2 pi zeta)` (s).
#[pyfunction]
pub fn damping_time_constant_from_natural_period(
    natural_period: RealArg,
    zeta: RealArg,
) -> PyResult<f64> {
    let natural_period = natural_period.get("natural_period")?;
    let zeta = zeta.get("zeta")?;
    damping::time_constant_from_natural_period(natural_period, zeta).py()
}

/// `eta_p_dot = nu + r S eta_p`.
#[pyfunction]
pub fn vessel_parallel_rate<'py>(
    py: Python<'py>,
    eta_p: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let d = sm::vessel_parallel_rate(&vector::<6>(eta_p, "eta_p")?, &vector::<6>(nu, "nu")?);
    if !d.iter().all(|x| x.is_finite()) {
        return Err(marine_err(
            "vessel_parallel_rate overflows: the result is not finite",
        ));
    }
    Ok(to_py1(py, &d))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(geodetic_llh_to_ecef, m)?)?;
    m.add_function(wrap_pyfunction!(geodetic_ecef_to_llh, m)?)?;
    m.add_function(wrap_pyfunction!(geodetic_rotation_ned_to_ecef, m)?)?;
    m.add_function(wrap_pyfunction!(geodetic_llh_to_flat, m)?)?;
    m.add_function(wrap_pyfunction!(geodetic_flat_to_llh, m)?)?;
    m.add_function(wrap_pyfunction!(attitude_quest, m)?)?;
    m.add_function(wrap_pyfunction!(attitude_quest6dof, m)?)?;
    m.add_function(wrap_pyfunction!(quat_hamilton_product, m)?)?;
    m.add_function(wrap_pyfunction!(
        damping_time_constant_from_natural_period,
        m
    )?)?;
    m.add_function(wrap_pyfunction!(vessel_parallel_rate, m)?)?;
    Ok(())
}

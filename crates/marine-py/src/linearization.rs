//! Bindings of `marine_core::linearization` and `marine_core::standard_models`.
//!
//! Only conversions. `linearize_exact` differentiates a bound model on dual numbers (every
//! library model and the craft, bound with `crate::models::erase_linearizable`); the Python
//! layer falls back to central differences for user-defined Python models only.

use marine_core::nalgebra::{Matrix2, SMatrix, Vector2, Vector6};
use marine_core::standard_models::{
    self as sm, CruiseModel, DpModel, ManeuveringCoefficients, SwayYaw, SwayYawRepresentation,
};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{
    IntoPy, array, marine_err, matrix, scalar, shape_text, to_py1, to_py2, vector,
};

/// A 2-D numpy array.
type A2<'py> = Bound<'py, PyArray2<f64>>;
/// A 1-D numpy array.
type A1<'py> = Bound<'py, PyArray1<f64>>;

type Lin<'py> = (A2<'py>, A2<'py>, A2<'py>, A1<'py>);

/// The erased form of `model` whose state length is `n_x` (the default form otherwise).
pub(crate) fn form_of(
    model: &Bound<'_, PyAny>,
    n_x: Option<usize>,
) -> PyResult<crate::model::Core> {
    Ok(crate::models::base(model)?.get().form_by_len(n_x))
}

/// Whether `model` can be linearised exactly (dual numbers).
#[pyfunction]
pub fn supports_exact_linearization(model: &Bound<'_, PyAny>) -> bool {
    match form_of(model, None) {
        Ok(m) => m.exact_jacobians(),
        Err(_) => false,
    }
}

/// `(A, B, E, f0)` of a model at `(x0, u0)`, exact to rounding (dual numbers).
#[pyfunction]
pub fn linearize_exact<'py>(
    py: Python<'py>,
    model: &Bound<'py, PyAny>,
    x0: &Bound<'py, PyAny>,
    u0: &Bound<'py, PyAny>,
) -> PyResult<Lin<'py>> {
    let (xs, xd) = array(x0, "x0")?;
    let (us, ud) = array(u0, "u0")?;
    let m = form_of(model, xs.first().copied().filter(|_| xs.len() == 1))?;
    if xs != [m.n_x()] {
        return Err(marine_err(format!(
            "x0 must have shape ({},), got {}",
            m.n_x(),
            shape_text(&xs)
        )));
    }
    if us != [m.n_u()] {
        return Err(marine_err(format!(
            "u0 must have shape ({},), got {}",
            m.n_u(),
            shape_text(&us)
        )));
    }
    if let Some(i) = xd.iter().chain(ud.iter()).position(|v| !v.is_finite()) {
        return Err(marine_err(format!(
            "x0 and u0 must be finite, got a non-finite value at flat index {i}"
        )));
    }
    if !m.exact_jacobians() {
        return Err(marine_err(
            "model cannot be linearised exactly (no dual-number form); use central differences",
        ));
    }
    let l = m.linearize(&xd, &ud).py()?;
    let dyn2 = |a: &marine_core::nalgebra::DMatrix<f64>| {
        PyArray2::from_owned_array(
            py,
            numpy::ndarray::Array2::from_shape_fn((a.nrows(), a.ncols()), |(i, j)| a[(i, j)]),
        )
    };
    Ok((
        dyn2(&l.a),
        dyn2(&l.b),
        dyn2(&l.e),
        PyArray1::from_slice(py, l.f0.as_slice()),
    ))
}

/// `(A, B, E)` of the DP model `ẋ = A x + B u + E w`, `x = [η_p; ν]`.
#[pyfunction]
pub fn dp_model<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    d: &Bound<'py, PyAny>,
    g: &Bound<'py, PyAny>,
) -> PyResult<(A2<'py>, A2<'py>, A2<'py>)> {
    let dp = DpModel::new(
        &matrix::<6, 6>(m, "M")?,
        &matrix::<6, 6>(d, "D")?,
        &matrix::<6, 6>(g, "G")?,
    )
    .py()?;
    Ok((to_py2(py, &dp.a), to_py2(py, &dp.b), to_py2(py, &dp.e)))
}

/// `(A, B, E, F)` of the LPV cruise model at `u0`.
#[pyfunction]
pub fn cruise_model<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    n: &Bound<'py, PyAny>,
    g: &Bound<'py, PyAny>,
    u0: f64,
) -> PyResult<(A2<'py>, A2<'py>, A2<'py>, A2<'py>)> {
    let c = CruiseModel::new(
        &matrix::<6, 6>(m, "M")?,
        &matrix::<6, 6>(n, "N")?,
        &matrix::<6, 6>(g, "G")?,
        scalar(u0, "u0")?,
    )
    .py()?;
    Ok((
        to_py2(py, &c.a),
        to_py2(py, &c.b),
        to_py2(py, &c.e),
        to_py2(py, &c.f),
    ))
}

/// `N(u0)` of a Craft, exact.
#[pyfunction]
pub fn cruise_damping_matrix<'py>(
    py: Python<'py>,
    craft: &Bound<'py, crate::craft::Craft>,
    u0: f64,
) -> PyResult<A2<'py>> {
    let n = sm::cruise_damping_matrix(craft.get().core(), scalar(u0, "u0")?).py()?;
    Ok(to_py2(py, &n))
}

const COEFFICIENT_NAMES: [&str; 15] = [
    "mass", "x_g", "i_z", "x_udot", "y_vdot", "y_rdot", "n_vdot", "n_rdot", "x_u", "y_v", "y_r",
    "n_v", "n_r", "y_delta", "n_delta",
];

fn coefficients(d: &Bound<'_, PyDict>) -> PyResult<ManeuveringCoefficients<f64>> {
    let mut v = [0.0f64; 15];
    for (i, name) in COEFFICIENT_NAMES.iter().enumerate() {
        let item = d
            .get_item(name)?
            .ok_or_else(|| marine_err(format!("coefficients must contain {name:?}")))?;
        v[i] = scalar(item.extract::<f64>()?, name)?;
    }
    if let Some(k) = d
        .keys()
        .iter()
        .filter_map(|k| k.extract::<String>().ok())
        .find(|k| !COEFFICIENT_NAMES.contains(&k.as_str()))
    {
        return Err(marine_err(format!(
            "unknown coefficient {k:?}; expected {COEFFICIENT_NAMES:?}"
        )));
    }
    let c = ManeuveringCoefficients {
        mass: v[0],
        x_g: v[1],
        i_z: v[2],
        x_udot: v[3],
        y_vdot: v[4],
        y_rdot: v[5],
        n_vdot: v[6],
        n_rdot: v[7],
        x_u: v[8],
        y_v: v[9],
        y_r: v[10],
        n_v: v[11],
        n_r: v[12],
        y_delta: v[13],
        n_delta: v[14],
    };
    c.validate().py()?;
    Ok(c)
}

type SwayYawOut<'py> = (A2<'py>, A2<'py>, A1<'py>);

/// `(M, N, b)` of the sway-yaw model from the coefficients at `u0`.
#[pyfunction]
pub fn sway_yaw_model<'py>(
    py: Python<'py>,
    coefficients_: &Bound<'py, PyDict>,
    u0: f64,
    representation: &str,
) -> PyResult<SwayYawOut<'py>> {
    let rep = match representation {
        "clarke" => SwayYawRepresentation::Clarke,
        "davidson_schiff" => SwayYawRepresentation::DavidsonSchiff,
        "linearized" => SwayYawRepresentation::Linearized,
        other => {
            return Err(marine_err(format!(
                "representation must be one of \"clarke\", \"davidson_schiff\", \
                 \"linearized\", got {other:?}"
            )));
        }
    };
    let c = coefficients(coefficients_)?;
    let s = SwayYaw::from_coefficients(&c, scalar(u0, "u0")?, rep).py()?;
    Ok((to_py2(py, &s.m), to_py2(py, &s.n), to_py1(py, &s.b)))
}

fn sway_yaw(
    m: &Bound<'_, PyAny>,
    n: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
) -> PyResult<SwayYaw<f64>> {
    let m: Matrix2<f64> = matrix::<2, 2>(m, "M")?;
    let n: Matrix2<f64> = matrix::<2, 2>(n, "N")?;
    let b: Vector2<f64> = vector::<2>(b, "b")?;
    SwayYaw::new(m, n, b).py()
}

/// `(A, b')` of `M ν̇ + N ν = b δ`.
#[pyfunction]
pub fn sway_yaw_state_space<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    n: &Bound<'py, PyAny>,
    b: &Bound<'py, PyAny>,
) -> PyResult<(A2<'py>, A1<'py>)> {
    let s = sway_yaw(m, n, b)?;
    Ok((to_py2(py, s.system_matrix()), to_py1(py, s.input_vector())))
}

/// `(K, T1, T2, T3)` of the sway-yaw model.
#[pyfunction]
pub fn sway_yaw_nomoto(
    m: &Bound<'_, PyAny>,
    n: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
) -> PyResult<(f64, f64, f64, f64)> {
    let nm = sway_yaw(m, n, b)?.nomoto().py()?;
    Ok((nm.gain, nm.t1, nm.t2, nm.t3))
}

/// `(M, N)` (3×3) of the linearised maneuvering equations at `U`.
#[pyfunction]
pub fn linearized_maneuvering<'py>(
    py: Python<'py>,
    coefficients_: &Bound<'py, PyDict>,
    speed: f64,
) -> PyResult<(A2<'py>, A2<'py>)> {
    let c = coefficients(coefficients_)?;
    let (m, n) = c.linearized_maneuvering(scalar(speed, "speed")?);
    Ok((to_py2(py, &m), to_py2(py, &n)))
}

/// `η_p = Pᵀ(ψ) η`.
#[pyfunction]
pub fn vessel_parallel<'py>(py: Python<'py>, eta: &Bound<'py, PyAny>) -> PyResult<A1<'py>> {
    let e: Vector6<f64> = vector(eta, "eta")?;
    Ok(to_py1(py, &sm::vessel_parallel(&e)))
}

/// The natural frequency solving `ω = √(C/(m + A(ω)))` on a table.
#[pyfunction]
pub fn natural_frequency(
    c: f64,
    m: f64,
    omegas: &Bound<'_, PyAny>,
    added_mass: &Bound<'_, PyAny>,
) -> PyResult<f64> {
    let w = crate::convert::dvector(omegas, "omegas")?;
    let a = crate::convert::dvector(added_mass, "added_mass")?;
    sm::natural_frequency(c, m, w.as_slice(), a.as_slice()).py()
}

/// `√(BG_z W / (I − M_q̇))` for pitch, or with `K_ṗ` for roll.
#[pyfunction]
#[pyo3(signature = (bg_z, weight, inertia, added_inertia, axis = "pitch"))]
pub fn restoring_natural_frequency(
    bg_z: f64,
    weight: f64,
    inertia: f64,
    added_inertia: f64,
    axis: &str,
) -> PyResult<f64> {
    match axis {
        "pitch" => sm::pitch_natural_frequency(bg_z, weight, inertia, added_inertia).py(),
        "roll" => sm::roll_natural_frequency(bg_z, weight, inertia, added_inertia).py(),
        other => Err(marine_err(format!(
            "axis must be \"pitch\" or \"roll\", got {other:?}"
        ))),
    }
}

/// `(M_A, D_p)` of maneuvering theory from `A(0)` and the natural-frequency coefficients.
#[pyfunction]
pub fn frequency_independent_matrices<'py>(
    py: Python<'py>,
    a_zero: &Bound<'py, PyAny>,
    a_natural: &Bound<'py, PyAny>,
    b_natural: &Bound<'py, PyAny>,
) -> PyResult<(A2<'py>, A2<'py>)> {
    let a0: SMatrix<f64, 6, 6> = matrix(a_zero, "a_zero")?;
    let an = vector::<3>(a_natural, "a_natural")?;
    let bn = vector::<3>(b_natural, "b_natural")?;
    let (ma, dp) = sm::frequency_independent_matrices(&a0, an.into(), bn.into());
    Ok((to_py2(py, &ma), to_py2(py, &dp)))
}

/// Registers the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(supports_exact_linearization, m)?)?;
    m.add_function(wrap_pyfunction!(linearize_exact, m)?)?;
    m.add_function(wrap_pyfunction!(dp_model, m)?)?;
    m.add_function(wrap_pyfunction!(cruise_model, m)?)?;
    m.add_function(wrap_pyfunction!(cruise_damping_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(sway_yaw_model, m)?)?;
    m.add_function(wrap_pyfunction!(sway_yaw_state_space, m)?)?;
    m.add_function(wrap_pyfunction!(sway_yaw_nomoto, m)?)?;
    m.add_function(wrap_pyfunction!(linearized_maneuvering, m)?)?;
    m.add_function(wrap_pyfunction!(vessel_parallel, m)?)?;
    m.add_function(wrap_pyfunction!(natural_frequency, m)?)?;
    m.add_function(wrap_pyfunction!(restoring_natural_frequency, m)?)?;
    m.add_function(wrap_pyfunction!(frequency_independent_matrices, m)?)?;
    Ok(())
}

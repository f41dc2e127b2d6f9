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

use crate::convert::{
    IntoPy, RealArg, finite_result, matrix, to_py1_finite, to_py2_finite, vector,
};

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
    register_varying(m)
}

// ---------------------------------------------------------------------------------------------
// Time-varying currents: Gauss–Markov processes, depth profiles, time series
// (`marine_core::current::{gauss_markov, profile, varying}`).

use marine_core::Error;
use marine_core::current::{
    CurrentField, CurrentSeries, DepthScaled, Discretisation, GaussMarkov, GaussMarkovCurrent,
    Limiter, PowerLaw, TabulatedProfile,
};
use marine_core::random::Rng;
use numpy::PyArrayMethods;

use crate::convert::{array, core_err, marine_err, zeros};

/// Maps a core error to `MarineError` prefixed by `prefix` (the Python argument).
fn named(prefix: &str, e: Error) -> PyErr {
    marine_err(format!("{prefix}: {e}"))
}

/// A one-dimensional finite array argument.
fn vec1(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    let (shape, data) = array(obj, name)?;
    if shape.len() != 1 {
        return Err(marine_err(format!(
            "{name} must be one-dimensional, got shape {}",
            crate::convert::shape_text(&shape)
        )));
    }
    if let Some(i) = data.iter().position(|v| !v.is_finite()) {
        return Err(marine_err(format!(
            "{name} must be finite, got {} at index {i}",
            data[i]
        )));
    }
    Ok(data)
}

fn process(
    mu: f64,
    sigma: f64,
    mean: f64,
    lower: f64,
    upper: f64,
    limiter: &str,
    method: &str,
) -> PyResult<GaussMarkov<f64>> {
    let limiter = match limiter {
        "reverse" => Limiter::Reverse,
        "clamp" => Limiter::Clamp,
        _ => {
            return Err(marine_err(format!(
                "limiter must be \"reverse\" or \"clamp\", got {limiter:?}"
            )));
        }
    };
    let method = match method {
        "exact" => Discretisation::Exact,
        "euler" => Discretisation::Euler,
        _ => {
            return Err(marine_err(format!(
                "method must be \"exact\" or \"euler\", got {method:?}"
            )));
        }
    };
    let p = GaussMarkov::new(mu, sigma, mean, lower, upper).map_err(|e| match e {
        Error::OutOfRange { name: "max", .. }
        | Error::NonFinite {
            name: "min" | "max",
        } => named("limits", e),
        e => core_err(e),
    })?;
    Ok(p.with_limiter(limiter).with_discretisation(method))
}

/// Two `(N, 3)` arrays (a velocity and its shear or rate).
type Pair2<'py> = (
    Bound<'py, numpy::PyArray2<f64>>,
    Bound<'py, numpy::PyArray2<f64>>,
);
/// Two 1-D arrays.
type Pair1<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// The parameters of one Gauss–Markov process as Python passes them.
type Params = (f64, f64, f64, f64, f64, String, String);

fn from_params(p: &Params) -> PyResult<GaussMarkov<f64>> {
    process(p.0, p.1, p.2, p.3, p.4, &p.5, &p.6)
}

/// Checks the parameters of a Gauss–Markov process `ẋ = −μ(x − x̄) + w` and returns its
/// stationary variance `σ²/(2μ)` and correlation time `1/μ` (`inf` for `μ = 0`).
#[pyfunction]
#[pyo3(signature = (mu, sigma, mean, lower, upper, limiter = "reverse", method = "exact"))]
#[allow(clippy::too_many_arguments)]
pub fn gauss_markov_check(
    mu: RealArg,
    sigma: RealArg,
    mean: RealArg,
    lower: RealArg,
    upper: RealArg,
    limiter: &str,
    method: &str,
) -> PyResult<(f64, f64)> {
    let p = process(
        mu.get("mu")?,
        sigma.get("sigma")?,
        mean.get("mean")?,
        lower.get_any("limits")?,
        upper.get_any("limits")?,
        limiter,
        method,
    )?;
    Ok((p.stationary_variance(), p.correlation_time()))
}

/// The step coefficients `(a, s)` of `x_{k+1} = x̄ + a (x_k − x̄) + s n_k` for a step `h` (s).
#[pyfunction]
pub fn gauss_markov_coefficients(params: Params, h: RealArg) -> PyResult<(f64, f64)> {
    let p = from_params(&params)?;
    p.coefficients(h.get_any("h")?).map_err(core_err)
}

/// The stationary autocovariance `σ²/(2μ) e^{−μ|τ|}` at every lag of the 1-D array `tau` (s).
#[pyfunction]
pub fn gauss_markov_autocovariance<'py>(
    py: Python<'py>,
    params: Params,
    tau: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let p = from_params(&params)?;
    let tau = vec1(tau, "tau")?;
    Ok(PyArray1::from_vec(
        py,
        tau.iter().map(|t| p.autocovariance(*t)).collect(),
    ))
}

fn increasing(name: &str, t: &[f64]) -> PyResult<()> {
    if t.is_empty() {
        return Err(marine_err(format!("{name} must have at least one element")));
    }
    if let Some(i) = t.windows(2).position(|w| w[1] <= w[0]) {
        return Err(marine_err(format!(
            "{name} must be strictly increasing, got {} after {} at index {}",
            t[i + 1],
            t[i],
            i + 1
        )));
    }
    Ok(())
}

/// One realisation of a Gauss–Markov process at the times `t` (1-D, strictly increasing, s),
/// starting from `x0` at `t[0]`, with `Rng::new(seed)` (a standard normal per step).
#[pyfunction]
pub fn gauss_markov_simulate<'py>(
    py: Python<'py>,
    params: Params,
    t: &Bound<'py, PyAny>,
    x0: RealArg,
    seed: u64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let p = from_params(&params)?;
    let t = vec1(t, "t")?;
    increasing("t", &t)?;
    let x0 = x0.get("x0")?;
    let (lo, hi) = p.limits();
    if x0 < lo || x0 > hi {
        return Err(marine_err(format!(
            "x0 must be within the limits [{lo}, {hi}], got {x0}"
        )));
    }
    let mut out = zeros("the result", Some(t.len()))?;
    let r: marine_core::Result<Vec<f64>> = py.detach(move || {
        let mut rng = Rng::new(seed);
        out[0] = x0;
        for k in 1..t.len() {
            out[k] = p.step(out[k - 1], t[k] - t[k - 1], rng.standard_normal())?;
        }
        Ok(out)
    });
    Ok(PyArray1::from_vec(py, r.map_err(|e| named("t", e))?))
}

/// A Gauss–Markov current (speed, direction, vertical processes) at the times `t` (1-D,
/// strictly increasing, s) from `initial = [V_c, β_c, w_c]` at `t[0]`: shape `(N, 3)`.
#[pyfunction]
pub fn gauss_markov_current_simulate<'py>(
    py: Python<'py>,
    speed: Params,
    direction: Params,
    vertical: Params,
    initial: &Bound<'py, PyAny>,
    t: &Bound<'py, PyAny>,
    seed: u64,
) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
    let (s, d, v) = (
        from_params(&speed)?,
        from_params(&direction)?,
        from_params(&vertical)?,
    );
    let c0 = vector::<3>(initial, "initial")?;
    let t = vec1(t, "t")?;
    increasing("t", &t)?;
    let initial = Current {
        speed: c0[0],
        direction: c0[1],
        vertical: c0[2],
    };
    let mut g = GaussMarkovCurrent::new(s, d, v, initial, seed).map_err(core_err)?;
    let n = t.len();
    let mut out = zeros("the result", n.checked_mul(3))?;
    let r: marine_core::Result<Vec<f64>> = py.detach(move || {
        out[..3].copy_from_slice(&[c0[0], c0[1], c0[2]]);
        for k in 1..n {
            let c = g.step(t[k] - t[k - 1])?;
            out[3 * k..3 * k + 3].copy_from_slice(&[c.speed, c.direction, c.vertical]);
        }
        Ok(out)
    });
    PyArray1::from_vec(py, r.map_err(|e| named("t", e))?).reshape([n, 3])
}

/// Evaluates `field` at the depths `z` (1-D): `(velocity, shear)` each `(N, 3)`.
fn over_depth<'py>(
    py: Python<'py>,
    field: &impl CurrentField<f64>,
    z: &[f64],
) -> PyResult<Pair2<'py>> {
    let n = z.len();
    let mut v = zeros("the result", n.checked_mul(3))?;
    let mut s = zeros("the result", n.checked_mul(3))?;
    for (k, zk) in z.iter().enumerate() {
        let c = field.at(0.0, &Vector3::new(0.0, 0.0, *zk));
        v[3 * k..3 * k + 3].copy_from_slice(c.velocity.as_slice());
        s[3 * k..3 * k + 3].copy_from_slice(c.shear.as_slice());
    }
    finite_result(v.iter().chain(&s), "the profile", "depths")?;
    Ok((
        PyArray1::from_vec(py, v).reshape([n, 3])?,
        PyArray1::from_vec(py, s).reshape([n, 3])?,
    ))
}

fn power_law(depth: RealArg, exponent: RealArg) -> PyResult<PowerLaw<f64>> {
    let (depth, exponent) = (depth.get("depth")?, exponent.get("exponent")?);
    PowerLaw::new(depth, exponent).map_err(core_err)
}

/// The power-law factor `((h − z)/h)^α` and its slope at the depths `z` (1-D, m).
#[pyfunction]
pub fn power_law_profile<'py>(
    py: Python<'py>,
    depth: RealArg,
    exponent: RealArg,
    z: &Bound<'py, PyAny>,
) -> PyResult<Pair1<'py>> {
    let law = power_law(depth, exponent)?;
    let z = vec1(z, "z")?;
    let f = z.iter().map(|z| law.factor(*z)).collect();
    let s: Vec<f64> = z.iter().map(|z| law.slope(*z)).collect();
    finite_result(s.iter(), "power_law_profile", "depths")?;
    Ok((PyArray1::from_vec(py, f), PyArray1::from_vec(py, s)))
}

/// A surface current `(speed, direction, vertical)` scaled by the power law of `depth` and
/// `exponent`: `(velocity, shear)` at the depths `z`, each `(N, 3)`.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn depth_scaled_current<'py>(
    py: Python<'py>,
    speed: RealArg,
    direction: RealArg,
    vertical: RealArg,
    depth: RealArg,
    exponent: RealArg,
    z: &Bound<'py, PyAny>,
) -> PyResult<Pair2<'py>> {
    let surface = Current {
        speed: speed.get("speed")?,
        direction: direction.get("direction")?,
        vertical: vertical.get("vertical")?,
    };
    Environment {
        current: surface,
        ..Environment::<f64>::default()
    }
    .validate()
    .py()?;
    let field = DepthScaled {
        surface,
        law: power_law(depth, exponent)?,
    };
    over_depth(py, &field, &vec1(z, "z")?)
}

/// The tabulated profile of the rows `(depth, speed, direction)`: `(velocity, shear)` at the
/// depths `z`, each `(N, 3)`.
#[pyfunction]
pub fn tabulated_profile<'py>(
    py: Python<'py>,
    depth: &Bound<'py, PyAny>,
    speed: &Bound<'py, PyAny>,
    direction: &Bound<'py, PyAny>,
    z: &Bound<'py, PyAny>,
) -> PyResult<Pair2<'py>> {
    let (d, s, b) = (
        vec1(depth, "depth")?,
        vec1(speed, "speed")?,
        vec1(direction, "direction")?,
    );
    let p = TabulatedProfile::new(&d, &s, &b).map_err(core_err)?;
    over_depth(py, &p, &vec1(z, "z")?)
}

/// The current of the samples `(time, speed, direction, vertical)`, linearly interpolated:
/// `(velocity, rate)` at the times `t`, each `(N, 3)`.
#[pyfunction]
pub fn current_series<'py>(
    py: Python<'py>,
    time: &Bound<'py, PyAny>,
    speed: &Bound<'py, PyAny>,
    direction: &Bound<'py, PyAny>,
    vertical: &Bound<'py, PyAny>,
    t: &Bound<'py, PyAny>,
) -> PyResult<Pair2<'py>> {
    let (tt, s, d, v) = (
        vec1(time, "time")?,
        vec1(speed, "speed")?,
        vec1(direction, "direction")?,
        vec1(vertical, "vertical")?,
    );
    let series = CurrentSeries::new(&tt, &s, &d, &v).map_err(core_err)?;
    let t = vec1(t, "t")?;
    let n = t.len();
    let mut vel = zeros("the result", n.checked_mul(3))?;
    let mut rate = zeros("the result", n.checked_mul(3))?;
    for (k, tk) in t.iter().enumerate() {
        let c = series.at(*tk, &Vector3::zeros());
        vel[3 * k..3 * k + 3].copy_from_slice(c.velocity.as_slice());
        rate[3 * k..3 * k + 3].copy_from_slice(c.rate.as_slice());
    }
    finite_result(vel.iter().chain(&rate), "current_series", "samples")?;
    Ok((
        PyArray1::from_vec(py, vel).reshape([n, 3])?,
        PyArray1::from_vec(py, rate).reshape([n, 3])?,
    ))
}

/// `ν̇_c = [−S(ω) Rᵀ v_cⁿ + Rᵀ v̇_cⁿ; 0₃]`.
#[pyfunction]
pub fn current_acceleration_varying<'py>(
    py: Python<'py>,
    nu: &Bound<'py, PyAny>,
    r: &Bound<'py, PyAny>,
    v_c_ned: &Bound<'py, PyAny>,
    v_c_ned_dot: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (nu, r, v) = args(nu, r, v_c_ned)?;
    let vd = vector::<3>(v_c_ned_dot, "v_c_ned_dot")?;
    to_py1_finite(
        py,
        &current::current_acceleration_varying(&nu, &r, &v, &vd),
        "current_acceleration_varying",
        "nu, R, v_c_ned and v_c_ned_dot",
    )
}

/// Registers the time-varying-current functions of this file.
pub fn register_varying(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(gauss_markov_check, m)?)?;
    m.add_function(wrap_pyfunction!(gauss_markov_coefficients, m)?)?;
    m.add_function(wrap_pyfunction!(gauss_markov_autocovariance, m)?)?;
    m.add_function(wrap_pyfunction!(gauss_markov_simulate, m)?)?;
    m.add_function(wrap_pyfunction!(gauss_markov_current_simulate, m)?)?;
    m.add_function(wrap_pyfunction!(power_law_profile, m)?)?;
    m.add_function(wrap_pyfunction!(depth_scaled_current, m)?)?;
    m.add_function(wrap_pyfunction!(tabulated_profile, m)?)?;
    m.add_function(wrap_pyfunction!(current_series, m)?)?;
    m.add_function(wrap_pyfunction!(current_acceleration_varying, m)?)?;
    Ok(())
}

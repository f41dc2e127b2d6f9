//! Bindings of `marine_core::thrusters`: configuration matrices, the actuator model `τ = B K u`
//! and weighted pseudo-inverse allocation.
//!
//! The configuration matrices of any number of thrusters are built column by column from the
//! core's `Thruster::column` and `ThrusterKind::column_3dof`. The const-generic
//! `ThrusterConfiguration<f64, N>` and `Allocation<f64, N>` are dispatched on `N = 1..=12`
//! ([`MAX_THRUSTERS`]); a larger `N` raises `MarineError`.

use marine_core::nalgebra::{DMatrix, SMatrix, SVector, Vector3};
use marine_core::thrusters::{
    self, Actuation, Allocation, Thruster, ThrusterConfiguration, ThrusterKind,
};
use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use crate::convert::{
    IntoPy, RealArg, array, dvector, finite_result, marine_err, scalar, to_py1, to_py1_finite,
    to_py2, to_py2_finite, vector,
};

/// The most thrusters the const-generic allocation is compiled for.
pub const MAX_THRUSTERS: usize = 12;

/// The most entries of `kinds` in `thrusters_configuration_matrix_3dof` (2²⁰): an endless
/// iterable raises `MarineError` instead of filling the memory.
const MAX_KINDS: usize = 1 << 20;

/// Calls `$f::<N>(args…)` for the run-time `N = $n` in `1..=12`; `$name` names the matrix in
/// the error for other `N`.
macro_rules! dispatch {
    ($name:expr, $n:expr, $f:ident ( $($arg:expr),* $(,)? )) => {
        match $n {
            1 => $f::<1>($($arg),*),
            2 => $f::<2>($($arg),*),
            3 => $f::<3>($($arg),*),
            4 => $f::<4>($($arg),*),
            5 => $f::<5>($($arg),*),
            6 => $f::<6>($($arg),*),
            7 => $f::<7>($($arg),*),
            8 => $f::<8>($($arg),*),
            9 => $f::<9>($($arg),*),
            10 => $f::<10>($($arg),*),
            11 => $f::<11>($($arg),*),
            12 => $f::<12>($($arg),*),
            n => Err(marine_err(format!(
                "{} must have between 1 and {MAX_THRUSTERS} columns (thrusters) for this function, got {n}",
                $name
            ))),
        }
    };
}

fn shape_text(shape: &[usize]) -> String {
    let dims: Vec<String> = shape.iter().map(|s| s.to_string()).collect();
    if dims.len() == 1 {
        format!("({},)", dims[0])
    } else {
        format!("({})", dims.join(", "))
    }
}

fn check_finite(name: &str, data: &[f64]) -> PyResult<()> {
    match data.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(marine_err(format!(
            "{name} must be finite, got {} at flat index {i}",
            data[i]
        ))),
        None => Ok(()),
    }
}

/// A `(rows, n)` matrix argument with `n >= 1` columns, finite; returns `n` and the row-major data.
fn wide_matrix(obj: &Bound<'_, PyAny>, name: &str, rows: usize) -> PyResult<(usize, Vec<f64>)> {
    let (shape, data) = array(obj, name)?;
    if shape.len() != 2 || shape[0] != rows || shape[1] == 0 {
        return Err(marine_err(format!(
            "{name} must have shape ({rows}, n) with n >= 1 thrusters, got {}",
            shape_text(&shape)
        )));
    }
    check_finite(name, &data)?;
    Ok((shape[1], data))
}

/// An `(n, 3)` array of 3-vectors (one row per thruster), finite.
fn rows3(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<Vector3<f64>>> {
    let (shape, data) = array(obj, name)?;
    if shape.len() != 2 || shape[1] != 3 {
        return Err(marine_err(format!(
            "{name} must have shape (n, 3), one row per thruster, got {}",
            shape_text(&shape)
        )));
    }
    check_finite(name, &data)?;
    Ok(data.chunks(3).map(Vector3::from_column_slice).collect())
}

fn to_py2_dyn<'py>(py: Python<'py>, m: &DMatrix<f64>) -> Bound<'py, PyArray2<f64>> {
    PyArray2::from_owned_array(
        py,
        Array2::from_shape_fn((m.nrows(), m.ncols()), |(i, j)| m[(i, j)]),
    )
}

/// An optional length-N vector argument (default: all ones).
fn ones_or<const N: usize>(
    obj: Option<&Bound<'_, PyAny>>,
    name: &str,
) -> PyResult<SVector<f64, N>> {
    match obj {
        Some(o) => vector::<N>(o, name),
        None => Ok(SVector::repeat(1.0)),
    }
}

fn configuration<const N: usize>(
    data: &[f64],
    k: Option<&Bound<'_, PyAny>>,
) -> PyResult<ThrusterConfiguration<f64, N>> {
    let b = SMatrix::<f64, 6, N>::from_row_slice(data);
    ThrusterConfiguration::from_matrix(b, ones_or::<N>(k, "k")?).py()
}

/// The column `b = [e; r × e]` of one thruster (`direction` normalised).
#[pyfunction]
pub fn thruster_column<'py>(
    py: Python<'py>,
    position: &Bound<'py, PyAny>,
    direction: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let t = Thruster::new(
        vector(position, "position")?,
        vector(direction, "direction")?,
    )
    .py()?;
    to_py1_finite(py, &t.column(), "thruster_column", "position and direction")
}

/// The unit direction `e = [cos β cos α, cos β sin α, −sin β]` of `Thruster::from_angles`.
#[pyfunction]
pub fn thruster_direction_from_angles<'py>(
    py: Python<'py>,
    azimuth: RealArg,
    elevation: RealArg,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let azimuth = azimuth.get("azimuth")?;
    let elevation = elevation.get("elevation")?;
    let t = Thruster::from_angles(Vector3::zeros(), azimuth, elevation).py()?;
    Ok(to_py1(py, t.direction()))
}

/// The 6×N configuration matrix of thrusters at `positions` (N, 3) along `directions` (N, 3).
#[pyfunction]
pub fn thrusters_configuration_matrix<'py>(
    py: Python<'py>,
    positions: &Bound<'py, PyAny>,
    directions: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let r = rows3(positions, "positions")?;
    let e = rows3(directions, "directions")?;
    if r.len() != e.len() {
        return Err(marine_err(format!(
            "positions and directions must have the same number of rows, got {} and {}",
            r.len(),
            e.len()
        )));
    }
    let mut b = DMatrix::<f64>::zeros(6, r.len());
    for (i, (ri, ei)) in r.iter().zip(&e).enumerate() {
        let t =
            Thruster::new(*ri, *ei).map_err(|err| marine_err(format!("thruster {i}: {err}")))?;
        b.set_column(i, &t.column());
    }
    finite_result(
        b.iter(),
        "thrusters_configuration_matrix",
        "positions and directions",
    )?;
    Ok(to_py2_dyn(py, &b))
}

fn kind(item: &Bound<'_, PyAny>, i: usize) -> PyResult<ThrusterKind<f64>> {
    if let Ok(s) = item.cast::<PyString>() {
        return match s.to_cow()?.as_ref() {
            "main" => Ok(ThrusterKind::Main),
            "tunnel" => Ok(ThrusterKind::Tunnel),
            other => Err(marine_err(format!(
                "kinds[{i}] must be 'main', 'tunnel' or an azimuth angle (rad), got '{other}'"
            ))),
        };
    }
    let wrong = || {
        marine_err(format!(
            "kinds[{i}] must be 'main', 'tunnel' or an azimuth angle (rad), got {}",
            item.repr().map(|r| r.to_string()).unwrap_or_default()
        ))
    };
    // A real number (not a bool); an exception other than a wrong type or range (a
    // KeyboardInterrupt raised by `__float__`) propagates unchanged.
    let a = item.extract::<RealArg>()?.get_any("kind").map_err(|e| {
        let py = item.py();
        if e.is_instance_of::<pyo3::exceptions::PyTypeError>(py)
            || e.is_instance_of::<pyo3::exceptions::PyValueError>(py)
        {
            wrong()
        } else {
            e
        }
    })?;
    Ok(ThrusterKind::Azimuth(scalar(a, &format!("kinds[{i}]"))?))
}

/// The 3×N surge–sway–yaw configuration matrix (MSS `thrConfig`): `kinds` is a sequence of
/// `'main'`, `'tunnel'` or azimuth angles (rad), `l_x`, `l_y` the positions (m).
#[pyfunction]
pub fn thrusters_configuration_matrix_3dof<'py>(
    py: Python<'py>,
    kinds: &Bound<'py, PyAny>,
    l_x: &Bound<'py, PyAny>,
    l_y: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    if kinds.is_instance_of::<PyString>() {
        return Err(marine_err(
            "kinds must be a sequence of 'main', 'tunnel' or azimuth angles, got a string",
        ));
    }
    let mut list: Vec<ThrusterKind<f64>> = Vec::new();
    let items = kinds.try_iter().map_err(|e| {
        if e.is_instance_of::<pyo3::exceptions::PyTypeError>(py) {
            marine_err("kinds must be a sequence of 'main', 'tunnel' or azimuth angles")
        } else {
            e
        }
    })?;
    for (i, item) in items.enumerate() {
        // A bounded loop over a user iterable: an endless generator stops at the limit, and
        // Ctrl-C interrupts a long one.
        if i >= MAX_KINDS {
            return Err(marine_err(format!(
                "kinds must have at most {MAX_KINDS} entries (thrusters)"
            )));
        }
        if i % 4096 == 4095 {
            py.check_signals()?;
        }
        list.push(kind(&item?, i)?);
    }
    let kinds = list;
    let (lx, ly) = (dvector(l_x, "l_x")?, dvector(l_y, "l_y")?);
    let n = kinds.len();
    for (name, v) in [("l_x", &lx), ("l_y", &ly)] {
        if v.len() != n {
            return Err(marine_err(format!(
                "{name} must have shape ({n},), one entry per thruster, got ({},)",
                v.len()
            )));
        }
    }
    let mut b = DMatrix::<f64>::zeros(3, n);
    for (i, k) in kinds.iter().enumerate() {
        b.set_column(i, &k.column_3dof(lx[i], ly[i]));
    }
    finite_result(
        b.iter(),
        "thrusters_configuration_matrix_3dof",
        "kinds, l_x and l_y",
    )?;
    Ok(to_py2_dyn(py, &b))
}

fn reduce_n<'py, const N: usize>(
    py: Python<'py>,
    data: &[f64],
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let b = SMatrix::<f64, 6, N>::from_row_slice(data);
    Ok(to_py2(py, &thrusters::reduce_to_3dof(&b)))
}

/// Rows `[X, Y, N]` of a 6×N configuration matrix.
#[pyfunction]
pub fn thrusters_reduce_to_3dof<'py>(
    py: Python<'py>,
    b: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (n, data) = wide_matrix(b, "B", 6)?;
    dispatch!("B", n, reduce_n(py, &data))
}

fn from_3dof_n<'py, const N: usize>(
    py: Python<'py>,
    data: &[f64],
    k: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let b3 = SMatrix::<f64, 3, N>::from_row_slice(data);
    let c = ThrusterConfiguration::from_3dof(&b3, ones_or::<N>(k, "k")?).py()?;
    Ok(to_py2(py, c.matrix()))
}

/// The 6×N `B` of a horizontal-plane craft from its 3×N matrix (rows Z, K, M zero), validated.
#[pyfunction]
#[pyo3(signature = (b3, k = None))]
pub fn thrusters_from_3dof<'py>(
    py: Python<'py>,
    b3: &Bound<'py, PyAny>,
    k: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (n, data) = wide_matrix(b3, "B3", 3)?;
    dispatch!("B3", n, from_3dof_n(py, &data, k))
}

fn bk_n<'py, const N: usize>(
    py: Python<'py>,
    data: &[f64],
    k: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    to_py2_finite(
        py,
        &configuration::<N>(data, k)?.matrix_bk(),
        "thrusters_matrix_bk",
        "B and k",
    )
}

/// Validates `(B, k)` and returns `B K` (N or N·m per unit command).
#[pyfunction]
#[pyo3(signature = (b, k = None))]
pub fn thrusters_matrix_bk<'py>(
    py: Python<'py>,
    b: &Bound<'py, PyAny>,
    k: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (n, data) = wide_matrix(b, "B", 6)?;
    dispatch!("B", n, bk_n(py, &data, k))
}

fn tau_n<'py, const N: usize>(
    py: Python<'py>,
    data: &[f64],
    k: Option<&Bound<'py, PyAny>>,
    u: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let c = configuration::<N>(data, k)?;
    to_py1_finite(
        py,
        &c.tau(&vector::<N>(u, "u")?),
        "thrusters_tau",
        "B, u and k",
    )
}

/// `τ = B K u` (N, N·m).
#[pyfunction]
#[pyo3(signature = (b, u, k = None))]
pub fn thrusters_tau<'py>(
    py: Python<'py>,
    b: &Bound<'py, PyAny>,
    u: &Bound<'py, PyAny>,
    k: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (n, data) = wide_matrix(b, "B", 6)?;
    dispatch!("B", n, tau_n(py, &data, k, u))
}

fn allocation<const N: usize>(
    data: &[f64],
    k: Option<&Bound<'_, PyAny>>,
    w: Option<&Bound<'_, PyAny>>,
    rcond: Option<f64>,
) -> PyResult<Allocation<f64, N>> {
    let c = configuration::<N>(data, k)?;
    let w = ones_or::<N>(w, "w")?;
    match rcond {
        Some(r) => Allocation::with_rcond(&c, &w, r),
        None => Allocation::new(&c, &w),
    }
    .py()
}

fn directions<'py>(
    py: Python<'py>,
    dirs: impl Iterator<Item = marine_core::nalgebra::Vector6<f64>>,
) -> Bound<'py, PyArray2<f64>> {
    let rows: Vec<_> = dirs.collect();
    PyArray2::from_owned_array(
        py,
        Array2::from_shape_fn((rows.len(), 6), |(i, j)| rows[i][j]),
    )
}

fn actuation_name(a: Actuation) -> &'static str {
    match a {
        Actuation::Independent => "independent",
        Actuation::Coupled => "coupled",
        Actuation::Unactuated => "unactuated",
    }
}

fn analysis_n<'py, const N: usize>(
    py: Python<'py>,
    data: &[f64],
    k: Option<&Bound<'py, PyAny>>,
    w: Option<&Bound<'py, PyAny>>,
    rcond: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let a = allocation::<N>(data, k, w, rcond)?;
    let d = PyDict::new(py);
    finite_result(
        a.pseudo_inverse().iter().chain(a.singular_values().iter()),
        "thrusters_allocation",
        "B, k and w",
    )?;
    let report = a.report();
    d.set_item("pseudo_inverse", to_py2(py, a.pseudo_inverse()))?;
    d.set_item("singular_values", to_py1(py, a.singular_values()))?;
    d.set_item("rank", a.rank())?;
    d.set_item("rcond", a.rcond())?;
    let act: Vec<&str> = report.dofs.iter().map(|x| actuation_name(*x)).collect();
    d.set_item("actuation", act)?;
    d.set_item(
        "actuated_directions",
        directions(py, a.actuated_directions()),
    )?;
    d.set_item(
        "unactuated_directions",
        directions(py, a.unactuated_directions()),
    )?;
    d.set_item("report", report.to_string())?;
    Ok(d)
}

/// The allocation analysis of `(B, k, w)`: a dict with `pseudo_inverse` (N, 6),
/// `singular_values` (6,), `rank`, `rcond`, `actuation` (six of `'independent'`, `'coupled'`,
/// `'unactuated'`), `actuated_directions` (rank, 6), `unactuated_directions` (6 − rank, 6) and
/// `report` (text).
#[pyfunction]
#[pyo3(signature = (b, k = None, w = None, rcond = None))]
pub fn thrusters_allocation<'py>(
    py: Python<'py>,
    b: &Bound<'py, PyAny>,
    k: Option<&Bound<'py, PyAny>>,
    w: Option<&Bound<'py, PyAny>>,
    rcond: Option<RealArg>,
) -> PyResult<Bound<'py, PyDict>> {
    let rcond = RealArg::opt(rcond, "rcond")?;
    let (n, data) = wide_matrix(b, "B", 6)?;
    dispatch!("B", n, analysis_n(py, &data, k, w, rcond))
}

type Allocated<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

#[allow(clippy::too_many_arguments)]
fn allocate_n<'py, const N: usize>(
    py: Python<'py>,
    data: &[f64],
    tau: &Bound<'py, PyAny>,
    k: Option<&Bound<'py, PyAny>>,
    w: Option<&Bound<'py, PyAny>>,
    rcond: Option<f64>,
    exact: bool,
) -> PyResult<Allocated<'py>> {
    let a = allocation::<N>(data, k, w, rcond)?;
    let tau = vector::<6>(tau, "tau")?;
    let (u, r) = a.allocate_with_residual(&tau);
    if exact {
        a.allocate_exact(&tau).py()?;
    }
    finite_result(
        u.iter().chain(r.iter()),
        "thrusters_allocate",
        "B, tau, k and w",
    )?;
    Ok((to_py1(py, &u), to_py1(py, &r)))
}

/// The commands `u` for `τ` and the residual `τ − B K u`; with `exact`, raises `MarineError` if
/// `τ` has a component the configuration cannot produce.
#[pyfunction]
#[pyo3(signature = (b, tau, k = None, w = None, rcond = None, exact = false))]
#[allow(clippy::too_many_arguments)]
pub fn thrusters_allocate<'py>(
    py: Python<'py>,
    b: &Bound<'py, PyAny>,
    tau: &Bound<'py, PyAny>,
    k: Option<&Bound<'py, PyAny>>,
    w: Option<&Bound<'py, PyAny>>,
    rcond: Option<RealArg>,
    exact: bool,
) -> PyResult<Allocated<'py>> {
    let rcond = RealArg::opt(rcond, "rcond")?;
    let (n, data) = wide_matrix(b, "B", 6)?;
    dispatch!("B", n, allocate_n(py, &data, tau, k, w, rcond, exact))
}

type Geometry<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>);

fn geometry<'py>(py: Python<'py>, ts: &[Thruster<f64>]) -> Geometry<'py> {
    let pos = Array2::from_shape_fn((ts.len(), 3), |(i, j)| ts[i].position()[j]);
    let dir = Array2::from_shape_fn((ts.len(), 3), |(i, j)| ts[i].direction()[j]);
    (
        PyArray2::from_owned_array(py, pos),
        PyArray2::from_owned_array(py, dir),
    )
}

/// ODIN's eight thrusters (Antonelli eq. 2.49, illustrative geometry): `(positions, directions)`.
#[pyfunction]
pub fn thrusters_odin(py: Python<'_>) -> Geometry<'_> {
    geometry(py, &thrusters::odin::<f64>())
}

/// The Phantom S3's four thrusters (Antonelli eq. 2.50, illustrative geometry).
#[pyfunction]
pub fn thrusters_phantom_s3(py: Python<'_>) -> Geometry<'_> {
    geometry(py, &thrusters::phantom_s3::<f64>())
}

/// Registers the functions of this file.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("MAX_THRUSTERS", MAX_THRUSTERS)?;
    m.add_function(wrap_pyfunction!(thruster_column, m)?)?;
    m.add_function(wrap_pyfunction!(thruster_direction_from_angles, m)?)?;
    m.add_function(wrap_pyfunction!(thrusters_configuration_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(thrusters_configuration_matrix_3dof, m)?)?;
    m.add_function(wrap_pyfunction!(thrusters_reduce_to_3dof, m)?)?;
    m.add_function(wrap_pyfunction!(thrusters_from_3dof, m)?)?;
    m.add_function(wrap_pyfunction!(thrusters_matrix_bk, m)?)?;
    m.add_function(wrap_pyfunction!(thrusters_tau, m)?)?;
    m.add_function(wrap_pyfunction!(thrusters_allocation, m)?)?;
    m.add_function(wrap_pyfunction!(thrusters_allocate, m)?)?;
    m.add_function(wrap_pyfunction!(thrusters_odin, m)?)?;
    m.add_function(wrap_pyfunction!(thrusters_phantom_s3, m)?)?;
    Ok(())
}

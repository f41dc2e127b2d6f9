//! Conversions between Python objects and nalgebra types, and the error mapping.
//!
//! Every argument is checked here: any real array-like (lists, integer or float32 arrays) is
//! accepted and converted to `f64`; a wrong shape or a non-finite value raises `MarineError`
//! naming the argument and what was expected.

use marine_core::nalgebra::{DVector, SMatrix, SVector};
use numpy::ndarray::Array2;
use numpy::{
    PyArray1, PyArray2, PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyUntypedArray,
    PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::type_object::PyTypeInfo;
use pyo3::types::{PyBool, PyFloat, PyInt};

pyo3::create_exception!(
    marine_dynamics,
    MarineError,
    pyo3::exceptions::PyValueError,
    "Invalid model or input: a wrong shape, a non-finite number, a value out of range."
);

/// Raises `MarineError` with a message.
pub fn marine_err(msg: impl Into<String>) -> PyErr {
    MarineError::new_err(msg.into())
}

/// Maps a core error to `MarineError`, keeping its message.
pub fn core_err(e: marine_core::Error) -> PyErr {
    MarineError::new_err(e.to_string())
}

/// Extension to turn core results into Python results.
pub trait IntoPy<T> {
    /// `Err(core) → MarineError`.
    fn py(self) -> PyResult<T>;
}

impl<T> IntoPy<T> for marine_core::Result<T> {
    fn py(self) -> PyResult<T> {
        self.map_err(core_err)
    }
}

pub(crate) fn shape_text(shape: &[usize]) -> String {
    match shape.len() {
        0 => "()".to_string(),
        1 => format!("({},)", shape[0]),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(|s| s.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The largest number of elements of any array argument or result: `2²⁸` (2 GiB of `f64`).
///
/// An argument with more elements (a broadcast view of `10¹⁰` rows, say) or a call whose result
/// would have more (`n_steps = 2**31`, a batch of `1000 × 10⁶` steps) raises `MemoryError`
/// naming the argument before anything is allocated, instead of aborting the interpreter.
pub const MAX_ELEMENTS: usize = 1 << 28;

/// `MemoryError` for a result or argument of `n` elements (`None`: the count overflowed).
pub fn too_large(name: &str, n: Option<usize>) -> PyErr {
    let n = n.map_or_else(|| "more than 2^64".to_string(), |n| n.to_string());
    pyo3::exceptions::PyMemoryError::new_err(format!(
        "{name} would have {n} elements, more than the limit of {MAX_ELEMENTS} (2^28)"
    ))
}

/// Checks that `n` elements (from checked arithmetic; `None` for an overflow) are within
/// [`MAX_ELEMENTS`].
pub fn check_size(name: &str, n: Option<usize>) -> PyResult<usize> {
    match n {
        Some(n) if n <= MAX_ELEMENTS => Ok(n),
        _ => Err(too_large(name, n)),
    }
}

/// A zeroed `Vec<f64>` of `n` elements, allocated fallibly: `MemoryError` (naming `name`) when
/// `n` exceeds [`MAX_ELEMENTS`] or the allocation fails.
pub fn zeros(name: &str, n: Option<usize>) -> PyResult<Vec<f64>> {
    let n = check_size(name, n)?;
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| {
        pyo3::exceptions::PyMemoryError::new_err(format!("{name}: cannot allocate {n} elements"))
    })?;
    v.resize(n, 0.0);
    Ok(v)
}

static ASARRAY: pyo3::sync::PyOnceLock<Py<PyAny>> = pyo3::sync::PyOnceLock::new();
static MASKED: pyo3::sync::PyOnceLock<Py<pyo3::types::PyType>> = pyo3::sync::PyOnceLock::new();

fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".into())
}

fn not_real(name: &str, what: &str) -> PyErr {
    marine_err(format!(
        "{name} must be a real array-like of numbers, got {what}"
    ))
}

/// Reads any real array-like as an `f64` array with its shape, in C order.
///
/// Accepted: numpy arrays (any strides, read-only too) of float (at most 64 bits), integer or
/// unsigned dtype, and anything `numpy.asarray` turns into one (numbers, nested lists). Rejected
/// with `MarineError` naming the argument: complex, boolean, string, datetime, object and
/// long-double data, masked arrays (their mask would be ignored), ragged sequences. An exception
/// other than `TypeError`/`ValueError` raised while converting (`KeyboardInterrupt`, `MemoryError`
/// from an `__array__` method) propagates unchanged. More than [`MAX_ELEMENTS`] elements raise
/// `MemoryError` before any copy.
pub fn array(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<(Vec<usize>, Vec<f64>)> {
    let py = obj.py();
    let arr: Bound<'_, PyUntypedArray> = match obj.cast::<PyUntypedArray>() {
        Ok(a) => {
            if !a.get_type().is(numpy::PyArrayDyn::<f64>::type_object(py)) {
                let masked = MASKED.import(py, "numpy.ma", "MaskedArray")?;
                if a.is_instance(masked.as_any())? {
                    return Err(not_real(name, "a masked array (fill it first)"));
                }
            }
            a.clone()
        }
        Err(_) => {
            let asarray = ASARRAY.import(py, "numpy", "asarray")?;
            match asarray.call1((obj,)) {
                Ok(a) => a
                    .cast_into::<PyUntypedArray>()
                    .map_err(|_| not_real(name, &type_name(obj)))?,
                Err(e)
                    if e.is_instance_of::<pyo3::exceptions::PyTypeError>(py)
                        || e.is_instance_of::<pyo3::exceptions::PyValueError>(py) =>
                {
                    return Err(not_real(name, &type_name(obj)));
                }
                Err(e) => return Err(e),
            }
        }
    };
    let dtype = arr.dtype();
    let ok = match dtype.kind() {
        b'f' => dtype.itemsize() <= 8,
        b'i' | b'u' => true,
        _ => false,
    };
    if !ok {
        let dt = dtype
            .str()
            .map(|s| s.to_string())
            .unwrap_or_else(|_| "?".into());
        return Err(not_real(name, &format!("an array of dtype {dt}")));
    }
    let shape = arr.shape().to_vec();
    let n = shape.iter().try_fold(1usize, |acc, &s| acc.checked_mul(s));
    let n = check_size(name, n)?;
    let f: Bound<'_, PyArrayDyn<f64>> = match arr.cast::<PyArrayDyn<f64>>() {
        Ok(a) => a.clone(),
        Err(_) => arr
            .call_method1("astype", (numpy::dtype::<f64>(py),))?
            .cast_into::<PyArrayDyn<f64>>()
            .map_err(PyErr::from)?,
    };
    let ro = f
        .try_readonly()
        .map_err(|e| marine_err(format!("{name}: {e}")))?;
    let view = ro.as_array();
    let mut data = Vec::new();
    data.try_reserve_exact(n).map_err(|_| {
        pyo3::exceptions::PyMemoryError::new_err(format!("{name}: cannot copy {n} elements"))
    })?;
    // A C-contiguous array is one copy; other layouts go element by element in logical order.
    match view.as_slice() {
        Some(s) => data.extend_from_slice(s),
        None => data.extend(view.iter().copied()),
    }
    Ok((shape, data))
}

/// A real scalar argument: a Python `int` or `float`, a numpy integer or a float of at most
/// 64 bits (or a 0-d array of one). `bool`, `complex`, strings, `numpy.longdouble` and other
/// objects raise `TypeError` (bools are not numbers here: `Simulator(model, True)` is an error).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Real(pub f64);

impl<'a, 'py> FromPyObject<'a, 'py> for Real {
    type Error = PyErr;

    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        if let Ok(f) = obj.cast::<PyFloat>() {
            return Ok(Real(f.value()));
        }
        let wrong = || {
            pyo3::exceptions::PyTypeError::new_err(format!(
                "must be a real number (int or float), got {}",
                type_name(&obj.to_owned())
            ))
        };
        if obj.is_instance_of::<PyBool>() {
            return Err(wrong());
        }
        if obj.is_instance_of::<PyInt>() {
            return obj.extract::<f64>().map(Real).map_err(|_| {
                marine_err(format!(
                    "a real number must be within the float64 range, got the integer {}",
                    obj.str().map(|s| s.to_string()).unwrap_or_default()
                ))
            });
        }
        // numpy scalars (and 0-d arrays): by the kind of their dtype.
        let py = obj.py();
        let asarray = ASARRAY.import(py, "numpy", "asarray")?;
        let a = match asarray.call1((obj,)) {
            Ok(a) => a,
            Err(e)
                if e.is_instance_of::<pyo3::exceptions::PyTypeError>(py)
                    || e.is_instance_of::<pyo3::exceptions::PyValueError>(py) =>
            {
                return Err(wrong());
            }
            Err(e) => return Err(e),
        };
        let a = a.cast_into::<PyUntypedArray>().map_err(|_| wrong())?;
        let dtype = a.dtype();
        let ok = a.ndim() == 0
            && match dtype.kind() {
                b'f' => dtype.itemsize() <= 8,
                b'i' | b'u' => true,
                _ => false,
            };
        if !ok {
            return Err(wrong());
        }
        a.call_method0("__float__")?.extract::<f64>().map(Real)
    }
}

/// A count argument (`n_steps`, `steps`, an index): a Python or numpy integer in `[0, max]`.
/// `bool`s and floats raise `TypeError`; a negative or larger value (any size of integer)
/// raises `MarineError` naming `name`.
pub fn count(obj: &Bound<'_, PyAny>, name: &str, max: usize) -> PyResult<usize> {
    let py = obj.py();
    if obj.is_instance_of::<PyBool>()
        || obj
            .get_type()
            .name()
            .is_ok_and(|n| n == "bool" || n == "bool_")
    {
        return Err(pyo3::exceptions::PyTypeError::new_err(format!(
            "{name} must be an integer, got bool"
        )));
    }
    let index = py
        .import("operator")?
        .getattr("index")?
        .call1((obj,))
        .map_err(|e| {
            if e.is_instance_of::<pyo3::exceptions::PyTypeError>(py) {
                pyo3::exceptions::PyTypeError::new_err(format!(
                    "{name} must be an integer, got {}",
                    type_name(obj)
                ))
            } else {
                e
            }
        })?;
    let range = || {
        marine_err(format!(
            "{name} must be an integer in [0, {max}], got {index}"
        ))
    };
    let v: i128 = index.extract().map_err(|_| range())?;
    if v < 0 || v > max as i128 {
        return Err(range());
    }
    Ok(v as usize)
}

fn check_finite(name: &str, data: &[f64]) -> PyResult<()> {
    if let Some(i) = data.iter().position(|v| !v.is_finite()) {
        Err(marine_err(format!(
            "{name} must be finite, got {} at index {i}",
            data[i]
        )))
    } else {
        Ok(())
    }
}

/// A fixed-length vector argument of shape `(N,)`, finite.
pub fn vector<const N: usize>(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<SVector<f64, N>> {
    let (shape, data) = array(obj, name)?;
    if shape != [N] {
        return Err(marine_err(format!(
            "{name} must have shape ({N},), got {}",
            shape_text(&shape)
        )));
    }
    check_finite(name, &data)?;
    Ok(SVector::from_column_slice(&data))
}

/// A vector argument of any length, shape `(n,)`, finite.
pub fn dvector(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<DVector<f64>> {
    let (shape, data) = array(obj, name)?;
    if shape.len() != 1 {
        return Err(marine_err(format!(
            "{name} must be one-dimensional, got shape {}",
            shape_text(&shape)
        )));
    }
    check_finite(name, &data)?;
    Ok(DVector::from_vec(data))
}

/// A fixed-size matrix argument of shape `(R, C)`, finite.
pub fn matrix<const R: usize, const C: usize>(
    obj: &Bound<'_, PyAny>,
    name: &str,
) -> PyResult<SMatrix<f64, R, C>> {
    let (shape, data) = array(obj, name)?;
    if shape != [R, C] {
        return Err(marine_err(format!(
            "{name} must have shape ({R}, {C}), got {}",
            shape_text(&shape)
        )));
    }
    check_finite(name, &data)?;
    Ok(SMatrix::from_row_slice(&data))
}

/// A finite scalar argument.
pub fn scalar(v: f64, name: &str) -> PyResult<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(marine_err(format!("{name} must be finite, got {v}")))
    }
}

/// A 1-D numpy array from a vector.
pub fn to_py1<'py, const N: usize>(
    py: Python<'py>,
    v: &SVector<f64, N>,
) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v.as_slice())
}

/// A 1-D numpy array from a dynamic vector.
pub fn to_py1_dyn<'py>(py: Python<'py>, v: &DVector<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v.as_slice())
}

/// A 2-D numpy array (C order) from a matrix.
pub fn to_py2<'py, const R: usize, const C: usize>(
    py: Python<'py>,
    m: &SMatrix<f64, R, C>,
) -> Bound<'py, PyArray2<f64>> {
    PyArray2::from_owned_array(py, Array2::from_shape_fn((R, C), |(i, j)| m[(i, j)]))
}

/// A count argument as a pyo3 parameter type (see [`count`]): any non-negative Python or numpy
/// integer; [`Count::at_most`] then checks the bound of the argument, naming it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Count(pub usize);

impl<'a, 'py> FromPyObject<'a, 'py> for Count {
    type Error = PyErr;

    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        count(&obj.to_owned(), "the argument", usize::MAX).map(Count)
    }
}

impl Count {
    /// The count, or `MarineError` naming `name` when it exceeds `max`.
    pub fn at_most(self, name: &str, max: usize) -> PyResult<usize> {
        if self.0 > max {
            Err(marine_err(format!(
                "{name} must be an integer in [0, {max}], got {}",
                self.0
            )))
        } else {
            Ok(self.0)
        }
    }
}

/// The boundary check of a free function's result: every number finite, else `MarineError`
/// saying that the finite inputs `inputs` (their names) give a non-finite result.
pub fn finite_result<'a>(
    values: impl IntoIterator<Item = &'a f64>,
    function: &str,
    inputs: &str,
) -> PyResult<()> {
    if values.into_iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(marine_err(format!(
            "{function}: the result is not finite for these {inputs} (a value is zero, \
             denormal or too large)"
        )))
    }
}

/// A real scalar parameter whose errors name the argument in the message itself.
///
/// It extracts like [`Real`] but never fails during argument parsing: the outcome is kept and
/// [`RealArg::get`] (finite values) or [`RealArg::get_any`] (infinities and NaN allowed) reports
/// a wrong type as `TypeError("mass must be a real number (int or float), got bool")`, an integer
/// beyond the `f64` range as `MarineError` naming the argument (never `OverflowError`), and any
/// other exception raised while converting (`KeyboardInterrupt` in `__float__`) unchanged.
#[derive(Debug)]
pub struct RealArg(RealOutcome);

#[derive(Debug)]
enum RealOutcome {
    Value(f64),
    /// A wrong type: the message after the argument name.
    Type(String),
    /// A `MarineError` (an integer out of range): the message after the argument name.
    Range(String),
    /// Any other exception, re-raised unchanged.
    Other(PyErr),
}

impl<'a, 'py> FromPyObject<'a, 'py> for RealArg {
    type Error = PyErr;

    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        let py = obj.py();
        if obj.is_instance_of::<PyInt>() && !obj.is_instance_of::<PyBool>() {
            // `Real` maps every failure of an `int` to a range error; here only an overflow is
            // one (an `int` subclass whose `__float__` raises keeps its exception).
            return Ok(RealArg(match obj.extract::<f64>() {
                Ok(v) => RealOutcome::Value(v),
                Err(e) if e.is_instance_of::<pyo3::exceptions::PyOverflowError>(py) => {
                    RealOutcome::Range(format!(
                        "must be within the float64 range, got the integer {}",
                        obj.str().map(|s| s.to_string()).unwrap_or_default()
                    ))
                }
                Err(e) => RealOutcome::Other(e),
            }));
        }
        Ok(RealArg(match obj.extract::<Real>() {
            Ok(Real(v)) => RealOutcome::Value(v),
            Err(e) => {
                let msg = e.value(py).str().map(|s| s.to_string()).unwrap_or_default();
                if e.get_type(py)
                    .is(pyo3::exceptions::PyTypeError::type_object(py))
                {
                    RealOutcome::Type(msg)
                } else if e.get_type(py).is(MarineError::type_object(py)) {
                    RealOutcome::Range(
                        msg.strip_prefix("a real number ")
                            .map_or(msg.clone(), str::to_string),
                    )
                } else {
                    RealOutcome::Other(e)
                }
            }
        }))
    }
}

impl RealArg {
    /// A default value (for a `#[pyo3(signature = (x = RealArg::val(0.0)))]`).
    pub const fn val(v: f64) -> Self {
        RealArg(RealOutcome::Value(v))
    }

    /// The value, which may be infinite or NaN; a wrong type or range names `name`.
    pub fn get_any(self, name: &str) -> PyResult<f64> {
        match self.0 {
            RealOutcome::Value(v) => Ok(v),
            RealOutcome::Type(m) => Err(pyo3::exceptions::PyTypeError::new_err(format!(
                "{name} {m}"
            ))),
            RealOutcome::Range(m) => Err(marine_err(format!("{name} {m}"))),
            RealOutcome::Other(e) => Err(e),
        }
    }

    /// The value, finite; otherwise `MarineError` (or `TypeError`) naming `name`.
    pub fn get(self, name: &str) -> PyResult<f64> {
        scalar(self.get_any(name)?, name)
    }

    /// [`RealArg::get`] of an optional argument (`None` stays `None`).
    pub fn opt(arg: Option<Self>, name: &str) -> PyResult<Option<f64>> {
        arg.map(|a| a.get(name)).transpose()
    }
}

/// A count parameter whose errors name the argument in the message itself (see [`count`]):
/// the object is kept and checked by [`CountArg::get`].
#[derive(Debug)]
pub enum CountArg<'py> {
    /// A default value (from the signature).
    Value(usize),
    /// The object passed.
    Object(Bound<'py, PyAny>),
}

impl<'a, 'py> FromPyObject<'a, 'py> for CountArg<'py> {
    type Error = PyErr;

    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        Ok(CountArg::Object(obj.to_owned()))
    }
}

impl CountArg<'_> {
    /// The count in `[0, max]`, else `MarineError` (a bool or non-integer: `TypeError`) naming
    /// `name`.
    pub fn get(&self, name: &str, max: usize) -> PyResult<usize> {
        match self {
            CountArg::Value(n) => Count(*n).at_most(name, max),
            CountArg::Object(obj) => count(obj, name, max),
        }
    }
}

/// [`to_py1`] after the boundary check [`finite_result`] of `function` with `inputs`.
pub fn to_py1_finite<'py, const N: usize>(
    py: Python<'py>,
    v: &SVector<f64, N>,
    function: &str,
    inputs: &str,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    finite_result(v.iter(), function, inputs)?;
    Ok(to_py1(py, v))
}

/// [`to_py2`] after the boundary check [`finite_result`] of `function` with `inputs`.
pub fn to_py2_finite<'py, const R: usize, const C: usize>(
    py: Python<'py>,
    m: &SMatrix<f64, R, C>,
    function: &str,
    inputs: &str,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    finite_result(m.iter(), function, inputs)?;
    Ok(to_py2(py, m))
}

//! Binding of `marine_core::simulation` for any model class (`crate::models`): whole trajectories and
//! batches in Rust, batches spread over all cores with the GIL released.

use marine_core::integrators::FixedStep;
use numpy::ndarray::{Array2, Array3};
use numpy::{PyArray1, PyArray2, PyArray3};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use rayon::prelude::*;

use crate::convert::{IntoPy, RealArg, array, core_err, marine_err, shape_text, zeros};
use crate::environmental::{Load, disturbed};
use crate::model::Core;
use crate::models::{base, rhs};
use crate::unit_checks::{self, Shaft};

/// A fixed-step simulator of any model class of `marine_dynamics` (see `crate::models`).
#[pyclass(module = "marine_dynamics._native", name = "Simulator", frozen)]
pub struct Simulator {
    source: Py<PyAny>,
    model: Core,
    repr: String,
    dt: f64,
    method: FixedStep,
    attitude: String,
    /// The model's shaft-speed inputs (the rpm-for-rad/s check of every input read).
    shafts: Vec<Shaft>,
    /// The environmental load the model is under, if any (already inside `model`).
    load: Option<Py<Load>>,
}

/// The stack level of a unit-check warning from a method: the caller of the Python `Simulator`
/// method that wraps it.
const STACKLEVEL: u32 = 2;

fn check_shape(name: &str, shape: &[usize], expected: &[usize]) -> PyResult<()> {
    if shape != expected {
        return Err(marine_err(format!(
            "{name} must have shape {}, got {}",
            shape_text(expected),
            shape_text(shape)
        )));
    }
    Ok(())
}

fn finite(name: &str, data: &[f64]) -> PyResult<()> {
    match data.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(marine_err(format!(
            "{name} must be finite, got {} at flat index {i}",
            data[i]
        ))),
        None => Ok(()),
    }
}

impl Simulator {
    fn run_one(
        &self,
        t0: f64,
        x0: &[f64],
        inputs: &[f64],
        out: &mut [f64],
    ) -> marine_core::Result<()> {
        self.model
            .simulate(self.method, t0, self.dt, x0, inputs, out)
    }

    fn n_u_(&self) -> usize {
        self.model.n_u()
    }

    fn n_x_(&self) -> usize {
        self.model.n_x()
    }

    /// The one pass over the inputs `data` (rows of `n_u`): finite (else `MarineError` naming
    /// `name`), and a shaft command beyond the unit-check factor reported.
    fn check_inputs(&self, py: Python<'_>, name: &str, data: &[f64], n_u: usize) -> PyResult<()> {
        let scan = unit_checks::scan(&self.shafts, data, n_u);
        if !scan.finite {
            finite(name, data)?;
        }
        unit_checks::report(py, scan.excess, STACKLEVEL)
    }

    fn check_x0(&self, x0: &[f64]) -> PyResult<()> {
        finite("x0", x0)?;
        if let Some(i) = self.model.quaternion_index() {
            let q = &x0[i..i + 4];
            let norm = q.iter().map(|v| v * v).sum::<f64>().sqrt();
            if (norm - 1.0).abs() > 1e-6 {
                return Err(marine_err(format!(
                    "x0[{i}:{}] must be a unit quaternion, got norm {norm}",
                    i + 4
                )));
            }
        }
        Ok(())
    }
}

#[pymethods]
impl Simulator {
    #[new]
    #[pyo3(signature = (craft, dt, method = "rk4", attitude = "euler", load = None))]
    fn new(
        craft: Bound<'_, PyAny>,
        dt: RealArg,
        method: &str,
        attitude: &str,
        load: Option<Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let dt = dt.get_any("dt")?;
        let (model, repr, shafts) = {
            let m = base(&craft)?.get();
            (
                m.form(attitude)?,
                m.repr_text().to_string(),
                m.shafts().to_vec(),
            )
        };
        let (model, load) = match load {
            None => (model, None),
            Some(l) => {
                let l = l.cast_into::<Load>().map_err(|e| {
                    marine_err(format!(
                        "load must be a marine_dynamics Load, got {}",
                        e.into_inner()
                            .get_type()
                            .name()
                            .map(|n| n.to_string())
                            .unwrap_or_default()
                    ))
                })?;
                (disturbed(model, l.get())?, Some(l.unbind()))
            }
        };
        if !(dt.is_finite() && dt > 0.0) {
            return Err(marine_err(format!("dt must be finite and > 0, got {dt}")));
        }
        let method = FixedStep::from_name(method, 0).py()?;
        Ok(Self {
            source: craft.unbind(),
            model,
            repr,
            dt,
            method,
            attitude: attitude.to_string(),
            shafts,
            load,
        })
    }

    /// The environmental load applied at every derivative (`None` for none).
    #[getter]
    fn load<'py>(&self, py: Python<'py>) -> Option<Bound<'py, Load>> {
        self.load.as_ref().map(|l| l.bind(py).clone())
    }

    #[getter]
    fn dt(&self) -> f64 {
        self.dt
    }

    #[getter]
    fn method(&self) -> &'static str {
        self.method.name()
    }

    #[getter]
    fn attitude(&self) -> &str {
        &self.attitude
    }

    #[getter]
    fn n_x(&self) -> usize {
        self.n_x_()
    }

    /// The state names of the simulated form.
    #[getter]
    fn state_names(&self) -> Vec<&'static str> {
        self.model.signature().states().map(|q| q.name).collect()
    }

    /// The input names.
    #[getter]
    fn input_names(&self) -> Vec<&'static str> {
        self.model
            .signature()
            .inputs
            .iter()
            .map(|s| s.quantity.name)
            .collect()
    }

    #[getter]
    fn n_u(&self) -> usize {
        self.n_u_()
    }

    /// The simulated object (a `Craft` or a `Remus100`), as given to the constructor.
    #[getter]
    fn craft<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.source.bind(py).clone()
    }

    /// The same as `craft`.
    #[getter]
    fn model<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.source.bind(py).clone()
    }

    /// One step from `x` with `u` held for `dt`.
    #[pyo3(signature = (x, u, t = RealArg::val(0.0)), text_signature = "($self, x, u, t=0.0)")]
    fn step<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        u: &Bound<'py, PyAny>,
        t: RealArg,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let t = t.get("t")?;
        let nx = self.n_x_();
        let (xs, xd) = array(x, "x")?;
        check_shape("x", &xs, &[nx])?;
        let (us, ud) = array(u, "u")?;
        check_shape("u", &us, &[self.n_u_()])?;
        self.check_x0(&xd)?;
        self.check_inputs(py, "u", &ud, ud.len())?;
        let mut out = vec![0.0; 2 * nx];
        self.run_one(t, &xd, &ud, &mut out).map_err(core_err)?;
        Ok(PyArray1::from_slice(py, &out[nx..]))
    }

    /// The right-hand side `f(t, x, u)`.
    fn rhs<'py>(
        &self,
        py: Python<'py>,
        t: RealArg,
        x: &Bound<'py, PyAny>,
        u: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let t = t.get("t")?;
        let nx = self.n_x_();
        let (xs, xd) = array(x, "x")?;
        check_shape("x", &xs, &[nx])?;
        let (us, ud) = array(u, "u")?;
        check_shape("u", &us, &[self.n_u_()])?;
        finite("x", &xd)?;
        self.check_inputs(py, "u", &ud, ud.len())?;
        let dx = rhs(&self.model, t, &xd, &ud).py()?;
        if let Some(i) = dx.iter().position(|v| !v.is_finite()) {
            return Err(marine_err(format!(
                "the derivative f(t, x, u) is not finite at this x and u (component {i} is {}): \
                 the state or input is outside the model's range",
                dx[i]
            )));
        }
        Ok(PyArray1::from_vec(py, dx))
    }

    /// Simulates `N = len(inputs)` steps; returns the `(N + 1, n_x)` states.
    #[pyo3(signature = (x0, inputs, t0 = RealArg::val(0.0)), text_signature = "($self, x0, inputs, t0=0.0)")]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        x0: &Bound<'py, PyAny>,
        inputs: &Bound<'py, PyAny>,
        t0: RealArg,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let t0 = t0.get("t0")?;
        let nx = self.n_x_();
        let (xs, xd) = array(x0, "x0")?;
        check_shape("x0", &xs, &[nx])?;
        let (us, ud) = array(inputs, "inputs")?;
        let nu = self.n_u_();
        if us.len() != 2 || us[1] != nu {
            return Err(marine_err(format!(
                "inputs must have shape (N, {nu}), got {}",
                shape_text(&us)
            )));
        }
        self.check_x0(&xd)?;
        self.check_inputs(py, "inputs", &ud, nu)?;
        let n = us[0];
        let mut out = zeros("the trajectory", (n + 1).checked_mul(nx))?;
        py.detach(|| self.run_one(t0, &xd, &ud, &mut out))
            .map_err(core_err)?;
        let arr =
            Array2::from_shape_vec((n + 1, nx), out).map_err(|e| marine_err(e.to_string()))?;
        Ok(PyArray2::from_owned_array(py, arr))
    }

    /// Simulates a batch in parallel: `x0` of shape `(B, n_x)`, `inputs` of shape
    /// `(B, N, n_u)` or `(N, n_u)` (shared); returns `(B, N + 1, n_x)`.
    #[pyo3(signature = (x0, inputs, t0 = RealArg::val(0.0)), text_signature = "($self, x0, inputs, t0=0.0)")]
    fn simulate_batch<'py>(
        &self,
        py: Python<'py>,
        x0: &Bound<'py, PyAny>,
        inputs: &Bound<'py, PyAny>,
        t0: RealArg,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let t0 = t0.get("t0")?;
        let nx = self.n_x_();
        let (xs, xd) = array(x0, "x0")?;
        if xs.len() != 2 || xs[1] != nx {
            return Err(marine_err(format!(
                "x0 must have shape (B, {nx}), got {}",
                shape_text(&xs)
            )));
        }
        let b = xs[0];
        let (us, ud) = array(inputs, "inputs")?;
        let nu = self.n_u_();
        let (n, shared) = match us.as_slice() {
            [n, k] if *k == nu => (*n, true),
            [bb, n, k] if *bb == b && *k == nu => (*n, false),
            _ => {
                return Err(marine_err(format!(
                    "inputs must have shape (N, {nu}) or ({b}, N, {nu}), got {}",
                    shape_text(&us)
                )));
            }
        };
        for i in 0..b {
            self.check_x0(&xd[i * nx..(i + 1) * nx])
                .map_err(|e| marine_err(format!("batch member {i}: {e}")))?;
        }
        self.check_inputs(py, "inputs", &ud, nu)?;
        let per = (n + 1) * nx;
        let mut out = zeros(
            "the batch trajectories",
            (n + 1).checked_mul(nx).and_then(|p| p.checked_mul(b)),
        )?;
        let result: Result<(), (usize, marine_core::Error)> = py.detach(|| {
            out.par_chunks_mut(per)
                .enumerate()
                .try_for_each(|(i, chunk)| {
                    let u = if shared {
                        &ud[..]
                    } else {
                        &ud[i * n * nu..(i + 1) * n * nu]
                    };
                    self.run_one(t0, &xd[i * nx..(i + 1) * nx], u, chunk)
                        .map_err(|e| (i, e))
                })
        });
        result.map_err(|(i, e)| marine_err(format!("batch member {i}: {e}")))?;
        let arr =
            Array3::from_shape_vec((b, n + 1, nx), out).map_err(|e| marine_err(e.to_string()))?;
        Ok(PyArray3::from_owned_array(py, arr))
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let s = slf.get();
        let args = PyTuple::new(
            py,
            [
                s.source.bind(py).clone(),
                s.dt.into_pyobject(py)?.into_any(),
                s.method.name().into_pyobject(py)?.into_any(),
                s.attitude.as_str().into_pyobject(py)?.into_any(),
                match &s.load {
                    Some(l) => l.bind(py).clone().into_any(),
                    None => py.None().into_bound(py),
                },
            ],
        )?;
        Ok((slf.get_type().into_any(), args))
    }

    fn __repr__(&self) -> String {
        let load = match &self.load {
            Some(l) => format!(", load={}", l.get().text()),
            None => String::new(),
        };
        format!(
            "Simulator({}, dt={}, method={:?}, attitude={:?}{load})",
            self.repr,
            self.dt,
            self.method.name(),
            self.attitude()
        )
    }
}

/// Registers the class.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Simulator>()
}

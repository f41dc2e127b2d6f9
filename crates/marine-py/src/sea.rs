//! Bindings of `marine_core::waves::{sea, response}`: sea-state realisations (`Sea`), Fossen's
//! linear wave-response model (`WaveResponse`) and the wave-frequency motion η_WF. Conversion
//! only; the loops over time arrays run in Rust with the GIL released. Spectra are given MSS
//! style (`spectrum_type`, `parameters`, as MSS `waveSpectrum`), which `Spectrum::from_mss`
//! turns into the core's spectrum.

use marine_core::Error;
use marine_core::random::Rng;
use marine_core::waves::{
    self as wv, DirectionSampling, SeaSpec, Spectrum, Spreading, WaveField, WaveFrequencyMotion,
};
use nalgebra::{Vector2, Vector3};
use numpy::{PyArray1, PyArray2, PyArrayDyn, PyArrayMethods};
use pyo3::prelude::*;

use crate::convert::{CountArg, RealArg, array, core_err, marine_err};

/// Maps a core error to `MarineError` prefixed by `prefix` unless the message names it already.
fn named(prefix: &str, e: Error) -> PyErr {
    match &e {
        Error::NonFinite { .. }
        | Error::OutOfRange { .. }
        | Error::Shape { .. }
        | Error::Infeasible { .. } => marine_err(format!("{prefix}: {e}")),
        _ => core_err(e),
    }
}

/// The most samples a record may have (10⁸).
const MAX_SAMPLES: usize = 100_000_000;

fn spectrum(spectrum_type: i64, parameters: &Bound<'_, PyAny>, g: f64) -> PyResult<Spectrum> {
    let (shape, p) = array(parameters, "parameters")?;
    if shape.len() > 1 {
        return Err(marine_err(format!(
            "parameters must be a 1-D array, got {} dimensions",
            shape.len()
        )));
    }
    Spectrum::from_mss(spectrum_type, &p, g).map_err(|e| match e {
        Error::UnknownName { .. } | Error::Shape { .. } => {
            marine_err(format!("spectrum_type/parameters: {e}"))
        }
        e => named("parameters", e),
    })
}

fn spreading(kind: Option<&str>, exponent: f64) -> PyResult<Option<Spreading>> {
    match kind {
        None => Ok(None),
        Some("cos_n") => Spreading::cos_n(exponent)
            .map(Some)
            .map_err(|e| named("exponent", e)),
        Some("cos_2s") => Spreading::cos_2s(exponent)
            .map(Some)
            .map_err(|e| named("exponent", e)),
        Some(k) => Err(marine_err(format!(
            "spreading must be None, \"cos_n\" or \"cos_2s\", got {k:?}"
        ))),
    }
}

/// A seeded sea-state realisation: a sum of Airy harmonics drawn from a spectrum
/// (MSS `waveSpectrum` type and parameters), long-crested or short-crested.
#[pyclass(module = "marine_dynamics._native", name = "Sea", frozen)]
pub struct Sea {
    inner: wv::Sea<f64>,
    range: (f64, f64),
    gravity: f64,
}

impl Sea {
    /// The core sea, for loads (`environmental`).
    pub(crate) fn core(&self) -> &wv::Sea<f64> {
        &self.inner
    }
}

#[pymethods]
impl Sea {
    #[new]
    #[pyo3(signature = (spectrum_type, parameters, direction = RealArg::val(0.0),
        frequencies = CountArg::Value(100), spreading = None, exponent = RealArg::val(2.0),
        directions = None, omega_range = None, depth = RealArg::val(f64::INFINITY),
        seed = CountArg::Value(0), gravity = RealArg::val(9.81)))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        spectrum_type: i64,
        parameters: &Bound<'_, PyAny>,
        direction: RealArg,
        frequencies: CountArg<'_>,
        spreading: Option<&str>,
        exponent: RealArg,
        directions: Option<CountArg<'_>>,
        omega_range: Option<(RealArg, RealArg)>,
        depth: RealArg,
        seed: CountArg<'_>,
        gravity: RealArg,
    ) -> PyResult<Self> {
        let g = gravity.get("gravity")?;
        let s = spectrum(spectrum_type, parameters, g)?;
        let d = self::spreading(spreading, exponent.get("exponent")?)?;
        let n = frequencies.get("frequencies", wv::sea::MAX_COMPONENTS)?;
        let h = depth.get_any("depth")?;
        if h.is_nan() || h <= 0.0 {
            return Err(marine_err(format!(
                "depth must be > 0 m (or inf for deep water), got {h}"
            )));
        }
        let seed = seed.get("seed", usize::MAX)? as u64;
        let mut spec = SeaSpec::new(s, direction.get("direction")?)
            .frequencies(n)
            .depth(h)
            .gravity(g);
        if let Some(d) = d {
            let sampling = match directions {
                None => DirectionSampling::Random,
                Some(m) => DirectionSampling::Grid(m.get("directions", wv::sea::MAX_COMPONENTS)?),
            };
            spec = spec.spreading(d, sampling);
        } else if directions.is_some() {
            return Err(marine_err(
                "directions needs a spreading (\"cos_n\" or \"cos_2s\")",
            ));
        }
        if let Some((lo, hi)) = omega_range {
            spec = spec.range(lo.get("omega_range[0]")?, hi.get("omega_range[1]")?);
        }
        let range = spec
            .frequency_range()
            .map_err(|e| named("omega_range", e))?;
        let inner = spec
            .build(&mut Rng::new(seed))
            .map_err(|e| named("arguments", e))?;
        Ok(Self {
            inner,
            range,
            gravity: g,
        })
    }

    /// The elevation ζ(t, x, y) (m, positive up) at every time of `t` (s, any shape).
    #[pyo3(signature = (t, x = RealArg::val(0.0), y = RealArg::val(0.0)))]
    fn elevation<'py>(
        &self,
        py: Python<'py>,
        t: &Bound<'py, PyAny>,
        x: RealArg,
        y: RealArg,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let (x, y) = (x.get("x")?, y.get("y")?);
        let (shape, ts) = array(t, "t")?;
        if let Some(i) = ts.iter().position(|v| !v.is_finite()) {
            return Err(marine_err(format!("t[{i}] must be finite, got {}", ts[i])));
        }
        let sea = &self.inner;
        let out: Vec<f64> = py.detach(|| ts.iter().map(|&t| sea.elevation(t, x, y)).collect());
        PyArray1::from_vec(py, out).reshape(shape)
    }

    /// The kinematics at `point` = [x, y, z] (m, NED, z down) at every time of the 1-D `t` (s):
    /// (elevation (n,), velocity (n, 3), acceleration (n, 3), dynamic_pressure (n,)).
    #[allow(clippy::type_complexity)]
    fn kinematics<'py>(
        &self,
        py: Python<'py>,
        t: &Bound<'py, PyAny>,
        point: &Bound<'py, PyAny>,
    ) -> PyResult<(
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray2<f64>>,
        Bound<'py, PyArray2<f64>>,
        Bound<'py, PyArray1<f64>>,
    )> {
        let (shape, ts) = array(t, "t")?;
        if shape.len() > 1 {
            return Err(marine_err(format!(
                "t must be a scalar or a 1-D array, got {} dimensions",
                shape.len()
            )));
        }
        if let Some(i) = ts.iter().position(|v| !v.is_finite()) {
            return Err(marine_err(format!("t[{i}] must be finite, got {}", ts[i])));
        }
        let (ps, p) = array(point, "point")?;
        if ps != [3] {
            return Err(marine_err(format!(
                "point must have shape (3,), got {ps:?}"
            )));
        }
        if p.iter().any(|v| !v.is_finite()) {
            return Err(marine_err("point must be finite"));
        }
        let p = Vector3::new(p[0], p[1], p[2]);
        let sea = &self.inner;
        let n = ts.len();
        let (el, vel, acc, pd) = py.detach(|| {
            let (mut el, mut vel, mut acc, mut pd) = (
                Vec::with_capacity(n),
                Vec::with_capacity(3 * n),
                Vec::with_capacity(3 * n),
                Vec::with_capacity(n),
            );
            for &t in &ts {
                let k = sea.kinematics(t, &p);
                el.push(k.elevation);
                vel.extend_from_slice(k.velocity.as_slice());
                acc.extend_from_slice(k.acceleration.as_slice());
                pd.push(k.dynamic_pressure);
            }
            (el, vel, acc, pd)
        });
        Ok((
            PyArray1::from_vec(py, el),
            PyArray1::from_vec(py, vel).reshape([n, 3])?,
            PyArray1::from_vec(py, acc).reshape([n, 3])?,
            PyArray1::from_vec(py, pd),
        ))
    }

    /// The harmonics as an (n, 5) array: amplitude (m), omega (rad/s), wave number (rad/m),
    /// direction of travel (rad, from North), phase (rad).
    #[getter]
    fn components<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let c = self.inner.components();
        let mut out = Vec::with_capacity(5 * c.len());
        for h in c {
            out.extend_from_slice(&[h.amplitude, h.omega, h.k, h.dir.1.atan2(h.dir.0), h.phase]);
        }
        PyArray1::from_vec(py, out).reshape([c.len(), 5])
    }

    /// The frequency range (rad/s) the harmonics were drawn from.
    #[getter]
    fn omega_range(&self) -> (f64, f64) {
        self.range
    }

    /// g (m/s²).
    #[getter]
    fn gravity(&self) -> f64 {
        self.gravity
    }

    /// The realisation's elevation variance Σ aᵢ²/2 (m²).
    fn variance(&self) -> f64 {
        self.inner.variance()
    }

    /// 4 √(Σ aᵢ²/2) (m).
    fn significant_height(&self) -> f64 {
        self.inner.significant_height()
    }

    fn __len__(&self) -> usize {
        self.inner.components().len()
    }

    fn __repr__(&self) -> String {
        format!(
            "Sea(harmonics={}, significant_height={:.4})",
            self.inner.components().len(),
            self.inner.significant_height()
        )
    }
}

/// Fossen's linear wave-response model h(s) = K s/(s² + 2λω₀s + ω₀²), K = 2λω₀σ.
#[pyclass(module = "marine_dynamics._native", name = "WaveResponse", frozen)]
pub struct WaveResponse {
    inner: wv::WaveResponse<f64>,
}

#[pymethods]
impl WaveResponse {
    #[new]
    fn new(omega0: RealArg, lambda_: RealArg, sigma: RealArg) -> PyResult<Self> {
        wv::WaveResponse::new(
            omega0.get("omega0")?,
            lambda_.get("lambda_")?,
            sigma.get("sigma")?,
        )
        .map(|inner| Self { inner })
        .map_err(|e| match e {
            Error::OutOfRange { name: "lambda", .. } | Error::NonFinite { name: "lambda" } => {
                marine_err(format!("lambda_: {e}"))
            }
            e => marine_err(e.to_string()),
        })
    }

    /// λ fitted by least squares to the spectrum (MSS type and parameters); ω₀ = the spectrum's
    /// peak unless given; grid 0 … omega_max (default 3.75 ω₀), 301 points.
    #[staticmethod]
    #[pyo3(signature = (spectrum_type, parameters, omega0 = None, omega_max = None,
        gravity = RealArg::val(9.81)))]
    fn fit(
        spectrum_type: i64,
        parameters: &Bound<'_, PyAny>,
        omega0: Option<RealArg>,
        omega_max: Option<RealArg>,
        gravity: RealArg,
    ) -> PyResult<Self> {
        let s = spectrum(spectrum_type, parameters, gravity.get("gravity")?)?;
        let w0 = RealArg::opt(omega0, "omega0")?.unwrap_or(s.peak_frequency());
        let wm = RealArg::opt(omega_max, "omega_max")?.unwrap_or(wv::response::FIT_RANGE * w0);
        wv::WaveResponse::fit_with(&s, w0, wm)
            .map(|inner| Self { inner })
            .map_err(|e| marine_err(e.to_string()))
    }

    /// ω₀ (rad/s).
    #[getter]
    fn omega0(&self) -> f64 {
        self.inner.omega0()
    }
    /// λ (–).
    #[getter]
    fn lambda_(&self) -> f64 {
        self.inner.lambda()
    }
    /// σ (m·s^½), σ² = |h(jω₀)|².
    #[getter]
    fn sigma(&self) -> f64 {
        self.inner.sigma()
    }
    /// K = 2λω₀σ.
    #[getter]
    fn gain(&self) -> f64 {
        self.inner.gain()
    }
    /// The stationary output variance π λ ω₀ σ² (m²).
    fn variance(&self) -> f64 {
        self.inner.variance()
    }

    /// |h(jω)|² (m²·s) at every ω (rad/s) of `omega` (any shape).
    fn magnitude_squared<'py>(
        &self,
        py: Python<'py>,
        omega: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let (shape, w) = array(omega, "omega")?;
        if let Some(i) = w.iter().position(|v| !v.is_finite()) {
            return Err(marine_err(format!(
                "omega[{i}] must be finite, got {}",
                w[i]
            )));
        }
        let out: Vec<f64> = w.iter().map(|&w| self.inner.magnitude_squared(w)).collect();
        PyArray1::from_vec(py, out).reshape(shape)
    }

    /// (A, E) of ẋ = A x + E w, y = [0 1] x.
    #[allow(clippy::type_complexity)]
    fn state_space<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<f64>>)> {
        let (a, e) = self.inner.state_space();
        let a = PyArray1::from_vec(py, vec![a[(0, 0)], a[(0, 1)], a[(1, 0)], a[(1, 1)]])
            .reshape([2, 2])?;
        Ok((a, PyArray1::from_vec(py, vec![e[0], e[1]])))
    }

    /// A record y₀ … y_{n−1} (m) sampled every `dt` (s), exact discretisation, white noise
    /// from `seed`; from the stationary distribution (default) or from rest.
    #[pyo3(signature = (n, dt, seed = CountArg::Value(0), stationary = true))]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        n: CountArg<'py>,
        dt: RealArg,
        seed: CountArg<'py>,
        stationary: bool,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let n = n.get("n", MAX_SAMPLES)?;
        let d = self
            .inner
            .discretize(dt.get("dt")?)
            .map_err(|e| named("dt", e))?;
        let mut rng = Rng::new(seed.get("seed", usize::MAX)? as u64);
        let out = py.detach(|| {
            let mut x = if stationary {
                d.stationary_state(&mut rng)
            } else {
                Vector2::zeros()
            };
            let mut out = vec![0.0; n];
            d.record(&mut x, &mut rng, &mut out);
            out
        });
        Ok(PyArray1::from_vec(py, out))
    }

    fn __repr__(&self) -> String {
        format!(
            "WaveResponse(omega0={}, lambda_={}, sigma={})",
            self.inner.omega0(),
            self.inner.lambda(),
            self.inner.sigma()
        )
    }
}

/// η_WF (m, rad) for `n` steps of `dt` (s): shape (n + 1, 6), row 0 the start (stationary or
/// rest). `responses`: one WaveResponse for all DOFs or a list of six; `gains` (6,).
#[pyfunction]
#[pyo3(signature = (responses, gains, dt, n, seed = CountArg::Value(0), stationary = true))]
pub fn wave_frequency_motion<'py>(
    py: Python<'py>,
    responses: &Bound<'py, PyAny>,
    gains: &Bound<'py, PyAny>,
    dt: RealArg,
    n: CountArg<'py>,
    seed: CountArg<'py>,
    stationary: bool,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let models: [wv::WaveResponse<f64>; 6] = if let Ok(r) = responses.cast::<WaveResponse>() {
        [r.get().inner; 6]
    } else {
        let list: Vec<Bound<'py, PyAny>> = responses
            .try_iter()
            .map_err(|_| marine_err("responses must be a WaveResponse or a list of six"))?
            .collect::<PyResult<_>>()?;
        if list.len() != 6 {
            return Err(marine_err(format!(
                "responses must have 6 elements, got {}",
                list.len()
            )));
        }
        let mut m = [wv::WaveResponse::new(1.0, 1.0, 1.0).map_err(core_err)?; 6];
        for (i, (slot, obj)) in m.iter_mut().zip(&list).enumerate() {
            *slot = obj
                .cast::<WaveResponse>()
                .map_err(|_| marine_err(format!("responses[{i}] must be a WaveResponse")))?
                .get()
                .inner;
        }
        m
    };
    let (gs, g) = array(gains, "gains")?;
    if gs != [6] {
        return Err(marine_err(format!(
            "gains must have shape (6,), got {gs:?}"
        )));
    }
    let gains = [g[0], g[1], g[2], g[3], g[4], g[5]];
    let n = n.get("n", MAX_SAMPLES)?;
    let mut wf = WaveFrequencyMotion::new(models, gains, dt.get("dt")?).map_err(|e| match e {
        Error::NonFinite { name: "gains" } => marine_err(format!("gains: {e}")),
        e => named("dt", e),
    })?;
    let mut rng = Rng::new(seed.get("seed", usize::MAX)? as u64);
    let out = py.detach(|| {
        if stationary {
            wf.reset_stationary(&mut rng);
        }
        let mut out = Vec::with_capacity(6 * (n + 1));
        out.extend_from_slice(wf.eta().as_slice());
        for _ in 0..n {
            out.extend_from_slice(wf.step(&mut rng).as_slice());
        }
        out
    });
    PyArray1::from_vec(py, out).reshape([n + 1, 6])
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Sea>()?;
    m.add_class::<WaveResponse>()?;
    m.add_function(wrap_pyfunction!(wave_frequency_motion, m)?)?;
    Ok(())
}

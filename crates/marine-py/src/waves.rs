//! Bindings of `marine_core::waves` (wave spectra, spreading, encounter frequency, wind ↔ wave
//! height). Conversion only: array arguments of any shape are read with `convert::array`, the
//! core is called element by element here (not in Python), and the result has the input's
//! shape. A core error is prefixed with the Python argument's name (and the element's index).

use marine_core::Error;
use marine_core::waves::{self as wv, Spectrum, SpectrumKind, Spreading};
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods};
use pyo3::prelude::*;

use crate::convert::{RealArg, array, core_err, marine_err};

/// Maps a core error to `MarineError` prefixed by `prefix` (the Python argument).
fn named(prefix: &str, e: Error) -> PyErr {
    match &e {
        Error::NonFinite { .. }
        | Error::OutOfRange { .. }
        | Error::Shape { .. }
        | Error::Infeasible { .. } => marine_err(format!("{prefix}: {e}")),
        _ => core_err(e),
    }
}

/// Applies `f` to every element of the array-like `obj` (named `name`), keeping its shape.
fn map_array<'py>(
    py: Python<'py>,
    obj: &Bound<'py, PyAny>,
    name: &str,
    f: impl Fn(f64) -> marine_core::Result<f64>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let (shape, data) = array(obj, name)?;
    let mut out = Vec::with_capacity(data.len());
    for (i, &x) in data.iter().enumerate() {
        let v = f(x).map_err(|e| {
            if shape.is_empty() {
                named(name, e)
            } else {
                named(&format!("{name}[{i}]"), e)
            }
        })?;
        out.push(v);
    }
    PyArray1::from_vec(py, out).reshape(shape)
}

fn kind_name(k: SpectrumKind) -> &'static str {
    match k {
        SpectrumKind::Bretschneider => "bretschneider",
        SpectrumKind::PiersonMoskowitz => "pierson_moskowitz",
        SpectrumKind::IttcModal => "ittc_modal",
        SpectrumKind::IttcMean => "ittc_mean",
        SpectrumKind::IttcZeroCrossing => "ittc_zero_crossing",
        SpectrumKind::JonswapFetch => "jonswap_fetch",
        SpectrumKind::Jonswap => "jonswap",
        _ => "torsethaugen",
    }
}

/// A one-sided wave spectrum S(ω) (m²·s, ω in rad/s), one of the eight types of MSS
/// `waveSpectrum`; build it with one of the static constructors.
#[pyclass(module = "marine_dynamics._native", name = "WaveSpectrum", frozen)]
pub struct WaveSpectrum {
    inner: Spectrum<f64>,
}

fn build(r: marine_core::Result<Spectrum<f64>>) -> PyResult<WaveSpectrum> {
    r.map(|inner| WaveSpectrum { inner })
        .map_err(|e| named("parameters", e))
}

#[pymethods]
impl WaveSpectrum {
    /// Bretschneider S = A ω⁻⁵ exp(−B ω⁻⁴), A (m²·s⁻⁴), B (s⁻⁴) (MSS type 1).
    #[staticmethod]
    #[pyo3(name = "bretschneider")]
    fn bretschneider(a: RealArg, b: RealArg) -> PyResult<Self> {
        build(Spectrum::bretschneider(a.get("A")?, b.get("B")?))
    }

    /// Pierson–Moskowitz from the wind speed 20 m above the sea (m/s) (MSS type 2).
    #[staticmethod]
    #[pyo3(signature = (wind_speed_20, gravity = RealArg::val(9.81)))]
    fn pierson_moskowitz(wind_speed_20: RealArg, gravity: RealArg) -> PyResult<Self> {
        build(Spectrum::pierson_moskowitz(
            wind_speed_20.get("wind_speed_20")?,
            gravity.get("gravity")?,
        ))
    }

    /// ITTC-modified Pierson–Moskowitz from H_s (m) and the modal period T₀ (s) (MSS type 3).
    #[staticmethod]
    fn ittc_modal(hs: RealArg, t0: RealArg) -> PyResult<Self> {
        build(Spectrum::ittc_modal(hs.get("hs")?, t0.get("t0")?))
    }

    /// ITTC-modified Pierson–Moskowitz from H_s (m) and the mean period T₁ (s) (MSS type 4).
    #[staticmethod]
    fn ittc_mean(hs: RealArg, t1: RealArg) -> PyResult<Self> {
        build(Spectrum::ittc_mean(hs.get("hs")?, t1.get("t1")?))
    }

    /// ITTC-modified Pierson–Moskowitz from H_s (m) and the zero-crossing period T_z (s) (MSS type 5).
    #[staticmethod]
    fn ittc_zero_crossing(hs: RealArg, tz: RealArg) -> PyResult<Self> {
        build(Spectrum::ittc_zero_crossing(hs.get("hs")?, tz.get("tz")?))
    }

    /// JONSWAP from the wind speed 10 m above the sea (m/s) and the fetch (m) (MSS type 6).
    #[staticmethod]
    #[pyo3(signature = (wind_speed_10, fetch, gravity = RealArg::val(9.81)))]
    fn jonswap_fetch(wind_speed_10: RealArg, fetch: RealArg, gravity: RealArg) -> PyResult<Self> {
        build(Spectrum::jonswap_fetch(
            wind_speed_10.get("wind_speed_10")?,
            fetch.get("fetch")?,
            gravity.get("gravity")?,
        ))
    }

    /// JONSWAP from H_s (m), ω₀ (rad/s) and 1 ≤ γ ≤ 7, DNV's normalisation (MSS type 7).
    #[staticmethod]
    #[pyo3(signature = (hs, omega0, gamma = RealArg::val(3.3)))]
    fn jonswap(hs: RealArg, omega0: RealArg, gamma: RealArg) -> PyResult<Self> {
        build(Spectrum::jonswap(
            hs.get("hs")?,
            omega0.get("omega0")?,
            gamma.get("gamma")?,
        ))
    }

    /// JONSWAP from H_s (m), ω₀ (rad/s) with DNV's γ (MSS type 7 with γ = 0).
    #[staticmethod]
    fn jonswap_dnv(hs: RealArg, omega0: RealArg) -> PyResult<Self> {
        build(Spectrum::jonswap_dnv(hs.get("hs")?, omega0.get("omega0")?))
    }

    /// Torsethaugen's two-peaked spectrum from H_s (m) and ω₀ (rad/s) (MSS type 8).
    #[staticmethod]
    #[pyo3(signature = (hs, omega0, gravity = RealArg::val(9.81)))]
    fn torsethaugen(hs: RealArg, omega0: RealArg, gravity: RealArg) -> PyResult<Self> {
        build(Spectrum::torsethaugen(
            hs.get("hs")?,
            omega0.get("omega0")?,
            gravity.get("gravity")?,
        ))
    }

    /// MSS `waveSpectrum(spectrumType, Parameter, ...)`'s spectrum (type 7: γ outside [1, 7] → DNV's γ).
    #[staticmethod]
    #[pyo3(signature = (spectrum_type, parameters, gravity = RealArg::val(9.81)))]
    fn from_mss(
        spectrum_type: i64,
        parameters: &Bound<'_, PyAny>,
        gravity: RealArg,
    ) -> PyResult<Self> {
        let (shape, p) = array(parameters, "Parameter")?;
        if shape.len() > 1 {
            return Err(marine_err(format!(
                "Parameter must be a 1-D array, got {} dimensions",
                shape.len()
            )));
        }
        let g = gravity.get("gravity")?;
        Spectrum::from_mss(spectrum_type, &p, g)
            .map(|inner| WaveSpectrum { inner })
            .map_err(|e| match e {
                Error::UnknownName { .. } | Error::Shape { .. } => core_err(e),
                e => named("Parameter", e),
            })
    }

    /// S(ω) (m²·s) at every ω ≥ 0 (rad/s) of the array `omega` (same shape out).
    fn density<'py>(
        &self,
        py: Python<'py>,
        omega: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        map_array(py, omega, "omega", |w| self.inner.density(w))
    }

    /// The spectral moment m_k = ∫ ωᵏ S dω (m²·s⁻ᵏ).
    fn moment(&self, k: i32) -> PyResult<f64> {
        self.inner.moment(k).map_err(|e| named("k", e))
    }

    /// H_s = 4 √m₀ (m).
    fn significant_height(&self) -> PyResult<f64> {
        self.inner.significant_height().map_err(core_err)
    }

    /// T₁ = 2π m₀/m₁ (s).
    fn mean_period(&self) -> PyResult<f64> {
        self.inner.mean_period().map_err(core_err)
    }

    /// T_z = 2π √(m₀/m₂) (s).
    fn zero_crossing_period(&self) -> PyResult<f64> {
        self.inner.zero_crossing_period().map_err(core_err)
    }

    /// The peak frequency ω_p (rad/s) (Torsethaugen: the parameter ω₀).
    #[getter]
    fn peak_frequency(&self) -> f64 {
        self.inner.peak_frequency()
    }

    /// The peak period T_p = 2π/ω_p (s).
    #[getter]
    fn peak_period(&self) -> f64 {
        self.inner.peak_period()
    }

    /// The type's name (`"jonswap"`, `"torsethaugen"`, …).
    #[getter]
    fn kind(&self) -> &'static str {
        kind_name(self.inner.kind())
    }

    /// MSS's spectrumType (1–8).
    #[getter]
    fn mss_type(&self) -> u8 {
        self.inner.kind().mss_type()
    }

    fn __repr__(&self) -> String {
        format!(
            "WaveSpectrum.{}(peak_frequency={})",
            kind_name(self.inner.kind()),
            self.inner.peak_frequency()
        )
    }
}

/// The spreading function D(μ) (1/rad) at every angle μ (rad) from the main direction;
/// `kind` "cos_n" (cosⁿ μ on |μ| ≤ π/2) or "cos_2s" (cos²ˢ(μ/2)).
#[pyfunction]
pub fn spreading_density<'py>(
    py: Python<'py>,
    kind: &str,
    exponent: RealArg,
    mu: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let e = exponent.get("exponent")?;
    let d = match kind {
        "cos_n" => Spreading::cos_n(e),
        "cos_2s" => Spreading::cos_2s(e),
        _ => {
            return Err(marine_err(format!(
                "kind must be \"cos_n\" or \"cos_2s\", got {kind:?}"
            )));
        }
    }
    .map_err(|e| named("exponent", e))?;
    map_array(py, mu, "mu", |m| d.density(m))
}

/// ω_e = ω − ω² U cos χ / g (rad/s) at every ω ≥ 0 (rad/s) of `omega`.
#[pyfunction]
#[pyo3(signature = (omega, speed, chi, gravity = RealArg::val(9.81)))]
pub fn encounter_frequency<'py>(
    py: Python<'py>,
    omega: &Bound<'py, PyAny>,
    speed: RealArg,
    chi: RealArg,
    gravity: RealArg,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let (u, c, g) = (
        speed.get("speed")?,
        chi.get("chi")?,
        gravity.get("gravity")?,
    );
    wv::encounter_frequency(1.0, u, c, g).map_err(|e| named("arguments", e))?;
    map_array(py, omega, "omega", |w| wv::encounter_frequency(w, u, c, g))
}

/// The wave frequencies ω > 0 (rad/s, ascending, 1–3) encountered at |ω_e| = omega_e (rad/s).
#[pyfunction]
#[pyo3(signature = (omega_e, speed, chi, gravity = RealArg::val(9.81)))]
pub fn wave_frequencies<'py>(
    py: Python<'py>,
    omega_e: RealArg,
    speed: RealArg,
    chi: RealArg,
    gravity: RealArg,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let r = wv::wave_frequencies(
        omega_e.get("omega_e")?,
        speed.get("speed")?,
        chi.get("chi")?,
        gravity.get("gravity")?,
    )
    .map_err(|e| named("arguments", e))?;
    Ok(PyArray1::from_slice(py, r.as_slice()))
}

/// H_s = 0.21 V²/g (m) at every wind speed V ≥ 0 (m/s) (MSS `vw2hs`).
#[pyfunction]
#[pyo3(signature = (wind_speed, gravity = RealArg::val(9.81)))]
pub fn significant_height_from_wind<'py>(
    py: Python<'py>,
    wind_speed: &Bound<'py, PyAny>,
    gravity: RealArg,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let g = gravity.get("gravity")?;
    map_array(py, wind_speed, "wind_speed", |v| {
        wv::significant_height_from_wind(v, g)
    })
}

/// V = √(g H_s/0.21) (m/s) at every H_s ≥ 0 (m) (MSS `hs2vw`).
#[pyfunction]
#[pyo3(signature = (hs, gravity = RealArg::val(9.81)))]
pub fn wind_speed_from_significant_height<'py>(
    py: Python<'py>,
    hs: &Bound<'py, PyAny>,
    gravity: RealArg,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let g = gravity.get("gravity")?;
    map_array(py, hs, "hs", |h| {
        wv::wind_speed_from_significant_height(h, g)
    })
}

/// DNV's JONSWAP peak enhancement γ(H_s, ω₀) (DNV-RP-C205 §3.5.5.5).
#[pyfunction]
pub fn dnv_peak_enhancement(hs: RealArg, omega0: RealArg) -> PyResult<f64> {
    let (h, w) = (hs.get("hs")?, omega0.get("omega0")?);
    if h <= 0.0 || w <= 0.0 {
        return Err(marine_err(format!(
            "hs and omega0 must be > 0, got {h}, {w}"
        )));
    }
    Ok(wv::dnv_peak_enhancement(h, w))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<WaveSpectrum>()?;
    m.add_function(wrap_pyfunction!(spreading_density, m)?)?;
    m.add_function(wrap_pyfunction!(encounter_frequency, m)?)?;
    m.add_function(wrap_pyfunction!(wave_frequencies, m)?)?;
    m.add_function(wrap_pyfunction!(significant_height_from_wind, m)?)?;
    m.add_function(wrap_pyfunction!(wind_speed_from_significant_height, m)?)?;
    m.add_function(wrap_pyfunction!(dnv_peak_enhancement, m)?)?;
    Ok(())
}

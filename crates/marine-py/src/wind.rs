//! Bindings of `marine_core::wind` (relative wind, Isherwood and Blendermann coefficients, user
//! tables, loads, profiles, gust spectra and realisations). Conversion only: arrays are read
//! with `convert::array` (flattened; the Python layer restores shapes), the core is called
//! element by element here, and a core error is prefixed with the Python argument's name.

use marine_core::Error;
use marine_core::random::Rng;
use marine_core::wind::gust::{self, GustSpectrum, Harmonic};
use marine_core::wind::{
    self as wd, Blendermann, CoefficientTable, Isherwood, ShipType, TableSymmetry, WindAreas,
    WindCoefficientModel, WindCoefficients, profile,
};
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods};
use pyo3::prelude::*;

use crate::convert::{RealArg, array, core_err, marine_err};

pub(crate) fn named(prefix: &str, e: Error) -> PyErr {
    match &e {
        Error::NonFinite { .. }
        | Error::OutOfRange { .. }
        | Error::Shape { .. }
        | Error::UnknownName { .. } => marine_err(format!("{prefix}: {e}")),
        _ => core_err(e),
    }
}

fn flat(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    Ok(array(obj, name)?.1)
}

fn rows<'py>(
    py: Python<'py>,
    data: Vec<f64>,
    n: usize,
    m: usize,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    PyArray1::from_vec(py, data).reshape(vec![n, m])
}

fn coefficient_rows<'py, M: WindCoefficientModel<f64>>(
    py: Python<'py>,
    model: &M,
    gamma: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let g = flat(gamma, "gamma_rw")?;
    let mut out = Vec::with_capacity(4 * g.len());
    for (i, &x) in g.iter().enumerate() {
        let c = model
            .coefficients(x)
            .map_err(|e| named(&format!("gamma_rw[{i}]"), e))?;
        out.extend_from_slice(&[c.cx, c.cy, c.ck, c.cn]);
    }
    rows(py, out, g.len(), 4)
}

/// Relative wind `[V_rw, γ_rw, u_rw, v_rw]` per row for equal-length `u, v, psi` (m/s, m/s,
/// rad) in a wind of speed `V_w` (m/s) blowing towards `β_w` (rad).
#[pyfunction]
fn wind_relative<'py>(
    py: Python<'py>,
    u: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    psi: &Bound<'py, PyAny>,
    wind_speed: RealArg,
    wind_direction: RealArg,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let (u, v, p) = (flat(u, "u")?, flat(v, "v")?, flat(psi, "psi")?);
    if u.len() != v.len() || u.len() != p.len() {
        return Err(marine_err(
            "u, v and psi must have the same number of elements",
        ));
    }
    let (vw, bw) = (
        wind_speed.get("wind_speed")?,
        wind_direction.get("wind_direction")?,
    );
    let mut out = Vec::with_capacity(4 * u.len());
    for i in 0..u.len() {
        let r =
            wd::relative_wind(u[i], v[i], p[i], vw, bw).map_err(|e| named(&format!("[{i}]"), e))?;
        out.extend_from_slice(&[r.speed, r.angle, r.u, r.v]);
    }
    rows(py, out, u.len(), 4)
}

/// Isherwood's `[C_X, C_Y, C_K, C_N]` per angle; `params = [Loa, B, ALw, AFw, A_SS, S, C, M]`.
#[pyfunction]
fn wind_isherwood_coefficients<'py>(
    py: Python<'py>,
    gamma_rw: &Bound<'py, PyAny>,
    params: [f64; 8],
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let p = params;
    let m = Isherwood::new(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7])
        .map_err(|e| named("parameters", e))?;
    coefficient_rows(py, &m, gamma_rw)
}

pub(crate) fn ship_type(ship: &Bound<'_, PyAny>) -> PyResult<ShipType> {
    if let Ok(s) = ship.extract::<String>() {
        return ShipType::from_name(&s).map_err(|e| named("ship_type", e));
    }
    let n: i64 = ship
        .extract()
        .map_err(|_| marine_err("ship_type: a name or an MSS vessel_no 1..17"))?;
    ShipType::from_mss(n).map_err(|e| named("ship_type", e))
}

/// Blendermann's `[C_X, C_Y, C_K, C_N]` per angle; `params = [AFw, ALw, s_H, s_L, Loa]`.
#[pyfunction]
fn wind_blendermann_coefficients<'py>(
    py: Python<'py>,
    gamma_rw: &Bound<'py, PyAny>,
    ship_type_: &Bound<'py, PyAny>,
    params: [f64; 5],
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let p = params;
    let m = Blendermann::new(ship_type(ship_type_)?, p[0], p[1], p[2], p[3], p[4])
        .map_err(|e| named("parameters", e))?;
    coefficient_rows(py, &m, gamma_rw)
}

/// Blendermann's parameters `[CD_t, CD_l_AF_bow, CD_l_AF_stern, delta, kappa]` of a ship type.
#[pyfunction]
fn wind_blendermann_parameters(ship_type_: &Bound<'_, PyAny>) -> PyResult<[f64; 5]> {
    let p = ship_type(ship_type_)?.parameters();
    Ok([p.cd_t, p.cd_l_af_bow, p.cd_l_af_stern, p.delta, p.kappa])
}

/// A user table's `[C_X, C_Y, C_K, C_N]` at the angles `gamma_rw`.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn wind_table_coefficients<'py>(
    py: Python<'py>,
    angles: &Bound<'py, PyAny>,
    cx: &Bound<'py, PyAny>,
    cy: &Bound<'py, PyAny>,
    ck: &Bound<'py, PyAny>,
    cn: &Bound<'py, PyAny>,
    mirrored: bool,
    gamma_rw: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let a = flat(angles, "angles")?;
    let cols = [
        flat(cx, "cx")?,
        flat(cy, "cy")?,
        flat(ck, "ck")?,
        flat(cn, "cn")?,
    ];
    let areas = WindAreas::new(1.0, 1.0, 1.0, 0.0).map_err(core_err)?;
    let sym = if mirrored {
        TableSymmetry::Mirrored
    } else {
        TableSymmetry::Periodic
    };
    let t = CoefficientTable::new(&a, &cols[0], &cols[1], &cols[2], &cols[3], areas, sym)
        .map_err(|e| named("table", e))?;
    coefficient_rows(py, &t, gamma_rw)
}

/// The loads `[X, Y, Z, K, M, N]` per row from coefficients `(n, 4)` and speeds `(n,)`;
/// `areas = [AFw, ALw, Loa, H]`.
#[pyfunction]
fn wind_load<'py>(
    py: Python<'py>,
    coefficients: &Bound<'py, PyAny>,
    speed: &Bound<'py, PyAny>,
    areas: [f64; 4],
    air_density: RealArg,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let c = flat(coefficients, "coefficients")?;
    let v = flat(speed, "V_rw")?;
    if c.len() != 4 * v.len() {
        return Err(marine_err(format!(
            "coefficients must have shape ({}, 4) for {} speeds",
            v.len(),
            v.len()
        )));
    }
    let a =
        WindAreas::new(areas[0], areas[1], areas[2], areas[3]).map_err(|e| named("areas", e))?;
    let rho = air_density.get("rho_a")?;
    if rho <= 0.0 {
        return Err(marine_err(format!("rho_a must be > 0 kg/m^3, got {rho}")));
    }
    let mut out = Vec::with_capacity(6 * v.len());
    for (i, &s) in v.iter().enumerate() {
        if !(s.is_finite() && s >= 0.0) {
            return Err(marine_err(format!(
                "V_rw[{i}] must be finite and >= 0 m/s, got {s}"
            )));
        }
        let k = WindCoefficients {
            cx: c[4 * i],
            cy: c[4 * i + 1],
            ck: c[4 * i + 2],
            cn: c[4 * i + 3],
        };
        if ![k.cx, k.cy, k.ck, k.cn].iter().all(|x| x.is_finite()) {
            return Err(marine_err(format!("coefficients[{i}] must be finite")));
        }
        out.extend_from_slice(wd::wind_load(&k, s, &a, rho).as_slice());
    }
    rows(py, out, v.len(), 6)
}

fn map<'py>(
    py: Python<'py>,
    obj: &Bound<'py, PyAny>,
    name: &str,
    f: impl Fn(f64) -> marine_core::Result<f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let x = flat(obj, name)?;
    let mut out = Vec::with_capacity(x.len());
    for (i, &v) in x.iter().enumerate() {
        out.push(f(v).map_err(|e| named(&format!("{name}[{i}]"), e))?);
    }
    Ok(PyArray1::from_vec(py, out))
}

/// A mean-wind profile `U(z)` (m/s) at the heights `z` (m): `kind` is `"power"`
/// (`a` = U_ref, `b` = z_ref, `c` = alpha), `"log"` (`c` = z0), `"froya"` (`a` = U0, `c` =
/// averaging time in s), `"froya_intensity"` (`a` = U0).
#[pyfunction]
fn wind_profile<'py>(
    py: Python<'py>,
    kind: &str,
    a: f64,
    b: f64,
    c: f64,
    z: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    match kind {
        "power" => map(py, z, "z", |z| profile::power_law(a, b, z, c)),
        "log" => map(py, z, "z", |z| profile::logarithmic(a, b, z, c)),
        "froya" => map(py, z, "z", |z| profile::froya(a, z, c)),
        "froya_intensity" => map(py, z, "z", |z| profile::froya_turbulence_intensity(a, z)),
        _ => Err(marine_err(format!("unknown profile kind {kind:?}"))),
    }
}

pub(crate) fn spectrum(kind: &str, a: f64, b: f64) -> PyResult<GustSpectrum> {
    match kind {
        "harris" => GustSpectrum::harris(a, b).map_err(|e| named("spectrum", e)),
        "froya" => GustSpectrum::froya(a, b).map_err(|e| named("spectrum", e)),
        _ => Err(marine_err(format!(
            "spectrum must be \"harris\" or \"froya\", got {kind:?}"
        ))),
    }
}

/// A gust spectrum `S(f)` (m²/s) at the frequencies `f` (Hz): `"harris"` (U10, kappa) or
/// `"froya"` (U0, z).
#[pyfunction]
fn gust_spectrum_density<'py>(
    py: Python<'py>,
    kind: &str,
    a: f64,
    b: f64,
    f: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let s = spectrum(kind, a, b)?;
    map(py, f, "f", |f| s.density(f))
}

/// The closed-form variance `∫ S df` (m²/s²) of a gust spectrum.
#[pyfunction]
fn gust_spectrum_variance(kind: &str, a: f64, b: f64) -> PyResult<f64> {
    Ok(spectrum(kind, a, b)?.variance())
}

/// A seeded gust realisation: `(u_g(t), amplitudes, omegas, phases)`.
#[pyfunction]
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
fn gust_realisation<'py>(
    py: Python<'py>,
    kind: &str,
    a: f64,
    b: f64,
    f_min: f64,
    f_max: f64,
    n: usize,
    seed: u64,
    t: &Bound<'py, PyAny>,
) -> PyResult<(
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
)> {
    let s = spectrum(kind, a, b)?;
    if n == 0 || n > 1_000_000 {
        return Err(marine_err(format!("n must be in 1..=1000000, got {n}")));
    }
    let mut h = vec![Harmonic::default(); n];
    gust::harmonics(&s, f_min, f_max, &mut Rng::new(seed), &mut h)
        .map_err(|e| named("frequencies", e))?;
    let tt = flat(t, "t")?;
    if let Some(i) = tt.iter().position(|x| !x.is_finite()) {
        return Err(marine_err(format!("t[{i}] must be finite")));
    }
    let u: Vec<f64> = tt.iter().map(|&t| gust::gust_speed(&h, t)).collect();
    Ok((
        PyArray1::from_vec(py, u),
        PyArray1::from_vec(py, h.iter().map(|x| x.amplitude).collect()),
        PyArray1::from_vec(py, h.iter().map(|x| x.omega).collect()),
        PyArray1::from_vec(py, h.iter().map(|x| x.phase).collect()),
    ))
}

/// Registers the wind functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(wind_relative, m)?)?;
    m.add_function(wrap_pyfunction!(wind_isherwood_coefficients, m)?)?;
    m.add_function(wrap_pyfunction!(wind_blendermann_coefficients, m)?)?;
    m.add_function(wrap_pyfunction!(wind_blendermann_parameters, m)?)?;
    m.add_function(wrap_pyfunction!(wind_table_coefficients, m)?)?;
    m.add_function(wrap_pyfunction!(wind_load, m)?)?;
    m.add_function(wrap_pyfunction!(wind_profile, m)?)?;
    m.add_function(wrap_pyfunction!(gust_spectrum_density, m)?)?;
    m.add_function(wrap_pyfunction!(gust_spectrum_variance, m)?)?;
    m.add_function(wrap_pyfunction!(gust_realisation, m)?)?;
    m.add("AIR_DENSITY", wd::AIR_DENSITY)?;
    let names = (1..=17)
        .map(|n| ShipType::from_mss(n).map(|s| s.name()))
        .collect::<Result<Vec<_>, _>>()
        .map_err(core_err)?;
    m.add("WIND_SHIP_TYPES", names)?;
    m.add("MSS_AIR_DENSITY", wd::MSS_AIR_DENSITY)?;
    Ok(())
}

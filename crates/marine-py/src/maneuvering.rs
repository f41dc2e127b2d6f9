//! Bindings of `marine_core::maneuvering`: the trials on any bound model, and the IMO check.
//!
//! Only conversions. A model object (any class `Simulator` accepts) is erased to a `DynModel`
//! and padded to a fixed size (`MAX_NX` states, `MAX_NU` inputs, the extra components constant
//! zero) so that one monomorphic trial serves every model. The trial runs with the GIL released
//! and records every sample; the Python layer (`marine_dynamics.maneuvering`) wraps the result.

use marine_core::integrators::FixedStep;
use marine_core::maneuvering::{
    self as man, ImoInput, ReverseSpiralParams, ShipLayout, TrialConfig,
};
use marine_core::model::Model;
use marine_core::nalgebra::SVector;
use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{CountArg, IntoPy, RealArg, array, check_size, marine_err, shape_text};
use crate::model::Core;
use crate::models::{extract, rhs};

const MAX_NX: usize = 24;
const MAX_NU: usize = 8;

/// A model padded to `MAX_NX` states and `MAX_NU` inputs.
struct Padded {
    model: Core,
    nx: usize,
    nu: usize,
}

impl Model<f64, MAX_NX, MAX_NU> for Padded {
    fn derivative(
        &self,
        t: f64,
        x: &SVector<f64, MAX_NX>,
        u: &SVector<f64, MAX_NU>,
    ) -> marine_core::Result<SVector<f64, MAX_NX>> {
        let d = rhs(
            &self.model,
            t,
            &x.as_slice()[..self.nx],
            &u.as_slice()[..self.nu],
        )?;
        let mut out = SVector::<f64, MAX_NX>::zeros();
        out.as_mut_slice()[..self.nx].copy_from_slice(&d);
        Ok(out)
    }

    fn quaternion_index(&self) -> Option<usize> {
        self.model.quaternion_index()
    }
}

/// The recorded samples, flat.
struct Rec {
    nx: usize,
    nu: usize,
    t: Vec<f64>,
    x: Vec<f64>,
    u: Vec<f64>,
}

impl Rec {
    fn push(&mut self, t: f64, x: &SVector<f64, MAX_NX>, u: &SVector<f64, MAX_NU>) {
        self.t.push(t);
        self.x.extend_from_slice(&x.as_slice()[..self.nx]);
        self.u.extend_from_slice(&u.as_slice()[..self.nu]);
    }
}

type Series<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
);

fn series<'py>(py: Python<'py>, r: Rec) -> PyResult<Series<'py>> {
    let n = r.t.len();
    let x = Array2::from_shape_vec((n, r.nx), r.x).map_err(|e| marine_err(e.to_string()))?;
    let u = Array2::from_shape_vec((n, r.nu), r.u).map_err(|e| marine_err(e.to_string()))?;
    Ok((
        PyArray1::from_vec(py, r.t),
        PyArray2::from_owned_array(py, x),
        PyArray2::from_owned_array(py, u),
    ))
}

/// The model, the trial configuration, the padded initial state and an empty recorder.
struct Setup {
    model: Padded,
    cfg: TrialConfig<f64, MAX_NU>,
    x0: SVector<f64, MAX_NX>,
    rec: Rec,
}

fn padded<const N: usize>(
    obj: &Bound<'_, PyAny>,
    name: &str,
    n: usize,
) -> PyResult<SVector<f64, N>> {
    let (shape, data) = array(obj, name)?;
    if shape != [n] {
        return Err(marine_err(format!(
            "{name} must have shape ({n},), got {}",
            shape_text(&shape)
        )));
    }
    if let Some(i) = data.iter().position(|v| !v.is_finite()) {
        return Err(marine_err(format!(
            "{name} must be finite, got {} at index {i}",
            data[i]
        )));
    }
    let mut v = SVector::<f64, N>::zeros();
    v.as_mut_slice()[..n].copy_from_slice(&data);
    Ok(v)
}

#[allow(clippy::too_many_arguments)]
fn setup(
    model: &Bound<'_, PyAny>,
    x0: &Bound<'_, PyAny>,
    layout: Layout<'_>,
    length: f64,
    dt: f64,
    method: &str,
    base_input: Option<&Bound<'_, PyAny>>,
    duration: f64,
) -> PyResult<Setup> {
    // A heading model (Norrbin) runs in its maneuvering form [x, y, psi, u, v, r, delta].
    let (m, _) = extract(model, "maneuvering").or_else(|_| extract(model, "euler"))?;
    let (nx, nu) = (m.n_x(), m.n_u());
    if nx > MAX_NX || nu > MAX_NU {
        return Err(marine_err(format!(
            "the trials support models with at most {MAX_NX} states and {MAX_NU} inputs, got \
             {nx} and {nu}"
        )));
    }
    let x0 = padded::<MAX_NX>(x0, "x0", nx)?;
    let base = match base_input {
        Some(b) => padded::<MAX_NU>(b, "base_input", nu)?,
        None => SVector::zeros(),
    };
    let (x, y, psi, u, v, r, rudder, stbd) = layout;
    let (x, y, psi, u, v, r, rudder) = (
        x.get("layout x", usize::MAX)?,
        y.get("layout y", usize::MAX)?,
        psi.get("layout psi", usize::MAX)?,
        u.get("layout u", usize::MAX)?,
        v.get("layout v", usize::MAX)?,
        r.get("layout r", usize::MAX)?,
        rudder.get("layout rudder", usize::MAX)?,
    );
    for (name, i, n) in [
        ("layout x", x, nx),
        ("layout y", y, nx),
        ("layout psi", psi, nx),
        ("layout u", u, nx),
        ("layout v", v, nx),
        ("layout r", r, nx),
        ("layout rudder", rudder, nu),
    ] {
        if i >= n {
            return Err(marine_err(format!(
                "{name} must be an index below {n}, got {i}"
            )));
        }
    }
    let method = match FixedStep::from_name(method, 0).py()? {
        FixedStep::SemiImplicitEuler { .. } => {
            return Err(marine_err(
                "method must be \"euler\", \"heun\" or \"rk4\" for the trials",
            ));
        }
        m => m,
    };
    let cfg = TrialConfig {
        layout: ShipLayout {
            x,
            y,
            psi,
            u,
            v,
            r,
            rudder,
            positive_rudder_to_starboard: stbd,
        },
        length,
        dt,
        method,
        base_input: base,
    };
    cfg.validate(MAX_NX).py()?;
    let rec = recorder(nx, nu, dt, duration)?;
    Ok(Setup {
        model: Padded { model: m, nx, nu },
        cfg,
        x0,
        rec,
    })
}

/// An empty recorder with room for every sample of a trial of `duration` (s) at steps of `dt`,
/// allocated up front: a trial needs at least 2 steps (`dt = 1e308` is an error, not a
/// one-sample trial), and one whose record would exceed `MAX_ELEMENTS` numbers (`dt = 1e-6`
/// over minutes) raises `MemoryError` before it runs instead of growing until allocation fails.
fn recorder(nx: usize, nu: usize, dt: f64, duration: f64) -> PyResult<Rec> {
    if !(duration.is_finite() && duration >= 0.0) {
        return Err(marine_err(format!(
            "the trial duration must be finite and >= 0, got {duration} s"
        )));
    }
    let steps = duration / dt;
    if steps < 2.0 {
        return Err(marine_err(format!(
            "dt = {dt} s leaves fewer than 2 steps in the trial duration of {duration} s; \
             dt must be at most {} s",
            duration / 2.0
        )));
    }
    let samples = if steps < 1e18 {
        Some(steps.round() as usize + 8)
    } else {
        None
    };
    let per = 1 + nx + nu;
    let total = check_size("the trial record", samples.and_then(|n| n.checked_mul(per)))?;
    let samples = total / per;
    let oom = |_| pyo3::exceptions::PyMemoryError::new_err("cannot allocate the trial record");
    let mut rec = Rec {
        nx,
        nu,
        t: Vec::new(),
        x: Vec::new(),
        u: Vec::new(),
    };
    rec.t.try_reserve_exact(samples).map_err(oom)?;
    rec.x.try_reserve_exact(samples * nx).map_err(oom)?;
    rec.u.try_reserve_exact(samples * nu).map_err(oom)?;
    Ok(rec)
}

/// `(x, y, psi, u, v, r, rudder, positive_rudder_to_starboard)`: indices as counts (a negative
/// or huge index is a `MarineError` naming the entry, not an `OverflowError`).
type Layout<'py> = (
    CountArg<'py>,
    CountArg<'py>,
    CountArg<'py>,
    CountArg<'py>,
    CountArg<'py>,
    CountArg<'py>,
    CountArg<'py>,
    bool,
);

/// Turning circle; returns `(metrics, t, x, u)`.
#[pyfunction]
#[pyo3(signature = (model, x0, layout, length, dt, method, base_input, rudder, t_execute, t_final))]
#[allow(clippy::too_many_arguments)]
fn trial_turning_circle<'py>(
    py: Python<'py>,
    model: &Bound<'py, PyAny>,
    x0: &Bound<'py, PyAny>,
    layout: Layout<'py>,
    length: RealArg,
    dt: RealArg,
    method: &str,
    base_input: Option<&Bound<'py, PyAny>>,
    rudder: RealArg,
    t_execute: RealArg,
    t_final: RealArg,
) -> PyResult<(Bound<'py, PyDict>, Series<'py>)> {
    let length = length.get_any("length")?;
    let dt = dt.get_any("dt")?;
    let rudder = rudder.get_any("rudder")?;
    let t_execute = t_execute.get_any("t_execute")?;
    let t_final = t_final.get_any("t_final")?;
    let mut s = setup(model, x0, layout, length, dt, method, base_input, t_final)?;
    let res = py.detach(|| {
        man::turning_circle(
            &s.model,
            &s.cfg,
            &s.x0,
            rudder,
            t_execute,
            t_final,
            |t, x, u| s.rec.push(t, x, u),
        )
    });
    let r = res.py()?;
    let d = PyDict::new(py);
    d.set_item("direction", r.direction)?;
    d.set_item("approach_speed", r.approach_speed)?;
    d.set_item("advance", r.advance)?;
    d.set_item("transfer", r.transfer)?;
    d.set_item("tactical_diameter", r.tactical_diameter)?;
    d.set_item("time_to_10", r.time_to_10)?;
    d.set_item("time_to_90", r.time_to_90)?;
    d.set_item("time_to_180", r.time_to_180)?;
    d.set_item("distance_to_10", r.distance_to_10)?;
    d.set_item("advance_to_10", r.advance_to_10)?;
    d.set_item("max_advance", r.max_advance)?;
    d.set_item("max_transfer", r.max_transfer)?;
    d.set_item("final_speed", r.final_speed)?;
    d.set_item("final_yaw_rate", r.final_yaw_rate)?;
    d.set_item("final_drift_angle", r.final_drift_angle)?;
    d.set_item("steady_turning_radius", r.steady_turning_radius)?;
    d.set_item("speed_loss", r.speed_loss)?;
    d.set_item("heading_change", r.heading_change)?;
    Ok((d, series(py, s.rec)?))
}

/// Zig-zag; returns `(metrics, t, x, u)`.
#[pyfunction]
#[pyo3(signature = (model, x0, layout, length, dt, method, base_input, rudder, heading, t_execute, t_final))]
#[allow(clippy::too_many_arguments)]
fn trial_zigzag<'py>(
    py: Python<'py>,
    model: &Bound<'py, PyAny>,
    x0: &Bound<'py, PyAny>,
    layout: Layout<'py>,
    length: RealArg,
    dt: RealArg,
    method: &str,
    base_input: Option<&Bound<'py, PyAny>>,
    rudder: RealArg,
    heading: RealArg,
    t_execute: RealArg,
    t_final: RealArg,
) -> PyResult<(Bound<'py, PyDict>, Series<'py>)> {
    let length = length.get_any("length")?;
    let dt = dt.get_any("dt")?;
    let rudder = rudder.get_any("rudder")?;
    let heading = heading.get_any("heading")?;
    let t_execute = t_execute.get_any("t_execute")?;
    let t_final = t_final.get_any("t_final")?;
    let mut s = setup(model, x0, layout, length, dt, method, base_input, t_final)?;
    let res = py.detach(|| {
        man::zigzag(
            &s.model,
            &s.cfg,
            &s.x0,
            rudder,
            heading,
            t_execute,
            t_final,
            |t, x, u| s.rec.push(t, x, u),
        )
    });
    let z = res.py()?;
    let d = PyDict::new(py);
    d.set_item("rudder", z.rudder)?;
    d.set_item("heading", z.heading)?;
    d.set_item("direction", z.direction)?;
    d.set_item("approach_speed", z.approach_speed)?;
    d.set_item("reversal_times", z.reversal_times[..z.reversals].to_vec())?;
    d.set_item("overshoots", z.overshoot_angles().to_vec())?;
    d.set_item(
        "overshoot_times",
        z.overshoot_times[..z.overshoot_count].to_vec(),
    )?;
    d.set_item("first_overshoot", z.first_overshoot())?;
    d.set_item("second_overshoot", z.second_overshoot())?;
    d.set_item("initial_turning_time", z.initial_turning_time())?;
    d.set_item("period", z.period())?;
    Ok((d, series(py, s.rec)?))
}

/// Pull-out; returns `(metrics, t, x, u)`.
#[pyfunction]
#[pyo3(signature = (model, x0, layout, length, dt, method, base_input, rudder, t_release, t_final))]
#[allow(clippy::too_many_arguments)]
fn trial_pullout<'py>(
    py: Python<'py>,
    model: &Bound<'py, PyAny>,
    x0: &Bound<'py, PyAny>,
    layout: Layout<'py>,
    length: RealArg,
    dt: RealArg,
    method: &str,
    base_input: Option<&Bound<'py, PyAny>>,
    rudder: RealArg,
    t_release: RealArg,
    t_final: RealArg,
) -> PyResult<(Bound<'py, PyDict>, Series<'py>)> {
    let length = length.get_any("length")?;
    let dt = dt.get_any("dt")?;
    let rudder = rudder.get_any("rudder")?;
    let t_release = t_release.get_any("t_release")?;
    let t_final = t_final.get_any("t_final")?;
    let mut s = setup(model, x0, layout, length, dt, method, base_input, t_final)?;
    let res = py.detach(|| {
        man::pullout(
            &s.model,
            &s.cfg,
            &s.x0,
            rudder,
            t_release,
            t_final,
            |t, x, u| s.rec.push(t, x, u),
        )
    });
    let p = res.py()?;
    let d = PyDict::new(py);
    d.set_item("release_yaw_rate", p.release_yaw_rate)?;
    d.set_item("final_yaw_rate", p.final_yaw_rate)?;
    d.set_item("half_time", p.half_time)?;
    Ok((d, series(py, s.rec)?))
}

fn floats(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    let (shape, data) = array(obj, name)?;
    if shape.len() != 1 || shape[0] == 0 {
        return Err(marine_err(format!(
            "{name} must have shape (n,) with n >= 1, got {}",
            shape_text(&shape)
        )));
    }
    Ok(data)
}

/// Direct spiral; returns `(yaw_rates, t, x, u)`.
#[pyfunction]
#[pyo3(signature = (model, x0, layout, length, dt, method, base_input, rudders, t_hold, t_average))]
#[allow(clippy::too_many_arguments)]
fn trial_spiral<'py>(
    py: Python<'py>,
    model: &Bound<'py, PyAny>,
    x0: &Bound<'py, PyAny>,
    layout: Layout<'py>,
    length: RealArg,
    dt: RealArg,
    method: &str,
    base_input: Option<&Bound<'py, PyAny>>,
    rudders: &Bound<'py, PyAny>,
    t_hold: RealArg,
    t_average: RealArg,
) -> PyResult<(Bound<'py, PyArray1<f64>>, Series<'py>)> {
    let length = length.get_any("length")?;
    let dt = dt.get_any("dt")?;
    let t_hold = t_hold.get_any("t_hold")?;
    let t_average = t_average.get_any("t_average")?;
    let d = floats(rudders, "rudders")?;
    let duration = d.len() as f64 * t_hold;
    let mut s = setup(model, x0, layout, length, dt, method, base_input, duration)?;
    let mut r = vec![0.0; d.len()];
    let res = py.detach(|| {
        man::spiral(
            &s.model,
            &s.cfg,
            &s.x0,
            &d,
            t_hold,
            t_average,
            &mut r,
            |t, x, u| s.rec.push(t, x, u),
        )
    });
    res.py()?;
    Ok((PyArray1::from_vec(py, r), series(py, s.rec)?))
}

/// Rudders, measured yaw rates and the series of a reverse spiral.
type ReverseSpiralOut<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Series<'py>,
);

/// Reverse spiral; returns `(rudders, measured_yaw_rates, t, x, u)`.
#[pyfunction]
#[pyo3(signature = (model, x0, layout, length, dt, method, base_input, yaw_rates, kp, ki, rudder_limit, t_hold, t_average))]
#[allow(clippy::too_many_arguments)]
fn trial_reverse_spiral<'py>(
    py: Python<'py>,
    model: &Bound<'py, PyAny>,
    x0: &Bound<'py, PyAny>,
    layout: Layout<'py>,
    length: RealArg,
    dt: RealArg,
    method: &str,
    base_input: Option<&Bound<'py, PyAny>>,
    yaw_rates: &Bound<'py, PyAny>,
    kp: RealArg,
    ki: RealArg,
    rudder_limit: RealArg,
    t_hold: RealArg,
    t_average: RealArg,
) -> PyResult<ReverseSpiralOut<'py>> {
    let length = length.get_any("length")?;
    let dt = dt.get_any("dt")?;
    let kp = kp.get_any("kp")?;
    let ki = ki.get_any("ki")?;
    let rudder_limit = rudder_limit.get_any("rudder_limit")?;
    let t_hold = t_hold.get_any("t_hold")?;
    let t_average = t_average.get_any("t_average")?;
    let rd = floats(yaw_rates, "yaw_rates")?;
    let duration = rd.len() as f64 * t_hold;
    let mut s = setup(model, x0, layout, length, dt, method, base_input, duration)?;
    let (mut dl, mut rm) = (vec![0.0; rd.len()], vec![0.0; rd.len()]);
    let params = ReverseSpiralParams {
        kp,
        ki,
        rudder_limit,
        t_hold,
        t_average,
    };
    let res = py.detach(|| {
        man::reverse_spiral(
            &s.model,
            &s.cfg,
            &s.x0,
            &rd,
            &params,
            &mut dl,
            &mut rm,
            |t, x, u| s.rec.push(t, x, u),
        )
    });
    res.py()?;
    Ok((
        PyArray1::from_vec(py, dl),
        PyArray1::from_vec(py, rm),
        series(py, s.rec)?,
    ))
}

/// Stopping; returns `(metrics, t, x, u)`.
#[pyfunction]
#[pyo3(signature = (model, x0, layout, length, dt, method, base_input, astern, t_execute, t_final, stop_speed))]
#[allow(clippy::too_many_arguments)]
fn trial_stopping<'py>(
    py: Python<'py>,
    model: &Bound<'py, PyAny>,
    x0: &Bound<'py, PyAny>,
    layout: Layout<'py>,
    length: RealArg,
    dt: RealArg,
    method: &str,
    base_input: Option<&Bound<'py, PyAny>>,
    astern: &Bound<'py, PyAny>,
    t_execute: RealArg,
    t_final: RealArg,
    stop_speed: RealArg,
) -> PyResult<(Bound<'py, PyDict>, Series<'py>)> {
    let length = length.get_any("length")?;
    let dt = dt.get_any("dt")?;
    let t_execute = t_execute.get_any("t_execute")?;
    let t_final = t_final.get_any("t_final")?;
    let stop_speed = stop_speed.get_any("stop_speed")?;
    let mut s = setup(model, x0, layout, length, dt, method, base_input, t_final)?;
    let a = padded::<MAX_NU>(astern, "astern", s.rec.nu)?;
    let res = py.detach(|| {
        man::stopping(
            &s.model,
            &s.cfg,
            &s.x0,
            &a,
            t_execute,
            t_final,
            stop_speed,
            |t, x, u| s.rec.push(t, x, u),
        )
    });
    let r = res.py()?;
    let d = PyDict::new(py);
    d.set_item("stopped", r.stopped)?;
    d.set_item("track_reach", r.track_reach)?;
    d.set_item("head_reach", r.head_reach)?;
    d.set_item("lateral_deviation", r.lateral_deviation)?;
    d.set_item("time_to_stop", r.time_to_stop)?;
    d.set_item("approach_speed", r.approach_speed)?;
    Ok((d, series(py, s.rec)?))
}

/// IMO MSC.137(76) §5.3; returns `{name: (value, limit, pass) | None, ..., "l_over_v", "passes"}`.
#[pyfunction]
#[pyo3(signature = (
    length, speed, advance = None, tactical_diameter = None, initial_turning_distance = None,
    zigzag10_first = None, zigzag10_second = None, zigzag20_first = None,
    stopping_track_reach = None, stopping_lengths = RealArg::val(15.0)
),
    text_signature = "(length, speed, advance=None, tactical_diameter=None, initial_turning_distance=None, zigzag10_first=None, zigzag10_second=None, zigzag20_first=None, stopping_track_reach=None, stopping_lengths=15.0)"
)]
#[allow(clippy::too_many_arguments)]
fn imo_check<'py>(
    py: Python<'py>,
    length: RealArg,
    speed: RealArg,
    advance: Option<RealArg>,
    tactical_diameter: Option<RealArg>,
    initial_turning_distance: Option<RealArg>,
    zigzag10_first: Option<RealArg>,
    zigzag10_second: Option<RealArg>,
    zigzag20_first: Option<RealArg>,
    stopping_track_reach: Option<RealArg>,
    stopping_lengths: RealArg,
) -> PyResult<Bound<'py, PyDict>> {
    let length = length.get_any("length")?;
    let speed = speed.get_any("speed")?;
    let advance = advance.map(|a| a.get_any("advance")).transpose()?;
    let tactical_diameter = tactical_diameter
        .map(|a| a.get_any("tactical_diameter"))
        .transpose()?;
    let initial_turning_distance = initial_turning_distance
        .map(|a| a.get_any("initial_turning_distance"))
        .transpose()?;
    let zigzag10_first = zigzag10_first
        .map(|a| a.get_any("zigzag10_first"))
        .transpose()?;
    let zigzag10_second = zigzag10_second
        .map(|a| a.get_any("zigzag10_second"))
        .transpose()?;
    let zigzag20_first = zigzag20_first
        .map(|a| a.get_any("zigzag20_first"))
        .transpose()?;
    let stopping_track_reach = stopping_track_reach
        .map(|a| a.get_any("stopping_track_reach"))
        .transpose()?;
    let stopping_lengths = stopping_lengths.get_any("stopping_lengths")?;
    let input = ImoInput {
        length,
        speed,
        advance,
        tactical_diameter,
        initial_turning_distance,
        zigzag10_first,
        zigzag10_second,
        zigzag20_first,
        stopping_track_reach,
        stopping_lengths,
    };
    let r = man::imo_check(&input).py()?;
    let d = PyDict::new(py);
    d.set_item("l_over_v", r.l_over_v)?;
    for (name, c) in r.criteria() {
        d.set_item(name, c.map(|c| (c.value, c.limit, c.pass)))?;
    }
    d.set_item("passes", r.passes())?;
    Ok(d)
}

/// The 10°/10° zig-zag overshoot limits `(first, second)` (rad) for `L/V` (s).
#[pyfunction]
fn imo_zigzag10_limits(l_over_v: RealArg) -> PyResult<(f64, f64)> {
    let l_over_v = l_over_v.get_any("l_over_v")?;
    if !l_over_v.is_finite() || l_over_v <= 0.0 {
        return Err(marine_err(format!(
            "l_over_v must be finite and > 0, got {l_over_v}"
        )));
    }
    Ok(man::zigzag10_limits(l_over_v))
}

/// Registers the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(trial_turning_circle, m)?)?;
    m.add_function(wrap_pyfunction!(trial_zigzag, m)?)?;
    m.add_function(wrap_pyfunction!(trial_pullout, m)?)?;
    m.add_function(wrap_pyfunction!(trial_spiral, m)?)?;
    m.add_function(wrap_pyfunction!(trial_reverse_spiral, m)?)?;
    m.add_function(wrap_pyfunction!(trial_stopping, m)?)?;
    m.add_function(wrap_pyfunction!(imo_check, m)?)?;
    m.add_function(wrap_pyfunction!(imo_zigzag10_limits, m)?)?;
    Ok(())
}

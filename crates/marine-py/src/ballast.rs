//! Bindings of `marine_core::ballast` (pretrimming and ballast feedback control).
//!
//! Only conversions. The core is generic over the number of tanks `N` and pumps `M` (fixed-size
//! matrices); these functions dispatch on the array shapes for `2 ≤ N ≤ 8` tanks and
//! `1 ≤ M ≤ 6` pumps.

use marine_core::ballast::{
    BallastController, BallastState, BallastStatus, BallastSystem, BallastTank, Pump,
};
use marine_core::nalgebra::{DMatrix, Matrix3, SMatrix, SVector, Vector3};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::convert::{CountArg, IntoPy, RealArg, array, marine_err, matrix, shape_text, vector};
use crate::hydrostatics::environment;

/// An `(n, k)` array as a dynamic matrix (row-major input), finite.
fn table(obj: &Bound<'_, PyAny>, name: &str, cols: usize) -> PyResult<DMatrix<f64>> {
    let (shape, data) = array(obj, name)?;
    if shape.len() != 2 || shape[1] != cols {
        return Err(marine_err(format!(
            "{name} must have shape (n, {cols}), got {}",
            shape_text(&shape)
        )));
    }
    if data.iter().any(|v| !v.is_finite()) {
        return Err(marine_err(format!("{name} must be finite")));
    }
    Ok(DMatrix::from_row_slice(shape[0], cols, &data))
}

fn column(obj: &Bound<'_, PyAny>, name: &str, n: usize) -> PyResult<Vec<f64>> {
    let d = crate::convert::dvector(obj, name)?;
    if d.len() != n {
        return Err(marine_err(format!(
            "{name} must have shape ({n},), got ({},)",
            d.len()
        )));
    }
    Ok(d.as_slice().to_vec())
}

fn tanks<const N: usize>(
    positions: &DMatrix<f64>,
    areas: &[f64],
    max_volumes: &[f64],
) -> PyResult<[BallastTank<f64>; N]> {
    let mut out = [BallastTank::new(Vector3::zeros(), 1.0, 1.0).py()?; N];
    for (i, t) in out.iter_mut().enumerate() {
        *t = BallastTank::new(
            Vector3::new(positions[(i, 0)], positions[(i, 1)], positions[(i, 2)]),
            areas[i],
            max_volumes[i],
        )
        .py()?;
    }
    Ok(out)
}

macro_rules! by_tanks {
    ($n:expr, $body:ident, $($arg:expr),*) => {
        match $n {
            2 => $body::<2>($($arg),*),
            3 => $body::<3>($($arg),*),
            4 => $body::<4>($($arg),*),
            5 => $body::<5>($($arg),*),
            6 => $body::<6>($($arg),*),
            7 => $body::<7>($($arg),*),
            8 => $body::<8>($($arg),*),
            n => Err(marine_err(format!("the number of tanks must be 2 to 8, got {n}"))),
        }
    };
}

#[allow(clippy::too_many_arguments)]
fn pretrim_n<const N: usize>(
    positions: &DMatrix<f64>,
    areas: &[f64],
    max_volumes: &[f64],
    g_r: &Matrix3<f64>,
    eta_d: &Vector3<f64>,
    env: &marine_core::Environment<f64>,
) -> PyResult<(Vec<f64>, bool)> {
    let sys = BallastSystem::new(tanks::<N>(positions, areas, max_volumes)?, env).py()?;
    let p = sys.pretrim(g_r, eta_d).py()?;
    Ok((p.volumes.as_slice().to_vec(), p.within_limits))
}

/// `(V, within_limits)`: the tank volumes that trim to `eta_d = [z, φ, θ]`, `V = H⁺ G_r η_d`.
#[pyfunction]
#[pyo3(signature = (positions, areas, max_volumes, g_r, eta_d, water_density = None, gravity = None))]
#[allow(clippy::too_many_arguments)]
pub fn ballast_pretrim<'py>(
    py: Python<'py>,
    positions: &Bound<'py, PyAny>,
    areas: &Bound<'py, PyAny>,
    max_volumes: &Bound<'py, PyAny>,
    g_r: &Bound<'py, PyAny>,
    eta_d: &Bound<'py, PyAny>,
    water_density: Option<RealArg>,
    gravity: Option<RealArg>,
) -> PyResult<(Bound<'py, PyArray1<f64>>, bool)> {
    let water_density = RealArg::opt(water_density, "water_density")?;
    let gravity = RealArg::opt(gravity, "gravity")?;
    let env = environment(water_density, gravity, None)?;
    let pos = table(positions, "positions", 3)?;
    let n = pos.nrows();
    let a = column(areas, "areas", n)?;
    let v = column(max_volumes, "max_volumes", n)?;
    let g: Matrix3<f64> = matrix(g_r, "g_r")?;
    let e: Vector3<f64> = vector(eta_d, "eta_d")?;
    let (vol, ok) = by_tanks!(n, pretrim_n, &pos, &a, &v, &g, &e, &env)?;
    Ok((PyArray1::from_vec(py, vol), ok))
}

/// `g_o = ρ g [0, 0, Σ V, Σ y V, −Σ x V, 0]` for tanks at `positions` holding `volumes`.
#[pyfunction]
#[pyo3(signature = (positions, volumes, water_density = None, gravity = None))]
pub fn ballast_force<'py>(
    py: Python<'py>,
    positions: &Bound<'py, PyAny>,
    volumes: &Bound<'py, PyAny>,
    water_density: Option<RealArg>,
    gravity: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let water_density = RealArg::opt(water_density, "water_density")?;
    let gravity = RealArg::opt(gravity, "gravity")?;
    let env = environment(water_density, gravity, None)?;
    let pos = table(positions, "positions", 3)?;
    let n = pos.nrows();
    let vol = column(volumes, "volumes", n)?;
    fn force<const N: usize>(
        pos: &DMatrix<f64>,
        vol: &[f64],
        env: &marine_core::Environment<f64>,
    ) -> PyResult<Vec<f64>> {
        let ones = [1.0; N];
        let sys = BallastSystem::new(tanks::<N>(pos, &ones, &ones)?, env).py()?;
        Ok(sys
            .ballast_force(&SVector::<f64, N>::from_column_slice(vol))
            .as_slice()
            .to_vec())
    }
    let g = by_tanks!(n, force, &pos, &vol, &env)?;
    Ok(PyArray1::from_vec(py, g))
}

/// The arguments of one simulation, owned: the loop runs on a worker thread (see
/// [`ballast_simulate`]).
struct SimArgs {
    positions: DMatrix<f64>,
    areas: Vec<f64>,
    max_volumes: Vec<f64>,
    pumps: DMatrix<f64>,
    l: DMatrix<f64>,
    g_r: Matrix3<f64>,
    gains: Matrix3<f64>,
    volumes0: Vec<f64>,
    flows0: Vec<f64>,
    eta_d: Vector3<f64>,
    w_r: Vector3<f64>,
    dt: f64,
    steps: usize,
    tol: f64,
    env: marine_core::Environment<f64>,
}

/// The largest `steps` of one `ballast_simulate` call (10⁷ RK4 steps, up to about ten seconds
/// with 8 tanks and 6 pumps): a cap keeps a call from running for hours, and the loop runs on a
/// worker thread while the calling thread waits with the GIL released and answers Ctrl-C.
const MAX_STEPS: usize = 10_000_000;

/// Up to this many steps (well under a second) run on the calling thread with the GIL released;
/// longer runs go to a worker thread (see [`interruptible`]).
const SIGNAL_STEPS: usize = 100_000;

/// How long an interrupted call waits for its worker to stop (it polls `stop` every
/// [`marine_core::ballast::STOP_POLL_STEPS`] steps, a few milliseconds).
const STOP_WAIT: std::time::Duration = std::time::Duration::from_secs(2);

/// Runs `run` on a worker thread while this thread waits with the GIL released, checking for
/// signals every 50 ms. Ctrl-C sets `stop`, which the worker's loop polls
/// ([`BallastController::simulate_with`]), waits (at most [`STOP_WAIT`]) for the worker to end,
/// and raises `KeyboardInterrupt`: no abandoned loop keeps a core busy.
fn interruptible<T: Send + 'static>(
    py: Python<'_>,
    stop: Arc<AtomicBool>,
    run: impl FnOnce() -> PyResult<T> + Send + 'static,
) -> PyResult<T> {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::Builder::new()
        .name("ballast_simulate".into())
        .spawn(move || {
            let _ = tx.send(run());
        })
        .map_err(|e| marine_err(format!("ballast_simulate: cannot start a thread: {e}")))?;
    let mut rx = rx;
    loop {
        // The receiver is moved in and out (it is `Send`, not `Sync`).
        let (got, back) = py.detach(move || {
            let got = rx.recv_timeout(std::time::Duration::from_millis(50));
            (got, rx)
        });
        rx = back;
        match got {
            Ok(r) => return r,
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
                if let Err(e) = py.check_signals() {
                    stop.store(true, Ordering::Relaxed);
                    // The worker's result (the stopped run) is dropped.
                    py.detach(move || drop(rx.recv_timeout(STOP_WAIT)));
                    return Err(e);
                }
            }
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                return Err(marine_err("ballast_simulate: the simulation thread failed"));
            }
        }
    }
}

type SimOut = (Vec<f64>, Vec<f64>, [f64; 3], [f64; 3], &'static str);

fn simulate_nm<const N: usize, const M: usize>(a: &SimArgs, stop: &AtomicBool) -> PyResult<SimOut> {
    let sys =
        BallastSystem::new(tanks::<N>(&a.positions, &a.areas, &a.max_volumes)?, &a.env).py()?;
    let mut pumps = [Pump::new(1.0, 1.0, 1.0).py()?; M];
    for (j, p) in pumps.iter_mut().enumerate() {
        *p = Pump::new(a.pumps[(j, 0)], a.pumps[(j, 1)], a.pumps[(j, 2)]).py()?;
    }
    let l = SMatrix::<f64, N, M>::from_fn(|i, j| a.l[(i, j)]);
    let gains = [
        a.gains.row(0).transpose(),
        a.gains.row(1).transpose(),
        a.gains.row(2).transpose(),
    ];
    let c = BallastController::new(sys, pumps, l, a.g_r, gains).py()?;
    let state = BallastState {
        volumes: SVector::<f64, N>::from_column_slice(&a.volumes0),
        flows: SVector::<f64, M>::from_column_slice(&a.flows0),
        integral: Vector3::zeros(),
    };
    let r = c
        .simulate_with(&state, &a.eta_d, &a.w_r, a.dt, a.steps, a.tol, |_| {
            stop.load(Ordering::Relaxed)
        })
        .py()?;
    let status = match r.status {
        BallastStatus::Converged => "converged",
        BallastStatus::Unreachable => "unreachable",
        BallastStatus::PumpsSaturated => "pumps_saturated",
        BallastStatus::TankLimit => "tank_limit",
        BallastStatus::NotConverged => "not_converged",
    };
    Ok((
        r.state.volumes.as_slice().to_vec(),
        r.state.flows.as_slice().to_vec(),
        r.state.integral.into(),
        r.trim.into(),
        status,
    ))
}

macro_rules! by_pumps {
    ($n:literal, $m:expr, $a:expr, $stop:expr) => {
        match $m {
            1 => simulate_nm::<$n, 1>($a, $stop),
            2 => simulate_nm::<$n, 2>($a, $stop),
            3 => simulate_nm::<$n, 3>($a, $stop),
            4 => simulate_nm::<$n, 4>($a, $stop),
            5 => simulate_nm::<$n, 5>($a, $stop),
            6 => simulate_nm::<$n, 6>($a, $stop),
            m => Err(marine_err(format!(
                "the number of pumps must be 1 to 6, got {m}"
            ))),
        }
    };
}

/// Simulates the ballast feedback loop; returns a dict with `volumes`, `flows`, `integral`,
/// `trim` and `status`.
#[pyfunction]
#[pyo3(signature = (
    positions, areas, max_volumes, pumps, flow_matrix, g_r, gains, volumes0, eta_d,
    w_r = None, dt = RealArg::val(1.0), steps = CountArg::Value(1000), tol = RealArg::val(1e-6), flows0 = None, water_density = None,
    gravity = None
),
    text_signature = "(positions, areas, max_volumes, pumps, flow_matrix, g_r, gains, volumes0, eta_d, w_r=None, dt=1.0, steps=1000, tol=1e-06, flows0=None, water_density=None, gravity=None)"
)]
#[allow(clippy::too_many_arguments)]
pub fn ballast_simulate<'py>(
    py: Python<'py>,
    positions: &Bound<'py, PyAny>,
    areas: &Bound<'py, PyAny>,
    max_volumes: &Bound<'py, PyAny>,
    pumps: &Bound<'py, PyAny>,
    flow_matrix: &Bound<'py, PyAny>,
    g_r: &Bound<'py, PyAny>,
    gains: &Bound<'py, PyAny>,
    volumes0: &Bound<'py, PyAny>,
    eta_d: &Bound<'py, PyAny>,
    w_r: Option<&Bound<'py, PyAny>>,
    dt: RealArg,
    steps: CountArg<'py>,
    tol: RealArg,
    flows0: Option<&Bound<'py, PyAny>>,
    water_density: Option<RealArg>,
    gravity: Option<RealArg>,
) -> PyResult<Bound<'py, PyDict>> {
    let water_density = RealArg::opt(water_density, "water_density")?;
    let gravity = RealArg::opt(gravity, "gravity")?;
    let (dt, tol) = (dt.get("dt")?, tol.get("tol")?);
    let steps = steps.get("steps", MAX_STEPS)?;
    let env = environment(water_density, gravity, None)?;
    let pos = table(positions, "positions", 3)?;
    let n = pos.nrows();
    let pumps = table(pumps, "pumps", 3)?;
    let m = pumps.nrows();
    let (ls, ld) = array(flow_matrix, "flow_matrix")?;
    if ls != [n, m] {
        return Err(marine_err(format!(
            "flow_matrix must have shape ({n}, {m}), got {}",
            shape_text(&ls)
        )));
    }
    if let Some(i) = ld.iter().position(|v| !v.is_finite()) {
        return Err(marine_err(format!(
            "flow_matrix must be finite, got {} at flat index {i}",
            ld[i]
        )));
    }
    let l = DMatrix::from_row_slice(n, m, &ld);
    let areas = column(areas, "areas", n)?;
    let max_volumes = column(max_volumes, "max_volumes", n)?;
    let volumes0 = column(volumes0, "volumes0", n)?;
    let flows0 = match flows0 {
        Some(f) => column(f, "flows0", m)?,
        None => vec![0.0; m],
    };
    let w_r = match w_r {
        Some(w) => vector::<3>(w, "w_r")?,
        None => Vector3::zeros(),
    };
    let args = SimArgs {
        positions: pos,
        areas,
        max_volumes,
        pumps,
        l,
        g_r: matrix(g_r, "g_r")?,
        gains: matrix(gains, "gains")?,
        volumes0,
        flows0,
        eta_d: vector(eta_d, "eta_d")?,
        w_r,
        dt,
        steps,
        tol,
        env,
    };
    if !(2..=8).contains(&n) {
        return Err(marine_err(format!(
            "the number of tanks must be 2 to 8, got {n}"
        )));
    }
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    let run = move || match n {
        2 => by_pumps!(2, m, &args, &flag),
        3 => by_pumps!(3, m, &args, &flag),
        4 => by_pumps!(4, m, &args, &flag),
        5 => by_pumps!(5, m, &args, &flag),
        6 => by_pumps!(6, m, &args, &flag),
        7 => by_pumps!(7, m, &args, &flag),
        _ => by_pumps!(8, m, &args, &flag),
    };
    let r = if steps <= SIGNAL_STEPS {
        py.detach(run)?
    } else {
        interruptible(py, stop, run)?
    };
    let d = PyDict::new(py);
    d.set_item("volumes", PyArray1::from_vec(py, r.0))?;
    d.set_item("flows", PyArray1::from_vec(py, r.1))?;
    d.set_item("integral", PyArray1::from_slice(py, &r.2))?;
    d.set_item("trim", PyArray1::from_slice(py, &r.3))?;
    d.set_item("status", r.4)?;
    Ok(d)
}

/// Registers the functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(ballast_pretrim, m)?)?;
    m.add_function(wrap_pyfunction!(ballast_force, m)?)?;
    m.add_function(wrap_pyfunction!(ballast_simulate, m)?)?;
    Ok(())
}

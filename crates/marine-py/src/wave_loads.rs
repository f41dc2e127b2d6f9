//! Bindings of `marine_core::waves::loads` (Morison loads on members, Froude–Krylov loads on
//! simple hulls). Conversion only: the sea is an array of regular components
//! `[amplitude, omega, direction, phase]` (shape `(4,)` or `(n, 4)`), the time `t` a scalar or a
//! 1-D array with `eta`/`nu` of shape `(6,)` (held) or `(len(t), 6)` (one row per time); the
//! load is `(6,)` or `(len(t), 6)`. A core error is prefixed with the Python argument's name.

use marine_core::damping::{DragCoefficient, MorisonMember};
use marine_core::kinematics::pose::Pose;
use marine_core::nalgebra::{Vector3, Vector6};
use marine_core::waves::loads::{BoxHull, CylinderHull, Quadrature, SubmergedVolume, WaveMember};
use marine_core::waves::{RegularWave, WaveField, WaveKinematics};
use marine_core::{Environment, Error};
use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{PyArray2, PyArrayDyn};
use pyo3::prelude::*;

use crate::convert::{CountArg, RealArg, array, core_err, marine_err, shape_text, to_py2, vector};
use crate::hydrostatics::environment;

/// Maps a core error to `MarineError` prefixed by `prefix` (the Python argument).
fn named(prefix: &str, e: Error) -> PyErr {
    match &e {
        Error::NonFinite { .. } | Error::OutOfRange { .. } => marine_err(format!("{prefix}: {e}")),
        _ => core_err(e),
    }
}

/// A sum of regular waves.
struct Sea(Vec<RegularWave<f64>>);

impl WaveField for Sea {
    fn elevation(&self, t: f64, x: f64, y: f64) -> f64 {
        self.0.iter().map(|w| w.elevation(t, x, y)).sum()
    }
    fn kinematics(&self, t: f64, p: &Vector3<f64>) -> WaveKinematics {
        let mut k = WaveKinematics::zero();
        for w in &self.0 {
            let c = w.kinematics(t, p);
            k.elevation += c.elevation;
            k.velocity += c.velocity;
            k.acceleration += c.acceleration;
            k.dynamic_pressure += c.dynamic_pressure;
        }
        k
    }
}

fn sea(waves: &Bound<'_, PyAny>, depth: f64, g: f64) -> PyResult<Sea> {
    let (shape, data) = array(waves, "waves")?;
    let n = match shape.as_slice() {
        [4] => 1,
        [n, 4] => *n,
        _ => {
            return Err(marine_err(format!(
                "waves must have shape (4,) or (n, 4) ([amplitude, omega, direction, phase] \
                 per row), got {}",
                shape_text(&shape)
            )));
        }
    };
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let r = &data[4 * i..4 * i + 4];
        let w = RegularWave::new(r[0], r[1], r[2], r[3], depth, g).map_err(|e| {
            if shape.len() == 1 {
                named("waves", e)
            } else {
                named(&format!("waves[{i}]"), e)
            }
        })?;
        out.push(w);
    }
    Ok(Sea(out))
}

/// Times, poses and velocities, one per output row.
struct Series {
    times: Vec<f64>,
    poses: Vec<Pose<f64>>,
    nus: Vec<Vector6<f64>>,
    scalar: bool,
}

/// Rows of a `(6,)` (held) or `(n, 6)` argument.
fn rows6(obj: &Bound<'_, PyAny>, name: &str, n: usize) -> PyResult<Vec<Vector6<f64>>> {
    let (shape, data) = array(obj, name)?;
    let ok = shape == [6] || shape == [n, 6];
    if !ok {
        return Err(marine_err(format!(
            "{name} must have shape (6,) or (len(t), 6) = ({n}, 6), got {}",
            shape_text(&shape)
        )));
    }
    if let Some(i) = data.iter().position(|v| !v.is_finite()) {
        return Err(marine_err(format!(
            "{name} must be finite, got {} at index {i}",
            data[i]
        )));
    }
    Ok(if shape.len() == 1 {
        vec![Vector6::from_column_slice(&data); n]
    } else {
        data.chunks_exact(6)
            .map(Vector6::from_column_slice)
            .collect()
    })
}

fn series(
    t: &Bound<'_, PyAny>,
    eta: &Bound<'_, PyAny>,
    nu: Option<&Bound<'_, PyAny>>,
) -> PyResult<Series> {
    let (shape, times) = array(t, "t")?;
    if shape.len() > 1 {
        return Err(marine_err(format!(
            "t must be a scalar or 1-D, got shape {}",
            shape_text(&shape)
        )));
    }
    if let Some(i) = times.iter().position(|v| !v.is_finite()) {
        return Err(marine_err(format!(
            "t must be finite, got {} at index {i}",
            times[i]
        )));
    }
    let n = times.len();
    let poses = rows6(eta, "eta", n)?
        .iter()
        .map(|e| Pose::from_euler(e).map_err(|e| named("eta", e)))
        .collect::<PyResult<Vec<_>>>()?;
    let nus = match nu {
        Some(nu) => rows6(nu, "nu", n)?,
        None => vec![Vector6::zeros(); n],
    };
    Ok(Series {
        times,
        poses,
        nus,
        scalar: shape.is_empty(),
    })
}

fn output<'py>(
    py: Python<'py>,
    s: &Series,
    loads: Vec<Vector6<f64>>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    if let Some(i) = loads.iter().position(|l| l.iter().any(|v| !v.is_finite())) {
        return Err(marine_err(format!(
            "the load is not finite at t[{i}] (an input is too large)"
        )));
    }
    let shape: Vec<usize> = if s.scalar {
        vec![6]
    } else {
        vec![loads.len(), 6]
    };
    let flat: Vec<f64> = loads.iter().flat_map(|l| l.iter().copied()).collect();
    let arr = ArrayD::from_shape_vec(IxDyn(&shape), flat).map_err(|e| marine_err(e.to_string()))?;
    Ok(PyArrayDyn::from_owned_array(py, arr))
}

/// The environment of a load: ρ, g, ν, depth and a current `(speed, direction)`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn load_env(
    water_density: Option<RealArg>,
    gravity: Option<RealArg>,
    kinematic_viscosity: Option<RealArg>,
    depth: RealArg,
    current_speed: RealArg,
    current_direction: RealArg,
) -> PyResult<(Environment<f64>, f64)> {
    let mut env = environment(
        RealArg::opt(water_density, "water_density")?,
        RealArg::opt(gravity, "gravity")?,
        RealArg::opt(kinematic_viscosity, "kinematic_viscosity")?,
    )?;
    let depth = depth.get_any("depth")?;
    if depth.is_nan() || depth <= 0.0 {
        return Err(marine_err(format!(
            "depth must be > 0 m (or inf for deep water), got {depth}"
        )));
    }
    env.water_depth = depth;
    env.current.speed = current_speed.get("current_speed")?;
    env.current.direction = current_direction.get("current_direction")?;
    env.validate().map_err(|e| named("current", e))?;
    Ok((env, depth))
}

fn quadrature(order: &CountArg<'_>, segments: &CountArg<'_>) -> PyResult<Quadrature<f64>> {
    Quadrature::new(
        order.get("order", 1 << 20)?,
        segments.get("segments", 1 << 20)?,
    )
    .map_err(|e| match &e {
        Error::OutOfRange { name, .. } => named(name, e),
        _ => core_err(e),
    })
}

#[allow(clippy::too_many_arguments)]
pub(crate) fn wave_member(
    position: &Bound<'_, PyAny>,
    axis: &Bound<'_, PyAny>,
    diameter: RealArg,
    length: RealArg,
    drag_coefficient: Option<RealArg>,
    added_mass_coefficient: RealArg,
    order: &CountArg<'_>,
    segments: &CountArg<'_>,
) -> PyResult<WaveMember<f64>> {
    let cd = match RealArg::opt(drag_coefficient, "drag_coefficient")? {
        Some(c) => DragCoefficient::Constant(c),
        None => DragCoefficient::CircularCylinder,
    };
    let m = MorisonMember::new(
        vector(position, "position")?,
        vector(axis, "axis")?,
        diameter.get("diameter")?,
        length.get("length")?,
        cd,
    )
    .map_err(|e| match &e {
        Error::NonFinite { name } | Error::OutOfRange { name, .. } => named(name, e),
        _ => core_err(e),
    })?;
    Ok(
        WaveMember::new(m, added_mass_coefficient.get("added_mass_coefficient")?)
            .map_err(|e| named("added_mass_coefficient", e))?
            .with_quadrature(quadrature(order, segments)?),
    )
}

/// Morison load `[F; M]` (N, N·m in {b} about CO) on a member at the pose(s) `eta` with the
/// velocity `nu` at the time(s) `t` in a sea of regular components.
#[pyfunction]
#[pyo3(signature = (position, axis, diameter, length, drag_coefficient, added_mass_coefficient,
    order, segments, t, eta, nu, waves, depth = RealArg::val(f64::INFINITY), excess = false,
    water_density = None, gravity = None, kinematic_viscosity = None,
    current_speed = RealArg::val(0.0), current_direction = RealArg::val(0.0)))]
#[allow(clippy::too_many_arguments)]
pub fn wave_loads_morison<'py>(
    py: Python<'py>,
    position: &Bound<'py, PyAny>,
    axis: &Bound<'py, PyAny>,
    diameter: RealArg,
    length: RealArg,
    drag_coefficient: Option<RealArg>,
    added_mass_coefficient: RealArg,
    order: CountArg<'py>,
    segments: CountArg<'py>,
    t: &Bound<'py, PyAny>,
    eta: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
    waves: &Bound<'py, PyAny>,
    depth: RealArg,
    excess: bool,
    water_density: Option<RealArg>,
    gravity: Option<RealArg>,
    kinematic_viscosity: Option<RealArg>,
    current_speed: RealArg,
    current_direction: RealArg,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let member = wave_member(
        position,
        axis,
        diameter,
        length,
        drag_coefficient,
        added_mass_coefficient,
        &order,
        &segments,
    )?;
    let (env, depth) = load_env(
        water_density,
        gravity,
        kinematic_viscosity,
        depth,
        current_speed,
        current_direction,
    )?;
    let field = sea(waves, depth, env.gravity)?;
    let s = series(t, eta, Some(nu))?;
    let loads = py.detach(|| {
        (0..s.times.len())
            .map(|i| {
                let (p, r) = (&s.poses[i], s.poses[i].rotation());
                member.load_at(&field, s.times[i], &p.position, &r, &s.nus[i], &env, excess)
            })
            .collect::<Vec<_>>()
    });
    output(py, &s, loads)
}

/// The member's added mass (6×6, kg, kg·m, kg·m²) over its wetted part at the pose `eta`.
#[pyfunction]
#[pyo3(signature = (position, axis, diameter, length, added_mass_coefficient, order, segments,
    eta, water_density = None))]
#[allow(clippy::too_many_arguments)]
pub fn wave_loads_morison_added_mass<'py>(
    py: Python<'py>,
    position: &Bound<'py, PyAny>,
    axis: &Bound<'py, PyAny>,
    diameter: RealArg,
    length: RealArg,
    added_mass_coefficient: RealArg,
    order: CountArg<'py>,
    segments: CountArg<'py>,
    eta: &Bound<'py, PyAny>,
    water_density: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let member = wave_member(
        position,
        axis,
        diameter,
        length,
        None,
        added_mass_coefficient,
        &order,
        &segments,
    )?;
    let env = environment(RealArg::opt(water_density, "water_density")?, None, None)?;
    let pose = Pose::from_euler(&vector::<6>(eta, "eta")?).map_err(|e| named("eta", e))?;
    Ok(to_py2(py, &member.added_mass(&pose, &env)))
}

/// A Froude–Krylov body.
enum Body {
    Volume(SubmergedVolume<f64>),
    Box(BoxHull<f64>),
    Cylinder(CylinderHull<f64>),
}

fn dims(obj: &Bound<'_, PyAny>, n: usize) -> PyResult<Vec<f64>> {
    let (shape, data) = array(obj, "dimensions")?;
    if shape != [n] {
        return Err(marine_err(format!(
            "dimensions must have shape ({n},), got {}",
            shape_text(&shape)
        )));
    }
    Ok(data)
}

fn body(
    kind: &str,
    centre: &Bound<'_, PyAny>,
    dimensions: &Bound<'_, PyAny>,
    order: &CountArg<'_>,
    segments: &CountArg<'_>,
    angles: &CountArg<'_>,
) -> PyResult<Body> {
    let c = vector::<3>(centre, "centre")?;
    let by_name = |e: Error| match &e {
        Error::NonFinite { name } | Error::OutOfRange { name, .. } => named(name, e),
        _ => core_err(e),
    };
    Ok(match kind {
        "volume" => {
            let d = dims(dimensions, 2)?;
            Body::Volume(
                SubmergedVolume::new(c, d[0])
                    .and_then(|b| b.with_added_mass_coefficient(d[1]))
                    .map_err(by_name)?,
            )
        }
        "box" => {
            let d = dims(dimensions, 3)?;
            Body::Box(
                BoxHull::new(c, d[0], d[1], d[2])
                    .map_err(by_name)?
                    .with_quadrature(quadrature(order, segments)?),
            )
        }
        "cylinder" => {
            let d = dims(dimensions, 2)?;
            Body::Cylinder(
                CylinderHull::new(c, d[0], d[1])
                    .map_err(by_name)?
                    .with_quadrature(angles.get("angles", 1 << 20)?, quadrature(order, segments)?)
                    .map_err(by_name)?,
            )
        }
        other => {
            return Err(marine_err(format!(
                "kind must be 'volume', 'box' or 'cylinder', got {other:?}"
            )));
        }
    })
}

/// Validates a Froude–Krylov body (raises `MarineError` naming the bad argument).
#[pyfunction]
#[pyo3(signature = (kind, centre, dimensions, order = CountArg::Value(4), segments = CountArg::Value(1), angles = CountArg::Value(16)))]
pub fn wave_loads_body_check<'py>(
    kind: &str,
    centre: &Bound<'py, PyAny>,
    dimensions: &Bound<'py, PyAny>,
    order: CountArg<'py>,
    segments: CountArg<'py>,
    angles: CountArg<'py>,
) -> PyResult<()> {
    body(kind, centre, dimensions, &order, &segments, &angles).map(|_| ())
}

/// Froude–Krylov load `[F; M]` (N, N·m in {b} about CO) on a body (`kind` `"volume"`
/// with `dimensions = [V, C_A]`, `"box"` with `[L, B, d]`, `"cylinder"` with `[R, d]`).
#[pyfunction]
#[pyo3(signature = (kind, centre, dimensions, order, segments, angles, t, eta, waves,
    depth = RealArg::val(f64::INFINITY), water_density = None, gravity = None))]
#[allow(clippy::too_many_arguments)]
pub fn wave_loads_froude_krylov<'py>(
    py: Python<'py>,
    kind: &str,
    centre: &Bound<'py, PyAny>,
    dimensions: &Bound<'py, PyAny>,
    order: CountArg<'py>,
    segments: CountArg<'py>,
    angles: CountArg<'py>,
    t: &Bound<'py, PyAny>,
    eta: &Bound<'py, PyAny>,
    waves: &Bound<'py, PyAny>,
    depth: RealArg,
    water_density: Option<RealArg>,
    gravity: Option<RealArg>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let b = body(kind, centre, dimensions, &order, &segments, &angles)?;
    let (env, depth) = load_env(
        water_density,
        gravity,
        None,
        depth,
        RealArg::val(0.0),
        RealArg::val(0.0),
    )?;
    let field = sea(waves, depth, env.gravity)?;
    let s = series(t, eta, None)?;
    let loads = py.detach(|| {
        (0..s.times.len())
            .map(|i| {
                let (t, p) = (s.times[i], &s.poses[i]);
                match &b {
                    Body::Volume(v) => v.load(&field, t, p, &env),
                    Body::Box(h) => h.load(&field, t, p, &env),
                    Body::Cylinder(h) => h.load(&field, t, p, &env),
                }
            })
            .collect::<Vec<_>>()
    });
    output(py, &s, loads)
}

/// Registers the functions of this file.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(wave_loads_morison, m)?)?;
    m.add_function(wrap_pyfunction!(wave_loads_morison_added_mass, m)?)?;
    m.add_function(wrap_pyfunction!(wave_loads_body_check, m)?)?;
    m.add_function(wrap_pyfunction!(wave_loads_froude_krylov, m)?)?;
    Ok(())
}

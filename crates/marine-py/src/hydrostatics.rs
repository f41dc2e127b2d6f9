//! Bindings of `marine_core::restoring` (submerged and floating restoring forces, metacentric
//! heights).
//!
//! Water density and gravity are optional keyword arguments named as the fields of
//! `marine_core::Environment` (`water_density`, `gravity`); `None` takes the core's default, so
//! the constants live in one place.

use marine_core::Environment;
use marine_core::nalgebra::{Matrix3, Vector3};
use marine_core::restoring::{
    self, FloatingHydrostatics, StabilityAxis, SubmergedBody, WaterplaneMoments,
};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::convert::{IntoPy, RealArg, marine_err, matrix, scalar, to_py1, to_py2, vector};

/// An `Environment` with the given overrides of the defaults, validated (errors name the field).
pub(crate) fn environment(
    water_density: Option<f64>,
    gravity: Option<f64>,
    kinematic_viscosity: Option<f64>,
) -> PyResult<Environment<f64>> {
    let mut env = Environment::<f64>::default();
    if let Some(v) = water_density {
        env.water_density = v;
    }
    if let Some(v) = gravity {
        env.gravity = v;
    }
    if let Some(v) = kinematic_viscosity {
        env.kinematic_viscosity = v;
    }
    env.validate().py()?;
    Ok(env)
}

/// A validated submerged body from `(W, B, r_g, r_b)`.
fn submerged(
    weight: f64,
    buoyancy: f64,
    r_g: &Bound<'_, PyAny>,
    r_b: &Bound<'_, PyAny>,
) -> PyResult<SubmergedBody<f64>> {
    SubmergedBody::new(
        weight,
        buoyancy,
        vector::<3>(r_g, "r_g")?,
        vector::<3>(r_b, "r_b")?,
    )
    .py()
}

/// `g(R)` of a submerged body (MSS `gRvect`); `W`, `B` checked `>= 0`.
#[pyfunction]
pub fn restoring_rotation<'py>(
    py: Python<'py>,
    weight: RealArg,
    buoyancy: RealArg,
    r: &Bound<'py, PyAny>,
    r_g: &Bound<'py, PyAny>,
    r_b: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let weight = weight.get("weight")?;
    let buoyancy = buoyancy.get("buoyancy")?;
    let body = submerged(weight, buoyancy, r_g, r_b)?;
    let r: Matrix3<f64> = matrix(r, "R")?;
    Ok(to_py1(py, &body.restoring(&r)))
}

/// `g(η)` of a submerged body from `[φ, θ, ψ]` (MSS `gvect`).
#[pyfunction]
pub fn restoring_euler<'py>(
    py: Python<'py>,
    weight: RealArg,
    buoyancy: RealArg,
    angles: &Bound<'py, PyAny>,
    r_g: &Bound<'py, PyAny>,
    r_b: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let weight = weight.get("weight")?;
    let buoyancy = buoyancy.get("buoyancy")?;
    let body = submerged(weight, buoyancy, r_g, r_b)?;
    let a: Vector3<f64> = vector(angles, "angles")?;
    Ok(to_py1(py, &body.restoring_euler(&a)))
}

#[pyfunction]
pub fn restoring_parameters<'py>(
    py: Python<'py>,
    weight: RealArg,
    buoyancy: RealArg,
    r_g: &Bound<'py, PyAny>,
    r_b: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let weight = weight.get("weight")?;
    let buoyancy = buoyancy.get("buoyancy")?;
    Ok(to_py1(
        py,
        &submerged(weight, buoyancy, r_g, r_b)?.parameters(),
    ))
}

#[pyfunction]
pub fn restoring_regressor<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    Ok(to_py2(
        py,
        &restoring::restoring_regressor(&matrix::<3, 3>(r, "R")?),
    ))
}

#[pyfunction]
pub fn submerged_restoring_matrix<'py>(
    py: Python<'py>,
    weight: RealArg,
    buoyancy: RealArg,
    r_g: &Bound<'py, PyAny>,
    r_b: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let weight = weight.get("weight")?;
    let buoyancy = buoyancy.get("buoyancy")?;
    Ok(to_py2(
        py,
        &submerged(weight, buoyancy, r_g, r_b)?.restoring_matrix(),
    ))
}

/// `SubmergedBody::from_mass_and_volume`: returns `(W, B)` (N).
#[pyfunction]
#[pyo3(signature = (mass, volume, r_g, r_b, water_density = None, gravity = None))]
pub fn submerged_body_from_mass_and_volume(
    mass: RealArg,
    volume: RealArg,
    r_g: &Bound<'_, PyAny>,
    r_b: &Bound<'_, PyAny>,
    water_density: Option<RealArg>,
    gravity: Option<RealArg>,
) -> PyResult<(f64, f64)> {
    let mass = mass.get("mass")?;
    let volume = volume.get("volume")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let gravity = RealArg::opt(gravity, "gravity")?;
    let env = environment(water_density, gravity, None)?;
    let b = SubmergedBody::from_mass_and_volume(
        mass,
        volume,
        vector::<3>(r_g, "r_g")?,
        vector::<3>(r_b, "r_b")?,
        &env,
    )
    .py()?;
    Ok((b.weight(), b.buoyancy()))
}

fn floating(
    volume: f64,
    waterplane_area: f64,
    gm_t: f64,
    gm_l: f64,
    lcf: f64,
) -> PyResult<FloatingHydrostatics<f64>> {
    FloatingHydrostatics::new(volume, waterplane_area, gm_t, gm_l, lcf).py()
}

/// `restoring_matrix` (MSS `Gmtrx` with `r_bP = −r_p`) of a floating craft about `r_p`.
#[pyfunction]
#[pyo3(signature = (volume, waterplane_area, gm_t, gm_l, lcf, r_p = None, water_density = None, gravity = None))]
#[allow(clippy::too_many_arguments)]
pub fn floating_restoring_matrix<'py>(
    py: Python<'py>,
    volume: RealArg,
    waterplane_area: RealArg,
    gm_t: RealArg,
    gm_l: RealArg,
    lcf: RealArg,
    r_p: Option<&Bound<'py, PyAny>>,
    water_density: Option<RealArg>,
    gravity: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let volume = volume.get("volume")?;
    let waterplane_area = waterplane_area.get("waterplane_area")?;
    let gm_t = gm_t.get("gm_t")?;
    let gm_l = gm_l.get("gm_l")?;
    let lcf = lcf.get("lcf")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let gravity = RealArg::opt(gravity, "gravity")?;
    let env = environment(water_density, gravity, None)?;
    let r_p = match r_p {
        Some(r) => vector::<3>(r, "r_p")?,
        None => Vector3::zeros(),
    };
    let g =
        restoring::restoring_matrix(&env, volume, waterplane_area, gm_t, gm_l, lcf, &r_p).py()?;
    Ok(to_py2(py, &g))
}

/// The nonlinear restoring vector of a floating craft about CO.
#[pyfunction]
#[pyo3(signature = (volume, waterplane_area, gm_t, gm_l, lcf, eta, water_density = None, gravity = None))]
#[allow(clippy::too_many_arguments)]
pub fn floating_restoring<'py>(
    py: Python<'py>,
    volume: RealArg,
    waterplane_area: RealArg,
    gm_t: RealArg,
    gm_l: RealArg,
    lcf: RealArg,
    eta: &Bound<'py, PyAny>,
    water_density: Option<RealArg>,
    gravity: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let volume = volume.get("volume")?;
    let waterplane_area = waterplane_area.get("waterplane_area")?;
    let gm_t = gm_t.get("gm_t")?;
    let gm_l = gm_l.get("gm_l")?;
    let lcf = lcf.get("lcf")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let gravity = RealArg::opt(gravity, "gravity")?;
    let env = environment(water_density, gravity, None)?;
    let ship = floating(volume, waterplane_area, gm_t, gm_l, lcf)?;
    Ok(to_py1(py, &ship.restoring(&env, &vector::<6>(eta, "eta")?)))
}

/// Validates floating hydrostatics (raises `MarineError` naming the bad field).
#[pyfunction]
pub fn floating_check(
    volume: RealArg,
    waterplane_area: RealArg,
    gm_t: RealArg,
    gm_l: RealArg,
    lcf: RealArg,
) -> PyResult<()> {
    let volume = volume.get("volume")?;
    let waterplane_area = waterplane_area.get("waterplane_area")?;
    let gm_t = gm_t.get("gm_t")?;
    let gm_l = gm_l.get("gm_l")?;
    let lcf = lcf.get("lcf")?;
    floating(volume, waterplane_area, gm_t, gm_l, lcf).map(|_| ())
}

#[pyfunction]
#[pyo3(signature = (volume, waterplane_area, first_moment, i_t, i_l, bg_z, water_density = None, gravity = None))]
#[allow(clippy::too_many_arguments)]
pub fn restoring_matrix_from_waterplane<'py>(
    py: Python<'py>,
    volume: RealArg,
    waterplane_area: RealArg,
    first_moment: RealArg,
    i_t: RealArg,
    i_l: RealArg,
    bg_z: RealArg,
    water_density: Option<RealArg>,
    gravity: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let volume = volume.get("volume")?;
    let waterplane_area = waterplane_area.get("waterplane_area")?;
    let first_moment = first_moment.get("first_moment")?;
    let i_t = i_t.get("i_t")?;
    let i_l = i_l.get("i_l")?;
    let bg_z = bg_z.get("bg_z")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let gravity = RealArg::opt(gravity, "gravity")?;
    let env = environment(water_density, gravity, None)?;
    let g = restoring::restoring_matrix_from_waterplane(
        &env,
        volume,
        waterplane_area,
        first_moment,
        i_t,
        i_l,
        bg_z,
    )
    .py()?;
    Ok(to_py2(py, &g))
}

#[pyfunction]
pub fn metacentric_radius(moment_of_area: RealArg, volume: RealArg) -> PyResult<f64> {
    let moment_of_area = moment_of_area.get("moment_of_area")?;
    let volume = volume.get("volume")?;
    let bm = restoring::metacentric_radius(moment_of_area, volume).py()?;
    crate::convert::finite_result([&bm], "metacentric_radius", "moment_of_area and volume")?;
    Ok(bm)
}

#[pyfunction]
pub fn metacentric_height(kb: RealArg, bm: RealArg, kg: RealArg) -> PyResult<f64> {
    let kb = kb.get("kb")?;
    let bm = bm.get("bm")?;
    let kg = kg.get("kg")?;
    Ok(restoring::metacentric_height(
        scalar(kb, "KB")?,
        scalar(bm, "BM")?,
        scalar(kg, "KG")?,
    ))
}

/// `(I_T, I_L)` (m⁴) of a rectangular water plane.
#[pyfunction]
pub fn rectangular_waterplane_moments(length: RealArg, beam: RealArg) -> PyResult<(f64, f64)> {
    let length = length.get("length")?;
    let beam = beam.get("beam")?;
    let WaterplaneMoments {
        transverse,
        longitudinal,
    } = restoring::rectangular_waterplane_moments(length, beam).py()?;
    Ok((transverse, longitudinal))
}

#[pyfunction]
#[pyo3(signature = (gm, gm_min, axis = "transverse"))]
pub fn check_metacentric_stability(gm: RealArg, gm_min: RealArg, axis: &str) -> PyResult<f64> {
    let gm = gm.get("gm")?;
    let gm_min = gm_min.get("gm_min")?;
    let axis = match axis {
        "transverse" => StabilityAxis::Transverse,
        "longitudinal" => StabilityAxis::Longitudinal,
        other => {
            return Err(marine_err(format!(
                "axis must be 'transverse' or 'longitudinal', got '{other}'"
            )));
        }
    };
    restoring::check_metacentric_stability(axis, gm, gm_min).py()
}

/// `(GM, BM, z_b)` (m) of a vehicle diving from the surface.
#[pyfunction]
pub fn gm_surfaced_to_submerged(
    moment_of_area: RealArg,
    volume: RealArg,
    depth: RealArg,
    draft: RealArg,
    z_b_surface: RealArg,
    z_b_submerged: RealArg,
    z_g: RealArg,
) -> PyResult<(f64, f64, f64)> {
    let moment_of_area = moment_of_area.get("moment_of_area")?;
    let volume = volume.get("volume")?;
    let depth = depth.get("depth")?;
    let draft = draft.get("draft")?;
    let z_b_surface = z_b_surface.get("z_b_surface")?;
    let z_b_submerged = z_b_submerged.get("z_b_submerged")?;
    let z_g = z_g.get("z_g")?;
    let s = restoring::gm_surfaced_to_submerged(
        moment_of_area,
        volume,
        depth,
        draft,
        z_b_surface,
        z_b_submerged,
        z_g,
    )
    .py()?;
    Ok((s.gm, s.bm, s.z_b))
}

/// Registers the functions of this file.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(restoring_rotation, m)?)?;
    m.add_function(wrap_pyfunction!(restoring_euler, m)?)?;
    m.add_function(wrap_pyfunction!(restoring_parameters, m)?)?;
    m.add_function(wrap_pyfunction!(restoring_regressor, m)?)?;
    m.add_function(wrap_pyfunction!(submerged_restoring_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(submerged_body_from_mass_and_volume, m)?)?;
    m.add_function(wrap_pyfunction!(floating_restoring_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(floating_restoring, m)?)?;
    m.add_function(wrap_pyfunction!(floating_check, m)?)?;
    m.add_function(wrap_pyfunction!(restoring_matrix_from_waterplane, m)?)?;
    m.add_function(wrap_pyfunction!(metacentric_radius, m)?)?;
    m.add_function(wrap_pyfunction!(metacentric_height, m)?)?;
    m.add_function(wrap_pyfunction!(rectangular_waterplane_moments, m)?)?;
    m.add_function(wrap_pyfunction!(check_metacentric_stability, m)?)?;
    m.add_function(wrap_pyfunction!(gm_surfaced_to_submerged, m)?)?;
    Ok(())
}

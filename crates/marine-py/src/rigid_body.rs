//! Bindings of `marine_core::rigid_body` and `marine_core::coriolis`.
//!
//! The validated `RigidBody` is rebuilt from `(mass, r_g, inertia_cg)` on every call (a 3×3
//! eigen-decomposition), so the Python class only has to hold those three parameters.

use marine_core::coriolis;
use marine_core::nalgebra::{Matrix3, Vector3};
use marine_core::rigid_body::{self, CoriolisForm, RigidBody};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::convert::{IntoPy, RealArg, marine_err, matrix, scalar, to_py1, to_py2, vector};

/// The parametrisations of `C_RB(ν)` by their Python names, in the order of `CoriolisForm::ALL`.
const FORMS: [(&str, CoriolisForm); 5] = [
    ("sagatun_fossen", CoriolisForm::SagatunFossen),
    ("fossen_fjellstad_a", CoriolisForm::FossenFjellstadA),
    (
        "linear_velocity_independent",
        CoriolisForm::LinearVelocityIndependent,
    ),
    ("fossen_fjellstad_c", CoriolisForm::FossenFjellstadC),
    ("center_of_gravity", CoriolisForm::CenterOfGravity),
];

fn form(name: &str) -> PyResult<CoriolisForm> {
    FORMS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, f)| *f)
        .ok_or_else(|| {
            let names: Vec<String> = FORMS.iter().map(|(n, _)| format!("'{n}'")).collect();
            marine_err(format!(
                "form must be one of {}, got '{name}'",
                names.join(", ")
            ))
        })
}

/// `(mass, r_g, I)` checked for shape and finiteness (the core checks the ranges).
fn params(
    mass: f64,
    r_g: &Bound<'_, PyAny>,
    inertia: &Bound<'_, PyAny>,
    inertia_name: &str,
) -> PyResult<(f64, Vector3<f64>, Matrix3<f64>)> {
    marine_core::rigid_body::check_mass(mass).py()?;
    Ok((
        mass,
        vector::<3>(r_g, "r_g")?,
        matrix::<3, 3>(inertia, inertia_name)?,
    ))
}

/// A validated body from `I_g` about the CG.
fn body(
    mass: f64,
    r_g: &Bound<'_, PyAny>,
    inertia_cg: &Bound<'_, PyAny>,
) -> PyResult<RigidBody<f64>> {
    let (m, r, i) = params(mass, r_g, inertia_cg, "inertia_cg")?;
    RigidBody::new(m, r, i).py()
}

/// A vector and a matrix.
type VecMat<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>);
/// A vector and two matrices.
type VecMatMat<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
);

type BodyArrays<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
);

fn body_arrays<'py>(py: Python<'py>, b: &RigidBody<f64>) -> BodyArrays<'py> {
    (
        to_py2(py, b.inertia_cg()),
        to_py2(py, b.inertia_co()),
        to_py2(py, b.mass_matrix()),
    )
}

/// `RigidBody::new`: returns `(I_g, I_b, M_RB)` of the validated body.
#[pyfunction]
pub fn rigid_body_new<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_cg: &Bound<'py, PyAny>,
) -> PyResult<BodyArrays<'py>> {
    let mass = mass.get("mass")?;
    Ok(body_arrays(py, &body(mass, r_g, inertia_cg)?))
}

/// `RigidBody::from_inertia_co`: returns `(I_g, I_b, M_RB)` of the validated body.
#[pyfunction]
pub fn rigid_body_from_inertia_co<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_co: &Bound<'py, PyAny>,
) -> PyResult<BodyArrays<'py>> {
    let mass = mass.get("mass")?;
    let (m, r, i) = params(mass, r_g, inertia_co, "inertia_co")?;
    Ok(body_arrays(py, &RigidBody::from_inertia_co(m, r, i).py()?))
}

#[pyfunction]
#[pyo3(signature = (mass, r_g, inertia_cg, nu, form_name = "sagatun_fossen"))]
pub fn rigid_body_coriolis<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_cg: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
    form_name: &str,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let mass = mass.get("mass")?;
    let b = body(mass, r_g, inertia_cg)?;
    let nu = vector::<6>(nu, "nu")?;
    Ok(to_py2(py, &b.coriolis(&nu, form(form_name)?)))
}

#[pyfunction]
pub fn rigid_body_coriolis_force<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_cg: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let mass = mass.get("mass")?;
    let b = body(mass, r_g, inertia_cg)?;
    Ok(to_py1(py, &b.coriolis_force(&vector::<6>(nu, "nu")?)))
}

#[pyfunction]
pub fn rigid_body_forces<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_cg: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
    nu_dot: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let mass = mass.get("mass")?;
    let b = body(mass, r_g, inertia_cg)?;
    let (nu, nu_dot) = (vector::<6>(nu, "nu")?, vector::<6>(nu_dot, "nu_dot")?);
    Ok(to_py1(py, &b.forces(&nu, &nu_dot)))
}

#[pyfunction]
pub fn rigid_body_kinetic_energy(
    mass: RealArg,
    r_g: &Bound<'_, PyAny>,
    inertia_cg: &Bound<'_, PyAny>,
    nu: &Bound<'_, PyAny>,
) -> PyResult<f64> {
    let mass = mass.get("mass")?;
    let b = body(mass, r_g, inertia_cg)?;
    Ok(b.kinetic_energy(&vector::<6>(nu, "nu")?))
}

/// `RigidBody::in_principal_axes`: returns `(r_g', I_g', R)`.
#[pyfunction]
pub fn rigid_body_in_principal_axes<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_cg: &Bound<'py, PyAny>,
) -> PyResult<VecMatMat<'py>> {
    let mass = mass.get("mass")?;
    let (p, r) = body(mass, r_g, inertia_cg)?.in_principal_axes().py()?;
    Ok((
        to_py1(py, p.r_g()),
        to_py2(py, p.inertia_cg()),
        to_py2(py, r.matrix()),
    ))
}

#[pyfunction]
pub fn rigid_body_diagonalising_origin<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_cg: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let mass = mass.get("mass")?;
    let r = body(mass, r_g, inertia_cg)?.diagonalising_origin().py()?;
    Ok(to_py1(py, &r))
}

/// `RigidBody::at_point`: the CG position `r_g − r_p` relative to the new origin P.
#[pyfunction]
pub fn rigid_body_at_point<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_cg: &Bound<'py, PyAny>,
    r_p: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let mass = mass.get("mass")?;
    let moved = body(mass, r_g, inertia_cg)?
        .at_point(&vector::<3>(r_p, "r_p")?)
        .py()?;
    Ok(to_py1(py, moved.r_g()))
}

/// `principal_axes(I)`: returns `(moments, R)`.
#[pyfunction]
pub fn rigid_body_principal_axes<'py>(
    py: Python<'py>,
    inertia: &Bound<'py, PyAny>,
) -> PyResult<VecMat<'py>> {
    let pa = rigid_body::principal_axes(&matrix::<3, 3>(inertia, "inertia")?).py()?;
    Ok((to_py1(py, &pa.moments), to_py2(py, pa.rotation.matrix())))
}

/// The unchecked formula `mass_matrix(m, r_g, I_b)` (finite inputs only).
#[pyfunction]
pub fn rigid_body_mass_matrix<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_co: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let mass = mass.get("mass")?;
    let (m, r, i) = params(mass, r_g, inertia_co, "inertia_co")?;
    Ok(to_py2(py, &rigid_body::mass_matrix(m, &r, &i)))
}

/// The unchecked formula `coriolis(m, r_g, I_b, ν, form)` (finite inputs only).
#[pyfunction]
#[pyo3(signature = (mass, r_g, inertia_co, nu, form_name = "sagatun_fossen"))]
pub fn rigid_body_coriolis_matrix<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_co: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
    form_name: &str,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let mass = mass.get("mass")?;
    let (m, r, i) = params(mass, r_g, inertia_co, "inertia_co")?;
    let nu = vector::<6>(nu, "nu")?;
    Ok(to_py2(
        py,
        &rigid_body::coriolis(m, &r, &i, &nu, form(form_name)?),
    ))
}

#[pyfunction]
pub fn rigid_body_form_is_linear_velocity_independent(form_name: &str) -> PyResult<bool> {
    Ok(form(form_name)?.is_linear_velocity_independent())
}

/// `I_g = m diag(R₄₄², R₅₅², R₆₆²)` from the radii of gyration (unchecked formula).
#[pyfunction]
pub fn rigid_body_inertia_from_radii_of_gyration<'py>(
    py: Python<'py>,
    mass: RealArg,
    radii: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let mass = mass.get("mass")?;
    let r = vector::<3>(radii, "radii")?;
    Ok(to_py2(
        py,
        &rigid_body::inertia_from_radii_of_gyration(scalar(mass, "mass")?, &r),
    ))
}

#[pyfunction]
pub fn rigid_body_parallel_axis<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_cg: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let mass = mass.get("mass")?;
    let (m, r, i) = params(mass, r_g, inertia_cg, "inertia_cg")?;
    Ok(to_py2(py, &rigid_body::parallel_axis(m, &r, &i)))
}

#[pyfunction]
pub fn rigid_body_parallel_axis_inverse<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_co: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let mass = mass.get("mass")?;
    let (m, r, i) = params(mass, r_g, inertia_co, "inertia_co")?;
    Ok(to_py2(py, &rigid_body::parallel_axis_inverse(m, &r, &i)))
}

#[pyfunction]
pub fn system_matrix_to_co<'py>(
    py: Python<'py>,
    m_p: &Bound<'py, PyAny>,
    r_p: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (m, r) = (matrix::<6, 6>(m_p, "M_p")?, vector::<3>(r_p, "r_p")?);
    Ok(to_py2(py, &rigid_body::system_matrix_to_co(&m, &r)))
}

#[pyfunction]
pub fn system_matrix_to_point<'py>(
    py: Python<'py>,
    m_co: &Bound<'py, PyAny>,
    r_p: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (m, r) = (matrix::<6, 6>(m_co, "M_co")?, vector::<3>(r_p, "r_p")?);
    Ok(to_py2(py, &rigid_body::system_matrix_to_point(&m, &r)))
}

#[pyfunction]
pub fn rigid_body_forces_component_form<'py>(
    py: Python<'py>,
    mass: RealArg,
    r_g: &Bound<'py, PyAny>,
    inertia_co: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
    nu_dot: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let mass = mass.get("mass")?;
    let (m, r, i) = params(mass, r_g, inertia_co, "inertia_co")?;
    let (nu, nu_dot) = (vector::<6>(nu, "nu")?, vector::<6>(nu_dot, "nu_dot")?);
    Ok(to_py1(
        py,
        &rigid_body::rigid_body_forces_component_form(m, &r, &i, &nu, &nu_dot),
    ))
}

#[pyfunction]
pub fn coriolis_from_mass_matrix<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (m, nu) = (matrix::<6, 6>(m, "M")?, vector::<6>(nu, "nu")?);
    Ok(to_py2(py, &coriolis::from_mass_matrix(&m, &nu)))
}

#[pyfunction]
pub fn coriolis_from_mass_matrix_3dof<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (m, nu) = (matrix::<3, 3>(m, "M")?, vector::<3>(nu, "nu")?);
    Ok(to_py2(py, &coriolis::from_mass_matrix_3dof(&m, &nu)))
}

#[pyfunction]
pub fn coriolis_force<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (m, nu) = (matrix::<6, 6>(m, "M")?, vector::<6>(nu, "nu")?);
    Ok(to_py1(py, &coriolis::force(&m, &nu)))
}

#[pyfunction]
pub fn coriolis_kinetic_energy(m: &Bound<'_, PyAny>, nu: &Bound<'_, PyAny>) -> PyResult<f64> {
    let (m, nu) = (matrix::<6, 6>(m, "M")?, vector::<6>(nu, "nu")?);
    Ok(coriolis::kinetic_energy(&m, &nu))
}

/// Registers the functions of this file.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let names: Vec<&str> = FORMS.iter().map(|(n, _)| *n).collect();
    m.add("CORIOLIS_FORMS", names)?;
    m.add_function(wrap_pyfunction!(rigid_body_new, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_from_inertia_co, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_coriolis, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_coriolis_force, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_forces, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_kinetic_energy, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_in_principal_axes, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_diagonalising_origin, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_at_point, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_principal_axes, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_mass_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_coriolis_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(
        rigid_body_form_is_linear_velocity_independent,
        m
    )?)?;
    m.add_function(wrap_pyfunction!(
        rigid_body_inertia_from_radii_of_gyration,
        m
    )?)?;
    m.add_function(wrap_pyfunction!(rigid_body_parallel_axis, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_parallel_axis_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(system_matrix_to_co, m)?)?;
    m.add_function(wrap_pyfunction!(system_matrix_to_point, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_body_forces_component_form, m)?)?;
    m.add_function(wrap_pyfunction!(coriolis_from_mass_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(coriolis_from_mass_matrix_3dof, m)?)?;
    m.add_function(wrap_pyfunction!(coriolis_force, m)?)?;
    m.add_function(wrap_pyfunction!(coriolis_kinetic_energy, m)?)?;
    Ok(())
}

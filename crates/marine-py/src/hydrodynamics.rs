//! Bindings of `marine_core::added_mass` and `marine_core::damping`.
//!
//! Validated core objects (`AddedMass`, `QuadraticDamping`, `MimoQuadraticDamping`, Norrbin and
//! Blanke damping, `MorisonMember`) are rebuilt from their parameters on every call, so the
//! Python classes only hold those parameters.

use marine_core::added_mass::{self, AddedMass, CoriolisOption};
use marine_core::damping::{
    self, BlankeDamping, DragCoefficient, Hydrostatics, LinearDamping, MimoQuadraticDamping,
    MorisonMember, NorrbinDamping, QuadraticDamping,
};
use marine_core::nalgebra::{Matrix6, Vector2, Vector3, Vector6};
use numpy::ndarray::Array3;
use numpy::{PyArray1, PyArray2, PyArray3};
use pyo3::prelude::*;

use crate::convert::{
    IntoPy, RealArg, array, finite_result, marine_err, matrix, scalar, to_py1, to_py2, vector,
};
use crate::hydrostatics::environment;

/// Two 6×6 arrays.
type Pair2<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>);
/// Two (6, 6, 6) arrays.
type Pair3<'py> = (Bound<'py, PyArray3<f64>>, Bound<'py, PyArray3<f64>>);
/// `(T_126, zeta_45, MRB, MA)`.
type TimeConstantArgs = (Vector3<f64>, Vector2<f64>, Matrix6<f64>, Matrix6<f64>);

// ---------------------------------------------------------------------------------------------
// Added mass
// ---------------------------------------------------------------------------------------------

/// A validated `AddedMass` from `M_A` with the given (or the default) asymmetry tolerance.
fn added(m_a: &Bound<'_, PyAny>, asymmetry_tolerance: Option<f64>) -> PyResult<AddedMass<f64>> {
    let m: Matrix6<f64> = matrix(m_a, "m_a")?;
    match asymmetry_tolerance {
        Some(t) => AddedMass::with_asymmetry_tolerance(m, t),
        None => AddedMass::new(m),
    }
    .py()
}

/// `AddedMass::new` / `with_asymmetry_tolerance`: returns `(M_A, (M_A + M_Aᵀ)/2)`.
#[pyfunction]
#[pyo3(signature = (m_a, asymmetry_tolerance = None))]
pub fn added_mass_new<'py>(
    py: Python<'py>,
    m_a: &Bound<'py, PyAny>,
    asymmetry_tolerance: Option<RealArg>,
) -> PyResult<Pair2<'py>> {
    let asymmetry_tolerance = RealArg::opt(asymmetry_tolerance, "asymmetry_tolerance")?;
    let a = added(m_a, asymmetry_tolerance)?;
    Ok((to_py2(py, a.mass_matrix()), to_py2(py, a.symmetric_part())))
}

/// `AddedMass::from_derivatives`: `M_A = −derivatives`, validated.
#[pyfunction]
pub fn added_mass_from_derivatives<'py>(
    py: Python<'py>,
    derivatives: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let d: Matrix6<f64> = matrix(derivatives, "derivatives")?;
    Ok(to_py2(
        py,
        AddedMass::from_derivatives(d).py()?.mass_matrix(),
    ))
}

/// `AddedMass::from_diagonal_derivatives`: `M_A = −diag(derivatives)`, validated.
#[pyfunction]
pub fn added_mass_from_diagonal_derivatives<'py>(
    py: Python<'py>,
    derivatives: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let d: Vector6<f64> = vector(derivatives, "derivatives")?;
    Ok(to_py2(
        py,
        AddedMass::from_diagonal_derivatives(d).py()?.mass_matrix(),
    ))
}

fn coriolis_option(name: &str) -> PyResult<CoriolisOption> {
    match name {
        "full" => Ok(CoriolisOption::Full),
        "without_munk_moment" => Ok(CoriolisOption::WithoutMunkMoment),
        other => Err(marine_err(format!(
            "option must be 'full' or 'without_munk_moment', got '{other}'"
        ))),
    }
}

#[pyfunction]
#[pyo3(signature = (m_a, nu_r, option = "full", asymmetry_tolerance = None))]
pub fn added_mass_coriolis<'py>(
    py: Python<'py>,
    m_a: &Bound<'py, PyAny>,
    nu_r: &Bound<'py, PyAny>,
    option: &str,
    asymmetry_tolerance: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let asymmetry_tolerance = RealArg::opt(asymmetry_tolerance, "asymmetry_tolerance")?;
    let a = added(m_a, asymmetry_tolerance)?;
    let nu = vector::<6>(nu_r, "nu_r")?;
    Ok(to_py2(py, &a.coriolis_with(&nu, coriolis_option(option)?)))
}

#[pyfunction]
#[pyo3(signature = (m_a, nu_r, asymmetry_tolerance = None))]
pub fn added_mass_coriolis_force<'py>(
    py: Python<'py>,
    m_a: &Bound<'py, PyAny>,
    nu_r: &Bound<'py, PyAny>,
    asymmetry_tolerance: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let asymmetry_tolerance = RealArg::opt(asymmetry_tolerance, "asymmetry_tolerance")?;
    let a = added(m_a, asymmetry_tolerance)?;
    Ok(to_py1(py, &a.coriolis_force(&vector::<6>(nu_r, "nu_r")?)))
}

#[pyfunction]
#[pyo3(signature = (m_a, nu_r, nu_r_dot, asymmetry_tolerance = None))]
pub fn added_mass_forces<'py>(
    py: Python<'py>,
    m_a: &Bound<'py, PyAny>,
    nu_r: &Bound<'py, PyAny>,
    nu_r_dot: &Bound<'py, PyAny>,
    asymmetry_tolerance: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let asymmetry_tolerance = RealArg::opt(asymmetry_tolerance, "asymmetry_tolerance")?;
    let a = added(m_a, asymmetry_tolerance)?;
    let (nu, nu_dot) = (
        vector::<6>(nu_r, "nu_r")?,
        vector::<6>(nu_r_dot, "nu_r_dot")?,
    );
    Ok(to_py1(py, &a.forces(&nu, &nu_dot)))
}

#[pyfunction]
#[pyo3(signature = (m_a, nu_r, asymmetry_tolerance = None))]
pub fn added_mass_kinetic_energy(
    m_a: &Bound<'_, PyAny>,
    nu_r: &Bound<'_, PyAny>,
    asymmetry_tolerance: Option<RealArg>,
) -> PyResult<f64> {
    let asymmetry_tolerance = RealArg::opt(asymmetry_tolerance, "asymmetry_tolerance")?;
    let a = added(m_a, asymmetry_tolerance)?;
    Ok(a.kinetic_energy(&vector::<6>(nu_r, "nu_r")?))
}

/// `AddedMass::to_co` (`to_co = true`) or `AddedMass::to_point`: the moved `M_A`.
#[pyfunction]
#[pyo3(signature = (m_a, r_p, to_co, asymmetry_tolerance = None))]
pub fn added_mass_move<'py>(
    py: Python<'py>,
    m_a: &Bound<'py, PyAny>,
    r_p: &Bound<'py, PyAny>,
    to_co: bool,
    asymmetry_tolerance: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let asymmetry_tolerance = RealArg::opt(asymmetry_tolerance, "asymmetry_tolerance")?;
    let a = added(m_a, asymmetry_tolerance)?;
    let r = vector::<3>(r_p, "r_p")?;
    let moved = if to_co { a.to_co(&r) } else { a.to_point(&r) }.py()?;
    Ok(to_py2(py, moved.mass_matrix()))
}

/// The added mass of a sphere (`M_A`, 6×6).
#[pyfunction]
#[pyo3(signature = (radius, water_density = None))]
pub fn added_mass_sphere<'py>(
    py: Python<'py>,
    radius: RealArg,
    water_density: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let radius = radius.get("radius")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let env = environment(water_density, None, None)?;
    Ok(to_py2(
        py,
        added_mass::sphere(radius, env.water_density)
            .py()?
            .mass_matrix(),
    ))
}

/// The strip-theory added mass of a slender cylinder (`M_A`, 6×6).
#[pyfunction]
#[pyo3(signature = (mass, radius, length, water_density = None))]
pub fn added_mass_cylinder<'py>(
    py: Python<'py>,
    mass: RealArg,
    radius: RealArg,
    length: RealArg,
    water_density: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let mass = mass.get("mass")?;
    let radius = radius.get("radius")?;
    let length = length.get("length")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let env = environment(water_density, None, None)?;
    Ok(to_py2(
        py,
        added_mass::cylinder(mass, radius, length, env.water_density)
            .py()?
            .mass_matrix(),
    ))
}

#[pyfunction]
pub fn added_mass_coriolis_without_munk<'py>(
    py: Python<'py>,
    c_a: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    Ok(to_py2(
        py,
        &added_mass::coriolis_without_munk(&matrix::<6, 6>(c_a, "C_A")?),
    ))
}

#[pyfunction]
pub fn added_mass_kirchhoff_component_form<'py>(
    py: Python<'py>,
    derivatives: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
    nu_dot: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let d = matrix::<6, 6>(derivatives, "derivatives")?;
    let (nu, nu_dot) = (vector::<6>(nu, "nu")?, vector::<6>(nu_dot, "nu_dot")?);
    Ok(to_py1(
        py,
        &added_mass::kirchhoff_component_form(&d, &nu, &nu_dot),
    ))
}

// ---------------------------------------------------------------------------------------------
// Linear damping
// ---------------------------------------------------------------------------------------------

/// Raises `MarineError` unless `(D + Dᵀ)/2 ⪰ 0`.
#[pyfunction]
pub fn damping_check_dissipative(d: &Bound<'_, PyAny>) -> PyResult<()> {
    damping::check_dissipative("D", &matrix::<6, 6>(d, "D")?).py()
}

/// `D = −diag(X_u, …, N_r)` from the six SNAME derivatives (each `<= 0`).
#[pyfunction]
pub fn damping_linear_from_derivatives<'py>(
    py: Python<'py>,
    derivatives: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let d: Vector6<f64> = vector(derivatives, "derivatives")?;
    Ok(to_py2(
        py,
        LinearDamping::from_derivatives(&d).py()?.matrix(),
    ))
}

#[pyfunction]
pub fn damping_about_origin<'py>(
    py: Python<'py>,
    d_p: &Bound<'py, PyAny>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (d, r) = (matrix::<6, 6>(d_p, "D_p")?, vector::<3>(r, "r")?);
    Ok(to_py2(py, &damping::damping_about_origin(&d, &r)))
}

fn time_constant_args(
    t_126: &Bound<'_, PyAny>,
    zeta_45: &Bound<'_, PyAny>,
    m_rb: &Bound<'_, PyAny>,
    m_a: &Bound<'_, PyAny>,
) -> PyResult<TimeConstantArgs> {
    Ok((
        vector(t_126, "T_126")?,
        vector(zeta_45, "zeta_45")?,
        matrix(m_rb, "MRB")?,
        matrix(m_a, "MA")?,
    ))
}

/// `linear_damping_from_time_constants` for a floating craft with restoring matrix `G`.
#[pyfunction]
#[pyo3(signature = (t_126, zeta_45, m_rb, m_a, g, heave_damping_ratio = None))]
pub fn damping_from_time_constants_floating<'py>(
    py: Python<'py>,
    t_126: &Bound<'py, PyAny>,
    zeta_45: &Bound<'py, PyAny>,
    m_rb: &Bound<'py, PyAny>,
    m_a: &Bound<'py, PyAny>,
    g: &Bound<'py, PyAny>,
    heave_damping_ratio: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let heave_damping_ratio = RealArg::opt(heave_damping_ratio, "heave_damping_ratio")?;
    let (t, z, mrb, ma) = time_constant_args(t_126, zeta_45, m_rb, m_a)?;
    let h = Hydrostatics::Floating {
        restoring_matrix: matrix::<6, 6>(g, "G")?,
        heave_damping_ratio: heave_damping_ratio
            .unwrap_or(damping::time_constants::HEAVE_DAMPING_RATIO),
    };
    Ok(to_py2(
        py,
        &damping::linear_damping_from_time_constants(&t, &z, &mrb, &ma, &h).py()?,
    ))
}

/// `linear_damping_from_time_constants` for a neutrally buoyant submerged vehicle.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn damping_from_time_constants_submerged<'py>(
    py: Python<'py>,
    t_126: &Bound<'py, PyAny>,
    zeta_45: &Bound<'py, PyAny>,
    m_rb: &Bound<'py, PyAny>,
    m_a: &Bound<'py, PyAny>,
    weight: RealArg,
    r_g: &Bound<'py, PyAny>,
    r_b: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let weight = weight.get("weight")?;
    let (t, z, mrb, ma) = time_constant_args(t_126, zeta_45, m_rb, m_a)?;
    let h = Hydrostatics::Submerged {
        weight,
        r_g: vector(r_g, "r_g")?,
        r_b: vector(r_b, "r_b")?,
    };
    Ok(to_py2(
        py,
        &damping::linear_damping_from_time_constants(&t, &z, &mrb, &ma, &h).py()?,
    ))
}

// ---------------------------------------------------------------------------------------------
// Quadratic damping
// ---------------------------------------------------------------------------------------------

fn quadratic(derivatives: &Bound<'_, PyAny>) -> PyResult<QuadraticDamping<f64>> {
    QuadraticDamping::new(vector(derivatives, "derivatives")?).py()
}

#[pyfunction]
pub fn damping_quadratic_matrix<'py>(
    py: Python<'py>,
    derivatives: &Bound<'py, PyAny>,
    nu_r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let q = quadratic(derivatives)?;
    Ok(to_py2(py, &q.matrix(&vector::<6>(nu_r, "nu_r")?)))
}

#[pyfunction]
pub fn damping_quadratic<'py>(
    py: Python<'py>,
    derivatives: &Bound<'py, PyAny>,
    nu_r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = quadratic(derivatives)?;
    Ok(to_py1(py, &q.damping(&vector::<6>(nu_r, "nu_r")?)))
}

/// A `(6, 6, 6)` array argument: six 6×6 matrices, finite.
fn six_matrices(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<[Matrix6<f64>; 6]> {
    let (shape, data) = array(obj, name)?;
    if shape != [6, 6, 6] {
        let dims: Vec<String> = shape.iter().map(|s| s.to_string()).collect();
        return Err(marine_err(format!(
            "{name} must have shape (6, 6, 6), got ({})",
            dims.join(", ")
        )));
    }
    if let Some(i) = data.iter().position(|v| !v.is_finite()) {
        return Err(marine_err(format!(
            "{name} must be finite, got {} at flat index {i}",
            data[i]
        )));
    }
    Ok(core::array::from_fn(|k| {
        Matrix6::from_row_slice(&data[36 * k..36 * (k + 1)])
    }))
}

fn to_py3<'py>(py: Python<'py>, ms: &[Matrix6<f64>; 6]) -> Bound<'py, PyArray3<f64>> {
    PyArray3::from_owned_array(
        py,
        Array3::from_shape_fn((6, 6, 6), |(k, i, j)| ms[k][(i, j)]),
    )
}

/// A validated MIMO model from the force matrices `D_n` (`by_velocity = false`) or the velocity
/// matrices `A` (`by_velocity = true`).
fn mimo(d_n: &Bound<'_, PyAny>, by_velocity: bool) -> PyResult<MimoQuadraticDamping<f64>> {
    if by_velocity {
        MimoQuadraticDamping::from_velocity_matrices(six_matrices(d_n, "A")?).py()
    } else {
        MimoQuadraticDamping::new(six_matrices(d_n, "D_n")?).py()
    }
}

/// Validates a MIMO model and returns `(D_n, A)`: its force and velocity matrices, `(6, 6, 6)`.
#[pyfunction]
#[pyo3(signature = (matrices, by_velocity = false))]
pub fn damping_mimo_new<'py>(
    py: Python<'py>,
    matrices: &Bound<'py, PyAny>,
    by_velocity: bool,
) -> PyResult<Pair3<'py>> {
    let m = mimo(matrices, by_velocity)?;
    Ok((
        to_py3(py, m.force_matrices()),
        to_py3(py, &m.velocity_matrices()),
    ))
}

#[pyfunction]
pub fn damping_mimo_matrix<'py>(
    py: Python<'py>,
    d_n: &Bound<'py, PyAny>,
    nu_r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let m = mimo(d_n, false)?;
    Ok(to_py2(py, &m.matrix(&vector::<6>(nu_r, "nu_r")?)))
}

#[pyfunction]
pub fn damping_mimo<'py>(
    py: Python<'py>,
    d_n: &Bound<'py, PyAny>,
    nu_r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let m = mimo(d_n, false)?;
    Ok(to_py1(py, &m.damping(&vector::<6>(nu_r, "nu_r")?)))
}

/// `MimoQuadraticDamping::from_diagonal`: the `(6, 6, 6)` force matrices of the diagonal model.
#[pyfunction]
pub fn damping_mimo_from_diagonal<'py>(
    py: Python<'py>,
    derivatives: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let m = MimoQuadraticDamping::from_diagonal(&quadratic(derivatives)?);
    Ok(to_py3(py, m.force_matrices()))
}

// ---------------------------------------------------------------------------------------------
// Norrbin and Blanke maneuvering damping
// ---------------------------------------------------------------------------------------------

/// Norrbin's model from `[X_|u|u, Y_|v|v, Y_|r|v, Y_|v|r, Y_|r|r, N_|v|v, N_|r|v, N_|v|r, N_|r|r]`
/// (`n = 9`) or Blanke's from `[X_|u|u, Y_|v|v, Y_|v|r, N_|v|v, N_|v|r]` (`n = 5`), validated.
fn maneuvering(coefficients: &Bound<'_, PyAny>) -> PyResult<NorrbinDamping<f64>> {
    let c = crate::convert::dvector(coefficients, "coefficients")?;
    match c.len() {
        9 => {
            let d = NorrbinDamping {
                x_uu: c[0],
                y_vv: c[1],
                y_rv: c[2],
                y_vr: c[3],
                y_rr: c[4],
                n_vv: c[5],
                n_rv: c[6],
                n_vr: c[7],
                n_rr: c[8],
            };
            d.validate().py()?;
            Ok(d)
        }
        5 => {
            let d = BlankeDamping {
                x_uu: c[0],
                y_vv: c[1],
                y_vr: c[2],
                n_vv: c[3],
                n_vr: c[4],
            };
            d.validate().py()?;
            Ok(d.as_norrbin())
        }
        n => Err(marine_err(format!(
            "coefficients must have shape (9,) (Norrbin) or (5,) (Blanke), got ({n},)"
        ))),
    }
}

/// The 3×3 `D_n(ν)` for `ν = [u, v, r]`, or the 6×6 one for a 6-vector `ν`.
#[pyfunction]
pub fn damping_maneuvering_matrix<'py>(
    py: Python<'py>,
    coefficients: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let d = maneuvering(coefficients)?;
    let n = crate::convert::dvector(nu, "nu")?;
    match n.len() {
        3 => Ok(to_py2(py, &d.matrix(&Vector3::new(n[0], n[1], n[2]))).into_any()),
        6 => Ok(to_py2(py, &d.matrix6(&Vector6::from_column_slice(n.as_slice()))).into_any()),
        k => Err(marine_err(format!(
            "nu must have shape (3,) ([u, v, r]) or (6,), got ({k},)"
        ))),
    }
}

/// `D_n(ν) ν` for `ν = [u, v, r]` (N, N, N·m).
#[pyfunction]
pub fn damping_maneuvering<'py>(
    py: Python<'py>,
    coefficients: &Bound<'py, PyAny>,
    nu: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let d = maneuvering(coefficients)?;
    Ok(to_py1(py, &d.damping(&vector::<3>(nu, "nu")?)))
}

/// The `(6, 6, 6)` force matrices `D_n` of the model as a 6-DOF MIMO model (not validated).
#[pyfunction]
pub fn damping_maneuvering_to_mimo<'py>(
    py: Python<'py>,
    coefficients: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let d = maneuvering(coefficients)?;
    Ok(to_py3(py, d.to_mimo().force_matrices()))
}

// ---------------------------------------------------------------------------------------------
// Morison drag
// ---------------------------------------------------------------------------------------------

#[pyfunction]
#[pyo3(signature = (speed, length, kinematic_viscosity = None))]
pub fn damping_reynolds_number(
    speed: RealArg,
    length: RealArg,
    kinematic_viscosity: Option<RealArg>,
) -> PyResult<f64> {
    let speed = speed.get("speed")?;
    let length = length.get("length")?;
    let kinematic_viscosity = RealArg::opt(kinematic_viscosity, "kinematic_viscosity")?;
    let env = environment(None, None, kinematic_viscosity)?;
    Ok(damping::reynolds_number(
        scalar(speed, "speed")?,
        scalar(length, "length")?,
        env.kinematic_viscosity,
    ))
}

#[pyfunction]
pub fn damping_cylinder_drag_coefficient(reynolds: RealArg) -> PyResult<f64> {
    let reynolds = reynolds.get("reynolds")?;
    let re = scalar(reynolds, "reynolds")?;
    if re <= 0.0 {
        return Err(marine_err(format!("reynolds must be > 0, got {re}")));
    }
    let cd = damping::cylinder_drag_coefficient(re);
    finite_result([&cd], "cylinder_drag_coefficient", "reynolds")?;
    Ok(cd)
}

#[pyfunction]
pub fn damping_morison_drag(
    water_density: RealArg,
    drag_coefficient: RealArg,
    area: RealArg,
    speed: RealArg,
) -> PyResult<f64> {
    let water_density = water_density.get("water_density")?;
    let drag_coefficient = drag_coefficient.get("drag_coefficient")?;
    let area = area.get("area")?;
    let speed = speed.get("speed")?;
    let rho = marine_core::environment::check_water_density("water_density", water_density).py()?;
    let (cd, a) = (
        scalar(drag_coefficient, "drag_coefficient")?,
        scalar(area, "area")?,
    );
    for (name, v) in [("drag_coefficient", cd), ("area", a)] {
        if v < 0.0 {
            return Err(marine_err(format!("{name} must be >= 0, got {v}")));
        }
    }
    let f = damping::morison_drag(rho, cd, a, scalar(speed, "speed")?);
    finite_result([&f], "morison_drag", "inputs")?;
    Ok(f)
}

fn member(
    position: &Bound<'_, PyAny>,
    axis: &Bound<'_, PyAny>,
    diameter: f64,
    length: f64,
    drag_coefficient: Option<f64>,
) -> PyResult<MorisonMember<f64>> {
    let cd = match drag_coefficient {
        Some(c) => DragCoefficient::Constant(c),
        None => DragCoefficient::CircularCylinder,
    };
    MorisonMember::new(
        vector(position, "position")?,
        vector(axis, "axis")?,
        diameter,
        length,
        cd,
    )
    .py()
}

/// Validates a Morison member (raises `MarineError` naming the bad argument).
#[pyfunction]
#[pyo3(signature = (position, axis, diameter, length, drag_coefficient = None))]
pub fn morison_member_check(
    position: &Bound<'_, PyAny>,
    axis: &Bound<'_, PyAny>,
    diameter: RealArg,
    length: RealArg,
    drag_coefficient: Option<RealArg>,
) -> PyResult<()> {
    let diameter = diameter.get("diameter")?;
    let length = length.get("length")?;
    let drag_coefficient = RealArg::opt(drag_coefficient, "drag_coefficient")?;
    member(position, axis, diameter, length, drag_coefficient).map(|_| ())
}

#[pyfunction]
#[pyo3(signature = (position, axis, diameter, length, drag_coefficient, nu_r))]
pub fn morison_member_cross_flow_velocity<'py>(
    py: Python<'py>,
    position: &Bound<'py, PyAny>,
    axis: &Bound<'py, PyAny>,
    diameter: RealArg,
    length: RealArg,
    drag_coefficient: Option<RealArg>,
    nu_r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let diameter = diameter.get("diameter")?;
    let length = length.get("length")?;
    let drag_coefficient = RealArg::opt(drag_coefficient, "drag_coefficient")?;
    let m = member(position, axis, diameter, length, drag_coefficient)?;
    Ok(to_py1(
        py,
        &m.cross_flow_velocity(&vector::<6>(nu_r, "nu_r")?),
    ))
}

/// The drag force and moment on the craft at CO, `τ = [F; r × F]` (N, N·m).
#[pyfunction]
#[pyo3(signature = (position, axis, diameter, length, drag_coefficient, nu_r, water_density = None, kinematic_viscosity = None))]
#[allow(clippy::too_many_arguments)]
pub fn morison_member_force<'py>(
    py: Python<'py>,
    position: &Bound<'py, PyAny>,
    axis: &Bound<'py, PyAny>,
    diameter: RealArg,
    length: RealArg,
    drag_coefficient: Option<RealArg>,
    nu_r: &Bound<'py, PyAny>,
    water_density: Option<RealArg>,
    kinematic_viscosity: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let diameter = diameter.get("diameter")?;
    let length = length.get("length")?;
    let drag_coefficient = RealArg::opt(drag_coefficient, "drag_coefficient")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let kinematic_viscosity = RealArg::opt(kinematic_viscosity, "kinematic_viscosity")?;
    let m = member(position, axis, diameter, length, drag_coefficient)?;
    let env = environment(water_density, None, kinematic_viscosity)?;
    Ok(to_py1(py, &m.force(&vector::<6>(nu_r, "nu_r")?, &env)))
}

/// Registers the functions of this file.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add(
        "DEFAULT_ASYMMETRY_TOLERANCE",
        added_mass::DEFAULT_ASYMMETRY_TOLERANCE,
    )?;
    m.add(
        "HEAVE_DAMPING_RATIO",
        damping::time_constants::HEAVE_DAMPING_RATIO,
    )?;
    m.add(
        "CYLINDER_DRAG_REYNOLDS_RANGE",
        damping::morison::CYLINDER_DRAG_REYNOLDS_RANGE,
    )?;
    m.add_function(wrap_pyfunction!(added_mass_new, m)?)?;
    m.add_function(wrap_pyfunction!(added_mass_from_derivatives, m)?)?;
    m.add_function(wrap_pyfunction!(added_mass_from_diagonal_derivatives, m)?)?;
    m.add_function(wrap_pyfunction!(added_mass_coriolis, m)?)?;
    m.add_function(wrap_pyfunction!(added_mass_coriolis_force, m)?)?;
    m.add_function(wrap_pyfunction!(added_mass_forces, m)?)?;
    m.add_function(wrap_pyfunction!(added_mass_kinetic_energy, m)?)?;
    m.add_function(wrap_pyfunction!(added_mass_move, m)?)?;
    m.add_function(wrap_pyfunction!(added_mass_sphere, m)?)?;
    m.add_function(wrap_pyfunction!(added_mass_cylinder, m)?)?;
    m.add_function(wrap_pyfunction!(added_mass_coriolis_without_munk, m)?)?;
    m.add_function(wrap_pyfunction!(added_mass_kirchhoff_component_form, m)?)?;
    m.add_function(wrap_pyfunction!(damping_check_dissipative, m)?)?;
    m.add_function(wrap_pyfunction!(damping_linear_from_derivatives, m)?)?;
    m.add_function(wrap_pyfunction!(damping_about_origin, m)?)?;
    m.add_function(wrap_pyfunction!(damping_from_time_constants_floating, m)?)?;
    m.add_function(wrap_pyfunction!(damping_from_time_constants_submerged, m)?)?;
    m.add_function(wrap_pyfunction!(damping_quadratic_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(damping_quadratic, m)?)?;
    m.add_function(wrap_pyfunction!(damping_mimo_new, m)?)?;
    m.add_function(wrap_pyfunction!(damping_mimo_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(damping_mimo, m)?)?;
    m.add_function(wrap_pyfunction!(damping_mimo_from_diagonal, m)?)?;
    m.add_function(wrap_pyfunction!(damping_maneuvering_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(damping_maneuvering, m)?)?;
    m.add_function(wrap_pyfunction!(damping_maneuvering_to_mimo, m)?)?;
    m.add_function(wrap_pyfunction!(damping_reynolds_number, m)?)?;
    m.add_function(wrap_pyfunction!(damping_cylinder_drag_coefficient, m)?)?;
    m.add_function(wrap_pyfunction!(damping_morison_drag, m)?)?;
    m.add_function(wrap_pyfunction!(morison_member_check, m)?)?;
    m.add_function(wrap_pyfunction!(morison_member_cross_flow_velocity, m)?)?;
    m.add_function(wrap_pyfunction!(morison_member_force, m)?)?;
    Ok(())
}

//! Bindings of `marine_core::hydrodynamics` (coefficients and forces from geometry: spheroid,
//! Lamb's k-factors, Söding's surge added mass, Hoerner and cylinder cross-flow drag, lift and
//! drag, ITTC resistance, surge damping, Wageningen B-series, natural periods).
//!
//! Conversion only. Water density and kinematic viscosity are optional keyword arguments named
//! as the fields of `marine_core::Environment`; `None` takes the core's default. The core names
//! its arguments by their symbols (`L`, `B`, `T`, …); a core error about an argument is
//! prefixed with the Python argument name (`"length: L must be > 0, got -1"`).

use marine_core::Error;
use marine_core::hydrodynamics::{
    self as hd, CrossFlowDragModel, CrossFlowModulusCoefficients, LambFactors,
    LiftDragCoefficients, NaturalPeriods, OpenWater, SurgeDamping, SurgeQuadratic,
};
use marine_core::nalgebra::Matrix6;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyString;

use crate::convert::{
    RealArg, array, core_err, dvector, marine_err, matrix, shape_text, to_py1, to_py2, vector,
};
use crate::hydrostatics::environment;

/// Two 6×6 matrices.
type MatrixPair<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>);

/// The eight modulus coefficients, in the order of [`CrossFlowModulusCoefficients`].
type Modulus = (f64, f64, f64, f64, f64, f64, f64, f64);

/// Maps a core error to `MarineError`, prefixing the Python name of the argument it names
/// (`names` pairs the core's symbol with the Python argument).
fn named(names: &'static [(&'static str, &'static str)]) -> impl Fn(Error) -> PyErr {
    move |e: Error| {
        let symbol = match &e {
            Error::NonFinite { name }
            | Error::OutOfRange { name, .. }
            | Error::Shape { name, .. }
            | Error::Infeasible { name, .. } => Some(*name),
            _ => None,
        };
        match symbol.and_then(|s| names.iter().find(|(sym, _)| *sym == s)) {
            Some((_, py_name)) => marine_err(format!("{py_name}: {e}")),
            None => core_err(e),
        }
    }
}

/// `m = 4/3 π ρ a b²` (kg) of a spheroid with semi-axes `a`, `b` (m).
#[pyfunction]
#[pyo3(signature = (a, b, water_density = None))]
pub fn spheroid_mass(a: RealArg, b: RealArg, water_density: Option<RealArg>) -> PyResult<f64> {
    let a = a.get("a")?;
    let b = b.get("b")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let env = environment(water_density, None, None)?;
    hd::spheroid_mass(a, b, &env).map_err(named(&[]))
}

/// `(M_RB, C_RB(ν₂))` about CO of a homogeneous prolate spheroid (MSS `spheroid`).
#[pyfunction]
#[pyo3(signature = (a, b, nu2, r_bg, water_density = None))]
pub fn spheroid_rigid_body<'py>(
    py: Python<'py>,
    a: RealArg,
    b: RealArg,
    nu2: &Bound<'py, PyAny>,
    r_bg: &Bound<'py, PyAny>,
    water_density: Option<RealArg>,
) -> PyResult<MatrixPair<'py>> {
    let a = a.get("a")?;
    let b = b.get("b")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let env = environment(water_density, None, None)?;
    let (nu2, r_bg) = (vector::<3>(nu2, "nu2")?, vector::<3>(r_bg, "r_bg")?);
    let (m, c) = hd::spheroid_rigid_body(a, b, &nu2, &r_bg, &env).map_err(named(&[]))?;
    Ok((to_py2(py, &m), to_py2(py, &c)))
}

/// Lamb's k-factors `(e, k₁, k₂, k′)` of a prolate spheroid.
#[pyfunction]
pub fn lamb_k_factors(a: RealArg, b: RealArg) -> PyResult<(f64, f64, f64, f64)> {
    let a = a.get("a")?;
    let b = b.get("b")?;
    let LambFactors { e, k1, k2, k_prime } = hd::lamb_k_factors(a, b).map_err(named(&[]))?;
    crate::convert::finite_result([&e, &k1, &k2, &k_prime], "lamb_k_factors", "a and b")?;
    Ok((e, k1, k2, k_prime))
}

/// `M_A` (6×6) of a prolate spheroid (MSS `imlay61`, first output).
#[pyfunction]
#[pyo3(
    signature = (a, b, r44 = RealArg::val(0.0), water_density = None),
    text_signature = "(a, b, r44=0.0, water_density=None)"
)]
pub fn spheroid_added_mass<'py>(
    py: Python<'py>,
    a: RealArg,
    b: RealArg,
    r44: RealArg,
    water_density: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let a = a.get("a")?;
    let b = b.get("b")?;
    let r44 = r44.get("r44")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let env = environment(water_density, None, None)?;
    let m_a = hd::spheroid_added_mass(a, b, r44, &env).map_err(named(&[]))?;
    Ok(to_py2(py, &m_a))
}

/// Söding's surge added mass `A₁₁ = −X_u̇` (kg) (MSS `addedMassSurge`).
#[pyfunction]
#[pyo3(signature = (mass, length, water_density = None))]
pub fn added_mass_surge(
    mass: RealArg,
    length: RealArg,
    water_density: Option<RealArg>,
) -> PyResult<f64> {
    let mass = mass.get("mass")?;
    let length = length.get("length")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let env = environment(water_density, None, None)?;
    hd::added_mass_surge(mass, length, &env).map_err(named(&[("m", "mass"), ("L", "length")]))
}

/// Hoerner's 2-D cross-flow drag coefficient (MSS `Hoerner`).
#[pyfunction]
pub fn hoerner(beam: RealArg, draft: RealArg) -> PyResult<f64> {
    let beam = beam.get("beam")?;
    let draft = draft.get("draft")?;
    hd::hoerner(beam, draft).map_err(named(&[("B", "beam"), ("T", "draft")]))
}

/// 2-D drag coefficient of a finite circular cylinder (MSS `cylinderDrag`).
#[pyfunction]
pub fn cylinder_drag_2d(reynolds: RealArg, slenderness: RealArg) -> PyResult<f64> {
    let reynolds = reynolds.get("reynolds")?;
    let slenderness = slenderness.get("slenderness")?;
    hd::cylinder_drag_2d(reynolds, slenderness)
        .map_err(named(&[("Re", "reynolds"), ("L/D", "slenderness")]))
}

/// `"hoerner"`, `"cylinder"` or a number (a constant `C_d^2D`).
fn drag_model(model: &Bound<'_, PyAny>) -> PyResult<CrossFlowDragModel<f64>> {
    if let Ok(s) = model.cast::<PyString>() {
        let s = s.to_cow()?;
        return match s.as_ref() {
            "hoerner" => Ok(CrossFlowDragModel::Hoerner),
            "cylinder" => Ok(CrossFlowDragModel::Cylinder),
            other => Err(marine_err(format!(
                "model must be 'hoerner', 'cylinder' or a drag coefficient (float), got '{other}'"
            ))),
        };
    }
    // A real number (not a bool); an exception other than a wrong type (a KeyboardInterrupt
    // raised by `__float__`) propagates unchanged.
    match model.extract::<RealArg>()?.get("model") {
        Ok(cd) => Ok(CrossFlowDragModel::Constant(cd)),
        Err(e) if e.is_instance_of::<pyo3::exceptions::PyTypeError>(model.py()) => Err(marine_err(
            "model must be 'hoerner', 'cylinder' or a drag coefficient (float)",
        )),
        Err(e) => Err(e),
    }
}

/// Strip-theory cross-flow drag `[0, Y, Z, 0, M, N]` (MSS `crossFlowDrag`).
#[pyfunction]
#[pyo3(signature = (length, beam, draft, nu_r, model, water_density = None, kinematic_viscosity = None))]
#[allow(clippy::too_many_arguments)]
pub fn cross_flow_drag<'py>(
    py: Python<'py>,
    length: RealArg,
    beam: RealArg,
    draft: RealArg,
    nu_r: &Bound<'py, PyAny>,
    model: &Bound<'py, PyAny>,
    water_density: Option<RealArg>,
    kinematic_viscosity: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let length = length.get("length")?;
    let beam = beam.get("beam")?;
    let draft = draft.get("draft")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let kinematic_viscosity = RealArg::opt(kinematic_viscosity, "kinematic_viscosity")?;
    let env = environment(water_density, None, kinematic_viscosity)?;
    let nu_r = vector::<6>(nu_r, "nu_r")?;
    let model = drag_model(model)?;
    let tau = hd::cross_flow_drag(length, beam, draft, &nu_r, model, &env).map_err(named(&[
        ("L", "length"),
        ("B", "beam"),
        ("T", "draft"),
        ("C_d", "model"),
        ("Re", "nu_r"),
        ("L/D", "length"),
    ]))?;
    Ok(to_py1(py, &tau))
}

/// The 8 modulus coefficients `(Y_|v|v, Y_|v|r, Y_v|r|, Y_|r|r, N_|v|v, N_|v|r, N_v|r|, N_|r|r)`.
#[pyfunction]
#[pyo3(signature = (length, section, water_density = None))]
pub fn cross_flow_modulus_coefficients(
    length: RealArg,
    section: RealArg,
    water_density: Option<RealArg>,
) -> PyResult<Modulus> {
    let length = length.get("length")?;
    let section = section.get("section")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let env = environment(water_density, None, None)?;
    let CrossFlowModulusCoefficients {
        y_vv,
        y_vr,
        y_v_r,
        y_rr,
        n_vv,
        n_vr,
        n_v_r,
        n_rr,
    } = hd::cross_flow_modulus_coefficients(length, section, &env)
        .map_err(named(&[("L", "length")]))?;
    Ok((y_vv, y_vr, y_v_r, y_rr, n_vv, n_vr, n_v_r, n_rr))
}

const LIFT_DRAG_NAMES: &[(&str, &str)] = &[
    ("b", "span"),
    ("S", "area"),
    ("CD_0", "cd0"),
    ("U_r", "u_r"),
];

/// `(C_L, C_D)` at one angle of attack (MSS `coeffLiftDrag`).
#[pyfunction]
#[pyo3(
    signature = (span, area, cd0, alpha, sigma = RealArg::val(0.0)),
    text_signature = "(span, area, cd0, alpha, sigma=0.0)"
)]
pub fn lift_drag_coefficients(
    span: RealArg,
    area: RealArg,
    cd0: RealArg,
    alpha: RealArg,
    sigma: RealArg,
) -> PyResult<(f64, f64)> {
    let span = span.get("span")?;
    let area = area.get("area")?;
    let cd0 = cd0.get("cd0")?;
    let alpha = alpha.get("alpha")?;
    let sigma = sigma.get("sigma")?;
    let LiftDragCoefficients { cl, cd } = hd::lift_drag_coefficients(span, area, cd0, alpha, sigma)
        .map_err(named(LIFT_DRAG_NAMES))?;
    Ok((cl, cd))
}

/// Lift and drag force `[X, 0, Z, 0, 0, 0]` (N) (MSS `forceLiftDrag`).
#[pyfunction]
#[pyo3(
    signature = (span, area, cd0, alpha, u_r, sigma = RealArg::val(0.0), water_density = None),
    text_signature = "(span, area, cd0, alpha, u_r, sigma=0.0, water_density=None)"
)]
#[allow(clippy::too_many_arguments)]
pub fn lift_drag_force<'py>(
    py: Python<'py>,
    span: RealArg,
    area: RealArg,
    cd0: RealArg,
    alpha: RealArg,
    u_r: RealArg,
    sigma: RealArg,
    water_density: Option<RealArg>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let span = span.get("span")?;
    let area = area.get("area")?;
    let cd0 = cd0.get("cd0")?;
    let alpha = alpha.get("alpha")?;
    let u_r = u_r.get("u_r")?;
    let sigma = sigma.get("sigma")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let env = environment(water_density, None, None)?;
    let tau = hd::lift_drag_force(span, area, cd0, alpha, u_r, sigma, &env)
        .map_err(named(LIFT_DRAG_NAMES))?;
    Ok(to_py1(py, &tau))
}

/// ITTC-57 friction coefficient `0.075 / (log₁₀ R_n − 2)²`.
#[pyfunction]
pub fn ittc57_friction_coefficient(reynolds: RealArg) -> PyResult<f64> {
    let reynolds = reynolds.get("reynolds")?;
    hd::ittc57_friction_coefficient(reynolds).map_err(named(&[("Rn", "reynolds")]))
}

/// ITTC surge resistance `X` (N).
#[pyfunction]
#[pyo3(signature = (u_r, length, wetted_surface, form_factor, residual, water_density = None, kinematic_viscosity = None))]
#[allow(clippy::too_many_arguments)]
pub fn ittc_surge_resistance(
    u_r: RealArg,
    length: RealArg,
    wetted_surface: RealArg,
    form_factor: RealArg,
    residual: RealArg,
    water_density: Option<RealArg>,
    kinematic_viscosity: Option<RealArg>,
) -> PyResult<f64> {
    let u_r = u_r.get("u_r")?;
    let length = length.get("length")?;
    let wetted_surface = wetted_surface.get("wetted_surface")?;
    let form_factor = form_factor.get("form_factor")?;
    let residual = residual.get("residual")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let kinematic_viscosity = RealArg::opt(kinematic_viscosity, "kinematic_viscosity")?;
    let env = environment(water_density, None, kinematic_viscosity)?;
    hd::ittc_surge_resistance(u_r, length, wetted_surface, form_factor, residual, &env).map_err(
        named(&[
            ("L", "length"),
            ("S", "wetted_surface"),
            ("k", "form_factor"),
            ("C_R", "residual"),
        ]),
    )
}

/// The modified low-speed ITTC friction coefficient (dimensionless).
#[pyfunction]
#[pyo3(signature = (u_r, u_r_max, length, wetted_surface, frontal_area, current_coefficient, alpha, kinematic_viscosity = None))]
#[allow(clippy::too_many_arguments)]
pub fn modified_ittc_friction_coefficient(
    u_r: RealArg,
    u_r_max: RealArg,
    length: RealArg,
    wetted_surface: RealArg,
    frontal_area: RealArg,
    current_coefficient: RealArg,
    alpha: RealArg,
    kinematic_viscosity: Option<RealArg>,
) -> PyResult<f64> {
    let u_r = u_r.get("u_r")?;
    let u_r_max = u_r_max.get("u_r_max")?;
    let length = length.get("length")?;
    let wetted_surface = wetted_surface.get("wetted_surface")?;
    let frontal_area = frontal_area.get("frontal_area")?;
    let current_coefficient = current_coefficient.get("current_coefficient")?;
    let alpha = alpha.get("alpha")?;
    let kinematic_viscosity = RealArg::opt(kinematic_viscosity, "kinematic_viscosity")?;
    let env = environment(None, None, kinematic_viscosity)?;
    hd::modified_ittc_friction_coefficient(
        u_r,
        u_r_max,
        length,
        wetted_surface,
        frontal_area,
        current_coefficient,
        alpha,
        &env,
    )
    .map_err(named(&[
        ("L", "length"),
        ("S", "wetted_surface"),
        ("A_x", "frontal_area"),
        ("C_X", "current_coefficient"),
    ]))
}

/// Blended surge damping `(X, X_u, X_|u|u)` (MSS `forceSurgeDamping`, which returns
/// `[X, Xuu, Xu]`). `u_max` and `thrust_max` together select the max-thrust quadratic term.
#[pyfunction]
#[pyo3(signature = (u_r, mass, wetted_surface, length, t1, u_max = None, thrust_max = None, water_density = None, kinematic_viscosity = None))]
#[allow(clippy::too_many_arguments)]
pub fn surge_damping(
    u_r: RealArg,
    mass: RealArg,
    wetted_surface: RealArg,
    length: RealArg,
    t1: RealArg,
    u_max: Option<RealArg>,
    thrust_max: Option<RealArg>,
    water_density: Option<RealArg>,
    kinematic_viscosity: Option<RealArg>,
) -> PyResult<(f64, f64, f64)> {
    let u_r = u_r.get("u_r")?;
    let mass = mass.get("mass")?;
    let wetted_surface = wetted_surface.get("wetted_surface")?;
    let length = length.get("length")?;
    let t1 = t1.get("t1")?;
    let u_max = RealArg::opt(u_max, "u_max")?;
    let thrust_max = RealArg::opt(thrust_max, "thrust_max")?;
    let water_density = RealArg::opt(water_density, "water_density")?;
    let kinematic_viscosity = RealArg::opt(kinematic_viscosity, "kinematic_viscosity")?;
    let env = environment(water_density, None, kinematic_viscosity)?;
    let quadratic = match (u_max, thrust_max) {
        (None, None) => SurgeQuadratic::Ittc57,
        (Some(u_max), Some(thrust_max)) => SurgeQuadratic::MaxThrust { u_max, thrust_max },
        (None, Some(_)) => {
            return Err(marine_err("u_max must be given together with thrust_max"));
        }
        (Some(_), None) => {
            return Err(marine_err(
                "thrust_max must be given together with u_max (u_max is used only with thrust_max)",
            ));
        }
    };
    let SurgeDamping { x, x_u, x_uu } =
        hd::surge_damping(u_r, mass, wetted_surface, length, t1, quadratic, &env).map_err(
            named(&[
                ("m", "mass"),
                ("S", "wetted_surface"),
                ("L", "length"),
                ("T1", "t1"),
            ]),
        )?;
    Ok((x, x_u, x_uu))
}

/// Wageningen B-series `(K_T, K_Q)` (MSS `wageningen`).
#[pyfunction]
pub fn wageningen(
    j: RealArg,
    pitch_ratio: RealArg,
    area_ratio: RealArg,
    blades: RealArg,
) -> PyResult<(f64, f64)> {
    let j = j.get("j")?;
    let pitch_ratio = pitch_ratio.get("pitch_ratio")?;
    let area_ratio = area_ratio.get("area_ratio")?;
    let blades = blades.get("blades")?;
    let OpenWater { kt, kq } = hd::wageningen(j, pitch_ratio, area_ratio, blades).map_err(
        named(&[("Ja, PD, AEAO, z", "j, pitch_ratio, area_ratio, blades")]),
    )?;
    Ok((kt, kq))
}

/// A stack of `n` 6×6 matrices, shape `(n, 6, 6)`.
fn matrices6(obj: &Bound<'_, PyAny>, name: &str, n: usize) -> PyResult<Vec<Matrix6<f64>>> {
    let (shape, data) = array(obj, name)?;
    if shape != [n, 6, 6] {
        return Err(marine_err(format!(
            "{name} must have shape ({n}, 6, 6) (one 6x6 matrix per frequency), got {}",
            shape_text(&shape)
        )));
    }
    Ok(data.chunks_exact(36).map(Matrix6::from_row_slice).collect())
}

/// Natural periods, damping ratios and frequencies in heave, roll, pitch (MSS `vesselPeriods`,
/// `'decoupled'`): `(T, ζ, ω_d, ωₙ)`, each shape `(3,)`.
#[pyfunction]
#[allow(clippy::type_complexity)]
pub fn vessel_periods<'py>(
    py: Python<'py>,
    w: &Bound<'py, PyAny>,
    m_rb: &Bound<'py, PyAny>,
    a_w: &Bound<'py, PyAny>,
    b_w: &Bound<'py, PyAny>,
    c: &Bound<'py, PyAny>,
) -> PyResult<(
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
)> {
    let w = dvector(w, "w")?;
    let n = w.len();
    let m_rb = matrix::<6, 6>(m_rb, "m_rb")?;
    let a_w = matrices6(a_w, "a_w", n)?;
    let b_w = matrices6(b_w, "b_w", n)?;
    let c = matrix::<6, 6>(c, "c")?;
    let NaturalPeriods {
        periods,
        zeta,
        omega,
        omega_n,
    } = hd::vessel_periods(w.as_slice(), &m_rb, &a_w, &b_w, &c).map_err(named(&[
        ("MRB", "m_rb"),
        ("Aw", "a_w"),
        ("Bw", "b_w"),
        ("C", "c"),
    ]))?;
    Ok((
        to_py1(py, &periods),
        to_py1(py, &zeta),
        to_py1(py, &omega),
        to_py1(py, &omega_n),
    ))
}

/// Natural periods by MSS's `'coupled'` method of `vesselPeriods` (generalised eigenproblem
/// `C x = lambda (MRB + A(w)) x`): `(T, zeta, omega_d, omega_n)`, each shape `(3,)`.
#[pyfunction]
#[allow(clippy::type_complexity)]
pub fn vessel_periods_coupled<'py>(
    py: Python<'py>,
    w: &Bound<'py, PyAny>,
    m_rb: &Bound<'py, PyAny>,
    a_w: &Bound<'py, PyAny>,
    b_w: &Bound<'py, PyAny>,
    c: &Bound<'py, PyAny>,
) -> PyResult<(
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
)> {
    let w = dvector(w, "w")?;
    let n = w.len();
    let m_rb = matrix::<6, 6>(m_rb, "m_rb")?;
    let a_w = matrices6(a_w, "a_w", n)?;
    let b_w = matrices6(b_w, "b_w", n)?;
    let c = matrix::<6, 6>(c, "c")?;
    let NaturalPeriods {
        periods,
        zeta,
        omega,
        omega_n,
    } = hd::vessel_periods_coupled(w.as_slice(), &m_rb, &a_w, &b_w, &c).map_err(named(&[
        ("MRB", "m_rb"),
        ("Aw", "a_w"),
        ("Bw", "b_w"),
        ("C", "c"),
    ]))?;
    Ok((
        to_py1(py, &periods),
        to_py1(py, &zeta),
        to_py1(py, &omega),
        to_py1(py, &omega_n),
    ))
}

/// Modal properties of `M nu_dot + D nu + G eta = 0` (MSS `modalFromMDG`):
/// `(time_constants [T1, T2, T6], natural_frequencies [w3, w4, w5], damping_ratios)`.
#[pyfunction]
#[allow(clippy::type_complexity)]
pub fn modal_from_mdg<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    d: &Bound<'py, PyAny>,
    g: &Bound<'py, PyAny>,
) -> PyResult<(
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
)> {
    let m = matrix::<6, 6>(m, "M")?;
    let d = matrix::<6, 6>(d, "D")?;
    let g = matrix::<6, 6>(g, "G")?;
    let p = hd::modal_from_mdg(&m, &d, &g).map_err(core_err)?;
    Ok((
        to_py1(py, &p.time_constants),
        to_py1(py, &p.natural_frequencies),
        to_py1(py, &p.damping_ratios),
    ))
}

/// Registers the functions of this file.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(spheroid_mass, m)?)?;
    m.add_function(wrap_pyfunction!(spheroid_rigid_body, m)?)?;
    m.add_function(wrap_pyfunction!(lamb_k_factors, m)?)?;
    m.add_function(wrap_pyfunction!(spheroid_added_mass, m)?)?;
    m.add_function(wrap_pyfunction!(added_mass_surge, m)?)?;
    m.add_function(wrap_pyfunction!(hoerner, m)?)?;
    m.add_function(wrap_pyfunction!(cylinder_drag_2d, m)?)?;
    m.add_function(wrap_pyfunction!(cross_flow_drag, m)?)?;
    m.add_function(wrap_pyfunction!(cross_flow_modulus_coefficients, m)?)?;
    m.add_function(wrap_pyfunction!(lift_drag_coefficients, m)?)?;
    m.add_function(wrap_pyfunction!(lift_drag_force, m)?)?;
    m.add_function(wrap_pyfunction!(ittc57_friction_coefficient, m)?)?;
    m.add_function(wrap_pyfunction!(ittc_surge_resistance, m)?)?;
    m.add_function(wrap_pyfunction!(modified_ittc_friction_coefficient, m)?)?;
    m.add_function(wrap_pyfunction!(surge_damping, m)?)?;
    m.add_function(wrap_pyfunction!(wageningen, m)?)?;
    m.add_function(wrap_pyfunction!(vessel_periods, m)?)?;
    m.add_function(wrap_pyfunction!(vessel_periods_coupled, m)?)?;
    m.add_function(wrap_pyfunction!(modal_from_mdg, m)?)?;
    Ok(())
}

//! Binding of the offshore supply vessel (`marine_core::models::osv`). Only conversions: every
//! parameter of `OsvParameters` is an optional keyword argument (`None` keeps MSS's value).

use marine_core::models::osv::{Osv as CoreOsv, OsvParameters};
use marine_core::nalgebra::SVector;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, matrix, scalar, to_py1, vector};
use crate::models::common::{
    Args, Env, VESSEL_ENV, env_args, env_repr, environment, model_methods,
};

/// The offshore supply vessel (see `marine_dynamics.models.osv`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Osv", frozen)]
pub struct Osv {
    pub(crate) model: CoreOsv<f64>,
}

fn opt_vec<const N: usize>(
    v: Option<&Bound<'_, PyAny>>,
    name: &str,
    default: SVector<f64, N>,
) -> PyResult<SVector<f64, N>> {
    match v {
        Some(v) => vector(v, name),
        None => Ok(default),
    }
}

fn opt_scalar(v: Option<f64>, name: &str, default: f64) -> PyResult<f64> {
    match v {
        Some(v) => scalar(v, name),
        None => Ok(default),
    }
}

model_methods! {
    impl Osv {
        speed:
            /// `U = sqrt(u^2 + v^2)` (m/s).
            fixed(12);
        matrices: [
            /// `M = M_RB + M_A`, shape (6, 6).
            mass_matrix,
            /// `D` with `D[0, 0] = 0`, shape (6, 6).
            damping_matrix,
            /// `G`, shape (6, 6).
            restoring_matrix,
        ];
        getters: [
            /// The mass `m` (kg).
            mass: f64,
            /// `(GM_T, GM_L)` (m).
            metacentric_heights: (f64, f64) = |m| {
                let g = m.metacentric_heights();
                (g[0], g[1])
            },
        ];
    }

    #[new]
    #[pyo3(signature = (
        water_density = None,
        gravity = None,
        current_speed = 0.0,
        current_direction = 0.0,
        current_vertical = 0.0,
        *,
        length = None,
        beam = None,
        draft = None,
        block_coefficient = None,
        waterplane_coefficient = None,
        lcf = None,
        max_speed = None,
        r_bg = None,
        radii_of_gyration = None,
        added_mass = None,
        time_constants = None,
        damping_ratios = None,
        max_thrust = None,
        max_shaft_speed = None,
        thruster_x = None,
        thruster_y = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        water_density: Option<f64>,
        gravity: Option<f64>,
        current_speed: f64,
        current_direction: f64,
        current_vertical: f64,
        length: Option<f64>,
        beam: Option<f64>,
        draft: Option<f64>,
        block_coefficient: Option<f64>,
        waterplane_coefficient: Option<f64>,
        lcf: Option<f64>,
        max_speed: Option<f64>,
        r_bg: Option<&Bound<'_, PyAny>>,
        radii_of_gyration: Option<&Bound<'_, PyAny>>,
        added_mass: Option<&Bound<'_, PyAny>>,
        time_constants: Option<&Bound<'_, PyAny>>,
        damping_ratios: Option<&Bound<'_, PyAny>>,
        max_thrust: Option<&Bound<'_, PyAny>>,
        max_shaft_speed: Option<&Bound<'_, PyAny>>,
        thruster_x: Option<&Bound<'_, PyAny>>,
        thruster_y: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let current = [current_speed, current_direction, current_vertical];
        let env = environment(water_density, gravity, None, current)?;
        let d = OsvParameters::<f64>::default();
        let p = OsvParameters {
            length: opt_scalar(length, "length", d.length)?,
            beam: opt_scalar(beam, "beam", d.beam)?,
            draft: opt_scalar(draft, "draft", d.draft)?,
            block_coefficient: opt_scalar(
                block_coefficient,
                "block_coefficient",
                d.block_coefficient,
            )?,
            waterplane_coefficient: opt_scalar(
                waterplane_coefficient,
                "waterplane_coefficient",
                d.waterplane_coefficient,
            )?,
            lcf: opt_scalar(lcf, "lcf", d.lcf)?,
            max_speed: opt_scalar(max_speed, "max_speed", d.max_speed)?,
            r_bg: opt_vec(r_bg, "r_bg", d.r_bg)?,
            radii_of_gyration: opt_vec(
                radii_of_gyration,
                "radii_of_gyration",
                d.radii_of_gyration,
            )?,
            added_mass: match added_mass {
                Some(a) => matrix::<6, 6>(a, "added_mass")?,
                None => d.added_mass,
            },
            time_constants: opt_vec(time_constants, "time_constants", d.time_constants)?,
            damping_ratios: opt_vec(damping_ratios, "damping_ratios", d.damping_ratios)?,
            max_thrust: opt_vec(max_thrust, "max_thrust", d.max_thrust)?,
            max_shaft_speed: opt_vec(max_shaft_speed, "max_shaft_speed", d.max_shaft_speed)?,
            thruster_x: opt_vec(thruster_x, "thruster_x", d.thruster_x)?,
            thruster_y: opt_vec(thruster_y, "thruster_y", d.thruster_y)?,
        };
        Self {
            model: CoreOsv::new(p, env).py()?,
        }
        .init(py)
    }

    /// The thrust `[X, Y, 0, 0, 0, N]` for `u`, shape (6,).
    fn thrust<'py>(
        &self,
        py: Python<'py>,
        u: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let u: SVector<f64, 6> = vector(u, "u")?;
        Ok(to_py1(py, &self.model.thrust(&u).py()?))
    }

    #[getter]
    fn thruster_coefficients<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_py1(py, self.model.thruster_coefficients())
    }
}

impl crate::models::Row for Osv {
    const ENV: &'static [Env] = VESSEL_ENV;

    fn repr_string(&self) -> String {
        let p = self.model.parameters();
        format!(
            "Osv(length={}, beam={}, draft={}, block_coefficient={}, {})",
            p.length,
            p.beam,
            p.draft,
            p.block_coefficient,
            // The vertical current is not in the `repr` (a surface vessel).
            env_repr(self.model.environment(), &Self::ENV[..4])
        )
    }

    fn args<'py>(&self, py: Python<'py>) -> Args<'py> {
        let p = self.model.parameters();
        let args = PyTuple::new(py, env_args(py, self.model.environment(), Self::ENV)?)?;
        // Keyword-only parameters travel as the state of a helper: `functools.partial`.
        let kwargs = pyo3::types::PyDict::new(py);
        kwargs.set_item("length", p.length)?;
        kwargs.set_item("beam", p.beam)?;
        kwargs.set_item("draft", p.draft)?;
        kwargs.set_item("block_coefficient", p.block_coefficient)?;
        kwargs.set_item("waterplane_coefficient", p.waterplane_coefficient)?;
        kwargs.set_item("lcf", p.lcf)?;
        kwargs.set_item("max_speed", p.max_speed)?;
        kwargs.set_item("r_bg", p.r_bg.as_slice().to_vec())?;
        kwargs.set_item("radii_of_gyration", p.radii_of_gyration.as_slice().to_vec())?;
        let rows: Vec<Vec<f64>> = (0..6)
            .map(|i| (0..6).map(|j| p.added_mass[(i, j)]).collect())
            .collect();
        kwargs.set_item("added_mass", rows)?;
        kwargs.set_item("time_constants", p.time_constants.as_slice().to_vec())?;
        kwargs.set_item("damping_ratios", p.damping_ratios.as_slice().to_vec())?;
        kwargs.set_item("max_thrust", p.max_thrust.as_slice().to_vec())?;
        kwargs.set_item("max_shaft_speed", p.max_shaft_speed.as_slice().to_vec())?;
        kwargs.set_item("thruster_x", p.thruster_x.as_slice().to_vec())?;
        kwargs.set_item("thruster_y", p.thruster_y.as_slice().to_vec())?;
        Ok((args, Some(kwargs)))
    }
}

impl Osv {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The offshore supply vessel (see ``marine_dynamics.models.osv``); immutable, pickles."""

    def __new__(
        cls,
        {environment}
        *,
        length: float | None = None,
        beam: float | None = None,
        draft: float | None = None,
        block_coefficient: float | None = None,
        waterplane_coefficient: float | None = None,
        lcf: float | None = None,
        max_speed: float | None = None,
        r_bg: ArrayLike | None = None,
        radii_of_gyration: ArrayLike | None = None,
        added_mass: ArrayLike | None = None,
        time_constants: ArrayLike | None = None,
        damping_ratios: ArrayLike | None = None,
        max_thrust: ArrayLike | None = None,
        max_shaft_speed: ArrayLike | None = None,
        thruster_x: ArrayLike | None = None,
        thruster_y: ArrayLike | None = None,
    ) -> Osv: ...
    def thrust(self, u: ArrayLike) -> _F:
        """``[X, Y, 0, 0, 0, N]`` (N, N m), shape (6,)."""
    @property
    def thruster_coefficients(self) -> _F:
        """``K_i = T_max,i / n_max,i^2``, shape (4,)."""
"#;
}

//! Binding of the REMUS 100 AUV (`marine_core::models::remus100`).
//!
//! Only conversions: the physics lives in `marine_core::models::remus100`. The environment is
//! given as optional keyword arguments named after the fields of `marine_core::Environment`
//! (`None` takes the core's default) plus the three current components.

use marine_core::models::remus100::Remus100 as CoreRemus100;
use marine_core::nalgebra::Vector3;
use marine_core::{Current, Environment};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, marine_err, scalar, to_py1, to_py2, vector};
use crate::hydrostatics::environment;
use crate::models::{FormState, form_state};

/// The REMUS 100 AUV (see `marine_dynamics.models.remus100`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Remus100", frozen)]
pub struct Remus100 {
    pub(crate) model: CoreRemus100<f64>,
}

impl Remus100 {
    /// The core model.
    pub fn core(&self) -> &CoreRemus100<f64> {
        &self.model
    }

    fn env(&self) -> &Environment<f64> {
        self.model.environment()
    }

    /// The `repr` text.
    pub fn repr_string(&self) -> String {
        let e = self.env();
        format!(
            "Remus100(water_density={}, gravity={}, kinematic_viscosity={}, current_speed={}, \
             current_direction={}, current_vertical={})",
            e.water_density,
            e.gravity,
            e.kinematic_viscosity,
            e.current.speed,
            e.current.direction,
            e.current.vertical
        )
    }
}

/// A state argument of shape (12,) or (13,).
type State = FormState<12, 13>;

fn state(x: &Bound<'_, PyAny>, name: &str) -> PyResult<State> {
    form_state(x, name, "[eta; nu]")
}

#[pymethods]
impl Remus100 {
    #[new]
    #[pyo3(signature = (
        water_density = None,
        gravity = None,
        kinematic_viscosity = None,
        current_speed = 0.0,
        current_direction = 0.0,
        current_vertical = 0.0
    ))]
    fn new(
        py: Python<'_>,
        water_density: Option<f64>,
        gravity: Option<f64>,
        kinematic_viscosity: Option<f64>,
        current_speed: f64,
        current_direction: f64,
        current_vertical: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let mut env = environment(water_density, gravity, kinematic_viscosity)?;
        env.current = Current {
            speed: scalar(current_speed, "current_speed")?,
            direction: scalar(current_direction, "current_direction")?,
            vertical: scalar(current_vertical, "current_vertical")?,
        };
        if current_speed < 0.0 {
            return Err(marine_err(format!(
                "current_speed must be >= 0, got {current_speed}"
            )));
        }
        let model = CoreRemus100::new(env).py()?;
        Self { model }.init(py)
    }

    /// The speed `U = |[u, v, w]|` (m/s) of a 12- or 13-state `x`.
    fn speed(&self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(match state(x, "x")? {
            FormState::Euler(x) => self.model.speed(&x),
            FormState::Quaternion(x) => self.model.speed(&x),
        })
    }

    /// `M = M_RB + M_A`, shape (6, 6).
    fn mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.mass_matrix())
    }

    /// `u` saturated to the input limits.
    fn saturate<'py>(
        &self,
        py: Python<'py>,
        u: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let u: Vector3<f64> = vector(u, "u")?;
        Ok(to_py1(py, &self.model.saturate(&u)))
    }

    /// `(delta_max, n_max)` in rad and rad/s.
    #[getter]
    fn input_limits(&self) -> (f64, f64) {
        self.model.input_limits()
    }

    /// `W = B` (N).
    #[getter]
    fn weight(&self) -> f64 {
        self.model.weight()
    }

    #[getter]
    fn kinematic_viscosity(&self) -> f64 {
        self.env().kinematic_viscosity
    }
}

impl crate::models::Row for Remus100 {
    fn repr_string(&self) -> String {
        Remus100::repr_string(self)
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let e = self.env();
        let args = PyTuple::new(
            py,
            [
                e.water_density,
                e.gravity,
                e.kinematic_viscosity,
                e.current.speed,
                e.current.direction,
                e.current.vertical,
            ],
        )?;
        Ok((args, None))
    }
}

impl Remus100 {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The REMUS 100 AUV (see ``marine_dynamics.models.remus100``); immutable, pickles."""

    def __new__(
        cls,
        water_density: float | None = None,
        gravity: float | None = None,
        kinematic_viscosity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
        current_vertical: float = 0.0,
    ) -> Remus100: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = |[u, v, w]|`` (m/s) of a 12- or 13-state ``x``."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6)."""
    def saturate(self, u: ArrayLike) -> _F:
        """``u`` clipped to the input limits, shape (3,)."""
    @property
    def input_limits(self) -> tuple[float, float]:
        """``(delta_max, n_max)`` (rad, rad/s)."""
    @property
    def weight(self) -> float:
        """``W = B`` (N)."""
    @property
    def kinematic_viscosity(self) -> float: ...
"#;
}

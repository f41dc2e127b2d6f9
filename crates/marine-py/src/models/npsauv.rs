//! Binding of the NPS AUV II (`marine_core::models::npsauv`).
//!
//! Only conversions: the physics lives in `marine_core::models::npsauv`. The environment is
//! given as optional keyword arguments (`None` takes the core's default) plus the current.

use marine_core::models::npsauv::NpsAuv as CoreNpsAuv;
use marine_core::nalgebra::SVector;
use marine_core::{Current, Environment};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, marine_err, scalar, to_py1, to_py2, vector};
use crate::hydrostatics::environment;
use crate::models::{FormState, form_state};

/// The NPS AUV II (see `marine_dynamics.models.npsauv`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "NpsAuv", frozen)]
pub struct NpsAuv {
    pub(crate) model: CoreNpsAuv<f64>,
}

impl NpsAuv {
    fn env(&self) -> &Environment<f64> {
        self.model.environment()
    }
}

/// A state argument of shape (17,) or (18,).
type State = FormState<17, 18>;

fn state(x: &Bound<'_, PyAny>, name: &str) -> PyResult<State> {
    form_state(x, name, "[eta; nu; delta]")
}

#[pymethods]
impl NpsAuv {
    #[new]
    #[pyo3(signature = (
        water_density = None,
        gravity = None,
        current_speed = 0.0,
        current_direction = 0.0,
        current_vertical = 0.0
    ))]
    fn new(
        py: Python<'_>,
        water_density: Option<f64>,
        gravity: Option<f64>,
        current_speed: f64,
        current_direction: f64,
        current_vertical: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let mut env = environment(water_density, gravity, None)?;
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
        Self {
            model: CoreNpsAuv::new(env).py()?,
        }
        .init(py)
    }

    /// The speed `U = |[u, v, w]|` (m/s).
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

    /// MSS's `B_delta`, shape (2, 4).
    fn pitch_yaw_input_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, &self.model.pitch_yaw_input_matrix())
    }

    /// Actuator states or commands saturated to the limits, shape (5,).
    fn saturate<'py>(
        &self,
        py: Python<'py>,
        delta: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let d: SVector<f64, 5> = vector(delta, "delta")?;
        Ok(to_py1(py, &self.model.saturate(&d)))
    }

    /// `[20 deg x 4 (rad), 1500 rpm (rad/s)]`.
    #[getter]
    fn actuator_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_py1(py, self.model.actuator_limits())
    }

    #[getter]
    fn actuator_time_constant(&self) -> f64 {
        self.model.actuator_time_constant()
    }
}

impl crate::models::Row for NpsAuv {
    fn repr_string(&self) -> String {
        let e = self.env();
        format!(
            "NpsAuv(water_density={}, gravity={}, current_speed={}, current_direction={}, \
             current_vertical={})",
            e.water_density, e.gravity, e.current.speed, e.current.direction, e.current.vertical
        )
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
                e.current.speed,
                e.current.direction,
                e.current.vertical,
            ],
        )?;
        Ok((args, None))
    }
}

impl NpsAuv {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The NPS AUV II (see ``marine_dynamics.models.npsauv``); immutable, pickles."""

    def __new__(
        cls,
        water_density: float | None = None,
        gravity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
        current_vertical: float = 0.0,
    ) -> NpsAuv: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = |[u, v, w]|`` (m/s)."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6)."""
    def pitch_yaw_input_matrix(self) -> _F:
        """MSS's ``B_delta``, shape (2, 4)."""
    def saturate(self, delta: ArrayLike) -> _F:
        """Actuator values clipped to the limits, shape (5,)."""
    @property
    def actuator_limits(self) -> _F:
        """``[20 deg x 4 (rad), 1500 rpm (rad/s)]``."""
    @property
    def actuator_time_constant(self) -> float:
        """0.1 s."""
"#;
}

//! Binding of the Otter USV (`marine_core::models::otter`).
//!
//! Only conversions: the physics lives in `marine_core::models::otter`. The environment is given
//! as optional keyword arguments (`None` takes the core's default) plus the current components.

use marine_core::models::otter::Otter as CoreOtter;
use marine_core::nalgebra::Vector3;
use marine_core::{Current, Environment};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, marine_err, scalar, to_py1, to_py2, vector};
use crate::hydrostatics::environment;
use crate::models::{FormState, form_state};

/// The Otter USV (see `marine_dynamics.models.otter`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Otter", frozen)]
pub struct Otter {
    pub(crate) model: CoreOtter<f64>,
}

impl Otter {
    fn env(&self) -> &Environment<f64> {
        self.model.environment()
    }
}

/// A state argument of shape (14,) or (15,).
type State = FormState<14, 15>;

fn state(x: &Bound<'_, PyAny>, name: &str) -> PyResult<State> {
    form_state(x, name, "[eta; nu; n1, n2]")
}

#[pymethods]
impl Otter {
    #[new]
    #[pyo3(signature = (
        payload_mass = 25.0,
        payload_position = None,
        water_density = None,
        gravity = None,
        current_speed = 0.0,
        current_direction = 0.0,
        current_vertical = 0.0,
        propeller_time_constant = 0.1
    ))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        payload_mass: f64,
        payload_position: Option<&Bound<'_, PyAny>>,
        water_density: Option<f64>,
        gravity: Option<f64>,
        current_speed: f64,
        current_direction: f64,
        current_vertical: f64,
        propeller_time_constant: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let mut env = environment(water_density, gravity, None)?;
        if current_speed < 0.0 {
            return Err(marine_err(format!(
                "current_speed must be >= 0, got {current_speed}"
            )));
        }
        env.current = Current {
            speed: scalar(current_speed, "current_speed")?,
            direction: scalar(current_direction, "current_direction")?,
            vertical: scalar(current_vertical, "current_vertical")?,
        };
        let rp: Vector3<f64> = match payload_position {
            Some(p) => vector(p, "payload_position")?,
            None => Vector3::zeros(),
        };
        let model = CoreOtter::new(payload_mass, rp, env)
            .py()?
            .with_propeller_time_constant(propeller_time_constant)
            .py()?;
        Self { model }.init(py)
    }

    /// The speed `U = |[u, v, w]|` (m/s) of a 14- or 15-state `x`.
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

    /// The linear restoring matrix `G`, shape (6, 6).
    fn restoring_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.restoring_matrix())
    }

    /// MSS's `B_prop`, shape (2, 2).
    fn input_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, &self.model.input_matrix())
    }

    /// `(n_min, n_max)` (rad/s).
    #[getter]
    fn propeller_limits(&self) -> (f64, f64) {
        self.model.propeller_limits()
    }

    #[getter]
    fn propeller_time_constant(&self) -> f64 {
        self.model.propeller_lag().time_constant()
    }

    #[getter]
    fn payload_mass(&self) -> f64 {
        self.model.payload().0
    }

    #[getter]
    fn payload_position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_py1(py, self.model.payload().1)
    }

    /// Draft `T` (m).
    #[getter]
    fn draft(&self) -> f64 {
        self.model.draft()
    }
}

impl crate::models::Row for Otter {
    fn repr_string(&self) -> String {
        let e = self.env();
        let (mp, rp) = self.model.payload();
        format!(
            "Otter(payload_mass={mp}, payload_position=[{}, {}, {}], water_density={}, \
             gravity={}, current_speed={}, current_direction={}, current_vertical={}, \
             propeller_time_constant={})",
            rp.x,
            rp.y,
            rp.z,
            e.water_density,
            e.gravity,
            e.current.speed,
            e.current.direction,
            e.current.vertical,
            self.model.propeller_lag().time_constant()
        )
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let s = self;
        let e = s.env();
        let (mp, rp) = s.model.payload();
        let args = (
            mp,
            vec![rp.x, rp.y, rp.z],
            e.water_density,
            e.gravity,
            e.current.speed,
            e.current.direction,
            e.current.vertical,
            s.model.propeller_lag().time_constant(),
        )
            .into_pyobject(py)?;
        Ok((args, None))
    }
}

impl Otter {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The Otter USV (see ``marine_dynamics.models.otter``); immutable, pickles."""

    def __new__(
        cls,
        payload_mass: float = 25.0,
        payload_position: ArrayLike | None = None,
        water_density: float | None = None,
        gravity: float | None = None,
        current_speed: float = 0.0,
        current_direction: float = 0.0,
        current_vertical: float = 0.0,
        propeller_time_constant: float = 0.1,
    ) -> Otter: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = |[u, v, w]|`` (m/s) of a 14- or 15-state ``x``."""
    def mass_matrix(self) -> _F:
        """``M = M_RB + M_A``, shape (6, 6)."""
    def restoring_matrix(self) -> _F:
        """The linear restoring matrix ``G``, shape (6, 6)."""
    def input_matrix(self) -> _F:
        """MSS's ``B_prop``, shape (2, 2)."""
    @property
    def propeller_limits(self) -> tuple[float, float]:
        """``(n_min, n_max)`` (rad/s)."""
    @property
    def propeller_time_constant(self) -> float: ...
    @property
    def payload_mass(self) -> float: ...
    @property
    def payload_position(self) -> _F: ...
    @property
    def draft(self) -> float:
        """Draft ``T`` (m)."""
"#;
}

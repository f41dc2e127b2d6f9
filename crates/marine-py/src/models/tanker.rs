//! Binding of the Van Berlekom & Goddard tanker (`marine_core::models::tanker`).
//!
//! Only conversions: the physics lives in `marine_core::models::tanker`.

use marine_core::Environment;
use marine_core::models::tanker::{self, Tanker as CoreTanker};
use marine_core::nalgebra::SVector;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, marine_err, vector};

/// The Esso 190 000 dwt tanker (see `marine_dynamics.models.tanker`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Tanker", frozen)]
pub struct Tanker {
    pub(crate) model: CoreTanker<f64>,
}

#[pymethods]
impl Tanker {
    #[new]
    #[pyo3(signature = (water_depth = f64::INFINITY))]
    fn new(py: Python<'_>, water_depth: f64) -> PyResult<pyo3::PyClassInitializer<Self>> {
        if water_depth.is_nan() {
            return Err(marine_err("water_depth must be a number, got nan"));
        }
        let env = Environment {
            water_depth,
            ..Default::default()
        };
        Self {
            model: CoreTanker::new(env).py()?,
        }
        .init(py)
    }

    /// `U = sqrt(u^2 + v^2)` (m/s).
    fn speed(&self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        let x: SVector<f64, 8> = vector(x, "x")?;
        Ok(self.model.speed(&x))
    }

    #[getter]
    fn water_depth(&self) -> f64 {
        self.model.environment().water_depth
    }

    /// `z = T / (h - T)` (0 in deep water).
    #[getter]
    fn depth_parameter(&self) -> f64 {
        self.model.depth_parameter()
    }

    #[getter]
    fn length(&self) -> f64 {
        self.model.length()
    }

    #[getter]
    fn draft(&self) -> f64 {
        tanker::DRAFT
    }

    #[getter]
    fn max_rudder_angle(&self) -> f64 {
        self.model.max_rudder_angle()
    }

    #[getter]
    fn max_rudder_rate(&self) -> f64 {
        self.model.max_rudder_rate()
    }

    #[getter]
    fn max_shaft_speed(&self) -> f64 {
        self.model.max_shaft_speed()
    }
}

impl crate::models::Row for Tanker {
    fn repr_string(&self) -> String {
        format!(
            "Tanker(water_depth={})",
            self.model.environment().water_depth
        )
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let args = (self.model.environment().water_depth,).into_pyobject(py)?;
        Ok((args, None))
    }
}

impl Tanker {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The Van Berlekom & Goddard tanker (see ``marine_dynamics.models.tanker``); pickles."""

    def __new__(cls, water_depth: float = ...) -> Tanker: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(u^2 + v^2)`` (m/s)."""
    @property
    def water_depth(self) -> float: ...
    @property
    def depth_parameter(self) -> float:
        """``z = T / (h - T)`` (0 in deep water)."""
    @property
    def length(self) -> float: ...
    @property
    def draft(self) -> float: ...
    @property
    def max_rudder_angle(self) -> float: ...
    @property
    def max_rudder_rate(self) -> float: ...
    @property
    def max_shaft_speed(self) -> float: ...
"#;
}

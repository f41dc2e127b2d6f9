//! Binding of the Mariner-class cargo ship (`marine_core::models::mariner`).
//!
//! Only conversions: the physics lives in `marine_core::models::mariner`.

use marine_core::models::mariner::Mariner as CoreMariner;
use marine_core::nalgebra::SVector;
use numpy::PyArray2;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, to_py2, vector};

/// The Mariner-class cargo ship (see `marine_dynamics.models.mariner`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Mariner", frozen)]
pub struct Mariner {
    pub(crate) model: CoreMariner<f64>,
}

#[pymethods]
impl Mariner {
    #[new]
    #[pyo3(signature = (u0 = 7.7175))]
    fn new(py: Python<'_>, u0: f64) -> PyResult<pyo3::PyClassInitializer<Self>> {
        Self {
            model: CoreMariner::new(u0).py()?,
        }
        .init(py)
    }

    /// `U = sqrt(u^2 + v^2)` (m/s).
    fn speed(&self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        let x: SVector<f64, 7> = vector(x, "x")?;
        Ok(self.model.speed(&x))
    }

    /// The non-dimensional mass matrix, shape (3, 3).
    fn mass_matrix_prime<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.mass_matrix_prime())
    }

    #[getter]
    fn nominal_speed(&self) -> f64 {
        self.model.nominal_speed()
    }

    #[getter]
    fn length(&self) -> f64 {
        self.model.length()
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
    fn rudder_time_constant(&self) -> f64 {
        self.model.rudder().time_constant
    }
}

impl crate::models::Row for Mariner {
    fn repr_string(&self) -> String {
        format!("Mariner(u0={})", self.model.nominal_speed())
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let args = (self.model.nominal_speed(),).into_pyobject(py)?;
        Ok((args, None))
    }
}

impl Mariner {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The Mariner-class cargo ship (see ``marine_dynamics.models.mariner``); pickles."""

    def __new__(cls, u0: float = 7.7175) -> Mariner: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(u^2 + v^2)`` (m/s)."""
    def mass_matrix_prime(self) -> _F:
        """The non-dimensional mass matrix, shape (3, 3)."""
    @property
    def nominal_speed(self) -> float: ...
    @property
    def length(self) -> float: ...
    @property
    def max_rudder_angle(self) -> float: ...
    @property
    def max_rudder_rate(self) -> float: ...
    @property
    def rudder_time_constant(self) -> float: ...
"#;
}

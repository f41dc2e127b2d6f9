//! Binding of the DSRV pitch-plane model (`marine_core::models::dsrv`). Only conversions.

use marine_core::models::dsrv::Dsrv as CoreDsrv;
use marine_core::nalgebra::SVector;
use numpy::PyArray2;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, scalar, to_py2, vector};

/// The DSRV in the pitch plane (see `marine_dynamics.models.dsrv`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Dsrv", frozen)]
pub struct Dsrv {
    pub(crate) model: CoreDsrv<f64>,
}

#[pymethods]
impl Dsrv {
    #[new]
    #[pyo3(signature = (cruise_speed = 4.11))]
    fn new(py: Python<'_>, cruise_speed: f64) -> PyResult<pyo3::PyClassInitializer<Self>> {
        Self {
            model: CoreDsrv::new(scalar(cruise_speed, "cruise_speed")?).py()?,
        }
        .init(py)
    }

    /// `U = sqrt(U0^2 + w^2)` (m/s).
    fn speed(&self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        let x: SVector<f64, 5> = vector(x, "x")?;
        Ok(self.model.speed(&x))
    }

    /// The 2x2 mass matrix (non-dimensional, as MSS).
    fn mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.mass_matrix())
    }

    #[getter]
    fn cruise_speed(&self) -> f64 {
        self.model.cruise_speed()
    }

    /// 30 deg in rad.
    #[getter]
    fn input_limit(&self) -> f64 {
        self.model.input_limit()
    }
}

impl crate::models::Row for Dsrv {
    fn repr_string(&self) -> String {
        format!("Dsrv(cruise_speed={})", self.model.cruise_speed())
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let args = PyTuple::new(py, [self.model.cruise_speed()])?;
        Ok((args, None))
    }
}

impl Dsrv {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The DSRV in the pitch plane (see ``marine_dynamics.models.dsrv``); immutable, pickles."""

    def __new__(cls, cruise_speed: float = 4.11) -> Dsrv: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(U0^2 + w^2)`` (m/s)."""
    def mass_matrix(self) -> _F:
        """The 2x2 mass matrix (non-dimensional)."""
    @property
    def cruise_speed(self) -> float: ...
    @property
    def input_limit(self) -> float:
        """30 deg (rad)."""
"#;
}

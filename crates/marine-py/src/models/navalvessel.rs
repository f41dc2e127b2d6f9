//! Binding of the Blanke & Christensen naval vessel (`marine_core::models::navalvessel`).
//!
//! Only conversions: the physics lives in `marine_core::models::navalvessel`.

use marine_core::models::navalvessel::NavalVessel as CoreNavalVessel;
use marine_core::nalgebra::SVector;
use numpy::PyArray2;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, to_py2, vector};
use crate::hydrostatics::environment;

/// The naval vessel (see `marine_dynamics.models.navalvessel`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "NavalVessel", frozen)]
pub struct NavalVessel {
    pub(crate) model: CoreNavalVessel<f64>,
}

#[pymethods]
impl NavalVessel {
    #[new]
    #[pyo3(signature = (water_density = None, gravity = None))]
    fn new(
        py: Python<'_>,
        water_density: Option<f64>,
        gravity: Option<f64>,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let env = environment(water_density, gravity, None)?;
        Self {
            model: CoreNavalVessel::new(env).py()?,
        }
        .init(py)
    }

    /// `U = sqrt(u^2 + v^2)` (m/s).
    fn speed(&self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        let x: SVector<f64, 8> = vector(x, "x")?;
        Ok(self.model.speed(&x))
    }

    /// The 4x4 mass matrix in the order `[u, v, p, r]`.
    fn mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.mass_matrix())
    }

    /// `m = rho * 357 m^3` (kg).
    #[getter]
    fn mass(&self) -> f64 {
        self.model.mass()
    }

    #[getter]
    fn water_density(&self) -> f64 {
        self.model.environment().water_density
    }

    #[getter]
    fn gravity(&self) -> f64 {
        self.model.environment().gravity
    }
}

impl crate::models::Row for NavalVessel {
    fn repr_string(&self) -> String {
        let e = self.model.environment();
        format!(
            "NavalVessel(water_density={}, gravity={})",
            e.water_density, e.gravity
        )
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let e = self.model.environment();
        let args = (e.water_density, e.gravity).into_pyobject(py)?;
        Ok((args, None))
    }
}

impl NavalVessel {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The naval vessel (see ``marine_dynamics.models.navalvessel``); pickles."""

    def __new__(
        cls, water_density: float | None = None, gravity: float | None = None
    ) -> NavalVessel: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(u^2 + v^2)`` (m/s)."""
    def mass_matrix(self) -> _F:
        """The 4x4 mass matrix, order ``[u, v, p, r]``."""
    @property
    def mass(self) -> float: ...
    @property
    def water_density(self) -> float: ...
    @property
    def gravity(self) -> float: ...
"#;
}

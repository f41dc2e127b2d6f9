//! Bindings of the container ship and its linearisation (`marine_core::models::container`).
//!
//! Only conversions: the physics lives in `marine_core::models::container`.

use marine_core::models::container::{
    Container as CoreContainer, LinearContainer as CoreLinearContainer,
};
use marine_core::nalgebra::SVector;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, scalar, to_py1, to_py2, vector};
use crate::hydrostatics::environment;

type Py1<'py> = Bound<'py, PyArray1<f64>>;
type Py2<'py> = Bound<'py, PyArray2<f64>>;

/// The Son & Nomoto container ship (see `marine_dynamics.models.container`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Container", frozen)]
pub struct Container {
    pub(crate) model: CoreContainer<f64>,
}

#[pymethods]
impl Container {
    #[new]
    #[pyo3(signature = (gravity = None))]
    fn new(py: Python<'_>, gravity: Option<f64>) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let env = environment(None, gravity, None)?;
        Self {
            model: CoreContainer::new(env).py()?,
        }
        .init(py)
    }

    /// `U = sqrt(u^2 + v^2)` (m/s).
    fn speed(&self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        let x: SVector<f64, 10> = vector(x, "x")?;
        Ok(self.model.speed(&x))
    }

    /// The non-dimensional sway-roll-yaw mass matrix, shape (3, 3).
    fn mass_matrix_prime<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.mass_matrix_prime())
    }

    #[getter]
    fn gravity(&self) -> f64 {
        self.model.environment().gravity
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
    fn max_shaft_speed(&self) -> f64 {
        self.model.max_shaft_speed()
    }
}

/// The linearised container ship, MSS `Lcontainer` (see `marine_dynamics.models.lcontainer`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "LinearContainer", frozen)]
pub struct LinearContainer {
    pub(crate) model: CoreLinearContainer<f64>,
}

#[pymethods]
impl LinearContainer {
    #[new]
    #[pyo3(signature = (u0 = 7.0))]
    fn new(py: Python<'_>, u0: f64) -> PyResult<pyo3::PyClassInitializer<Self>> {
        Self {
            model: CoreLinearContainer::new(u0).py()?,
        }
        .init(py)
    }

    /// `U = sqrt(U0^2 + v^2)` (m/s) for the sway speed `v`.
    fn speed(&self, v: f64) -> PyResult<f64> {
        Ok(self.model.speed(scalar(v, "v")?))
    }

    /// `(A_nu, A_eta, b)` at `v = 0`: `nu_dot = A_nu nu + A_eta eta + b delta`, order
    /// `nu = [v, r, p]`, `eta = [y, psi, phi]`.
    fn system_matrices<'py>(&self, py: Python<'py>) -> (Py2<'py>, Py2<'py>, Py1<'py>) {
        let (a, g, b) = self.model.system_matrices();
        (to_py2(py, &a), to_py2(py, &g), to_py1(py, &b))
    }

    /// The non-dimensional `(M', N', G', b')` of MSS Lcontainer.
    fn prime_matrices<'py>(&self, py: Python<'py>) -> (Py2<'py>, Py2<'py>, Py2<'py>, Py1<'py>) {
        let (m, n, g, b) = self.model.prime_matrices();
        (to_py2(py, m), to_py2(py, n), to_py2(py, g), to_py1(py, b))
    }

    #[getter]
    fn nominal_speed(&self) -> f64 {
        self.model.nominal_speed()
    }

    #[getter]
    fn max_rudder_angle(&self) -> f64 {
        self.model.rudder().max_angle
    }

    #[getter]
    fn max_rudder_rate(&self) -> f64 {
        self.model.rudder().max_rate
    }
}

impl crate::models::Row for Container {
    fn repr_string(&self) -> String {
        format!("Container(gravity={})", self.model.environment().gravity)
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let args = (self.model.environment().gravity,).into_pyobject(py)?;
        Ok((args, None))
    }
}

impl crate::models::Row for LinearContainer {
    fn repr_string(&self) -> String {
        format!("LinearContainer(u0={})", self.model.nominal_speed())
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let args = (self.model.nominal_speed(),).into_pyobject(py)?;
        Ok((args, None))
    }
}

impl Container {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The Son & Nomoto container ship (see ``marine_dynamics.models.container``); pickles."""

    def __new__(cls, gravity: float | None = None) -> Container: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(u^2 + v^2)`` (m/s)."""
    def mass_matrix_prime(self) -> _F:
        """The non-dimensional sway-roll-yaw mass matrix, shape (3, 3)."""
    @property
    def gravity(self) -> float: ...
    @property
    def length(self) -> float: ...
    @property
    def max_rudder_angle(self) -> float: ...
    @property
    def max_rudder_rate(self) -> float: ...
    @property
    def max_shaft_speed(self) -> float: ...
"#;
}

impl LinearContainer {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """MSS ``Lcontainer`` (see ``marine_dynamics.models.linear_container``); pickles."""

    def __new__(cls, u0: float = 7.0) -> LinearContainer: ...
    def speed(self, v: float) -> float:
        """``U = sqrt(U0^2 + v^2)`` (m/s)."""
    def system_matrices(self) -> tuple[_F, _F, _F]:
        """``(A_nu, A_eta, b)``: ``nu_dot = A_nu nu + A_eta eta + b delta`` at ``v = 0``."""
    def prime_matrices(self) -> tuple[_F, _F, _F, _F]:
        """``(M', N', G', b')`` of MSS Lcontainer."""
    @property
    def nominal_speed(self) -> float: ...
    @property
    def max_rudder_angle(self) -> float: ...
    @property
    def max_rudder_rate(self) -> float: ...
"#;
}

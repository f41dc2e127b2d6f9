//! Binding of the supply-vessel DP model (`marine_core::models::supply`).
//!
//! Only conversions: the physics lives in `marine_core::models::supply`.

use marine_core::models::supply::{Supply as CoreSupply, SupplyPropelled as CoreSupplyPropelled};
use marine_core::nalgebra::SVector;
use marine_core::{Current, Environment};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, marine_err, scalar, to_py1, to_py2, vector};

/// Two numpy matrices.
type Pair<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>);

/// The supply vessel (see `marine_dynamics.models.supply`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Supply", frozen)]
pub struct Supply {
    pub(crate) model: CoreSupply<f64>,
}

#[pymethods]
impl Supply {
    #[new]
    #[pyo3(signature = (current_speed = 0.0, current_direction = 0.0))]
    fn new(
        py: Python<'_>,
        current_speed: f64,
        current_direction: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        if current_speed < 0.0 {
            return Err(marine_err(format!(
                "current_speed must be >= 0, got {current_speed}"
            )));
        }
        let env = Environment {
            current: Current {
                speed: scalar(current_speed, "current_speed")?,
                direction: scalar(current_direction, "current_direction")?,
                vertical: 0.0,
            },
            ..Default::default()
        };
        Self {
            model: CoreSupply::new(env).py()?,
        }
        .init(py)
    }

    /// `U = sqrt(u^2 + v^2)` (m/s).
    fn speed(&self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        let x: SVector<f64, 6> = vector(x, "x")?;
        Ok(self.model.speed(&x))
    }

    /// The mass matrix `M`, shape (3, 3).
    fn mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.mass_matrix())
    }

    /// The damping matrix `D`, shape (3, 3).
    fn damping_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.damping_matrix())
    }

    /// `(A, B)` of `x_dot = A(psi) x + B tau`, shapes (6, 6) and (6, 3).
    fn linear_system<'py>(&self, py: Python<'py>, psi: f64) -> PyResult<Pair<'py>> {
        let (a, b) = self.model.linear_system(scalar(psi, "psi")?);
        Ok((to_py2(py, &a), to_py2(py, &b)))
    }

    #[getter]
    fn length(&self) -> f64 {
        self.model.length()
    }

    #[getter]
    fn mass(&self) -> f64 {
        self.model.mass()
    }
}

fn current_env(current_speed: f64, current_direction: f64) -> PyResult<Environment<f64>> {
    if current_speed < 0.0 {
        return Err(marine_err(format!(
            "current_speed must be >= 0, got {current_speed}"
        )));
    }
    Ok(Environment {
        current: Current {
            speed: scalar(current_speed, "current_speed")?,
            direction: scalar(current_direction, "current_direction")?,
            vertical: 0.0,
        },
        ..Default::default()
    })
}

/// The supply vessel with its six propellers (see `marine_dynamics.models.supply_propelled`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "SupplyPropelled", frozen)]
pub struct SupplyPropelled {
    pub(crate) model: CoreSupplyPropelled<f64>,
}

#[pymethods]
impl SupplyPropelled {
    #[new]
    #[pyo3(signature = (current_speed = 0.0, current_direction = 0.0))]
    fn new(
        py: Python<'_>,
        current_speed: f64,
        current_direction: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let env = current_env(current_speed, current_direction)?;
        Self {
            model: CoreSupplyPropelled::new(env).py()?,
        }
        .init(py)
    }

    /// `tau = B K (n |n|)` (N, N, N m) for shaft speeds `n` (rad/s), shape (6,).
    fn thrust<'py>(
        &self,
        py: Python<'py>,
        n: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let n: SVector<f64, 6> = vector(n, "n")?;
        Ok(to_py1(py, &self.model.thrust(&n)))
    }

    /// `B K`, shape (3, 6).
    fn thrust_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        to_py2(py, self.model.thrust_matrix())
    }

    /// The shaft-speed limits (rad/s), shape (6,).
    #[getter]
    fn shaft_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_py1(py, self.model.shaft_limits())
    }

    /// The vessel without propellers (`Supply`).
    #[getter]
    fn vessel(&self, py: Python<'_>) -> PyResult<Py<Supply>> {
        Py::new(
            py,
            Supply {
                model: self.model.vessel().clone(),
            }
            .init(py)?,
        )
    }
}

impl crate::models::Row for Supply {
    fn repr_string(&self) -> String {
        let c = self.model.environment().current;
        format!(
            "Supply(current_speed={}, current_direction={})",
            c.speed, c.direction
        )
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let c = self.model.environment().current;
        let args = (c.speed, c.direction).into_pyobject(py)?;
        Ok((args, None))
    }
}

impl crate::models::Row for SupplyPropelled {
    fn repr_string(&self) -> String {
        let c = self.model.vessel().environment().current;
        format!(
            "SupplyPropelled(current_speed={}, current_direction={})",
            c.speed, c.direction
        )
    }

    fn args<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyTuple>, Option<Bound<'py, pyo3::types::PyDict>>)> {
        let c = self.model.vessel().environment().current;
        let args = (c.speed, c.direction).into_pyobject(py)?;
        Ok((args, None))
    }
}

impl Supply {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The supply vessel DP model (see ``marine_dynamics.models.supply``); pickles."""

    def __new__(cls, current_speed: float = 0.0, current_direction: float = 0.0) -> Supply: ...
    def speed(self, x: ArrayLike) -> float:
        """``U = sqrt(u^2 + v^2)`` (m/s)."""
    def mass_matrix(self) -> _F:
        """The mass matrix ``M``, shape (3, 3)."""
    def damping_matrix(self) -> _F:
        """The damping matrix ``D``, shape (3, 3)."""
    def linear_system(self, psi: float) -> tuple[_F, _F]:
        """``(A, B)`` of ``x_dot = A(psi) x + B tau``, shapes (6, 6) and (6, 3)."""
    @property
    def length(self) -> float: ...
    @property
    def mass(self) -> float: ...
"#;
}

impl SupplyPropelled {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The supply vessel with six propellers (see ``marine_dynamics.models.supply_propelled``)."""

    def __new__(
        cls, current_speed: float = 0.0, current_direction: float = 0.0
    ) -> SupplyPropelled: ...
    def thrust(self, n: ArrayLike) -> _F:
        """``tau = B K (n |n|)`` (N, N, N m) for shaft speeds ``n`` (rad/s)."""
    def thrust_matrix(self) -> _F:
        """``B K``, shape (3, 6)."""
    @property
    def shaft_limits(self) -> _F: ...
    @property
    def vessel(self) -> Supply: ...
"#;
}

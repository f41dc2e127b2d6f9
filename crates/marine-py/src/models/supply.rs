//! Binding of the supply-vessel DP model (`marine_core::models::supply`).
//!
//! Only conversions: the physics lives in `marine_core::models::supply`.

use marine_core::models::supply::{Supply as CoreSupply, SupplyPropelled as CoreSupplyPropelled};
use marine_core::nalgebra::SVector;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::convert::{IntoPy, scalar, to_py1, to_py2, vector};
use crate::models::common::{HORIZONTAL_CURRENT, env_row, environment, model_methods};

/// Two numpy matrices.
type Pair<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>);

/// The supply vessel (see `marine_dynamics.models.supply`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Supply", frozen)]
pub struct Supply {
    pub(crate) model: CoreSupply<f64>,
}

model_methods! {
    impl Supply {
        speed:
            /// `U = sqrt(u^2 + v^2)` (m/s).
            fixed(6);
        matrices: [
            /// The mass matrix `M`, shape (3, 3).
            mass_matrix,
            /// The damping matrix `D`, shape (3, 3).
            damping_matrix,
        ];
        getters: [
            /// The length `L` (m).
            length: f64,
            /// The mass `m` (kg).
            mass: f64,
        ];
    }

    #[new]
    #[pyo3(signature = (current_speed = 0.0, current_direction = 0.0))]
    fn new(
        py: Python<'_>,
        current_speed: f64,
        current_direction: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let env = environment(None, None, None, [current_speed, current_direction, 0.0])?;
        let model = CoreSupply::new(env).py()?;
        Self { model }.init(py)
    }

    /// `(A, B)` of `x_dot = A(psi) x + B tau`, shapes (6, 6) and (6, 3).
    fn linear_system<'py>(&self, py: Python<'py>, psi: f64) -> PyResult<Pair<'py>> {
        let (a, b) = self.model.linear_system(scalar(psi, "psi")?);
        Ok((to_py2(py, &a), to_py2(py, &b)))
    }
}

/// The supply vessel with its six propellers (see `marine_dynamics.models.supply_propelled`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "SupplyPropelled", frozen)]
pub struct SupplyPropelled {
    pub(crate) model: CoreSupplyPropelled<f64>,
}

model_methods! {
    impl SupplyPropelled {
        matrices: [
            /// `B K`, shape (3, 6).
            thrust_matrix,
        ];
    }

    #[new]
    #[pyo3(signature = (current_speed = 0.0, current_direction = 0.0))]
    fn new(
        py: Python<'_>,
        current_speed: f64,
        current_direction: f64,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let env = environment(None, None, None, [current_speed, current_direction, 0.0])?;
        let model = CoreSupplyPropelled::new(env).py()?;
        Self { model }.init(py)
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

env_row!(Supply, HORIZONTAL_CURRENT);

env_row!(SupplyPropelled, HORIZONTAL_CURRENT, |m| m
    .vessel()
    .environment());

impl Supply {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The supply vessel DP model (see ``marine_dynamics.models.supply``); pickles."""

    {__new__}
    def linear_system(self, psi: float) -> tuple[_F, _F]:
        """``(A, B)`` of ``x_dot = A(psi) x + B tau``, shapes (6, 6) and (6, 3)."""
"#;
}

impl SupplyPropelled {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The supply vessel with six propellers (see ``marine_dynamics.models.supply_propelled``)."""

    {__new__}
    def thrust(self, n: ArrayLike) -> _F:
        """``tau = B K (n |n|)`` (N, N, N m) for shaft speeds ``n`` (rad/s)."""
    @property
    def shaft_limits(self) -> _F: ...
    @property
    def vessel(self) -> Supply: ...
"#;
}

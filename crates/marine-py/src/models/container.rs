//! Bindings of the container ship and its linearisation (`marine_core::models::container`).
//!
//! Only conversions: the physics lives in `marine_core::models::container`.

use marine_core::models::container::{
    Container as CoreContainer, LinearContainer as CoreLinearContainer,
};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, scalar, to_py1, to_py2};
use crate::models::common::{Args, Env, env_row, environment, model_methods};

type Py1<'py> = Bound<'py, PyArray1<f64>>;
type Py2<'py> = Bound<'py, PyArray2<f64>>;

/// The Son & Nomoto container ship (see `marine_dynamics.models.container`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Container", frozen)]
pub struct Container {
    pub(crate) model: CoreContainer<f64>,
}

model_methods! {
    impl Container {
        speed:
            /// `U = sqrt(u^2 + v^2)` (m/s).
            fixed(10);
        matrices: [
            /// The non-dimensional sway-roll-yaw mass matrix, shape (3, 3).
            mass_matrix_prime,
        ];
        getters: [
            /// The gravity `g` (m/s²).
            gravity: f64 = |m| m.environment().gravity,
            /// The length `L` (m).
            length: f64,
            /// The rudder limit (rad).
            max_rudder_angle: f64,
            /// The rudder rate limit (rad/s).
            max_rudder_rate: f64,
            /// The shaft-speed limit (rad/s).
            max_shaft_speed: f64,
        ];
    }

    #[new]
    #[pyo3(signature = (gravity = None))]
    fn new(py: Python<'_>, gravity: Option<f64>) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let model = CoreContainer::new(environment(None, gravity, None, [0.0; 3])?).py()?;
        Self { model }.init(py)
    }
}

/// The linearised container ship, MSS `Lcontainer` (see `marine_dynamics.models.lcontainer`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "LinearContainer", frozen)]
pub struct LinearContainer {
    pub(crate) model: CoreLinearContainer<f64>,
}

model_methods! {
    impl LinearContainer {
        getters: [
            /// The nominal speed `U0` (m/s).
            nominal_speed: f64,
            /// The rudder limit (rad).
            max_rudder_angle: f64 = |m| m.rudder().max_angle,
            /// The rudder rate limit (rad/s).
            max_rudder_rate: f64 = |m| m.rudder().max_rate,
        ];
    }

    #[new]
    #[pyo3(signature = (u0 = 7.0))]
    fn new(py: Python<'_>, u0: f64) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let model = CoreLinearContainer::new(u0).py()?;
        Self { model }.init(py)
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
}

env_row!(Container, &[Env::Gravity]);

impl crate::models::Row for LinearContainer {
    fn repr_string(&self) -> String {
        format!("LinearContainer(u0={})", self.model.nominal_speed())
    }

    fn args<'py>(&self, py: Python<'py>) -> Args<'py> {
        Ok((PyTuple::new(py, [self.model.nominal_speed()])?, None))
    }
}

impl Container {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The Son & Nomoto container ship (see ``marine_dynamics.models.container``); pickles."""

    {__new__}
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
"#;
}

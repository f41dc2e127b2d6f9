//! Binding of the Mariner-class cargo ship (`marine_core::models::mariner`).
//!
//! Only conversions: the physics lives in `marine_core::models::mariner`.

use marine_core::models::mariner::Mariner as CoreMariner;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::IntoPy;
use crate::models::common::{Args, model_methods};

/// The Mariner-class cargo ship (see `marine_dynamics.models.mariner`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Mariner", frozen)]
pub struct Mariner {
    pub(crate) model: CoreMariner<f64>,
}

model_methods! {
    impl Mariner {
        speed:
            /// `U = sqrt(u^2 + v^2)` (m/s).
            fixed(7);
        matrices: [
            /// The non-dimensional mass matrix, shape (3, 3).
            mass_matrix_prime,
        ];
        getters: [
            /// The nominal speed `U0` (m/s).
            nominal_speed: f64,
            /// The length `L` (m).
            length: f64,
            /// The rudder limit (rad).
            max_rudder_angle: f64,
            /// The rudder rate limit (rad/s).
            max_rudder_rate: f64,
            /// The rudder servo time constant (s).
            rudder_time_constant: f64 = |m| m.rudder().time_constant,
        ];
    }

    #[new]
    #[pyo3(signature = (u0 = 7.7175))]
    fn new(py: Python<'_>, u0: f64) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let model = CoreMariner::new(u0).py()?;
        Self { model }.init(py)
    }
}

impl crate::models::Row for Mariner {
    fn repr_string(&self) -> String {
        format!("Mariner(u0={})", self.model.nominal_speed())
    }

    fn args<'py>(&self, py: Python<'py>) -> Args<'py> {
        Ok((PyTuple::new(py, [self.model.nominal_speed()])?, None))
    }
}

impl Mariner {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The Mariner-class cargo ship (see ``marine_dynamics.models.mariner``); pickles."""

    def __new__(cls, u0: float = 7.7175) -> Mariner: ...
"#;
}

//! Binding of the DSRV pitch-plane model (`marine_core::models::dsrv`). Only conversions.

use marine_core::models::dsrv::Dsrv as CoreDsrv;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, scalar};
use crate::models::common::{Args, model_methods};

/// The DSRV in the pitch plane (see `marine_dynamics.models.dsrv`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Dsrv", frozen)]
pub struct Dsrv {
    pub(crate) model: CoreDsrv<f64>,
}

model_methods! {
    impl Dsrv {
        speed:
            /// `U = sqrt(U0^2 + w^2)` (m/s).
            fixed(5);
        matrices: [
            /// The 2x2 mass matrix (non-dimensional, as MSS).
            mass_matrix,
        ];
        getters: [
            /// The cruise speed `U0` (m/s).
            cruise_speed: f64,
            /// The stern-plane limit, 30 deg (rad).
            input_limit: f64,
        ];
    }

    #[new]
    #[pyo3(signature = (cruise_speed = 4.11))]
    fn new(py: Python<'_>, cruise_speed: f64) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let model = CoreDsrv::new(scalar(cruise_speed, "cruise_speed")?).py()?;
        Self { model }.init(py)
    }
}

impl crate::models::Row for Dsrv {
    fn repr_string(&self) -> String {
        format!("Dsrv(cruise_speed={})", self.model.cruise_speed())
    }

    fn args<'py>(&self, py: Python<'py>) -> Args<'py> {
        Ok((PyTuple::new(py, [self.model.cruise_speed()])?, None))
    }
}

impl Dsrv {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The DSRV in the pitch plane (see ``marine_dynamics.models.dsrv``); immutable, pickles."""

    def __new__(cls, cruise_speed: float = 4.11) -> Dsrv: ...
"#;
}

//! Binding of the Van Berlekom & Goddard tanker (`marine_core::models::tanker`).
//!
//! Only conversions: the physics lives in `marine_core::models::tanker`.

use marine_core::Environment;
use marine_core::models::tanker::{self, Tanker as CoreTanker};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{IntoPy, marine_err};
use crate::models::common::{Args, model_methods};

/// The Esso 190 000 dwt tanker (see `marine_dynamics.models.tanker`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "Tanker", frozen)]
pub struct Tanker {
    pub(crate) model: CoreTanker<f64>,
}

model_methods! {
    impl Tanker {
        speed:
            /// `U = sqrt(u^2 + v^2)` (m/s).
            fixed(8);
        getters: [
            /// The water depth `h` (m; `inf` for deep water).
            water_depth: f64 = |m| m.environment().water_depth,
            /// `z = T / (h - T)` (0 in deep water).
            depth_parameter: f64,
            /// The length `L` (m).
            length: f64,
            /// The draft `T` (m).
            draft: f64 = |_m| tanker::DRAFT,
            /// The rudder limit (rad).
            max_rudder_angle: f64,
            /// The rudder rate limit (rad/s).
            max_rudder_rate: f64,
            /// The shaft-speed limit (rad/s).
            max_shaft_speed: f64,
        ];
    }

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
        let model = CoreTanker::new(env).py()?;
        Self { model }.init(py)
    }
}

impl crate::models::Row for Tanker {
    fn repr_string(&self) -> String {
        let h = self.model.environment().water_depth;
        format!("Tanker(water_depth={h})")
    }

    fn args<'py>(&self, py: Python<'py>) -> Args<'py> {
        let h = self.model.environment().water_depth;
        Ok((PyTuple::new(py, [h])?, None))
    }
}

impl Tanker {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The Van Berlekom & Goddard tanker (see ``marine_dynamics.models.tanker``); pickles."""

    def __new__(cls, water_depth: float = ...) -> Tanker: ...
"#;
}

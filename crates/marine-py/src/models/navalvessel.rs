//! Binding of the Blanke & Christensen naval vessel (`marine_core::models::navalvessel`).
//!
//! Only conversions: the physics lives in `marine_core::models::navalvessel`.

use marine_core::models::navalvessel::NavalVessel as CoreNavalVessel;
use pyo3::prelude::*;

use crate::convert::IntoPy;
use crate::models::common::{Env, env_row, environment, model_methods};

/// The naval vessel (see `marine_dynamics.models.navalvessel`).
#[pyclass(extends = crate::model::Model, module = "marine_dynamics._native", name = "NavalVessel", frozen)]
pub struct NavalVessel {
    pub(crate) model: CoreNavalVessel<f64>,
}

model_methods! {
    impl NavalVessel {
        speed:
            /// `U = sqrt(u^2 + v^2)` (m/s).
            fixed(8);
        matrices: [
            /// The 4x4 mass matrix in the order `[u, v, p, r]`.
            mass_matrix,
        ];
        getters: [
            /// `m = rho * 357 m^3` (kg).
            mass: f64,
            /// The water density `ρ` (kg/m³).
            water_density: f64 = |m| m.environment().water_density,
            /// The gravity `g` (m/s²).
            gravity: f64 = |m| m.environment().gravity,
        ];
    }

    #[new]
    #[pyo3(signature = (water_density = None, gravity = None))]
    fn new(
        py: Python<'_>,
        water_density: Option<f64>,
        gravity: Option<f64>,
    ) -> PyResult<pyo3::PyClassInitializer<Self>> {
        let env = environment(water_density, gravity, None, [0.0; 3])?;
        let model = CoreNavalVessel::new(env).py()?;
        Self { model }.init(py)
    }
}

env_row!(NavalVessel, &[Env::WaterDensity, Env::Gravity]);

impl NavalVessel {
    /// The stub of this class's own members in `_native.pyi` (see `python/tools/gen_stubs.py`).
    pub const STUB: &str = r#"
    """The naval vessel (see ``marine_dynamics.models.navalvessel``); pickles."""

    {__new__}
"#;
}
